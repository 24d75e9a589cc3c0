//! Source text to syntax tree: the lexer (logos) and the parser (chumsky). Knows nothing of
//! types or evaluation.

pub mod ast;
