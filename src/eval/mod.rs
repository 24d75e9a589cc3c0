//! The evaluator: walks the checked program. Names are already slots, overloads already
//! chosen and widenings explicit, so the inner loop does no lookups by name; numbers and
//! algebra values stay unboxed in [`Value`].

mod cost;
mod ops;
mod stack;

use crate::algebra::DualQuat;
use crate::check::ir::{BinOp, Conversion, Ex, ExKind, FunctionIr, Place, St, StKind, Unboxed};
use crate::progress::{Progress, Stage};
use crate::render::Picture;
use crate::syntax::ast::Span;
use crate::types::Type;
use crate::value::Value;
use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use crate::guard::Guard;
pub use crate::guard::InterruptHandle;
pub use ops::{binary, convert, field, unary};
use ops::{compare, int_arith, real_arith};
use stack::Stack;

/// A shared variable captured by a closure.
pub type Cell = Rc<RefCell<Value>>;

/// A function value.
pub enum Closure {
    User {
        func: Rc<FunctionIr>,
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
            Closure::User { func, .. } => &func.name,
            Closure::Builtin { name, .. } | Closure::Partial { name, .. } => name,
        }
    }
}

impl std::fmt::Debug for Closure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "<function {}>", self.name())
    }
}

/// A runtime error: where it happened and the call sites that led there.
///
/// Boxed, so that the evaluator's `Result<i64, RtError>` and `Result<f64, RtError>` fit in
/// two registers: errors are rare, results are not.
#[derive(Clone, Debug, PartialEq)]
pub struct RtError(Box<RtErrorData>);

/// The contents of an [`RtError`], reached through `Deref`.
#[derive(Clone, Debug, PartialEq)]
pub struct RtErrorData {
    pub message: String,
    pub span: Option<Span>,
    /// Call sites, innermost first.
    pub trace: Vec<Span>,
}

impl std::ops::Deref for RtError {
    type Target = RtErrorData;
    fn deref(&self) -> &RtErrorData {
        &self.0
    }
}

impl std::ops::DerefMut for RtError {
    fn deref_mut(&mut self) -> &mut RtErrorData {
        &mut self.0
    }
}

impl RtError {
    #[cold]
    pub fn new(message: impl Into<String>) -> Self {
        RtError(Box::new(RtErrorData {
            message: message.into(),
            span: None,
            trace: Vec::new(),
        }))
    }
    pub fn into_data(self) -> RtErrorData {
        *self.0
    }
    pub fn at(mut self, span: Span) -> Self {
        if self.0.span.is_none() {
            self.0.span = Some(span);
        }
        self
    }
}

impl From<crate::algebra::AlgebraError> for RtError {
    fn from(e: crate::algebra::AlgebraError) -> Self {
        RtError::new(e.to_string())
    }
}

impl From<String> for RtError {
    fn from(message: String) -> Self {
        RtError::new(message)
    }
}

/// How often (in steps) the evaluator asks its [`Guard`].
const CHECK_EVERY: u64 = 1024;

/// The default memory budget of a run: with the interpreter's own needs it keeps a run
/// under 1 GiB.
pub const DEFAULT_MAX_MEMORY: usize = 512 << 20;

/// Bounds that end a runaway script with a clear error.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Loop iterations plus calls, and built-ins' work in proportion to its cost.
    pub max_steps: Option<u64>,
    /// The most bytes a run may hold (see [`crate::metered`]): `None` for no bound.
    pub max_memory: Option<usize>,
    pub max_call_depth: usize,
    pub max_array_len: usize,
    /// Bytes that `write` may print.
    pub max_output: usize,
    pub timeout: Option<Duration>,
    /// Pictures `shipout` may write in one run.
    pub max_files: usize,
    /// Bytes of one script or import (which must be a regular file).
    pub max_source: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_steps: None,
            max_memory: Some(DEFAULT_MAX_MEMORY),
            max_call_depth: 10_000,
            max_array_len: 100_000_000,
            max_output: usize::MAX,
            timeout: None,
            max_files: crate::files::DEFAULT_MAX_FILES,
            max_source: crate::files::DEFAULT_MAX_SOURCE,
        }
    }
}

/// Where `write` goes.
pub enum Output {
    Stdout,
    Buffer(String),
}

/// A host function registered through the embedding API.
pub type NativeFn = Rc<dyn Fn(&[Value]) -> Result<Value, String>>;

enum Flow {
    Normal,
    Break,
    Continue,
    Return(Value),
}

/// An operand of an unboxed operation: a constant or a plain variable is read in place, a
/// call made directly; anything else is evaluated by `$node` (out of line, so that the leaves
/// inline).
macro_rules! unboxed_leaf {
    ($m:ident, $e:ident, $variant:ident, $node:ident) => {
        match &$e.kind {
            ExKind::Const(Value::$variant(x)) => Ok(*x),
            ExKind::Load(p) => match $m.peek(*p) {
                Some(Value::$variant(x)) => Ok(*x),
                _ => $m.$node($e),
            },
            ExKind::CallValue { callee, args } => $m.call_plain(callee, args, $e.span),
            _ => $m.$node($e),
        }
    };
}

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
    /// Where `shipout()` without a name writes.
    pub default_output: std::path::PathBuf,
    /// The sources read, which `shipout` must not overwrite, and the pictures it wrote.
    pub files: crate::files::SessionFiles,
    /// Host functions, numbered after the static built-ins.
    pub natives: Vec<NativeFn>,
    arg_pool: Vec<Vec<Value>>,
    /// The stack address below which evaluation moves to a fresh stack segment. Comparing
    /// against it costs a few instructions, where asking `stacker` on every node would cost
    /// a call; it is recomputed at each entry point and on each new segment.
    stack_floor: usize,
    /// Bytes of the stack segments that deep evaluation has added (see [`Machine::grow`]).
    stack_segments: usize,
    /// Steps so far and the stage, for a status line (see [`Progress`]).
    pub progress: Progress,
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
            default_output: std::path::PathBuf::from("out.png"),
            files: crate::files::SessionFiles::default(),
            natives: Vec::new(),
            arg_pool: Vec::new(),
            stack_floor: usize::MAX,
            stack_segments: 0,
            progress,
        }
    }

    /// Runs top-level statements; globals must already have room for every slot they use.
    pub fn run(&mut self, program: &[St]) -> Result<(), RtError> {
        // The limits apply to each run (and each `eval_top`) afresh.
        self.steps = 0;
        self.next_check = CHECK_EVERY;
        self.written = 0;
        self.stack.clear();
        self.base = 0;
        self.depth = 0;
        self.stack_floor = stack_floor();
        self.progress.set_steps(0);
        self.progress.set_stage(Stage::Running);
        let result = self.statements(program);
        self.progress.set_stage(Stage::Idle);
        result
    }

    fn statements(&mut self, program: &[St]) -> Result<(), RtError> {
        for st in program {
            match self.exec(st)? {
                Flow::Normal => {}
                // The checker allows neither outside their constructs.
                Flow::Break | Flow::Continue | Flow::Return(_) => break,
            }
        }
        Ok(())
    }

    /// Evaluates one expression at top level (for the REPL and the embedding API).
    pub fn eval_top(&mut self, e: &Ex) -> Result<Value, RtError> {
        self.steps = 0;
        self.next_check = CHECK_EVERY;
        self.written = 0;
        self.stack.clear();
        self.base = 0;
        self.depth = 0;
        self.stack_floor = stack_floor();
        self.progress.set_steps(0);
        self.progress.set_stage(Stage::Running);
        let result = self.eval(e);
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

    /// Brings the picture up to date with the globals it depends on (`currentprojection`).
    pub fn sync_picture(&mut self) {
        let slot = self.projection_slot.map(|s| s as usize);
        if let Some(Value::Projection(p)) = slot.and_then(|s| self.globals.get(s)) {
            self.picture.projection = **p;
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
    fn tick(&mut self) -> Result<(), RtError> {
        self.charge(1)
    }

    /// Counts `cost` steps of work (a loop iteration or a call is one; a built-in charges in
    /// proportion to what it does) against the step limit, and asks the guard (interrupt,
    /// deadline, memory) whenever another 1024 steps have passed.
    #[inline]
    pub fn charge(&mut self, cost: u64) -> Result<(), RtError> {
        self.steps = self.steps.saturating_add(cost);
        if let Some(max) = self.limits.max_steps {
            if self.steps > max {
                return Err(RtError::new(format!(
                    "step limit reached: more than {max} steps"
                )));
            }
        }
        if self.steps >= self.next_check {
            self.checkpoint()?;
        }
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn checkpoint(&mut self) -> Result<(), RtError> {
        self.next_check = self.steps.saturating_add(CHECK_EVERY);
        self.progress.set_steps(self.steps);
        self.guard
            .check()
            .map_err(|stop| RtError::new(stop.to_string()))
    }

    /// Starts the bounds of a run (its clock and memory count) now; the interpreter calls it
    /// before checking, so that the limits cover checking, running and writing the picture.
    /// A pending interrupt from between runs is not this run's.
    pub fn start_guard(&mut self) -> &Guard {
        self.guard.interrupt_handle().take();
        self.guard = Guard::start(
            self.guard.interrupt_handle().clone(),
            self.limits.timeout,
            self.limits.max_memory,
        );
        &self.guard
    }

    /// The bounds of the current run, for built-ins and stages that work long.
    pub fn guard(&self) -> &Guard {
        &self.guard
    }

    /// Whether `bytes` more may be allocated for the script (a string, an array, points):
    /// asked before an allocation whose size the script chose.
    pub fn reserve(&self, bytes: usize) -> Result<(), RtError> {
        self.guard
            .reserve(bytes)
            .map_err(|stop| RtError::new(stop.to_string()))
    }

    /// A handle that stops the run from another thread.
    pub fn interrupt_handle(&self) -> InterruptHandle {
        self.guard.interrupt_handle().clone()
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

    fn exec_block(&mut self, body: &[St]) -> Result<Flow, RtError> {
        for st in body {
            match self.exec(st)? {
                Flow::Normal => {}
                flow => return Ok(flow),
            }
        }
        Ok(Flow::Normal)
    }

    fn exec(&mut self, st: &St) -> Result<Flow, RtError> {
        match &st.kind {
            StKind::Expr(e) => self.eval_discard(e)?,
            StKind::Declare(place, init) => {
                let v = self.eval(init)?;
                self.declare(*place, v)?;
            }
            StKind::Block(body) => return self.exec_block(body),
            StKind::If(cond, then, otherwise) => {
                if self.eval_bool(cond)? {
                    return self.exec(then);
                } else if let Some(o) = otherwise {
                    return self.exec(o);
                }
            }
            StKind::While(cond, body) => {
                while self.eval_bool(cond)? {
                    self.tick().map_err(|e| e.at(st.span))?;
                    match self.exec(body)? {
                        Flow::Break => break,
                        Flow::Return(v) => return Ok(Flow::Return(v)),
                        Flow::Normal | Flow::Continue => {}
                    }
                }
            }
            StKind::DoWhile(body, cond) => loop {
                self.tick().map_err(|e| e.at(st.span))?;
                match self.exec(body)? {
                    Flow::Break => break,
                    Flow::Return(v) => return Ok(Flow::Return(v)),
                    Flow::Normal | Flow::Continue => {}
                }
                if !self.eval_bool(cond)? {
                    break;
                }
            },
            StKind::For {
                init,
                cond,
                step,
                body,
            } => {
                for s in init {
                    self.exec(s)?;
                }
                loop {
                    if let Some(c) = cond {
                        if !self.eval_bool(c)? {
                            break;
                        }
                    }
                    self.tick().map_err(|e| e.at(st.span))?;
                    match self.exec(body)? {
                        Flow::Break => break,
                        Flow::Return(v) => return Ok(Flow::Return(v)),
                        Flow::Normal | Flow::Continue => {}
                    }
                    for e in step {
                        self.eval_discard(e)?;
                    }
                }
            }
            StKind::ForEach { var, array, body } => {
                let Value::Array(items) = self.eval(array)? else {
                    return Err(
                        RtError::new("internal error: for-each over a non-array").at(array.span)
                    );
                };
                let mut i = 0;
                loop {
                    let item = match items.borrow().get(i) {
                        Some(v) => v.clone(),
                        None => break,
                    };
                    i += 1;
                    self.tick().map_err(|e| e.at(st.span))?;
                    self.declare(*var, item)?;
                    match self.exec(body)? {
                        Flow::Break => break,
                        Flow::Return(v) => return Ok(Flow::Return(v)),
                        Flow::Normal | Flow::Continue => {}
                    }
                }
            }
            StKind::Break => return Ok(Flow::Break),
            StKind::Continue => return Ok(Flow::Continue),
            StKind::Return(e) => {
                let v = match e {
                    Some(e) => self.eval(e)?,
                    None => Value::Void,
                };
                return Ok(Flow::Return(v));
            }
        }
        Ok(Flow::Normal)
    }

    /// Evaluates an expression for its effect: an assignment keeps no copy of what it stored.
    #[inline]
    fn eval_discard(&mut self, e: &Ex) -> Result<(), RtError> {
        match &e.kind {
            ExKind::Store(place, value) => {
                let v = self.eval_value(value)?;
                self.store(*place, v)
            }
            ExKind::Update {
                place, op, value, ..
            } => self.update(*place, *op, value, false, e.span).map(drop),
            _ => self.eval(e).map(drop),
        }
    }

    /// `++n`, `x += h`, …: read the place, combine, write back; the new value (or the old one,
    /// for a postfix operator). On a number, in place and unboxed.
    #[inline(always)]
    fn update(
        &mut self,
        place: Place,
        op: BinOp,
        value: &Ex,
        yield_old: bool,
        span: Span,
    ) -> Result<Value, RtError> {
        match self.peek(place) {
            Some(&Value::Int(x)) if op.unboxed_on(&Type::Int).is_some() => {
                let y = self.eval_int(value)?;
                let n = int_op(op, x, y, span)?;
                self.store(place, Value::Int(n))?;
                return Ok(Value::Int(if yield_old { x } else { n }));
            }
            Some(&Value::Real(x)) if op.unboxed_on(&Type::Real).is_some() => {
                let y = self.eval_real(value)?;
                let n = real_arith(op, x, y).map_err(|m| RtError::new(m).at(span))?;
                self.store(place, Value::Real(n))?;
                return Ok(Value::Real(if yield_old { x } else { n }));
            }
            _ => {}
        }
        let old = self.load(place)?;
        let rhs = self.eval(value)?;
        let new = self
            .binary_charged(op, old.clone(), rhs)
            .map_err(|err| err.at(span))?;
        self.store(place, new.clone())?;
        Ok(if yield_old { old } else { new })
    }

    /// [`Machine::eval`], with the unboxed forms sent straight to their evaluators.
    #[inline(always)]
    fn eval_value(&mut self, e: &Ex) -> Result<Value, RtError> {
        match &e.kind {
            ExKind::Unboxed(k, op, ..) if !op.is_comparison() => Ok(match k {
                Unboxed::Int => Value::Int(self.eval_int_here(e)?),
                Unboxed::Real => Value::Real(self.eval_real_node(e)?),
                Unboxed::DualQuat => Value::DualQuat(self.eval_dualquat_here(e)?),
            }),
            _ => self.eval(e),
        }
    }

    /// The value in a plain slot, without cloning it (captured variables live in cells and
    /// are read through [`Machine::load`]).
    #[inline(always)]
    fn peek(&self, place: Place) -> Option<&Value> {
        match place {
            Place::Local(s) => self.stack.get(self.base + s as usize),
            Place::Global(s) => self.globals.get(s as usize),
            Place::LocalCell(_) | Place::Capture(_) | Place::GlobalCell(_) => None,
        }
    }

    // The unboxed paths: an expression of a known type evaluated to a plain number, so that
    // `n < 2`, `fib(n - 1) + fib(n - 2)` or `M * P * Md` move no `Value`s between their
    // operators. Anything else falls back to `eval`.

    /// A condition; an int comparison (`n < 2`, `i <= n`) inline, the rest out of line.
    #[inline(always)]
    fn eval_bool(&mut self, e: &Ex) -> Result<bool, RtError> {
        match &e.kind {
            ExKind::Unboxed(Unboxed::Int, op, a, b) if op.is_comparison() => {
                Ok(compare(*op, &self.eval_int(a)?, &self.eval_int(b)?))
            }
            _ => self.eval_bool_node(e),
        }
    }

    #[inline(never)]
    fn eval_bool_node(&mut self, e: &Ex) -> Result<bool, RtError> {
        // Long `&&` and `||` chains and nested comparisons recurse here.
        if self.low_on_stack() {
            return self.grow(|m| m.eval_bool_node(e));
        }
        match &e.kind {
            ExKind::Unboxed(k, op, a, b) if op.is_comparison() => Ok(match k {
                Unboxed::Int => compare(*op, &self.eval_int(a)?, &self.eval_int(b)?),
                Unboxed::Real => compare(*op, &self.eval_real(a)?, &self.eval_real(b)?),
                Unboxed::DualQuat => {
                    let (x, y) = (self.eval_dualquat(a)?, self.eval_dualquat(b)?);
                    (x == y) == (*op == BinOp::Eq)
                }
            }),
            ExKind::And(a, b) => Ok(self.eval_bool(a)? && self.eval_bool(b)?),
            ExKind::Or(a, b) => Ok(self.eval_bool(a)? || self.eval_bool(b)?),
            _ => match self.eval(e)? {
                Value::Bool(b) => Ok(b),
                _ => Err(RtError::new("internal error: condition is not a bool").at(e.span)),
            },
        }
    }

    #[inline(always)]
    fn eval_int(&mut self, e: &Ex) -> Result<i64, RtError> {
        unboxed_leaf!(self, e, Int, eval_int_node)
    }

    #[inline(never)]
    fn eval_int_node(&mut self, e: &Ex) -> Result<i64, RtError> {
        if self.low_on_stack() {
            return self.grow(|m| m.eval_int_node(e));
        }
        let v = match &e.kind {
            ExKind::Unboxed(Unboxed::Int, op, a, b) if !op.is_comparison() => {
                let x = self.eval_int(a)?;
                let y = self.eval_int(b)?;
                return int_op(*op, x, y, e.span);
            }
            ExKind::Ternary(c, a, b) => {
                return if self.eval_bool(c)? {
                    self.eval_int(a)
                } else {
                    self.eval_int(b)
                };
            }
            _ => self.eval(e)?,
        };
        match v {
            Value::Int(n) => Ok(n),
            _ => Err(RtError::new("internal error: expected an int").at(e.span)),
        }
    }

    /// [`Machine::eval_int`] with one level more inline: `n - 1` as an argument, `n < 2 ? …`
    /// as a function's result.
    #[inline(always)]
    fn eval_int_here(&mut self, e: &Ex) -> Result<i64, RtError> {
        match &e.kind {
            ExKind::Unboxed(Unboxed::Int, op, a, b) if !op.is_comparison() => {
                let x = self.eval_int(a)?;
                let y = self.eval_int(b)?;
                int_op(*op, x, y, e.span)
            }
            ExKind::Ternary(c, a, b) => {
                if self.eval_bool(c)? {
                    self.eval_int(a)
                } else {
                    self.eval_int(b)
                }
            }
            _ => self.eval_int(e),
        }
    }

    /// [`Machine::eval_dualquat`] with one level more inline: `M * P * Md` stored.
    #[inline(always)]
    fn eval_dualquat_here(&mut self, e: &Ex) -> Result<DualQuat, RtError> {
        match &e.kind {
            ExKind::Unboxed(Unboxed::DualQuat, op, a, b) => {
                let x = self.eval_dualquat(a)?;
                let y = self.eval_dualquat(b)?;
                dualquat_op(*op, x, y, e.span)
            }
            _ => self.eval_dualquat(e),
        }
    }

    #[inline(always)]
    fn eval_real(&mut self, e: &Ex) -> Result<f64, RtError> {
        unboxed_leaf!(self, e, Real, eval_real_node)
    }

    #[inline(never)]
    fn eval_real_node(&mut self, e: &Ex) -> Result<f64, RtError> {
        if self.low_on_stack() {
            return self.grow(|m| m.eval_real_node(e));
        }
        match &e.kind {
            ExKind::Convert(Conversion::IntToReal, x) => return Ok(self.eval_int(x)? as f64),
            ExKind::Unboxed(Unboxed::Real, op, a, b) if !op.is_comparison() => {
                let x = self.eval_real(a)?;
                let y = self.eval_real(b)?;
                return real_arith(*op, x, y).map_err(|m| RtError::new(m).at(e.span));
            }
            _ => {}
        }
        match self.eval(e)? {
            Value::Real(x) => Ok(x),
            _ => Err(RtError::new("internal error: expected a real").at(e.span)),
        }
    }

    #[inline(always)]
    fn eval_dualquat(&mut self, e: &Ex) -> Result<DualQuat, RtError> {
        unboxed_leaf!(self, e, DualQuat, eval_dualquat_node)
    }

    #[inline(never)]
    fn eval_dualquat_node(&mut self, e: &Ex) -> Result<DualQuat, RtError> {
        if self.low_on_stack() {
            return self.grow(|m| m.eval_dualquat_node(e));
        }
        if let ExKind::Unboxed(Unboxed::DualQuat, op, a, b) = &e.kind {
            let x = self.eval_dualquat(a)?;
            let y = self.eval_dualquat(b)?;
            return dualquat_op(*op, x, y, e.span);
        }
        match self.eval(e)? {
            Value::DualQuat(q) => Ok(q),
            _ => Err(RtError::new("internal error: expected a dualquat").at(e.span)),
        }
    }

    fn eval_array(&mut self, e: &Ex) -> Result<crate::value::Array, RtError> {
        match self.eval(e)? {
            Value::Array(a) => Ok(a),
            _ => Err(RtError::new("internal error: expected an array").at(e.span)),
        }
    }

    fn eval(&mut self, e: &Ex) -> Result<Value, RtError> {
        if self.low_on_stack() {
            return self.grow(|m| m.eval(e));
        }
        match &e.kind {
            ExKind::Const(v) => Ok(v.clone()),
            ExKind::Load(p) => self.load(*p),
            ExKind::Store(p, value) => {
                let v = self.eval(value)?;
                self.store(*p, v.clone())?;
                Ok(v)
            }
            ExKind::Update {
                place,
                op,
                value,
                yield_old,
            } => self.update(*place, *op, value, *yield_old, e.span),
            ExKind::Unary(op, x) => {
                let v = self.eval(x)?;
                self.unary_charged(*op, v).map_err(|err| err.at(e.span))
            }
            ExKind::Binary(op, a, b) => {
                // Long operator chains nest deeply.
                let x = self.eval(a)?;
                let y = self.eval(b)?;
                self.binary_charged(*op, x, y).map_err(|err| err.at(e.span))
            }
            ExKind::Unboxed(k, op, ..) => Ok(match k {
                _ if op.is_comparison() => Value::Bool(self.eval_bool(e)?),
                Unboxed::Int => Value::Int(self.eval_int(e)?),
                Unboxed::Real => Value::Real(self.eval_real(e)?),
                Unboxed::DualQuat => Value::DualQuat(self.eval_dualquat(e)?),
            }),
            ExKind::And(..) | ExKind::Or(..) => Ok(Value::Bool(self.eval_bool(e)?)),
            ExKind::Ternary(c, a, b) => {
                if self.eval_bool(c)? {
                    self.eval(a)
                } else {
                    self.eval(b)
                }
            }
            ExKind::Convert(c, x) => {
                let v = self.eval(x)?;
                convert(*c, v).map_err(|m| RtError::new(m).at(e.span))
            }
            ExKind::CallBuiltin { id, args } => {
                let mut buf = self.arg_pool.pop().unwrap_or_default();
                for a in args {
                    match self.eval(a) {
                        Ok(v) => buf.push(v),
                        Err(err) => {
                            buf.clear();
                            self.arg_pool.push(buf);
                            return Err(err);
                        }
                    }
                }
                let result = self.call_builtin(*id, &buf);
                buf.clear();
                self.arg_pool.push(buf);
                result.map_err(|err| err.at(e.span))
            }
            ExKind::CallValue { callee, args } => self.call_expr(callee, args, e.span),
            ExKind::Index { array, index } => {
                let a = self.eval_array(array)?;
                let i = self.eval_int(index)?;
                let items = a.borrow();
                match usize::try_from(i).ok().and_then(|i| items.get(i)) {
                    Some(v) => Ok(v.clone()),
                    None => Err(index_error(i, items.len()).at(index.span)),
                }
            }
            ExKind::Field(x, f) => {
                let v = self.eval(x)?;
                field(v, *f).map_err(|m| RtError::new(m).at(e.span))
            }
            _ => self.eval_other(e),
        }
    }

    /// The rarer expression forms, kept out of `eval` so that its frame stays small.
    #[inline(never)]
    fn eval_other(&mut self, e: &Ex) -> Result<Value, RtError> {
        match &e.kind {
            ExKind::StoreIndex {
                array,
                index,
                value,
            } => {
                let a = self.eval_array(array)?;
                let i = self.eval_int(index)?;
                let v = self.eval(value)?;
                let mut items = a.borrow_mut();
                let len = items.len();
                match usize::try_from(i).ok().and_then(|i| items.get_mut(i)) {
                    Some(slot) => *slot = v.clone(),
                    None => return Err(index_error(i, len).at(index.span)),
                }
                Ok(v)
            }
            ExKind::StoreField {
                place,
                field,
                value,
            } => {
                let v = self.eval(value)?;
                let target = self.load(*place)?;
                let updated = ops::set_field(target, *field, v.clone())
                    .map_err(|m| RtError::new(m).at(e.span))?;
                self.store(*place, updated)?;
                Ok(v)
            }
            ExKind::UpdateIndex {
                array,
                index,
                op,
                value,
                yield_old,
            } => {
                let a = self.eval_array(array)?;
                let i = self.eval_int(index)?;
                let rhs = self.eval(value)?;
                let len = a.borrow().len();
                let Some(iu) = usize::try_from(i).ok().filter(|&i| i < len) else {
                    return Err(index_error(i, len).at(index.span));
                };
                let old = a.borrow()[iu].clone();
                let new = self
                    .binary_charged(*op, old.clone(), rhs)
                    .map_err(|err| err.at(e.span))?;
                a.borrow_mut()[iu] = new.clone();
                Ok(if *yield_old { old } else { new })
            }
            ExKind::BuiltinValue(id) => Ok(Value::Function(Rc::new(Closure::Builtin {
                id: *id,
                name: crate::stdlib::builtin_name(*id, self.natives.len()),
            }))),
            ExKind::MakeClosure { func, captures } => {
                let cells = captures
                    .iter()
                    .map(|p| self.cell(*p))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok(Value::Function(Rc::new(Closure::User {
                    func: func.clone(),
                    captures: cells.into(),
                })))
            }
            ExKind::MakeArray(items) => {
                self.check_array_len(items.len())
                    .map_err(|err| err.at(e.span))?;
                let mut out = Vec::with_capacity(items.len());
                for x in items {
                    out.push(self.eval(x)?);
                }
                Ok(Value::array(out))
            }
            ExKind::NewArray { sizes, fill } => {
                let mut dims = Vec::with_capacity(sizes.len());
                for s in sizes {
                    let n = self.eval_int(s)?;
                    let n = usize::try_from(n).map_err(|_| {
                        RtError::new(format!("negative array length {n}")).at(s.span)
                    })?;
                    dims.push(n);
                }
                let total = dims
                    .iter()
                    .try_fold(1usize, |acc, &n| acc.checked_mul(n.max(1)))
                    .unwrap_or(usize::MAX);
                self.check_array_len(total).map_err(|err| err.at(e.span))?;
                Ok(ops::new_array(&dims, fill))
            }
            ExKind::MakePair(x, y) => {
                let (x, y) = (self.eval(x)?, self.eval(y)?);
                ops::make_pair(x, y).map_err(|m| RtError::new(m).at(e.span))
            }
            ExKind::MakeTriple(x, y, z) => {
                let (x, y, z) = (self.eval(x)?, self.eval(y)?, self.eval(z)?);
                ops::make_triple(x, y, z).map_err(|m| RtError::new(m).at(e.span))
            }
            ExKind::ArrayLength(x) => {
                let a = self.eval_array(x)?;
                let n = a.borrow().len();
                Ok(Value::Int(n as i64))
            }
            ExKind::ArrayPush(x, v) => {
                let a = self.eval_array(x)?;
                let v = self.eval(v)?;
                let (len, capacity) = {
                    let items = a.borrow();
                    (items.len(), items.capacity())
                };
                self.check_push(len, capacity)
                    .map_err(|err| err.at(e.span))?;
                a.borrow_mut().push(v);
                Ok(Value::Void)
            }
            ExKind::ArrayPop(x) => {
                let a = self.eval_array(x)?;
                let popped = a.borrow_mut().pop();
                popped.ok_or_else(|| RtError::new("pop from an empty array").at(e.span))
            }
            ExKind::ArrayAppend(x, y) => {
                let a = self.eval_array(x)?;
                let b = self.eval_array(y)?;
                let n = a.borrow().len();
                self.check_array_len(n.saturating_add(b.borrow().len()))
                    .map_err(|err| err.at(e.span))?;
                let extra: Vec<Value> = b.borrow().clone();
                a.borrow_mut().extend(extra);
                Ok(Value::Void)
            }
            _ => Err(RtError::new("internal error: expression form not dispatched").at(e.span)),
        }
    }

    fn call_builtin(&mut self, id: u32, args: &[Value]) -> Result<Value, RtError> {
        let table = crate::stdlib::builtins();
        if let Some(entry) = table.get(id as usize) {
            self.charge_arguments(args)?;
            return (entry.imp)(self, args);
        }
        let native = self
            .natives
            .get(id as usize - table.len())
            .cloned()
            .ok_or_else(|| RtError::new("internal error: unknown built-in"))?;
        native(args).map_err(RtError::new)
    }

    #[inline(always)]
    fn enter(&mut self, span: Span) -> Result<(), RtError> {
        self.depth += 1;
        if self.depth > self.limits.max_call_depth {
            self.depth -= 1;
            return Err(RtError::new(format!(
                "recursion too deep: more than {} nested calls",
                self.limits.max_call_depth
            ))
            .at(span));
        }
        self.tick().map_err(|e| e.at(span))
    }

    /// The closure a call expression calls. A named function is a variable: it is read in
    /// place, and the call keeps its own reference in case the body reassigns the variable.
    #[inline(always)]
    fn callee(&mut self, callee: &Ex) -> Result<Rc<Closure>, RtError> {
        if let ExKind::Load(p) = &callee.kind {
            if let Some(Value::Function(c)) = self.peek(*p) {
                return Ok(c.clone());
            }
        }
        match self.eval(callee)? {
            Value::Function(c) => Ok(c),
            _ => Err(RtError::new("this function variable holds no function yet").at(callee.span)),
        }
    }

    /// A call of a function value, with argument expressions evaluated in the caller's frame.
    fn call_expr(
        &mut self,
        callee: &Ex,
        args: &[Option<Ex>],
        span: Span,
    ) -> Result<Value, RtError> {
        let closure = self.callee(callee)?;
        self.call_with_exprs(&closure, args, span)
    }

    /// A call whose result the checker typed `int`, `real` or `dualquat`: a user function's
    /// result comes back as the plain number, not through a `Value`.
    fn call_plain<T: Plain>(
        &mut self,
        callee: &Ex,
        args: &[Option<Ex>],
        span: Span,
    ) -> Result<T, RtError> {
        let closure = self.callee(callee)?;
        let result = match &*closure {
            Closure::User { func, captures } => {
                let new_base = self.push_args(args)?;
                return self.invoke(func, captures, new_base, span, Self::run_body_plain::<T>);
            }
            _ => self.call_with_exprs(&closure, args, span)?,
        };
        T::from_value(result).ok_or_else(|| {
            RtError::new(format!(
                "internal error: a {} call returned another type",
                T::NAME
            ))
            .at(span)
        })
    }

    fn call_with_exprs(
        &mut self,
        closure: &Closure,
        args: &[Option<Ex>],
        span: Span,
    ) -> Result<Value, RtError> {
        match closure {
            Closure::User { func, captures } => {
                let new_base = self.push_args(args)?;
                self.invoke(func, captures, new_base, span, Self::run_body)
            }
            Closure::Builtin { id, .. } => {
                let mut vals = Vec::with_capacity(args.len());
                for a in args.iter().flatten() {
                    vals.push(self.eval(a)?);
                }
                self.call_builtin(*id, &vals).map_err(|e| e.at(span))
            }
            Closure::Partial { id, bound, .. } => {
                let mut vals = bound.to_vec();
                for a in args.iter().flatten() {
                    vals.push(self.eval(a)?);
                }
                self.call_builtin(*id, &vals).map_err(|e| e.at(span))
            }
        }
    }

    /// Evaluates a user function's arguments onto the stack (a missing one, to be defaulted,
    /// as `Void`); returns where they start. On an error the stack is as before.
    #[inline(always)]
    fn push_args(&mut self, args: &[Option<Ex>]) -> Result<usize, RtError> {
        let new_base = self.stack.len();
        for a in args {
            if let Err(err) = self.push_arg(a) {
                self.stack.truncate(new_base);
                return Err(err);
            }
        }
        Ok(new_base)
    }

    /// Pushes one argument. An int, the common case, is computed unboxed and written straight
    /// into its slot; anything else goes through [`Machine::push_value`], out of line, so
    /// that the int case stays small.
    #[inline(always)]
    fn push_arg(&mut self, a: &Option<Ex>) -> Result<(), RtError> {
        match a {
            Some(
                e @ Ex {
                    kind: ExKind::Unboxed(Unboxed::Int, op, ..),
                    ..
                },
            ) if !op.is_comparison() => {
                let n = self.eval_int_here(e)?;
                self.stack.push_int(n);
                Ok(())
            }
            _ => self.push_value(a),
        }
    }

    #[inline(never)]
    fn push_value(&mut self, a: &Option<Ex>) -> Result<(), RtError> {
        let v = match a {
            Some(e) => self.eval_value(e)?,
            None => Value::Void,
        };
        self.stack.push(v);
        Ok(())
    }

    /// Calls a function value with argument values (for built-ins such as `diff` and
    /// `surface` that call back into the script).
    pub(crate) fn call_value(
        &mut self,
        f: &Value,
        args: &[Value],
        span: Span,
    ) -> Result<Value, RtError> {
        let Value::Function(closure) = f else {
            return Err(RtError::new("this function variable holds no function yet").at(span));
        };
        match &**closure {
            Closure::User { func, captures } => {
                let new_base = self.stack.len();
                for a in args {
                    self.stack.push(a.clone());
                }
                self.invoke(func, captures, new_base, span, Self::run_body)
            }
            Closure::Builtin { id, .. } => self.call_builtin(*id, args).map_err(|e| e.at(span)),
            Closure::Partial { id, bound, .. } => {
                let vals: Vec<Value> = bound.iter().chain(args).cloned().collect();
                self.call_builtin(*id, &vals).map_err(|e| e.at(span))
            }
        }
    }

    /// Runs a user function whose arguments are on the stack from `new_base`, its body by
    /// `body` ([`Machine::run_body`], or [`Machine::run_body_plain`] for a plain number).
    #[inline(always)]
    fn invoke<R>(
        &mut self,
        func: &Rc<FunctionIr>,
        captures: &Rc<[Cell]>,
        new_base: usize,
        span: Span,
        body: fn(&mut Self, &FunctionIr) -> Result<R, RtError>,
    ) -> Result<R, RtError> {
        if let Err(err) = self.enter(span) {
            self.stack.truncate(new_base);
            return Err(err);
        }
        let frame_end = new_base + func.frame_size.max(func.arity);
        self.stack.extend_to(frame_end);
        let saved_base = std::mem::replace(&mut self.base, new_base);
        // A function that captures nothing reads no captures: it runs with the caller's.
        let saved_captures =
            (!captures.is_empty()).then(|| std::mem::replace(&mut self.captures, captures.clone()));
        let mut result = if self.low_on_stack() {
            self.grow(|m| body(m, func))
        } else {
            body(self, func)
        };
        self.base = saved_base;
        if let Some(c) = saved_captures {
            self.captures = c;
        }
        self.stack.truncate(new_base);
        self.depth -= 1;
        if let Err(err) = &mut result {
            err.trace.push(span);
        }
        result
    }

    /// Fills defaulted parameters and moves captured ones into cells.
    #[inline(always)]
    fn prepare_frame(&mut self, func: &FunctionIr) -> Result<(), RtError> {
        for (i, d) in &func.defaults {
            if matches!(self.stack.get(self.base + i), Some(Value::Void)) {
                let v = self.eval(d)?;
                self.stack[self.base + i] = v;
            }
        }
        for &p in &func.boxed_params {
            let slot = self.base + p as usize;
            let v = std::mem::take(&mut self.stack[slot]);
            self.stack[slot] = Value::Cell(Rc::new(RefCell::new(v)));
        }
        Ok(())
    }

    /// A body that is a single `return e;` (then no statement machinery is needed).
    #[inline(always)]
    fn single_return(func: &FunctionIr) -> Option<&Ex> {
        match &func.body[..] {
            [St {
                kind: StKind::Return(Some(e)),
                ..
            }] => Some(e),
            _ => None,
        }
    }

    #[inline(always)]
    fn run_body(&mut self, func: &FunctionIr) -> Result<Value, RtError> {
        // An int function's result is computed unboxed, wherever it is used.
        if matches!(func.ret, Type::Int) {
            return self.run_body_plain::<i64>(func).map(Value::Int);
        }
        self.prepare_frame(func)?;
        if let Some(e) = Self::single_return(func) {
            return self.eval_value(e);
        }
        match self.exec_block(&func.body)? {
            Flow::Return(v) => Ok(v),
            _ => Ok(Value::Void),
        }
    }

    /// [`Machine::run_body`] for a function the checker typed `int`, `real` or `dualquat`.
    #[inline(always)]
    fn run_body_plain<T: Plain>(&mut self, func: &FunctionIr) -> Result<T, RtError> {
        self.prepare_frame(func)?;
        if let Some(e) = Self::single_return(func) {
            return T::eval(self, e);
        }
        let returned = match self.exec_block(&func.body)? {
            Flow::Return(v) => T::from_value(v),
            _ => None,
        };
        returned.ok_or_else(|| {
            RtError::new(format!(
                "internal error: a {} function returned another type",
                T::NAME
            ))
        })
    }
}

/// A result type the evaluator computes unboxed.
trait Plain: Sized {
    const NAME: &'static str;
    fn eval(m: &mut Machine, e: &Ex) -> Result<Self, RtError>;
    fn from_value(v: Value) -> Option<Self>;
}

impl Plain for i64 {
    const NAME: &'static str = "int";
    #[inline(always)]
    fn eval(m: &mut Machine, e: &Ex) -> Result<i64, RtError> {
        m.eval_int_here(e)
    }
    fn from_value(v: Value) -> Option<i64> {
        v.as_int()
    }
}

impl Plain for f64 {
    const NAME: &'static str = "real";
    #[inline(always)]
    fn eval(m: &mut Machine, e: &Ex) -> Result<f64, RtError> {
        m.eval_real(e)
    }
    fn from_value(v: Value) -> Option<f64> {
        match v {
            Value::Real(x) => Some(x),
            _ => None,
        }
    }
}

impl Plain for DualQuat {
    const NAME: &'static str = "dualquat";
    #[inline(always)]
    fn eval(m: &mut Machine, e: &Ex) -> Result<DualQuat, RtError> {
        m.eval_dualquat_here(e)
    }
    fn from_value(v: Value) -> Option<DualQuat> {
        match v {
            Value::DualQuat(x) => Some(x),
            _ => None,
        }
    }
}

/// An int operator: the common three inline, the rest (and every overflow) through
/// [`int_arith`].
#[inline(always)]
fn int_op(op: BinOp, x: i64, y: i64, span: Span) -> Result<i64, RtError> {
    let quick = match op {
        BinOp::Add => x.checked_add(y),
        BinOp::Sub => x.checked_sub(y),
        BinOp::Mul => x.checked_mul(y),
        _ => None,
    };
    match quick {
        Some(n) => Ok(n),
        None => int_arith(op, x, y).map_err(|m| RtError::new(m).at(span)),
    }
}

/// A dual quaternion operator (the checker unboxes only these three).
#[inline(always)]
fn dualquat_op(op: BinOp, x: DualQuat, y: DualQuat, span: Span) -> Result<DualQuat, RtError> {
    match op {
        BinOp::Add => Ok(x + y),
        BinOp::Sub => Ok(x - y),
        BinOp::Mul => Ok(x * y),
        _ => Err(RtError::new(format!("internal error: {op:?} on dualquat and dualquat")).at(span)),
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
