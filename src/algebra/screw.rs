//! Chasles' theorem backwards: the screw (dual angle and axis) of a motor, and the motor
//! logarithm, exponential, power and screw linear interpolation (ScLERP).
//!
//! For a unit Λ = λ + λ°ε with w = λ₀ ≥ 0 (Λ and −Λ are the same motion), λ = w + **v**,
//! λ° = w° + **v**°, s = ‖**v**‖ = sin(θ/2), w = cos(θ/2):
//! θ = 2 atan2(s, w) ∈ [0, π], **a** = **v**/s, θ°/2 = −w°s + (**v**°, **a**)w,
//! **a**° = (**v**° − (**v**°, **a**)**a**)/s, for every s > 0 however small (a turn of 1e-300
//! rad is kept). For s = 0 (or a turn so small that **a**° overflows) the motion is a
//! translation by **t** = 2 vec(λ°λ*): the axis is the line through the origin along **t**
//! (θ = 0, θ° = ‖**t**‖); the identity has θ = 0 + 0ε and axis Oz.

use super::dualquat::PURE_TOL;
use super::geometry::screw;
use super::{err, AlgebraError, Dual, DualQuat, Quat, Result, Vec3};

/// The normalised representative with w ≥ 0 of ±unit(m).
fn normalised(fname: &str, m: DualQuat) -> Result<DualQuat> {
    if !m.is_finite() {
        return err(format!("{fname} of the non-finite dual quaternion {m}"));
    }
    let u = m.unit().map_err(|_| {
        AlgebraError::new(format!(
            "{fname} of a dual quaternion with zero principal part ({m})"
        ))
    })?;
    Ok(if u.q.w < 0.0 { -u } else { u })
}

/// (Θ, A) with motor(Θ, A) = ±unit(m), θ ∈ [0, π].
fn params(fname: &str, m: DualQuat) -> Result<(Dual, DualQuat)> {
    let u = normalised(fname, m)?;
    let (w, wo) = (u.q.w, u.qo.w);
    let v = u.q.vector();
    let vo = u.qo.vector();
    let s = v.norm();
    if s > 0.0 {
        let a = v / s;
        // atan2 keeps θ to full relative precision however small s is.
        let theta = 2.0 * s.atan2(w);
        let along = vo.dot(a);
        let half_slide = -wo * s + along * w;
        let ao = (vo - a * along) / s;
        // Dividing by a small s magnifies the rounding left along a; project it out again so
        // the axis meets the Plücker condition (a, a°) = 0 to rounding.
        let ao = ao - a * ao.dot(a);
        if ao.to_array().iter().all(|c| c.is_finite()) {
            return Ok((Dual::new(theta, 2.0 * half_slide), screw(a, ao)));
        }
        // The axis is farther than the largest real: the turn (below 1e-308 of the slide)
        // is not representable beside it, and the motion is the translation below.
    }
    let t = (vo * w - v * wo + v.cross(vo)) * 2.0;
    let d = t.norm();
    if d == 0.0 {
        return Ok((Dual::ZERO, screw(Vec3::Z, Vec3::ZERO)));
    }
    Ok((Dual::new(0.0, d), screw(t / d, Vec3::ZERO)))
}

/// The dual angle Θ = θ + θ°ε of the motor m (θ ∈ [0, π], θ° the slide), with
/// motor(screw_angle(m), screw_axis(m)) = ±unit(m). An error for a zero principal part.
pub fn screw_angle(m: DualQuat) -> Result<Dual> {
    params("screw_angle", m).map(|p| p.0)
}

/// The screw axis of the motor m as a unit line **a** + **a**°ε (Oz for the identity, the
/// line through the origin along the translation for a pure translation).
pub fn screw_axis(m: DualQuat) -> Result<DualQuat> {
    params("screw_axis", m).map(|p| p.1)
}

/// The pitch θ°/θ of the motor m's screw, with θ ∈ [0, π] as [`screw_angle`] gives it: the
/// slide per radian of turn, signed along [`screw_axis`]. A pure translation has pitch +∞,
/// the identity (no turn, no slide) pitch 0. A turn of 270° about **a** is the turn of 90°
/// about −**a**, so its pitch is that of the 90° screw.
pub fn pitch(m: DualQuat) -> Result<f64> {
    let th = params("pitch", m)?.0;
    Ok(match (th.a == 0.0, th.b == 0.0) {
        (true, true) => 0.0,
        (true, false) => f64::INFINITY,
        _ => th.b / th.a,
    })
}

/// Both screw parameters at once: (screw_angle(m), screw_axis(m)).
pub fn screw_params(m: DualQuat) -> Result<(Dual, DualQuat)> {
    params("screw_params", m)
}

/// The motor logarithm log Λ = (Θ/2)A (pure), for Λ = ±unit(m) = motor(Θ, A) with θ ∈ [0, π].
pub fn log(m: DualQuat) -> Result<DualQuat> {
    let (th, a) = params("log", m)?;
    Ok((th * 0.5) * a)
}

/// The Taylor coefficients of sinc′(φ)/φ = Σₙ (−1)ⁿ 2n/(2n+1)! φ²⁽ⁿ⁻¹⁾, n = 1…12, each
/// the f64 nearest the fraction.
const SINC_PRIME_OVER_X_SERIES: [f64; 12] = [
    -0.3333333333333333,     // -1/3
    0.03333333333333333,     // 1/30
    -0.0011904761904761906,  // -1/840
    2.2045855379188714e-05,  // 1/45360
    -2.505210838544172e-07,  // -1/3991680
    1.9270852604185937e-09,  // 1/518918400
    -1.0706029224547743e-11, // -1/93405312000
    4.498331606952833e-14,   // 1/22230464256000
    -1.4797143443923793e-16, // -1/6758061133824000
    3.9145882126782523e-19,  // 1/2554547108585472000
    -8.509974375387505e-22,  // -1/1175091669949317120000
    1.5472680682522736e-24,  // 1/646300418472124416000000
];

/// (φ cos φ − sin φ)/φ³ = sinc′(φ)/φ, to a few ulps everywhere. Below 1.5 the closed form
/// loses digits to cancellation (118 ulps at φ = 0.1, 7 at 0.2), so it is the series there,
/// whose first omitted term is below 1e-20 of the sum.
pub(crate) fn sinc_prime_over_x(x: f64) -> f64 {
    if x.abs() < 1.5 {
        let x2 = x * x;
        SINC_PRIME_OVER_X_SERIES
            .iter()
            .rev()
            .fold(0.0, |acc, c| acc * x2 + c)
    } else {
        (x * x.cos() - x.sin()) / (x * x * x)
    }
}

/// The exponential of a pure X = **x** + **x**°ε: with Φ = ‖X‖ = φ + ((**x**, **x**°)/φ)ε,
/// exp X = cos Φ + (sin Φ/Φ) X, computed without dividing by φ:
/// cos Φ = cos φ − (**x**, **x**°) sinc φ ε, sin Φ/Φ = sinc φ + (**x**, **x**°) sinc′(φ)/φ ε.
/// An error unless X is pure (within 1e-12 relative).
pub fn exp(x: DualQuat) -> Result<DualQuat> {
    let tol = PURE_TOL
        * x.q
            .to_array()
            .into_iter()
            .chain(x.qo.to_array())
            .fold(1.0, |m: f64, c| m.max(c.abs()));
    if !(x.is_finite() && x.q.w.abs() <= tol && x.qo.w.abs() <= tol) {
        return err(format!("exp of a dual quaternion that is not pure ({x})"));
    }
    let v = x.q.vector();
    let vo = x.qo.vector();
    let phi = v.norm();
    let k = v.dot(vo);
    let sc = super::quat::sinc(phi);
    let cos_phi = Dual::new(phi.cos(), -k * sc);
    let sinc_phi = Dual::new(sc, k * sinc_prime_over_x(phi));
    Ok(sinc_phi * x.screw_part() + cos_phi)
}

/// The power Qᵗ. For an integer t it is Qᵗ = Q·Q⋯Q exactly ([`DualQuat::powi`]; Q⁰ = 1, and
/// Q⁻ⁿ needs q ≠ 0), for any Q. Otherwise Q = |Q|·U with the dual norm |Q| (a dual number,
/// which commutes with every dual quaternion) and U = ±unit(Q) with w ≥ 0, and
/// Qᵗ = |Q|ᵗ·exp(t log U): for a unit motor the screw motion about the same axis by tΘ (turn
/// tθ, slide tθ°), not a straight-line slide. An error for a non-finite Q, and for q = 0 with
/// a non-integer t.
pub fn pow(m: DualQuat, t: f64) -> Result<DualQuat> {
    if !m.is_finite() {
        return err(format!("pow of the non-finite dual quaternion {m}"));
    }
    if t.fract() == 0.0 && t.abs() < 9.0e15 {
        return m.powi(t as i64);
    }
    let u = normalised("pow", m)?;
    let norm = m.abs()?.powf(t)?;
    Ok(unit_pow(u, t)? * norm)
}

/// Λᵗ = exp(t log Λ) for a normalised Λ (unit, w ≥ 0).
fn unit_pow(m: DualQuat, t: f64) -> Result<DualQuat> {
    exp(log(m)? * t)
}

/// Screw linear interpolation sclerp(a, b, t) = a(a* b)ᵗ along the shorter path (b is negated
/// when (a.q, b.q) < 0); the inputs are fully normalised first. Equal inputs and a 180° turn
/// between them are fine; an error only for a zero principal part.
pub fn sclerp(a: DualQuat, b: DualQuat, t: f64) -> Result<DualQuat> {
    let a = normalised("sclerp", a)?;
    let mut b = normalised("sclerp", b)?;
    if Quat::dot(a.q, b.q) < 0.0 {
        b = -b;
    }
    let d = a.conj() * b;
    Ok(a * unit_pow(d, t)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::dualquat::tests::{dclose, dqclose};
    use crate::algebra::geometry::{line, motor, rotor, transform, translator};
    use crate::algebra::quat::tests::{arb_axis, arb_vec, vclose};
    use proptest::prelude::*;
    use std::f64::consts::PI;

    // Printed by tests/reference/numerics.py (mpmath, 60 digits, rounded to f64):
    // (x cos x - sin x)/x^3 at 1e-08, 0.05, 0.1, 0.5, 1.0, 1.4, 1.49, 1.5, 2.0, 3.0
    const SINC_PRIME_OVER_X: [f64; 10] = [
        -0.3333333333333333,
        -0.3332500074401317,
        -0.3330001190255757,
        -0.3250740612721331,
        -0.3011686789397568,
        -0.27241098029450544,
        -0.26496241745126375,
        -0.2641153138081482,
        -0.2176988874899958,
        -0.11522583325411866,
    ];

    #[test]
    fn sinc_prime_over_x_is_accurate_on_both_sides_of_the_switch() {
        let points = [1e-8, 0.05, 0.1, 0.5, 1.0, 1.4, 1.49, 1.5, 2.0, 3.0];
        for (x, want) in points.into_iter().zip(SINC_PRIME_OVER_X) {
            let got = sinc_prime_over_x(x);
            // a few ulps (the closed form used from 0.1 up was 118 ulps off there)
            assert!(
                (got - want).abs() <= 4.0 * f64::EPSILON * want.abs(),
                "{x}: {got} vs {want}"
            );
            assert_eq!(sinc_prime_over_x(-x), got);
        }
    }

    fn pm_close(x: DualQuat, y: DualQuat, tol: f64) -> bool {
        dqclose(x, y, tol) || dqclose(x, -y, tol)
    }

    #[test]
    fn identity_has_axis_oz() {
        let (th, a) = screw_params(DualQuat::IDENTITY).unwrap();
        assert_eq!(th, Dual::ZERO);
        assert_eq!(a, screw(Vec3::Z, Vec3::ZERO));
        assert_eq!(log(DualQuat::IDENTITY).unwrap(), DualQuat::ZERO);
        assert_eq!(exp(DualQuat::ZERO).unwrap(), DualQuat::IDENTITY);
        assert!(dqclose(
            pow(DualQuat::IDENTITY, 0.3).unwrap(),
            DualQuat::IDENTITY,
            0.0
        ));
    }

    #[test]
    fn pure_translation() {
        let d = Vec3::new(1.0, -2.0, 2.0);
        let t = translator(3.0, d).unwrap();
        let (th, a) = screw_params(t).unwrap();
        assert!(dclose(th, Dual::new(0.0, 3.0), 1e-15));
        assert!(dqclose(a, screw(d / 3.0, Vec3::ZERO), 1e-15));
        assert!(dqclose(motor(th, a).unwrap(), t, 1e-15));
        // pow of a translation translates by t·d
        assert!(dqclose(
            pow(t, 0.25).unwrap(),
            translator(0.75, d).unwrap(),
            1e-15
        ));
        let mid = sclerp(DualQuat::IDENTITY, t, 0.5).unwrap();
        assert!(vclose(transform(mid, Vec3::ZERO).unwrap(), d * 0.5, 1e-15));
    }

    #[test]
    fn the_pitch_is_the_slide_per_radian_of_the_turn_within_0_to_pi() {
        let z = line(Vec3::ZERO, Vec3::Z).unwrap();
        // 270° sliding 2 along Z is 90° about −Z sliding −2 along −Z: −2/(π/2).
        let m = motor(Dual::new(1.5 * PI, 2.0), z).unwrap();
        assert!((pitch(m).unwrap() + 4.0 / PI).abs() < 1e-14);
        let m = motor(Dual::new(0.5, 0.25), z).unwrap();
        assert!((pitch(m).unwrap() - 0.5).abs() < 1e-14);
        assert_eq!(
            pitch(translator(3.0, Vec3::X).unwrap()).unwrap(),
            f64::INFINITY
        );
        assert_eq!(pitch(DualQuat::IDENTITY).unwrap(), 0.0);
        assert!(pitch(DualQuat::ZERO).is_err());
    }

    #[test]
    fn exactly_pi() {
        let ax = line(Vec3::new(1.0, 2.0, 0.0), Vec3::new(0.0, 1.0, 1.0)).unwrap();
        let m = motor(Dual::new(PI, 0.5), ax).unwrap();
        let (th, a) = screw_params(m).unwrap();
        assert!(dclose(th, Dual::new(PI, 0.5), 1e-15), "{th}");
        assert!(dqclose(a, ax, 1e-14) || dqclose(a, -ax, 1e-14));
        assert!(pm_close(motor(th, a).unwrap(), m, 1e-15));
        // sclerp across exactly 180°
        let r = rotor(PI, line(Vec3::ZERO, Vec3::Z).unwrap()).unwrap();
        let h = sclerp(DualQuat::IDENTITY, r, 0.5).unwrap();
        assert!(vclose(transform(h, Vec3::X).unwrap(), Vec3::Y, 1e-15));
        // and with the sign of the end flipped (w = −0 vs 0)
        assert!(sclerp(DualQuat::IDENTITY, -r, 0.5).is_ok());
    }

    #[test]
    fn tiny_turn() {
        let ax = line(Vec3::new(0.0, 1.0, 0.0), Vec3::Z).unwrap();
        let m = motor(Dual::new(1e-9, 0.0), ax).unwrap();
        let (th, a) = screw_params(m).unwrap();
        assert!((th.a - 1e-9).abs() < 1e-22);
        assert!(th.b.abs() < 1e-15);
        // the axis position is ill-conditioned (≈ 1e-16/1e-9), the motor is not
        assert!(dqclose(a, ax, 1e-6));
        assert!(pm_close(motor(th, a).unwrap(), m, 1e-15));
        // pow of a tiny turn
        let p = pow(m, 0.5).unwrap();
        assert!(dqclose(p, motor(Dual::new(5e-10, 0.0), ax).unwrap(), 1e-15));
        let x = transform(p, Vec3::ZERO).unwrap();
        // turning about the line x=0,y=1 by 5e-10 moves the origin by ≈ (5e-10, 0, 0)
        assert!((x.x - 5e-10).abs() < 1e-20 && x.y.abs() < 1e-18);
    }

    #[test]
    fn slightly_non_unit_inputs() {
        let ax = line(Vec3::new(2.0, 0.0, 1.0), Vec3::new(1.0, 1.0, 0.0)).unwrap();
        let m = motor(Dual::new(1.0, 2.0), ax).unwrap();
        let off = DualQuat::new(m.q * (1.0 + 1e-9), m.qo * (1.0 + 1e-9) + m.q * 1e-10);
        let (th, a) = screw_params(off).unwrap();
        assert!(dclose(th, Dual::new(1.0, 2.0), 1e-9));
        assert!(dqclose(a, ax, 1e-9));
        let s = sclerp(off, off, 0.7).unwrap();
        assert!(dqclose(s, m, 1e-9) && s.is_unit(1e-15));
    }

    #[test]
    fn errors() {
        assert!(screw_angle(DualQuat::EPS).is_err());
        assert!(screw_axis(DualQuat::ZERO).is_err());
        assert!(log(DualQuat::EPS).is_err());
        assert!(exp(DualQuat::IDENTITY).is_err());
        assert!(exp(DualQuat::EPS).is_err());
        assert!(pow(DualQuat::ZERO, 0.5).is_err());
        assert!(pow(DualQuat::EPS, -1.0).is_err());
        // an integer power is the repeated product, defined for any Q: (q°ε)² = 0
        assert_eq!(pow(DualQuat::EPS, 1.0).unwrap(), DualQuat::EPS);
        assert_eq!(pow(DualQuat::EPS, 2.0).unwrap(), DualQuat::ZERO);
        assert!(pow(
            DualQuat::new(Quat::new(f64::NAN, 0.0, 0.0, 0.0), Quat::ZERO),
            2.0
        )
        .is_err());
        assert!(sclerp(DualQuat::ZERO, DualQuat::IDENTITY, 0.5).is_err());
        let e = exp(DualQuat::IDENTITY).unwrap_err();
        assert!(e.message.starts_with("exp of"));
    }

    #[test]
    fn opposite_motors_interpolate_as_constant() {
        let m = motor(Dual::new(0.7, 1.0), line(Vec3::X, Vec3::Y).unwrap()).unwrap();
        for t in [0.0, 0.5, 1.0] {
            assert!(dqclose(sclerp(m, -m, t).unwrap(), m, 1e-15));
            assert!(dqclose(sclerp(m, m, t).unwrap(), m, 1e-15));
        }
    }

    /// A unit line, a turn in (−π, π] and a slide.
    fn arb_screw() -> impl Strategy<Value = (Dual, DualQuat)> {
        (arb_vec(), arb_axis(), -3.1..3.1f64, -5.0..5.0f64)
            .prop_map(|(p, d, th, sl)| (Dual::new(th, sl), line(p, d).unwrap()))
    }

    proptest! {
        #[test]
        fn angle_and_axis_round_trip((th, ax) in arb_screw()) {
            let m = motor(th, ax).unwrap();
            let (th2, ax2) = screw_params(m).unwrap();
            prop_assert!((0.0..=PI).contains(&th2.a));
            prop_assert!(ax2.is_line(1e-12));
            prop_assert!(pm_close(motor(th2, ax2).unwrap(), m, 1e-12));
            // A turn in (−π, π] about A is |θ| about ±A with the slide's sign following:
            // the pitch is the slide over the turn as given.
            if th.a.abs() > 1e-3 {
                let p = pitch(m).unwrap();
                prop_assert!((p - th.b / th.a).abs() <= 1e-9 * (1.0 + p.abs()), "{} vs {}", p, th.b / th.a);
            }
            // the same screw up to orientation of the axis
            if th.a.abs() > 1e-6 {
                let flip = th.a < 0.0;
                let exp_th = if flip { -th } else { th };
                let exp_ax = if flip { -ax } else { ax };
                prop_assert!(dclose(th2, exp_th, 1e-9));
                prop_assert!(dqclose(ax2, exp_ax, 1e-9));
            }
        }

        #[test]
        fn exp_inverts_log((th, ax) in arb_screw()) {
            let m = motor(th, ax).unwrap();
            let l = log(m).unwrap();
            prop_assert!(l.is_pure(1e-15));
            prop_assert!(pm_close(exp(l).unwrap(), m, 1e-12));
            // log Λ = (Θ/2)A
            let (t2, a2) = screw_params(m).unwrap();
            prop_assert!(dqclose(l, (t2 * 0.5) * a2, 1e-15));
        }

        #[test]
        fn pow_scales_the_screw((th, ax) in arb_screw(), t in -2.0..2.0f64) {
            let m = motor(th, ax).unwrap();
            let p = pow(m, t).unwrap();
            prop_assert!(pm_close(p, motor(th * t, ax).unwrap(), 1e-11));
            prop_assert!(p.is_unit(1e-12));
        }

        #[test]
        fn pow_integer_is_repeated_product((th, ax) in arb_screw(), n in 0i64..5) {
            let m = motor(th, ax).unwrap();
            prop_assert!(pm_close(pow(m, n as f64).unwrap(), m.powi(n).unwrap(), 1e-11));
        }

        #[test]
        fn sclerp_endpoints_and_screw_path(
            (th, ax) in arb_screw(), (th0, ax0) in arb_screw(), t in 0.0..1.0f64, p in arb_vec()
        ) {
            let a = motor(th0, ax0).unwrap();
            let b = a * motor(th, ax).unwrap();
            prop_assert!(pm_close(sclerp(a, b, 0.0).unwrap(), a, 1e-12));
            prop_assert!(pm_close(sclerp(a, b, 1.0).unwrap(), b, 1e-11));
            // from the identity, sclerp follows the screw: motor(tΘ, A)
            let m = motor(th, ax).unwrap();
            let s = sclerp(DualQuat::IDENTITY, m, t).unwrap();
            prop_assert!(pm_close(s, motor(th * t, ax).unwrap(), 1e-11));
            let x = transform(s, p).unwrap();
            let y = transform(motor(th * t, ax).unwrap(), p).unwrap();
            prop_assert!(vclose(x, y, 1e-11));
            // and from a: a·motor(tΘ, A)
            let s2 = sclerp(a, b, t).unwrap();
            prop_assert!(pm_close(s2, a * motor(th * t, ax).unwrap(), 1e-10));
        }
    }
}
