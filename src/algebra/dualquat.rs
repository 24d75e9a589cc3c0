//! Dual quaternions (biquaternions) Q = q + q°ε, with q the principal and q° the moment part.
//!
//! In dual form Q = Q₀ + Q₁i + Q₂j + Q₃k with dual coefficients Qₙ = qₙ + qₙ°ε.

use super::{err, scale, Dual, Quat, Result, Vec3};
use std::fmt;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A dual quaternion q + q°ε: `q` the principal part, `qo` the moment (dual) part.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DualQuat {
    pub q: Quat,
    pub qo: Quat,
}

impl fmt::Display for DualQuat {
    /// `(1+0i+0j+0k)+(0+1i+2j+3k)ε`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({})+({})ε", self.q, self.qo)
    }
}

/// The absolute tolerance (times max(1, largest component)) for "Q₀ = 0" in
/// [`DualQuat::cross`] and [`crate::algebra::screw::exp`].
pub const PURE_TOL: f64 = 1e-12;

impl DualQuat {
    /// 1 + 0ε.
    pub const IDENTITY: DualQuat = DualQuat::new(Quat::IDENTITY, Quat::ZERO);
    /// 0 + 0ε.
    pub const ZERO: DualQuat = DualQuat::new(Quat::ZERO, Quat::ZERO);
    /// ε = 0 + 1ε.
    pub const EPS: DualQuat = DualQuat::new(Quat::ZERO, Quat::IDENTITY);

    /// q + q°ε.
    #[inline]
    pub const fn new(q: Quat, qo: Quat) -> DualQuat {
        DualQuat { q, qo }
    }

    /// The dual form Q₀ + Q₁i + Q₂j + Q₃k, Qₙ = qₙ + qₙ°ε.
    #[inline]
    pub fn from_duals(d: [Dual; 4]) -> DualQuat {
        DualQuat::new(
            Quat::new(d[0].a, d[1].a, d[2].a, d[3].a),
            Quat::new(d[0].b, d[1].b, d[2].b, d[3].b),
        )
    }

    /// The dual coefficients [Q₀, Q₁, Q₂, Q₃], Qₙ = qₙ + qₙ°ε.
    #[inline]
    pub fn duals(self) -> [Dual; 4] {
        let (q, o) = (self.q, self.qo);
        [
            Dual::new(q.w, o.w),
            Dual::new(q.x, o.x),
            Dual::new(q.y, o.y),
            Dual::new(q.z, o.z),
        ]
    }

    /// The scalar part Q₀ = q₀ + q₀°ε.
    #[inline]
    pub fn scalar_part(self) -> Dual {
        Dual::new(self.q.w, self.qo.w)
    }

    /// The screw (vector) part **Q** = **q** + **q**°ε as a pure dual quaternion.
    #[inline]
    pub fn screw_part(self) -> DualQuat {
        DualQuat::new(Quat::pure(self.q.vector()), Quat::pure(self.qo.vector()))
    }

    /// True when all eight components are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.q.is_finite() && self.qo.is_finite()
    }

    /// The largest |component|.
    fn max_abs(self) -> f64 {
        self.q
            .to_array()
            .into_iter()
            .chain(self.qo.to_array())
            .fold(0.0, |m: f64, c| m.max(c.abs()))
    }

    /// The quaternion conjugate Q* = q* + q°*ε.
    #[inline]
    pub fn conj(self) -> DualQuat {
        DualQuat::new(self.q.conj(), self.qo.conj())
    }

    /// The dual conjugate Q̄ = q − q°ε.
    #[inline]
    pub fn dconj(self) -> DualQuat {
        DualQuat::new(self.q, -self.qo)
    }

    /// Both conjugations, Q† = q* − q°*ε.
    #[inline]
    pub fn dagger(self) -> DualQuat {
        DualQuat::new(self.q.conj(), -self.qo.conj())
    }

    /// (P, Q) = ½(PQ* + QP*) = (p, q) + [(p°, q) + (p, q°)]ε = P₀Q₀ + P₁Q₁ + P₂Q₂ + P₃Q₃.
    #[inline]
    pub fn dot(p: DualQuat, q: DualQuat) -> Dual {
        Dual::new(
            Quat::dot(p.q, q.q),
            Quat::dot(p.qo, q.q) + Quat::dot(p.q, q.qo),
        )
    }

    /// The screw cross product of two pure dual quaternions,
    /// **P** × **Q** = **p** × **q** + (**p** × **q**° + **p**° × **q**)ε (pure).
    /// An error when P₀ or Q₀ is not 0 within [`PURE_TOL`].
    pub fn cross(p: DualQuat, q: DualQuat) -> Result<DualQuat> {
        for (name, x) in [("first", p), ("second", q)] {
            let tol = PURE_TOL * x.max_abs().max(1.0);
            if !(x.q.w.abs() <= tol && x.qo.w.abs() <= tol) {
                return err(format!(
                    "cross of dual quaternions needs pure ones, but the {name} is {x}"
                ));
            }
        }
        Ok(Self::cross_vectors(p, q))
    }

    /// The screw cross product of the vector parts, ignoring the scalar parts.
    #[inline]
    pub(crate) fn cross_vectors(p: DualQuat, q: DualQuat) -> DualQuat {
        let (pv, po) = (p.q.vector(), p.qo.vector());
        let (qv, qo) = (q.q.vector(), q.qo.vector());
        DualQuat::new(
            Quat::pure(pv.cross(qv)),
            Quat::pure(pv.cross(qo) + po.cross(qv)),
        )
    }

    /// The dual squared norm |Q|² = QQ* = |q|² + 2(q, q°)ε.
    #[inline]
    pub fn abs2(self) -> Dual {
        Dual::new(self.q.norm_squared(), 2.0 * Quat::dot(self.q, self.qo))
    }

    /// The dual norm |Q| = |q| + ((q, q°)/|q|)ε; an error for q = 0. Where |q|² would
    /// overflow or underflow the dual part is (q/|q|, q°).
    pub fn abs(self) -> Result<Dual> {
        let n = self.q.norm();
        if n == 0.0 || !n.is_finite() {
            return err(format!(
                "abs of a dual quaternion with zero principal part ({self})"
            ));
        }
        if scale::safe(self.q.norm_squared()) {
            return Ok(Dual::new(n, Quat::dot(self.q, self.qo) / n));
        }
        Ok(Dual::new(n, Quat::dot(self.q / n, self.qo)))
    }

    /// The invariant (q, q°).
    #[inline]
    pub fn invariant(self) -> f64 {
        Quat::dot(self.q, self.qo)
    }

    /// The parameter (q, q°)/|q|² (the pitch, for a pure Q); an error for q = 0. Where |q|²
    /// would overflow or underflow it is (q/|q|, q°)/|q|.
    pub fn parameter(self) -> Result<f64> {
        let n2 = self.q.norm_squared();
        if scale::safe(n2) {
            return Ok(self.invariant() / n2);
        }
        let n = self.q.norm();
        if n == 0.0 || !n.is_finite() {
            return err(format!(
                "parameter of a dual quaternion with zero principal part ({self})"
            ));
        }
        Ok(Quat::dot(self.q / n, self.qo) / n)
    }

    /// Q⁻¹ = Q* (|Q|²)⁻¹ with the dual inverse (n + sε)⁻¹ = 1/n − (s/n²)ε; an error for q = 0.
    /// Where |q|² would overflow or underflow it is q⁻¹ − q⁻¹q°q⁻¹ε with the rescaled
    /// [`Quat::inverse`].
    pub fn inverse(self) -> Result<DualQuat> {
        let n2 = self.q.norm_squared();
        if scale::safe(n2) {
            let s = 2.0 * Quat::dot(self.q, self.qo);
            return Ok(Dual::new(1.0 / n2, -s / (n2 * n2)) * self.conj());
        }
        let Ok(qi) = self.q.inverse() else {
            let why = if self.q.is_zero() {
                "with zero principal part"
            } else if self.q.is_finite() {
                "whose inverse overflows"
            } else {
                "with a non-finite principal part"
            };
            return err(format!("inverse of a dual quaternion {why} ({self})"));
        };
        Ok(DualQuat::new(qi, -(qi * self.qo * qi)))
    }

    /// The full normalisation Q/|Q| = q/|q| + (q°/|q| − (q, q°) q/|q|³)ε: the result has
    /// |q| = 1 and (q, q°) = 0. An error for q = 0.
    pub fn unit(self) -> Result<DualQuat> {
        let n = self.q.norm();
        if n == 0.0 || !n.is_finite() {
            if n.is_infinite() && self.is_finite() {
                // |q| overflows only for components near the largest real: halve them first.
                return (self * 0.5).unit();
            }
            return err(format!(
                "unit of a dual quaternion with zero principal part ({self})"
            ));
        }
        let u = self.q / n;
        let s = Quat::dot(u, self.qo) / n;
        Ok(DualQuat::new(u, self.qo / n - u * s))
    }

    /// |q| = 1 and (q, q°) = 0, both within `tol`.
    pub fn is_unit(self, tol: f64) -> bool {
        (self.q.norm() - 1.0).abs() <= tol && self.invariant().abs() <= tol
    }

    /// q₀ = 0 and q₀° = 0 within `tol`.
    pub fn is_pure(self, tol: f64) -> bool {
        self.q.w.abs() <= tol && self.qo.w.abs() <= tol
    }

    /// A unit line **v** + **m**ε: pure, ‖**v**‖ = 1 and (**v**, **m**) = 0, within `tol`.
    pub fn is_line(self, tol: f64) -> bool {
        self.is_pure(tol)
            && (self.q.vector().norm() - 1.0).abs() <= tol
            && self.q.vector().dot(self.qo.vector()).abs() <= tol
    }

    /// A plane **n** + dε in the form `plane` builds and the sandwich ΛΠΛ† preserves:
    /// the principal part is pure with a unit normal (‖**n**‖ = 1) and the moment part is a
    /// real d (its vector part 0), within `tol`. Non-unit normals are not accepted, as
    /// `is_line` does not accept non-unit directions.
    pub fn is_plane(self, tol: f64) -> bool {
        self.q.w.abs() <= tol
            && (self.q.vector().norm() - 1.0).abs() <= tol
            && self.qo.vector().norm() <= tol
    }

    /// Qⁿ by repeated squaring; Q⁻ⁿ = (Q⁻¹)ⁿ (an error for q = 0); Q⁰ = 1.
    pub fn powi(self, n: i64) -> Result<DualQuat> {
        let mut base = if n < 0 {
            self.inverse().map_err(|_| {
                super::AlgebraError::new(format!(
                    "power {n} of a dual quaternion with zero principal part ({self})"
                ))
            })?
        } else {
            self
        };
        let mut k = n.unsigned_abs();
        let mut acc = DualQuat::IDENTITY;
        while k > 0 {
            if k & 1 == 1 {
                acc *= base;
            }
            k >>= 1;
            if k > 0 {
                base = base * base;
            }
        }
        Ok(acc)
    }

    /// Q/A = Q A⁻¹ for a dual A = α + α°ε; an error for α = 0.
    pub fn checked_div_dual(self, a: Dual) -> Result<DualQuat> {
        if a.a == 0.0 {
            return err(format!(
                "division of the dual quaternion {self} by a dual number with zero real part ({a})"
            ));
        }
        Ok(self * Dual::new(1.0 / a.a, -a.b / (a.a * a.a)))
    }

    /// The screw part's dual length squared ‖**Q**‖² = (**q**, **q**) + 2(**q**, **q**°)ε.
    #[inline]
    pub fn screw_norm_squared(self) -> Dual {
        let v = self.q.vector();
        Dual::new(v.norm_squared(), 2.0 * v.dot(self.qo.vector()))
    }

    /// The principal vector part **q**.
    #[inline]
    pub fn principal_vector(self) -> Vec3 {
        self.q.vector()
    }

    /// The moment vector part **q**°.
    #[inline]
    pub fn moment_vector(self) -> Vec3 {
        self.qo.vector()
    }
}

impl Mul for DualQuat {
    type Output = DualQuat;
    /// PQ = pq + (pq° + p°q)ε.
    #[inline]
    fn mul(self, o: DualQuat) -> DualQuat {
        DualQuat::new(self.q * o.q, self.q * o.qo + self.qo * o.q)
    }
}

impl Mul<Quat> for DualQuat {
    type Output = DualQuat;
    /// (p + p°ε) q = pq + p°q ε.
    #[inline]
    fn mul(self, q: Quat) -> DualQuat {
        DualQuat::new(self.q * q, self.qo * q)
    }
}

impl Mul<DualQuat> for Quat {
    type Output = DualQuat;
    /// p (q + q°ε) = pq + pq° ε.
    #[inline]
    fn mul(self, o: DualQuat) -> DualQuat {
        DualQuat::new(self * o.q, self * o.qo)
    }
}

impl Mul<Dual> for DualQuat {
    type Output = DualQuat;
    /// QA = AQ = αq + (αq° + α°q)ε for A = α + α°ε.
    #[inline]
    fn mul(self, a: Dual) -> DualQuat {
        DualQuat::new(self.q * a.a, self.qo * a.a + self.q * a.b)
    }
}

impl Mul<DualQuat> for Dual {
    type Output = DualQuat;
    /// AQ = αq + (αq° + α°q)ε for A = α + α°ε.
    #[inline]
    fn mul(self, o: DualQuat) -> DualQuat {
        o * self
    }
}

impl Mul<f64> for DualQuat {
    type Output = DualQuat;
    /// sq + sq°ε.
    #[inline]
    fn mul(self, s: f64) -> DualQuat {
        DualQuat::new(self.q * s, self.qo * s)
    }
}

impl Mul<DualQuat> for f64 {
    type Output = DualQuat;
    /// sq + sq°ε.
    #[inline]
    fn mul(self, o: DualQuat) -> DualQuat {
        o * self
    }
}

impl Div<f64> for DualQuat {
    type Output = DualQuat;
    /// q/s + (q°/s)ε (f64 semantics for s = 0).
    #[inline]
    fn div(self, s: f64) -> DualQuat {
        DualQuat::new(self.q / s, self.qo / s)
    }
}

impl Add for DualQuat {
    type Output = DualQuat;
    /// (p + q) + (p° + q°)ε.
    #[inline]
    fn add(self, o: DualQuat) -> DualQuat {
        DualQuat::new(self.q + o.q, self.qo + o.qo)
    }
}

impl Sub for DualQuat {
    type Output = DualQuat;
    /// (p − q) + (p° − q°)ε.
    #[inline]
    fn sub(self, o: DualQuat) -> DualQuat {
        DualQuat::new(self.q - o.q, self.qo - o.qo)
    }
}

impl Neg for DualQuat {
    type Output = DualQuat;
    /// −q − q°ε.
    #[inline]
    fn neg(self) -> DualQuat {
        DualQuat::new(-self.q, -self.qo)
    }
}

impl Add<Dual> for DualQuat {
    type Output = DualQuat;
    /// Q + A, adding A = α + α°ε to the scalar part Q₀.
    #[inline]
    fn add(self, a: Dual) -> DualQuat {
        DualQuat::new(self.q + a.a, self.qo + a.b)
    }
}

impl Add<DualQuat> for Dual {
    type Output = DualQuat;
    /// A + Q, adding A to the scalar part Q₀.
    #[inline]
    fn add(self, o: DualQuat) -> DualQuat {
        o + self
    }
}

impl Add<f64> for DualQuat {
    type Output = DualQuat;
    /// Q + s, adding s to q₀.
    #[inline]
    fn add(self, s: f64) -> DualQuat {
        DualQuat::new(self.q + s, self.qo)
    }
}

impl Add<DualQuat> for f64 {
    type Output = DualQuat;
    /// s + Q, adding s to q₀.
    #[inline]
    fn add(self, o: DualQuat) -> DualQuat {
        o + self
    }
}

impl Sub<f64> for DualQuat {
    type Output = DualQuat;
    /// Q − s.
    #[inline]
    fn sub(self, s: f64) -> DualQuat {
        DualQuat::new(self.q - s, self.qo)
    }
}

impl Sub<DualQuat> for f64 {
    type Output = DualQuat;
    /// s − Q.
    #[inline]
    fn sub(self, o: DualQuat) -> DualQuat {
        -o + self
    }
}

impl From<Quat> for DualQuat {
    /// q + 0ε.
    #[inline]
    fn from(q: Quat) -> DualQuat {
        DualQuat::new(q, Quat::ZERO)
    }
}

impl From<Dual> for DualQuat {
    /// a + bε as the scalar dual quaternion.
    #[inline]
    fn from(d: Dual) -> DualQuat {
        DualQuat::new(Quat::scalar(d.a), Quat::scalar(d.b))
    }
}

impl AddAssign for DualQuat {
    #[inline]
    fn add_assign(&mut self, o: DualQuat) {
        *self = *self + o;
    }
}

impl SubAssign for DualQuat {
    #[inline]
    fn sub_assign(&mut self, o: DualQuat) {
        *self = *self - o;
    }
}

impl MulAssign for DualQuat {
    #[inline]
    fn mul_assign(&mut self, o: DualQuat) {
        *self = *self * o;
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::algebra::quat::tests::{arb_quat, qclose};
    use nalgebra as na;
    use proptest::prelude::*;

    pub fn dqclose(p: DualQuat, q: DualQuat, tol: f64) -> bool {
        qclose(p.q, q.q, tol) && qclose(p.qo, q.qo, tol)
    }

    pub fn dclose(x: Dual, y: Dual, tol: f64) -> bool {
        (x.a - y.a).abs() <= tol * (1.0 + x.a.abs()) && (x.b - y.b).abs() <= tol * (1.0 + x.b.abs())
    }

    pub fn arb_dq() -> impl Strategy<Value = DualQuat> {
        (arb_quat(), arb_quat()).prop_map(|(q, qo)| DualQuat::new(q, qo))
    }

    /// The product in dual form, PQ = P₀Q₀ − (**P**, **Q**) + P₀**Q** + Q₀**P** + **P** × **Q**,
    /// computed with dual arithmetic only, as an independent check of `Mul`.
    fn dual_form_product(p: DualQuat, q: DualQuat) -> DualQuat {
        let [p0, p1, p2, p3] = p.duals();
        let [q0, q1, q2, q3] = q.duals();
        DualQuat::from_duals([
            p0 * q0 - (p1 * q1 + p2 * q2 + p3 * q3),
            p0 * q1 + q0 * p1 + (p2 * q3 - p3 * q2),
            p0 * q2 + q0 * p2 + (p3 * q1 - p1 * q3),
            p0 * q3 + q0 * p3 + (p1 * q2 - p2 * q1),
        ])
    }

    #[test]
    fn eps_squares_to_zero_and_commutes() {
        assert_eq!(DualQuat::EPS * DualQuat::EPS, DualQuat::ZERO);
        let q = DualQuat::new(Quat::new(1.0, 2.0, 3.0, 4.0), Quat::new(5.0, 6.0, 7.0, 8.0));
        assert_eq!(DualQuat::EPS * q, q * DualQuat::EPS);
        assert_eq!(DualQuat::EPS * q, DualQuat::new(Quat::ZERO, q.q));
        assert_eq!(DualQuat::IDENTITY * q, q);
        assert_eq!(
            format!(
                "{}",
                DualQuat::new(Quat::IDENTITY, Quat::new(0.0, 1.0, 2.0, 3.0))
            ),
            "(1+0i+0j+0k)+(0+1i+2j+3k)ε"
        );
    }

    #[test]
    fn conjugations() {
        let q = Quat::new(1.0, 2.0, 3.0, 4.0);
        let o = Quat::new(5.0, 6.0, 7.0, 8.0);
        let x = DualQuat::new(q, o);
        assert_eq!(
            x.conj(),
            DualQuat::new(
                Quat::new(1.0, -2.0, -3.0, -4.0),
                Quat::new(5.0, -6.0, -7.0, -8.0)
            )
        );
        assert_eq!(
            x.dconj(),
            DualQuat::new(q, Quat::new(-5.0, -6.0, -7.0, -8.0))
        );
        assert_eq!(
            x.dagger(),
            DualQuat::new(
                Quat::new(1.0, -2.0, -3.0, -4.0),
                Quat::new(-5.0, 6.0, 7.0, 8.0)
            )
        );
        assert_eq!(x.dagger(), x.conj().dconj());
    }

    #[test]
    fn norms_and_invariants() {
        let x = DualQuat::new(
            Quat::new(1.0, 2.0, 2.0, 0.0),
            Quat::new(0.5, 1.0, -1.0, 3.0),
        );
        // |q|² = 9, (q, q°) = 0.5 + 2 − 2 = 0.5
        assert_eq!(x.abs2(), Dual::new(9.0, 1.0));
        assert_eq!(x.invariant(), 0.5);
        assert_eq!(x.parameter().unwrap(), 0.5 / 9.0);
        let a = x.abs().unwrap();
        assert!(dclose(a, Dual::new(3.0, 0.5 / 3.0), 1e-15));
        assert!(dclose(a * a, x.abs2(), 1e-15));
        // QQ* = |Q|²
        let qq = x * x.conj();
        assert!(dqclose(qq, DualQuat::from(x.abs2()), 1e-15));
        let u = x.unit().unwrap();
        assert!(u.is_unit(1e-15));
        assert!(dqclose(u * a, x, 1e-15));
        let inv = x.inverse().unwrap();
        assert!(dqclose(inv * x, DualQuat::IDENTITY, 1e-15));
        assert!(dqclose(x * inv, DualQuat::IDENTITY, 1e-15));
        assert!(DualQuat::EPS.inverse().is_err());
        assert!(DualQuat::EPS.unit().is_err());
        assert!(DualQuat::EPS.abs().is_err());
        assert!(DualQuat::EPS.parameter().is_err());
        assert!(DualQuat::EPS.powi(-2).is_err());
        assert!(x.checked_div_dual(Dual::EPS).is_err());
        let d = x.checked_div_dual(Dual::new(2.0, 1.0)).unwrap();
        assert!(dqclose(d * Dual::new(2.0, 1.0), x, 1e-15));
    }

    #[test]
    fn dual_form_round_trip_and_pure_product() {
        let x = DualQuat::new(Quat::new(1.0, 2.0, 3.0, 4.0), Quat::new(5.0, 6.0, 7.0, 8.0));
        assert_eq!(DualQuat::from_duals(x.duals()), x);
        assert_eq!(x.duals()[2], Dual::new(3.0, 7.0));
        // for pure ones PQ = −(P, Q) + P × Q, PP = −‖P‖²
        let p = x.screw_part();
        let q = DualQuat::new(
            Quat::new(0.0, -1.0, 0.5, 2.0),
            Quat::new(0.0, 0.3, 0.2, -0.1),
        );
        let pq = p * q;
        let expect = DualQuat::cross(p, q).unwrap() - DualQuat::from(DualQuat::dot(p, q));
        assert!(dqclose(pq, expect, 1e-15));
        assert!(dqclose(
            p * p,
            -DualQuat::from(p.screw_norm_squared()),
            1e-15
        ));
        assert!(DualQuat::cross(x, q).is_err());
        assert!(DualQuat::cross(q, x).is_err());
    }

    #[test]
    fn predicates() {
        let line = DualQuat::new(Quat::new(0.0, 0.0, 0.0, 1.0), Quat::new(0.0, 1.0, 2.0, 0.0));
        assert!(line.is_pure(1e-9) && line.is_line(1e-9) && line.is_unit(1e-9));
        let not_line = DualQuat::new(Quat::new(0.0, 0.0, 0.0, 1.0), Quat::new(0.0, 1.0, 2.0, 0.1));
        assert!(not_line.is_pure(1e-9) && !not_line.is_line(1e-9));
        let plane = DualQuat::new(Quat::new(0.0, 0.0, 0.0, 1.0), Quat::scalar(-2.0));
        assert!(plane.is_plane(1e-9) && !plane.is_pure(1e-9) && !line.is_plane(1e-9));
        assert!(!DualQuat::new(Quat::new(0.0, 0.0, 0.0, 2.0), Quat::scalar(-2.0)).is_plane(1e-9));
        assert!(DualQuat::IDENTITY.is_unit(0.0) && !DualQuat::IDENTITY.is_pure(1e-9));
    }

    #[test]
    fn powers() {
        let x = DualQuat::new(
            Quat::new(0.9, 0.2, -0.1, 0.3),
            Quat::new(0.1, 0.4, 0.2, -0.3),
        );
        assert!(dqclose(x.powi(3).unwrap(), x * x * x, 1e-14));
        assert!(dqclose(
            x.powi(-3).unwrap() * x * x * x,
            DualQuat::IDENTITY,
            1e-13
        ));
        assert_eq!(x.powi(0).unwrap(), DualQuat::IDENTITY);
        assert!(dqclose(
            x.powi(10).unwrap(),
            x.powi(4).unwrap() * x.powi(6).unwrap(),
            1e-13
        ));
    }

    proptest! {
        #[test]
        fn product_matches_the_dual_form(p in arb_dq(), q in arb_dq()) {
            prop_assert!(dqclose(p * q, dual_form_product(p, q), 1e-12));
        }

        #[test]
        fn conjugations_reverse_or_keep_order(p in arb_dq(), q in arb_dq()) {
            prop_assert!(dqclose((p * q).conj(), q.conj() * p.conj(), 1e-12));
            prop_assert!(dqclose((p * q).dagger(), q.dagger() * p.dagger(), 1e-12));
            prop_assert!(dqclose((p * q).dconj(), p.dconj() * q.dconj(), 1e-12));
        }

        #[test]
        fn product_is_associative(p in arb_dq(), q in arb_dq(), r in arb_dq()) {
            prop_assert!(dqclose((p * q) * r, p * (q * r), 1e-12));
        }

        #[test]
        fn norm_is_multiplicative(p in arb_dq(), q in arb_dq()) {
            prop_assume!(p.q.norm() > 0.1 && q.q.norm() > 0.1);
            let lhs = (p * q).abs().unwrap();
            let rhs = p.abs().unwrap() * q.abs().unwrap();
            prop_assert!(dclose(lhs, rhs, 1e-12));
            prop_assert!(dclose((p * q).abs2(), p.abs2() * q.abs2(), 1e-12));
        }

        #[test]
        fn dot_is_half_the_symmetric_product(p in arb_dq(), q in arb_dq()) {
            let half = (p * q.conj() + q * p.conj()) * 0.5;
            prop_assert!(dqclose(half, DualQuat::from(DualQuat::dot(p, q)), 1e-12));
            let [p0, p1, p2, p3] = p.duals();
            let [q0, q1, q2, q3] = q.duals();
            prop_assert!(dclose(DualQuat::dot(p, q), p0 * q0 + p1 * q1 + p2 * q2 + p3 * q3, 1e-12));
        }

        #[test]
        fn dual_scalar_product(p in arb_dq(), a in -3.0..3.0f64, b in -3.0..3.0f64) {
            let d = Dual::new(a, b);
            prop_assert!(dqclose(d * p, DualQuat::from(d) * p, 1e-12));
            prop_assert!(dqclose(p * d, p * DualQuat::from(d), 1e-12));
        }

        #[test]
        fn unit_and_inverse(p in arb_dq()) {
            prop_assume!(p.q.norm() > 0.1);
            let u = p.unit().unwrap();
            prop_assert!(u.is_unit(1e-12));
            prop_assert!(dqclose(u * p.abs().unwrap(), p, 1e-12));
            prop_assert!(dqclose(p * p.inverse().unwrap(), DualQuat::IDENTITY, 1e-11));
        }

        #[test]
        fn product_agrees_with_nalgebra(p in arb_dq(), q in arb_dq()) {
            let to_na = |x: DualQuat| na::DualQuaternion::from_real_and_dual(
                na::Quaternion::new(x.q.w, x.q.x, x.q.y, x.q.z),
                na::Quaternion::new(x.qo.w, x.qo.x, x.qo.y, x.qo.z));
            let r = to_na(p) * to_na(q);
            let ours = p * q;
            let theirs = DualQuat::new(
                Quat::new(r.real.w, r.real.i, r.real.j, r.real.k),
                Quat::new(r.dual.w, r.dual.i, r.dual.j, r.dual.k));
            prop_assert!(dqclose(ours, theirs, 1e-12));
        }
    }
}
