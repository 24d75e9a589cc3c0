//! The picture rules that depend on the whole scene: the view Asymptote renders when
//! `render` is set (the scene centred), and `keepAspect = false` (the drawing stretched to
//! the size asked for).

use super::scene::{Prim, Projection, ProjectionKind};
use super::{Item3, Picture};
use crate::algebra::{Vec2, Vec3};

impl Picture {
    /// The projection the picture is drawn with. With `render` set to a nonzero value (as
    /// the talk's scripts do), a perspective view is centred on the scene as Asymptote's
    /// renderer shows it (three.asy's `center`): the target moves to the centre of the
    /// scene's bounding box and the camera moves with it, keeping its offset from the target
    /// (so `perspective(5, 4, 2)` looks from the centre + (5, 4, 2)). This is the view of the
    /// authors' PDFs, rendered with `render = 10`. Otherwise, DQ's own rule: the projection
    /// as given.
    pub fn view(&self) -> Projection {
        let mut p = self.projection;
        let rendering = matches!(self.render, Some(r) if r != 0);
        if !rendering || p.kind != ProjectionKind::Perspective {
            return p;
        }
        let Some((lo, hi)) = scene_box(&self.items3) else {
            return p;
        };
        let centre = (lo + hi) * 0.5;
        let shift = centre - p.target;
        p.camera += shift;
        p.target = centre;
        p
    }

    /// With `keepAspect = false` and a `size`, the factor the y extent is stretched by so
    /// that the drawing's box has the aspect of the size asked for (pens, dots, labels and
    /// 2-D arrow heads keep theirs); `None` when nothing is stretched.
    pub(super) fn stretch_factor<'a>(&self, prims: impl Iterator<Item = &'a Prim>) -> Option<f64> {
        if self.flags.keep_aspect || self.unitsize.is_some() {
            return None;
        }
        let mut lo = Vec2::new(f64::INFINITY, f64::INFINITY);
        let mut hi = -lo;
        for p in prims {
            for q in prim_points(p) {
                lo = Vec2::new(lo.x.min(q.x), lo.y.min(q.y));
                hi = Vec2::new(hi.x.max(q.x), hi.y.max(q.y));
            }
        }
        let (w, h) = (hi.x - lo.x, hi.y - lo.y);
        if !(w > 0.0 && h > 0.0 && w.is_finite() && h.is_finite()) {
            return None;
        }
        Some((self.size.1 / self.size.0) * (w / h))
    }
}

/// Stretch the y extent of what is drawn by `k` (see [`Picture::stretch_factor`]).
pub(super) fn stretch<'a>(prims: impl Iterator<Item = &'a mut Prim>, k: f64) {
    for p in prims {
        scale_y(p, k);
    }
}

fn prim_points(p: &Prim) -> Vec<Vec2> {
    match p {
        Prim::Face { pts, .. } | Prim::Line { pts, .. } => pts.clone(),
        Prim::Dot { at, .. } | Prim::Label { at, .. } => vec![*at],
        Prim::Clip { .. } => Vec::new(),
    }
}

fn scale_y(p: &mut Prim, k: f64) {
    let s = |v: &mut Vec2| v.y *= k;
    match p {
        Prim::Face { pts, .. } | Prim::Line { pts, .. } | Prim::Clip { pts } => {
            pts.iter_mut().for_each(s)
        }
        Prim::Dot { at, .. } | Prim::Label { at, .. } => at.y *= k,
    }
}

/// The bounding box of what is drawn in 3-D: path nodes and control points, dots, label
/// anchors, surface points. `None` when nothing finite is drawn.
fn scene_box(items: &[Item3]) -> Option<(Vec3, Vec3)> {
    let mut lo = Vec3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let mut hi = -lo;
    let mut add = |p: Vec3| {
        if p.x.is_finite() && p.y.is_finite() && p.z.is_finite() {
            lo = Vec3::new(lo.x.min(p.x), lo.y.min(p.y), lo.z.min(p.z));
            hi = Vec3::new(hi.x.max(p.x), hi.y.max(p.y), hi.z.max(p.z));
        }
    };
    for it in items {
        match it {
            Item3::Path(p, _, _) => {
                p.nodes.iter().for_each(|&q| add(q));
                for c in p.to_cubics() {
                    add(c[1]);
                    add(c[2]);
                }
            }
            Item3::Dot(q, _) | Item3::Label(_, q, _, _) => add(*q),
            Item3::Surface(s, _, _, _) => s.points.iter().for_each(|&q| add(q)),
            Item3::Axis(t) => {
                add(t.point(t.range.0));
                add(t.point(t.range.1));
            }
        }
    }
    (lo.x <= hi.x).then_some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{ArrowSpec, Join, Path3, Pen};

    #[test]
    fn render_centres_the_default_view() {
        let mut pic = Picture::new();
        let g = Path3::from_nodes(vec![Vec3::ZERO, Vec3::new(0.0, 0.0, 3.0)], Join::Straight);
        pic.draw_path3(&g, &Pen::default(), ArrowSpec::NONE);
        // Without render the view is the projection as given.
        assert_eq!(pic.view(), pic.projection);
        pic.render = Some(10);
        let v = pic.view();
        // The target at the centre, the camera (5, 4, 2) moved with it.
        assert_eq!(v.target, Vec3::new(0.0, 0.0, 1.5));
        assert_eq!(v.camera, Vec3::new(5.0, 4.0, 3.5));
        // A box of other items: its centre.
        let g = Path3::from_nodes(
            vec![Vec3::new(-2.0, 4.0, 0.0), Vec3::new(0.0, 0.0, 10.0)],
            Join::Straight,
        );
        pic.draw_path3(&g, &Pen::default(), ArrowSpec::NONE);
        let v = pic.view();
        assert_eq!(v.target, Vec3::new(-1.0, 2.0, 5.0));
        assert_eq!(v.camera - v.target, Vec3::new(5.0, 4.0, 2.0));
        // render = 0 leaves it alone, as three.asy does.
        pic.render = Some(0);
        assert_eq!(pic.view(), pic.projection);
        // So does an orthographic projection (its picture would not change).
        pic.render = Some(10);
        pic.projection = Projection::orthographic(Vec3::new(1.0, 1.0, 1.0));
        assert_eq!(pic.view(), pic.projection);
    }
}
