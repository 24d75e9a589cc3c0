//! Scopes and names: what a name means, declaring and binding names, lookup, captures of
//! enclosing functions' variables, "did you mean" suggestions, and resolving type names.

use super::ir::Place;
use super::session::Undo;
use super::{err, Checker, FnCtx};
use crate::signature::Signature;
use crate::syntax::ast::{self, Span, TypeExpr, TypeExprKind};
use crate::types::Type;
use std::collections::HashMap;
use std::rc::Rc;

/// What a name means.
#[derive(Clone, Debug)]
pub(super) enum Meaning {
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
    /// A struct type (the binding's type), with the variable holding the function that makes
    /// an instance with the fields' defaults.
    Struct {
        level: usize,
        slot: u32,
        boxed: bool,
    },
    /// Inside a method or constructor: a field of `this`, by slot.
    Field {
        st: Rc<crate::types::StructType>,
        slot: u32,
    },
    /// Inside a method or constructor: the struct's methods of this name, called on `this`.
    Method { st: Rc<crate::types::StructType> },
}

#[derive(Clone, Debug)]
pub(super) struct Binding {
    pub(super) meaning: Meaning,
    pub(super) ty: Type,
}

#[derive(Default, Clone, Debug)]
pub(super) struct Scope {
    pub(super) names: HashMap<Rc<str>, Vec<Binding>>,
}

/// How many unknown names get a suggestion, at most, in one check.
const MAX_SUGGESTIONS: usize = 100;

impl<'s> Checker<'s> {
    fn scopes(&mut self) -> &mut Vec<Scope> {
        &mut self.session.scopes
    }

    pub(super) fn push_scope(&mut self) {
        self.scopes().push(Scope::default());
    }

    pub(super) fn pop_scope(&mut self) {
        // A block of the top level (not the script's own top scope) ends: its variables' slots
        // are free again, but for those a function refers to by slot.
        let block_of_top_level = self.level() == 0 && self.session.scopes.len() > 2;
        let Some(scope) = self.scopes().pop() else {
            return;
        };
        if block_of_top_level {
            for binding in scope.names.values().flatten() {
                if let Meaning::Var { level: 0, slot, .. } = binding.meaning {
                    if !self.session.referenced_globals.contains(&slot) {
                        self.session.free_globals.push(slot);
                    }
                }
            }
        }
    }

    pub(super) fn level(&self) -> usize {
        self.fns.len() - 1
    }

    pub(super) fn cur(&mut self) -> &mut FnCtx {
        let n = self.fns.len() - 1;
        &mut self.fns[n]
    }

    pub(super) fn alloc_slot(&mut self, ty: &Type) -> u32 {
        if self.level() == 0 {
            if let Some(slot) = self.session.free_globals.pop() {
                self.session.global_types[slot as usize] = ty.clone();
                return slot;
            }
        }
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
    pub(super) fn declare_var(&mut self, name: &ast::Ident, ty: Type) -> Place {
        let replaced = self.check_redeclaration(name, None);
        self.declare_var_replacing(name, ty, replaced)
    }

    /// Declares a variable that takes the name from `replaced` (the global slot and type of
    /// the variable a redeclaration forgot, if any). An unreferenced replaced variable of the
    /// same type gives the new one its slot: nothing can tell the two apart any more (no
    /// function refers to the old one), and a long REPL session of redeclarations does not
    /// grow.
    pub(super) fn declare_var_replacing(
        &mut self,
        name: &ast::Ident,
        ty: Type,
        replaced: Option<(u32, Type)>,
    ) -> Place {
        let level = self.level();
        let boxed = self.in_cell(&name.name);
        let reused = replaced.filter(|(slot, old)| {
            *old == ty && level == 0 && !boxed && !self.session.referenced_globals.contains(slot)
        });
        let slot = match reused {
            Some((slot, _)) => slot,
            None => self.alloc_slot(&ty),
        };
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
    pub(super) fn in_cell(&mut self, name: &str) -> bool {
        (self.level() > 0 || self.session.scopes.len() > 2) && self.cur().boxed_names.contains(name)
    }

    pub(super) fn bind(&mut self, name: &ast::Ident, binding: Binding) {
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

    /// A variable declared again in its scope, or a function declared again with the same
    /// parameter types, is a new one that takes the name from here on, as in Asymptote: the
    /// old one leaves the scope's table, and code checked before (a closure that captured the
    /// old variable) keeps it. Called before the declaration; any other clash is reported by
    /// [`Self::check_redeclaration`] as the new one is declared.
    pub(super) fn forget_redeclared(
        &mut self,
        name: &ast::Ident,
        sig: Option<&Signature>,
    ) -> Option<(u32, Type)> {
        self.replace_in_scope(name, |b| match (&b.meaning, sig) {
            (Meaning::Var { .. }, None) => true,
            (Meaning::Function { sig: old, .. }, Some(new)) => same_params(old, new),
            _ => false,
        })
    }

    /// Takes the bindings of `name` that `replaced` says out of the innermost scope (logged,
    /// so that a failed check puts them back); returns the global slot and type of a plain
    /// global variable among them.
    fn replace_in_scope(
        &mut self,
        name: &ast::Ident,
        replaced: impl Fn(&Binding) -> bool,
    ) -> Option<(u32, Type)> {
        let logging = self.session.logging();
        let scope = self
            .session
            .scopes
            .last_mut()
            .expect("a scope is always open");
        let list = scope.names.get_mut(&name.name)?;
        let mut var = None;
        if list.iter().any(&replaced) {
            if logging {
                let old = list.clone();
                self.session
                    .undo
                    .push(Undo::Replaced(name.name.clone(), old));
            }
            var = list
                .iter()
                .filter(|b| replaced(b))
                .find_map(|b| match b.meaning {
                    Meaning::Var {
                        level: 0,
                        slot,
                        boxed: false,
                    } => Some((slot, b.ty.clone())),
                    _ => None,
                });
            list.retain(|b| !replaced(b));
        }
        var
    }

    /// A second declaration of a name in one scope is an error (except the REPL, where it
    /// replaces the first, and function overloads with different parameter types).
    pub(super) fn check_redeclaration(
        &mut self,
        name: &ast::Ident,
        sig: Option<&Signature>,
    ) -> Option<(u32, Type)> {
        if self.session.allow_redeclare && self.session.scopes.len() == 2 {
            return self.replace_in_scope(name, |b| match (&b.meaning, sig) {
                (Meaning::Function { sig: old, .. }, Some(new)) => {
                    old.function_type() == new.function_type()
                }
                _ => true,
            });
        }
        let scope = self
            .session
            .scopes
            .last_mut()
            .expect("a scope is always open");
        let list = scope.names.get_mut(&name.name)?;
        let clash = list.iter().find_map(|b| match (&b.meaning, sig) {
            (Meaning::Function { sig: old, .. }, Some(new)) => {
                same_params(old, new).then_some("a function")
            }
            (Meaning::Function { .. }, None) => Some("a function"),
            (Meaning::Var { .. }, _) => Some("a variable"),
            (Meaning::Type | Meaning::Struct { .. }, _) => Some("a type"),
            (Meaning::Builtin { .. } | Meaning::Field { .. } | Meaning::Method { .. }, _) => None,
        });
        if let Some(old) = clash {
            let mut d = err(
                name.span,
                format!("`{}` is already declared in this scope", name.name),
            );
            let other = match (old, sig) {
                ("a variable", Some(_)) => Some("a function"),
                ("a function", None) => Some("a variable or a type"),
                _ => None,
            };
            if let Some(other) = other {
                d = d.with_note(format!(
                    "`{}` is {old} in this scope, and DQ gives a name one kind of meaning in a scope: not also {other} (Asymptote allows both)",
                    name.name
                ));
            }
            self.diags.push(d);
        }
        None
    }

    /// Every binding of a name, innermost scope first, grouped by scope.
    pub(super) fn lookup(&self, name: &str) -> Vec<Vec<Binding>> {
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
    pub(super) fn resolve_place(
        &mut self,
        level: usize,
        slot: u32,
        boxed: bool,
        span: Span,
    ) -> Place {
        let here = self.level();
        if level == 0 && !boxed {
            if here > 0 {
                self.session.referenced_globals.insert(slot);
            }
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
        let scoped = self.session.scopes.iter().flat_map(|s| s.names.keys());
        let names = scoped.map(|n| &**n).chain(Type::NAMES.iter().copied());
        crate::suggest::closest(name, names).map(str::to_string)
    }

    pub(super) fn unknown_name(&mut self, id: &ast::Ident) {
        if Type::from_name(&id.name).is_some() {
            // `(real) -1` is `real - 1`, as in Asymptote: say how to cast.
            let name = &id.name;
            self.diags.push(
                err(id.span, format!("`{name}` is a type, not a value"))
                    .with_label("a type name")
                    .with_note(format!(
                        "to cast, write `({name})(x)`; after `({name})` a sign subtracts, so write `({name})(-x)`"
                    )),
            );
            return;
        }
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
                if let Some(note) = talk_name_note(&id.name) {
                    self.diags.push(d.with_note(note));
                    return;
                }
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

    pub(super) fn resolve_type(&mut self, t: &TypeExpr) -> Type {
        match &t.kind {
            TypeExprKind::Named(id) => {
                if let Some(ty) = Type::from_name(&id.name) {
                    return ty;
                }
                for group in self.lookup(&id.name) {
                    for b in group {
                        if let Meaning::Type | Meaning::Struct { .. } = b.meaning {
                            return b.ty;
                        }
                    }
                }
                let mut d = err(id.span, format!("unknown type `{}`", id.name));
                if let Some(note) = talk_name_note(&id.name) {
                    self.diags.push(d.with_note(note));
                    return Type::Error;
                }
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
}

/// For a type name of the talk's library used without its import: which import binds it.
fn talk_name_note(name: &str) -> Option<String> {
    let m = crate::runtime::TalkModule::ALL
        .into_iter()
        .find(|m| m.type_name().0 == name)?;
    Some(format!(
        "`{name}` is the talk's library's name for DQ's {}: `import \".../{}\" as {};` brings it",
        m.type_name().1,
        m.file_name(),
        m.file_name().trim_end_matches(".asy")
    ))
}

/// Whether two signatures take the same parameter types (and so cannot overload).
fn same_params(a: &Signature, b: &Signature) -> bool {
    a.params
        .iter()
        .map(|p| &p.ty)
        .eq(b.params.iter().map(|p| &p.ty))
}

pub(super) fn place_of(level: usize, slot: u32, boxed: bool) -> Place {
    match (level, boxed) {
        (0, false) => Place::Global(slot),
        (0, true) => Place::GlobalCell(slot),
        (_, true) => Place::LocalCell(slot),
        (_, false) => Place::Local(slot),
    }
}
