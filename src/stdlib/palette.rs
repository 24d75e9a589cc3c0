//! Asymptote's palette module, for surfaces: the palettes `Grayscale`, `Rainbow`, `Wheel` and
//! `Gradient` (pen arrays built as palette.asy builds them), `palette(f, palette)` mapping
//! values to pens, and a surface coloured by a function of its points: `s.map(f)` and
//! `s.colors(…)` (three_surface.asy's methods).

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::draw::checked;
use super::Builtin;
use crate::algebra::Vec2;
use crate::render::{bounds, shapes, ArrowSpec, LabelSpec, Pen, Rgb, Surface};
use crate::runtime::{RtError, Runtime};
use crate::syntax::ast::Span;
use crate::value::{Array, Value};
use std::rc::Rc;

fn rgb(r: f64, g: f64, b: f64) -> Rgb {
    Rgb { r, g, b }
}

fn pens(m: &mut dyn Runtime, colors: Vec<Rgb>) -> Result<Value, RtError> {
    m.check_array_len(colors.len())?;
    super::draw::reserve::<Pen>(m, colors.len())?;
    Ok(Value::array(
        colors
            .into_iter()
            .map(|c| Value::Pen(Rc::new(Pen::color(c))))
            .collect(),
    ))
}

/// The number of colours asked for, as an array length (the limits are checked on making it).
fn count(name: &str, n: i64, least: i64) -> Result<usize, RtError> {
    if n < least {
        return Err(RtError::new(format!(
            "{name}: NColors must be at least {least}, found {n}"
        )));
    }
    usize::try_from(n).map_err(|_| RtError::new(format!("{name}: {n} colours is too many")))
}

/// palette.asy's `Grayscale`: gray(i/(n − 1)), i = 0 … n − 1.
fn grayscale(n: usize) -> Vec<Rgb> {
    let step = 1.0 / (n as f64 - 1.0);
    (0..n)
        .map(|i| {
            let x = i as f64 * step;
            rgb(x, x, x)
        })
        .collect()
}

/// palette.asy's `Rainbow`: five runs of k colours (blue-violet to blue, to cyan, to green,
/// to yellow, to red) and red, k = ⌈(n − 1)/5⌉ (n at least 6).
fn rainbow(n: usize) -> Vec<Rgb> {
    let n = n.max(6);
    let k = (n - 1).div_ceil(5);
    let mut out = Vec::with_capacity(5 * k + 1);
    let step = 1.0 / k as f64;
    let runs: [fn(f64) -> Rgb; 5] = [
        |t| rgb(1.0 - t, 0.0, 1.0),
        |t| rgb(0.0, t, 1.0),
        |t| rgb(0.0, 1.0, 1.0 - t),
        |t| rgb(t, 1.0, 0.0),
        |t| rgb(1.0, 1.0 - t, 0.0),
    ];
    for run in runs {
        out.extend((0..k).map(|i| run(i as f64 * step)));
    }
    out.push(rgb(1.0, 0.0, 0.0));
    out
}

/// palette.asy's `Wheel`: six runs of k colours round the colour wheel, k = ⌈n/6⌉ (n at
/// least 7).
fn wheel(n: usize) -> Vec<Rgb> {
    let n = n.max(7);
    let k = n.div_ceil(6);
    let step = 1.0 / k as f64;
    let runs: [fn(f64) -> Rgb; 6] = [
        |t| rgb(1.0, 0.0, t),
        |t| rgb(1.0 - t, 0.0, 1.0),
        |t| rgb(0.0, t, 1.0),
        |t| rgb(0.0, 1.0, 1.0 - t),
        |t| rgb(t, 1.0, 0.0),
        |t| rgb(1.0, 1.0 - t, 0.0),
    ];
    let mut out = Vec::with_capacity(6 * k);
    for run in runs {
        out.extend((0..k).map(|i| run(i as f64 * step)));
    }
    out
}

/// palette.asy's `Gradient`: n colours from each pen to the next, interpolated linearly.
fn gradient(n: usize, stops: &[Rgb]) -> Vec<Rgb> {
    let step = if n > 1 { 1.0 / (n as f64 - 1.0) } else { 1.0 };
    let mut out = Vec::with_capacity(n * stops.len().saturating_sub(1));
    for w in stops.windows(2) {
        let (a, b) = (w[0], w[1]);
        out.extend((0..n).map(|j| {
            let t = j as f64 * step;
            rgb(
                a.r * (1.0 - t) + b.r * t,
                a.g * (1.0 - t) + b.g * t,
                a.b * (1.0 - t) + b.b * t,
            )
        }));
    }
    out
}

/// `Gradient(NColors = 256 ... pen[] p)`: an optional count first, then the pens, given one
/// by one or as one array.
fn gradient_call(m: &mut dyn Runtime, args: &[Value]) -> Result<Value, RtError> {
    let (n, rest) = match args.first() {
        Some(Value::Int(n)) => (count("Gradient", *n, 1)?, &args[1..]),
        _ => (256, args),
    };
    let mut stops = Vec::new();
    for a in rest {
        match a {
            Value::Pen(p) => stops.push(p.rgb()),
            Value::Array(items) => {
                for p in items.borrow().iter() {
                    stops.push(Pen::from_value(p)?.rgb());
                }
            }
            other => {
                return Err(RtError::new(format!(
                    "Gradient takes pens (or a pen[]) after the number of colours, not {}",
                    crate::value::value_type(other)
                        .map_or_else(|| "this value".to_string(), |t| format!("a {t}"))
                )))
            }
        }
    }
    if stops.len() < 2 {
        return Err(RtError::new(
            "Gradient: at least 2 colors must be specified",
        ));
    }
    m.check_array_len(n.saturating_mul(stops.len() - 1))?;
    pens(m, gradient(n, &stops))
}

/// A palette's pens as they index: a copy of the array's values.
fn pen_list(palette: &Array) -> Vec<Value> {
    palette.borrow().clone()
}

/// The finite values of `f`, each checked, and their least and greatest.
fn range<'a>(values: impl Iterator<Item = &'a f64>) -> Result<(f64, f64), RtError> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for &x in values {
        if !x.is_finite() {
            return Err(RtError::new(format!(
                "palette: the value {} is not finite, so it has no colour",
                Value::Real(x)
            )));
        }
        lo = lo.min(x);
        hi = hi.max(x);
    }
    Ok((lo, hi))
}

/// palette.asy's rule: the pen at round((x − min)·(n − 1)/(max − min)), all the first
/// pen when the values are all equal.
fn index_of(x: f64, (lo, hi): (f64, f64), n: usize) -> usize {
    let step = if hi == lo {
        0.0
    } else {
        (n as f64 - 1.0) / (hi - lo)
    };
    (((x - lo) * step).round() as usize).min(n - 1)
}

fn palette1(m: &mut dyn Runtime, f: &[f64], palette: &Array) -> Result<Value, RtError> {
    let pal = pen_list(palette);
    if pal.is_empty() {
        return Ok(Value::array(Vec::new()));
    }
    let r = range(f.iter())?;
    m.check_array_len(f.len())?;
    Ok(Value::array(
        f.iter()
            .map(|&x| pal[index_of(x, r, pal.len())].clone())
            .collect(),
    ))
}

fn palette2(m: &mut dyn Runtime, f: &[Vec<f64>], palette: &Array) -> Result<Value, RtError> {
    let pal = pen_list(palette);
    let r = range(f.iter().flatten())?;
    m.check_array_len(f.len())?;
    let mut rows = Vec::with_capacity(f.len());
    for row in f {
        m.check_array_len(row.len())?;
        rows.push(Value::array(if pal.is_empty() {
            Vec::new()
        } else {
            row.iter()
                .map(|&x| pal[index_of(x, r, pal.len())].clone())
                .collect()
        }));
    }
    Ok(Value::array(rows))
}

fn surface_of(v: &Value) -> Result<&Rc<Surface>, RtError> {
    match v {
        Value::Surface(s) => Ok(s),
        _ => Err(RtError::new(
            "internal error: a surface method without its surface",
        )),
    }
}

/// `s.map(f)`: f at the four corners of each face, in the order of `s.colors` (f is
/// called once a grid point).
fn map(m: &mut dyn Runtime, s: &Surface, f: &Value) -> Result<Value, RtError> {
    if s.points.len() < (s.nu + 1) * (s.nv + 1) {
        return Err(RtError::new("map: the surface has no grid of points"));
    }
    m.check_array_len(s.points.len())?;
    let mut at = Vec::with_capacity(s.points.len());
    for &p in &s.points {
        match m.call_value(f, &[Value::Triple(p)], Span::default())? {
            Value::Real(x) => at.push(x),
            Value::Int(n) => at.push(n as f64),
            _ => return Err(RtError::new("internal error: map's function gave no real")),
        }
    }
    let idx = |i: usize, j: usize| i * (s.nv + 1) + j;
    m.check_array_len(s.nu * s.nv)?;
    let mut faces = Vec::with_capacity(s.nu * s.nv);
    for i in 0..s.nu {
        m.check_array_len(4 * s.nv)?;
        for j in 0..s.nv {
            let corners = [idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)];
            faces.push(Value::array(
                corners.iter().map(|&k| Value::Real(at[k])).collect(),
            ));
        }
    }
    Ok(Value::array(faces))
}

/// `s.colors(c)`: one list of four pens a face, as `palette(s.map(f), …)` makes them.
fn colors(m: &mut dyn Runtime, s: &Surface, c: &Array) -> Result<(), RtError> {
    let c = c.borrow();
    let faces = s.nu * s.nv;
    if c.len() != faces {
        return Err(RtError::new(format!(
            "colors: {} colour lists for a surface of {faces} faces (one list of 4 pens a face, \
             as palette(s.map(f), …) makes them)",
            c.len()
        )));
    }
    super::draw::reserve::<[Rgb; 4]>(m, faces)?;
    let mut out = Vec::with_capacity(faces);
    for (k, face) in c.iter().enumerate() {
        // A step for each few faces, as arrays are charged by their elements.
        if k % 16 == 0 {
            m.charge(1)?;
        }
        let face = Array::from_value(face)?;
        let face = face.borrow();
        if face.len() != 4 {
            return Err(RtError::new(format!(
                "colors: face {k} has {} pens, not one for each of its 4 corners",
                face.len()
            )));
        }
        let mut corners = [Rgb::BLACK; 4];
        for (corner, p) in corners.iter_mut().zip(face.iter()) {
            *corner = Pen::from_value(p)?.rgb();
        }
        out.push(corners);
    }
    *s.colors.borrow_mut() = out;
    Ok(())
}

/// The most strips a palette bar is painted as (a palette of more colours is sampled).
const MAX_STRIPS: usize = 256;

/// `palette(L, min, max, initial, final, palette, p, labels)`: the bar in the box from
/// `initial` to `final`, along its longer side (min at the initial end), outlined with p,
/// with `labels` values from min to max beside it and L beyond its max end.
#[allow(clippy::too_many_arguments)]
fn palette_bar(
    m: &mut dyn Runtime,
    label: &LabelSpec,
    (lo, hi): (f64, f64),
    (a, b): (Vec2, Vec2),
    palette: &Array,
    p: &Pen,
    labels: i64,
) -> Result<(), RtError> {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(RtError::new(format!(
            "palette: the range {} to {} is not two finite values, the first below the second",
            Value::Real(lo),
            Value::Real(hi)
        )));
    }
    checked(
        "palette",
        bounds::point2(a).and(bounds::point2(b)).and(bounds::pen(p)),
    )?;
    if a.x == b.x || a.y == b.y {
        return Err(RtError::new(
            "palette: initial and final are the corners of the bar, so they must differ in x and in y",
        ));
    }
    if !(0..=100).contains(&labels) {
        return Err(RtError::new(format!(
            "palette: {labels} labels; give between 0 and 100"
        )));
    }
    let pal = pen_list(palette);
    if pal.is_empty() {
        return Err(RtError::new("palette: the palette has no pens"));
    }
    let vertical = (b.y - a.y).abs() >= (b.x - a.x).abs();
    // The point at fraction t from the min end, on the side from c0 to c1 across.
    let at = |t: f64, across: f64| {
        if vertical {
            Vec2::new(a.x + (b.x - a.x) * across, a.y + (b.y - a.y) * t)
        } else {
            Vec2::new(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * across)
        }
    };
    let strips = pal.len().min(MAX_STRIPS);
    super::draw::reserve::<(Vec2, crate::render::Join)>(m, strips * 5)?;
    for k in 0..strips {
        let (t0, t1) = (k as f64 / strips as f64, (k + 1) as f64 / strips as f64);
        let pick = if strips == 1 {
            0
        } else {
            (k as f64 * (pal.len() - 1) as f64 / (strips - 1) as f64).round() as usize
        };
        let colour = Pen::from_value(&pal[pick.min(pal.len() - 1)])?;
        let strip = shapes::box_path(at(t0, 0.0), at(t1, 1.0));
        m.picture
            .fill_path2(&strip, &colour.combine(&Pen::opacity(1.0)));
    }
    let outline = shapes::box_path(a, b);
    super::draw::draw_path2(m, &outline, p, ArrowSpec::NONE)?;
    // The labels on the side of larger x (vertical) or smaller y (horizontal).
    let (side, align) = if vertical {
        (if b.x > a.x { 1.0 } else { 0.0 }, Vec2::new(1.0, 0.0))
    } else {
        (if b.y < a.y { 1.0 } else { 0.0 }, Vec2::new(0.0, -1.0))
    };
    let n = labels as usize;
    for i in 0..n {
        let t = if n == 1 {
            0.5
        } else {
            i as f64 / (n - 1) as f64
        };
        let v = lo + (hi - lo) * t;
        let tick = at(t, side);
        let text = super::kinematics::short(if v.abs() < (hi - lo) * 1e-12 { 0.0 } else { v });
        super::draw::label2(m, &format!("${text}$"), tick, align, p)?;
    }
    if !label.text.is_empty() {
        let (end, away) = if vertical {
            (
                at(1.0, 0.5),
                Vec2::new(0.0, if b.y > a.y { 1.0 } else { -1.0 }),
            )
        } else {
            (
                at(1.0, 0.5),
                Vec2::new(if b.x > a.x { 1.0 } else { -1.0 }, 0.0),
            )
        };
        let align = label.align.unwrap_or(away);
        super::draw::label2(m, &label.text, end, align, &label.pen_or(p))?;
    }
    Ok(())
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Palettes", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        builtin!("pen[] Grayscale(int NColors = 256)", "NColors greys from black to white (palette.asy's).", m; |n: i64| {
            let n = count("Grayscale", n, 2)?;
            m.check_array_len(n)?;
            pens(m, grayscale(n))
        }),
        builtin!("pen[] Rainbow(int NColors = 32766)", "palette.asy's rainbow: blue-violet, blue, cyan, green, yellow to red, 5⌈(NColors − 1)/5⌉ + 1 pens.", m; |n: i64| {
            let n = count("Rainbow", n, 1)?;
            m.check_array_len(n.max(6))?;
            pens(m, rainbow(n))
        }),
        builtin!("pen[] Wheel(int NColors = 32766)", "palette.asy's colour wheel: magenta, blue, cyan, green, yellow, red back toward magenta, 6⌈NColors/6⌉ pens.", m; |n: i64| {
            let n = count("Wheel", n, 1)?;
            m.check_array_len(n.max(7))?;
            pens(m, wheel(n))
        }),
        Builtin {
            sig: "pen[] Gradient(...)",
            doc: "Gradient(int NColors = 256 ... pen[] p): NColors colours from each pen of p to the next, linearly (palette.asy's); the pens one by one or as an array.",
            imp: gradient_call,
        },
        builtin!("pen[] palette(real[] f, pen[] palette)", "The pen of each value: palette[round((f[i] − min f)·(n − 1)/(max f − min f))] (all the first when the values are equal), as palette.asy's.", m; |f: Vec<f64>, p: Array| palette1(m, &f, &p)),
        builtin!("pen[][] palette(real[][] f, pen[] palette)", "palette of each value of f, min and max over all of f: with s.map(f), the colours of s.colors.", m; |f: Vec<Vec<f64>>, p: Array| palette2(m, &f, &p)),
        builtin!("void palette(Label L, real min, real max, pair initial, pair final, pen[] palette, pen p = currentpen, int labels = 5)", "A palette bar in the box from initial to final (its corners), along its longer side from min to max, outlined with p, with `labels` values beside it and L beyond its max end (asy's palette with bounds(min, max), in the picture's 2-D coordinates).", m; |l: LabelSpec, lo: f64, hi: f64, a: Vec2, b: Vec2, pal: Array, p: Pen, n: i64| palette_bar(m, &l, (lo, hi), (a, b), &pal, &p, n)),
        builtin!("void palette(real min, real max, pair initial, pair final, pen[] palette, pen p = currentpen, int labels = 5)", "The palette bar without a title.", m; |lo: f64, hi: f64, a: Vec2, b: Vec2, pal: Array, p: Pen, n: i64| palette_bar(m, &LabelSpec::default(), (lo, hi), (a, b), &pal, &p, n)),
        builtin!("real[][] surface.map(real f(triple))", "f at the four corners of each face (face (i, j) of the grid at i·nv + j; corners (i,j), (i+1,j), (i+1,j+1), (i,j+1)), as three_surface.asy's.", m; |s: Value, f: Value| {
            let s = surface_of(&s)?.clone();
            map(m, &s, &f)
        }),
        builtin!("void surface.colors(pen[][] palette)", "Colour the corners of each face (one list of 4 pens a face, as palette(s.map(f), …) gives): drawn, each face is shaded between them.", m; |s: Value, c: Array| {
            let s = surface_of(&s)?.clone();
            colors(m, &s, &c)
        }),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_palettes_have_palette_asys_lengths_and_ends() {
        // asy: Rainbow().length = 32766, Rainbow(10).length = 11, Wheel(10).length = 12,
        // Grayscale(5)[1] = gray(0.25), Gradient(3, red, blue)[1] = (0.5, 0, 0.5).
        assert_eq!(rainbow(32766).len(), 32766);
        assert_eq!(rainbow(10).len(), 11);
        assert_eq!(rainbow(2).len(), 6);
        assert_eq!(wheel(10).len(), 12);
        assert_eq!(wheel(32766).len(), 32766);
        let r = rainbow(10);
        assert_eq!((r[0], r[10]), (rgb(1.0, 0.0, 1.0), rgb(1.0, 0.0, 0.0)));
        assert_eq!(r[1], rgb(0.5, 0.0, 1.0));
        assert_eq!(grayscale(5)[1], rgb(0.25, 0.25, 0.25));
        let g = gradient(3, &[rgb(1.0, 0.0, 0.0), rgb(0.0, 0.0, 1.0)]);
        assert_eq!(
            g,
            vec![rgb(1.0, 0.0, 0.0), rgb(0.5, 0.0, 0.5), rgb(0.0, 0.0, 1.0)]
        );
        assert_eq!(
            gradient(
                2,
                &[rgb(0.0, 0.0, 0.0), rgb(1.0, 1.0, 1.0), rgb(0.0, 0.0, 0.0)]
            )
            .len(),
            4
        );
    }

    #[test]
    fn values_index_the_palette_by_rounding_as_palette_asy() {
        // n = 5 pens over [0, 1]: 0.12 → round(0.48) = 0, 0.13 → round(0.52) = 1, 1 → 4.
        let r = (0.0, 1.0);
        assert_eq!(index_of(0.12, r, 5), 0);
        assert_eq!(index_of(0.13, r, 5), 1);
        assert_eq!(index_of(1.0, r, 5), 4);
        assert_eq!(index_of(3.0, (3.0, 3.0), 5), 0);
    }
}
