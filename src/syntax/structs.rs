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

/// `T operator OP(params) { … }`: a user-defined operator, a function named `operator` and
/// the operator's symbol (`operator*`, `operatorcast`); with `init`, a struct's constructor
/// (the checker accepts that only in a struct's body).
pub(super) fn operator_def<E: SyntaxError>(
    ty: Boxed<'static, 'static, In, TypeExpr, Ex<E>>,
    params: Boxed<'static, 'static, In, Vec<Param>, Ex<E>>,
    block_body: Boxed<'static, 'static, In, Vec<Stmt>, Ex<E>>,
    sp: impl Fn(SimpleSpan) -> Span + Clone + 'static,
) -> impl Parser<'static, In, StmtKind, Ex<E>> + Clone {
    let sp2 = sp.clone();
    let symbol = select! {
        Token::Ident(name) if &*name == "init" => CONSTRUCTOR,
        Token::Ident(name) if &*name == "cast" => "operatorcast",
        Token::Ident(name) if &*name == "ecast" => "operatorecast",
        Token::Plus => "operator+",
        Token::Minus => "operator-",
        Token::Star => "operator*",
        Token::Slash => "operator/",
        Token::Hash => "operator#",
        Token::Percent => "operator%",
        Token::Caret => "operator^",
        Token::StarStar => "operator^",
        Token::EqEq => "operator==",
        Token::Ne => "operator!=",
        Token::Lt => "operator<",
        Token::Le => "operator<=",
        Token::Gt => "operator>",
        Token::Ge => "operator>=",
    };
    ty.then_ignore(select! { Token::Ident(name) if &*name == "operator" => () })
        .then(symbol.map_with(move |name, e| (name, sp2(e.span()))))
        .then(params)
        .then(block_body)
        .map_with(move |(((ret, (name, at)), params), body), e| {
            StmtKind::Function(Rc::new(FunctionDef {
                name: Some(Ident {
                    name: name.into(),
                    span: at,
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

/// The name of the user-defined operator `symbol` (`operator*` for `*`).
pub fn operator_name(symbol: &str) -> String {
    format!("operator{symbol}")
}
