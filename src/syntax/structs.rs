//! The grammar of user-defined types: `struct Name { … }`.
//!
//! `struct` is not a keyword (a variable may be named `struct`): the form is recognised by
//! its shape, `struct` IDENT `{`.

use super::ast::{Ident, Span, Stmt, StmtKind, StructDef};
use super::lexer::Token;
use super::parser::{In, SyntaxError};
use chumsky::prelude::*;
use std::rc::Rc;

type Ex<E> = extra::Err<E>;

/// `struct Name { statements }`, with an optional `;` after the `}` as Asymptote allows.
pub(super) fn struct_def<E: SyntaxError>(
    ident: Boxed<'static, 'static, In, Ident, Ex<E>>,
    block_body: Boxed<'static, 'static, In, Vec<Stmt>, Ex<E>>,
    sp: impl Fn(SimpleSpan) -> Span + Clone + 'static,
) -> impl Parser<'static, In, StmtKind, Ex<E>> + Clone {
    select! { Token::Ident(name) if &*name == "struct" => () }
        .ignore_then(ident)
        .then_ignore(just(Token::LBrace).rewind())
        .then(block_body)
        .then_ignore(just(Token::Semi).or_not())
        .map_with(move |(name, body), e| {
            StmtKind::Struct(Rc::new(StructDef {
                name,
                body,
                span: sp(e.span()),
            }))
        })
}
