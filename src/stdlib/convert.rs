//! Typed access to built-in arguments and results. The checker guarantees the types, so a
//! mismatch here is an internal error, reported rather than panicking.

use crate::algebra::{AlgebraError, Dual, DualQuat, Quat, Vec2, Vec3};
use crate::runtime::RtError;
use crate::value::{Array, Value};
use std::rc::Rc;

pub trait FromValue: Sized {
    fn from_value(v: &Value) -> Result<Self, RtError>;
}

pub(super) fn wrong(expected: &str) -> RtError {
    RtError::new(format!("internal error: a built-in expected {expected}"))
}

/// `impl FromValue` for a type a built-in takes: the value patterns it comes from.
macro_rules! from_value {
    ($t:ty, $name:literal, $($pat:pat => $e:expr),+) => {
        impl $crate::stdlib::convert::FromValue for $t {
            fn from_value(
                v: &$crate::value::Value,
            ) -> Result<Self, $crate::runtime::RtError> {
                #[allow(unused_imports)]
                use $crate::value::Value;
                match v {
                    $($pat => Ok($e),)+
                    _ => Err($crate::stdlib::convert::wrong($name)),
                }
            }
        }
    };
}
pub(super) use from_value;

from_value!(f64, "a real", Value::Real(x) => *x, Value::Int(n) => *n as f64);
from_value!(i64, "an int", Value::Int(n) => *n);
from_value!(bool, "a bool", Value::Bool(b) => *b);
from_value!(Vec2, "a pair", Value::Pair(p) => *p);
from_value!(Vec3, "a triple", Value::Triple(p) => *p);
from_value!(Dual, "a dual", Value::Dual(z) => *z, Value::Real(x) => Dual::new(*x, 0.0));
from_value!(Quat, "a quat", Value::Quat(q) => *q);
from_value!(DualQuat, "a dualquat", Value::DualQuat(q) => *q);
from_value!(Rc<str>, "a string", Value::Str(s) => s.clone());
from_value!(Array, "an array", Value::Array(a) => a.clone());
impl FromValue for Value {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        Ok(v.clone())
    }
}

impl FromValue for Vec<f64> {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        let a = Array::from_value(v)?;
        let items = a.borrow();
        items.iter().map(f64::from_value).collect()
    }
}

impl FromValue for Vec<Vec<f64>> {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        let a = Array::from_value(v)?;
        let items = a.borrow();
        items.iter().map(Vec::<f64>::from_value).collect()
    }
}

pub trait IntoValue {
    fn into_value(self) -> Value;
}

macro_rules! into_value {
    ($t:ty, $v:ident => $e:expr) => {
        impl IntoValue for $t {
            fn into_value(self) -> Value {
                let $v = self;
                $e
            }
        }
    };
}

into_value!(Value, v => v);
into_value!((), _v => Value::Void);
into_value!(f64, x => Value::Real(x));
into_value!(i64, n => Value::Int(n));
into_value!(bool, b => Value::Bool(b));
into_value!(Vec2, p => Value::Pair(p));
into_value!(Vec3, p => Value::Triple(p));
into_value!(Dual, z => Value::Dual(z));
into_value!(Quat, q => Value::Quat(q));
into_value!(DualQuat, q => Value::DualQuat(q));
into_value!(String, s => Value::string(s));
into_value!(Vec<f64>, v => Value::array(v.into_iter().map(Value::Real).collect()));
into_value!(Vec<Vec<f64>>, m => Value::array(m.into_iter().map(IntoValue::into_value).collect()));

/// What a built-in's body may return: a value, or a result with any error type that names
/// the problem.
pub trait IntoResult {
    fn into_result(self) -> Result<Value, RtError>;
}

impl<T: IntoValue> IntoResult for T {
    fn into_result(self) -> Result<Value, RtError> {
        Ok(self.into_value())
    }
}

impl<T: IntoValue> IntoResult for Result<T, AlgebraError> {
    fn into_result(self) -> Result<Value, RtError> {
        self.map(IntoValue::into_value).map_err(RtError::from)
    }
}

impl<T: IntoValue> IntoResult for Result<T, String> {
    fn into_result(self) -> Result<Value, RtError> {
        self.map(IntoValue::into_value).map_err(RtError::new)
    }
}

impl<T: IntoValue> IntoResult for Result<T, RtError> {
    fn into_result(self) -> Result<Value, RtError> {
        self.map(IntoValue::into_value)
    }
}

pub fn matrix3(m: &[Vec<f64>], what: &str) -> Result<[[f64; 3]; 3], RtError> {
    let mut out = [[0.0; 3]; 3];
    if m.len() != 3 || m.iter().any(|r| r.len() != 3) {
        return Err(RtError::new(format!(
            "{what} needs a 3×3 matrix, found {}",
            shape(m)
        )));
    }
    for (i, row) in m.iter().enumerate() {
        out[i].copy_from_slice(row);
    }
    Ok(out)
}

pub fn matrix4(m: &[Vec<f64>], what: &str) -> Result<[[f64; 4]; 4], RtError> {
    let mut out = [[0.0; 4]; 4];
    if m.len() != 4 || m.iter().any(|r| r.len() != 4) {
        return Err(RtError::new(format!(
            "{what} needs a 4×4 matrix, found {}",
            shape(m)
        )));
    }
    for (i, row) in m.iter().enumerate() {
        out[i].copy_from_slice(row);
    }
    Ok(out)
}

fn shape(m: &[Vec<f64>]) -> String {
    format!("{}×{}", m.len(), m.first().map_or(0, Vec::len))
}

pub fn from_matrix<const N: usize>(m: [[f64; N]; N]) -> Vec<Vec<f64>> {
    m.iter().map(|r| r.to_vec()).collect()
}
