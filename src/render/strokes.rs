//! Strokes as one path. Curves reach the painter cut into short pieces, each with its own
//! depth; stroked one by one, neighbouring pieces overlap at their round caps and a thick or
//! translucent line darkens there ("beads"). This pass joins the pieces again wherever the
//! painter's order allows: a piece moves to the next piece of its curve when everything
//! painted between them commutes with it (it touches none of the same pixels, or it is of the
//! same colour, for which source-over is symmetric), so the picture is the one the depth
//! order paints. A curve stays split only where something of another colour, painted
//! between two of its pieces, overlaps them: there the pieces are runs that know their
//! neighbours, which the painter strokes seamlessly (see `raster::stroke_run`).

use super::raster::Fit;
use super::scene::{Prim, Rgba, StrokeStyle};
use super::RenderError;
use crate::algebra::Vec2;
use crate::guard::Guard;
use std::collections::HashMap;

/// An axis-aligned box in pixels: x0, y0, x1, y1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PxBox([f64; 4]);

impl PxBox {
    /// A box that meets every other (what cannot be bounded commutes with nothing).
    const ALL: PxBox = PxBox([
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    ]);

    fn around(pts: impl IntoIterator<Item = Vec2>, pad: f64) -> PxBox {
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for p in pts {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return PxBox::ALL;
            }
            b = [b[0].min(p.x), b[1].min(p.y), b[2].max(p.x), b[3].max(p.y)];
        }
        if !pad.is_finite() {
            return PxBox::ALL;
        }
        PxBox([b[0] - pad, b[1] - pad, b[2] + pad, b[3] + pad])
    }

    fn union(self, o: PxBox) -> PxBox {
        let (a, b) = (self.0, o.0);
        PxBox([
            a[0].min(b[0]),
            a[1].min(b[1]),
            a[2].max(b[2]),
            a[3].max(b[3]),
        ])
    }

    fn meets(self, o: PxBox) -> bool {
        let (a, b) = (self.0, o.0);
        a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
    }
}

/// The half width in pixels of the ink of a line of `width` bp (anti-aliasing included).
pub(crate) fn ink_half_width(width: f64, f: &Fit) -> f64 {
    width.max(0.0) * f.k / 2.0 + 1.5
}

/// The pixels a primitive may touch, and its one colour.
fn footprint(p: &Prim, f: &Fit) -> (PxBox, Rgba) {
    match p {
        Prim::Face { pts, fill, .. } => (PxBox::around(pts.iter().map(|&q| f.px(q)), 1.5), *fill),
        Prim::Line { pts, style, .. } => (
            PxBox::around(pts.iter().map(|&q| f.px(q)), ink_half_width(style.width, f)),
            style.color,
        ),
        Prim::Dot {
            at, radius, color, ..
        } => (
            PxBox::around([f.px(*at)], radius.max(0.3) * f.k + 1.5),
            *color,
        ),
        // A label's glyphs may reach beyond its box; it commutes only by colour.
        Prim::Label { color, .. } => (PxBox::ALL, *color),
        // A clip commutes with nothing (see `movable`); the colour is not used.
        Prim::Clip { .. } => (
            PxBox::ALL,
            Rgba {
                c: crate::render::Rgb {
                    r: 0.0,
                    g: 0.0,
                    b: 0.0,
                },
                a: 0.0,
            },
        ),
    }
}

/// Whether two paintings give the same pixels in either order.
fn commute(a: (PxBox, Rgba), b: (PxBox, Rgba)) -> bool {
    a.1 == b.1 || !a.0.meets(b.0)
}

/// Consecutive pieces of one curve, stroked as one path. `before` and `after` are the runs of
/// the same curve that end where this one starts and start where it ends (painted at other
/// times, because something between overlaps): the stroke is continued into them so that
/// the joint looks as if the curve were stroked whole.
pub(crate) struct Run<'a> {
    /// The points in user coordinates.
    pub pts: Vec<Vec2>,
    /// Their depths (empty for a 2-D curve).
    pub z: Vec<f64>,
    pub style: &'a StrokeStyle,
    /// Arc length (user units) at the first point.
    pub phase: f64,
    pub before: Option<usize>,
    pub after: Option<usize>,
    curve: usize,
    first: usize,
    last: usize,
    footprint: (PxBox, Rgba),
    /// Where in the painting order it is painted (the slot of its latest piece).
    slot: usize,
    /// Joined into another run.
    dead: bool,
}

/// Whether run `r` may be painted at slot `i` instead of where it is: everything painted
/// between commutes with it (within the budget of tests).
fn movable(runs: &[Run], slots: &[Slot], r: usize, i: usize, f: &Fit, budget: &mut usize) -> bool {
    let run = &runs[r];
    let gap = i - run.slot;
    if gap > MAX_GAP || *budget < gap {
        return false;
    }
    *budget -= gap;
    slots[run.slot + 1..i].iter().all(|s| match *s {
        Slot::Empty => true,
        Slot::Prim(Prim::Clip { .. }) => false,
        Slot::Prim(p) => commute(run.footprint, footprint(p, f)),
        Slot::Run(o) => commute(run.footprint, runs[o].footprint),
    })
}

/// One painting step: a primitive as it is, or a run of joined pieces.
#[derive(Clone, Copy)]
pub(crate) enum Op<'a> {
    Prim(&'a Prim),
    Run(usize),
}

/// The painting order with its runs.
pub(crate) struct Plan<'a> {
    pub ops: Vec<Op<'a>>,
    pub runs: Vec<Run<'a>>,
}

/// The most primitives a piece may move past to join its curve.
const MAX_GAP: usize = 4096;
/// Commutation tests allowed per primitive, on average (a huge surface with a mesh would
/// otherwise test millions of faces for each mesh edge): beyond, pieces stay as they are.
const TESTS_PER_PRIM: usize = 64;

#[derive(Clone, Copy)]
enum Slot<'a> {
    Empty,
    Prim(&'a Prim),
    Run(usize),
}

/// The painting order of `prims3` then `prims2` with the pieces of each curve joined where
/// the order allows.
pub(crate) fn plan<'a>(
    prims3: &'a [Prim],
    prims2: &'a [Prim],
    f: &Fit,
    guard: &Guard,
) -> Result<Plan<'a>, RenderError> {
    let n = prims3.len() + prims2.len();
    guard.reserve(n.saturating_mul(2 * std::mem::size_of::<Slot>()))?;
    let mut slots: Vec<Slot> = Vec::with_capacity(n);
    let mut runs: Vec<Run> = Vec::new();
    // Runs by the piece they would take next at their end (and at their start).
    let mut by_next: HashMap<(usize, usize), usize> = HashMap::new();
    let mut by_prev: HashMap<(usize, usize), usize> = HashMap::new();
    let mut budget = TESTS_PER_PRIM.saturating_mul(n).max(1 << 16);
    for (i, prim) in prims3.iter().chain(prims2).enumerate() {
        if i % 4096 == 0 {
            guard.check()?;
        }
        let Prim::Line {
            pts,
            style,
            phase,
            piece: Some(piece),
            z,
        } = prim
        else {
            slots.push(Slot::Prim(prim));
            continue;
        };
        if pts.len() < 2 {
            slots.push(Slot::Prim(prim));
            continue;
        }
        let print = footprint(prim, f);
        let key = (piece.curve, piece.index);
        let fits = |r: usize, runs: &[Run]| runs[r].footprint.1 == print.1;
        let append = by_next
            .get(&key)
            .copied()
            .filter(|&r| fits(r, &runs) && runs[r].pts.last() == pts.first());
        let prepend = by_prev
            .get(&key)
            .copied()
            .filter(|&r| fits(r, &runs) && runs[r].pts.first() == pts.last());
        let r = if let Some(r) = append.filter(|&r| movable(&runs, &slots, r, i, f, &mut budget)) {
            let run = &mut runs[r];
            run.pts.extend_from_slice(&pts[1..]);
            run.z.extend_from_slice(tail(z));
            run.last = piece.index;
            by_next.remove(&key);
            by_next.insert((piece.curve, piece.index + 1), r);
            r
        } else if let Some(r) = prepend.filter(|&r| movable(&runs, &slots, r, i, f, &mut budget)) {
            let run = &mut runs[r];
            let mut joined = pts.clone();
            joined.extend_from_slice(&run.pts[1..]);
            run.pts = joined;
            let mut joined_z = z.clone();
            joined_z.extend_from_slice(tail(&run.z));
            run.z = joined_z;
            run.phase = *phase;
            run.first = piece.index;
            by_prev.remove(&key);
            if let Some(prev) = piece.index.checked_sub(1) {
                by_prev.insert((piece.curve, prev), r);
            }
            r
        } else {
            guard.reserve(std::mem::size_of::<Run>() + pts.len() * 16)?;
            runs.push(Run {
                pts: pts.clone(),
                z: z.clone(),
                style,
                phase: *phase,
                before: None,
                after: None,
                curve: piece.curve,
                first: piece.index,
                last: piece.index,
                footprint: print,
                slot: i,
                dead: false,
            });
            let r = runs.len() - 1;
            by_next.insert((piece.curve, piece.index + 1), r);
            if let Some(prev) = piece.index.checked_sub(1) {
                by_prev.insert((piece.curve, prev), r);
            }
            r
        };
        // The run is painted here now.
        let run = &mut runs[r];
        if run.slot != i {
            slots[run.slot] = Slot::Empty;
            run.slot = i;
            run.footprint.0 = run.footprint.0.union(print.0);
        }
        slots.push(Slot::Run(r));
        // The runs it now meets along the curve (painted earlier) join it if they may move
        // here too: a curve whose pieces the order shuffles still becomes one path.
        for ahead in [true, false] {
            let key = if ahead {
                (piece.curve, runs[r].last)
            } else {
                (piece.curve, runs[r].first)
            };
            let found = if ahead {
                by_prev.get(&key)
            } else {
                by_next.get(&key)
            };
            let Some(o) = found.copied().filter(|&o| o != r && fits(o, &runs)) else {
                continue;
            };
            let meets = if ahead {
                runs[r].pts.last() == runs[o].pts.first()
            } else {
                runs[o].pts.last() == runs[r].pts.first()
            };
            if !meets || !movable(&runs, &slots, o, i, f, &mut budget) {
                continue;
            }
            slots[runs[o].slot] = Slot::Empty;
            let other = std::mem::take(&mut runs[o].pts);
            let other_z = std::mem::take(&mut runs[o].z);
            runs[o].dead = true;
            let (o_first, o_last, o_phase, o_print) = {
                let o = &runs[o];
                (o.first, o.last, o.phase, o.footprint.0)
            };
            let run = &mut runs[r];
            run.footprint.0 = run.footprint.0.union(o_print);
            if ahead {
                run.pts.extend_from_slice(&other[1..]);
                run.z.extend_from_slice(tail(&other_z));
                by_prev.remove(&key);
                by_next.remove(&(piece.curve, run.last + 1));
                run.last = o_last;
                by_next.insert((piece.curve, o_last + 1), r);
            } else {
                let mut joined = other;
                joined.extend_from_slice(&run.pts[1..]);
                run.pts = joined;
                let mut joined_z = other_z;
                joined_z.extend_from_slice(tail(&run.z));
                run.z = joined_z;
                by_next.remove(&key);
                if let Some(prev) = run.first.checked_sub(1) {
                    by_prev.remove(&(piece.curve, prev));
                }
                run.first = o_first;
                run.phase = o_phase;
                if let Some(prev) = o_first.checked_sub(1) {
                    by_prev.insert((piece.curve, prev), r);
                }
            }
        }
    }
    link_neighbours(&mut runs);
    let ops = slots
        .into_iter()
        .filter_map(|s| match s {
            Slot::Empty => None,
            Slot::Prim(p) => Some(Op::Prim(p)),
            Slot::Run(r) => Some(Op::Run(r)),
        })
        .collect();
    Ok(Plan { ops, runs })
}

/// All but the first of a polyline's depths (none if it has none).
fn tail(z: &[f64]) -> &[f64] {
    z.get(1..).unwrap_or(&[])
}

/// Each run's neighbours along its curve: the runs that end where it starts and start where
/// it ends.
fn link_neighbours(runs: &mut [Run]) {
    let starts: HashMap<(usize, usize), usize> = runs
        .iter()
        .enumerate()
        .filter(|(_, run)| !run.dead)
        .map(|(r, run)| ((run.curve, run.first), r))
        .collect();
    for r in 0..runs.len() {
        if runs[r].dead {
            continue;
        }
        let (curve, last) = (runs[r].curve, runs[r].last);
        if let Some(&next) = starts.get(&(curve, last + 1)) {
            if runs[next].pts.first() == runs[r].pts.last() && runs[next].style == runs[r].style {
                runs[r].after = Some(next);
                runs[next].before = Some(r);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guard::InterruptHandle;
    use crate::render::pen::Rgb;
    use crate::render::scene::Piece;

    fn color(g: f64) -> Rgba {
        Rgba {
            c: Rgb::gray(g),
            a: 1.0,
        }
    }

    fn piece(curve: usize, index: usize, from: Vec2, to: Vec2, g: f64) -> Prim {
        Prim::Line {
            z: Vec::new(),
            pts: vec![from, to],
            style: StrokeStyle {
                color: color(g),
                width: 1.0,
                dash: None,
            },
            phase: 0.0,
            piece: Some(Piece { curve, index }),
        }
    }

    fn face(at: Vec2, g: f64) -> Prim {
        let d = Vec2::new(1.0, 1.0);
        Prim::Face {
            z: Vec::new(),
            pts: vec![at - d, at + Vec2::new(1.0, -1.0), at + d],
            fill: color(g),
        }
    }

    /// Each run's neighbours before and after it.
    type Links = Vec<(Option<usize>, Option<usize>)>;

    fn plan_of(prims: &[Prim]) -> (Vec<String>, Links) {
        let guard = Guard::unbounded(InterruptHandle::default());
        let fit = Fit::unit();
        let plan = plan(prims, &[], &fit, &guard).unwrap();
        let ops = plan
            .ops
            .iter()
            .map(|op| match op {
                Op::Prim(Prim::Face { .. }) => "face".to_string(),
                Op::Prim(_) => "prim".to_string(),
                Op::Run(r) => format!("run{}", plan.runs[*r].pts.len()),
            })
            .collect();
        let links = plan.runs.iter().map(|r| (r.before, r.after)).collect();
        (ops, links)
    }

    #[test]
    fn pieces_join_past_what_they_do_not_touch_and_stay_split_where_it_overlaps() {
        let p = |x: f64| Vec2::new(x, 0.0);
        // A face far away, between two pieces: they join (three points, one run).
        let far = [
            piece(1, 1, p(0.0), p(10.0), 0.0),
            face(Vec2::new(5.0, 50.0), 0.5),
            piece(1, 2, p(10.0), p(20.0), 0.0),
        ];
        assert_eq!(plan_of(&far).0, ["face", "run3"]);
        // A face over the joint, of another colour: two runs that know each other.
        let over = [
            piece(1, 1, p(0.0), p(10.0), 0.0),
            face(Vec2::new(10.0, 0.0), 0.5),
            piece(1, 2, p(10.0), p(20.0), 0.0),
        ];
        let (ops, links) = plan_of(&over);
        assert_eq!(ops, ["run2", "face", "run2"]);
        assert_eq!(links, [(None, Some(1)), (Some(0), None)]);
        // Of the same colour it commutes: one run.
        let same = [
            piece(1, 1, p(0.0), p(10.0), 0.0),
            face(Vec2::new(10.0, 0.0), 0.0),
            piece(1, 2, p(10.0), p(20.0), 0.0),
        ];
        assert_eq!(plan_of(&same).0, ["face", "run3"]);
        // Pieces in reverse order join at the front; other curves' pieces do not join.
        let reverse = [
            piece(1, 2, p(10.0), p(20.0), 0.0),
            piece(2, 1, p(20.0), p(30.0), 0.0),
            piece(1, 1, p(0.0), p(10.0), 0.0),
        ];
        assert_eq!(plan_of(&reverse).0, ["run2", "run3"]);
        // Pieces that do not meet end to start stay apart (a run's gap).
        let gap = [
            piece(1, 1, p(0.0), p(10.0), 0.0),
            piece(1, 2, p(11.0), p(20.0), 0.0),
        ];
        assert_eq!(
            plan_of(&gap),
            (vec!["run2".into(), "run2".into()], vec![(None, None); 2])
        );
    }
}
