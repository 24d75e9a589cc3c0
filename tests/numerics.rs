//! The numerical edges of the algebra measured against 60-digit references: small rotations
//! kept by log/pow/screw_axis, asin/acos derivatives next to ±1, norms and everything built on
//! them from 1e-300 to 1e300, integer powers beyond 2⁵³ and at i64::MIN, pow of non-unit
//! dual quaternions, and NaN printed with its sign by write and format alike.
//!
//! The constants below are printed by `python3 tests/reference/numerics.py` (mpmath 1.3, 60
//! digits, each result rounded to the nearest f64); the script names each one's inputs. Its
//! last constant, SINC_PRIME_OVER_X, is in the unit tests of src/algebra/screw.rs.

// The script prints asin(0.5) = π/6 and acos(0.5) = π/3 as the numbers they are.
#![allow(clippy::approx_constant)]

use dq::algebra::dual::real_powi;
use dq::algebra::geometry::{line, rotor, to_matrix4, transform};
use dq::algebra::{screw, Dual, DualQuat, Quat, Vec3};
use dq::Interpreter;
use proptest::prelude::*;

// ----- printed by tests/reference/numerics.py -----
// rotor(1e-14, line(O, Z)): screw_angle, then the w and z of its powers 1e6 and 1e6 + 0.5
const SMALL_TURN_ANGLE: [f64; 1] = [1e-14];
const SMALL_TURN_POW_INT: [f64; 2] = [1.0, 5e-09];
const SMALL_TURN_POW_HALF: [f64; 2] = [1.0, 5.0000025e-09];
const OFFSET_TURN_SQRT: [f64; 3] = [1.0, 2.5e-15, 5e-15];
// asin(dual(a, 1)).b at 0.9999999999, -0.999999999997, 0.9999999999999999, 0.9999999990686774, 0.5, -0.999999
const ASIN_DERIVATIVE: [f64; 6] = [
    70710.67519510884,
    408245.25196443876,
    67108864.0,
    23170.475011315586,
    1.1547005383792515,
    707.1069579531425,
];
const ASIN_VALUE: [f64; 6] = [
    1.5707821846586878,
    -1.5707938772869228,
    1.5707963118937354,
    1.5707531684220182,
    0.5235987755982989,
    -1.5693821131146521,
];
const ACOS_VALUE: [f64; 6] = [
    1.4142136208911564e-05,
    3.1415902040818193,
    1.4901161193847656e-08,
    4.315837287850502e-05,
    1.0471975511965979,
    3.1401784399095485,
];
// unit(quat(3e-160, 4e-160, 0, 0))
const UNIT_TINY: [f64; 4] = [0.6, 0.8, 0.0, 0.0];
// abs(quat(1e300, 1e300, 0, 0)), abs(quat(1e-300, -2e-300, 3e-300, 4e-300))
const NORM_HUGE_TINY: [f64; 2] = [1.4142135623730952e+300, 5.4772255750516616e-300];
// unit(quat(1e-300, -2e-300, 3e-300, 4e-300)), unit(quat(1e300, -2e300, 3e300, 4e300))
const UNIT_1E_M300: [f64; 4] = [
    0.18257418583505536,
    -0.3651483716701107,
    0.5477225575051662,
    0.7302967433402214,
];
const UNIT_1E300: [f64; 4] = [
    0.18257418583505536,
    -0.3651483716701107,
    0.5477225575051661,
    0.7302967433402214,
];
// inverse(quat(1e-160, 2e-160, -3e-160, 4e-160)), inverse(quat(1e200, 1e200, 1e200, -1e200))
const INVERSE_TINY: [f64; 4] = [
    3.3333333333333333e+158,
    -6.666666666666667e+158,
    1e+159,
    -1.3333333333333333e+159,
];
const INVERSE_HUGE: [f64; 4] = [2.5e-201, -2.5e-201, -2.5e-201, 2.5e-201];
// matrix(quat(1e-200, 2e-200, 3e-200, 4e-200)), row by row
const MATRIX_TINY: [f64; 9] = [
    -0.6666666666666666,
    0.13333333333333333,
    0.7333333333333333,
    0.6666666666666666,
    -0.3333333333333333,
    0.6666666666666666,
    0.3333333333333333,
    0.9333333333333333,
    0.13333333333333333,
];
// rotate(quat(1e300, 2e300, -1e300, 5e299), (1, 2, 3)): vec(q p q^-1)
const ROTATE_HUGE: [f64; 3] = [-1.0, -3.6, -0.2];
// abs((1e300, 1e300, 1e300)), unit((1e-310, 2e-310, 2e-310)) (subnormal coordinates)
const TRIPLE_NORM_HUGE: [f64; 1] = [1.7320508075688774e+300];
const TRIPLE_UNIT_SUBNORMAL: [f64; 3] =
    [0.3333333333333333, 0.6666666666666666, 0.6666666666666666];
// abs(dualquat(quat(1e300, 1e300, 0, 0), quat(1e300, 0, 0, 0)))
const DQ_ABS_HUGE: [f64; 2] = [1.4142135623730952e+300, 7.071067811865476e+299];
// unit(dualquat(quat(3e-160, 4e-160, 0, 0), quat(1e-160, 0, 2e-160, 0))): q then q°
const DQ_UNIT_TINY: [f64; 8] = [0.6, 0.8, 0.0, 0.0, 0.128, -0.096, 0.4, 0.0];
// dual(-(1 - 2^-53), 1)^-(2^62 + 1)
const DUAL_POWI_HUGE: [f64; 2] = [-2.2844135865398217e+222, -1.0534998197351261e+241];
// ----- end of the script's output -----

/// How many f64 steps apart a and b are (0 for equal values, including 0 and −0).
fn ulps(a: f64, b: f64) -> u64 {
    if a == b {
        return 0;
    }
    let key = |x: f64| {
        let bits = x.to_bits() as i64;
        if bits < 0 {
            i64::MIN - bits
        } else {
            bits
        }
    };
    key(a).abs_diff(key(b))
}

#[track_caller]
fn assert_ulps(got: &[f64], want: &[f64], max: u64) {
    assert_eq!(got.len(), want.len());
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            ulps(*g, *w) <= max,
            "component {i}: {g:e} is {} ulps from {w:e} (at most {max})",
            ulps(*g, *w)
        );
    }
}

fn quat(q: Quat) -> [f64; 4] {
    q.to_array()
}

fn run(source: &str) -> String {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq.run("numerics.dq", source)
        .unwrap_or_else(|e| panic!("{source}: {e:?}"));
    dq.take_output()
}

// ----- 1. small rotations -----

#[test]
fn a_turn_of_1e_14_is_kept_by_screw_angle_axis_log_and_pow() {
    let oz = line(Vec3::ZERO, Vec3::Z).unwrap();
    let r = rotor(1e-14, oz).unwrap();
    // the input the script assumes
    assert_eq!(
        r,
        DualQuat::new(Quat::new(1.0, 0.0, 0.0, 0.5 * 1e-14), Quat::ZERO)
    );
    let (theta, axis) = screw::screw_params(r).unwrap();
    assert_ulps(&[theta.a, theta.b], &[SMALL_TURN_ANGLE[0], 0.0], 1);
    assert_eq!(axis, oz);
    let log = screw::log(r).unwrap();
    assert_ulps(&quat(log.q), &[0.0, 0.0, 0.0, SMALL_TURN_ANGLE[0] / 2.0], 1);
    // the case: a rotation of 1e-8 about Oz, not the identity
    for (t, want) in [(1e6, SMALL_TURN_POW_INT), (1e6 + 0.5, SMALL_TURN_POW_HALF)] {
        let p = screw::pow(r, t).unwrap();
        assert_ulps(&quat(p.q), &[want[0], 0.0, 0.0, want[1]], 4);
        assert_eq!(p.qo, Quat::ZERO);
    }
}

#[test]
fn a_small_turn_about_an_offset_axis_keeps_its_axis() {
    let ax = line(Vec3::new(1.0, 2.0, 0.0), Vec3::Z).unwrap();
    let r = rotor(1e-14, ax).unwrap();
    let s = 0.5 * 1e-14;
    assert_eq!(
        r,
        DualQuat::new(
            Quat::new(1.0, 0.0, 0.0, s),
            Quat::new(0.0, 2.0 * s, -s, 0.0)
        )
    );
    // before: below 2e-14 rad this was taken for a translation by (2e-14, -1e-14, 0)
    let axis = screw::screw_axis(r).unwrap();
    assert_ulps(&quat(axis.q), &[0.0, 0.0, 0.0, 1.0], 0);
    assert_ulps(&quat(axis.qo), &[0.0, 2.0, -1.0, 0.0], 1);
    let half = screw::pow(r, 0.5).unwrap();
    let [w, z, m] = OFFSET_TURN_SQRT;
    assert_ulps(&quat(half.q), &[w, 0.0, 0.0, z], 2);
    assert_ulps(&quat(half.qo), &[0.0, m, -m / 2.0, 0.0], 2);
    // sclerp shares the code: halfway from the identity is the square root
    let mid = screw::sclerp(DualQuat::IDENTITY, r, 0.5).unwrap();
    assert_ulps(&quat(mid.q), &[w, 0.0, 0.0, z], 2);
    assert_ulps(&quat(mid.qo), &[0.0, m, -m / 2.0, 0.0], 2);
}

#[test]
fn turns_down_to_1e_300_rad_are_rotations() {
    let ax = line(Vec3::new(1.0, 2.0, 0.0), Vec3::Z).unwrap();
    let r = rotor(1e-300, ax).unwrap();
    let (theta, axis) = screw::screw_params(r).unwrap();
    // 2 atan(s) = 2s to far below rounding for s = 5e-301
    assert_ulps(&[theta.a, theta.b], &[1e-300, 0.0], 1);
    assert_ulps(&quat(axis.qo), &[0.0, 2.0, -1.0, 0.0], 1);
    // 1e300 is beyond the integers pow multiplies out: the screw path, a turn of 1 rad
    let p = screw::pow(r, 1e300).unwrap();
    let (t2, axis2) = screw::screw_params(p).unwrap();
    assert!((t2.a - 1.0).abs() < 1e-15, "{t2}");
    assert_ulps(&quat(axis2.qo), &[0.0, 2.0, -1.0, 0.0], 2);
    // the quaternion log keeps it too
    let q = Quat::from_axis_angle(1e-300, Vec3::Z).unwrap();
    assert_ulps(&quat(q.log().unwrap()), &[0.0, 0.0, 0.0, 5e-301], 1);
}

// ----- 2. asin and acos next to ±1 -----

#[test]
fn asin_and_acos_derivatives_are_accurate_next_to_one() {
    let points = [
        1.0 - 1e-10,
        -(1.0 - 3e-12),
        1.0 - 2f64.powi(-53),
        1.0 - 2f64.powi(-30),
        0.5,
        -0.999999,
    ];
    for (i, a) in points.into_iter().enumerate() {
        let s = Dual::new(a, 1.0).asin().unwrap();
        let c = Dual::new(a, 1.0).acos().unwrap();
        assert_ulps(&[s.a, c.a], &[ASIN_VALUE[i], ACOS_VALUE[i]], 1);
        // 1/√(1 − a²) was 2.5e-11 off relatively (2·10⁵ ulps) at 1 − 1e-10
        assert_ulps(&[s.b, -c.b], &[ASIN_DERIVATIVE[i], ASIN_DERIVATIVE[i]], 2);
    }
    assert!(Dual::new(1.0, 1.0).asin().is_err());
    assert!(Dual::new(-1.0, 1.0).acos().is_err());
}

// ----- 3. from 1e-300 to 1e300 -----

#[test]
fn quaternion_norms_units_and_inverses_at_the_ends_of_the_range() {
    let tiny = Quat::new(3e-160, 4e-160, 0.0, 0.0);
    // was 0.6000033+0.8000045i: |q|² underflowed into the subnormals
    assert_ulps(&quat(tiny.unit().unwrap()), &UNIT_TINY, 1);
    assert_eq!(
        run("write(unit(quat(3e-160, 4e-160, 0, 0)));"),
        "0.6+0.8i+0j+0k\n"
    );
    let huge = Quat::new(1e300, 1e300, 0.0, 0.0);
    let small = Quat::new(1e-300, -2e-300, 3e-300, 4e-300);
    assert_ulps(&[huge.norm(), small.norm()], &NORM_HUGE_TINY, 1);
    assert_ulps(&quat(small.unit().unwrap()), &UNIT_1E_M300, 2);
    let large = Quat::new(1e300, -2e300, 3e300, 4e300);
    assert_ulps(&quat(large.unit().unwrap()), &UNIT_1E300, 2);
    let inv_tiny = Quat::new(1e-160, 2e-160, -3e-160, 4e-160)
        .inverse()
        .unwrap();
    assert_ulps(&quat(inv_tiny), &INVERSE_TINY, 3);
    let inv_huge = Quat::new(1e200, 1e200, 1e200, -1e200).inverse().unwrap();
    assert_ulps(&quat(inv_huge), &INVERSE_HUGE, 3);
    // a quaternion whose inverse overflows, and one near the largest real
    assert!(Quat::new(3e-320, 4e-320, 0.0, 0.0).inverse().is_err());
    let max = Quat::new(f64::MAX, f64::MAX, 0.0, 0.0);
    let s = std::f64::consts::FRAC_1_SQRT_2;
    assert_ulps(&quat(max.unit().unwrap()), &[s, s, 0.0, 0.0], 1);
    assert!(max.inverse().unwrap().is_finite());
}

#[test]
fn rotation_matrices_and_rotations_at_the_ends_of_the_range() {
    let m = Quat::new(1e-200, 2e-200, 3e-200, 4e-200).to_matrix();
    let flat: Vec<f64> = m.iter().flatten().copied().collect();
    for (g, w) in flat.iter().zip(MATRIX_TINY) {
        assert!((g - w).abs() <= 4.0 * f64::EPSILON, "{g} vs {w}");
    }
    let r = Quat::new(1e300, 2e300, -1e300, 5e299)
        .rotate(Vec3::new(1.0, 2.0, 3.0))
        .unwrap();
    for (g, w) in r.to_array().iter().zip(ROTATE_HUGE) {
        assert!((g - w).abs() <= 4.0 * 3.75 * f64::EPSILON, "{g} vs {w}");
    }
    // a rigid motion scaled by 1e300 or 1e-300 still moves points, and has the same matrix
    let rot = rotor(1.0, line(Vec3::ZERO, Vec3::Z).unwrap()).unwrap();
    let x = transform(rot, Vec3::X).unwrap();
    for k in [1e300, 1e-300] {
        let scaled = rot * k;
        let y = transform(scaled, Vec3::X).unwrap();
        assert!((y - x).norm() <= 2.0 * f64::EPSILON, "{k}: {y}");
        let (a, b) = (to_matrix4(scaled), to_matrix4(rot));
        for i in 0..4 {
            for j in 0..4 {
                assert!((a[i][j] - b[i][j]).abs() <= 2.0 * f64::EPSILON);
            }
        }
    }
}

#[test]
fn triples_and_dual_quaternions_at_the_ends_of_the_range() {
    assert_ulps(
        &[Vec3::new(1e300, 1e300, 1e300).norm()],
        &TRIPLE_NORM_HUGE,
        1,
    );
    let sub = Vec3::new(1e-310, 2e-310, 2e-310).try_unit().unwrap();
    assert_ulps(&sub.to_array(), &TRIPLE_UNIT_SUBNORMAL, 2);
    assert!(Vec3::new(f64::MAX, f64::MAX, 0.0).try_unit().is_some());
    let big = DualQuat::new(
        Quat::new(1e300, 1e300, 0.0, 0.0),
        Quat::new(1e300, 0.0, 0.0, 0.0),
    );
    let a = big.abs().unwrap();
    assert_ulps(&[a.a, a.b], &DQ_ABS_HUGE, 2);
    let tiny = DualQuat::new(
        Quat::new(3e-160, 4e-160, 0.0, 0.0),
        Quat::new(1e-160, 0.0, 2e-160, 0.0),
    );
    let u = tiny.unit().unwrap();
    let got: Vec<f64> = quat(u.q).into_iter().chain(quat(u.qo)).collect();
    // the zero components come out as rounding-level values, not exactly 0
    for (g, w) in got.iter().zip(DQ_UNIT_TINY) {
        assert!((g - w).abs() <= 2.0 * f64::EPSILON, "{g} vs {w}");
    }
    // Q Q⁻¹ = 1 where |q|² underflows
    let inv = tiny.inverse().unwrap();
    let one = tiny * inv;
    assert!(
        (one - DualQuat::IDENTITY).q.norm() < 4.0 * f64::EPSILON,
        "{one}"
    );
    assert!(
        (one - DualQuat::IDENTITY).qo.norm() < 4.0 * f64::EPSILON,
        "{one}"
    );
}

/// A quaternion with components of size about 10^e, e in −300..300.
fn arb_scaled_quat() -> impl Strategy<Value = (Quat, f64)> {
    (prop::array::uniform4(-1.0..1.0f64), -300i32..=300)
        .prop_filter("not near zero", |(c, _)| {
            c.iter().map(|x| x * x).sum::<f64>() > 1e-4
        })
        .prop_map(|(c, e)| {
            let k = 10f64.powi(e);
            (Quat::new(c[0] * k, c[1] * k, c[2] * k, c[3] * k), k)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn unit_has_norm_one_at_every_scale((q, _) in arb_scaled_quat()) {
        let u = q.unit().unwrap();
        prop_assert!((u.norm() - 1.0).abs() <= 4.0 * f64::EPSILON, "{q} -> {u}");
        let v = q.vector().try_unit().unwrap_or(Vec3::Z);
        prop_assert!((v.norm() - 1.0).abs() <= 4.0 * f64::EPSILON);
        let d = DualQuat::new(q, q * 0.5 + Quat::K * (q.norm() * 0.25)).unit().unwrap();
        prop_assert!(d.is_unit(8.0 * f64::EPSILON), "{d}");
    }

    #[test]
    fn scaling_changes_neither_rotation_nor_inverse((q, k) in arb_scaled_quat(), p in prop::array::uniform3(-5.0..5.0f64)) {
        let base = q / k;
        let p = Vec3::from_array(p);
        let (r, rb) = (q.rotate(p).unwrap(), base.rotate(p).unwrap());
        prop_assert!((r - rb).norm() <= 1e-14 * (1.0 + p.norm()), "{r} vs {rb}");
        let (m, mb) = (q.to_matrix(), base.to_matrix());
        for i in 0..3 { for j in 0..3 {
            prop_assert!((m[i][j] - mb[i][j]).abs() <= 1e-14);
        }}
        let one = q * q.inverse().unwrap();
        prop_assert!((one - Quat::IDENTITY).norm() <= 8.0 * f64::EPSILON, "{one}");
    }
}

// ----- 4. integer powers beyond 2⁵³, i64::MIN included -----

#[test]
fn dual_powers_at_i64_min_do_not_wrap() {
    let two63 = 2f64.powi(63);
    assert_eq!(
        Dual::new(1.0, 1.0).powi(i64::MIN).unwrap(),
        Dual::new(1.0, -two63)
    );
    // (−1)^MIN = 1 and (−1)^(MIN−1) = −1: the derivative is MIN·(−1) = 2⁶³
    assert_eq!(
        Dual::new(-1.0, 1.0).powi(i64::MIN).unwrap(),
        Dual::new(1.0, two63)
    );
    assert_eq!(
        Dual::new(-1.0, 1.0).powi(i64::MAX).unwrap(),
        Dual::new(-1.0, two63)
    );
    let z = Dual::new(2.0, 1.0).powi(i64::MIN).unwrap();
    assert_eq!((z.a, z.b.abs()), (0.0, 0.0));
    assert!(Dual::new(0.0, 1.0).powi(i64::MIN).is_err());
    let n = -(2i64.pow(62) + 1);
    let h = Dual::new(-(1.0 - 2f64.powi(-53)), 1.0).powi(n).unwrap();
    assert_ulps(&[h.a, h.b], &DUAL_POWI_HUGE, 4);
    // the real power underneath keeps the parity of an odd exponent beyond 2⁵³
    assert_eq!(real_powi(-1.0, i128::from(i64::MAX)), -1.0);
    assert_eq!(real_powi(-1.0, i128::from(i64::MIN) - 1), -1.0);
    // and through the language (a debug build panics on an overflow)
    assert_eq!(
        run("write(dual(-1, 1) ^ (-9223372036854775807 - 1), dual(1, 1) ^ (-9223372036854775807 - 1));"),
        "1+9.223372036854776e+18ε 1-9.223372036854776e+18ε\n"
    );
    assert_eq!(
        run("write(quat(0, 1, 0, 0) ^ (-9223372036854775807 - 1), dual(-1, 1) ^ 9223372036854775807);"),
        "1+0i+0j+0k -1+9.223372036854776e+18ε\n"
    );
}

// ----- 5. pow of a non-unit dual quaternion -----

fn dq_close(p: DualQuat, q: DualQuat, tol: f64) -> bool {
    let scale = 1.0 + p.q.norm().max(q.q.norm()) + p.qo.norm().max(q.qo.norm());
    (p.q - q.q).norm() + (p.qo - q.qo).norm() <= tol * scale
}

#[test]
fn pow_of_a_non_unit_dual_quaternion_is_its_power() {
    let q = DualQuat::new(
        Quat::new(0.5, 1.0, -1.5, 2.0),
        Quat::new(0.5, -1.0, 2.0, 0.25),
    );
    let mut product = DualQuat::IDENTITY;
    for n in 0..=5 {
        assert_eq!(screw::pow(q, n as f64).unwrap(), q.powi(n).unwrap());
        assert!(
            dq_close(screw::pow(q, n as f64).unwrap(), product, 1e-14),
            "{n}"
        );
        product *= q;
    }
    let inv = q.inverse().unwrap();
    assert!(dq_close(
        screw::pow(q, -3.0).unwrap(),
        inv * inv * inv,
        1e-14
    ));
    // a non-integer power squares back: (Q^½)² = Q (w > 0 here), and Q^1.5 = Q^½·Q
    let half = screw::pow(q, 0.5).unwrap();
    assert!(dq_close(half * half, q, 1e-14), "{}", half * half);
    assert!(dq_close(screw::pow(q, 1.5).unwrap(), half * q, 1e-14));
    // a scaled motor: (2Λ)ᵗ = 2ᵗ Λᵗ
    let m = rotor(1.0, line(Vec3::new(1.0, 0.0, 0.0), Vec3::Y).unwrap()).unwrap();
    let p = screw::pow(m * 2.0, 0.25).unwrap();
    assert!(dq_close(
        p,
        screw::pow(m, 0.25).unwrap() * 2f64.powf(0.25),
        1e-15
    ));
    // the quaternion pow is the repeated product for an integer exponent too
    let r = Quat::new(1.0, 1.0, 0.0, 0.0);
    assert_eq!(r.powf(2.0).unwrap(), Quat::new(0.0, 2.0, 0.0, 0.0));
    assert_eq!(Quat::scalar(2.0).powf(3.0).unwrap(), Quat::scalar(8.0));
    assert_eq!(
        run("dualquat Q = dualquat(quat(0.5, 1, -1.5, 2), quat(0.5, -1, 2, 0.25)); write(approx_equal(pow(Q, 3), Q^3, 0), approx_equal(pow(Q, -2), Q^-2, 0), pow(quat(2, 0, 0, 0), 3));"),
        "true true 8+0i+0j+0k\n"
    );
}

proptest! {
    #[test]
    fn integer_pow_is_the_repeated_product(
        c in prop::array::uniform4(-2.0..2.0f64), d in prop::array::uniform4(-2.0..2.0f64), n in -4i64..7
    ) {
        let q = DualQuat::new(Quat::new(c[0], c[1], c[2], c[3]), Quat::new(d[0], d[1], d[2], d[3]));
        prop_assume!(q.q.norm() > 0.3);
        let base = if n < 0 { q.inverse().unwrap() } else { q };
        let mut product = DualQuat::IDENTITY;
        for _ in 0..n.unsigned_abs() { product *= base; }
        let p = screw::pow(q, n as f64).unwrap();
        prop_assert!(dq_close(p, product, 1e-12), "{p} vs {product}");
        // a non-integer power is continuous there: Q^(n + 1e-9) is close to Qⁿ up to sign
        let near = screw::pow(q, n as f64 + 1e-9).unwrap();
        prop_assert!(dq_close(near, p, 1e-6) || dq_close(near, -p, 1e-6), "{near} vs {p}");
    }
}

// ----- 6. NaN printed with its sign, by write and format alike -----

#[test]
fn nan_prints_with_its_sign_everywhere() {
    let nan = f64::NAN;
    assert_eq!(Dual::new(1.0, nan).to_string(), "1+nanε");
    assert_eq!(Dual::new(1.0, -nan).to_string(), "1-nanε");
    assert_eq!(
        Quat::new(-nan, nan, -0.0, 1.0).to_string(),
        "-nan+nani+0j+1k"
    );
    // abs clears the sign bit and − sets it, whatever sign the hardware gives inf − inf
    let out = run("real n = abs(inf - inf);\n\
         write(n, -n, dual(1, n), dual(1, -n), (n, -n), quat(n, -n, 0, 1));\n\
         write(format(n, 2), format(-n, 2), format(-inf, 1), format(-0.0, 2));\n\
         write(string(-n) == format(-n, 3), string(dual(1, n)));");
    assert_eq!(
        out,
        "nan -nan 1+nanε 1-nanε (nan,-nan) nan-nani+0j+1k\n\
         nan -nan -inf 0.00\n\
         true 1+nanε\n"
    );
    // an error message formats its values the same way
    let mut dq = Interpreter::new();
    let err = dq
        .run("e.dq", "write(inverse(dual(0, abs(inf - inf))));")
        .unwrap_err();
    assert!(err.items[0].message.contains("(0+nanε)"), "{err:?}");
}
