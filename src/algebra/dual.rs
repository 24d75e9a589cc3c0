//! Dual numbers z = a + bε with ε² = 0, ε ≠ 0.
//!
//! Every smooth function extends by f(a + bε) = f(a) + b f′(a) ε, so the dual part of
//! f(x + ε) is the derivative f′(x).

use super::format::{write_real, write_term};
use super::{err, fmt_real, Result};
use std::fmt;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A dual number a + bε: `a` is the real (principal) part, `b` the dual (moment) part.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dual {
    pub a: f64,
    pub b: f64,
}

impl fmt::Display for Dual {
    /// `1+2ε`, `1-2ε`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_real(f, self.a)?;
        write_term(f, self.b)?;
        f.write_str("ε")
    }
}

impl Dual {
    /// 0 + 0ε.
    pub const ZERO: Dual = Dual { a: 0.0, b: 0.0 };
    /// 1 + 0ε.
    pub const ONE: Dual = Dual { a: 1.0, b: 0.0 };
    /// The dual unit ε = 0 + 1ε.
    pub const EPS: Dual = Dual { a: 0.0, b: 1.0 };

    /// a + bε.
    #[inline]
    pub const fn new(a: f64, b: f64) -> Dual {
        Dual { a, b }
    }

    /// The real a + 0ε.
    #[inline]
    pub const fn real(a: f64) -> Dual {
        Dual { a, b: 0.0 }
    }

    /// f(a + bε) = f(a) + b f′(a) ε, given f(a) and f′(a).
    #[inline]
    fn chain(self, fa: f64, dfa: f64) -> Dual {
        // b = 0 gives an exact 0 dual part even when f′(a) is infinite.
        let b = if self.b == 0.0 { 0.0 } else { self.b * dfa };
        Dual::new(fa, b)
    }

    /// The conjugate z̄ = a − bε.
    #[inline]
    pub fn conj(self) -> Dual {
        Dual::new(self.a, -self.b)
    }

    /// The modulus |z| = √(z z̄) = |a|.
    #[inline]
    pub fn abs(self) -> f64 {
        self.a.abs()
    }

    /// z z̄ = a².
    #[inline]
    pub fn abs2(self) -> f64 {
        self.a * self.a
    }

    /// z⁻¹ = z̄/|z|² = 1/a − (b/a²)ε; an error for a = 0.
    pub fn inverse(self) -> Result<Dual> {
        if self.a == 0.0 {
            return err(format!(
                "inverse of a dual number with zero real part ({self})"
            ));
        }
        Ok(Dual::new(1.0 / self.a, -self.b / (self.a * self.a)))
    }

    /// z₁/z₂ = a₁/a₂ + ((b₁a₂ − b₂a₁)/a₂²)ε; an error for a₂ = 0.
    pub fn checked_div(self, o: Dual) -> Result<Dual> {
        if o.a == 0.0 {
            return err(format!(
                "division of {self} by a dual number with zero real part ({o})"
            ));
        }
        Ok(self / o)
    }

    /// The argument (parameter) φ = arg z = b/a; an error for a = 0.
    pub fn arg(self) -> Result<f64> {
        if self.a == 0.0 {
            return err(format!("arg of a dual number with zero real part ({self})"));
        }
        Ok(self.b / self.a)
    }

    /// The polar form r(1 + φε) = r + rφε.
    #[inline]
    pub fn polar(r: f64, phi: f64) -> Dual {
        Dual::new(r, r * phi)
    }

    /// zⁿ = aⁿ + n aⁿ⁻¹ b ε for any integer n (i64::MIN included); negative n with a = 0 is
    /// an error.
    pub fn powi(self, n: i64) -> Result<Dual> {
        if n < 0 && self.a == 0.0 {
            return err(format!(
                "power {n} of a dual number with zero real part ({self})"
            ));
        }
        if n == 0 {
            return Ok(Dual::ONE);
        }
        // a^(n−1), then aⁿ = a^(n−1)·a (exact for a = 0, n = 1). n − 1 is taken in i128, as
        // it does not fit in an i64 for n = i64::MIN.
        let am1 = real_powi(self.a, i128::from(n) - 1);
        Ok(self.chain(am1 * self.a, n as f64 * am1))
    }

    /// zˣ = aˣ + x aˣ⁻¹ b ε. For a ≤ 0 only integer x is allowed (then it is [`Dual::powi`]).
    pub fn powf(self, x: f64) -> Result<Dual> {
        if x.fract() == 0.0 && x.abs() < 9.0e15 {
            return self.powi(x as i64);
        }
        if self.a <= 0.0 || !x.is_finite() {
            return err(format!(
                "power {} of a dual number with non-positive real part ({self})",
                fmt_real(x)
            ));
        }
        let am1 = self.a.powf(x - 1.0);
        Ok(self.chain(am1 * self.a, x * am1))
    }

    /// √z = √a + (b/(2√a))ε; an error for a ≤ 0.
    pub fn sqrt(self) -> Result<Dual> {
        if self.a <= 0.0 {
            return err(format!(
                "sqrt of a dual number with non-positive real part ({self})"
            ));
        }
        let s = self.a.sqrt();
        Ok(self.chain(s, 0.5 / s))
    }

    /// ∛z = ∛a + (b/(3∛a²))ε; an error for a = 0 (the derivative is infinite).
    pub fn cbrt(self) -> Result<Dual> {
        if self.a == 0.0 {
            return err(format!(
                "cbrt of a dual number with zero real part ({self})"
            ));
        }
        let c = self.a.cbrt();
        Ok(self.chain(c, 1.0 / (3.0 * c * c)))
    }

    /// ⁿ√z = ⁿ√a (1 + bε/(n a)). n = 0 is an error; even n needs a > 0, odd n needs a ≠ 0
    /// (a negative a has the real odd root −ⁿ√|a|); n = 1 is the identity.
    pub fn root(self, n: i64) -> Result<Dual> {
        match n {
            0 => return err(format!("root 0 of a dual number ({self})")),
            1 => return Ok(self),
            3 => return self.cbrt(),
            _ => {}
        }
        let even = n % 2 == 0;
        if (even && self.a <= 0.0) || self.a == 0.0 {
            return err(format!(
                "root {n} of a dual number with {} real part ({self})",
                if self.a == 0.0 { "zero" } else { "negative" }
            ));
        }
        let inv = 1.0 / n as f64;
        let r = if self.a < 0.0 {
            -(-self.a).powf(inv)
        } else {
            self.a.powf(inv)
        };
        Ok(self.chain(r, r * inv / self.a))
    }

    /// exp z = eᵃ + b eᵃ ε.
    #[inline]
    pub fn exp(self) -> Dual {
        let e = self.a.exp();
        self.chain(e, e)
    }

    /// log z = ln a + (b/a)ε; an error for a ≤ 0.
    pub fn log(self) -> Result<Dual> {
        if self.a <= 0.0 {
            return err(format!(
                "log of a dual number with non-positive real part ({self})"
            ));
        }
        Ok(self.chain(self.a.ln(), 1.0 / self.a))
    }

    /// log₁₀ z = log₁₀ a + b/(a ln 10) ε; an error for a ≤ 0.
    pub fn log10(self) -> Result<Dual> {
        if self.a <= 0.0 {
            return err(format!(
                "log10 of a dual number with non-positive real part ({self})"
            ));
        }
        Ok(self.chain(self.a.log10(), 1.0 / (self.a * std::f64::consts::LN_10)))
    }

    /// log_c z = log_c a + b/(a ln c) ε; an error for a ≤ 0, or c ≤ 0, or c = 1.
    pub fn log_base(self, base: f64) -> Result<Dual> {
        if base.is_nan() || base <= 0.0 || base == 1.0 || base.is_infinite() {
            return err(format!(
                "log of {self} to the invalid base {}",
                fmt_real(base)
            ));
        }
        if self.a <= 0.0 {
            return err(format!(
                "log of a dual number with non-positive real part ({self})"
            ));
        }
        let lc = base.ln();
        Ok(self.chain(self.a.ln() / lc, 1.0 / (self.a * lc)))
    }

    /// sin z = sin a + b cos a ε.
    #[inline]
    pub fn sin(self) -> Dual {
        let (s, c) = self.a.sin_cos();
        self.chain(s, c)
    }

    /// cos z = cos a − b sin a ε.
    #[inline]
    pub fn cos(self) -> Dual {
        let (s, c) = self.a.sin_cos();
        self.chain(c, -s)
    }

    /// (sin z, cos z) at once.
    #[inline]
    pub fn sin_cos(self) -> (Dual, Dual) {
        let (s, c) = self.a.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }

    /// tan z = tan a + b/cos²a ε; an error where cos a = 0 (or the result overflows).
    pub fn tan(self) -> Result<Dual> {
        let c = self.a.cos();
        let d = 1.0 / (c * c);
        let t = self.a.tan();
        if c == 0.0 || !d.is_finite() || !t.is_finite() {
            return err(format!("tan of a dual number at a pole ({self})"));
        }
        Ok(self.chain(t, d))
    }

    /// arcsin z = arcsin a + b/√(1−a²) ε; an error unless |a| < 1.
    pub fn asin(self) -> Result<Dual> {
        if self.a.is_nan() || self.a.abs() >= 1.0 {
            return err(format!(
                "asin of a dual number with real part outside (-1, 1) ({self})"
            ));
        }
        Ok(self.chain(self.a.asin(), 1.0 / one_minus_square_root(self.a)))
    }

    /// arccos z = arccos a − b/√(1−a²) ε; an error unless |a| < 1.
    pub fn acos(self) -> Result<Dual> {
        if self.a.is_nan() || self.a.abs() >= 1.0 {
            return err(format!(
                "acos of a dual number with real part outside (-1, 1) ({self})"
            ));
        }
        Ok(self.chain(self.a.acos(), -1.0 / one_minus_square_root(self.a)))
    }

    /// arctan z = arctan a + b/(1+a²) ε.
    #[inline]
    pub fn atan(self) -> Dual {
        self.chain(self.a.atan(), 1.0 / (1.0 + self.a * self.a))
    }

    /// sinh z = sinh a + b cosh a ε.
    #[inline]
    pub fn sinh(self) -> Dual {
        self.chain(self.a.sinh(), self.a.cosh())
    }

    /// cosh z = cosh a + b sinh a ε.
    #[inline]
    pub fn cosh(self) -> Dual {
        self.chain(self.a.cosh(), self.a.sinh())
    }

    /// tanh z = tanh a + b/cosh²a ε.
    #[inline]
    pub fn tanh(self) -> Dual {
        let c = self.a.cosh();
        self.chain(self.a.tanh(), 1.0 / (c * c))
    }

    /// True when both parts are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.a.is_finite() && self.b.is_finite()
    }
}

/// √(1 − a²) as √((1 − a)(1 + a)): next to 1, 1 − a is exact (and next to −1, 1 + a), so the
/// root keeps its full relative precision there, where 1 − a² would have lost the low bits of
/// a (a relative 2.5e-11, 2·10⁵ ulps, at a = 1 − 1e-10).
fn one_minus_square_root(a: f64) -> f64 {
    ((1.0 - a) * (1.0 + a)).sqrt()
}

/// The real power aᵏ for any integer k (an i128, so that i64::MIN − 1 fits), with the sign of
/// a negative a from the parity of k even where k is too large for an f64 to hold exactly.
pub fn real_powi(a: f64, k: i128) -> f64 {
    if let Ok(k) = i32::try_from(k) {
        return a.powi(k);
    }
    // |a|ᵏ = |a|^k₁ · |a|^k₂ with k₁ = k rounded to an f64 and k₂ = k − k₁ (an exact small
    // integer): powf alone would see only k₁, off by a relative 2⁻⁵³ that the power magnifies.
    let k1 = k as f64;
    let k2 = i32::try_from(k - k1 as i128).unwrap_or(0);
    let magnitude = a.abs().powf(k1) * a.abs().powi(k2);
    if a < 0.0 && k % 2 != 0 {
        -magnitude
    } else {
        magnitude
    }
}

impl From<f64> for Dual {
    #[inline]
    fn from(a: f64) -> Dual {
        Dual::real(a)
    }
}

impl Add for Dual {
    type Output = Dual;
    /// (a₁ + a₂) + (b₁ + b₂)ε.
    #[inline]
    fn add(self, o: Dual) -> Dual {
        Dual::new(self.a + o.a, self.b + o.b)
    }
}

impl Sub for Dual {
    type Output = Dual;
    /// (a₁ − a₂) + (b₁ − b₂)ε.
    #[inline]
    fn sub(self, o: Dual) -> Dual {
        Dual::new(self.a - o.a, self.b - o.b)
    }
}

impl Mul for Dual {
    type Output = Dual;
    /// z₁z₂ = a₁a₂ + (a₁b₂ + b₁a₂)ε.
    #[inline]
    fn mul(self, o: Dual) -> Dual {
        Dual::new(self.a * o.a, self.a * o.b + self.b * o.a)
    }
}

impl Div for Dual {
    type Output = Dual;
    /// z₁/z₂ = a₁/a₂ + ((b₁a₂ − b₂a₁)/a₂²)ε, with f64 semantics (inf/NaN) for a₂ = 0;
    /// see [`Dual::checked_div`] for the erroring form.
    #[inline]
    fn div(self, o: Dual) -> Dual {
        Dual::new(self.a / o.a, (self.b * o.a - o.b * self.a) / (o.a * o.a))
    }
}

impl Neg for Dual {
    type Output = Dual;
    /// −a − bε.
    #[inline]
    fn neg(self) -> Dual {
        Dual::new(-self.a, -self.b)
    }
}

impl Add<f64> for Dual {
    type Output = Dual;
    /// (a + s) + bε.
    #[inline]
    fn add(self, s: f64) -> Dual {
        Dual::new(self.a + s, self.b)
    }
}

impl Add<Dual> for f64 {
    type Output = Dual;
    /// (s + a) + bε.
    #[inline]
    fn add(self, z: Dual) -> Dual {
        Dual::new(self + z.a, z.b)
    }
}

impl Sub<f64> for Dual {
    type Output = Dual;
    /// (a − s) + bε.
    #[inline]
    fn sub(self, s: f64) -> Dual {
        Dual::new(self.a - s, self.b)
    }
}

impl Sub<Dual> for f64 {
    type Output = Dual;
    /// (s − a) − bε.
    #[inline]
    fn sub(self, z: Dual) -> Dual {
        Dual::new(self - z.a, -z.b)
    }
}

impl Mul<f64> for Dual {
    type Output = Dual;
    /// sa + sbε.
    #[inline]
    fn mul(self, s: f64) -> Dual {
        Dual::new(self.a * s, self.b * s)
    }
}

impl Mul<Dual> for f64 {
    type Output = Dual;
    /// sa + sbε.
    #[inline]
    fn mul(self, z: Dual) -> Dual {
        Dual::new(self * z.a, self * z.b)
    }
}

impl Div<f64> for Dual {
    type Output = Dual;
    /// a/s + (b/s)ε (f64 semantics for s = 0).
    #[inline]
    fn div(self, s: f64) -> Dual {
        Dual::new(self.a / s, self.b / s)
    }
}

impl Div<Dual> for f64 {
    type Output = Dual;
    /// s/z = s/a − (s b/a²)ε (f64 semantics for a = 0).
    #[inline]
    fn div(self, z: Dual) -> Dual {
        Dual::real(self) / z
    }
}

impl AddAssign for Dual {
    #[inline]
    fn add_assign(&mut self, o: Dual) {
        *self = *self + o;
    }
}

impl SubAssign for Dual {
    #[inline]
    fn sub_assign(&mut self, o: Dual) {
        *self = *self - o;
    }
}

impl MulAssign for Dual {
    #[inline]
    fn mul_assign(&mut self, o: Dual) {
        *self = *self * o;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn close(z: Dual, a: f64, b: f64) -> bool {
        (z.a - a).abs() <= 1e-12 * (1.0 + a.abs()) && (z.b - b).abs() <= 1e-12 * (1.0 + b.abs())
    }

    /// The derivative of f at x by a central difference, to check the dual parts.
    fn numeric_derivative(f: impl Fn(f64) -> f64, x: f64) -> f64 {
        let h = 1e-6 * (1.0 + x.abs());
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    #[test]
    fn arithmetic_follows_the_table() {
        let z1 = Dual::new(2.0, 3.0);
        let z2 = Dual::new(-1.5, 0.5);
        assert_eq!(z1 + z2, Dual::new(0.5, 3.5));
        assert_eq!(z1 - z2, Dual::new(3.5, 2.5));
        // a₁a₂ + (a₁b₂ + b₁a₂)ε = −3 + (1 − 4.5)ε
        assert_eq!(z1 * z2, Dual::new(-3.0, -3.5));
        // z² = a² + 2abε
        assert_eq!(z1 * z1, Dual::new(4.0, 12.0));
        // ε² = 0
        assert_eq!(Dual::EPS * Dual::EPS, Dual::ZERO);
        // a₁/a₂ + ((b₁a₂ − b₂a₁)/a₂²)ε = −4/3 + ((−4.5 − 1)/2.25)ε
        assert!(close(z1 / z2, -4.0 / 3.0, -5.5 / 2.25));
        assert!(close((z1 / z2) * z2, 2.0, 3.0));
        assert_eq!(-z1, Dual::new(-2.0, -3.0));
        assert_eq!(z1 + 1.0, Dual::new(3.0, 3.0));
        assert_eq!(1.0 - z1, Dual::new(-1.0, -3.0));
        assert_eq!(2.0 * z1, z1 * 2.0);
        assert_eq!(z1 / 2.0, Dual::new(1.0, 1.5));
        assert!(close(1.0 / z1, 0.5, -0.75));
    }

    #[test]
    fn conjugate_modulus_inverse() {
        let z = Dual::new(-2.0, 3.0);
        assert_eq!(z.conj(), Dual::new(-2.0, -3.0));
        assert_eq!(z.abs(), 2.0);
        assert_eq!(z.abs2(), 4.0);
        assert_eq!(z * z.conj(), Dual::real(z.abs2()));
        let inv = z.inverse().unwrap();
        assert!(close(inv, -0.5, -0.75));
        assert!(close(inv * z, 1.0, 0.0));
        assert_eq!(z.arg().unwrap(), -1.5);
    }

    #[test]
    fn zero_real_part_errors_name_the_value() {
        let z = Dual::new(0.0, 2.0);
        let e = z.inverse().unwrap_err();
        assert_eq!(
            e.message,
            "inverse of a dual number with zero real part (0+2ε)"
        );
        assert!(z.arg().is_err());
        assert!(Dual::ONE.checked_div(z).is_err());
        assert!(z.powi(-1).is_err());
        assert!(z.sqrt().is_err());
        assert!(Dual::new(-1.0, 0.0).sqrt().is_err());
        assert!(z.log().is_err());
        assert!(z.log10().is_err());
        assert!(Dual::new(2.0, 0.0).log_base(1.0).is_err());
        assert!(z.cbrt().is_err());
        assert!(z.root(0).is_err());
        assert!(Dual::new(-1.0, 1.0).root(2).is_err());
        assert!(Dual::new(-2.0, 1.0).powf(0.5).is_err());
        assert!(Dual::new(1.0, 1.0).asin().is_err());
        assert!(Dual::new(-1.0, 1.0).acos().is_err());
        // division operator follows f64
        assert!((Dual::ONE / z).a.is_infinite());
    }

    #[test]
    fn polar_form_multiplies_by_adding_arguments() {
        let z1 = Dual::polar(2.0, 0.25);
        let z2 = Dual::polar(3.0, -1.5);
        let p = z1 * z2;
        assert!(close(p, 6.0, 6.0 * (0.25 - 1.5)));
        assert!((p.arg().unwrap() - (0.25 - 1.5)).abs() < 1e-15);
        assert_eq!(z1.abs(), 2.0);
    }

    #[test]
    fn integer_powers() {
        let z = Dual::new(2.0, 3.0);
        // zⁿ = aⁿ + n aⁿ⁻¹ b ε
        assert!(close(z.powi(3).unwrap(), 8.0, 3.0 * 4.0 * 3.0));
        assert!(close(z.powi(0).unwrap(), 1.0, 0.0));
        assert!(close(z.powi(1).unwrap(), 2.0, 3.0));
        // n < 0: 1/aⁿ − n b/aⁿ⁺¹ ε with n = 2 → 1/4 − 2·3/8 ε
        assert!(close(z.powi(-2).unwrap(), 0.25, -0.75));
        assert!(close(
            z.powi(5).unwrap(),
            (z * z * z * z * z).a,
            (z * z * z * z * z).b
        ));
        let zero = Dual::new(0.0, 1.0);
        assert!(close(zero.powi(1).unwrap(), 0.0, 1.0));
        assert!(close(zero.powi(2).unwrap(), 0.0, 0.0));
    }

    #[test]
    fn roots_and_real_powers() {
        let z = Dual::new(4.0, 1.0);
        // √z = √a + (b/(2√a))ε
        assert!(close(z.sqrt().unwrap(), 2.0, 0.25));
        // ⁿ√z = ⁿ√a (1 + bε/(n a))
        let r4 = z.root(4).unwrap();
        assert!(close(r4, 2f64.sqrt(), 2f64.sqrt() / 16.0));
        let c = Dual::new(-8.0, 3.0).cbrt().unwrap();
        assert!(close(c, -2.0, 3.0 / 12.0));
        assert!(close(Dual::new(-8.0, 3.0).root(3).unwrap(), -2.0, 0.25));
        assert!(close(
            Dual::new(-32.0, 1.0).root(5).unwrap(),
            -2.0,
            -2.0 / (5.0 * -32.0)
        ));
        // z^(n/m) = a^(n/m) + (n/m) b a^(n/m − 1) ε
        let p = z.powf(1.5).unwrap();
        assert!(close(p, 8.0, 1.5 * 2.0));
        assert!(close(Dual::new(-2.0, 1.0).powf(2.0).unwrap(), 4.0, -4.0));
        let s = z.sqrt().unwrap();
        assert!(close(s * s, 4.0, 1.0));
    }

    #[test]
    fn elementary_functions_carry_the_derivative() {
        let x = 0.3;
        let z = Dual::new(x, 1.0);
        type Real = fn(f64) -> f64;
        let checks: Vec<(Dual, Real)> = vec![
            (z.sin(), f64::sin),
            (z.cos(), f64::cos),
            (z.tan().unwrap(), f64::tan),
            (z.asin().unwrap(), f64::asin),
            (z.acos().unwrap(), f64::acos),
            (z.atan(), f64::atan),
            (z.sinh(), f64::sinh),
            (z.cosh(), f64::cosh),
            (z.tanh(), f64::tanh),
            (z.exp(), f64::exp),
            (z.log().unwrap(), f64::ln),
            (z.log10().unwrap(), f64::log10),
            (z.sqrt().unwrap(), f64::sqrt),
            (z.cbrt().unwrap(), f64::cbrt),
        ];
        for (i, (d, f)) in checks.iter().enumerate() {
            assert!((d.a - f(x)).abs() < 1e-15, "value {i}");
            let nd = numeric_derivative(f, x);
            assert!((d.b - nd).abs() < 1e-7, "derivative {i}: {} vs {nd}", d.b);
        }
        let l2 = z.log_base(2.0).unwrap();
        assert!((l2.a - x.log2()).abs() < 1e-15);
        assert!((l2.b - 1.0 / (x * 2f64.ln())).abs() < 1e-12);
        // the table, with b = 2
        let w = Dual::new(1.1, 2.0);
        assert!(close(w.sin(), 1.1f64.sin(), 2.0 * 1.1f64.cos()));
        assert!(close(w.cos(), 1.1f64.cos(), -2.0 * 1.1f64.sin()));
        assert!(close(
            w.tan().unwrap(),
            1.1f64.tan(),
            2.0 / 1.1f64.cos().powi(2)
        ));
        assert!(close(w.exp(), 1.1f64.exp(), 2.0 * 1.1f64.exp()));
        assert!(close(w.atan(), 1.1f64.atan(), 2.0 / (1.0 + 1.21)));
        let (s, c) = w.sin_cos();
        assert_eq!((s, c), (w.sin(), w.cos()));
    }

    #[test]
    fn tan_errors_at_an_exact_pole_only() {
        // cos(π/2) in f64 is 6e-17, not 0: tan is huge but finite.
        assert!(Dual::new(FRAC_PI_2, 0.0).tan().is_ok());
        assert!(Dual::new(PI, 1.0).tan().is_ok());
    }

    proptest! {
        #[test]
        fn multiplication_is_commutative_and_associative(
            a1 in -10.0..10.0f64, b1 in -10.0..10.0f64,
            a2 in -10.0..10.0f64, b2 in -10.0..10.0f64,
            a3 in -10.0..10.0f64, b3 in -10.0..10.0f64,
        ) {
            let (x, y, z) = (Dual::new(a1, b1), Dual::new(a2, b2), Dual::new(a3, b3));
            let l = (x * y) * z;
            let r = x * (y * z);
            prop_assert!((l.a - r.a).abs() < 1e-9 && (l.b - r.b).abs() < 1e-9);
            prop_assert_eq!(x * y, y * x);
        }

        #[test]
        fn division_inverts_multiplication(
            a1 in -10.0..10.0f64, b1 in -10.0..10.0f64,
            a2 in 0.1..10.0f64, b2 in -10.0..10.0f64, neg in any::<bool>(),
        ) {
            let x = Dual::new(a1, b1);
            let y = Dual::new(if neg { -a2 } else { a2 }, b2);
            let q = x.checked_div(y).unwrap();
            let back = q * y;
            prop_assert!((back.a - x.a).abs() < 1e-9 && (back.b - x.b).abs() < 1e-9);
            let inv = y.inverse().unwrap() * y;
            prop_assert!((inv.a - 1.0).abs() < 1e-12 && inv.b.abs() < 1e-9);
        }

        #[test]
        fn powi_matches_repeated_multiplication(
            a in 0.1..3.0f64, neg in any::<bool>(), b in -3.0..3.0f64, n in -6i64..8,
        ) {
            let z = Dual::new(if neg { -a } else { a }, b);
            let mut p = Dual::ONE;
            let base = if n < 0 { z.inverse().unwrap() } else { z };
            for _ in 0..n.abs() { p *= base; }
            let q = z.powi(n).unwrap();
            let tol = 1e-9 * (1.0 + p.a.abs() + p.b.abs());
            prop_assert!((p.a - q.a).abs() < tol && (p.b - q.b).abs() < tol);
        }
    }
}
