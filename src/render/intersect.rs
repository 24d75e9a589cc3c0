//! `intersectionpoints(p, q)`: where two 2-D paths cross, in the order of p's time, each point
//! once. Every pair of Bézier segments whose bounding boxes meet is split in halves until
//! both pieces are flat; the flat pieces' chords are intersected and a curved crossing is then
//! refined by Newton's method on B_p(t) = B_q(s). Collinear chords that overlap give the ends
//! of their overlap (as asy gives a finite list where paths share a piece).

use super::path::Cubic2;
use super::shapes::bezier;
use crate::algebra::Vec2;

/// Splits of a segment pair before its pieces are taken as they are (2^-24 of its length).
const MAX_DEPTH: u32 = 24;

/// Crossings found (before those at one place are merged) beyond which the search stops:
/// paths that share a curved piece meet all along it.
pub const MAX_CROSSINGS: usize = 100_000;

/// Why a search stopped: the caller's budget, or more than [`MAX_CROSSINGS`] crossings.
#[derive(Debug)]
pub enum Halt<E> {
    Budget(E),
    TooMany,
}

/// A crossing: the time along p (its segment index plus the parameter) and the point.
#[derive(Clone, Copy, Debug)]
struct Crossing {
    t: f64,
    at: Vec2,
}

/// The crossing points of the paths of `p` and `q` (cubic segments; `p_cyclic` for the time
/// wrap-around of p), in the order of p's time, points closer than a fuzz of the pictures'
/// size counted once. `step(n)` is told the work done on each segment pair (pieces compared;
/// for the caller's budget), and its error stops the search.
pub fn intersection_points<E>(
    p: &[Cubic2],
    q: &[Cubic2],
    mut step: impl FnMut(u64) -> Result<(), E>,
) -> Result<Vec<Vec2>, Halt<E>> {
    let scale = p
        .iter()
        .chain(q)
        .flatten()
        .map(|v| v.x.abs().max(v.y.abs()))
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let fuzz = 1e-9 * scale;
    let mut found: Vec<Crossing> = Vec::new();
    for (i, a) in p.iter().enumerate() {
        for b in q {
            let mut work = 1;
            if boxes_meet(a, b, fuzz) {
                let mut report = |u, at| {
                    found.push(Crossing {
                        t: i as f64 + u,
                        at,
                    })
                };
                let (pa, pb) = (Piece::whole(a), Piece::whole(b));
                pieces(&pa, &pb, 0, fuzz, &mut work, &mut report);
            }
            step(work).map_err(Halt::Budget)?;
            if found.len() > MAX_CROSSINGS {
                return Err(Halt::TooMany);
            }
        }
    }
    found.sort_by(|x, y| x.t.total_cmp(&y.t));
    // Each point once: those kept are filed in a grid of cells as wide as the merging
    // distance, so that a point is compared only with those in the cells around it.
    let near = 16.0 * fuzz;
    let cell = |v: Vec2| ((v.x / near).floor() as i64, (v.y / near).floor() as i64);
    let mut grid: std::collections::HashMap<(i64, i64), Vec<Vec2>> = Default::default();
    let mut out: Vec<Vec2> = Vec::new();
    for c in found {
        let (cx, cy) = cell(c.at);
        let seen = (-1..=1).any(|dx| {
            (-1..=1).any(|dy| {
                grid.get(&(cx + dx, cy + dy))
                    .is_some_and(|v| v.iter().any(|&o| (o - c.at).norm() <= near))
            })
        });
        if !seen {
            grid.entry((cx, cy)).or_default().push(c.at);
            out.push(c.at);
        }
    }
    Ok(out)
}

fn bbox(c: &Cubic2) -> (Vec2, Vec2) {
    let lo = Vec2::new(
        c.iter().map(|v| v.x).fold(f64::INFINITY, f64::min),
        c.iter().map(|v| v.y).fold(f64::INFINITY, f64::min),
    );
    let hi = Vec2::new(
        c.iter().map(|v| v.x).fold(f64::NEG_INFINITY, f64::max),
        c.iter().map(|v| v.y).fold(f64::NEG_INFINITY, f64::max),
    );
    (lo, hi)
}

fn boxes_meet(a: &Cubic2, b: &Cubic2, fuzz: f64) -> bool {
    let ((alo, ahi), (blo, bhi)) = (bbox(a), bbox(b));
    alo.x <= bhi.x + fuzz && blo.x <= ahi.x + fuzz && alo.y <= bhi.y + fuzz && blo.y <= ahi.y + fuzz
}

/// Whether the control points lie within `tol` of the chord.
fn flat(c: &Cubic2, tol: f64) -> bool {
    let d = c[3] - c[0];
    let n = d.norm();
    if n == 0.0 {
        return (c[1] - c[0]).norm() <= tol && (c[2] - c[0]).norm() <= tol;
    }
    let off = |v: Vec2| (v - c[0]).cross(d).abs() / n;
    // Controls beyond the ends would make the chord's parameter a poor guess.
    let along = |v: Vec2| (v - c[0]).dot(d) / (n * n);
    off(c[1]) <= tol
        && off(c[2]) <= tol
        && (-0.01..=1.01).contains(&along(c[1]))
        && (-0.01..=1.01).contains(&along(c[2]))
}

fn halves(c: &Cubic2) -> (Cubic2, Cubic2) {
    let m = |a: Vec2, b: Vec2| (a + b) * 0.5;
    let (ab, bc, cd) = (m(c[0], c[1]), m(c[1], c[2]), m(c[2], c[3]));
    let (abc, bcd) = (m(ab, bc), m(bc, cd));
    let mid = m(abc, bcd);
    ([c[0], ab, abc, mid], [mid, bcd, cd, c[3]])
}

/// A piece of a segment: its Bézier points and the parameters of the segment it spans.
struct Piece {
    c: Cubic2,
    range: (f64, f64),
}

impl Piece {
    fn whole(c: &Cubic2) -> Piece {
        Piece {
            c: *c,
            range: (0.0, 1.0),
        }
    }
    fn halves(&self) -> [Piece; 2] {
        let (l, r) = halves(&self.c);
        let (a, b) = self.range;
        let mid = 0.5 * (a + b);
        [
            Piece {
                c: l,
                range: (a, mid),
            },
            Piece {
                c: r,
                range: (mid, b),
            },
        ]
    }
}

/// The crossings of the pieces `a` (of p's segment) and `b` (of q's), reported as (parameter
/// on p's segment, point); `work` counts the pairs of pieces compared.
fn pieces(
    a: &Piece,
    b: &Piece,
    depth: u32,
    fuzz: f64,
    work: &mut u64,
    report: &mut impl FnMut(f64, Vec2),
) {
    *work += 1;
    if !boxes_meet(&a.c, &b.c, fuzz) {
        return;
    }
    // Flat to a thousandth of the fuzz's multiple: Newton's method finishes the job.
    let tol = 1e3 * fuzz;
    let (fa, fb) = (flat(&a.c, tol), flat(&b.c, tol));
    if (fa && fb) || depth >= MAX_DEPTH {
        for (u, v) in chord_crossings(a.c[0], a.c[3], b.c[0], b.c[3], fuzz) {
            let (t, _) = refine(&a.c, &b.c, u, v);
            let (r0, r1) = a.range;
            report(r0 + (r1 - r0) * t, bezier(&a.c, t));
        }
        return;
    }
    // Split the one that is not flat (or both).
    match (fa, fb) {
        (true, false) => {
            for h in b.halves() {
                pieces(a, &h, depth + 1, fuzz, work, report);
            }
        }
        (false, true) => {
            for h in a.halves() {
                pieces(&h, b, depth + 1, fuzz, work, report);
            }
        }
        _ => {
            let bh = b.halves();
            for ha in a.halves() {
                for hb in &bh {
                    pieces(&ha, hb, depth + 1, fuzz, work, report);
                }
            }
        }
    }
}

/// Where the segments a0a1 and b0b1 meet, as parameters (u on a, v on b), ends included to
/// within `fuzz`; for collinear overlapping segments, the ends of the overlap.
fn chord_crossings(a0: Vec2, a1: Vec2, b0: Vec2, b1: Vec2, fuzz: f64) -> Vec<(f64, f64)> {
    let (da, db) = (a1 - a0, b1 - b0);
    // A piece that is a point (a one-point path) meets the other where it lies on it.
    let nearest = |p: Vec2, c0: Vec2, d: Vec2| {
        let n = d.norm_squared();
        let v = if n > 0.0 {
            ((p - c0).dot(d) / n).clamp(0.0, 1.0)
        } else {
            0.0
        };
        ((c0 + d * v - p).norm() <= fuzz).then_some(v)
    };
    if da == Vec2::ZERO && db == Vec2::ZERO {
        // Two points do not meet, even at one place: asy 2.85 finds nothing there.
        return Vec::new();
    }
    if da == Vec2::ZERO {
        return nearest(a0, b0, db).map(|v| (0.0, v)).into_iter().collect();
    }
    if db == Vec2::ZERO {
        return nearest(b0, a0, da).map(|u| (u, 0.0)).into_iter().collect();
    }
    let den = da.cross(db);
    let (la, lb) = (da.norm(), db.norm());
    let w = b0 - a0;
    if den.abs() > 1e-12 * la * lb {
        let u = w.cross(db) / den;
        let v = w.cross(da) / den;
        let (eu, ev) = (fuzz / la, fuzz / lb);
        if (-eu..=1.0 + eu).contains(&u) && (-ev..=1.0 + ev).contains(&v) {
            return vec![(u.clamp(0.0, 1.0), v.clamp(0.0, 1.0))];
        }
        return Vec::new();
    }
    // Parallel: collinear only if b0 lies on a's line.
    if w.cross(da).abs() / la > fuzz {
        return Vec::new();
    }
    let on_a = |p: Vec2| (p - a0).dot(da) / (la * la);
    let on_b = |p: Vec2| (p - b0).dot(db) / (lb * lb);
    let (s0, s1) = (on_a(b0), on_a(b1));
    let (lo, hi) = (s0.min(s1).max(0.0), s0.max(s1).min(1.0));
    if lo > hi + fuzz / la {
        return Vec::new();
    }
    let mut out = vec![(lo, on_b(a0 + da * lo).clamp(0.0, 1.0))];
    if hi > lo {
        out.push((hi, on_b(a0 + da * hi).clamp(0.0, 1.0)));
    }
    out
}

/// Newton's method on a(t) − b(s) = 0 from (t, s), kept when it converges inside [0, 1]².
fn refine(a: &Cubic2, b: &Cubic2, t0: f64, s0: f64) -> (f64, f64) {
    let d = |c: &Cubic2, t: f64| {
        let s = 1.0 - t;
        (c[1] - c[0]) * (3.0 * s * s)
            + (c[2] - c[1]) * (6.0 * s * t)
            + (c[3] - c[2]) * (3.0 * t * t)
    };
    let (mut t, mut s) = (t0, s0);
    for _ in 0..8 {
        let f = bezier(a, t) - bezier(b, s);
        let (ja, jb) = (d(a, t), -d(b, s));
        let det = ja.cross(jb);
        if det.abs() < 1e-300 || !det.is_finite() {
            break;
        }
        let dt = f.cross(jb) / det;
        let ds = ja.cross(f) / det;
        let (nt, ns) = (t - dt, s - ds);
        if !(0.0..=1.0).contains(&nt) || !(0.0..=1.0).contains(&ns) {
            break;
        }
        (t, s) = (nt, ns);
        if dt.abs() < 1e-16 && ds.abs() < 1e-16 {
            break;
        }
    }
    // Only a better fit than the start is kept.
    let miss = |t: f64, s: f64| (bezier(a, t) - bezier(b, s)).norm();
    if miss(t, s) <= miss(t0, s0) {
        (t, s)
    } else {
        (t0, s0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::shapes;

    fn points(p: &super::super::Path2, q: &super::super::Path2) -> Vec<Vec2> {
        intersection_points::<()>(&p.to_cubics(), &q.to_cubics(), |_| Ok(())).unwrap()
    }

    /// Two unit circles a unit apart cross at (½, ±√3/2) on the true circles; on the Bézier
    /// circles asy finds (0.5, ±0.866217804…), the same to 1e-9.
    #[test]
    fn two_circles_cross_where_asy_finds() {
        let a = shapes::ellipse(Vec2::ZERO, 1.0, 1.0);
        let b = shapes::ellipse(Vec2::new(1.0, 0.0), 1.0, 1.0);
        let got = points(&a, &b);
        assert_eq!(got.len(), 2, "{got:?}");
        assert!((got[0] - Vec2::new(0.5, 0.866217804734496)).norm() < 1e-9);
        assert!((got[1] - Vec2::new(0.5, -0.866217804742943)).norm() < 1e-9);
        // Each is on both curves: as far from each centre as the Bézier circle is there.
        for z in got {
            let r0 = z.norm();
            let r1 = (z - Vec2::new(1.0, 0.0)).norm();
            assert!((r0 - r1).abs() < 1e-12);
        }
    }

    #[test]
    fn overlapping_segments_give_the_ends_of_the_overlap() {
        let a = super::super::Path2::from_nodes(
            vec![Vec2::ZERO, Vec2::new(2.0, 0.0)],
            super::super::Join::Straight,
        );
        let b = super::super::Path2::from_nodes(
            vec![Vec2::new(1.0, 0.0), Vec2::new(3.0, 0.0)],
            super::super::Join::Straight,
        );
        let got = points(&a, &b);
        assert_eq!(got, vec![Vec2::new(1.0, 0.0), Vec2::new(2.0, 0.0)]);
    }
}
