//! graph's 2-D `xaxis` and `yaxis`, resolved when the picture is output: an axis without
//! limits spans the bounds of what the picture draws (in user coordinates), and its ticks,
//! sized in bp, are placed once the picture's scale is known, as Asymptote's deferred axis
//! drawers do. The numbers (tick spacing, label format) are `graph.rs`'s.

use super::graph::{
    autoformat, autoscale, format_number, label_value, linear_ticks, log_label, log_ticks,
    ScaleKind, TickRange, TickValues, TicksSpec, AXIS_COVERAGE, BIG_TICK, MAX_TICKS, SMALL_TICK,
};
use super::graph_legend::{frame_items, marks_items};
use super::label::LabelSpec;
use super::scene::{label_box, LABEL_MARGIN};
use super::{flatten2, hidden, raster, tex, ArrowSpec, Item2, Path2, Pen, Picture, Prim};
use super::{Join, RenderError, MARGIN};
use crate::algebra::Vec2;

/// Where an axis runs across the other coordinate: at a value (picture coordinates), or
/// at the lower or upper bound of what is drawn, or both (`BottomTop`, `LeftRight`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxisAt {
    Value(f64),
    Min,
    Max,
    Both,
}

/// An `xaxis` (or, `vertical`, a `yaxis`) as the script asked for it.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisItem {
    pub vertical: bool,
    pub label: LabelSpec,
    pub at: AxisAt,
    /// The ends along the axis in picture coordinates; infinite for the picture's bound.
    pub range: (f64, f64),
    pub pen: Pen,
    pub ticks: TicksSpec,
    pub arrow: ArrowSpec,
    /// The scale of the axis' own coordinate (what its tick labels show).
    pub scale: ScaleKind,
    /// graph.asy's axisT: the tick labels' side (1 right of the axis' direction, −1 left),
    /// the label's default position along the axis (0 to 1) and its default alignment.
    pub side: f64,
    pub label_at: f64,
    pub label_align: Vec2,
    /// Drawn over what the picture has (else under it, asy's default `above = false`).
    pub above: bool,
}

/// The box of what a picture draws in 2-D, in user coordinates.
#[derive(Clone, Copy, Debug)]
struct UserBox {
    lo: Vec2,
    hi: Vec2,
}

impl UserBox {
    fn empty() -> Self {
        UserBox {
            lo: Vec2::new(f64::INFINITY, f64::INFINITY),
            hi: Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        }
    }
    fn add(&mut self, p: Vec2) {
        if p.x.is_finite() && p.y.is_finite() {
            self.lo = Vec2::new(self.lo.x.min(p.x), self.lo.y.min(p.y));
            self.hi = Vec2::new(self.hi.x.max(p.x), self.hi.y.max(p.y));
        }
    }
    fn add_x(&mut self, x: f64) {
        if x.is_finite() {
            self.lo.x = self.lo.x.min(x);
            self.hi.x = self.hi.x.max(x);
        }
    }
    fn add_y(&mut self, y: f64) {
        if y.is_finite() {
            self.lo.y = self.lo.y.min(y);
            self.hi.y = self.hi.y.max(y);
        }
    }
}

/// Widens a box along one coordinate.
type Extend = fn(&mut UserBox, f64);

/// The scale a picture is drawn at: bp per user unit along x, and the stretch of y
/// (`keepAspect = false`), so that a bp offset (dx, dy) is (dx / s, dy / (s·k)) in user units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Scale {
    s: f64,
    k: f64,
}

impl Scale {
    pub(super) fn user(&self, bp: Vec2) -> Vec2 {
        Vec2::new(bp.x / self.s, bp.y / (self.s * self.k))
    }
}

/// At most this many fits with what the axes, legends and marks draw, each at the scale the
/// one before found, until the scale changes by at most 1%.
const ROUNDS: usize = 4;

/// What asy's label frames add to the text's box, along each axis (bp).
const LABEL_PAD: f64 = 3.0;

/// Asymptote's `labelmargin(p)`.
fn label_margin(p: &Pen) -> f64 {
    LABEL_MARGIN * p.size()
}

impl Picture {
    /// graph's `xaxis`/`yaxis` (its pens resolved now, as those of what is drawn).
    pub fn axis2(&mut self, mut axis: AxisItem) {
        axis.pen = self.resolved(&axis.pen);
        if let Some(p) = &axis.label.pen {
            axis.label.pen = Some(self.resolved(p));
        }
        for p in [&mut axis.ticks.big_pen, &mut axis.ticks.small_pen] {
            if let Some(q) = p.as_ref() {
                *p = Some(self.resolved(q));
            }
        }
        self.items2.push(Item2::Axis(Box::new(axis)));
    }

    /// The picture with its axes replaced by what they draw (lines, ticks, labels), or `None`
    /// when it has none.
    pub(super) fn resolve_axes(&self) -> Result<Option<Picture>, RenderError> {
        let deferred = |i: &Item2| matches!(i, Item2::Axis(_) | Item2::Legend(_) | Item2::Marks(_));
        if !self.items2.iter().any(deferred) {
            return Ok(None);
        }
        let axes: Vec<AxisItem> = self
            .items2
            .iter()
            .filter_map(|i| match i {
                Item2::Axis(a) => Some((**a).clone()),
                _ => None,
            })
            .collect();
        let mut base = self.clone();
        base.items2.retain(|i| !deferred(i));
        let bounds = self.user_box(&base.items2, &axes)?;
        // The ends of each axis (and the opposite one of BottomTop), in drawing order.
        let mut placed: Vec<Vec<((Vec2, Vec2), bool)>> = Vec::new();
        for a in &axes {
            let mut here = Vec::new();
            if let Some(e) = ends(a, a.at, &bounds) {
                here.push((e, false));
            }
            if a.at == AxisAt::Both {
                if let Some(e) = ends(a, AxisAt::Max, &bounds) {
                    here.push((e, true));
                }
            }
            placed.push(here);
        }
        // The picture fitted with the bare axis lines, then with the ticks, labels, legends
        // and marks at that scale, and again if they changed the scale by over 1%.
        // What is drawn besides is projected once (a surface or a long graph is costly).
        let base_prims = base.unstretched_primitives()?;
        let mut lines = Vec::new();
        for (a, here) in axes.iter().zip(&placed) {
            for ((p, q), _) in here {
                lines.push(axis_line(a, *p, *q));
            }
        }
        // Marked points count in the bare picture (unseen).
        for item in &self.items2 {
            if let Item2::Marks(m) = item {
                let unseen = Pen::opacity(0.0).combine(&Pen::width(0.0));
                lines.extend(m.at.iter().map(|&p| Item2::Dot(p, unseen.clone())));
            }
        }
        // The tick spacing is chosen at the scale of the bare lines: asy's own fit lets end
        // labels overhang less than DQ's exact one, and this keeps its choices.
        let bare = self.fitted_scale_with(&base_prims, lines)?;
        let mut scale = bare;
        let mut out = base.clone();
        for round in 0..ROUNDS {
            out = self.clone();
            out.items2.clear();
            let mut resolved = Vec::new();
            // Axes below what is drawn unless `above`, as asy prepends them.
            let mut below = Vec::new();
            let mut axis_index = 0;
            for item in &self.items2 {
                match item {
                    Item2::Axis(a) => {
                        let mut drawn = Vec::new();
                        for (e, opposite) in &placed[axis_index] {
                            drawn.extend(axis_items(a, *e, *opposite, (bare, scale))?);
                        }
                        axis_index += 1;
                        resolved.extend(drawn.iter().cloned());
                        if a.above {
                            out.items2.extend(drawn);
                        } else {
                            below.extend(drawn);
                        }
                    }
                    Item2::Legend(f) => {
                        let drawn = frame_items(f, scale);
                        resolved.extend(drawn.iter().cloned());
                        out.items2.extend(drawn);
                    }
                    Item2::Marks(m) => {
                        let drawn = marks_items(m, scale);
                        resolved.extend(drawn.iter().cloned());
                        out.items2.extend(drawn);
                    }
                    other => out.items2.push(other.clone()),
                }
            }
            below.append(&mut out.items2);
            out.items2 = below;
            let found = self.fitted_scale_with(&base_prims, resolved)?;
            let close = |x: f64, y: f64| (x / y - 1.0).abs() <= 0.01;
            if round + 1 == ROUNDS || (close(found.s, scale.s) && close(found.k, scale.k)) {
                break;
            }
            scale = found;
        }
        Ok(Some(out))
    }

    /// asy's `point(pic, dir)`: the point of the box of what is drawn so far (in user
    /// coordinates) toward dir (E is the middle of its right side); `None` for an empty
    /// picture.
    pub fn user_point(&self, dir: Vec2) -> Result<Option<Vec2>, RenderError> {
        let axes: Vec<AxisItem> = self
            .items2
            .iter()
            .filter_map(|i| match i {
                Item2::Axis(a) => Some((**a).clone()),
                _ => None,
            })
            .collect();
        let b = self.user_box(&self.items2, &axes)?;
        if !(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y) {
            return Ok(None);
        }
        let m = dir.x.abs().max(dir.y.abs());
        let r = if m > 0.0 {
            Vec2::new((dir.x / m + 1.0) / 2.0, (dir.y / m + 1.0) / 2.0)
        } else {
            Vec2::new(0.5, 0.5)
        };
        Ok(Some(Vec2::new(
            b.lo.x + r.x * (b.hi.x - b.lo.x),
            b.lo.y + r.y * (b.hi.y - b.lo.y),
        )))
    }

    /// What the 2-D items and the axes' finite ends cover.
    fn user_box(&self, items: &[Item2], axes: &[AxisItem]) -> Result<UserBox, RenderError> {
        let mut b = UserBox::empty();
        for item in items {
            match item {
                Item2::Path(g, _, _) | Item2::Fill(g, _) => {
                    flatten2(g, &self.guard)?.into_iter().for_each(|p| b.add(p))
                }
                Item2::Dot(p, _) | Item2::Label(_, p, _, _) => b.add(*p),
                Item2::Marks(m) => m.at.iter().for_each(|&p| b.add(p)),
                // A clip cuts the picture's bounds, not the span of what the axes measure.
                Item2::Axis(_) | Item2::Legend(_) | Item2::Clip(_) => {}
            }
        }
        // xlimits/ylimits: the given ends replace what is drawn.
        let limit = |l: &Option<(Option<f64>, Option<f64>)>, lo: &mut f64, hi: &mut f64| {
            if let Some((a, b)) = l {
                if let Some(a) = a {
                    *lo = *a;
                }
                if let Some(b) = b {
                    *hi = *b;
                }
            }
        };
        limit(&self.graph.xlimits, &mut b.lo.x, &mut b.hi.x);
        limit(&self.graph.ylimits, &mut b.lo.y, &mut b.hi.y);
        for a in axes {
            let (along, across): (Extend, Extend) = if a.vertical {
                (UserBox::add_y, UserBox::add_x)
            } else {
                (UserBox::add_x, UserBox::add_y)
            };
            along(&mut b, a.range.0);
            along(&mut b, a.range.1);
            if let AxisAt::Value(v) = a.at {
                across(&mut b, v);
            }
        }
        Ok(b)
    }

    /// The primitives of this picture (without axes) before any `keepAspect = false`
    /// stretch.
    fn unstretched_primitives(&self) -> Result<(Vec<Prim>, Vec<Prim>), RenderError> {
        let mut flat = self.clone();
        flat.flags.keep_aspect = true;
        flat.primitives(hidden::Output::Raster)
    }

    /// The scale the picture is drawn at with `base` (its own primitives, unstretched) and
    /// the 2-D items `extra` (pens resolved) over them.
    fn fitted_scale_with(
        &self,
        base: &(Vec<Prim>, Vec<Prim>),
        extra: Vec<Item2>,
    ) -> Result<Scale, RenderError> {
        let mut more = Picture::new();
        more.size = self.size;
        more.unitsize = self.unitsize;
        more.default_pen = self.default_pen.clone();
        more.guard = self.guard.clone();
        more.items2 = extra;
        let (_, added) = more.unstretched_primitives()?;
        let all = || base.0.iter().chain(&base.1).chain(&added);
        let k = self.stretch_factor(all());
        let mut ext = raster::Extents::default();
        ext.add(all(), k.unwrap_or(1.0), &self.guard)?;
        let (_, _, fit) = ext.fit(&self.output())?;
        Ok(Scale {
            s: fit.s,
            k: k.unwrap_or(1.0),
        })
    }
}

/// The axis' two ends in user coordinates, or `None` when the picture has no extent there.
fn ends(a: &AxisItem, at: AxisAt, b: &UserBox) -> Option<(Vec2, Vec2)> {
    let (lo, hi, cross_lo, cross_hi) = if a.vertical {
        (b.lo.y, b.hi.y, b.lo.x, b.hi.x)
    } else {
        (b.lo.x, b.hi.x, b.lo.y, b.hi.y)
    };
    let from = if a.range.0.is_finite() { a.range.0 } else { lo };
    let to = if a.range.1.is_finite() { a.range.1 } else { hi };
    let across = match at {
        AxisAt::Value(v) => v,
        AxisAt::Min | AxisAt::Both => cross_lo,
        AxisAt::Max => cross_hi,
    };
    if !(from.is_finite() && to.is_finite() && across.is_finite()) || from > to {
        return None;
    }
    let point = |t: f64| {
        if a.vertical {
            Vec2::new(across, t)
        } else {
            Vec2::new(t, across)
        }
    };
    Some((point(from), point(to)))
}

fn axis_line(a: &AxisItem, p: Vec2, q: Vec2) -> Item2 {
    Item2::Path(
        Path2::from_nodes(vec![p, q], Join::Straight),
        a.pen.clone(),
        a.arrow,
    )
}

/// The coordinate along the axis of a point.
fn along(a: &AxisItem, p: Vec2) -> f64 {
    if a.vertical {
        p.y
    } else {
        p.x
    }
}

/// What one axis draws at `scale`: its line, its ticks and tick labels, and its label; the
/// `opposite` one of `BottomTop` (`LeftRight`) only its line and its ticks, mirrored.
fn axis_items(
    a: &AxisItem,
    (p, q): (Vec2, Vec2),
    opposite: bool,
    (choose, scale): (Scale, Scale),
) -> Result<Vec<Item2>, RenderError> {
    if opposite {
        let bare = AxisItem {
            arrow: ArrowSpec::NONE,
            ..a.clone()
        };
        let mut out = vec![axis_line(&bare, p, q)];
        if a.ticks.drawn {
            ticks(a, (p, q), (choose, scale), true, &mut out)?;
        }
        return Ok(out);
    }
    let mut out = vec![axis_line(a, p, q)];
    let mut labels_reach = None;
    if a.ticks.drawn {
        labels_reach = ticks(a, (p, q), (choose, scale), false, &mut out)?;
    }
    axis_label(a, p, q, scale, labels_reach, &mut out);
    Ok(out)
}

/// The direction ticks point in for sign 1 (`RightTicks`): to the right of the axis'
/// direction (−i × the direction), in bp.
fn tick_dir(a: &AxisItem) -> Vec2 {
    if a.vertical {
        Vec2::new(1.0, 0.0)
    } else {
        Vec2::new(0.0, -1.0)
    }
}

/// The ticks and their labels, spaced for the axis' length at `choose` and drawn at
/// `scale`; returns how far (bp) the labels reach from the axis on their side, for the axis
/// label to clear them.
fn ticks(
    a: &AxisItem,
    (p, q): (Vec2, Vec2),
    (choose, scale): (Scale, Scale),
    opposite: bool,
    out: &mut Vec<Item2>,
) -> Result<Option<f64>, RenderError> {
    let spec = &a.ticks;
    let (from, to) = (along(a, p), along(a, q));
    for (what, step) in [("Step", spec.big_step), ("step", spec.small_step)] {
        let count = (to - from).abs() / step;
        if step > 0.0 && a.scale == ScaleKind::Linear && count > MAX_TICKS as f64 {
            return Err(RenderError::picture(format!(
                "{}: {what} = {} makes {} ticks on the axis from {} to {}; at most {MAX_TICKS}",
                if a.vertical { "yaxis" } else { "xaxis" },
                super::bounds::show(step),
                count.ceil(),
                super::bounds::show(from),
                super::bounds::show(to)
            )));
        }
    }
    let sign = if opposite { -spec.sign } else { spec.sign } as f64;
    let norm = from.abs().max(to.abs());
    let dir = tick_dir(a);
    let side = a.side;
    let align = dir * side;
    let label_pen = a.pen.clone();
    let length_bp = {
        let d = q - p;
        Vec2::new(d.x * choose.s, d.y * choose.s * choose.k).norm()
    };
    // A label's extent along the axis, with the 3 bp asy's label frames have around the
    // text (asy 2.85: `size` of a frame holding "$1$" at 12 bp is 8.84 × 10.70).
    let measure = |text: &str| -> f64 {
        let l = tex::layout(text, label_pen.size());
        LABEL_PAD
            + if a.vertical {
                l.ascent + l.descent
            } else {
                l.width
            }
    };
    let log = a.scale == ScaleKind::Log;
    let coarse_format = autoformat(&spec.format, norm, &[from, to]);
    let text_of = |v: f64, format: &str| -> String {
        if format == "%" {
            String::new()
        } else if log {
            log_label(v)
        } else {
            format_number(format, label_value(v, norm))
        }
    };
    // asy's coverage test (`axiscoverage`): each label's extent along the axis at most
    // 0.8 × the axis' length / the number of labels. The length is the one asy's fit gives:
    // the bare axis', less what the end labels stick out past its ends (asy fits without
    // DQ's margin).
    let bp_per_unit = length_bp / (to - from).abs().max(f64::MIN_POSITIVE);
    let fits = |vals: &[f64]| -> bool {
        let (Some(&first), Some(&last)) = (vals.first(), vals.last()) else {
            return true;
        };
        let text = |v: f64| measure(&text_of(v, &coarse_format)) - LABEL_PAD;
        let overhang = |v: f64, end: f64| (text(v) / 2.0 - (v - end).abs() * bp_per_unit).max(0.0);
        let length = length_bp + 2.0 * MARGIN - overhang(first, from) - overhang(last, to);
        let limit = AXIS_COVERAGE * length / vals.len() as f64;
        vals.iter()
            .all(|&v| measure(&text_of(v, &coarse_format)) <= limit)
    };
    let values: TickValues = if let Some((big, small)) = &spec.given {
        // The values given, on the axis (mapped by its scale), in order.
        let (lo, hi) = (from.min(to), from.max(to));
        let place = |v: &Vec<f64>| -> Vec<f64> {
            let mut out: Vec<f64> = v
                .iter()
                .filter_map(|&x| a.scale.to_picture(x))
                .filter(|&x| x >= lo && x <= hi)
                .collect();
            out.sort_by(f64::total_cmp);
            out
        };
        TickValues {
            major: place(big),
            minor: place(small),
            label_every: 1,
        }
    } else if log {
        log_ticks(spec, from, to, &fits)
    } else {
        let bounds = autoscale(from, to);
        let auto_ends = !(a.range.0.is_finite() && a.range.1.is_finite());
        let (tick_min, tick_max) = if auto_ends {
            (bounds.min, bounds.max)
        } else {
            (from, to)
        };
        linear_ticks(
            spec,
            &TickRange {
                a: from,
                b: to,
                tick_min,
                tick_max,
                divisor: &bounds.divisor,
                fits: &fits,
            },
        )
    };
    let big = if spec.big_size > 0.0 {
        spec.big_size
    } else {
        BIG_TICK
    };
    let small = if spec.small_size > 0.0 {
        spec.small_size
    } else {
        SMALL_TICK
    };
    let big_pen = spec.big_pen.clone().unwrap_or_else(|| a.pen.clone());
    let small_pen = spec.small_pen.clone().unwrap_or_else(|| big_pen.clone());
    let at = |v: f64| {
        if a.vertical {
            Vec2::new(p.x, v)
        } else {
            Vec2::new(v, p.y)
        }
    };
    let tick = |v: f64, size: f64, pen: &Pen, out: &mut Vec<Item2>| {
        let z = at(v);
        let (s, e) = if sign == 0.0 {
            (z - scale.user(dir * size), z + scale.user(dir * size))
        } else {
            (z, z + scale.user(dir * (size * sign)))
        };
        out.push(Item2::Path(
            Path2::from_nodes(vec![s, e], Join::Straight),
            pen.clone(),
            ArrowSpec::NONE,
        ));
    };
    let n = values.major.len();
    for (i, &v) in values.major.iter().enumerate() {
        if (i == 0 && !spec.begin) || (i + 1 == n && !spec.end) {
            continue;
        }
        tick(v, big, &big_pen, out);
    }
    for &v in &values.minor {
        tick(v, small, &small_pen, out);
    }
    if opposite {
        return Ok(None);
    }
    let format = autoformat(&spec.format, norm, &values.major);
    // Beyond the tick when the label is on the tick's side, else just off the axis.
    let shift_bp = if align.dot(dir * -sign) <= 0.0 {
        align * big
    } else {
        align * (0.25 * label_margin(&label_pen))
    };
    let mut reach: f64 = 0.0;
    let every = values.label_every.max(1);
    for (i, &v) in values.major.iter().enumerate().step_by(every) {
        if (i == 0 && !spec.begin_label) || (i + 1 == n && !spec.end_label) {
            continue;
        }
        let text = text_of(v, &format);
        if text.is_empty() {
            continue;
        }
        let layout = tex::layout(&text, label_pen.size());
        let (x0, y0, x1, y1) = label_box(&layout, align, 0.0);
        let far = if a.vertical {
            (if side < 0.0 { -x0 } else { x1 }).abs()
        } else {
            (if side > 0.0 { -y0 } else { y1 }).abs()
        };
        reach = reach.max(shift_bp.norm() + far);
        out.push(Item2::Label(
            text,
            at(v) + scale.user(shift_bp),
            align,
            label_pen.clone(),
        ));
    }
    Ok(Some(reach))
}

/// labelaxis: the axis label at its position (default the end for an axis at a value, the
/// middle for one at the picture's bounds), aligned away from the axis; past the tick labels
/// when there are some, and at an end drawn back inside the axis by half its size, as asy
/// places it.
fn axis_label(
    a: &AxisItem,
    p: Vec2,
    q: Vec2,
    scale: Scale,
    ticks_reach: Option<f64>,
    out: &mut Vec<Item2>,
) {
    let l = &a.label;
    if l.text.is_empty() {
        return;
    }
    let t = l.position.map_or(a.label_at, |pos| pos.t).clamp(0.0, 1.0);
    let pen = l.pen_or(&a.pen);
    let align = l.align.unwrap_or(a.label_align);
    let mut z = p + (q - p) * t;
    let axis_dir = if a.vertical {
        Vec2::new(0.0, 1.0)
    } else {
        Vec2::new(1.0, 0.0)
    };
    let layout = tex::layout(&l.text, pen.size());
    let half = Vec2::new(
        layout.width / 2.0 * axis_dir.x,
        (layout.ascent + layout.descent) / 2.0 * axis_dir.y,
    );
    if t >= 1.0 {
        z -= scale.user(half);
    } else if t <= 0.0 {
        z += scale.user(half);
    }
    if let Some(reach) = ticks_reach {
        // Across the axis, on the side the label is aligned to.
        let across = align - axis_dir * align.dot(axis_dir);
        if let Some(u) = across.try_unit() {
            z += scale.user(u * reach);
        }
    }
    out.push(Item2::Label(l.text.clone(), z, align, pen));
}

#[cfg(test)]
mod tests {
    use super::super::graph::{ScaleKind, TicksSpec};
    use super::*;

    /// The tick labels of `xaxis(Bottom, Ticks)` under a drawing of (a, 0)--(b, 1) at
    /// size(width, 100, IgnoreAspect).
    fn labels(a: f64, b: f64, width: f64) -> Vec<String> {
        labels_on(ScaleKind::Linear, a, b, width)
    }

    /// The same on an axis of the given scale (a and b in picture coordinates: exponents
    /// on a log axis).
    fn labels_on(scale: ScaleKind, a: f64, b: f64, width: f64) -> Vec<String> {
        let mut pic = Picture::new();
        pic.set_size(width, 100.0);
        pic.flags.keep_aspect = false;
        let g = Path2::from_nodes(vec![Vec2::new(a, 0.0), Vec2::new(b, 1.0)], Join::Straight);
        pic.draw_path2(&g, &Pen::default(), ArrowSpec::NONE);
        pic.axis2(AxisItem {
            vertical: false,
            label: LabelSpec::default(),
            at: AxisAt::Min,
            range: (f64::NEG_INFINITY, f64::INFINITY),
            pen: Pen::default(),
            ticks: TicksSpec::sided(0),
            arrow: ArrowSpec::NONE,
            scale,
            side: 1.0,
            label_at: 0.5,
            label_align: Vec2::new(0.0, -1.0),
            above: false,
        });
        let resolved = pic.resolve_axes().unwrap().unwrap();
        resolved
            .items2
            .iter()
            .filter_map(|i| match i {
                Item2::Label(s, _, _, _) => Some(s.clone()),
                _ => None,
            })
            .collect()
    }

    // 3.14159 is the number asy was given, not π.
    #[allow(clippy::approx_constant)]
    #[test]
    fn ticks_are_where_asy_puts_them() {
        // asy 2.85's labels for `size(200, 100, IgnoreAspect); draw((a,0)--(b,1));
        // xaxis(Bottom, Ticks);` (read through a ticklabel function that writes its value).
        let cases: [(f64, f64, &[&str]); 12] = [
            (0.0, 1.0, &["0", "0.2", "0.4", "0.6", "0.8", "1"]),
            (-1.0, 2.0, &["-1", "0", "1", "2"]),
            (0.0, 3.14159, &["0", "1", "2", "3"]),
            (0.0, 10.0, &["0", "2", "4", "6", "8", "10"]),
            (-5.0, 5.0, &["-5", "0", "5"]),
            (0.0, 100.0, &["0", "20", "40", "60", "80", "100"]),
            (0.001, 0.005, &["0.001", "0.003", "0.005"]),
            (1000.0, 5000.0, &["1000", "2000", "3000", "4000", "5000"]),
            (-2.5, -0.5, &["-2", "-1"]),
            (0.0, 7.0, &["0", "1", "2", "3", "4", "5", "6", "7"]),
            (-0.3, 0.7, &["0", "0.5"]),
            (2.0, 3.0, &["2", "2.5", "3"]),
        ];
        for (a, b, want) in cases {
            let want: Vec<String> = want.iter().map(|s| format!("${s}$")).collect();
            assert_eq!(labels(a, b, 200.0), want, "[{a}, {b}]");
        }
        // Narrower and wider pictures: fewer labels fit, or more.
        let sized: [(f64, f64, f64, &str); 12] = [
            (100.0, 0.0, 1.0, "0 0.5 1"),
            (100.0, 0.0, 10.0, "0 5 10"),
            (100.0, -1.0, 2.0, "-1 0.5 2"),
            (100.0, 0.0, 100.0, "0 50 100"),
            (100.0, 1000.0, 5000.0, "1000 3000 5000"),
            (100.0, 0.0, 3.14159, "0 1 2 3"),
            (400.0, 0.0, 1.0, "0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1"),
            (400.0, 0.0, 10.0, "0 1 2 3 4 5 6 7 8 9 10"),
            (400.0, -1.0, 2.0, "-1 0 1 2"),
            (400.0, 0.0, 100.0, "0 10 20 30 40 50 60 70 80 90 100"),
            (400.0, 1000.0, 5000.0, "1000 2000 3000 4000 5000"),
            (400.0, 0.0, 3.14159, "0 1 2 3"),
        ];
        for (w, a, b, want) in sized {
            let want: Vec<String> = want.split(' ').map(|s| format!("${s}$")).collect();
            assert_eq!(labels(a, b, w), want, "[{a}, {b}] at {w} bp");
        }
    }

    #[test]
    fn the_axis_label_ends_at_the_axis_end_below_the_tick_labels() {
        let mut pic = Picture::new();
        pic.set_size(200.0, 200.0);
        let g = Path2::from_nodes(
            vec![Vec2::new(0.0, 0.0), Vec2::new(2.0, 2.0)],
            Join::Straight,
        );
        pic.draw_path2(&g, &Pen::default(), ArrowSpec::NONE);
        pic.axis2(AxisItem {
            vertical: false,
            label: LabelSpec::text("$x$"),
            at: AxisAt::Value(0.0),
            range: (f64::NEG_INFINITY, f64::INFINITY),
            pen: Pen::default(),
            ticks: TicksSpec::sided(1),
            arrow: ArrowSpec::NONE,
            scale: ScaleKind::Linear,
            side: 1.0,
            label_at: 1.0,
            label_align: Vec2::new(0.0, -1.0),
            above: false,
        });
        let resolved = pic.resolve_axes().unwrap().unwrap();
        let labels: Vec<(&str, Vec2)> = resolved
            .items2
            .iter()
            .filter_map(|i| match i {
                Item2::Label(s, at, _, _) => Some((s.as_str(), *at)),
                _ => None,
            })
            .collect();
        let (_, x) = labels.iter().find(|(s, _)| *s == "$x$").copied().unwrap();
        let (_, two) = labels.iter().find(|(s, _)| *s == "$2$").copied().unwrap();
        // Drawn back inside the end by half its width, so left of x = 2 by a little.
        assert!(x.x < 2.0 && x.x > 1.9, "{x:?}");
        // Its anchor is as low as the tick labels reach, below their anchors.
        assert!(x.y < two.y, "{x:?} {two:?}");
    }

    #[test]
    fn no_zero_leaves_out_the_label_at_zero() {
        let mut pic = Picture::new();
        pic.set_size(200.0, 100.0);
        let g = Path2::from_nodes(
            vec![Vec2::new(-1.0, 0.0), Vec2::new(2.0, 1.0)],
            Join::Straight,
        );
        pic.draw_path2(&g, &Pen::default(), ArrowSpec::NONE);
        let ticks = TicksSpec {
            modify: super::super::graph::TickModifier::NoZero,
            ..TicksSpec::sided(0)
        };
        pic.axis2(AxisItem {
            vertical: false,
            label: LabelSpec::default(),
            at: AxisAt::Min,
            range: (f64::NEG_INFINITY, f64::INFINITY),
            pen: Pen::default(),
            ticks,
            arrow: ArrowSpec::NONE,
            scale: ScaleKind::Linear,
            side: 1.0,
            label_at: 0.5,
            label_align: Vec2::new(0.0, -1.0),
            above: false,
        });
        let resolved = pic.resolve_axes().unwrap().unwrap();
        let texts: Vec<&str> = resolved
            .items2
            .iter()
            .filter_map(|i| match i {
                Item2::Label(s, _, _, _) => Some(s.as_str()),
                _ => None,
            })
            .collect();
        assert_eq!(texts, ["$-1$", "$1$", "$2$"]);
    }

    #[test]
    fn log_ticks_are_labelled_every_few_decades_as_asy_labels_them() {
        // asy 2.85, `scale(Log, Linear); draw(graph({a, b}, {0, 1})); xaxis(Bottom, Ticks);`
        // at size(w, 100, IgnoreAspect): the exponents it labels.
        let cases: [(f64, f64, f64, &str); 4] = [
            (200.0, 1.0, 22026.0, "0 1 2 3 4"),
            (200.0, 1.0, 1e20, "0 4 8 12 16 20"),
            (100.0, 1.0, 1e20, "0 6 12 18"),
            (100.0, 0.01, 1000.0, "-2 1"),
        ];
        for (w, a, b, want) in cases {
            let want: Vec<String> = want.split(' ').map(|k| format!("$10^{{{k}}}$")).collect();
            let got = labels_on(ScaleKind::Log, f64::log10(a), f64::log10(b), w);
            assert_eq!(got, want, "[{a}, {b}] at {w} bp");
        }
    }
}
