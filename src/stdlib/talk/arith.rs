//! The talk's library's arithmetic, expression by expression as the library writes it (and
//! asy's `^`, `pow` and `unit`), so that results agree with asy's to the last digit and the
//! sign of zero.

use super::REAL_EPSILON;
use crate::algebra::{Dual, DualQuat, Quat, Vec3};
pub use crate::ops::{dual_parameter, quat_to_point};
use crate::runtime::RtError;
use crate::stdlib::convert::FromValue;
use crate::value::{Array, Value};

/// asy's `unit(triple)`: v times the reciprocal of its length; the zero vector stays zero.
pub(super) fn asy_unit(v: Vec3) -> Vec3 {
    let len = (v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
    if len == 0.0 {
        return v;
    }
    let s = 1.0 / len;
    Vec3::new(v.x * s, v.y * s, v.z * s)
}

pub(super) fn q_add(p: Quat, q: Quat) -> Quat {
    Quat::new(p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z)
}

pub(super) fn q_scale(s: f64, q: Quat) -> Quat {
    Quat::new(s * q.w, s * q.x, s * q.y, s * q.z)
}

pub(super) fn q_neg(q: Quat) -> Quat {
    Quat::new(-q.w, -q.x, -q.y, -q.z)
}

/// `conj(Quaternion)`: Quaternion(q.w, -vec(q)).
pub(super) fn q_conj(q: Quat) -> Quat {
    Quat::new(q.w, -q.x, -q.y, -q.z)
}

/// `dot(Quaternion, Quaternion)`.
pub(super) fn q_dot(p: Quat, q: Quat) -> f64 {
    p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z
}

/// The product as the library writes it: (p.w q.w − (p, q), p.w q + q.w p + p × q).
pub(super) fn q_mul(p: Quat, q: Quat) -> Quat {
    let (pv, qv) = (p.vector(), q.vector());
    let c = pv.cross(qv);
    Quat::new(
        p.w * q.w - pv.dot(qv),
        p.w * q.x + q.w * p.x + c.x,
        p.w * q.y + q.w * p.y + c.y,
        p.w * q.z + q.w * p.z + c.z,
    )
}

/// `abs2(Quaternion)` = scalar(q * conj(q)).
pub(super) fn q_abs2(q: Quat) -> f64 {
    q_mul(q, q_conj(q)).w
}

/// `Quaternion / real` = Quaternion(q.w/x, vec(q)/x), where asy divides a triple by
/// multiplying with the reciprocal.
pub(super) fn q_div(q: Quat, s: f64) -> Quat {
    let r = 1.0 / s;
    Quat::new(q.w / s, q.x * r, q.y * r, q.z * r)
}

/// `cross(Quaternion, Quaternion)`, which the library asserts is of pure quaternions.
pub(super) fn q_cross(p: Quat, q: Quat) -> Result<Quat, RtError> {
    if !(p.w.abs() <= REAL_EPSILON && q.w.abs() <= REAL_EPSILON) {
        return Err(RtError::new(
            "Quaternion cross product is only defined for pure quaternions!",
        ));
    }
    Ok(Quat::pure(p.vector().cross(q.vector())))
}

pub(super) fn with_vec(w: f64, v: Vec3) -> Quat {
    Quat::new(w, v.x, v.y, v.z)
}

pub(super) fn q_sub(p: Quat, q: Quat) -> Quat {
    Quat::new(p.w - q.w, p.x - q.x, p.y - q.y, p.z - q.z)
}

pub(super) fn d_scale(z: Dual, x: f64) -> Dual {
    Dual::new(z.a * x, z.b * x)
}

/// The component Q0 of a dual quaternion.
pub(super) fn q0(q: DualQuat) -> Dual {
    Dual::new(q.q.w, q.qo.w)
}

pub(super) trait WithQ0 {
    fn with_q0(self, d: Dual) -> Self;
}

impl WithQ0 for DualQuat {
    fn with_q0(mut self, d: Dual) -> DualQuat {
        self.q.w = d.a;
        self.qo.w = d.b;
        self
    }
}

pub(super) fn dq_scale(a: f64, q: DualQuat) -> DualQuat {
    DualQuat::new(q_scale(a, q.q), q_scale(a, q.qo))
}

/// The quotient `value()` by `divisor`: asy stops on a division by zero.
pub(super) fn divided<T>(divisor: f64, value: impl FnOnce() -> T) -> Result<T, RtError> {
    if divisor == 0.0 {
        return Err(RtError::new("division by zero"));
    }
    Ok(value())
}

pub(super) fn d_add(x: Dual, y: Dual) -> Dual {
    Dual::new(x.a + y.a, x.b + y.b)
}

pub(super) fn d_sub(x: Dual, y: Dual) -> Dual {
    Dual::new(x.a - y.a, x.b - y.b)
}

pub(super) fn d_mul(x: Dual, y: Dual) -> Dual {
    Dual::new(x.a * y.a, x.a * y.b + x.b * y.a)
}

pub(super) fn dq_add(p: DualQuat, q: DualQuat) -> DualQuat {
    DualQuat::new(q_add(p.q, q.q), q_add(p.qo, q.qo))
}

pub(super) fn dq_mul(p: DualQuat, q: DualQuat) -> DualQuat {
    DualQuat::new(q_mul(p.q, q.q), q_add(q_mul(p.q, q.qo), q_mul(p.qo, q.q)))
}

/// `Dual * DualQuaternion`: (d.a q, d.a q° + d.b q).
pub(super) fn dual_times(d: Dual, q: DualQuat) -> DualQuat {
    DualQuat::new(
        q_scale(d.a, q.q),
        q_add(q_scale(d.a, q.qo), q_scale(d.b, q.q)),
    )
}

/// `Dual + DualQuaternion`: d added to the component Q0.
pub(super) fn dual_plus(d: Dual, mut q: DualQuat) -> DualQuat {
    q.q.w += d.a;
    q.qo.w += d.b;
    q
}

pub(super) fn complexconj(q: DualQuat) -> DualQuat {
    DualQuat::new(q_conj(q.q), q_conj(q.qo))
}

/// The library's `conj(DualQuaternion)`: (conj(q), −conj(q°)), DQ's dagger.
pub(super) fn conj_both(q: DualQuat) -> DualQuat {
    DualQuat::new(q_conj(q.q), q_neg(q_conj(q.qo)))
}

pub(super) fn dq_dot(p: DualQuat, q: DualQuat) -> Dual {
    Dual::new(q_dot(p.q, q.q), q_dot(p.qo, q.q) + q_dot(p.q, q.qo))
}

/// The screw product, which the library asserts is of pure dual quaternions (Q0 exactly 0).
pub(super) fn dq_cross(p: DualQuat, q: DualQuat) -> Result<DualQuat, RtError> {
    let pure = |x: &DualQuat| x.q.w == 0.0 && x.qo.w == 0.0;
    if !(pure(&p) && pure(&q)) {
        return Err(RtError::new(
            "Screw product is defined only for pure dual quaternions!",
        ));
    }
    Ok(DualQuat::new(
        q_cross(p.q, q.q)?,
        q_add(q_cross(p.q, q.qo)?, q_cross(p.qo, q.q)?),
    ))
}

pub(super) fn approx(x: f64, y: f64, tol: f64) -> bool {
    (x - y).abs() <= tol
}

pub(super) fn quat_approx(p: Quat, q: Quat, tol: f64) -> bool {
    approx(p.w, q.w, tol) && approx(p.x, q.x, tol) && approx(p.y, q.y, tol) && approx(p.z, q.z, tol)
}

/// Θ/2 as the library computes it, then its dual cosine and sine.
pub(super) fn half_angle(theta: Dual) -> (Dual, Dual) {
    let h = Dual::new(theta.a / 2.0, theta.b / 2.0);
    let cos = Dual::new(h.a.cos(), -h.b * h.a.sin());
    let sin = Dual::new(h.a.sin(), h.b * h.a.cos());
    (cos, sin)
}

/// Λ = cos(Θ/2) + sin(Θ/2)·A, with A as given (the library does not normalise it).
pub(super) fn motor_of(a: DualQuat, theta: Dual) -> DualQuat {
    let (cos, sin) = half_angle(theta);
    dual_plus(cos, dual_times(sin, a))
}

/// L + 2Λ₀(Λ × L) + 2Λ × (Λ × L), Λ₀ = cos(Θ/2), Λ = sin(Θ/2)A.
pub(super) fn rodrigues_hamilton(
    a: DualQuat,
    theta: Dual,
    l: DualQuat,
) -> Result<DualQuat, RtError> {
    let (lambda0, sin) = half_angle(theta);
    let lambda = dual_times(sin, a);
    let twice0 = Dual::new(lambda0.a * 2.0, lambda0.b * 2.0);
    let inner = dq_cross(lambda, l)?;
    let first = dual_times(twice0, inner);
    let outer = dq_cross(lambda, inner)?;
    let second = DualQuat::new(q_scale(2.0, outer.q), q_scale(2.0, outer.qo));
    Ok(dq_add(dq_add(l, first), second))
}

/// The elements of a `Dual[]`.
pub(super) fn duals(a: &Array) -> Result<Vec<Dual>, RtError> {
    a.borrow().iter().map(Dual::from_value).collect()
}

/// The library's assertion that two arrays have one length.
pub(super) fn same_length(x: &[Dual], y: &[Dual]) -> Result<(), RtError> {
    if x.len() != y.len() {
        return Err(RtError::new("z1.length /= z2.length"));
    }
    Ok(())
}

pub(super) fn dual_dot(x: &Array, y: &Array) -> Result<Dual, RtError> {
    let (x, y) = (duals(x)?, duals(y)?);
    same_length(&x, &y)?;
    Ok(x.iter()
        .zip(&y)
        .fold(Dual::new(0.0, 0.0), |acc, (a, b)| d_add(acc, d_mul(*a, *b))))
}

pub(super) fn dual_cross(x: &Array, y: &Array) -> Result<Value, RtError> {
    let (x, y) = (duals(x)?, duals(y)?);
    same_length(&x, &y)?;
    if x.len() != 3 {
        return Err(RtError::new("z1.length /= 3"));
    }
    let c = |i: usize, j: usize| d_sub(d_mul(x[i], y[j]), d_mul(y[i], x[j]));
    Ok(Value::array(
        [c(1, 2), c(2, 0), c(0, 1)].map(Value::Dual).to_vec(),
    ))
}

/// asy's `real ^ int`: square and multiply, after inverting the base for a negative
/// exponent; 0 to a negative power stops.
pub(super) fn asy_intpow(x: f64, n: i64) -> Result<f64, RtError> {
    if n == 0 {
        return Ok(1.0);
    }
    if x == 0.0 && n < 0 {
        return Err(RtError::new("0 raised to a negative power"));
    }
    let mut base = if n < 0 { 1.0 / x } else { x };
    let mut k = n.unsigned_abs();
    let mut r = 1.0;
    loop {
        if k & 1 == 1 {
            r *= base;
        }
        k >>= 1;
        if k == 0 {
            return Ok(r);
        }
        base *= base;
    }
}

/// asy's `real ^ real`: C's pow, stopping where asy's floating-point check stops.
pub(super) fn asy_pow(x: f64, y: f64) -> Result<f64, RtError> {
    let r = x.powf(y);
    if (r.is_nan() && !x.is_nan() && !y.is_nan()) || (x == 0.0 && y < 0.0) {
        return Err(RtError::new(format!(
            "{} ^ {} is not a real number",
            crate::algebra::format::fmt_asy_real(x),
            crate::algebra::format::fmt_asy_real(y)
        )));
    }
    Ok(r)
}

/// A function of the real part outside its domain stops, as asy's floating-point check does.
pub(super) fn in_domain(name: &str, z: Dual, ok: bool) -> Result<(), RtError> {
    if ok {
        return Ok(());
    }
    Err(RtError::new(format!(
        "{name} of Dual({}, {}): the real part is outside the domain of {name}",
        crate::algebra::format::fmt_asy_real(z.a),
        crate::algebra::format::fmt_asy_real(z.b)
    )))
}

pub(super) fn dual_sqrt(z: Dual) -> Result<Dual, RtError> {
    in_domain("sqrt", z, z.a >= 0.0)?;
    let s = z.a.sqrt();
    divided(2.0 * s, || Dual::new(s, z.b / (2.0 * s)))
}

pub(super) fn dual_tan(z: Dual) -> Result<Dual, RtError> {
    let c2 = asy_intpow(z.a.cos(), 2)?;
    divided(c2, || Dual::new(z.a.tan(), z.b / c2))
}

/// asin (`inverse_cos` false) or acos of a Dual: Dual(asin a, ±b/sqrt(1 − a²)).
pub(super) fn dual_arc(z: Dual, inverse_cos: bool) -> Result<Dual, RtError> {
    let name = if inverse_cos { "acos" } else { "asin" };
    in_domain(name, z, z.a.abs() <= 1.0)?;
    let r = (1.0 - z.a * z.a).sqrt();
    divided(r, || {
        if inverse_cos {
            Dual::new(z.a.acos(), -z.b / r)
        } else {
            Dual::new(z.a.asin(), z.b / r)
        }
    })
}

/// `Dual ^ int`: Dual(aⁿ, n b aⁿ⁻¹).
pub(super) fn dual_powi(z: Dual, n: i64) -> Result<Dual, RtError> {
    let an = asy_intpow(z.a, n)?;
    let am1 = asy_intpow(z.a, n.saturating_sub(1))?;
    Ok(Dual::new(an, n as f64 * z.b * am1))
}

/// `Dual ^ real`: Dual(aˣ, x b aˣ⁻¹).
pub(super) fn dual_powf(z: Dual, x: f64) -> Result<Dual, RtError> {
    Ok(Dual::new(
        asy_pow(z.a, x)?,
        x * z.b * asy_pow(z.a, x - 1.0)?,
    ))
}
