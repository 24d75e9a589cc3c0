//! Generic built-ins: a signature of the table may use the type variable `T`
//! (`T[] reverse(T[] a)`). Each call binds `T` from the types of its arguments and matches the
//! signature made concrete, so the result type, the coercions of the arguments and the errors
//! are those of an ordinary overload.

use super::calls::ArgVal;
use super::Checker;
use crate::signature::{ParamSig, Signature};
use crate::syntax::ast::{self, Span};
use crate::types::Type;
use std::rc::Rc;

/// The note of a call no generic candidate matches.
pub(super) const GENERIC_NOTE: &str =
    "`T` stands for one type, bound by the arguments; an array variable does not widen (an `int[]` is no `real[]`)";

/// Binds `T` so that an argument of type `arg` fits a parameter of type `param`: the first
/// binding, widened when a later argument needs it (`concat(ints, reals)` is a `real[]`).
fn bind(param: &Type, arg: &Type, t: &mut Option<Type>) {
    match (param, arg) {
        // An argument that failed, or `{}`, tells nothing.
        (_, Type::Error) => {}
        (Type::Var, a) => match t {
            None => *t = Some(a.clone()),
            Some(bound) => {
                // Numbers widen; the casts to a path, a Label or a position do not count.
                let cast = matches!(a, Type::Path | Type::Path3 | Type::Label | Type::Position);
                if !cast && bound.widening_cost(a).is_some_and(|c| c > 0) {
                    *t = Some(a.clone());
                }
            }
        },
        (Type::Array(p), Type::Array(a)) => bind(p, a, t),
        (Type::Function(p), Type::Function(a)) if p.params.len() == a.params.len() => {
            bind(&p.ret, &a.ret, t);
            for (p, a) in p.params.iter().zip(&a.params) {
                bind(p, a, t);
            }
        }
        _ => {}
    }
}

impl<'s> Checker<'s> {
    /// The signature `sig` with `T` bound by the arguments of this call, or `None` if they do
    /// not determine it (then the call does not match this candidate).
    pub(super) fn instantiate(
        &self,
        sig: &Signature,
        args: &[(Option<ast::Ident>, ArgVal, Span)],
    ) -> Option<Rc<Signature>> {
        // The parameter each argument goes to, as `match_signature` assigns them when no
        // defaulted parameter is skipped (generic built-ins have none before a required one):
        // the named ones by name, the others in order to the parameters left.
        let named = |p: &ParamSig| {
            args.iter()
                .any(|(n, _, _)| n.as_ref().is_some_and(|n| n.name == p.name))
        };
        let mut free = sig.params.iter().filter(|p| !named(p));
        let targets: Vec<Option<&ParamSig>> = args
            .iter()
            .map(|(name, _, _)| match name {
                Some(n) => sig.params.iter().find(|p| p.name == n.name),
                None => free.next(),
            })
            .collect();
        let mut t = None;
        for ((_, a, _), p) in args.iter().zip(&targets) {
            if let (ArgVal::Ready(_, ty), Some(p)) = (a, p) {
                bind(&p.ty, ty, &mut t);
            }
        }
        // Only an overloaded function name left to tell (`sequence(f, 3)` with `f` declared
        // twice): the first overload that binds it.
        if t.is_none() {
            for ((_, a, _), p) in args.iter().zip(&targets) {
                if let (ArgVal::Overloads(bs, _, _), Some(p)) = (a, p) {
                    for b in bs {
                        bind(&p.ty, &b.ty, &mut t);
                        if t.is_some() {
                            break;
                        }
                    }
                }
            }
        }
        let t = t?;
        if t == Type::Void || t.has_var() {
            return None;
        }
        Some(Rc::new(Signature {
            name: sig.name.clone(),
            ret: sig.ret.substitute_var(&t),
            params: sig
                .params
                .iter()
                .map(|p| ParamSig {
                    name: p.name.clone(),
                    ty: p.ty.substitute_var(&t),
                    default: p.default.clone(),
                })
                .collect(),
            variadic: sig.variadic,
            receiver: sig.receiver.clone(),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bound(pairs: &[(Type, Type)]) -> Option<Type> {
        let mut t = None;
        for (p, a) in pairs {
            bind(p, a, &mut t);
        }
        t
    }

    #[test]
    fn t_is_bound_through_arrays_and_function_types() {
        let arr = |t: Type| Type::array(t);
        assert_eq!(
            bound(&[(arr(Type::Var), arr(Type::Pair))]),
            Some(Type::Pair)
        );
        assert_eq!(
            bound(&[(arr(arr(Type::Var)), arr(arr(Type::String)))]),
            Some(Type::String)
        );
        let less = Type::function(Type::Bool, vec![Type::Var, Type::Var]);
        let given = Type::function(Type::Bool, vec![Type::Dual, Type::Dual]);
        assert_eq!(bound(&[(less, given)]), Some(Type::Dual));
        // A shape that does not fit binds nothing (the match then fails).
        assert_eq!(bound(&[(arr(Type::Var), Type::Int)]), None);
    }

    #[test]
    fn a_later_argument_widens_t_but_a_failed_one_or_a_cast_does_not() {
        let arr = |t: Type| Type::array(t);
        let v = || arr(Type::Var);
        assert_eq!(
            bound(&[(v(), arr(Type::Int)), (v(), arr(Type::Real))]),
            Some(Type::Real)
        );
        assert_eq!(
            bound(&[(v(), arr(Type::Real)), (v(), arr(Type::Int))]),
            Some(Type::Real)
        );
        assert_eq!(
            bound(&[(v(), Type::Error), (v(), arr(Type::Int))]),
            Some(Type::Int)
        );
        assert_eq!(
            bound(&[(Type::Var, Type::String), (Type::Var, Type::Label)]),
            Some(Type::String)
        );
    }
}
