//! Operands read in place and the fused arithmetic on them: `n - 1`, `i < n` or `M * P` is
//! one closure, generic over where each operand comes from (a constant, a local or global
//! slot, or a child closure), so that the common shapes inline their reads.

use super::{not_a, BoolFn, Compiled, DqFn, IntFn, RealFn};
use crate::algebra::DualQuat;
use crate::check::ir::BinOp;
use crate::eval::{Machine, RtError};
use crate::ops::{int_arith, real_arith};
use crate::syntax::ast::Span;
use crate::value::Value;

/// A type the compiled code computes on plain, outside a [`Value`].
pub(in crate::eval) trait Plain: Copy + 'static {
    /// The type's name with its article, for internal errors.
    const NAME: &'static str;
    fn from_value(v: &Value) -> Option<Self>;
    fn into_value(self) -> Value;
    /// Writes `x` into a slot: in place if the slot holds this type (nothing to drop).
    fn write(slot: &mut Value, x: Self);
}

/// `Plain` for a type held in one variant of `Value`.
macro_rules! plain {
    ($t:ty, $variant:ident, $name:literal) => {
        impl Plain for $t {
            const NAME: &'static str = $name;
            #[inline(always)]
            fn from_value(v: &Value) -> Option<$t> {
                match v {
                    Value::$variant(x) => Some(*x),
                    _ => None,
                }
            }
            #[inline(always)]
            fn into_value(self) -> Value {
                Value::$variant(self)
            }
            #[inline(always)]
            fn write(slot: &mut Value, x: Self) {
                match slot {
                    Value::$variant(old) => *old = x,
                    // A fresh frame's slot: `Void` owns nothing, so it is overwritten
                    // without the general drop's call.
                    Value::Void => std::mem::forget(std::mem::replace(slot, Value::$variant(x))),
                    _ => *slot = Value::$variant(x),
                }
            }
        }
    };
}

plain!(i64, Int, "an int");
plain!(f64, Real, "a real");
plain!(DualQuat, DualQuat, "a dualquat");
plain!(bool, Bool, "a bool");

/// Where an operand of a fused operation comes from.
pub(super) enum Operand<T> {
    Const(T),
    /// A slot of the running call's frame.
    Local(u32, Span),
    /// A slot of the global frame (a top-level loop's variables).
    Global(u32, Span),
    Node(Compiled<T>),
}

/// An operand read (see [`Operand`]).
pub(super) trait Src<T>: 'static {
    fn get(&self, m: &mut Machine) -> Result<T, RtError>;
}

pub(super) struct K<T>(pub(super) T);
pub(super) struct L(pub(super) u32, pub(super) Span);
pub(super) struct G(pub(super) u32, pub(super) Span);
pub(super) struct N<T>(pub(super) Compiled<T>);

impl<T: Plain> Src<T> for K<T> {
    #[inline(always)]
    fn get(&self, _: &mut Machine) -> Result<T, RtError> {
        Ok(self.0)
    }
}

impl<T: Plain> Src<T> for L {
    #[inline(always)]
    fn get(&self, m: &mut Machine) -> Result<T, RtError> {
        match m
            .frames
            .stack
            .get(m.frames.base + self.0 as usize)
            .and_then(T::from_value)
        {
            Some(x) => Ok(x),
            None => Err(not_a(T::NAME, self.1)),
        }
    }
}

impl<T: Plain> Src<T> for G {
    #[inline(always)]
    fn get(&self, m: &mut Machine) -> Result<T, RtError> {
        match m.globals.get(self.0 as usize).and_then(T::from_value) {
            Some(x) => Ok(x),
            None => Err(not_a(T::NAME, self.1)),
        }
    }
}

impl<T: Plain> Src<T> for N<T> {
    #[inline(always)]
    fn get(&self, m: &mut Machine) -> Result<T, RtError> {
        (self.0)(m)
    }
}

/// Calls `$make(a, b, extra…)` with `a` and `b` as the [`Src`] of their kinds: one
/// monomorphic closure per pair of operand kinds.
macro_rules! fuse2 {
    ($a:expr, $b:expr, $make:ident ( $($extra:expr),* )) => {{
        use $crate::eval::compile::census::made;
        use $crate::eval::compile::operand::{Operand as O, K, L, G, N};
        match ($a, $b) {
            (O::Const(x), O::Const(y)) => {
                made!(concat!(stringify!($make), " ", "Const", " ", "Const"));
                $make(K(x), K(y), $($extra),*)
            }
            (O::Const(x), O::Local(s, at)) => {
                made!(concat!(stringify!($make), " ", "Const", " ", "Local"));
                $make(K(x), L(s, at), $($extra),*)
            }
            (O::Const(x), O::Global(s, at)) => {
                made!(concat!(stringify!($make), " ", "Const", " ", "Global"));
                $make(K(x), G(s, at), $($extra),*)
            }
            (O::Const(x), O::Node(f)) => {
                made!(concat!(stringify!($make), " ", "Const", " ", "Node"));
                $make(K(x), N(f), $($extra),*)
            }
            (O::Local(s, at), O::Const(y)) => {
                made!(concat!(stringify!($make), " ", "Local", " ", "Const"));
                $make(L(s, at), K(y), $($extra),*)
            }
            (O::Local(s, at), O::Local(t, bt)) => {
                made!(concat!(stringify!($make), " ", "Local", " ", "Local"));
                $make(L(s, at), L(t, bt), $($extra),*)
            }
            (O::Local(s, at), O::Global(t, bt)) => {
                made!(concat!(stringify!($make), " ", "Local", " ", "Global"));
                $make(L(s, at), G(t, bt), $($extra),*)
            }
            (O::Local(s, at), O::Node(f)) => {
                made!(concat!(stringify!($make), " ", "Local", " ", "Node"));
                $make(L(s, at), N(f), $($extra),*)
            }
            (O::Global(s, at), O::Const(y)) => {
                made!(concat!(stringify!($make), " ", "Global", " ", "Const"));
                $make(G(s, at), K(y), $($extra),*)
            }
            (O::Global(s, at), O::Local(t, bt)) => {
                made!(concat!(stringify!($make), " ", "Global", " ", "Local"));
                $make(G(s, at), L(t, bt), $($extra),*)
            }
            (O::Global(s, at), O::Global(t, bt)) => {
                made!(concat!(stringify!($make), " ", "Global", " ", "Global"));
                $make(G(s, at), G(t, bt), $($extra),*)
            }
            (O::Global(s, at), O::Node(f)) => {
                made!(concat!(stringify!($make), " ", "Global", " ", "Node"));
                $make(G(s, at), N(f), $($extra),*)
            }
            (O::Node(f), O::Const(y)) => {
                made!(concat!(stringify!($make), " ", "Node", " ", "Const"));
                $make(N(f), K(y), $($extra),*)
            }
            (O::Node(f), O::Local(t, bt)) => {
                made!(concat!(stringify!($make), " ", "Node", " ", "Local"));
                $make(N(f), L(t, bt), $($extra),*)
            }
            (O::Node(f), O::Global(t, bt)) => {
                made!(concat!(stringify!($make), " ", "Node", " ", "Global"));
                $make(N(f), G(t, bt), $($extra),*)
            }
            (O::Node(f), O::Node(g)) => {
                made!(concat!(stringify!($make), " ", "Node", " ", "Node"));
                $make(N(f), N(g), $($extra),*)
            }
        }
    }};
}
pub(super) use fuse2;

/// An int operator's overflow (and the rarer operators): the message of [`int_arith`].
#[cold]
#[inline(never)]
fn int_slow(op: BinOp, x: i64, y: i64, span: Span) -> Result<i64, RtError> {
    int_arith(op, x, y).map_err(|m| RtError::new(m).at(span))
}

/// An int operator on two int operands.
pub(super) fn int_op<A: Src<i64>, B: Src<i64>>(a: A, b: B, op: BinOp, span: Span) -> IntFn {
    macro_rules! checked {
        ($method:ident) => {
            Box::new(move |m| {
                let x = a.get(m)?;
                let y = b.get(m)?;
                match x.$method(y) {
                    Some(n) => Ok(n),
                    None => int_slow(op, x, y, span),
                }
            })
        };
    }
    match op {
        BinOp::Add => checked!(checked_add),
        BinOp::Sub => checked!(checked_sub),
        BinOp::Mul => checked!(checked_mul),
        // By a positive divisor, the floored quotient and remainder are the Euclidean ones;
        // any other divisor (zero, negative) takes the general path and its messages.
        BinOp::Mod => Box::new(move |m| {
            let x = a.get(m)?;
            let y = b.get(m)?;
            if y > 0 {
                Ok(x.rem_euclid(y))
            } else {
                int_slow(op, x, y, span)
            }
        }),
        BinOp::IntDiv => Box::new(move |m| {
            let x = a.get(m)?;
            let y = b.get(m)?;
            if y > 0 {
                Ok(x.div_euclid(y))
            } else {
                int_slow(op, x, y, span)
            }
        }),
        _ => Box::new(move |m| {
            let x = a.get(m)?;
            let y = b.get(m)?;
            int_slow(op, x, y, span)
        }),
    }
}

/// A real operator on two real operands.
pub(super) fn real_op<A: Src<f64>, B: Src<f64>>(a: A, b: B, op: BinOp, span: Span) -> RealFn {
    macro_rules! plain {
        ($x:ident, $y:ident, $e:expr) => {
            Box::new(move |m| {
                let $x = a.get(m)?;
                let $y = b.get(m)?;
                Ok($e)
            })
        };
    }
    match op {
        BinOp::Add => plain!(x, y, x + y),
        BinOp::Sub => plain!(x, y, x - y),
        BinOp::Mul => plain!(x, y, x * y),
        // By zero, the general path and its message.
        BinOp::Div => Box::new(move |m| {
            let x = a.get(m)?;
            let y = b.get(m)?;
            if y != 0.0 {
                Ok(x / y)
            } else {
                real_arith(op, x, y).map_err(|m| RtError::new(m).at(span))
            }
        }),
        _ => Box::new(move |m| {
            let x = a.get(m)?;
            let y = b.get(m)?;
            real_arith(op, x, y).map_err(|m| RtError::new(m).at(span))
        }),
    }
}

/// A dual quaternion operator on two dualquat operands (the checker unboxes only these).
pub(super) fn dualquat_op<A: Src<DualQuat>, B: Src<DualQuat>>(
    a: A,
    b: B,
    op: BinOp,
    span: Span,
) -> DqFn {
    macro_rules! plain {
        ($x:ident, $y:ident, $e:expr) => {
            Box::new(move |m| {
                let $x = a.get(m)?;
                let $y = b.get(m)?;
                Ok($e)
            })
        };
    }
    match op {
        BinOp::Add => plain!(x, y, x + y),
        BinOp::Sub => plain!(x, y, x - y),
        BinOp::Mul => plain!(x, y, x * y),
        _ => Box::new(move |_| {
            Err(RtError::new(format!("internal error: {op:?} on dualquat and dualquat")).at(span))
        }),
    }
}

/// A comparison of two ordered plain operands. An unordered pair (a NaN) is neither less,
/// greater nor equal.
pub(super) fn compare_op<T, A, B>(a: A, b: B, op: BinOp) -> BoolFn
where
    T: Plain + PartialOrd,
    A: Src<T>,
    B: Src<T>,
{
    macro_rules! cmp {
        ($x:ident, $y:ident, $e:expr) => {
            Box::new(move |m| {
                let $x = a.get(m)?;
                let $y = b.get(m)?;
                Ok($e)
            })
        };
    }
    match op {
        BinOp::Lt => cmp!(x, y, x < y),
        BinOp::Le => cmp!(x, y, x <= y),
        BinOp::Gt => cmp!(x, y, x > y),
        BinOp::Ge => cmp!(x, y, x >= y),
        BinOp::Eq => cmp!(x, y, x == y),
        _ => cmp!(x, y, x != y),
    }
}

/// `==` or `!=` of two dual quaternions.
pub(super) fn dualquat_eq<A: Src<DualQuat>, B: Src<DualQuat>>(a: A, b: B, op: BinOp) -> BoolFn {
    let equal = op == BinOp::Eq;
    Box::new(move |m| {
        let x = a.get(m)?;
        let y = b.get(m)?;
        Ok((x == y) == equal)
    })
}

pub(super) fn int_compare<A: Src<i64>, B: Src<i64>>(a: A, b: B, op: BinOp) -> BoolFn {
    compare_op::<i64, A, B>(a, b, op)
}

pub(super) fn real_compare<A: Src<f64>, B: Src<f64>>(a: A, b: B, op: BinOp) -> BoolFn {
    compare_op::<f64, A, B>(a, b, op)
}
