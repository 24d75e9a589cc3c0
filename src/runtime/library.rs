//! The table of built-ins as the checker, the evaluator and the REPL see it: signatures, docs
//! and implementations, made once by [`crate::stdlib`] and handed to them by the interpreter
//! (none of them imports the library).

use super::{RtError, Runtime, TalkModule};
use crate::signature::Signature;
use crate::types::Type;
use crate::value::Value;
use std::rc::Rc;

/// The implementation of a built-in: its arguments arrive complete and of the declared types.
pub type BuiltinFn = fn(&mut dyn Runtime, &[Value]) -> Result<Value, RtError>;

/// One entry of the table.
pub struct Builtin {
    /// The signature as DQ declares it, e.g. `dualquat motor(dual Theta, dualquat A)`.
    pub sig: &'static str,
    pub doc: &'static str,
    pub imp: BuiltinFn,
}

/// A named global value the prelude defines (`pi`, `eps`, `red`, `currentpen`, …).
pub struct Constant {
    pub name: &'static str,
    pub ty: &'static str,
    pub doc: &'static str,
    pub value: Value,
}

/// A built-in with its parsed signature.
pub struct Entry {
    /// The part of the library it belongs to (a heading of the reference).
    pub section: &'static str,
    /// Shared with every scope that binds it (the session's prelude, an import).
    pub sig: Rc<Signature>,
    pub doc: &'static str,
    pub imp: BuiltinFn,
    /// The file of the talk's library that binds it (`import ".../dual.asy"`); `None` for the
    /// prelude.
    pub module: Option<TalkModule>,
}

/// The whole library: the built-ins (their ids are their indices; host functions are
/// numbered after them) and the prelude's constants (their global slots are their indices).
pub struct Library {
    pub entries: Vec<Entry>,
    pub constants: Vec<(Constant, Type)>,
    /// The Asymptote settings a `settings.NAME = …` line may set, with the types they take.
    pub asy_settings: &'static [(&'static str, &'static str)],
}

impl std::fmt::Debug for Library {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "<library of {} built-ins>", self.entries.len())
    }
}

impl Library {
    /// The id of a built-in by its exact name (for the library's internal helpers).
    pub fn id(&self, name: &str) -> Option<u32> {
        self.entries
            .iter()
            .position(|e| &*e.sig.name == name && e.sig.receiver.is_none())
            .map(|i| i as u32)
    }

    /// The name of a built-in by id (host functions, after the table, are `native`).
    pub fn name(&self, id: u32) -> Rc<str> {
        self.entries
            .get(id as usize)
            .map_or_else(|| Rc::from("native"), |e| e.sig.name.clone())
    }
}
