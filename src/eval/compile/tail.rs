//! Function bodies compiled for their result. Statements that end in a `return` are compiled
//! as the expression they compute: `if (n < 2) return n; return fib(n - 1) + fib(n - 2);` is
//! the same closure as `return n < 2 ? n : fib(n - 1) + fib(n - 2);`, and statements before
//! a `return` run in sequence before it. A loop with a `return` inside it runs as statements,
//! its `return` leaving the result in the register of the function's type.

use super::census::made;
use super::operand::Plain;
use super::{Compiled, Compiler, Flow, Repr, StFn};
use crate::check::ir::{Ex, Place, St, StKind};
use crate::eval::{Machine, RtError};
use crate::value::Value;

/// A function result type, and how its body yields it.
pub(super) trait Yield: Sized + 'static {
    fn expression(c: &mut Compiler, e: &Ex) -> Compiled<Self>;
    /// The result a `return` inside a loop left.
    fn register(m: &mut Machine) -> Self;
    /// `return;` or the end of the body.
    fn nothing() -> Result<Self, RtError>;
}

impl Yield for Value {
    fn expression(c: &mut Compiler, e: &Ex) -> Compiled<Value> {
        c.value(e)
    }
    fn register(m: &mut Machine) -> Value {
        std::mem::take(&mut m.returned.value)
    }
    fn nothing() -> Result<Value, RtError> {
        Ok(Value::Void)
    }
}

macro_rules! yield_plain {
    ($t:ty, $compile:ident, $register:ident) => {
        impl Yield for $t {
            fn expression(c: &mut Compiler, e: &Ex) -> Compiled<$t> {
                c.$compile(e)
            }
            fn register(m: &mut Machine) -> $t {
                m.returned.$register
            }
            fn nothing() -> Result<$t, RtError> {
                Err(RtError::new(format!(
                    "internal error: {} function ended without a return",
                    <$t as Plain>::NAME
                )))
            }
        }
    };
}
yield_plain!(i64, int, int);
yield_plain!(f64, real, real);
yield_plain!(crate::algebra::DualQuat, dualquat, dualquat);
yield_plain!(bool, bool, bool);

impl Compiler {
    /// Compiles a function body to a closure returning its result.
    pub(super) fn body<T: Yield>(&mut self, body: &[St]) -> Compiled<T> {
        let body: Vec<&St> = body.iter().collect();
        self.tail(&body)
    }

    fn tail<T: Yield>(&mut self, sts: &[&St]) -> Compiled<T> {
        self.nest(|c| c.tail_node(sts))
    }

    fn tail_node<T: Yield>(&mut self, sts: &[&St]) -> Compiled<T> {
        let Some((first, rest)) = sts.split_first() else {
            return Box::new(|_| T::nothing());
        };
        match &first.kind {
            StKind::Return(Some(e)) => {
                made!("tail return");
                return T::expression(self, e);
            }
            StKind::Return(None) => {
                made!("tail return void");
                return Box::new(|_| T::nothing());
            }
            StKind::Block(inner) => {
                let flat: Vec<&St> = inner.iter().chain(rest.iter().copied()).collect();
                return self.tail(&flat);
            }
            StKind::If(cond, then, otherwise) => {
                let then_returns = always_returns(then);
                let then_plain = !has_return(then);
                let (else_returns, else_plain) = match otherwise {
                    Some(o) => (always_returns(o), !has_return(o)),
                    None => (false, true),
                };
                // The statements after the `if` follow one branch only, so nothing is
                // compiled twice.
                if then_returns && (else_returns || else_plain) || then_plain && else_returns {
                    made!("tail conditional");
                    let cond = self.bool(cond);
                    let mut then_path: Vec<&St> = vec![then];
                    let mut else_path: Vec<&St> = otherwise.iter().map(|o| &**o).collect();
                    if then_returns {
                        else_path.extend(rest);
                    } else {
                        then_path.extend(rest);
                    }
                    let (then, otherwise) = (self.tail(&then_path), self.tail(&else_path));
                    return Box::new(move |m| if cond(m)? { then(m) } else { otherwise(m) });
                }
            }
            // `int a = …;` then the rest: one closure, without a statement's closure and
            // the sequence's loop between them (a function's locals cost no more than its
            // arguments).
            StKind::Declare(Place::Local(slot), init) => {
                let repr = Repr::of(init);
                if repr != Repr::Value {
                    made!("tail declare plain");
                }
                // `int a = f(n - 1);`: the call inside the declaration's closure.
                if repr == Repr::Int {
                    if let Some(call) = self.call_one_int(init) {
                        made!("tail declare call");
                        let (slot, after) = (*slot as usize, self.tail::<T>(rest));
                        return Box::new(move |m| {
                            let x: i64 = call.run(m)?;
                            write_local(m, slot, x)?;
                            after(m)
                        });
                    }
                }
                match repr {
                    Repr::Int => {
                        let init = self.int(init);
                        return then_local(*slot, init, self.tail(rest));
                    }
                    Repr::Real => {
                        let init = self.real(init);
                        return then_local(*slot, init, self.tail(rest));
                    }
                    Repr::DualQuat => {
                        let init = self.dualquat(init);
                        return then_local(*slot, init, self.tail(rest));
                    }
                    Repr::Bool => {
                        let init = self.bool(init);
                        return then_local(*slot, init, self.tail(rest));
                    }
                    Repr::Value => {}
                }
            }
            _ => {}
        }
        // A run of statements with no `return` in them, then the rest.
        let plain = sts
            .iter()
            .take_while(|st| !has_return(st) && !declares_plain_local(st))
            .count();
        if plain > 0 {
            made!("tail sequence");
            // They end normally (no `return`, and no `break` or `continue` outside a loop).
            let before: Vec<StFn> = sts[..plain].iter().map(|st| self.statement(st)).collect();
            let after = self.tail(&sts[plain..]);
            return Box::new(move |m| {
                for st in &before {
                    st(m)?;
                }
                after(m)
            });
        }
        // A `return` inside a loop (or a branch these shapes do not cover): statements, the
        // result read from the register.
        made!("tail statements");
        let block = self.sequence(sts);
        Box::new(move |m| match block(m)? {
            Flow::Return => Ok(T::register(m)),
            _ => T::nothing(),
        })
    }

    fn sequence(&mut self, sts: &[&St]) -> StFn {
        let mut run: Vec<StFn> = sts.iter().map(|st| self.statement(st)).collect();
        if run.len() == 1 {
            return run.remove(0);
        }
        Box::new(move |m| {
            for st in &run {
                match st(m)? {
                    Flow::Normal => {}
                    flow => return Ok(flow),
                }
            }
            Ok(Flow::Normal)
        })
    }
}

/// Writes `init`'s value into the local `slot`, then runs `after`.
fn then_local<P: Plain, T: 'static>(
    slot: u32,
    init: Compiled<P>,
    after: Compiled<T>,
) -> Compiled<T> {
    let slot = slot as usize;
    Box::new(move |m| {
        let x = init(m)?;
        write_local(m, slot, x)?;
        after(m)
    })
}

#[inline(always)]
fn write_local<P: Plain>(m: &mut Machine, slot: usize, x: P) -> Result<(), RtError> {
    match m.frames.stack.get_mut(m.frames.base + slot) {
        Some(place) => {
            P::write(place, x);
            Ok(())
        }
        None => Err(RtError::new("internal error: variable slot out of range")),
    }
}

/// Whether `st` declares a local of a plain type, which [`Compiler::tail_node`] runs inside
/// the closure of what follows it.
fn declares_plain_local(st: &St) -> bool {
    matches!(&st.kind, StKind::Declare(Place::Local(_), init) if Repr::of(init) != Repr::Value)
}

/// Whether every way through `st` ends in a `return`.
fn always_returns(st: &St) -> bool {
    match &st.kind {
        StKind::Return(_) => true,
        StKind::Block(body) => body.iter().any(always_returns),
        StKind::If(_, then, Some(otherwise)) => always_returns(then) && always_returns(otherwise),
        _ => false,
    }
}

/// Whether a `return` is anywhere in `st` (outside nested functions, which are expressions).
fn has_return(st: &St) -> bool {
    let mut pending = vec![st];
    while let Some(st) = pending.pop() {
        match &st.kind {
            StKind::Return(_) => return true,
            StKind::Block(body) => pending.extend(body),
            StKind::If(_, then, otherwise) => {
                pending.push(then);
                pending.extend(otherwise.as_deref());
            }
            StKind::While(_, body) | StKind::DoWhile(body, _) => pending.push(body),
            StKind::For { init, body, .. } => {
                pending.extend(init);
                pending.push(body);
            }
            StKind::ForEach { body, .. } => pending.push(body),
            StKind::Expr(_) | StKind::Declare(..) | StKind::Break | StKind::Continue => {}
        }
    }
    false
}
