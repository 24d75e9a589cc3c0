//! Chumsky's errors to diagnostics: what was expected, in words, at the token found.

use super::ast::{FileId, Span};
use super::input::In;
use super::lexer::Token;
use crate::diagnostic::{Diagnostic, Phase};
use chumsky::error::EmptyErr;
use chumsky::error::{RichPattern, RichReason};
use chumsky::label::LabelError;
use chumsky::prelude::*;

/// The errors the diagnostics are made from.
pub(crate) type RichErr = Rich<'static, Token, SimpleSpan>;

/// The error type a set of parsers is built with: chumsky's rich errors for diagnostics, or
/// `EmptyErr`, which records nothing, for the first, fast attempt (see `parser::parse_program_tokens`).
pub(crate) trait SyntaxError:
    chumsky::error::Error<'static, In> + LabelError<'static, In, &'static str> + 'static
{
    /// An error of the parser's own, `msg` at `span` (a bad tuple, a bad `new`, …).
    fn custom(span: SimpleSpan, msg: String) -> Self;
}

impl SyntaxError for RichErr {
    fn custom(span: SimpleSpan, msg: String) -> Self {
        Rich::custom(span, msg)
    }
}

impl SyntaxError for EmptyErr {
    fn custom(_: SimpleSpan, _: String) -> Self {
        EmptyErr::default()
    }
}

fn is_operator(t: &Token) -> bool {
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
            | Lt
            | Le
            | Gt
            | Ge
            | EqEq
            | Ne
            | AndAnd
            | OrOr
            | Question
            | Assign
            | PlusAssign
            | MinusAssign
            | StarAssign
            | SlashAssign
            | CaretAssign
            | PlusPlus
            | MinusMinus
            | DotDot
            | Dot
            | LParen
            | LBracket
            | Juxt
    )
}

fn join_alternatives(items: &[String]) -> String {
    match items {
        [] => "something else".to_string(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// Converts a chumsky error; `tokens` are the lexed tokens, so that a missing `;` can be shown
/// after the token it should follow rather than at the next line.
pub(crate) fn rich_to_diagnostic(
    err: &Rich<'_, Token, SimpleSpan>,
    file: FileId,
    tokens: &[(Token, Span)],
) -> Diagnostic {
    let s = err.span();
    let span = Span::new(file, s.start, s.end);
    match err.reason() {
        RichReason::Custom(msg) => Diagnostic::new(Phase::Syntax, span, msg.clone()),
        RichReason::ExpectedFound { expected, found } => {
            let mut after_expr = false;
            let mut items: Vec<String> = Vec::new();
            for pat in expected {
                let text = match pat {
                    RichPattern::Token(t) if is_operator(t) => {
                        after_expr = true;
                        continue;
                    }
                    RichPattern::Token(t) => format!("`{}`", &**t),
                    RichPattern::Label(l) => l.to_string(),
                    RichPattern::Identifier(i) => format!("`{i}`"),
                    RichPattern::Any => "more input".to_string(),
                    RichPattern::EndOfInput => "end of input".to_string(),
                    _ => continue,
                };
                if !items.contains(&text) {
                    items.push(text);
                }
            }
            if items.is_empty() && after_expr {
                items.push("an operator".to_string());
                after_expr = false;
            }
            let found_text = match found {
                Some(t) => t.describe(),
                None => "end of input".to_string(),
            };
            let base = join_alternatives(&items);
            let mut expected_text = base.clone();
            if after_expr && items.len() == 1 && items[..] == ["`;`".to_string()] {
                expected_text.push_str(" after the expression");
            }
            let message = format!("expected {expected_text}, found {found_text}");
            let wants_semi = items.iter().any(|i| i == "`;`");
            let prev = tokens
                .iter()
                .rev()
                .find(|(_, t)| t.end <= span.start)
                .map(|(_, t)| *t);
            match prev {
                Some(prev) if wants_semi => Diagnostic::new(Phase::Syntax, prev, message)
                    .with_label(format!("expected {base} after this"))
                    .with_secondary(
                        span,
                        match found {
                            Some(t) => format!("found {}", t.describe()),
                            None => "the input ends here".to_string(),
                        },
                    ),
                _ => Diagnostic::new(Phase::Syntax, span, message)
                    .with_label(format!("expected {expected_text}")),
            }
        }
    }
}
