//! Dual numbers, quaternions, dual quaternions and screw geometry: the library bound to the
//! algebra core.

use super::convert::{from_matrix, matrix3, matrix4, FromValue, IntoResult};
use super::core::builtin;
use super::Builtin;
use crate::algebra::{geometry as g, screw, Dual, DualQuat, Quat, Vec3};
#[allow(unused_imports)]
use crate::eval::Machine;
use crate::eval::{Closure, RtError};
use crate::value::Value;
use std::rc::Rc;

/// A built-in with its leading arguments bound, as a `ScrewMotion` value.
pub(super) fn partial(name: &str, bound: Vec<Value>) -> Result<Value, RtError> {
    let id = super::builtin_id(name)
        .ok_or_else(|| RtError::new(format!("internal error: no built-in {name}")))?;
    Ok(Value::Function(Rc::new(Closure::Partial {
        id,
        name: name.trim_start_matches('_').into(),
        bound: bound.into(),
    })))
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![(
        "Dual numbers, quaternions, dual quaternions and screws",
        table(),
    )]
}

fn table() -> Vec<Builtin> {
    vec![
        // ----- dual numbers -----
        builtin!(
            "dual dual(real a, real b = 0)",
            "The dual number a + bε.",
            |a: f64, b: f64| Dual::new(a, b)
        ),
        builtin!(
            "dual conj(dual z)",
            "The conjugate a − bε.",
            |z: Dual| z.conj()
        ),
        builtin!("real abs(dual z)", "The modulus |z| = |a|.", |z: Dual| z
            .abs()),
        builtin!("real abs2(dual z)", "z·conj(z) = a².", |z: Dual| z.abs2()),
        builtin!(
            "dual inverse(dual z)",
            "1/a − (b/a²)ε; an error when a = 0.",
            |z: Dual| z.inverse()
        ),
        builtin!(
            "real arg(dual z)",
            "The argument (parameter) φ = b/a; an error when a = 0.",
            |z: Dual| z.arg()
        ),
        builtin!(
            "dual polar(real r, real phi)",
            "The dual number r(1 + φε).",
            |r: f64, phi: f64| Dual::polar(r, phi)
        ),
        builtin!(
            "dual pow(dual z, real x)",
            "zˣ = aˣ + x·aˣ⁻¹·b·ε.",
            |z: Dual, x: f64| z.powf(x)
        ),
        builtin!(
            "dual sqrt(dual z)",
            "√a + (b/(2√a))ε, for a > 0.",
            |z: Dual| z.sqrt()
        ),
        builtin!(
            "dual cbrt(dual z)",
            "The cube root ∛a + (b/(3∛a²))ε.",
            |z: Dual| z.cbrt()
        ),
        builtin!(
            "dual root(dual z, int n)",
            "The n-th root ⁿ√a·(1 + bε/(n a)).",
            |z: Dual, n: i64| z.root(n)
        ),
        builtin!("dual exp(dual z)", "eᵃ + b·eᵃ·ε.", |z: Dual| z.exp()),
        builtin!(
            "dual log(dual z)",
            "ln a + (b/a)ε, for a > 0.",
            |z: Dual| z.log()
        ),
        builtin!(
            "dual log10(dual z)",
            "log₁₀ a + (b/(a ln 10))ε, for a > 0.",
            |z: Dual| z.log10()
        ),
        builtin!(
            "dual log(dual z, real base)",
            "log_base a + (b/(a ln base))ε.",
            |z: Dual, base: f64| z.log_base(base)
        ),
        builtin!("dual sin(dual z)", "sin a + b·cos a·ε.", |z: Dual| z
            .sin()),
        builtin!("dual cos(dual z)", "cos a − b·sin a·ε.", |z: Dual| z
            .cos()),
        builtin!("dual tan(dual z)", "tan a + (b/cos²a)ε.", |z: Dual| z
            .tan()),
        builtin!(
            "dual asin(dual z)",
            "arcsin a + (b/√(1−a²))ε, for |a| < 1.",
            |z: Dual| z.asin()
        ),
        builtin!(
            "dual acos(dual z)",
            "arccos a − (b/√(1−a²))ε, for |a| < 1.",
            |z: Dual| z.acos()
        ),
        builtin!(
            "dual atan(dual z)",
            "arctan a + (b/(1+a²))ε.",
            |z: Dual| z.atan()
        ),
        builtin!("dual sinh(dual z)", "sinh a + b·cosh a·ε.", |z: Dual| z
            .sinh()),
        builtin!("dual cosh(dual z)", "cosh a + b·sinh a·ε.", |z: Dual| z
            .cosh()),
        builtin!("dual tanh(dual z)", "tanh a + (b/cosh²a)ε.", |z: Dual| z
            .tanh()),
        // ----- quaternions -----
        builtin!(
            "quat quat(real w, real x, real y, real z)",
            "The quaternion w + xi + yj + zk.",
            |w: f64, x: f64, y: f64, z: f64| Quat::new(w, x, y, z)
        ),
        builtin!(
            "quat quat(real w, triple v)",
            "The quaternion w + v.",
            |w: f64, v: Vec3| Quat::from_parts(w, v)
        ),
        builtin!(
            "quat quat(triple v)",
            "The pure quaternion 0 + v.",
            |v: Vec3| Quat::pure(v)
        ),
        builtin!("quat quat(real w)", "The real quaternion w.", |w: f64| {
            Quat::new(w, 0.0, 0.0, 0.0)
        }),
        builtin!("real scalar(quat q)", "The scalar part w.", |q: Quat| q.w),
        builtin!(
            "triple vec(quat q)",
            "The vector part (x, y, z).",
            |q: Quat| q.vector()
        ),
        builtin!(
            "quat conj(quat q)",
            "The conjugate q* = w − v.",
            |q: Quat| q.conj()
        ),
        builtin!("real abs(quat q)", "The norm |q|.", |q: Quat| q.norm()),
        builtin!(
            "real abs2(quat q)",
            "The squared norm |q|² = qq*.",
            |q: Quat| q.norm_squared()
        ),
        builtin!(
            "quat inverse(quat q)",
            "q⁻¹ = q*/|q|²; an error for 0.",
            |q: Quat| q.inverse()
        ),
        builtin!("quat unit(quat q)", "q/|q|; an error for 0.", |q: Quat| q
            .unit()),
        builtin!(
            "real dot(quat p, quat q)",
            "The 4-D dot product (p, q) = p₀q₀ + (p, q).",
            |p: Quat, q: Quat| Quat::dot(p, q)
        ),
        builtin!(
            "quat cross(quat p, quat q)",
            "The pure quaternion of the cross product of the vector parts.",
            |p: Quat, q: Quat| Quat::cross(p, q)
        ),
        builtin!(
            "quat exp(quat q)",
            "The quaternion exponential.",
            |q: Quat| q.exp()
        ),
        builtin!(
            "quat log(quat q)",
            "The quaternion logarithm; an error for 0.",
            |q: Quat| q.log()
        ),
        builtin!(
            "quat pow(quat q, real t)",
            "qᵗ = exp(t log q); for an integer t exactly q^t, the repeated product.",
            |q: Quat, t: f64| q.powf(t)
        ),
        builtin!(
            "quat slerp(quat p, quat q, real t)",
            "Spherical interpolation along the shorter arc (defined for p = ±q).",
            |p: Quat, q: Quat, t: f64| Quat::slerp(p, q, t)
        ),
        builtin!(
            "quat rotation(real theta, triple axis)",
            "cos(θ/2) + sin(θ/2)·unit(axis): the turn by θ about axis.",
            |theta: f64, axis: Vec3| Quat::from_axis_angle(theta, axis)
        ),
        builtin!(
            "triple rotate(quat q, triple p)",
            "vec(q p q⁻¹): p turned by q.",
            |q: Quat, p: Vec3| q.rotate(p)
        ),
        builtin!(
            "real[][] matrix(quat q)",
            "The 3×3 rotation matrix of q.",
            |q: Quat| from_matrix(q.to_matrix())
        ),
        builtin!(
            "quat quat_from_matrix(real[][] R)",
            "The unit quaternion (w ≥ 0) of a rotation matrix.",
            |r: Vec<Vec<f64>>| {
                Quat::from_matrix(matrix3(&r, "quat_from_matrix")?).map_err(RtError::from)
            }
        ),
        // ----- dual quaternions -----
        builtin!(
            "dualquat dualquat(quat q, quat qo)",
            "The dual quaternion q + q°ε.",
            |q: Quat, qo: Quat| DualQuat::new(q, qo)
        ),
        builtin!(
            "dualquat dualquat(dual Q0, dual Q1, dual Q2, dual Q3)",
            "The dual quaternion Q0 + Q1 i + Q2 j + Q3 k.",
            |a: Dual, b: Dual, c: Dual, d: Dual| DualQuat::from_duals([a, b, c, d])
        ),
        builtin!(
            "dualquat conj(dualquat Q)",
            "The quaternion conjugate Q* = q* + q°*ε.",
            |q: DualQuat| q.conj()
        ),
        builtin!(
            "dualquat dconj(dualquat Q)",
            "The dual conjugate Q̄ = q − q°ε.",
            |q: DualQuat| q.dconj()
        ),
        builtin!(
            "dualquat dagger(dualquat Q)",
            "Both conjugates: Q† = q* − q°*ε.",
            |q: DualQuat| q.dagger()
        ),
        builtin!(
            "dual dot(dualquat P, dualquat Q)",
            "(p, q) + [(p°, q) + (p, q°)]ε.",
            |p: DualQuat, q: DualQuat| DualQuat::dot(p, q)
        ),
        builtin!(
            "dualquat cross(dualquat P, dualquat Q)",
            "The screw cross product of two pure dual quaternions.",
            |p: DualQuat, q: DualQuat| DualQuat::cross(p, q)
        ),
        builtin!(
            "dual abs2(dualquat Q)",
            "|Q|² = QQ* = |q|² + 2(q, q°)ε.",
            |q: DualQuat| q.abs2()
        ),
        builtin!(
            "dual abs(dualquat Q)",
            "|Q| = |q| + ((q, q°)/|q|)ε.",
            |q: DualQuat| q.abs()
        ),
        builtin!(
            "real invariant(dualquat Q)",
            "The invariant (q, q°).",
            |q: DualQuat| q.invariant()
        ),
        builtin!(
            "real parameter(dualquat Q)",
            "The parameter (q, q°)/|q|²: the pitch of a pure Q.",
            |q: DualQuat| q.parameter()
        ),
        builtin!(
            "dualquat inverse(dualquat Q)",
            "Q⁻¹ = Q*/|Q|²; an error when q = 0.",
            |q: DualQuat| q.inverse()
        ),
        builtin!(
            "dualquat unit(dualquat Q)",
            "Q normalised: real part of norm 1, dual part orthogonal to it.",
            |q: DualQuat| q.unit()
        ),
        builtin!(
            "bool is_unit(dualquat Q, real tol = 1e-9)",
            "Whether |q| = 1 and (q, q°) = 0 within tol.",
            |q: DualQuat, tol: f64| q.is_unit(tol)
        ),
        builtin!(
            "bool is_pure(dualquat Q, real tol = 1e-9)",
            "Whether both scalar parts are 0 within tol.",
            |q: DualQuat, tol: f64| q.is_pure(tol)
        ),
        builtin!(
            "bool is_line(dualquat Q, real tol = 1e-9)",
            "Whether Q is pure and unit: a line.",
            |q: DualQuat, tol: f64| q.is_line(tol)
        ),
        builtin!(
            "bool is_plane(dualquat Q, real tol = 1e-9)",
            "Whether Q is a plane n + dε.",
            |q: DualQuat, tol: f64| q.is_plane(tol)
        ),
        // ----- geometry -----
        builtin!(
            "dualquat point(triple p)",
            "The affine point 1 + pε.",
            |p: Vec3| g::point(p)
        ),
        builtin!(
            "dualquat mass_point(real w, triple p)",
            "The mass point w + pε.",
            |w: f64, p: Vec3| g::mass_point(w, p)
        ),
        builtin!(
            "dualquat vector(triple v)",
            "The free vector vε.",
            |v: Vec3| g::vector(v)
        ),
        builtin!(
            "dualquat screw(triple v, triple m)",
            "The screw v + mε (a line when (v, m) = 0).",
            |v: Vec3, m: Vec3| g::screw(v, m)
        ),
        builtin!(
            "dualquat line(triple p, triple dir)",
            "The unit line through p along dir.",
            |p: Vec3, d: Vec3| g::line(p, d)
        ),
        builtin!(
            "dualquat plane(triple n, real d)",
            "The plane n + dε: n·x + d = 0.",
            |n: Vec3, d: f64| g::plane(n, d)
        ),
        builtin!(
            "dualquat plane_through(triple p, triple n)",
            "The plane through p with normal n.",
            |p: Vec3, n: Vec3| g::plane_through(p, n)
        ),
        builtin!(
            "triple topoint(dualquat P)",
            "The Cartesian point vec(q°)/q.w of a (mass) point.",
            |p: DualQuat| g::to_point(p)
        ),
        builtin!(
            "triple line_point(dualquat L)",
            "The point v × m/‖v‖² of a line nearest the origin.",
            |l: DualQuat| g::line_point(l)
        ),
        builtin!(
            "triple line_dir(dualquat L)",
            "The direction v of a line.",
            |l: DualQuat| g::line_dir(l)
        ),
        builtin!(
            "triple plane_normal(dualquat P)",
            "The normal n of a plane.",
            |p: DualQuat| g::plane_normal(p)
        ),
        builtin!(
            "real plane_offset(dualquat P)",
            "The offset d of a plane n·x + d = 0.",
            |p: DualQuat| g::plane_offset(p)
        ),
        // ----- screw motion -----
        builtin!(
            "dualquat motor(dual Theta, dualquat A)",
            "Λ = cos(Θ/2) + sin(Θ/2)A: turn θ about the unit line A and slide θ° along it.",
            |theta: Dual, a: DualQuat| g::motor(theta, a)
        ),
        builtin!(
            "dualquat rotor(real theta, dualquat A)",
            "The turn by θ about the unit line A.",
            |theta: f64, a: DualQuat| g::rotor(theta, a)
        ),
        builtin!(
            "dualquat translator(real d, triple a)",
            "1 + (d/2)·unit(a)·ε: the slide by d along a.",
            |d: f64, a: Vec3| g::translator(d, a)
        ),
        builtin!(
            "dualquat transform_point(dualquat M, dualquat P)",
            "The moved point ΛPΛ†.",
            |m: DualQuat, p: DualQuat| g::transform_point(m, p)
        ),
        builtin!(
            "dualquat transform_vector(dualquat M, dualquat V)",
            "The moved vector ΛVΛ†.",
            |m: DualQuat, v: DualQuat| g::transform_vector(m, v)
        ),
        builtin!(
            "dualquat transform_line(dualquat M, dualquat L)",
            "The moved line ΛLΛ*.",
            |m: DualQuat, l: DualQuat| g::transform_line(m, l)
        ),
        builtin!(
            "dualquat transform_plane(dualquat M, dualquat P)",
            "The moved plane ΛΠΛ†.",
            |m: DualQuat, p: DualQuat| g::transform_plane(m, p)
        ),
        builtin!(
            "triple transform(dualquat M, triple p)",
            "The Cartesian point p moved by Λ.",
            |m: DualQuat, p: Vec3| g::transform(m, p)
        ),
        builtin!(
            "ScrewMotion LineSandwichFormula(dualquat A, dual Theta)",
            "The screw motion L ↦ ΛLΛ* about A by Θ, as a function.",
            |a: DualQuat, theta: Dual| {
                let m = g::motor(theta, a)?;
                partial("__line_sandwich", vec![Value::DualQuat(m)])
            }
        ),
        builtin!(
            "ScrewMotion PointSandwichFormula(dualquat A, dual Theta)",
            "The screw motion P ↦ ΛPΛ† about A by Θ, as a function.",
            |a: DualQuat, theta: Dual| {
                let m = g::motor(theta, a)?;
                partial("__point_sandwich", vec![Value::DualQuat(m)])
            }
        ),
        builtin!(
            "ScrewMotion PlaneSandwichFormula(dualquat A, dual Theta)",
            "The screw motion Π ↦ ΛΠΛ† about A by Θ, as a function.",
            |a: DualQuat, theta: Dual| {
                let m = g::motor(theta, a)?;
                partial("__plane_sandwich", vec![Value::DualQuat(m)])
            }
        ),
        builtin!(
            "ScrewMotion RodriguesHamilton(dualquat A, dual Theta)",
            "L ↦ L + 2Λ₀(Λ × L) + 2Λ × (Λ × L), Λ₀ = cos(Θ/2), Λ = sin(Θ/2)A, as a function.",
            |a: DualQuat, theta: Dual| {
                g::motor(theta, a)?;
                partial(
                    "__rodrigues_hamilton",
                    vec![Value::Dual(theta), Value::DualQuat(a)],
                )
            }
        ),
        builtin!(
            "dualquat __line_sandwich(dualquat M, dualquat L)",
            "",
            |m: DualQuat, l: DualQuat| g::transform_line(m, l)
        ),
        builtin!(
            "dualquat __point_sandwich(dualquat M, dualquat P)",
            "",
            |m: DualQuat, p: DualQuat| g::transform_point(m, p)
        ),
        builtin!(
            "dualquat __plane_sandwich(dualquat M, dualquat P)",
            "",
            |m: DualQuat, p: DualQuat| g::transform_plane(m, p)
        ),
        builtin!(
            "dualquat __rodrigues_hamilton(dual Theta, dualquat A, dualquat L)",
            "",
            |theta: Dual, a: DualQuat, l: DualQuat| g::rodrigues_hamilton(theta, a, l)
        ),
        // ----- matrices -----
        builtin!(
            "real[][] matrix(dualquat M)",
            "The 4×4 matrix [R t; 0 1] of a unit dual quaternion.",
            |m: DualQuat| from_matrix(g::to_matrix4(m))
        ),
        builtin!(
            "dualquat dualquat_from_matrix(real[][] M)",
            "The unit dual quaternion of a rigid 4×4 matrix.",
            |m: Vec<Vec<f64>>| {
                g::from_matrix4(matrix4(&m, "dualquat_from_matrix")?).map_err(RtError::from)
            }
        ),
        // ----- screws beyond the talk -----
        builtin!(
            "dual screw_angle(dualquat M)",
            "The dual angle θ + θ°ε (θ ∈ [0, π]) of a motion (Chasles).",
            |m: DualQuat| screw::screw_angle(m)
        ),
        builtin!(
            "real pitch(dualquat M)",
            "The pitch θ°/θ of a motion's screw (θ ∈ [0, π]): slide per radian; inf for a pure translation, 0 for the identity.",
            |m: DualQuat| screw::pitch(m)
        ),
        builtin!(
            "dualquat screw_axis(dualquat M)",
            "The unit line a motion screws about (Chasles).",
            |m: DualQuat| screw::screw_axis(m)
        ),
        builtin!(
            "dualquat log(dualquat M)",
            "The screw logarithm (Θ/2)·A (pure).",
            |m: DualQuat| screw::log(m)
        ),
        builtin!(
            "dualquat exp(dualquat X)",
            "The motion exp(X) of a pure dual quaternion X.",
            |x: DualQuat| screw::exp(x)
        ),
        builtin!(
            "dualquat pow(dualquat M, real t)",
            "For an integer t exactly M^t; otherwise |M|ᵗ·exp(t·log M), the screw motion scaled by t.",
            |m: DualQuat, t: f64| screw::pow(m, t)
        ),
        builtin!(
            "dualquat sclerp(dualquat A, dualquat B, real t)",
            "Screw interpolation A(A*B)ᵗ along the shorter path.",
            |a: DualQuat, b: DualQuat, t: f64| screw::sclerp(a, b, t)
        ),
    ]
}
