//! Drawing: pens, paths, projections, surfaces, labels and output. The picture itself is the
//! renderer's; this file only turns values into its calls.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::{Builtin, Constant};
use crate::algebra::{Vec2, Vec3};
use crate::render::{
    self, bounds, ArrowSpec, Axis, Join, LineType, Path2, Path3, Pen, Projection, ProjectionKind,
    Rgb, Surface,
};
use crate::runtime::{RtError, Runtime};
use crate::span::Span;
use crate::value::{Array, Value};
use std::rc::Rc;

macro_rules! from_rc {
    ($t:ty, $variant:ident, $name:literal) => {
        impl FromValue for $t {
            fn from_value(v: &Value) -> Result<Self, RtError> {
                match v {
                    Value::$variant(x) => Ok((**x).clone()),
                    _ => Err(RtError::new(concat!(
                        "internal error: a built-in expected ",
                        $name
                    ))),
                }
            }
        }
    };
}
from_rc!(Pen, Pen, "a pen");
from_rc!(Path2, Path, "a path");
from_rc!(Path3, Path3, "a path3");
from_rc!(Surface, Surface, "a surface");
from_rc!(Projection, Projection, "a projection");

impl FromValue for ArrowSpec {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Arrow(a) => Ok(*a),
            _ => Err(RtError::new(
                "internal error: a built-in expected an arrowbar",
            )),
        }
    }
}

/// A light: `true` shades (currentlight), `false` is flat (nolight).
pub(super) struct Light(pub(super) bool);
impl FromValue for Light {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Light(b) => Ok(Light(*b)),
            _ => Err(RtError::new("internal error: a built-in expected a light")),
        }
    }
}

fn pen(p: Pen) -> Value {
    Value::Pen(Rc::new(p))
}

fn unit_interval(name: &str, x: f64) -> Result<f64, RtError> {
    if (0.0..=1.0).contains(&x) {
        Ok(x)
    } else {
        Err(RtError::new(format!(
            "{name}: {} is outside [0, 1]",
            Value::Real(x)
        )))
    }
}

/// A check of [`bounds`] as a runtime error of the built-in `name` (at its call).
pub(super) fn checked<T>(name: &str, r: Result<T, String>) -> Result<T, RtError> {
    r.map_err(|e| RtError::new(format!("{name}: {e}")))
}

/// What a drawing call adds to the picture, asked of the memory budget first: `count` copies
/// of `T` (the points of a path, the grid of a surface).
pub(super) fn reserve<T>(m: &dyn Runtime, count: usize) -> Result<(), RtError> {
    m.reserve(count.saturating_mul(std::mem::size_of::<T>()))
}

/// `draw(path)`: the path's points and the pen checked, their room reserved, then drawn.
pub(super) fn draw_path2(
    m: &mut dyn Runtime,
    g: &Path2,
    p: &Pen,
    a: ArrowSpec,
) -> Result<(), RtError> {
    checked("draw", bounds::path2(g).and(bounds::pen(p)))?;
    reserve::<(Vec2, Join)>(m, g.nodes.len())?;
    m.picture.draw_path2(g, p, a);
    Ok(())
}

pub(super) fn draw_path3(
    m: &mut dyn Runtime,
    g: &Path3,
    p: &Pen,
    a: ArrowSpec,
) -> Result<(), RtError> {
    checked("draw", bounds::path3(g).and(bounds::pen(p)))?;
    reserve::<(Vec3, Join)>(m, g.nodes.len())?;
    m.picture.draw_path3(g, p, a);
    Ok(())
}

pub(super) fn draw_surface(
    m: &mut dyn Runtime,
    s: &Surface,
    surface_pen: &Pen,
    mesh: Option<&Pen>,
    lit: bool,
) -> Result<(), RtError> {
    checked("draw", bounds::surface(s).and(bounds::pen(surface_pen)))?;
    if let Some(mesh) = mesh {
        checked(
            "draw",
            bounds::pen(mesh).map_err(|e| format!("the mesh pen: {e}")),
        )?;
    }
    reserve::<Vec3>(m, s.points.len())?;
    m.picture.draw_surface(s, surface_pen, mesh, lit);
    Ok(())
}

pub(super) fn dot2(m: &mut dyn Runtime, z: Vec2, p: &Pen) -> Result<(), RtError> {
    checked("dot", bounds::point2(z).and(bounds::pen(p)))?;
    m.picture.dot2(z, p);
    Ok(())
}

pub(super) fn dot3(m: &mut dyn Runtime, z: Vec3, p: &Pen) -> Result<(), RtError> {
    checked("dot", bounds::point3(z).and(bounds::pen(p)))?;
    m.picture.dot3(z, p);
    Ok(())
}

/// A label's alignment: any finite pair (it is a direction, scaled by the font size).
fn align(v: Vec2) -> Result<(), String> {
    if v.x.is_finite() && v.y.is_finite() && v.x.abs() <= 1e6 && v.y.abs() <= 1e6 {
        Ok(())
    } else {
        Err(format!(
            "the alignment {} is not a direction (its components are at most 1e6)",
            bounds::show2(v)
        ))
    }
}

pub(super) fn label2(
    m: &mut dyn Runtime,
    s: &str,
    z: Vec2,
    al: Vec2,
    p: &Pen,
) -> Result<(), RtError> {
    checked(
        "label",
        bounds::point2(z).and(align(al)).and(bounds::pen(p)),
    )?;
    reserve::<u8>(m, s.len())?;
    m.picture.label2(s, z, al, p);
    Ok(())
}

fn label3(m: &mut dyn Runtime, s: &str, z: Vec3, al: Vec2, p: &Pen) -> Result<(), RtError> {
    checked(
        "label",
        bounds::point3(z).and(align(al)).and(bounds::pen(p)),
    )?;
    reserve::<u8>(m, s.len())?;
    m.picture.label3(s, z, al, p);
    Ok(())
}

/// `xaxis3` and the others: the ends and the pen checked, then drawn.
fn axis3(
    m: &mut dyn Runtime,
    axis: Axis,
    label: &str,
    (min, max): (f64, f64),
    p: &Pen,
    ar: ArrowSpec,
) -> Result<(), RtError> {
    let name = match axis {
        Axis::X => "xaxis3",
        Axis::Y => "yaxis3",
        Axis::Z => "zaxis3",
    };
    let ends = bounds::point3(Vec3::new(min, max, 0.0)).map_err(|_| {
        format!(
            "the ends {} and {} are not both finite and in range",
            bounds::show(min),
            bounds::show(max)
        )
    });
    checked(name, ends.and(bounds::pen(p)))?;
    // The label's alignment follows the projection the script has set by now.
    m.sync_picture();
    m.picture.axis3(axis, label, min, max, p, ar);
    Ok(())
}

fn projection(
    kind: ProjectionKind,
    camera: Vec3,
    up: Vec3,
    target: Vec3,
) -> Result<Value, RtError> {
    let p = Projection {
        kind,
        camera,
        up,
        target,
    };
    let name = match kind {
        ProjectionKind::Orthographic => "orthographic",
        ProjectionKind::Perspective => "perspective",
    };
    checked(name, bounds::projection(&p))?;
    if (camera - target).norm() == 0.0 {
        return Err(RtError::new(
            "the camera is at the target: move it away to see anything",
        ));
    }
    if up.cross(camera - target).norm() == 0.0 {
        return Err(RtError::new(
            "the up direction is parallel to the line of sight: choose another `up`",
        ));
    }
    Ok(Value::Projection(Rc::new(p)))
}

fn sample_surface(
    m: &mut dyn Runtime,
    f: &Value,
    a: Vec2,
    b: Vec2,
    nu: i64,
    nv: i64,
) -> Result<Value, RtError> {
    let check = |n: i64, what: &str| {
        usize::try_from(n)
            .ok()
            .filter(|&n| (1..=2000).contains(&n))
            .ok_or_else(|| {
                RtError::new(format!(
                    "surface: {what} must be between 1 and 2000, found {n}"
                ))
            })
    };
    let (nu, nv) = (check(nu, "nu")?, check(nv, "nv")?);
    m.check_array_len((nu + 1) * (nv + 1))?;
    reserve::<Vec3>(m, (nu + 1) * (nv + 1))?;
    let s = Surface::from_fn(
        |uv| match m.call_value(f, &[Value::Pair(uv)], Span::default())? {
            Value::Triple(p) => Ok(p),
            _ => Err(RtError::new(
                "internal error: the surface function returned no triple",
            )),
        },
        a,
        b,
        nu,
        nv,
    )?;
    Ok(Value::Surface(Rc::new(s)))
}

fn graph(m: &dyn Runtime, points: &Array) -> Result<Value, RtError> {
    reserve::<(Vec3, Join)>(m, points.borrow().len())?;
    let pts: Vec<Vec3> = points
        .borrow()
        .iter()
        .map(Vec3::from_value)
        .collect::<Result<_, _>>()?;
    let mut it = pts.into_iter();
    let Some(first) = it.next() else {
        return Ok(Value::Path3(Rc::new(Path3::default())));
    };
    let path = it.fold(Path3::point(first), |p, q| {
        p.concat_join(Path3::point(q), Join::Straight)
    });
    Ok(Value::Path3(Rc::new(path)))
}

fn shipout(m: &mut dyn Runtime, name: &str) -> Result<(), RtError> {
    m.sync_picture();
    let path = if name.is_empty() {
        m.default_output.clone()
    } else {
        let p = std::path::PathBuf::from(name);
        if p.extension().is_none() {
            p.with_extension("png")
        } else {
            p
        }
    };
    let max_files = m.limits().max_files;
    m.files.count_picture(max_files)?;
    let guard = m.guard().clone();
    m.picture.set_guard(guard);
    m.picture
        .write_file_sparing(&path, &m.files)
        .map_err(|e| RtError::new(e.message))?;
    m.shipped = true;
    Ok(())
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Drawing", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        // ----- the picture -----
        builtin!("void size(real width, real height = width)", "Fit the picture into width × height bp, keeping its aspect ratio (the PNG has render pixels per bp, 2 by default).", m; |w: f64, h: f64| {
            m.picture.set_size(checked("size", bounds::picture_side(w))?, checked("size", bounds::picture_side(h))?);
            Ok::<_, RtError>(())
        }),
        builtin!("void unitsize(real u)", "Draw one unit as u bp (instead of fitting a size).", m; |u: f64| {
            m.picture.set_unitsize(checked("unitsize", bounds::unitsize(u))?);
            Ok::<_, RtError>(())
        }),
        builtin!("void shipout(string name = \"\")", "Write the picture now: to NAME (.png added to a bare name; NAME.svg writes SVG, NAME.pdf PDF), or to the script's picture file.", m; |name: Rc<str>| shipout(m, &name)),
        builtin!("void erase()", "Clear the picture.", m; | | {
            m.picture.clear();
            m.shipped = false;
        }),
        builtin!("void picture.erase()", "Clear this picture (currentpicture.erase() is erase(); a picture a script declares stays empty in DQ).", m; |pic: render::PictureFlags| {
            if pic.current {
                m.picture.clear();
                m.shipped = false;
            }
        }),
        builtin!("bool picture.empty()", "Whether nothing is drawn on this picture (a picture a script declares is always empty in DQ).", m; |pic: render::PictureFlags| {
            !pic.current || m.picture.is_empty()
        }),
        builtin!(
            "projection orthographic(triple camera, triple up = Z, triple target = O)",
            "A parallel projection looking from camera toward target.",
            |c: Vec3, up: Vec3, t: Vec3| projection(ProjectionKind::Orthographic, c, up, t)
        ),
        builtin!(
            "projection orthographic(real x, real y, real z)",
            "A parallel projection looking from (x, y, z) toward O.",
            |x: f64, y: f64, z: f64| projection(
                ProjectionKind::Orthographic,
                Vec3::new(x, y, z),
                Vec3::Z,
                Vec3::ZERO
            )
        ),
        builtin!(
            "projection perspective(triple camera, triple up = Z, triple target = O)",
            "A perspective projection from camera toward target.",
            |c: Vec3, up: Vec3, t: Vec3| projection(ProjectionKind::Perspective, c, up, t)
        ),
        builtin!(
            "projection perspective(real x, real y, real z)",
            "A perspective projection from (x, y, z) toward O.",
            |x: f64, y: f64, z: f64| projection(
                ProjectionKind::Perspective,
                Vec3::new(x, y, z),
                Vec3::Z,
                Vec3::ZERO
            )
        ),
        // ----- drawing -----
        builtin!("void draw(path3 g, pen p = currentpen, arrowbar arrow = None)", "Draw a 3-D path.", m; |g: Path3, p: Pen, a: ArrowSpec| draw_path3(m, &g, &p, a)),
        builtin!("void draw(path g, pen p = currentpen, arrowbar arrow = None)", "Draw a 2-D path.", m; |g: Path2, p: Pen, a: ArrowSpec| draw_path2(m, &g, &p, a)),
        builtin!("void draw(surface s, pen surfacepen = lightgray, pen meshpen = nullpen, light light = currentlight)", "Draw a surface, shaded by the light unless light = nolight.", m; |s: Surface, sp: Pen, mp: Pen, l: Light| {
            let mesh = (mp != Pen::null()).then_some(mp);
            draw_surface(m, &s, &sp, mesh.as_ref(), l.0)
        }),
        builtin!("void dot(triple z, pen p = currentpen)", "Draw a dot at a 3-D point.", m; |z: Vec3, p: Pen| dot3(m, z, &p)),
        builtin!("void dot(pair z, pen p = currentpen)", "Draw a dot at a 2-D point.", m; |z: Vec2, p: Pen| dot2(m, z, &p)),
        builtin!("void label(string s, triple position, pair align = NoAlign, pen p = currentpen)", "Write s (with $…$ TeX) at a 3-D point, offset toward align (N, SE, 2S+W, …).", m; |s: Rc<str>, z: Vec3, al: Vec2, p: Pen| label3(m, &s, z, al, &p)),
        builtin!("void label(string s, pair position, pair align = NoAlign, pen p = currentpen)", "Write s (with $…$ TeX) at a 2-D point, offset toward align.", m; |s: Rc<str>, z: Vec2, al: Vec2, p: Pen| label2(m, &s, z, al, &p)),
        builtin!(
            "path3 graph(triple[] points)",
            "The points joined by straight segments.",
            m; |p: Array| graph(m, &p)
        ),
        builtin!("surface surface(triple f(pair), pair a, pair b, int nu = 20, int nv = nu)", "The surface f(u, v) over the rectangle a..b, sampled nu × nv times.", m; |f: Value, a: Vec2, b: Vec2, nu: i64, nv: i64| sample_surface(m, &f, a, b, nu, nv)),
        builtin!("void xaxis3(string label = \"\", real min = 0, real max = 1, pen p = currentpen, arrowbar arrow = None)", "Draw the x axis from min to max, labelled at its end.", m; |l: Rc<str>, a: f64, b: f64, p: Pen, ar: ArrowSpec| axis3(m, Axis::X, &l, (a, b), &p, ar)),
        builtin!("void yaxis3(string label = \"\", real min = 0, real max = 1, pen p = currentpen, arrowbar arrow = None)", "Draw the y axis from min to max, labelled at its end.", m; |l: Rc<str>, a: f64, b: f64, p: Pen, ar: ArrowSpec| axis3(m, Axis::Y, &l, (a, b), &p, ar)),
        builtin!("void zaxis3(string label = \"\", real min = 0, real max = 1, pen p = currentpen, arrowbar arrow = None)", "Draw the z axis from min to max, labelled at its end.", m; |l: Rc<str>, a: f64, b: f64, p: Pen, ar: ArrowSpec| axis3(m, Axis::Z, &l, (a, b), &p, ar)),
        builtin!("void axes3(string xlabel = \"$x$\", string ylabel = \"$y$\", string zlabel = \"$z$\", real length = 1, pen p = currentpen, arrowbar arrow = Arrow3)", "Draw the three axes from O to length, labelled.", m; |x: Rc<str>, y: Rc<str>, z: Rc<str>, len: f64, p: Pen, ar: ArrowSpec| {
            for (axis, l) in [(Axis::X, x), (Axis::Y, y), (Axis::Z, z)] {
                axis3(m, axis, &l, (0.0, len), &p, ar)?;
            }
            Ok::<_, RtError>(())
        }),
        builtin!("void axes3(string xlabel = \"$x$\", string ylabel = \"$y$\", string zlabel = \"$z$\", triple min, triple max, pen p = currentpen, arrowbar arrow = None)", "graph3's axes3: the three axes from min to max (each its coordinates), labelled, without an arrow unless asked.", m; |x: Rc<str>, y: Rc<str>, z: Rc<str>, lo: Vec3, hi: Vec3, p: Pen, ar: ArrowSpec| {
            for (axis, l, ends) in [(Axis::X, x, (lo.x, hi.x)), (Axis::Y, y, (lo.y, hi.y)), (Axis::Z, z, (lo.z, hi.z))] {
                axis3(m, axis, &l, ends, &p, ar)?;
            }
            Ok::<_, RtError>(())
        }),
        // ----- pens -----
        builtin!(
            "pen rgb(real r, real g, real b)",
            "The colour with red, green and blue in [0, 1].",
            |r: f64, g: f64, b: f64| {
                Ok::<_, RtError>(pen(Pen::color(Rgb {
                    r: unit_interval("rgb", r)?,
                    g: unit_interval("rgb", g)?,
                    b: unit_interval("rgb", b)?,
                })))
            }
        ),
        builtin!(
            "pen gray(real x)",
            "The grey of level x (0 black, 1 white).",
            |x: f64| {
                let x = unit_interval("gray", x)?;
                Ok::<_, RtError>(pen(Pen::color(Rgb { r: x, g: x, b: x })))
            }
        ),
        builtin!(
            "pen linewidth(real w)",
            "A pen of width w (in bp).",
            |w: f64| Ok::<_, RtError>(pen(Pen::width(checked(
                "linewidth",
                bounds::line_width(w)
            )?)))
        ),
        builtin!(
            "pen opacity(real a)",
            "A pen of opacity a in [0, 1].",
            |a: f64| Ok::<_, RtError>(pen(Pen::opacity(unit_interval("opacity", a)?)))
        ),
        builtin!(
            "pen fontsize(real size)",
            "A pen whose labels are size bp tall.",
            |s: f64| Ok::<_, RtError>(pen(Pen::font_size(checked(
                "fontsize",
                bounds::pen_size("a font size", s)
            )?)))
        ),
    ]
}

pub fn constants() -> Vec<Constant> {
    let mut out = vec![
        Constant {
            name: "currentpen",
            ty: "pen",
            doc: "The pen drawing uses by default.",
            value: pen(Pen::default()),
        },
        Constant {
            name: "nullpen",
            ty: "pen",
            doc: "A pen that draws nothing.",
            value: pen(Pen::null()),
        },
        Constant {
            name: "currentprojection",
            ty: "projection",
            doc: "The projection of the picture (default perspective(5,4,2)).",
            value: Value::Projection(Rc::new(render::Picture::new().projection)),
        },
        Constant {
            name: "currentlight",
            ty: "light",
            doc: "The default light: surfaces are shaded.",
            value: Value::Light(true),
        },
        Constant {
            name: "nolight",
            ty: "light",
            doc: "No light: surfaces are drawn in flat colour.",
            value: Value::Light(false),
        },
        Constant {
            name: "solid",
            ty: "pen",
            doc: "Solid lines.",
            value: pen(Pen::line(LineType::Solid)),
        },
        Constant {
            name: "dashed",
            ty: "pen",
            doc: "Dashed lines.",
            value: pen(Pen::line(LineType::Dashed)),
        },
        Constant {
            name: "dotted",
            ty: "pen",
            doc: "Dotted lines.",
            value: pen(Pen::line(LineType::Dotted)),
        },
        Constant {
            name: "longdashed",
            ty: "pen",
            doc: "Long dashes.",
            value: pen(Pen::line(LineType::LongDashed)),
        },
        Constant {
            name: "dashdotted",
            ty: "pen",
            doc: "Dashes and dots.",
            value: pen(Pen::line(LineType::DashDotted)),
        },
        Constant {
            name: "bp",
            ty: "real",
            doc: "The PostScript point, 1/72 inch (the unit of widths).",
            value: Value::Real(1.0),
        },
        Constant {
            name: "pt",
            ty: "real",
            doc: "The TeX point, 1/72.27 inch, in bp.",
            value: Value::Real(72.0 / 72.27),
        },
        Constant {
            name: "mm",
            ty: "real",
            doc: "A millimetre in bp.",
            value: Value::Real(72.0 / 25.4),
        },
        Constant {
            name: "cm",
            ty: "real",
            doc: "A centimetre in bp.",
            value: Value::Real(72.0 / 2.54),
        },
        Constant {
            name: "inch",
            ty: "real",
            doc: "An inch in bp.",
            value: Value::Real(72.0),
        },
    ];
    let s = std::f64::consts::FRAC_1_SQRT_2;
    for (name, x, y) in [
        ("NoAlign", 0.0, 0.0),
        ("N", 0.0, 1.0),
        ("S", 0.0, -1.0),
        ("E", 1.0, 0.0),
        ("W", -1.0, 0.0),
        ("NE", s, s),
        ("NW", -s, s),
        ("SE", s, -s),
        ("SW", -s, -s),
    ] {
        out.push(Constant {
            name,
            ty: "pair",
            doc: "An alignment direction for labels.",
            value: Value::Pair(Vec2::new(x, y)),
        });
    }
    for &name in render::color_names() {
        if let Some(c) = render::named_color(name) {
            out.push(Constant {
                name,
                ty: "pen",
                doc: "A named colour.",
                value: pen(Pen::color(c)),
            });
        }
    }
    out
}
