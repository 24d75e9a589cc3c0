//! The parser: tokens to [`ast`](super::ast) with chumsky, operators by its pratt module.
//!
//! The grammar is written out in `grammar/dq.ebnf`. Before chumsky runs, the pre-scan
//! (`prescan.rs`) checks the bracket structure and the nesting depth; chumsky's errors
//! become diagnostics in `errors.rs`.

use super::ast::*;
pub(crate) use super::errors::{RichErr, SyntaxError};
pub(crate) use super::input::{input, to_chumsky, In};
use super::lexer::{Num, Token};
use super::slice::Subscript;
use chumsky::error::EmptyErr;
use chumsky::pratt::{infix, left, postfix, prefix, right};
use chumsky::prelude::*;
use std::cell::Cell;
use std::rc::Rc;

/// Deepest nesting of brackets, blocks, prefix operators and nested statements accepted.
pub const MAX_NESTING: usize = 200;

/// The parser's extra state: errors of type `E` (see [`SyntaxError`]).
type Ex<E> = extra::Err<E>;
thread_local! {
    /// The file being parsed: every span the parser makes is in it.
    static FILE: Cell<FileId> = const { Cell::new(0) };
    /// The parsers, built once for each thread (on first use, so the rich set only once an
    /// input has an error): building them is most of the cost of parsing a short input, and
    /// chumsky's `Recursive::declare` (which mutual recursion of expressions and statements
    /// needs) ties each build into a reference cycle that is never freed (chumsky issue #486).
    static FAST_PARSERS: Parsers<EmptyErr> = parsers();
    static RICH_PARSERS: Parsers<RichErr> = parsers();
}

/// Parses a whole program: first with parsers that build no errors, which is most of the
/// cost of chumsky on valid input (its bookkeeping of what was expected at each failed
/// alternative); only when that attempt finds an error, again with rich errors for the
/// diagnostics. One grammar builds both sets, so they accept the same input and give the same
/// tree.
pub(crate) fn parse_program_tokens(
    file: FileId,
    tokens: &Rc<[(Token, SimpleSpan)]>,
    len: usize,
) -> (Option<Vec<Stmt>>, Vec<RichErr>) {
    FILE.with(|c| c.set(file));
    let (out, errs) =
        FAST_PARSERS.with(|p| p.program.parse(input(tokens, len)).into_output_errors());
    if let (Some(out), true) = (out, errs.is_empty()) {
        return (Some(out), Vec::new());
    }
    RICH_PARSERS.with(|p| p.program.parse(input(tokens, len)).into_output_errors())
}

/// Parses a whole program with the rich parsers alone (for the test that both sets agree).
#[cfg(test)]
pub(crate) fn parse_program_rich(
    file: FileId,
    tokens: &Rc<[(Token, SimpleSpan)]>,
    len: usize,
) -> (Option<Vec<Stmt>>, Vec<RichErr>) {
    FILE.with(|c| c.set(file));
    RICH_PARSERS.with(|p| p.program.parse(input(tokens, len)).into_output_errors())
}

/// Parses a single expression, as [`parse_program_tokens`] a program.
pub(crate) fn parse_expression_tokens(
    file: FileId,
    tokens: &Rc<[(Token, SimpleSpan)]>,
    len: usize,
) -> (Option<Expr>, Vec<RichErr>) {
    FILE.with(|c| c.set(file));
    let (out, errs) =
        FAST_PARSERS.with(|p| p.expression.parse(input(tokens, len)).into_output_errors());
    if let (Some(out), true) = (out, errs.is_empty()) {
        return (Some(out), Vec::new());
    }
    RICH_PARSERS.with(|p| p.expression.parse(input(tokens, len)).into_output_errors())
}

// ---------------------------------------------------------------------------------------------
// The grammar.

fn mk(kind: ExprKind, span: Span) -> Expr {
    Expr { kind, span }
}

fn bx(e: Expr) -> Box<Expr> {
    Box::new(e)
}

/// `T` followed by `[]`s, the spans of the `]`s given.
fn wrap_arrays(base: TypeExpr, brackets: &[Span]) -> TypeExpr {
    brackets.iter().fold(base, |t, b| TypeExpr {
        span: t.span.to(*b),
        kind: TypeExprKind::Array(Box::new(t)),
    })
}

/// One `[]` or `[n]` after `new T`.
#[derive(Clone)]
struct Dim {
    size: Option<Expr>,
    span: Span,
}

/// What may follow `new T[…]`.
#[derive(Clone)]
enum NewTail {
    Lambda(Vec<Param>, Vec<Stmt>),
    Init(Vec<Expr>),
    Nothing,
}

/// The parsers for a whole program and for a single expression.
pub(crate) struct Parsers<E: SyntaxError> {
    pub program: Boxed<'static, 'static, In, Vec<Stmt>, Ex<E>>,
    pub expression: Boxed<'static, 'static, In, Expr, Ex<E>>,
}

fn parsers<E: SyntaxError>() -> Parsers<E> {
    let sp = |s: SimpleSpan| Span::new(FILE.with(Cell::get), s.start, s.end);

    let mut expr =
        Recursive::<chumsky::recursive::Indirect<'static, 'static, In, Expr, Ex<E>>>::declare();
    let mut stmt =
        Recursive::<chumsky::recursive::Indirect<'static, 'static, In, Stmt, Ex<E>>>::declare();

    let ident = select! { Token::Ident(name) = e => Ident { name, span: sp(e.span()) } }
        .labelled("identifier")
        .boxed();

    // `T`, `T[]`, `T[][]` …
    let brackets = just(Token::LBracket)
        .then(just(Token::RBracket))
        .map_with(move |_, e| sp(e.span()))
        .repeated()
        .collect::<Vec<Span>>();
    let ty = ident
        .clone()
        .then(brackets)
        .map(|(name, brackets)| {
            let base = TypeExpr {
                span: name.span,
                kind: TypeExprKind::Named(name),
            };
            wrap_arrays(base, &brackets)
        })
        .labelled("type")
        .boxed();

    // The parameter types of a function type: `(real, real f(real), int n)`; names dropped.
    let fn_type_params = recursive(|ftp| {
        ty.clone()
            .then_ignore(ident.clone().or_not())
            .then(
                ftp.delimited_by(just(Token::LParen), just(Token::RParen))
                    .map_with(move |p, e| (p, sp(e.span())))
                    .or_not(),
            )
            .map(
                |(t, params): (TypeExpr, Option<(Vec<TypeExpr>, Span)>)| match params {
                    None => t,
                    Some((params, pspan)) => TypeExpr {
                        span: t.span.to(pspan),
                        kind: TypeExprKind::Function {
                            ret: Box::new(t),
                            params,
                        },
                    },
                },
            )
            .separated_by(just(Token::Comma))
            .collect::<Vec<TypeExpr>>()
    })
    .boxed();

    // A type as a whole, possibly a function type: `real`, `real(real, int)`.
    let full_type = ty
        .clone()
        .then(
            fn_type_params
                .clone()
                .delimited_by(just(Token::LParen), just(Token::RParen))
                .map_with(move |p, e| (p, sp(e.span())))
                .or_not(),
        )
        .map(|(t, params)| match params {
            None => t,
            Some((params, pspan)) => TypeExpr {
                span: t.span.to(pspan),
                kind: TypeExprKind::Function {
                    ret: Box::new(t),
                    params,
                },
            },
        })
        .boxed();

    // `T1 a`, `T2 b = 1`, `real f(real)`.
    let param = ty
        .clone()
        .then(ident.clone())
        .then(
            fn_type_params
                .clone()
                .delimited_by(just(Token::LParen), just(Token::RParen))
                .map_with(move |p, e| (p, sp(e.span())))
                .or_not(),
        )
        .then(just(Token::Assign).ignore_then(expr.clone()).or_not())
        .map_with(move |(((t, name), fparams), default), e| {
            let ty = match fparams {
                None => t,
                Some((params, pspan)) => TypeExpr {
                    span: t.span.to(pspan),
                    kind: TypeExprKind::Function {
                        ret: Box::new(t),
                        params,
                    },
                },
            };
            Param {
                ty,
                name,
                default,
                span: sp(e.span()),
            }
        })
        .labelled("parameter");
    let params = param
        .separated_by(just(Token::Comma))
        .collect::<Vec<Param>>()
        .delimited_by(just(Token::LParen), just(Token::RParen))
        .boxed();

    // A block's statements; a missing `}` at the end of the input was already reported by the
    // pre-scan.
    let stmt_recovery = {
        let brace_group = recursive(|g| {
            just(Token::LBrace)
                .then(
                    g.or(none_of([Token::LBrace, Token::RBrace]).ignored())
                        .repeated(),
                )
                .then(just(Token::RBrace).ignored().or(end()))
                .ignored()
        });
        none_of([Token::Semi, Token::LBrace, Token::RBrace])
            .repeated()
            .at_least(1)
            .then(choice((
                just(Token::Semi).ignored(),
                brace_group.clone(),
                empty(),
            )))
            .ignored()
            .or(brace_group)
            .map_with(move |_, e| Stmt {
                kind: StmtKind::Expr(mk(ExprKind::Error, sp(e.span()))),
                span: sp(e.span()),
            })
    };
    let stmt_rec = stmt.clone().recover_with(via_parser(stmt_recovery)).boxed();
    let block_body = stmt_rec
        .clone()
        .repeated()
        .collect::<Vec<Stmt>>()
        .delimited_by(just(Token::LBrace), just(Token::RBrace).ignored().or(end()))
        .boxed();

    // ---- expressions ----
    let paren_expr = expr
        .clone()
        .separated_by(just(Token::Comma))
        .at_least(1)
        .collect::<Vec<Expr>>()
        .delimited_by(just(Token::LParen), just(Token::RParen))
        .validate(move |mut items, e, emitter| {
            let span = sp(e.span());
            match items.len() {
                1 => {
                    let mut inner = items.pop().unwrap_or_else(|| mk(ExprKind::Error, span));
                    inner.span = span;
                    inner
                }
                2 | 3 => mk(ExprKind::Tuple(items), span),
                n => {
                    emitter.emit(E::custom(
                        e.span(),
                        format!("a tuple has 2 or 3 components, not {n}"),
                    ));
                    mk(ExprKind::Error, span)
                }
            }
        })
        .recover_with(via_parser(nested_delimiters(
            Token::LParen,
            Token::RParen,
            [
                (Token::LBracket, Token::RBracket),
                (Token::LBrace, Token::RBrace),
            ],
            move |s| mk(ExprKind::Error, sp(s)),
        )));

    let braced_list = expr
        .clone()
        .separated_by(just(Token::Comma))
        .allow_trailing()
        .collect::<Vec<Expr>>()
        .delimited_by(just(Token::LBrace), just(Token::RBrace))
        .boxed();

    let array_lit = braced_list
        .clone()
        .map_with(move |items, e| mk(ExprKind::ArrayLit(items), sp(e.span())))
        .recover_with(via_parser(nested_delimiters(
            Token::LBrace,
            Token::RBrace,
            [
                (Token::LParen, Token::RParen),
                (Token::LBracket, Token::RBracket),
            ],
            move |s| mk(ExprKind::Error, sp(s)),
        )));

    let dim = expr
        .clone()
        .or_not()
        .delimited_by(just(Token::LBracket), just(Token::RBracket))
        .map_with(move |size, e| Dim {
            size,
            span: sp(e.span()),
        });
    let new_expr = just(Token::New)
        .ignore_then(ident.clone())
        .then(dim.repeated().collect::<Vec<Dim>>())
        .then(choice((
            params
                .clone()
                .then(block_body.clone())
                .map(|(p, b)| NewTail::Lambda(p, b)),
            braced_list.clone().map(NewTail::Init),
            empty().to(NewTail::Nothing),
        )))
        .validate(move |((name, dims), tail), e, emitter| {
            let span = sp(e.span());
            let base = TypeExpr {
                span: name.span,
                kind: TypeExprKind::Named(name),
            };
            let n_sizes = dims.iter().take_while(|d| d.size.is_some()).count();
            let mut bad = |msg: &str| {
                emitter.emit(E::custom(e.span(), msg.to_string()));
                mk(ExprKind::Error, span)
            };
            if dims.iter().skip(n_sizes).any(|d| d.size.is_some()) {
                return bad("array sizes must come before the empty `[]`s in `new T[n][]`");
            }
            match tail {
                NewTail::Lambda(params, body) => {
                    if n_sizes > 0 {
                        return bad("the return type of `new T(…) {…}` cannot have array sizes");
                    }
                    let spans: Vec<Span> = dims.iter().map(|d| d.span).collect();
                    let ret = wrap_arrays(base, &spans);
                    mk(
                        ExprKind::Lambda(Rc::new(FunctionDef {
                            name: None,
                            ret,
                            params,
                            body,
                            span,
                        })),
                        span,
                    )
                }
                NewTail::Nothing if dims.is_empty() => mk(ExprKind::New(base), span),
                NewTail::Init(_) if dims.is_empty() => {
                    bad("expected `[` (an array) or `(` (a function) after `new T`")
                }
                tail => {
                    let init = match tail {
                        NewTail::Init(items) => {
                            if n_sizes > 0 {
                                return bad("`new T[n]` takes no initialiser; write `new T[] {…}`");
                            }
                            Some(items)
                        }
                        _ if n_sizes == 0 => Some(Vec::new()),
                        _ => None,
                    };
                    let spans: Vec<Span> = dims.iter().map(|d| d.span).collect();
                    let elem = wrap_arrays(
                        base,
                        spans.get(..spans.len().saturating_sub(1)).unwrap_or(&[]),
                    );
                    let sizes = dims.into_iter().filter_map(|d| d.size).collect();
                    mk(
                        ExprKind::NewArray {
                            elem,
                            dims: spans.len(),
                            sizes,
                            init,
                        },
                        span,
                    )
                }
            }
        })
        .boxed();

    let literal = select! {
        Token::Number(Num::Int(i)) => ExprKind::Int(i),
        Token::Number(Num::Real(r)) => ExprKind::Real(r),
        Token::Str(s) => ExprKind::Str(s),
        Token::True => ExprKind::Bool(true),
        Token::False => ExprKind::Bool(false),
        Token::Cycle => ExprKind::Cycle,
    }
    .map_with(move |k, e| mk(k, sp(e.span())));

    let arg = choice((
        ident
            .clone()
            .then_ignore(just(Token::Assign))
            .then(expr.clone())
            .map_with(move |(name, value), e| Arg {
                name: Some(name),
                value,
                span: sp(e.span()),
            }),
        expr.clone().map_with(move |value, e| Arg {
            name: None,
            value,
            span: sp(e.span()),
        }),
    ));
    let call_args = arg
        .separated_by(just(Token::Comma))
        .collect::<Vec<Arg>>()
        .delimited_by(just(Token::LParen), just(Token::RParen))
        .recover_with(via_parser(nested_delimiters(
            Token::LParen,
            Token::RParen,
            [
                (Token::LBracket, Token::RBracket),
                (Token::LBrace, Token::RBrace),
            ],
            |_| Vec::new(),
        )))
        .boxed();
    // `(T)(args)`: a cast when T names a type, else the call of T (the checker decides).
    let paren_type = ty
        .clone()
        .delimited_by(just(Token::LParen), just(Token::RParen))
        .boxed();
    let cast_call = paren_type
        .clone()
        .then(call_args.clone())
        .map_with(move |(ty, args), e| {
            mk(
                ExprKind::Cast {
                    ty,
                    args,
                    parenthesised: true,
                },
                sp(e.span()),
            )
        });
    let atom = choice((
        literal,
        cast_call,
        ident.clone().map(|id| {
            let span = id.span;
            mk(ExprKind::Name(id), span)
        }),
        paren_expr,
        array_lit,
        new_expr,
    ))
    .labelled("expression")
    .boxed();
    // `[i]`, or a slice `[i:j]` with either bound optional; a leading `:` is told apart at
    // once, so no index is parsed twice.
    let slice_end = just(Token::Colon).ignore_then(expr.clone().or_not());
    let index = choice((
        slice_end.clone().map(|end| Subscript::Slice(None, end)),
        expr.clone()
            .then(slice_end.or_not())
            .map(|(start, end)| match end {
                Some(end) => Subscript::Slice(Some(start), end),
                None => Subscript::Index(start),
            }),
    ))
    .delimited_by(just(Token::LBracket), just(Token::RBracket))
    .recover_with(via_parser(nested_delimiters(
        Token::LBracket,
        Token::RBracket,
        [
            (Token::LParen, Token::RParen),
            (Token::LBrace, Token::RBrace),
        ],
        move |s| Subscript::Index(mk(ExprKind::Error, sp(s))),
    )));
    let field = just(Token::Dot).ignore_then(ident.clone());
    // `a--` is a decrement only where the expression ends with it (`a--;`, `f(a--)`,
    // `{a--}`); anywhere else `--` is the path join `a -- b`.
    let terminator = choice((
        one_of([
            Token::Semi,
            Token::RParen,
            Token::Comma,
            Token::RBracket,
            Token::RBrace,
            Token::Colon,
        ])
        .ignored(),
        end(),
    ));
    let postfix_incdec = choice((
        just(Token::PlusPlus).to(true),
        just(Token::MinusMinus)
            .then_ignore(terminator.rewind())
            .to(false),
    ));
    let ternary_mid = just(Token::Question)
        .ignore_then(expr.clone())
        .then_ignore(just(Token::Colon));

    let binary = |op: BinaryOp| {
        move |l: Expr,
              _: Token,
              r: Expr,
              e: &mut chumsky::input::MapExtra<'static, '_, In, Ex<E>>| {
            mk(ExprKind::Binary(op, bx(l), bx(r)), sp(e.span()))
        }
    };
    let bin_fold =
        move |l: Expr,
              op: BinaryOp,
              r: Expr,
              e: &mut chumsky::input::MapExtra<'static, '_, In, Ex<E>>| {
            mk(ExprKind::Binary(op, bx(l), bx(r)), sp(e.span()))
        };

    // `(T) e`: the prefix cast, only before what can start an operand but not continue an
    // expression (so `(x) - 1` stays a subtraction, as in Asymptote); `(T)(e)` is `cast_call`.
    let operand_start = any()
        .filter(|t: &Token| {
            matches!(
                t,
                Token::Number(_)
                    | Token::Str(_)
                    | Token::True
                    | Token::False
                    | Token::Cycle
                    | Token::Ident(_)
                    | Token::LBrace
                    | Token::New
            )
        })
        .rewind();
    let prefix_cast = paren_type.clone().then_ignore(operand_start);

    let pratt = atom.pratt((
        postfix(14, call_args, move |l: Expr, args, e| {
            mk(
                ExprKind::Call {
                    callee: bx(l),
                    args,
                },
                sp(e.span()),
            )
        }),
        postfix(14, index, move |l: Expr, i: Subscript, e| {
            i.apply(l, sp(e.span()))
        }),
        postfix(14, field, move |l: Expr, f, e| {
            mk(
                ExprKind::Field {
                    target: bx(l),
                    field: f,
                },
                sp(e.span()),
            )
        }),
        postfix(14, postfix_incdec, move |l: Expr, increment, e| {
            mk(
                ExprKind::IncDec {
                    increment,
                    prefix: false,
                    target: bx(l),
                },
                sp(e.span()),
            )
        }),
        // Tighter than `^` and looser than calls: `(int)x^2` is `((int)x)^2`, `(real)f(x)` casts
        // f(x), as in Asymptote.
        prefix(13, prefix_cast, move |ty, value: Expr, e| {
            let span = value.span;
            mk(
                ExprKind::Cast {
                    ty,
                    args: vec![Arg {
                        name: None,
                        value,
                        span,
                    }],
                    parenthesised: false,
                },
                sp(e.span()),
            )
        }),
        infix(
            right(12),
            select! { Token::Caret => BinaryOp::Pow, Token::StarStar => BinaryOp::Pow },
            bin_fold,
        ),
        infix(left(11), just(Token::Juxt), binary(BinaryOp::Mul)),
        prefix(
            10,
            select! {
                Token::Minus => UnaryOp::Neg,
                Token::Plus => UnaryOp::Plus,
                Token::Bang => UnaryOp::Not,
            },
            move |op, r: Expr, e| mk(ExprKind::Unary(op, bx(r)), sp(e.span())),
        ),
        prefix(
            10,
            select! { Token::PlusPlus => true, Token::MinusMinus => false },
            move |increment, r: Expr, e| {
                mk(
                    ExprKind::IncDec {
                        increment,
                        prefix: true,
                        target: bx(r),
                    },
                    sp(e.span()),
                )
            },
        ),
        infix(
            left(9),
            select! {
                Token::Star => BinaryOp::Mul,
                Token::Slash => BinaryOp::Div,
                Token::Hash => BinaryOp::IntDiv,
                Token::Percent => BinaryOp::Mod,
            },
            bin_fold,
        ),
        infix(
            left(8),
            select! { Token::Plus => BinaryOp::Add, Token::Minus => BinaryOp::Sub },
            bin_fold,
        ),
        infix(
            left(7),
            select! { Token::MinusMinus => BinaryOp::Line, Token::DotDot => BinaryOp::Curve },
            bin_fold,
        ),
        infix(
            left(6),
            select! {
                Token::Lt => BinaryOp::Lt,
                Token::Le => BinaryOp::Le,
                Token::Gt => BinaryOp::Gt,
                Token::Ge => BinaryOp::Ge,
            },
            bin_fold,
        ),
        infix(
            left(5),
            select! { Token::EqEq => BinaryOp::Eq, Token::Ne => BinaryOp::Ne },
            bin_fold,
        ),
        infix(left(4), just(Token::AndAnd), binary(BinaryOp::And)),
        infix(left(3), just(Token::OrOr), binary(BinaryOp::Or)),
        infix(
            right(2),
            ternary_mid,
            move |c: Expr, t: Expr, o: Expr, e| {
                mk(
                    ExprKind::Ternary {
                        cond: bx(c),
                        then: bx(t),
                        otherwise: bx(o),
                    },
                    sp(e.span()),
                )
            },
        ),
        infix(
            right(1),
            select! {
                Token::Assign => None,
                Token::PlusAssign => Some(BinaryOp::Add),
                Token::MinusAssign => Some(BinaryOp::Sub),
                Token::StarAssign => Some(BinaryOp::Mul),
                Token::SlashAssign => Some(BinaryOp::Div),
                Token::CaretAssign => Some(BinaryOp::Pow),
            },
            move |t: Expr, op, v: Expr, e| {
                mk(
                    ExprKind::Assign {
                        op,
                        target: bx(t),
                        value: bx(v),
                    },
                    sp(e.span()),
                )
            },
        ),
    ));
    expr.define(pratt.labelled("expression"));

    // ---- statements ----
    let semi = || just(Token::Semi);
    let declarator = ident
        .clone()
        .then(just(Token::Assign).ignore_then(expr.clone()).or_not())
        .map(|(name, init)| VarDeclarator { name, init });
    let declarators = declarator
        .separated_by(just(Token::Comma))
        .at_least(1)
        .collect::<Vec<VarDeclarator>>()
        .boxed();
    let var_declarators = just(Token::Var).ignore_then(declarators.clone()).validate(
        |vars: Vec<VarDeclarator>, _, emitter| {
            for v in &vars {
                if v.init.is_none() {
                    let s = v.name.span;
                    emitter.emit(E::custom(
                        SimpleSpan::from(s.start as usize..s.end as usize),
                        format!(
                            "`var {}` needs an initialiser to infer its type",
                            v.name.name
                        ),
                    ));
                }
            }
            vars
        },
    );
    // A declaration without its `;` (also the init of a `for`).
    let decl = choice((
        var_declarators.map(|vars| StmtKind::VarDecl { ty: None, vars }),
        ty.clone()
            .then(declarators.clone())
            .map(|(t, vars)| StmtKind::VarDecl { ty: Some(t), vars }),
    ))
    .map_with(move |kind, e| Stmt {
        kind,
        span: sp(e.span()),
    })
    .boxed();

    let fun_def = ty
        .clone()
        .then(ident.clone())
        .then(params.clone())
        .then(block_body.clone())
        .map_with(move |(((ret, name), params), body), e| {
            StmtKind::Function(Rc::new(FunctionDef {
                name: Some(name),
                ret,
                params,
                body,
                span: sp(e.span()),
            }))
        });

    let typedef = just(Token::Typedef)
        .ignore_then(ty.clone())
        .then(ident.clone())
        .then(
            fn_type_params
                .clone()
                .delimited_by(just(Token::LParen), just(Token::RParen))
                .map_with(move |p, e| (p, sp(e.span())))
                .or_not(),
        )
        .then_ignore(semi())
        .map(|((t, name), params)| {
            let ty = match params {
                None => t,
                Some((params, pspan)) => TypeExpr {
                    span: t.span.to(pspan),
                    kind: TypeExprKind::Function {
                        ret: Box::new(t),
                        params,
                    },
                },
            };
            StmtKind::Typedef { name, ty }
        });
    let using = just(Token::Using)
        .ignore_then(ident.clone())
        .then_ignore(just(Token::Assign))
        .then(full_type.clone())
        .then_ignore(semi())
        .map(|(name, ty)| StmtKind::Typedef { name, ty });

    let import = just(Token::Import)
        .ignore_then(choice((
            ident.clone().map(Import::Module),
            // `import "lib.asy" as lib;`: the names come into scope unqualified, as with a
            // plain import (the checker says that `lib.name` is not supported).
            select! { Token::Str(path) = e => (path, sp(e.span())) }
                .then(
                    select! { Token::Ident(name) if &*name == "as" => () }
                        .ignore_then(ident.clone())
                        .or_not(),
                )
                .map(|((path, span), alias)| Import::File { path, span, alias }),
        )))
        .then_ignore(semi())
        .map(StmtKind::Import);
    let include = just(Token::Include)
        .ignore_then(select! { Token::Str(path) = e => (path, sp(e.span())) })
        .then_ignore(semi())
        .map(|(path, span)| StmtKind::Include { path, span });

    let paren_cond = expr
        .clone()
        .delimited_by(just(Token::LParen), just(Token::RParen))
        .boxed();

    let if_stmt = just(Token::If)
        .ignore_then(paren_cond.clone())
        .then(stmt.clone())
        .then(just(Token::Else).ignore_then(stmt.clone()).or_not())
        .map(|((cond, then), otherwise)| StmtKind::If {
            cond,
            then: Box::new(then),
            otherwise: otherwise.map(Box::new),
        });
    let while_stmt = just(Token::While)
        .ignore_then(paren_cond.clone())
        .then(stmt.clone())
        .map(|(cond, body)| StmtKind::While {
            cond,
            body: Box::new(body),
        });
    let do_while = just(Token::Do)
        .ignore_then(stmt.clone())
        .then_ignore(just(Token::While))
        .then(paren_cond.clone())
        .then_ignore(semi())
        .map(|(body, cond)| StmtKind::DoWhile {
            body: Box::new(body),
            cond,
        });
    let for_each = just(Token::For)
        .ignore_then(
            choice((just(Token::Var).to(None), ty.clone().map(Some)))
                .then(ident.clone())
                .then_ignore(just(Token::Colon))
                .then(expr.clone())
                .delimited_by(just(Token::LParen), just(Token::RParen)),
        )
        .then(stmt.clone())
        .map(|(((ty, var), iterable), body)| StmtKind::ForEach {
            ty,
            var,
            iterable,
            body: Box::new(body),
        });
    let expr_list = expr
        .clone()
        .separated_by(just(Token::Comma))
        .at_least(1)
        .collect::<Vec<Expr>>();
    let for_init = choice((
        decl.clone(),
        expr_list.clone().map_with(move |mut exprs, e| {
            let span = sp(e.span());
            let kind = if exprs.len() == 1 {
                match exprs.pop() {
                    Some(x) => StmtKind::Expr(x),
                    None => StmtKind::Empty,
                }
            } else {
                StmtKind::Block(
                    exprs
                        .into_iter()
                        .map(|x| Stmt {
                            span: x.span,
                            kind: StmtKind::Expr(x),
                        })
                        .collect(),
                )
            };
            Stmt { kind, span }
        }),
    ));
    let c_for = just(Token::For)
        .ignore_then(
            for_init
                .or_not()
                .then_ignore(semi())
                .then(expr.clone().or_not())
                .then_ignore(semi())
                .then(expr_list.or_not())
                .delimited_by(just(Token::LParen), just(Token::RParen)),
        )
        .then(stmt.clone())
        .map(|(((init, cond), step), body)| StmtKind::For {
            init: init.map(Box::new),
            cond,
            step: step.unwrap_or_default(),
            body: Box::new(body),
        });

    let return_stmt = just(Token::Return)
        .ignore_then(expr.clone().or_not())
        .then_ignore(semi())
        .map(StmtKind::Return);

    // The statements that start with their own token, tried only before one of those tokens:
    // otherwise each of them would fail in turn on every declaration and expression.
    let own_token_start = any()
        .filter(|t: &Token| {
            matches!(
                t,
                Token::Semi
                    | Token::LBrace
                    | Token::If
                    | Token::While
                    | Token::Do
                    | Token::For
                    | Token::Break
                    | Token::Continue
                    | Token::Return
                    | Token::Typedef
                    | Token::Using
                    | Token::Import
                    | Token::Include
            )
        })
        .rewind();
    // Each alternative boxed: unboxed, a debug build inlines them all into one stack frame of
    // over 100 KiB, more than chumsky's stack red zone, so that deep input could overflow it.
    let own_token_stmt = own_token_start.ignore_then(choice((
        semi().to(StmtKind::Empty),
        block_body.clone().map(StmtKind::Block),
        if_stmt.boxed(),
        while_stmt.boxed(),
        do_while.boxed(),
        for_each.boxed(),
        c_for.boxed(),
        just(Token::Break).then_ignore(semi()).to(StmtKind::Break),
        just(Token::Continue)
            .then_ignore(semi())
            .to(StmtKind::Continue),
        return_stmt.boxed(),
        typedef.boxed(),
        using.boxed(),
        import.boxed(),
        include.boxed(),
    )));
    let stmt_kind = choice((
        own_token_stmt.boxed(),
        super::structs::struct_def(ident.clone(), block_body.clone(), sp).boxed(),
        super::structs::operator_def(ty.clone(), params.clone(), block_body.clone(), sp).boxed(),
        super::structs::static_member(stmt.clone()).boxed(),
        fun_def.boxed(),
        decl.clone().then_ignore(semi()).map(|s| s.kind).boxed(),
        expr.clone().then_ignore(semi()).map(StmtKind::Expr).boxed(),
    ));
    stmt.define(
        stmt_kind
            .map_with(move |kind, e| Stmt {
                kind,
                span: sp(e.span()),
            })
            .labelled("statement"),
    );

    // At the top level a stray `}` (reported by the pre-scan) is skipped.
    let program = choice((stmt_rec.map(Some), just(Token::RBrace).to(None)))
        .repeated()
        .collect::<Vec<Option<Stmt>>>()
        .map(|v| v.into_iter().flatten().collect::<Vec<Stmt>>())
        .then_ignore(end())
        .boxed();

    let expression = expr
        .clone()
        .then_ignore(semi().or_not())
        .then_ignore(end())
        .boxed();

    Parsers {
        program,
        expression,
    }
}
