//! Asymptote's `transform`: an affine map of the plane, `(x, y, xx, xy, yx, yy)` maps (a, b)
//! to (x + xx·a + xy·b, y + yx·a + yy·b). Built as plain.asy and asy's C++ build them (angles
//! in degrees turned to radians as `angle·π/180`, so `rotate(90)` has asy's 6.1e-17 terms).
//!
//! A script's `transform` value is held as the `transform3` that does the same in the plane
//! z = 0 and leaves z alone ([`Transform2::embedded`]); the checker keeps the two types apart.

use super::path::Path2;
use super::transform::Transform3;
use crate::algebra::{Vec2, Vec3};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform2 {
    pub x: f64,
    pub y: f64,
    pub xx: f64,
    pub xy: f64,
    pub yx: f64,
    pub yy: f64,
}

impl Transform2 {
    pub const IDENTITY: Transform2 = Transform2::linear(1.0, 0.0, 0.0, 1.0);

    const fn linear(xx: f64, xy: f64, yx: f64, yy: f64) -> Self {
        Transform2 {
            x: 0.0,
            y: 0.0,
            xx,
            xy,
            yx,
            yy,
        }
    }
    /// `shift(z)`.
    pub fn shift(z: Vec2) -> Self {
        Transform2 {
            x: z.x,
            y: z.y,
            ..Transform2::IDENTITY
        }
    }
    /// `scale(x, y)` (`scale(s)` is `scale(s, s)`; `xscale(s)`, `yscale(s)` one of them).
    pub fn scale(x: f64, y: f64) -> Self {
        Transform2::linear(x, 0.0, 0.0, y)
    }
    /// `slant(s)`: (a, b) ↦ (a + s·b, b).
    pub fn slant(s: f64) -> Self {
        Transform2::linear(1.0, s, 0.0, 1.0)
    }
    /// `rotate(angle, z)`: `angle` degrees counterclockwise about z.
    pub fn rotate(angle: f64, z: Vec2) -> Self {
        let t = angle * std::f64::consts::PI / 180.0;
        let (s, c) = t.sin_cos();
        // shift(z) * rotate(angle) * shift(-z), in that order (asy's rounding).
        let r = Transform2::linear(c, -s, s, c);
        Transform2::shift(z)
            .compose(&r)
            .compose(&Transform2::shift(-z))
    }
    /// `reflect(a, b)`: the mirror image in the line through a and b; `None` when a = b.
    pub fn reflect(a: Vec2, b: Vec2) -> Option<Self> {
        let d = b - a;
        let n = d.norm_squared();
        if n == 0.0 || !n.is_finite() {
            return None;
        }
        // I − 2uuᵀ for the unit normal u, written with d: (d.x² − d.y², 2 d.x d.y) / |d|².
        let (cc, ss) = ((d.x * d.x - d.y * d.y) / n, 2.0 * d.x * d.y / n);
        let m = Transform2::linear(cc, ss, ss, -cc);
        Some(
            Transform2::shift(a)
                .compose(&m)
                .compose(&Transform2::shift(-a)),
        )
    }
    /// `self * other`: `other` first, then `self`.
    pub fn compose(&self, o: &Transform2) -> Transform2 {
        let shift = self.apply(Vec2::new(o.x, o.y));
        Transform2 {
            x: shift.x,
            y: shift.y,
            xx: self.xx * o.xx + self.xy * o.yx,
            xy: self.xx * o.xy + self.xy * o.yy,
            yx: self.yx * o.xx + self.yy * o.yx,
            yy: self.yx * o.xy + self.yy * o.yy,
        }
    }
    /// `inverse(t)`; `None` for a singular map.
    pub fn inverse(&self) -> Option<Transform2> {
        let det = self.xx * self.yy - self.xy * self.yx;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let l = Transform2::linear(self.yy / det, -self.xy / det, -self.yx / det, self.xx / det);
        let s = l.apply(Vec2::new(self.x, self.y));
        Some(Transform2 {
            x: -s.x,
            y: -s.y,
            ..l
        })
    }
    /// `t * z`.
    pub fn apply(&self, p: Vec2) -> Vec2 {
        Vec2::new(
            self.x + self.xx * p.x + self.xy * p.y,
            self.y + self.yx * p.x + self.yy * p.y,
        )
    }
    /// `t * g`: every Bézier point of the path mapped, as [`Transform3::apply_path`].
    pub fn apply_path(&self, g: &Path2) -> Path2 {
        if g.segment_count() == 0 {
            return Path2 {
                nodes: g.nodes.iter().map(|&p| self.apply(p)).collect(),
                ..g.clone()
            };
        }
        let cubics: Vec<[Vec2; 4]> = g
            .to_cubics()
            .iter()
            .map(|c| c.map(|p| self.apply(p)))
            .collect();
        let mut out = Path2::from_cubics(&cubics, g.cyclic);
        out.joins.clone_from(&g.joins);
        out
    }
    /// The six numbers in Asymptote's order, as `write` shows them.
    pub fn numbers(&self) -> [f64; 6] {
        [self.x, self.y, self.xx, self.xy, self.yx, self.yy]
    }
    /// The `transform3` doing the same in the plane z = 0.
    pub fn embedded(&self) -> Transform3 {
        Transform3 {
            linear: [
                [self.xx, self.xy, 0.0],
                [self.yx, self.yy, 0.0],
                [0.0, 0.0, 1.0],
            ],
            shift: Vec3::new(self.x, self.y, 0.0),
        }
    }
    /// The plane part of an embedded transform.
    pub fn of_embedded(t: &Transform3) -> Transform2 {
        Transform2 {
            x: t.shift.x,
            y: t.shift.y,
            xx: t.linear[0][0],
            xy: t.linear[0][1],
            yx: t.linear[1][0],
            yy: t.linear[1][1],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn near(a: Vec2, b: Vec2) -> bool {
        (a - b).norm() < 1e-12
    }

    #[test]
    fn rotation_about_a_point_keeps_it_and_turns_the_rest() {
        let z = Vec2::new(1.0, 1.0);
        let r = Transform2::rotate(90.0, z);
        assert!(near(r.apply(z), z));
        assert!(near(r.apply(Vec2::new(2.0, 1.0)), Vec2::new(1.0, 2.0)));
        // asy's write(rotate(90, (1,1))): (2,-6.12323399573677e-17,6.1e-17,-1,1,6.1e-17).
        assert_eq!(r.x, 2.0);
        assert!((r.y + 6.12323399573677e-17).abs() < 1e-30);
    }

    #[test]
    fn reflection_is_an_involution_fixing_its_line() {
        let (a, b) = (Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0));
        let m = Transform2::reflect(a, b).unwrap();
        assert!(near(m.apply(Vec2::new(3.0, 5.0)), Vec2::new(-1.0, 5.0)));
        let twice = m.compose(&m);
        for (u, v) in twice.numbers().iter().zip(Transform2::IDENTITY.numbers()) {
            assert!((u - v).abs() < 1e-15);
        }
        assert!(Transform2::reflect(a, a).is_none());
    }

    #[test]
    fn inverse_undoes_and_composition_is_in_order() {
        let t = Transform2::shift(Vec2::new(1.0, 2.0)).compose(&Transform2::scale(2.0, 2.0));
        // Scale first, then shift: (1,1) ↦ (3,4).
        assert!(near(t.apply(Vec2::new(1.0, 1.0)), Vec2::new(3.0, 4.0)));
        let back = t.inverse().unwrap();
        assert_eq!(back.numbers(), [-0.5, -1.0, 0.5, -0.0, -0.0, 0.5]);
        assert!(near(back.apply(Vec2::new(3.0, 4.0)), Vec2::new(1.0, 1.0)));
        assert!(Transform2::scale(0.0, 1.0).inverse().is_none());
        let e = t.embedded();
        assert_eq!(Transform2::of_embedded(&e), t);
    }
}
