//! Implicit widening: the conversion steps from one type to another, folded on constants.

use super::ir::{Conversion, Ex, ExKind};
use super::{err, ex, Checker};
use crate::syntax::ast::Span;
use crate::types::Type;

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
        match conversions(from, to) {
            Some(steps) => {
                let mut x = x;
                for c in steps {
                    // A constant converts now, unless converting it fails (reported at run time).
                    let folded = match &x.kind {
                        ExKind::Const(v) => crate::eval::convert(c, v.clone()).ok(),
                        _ => None,
                    };
                    let s = x.span;
                    x = match folded {
                        Some(v) => ex(ExKind::Const(v), s),
                        None => ex(ExKind::Convert(c, Box::new(x)), s),
                    };
                }
                x
            }
            None => {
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

/// The widening steps from one type to another.
fn conversions(from: &Type, to: &Type) -> Option<Vec<Conversion>> {
    use Conversion::*;
    use Type::*;
    Some(match (from, to) {
        (a, b) if a == b => vec![],
        (Int, Real) => vec![IntToReal],
        (Int, Dual) => vec![IntToReal, RealToDual],
        (Int, Quat) => vec![IntToReal, RealToQuat],
        (Int, DualQuat) => vec![IntToReal, RealToDual, DualToDualQuat],
        (Real, Dual) => vec![RealToDual],
        (Real, Quat) => vec![RealToQuat],
        (Real, DualQuat) => vec![RealToDual, DualToDualQuat],
        (Dual, DualQuat) => vec![DualToDualQuat],
        (Quat, DualQuat) => vec![QuatToDualQuat],
        (Triple, Quat) => vec![TripleToQuat],
        (Triple, DualQuat) => vec![TripleToQuat, QuatToDualQuat],
        (Pair, Path) => vec![PairToPath],
        (Triple, Path3) => vec![TripleToPath3],
        _ => return None,
    })
}

/// Like [`Type::widening_cost`], but an array literal converts element by element.
pub(super) fn literal_cost(x: &Ex, from: &Type, to: &Type) -> Option<u32> {
    if let (ExKind::MakeArray(items), Type::Array(target)) = (&x.kind, to) {
        let elem = from.element().cloned().unwrap_or(Type::Error);
        if items.is_empty() {
            return Some(0);
        }
        return items
            .iter()
            .map(|it| literal_cost(it, &elem, target))
            .try_fold(0, |acc, c| Some(acc.max(c?)));
    }
    from.widening_cost(to)
}
