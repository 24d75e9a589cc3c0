//! Runtime values. Numbers and algebra values are stored inline (no allocation per arithmetic
//! operation); strings, arrays, functions and drawing objects are shared behind `Rc`.

use crate::algebra::{Dual, DualQuat, Quat, Vec2, Vec3};
use crate::render::graph::{ScaleKind, TickModifier, TicksSpec};
use crate::render::graph_legend::{FillType, LegendFrame, MarkerSpec};
use crate::render::Join;
use crate::render::{
    ArrowSpec, AxisPlacement, LabelSpec, Path2, Path3, Pen, PictureFlags, Position, Projection,
    Surface, Ticks3, Transform3,
};
use std::cell::RefCell;
use std::fmt::{self, Write as _};
use std::rc::Rc;

mod function;
mod instance;
pub use function::{Cell, Closure, UserCode};
pub use instance::Instance;

/// A shared, mutable array (arrays have reference semantics, as in Asymptote).
pub type Array = Rc<RefCell<Vec<Value>>>;

#[derive(Clone, Debug, Default)]
pub enum Value {
    #[default]
    Void,
    Bool(bool),
    Int(i64),
    Real(f64),
    Pair(Vec2),
    Triple(Vec3),
    Dual(Dual),
    Quat(Quat),
    DualQuat(DualQuat),
    Str(Rc<str>),
    Array(Array),
    Function(Rc<Closure>),
    Pen(Rc<Pen>),
    Path(Rc<Path2>),
    Path3(Rc<Path3>),
    Surface(Rc<Surface>),
    Projection(Rc<Projection>),
    /// `true` for a shading light (`currentlight`), `false` for `nolight`.
    Light(bool),
    Arrow(ArrowSpec),
    Cycle,
    Label(Rc<LabelSpec>),
    Position(Position),
    Picture(PictureFlags),
    Transform3(Rc<Transform3>),
    Axis(AxisPlacement),
    Ticks3(Ticks3),
    /// graph's 2-D ticks.
    Ticks(Rc<TicksSpec>),
    TickModifier(TickModifier),
    /// graph's `interpolate`: `operator --` (straight) or `operator ..` (smooth).
    Interpolate(Join),
    ScaleT(ScaleKind),
    Marker(Rc<MarkerSpec>),
    FillType(FillType),
    /// `legend()`'s frame.
    Frame(Rc<LegendFrame>),
    /// Shared and mutable: `a.add()` adds a frame to every name of it, as in Asymptote.
    Animation(Rc<RefCell<crate::render::Animation>>),
    /// An instance of a user-defined struct, shared (reference semantics, as in Asymptote).
    Struct(Rc<Instance>),
    /// `null`: a struct variable that refers to no instance.
    Null,
    /// A variable shared with closures; only ever inside a frame slot, never a result.
    #[doc(hidden)]
    Cell(Rc<RefCell<Value>>),
}

impl Value {
    pub fn array(items: Vec<Value>) -> Value {
        Value::Array(Rc::new(RefCell::new(items)))
    }
    pub fn string(s: impl Into<Rc<str>>) -> Value {
        Value::Str(s.into())
    }
    /// The number as a real: a `real`, or an `int` widened as DQ widens it.
    ///
    /// ```
    /// use dq::Value;
    /// assert_eq!(Value::Real(2.5).as_real(), Some(2.5));
    /// assert_eq!(Value::Int(3).as_real(), Some(3.0));
    /// assert_eq!(Value::Bool(true).as_real(), None);
    /// ```
    pub fn as_real(&self) -> Option<f64> {
        match *self {
            Value::Real(x) => Some(x),
            Value::Int(n) => Some(n as f64),
            _ => None,
        }
    }
}

/// Typed accessors for hosts: each returns `Some` only for a value of that type (no
/// widening, except [`Value::as_real`], which also accepts an `int`).
///
/// ```
/// use dq::Value;
/// use dq::algebra::Dual;
/// let v = Value::Dual(Dual { a: 1.0, b: 2.0 });
/// assert_eq!(v.as_dual(), Some(Dual { a: 1.0, b: 2.0 }));
/// assert_eq!(v.as_quat(), None);
/// let a = Value::array(vec![Value::Int(1), Value::Int(2)]);
/// let ints: Vec<i64> = a.as_array().unwrap().iter().filter_map(Value::as_int).collect();
/// assert_eq!(ints, [1, 2]);
/// ```
impl Value {
    /// Whether this is `void` (what a `void` function or a statement yields).
    pub fn is_void(&self) -> bool {
        matches!(self, Value::Void)
    }
    pub fn as_bool(&self) -> Option<bool> {
        match *self {
            Value::Bool(b) => Some(b),
            _ => None,
        }
    }
    pub fn as_int(&self) -> Option<i64> {
        match *self {
            Value::Int(n) => Some(n),
            _ => None,
        }
    }
    pub fn as_pair(&self) -> Option<Vec2> {
        match *self {
            Value::Pair(p) => Some(p),
            _ => None,
        }
    }
    pub fn as_triple(&self) -> Option<Vec3> {
        match *self {
            Value::Triple(p) => Some(p),
            _ => None,
        }
    }
    pub fn as_dual(&self) -> Option<Dual> {
        match *self {
            Value::Dual(d) => Some(d),
            _ => None,
        }
    }
    pub fn as_quat(&self) -> Option<Quat> {
        match *self {
            Value::Quat(q) => Some(q),
            _ => None,
        }
    }
    pub fn as_dualquat(&self) -> Option<DualQuat> {
        match *self {
            Value::DualQuat(q) => Some(q),
            _ => None,
        }
    }
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::Str(s) => Some(s),
            _ => None,
        }
    }
    /// A copy of an array's elements (arrays are shared; see [`Value::as_shared_array`]).
    pub fn as_array(&self) -> Option<Vec<Value>> {
        match self {
            Value::Array(a) => Some(a.borrow().clone()),
            _ => None,
        }
    }
    /// The array itself: changes through it are seen by the script.
    pub fn as_shared_array(&self) -> Option<&Array> {
        match self {
            Value::Array(a) => Some(a),
            _ => None,
        }
    }
    pub fn as_function(&self) -> Option<&Rc<Closure>> {
        match self {
            Value::Function(f) => Some(f),
            _ => None,
        }
    }
    pub fn as_pen(&self) -> Option<&Pen> {
        match self {
            Value::Pen(p) => Some(p),
            _ => None,
        }
    }
    pub fn as_path(&self) -> Option<&Path2> {
        match self {
            Value::Path(p) => Some(p),
            _ => None,
        }
    }
    pub fn as_path3(&self) -> Option<&Path3> {
        match self {
            Value::Path3(p) => Some(p),
            _ => None,
        }
    }
    pub fn as_surface(&self) -> Option<&Surface> {
        match self {
            Value::Surface(s) => Some(s),
            _ => None,
        }
    }
    pub fn as_projection(&self) -> Option<&Projection> {
        match self {
            Value::Projection(p) => Some(p),
            _ => None,
        }
    }
}

macro_rules! value_from {
    ($($t:ty => $v:ident),* $(,)?) => {
        $(impl From<$t> for Value {
            fn from(x: $t) -> Value {
                Value::$v(x)
            }
        })*
    };
}

value_from!(bool => Bool, i64 => Int, f64 => Real, Vec2 => Pair, Vec3 => Triple, Dual => Dual,
    Quat => Quat, DualQuat => DualQuat);

impl From<&str> for Value {
    fn from(s: &str) -> Value {
        Value::string(s)
    }
}

impl From<String> for Value {
    fn from(s: String) -> Value {
        Value::string(s)
    }
}

impl From<i32> for Value {
    fn from(n: i32) -> Value {
        Value::Int(n.into())
    }
}

impl<T: Into<Value>> From<Vec<T>> for Value {
    /// A fresh array.
    fn from(items: Vec<T>) -> Value {
        Value::array(items.into_iter().map(Into::into).collect())
    }
}

impl PartialEq for Value {
    /// Exact, component-wise equality; arrays compare by contents, functions by identity.
    fn eq(&self, other: &Value) -> bool {
        use Value::*;
        match (self, other) {
            (Void, Void) | (Cycle, Cycle) => true,
            (Bool(a), Bool(b)) => a == b,
            (Int(a), Int(b)) => a == b,
            (Real(a), Real(b)) => a == b,
            (Pair(a), Pair(b)) => a == b,
            (Triple(a), Triple(b)) => a == b,
            (Dual(a), Dual(b)) => a == b,
            (Quat(a), Quat(b)) => a == b,
            (DualQuat(a), DualQuat(b)) => a == b,
            (Str(a), Str(b)) => a == b,
            (Array(a), Array(b)) => Rc::ptr_eq(a, b) || *a.borrow() == *b.borrow(),
            (Function(a), Function(b)) => Rc::ptr_eq(a, b),
            (Pen(a), Pen(b)) => a == b,
            (Path(a), Path(b)) => a == b,
            (Path3(a), Path3(b)) => a == b,
            (Surface(a), Surface(b)) => a == b,
            (Projection(a), Projection(b)) => a == b,
            (Light(a), Light(b)) => a == b,
            (Arrow(a), Arrow(b)) => a == b,
            (Label(a), Label(b)) => a == b,
            (Position(a), Position(b)) => a == b,
            (Picture(a), Picture(b)) => a == b,
            (Transform3(a), Transform3(b)) => a == b,
            (Axis(a), Axis(b)) => a == b,
            (Ticks3(a), Ticks3(b)) => a == b,
            (Ticks(a), Ticks(b)) => a == b,
            (TickModifier(a), TickModifier(b)) => a == b,
            (Interpolate(a), Interpolate(b)) => a == b,
            (ScaleT(a), ScaleT(b)) => a == b,
            (Marker(a), Marker(b)) => a == b,
            (FillType(a), FillType(b)) => a == b,
            (Frame(a), Frame(b)) => a == b,
            (Cell(a), Cell(b)) => Rc::ptr_eq(a, b),
            (Struct(a), Struct(b)) => Rc::ptr_eq(a, b),
            (Null, Null) => true,
            _ => false,
        }
    }
}

/// Formats a real as `write` does (the algebra's one number formatter, see
/// [`crate::algebra::format`]).
pub fn format_real(x: f64, out: &mut String) {
    let _ = crate::algebra::format::write_real(out, x);
}

impl Value {
    /// Appends the value as [`Value::format_into`] does, but stops once `out` is longer than
    /// `cap` bytes and says so (`false`): a huge array is not formatted whole to find out that
    /// it is too long to print.
    /// The value with every real in it (a number, a part of a pair, triple, dual, quat or
    /// dualquat, an element of an array) rounded to `digits` decimal places: what `write`
    /// prints after `digits(n)` or with `digits=n`. Other values are as they are.
    pub fn rounded(&self, digits: u32) -> Value {
        use crate::algebra::format::round_to_decimals;
        let r = |x: f64| round_to_decimals(x, digits);
        let q = |q: Quat| Quat::new(r(q.w), r(q.x), r(q.y), r(q.z));
        match self {
            Value::Real(x) => Value::Real(r(*x)),
            Value::Pair(p) => Value::Pair(Vec2::new(r(p.x), r(p.y))),
            Value::Triple(p) => Value::Triple(Vec3::new(r(p.x), r(p.y), r(p.z))),
            Value::Dual(d) => Value::Dual(Dual::new(r(d.a), r(d.b))),
            Value::Quat(x) => Value::Quat(q(*x)),
            Value::DualQuat(d) => Value::DualQuat(DualQuat::new(q(d.q), q(d.qo))),
            Value::Array(a) => Value::array(a.borrow().iter().map(|v| v.rounded(digits)).collect()),
            Value::Cell(c) => c.borrow().rounded(digits),
            other => other.clone(),
        }
    }

    pub fn format_bounded(&self, out: &mut String, cap: usize) -> bool {
        match self {
            Value::Array(a) => {
                out.push('{');
                for (i, v) in a.borrow().iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    if !v.format_bounded(out, cap) {
                        return false;
                    }
                }
                out.push('}');
            }
            Value::Str(s) if out.len().saturating_add(s.len()) > cap => return false,
            Value::Cell(c) => return c.borrow().format_bounded(out, cap),
            v => v.format_into(out),
        }
        out.len() <= cap
    }

    /// Appends the value as `write` prints it.
    pub fn format_into(&self, out: &mut String) {
        match self {
            Value::Void => out.push_str("void"),
            Value::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
            Value::Int(n) => {
                let _ = write!(out, "{n}");
            }
            Value::Real(x) => format_real(*x, out),
            // The algebra types print through their Display, the one formatter.
            Value::Pair(p) => {
                let _ = write!(out, "{p}");
            }
            Value::Triple(p) => {
                let _ = write!(out, "{p}");
            }
            Value::Dual(d) => {
                let _ = write!(out, "{d}");
            }
            Value::Quat(q) => {
                let _ = write!(out, "{q}");
            }
            Value::DualQuat(dq) => {
                let _ = write!(out, "{dq}");
            }
            Value::Str(s) => out.push_str(s),
            Value::Array(a) => {
                out.push('{');
                for (i, v) in a.borrow().iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    v.format_into(out);
                }
                out.push('}');
            }
            Value::Function(c) => {
                let _ = write!(out, "<function {}>", c.name());
            }
            Value::Pen(_) => out.push_str("<pen>"),
            Value::Path(p) => {
                let _ = write!(out, "<path of {} nodes>", p.nodes.len());
            }
            Value::Path3(p) => {
                let _ = write!(out, "<path3 of {} nodes>", p.nodes.len());
            }
            Value::Surface(s) => {
                let _ = write!(out, "<surface {}x{}>", s.nu, s.nv);
            }
            Value::Projection(_) => out.push_str("<projection>"),
            Value::Light(on) => out.push_str(if *on { "currentlight" } else { "nolight" }),
            Value::Arrow(_) => out.push_str("<arrowbar>"),
            Value::Cycle => out.push_str("cycle"),
            Value::Label(l) => {
                let _ = write!(out, "<Label \"{}\">", l.text);
            }
            Value::Position(p) => {
                let _ = write!(out, "{p}");
            }
            Value::Picture(_) => out.push_str("<picture>"),
            Value::Transform3(t) => {
                // As Asymptote writes a transform3: its rows (the last one 0 0 0 1).
                out.push('{');
                for row in t.rows() {
                    out.push('{');
                    for (i, x) in row.iter().enumerate() {
                        if i > 0 {
                            out.push(',');
                        }
                        format_real(*x, out);
                    }
                    out.push_str("},");
                }
                out.push_str("{0,0,0,1}}");
            }
            Value::Axis(a) => {
                let _ = write!(out, "{a}");
            }
            Value::Ticks3(t) => {
                let _ = write!(out, "{t}");
            }
            Value::Ticks(_) => out.push_str("<ticks>"),
            Value::TickModifier(t) => {
                let _ = write!(out, "{t}");
            }
            Value::Interpolate(j) => out.push_str(match j {
                Join::Straight => "operator --",
                Join::Smooth => "operator ..",
            }),
            Value::ScaleT(s) => {
                let _ = write!(out, "{s}");
            }
            Value::Marker(_) => out.push_str("<marker>"),
            Value::FillType(t) => {
                let _ = write!(out, "{t}");
            }
            Value::Frame(f) => {
                let _ = write!(out, "<frame of a legend of {} entries>", f.entries.len());
            }
            Value::Animation(a) => {
                let _ = write!(out, "<animation of {} frames>", a.borrow().len());
            }
            Value::Struct(inst) => {
                let _ = write!(out, "<{}>", inst.ty.name);
            }
            Value::Null => out.push_str("null"),
            Value::Cell(c) => c.borrow().format_into(out),
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut s = String::new();
        self.format_into(&mut s);
        f.write_str(&s)
    }
}

/// The DQ type of a value, as [`Interpreter::set_global_value`] infers it: `None` for `void`,
/// functions, struct instances and `null`, and arrays that are empty or whose elements differ in type.
///
/// ```
/// use dq::{interpreter::value_type, Type, Value};
/// assert_eq!(value_type(&Value::Real(1.0)), Some(Type::Real));
/// assert_eq!(value_type(&vec![1i64].into()).unwrap().to_string(), "int[]");
/// assert_eq!(value_type(&Value::array(vec![])), None);
/// ```
pub fn value_type(value: &Value) -> Option<crate::types::Type> {
    Some(match value {
        Value::Void | Value::Function(_) => return None,
        Value::Bool(_) => crate::types::Type::Bool,
        Value::Int(_) => crate::types::Type::Int,
        Value::Real(_) => crate::types::Type::Real,
        Value::Pair(_) => crate::types::Type::Pair,
        Value::Triple(_) => crate::types::Type::Triple,
        Value::Dual(_) => crate::types::Type::Dual,
        Value::Quat(_) => crate::types::Type::Quat,
        Value::DualQuat(_) => crate::types::Type::DualQuat,
        Value::Str(_) => crate::types::Type::String,
        Value::Pen(_) => crate::types::Type::Pen,
        Value::Path(_) => crate::types::Type::Path,
        Value::Path3(_) => crate::types::Type::Path3,
        Value::Surface(_) => crate::types::Type::Surface,
        Value::Projection(_) => crate::types::Type::Projection,
        Value::Light(_) => crate::types::Type::Light,
        Value::Arrow(_) => crate::types::Type::Arrow,
        Value::Cycle => crate::types::Type::Cycle,
        Value::Label(_) => crate::types::Type::Label,
        Value::Position(_) => crate::types::Type::Position,
        Value::Picture(_) => crate::types::Type::Picture,
        Value::Transform3(_) => crate::types::Type::Transform3,
        Value::Axis(_) => crate::types::Type::AxisPlacement,
        Value::Ticks3(_) => crate::types::Type::Ticks3,
        Value::Ticks(_) => crate::types::Type::Ticks,
        Value::TickModifier(_) => crate::types::Type::TickModifier,
        Value::Interpolate(_) => crate::types::Type::Interpolate,
        Value::ScaleT(_) => crate::types::Type::ScaleT,
        Value::Marker(_) => crate::types::Type::Marker,
        Value::FillType(_) => crate::types::Type::FillType,
        Value::Frame(_) => crate::types::Type::Frame,
        Value::Animation(_) => crate::types::Type::Animation,
        Value::Array(a) => {
            let items = a.borrow();
            let first = value_type(items.first()?)?;
            for v in items.iter().skip(1) {
                if value_type(v)? != first {
                    return None;
                }
            }
            crate::types::Type::Array(Rc::new(first))
        }
        // A struct is a type of the script that declared it: a host cannot declare one.
        Value::Struct(_) | Value::Null => return None,
        Value::Cell(c) => return value_type(&c.borrow()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn real(x: f64) -> String {
        let mut s = String::new();
        format_real(x, &mut s);
        s
    }

    #[test]
    fn reals_print_as_the_spec_says() {
        assert_eq!(real(2.0), "2");
        assert_eq!(real(0.1), "0.1");
        assert_eq!(real(-0.5), "-0.5");
        assert_eq!(real(1e-20), "1e-20");
        assert_eq!(real(1.5e16), "1.5e+16");
        assert_eq!(real(1e-5), "0.00001");
        assert_eq!(real(9.999e15), "9999000000000000");
        assert_eq!(real(1.0 / 3.0), "0.3333333333333333");
        assert_eq!(real(-0.0), "0");
        assert_eq!(real(f64::INFINITY), "inf");
    }

    #[test]
    fn algebra_values_print_every_term() {
        assert_eq!(Value::Dual(Dual { a: 1.0, b: -2.0 }).to_string(), "1-2ε");
        // the same formatter as the algebra's messages: NaN terms keep their sign
        let nan = Dual::new(1.0, f64::NAN);
        assert_eq!(Value::Dual(nan).to_string(), "1+nanε");
        assert_eq!(Value::Dual(nan).to_string(), nan.to_string());
        assert_eq!(
            Value::Dual(Dual::new(-f64::NAN, -f64::NAN)).to_string(),
            "-nan-nanε"
        );
        let q = Quat {
            w: 1.0,
            x: 2.0,
            y: 3.0,
            z: -4.0,
        };
        assert_eq!(Value::Quat(q).to_string(), "1+2i+3j-4k");
        let dq = DualQuat {
            q: Quat {
                w: 1.0,
                x: 0.0,
                y: 0.0,
                z: 0.0,
            },
            qo: Quat {
                w: 0.0,
                x: 1.0,
                y: 2.0,
                z: 3.0,
            },
        };
        assert_eq!(
            Value::DualQuat(dq).to_string(),
            "(1+0i+0j+0k)+(0+1i+2j+3k)ε"
        );
        assert_eq!(
            Value::array(vec![Value::Int(1), Value::Real(2.5)]).to_string(),
            "{1,2.5}"
        );
        assert_eq!(
            Value::Triple(Vec3::new(1.0, 2.0, 3.0)).to_string(),
            "(1,2,3)"
        );
    }
}
