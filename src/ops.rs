//! The operators on values, once the checker has settled the operand types. Below both the
//! checker (which folds constants through them) and the evaluator (which runs them), so they
//! know only values and the operator enums ([`crate::operator`]).

use crate::algebra::{Dual, DualQuat, Quat, Vec2, Vec3};
use crate::operator::{BinOp, Conversion, ElemOp, ElemShape, Field, Inline, UnOp};
use crate::render::{Join, Path2};
use crate::value::Value;
use std::rc::Rc;

type R = Result<Value, String>;

fn mismatch(what: &str, a: &Value, b: &Value) -> String {
    format!("internal error: {what} on {} and {}", kind(a), kind(b))
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Void => "void",
        Value::Bool(_) => "bool",
        Value::Int(_) => "int",
        Value::Real(_) => "real",
        Value::Pair(_) => "pair",
        Value::Triple(_) => "triple",
        Value::Dual(_) => "dual",
        Value::Quat(_) => "quat",
        Value::DualQuat(_) => "dualquat",
        Value::Str(_) => "string",
        Value::Array(_) => "array",
        Value::Function(_) => "function",
        Value::Pen(_) => "pen",
        Value::Path(_) => "path",
        Value::Path3(_) => "path3",
        Value::Surface(_) => "surface",
        Value::Projection(_) => "projection",
        Value::Light(_) => "light",
        Value::Arrow(_) => "arrowbar",
        Value::Cycle => "cycle",
        Value::Label(_) => "Label",
        Value::Position(_) => "position",
        Value::Picture(_) => "picture",
        Value::Transform3(_) => "transform3",
        Value::Axis(_) => "axis",
        Value::Ticks3(_) => "ticks3",
        Value::Ticks(_) => "ticks",
        Value::TickModifier(_) => "tickmodifier",
        Value::Interpolate(_) => "interpolate",
        Value::ScaleT(_) => "scaleT",
        Value::Marker(_) => "marker",
        Value::FillType(_) => "filltype",
        Value::Frame(_) => "frame",
        Value::Animation(_) => "animation",
        Value::Struct(_) => "struct",
        Value::Null => "null",
        Value::Cell(_) => "cell",
    }
}

#[cold]
fn int_overflow(a: i64, op: &str, b: i64) -> String {
    format!("int overflow in {a} {op} {b}")
}

/// An arithmetic operator on two ints: the one definition that both the value path
/// ([`binary`]) and the evaluator's unboxed path use.
#[inline]
pub fn int_arith(op: BinOp, x: i64, y: i64) -> Result<i64, String> {
    match op {
        BinOp::Add => x.checked_add(y).ok_or_else(|| int_overflow(x, "+", y)),
        BinOp::Sub => x.checked_sub(y).ok_or_else(|| int_overflow(x, "-", y)),
        BinOp::Mul => x.checked_mul(y).ok_or_else(|| int_overflow(x, "*", y)),
        BinOp::IntDiv => {
            if y == 0 {
                Err(format!("integer division by zero ({x} # 0)"))
            } else if x == i64::MIN && y == -1 {
                Err(int_overflow(x, "#", y))
            } else {
                Ok(floor_div(x, y))
            }
        }
        BinOp::Mod => {
            if y == 0 {
                Err(format!("integer remainder by zero ({x} % 0)"))
            } else if x == i64::MIN && y == -1 {
                Ok(0)
            } else {
                Ok(x - floor_div(x, y) * y)
            }
        }
        BinOp::Pow => match x {
            // Exact ints for every exponent, negative or huge (Asymptote also allows 1 and
            // −1 to negative powers).
            1 => Ok(1),
            -1 => Ok(if y % 2 == 0 { 1 } else { -1 }),
            _ if y < 0 => Err(format!(
                "negative exponent in the int power {x}^{y}: an int power is an int; \
                 write {x}.0^{y} for a real result"
            )),
            0 => Ok(i64::from(y == 0)),
            _ => u32::try_from(y)
                .ok()
                .and_then(|n| x.checked_pow(n))
                .ok_or_else(|| int_overflow(x, "^", y)),
        },
        _ => Err(format!("internal error: {op:?} on int and int")),
    }
}

/// An arithmetic operator on two reals (see [`int_arith`]).
#[inline]
pub fn real_arith(op: BinOp, x: f64, y: f64) -> Result<f64, String> {
    match op {
        BinOp::Add => Ok(x + y),
        BinOp::Sub => Ok(x - y),
        BinOp::Mul => Ok(x * y),
        BinOp::Div => {
            if y == 0.0 {
                Err(format!("division by zero ({} / 0)", Value::Real(x)))
            } else {
                Ok(x / y)
            }
        }
        BinOp::Mod => {
            if y == 0.0 {
                Err(format!("remainder by zero ({} % 0)", Value::Real(x)))
            } else {
                Ok(x - (x / y).floor() * y)
            }
        }
        BinOp::Pow => {
            let p = x.powf(y);
            if p.is_nan() {
                Err(format!(
                    "{} ^ {} is not a real number",
                    Value::Real(x),
                    Value::Real(y)
                ))
            } else {
                Ok(p)
            }
        }
        _ => Err(format!("internal error: {op:?} on real and real")),
    }
}

/// A comparison operator. An unordered pair (a NaN) is neither less, greater nor equal.
#[inline]
pub fn compare<T: PartialOrd + ?Sized>(op: BinOp, x: &T, y: &T) -> bool {
    match op {
        BinOp::Lt => x < y,
        BinOp::Le => x <= y,
        BinOp::Gt => x > y,
        BinOp::Ge => x >= y,
        BinOp::Eq => x == y,
        _ => x != y,
    }
}

pub fn unary(op: UnOp, v: Value) -> R {
    use Value::*;
    Ok(match (op, v) {
        (UnOp::Not, Bool(b)) => Bool(!b),
        (UnOp::Neg, Int(n)) => Int(n
            .checked_neg()
            .ok_or_else(|| format!("int overflow in -({n})"))?),
        (UnOp::Neg, Real(x)) => Real(-x),
        (UnOp::Neg, Pair(p)) => Pair(-p),
        (UnOp::Neg, Triple(p)) => Triple(-p),
        (UnOp::Neg, Dual(z)) => Dual(-z),
        (UnOp::Neg, Quat(q)) => Quat(-q),
        (UnOp::Neg, DualQuat(q)) => DualQuat(-q),
        (UnOp::Neg, Array(a)) => {
            let items = a
                .borrow()
                .iter()
                .map(|x| unary(UnOp::Neg, x.clone()))
                .collect::<Result<Vec<_>, _>>()?;
            Value::array(items)
        }
        (op, v) => return Err(format!("internal error: unary {op:?} on {}", kind(&v))),
    })
}

pub fn binary(op: BinOp, a: Value, b: Value) -> R {
    use Value::*;
    match op {
        BinOp::Add => match (a, b) {
            (Int(x), Int(y)) => int_arith(op, x, y).map(Int),
            (Real(x), Real(y)) => Ok(Real(x + y)),
            (Dual(x), Dual(y)) => Ok(Dual(x + y)),
            (Quat(x), Quat(y)) => Ok(Quat(x + y)),
            (DualQuat(x), DualQuat(y)) => Ok(DualQuat(x + y)),
            (Triple(x), Triple(y)) => Ok(Triple(x + y)),
            (Pair(x), Pair(y)) => Ok(Pair(x + y)),
            (a, b) => Err(mismatch("+", &a, &b)),
        },
        BinOp::Sub => match (a, b) {
            (Int(x), Int(y)) => int_arith(op, x, y).map(Int),
            (Real(x), Real(y)) => Ok(Real(x - y)),
            (Dual(x), Dual(y)) => Ok(Dual(x - y)),
            (Quat(x), Quat(y)) => Ok(Quat(x - y)),
            (DualQuat(x), DualQuat(y)) => Ok(DualQuat(x - y)),
            (Triple(x), Triple(y)) => Ok(Triple(x - y)),
            (Pair(x), Pair(y)) => Ok(Pair(x - y)),
            (a, b) => Err(mismatch("-", &a, &b)),
        },
        BinOp::Mul => match (a, b) {
            (Int(x), Int(y)) => int_arith(op, x, y).map(Int),
            (Real(x), Real(y)) => Ok(Real(x * y)),
            (Dual(x), Dual(y)) => Ok(Dual(x * y)),
            (Quat(x), Quat(y)) => Ok(Quat(x * y)),
            (DualQuat(x), DualQuat(y)) => Ok(DualQuat(x * y)),
            (a, b) => Err(mismatch("*", &a, &b)),
        },
        BinOp::Div => match (a, b) {
            (Real(x), Real(y)) => real_arith(op, x, y).map(Real),
            (Dual(x), Dual(y)) => x.checked_div(y).map(Dual).map_err(|e| e.to_string()),
            (Quat(x), Quat(y)) => Ok(Quat(x * y.inverse().map_err(|e| e.to_string())?)),
            (DualQuat(x), DualQuat(y)) => Ok(DualQuat(x * y.inverse().map_err(|e| e.to_string())?)),
            (a, b) => Err(mismatch("/", &a, &b)),
        },
        BinOp::IntDiv => match (a, b) {
            (Int(x), Int(y)) => int_arith(op, x, y).map(Int),
            (a, b) => Err(mismatch("#", &a, &b)),
        },
        BinOp::Mod => match (a, b) {
            (Int(x), Int(y)) => int_arith(op, x, y).map(Int),
            (Real(x), Real(y)) => real_arith(op, x, y).map(Real),
            (a, b) => Err(mismatch("%", &a, &b)),
        },
        BinOp::Pow => match (a, b) {
            (Int(x), Int(n)) => int_arith(op, x, n).map(Int),
            (Real(x), Real(y)) => real_arith(op, x, y).map(Real),
            (a, b) => Err(mismatch("^", &a, &b)),
        },
        BinOp::PowInt => {
            let Int(n) = b else {
                return Err(mismatch("^", &a, &b));
            };
            match a {
                // Exact in the exponent's parity beyond 2⁵³ ((-1)^(2⁶³−1) is −1).
                Real(x) => Ok(Real(crate::algebra::dual::real_powi(x, n as i128))),
                Dual(z) => z.powi(n).map(Dual).map_err(|e| e.to_string()),
                Quat(q) => q.powi(n).map(Quat).map_err(|e| e.to_string()),
                DualQuat(q) => q.powi(n).map(DualQuat).map_err(|e| e.to_string()),
                a => Err(mismatch("^", &a, &Int(n))),
            }
        }
        BinOp::PowReal => match (a, b) {
            (Dual(z), Real(x)) => z.powf(x).map(Dual).map_err(|e| e.to_string()),
            (a, b) => Err(mismatch("^", &a, &b)),
        },
        BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => Ok(Bool(match (&a, &b) {
            (Int(x), Int(y)) => compare(op, x, y),
            (Real(x), Real(y)) => compare(op, x, y),
            (Str(x), Str(y)) => compare(op, x, y),
            _ => return Err(mismatch("comparison", &a, &b)),
        })),
        BinOp::Eq => Ok(Bool(a == b)),
        BinOp::Ne => Ok(Bool(a != b)),
        BinOp::Scale { scalar_first } => {
            let (v, s) = if scalar_first { (b, a) } else { (a, b) };
            match (v, s) {
                (Triple(v), Real(s)) => Ok(Triple(v * s)),
                (Pair(v), Real(s)) => Ok(Pair(v * s)),
                (v, s) => Err(mismatch("scaling", &v, &s)),
            }
        }
        BinOp::ScaleDiv => match (a, b) {
            (_, Real(0.0)) => Err("division by zero (vector / 0)".into()),
            (Triple(v), Real(s)) => Ok(Triple(v / s)),
            (Pair(v), Real(s)) => Ok(Pair(v / s)),
            (a, b) => Err(mismatch("/", &a, &b)),
        },
        BinOp::Concat => match (a, b) {
            (Str(x), Str(y)) => {
                // Exactly the room needed: a doubling buffer would hold up to twice the text.
                let mut s = String::with_capacity(x.len() + y.len());
                s.push_str(&x);
                s.push_str(&y);
                Ok(Str(s.into()))
            }
            (a, b) => Err(mismatch("+", &a, &b)),
        },
        BinOp::Transform3 => match (a, b) {
            (Transform3(t), Transform3(u)) => Ok(Transform3(Rc::new(t.compose(&u)))),
            (Transform3(t), Triple(p)) => Ok(Triple(t.apply(p))),
            (Transform3(t), Path3(g)) => Ok(Path3(Rc::new(t.apply_path(&g)))),
            (Transform3(t), Surface(s)) => Ok(Surface(Rc::new(t.apply_surface(&s)))),
            (a, b) => Err(mismatch("*", &a, &b)),
        },
        BinOp::PenCombine => match (a, b) {
            (Pen(x), Pen(y)) => Ok(Pen(Rc::new(x.combine(&y)))),
            (a, b) => Err(mismatch("+", &a, &b)),
        },
        BinOp::PenWidth { real_first } => {
            let (p, w) = if real_first { (b, a) } else { (a, b) };
            match (p, w) {
                (Pen(p), Real(w)) => {
                    crate::render::bounds::line_width(w).map_err(|e| format!("+: {e}"))?;
                    Ok(Pen(Rc::new(p.combine(&crate::render::Pen::width(w)))))
                }
                (p, w) => Err(mismatch("+", &p, &w)),
            }
        }
        BinOp::Join { smooth, three_d } => join(
            a,
            b,
            if smooth { Join::Smooth } else { Join::Straight },
            three_d,
        ),
        BinOp::ElementWise { op, shape } => elementwise(op, shape, a, b),
        BinOp::MatMul => mat_mul::<String>(&a, &b, &mut || Ok(())),
        BinOp::MatVec => {
            let x = matrix(&a)?;
            let v = vector(&b)?;
            if x.iter().any(|row| row.len() != v.len()) {
                return Err(format!(
                    "cannot multiply a {}×{} matrix by a vector of length {}",
                    x.len(),
                    x.first().map_or(0, Vec::len),
                    v.len()
                ));
            }
            Ok(Value::array(
                x.iter()
                    .map(|row| Real(row.iter().zip(&v).map(|(a, b)| a * b).sum()))
                    .collect(),
            ))
        }
    }
}

/// The operation `op` on two values of the inline type `k`, picked once (the compiler's
/// `ExKind::Inline`): each is `binary`'s arm for that type, without matching the operator.
pub fn inline_binary(k: Inline, op: BinOp) -> fn(Value, Value) -> R {
    use Value::*;
    macro_rules! on {
        ($variant:ident, $sym:literal, |$x:ident, $y:ident| $body:expr) => {
            |a, b| match (a, b) {
                ($variant($x), $variant($y)) => $body,
                (a, b) => Err(mismatch($sym, &a, &b)),
            }
        };
    }
    match (k, op) {
        (Inline::Dual, BinOp::Add) => on!(Dual, "+", |x, y| Ok(Dual(x + y))),
        (Inline::Dual, BinOp::Sub) => on!(Dual, "-", |x, y| Ok(Dual(x - y))),
        (Inline::Dual, BinOp::Mul) => on!(Dual, "*", |x, y| Ok(Dual(x * y))),
        (Inline::Dual, BinOp::Div) => on!(Dual, "/", |x, y| x
            .checked_div(y)
            .map(Dual)
            .map_err(|e| e.to_string())),
        (Inline::Quat, BinOp::Add) => on!(Quat, "+", |x, y| Ok(Quat(x + y))),
        (Inline::Quat, BinOp::Sub) => on!(Quat, "-", |x, y| Ok(Quat(x - y))),
        (Inline::Quat, BinOp::Mul) => on!(Quat, "*", |x, y| Ok(Quat(x * y))),
        (Inline::Quat, BinOp::Div) => on!(Quat, "/", |x, y| Ok(Quat(
            x * y.inverse().map_err(|e| e.to_string())?
        ))),
        (Inline::DualQuat, BinOp::Add) => on!(DualQuat, "+", |x, y| Ok(DualQuat(x + y))),
        (Inline::DualQuat, BinOp::Sub) => on!(DualQuat, "-", |x, y| Ok(DualQuat(x - y))),
        (Inline::DualQuat, BinOp::Mul) => on!(DualQuat, "*", |x, y| Ok(DualQuat(x * y))),
        (Inline::DualQuat, BinOp::Div) => on!(DualQuat, "/", |x, y| Ok(DualQuat(
            x * y.inverse().map_err(|e| e.to_string())?
        ))),
        (Inline::Pair, BinOp::Add) => on!(Pair, "+", |x, y| Ok(Pair(x + y))),
        (Inline::Pair, BinOp::Sub) => on!(Pair, "-", |x, y| Ok(Pair(x - y))),
        (Inline::Triple, BinOp::Add) => on!(Triple, "+", |x, y| Ok(Triple(x + y))),
        (Inline::Triple, BinOp::Sub) => on!(Triple, "-", |x, y| Ok(Triple(x - y))),
        // `Inline::of` makes no other pair.
        _ => |a, b| Err(mismatch("an operation the checker did not settle", &a, &b)),
    }
}

/// The product of two `real[][]` matrices; `poll` is called before each row of the result
/// (the evaluator charges the row's work there, so that a long product can be stopped).
pub fn mat_mul<E: From<String>>(
    a: &Value,
    b: &Value,
    poll: &mut dyn FnMut() -> Result<(), E>,
) -> Result<Value, E> {
    let x = matrix(a)?;
    let y = matrix(b)?;
    let inner = y.len();
    if x.iter().any(|row| row.len() != inner) {
        return Err(format!(
            "cannot multiply a {}×{} matrix by a {}×{} matrix",
            x.len(),
            x.first().map_or(0, Vec::len),
            inner,
            y.first().map_or(0, Vec::len)
        )
        .into());
    }
    let cols = y.first().map_or(0, Vec::len);
    if y.iter().any(|row| row.len() != cols) {
        return Err("the right matrix has rows of different lengths"
            .to_string()
            .into());
    }
    let mut rows = Vec::with_capacity(x.len());
    for row in &x {
        poll()?;
        let r = (0..cols)
            .map(|j| Value::Real((0..inner).map(|k| row[k] * y[k][j]).sum()))
            .collect();
        rows.push(Value::array(r));
    }
    Ok(Value::array(rows))
}

/// Division rounding toward negative infinity.
fn floor_div(x: i64, y: i64) -> i64 {
    let q = x.wrapping_div(y);
    if (x % y != 0) && ((x < 0) != (y < 0)) {
        q - 1
    } else {
        q
    }
}

fn vector(v: &Value) -> Result<Vec<f64>, String> {
    match v {
        Value::Array(a) => a
            .borrow()
            .iter()
            .map(|x| {
                x.as_real()
                    .ok_or_else(|| "internal error: matrix entry is not a real".to_string())
            })
            .collect(),
        _ => Err("internal error: expected a real[]".into()),
    }
}

fn matrix(v: &Value) -> Result<Vec<Vec<f64>>, String> {
    match v {
        Value::Array(a) => a.borrow().iter().map(vector).collect(),
        _ => Err("internal error: expected a real[][]".into()),
    }
}

fn elementwise(op: ElemOp, shape: ElemShape, a: Value, b: Value) -> R {
    let apply = |x: Value, y: Value| -> R {
        match op {
            ElemOp::Add => binary(BinOp::Add, x, y),
            ElemOp::Sub => binary(BinOp::Sub, x, y),
            ElemOp::Mul => binary(BinOp::Mul, x, y),
            ElemOp::Div => binary(BinOp::Div, x, y),
            ElemOp::Eq => Ok(Value::Bool(x == y)),
        }
    };
    let items = |v: &Value| match v {
        Value::Array(a) => Ok(a.borrow().clone()),
        _ => Err("internal error: expected an array".to_string()),
    };
    let out: Vec<Value> = match shape {
        ElemShape::Both => {
            let (x, y) = (items(&a)?, items(&b)?);
            if x.len() != y.len() {
                return Err(format!(
                    "arrays of different lengths ({} and {})",
                    x.len(),
                    y.len()
                ));
            }
            x.into_iter()
                .zip(y)
                .map(|(x, y)| apply(x, y))
                .collect::<Result<_, _>>()?
        }
        ElemShape::ArrayScalar => items(&a)?
            .into_iter()
            .map(|x| apply(x, b.clone()))
            .collect::<Result<_, _>>()?,
        ElemShape::ScalarArray => items(&b)?
            .into_iter()
            .map(|y| apply(a.clone(), y))
            .collect::<Result<_, _>>()?,
    };
    Ok(Value::array(out))
}

fn join(a: Value, b: Value, j: Join, three_d: bool) -> R {
    use Value::*;
    if three_d {
        let left = match a {
            Path3(p) => (*p).clone(),
            Triple(t) => crate::render::Path3::point(t),
            a => return Err(mismatch("path join", &a, &b)),
        };
        match b {
            Cycle => Ok(Path3(Rc::new(left.close(j)))),
            Path3(p) => Ok(Path3(Rc::new(left.concat_join((*p).clone(), j)))),
            Triple(t) => Ok(Path3(Rc::new(
                left.concat_join(crate::render::Path3::point(t), j),
            ))),
            b => Err(mismatch("path join", &Path3(Rc::new(left)), &b)),
        }
    } else {
        let left = match a {
            Path(p) => (*p).clone(),
            Pair(t) => Path2::point(t),
            a => return Err(mismatch("path join", &a, &b)),
        };
        match b {
            Cycle => Ok(Path(Rc::new(left.close(j)))),
            Path(p) => Ok(Path(Rc::new(left.concat_join((*p).clone(), j)))),
            Pair(t) => Ok(Path(Rc::new(left.concat_join(Path2::point(t), j)))),
            b => Err(mismatch("path join", &Path(Rc::new(left)), &b)),
        }
    }
}

pub fn convert(c: Conversion, v: Value) -> R {
    use Value::*;
    Ok(match (c, v) {
        (Conversion::IntToReal, Int(n)) => Real(n as f64),
        (Conversion::RealToDual, Real(x)) => Dual(crate::algebra::Dual::new(x, 0.0)),
        (Conversion::RealToQuat, Real(x)) => Quat(crate::algebra::Quat::new(x, 0.0, 0.0, 0.0)),
        (Conversion::DualToDualQuat, Dual(z)) => DualQuat(crate::algebra::DualQuat::new(
            crate::algebra::Quat::new(z.a, 0.0, 0.0, 0.0),
            crate::algebra::Quat::new(z.b, 0.0, 0.0, 0.0),
        )),
        (Conversion::QuatToDualQuat, Quat(q)) => DualQuat(crate::algebra::DualQuat::new(
            q,
            crate::algebra::Quat::new(0.0, 0.0, 0.0, 0.0),
        )),
        (Conversion::TripleToQuat, Triple(t)) => Quat(crate::algebra::Quat::pure(t)),
        (Conversion::QuatToPoint, Quat(q)) => Triple(quat_to_point(q)),
        (Conversion::PairToPath, Pair(p)) => Path(Rc::new(Path2::point(p))),
        (Conversion::TripleToPath3, Triple(p)) => Path3(Rc::new(crate::render::Path3::point(p))),
        (Conversion::StringToLabel, Str(s)) => Label(Rc::new(crate::render::LabelSpec::text(&s))),
        (Conversion::RealToPosition, Real(t)) => Position(crate::render::Position::time(t)),
        (c, v) => {
            return Err(format!(
                "internal error: conversion {c:?} of a {}",
                kind(&v)
            ))
        }
    })
}

fn dual_component(q: &DualQuat, n: u8) -> Dual {
    let pick = |x: &Quat| match n {
        0 => x.w,
        1 => x.x,
        2 => x.y,
        _ => x.z,
    };
    Dual::new(pick(&q.q), pick(&q.qo))
}

pub fn field(v: Value, f: Field) -> R {
    use Value::*;
    Ok(match (v, f) {
        (Pair(p), Field::X) => Real(p.x),
        (Pair(p), Field::Y) => Real(p.y),
        (Triple(p), Field::X) => Real(p.x),
        (Triple(p), Field::Y) => Real(p.y),
        (Triple(p), Field::Z) => Real(p.z),
        (Dual(z), Field::A) => Real(z.a),
        (Dual(z), Field::B) => Real(z.b),
        (Dual(z), Field::DualParameter) => Real(dual_parameter(z)),
        (Quat(q), Field::W) => Real(q.w),
        (Quat(q), Field::X) => Real(q.x),
        (Quat(q), Field::Y) => Real(q.y),
        (Quat(q), Field::Z) => Real(q.z),
        (DualQuat(q), Field::Q) => Quat(q.q),
        (DualQuat(q), Field::Qo) => Quat(q.qo),
        (DualQuat(q), Field::DualComponent(n)) => Dual(dual_component(&q, n)),
        (Picture(p), Field::KeepAspect) => Bool(p.keep_aspect),
        (v, f) => return Err(format!("internal error: field {f:?} of a {}", kind(&v))),
    })
}

/// The value with one field replaced (`P.x = 1`).
pub fn set_field(v: Value, f: Field, x: Value) -> R {
    use Value::*;
    let r = |x: &Value| {
        x.as_real()
            .ok_or_else(|| "internal error: field value is not a real".to_string())
    };
    Ok(match (v, f) {
        (Pair(mut p), Field::X) => {
            p.x = r(&x)?;
            Pair(p)
        }
        (Pair(mut p), Field::Y) => {
            p.y = r(&x)?;
            Pair(p)
        }
        (Triple(mut p), Field::X) => {
            p.x = r(&x)?;
            Triple(p)
        }
        (Triple(mut p), Field::Y) => {
            p.y = r(&x)?;
            Triple(p)
        }
        (Triple(mut p), Field::Z) => {
            p.z = r(&x)?;
            Triple(p)
        }
        (Dual(mut z), Field::A) => {
            z.a = r(&x)?;
            Dual(z)
        }
        (Picture(mut p), Field::KeepAspect) => {
            p.keep_aspect = x
                .as_bool()
                .ok_or_else(|| "internal error: keepAspect is not a bool".to_string())?;
            Picture(p)
        }
        (Dual(mut z), Field::B) => {
            z.b = r(&x)?;
            Dual(z)
        }
        (Quat(mut q), f @ (Field::W | Field::X | Field::Y | Field::Z)) => {
            let val = r(&x)?;
            match f {
                Field::W => q.w = val,
                Field::X => q.x = val,
                Field::Y => q.y = val,
                _ => q.z = val,
            }
            Quat(q)
        }
        (DualQuat(mut q), Field::Q) => match x {
            Quat(p) => {
                q.q = p;
                DualQuat(q)
            }
            _ => return Err("internal error: .q takes a quat".into()),
        },
        (DualQuat(mut q), Field::Qo) => match x {
            Quat(p) => {
                q.qo = p;
                DualQuat(q)
            }
            _ => return Err("internal error: .qo takes a quat".into()),
        },
        (v, f) => {
            return Err(format!(
                "internal error: cannot set field {f:?} of a {}",
                kind(&v)
            ))
        }
    })
}

pub fn new_array(dims: &[usize], fill: &Value) -> Value {
    match dims.split_first() {
        None => fill.clone(),
        Some((&n, [])) => Value::array(vec![fill.clone(); n]),
        Some((&n, rest)) => Value::array((0..n).map(|_| new_array(rest, fill)).collect()),
    }
}

pub fn make_pair(x: Value, y: Value) -> R {
    match (x.as_real(), y.as_real()) {
        (Some(x), Some(y)) => Ok(Value::Pair(Vec2::new(x, y))),
        _ => Err("internal error: pair of non-reals".into()),
    }
}

pub fn make_triple(x: Value, y: Value, z: Value) -> R {
    match (x.as_real(), y.as_real(), z.as_real()) {
        (Some(x), Some(y), Some(z)) => Ok(Value::Triple(Vec3::new(x, y, z))),
        _ => Err("internal error: triple of non-reals".into()),
    }
}

/// The talk's library's `realEpsilon` (Asymptote's), below which its casts treat a part as 0.
const REAL_EPSILON: f64 = f64::EPSILON;

/// The library's cast of a Quaternion to a triple: the point of a mass point.
pub fn quat_to_point(q: Quat) -> Vec3 {
    let v = q.vector();
    if q.w.abs() < REAL_EPSILON {
        v
    } else {
        // vec(q)/q.w, a triple divided as asy divides one: by the reciprocal.
        let r = 1.0 / q.w;
        Vec3::new(v.x * r, v.y * r, v.z * r)
    }
}

/// The dual number's parameter p = b/a, or inf when |a| ≤ realEpsilon (`Dual.p`).
pub fn dual_parameter(z: Dual) -> f64 {
    if z.a.abs() <= REAL_EPSILON {
        f64::INFINITY
    } else {
        z.b / z.a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::Type;

    #[test]
    fn each_inline_operation_is_binary_s_arm_for_its_type() {
        // Every (type, operator) pair the checker marks inline gives what the general
        // `binary` gives, values and errors alike (a zero divisor), on values that are not
        // symmetric in their parts.
        let samples: [(Type, Vec<Value>); 5] = [
            (
                Type::Dual,
                vec![
                    Value::Dual(Dual::new(1.5, -2.0)),
                    Value::Dual(Dual::new(-0.25, 3.0)),
                    Value::Dual(Dual::new(0.0, 1.0)),
                ],
            ),
            (
                Type::Quat,
                vec![
                    Value::Quat(Quat::new(1.0, 2.0, -3.0, 0.5)),
                    Value::Quat(Quat::new(-0.5, 0.25, 4.0, 1.0)),
                    Value::Quat(Quat::new(0.0, 0.0, 0.0, 0.0)),
                ],
            ),
            (
                Type::DualQuat,
                vec![
                    Value::DualQuat(DualQuat::new(
                        Quat::new(0.5, 0.5, -0.5, 0.5),
                        Quat::new(0.0, 1.0, 2.0, 3.0),
                    )),
                    Value::DualQuat(DualQuat::new(
                        Quat::new(1.0, 0.0, 2.0, 0.0),
                        Quat::new(-1.0, 0.5, 0.0, 0.25),
                    )),
                    Value::DualQuat(DualQuat::new(
                        Quat::new(0.0, 0.0, 0.0, 0.0),
                        Quat::new(1.0, 0.0, 0.0, 0.0),
                    )),
                ],
            ),
            (
                Type::Pair,
                vec![
                    Value::Pair(Vec2::new(1.0, -2.0)),
                    Value::Pair(Vec2::new(0.5, 3.0)),
                ],
            ),
            (
                Type::Triple,
                vec![
                    Value::Triple(Vec3::new(1.0, -2.0, 4.0)),
                    Value::Triple(Vec3::new(0.5, 3.0, -1.0)),
                ],
            ),
        ];
        let ops = [
            BinOp::Add,
            BinOp::Sub,
            BinOp::Mul,
            BinOp::Div,
            BinOp::Lt,
            BinOp::Pow,
        ];
        let mut checked = 0;
        for (ty, values) in &samples {
            for op in ops {
                let Some(k) = Inline::of(op, ty) else {
                    continue;
                };
                for a in values {
                    for b in values {
                        let general = binary(op, a.clone(), b.clone());
                        let picked = inline_binary(k, op)(a.clone(), b.clone());
                        assert_eq!(picked, general, "{ty} {op:?} on {a:?} and {b:?}");
                        checked += 1;
                    }
                }
            }
        }
        // 3 types × 4 operators × 9 pairs, 2 types × 2 operators × 4 pairs.
        assert_eq!(checked, 3 * 4 * 9 + 2 * 2 * 4);
        // Zero divisors fail, as `binary` fails.
        assert!(inline_binary(Inline::Dual, BinOp::Div)(
            Value::Dual(Dual::new(1.0, 0.0)),
            Value::Dual(Dual::new(0.0, 1.0))
        )
        .is_err());
        // A value of another type is an internal error, not a wrong answer.
        assert!(inline_binary(Inline::Pair, BinOp::Add)(Value::Int(1), Value::Int(2)).is_err());
    }
}
