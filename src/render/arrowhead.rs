//! Arrow heads as Asymptote draws them (plain_arrows.asy, three_arrows.asy).
//!
//! A 2-D head is Asymptote's `DefaultHead`: the path behind the tip turned by ± the head's
//! angle about the tip, each side cut where it crosses the base (the line across the path
//! at the head's length behind the tip), filled and outlined with the pen (`FillDraw`), so
//! that on a curved path the head curves with it. A 3-D head is `DefaultHead3`: a solid cone
//! along the path, its apex at the tip and its base, of radius length × tan(angle), the
//! head's length behind it, bent with the path; its faces are shaded and depth-sorted as a
//! surface's. The line stops at the head's base (Asymptote's `drawarrow`), so that it does
//! not poke through the tip.
//!
//! A head's size is in bp while the path is in user units, so a head needs the picture's
//! scale: the picture is first fitted without heads, and the heads are then built at the
//! scale found (see `Picture::primitives`).

use super::label::Position;
use super::pathtime::Measured;
use super::scene::{self, Prim, StrokeStyle, Surface};
use super::{flatten2, line_prims, next_curve, raster, rgba, surface_prims, SurfaceStyle};
use super::{Arrow, ArrowSpec, Path2, Path3, Pen, RenderError};
use crate::algebra::{Vec2, Vec3};
use crate::guard::{Guard, Stop};
use std::cell::Cell;

/// Asymptote's `arrowfactor`: a head is 15 line widths long by default.
pub(super) const ARROW_FACTOR: f64 = 15.0;
/// `arcarrowfactor`, half of it.
pub(super) const ARC_ARROW_FACTOR: f64 = 0.5 * ARROW_FACTOR;
/// `arrowangle`: the half-angle at the tip, in degrees.
pub(super) const ARROW_ANGLE: f64 = 15.0;
/// `arcarrowangle`, twice it.
pub(super) const ARC_ARROW_ANGLE: f64 = 2.0 * ARROW_ANGLE;
/// `arrowsizelimit`: a head is at most half the path's length, and half of what lies behind
/// its tip.
const SIZE_LIMIT: f64 = 0.5;
/// `arrow2sizelimit`: each of two heads at most a third of it.
const SIZE_LIMIT_BOTH: f64 = 1.0 / 3.0;
/// Faces around a cone.
const CONE_AROUND: usize = 24;
/// Rings along a cone bent by a curved path.
const CONE_RINGS_CURVED: usize = 8;
/// Samples along each side of a 2-D head.
const SIDE_STEPS: usize = 24;

/// The picture's scale in bp per user unit, fitted to `ext` (what does not change with
/// the heads) and `prims`, their y to be stretched by `y_scale`. The renderer draws 1 bp as
/// 1 pixel, so this is the fit's pixels per unit.
pub(super) fn bp_per_unit<'a>(
    ext: &raster::Extents,
    prims: impl Iterator<Item = &'a Prim>,
    y_scale: f64,
    out: &raster::Output,
) -> Result<f64, RenderError> {
    let mut ext = ext.clone();
    ext.add(prims, y_scale, out.guard)?;
    let (_, _, fit) = ext.fit(out)?;
    Ok(fit.s)
}

/// A flattened path with its arc length along the way.
pub(super) struct Polyline {
    pts: Vec<Vec3>,
    cum: Vec<f64>,
}

fn finite(p: Vec3) -> bool {
    p.x.is_finite() && p.y.is_finite() && p.z.is_finite()
}

impl Polyline {
    pub(super) fn new(pts: Vec<Vec3>) -> Self {
        let mut cum = Vec::with_capacity(pts.len());
        let mut total = 0.0;
        for (i, p) in pts.iter().enumerate() {
            if i > 0 {
                let d = (*p - pts[i - 1]).norm();
                if d.is_finite() {
                    total += d;
                }
            }
            cum.push(total);
        }
        Polyline { pts, cum }
    }
    pub(super) fn length(&self) -> f64 {
        self.cum.last().copied().unwrap_or(0.0)
    }
    /// The point at arc length `a` (clamped to the polyline).
    pub(super) fn at(&self, a: f64) -> Option<Vec3> {
        let n = self.pts.len();
        if n == 0 || a.is_nan() {
            return None;
        }
        let a = a.clamp(0.0, self.length());
        let i = self.cum.partition_point(|&c| c < a);
        let p = if i == 0 {
            self.pts[0]
        } else if i >= n {
            self.pts[n - 1]
        } else {
            let (c0, c1) = (self.cum[i - 1], self.cum[i]);
            let (p0, p1) = (self.pts[i - 1], self.pts[i]);
            if c1 > c0 {
                p0 + (p1 - p0) * ((a - c0) / (c1 - c0))
            } else {
                p1
            }
        };
        finite(p).then_some(p)
    }
    /// The polyline without the arc-length intervals `cuts`: what is left, piece after
    /// piece, a NaN point between two pieces (where the drawing breaks a curve).
    pub(super) fn without(&self, cuts: &[(f64, f64)]) -> Vec<Vec3> {
        if cuts.is_empty() {
            return self.pts.clone();
        }
        let inside = |a: f64| cuts.iter().any(|&(lo, hi)| a > lo && a < hi);
        let mut marks: Vec<f64> = cuts.iter().flat_map(|&(lo, hi)| [lo, hi]).collect();
        marks.sort_by(f64::total_cmp);
        let gap = Vec3::new(f64::NAN, f64::NAN, f64::NAN);
        let mut out = Vec::with_capacity(self.pts.len() + 2 * marks.len());
        let mut last_kept: Option<f64> = None;
        let mut keep = |a: f64, p: Vec3, out: &mut Vec<Vec3>| {
            if inside(a) {
                return;
            }
            if let Some(prev) = last_kept {
                if inside(0.5 * (prev + a)) {
                    out.push(gap);
                }
            }
            out.push(p);
            last_kept = Some(a);
        };
        for (i, &p) in self.pts.iter().enumerate() {
            if i > 0 {
                let (c0, c1) = (self.cum[i - 1], self.cum[i]);
                for &m in marks.iter().filter(|&&m| m > c0 && m < c1) {
                    if let Some(q) = self.at(m) {
                        keep(m, q, &mut out);
                    }
                }
            }
            keep(self.cum[i], p, &mut out);
        }
        out
    }
}

/// A head on a path: the arc length of its tip along the polyline, its length (user
/// units), and whether it points along the path (`BeginArrow`'s points back).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Placed {
    pub tip: f64,
    pub len: f64,
    pub forwards: bool,
}

impl Placed {
    /// The arc lengths the head covers, from its base to its tip.
    fn body(&self) -> (f64, f64) {
        if self.forwards {
            (self.tip - self.len, self.tip)
        } else {
            (self.tip, self.tip + self.len)
        }
    }
    /// The point `s` behind the tip, along the path.
    fn behind(&self, line: &Polyline, s: f64) -> Option<Vec3> {
        line.at(if self.forwards {
            self.tip - s
        } else {
            self.tip + s
        })
    }
}

/// Where `arrow`'s heads go on a path flattened as `line`, for heads `size` user units long
/// before Asymptote's limits (plain_arrows.asy's `drawarrow`, `drawarrow2` and `position`):
/// `MidArrow` centres its head on the middle of the arc length; `BeginArrow` points back,
/// its tip at the start (or at its position). `m` measures the path itself, for a position
/// given as a node time.
pub(super) fn place(arrow: &ArrowSpec, m: &Measured, line: &Polyline, size: f64) -> Vec<Placed> {
    let l = line.length();
    if !(l > 0.0 && size > 0.0) {
        return Vec::new();
    }
    let single = |pos: Position, center: bool, forwards: bool| {
        let s = size.min(SIZE_LIMIT * l);
        let mut a = if pos.relative {
            pos.t * l
        } else {
            // The node time's share of the exact arc length, on the polyline.
            let exact = m.arclength();
            if exact > 0.0 {
                m.arclength_to(pos.t) / exact * l
            } else {
                0.0
            }
        };
        if center {
            a += 0.5 * s;
        }
        let tip = a.clamp(0.0, l);
        let behind = if forwards { tip } else { l - tip };
        Placed {
            tip,
            len: s.min(SIZE_LIMIT * behind),
            forwards,
        }
    };
    let heads = match arrow.kind {
        Arrow::None => Vec::new(),
        Arrow::End => vec![single(
            arrow.position.unwrap_or(Position::relative(1.0)),
            false,
            true,
        )],
        Arrow::Begin => vec![single(
            arrow.position.unwrap_or(Position::relative(0.0)),
            false,
            false,
        )],
        Arrow::Mid => vec![single(Position::relative(0.5), true, true)],
        Arrow::Both => {
            let len = size.min(SIZE_LIMIT_BOTH * l);
            vec![
                Placed {
                    tip: l,
                    len,
                    forwards: true,
                },
                Placed {
                    tip: 0.0,
                    len,
                    forwards: false,
                },
            ]
        }
    };
    heads.into_iter().filter(|h| h.len > 0.0).collect()
}

fn flat(p: Vec3) -> Vec2 {
    Vec2::new(p.x, p.y)
}

/// `DefaultHead`'s outline on a 2-D path: from the tip along one side to the base, across
/// it and back along the other side.
pub(super) fn outline2(line: &Polyline, h: &Placed, angle_deg: f64) -> Option<Vec<Vec2>> {
    let back = |s: f64| h.behind(line, s).map(flat);
    let tip = back(0.0)?;
    let base = back(h.len)?;
    // The base runs across the path's direction where it crosses it.
    let e = 0.05 * h.len;
    let axis = (back(h.len + e)? - back(h.len - e)?)
        .try_unit()
        .or_else(|| (base - tip).try_unit())?;
    // Far enough back for a side turned by less than 90° to reach the base.
    let reach = 2.0 * h.len;
    let samples: Vec<Vec2> = (0..=SIDE_STEPS)
        .map(|i| back(reach * i as f64 / SIDE_STEPS as f64))
        .collect::<Option<_>>()?;
    let side = |turn_deg: f64| {
        let (sn, cs) = turn_deg.to_radians().sin_cos();
        let turn = |p: Vec2| {
            let d = p - tip;
            tip + Vec2::new(d.x * cs - d.y * sn, d.x * sn + d.y * cs)
        };
        let mut out = vec![tip];
        let mut prev = tip;
        for &q in &samples[1..] {
            let p = turn(q);
            let (dp, dq) = ((prev - base).dot(axis), (p - base).dot(axis));
            if dq >= 0.0 {
                let t = if dq > dp { -dp / (dq - dp) } else { 1.0 };
                out.push(prev + (p - prev) * t);
                break;
            }
            out.push(p);
            prev = p;
        }
        out
    };
    // As DefaultHead does, both sides turn further by the ratio of their reaches across the
    // base, which a curve makes unequal.
    let reach = |side: &[Vec2]| side.last().map(|&p| (p - base).norm());
    let (left, right) = (side(-angle_deg), side(angle_deg));
    let factor = match (reach(&left), reach(&right)) {
        (Some(l), Some(r)) if r > 0.0 && l.is_finite() => l / r,
        _ => 1.0,
    };
    let mut pts = side(-angle_deg * factor);
    let mut other = side(angle_deg * factor);
    other.reverse();
    other.pop(); // the tip, where the outline began
    pts.extend(other);
    (pts.len() >= 3).then_some(pts)
}

/// `DefaultHead3`: a cone along the path, apex at the tip, as a surface grid of rings from
/// the apex (radius 0) to the base and in to the base's centre (closing it).
pub(super) fn cone(line: &Polyline, h: &Placed, angle_deg: f64) -> Option<Surface> {
    let back = |s: f64| h.behind(line, s);
    let apex = back(0.0)?;
    let base = back(h.len)?;
    let chord = (apex - base).try_unit()?;
    let straight = (1..4).all(|i| {
        back(h.len * i as f64 / 4.0).is_some_and(|p| {
            let d = p - base;
            (d - chord * d.dot(chord)).norm() <= 1e-6 * h.len
        })
    });
    let rings = if straight { 1 } else { CONE_RINGS_CURVED };
    let tan = angle_deg.to_radians().tan();
    let e = 0.5 * h.len / rings as f64;
    // A frame across the path, carried from ring to ring without twisting.
    let least = [Vec3::X, Vec3::Y, Vec3::Z]
        .into_iter()
        .min_by(|a, b| a.dot(chord).abs().total_cmp(&b.dot(chord).abs()))?;
    let mut u = chord.cross(least).try_unit()?;
    let mut points = Vec::with_capacity((rings + 2) * (CONE_AROUND + 1));
    let mut ring = |centre: Vec3, along: Vec3, radius: f64, u: Vec3| {
        let w = along.cross(u);
        for j in 0..=CONE_AROUND {
            let (s, c) = (std::f64::consts::TAU * j as f64 / CONE_AROUND as f64).sin_cos();
            points.push(centre + (u * c + w * s) * radius);
        }
    };
    for k in 0..=rings {
        let s = h.len * k as f64 / rings as f64;
        let along = if straight {
            chord
        } else {
            (back((s - e).max(0.0))? - back(s + e)?)
                .try_unit()
                .unwrap_or(chord)
        };
        u = (u - along * u.dot(along)).try_unit().unwrap_or(u);
        ring(back(s)?, along, s * tan, u);
    }
    ring(base, chord, 0.0, u);
    Some(Surface {
        nu: rings + 1,
        nv: CONE_AROUND,
        points,
        colors: Default::default(),
    })
}

/// A 2-D path drawn with its heads, `bp` bp to a user unit of the picture stretched by `k`
/// in y: the line cut under each head, then the heads filled and outlined. The heads are
/// built on the path as it will be stretched and drawn unstretched, so that the stretch
/// leaves their shape as it is (as Asymptote draws heads after scaling the picture).
pub(super) fn path2(
    path: &Path2,
    pen: &Pen,
    arrow: &ArrowSpec,
    (bp, k): (f64, f64),
    guard: &Guard,
    curves: &Cell<usize>,
    out: &mut Vec<Prim>,
) -> Result<(), Stop> {
    let first = out.len();
    let stretched;
    let path = if k != 1.0 && path.nodes.len() > 1 {
        let cubics: Vec<_> = path
            .to_cubics()
            .into_iter()
            .map(|c| c.map(|p| Vec2::new(p.x, p.y * k)))
            .collect();
        stretched = Path2::from_cubics(&cubics, path.cyclic);
        &stretched
    } else {
        path
    };
    let pts = flatten2(path, guard)?;
    let line = Polyline::new(pts.iter().map(|p| Vec3::new(p.x, p.y, 0.0)).collect());
    let heads = place(
        arrow,
        &Measured::new2(path),
        &line,
        arrow.head_size(pen) / bp,
    );
    let cuts: Vec<(f64, f64)> = heads.iter().map(Placed::body).collect();
    let proj: Vec<Option<(Vec2, f64)>> = line
        .without(&cuts)
        .into_iter()
        .map(|p| finite(p).then(|| (flat(p), 0.0)))
        .collect();
    let mut v = Vec::new();
    line_prims(&proj, next_curve(curves, 1), pen, 0.0, &mut v);
    out.extend(v.into_iter().map(|(_, p)| p.flat()));
    let outline = StrokeStyle {
        dash: None,
        ..StrokeStyle::from_pen(pen)
    };
    for h in &heads {
        if let Some(pts) = outline2(&line, h, arrow.head_angle()) {
            let mut closed = pts.clone();
            closed.push(pts[0]);
            out.push(Prim::Face {
                pts,
                fill: rgba(pen),
                z: Vec::new(),
            });
            out.push(Prim::Line {
                pts: closed,
                style: outline.clone(),
                phase: 0.0,
                piece: None,
                z: Vec::new(),
            });
        }
    }
    if k != 1.0 {
        super::view::stretch(out[first..].iter_mut(), 1.0 / k);
    }
    Ok(())
}

/// What a 3-D path with heads is drawn with.
pub(super) struct Drawn3<'a> {
    pub frame: &'a scene::Frame,
    /// bp to a user unit.
    pub bp: f64,
    /// The depth bias towards the viewer that curves get.
    pub bias: f64,
    pub guard: &'a Guard,
    /// The curves numbered so far (see `next_curve`).
    pub curves: &'a Cell<usize>,
}

/// A 3-D path drawn with its heads: the line cut under each head, the heads cones shaded
/// by the light; whether any of it is in front of the camera.
pub(super) fn path3(
    path: &Path3,
    pts: Vec<Vec3>,
    pen: &Pen,
    arrow: &ArrowSpec,
    d: &Drawn3,
    out: &mut Vec<(f64, Prim)>,
) -> Result<bool, Stop> {
    let line = Polyline::new(pts);
    let heads = place(
        arrow,
        &Measured::new3(path),
        &line,
        arrow.head_size(pen) / d.bp,
    );
    let cuts: Vec<(f64, f64)> = heads.iter().map(Placed::body).collect();
    let proj: Vec<Option<(Vec2, f64)>> = line
        .without(&cuts)
        .into_iter()
        .map(|p| d.frame.project(p))
        .collect();
    let mut seen = proj.iter().any(Option::is_some);
    line_prims(&proj, next_curve(d.curves, 1), pen, d.bias, out);
    let head_pen = Pen {
        color: Some(pen.rgb()),
        ..pen.clone()
    };
    let style = SurfaceStyle {
        pen: &head_pen,
        mesh: None,
        lit: true,
    };
    for h in &heads {
        if let Some(s) = cone(&line, h, arrow.head_angle()) {
            let first = out.len();
            let mut curves = d.curves.get();
            seen |= surface_prims(&s, &style, d.frame, d.bias, d.guard, &mut curves, out)?;
            d.curves.set(curves);
            // A head keeps to its curve: it gets the curve's bias towards the viewer.
            out[first..].iter_mut().for_each(|(z, _)| *z -= d.bias);
        }
    }
    Ok(seen)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::Join;

    fn straight2(len: f64) -> (Path2, Polyline) {
        let g = Path2::from_nodes(vec![Vec2::ZERO, Vec2::new(len, 0.0)], Join::Straight);
        let line = Polyline::new(vec![Vec3::ZERO, Vec3::new(len, 0.0, 0.0)]);
        (g, line)
    }

    fn area(pts: &[Vec2]) -> f64 {
        let n = pts.len();
        (0..n)
            .map(|i| pts[i].cross(pts[(i + 1) % n]))
            .sum::<f64>()
            .abs()
            / 2.0
    }

    #[test]
    fn a_head_on_a_straight_line_is_a_triangle_of_its_length_and_angle() {
        let (g, line) = straight2(100.0);
        let m = Measured::new2(&g);
        let h = place(&ArrowSpec::end(), &m, &line, 7.5);
        assert_eq!(h.len(), 1);
        assert_eq!((h[0].tip, h[0].len, h[0].forwards), (100.0, 7.5, true));
        let pts = outline2(&line, &h[0], 15.0).unwrap();
        // Tip at the end, base 7.5 behind, half-width 7.5 tan 15°: area len² tan 15°.
        assert_eq!(pts[0], Vec2::new(100.0, 0.0));
        let want = 7.5 * 7.5 * 15f64.to_radians().tan();
        assert!((area(&pts) - want).abs() < 1e-9 * want, "{}", area(&pts));
        let xmin = pts.iter().map(|p| p.x).fold(f64::INFINITY, f64::min);
        assert!((xmin - 92.5).abs() < 1e-9);
    }

    #[test]
    fn heads_are_placed_and_limited_as_asymptote_places_them() {
        let (g, line) = straight2(100.0);
        let m = Measured::new2(&g);
        let spec = |kind| ArrowSpec::new(kind, 0.0);
        // MidArrow: the head centred on the middle, its tip half a head beyond it.
        let mid = place(&spec(Arrow::Mid), &m, &line, 10.0);
        assert_eq!((mid[0].tip, mid[0].len), (55.0, 10.0));
        // BeginArrow points back from the start.
        let begin = place(&spec(Arrow::Begin), &m, &line, 10.0);
        assert_eq!((begin[0].tip, begin[0].forwards), (0.0, false));
        assert_eq!(begin[0].body(), (0.0, 10.0));
        // A head at most half the path; two heads a third each.
        assert_eq!(place(&spec(Arrow::End), &m, &line, 80.0)[0].len, 50.0);
        let both = place(&spec(Arrow::Both), &m, &line, 80.0);
        assert!(both.iter().all(|h| (h.len - 100.0 / 3.0).abs() < 1e-12));
        // position = Relative(0.3): at 30, and at most half of the 30 behind it.
        let at = ArrowSpec {
            position: Some(Position::relative(0.3)),
            ..ArrowSpec::end()
        };
        assert_eq!(place(&at, &m, &line, 20.0)[0], {
            Placed {
                tip: 30.0,
                len: 15.0,
                forwards: true,
            }
        });
        // A node time: the middle of the second of two equal segments.
        let g2 = Path2::from_nodes(
            vec![Vec2::ZERO, Vec2::new(50.0, 0.0), Vec2::new(100.0, 0.0)],
            Join::Straight,
        );
        let at_time = ArrowSpec {
            position: Some(Position::time(1.5)),
            ..ArrowSpec::end()
        };
        let h = place(&at_time, &Measured::new2(&g2), &line, 5.0);
        assert!((h[0].tip - 75.0).abs() < 1e-9);
    }

    #[test]
    fn mid_arrow_is_centred_on_the_arc_length_middle_of_a_curve() {
        let g = Path2::from_nodes(
            vec![
                Vec2::new(-1.0, 0.0),
                Vec2::new(0.0, 1.0),
                Vec2::new(1.0, 0.0),
            ],
            Join::Smooth,
        );
        let guard = Guard::unbounded(crate::guard::InterruptHandle::default());
        let pts = flatten2(&g, &guard).unwrap();
        let line = Polyline::new(pts.iter().map(|p| Vec3::new(p.x, p.y, 0.0)).collect());
        let m = Measured::new2(&g);
        let h = place(&ArrowSpec::new(Arrow::Mid, 0.0), &m, &line, 0.2)[0];
        // The tip half a head past the middle, by the exact arc length.
        let want = m.point(m.arctime(0.5 * m.arclength() + 0.1)).unwrap();
        let tip = line.at(h.tip).unwrap();
        assert!((tip - want).norm() < 1e-3, "{tip:?} vs {want:?}");
        // And its base half a head before it.
        let base = line.at(h.tip - h.len).unwrap();
        let want = m.point(m.arctime(0.5 * m.arclength() - 0.1)).unwrap();
        assert!((base - want).norm() < 1e-3, "{base:?} vs {want:?}");
    }

    #[test]
    fn a_head_on_a_curve_is_asymptotes_default_head() {
        // asy 2.85: for g = (0,0)..(100,120)..(200,0) and h = DefaultHead.head(g, EndPoint,
        // currentpen, size, angle), the area of h (shoelace over 4000 points of it) and its
        // bounding box min(h), max(h).
        let asy = [
            (15.0, 30.0, 248.642, (193.049, 209.373, 30.813)),
            (15.0, 15.0, 61.351, (197.590, 205.747, 15.043)),
            (30.0, 30.0, 556.184, (183.490, 219.795, 31.992)),
            (30.0, 15.0, 134.752, (192.829, 210.721, 15.214)),
        ];
        let g = Path2::from_nodes(
            vec![Vec2::ZERO, Vec2::new(100.0, 120.0), Vec2::new(200.0, 0.0)],
            Join::Smooth,
        );
        let guard = Guard::unbounded(crate::guard::InterruptHandle::default());
        let pts = flatten2(&g, &guard).unwrap();
        let line = Polyline::new(pts.iter().map(|p| Vec3::new(p.x, p.y, 0.0)).collect());
        let m = Measured::new2(&g);
        for (angle, size, want_area, (xmin, xmax, ymax)) in asy {
            let h = place(&ArrowSpec::end(), &m, &line, size)[0];
            let pts = outline2(&line, &h, angle).unwrap();
            let a = area(&pts);
            assert!(
                (a / want_area - 1.0).abs() < 0.015,
                "{angle}° {size}: {a} vs {want_area}"
            );
            let lo = pts.iter().map(|p| p.x).fold(f64::INFINITY, f64::min);
            let hi = pts.iter().map(|p| p.x).fold(f64::NEG_INFINITY, f64::max);
            let top = pts.iter().map(|p| p.y).fold(f64::NEG_INFINITY, f64::max);
            for (got, want) in [(lo, xmin), (hi, xmax), (top, ymax)] {
                assert!((got - want).abs() < 0.5, "{angle}° {size}: {got} vs {want}");
            }
        }
    }

    #[test]
    fn the_line_is_cut_under_the_heads() {
        let line = Polyline::new(vec![Vec3::ZERO, Vec3::new(10.0, 0.0, 0.0)]);
        let kept = line.without(&[(8.0, 10.0)]);
        assert_eq!(kept.len(), 4);
        assert_eq!(kept[1], Vec3::new(8.0, 0.0, 0.0));
        assert!(kept[2].x.is_nan());
        let kept = line.without(&[(4.0, 6.0)]);
        let xs: Vec<f64> = kept.iter().map(|p| p.x).collect();
        assert_eq!(xs[..2], [0.0, 4.0]);
        assert_eq!(xs[3..], [6.0, 10.0]);
    }

    #[test]
    fn a_cone_has_its_apex_at_the_tip_and_its_axis_along_the_path() {
        // A quarter circle in the xy plane, ending at (0, 1, 0) heading in -x.
        let n = 200;
        let pts: Vec<Vec3> = (0..=n)
            .map(|i| {
                let t = std::f64::consts::FRAC_PI_2 * i as f64 / n as f64;
                Vec3::new(t.cos(), t.sin(), 0.0)
            })
            .collect();
        let line = Polyline::new(pts);
        let h = Placed {
            tip: line.length(),
            len: 0.1,
            forwards: true,
        };
        let s = cone(&line, &h, 15.0).unwrap();
        let row = |i: usize| &s.points[i * (s.nv + 1)..(i + 1) * (s.nv + 1)];
        // The apex ring is the tip.
        assert!(row(0).iter().all(|p| (*p - Vec3::Y).norm() < 1e-12));
        // The base ring: centred on the path 0.1 behind the tip, radius 0.1 tan 15°,
        // square to the path there.
        let base = row(s.nu - 1);
        let centre = base.iter().take(s.nv).fold(Vec3::ZERO, |a, &p| a + p) / s.nv as f64;
        let want = Vec3::new(0.1f64.sin(), 0.1f64.cos(), 0.0);
        assert!((centre - want).norm() < 1e-4, "{centre:?}");
        let tangent = Vec3::new(-(0.1f64.cos()), 0.1f64.sin(), 0.0);
        for p in base {
            let r = *p - centre;
            assert!((r.norm() - 0.1 * 15f64.to_radians().tan()).abs() < 1e-4);
            assert!(r.dot(tangent).abs() < 1e-3, "{}", r.dot(tangent));
        }
        // And closed by the base's centre.
        assert!(row(s.nu).iter().all(|p| (*p - base[0]).norm() < 0.1));
    }
}
