//! Fitting and painting projected primitives with tiny-skia (and ab_glyph for text).

use super::bounds::{self, MAX_SIDE};
use super::depth::{self, DepthBuffer};
use super::scene::{label_box, Prim, Rgba, StrokeStyle};
use super::seams;
use super::strokes::{self, Op, Plan};
use super::tex::{self, Layout};
use super::{RenderError, MARGIN};
use crate::algebra::Vec2;
use crate::guard::Guard;
use crate::progress::Progress;
use ab_glyph::{point, Font, PxScale};
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Mask, Paint, PathBuilder, Pixmap, PremultipliedColorU8,
    Stroke, StrokeDash, Transform,
};

/// How the picture is output: the size asked for, the unit size if one is fixed, where the
/// painting is reported and what stops it.
pub(crate) struct Output<'a> {
    pub size: (f64, f64),
    pub unitsize: Option<f64>,
    /// Pixels per bp of the PNG (the SVG is in bp).
    pub px_per_bp: f64,
    pub progress: &'a Progress,
    pub guard: &'a Guard,
}

/// Primitives painted between two questions to the guard.
const PRIMS_PER_CHECK: usize = 64;

/// Map from user coordinates (y up) to pixels (y down), and the pixels per bp that line
/// widths, dots, heads and labels (sized in bp) are drawn at.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fit {
    pub s: f64,
    ox: f64,
    oy: f64,
    pub k: f64,
}

impl Fit {
    /// One pixel per unit and per bp, y not flipped (for tests).
    #[cfg(test)]
    pub(crate) fn unit() -> Fit {
        Fit {
            s: 1.0,
            ox: 0.0,
            oy: 0.0,
            k: 1.0,
        }
    }
    /// The same map onto an image `k` times as many pixels across.
    fn scaled(self, k: f64) -> Fit {
        Fit {
            s: self.s * k,
            ox: self.ox * k,
            oy: self.oy * k,
            k: self.k * k,
        }
    }
    pub(crate) fn px(&self, p: Vec2) -> Vec2 {
        Vec2::new(self.ox + self.s * p.x, self.oy - self.s * p.y)
    }
}

type Ext = (Vec2, [f64; 4]);

/// Horizontal and vertical ink ranges at scale s: (xmin, xmax, ymin, ymax) in px (y up).
fn ranges(ext: &[Ext], s: f64) -> (f64, f64, f64, f64) {
    let mut r = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (p, [l, rt, d, u]) in ext {
        r.0 = r.0.min(s * p.x - l);
        r.1 = r.1.max(s * p.x + rt);
        r.2 = r.2.min(s * p.y - d);
        r.3 = r.3.max(s * p.y + u);
    }
    r
}

fn fit(
    ext: &[Ext],
    size: (f64, f64),
    unitsize: Option<f64>,
) -> Result<(u32, u32, Fit), RenderError> {
    let side = |v: f64| {
        bounds::picture_side(v)
            .map(f64::round)
            .map_err(|e| RenderError::picture(format!("cannot fit {e}")))
    };
    let (w, h) = (side(size.0)?, side(size.1)?);
    let (aw, ah) = (w - 2.0 * MARGIN, h - 2.0 * MARGIN);
    let (mut xmin, mut xmax, mut ymin, mut ymax) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (p, _) in ext {
        xmin = xmin.min(p.x);
        xmax = xmax.max(p.x);
        ymin = ymin.min(p.y);
        ymax = ymax.max(p.y);
    }
    let (xspan, yspan) = (xmax - xmin, ymax - ymin);
    let s = match unitsize {
        Some(u) if u.is_finite() && u > 0.0 => u,
        _ => {
            let ok = |s: f64| {
                let r = ranges(ext, s);
                r.1 - r.0 <= aw && r.3 - r.2 <= ah
            };
            if !ok(0.0) {
                // Even drawn at no size, the widths, dots, heads and labels overflow.
                let r = ranges(ext, 0.0);
                return Err(RenderError::picture(format!(
                    "the picture cannot fit in {w} × {h} bp: its line widths, dots, \
                     arrow heads and labels alone take {:.0} × {:.0} bp; give a larger \
                     size() or draw them smaller",
                    (r.1 - r.0 + 2.0 * MARGIN).ceil(),
                    (r.3 - r.2 + 2.0 * MARGIN).ceil()
                )));
            }
            let mut hi = f64::INFINITY;
            if xspan > 0.0 {
                hi = hi.min(aw / xspan);
            }
            if yspan > 0.0 {
                hi = hi.min(ah / yspan);
            }
            if !hi.is_finite() {
                1.0
            } else if ok(hi) {
                hi
            } else {
                let mut lo = 0.0;
                let mut hi = hi;
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if ok(mid) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                if lo > 0.0 {
                    lo
                } else {
                    hi * 1e-3
                }
            }
        }
    };
    let r = ranges(ext, s);
    let (cw, ch) = (r.1 - r.0 + 2.0 * MARGIN, r.3 - r.2 + 2.0 * MARGIN);
    let (iw, ih) = if unitsize.is_some() {
        let (iw, ih) = (cw.ceil(), ch.ceil());
        if !(iw <= MAX_SIDE as f64 && ih <= MAX_SIDE as f64) {
            return Err(RenderError::picture(format!(
                "the picture is too large: {iw:.0} × {ih:.0} bp at {} bp per unit \
                 (at most {MAX_SIDE} a side); use a smaller unitsize",
                bounds::show(s)
            )));
        }
        (iw, ih)
    } else {
        let snap = |c: f64, lim: f64| {
            if lim - c < 1.0 {
                lim
            } else {
                c.ceil().min(lim)
            }
        };
        (snap(cw, w), snap(ch, h))
    };
    let (iw, ih) = (iw.max(1.0), ih.max(1.0));
    // Centre the content in the image.
    let ox = (iw - (r.1 - r.0)) / 2.0 - r.0;
    let oy = (ih - (r.3 - r.2)) / 2.0 + r.3;
    Ok((iw as u32, ih as u32, Fit { s, ox, oy, k: 1.0 }))
}

pub(crate) fn paint(c: Rgba) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(
        Color::from_rgba(
            c.c.r as f32,
            c.c.g as f32,
            c.c.b as f32,
            c.a.clamp(0.0, 1.0) as f32,
        )
        .unwrap_or(Color::BLACK),
    );
    p.anti_alias = true;
    p
}

/// The largest pixel coordinate handed to tiny-skia (or written to SVG). A fitted picture
/// lies within its image; the bound keeps tiny-skia's fixed-point arithmetic, which panics
/// on coordinates near 10⁸, far from overflow whatever reaches it.
const MAX_PIXEL: f64 = (1 << 20) as f64;

/// Whether a point in pixels may be drawn.
pub(crate) fn ok(v: Vec2) -> bool {
    v.x.abs() <= MAX_PIXEL && v.y.abs() <= MAX_PIXEL
}

/// The same ink ranges from fewer extents: at any scale, of the points that share a padding
/// only the extreme ones can bound the ink, so each padding keeps two corners of its points'
/// bounding box. (Faces all share one padding; this makes fitting a surface of a million faces
/// a few passes over a short list instead of sixty over millions.)
#[derive(Clone, Default)]
struct Boxes(std::collections::HashMap<[u64; 4], (Vec2, Vec2)>);

impl Boxes {
    /// Takes in one extent; a non-finite one (which the checks on entry make impossible) is
    /// left out.
    fn add(&mut self, (p, pad): Ext) {
        if !(p.x.is_finite() && p.y.is_finite() && pad.iter().all(|v| v.is_finite())) {
            return;
        }
        let b = self.0.entry(pad.map(f64::to_bits)).or_insert((p, p));
        b.0 = Vec2::new(b.0.x.min(p.x), b.0.y.min(p.y));
        b.1 = Vec2::new(b.1.x.max(p.x), b.1.y.max(p.y));
    }

    /// Asymptote's `bounds.clip`: what is taken in so far cut to the box lo..hi. A point
    /// inside keeps its padding (which may reach a little beyond); one outside moves onto
    /// the box, without its padding.
    fn clip(&mut self, lo: Vec2, hi: Vec2) {
        if !(lo.x <= hi.x && lo.y <= hi.y) {
            return;
        }
        let inside = |p: Vec2| p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
        let onto = |p: Vec2| Vec2::new(p.x.clamp(lo.x, hi.x), p.y.clamp(lo.y, hi.y));
        let mut cut = Boxes::default();
        for (p, pad) in std::mem::take(self).extents() {
            if inside(p) {
                cut.add((p, pad));
            } else {
                cut.add((onto(p), [0.0; 4]));
            }
        }
        *self = cut;
    }

    fn extents(self) -> Vec<Ext> {
        self.0
            .into_iter()
            .flat_map(|(pad, (lo, hi))| {
                let pad = pad.map(f64::from_bits);
                [(lo, pad), (hi, pad)]
            })
            .collect()
    }
}

#[cfg(test)]
fn compact(ext: Vec<Ext>) -> Vec<Ext> {
    let mut boxes = Boxes::default();
    ext.into_iter().for_each(|e| boxes.add(e));
    boxes.extents()
}

/// The box of a clip's points, their y stretched by `y_scale`.
fn clip_box(pts: &[Vec2], y_scale: f64) -> (Vec2, Vec2) {
    let mut lo = Vec2::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in pts {
        let p = Vec2::new(p.x, p.y * y_scale);
        lo = Vec2::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Vec2::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    (lo, hi)
}

/// The picture's size in bp and the map onto it, fitted to `size` (or `unitsize`).
pub(crate) fn fit_picture(
    prims3: &[Prim],
    prims2: &[Prim],
    out: &Output,
) -> Result<(u32, u32, Fit), RenderError> {
    let mut ext = Extents::default();
    ext.add(prims3.iter().chain(prims2), 1.0, out.guard)?;
    ext.fit(out)
}

/// The extents of primitives gathered once, to be fitted with others added (a picture
/// without its arrow heads, then with them at the scale it is fitted to).
#[derive(Clone, Default)]
pub(crate) struct Extents(Boxes);

impl Extents {
    /// Takes in the extents of `prims` with their y stretched by `y_scale` (as
    /// `keepAspect = false` will stretch them; 1 for none).
    pub(crate) fn add<'a>(
        &mut self,
        prims: impl Iterator<Item = &'a Prim>,
        y_scale: f64,
        guard: &Guard,
    ) -> Result<(), RenderError> {
        let mut ext = Vec::new();
        for (i, p) in prims.enumerate() {
            if i % 4096 == 0 {
                guard.check()?;
            }
            if let Prim::Clip { pts } = p {
                let (lo, hi) = clip_box(pts, y_scale);
                self.0.clip(lo, hi);
                continue;
            }
            p.extents(&mut ext);
            ext.drain(..)
                .for_each(|(q, pad)| self.0.add((Vec2::new(q.x, q.y * y_scale), pad)));
        }
        Ok(())
    }

    /// The picture's size and map as [`fit_picture`] gives them.
    pub(crate) fn fit(self, out: &Output) -> Result<(u32, u32, Fit), RenderError> {
        let ext = self.0.extents();
        let (size, unitsize) = (out.size, out.unitsize);
        if ext.is_empty() {
            return Ok((
                1,
                1,
                Fit {
                    s: 1.0,
                    ox: 0.0,
                    oy: 0.0,
                    k: 1.0,
                },
            ));
        }
        fit(&ext, size, unitsize)
    }
}

pub(crate) fn render(
    prims3: &[Prim],
    prims2: &[Prim],
    out: &Output,
) -> Result<Pixmap, RenderError> {
    let (w, h, f) = fit_picture(prims3, prims2, out)?;
    let (w, h, f) = at_resolution(w, h, f, out.px_per_bp)?;
    // Four bytes a pixel, asked of the budget before they are taken.
    out.guard.reserve(w as usize * h as usize * 4)?;
    let mut pm = Pixmap::new(w, h)
        .ok_or_else(|| RenderError::picture(format!("cannot allocate a {w} × {h} image")))?;
    pm.fill(Color::WHITE);
    let plan = strokes::plan(prims3, prims2, &f, out.guard)?;
    if plan
        .runs
        .iter()
        .any(|r| r.before.is_some() || r.after.is_some())
    {
        // The seams' clip mask, a byte a pixel.
        out.guard.reserve(w as usize * h as usize)?;
    }
    let mut seams = seams::Seams::default();
    if !prims3
        .iter()
        .any(|p| matches!(p, Prim::Face { z, .. } if !z.is_empty()))
    {
        for_each_reported(&plan, out, |op| match op {
            Op::Prim(p) => draw(&mut pm, p, &f, out.guard),
            Op::Run(r) => {
                seams.stroke_run(&mut pm, &plan.runs, r, &f, None);
                Ok(())
            }
        })?;
        return Ok(pm);
    }
    // A depth buffer and the depth test's clip mask (one byte a pixel).
    out.guard
        .reserve(w as usize * h as usize * (DepthBuffer::BYTES_PER_PIXEL + 1))?;
    let mut depth = DepthBuffer::new(w, h, depth_tolerance(prims3));
    let mut mask = Mask::new(w, h)
        .ok_or_else(|| RenderError::picture(format!("cannot allocate a {w} × {h} mask")))?;
    let px = |pts: &[Vec2]| -> Vec<Vec2> { pts.iter().map(|&p| f.px(p)).collect() };
    // The opaque faces first, in the painter's order, into the colour and depth buffers,
    // each only where no face already there is in front of it (so that surfaces which cut
    // through each other meet along their intersection); then the rest, each 3-D curve and
    // translucent face only where nothing opaque is in front of it.
    for_each_reported(&plan, out, |op| {
        if let Op::Prim(Prim::Face { pts, fill, z }) = op {
            if fill.a >= 1.0 && !z.is_empty() {
                let q = px(pts);
                if let Some(r) = depth.face_mask(&q, z, &mut mask) {
                    fill_face(&mut pm, &q, *fill, Some(&mask));
                    depth::close(&mut mask, r);
                }
                depth.add_face(&q, z);
            }
        }
        Ok(())
    })?;
    for_each_reported(&plan, out, |op| match op {
        Op::Prim(Prim::Face { pts, fill, z }) if !z.is_empty() => {
            if fill.a < 1.0 {
                let q = px(pts);
                if let Some(r) = depth.face_mask(&q, z, &mut mask) {
                    fill_face(&mut pm, &q, *fill, Some(&mask));
                    depth::close(&mut mask, r);
                }
            }
            Ok(())
        }
        Op::Prim(Prim::Dot { at, z: Some(d), .. }) if !depth.shows(f.px(*at), *d) => Ok(()),
        Op::Prim(p) => draw(&mut pm, p, &f, out.guard),
        Op::Run(r) => {
            let run = &plan.runs[r];
            if run.z.len() == run.pts.len() {
                let half = strokes::ink_half_width(run.style.width, &f);
                if let Some(reg) = depth.line_mask(&px(&run.pts), &run.z, half, &mut mask) {
                    seams.stroke_run(&mut pm, &plan.runs, r, &f, Some(&mut mask));
                    depth::close(&mut mask, reg);
                }
            } else {
                seams.stroke_run(&mut pm, &plan.runs, r, &f, None);
            }
            Ok(())
        }
    })?;
    Ok(pm)
}

/// How far behind a face a curve may be and still show: a thousandth of the 3-D scene's
/// size (the span of its projected points and of their depths), for curves lying on a
/// surface to rounding and to its faces' flatness.
fn depth_tolerance(prims3: &[Prim]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in prims3 {
        if let Prim::Face { pts, z, .. } | Prim::Line { pts, z, .. } = p {
            for (q, d) in pts.iter().zip(z) {
                for (k, v) in [q.x, q.y, *d].into_iter().enumerate() {
                    if v.is_finite() {
                        lo[k] = lo[k].min(v);
                        hi[k] = hi[k].max(v);
                    }
                }
            }
        }
    }
    let span = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
    1e-3 * span
}

/// The image of a picture fitted in bp, `k` pixels per bp: `k` times as many pixels across.
fn at_resolution(w: u32, h: u32, f: Fit, k: f64) -> Result<(u32, u32, Fit), RenderError> {
    let k = if k.is_finite() && k > 0.0 { k } else { 1.0 };
    let (pw, ph) = ((w as f64 * k).round(), (h as f64 * k).round());
    if !(pw <= MAX_SIDE as f64 && ph <= MAX_SIDE as f64) {
        return Err(RenderError::picture(format!(
            "the picture is too large: {pw:.0} × {ph:.0} pixels ({w} × {h} bp at {} pixels \
             per bp; at most {MAX_SIDE} pixels a side); draw it smaller or at fewer \
             pixels per bp (render = N, dq --render N)",
            bounds::show(k)
        )));
    }
    Ok(((pw as u32).max(1), (ph as u32).max(1), f.scaled(k)))
}

/// Calls `paint` on every step of the plan, counting them into the output's progress and
/// stopping when its guard says.
pub(crate) fn for_each_reported<'a>(
    plan: &Plan<'a>,
    out: &Output,
    mut paint: impl FnMut(Op<'a>) -> Result<(), RenderError>,
) -> Result<(), RenderError> {
    let progress = out.progress;
    progress.start_drawing(plan.ops.len());
    for (i, &op) in plan.ops.iter().enumerate() {
        if i.is_multiple_of(PRIMS_PER_CHECK) {
            out.guard.check()?;
            if i.is_multiple_of(4096) {
                progress.set_drawn(i);
            }
        }
        paint(op)?;
    }
    progress.set_drawn(plan.ops.len());
    Ok(())
}

/// A tiny-skia path through pixel points, or `None` if a point is out of bounds (which the
/// fitting makes impossible) or the path is empty.
pub(crate) fn pixel_path(q: &[Vec2], close: bool) -> Option<tiny_skia::Path> {
    let (first, rest) = q.split_first()?;
    if !q.iter().all(|&p| ok(p)) {
        return None;
    }
    let mut pb = PathBuilder::new();
    pb.move_to(first.x as f32, first.y as f32);
    for p in rest {
        pb.line_to(p.x as f32, p.y as f32);
    }
    if close {
        pb.close();
    }
    pb.finish()
}

/// A dash pattern tiny-skia can draw in a bounded number of pieces: entries finite and not
/// negative, a period of at least a pixel (pens' patterns always are).
fn dash(pattern: &[f64], offset: f64) -> Option<StrokeDash> {
    let sane = pattern.iter().all(|v| v.is_finite() && *v >= 0.0);
    if !sane || pattern.iter().sum::<f64>() < 1.0 || !offset.is_finite() {
        return None;
    }
    StrokeDash::new(pattern.iter().map(|&v| v as f32).collect(), offset as f32)
}

/// The largest stroke width handed to tiny-skia, in pixels.
const MAX_STROKE: f64 = bounds::MAX_PEN_SIZE;

fn draw(pm: &mut Pixmap, prim: &Prim, f: &Fit, guard: &Guard) -> Result<(), RenderError> {
    match prim {
        Prim::Face { pts, fill, .. } => {
            let q: Vec<Vec2> = pts.iter().map(|&p| f.px(p)).collect();
            fill_face(pm, &q, *fill, None);
        }
        Prim::Line {
            pts, style, phase, ..
        } => {
            if let Some(q) = line_pixels(pts, f) {
                stroke_pixels(pm, &q, style, *phase * f.s, f, None);
            }
        }
        Prim::Dot {
            at, radius, color, ..
        } => {
            let c = f.px(*at);
            // A dot is at most 6 of the widest lines across.
            let r = if radius.is_finite() {
                radius.clamp(0.3, 3.0 * MAX_STROKE) * f.k
            } else {
                0.3 * f.k
            };
            let circle = ok(c)
                .then(|| PathBuilder::from_circle(c.x as f32, c.y as f32, r as f32))
                .flatten();
            if let Some(path) = circle {
                pm.fill_path(
                    &path,
                    &paint(*color),
                    FillRule::Winding,
                    Transform::identity(),
                    None,
                );
            }
        }
        Prim::Label {
            at,
            align,
            layout,
            color,
        } => {
            let c = f.px(*at);
            if ok(c) {
                draw_label(pm, layout, c, *align, *color, f.k, guard)?;
            }
        }
        Prim::Clip { pts } => {
            let q: Vec<Vec2> = pts.iter().map(|&p| f.px(p)).collect();
            super::clip::whiten_outside(pm, &super::clip::to_window(&q));
        }
    }
    Ok(())
}

/// Fill a face through pixel points `q`, within `clip` if given.
fn fill_face(pm: &mut Pixmap, q: &[Vec2], fill: Rgba, clip: Option<&Mask>) {
    if let Some(path) = pixel_path(q, true) {
        let paint = paint(fill);
        pm.fill_path(
            &path,
            &paint,
            FillRule::Winding,
            Transform::identity(),
            clip,
        );
        if fill.a >= 1.0 {
            // Cover the anti-aliasing seams between neighbouring opaque faces.
            let st = Stroke {
                width: 1.0,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            pm.stroke_path(&path, &paint, &st, Transform::identity(), clip);
        }
    }
}

/// The stroke of a line of `style` through pixel points `q`, with Asymptote's round caps
/// and joins; `dash_at` is where its dash pattern starts, in px of arc length.
pub(crate) fn line_stroke(style: &StrokeStyle, dash_at: f64, f: &Fit) -> Stroke {
    let dash = style.dash.as_ref().and_then(|d| {
        let px: Vec<f64> = d.iter().map(|v| v * f.k).collect();
        dash(&px, dash_offset(&px, dash_at))
    });
    let width = if style.width.is_finite() {
        style.width.clamp(0.0, MAX_STROKE) * f.k
    } else {
        0.0
    };
    Stroke {
        width: width as f32,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        dash,
        ..Stroke::default()
    }
}

/// Stroke the polyline through pixel points `q` once.
pub(crate) fn stroke_pixels(
    pm: &mut Pixmap,
    q: &[Vec2],
    style: &StrokeStyle,
    dash_at: f64,
    f: &Fit,
    clip: Option<&Mask>,
) {
    if let Some(path) = pixel_path(q, false) {
        let st = line_stroke(style, dash_at, f);
        pm.stroke_path(&path, &paint(style.color), &st, Transform::identity(), clip);
    }
}

/// Blend one coverage sample into the pixmap (source-over).
fn blend(pm: &mut Pixmap, x: i64, y: i64, color: Rgba, cov: f64) {
    let (w, h) = (pm.width() as i64, pm.height() as i64);
    if x < 0 || y < 0 || x >= w || y >= h {
        return;
    }
    let a = (cov * color.a).clamp(0.0, 1.0);
    if a <= 0.0 {
        return;
    }
    let px = &mut pm.pixels_mut()[(y * w + x) as usize];
    let inv = 1.0 - a;
    let ch = |src: f64, dst: u8| {
        (src * a * 255.0 + dst as f64 * inv)
            .round()
            .clamp(0.0, 255.0) as u8
    };
    let na = ch(1.0, px.alpha());
    let r = ch(color.c.r, px.red()).min(na);
    let g = ch(color.c.g, px.green()).min(na);
    let b = ch(color.c.b, px.blue()).min(na);
    if let Some(p) = PremultipliedColorU8::from_rgba(r, g, b, na) {
        *px = p;
    }
}

/// A polyline's points in pixels; `None` if fewer than two are left to draw (or a point is not
/// finite).
pub(crate) fn line_pixels(pts: &[Vec2], f: &Fit) -> Option<Vec<Vec2>> {
    let q: Vec<Vec2> = pts.iter().map(|&p| f.px(p)).collect();
    if !q.iter().all(|&p| ok(p)) {
        return None;
    }
    (q.len() >= 2).then_some(q)
}

/// Where in its dash pattern (px) a line starts `at` px along its curve, so that dashes run
/// on across pieces.
pub(crate) fn dash_offset(dash: &[f64], at: f64) -> f64 {
    let total: f64 = dash.iter().sum();
    at.rem_euclid(total.max(1e-9))
}

/// The baseline origin (px, y down) of a label anchored at pixel `c`, at `k` px per bp.
pub(crate) fn label_origin(layout: &Layout, c: Vec2, align: Vec2, k: f64) -> Vec2 {
    let (x0, y0, _, _) = label_box(layout, align, 0.0);
    Vec2::new(c.x + x0 * k, c.y - (y0 + layout.descent) * k)
}

/// The ab_glyph scale at which a glyph of `size` px per em is drawn.
pub(crate) fn glyph_scale(font: &ab_glyph::FontRef<'static>, size: f64) -> PxScale {
    let upem = font.units_per_em().unwrap_or(2048.0);
    PxScale::from((size as f32) * font.height_unscaled() / upem)
}

/// Glyphs drawn between two questions to the guard.
const GLYPHS_PER_CHECK: usize = 8;

/// Draw a laid-out label whose anchor is at pixel `c`. Glyphs wholly outside the image are
/// skipped (the rasteriser would otherwise cover every pixel of their boxes).
fn draw_label(
    pm: &mut Pixmap,
    layout: &Layout,
    c: Vec2,
    align: Vec2,
    color: Rgba,
    k: f64,
    guard: &Guard,
) -> Result<(), RenderError> {
    let Some(fonts) = tex::fonts() else {
        return Ok(());
    };
    let Vec2 { x: ox, y: oy } = label_origin(layout, c, align, k);
    let (w, h) = (pm.width() as f32, pm.height() as f32);
    for (i, g) in layout.glyphs.iter().enumerate() {
        if i % GLYPHS_PER_CHECK == 0 {
            guard.check()?;
        }
        let font = fonts.get(g.face);
        let scale = glyph_scale(font, g.size * k);
        let gx = (ox + g.x * k) as f32;
        let gy = (oy - g.y * k) as f32;
        if !(ok(Vec2::new(gx as f64, gy as f64))) {
            continue;
        }
        let glyph = g.id.with_scale_and_position(scale, point(gx, gy));
        if let Some(og) = font.outline_glyph(glyph) {
            let b = og.px_bounds();
            if b.max.x < 0.0 || b.max.y < 0.0 || b.min.x > w || b.min.y > h {
                continue;
            }
            og.draw(|x, y, cov| {
                blend(
                    pm,
                    b.min.x as i64 + x as i64,
                    b.min.y as i64 + y as i64,
                    color,
                    cov as f64,
                );
            });
        }
    }
    // Fraction bars and radical overbars, in bp from the origin (k px a bp).
    for r in &layout.rules {
        let rect = tiny_skia::Rect::from_xywh(
            (ox + r.x * k) as f32,
            (oy - (r.y + r.height) * k) as f32,
            (r.width * k) as f32,
            (r.height * k) as f32,
        );
        if let Some(rect) = rect {
            pm.fill_rect(rect, &paint(color), Transform::identity(), None);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guard::InterruptHandle;
    use crate::render::pen::Rgb;
    use crate::render::scene::StrokeStyle;

    /// Primitives no checked picture can make, painted straight onto a pixmap: huge, NaN and
    /// infinite coordinates, widths and radii, dash patterns with zero, negative and NaN
    /// entries. Each is drawn, clipped or skipped; none may panic (tiny-skia did, at 10⁸).
    #[test]
    fn hostile_primitives_reach_tiny_skia_harmlessly() {
        let guard = Guard::unbounded(InterruptHandle::default());
        let color = Rgba {
            c: Rgb::new(0.2, 0.4, 0.6),
            a: 1.0,
        };
        let far = [
            1e9,
            -6e8,
            3e7,
            1e300,
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
        ];
        let near = [0.0, 10.0, 31.5, 64.0];
        let mut coords: Vec<f64> = far.to_vec();
        coords.extend(near);
        let mut prims = Vec::new();
        let big_text = tex::layout("$A_g^{\\alpha}$", 1000.0);
        for &x in &coords {
            for &y in &near {
                let a = Vec2::new(x, y);
                let b = Vec2::new(y, x);
                prims.push(Prim::Label {
                    at: a,
                    align: Vec2::new(x, y),
                    layout: big_text.clone(),
                    color,
                });
                prims.push(Prim::Dot {
                    z: None,
                    at: a,
                    radius: x,
                    color,
                });
                prims.push(Prim::Face {
                    z: Vec::new(),
                    pts: vec![a, b, Vec2::new(5.0, 5.0)],
                    fill: color,
                });
                for dash in [
                    None,
                    Some(vec![0.0, 0.0]),
                    Some(vec![-1.0, 2.0]),
                    Some(vec![f64::NAN, 1.0]),
                    Some(vec![0.001, 1e-9]),
                    Some(vec![1.0, 2.0, 3.0]),
                ] {
                    for width in [0.0, 1e9, f64::NAN, -3.0, 2.0] {
                        prims.push(Prim::Line {
                            z: Vec::new(),
                            pts: vec![a, b, Vec2::new(32.0, 0.0)],
                            style: StrokeStyle {
                                color,
                                width,
                                dash: dash.clone(),
                            },
                            phase: x,
                            piece: None,
                        });
                    }
                }
            }
        }
        let mut pm = Pixmap::new(64, 64).unwrap();
        let fit = Fit {
            s: 1.0,
            ox: 0.0,
            oy: 64.0,
            k: 1.0,
        };
        for p in &prims {
            draw(&mut pm, p, &fit, &guard).unwrap();
        }
        // The in-range ones left ink.
        assert!(pm.pixels().iter().any(|p| p.red() != p.blue()));
    }

    #[test]
    fn only_points_within_a_million_pixels_reach_tiny_skia() {
        assert!(ok(Vec2::new(-1e6, 1e6)));
        for v in [2e6, f64::NAN, f64::INFINITY] {
            assert!(!ok(Vec2::new(0.0, v)) && !ok(Vec2::new(v, 0.0)), "{v}");
        }
        assert!(dash(&[8.0, 8.0], 3.0).is_some());
        assert!(dash(&[0.001, 0.5], 0.0).is_none(), "a period under a pixel");
        assert!(dash(&[f64::NAN, 8.0], 0.0).is_none());
        assert!(dash(&[8.0, 8.0], f64::NAN).is_none());
    }

    #[test]
    fn compacted_extents_give_the_same_ranges_at_every_scale() {
        // Points on a wobbly curve with a few shared paddings and some of their own.
        let ext: Vec<Ext> = (0..500)
            .map(|i| {
                let t = i as f64 * 0.37;
                let p = Vec2::new(t.sin() * (1.0 + t), (2.0 * t).cos() - 0.01 * t);
                let pad = match i % 4 {
                    0 => [0.5; 4],
                    1 => [1.25; 4],
                    2 => [3.0, 0.0, 1.0, 7.5],
                    _ => [i as f64 * 0.01, 0.2, 0.0, i as f64 * 0.02],
                };
                (p, pad)
            })
            .collect();
        let small = compact(ext.clone());
        assert_eq!(small.len(), 2 * (3 + 125)); // a box per padding
        for s in [1e-3, 0.5, 1.0, 7.0, 40.0, 1e4] {
            assert_eq!(ranges(&ext, s), ranges(&small, s), "scale {s}");
        }
        assert!(compact(Vec::new()).is_empty());
    }
}
