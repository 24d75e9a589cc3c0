//! Expressions: the depth limit, literals, tuples, arrays, names as values, indexing and fields.

use super::ir::{Ex, ExKind, Field, PlainType};
use super::scope::{Binding, Meaning};
use super::{err, ex, Checker};
use crate::syntax::ast::{self, BinaryOp, Expr, ExprKind, Span};
use crate::types::Type;
use crate::value::Value;

const MAX_EXPR_DEPTH: usize = 5_000;

impl<'s> Checker<'s> {
    pub(super) fn expr(&mut self, e: &Expr, expected: Option<&Type>) -> (Ex, Type) {
        if self.tick(e.span) {
            return (ex(ExKind::Const(Value::Void), e.span), Type::Error);
        }
        self.depth += 1;
        let r = if self.depth > MAX_EXPR_DEPTH {
            if !std::mem::replace(&mut self.too_deep, true) {
                self.diags.push(
                    err(
                        e.span,
                        format!("expression nested more than {MAX_EXPR_DEPTH} levels deep"),
                    )
                    .with_note("split it: compute parts into variables, or sum an array in a loop"),
                );
            }
            (ex(ExKind::Const(Value::Void), e.span), Type::Error)
        } else {
            stacker::maybe_grow(
                crate::guard::STACK_RED_ZONE,
                crate::guard::STACK_GROWTH,
                || self.expr_inner(e, expected),
            )
        };
        self.depth -= 1;
        let (mut x, t) = r;
        // The IR keeps the type the node's result has, where the evaluator holds it plain.
        x.plain = PlainType::of(&t);
        (x, t)
    }

    fn expr_inner(&mut self, e: &Expr, expected: Option<&Type>) -> (Ex, Type) {
        let span = e.span;
        let k = |kind| ex(kind, span);
        match &e.kind {
            ExprKind::Int(n) => (k(ExKind::Const(Value::Int(*n))), Type::Int),
            ExprKind::Real(x) => (k(ExKind::Const(Value::Real(*x))), Type::Real),
            ExprKind::Str(s) => (k(ExKind::Const(Value::Str(s.clone()))), Type::String),
            ExprKind::Bool(b) => (k(ExKind::Const(Value::Bool(*b))), Type::Bool),
            ExprKind::Cycle => (k(ExKind::Const(Value::Cycle)), Type::Cycle),
            ExprKind::Error => (k(ExKind::Const(Value::Void)), Type::Error),
            ExprKind::Name(id) => self.name(id, expected),
            ExprKind::Tuple(items) => {
                let mut xs = Vec::new();
                for it in items {
                    let (x, t) = self.expr(it, Some(&Type::Real));
                    xs.push(self.coerce(x, &t, &Type::Real, it.span, "as a coordinate"));
                }
                let consts: Option<Vec<f64>> = xs
                    .iter()
                    .map(|x| match &x.kind {
                        ExKind::Const(v) => v.as_real(),
                        _ => None,
                    })
                    .collect();
                match (xs.len(), consts) {
                    (2, Some(c)) => (
                        k(ExKind::Const(Value::Pair(crate::algebra::Vec2::new(
                            c[0], c[1],
                        )))),
                        Type::Pair,
                    ),
                    (3, Some(c)) => (
                        k(ExKind::Const(Value::Triple(crate::algebra::Vec3::new(
                            c[0], c[1], c[2],
                        )))),
                        Type::Triple,
                    ),
                    (2, None) => {
                        let mut it = xs.into_iter();
                        let (a, b) = (it.next(), it.next());
                        match (a, b) {
                            (Some(a), Some(b)) => {
                                (k(ExKind::MakePair(Box::new(a), Box::new(b))), Type::Pair)
                            }
                            _ => (k(ExKind::Const(Value::Void)), Type::Error),
                        }
                    }
                    (3, None) => {
                        let mut it = xs.into_iter();
                        match (it.next(), it.next(), it.next()) {
                            (Some(a), Some(b), Some(c)) => (
                                k(ExKind::MakeTriple(Box::new(a), Box::new(b), Box::new(c))),
                                Type::Triple,
                            ),
                            _ => (k(ExKind::Const(Value::Void)), Type::Error),
                        }
                    }
                    (n, _) => {
                        self.diags.push(err(
                            span,
                            format!("a tuple has 2 (pair) or 3 (triple) coordinates, not {n}"),
                        ));
                        (k(ExKind::Const(Value::Void)), Type::Error)
                    }
                }
            }
            ExprKind::ArrayLit(items) => {
                let elem_expected = expected.and_then(|t| t.element()).cloned();
                let mut xs = Vec::new();
                for it in items {
                    xs.push(self.expr(it, elem_expected.as_ref()));
                }
                let elem = match &elem_expected {
                    Some(t) => t.clone(),
                    None => {
                        let mut acc: Option<Type> = None;
                        for (_, t) in &xs {
                            acc = Some(match acc {
                                None => t.clone(),
                                Some(a) => Type::arithmetic_join(&a, t).unwrap_or(a),
                            });
                        }
                        acc.unwrap_or(Type::Error)
                    }
                };
                let items = xs
                    .into_iter()
                    .zip(items)
                    .map(|((x, t), it)| self.coerce(x, &t, &elem, it.span, "as an array element"))
                    .collect();
                (k(ExKind::MakeArray(items)), Type::array(elem))
            }
            ExprKind::NewArray {
                elem,
                dims: _,
                sizes,
                init,
            } => {
                let full = Type::array(self.resolve_type(elem));
                if let Some(items) = init {
                    let fake = Expr {
                        kind: ExprKind::ArrayLit(items.clone()),
                        span,
                    };
                    let (x, t) = self.expr(&fake, Some(&full));
                    (
                        self.coerce(x, &t, &full, span, "as the initial value"),
                        full,
                    )
                } else {
                    let mut sz = Vec::new();
                    for s in sizes {
                        let (x, t) = self.expr(s, Some(&Type::Int));
                        sz.push(self.coerce(x, &t, &Type::Int, s.span, "as an array length"));
                    }
                    // The innermost sized level holds zeros of what remains.
                    let mut inner = full.clone();
                    for _ in 0..sz.len() {
                        inner = inner.element().cloned().unwrap_or(Type::Error);
                    }
                    // Struct elements start null (Asymptote leaves them unset).
                    let fill = match &inner {
                        Type::Struct(_) => Value::Null,
                        _ => match self.default_value(&inner, span).into_kind() {
                            ExKind::Const(v) => v,
                            _ => Value::array(vec![]),
                        },
                    };
                    if matches!(inner, Type::Array(_)) && !sz.is_empty() {
                        // `new real[n][]`: each row its own empty array.
                        sz.push(ex(ExKind::Const(Value::Int(0)), span));
                    }
                    (k(ExKind::NewArray { sizes: sz, fill }), full)
                }
            }
            ExprKind::New(t) => self.new_expr(t, span),
            ExprKind::Lambda(def) => {
                let sig = self.signature_of(def, "lambda".into());
                let c = self.function_body(def, &sig);
                (c, sig.function_type())
            }
            ExprKind::Unary(op, x) => self.unary(*op, x, span, expected),
            ExprKind::Binary(op, a, b) => self.binary_expr(*op, a, b, span, expected),
            ExprKind::Assign { op, target, value } => self.assign(*op, target, value, span),
            ExprKind::IncDec {
                increment,
                prefix,
                target,
            } => {
                let one = Expr {
                    kind: ExprKind::Int(1),
                    span,
                };
                let op = if *increment {
                    BinaryOp::Add
                } else {
                    BinaryOp::Sub
                };
                let (x, t) = self.assign(Some(op), target, &one, span);
                if !matches!(t, Type::Int | Type::Real | Type::Error) {
                    self.diags.push(err(
                        span,
                        format!("`++`/`--` apply to int and real variables, not {t}"),
                    ));
                }
                let x = match x.into_kind() {
                    ExKind::Update {
                        place, op, value, ..
                    } => k(ExKind::Update {
                        place,
                        op,
                        value,
                        yield_old: !prefix,
                    }),
                    ExKind::UpdateIndex {
                        array,
                        index,
                        op,
                        value,
                        ..
                    } => k(ExKind::UpdateIndex {
                        array,
                        index,
                        op,
                        value,
                        yield_old: !prefix,
                    }),
                    ExKind::UpdateStructField {
                        object,
                        slot,
                        name,
                        op,
                        value,
                        ..
                    } => k(ExKind::UpdateStructField {
                        object,
                        slot,
                        name,
                        op,
                        value,
                        yield_old: !prefix,
                    }),
                    other => k(other),
                };
                (x, t)
            }
            ExprKind::Ternary {
                cond,
                then,
                otherwise,
            } => {
                let c = self.cond(cond);
                let (a, at) = self.expr(then, expected);
                let (b, bt) = self.expr(otherwise, expected);
                let t = if at == bt {
                    at.clone()
                } else if let Some(j) = Type::arithmetic_join(&at, &bt) {
                    j
                } else if bt.widening_cost(&at).is_some() {
                    at.clone()
                } else if at.widening_cost(&bt).is_some() {
                    bt.clone()
                } else {
                    self.diags.push(err(
                        span,
                        format!("the branches of `? :` have types {at} and {bt}"),
                    ));
                    Type::Error
                };
                let a = self.coerce(a, &at, &t, then.span, "for this branch");
                let b = self.coerce(b, &bt, &t, otherwise.span, "for this branch");
                (k(ExKind::Ternary(Box::new(c), Box::new(a), Box::new(b))), t)
            }
            ExprKind::Call { callee, args } => self.call(callee, args, span),
            ExprKind::Cast {
                ty,
                args,
                parenthesised,
            } => self.cast(ty, args, *parenthesised, span),
            ExprKind::Slice { target, start, end } => {
                self.slice(target, start.as_deref(), end.as_deref(), span)
            }
            ExprKind::Index { target, index } => {
                let (a, at) = self.expr(target, None);
                let (i, it) = self.expr(index, Some(&Type::Int));
                let i = self.coerce(i, &it, &Type::Int, index.span, "as an index");
                let t = match &at {
                    Type::Array(e) => (**e).clone(),
                    Type::Error => Type::Error,
                    other => {
                        self.diags.push(err(
                            target.span,
                            format!("only arrays can be indexed, not {other}"),
                        ));
                        Type::Error
                    }
                };
                (
                    k(ExKind::Index {
                        array: Box::new(a),
                        index: Box::new(i),
                    }),
                    t,
                )
            }
            ExprKind::Field { target, field } => {
                if self.qualified_access(target, field) {
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                }
                if let Some(st) = self.struct_named(target) {
                    return self.static_member(&st, field, span);
                }
                let (x, t) = self.expr(target, None);
                if let Type::Struct(st) = &t {
                    return match self.struct_field(st, field) {
                        Some((slot, ft)) => (
                            k(ExKind::StructField {
                                object: Box::new(x),
                                slot,
                                name: field.name.clone(),
                            }),
                            ft,
                        ),
                        None => (x, Type::Error),
                    };
                }
                if let Type::Array(_) = t {
                    if &*field.name == "length" {
                        return (k(ExKind::ArrayLength(Box::new(x))), Type::Int);
                    }
                }
                if t == Type::Transform {
                    if let Some(call) = self.transform_field(x.clone(), &field.name, span) {
                        return (call, Type::Real);
                    }
                }
                match field_of(&t, &field.name).or_else(|| self.talk_field(&t, &field.name)) {
                    Some((f, ft)) => {
                        if let ExKind::Const(v) = &x.kind {
                            if let Ok(v) = crate::ops::field(v.clone(), f) {
                                return (k(ExKind::Const(v)), ft);
                            }
                        }
                        (k(ExKind::Field(Box::new(x), f)), ft)
                    }
                    None if t == Type::Error => (x, Type::Error),
                    None => {
                        self.diags.push(
                            err(field.span, format!("{t} has no field `{}`", field.name))
                                .with_note(fields_note(&t)),
                        );
                        (x, Type::Error)
                    }
                }
            }
        }
    }

    fn name(&mut self, id: &ast::Ident, expected: Option<&Type>) -> (Ex, Type) {
        let span = id.span;
        let groups = self.lookup(&id.name);
        let Some(first) = groups.first() else {
            if &*id.name == "null" {
                return (ex(ExKind::Const(Value::Null), span), Type::Null);
            }
            self.unknown_name(id);
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        };
        match first.first() {
            Some(Binding {
                meaning: Meaning::Field { st, slot },
                ty,
            }) => return (self.field_of_this(st, *slot, span), ty.clone()),
            Some(Binding {
                meaning: Meaning::Method { .. },
                ..
            }) => {
                self.diags.push(
                    err(span, format!("`{}` is a method: call it", id.name)).with_note(
                        "a method is no value of its own in DQ; wrap it in a function to pass it",
                    ),
                );
                return (ex(ExKind::Const(Value::Void), span), Type::Error);
            }
            _ => {}
        }
        // A variable shadows everything outside its scope.
        if let Some(b) = first
            .iter()
            .find(|b| matches!(b.meaning, Meaning::Var { .. }))
        {
            if let Meaning::Var { level, slot, boxed } = b.meaning {
                let p = self.resolve_place(level, slot, boxed, span);
                return (ex(ExKind::Load(p), span), b.ty.clone());
            }
        }
        let funcs: Vec<Binding> = groups
            .iter()
            .flatten()
            .filter(|b| {
                matches!(
                    b.meaning,
                    Meaning::Function { .. } | Meaning::Builtin { .. }
                )
            })
            .cloned()
            .collect();
        if funcs.is_empty() {
            self.diags
                .push(err(span, format!("`{}` is a type, not a value", id.name)));
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        }
        let chosen = match expected {
            Some(t @ Type::Function(_)) => funcs.iter().find(|b| &b.ty == t).cloned(),
            _ if funcs.len() == 1 => funcs.first().cloned(),
            _ => None,
        };
        match chosen {
            Some(b) if b.ty.has_var() => {
                self.diags.push(err(
                    span,
                    format!(
                        "the generic built-in `{}` can only be called, not taken as a value",
                        id.name
                    ),
                ));
                (ex(ExKind::Const(Value::Void), span), Type::Error)
            }
            Some(b) => (self.function_value(&b, span), b.ty),
            None => {
                let mut d = err(
                    span,
                    format!(
                        "`{}` has {} overloads; which one is meant here is unclear",
                        id.name,
                        funcs.len()
                    ),
                );
                d = d.with_note(
                    "give the expected function type, e.g. `typedef real F(real); F f = sin;`",
                );
                self.diags.push(d);
                (ex(ExKind::Const(Value::Void), span), Type::Error)
            }
        }
    }

    pub(super) fn function_value(&mut self, b: &Binding, span: Span) -> Ex {
        match &b.meaning {
            Meaning::Function {
                level, slot, boxed, ..
            } => {
                let p = self.resolve_place(*level, *slot, *boxed, span);
                ex(ExKind::Load(p), span)
            }
            Meaning::Builtin { id, .. } => ex(ExKind::BuiltinValue(*id), span),
            Meaning::Var { level, slot, boxed } => {
                let p = self.resolve_place(*level, *slot, *boxed, span);
                ex(ExKind::Load(p), span)
            }
            Meaning::Field { st, slot } => self.field_of_this(st, *slot, span),
            Meaning::Type | Meaning::Struct { .. } | Meaning::Method { .. } => {
                ex(ExKind::Const(Value::Void), span)
            }
        }
    }
}

/// The fields a value of type `t` has, for completion.
pub fn field_names(t: &Type) -> Vec<&'static str> {
    const NAMES: [&str; 14] = [
        "x",
        "y",
        "z",
        "w",
        "a",
        "b",
        "q",
        "qo",
        "Q0",
        "Q1",
        "Q2",
        "Q3",
        "keepAspect",
        "length",
    ];
    let array = matches!(t, Type::Array(_));
    NAMES
        .into_iter()
        .filter(|n| field_of(t, n).is_some() || (array && *n == "length"))
        .collect()
}

pub(super) fn field_of(t: &Type, name: &str) -> Option<(Field, Type)> {
    use Type::*;
    Some(match (t, name) {
        (Pair, "x") => (Field::X, Real),
        (Pair, "y") => (Field::Y, Real),
        (Triple, "x") => (Field::X, Real),
        (Triple, "y") => (Field::Y, Real),
        (Triple, "z") => (Field::Z, Real),
        (Dual, "a") => (Field::A, Real),
        (Dual, "b") => (Field::B, Real),
        (Quat, "w") => (Field::W, Real),
        (Quat, "x") => (Field::X, Real),
        (Quat, "y") => (Field::Y, Real),
        (Quat, "z") => (Field::Z, Real),
        (DualQuat, "q") => (Field::Q, Quat),
        (DualQuat, "qo") => (Field::Qo, Quat),
        (DualQuat, "Q0") => (Field::DualComponent(0), Dual),
        (DualQuat, "Q1") => (Field::DualComponent(1), Dual),
        (DualQuat, "Q2") => (Field::DualComponent(2), Dual),
        (DualQuat, "Q3") => (Field::DualComponent(3), Dual),
        (Picture, "keepAspect") => (Field::KeepAspect, Bool),
        _ => return None,
    })
}

pub(super) fn fields_note(t: &Type) -> String {
    match t {
        Type::Pair => "a pair has .x and .y".into(),
        Type::Triple => "a triple has .x, .y and .z".into(),
        Type::Dual => "a dual has .a (real part) and .b (dual part)".into(),
        Type::Quat => "a quat has .w, .x, .y and .z".into(),
        Type::DualQuat => "a dualquat has .q, .qo (quats) and .Q0 … .Q3 (duals)".into(),
        Type::Array(_) => "an array has .length, .push(x), .pop() and .append(b)".into(),
        Type::Picture => "a picture has .keepAspect".into(),
        Type::Transform => "a transform has .x, .y, .xx, .xy, .yx and .yy (read only)".into(),
        other => format!("{other} has no fields"),
    }
}
