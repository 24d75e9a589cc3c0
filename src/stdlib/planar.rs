//! Asymptote's 2-D `transform`s: `shift`, `rotate`, `scale`, `xscale`, `yscale`, `reflect`,
//! `slant`, `inverse`, and the hidden built-ins the checker turns `t * u`, `t * z`, `t * g`
//! and `write(t)` into (see `check::planar`). The maps are `render::planar`'s.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::draw::checked;
use super::Builtin;
use crate::algebra::Vec2;
use crate::render::planar::Transform2;
use crate::render::{bounds, Path2};
use crate::runtime::{RtError, Runtime};
use crate::value::{format_real, Value};
use std::rc::Rc;

impl FromValue for Transform2 {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Transform3(t) => Ok(Transform2::of_embedded(t)),
            _ => Err(RtError::new(
                "internal error: a built-in expected a transform",
            )),
        }
    }
}

fn transform(t: Transform2) -> Value {
    Value::Transform3(Rc::new(t.embedded()))
}

/// A finite number in range, or the error of `name` about `what`.
fn finite(name: &str, what: &str, x: f64) -> Result<f64, RtError> {
    if x.is_finite() && x.abs() <= bounds::MAX_COORD {
        Ok(x)
    } else {
        Err(RtError::new(format!(
            "{name}: {what} {} is not a finite number in range",
            bounds::show(x)
        )))
    }
}

fn point(name: &str, z: Vec2) -> Result<Vec2, RtError> {
    checked(name, bounds::point2(z))?;
    Ok(z)
}

/// asy's `write(t)`: `(x,y,xx,xy,yx,yy)`, each number as `write` prints a real in the
/// script's dialect.
fn text(m: &mut dyn Runtime, t: Transform2) -> Result<Value, RtError> {
    let mut out = String::from("(");
    for (i, x) in t.numbers().iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        if m.asy.dialect == crate::dialect::Dialect::Asymptote {
            out.push_str(&m.string_asy(&Value::Real(*x))?);
        } else {
            format_real(*x, &mut out);
        }
    }
    out.push(')');
    Ok(Value::Str(out.into()))
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("2-D transforms", table())]
}

// rustfmt would write the empty closure `| |` as `||`, which the macro does not take.
#[rustfmt::skip]
fn table() -> Vec<Builtin> {
    vec![
        builtin!(
            "transform shift(pair z)",
            "The translation by z.",
            |z: Vec2| Ok::<_, RtError>(transform(Transform2::shift(point("shift", z)?)))
        ),
        builtin!(
            "transform shift(real x, real y)",
            "The translation by (x, y).",
            |x: f64, y: f64| {
                Ok::<_, RtError>(transform(Transform2::shift(point(
                    "shift",
                    Vec2::new(x, y),
                )?)))
            }
        ),
        builtin!(
            "transform rotate(real angle)",
            "The rotation by angle degrees counterclockwise about the origin.",
            |a: f64| {
                let a = finite("rotate", "the angle", a)?;
                Ok::<_, RtError>(transform(Transform2::rotate(a, Vec2::ZERO)))
            }
        ),
        builtin!(
            "transform rotate(real angle, pair z)",
            "The rotation by angle degrees counterclockwise about z.",
            |a: f64, z: Vec2| {
                let a = finite("rotate", "the angle", a)?;
                Ok::<_, RtError>(transform(Transform2::rotate(a, point("rotate", z)?)))
            }
        ),
        builtin!(
            "transform scale(real s)",
            "Scaling by s about the origin.",
            |s: f64| {
                let s = finite("scale", "the factor", s)?;
                Ok::<_, RtError>(transform(Transform2::scale(s, s)))
            }
        ),
        builtin!(
            "transform scale(real x, real y)",
            "Scaling by x along x and y along y.",
            |x: f64, y: f64| {
                Ok::<_, RtError>(transform(Transform2::scale(
                    finite("scale", "the factor", x)?,
                    finite("scale", "the factor", y)?,
                )))
            }
        ),
        builtin!(
            "transform xscale(real s)",
            "Scaling by s along x.",
            |s: f64| {
                Ok::<_, RtError>(transform(Transform2::scale(
                    finite("xscale", "the factor", s)?,
                    1.0,
                )))
            }
        ),
        builtin!(
            "transform yscale(real s)",
            "Scaling by s along y.",
            |s: f64| {
                Ok::<_, RtError>(transform(Transform2::scale(
                    1.0,
                    finite("yscale", "the factor", s)?,
                )))
            }
        ),
        builtin!(
            "transform slant(real s)",
            "The shear (x, y) ↦ (x + s·y, y).",
            |s: f64| {
                Ok::<_, RtError>(transform(Transform2::slant(finite(
                    "slant",
                    "the slant",
                    s,
                )?)))
            }
        ),
        builtin!(
            "transform reflect(pair a, pair b)",
            "The reflection in the line through a and b.",
            |a: Vec2, b: Vec2| {
                let (a, b) = (point("reflect", a)?, point("reflect", b)?);
                Transform2::reflect(a, b).map(transform).ok_or_else(|| {
                    RtError::new("reflect: a and b are the same point, so they give no line")
                })
            }
        ),
        builtin!("transform identity()", "The identity transform.", | | {
            transform(Transform2::IDENTITY)
        }),
        builtin!(
            "transform inverse(transform t)",
            "The inverse map (an error for a singular one).",
            |t: Transform2| {
                t.inverse()
                .map(transform)
                .ok_or_else(|| RtError::new("inverse: the transform is singular (it squashes the plane onto a line or a point)"))
            }
        ),
        builtin!(
            "transform __transform_mul(transform t, transform u)",
            "",
            |t: Transform2, u: Transform2| transform(t.compose(&u))
        ),
        builtin!(
            "pair __transform_mul(transform t, pair z)",
            "",
            |t: Transform2, z: Vec2| t.apply(z)
        ),
        builtin!(
            "path __transform_mul(transform t, path g)",
            "",
            |t: Transform2, g: Path2| Value::Path(Rc::new(t.apply_path(&g)))
        ),
        builtin!("string __transform_text(transform t)", "", m; |t: Transform2| text(m, t)),
        builtin!("real __transform_field(transform t, int i)", "", |t: Transform2, i: i64| {
            usize::try_from(i)
                .ok()
                .and_then(|i| t.numbers().get(i).copied())
                .ok_or_else(|| RtError::new("internal error: no such field of a transform"))
        }),
    ]
}
