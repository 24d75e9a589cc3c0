//! The parser's input: a source's tokens with chumsky's spans, shared by reference count so
//! that one set of parsers, built once, serves every input.

use super::ast::Span;
use super::lexer::Token;
use chumsky::input::IterInput;
use chumsky::prelude::*;
use std::rc::Rc;

/// The parser's input: tokens shared by reference count rather than borrowed, so that the
/// parser's type names no input's lifetime and one parser serves every input.
pub(crate) type In = IterInput<Tokens, SimpleSpan>;
/// The tokens of one source, from a position on (cloning one costs a reference count).
#[derive(Clone)]
pub(crate) struct Tokens {
    all: Rc<[(Token, SimpleSpan)]>,
    next: usize,
}

impl Iterator for Tokens {
    type Item = (Token, SimpleSpan);

    fn next(&mut self) -> Option<Self::Item> {
        let t = self.all.get(self.next)?.clone();
        self.next += 1;
        Some(t)
    }
}

/// Converts lexer spans to chumsky's.
pub(crate) fn to_chumsky(tokens: &[(Token, Span)]) -> Rc<[(Token, SimpleSpan)]> {
    tokens
        .iter()
        .map(|(t, s)| {
            (
                t.clone(),
                SimpleSpan::from(s.start as usize..s.end as usize),
            )
        })
        .collect()
}

/// The parser's input: `tokens` and the end of a source of `len` bytes.
pub(crate) fn input(tokens: &Rc<[(Token, SimpleSpan)]>, len: usize) -> In {
    IterInput::new(
        Tokens {
            all: tokens.clone(),
            next: 0,
        },
        SimpleSpan::from(len..len),
    )
}
