//! Function values. A user function's compiled code belongs to the evaluator, which sits above
//! values: a value holds it opaquely, in a [`UserCode`] (its name, and the code as a
//! `Box<dyn Any>`) that the evaluator downcasts back to its own type at a call: one call of
//! `type_id` and a comparison, predicted every time. An index into a code table of the machine
//! would cost a few instructions less at a call, but the table would keep every function a
//! long REPL session ever compiled unless it were swept; the `Rc` frees a function's code with
//! its last value.

use super::Value;
use std::any::Any;
use std::cell::RefCell;
use std::rc::Rc;

/// A shared variable captured by a closure.
pub type Cell = Rc<RefCell<Value>>;

/// The code of a user function, as the evaluator compiled it, with its name.
pub struct UserCode {
    name: Rc<str>,
    code: Box<dyn Any>,
}

impl UserCode {
    pub fn new(name: Rc<str>, code: impl Any) -> UserCode {
        UserCode {
            name,
            code: Box::new(code),
        }
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The code as the type `T` it was made with, if it was.
    #[inline(always)]
    pub fn get<T: Any>(&self) -> Option<&T> {
        self.code.downcast_ref::<T>()
    }
}

/// A function value.
pub enum Closure {
    /// A user function, compiled, with the cells it captured.
    User {
        code: Rc<UserCode>,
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
            Closure::User { code, .. } => code.name(),
            Closure::Builtin { name, .. } | Closure::Partial { name, .. } => name,
        }
    }
}

impl std::fmt::Debug for Closure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "<function {}>", self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn user_code_gives_back_only_the_type_it_was_made_with() {
        let code = UserCode::new("f".into(), 42u64);
        assert_eq!(code.name(), "f");
        assert_eq!(code.get::<u64>(), Some(&42));
        assert_eq!(code.get::<i64>(), None);
    }
}
