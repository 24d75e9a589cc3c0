//! Implicit widening: the conversion steps from one type to another, folded on constants;
//! and casts `(T) e`, which are widenings or the conversion functions named after a type.

use super::calls::ArgVal;
use super::ir::{Conversion, Ex, ExKind};
use super::scope::Meaning;
use super::{err, ex, Checker};
use crate::syntax::ast::{self, Expr, ExprKind, Span, TypeExpr, TypeExprKind};
use crate::types::Type;
use crate::value::Value;

impl<'s> Checker<'s> {
    /// Widens `x` of type `from` to `to`, or reports why it cannot be.
    pub(super) fn coerce(&mut self, x: Ex, from: &Type, to: &Type, span: Span, verb: &str) -> Ex {
        if from == to || *from == Type::Error || *to == Type::Error || *to == Type::Any {
            return x;
        }
        // An array literal converts element by element.
        let x = match (&x.kind, to) {
            (ExKind::MakeArray(_), Type::Array(target)) => {
                let array_span = x.span;
                match x.into_kind() {
                    ExKind::MakeArray(items) => {
                        let from_elem = from.element().cloned().unwrap_or(Type::Error);
                        let items = items
                            .into_iter()
                            .map(|it| {
                                let s = it.span;
                                self.coerce(it, &from_elem, target, s, verb)
                            })
                            .collect();
                        return ex(ExKind::MakeArray(items), array_span);
                    }
                    kind => ex(kind, array_span),
                }
            }
            _ => x,
        };
        let steps = from.widening(to).map(<[Conversion]>::to_vec).or_else(|| {
            self.talk_cast_cost(from, to)
                .map(|_| vec![Conversion::QuatToPoint])
        });
        match steps {
            Some(steps) => {
                let mut x = x;
                for c in steps {
                    // A constant converts now, unless converting it fails (reported at run time).
                    let folded = match &x.kind {
                        ExKind::Const(v) => crate::ops::convert(c, v.clone()).ok(),
                        _ => None,
                    };
                    let s = x.span;
                    x = match folded {
                        Some(v) => ex(ExKind::Const(v), s),
                        None => ex(ExKind::Convert(c, Box::new(x)), s),
                    };
                }
                x.plain = super::ir::PlainType::of(to);
                x
            }
            None => {
                let x = match self.user_cast(x, from, to) {
                    Ok(converted) => return converted,
                    Err(x) => x,
                };
                let mut d = err(span, format!("expected {to} {verb}, found {from}"));
                d = d.with_label(format!("this is {from}"));
                if from.widening_cost(to).is_none() && to.widening_cost(from).is_some() {
                    d = d.with_note(format!(
                        "DQ never narrows implicitly: {from} does not become {to}"
                    ));
                }
                self.diags.push(d);
                x
            }
        }
    }
}

impl<'s> Checker<'s> {
    /// Whether `name` names a type here (a built-in one or a typedef).
    fn names_type(&self, name: &str) -> bool {
        Type::from_name(name).is_some()
            || self
                .lookup(name)
                .iter()
                .flatten()
                .any(|b| matches!(b.meaning, Meaning::Type | Meaning::Struct { .. }))
    }

    /// `(T) e` and `(T)(e)`: `e` widened to T, or converted by the function named after T
    /// (`(dual) x` is `dual(x)`, `(string) n` is `string(n)`). `(f)(args)` with `f` no type
    /// is the call of `f`; `(T)(a, b)` casts the pair (a, b).
    pub(super) fn cast(
        &mut self,
        ty: &TypeExpr,
        args: &[ast::Arg],
        parenthesised: bool,
        span: Span,
    ) -> (Ex, Type) {
        let failed = (ex(ExKind::Const(Value::Void), span), Type::Error);
        if let TypeExprKind::Named(id) = &ty.kind {
            if !self.names_type(&id.name) {
                if parenthesised {
                    let callee = Expr {
                        kind: ExprKind::Name(id.clone()),
                        span: id.span,
                    };
                    return self.call(&callee, args, span);
                }
                self.diags.push(
                    err(id.span, format!("`{}` is not a type", id.name))
                        .with_note("`(T) x` is a cast: T must name a type"),
                );
                return failed;
            }
        }
        let to = self.resolve_type(ty);
        let tuple;
        let arg = match args {
            [a] if a.name.is_none() => a,
            [_, _] | [_, _, _] if args.iter().all(|a| a.name.is_none()) => {
                let items = args.iter().map(|a| a.value.clone()).collect();
                let whole = args[0].span.to(args[args.len() - 1].span);
                tuple = ast::Arg {
                    name: None,
                    value: Expr {
                        kind: ExprKind::Tuple(items),
                        span: whole,
                    },
                    span: whole,
                };
                &tuple
            }
            _ => {
                self.diags.push(err(
                    span,
                    format!("a cast to {to} takes one value, as in `({to})(x)`"),
                ));
                return failed;
            }
        };
        let value = self.check_arg(arg);
        if let ArgVal::Ready(x, from) = &value {
            if *from == Type::Error || to == Type::Error {
                return failed;
            }
            if literal_cost(x, from, &to).is_some() || self.talk_cast_cost(from, &to).is_some() {
                let ArgVal::Ready(x, from) = value else {
                    return failed;
                };
                let s = x.span;
                return (self.coerce(x, &from, &to, s, "by the cast"), to);
            }
        }
        let value = match self.user_explicit_cast(value, arg.value.span, &to, span) {
            Ok(done) => return done,
            Err(value) => *value,
        };
        // An explicit conversion: the one-argument functions named after the type.
        let name = to.to_string();
        let cands: Vec<_> = self
            .lookup(&name)
            .into_iter()
            .flatten()
            .filter_map(|b| match &b.meaning {
                Meaning::Function { sig, .. } | Meaning::Builtin { sig, .. } if sig.ret == to => {
                    let sig = sig.clone();
                    Some((b, sig))
                }
                _ => None,
            })
            .collect();
        let from = Self::arg_type_name(&value);
        let checked = vec![(None, value, arg.value.span)];
        if let Some(chosen) = self.try_overloads(&cands, &checked) {
            return self.finish_call(chosen, checked, span);
        }
        self.diags.push(
            err(arg.value.span, format!("there is no cast from {from} to {to}"))
                .with_label(format!("this is {from}"))
                .with_note(format!(
                    "a cast widens (int to real, real to dual, …) or calls a conversion named after the type (`dual(x)`, `quat(v)`, `string(x)`); none takes {from} to {to}"
                )),
        );
        failed
    }
}

/// Like [`Type::widening_cost`], but an array literal converts element by element.
pub(super) fn literal_cost(x: &Ex, from: &Type, to: &Type) -> Option<u32> {
    if let (ExKind::MakeArray(items), Type::Array(target)) = (&x.kind, to) {
        let elem = from.element().cloned().unwrap_or(Type::Error);
        // `{}` fits every array type; `new T[] {}` is a T[].
        if items.is_empty() && elem == Type::Error {
            return Some(0);
        }
        if items.is_empty() {
            return from.widening_cost(to);
        }
        return items
            .iter()
            .map(|it| literal_cost(it, &elem, target))
            .try_fold(0, |acc, c| Some(acc.max(c?)));
    }
    from.widening_cost(to)
}
