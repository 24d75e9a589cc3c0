//! Geometry in screen space: x and y as projected, and the depth `w` made affine (see
//! [`DepthMap`]), so that depths interpolate linearly across a face's projection. What is
//! nearer has the smaller `w`.

use crate::algebra::{Vec2, Vec3};
use crate::guard::{Guard, Stop};

/// The depth made affine: `w = z` for an orthographic view; `w = d - d²/z` for a
/// perspective one (eye at distance `d` from the target). The second is a projective
/// function of the camera coordinates, so planes stay planes and depth is linear across a
/// projected face. Near the target it changes as z does (dw/dz = d²/z²), so tolerances in world
/// units hold there; towards the eye w runs to -∞.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DepthMap {
    pub perspective: bool,
    pub dist: f64,
}

impl DepthMap {
    pub(crate) fn w(&self, z: f64) -> f64 {
        if self.perspective {
            self.dist - self.dist * self.dist / z
        } else {
            z
        }
    }
    pub(crate) fn z(&self, w: f64) -> f64 {
        if self.perspective {
            self.dist * self.dist / (self.dist - w)
        } else {
            w
        }
    }
    pub(crate) fn screen(&self, p: Vec2, z: f64) -> Vec3 {
        Vec3::new(p.x, p.y, self.w(z))
    }
}

/// The barycentric weights of (x, y) in a triangle's projection; `None` for a triangle seen
/// edge on.
pub(crate) fn barycentric(t: &[Vec3; 3], x: f64, y: f64) -> Option<[f64; 3]> {
    let (a, b, c) = (t[0], t[1], t[2]);
    let area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if area.is_nan() || area.abs() <= 1e-300 {
        return None;
    }
    let wa = ((b.x - x) * (c.y - y) - (b.y - y) * (c.x - x)) / area;
    let wb = ((c.x - x) * (a.y - y) - (c.y - y) * (a.x - x)) / area;
    Some([wa, wb, 1.0 - wa - wb])
}

/// The depth at (x, y) of the plane through a triangle.
#[cfg(test)]
pub(crate) fn plane_depth(t: &[Vec3; 3], x: f64, y: f64) -> Option<f64> {
    let w = barycentric(t, x, y)?;
    Some(w[0] * t[0].z + w[1] * t[1].z + w[2] * t[2].z)
}

/// The depth at (x, y) of a triangle, if the point is on it (its edges included).
pub(crate) fn tri_depth(t: &[Vec3; 3], x: f64, y: f64) -> Option<f64> {
    let w = barycentric(t, x, y)?;
    const EDGE: f64 = -1e-9;
    w.iter()
        .all(|&v| v >= EDGE)
        .then(|| w[0] * t[0].z + w[1] * t[1].z + w[2] * t[2].z)
}

/// The part of the segment from `a` to `b` that lies on the triangle's projection, as the
/// parameters (lo, hi) of its ends, and the segment's depth less the triangle's at both: `None`
/// if no part does. The barycentric weights are affine along the segment, so clipping by the
/// three (weight ≥ 0) finds the part; the depth difference is linear along it.
pub(crate) fn clip_to_triangle(t: &[Vec3; 3], a: Vec3, b: Vec3) -> Option<Clipped> {
    let (wa, wb) = (barycentric(t, a.x, a.y)?, barycentric(t, b.x, b.y)?);
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for k in 0..3 {
        let (u, v) = (wa[k], wb[k]);
        if u < 0.0 && v < 0.0 {
            return None;
        }
        if u < 0.0 {
            lo = lo.max(u / (u - v));
        } else if v < 0.0 {
            hi = hi.min(u / (u - v));
        }
    }
    if lo.is_nan() || hi.is_nan() || lo > hi {
        return None;
    }
    let depth = |w: [f64; 3]| w[0] * t[0].z + w[1] * t[1].z + w[2] * t[2].z;
    let (g0, g1) = (a.z - depth(wa), b.z - depth(wb));
    (g0.is_finite() && g1.is_finite()).then_some(Clipped { lo, hi, g0, g1 })
}

/// A segment clipped to a triangle (see [`clip_to_triangle`]): the parameters of the part on
/// it, and the depth differences at the segment's ends (linear between).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Clipped {
    pub lo: f64,
    pub hi: f64,
    pub g0: f64,
    pub g1: f64,
}

impl Clipped {
    /// The depth difference at parameter `u`.
    pub(crate) fn gap(&self, u: f64) -> f64 {
        self.g0 + (self.g1 - self.g0) * u
    }
    /// Its least and greatest over the part.
    pub(crate) fn range(&self) -> (f64, f64) {
        let (x, y) = (self.gap(self.lo), self.gap(self.hi));
        (x.min(y), x.max(y))
    }
    /// Where on the part the difference exceeds `level` (an interval, the difference being
    /// linear), if anywhere.
    pub(crate) fn above(&self, level: f64) -> Option<(f64, f64)> {
        let (lo, hi) = (self.lo, self.hi);
        let (x, y) = (self.gap(lo) - level, self.gap(hi) - level);
        match (x > 0.0, y > 0.0) {
            (true, true) => Some((lo, hi)),
            (false, false) => None,
            // The crossing, between lo and hi.
            (true, false) => Some((lo, lo + (hi - lo) * x / (x - y))),
            (false, true) => Some((lo + (hi - lo) * x / (x - y), hi)),
        }
    }
}

/// Over the part of the segment from `a` to `b` that lies on the triangle's projection, the
/// least and greatest of (the segment's depth − the triangle's): `None` if no part does.
pub(crate) fn gap_range(t: &[Vec3; 3], a: Vec3, b: Vec3) -> Option<(f64, f64)> {
    clip_to_triangle(t, a, b).map(|c| c.range())
}

/// The triangles of a face's fan from its first point.
pub(crate) fn fan(face: &[Vec3]) -> impl Iterator<Item = [Vec3; 3]> + '_ {
    (1..face.len().saturating_sub(1)).map(move |i| [face[0], face[i], face[i + 1]])
}

/// Something in screen space: a face, a segment or a point.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Shape<'a> {
    Face(&'a [Vec3]),
    Segment(Vec3, Vec3),
    Point(Vec3),
}

/// Whether part of `x` lies behind `y` (by more than `tol`) where their projections
/// overlap. For two faces the depth difference is linear over each overlap of two of their
/// triangles, a convex polygon whose corners lie on an edge of one inside the other: the
/// edges of each, clipped to the other, find the extremes.
pub(crate) fn behind(x: Shape, y: Shape, tol: f64) -> bool {
    match (x, y) {
        (Shape::Face(xf), Shape::Face(yf)) => fan(xf).any(|tx| {
            fan(yf).any(|ty| {
                let x_edges = (0..3).any(|e| {
                    gap_range(&ty, tx[e], tx[(e + 1) % 3]).is_some_and(|(_, hi)| hi > tol)
                });
                x_edges
                    || (0..3).any(|e| {
                        gap_range(&tx, ty[e], ty[(e + 1) % 3]).is_some_and(|(lo, _)| lo < -tol)
                    })
            })
        }),
        (Shape::Segment(a, b), Shape::Face(yf)) => {
            fan(yf).any(|t| gap_range(&t, a, b).is_some_and(|(_, hi)| hi > tol))
        }
        (Shape::Point(p), Shape::Face(yf)) => {
            fan(yf).any(|t| tri_depth(&t, p.x, p.y).is_some_and(|w| p.z > w + tol))
        }
        (Shape::Face(xf), Shape::Segment(a, b)) => {
            fan(xf).any(|t| gap_range(&t, a, b).is_some_and(|(lo, _)| lo < -tol))
        }
        (Shape::Face(xf), Shape::Point(p)) => {
            fan(xf).any(|t| tri_depth(&t, p.x, p.y).is_some_and(|w| p.z < w - tol))
        }
        // Curves and dots do not hide one another.
        _ => false,
    }
}

/// Whether two boxes (x0, y0, x1, y1) meet.
pub(crate) fn meets(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
}

/// The box (x0, y0, x1, y1) round points' projections.
pub(crate) fn bounds(pts: impl IntoIterator<Item = Vec3>) -> [f64; 4] {
    pts.into_iter().fold(
        [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ],
        |b, p| [b[0].min(p.x), b[1].min(p.y), b[2].max(p.x), b[3].max(p.y)],
    )
}

/// Boxes filed under the cells of a uniform grid, each under the few cells it meets.
pub(crate) struct Grid {
    origin: (f64, f64),
    cell: f64,
    nx: usize,
    ny: usize,
    cells: Vec<Vec<u32>>,
    /// Boxes too large (or not finite) to file: met by every query.
    everywhere: Vec<u32>,
}

/// The most cells one box is filed under (a larger one is met by every query), and the most
/// cells along a side.
const MAX_CELLS: usize = 64;
const MAX_SIDE: usize = 2048;

impl Grid {
    /// A grid for `boxes`: cells as large as a typical box (the median of their sizes) and at
    /// least the scene's area over their number, and at most four cells a box, so that a box
    /// is filed under a few cells and a degenerate scene (all of it in one point) gets one.
    pub(crate) fn new(boxes: &[[f64; 4]], guard: &Guard) -> Result<Grid, Stop> {
        let finite = |b: &[f64; 4]| b.iter().all(|v| v.is_finite());
        let mut all = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        let mut sizes: Vec<f64> = Vec::with_capacity(boxes.len());
        for b in boxes.iter().filter(|b| finite(b)) {
            all = [
                all[0].min(b[0]),
                all[1].min(b[1]),
                all[2].max(b[2]),
                all[3].max(b[3]),
            ];
            sizes.push((b[2] - b[0]).max(b[3] - b[1]));
        }
        let typical = if sizes.is_empty() {
            0.0
        } else {
            let mid = sizes.len() / 2;
            *sizes.select_nth_unstable_by(mid, f64::total_cmp).1
        };
        let n = boxes.len().max(1);
        let (w, h) = ((all[2] - all[0]).max(0.0), (all[3] - all[1]).max(0.0));
        let mut grid = Grid {
            origin: (all[0], all[1]),
            cell: 1.0,
            nx: 1,
            ny: 1,
            cells: Vec::new(),
            everywhere: Vec::new(),
        };
        if w.is_finite() && h.is_finite() && w.max(h) > 0.0 {
            let mut cell = (w * h / n as f64)
                .sqrt()
                .max(typical)
                .max(w.max(h) / MAX_SIDE as f64);
            let count = |c: f64| {
                let side = |v: f64| ((v / c).ceil() as usize).clamp(1, MAX_SIDE);
                (side(w), side(h))
            };
            while {
                let (x, y) = count(cell);
                x * y > 4 * n + 16
            } {
                cell *= 1.5;
            }
            (grid.nx, grid.ny) = count(cell);
            grid.cell = cell;
        }
        // What the filing takes, asked of the budget before it is taken.
        let spans: Vec<Option<(usize, usize, usize, usize)>> = boxes
            .iter()
            .map(|b| {
                grid.range(b)
                    .filter(|r| (r.2 - r.0 + 1) * (r.3 - r.1 + 1) <= MAX_CELLS)
            })
            .collect();
        let filed: usize = spans
            .iter()
            .map(|r| r.map_or(1, |r| (r.2 - r.0 + 1) * (r.3 - r.1 + 1)))
            .sum();
        guard.reserve(
            (grid.nx * grid.ny).saturating_mul(std::mem::size_of::<Vec<u32>>())
                + filed.saturating_mul(4),
        )?;
        grid.cells = vec![Vec::new(); grid.nx * grid.ny];
        for (k, span) in spans.into_iter().enumerate() {
            if k % 4096 == 4095 {
                guard.check()?;
            }
            match span {
                Some((x0, y0, x1, y1)) => {
                    for y in y0..=y1 {
                        for x in x0..=x1 {
                            grid.cells[y * grid.nx + x].push(k as u32);
                        }
                    }
                }
                None => grid.everywhere.push(k as u32),
            }
        }
        Ok(grid)
    }

    fn range(&self, b: &[f64; 4]) -> Option<(usize, usize, usize, usize)> {
        if !b.iter().all(|v| v.is_finite()) {
            return None;
        }
        let c =
            |v: f64, o: f64, n: usize| (((v - o) / self.cell).floor().max(0.0) as usize).min(n - 1);
        Some((
            c(b[0], self.origin.0, self.nx),
            c(b[1], self.origin.1, self.ny),
            c(b[2], self.origin.0, self.nx),
            c(b[3], self.origin.1, self.ny),
        ))
    }

    /// Calls `f` with the index of each box filed where `b` may meet it (some more than once).
    pub(crate) fn visit(&self, b: [f64; 4], mut f: impl FnMut(usize)) {
        self.everywhere.iter().for_each(|&k| f(k as usize));
        let Some((x0, y0, x1, y1)) = self.range(&b) else {
            self.cells.iter().flatten().for_each(|&k| f(k as usize));
            return;
        };
        for y in y0..=y1 {
            for x in x0..=x1 {
                self.cells[y * self.nx + x]
                    .iter()
                    .for_each(|&k| f(k as usize));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(w: [f64; 3]) -> [Vec3; 3] {
        [
            Vec3::new(0.0, 0.0, w[0]),
            Vec3::new(4.0, 0.0, w[1]),
            Vec3::new(0.0, 4.0, w[2]),
        ]
    }

    #[test]
    fn the_perspective_depth_keeps_planes_planar() {
        // Three camera-space points on a plane, and the midpoint of two of them: in screen
        // space the midpoint's depth must be the plane's there.
        let m = DepthMap {
            perspective: true,
            dist: 5.0,
        };
        let cam = [
            Vec3::new(1.0, 0.0, 4.0),
            Vec3::new(-1.0, 2.0, 7.0),
            Vec3::new(0.5, -1.0, 9.0),
        ];
        let screen = |p: Vec3| m.screen(Vec2::new(p.x * 5.0 / p.z, p.y * 5.0 / p.z), p.z);
        let t = [screen(cam[0]), screen(cam[1]), screen(cam[2])];
        let inside = (cam[0] + cam[1] + cam[2]) * (1.0 / 3.0);
        let s = screen(inside);
        let on_plane = plane_depth(&t, s.x, s.y).unwrap();
        assert!((on_plane - s.z).abs() < 1e-12, "{on_plane} vs {}", s.z);
        assert!((m.z(m.w(6.5)) - 6.5).abs() < 1e-12);
    }

    #[test]
    fn the_gap_along_a_segment_is_found_at_the_ends_of_its_part_on_the_triangle() {
        // The triangle at depth 1; the segment from (-2, 1) at depth 0 to (6, 1) at depth 8
        // enters at x = 0 (depth 2) and leaves at x = 3 (depth 5).
        let t = tri([1.0; 3]);
        let (lo, hi) = gap_range(&t, Vec3::new(-2.0, 1.0, 0.0), Vec3::new(6.0, 1.0, 8.0)).unwrap();
        assert!(
            (lo - 1.0).abs() < 1e-12 && (hi - 4.0).abs() < 1e-12,
            "{lo} {hi}"
        );
        assert!(gap_range(&t, Vec3::new(5.0, 5.0, 0.0), Vec3::new(6.0, 5.0, 0.0)).is_none());
    }

    #[test]
    fn a_face_is_behind_another_only_where_they_overlap() {
        let near = tri([1.0; 3]);
        let far = tri([2.0; 3]);
        assert!(behind(Shape::Face(&far), Shape::Face(&near), 1e-9));
        assert!(!behind(Shape::Face(&near), Shape::Face(&far), 1e-9));
        // Far, but beside it on screen: not behind.
        let beside: Vec<Vec3> = far
            .iter()
            .map(|p| Vec3::new(p.x + 10.0, p.y, p.z))
            .collect();
        assert!(!behind(Shape::Face(&beside), Shape::Face(&near), 1e-9));
        // Two faces sharing an edge, folding away from each other: neither is behind.
        let a = [
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 1.0),
        ];
        let b = [
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.5, -1.0, 3.0),
        ];
        assert!(!behind(Shape::Face(&a), Shape::Face(&b), 1e-9));
        assert!(!behind(Shape::Face(&b), Shape::Face(&a), 1e-9));
        // A point and a segment behind a face, and in front of it.
        assert!(behind(
            Shape::Point(Vec3::new(1.0, 1.0, 3.0)),
            Shape::Face(&near),
            1e-9
        ));
        assert!(behind(
            Shape::Face(&far),
            Shape::Point(Vec3::new(1.0, 1.0, 0.0)),
            1e-9
        ));
        let (a, b) = (Vec3::new(1.0, 1.0, 0.0), Vec3::new(2.0, 1.0, 0.5));
        assert!(!behind(Shape::Segment(a, b), Shape::Face(&near), 1e-9));
        assert!(behind(Shape::Face(&near), Shape::Segment(a, b), 1e-9));
    }
}
