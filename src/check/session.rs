//! The session: the global scopes, slots and imported files that persist between checks, and
//! the undo log (mark, commit, rollback) that lets a failed check leave it as it found it.

use super::scope::{Binding, Meaning, Scope};
use crate::diagnostic::SourceMap;
use crate::runtime::Library;
use crate::signature::Signature;
use crate::types::Type;
use crate::value::Value;
use std::collections::{HashMap, HashSet};
use std::path::PathBuf;
use std::rc::Rc;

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
    pub(super) scopes: Vec<Scope>,
    /// Every struct declared in the session, by id (never rolled back: an id stays unique).
    pub(super) structs: Vec<super::structs::StructInfo>,
    /// The type of each global slot.
    pub global_types: Vec<Type>,
    pub sources: SourceMap,
    pub(super) file_paths: HashMap<u32, PathBuf>,
    pub(super) imported: Imported,
    /// The files read (shared with the evaluator, which writes no picture over them).
    pub(crate) files: crate::files::SessionFiles,
    /// In the REPL a declaration may replace an earlier one of the same name.
    pub allow_redeclare: bool,
    /// The global slots that some function's code refers to: a REPL redeclaration of such a
    /// variable takes a new slot, so that the function keeps the old variable, where an
    /// unreferenced one of the same type reuses its slot (a long session does not grow).
    pub(super) referenced_globals: HashSet<u32>,
    /// Global slots of variables declared in a block of the top level whose block has ended
    /// (and that no function refers to): the next declarations take them, so that a long
    /// session of `for (int k …)` at the prompt does not grow by a slot an input.
    pub(super) free_globals: Vec<u32>,
    /// The signatures of host functions, numbered after the built-ins.
    native_count: u32,
    /// The host functions that are methods of a built-in type, with their ids.
    native_methods: Vec<(u32, Rc<Signature>)>,
    /// The changes to the global scope since the oldest open mark, oldest first.
    pub(super) undo: Vec<Undo>,
    open_marks: usize,
    /// The sources (the input's, an import's) in which the last check made a function (a
    /// declaration or a lambda), whose code, and so the spans into that source, may outlive
    /// the run.
    pub(crate) function_sources: Vec<crate::syntax::ast::FileId>,
    /// The files of the talk's library imported so far (bits of [`crate::runtime::TalkModule`]).
    pub(super) talk: u8,
    /// The `as` names of file imports (`import "lib.asy" as lib;`), for the error that says
    /// that `lib.name` is not supported.
    pub(super) import_aliases: Vec<Rc<str>>,
    /// The built-ins and constants of the prelude, handed over by whoever made the session.
    pub library: &'static Library,
}

/// A change to the global scope, as the undo log records it.
#[derive(Clone, Debug)]
pub(super) enum Undo {
    /// A binding was pushed onto the list of this name.
    Bound(Rc<str>),
    /// The list of this name was changed otherwise (a REPL redeclaration); what it held.
    Replaced(Rc<str>, Vec<Binding>),
    /// The prelude's list of this name was changed (by an import of the talk's library);
    /// what it held.
    Prelude(Rc<str>, Vec<Binding>),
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
    talk: u8,
    import_aliases: usize,
    free_globals: Vec<u32>,
}

/// The files imported so far, in order (so that a failed check can forget its own).
#[derive(Clone, Debug, Default)]
pub(super) struct Imported {
    set: HashSet<PathBuf>,
    /// The files added since the oldest open mark, oldest first.
    order: Vec<PathBuf>,
}

impl Imported {
    pub(super) fn contains(&self, path: &PathBuf) -> bool {
        self.set.contains(path)
    }
    pub(super) fn insert(&mut self, path: PathBuf) -> bool {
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
    pub const CURRENTPICTURE: &str = "currentpicture";
    pub const RENDER: &str = "render";
}

impl Session {
    /// A session with the prelude of `library`: every built-in and constant in scope.
    pub fn with_library(library: &'static Library) -> Self {
        let mut prelude = Scope::default();
        for (id, entry) in library.entries.iter().enumerate() {
            // A method is found through its receiver's type, not by name.
            if entry.sig.name.starts_with("__")
                || entry.module.is_some()
                || entry.sig.receiver.is_some()
            {
                continue;
            }
            let sig = entry.sig.clone();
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
        for (c, ty) in &library.constants {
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
            structs: Vec::new(),
            global_types,
            sources: SourceMap::default(),
            file_paths: HashMap::new(),
            imported: Imported::default(),
            files: crate::files::SessionFiles::default(),
            allow_redeclare: false,
            referenced_globals: HashSet::new(),
            free_globals: Vec::new(),
            native_count: 0,
            native_methods: Vec::new(),
            undo: Vec::new(),
            open_marks: 0,
            function_sources: Vec::new(),
            talk: 0,
            import_aliases: Vec::new(),
            library,
        }
    }

    /// The values of the prelude's globals, in slot order.
    pub fn prelude_values(&self) -> Vec<Value> {
        self.library
            .constants
            .iter()
            .map(|(c, _)| c.value.clone())
            .collect()
    }

    /// The global slot of a prelude constant.
    pub fn global_slot(&self, name: &str) -> Option<u32> {
        self.lookup_global(name).map(|(slot, _)| slot)
    }

    /// Registers a host function; returns its built-in id.
    pub fn add_native(&mut self, sig: Signature) -> u32 {
        let id = self.library.entries.len() as u32 + self.native_count;
        self.native_count += 1;
        let sig = Rc::new(sig);
        if sig.receiver.is_some() {
            self.native_methods.push((id, sig));
            return id;
        }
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
            talk: self.talk,
            import_aliases: self.import_aliases.len(),
            free_globals: self.free_globals.clone(),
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
            let (scope, name, old) = match change {
                Undo::Bound(name) => {
                    let names = &mut self.scopes[1].names;
                    if let Some(list) = names.get_mut(&name) {
                        list.pop();
                        if list.is_empty() {
                            names.remove(&name);
                        }
                    }
                    continue;
                }
                Undo::Replaced(name, old) => (1, name, old),
                Undo::Prelude(name, old) => (0, name, old),
            };
            let names = &mut self.scopes[scope].names;
            if old.is_empty() {
                names.remove(&name);
            } else {
                names.insert(name, old);
            }
        }
        self.global_types.truncate(mark.global_types);
        self.imported.truncate(mark.imported);
        self.talk = mark.talk;
        self.import_aliases.truncate(mark.import_aliases);
        self.free_globals = mark.free_globals;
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
    pub(super) fn logging(&self) -> bool {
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

    /// Like [`Session::signatures`], each with the id of its built-in (for its doc), `None`
    /// for a function of the session.
    pub fn signatures_with_ids(&self, name: &str) -> Vec<(Rc<Signature>, Option<u32>)> {
        let mut out = Vec::new();
        for s in self.scopes.iter().rev() {
            for b in s.names.get(name).into_iter().flatten() {
                match &b.meaning {
                    Meaning::Function { sig, .. } => out.push((sig.clone(), None)),
                    Meaning::Builtin { sig, id } => out.push((sig.clone(), Some(*id))),
                    _ => {}
                }
            }
        }
        out
    }

    /// The methods of the built-in type `ty` called `name` (every method of `ty` for `None`):
    /// the library's, then the host's, each with its built-in id.
    pub fn methods(&self, ty: &Type, name: Option<&str>) -> Vec<(u32, Rc<Signature>)> {
        let fits = |sig: &Signature| {
            sig.receiver.as_ref() == Some(ty) && name.is_none_or(|n| *sig.name == *n)
        };
        let library = self
            .library
            .entries
            .iter()
            .enumerate()
            .filter(|(_, e)| e.module.is_none() && fits(&e.sig))
            .map(|(id, e)| (id as u32, e.sig.clone()));
        let host = self
            .native_methods
            .iter()
            .filter(|(_, sig)| fits(sig))
            .cloned();
        library.chain(host).collect()
    }

    /// Every method of a built-in type (the library's and the host's), for `:help` and
    /// completion.
    pub fn all_methods(&self) -> Vec<(u32, Rc<Signature>)> {
        let library = self
            .library
            .entries
            .iter()
            .enumerate()
            .filter(|(_, e)| e.module.is_none() && e.sig.receiver.is_some())
            .map(|(id, e)| (id as u32, e.sig.clone()));
        library.chain(self.native_methods.iter().cloned()).collect()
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
