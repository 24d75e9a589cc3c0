//! `dq fmt`: the formatter. It works on the token stream (with the comments between tokens
//! found again, see [`pieces`]) and changes only white space ([`layout`]); before giving its
//! answer it parses the result and checks that its tokens are the original's (so is the tree).
//!
//! The command line (`dq fmt FILE…`, `--check`, `-`) is in [`command`]; the language server
//! formats through [`format_source`] too.

pub mod command;
mod layout;
mod pieces;
mod write;

#[cfg(test)]
mod tests;

use crate::diagnostic::{Diagnostic, Phase};
use crate::syntax::ast::{FileId, Span};
use crate::syntax::parse_program;

/// Why a source was not formatted.
#[derive(Debug)]
pub enum FmtError {
    /// The source does not parse: its diagnostics.
    Syntax(Vec<Diagnostic>),
    /// The formatter would have changed the program (a bug in it): what differed.
    Changed(String),
}

/// The formatted text of `src` (parsed as `file`, for the spans of its diagnostics).
pub fn format_source(src: &str, file: FileId) -> Result<String, FmtError> {
    let (_, diags) = parse_program(src, file);
    if !diags.is_empty() {
        return Err(FmtError::Syntax(diags));
    }
    let pieces = pieces::pieces(src, file).map_err(|at| {
        FmtError::Syntax(vec![Diagnostic::new(
            Phase::Syntax,
            Span::new(file, at, at + 1),
            "the formatter cannot read this",
        )])
    })?;
    let text = layout::layout(&pieces, file);
    let (_, diags) = parse_program(&text, file);
    if let Some(d) = diags.first() {
        return Err(FmtError::Changed(format!(
            "the formatted text does not parse: {}",
            d.message
        )));
    }
    // The same tokens (a number glued to a name is a token of its own) parse to the same
    // tree: compared flat, so a chain of a million terms costs no recursion.
    let tokens = |s: &str| -> Vec<crate::syntax::lexer::Token> {
        crate::syntax::lexer::lex(s, file)
            .0
            .into_iter()
            .map(|(t, _)| t)
            .collect()
    };
    if tokens(src) != tokens(&text) {
        return Err(FmtError::Changed(
            "the formatted program parses to a different tree".to_string(),
        ));
    }
    Ok(text)
}
