//! PDF output: the picture's vector shapes (see [`super::vector`]) as one page of PDF drawing
//! operators, through `pdf-writer`. One pixel of the PNG at its base size is one bp (a PDF
//! point), so the page is as many bp wide and high as that PNG is pixels; labels are glyph
//! outlines, so the file needs no font; translucency is an `ExtGState` per opacity used.

use super::raster::{fit_picture, for_each_reported, Output};
use super::scene::{Prim, Rgba};
use super::strokes;
use super::vector::{self, Seg, Shape};
use super::RenderError;
use crate::algebra::Vec2;
use crate::guard::Guard;
use pdf_writer::types::{LineCapStyle, LineJoinStyle};
use pdf_writer::{Content, Filter, Finish, Name, Pdf, Rect, Ref, TextStr};
use std::collections::BTreeMap;
use std::io::Write;

/// Bytes of the content stream compressed between two questions to the guard.
const BYTES_PER_CHECK: usize = 1 << 16;

/// The circle's control-point distance for a quarter arc drawn as one cubic Bézier, as a
/// fraction of the radius: 4/3 (√2 − 1).
const KAPPA: f64 = 0.552_284_749_830_793_4;

pub(crate) fn render(
    prims3: &[Prim],
    prims2: &[Prim],
    output: &Output,
) -> Result<Vec<u8>, RenderError> {
    let (w, h, f) = fit_picture(prims3, prims2, output)?;
    let guard = output.guard;
    let mut page = PageContent::new(h as f64);
    let plan = strokes::plan(prims3, prims2, &f, guard)?;
    for_each_reported(&plan, output, |op| {
        if let Some(s) = vector::op_shape(&plan, op, &f, guard)? {
            page.shape(&s, (w, h));
        }
        Ok(())
    })?;
    let (content, opacities) = page.finish();
    let compressed = deflate(&content, guard)?;
    drop(content);

    let catalog = Ref::new(1);
    let pages = Ref::new(2);
    let page_id = Ref::new(3);
    let content_id = Ref::new(4);
    let info = Ref::new(5);
    let first_state = 6;
    let mut pdf = Pdf::new();
    pdf.catalog(catalog).pages(pages);
    pdf.pages(pages).kids([page_id]).count(1);
    {
        let mut pg = pdf.page(page_id);
        pg.parent(pages)
            .media_box(Rect::new(0.0, 0.0, w as f32, h as f32))
            .contents(content_id);
        let mut resources = pg.resources();
        let mut states = resources.ext_g_states();
        for (k, _) in opacities.iter().enumerate() {
            states.pair(
                Name(state_name(k).as_bytes()),
                Ref::new(first_state + k as i32),
            );
        }
        states.finish();
        resources.finish();
    }
    pdf.stream(content_id, &compressed)
        .filter(Filter::FlateDecode);
    for (k, alpha) in opacities.iter().enumerate() {
        pdf.ext_graphics(Ref::new(first_state + k as i32))
            .stroking_alpha(*alpha)
            .non_stroking_alpha(*alpha);
    }
    pdf.document_info(info).producer(TextStr("DQ"));
    guard.check()?;
    Ok(pdf.finish())
}

/// The name of the `k`th opacity's graphics state in the page's resources.
fn state_name(k: usize) -> String {
    format!("A{k}")
}

/// The page's drawing operators, in pixels (y down) under a flip to PDF's y up, and the
/// opacities they use.
struct PageContent {
    /// The flip to y down and the line style, before everything.
    header: Vec<u8>,
    /// What is drawn up to the last clip (wrapped in it).
    done: Vec<u8>,
    content: Content,
    /// Opacity in thousandths → its index among the page's graphics states.
    opacities: BTreeMap<u16, usize>,
}

impl PageContent {
    fn new(height: f64) -> PageContent {
        let mut header = Content::new();
        header.transform([1.0, 0.0, 0.0, -1.0, 0.0, height as f32]);
        header.set_line_cap(LineCapStyle::RoundCap);
        header.set_line_join(LineJoinStyle::RoundJoin);
        PageContent {
            header: header.finish().into_vec(),
            done: Vec::new(),
            content: Content::new(),
            opacities: BTreeMap::new(),
        }
    }

    fn shape(&mut self, shape: &Shape, (w, h): (u32, u32)) {
        let (color, dashed, excluded) = match shape {
            Shape::Clip { outline } => return self.clip(outline),
            Shape::Fill { color, .. } | Shape::Dot { color, .. } => (*color, false, &[][..]),
            Shape::Stroke {
                color,
                dash,
                excluded,
                ..
            } => (*color, dash.is_some(), &excluded[..]),
        };
        // Opacity, dashes and clips are set inside a saved state, so that the next shape
        // starts from none; colours and widths are set by every shape that uses them.
        let scoped = color.a < 1.0 || dashed || !excluded.is_empty();
        if scoped {
            self.content.save_state();
        }
        // A split run of a curve keeps to its side of each joint: the page less the region
        // beyond it, even-odd, each clip intersecting the last.
        for poly in excluded {
            self.content.rect(0.0, 0.0, w as f32, h as f32);
            self.polyline(poly);
            self.content.close_path();
            self.content.clip_even_odd();
            self.content.end_path();
        }
        if color.a < 1.0 {
            let name = self.opacity(color.a);
            self.content.set_parameters(Name(name.as_bytes()));
        }
        let (r, g, b) = rgb(color);
        match shape {
            Shape::Fill { outline, seam, .. } => {
                self.content.set_fill_rgb(r, g, b);
                self.outline(outline);
                if *seam {
                    self.content.set_stroke_rgb(r, g, b);
                    self.content.set_line_width(1.0);
                    self.content.fill_nonzero_and_stroke();
                } else {
                    self.content.fill_nonzero();
                }
            }
            Shape::Stroke {
                pts, width, dash, ..
            } => {
                self.content.set_stroke_rgb(r, g, b);
                self.content.set_line_width(*width as f32);
                if let Some((pattern, offset)) = dash {
                    self.content
                        .set_dash_pattern(pattern.iter().map(|&v| num(v)), num(*offset));
                }
                self.polyline(pts);
                self.content.stroke();
            }
            Shape::Dot { centre, radius, .. } => {
                self.content.set_fill_rgb(r, g, b);
                self.circle(*centre, *radius);
                self.content.fill_nonzero();
            }
            Shape::Clip { .. } => {}
        }
        if scoped {
            self.content.restore_state();
        }
    }

    /// `clip(g)`: everything so far inside a saved state clipped to the outline (PDF clips
    /// only what follows, so what came before is moved after the clip).
    fn clip(&mut self, outline: &[Seg]) {
        let before = std::mem::replace(&mut self.content, Content::new()).finish();
        self.content.save_state();
        self.outline(outline);
        self.content.clip_nonzero();
        self.content.end_path();
        let mut wrapped = std::mem::replace(&mut self.content, Content::new())
            .finish()
            .into_vec();
        // Operators are separated by white space; a finished stream does not end with it.
        wrapped.push(b'\n');
        wrapped.extend_from_slice(&self.done);
        wrapped.extend_from_slice(&before);
        wrapped.push(b'\n');
        self.content.restore_state();
        wrapped.extend_from_slice(&std::mem::replace(&mut self.content, Content::new()).finish());
        wrapped.push(b'\n');
        self.done = wrapped;
    }

    /// A polyline as a path (not yet painted).
    fn polyline(&mut self, pts: &[Vec2]) {
        for (i, &p) in pts.iter().enumerate() {
            if i == 0 {
                self.content.move_to(num(p.x), num(p.y));
            } else {
                self.content.line_to(num(p.x), num(p.y));
            }
        }
    }

    /// The name of the graphics state for opacity `alpha`, made on first use.
    fn opacity(&mut self, alpha: f64) -> String {
        let key = (alpha.clamp(0.0, 1.0) * 1000.0).round() as u16;
        let next = self.opacities.len();
        state_name(*self.opacities.entry(key).or_insert(next))
    }

    fn outline(&mut self, outline: &[Seg]) {
        let c = &mut self.content;
        let mut at = Vec2::ZERO;
        for seg in outline {
            // PDF has only cubics: a quadratic becomes its exact cubic.
            let curve = match *seg {
                Seg::Quad(k, p) => {
                    let (c1, c2) = quad_as_cubic(at, k, p);
                    Some((c1, c2, p))
                }
                Seg::Cubic(c1, c2, p) => Some((c1, c2, p)),
                _ => None,
            };
            match (curve, *seg) {
                (Some((c1, c2, p)), _) => {
                    c.cubic_to(
                        num(c1.x),
                        num(c1.y),
                        num(c2.x),
                        num(c2.y),
                        num(p.x),
                        num(p.y),
                    );
                    at = p;
                }
                (None, Seg::Move(p)) => {
                    c.move_to(num(p.x), num(p.y));
                    at = p;
                }
                (None, Seg::Line(p)) => {
                    c.line_to(num(p.x), num(p.y));
                    at = p;
                }
                (None, _) => {
                    c.close_path();
                }
            }
        }
    }

    /// A circle as four cubic quarter arcs.
    fn circle(&mut self, o: Vec2, r: f64) {
        let c = &mut self.content;
        c.move_to(num(o.x + r), num(o.y));
        for [a, b, e] in quarter_arcs(o, r) {
            c.cubic_to(num(a.x), num(a.y), num(b.x), num(b.y), num(e.x), num(e.y));
        }
        c.close_path();
    }

    /// The content stream's bytes and the opacities, in the order of their states' names.
    fn finish(self) -> (Vec<u8>, Vec<f32>) {
        let mut by_index: Vec<(usize, u16)> =
            self.opacities.into_iter().map(|(a, k)| (k, a)).collect();
        by_index.sort_unstable();
        let alphas = by_index
            .into_iter()
            .map(|(_, a)| a as f32 / 1000.0)
            .collect();
        let mut bytes = self.header;
        bytes.push(b'\n');
        bytes.extend_from_slice(&self.done);
        bytes.extend_from_slice(&self.content.finish());
        (bytes, alphas)
    }
}

/// The control points of the cubic Bézier that is the quadratic one from `a` through control
/// `k` to `b` (PDF has cubics only): two thirds of the way from each end to `k`.
fn quad_as_cubic(a: Vec2, k: Vec2, b: Vec2) -> (Vec2, Vec2) {
    (a + (k - a) * (2.0 / 3.0), b + (k - b) * (2.0 / 3.0))
}

/// A circle about `o` of radius `r` as four cubic arcs (two control points and an end each),
/// from `o + (r, 0)` round.
fn quarter_arcs(o: Vec2, r: f64) -> [[Vec2; 3]; 4] {
    let k = r * KAPPA;
    let p = |dx: f64, dy: f64| Vec2::new(o.x + dx, o.y + dy);
    [
        [p(r, k), p(k, r), p(0.0, r)],
        [p(-k, r), p(-r, k), p(-r, 0.0)],
        [p(-r, -k), p(-k, -r), p(0.0, -r)],
        [p(k, -r), p(r, -k), p(r, 0.0)],
    ]
}

/// The content stream compressed for `FlateDecode`, a slice at a time so that the run's
/// limits stop it.
fn deflate(bytes: &[u8], guard: &Guard) -> Result<Vec<u8>, RenderError> {
    let failed = |e: std::io::Error| RenderError::new(format!("cannot compress the PDF: {e}"));
    let mut encoder = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::new(6));
    for chunk in bytes.chunks(BYTES_PER_CHECK) {
        guard.check()?;
        encoder.write_all(chunk).map_err(failed)?;
    }
    encoder.finish().map_err(failed)
}

fn rgb(c: Rgba) -> (f32, f32, f32) {
    let ch = |v: f64| {
        if v.is_nan() {
            0.0
        } else {
            (v.clamp(0.0, 1.0) * 1000.0).round() as f32 / 1000.0
        }
    };
    (ch(c.c.r), ch(c.c.g), ch(c.c.b))
}

/// A coordinate to a hundredth of a pixel, as the SVG writes it.
fn num(v: f64) -> f32 {
    ((v * 100.0).round() / 100.0) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cubic(p: [Vec2; 4], t: f64) -> Vec2 {
        let u = 1.0 - t;
        p[0] * (u * u * u)
            + p[1] * (3.0 * u * u * t)
            + p[2] * (3.0 * u * t * t)
            + p[3] * (t * t * t)
    }

    #[test]
    fn a_quadratic_becomes_the_same_curve_as_a_cubic() {
        let (a, k, b) = (
            Vec2::new(1.0, 2.0),
            Vec2::new(4.0, -3.0),
            Vec2::new(7.0, 5.0),
        );
        let (c1, c2) = quad_as_cubic(a, k, b);
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            let u = 1.0 - t;
            let quad = a * (u * u) + k * (2.0 * u * t) + b * (t * t);
            assert!((cubic([a, c1, c2, b], t) - quad).norm() < 1e-12, "t = {t}");
        }
    }

    #[test]
    fn the_four_arcs_stay_on_the_circle() {
        let (o, r) = (Vec2::new(3.0, -2.0), 5.0);
        let mut from = Vec2::new(o.x + r, o.y);
        for [c1, c2, end] in quarter_arcs(o, r) {
            assert!(((end - o).norm() - r).abs() < 1e-12);
            for i in 0..=16 {
                let p = cubic([from, c1, c2, end], i as f64 / 16.0);
                // The best four-arc approximation strays 0.027% of the radius at most.
                assert!(((p - o).norm() - r).abs() < 3e-4 * r, "{p:?}");
            }
            from = end;
        }
        assert_eq!(from, Vec2::new(o.x + r, o.y), "the circle closes");
    }

    #[test]
    fn each_opacity_gets_one_graphics_state() {
        let mut page = PageContent::new(10.0);
        let names: Vec<String> = [0.5, 0.25, 0.5, 0.5004]
            .iter()
            .map(|&a| page.opacity(a))
            .collect();
        assert_eq!(names, ["A0", "A1", "A0", "A0"]);
        assert_eq!(page.finish().1, vec![0.5, 0.25]);
    }
}
