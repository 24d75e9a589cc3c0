//! Expressions compiled to plain results: `int` to `i64`, `real` to `f64`, `dualquat` to
//! [`DualQuat`], conditions to `bool`. A form with no plain compilation is compiled boxed and
//! its value unwrapped once (an array element, a built-in's result).

use super::census::made;
use super::operand::{
    dualquat_eq, dualquat_op, fuse2, int_compare, int_op, real_compare, real_op, Operand, Plain,
};
use super::{not_a, BoolFn, Compiled, Compiler, DqFn, IntFn, RealFn};
use crate::algebra::DualQuat;
use crate::check::ir::{BinOp, Conversion, Ex, ExKind, Place, UnOp, Unboxed};
use crate::eval::{Machine, RtError};
use crate::value::Value;

impl Compiler {
    pub(super) fn int(&mut self, e: &Ex) -> IntFn {
        self.nest(|c| c.int_node(e))
    }

    pub(super) fn real(&mut self, e: &Ex) -> RealFn {
        self.nest(|c| c.real_node(e))
    }

    pub(super) fn dualquat(&mut self, e: &Ex) -> DqFn {
        self.nest(|c| c.dualquat_node(e))
    }

    /// A condition.
    pub(super) fn bool(&mut self, e: &Ex) -> BoolFn {
        self.nest(|c| c.bool_node(e))
    }

    pub(super) fn int_operand(&mut self, e: &Ex) -> Operand<i64> {
        match &e.kind {
            ExKind::Const(Value::Int(n)) => Operand::Const(*n),
            ExKind::Load(Place::Local(s)) => Operand::Local(*s, e.span),
            ExKind::Load(Place::Global(s)) => Operand::Global(*s, e.span),
            _ => Operand::Node(self.int(e)),
        }
    }

    fn real_operand(&mut self, e: &Ex) -> Operand<f64> {
        match &e.kind {
            ExKind::Const(Value::Real(x)) => Operand::Const(*x),
            ExKind::Load(Place::Local(s)) => Operand::Local(*s, e.span),
            ExKind::Load(Place::Global(s)) => Operand::Global(*s, e.span),
            _ => Operand::Node(self.real(e)),
        }
    }

    fn dualquat_operand(&mut self, e: &Ex) -> Operand<DualQuat> {
        match &e.kind {
            ExKind::Const(Value::DualQuat(q)) => Operand::Const(*q),
            ExKind::Load(Place::Local(s)) => Operand::Local(*s, e.span),
            ExKind::Load(Place::Global(s)) => Operand::Global(*s, e.span),
            _ => Operand::Node(self.dualquat(e)),
        }
    }

    fn int_node(&mut self, e: &Ex) -> IntFn {
        let span = e.span;
        if let Some(element) = self.index_in_slot::<i64>(e) {
            made!("index read");
            return element;
        }
        match &e.kind {
            ExKind::Unboxed(Unboxed::Int, op, a, b) if !op.is_comparison() => {
                made!("int Unboxed");
                let (a, b) = (self.int_operand(a), self.int_operand(b));
                fuse2!(a, b, int_op(*op, span))
            }
            ExKind::Const(_) | ExKind::Load(Place::Local(_) | Place::Global(_)) => {
                made!("int Const");
                let operand = self.int_operand(e);
                read(operand)
            }
            ExKind::Ternary(c, a, b) => {
                made!("int Ternary");
                let (c, a, b) = (self.bool(c), self.int(a), self.int(b));
                Box::new(move |m| if c(m)? { a(m) } else { b(m) })
            }
            ExKind::Unary(UnOp::Neg, x) => {
                made!("int Unary");
                let x = self.int(x);
                Box::new(move |m| {
                    let n = x(m)?;
                    n.checked_neg()
                        .ok_or_else(|| RtError::new(format!("int overflow in -({n})")).at(span))
                })
            }
            ExKind::CallValue { callee, args, .. } => {
                made!("int CallValue");
                self.call(callee, args, span)
            }
            ExKind::ArrayLength(x) => {
                made!("int ArrayLength");
                let x = self.value(x);
                Box::new(move |m| match x(m)? {
                    Value::Array(a) => Ok(a.borrow().len() as i64),
                    _ => Err(not_a("an array", span)),
                })
            }
            ExKind::Store(place, v) => {
                made!("int Store");
                let v = self.int(v);
                store(*place, v)
            }
            ExKind::Update {
                place,
                op,
                value,
                yield_old,
            } if op.unboxed_on(&crate::types::Type::Int).is_some() => {
                made!("int Update");
                let value = self.int(value);
                let op = *op;
                update(*place, value, *yield_old, move |x, y| {
                    match op_int(op, x, y) {
                        Some(n) => Ok(n),
                        None => crate::ops::int_arith(op, x, y)
                            .map_err(|msg| RtError::new(msg).at(span)),
                    }
                })
            }
            _ => {
                made!("int other");
                self.unwrapped(e)
            }
        }
    }

    fn real_node(&mut self, e: &Ex) -> RealFn {
        let span = e.span;
        if let Some(element) = self.index_in_slot::<f64>(e) {
            made!("index read");
            return element;
        }
        match &e.kind {
            ExKind::Unboxed(Unboxed::Real, op, a, b) if !op.is_comparison() => {
                made!("real Unboxed");
                let (a, b) = (self.real_operand(a), self.real_operand(b));
                fuse2!(a, b, real_op(*op, span))
            }
            ExKind::Const(_) | ExKind::Load(Place::Local(_) | Place::Global(_)) => {
                made!("real Const");
                let operand = self.real_operand(e);
                read(operand)
            }
            ExKind::Convert(Conversion::IntToReal, x) => {
                made!("real Convert");
                let x = self.int(x);
                Box::new(move |m| Ok(x(m)? as f64))
            }
            ExKind::Ternary(c, a, b) => {
                made!("real Ternary");
                let (c, a, b) = (self.bool(c), self.real(a), self.real(b));
                Box::new(move |m| if c(m)? { a(m) } else { b(m) })
            }
            ExKind::Unary(UnOp::Neg, x) => {
                made!("real Unary");
                let x = self.real(x);
                Box::new(move |m| Ok(-x(m)?))
            }
            ExKind::CallValue { callee, args, .. } => {
                made!("real CallValue");
                self.call(callee, args, span)
            }
            ExKind::Store(place, v) => {
                made!("real Store");
                let v = self.real(v);
                store(*place, v)
            }
            ExKind::Update {
                place,
                op,
                value,
                yield_old,
            } if op.unboxed_on(&crate::types::Type::Real).is_some() => {
                made!("real Update");
                let value = self.real(value);
                let op = *op;
                update(*place, value, *yield_old, move |x, y| {
                    crate::ops::real_arith(op, x, y).map_err(|msg| RtError::new(msg).at(span))
                })
            }
            _ => {
                made!("real other");
                self.unwrapped(e)
            }
        }
    }

    fn dualquat_node(&mut self, e: &Ex) -> DqFn {
        let span = e.span;
        if let Some(element) = self.index_in_slot::<DualQuat>(e) {
            made!("index read");
            return element;
        }
        match &e.kind {
            ExKind::Unboxed(Unboxed::DualQuat, op, a, b) if !op.is_comparison() => {
                made!("dualquat Unboxed");
                let (a, b) = (self.dualquat_operand(a), self.dualquat_operand(b));
                fuse2!(a, b, dualquat_op(*op, span))
            }
            ExKind::Const(_) | ExKind::Load(Place::Local(_) | Place::Global(_)) => {
                made!("dualquat Const");
                let operand = self.dualquat_operand(e);
                read(operand)
            }
            ExKind::Ternary(c, a, b) => {
                made!("dualquat Ternary");
                let (c, a, b) = (self.bool(c), self.dualquat(a), self.dualquat(b));
                Box::new(move |m| if c(m)? { a(m) } else { b(m) })
            }
            ExKind::Unary(UnOp::Neg, x) => {
                made!("dualquat Unary");
                let x = self.dualquat(x);
                Box::new(move |m| Ok(-x(m)?))
            }
            ExKind::CallValue { callee, args, .. } => {
                made!("dualquat CallValue");
                self.call(callee, args, span)
            }
            ExKind::Store(place, v) => {
                made!("dualquat Store");
                let v = self.dualquat(v);
                store(*place, v)
            }
            _ => {
                made!("dualquat other");
                self.unwrapped(e)
            }
        }
    }

    fn bool_node(&mut self, e: &Ex) -> BoolFn {
        let span = e.span;
        match &e.kind {
            ExKind::Unboxed(k, op, a, b) if op.is_comparison() => match k {
                Unboxed::Int => {
                    made!("bool Int");
                    let (a, b) = (self.int_operand(a), self.int_operand(b));
                    fuse2!(a, b, int_compare(*op))
                }
                Unboxed::Real => {
                    made!("bool Real");
                    let (a, b) = (self.real_operand(a), self.real_operand(b));
                    fuse2!(a, b, real_compare(*op))
                }
                Unboxed::DualQuat => {
                    made!("bool DualQuat");
                    let (a, b) = (self.dualquat_operand(a), self.dualquat_operand(b));
                    fuse2!(a, b, dualquat_eq(*op))
                }
            },
            ExKind::Const(Value::Bool(b)) => {
                made!("bool Const");
                let b = *b;
                Box::new(move |_| Ok(b))
            }
            ExKind::And(a, b) => {
                made!("bool And");
                let (a, b) = (self.bool(a), self.bool(b));
                Box::new(move |m| Ok(a(m)? && b(m)?))
            }
            ExKind::Or(a, b) => {
                made!("bool Or");
                let (a, b) = (self.bool(a), self.bool(b));
                Box::new(move |m| Ok(a(m)? || b(m)?))
            }
            ExKind::Unary(UnOp::Not, x) => {
                made!("bool Unary");
                let x = self.bool(x);
                Box::new(move |m| Ok(!x(m)?))
            }
            ExKind::Ternary(c, a, b) => {
                made!("bool Ternary");
                let (c, a, b) = (self.bool(c), self.bool(a), self.bool(b));
                Box::new(move |m| if c(m)? { a(m) } else { b(m) })
            }
            ExKind::CallValue { callee, args, .. } => {
                made!("bool CallValue");
                self.call(callee, args, span)
            }
            ExKind::Store(place, v) => {
                made!("bool Store");
                let v = self.bool(v);
                store(*place, v)
            }
            _ => {
                made!("bool other");
                let x = self.boxed(e);
                Box::new(move |m| match x(m)? {
                    Value::Bool(b) => Ok(b),
                    _ => Err(RtError::new("internal error: condition is not a bool").at(span)),
                })
            }
        }
    }

    /// A form with no plain compilation: compiled boxed, its value unwrapped.
    fn unwrapped<T: Plain>(&mut self, e: &Ex) -> Compiled<T> {
        let span = e.span;
        let x = self.boxed(e);
        Box::new(move |m| {
            let v = x(m)?;
            T::from_value(&v).ok_or_else(|| not_a(T::NAME, span))
        })
    }
}

/// The quick int operators, `None` on overflow (then [`crate::ops::int_arith`] says
/// which).
#[inline(always)]
fn op_int(op: BinOp, x: i64, y: i64) -> Option<i64> {
    match op {
        BinOp::Add => x.checked_add(y),
        BinOp::Sub => x.checked_sub(y),
        BinOp::Mul => x.checked_mul(y),
        _ => None,
    }
}

/// A constant or a variable read in place.
fn read<T: Plain>(operand: Operand<T>) -> Compiled<T> {
    use super::operand::{Src, G, L};
    match operand {
        Operand::Const(x) => Box::new(move |_| Ok(x)),
        Operand::Local(s, at) => {
            let l = L(s, at);
            Box::new(move |m| l.get(m))
        }
        Operand::Global(s, at) => {
            let g = G(s, at);
            Box::new(move |m| g.get(m))
        }
        Operand::Node(f) => f,
    }
}

/// Writes a plain value into a variable; a slot that holds the same type already is
/// overwritten in place, with nothing to drop.
#[inline(always)]
pub(super) fn write_plain<T: Plain>(m: &mut Machine, place: Place, x: T) -> Result<(), RtError> {
    let slot = match place {
        Place::Local(s) => m.frames.stack.get_mut(m.frames.base + s as usize),
        Place::Global(s) => m.globals.get_mut(s as usize),
        _ => return m.store(place, x.into_value()),
    };
    match slot {
        Some(slot) => {
            T::write(slot, x);
            Ok(())
        }
        None => Err(RtError::new("internal error: variable slot out of range")),
    }
}

/// `place = v`, yielding `v`.
fn store<T: Plain>(place: Place, v: Compiled<T>) -> Compiled<T> {
    Box::new(move |m| {
        let x = v(m)?;
        write_plain(m, place, x)?;
        Ok(x)
    })
}

/// A plain variable's value: read in place from a slot, through its cell otherwise.
#[inline(always)]
fn read_place<T: Plain>(m: &mut Machine, place: Place) -> Result<Option<T>, RtError> {
    Ok(match place {
        Place::Local(s) => m
            .frames
            .stack
            .get(m.frames.base + s as usize)
            .and_then(T::from_value),
        Place::Global(s) => m.globals.get(s as usize).and_then(T::from_value),
        _ => T::from_value(&m.load(place)?),
    })
}

/// `++x`, `x += v`, … on a plain variable: the new value, or the old one for a postfix
/// operator.
fn update<T: Plain>(
    place: Place,
    value: Compiled<T>,
    yield_old: bool,
    combine: impl Fn(T, T) -> Result<T, RtError> + 'static,
) -> Compiled<T> {
    Box::new(move |m| {
        let Some(x) = read_place::<T>(m, place)? else {
            return Err(RtError::new(format!(
                "internal error: the variable does not hold {}",
                T::NAME
            )));
        };
        let y = value(m)?;
        let n = combine(x, y)?;
        write_plain(m, place, n)?;
        Ok(if yield_old { x } else { n })
    })
}
