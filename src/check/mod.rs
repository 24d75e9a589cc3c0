//! The resolve-and-check pass: every name resolved to a slot, every overload chosen, every
//! implicit widening made explicit, and every type error in the file reported before anything
//! runs. The output is the IR of [`ir`].
//!
//! This file holds the entry points ([`Checker::check_program`], [`Checker::check_expression`])
//! and the checker's state; the rest is one concern to a file:
//! - `session`: [`Session`], its global tables and the mark/commit/rollback undo log;
//! - `scope`: scopes, name lookup, captures, suggestions, type names;
//! - `statements`, `functions`, `import`: statements, function declarations and lambdas,
//!   imports and includes;
//! - `expressions`: expressions and the depth limit; `coerce`: implicit widening;
//! - `calls`, `overloads`: calls, and choosing among overloads (with its errors);
//! - `operators`: unary and binary operators and constant folding; `assign`: assignment;
//! - `scan`: the pre-scan for captured names; [`ir`]: the output;
//! - `asy`: Asymptote's configuration forms (`suffix=none`, settings lines, standard modules).

mod assign;
mod asy;
mod calls;
mod coerce;
mod expressions;
mod functions;
mod generic;
mod import;
pub mod ir;
mod methods;
mod operators;
mod overloads;
mod planar;
mod scan;
mod scope;
mod session;
mod slice;
mod statements;
mod structs;
mod talk;
#[cfg(test)]
mod tests;
mod user_operators;
mod write_digits;

pub use expressions::field_names;
pub use session::{well_known, Mark, Session};

use crate::diagnostic::{Diagnostic, Phase};
use crate::guard::Guard;
use crate::syntax::ast::{self, Expr, Span, Stmt, StmtKind};
use crate::types::Type;
use ir::{Ex, ExKind, Place, St};
use std::collections::{HashMap, HashSet};
use std::path::PathBuf;
use std::rc::Rc;

/// The context of the function whose body is being checked.
struct FnCtx {
    next_slot: u32,
    frame_size: u32,
    ret: Type,
    /// Captured cells, as places in the enclosing function.
    captures: Vec<Place>,
    capture_map: HashMap<(usize, u32), u32>,
    /// Names that nested functions mention: variables of these names live in cells.
    boxed_names: HashSet<Rc<str>>,
    loop_depth: usize,
    /// In a struct's constructor: its `this`, which a `return;` returns.
    this_return: Option<Place>,
}

pub struct Checker<'s> {
    session: &'s mut Session,
    diags: Vec<Diagnostic>,
    fns: Vec<FnCtx>,
    /// The files being imported or included, outermost first (the root file too).
    import_stack: Vec<PathBuf>,
    /// The bytes of text `include` has brought in so far.
    included_bytes: usize,
    /// Expression nesting, to end pathological input with an error instead of a stack overflow.
    depth: usize,
    /// Whether an expression was too deep already: one error says it (its operands at the
    /// same depth would each say it again).
    too_deep: bool,
    /// Top-level declarations of the program, for "declared later" hints.
    declared: HashMap<Rc<str>, Span>,
    /// The run's bounds (`--timeout`, an interrupt), asked every [`GUARD_EVERY`] steps.
    guard: Option<Guard>,
    /// Statements and expressions checked so far.
    work: u32,
    /// The guard said stop: one diagnostic says why, and checking ends.
    stopped: bool,
    /// Unknown names reported so far: only the first few get a "did you mean" (finding one
    /// looks at every visible name; the renderer shows only the first errors anyway).
    suggested: usize,
    /// Binary operators check as DQ's own, not the talk's library's (for `x op= y`).
    dq_operators_only: bool,
}

/// How many statements and expressions are checked between two questions to the guard.
const GUARD_EVERY: u32 = 256;

/// The result of checking one top-level program.
pub struct Checked {
    pub program: Vec<St>,
    /// The number of global slots the program needs.
    pub globals: usize,
}

fn err(span: Span, msg: impl Into<String>) -> Diagnostic {
    Diagnostic::new(Phase::Type, span, msg)
}

fn ex(kind: ExKind, span: Span) -> Ex {
    Ex {
        kind,
        span,
        plain: None,
    }
}

impl<'s> Checker<'s> {
    pub fn new(session: &'s mut Session) -> Self {
        let next = session.global_types.len() as u32;
        session.function_sources.clear();
        Checker {
            session,
            diags: Vec::new(),
            fns: vec![FnCtx {
                next_slot: next,
                frame_size: next,
                ret: Type::Void,
                captures: Vec::new(),
                capture_map: HashMap::new(),
                boxed_names: HashSet::new(),
                loop_depth: 0,
                this_return: None,
            }],
            import_stack: Vec::new(),
            included_bytes: 0,
            depth: 0,
            too_deep: false,
            declared: HashMap::new(),
            guard: None,
            work: 0,
            stopped: false,
            suggested: 0,
            dq_operators_only: false,
        }
    }

    /// Checking asks `guard` as it goes and ends with its message (a time limit, an
    /// interrupt) when it says stop.
    pub fn with_guard(mut self, guard: Guard) -> Self {
        self.guard = Some(guard);
        self
    }

    /// Counts a unit of work; every [`GUARD_EVERY`] units asks the guard. True once checking
    /// must stop.
    fn tick(&mut self, span: Span) -> bool {
        if self.stopped {
            return true;
        }
        self.work = self.work.wrapping_add(1);
        if !self.work.is_multiple_of(GUARD_EVERY) {
            return false;
        }
        if let Some(Err(stop)) = self.guard.as_ref().map(Guard::check) {
            self.diags
                .push(Diagnostic::new(Phase::Runtime, span, stop.to_string()));
            self.stopped = true;
        }
        self.stopped
    }

    /// Checks a whole program at top level. On success the session keeps its declarations.
    pub fn check_program(mut self, program: &ast::Program) -> Result<Checked, Vec<Diagnostic>> {
        let mark = self.session.mark();
        // The root file counts as being imported, so that importing it back is a cycle.
        let root = program
            .stmts
            .first()
            .and_then(|s| self.session.file_paths.get(&s.span.file).cloned());
        if let Some(root) = root {
            self.import_stack
                .push(std::fs::canonicalize(&root).unwrap_or(root));
        }
        for st in &program.stmts {
            match &st.kind {
                StmtKind::VarDecl { vars, .. } => {
                    for v in vars {
                        self.declared
                            .entry(v.name.name.clone())
                            .or_insert(v.name.span);
                    }
                }
                StmtKind::Function(f) => {
                    if let Some(n) = &f.name {
                        self.declared.entry(n.name.clone()).or_insert(n.span);
                    }
                }
                _ => {}
            }
        }
        let body = self.top_level(&program.stmts);
        self.finish(body, mark)
    }

    /// Checks a single expression at top level (REPL echo, `:type`, embedding `eval`).
    pub fn check_expression(mut self, e: &Expr) -> Result<(Ex, Type), Vec<Diagnostic>> {
        let mark = self.session.mark();
        let t = self.expr(e, None);
        let globals = self.fns[0].frame_size as usize;
        if self.diags.is_empty() {
            self.grow_globals(globals);
            self.session.commit(mark);
            Ok(t)
        } else {
            // The sources read (imports) stay, so that the diagnostics can show them.
            self.session.rollback(mark);
            Err(self.diags)
        }
    }

    fn finish(self, body: Vec<St>, mark: Mark) -> Result<Checked, Vec<Diagnostic>> {
        let globals = self.fns[0].frame_size as usize;
        let session = self.session;
        if self.diags.is_empty() {
            while session.global_types.len() < globals {
                session.global_types.push(Type::Void);
            }
            session.commit(mark);
            Ok(Checked {
                program: body,
                globals,
            })
        } else {
            // The sources read (imports) stay, so that the diagnostics can show them.
            session.rollback(mark);
            Err(self.diags)
        }
    }

    fn grow_globals(&mut self, n: usize) {
        while self.session.global_types.len() < n {
            self.session.global_types.push(Type::Void);
        }
    }

    fn top_level(&mut self, stmts: &[Stmt]) -> Vec<St> {
        let mut out = Vec::new();
        for s in stmts {
            self.top_level_stmt(s, &mut out);
        }
        out
    }

    /// A statement of the script's (or an import's) top scope. The variables of its blocks and
    /// loop bodies are globals; those that a function inside the statement mentions live in
    /// cells, made fresh each time their declaration runs (see [`Checker::declare_var`]).
    fn top_level_stmt(&mut self, s: &Stmt, out: &mut Vec<St>) {
        let opens_scope = matches!(
            s.kind,
            StmtKind::Block(_)
                | StmtKind::If { .. }
                | StmtKind::While { .. }
                | StmtKind::DoWhile { .. }
                | StmtKind::For { .. }
                | StmtKind::ForEach { .. }
        );
        self.fns[0].boxed_names = if opens_scope {
            scan::names_in_nested_functions(&[], std::slice::from_ref(s))
        } else {
            HashSet::new()
        };
        self.stmt(s, out);
    }
}
