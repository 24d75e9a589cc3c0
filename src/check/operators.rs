//! Unary and binary operators, element-wise array arithmetic, and constant folding.

use super::ir::{BinOp, ElemOp, ElemShape, Ex, ExKind, Inline, UnOp};
use super::{err, ex, Checker};
use crate::syntax::ast::{BinaryOp, Expr, ExprKind, Span, UnaryOp};
use crate::types::Type;
use crate::value::Value;

/// Marks an operation on operands of type `operand` for the evaluator's unboxed path, or
/// keeps the operand type of one on inline values.
fn unbox(e: Ex, operand: &Type) -> Ex {
    let span = e.span;
    match e.into_kind() {
        ExKind::Binary(op, a, b) => match (op.unboxed_on(operand), Inline::of(op, operand)) {
            (Some(k), _) => ex(ExKind::Unboxed(k, op, a, b), span),
            (None, Some(k)) => ex(ExKind::Inline(k, op, a, b), span),
            (None, None) => ex(ExKind::Binary(op, a, b), span),
        },
        kind => ex(kind, span),
    }
}

impl<'s> Checker<'s> {
    pub(super) fn unary(
        &mut self,
        op: UnaryOp,
        x: &Expr,
        span: Span,
        expected: Option<&Type>,
    ) -> (Ex, Type) {
        let (v, t) = self.expr(x, expected);
        if op == UnaryOp::Neg && t != Type::Error {
            let operand = (v, t);
            if let Some(done) = self.user_operator("-", &[&operand], span) {
                return done;
            }
            let (v, t) = operand;
            return self.builtin_unary(op, v, t, span);
        }
        self.builtin_unary(op, v, t, span)
    }

    fn builtin_unary(&mut self, op: UnaryOp, v: Ex, t: Type, span: Span) -> (Ex, Type) {
        match op {
            UnaryOp::Plus => {
                if !negatable(&t) {
                    self.diags
                        .push(err(span, format!("unary `+` does not apply to {t}")));
                }
                (v, t)
            }
            UnaryOp::Neg => {
                if !negatable(&t) {
                    self.diags
                        .push(err(span, format!("unary `-` does not apply to {t}")));
                    return (v, Type::Error);
                }
                if let ExKind::Const(c) = &v.kind {
                    if let Ok(c) = crate::ops::unary(UnOp::Neg, c.clone()) {
                        return (ex(ExKind::Const(c), span), t);
                    }
                }
                (ex(ExKind::Unary(UnOp::Neg, Box::new(v)), span), t)
            }
            UnaryOp::Not => {
                if t != Type::Bool && t != Type::Error {
                    self.diags
                        .push(err(span, format!("`!` applies to bool, not {t}")));
                }
                (ex(ExKind::Unary(UnOp::Not, Box::new(v)), span), Type::Bool)
            }
        }
    }

    /// A binary operation, and the chain of binary operations down its left operand: a
    /// left-associative chain (`a + b + c + …`, a long `--` path) nests as deep as it is long,
    /// so its left spine is walked in a loop, not by recursion, and is no nesting at all for
    /// the depth limit. Only the right operands recurse.
    pub(super) fn binary_expr(
        &mut self,
        op: BinaryOp,
        a: &Expr,
        b: &Expr,
        span: Span,
        expected: Option<&Type>,
    ) -> (Ex, Type) {
        // The operators of the spine, outermost first, each with its right operand, its span
        // and the array type its operands are checked against (a hint for `{…}` literals).
        let mut spine: Vec<(BinaryOp, &Expr, Span, Option<&Type>)> = Vec::new();
        let mut hint = expected.filter(|t| matches!(t, Type::Array(_)));
        let (mut op, mut left, mut right, mut at) = (op, a, b, span);
        loop {
            // The operands of `&&` and `||` are conditions, checked with no hint.
            if matches!(op, BinaryOp::And | BinaryOp::Or) {
                hint = None;
            }
            spine.push((op, right, at, hint));
            match &left.kind {
                ExprKind::Binary(inner, l, r) => {
                    at = left.span;
                    (op, left, right) = (*inner, l, r);
                }
                _ => break,
            }
            if self.tick(at) {
                return (ex(ExKind::Const(Value::Void), span), Type::Error);
            }
        }
        let leaf_is_condition = matches!(op, BinaryOp::And | BinaryOp::Or);
        let mut acc = if leaf_is_condition {
            self.expr(left, Some(&Type::Bool))
        } else {
            self.expr(left, hint)
        };
        let mut acc_span = left.span;
        for (op, right, at, hint) in spine.into_iter().rev() {
            acc = self.binary_step(op, acc, acc_span, right, at, hint);
            acc_span = at;
        }
        acc
    }

    /// One operation of a chain whose left operand is already checked.
    fn binary_step(
        &mut self,
        op: BinaryOp,
        l: (Ex, Type),
        lspan: Span,
        b: &Expr,
        span: Span,
        hint: Option<&Type>,
    ) -> (Ex, Type) {
        if matches!(op, BinaryOp::And | BinaryOp::Or) {
            let x = self.condition_of(l, lspan);
            let y = self.cond(b);
            let kind = if op == BinaryOp::And {
                ExKind::And(Box::new(x), Box::new(y))
            } else {
                ExKind::Or(Box::new(x), Box::new(y))
            };
            return (ex(kind, span), Type::Bool);
        }
        let r = self.expr(b, hint);
        self.binary(op, l, r, span, lspan, b.span)
    }

    /// Types a binary operator on checked operands, inserting the widenings.
    pub(super) fn binary(
        &mut self,
        op: BinaryOp,
        l: (Ex, Type),
        r: (Ex, Type),
        span: Span,
        lspan: Span,
        rspan: Span,
    ) -> (Ex, Type) {
        use Type::*;
        if l.1 == Error || r.1 == Error {
            return (l.0, Error);
        }
        if !self.dq_operators_only {
            if let Some(done) = self.user_operator(op.symbol(), &[&l, &r], span) {
                return done;
            }
        }
        let (x, lt) = l;
        let (y, rt) = r;
        let mk = |this: &mut Self, bop: BinOp, x: Ex, y: Ex, t: Type| -> (Ex, Type) {
            let e = ex(ExKind::Binary(bop, Box::new(x), Box::new(y)), span);
            (this.fold(e), t)
        };
        // An operation on operands of one type, unboxed where the evaluator can.
        let mk_on = |this: &mut Self, bop: BinOp, x: Ex, y: Ex, operand: &Type, t: Type| {
            let (e, t) = mk(this, bop, x, y, t);
            (unbox(e, operand), t)
        };
        let fail = |this: &mut Self| {
            let d = err(
                span,
                format!("`{}` does not apply to {lt} and {rt}", op.symbol()),
            )
            .with_label(format!("{lt} {} {rt}", op.symbol()));
            let d = match (op, &lt, &rt) {
                (BinaryOp::Mul, Triple, Triple) | (BinaryOp::Mul, Pair, Pair) => d.with_note("use dot(a, b) or cross(a, b)"),
                (BinaryOp::Add | BinaryOp::Sub, Triple, Int | Real) | (BinaryOp::Add | BinaryOp::Sub, Int | Real, Triple) => {
                    d.with_note("a triple becomes a quaternion only beside a quat or dualquat; write quat(r, v) for r + v")
                }
                _ => d,
            };
            this.diags.push(d);
            (ex(ExKind::Const(Value::Void), span), Error)
        };
        if let Some((id, p0, p1, ret)) = self.talk_operator(op, &lt, &rt) {
            let x = self.coerce(x, &lt, &p0, lspan, "here");
            let y = self.coerce(y, &rt, &p1, rspan, "here");
            let args = vec![x, y];
            return (ex(ExKind::CallBuiltin { id, args }, span), ret);
        }
        if let Some((id, ret)) = self.planar_operator(op, &lt, &rt) {
            let args = vec![x, y];
            return (ex(ExKind::CallBuiltin { id, args }, span), ret);
        }
        let arith = matches!(lt, Int | Real | Dual | Quat | DualQuat | Triple)
            && matches!(rt, Int | Real | Dual | Quat | DualQuat | Triple);
        match op {
            BinaryOp::Add | BinaryOp::Sub | BinaryOp::Mul | BinaryOp::Div => {
                let bop = match op {
                    BinaryOp::Add => BinOp::Add,
                    BinaryOp::Sub => BinOp::Sub,
                    BinaryOp::Mul => BinOp::Mul,
                    _ => BinOp::Div,
                };
                // Vectors scale by reals.
                let vector = |t: &Type| matches!(t, Triple | Pair);
                let scalar = |t: &Type| matches!(t, Int | Real);
                if op == BinaryOp::Mul && vector(&lt) && scalar(&rt) {
                    let y = self.coerce(y, &rt, &Real, rspan, "as a scale factor");
                    return mk(
                        self,
                        BinOp::Scale {
                            scalar_first: false,
                        },
                        x,
                        y,
                        lt,
                    );
                }
                if op == BinaryOp::Mul && scalar(&lt) && vector(&rt) {
                    let x = self.coerce(x, &lt, &Real, lspan, "as a scale factor");
                    return mk(self, BinOp::Scale { scalar_first: true }, x, y, rt);
                }
                if op == BinaryOp::Div && vector(&lt) && scalar(&rt) {
                    let y = self.coerce(y, &rt, &Real, rspan, "as a divisor");
                    return mk(self, BinOp::ScaleDiv, x, y, lt);
                }
                if (lt == Pair && rt == Pair) && matches!(op, BinaryOp::Add | BinaryOp::Sub) {
                    return mk(self, bop, x, y, Pair);
                }
                if op == BinaryOp::Add && lt == String && rt == String {
                    return mk(self, BinOp::Concat, x, y, String);
                }
                if op == BinaryOp::Mul
                    && lt == Transform3
                    && matches!(rt, Transform3 | Triple | Path3 | Surface)
                {
                    return mk(self, BinOp::Transform3, x, y, rt.clone());
                }
                if op == BinaryOp::Add && lt == Pen && rt == Pen {
                    return mk(self, BinOp::PenCombine, x, y, Pen);
                }
                if op == BinaryOp::Add && lt == Pen && scalar(&rt) {
                    let y = self.coerce(y, &rt, &Real, rspan, "as a line width");
                    return mk(self, BinOp::PenWidth { real_first: false }, x, y, Pen);
                }
                if op == BinaryOp::Add && scalar(&lt) && rt == Pen {
                    let x = self.coerce(x, &lt, &Real, lspan, "as a line width");
                    return mk(self, BinOp::PenWidth { real_first: true }, x, y, Pen);
                }
                if op == BinaryOp::Mul {
                    if let (Some(a), Some(b)) = (matrix_rank(&lt), matrix_rank(&rt)) {
                        return match (a, b) {
                            (2, 2) => mk(self, BinOp::MatMul, x, y, Type::array(Type::array(Real))),
                            (2, 1) => mk(self, BinOp::MatVec, x, y, Type::array(Real)),
                            _ => self
                                .elementwise(bop, (x, lt.clone()), (y, rt.clone()), span)
                                .unwrap_or_else(|| fail(self)),
                        };
                    }
                }
                if matches!(lt, Array(_)) || matches!(rt, Array(_)) {
                    return self
                        .elementwise(bop, (x, lt.clone()), (y, rt.clone()), span)
                        .unwrap_or_else(|| fail(self));
                }
                if !arith {
                    return fail(self);
                }
                if lt == Triple && rt == Triple && !matches!(op, BinaryOp::Add | BinaryOp::Sub) {
                    return fail(self);
                }
                let Some(mut t) = Type::arithmetic_join(&lt, &rt) else {
                    return fail(self);
                };
                if op == BinaryOp::Div && t == Int {
                    t = Real; // int / int is real, as in Asymptote
                }
                let x = self.coerce(x, &lt, &t, lspan, "here");
                let y = self.coerce(y, &rt, &t, rspan, "here");
                let operand = t.clone();
                mk_on(self, bop, x, y, &operand, t)
            }
            BinaryOp::IntDiv => {
                if lt == Int && rt == Int {
                    mk_on(self, BinOp::IntDiv, x, y, &Int, Int)
                } else {
                    fail(self)
                }
            }
            BinaryOp::Mod => match (&lt, &rt) {
                (Int, Int) => mk_on(self, BinOp::Mod, x, y, &Int, Int),
                (Int | Real, Int | Real) => {
                    let x = self.coerce(x, &lt, &Real, lspan, "here");
                    let y = self.coerce(y, &rt, &Real, rspan, "here");
                    mk_on(self, BinOp::Mod, x, y, &Real, Real)
                }
                _ => fail(self),
            },
            BinaryOp::Pow => match (&lt, &rt) {
                (Int, Int) => {
                    if let ExKind::Const(Value::Int(n)) = y.kind {
                        if n < 0 {
                            let x = self.coerce(x, &lt, &Real, lspan, "here");
                            let y = self.coerce(y, &rt, &Real, rspan, "here");
                            return mk_on(self, BinOp::Pow, x, y, &Real, Real);
                        }
                    }
                    mk_on(self, BinOp::Pow, x, y, &Int, Int)
                }
                (Int | Real, Int | Real) => {
                    if rt == Int && lt == Real {
                        return mk(self, BinOp::PowInt, x, y, Real);
                    }
                    let x = self.coerce(x, &lt, &Real, lspan, "here");
                    let y = self.coerce(y, &rt, &Real, rspan, "here");
                    mk_on(self, BinOp::Pow, x, y, &Real, Real)
                }
                (Dual | Quat | DualQuat, Int) => mk(self, BinOp::PowInt, x, y, lt.clone()),
                (Dual, Real) => mk(self, BinOp::PowReal, x, y, Dual),
                (Quat | DualQuat, Real) => {
                    let d = err(span, format!("`^` takes an int exponent for {lt}"))
                        .with_note(format!("for a real exponent use pow({lt} x, real t)"));
                    self.diags.push(d);
                    (x, Error)
                }
                _ => fail(self),
            },
            BinaryOp::Lt | BinaryOp::Le | BinaryOp::Gt | BinaryOp::Ge => {
                let bop = match op {
                    BinaryOp::Lt => BinOp::Lt,
                    BinaryOp::Le => BinOp::Le,
                    BinaryOp::Gt => BinOp::Gt,
                    _ => BinOp::Ge,
                };
                match (&lt, &rt) {
                    (Int, Int) => mk_on(self, bop, x, y, &Int, Bool),
                    (String, String) => mk(self, bop, x, y, Bool),
                    (Int | Real, Int | Real) => {
                        let x = self.coerce(x, &lt, &Real, lspan, "in this comparison");
                        let y = self.coerce(y, &rt, &Real, rspan, "in this comparison");
                        mk_on(self, bop, x, y, &Real, Bool)
                    }
                    _ => fail(self),
                }
            }
            BinaryOp::Eq | BinaryOp::Ne => {
                let bop = if op == BinaryOp::Eq {
                    BinOp::Eq
                } else {
                    BinOp::Ne
                };
                if let (Array(_), Array(_)) = (&lt, &rt) {
                    if op == BinaryOp::Eq {
                        return mk(
                            self,
                            BinOp::ElementWise {
                                op: ElemOp::Eq,
                                shape: ElemShape::Both,
                            },
                            x,
                            y,
                            Type::array(Bool),
                        );
                    }
                }
                // References, as in Asymptote: the same instance, or both null.
                if matches!((&lt, &rt), (Struct(_) | Null, Null) | (Null, Struct(_))) {
                    return mk(self, bop, x, y, Bool);
                }
                if lt == rt {
                    return mk_on(self, bop, x, y, &lt, Bool);
                }
                if arith {
                    if let Some(t) = Type::arithmetic_join(&lt, &rt) {
                        let x = self.coerce(x, &lt, &t, lspan, "in this comparison");
                        let y = self.coerce(y, &rt, &t, rspan, "in this comparison");
                        return mk_on(self, bop, x, y, &t, Bool);
                    }
                }
                fail(self)
            }
            BinaryOp::Line | BinaryOp::Curve => {
                let smooth = op == BinaryOp::Curve;
                let two = |t: &Type| matches!(t, Pair | Path);
                let three = |t: &Type| matches!(t, Triple | Path3);
                if two(&lt) && (two(&rt) || rt == Cycle) {
                    mk(
                        self,
                        BinOp::Join {
                            smooth,
                            three_d: false,
                        },
                        x,
                        y,
                        Path,
                    )
                } else if three(&lt) && (three(&rt) || rt == Cycle) {
                    mk(
                        self,
                        BinOp::Join {
                            smooth,
                            three_d: true,
                        },
                        x,
                        y,
                        Path3,
                    )
                } else {
                    fail(self)
                }
            }
            BinaryOp::And | BinaryOp::Or => fail(self),
        }
    }

    fn elementwise(
        &mut self,
        op: BinOp,
        l: (Ex, Type),
        r: (Ex, Type),
        span: Span,
    ) -> Option<(Ex, Type)> {
        let eop = match op {
            BinOp::Add => ElemOp::Add,
            BinOp::Sub => ElemOp::Sub,
            BinOp::Mul => ElemOp::Mul,
            BinOp::Div => ElemOp::Div,
            _ => return None,
        };
        let (x, lt) = l;
        let (y, rt) = r;
        let numeric = |t: &Type| {
            matches!(
                t,
                Type::Int | Type::Real | Type::Dual | Type::Quat | Type::DualQuat
            )
        };
        let (shape, elem) = match (&lt, &rt) {
            (Type::Array(a), Type::Array(b)) if a == b && numeric(a) => {
                (ElemShape::Both, (**a).clone())
            }
            (Type::Array(a), s) if numeric(a) && s.widening_cost(a).is_some() => {
                (ElemShape::ArrayScalar, (**a).clone())
            }
            (s, Type::Array(a)) if numeric(a) && s.widening_cost(a).is_some() => {
                (ElemShape::ScalarArray, (**a).clone())
            }
            _ => return None,
        };
        if elem == Type::Int && op == BinOp::Div {
            return None;
        }
        let (x, y) = match shape {
            ElemShape::Both => (x, y),
            ElemShape::ArrayScalar => {
                let s = y.span;
                (x, self.coerce(y, &rt, &elem, s, "here"))
            }
            ElemShape::ScalarArray => {
                let s = x.span;
                (self.coerce(x, &lt, &elem, s, "here"), y)
            }
        };
        let t = Type::array(elem);
        Some((
            ex(
                ExKind::Binary(
                    BinOp::ElementWise { op: eop, shape },
                    Box::new(x),
                    Box::new(y),
                ),
                span,
            ),
            t,
        ))
    }

    /// Folds an operation on constants (so `2*pi/3` costs nothing at run time). Operations
    /// that would fail are left for run time, which reports them with their span.
    fn fold(&self, e: Ex) -> Ex {
        if let ExKind::Binary(op, a, b) = &e.kind {
            if let (ExKind::Const(x), ExKind::Const(y)) = (&a.kind, &b.kind) {
                let scalar = |v: &Value| {
                    matches!(
                        v,
                        Value::Int(_)
                            | Value::Real(_)
                            | Value::Bool(_)
                            | Value::Dual(_)
                            | Value::Quat(_)
                            | Value::DualQuat(_)
                            | Value::Pair(_)
                            | Value::Triple(_)
                            | Value::Str(_)
                    )
                };
                if scalar(x) && scalar(y) {
                    if let Ok(v) = crate::ops::binary(*op, x.clone(), y.clone()) {
                        return ex(ExKind::Const(v), e.span);
                    }
                }
            }
        }
        e
    }
}

fn negatable(t: &Type) -> bool {
    match t {
        Type::Int
        | Type::Real
        | Type::Dual
        | Type::Quat
        | Type::DualQuat
        | Type::Pair
        | Type::Triple
        | Type::Error => true,
        Type::Array(e) => negatable(e),
        _ => false,
    }
}

fn matrix_rank(t: &Type) -> Option<u32> {
    match t {
        Type::Array(e) if **e == Type::Real => Some(1),
        Type::Array(e) => match &**e {
            Type::Array(r) if **r == Type::Real => Some(2),
            _ => None,
        },
        _ => None,
    }
}
