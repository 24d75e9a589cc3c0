//! The picture's primitives as vector shapes, for the vector formats (SVG, PDF): each
//! primitive of the PNG, fitted the same way, as an outline in pixels (y down) with its paint.
//! Labels become the outlines of their glyphs, so a file needs no font to show as the PNG.

use super::bounds::MAX_PEN_SIZE;
use super::raster::{dash_offset, glyph_scale, label_origin, line_pixels, ok, Fit};
use super::scene::{Prim, Rgba, StrokeStyle};
use super::seams::Split;
use super::strokes::{Op, Plan};
use super::tex::{self, Layout};
use super::RenderError;
use crate::algebra::Vec2;
use crate::guard::Guard;
use ab_glyph::{Font, OutlineCurve, ScaleFont};

/// Glyphs outlined between two questions to the guard.
const GLYPHS_PER_CHECK: usize = 256;

/// One step of an outline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Seg {
    Move(Vec2),
    Line(Vec2),
    /// Control point, end.
    Quad(Vec2, Vec2),
    /// Two control points, end.
    Cubic(Vec2, Vec2, Vec2),
    Close,
}

/// What a primitive is drawn as.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Shape {
    /// A filled outline (nonzero winding). `seam`: an opaque face, also stroked 1 px wide in
    /// its colour with round joins, as in the PNG, so that neighbouring faces show no
    /// anti-aliasing seams.
    Fill {
        outline: Vec<Seg>,
        color: Rgba,
        seam: bool,
    },
    /// A polyline stroked with round caps and joins; `dash`: the pattern (px) and where in it
    /// the line starts; `excluded`: regions it must not paint (a run of a curve split by the
    /// depth order, continued into its neighbours and kept to its own side of each joint).
    Stroke {
        pts: Vec<Vec2>,
        color: Rgba,
        width: f64,
        dash: Option<(Vec<f64>, f64)>,
        excluded: Vec<Vec<Vec2>>,
    },
    /// A filled disc.
    Dot {
        centre: Vec2,
        radius: f64,
        color: Rgba,
    },
    /// `clip(g)`: what is painted before it kept only inside the outline (nonzero winding).
    Clip { outline: Vec<Seg> },
}

/// The shape a primitive is drawn as; `None` for one with nothing to draw (a point that is
/// not finite, a line cut away under its heads, a label of no glyphs).
pub(crate) fn shape(prim: &Prim, f: &Fit, guard: &Guard) -> Result<Option<Shape>, RenderError> {
    Ok(match prim {
        Prim::Face { pts, fill, .. } => {
            let q: Vec<Vec2> = pts.iter().map(|&p| f.px(p)).collect();
            if q.is_empty() || !q.iter().all(|&p| ok(p)) {
                return Ok(None);
            }
            Some(Shape::Fill {
                outline: polygon(&q),
                color: *fill,
                seam: fill.a >= 1.0,
            })
        }
        Prim::Line {
            pts, style, phase, ..
        } => line_pixels(pts, f).map(|q| stroke(q, style, *phase * f.s, f, Vec::new())),
        Prim::Dot {
            at, radius, color, ..
        } => {
            let c = f.px(*at);
            ok(c).then(|| Shape::Dot {
                centre: c,
                radius: radius.max(0.3),
                color: *color,
            })
        }
        Prim::Label {
            at,
            align,
            layout,
            color,
        } => {
            let c = f.px(*at);
            if !ok(c) {
                return Ok(None);
            }
            let outline = glyph_outlines(layout, c, *align, guard)?;
            (!outline.is_empty()).then_some(Shape::Fill {
                outline,
                color: *color,
                seam: false,
            })
        }
        Prim::Clip { pts } => {
            let q: Vec<Vec2> = pts.iter().map(|&p| f.px(p)).collect();
            Some(Shape::Clip {
                outline: polygon(&super::clip::to_window(&q)),
            })
        }
    })
}

/// The shapes of one step of the painting plan: a primitive, or a run of a curve stroked as
/// one path (see `strokes`).
pub(crate) fn op_shape(
    plan: &Plan,
    op: Op,
    f: &Fit,
    guard: &Guard,
) -> Result<Option<Shape>, RenderError> {
    match op {
        Op::Prim(p) => shape(p, f, guard),
        Op::Run(r) => {
            let run = &plan.runs[r];
            Ok(match Split::of(&plan.runs, r, f) {
                Some(split) => {
                    let excluded = split
                        .excluded()
                        .into_iter()
                        .filter(|poly| poly.len() >= 3 && poly.iter().all(|&p| ok(p)))
                        .collect();
                    Some(stroke(split.whole, run.style, split.dash_at, f, excluded))
                }
                None => line_pixels(&run.pts, f)
                    .map(|q| stroke(q, run.style, run.phase * f.s, f, Vec::new())),
            })
        }
    }
}

/// A polyline in pixels stroked with `style`, its dash pattern starting `dash_at` px along it.
fn stroke(
    pts: Vec<Vec2>,
    style: &StrokeStyle,
    dash_at: f64,
    f: &Fit,
    excluded: Vec<Vec<Vec2>>,
) -> Shape {
    let width = if style.width.is_finite() {
        style.width.clamp(0.0, MAX_PEN_SIZE) * f.k
    } else {
        0.0
    };
    Shape::Stroke {
        pts,
        color: style.color,
        width,
        dash: style.dash.as_ref().and_then(|d| {
            let d: Vec<f64> = d.iter().map(|v| v * f.k).collect();
            let offset = dash_offset(&d, dash_at);
            drawable_dash(&d, offset).then_some((d, offset))
        }),
        excluded,
    }
}

/// Whether a dash pattern is drawn as one, by the PNG's rule (`raster::dash`): entries finite
/// and not negative, a period of at least a pixel; a line with another is drawn solid.
fn drawable_dash(pattern: &[f64], offset: f64) -> bool {
    pattern.iter().all(|v| v.is_finite() && *v >= 0.0)
        && pattern.iter().sum::<f64>() >= 1.0
        && offset.is_finite()
}

/// A closed polygon through `q`.
fn polygon(q: &[Vec2]) -> Vec<Seg> {
    let mut out: Vec<Seg> = q
        .iter()
        .enumerate()
        .map(|(i, &p)| if i == 0 { Seg::Move(p) } else { Seg::Line(p) })
        .collect();
    out.push(Seg::Close);
    out
}

/// A label's glyphs as one outline, placed exactly as the PNG places them.
fn glyph_outlines(
    layout: &Layout,
    c: Vec2,
    align: Vec2,
    guard: &Guard,
) -> Result<Vec<Seg>, RenderError> {
    let mut out = Vec::new();
    let Some(fonts) = tex::fonts() else {
        return Ok(out);
    };
    let origin = label_origin(layout, c, align, 1.0);
    for (i, g) in layout.glyphs.iter().enumerate() {
        if i % GLYPHS_PER_CHECK == 0 {
            guard.check()?;
        }
        let font = fonts.get(g.face);
        let scaled = font.as_scaled(glyph_scale(font, g.size));
        let (hs, vs) = (
            scaled.h_scale_factor() as f64,
            scaled.v_scale_factor() as f64,
        );
        let (gx, gy) = (origin.x + g.x, origin.y - g.y);
        if !ok(Vec2::new(gx, gy)) {
            continue;
        }
        // The glyph the layout chose (a grown delimiter, a script prime), not the character's.
        let Some(outline) = font.outline(g.id) else {
            continue;
        };
        // Font units (y up) to pixels (y down) at the glyph's pen position.
        let px = |p: ab_glyph::Point| Vec2::new(gx + p.x as f64 * hs, gy - p.y as f64 * vs);
        let mut last: Option<Vec2> = None;
        for curve in &outline.curves {
            let (start, end) = match curve {
                OutlineCurve::Line(a, b) => (px(*a), px(*b)),
                OutlineCurve::Quad(a, _, b) => (px(*a), px(*b)),
                OutlineCurve::Cubic(a, _, _, b) => (px(*a), px(*b)),
            };
            // A curve that does not start where the last ended begins a new contour.
            if last.is_none_or(|l| (l.x - start.x).abs() > 1e-6 || (l.y - start.y).abs() > 1e-6) {
                if last.is_some() {
                    out.push(Seg::Close);
                }
                out.push(Seg::Move(start));
            }
            out.push(match curve {
                OutlineCurve::Line(_, _) => Seg::Line(end),
                OutlineCurve::Quad(_, c1, _) => Seg::Quad(px(*c1), end),
                OutlineCurve::Cubic(_, c1, c2, _) => Seg::Cubic(px(*c1), px(*c2), end),
            });
            last = Some(end);
        }
        if last.is_some() {
            out.push(Seg::Close);
        }
    }
    // Fraction bars and radical overbars, as closed rectangles of the same outline.
    for r in &layout.rules {
        let (x, y) = (origin.x + r.x, origin.y - r.y - r.height);
        let corners = [
            Vec2::new(x, y),
            Vec2::new(x + r.width, y),
            Vec2::new(x + r.width, y + r.height),
            Vec2::new(x, y + r.height),
        ];
        if corners.iter().all(|&p| ok(p)) {
            out.extend(polygon(&corners));
        }
    }
    Ok(out)
}
