//! Asymptote's graph module in 2-D: `graph` of functions and arrays (with the `operator --`
//! and `operator ..` joins), `scale(Linear, Log)`, `xaxis`/`yaxis`/`xequals`/`yequals`
//! with `Ticks`, `LeftTicks`, `RightTicks`, and `xlimits`/`ylimits`. The axes are drawn when
//! the picture is output (`render::graph_axis`).

use super::convert::{from_value, FromValue, IntoResult};
use super::core::builtin;
use super::draw::{checked, reserve};
use super::{Builtin, Constant};
use crate::algebra::Vec2;
use crate::render::graph::{ScaleKind, TickModifier, TicksSpec};
use crate::render::graph_legend::{FillType, LegendEntry, LegendFrame, MarkerSpec, PlacedFrame};
use crate::render::{
    bounds, ArrowSpec, AxisAt, AxisItem, AxisPlacement, Join, LabelSpec, Path2, Pen, PictureFlags,
};
use crate::runtime::{RtError, Runtime};
use crate::syntax::ast::Span;
use crate::value::{Array, Value};
use std::rc::Rc;

from_value!(TicksSpec, "ticks", Value::Ticks(t) => (**t).clone());

from_value!(TickModifier, "a tickmodifier", Value::TickModifier(t) => *t);

from_value!(Join, "an interpolate", Value::Interpolate(j) => *j);

from_value!(ScaleKind, "a scaleT", Value::ScaleT(s) => *s);

/// asy's `ngraph`: the samples of a function graph.
const NGRAPH: i64 = 100;
/// The most samples DQ takes for one graph.
const MAX_SAMPLES: i64 = 1_000_000;

/// A value on an axis mapped by its scale (`pic.scale.x.T`), or the error of `name` saying
/// why it has no place there.
fn scaled(name: &str, axis: char, scale: ScaleKind, v: f64) -> Result<f64, RtError> {
    if !v.is_finite() {
        return Err(RtError::new(format!(
            "{name}: the {axis} value {} is not a finite number",
            Value::Real(v)
        )));
    }
    scale.to_picture(v).ok_or_else(|| {
        RtError::new(format!(
            "{name}: the {axis} value {} has no place on a logarithmic axis (it must be above 0)",
            Value::Real(v)
        ))
    })
}

/// `Scale(pic, z)`: a point of values mapped to the picture.
fn scale_point(m: &dyn Runtime, name: &str, z: Vec2) -> Result<Vec2, RtError> {
    let (sx, sy) = m.picture.graph.scale;
    let p = Vec2::new(scaled(name, 'x', sx, z.x)?, scaled(name, 'y', sy, z.y)?);
    checked(name, bounds::point2(p))?;
    Ok(p)
}

fn path_of(points: Vec<Vec2>, join: Join) -> Value {
    Value::Path(Rc::new(Path2::from_nodes(points, join)))
}

fn samples(name: &str, n: i64) -> Result<usize, RtError> {
    if (1..=MAX_SAMPLES).contains(&n) {
        Ok(n as usize)
    } else {
        Err(RtError::new(format!(
            "{name}: n = {n} samples: it must be between 1 and {MAX_SAMPLES}"
        )))
    }
}

/// graph.asy's `graph(join)(f, a, b, n)`: f at a + (i/n)(b − a), i = 0..n, joined.
fn sample(
    m: &mut dyn Runtime,
    (a, b, n): (f64, f64, i64),
    join: Join,
    mut point: impl FnMut(&mut dyn Runtime, f64) -> Result<Vec2, RtError>,
) -> Result<Value, RtError> {
    let n = samples("graph", n)?;
    if !(a.is_finite() && b.is_finite()) {
        return Err(RtError::new(format!(
            "graph: the interval from {} to {} must have finite ends",
            Value::Real(a),
            Value::Real(b)
        )));
    }
    m.check_array_len(n + 1)?;
    reserve::<(Vec2, Join)>(m, n + 1)?;
    let width = b - a;
    let mut pts = Vec::with_capacity(n + 1);
    for i in 0..=n {
        let t = a + (i as f64 / n as f64) * width;
        pts.push(point(m, t)?);
    }
    Ok(path_of(pts, join))
}

fn call_real(m: &mut dyn Runtime, f: &Value, t: f64) -> Result<f64, RtError> {
    match m.call_value(f, &[Value::Real(t)], Span::default())? {
        Value::Real(y) => Ok(y),
        Value::Int(k) => Ok(k as f64),
        _ => Err(RtError::new(
            "internal error: the function of graph returned no real",
        )),
    }
}

fn call_pair(m: &mut dyn Runtime, f: &Value, t: f64) -> Result<Vec2, RtError> {
    match m.call_value(f, &[Value::Real(t)], Span::default())? {
        Value::Pair(z) => Ok(z),
        _ => Err(RtError::new(
            "internal error: the function of graph returned no pair",
        )),
    }
}

/// `graph(f, a, b, n, join)` of a real function: on a log x axis the samples are even in
/// log10(x), as asy's.
fn graph_fn(
    m: &mut dyn Runtime,
    f: &Value,
    (a, b, n): (f64, f64, i64),
    join: Join,
) -> Result<Value, RtError> {
    let (sx, sy) = m.picture.graph.scale;
    let (ta, tb) = (scaled("graph", 'x', sx, a)?, scaled("graph", 'x', sx, b)?);
    sample(m, (ta, tb, n), join, |m, x| {
        let v = sx.from_picture(x);
        let y = call_real(m, f, v)?;
        let y = scaled("graph", 'y', sy, y).map_err(|e| {
            RtError::new(format!(
                "{} (f({}) = {})",
                e.message,
                Value::Real(v),
                Value::Real(y)
            ))
        })?;
        let p = Vec2::new(x, y);
        checked("graph", bounds::point2(p))?;
        Ok(p)
    })
}

fn graph_points(m: &mut dyn Runtime, pts: Vec<Vec2>, join: Join) -> Result<Value, RtError> {
    reserve::<(Vec2, Join)>(m, pts.len())?;
    let mapped = pts
        .into_iter()
        .map(|z| scale_point(m, "graph", z))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(path_of(mapped, join))
}

fn graph_arrays(
    m: &mut dyn Runtime,
    xs: Vec<f64>,
    ys: Vec<f64>,
    join: Join,
) -> Result<Value, RtError> {
    if xs.len() != ys.len() {
        return Err(RtError::new(format!(
            "graph: x has {} values and y {}: the arrays must have the same length",
            xs.len(),
            ys.len()
        )));
    }
    let pts = xs
        .into_iter()
        .zip(ys)
        .map(|(x, y)| Vec2::new(x, y))
        .collect();
    graph_points(m, pts, join)
}

/// The 2-D placements: how the axis runs, the side of its tick labels (1 right of its
/// direction, −1 left), its label's default position along it and alignment.
fn placement_2d(
    name: &str,
    p: &AxisPlacement,
    scale: (ScaleKind, ScaleKind),
) -> Result<(AxisAt, f64, f64, Vec2), RtError> {
    let (s, w, e, n) = (
        Vec2::new(0.0, -1.0),
        Vec2::new(-1.0, 0.0),
        Vec2::new(1.0, 0.0),
        Vec2::new(0.0, 1.0),
    );
    Ok(match p.name {
        "YZero" | "XZero" => (AxisAt::Value(0.0), side_of(p.name), 1.0, align_of(p.name)),
        "YEquals" => (
            AxisAt::Value(scaled(name, 'y', scale.1, p.values.0)?),
            1.0,
            1.0,
            s,
        ),
        "XEquals" => (
            AxisAt::Value(scaled(name, 'x', scale.0, p.values.0)?),
            -1.0,
            1.0,
            w,
        ),
        "Bottom" => (AxisAt::Min, 1.0, 0.5, s),
        "Top" => (AxisAt::Max, -1.0, 0.5, n),
        "BottomTop" => (AxisAt::Both, 1.0, 0.5, s),
        "Left" => (AxisAt::Min, -1.0, 0.5, w),
        "Right" => (AxisAt::Max, 1.0, 0.5, e),
        "LeftRight" => (AxisAt::Both, -1.0, 0.5, w),
        other => {
            return Err(RtError::new(format!(
                "{name}: `{other}` places a graph3 axis; a 2-D axis takes YZero, XZero, \
                 YEquals(y), XEquals(x), Bottom, Top, BottomTop, Left, Right or LeftRight"
            )))
        }
    })
}

fn side_of(name: &str) -> f64 {
    if name == "XZero" {
        -1.0
    } else {
        1.0
    }
}

fn align_of(name: &str) -> Vec2 {
    if name == "XZero" {
        Vec2::new(-1.0, 0.0)
    } else {
        Vec2::new(0.0, -1.0)
    }
}

/// What `xaxis` and the others are given.
struct AxisArgs {
    pic: PictureFlags,
    label: LabelSpec,
    placement: AxisPlacement,
    range: (f64, f64),
    pen: Pen,
    ticks: TicksSpec,
    arrow: ArrowSpec,
    above: bool,
}

/// `xaxis` (`vertical` false) and `yaxis`: checked, mapped by the axis' scale, added to the
/// picture to be drawn when it is output.
fn axis2(m: &mut dyn Runtime, vertical: bool, args: AxisArgs) -> Result<(), RtError> {
    let name = if vertical { "yaxis" } else { "xaxis" };
    if !args.pic.current {
        return Err(RtError::new(format!(
            "{name}: DQ draws on currentpicture only; a picture of your own is not supported"
        )));
    }
    checked(name, bounds::pen(&args.pen))?;
    let (lo, hi) = args.range;
    if lo.is_nan() || hi.is_nan() {
        return Err(RtError::new(format!("{name}: a limit is not a number")));
    }
    if lo > hi {
        // As asy: an empty axis draws nothing.
        return Ok(());
    }
    let scale = m.picture.graph.scale;
    let own = if vertical { scale.1 } else { scale.0 };
    let letter = if vertical { 'y' } else { 'x' };
    let end = |v: f64| -> Result<f64, RtError> {
        if v.is_infinite() {
            Ok(v)
        } else {
            let t = scaled(name, letter, own, v)?;
            checked(name, bounds::point2(Vec2::new(t, 0.0)))?;
            Ok(t)
        }
    };
    let range = (end(lo)?, end(hi)?);
    // With both limits known, a step too fine is an error here, at the call (else when the
    // picture is written).
    let span = (range.1 - range.0).abs();
    for (what, step) in [
        ("Step", args.ticks.big_step),
        ("step", args.ticks.small_step),
    ] {
        if span.is_finite() && step > 0.0 && own == ScaleKind::Linear {
            let count = span / step;
            if count > crate::render::graph::MAX_TICKS as f64 {
                return Err(RtError::new(format!(
                    "{name}: {what} = {} makes {} ticks on the axis from {} to {}; at most {}",
                    bounds::show(step),
                    count.ceil(),
                    bounds::show(range.0),
                    bounds::show(range.1),
                    crate::render::graph::MAX_TICKS
                )));
            }
        }
    }
    let (at, side, label_at, label_align) = placement_2d(name, &args.placement, scale)?;
    reserve::<u8>(m, args.label.text.len())?;
    m.picture.axis2(AxisItem {
        vertical,
        label: args.label,
        at,
        side,
        label_at,
        label_align,
        range,
        pen: args.pen,
        ticks: args.ticks,
        arrow: args.arrow,
        scale: own,
        above: args.above,
    });
    Ok(())
}

/// `Ticks(…)`, `LeftTicks(…)`, `RightTicks(…)`: the arguments checked.
#[allow(clippy::too_many_arguments)]
pub(super) fn ticks(
    name: &str,
    sign: i32,
    format: LabelSpec,
    labels: (bool, bool),
    (big_n, small_n): (i64, i64),
    (big_step, small_step): (f64, f64),
    ends: (bool, bool),
    modify: TickModifier,
    (big_size, small_size): (f64, f64),
    extend: bool,
    (big_pen, small_pen): (Pen, Pen),
    given: Option<(Vec<f64>, Vec<f64>)>,
) -> Result<Value, RtError> {
    if extend {
        return Err(RtError::new(format!(
            "{name}: extend=true (ticks drawn across the picture as a grid) is not supported by DQ"
        )));
    }
    if let Some((big, small)) = &given {
        let all = big.len() + small.len();
        if all > crate::render::graph::MAX_TICKS as usize {
            return Err(RtError::new(format!(
                "{name}: {all} tick values given; at most {}",
                crate::render::graph::MAX_TICKS
            )));
        }
        if let Some(v) = big.iter().chain(small).find(|v| !v.is_finite()) {
            return Err(RtError::new(format!(
                "{name}: the tick value {} is not a finite number",
                Value::Real(*v)
            )));
        }
    }
    for (what, n) in [("N", big_n), ("n", small_n)] {
        if !(0..=crate::render::graph::MAX_TICKS).contains(&n) {
            return Err(RtError::new(format!(
                "{name}: {what} = {n}: the number of intervals must be between 0 and {}",
                crate::render::graph::MAX_TICKS
            )));
        }
    }
    if big_n.saturating_mul(small_n) > crate::render::graph::MAX_TICKS {
        return Err(RtError::new(format!(
            "{name}: N = {big_n} intervals of n = {small_n} make {} minor ticks; at most {}",
            big_n.saturating_mul(small_n),
            crate::render::graph::MAX_TICKS
        )));
    }
    for (what, x) in [("Step", big_step), ("step", small_step)] {
        if !(x.is_finite() && x >= 0.0) {
            return Err(RtError::new(format!(
                "{name}: {what} = {} must be a finite number, at least 0 (0: automatic)",
                Value::Real(x)
            )));
        }
    }
    for (what, x) in [("Size", big_size), ("size", small_size)] {
        if !(x.is_finite() && (0.0..=1000.0).contains(&x)) {
            return Err(RtError::new(format!(
                "{name}: {what} = {} bp must be between 0 and 1000 (0: the default)",
                Value::Real(x)
            )));
        }
    }
    let pen_given = |p: Pen| -> Result<Option<Pen>, RtError> {
        if p == Pen::null() {
            Ok(None)
        } else {
            checked(name, bounds::pen(&p))?;
            Ok(Some(p))
        }
    };
    Ok(Value::Ticks(Rc::new(TicksSpec {
        drawn: true,
        sign,
        format: format.text,
        begin_label: labels.0,
        end_label: labels.1,
        big_n,
        small_n,
        big_step,
        small_step,
        begin: ends.0,
        end: ends.1,
        modify,
        big_size,
        small_size,
        big_pen: pen_given(big_pen)?,
        small_pen: pen_given(small_pen)?,
        given,
    })))
}

fn limits(
    m: &mut dyn Runtime,
    vertical: bool,
    lo: f64,
    hi: f64,
    crop: bool,
) -> Result<(), RtError> {
    let name = if vertical { "ylimits" } else { "xlimits" };
    if crop {
        return Err(RtError::new(format!(
            "{name}: crop=Crop (cutting the drawing at the limits) is not supported by DQ"
        )));
    }
    if lo.is_nan() || hi.is_nan() {
        return Err(RtError::new(format!("{name}: a limit is not a number")));
    }
    if lo > hi {
        return Ok(());
    }
    let scale = m.picture.graph.scale;
    let own = if vertical { scale.1 } else { scale.0 };
    let letter = if vertical { 'y' } else { 'x' };
    let end = |v: f64| -> Result<Option<f64>, RtError> {
        if v.is_infinite() {
            Ok(None)
        } else {
            let t = scaled(name, letter, own, v)?;
            checked(name, bounds::point2(Vec2::new(t, 0.0)))?;
            Ok(Some(t))
        }
    };
    let l = (end(lo)?, end(hi)?);
    if vertical {
        m.picture.graph.ylimits = Some(l);
    } else {
        m.picture.graph.xlimits = Some(l);
    }
    Ok(())
}

/// `size(w, h, keepAspect)`: the size, and whether to keep the aspect ratio
/// (`IgnoreAspect` stretches the picture to w × h).
fn size_aspect(m: &mut dyn Runtime, w: f64, h: f64, keep: bool) -> Result<(), RtError> {
    m.picture.set_size(
        checked("size", bounds::picture_side(w))?,
        checked("size", bounds::picture_side(h))?,
    );
    if let Some(slot) = m.picture_slot {
        if let Some(Value::Picture(flags)) = m.global_mut(slot) {
            flags.keep_aspect = keep;
        }
    }
    m.picture.flags.keep_aspect = keep;
    Ok(())
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![
        ("Graphs and 2-D axes", table()),
        ("Legends and markers", legend_table()),
    ]
}

#[rustfmt::skip]
fn table() -> Vec<Builtin> {
    let mut out = vec![
        builtin!("path graph(real f(real), real a, real b, int n = ngraph, interpolate join = operator --)", "The graph of f over [a, b]: n + 1 points (x, f(x)) evenly spaced (in log10(x) on a log x axis), joined by join (operator .. for a smooth curve).", m; |f: Value, a: f64, b: f64, n: i64, j: Join| graph_fn(m, &f, (a, b, n), j)),
        builtin!("path graph(pair z(real), real a, real b, int n = ngraph, interpolate join = operator --)", "The parametric graph of z(t) for t in [a, b]: n + 1 points, joined by join.", m; |f: Value, a: f64, b: f64, n: i64, j: Join| {
            sample(m, (a, b, n), j, |m, t| {
                let z = call_pair(m, &f, t)?;
                scale_point(m, "graph", z)
            })
        }),
        builtin!("path graph(real x(real), real y(real), real a, real b, int n = ngraph, interpolate join = operator --)", "The parametric graph of (x(t), y(t)) for t in [a, b]: n + 1 points, joined by join.", m; |fx: Value, fy: Value, a: f64, b: f64, n: i64, j: Join| {
            sample(m, (a, b, n), j, |m, t| {
                let z = Vec2::new(call_real(m, &fx, t)?, call_real(m, &fy, t)?);
                scale_point(m, "graph", z)
            })
        }),
        builtin!("path graph(pair[] z, interpolate join = operator --)", "The points joined by join (straight segments by default).", m; |z: Array, j: Join| {
            let pts = z.borrow().iter().map(Vec2::from_value).collect::<Result<Vec<_>, _>>()?;
            graph_points(m, pts, j)
        }),
        builtin!("path graph(real[] x, real[] y, interpolate join = operator --)", "The points (x[i], y[i]) joined by join; x and y of one length.", m; |x: Vec<f64>, y: Vec<f64>, j: Join| graph_arrays(m, x, y, j)),
        builtin!("void scale(scaleT x, scaleT y = x)", "How graphs and axes map values from now on: scale(Linear, Log) draws y at log10(y).", m; |x: ScaleKind, y: ScaleKind| {
            m.picture.graph.scale = (x, y);
        }),
        builtin!("void size(real width, real height, bool keepAspect)", "Fit the picture into width × height bp; keepAspect = IgnoreAspect stretches it to fill both.", m; |w: f64, h: f64, k: bool| size_aspect(m, w, h, k)),
        builtin!("void xaxis(picture pic = currentpicture, Label L = \"\", axis axis = YZero, real xmin = -infinity, real xmax = infinity, pen p = currentpen, ticks ticks = NoTicks, arrowbar arrow = None, bool above = false)", "graph's x axis from xmin to xmax (default: across what the picture draws) where axis puts it, with ticks and the label L.", m; |pic: PictureFlags, l: LabelSpec, ax: AxisPlacement, a: f64, b: f64, p: Pen, t: TicksSpec, ar: ArrowSpec, above: bool| axis2(m, false, AxisArgs { pic, label: l, placement: ax, range: (a, b), pen: p, ticks: t, arrow: ar, above })),
        builtin!("void yaxis(picture pic = currentpicture, Label L = \"\", axis axis = XZero, real ymin = -infinity, real ymax = infinity, pen p = currentpen, ticks ticks = NoTicks, arrowbar arrow = None, bool above = false)", "graph's y axis from ymin to ymax (default: across what the picture draws) where axis puts it, with ticks and the label L.", m; |pic: PictureFlags, l: LabelSpec, ax: AxisPlacement, a: f64, b: f64, p: Pen, t: TicksSpec, ar: ArrowSpec, above: bool| axis2(m, true, AxisArgs { pic, label: l, placement: ax, range: (a, b), pen: p, ticks: t, arrow: ar, above })),
        builtin!("void xequals(picture pic = currentpicture, Label L = \"\", real x, bool extend = false, real ymin = -infinity, real ymax = infinity, pen p = currentpen, ticks ticks = NoTicks, arrowbar arrow = None, bool above = true)", "A y axis at x (yaxis(L, XEquals(x), ymin, ymax, …)).", m; |pic: PictureFlags, l: LabelSpec, x: f64, _e: bool, a: f64, b: f64, p: Pen, t: TicksSpec, ar: ArrowSpec, above: bool| {
            let placement = AxisPlacement { name: "XEquals", values: (x, 0.0) };
            axis2(m, true, AxisArgs { pic, label: l, placement, range: (a, b), pen: p, ticks: t, arrow: ar, above })
        }),
        builtin!("void yequals(picture pic = currentpicture, Label L = \"\", real y, bool extend = false, real xmin = -infinity, real xmax = infinity, pen p = currentpen, ticks ticks = NoTicks, arrowbar arrow = None, bool above = true)", "An x axis at y (xaxis(L, YEquals(y), xmin, xmax, …)).", m; |pic: PictureFlags, l: LabelSpec, y: f64, _e: bool, a: f64, b: f64, p: Pen, t: TicksSpec, ar: ArrowSpec, above: bool| {
            let placement = AxisPlacement { name: "YEquals", values: (y, 0.0) };
            axis2(m, false, AxisArgs { pic, label: l, placement, range: (a, b), pen: p, ticks: t, arrow: ar, above })
        }),
        builtin!("axis YEquals(real y)", "An x axis at y (in the y axis' values).", |y: f64| placement("YEquals", y)),
        builtin!("axis XEquals(real x)", "A y axis at x.", |x: f64| placement("XEquals", x)),
        builtin!("void xlimits(picture pic = currentpicture, real min = -infinity, real max = infinity, bool crop = NoCrop)", "Make axes without limits span x from min to max (an infinite end: what is drawn); the drawing is not cut.", m; |_pic: PictureFlags, a: f64, b: f64, c: bool| limits(m, false, a, b, c)),
        builtin!("void ylimits(picture pic = currentpicture, real min = -infinity, real max = infinity, bool crop = NoCrop)", "Make axes without limits span y from min to max.", m; |_pic: PictureFlags, a: f64, b: f64, c: bool| limits(m, true, a, b, c)),
    ];
    out.extend([
        builtin!("ticks Ticks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "Major and minor ticks on both sides of the axis, labelled: automatic spacing as asy chooses it, or N intervals (n minor ones in each), or Step (step) apart; Size, size in bp; format a printf format (\"$%.2f$\", \"%\" for no labels).", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("Ticks", 0, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), TickModifier::None, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks Ticks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, tickmodifier modify, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "Ticks with a tickmodifier: Ticks(NoZero) leaves out the tick at 0.", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, md: TickModifier, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("Ticks", 0, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), md, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks LeftTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "Ticks on the left of the axis' direction (above an x axis, left of a y axis), labelled on the other side; arguments as Ticks.", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("LeftTicks", -1, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), TickModifier::None, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks LeftTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, tickmodifier modify, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "LeftTicks with a tickmodifier (NoZero).", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, md: TickModifier, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("LeftTicks", -1, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), md, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks RightTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "Ticks on the right of the axis' direction (below an x axis, right of a y axis), labelled beyond them; arguments as Ticks.", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("RightTicks", 1, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), TickModifier::None, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks RightTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, tickmodifier modify, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "RightTicks with a tickmodifier (NoZero).", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, md: TickModifier, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("RightTicks", 1, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), md, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks Ticks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "Ticks at the values Ticks (labelled), none between.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("Ticks", 0, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, Vec::new())))),
        builtin!("ticks Ticks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real[] ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "Ticks at the values Ticks (labelled) and minor ones at ticks.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, small: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("Ticks", 0, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, small)))),
        builtin!("ticks LeftTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "LeftTicks at the values Ticks (labelled), none between.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("LeftTicks", -1, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, Vec::new())))),
        builtin!("ticks LeftTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real[] ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "LeftTicks at the values Ticks (labelled) and minor ones at ticks.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, small: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("LeftTicks", -1, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, small)))),
        builtin!("ticks RightTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "RightTicks at the values Ticks (labelled), none between.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("RightTicks", 1, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, Vec::new())))),
        builtin!("ticks RightTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real[] ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "RightTicks at the values Ticks (labelled) and minor ones at ticks.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, small: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks("RightTicks", 1, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, small)))),
    ]);
    out
}

fn placement(name: &'static str, v: f64) -> Result<Value, RtError> {
    if !v.is_finite() {
        return Err(RtError::new(format!(
            "{name}: {} is not a finite number",
            Value::Real(v)
        )));
    }
    Ok(Value::Axis(AxisPlacement {
        name,
        values: (v, 0.0),
    }))
}

pub fn constants() -> Vec<Constant> {
    let mut out = vec![
        Constant {
            name: "infinity",
            ty: "real",
            doc: "Asymptote's name of positive infinity (inf): the default limits of axes.",
            value: Value::Real(f64::INFINITY),
        },
        Constant {
            name: "ngraph",
            ty: "int",
            doc: "The number of intervals graph samples a function in (100).",
            value: Value::Int(NGRAPH),
        },
        Constant {
            name: "operator --",
            ty: "interpolate",
            doc: "graph's join by straight segments (the default).",
            value: Value::Interpolate(Join::Straight),
        },
        Constant {
            name: "operator ..",
            ty: "interpolate",
            doc: "graph's join by a smooth curve through the points.",
            value: Value::Interpolate(Join::Smooth),
        },
        Constant {
            name: "Linear",
            ty: "scaleT",
            doc: "A linear axis scale.",
            value: Value::ScaleT(ScaleKind::Linear),
        },
        Constant {
            name: "Log",
            ty: "scaleT",
            doc: "A base-10 logarithmic axis scale.",
            value: Value::ScaleT(ScaleKind::Log),
        },
        Constant {
            name: "NoTicks",
            ty: "ticks",
            doc: "An axis without ticks.",
            value: Value::Ticks(Rc::new(TicksSpec::none())),
        },
        Constant {
            name: "Ticks",
            ty: "ticks",
            doc: "Labelled ticks on both sides, spaced as asy chooses.",
            value: Value::Ticks(Rc::new(TicksSpec::sided(0))),
        },
        Constant {
            name: "LeftTicks",
            ty: "ticks",
            doc: "Labelled ticks on the left of the axis' direction.",
            value: Value::Ticks(Rc::new(TicksSpec::sided(-1))),
        },
        Constant {
            name: "RightTicks",
            ty: "ticks",
            doc: "Labelled ticks on the right of the axis' direction.",
            value: Value::Ticks(Rc::new(TicksSpec::sided(1))),
        },
        Constant {
            name: "NoZero",
            ty: "tickmodifier",
            doc: "Leave out the tick at 0 (Ticks(NoZero)).",
            value: Value::TickModifier(TickModifier::NoZero),
        },
        Constant {
            name: "Crop",
            ty: "bool",
            doc: "xlimits' crop: cut the drawing at the limits (not supported by DQ).",
            value: Value::Bool(true),
        },
        Constant {
            name: "NoCrop",
            ty: "bool",
            doc: "xlimits' crop: keep the drawing whole.",
            value: Value::Bool(false),
        },
        Constant {
            name: "IgnoreAspect",
            ty: "bool",
            doc: "size(w, h, IgnoreAspect): stretch the picture to w × h.",
            value: Value::Bool(false),
        },
        Constant {
            name: "KeepAspect",
            ty: "bool",
            doc: "size(w, h, KeepAspect): keep the picture's aspect ratio.",
            value: Value::Bool(true),
        },
    ];
    out.extend(legend_constants());
    for (name, doc) in [
        (
            "YZero",
            "An x axis at y = 0 (y = 1 on a log y axis), tick labels below.",
        ),
        ("XZero", "A y axis at x = 0, tick labels on its left."),
        ("Bottom", "An x axis along the bottom of what is drawn."),
        (
            "Top",
            "An x axis along the top of what is drawn, tick labels above.",
        ),
        (
            "BottomTop",
            "x axes along the bottom and the top (the top one without labels).",
        ),
        ("Left", "A y axis along the left of what is drawn."),
        (
            "Right",
            "A y axis along the right of what is drawn, tick labels on its right.",
        ),
        (
            "LeftRight",
            "y axes along the left and the right (the right one without labels).",
        ),
    ] {
        out.push(Constant {
            name,
            ty: "axis",
            doc,
            value: Value::Axis(AxisPlacement {
                name,
                values: (0.0, 0.0),
            }),
        });
    }
    out
}

from_value!(MarkerSpec, "a marker", Value::Marker(m) => (**m).clone());

from_value!(FillType, "a filltype", Value::FillType(f) => *f);

from_value!(LegendFrame, "a frame", Value::Frame(f) => (**f).clone());

/// `marker(g, p, filltype)`: g in bp, drawn (NoFill) or filled (Fill) with p.
fn marker(g: Path2, p: Pen, fill: FillType) -> Result<Value, RtError> {
    checked("marker", bounds::path2(&g).and(bounds::pen(&p)))?;
    if fill == FillType::UnFill {
        return Err(RtError::new(
            "marker: UnFill makes no mark; use NoFill (the outline) or Fill",
        ));
    }
    if g.nodes.len() > 10_000 {
        return Err(RtError::new(format!(
            "marker: a path of {} nodes is too long for a mark (at most 10000)",
            g.nodes.len()
        )));
    }
    Ok(Value::Marker(Rc::new(MarkerSpec {
        path: g,
        pen: p,
        fill: fill == FillType::Fill,
    })))
}

/// `draw(g, p, arrow, legend, marker)`: the path drawn, its marks at its nodes, its legend
/// entry kept for `legend()`.
fn draw_entry(
    m: &mut dyn Runtime,
    g: &Path2,
    (p, arrow): (Pen, ArrowSpec),
    legend: &LabelSpec,
    mark: Option<MarkerSpec>,
) -> Result<(), RtError> {
    super::draw::draw_path2(m, g, &p, arrow)?;
    if let Some(mk) = mark.as_ref().filter(|mk| !mk.path.nodes.is_empty()) {
        reserve::<Vec2>(m, g.nodes.len().saturating_mul(mk.path.nodes.len()))?;
        m.picture.marks(g.nodes.clone(), mk.clone());
    }
    if !legend.text.is_empty() {
        reserve::<u8>(m, legend.text.len())?;
        if m.picture.graph.legend.len() >= 1000 {
            return Err(RtError::new("draw: a legend of more than 1000 entries"));
        }
        m.picture.graph.legend.push(LegendEntry {
            text: legend.text.clone(),
            pen: legend.pen.clone().unwrap_or(p),
            marker: mark.filter(|mk| !mk.path.nodes.is_empty()),
        });
    }
    Ok(())
}

fn legend(
    m: &dyn Runtime,
    perline: i64,
    margin: (f64, f64),
    line: f64,
    p: Pen,
) -> Result<Value, RtError> {
    if !(1..=1000).contains(&perline) {
        return Err(RtError::new(format!(
            "legend: perline = {perline}: it must be between 1 and 1000"
        )));
    }
    for (what, x) in [
        ("xmargin", margin.0),
        ("ymargin", margin.1),
        ("linelength", line),
    ] {
        if !(x.is_finite() && (0.0..=1000.0).contains(&x)) {
            return Err(RtError::new(format!(
                "legend: {what} = {} bp must be between 0 and 1000",
                Value::Real(x)
            )));
        }
    }
    checked("legend", bounds::pen(&p))?;
    Ok(Value::Frame(Rc::new(LegendFrame {
        entries: m.picture.graph.legend.clone(),
        perline: perline as usize,
        margin,
        line_length: line,
        pen: p,
    })))
}

fn add_frame(
    m: &mut dyn Runtime,
    name: &str,
    f: LegendFrame,
    at: Vec2,
    align: Vec2,
    fill: FillType,
) -> Result<(), RtError> {
    checked(name, bounds::point2(at).and(bounds::point2(align)))?;
    if align.x.abs() > 1e4 || align.y.abs() > 1e4 {
        return Err(RtError::new(format!(
            "{name}: the offset {} is over 10000 bp",
            bounds::show2(align)
        )));
    }
    m.picture.add_frame(PlacedFrame {
        frame: f,
        at,
        align,
        fill,
    });
    Ok(())
}

fn dot_marker(m: &dyn Runtime, p: Pen, fill: FillType) -> Result<Value, RtError> {
    // A dot's size: the pen's width, else dotfactor × the default line width.
    let line = m.picture.default_pen().line_width();
    let d = p.width.unwrap_or(crate::render::DOT_FACTOR * line);
    let circle = crate::render::shapes::ellipse(Vec2::ZERO, d / 2.0, d / 2.0);
    // An outline is drawn with the default line width (the pen's width is the dot's size).
    marker(circle, p.combine(&Pen::width(line)), fill)
}

pub fn legend_table() -> Vec<Builtin> {
    vec![
        builtin!("void draw(path g, pen p = currentpen, arrowbar arrow = None, Label legend)", "Draw a 2-D path and keep legend (its text, p's line) for legend().", m; |g: Path2, p: Pen, a: ArrowSpec, l: LabelSpec| draw_entry(m, &g, (p, a), &l, None)),
        builtin!("void draw(path g, pen p = currentpen, arrowbar arrow = None, Label legend = \"\", marker marker)", "Draw a 2-D path with marker at each of its nodes (and its legend entry, if any).", m; |g: Path2, p: Pen, a: ArrowSpec, l: LabelSpec, mk: MarkerSpec| draw_entry(m, &g, (p, a), &l, Some(mk))),
        builtin!("marker marker(path g, pen p = currentpen, filltype filltype = NoFill)", "A mark: g in bp (marker(scale(2)*unitcircle) is a circle 4 bp across), drawn with p, or filled (Fill).", |g: Path2, p: Pen, f: FillType| marker(g, p, f)),
        builtin!("marker dot(pen p = currentpen, filltype filltype = Fill)", "A dot as a mark, as wide as dot(z, p) draws it.", m; |p: Pen, f: FillType| dot_marker(m, p, f)),
        builtin!("frame legend(int perline = 1, real xmargin = 10, real ymargin = xmargin, real linelength = 50, pen p = currentpen)", "The legend of the entries drawn so far: each entry's line (linelength bp) and label, perline to a row, boxed with p at the margins.", m; |n: i64, x: f64, y: f64, l: f64, p: Pen| legend(m, n, (x, y), l, p)),
        builtin!("void add(frame f, pair position = 0, pair align = 0, filltype filltype = NoFill)", "Put the frame at position (user coordinates), its point toward −align align bp off (add(legend(), point(E), 20E, UnFill)); UnFill clears its box.", m; |f: LegendFrame, at: Vec2, al: Vec2, ft: FillType| add_frame(m, "add", f, at, al, ft)),
        builtin!("void attach(frame f, pair position = 0, pair align = 0, filltype filltype = NoFill)", "As add: in DQ every frame counts in the picture's size.", m; |f: LegendFrame, at: Vec2, al: Vec2, ft: FillType| add_frame(m, "attach", f, at, al, ft)),
        builtin!("pair point(picture pic = currentpicture, pair dir, bool user = true)", "The point of the box of what is drawn so far toward dir (point(E): the middle of its right side), in user coordinates.", m; |_pic: PictureFlags, d: Vec2, _u: bool| {
            checked("point", bounds::point2(d))?;
            m.picture
                .user_point(d)
                .map_err(|e| RtError::new(e.message))?
                .ok_or_else(|| RtError::new("point: nothing is drawn yet, so the picture has no box"))
        }),
    ]
}

pub fn legend_constants() -> Vec<Constant> {
    vec![
        Constant {
            name: "nomarker",
            ty: "marker",
            doc: "No marks.",
            value: Value::Marker(Rc::new(MarkerSpec::none())),
        },
        Constant {
            name: "NoFill",
            ty: "filltype",
            doc: "Draw the outline only.",
            value: Value::FillType(FillType::NoFill),
        },
        Constant {
            name: "Fill",
            ty: "filltype",
            doc: "Fill with the pen.",
            value: Value::FillType(FillType::Fill),
        },
        Constant {
            name: "UnFill",
            ty: "filltype",
            doc: "Clear (paint white) the frame's box first.",
            value: Value::FillType(FillType::UnFill),
        },
    ]
}
