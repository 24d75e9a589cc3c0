//! Source text to syntax tree: the lexer (logos) and the parser (chumsky). Knows nothing of
//! types or evaluation.

pub mod ast;
// TEMPORARY stub until the parser branch lands.
use crate::diagnostic::Diagnostic;
pub fn parse_program(_src: &str, _file: ast::FileId) -> (ast::Program, Vec<Diagnostic>) {
    (ast::Program { stmts: vec![] }, vec![])
}
pub fn parse_expression(_src: &str, _file: ast::FileId) -> Result<ast::Expr, Vec<Diagnostic>> {
    Err(vec![])
}
pub fn is_incomplete(_src: &str) -> bool {
    false
}
