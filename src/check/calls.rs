//! Calls: arguments, calling named functions and function values, defaults, array methods
//! (the methods of the other built-in types are in `methods.rs`).

use super::coerce::literal_cost;
use super::ir::{Ex, ExKind, Place};
use super::overloads::Cost;
use super::scope::{Binding, Meaning};
use super::{err, ex, Checker};
use crate::signature::{DefaultArg, ParamSig, Signature};
use crate::syntax::ast::{self, Expr, ExprKind, Span};
use crate::types::Type;
use crate::value::Value;
use std::rc::Rc;

/// A checked argument, before the overload is chosen.
pub(super) enum ArgVal {
    Ready(Ex, Type),
    /// A name with several function overloads: which one depends on the parameter type.
    Overloads(Vec<Binding>, Span, Rc<str>),
}

/// Which argument fills a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Slot {
    Arg(usize),
    Default,
}

/// The signature of calling a function value: its parameters have no names or defaults.
pub(super) fn value_signature(name: Rc<str>, ft: &crate::types::FunctionType) -> Signature {
    Signature {
        name,
        ret: ft.ret.clone(),
        params: ft
            .params
            .iter()
            .enumerate()
            .map(|(i, t)| ParamSig {
                name: format!("#{i}").into(),
                ty: t.clone(),
                default: DefaultArg::Required,
            })
            .collect(),
        variadic: false,
        receiver: None,
    }
}

impl<'s> Checker<'s> {
    /// The cost of passing an argument to a parameter of type `to`, or `None`.
    pub(super) fn arg_cost(&self, arg: &ArgVal, to: &Type) -> Option<u32> {
        match arg {
            ArgVal::Ready(x, from) => literal_cost(x, from, to),
            ArgVal::Overloads(bs, _, _) => bs.iter().any(|b| &b.ty == to).then_some(0),
        }
    }

    fn arg_into(&mut self, arg: ArgVal, to: &Type, verb: &str) -> Ex {
        match arg {
            ArgVal::Ready(x, from) => {
                let s = x.span;
                self.coerce(x, &from, to, s, verb)
            }
            ArgVal::Overloads(bs, span, _) => match bs.iter().find(|b| &b.ty == to) {
                Some(b) => {
                    let b = b.clone();
                    self.function_value(&b, span)
                }
                None => ex(ExKind::Const(Value::Void), span),
            },
        }
    }

    pub(super) fn arg_type_name(arg: &ArgVal) -> String {
        match arg {
            ArgVal::Ready(_, t) => t.to_string(),
            ArgVal::Overloads(_, _, n) => format!("the function `{n}`"),
        }
    }

    pub(super) fn check_arg(&mut self, a: &ast::Arg) -> ArgVal {
        if let ExprKind::Name(id) = &a.value.kind {
            let groups = self.lookup(&id.name);
            let shadowed = groups
                .first()
                .is_some_and(|g| g.iter().any(|b| matches!(b.meaning, Meaning::Var { .. })));
            if !shadowed {
                let funcs: Vec<Binding> = groups
                    .into_iter()
                    .flatten()
                    .filter(|b| {
                        matches!(
                            b.meaning,
                            Meaning::Function { .. } | Meaning::Builtin { .. }
                        )
                    })
                    .collect();
                if funcs.len() > 1 {
                    return ArgVal::Overloads(funcs, a.value.span, id.name.clone());
                }
            }
        }
        let (x, t) = self.expr(&a.value, None);
        ArgVal::Ready(x, t)
    }

    pub(super) fn call(&mut self, callee: &Expr, args: &[ast::Arg], span: Span) -> (Ex, Type) {
        // Array methods.
        if let ExprKind::Field { target, field } = &callee.kind {
            if self.qualified_access(target, field) {
                return (ex(ExKind::Const(Value::Void), span), Type::Error);
            }
            if let Some(st) = self.struct_named(target) {
                return self.static_call(&st, field, args, span);
            }
            let (x, t) = self.expr(target, None);
            if let Type::Array(elem) = &t {
                return self.array_method(x, elem, field, args, span);
            }
            if let Type::Struct(st) = &t {
                return self.struct_method_call(x, st.clone(), target.span, field, args, span);
            }
            return self.method_call(x, t, target.span, field, args, span);
        }
        let digits = self.write_digits(callee, args);
        let args = digits.as_ref().map_or(args, |(rest, _)| rest.as_slice());
        let suffix = self.write_suffix(callee, args);
        let args = suffix.as_ref().map_or(args, |(rest, _)| rest.as_slice());
        let mut checked: Vec<(Option<ast::Ident>, ArgVal, Span)> = args
            .iter()
            .map(|a| (a.name.clone(), self.check_arg(a), a.value.span))
            .collect();
        if let Some((_, d)) = &digits {
            self.round_write_args(d, &mut checked);
        }
        if let Some((_, true)) = suffix {
            checked.push(super::asy::no_newline_arg(span));
        }
        self.written_transforms(callee, &mut checked);
        if let ExprKind::Name(id) = &callee.kind {
            if let Some(st) = self.method_named(&id.name) {
                // `m(args)` in a method is `this.m(args)`.
                let this = self.this_value(id.span);
                return self.struct_method_call(this, st, id.span, id, args, span);
            }
            let groups = self.lookup(&id.name);
            if groups.is_empty() {
                self.unknown_name(id);
                return (ex(ExKind::Const(Value::Void), span), Type::Error);
            }
            // Candidates scope by scope: an inner scope's match wins over an outer one's.
            let mut all: Vec<(Binding, Rc<Signature>)> = Vec::new();
            let mut shadowing_var = false;
            let mut weak = None;
            for group in &groups {
                let mut level_cands = Vec::new();
                for b in group {
                    match &b.meaning {
                        Meaning::Function { sig, .. } | Meaning::Builtin { sig, .. } => {
                            level_cands.push((b.clone(), sig.clone()))
                        }
                        Meaning::Var { .. } | Meaning::Field { .. } => {
                            if let Type::Function(ft) = &b.ty {
                                let sig = value_signature(id.name.clone(), ft);
                                level_cands.push((b.clone(), Rc::new(sig)));
                            }
                            shadowing_var = true;
                        }
                        Meaning::Type | Meaning::Struct { .. } | Meaning::Method { .. } => {}
                    }
                }
                if let Some(r) = self.try_overloads(&level_cands, &checked) {
                    // A match only through the talk's library's Quaternion-to-triple cast
                    // yields to a better one further out, as every overload competes in asy
                    // (a script's own `approx_equal(triple, triple)` beside the library's).
                    if !self.through_talk_cast(r.3) {
                        return self.finish_call(r, checked, span);
                    }
                    if weak
                        .as_ref()
                        .is_none_or(|w: &(Binding, _, _, Cost)| r.3 < w.3)
                    {
                        weak = Some(r);
                    }
                }
                all.extend(level_cands);
                if shadowing_var {
                    break;
                }
            }
            if let Some(r) = weak {
                return self.finish_call(r, checked, span);
            }
            self.no_match(&id.name, id.span, &all, &checked);
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        }
        // Calling the value of an expression.
        let (f, ft) = self.expr(callee, None);
        self.call_value_checked(f, ft, callee.span, checked, span)
    }

    /// The call of a function value `f` of type `ft` (a field holding a function, say).
    pub(super) fn call_function_value(
        &mut self,
        f: Ex,
        ft: Type,
        callee_span: Span,
        args: &[ast::Arg],
        span: Span,
    ) -> (Ex, Type) {
        let checked: Vec<(Option<ast::Ident>, ArgVal, Span)> = args
            .iter()
            .map(|a| (a.name.clone(), self.check_arg(a), a.value.span))
            .collect();
        self.call_value_checked(f, ft, callee_span, checked, span)
    }

    pub(super) fn call_value_checked(
        &mut self,
        f: Ex,
        ft: Type,
        callee_span: Span,
        checked: Vec<(Option<ast::Ident>, ArgVal, Span)>,
        span: Span,
    ) -> (Ex, Type) {
        let Type::Function(fty) = &ft else {
            if ft != Type::Error {
                self.diags
                    .push(err(callee_span, format!("a {ft} cannot be called")));
            }
            return (f, Type::Error);
        };
        let sig = Rc::new(value_signature("function".into(), fty));
        let binding = Binding {
            meaning: Meaning::Var {
                level: 0,
                slot: 0,
                boxed: false,
            },
            ty: ft.clone(),
        };
        match self.try_overloads(&[(binding.clone(), sig.clone())], &checked) {
            Some((_, _, order, _)) => {
                let args = self.build_args(&sig, order, checked, span);
                (
                    ex(
                        ExKind::CallValue {
                            callee: Box::new(f),
                            args,
                            ret: sig.ret.clone(),
                        },
                        span,
                    ),
                    sig.ret.clone(),
                )
            }
            None => {
                self.no_match("this function", callee_span, &[(binding, sig)], &checked);
                (f, Type::Error)
            }
        }
    }

    fn build_args(
        &mut self,
        sig: &Signature,
        order: Vec<Slot>,
        args: Vec<(Option<ast::Ident>, ArgVal, Span)>,
        _span: Span,
    ) -> Vec<Option<Ex>> {
        let mut vals: Vec<Option<ArgVal>> = args.into_iter().map(|(_, a, _)| Some(a)).collect();
        order
            .iter()
            .enumerate()
            .map(|(pi, s)| match s {
                Slot::Arg(ai) => {
                    let a = vals.get_mut(*ai).and_then(Option::take)?;
                    let to = sig.params.get(pi).map_or(Type::Any, |p| p.ty.clone());
                    Some(self.arg_into(a, &to, "as this argument"))
                }
                Slot::Default => None,
            })
            .collect()
    }

    pub(super) fn finish_call(
        &mut self,
        chosen: (Binding, Rc<Signature>, Vec<Slot>, Cost),
        args: Vec<(Option<ast::Ident>, ArgVal, Span)>,
        span: Span,
    ) -> (Ex, Type) {
        let (binding, sig, order, _) = chosen;
        let built = self.build_args(&sig, order, args, span);
        let ret = sig.ret.clone();
        match &binding.meaning {
            Meaning::Builtin { id, .. } => {
                let mut full = Vec::with_capacity(built.len());
                for (pi, a) in built.into_iter().enumerate() {
                    let arg = match a {
                        Some(x) => x,
                        None => match sig.params.get(pi).map(|p| &p.default) {
                            Some(DefaultArg::Value(v)) => ex(ExKind::Const(v.clone()), span),
                            Some(DefaultArg::Name(n)) => {
                                if let Some(prev) = sig
                                    .params
                                    .iter()
                                    .position(|p| &p.name == n)
                                    .and_then(|i| full.get(i))
                                {
                                    let prev: &Ex = prev;
                                    prev.clone()
                                } else {
                                    match self.session.global_slot(n) {
                                        Some(slot) => ex(ExKind::Load(Place::Global(slot)), span),
                                        None => ex(ExKind::Const(Value::Void), span),
                                    }
                                }
                            }
                            _ => ex(ExKind::Const(Value::Void), span),
                        },
                    };
                    full.push(arg);
                }
                (
                    ex(
                        ExKind::CallBuiltin {
                            id: *id,
                            args: full,
                        },
                        span,
                    ),
                    ret,
                )
            }
            _ => {
                let callee = self.function_value(&binding, span);
                (
                    ex(
                        ExKind::CallValue {
                            callee: Box::new(callee),
                            args: built,
                            ret: ret.clone(),
                        },
                        span,
                    ),
                    ret,
                )
            }
        }
    }

    fn array_method(
        &mut self,
        x: Ex,
        elem: &Type,
        field: &ast::Ident,
        args: &[ast::Arg],
        span: Span,
    ) -> (Ex, Type) {
        let k = |kind| ex(kind, span);
        let positional: Vec<&ast::Arg> = args.iter().collect();
        if let Some(named) = args.iter().find_map(|a| a.name.as_ref()) {
            self.diags
                .push(err(named.span, "array methods take no named arguments"));
        }
        match (&*field.name, positional.as_slice()) {
            ("push", [a]) => {
                let (v, t) = self.expr(&a.value, Some(elem));
                let v = self.coerce(v, &t, elem, a.value.span, "as an array element");
                (k(ExKind::ArrayPush(Box::new(x), Box::new(v))), Type::Void)
            }
            ("pop", []) => (k(ExKind::ArrayPop(Box::new(x))), elem.clone()),
            ("append", [a]) => {
                let at = Type::array(elem.clone());
                let (v, t) = self.expr(&a.value, Some(&at));
                let v = self.coerce(v, &t, &at, a.value.span, "to append");
                (k(ExKind::ArrayAppend(Box::new(x), Box::new(v))), Type::Void)
            }
            ("push" | "pop" | "append", _) => {
                self.diags.push(
                    err(
                        span,
                        format!("wrong number of arguments to `{}`", field.name),
                    )
                    .with_note("a.push(x), a.pop(), a.append(b)"),
                );
                (x, Type::Error)
            }
            _ => {
                self.diags.push(
                    err(
                        field.span,
                        format!("arrays have no method `{}`", field.name),
                    )
                    .with_note("arrays have .length, .push(x), .pop() and .append(b)"),
                );
                (x, Type::Error)
            }
        }
    }
}
