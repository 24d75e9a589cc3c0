//! Sums of squares that neither overflow nor underflow: norms, inverses, rotation matrices and
//! rotations of components anywhere from 1e-308 to 1e308.
//!
//! Multiplying by a power of two is exact (away from the subnormals), so a sum of squares of
//! rescaled components rounds exactly as the unscaled one would in the normal range. The fast
//! paths keep the plain formula whenever its sum of squares is [`safe`], so every result that
//! was right before stays bit for bit the same; only the sums that overflowed or lost terms to
//! underflow take the rescaled path.

/// 2⁻⁹⁶⁸: a sum of squares at least this large has lost at most 2⁻⁵⁴ of itself to terms that
/// underflowed below 2⁻¹⁰²².
const SMALLEST_SAFE: f64 = f64::from_bits((1023 - 968) << 52);
/// 2⁶⁰⁰, the factor that lifts components below 2⁻⁴⁸⁴ (whose squares underflow) near 1.
const UP: f64 = f64::from_bits((1023 + 600) << 52);
/// 2⁻⁶⁰⁰, the factor that brings components above 2⁵¹⁰ (whose squares overflow) near 1.
const DOWN: f64 = f64::from_bits((1023 - 600) << 52);

/// Whether the sum of squares `n2` is a positive normal number in which no square overflowed
/// and none that matters underflowed: then the plain formula is as accurate as any.
#[inline]
pub(crate) fn safe(n2: f64) -> bool {
    (SMALLEST_SAFE..=f64::MAX).contains(&n2)
}

/// The power of two s with Σ(s·cᵢ)² [`safe`], given n2 = Σcᵢ² of these components; 1 when
/// n2 is already safe, or when no scaling can help (all zero, or a component not finite).
pub(crate) fn scale_for(n2: f64, components: &[f64]) -> f64 {
    if safe(n2) || n2.is_nan() {
        return 1.0;
    }
    let mut max_abs: f64 = 0.0;
    for c in components {
        if !c.is_finite() {
            return 1.0;
        }
        max_abs = max_abs.max(c.abs());
    }
    if max_abs == 0.0 {
        1.0
    } else if max_abs < 1.0 {
        UP
    } else {
        DOWN
    }
}

/// √(Σcᵢ²) without overflow or underflow, given n2 = Σcᵢ² as the plain formula computed it.
pub(crate) fn norm(n2: f64, components: &[f64]) -> f64 {
    let s = scale_for(n2, components);
    if s == 1.0 {
        return n2.sqrt();
    }
    let scaled: f64 = components.iter().map(|c| (c * s) * (c * s)).sum();
    scaled.sqrt() / s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_constants_are_the_powers_of_two_they_name() {
        assert_eq!(SMALLEST_SAFE, 2f64.powi(-968));
        assert_eq!(UP, 2f64.powi(600));
        assert_eq!(DOWN, 2f64.powi(-600));
    }

    #[test]
    fn norms_across_the_whole_range() {
        let n = |c: &[f64]| norm(c.iter().map(|x| x * x).sum(), c);
        assert_eq!(n(&[3.0, 4.0]), 5.0);
        assert_eq!(n(&[3e-160, 4e-160]), 5e-160);
        // the f64 nearest 3e200 and 4e200 have this norm, correctly rounded (mpmath)
        assert_eq!(n(&[3e200, 4e200]), 4.9999999999999995e200);
        // subnormals: 3e-320 and 4e-320 are 6072 and 8096 times 2⁻¹⁰⁷⁴, 5e-320 is 10120 times
        assert_eq!(n(&[3e-320, 4e-320]), 5e-320);
        let big = n(&[1e308, 1e308, 0.0]);
        assert!((big / (1e308 * std::f64::consts::SQRT_2) - 1.0).abs() <= 2.0 * f64::EPSILON);
        assert_eq!(n(&[f64::MAX, f64::MAX]), f64::INFINITY);
        assert_eq!(n(&[0.0, -0.0]), 0.0);
        assert!(n(&[f64::NAN, 1e300]).is_nan());
        assert_eq!(n(&[f64::INFINITY, 1e300]), f64::INFINITY);
    }
}
