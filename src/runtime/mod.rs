//! The run-time vocabulary the checker, the evaluator and the library share, below all three:
//! runtime errors, the limits, the table of built-ins as a type ([`Library`]), the host parts
//! of a run and the narrow context ([`Runtime`]) through which built-ins reach the machine.

mod context;
mod error;
mod host;
mod library;
mod limits;
mod talk_module;

pub use context::Runtime;
pub use error::{RtError, RtErrorData};
pub use host::{Host, NativeFn, Output};
pub use library::{Builtin, BuiltinFn, Constant, Entry, Library};
pub use limits::{Limits, DEFAULT_MAX_MEMORY};
pub use talk_module::TalkModule;
