//! Asymptote's 2-D shapes and fills: `unitcircle`, `circle`, `arc`, `ellipse`, `box`,
//! `unitsquare`, `polygon`; `fill`, `filldraw`, `unfill`, `clip`. The shapes are
//! `render::shapes`'s; this file checks the arguments and adds fills to the picture.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::draw::{checked, draw_path2, reserve};
use super::{Builtin, Constant};
use crate::algebra::Vec2;
use crate::render::{bounds, intersect, shapes, ArrowSpec, Join, Path2, Pen, Rgb};
use crate::runtime::{RtError, Runtime};
use crate::value::Value;
use std::rc::Rc;

/// The most sides `polygon(n)` makes.
const MAX_SIDES: i64 = 100_000;

fn path(g: Path2) -> Value {
    Value::Path(Rc::new(g))
}

/// A finite length in range (a radius, a semi-axis), or the error of `name` about `what`.
fn length(name: &str, what: &str, r: f64) -> Result<f64, RtError> {
    if r.is_finite() && r.abs() <= bounds::MAX_COORD {
        Ok(r)
    } else {
        Err(RtError::new(format!(
            "{name}: {what} {} is not a finite number in range",
            bounds::show(r)
        )))
    }
}

fn angle(name: &str, a: f64) -> Result<f64, RtError> {
    if a.is_finite() {
        Ok(a)
    } else {
        Err(RtError::new(format!(
            "{name}: the angle {} is not a finite number of degrees",
            bounds::show(a)
        )))
    }
}

fn centre(name: &str, c: Vec2) -> Result<Vec2, RtError> {
    checked(name, bounds::point2(c))?;
    Ok(c)
}

fn arc(c: Vec2, r: f64, a1: f64, a2: f64, ccw: Option<bool>) -> Result<Value, RtError> {
    let c = centre("arc", c)?;
    let r = length("arc", "the radius", r)?;
    let (a1, a2) = (angle("arc", a1)?, angle("arc", a2)?);
    Ok(path(shapes::arc(c, r, a1, a2, ccw.unwrap_or(a2 >= a1))))
}

fn arc_through(c: Vec2, z1: Vec2, z2: Vec2, ccw: bool) -> Result<Value, RtError> {
    checked(
        "arc",
        bounds::point2(c)
            .and(bounds::point2(z1))
            .and(bounds::point2(z2)),
    )?;
    let unit = |z: Vec2, what: &str| {
        let d = z - c;
        let n = d.norm();
        if n > 0.0 && n.is_finite() {
            Ok(d / n)
        } else {
            Err(RtError::new(format!(
                "arc: {what} is the centre (or too far from it): an arc needs a direction"
            )))
        }
    };
    let (u1, u2) = (unit(z1, "z1")?, unit(z2, "z2")?);
    Ok(path(shapes::arc_toward(c, (z1 - c).norm(), u1, u2, ccw)))
}

fn polygon(n: i64) -> Result<Value, RtError> {
    if !(1..=MAX_SIDES).contains(&n) {
        return Err(RtError::new(format!(
            "polygon: the number of sides must be between 1 and {MAX_SIDES}, found {n}"
        )));
    }
    Ok(path(shapes::polygon(n as usize)))
}

/// A fill's path: finite, and cyclic (asy: "non-cyclic path cannot be filled").
fn fillable(name: &str, g: &Path2) -> Result<(), RtError> {
    checked(name, bounds::path2(g))?;
    if !g.cyclic {
        return Err(RtError::new(format!(
            "{name}: the path is not cyclic, so it has no inside to fill: close it with `--cycle` \
             (or `..cycle`)"
        )));
    }
    Ok(())
}

fn fill(m: &mut dyn Runtime, name: &str, g: &Path2, p: &Pen) -> Result<(), RtError> {
    fillable(name, g)?;
    checked(name, bounds::pen(p))?;
    reserve::<(Vec2, Join)>(m, g.nodes.len())?;
    m.picture.fill_path2(g, p);
    Ok(())
}

/// `unfill(g)`: the inside of g painted with the background (white in every output format),
/// which is what asy's clearing of it shows on its white page.
fn unfill(m: &mut dyn Runtime, g: &Path2) -> Result<(), RtError> {
    let white = Pen::color(Rgb {
        r: 1.0,
        g: 1.0,
        b: 1.0,
    })
    .combine(&Pen::opacity(1.0));
    fill(m, "unfill", g, &white)
}

/// `clip(g)`: what is drawn so far kept only inside g, as asy's (a 2-D picture only).
fn clip(m: &mut dyn Runtime, g: &Path2) -> Result<(), RtError> {
    fillable("clip", g)?;
    if m.picture.has_3d() {
        return Err(RtError::new(
            "clip: the picture has 3-D items, and DQ clips 2-D pictures only",
        ));
    }
    reserve::<(Vec2, Join)>(m, g.nodes.len())?;
    m.picture.clip2(g);
    Ok(())
}

/// `intersectionpoints(p, q)`: a step charged for each pair of segments compared.
fn intersection_points(m: &mut dyn Runtime, p: &Path2, q: &Path2) -> Result<Value, RtError> {
    checked("intersectionpoints", bounds::path2(p).and(bounds::path2(q)))?;
    if p.nodes.is_empty() || q.nodes.is_empty() {
        return Err(RtError::new(
            "intersectionpoints: a path is empty (it has no points to meet the other's)",
        ));
    }
    let single = |g: &Path2| g.to_cubics().is_empty() && g.nodes.len() == 1;
    let cubics = |g: &Path2| {
        let c = g.to_cubics();
        // A one-point path is the degenerate segment at its point.
        if single(g) {
            vec![[g.nodes[0]; 4]]
        } else {
            c
        }
    };
    let (a, b) = (cubics(p), cubics(q));
    let found =
        intersect::intersection_points(&a, &b, |work| m.charge(work)).map_err(|h| match h {
            intersect::Halt::Budget(e) => e,
            intersect::Halt::TooMany => RtError::new(format!(
                "intersectionpoints: more than {} crossings: the paths share a curved piece",
                intersect::MAX_CROSSINGS
            )),
        })?;
    m.check_array_len(found.len())?;
    Ok(Value::array(found.into_iter().map(Value::Pair).collect()))
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("2-D shapes and fills", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        builtin!("path circle(pair c, real r)", "The circle about c of radius r: shift(c)*scale(r)*unitcircle (four Bézier arcs, starting at c + (r, 0)).", |c: Vec2, r: f64| {
            Ok::<_, RtError>(path(shapes::ellipse(centre("circle", c)?, length("circle", "the radius", r)?, r)))
        }),
        builtin!("path ellipse(pair c, real a, real b)", "The ellipse about c with semi-axes a (along x) and b: shift(c)*scale(a,b)*unitcircle.", |c: Vec2, a: f64, b: f64| {
            let c = centre("ellipse", c)?;
            Ok::<_, RtError>(path(shapes::ellipse(c, length("ellipse", "the semi-axis", a)?, length("ellipse", "the semi-axis", b)?)))
        }),
        builtin!("path arc(pair c, real r, real angle1, real angle2)", "The arc about c of radius r from angle1 to angle2 (degrees): counterclockwise if angle2 >= angle1, else clockwise; a subpath of circle(c, r).", |c: Vec2, r: f64, a1: f64, a2: f64| arc(c, r, a1, a2, None)),
        builtin!("path arc(pair c, real r, real angle1, real angle2, bool direction)", "The arc about c of radius r from angle1 to angle2 (degrees), counterclockwise for CCW, clockwise for CW.", |c: Vec2, r: f64, a1: f64, a2: f64, d: bool| arc(c, r, a1, a2, Some(d))),
        builtin!("path arc(pair c, pair z1, pair z2, bool direction = CCW)", "The arc about c from z1 toward the ray through z2, of radius |z1 - c|, in the given direction.", |c: Vec2, z1: Vec2, z2: Vec2, d: bool| arc_through(c, z1, z2, d)),
        builtin!("path box(pair a, pair b)", "The rectangle with opposite corners a and b: a--(b.x,a.y)--b--(a.x,b.y)--cycle.", |a: Vec2, b: Vec2| {
            checked("box", bounds::point2(a).and(bounds::point2(b)))?;
            Ok::<_, RtError>(path(shapes::box_path(a, b)))
        }),
        builtin!("path polygon(int n)", "The regular n-gon inscribed in the unit circle, its bottom side flat (node i at angle 360(i + 1/2)/n - 90 degrees).", |n: i64| polygon(n)),
        builtin!("pair[] intersectionpoints(path p, path q)", "The points where p and q meet, in the order of p's time, each once (where they share a piece, its ends).", m; |p: Path2, q: Path2| intersection_points(m, &p, &q)),
        builtin!("bool cyclic(path g)", "Whether g is closed (ends with `--cycle` or `..cycle`), as fill needs.", |g: Path2| g.cyclic),
        builtin!("void fill(path g, pen p = currentpen)", "Fill the inside of the cyclic path g (nonzero winding).", m; |g: Path2, p: Pen| fill(m, "fill", &g, &p)),
        builtin!("void filldraw(path g, pen fillpen = currentpen, pen drawpen = currentpen)", "Fill the cyclic path g with fillpen, then draw it with drawpen.", m; |g: Path2, fp: Pen, dp: Pen| {
            fill(m, "filldraw", &g, &fp)?;
            draw_path2(m, &g, &dp, ArrowSpec::default())
        }),
        builtin!("void unfill(path g)", "Paint the inside of the cyclic path g with the background (white), hiding what is drawn there.", m; |g: Path2| unfill(m, &g)),
        builtin!("void clip(path g)", "Keep what is drawn so far only inside the cyclic path g (nonzero winding), and cut the picture's bounds to g's box; what is drawn later is not clipped. 2-D pictures only.", m; |g: Path2| clip(m, &g)),
    ]
}

pub fn constants() -> Vec<Constant> {
    vec![
        Constant {
            name: "unitcircle",
            ty: "path",
            doc: "E..N..W..S..cycle: the unit circle as four Bézier arcs (as Asymptote's).",
            value: path(shapes::unit_circle()),
        },
        Constant {
            name: "unitsquare",
            ty: "path",
            doc: "box((0,0), (1,1)).",
            value: path(shapes::box_path(Vec2::ZERO, Vec2::new(1.0, 1.0))),
        },
    ]
}
