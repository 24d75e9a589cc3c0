//! Asymptote forms DQ does not have, recognised in the token stream so that the error names
//! the feature (`operator` definitions) instead of the first token the grammar did
//! not expect. The parser's own errors inside such a form only repeat it and are suppressed.

use super::lexer::Token;
use crate::diagnostic::{Diagnostic, Phase};
use crate::syntax::ast::Span;

/// One unsupported form: its error, and the byte range `(start, end]` whose syntax errors it
/// explains.
pub(crate) struct Unsupported {
    pub diag: Diagnostic,
    pub covers: (u32, u32),
}

/// The end of the brace block that opens at or after `from` (the index of its `}`), or the
/// last token when it never closes.
fn block_end(tokens: &[(Token, Span)], from: usize) -> usize {
    let Some(open) = tokens[from..]
        .iter()
        .position(|(t, _)| *t == Token::LBrace)
        .map(|i| from + i)
    else {
        return tokens.len().saturating_sub(1);
    };
    let mut depth = 0usize;
    for (i, (t, _)) in tokens.iter().enumerate().skip(open) {
        match t {
            Token::LBrace => depth += 1,
            Token::RBrace => {
                depth -= 1;
                if depth == 0 {
                    return i;
                }
            }
            _ => {}
        }
    }
    tokens.len().saturating_sub(1)
}

/// Whether `T operator X(` with this X is a definition DQ has (see `structs::operator_def`).
fn definable(t: &Token) -> bool {
    use Token::*;
    matches!(
        t,
        Plus | Minus
            | Star
            | Slash
            | Hash
            | Percent
            | Caret
            | StarStar
            | EqEq
            | Ne
            | Lt
            | Le
            | Gt
            | Ge
    ) || ["init", "cast", "ecast"].iter().any(|n| is_ident(t, n))
}

fn is_ident(t: &Token, name: &str) -> bool {
    matches!(t, Token::Ident(n) if &**n == name)
}

/// Every `operator` definition in `tokens`.
pub(crate) fn scan(tokens: &[(Token, Span)]) -> Vec<Unsupported> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < tokens.len() {
        let (tok, span) = &tokens[i];
        let next = tokens.get(i + 1).map(|(t, _)| t);
        let after_next = tokens.get(i + 2).map(|(t, _)| t);
        let prev = i.checked_sub(1).map(|p| &tokens[p].0);
        // `T operator OP (`: a variable named `operator` stays usable.
        // DQ has the operators of `structs::operator_def`; only the others are named here.
        let is_operator = is_ident(tok, "operator")
            && !next.is_some_and(definable)
            && matches!(prev, Some(Token::Ident(_) | Token::RBracket))
            && !matches!(
                next,
                Some(Token::Assign | Token::Semi | Token::Comma | Token::LParen)
            )
            && after_next == Some(&Token::LParen);
        let found = if is_operator {
            Some(
                Diagnostic::new(
                    Phase::Syntax,
                    *span,
                    "this `operator` definition is Asymptote's, not available in DQ",
                )
                .with_label("defines an operator")
                .with_note(
                    "DQ defines + - * / # % ^ == != < <= > >=, cast, ecast and init; write a named function for this one",
                ),
            )
        } else {
            None
        };
        match found {
            Some(diag) => {
                let end = block_end(tokens, i);
                out.push(Unsupported {
                    diag,
                    covers: (span.start.saturating_sub(1), tokens[end].1.end),
                });
                i = end + 1;
            }
            None => i += 1,
        }
    }
    out
}
