//! The talk's Asymptote library (`struct/dual.asy`, `quaternion.asy`, `dualquaternion.asy` of
//! the talk's repository), bound by `import ".../dual.asy" as dual;` and its siblings: the
//! library's names over DQ's own types (`Dual` is dual, `Quaternion` quat, `DualQuaternion`
//! dualquat), with the library's meanings. The arithmetic follows the library's own
//! expressions operation by operation, so results agree with `asy` to the last digit.

mod arith;
mod operators;

pub use arith::{dual_parameter, quat_to_point};

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::Builtin;
use crate::algebra::format::{write_asy_real, write_asy_tuple};
use crate::algebra::{Dual, DualQuat, Quat, Vec3};
use crate::runtime::{RtError, Runtime};
use crate::value::{Array, Value};
use arith::*;
use std::rc::Rc;

pub use crate::runtime::TalkModule;

/// Asymptote's `realEpsilon`, the library's default tolerance.
const REAL_EPSILON: f64 = f64::EPSILON;

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![
        (
            TalkModule::Dual.section(),
            joined(
                joined(dual_table(), dual_functions()),
                operators::dual_operators(),
            ),
        ),
        (
            TalkModule::Quaternion.section(),
            joined(quaternion_table(), operators::quaternion_operators()),
        ),
        (
            TalkModule::DualQuaternion.section(),
            joined(
                dualquaternion_table(),
                operators::dualquaternion_operators(),
            ),
        ),
    ]
}

fn joined(mut a: Vec<Builtin>, b: Vec<Builtin>) -> Vec<Builtin> {
    a.extend(b);
    a
}

fn dual_text(out: &mut String, z: Dual) {
    let _ = write_asy_tuple(out, &[z.a, z.b]);
    out.push('\n');
}

fn quat_text(out: &mut String, q: Quat) {
    let _ = write_asy_real(out, q.w);
    out.push_str(", ");
    let _ = write_asy_tuple(out, &[q.x, q.y, q.z]);
    out.push('\n');
}

fn print(m: &mut dyn Runtime, text: &str) -> Result<Value, RtError> {
    m.print(text)?;
    Ok(Value::Void)
}

fn dual_functions() -> Vec<Builtin> {
    vec![
        builtin!(
            "dual sqrt(dual z)",
            "Dual(sqrt(a), b/(2 sqrt(a))); an error for a ≤ 0.",
            |z: Dual| dual_sqrt(z)
        ),
        builtin!("dual exp(dual z)", "Dual(exp(a), b exp(a)).", |z: Dual| {
            Dual::new(z.a.exp(), z.b * z.a.exp())
        }),
        builtin!("dual sin(dual z)", "Dual(sin(a), b cos(a)).", |z: Dual| {
            Dual::new(z.a.sin(), z.b * z.a.cos())
        }),
        builtin!(
            "dual cos(dual z)",
            "Dual(cos(a), −b sin(a)).",
            |z: Dual| { Dual::new(z.a.cos(), -z.b * z.a.sin()) }
        ),
        builtin!(
            "dual tan(dual z)",
            "Dual(tan(a), b/cos(a)²).",
            |z: Dual| { dual_tan(z) }
        ),
        builtin!(
            "dual asin(dual z)",
            "Dual(asin(a), b/sqrt(1 − a²)); an error unless |a| < 1.",
            |z: Dual| dual_arc(z, false)
        ),
        builtin!(
            "dual acos(dual z)",
            "Dual(acos(a), −b/sqrt(1 − a²)); an error unless |a| < 1.",
            |z: Dual| dual_arc(z, true)
        ),
        builtin!(
            "dual atan(dual z)",
            "Dual(atan(a), b/(1 + a²)).",
            |z: Dual| { Dual::new(z.a.atan(), z.b / (1.0 + z.a * z.a)) }
        ),
    ]
}

fn dual_table() -> Vec<Builtin> {
    vec![
        builtin!(
            "dual Dual(real a, real b)",
            "The dual number a + bε (the library's constructor; z.p is its parameter).",
            |a: f64, b: f64| Dual::new(a, b)
        ),
        builtin!("real real(dual d)", "The real part d.a.", |d: Dual| d.a),
        builtin!("real dual(dual d)", "The dual part d.b.", |d: Dual| d.b),
        builtin!(
            "bool approx_equal(dual z1, dual z2, real tol = realEpsilon)",
            "Whether both parts agree within tol (default realEpsilon, as the library).",
            |x: Dual, y: Dual, tol: f64| approx(x.a, y.a, tol) && approx(x.b, y.b, tol)
        ),
        builtin!("real abs(dual z)", "|z.a|.", |z: Dual| z.a.abs()),
        builtin!(
            "dual conj(dual z)",
            "The dual conjugate a − bε.",
            |z: Dual| { Dual::new(z.a, -z.b) }
        ),
        builtin!(
            "dual unit(dual z)",
            "Dual(1, z.p): 1 + (b/a)ε, or 1 + inf·ε when |a| ≤ realEpsilon.",
            |z: Dual| Dual::new(1.0, dual_parameter(z))
        ),
        builtin!(
            "dual inv(dual z)",
            "The inverse 1/a − (b/a²)ε; an error for a = 0 (asy's division by zero).",
            |z: Dual| divided(z.a, || Dual::new(1.0 / z.a, -z.b / (z.a * z.a)))
        ),
        builtin!(
            "dual sum(dual[] Z)",
            "The sum of the elements, from Dual(0, 0).",
            |z: Array| duals(&z).map(|z| z.into_iter().fold(Dual::new(0.0, 0.0), d_add))
        ),
        builtin!(
            "dual dot(dual[] z1, dual[] z2)",
            "Σ z1[i]·z2[i]; an error for arrays of different lengths.",
            |x: Array, y: Array| dual_dot(&x, &y)
        ),
        builtin!(
            "dual[] cross(dual[] z1, dual[] z2)",
            "The cross product of two dual 3-vectors; an error for other lengths.",
            |x: Array, y: Array| dual_cross(&x, &y)
        ),
        builtin!(
            "void write(dual z)",
            "Prints (a,b) as asy does.",
            m; |z: Dual| {
                let mut s = String::new();
                dual_text(&mut s, z);
                print(m, &s)
            }
        ),
        builtin!(
            "void write(dual[] Z)",
            "Prints each element as (a,b), one a line.",
            m; |z: Array| {
                let mut s = String::new();
                for d in duals(&z)? {
                    dual_text(&mut s, d);
                }
                print(m, &s)
            }
        ),
    ]
}

fn quaternion_table() -> Vec<Builtin> {
    vec![
        builtin!(
            "quat Quaternion(real w, real x, real y, real z)",
            "The quaternion w + xi + yj + zk.",
            |w: f64, x: f64, y: f64, z: f64| Quat::new(w, x, y, z)
        ),
        builtin!(
            "quat Quaternion(real w, triple v)",
            "The quaternion w + v.",
            |w: f64, v: Vec3| Quat::new(w, v.x, v.y, v.z)
        ),
        builtin!(
            "quat Quaternion(triple v)",
            "The pure quaternion 0 + v.",
            |v: Vec3| Quat::new(0.0, v.x, v.y, v.z)
        ),
        builtin!("quat Quaternion(real w)", "The real quaternion w.", |w: f64| {
            Quat::new(w, 0.0, 0.0, 0.0)
        }),
        builtin!("triple vec(quat q)", "The vector part (x, y, z).", |q: Quat| q
            .vector()),
        builtin!("real scalar(quat q)", "The scalar part w.", |q: Quat| q.w),
        builtin!(
            "real dot(quat q1, quat q2)",
            "The 4-D dot product w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂.",
            |p: Quat, q: Quat| q_dot(p, q)
        ),
        builtin!(
            "quat cross(quat q1, quat q2)",
            "The pure quaternion vec(q1) × vec(q2); an error unless both are pure (|w| ≤ realEpsilon).",
            |p: Quat, q: Quat| q_cross(p, q)
        ),
        builtin!(
            "bool approx_equal(quat q1, quat q2, real tol = realEpsilon)",
            "Whether all four components agree within tol (default realEpsilon, as the library).",
            |p: Quat, q: Quat, tol: f64| quat_approx(p, q, tol)
        ),
        builtin!("quat conj(quat q)", "The conjugate w − v.", |q: Quat| q_conj(q)),
        builtin!(
            "real abs2(quat q)",
            "The squared norm scalar(q·conj(q)).",
            |q: Quat| q_abs2(q)
        ),
        builtin!("real abs(quat q)", "The norm √abs2(q).", |q: Quat| q_abs2(q)
            .sqrt()),
        builtin!(
            "quat inverse(quat q)",
            "conj(q)/abs2(q); an error for 0 (asy's division by zero).",
            |q: Quat| {
                let n = q_abs2(q);
                divided(n, || q_div(q_conj(q), n))
            }
        ),
        builtin!(
            "quat unit_quaternion(real theta, triple u)",
            "cos θ + sin θ·unit(u): the turn by 2θ about u (θ is half the angle).",
            |theta: f64, u: Vec3| {
                let v = asy_unit(u);
                let s = theta.sin();
                Quat::new(theta.cos(), s * v.x, s * v.y, s * v.z)
            }
        ),
        builtin!(
            "triple unit(quat q)",
            "unit of the triple q casts to (vec(q)/w): asy's unit(triple) through the library's cast, not DQ's unit quaternion.",
            |q: Quat| asy_unit(quat_to_point(q))
        ),
        builtin!(
            "void write(quat q)",
            "Prints `w, (x,y,z)` as asy does.",
            m; |q: Quat| {
                let mut s = String::new();
                quat_text(&mut s, q);
                print(m, &s)
            }
        ),
    ]
}

fn dualquaternion_table() -> Vec<Builtin> {
    vec![
        builtin!(
            "dualquat DualQuaternion(dual Q0, dual Q1, dual Q2, dual Q3)",
            "The dual quaternion Q0 + Q1 i + Q2 j + Q3 k.",
            |a: Dual, b: Dual, c: Dual, d: Dual| DualQuat::from_duals([a, b, c, d])
        ),
        builtin!(
            "dualquat DualQuaternion(quat q, quat qo)",
            "The dual quaternion q + q°ε.",
            |q: Quat, qo: Quat| DualQuat::new(q, qo)
        ),
        builtin!(
            "bool approx_equal(dualquat Q1, dualquat Q2, real tol = realEpsilon)",
            "Whether all eight components agree within tol (default realEpsilon, as the library).",
            |p: DualQuat, q: DualQuat, tol: f64| quat_approx(p.q, q.q, tol)
                && quat_approx(p.qo, q.qo, tol)
        ),
        builtin!(
            "dualquat dualconj(dualquat Q)",
            "The dual conjugate q − q°ε (DQ's dconj).",
            |q: DualQuat| DualQuat::new(q.q, q_neg(q.qo))
        ),
        builtin!(
            "dualquat complexconj(dualquat Q)",
            "The quaternion conjugate q* + q°*ε (DQ's conj).",
            |q: DualQuat| complexconj(q)
        ),
        builtin!(
            "dualquat conj(dualquat Q)",
            "Both conjugates q* − q°*ε: DQ's dagger Q†, not DQ's conj.",
            |q: DualQuat| conj_both(q)
        ),
        builtin!(
            "dual abs2(dualquat Q)",
            "Dual(abs2(q), 2 dot(q, q°)).",
            |q: DualQuat| Dual::new(q_abs2(q.q), 2.0 * q_dot(q.q, q.qo))
        ),
        builtin!(
            "real invariant(dualquat Q)",
            "dot(q, q°).",
            |q: DualQuat| q_dot(q.q, q.qo)
        ),
        builtin!(
            "real parameter(dualquat Q)",
            "dot(q, q°)/abs2(q); an error for q = 0.",
            |q: DualQuat| {
                let n = q_abs2(q.q);
                divided(n, || q_dot(q.q, q.qo) / n)
            }
        ),
        builtin!(
            "dual abs(dualquat Q)",
            "Dual(abs(q), invariant(Q)/abs(q)); an error for q = 0.",
            |q: DualQuat| {
                let n = q_abs2(q.q).sqrt();
                divided(n, || Dual::new(n, q_dot(q.q, q.qo) / n))
            }
        ),
        builtin!(
            "dualquat screw(triple v, triple m)",
            "The screw (motor) v + mε.",
            |v: Vec3, m: Vec3| DualQuat::new(Quat::pure(v), Quat::pure(m))
        ),
        builtin!(
            "dualquat mass_point(real w, triple p)",
            "The mass point w + pε.",
            |w: f64, p: Vec3| DualQuat::new(Quat::new(w, 0.0, 0.0, 0.0), Quat::pure(p))
        ),
        builtin!(
            "dualquat dq_plane(triple n, real d)",
            "The plane n + dε (n·x + d = 0).",
            |n: Vec3, d: f64| DualQuat::new(Quat::pure(n), Quat::new(d, 0.0, 0.0, 0.0))
        ),
        builtin!(
            "dual dot(dualquat P, dualquat Q)",
            "Dual(dot(p, q), dot(p°, q) + dot(p, q°)).",
            |p: DualQuat, q: DualQuat| dq_dot(p, q)
        ),
        builtin!(
            "dualquat cross(dualquat P, dualquat Q)",
            "The screw product; an error unless both are pure (Q0 exactly 0).",
            |p: DualQuat, q: DualQuat| dq_cross(p, q)
        ),
        builtin!(
            "void write(dualquat Q)",
            "Prints q and q° as write(Quaternion) does, one a line.",
            m; |q: DualQuat| {
                let mut s = String::new();
                quat_text(&mut s, q.q);
                quat_text(&mut s, q.qo);
                print(m, &s)
            }
        ),
        builtin!(
            "void write(string s, dualquat Q)",
            "Prints s on its own line, then Q as write(DualQuaternion) does.",
            m; |text: Rc<str>, q: DualQuat| {
                let mut s = format!("{text}\n");
                quat_text(&mut s, q.q);
                quat_text(&mut s, q.qo);
                print(m, &s)
            }
        ),
        builtin!(
            "ScrewMotion RodriguesHamilton(dualquat A, dual Theta)",
            "L ↦ L + 2Λ₀(Λ × L) + 2Λ × (Λ × L), Λ₀ = cos(Θ/2), Λ = sin(Θ/2)A, with A as given.",
            |a: DualQuat, theta: Dual| crate::stdlib::algebra::partial(
                "__talk_rodrigues_hamilton",
                vec![Value::DualQuat(a), Value::Dual(theta)]
            )
        ),
        builtin!(
            "ScrewMotion LineSandwichFormula(dualquat A, dual Theta)",
            "L ↦ ΛL·complexconj(Λ), Λ = cos(Θ/2) + sin(Θ/2)A, with A as given.",
            |a: DualQuat, theta: Dual| crate::stdlib::algebra::partial(
                "__talk_line_sandwich",
                vec![Value::DualQuat(motor_of(a, theta))]
            )
        ),
        builtin!(
            "ScrewMotion PointSandwichFormula(dualquat A, dual Theta)",
            "P ↦ ΛP·conj(Λ) (conj as the library: Λ†), Λ = cos(Θ/2) + sin(Θ/2)A.",
            |a: DualQuat, theta: Dual| crate::stdlib::algebra::partial(
                "__talk_point_sandwich",
                vec![Value::DualQuat(motor_of(a, theta))]
            )
        ),
        builtin!(
            "ScrewMotion PlaneSandwichFormula(dualquat A, dual Theta)",
            "The same motion as PointSandwichFormula, for planes.",
            |a: DualQuat, theta: Dual| crate::stdlib::algebra::partial(
                "__talk_point_sandwich",
                vec![Value::DualQuat(motor_of(a, theta))]
            )
        ),
        builtin!(
            "triple[] orthogonal_triple(triple n)",
            "Two unit vectors {v, u} orthogonal to n and to each other (Marschner and Shirley).",
            |n: Vec3| {
                let e = if n.x <= n.y && n.x <= n.z {
                    Vec3::new(1.0, 0.0, 0.0)
                } else if n.y <= n.x && n.y <= n.z {
                    Vec3::new(0.0, 1.0, 0.0)
                } else {
                    Vec3::new(0.0, 0.0, 1.0)
                };
                let w = n + e;
                let u = asy_unit(w.cross(n));
                let v = asy_unit(n.cross(u));
                Value::array(vec![Value::Triple(v), Value::Triple(u)])
            }
        ),
        builtin!(
            "dualquat __talk_line_sandwich(dualquat Lambda, dualquat L)",
            "",
            |lambda: DualQuat, l: DualQuat| dq_mul(dq_mul(lambda, l), complexconj(lambda))
        ),
        builtin!(
            "dualquat __talk_point_sandwich(dualquat Lambda, dualquat P)",
            "",
            |lambda: DualQuat, p: DualQuat| dq_mul(dq_mul(lambda, p), conj_both(lambda))
        ),
        builtin!(
            "dualquat __talk_rodrigues_hamilton(dualquat A, dual Theta, dualquat L)",
            "",
            |a: DualQuat, theta: Dual, l: DualQuat| rodrigues_hamilton(a, theta, l)
        ),
    ]
}
