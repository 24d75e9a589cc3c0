//! Checking and reporting scale linearly: ten times the globals or the errors take about ten
//! times as long (the bound is a ratio, so that it holds on a slow or busy machine), and a
//! flat operator chain of any length checks and runs.

use dq::check::{Checker, Session};
use dq::syntax::ast::{self, BinaryOp, ExprKind, Span, StmtKind};
use dq::Interpreter;
use std::time::{Duration, Instant};

/// The time of checking `source` (and rendering what it reports) in a fresh interpreter,
/// with the number of diagnostics.
fn check_time(source: &str) -> (Duration, usize, String) {
    let mut dq = Interpreter::new();
    let start = Instant::now();
    let (count, text) = match dq.check("scale.dq", source) {
        Ok(()) => (0, String::new()),
        Err(d) => (d.items.len(), dq.render(&d, false)),
    };
    (start.elapsed(), count, text)
}

/// Ten times the input must take less than 25 times as long (linear is 10; the quadratic
/// checker this guards against took 100 times as long).
fn assert_linear(what: &str, small: Duration, large: Duration) {
    let ratio = large.as_secs_f64() / small.as_secs_f64();
    eprintln!("{what}: {small:?} then {large:?}, {ratio:.1} times");
    assert!(
        ratio < 25.0,
        "{what}: ten times the input took {ratio:.1} times as long ({small:?}, {large:?})"
    );
}

/// `int g0 = 0; int g1 = g0 + 1; …` as a syntax tree (the parser's own linearity is shown by
/// the flat sum below; parsing 100,000 declarations in a debug build would take most of the
/// time).
fn globals(n: usize) -> ast::Program {
    let at = Span::new(0, 0, 0);
    let ident = |name: String| ast::Ident {
        name: name.into(),
        span: at,
    };
    let expr = |kind| ast::Expr { kind, span: at };
    let stmts = (0..n)
        .map(|i| {
            let init = match i {
                0 => expr(ExprKind::Int(0)),
                _ => expr(ExprKind::Binary(
                    BinaryOp::Add,
                    Box::new(expr(ExprKind::Name(ident(format!("g{}", i - 1))))),
                    Box::new(expr(ExprKind::Int(1))),
                )),
            };
            ast::Stmt {
                kind: StmtKind::VarDecl {
                    ty: Some(ast::TypeExpr {
                        kind: ast::TypeExprKind::Named(ident("int".into())),
                        span: at,
                    }),
                    vars: vec![ast::VarDeclarator {
                        name: ident(format!("g{i}")),
                        init: Some(init),
                    }],
                },
                span: at,
            }
        })
        .collect();
    ast::Program { stmts }
}

/// The time the checker takes over `program`, in a fresh session.
fn checker_time(program: &ast::Program) -> Duration {
    let mut session = Session::new();
    let start = Instant::now();
    let checked = Checker::new(&mut session).check_program(program);
    let took = start.elapsed();
    let checked = checked.unwrap_or_else(|d| panic!("{d:?}"));
    assert_eq!(checked.program.len(), program.stmts.len());
    took
}

#[test]
fn checking_100000_globals_takes_ten_times_10000() {
    let small = checker_time(&globals(10_000));
    let large = checker_time(&globals(100_000));
    assert_linear("globals", small, large);
}

/// `n` errors of three kinds: a type mismatch, an unknown name (with a "did you mean" for
/// the first few), and a use before the declaration (which says on which line).
fn errors(n: usize) -> String {
    (0..n)
        .map(|i| match i % 3 {
            0 => format!("int e{i} = \"text\";\n"),
            1 => format!("write(undeclared{i});\n"),
            _ => format!("write(later{i});\nint later{i} = 1;\n"),
        })
        .collect()
}

#[test]
fn checking_and_reporting_20000_errors_takes_ten_times_2000() {
    let (small, count, _) = check_time(&errors(2_000));
    assert_eq!(count, 2_000);
    let (large, count, text) = check_time(&errors(20_000));
    assert_eq!(count, 20_000);
    assert_linear("errors", small, large);
    // The report shows the first hundred and counts the rest.
    assert_eq!(text.matches("Error: type error").count(), 100, "{text}");
    assert!(
        text.ends_with("… and 19900 more errors (only the first 100 are shown)\n"),
        "{}",
        &text[text.len().saturating_sub(300)..]
    );
    assert!(text.contains("is declared later, on line 4:"), "{text}");
}

#[test]
fn a_flat_sum_of_100000_terms_checks_and_runs() {
    let mut dq = Interpreter::new();
    dq.capture_output();
    let sum = vec!["x"; 100_000].join(" + ");
    dq.run("sum.dq", &format!("real x = 0.5; write({sum});"))
        .unwrap_or_else(|d| panic!("{}", dq.render(&d, false)));
    assert_eq!(dq.take_output(), "50000\n");
}

#[test]
fn checking_a_long_program_ends_at_the_time_limit_and_keeps_nothing() {
    let mut dq = Interpreter::new();
    dq.set_limits(dq::Limits {
        timeout: Some(Duration::from_millis(1)),
        ..dq::Limits::default()
    });
    let source: String = (0..20_000).map(|i| format!("int g{i} = {i};\n")).collect();
    let err = dq.run("long.dq", &source).unwrap_err();
    assert_eq!(err.items.len(), 1, "{err}");
    assert_eq!(err.items[0].phase, dq::Phase::Runtime);
    assert!(err.to_string().contains("time limit reached"), "{err}");
    // The check stopped, so nothing of the program is declared.
    assert!(dq.global("g0").is_none());
    dq.set_limits(dq::Limits::default());
    dq.run("short.dq", "int g0 = 7;").unwrap();
    assert_eq!(dq.global("g0").and_then(|v| v.as_int()), Some(7));
}

#[test]
fn many_tied_overloads_make_short_errors() {
    // 40 overloads that `f(1)` fits equally well (they differ in defaulted parameters), and
    // 2000 such calls: each error lists 8 candidates, and 100 errors are printed.
    let mut source: String = (1..=40)
        .map(|n| {
            let params: Vec<String> = (0..n).map(|i| format!("real b{i} = 0")).collect();
            format!("void f(int a, {}) {{}}\n", params.join(", "))
        })
        .collect();
    source.push_str(&"f(1);\n".repeat(2000));
    let (_, count, text) = check_time(&source);
    assert_eq!(count, 2000);
    assert_eq!(
        text.matches("matches several overloads equally well")
            .count(),
        100
    );
    assert_eq!(text.matches("candidate: void f(").count(), 800, "{text}");
    assert_eq!(text.matches("… and 32 more").count(), 100, "{text}");
    assert!(text.len() < 400_000, "{} bytes", text.len());
}

/// "Did you mean" between two long names costs their length, not the product of their
/// lengths (two names of 300,000 characters were 9·10¹⁰ steps of the whole table).
#[test]
fn a_long_misspelt_name_is_suggested_in_linear_time() {
    let name = "y".repeat(300_000);
    let source = format!("int {name} = 1; write({}z);", &name[1..]);
    let (time, count, text) = check_time(&source);
    assert_eq!(count, 1, "{text}");
    assert!(
        text.contains("did you mean"),
        "{}",
        &text[..text.len().min(400)]
    );
    assert!(time < Duration::from_secs(10), "{time:?}");
}
