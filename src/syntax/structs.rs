//! The grammar of user-defined types: `struct Name { … }`.
//!
//! `struct` is not a keyword (a variable may be named `struct`): the form is recognised by
//! its shape, `struct` IDENT `{`.

use super::ast::{FunctionDef, Ident, Param, Span, Stmt, StmtKind, StructDef, TypeExpr};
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

/// `static` before a declaration or a function definition (`static` is an identifier too).
pub(super) fn static_member<E: SyntaxError>(
    stmt: impl Parser<'static, In, Stmt, Ex<E>> + Clone + 'static,
) -> impl Parser<'static, In, StmtKind, Ex<E>> + Clone {
    select! { Token::Ident(name) if &*name == "static" => () }
        .ignore_then(stmt)
        .map(|s| StmtKind::Static(Box::new(s)))
}

/// `void operator init(params) { … }`: a struct's constructor, a function named
/// `operator init` (the checker accepts it only in a struct's body).
pub(super) fn operator_init<E: SyntaxError>(
    ty: Boxed<'static, 'static, In, TypeExpr, Ex<E>>,
    params: Boxed<'static, 'static, In, Vec<Param>, Ex<E>>,
    block_body: Boxed<'static, 'static, In, Vec<Stmt>, Ex<E>>,
    sp: impl Fn(SimpleSpan) -> Span + Clone + 'static,
) -> impl Parser<'static, In, StmtKind, Ex<E>> + Clone {
    let sp2 = sp.clone();
    ty.then_ignore(select! { Token::Ident(name) if &*name == "operator" => () })
        .then(
            select! { Token::Ident(name) if &*name == "init" => () }
                .map_with(move |_, e| sp2(e.span())),
        )
        .then(params)
        .then(block_body)
        .map_with(move |(((ret, init_span), params), body), e| {
            StmtKind::Function(Rc::new(FunctionDef {
                name: Some(Ident {
                    name: CONSTRUCTOR.into(),
                    span: init_span,
                }),
                ret,
                params,
                body,
                span: sp(e.span()),
            }))
        })
}

/// The name a constructor's definition is given: no identifier, so no other function.
pub const CONSTRUCTOR: &str = "operator init";
