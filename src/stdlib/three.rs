//! Asymptote's `three` and `graph3` calls beyond DQ's own drawing: `Label` and `L=` on
//! `draw`/`dot`, positions along paths, `Arc`/`circle`, `transform3` values, planar
//! surfaces, graph3's axes with their placements, and the picture settings (`defaultpen`,
//! `render`, `currentpicture.keepAspect`). The rules are three.asy's and graph3.asy's, each
//! cited where it is applied.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::draw::{checked, dot2, dot3, draw_path2, draw_path3, draw_surface, Light};
use super::{Builtin, Constant};
use crate::algebra::{Vec2, Vec3};
use crate::render::pathtime::Measured;
use crate::render::{
    bounds,
    graph::{TickModifier, TicksSpec, MAX_TICKS},
    ArrowSpec, Axis, AxisPlacement, AxisSpec, Join, LabelSpec, Path2, Path3, Pen, PictureFlags,
    Position, Surface, Ticks3, Transform3,
};
use crate::runtime::{RtError, Runtime};
use crate::value::Value;
use std::rc::Rc;

impl FromValue for LabelSpec {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Label(l) => Ok((**l).clone()),
            // A parameter's default `""` (Asymptote's cast of a string to a Label).
            Value::Str(s) => Ok(LabelSpec::text(s)),
            _ => Err(RtError::new("internal error: a built-in expected a Label")),
        }
    }
}

impl FromValue for Position {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Position(p) => Ok(*p),
            Value::Real(t) => Ok(Position::time(*t)),
            Value::Int(n) => Ok(Position::time(*n as f64)),
            _ => Err(RtError::new(
                "internal error: a built-in expected a position",
            )),
        }
    }
}

impl FromValue for Transform3 {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Transform3(t) => Ok(**t),
            _ => Err(RtError::new(
                "internal error: a built-in expected a transform3",
            )),
        }
    }
}

impl FromValue for AxisPlacement {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Axis(a) => Ok(*a),
            _ => Err(RtError::new("internal error: a built-in expected an axis")),
        }
    }
}

impl FromValue for Ticks3 {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Ticks3(t) => Ok(t.clone()),
            _ => Err(RtError::new("internal error: a built-in expected ticks3")),
        }
    }
}

impl FromValue for PictureFlags {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Picture(p) => Ok(*p),
            _ => Err(RtError::new(
                "internal error: a built-in expected a picture",
            )),
        }
    }
}

fn transform(t: Transform3) -> Value {
    Value::Transform3(Rc::new(t))
}

/// `Label(s, align, position, p)`: NoAlign and nullpen leave the alignment and the pen to
/// the call that draws the label, as in Asymptote.
fn label(s: &str, align: Vec2, position: Option<Position>, p: Pen) -> Result<Value, RtError> {
    if !(align.x.is_finite() && align.y.is_finite()) {
        return Err(RtError::new(format!(
            "Label: the alignment {} is not a direction",
            bounds::show2(align)
        )));
    }
    if let Some(pos) = position {
        if !pos.t.is_finite() {
            return Err(RtError::new(format!(
                "Label: the position {pos} is not a finite number"
            )));
        }
    }
    Ok(Value::Label(Rc::new(LabelSpec {
        text: s.to_string(),
        align: (align != Vec2::ZERO).then_some(align),
        position,
        pen: (p != Pen::null()).then_some(p),
    })))
}

/// graph3's axis across the picture's bounds (no ends given), which DQ does not draw.
fn unbounded_axis(name: &str, lo: &str, hi: &str) -> Result<Value, RtError> {
    Err(RtError::new(format!(
        "`{name}` without {lo} and {hi} (an axis across the picture's bounds) is not supported \
         by DQ; give both, e.g. {lo}=-1, {hi}=1"
    )))
}

fn relative(t: f64) -> Result<Value, RtError> {
    if t.is_finite() {
        Ok(Value::Position(Position::relative(t)))
    } else {
        Err(RtError::new(format!(
            "Relative: {} is not a finite fraction",
            Value::Real(t)
        )))
    }
}

fn measured3(name: &str, g: &Path3) -> Result<Measured, RtError> {
    checked(name, bounds::path3(g))?;
    let m = Measured::new3(g);
    if m.is_empty() {
        return Err(RtError::new(format!("{name}: the path is empty")));
    }
    Ok(m)
}

fn measured2(name: &str, g: &Path2) -> Result<Measured, RtError> {
    checked(name, bounds::path2(g))?;
    let m = Measured::new2(g);
    if m.is_empty() {
        return Err(RtError::new(format!("{name}: the path is empty")));
    }
    Ok(m)
}

fn finite_time(name: &str, t: f64) -> Result<f64, RtError> {
    if t.is_finite() {
        Ok(t)
    } else {
        Err(RtError::new(format!(
            "{name}: the time {} is not finite",
            Value::Real(t)
        )))
    }
}

fn path_point3(name: &str, g: &Path3, t: f64, relative: bool) -> Result<Value, RtError> {
    let m = measured3(name, g)?;
    let t = finite_time(name, t)?;
    let t = if relative { m.reltime(t) } else { t };
    m.point(t)
        .map(Value::Triple)
        .ok_or_else(|| RtError::new(format!("{name}: the path is empty")))
}

fn path_point2(name: &str, g: &Path2, t: f64, relative: bool) -> Result<Value, RtError> {
    let m = measured2(name, g)?;
    let t = finite_time(name, t)?;
    let t = if relative { m.reltime(t) } else { t };
    m.point(t)
        .map(|p| Value::Pair(Vec2::new(p.x, p.y)))
        .ok_or_else(|| RtError::new(format!("{name}: the path is empty")))
}

/// A finite, nonzero direction, or the error of `name` about `what`.
fn direction(name: &str, what: &str, v: Vec3) -> Result<Vec3, RtError> {
    checked(name, bounds::point3(v))?;
    v.try_unit()
        .ok_or_else(|| RtError::new(format!("{name}: {what} is the zero vector")))
}

/// three.asy's `unitcircle3`, `X..Y..-X..-Y..cycle`.
fn unit_circle() -> Path3 {
    Path3::from_nodes(vec![Vec3::X, Vec3::Y, -Vec3::X, -Vec3::Y], Join::Smooth).close(Join::Smooth)
}

/// three.asy's `circle(c, r, normal)`: the unit circle turned by `align(unit(normal))`
/// (so it starts where that rotation takes X), scaled by r and moved to c.
fn circle(c: Vec3, r: f64, normal: Vec3) -> Result<Value, RtError> {
    checked("circle", bounds::point3(c))?;
    if !(r.is_finite() && r.abs() <= bounds::MAX_COORD) {
        return Err(RtError::new(format!(
            "circle: the radius {} is not a finite number in range",
            bounds::show(r)
        )));
    }
    let n = direction("circle", "the normal", normal)?;
    let aligned = if normal == Vec3::Z {
        Transform3::IDENTITY
    } else {
        Transform3::align(n)
    };
    let t = Transform3::shift(c)
        .compose(&Transform3::scale(r, r, r))
        .compose(&aligned);
    Ok(Value::Path3(Rc::new(t.apply_path(&unit_circle()))))
}

/// graph3's `nCircle`: the nodes of an `Arc` less one.
const N_CIRCLE: usize = 400;

/// graph3's `Arc(c, v1, v2, normal, direction)`: a `..` path through 401 points of the
/// circle about c through v1, from v1 toward v2, counterclockwise about the normal for CCW
/// (clockwise for CW); the normal O means v1 × v2. Its node times run from 0 to 400.
fn arc(c: Vec3, v1: Vec3, v2: Vec3, normal: Vec3, ccw: bool) -> Result<Value, RtError> {
    checked(
        "Arc",
        bounds::point3(c)
            .and(bounds::point3(v1))
            .and(bounds::point3(v2))
            .and(bounds::point3(normal)),
    )?;
    let r = (v1 - c).norm();
    let u1 = direction("Arc", "v1 - c", v1 - c)?;
    let u2 = direction("Arc", "v2 - c", v2 - c)?;
    let normal = if normal == Vec3::ZERO {
        let n = u1.cross(u2);
        if n == Vec3::ZERO {
            return Err(RtError::new(
                "Arc: v1 and v2 are on one line through c: give the normal explicitly",
            ));
        }
        n
    } else {
        normal
    };
    let t = Transform3::align(direction("Arc", "the normal", normal)?);
    let inv = t.transposed_linear();
    let (w1, w2) = (inv.apply(u1), inv.apply(u2));
    let fuzz = 1.4901161193847656e-8 * w1.norm().max(w2.norm());
    if w1.z.abs() > fuzz || w2.z.abs() > fuzz {
        return Err(RtError::new(
            "Arc: the normal is not perpendicular to v1 - c and v2 - c (invalid normal vector)",
        ));
    }
    // Longitudes in [0, 2π), as Asymptote's longitude().
    let longitude = |w: Vec3| {
        if w.x == 0.0 && w.y == 0.0 {
            0.0
        } else {
            w.y.atan2(w.x).rem_euclid(std::f64::consts::TAU)
        }
    };
    let (mut phi1, mut phi2) = (longitude(w1), longitude(w2));
    if ccw {
        if phi1 >= phi2 {
            phi1 -= std::f64::consts::TAU;
        }
    } else if phi2 >= phi1 {
        phi2 -= std::f64::consts::TAU;
    }
    let place = Transform3::shift(c).compose(&t);
    // polar(r, π/2, φ), as graph3's polargraph computes it (so z is r·cos(π/2), not 0).
    let colatitude = std::f64::consts::FRAC_PI_2;
    let nodes = (0..=N_CIRCLE)
        .map(|k| {
            let phi = phi1 + (phi2 - phi1) * (k as f64 / N_CIRCLE as f64);
            let p = Vec3::new(
                r * colatitude.sin() * phi.cos(),
                r * colatitude.sin() * phi.sin(),
                r * colatitude.cos(),
            );
            place.apply(p)
        })
        .collect();
    Ok(Value::Path3(Rc::new(Path3::from_nodes(
        nodes,
        Join::Smooth,
    ))))
}

/// `surface(g)` of a planar cycle: the region it bounds, as a fan of triangles from its
/// centroid to its outline (sampled along its Bézier segments). Only regions that every
/// ray from the centroid leaves once (convex ones, discs) are drawn right, so others are
/// refused.
fn planar_surface(m: &dyn Runtime, g: &Path3) -> Result<Value, RtError> {
    checked("surface", bounds::path3(g))?;
    if !g.cyclic || g.nodes.len() < 2 {
        return Err(RtError::new(
            "surface: the path must be a cycle (end it with `--cycle` or `..cycle`)",
        ));
    }
    const SAMPLES: usize = 16;
    let cubics = g.to_cubics();
    super::draw::reserve::<Vec3>(m, cubics.len().saturating_mul(SAMPLES * 2 + 2))?;
    let outline: Vec<Vec3> = cubics
        .iter()
        .flat_map(|c| {
            (0..SAMPLES).map(move |k| crate::render::path::bezier3(c, k as f64 / SAMPLES as f64))
        })
        .collect();
    let n = outline.len() as f64;
    let centroid = outline.iter().fold(Vec3::ZERO, |a, &p| a + p) * (1.0 / n);
    // Newell's normal of the outline, and the size of the region for the tolerances.
    let mut normal = Vec3::ZERO;
    for (i, &p) in outline.iter().enumerate() {
        let q = outline[(i + 1) % outline.len()];
        normal += (p - centroid).cross(q - centroid);
    }
    let size = outline
        .iter()
        .map(|&p| (p - centroid).norm())
        .fold(0.0, f64::max);
    let Some(unit_normal) = normal.try_unit() else {
        return Err(RtError::new("surface: the cycle encloses no area"));
    };
    let tol = 1e-9 * size.max(1e-300);
    if outline
        .iter()
        .any(|&p| (p - centroid).dot(unit_normal).abs() > tol)
    {
        return Err(RtError::new(
            "surface: the cycle is not planar; DQ makes a surface of a planar cycle only",
        ));
    }
    for (i, &p) in outline.iter().enumerate() {
        let q = outline[(i + 1) % outline.len()];
        if (p - centroid).cross(q - centroid).dot(unit_normal) < -tol * size {
            return Err(RtError::new(
                "surface: this cycle is not convex around its centre; DQ fills convex \
                 planar cycles (polygons, circles) only",
            ));
        }
    }
    // Grid u along the outline, v from the centre (v = 0) to the outline (v = 1).
    let mut points = Vec::with_capacity(2 * outline.len() + 2);
    for k in 0..=outline.len() {
        points.push(centroid);
        points.push(outline[k % outline.len()]);
    }
    Ok(Value::Surface(Rc::new(Surface {
        nu: outline.len(),
        nv: 1,
        points,
        colors: Default::default(),
    })))
}

/// Whether a surface is a fan of [`planar_surface`]: its mesh is then its outline.
fn fan_outline(s: &Surface) -> Option<Path3> {
    if s.nv != 1 || s.points.len() != 2 * (s.nu + 1) {
        return None;
    }
    let centre = s.points[0];
    if !(0..=s.nu).all(|i| s.points[2 * i] == centre) {
        return None;
    }
    let ring: Vec<Vec3> = (0..s.nu).map(|i| s.points[2 * i + 1]).collect();
    Some(Path3::from_nodes(ring, Join::Straight).close(Join::Straight))
}

/// `draw(s, nu, nv, surfacepen, meshpen, light)`: DQ's surfaces are sampled grids already,
/// so nu and nv (Asymptote's mesh lines a patch) only have to be at least 1.
fn draw_surface_mesh(
    m: &mut dyn Runtime,
    s: &Surface,
    (nu, nv): (i64, i64),
    surface_pen: &Pen,
    mesh_pen: &Pen,
    light: bool,
) -> Result<(), RtError> {
    if nu < 1 || nv < 1 {
        return Err(RtError::new(format!(
            "draw: nu and nv must be at least 1, found {nu} and {nv}"
        )));
    }
    let mesh = (mesh_pen.visible()).then_some(mesh_pen);
    match (fan_outline(s), mesh) {
        (Some(outline), Some(mp)) => {
            draw_surface(m, s, surface_pen, None, light)?;
            draw_path3(m, &outline, mp, ArrowSpec::NONE)
        }
        _ => draw_surface(m, s, surface_pen, mesh, light),
    }
}

fn axis_name(axis: Axis) -> &'static str {
    match axis {
        Axis::X => "xaxis3",
        Axis::Y => "yaxis3",
        Axis::Z => "zaxis3",
    }
}

/// graph3's `xaxis3(pic, L, axis, xmin, xmax, p, ticks, arrow, above)` and the others.
/// `above` only orders drawing in Asymptote's 2-D output; DQ sorts 3-D by depth.
#[allow(clippy::too_many_arguments)]
fn axis3(
    m: &mut dyn Runtime,
    axis: Axis,
    (pic, label): (PictureFlags, &LabelSpec),
    placement: AxisPlacement,
    range: (f64, f64),
    p: &Pen,
    ticks: Ticks3,
    arrow: ArrowSpec,
) -> Result<(), RtError> {
    let name = axis_name(axis);
    if !pic.current {
        return Err(RtError::new(format!(
            "{name}: DQ draws on currentpicture only; a picture of your own is not supported"
        )));
    }
    let (lo, hi) = range;
    if !(lo.is_finite() && hi.is_finite())
        || lo.abs() > bounds::MAX_COORD
        || hi.abs() > bounds::MAX_COORD
    {
        return Err(RtError::new(format!(
            "{name}: the ends {} and {} must be finite numbers (an axis to the picture's \
             bounds, Asymptote's default, is not supported by DQ)",
            bounds::show(lo),
            bounds::show(hi)
        )));
    }
    if let Some(t) = &ticks.0 {
        for (what, step) in [("Step", t.big_step), ("step", t.small_step)] {
            let count = (hi - lo).abs() / step;
            if step > 0.0 && count > MAX_TICKS as f64 {
                return Err(RtError::new(format!(
                    "{name}: {what} = {} makes {} ticks on the axis from {} to {}; at most {MAX_TICKS}",
                    bounds::show(step),
                    count.ceil(),
                    bounds::show(lo),
                    bounds::show(hi)
                )));
            }
        }
    }
    let (a, b) = placement.values;
    checked(
        name,
        bounds::point3(Vec3::new(a, b, 0.0)).and(bounds::pen(p)),
    )?;
    super::draw::reserve::<u8>(m, label.text.len())?;
    // The label's default direction depends on the projection as the script has it now.
    m.sync_picture();
    m.picture.axis3_placed(&AxisSpec {
        axis,
        label,
        placement,
        range,
        pen: p,
        arrow,
        ticks: &ticks,
    });
    Ok(())
}

/// graph3's ticks3 of graph's tick arguments (checked by graph's `Ticks`), with graph3's
/// sign (-1 in, 1 out, 0 both).
#[allow(clippy::too_many_arguments)]
fn ticks3(
    name: &str,
    sign: i32,
    format: LabelSpec,
    labels: (bool, bool),
    counts: (i64, i64),
    steps: (f64, f64),
    ends: (bool, bool),
    modify: TickModifier,
    sizes: (f64, f64),
    extend: bool,
    pens: (Pen, Pen),
    given: Option<(Vec<f64>, Vec<f64>)>,
) -> Result<Value, RtError> {
    let made = super::graph::ticks(
        name, sign, format, labels, counts, steps, ends, modify, sizes, extend, pens, given,
    )?;
    match made {
        Value::Ticks(t) => Ok(Value::Ticks3(Ticks3(Some(t)))),
        _ => Err(RtError::new("internal error: graph's ticks made no ticks")),
    }
}

/// `Ticks3(sign, …)`'s sign: -1, 0 or 1.
fn ticks3_sign(sign: i64) -> Result<i32, RtError> {
    match sign {
        -1 => Ok(-1),
        0 => Ok(0),
        1 => Ok(1),
        _ => Err(RtError::new(format!(
            "Ticks3: sign = {sign} must be -1 (InTicks), 0 (InOutTicks) or 1 (OutTicks)"
        ))),
    }
}

fn placement(name: &'static str, a: f64, b: f64) -> Result<Value, RtError> {
    checked(name, bounds::point3(Vec3::new(a, b, 0.0)))?;
    Ok(Value::Axis(AxisPlacement {
        name,
        values: (a, b),
    }))
}

fn rotation(angle: f64, v: Vec3) -> Result<Value, RtError> {
    checked("rotate", bounds::point3(v))?;
    if !angle.is_finite() {
        return Err(RtError::new(format!(
            "rotate: the angle {} is not finite",
            Value::Real(angle)
        )));
    }
    Transform3::rotate(angle, v)
        .map(transform)
        .ok_or_else(|| RtError::new("rotate: the axis v is the zero vector"))
}

fn scaling(x: f64, y: f64, z: f64) -> Result<Value, RtError> {
    checked("scale", bounds::point3(Vec3::new(x, y, z)))?;
    Ok(transform(Transform3::scale(x, y, z)))
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("three and graph3", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        // ----- labels and positions -----
        builtin!("Label Label(string s = \"\", pair align = NoAlign, pen p = nullpen)", "A label: text, with an alignment and a pen that, left at NoAlign and nullpen, come from the call drawing it.", |s: Rc<str>, a: Vec2, p: Pen| label(&s, a, None, p)),
        builtin!("Label Label(string s, pair align = NoAlign, position position, pen p = nullpen)", "A label placed at a position along the path it is drawn with (BeginPoint, MidPoint, EndPoint, Relative(t) or a node time).", |s: Rc<str>, a: Vec2, pos: Position, p: Pen| label(&s, a, Some(pos), p)),
        builtin!("position Relative(real t)", "The place at the fraction t of a path's arc length.", |t: f64| relative(t)),
        builtin!("void draw(path3 g, pen p = currentpen, arrowbar arrow = None, Label L)", "Draw a 3-D path with a label: at its middle and to the right of its direction unless L gives a position or an alignment.", m; |g: Path3, p: Pen, a: ArrowSpec, l: LabelSpec| {
            draw_path3(m, &g, &p, a)?;
            if !l.text.is_empty() {
                super::draw::reserve::<u8>(m, l.text.len())?;
                m.picture.label_path3(&l, &g, &p);
            }
            Ok::<_, RtError>(())
        }),
        builtin!("void draw(path g, pen p = currentpen, arrowbar arrow = None, Label L)", "Draw a 2-D path with a label placed as for a 3-D path.", m; |g: Path2, p: Pen, a: ArrowSpec, l: LabelSpec| {
            draw_path2(m, &g, &p, a)?;
            if !l.text.is_empty() {
                super::draw::reserve::<u8>(m, l.text.len())?;
                m.picture.label_path2(&l, &g, &p);
            }
            Ok::<_, RtError>(())
        }),
        builtin!("void dot(triple z, pen p = currentpen, Label L)", "Draw a dot with a label, aligned E unless L says otherwise, in the dot's pen unless L has one.", m; |z: Vec3, p: Pen, l: LabelSpec| {
            dot3(m, z, &p)?;
            if !l.text.is_empty() {
                super::draw::reserve::<u8>(m, l.text.len())?;
                let al = l.align.unwrap_or(Vec2::new(1.0, 0.0));
                m.picture.label3(&l.text, z, al, &l.pen_or(&p));
            }
            Ok::<_, RtError>(())
        }),
        builtin!("void dot(pair z, pen p = currentpen, Label L)", "Draw a 2-D dot with a label (aligned E unless L says otherwise).", m; |z: Vec2, p: Pen, l: LabelSpec| {
            dot2(m, z, &p)?;
            if !l.text.is_empty() {
                super::draw::reserve::<u8>(m, l.text.len())?;
                let al = l.align.unwrap_or(Vec2::new(1.0, 0.0));
                m.picture.label2(&l.text, z, al, &l.pen_or(&p));
            }
            Ok::<_, RtError>(())
        }),
        builtin!("void label(Label L, triple position, pair align = NoAlign, pen p = currentpen)", "Write a Label at a 3-D point: its own alignment and pen win over align and p.", m; |l: LabelSpec, z: Vec3, al: Vec2, p: Pen| {
            super::draw::reserve::<u8>(m, l.text.len())?;
            checked("label", bounds::point3(z).and(bounds::pen(&p)))?;
            m.picture.label3(&l.text, z, l.align.unwrap_or(al), &l.pen_or(&p));
            Ok::<_, RtError>(())
        }),
        // ----- times along paths -----
        builtin!("triple point(path3 g, real t)", "The point at node time t (node i at time i; clamped, or modulo the length of a cycle).", |g: Path3, t: f64| path_point3("point", &g, t, false)),
        builtin!("pair point(path g, real t)", "The point at node time t.", |g: Path2, t: f64| path_point2("point", &g, t, false)),
        builtin!("triple relpoint(path3 g, real f)", "The point at the fraction f of the arc length.", |g: Path3, f: f64| path_point3("relpoint", &g, f, true)),
        builtin!("pair relpoint(path g, real f)", "The point at the fraction f of the arc length.", |g: Path2, f: f64| path_point2("relpoint", &g, f, true)),
        builtin!("triple dir(path3 g, real t)", "The unit direction of the path at node time t (at a node, the mean of the directions in and out).", |g: Path3, t: f64| {
            let m = measured3("dir", &g)?;
            m.dir(finite_time("dir", t)?)
                .ok_or_else(|| RtError::new("dir: the path does not move there"))
        }),
        builtin!("pair dir(path g, real t)", "The unit direction of the path at node time t (at a node, the mean of the directions in and out).", |g: Path2, t: f64| {
            let m = measured2("dir", &g)?;
            m.dir(finite_time("dir", t)?)
                .map(|d| Vec2::new(d.x, d.y))
                .ok_or_else(|| RtError::new("dir: the path does not move there"))
        }),
        builtin!("real reltime(path3 g, real f)", "The node time at the fraction f of the arc length.", |g: Path3, f: f64| {
            let m = measured3("reltime", &g)?;
            Ok::<_, RtError>(m.reltime(finite_time("reltime", f)?))
        }),
        builtin!("real arclength(path3 g)", "The length of the path.", |g: Path3| Ok::<_, RtError>(measured3("arclength", &g)?.arclength())),
        builtin!("real arclength(path g)", "The length of the path.", |g: Path2| Ok::<_, RtError>(measured2("arclength", &g)?.arclength())),
        builtin!("int length(path3 g)", "The number of segments (a node time runs from 0 to it).", |g: Path3| g.segment_count() as i64),
        builtin!("int length(path g)", "The number of segments.", |g: Path2| g.segment_count() as i64),
        // ----- circles and arcs -----
        builtin!("path3 circle(triple c, real r, triple normal = Z)", "three.asy's circle: four Bézier arcs about c of radius r in the plane normal to normal.", |c: Vec3, r: f64, n: Vec3| circle(c, r, n)),
        builtin!("path3 Arc(triple c, triple v1, triple v2, triple normal = O, bool direction = CCW)", "graph3's arc about c from v1 toward v2 (counterclockwise about normal for CCW; normal O is v1 × v2), 400 segments.", |c: Vec3, v1: Vec3, v2: Vec3, n: Vec3, d: bool| arc(c, v1, v2, n, d)),
        // ----- transform3 -----
        builtin!("transform3 rotate(real angle, triple v)", "The rotation by angle degrees about the axis through O along v (right-handed).", |a: f64, v: Vec3| rotation(a, v)),
        builtin!("transform3 rotate(real angle, triple u, triple v)", "The rotation by angle degrees about the axis through u and v.", |a: f64, u: Vec3, v: Vec3| {
            checked("rotate", bounds::point3(u).and(bounds::point3(v)))?;
            rotation(a, v - u)?;
            Transform3::rotate_about(a, u, v)
                .map(transform)
                .ok_or_else(|| RtError::new("rotate: u and v are the same point"))
        }),
        builtin!("transform3 shift(triple v)", "The translation by v.", |v: Vec3| {
            checked("shift", bounds::point3(v))?;
            Ok::<_, RtError>(transform(Transform3::shift(v)))
        }),
        builtin!("transform3 shift(real x, real y, real z)", "The translation by (x, y, z).", |x: f64, y: f64, z: f64| {
            let v = Vec3::new(x, y, z);
            checked("shift", bounds::point3(v))?;
            Ok::<_, RtError>(transform(Transform3::shift(v)))
        }),
        builtin!("transform3 scale(real x, real y, real z)", "Scaling by x, y and z along the axes.", |x: f64, y: f64, z: f64| scaling(x, y, z)),
        builtin!("transform3 scale3(real s)", "Uniform scaling by s.", |s: f64| scaling(s, s, s)),
        builtin!("transform3 identity4()", "The identity transform3.", | | transform(Transform3::IDENTITY)),
        // ----- planar surfaces -----
        builtin!("surface surface(path3 g)", "The planar region a convex cycle bounds (a polygon, a disc).", m; |g: Path3| planar_surface(m, &g)),
        builtin!("void draw(surface s, int nu, int nv, pen surfacepen = lightgray, pen meshpen = nullpen, light light = currentlight)", "Draw a surface as Asymptote's draw(s, nu, nv, …): nu and nv at least 1 (DQ's surfaces are sampled grids already).", m; |s: Surface, nu: i64, nv: i64, sp: Pen, mp: Pen, l: Light| draw_surface_mesh(m, &s, (nu, nv), &sp, &mp, l.0)),
        // ----- graph3 axes -----
        builtin!("void xaxis3(picture pic = currentpicture, Label L = \"\", axis axis = YZZero, real xmin, real xmax, pen p = currentpen, ticks3 ticks = NoTicks3, arrowbar arrow = None, bool above = true)", "graph3's x axis from xmin to xmax where axis puts it, labelled at L's position (default the end).", m; |pic: PictureFlags, l: LabelSpec, ax: AxisPlacement, a: f64, b: f64, p: Pen, t: Ticks3, ar: ArrowSpec, _above: bool| axis3(m, Axis::X, (pic, &l), ax, (a, b), &p, t, ar)),
        builtin!("void yaxis3(picture pic = currentpicture, Label L = \"\", axis axis = XZZero, real ymin, real ymax, pen p = currentpen, ticks3 ticks = NoTicks3, arrowbar arrow = None, bool above = true)", "graph3's y axis from ymin to ymax.", m; |pic: PictureFlags, l: LabelSpec, ax: AxisPlacement, a: f64, b: f64, p: Pen, t: Ticks3, ar: ArrowSpec, _above: bool| axis3(m, Axis::Y, (pic, &l), ax, (a, b), &p, t, ar)),
        builtin!("void zaxis3(picture pic = currentpicture, Label L = \"\", axis axis = XYZero, real zmin, real zmax, pen p = currentpen, ticks3 ticks = NoTicks3, arrowbar arrow = None, bool above = true)", "graph3's z axis from zmin to zmax.", m; |pic: PictureFlags, l: LabelSpec, ax: AxisPlacement, a: f64, b: f64, p: Pen, t: Ticks3, ar: ArrowSpec, _above: bool| axis3(m, Axis::Z, (pic, &l), ax, (a, b), &p, t, ar)),
        builtin!("void xaxis3(picture pic = currentpicture, Label L, axis axis = YZZero, pen p = currentpen, ticks3 ticks = NoTicks3, arrowbar arrow = None, bool above = true)", "graph3's x axis without xmin and xmax, across the picture's bounds: not supported by DQ (an error saying so).", |_pic: PictureFlags, _l: LabelSpec, _ax: AxisPlacement, _p: Pen, _t: Ticks3, _ar: ArrowSpec, _above: bool| unbounded_axis("xaxis3", "xmin", "xmax")),
        builtin!("void yaxis3(picture pic = currentpicture, Label L, axis axis = XZZero, pen p = currentpen, ticks3 ticks = NoTicks3, arrowbar arrow = None, bool above = true)", "graph3's y axis without ymin and ymax, across the picture's bounds: not supported by DQ (an error saying so).", |_pic: PictureFlags, _l: LabelSpec, _ax: AxisPlacement, _p: Pen, _t: Ticks3, _ar: ArrowSpec, _above: bool| unbounded_axis("yaxis3", "ymin", "ymax")),
        builtin!("void zaxis3(picture pic = currentpicture, Label L, axis axis = XYZero, pen p = currentpen, ticks3 ticks = NoTicks3, arrowbar arrow = None, bool above = true)", "graph3's z axis without zmin and zmax, across the picture's bounds: not supported by DQ (an error saying so).", |_pic: PictureFlags, _l: LabelSpec, _ax: AxisPlacement, _p: Pen, _t: Ticks3, _ar: ArrowSpec, _above: bool| unbounded_axis("zaxis3", "zmin", "zmax")),
        builtin!("axis YZEquals(real y, real z)", "An x axis at y and z (for a y or z axis: the other two coordinates in x, y, z order).", |a: f64, b: f64| placement("YZEquals", a, b)),
        builtin!("axis XZEquals(real x, real z)", "A y axis at x and z.", |a: f64, b: f64| placement("XZEquals", a, b)),
        builtin!("axis XYEquals(real x, real y)", "A z axis at x and y.", |a: f64, b: f64| placement("XYEquals", a, b)),
        builtin!("axis Bounds(int type = 0, int type2 = 0)", "graph3's axes along the picture's bounds: not supported by DQ (an error saying so); place axes with YZEquals and the others.", |_t: i64, _t2: i64| Err::<Value, _>(RtError::new(
            "`Bounds` (axes along the picture's bounds) is not supported by DQ; place the axis with YZEquals(y, z), XZEquals or XYEquals"
        ))),
        builtin!("ticks3 InTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "graph3's ticks pointing back from the side the tick labels are on (graph3's sign -1), labelled: spacing, N, n, Step, step, Size, size and format as Ticks.", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("InTicks", -1, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), TickModifier::None, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks3 InTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, tickmodifier modify, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "InTicks with a tickmodifier (InTicks(NoZero) leaves out the tick at 0).", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, md: TickModifier, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("InTicks", -1, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), md, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks3 InTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "InTicks at the values Ticks (labelled), none between.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("InTicks", -1, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, Vec::new())))),
        builtin!("ticks3 InTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real[] ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "InTicks at the values Ticks (labelled) and minor ones at ticks.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, small: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("InTicks", -1, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, small)))),
        builtin!("ticks3 OutTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "graph3's ticks pointing to the side the tick labels are on (sign 1), labelled; arguments as InTicks.", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("OutTicks", 1, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), TickModifier::None, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks3 OutTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, tickmodifier modify, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "OutTicks with a tickmodifier (OutTicks(NoZero) leaves out the tick at 0).", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, md: TickModifier, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("OutTicks", 1, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), md, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks3 OutTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "OutTicks at the values Ticks (labelled), none between.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("OutTicks", 1, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, Vec::new())))),
        builtin!("ticks3 OutTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real[] ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "OutTicks at the values Ticks (labelled) and minor ones at ticks.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, small: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("OutTicks", 1, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, small)))),
        builtin!("ticks3 InOutTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "graph3's ticks across the axis (sign 0), labelled; arguments as InTicks.", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("InOutTicks", 0, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), TickModifier::None, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks3 InOutTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, tickmodifier modify, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "InOutTicks with a tickmodifier (InOutTicks(NoZero) leaves out the tick at 0).", |f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, md: TickModifier, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("InOutTicks", 0, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), md, (big_size, small_size), ext, (pt, ps), None)),
        builtin!("ticks3 InOutTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "InOutTicks at the values Ticks (labelled), none between.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("InOutTicks", 0, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, Vec::new())))),
        builtin!("ticks3 InOutTicks(Label format = \"\", bool beginlabel = true, bool endlabel = true, real[] Ticks, real[] ticks, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "InOutTicks at the values Ticks (labelled) and minor ones at ticks.", |f: LabelSpec, bl: bool, el: bool, big: Vec<f64>, small: Vec<f64>, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| ticks3("InOutTicks", 0, f, (bl, el), (0, 0), (0.0, 0.0), (true, true), TickModifier::None, (big_size, small_size), ext, (pt, ps), Some((big, small)))),
        builtin!("ticks3 Ticks3(int sign, Label format = \"\", bool beginlabel = true, bool endlabel = true, int N = 0, int n = 0, real Step = 0, real step = 0, bool begin = true, bool end = true, real Size = 0, real size = 0, bool extend = false, pen pTick = nullpen, pen ptick = nullpen)", "graph3's ticks with the sign given: -1 as InTicks, 1 as OutTicks, 0 as InOutTicks.", |sign: i64, f: LabelSpec, bl: bool, el: bool, big_n: i64, small_n: i64, big_step: f64, small_step: f64, b: bool, e: bool, big_size: f64, small_size: f64, ext: bool, pt: Pen, ps: Pen| { let sign = ticks3_sign(sign)?; ticks3("Ticks3", sign, f, (bl, el), (big_n, small_n), (big_step, small_step), (b, e), TickModifier::None, (big_size, small_size), ext, (pt, ps), None) }),
        // ----- picture settings -----
        builtin!("void defaultpen(pen p)", "Make what p sets the default of every pen from now on (defaultpen(fontsize(10)) gives 10 bp labels).", m; |p: Pen| {
            checked("defaultpen", bounds::pen(&p))?;
            m.picture.set_default_pen(&p);
            Ok::<_, RtError>(())
        }),
        builtin!("pen defaultpen()", "The default pen.", m; | | Value::Pen(Rc::new(m.picture.default_pen().clone()))),
    ]
}

pub fn constants() -> Vec<Constant> {
    let mut out = vec![
        Constant {
            name: "BeginPoint",
            ty: "position",
            doc: "The start of a path (Relative(0)).",
            value: Value::Position(Position::relative(0.0)),
        },
        Constant {
            name: "MidPoint",
            ty: "position",
            doc: "The middle of a path's arc length (Relative(0.5)).",
            value: Value::Position(Position::relative(0.5)),
        },
        Constant {
            name: "EndPoint",
            ty: "position",
            doc: "The end of a path (Relative(1)).",
            value: Value::Position(Position::relative(1.0)),
        },
        Constant {
            name: "CCW",
            ty: "bool",
            doc: "Counterclockwise (true), for Arc's direction.",
            value: Value::Bool(true),
        },
        Constant {
            name: "CW",
            ty: "bool",
            doc: "Clockwise (false), for Arc's direction.",
            value: Value::Bool(false),
        },
        Constant {
            name: "invisible",
            ty: "pen",
            doc: "A pen that draws nothing (meshpen=invisible); unlike nullpen, it is a pen given.",
            value: Value::Pen(Rc::new(Pen::invisible())),
        },
        Constant {
            name: "currentpicture",
            ty: "picture",
            doc: "The picture; currentpicture.keepAspect = false stretches it to size(w, h).",
            value: Value::Picture(PictureFlags::default()),
        },
        Constant {
            name: "render",
            ty: "int",
            doc: "Asymptote's render setting: set nonzero, a perspective view is centred on the scene (target at its centre, the camera moved with it), as Asymptote renders it; set to N > 0, the PNG has N pixels per bp (dq --render N wins); -1 (unset) keeps DQ's view and 2 pixels per bp.",
            value: Value::Int(-1),
        },
        Constant {
            name: "NoTicks3",
            ty: "ticks3",
            doc: "An axis without ticks.",
            value: Value::Ticks3(Ticks3(None)),
        },
    ];
    for (name, sign, doc) in [
        ("InTicks", -1, "graph3's ticks pointing away from the tick labels, labelled, spaced as asy chooses (InTicks(…) takes arguments)."),
        ("OutTicks", 1, "graph3's ticks pointing toward the tick labels, labelled, spaced as asy chooses."),
        ("InOutTicks", 0, "graph3's ticks across the axis, labelled, spaced as asy chooses."),
    ] {
        out.push(Constant {
            name,
            ty: "ticks3",
            doc,
            value: Value::Ticks3(Ticks3(Some(Rc::new(TicksSpec::sided(sign))))),
        });
    }
    for name in ["YZZero", "XZZero", "XYZero"] {
        out.push(Constant {
            name,
            ty: "axis",
            doc: "An axis through the origin (the two other coordinates zero).",
            value: Value::Axis(AxisPlacement {
                name,
                values: (0.0, 0.0),
            }),
        });
    }
    out
}
