//! Source text to syntax tree: the lexer (logos) and the parser (chumsky). Knows nothing of
//! types or evaluation.
//!
//! The grammar the parser accepts is written out in `grammar/dq.ebnf`.

pub mod ast;
mod errors;
mod input;
pub mod lexer;
pub mod parser;
mod prescan;
mod slice;
pub mod structs;
mod unsupported;

#[cfg(test)]
mod tests;

use crate::diagnostic::{Diagnostic, Phase};
use ast::{FileId, Span};
use lexer::Token;

/// Everything the front end found in one source.
struct Front {
    tokens: Vec<(Token, Span)>,
    lex_diags: Vec<Diagnostic>,
    scan: prescan::Prescan,
}

fn front(src: &str, file: FileId) -> Front {
    let (tokens, lex_diags) = lexer::lex(src, file);
    let mut scan = prescan::prescan(&tokens);
    for u in unsupported::scan(&tokens) {
        if let Some(s) = u.diag.span {
            scan.error_starts.push(s.start);
        }
        scan.diags.push(u.diag);
        scan.suppress.push(u.covers);
    }
    // An unterminated string or comment swallows the rest of the input, closers included.
    if lex_diags
        .iter()
        .any(|d| d.message.starts_with("unterminated"))
    {
        scan.diags.retain(|d| !d.message.starts_with("unclosed"));
    }
    Front {
        tokens,
        lex_diags,
        scan,
    }
}

/// Drops syntax errors that only repeat what the lexer or the pre-scan already said: an error
/// at the token right after a lexical error, a delimiter error at the same place, or an error
/// at the end of the input while a bracket is unclosed.
fn filter_syntax(
    front: &Front,
    src_len: usize,
    errors: Vec<(u32, Diagnostic)>,
    unclosed: bool,
) -> Vec<Diagnostic> {
    let eoi = src_len as u32;
    let after_lex: Vec<u32> = front
        .lex_diags
        .iter()
        .filter_map(|d| d.span)
        .map(|s| {
            front
                .tokens
                .iter()
                .find(|(_, t)| t.start >= s.end)
                .map_or(eoi, |(_, t)| t.start)
        })
        .collect();
    let mut out: Vec<Diagnostic> = Vec::new();
    for (start, d) in errors {
        if after_lex.contains(&start)
            || front.scan.error_starts.contains(&start)
            || front
                .scan
                .suppress
                .iter()
                .any(|&(a, b)| a < start && start <= b)
            || (unclosed && start >= eoi)
        {
            continue;
        }
        if out
            .iter()
            .any(|o| o.span == d.span && o.message == d.message)
        {
            continue;
        }
        out.push(d);
    }
    out
}

/// Parses a whole source file. Always gives a program (statements that failed to parse are
/// dropped or hold [`ast::ExprKind::Error`]) and every lexical and syntax diagnostic.
pub fn parse_program(src: &str, file: FileId) -> (ast::Program, Vec<Diagnostic>) {
    let f = front(src, file);
    let mut diags = f.lex_diags.clone();
    diags.extend(f.scan.diags.iter().cloned());
    if f.scan.too_deep {
        return (ast::Program { stmts: Vec::new() }, diags);
    }
    let toks = parser::to_chumsky(&f.tokens);
    let (out, errs) = parser::parse_program_tokens(file, &toks, src.len());
    let syntax: Vec<(u32, Diagnostic)> = errs
        .iter()
        .map(|e| {
            (
                e.span().start as u32,
                errors::rich_to_diagnostic(e, file, &f.tokens),
            )
        })
        .collect();
    let unclosed = f
        .scan
        .diags
        .iter()
        .any(|d| d.message.starts_with("unclosed"));
    let mut syntax = filter_syntax(&f, src.len(), syntax, unclosed);
    syntax.sort_by_key(|d| d.span.map(|s| s.start));
    diags.extend(syntax);
    let stmts = out.unwrap_or_default();
    (ast::Program { stmts }, diags)
}

/// Parses a single expression (an optional trailing `;` is allowed), for the REPL's `:type`
/// and the embedding API.
pub fn parse_expression(src: &str, file: FileId) -> Result<ast::Expr, Vec<Diagnostic>> {
    let f = front(src, file);
    let mut diags = f.lex_diags.clone();
    diags.extend(f.scan.diags.iter().cloned());
    if f.scan.too_deep {
        return Err(diags);
    }
    let toks = parser::to_chumsky(&f.tokens);
    let (out, errs) = parser::parse_expression_tokens(file, &toks, src.len());
    let syntax: Vec<(u32, Diagnostic)> = errs
        .iter()
        .map(|e| {
            (
                e.span().start as u32,
                errors::rich_to_diagnostic(e, file, &f.tokens),
            )
        })
        .collect();
    let unclosed = f
        .scan
        .diags
        .iter()
        .any(|d| d.message.starts_with("unclosed"));
    diags.extend(filter_syntax(&f, src.len(), syntax, unclosed));
    match out {
        Some(e) if diags.is_empty() => Ok(e),
        _ => {
            if diags.is_empty() {
                diags.push(Diagnostic::new(
                    Phase::Syntax,
                    Span::new(file, 0, src.len()),
                    "expected an expression",
                ));
            }
            Err(diags)
        }
    }
}

/// Whether the input stops in the middle of something: a bracket is still open, a string or
/// block comment is unterminated, or the parse fails only at the end of the input. A complete
/// expression without `;` (which the REPL echoes) is not incomplete, and neither is input with
/// an error before its end.
pub fn is_incomplete(src: &str) -> bool {
    let f = front(src, 0);
    let lex_unterminated = f
        .lex_diags
        .iter()
        .any(|d| d.message.starts_with("unterminated"));
    if lex_unterminated {
        return true;
    }
    if !f.lex_diags.is_empty() || f.scan.too_deep {
        return false;
    }
    if f.scan.open_at_end {
        return true;
    }
    if !f.scan.diags.is_empty() {
        return false;
    }
    let toks = parser::to_chumsky(&f.tokens);
    let (_, errs) = parser::parse_program_tokens(0, &toks, src.len());
    if errs.is_empty() {
        return false;
    }
    let at_end = errs
        .iter()
        .all(|e| e.found().is_none() && e.span().start >= src.len());
    if !at_end {
        return false;
    }
    // `1+2` without `;` is a complete expression.
    let (expr, errs) = parser::parse_expression_tokens(0, &toks, src.len());
    !(expr.is_some() && errs.is_empty())
}

/// The keywords, for completion.
pub fn keywords() -> &'static [&'static str] {
    lexer::KEYWORDS
}
