//! Snapshots of rendered lexical and syntax diagnostics (no colour).

use dq::diagnostic::SourceMap;
use dq::syntax::parse_program;

fn render(name: &str, src: &str) -> String {
    let mut map = SourceMap::default();
    let file = map.add(name, src);
    let (_, diags) = parse_program(src, file);
    map.render(&diags, false)
}

#[test]
fn lexical_error() {
    insta::assert_snapshot!(render(
        "lex.dq",
        "real x = 1 @ 2;\nint n = 99999999999999999999;\n"
    ));
}

#[test]
fn unterminated_string() {
    insta::assert_snapshot!(render(
        "string.dq",
        "write(\"$\\theta_0$\");\nlabel(\"never closed);\n"
    ));
}

#[test]
fn unterminated_comment() {
    insta::assert_snapshot!(render(
        "comment.dq",
        "real x = 1; /* a comment\nwith no end\n"
    ));
}

#[test]
fn several_syntax_errors() {
    insta::assert_snapshot!(render(
        "several.dq",
        "real x = 1 +;\nreal y = 2\nwrite(y);\nreal f(real a) {\n  return a *;\n}\nint z = (1, 2, 3, 4);\n"
    ));
}

#[test]
fn unclosed_bracket() {
    insta::assert_snapshot!(render(
        "unclosed.dq",
        "real f(real x) {\n  return sin(x;\n}\n"
    ));
}

#[test]
fn unclosed_block() {
    insta::assert_snapshot!(render("block.dq", "real f(real x) {\n  return x;\n"));
}

#[test]
fn unmatched_and_mismatched() {
    insta::assert_snapshot!(render("mismatch.dq", "write(1));\nreal a = b[1);\n"));
}

#[test]
fn nesting_limit() {
    let src = format!("real x = {}1{};\n", "(".repeat(300), ")".repeat(300));
    insta::assert_snapshot!(render("deep.dq", &src));
}
