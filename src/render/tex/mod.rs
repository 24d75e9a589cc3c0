//! Labels typeset as LaTeX sets them, in the Latin Modern Math font built into the binary:
//! text outside `$…$` upright; inside, TeX's math — letters italic, digits upright, scripts
//! stacked, fractions, radicals, accents, delimiters grown with `\left … \right`, Greek,
//! symbols, operator names, the math alphabets (`\mathbf`, `\mathbb`, …) and the physics
//! package's `\vb` and `\vu`. A command it does not know is left out and named in
//! [`Layout::unsupported`] (the picture reports these; see [`unsupported`]).
//!
//! [`layout()`] turns a label into positioned glyphs and rules (fraction bars, radical
//! overbars). Coordinates are in bp with the origin at the start of the baseline and y up.
//!
//! - `parse`: TeX to a tree of atoms; `symbols`: what commands and characters stand for;
//! - `layout`: the box model, on the math font's MATH table; `fonts`: the embedded fonts.

mod fonts;
mod layout;
mod parse;
mod symbols;

pub use fonts::Face;
pub(crate) use fonts::{fonts, Fonts};
pub(crate) use parse::MAX_NOTED;
pub(crate) use symbols::GREEK;

use ab_glyph::{Font, GlyphId};
use layout::{Ctx, MBox, Setter};
use parse::Style;

/// One glyph placed on the label's baseline frame (bp, y up).
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedGlyph {
    /// The character it shows (for a grown delimiter or radical, the one it grew from).
    pub ch: char,
    pub face: Face,
    /// The glyph in `face` (a larger variant of `ch`'s glyph, for a grown delimiter).
    pub id: GlyphId,
    /// Pen position (left end of the glyph's advance) on its baseline.
    pub x: f64,
    /// Baseline height relative to the label's baseline (positive = raised).
    pub y: f64,
    /// Font size (bp per em).
    pub size: f64,
}

/// A filled rectangle of the label (a fraction's bar, a radical's overbar), in the same
/// frame as the glyphs: `(x, y)` its lower left corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rule {
    pub x: f64,
    pub y: f64,
    pub width: f64,
    pub height: f64,
}

/// A laid-out label.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Layout {
    pub glyphs: Vec<PlacedGlyph>,
    pub rules: Vec<Rule>,
    /// Total advance width.
    pub width: f64,
    /// Ink box: height above and depth below the baseline (both ≥ 0 for non-empty text).
    pub ascent: f64,
    pub descent: f64,
    /// The TeX commands met that are not typeset (`\foo`), each once, in order (at most
    /// the first 32).
    pub unsupported: Vec<String>,
}

/// The label's pieces: text and math, split on unescaped `$` (`\$` is a dollar sign).
fn pieces(text: &str) -> Vec<(bool, String)> {
    let mut out = Vec::new();
    let mut in_math = false;
    let mut chunk = String::new();
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\\' && chars.peek() == Some(&'$') {
            chars.next();
            chunk.push_str(if in_math { "\\$" } else { "$" });
        } else if c == '$' {
            out.push((in_math, std::mem::take(&mut chunk)));
            in_math = !in_math;
        } else {
            chunk.push(c);
        }
    }
    out.push((in_math, chunk));
    out
}

/// The TeX commands of `text` that labels do not typeset, each once, in order.
pub fn unsupported(text: &str) -> Vec<String> {
    let mut names = Vec::new();
    for (math, chunk) in pieces(text) {
        if math {
            parse::parse_math(&chunk, &mut names);
        } else {
            parse::parse_text(&chunk, &mut names);
        }
    }
    names
}

/// Lay out `text` at font size `size` (bp): at most two glyphs a character of `text`.
pub fn layout(text: &str, size: f64) -> Layout {
    let mut unsupported = Vec::new();
    let Some(fonts) = fonts() else {
        return Layout::default();
    };
    let setter = Setter {
        fonts,
        pieces: std::cell::Cell::new(text.chars().count()),
    };
    let mut out = MBox::default();
    for (math, chunk) in pieces(text) {
        let ctx = Ctx {
            style: Style::Text,
            cramped: false,
            size,
            math,
        };
        let nodes = if math {
            parse::parse_math(&chunk, &mut unsupported)
        } else {
            parse::parse_text(&chunk, &mut unsupported)
        };
        let b = setter.list(&nodes, ctx);
        let x = out.width;
        out.glyphs.extend(
            b.glyphs
                .into_iter()
                .map(|g| PlacedGlyph { x: g.x + x, ..g }),
        );
        out.rules
            .extend(b.rules.into_iter().map(|r| Rule { x: r.x + x, ..r }));
        out.width = x + b.width;
    }
    let (ascent, descent) = ink(fonts, &out.glyphs, &out.rules);
    Layout {
        glyphs: out.glyphs,
        rules: out.rules,
        width: out.width.max(0.0),
        ascent,
        descent,
        unsupported,
    }
}

/// The ink's height above and depth below the baseline, from the glyph outlines and rules.
fn ink(fonts: &Fonts, glyphs: &[PlacedGlyph], rules: &[Rule]) -> (f64, f64) {
    let mut asc: f64 = 0.0;
    let mut desc: f64 = 0.0;
    for g in glyphs {
        let font = fonts.get(g.face);
        let upem = f64::from(font.units_per_em().unwrap_or(1000.0));
        if let Some(r) = font.outline(g.id).map(|o| o.bounds) {
            // ab_glyph's outline bounds are y-up font units with min.y the top.
            asc = asc.max(g.y + f64::from(r.min.y.max(r.max.y)) / upem * g.size);
            desc = desc.max(-(g.y + f64::from(r.min.y.min(r.max.y)) / upem * g.size));
        }
    }
    for r in rules {
        asc = asc.max(r.y + r.height);
        desc = desc.max(-r.y);
    }
    (asc, desc)
}

#[cfg(test)]
mod tests;
