//! Geometry with dual quaternions: points, vectors, lines and planes, motors (screw motions)
//! Λ = cos(Θ/2) + sin(Θ/2)A, the sandwich formulas and 4×4 matrices.
//!
//! | object | dual quaternion | Cartesian |
//! |---|---|---|
//! | affine point | 1 + **p**ε | **p** |
//! | mass point | w + **p**ε | **p**/w |
//! | vector | **v**ε | **v** |
//! | line | **v** + **m**ε, (**v**, **m**) = 0 | through **v** × **m**/‖**v**‖², along **v** |
//! | plane | **n** + dε | **n**·**x** + d = 0 |

use super::quat::{fmt_matrix3, ROTATION_MATRIX_TOL};
use super::{err, fmt_real, scale, Dual, DualQuat, Quat, Result, Vec3};

/// The tolerance within which `motor`'s axis must be a unit line.
pub const AXIS_TOL: f64 = 1e-9;

/// The affine point P = 1 + **p**ε.
#[inline]
pub fn point(p: Vec3) -> DualQuat {
    DualQuat::new(Quat::IDENTITY, Quat::pure(p))
}

/// The mass point P = w + **p**ε (Cartesian **p**/w).
#[inline]
pub fn mass_point(w: f64, p: Vec3) -> DualQuat {
    DualQuat::new(Quat::scalar(w), Quat::pure(p))
}

/// The free vector V = **v**ε.
#[inline]
pub fn vector(v: Vec3) -> DualQuat {
    DualQuat::new(Quat::ZERO, Quat::pure(v))
}

/// The screw **v** + **m**ε (a line when (**v**, **m**) = 0).
#[inline]
pub fn screw(v: Vec3, m: Vec3) -> DualQuat {
    DualQuat::new(Quat::pure(v), Quat::pure(m))
}

/// The unit line through **p** along `dir`: **v** + (**p** × **v**)ε with **v** = unit(dir);
/// an error for a zero direction.
pub fn line(p: Vec3, dir: Vec3) -> Result<DualQuat> {
    let Some(v) = dir.try_unit() else {
        return err(format!("line with the zero direction {dir}"));
    };
    Ok(screw(v, p.cross(v)))
}

/// The plane Π = **n** + dε, i.e. **n**·**x** + d = 0 (not normalised).
#[inline]
pub fn plane(n: Vec3, d: f64) -> DualQuat {
    DualQuat::new(Quat::pure(n), Quat::scalar(d))
}

/// The plane through **p** with unit normal **n̂** = unit(**n**): **n̂** − (**n̂**, **p**)ε;
/// an error for a zero normal.
pub fn plane_through(p: Vec3, n: Vec3) -> Result<DualQuat> {
    let Some(u) = n.try_unit() else {
        return err(format!("plane_through with the zero normal {n}"));
    };
    Ok(plane(u, -u.dot(p)))
}

/// The Cartesian point of P = w + **p**ε: vec(q°)/q₀; an error for q₀ = 0.
pub fn to_point(p: DualQuat) -> Result<Vec3> {
    if p.q.w == 0.0 || !p.q.w.is_finite() {
        return err(format!(
            "topoint of a dual quaternion with zero weight ({p})"
        ));
    }
    Ok(p.qo.vector() / p.q.w)
}

/// The point of the line L = **v** + **m**ε nearest the origin, **v** × **m**/‖**v**‖²;
/// an error for **v** = 0.
pub fn line_point(l: DualQuat) -> Result<Vec3> {
    let v = l.q.vector();
    let n2 = v.norm_squared();
    if scale::safe(n2) {
        return Ok(v.cross(l.qo.vector()) / n2);
    }
    // ‖v‖² overflows or underflows: the same point from v/‖v‖.
    let n = v.norm();
    if n == 0.0 || !n.is_finite() {
        return err(format!("line_point of a line with zero direction ({l})"));
    }
    Ok((v / n).cross(l.qo.vector()) / n)
}

/// The direction **v** of the line **v** + **m**ε.
#[inline]
pub fn line_dir(l: DualQuat) -> Vec3 {
    l.q.vector()
}

/// The normal **n** of the plane **n** + dε.
#[inline]
pub fn plane_normal(p: DualQuat) -> Vec3 {
    p.q.vector()
}

/// The offset d of the plane **n** + dε.
#[inline]
pub fn plane_offset(p: DualQuat) -> f64 {
    p.qo.w
}

/// Checks that `axis` is a unit line within [`AXIS_TOL`] and returns it fully normalised.
fn unit_axis(fname: &str, axis: DualQuat) -> Result<DualQuat> {
    if !axis.is_finite() || !axis.is_line(AXIS_TOL) {
        return err(format!("{fname} about {axis}, which is not a unit line"));
    }
    let a = axis.screw_part().unit()?;
    // unit() keeps it pure; re-project the moment onto the plane ⊥ v exactly.
    let v = a.q.vector();
    let m = a.qo.vector();
    Ok(screw(v, m - v * v.dot(m)))
}

/// The motor (screw motion) Λ = cos(Θ/2) + sin(Θ/2)A, turning by θ about the unit line A
/// and sliding by θ° along it (Θ = θ + θ°ε, dual cos and sin). Expanded:
/// cos(θ/2) + sin(θ/2)(**a** + **a**°ε) + (cos(θ/2)**a** − sin(θ/2))(θ°/2)ε.
/// An error if A is not a unit line within 1e-9.
pub fn motor(theta: Dual, axis: DualQuat) -> Result<DualQuat> {
    let a = unit_axis("motor", axis)?;
    let (s, c) = (theta * 0.5).sin_cos();
    Ok(s * a + c)
}

/// The pure rotation by θ about the unit line A: motor(θ + 0ε, A).
pub fn rotor(theta: f64, axis: DualQuat) -> Result<DualQuat> {
    motor(Dual::real(theta), axis)
}

/// The pure translation by d along **a**: 1 + (d/2) unit(**a**) ε; an error for **a** = 0.
pub fn translator(d: f64, a: Vec3) -> Result<DualQuat> {
    let Some(u) = a.try_unit() else {
        return err(format!("translator along the zero vector {a}"));
    };
    Ok(DualQuat::new(Quat::IDENTITY, Quat::pure(u * (0.5 * d))))
}

/// The moved point P′ = ΛPΛ†.
#[inline]
pub fn transform_point(m: DualQuat, p: DualQuat) -> DualQuat {
    m * p * m.dagger()
}

/// The moved vector V′ = ΛVΛ† (turned, not translated).
#[inline]
pub fn transform_vector(m: DualQuat, v: DualQuat) -> DualQuat {
    m * v * m.dagger()
}

/// The moved line L′ = ΛLΛ*.
#[inline]
pub fn transform_line(m: DualQuat, l: DualQuat) -> DualQuat {
    m * l * m.conj()
}

/// The moved plane Π′ = ΛΠΛ†.
#[inline]
pub fn transform_plane(m: DualQuat, pl: DualQuat) -> DualQuat {
    m * pl * m.dagger()
}

/// The moved Cartesian point, to_point(Λ(1 + **p**ε)Λ†), expanded: with Λ = λ + λ°ε,
/// λ = w + **v**, λ° = w° + **v**°, n = |λ|²,
/// **p**′ = **p** + (2/n)(w **v** × **p** + **v** × (**v** × **p**)) + **t**/n,
/// **t** = 2 vec(λ°λ*) = 2(w**v**° − w°**v** + **v** × **v**°) (≈ 40 flops).
/// For a non-unit Λ this is still exactly the sandwich's Cartesian point; an error for λ = 0.
#[inline]
pub fn transform(m: DualQuat, p: Vec3) -> Result<Vec3> {
    let n2 = m.q.norm_squared();
    if !scale::safe(n2) {
        return transform_rescaled(m, p);
    }
    let s = 2.0 / n2;
    let (w, wo) = (m.q.w, m.qo.w);
    let v = Vec3::new(m.q.x, m.q.y, m.q.z);
    let vo = Vec3::new(m.qo.x, m.qo.y, m.qo.z);
    let c = v.cross(p) * s;
    let t = (vo * w - v * wo + v.cross(vo)) * s;
    Ok(p + c * w + v.cross(c) + t)
}

/// [`transform`] for a motor already known to be unit (|λ| = 1, (λ, λ°) = 0), without the
/// division by |λ|²: **p**′ = **p** + 2w **v** × **p** + 2**v** × (**v** × **p**) + **t**,
/// **t** = 2(w**v**° − w°**v** + **v** × **v**°). Infallible; for a non-unit Λ the result is
/// not a rigid motion of **p** (use [`transform`]).
#[inline]
pub fn transform_unit(m: DualQuat, p: Vec3) -> Vec3 {
    let (w, wo) = (m.q.w, m.qo.w);
    let v = Vec3::new(m.q.x, m.q.y, m.q.z);
    let vo = Vec3::new(m.qo.x, m.qo.y, m.qo.z);
    let c = v.cross(p) * 2.0;
    let t = (vo * w - v * wo + v.cross(vo)) * 2.0;
    p + c * w + v.cross(c) + t
}

/// [`transform`] where |λ|² overflows or underflows: the point is the same for Λ/|λ|
/// (a real factor cancels in the sandwich), whose |λ| is 1. An error for λ = 0.
#[cold]
#[inline(never)]
fn transform_rescaled(m: DualQuat, p: Vec3) -> Result<Vec3> {
    let n = m.q.norm();
    if n == 0.0 || !n.is_finite() || !m.is_finite() {
        return Err(transform_error(m));
    }
    transform(m / n, p)
}

/// The error of `transform`, kept out of line so that the fast path stays small.
#[cold]
#[inline(never)]
fn transform_error(m: DualQuat) -> super::AlgebraError {
    super::AlgebraError::new(format!(
        "transform by a dual quaternion with zero principal part ({m})"
    ))
}

/// The Rodrigues–Hamilton form of ΛLΛ* for Λ = motor(Θ, A):
/// L′ = L + 2Λ₀(**Λ** × L) + 2**Λ** × (**Λ** × L), Λ₀ = cos(Θ/2), **Λ** = sin(Θ/2)A.
/// An error if A is not a unit line or L is not pure.
pub fn rodrigues_hamilton(theta: Dual, axis: DualQuat, l: DualQuat) -> Result<DualQuat> {
    let a = unit_axis("rodrigues_hamilton", axis)?;
    let (s, c) = (theta * 0.5).sin_cos();
    let lv = s * a;
    let x = DualQuat::cross(lv, l)?;
    let y = DualQuat::cross_vectors(lv, x);
    Ok(l + x * (c * 2.0) + y * 2.0)
}

/// The 4×4 matrix [R **t**; 0 1] of Λ = λ + λ°ε: R the rotation matrix of λ and
/// **t** = vec(2λ°λ*) (both divided by |λ|² for a non-unit λ, so that M**p** = transform(Λ, **p**)).
/// λ = 0 gives [0 0; 0 1].
pub fn to_matrix4(m: DualQuat) -> [[f64; 4]; 4] {
    let n2 = m.q.norm_squared();
    if !scale::safe(n2) {
        let n = m.q.norm();
        if n > 0.0 && n.is_finite() {
            // |λ|² overflows or underflows: the same matrix from Λ/|λ|.
            return to_matrix4(m / n);
        }
    }
    let r = m.q.to_matrix();
    let t = if n2 == 0.0 {
        Vec3::ZERO
    } else {
        (m.qo * m.q.conj()).vector() * (2.0 / n2)
    };
    [
        [r[0][0], r[0][1], r[0][2], t.x],
        [r[1][0], r[1][1], r[1][2], t.y],
        [r[2][0], r[2][1], r[2][2], t.z],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// The unit motor of a rigid 4×4 matrix M = [R **t**; 0 1]: λ = quaternion of R (Shepperd,
/// w ≥ 0), λ° = ½ **t** λ. An error unless M is finite, its last row is (0, 0, 0, 1) and R
/// is a rotation, within 1e-6.
pub fn from_matrix4(m: [[f64; 4]; 4]) -> Result<DualQuat> {
    let finite = m.iter().flatten().all(|x| x.is_finite());
    let last = [0.0, 0.0, 0.0, 1.0];
    let rigid_row = (0..4).all(|j| (m[3][j] - last[j]).abs() <= ROTATION_MATRIX_TOL);
    let r = [
        [m[0][0], m[0][1], m[0][2]],
        [m[1][0], m[1][1], m[1][2]],
        [m[2][0], m[2][1], m[2][2]],
    ];
    if !finite || !rigid_row {
        return err(format!(
            "dualquat from a matrix that is not rigid (rotation {}, last row {})",
            fmt_matrix3(&r),
            Vec3::new(m[3][0], m[3][1], m[3][2]).to_string() + "," + &fmt_real(m[3][3])
        ));
    }
    let q = Quat::from_matrix(r).map_err(|e| {
        super::AlgebraError::new(format!("dualquat from a matrix that is not rigid: {e}"))
    })?;
    let t = Quat::pure(Vec3::new(m[0][3], m[1][3], m[2][3]));
    Ok(DualQuat::new(q, t * q * 0.5))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::dualquat::tests::dqclose;
    use crate::algebra::quat::tests::{arb_axis, arb_vec, vclose};
    use nalgebra as na;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    const OZ: DualQuat = DualQuat::new(Quat::K, Quat::ZERO);

    /// A random motor: a random unit line (through a random point along a random direction),
    /// a turn in (−2π, 2π) and a slide in (−5, 5).
    pub fn arb_motor() -> impl Strategy<Value = (DualQuat, Dual, DualQuat)> {
        (arb_vec(), arb_axis(), -6.2..6.2f64, -5.0..5.0f64).prop_map(|(p, d, th, sl)| {
            let a = line(p, d).unwrap();
            let th = Dual::new(th, sl);
            (motor(th, a).unwrap(), th, a)
        })
    }

    #[test]
    fn constructors_and_back() {
        let p = Vec3::new(1.0, -2.0, 3.0);
        assert_eq!(
            point(p),
            DualQuat::new(Quat::IDENTITY, Quat::new(0.0, 1.0, -2.0, 3.0))
        );
        assert_eq!(to_point(point(p)).unwrap(), p);
        assert_eq!(to_point(mass_point(2.0, p)).unwrap(), p / 2.0);
        assert!(to_point(vector(p)).is_err());
        let l = line(Vec3::new(0.0, 0.0, 1.0), Vec3::new(0.0, 3.0, 0.0)).unwrap();
        assert_eq!(l, screw(Vec3::Y, Vec3::new(-1.0, 0.0, 0.0)));
        assert!(l.is_line(1e-15));
        assert_eq!(line_point(l).unwrap(), Vec3::Z);
        assert_eq!(line_dir(l), Vec3::Y);
        assert!(line(p, Vec3::ZERO).is_err());
        assert!(line_point(vector(p)).is_err());
        let pl = plane_through(Vec3::new(0.0, 0.0, 2.0), Vec3::new(0.0, 0.0, 5.0)).unwrap();
        assert_eq!(pl, plane(Vec3::Z, -2.0));
        assert!(pl.is_plane(1e-15));
        assert_eq!(plane_normal(pl), Vec3::Z);
        assert_eq!(plane_offset(pl), -2.0);
        assert!(plane_through(p, Vec3::ZERO).is_err());
        assert!(translator(1.0, Vec3::ZERO).is_err());
    }

    #[test]
    fn motor_formula_expanded() {
        // Λ = cos(θ/2) + sin(θ/2)(a + a°ε) + (cos(θ/2) a − sin(θ/2))(θ°/2) ε
        let a = line(Vec3::new(1.0, 2.0, -1.0), Vec3::new(0.5, -1.0, 2.0)).unwrap();
        let (av, ao) = (a.q.vector(), a.qo.vector());
        let (th, sl) = (1.3, 0.7);
        let m = motor(Dual::new(th, sl), a).unwrap();
        let (s, c) = (th / 2.0).sin_cos();
        let expect = DualQuat::new(
            Quat::from_parts(c, av * s),
            Quat::from_parts(-s * sl / 2.0, ao * s + av * (c * sl / 2.0)),
        );
        assert!(dqclose(m, expect, 1e-15));
        assert!(m.is_unit(1e-15));
        // θ° = 0: rotation; θ = 0: translation 1 + (θ°/2)aε; Λ = RT = TR
        let r = rotor(th, a).unwrap();
        let t = motor(Dual::new(0.0, sl), a).unwrap();
        assert!(dqclose(t, translator(sl, av).unwrap(), 1e-15));
        assert!(dqclose(r * t, m, 1e-15));
        assert!(dqclose(t * r, m, 1e-15));
        // not a unit line
        assert!(motor(Dual::ONE, screw(Vec3::new(0.0, 0.0, 2.0), Vec3::ZERO)).is_err());
        assert!(motor(Dual::ONE, screw(Vec3::Z, Vec3::Z)).is_err());
        assert!(motor(Dual::ONE, point(Vec3::Z)).is_err());
        // within 1e-9 is accepted and normalised
        let near = screw(Vec3::new(0.0, 0.0, 1.0 + 1e-10), Vec3::new(1.0, 0.0, 1e-10));
        assert!(motor(Dual::ONE, near).unwrap().is_unit(1e-15));
    }

    #[test]
    fn rotation_of_a_point_about_an_offset_axis() {
        // P′ = 1 + (cos θ p + sin θ a × p + (1 − cos θ)(a, p)a + sin θ a° + (1 − cos θ)a × a°)ε
        let a = line(Vec3::new(2.0, -1.0, 0.5), Vec3::new(1.0, 1.0, 1.0)).unwrap();
        let (av, ao) = (a.q.vector(), a.qo.vector());
        let th: f64 = 2.1;
        let p = Vec3::new(0.3, 4.0, -2.0);
        let (s, c) = th.sin_cos();
        let expect = p * c
            + av.cross(p) * s
            + av * ((1.0 - c) * av.dot(p))
            + ao * s
            + av.cross(ao) * (1.0 - c);
        let r = rotor(th, a).unwrap();
        let moved = transform_point(r, point(p));
        assert!(dqclose(moved, point(expect), 1e-14));
        // a vector turns the same way without the a° terms
        let ve = p * c + av.cross(p) * s + av * ((1.0 - c) * av.dot(p));
        assert!(dqclose(transform_vector(r, vector(p)), vector(ve), 1e-14));
        // and a translation does not move it
        let t = translator(3.0, Vec3::new(1.0, 2.0, 3.0)).unwrap();
        assert!(dqclose(transform_vector(t, vector(p)), vector(p), 1e-15));
    }

    #[test]
    fn translation_formulas_with_the_slide_sign_corrected() {
        let a = Vec3::new(2.0, -1.0, 2.0) / 3.0;
        let d = 1.7;
        let t = translator(d, a).unwrap();
        let p = Vec3::new(1.0, 2.0, 3.0);
        // TPT† = 1 + (p + θ°a)ε
        assert!(dqclose(
            transform_point(t, point(p)),
            point(p + a * d),
            1e-15
        ));
        // TLT* = v + (m + θ°a × v)ε
        let l = line(Vec3::new(0.0, 1.0, -1.0), Vec3::new(1.0, 0.0, 1.0)).unwrap();
        let (v, m) = (l.q.vector(), l.qo.vector());
        assert!(dqclose(
            transform_line(t, l),
            screw(v, m + a.cross(v) * d),
            1e-15
        ));
        // TΠT† = n + (d − θ°(a, n))ε (the slide prints +)
        let n = Vec3::new(0.0, 0.6, 0.8);
        assert!(dqclose(
            transform_plane(t, plane(n, 0.5)),
            plane(n, 0.5 - d * a.dot(n)),
            1e-15
        ));
        // the plane z = 0 moved up by 1 is z − 1 = 0
        let up = translator(1.0, Vec3::Z).unwrap();
        let moved = transform_plane(up, plane(Vec3::Z, 0.0));
        assert!(dqclose(moved, plane(Vec3::Z, -1.0), 1e-15));
    }

    #[test]
    fn rotation_of_a_plane() {
        // RΠR† = cos θ n + sin θ a × n + (1 − cos θ)(n, a)a
        //        + (d − sin θ(a°, n) − (1 − cos θ)(a, n, a°))ε
        let a = line(Vec3::new(1.0, 0.0, 2.0), Vec3::new(-1.0, 2.0, 0.5)).unwrap();
        let (av, ao) = (a.q.vector(), a.qo.vector());
        let n = Vec3::new(1.0, 2.0, 2.0) / 3.0;
        let d = -0.4;
        let th: f64 = 0.9;
        let (s, c) = th.sin_cos();
        let ne = n * c + av.cross(n) * s + av * ((1.0 - c) * n.dot(av));
        let de = d - s * ao.dot(n) - (1.0 - c) * av.dot(n.cross(ao));
        let r = rotor(th, a).unwrap();
        assert!(dqclose(
            transform_plane(r, plane(n, d)),
            plane(ne, de),
            1e-14
        ));
    }

    #[test]
    fn matrix_translation_from_the_axis() {
        // t = θ°a + sin θ a° + (1 − cos θ) a × a°
        let a = line(Vec3::new(1.0, -2.0, 0.5), Vec3::new(0.0, 1.0, 1.0)).unwrap();
        let (av, ao) = (a.q.vector(), a.qo.vector());
        let (th, sl) = (2.5, -1.5);
        let m4 = to_matrix4(motor(Dual::new(th, sl), a).unwrap());
        let t = av * sl + ao * th.sin() + av.cross(ao) * (1.0 - th.cos());
        assert!(vclose(Vec3::new(m4[0][3], m4[1][3], m4[2][3]), t, 1e-14));
        assert_eq!(m4[3], [0.0, 0.0, 0.0, 1.0]);
        assert!(from_matrix4([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0, 1.0]
        ])
        .is_err());
        assert!(from_matrix4([
            [2.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0]
        ])
        .is_err());
        assert!(from_matrix4([
            [f64::INFINITY, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0]
        ])
        .is_err());
    }

    #[test]
    fn exactly_pi_and_tiny_turns() {
        let m = rotor(PI, OZ).unwrap();
        assert!(vclose(
            transform(m, Vec3::new(1.0, 2.0, 3.0)).unwrap(),
            Vec3::new(-1.0, -2.0, 3.0),
            1e-15
        ));
        let m = rotor(1e-9, OZ).unwrap();
        let p = transform(m, Vec3::X).unwrap();
        assert!((p.y - 1e-9).abs() < 1e-22 && (p.x - 1.0).abs() < 1e-16);
        let m = rotor(FRAC_PI_2, line(Vec3::X, Vec3::Z).unwrap()).unwrap();
        assert!(vclose(
            transform(m, Vec3::ZERO).unwrap(),
            Vec3::new(1.0, -1.0, 0.0),
            1e-15
        ));
        assert!(transform(DualQuat::EPS, Vec3::X).is_err());
    }

    #[test]
    fn rodrigues_hamilton_errors() {
        assert!(rodrigues_hamilton(Dual::ONE, OZ, point(Vec3::X)).is_err());
        assert!(rodrigues_hamilton(Dual::ONE, point(Vec3::X), OZ).is_err());
    }

    proptest! {
        #[test]
        fn motors_preserve_distances_and_angles(
            (m, _, _) in arb_motor(), p in arb_vec(), q in arb_vec(), r in arb_vec()
        ) {
            let (p2, q2, r2) = (transform(m, p).unwrap(), transform(m, q).unwrap(), transform(m, r).unwrap());
            prop_assert!(((p2 - q2).norm() - (p - q).norm()).abs() < 1e-11);
            prop_assert!(((p2 - r2).dot(q2 - r2) - (p - r).dot(q - r)).abs() < 1e-10);
            // orientation is kept (no reflection): the triple product with a fourth point
            let o2 = transform(m, Vec3::ZERO).unwrap();
            let vol = (p - r).cross(q - r).dot(-r);
            let vol2 = (p2 - r2).cross(q2 - r2).dot(o2 - r2);
            prop_assert!((vol - vol2).abs() < 1e-9 * (1.0 + vol.abs()));
        }

        #[test]
        fn transform_equals_the_sandwich(
            (m, _, _) in arb_motor(), p in arb_vec(), scale in 0.5..2.0f64,
            d in (-0.01..0.01f64, -0.01..0.01f64)
        ) {
            let fast = transform(m, p).unwrap();
            let slow = to_point(transform_point(m, point(p))).unwrap();
            prop_assert!(vclose(fast, slow, 1e-12));
            prop_assert!(vclose(transform_unit(m, p), slow, 1e-12));
            // also for a non-unit Λ (scaled, or with a non-orthogonal dual part)
            let mm = DualQuat::new(m.q * scale, m.qo * scale + m.q * d.0 + Quat::I * d.1);
            let fast = transform(mm, p).unwrap();
            let slow = to_point(transform_point(mm, point(p))).unwrap();
            prop_assert!(vclose(fast, slow, 1e-12));
            let m4 = to_matrix4(mm);
            let mp = Vec3::new(
                m4[0][0] * p.x + m4[0][1] * p.y + m4[0][2] * p.z + m4[0][3],
                m4[1][0] * p.x + m4[1][1] * p.y + m4[1][2] * p.z + m4[1][3],
                m4[2][0] * p.x + m4[2][1] * p.y + m4[2][2] * p.z + m4[2][3]);
            prop_assert!(vclose(mp, fast, 1e-12));
        }

        #[test]
        fn moved_lines_and_planes_contain_moved_points(
            (m, _, _) in arb_motor(), p in arb_vec(), d in arb_axis(), s in -3.0..3.0f64, n in arb_axis()
        ) {
            let l = line(p, d).unwrap();
            let l2 = transform_line(m, l);
            prop_assert!(l2.is_line(1e-12));
            for x in [p, p + d * s] {
                let x2 = transform(m, x).unwrap();
                // x2 on l2: x2 × v = m
                let res = x2.cross(l2.q.vector()) - l2.qo.vector();
                prop_assert!(res.norm() < 1e-10 * (1.0 + x2.norm()));
            }
            let pl = plane_through(p, n).unwrap();
            let pl2 = transform_plane(m, pl);
            prop_assert!(pl2.is_plane(1e-12));
            let u = n.cross(d);
            prop_assume!(u.norm() > 1e-3);
            for x in [p, p + u * s] {
                let x2 = transform(m, x).unwrap();
                let res = plane_normal(pl2).dot(x2) + plane_offset(pl2);
                prop_assert!(res.abs() < 1e-10 * (1.0 + x2.norm()));
            }
        }

        #[test]
        fn rodrigues_hamilton_equals_the_line_sandwich(
            (m, th, a) in arb_motor(), p in arb_vec(), d in arb_axis()
        ) {
            let l = line(p, d).unwrap();
            let rh = rodrigues_hamilton(th, a, l).unwrap();
            prop_assert!(dqclose(rh, transform_line(m, l), 1e-11));
        }

        #[test]
        fn matrix4_round_trip((m, _, _) in arb_motor(), scale in 0.5..2.0f64) {
            let back = from_matrix4(to_matrix4(m * scale)).unwrap();
            prop_assert!(dqclose(back, m, 1e-11) || dqclose(back, -m, 1e-11));
            prop_assert!(back.q.w >= 0.0 && back.is_unit(1e-12));
        }

        #[test]
        fn point_transform_agrees_with_nalgebra((m, _, _) in arb_motor(), p in arb_vec()) {
            let m4 = to_matrix4(m);
            let rot = na::UnitQuaternion::from_quaternion(na::Quaternion::new(m.q.w, m.q.x, m.q.y, m.q.z));
            let iso = na::Isometry3::from_parts(
                na::Translation3::new(m4[0][3], m4[1][3], m4[2][3]), rot);
            let np = iso.transform_point(&na::Point3::new(p.x, p.y, p.z));
            let ours = transform(m, p).unwrap();
            prop_assert!(vclose(ours, Vec3::new(np.x, np.y, np.z), 1e-12));
            let udq = na::UnitDualQuaternion::new_unchecked(na::DualQuaternion::from_real_and_dual(
                na::Quaternion::new(m.q.w, m.q.x, m.q.y, m.q.z),
                na::Quaternion::new(m.qo.w, m.qo.x, m.qo.y, m.qo.z)));
            let np2 = udq.transform_point(&na::Point3::new(p.x, p.y, p.z));
            prop_assert!(vclose(ours, Vec3::new(np2.x, np2.y, np2.z), 1e-12));
        }
    }
}
