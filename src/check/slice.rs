//! Asymptote's slices `a[i:j]`, `a[i:]`, `a[:j]`, `a[:]`: typed here, carried out by the
//! hidden built-ins `__slice(a, i, j)` and `__slice_from(a, i)` (src/stdlib/arrays.rs).

use super::ir::{Ex, ExKind};
use super::{err, ex, Checker};
use crate::syntax::ast::{Expr, Span};
use crate::types::Type;
use crate::value::Value;

impl<'s> Checker<'s> {
    pub(super) fn slice(
        &mut self,
        target: &Expr,
        start: Option<&Expr>,
        end: Option<&Expr>,
        span: Span,
    ) -> (Ex, Type) {
        let (a, at) = self.expr(target, None);
        let mut args = vec![a];
        for bound in [start, end].into_iter().flatten() {
            let (i, it) = self.expr(bound, Some(&Type::Int));
            args.push(self.coerce(i, &it, &Type::Int, bound.span, "as a slice bound"));
        }
        if start.is_none() {
            args.insert(1, ex(ExKind::Const(Value::Int(0)), span));
        }
        let t = match &at {
            Type::Array(_) | Type::Error => at.clone(),
            other => {
                self.diags.push(err(
                    target.span,
                    format!("only arrays can be sliced, not {other}"),
                ));
                return (ex(ExKind::Const(Value::Void), span), Type::Error);
            }
        };
        let name = if end.is_some() {
            "__slice"
        } else {
            "__slice_from"
        };
        match self.session.library.id(name) {
            Some(id) => (ex(ExKind::CallBuiltin { id, args }, span), t),
            None => {
                self.diags
                    .push(err(span, "internal error: the library has no slices"));
                (ex(ExKind::Const(Value::Void), span), Type::Error)
            }
        }
    }
}
