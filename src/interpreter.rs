//! The embedding API: an interpreter a host program creates, feeds source to, and reads
//! values, output and pictures from.

use crate::check::{Checker, Session};
use crate::diagnostic::{Diagnostic, Phase, SourceMap};
use crate::eval::{Limits, Machine, Output, RtError};
use crate::syntax::{self, ast::FileId};
use crate::types::Type;
use crate::value::Value;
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

impl std::fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for d in &self.items {
            writeln!(f, "{d}")?;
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

/// A DQ interpreter: its global state persists from one `run` to the next.
pub struct Interpreter {
    session: Session,
    machine: Machine,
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
        let session = Session::new();
        let mut machine = Machine::new();
        machine.globals = Session::prelude_values();
        machine.projection_slot = session.global_slot(crate::check::well_known::CURRENTPROJECTION);
        Interpreter { session, machine }
    }

    /// Parses, checks and runs `source`, which is called `name` in diagnostics. Nothing runs
    /// unless the whole source checks.
    pub fn run(&mut self, name: &str, source: &str) -> Result<(), Diagnostics> {
        let file = self.session.sources.add(name, source);
        self.run_file_id(file, source)
    }

    /// Runs a file from disk; its imports resolve relative to it.
    pub fn run_path(&mut self, path: &Path) -> Result<(), Diagnostics> {
        let source = std::fs::read_to_string(path).map_err(|e| {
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
        self.run_file_id(file, &source)
    }

    fn run_file_id(&mut self, file: FileId, source: &str) -> Result<(), Diagnostics> {
        let checked = self.check_file(file, source)?;
        self.machine
            .globals
            .resize(checked.globals.max(self.machine.globals.len()), Value::Void);
        let result = self.machine.run(&checked.program);
        result.map_err(|e| Diagnostics::from(vec![runtime_diagnostic(e)]))
    }

    fn check_file(
        &mut self,
        file: FileId,
        source: &str,
    ) -> Result<crate::check::Checked, Diagnostics> {
        let (program, mut diags) = syntax::parse_program(source, file);
        let checked = Checker::new(&mut self.session).check_program(&program);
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
        let file = self.session.sources.add(name, source);
        self.check_only(file, source)
    }

    /// Checks a file from disk (its imports resolve relative to it).
    pub fn check_path(&mut self, path: &Path) -> Result<(), Diagnostics> {
        let source = std::fs::read_to_string(path).map_err(|e| {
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
        self.check_only(file, &source)
    }

    fn check_only(&mut self, file: FileId, source: &str) -> Result<(), Diagnostics> {
        let saved = self.session.clone();
        let result = self.check_file(file, source).map(|_| ());
        let sources = std::mem::take(&mut self.session.sources);
        self.session = saved;
        self.session.sources = sources;
        result
    }

    /// Evaluates one expression against the current globals.
    pub fn eval(&mut self, expr: &str) -> Result<Value, Diagnostics> {
        let (x, _) = self.check_expr(expr)?;
        self.machine.globals.resize(
            self.session
                .global_types
                .len()
                .max(self.machine.globals.len()),
            Value::Void,
        );
        self.machine
            .eval_top(&x)
            .map_err(|e| Diagnostics::from(vec![runtime_diagnostic(e)]))
    }

    /// The static type of an expression, without evaluating it.
    pub fn type_of(&mut self, expr: &str) -> Result<Type, Diagnostics> {
        self.check_expr(expr).map(|(_, t)| t)
    }

    fn check_expr(&mut self, expr: &str) -> Result<(crate::check::ir::Ex, Type), Diagnostics> {
        let file = self.session.sources.add("<expression>", expr);
        let e = syntax::parse_expression(expr, file).map_err(Diagnostics::from)?;
        Checker::new(&mut self.session)
            .check_expression(&e)
            .map_err(Diagnostics::from)
    }

    /// Sets a global variable, declaring it (with the value's type) if it does not exist.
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

    /// The value of a global variable.
    pub fn global(&self, name: &str) -> Option<Value> {
        let (slot, _) = self.session.lookup_global(name)?;
        match self.machine.globals.get(slot as usize)? {
            Value::Cell(c) => Some(c.borrow().clone()),
            v => Some(v.clone()),
        }
    }

    /// Registers a host function under a DQ signature such as `"real twice(real x)"`;
    /// scripts call it with full type checking.
    pub fn register(
        &mut self,
        signature: &str,
        f: impl Fn(&[Value]) -> Result<Value, String> + 'static,
    ) -> Result<(), String> {
        let sig = crate::stdlib::parse_signature(signature)?;
        self.session.add_native(sig);
        self.machine.natives.push(Rc::new(f));
        Ok(())
    }

    /// From now on `write` appends to a buffer read by [`Interpreter::take_output`].
    pub fn capture_output(&mut self) {
        if let Output::Stdout = self.machine.output {
            self.machine.output = Output::Buffer(String::new());
        }
    }

    /// What `write` printed since the last call (when capturing).
    pub fn take_output(&mut self) -> String {
        match &mut self.machine.output {
            Output::Buffer(b) => std::mem::take(b),
            Output::Stdout => String::new(),
        }
    }

    pub fn set_limits(&mut self, limits: Limits) {
        self.machine.limits = limits;
    }

    pub fn limits(&self) -> &Limits {
        &self.machine.limits
    }

    /// The current picture, up to date with `currentprojection`.
    pub fn picture(&mut self) -> &crate::render::Picture {
        self.machine.sync_picture();
        &self.machine.picture
    }

    /// The picture as PNG bytes.
    pub fn png(&mut self) -> Result<Vec<u8>, crate::render::RenderError> {
        self.picture().to_png()
    }

    /// Where `shipout()` without a name writes.
    pub fn set_default_output(&mut self, path: impl Into<std::path::PathBuf>) {
        self.machine.default_output = path.into();
    }

    pub fn picture_mut(&mut self) -> &mut crate::render::Picture {
        &mut self.machine.picture
    }

    /// The sources read so far, for rendering diagnostics.
    pub fn sources(&self) -> &SourceMap {
        &self.session.sources
    }

    /// Renders diagnostics with ariadne (`color` adds ANSI colours).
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
