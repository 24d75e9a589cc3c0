//! SVG output: the picture's vector shapes (see [`super::vector`]) as SVG elements.

use super::raster::{fit_picture, for_each_reported, Output};
use super::scene::Rgba;
use super::strokes;
use super::vector::{self, Seg, Shape};
use super::RenderError;
use crate::algebra::Vec2;
use std::fmt::Write;

pub(crate) fn render(
    prims3: &[super::scene::Prim],
    prims2: &[super::scene::Prim],
    output: &Output,
) -> Result<String, RenderError> {
    let (w, h, f) = fit_picture(prims3, prims2, output)?;
    let guard = output.guard;
    let mut out = String::new();
    // Writing into a String cannot fail; its growth is measured by the guard's checks.
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}pt" height="{h}pt" viewBox="0 0 {w} {h}">"#
    );
    let _ = writeln!(out, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let plan = strokes::plan(prims3, prims2, &f, guard)?;
    let mut clips = 0;
    // The drawing, apart from the page, so that a clip can put all of it so far in a group.
    let mut body = String::new();
    for_each_reported(&plan, output, |op| {
        if let Some(s) = vector::op_shape(&plan, op, &f, guard)? {
            element(&mut body, &s, (w, h), &mut clips);
        }
        Ok(())
    })?;
    out.push_str(&body);
    out.push_str("</svg>\n");
    Ok(out)
}

fn element(out: &mut String, shape: &Shape, (w, h): (u32, u32), clips: &mut usize) {
    match shape {
        Shape::Clip { outline } => {
            *clips += 1;
            let before = std::mem::take(out);
            let _ = writeln!(
                out,
                r#"<clipPath id="clip{clips}"><path d="{}"/></clipPath>"#,
                path_data(outline)
            );
            let _ = write!(out, r#"<g clip-path="url(#clip{clips})">"#);
            out.push('\n');
            out.push_str(&before);
            out.push_str("</g>\n");
        }
        Shape::Fill {
            outline,
            color,
            seam,
        } => {
            let seam = if *seam {
                format!(
                    r#" stroke="{}" stroke-width="1" stroke-linejoin="round""#,
                    rgb(*color)
                )
            } else {
                String::new()
            };
            let _ = writeln!(
                out,
                r#"<path d="{}" fill="{}"{}{seam}/>"#,
                path_data(outline),
                rgb(*color),
                opacity("fill-opacity", *color)
            );
        }
        Shape::Stroke {
            pts,
            color,
            width,
            dash,
            excluded,
        } => {
            // A split run: one clip path per joint, each the page less the region beyond
            // it; nested groups intersect them.
            let mut ids = Vec::new();
            for poly in excluded {
                *clips += 1;
                let _ = writeln!(
                    out,
                    r#"<clipPath id="seam{clips}"><path clip-rule="evenodd" d="M0 0H{w}V{h}H0Z{}Z"/></clipPath>"#,
                    polyline(poly)
                );
                ids.push(*clips);
            }
            for id in ids.iter().skip(1) {
                let _ = writeln!(out, r#"<g clip-path="url(#seam{id})">"#);
            }
            let clip = ids
                .first()
                .map(|id| format!(r#" clip-path="url(#seam{id})""#))
                .unwrap_or_default();
            let dash = match dash {
                Some((d, offset)) => {
                    let list: Vec<String> = d.iter().map(|v| num(*v)).collect();
                    format!(
                        r#" stroke-dasharray="{}" stroke-dashoffset="{}""#,
                        list.join(" "),
                        num(*offset)
                    )
                }
                None => String::new(),
            };
            let _ = writeln!(
                out,
                r#"<path d="{}" fill="none" stroke="{}"{} stroke-width="{}" stroke-linecap="round" stroke-linejoin="round"{dash}{clip}/>"#,
                polyline(pts),
                rgb(*color),
                opacity("stroke-opacity", *color),
                num(*width)
            );
            for _ in ids.iter().skip(1) {
                out.push_str("</g>\n");
            }
        }
        Shape::Dot {
            centre,
            radius,
            color,
        } => {
            let _ = writeln!(
                out,
                r#"<circle cx="{}" cy="{}" r="{}" fill="{}"{}/>"#,
                num(centre.x),
                num(centre.y),
                num(*radius),
                rgb(*color),
                opacity("fill-opacity", *color)
            );
        }
    }
}

/// An outline as SVG path data.
fn path_data(outline: &[Seg]) -> String {
    let mut d = String::new();
    for seg in outline {
        let _ = match *seg {
            Seg::Move(p) => write!(d, "M{} {}", num(p.x), num(p.y)),
            Seg::Line(p) => write!(d, "L{} {}", num(p.x), num(p.y)),
            Seg::Quad(c, p) => write!(d, "Q{} {} {} {}", num(c.x), num(c.y), num(p.x), num(p.y)),
            Seg::Cubic(c1, c2, p) => write!(
                d,
                "C{} {} {} {} {} {}",
                num(c1.x),
                num(c1.y),
                num(c2.x),
                num(c2.y),
                num(p.x),
                num(p.y)
            ),
            Seg::Close => write!(d, "Z"),
        };
    }
    d
}

fn polyline(q: &[Vec2]) -> String {
    let mut d = String::new();
    for (i, p) in q.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {}",
            if i == 0 { 'M' } else { 'L' },
            num(p.x),
            num(p.y)
        );
    }
    d
}

fn rgb(c: Rgba) -> String {
    let byte = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", byte(c.c.r), byte(c.c.g), byte(c.c.b))
}

/// The attribute for a translucent colour; nothing for an opaque one.
fn opacity(attribute: &str, c: Rgba) -> String {
    if c.a >= 1.0 {
        String::new()
    } else {
        format!(r#" {attribute}="{}""#, num(c.a.clamp(0.0, 1.0)))
    }
}

/// A coordinate to a hundredth of a pixel, without trailing zeros.
fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}
