//! The evaluator: runs the checked program, compiled first into a tree of typed closures
//! (`compile`). Names are already slots, overloads already chosen and widenings explicit, so
//! nothing is looked up by name; numbers and algebra values stay plain or unboxed in [`Value`].
//!
//! Here: the machine, its variables and its stack guard. Apart: the compiler and the closures
//! it makes (`compile`), built-in calls and frame entry (`call`), runtime errors (`error`), the
//! limits and the step clock (`limits`), what operations cost (`cost`), the operators on
//! values (`ops`) and the value stack (`stack`).

mod asy_write;
mod call;
mod compile;
mod cost;
mod error;
mod limits;
mod ops;
mod stack;

use crate::check::ir::{Ex, Place, St};
use crate::progress::{Progress, Stage};
use crate::render::Picture;
use crate::value::Value;
use std::cell::RefCell;
use std::rc::Rc;

use crate::guard::Guard;
pub use crate::guard::InterruptHandle;
pub use compile::census;
pub use error::{RtError, RtErrorData};
use limits::CHECK_EVERY;
pub use limits::{Limits, DEFAULT_MAX_MEMORY};
pub use ops::{binary, convert, field, unary};
use stack::Stack;

/// A shared variable captured by a closure.
pub type Cell = Rc<RefCell<Value>>;

/// A function value.
pub enum Closure {
    /// A user function, compiled, with the cells it captured.
    User {
        code: Rc<compile::Code>,
        captures: Rc<[Cell]>,
    },
    /// An entry of the built-in table (or a host's native function), used as a value.
    Builtin { id: u32, name: Rc<str> },
    /// A built-in with its leading arguments already given (`LineSandwichFormula(A, Θ)`
    /// returns the screw motion of lines about A by Θ as such a value).
    Partial {
        id: u32,
        name: Rc<str>,
        bound: Rc<[Value]>,
    },
}

impl Closure {
    pub fn name(&self) -> &str {
        match self {
            Closure::User { code, .. } => &code.func.name,
            Closure::Builtin { name, .. } | Closure::Partial { name, .. } => name,
        }
    }
}

impl std::fmt::Debug for Closure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "<function {}>", self.name())
    }
}

/// Where `write` goes.
pub enum Output {
    Stdout,
    Buffer(String),
}

/// A host function registered through the embedding API.
pub type NativeFn = Rc<dyn Fn(&[Value]) -> Result<Value, String>>;

/// The running state of an interpreter.
pub struct Machine {
    pub globals: Vec<Value>,
    stack: Stack,
    base: usize,
    captures: Rc<[Cell]>,
    depth: usize,
    steps: u64,
    /// The step count at which the guard is asked next (see [`Machine::charge`]).
    next_check: u64,
    /// The bounds of the current run: interrupt, deadline, memory (see [`Guard`]).
    guard: Guard,
    pub limits: Limits,
    pub output: Output,
    written: usize,
    pub picture: Picture,
    /// Whether `shipout` wrote the picture already (then nothing is written at the end).
    pub shipped: bool,
    /// The global slot of `currentprojection`, which the picture uses at output.
    pub projection_slot: Option<u32>,
    /// The global slots of `currentpicture` (its `keepAspect`) and of `render`.
    pub picture_slot: Option<u32>,
    pub render_slot: Option<u32>,
    /// Where `shipout()` without a name writes.
    pub default_output: std::path::PathBuf,
    /// Where `a.movie()` writes: the `-o` file, or the script's name with `.gif`.
    pub default_movie: std::path::PathBuf,
    /// The pictures `save()` kept, for `restore()`.
    pub saved_pictures: Vec<Picture>,
    /// `digits(n)`: the decimal places `write` rounds every real to.
    pub write_digits: Option<u32>,
    /// The sources read, which `shipout` must not overwrite, and the pictures it wrote.
    pub files: crate::files::SessionFiles,
    /// Host functions, numbered after the static built-ins.
    pub natives: Vec<NativeFn>,
    arg_pool: Vec<Vec<Value>>,
    /// The value of the `return` unwinding to its call.
    returned: compile::Returned,
    /// The stack address below which evaluation moves to a fresh stack segment. Comparing
    /// against it costs a few instructions, where asking `stacker` on every node would cost
    /// a call; it is recomputed at each entry point and on each new segment.
    stack_floor: usize,
    /// Bytes of the stack segments that deep evaluation has added (see [`Machine::grow`]).
    stack_segments: usize,
    /// Steps so far and the stage, for a status line (see [`Progress`]).
    pub progress: Progress,
    /// The dialect `write` prints in, and what the run's Asymptote settings lines asked for.
    pub asy: crate::dialect::AsySettings,
}

impl Default for Machine {
    fn default() -> Self {
        Self::new()
    }
}

impl Machine {
    pub fn new() -> Self {
        let progress = Progress::default();
        let mut picture = Picture::new();
        picture.report_to(progress.clone());
        Machine {
            globals: Vec::new(),
            stack: Stack::new(),
            base: 0,
            captures: Rc::from(Vec::new()),
            depth: 0,
            steps: 0,
            next_check: CHECK_EVERY,
            guard: Guard::default(),
            limits: Limits::default(),
            output: Output::Stdout,
            written: 0,
            picture,
            shipped: false,
            projection_slot: None,
            picture_slot: None,
            render_slot: None,
            default_output: std::path::PathBuf::from("out.png"),
            default_movie: std::path::PathBuf::from("out.gif"),
            saved_pictures: Vec::new(),
            write_digits: None,
            files: crate::files::SessionFiles::default(),
            natives: Vec::new(),
            arg_pool: Vec::new(),
            returned: Default::default(),
            stack_floor: usize::MAX,
            stack_segments: 0,
            progress,
            asy: Default::default(),
        }
    }

    /// Runs top-level statements; globals must already have room for every slot they use.
    pub fn run(&mut self, program: &[St]) -> Result<(), RtError> {
        let program = compile::program(program);
        // The limits apply to each run (and each `eval_top`) afresh.
        self.restart_clock();
        self.written = 0;
        self.stack.clear();
        self.base = 0;
        self.depth = 0;
        self.stack_floor = stack_floor();
        self.progress.set_steps(0);
        self.progress.set_stage(Stage::Running);
        // The checker allows no `break`, `continue` or `return` outside their constructs.
        let result = program(self).map(drop);
        self.progress.set_stage(Stage::Idle);
        result
    }

    /// Evaluates one expression at top level (for the REPL and the embedding API).
    pub fn eval_top(&mut self, e: &Ex) -> Result<Value, RtError> {
        let e = compile::top_expression(e);
        self.restart_clock();
        self.written = 0;
        self.stack.clear();
        self.base = 0;
        self.depth = 0;
        self.stack_floor = stack_floor();
        self.progress.set_steps(0);
        self.progress.set_stage(Stage::Running);
        let result = e(self);
        self.progress.set_stage(Stage::Idle);
        result
    }

    /// Whether the stack is nearly used up here. Each recursive evaluation function asks
    /// first and, if so, runs again through [`Machine::grow`]: deep recursion and long
    /// operator chains grow the stack instead of overflowing it.
    #[inline(always)]
    fn low_on_stack(&self) -> bool {
        stack_address() < self.stack_floor
    }

    /// Runs `f` on a fresh stack segment (if the current one is nearly used up). The
    /// segments are mapped outside the heap, so the allocator does not see them: they are
    /// counted against the memory budget here.
    #[cold]
    #[inline(never)]
    fn grow<T>(&mut self, f: impl FnOnce(&mut Self) -> Result<T, RtError>) -> Result<T, RtError> {
        let segments = self.stack_segments.saturating_add(STACK_GROWTH);
        self.reserve(segments)?;
        self.stack_segments = segments;
        let result = stacker::maybe_grow(STACK_RED_ZONE, STACK_GROWTH, || {
            let saved = std::mem::replace(&mut self.stack_floor, stack_floor());
            let result = f(self);
            self.stack_floor = saved;
            result
        });
        self.stack_segments -= STACK_GROWTH;
        result
    }

    /// Brings the picture up to date with `currentprojection`, `currentpicture` and `render`.
    pub fn sync_picture(&mut self) {
        let globals = &self.globals;
        let global = |slot: Option<u32>| slot.and_then(|s| globals.get(s as usize));
        if let Some(Value::Projection(p)) = global(self.projection_slot) {
            self.picture.projection = **p;
        }
        if let Some(Value::Picture(flags)) = global(self.picture_slot) {
            self.picture.flags = *flags;
        }
        // `render` at its initial -1 is unset: DQ's own view (see `Picture::view`).
        if let Some(Value::Int(r)) = global(self.render_slot) {
            self.picture.render = (*r != -1).then_some(*r);
        }
    }

    /// Prints text as `write` does, within the output limit.
    pub fn print(&mut self, text: &str) -> Result<(), RtError> {
        self.written = self.written.saturating_add(text.len());
        if self.written > self.limits.max_output {
            return Err(RtError::new(format!(
                "output limit reached: more than {} bytes written",
                self.limits.max_output
            )));
        }
        match &mut self.output {
            Output::Stdout => {
                self.progress.before_output(text);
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
            Place::Local(s) => self.stack.get(self.base + s as usize).cloned(),
            Place::Global(s) => self.globals.get(s as usize).cloned(),
            Place::LocalCell(s) => match self.stack.get(self.base + s as usize) {
                Some(Value::Cell(c)) => Some(c.borrow().clone()),
                _ => None,
            },
            Place::Capture(s) => self.captures.get(s as usize).map(|c| c.borrow().clone()),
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
            Place::Local(s) => self.stack.get_mut(self.base + s as usize),
            Place::Global(s) => self.globals.get_mut(s as usize),
            Place::LocalCell(s) => match self.stack.get(self.base + s as usize) {
                Some(Value::Cell(c)) => {
                    *c.borrow_mut() = v;
                    return Ok(());
                }
                _ => None,
            },
            Place::Capture(s) => match self.captures.get(s as usize) {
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
            Place::LocalCell(s) => match self.stack.get(self.base + s as usize) {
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
            Place::LocalCell(s) => self.stack.get_mut(self.base + s as usize),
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

/// When less than this much stack is left, recursion continues on a fresh segment…
pub(crate) const STACK_RED_ZONE: usize = 128 * 1024;
/// …of this size.
pub(crate) const STACK_GROWTH: usize = 4 * 1024 * 1024;

fn index_error(i: i64, len: usize) -> RtError {
    RtError::new(format!(
        "index {i} is out of range for an array of length {len}"
    ))
}
