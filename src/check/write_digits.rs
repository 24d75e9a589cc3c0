//! `write(x, …, digits=n)`: each argument rounded to n decimal places before it is printed
//! (the hidden built-in `__write_digits` around each), for the library's `write` only.

use super::calls::ArgVal;
use super::ir::{Ex, ExKind};
use super::scope::Meaning;
use super::{err, ex, Checker};
use crate::syntax::ast::{self, Expr, ExprKind, Span};
use crate::types::Type;

impl<'s> Checker<'s> {
    /// The arguments of a call of the library's `write` without its `digits=`, and that
    /// argument; `None` when the call is no such one.
    pub(super) fn write_digits(
        &mut self,
        callee: &Expr,
        args: &[ast::Arg],
    ) -> Option<(Vec<ast::Arg>, ast::Arg)> {
        let ExprKind::Name(id) = &callee.kind else {
            return None;
        };
        let named = |a: &ast::Arg| a.name.as_ref().is_some_and(|n| &*n.name == "digits");
        if &*id.name != "write" || !args.iter().any(named) {
            return None;
        }
        let builtin_only = self
            .lookup("write")
            .iter()
            .flatten()
            .all(|b| matches!(&b.meaning, Meaning::Builtin { .. }));
        if !builtin_only {
            return None;
        }
        let mut rest = args.to_vec();
        let at = rest.iter().position(named)?;
        let digits = rest.remove(at);
        if let Some(again) = rest.iter().find(|a| named(a)) {
            let span = again.name.as_ref().map_or(again.value.span, |n| n.span);
            self.diags.push(
                err(span, "`digits` is given twice")
                    .with_secondary(digits.value.span, "first here"),
            );
            rest.retain(|a| !named(a));
        }
        Some((rest, digits))
    }

    /// Wraps each checked argument of `write` in the rounding to `digits` decimals; the
    /// argument keeps its type (rounding changes no type).
    pub(super) fn round_write_args(
        &mut self,
        digits: &ast::Arg,
        args: &mut [(Option<ast::Ident>, ArgVal, Span)],
    ) {
        let Some(id) = self.session.library.id("__write_digits") else {
            return;
        };
        let (d, t) = self.expr(&digits.value, Some(&Type::Int));
        let d = self.coerce(d, &t, &Type::Int, digits.value.span, "as digits");
        for (_, arg, span) in args.iter_mut() {
            if let ArgVal::Ready(x, _) = arg {
                let inner =
                    std::mem::replace(x, ex(ExKind::Const(crate::value::Value::Void), *span));
                *x = round(id, inner, d.clone(), *span);
            }
        }
    }
}

fn round(id: u32, x: Ex, digits: Ex, span: Span) -> Ex {
    ex(
        ExKind::CallBuiltin {
            id,
            args: vec![x, digits],
        },
        span,
    )
}
