//! The operators of the checked program, as the checker settles them and the evaluator and the
//! value operators ([`crate::ops`]) apply them: a leaf beside [`crate::types`], so that values,
//! the IR and the evaluator all name them without depending on each other.

use crate::types::Type;

pub use crate::types::Conversion;

/// A binary operation whose operand types the checker has settled. Arithmetic ops apply to
/// two operands of the same type; the others say what they mix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    IntDiv,
    Mod,
    /// `x ^ y` with both of one type (int or real).
    Pow,
    /// `x ^ n` with n an int and x a dual, quat or dualquat (or a real).
    PowInt,
    /// `dual ^ real`.
    PowReal,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    /// A triple or pair times a real (the real on either side; `scalar_first` says which).
    Scale {
        scalar_first: bool,
    },
    /// A triple or pair divided by a real.
    ScaleDiv,
    Concat,
    PenCombine,
    /// A pen plus a real (either side): the real sets the width.
    PenWidth {
        real_first: bool,
    },
    /// A transform3 applied to a transform3, triple, path3 or surface (`t * x`).
    Transform3,
    /// `--` (false) or `..` (true) between paths, points or `cycle`.
    Join {
        smooth: bool,
        three_d: bool,
    },
    /// Element by element on two arrays of equal length, or an array and a scalar.
    ElementWise {
        op: ElemOp,
        shape: ElemShape,
    },
    /// `real[][] * real[][]`
    MatMul,
    /// `real[][] * real[]`
    MatVec,
}

impl BinOp {
    pub fn is_comparison(self) -> bool {
        matches!(
            self,
            BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge | BinOp::Eq | BinOp::Ne
        )
    }

    /// The unboxed operand type on which the evaluator runs this operation without going
    /// through values, if it does.
    pub fn unboxed_on(self, operand: &Type) -> Option<Unboxed> {
        use BinOp::*;
        match operand {
            Type::Int if matches!(self, Add | Sub | Mul | IntDiv | Mod | Pow) => Some(Unboxed::Int),
            Type::Real if matches!(self, Add | Sub | Mul | Div | Mod | Pow) => Some(Unboxed::Real),
            Type::DualQuat if matches!(self, Add | Sub | Mul) => Some(Unboxed::DualQuat),
            Type::Int | Type::Real | Type::DualQuat if matches!(self, Eq | Ne) => {
                Unboxed::of(operand)
            }
            Type::Int | Type::Real if self.is_comparison() => Unboxed::of(operand),
            _ => None,
        }
    }
}

/// An operand type the evaluator computes on directly, without a value around it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unboxed {
    Int,
    Real,
    DualQuat,
}

impl Unboxed {
    fn of(t: &Type) -> Option<Unboxed> {
        match t {
            Type::Int => Some(Unboxed::Int),
            Type::Real => Some(Unboxed::Real),
            Type::DualQuat => Some(Unboxed::DualQuat),
            _ => None,
        }
    }
}

/// An operand type held inline in a value (an algebra value or a point) on which the checker
/// settled an arithmetic operation that runs on values: the evaluator picks the operation for
/// it once, when it compiles the node, instead of matching the operator at every run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Inline {
    Dual,
    Quat,
    DualQuat,
    Pair,
    Triple,
}

impl Inline {
    /// The inline type on which `op` runs on values this way, if it does (the operations of
    /// [`crate::ops::inline_binary`]).
    pub fn of(op: BinOp, operand: &Type) -> Option<Inline> {
        use BinOp::*;
        match operand {
            Type::Dual if matches!(op, Add | Sub | Mul | Div) => Some(Inline::Dual),
            Type::Quat if matches!(op, Add | Sub | Mul | Div) => Some(Inline::Quat),
            Type::DualQuat if matches!(op, Add | Sub | Mul | Div) => Some(Inline::DualQuat),
            Type::Pair if matches!(op, Add | Sub) => Some(Inline::Pair),
            Type::Triple if matches!(op, Add | Sub) => Some(Inline::Triple),
            _ => None,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElemOp {
    Add,
    Sub,
    Mul,
    Div,
    Eq,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElemShape {
    Both,
    ArrayScalar,
    ScalarArray,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    Neg,
    Not,
}

/// A field of a value type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    X,
    Y,
    Z,
    W,
    A,
    B,
    /// The talk's `Dual.p`: b/a, or inf when |a| ≤ realEpsilon (read only).
    DualParameter,
    Q,
    Qo,
    /// A dual component Q0..Q3 of a dual quaternion.
    DualComponent(u8),
    /// `currentpicture.keepAspect`.
    KeepAspect,
}
