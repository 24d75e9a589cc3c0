//! The checker alone: programs checked against a session of the real library, and what comes
//! out inspected: the types overloads resolve to, the widenings the IR makes explicit, the
//! slots names get, the errors and their places, and the rollback of a failed check.

use super::ir::{ExKind, Place, StKind};
use super::{Checked, Checker, Session};
use crate::diagnostic::Diagnostic;
use crate::operator::Conversion;
use crate::types::Type;

fn session() -> Session {
    Session::with_library(crate::stdlib::library())
}

fn check(session: &mut Session, src: &str) -> Result<Checked, Vec<Diagnostic>> {
    let (program, diags) = crate::syntax::parse_program(src, 0);
    assert!(diags.is_empty(), "{src}: {diags:?}");
    Checker::new(session).check_program(&program)
}

/// The type of `expr` after `decls` are declared.
fn type_after(decls: &str, expr: &str) -> Result<Type, Vec<Diagnostic>> {
    let mut s = session();
    check(&mut s, decls).expect("the declarations check");
    let e = crate::syntax::parse_expression(expr, 0).expect("an expression");
    Checker::new(&mut s).check_expression(&e).map(|(_, t)| t)
}

fn messages(r: Result<Checked, Vec<Diagnostic>>) -> Vec<String> {
    r.err()
        .unwrap_or_default()
        .into_iter()
        .map(|d| d.message)
        .collect()
}

#[test]
fn a_call_takes_the_overload_with_the_fewest_widenings() {
    let decls =
        "real f(real x) { return 1; } dual f(dual x) { return 2; } quat f(quat q) { return q; }";
    // int → real is one step, int → dual two, int → quat two.
    assert_eq!(type_after(decls, "f(1)").unwrap(), Type::Real);
    assert_eq!(type_after(decls, "f(dual(1, 2))").unwrap(), Type::Dual);
    assert_eq!(type_after(decls, "f((1, 2, 3))").unwrap(), Type::Quat);
    let e = type_after(decls, "f(\"x\")").unwrap_err();
    assert!(
        e[0].message
            .starts_with("no overload of `f` takes (string)"),
        "{e:?}"
    );
}

#[test]
fn equally_good_overloads_are_an_error_not_a_guess() {
    let decls = "real g(real x, dual y) { return 1; } real g(dual x, real y) { return 2; }";
    let e = type_after(decls, "g(1, 1)").unwrap_err();
    assert!(
        e[0].message
            .contains("matches several overloads equally well"),
        "{e:?}"
    );
    // An exact match for one argument settles it.
    assert_eq!(type_after(decls, "g(1.0, dual(1, 1))").unwrap(), Type::Real);
}

#[test]
fn widenings_are_explicit_in_the_ir_and_constants_are_widened_before_the_run() {
    let mut s = session();
    let c = check(&mut s, "int n = 1; dualquat q = n; dualquat r = 2;").unwrap();
    let inits: Vec<_> = c
        .program
        .iter()
        .filter_map(|st| match &st.kind {
            StKind::Declare(_, x) => Some(x),
            _ => None,
        })
        .collect();
    assert_eq!(inits.len(), 3);
    // n widens in three steps, outermost last.
    let mut steps = Vec::new();
    let mut x = inits[1];
    while let ExKind::Convert(c, inner) = &x.kind {
        steps.push(*c);
        x = inner;
    }
    steps.reverse();
    assert_eq!(
        steps,
        vec![
            Conversion::IntToReal,
            Conversion::RealToDual,
            Conversion::DualToDualQuat
        ]
    );
    // The constant 2 is a dualquat already.
    assert!(
        matches!(
            &inits[2].kind,
            ExKind::Const(crate::value::Value::DualQuat(_))
        ),
        "{:?}",
        inits[2].kind
    );
}

#[test]
fn names_get_their_own_slots_and_a_function_its_locals() {
    let mut s = session();
    check(
        &mut s,
        "real a = 1; real b = 2; real f(real x) { real y = x; return y; }",
    )
    .unwrap();
    let (a, b) = (s.global_slot("a").unwrap(), s.global_slot("b").unwrap());
    assert_ne!(a, b);
    assert_eq!(s.lookup_global("a"), Some((a, Type::Real)));
    // A function's parameter and local are not globals.
    assert!(s.global_slot("x").is_none() && s.global_slot("y").is_none());
    let mut s = session();
    let c = check(&mut s, "real f(real x) { real y = x; return y; }").unwrap();
    assert!(c
        .program
        .iter()
        .all(|st| !matches!(&st.kind, StKind::Declare(Place::Local(_), _))));
}

#[test]
fn every_error_is_reported_at_its_place_and_nothing_stays_declared() {
    let mut s = session();
    let src = "real ok = 1; write(nope); bool b = 1 + ok; real later = 2;";
    let mark = s.mark();
    let (program, _) = crate::syntax::parse_program(src, 0);
    let Err(e) = Checker::new(&mut s).check_program(&program) else {
        panic!("the program checked");
    };
    assert_eq!(e.len(), 2, "{e:?}");
    assert!(e[0].message.contains("unknown name `nope`"), "{e:?}");
    let at = |d: &Diagnostic| d.span.map(|s| &src[s.range()]);
    assert_eq!(at(&e[0]), Some("nope"));
    assert_eq!(at(&e[1]), Some("1 + ok"));
    s.rollback(mark);
    assert!(s.global_slot("ok").is_none() && s.global_slot("later").is_none());
}

#[test]
fn conditions_must_be_bool_and_functions_must_return() {
    let mut s = session();
    let m = messages(check(&mut s, "int n = 1; if (n) write(1);"));
    assert!(m[0].contains("bool"), "{m:?}");
    let mut s = session();
    let m = messages(check(&mut s, "real f(real x) { if (x > 0) return 1; }"));
    assert!(m[0].contains("return"), "{m:?}");
}

#[test]
fn the_arithmetic_join_is_the_least_type_both_widen_to() {
    use Type::*;
    let types = [Int, Real, Dual, Quat, DualQuat, Triple, Pair, String, Bool];
    for a in &types {
        for b in &types {
            let j = Type::arithmetic_join(a, b);
            assert_eq!(j, Type::arithmetic_join(b, a), "{a} {b}");
            if let Some(j) = j {
                // Both widen to it, and to nothing cheaper that both reach.
                let (ca, cb) = (a.widening_cost(&j).unwrap(), b.widening_cost(&j).unwrap());
                for t in &types {
                    if let (Some(x), Some(y)) = (a.widening_cost(t), b.widening_cost(t)) {
                        assert!(x + y >= ca + cb, "{a} {b}: {t} is cheaper than {j}");
                    }
                }
            }
        }
    }
    assert_eq!(Type::arithmetic_join(&Dual, &Quat), Some(DualQuat));
    assert_eq!(Type::arithmetic_join(&Triple, &Real), None);
}

#[test]
fn a_widening_costs_its_number_of_steps() {
    use Type::*;
    assert_eq!(Int.widening_cost(&DualQuat), Some(3));
    assert_eq!(Int.widening(&DualQuat).map(<[_]>::len), Some(3));
    assert_eq!(Triple.widening_cost(&Quat), Some(1));
    assert_eq!(Real.widening_cost(&Int), None);
    assert_eq!(Real.widening_cost(&Any), Some(8));
    assert_eq!(Void.widening_cost(&Any), None);
}
