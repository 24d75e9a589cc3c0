//! graph's legends and markers, sized in bp and so drawn once the picture's scale is known
//! (with the axes, see `graph_axis.rs`): `draw(g, legend="…", marker=…)` entries,
//! `add(legend(), point(E), 20E, UnFill)` / `attach(…)` of the legend's frame laid out as
//! plain_markers.asy's `legend` lays it out, and marks at every node of a path.

use super::graph_axis::Scale;
use super::scene::LABEL_MARGIN;
use super::shapes::{box_path, map_points};
use super::{tex, ArrowSpec, Item2, Join, Path2, Pen, Picture};
use crate::algebra::Vec2;

/// plain_markers.asy's `legendlinelength`, `legendhskip` (= `legendvskip`) and
/// `legendmargin`.
pub const LEGEND_LINE: f64 = 50.0;
const LEGEND_SKIP: f64 = 1.2;
pub const LEGEND_MARGIN: f64 = 10.0;
/// What asy's label frames add to the text's box along each axis (bp).
const LABEL_PAD: f64 = 3.0;

/// graph's `filltype` as DQ has it: `NoFill` (draw the outline), `Fill` (fill with the
/// pen), `UnFill` (paint the box white before).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FillType {
    NoFill,
    Fill,
    UnFill,
}

impl std::fmt::Display for FillType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FillType::NoFill => "NoFill",
            FillType::Fill => "Fill",
            FillType::UnFill => "UnFill",
        })
    }
}

/// A `marker`: a path in bp drawn (or filled) with its pen at each node of a path.
#[derive(Clone, Debug, PartialEq)]
pub struct MarkerSpec {
    pub path: Path2,
    pub pen: Pen,
    pub fill: bool,
}

impl MarkerSpec {
    /// `nomarker`.
    pub fn none() -> Self {
        MarkerSpec {
            path: Path2::default(),
            pen: Pen::default(),
            fill: false,
        }
    }
}

impl LegendFrame {
    /// A frame with nothing in it.
    pub fn empty() -> Self {
        LegendFrame {
            entries: Vec::new(),
            perline: 1,
            margin: (LEGEND_MARGIN, LEGEND_MARGIN),
            line_length: LEGEND_LINE,
            pen: Pen::default(),
        }
    }
}

/// One entry of the legend: the label, the pen of its line, its marker.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    pub text: String,
    pub pen: Pen,
    pub marker: Option<MarkerSpec>,
}

/// `legend()`'s frame: the entries drawn so far, laid out `perline` to a row, boxed with
/// `pen` at the margins.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendFrame {
    pub entries: Vec<LegendEntry>,
    pub perline: usize,
    pub margin: (f64, f64),
    pub line_length: f64,
    pub pen: Pen,
}

/// A frame added to the picture at a user point, offset by `align` bp (its point toward
/// −align there, as asy's `add(frame, position, align)`).
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedFrame {
    pub frame: LegendFrame,
    pub at: Vec2,
    pub align: Vec2,
    pub fill: FillType,
}

/// Marks at points of the picture.
#[derive(Clone, Debug, PartialEq)]
pub struct Marks {
    pub at: Vec<Vec2>,
    pub marker: MarkerSpec,
}

/// `rectify(dir)`: a direction as the fraction across a box its point lies at.
fn rectify(d: Vec2) -> Vec2 {
    let m = d.x.abs().max(d.y.abs());
    if m == 0.0 {
        return Vec2::new(0.5, 0.5);
    }
    Vec2::new((d.x / m + 1.0) / 2.0, (d.y / m + 1.0) / 2.0)
}

/// The marker's path and fill at a user point.
fn mark_items(m: &MarkerSpec, at: Vec2, scale: Scale, out: &mut Vec<Item2>) {
    let g = map_points(&m.path, |p| at + scale.user(p));
    if m.fill && g.cyclic {
        out.push(Item2::Fill(g, m.pen.clone()));
    } else {
        out.push(Item2::Path(g, m.pen.clone(), ArrowSpec::NONE));
    }
}

/// What marks draw.
pub(super) fn marks_items(m: &Marks, scale: Scale) -> Vec<Item2> {
    let mut out = Vec::new();
    for &p in &m.at {
        mark_items(&m.marker, p, scale, &mut out);
    }
    out
}

/// An entry's extent in bp (legenditem): its line from (0, 0) to (L, 0), its label east of
/// (L, 0).
fn entry_size(e: &LegendEntry, line: f64, pen: &Pen) -> (f64, f64, f64) {
    let l = tex::layout(&e.text, pen.size());
    let h = l.ascent + l.descent + LABEL_PAD;
    let w = line + LABEL_MARGIN * pen.size() + l.width + LABEL_PAD;
    (w, h, l.width)
}

/// What a placed legend draws at `scale`.
pub(super) fn frame_items(f: &PlacedFrame, scale: Scale) -> Vec<Item2> {
    let lg = &f.frame;
    let mut out = Vec::new();
    if lg.entries.is_empty() {
        return out;
    }
    let line = lg
        .entries
        .iter()
        .fold(lg.line_length, |l, e| match &e.marker {
            // Room for a marker twice its width.
            Some(m) => l.max(2.0 * path_width(&m.path)),
            None => l,
        });
    let sizes: Vec<(f64, f64, f64)> = lg
        .entries
        .iter()
        .map(|e| entry_size(e, line, &lg.pen))
        .collect();
    let height = sizes.iter().map(|s| s.1).fold(0.0, f64::max);
    let width = sizes.iter().map(|s| s.0).fold(0.0, f64::max);
    let per = lg.perline.max(1);
    let origin = |i: usize| {
        Vec2::new(
            (i % per) as f64 * width * LEGEND_SKIP,
            -((i / per) as f64) * height * LEGEND_SKIP,
        )
    };
    // The frame's box in bp, the margins added.
    let rows = lg.entries.len().div_ceil(per);
    let cols = per.min(lg.entries.len());
    let lo = Vec2::new(
        -lg.margin.0,
        -((rows - 1) as f64) * height * LEGEND_SKIP - height / 2.0 - lg.margin.1,
    );
    let hi = Vec2::new(
        (cols - 1) as f64 * width * LEGEND_SKIP + width + lg.margin.0,
        height / 2.0 + lg.margin.1,
    );
    // asy's align(frame, align): the frame's point toward −align goes to `align` bp off.
    let r = rectify(-f.align);
    let anchor = Vec2::new(lo.x + r.x * (hi.x - lo.x), lo.y + r.y * (hi.y - lo.y));
    let offset = f.align - anchor;
    let to_user = |p: Vec2| f.at + scale.user(p + offset);
    let border = map_points(&box_path(lo, hi), to_user);
    if f.fill == FillType::UnFill {
        out.push(Item2::Fill(
            border.clone(),
            Pen::color(super::Rgb::gray(1.0)),
        ));
    }
    for (i, e) in lg.entries.iter().enumerate() {
        let o = origin(i);
        if e.pen.visible() {
            let g = Path2::from_nodes(
                vec![to_user(o), to_user(o + Vec2::new(line, 0.0))],
                Join::Straight,
            );
            out.push(Item2::Path(g, e.pen.clone(), ArrowSpec::NONE));
        }
        if let Some(m) = &e.marker {
            mark_items(m, to_user(o + Vec2::new(line / 2.0, 0.0)), scale, &mut out);
        }
        out.push(Item2::Label(
            e.text.clone(),
            to_user(o + Vec2::new(line, 0.0)),
            Vec2::new(1.0, 0.0),
            // In the entry's colour, as asy's legend writes it, at the legend pen's size.
            lg.pen.combine(&label_colour(&e.pen)),
        ));
    }
    out.push(Item2::Path(border, lg.pen.clone(), ArrowSpec::NONE));
    out
}

fn path_width(g: &Path2) -> f64 {
    let xs = g.nodes.iter().map(|p| p.x);
    let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    if hi >= lo {
        hi - lo
    } else {
        0.0
    }
}

/// The colour and opacity of a pen, nothing else.
fn label_colour(p: &Pen) -> Pen {
    let mut c = Pen::color(p.rgb());
    if p.alpha() < 1.0 {
        c = c.combine(&Pen::opacity(p.alpha()));
    }
    c
}

impl Picture {
    /// `add(legend(), position, align, filltype)`: the frame at a user point.
    pub fn add_frame(&mut self, mut f: PlacedFrame) {
        f.frame.pen = self.resolved(&f.frame.pen);
        for e in &mut f.frame.entries {
            e.pen = self.resolved(&e.pen);
            if let Some(m) = &mut e.marker {
                m.pen = self.resolved(&m.pen);
            }
        }
        self.items2.push(Item2::Legend(Box::new(f)));
    }
    /// A marker at each of `at` (the nodes of a path drawn).
    pub fn marks(&mut self, at: Vec<Vec2>, mut marker: MarkerSpec) {
        if marker.pen.visible() && !at.is_empty() && !marker.path.nodes.is_empty() {
            marker.pen = self.resolved(&marker.pen);
            self.items2
                .push(Item2::Marks(Box::new(Marks { at, marker })));
        }
    }
}
