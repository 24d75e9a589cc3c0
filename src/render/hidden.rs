//! Visibility beyond the painter's order of centroids: the 3-D primitives put in an exact
//! back-to-front order (`occlusion`: the order of what occludes what, with a binary space
//! partition, `bsp`, only for cycles), and for the vector formats the parts of curves and the
//! dots that opaque faces hide removed outright.
//!
//! - PNG: the depth buffer already hides what is behind opaque faces, whatever the order;
//!   what needs the order is translucency. When there are translucent faces, they, the
//!   curves and the dots are ordered exactly, so a curve behind a translucent surface is
//!   dimmed by it and one on it or in front is not.
//! - SVG and PDF: every face is ordered exactly (faces that cut through each other are
//!   split along their intersection); each curve segment is cut where it passes behind an
//!   opaque face (at the face's projected edges, and where it goes through the face) and the
//!   hidden parts are dropped, as are hidden dots. A vector picture of a 3-D scene is then a
//!   true hidden-line drawing.
//!
//! Curves painted on a surface lie on it only to its faces' flatness: a thousandth of the
//! scene's size counts as on it, as in the depth buffer. Visible curves are painted as late
//! as the translucent faces after them allow (an opaque face painted later does not hide a
//! visible curve, by the partition's order), so that a curve's pieces stay together and are
//! stroked as one path.

use super::bsp::{self, Fragment};
use super::occlusion;
use super::scene::{Piece, Prim};
pub(crate) use super::screen::DepthMap;
use super::screen::{barycentric, behind, bounds, clip_to_triangle, fan, tri_depth, Grid, Shape};
use super::RenderError;
use crate::algebra::{Vec2, Vec3};
use crate::guard::{Guard, Stop};
use std::collections::HashMap;

/// Which output the order is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Output {
    Raster,
    Vector,
}

/// What an item of the partition stands for.
#[derive(Clone, Copy)]
enum Source {
    Face(usize),
    /// Segment `k` (points k, k + 1) of line primitive `prim`.
    Segment {
        prim: usize,
        k: usize,
    },
    Dot(usize),
}

/// The 3-D primitives (far to near, no labels) in an exact painting order for `output`.
pub(crate) fn order(
    prims: Vec<Prim>,
    map: DepthMap,
    diag: f64,
    output: Output,
    guard: &Guard,
) -> Result<Vec<Prim>, RenderError> {
    let deep = |z: &[f64], n: usize| !z.is_empty() && z.len() == n;
    let translucent = prims
        .iter()
        .any(|p| matches!(p, Prim::Face { pts, fill, z } if fill.a < 1.0 && deep(z, pts.len())));
    let faces = prims
        .iter()
        .any(|p| matches!(p, Prim::Face { pts, z, .. } if deep(z, pts.len())));
    let needed = match output {
        Output::Raster => translucent,
        Output::Vector => faces,
    };
    if !needed {
        return Ok(prims);
    }
    // The partition's input, beside what each item stands for.
    guard.reserve(prims.len().saturating_mul(4 * std::mem::size_of::<Prim>()))?;
    let mut scene = bsp::Scene::default();
    let mut sources: Vec<Source> = Vec::new();
    let mut first: Vec<usize> = Vec::new();
    let mut occluders = Occluders::default();
    for (i, p) in prims.iter().enumerate() {
        match p {
            Prim::Face { pts, fill, z } if deep(z, pts.len()) => {
                let s: Vec<Vec3> = pts.iter().zip(z).map(|(&q, &d)| map.screen(q, d)).collect();
                if fill.a >= 1.0 && output == Output::Vector {
                    occluders.add(&s);
                }
                if fill.a >= 1.0 && output == Output::Raster {
                    // The depth buffer orders opaque faces: they go first, as they are.
                    first.push(i);
                    continue;
                }
                if fill.a >= 1.0 {
                    scene.opaque.push(sources.len());
                }
                scene.faces.push((sources.len(), s));
                sources.push(Source::Face(i));
            }
            Prim::Line { pts, z, .. } if deep(z, pts.len()) && pts.len() >= 2 => {
                for k in 0..pts.len() - 1 {
                    let (a, b) = (map.screen(pts[k], z[k]), map.screen(pts[k + 1], z[k + 1]));
                    scene.segments.push((sources.len(), a, b));
                    sources.push(Source::Segment { prim: i, k });
                }
            }
            Prim::Dot { at, z: Some(d), .. } => {
                scene.points.push((sources.len(), map.screen(*at, *d)));
                sources.push(Source::Dot(i));
            }
            _ => first.push(i),
        }
    }
    // In world units (the scene's diagonal), which w keeps near the target: a span of w
    // itself would grow without bound with anything near the eye of a perspective view.
    let tol = bsp::Tolerance {
        face: 1e-7 * diag,
        line: 1e-3 * diag,
    };
    occluders.index(tol.line, guard)?;
    let budget = 4 * (scene.faces.len() + scene.segments.len()) + 10_000;
    let frags = occlusion::order(scene, tol, budget, guard)?;
    // The faces moved out, to be painted whole where the order keeps them whole.
    let mut prims = prims;
    let mut whole: Vec<Option<Prim>> = Vec::with_capacity(sources.len());
    for s in &sources {
        whole.push(match *s {
            Source::Face(i) => Some(std::mem::replace(&mut prims[i], PLACEHOLDER)),
            _ => None,
        });
    }
    let mut out = Painting {
        prims: &prims,
        whole,
        map,
        out: first.iter().map(|&i| (prims[i].clone(), None)).collect(),
        pending: Vec::new(),
        tol: tol.line,
    };
    let mut segment_points: HashMap<usize, Vec<Vec3>> = HashMap::new();
    for (n, frag) in frags.into_iter().enumerate() {
        if n % 4096 == 0 {
            guard.check()?;
        }
        match frag {
            Fragment::Face { id, pts } => out.face(id, Some(&pts)),
            Fragment::WholeFace { id } => out.face(id, None),
            Fragment::Point { id } => {
                let Source::Dot(i) = sources[id] else {
                    continue;
                };
                if let Prim::Dot { at, z: Some(d), .. } = &prims[i] {
                    if output == Output::Vector && occluders.hides(map.screen(*at, *d)) {
                        continue;
                    }
                    let at = vec![map.screen(*at, *d)];
                    out.pending.push(Waiting::new(prims[i].clone(), None, at));
                }
            }
            Fragment::Segment { id, t0, t1 } => {
                let Source::Segment { prim, k } = sources[id] else {
                    continue;
                };
                let screen = segment_points
                    .entry(prim)
                    .or_insert_with(|| match &prims[prim] {
                        Prim::Line { pts, z, .. } => {
                            pts.iter().zip(z).map(|(&q, &d)| map.screen(q, d)).collect()
                        }
                        _ => Vec::new(),
                    });
                let (a, b) = (screen[k], screen[k + 1]);
                if output == Output::Vector {
                    for (u0, u1) in occluders.visible(at(a, b, t0), at(a, b, t1), guard)? {
                        let (s0, s1) = (t0 + (t1 - t0) * u0, t0 + (t1 - t0) * u1);
                        // The ends of the fragment itself, exactly: its neighbours share them.
                        let s0 = if u0 == 0.0 { t0 } else { s0 };
                        let s1 = if u1 == 1.0 { t1 } else { s1 };
                        out.segment(prim, k, s0, s1, a, b);
                    }
                } else {
                    out.segment(prim, k, t0, t1, a, b);
                }
            }
        }
    }
    out.flush_all();
    Ok(renumber(out.out, &prims))
}

/// What stands in a primitive's place once it has been moved out.
const PLACEHOLDER: Prim = Prim::Dot {
    at: Vec2::ZERO,
    radius: 0.0,
    color: super::scene::Rgba {
        c: super::pen::Rgb {
            r: 0.0,
            g: 0.0,
            b: 0.0,
        },
        a: 0.0,
    },
    z: None,
};

/// The point at parameter t of a segment (its ends exactly at 0 and 1).
fn at(a: Vec3, b: Vec3, t: f64) -> Vec3 {
    if t == 0.0 {
        a
    } else if t == 1.0 {
        b
    } else {
        a + (b - a) * t
    }
}

/// Where a line primitive's piece comes from: the primitive, and its first and last
/// segment and parameter.
#[derive(Clone, Copy, Debug)]
struct Span {
    prim: usize,
    from: (usize, f64),
    to: (usize, f64),
}

/// The painting being built: what is painted, and the curves and dots waiting to be painted
/// as late as the translucent faces allow.
struct Painting<'a> {
    prims: &'a [Prim],
    /// By the partition's id, the faces as given (taken when painted whole).
    whole: Vec<Option<Prim>>,
    map: DepthMap,
    out: Vec<(Prim, Option<Span>)>,
    pending: Vec<Waiting>,
    /// How far behind a face something may be and still count as on it.
    tol: f64,
}

/// A curve's piece or a dot waiting to be painted, with its points in screen space.
struct Waiting {
    prim: Prim,
    span: Option<Span>,
    screen: Vec<Vec3>,
    bbox: Box2,
}

impl Waiting {
    fn new(prim: Prim, span: Option<Span>, screen: Vec<Vec3>) -> Waiting {
        let bbox = bounds(screen.iter().copied());
        Waiting {
            prim,
            span,
            screen,
            bbox,
        }
    }

    /// Whether a translucent face through `face` (screen space) covers any of it from in
    /// front: it must then be painted before the face.
    fn behind(&self, face: &[Vec3], face_box: Box2, tol: f64) -> bool {
        if !meets_with_margin(face_box, self.bbox) {
            return false;
        }
        match self.screen.as_slice() {
            [p] => behind(Shape::Point(*p), Shape::Face(face), tol),
            pts => pts
                .windows(2)
                .any(|s| behind(Shape::Segment(s[0], s[1]), Shape::Face(face), tol)),
        }
    }
}

impl Painting<'_> {
    /// Paints face `id` of the partition: a piece of it through `piece` (in screen space),
    /// or the whole face.
    fn face(&mut self, id: usize, piece: Option<&[Vec3]>) {
        let Some(slot) = self.whole.get_mut(id) else {
            return;
        };
        let face = match piece {
            Some(p) => match slot {
                Some(Prim::Face { fill, .. }) => Prim::Face {
                    pts: p.iter().map(|q| Vec2::new(q.x, q.y)).collect(),
                    fill: *fill,
                    z: p.iter().map(|q| self.map.z(q.z)).collect(),
                },
                _ => return,
            },
            None => match slot.take() {
                Some(f) => f,
                None => return,
            },
        };
        let Prim::Face { pts, fill, z } = &face else {
            return;
        };
        if fill.a < 1.0 {
            // What waits and lies behind this face is painted first (and all that waits
            // before it, to keep their order); what lies on it or in front waits on.
            let screen: Vec<Vec3> = match piece {
                Some(p) => p.to_vec(),
                None => pts
                    .iter()
                    .zip(z)
                    .map(|(&q, &d)| self.map.screen(q, d))
                    .collect(),
            };
            let b = bounds(screen.iter().copied());
            let tol = self.tol;
            if let Some(last) = self.pending.iter().rposition(|w| w.behind(&screen, b, tol)) {
                let rest = self.pending.split_off(last + 1);
                self.out
                    .extend(self.pending.drain(..).map(|w| (w.prim, w.span)));
                self.pending = rest;
            }
        }
        self.out.push((face, None));
    }

    fn segment(&mut self, prim: usize, k: usize, t0: f64, t1: f64, a: Vec3, b: Vec3) {
        if t1 <= t0 {
            return;
        }
        let (p, q) = (at(a, b, t0), at(a, b, t1));
        let (p2, q2) = (Vec2::new(p.x, p.y), Vec2::new(q.x, q.y));
        // The continuation of the last waiting piece of the same line joins it.
        if let Some(w) = self.pending.last_mut() {
            if let (Prim::Line { pts, z, .. }, Some(span)) = (&mut w.prim, &mut w.span) {
                if span.prim == prim && continues(span.to, (k, t0)) && pts.last() == Some(&p2) {
                    pts.push(q2);
                    z.push(self.map.z(q.z));
                    span.to = (k, t1);
                    w.screen.push(q);
                    w.bbox = [
                        w.bbox[0].min(q.x),
                        w.bbox[1].min(q.y),
                        w.bbox[2].max(q.x),
                        w.bbox[3].max(q.y),
                    ];
                    return;
                }
            }
        }
        let Prim::Line {
            style,
            phase,
            piece,
            pts,
            ..
        } = &self.prims[prim]
        else {
            return;
        };
        let before: f64 = pts.windows(2).take(k).map(|w| (w[1] - w[0]).norm()).sum();
        let phase = phase + before + t0 * (pts[k + 1] - pts[k]).norm();
        let line = Prim::Line {
            pts: vec![p2, q2],
            style: style.clone(),
            phase,
            piece: *piece,
            z: vec![self.map.z(p.z), self.map.z(q.z)],
        };
        let span = Span {
            prim,
            from: (k, t0),
            to: (k, t1),
        };
        self.pending
            .push(Waiting::new(line, Some(span), vec![p, q]));
    }

    fn flush_all(&mut self) {
        self.out
            .extend(self.pending.drain(..).map(|w| (w.prim, w.span)));
    }
}

/// Whether a piece ending at (segment, t) is continued by one starting at `next`.
fn continues((k, t): (usize, f64), next: (usize, f64)) -> bool {
    (k == next.0 && t == next.1) || (k + 1 == next.0 && t == 1.0 && next.1 == 0.0)
}

/// The pieces of each curve numbered again along it (pieces that meet take consecutive
/// numbers, a hidden gap skips one), so that the stroke pass joins exactly those that meet.
fn renumber(out: Vec<(Prim, Option<Span>)>, prims: &[Prim]) -> Vec<Prim> {
    let mut by_curve: HashMap<usize, Vec<(usize, usize, Span)>> = HashMap::new();
    for (n, (p, span)) in out.iter().enumerate() {
        if let (
            Prim::Line {
                piece: Some(piece), ..
            },
            Some(span),
        ) = (p, span)
        {
            by_curve
                .entry(piece.curve)
                .or_default()
                .push((piece.index, n, *span));
        }
    }
    let mut index: Vec<Option<usize>> = vec![None; out.len()];
    for pieces in by_curve.values_mut() {
        pieces.sort_by(|a, b| {
            (a.0, a.2.from.0)
                .cmp(&(b.0, b.2.from.0))
                .then(a.2.from.1.total_cmp(&b.2.from.1))
        });
        let mut next = 0;
        let mut last: Option<(usize, Span)> = None;
        for &(orig, n, span) in pieces.iter() {
            let meets = last.is_some_and(|(o, s)| {
                (o == orig && continues(s.to, span.from))
                    || (o + 1 == orig && ends_line(prims, s) && span.from == (0, 0.0))
            });
            next += if meets { 1 } else { 2 };
            index[n] = Some(next);
            last = Some((orig, span));
        }
    }
    out.into_iter()
        .zip(index)
        .map(|((mut p, _), i)| {
            if let (
                Prim::Line {
                    piece: Some(piece), ..
                },
                Some(i),
            ) = (&mut p, i)
            {
                *piece = Piece {
                    curve: piece.curve,
                    index: i,
                };
            }
            p
        })
        .collect()
}

/// Whether a piece runs to the end of its line primitive.
fn ends_line(prims: &[Prim], s: Span) -> bool {
    matches!(&prims[s.prim], Prim::Line { pts, .. } if s.to == (pts.len() - 2, 1.0))
}

type Box2 = [f64; 4];

/// Whether two boxes meet, each grown by a small margin for the ink around lines and dots.
fn meets_with_margin(a: Box2, b: Box2) -> bool {
    let m = 0.02
        * ((a[2] - a[0])
            .max(a[3] - a[1])
            .max(b[2] - b[0])
            .max(b[3] - b[1]));
    let m = if m.is_finite() { m } else { 0.0 };
    a[0] <= b[2] + m && b[0] <= a[2] + m && a[1] <= b[3] + m && b[1] <= a[3] + m
}

/// The opaque faces, as triangles in screen space on a grid of cells, for asking what hides a
/// point or a segment.
#[derive(Default)]
struct Occluders {
    /// Triangles (a fan of each face) and their nearest depth.
    tris: Vec<([Vec3; 3], f64)>,
    /// The triangles' boxes, filed.
    grid: Option<Grid>,
    /// How far behind a face something may be and still show.
    tol: f64,
    /// Per triangle, the last query that looked at it (so each is looked at once).
    seen: Vec<u32>,
    query: u32,
}

impl Occluders {
    fn add(&mut self, face: &[Vec3]) {
        for t in fan(face) {
            let finite = t
                .iter()
                .all(|p| p.x.is_finite() && p.y.is_finite() && p.z.is_finite());
            if finite && barycentric(&t, t[0].x, t[0].y).is_some() {
                let near = t[0].z.min(t[1].z).min(t[2].z);
                self.tris.push((t, near));
            }
        }
    }

    /// Files the triangles under the cells of a grid: about one triangle a cell.
    fn index(&mut self, tol: f64, guard: &Guard) -> Result<(), RenderError> {
        self.tol = tol;
        if self.tris.is_empty() {
            return Ok(());
        }
        let boxes: Vec<Box2> = self.tris.iter().map(|(t, _)| bounds(*t)).collect();
        self.grid = Some(Grid::new(&boxes, guard)?);
        self.seen = vec![0; self.tris.len()];
        Ok(())
    }

    /// The triangles filed where box `b` is and that reach nearer than `far`.
    fn candidates(&mut self, b: Box2, far: f64) -> Vec<usize> {
        let Some(grid) = &self.grid else {
            return Vec::new();
        };
        if !b.iter().all(|v| v.is_finite()) {
            return Vec::new();
        }
        self.query = self.query.wrapping_add(1);
        if self.query == 0 {
            self.seen.fill(0);
            self.query = 1;
        }
        let mut out = Vec::new();
        let (seen, query, tris, tol) = (&mut self.seen, self.query, &self.tris, self.tol);
        grid.visit(b, |k| {
            if seen[k] != query {
                seen[k] = query;
                if tris[k].1 < far - tol {
                    out.push(k);
                }
            }
        });
        out
    }

    /// Whether an opaque face is in front of point `p` (by more than the tolerance).
    fn hides(&mut self, p: Vec3) -> bool {
        let found = self.candidates([p.x, p.y, p.x, p.y], p.z);
        found.iter().any(|&k| self.covers(k, p))
    }

    fn covers(&self, k: usize, p: Vec3) -> bool {
        matches!(tri_depth(&self.tris[k].0, p.x, p.y), Some(w) if w < p.z - self.tol)
    }

    /// The parts of the segment from `a` to `b` that no opaque face hides, as parameter
    /// intervals. Each triangle in front hides one interval of it at most: the part on its
    /// projection where the segment is behind it, found exactly (the depth difference is
    /// linear along the segment). A segment that goes clearly behind a triangle (beyond the
    /// tolerance) passes through it, and is hidden from where it crosses its plane; one that
    /// stays within the tolerance lies on it and shows.
    fn visible(&mut self, a: Vec3, b: Vec3, guard: &Guard) -> Result<Vec<(f64, f64)>, Stop> {
        let far = a.z.max(b.z);
        let found = self.candidates(
            [a.x.min(b.x), a.y.min(b.y), a.x.max(b.x), a.y.max(b.y)],
            far,
        );
        let mut hidden: Vec<(f64, f64)> = Vec::new();
        for (n, &k) in found.iter().enumerate() {
            if n % 1024 == 1023 {
                guard.check()?;
            }
            let Some(c) = clip_to_triangle(&self.tris[k].0, a, b) else {
                continue;
            };
            let level = if c.range().1 > self.tol {
                0.0
            } else {
                self.tol
            };
            if let Some((u0, u1)) = c.above(level) {
                if u1 > u0 {
                    hidden.push((u0, u1));
                }
            }
        }
        hidden.sort_by(|x, y| x.0.total_cmp(&y.0));
        // The visible parts: what the union of the hidden ones leaves of [0, 1].
        let mut parts = Vec::new();
        let mut from = 0.0;
        for (u0, u1) in hidden {
            if u0 > from {
                parts.push((from, u0));
            }
            from = f64::max(from, u1);
        }
        if from < 1.0 {
            parts.push((from, 1.0));
        }
        // Slivers of rounding between two hiding triangles are not parts.
        parts.retain(|&(u0, u1)| u1 - u0 > 1e-9);
        Ok(parts)
    }
}
