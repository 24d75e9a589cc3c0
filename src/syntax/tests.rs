//! Unit tests of the lexer and the parser. The parser tests print the tree as compact
//! s-expressions.

use super::ast::*;
use super::lexer::{lex, Num, Token};
use super::{is_incomplete, keywords, parse_expression, parse_program};
use crate::diagnostic::Diagnostic;

// ---- printing ----

fn ty(t: &TypeExpr) -> String {
    match &t.kind {
        TypeExprKind::Named(n) => n.name.to_string(),
        TypeExprKind::Array(e) => format!("{}[]", ty(e)),
        TypeExprKind::Function { ret, params } => format!(
            "{}({})",
            ty(ret),
            params.iter().map(ty).collect::<Vec<_>>().join(",")
        ),
    }
}

fn list(es: &[Expr]) -> String {
    es.iter().map(ex).collect::<Vec<_>>().join(" ")
}

fn ex(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Int(i) => i.to_string(),
        ExprKind::Real(r) => format!("{r:?}"),
        ExprKind::Str(s) => format!("{s:?}"),
        ExprKind::Bool(b) => b.to_string(),
        ExprKind::Cycle => "cycle".into(),
        ExprKind::Name(n) => n.name.to_string(),
        ExprKind::Tuple(items) => format!("(tuple {})", list(items)),
        ExprKind::ArrayLit(items) => format!("{{{}}}", list(items)),
        ExprKind::NewArray {
            elem,
            dims,
            sizes,
            init,
        } => format!(
            "(new {} {dims} [{}]{})",
            ty(elem),
            list(sizes),
            init.as_ref()
                .map_or(String::new(), |i| format!(" {{{}}}", list(i)))
        ),
        ExprKind::Lambda(f) => format!("(lambda {})", fun(f)),
        ExprKind::New(t) => format!("(new {})", ty(t)),
        ExprKind::Unary(op, x) => format!("({} {})", op.symbol(), ex(x)),
        ExprKind::Binary(op, a, b) => format!("({} {} {})", op.symbol(), ex(a), ex(b)),
        ExprKind::Assign { op, target, value } => format!(
            "({}= {} {})",
            op.map_or("", |o| o.symbol()),
            ex(target),
            ex(value)
        ),
        ExprKind::IncDec {
            increment,
            prefix,
            target,
        } => format!(
            "({}{} {})",
            if *prefix { "pre" } else { "post" },
            if *increment { "++" } else { "--" },
            ex(target)
        ),
        ExprKind::Ternary {
            cond,
            then,
            otherwise,
        } => format!("(? {} {} {})", ex(cond), ex(then), ex(otherwise)),
        ExprKind::Cast {
            ty: t,
            args,
            parenthesised,
        } => {
            let mut s = format!("(cast{} {}", if *parenthesised { "()" } else { "" }, ty(t));
            for a in args {
                s.push(' ');
                s.push_str(&ex(&a.value));
            }
            s + ")"
        }
        ExprKind::Call { callee, args } => {
            let mut s = format!("(call {}", ex(callee));
            for a in args {
                s.push(' ');
                if let Some(n) = &a.name {
                    s.push_str(&format!("{}=", n.name));
                }
                s.push_str(&ex(&a.value));
            }
            s.push(')');
            s
        }
        ExprKind::Index { target, index } => format!("(idx {} {})", ex(target), ex(index)),
        ExprKind::Slice { target, start, end } => {
            let bound = |b: &Option<Box<Expr>>| b.as_deref().map_or("_".to_string(), ex);
            format!("(slice {} {} {})", ex(target), bound(start), bound(end))
        }
        ExprKind::Field { target, field } => format!("(. {} {})", ex(target), field.name),
        ExprKind::Error => "ERR".into(),
    }
}

fn fun(f: &FunctionDef) -> String {
    let params: Vec<String> = f
        .params
        .iter()
        .map(|p| match &p.default {
            Some(d) => format!("{} {}={}", ty(&p.ty), p.name.name, ex(d)),
            None => format!("{} {}", ty(&p.ty), p.name.name),
        })
        .collect();
    let name = f
        .name
        .as_ref()
        .map_or(String::new(), |n| format!("{} ", n.name));
    format!(
        "{name}{} ({}) {}",
        ty(&f.ret),
        params.join(", "),
        block(&f.body)
    )
}

fn block(stmts: &[Stmt]) -> String {
    format!("{{{}}}", stmts.iter().map(st).collect::<Vec<_>>().join(" "))
}

fn st(s: &Stmt) -> String {
    match &s.kind {
        StmtKind::Empty => ";".into(),
        StmtKind::Expr(e) => format!("{};", ex(e)),
        StmtKind::VarDecl { ty: t, vars } => {
            let vs: Vec<String> = vars
                .iter()
                .map(|v| match &v.init {
                    Some(i) => format!("{}={}", v.name.name, ex(i)),
                    None => v.name.name.to_string(),
                })
                .collect();
            format!(
                "(decl {} {})",
                t.as_ref().map_or("var".to_string(), ty),
                vs.join(" ")
            )
        }
        StmtKind::Function(f) => format!("(fn {})", fun(f)),
        StmtKind::Block(b) => block(b),
        StmtKind::If {
            cond,
            then,
            otherwise,
        } => match otherwise {
            Some(o) => format!("(if {} {} {})", ex(cond), st(then), st(o)),
            None => format!("(if {} {})", ex(cond), st(then)),
        },
        StmtKind::While { cond, body } => format!("(while {} {})", ex(cond), st(body)),
        StmtKind::DoWhile { body, cond } => format!("(do {} {})", st(body), ex(cond)),
        StmtKind::For {
            init,
            cond,
            step,
            body,
        } => format!(
            "(for {} {} [{}] {})",
            init.as_ref().map_or("_".to_string(), |i| st(i)),
            cond.as_ref().map_or("_".to_string(), ex),
            list(step),
            st(body)
        ),
        StmtKind::ForEach {
            ty: t,
            var,
            iterable,
            body,
        } => format!(
            "(foreach {} {} {} {})",
            t.as_ref().map_or("var".to_string(), ty),
            var.name,
            ex(iterable),
            st(body)
        ),
        StmtKind::Break => "break;".into(),
        StmtKind::Continue => "continue;".into(),
        StmtKind::Return(e) => match e {
            Some(e) => format!("(return {})", ex(e)),
            None => "(return)".into(),
        },
        StmtKind::Typedef { name, ty: t } => format!("(typedef {} {})", name.name, ty(t)),
        StmtKind::Import(Import::Module(m)) => format!("(import {})", m.name),
        StmtKind::Import(Import::File { path, .. }) => format!("(import {path:?})"),
        StmtKind::Include { path, .. } => format!("(include {path:?})"),
        StmtKind::Struct(d) => format!("(struct {} {})", d.name.name, block(&d.body)),
        StmtKind::Static(s) => format!("(static {})", st(s)),
    }
}

// ---- helpers ----

fn messages(d: &[Diagnostic]) -> Vec<String> {
    d.iter().map(|d| d.to_string()).collect()
}

/// An expression, printed; panics (in the test) on diagnostics.
fn e(src: &str) -> String {
    match parse_expression(src, 0) {
        Ok(x) => ex(&x),
        Err(d) => panic!("{src:?}: {:?}", messages(&d)),
    }
}

/// A program, printed statement by statement; panics (in the test) on diagnostics.
fn p(src: &str) -> String {
    let (prog, d) = parse_program(src, 0);
    assert!(d.is_empty(), "{src:?}: {:?}", messages(&d));
    prog.stmts.iter().map(st).collect::<Vec<_>>().join(" ")
}

/// The diagnostics of a program.
fn errs(src: &str) -> Vec<String> {
    messages(&parse_program(src, 0).1)
}

fn toks(src: &str) -> Vec<Token> {
    let (t, d) = lex(src, 0);
    assert!(d.is_empty(), "{src:?}: {:?}", messages(&d));
    t.into_iter().map(|(t, _)| t).collect()
}

fn id(s: &str) -> Token {
    Token::Ident(s.into())
}
fn int(i: i64) -> Token {
    Token::Number(Num::Int(i))
}
fn real(r: f64) -> Token {
    Token::Number(Num::Real(r))
}

// ---- lexer ----

#[test]
fn lex_keywords() {
    use Token::*;
    assert_eq!(
        toks("if else while do for break continue return typedef using import include new var true false cycle"),
        vec![
            If, Else, While, Do, For, Break, Continue, Return, Typedef, Using, Import, Include,
            New, Var, True, False, Cycle
        ]
    );
    assert_eq!(keywords().len(), 17);
    assert_eq!(toks("iffy new_ x"), vec![id("iffy"), id("new_"), id("x")]);
}

#[test]
fn lex_operators() {
    use Token::*;
    assert_eq!(
        toks("+ - * / # % ^ ** < <= > >= == != && || ! ? : = += -= *= /= ^= ++ -- .. . , ; ( ) [ ] { }"),
        vec![
            Plus, Minus, Star, Slash, Hash, Percent, Caret, StarStar, Lt, Le, Gt, Ge, EqEq, Ne,
            AndAnd, OrOr, Bang, Question, Colon, Assign, PlusAssign, MinusAssign, StarAssign,
            SlashAssign, CaretAssign, PlusPlus, MinusMinus, DotDot, Dot, Comma, Semi, LParen,
            RParen, LBracket, RBracket, LBrace, RBrace
        ]
    );
}

#[test]
fn lex_numbers() {
    assert_eq!(toks("42"), vec![int(42)]);
    assert_eq!(toks("1.5"), vec![real(1.5)]);
    assert_eq!(toks(".5"), vec![real(0.5)]);
    assert_eq!(toks("1."), vec![real(1.0)]);
    assert_eq!(toks("1e-3"), vec![real(1e-3)]);
    assert_eq!(toks("2.5E+4"), vec![real(2.5e4)]);
    assert_eq!(toks("3e2"), vec![real(300.0)]);
    assert_eq!(toks("9223372036854775807"), vec![int(i64::MAX)]);
    assert_eq!(toks("2eps"), vec![int(2), Token::Juxt, id("eps")]);
    assert_eq!(toks("2e"), vec![int(2), Token::Juxt, id("e")]);
    assert_eq!(toks("1e-x")[..3], [int(1), Token::Juxt, id("e")]);
    // `1..x` is not the real `1.` followed by `.x`.
    assert_eq!(toks("1..x"), vec![int(1), Token::DotDot, id("x")]);
    assert_eq!(toks("a..b"), vec![id("a"), Token::DotDot, id("b")]);
}

#[test]
fn lex_juxtaposition_needs_adjacency() {
    assert_eq!(toks("2 x"), vec![int(2), id("x")]);
    assert_eq!(toks("2(x)")[..2], [int(2), Token::Juxt]);
    assert_eq!(toks("0.5Q"), vec![real(0.5), Token::Juxt, id("Q")]);
    assert_eq!(toks("x2"), vec![id("x2")]);
}

#[test]
fn lex_unicode_identifiers() {
    assert_eq!(
        toks("Θ Λ ε _x1 αβγ"),
        vec![id("Θ"), id("Λ"), id("ε"), id("_x1"), id("αβγ")]
    );
    assert_eq!(toks("2ε"), vec![int(2), Token::Juxt, id("ε")]);
}

#[test]
fn lex_strings() {
    assert_eq!(
        toks(r#""$\theta_0$""#),
        vec![Token::Str(r"$\theta_0$".into())]
    );
    assert_eq!(
        toks(r#""a\"b\\c\n""#),
        vec![Token::Str(r#"a"b\c\n"#.into())]
    );
    assert_eq!(toks(r"'a\nb\t\\\''"), vec![Token::Str("a\nb\t\\'".into())]);
    assert_eq!(
        toks(r#"'say "hi"'"#),
        vec![Token::Str(r#"say "hi""#.into())]
    );
    assert_eq!(toks(r#""""#), vec![Token::Str("".into())]);
}

#[test]
fn lex_comments() {
    assert_eq!(toks("1 // two\n3"), vec![int(1), int(3)]);
    assert_eq!(toks("1 /* two \n * ** */ 3"), vec![int(1), int(3)]);
    assert_eq!(toks("1 /**/ 3 //"), vec![int(1), int(3)]);
}

#[test]
fn lex_errors() {
    let (_, d) = lex("1 + 99999999999999999999", 0);
    assert_eq!(d.len(), 1);
    assert!(d[0].message.contains("too large"));
    assert_eq!(d[0].span.map(|s| (s.start, s.end)), Some((4, 24)));

    let (t, d) = lex("x = \"abc", 0);
    assert_eq!(d.len(), 1);
    assert!(d[0].message.contains("unterminated string"));
    assert_eq!(d[0].span.map(|s| s.start), Some(4));
    assert_eq!(t.len(), 2);

    let (_, d) = lex("1 /* never", 0);
    assert!(d[0].message.contains("unterminated block comment"));
    assert_eq!(d[0].span.map(|s| (s.start, s.end)), Some((2, 4)));

    let (t, d) = lex("a @$ b ` c", 0);
    assert_eq!(d.len(), 2, "{:?}", messages(&d));
    assert_eq!(d[0].span.map(|s| (s.start, s.end)), Some((2, 4)));
    assert_eq!(t.len(), 3);

    let (_, d) = lex(r"'a\qb'", 0);
    assert!(d[0].message.contains("unknown escape"));
    assert_eq!(d[0].span.map(|s| (s.start, s.end)), Some((2, 4)));

    let (_, d) = lex("'abc", 0);
    assert!(d[0].message.contains("unterminated string"));
}

#[test]
fn lex_spans() {
    let (t, _) = lex("ab  12.5", 3);
    let spans: Vec<(u32, u32, u32)> = t.iter().map(|(_, s)| (s.file, s.start, s.end)).collect();
    assert_eq!(spans, vec![(3, 0, 2), (3, 4, 8)]);
}

// ---- expressions: precedence ----

#[test]
fn precedence_of_every_level() {
    assert_eq!(e("a = b ? c : d || e"), "(= a (? b c (|| d e)))");
    assert_eq!(e("a || b && c"), "(|| a (&& b c))");
    assert_eq!(e("a && b == c"), "(&& a (== b c))");
    assert_eq!(e("a != b < c"), "(!= a (< b c))");
    assert_eq!(e("a <= b -- c"), "(<= a (-- b c))");
    assert_eq!(e("a > b .. c >= d"), "(>= (> a (.. b c)) d)");
    assert_eq!(e("a -- b + c"), "(-- a (+ b c))");
    assert_eq!(e("a + b * c"), "(+ a (* b c))");
    assert_eq!(e("a - b / c # d % e"), "(- a (% (# (/ b c) d) e))");
    assert_eq!(e("-a * b"), "(* (- a) b)");
    assert_eq!(e("!a && b"), "(&& (! a) b)");
    assert_eq!(e("+a"), "(+ a)");
    assert_eq!(e("-a^b"), "(- (^ a b))");
    assert_eq!(e("-2^2"), "(- (^ 2 2))");
    assert_eq!(e("a^b.c"), "(^ a (. b c))");
    assert_eq!(e("a**b**c"), "(^ a (^ b c))");
    assert_eq!(e("2^-1"), "(^ 2 (- 1))");
    assert_eq!(e("2^-x*3"), "(* (^ 2 (- x)) 3)");
    assert_eq!(e("f(x)[1].y"), "(. (idx (call f x) 1) y)");
}

#[test]
fn slices_take_either_bound_and_leave_the_ternary_its_colon() {
    assert_eq!(e("a[1:n-1]"), "(slice a 1 (- n 1))");
    assert_eq!(e("a[i:]"), "(slice a i _)");
    assert_eq!(e("a[:j]"), "(slice a _ j)");
    assert_eq!(e("a[:]"), "(slice a _ _)");
    assert_eq!(e("a[c ? 1 : 2 : 4]"), "(slice a (? c 1 2) 4)");
    assert_eq!(e("a[c ? 1 : 2]"), "(idx a (? c 1 2))");
    assert_eq!(e("m[1:][0]"), "(idx (slice m 1 _) 0)");
}

#[test]
fn associativity() {
    assert_eq!(e("a - b - c"), "(- (- a b) c)");
    assert_eq!(e("a / b * c"), "(* (/ a b) c)");
    assert_eq!(e("a -- b -- c"), "(-- (-- a b) c)");
    assert_eq!(e("a .. b -- c"), "(-- (.. a b) c)");
    assert_eq!(e("a = b = c"), "(= a (= b c))");
    assert_eq!(e("a += b -= c"), "(+= a (-= b c))");
    assert_eq!(e("x /= y ^= 2"), "(/= x (^= y 2))");
    assert_eq!(e("a ? b : c ? d : e"), "(? a b (? c d e))");
    assert_eq!(e("a ? b = 1 : c"), "(? a (= b 1) c)");
    assert_eq!(e("a < b < c"), "(< (< a b) c)");
}

#[test]
fn implicit_scaling() {
    assert_eq!(e("2x"), "(* 2 x)");
    assert_eq!(e("2pi"), "(* 2 pi)");
    assert_eq!(e("0.5Q.q"), "(* 0.5 (. Q q))");
    assert_eq!(e("3sin(t)"), "(* 3 (call sin t))");
    assert_eq!(e("2(a+b)"), "(* 2 (+ a b))");
    assert_eq!(e("2eps"), "(* 2 eps)");
    assert_eq!(e("3i"), "(* 3 i)");
    assert_eq!(e("2x^2"), "(* 2 (^ x 2))");
    assert_eq!(e("-2x"), "(- (* 2 x))");
    assert_eq!(e("2Q.q"), "(* 2 (. Q q))");
    assert_eq!(e("2x*3y"), "(* (* 2 x) (* 3 y))");
    assert_eq!(e("1/2x"), "(/ 1 (* 2 x))");
    assert_eq!(e("1.5e2x"), "(* 150.0 x)");
    assert_eq!(e("2a[1]"), "(* 2 (idx a 1))");
    assert_eq!(e("x^2y"), "(* (^ x 2) y)");
    assert_eq!(e("2x/3"), "(/ (* 2 x) 3)");
    assert!(parse_expression("2/**/x", 0).is_err());
}

#[test]
fn not_implicit_scaling_with_space() {
    assert!(parse_expression("2 x", 0).is_err());
}

#[test]
fn minus_minus_disambiguation() {
    assert_eq!(e("a -- b"), "(-- a b)");
    assert_eq!(e("a--b"), "(-- a b)");
    assert_eq!(e("--a"), "(pre-- a)");
    assert_eq!(e("++a"), "(pre++ a)");
    assert_eq!(e("a--"), "(post-- a)");
    assert_eq!(e("a++"), "(post++ a)");
    assert_eq!(e("f(a--)"), "(call f (post-- a))");
    assert_eq!(e("f(a--, b)"), "(call f (post-- a) b)");
    assert_eq!(e("(0,0)--(1,1)"), "(-- (tuple 0 0) (tuple 1 1))");
    assert_eq!(
        e("(0,0)..(1,1)--cycle"),
        "(-- (.. (tuple 0 0) (tuple 1 1)) cycle)"
    );
    assert_eq!(e("a -- --b"), "(-- a (pre-- b))");
    assert_eq!(e("a-- + b"), "(-- a (+ b))");
    assert_eq!(e("p -- -q"), "(-- p (- q))");
    assert!(parse_expression("a--*b", 0).is_err());
    assert_eq!(e("c ? a-- : b"), "(? c (post-- a) b)");
    assert_eq!(e("z--{1}"), "(-- z {1})");
    assert_eq!(e("a[i]--"), "(post-- (idx a i))");
    assert_eq!(e("-a--"), "(- (post-- a))");
    assert_eq!(
        p("a--; b++; --c; ++d;"),
        "(post-- a); (post++ b); (pre-- c); (pre++ d);"
    );
    assert_eq!(p("for (;; i--) {}"), "(for _ _ [(post-- i)] {})");
    assert_eq!(p("draw(p--q--cycle);"), "(call draw (-- (-- p q) cycle));");
}

#[test]
fn literals_tuples_arrays() {
    assert_eq!(e("1"), "1");
    assert_eq!(e("1.25"), "1.25");
    assert_eq!(e("\"s\""), "\"s\"");
    assert_eq!(e("true || false"), "(|| true false)");
    assert_eq!(e("cycle"), "cycle");
    assert_eq!(e("(a)"), "a");
    assert_eq!(e("((a))"), "a");
    assert_eq!(e("(a, b)"), "(tuple a b)");
    assert_eq!(e("(a, b, c)"), "(tuple a b c)");
    assert_eq!(e("{1, 2}"), "{1 2}");
    assert_eq!(e("{}"), "{}");
    assert_eq!(e("{1, 2,}"), "{1 2}");
    assert_eq!(e("{{1}, {2, 3}}"), "{{1} {2 3}}");
}

#[test]
fn tuple_of_four_is_an_error() {
    let d = parse_expression("(1, 2, 3, 4)", 0).unwrap_err();
    assert!(d[0].message.contains("2 or 3"), "{:?}", messages(&d));
}

#[test]
fn calls_and_named_args() {
    assert_eq!(e("f()"), "(call f)");
    assert_eq!(e("f(1, tol=1e-9)"), "(call f 1 tol=1e-9)");
    assert_eq!(
        e("LineSandwichFormula(Theta=Θ, A=A)"),
        "(call LineSandwichFormula Theta=Θ A=A)"
    );
    assert_eq!(e("f(x == 1)"), "(call f (== x 1))");
    assert_eq!(e("f(g(x))(y)"), "(call (call f (call g x)) y)");
    assert_eq!(
        e("dual(1,2)*dual(3,4)"),
        "(* (call dual 1 2) (call dual 3 4))"
    );
    // As Asymptote, a positional argument may follow a named one (the checker binds the
    // named ones first).
    assert_eq!(e("rotate(v=X, theta)"), "(call rotate v=X theta)");
    assert_eq!(e("f(a=1, 2, b=3)"), "(call f a=1 2 b=3)");
}

#[test]
fn new_arrays() {
    assert_eq!(e("new real[] {1,2}"), "(new real 1 [] {1 2})");
    assert_eq!(e("new real[]"), "(new real 1 [] {})");
    assert_eq!(e("new real[n]"), "(new real 1 [n])");
    assert_eq!(e("new real[][] {{1},{2}}"), "(new real[] 2 [] {{1} {2}})");
    assert_eq!(e("new real[n][m]"), "(new real[] 2 [n m])");
    assert_eq!(e("new real[n][]"), "(new real[] 2 [n])");
    assert!(parse_expression("new real[][n]", 0).is_err());
    assert!(parse_expression("new real[n] {1}", 0).is_err());
    // `new T` alone is a struct instance (the checker refuses it for a type that is none).
    assert_eq!(e("new real"), "(new real)");
    assert!(parse_expression("new real {1}", 0).is_err());
}

#[test]
fn lambdas() {
    assert_eq!(
        e("new real(real x) { return x^2; }"),
        "(lambda real (real x) {(return (^ x 2))})"
    );
    assert_eq!(
        e("new real(real a, int b = 1) { }"),
        "(lambda real (real a, int b=1) {})"
    );
    assert_eq!(
        e("new real[](real x) { return new real[] {x}; }"),
        "(lambda real[] (real x) {(return (new real 1 [] {x}))})"
    );
    assert_eq!(
        e("map(new real(real t) { return 2t; }, a)"),
        "(call map (lambda real (real t) {(return (* 2 t))}) a)"
    );
}

// ---- statements ----

#[test]
fn declarations() {
    assert_eq!(p("real x = 1, y;"), "(decl real x=1 y)");
    assert_eq!(
        p("var q = quat(1, 0, 0, 0);"),
        "(decl var q=(call quat 1 0 0 0))"
    );
    assert_eq!(p("real[] a;"), "(decl real[] a)");
    assert_eq!(p("dual[][] m;"), "(decl dual[][] m)");
    assert_eq!(p("ScrewMotion s = f;"), "(decl ScrewMotion s=f)");
    assert_eq!(
        p("dual Θ = dual(pi/4, 1);"),
        "(decl dual Θ=(call dual (/ pi 4) 1))"
    );
    // Not declarations.
    assert_eq!(p("dual(1,2)*x;"), "(* (call dual 1 2) x);");
    assert_eq!(p("a[i] = 1;"), "(= (idx a i) 1);");
    assert_eq!(p("a * b;"), "(* a b);");
    assert_eq!(p("x;"), "x;");
    let d = errs("var x;");
    assert!(d[0].contains("initialiser"), "{d:?}");
}

#[test]
fn functions() {
    assert_eq!(
        p("real f(real x, real y = 2) { return x + y; }"),
        "(fn f real (real x, real y=2) {(return (+ x y))})"
    );
    assert_eq!(p("void g() {}"), "(fn g void () {})");
    assert_eq!(
        p("real g(real f(real), real x) { return f(x); }"),
        "(fn g real (real(real) f, real x) {(return (call f x))})"
    );
    assert_eq!(
        p("real[] f(real[][] m) { real inner(real x) { return x; } return m[0]; }"),
        "(fn f real[] (real[][] m) {(fn inner real (real x) {(return x)}) (return (idx m 0))})"
    );
}

#[test]
fn nested_function_type_params() {
    assert_eq!(
        p("real h(real f(real t, int n)) {}"),
        "(fn h real (real(real,int) f) {})"
    );
    assert_eq!(
        p("real g(real f(real h(real)), real x) {}"),
        "(fn g real (real(real(real)) f, real x) {})"
    );
}

#[test]
fn typedef_and_using() {
    assert_eq!(p("typedef real F(real);"), "(typedef F real(real))");
    assert_eq!(p("typedef real[] V;"), "(typedef V real[])");
    assert_eq!(p("using F = real(real);"), "(typedef F real(real))");
    assert_eq!(
        p("using G = real(real, int n);"),
        "(typedef G real(real,int))"
    );
    assert_eq!(p("using V = dual[];"), "(typedef V dual[])");
    assert_eq!(
        p("typedef dualquat S(dualquat);"),
        "(typedef S dualquat(dualquat))"
    );
}

#[test]
fn control_flow() {
    assert_eq!(p("if (a) b; else c;"), "(if a b; c;)");
    assert_eq!(p("if (a) if (b) c; else d;"), "(if a (if b c; d;))");
    assert_eq!(p("while (i < 3) ++i;"), "(while (< i 3) (pre++ i);)");
    assert_eq!(
        p("do { i += 1; } while (i < 3);"),
        "(do {(+= i 1);} (< i 3))"
    );
    assert_eq!(
        p("for (int i = 0; i < n; ++i) write(i);"),
        "(for (decl int i=0) (< i n) [(pre++ i)] (call write i);)"
    );
    assert_eq!(
        p("for (i = 0, j = 1; ; ++i, --j) {}"),
        "(for {(= i 0); (= j 1);} _ [(pre++ i) (pre-- j)] {})"
    );
    assert_eq!(p("for (;;) break;"), "(for _ _ [] break;)");
    assert_eq!(
        p("for (var x : a) continue;"),
        "(foreach var x a continue;)"
    );
    assert_eq!(p("for (real x : a) {}"), "(foreach real x a {})");
    assert_eq!(p("for (real[] r : m) {}"), "(foreach real[] r m {})");
    assert_eq!(p("return; return 1;"), "(return) (return 1)");
    assert_eq!(p("{ real x; { x; } }"), "{(decl real x) {x;}}");
    assert_eq!(p(";"), ";");
    assert_eq!(p(""), "");
}

#[test]
fn imports() {
    assert_eq!(p("import three;"), "(import three)");
    assert_eq!(p("import graph3;"), "(import graph3)");
    assert_eq!(p("import \"lib.dq\";"), "(import \"lib.dq\")");
    assert_eq!(p("include \"config.asy\";"), "(include \"config.asy\")");
}

#[test]
fn spans_are_bytes() {
    let (prog, d) = parse_program("  real Θ = 1;", 7);
    assert!(d.is_empty());
    let s = &prog.stmts[0];
    assert_eq!((s.span.file, s.span.start, s.span.end), (7, 2, 14));
    let StmtKind::VarDecl { vars, .. } = &s.kind else {
        panic!("not a declaration")
    };
    assert_eq!((vars[0].name.span.start, vars[0].name.span.end), (7, 9));
    let x = parse_expression("a + b*c", 0).unwrap_or_else(|_| panic!());
    assert_eq!((x.span.start, x.span.end), (0, 7));
    let ExprKind::Binary(_, _, r) = &x.kind else {
        panic!()
    };
    assert_eq!((r.span.start, r.span.end), (4, 7));
}

// ---- errors and recovery ----

#[test]
fn several_errors_in_one_run() {
    let d = errs("real x = 1 +;\nwrite(2;\nreal y = ;\nint z = 3;\n");
    assert!(d.len() >= 2, "{d:?}");
    let (prog, _) = parse_program("real x = 1 +;\nint z = 3;\nfoo(;\nint w = 4;", 0);
    let printed: Vec<String> = prog.stmts.iter().map(st).collect();
    assert!(
        printed.contains(&"(decl int z=3)".to_string()),
        "{printed:?}"
    );
    assert!(
        printed.contains(&"(decl int w=4)".to_string()),
        "{printed:?}"
    );
}

#[test]
fn missing_semicolon_message() {
    let d = errs("x = 1\ny = 2;");
    assert_eq!(d.len(), 1, "{d:?}");
    assert!(d[0].contains("expected `;` after the expression"), "{d:?}");
}

#[test]
fn recovery_inside_blocks() {
    let (prog, d) = parse_program("real f(real x) { return x +; }\nreal g = 1;", 0);
    assert_eq!(d.len(), 1, "{:?}", messages(&d));
    assert_eq!(prog.stmts.len(), 2);
    assert_eq!(st(&prog.stmts[1]), "(decl real g=1)");
}

#[test]
fn delimiter_errors() {
    let d = errs("write(1;");
    assert!(d.iter().any(|m| m.contains("unclosed `(`")), "{d:?}");
    let d = errs("write(1));");
    assert!(d.iter().any(|m| m.contains("unmatched `)`")), "{d:?}");
    let d = errs("f(a];");
    assert!(d.iter().any(|m| m.contains("mismatched `]`")), "{d:?}");
    let d = errs("}");
    assert_eq!(d.len(), 1, "{d:?}");
    let d = errs("real f() {");
    assert_eq!(d.len(), 1, "{d:?}");
}

#[test]
fn lexical_errors_do_not_cascade() {
    let d = errs("real x = 1 @ 2;");
    assert_eq!(d.len(), 1, "{d:?}");
    let d = errs("write(\"abc);");
    assert_eq!(d.len(), 1, "{d:?}"); // the string; the `(` it swallowed is not reported
}

#[test]
fn incomplete_input() {
    assert!(is_incomplete("real f(real x) {"));
    assert!(is_incomplete("write(1,"));
    assert!(is_incomplete("real x = 1 +"));
    assert!(is_incomplete("if (x)"));
    assert!(is_incomplete("\"abc"));
    assert!(is_incomplete("/* abc"));
    assert!(is_incomplete("real x = 1"));
    assert!(!is_incomplete("write(1);"));
    assert!(!is_incomplete("1+2"));
    assert!(!is_incomplete("dual(1,2)*dual(3,4)"));
    assert!(!is_incomplete("write(1));"));
    assert!(!is_incomplete("real x = ;"));
    assert!(!is_incomplete(""));
    assert!(!is_incomplete("}"));
}

// ---- robustness ----

/// Runs `f` on a thread with a big stack (deep but legal trees are dropped recursively).
fn big_stack(f: impl FnOnce() + Send + 'static) {
    let h = std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(f)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(h.join().is_ok());
}

#[test]
fn deep_parentheses_are_an_error() {
    let src = format!("x = {}1{};", "(".repeat(100_000), ")".repeat(100_000));
    let d = errs(&src);
    assert_eq!(d.len(), 1, "{d:?}");
    assert!(d[0].contains("nesting deeper than 200 levels"));
    assert!(parse_expression(&"(".repeat(100_000), 0).is_err());
    assert!(!is_incomplete(&"(".repeat(100_000)));
}

#[test]
fn deep_braces_and_minuses_are_errors() {
    let d = errs(&"{".repeat(100_000));
    assert_eq!(d.len(), 1, "{d:?}");
    let d = errs(&format!("x = {}1;", "-".repeat(100_000)));
    assert_eq!(d.len(), 1, "{d:?}");
    let d = errs(&format!("x = {}1;", "- ".repeat(100_000)));
    assert_eq!(d.len(), 1, "{d:?}");
    let d = errs(&format!("x = {}1;", "!".repeat(100_000)));
    assert_eq!(d.len(), 1, "{d:?}");
    let d = errs(&format!("{}x;", "if (a) ".repeat(100_000)));
    assert_eq!(d.len(), 1, "{d:?}");
    let d = errs(&format!("x = {}1{};", "-(".repeat(150), ")".repeat(150)));
    assert_eq!(d.len(), 1, "{d:?}");
}

#[test]
fn nesting_just_under_the_limit_parses() {
    let src = format!("x = {}1{};", "(".repeat(190), ")".repeat(190));
    assert_eq!(p(&src), "(= x 1);");
    let src = format!("x = {}1{};", "{".repeat(190), "}".repeat(190));
    assert!(errs(&src).is_empty());
    let src = format!("x = {}1;", "-".repeat(190));
    assert!(errs(&src).is_empty());
}

#[test]
fn long_flat_chain_parses() {
    big_stack(|| {
        let src = format!("x = 1{};", "+1".repeat(100_000));
        let (prog, d) = parse_program(&src, 0);
        assert!(d.is_empty());
        assert_eq!(prog.stmts.len(), 1);
        let src = format!("x = a{};", "--a".repeat(50_000));
        assert!(errs(&src).is_empty());
    });
}

#[test]
fn random_bytes_do_not_panic() {
    // A small deterministic generator (xorshift), so the test needs no dependency.
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let alphabet: Vec<char> = "(){}[];,.-+*/^#%!?:=<>&|\"'\\ \nabcxyz0123456789eΘ_newfor if"
        .chars()
        .collect();
    for round in 0..300 {
        let len = (next() % 200) as usize;
        let src: String = if round % 3 == 0 {
            let bytes: Vec<u8> = (0..len).map(|_| (next() & 0xff) as u8).collect();
            String::from_utf8_lossy(&bytes).into_owned()
        } else {
            (0..len)
                .map(|_| alphabet[(next() as usize) % alphabet.len()])
                .collect()
        };
        let _ = parse_program(&src, 0);
        let _ = parse_expression(&src, 0);
        let _ = is_incomplete(&src);
    }
}

#[test]
fn casts() {
    // `(T) e` binds tighter than `^` and looser than calls, fields and indexing.
    assert_eq!(p("(real)x^2;"), p("((real)x)^2;"));
    assert_eq!(p("(real) f(x).y;"), "(cast real (. (call f x) y));");
    assert_eq!(p("(int) 2.5 * 2;"), p("((int)2.5) * 2;"));
    assert_eq!(p("(real) x;"), "(cast real x);");
    assert_eq!(p("(real[]) a;"), "(cast real[] a);");
    // `(T)(args)`: the checker decides between a cast and a call.
    assert_eq!(p("(real)(x);"), "(cast() real x);");
    assert_eq!(p("(f)(1, 2);"), "(cast() f 1 2);");
    // A sign after `(x)` is the binary operator, as in Asymptote.
    assert_eq!(p("(x) - 1;"), p("x - 1;"));
    assert_eq!(p("(x) + y;"), p("x + y;"));
    // A parenthesised expression that is no type name is not a cast.
    assert_eq!(p("(a + b)(c);"), "(call (+ a b) c);");
    assert_eq!(p("(a[1])(c);"), "(call (idx a 1) c);");
}

#[test]
fn structs_parse_and_operator_definitions_are_named_in_one_error() {
    assert!(
        errs("struct Interval {\n  real lo = 0, hi;\n};\nInterval i = new Interval;").is_empty()
    );
    assert!(errs("void f() { struct P { int n; } P p; }").is_empty());
    assert_eq!(
        p("struct P { real x = 1, y; P next; } P p = new P;"),
        "(struct P {(decl real x=1 y) (decl P next)}) (decl P p=(new P))"
    );
    assert_eq!(
        p("struct S { static int n = 1; static int f() { return n; } }"),
        "(struct S {(static (decl int n=1)) (static (fn f int () {(return n)}))})"
    );
    assert_eq!(
        p("int static = 1; static = 2;"),
        "(decl int static=1) (= static 2);"
    );
    assert_eq!(
        p("triple operator * (triple a, triple b) { return a; }"),
        "(fn operator* triple (triple a, triple b) {(return a)})"
    );
    let src = "guide operator --(pair a, pair b) { return a .. b; }\nreal y = 2;";
    assert_eq!(
        errs(src),
        ["syntax error: this `operator` definition is Asymptote's, not available in DQ"]
    );
    // Variables of those names are still variables.
    assert!(errs("real operator = 2; real struct = 3; real z = operator + (struct);").is_empty());
}

#[test]
fn the_fast_parse_and_the_rich_parse_give_the_same_tree() {
    // The fast parse (no error bookkeeping) stands for the rich one on valid input: on every
    // example and test script both give the same tree, and the fast one reports no error
    // exactly when the rich one reports none.
    let root = env!("CARGO_MANIFEST_DIR");
    let mut checked = 0;
    for dir in ["examples", "tests/scripts", "bench"] {
        let Ok(entries) = std::fs::read_dir(format!("{root}/{dir}")) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if !matches!(
                path.extension().and_then(|e| e.to_str()),
                Some("dq" | "asy")
            ) {
                continue;
            }
            let Ok(src) = std::fs::read_to_string(&path) else {
                continue;
            };
            let (tokens, _) = lex(&src, 0);
            let toks = super::parser::to_chumsky(&tokens);
            let fast = super::parser::parse_program_tokens(0, &toks, src.len());
            let rich = super::parser::parse_program_rich(0, &toks, src.len());
            assert_eq!(fast.1.is_empty(), rich.1.is_empty(), "{}", path.display());
            assert!(fast.0 == rich.0, "{}: the trees differ", path.display());
            checked += 1;
        }
    }
    assert!(checked > 20, "only {checked} scripts found");
    // An error takes the rich path: its diagnostic names what was expected.
    let (_, diags) = parse_program("real x = ;", 0);
    assert!(
        diags
            .iter()
            .any(|d| d.message == "expected expression, found `;`"),
        "{diags:?}"
    );
}
