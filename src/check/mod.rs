//! The resolve-and-check pass: every name resolved to a slot, every overload chosen, every
//! implicit widening made explicit, and every type error in the file reported before anything
//! runs. The output is the IR of [`ir`].

pub mod ir;
mod scan;

use crate::diagnostic::{Diagnostic, Phase, SourceMap};
use crate::guard::Guard;
use crate::stdlib::{self, DefaultArg, ParamSig, Signature};
use crate::syntax::ast::{
    self, BinaryOp, Expr, ExprKind, Span, Stmt, StmtKind, TypeExpr, TypeExprKind, UnaryOp,
};
use crate::types::Type;
use crate::value::Value;
use ir::{
    BinOp, Conversion, ElemOp, ElemShape, Ex, ExKind, Field, FunctionIr, Place, St, StKind, UnOp,
};
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// What a name means.
#[derive(Clone, Debug)]
enum Meaning {
    /// A variable at a function nesting level (0 is the top level) and slot.
    Var {
        level: usize,
        slot: u32,
        boxed: bool,
    },
    /// A user function: a variable holding the closure, plus its declared signature.
    Function {
        level: usize,
        slot: u32,
        boxed: bool,
        sig: Rc<Signature>,
    },
    /// An entry of the built-in table (or a host function).
    Builtin { id: u32, sig: Rc<Signature> },
    /// A typedef.
    Type,
}

#[derive(Clone, Debug)]
struct Binding {
    meaning: Meaning,
    ty: Type,
}

#[derive(Default, Clone, Debug)]
struct Scope {
    names: HashMap<Rc<str>, Vec<Binding>>,
}

/// The checker's state that persists between runs of one interpreter (the REPL's session):
/// the global scopes, the global slots and the imported files.
///
/// A check that fails leaves the session as it found it. Nothing is copied for that: while a
/// [`Mark`] is open the session logs what checking adds to or takes from the global scope,
/// and [`Session::rollback`] undoes it, so a check costs what its input costs, however long
/// the session. The sources read stay (the diagnostics point into them); they are only ever
/// appended to and never copied.
#[derive(Clone, Debug)]
pub struct Session {
    scopes: Vec<Scope>,
    /// The type of each global slot.
    pub global_types: Vec<Type>,
    pub sources: SourceMap,
    file_paths: HashMap<u32, PathBuf>,
    imported: Imported,
    /// The files read (shared with the evaluator, which writes no picture over them).
    pub(crate) files: crate::files::SessionFiles,
    /// In the REPL a declaration may replace an earlier one of the same name.
    pub allow_redeclare: bool,
    /// The signatures of host functions, numbered after the built-ins.
    native_count: u32,
    /// The changes to the global scope since the oldest open mark, oldest first.
    undo: Vec<Undo>,
    open_marks: usize,
    /// Whether the last check made a function (a declaration or a lambda), whose code, and
    /// so the spans into its source, may outlive the run.
    pub(crate) made_functions: bool,
}

/// A change to the global scope, as the undo log records it.
#[derive(Clone, Debug)]
enum Undo {
    /// A binding was pushed onto the list of this name.
    Bound(Rc<str>),
    /// The list of this name was changed otherwise (a REPL redeclaration); what it held.
    Replaced(Rc<str>, Vec<Binding>),
}

/// Where a session stood when a check began: [`Session::rollback`] returns to it and
/// [`Session::commit`] keeps what came after.
#[must_use]
#[derive(Debug)]
pub struct Mark {
    undo: usize,
    global_types: usize,
    imported: usize,
    scopes: usize,
}

/// The files imported so far, in order (so that a failed check can forget its own).
#[derive(Clone, Debug, Default)]
struct Imported {
    set: HashSet<PathBuf>,
    /// The files added since the oldest open mark, oldest first.
    order: Vec<PathBuf>,
}

impl Imported {
    fn contains(&self, path: &PathBuf) -> bool {
        self.set.contains(path)
    }
    fn insert(&mut self, path: PathBuf) -> bool {
        let new = self.set.insert(path.clone());
        if new {
            self.order.push(path);
        }
        new
    }
    fn truncate(&mut self, len: usize) {
        for p in self.order.drain(len.min(self.order.len())..) {
            self.set.remove(&p);
        }
    }
}

/// The slots the prelude gives to well-known globals the library reads.
pub mod well_known {
    pub const CURRENTPEN: &str = "currentpen";
    pub const CURRENTPROJECTION: &str = "currentprojection";
}

impl Default for Session {
    fn default() -> Self {
        Self::new()
    }
}

impl Session {
    /// A session with the prelude: every built-in and constant in scope.
    pub fn new() -> Self {
        let mut prelude = Scope::default();
        for (id, entry) in stdlib::builtins().iter().enumerate() {
            if entry.sig.name.starts_with("__") {
                continue;
            }
            let sig = Rc::new(entry.sig.clone());
            prelude
                .names
                .entry(sig.name.clone())
                .or_default()
                .push(Binding {
                    ty: sig.function_type(),
                    meaning: Meaning::Builtin { id: id as u32, sig },
                });
        }
        let mut global_types = Vec::new();
        for (c, ty) in stdlib::constants() {
            let slot = global_types.len() as u32;
            global_types.push(ty.clone());
            prelude
                .names
                .entry(c.name.into())
                .or_default()
                .push(Binding {
                    meaning: Meaning::Var {
                        level: 0,
                        slot,
                        boxed: false,
                    },
                    ty: ty.clone(),
                });
        }
        Session {
            scopes: vec![prelude, Scope::default()],
            global_types,
            sources: SourceMap::default(),
            file_paths: HashMap::new(),
            imported: Imported::default(),
            files: crate::files::SessionFiles::default(),
            allow_redeclare: false,
            native_count: 0,
            undo: Vec::new(),
            open_marks: 0,
            made_functions: false,
        }
    }

    /// The values of the prelude's globals, in slot order.
    pub fn prelude_values() -> Vec<Value> {
        stdlib::constants()
            .iter()
            .map(|(c, _)| c.value.clone())
            .collect()
    }

    /// The global slot of a prelude constant.
    pub fn global_slot(&self, name: &str) -> Option<u32> {
        self.scopes.iter().rev().find_map(|s| {
            s.names
                .get(name)?
                .iter()
                .rev()
                .find_map(|b| match b.meaning {
                    Meaning::Var { level: 0, slot, .. } => Some(slot),
                    _ => None,
                })
        })
    }

    /// Registers a host function; returns its built-in id.
    pub fn add_native(&mut self, sig: Signature) -> u32 {
        let id = stdlib::builtins().len() as u32 + self.native_count;
        self.native_count += 1;
        let sig = Rc::new(sig);
        self.scopes[0]
            .names
            .entry(sig.name.clone())
            .or_default()
            .push(Binding {
                ty: sig.function_type(),
                meaning: Meaning::Builtin { id, sig },
            });
        id
    }

    /// Declares a global variable from the host; returns its slot.
    pub fn add_global(&mut self, name: &str, ty: Type) -> u32 {
        let slot = self.global_types.len() as u32;
        self.global_types.push(ty.clone());
        let name: Rc<str> = name.into();
        let scope = &mut self.scopes[1];
        let list = scope.names.entry(name).or_default();
        list.retain(|b| !matches!(b.meaning, Meaning::Var { .. }));
        list.push(Binding {
            meaning: Meaning::Var {
                level: 0,
                slot,
                boxed: false,
            },
            ty,
        });
        slot
    }

    /// The variables the user (or host) declared at top level, in the order of their
    /// (latest) declaration, for `:vars`.
    pub fn user_globals(&self) -> Vec<(Rc<str>, u32)> {
        let mut vars: Vec<(Rc<str>, u32)> = self.scopes[1]
            .names
            .iter()
            .filter_map(|(name, list)| {
                let slot = list
                    .iter()
                    .filter_map(|b| match b.meaning {
                        Meaning::Var { slot, .. } => Some(slot),
                        _ => None,
                    })
                    .max()?;
                Some((name.clone(), slot))
            })
            .collect();
        vars.sort_by_key(|&(_, slot)| slot);
        vars
    }

    /// Opens a mark: from now until it is committed or rolled back, changes to the global
    /// scope are logged. Marks nest.
    pub fn mark(&mut self) -> Mark {
        self.open_marks += 1;
        Mark {
            undo: self.undo.len(),
            global_types: self.global_types.len(),
            imported: self.imported.order.len(),
            scopes: self.scopes.len(),
        }
    }

    /// Keeps what was declared since the mark.
    pub fn commit(&mut self, mark: Mark) {
        let _ = mark;
        self.close_mark();
    }

    /// Undoes every declaration, import and global slot since the mark (newest first).
    pub fn rollback(&mut self, mark: Mark) {
        self.scopes.truncate(mark.scopes.max(2));
        while self.undo.len() > mark.undo {
            let Some(change) = self.undo.pop() else { break };
            let names = &mut self.scopes[1].names;
            match change {
                Undo::Bound(name) => {
                    if let Some(list) = names.get_mut(&name) {
                        list.pop();
                        if list.is_empty() {
                            names.remove(&name);
                        }
                    }
                }
                Undo::Replaced(name, old) => {
                    if old.is_empty() {
                        names.remove(&name);
                    } else {
                        names.insert(name, old);
                    }
                }
            }
        }
        self.global_types.truncate(mark.global_types);
        self.imported.truncate(mark.imported);
        self.close_mark();
    }

    fn close_mark(&mut self) {
        self.open_marks = self.open_marks.saturating_sub(1);
        if self.open_marks == 0 {
            // No one can roll back any more: the log would only grow.
            self.undo.clear();
            self.imported.order.clear();
        }
    }

    /// Whether changes to the global scope must be logged now.
    fn logging(&self) -> bool {
        self.open_marks > 0 && self.scopes.len() == 2
    }

    /// The type and slot of a global variable the user (or host) declared.
    pub fn lookup_global(&self, name: &str) -> Option<(u32, Type)> {
        self.scopes.iter().rev().find_map(|s| {
            s.names
                .get(name)?
                .iter()
                .rev()
                .find_map(|b| match b.meaning {
                    Meaning::Var { level: 0, slot, .. } => Some((slot, b.ty.clone())),
                    _ => None,
                })
        })
    }

    /// Signatures of every function named `name` visible at top level (user ones first).
    pub fn signatures(&self, name: &str) -> Vec<Rc<Signature>> {
        let mut out = Vec::new();
        for s in self.scopes.iter().rev() {
            for b in s.names.get(name).into_iter().flatten() {
                match &b.meaning {
                    Meaning::Function { sig, .. } | Meaning::Builtin { sig, .. } => {
                        out.push(sig.clone())
                    }
                    _ => {}
                }
            }
        }
        out
    }

    /// Every name visible at top level, for completion.
    pub fn visible_names(&self) -> Vec<Rc<str>> {
        let mut names: Vec<Rc<str>> = self
            .scopes
            .iter()
            .flat_map(|s| s.names.keys().cloned())
            .collect();
        names.sort();
        names.dedup();
        names
    }

    /// Records the directory a file came from, for resolving its imports.
    pub fn set_file_path(&mut self, file: u32, path: PathBuf) {
        self.file_paths.insert(file, path);
    }
}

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
}

/// A checked argument, before the overload is chosen.
enum ArgVal {
    Ready(Ex, Type),
    /// A name with several function overloads: which one depends on the parameter type.
    Overloads(Vec<Binding>, Span, Rc<str>),
}

pub struct Checker<'s> {
    session: &'s mut Session,
    diags: Vec<Diagnostic>,
    fns: Vec<FnCtx>,
    import_stack: Vec<PathBuf>,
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
}

/// How many statements and expressions are checked between two questions to the guard.
const GUARD_EVERY: u32 = 256;

/// How many unknown names get a suggestion, at most, in one check.
const MAX_SUGGESTIONS: usize = 100;

/// How many overloads one error lists (then "… and N more").
const MAX_LISTED_CANDIDATES: usize = 8;

/// How many parameter types an ambiguity error names.
const MAX_LISTED_TYPES: usize = 4;

const MAX_EXPR_DEPTH: usize = 5_000;

/// The result of checking one top-level program.
pub struct Checked {
    pub program: Vec<St>,
    /// The number of global slots the program needs.
    pub globals: usize,
}

/// A signature as an error lists it: cut short past a line's worth of parameters.
fn listed(sig: &Signature) -> String {
    const LONGEST: usize = 160;
    let text = sig.to_string();
    match text.char_indices().nth(LONGEST) {
        Some((i, _)) => format!("{} …)", &text[..i]),
        None => text,
    }
}

fn err(span: Span, msg: impl Into<String>) -> Diagnostic {
    Diagnostic::new(Phase::Type, span, msg)
}

fn ex(kind: ExKind, span: Span) -> Ex {
    Ex { kind, span }
}

/// The signature of calling a function value: its parameters have no names or defaults.
fn value_signature(name: Rc<str>, ft: &crate::types::FunctionType) -> Signature {
    Signature {
        name,
        ret: ft.ret.clone(),
        params: ft
            .params
            .iter()
            .enumerate()
            .map(|(i, t)| ParamSig {
                name: format!("#{i}").into(),
                ty: t.clone(),
                default: DefaultArg::Required,
            })
            .collect(),
        variadic: false,
    }
}

/// Marks an operation on operands of type `operand` for the evaluator's unboxed path.
fn unbox(e: Ex, operand: &Type) -> Ex {
    let span = e.span;
    match e.into_kind() {
        ExKind::Binary(op, a, b) => match op.unboxed_on(operand) {
            Some(k) => ex(ExKind::Unboxed(k, op, a, b), span),
            None => ex(ExKind::Binary(op, a, b), span),
        },
        kind => ex(kind, span),
    }
}

impl<'s> Checker<'s> {
    pub fn new(session: &'s mut Session) -> Self {
        let next = session.global_types.len() as u32;
        session.made_functions = false;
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
            }],
            import_stack: Vec::new(),
            depth: 0,
            too_deep: false,
            declared: HashMap::new(),
            guard: None,
            work: 0,
            stopped: false,
            suggested: 0,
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

    // ----- scopes and names -----

    fn scopes(&mut self) -> &mut Vec<Scope> {
        &mut self.session.scopes
    }

    fn push_scope(&mut self) {
        self.scopes().push(Scope::default());
    }

    fn pop_scope(&mut self) {
        self.scopes().pop();
    }

    fn level(&self) -> usize {
        self.fns.len() - 1
    }

    fn cur(&mut self) -> &mut FnCtx {
        let n = self.fns.len() - 1;
        &mut self.fns[n]
    }

    fn alloc_slot(&mut self, ty: &Type) -> u32 {
        let f = self.cur();
        let slot = f.next_slot;
        f.next_slot += 1;
        f.frame_size = f.frame_size.max(f.next_slot);
        if self.level() == 0 {
            let n = slot as usize + 1;
            self.grow_globals(n);
            self.session.global_types[slot as usize] = ty.clone();
        }
        slot
    }

    /// Declares a variable in the innermost scope and returns where it lives.
    fn declare_var(&mut self, name: &ast::Ident, ty: Type) -> Place {
        let level = self.level();
        let boxed = self.in_cell(&name.name);
        self.check_redeclaration(name, None);
        let slot = self.alloc_slot(&ty);
        let binding = Binding {
            meaning: Meaning::Var { level, slot, boxed },
            ty,
        };
        self.bind(name, binding);
        place_of(level, slot, boxed)
    }

    /// Whether a variable declared here may be captured, so lives in a cell that its
    /// declaration makes anew each time it runs: a closure made in one iteration of a loop
    /// keeps that iteration's variable. The script's top scope runs once, so its variables
    /// stay plain globals (the REPL and the embedding API read them by slot).
    fn in_cell(&mut self, name: &str) -> bool {
        (self.level() > 0 || self.session.scopes.len() > 2) && self.cur().boxed_names.contains(name)
    }

    fn bind(&mut self, name: &ast::Ident, binding: Binding) {
        if self.session.logging() {
            self.session.undo.push(Undo::Bound(name.name.clone()));
        }
        let scope = self.scopes().last_mut().expect("a scope is always open");
        scope
            .names
            .entry(name.name.clone())
            .or_default()
            .push(binding);
    }

    /// A second declaration of a name in one scope is an error (except the REPL, where it
    /// replaces the first, and function overloads with different parameter types).
    fn check_redeclaration(&mut self, name: &ast::Ident, sig: Option<&Signature>) {
        let redeclare = self.session.allow_redeclare && self.session.scopes.len() == 2;
        let logging = self.session.logging();
        let scope = self
            .session
            .scopes
            .last_mut()
            .expect("a scope is always open");
        let Some(list) = scope.names.get_mut(&name.name) else {
            return;
        };
        if redeclare {
            let replaced = |b: &Binding| match (&b.meaning, sig) {
                (Meaning::Function { sig: old, .. }, Some(new)) => {
                    old.function_type() == new.function_type()
                }
                _ => true,
            };
            if list.iter().any(replaced) {
                if logging {
                    let old = list.clone();
                    self.session
                        .undo
                        .push(Undo::Replaced(name.name.clone(), old));
                }
                list.retain(|b| !replaced(b));
            }
            return;
        }
        let clash = list.iter().any(|b| match (&b.meaning, sig) {
            (Meaning::Function { sig: old, .. }, Some(new)) => old
                .params
                .iter()
                .map(|p| &p.ty)
                .eq(new.params.iter().map(|p| &p.ty)),
            (Meaning::Function { .. }, None) | (Meaning::Var { .. }, _) | (Meaning::Type, _) => {
                true
            }
            (Meaning::Builtin { .. }, _) => false,
        });
        if clash {
            self.diags.push(err(
                name.span,
                format!("`{}` is already declared in this scope", name.name),
            ));
        }
    }

    /// Every binding of a name, innermost scope first, grouped by scope.
    fn lookup(&self, name: &str) -> Vec<Vec<Binding>> {
        self.session
            .scopes
            .iter()
            .rev()
            .filter_map(|s| {
                s.names
                    .get(name)
                    .map(|v| v.iter().rev().cloned().collect::<Vec<_>>())
            })
            .collect()
    }

    /// The place of a variable seen from the current function, capturing it if it belongs to
    /// an enclosing one.
    fn resolve_place(&mut self, level: usize, slot: u32, boxed: bool, span: Span) -> Place {
        let here = self.level();
        if level == 0 && !boxed {
            return Place::Global(slot);
        }
        if level == here {
            return place_of(level, slot, boxed);
        }
        if !boxed {
            // The pre-scan marks every name a nested function mentions, so this means a bug.
            self.diags.push(err(
                span,
                "internal error: a captured variable is not boxed",
            ));
            return Place::Global(0);
        }
        self.capture_into(here, level, slot)
    }

    fn capture_into(&mut self, fn_index: usize, level: usize, slot: u32) -> Place {
        if let Some(&i) = self.fns[fn_index].capture_map.get(&(level, slot)) {
            return Place::Capture(i);
        }
        let outer = if fn_index - 1 == level {
            place_of(level, slot, true)
        } else {
            self.capture_into(fn_index - 1, level, slot)
        };
        let f = &mut self.fns[fn_index];
        let i = f.captures.len() as u32;
        f.captures.push(outer);
        f.capture_map.insert((level, slot), i);
        Place::Capture(i)
    }

    fn suggest(&self, name: &str) -> Option<String> {
        let mut best: Option<(usize, Rc<str>)> = None;
        let candidates = self
            .session
            .scopes
            .iter()
            .flat_map(|s| s.names.keys().cloned());
        for c in candidates.chain(Type::NAMES.iter().map(|&n| Rc::from(n))) {
            let d = edit_distance(name, &c);
            let limit = if name.chars().count() <= 3 { 1 } else { 2 };
            if d <= limit
                && d > 0
                && best
                    .as_ref()
                    .is_none_or(|(bd, bc)| (d, c.len(), &*c) < (*bd, bc.len(), &**bc))
            {
                best = Some((d, c));
            }
        }
        best.map(|(_, c)| c.to_string())
    }

    fn unknown_name(&mut self, id: &ast::Ident) {
        let mut d = err(id.span, format!("unknown name `{}`", id.name))
            .with_label("not declared here or in any enclosing scope");
        match self.declared.get(&id.name) {
            Some(at) if at.start > id.span.start && at.file == id.span.file => {
                let (line, _) = self.session.sources.line_col(at.file, at.start);
                d = d.with_note(format!(
                    "`{}` is declared later, on line {line}: move the declaration above its first use",
                    id.name
                ));
            }
            _ => {
                self.suggested += 1;
                if self.suggested <= MAX_SUGGESTIONS {
                    if let Some(s) = self.suggest(&id.name) {
                        d = d.with_note(format!("did you mean `{s}`?"));
                    }
                }
            }
        }
        self.diags.push(d);
    }

    // ----- types -----

    fn resolve_type(&mut self, t: &TypeExpr) -> Type {
        match &t.kind {
            TypeExprKind::Named(id) => {
                if let Some(ty) = Type::from_name(&id.name) {
                    return ty;
                }
                for group in self.lookup(&id.name) {
                    for b in group {
                        if let Meaning::Type = b.meaning {
                            return b.ty;
                        }
                    }
                }
                let mut d = err(id.span, format!("unknown type `{}`", id.name));
                self.suggested += 1;
                if self.suggested <= MAX_SUGGESTIONS {
                    if let Some(s) = self.suggest(&id.name) {
                        d = d.with_note(format!("did you mean `{s}`?"));
                    }
                }
                self.diags.push(d);
                Type::Error
            }
            TypeExprKind::Array(inner) => Type::array(self.resolve_type(inner)),
            TypeExprKind::Function { ret, params } => {
                let ret = self.resolve_type(ret);
                let params = params.iter().map(|p| self.resolve_type(p)).collect();
                Type::function(ret, params)
            }
        }
    }

    // ----- statements -----

    fn block(&mut self, stmts: &[Stmt]) -> Vec<St> {
        self.push_scope();
        let mut out = Vec::new();
        for s in stmts {
            self.stmt(s, &mut out);
        }
        self.pop_scope();
        out
    }

    /// A statement in its own scope (the body of an `if` or a loop).
    fn sub_stmt(&mut self, s: &Stmt) -> Box<St> {
        let body = self.block(std::slice::from_ref(s));
        Box::new(match <[St; 1]>::try_from(body) {
            Ok([one]) => one,
            Err(body) => St {
                kind: StKind::Block(body),
                span: s.span,
            },
        })
    }

    fn cond(&mut self, e: &Expr) -> Ex {
        let checked = self.expr(e, Some(&Type::Bool));
        self.condition_of(checked, e.span)
    }

    /// A checked expression used as a condition: it must be a bool.
    fn condition_of(&mut self, (x, t): (Ex, Type), span: Span) -> Ex {
        if t != Type::Bool && t != Type::Error {
            self.diags
                .push(err(span, format!("a condition must be a bool, found {t}")));
        }
        x
    }

    fn stmt(&mut self, s: &Stmt, out: &mut Vec<St>) {
        let span = s.span;
        if self.tick(span) {
            return;
        }
        let st = |kind| St { kind, span };
        match &s.kind {
            StmtKind::Empty => {}
            StmtKind::Expr(e) => {
                let (x, _) = self.expr(e, None);
                out.push(st(StKind::Expr(x)));
            }
            StmtKind::VarDecl { ty, vars } => {
                let declared = ty.as_ref().map(|t| self.resolve_type(t));
                for v in vars {
                    let (init, ty) = match (&declared, &v.init) {
                        (Some(t), Some(e)) => {
                            let (x, xt) = self.expr(e, Some(t));
                            (
                                self.coerce(x, &xt, t, e.span, "as the initial value"),
                                t.clone(),
                            )
                        }
                        (Some(t), None) => (self.default_value(t, v.name.span), t.clone()),
                        (None, Some(e)) => {
                            let t = self.expr(e, None);
                            if t.1 == Type::Void {
                                self.diags
                                    .push(err(e.span, "cannot declare a variable of type void"));
                            }
                            t
                        }
                        (None, None) => {
                            self.diags.push(err(
                                v.name.span,
                                "`var` needs an initial value to infer the type from",
                            ));
                            (ex(ExKind::Const(Value::Void), span), Type::Error)
                        }
                    };
                    if ty == Type::Void {
                        self.diags
                            .push(err(v.name.span, "a variable cannot have type void"));
                    }
                    let place = self.declare_var(&v.name, ty);
                    out.push(st(StKind::Declare(place, init)));
                }
            }
            StmtKind::Function(def) => self.function_decl(def, out),
            StmtKind::Block(body) => {
                let b = self.block(body);
                out.push(st(StKind::Block(b)));
            }
            StmtKind::If {
                cond,
                then,
                otherwise,
            } => {
                let c = self.cond(cond);
                let t = self.sub_stmt(then);
                let o = otherwise.as_ref().map(|o| self.sub_stmt(o));
                out.push(st(StKind::If(c, t, o)));
            }
            StmtKind::While { cond, body } => {
                let c = self.cond(cond);
                let b = self.loop_body(body);
                out.push(st(StKind::While(c, b)));
            }
            StmtKind::DoWhile { body, cond } => {
                let b = self.loop_body(body);
                let c = self.cond(cond);
                out.push(st(StKind::DoWhile(b, c)));
            }
            StmtKind::For {
                init,
                cond,
                step,
                body,
            } => {
                self.push_scope();
                let mut init_ir = Vec::new();
                if let Some(i) = init {
                    self.stmt(i, &mut init_ir);
                }
                let c = cond.as_ref().map(|c| self.cond(c));
                let step_ir = step.iter().map(|e| self.expr(e, None).0).collect();
                let b = self.loop_body(body);
                self.pop_scope();
                out.push(st(StKind::For {
                    init: init_ir,
                    cond: c,
                    step: step_ir,
                    body: b,
                }));
            }
            StmtKind::ForEach {
                ty,
                var,
                iterable,
                body,
            } => {
                let (arr, at) = self.expr(iterable, None);
                let elem = match &at {
                    Type::Array(e) => (**e).clone(),
                    Type::Error => Type::Error,
                    other => {
                        self.diags.push(err(
                            iterable.span,
                            format!("`for (… : x)` needs an array, found {other}"),
                        ));
                        Type::Error
                    }
                };
                let var_ty = match ty {
                    Some(t) => {
                        let t = self.resolve_type(t);
                        if elem.widening_cost(&t) != Some(0) {
                            self.diags.push(err(
                                var.span,
                                format!("the loop variable is {t} but the array holds {elem}"),
                            ));
                        }
                        t
                    }
                    None => elem,
                };
                self.push_scope();
                let place = self.declare_var(var, var_ty);
                let b = self.loop_body(body);
                self.pop_scope();
                out.push(st(StKind::ForEach {
                    var: place,
                    array: arr,
                    body: b,
                }));
            }
            StmtKind::Break | StmtKind::Continue => {
                if self.cur().loop_depth == 0 {
                    let what = if matches!(s.kind, StmtKind::Break) {
                        "break"
                    } else {
                        "continue"
                    };
                    self.diags
                        .push(err(span, format!("`{what}` outside a loop")));
                }
                out.push(st(if matches!(s.kind, StmtKind::Break) {
                    StKind::Break
                } else {
                    StKind::Continue
                }));
            }
            StmtKind::Return(e) => {
                if self.level() == 0 {
                    self.diags.push(err(span, "`return` outside a function"));
                }
                let ret = self.cur().ret.clone();
                let value = match (e, &ret) {
                    (None, Type::Void) => None,
                    (None, t) => {
                        self.diags
                            .push(err(span, format!("this function must return a {t}")));
                        None
                    }
                    (Some(e), Type::Void) if self.level() > 0 => {
                        self.diags
                            .push(err(e.span, "a void function cannot return a value"));
                        None
                    }
                    (Some(e), t) => {
                        let (x, xt) = self.expr(e, Some(t));
                        Some(self.coerce(x, &xt, t, e.span, "as the return value"))
                    }
                };
                out.push(st(StKind::Return(value)));
            }
            StmtKind::Typedef { name, ty } => {
                let t = self.resolve_type(ty);
                self.check_redeclaration(name, None);
                self.bind(
                    name,
                    Binding {
                        meaning: Meaning::Type,
                        ty: t,
                    },
                );
            }
            StmtKind::Import(imp) => self.import(imp, span, out),
        }
    }

    fn loop_body(&mut self, body: &Stmt) -> Box<St> {
        self.cur().loop_depth += 1;
        let b = self.sub_stmt(body);
        self.cur().loop_depth -= 1;
        b
    }

    fn import(&mut self, imp: &ast::Import, span: Span, out: &mut Vec<St>) {
        match imp {
            ast::Import::Module(id) => {
                const MODULES: &[&str] = &["three", "graph3", "graph", "math", "plain", "dq"];
                if !MODULES.contains(&&*id.name) {
                    self.diags.push(
                        err(id.span, format!("unknown module `{}`", id.name))
                            .with_note("drawing is always available; to run a file write `import \"file.dq\";`"),
                    );
                }
            }
            ast::Import::File { path, span: pspan } => {
                if self.level() != 0 || self.session.scopes.len() != 2 {
                    self.diags
                        .push(err(span, "`import` is only allowed at the top level"));
                    return;
                }
                let base = self
                    .session
                    .file_paths
                    .get(&pspan.file)
                    .and_then(|p| p.parent().map(Path::to_path_buf));
                let full = base.unwrap_or_default().join(&**path);
                let key = std::fs::canonicalize(&full).unwrap_or_else(|_| full.clone());
                if self.import_stack.contains(&key) {
                    self.diags.push(err(
                        *pspan,
                        format!("import cycle: `{path}` is already being imported (directly or through other files)"),
                    ));
                    return;
                }
                if self.session.imported.contains(&key) {
                    return;
                }
                let text = match self.session.files.read_source(&full) {
                    Ok(t) => t,
                    Err(e) => {
                        self.diags.push(err(
                            *pspan,
                            format!("cannot import `{}`: {e}", full.display()),
                        ));
                        return;
                    }
                };
                let file = self
                    .session
                    .sources
                    .add(full.display().to_string(), text.as_str());
                self.session.file_paths.insert(file, full.clone());
                let (program, syntax) = crate::syntax::parse_program(&text, file);
                if !syntax.is_empty() {
                    self.diags.extend(syntax);
                    return;
                }
                self.session.imported.insert(key.clone());
                self.import_stack.push(key);
                let mut body = Vec::new();
                for s in &program.stmts {
                    self.top_level_stmt(s, &mut body);
                }
                self.import_stack.pop();
                out.push(St {
                    kind: StKind::Block(body),
                    span,
                });
            }
        }
    }

    fn signature_of(&mut self, def: &ast::FunctionDef, name: Rc<str>) -> Signature {
        let ret = self.resolve_type(&def.ret);
        let params = def
            .params
            .iter()
            .map(|p| ParamSig {
                name: p.name.name.clone(),
                ty: self.resolve_type(&p.ty),
                default: if p.default.is_some() {
                    DefaultArg::Callee
                } else {
                    DefaultArg::Required
                },
            })
            .collect();
        Signature {
            name,
            ret,
            params,
            variadic: false,
        }
    }

    fn function_decl(&mut self, def: &Rc<ast::FunctionDef>, out: &mut Vec<St>) {
        let Some(name) = &def.name else { return };
        let sig = Rc::new(self.signature_of(def, name.name.clone()));
        let level = self.level();
        let boxed = self.in_cell(&name.name);
        self.check_redeclaration(name, Some(&sig));
        let ty = sig.function_type();
        let slot = self.alloc_slot(&ty);
        self.bind(
            name,
            Binding {
                meaning: Meaning::Function {
                    level,
                    slot,
                    boxed,
                    sig: sig.clone(),
                },
                ty,
            },
        );
        let place = place_of(level, slot, boxed);
        let closure = self.function_body(def, &sig);
        // An empty cell first, so that a nested function can capture itself.
        out.push(St {
            kind: StKind::Declare(place, ex(ExKind::Const(Value::Void), def.span)),
            span: def.span,
        });
        out.push(St {
            kind: StKind::Expr(ex(ExKind::Store(place, Box::new(closure)), def.span)),
            span: def.span,
        });
    }

    /// Checks a function's body in a new frame; returns the expression that makes its closure.
    fn function_body(&mut self, def: &ast::FunctionDef, sig: &Signature) -> Ex {
        self.session.made_functions = true;
        self.fns.push(FnCtx {
            next_slot: 0,
            frame_size: 0,
            ret: sig.ret.clone(),
            captures: Vec::new(),
            capture_map: HashMap::new(),
            boxed_names: scan::names_in_nested_functions(&def.params, &def.body),
            loop_depth: 0,
        });
        self.push_scope();
        // Defaults are checked in the callee's frame before the parameters exist.
        let mut defaults = Vec::new();
        for (i, (p, ps)) in def.params.iter().zip(&sig.params).enumerate() {
            if let Some(d) = &p.default {
                let (x, t) = self.expr(d, Some(&ps.ty));
                defaults.push((
                    i,
                    self.coerce(x, &t, &ps.ty, d.span, "as the default value"),
                ));
            }
        }
        let mut boxed_params = Vec::new();
        for (p, ps) in def.params.iter().zip(&sig.params) {
            if let Place::LocalCell(slot) = self.declare_var(&p.name, ps.ty.clone()) {
                boxed_params.push(slot);
            }
        }
        let mut body = Vec::new();
        for s in &def.body {
            self.stmt(s, &mut body);
        }
        if sig.ret != Type::Void && sig.ret != Type::Error && !always_returns(&def.body) {
            let at = def.name.as_ref().map_or(def.span, |n| n.span);
            self.diags.push(
                err(at, {
                    let ret = sig.ret.to_string();
                    let article = if ret.starts_with(['a', 'e', 'i', 'o', 'u']) {
                        "an"
                    } else {
                        "a"
                    };
                    format!("`{}` may end without returning {article} {ret}", sig.name)
                })
                .with_note("add a `return` at the end of the function body"),
            );
        }
        self.pop_scope();
        let f = self.fns.pop().expect("pushed above");
        let func = Rc::new(FunctionIr {
            name: sig.name.clone(),
            span: def.span,
            ret: sig.ret.clone(),
            arity: sig.params.len(),
            defaults,
            boxed_params,
            frame_size: f.frame_size as usize,
            body,
        });
        ex(
            ExKind::MakeClosure {
                func,
                captures: f.captures,
            },
            def.span,
        )
    }

    /// The zero value of a type, made fresh each time for arrays.
    fn default_value(&mut self, t: &Type, span: Span) -> Ex {
        use crate::algebra::{Dual, DualQuat, Quat, Vec2, Vec3};
        let v = match t {
            Type::Bool => Value::Bool(false),
            Type::Int => Value::Int(0),
            Type::Real => Value::Real(0.0),
            Type::String => Value::string(""),
            Type::Pair => Value::Pair(Vec2::ZERO),
            Type::Triple => Value::Triple(Vec3::ZERO),
            Type::Dual => Value::Dual(Dual::new(0.0, 0.0)),
            Type::Quat => Value::Quat(Quat::new(0.0, 0.0, 0.0, 0.0)),
            Type::DualQuat => Value::DualQuat(DualQuat::new(
                Quat::new(0.0, 0.0, 0.0, 0.0),
                Quat::new(0.0, 0.0, 0.0, 0.0),
            )),
            Type::Array(_) => {
                return ex(
                    ExKind::NewArray {
                        sizes: vec![ex(ExKind::Const(Value::Int(0)), span)],
                        fill: Value::Void,
                    },
                    span,
                )
            }
            Type::Pen => Value::Pen(Rc::new(crate::render::Pen::default())),
            Type::Path => Value::Path(Rc::new(crate::render::Path2 {
                nodes: vec![],
                joins: vec![],
                cyclic: false,
            })),
            Type::Path3 => Value::Path3(Rc::new(crate::render::Path3 {
                nodes: vec![],
                joins: vec![],
                cyclic: false,
            })),
            Type::Light => Value::Light(true),
            Type::Arrow => Value::Arrow(crate::render::ArrowSpec {
                kind: crate::render::Arrow::None,
                size: 6.0,
            }),
            Type::Projection => {
                Value::Projection(Rc::new(crate::render::Picture::new().projection))
            }
            Type::Surface => Value::Surface(Rc::new(crate::render::Surface {
                nu: 0,
                nv: 0,
                points: vec![],
            })),
            _ => Value::Void,
        };
        ex(ExKind::Const(v), span)
    }

    // ----- expressions -----

    fn expr(&mut self, e: &Expr, expected: Option<&Type>) -> (Ex, Type) {
        if self.tick(e.span) {
            return (ex(ExKind::Const(Value::Void), e.span), Type::Error);
        }
        self.depth += 1;
        let r = if self.depth > MAX_EXPR_DEPTH {
            if !std::mem::replace(&mut self.too_deep, true) {
                self.diags.push(
                    err(
                        e.span,
                        format!("expression nested more than {MAX_EXPR_DEPTH} levels deep"),
                    )
                    .with_note("split it: compute parts into variables, or sum an array in a loop"),
                );
            }
            (ex(ExKind::Const(Value::Void), e.span), Type::Error)
        } else {
            stacker::maybe_grow(
                crate::eval::STACK_RED_ZONE,
                crate::eval::STACK_GROWTH,
                || self.expr_inner(e, expected),
            )
        };
        self.depth -= 1;
        r
    }

    fn expr_inner(&mut self, e: &Expr, expected: Option<&Type>) -> (Ex, Type) {
        let span = e.span;
        let k = |kind| ex(kind, span);
        match &e.kind {
            ExprKind::Int(n) => (k(ExKind::Const(Value::Int(*n))), Type::Int),
            ExprKind::Real(x) => (k(ExKind::Const(Value::Real(*x))), Type::Real),
            ExprKind::Str(s) => (k(ExKind::Const(Value::Str(s.clone()))), Type::String),
            ExprKind::Bool(b) => (k(ExKind::Const(Value::Bool(*b))), Type::Bool),
            ExprKind::Cycle => (k(ExKind::Const(Value::Cycle)), Type::Cycle),
            ExprKind::Error => (k(ExKind::Const(Value::Void)), Type::Error),
            ExprKind::Name(id) => self.name(id, expected),
            ExprKind::Tuple(items) => {
                let mut xs = Vec::new();
                for it in items {
                    let (x, t) = self.expr(it, Some(&Type::Real));
                    xs.push(self.coerce(x, &t, &Type::Real, it.span, "as a coordinate"));
                }
                let consts: Option<Vec<f64>> = xs
                    .iter()
                    .map(|x| match &x.kind {
                        ExKind::Const(v) => v.as_real(),
                        _ => None,
                    })
                    .collect();
                match (xs.len(), consts) {
                    (2, Some(c)) => (
                        k(ExKind::Const(Value::Pair(crate::algebra::Vec2::new(
                            c[0], c[1],
                        )))),
                        Type::Pair,
                    ),
                    (3, Some(c)) => (
                        k(ExKind::Const(Value::Triple(crate::algebra::Vec3::new(
                            c[0], c[1], c[2],
                        )))),
                        Type::Triple,
                    ),
                    (2, None) => {
                        let mut it = xs.into_iter();
                        let (a, b) = (it.next(), it.next());
                        match (a, b) {
                            (Some(a), Some(b)) => {
                                (k(ExKind::MakePair(Box::new(a), Box::new(b))), Type::Pair)
                            }
                            _ => (k(ExKind::Const(Value::Void)), Type::Error),
                        }
                    }
                    (3, None) => {
                        let mut it = xs.into_iter();
                        match (it.next(), it.next(), it.next()) {
                            (Some(a), Some(b), Some(c)) => (
                                k(ExKind::MakeTriple(Box::new(a), Box::new(b), Box::new(c))),
                                Type::Triple,
                            ),
                            _ => (k(ExKind::Const(Value::Void)), Type::Error),
                        }
                    }
                    (n, _) => {
                        self.diags.push(err(
                            span,
                            format!("a tuple has 2 (pair) or 3 (triple) coordinates, not {n}"),
                        ));
                        (k(ExKind::Const(Value::Void)), Type::Error)
                    }
                }
            }
            ExprKind::ArrayLit(items) => {
                let elem_expected = expected.and_then(|t| t.element()).cloned();
                let mut xs = Vec::new();
                for it in items {
                    xs.push(self.expr(it, elem_expected.as_ref()));
                }
                let elem = match &elem_expected {
                    Some(t) => t.clone(),
                    None => {
                        let mut acc: Option<Type> = None;
                        for (_, t) in &xs {
                            acc = Some(match acc {
                                None => t.clone(),
                                Some(a) => Type::arithmetic_join(&a, t).unwrap_or(a),
                            });
                        }
                        acc.unwrap_or(Type::Error)
                    }
                };
                let items = xs
                    .into_iter()
                    .zip(items)
                    .map(|((x, t), it)| self.coerce(x, &t, &elem, it.span, "as an array element"))
                    .collect();
                (k(ExKind::MakeArray(items)), Type::array(elem))
            }
            ExprKind::NewArray {
                elem,
                dims: _,
                sizes,
                init,
            } => {
                let full = Type::array(self.resolve_type(elem));
                if let Some(items) = init {
                    let fake = Expr {
                        kind: ExprKind::ArrayLit(items.clone()),
                        span,
                    };
                    let (x, t) = self.expr(&fake, Some(&full));
                    (
                        self.coerce(x, &t, &full, span, "as the initial value"),
                        full,
                    )
                } else {
                    let mut sz = Vec::new();
                    for s in sizes {
                        let (x, t) = self.expr(s, Some(&Type::Int));
                        sz.push(self.coerce(x, &t, &Type::Int, s.span, "as an array length"));
                    }
                    // The innermost sized level holds zeros of what remains.
                    let mut inner = full.clone();
                    for _ in 0..sz.len() {
                        inner = inner.element().cloned().unwrap_or(Type::Error);
                    }
                    let fill = match self.default_value(&inner, span).into_kind() {
                        ExKind::Const(v) => v,
                        _ => Value::array(vec![]),
                    };
                    if matches!(inner, Type::Array(_)) && !sz.is_empty() {
                        // `new real[n][]`: each row its own empty array.
                        sz.push(ex(ExKind::Const(Value::Int(0)), span));
                    }
                    (k(ExKind::NewArray { sizes: sz, fill }), full)
                }
            }
            ExprKind::Lambda(def) => {
                let sig = self.signature_of(def, "lambda".into());
                let c = self.function_body(def, &sig);
                (c, sig.function_type())
            }
            ExprKind::Unary(op, x) => self.unary(*op, x, span, expected),
            ExprKind::Binary(op, a, b) => self.binary_expr(*op, a, b, span, expected),
            ExprKind::Assign { op, target, value } => self.assign(*op, target, value, span),
            ExprKind::IncDec {
                increment,
                prefix,
                target,
            } => {
                let one = Expr {
                    kind: ExprKind::Int(1),
                    span,
                };
                let op = if *increment {
                    BinaryOp::Add
                } else {
                    BinaryOp::Sub
                };
                let (x, t) = self.assign(Some(op), target, &one, span);
                if !matches!(t, Type::Int | Type::Real | Type::Error) {
                    self.diags.push(err(
                        span,
                        format!("`++`/`--` apply to int and real variables, not {t}"),
                    ));
                }
                let x = match x.into_kind() {
                    ExKind::Update {
                        place, op, value, ..
                    } => k(ExKind::Update {
                        place,
                        op,
                        value,
                        yield_old: !prefix,
                    }),
                    ExKind::UpdateIndex {
                        array,
                        index,
                        op,
                        value,
                        ..
                    } => k(ExKind::UpdateIndex {
                        array,
                        index,
                        op,
                        value,
                        yield_old: !prefix,
                    }),
                    other => k(other),
                };
                (x, t)
            }
            ExprKind::Ternary {
                cond,
                then,
                otherwise,
            } => {
                let c = self.cond(cond);
                let (a, at) = self.expr(then, expected);
                let (b, bt) = self.expr(otherwise, expected);
                let t = if at == bt {
                    at.clone()
                } else if let Some(j) = Type::arithmetic_join(&at, &bt) {
                    j
                } else if bt.widening_cost(&at).is_some() {
                    at.clone()
                } else if at.widening_cost(&bt).is_some() {
                    bt.clone()
                } else {
                    self.diags.push(err(
                        span,
                        format!("the branches of `? :` have types {at} and {bt}"),
                    ));
                    Type::Error
                };
                let a = self.coerce(a, &at, &t, then.span, "for this branch");
                let b = self.coerce(b, &bt, &t, otherwise.span, "for this branch");
                (k(ExKind::Ternary(Box::new(c), Box::new(a), Box::new(b))), t)
            }
            ExprKind::Call { callee, args } => self.call(callee, args, span),
            ExprKind::Index { target, index } => {
                let (a, at) = self.expr(target, None);
                let (i, it) = self.expr(index, Some(&Type::Int));
                let i = self.coerce(i, &it, &Type::Int, index.span, "as an index");
                let t = match &at {
                    Type::Array(e) => (**e).clone(),
                    Type::Error => Type::Error,
                    other => {
                        self.diags.push(err(
                            target.span,
                            format!("only arrays can be indexed, not {other}"),
                        ));
                        Type::Error
                    }
                };
                (
                    k(ExKind::Index {
                        array: Box::new(a),
                        index: Box::new(i),
                    }),
                    t,
                )
            }
            ExprKind::Field { target, field } => {
                let (x, t) = self.expr(target, None);
                if let Type::Array(_) = t {
                    if &*field.name == "length" {
                        return (k(ExKind::ArrayLength(Box::new(x))), Type::Int);
                    }
                }
                match field_of(&t, &field.name) {
                    Some((f, ft)) => {
                        if let ExKind::Const(v) = &x.kind {
                            if let Ok(v) = crate::eval::field(v.clone(), f) {
                                return (k(ExKind::Const(v)), ft);
                            }
                        }
                        (k(ExKind::Field(Box::new(x), f)), ft)
                    }
                    None if t == Type::Error => (x, Type::Error),
                    None => {
                        self.diags.push(
                            err(field.span, format!("{t} has no field `{}`", field.name))
                                .with_note(fields_note(&t)),
                        );
                        (x, Type::Error)
                    }
                }
            }
        }
    }

    fn name(&mut self, id: &ast::Ident, expected: Option<&Type>) -> (Ex, Type) {
        let span = id.span;
        let groups = self.lookup(&id.name);
        let Some(first) = groups.first() else {
            self.unknown_name(id);
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        };
        // A variable shadows everything outside its scope.
        if let Some(b) = first
            .iter()
            .find(|b| matches!(b.meaning, Meaning::Var { .. }))
        {
            if let Meaning::Var { level, slot, boxed } = b.meaning {
                let p = self.resolve_place(level, slot, boxed, span);
                return (ex(ExKind::Load(p), span), b.ty.clone());
            }
        }
        let funcs: Vec<Binding> = groups
            .iter()
            .flatten()
            .filter(|b| {
                matches!(
                    b.meaning,
                    Meaning::Function { .. } | Meaning::Builtin { .. }
                )
            })
            .cloned()
            .collect();
        if funcs.is_empty() {
            self.diags
                .push(err(span, format!("`{}` is a type, not a value", id.name)));
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        }
        let chosen = match expected {
            Some(t @ Type::Function(_)) => funcs.iter().find(|b| &b.ty == t).cloned(),
            _ if funcs.len() == 1 => funcs.first().cloned(),
            _ => None,
        };
        match chosen {
            Some(b) => (self.function_value(&b, span), b.ty),
            None => {
                let mut d = err(
                    span,
                    format!(
                        "`{}` has {} overloads; which one is meant here is unclear",
                        id.name,
                        funcs.len()
                    ),
                );
                d = d.with_note(
                    "give the expected function type, e.g. `typedef real F(real); F f = sin;`",
                );
                self.diags.push(d);
                (ex(ExKind::Const(Value::Void), span), Type::Error)
            }
        }
    }

    fn function_value(&mut self, b: &Binding, span: Span) -> Ex {
        match &b.meaning {
            Meaning::Function {
                level, slot, boxed, ..
            } => {
                let p = self.resolve_place(*level, *slot, *boxed, span);
                ex(ExKind::Load(p), span)
            }
            Meaning::Builtin { id, .. } => ex(ExKind::BuiltinValue(*id), span),
            Meaning::Var { level, slot, boxed } => {
                let p = self.resolve_place(*level, *slot, *boxed, span);
                ex(ExKind::Load(p), span)
            }
            Meaning::Type => ex(ExKind::Const(Value::Void), span),
        }
    }

    /// Widens `x` of type `from` to `to`, or reports why it cannot be.
    fn coerce(&mut self, x: Ex, from: &Type, to: &Type, span: Span, verb: &str) -> Ex {
        if from == to || *from == Type::Error || *to == Type::Error || *to == Type::Any {
            return x;
        }
        // An array literal converts element by element.
        let x = match (&x.kind, to) {
            (ExKind::MakeArray(_), Type::Array(target)) => {
                let array_span = x.span;
                match x.into_kind() {
                    ExKind::MakeArray(items) => {
                        let from_elem = from.element().cloned().unwrap_or(Type::Error);
                        let items = items
                            .into_iter()
                            .map(|it| {
                                let s = it.span;
                                self.coerce(it, &from_elem, target, s, verb)
                            })
                            .collect();
                        return ex(ExKind::MakeArray(items), array_span);
                    }
                    kind => ex(kind, array_span),
                }
            }
            _ => x,
        };
        match conversions(from, to) {
            Some(steps) => {
                let mut x = x;
                for c in steps {
                    // A constant converts now, unless converting it fails (reported at run time).
                    let folded = match &x.kind {
                        ExKind::Const(v) => crate::eval::convert(c, v.clone()).ok(),
                        _ => None,
                    };
                    let s = x.span;
                    x = match folded {
                        Some(v) => ex(ExKind::Const(v), s),
                        None => ex(ExKind::Convert(c, Box::new(x)), s),
                    };
                }
                x
            }
            None => {
                let mut d = err(span, format!("expected {to} {verb}, found {from}"));
                d = d.with_label(format!("this is {from}"));
                if from.widening_cost(to).is_none() && to.widening_cost(from).is_some() {
                    d = d.with_note(format!(
                        "DQ never narrows implicitly: {from} does not become {to}"
                    ));
                }
                self.diags.push(d);
                x
            }
        }
    }

    /// The cost of passing an argument to a parameter of type `to`, or `None`.
    fn arg_cost(&self, arg: &ArgVal, to: &Type) -> Option<u32> {
        match arg {
            ArgVal::Ready(x, from) => literal_cost(x, from, to),
            ArgVal::Overloads(bs, _, _) => bs.iter().any(|b| &b.ty == to).then_some(0),
        }
    }

    fn arg_into(&mut self, arg: ArgVal, to: &Type, verb: &str) -> Ex {
        match arg {
            ArgVal::Ready(x, from) => {
                let s = x.span;
                self.coerce(x, &from, to, s, verb)
            }
            ArgVal::Overloads(bs, span, _) => match bs.iter().find(|b| &b.ty == to) {
                Some(b) => {
                    let b = b.clone();
                    self.function_value(&b, span)
                }
                None => ex(ExKind::Const(Value::Void), span),
            },
        }
    }

    fn arg_type_name(arg: &ArgVal) -> String {
        match arg {
            ArgVal::Ready(_, t) => t.to_string(),
            ArgVal::Overloads(_, _, n) => format!("the function `{n}`"),
        }
    }

    fn check_arg(&mut self, a: &ast::Arg) -> ArgVal {
        if let ExprKind::Name(id) = &a.value.kind {
            let groups = self.lookup(&id.name);
            let shadowed = groups
                .first()
                .is_some_and(|g| g.iter().any(|b| matches!(b.meaning, Meaning::Var { .. })));
            if !shadowed {
                let funcs: Vec<Binding> = groups
                    .into_iter()
                    .flatten()
                    .filter(|b| {
                        matches!(
                            b.meaning,
                            Meaning::Function { .. } | Meaning::Builtin { .. }
                        )
                    })
                    .collect();
                if funcs.len() > 1 {
                    return ArgVal::Overloads(funcs, a.value.span, id.name.clone());
                }
            }
        }
        let (x, t) = self.expr(&a.value, None);
        ArgVal::Ready(x, t)
    }

    fn call(&mut self, callee: &Expr, args: &[ast::Arg], span: Span) -> (Ex, Type) {
        // Array methods.
        if let ExprKind::Field { target, field } = &callee.kind {
            let (x, t) = self.expr(target, None);
            if let Type::Array(elem) = &t {
                return self.array_method(x, elem, field, args, span);
            }
            if t != Type::Error {
                self.diags.push(err(
                    field.span,
                    format!("{t} has no method `{}`", field.name),
                ));
            }
            return (x, Type::Error);
        }
        let checked: Vec<(Option<ast::Ident>, ArgVal, Span)> = args
            .iter()
            .map(|a| (a.name.clone(), self.check_arg(a), a.value.span))
            .collect();
        if let ExprKind::Name(id) = &callee.kind {
            let groups = self.lookup(&id.name);
            if groups.is_empty() {
                self.unknown_name(id);
                return (ex(ExKind::Const(Value::Void), span), Type::Error);
            }
            // Candidates scope by scope: an inner scope's match wins over an outer one's.
            let mut all: Vec<(Binding, Rc<Signature>)> = Vec::new();
            let mut shadowing_var = false;
            for group in &groups {
                let mut level_cands = Vec::new();
                for b in group {
                    match &b.meaning {
                        Meaning::Function { sig, .. } | Meaning::Builtin { sig, .. } => {
                            level_cands.push((b.clone(), sig.clone()))
                        }
                        Meaning::Var { .. } => {
                            if let Type::Function(ft) = &b.ty {
                                let sig = value_signature(id.name.clone(), ft);
                                level_cands.push((b.clone(), Rc::new(sig)));
                            }
                            shadowing_var = true;
                        }
                        Meaning::Type => {}
                    }
                }
                if let Some(r) = self.try_overloads(&level_cands, &checked) {
                    return self.finish_call(r, checked, span);
                }
                all.extend(level_cands);
                if shadowing_var {
                    break;
                }
            }
            self.no_match(&id.name, id.span, &all, &checked);
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        }
        // Calling the value of an expression.
        let (f, ft) = self.expr(callee, None);
        let Type::Function(fty) = &ft else {
            if ft != Type::Error {
                self.diags
                    .push(err(callee.span, format!("a {ft} cannot be called")));
            }
            return (f, Type::Error);
        };
        let sig = Rc::new(value_signature("function".into(), fty));
        let binding = Binding {
            meaning: Meaning::Var {
                level: 0,
                slot: 0,
                boxed: false,
            },
            ty: ft.clone(),
        };
        match self.try_overloads(&[(binding.clone(), sig.clone())], &checked) {
            Some((_, _, order, _)) => {
                let args = self.build_args(&sig, order, checked, span);
                (
                    ex(
                        ExKind::CallValue {
                            callee: Box::new(f),
                            args,
                        },
                        span,
                    ),
                    sig.ret.clone(),
                )
            }
            None => {
                self.no_match("this function", callee.span, &[(binding, sig)], &checked);
                (f, Type::Error)
            }
        }
    }

    /// Picks the cheapest matching candidate; `None` if none matches. Reports ambiguity.
    #[allow(clippy::type_complexity)]
    fn try_overloads(
        &mut self,
        cands: &[(Binding, Rc<Signature>)],
        args: &[(Option<ast::Ident>, ArgVal, Span)],
    ) -> Option<(Binding, Rc<Signature>, Vec<Slot>, u32)> {
        let mut best: Option<(Binding, Rc<Signature>, Vec<Slot>, u32)> = None;
        // The signatures that tie with `best`.
        let mut tied: Vec<Rc<Signature>> = Vec::new();
        for (b, sig) in cands {
            if let Some((order, cost)) = self.match_signature(sig, args) {
                match &best {
                    Some((_, _, _, c)) if *c < cost => {}
                    Some((_, _, _, c)) if *c == cost => tied.push(sig.clone()),
                    _ => {
                        tied.clear();
                        best = Some((b.clone(), sig.clone(), order, cost));
                    }
                }
            }
        }
        let Some((_, sig, order, _)) = &best else {
            return None;
        };
        // Ties with the same parameter types are one declaration twice, an error already
        // reported where it was declared (and no tie at all is the common case).
        let same_types = |t: &Signature| {
            t.params.len() == sig.params.len()
                && t.params.iter().zip(&sig.params).all(|(a, b)| a.ty == b.ty)
        };
        if !tied.iter().all(|t| same_types(t)) {
            // The first parameter whose type tells the tied overloads apart; none when they
            // differ only in a defaulted parameter.
            let telling = (0..sig.params.len()).find(|&i| {
                tied.iter()
                    .any(|t| t.params.get(i).is_some_and(|p| p.ty != sig.params[i].ty))
            });
            // The argument that goes to the telling parameter (for the best candidate).
            let arg = match telling.map(|i| order.get(i)) {
                Some(Some(Slot::Arg(ai))) => args.get(*ai),
                _ => None,
            };
            let span = arg.or(args.first()).map_or(Span::default(), |a| a.2);
            // The types the argument could go to: the first few (a script can tie thousands
            // of overloads, and one error must stay short).
            let mut targets: Vec<String> = Vec::new();
            let mut more_targets = false;
            for s in std::iter::once(sig).chain(&tied) {
                if let Some(p) = telling.and_then(|i| s.params.get(i)) {
                    let t = format!("`{}`", p.ty);
                    if !targets.contains(&t) {
                        if targets.len() == MAX_LISTED_TYPES {
                            more_targets = true;
                            break;
                        }
                        targets.push(t);
                    }
                }
            }
            if more_targets {
                targets.push("others".to_string());
            }
            let mut d = err(
                span,
                format!(
                    "the call of `{}` matches several overloads equally well",
                    sig.name
                ),
            )
            .with_label(match arg {
                Some((_, a, _)) => format!(
                    "this {} widens as well to {}",
                    Self::arg_type_name(a),
                    targets.join(" as to ")
                ),
                None => "the arguments fit each candidate below equally well".to_string(),
            });
            for s in std::iter::once(sig)
                .chain(&tied)
                .take(MAX_LISTED_CANDIDATES)
            {
                d = d.with_note(format!("candidate: {}", listed(s)));
            }
            if tied.len() + 1 > MAX_LISTED_CANDIDATES {
                d = d.with_note(format!(
                    "… and {} more",
                    tied.len() + 1 - MAX_LISTED_CANDIDATES
                ));
            }
            if let Some(i) = telling {
                let ty = &sig.params[i].ty;
                d = d.with_note(if sig.params.len() == 1 {
                    format!(
                        "convert the argument to the type you mean, e.g. `{}({ty}(...))`",
                        sig.name
                    )
                } else {
                    format!(
                        "convert argument {} to the type you mean, e.g. `{ty}(...)`",
                        i + 1
                    )
                });
            }
            self.diags.push(d);
        }
        best
    }

    /// Assigns arguments to parameters (positional ones skip a defaulted parameter they
    /// cannot go to, as in Asymptote); returns which argument fills each parameter and the
    /// total widening cost.
    fn match_signature(
        &self,
        sig: &Signature,
        args: &[(Option<ast::Ident>, ArgVal, Span)],
    ) -> Option<(Vec<Slot>, u32)> {
        let mut slots: Vec<Slot> = vec![Slot::Default; sig.params.len()];
        let mut extra = Vec::new();
        let mut cost = 0;
        let mut pi = 0;
        for (ai, (name, a, _)) in args.iter().enumerate() {
            if name.is_some() {
                continue;
            }
            loop {
                let Some(p) = sig.params.get(pi) else {
                    if sig.variadic {
                        extra.push(ai);
                        break;
                    }
                    return None;
                };
                pi += 1;
                if let Some(c) = self.arg_cost(a, &p.ty) {
                    slots[pi - 1] = Slot::Arg(ai);
                    cost += c;
                    break;
                }
                if p.default == DefaultArg::Required {
                    return None;
                }
            }
        }
        for (ai, (name, a, _)) in args.iter().enumerate() {
            let Some(name) = name else { continue };
            let pi = sig.params.iter().position(|p| p.name == name.name)?;
            if slots[pi] != Slot::Default {
                return None;
            }
            cost += self.arg_cost(a, &sig.params[pi].ty)?;
            slots[pi] = Slot::Arg(ai);
        }
        for (s, p) in slots.iter().zip(&sig.params) {
            if *s == Slot::Default && p.default == DefaultArg::Required {
                return None;
            }
        }
        slots.extend(extra.into_iter().map(Slot::Arg));
        Some((slots, cost))
    }

    fn no_match(
        &mut self,
        name: &str,
        span: Span,
        cands: &[(Binding, Rc<Signature>)],
        args: &[(Option<ast::Ident>, ArgVal, Span)],
    ) {
        if args
            .iter()
            .any(|(_, a, _)| matches!(a, ArgVal::Ready(_, Type::Error)))
        {
            return; // already reported
        }
        let shown: Vec<String> = args
            .iter()
            .map(|(n, a, _)| match n {
                Some(n) => format!("{}={}", n.name, Self::arg_type_name(a)),
                None => Self::arg_type_name(a),
            })
            .collect();
        // Named arguments no candidate knows.
        for (n, _, s) in args {
            if let Some(n) = n {
                if !cands
                    .iter()
                    .any(|(_, sig)| sig.params.iter().any(|p| p.name == n.name))
                {
                    self.diags.push(err(
                        n.span.to(*s),
                        format!("`{name}` has no parameter named `{}`", n.name),
                    ));
                    return;
                }
            }
        }
        for (i, (n, _, s)) in args.iter().enumerate() {
            if let Some(n) = n {
                if args[..i]
                    .iter()
                    .any(|(m, _, _)| m.as_ref().is_some_and(|m| m.name == n.name))
                {
                    self.diags.push(err(
                        n.span.to(*s),
                        format!("the argument `{}` is given twice", n.name),
                    ));
                    return;
                }
            }
        }
        let mut d = if cands.len() == 1 {
            err(
                span,
                format!("`{name}` cannot be called with ({})", shown.join(", ")),
            )
        } else {
            err(
                span,
                format!("no overload of `{name}` takes ({})", shown.join(", ")),
            )
        };
        // With one candidate and matching counts, point at the first argument that fails.
        if let [(_, sig)] = cands {
            let positional: Vec<_> = args.iter().filter(|(n, _, _)| n.is_none()).collect();
            if positional.len() == sig.params.len() {
                for ((_, a, s), p) in positional.iter().zip(&sig.params) {
                    if self.arg_cost(a, &p.ty).is_none() {
                        d = err(
                            *s,
                            format!(
                                "argument `{}` of `{name}` must be {}, found {}",
                                p.name,
                                p.ty,
                                Self::arg_type_name(a)
                            ),
                        )
                        .with_note(format!("`{name}` is declared as {}", listed(sig)));
                        self.diags.push(d);
                        return;
                    }
                }
            }
        }
        for (_, sig) in cands.iter().take(MAX_LISTED_CANDIDATES) {
            d = d.with_note(format!("candidate: {}", listed(sig)));
        }
        if cands.len() > MAX_LISTED_CANDIDATES {
            d = d.with_note(format!(
                "… and {} more",
                cands.len() - MAX_LISTED_CANDIDATES
            ));
        }
        self.diags.push(d);
    }

    fn build_args(
        &mut self,
        sig: &Signature,
        order: Vec<Slot>,
        args: Vec<(Option<ast::Ident>, ArgVal, Span)>,
        _span: Span,
    ) -> Vec<Option<Ex>> {
        let mut vals: Vec<Option<ArgVal>> = args.into_iter().map(|(_, a, _)| Some(a)).collect();
        order
            .iter()
            .enumerate()
            .map(|(pi, s)| match s {
                Slot::Arg(ai) => {
                    let a = vals.get_mut(*ai).and_then(Option::take)?;
                    let to = sig.params.get(pi).map_or(Type::Any, |p| p.ty.clone());
                    Some(self.arg_into(a, &to, "as this argument"))
                }
                Slot::Default => None,
            })
            .collect()
    }

    fn finish_call(
        &mut self,
        chosen: (Binding, Rc<Signature>, Vec<Slot>, u32),
        args: Vec<(Option<ast::Ident>, ArgVal, Span)>,
        span: Span,
    ) -> (Ex, Type) {
        let (binding, sig, order, _) = chosen;
        let built = self.build_args(&sig, order, args, span);
        let ret = sig.ret.clone();
        match &binding.meaning {
            Meaning::Builtin { id, .. } => {
                let mut full = Vec::with_capacity(built.len());
                for (pi, a) in built.into_iter().enumerate() {
                    let arg = match a {
                        Some(x) => x,
                        None => match sig.params.get(pi).map(|p| &p.default) {
                            Some(DefaultArg::Value(v)) => ex(ExKind::Const(v.clone()), span),
                            Some(DefaultArg::Name(n)) => {
                                if let Some(prev) = sig
                                    .params
                                    .iter()
                                    .position(|p| &p.name == n)
                                    .and_then(|i| full.get(i))
                                {
                                    let prev: &Ex = prev;
                                    prev.clone()
                                } else {
                                    match self.session.global_slot(n) {
                                        Some(slot) => ex(ExKind::Load(Place::Global(slot)), span),
                                        None => ex(ExKind::Const(Value::Void), span),
                                    }
                                }
                            }
                            _ => ex(ExKind::Const(Value::Void), span),
                        },
                    };
                    full.push(arg);
                }
                (
                    ex(
                        ExKind::CallBuiltin {
                            id: *id,
                            args: full,
                        },
                        span,
                    ),
                    ret,
                )
            }
            _ => {
                let callee = self.function_value(&binding, span);
                (
                    ex(
                        ExKind::CallValue {
                            callee: Box::new(callee),
                            args: built,
                        },
                        span,
                    ),
                    ret,
                )
            }
        }
    }

    fn array_method(
        &mut self,
        x: Ex,
        elem: &Type,
        field: &ast::Ident,
        args: &[ast::Arg],
        span: Span,
    ) -> (Ex, Type) {
        let k = |kind| ex(kind, span);
        let positional: Vec<&ast::Arg> = args.iter().collect();
        if let Some(named) = args.iter().find_map(|a| a.name.as_ref()) {
            self.diags
                .push(err(named.span, "array methods take no named arguments"));
        }
        match (&*field.name, positional.as_slice()) {
            ("push", [a]) => {
                let (v, t) = self.expr(&a.value, Some(elem));
                let v = self.coerce(v, &t, elem, a.value.span, "as an array element");
                (k(ExKind::ArrayPush(Box::new(x), Box::new(v))), Type::Void)
            }
            ("pop", []) => (k(ExKind::ArrayPop(Box::new(x))), elem.clone()),
            ("append", [a]) => {
                let at = Type::array(elem.clone());
                let (v, t) = self.expr(&a.value, Some(&at));
                let v = self.coerce(v, &t, &at, a.value.span, "to append");
                (k(ExKind::ArrayAppend(Box::new(x), Box::new(v))), Type::Void)
            }
            ("push" | "pop" | "append", _) => {
                self.diags.push(
                    err(
                        span,
                        format!("wrong number of arguments to `{}`", field.name),
                    )
                    .with_note("a.push(x), a.pop(), a.append(b)"),
                );
                (x, Type::Error)
            }
            _ => {
                self.diags.push(
                    err(
                        field.span,
                        format!("arrays have no method `{}`", field.name),
                    )
                    .with_note("arrays have .length, .push(x), .pop() and .append(b)"),
                );
                (x, Type::Error)
            }
        }
    }

    fn unary(&mut self, op: UnaryOp, x: &Expr, span: Span, expected: Option<&Type>) -> (Ex, Type) {
        let (v, t) = self.expr(x, expected);
        match op {
            UnaryOp::Plus => {
                if !negatable(&t) {
                    self.diags
                        .push(err(span, format!("unary `+` does not apply to {t}")));
                }
                (v, t)
            }
            UnaryOp::Neg => {
                if !negatable(&t) {
                    self.diags
                        .push(err(span, format!("unary `-` does not apply to {t}")));
                    return (v, Type::Error);
                }
                if let ExKind::Const(c) = &v.kind {
                    if let Ok(c) = crate::eval::unary(UnOp::Neg, c.clone()) {
                        return (ex(ExKind::Const(c), span), t);
                    }
                }
                (ex(ExKind::Unary(UnOp::Neg, Box::new(v)), span), t)
            }
            UnaryOp::Not => {
                if t != Type::Bool && t != Type::Error {
                    self.diags
                        .push(err(span, format!("`!` applies to bool, not {t}")));
                }
                (ex(ExKind::Unary(UnOp::Not, Box::new(v)), span), Type::Bool)
            }
        }
    }

    /// A binary operation, and the chain of binary operations down its left operand: a
    /// left-associative chain (`a + b + c + …`, a long `--` path) nests as deep as it is long,
    /// so its left spine is walked in a loop, not by recursion, and is no nesting at all for
    /// the depth limit. Only the right operands recurse.
    fn binary_expr(
        &mut self,
        op: BinaryOp,
        a: &Expr,
        b: &Expr,
        span: Span,
        expected: Option<&Type>,
    ) -> (Ex, Type) {
        // The operators of the spine, outermost first, each with its right operand, its span
        // and the array type its operands are checked against (a hint for `{…}` literals).
        let mut spine: Vec<(BinaryOp, &Expr, Span, Option<&Type>)> = Vec::new();
        let mut hint = expected.filter(|t| matches!(t, Type::Array(_)));
        let (mut op, mut left, mut right, mut at) = (op, a, b, span);
        loop {
            // The operands of `&&` and `||` are conditions, checked with no hint.
            if matches!(op, BinaryOp::And | BinaryOp::Or) {
                hint = None;
            }
            spine.push((op, right, at, hint));
            match &left.kind {
                ExprKind::Binary(inner, l, r) => {
                    at = left.span;
                    (op, left, right) = (*inner, l, r);
                }
                _ => break,
            }
            if self.tick(at) {
                return (ex(ExKind::Const(Value::Void), span), Type::Error);
            }
        }
        let leaf_is_condition = matches!(op, BinaryOp::And | BinaryOp::Or);
        let mut acc = if leaf_is_condition {
            self.expr(left, Some(&Type::Bool))
        } else {
            self.expr(left, hint)
        };
        let mut acc_span = left.span;
        for (op, right, at, hint) in spine.into_iter().rev() {
            acc = self.binary_step(op, acc, acc_span, right, at, hint);
            acc_span = at;
        }
        acc
    }

    /// One operation of a chain whose left operand is already checked.
    fn binary_step(
        &mut self,
        op: BinaryOp,
        l: (Ex, Type),
        lspan: Span,
        b: &Expr,
        span: Span,
        hint: Option<&Type>,
    ) -> (Ex, Type) {
        if matches!(op, BinaryOp::And | BinaryOp::Or) {
            let x = self.condition_of(l, lspan);
            let y = self.cond(b);
            let kind = if op == BinaryOp::And {
                ExKind::And(Box::new(x), Box::new(y))
            } else {
                ExKind::Or(Box::new(x), Box::new(y))
            };
            return (ex(kind, span), Type::Bool);
        }
        let r = self.expr(b, hint);
        self.binary(op, l, r, span, lspan, b.span)
    }

    /// Types a binary operator on checked operands, inserting the widenings.
    fn binary(
        &mut self,
        op: BinaryOp,
        l: (Ex, Type),
        r: (Ex, Type),
        span: Span,
        lspan: Span,
        rspan: Span,
    ) -> (Ex, Type) {
        use Type::*;
        let (x, lt) = l;
        let (y, rt) = r;
        if lt == Error || rt == Error {
            return (x, Error);
        }
        let mk = |this: &mut Self, bop: BinOp, x: Ex, y: Ex, t: Type| -> (Ex, Type) {
            let e = ex(ExKind::Binary(bop, Box::new(x), Box::new(y)), span);
            (this.fold(e), t)
        };
        // An operation on operands of one type, unboxed where the evaluator can.
        let mk_on = |this: &mut Self, bop: BinOp, x: Ex, y: Ex, operand: &Type, t: Type| {
            let (e, t) = mk(this, bop, x, y, t);
            (unbox(e, operand), t)
        };
        let fail = |this: &mut Self| {
            let d = err(
                span,
                format!("`{}` does not apply to {lt} and {rt}", op.symbol()),
            )
            .with_label(format!("{lt} {} {rt}", op.symbol()));
            let d = match (op, &lt, &rt) {
                (BinaryOp::Mul, Triple, Triple) | (BinaryOp::Mul, Pair, Pair) => d.with_note("use dot(a, b) or cross(a, b)"),
                (BinaryOp::Add | BinaryOp::Sub, Triple, Int | Real) | (BinaryOp::Add | BinaryOp::Sub, Int | Real, Triple) => {
                    d.with_note("a triple becomes a quaternion only beside a quat or dualquat; write quat(r, v) for r + v")
                }
                _ => d,
            };
            this.diags.push(d);
            (ex(ExKind::Const(Value::Void), span), Error)
        };
        let arith = matches!(lt, Int | Real | Dual | Quat | DualQuat | Triple)
            && matches!(rt, Int | Real | Dual | Quat | DualQuat | Triple);
        match op {
            BinaryOp::Add | BinaryOp::Sub | BinaryOp::Mul | BinaryOp::Div => {
                let bop = match op {
                    BinaryOp::Add => BinOp::Add,
                    BinaryOp::Sub => BinOp::Sub,
                    BinaryOp::Mul => BinOp::Mul,
                    _ => BinOp::Div,
                };
                // Vectors scale by reals.
                let vector = |t: &Type| matches!(t, Triple | Pair);
                let scalar = |t: &Type| matches!(t, Int | Real);
                if op == BinaryOp::Mul && vector(&lt) && scalar(&rt) {
                    let y = self.coerce(y, &rt, &Real, rspan, "as a scale factor");
                    return mk(
                        self,
                        BinOp::Scale {
                            scalar_first: false,
                        },
                        x,
                        y,
                        lt,
                    );
                }
                if op == BinaryOp::Mul && scalar(&lt) && vector(&rt) {
                    let x = self.coerce(x, &lt, &Real, lspan, "as a scale factor");
                    return mk(self, BinOp::Scale { scalar_first: true }, x, y, rt);
                }
                if op == BinaryOp::Div && vector(&lt) && scalar(&rt) {
                    let y = self.coerce(y, &rt, &Real, rspan, "as a divisor");
                    return mk(self, BinOp::ScaleDiv, x, y, lt);
                }
                if (lt == Pair && rt == Pair) && matches!(op, BinaryOp::Add | BinaryOp::Sub) {
                    return mk(self, bop, x, y, Pair);
                }
                if op == BinaryOp::Add && lt == String && rt == String {
                    return mk(self, BinOp::Concat, x, y, String);
                }
                if op == BinaryOp::Add && lt == Pen && rt == Pen {
                    return mk(self, BinOp::PenCombine, x, y, Pen);
                }
                if op == BinaryOp::Add && lt == Pen && scalar(&rt) {
                    let y = self.coerce(y, &rt, &Real, rspan, "as a line width");
                    return mk(self, BinOp::PenWidth { real_first: false }, x, y, Pen);
                }
                if op == BinaryOp::Add && scalar(&lt) && rt == Pen {
                    let x = self.coerce(x, &lt, &Real, lspan, "as a line width");
                    return mk(self, BinOp::PenWidth { real_first: true }, x, y, Pen);
                }
                if op == BinaryOp::Mul {
                    if let (Some(a), Some(b)) = (matrix_rank(&lt), matrix_rank(&rt)) {
                        return match (a, b) {
                            (2, 2) => mk(self, BinOp::MatMul, x, y, Type::array(Type::array(Real))),
                            (2, 1) => mk(self, BinOp::MatVec, x, y, Type::array(Real)),
                            _ => self
                                .elementwise(bop, (x, lt.clone()), (y, rt.clone()), span)
                                .unwrap_or_else(|| fail(self)),
                        };
                    }
                }
                if matches!(lt, Array(_)) || matches!(rt, Array(_)) {
                    return self
                        .elementwise(bop, (x, lt.clone()), (y, rt.clone()), span)
                        .unwrap_or_else(|| fail(self));
                }
                if !arith {
                    return fail(self);
                }
                if lt == Triple && rt == Triple && !matches!(op, BinaryOp::Add | BinaryOp::Sub) {
                    return fail(self);
                }
                let Some(mut t) = Type::arithmetic_join(&lt, &rt) else {
                    return fail(self);
                };
                if op == BinaryOp::Div && t == Int {
                    t = Real; // int / int is real, as in Asymptote
                }
                let x = self.coerce(x, &lt, &t, lspan, "here");
                let y = self.coerce(y, &rt, &t, rspan, "here");
                let operand = t.clone();
                mk_on(self, bop, x, y, &operand, t)
            }
            BinaryOp::IntDiv => {
                if lt == Int && rt == Int {
                    mk_on(self, BinOp::IntDiv, x, y, &Int, Int)
                } else {
                    fail(self)
                }
            }
            BinaryOp::Mod => match (&lt, &rt) {
                (Int, Int) => mk_on(self, BinOp::Mod, x, y, &Int, Int),
                (Int | Real, Int | Real) => {
                    let x = self.coerce(x, &lt, &Real, lspan, "here");
                    let y = self.coerce(y, &rt, &Real, rspan, "here");
                    mk_on(self, BinOp::Mod, x, y, &Real, Real)
                }
                _ => fail(self),
            },
            BinaryOp::Pow => match (&lt, &rt) {
                (Int, Int) => {
                    if let ExKind::Const(Value::Int(n)) = y.kind {
                        if n < 0 {
                            let x = self.coerce(x, &lt, &Real, lspan, "here");
                            let y = self.coerce(y, &rt, &Real, rspan, "here");
                            return mk_on(self, BinOp::Pow, x, y, &Real, Real);
                        }
                    }
                    mk_on(self, BinOp::Pow, x, y, &Int, Int)
                }
                (Int | Real, Int | Real) => {
                    if rt == Int && lt == Real {
                        return mk(self, BinOp::PowInt, x, y, Real);
                    }
                    let x = self.coerce(x, &lt, &Real, lspan, "here");
                    let y = self.coerce(y, &rt, &Real, rspan, "here");
                    mk_on(self, BinOp::Pow, x, y, &Real, Real)
                }
                (Dual | Quat | DualQuat, Int) => mk(self, BinOp::PowInt, x, y, lt.clone()),
                (Dual, Real) => mk(self, BinOp::PowReal, x, y, Dual),
                (Quat | DualQuat, Real) => {
                    let d = err(span, format!("`^` takes an int exponent for {lt}"))
                        .with_note(format!("for a real exponent use pow({lt} x, real t)"));
                    self.diags.push(d);
                    (x, Error)
                }
                _ => fail(self),
            },
            BinaryOp::Lt | BinaryOp::Le | BinaryOp::Gt | BinaryOp::Ge => {
                let bop = match op {
                    BinaryOp::Lt => BinOp::Lt,
                    BinaryOp::Le => BinOp::Le,
                    BinaryOp::Gt => BinOp::Gt,
                    _ => BinOp::Ge,
                };
                match (&lt, &rt) {
                    (Int, Int) => mk_on(self, bop, x, y, &Int, Bool),
                    (String, String) => mk(self, bop, x, y, Bool),
                    (Int | Real, Int | Real) => {
                        let x = self.coerce(x, &lt, &Real, lspan, "in this comparison");
                        let y = self.coerce(y, &rt, &Real, rspan, "in this comparison");
                        mk_on(self, bop, x, y, &Real, Bool)
                    }
                    _ => fail(self),
                }
            }
            BinaryOp::Eq | BinaryOp::Ne => {
                let bop = if op == BinaryOp::Eq {
                    BinOp::Eq
                } else {
                    BinOp::Ne
                };
                if let (Array(_), Array(_)) = (&lt, &rt) {
                    if op == BinaryOp::Eq {
                        return mk(
                            self,
                            BinOp::ElementWise {
                                op: ElemOp::Eq,
                                shape: ElemShape::Both,
                            },
                            x,
                            y,
                            Type::array(Bool),
                        );
                    }
                }
                if lt == rt {
                    return mk_on(self, bop, x, y, &lt, Bool);
                }
                if arith {
                    if let Some(t) = Type::arithmetic_join(&lt, &rt) {
                        let x = self.coerce(x, &lt, &t, lspan, "in this comparison");
                        let y = self.coerce(y, &rt, &t, rspan, "in this comparison");
                        return mk_on(self, bop, x, y, &t, Bool);
                    }
                }
                fail(self)
            }
            BinaryOp::Line | BinaryOp::Curve => {
                let smooth = op == BinaryOp::Curve;
                let two = |t: &Type| matches!(t, Pair | Path);
                let three = |t: &Type| matches!(t, Triple | Path3);
                if two(&lt) && (two(&rt) || rt == Cycle) {
                    mk(
                        self,
                        BinOp::Join {
                            smooth,
                            three_d: false,
                        },
                        x,
                        y,
                        Path,
                    )
                } else if three(&lt) && (three(&rt) || rt == Cycle) {
                    mk(
                        self,
                        BinOp::Join {
                            smooth,
                            three_d: true,
                        },
                        x,
                        y,
                        Path3,
                    )
                } else {
                    fail(self)
                }
            }
            BinaryOp::And | BinaryOp::Or => fail(self),
        }
    }

    fn elementwise(
        &mut self,
        op: BinOp,
        l: (Ex, Type),
        r: (Ex, Type),
        span: Span,
    ) -> Option<(Ex, Type)> {
        let eop = match op {
            BinOp::Add => ElemOp::Add,
            BinOp::Sub => ElemOp::Sub,
            BinOp::Mul => ElemOp::Mul,
            BinOp::Div => ElemOp::Div,
            _ => return None,
        };
        let (x, lt) = l;
        let (y, rt) = r;
        let numeric = |t: &Type| {
            matches!(
                t,
                Type::Int | Type::Real | Type::Dual | Type::Quat | Type::DualQuat
            )
        };
        let (shape, elem) = match (&lt, &rt) {
            (Type::Array(a), Type::Array(b)) if a == b && numeric(a) => {
                (ElemShape::Both, (**a).clone())
            }
            (Type::Array(a), s) if numeric(a) && s.widening_cost(a).is_some() => {
                (ElemShape::ArrayScalar, (**a).clone())
            }
            (s, Type::Array(a)) if numeric(a) && s.widening_cost(a).is_some() => {
                (ElemShape::ScalarArray, (**a).clone())
            }
            _ => return None,
        };
        if elem == Type::Int && op == BinOp::Div {
            return None;
        }
        let (x, y) = match shape {
            ElemShape::Both => (x, y),
            ElemShape::ArrayScalar => {
                let s = y.span;
                (x, self.coerce(y, &rt, &elem, s, "here"))
            }
            ElemShape::ScalarArray => {
                let s = x.span;
                (self.coerce(x, &lt, &elem, s, "here"), y)
            }
        };
        let t = Type::array(elem);
        Some((
            ex(
                ExKind::Binary(
                    BinOp::ElementWise { op: eop, shape },
                    Box::new(x),
                    Box::new(y),
                ),
                span,
            ),
            t,
        ))
    }

    /// Folds an operation on constants (so `2*pi/3` costs nothing at run time). Operations
    /// that would fail are left for run time, which reports them with their span.
    fn fold(&self, e: Ex) -> Ex {
        if let ExKind::Binary(op, a, b) = &e.kind {
            if let (ExKind::Const(x), ExKind::Const(y)) = (&a.kind, &b.kind) {
                let scalar = |v: &Value| {
                    matches!(
                        v,
                        Value::Int(_)
                            | Value::Real(_)
                            | Value::Bool(_)
                            | Value::Dual(_)
                            | Value::Quat(_)
                            | Value::DualQuat(_)
                            | Value::Pair(_)
                            | Value::Triple(_)
                            | Value::Str(_)
                    )
                };
                if scalar(x) && scalar(y) {
                    if let Ok(v) = crate::eval::binary(*op, x.clone(), y.clone()) {
                        return ex(ExKind::Const(v), e.span);
                    }
                }
            }
        }
        e
    }

    fn assign(
        &mut self,
        op: Option<BinaryOp>,
        target: &Expr,
        value: &Expr,
        span: Span,
    ) -> (Ex, Type) {
        let k = |kind| ex(kind, span);
        match &target.kind {
            ExprKind::Name(id) => {
                let groups = self.lookup(&id.name);
                let var = groups.first().and_then(|g| {
                    g.iter()
                        .find(|b| matches!(b.meaning, Meaning::Var { .. }))
                        .cloned()
                });
                let Some(Binding {
                    meaning: Meaning::Var { level, slot, boxed },
                    ty,
                }) = var
                else {
                    if groups.is_empty() {
                        self.unknown_name(id);
                    } else {
                        self.diags.push(err(
                            id.span,
                            format!("`{}` is not a variable and cannot be assigned", id.name),
                        ));
                    }
                    let _ = self.expr(value, None);
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                };
                let place = self.resolve_place(level, slot, boxed, id.span);
                match op {
                    None => {
                        let (v, vt) = self.expr(value, Some(&ty));
                        let v = self.coerce(v, &vt, &ty, value.span, "in this assignment");
                        (k(ExKind::Store(place, Box::new(v))), ty)
                    }
                    Some(op) => {
                        let (bop, v) = self.compound(op, &ty, value, span);
                        (
                            k(ExKind::Update {
                                place,
                                op: bop,
                                value: Box::new(v),
                                yield_old: false,
                            }),
                            ty,
                        )
                    }
                }
            }
            ExprKind::Index { target: arr, index } => {
                let (a, at) = self.expr(arr, None);
                let (i, it) = self.expr(index, Some(&Type::Int));
                let i = self.coerce(i, &it, &Type::Int, index.span, "as an index");
                let elem = match &at {
                    Type::Array(e) => (**e).clone(),
                    Type::Error => Type::Error,
                    other => {
                        self.diags.push(err(
                            arr.span,
                            format!("only arrays can be indexed, not {other}"),
                        ));
                        Type::Error
                    }
                };
                match op {
                    None => {
                        let (v, vt) = self.expr(value, Some(&elem));
                        let v = self.coerce(v, &vt, &elem, value.span, "in this assignment");
                        (
                            k(ExKind::StoreIndex {
                                array: Box::new(a),
                                index: Box::new(i),
                                value: Box::new(v),
                            }),
                            elem,
                        )
                    }
                    Some(op) => {
                        let (bop, v) = self.compound(op, &elem, value, span);
                        (
                            k(ExKind::UpdateIndex {
                                array: Box::new(a),
                                index: Box::new(i),
                                op: bop,
                                value: Box::new(v),
                                yield_old: false,
                            }),
                            elem,
                        )
                    }
                }
            }
            ExprKind::Field {
                target: inner,
                field,
            } => {
                let ExprKind::Name(id) = &inner.kind else {
                    self.diags.push(err(
                        target.span,
                        "only a field of a variable can be assigned (`P.x = 1`)",
                    ));
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                };
                let groups = self.lookup(&id.name);
                let var = groups.first().and_then(|g| {
                    g.iter()
                        .find(|b| matches!(b.meaning, Meaning::Var { .. }))
                        .cloned()
                });
                let Some(Binding {
                    meaning: Meaning::Var { level, slot, boxed },
                    ty,
                }) = var
                else {
                    self.unknown_name(id);
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                };
                let place = self.resolve_place(level, slot, boxed, id.span);
                let Some((f, ft)) = field_of(&ty, &field.name)
                    .filter(|(f, _)| !matches!(f, Field::DualComponent(_)))
                else {
                    self.diags.push(err(
                        field.span,
                        format!("{ty} has no assignable field `{}`", field.name),
                    ));
                    return (k(ExKind::Const(Value::Void)), Type::Error);
                };
                if op.is_some() {
                    self.diags.push(err(
                        span,
                        "compound assignment to a field is not supported; write `P.x = P.x + 1`",
                    ));
                }
                let (v, vt) = self.expr(value, Some(&ft));
                let v = self.coerce(v, &vt, &ft, value.span, "in this assignment");
                (
                    k(ExKind::StoreField {
                        place,
                        field: f,
                        value: Box::new(v),
                    }),
                    ft,
                )
            }
            _ => {
                self.diags.push(
                    err(target.span, "this cannot be assigned to")
                        .with_note("assign to a variable, an array element or a field"),
                );
                let _ = self.expr(value, None);
                (k(ExKind::Const(Value::Void)), Type::Error)
            }
        }
    }

    /// `target op= value`: the operation and the right operand widened for it.
    fn compound(
        &mut self,
        op: BinaryOp,
        target_ty: &Type,
        value: &Expr,
        span: Span,
    ) -> (BinOp, Ex) {
        let placeholder = ex(ExKind::Const(Value::Void), span);
        let r = self.expr(value, None);
        let (e, t) = self.binary(
            op,
            (placeholder, target_ty.clone()),
            r,
            span,
            span,
            value.span,
        );
        if t != Type::Error && *target_ty != Type::Error && &t != target_ty {
            self.diags.push(err(
                span,
                format!(
                    "`{}=` would make {t}, which cannot be stored in {target_ty}",
                    op.symbol()
                ),
            ));
        }
        match e.into_kind() {
            ExKind::Binary(bop, l, r) | ExKind::Unboxed(_, bop, l, r)
                if matches!(l.kind, ExKind::Const(Value::Void)) =>
            {
                (bop, *r)
            }
            _ => {
                if t != Type::Error && *target_ty != Type::Error {
                    self.diags.push(err(
                        span,
                        format!("`{}=` cannot be applied to {target_ty}", op.symbol()),
                    ));
                }
                (BinOp::Add, ex(ExKind::Const(Value::Void), span))
            }
        }
    }
}

/// Which argument fills a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Arg(usize),
    Default,
}

fn place_of(level: usize, slot: u32, boxed: bool) -> Place {
    match (level, boxed) {
        (0, false) => Place::Global(slot),
        (0, true) => Place::GlobalCell(slot),
        (_, true) => Place::LocalCell(slot),
        (_, false) => Place::Local(slot),
    }
}

fn negatable(t: &Type) -> bool {
    match t {
        Type::Int
        | Type::Real
        | Type::Dual
        | Type::Quat
        | Type::DualQuat
        | Type::Pair
        | Type::Triple
        | Type::Error => true,
        Type::Array(e) => negatable(e),
        _ => false,
    }
}

fn matrix_rank(t: &Type) -> Option<u32> {
    match t {
        Type::Array(e) if **e == Type::Real => Some(1),
        Type::Array(e) => match &**e {
            Type::Array(r) if **r == Type::Real => Some(2),
            _ => None,
        },
        _ => None,
    }
}

/// The widening steps from one type to another.
fn conversions(from: &Type, to: &Type) -> Option<Vec<Conversion>> {
    use Conversion::*;
    use Type::*;
    Some(match (from, to) {
        (a, b) if a == b => vec![],
        (Int, Real) => vec![IntToReal],
        (Int, Dual) => vec![IntToReal, RealToDual],
        (Int, Quat) => vec![IntToReal, RealToQuat],
        (Int, DualQuat) => vec![IntToReal, RealToDual, DualToDualQuat],
        (Real, Dual) => vec![RealToDual],
        (Real, Quat) => vec![RealToQuat],
        (Real, DualQuat) => vec![RealToDual, DualToDualQuat],
        (Dual, DualQuat) => vec![DualToDualQuat],
        (Quat, DualQuat) => vec![QuatToDualQuat],
        (Triple, Quat) => vec![TripleToQuat],
        (Triple, DualQuat) => vec![TripleToQuat, QuatToDualQuat],
        (Pair, Path) => vec![PairToPath],
        (Triple, Path3) => vec![TripleToPath3],
        _ => return None,
    })
}

/// Like [`Type::widening_cost`], but an array literal converts element by element.
fn literal_cost(x: &Ex, from: &Type, to: &Type) -> Option<u32> {
    if let (ExKind::MakeArray(items), Type::Array(target)) = (&x.kind, to) {
        let elem = from.element().cloned().unwrap_or(Type::Error);
        if items.is_empty() {
            return Some(0);
        }
        return items
            .iter()
            .map(|it| literal_cost(it, &elem, target))
            .try_fold(0, |acc, c| Some(acc.max(c?)));
    }
    from.widening_cost(to)
}

fn field_of(t: &Type, name: &str) -> Option<(Field, Type)> {
    use Type::*;
    Some(match (t, name) {
        (Pair, "x") => (Field::X, Real),
        (Pair, "y") => (Field::Y, Real),
        (Triple, "x") => (Field::X, Real),
        (Triple, "y") => (Field::Y, Real),
        (Triple, "z") => (Field::Z, Real),
        (Dual, "a") => (Field::A, Real),
        (Dual, "b") => (Field::B, Real),
        (Quat, "w") => (Field::W, Real),
        (Quat, "x") => (Field::X, Real),
        (Quat, "y") => (Field::Y, Real),
        (Quat, "z") => (Field::Z, Real),
        (DualQuat, "q") => (Field::Q, Quat),
        (DualQuat, "qo") => (Field::Qo, Quat),
        (DualQuat, "Q0") => (Field::DualComponent(0), Dual),
        (DualQuat, "Q1") => (Field::DualComponent(1), Dual),
        (DualQuat, "Q2") => (Field::DualComponent(2), Dual),
        (DualQuat, "Q3") => (Field::DualComponent(3), Dual),
        _ => return None,
    })
}

fn fields_note(t: &Type) -> String {
    match t {
        Type::Pair => "a pair has .x and .y".into(),
        Type::Triple => "a triple has .x, .y and .z".into(),
        Type::Dual => "a dual has .a (real part) and .b (dual part)".into(),
        Type::Quat => "a quat has .w, .x, .y and .z".into(),
        Type::DualQuat => "a dualquat has .q, .qo (quats) and .Q0 … .Q3 (duals)".into(),
        Type::Array(_) => "an array has .length, .push(x), .pop() and .append(b)".into(),
        other => format!("{other} has no fields"),
    }
}

/// Whether a statement list always ends in `return` (for the missing-return check). Decided
/// from the statements' shape alone: no call counts as never returning, whatever its callee
/// is named (DQ has no built-in that never returns; Asymptote does not exempt its `abort`).
fn always_returns(stmts: &[Stmt]) -> bool {
    stmts.iter().any(stmt_returns)
}

fn stmt_returns(s: &Stmt) -> bool {
    match &s.kind {
        StmtKind::Return(_) => true,
        StmtKind::Block(b) => always_returns(b),
        StmtKind::If {
            then,
            otherwise: Some(o),
            ..
        } => stmt_returns(then) && stmt_returns(o),
        StmtKind::While { cond, body } => {
            matches!(cond.kind, ExprKind::Bool(true)) && !scan::contains_break(body)
        }
        StmtKind::For {
            cond: None, body, ..
        } => !scan::contains_break(body),
        _ => false,
    }
}

/// Levenshtein distance, for "did you mean".
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > 3 {
        return usize::MAX;
    }
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != cb))
                .min(prev[j + 1] + 1)
                .min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}
