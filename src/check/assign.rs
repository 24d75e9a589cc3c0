//! Assignment and compound assignment to variables, array elements and fields.

use super::expressions::field_of;
use super::ir::{BinOp, Ex, ExKind, Field, Place};
use super::scope::{Binding, Meaning};
use super::{err, ex, Checker};
use crate::syntax::ast::{self, BinaryOp, Expr, ExprKind, Span};
use crate::types::Type;
use crate::value::Value;

impl<'s> Checker<'s> {
    /// The variable that `id = …` or `id.field = …` stores into: its place and type, or `None`
    /// once it is reported that `id` is unknown or names no variable (a function, a type).
    fn assigned_var(&mut self, id: &ast::Ident) -> Option<(Place, Type)> {
        let groups = self.lookup(&id.name);
        let var = groups.first().and_then(|g| {
            g.iter()
                .find(|b| matches!(b.meaning, Meaning::Var { .. }))
                .cloned()
        });
        let Some(Binding {
            meaning: Meaning::Var { level, slot, boxed },
            ty,
        }) = var
        else {
            if groups.is_empty() {
                self.unknown_name(id);
            } else {
                self.diags.push(err(
                    id.span,
                    format!("`{}` is not a variable and cannot be assigned", id.name),
                ));
            }
            return None;
        };
        Some((self.resolve_place(level, slot, boxed, id.span), ty))
    }

    /// Whether `e` is a name of a variable of a value type (not a struct), whose fields are
    /// stored into the variable itself.
    fn names_plain_variable(&self, e: &Expr) -> bool {
        let ExprKind::Name(id) = &e.kind else {
            return false;
        };
        let groups = self.lookup(&id.name);
        let var = groups
            .first()
            .and_then(|g| g.iter().find(|b| matches!(b.meaning, Meaning::Var { .. })));
        var.is_none_or(|b| !matches!(b.ty, Type::Struct(_)))
    }

    pub(super) fn assign(
        &mut self,
        op: Option<BinaryOp>,
        target: &Expr,
        value: &Expr,
        span: Span,
    ) -> (Ex, Type) {
        let k = |kind| ex(kind, span);
        if let Some(bop) = op {
            if let Some(desugared) = self.compound_on_struct(bop, target, value, span) {
                return desugared;
            }
        }
        match &target.kind {
            ExprKind::Name(id) => {
                if let Some(Binding {
                    meaning: Meaning::Field { st, .. },
                    ..
                }) = self.lookup(&id.name).first().and_then(|g| g.first())
                {
                    let this = self.this_value(id.span);
                    return self.assign_struct_field(op, (this, st.clone()), id, value, span);
                }
                let Some((place, ty)) = self.assigned_var(id) else {
                    let _ = self.expr(value, None);
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                };
                match op {
                    None => {
                        let (v, vt) = self.expr(value, Some(&ty));
                        let v = self.coerce(v, &vt, &ty, value.span, "in this assignment");
                        (k(ExKind::Store(place, Box::new(v))), ty)
                    }
                    Some(op) => {
                        let (bop, v) = self.compound(op, &ty, value, span);
                        (
                            k(ExKind::Update {
                                place,
                                op: bop,
                                value: Box::new(v),
                                yield_old: false,
                            }),
                            ty,
                        )
                    }
                }
            }
            ExprKind::Index { target: arr, index } => {
                let (a, at) = self.expr(arr, None);
                let (i, it) = self.expr(index, Some(&Type::Int));
                let i = self.coerce(i, &it, &Type::Int, index.span, "as an index");
                let elem = match &at {
                    Type::Array(e) => (**e).clone(),
                    Type::Error => Type::Error,
                    other => {
                        self.diags.push(err(
                            arr.span,
                            format!("only arrays can be indexed, not {other}"),
                        ));
                        Type::Error
                    }
                };
                match op {
                    None => {
                        let (v, vt) = self.expr(value, Some(&elem));
                        let v = self.coerce(v, &vt, &elem, value.span, "in this assignment");
                        (
                            k(ExKind::StoreIndex {
                                array: Box::new(a),
                                index: Box::new(i),
                                value: Box::new(v),
                            }),
                            elem,
                        )
                    }
                    Some(op) => {
                        let (bop, v) = self.compound(op, &elem, value, span);
                        (
                            k(ExKind::UpdateIndex {
                                array: Box::new(a),
                                index: Box::new(i),
                                op: bop,
                                value: Box::new(v),
                                yield_old: false,
                            }),
                            elem,
                        )
                    }
                }
            }
            ExprKind::Field {
                target: inner,
                field,
            } => {
                if let Some(st) = self.struct_named(inner) {
                    return self.assign_static(op, &st, field, value, span);
                }
                if !self.names_plain_variable(inner) {
                    let (object, ot) = self.expr(inner, None);
                    match ot {
                        Type::Struct(st) => {
                            return self.assign_struct_field(op, (object, st), field, value, span)
                        }
                        Type::Error => {
                            let _ = self.expr(value, None);
                            return (k(ExKind::Const(Value::Void)), Type::Error);
                        }
                        _ => {}
                    }
                }
                let ExprKind::Name(id) = &inner.kind else {
                    self.diags.push(err(
                        target.span,
                        "only a field of a variable can be assigned (`P.x = 1`)",
                    ));
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                };
                let Some((place, ty)) = self.assigned_var(id) else {
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                };
                let Some((f, ft)) = field_of(&ty, &field.name)
                    .filter(|(f, _)| !matches!(f, Field::DualComponent(_) | Field::DualParameter))
                else {
                    let e = err(
                        field.span,
                        format!("{ty} has no assignable field `{}`", field.name),
                    );
                    // asy: "virtual field is read-only".
                    let e = if ty == Type::Transform {
                        e.with_note(super::expressions::fields_note(&ty))
                    } else {
                        e
                    };
                    self.diags.push(e);
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                };
                if op.is_some() {
                    self.diags.push(err(
                        span,
                        "compound assignment to a field is not supported; write `P.x = P.x + 1`",
                    ));
                }
                let (v, vt) = self.expr(value, Some(&ft));
                let v = self.coerce(v, &vt, &ft, value.span, "in this assignment");
                (
                    k(ExKind::StoreField {
                        place,
                        field: f,
                        value: Box::new(v),
                    }),
                    ft,
                )
            }
            _ => {
                self.diags.push(
                    err(target.span, "this cannot be assigned to")
                        .with_note("assign to a variable, an array element or a field"),
                );
                let _ = self.expr(value, None);
                (k(ExKind::Const(Value::Void)), Type::Error)
            }
        }
    }

    /// `a op= b` on a struct `a` is `a = a op b` (with the user's operator, as in Asymptote),
    /// when `a` is a target that reads the same twice: a variable, or fields and elements of
    /// one at plain indices.
    fn compound_on_struct(
        &mut self,
        op: BinaryOp,
        target: &Expr,
        value: &Expr,
        span: Span,
    ) -> Option<(Ex, Type)> {
        fn plain(e: &Expr) -> bool {
            match &e.kind {
                ExprKind::Name(_) | ExprKind::Int(_) => true,
                ExprKind::Field { target, .. } => plain(target),
                ExprKind::Index { target, index } => plain(target) && plain(index),
                _ => false,
            }
        }
        if !matches!(
            target.kind,
            ExprKind::Name(_) | ExprKind::Field { .. } | ExprKind::Index { .. }
        ) {
            return None;
        }
        // The target's type, its diagnostics left to the real check below.
        let before = self.diags.len();
        let (_, t) = self.expr(target, None);
        self.diags.truncate(before);
        if !matches!(t, Type::Struct(_)) {
            return None;
        }
        if !plain(target) {
            self.diags.push(err(
                target.span,
                format!("`{}=` on a struct needs a variable, a field or an element at a plain index", op.symbol()),
            ).with_note(format!("write `x = x {} y` with the target named once in a variable", op.symbol())));
            return Some((ex(ExKind::Const(Value::Void), span), Type::Error));
        }
        let combined = Expr {
            kind: ExprKind::Binary(op, Box::new(target.clone()), Box::new(value.clone())),
            span,
        };
        Some(self.assign(None, target, &combined, span))
    }

    /// `target op= value`: the operation and the right operand widened for it.
    pub(super) fn compound(
        &mut self,
        op: BinaryOp,
        target_ty: &Type,
        value: &Expr,
        span: Span,
    ) -> (BinOp, Ex) {
        let placeholder = ex(ExKind::Const(Value::Void), span);
        let r = self.expr(value, None);
        // The operation is stored as DQ's own (the talk's library's operators are calls).
        self.dq_operators_only = true;
        let (e, t) = self.binary(
            op,
            (placeholder, target_ty.clone()),
            r,
            span,
            span,
            value.span,
        );
        self.dq_operators_only = false;
        if t != Type::Error && *target_ty != Type::Error && &t != target_ty {
            self.diags.push(err(
                span,
                format!(
                    "`{}=` would make {t}, which cannot be stored in {target_ty}",
                    op.symbol()
                ),
            ));
        }
        match e.into_kind() {
            ExKind::Binary(bop, l, r)
            | ExKind::Unboxed(_, bop, l, r)
            | ExKind::Inline(_, bop, l, r)
                if matches!(l.kind, ExKind::Const(Value::Void)) =>
            {
                (bop, *r)
            }
            _ => {
                if t != Type::Error && *target_ty != Type::Error {
                    self.diags.push(err(
                        span,
                        format!("`{}=` cannot be applied to {target_ty}", op.symbol()),
                    ));
                }
                (BinOp::Add, ex(ExKind::Const(Value::Void), span))
            }
        }
    }
}
