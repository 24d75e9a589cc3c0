//! The embedding API: an interpreter a host program creates, feeds source to, and reads
//! values, output and pictures from.
//!
//! An [`Interpreter`] holds one session: what a [`run`](Interpreter::run) declares stays for
//! the next run and for [`eval`](Interpreter::eval). Nothing runs unless the whole source
//! checks, and every failure comes back as [`Diagnostics`], which render as plain or coloured
//! text with [`Interpreter::render`].
//!
//! ```
//! use dq::{Interpreter, Limits, Value};
//! use std::time::Duration;
//!
//! let mut dq = Interpreter::new();
//! dq.capture_output(); // `write` goes to a buffer instead of stdout
//! dq.set_limits(Limits {
//!     max_steps: Some(1_000_000),
//!     timeout: Some(Duration::from_secs(2)),
//!     ..Limits::default()
//! });
//!
//! // A host function, type-checked like a built-in.
//! dq.register("real twice(real x)", |args| {
//!     Ok(Value::Real(2.0 * args[0].as_real().unwrap()))
//! })
//! .unwrap();
//!
//! // Globals from the host.
//! dq.set_global_value("turns", Value::Int(3)).unwrap();
//!
//! dq.run("motion.dq", r#"
//!     dualquat M = motor(dual(pi/2, 1), quat(0, 0, 0, 1));
//!     write("twice:", twice(turns));
//! "#)
//! .unwrap();
//! assert_eq!(dq.take_output(), "twice: 6\n");
//!
//! // Values back out, with typed accessors.
//! let m = dq.global("M").unwrap().as_dualquat().unwrap();
//! assert!((m.q.w - (std::f64::consts::FRAC_PI_4).cos()).abs() < 1e-12);
//! assert_eq!(dq.eval("twice(1.5) + 1").unwrap().as_real(), Some(4.0));
//!
//! // Errors come back as diagnostics.
//! let err = dq.run("bad.dq", "real x = \"text\";").unwrap_err();
//! assert_eq!(err.exit_code(), 1);
//! assert!(dq.render(&err, false).contains("bad.dq"));
//! ```
//!
//! A runaway script ends in a runtime error once a [`Limits`] bound is reached:
//!
//! ```
//! # use dq::{Interpreter, Limits};
//! let mut dq = Interpreter::new();
//! dq.set_limits(Limits { max_steps: Some(10_000), ..Limits::default() });
//! let err = dq.run("loop.dq", "while (true) {}").unwrap_err();
//! assert!(err.to_string().contains("step limit"));
//! ```
//!
//! `docs/embedding.md` walks through all of it.

use crate::check::{Checker, Session};
use crate::diagnostic::{Diagnostic, Phase, SourceMap};
use crate::eval::{InterruptHandle, Limits, Machine, Output, RtError};
use crate::files::SessionFiles;
use crate::progress::Progress;
use crate::syntax::{self, ast::FileId};
use crate::types::Type;
use crate::value::Value;
use std::collections::HashSet;
use std::path::Path;
use std::rc::Rc;

/// The errors of one run: every diagnostic found, renderable as text.
#[derive(Clone, Debug)]
pub struct Diagnostics {
    pub items: Vec<Diagnostic>,
}

impl Diagnostics {
    /// The `dq` command's exit status for these errors: 2 for I/O, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        if self.items.iter().any(|d| d.phase == Phase::Io) {
            2
        } else {
            1
        }
    }
}

/// One line for each diagnostic, the first [`MAX_SHOWN`](crate::diagnostic::MAX_SHOWN) of
/// them, then a line that counts the rest (all are in [`Diagnostics::items`]).
impl std::fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for d in self.items.iter().take(crate::diagnostic::MAX_SHOWN) {
            writeln!(f, "{d}")?;
        }
        if let Some(line) = crate::diagnostic::unshown_line(self.items.len()) {
            writeln!(f, "{line}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

impl From<Vec<Diagnostic>> for Diagnostics {
    fn from(items: Vec<Diagnostic>) -> Self {
        Diagnostics { items }
    }
}

/// The checker takes its library from whoever makes the session; here, where the layers meet,
/// the standard one.
impl Session {
    /// A session with the standard library's prelude: every built-in and constant in scope.
    pub fn new() -> Self {
        Session::with_library(crate::stdlib::library())
    }
}

impl Default for Session {
    fn default() -> Self {
        Self::new()
    }
}

/// A DQ interpreter: its global state persists from one `run` to the next.
pub struct Interpreter {
    session: Session,
    machine: Machine,
    /// The sources whose code lives on in functions (so that their errors can be shown).
    pinned: HashSet<FileId>,
}

impl Default for Interpreter {
    fn default() -> Self {
        Self::new()
    }
}

impl Interpreter {
    /// A fresh interpreter with the whole library in scope. `write` goes to stdout until
    /// [`Interpreter::capture_output`] is called.
    pub fn new() -> Self {
        let library = crate::stdlib::library();
        let session = Session::with_library(library);
        let mut machine = Machine::new(library);
        machine.globals = session.prelude_values();
        machine.host.projection_slot =
            session.global_slot(crate::check::well_known::CURRENTPROJECTION);
        machine.host.picture_slot = session.global_slot(crate::check::well_known::CURRENTPICTURE);
        machine.host.render_slot = session.global_slot(crate::check::well_known::RENDER);
        machine.host.files = session.files.clone();
        Interpreter {
            session,
            machine,
            pinned: HashSet::new(),
        }
    }

    /// Parses, checks and runs `source`, which is called `name` in diagnostics. Nothing runs
    /// unless the whole source checks.
    pub fn run(&mut self, name: &str, source: &str) -> Result<(), Diagnostics> {
        self.machine.start_guard();
        self.machine.host.files.start_run();
        let file = self.session.sources.add(name, source);
        let result = self.run_file_id(file, source);
        self.forget_if_unused(file, result.is_ok());
        result
    }

    /// Forgets the source of an input that ran without error and made no function: nothing
    /// refers to it any more (diagnostics of a failed input, and the code of functions, do).
    fn forget_if_unused(&mut self, file: FileId, ok: bool) {
        if ok && !self.pinned.contains(&file) {
            self.session.sources.forget(file);
        }
    }

    /// Keeps the sources in which the last check made functions (the input's, an import's):
    /// the functions may run, and fail, later.
    fn pin_function_sources(&mut self) {
        self.pinned
            .extend(self.session.function_sources.iter().copied());
    }

    /// Says that these diagnostics have been shown and will not be rendered again: the
    /// sources of failed inputs they point into are forgotten, unless functions made in
    /// them (in an input or in a file it imported) live on. The REPL does this after each error, so that a long session
    /// holds only the sources it needs.
    pub fn release(&mut self, diagnostics: Diagnostics) {
        for d in &diagnostics.items {
            let spans = d.span.iter().chain(d.secondary.iter().map(|(s, _)| s));
            for s in spans {
                if !self.pinned.contains(&s.file) {
                    self.session.sources.forget(s.file);
                }
            }
        }
    }

    /// Runs a file from disk; its imports resolve relative to it.
    pub fn run_path(&mut self, path: &Path) -> Result<(), Diagnostics> {
        self.machine.start_guard();
        self.machine.host.files.start_run();
        let (file, source) = self.read_file(path)?;
        self.run_file_id(file, &source)
    }

    /// Reads a script from disk into the source map (its imports resolve relative to it): a
    /// regular file within [`Limits::max_source`], remembered so that no picture replaces it.
    fn read_file(&mut self, path: &Path) -> Result<(FileId, String), Diagnostics> {
        let source = self.session.files.read_source(path).map_err(|e| {
            Diagnostics::from(vec![Diagnostic::unplaced(
                Phase::Io,
                format!("cannot read {}: {e}", path.display()),
            )])
        })?;
        let file = self
            .session
            .sources
            .add(path.display().to_string(), source.as_str());
        self.session.set_file_path(file, path.to_path_buf());
        Ok((file, source))
    }

    fn run_file_id(&mut self, file: FileId, source: &str) -> Result<(), Diagnostics> {
        let checked = self.check_file(file, source)?;
        self.pin_function_sources();
        self.machine
            .globals
            .resize(checked.globals.max(self.machine.globals.len()), Value::Void);
        let result = self.machine.run(&checked.program);
        self.machine.print_asy_note();
        result.map_err(|e| Diagnostics::from(vec![runtime_diagnostic(e)]))
    }

    fn check_file(
        &mut self,
        file: FileId,
        source: &str,
    ) -> Result<crate::check::Checked, Diagnostics> {
        let (program, mut diags) = syntax::parse_program(source, file);
        // With syntax errors the type errors are still worth reporting, but nothing of the
        // program may stay declared: it will not run.
        let mark = self.session.mark();
        let checked = Checker::new(&mut self.session)
            .with_guard(self.machine.guard().clone())
            .check_program(&program);
        if diags.is_empty() {
            self.session.commit(mark);
        } else {
            self.session.rollback(mark);
        }
        match checked {
            Ok(c) if diags.is_empty() => Ok(c),
            Ok(_) => Err(diags.into()),
            Err(mut type_errors) => {
                diags.append(&mut type_errors);
                Err(diags.into())
            }
        }
    }

    /// Parses and checks only: reports every error, runs nothing, and keeps no declaration.
    pub fn check(&mut self, name: &str, source: &str) -> Result<(), Diagnostics> {
        self.machine.start_guard();
        let file = self.session.sources.add(name, source);
        let result = self.check_only(file, source);
        if result.is_ok() {
            // Checking keeps nothing of the code.
            self.session.sources.forget(file);
        }
        result
    }

    /// Checks a file from disk (its imports resolve relative to it).
    pub fn check_path(&mut self, path: &Path) -> Result<(), Diagnostics> {
        self.machine.start_guard();
        let (file, source) = self.read_file(path)?;
        self.check_only(file, &source)
    }

    /// Checks `source` as the text of the file at `path` (its imports found beside it) without
    /// reading the file: an editor checks what is typed before it is saved.
    pub fn check_text_at(&mut self, path: &Path, source: &str) -> Result<(), Diagnostics> {
        self.machine.start_guard();
        let file = self.session.sources.add(path.display().to_string(), source);
        self.session.set_file_path(file, path.to_path_buf());
        self.check_only(file, source)
    }

    fn check_only(&mut self, file: FileId, source: &str) -> Result<(), Diagnostics> {
        let mark = self.session.mark();
        let result = self.check_file(file, source).map(|_| ());
        self.session.rollback(mark);
        result
    }

    /// Evaluates one expression against the current globals.
    pub fn eval(&mut self, expr: &str) -> Result<Value, Diagnostics> {
        self.machine.start_guard();
        self.machine.host.files.start_run();
        let (file, (x, _)) = self.check_expr(expr)?;
        self.pin_function_sources();
        self.machine.globals.resize(
            self.session
                .global_types
                .len()
                .max(self.machine.globals.len()),
            Value::Void,
        );
        let result = self
            .machine
            .eval_top(&x)
            .map_err(|e| Diagnostics::from(vec![runtime_diagnostic(e)]));
        drop(x);
        self.forget_if_unused(file, result.is_ok());
        result
    }

    /// The static type of an expression, without evaluating it.
    pub fn type_of(&mut self, expr: &str) -> Result<Type, Diagnostics> {
        let (file, (_, t)) = self.check_expr(expr)?;
        // Nothing of the expression is kept.
        self.session.sources.forget(file);
        Ok(t)
    }

    #[allow(clippy::type_complexity)]
    fn check_expr(
        &mut self,
        expr: &str,
    ) -> Result<(FileId, (crate::check::ir::Ex, Type)), Diagnostics> {
        let file = self.session.sources.add("<expression>", expr);
        let e = syntax::parse_expression(expr, file).map_err(Diagnostics::from)?;
        Checker::new(&mut self.session)
            .with_guard(self.machine.guard().clone())
            .check_expression(&e)
            .map(|checked| (file, checked))
            .map_err(Diagnostics::from)
    }

    /// Sets a global variable of type `ty`, declaring it if no global of that name and type
    /// exists (a global of another type is replaced). The value must be of type `ty`.
    ///
    /// ```
    /// use dq::{Interpreter, Type, Value};
    /// use std::rc::Rc;
    /// let mut dq = Interpreter::new();
    /// // An empty array needs its type spelt out.
    /// dq.set_global("xs", Value::array(vec![]), Type::Array(Rc::new(Type::Real)));
    /// dq.run("t.dq", "xs.push(1.5);").unwrap();
    /// assert_eq!(dq.eval("xs.length").unwrap().as_int(), Some(1));
    /// ```
    pub fn set_global(&mut self, name: &str, value: Value, ty: Type) {
        let slot = match self.session.lookup_global(name) {
            Some((slot, t)) if t == ty => slot,
            _ => self.session.add_global(name, ty),
        } as usize;
        if self.machine.globals.len() <= slot {
            self.machine.globals.resize(slot + 1, Value::Void);
        }
        self.machine.globals[slot] = value;
    }

    /// Sets a global variable with the type of `value` (see [`value_type`]); an error for
    /// values whose type cannot be told from the value (`void`, an empty array, a function).
    ///
    /// ```
    /// use dq::{Interpreter, Value};
    /// use dq::algebra::Dual;
    /// let mut dq = Interpreter::new();
    /// dq.set_global_value("d", Value::Dual(Dual { a: 1.0, b: 2.0 })).unwrap();
    /// dq.set_global_value("ns", vec![1i64, 2, 3].into()).unwrap();
    /// assert_eq!(dq.eval("d * d").unwrap().to_string(), "1+4ε");
    /// assert_eq!(dq.eval("ns[2]").unwrap().as_int(), Some(3));
    /// assert!(dq.set_global_value("v", Value::Void).is_err());
    /// ```
    pub fn set_global_value(&mut self, name: &str, value: Value) -> Result<(), String> {
        let ty = value_type(&value).ok_or_else(|| {
            format!("cannot tell the DQ type of {value} for global `{name}`; use set_global")
        })?;
        self.set_global(name, value, ty);
        Ok(())
    }

    /// The value of a global variable.
    ///
    /// ```
    /// let mut dq = dq::Interpreter::new();
    /// dq.run("t.dq", "quat q = quat(1, 2, 3, 4);").unwrap();
    /// assert_eq!(dq.global("q").unwrap().as_quat().unwrap().z, 4.0);
    /// assert!(dq.global("nope").is_none());
    /// ```
    pub fn global(&self, name: &str) -> Option<Value> {
        let (slot, _) = self.session.lookup_global(name)?;
        match self.machine.globals.get(slot as usize)? {
            Value::Cell(c) => Some(c.borrow().clone()),
            v => Some(v.clone()),
        }
    }

    /// Registers a host function under a DQ signature such as `"real twice(real x)"`;
    /// scripts call it with full type checking, and it may overload a name (several
    /// signatures, or a built-in's). The function receives its arguments already converted
    /// to the parameter types (defaults filled in) and must return a value of the return
    /// type; an `Err(message)` becomes a runtime error at the call.
    ///
    /// ```
    /// use dq::{Interpreter, Value};
    /// let mut dq = Interpreter::new();
    /// dq.register("real hypot(real x, real y)", |a| {
    ///     Ok(Value::Real(a[0].as_real().unwrap().hypot(a[1].as_real().unwrap())))
    /// })
    /// .unwrap();
    /// dq.register("real hypot(pair p)", |a| {
    ///     let p = a[0].as_pair().unwrap();
    ///     Ok(Value::Real(p.x.hypot(p.y)))
    /// })
    /// .unwrap();
    /// dq.register("int safe_div(int a, int b)", |a| match (a[0].as_int(), a[1].as_int()) {
    ///     (Some(_), Some(0)) => Err("division by zero".into()),
    ///     (Some(x), Some(y)) => Ok(Value::Int(x / y)),
    ///     _ => unreachable!("the checker ensures two ints"),
    /// })
    /// .unwrap();
    /// assert_eq!(dq.eval("hypot(3, 4)").unwrap().as_real(), Some(5.0));
    /// assert_eq!(dq.eval("hypot((6, 8))").unwrap().as_real(), Some(10.0));
    /// // A wrong argument type is a type error, found before anything runs.
    /// assert!(dq.check("t.dq", "hypot(\"3\", 4);").is_err());
    /// // The host's error is a runtime error with the call's span.
    /// let err = dq.run("t.dq", "int z = safe_div(1, 0);").unwrap_err();
    /// assert!(dq.render(&err, false).contains("division by zero"));
    /// ```
    pub fn register(
        &mut self,
        signature: &str,
        f: impl Fn(&[Value]) -> Result<Value, String> + 'static,
    ) -> Result<(), String> {
        let sig = crate::stdlib::parse_signature(signature)?;
        self.session.add_native(sig);
        self.machine.host.natives.push(Rc::new(f));
        Ok(())
    }

    /// From now on `write` appends to a buffer read by [`Interpreter::take_output`], and the
    /// notes on Asymptote settings to one read by [`Interpreter::take_notes`].
    ///
    /// ```
    /// let mut dq = dq::Interpreter::new();
    /// dq.capture_output();
    /// dq.run("t.dq", "write(dual(1,2)*dual(3,4));").unwrap();
    /// assert_eq!(dq.take_output(), "3+10ε\n");
    /// assert_eq!(dq.take_output(), "");
    /// ```
    pub fn capture_output(&mut self) {
        if let Output::Stdout = self.machine.host.output {
            self.machine.host.output = Output::Buffer(String::new());
        }
        self.machine.host.asy.capture_notes();
    }

    /// The dialect `write` prints in from now on: [`Dialect::Asymptote`](crate::Dialect) prints
    /// as Asymptote's `write` does (the `dq` command chooses it for a `.asy` script).
    ///
    /// ```
    /// let mut dq = dq::Interpreter::new();
    /// dq.capture_output();
    /// dq.set_dialect(dq::Dialect::Asymptote);
    /// dq.run("t.asy", "write(\"x = \", 1/3, 2);").unwrap();
    /// assert_eq!(dq.take_output(), "x = 0.333333333333333\t2\n");
    /// ```
    pub fn set_dialect(&mut self, dialect: crate::Dialect) {
        self.machine.host.asy.dialect = dialect;
    }

    /// The dialect `write` prints in.
    pub fn dialect(&self) -> crate::Dialect {
        self.machine.host.asy.dialect
    }

    /// The picture format a `settings.outformat` line chose (`None` if no such line ran): the
    /// `dq` command writes the picture in it when no `-o` is given.
    pub fn outformat(&self) -> Option<crate::dialect::PictureFormat> {
        self.machine.host.asy.outformat
    }

    /// The notes on ignored Asymptote settings (`settings.tex = …`) and on TeX commands that
    /// labels do not typeset (`\foo`, left out of the label) since the last call, kept for the
    /// host from [`Interpreter::capture_output`] on: one line a run that met any, each setting
    /// or command told once a session (the `dq` command prints the line on stderr as the run
    /// ends).
    ///
    /// ```
    /// let mut dq = dq::Interpreter::new();
    /// dq.capture_output();
    /// dq.run("t.asy", "settings.tex = \"lualatex\"; settings.tex = \"pdflatex\";").unwrap();
    /// assert_eq!(
    ///     dq.take_notes(),
    ///     ["note: ignored: settings.tex = \"lualatex\" (DQ typesets labels itself, without TeX)"]
    /// );
    /// ```
    pub fn take_notes(&mut self) -> Vec<String> {
        self.machine.host.asy.take_notes()
    }

    /// What `write` printed since the last call (when capturing).
    pub fn take_output(&mut self) -> String {
        match &mut self.machine.host.output {
            Output::Buffer(b) => std::mem::take(b),
            Output::Stdout => String::new(),
        }
    }

    /// Bounds for every later run and eval: steps (loop iterations plus calls), call depth,
    /// array length, bytes written and wall time. Each run starts its step count, output
    /// count and clock afresh; reaching a bound is a runtime error that names it.
    ///
    /// ```
    /// use dq::{Interpreter, Limits};
    /// let mut dq = Interpreter::new();
    /// dq.capture_output();
    /// dq.set_limits(Limits { max_array_len: 1000, max_output: 100, ..Limits::default() });
    /// let err = dq.run("t.dq", "real[] a = new real[10^9];").unwrap_err();
    /// assert!(err.to_string().contains("exceeds the limit of 1000"));
    /// let err = dq.run("t.dq", "while (true) write(\"spam\");").unwrap_err();
    /// assert!(err.to_string().contains("output limit"));
    /// ```
    pub fn set_limits(&mut self, limits: Limits) {
        self.machine.host.files.set_max_source(limits.max_source);
        self.machine.budget.limits = limits;
    }

    /// A handle that stops a run from another thread (see [`InterruptHandle`]).
    pub fn interrupt_handle(&self) -> InterruptHandle {
        self.machine.interrupt_handle()
    }

    /// What the interpreter is doing and how far it has got, readable from another thread
    /// (the `dq` command's status line; see [`Progress`]).
    pub fn progress(&self) -> Progress {
        self.machine.host.progress.clone()
    }

    /// The limits in force.
    pub fn limits(&self) -> &Limits {
        &self.machine.budget.limits
    }

    /// The current picture, up to date with `currentprojection`. Rendering it is bounded by
    /// the limits of the last run, its deadline included (as `dq` writes the picture within
    /// the run's `--timeout`); [`Interpreter::png`] starts the limits afresh, and so does
    /// [`Interpreter::start_limits`].
    pub fn picture(&mut self) -> &crate::render::Picture {
        self.machine.sync_picture();
        let guard = self.machine.guard().clone();
        self.machine.host.picture.set_guard(guard);
        &self.machine.host.picture
    }

    /// The picture as PNG bytes.
    ///
    /// ```
    /// let mut dq = dq::Interpreter::new();
    /// dq.run("t.dq", "draw((0,0)--(1,1), red);").unwrap();
    /// let png = dq.png().unwrap();
    /// assert_eq!(&png[1..4], b"PNG");
    /// ```
    ///
    /// Rendering and encoding are bounded by the limits as a run is ([`Limits::timeout`]
    /// counted from this call, [`Limits::max_memory`]) and stop on an interrupt.
    pub fn png(&mut self) -> Result<Vec<u8>, crate::render::RenderError> {
        self.start_limits();
        self.picture().to_png()
    }

    /// Starts the limits afresh (the clock, the memory count), as each run and eval does:
    /// for work a host asks for after a run, such as writing its picture.
    pub fn start_limits(&mut self) {
        self.machine.start_guard();
    }

    /// Writes the picture to `path` (PNG; SVG for a `.svg` name, PDF for `.pdf`) as `dq` does
    /// after a run: within the run's limits (its `--timeout` covers writing too; call
    /// [`Interpreter::start_limits`] first for a budget of its own), and refusing to write over
    /// a script or import this session has read.
    pub fn write_picture(&mut self, path: &Path) -> Result<(), crate::render::RenderError> {
        self.picture();
        self.machine
            .host
            .picture
            .write_file_sparing(path, &self.machine.host.files)
    }

    /// The files this session has read and the pictures written in this run (a host that
    /// reads a script itself can add it with [`SessionFiles::protect`]).
    pub fn files(&self) -> &SessionFiles {
        &self.machine.host.files
    }

    /// Where `shipout()` without a name writes.
    pub fn set_default_output(&mut self, path: impl Into<std::path::PathBuf>) {
        self.machine.host.default_output = path.into();
    }

    pub fn picture_mut(&mut self) -> &mut crate::render::Picture {
        &mut self.machine.host.picture
    }

    /// The sources read so far, for rendering diagnostics.
    pub fn sources(&self) -> &SourceMap {
        &self.session.sources
    }

    /// Renders diagnostics with ariadne (`color` adds ANSI colours): file, line and column,
    /// the source line and a labelled caret.
    ///
    /// ```
    /// let mut dq = dq::Interpreter::new();
    /// let err = dq.run("typo.dq", "real x = sni(1);").unwrap_err();
    /// let text = dq.render(&err, false);
    /// assert!(text.contains("typo.dq:1:"), "{text}");
    /// assert!(dq.render(&err, true).contains("\x1b["));
    /// ```
    pub fn render(&self, diagnostics: &Diagnostics, color: bool) -> String {
        self.session.sources.render(&diagnostics.items, color)
    }

    /// The checker's session (for the REPL: names, signatures, globals).
    pub fn session(&self) -> &Session {
        &self.session
    }

    pub fn session_mut(&mut self) -> &mut Session {
        &mut self.session
    }

    pub fn machine(&self) -> &Machine {
        &self.machine
    }
}

/// A runtime error as a diagnostic, with the call sites as secondary labels.
pub fn runtime_diagnostic(e: RtError) -> Diagnostic {
    let e = e.into_data();
    let mut d = match e.span {
        Some(s) => Diagnostic::new(Phase::Runtime, s, e.message),
        None => Diagnostic::unplaced(Phase::Runtime, e.message),
    };
    // Runs of one call site (recursion) are shown once, with their count.
    let mut runs: Vec<(crate::syntax::ast::Span, usize)> = Vec::new();
    for s in &e.trace {
        match runs.last_mut() {
            Some((last, n)) if last == s => *n += 1,
            _ => runs.push((*s, 1)),
        }
    }
    const SHOWN: usize = 12;
    for (i, (s, n)) in runs.iter().take(SHOWN).enumerate() {
        let what = if i == 0 {
            "called from here"
        } else {
            "which was called from here"
        };
        let label = if *n > 1 {
            format!("{what} ({n} times, recursively)")
        } else {
            what.to_string()
        };
        d = d.with_secondary(*s, label);
    }
    if runs.len() > SHOWN {
        let rest: usize = runs[SHOWN..].iter().map(|(_, n)| n).sum();
        d = d.with_note(format!("… and {rest} more calls"));
    }
    d
}

pub use crate::value::value_type;

/// The code in `docs/embedding.md`, run as doc tests so that the guide stays right.
#[cfg(doctest)]
#[doc = include_str!("../docs/embedding.md")]
pub struct EmbeddingGuide;
