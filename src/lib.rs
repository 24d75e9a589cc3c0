//! DQ: a scripting language in which dual numbers, quaternions and dual quaternions are built-in
//! types, and moving a point, a line or a plane by a screw motion is one call.
//!
//! The stages, each in its own module: [`syntax`] (lexer and parser) → [`check`] (names to
//! slots, types, overloads) → [`eval`] (the checked program compiled to closures and run),
//! with the library in [`stdlib`], the mathematics in [`algebra`] and the pictures in
//! [`render`]. [`Interpreter`] ties them together for hosts.
//!
//! The layers, lowest first; a module imports only from its own layer or those below, and the
//! imports form no cycle (`tests/layers.rs` reads every `crate::` path of src/ and checks):
//!
//! 1. foundations: [`algebra`], [`span`], [`guard`], [`metered`], [`dialect`], [`files`],
//!    [`progress`], [`stdout`], [`diagnostic`], [`suggest`] ("did you mean");
//! 2. vocabulary: [`types`], [`operator`] (the operator enums);
//! 3. pictures: [`render`];
//! 4. values: [`value`] (with function values, whose compiled code is opaque to them),
//!    [`signature`], [`ops`] (the operators on values, which constant folding and the
//!    evaluator share);
//! 5. [`syntax`];
//! 6. [`runtime`]: runtime errors, limits, the built-in table as a type, the host parts, and
//!    the narrow context ([`runtime::Runtime`]) built-ins see of the machine;
//! 7. [`check`], whose IR ([`check::ir`]) the evaluator runs;
//! 8. [`eval`] and [`stdlib`], side by side: neither imports the other;
//! 9. [`interpreter`], [`repl`] and [`lsp`], which make the library once
//!    ([`stdlib::library`]) and hand it to the checker's session and the machine; [`fmt`],
//!    the formatter, which the language server uses.

pub mod algebra;
pub mod check;
mod deep_drop;
pub mod diagnostic;
pub mod dialect;
pub mod eval;
pub mod files;
pub mod fmt;
pub mod guard;
pub mod interpreter;
pub mod lsp;
pub mod metered;
pub mod operator;
pub mod ops;
pub mod progress;
pub mod render;
pub mod repl;
pub mod runtime;
pub mod signature;
pub mod span;
pub mod stdlib;
pub mod stdout;
pub mod suggest;
pub mod syntax;
pub mod types;
pub mod value;

pub use diagnostic::{Diagnostic, Phase};
pub use dialect::Dialect;
pub use eval::{InterruptHandle, Limits};
pub use interpreter::{Diagnostics, Interpreter};
pub use progress::Progress;
pub use types::Type;
pub use value::Value;
