//! Statements compiled to closures that say where control goes next ([`Flow`]): blocks,
//! conditionals, the loops (each iteration charged one step), `return` into the register of
//! its function's type.

use super::census::made;
use super::operand::Plain;
use super::typed::write_plain;
use super::{Compiled, Compiler, Flow, Repr, StFn};
use crate::check::ir::{Ex, ExKind, Place, St, StKind};
use crate::eval::RtError;
use crate::value::Value;

impl Compiler {
    /// Statements in order; the first that does not end normally ends the block.
    pub(super) fn block(&mut self, body: &[St]) -> StFn {
        let mut body: Vec<StFn> = body.iter().map(|st| self.statement(st)).collect();
        match body.len() {
            0 => Box::new(|_| Ok(Flow::Normal)),
            1 => body.remove(0),
            2 => {
                let (second, first) = (body.remove(1), body.remove(0));
                Box::new(move |m| match first(m)? {
                    Flow::Normal => second(m),
                    flow => Ok(flow),
                })
            }
            _ => Box::new(move |m| {
                for st in &body {
                    match st(m)? {
                        Flow::Normal => {}
                        flow => return Ok(flow),
                    }
                }
                Ok(Flow::Normal)
            }),
        }
    }

    pub(super) fn statement(&mut self, st: &St) -> StFn {
        self.nest(|c| c.statement_node(st))
    }

    fn statement_node(&mut self, st: &St) -> StFn {
        let span = st.span;
        match &st.kind {
            StKind::Expr(e) => {
                made!("statement Expr");
                self.discard(e)
            }
            StKind::Declare(place, init) => {
                made!("statement Declare");
                self.declare(*place, init)
            }
            StKind::Block(body) => {
                made!("statement Block");
                self.block(body)
            }
            StKind::If(cond, then, otherwise) => {
                made!("statement If");
                let (cond, then) = (self.bool(cond), self.statement(then));
                match otherwise {
                    Some(o) => {
                        let o = self.statement(o);
                        Box::new(move |m| if cond(m)? { then(m) } else { o(m) })
                    }
                    None => Box::new(move |m| if cond(m)? { then(m) } else { Ok(Flow::Normal) }),
                }
            }
            StKind::While(cond, body) => {
                made!("statement While");
                let (cond, body) = (self.bool(cond), self.statement(body));
                Box::new(move |m| {
                    while cond(m)? {
                        m.tick().map_err(|e| e.at(span))?;
                        match body(m)? {
                            Flow::Break => break,
                            Flow::Return => return Ok(Flow::Return),
                            Flow::Normal | Flow::Continue => {}
                        }
                    }
                    Ok(Flow::Normal)
                })
            }
            StKind::DoWhile(body, cond) => {
                made!("statement DoWhile");
                let (body, cond) = (self.statement(body), self.bool(cond));
                Box::new(move |m| {
                    loop {
                        m.tick().map_err(|e| e.at(span))?;
                        match body(m)? {
                            Flow::Break => break,
                            Flow::Return => return Ok(Flow::Return),
                            Flow::Normal | Flow::Continue => {}
                        }
                        if !cond(m)? {
                            break;
                        }
                    }
                    Ok(Flow::Normal)
                })
            }
            StKind::For {
                init,
                cond,
                step,
                body,
            } => {
                if let Some(fused) = self.fused_counting_loop(init, cond.as_ref(), step, body, span)
                {
                    made!("fused counting loop");
                    return fused;
                }
                made!("statement For");
                let init: Vec<StFn> = init.iter().map(|s| self.statement(s)).collect();
                let cond = cond.as_ref().map(|c| self.bool(c));
                let step = self.steps(step);
                let body = self.statement(body);
                Box::new(move |m| {
                    for s in &init {
                        s(m)?;
                    }
                    loop {
                        if let Some(c) = &cond {
                            if !c(m)? {
                                break;
                            }
                        }
                        m.tick().map_err(|e| e.at(span))?;
                        match body(m)? {
                            Flow::Break => break,
                            Flow::Return => return Ok(Flow::Return),
                            Flow::Normal | Flow::Continue => {}
                        }
                        step(m)?;
                    }
                    Ok(Flow::Normal)
                })
            }
            StKind::ForEach { var, array, body } => {
                made!("statement ForEach");
                let (var, array_span) = (*var, array.span);
                let (array, body) = (self.value(array), self.statement(body));
                Box::new(move |m| {
                    let Value::Array(items) = array(m)? else {
                        return Err(RtError::new("internal error: for-each over a non-array")
                            .at(array_span));
                    };
                    let mut i = 0;
                    loop {
                        let item = match items.borrow().get(i) {
                            Some(v) => v.clone(),
                            None => break,
                        };
                        i += 1;
                        m.tick().map_err(|e| e.at(span))?;
                        m.declare(var, item)?;
                        match body(m)? {
                            Flow::Break => break,
                            Flow::Return => return Ok(Flow::Return),
                            Flow::Normal | Flow::Continue => {}
                        }
                    }
                    Ok(Flow::Normal)
                })
            }
            StKind::Break => {
                made!("statement Break");
                Box::new(|_| Ok(Flow::Break))
            }
            StKind::Continue => {
                made!("statement Continue");
                Box::new(|_| Ok(Flow::Continue))
            }
            StKind::Return(e) => {
                made!("statement Return");
                self.return_statement(e.as_ref())
            }
        }
    }

    /// A `for` loop's steps, as one closure.
    fn steps(&mut self, step: &[Ex]) -> StFn {
        let mut step: Vec<StFn> = step.iter().map(|e| self.discard(e)).collect();
        match step.len() {
            0 => Box::new(|_| Ok(Flow::Normal)),
            1 => step.remove(0),
            _ => Box::new(move |m| {
                for s in &step {
                    s(m)?;
                }
                Ok(Flow::Normal)
            }),
        }
    }

    /// `return e;`: its value into the register of the function's result type.
    fn return_statement(&mut self, e: Option<&Ex>) -> StFn {
        let Some(e) = e else {
            made!("return_statement Void");
            return Box::new(|m| {
                m.returned.value = Value::Void;
                Ok(Flow::Return)
            });
        };
        match self.ret {
            Repr::Int => {
                made!("return_statement Int");
                let f = self.int(e);
                Box::new(move |m| {
                    m.returned.int = f(m)?;
                    Ok(Flow::Return)
                })
            }
            Repr::Real => {
                made!("return_statement Real");
                let f = self.real(e);
                Box::new(move |m| {
                    m.returned.real = f(m)?;
                    Ok(Flow::Return)
                })
            }
            Repr::DualQuat => {
                made!("return_statement DualQuat");
                let f = self.dualquat(e);
                Box::new(move |m| {
                    m.returned.dualquat = f(m)?;
                    Ok(Flow::Return)
                })
            }
            Repr::Bool => {
                made!("return_statement Bool");
                let f = self.bool(e);
                Box::new(move |m| {
                    m.returned.bool = f(m)?;
                    Ok(Flow::Return)
                })
            }
            Repr::Value => {
                made!("return_statement Value");
                let f = self.value(e);
                Box::new(move |m| {
                    m.returned.value = f(m)?;
                    Ok(Flow::Return)
                })
            }
        }
    }

    /// An expression evaluated for its effect: a store keeps no copy of what it stored, and a
    /// plain one writes its slot in place (`x = a * b * c`, `++i`).
    fn discard(&mut self, e: &Ex) -> StFn {
        if let ExKind::Store(place, value) = &e.kind {
            let place = *place;
            return match Repr::of(value) {
                Repr::Int => self.store_plain(place, |c| c.int(value)),
                Repr::Real => self.store_plain(place, |c| c.real(value)),
                Repr::DualQuat => match self.fused_dualquat_store(place, value) {
                    Some(fused) => {
                        made!("fused dualquat store");
                        fused
                    }
                    None => self.store_plain(place, |c| c.dualquat(value)),
                },
                Repr::Bool => self.store_plain(place, |c| c.bool(value)),
                Repr::Value => {
                    made!("store value");
                    let f = self.value(value);
                    Box::new(move |m| {
                        let v = f(m)?;
                        m.store(place, v)?;
                        Ok(Flow::Normal)
                    })
                }
            };
        }
        if let Some(fused) = self.store_index_in_slot(e).or_else(|| self.push_in_slot(e)) {
            made!("index store or push");
            return fused;
        }
        match Repr::of(e) {
            Repr::Int => ignore(self.int(e)),
            Repr::Real => ignore(self.real(e)),
            Repr::DualQuat => ignore(self.dualquat(e)),
            Repr::Bool => ignore(self.bool(e)),
            Repr::Value => ignore(self.value(e)),
        }
    }

    fn store_plain<T: Plain>(
        &mut self,
        place: Place,
        value: impl FnOnce(&mut Self) -> Compiled<T>,
    ) -> StFn {
        made!("store plain");
        let f = value(self);
        Box::new(move |m| {
            let x = f(m)?;
            write_plain(m, place, x)?;
            Ok(Flow::Normal)
        })
    }

    /// Initialises a fresh variable (a captured one gets a new cell each time).
    fn declare(&mut self, place: Place, init: &Ex) -> StFn {
        if matches!(place, Place::Local(_) | Place::Global(_)) {
            match Repr::of(init) {
                Repr::Int => return self.store_plain(place, |c| c.int(init)),
                Repr::Real => return self.store_plain(place, |c| c.real(init)),
                Repr::DualQuat => return self.store_plain(place, |c| c.dualquat(init)),
                Repr::Bool => return self.store_plain(place, |c| c.bool(init)),
                Repr::Value => {}
            }
        }
        made!("declare value");
        let f = self.value(init);
        Box::new(move |m| {
            let v = f(m)?;
            m.declare(place, v)?;
            Ok(Flow::Normal)
        })
    }
}

fn ignore<T: 'static>(f: Compiled<T>) -> StFn {
    Box::new(move |m| f(m).map(|_| Flow::Normal))
}
