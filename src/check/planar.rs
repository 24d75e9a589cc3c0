//! Asymptote's 2-D `transform` in expressions: `t * u`, `t * z` and `t * g` become calls of
//! the library's hidden `__transform_mul` overloads, and a `transform` written by `write` is
//! first turned into asy's text `(x,y,xx,xy,yx,yy)` by `__transform_text` (a transform is
//! held as a `transform3` at run time, see `render::planar`, so its type decides the text);
//! its fields `t.x` … `t.yy` are read by `__transform_field`.

use super::calls::ArgVal;
use super::ir::ExKind;
use super::scope::Meaning;
use super::{ex, Checker};
use crate::runtime::Library;
use crate::syntax::ast::{self, BinaryOp, Expr, ExprKind};
use crate::types::Type;

/// The hidden built-in `name` whose parameters are exactly `params`.
fn hidden(library: &Library, name: &str, params: &[&Type]) -> Option<u32> {
    library
        .entries
        .iter()
        .position(|e| {
            &*e.sig.name == name
                && e.sig.params.len() == params.len()
                && e.sig.params.iter().zip(params).all(|(p, t)| &p.ty == *t)
        })
        .map(|i| i as u32)
}

impl<'s> Checker<'s> {
    /// `t * x` for a transform t and a transform, pair or path x: the built-in that does it
    /// and the result's type.
    pub(super) fn planar_operator(
        &self,
        op: BinaryOp,
        lt: &Type,
        rt: &Type,
    ) -> Option<(u32, Type)> {
        if op != BinaryOp::Mul || *lt != Type::Transform {
            return None;
        }
        if !matches!(rt, Type::Transform | Type::Pair | Type::Path) {
            return None;
        }
        hidden(self.session.library, "__transform_mul", &[lt, rt]).map(|id| (id, rt.clone()))
    }

    /// `t.x`, `t.y`, `t.xx`, `t.xy`, `t.yx`, `t.yy` of a transform t (asy's read-only
    /// fields: the map is (x + xx·u + xy·v, y + yx·u + yy·v)); `None` for another name.
    pub(super) fn transform_field(
        &self,
        t: super::ir::Ex,
        name: &str,
        span: ast::Span,
    ) -> Option<super::ir::Ex> {
        let index = ["x", "y", "xx", "xy", "yx", "yy"]
            .iter()
            .position(|&f| f == name)?;
        let id = hidden(
            self.session.library,
            "__transform_field",
            &[&Type::Transform, &Type::Int],
        )?;
        let i = ex(ExKind::Const(crate::value::Value::Int(index as i64)), span);
        Some(ex(
            ExKind::CallBuiltin {
                id,
                args: vec![t, i],
            },
            span,
        ))
    }

    /// The arguments of the library's `write` with each `transform` in asy's text.
    pub(super) fn written_transforms(
        &self,
        callee: &Expr,
        args: &mut [(Option<ast::Ident>, ArgVal, ast::Span)],
    ) {
        let ExprKind::Name(id) = &callee.kind else {
            return;
        };
        // The library's `write` only: a script's own may take a transform as it is.
        let library = self
            .lookup("write")
            .iter()
            .flatten()
            .all(|b| matches!(&b.meaning, Meaning::Builtin { .. }));
        if &*id.name != "write" || !library {
            return;
        }
        let Some(text) = hidden(
            self.session.library,
            "__transform_text",
            &[&Type::Transform],
        ) else {
            return;
        };
        for (_, arg, span) in args.iter_mut() {
            if let ArgVal::Ready(x, Type::Transform) = arg {
                let call = ex(
                    ExKind::CallBuiltin {
                        id: text,
                        args: vec![x.clone()],
                    },
                    *span,
                );
                *arg = ArgVal::Ready(call, Type::String);
            }
        }
    }
}
