//! Projection, surfaces and the projected primitives the rasteriser paints.

use super::pen::{Pen, Rgb};
use super::tex::Layout;
use crate::algebra::{Vec2, Vec3};

/// Orthographic or perspective projection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProjectionKind {
    Orthographic,
    Perspective,
}

/// Asymptote's `projection`: the camera position (absolute), the up direction and the
/// target looked at. `orthographic(c)` looks along `target - c`; `perspective(c)` puts the
/// eye at `c`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    pub kind: ProjectionKind,
    pub camera: Vec3,
    pub up: Vec3,
    pub target: Vec3,
}

impl Default for Projection {
    /// Asymptote's default `perspective(5, 4, 2)`.
    fn default() -> Self {
        Projection::perspective(Vec3::new(5.0, 4.0, 2.0))
    }
}

/// The camera frame: right, up, forward (unit), camera position and target distance.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame {
    pub right: Vec3,
    pub up: Vec3,
    pub forward: Vec3,
    pub eye: Vec3,
    pub dist: f64,
    pub perspective: bool,
}

impl Projection {
    pub fn orthographic(camera: Vec3) -> Self {
        Projection {
            kind: ProjectionKind::Orthographic,
            camera,
            up: Vec3::Z,
            target: Vec3::ZERO,
        }
    }
    pub fn perspective(camera: Vec3) -> Self {
        Projection {
            kind: ProjectionKind::Perspective,
            camera,
            up: Vec3::Z,
            target: Vec3::ZERO,
        }
    }
    pub fn with_up(mut self, up: Vec3) -> Self {
        self.up = up;
        self
    }
    pub fn with_target(mut self, target: Vec3) -> Self {
        self.target = target;
        self
    }

    pub(crate) fn frame(&self) -> Frame {
        let forward = (self.target - self.camera).try_unit().unwrap_or(-Vec3::Z);
        let right = [self.up, Vec3::Z, Vec3::Y, Vec3::X]
            .iter()
            .find_map(|&u| {
                let r = forward.cross(u);
                (r.norm() > 1e-9 * u.norm().max(1e-300))
                    .then(|| r.try_unit())
                    .flatten()
            })
            .unwrap_or(Vec3::X);
        let up = right.cross(forward);
        let dist = (self.target - self.camera).norm();
        Frame {
            right,
            up,
            forward,
            eye: self.camera,
            dist: if dist.is_finite() && dist > 0.0 {
                dist
            } else {
                1.0
            },
            perspective: self.kind == ProjectionKind::Perspective,
        }
    }
}

impl Frame {
    /// Projected position (user units: at the target's depth one unit is one unit) and view
    /// depth (larger is farther). `None` for non-finite input or points behind the eye.
    pub fn project(&self, p: Vec3) -> Option<(Vec2, f64)> {
        let q = p - self.eye;
        let z = q.dot(self.forward);
        let x = q.dot(self.right);
        let y = q.dot(self.up);
        let (x, y) = if self.perspective {
            if z.is_nan() || z <= 1e-6 * self.dist {
                return None;
            }
            (x * self.dist / z, y * self.dist / z)
        } else {
            (x, y)
        };
        (x.is_finite() && y.is_finite() && z.is_finite()).then_some((Vec2::new(x, y), z))
    }
    /// Direction towards the headlamp light, in world coordinates (Asymptote's currentlight
    /// direction (0.25, -0.25, 1) in viewport coordinates).
    pub fn light(&self) -> Vec3 {
        (self.right * 0.25 - self.up * 0.25 - self.forward)
            .try_unit()
            .unwrap_or(-self.forward)
    }
}

/// A sampled parametric surface: an (nu+1)×(nv+1) grid, `points[i * (nv + 1) + j]` being
/// the sample at u index i and v index j.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Surface {
    pub nu: usize,
    pub nv: usize,
    pub points: Vec<Vec3>,
    /// The colours of each face's corners (`s.colors(…)`, Asymptote's per-patch `colors`),
    /// face (i, j) at `i * nv + j`, corners (i, j), (i+1, j), (i+1, j+1), (i, j+1); empty
    /// for faces in the pen's colour. Shared as asy's surface is (a reference): colouring a
    /// surface colours it wherever it is held, but not where it was drawn already.
    pub colors: std::cell::RefCell<Vec<[Rgb; 4]>>,
}

impl Surface {
    /// Sample `f` on the (nu+1)×(nv+1) grid spanning the rectangle from `a` to `b`.
    pub fn from_fn<E>(
        mut f: impl FnMut(Vec2) -> Result<Vec3, E>,
        a: Vec2,
        b: Vec2,
        nu: usize,
        nv: usize,
    ) -> Result<Surface, E> {
        let nu = nu.max(1);
        let nv = nv.max(1);
        let mut points = Vec::with_capacity((nu + 1) * (nv + 1));
        for i in 0..=nu {
            let u = a.x + (b.x - a.x) * i as f64 / nu as f64;
            for j in 0..=nv {
                let v = a.y + (b.y - a.y) * j as f64 / nv as f64;
                points.push(f(Vec2::new(u, v))?);
            }
        }
        Ok(Surface {
            nu,
            nv,
            points,
            colors: Default::default(),
        })
    }
    /// The grid point (i, j), if present.
    pub fn at(&self, i: usize, j: usize) -> Option<Vec3> {
        if i > self.nu || j > self.nv {
            return None;
        }
        self.points.get(i * (self.nv + 1) + j).copied()
    }
}

/// RGBA colour with straight alpha.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rgba {
    pub c: Rgb,
    pub a: f64,
}

/// Stroke style for polylines.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct StrokeStyle {
    pub color: Rgba,
    pub width: f64,
    pub dash: Option<Vec<f64>>, // px
}

impl StrokeStyle {
    pub fn from_pen(p: &Pen) -> StrokeStyle {
        let w = p.line_width();
        StrokeStyle {
            color: Rgba {
                c: p.rgb(),
                a: p.alpha(),
            },
            width: w,
            dash: p
                .line_type()
                .pattern()
                .map(|pat| pat.iter().map(|d| d * w.max(0.25)).collect()),
        }
    }
}

/// A piece of a curve: the curve's number in the picture and the piece's place along it
/// (pieces `index` and `index + 1` meet end to start).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Piece {
    pub curve: usize,
    pub index: usize,
}

/// A primitive in projected user coordinates.
#[derive(Clone, Debug)]
pub(crate) enum Prim {
    Face {
        pts: Vec<Vec2>,
        fill: Rgba,
        /// Each point's depth along the view (larger is farther), for the PNG's depth
        /// buffer; empty for a 2-D primitive, which is not depth-tested.
        z: Vec<f64>,
    },
    Line {
        pts: Vec<Vec2>,
        style: StrokeStyle,
        /// Arc length (user units) at the first point, for continuing dash patterns.
        phase: f64,
        /// Which curve this is a piece of, and where along it, so that the pieces the depth
        /// order leaves together are stroked as one path.
        piece: Option<Piece>,
        /// Each point's depth, as a face's.
        z: Vec<f64>,
    },
    Dot {
        at: Vec2,
        radius: f64,
        color: Rgba,
        /// Its depth, as a face's (`None` in 2-D).
        z: Option<f64>,
    },
    Label {
        at: Vec2,
        align: Vec2,
        layout: Layout,
        color: Rgba,
    },
    /// `clip(g)` of a 2-D picture: what is painted before it is kept only inside the
    /// polygon (nonzero winding); it has no ink of its own (see `clip`).
    Clip { pts: Vec<Vec2> },
}

impl Prim {
    /// The primitive without depths (a 2-D one, drawn in order, not depth-tested).
    pub(crate) fn flat(mut self) -> Prim {
        match &mut self {
            Prim::Face { z, .. } | Prim::Line { z, .. } => z.clear(),
            Prim::Dot { z, .. } => *z = None,
            Prim::Label { .. } | Prim::Clip { .. } => {}
        }
        self
    }

    /// Points (user) with px padding: (point, pad_left, pad_right, pad_down, pad_up).
    pub fn extents(&self, out: &mut Vec<(Vec2, [f64; 4])>) {
        match self {
            Prim::Face { pts, .. } => out.extend(pts.iter().map(|&p| (p, [0.5; 4]))),
            Prim::Line { pts, style, .. } => {
                let h = style.width / 2.0 + 0.5;
                out.extend(pts.iter().map(|&p| (p, [h; 4])))
            }
            Prim::Dot { at, radius, .. } => out.push((*at, [radius + 0.5; 4])),
            // The bounds it cuts are cut by `Extents::add`.
            Prim::Clip { .. } => {}
            Prim::Label {
                at, align, layout, ..
            } => {
                let (x0, y0, x1, y1) = label_box(layout, *align, 0.0);
                out.push((
                    *at,
                    [(-x0).max(0.0), x1.max(0.0), (-y0).max(0.0), y1.max(0.0)],
                ));
            }
        }
    }
}

/// Label margin in units of the font size (Asymptote's labelmargin 0.3).
pub(crate) const LABEL_MARGIN: f64 = 0.3;

/// The label box relative to its anchor in px, y up: (x0, y0, x1, y1), and so the baseline
/// origin is (x0, y0 + descent). `size` is the font size; taken from the layout's glyphs.
pub(crate) fn label_box(layout: &Layout, align: Vec2, _unused: f64) -> (f64, f64, f64, f64) {
    let size = layout.glyphs.iter().map(|g| g.size).fold(0.0, f64::max);
    let w = layout.width;
    let h = layout.ascent + layout.descent;
    let a = if align.x.is_finite() && align.y.is_finite() {
        align
    } else {
        Vec2::ZERO
    };
    let m = a.x.abs().max(a.y.abs());
    let mut c = Vec2::ZERO;
    if m > 0.0 {
        let d = a / m;
        c = Vec2::new(d.x * w / 2.0, d.y * h / 2.0) + a * (LABEL_MARGIN * size);
    }
    (c.x - w / 2.0, c.y - h / 2.0, c.x + w / 2.0, c.y + h / 2.0)
}
