//! Fused statements, for the shapes loops spend their time in: `x = a * b * c` on dual
//! quaternions read and written in place in one closure, and the counting loop
//! `for (…; i < n; ++i)` testing and stepping its counter without a closure for either.

use super::census::made;
use super::operand::{Plain, Src, G, K, L};
use super::typed::write_plain;
use super::{Compiler, Flow, StFn};
use crate::algebra::DualQuat;
use crate::check::ir::{BinOp, Ex, ExKind, Place, St, Unboxed};
use crate::eval::{compile::not_a, Machine, RtError};
use crate::ops::{compare, int_arith};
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
            Leaf::Local(s) => m.frames.stack.get(m.frames.base + s as usize),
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
        let (test, counter_at, bound_at, step_at) = (*test, counter.span, bound.span, step.span);
        let bound = Leaf::<i64>::of(bound)?;
        let init: Vec<StFn> = init.iter().map(|s| self.statement(s)).collect();
        let body = self.statement(body);
        let shape = CountingLoop {
            init,
            test,
            by,
            body,
            span,
            counter_at,
            step_at,
        };
        // One loop for each kind of counter slot and bound, so that the reads inline.
        Some(match (*place, bound) {
            (Place::Local(s), Leaf::Const(n)) => shape.run(Counter::<true>(s), K(n)),
            (Place::Local(s), Leaf::Local(t)) => shape.run(Counter::<true>(s), L(t, bound_at)),
            (Place::Local(s), Leaf::Global(t)) => shape.run(Counter::<true>(s), G(t, bound_at)),
            (Place::Global(s), Leaf::Const(n)) => shape.run(Counter::<false>(s), K(n)),
            (Place::Global(s), Leaf::Local(t)) => shape.run(Counter::<false>(s), L(t, bound_at)),
            (Place::Global(s), Leaf::Global(t)) => shape.run(Counter::<false>(s), G(t, bound_at)),
            _ => return None,
        })
    }
}

/// A counting loop's counter: an int in a frame slot (`LOCAL`) or a global one.
struct Counter<const LOCAL: bool>(u32);

impl<const LOCAL: bool> Counter<LOCAL> {
    #[inline(always)]
    fn slot<'m>(&self, m: &'m mut Machine) -> Option<&'m mut Value> {
        if LOCAL {
            m.frames.stack.get_mut(m.frames.base + self.0 as usize)
        } else {
            m.globals.get_mut(self.0 as usize)
        }
    }
}

/// The parts of `for (init; i ∘ n; i += by) body` other than the counter and the bound.
struct CountingLoop {
    init: Vec<StFn>,
    test: BinOp,
    by: i64,
    body: StFn,
    span: Span,
    counter_at: Span,
    step_at: Span,
}

impl CountingLoop {
    fn run<const LOCAL: bool, B: Src<i64>>(self, counter: Counter<LOCAL>, bound: B) -> StFn {
        let CountingLoop {
            init,
            test,
            by,
            body,
            span,
            counter_at,
            step_at,
        } = self;
        Box::new(move |m| {
            for s in &init {
                s(m)?;
            }
            loop {
                let i = match counter.slot(m) {
                    Some(Value::Int(i)) => *i,
                    _ => return Err(not_a("an int", counter_at)),
                };
                let n = bound.get(m)?;
                if !compare(test, &i, &n) {
                    break;
                }
                m.tick().map_err(|e| e.at(span))?;
                match body(m)? {
                    Flow::Break => break,
                    Flow::Return => return Ok(Flow::Return),
                    Flow::Normal | Flow::Continue => {}
                }
                // The body may have changed the counter: it is read again, and stepped in
                // its slot.
                match counter.slot(m) {
                    Some(Value::Int(i)) => match i.checked_add(by) {
                        Some(next) => *i = next,
                        None => {
                            let message = int_arith(BinOp::Add, *i, by).err().unwrap_or_default();
                            return Err(RtError::new(message).at(step_at));
                        }
                    },
                    _ => return Err(not_a("an int", counter_at)),
                }
            }
            Ok(Flow::Normal)
        })
    }
}
