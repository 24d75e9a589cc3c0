//! The checked program: names resolved to slots, overloads chosen, widenings made explicit,
//! and the types that decide how a node runs kept (unboxed operations, call result types).
//! The evaluator compiles this once into closures before it runs (`src/eval/compile`).

use crate::span::Span;
use crate::types::{StructType, Type};
use crate::value::Value;
use std::rc::Rc;

/// Where a variable lives at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    /// A slot of the current call's frame.
    Local(u32),
    /// A frame slot holding a shared cell, because a nested function captures it.
    LocalCell(u32),
    /// The n-th captured cell of the running closure.
    Capture(u32),
    /// A slot of the global frame (the script's top level, the constants, the built-in state).
    Global(u32),
    /// A global slot holding a cell: a variable of a block or loop body at the top level that
    /// a nested function captures, so that each run of its declaration makes a fresh cell.
    GlobalCell(u32),
}

pub use crate::operator::{BinOp, Conversion, ElemOp, ElemShape, Field, Inline, UnOp, Unboxed};

#[derive(Clone, Debug)]
pub struct Ex {
    pub kind: ExKind,
    pub span: Span,
    /// The node's result type when it is one the evaluator holds plain, as the checker typed
    /// it: the compiler runs, passes, stores and returns such a result without a value around
    /// it (`None` where the checker made the node without a type at hand; the compiler then
    /// reads what the node's form says, see `Repr::of`).
    pub plain: Option<PlainType>,
}

/// A result type the evaluator holds plain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlainType {
    Int,
    Real,
    DualQuat,
    Bool,
}

impl PlainType {
    pub fn of(t: &Type) -> Option<PlainType> {
        match t {
            Type::Int => Some(PlainType::Int),
            Type::Real => Some(PlainType::Real),
            Type::DualQuat => Some(PlainType::DualQuat),
            Type::Bool => Some(PlainType::Bool),
            _ => None,
        }
    }
}

#[derive(Clone, Debug)]
pub enum ExKind {
    Const(Value),
    Load(Place),
    Store(Place, Box<Ex>),
    StoreIndex {
        array: Box<Ex>,
        index: Box<Ex>,
        value: Box<Ex>,
    },
    /// `place.field = value`, on a value type held in a variable.
    StoreField {
        place: Place,
        field: Field,
        value: Box<Ex>,
    },
    /// `++x`, `x++`, `x += v`, …: read the place, combine, write back; yields the new value
    /// (or the old one for a postfix operator).
    Update {
        place: Place,
        op: BinOp,
        value: Box<Ex>,
        yield_old: bool,
    },
    /// The same on an array element, evaluating the array and index once.
    UpdateIndex {
        array: Box<Ex>,
        index: Box<Ex>,
        op: BinOp,
        value: Box<Ex>,
        yield_old: bool,
    },
    Unary(UnOp, Box<Ex>),
    Binary(BinOp, Box<Ex>, Box<Ex>),
    /// A binary operation on two operands of one unboxed type, which the checker knew: the
    /// evaluator runs it (and such operands beneath it) on plain numbers, the hot path of
    /// loops and recursion.
    Unboxed(Unboxed, BinOp, Box<Ex>, Box<Ex>),
    /// An arithmetic operation on two operands of one inline type (dual, quat, pair, …) that
    /// runs on values, its operand type kept so that the evaluator decides the operation once.
    Inline(Inline, BinOp, Box<Ex>, Box<Ex>),
    And(Box<Ex>, Box<Ex>),
    Or(Box<Ex>, Box<Ex>),
    Ternary(Box<Ex>, Box<Ex>, Box<Ex>),
    Convert(Conversion, Box<Ex>),
    /// A built-in called directly; `args` are complete (defaults filled in).
    CallBuiltin {
        id: u32,
        args: Vec<Ex>,
    },
    /// A user function or closure value called with every parameter's value or, for a
    /// parameter left to its default, `None`; `ret` is its result type, so that a call of an
    /// `int` function runs plain wherever its result goes.
    CallValue {
        callee: Box<Ex>,
        args: Vec<Option<Ex>>,
        ret: Type,
    },
    /// A built-in as a function value.
    BuiltinValue(u32),
    MakeClosure {
        func: Rc<FunctionIr>,
        captures: Vec<Place>,
    },
    MakeArray(Vec<Ex>),
    /// `new T[n][m]…`: nested arrays, the innermost filled with `fill`.
    NewArray {
        sizes: Vec<Ex>,
        fill: Value,
    },
    MakePair(Box<Ex>, Box<Ex>),
    MakeTriple(Box<Ex>, Box<Ex>, Box<Ex>),
    Index {
        array: Box<Ex>,
        index: Box<Ex>,
    },
    Field(Box<Ex>, Field),
    ArrayLength(Box<Ex>),
    ArrayPush(Box<Ex>, Box<Ex>),
    ArrayPop(Box<Ex>),
    ArrayAppend(Box<Ex>, Box<Ex>),
    /// A new instance of a struct with these field values (in slot order).
    MakeStruct {
        ty: Rc<StructType>,
        fields: Vec<Ex>,
    },
    /// `object.field` of a struct: the field's slot, and its name for the error on null.
    StructField {
        object: Box<Ex>,
        slot: u32,
        name: Rc<str>,
    },
    /// `object.field = value`: the instance is shared, so the store is seen through every
    /// reference to it.
    StoreStructField {
        object: Box<Ex>,
        slot: u32,
        name: Rc<str>,
        value: Box<Ex>,
    },
    /// `object.field op= value`, `object.field++`, …, evaluating the object once.
    UpdateStructField {
        object: Box<Ex>,
        slot: u32,
        name: Rc<str>,
        op: BinOp,
        value: Box<Ex>,
        yield_old: bool,
    },
}

#[derive(Clone, Debug)]
pub struct St {
    pub kind: StKind,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub enum StKind {
    Expr(Ex),
    /// Initialise a fresh variable (a `LocalCell` or `GlobalCell` gets a new cell each time).
    Declare(Place, Ex),
    Block(Vec<St>),
    If(Ex, Box<St>, Option<Box<St>>),
    While(Ex, Box<St>),
    DoWhile(Box<St>, Ex),
    For {
        init: Vec<St>,
        cond: Option<Ex>,
        step: Vec<Ex>,
        body: Box<St>,
    },
    ForEach {
        var: Place,
        array: Ex,
        body: Box<St>,
    },
    Break,
    Continue,
    Return(Option<Ex>),
}

/// A function body ready to run.
#[derive(Debug)]
pub struct FunctionIr {
    pub name: Rc<str>,
    pub span: Span,
    pub ret: Type,
    /// The number of parameters; they occupy the first slots of the frame.
    pub arity: usize,
    /// The defaulted parameters (by position) with their defaults, evaluated in the callee's
    /// frame when the caller left them.
    pub defaults: Vec<(usize, Ex)>,
    /// Parameters that nested functions capture, to be moved into cells on entry.
    pub boxed_params: Vec<u32>,
    pub frame_size: usize,
    pub body: Vec<St>,
}

impl Ex {
    /// The node's kind, taken out (an `Ex` has a `Drop`, so its fields cannot be moved out).
    pub fn into_kind(mut self) -> ExKind {
        std::mem::replace(&mut self.kind, ExKind::Const(Value::Void))
    }
}

impl Drop for Ex {
    /// A checked operator chain nests as deep as its source; see `deep_drop.rs`.
    fn drop(&mut self) {
        crate::deep_drop::drop_operands(self);
    }
}

impl crate::deep_drop::Operands for Ex {
    fn operands(&mut self) -> [Option<&mut Self>; 3] {
        let boxed: [Option<&mut Box<Ex>>; 3] = match &mut self.kind {
            ExKind::Store(_, v)
            | ExKind::StoreField { value: v, .. }
            | ExKind::Update { value: v, .. }
            | ExKind::Unary(_, v)
            | ExKind::Convert(_, v)
            | ExKind::CallValue { callee: v, .. }
            | ExKind::Field(v, _)
            | ExKind::StructField { object: v, .. }
            | ExKind::ArrayLength(v)
            | ExKind::ArrayPop(v) => [Some(v), None, None],
            ExKind::Binary(_, a, b)
            | ExKind::Unboxed(_, _, a, b)
            | ExKind::Inline(_, _, a, b)
            | ExKind::And(a, b)
            | ExKind::Or(a, b)
            | ExKind::MakePair(a, b)
            | ExKind::Index { array: a, index: b }
            | ExKind::ArrayPush(a, b)
            | ExKind::ArrayAppend(a, b)
            | ExKind::StoreStructField {
                object: a,
                value: b,
                ..
            }
            | ExKind::UpdateStructField {
                object: a,
                value: b,
                ..
            } => [Some(a), Some(b), None],
            ExKind::StoreIndex {
                array,
                index,
                value,
            }
            | ExKind::UpdateIndex {
                array,
                index,
                value,
                ..
            } => [Some(array), Some(index), Some(value)],
            ExKind::Ternary(a, b, c) | ExKind::MakeTriple(a, b, c) => [Some(a), Some(b), Some(c)],
            _ => [None, None, None],
        };
        boxed.map(|b| b.map(|b| &mut **b))
    }

    fn leaf(span_of: &Self) -> Self {
        Ex {
            kind: ExKind::Const(Value::Void),
            span: span_of.span,
            plain: None,
        }
    }
}
