//! Real math, output, strings and arrays: the library that is not algebra or drawing.

use super::convert::{FromValue, IntoResult};
use super::{Builtin, Constant};
use crate::algebra::{Dual, DualQuat, Quat, Vec2, Vec3};
use crate::runtime::{RtError, Runtime};
use crate::span::Span;
use crate::value::{Array, Value};
use std::rc::Rc;

/// Defines a built-in from its signature, doc and a closure over typed arguments. With a
/// leading `m;` the body also gets the machine.
macro_rules! builtin {
    ($sig:literal, $doc:literal, |$($p:ident : $t:ty),*| $body:expr) => {
        builtin!($sig, $doc, _m; |$($p : $t),*| $body)
    };
    ($sig:literal, $doc:literal, $m:ident; |$($p:ident : $t:ty),*| $body:expr) => {
        Builtin {
            sig: $sig,
            doc: $doc,
            imp: |$m: &mut dyn Runtime, args: &[Value]| -> Result<Value, RtError> {
                #[allow(unused_mut, unused_variables)]
                let mut it = args.iter();
                $(
                    let $p: $t = FromValue::from_value(
                        it.next().ok_or_else(|| RtError::new("internal error: missing argument"))?,
                    )?;
                )*
                IntoResult::into_result($body)
            },
        }
    };
}
pub(crate) use builtin;

/// A real function checked against its domain: outside it is an error naming the function
/// and the value, not a silent NaN.
fn real_fn(name: &str, x: f64, ok: bool, y: f64) -> Result<f64, String> {
    if ok && !y.is_nan() {
        Ok(y)
    } else {
        Err(format!(
            "{name}({}) is outside the domain of {name}",
            Value::Real(x)
        ))
    }
}

fn to_int(name: &str, x: f64) -> Result<i64, String> {
    if x.is_finite() && x.abs() < 9.2e18 {
        Ok(x as i64)
    } else {
        Err(format!("{name}({}) does not fit in an int", Value::Real(x)))
    }
}

fn approx(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol || x == y)
}

fn quat4(q: Quat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

fn dq8(q: DualQuat) -> [f64; 8] {
    let [a, b, c, d] = quat4(q.q);
    let [e, f, g, h] = quat4(q.qo);
    [a, b, c, d, e, f, g, h]
}

fn write_values(m: &mut dyn Runtime, args: &[Value]) -> Result<Value, RtError> {
    // `suffix=none` reaches here as a trailing `void`, which no script can pass (see
    // `Checker::write_suffix`).
    let (args, newline) = match args {
        [rest @ .., Value::Void] => (rest, false),
        _ => (args, true),
    };
    if m.asy.dialect == crate::dialect::Dialect::Asymptote {
        m.write_asy(args, newline)?;
        return Ok(Value::Void);
    }
    let mut s = m.format_values(args, true)?;
    if newline {
        s.push('\n');
    }
    m.print(&s)?;
    Ok(Value::Void)
}

fn string_of(m: &mut dyn Runtime, x: Value) -> Result<String, RtError> {
    if m.asy.dialect == crate::dialect::Dialect::Asymptote {
        return m.string_asy(&x);
    }
    m.format_values(std::slice::from_ref(&x), false)
}

fn bools(a: &Array) -> Vec<bool> {
    a.borrow()
        .iter()
        .map(|v| matches!(v, Value::Bool(true)))
        .collect()
}

fn sum_values(a: &Array) -> Result<Value, RtError> {
    let items = a.borrow();
    // An array of ints (or of reals) summed plain, in order; anything else, or an int
    // overflow (for its message), by the general loop below.
    let ints = items.iter().try_fold(0i64, |acc, v| match v {
        Value::Int(n) => acc.checked_add(*n),
        _ => None,
    });
    if let (Some(total), false) = (ints, items.is_empty()) {
        return Ok(Value::Int(total));
    }
    let reals = items.iter().try_fold(None, |acc: Option<f64>, v| match v {
        Value::Real(x) => Some(Some(acc.map_or(*x, |a| a + x))),
        _ => None,
    });
    if let Some(Some(total)) = reals {
        return Ok(Value::Real(total));
    }
    let mut acc: Option<Value> = None;
    for v in items.iter() {
        acc = Some(match acc {
            None => v.clone(),
            // Ints and reals added in place; anything else (and an int overflow, for its
            // message) through the operator.
            Some(acc) => match (acc, v) {
                (Value::Int(x), Value::Int(y)) if x.checked_add(*y).is_some() => Value::Int(x + y),
                (Value::Real(x), Value::Real(y)) => Value::Real(x + y),
                (x, _) => crate::ops::binary(crate::operator::BinOp::Add, x, v.clone())
                    .map_err(RtError::new)?,
            },
        });
    }
    Ok(acc.unwrap_or(Value::Int(0)))
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Real math, output, arrays, pairs and triples", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        // ----- real math -----
        builtin!("real sin(real x)", "The sine of x (radians).", |x: f64| x
            .sin()),
        builtin!(
            "real cos(real x)",
            "The cosine of x (radians).",
            |x: f64| x.cos()
        ),
        builtin!(
            "real tan(real x)",
            "The tangent of x (radians).",
            |x: f64| x.tan()
        ),
        builtin!(
            "real asin(real x)",
            "The arc sine, for -1 ≤ x ≤ 1.",
            |x: f64| real_fn("asin", x, (-1.0..=1.0).contains(&x), x.asin())
        ),
        builtin!(
            "real acos(real x)",
            "The arc cosine, for -1 ≤ x ≤ 1.",
            |x: f64| real_fn("acos", x, (-1.0..=1.0).contains(&x), x.acos())
        ),
        builtin!("real atan(real x)", "The arc tangent.", |x: f64| x.atan()),
        builtin!(
            "real atan2(real y, real x)",
            "The angle of the point (x, y), in (-π, π].",
            |y: f64, x: f64| y.atan2(x)
        ),
        builtin!("real sinh(real x)", "The hyperbolic sine.", |x: f64| x
            .sinh()),
        builtin!("real cosh(real x)", "The hyperbolic cosine.", |x: f64| x
            .cosh()),
        builtin!("real tanh(real x)", "The hyperbolic tangent.", |x: f64| x
            .tanh()),
        builtin!("real exp(real x)", "e to the x.", |x: f64| x.exp()),
        builtin!(
            "real log(real x)",
            "The natural logarithm, for x > 0.",
            |x: f64| real_fn("log", x, x > 0.0, x.ln())
        ),
        builtin!(
            "real log10(real x)",
            "The base-10 logarithm, for x > 0.",
            |x: f64| real_fn("log10", x, x > 0.0, x.log10())
        ),
        builtin!(
            "real sqrt(real x)",
            "The square root, for x ≥ 0.",
            |x: f64| real_fn("sqrt", x, x >= 0.0, x.sqrt())
        ),
        builtin!("real cbrt(real x)", "The cube root.", |x: f64| x.cbrt()),
        builtin!("int abs(int n)", "The absolute value.", |n: i64| n
            .checked_abs()
            .ok_or_else(|| format!("int overflow in abs({n})"))),
        builtin!("real abs(real x)", "The absolute value.", |x: f64| x.abs()),
        builtin!("int floor(real x)", "The greatest int ≤ x.", |x: f64| {
            to_int("floor", x.floor())
        }),
        builtin!("int ceil(real x)", "The least int ≥ x.", |x: f64| to_int(
            "ceil",
            x.ceil()
        )),
        builtin!(
            "int round(real x)",
            "The nearest int (halves away from zero).",
            |x: f64| to_int("round", x.round())
        ),
        builtin!(
            "int min(int a, int b)",
            "The smaller of a and b.",
            |a: i64, b: i64| a.min(b)
        ),
        builtin!(
            "real min(real a, real b)",
            "The smaller of a and b.",
            |a: f64, b: f64| a.min(b)
        ),
        builtin!(
            "int max(int a, int b)",
            "The larger of a and b.",
            |a: i64, b: i64| a.max(b)
        ),
        builtin!(
            "real max(real a, real b)",
            "The larger of a and b.",
            |a: f64, b: f64| a.max(b)
        ),
        builtin!(
            "real min(real[] a)",
            "The smallest element of a non-empty array.",
            |a: Vec<f64>| a
                .iter()
                .copied()
                .reduce(f64::min)
                .ok_or_else(|| "min of an empty array".to_string())
        ),
        builtin!(
            "real max(real[] a)",
            "The largest element of a non-empty array.",
            |a: Vec<f64>| a
                .iter()
                .copied()
                .reduce(f64::max)
                .ok_or_else(|| "max of an empty array".to_string())
        ),
        builtin!(
            "real degrees(real radians)",
            "Radians to degrees.",
            |x: f64| x.to_degrees()
        ),
        builtin!(
            "real radians(real degrees)",
            "Degrees to radians.",
            |x: f64| x.to_radians()
        ),
        builtin!(
            "real Sin(real degrees)",
            "The sine of an angle in degrees (Asymptote's); exact at multiples of 90°.",
            |x: f64| crate::algebra::degrees::sin_deg(x)
        ),
        builtin!(
            "real Cos(real degrees)",
            "The cosine of an angle in degrees (Asymptote's); exact at multiples of 90°.",
            |x: f64| crate::algebra::degrees::cos_deg(x)
        ),
        builtin!(
            "real Tan(real degrees)",
            "The tangent of an angle in degrees; 0 at multiples of 180°, an error at odd multiples of 90°.",
            |x: f64| crate::algebra::degrees::tan_deg(x)
        ),
        builtin!(
            "real aSin(real x)",
            "The arc sine in degrees, in [-90, 90], for -1 ≤ x ≤ 1.",
            |x: f64| crate::algebra::degrees::asin_deg(x)
        ),
        builtin!(
            "real aCos(real x)",
            "The arc cosine in degrees, in [0, 180], for -1 ≤ x ≤ 1.",
            |x: f64| crate::algebra::degrees::acos_deg(x)
        ),
        builtin!(
            "real aTan(real x)",
            "The arc tangent in degrees, in [-90, 90].",
            |x: f64| crate::algebra::degrees::atan_deg(x)
        ),
        // ----- comparison -----
        builtin!(
            "bool approx_equal(real x, real y, real tol = 1e-10)",
            "Whether |x − y| ≤ tol.",
            |x: f64, y: f64, tol: f64| approx(&[x], &[y], tol)
        ),
        builtin!(
            "bool approx_equal(pair x, pair y, real tol = 1e-10)",
            "Whether every coordinate agrees within tol.",
            |x: Vec2, y: Vec2, tol: f64| approx(&[x.x, x.y], &[y.x, y.y], tol)
        ),
        builtin!(
            "bool approx_equal(triple x, triple y, real tol = 1e-10)",
            "Whether every coordinate agrees within tol.",
            |x: Vec3, y: Vec3, tol: f64| approx(&x.to_array(), &y.to_array(), tol)
        ),
        builtin!(
            "bool approx_equal(dual x, dual y, real tol = 1e-10)",
            "Whether both parts agree within tol.",
            |x: Dual, y: Dual, tol: f64| approx(&[x.a, x.b], &[y.a, y.b], tol)
        ),
        builtin!(
            "bool approx_equal(quat x, quat y, real tol = 1e-10)",
            "Whether all four components agree within tol.",
            |x: Quat, y: Quat, tol: f64| approx(&quat4(x), &quat4(y), tol)
        ),
        builtin!(
            "bool approx_equal(dualquat x, dualquat y, real tol = 1e-10)",
            "Whether all eight components agree within tol.",
            |x: DualQuat, y: DualQuat, tol: f64| approx(&dq8(x), &dq8(y), tol)
        ),
        builtin!(
            "bool approx_equal(real[] x, real[] y, real tol = 1e-10)",
            "Whether the arrays have one length and agree within tol.",
            |x: Vec<f64>, y: Vec<f64>, tol: f64| approx(&x, &y, tol)
        ),
        // ----- output and strings -----
        Builtin {
            sig: "void write(...)",
            doc: "Prints its arguments separated by spaces, then a newline (none with `suffix=none`; in the Asymptote dialect as asy prints them).",
            imp: write_values,
        },
        builtin!(
            "string string(any x)",
            "x formatted as write prints it.",
            m; |x: Value| string_of(m, x)
        ),
        builtin!(
            "string format(real x, int digits)",
            "x with a fixed number of decimals (nan, inf print as write prints them).",
            |x: f64, digits: i64| {
                let d = usize::try_from(digits)
                    .map_err(|_| format!("format: digits must be ≥ 0, found {digits}"))?
                    .min(40);
                Ok::<_, String>(crate::algebra::format::fmt_fixed(x, d))
            }
        ),
        builtin!(
            "void assert(bool condition, string message = \"\")",
            "Stops with a runtime error carrying message if condition is false.",
            |c: bool, msg: Rc<str>| {
                if c {
                    Ok(())
                } else if msg.is_empty() {
                    Err("assertion failed".to_string())
                } else {
                    Err(format!("assertion failed: {msg}"))
                }
            }
        ),
        // ----- arrays -----
        builtin!("int[] sequence(int n)", "The array {0, 1, …, n−1}.", m; |n: i64| {
            let len = usize::try_from(n).map_err(|_| RtError::new(format!("sequence({n}): the length must be ≥ 0")))?;
            m.check_array_len(len)?;
            Ok::<_, RtError>(Value::array((0..n).map(Value::Int).collect()))
        }),
        builtin!("real[] uniform(real a, real b, int n)", "n+1 evenly spaced values from a to b.", m; |a: f64, b: f64, n: i64| {
            let len = usize::try_from(n).ok().filter(|&n| n >= 1).ok_or_else(|| RtError::new(format!("uniform: n must be ≥ 1, found {n}")))?;
            m.check_array_len(len + 1)?;
            Ok::<_, RtError>((0..=len).map(|i| if i == len { b } else { a + (b - a) * i as f64 / len as f64 }).collect::<Vec<f64>>())
        }),
        builtin!(
            "int sum(int[] a)",
            "The sum of the elements.",
            |a: Array| sum_values(&a)
        ),
        builtin!(
            "real sum(real[] a)",
            "The sum of the elements.",
            |a: Array| sum_values(&a).map(|v| if let Value::Int(0) = v {
                Value::Real(0.0)
            } else {
                v
            })
        ),
        builtin!(
            "dual sum(dual[] a)",
            "The sum of the elements.",
            |a: Array| sum_values(&a).map(|v| if let Value::Int(0) = v {
                Value::Dual(Dual::new(0.0, 0.0))
            } else {
                v
            })
        ),
        builtin!(
            "triple sum(triple[] a)",
            "The sum of the elements.",
            |a: Array| sum_values(&a).map(|v| if let Value::Int(0) = v {
                Value::Triple(Vec3::ZERO)
            } else {
                v
            })
        ),
        builtin!(
            "bool all(bool[] a)",
            "Whether every element is true.",
            |a: Array| bools(&a).iter().all(|&b| b)
        ),
        builtin!(
            "bool any(bool[] a)",
            "Whether some element is true.",
            |a: Array| bools(&a).iter().any(|&b| b)
        ),
        // ----- pairs and triples -----
        builtin!(
            "real dot(triple a, triple b)",
            "The dot product.",
            |a: Vec3, b: Vec3| a.dot(b)
        ),
        builtin!(
            "real dot(pair a, pair b)",
            "The dot product.",
            |a: Vec2, b: Vec2| a.dot(b)
        ),
        builtin!(
            "triple cross(triple a, triple b)",
            "The cross product a × b.",
            |a: Vec3, b: Vec3| a.cross(b)
        ),
        builtin!("real abs(triple v)", "The length of v.", |v: Vec3| v.norm()),
        builtin!("real abs(pair v)", "The length of v.", |v: Vec2| v.norm()),
        builtin!(
            "triple unit(triple v)",
            "v scaled to length 1 (an error for the zero vector).",
            |v: Vec3| v
                .try_unit()
                .ok_or_else(|| "unit of the zero triple".to_string())
        ),
        builtin!(
            "pair unit(pair v)",
            "v scaled to length 1 (an error for the zero vector).",
            |v: Vec2| v
                .try_unit()
                .ok_or_else(|| "unit of the zero pair".to_string())
        ),
        builtin!(
            "triple dir(real colatitude, real longitude)",
            "The unit triple at a colatitude and longitude in degrees.",
            |c: f64, l: f64| {
                let (c, l) = (c.to_radians(), l.to_radians());
                Vec3::new(c.sin() * l.cos(), c.sin() * l.sin(), c.cos())
            }
        ),
        builtin!(
            "pair dir(real degrees)",
            "The unit pair at an angle in degrees.",
            |d: f64| Vec2::new(d.to_radians().cos(), d.to_radians().sin())
        ),
        builtin!(
            "pair expi(real angle)",
            "The unit pair (cos angle, sin angle).",
            |t: f64| Vec2::new(t.cos(), t.sin())
        ),
        builtin!("real xpart(pair z)", "The x coordinate.", |z: Vec2| z.x),
        builtin!("real ypart(pair z)", "The y coordinate.", |z: Vec2| z.y),
        builtin!("real xpart(triple v)", "The x coordinate.", |v: Vec3| v.x),
        builtin!("real ypart(triple v)", "The y coordinate.", |v: Vec3| v.y),
        builtin!("real zpart(triple v)", "The z coordinate.", |v: Vec3| v.z),
        // ----- calculus -----
        builtin!("real diff(dual f(dual), real x)", "The derivative f′(x): the dual part of f(x + ε).", m; |f: Value, x: f64| {
            match m.call_value(&f, &[Value::Dual(Dual::new(x, 1.0))], Span::default())? {
                Value::Dual(d) => Ok::<_, RtError>(d.b),
                _ => Err(RtError::new("internal error: diff's function returned no dual")),
            }
        }),
    ]
}

pub fn constants() -> Vec<Constant> {
    vec![
        Constant {
            name: "pi",
            ty: "real",
            doc: "π = 3.14159…",
            value: Value::Real(std::f64::consts::PI),
        },
        Constant {
            name: "inf",
            ty: "real",
            doc: "Positive infinity.",
            value: Value::Real(f64::INFINITY),
        },
        Constant {
            name: "realEpsilon",
            ty: "real",
            doc: "The gap between 1 and the next real (2.22e-16).",
            value: Value::Real(f64::EPSILON),
        },
        Constant {
            name: "realMax",
            ty: "real",
            doc: "The largest finite real.",
            value: Value::Real(f64::MAX),
        },
        Constant {
            name: "eps",
            ty: "dual",
            doc: "The dual unit ε (ε² = 0).",
            value: Value::Dual(Dual::new(0.0, 1.0)),
        },
        Constant {
            name: "ε",
            ty: "dual",
            doc: "The dual unit ε (ε² = 0).",
            value: Value::Dual(Dual::new(0.0, 1.0)),
        },
        Constant {
            name: "i",
            ty: "quat",
            doc: "The quaternion unit i.",
            value: Value::Quat(Quat::new(0.0, 1.0, 0.0, 0.0)),
        },
        Constant {
            name: "j",
            ty: "quat",
            doc: "The quaternion unit j.",
            value: Value::Quat(Quat::new(0.0, 0.0, 1.0, 0.0)),
        },
        Constant {
            name: "k",
            ty: "quat",
            doc: "The quaternion unit k.",
            value: Value::Quat(Quat::new(0.0, 0.0, 0.0, 1.0)),
        },
        Constant {
            name: "O",
            ty: "triple",
            doc: "The origin (0,0,0).",
            value: Value::Triple(Vec3::ZERO),
        },
        Constant {
            name: "X",
            ty: "triple",
            doc: "The unit triple (1,0,0).",
            value: Value::Triple(Vec3::X),
        },
        Constant {
            name: "Y",
            ty: "triple",
            doc: "The unit triple (0,1,0).",
            value: Value::Triple(Vec3::Y),
        },
        Constant {
            name: "Z",
            ty: "triple",
            doc: "The unit triple (0,0,1).",
            value: Value::Triple(Vec3::Z),
        },
    ]
}
