//! The talk's Asymptote library, recognised by file name: `import ".../dual.asy" as dual;`
//! (and quaternion.asy, dualquaternion.asy) binds the library's names, implemented in
//! the library's talk sections, beside the prelude's; and the library's casts as
//! overload resolution ranks them.
//!
//! The library's functions join the prelude's overloads of their names (so `sqrt(2.0)` is
//! still the real square root, as in `asy`, where an exact match beats a cast), and hide the
//! prelude's overloads that take the same types (`conj(dualquat)` becomes the library's Q†).
//! Their arguments convert only as `asy` converts them with the library loaded: int to real,
//! real to Dual, triple to Quaternion and back.

use super::calls::ArgVal;
use super::ir::{Ex, ExKind};
use super::overloads::Cost;
use super::scope::{Binding, Meaning};
use super::session::Undo;
use super::{err, Checker};
use crate::runtime::{Entry, TalkModule};
use crate::signature::Signature;
use crate::syntax::ast::{self, BinaryOp, Expr, ExprKind};
use crate::types::Type;
use std::rc::Rc;

/// The rank of the library's implicit cast of a Quaternion to a triple: below every widening
/// of DQ's (whose chains cost at most 3 an argument), so that it decides only where nothing
/// else fits.
const QUAT_TO_POINT_COST: Cost = 1 << 32;

impl<'s> Checker<'s> {
    /// Whether this file of the talk's library has been imported.
    pub(super) fn talk_imported(&self, m: TalkModule) -> bool {
        self.session.talk & m.bit() != 0
    }

    /// Binds the names of a file of the talk's library (and of the files it imports).
    pub(super) fn import_talk(&mut self, module: TalkModule) {
        for &m in module.brings() {
            if self.talk_imported(m) {
                continue;
            }
            self.session.talk |= m.bit();
            let (name, ty) = m.type_name();
            self.change_prelude(name, |list| {
                list.push(Binding {
                    meaning: Meaning::Type,
                    ty,
                })
            });
            let library = self.session.library;
            for (id, entry) in library.entries.iter().enumerate() {
                if entry.module != Some(m) || entry.sig.name.starts_with("__") {
                    continue;
                }
                let sig = entry.sig.clone();
                let binding = Binding {
                    ty: sig.function_type(),
                    meaning: Meaning::Builtin {
                        id: id as u32,
                        sig: sig.clone(),
                    },
                };
                self.change_prelude(&sig.name, |list| {
                    list.retain(|b| !hidden_by(&library.entries, b, &sig));
                    list.push(binding);
                });
            }
        }
    }

    /// Changes the prelude's bindings of `name`, logged so that a failed check undoes it.
    fn change_prelude(&mut self, name: &str, change: impl FnOnce(&mut Vec<Binding>)) {
        let name: Rc<str> = name.into();
        let logging = self.session.logging();
        let names = &mut self.session.scopes[0].names;
        let list = names.entry(name.clone()).or_default();
        if logging {
            let old = list.clone();
            self.session.undo.push(Undo::Prelude(name, old));
        }
        change(list);
    }

    /// Whether a binding is one of the talk's library.
    pub(super) fn is_talk(&self, b: &Binding) -> bool {
        match b.meaning {
            Meaning::Builtin { id, .. } => self
                .session
                .library
                .entries
                .get(id as usize)
                .is_some_and(|e| e.module.is_some()),
            _ => false,
        }
    }

    /// The cost of passing an argument to a parameter of one of the library's functions:
    /// the conversions `asy` makes with the library loaded; `write` takes its types exactly
    /// (asy's own `write` takes the others).
    pub(super) fn talk_arg_cost(&self, arg: &ArgVal, to: &Type, exact: bool) -> Option<Cost> {
        match arg {
            ArgVal::Ready(x, from) => talk_literal_cost(x, from, to, exact),
            ArgVal::Overloads(bs, _, _) => bs.iter().any(|b| &b.ty == to).then_some(0),
        }
    }

    /// The cost of the library's implicit cast from `from` to `to` where DQ has no widening:
    /// a Quaternion to a triple, once quaternion.asy is imported.
    /// Whether a match of this cost used the library's Quaternion-to-triple cast (see
    /// [`Cost`]: widenings never reach the unit of a cast).
    pub(super) fn through_talk_cast(&self, cost: Cost) -> bool {
        cost >= QUAT_TO_POINT_COST
    }

    pub(super) fn talk_cast_cost(&self, from: &Type, to: &Type) -> Option<Cost> {
        (*from == Type::Quat && *to == Type::Triple && self.talk_imported(TalkModule::Quaternion))
            .then_some(QUAT_TO_POINT_COST)
    }

    /// The library's operator for `op` on operands of these types, if the library defines
    /// one (once imported) and an operand is one of its types: the built-in's id, its two
    /// parameter types and its result. The library's operators compute as the library does
    /// (`Quaternion * real` scales each component, `Quaternion / Quaternion` is
    /// q1·(conj(q2)/abs2(q2)), …), so results agree with asy's to the last digit and the sign
    /// of zero. A tie, or no candidate, leaves the operation to DQ.
    pub(super) fn talk_operator(
        &self,
        op: BinaryOp,
        lt: &Type,
        rt: &Type,
    ) -> Option<(u32, Type, Type, Type)> {
        let library_type = |t: &Type| matches!(t, Type::Dual | Type::Quat | Type::DualQuat);
        if self.session.talk == 0
            || self.dq_operators_only
            || !(library_type(lt) || library_type(rt))
        {
            return None;
        }
        let name = match op {
            BinaryOp::Add => "__talk_add",
            BinaryOp::Sub => "__talk_sub",
            BinaryOp::Mul => "__talk_mul",
            BinaryOp::Div => "__talk_div",
            BinaryOp::Pow => "__talk_pow",
            _ => return None,
        };
        let mut best: Option<(u32, Cost)> = None;
        let mut tied = false;
        for (id, e) in self.session.library.entries.iter().enumerate() {
            let imported = e.module.is_some_and(|m| self.talk_imported(m));
            if !imported || &*e.sig.name != name {
                continue;
            }
            let [p0, p1] = &e.sig.params[..] else {
                continue;
            };
            let (Some(c0), Some(c1)) = (talk_cost(lt, &p0.ty, false), talk_cost(rt, &p1.ty, false))
            else {
                continue;
            };
            let cost = c0.saturating_add(c1);
            match best {
                Some((_, c)) if c < cost => {}
                Some((_, c)) if c == cost => tied = true,
                _ => {
                    best = Some((id as u32, cost));
                    tied = false;
                }
            }
        }
        let (id, _) = best.filter(|_| !tied)?;
        let sig = &self.session.library.entries[id as usize].sig;
        Some((
            id,
            sig.params[0].ty.clone(),
            sig.params[1].ty.clone(),
            sig.ret.clone(),
        ))
    }

    /// `lib.name`, `lib` the `as` name of an import (and no variable): Asymptote's qualified
    /// access, which DQ does not support; reported here. True if it was.
    pub(super) fn qualified_access(&mut self, target: &Expr, field: &ast::Ident) -> bool {
        let ExprKind::Name(id) = &target.kind else {
            return false;
        };
        if !self.session.import_aliases.contains(&id.name) {
            return false;
        }
        let variable = self
            .lookup(&id.name)
            .first()
            .is_some_and(|g| g.iter().any(|b| matches!(b.meaning, Meaning::Var { .. })));
        if variable {
            return false;
        }
        self.diags.push(
            err(
                target.span.to(field.span),
                format!(
                    "`{}.{}`: access through the `as` name of an import is not supported by DQ",
                    id.name, field.name
                ),
            )
            .with_note(format!(
                "the imported names are in scope unqualified: write `{}`",
                field.name
            )),
        );
        true
    }

    /// `.p` of a Dual, once dual.asy is imported.
    pub(super) fn talk_field(&self, t: &Type, name: &str) -> Option<(super::ir::Field, Type)> {
        (*t == Type::Dual && name == "p" && self.talk_imported(TalkModule::Dual))
            .then_some((super::ir::Field::DualParameter, Type::Real))
    }
}

/// Whether the library's `sig` hides a prelude binding of its name: one that takes the same
/// parameter types, and DQ's `approx_equal` of reals (of triples), which `asy` resolves to the
/// library's of Duals (of Quaternions) through its casts, with its default tolerance.
fn hidden_by(entries: &[Entry], b: &Binding, sig: &Signature) -> bool {
    let Meaning::Builtin { id, sig: old } = &b.meaning else {
        return false;
    };
    if entries.get(*id as usize).is_none_or(|e| e.module.is_some()) {
        return false;
    }
    let types = |s: &Signature| s.params.iter().map(|p| p.ty.clone()).collect::<Vec<_>>();
    if types(old) == types(sig) {
        return true;
    }
    let first = |s: &Signature| s.params.first().map(|p| p.ty.clone());
    &*sig.name == "approx_equal"
        && matches!(
            (first(sig), first(old)),
            (Some(Type::Dual), Some(Type::Real)) | (Some(Type::Quat), Some(Type::Triple))
        )
}

/// The cost of `asy`'s conversion, with the library loaded, from `from` to `to`.
fn talk_cost(from: &Type, to: &Type, exact: bool) -> Option<Cost> {
    use Type::*;
    if from == to || *from == Error || *to == Error {
        return Some(0);
    }
    if exact {
        return None;
    }
    Some(match (from, to) {
        (Int, Real) | (Real, Dual) | (Triple, Quat) => 1,
        (Int, Dual) => 2,
        (Quat, Triple) => QUAT_TO_POINT_COST,
        _ => return None,
    })
}

/// [`talk_cost`], an array literal element by element.
fn talk_literal_cost(x: &Ex, from: &Type, to: &Type, exact: bool) -> Option<Cost> {
    if let (ExKind::MakeArray(items), Type::Array(target)) = (&x.kind, to) {
        let elem = from.element().cloned().unwrap_or(Type::Error);
        return items
            .iter()
            .map(|it| talk_literal_cost(it, &elem, target, exact))
            .try_fold(0, |acc, c| Some(acc.max(c?)));
    }
    talk_cost(from, to, exact)
}
