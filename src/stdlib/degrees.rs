//! Asymptote's trigonometry in degrees: `Sin Cos Tan` of an angle in degrees, `aSin aCos aTan`
//! returning degrees. The angle is reduced exactly (modulo 360, then to the nearest multiple
//! of 90) before it becomes radians, so multiples of 90° give exact 0, 1 and -1, and large
//! angles lose nothing to the reduction.

/// The quarter turn nearest `deg` (0..4, counterclockwise from 0°) and what is left of the
/// angle, in radians, at most π/4 in size.
fn reduce(deg: f64) -> (u8, f64) {
    // Both steps are exact: `%` of floats always is, and the rest of a subtraction of a
    // multiple of 90 from an angle within 45° of it is representable.
    let r = deg % 360.0;
    let n = (r / 90.0).round();
    let rest = r - 90.0 * n;
    ((n as i64).rem_euclid(4) as u8, rest.to_radians())
}

fn finite(name: &str, deg: f64) -> Result<f64, String> {
    if deg.is_finite() {
        Ok(deg)
    } else {
        Err(format!(
            "{name}({}) is outside the domain of {name}",
            crate::value::Value::Real(deg)
        ))
    }
}

/// The sine of an angle in degrees.
pub fn sin_deg(deg: f64) -> Result<f64, String> {
    let (quarter, t) = reduce(finite("Sin", deg)?);
    if t == 0.0 {
        return Ok([0.0, 1.0, 0.0, -1.0][quarter as usize]);
    }
    Ok([t.sin(), t.cos(), -t.sin(), -t.cos()][quarter as usize])
}

/// The cosine of an angle in degrees.
pub fn cos_deg(deg: f64) -> Result<f64, String> {
    let (quarter, t) = reduce(finite("Cos", deg)?);
    if t == 0.0 {
        return Ok([1.0, 0.0, -1.0, 0.0][quarter as usize]);
    }
    Ok([t.cos(), -t.sin(), -t.cos(), t.sin()][quarter as usize])
}

/// The tangent of an angle in degrees; an odd multiple of 90° is outside its domain.
pub fn tan_deg(deg: f64) -> Result<f64, String> {
    let (quarter, t) = reduce(finite("Tan", deg)?);
    if quarter % 2 == 0 {
        // +0 at the multiples of 180°.
        return Ok(if t == 0.0 { 0.0 } else { t.tan() });
    }
    if t == 0.0 {
        return Err(format!(
            "Tan({}) is undefined: the angle is an odd multiple of 90°",
            crate::value::Value::Real(deg)
        ));
    }
    Ok(-1.0 / t.tan())
}

/// Radians to degrees, exact at the angles the inverse functions return for exact inputs
/// (±π/2 rounded is ±90°, π rounded is 180°).
fn to_degrees(rad: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    match rad {
        r if r == FRAC_PI_2 => 90.0,
        r if r == -FRAC_PI_2 => -90.0,
        r if r == PI => 180.0,
        r if r == FRAC_PI_4 => 45.0,
        r if r == -FRAC_PI_4 => -45.0,
        r => r.to_degrees(),
    }
}

fn unit_interval(name: &str, x: f64) -> Result<f64, String> {
    if (-1.0..=1.0).contains(&x) {
        Ok(x)
    } else {
        Err(format!(
            "{name}({}) is outside the domain of {name} (-1 ≤ x ≤ 1)",
            crate::value::Value::Real(x)
        ))
    }
}

/// The arc sine in degrees, in [-90, 90].
pub fn asin_deg(x: f64) -> Result<f64, String> {
    Ok(to_degrees(unit_interval("aSin", x)?.asin()))
}

/// The arc cosine in degrees, in [0, 180].
pub fn acos_deg(x: f64) -> Result<f64, String> {
    Ok(to_degrees(unit_interval("aCos", x)?.acos()))
}

/// The arc tangent in degrees, in [-90, 90].
pub fn atan_deg(x: f64) -> f64 {
    to_degrees(x.atan())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn multiples_of_90_are_exact() {
        for k in -12i32..=12 {
            let deg = 90.0 * k as f64;
            let (s, c) =
                [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)][k.rem_euclid(4) as usize];
            assert_eq!(
                sin_deg(deg).unwrap().to_bits(),
                f64::to_bits(s),
                "Sin({deg})"
            );
            assert_eq!(
                cos_deg(deg).unwrap().to_bits(),
                f64::to_bits(c),
                "Cos({deg})"
            );
            if k % 2 == 0 {
                assert_eq!(
                    tan_deg(deg).unwrap().to_bits(),
                    0f64.to_bits(),
                    "Tan({deg})"
                );
            } else {
                assert!(tan_deg(deg).is_err(), "Tan({deg})");
            }
        }
        assert_eq!(sin_deg(1e20 * 360.0).unwrap(), 0.0);
    }

    #[test]
    fn the_known_angles_are_within_an_ulp() {
        let half_sqrt2 = std::f64::consts::FRAC_1_SQRT_2;
        let half_sqrt3 = 3f64.sqrt() / 2.0;
        let cases = [
            (30.0, 0.5, half_sqrt3),
            (45.0, half_sqrt2, half_sqrt2),
            (60.0, half_sqrt3, 0.5),
            (150.0, 0.5, -half_sqrt3),
            (-30.0, -0.5, half_sqrt3),
            (210.0, -0.5, -half_sqrt3),
            (390.0, 0.5, half_sqrt3),
        ];
        for (deg, s, c) in cases {
            assert!(ulps(sin_deg(deg).unwrap(), s) <= 1, "Sin({deg})");
            assert!(ulps(cos_deg(deg).unwrap(), c) <= 1, "Cos({deg})");
        }
        assert!(ulps(tan_deg(45.0).unwrap(), 1.0) <= 1);
        assert!(ulps(tan_deg(135.0).unwrap(), -1.0) <= 1);
        assert!(ulps(tan_deg(60.0).unwrap(), 3f64.sqrt()) <= 2);
    }

    #[test]
    fn agrees_with_radians_and_keeps_large_angles() {
        // Against the radian functions where the conversion loses nothing that matters.
        for i in -100..=100 {
            let deg = i as f64 * 7.3;
            let rad = deg.to_radians();
            assert!(
                (sin_deg(deg).unwrap() - rad.sin()).abs() < 1e-14,
                "Sin({deg})"
            );
            assert!(
                (cos_deg(deg).unwrap() - rad.cos()).abs() < 1e-14,
                "Cos({deg})"
            );
        }
        // 1e10° is 27777777 turns and 280°: Sin(280°) = -cos(10°).
        let expected = -(10f64.to_radians().cos());
        assert!(ulps(sin_deg(1e10).unwrap(), expected) <= 1);
        assert!(sin_deg(f64::INFINITY).is_err());
    }

    #[test]
    fn the_inverses_return_degrees() {
        assert_eq!(asin_deg(1.0), Ok(90.0));
        assert_eq!(asin_deg(-1.0), Ok(-90.0));
        assert_eq!(acos_deg(0.0), Ok(90.0));
        assert_eq!(acos_deg(-1.0), Ok(180.0));
        assert_eq!(acos_deg(1.0), Ok(0.0));
        assert_eq!(atan_deg(1.0), 45.0);
        assert_eq!(atan_deg(f64::INFINITY), 90.0);
        assert!((asin_deg(0.5).unwrap() - 30.0).abs() < 1e-13);
        // Round trips through the forward functions.
        for i in -89..=89 {
            let deg = i as f64;
            assert!((asin_deg(sin_deg(deg).unwrap()).unwrap() - deg).abs() < 1e-9);
            assert!((atan_deg(tan_deg(deg).unwrap()) - deg).abs() < 1e-12);
        }
        assert!(asin_deg(1.5).is_err());
        assert!(acos_deg(-1.5).is_err());
    }
}
