//! Function values. A user function's compiled code belongs to the evaluator, which sits above
//! values: a value holds it as an opaque `Rc<dyn FunctionCode>` that the evaluator downcasts
//! back to its own type at a call (one comparison of type ids, predicted every time). An index
//! into a code table of the machine would cost the same at a call, but the table would keep
//! every function a long REPL session ever compiled; the `Rc` frees a function's code with its
//! last value.

use super::Value;
use std::any::Any;
use std::cell::RefCell;
use std::rc::Rc;

/// A shared variable captured by a closure.
pub type Cell = Rc<RefCell<Value>>;

/// The code of a user function, as the evaluator compiled it; values only need its name.
pub trait FunctionCode: Any {
    fn name(&self) -> &str;
}

/// A function value.
pub enum Closure {
    /// A user function, compiled, with the cells it captured.
    User {
        code: Rc<dyn FunctionCode>,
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

/// The code of a user function as the concrete type `T` the evaluator made it with.
#[inline(always)]
pub fn code_as<T: FunctionCode>(code: &Rc<dyn FunctionCode>) -> Option<&T> {
    let any: &dyn Any = &**code;
    any.downcast_ref::<T>()
}
