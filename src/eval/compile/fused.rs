//! Fused statements, for the shapes loops spend their time in: `x = a * b * c` on dual
//! quaternions read and written in place in one closure, and the counting loop
//! `for (…; i < n; ++i)` testing and stepping its counter without a closure for either.

use super::census::made;
use super::operand::Plain;
use super::typed::write_plain;
use super::{Compiler, Flow, StFn};
use crate::algebra::DualQuat;
use crate::check::ir::{BinOp, Ex, ExKind, Place, St, Unboxed};
use crate::eval::ops::{compare, int_arith};
use crate::eval::{compile::not_a, Machine, RtError};
use crate::syntax::ast::Span;
use crate::value::Value;

/// An operand read in place: a constant, or a variable in a slot of the frame or the globals.
#[derive(Clone, Copy)]
enum Leaf<T> {
    Const(T),
    Local(u32),
    Global(u32),
}

impl<T: Plain> Leaf<T> {
    fn of(e: &Ex) -> Option<Leaf<T>> {
        match &e.kind {
            ExKind::Const(v) => T::from_value(v).map(Leaf::Const),
            ExKind::Load(Place::Local(s)) => Some(Leaf::Local(*s)),
            ExKind::Load(Place::Global(s)) => Some(Leaf::Global(*s)),
            _ => None,
        }
    }

    #[inline(always)]
    fn read(self, m: &Machine, span: Span) -> Result<T, RtError> {
        let v = match self {
            Leaf::Const(x) => return Ok(x),
            Leaf::Local(s) => m.stack.get(m.base + s as usize),
            Leaf::Global(s) => m.globals.get(s as usize),
        };
        v.and_then(T::from_value)
            .ok_or_else(|| not_a(T::NAME, span))
    }
}

/// `+`, `-` or `*` of two dual quaternions (the checker unboxes only these).
#[inline(always)]
fn dualquat_apply(op: BinOp, x: DualQuat, y: DualQuat, span: Span) -> Result<DualQuat, RtError> {
    match op {
        BinOp::Add => Ok(x + y),
        BinOp::Sub => Ok(x - y),
        BinOp::Mul => Ok(x * y),
        _ => Err(RtError::new(format!("internal error: {op:?} on dualquat and dualquat")).at(span)),
    }
}

impl Compiler {
    /// `place = a ∘ b ∘ c` (or `a ∘ b`) with dual quaternion variables or constants for
    /// operands, into a plain variable: one closure.
    pub(super) fn fused_dualquat_store(&mut self, place: Place, value: &Ex) -> Option<StFn> {
        if !matches!(place, Place::Local(_) | Place::Global(_)) {
            return None;
        }
        let ExKind::Unboxed(Unboxed::DualQuat, outer, left, c) = &value.kind else {
            return None;
        };
        let (outer, span) = (*outer, value.span);
        let c_at = c.span;
        let c = Leaf::<DualQuat>::of(c)?;
        if let ExKind::Unboxed(Unboxed::DualQuat, inner, a, b) = &left.kind {
            let (inner, inner_span, a_at, b_at) = (*inner, left.span, a.span, b.span);
            let (a, b) = (Leaf::<DualQuat>::of(a)?, Leaf::<DualQuat>::of(b)?);
            made!("fused dualquat store of three");
            return Some(Box::new(move |m| {
                let x = a.read(m, a_at)?;
                let y = b.read(m, b_at)?;
                let z = c.read(m, c_at)?;
                let r = dualquat_apply(inner, x, y, inner_span)?;
                let r = dualquat_apply(outer, r, z, span)?;
                write_plain(m, place, r)?;
                Ok(Flow::Normal)
            }));
        }
        let left_at = left.span;
        let a = Leaf::<DualQuat>::of(left)?;
        made!("fused dualquat store of two");
        Some(Box::new(move |m| {
            let x = a.read(m, left_at)?;
            let z = c.read(m, c_at)?;
            let r = dualquat_apply(outer, x, z, span)?;
            write_plain(m, place, r)?;
            Ok(Flow::Normal)
        }))
    }

    /// `for (init; i ∘ n; ++i) body` with `i` an int variable in a slot and `n` a constant or
    /// a variable: the test and the step are done in the loop itself.
    pub(super) fn fused_counting_loop(
        &mut self,
        init: &[St],
        cond: Option<&Ex>,
        step: &[Ex],
        body: &St,
        span: Span,
    ) -> Option<StFn> {
        let ExKind::Unboxed(Unboxed::Int, test, counter, bound) = &cond?.kind else {
            return None;
        };
        if !test.is_comparison() {
            return None;
        }
        let (ExKind::Load(place @ (Place::Local(_) | Place::Global(_))), [step]) =
            (&counter.kind, step)
        else {
            return None;
        };
        let ExKind::Update {
            place: stepped,
            op: BinOp::Add,
            value: by,
            ..
        } = &step.kind
        else {
            return None;
        };
        let ExKind::Const(Value::Int(by)) = by.kind else {
            return None;
        };
        if stepped != place {
            return None;
        }
        let (place, test, counter_at, bound_at, step_at) =
            (*place, *test, counter.span, bound.span, step.span);
        let counter = Leaf::<i64>::of(counter)?;
        let bound = Leaf::<i64>::of(bound)?;
        let init: Vec<StFn> = init.iter().map(|s| self.statement(s)).collect();
        let body = self.statement(body);
        Some(Box::new(move |m| {
            for s in &init {
                s(m)?;
            }
            loop {
                let i = counter.read(m, counter_at)?;
                let n = bound.read(m, bound_at)?;
                if !compare(test, &i, &n) {
                    break;
                }
                m.tick().map_err(|e| e.at(span))?;
                match body(m)? {
                    Flow::Break => break,
                    Flow::Return => return Ok(Flow::Return),
                    Flow::Normal | Flow::Continue => {}
                }
                // The body may have changed the counter: it is read again.
                let i = counter.read(m, counter_at)?;
                let next = match i.checked_add(by) {
                    Some(next) => next,
                    None => {
                        return Err(RtError::new(
                            int_arith(BinOp::Add, i, by).err().unwrap_or_default(),
                        )
                        .at(step_at))
                    }
                };
                write_plain(m, place, next)?;
            }
            Ok(Flow::Normal)
        }))
    }
}
