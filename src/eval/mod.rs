//! The evaluator: runs the checked program, compiled first into a tree of typed closures
//! (`compile`). Names are already slots, overloads already chosen and widenings explicit, so
//! nothing is looked up by name; numbers and algebra values stay plain or unboxed in [`Value`].
//!
//! Here: the machine (its globals, and the parts it is made of), its variables and its stack
//! guard. Apart: the compiler and the closures it makes (`compile`), built-in calls and frame
//! entry (`call`), the call frames (`frames`), the budget with the step clock (`budget`), what
//! operations cost (`cost`), the value stack (`stack`), and the machine as built-ins see it
//! (`runtime`, implementing [`crate::runtime::Runtime`]). The operators on values are
//! [`crate::ops`], the host parts [`crate::runtime::Host`]: below this module, shared with the
//! checker and the library.

mod asy_write;
mod budget;
mod call;
mod compile;
mod cost;
mod frames;
mod runtime;
mod stack;

use crate::check::ir::{Ex, Place, St};
use crate::progress::Stage;
use crate::value::Value;
pub use crate::value::{Cell, Closure};
use std::cell::RefCell;
use std::rc::Rc;

pub use crate::guard::InterruptHandle;
pub use crate::ops::{binary, convert, field, unary};
use crate::runtime::{Host, Library};
pub use crate::runtime::{NativeFn, Output, RtError, RtErrorData};
pub use budget::Budget;
pub use budget::{Limits, DEFAULT_MAX_MEMORY};
pub use compile::census;
use frames::Frames;

/// The running state of an interpreter: the globals, the call frames, the budget of the run
/// and its host parts, and the library it calls.
pub struct Machine {
    pub globals: Vec<Value>,
    /// The value stack and the current call's frame on it.
    frames: Frames,
    /// Steps, the guard and the limits of the run.
    pub budget: Budget,
    /// The host parts: output, picture, files, host functions, settings, status line.
    pub host: Host,
    /// The table of built-ins, which `CallBuiltin` ids index.
    pub library: &'static Library,
    arg_pool: Vec<Vec<Value>>,
    /// The value of the `return` unwinding to its call.
    returned: compile::Returned,
}

impl Machine {
    /// A machine that calls the built-ins of `library`.
    pub fn new(library: &'static Library) -> Self {
        Machine {
            globals: Vec::new(),
            frames: Frames::default(),
            budget: Budget::default(),
            host: Host::default(),
            library,
            arg_pool: Vec::new(),
            returned: Default::default(),
        }
    }

    /// Runs top-level statements; globals must already have room for every slot they use.
    pub fn run(&mut self, program: &[St]) -> Result<(), RtError> {
        let program = compile::program(program);
        // The limits apply to each run (and each `eval_top`) afresh.
        self.restart_clock();
        self.budget.written = 0;
        self.frames.stack.clear();
        self.frames.base = 0;
        self.frames.depth = 0;
        self.frames.stack_floor = stack_floor();
        self.host.progress.set_steps(0);
        self.host.progress.set_stage(Stage::Running);
        // The checker allows no `break`, `continue` or `return` outside their constructs.
        let result = program(self).map(drop);
        self.host.progress.set_stage(Stage::Idle);
        result
    }

    /// Evaluates one expression at top level (for the REPL and the embedding API).
    pub fn eval_top(&mut self, e: &Ex) -> Result<Value, RtError> {
        let e = compile::top_expression(e);
        self.restart_clock();
        self.budget.written = 0;
        self.frames.stack.clear();
        self.frames.base = 0;
        self.frames.depth = 0;
        self.frames.stack_floor = stack_floor();
        self.host.progress.set_steps(0);
        self.host.progress.set_stage(Stage::Running);
        let result = e(self);
        self.host.progress.set_stage(Stage::Idle);
        result
    }

    /// Whether the stack is nearly used up here. Each recursive evaluation function asks
    /// first and, if so, runs again through [`Machine::grow`]: deep recursion and long
    /// operator chains grow the stack instead of overflowing it.
    #[inline(always)]
    fn low_on_stack(&self) -> bool {
        stack_address() < self.frames.stack_floor
    }

    /// Runs `f` on a fresh stack segment (if the current one is nearly used up). The
    /// segments are mapped outside the heap, so the allocator does not see them: they are
    /// counted against the memory budget here.
    #[cold]
    #[inline(never)]
    fn grow<T>(&mut self, f: impl FnOnce(&mut Self) -> Result<T, RtError>) -> Result<T, RtError> {
        let segments = self.frames.stack_segments.saturating_add(STACK_GROWTH);
        self.reserve(segments)?;
        self.frames.stack_segments = segments;
        let result = stacker::maybe_grow(STACK_RED_ZONE, STACK_GROWTH, || {
            let saved = std::mem::replace(&mut self.frames.stack_floor, stack_floor());
            let result = f(self);
            self.frames.stack_floor = saved;
            result
        });
        self.frames.stack_segments -= STACK_GROWTH;
        result
    }

    /// Brings the picture up to date with `currentprojection`, `currentpicture` and `render`.
    pub fn sync_picture(&mut self) {
        let globals = &self.globals;
        let global = |slot: Option<u32>| slot.and_then(|s| globals.get(s as usize));
        if let Some(Value::Projection(p)) = global(self.host.projection_slot) {
            self.host.picture.projection = **p;
        }
        if let Some(Value::Picture(flags)) = global(self.host.picture_slot) {
            self.host.picture.flags = *flags;
        }
        // `render` at its initial -1 is unset: DQ's own view (see `Picture::view`).
        if let Some(Value::Int(r)) = global(self.host.render_slot) {
            self.host.picture.render = (*r != -1).then_some(*r);
        }
    }

    /// Prints text as `write` does, within the output limit.
    pub fn print(&mut self, text: &str) -> Result<(), RtError> {
        self.budget.written = self.budget.written.saturating_add(text.len());
        if self.budget.written > self.budget.limits.max_output {
            return Err(RtError::new(format!(
                "output limit reached: more than {} bytes written",
                self.budget.limits.max_output
            )));
        }
        match &mut self.host.output {
            Output::Stdout => {
                self.host.progress.before_output(text);
                // A closed pipe or a full disk stops the run; the `dq` command tells which
                // (see `crate::stdout`).
                crate::stdout::write(text).map_err(RtError::new)?;
            }
            Output::Buffer(b) => b.push_str(text),
        }
        Ok(())
    }

    #[inline]
    fn load(&self, place: Place) -> Result<Value, RtError> {
        let v = match place {
            Place::Local(s) => self
                .frames
                .stack
                .get(self.frames.base + s as usize)
                .cloned(),
            Place::Global(s) => self.globals.get(s as usize).cloned(),
            Place::LocalCell(s) => match self.frames.stack.get(self.frames.base + s as usize) {
                Some(Value::Cell(c)) => Some(c.borrow().clone()),
                _ => None,
            },
            Place::Capture(s) => self
                .frames
                .captures
                .get(s as usize)
                .map(|c| c.borrow().clone()),
            Place::GlobalCell(s) => match self.globals.get(s as usize) {
                Some(Value::Cell(c)) => Some(c.borrow().clone()),
                _ => None,
            },
        };
        v.ok_or_else(|| RtError::new("internal error: variable slot out of range"))
    }

    #[inline]
    fn store(&mut self, place: Place, v: Value) -> Result<(), RtError> {
        let slot = match place {
            Place::Local(s) => self.frames.stack.get_mut(self.frames.base + s as usize),
            Place::Global(s) => self.globals.get_mut(s as usize),
            Place::LocalCell(s) => match self.frames.stack.get(self.frames.base + s as usize) {
                Some(Value::Cell(c)) => {
                    *c.borrow_mut() = v;
                    return Ok(());
                }
                _ => None,
            },
            Place::Capture(s) => match self.frames.captures.get(s as usize) {
                Some(c) => {
                    *c.borrow_mut() = v;
                    return Ok(());
                }
                None => None,
            },
            Place::GlobalCell(s) => match self.globals.get(s as usize) {
                Some(Value::Cell(c)) => {
                    *c.borrow_mut() = v;
                    return Ok(());
                }
                _ => None,
            },
        };
        match slot {
            Some(slot) => {
                *slot = v;
                Ok(())
            }
            None => Err(RtError::new("internal error: variable slot out of range")),
        }
    }

    /// The cell behind a captured place, for building a closure.
    fn cell(&self, place: Place) -> Result<Cell, RtError> {
        match place {
            Place::LocalCell(s) => match self.frames.stack.get(self.frames.base + s as usize) {
                Some(Value::Cell(c)) => Ok(c.clone()),
                _ => Err(RtError::new(
                    "internal error: captured variable is not a cell",
                )),
            },
            Place::GlobalCell(s) => match self.globals.get(s as usize) {
                Some(Value::Cell(c)) => Ok(c.clone()),
                _ => Err(RtError::new(
                    "internal error: captured variable is not a cell",
                )),
            },
            Place::Capture(s) => self
                .frames
                .captures
                .get(s as usize)
                .cloned()
                .ok_or_else(|| RtError::new("internal error: capture out of range")),
            _ => Err(RtError::new("internal error: capturing a plain slot")),
        }
    }

    /// Initialises a variable: a captured one gets a new cell each time its declaration runs,
    /// so that closures made in different iterations of a loop hold different variables.
    fn declare(&mut self, place: Place, v: Value) -> Result<(), RtError> {
        let slot = match place {
            Place::LocalCell(s) => self.frames.stack.get_mut(self.frames.base + s as usize),
            Place::GlobalCell(s) => self.globals.get_mut(s as usize),
            _ => return self.store(place, v),
        };
        match slot {
            Some(slot) => {
                *slot = Value::Cell(Rc::new(RefCell::new(v)));
                Ok(())
            }
            None => Err(RtError::new("internal error: variable slot out of range")),
        }
    }
}

/// An address in the current stack frame.
#[inline(always)]
fn stack_address() -> usize {
    let marker = 0u8;
    std::hint::black_box(&marker) as *const u8 as usize
}

/// The lowest address evaluation may reach on this segment before growing: the segment's
/// limit plus the red zone. Where the limit is unknown, the maximum, so that every guard asks
/// `stacker`.
fn stack_floor() -> usize {
    match stacker::remaining_stack() {
        Some(left) => stack_address()
            .saturating_sub(left)
            .saturating_add(STACK_RED_ZONE),
        None => usize::MAX,
    }
}

pub(crate) use crate::guard::{STACK_GROWTH, STACK_RED_ZONE};

fn index_error(i: i64, len: usize) -> RtError {
    RtError::new(format!(
        "index {i} is out of range for an array of length {len}"
    ))
}
