//! DQ: a scripting language in which dual numbers, quaternions and dual quaternions are built-in
//! types, and moving a point, a line or a plane by a screw motion is one call.
//!
//! The stages, each in its own module: [`syntax`] (lexer and parser) → [`check`] (names to
//! slots, types, overloads) → [`eval`] (the tree-walking evaluator), with the library in
//! [`stdlib`], the mathematics in [`algebra`] and the pictures in [`render`].
//! [`Interpreter`] ties them together for hosts.

pub mod algebra;
pub mod check;
mod deep_drop;
pub mod diagnostic;
pub mod dialect;
pub mod eval;
pub mod files;
pub mod guard;
pub mod interpreter;
pub mod metered;
pub mod progress;
pub mod render;
pub mod repl;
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

/// The Rust snippets of docs/embedding.md, compiled and run as doc tests, so the guide cannot
/// drift from the API.
#[cfg(doctest)]
#[doc = include_str!("../docs/embedding.md")]
mod embedding_guide {}
