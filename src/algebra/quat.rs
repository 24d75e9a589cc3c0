//! Hamilton quaternions q = w + xi + yj + zk with i² = j² = k² = ijk = −1.

use super::format::{write_real, write_term};
use super::{err, fmt_real, scale, Result, Vec3};
use std::fmt::{self, Write};
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A quaternion q = w + xi + yj + zk = w + **q** (scalar part w, vector part (x, y, z)).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Quat {
    pub w: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl fmt::Display for Quat {
    /// `1+2i+3j-4k` (all four terms).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_real(f, self.w)?;
        for (c, unit) in [(self.x, 'i'), (self.y, 'j'), (self.z, 'k')] {
            write_term(f, c)?;
            f.write_char(unit)?;
        }
        Ok(())
    }
}

/// sin(x)/x, accurate near 0.
#[inline]
pub(crate) fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        let x2 = x * x;
        1.0 - x2 / 6.0 + x2 * x2 / 120.0
    } else {
        x.sin() / x
    }
}

/// The tolerance on ‖RᵀR − I‖ (entrywise) and |det R − 1| for [`Quat::from_matrix`].
pub const ROTATION_MATRIX_TOL: f64 = 1e-6;

impl Quat {
    /// 0.
    pub const ZERO: Quat = Quat::new(0.0, 0.0, 0.0, 0.0);
    /// 1, the identity rotation.
    pub const IDENTITY: Quat = Quat::new(1.0, 0.0, 0.0, 0.0);
    /// i.
    pub const I: Quat = Quat::new(0.0, 1.0, 0.0, 0.0);
    /// j.
    pub const J: Quat = Quat::new(0.0, 0.0, 1.0, 0.0);
    /// k.
    pub const K: Quat = Quat::new(0.0, 0.0, 0.0, 1.0);

    /// w + xi + yj + zk.
    #[inline]
    pub const fn new(w: f64, x: f64, y: f64, z: f64) -> Quat {
        Quat { w, x, y, z }
    }

    /// w + **v**.
    #[inline]
    pub const fn from_parts(w: f64, v: Vec3) -> Quat {
        Quat::new(w, v.x, v.y, v.z)
    }

    /// The pure quaternion 0 + **v**.
    #[inline]
    pub const fn pure(v: Vec3) -> Quat {
        Quat::new(0.0, v.x, v.y, v.z)
    }

    /// The real quaternion w + 0.
    #[inline]
    pub const fn scalar(w: f64) -> Quat {
        Quat::new(w, 0.0, 0.0, 0.0)
    }

    /// The vector part **q** = (x, y, z).
    #[inline]
    pub fn vector(self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }

    /// [w, x, y, z].
    #[inline]
    pub fn to_array(self) -> [f64; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// The conjugate q* = q₀ − **q**.
    #[inline]
    pub fn conj(self) -> Quat {
        Quat::new(self.w, -self.x, -self.y, -self.z)
    }

    /// |q|² = q q* = q₀² + q₁² + q₂² + q₃².
    #[inline]
    pub fn norm_squared(self) -> f64 {
        self.w * self.w + self.x * self.x + self.y * self.y + self.z * self.z
    }

    /// |q| = √(q q*), without overflow or underflow for components from 1e-308 to 1e308.
    #[inline]
    pub fn norm(self) -> f64 {
        scale::norm(self.norm_squared(), &self.to_array())
    }

    /// True when every component is zero (of either sign).
    #[inline]
    pub fn is_zero(self) -> bool {
        self == Quat::ZERO
    }

    /// The 4-D dot product (p, q) = ½(pq* + qp*) = p₀q₀ + (**p**, **q**).
    #[inline]
    pub fn dot(p: Quat, q: Quat) -> f64 {
        p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z
    }

    /// The pure quaternion of the cross product of the vector parts, 0 + **p** × **q**.
    #[inline]
    pub fn cross(p: Quat, q: Quat) -> Quat {
        Quat::pure(p.vector().cross(q.vector()))
    }

    /// True when all four components are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// q⁻¹ = q*/|q|²; an error for q = 0, a non-finite q, or a q so small that q⁻¹
    /// overflows. Where |q|² would overflow or underflow it is (q*/|q|)/|q|.
    pub fn inverse(self) -> Result<Quat> {
        let n2 = self.norm_squared();
        if scale::safe(n2) {
            return Ok(self.conj() / n2);
        }
        // |q| overflows only for components near the largest real: halve them, then halve q⁻¹.
        let (h, back) = if self.norm().is_finite() {
            (self, 1.0)
        } else {
            (self * 0.5, 0.5)
        };
        let n = h.norm();
        let inv = h.conj() / n / n * back;
        if self.is_zero() || !self.is_finite() || !inv.is_finite() {
            return err(format!("inverse of the quaternion {self}"));
        }
        Ok(inv)
    }

    /// q/|q|; an error for q = 0 or a non-finite q.
    pub fn unit(self) -> Result<Quat> {
        if self.is_zero() || !self.is_finite() {
            return err(format!("unit of the quaternion {self}"));
        }
        let n = self.norm();
        if n.is_finite() {
            return Ok(self / n);
        }
        // |q| overflows only for components near the largest real: halve them first.
        Ok((self * 0.5) / (self * 0.5).norm())
    }

    /// exp q = e^w (cos‖**q**‖ + sin‖**q**‖ **q**/‖**q**‖).
    pub fn exp(self) -> Quat {
        let v = self.vector();
        let n = v.norm();
        let e = self.w.exp();
        Quat::from_parts(e * n.cos(), v * (e * sinc(n)))
    }

    /// log q = ln|q| + atan2(‖**q**‖, w) **q**/‖**q**‖; an error for q = 0. For a negative
    /// real q the (non-unique) vector part is chosen as π**i**.
    pub fn log(self) -> Result<Quat> {
        let n = self.norm();
        if n == 0.0 || !n.is_finite() {
            return err(format!("log of the quaternion {self}"));
        }
        let v = self.vector();
        let vn = v.norm();
        let ln = n.ln();
        if vn == 0.0 {
            return Ok(if self.w > 0.0 {
                Quat::scalar(ln)
            } else {
                Quat::new(ln, std::f64::consts::PI, 0.0, 0.0)
            });
        }
        let angle = vn.atan2(self.w);
        Ok(Quat::from_parts(ln, v * (angle / vn)))
    }

    /// qⁿ by repeated squaring; q⁻ⁿ = (q⁻¹)ⁿ (an error for q = 0); q⁰ = 1.
    pub fn powi(self, n: i64) -> Result<Quat> {
        let mut base = if n < 0 {
            self.inverse().map_err(|_| {
                super::AlgebraError::new(format!("power {n} of the quaternion {self}"))
            })?
        } else {
            self
        };
        let mut k = n.unsigned_abs();
        let mut acc = Quat::IDENTITY;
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

    /// qᵗ = exp(t log q); for an integer t exactly qᵗ, the repeated product of
    /// [`Quat::powi`] (so 0⁰ = 1). Otherwise 0ᵗ = 0 for t > 0, an error for q = 0 and t < 0.
    pub fn powf(self, t: f64) -> Result<Quat> {
        if t.fract() == 0.0 && t.abs() < 9.0e15 {
            return self.powi(t as i64);
        }
        if self.is_zero() {
            if t > 0.0 {
                return Ok(Quat::ZERO);
            }
            return err(format!("power {} of the quaternion {self}", fmt_real(t)));
        }
        Ok((self.log()? * t).exp())
    }

    /// Spherical linear interpolation along the shorter arc:
    /// slerp(p, q, t) = sin((1−t)Ω)/sin Ω p + sin(tΩ)/sin Ω q, Ω the angle between unit(p)
    /// and ±unit(q) (q is negated when (p, q) < 0). The inputs are normalised (zero is an
    /// error). Computed with sinc so that it is exact for p = q (and p = −q, the same rotation,
    /// which gives the constant p); at t = 1 the result is q or −q.
    pub fn slerp(p: Quat, q: Quat, t: f64) -> Result<Quat> {
        let p = p
            .unit()
            .map_err(|_| super::AlgebraError::new(format!("slerp from the quaternion {p}")))?;
        let mut q = q
            .unit()
            .map_err(|_| super::AlgebraError::new(format!("slerp to the quaternion {q}")))?;
        if Quat::dot(p, q) < 0.0 {
            q = -q;
        }
        // Ω = 2 atan2(|q − p|, |q + p|) is accurate at both ends.
        let omega = 2.0 * (q - p).norm().atan2((q + p).norm());
        let s = sinc(omega);
        let c0 = (1.0 - t) * sinc((1.0 - t) * omega) / s;
        let c1 = t * sinc(t * omega) / s;
        Ok(p * c0 + q * c1)
    }

    /// The rotation by θ about the axis through the origin along **a**:
    /// cos(θ/2) + sin(θ/2) unit(**a**); an error for a zero axis.
    pub fn from_axis_angle(theta: f64, axis: Vec3) -> Result<Quat> {
        let Some(a) = axis.try_unit() else {
            return err(format!("rotation about the zero axis {axis}"));
        };
        let (s, c) = (0.5 * theta).sin_cos();
        Ok(Quat::from_parts(c, a * s))
    }

    /// vec(q p q⁻¹) = p + (2/|q|²)(w **q** × p + **q** × (**q** × p)); an error for q = 0.
    #[inline]
    pub fn rotate(self, p: Vec3) -> Result<Vec3> {
        let n2 = self.norm_squared();
        if !scale::safe(n2) {
            // |q|² overflows or underflows (or q = 0): the same turn by q/|q|.
            return match self.unit() {
                Ok(u) => u.rotate(p),
                Err(_) => err(format!("rotate by the quaternion {self}")),
            };
        }
        let v = self.vector();
        let t = v.cross(p) * (2.0 / n2);
        Ok(p + t * self.w + v.cross(t))
    }

    /// The rotation matrix R of unit(q) (the standard one, see FORMULAS.md):
    /// R₀₀ = λ₀²+λ₁²−λ₂²−λ₃², R₀₁ = 2(λ₁λ₂ − λ₀λ₃), … all divided by |q|² so that a non-unit
    /// q still gives a rotation (of any size: q/|q| where |q|² would overflow or underflow).
    /// The zero quaternion gives the zero matrix.
    pub fn to_matrix(self) -> [[f64; 3]; 3] {
        let n2 = self.norm_squared();
        if !scale::safe(n2) {
            if let Ok(u) = self.unit() {
                return u.to_matrix();
            }
        }
        let s = if n2 == 0.0 { 0.0 } else { 1.0 / n2 };
        let Quat { w, x, y, z } = self;
        [
            [
                (w * w + x * x - y * y - z * z) * s,
                2.0 * (x * y - w * z) * s,
                2.0 * (x * z + w * y) * s,
            ],
            [
                2.0 * (x * y + w * z) * s,
                (w * w - x * x + y * y - z * z) * s,
                2.0 * (y * z - w * x) * s,
            ],
            [
                2.0 * (x * z - w * y) * s,
                2.0 * (y * z + w * x) * s,
                (w * w - x * x - y * y + z * z) * s,
            ],
        ]
    }

    /// The unit quaternion (w ≥ 0; for w = 0 the first non-zero of x, y, z is positive) of a
    /// rotation matrix, by Shepperd's method (the largest of the trace and the diagonal picks
    /// the component computed by a square root). An error for a non-finite matrix or one that
    /// is not a rotation (RᵀR = I, det R = 1) within [`ROTATION_MATRIX_TOL`].
    pub fn from_matrix(m: [[f64; 3]; 3]) -> Result<Quat> {
        if !m.iter().flatten().all(|v| v.is_finite()) {
            return err(format!(
                "quaternion from a non-finite matrix {}",
                fmt_matrix3(&m)
            ));
        }
        let mut worst: f64 = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                let dot: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
                let id = if i == j { 1.0 } else { 0.0 };
                worst = worst.max((dot - id).abs());
            }
        }
        let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        if worst > ROTATION_MATRIX_TOL || (det - 1.0).abs() > ROTATION_MATRIX_TOL {
            return err(format!(
                "quaternion from a matrix that is not a rotation {}",
                fmt_matrix3(&m)
            ));
        }
        let tr = m[0][0] + m[1][1] + m[2][2];
        let q = if tr >= m[0][0] && tr >= m[1][1] && tr >= m[2][2] {
            let w = 0.5 * (1.0 + tr).max(0.0).sqrt();
            let f = 0.25 / w;
            Quat::new(
                w,
                (m[2][1] - m[1][2]) * f,
                (m[0][2] - m[2][0]) * f,
                (m[1][0] - m[0][1]) * f,
            )
        } else if m[0][0] >= m[1][1] && m[0][0] >= m[2][2] {
            let x = 0.5 * (1.0 + m[0][0] - m[1][1] - m[2][2]).max(0.0).sqrt();
            let f = 0.25 / x;
            Quat::new(
                (m[2][1] - m[1][2]) * f,
                x,
                (m[0][1] + m[1][0]) * f,
                (m[0][2] + m[2][0]) * f,
            )
        } else if m[1][1] >= m[2][2] {
            let y = 0.5 * (1.0 - m[0][0] + m[1][1] - m[2][2]).max(0.0).sqrt();
            let f = 0.25 / y;
            Quat::new(
                (m[0][2] - m[2][0]) * f,
                (m[0][1] + m[1][0]) * f,
                y,
                (m[1][2] + m[2][1]) * f,
            )
        } else {
            let z = 0.5 * (1.0 - m[0][0] - m[1][1] + m[2][2]).max(0.0).sqrt();
            let f = 0.25 / z;
            Quat::new(
                (m[1][0] - m[0][1]) * f,
                (m[0][2] + m[2][0]) * f,
                (m[1][2] + m[2][1]) * f,
                z,
            )
        };
        let q = q.unit()?;
        Ok(q.canonical())
    }

    /// ±q with w ≥ 0 (for w = 0: the first non-zero of x, y, z positive); −0 becomes 0.
    pub fn canonical(self) -> Quat {
        let first = [self.w, self.x, self.y, self.z]
            .into_iter()
            .find(|c| *c != 0.0)
            .unwrap_or(0.0);
        let q = if first < 0.0 { -self } else { self };
        Quat::new(q.w + 0.0, q.x + 0.0, q.y + 0.0, q.z + 0.0)
    }
}

pub(crate) fn fmt_matrix3(m: &[[f64; 3]; 3]) -> String {
    let rows: Vec<String> = m
        .iter()
        .map(|r| {
            let v: Vec<String> = r.iter().map(|x| fmt_real(*x)).collect();
            format!("{{{}}}", v.join(","))
        })
        .collect();
    format!("{{{}}}", rows.join(","))
}

impl Mul for Quat {
    type Output = Quat;
    /// The Hamilton product pq = (p₀q₀ − (**p**, **q**)) + p₀**q** + q₀**p** + **p** × **q**.
    #[inline]
    fn mul(self, q: Quat) -> Quat {
        let p = self;
        Quat::new(
            p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
            p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
            p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
            p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w,
        )
    }
}

impl Add for Quat {
    type Output = Quat;
    /// Componentwise p + q.
    #[inline]
    fn add(self, q: Quat) -> Quat {
        Quat::new(self.w + q.w, self.x + q.x, self.y + q.y, self.z + q.z)
    }
}

impl Sub for Quat {
    type Output = Quat;
    /// Componentwise p − q.
    #[inline]
    fn sub(self, q: Quat) -> Quat {
        Quat::new(self.w - q.w, self.x - q.x, self.y - q.y, self.z - q.z)
    }
}

impl Neg for Quat {
    type Output = Quat;
    /// −q.
    #[inline]
    fn neg(self) -> Quat {
        Quat::new(-self.w, -self.x, -self.y, -self.z)
    }
}

impl Mul<f64> for Quat {
    type Output = Quat;
    /// qs, componentwise.
    #[inline]
    fn mul(self, s: f64) -> Quat {
        Quat::new(self.w * s, self.x * s, self.y * s, self.z * s)
    }
}

impl Mul<Quat> for f64 {
    type Output = Quat;
    /// sq, componentwise.
    #[inline]
    fn mul(self, q: Quat) -> Quat {
        q * self
    }
}

impl Div<f64> for Quat {
    type Output = Quat;
    /// q/s, componentwise (f64 semantics for s = 0).
    #[inline]
    fn div(self, s: f64) -> Quat {
        Quat::new(self.w / s, self.x / s, self.y / s, self.z / s)
    }
}

impl Add<f64> for Quat {
    type Output = Quat;
    /// (w + s) + **q**.
    #[inline]
    fn add(self, s: f64) -> Quat {
        Quat::new(self.w + s, self.x, self.y, self.z)
    }
}

impl Add<Quat> for f64 {
    type Output = Quat;
    /// (s + w) + **q**.
    #[inline]
    fn add(self, q: Quat) -> Quat {
        q + self
    }
}

impl Sub<f64> for Quat {
    type Output = Quat;
    /// (w − s) + **q**.
    #[inline]
    fn sub(self, s: f64) -> Quat {
        Quat::new(self.w - s, self.x, self.y, self.z)
    }
}

impl Sub<Quat> for f64 {
    type Output = Quat;
    /// (s − w) − **q**.
    #[inline]
    fn sub(self, q: Quat) -> Quat {
        -q + self
    }
}

impl AddAssign for Quat {
    #[inline]
    fn add_assign(&mut self, q: Quat) {
        *self = *self + q;
    }
}

impl SubAssign for Quat {
    #[inline]
    fn sub_assign(&mut self, q: Quat) {
        *self = *self - q;
    }
}

impl MulAssign for Quat {
    #[inline]
    fn mul_assign(&mut self, q: Quat) {
        *self = *self * q;
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use nalgebra as na;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    pub fn qclose(p: Quat, q: Quat, tol: f64) -> bool {
        (p - q).norm() <= tol * (1.0 + p.norm().max(q.norm()))
    }

    pub fn vclose(a: Vec3, b: Vec3, tol: f64) -> bool {
        (a - b).norm() <= tol * (1.0 + a.norm().max(b.norm()))
    }

    pub fn arb_quat() -> impl Strategy<Value = Quat> {
        (-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64)
            .prop_map(|(w, x, y, z)| Quat::new(w, x, y, z))
    }

    pub fn arb_vec() -> impl Strategy<Value = Vec3> {
        (-5.0..5.0f64, -5.0..5.0f64, -5.0..5.0f64).prop_map(|(x, y, z)| Vec3::new(x, y, z))
    }

    pub fn arb_axis() -> impl Strategy<Value = Vec3> {
        arb_vec().prop_filter("non-zero axis", |v| v.norm() > 1e-3)
    }

    fn to_na(q: Quat) -> na::Quaternion<f64> {
        na::Quaternion::new(q.w, q.x, q.y, q.z)
    }

    #[test]
    fn units_multiply_by_hamilton_rules() {
        let (i, j, k) = (Quat::I, Quat::J, Quat::K);
        let m1 = -Quat::IDENTITY;
        assert_eq!(i * i, m1);
        assert_eq!(j * j, m1);
        assert_eq!(k * k, m1);
        assert_eq!(i * j * k, m1);
        assert_eq!(i * j, k);
        assert_eq!(j * k, i);
        assert_eq!(k * i, j);
        assert_eq!(j * i, -k);
        assert_eq!(k * j, -i);
        assert_eq!(i * k, -j);
    }

    #[test]
    fn pure_product_is_minus_dot_plus_cross() {
        let p = Vec3::new(1.0, 2.0, 3.0);
        let q = Vec3::new(-2.0, 0.5, 4.0);
        let prod = Quat::pure(p) * Quat::pure(q);
        assert_eq!(prod, Quat::from_parts(-p.dot(q), p.cross(q)));
        assert_eq!(
            Quat::cross(Quat::pure(p), Quat::pure(q)),
            Quat::pure(p.cross(q))
        );
    }

    #[test]
    fn conjugate_norm_dot() {
        let q = Quat::new(1.0, -2.0, 3.0, 0.5);
        let p = Quat::new(0.5, 1.0, 1.0, -1.0);
        assert_eq!(q.conj(), Quat::new(1.0, 2.0, -3.0, -0.5));
        assert_eq!(q * q.conj(), Quat::scalar(q.norm_squared()));
        assert_eq!(q.norm_squared(), 1.0 + 4.0 + 9.0 + 0.25);
        let half = (p * q.conj() + q * p.conj()) * 0.5;
        assert!(qclose(half, Quat::scalar(Quat::dot(p, q)), 1e-15));
        assert_eq!(Quat::dot(p, q), 0.5 - 2.0 + 3.0 - 0.5);
        assert!(qclose(q * q.inverse().unwrap(), Quat::IDENTITY, 1e-15));
        assert!((q.unit().unwrap().norm() - 1.0).abs() < 1e-15);
        assert!(Quat::ZERO.inverse().is_err());
        assert!(Quat::ZERO.unit().is_err());
        assert!(Quat::ZERO.log().is_err());
        assert!(Quat::ZERO.powi(-1).is_err());
        assert_eq!(format!("{}", Quat::new(1.0, 2.0, 3.0, -4.0)), "1+2i+3j-4k");
    }

    #[test]
    fn rotation_by_axis_angle() {
        let q = Quat::from_axis_angle(FRAC_PI_2, Vec3::new(0.0, 0.0, 5.0)).unwrap();
        assert!(vclose(q.rotate(Vec3::X).unwrap(), Vec3::Y, 1e-15));
        // q p q* with unit q
        let p = Vec3::new(1.0, 2.0, 3.0);
        let s = q * Quat::pure(p) * q.conj();
        assert!(vclose(q.rotate(p).unwrap(), s.vector(), 1e-15));
        assert!(s.w.abs() < 1e-15);
        // a non-unit q rotates the same (q p q⁻¹)
        assert!(vclose(
            (q * 3.0).rotate(p).unwrap(),
            q.rotate(p).unwrap(),
            1e-15
        ));
        assert!(Quat::from_axis_angle(1.0, Vec3::ZERO).is_err());
        assert!(Quat::ZERO.rotate(p).is_err());
    }

    #[test]
    fn matrix_is_the_standard_one_with_the_slide_corrected() {
        let l = Quat::new(0.5, 0.5, 0.5, 0.5); // 120° about (1,1,1): x → y → z → x
        let m = l.to_matrix();
        let expect = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        for i in 0..3 {
            for j in 0..3 {
                assert!((m[i][j] - expect[i][j]).abs() < 1e-15);
            }
        }
        // R₀₁ = 2(λ₁λ₂ − λ₀λ₃): 90° about z sends x to y, so R₁₀ = 1, R₀₁ = −1
        let r = Quat::from_axis_angle(FRAC_PI_2, Vec3::Z)
            .unwrap()
            .to_matrix();
        assert!((r[0][1] + 1.0).abs() < 1e-15 && (r[1][0] - 1.0).abs() < 1e-15);
        // non-unit q: still a rotation
        let m2 = (l * 2.0).to_matrix();
        assert!((m2[0][2] - 1.0).abs() < 1e-15);
        assert_eq!(Quat::ZERO.to_matrix(), [[0.0; 3]; 3]);
    }

    #[test]
    fn from_matrix_handles_every_branch() {
        // each branch of Shepperd's method: identity (trace), π about x, y, z, and near-π
        let cases = [
            Quat::IDENTITY,
            Quat::I,
            Quat::J,
            Quat::K,
            Quat::from_axis_angle(PI - 1e-9, Vec3::new(1.0, 2.0, 3.0)).unwrap(),
            Quat::from_axis_angle(PI, Vec3::new(-1.0, 2.0, -0.5)).unwrap(),
            Quat::from_axis_angle(1e-9, Vec3::new(1.0, -2.0, 3.0)).unwrap(),
        ];
        for q in cases {
            let back = Quat::from_matrix(q.to_matrix()).unwrap();
            assert!(back.w >= 0.0);
            assert!(
                qclose(back, q, 1e-14) || qclose(back, -q, 1e-14),
                "{q} -> {back}"
            );
        }
        assert_eq!(Quat::from_matrix(Quat::I.to_matrix()).unwrap(), Quat::I);
        assert!(Quat::from_matrix([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]).is_err());
        assert!(Quat::from_matrix([[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).is_err());
        assert!(
            Quat::from_matrix([[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).is_err()
        );
    }

    #[test]
    fn exp_log_powers() {
        let q = Quat::new(0.3, 0.4, -1.2, 0.7);
        assert!(qclose(q.log().unwrap().exp(), q, 1e-14));
        // exp of a pure θ/2·a is the rotation
        let a = Vec3::new(1.0, 2.0, 2.0) / 3.0;
        let r = Quat::pure(a * 0.6).exp();
        assert!(qclose(r, Quat::from_axis_angle(1.2, a).unwrap(), 1e-15));
        assert_eq!(Quat::ZERO.exp(), Quat::IDENTITY);
        assert!(qclose(q.powi(3).unwrap(), q * q * q, 1e-14));
        assert!(qclose(q.powi(-2).unwrap() * q * q, Quat::IDENTITY, 1e-14));
        assert_eq!(q.powi(0).unwrap(), Quat::IDENTITY);
        assert!(qclose(q.powf(2.0).unwrap(), q * q, 1e-13));
        assert!(qclose(q.powf(0.5).unwrap().powi(2).unwrap(), q, 1e-13));
        assert!(qclose(
            r.powf(0.5).unwrap(),
            Quat::from_axis_angle(0.6, a).unwrap(),
            1e-15
        ));
        let neg = Quat::scalar(-4.0).log().unwrap();
        assert!(qclose(neg.exp(), Quat::scalar(-4.0), 1e-14));
        assert_eq!(Quat::scalar(4.0).log().unwrap(), Quat::scalar(4f64.ln()));
    }

    #[test]
    fn slerp_edge_cases() {
        let p = Quat::from_axis_angle(0.3, Vec3::new(1.0, 1.0, 0.0)).unwrap();
        let q = Quat::from_axis_angle(2.0, Vec3::new(0.0, -1.0, 2.0)).unwrap();
        assert!(qclose(Quat::slerp(p, q, 0.0).unwrap(), p, 1e-15));
        assert!(qclose(Quat::slerp(p, q, 1.0).unwrap(), q, 1e-15));
        // halfway has equal angle to both ends
        let h = Quat::slerp(p, q, 0.5).unwrap();
        assert!((Quat::dot(h, p) - Quat::dot(h, q)).abs() < 1e-15);
        assert!((h.norm() - 1.0).abs() < 1e-15);
        // equal inputs, opposite inputs (the same rotation): constant
        for t in [0.0, 0.25, 1.0] {
            assert!(qclose(Quat::slerp(p, p, t).unwrap(), p, 1e-15));
            assert!(qclose(Quat::slerp(p, -p, t).unwrap(), p, 1e-15));
        }
        // shorter arc: −q gives the same path as q
        let a = Quat::slerp(p, -q, 0.3).unwrap();
        let b = Quat::slerp(p, q, 0.3).unwrap();
        assert!(qclose(a, b, 1e-15));
        // nearly equal: 1e-9 rad apart
        let p2 = p * Quat::from_axis_angle(1e-9, Vec3::Z).unwrap();
        let m = Quat::slerp(p, p2, 0.5).unwrap();
        assert!(qclose(
            m,
            p * Quat::from_axis_angle(5e-10, Vec3::Z).unwrap(),
            1e-15
        ));
        // 90° apart on S³ (a 180° turn between them)
        let s = Quat::slerp(Quat::IDENTITY, Quat::K, 0.5).unwrap();
        assert!(qclose(
            s,
            Quat::from_axis_angle(FRAC_PI_2, Vec3::Z).unwrap(),
            1e-15
        ));
        assert!(Quat::slerp(Quat::ZERO, q, 0.5).is_err());
        // slightly non-unit inputs are normalised
        let c = Quat::slerp(p * (1.0 + 1e-10), q * (1.0 - 1e-10), 0.3).unwrap();
        assert!(qclose(c, b, 1e-14));
    }

    proptest! {
        #[test]
        fn product_agrees_with_nalgebra(p in arb_quat(), q in arb_quat()) {
            let ours = p * q;
            let theirs = to_na(p) * to_na(q);
            prop_assert!(qclose(ours, Quat::new(theirs.w, theirs.i, theirs.j, theirs.k), 1e-12));
        }

        #[test]
        fn product_is_associative_and_conjugation_reverses(
            p in arb_quat(), q in arb_quat(), r in arb_quat()
        ) {
            prop_assert!(qclose((p * q) * r, p * (q * r), 1e-12));
            prop_assert!(qclose((p * q).conj(), q.conj() * p.conj(), 1e-12));
            prop_assert!(((p * q).norm() - p.norm() * q.norm()).abs() < 1e-12 * (1.0 + p.norm() * q.norm()));
        }

        #[test]
        fn rotation_agrees_with_nalgebra(theta in -6.0..6.0f64, axis in arb_axis(), p in arb_vec()) {
            let q = Quat::from_axis_angle(theta, axis).unwrap();
            let uq = na::UnitQuaternion::from_axis_angle(
                &na::Unit::new_normalize(na::Vector3::new(axis.x, axis.y, axis.z)), theta);
            let c = uq.quaternion();
            prop_assert!(qclose(q, Quat::new(c.w, c.i, c.j, c.k), 1e-12));
            let r = q.rotate(p).unwrap();
            let rn = uq * na::Point3::new(p.x, p.y, p.z);
            prop_assert!(vclose(r, Vec3::new(rn.x, rn.y, rn.z), 1e-12));
            let m = q.to_matrix();
            let mn = uq.to_rotation_matrix();
            for i in 0..3 { for j in 0..3 {
                prop_assert!((m[i][j] - mn[(i, j)]).abs() < 1e-12);
            }}
        }

        #[test]
        fn matrix_round_trip(theta in -6.5..6.5f64, axis in arb_axis(), scale in 0.5..2.0f64) {
            let q = Quat::from_axis_angle(theta, axis).unwrap();
            let back = Quat::from_matrix((q * scale).to_matrix()).unwrap();
            prop_assert!(back.w >= 0.0);
            prop_assert!(qclose(back, q, 1e-12) || qclose(back, -q, 1e-12));
        }

        #[test]
        fn slerp_follows_the_geodesic(theta in 0.0..3.1f64, axis in arb_axis(), t in 0.0..1.0f64, p in arb_quat()) {
            prop_assume!(p.norm() > 0.1);
            let p = p.unit().unwrap();
            let step = Quat::from_axis_angle(theta, axis).unwrap();
            let q = p * step;
            let s = Quat::slerp(p, q, t).unwrap();
            let expect = p * Quat::from_axis_angle(t * theta, axis).unwrap();
            prop_assert!(qclose(s, expect, 1e-12));
        }
    }
}
