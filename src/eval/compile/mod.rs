//! The compiler: the checked program, turned once before it runs into a tree of closures,
//! each node a closure that calls its children's. A node is specialised by the type of its
//! result (an `int` expression is an [`IntFn`] returning a plain `i64`, a condition a
//! [`BoolFn`], …) and by the kind of its operands (a constant or a variable's slot is read in
//! place, `i < n` and `n - 1` are single closures), so nothing is decided again as it runs.
//!
//! Here: the closure types, what the compiler knows of a node's result, the stack guards.
//! Apart: operands read in place and the fused arithmetic (`operand`), typed expressions
//! (`typed`), boxed expressions (`expr`), statements (`stmt`), fused statements (`fused`),
//! array elements in their variable's slot (`index`),
//! function bodies for their result (`tail`), functions and calls (`call`).

mod call;
pub mod census;
mod expr;
mod fused;
mod index;
mod operand;
mod stmt;
mod structs;
mod tail;
mod typed;

use super::{Machine, RtError};
use crate::algebra::DualQuat;
use crate::check::ir::{Conversion, Ex, ExKind, PlainType, St, UnOp};
use crate::types::Type;
use crate::value::Value;

pub(super) type Compiled<T> = Box<dyn Fn(&mut Machine) -> Result<T, RtError>>;
pub(super) type IntFn = Compiled<i64>;
pub(super) type RealFn = Compiled<f64>;
pub(super) type DqFn = Compiled<DualQuat>;
pub(super) type BoolFn = Compiled<bool>;
pub(super) type ValFn = Compiled<Value>;
/// A statement: runs, and says where control goes next.
pub(super) type StFn = Compiled<Flow>;

/// Where control goes after a statement. A `return`'s value waits in [`Returned`], so that
/// a statement's result stays one small word.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Flow {
    Normal,
    Break,
    Continue,
    Return,
}

/// The value of the `return` that is unwinding, in the register of its function's type.
#[derive(Default)]
pub(super) struct Returned {
    pub int: i64,
    pub real: f64,
    pub dualquat: DualQuat,
    pub bool: bool,
    pub value: Value,
}

/// What the compiler knows of an expression's result: one of the types it computes plain, or
/// a boxed [`Value`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Repr {
    Int,
    Real,
    DualQuat,
    Bool,
    Value,
}

impl Repr {
    pub(super) fn of_type(t: &Type) -> Repr {
        match t {
            Type::Int => Repr::Int,
            Type::Real => Repr::Real,
            Type::DualQuat => Repr::DualQuat,
            Type::Bool => Repr::Bool,
            _ => Repr::Value,
        }
    }

    /// The result of `e`: the plain type the checker gave it ([`Ex::plain`]) or, for a node
    /// the checker made without a type at hand (a widening, a folded constant, a desugaring),
    /// what its form says: the operators ([`ExKind::Unboxed`]), the conversions, the
    /// constants.
    pub(super) fn of(e: &Ex) -> Repr {
        if let Some(p) = e.plain {
            return match p {
                PlainType::Int => Repr::Int,
                PlainType::Real => Repr::Real,
                PlainType::DualQuat => Repr::DualQuat,
                PlainType::Bool => Repr::Bool,
            };
        }
        match &e.kind {
            ExKind::Const(v) => match v {
                Value::Int(_) => Repr::Int,
                Value::Real(_) => Repr::Real,
                Value::DualQuat(_) => Repr::DualQuat,
                Value::Bool(_) => Repr::Bool,
                _ => Repr::Value,
            },
            ExKind::Unboxed(_, op, ..) if op.is_comparison() => Repr::Bool,
            ExKind::Unboxed(k, ..) => match k {
                crate::check::ir::Unboxed::Int => Repr::Int,
                crate::check::ir::Unboxed::Real => Repr::Real,
                crate::check::ir::Unboxed::DualQuat => Repr::DualQuat,
            },
            ExKind::And(..) | ExKind::Or(..) | ExKind::Unary(UnOp::Not, _) => Repr::Bool,
            ExKind::Convert(Conversion::IntToReal, _) => Repr::Real,
            ExKind::ArrayLength(_) => Repr::Int,
            ExKind::CallValue { ret, .. } => Repr::of_type(ret),
            ExKind::Store(_, v) => Repr::of(v),
            ExKind::Ternary(_, a, b) => match (Repr::of(a), Repr::of(b)) {
                (x, y) if x == y => x,
                _ => Repr::Value,
            },
            // Only where the operator runs plain on that type does the place hold the same.
            ExKind::Update { op, value, .. } => match Repr::of(value) {
                Repr::Int if op.unboxed_on(&Type::Int).is_some() => Repr::Int,
                Repr::Real if op.unboxed_on(&Type::Real).is_some() => Repr::Real,
                _ => Repr::Value,
            },
            _ => Repr::Value,
        }
    }
}

/// A stack guard every this many levels of the closure tree: a closure's frame is small, so
/// these levels fit well within the red zone, and the nodes between guards pay nothing.
const GUARD_EVERY: usize = 16;

/// The state of compiling one function body (or the top level).
pub(super) struct Compiler {
    /// How deep in the closure tree the node being compiled is (counted from the body).
    depth: usize,
    /// What the function being compiled returns (`Value` at the top level).
    ret: Repr,
}

impl Compiler {
    pub(super) fn new(ret: Repr) -> Compiler {
        Compiler { depth: 0, ret }
    }

    /// Compiles a child node one level deeper, on a fresh stack segment if the compiler's is
    /// nearly used up (operator chains nest as deep as they are long); every
    /// [`GUARD_EVERY`] levels the node gets a run-time stack guard.
    fn nest<T: 'static>(&mut self, f: impl FnOnce(&mut Self) -> Compiled<T>) -> Compiled<T> {
        self.depth += 1;
        let guard = self.depth.is_multiple_of(GUARD_EVERY);
        let compiled = stacker::maybe_grow(super::STACK_RED_ZONE, super::STACK_GROWTH, || f(self));
        self.depth -= 1;
        if guard {
            guarded(compiled)
        } else {
            compiled
        }
    }
}

/// A node that grows the stack, if it is nearly used up, before it runs its child (see
/// [`Machine::grow`]); dropping it also grows the stack, since the closure tree is freed by
/// recursion as deep as it is.
pub(super) fn guarded<T: 'static>(child: Compiled<T>) -> Compiled<T> {
    let deep = DeepDrop(Some(child));
    Box::new(move |m| {
        let Some(f) = &deep.0 else {
            return Err(RtError::new("internal error: a dropped node ran"));
        };
        if m.low_on_stack() {
            m.grow(|m| f(m))
        } else {
            f(m)
        }
    })
}

/// A subtree freed on a fresh stack segment if the stack is nearly used up.
struct DeepDrop<T>(Option<T>);

impl<T> Drop for DeepDrop<T> {
    fn drop(&mut self) {
        let child = self.0.take();
        stacker::maybe_grow(super::STACK_RED_ZONE, super::STACK_GROWTH, move || {
            drop(child)
        });
    }
}

/// Compiles top-level statements into one closure.
pub(super) fn program(program: &[St]) -> StFn {
    let mut c = Compiler::new(Repr::Value);
    c.block(program)
}

/// Compiles an expression evaluated at top level (the REPL, the embedding API).
pub(super) fn top_expression(e: &Ex) -> ValFn {
    let mut c = Compiler::new(Repr::Value);
    c.value(e)
}

/// The internal error of a node whose result is not of the type the checker gave it.
#[cold]
pub(super) fn not_a(what: &str, span: crate::syntax::ast::Span) -> RtError {
    RtError::new(format!("internal error: expected {what}")).at(span)
}
