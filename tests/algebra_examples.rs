//! The four worked examples of FORMULAS.md, through the public API only. Expected values are
//! computed with plain trigonometry, independently of the dual-quaternion code.

use dq::algebra::geometry::{
    line, line_dir, line_point, motor, point, rotor, screw, to_point, transform, transform_line,
    transform_point,
};
use dq::algebra::{screw as sc, Dual, DualQuat, Quat, Vec3};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

const OZ: DualQuat = DualQuat::new(Quat::K, Quat::ZERO);

fn vclose(a: Vec3, b: Vec3, tol: f64) -> bool {
    (a - b).norm() <= tol
}

fn dqclose(p: DualQuat, q: DualQuat, tol: f64) -> bool {
    (p.q - q.q).norm() <= tol && (p.qo - q.qo).norm() <= tol
}

/// Example 1: the line through the origin along (1,1,0)/√2 screwed about Oz by π/4 + 1ε is
/// (0,1,0) + (−1,0,0)ε, the line through (0,0,1) along Oy.
#[test]
fn example_1_line_screwed_about_oz() {
    let l = screw(Vec3::new(FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0), Vec3::ZERO);
    let m = motor(Dual::new(PI / 4.0, 1.0), OZ).unwrap();
    let l2 = transform_line(m, l);
    let expect = screw(Vec3::Y, Vec3::new(-1.0, 0.0, 0.0));
    assert!(dqclose(l2, expect, 1e-15), "{l2}");
    assert!(vclose(line_point(l2).unwrap(), Vec3::Z, 1e-15));
    assert!(vclose(line_dir(l2), Vec3::Y, 1e-15));
    // the same by the Rodrigues–Hamilton form
    let rh = dq::algebra::geometry::rodrigues_hamilton(Dual::new(PI / 4.0, 1.0), OZ, l).unwrap();
    assert!(dqclose(rh, expect, 1e-15));
}

/// Example 2: the helicoid. Θ = π/40 + (π/80)ε about Oz applied n times: P₁ = 1 + iε goes to
/// (cos nπ/40, sin nπ/40, nπ/80), P₂ = 1 − iε to the opposite point at the same height, and
/// the x axis to the line through (0, 0, nπ/80) along (cos nπ/40, sin nπ/40, 0).
#[test]
fn example_2_helicoid() {
    let step = motor(Dual::new(PI / 40.0, PI / 80.0), OZ).unwrap();
    let mut p1 = point(Vec3::X);
    let mut p2 = point(-Vec3::X);
    let mut l = screw(Vec3::X, Vec3::ZERO);
    for n in 1..=200 {
        p1 = transform_point(step, p1);
        p2 = transform_point(step, p2);
        l = transform_line(step, l);
        let nf = n as f64;
        let (s, c) = (nf * PI / 40.0).sin_cos();
        let h = nf * PI / 80.0;
        let tol = 1e-13 * nf;
        assert!(
            vclose(to_point(p1).unwrap(), Vec3::new(c, s, h), tol),
            "P1 at {n}"
        );
        assert!(
            vclose(to_point(p2).unwrap(), Vec3::new(-c, -s, h), tol),
            "P2 at {n}"
        );
        assert!(
            vclose(line_dir(l), Vec3::new(c, s, 0.0), tol),
            "L dir at {n}"
        );
        assert!(
            vclose(line_point(l).unwrap(), Vec3::new(0.0, 0.0, h), tol),
            "L at {n}"
        );
        // n steps at once: Λⁿ = motor(nΘ, Oz)
        if n % 40 == 0 {
            let mn = step.powi(n).unwrap();
            let direct = motor(Dual::new(nf * PI / 40.0, h), OZ).unwrap();
            assert!(dqclose(mn, direct, 1e-13) || dqclose(mn, -direct, 1e-13));
            assert!(vclose(
                transform(mn, Vec3::X).unwrap(),
                Vec3::new(c, s, h),
                tol
            ));
        }
    }
    // after 200 steps P₁ has turned by 5π (two and a half turns) and risen by 5π/2
    assert!(vclose(
        to_point(p1).unwrap(),
        Vec3::new(-1.0, 0.0, 2.5 * PI),
        1e-11
    ));
}

/// Example 3: the Plücker conoid. For t in [0, 2π], Θ = t + sin(2t)ε about Oz moves the segment
/// from the origin to (1,0,0) to the segment from (0,0,sin 2t) to (cos t, sin t, sin 2t).
#[test]
fn example_3_plucker_conoid() {
    let seg = screw(Vec3::X, Vec3::ZERO);
    for i in 0..=64 {
        let t = 2.0 * PI * i as f64 / 64.0;
        let m = motor(Dual::new(t, (2.0 * t).sin()), OZ).unwrap();
        let z = (2.0 * t).sin();
        let a = transform(m, Vec3::ZERO).unwrap();
        let b = transform(m, Vec3::X).unwrap();
        assert!(vclose(a, Vec3::new(0.0, 0.0, z), 1e-14), "start at t={t}");
        assert!(
            vclose(b, Vec3::new(t.cos(), t.sin(), z), 1e-14),
            "end at t={t}"
        );
        let l = transform_line(m, seg);
        assert!(vclose(line_dir(l), Vec3::new(t.cos(), t.sin(), 0.0), 1e-14));
        assert!(vclose(
            line_point(l).unwrap(),
            Vec3::new(0.0, 0.0, z),
            1e-14
        ));
        // the conoid's equation z (x² + y²) = 2xy at the moved end
        assert!((b.z * (b.x * b.x + b.y * b.y) - 2.0 * b.x * b.y).abs() < 1e-14);
    }
}

/// Example 4: P = (0, −1/2, 0), v = dir(90°, 15°), m = P × v, A = Oz, Θ = 175° + 1ε: the
/// rotation by (175°, 0) followed by the translation (0, 1) equals the single screw motion Θ.
#[test]
fn example_4_rotation_then_translation_is_the_screw() {
    let deg = PI / 180.0;
    let p = Vec3::new(0.0, -0.5, 0.0);
    let v = Vec3::new(
        (90.0 * deg).sin() * (15.0 * deg).cos(),
        (90.0 * deg).sin() * (15.0 * deg).sin(),
        (90.0 * deg).cos(),
    );
    let l = screw(v, p.cross(v));
    let r = rotor(175.0 * deg, OZ).unwrap();
    let t = motor(Dual::new(0.0, 1.0), OZ).unwrap();
    let m = motor(Dual::new(175.0 * deg, 1.0), OZ).unwrap();
    let two_steps = transform_line(t, transform_line(r, l));
    let one_step = transform_line(m, l);
    assert!(dqclose(two_steps, one_step, 1e-15));
    assert!(dqclose(t * r, m, 1e-15) && dqclose(r * t, m, 1e-15));
    // and the expected line, by hand: direction at longitude 190°, through P turned by 175°
    // and lifted by 1
    let (s, c) = (175.0 * deg).sin_cos();
    let p2 = Vec3::new(-p.y * s, p.y * c, 1.0);
    let v2 = Vec3::new((190.0 * deg).cos(), (190.0 * deg).sin(), 0.0);
    let expect = line(p2, v2).unwrap();
    assert!(dqclose(one_step, expect, 1e-15), "{one_step} vs {expect}");
    // the screw parameters come back
    let (th, ax) = sc::screw_params(m).unwrap();
    assert!((th.a - 175.0 * deg).abs() < 1e-15 && (th.b - 1.0).abs() < 1e-15);
    assert!(dqclose(ax, OZ, 1e-15));
}
