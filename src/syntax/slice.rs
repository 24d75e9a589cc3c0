//! What stands between the brackets of a postfix `[…]`: an index `a[i]` or Asymptote's slice
//! `a[i:j]`, `a[i:]`, `a[:j]`, `a[:]` (either bound may be left out).

use super::ast::{Expr, ExprKind, Span};

/// The contents of `[…]` after an operand.
#[derive(Clone, Debug)]
pub(crate) enum Subscript {
    Index(Expr),
    Slice(Option<Expr>, Option<Expr>),
}

impl Subscript {
    /// The expression of `target` subscripted so, spanning `span`.
    pub(crate) fn apply(self, target: Expr, span: Span) -> Expr {
        let kind = match self {
            Subscript::Index(i) => ExprKind::Index {
                target: Box::new(target),
                index: Box::new(i),
            },
            Subscript::Slice(start, end) => ExprKind::Slice {
                target: Box::new(target),
                start: start.map(Box::new),
                end: end.map(Box::new),
            },
        };
        Expr { kind, span }
    }
}
