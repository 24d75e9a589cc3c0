//! Diagnostics never print a control character of the source raw: NUL, ESC and the rest
//! show as `\u{0}`, `\u{1b}`, in the excerpt, in messages that quote the script (its
//! strings, its file name), and in the plain `Display` of the errors. A script cannot drive
//! the terminal of whoever reads its errors.

use dq::Interpreter;

/// Whether `text` holds a control character other than a line feed.
fn has_raw_control(text: &str) -> bool {
    text.chars().any(|c| c.is_control() && c != '\n')
}

/// `text` without its colour sequences (`ESC [ 38;5;246 m`).
fn without_colours(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(at) = rest.find("\x1b[") {
        out.push_str(&rest[..at]);
        let after = &rest[at + 2..];
        let len = after
            .find(|c: char| !(c.is_ascii_digit() || c == ';'))
            .filter(|&i| after[i..].starts_with('m'))
            .map_or(0, |i| i + 1);
        if len == 0 {
            // Not a colour: keep the ESC for the caller to find.
            out.push('\x1b');
            rest = &rest[at + 1..];
        } else {
            rest = &after[len..];
        }
    }
    out.push_str(rest);
    out
}

fn rendered(name: &str, source: &str) -> (String, String, String) {
    let mut dq = Interpreter::new();
    dq.capture_output();
    let err = dq.run(name, source).unwrap_err();
    (
        dq.render(&err, false),
        dq.render(&err, true),
        err.to_string(),
    )
}

#[test]
fn nul_and_esc_in_the_source_show_escaped_in_the_excerpt() {
    let (plain, coloured, display) = rendered("nul.dq", "int x = 1;\x1b[2J\0\nwrite(x);\n");
    assert!(!has_raw_control(&plain), "{plain:?}");
    assert!(plain.contains("int x = 1;\\u{1b}[2J\\u{0}"), "{plain}");
    assert!(plain.contains("unexpected character"), "{plain}");
    // Colour adds ESC only to start colours (`ESC [ digits m`), never one of the script's.
    let uncoloured = without_colours(&coloured);
    assert!(!has_raw_control(&uncoloured), "{coloured:?}");
    assert!(
        uncoloured.contains("int x = 1;\\u{1b}[2J\\u{0}"),
        "{uncoloured}"
    );
    assert!(!has_raw_control(&display), "{display:?}");
}

#[test]
fn the_caret_points_at_the_place_after_an_escaped_character() {
    // The type error is at the last `s`, after an ESC earlier on the same line.
    let (plain, _, _) = rendered("after.dq", "string s = \"\x1b]0;title\x07\"; int x = s;\n");
    assert!(!has_raw_control(&plain), "{plain:?}");
    let lines: Vec<&str> = plain.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.contains("int x = s;"))
        .unwrap_or_else(|| panic!("no excerpt: {plain}"));
    assert!(
        lines[at].contains("\"\\u{1b}]0;title\\u{7}\""),
        "{}",
        lines[at]
    );
    let column = |line: &str, pattern: &str| {
        let byte = line.rfind(pattern).expect("found");
        line[..byte].chars().count()
    };
    let caret_line = lines[at + 1..]
        .iter()
        .find(|l| l.contains('┬'))
        .expect("a caret");
    assert_eq!(column(caret_line, "┬"), column(lines[at], "s;"), "{plain}");
}

#[test]
fn messages_that_quote_the_script_show_its_control_characters_escaped() {
    // A runtime error carrying the script's own string.
    let (plain, _, display) = rendered("assert.dq", "assert(false, \"\x1b[31mred\x1b[0m\\0\");\n");
    for text in [&plain, &display] {
        assert!(!has_raw_control(text), "{text:?}");
        assert!(text.contains("\\u{1b}[31mred"), "{text}");
    }
    // A file name.
    let (plain, _, _) = rendered("evil\x1b[2J.dq", "write(nope);\n");
    assert!(!has_raw_control(&plain), "{plain:?}");
    assert!(plain.contains("evil\\u{1b}[2J.dq:1:"), "{plain}");
}

#[test]
fn a_long_line_excerpt_escapes_too() {
    let source = format!("int x = {}\x1b[2J + oops;\n", "1 + ".repeat(200));
    let (plain, _, _) = rendered("long.dq", &source);
    assert!(!has_raw_control(&plain), "{plain:?}");
    assert!(plain.contains("\\u{1b}[2J"), "{plain}");
}
