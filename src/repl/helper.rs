//! The line editor's helper: Tab completion, syntax colouring and the validator that asks the
//! parser whether an input is complete.

use super::command;
use crate::types::Type;
use rustyline::completion::{Completer, FilenameCompleter, Pair};
use rustyline::highlight::{CmdKind, Highlighter};
use rustyline::hint::Hinter;
use rustyline::validate::{ValidationContext, ValidationResult, Validator};
use rustyline::{Context, Helper};
use std::borrow::Cow;

/// Everything the editor asks the REPL about while a line is typed.
pub struct DqHelper {
    /// Keywords, type names, built-ins, constants and the session's names, sorted.
    names: Vec<String>,
    /// What was typed on earlier lines of the input being entered (after `dq> `, before
    /// `...> `), so the validator judges the whole input.
    pub pending: String,
    files: FilenameCompleter,
}

impl DqHelper {
    pub fn new(session_names: &[std::rc::Rc<str>]) -> Self {
        let mut h = DqHelper {
            names: Vec::new(),
            pending: String::new(),
            files: FilenameCompleter::new(),
        };
        h.set_session_names(session_names);
        h
    }

    /// Refreshes the names after an input declared new ones.
    pub fn set_session_names(&mut self, session_names: &[std::rc::Rc<str>]) {
        self.names = completion_names(session_names.iter().map(|n| &**n));
    }
}

/// The methods of arrays, which the checker knows without the table.
const ARRAY_METHODS: &[&str] = &[".push", ".pop", ".append"];

/// The words Tab can complete to: keywords, built-in type names and every visible name
/// (built-ins, constants, the user's own), without internal `__` names, sorted and unique;
/// and the methods of the built-in types as `.name`, offered after a `.`.
pub fn completion_names<'a>(visible: impl Iterator<Item = &'a str>) -> Vec<String> {
    let methods: Vec<String> = crate::stdlib::builtins()
        .iter()
        .filter(|e| e.sig.receiver.is_some())
        .map(|e| format!(".{}", e.sig.name))
        .chain(ARRAY_METHODS.iter().map(|m| m.to_string()))
        .collect();
    let mut names: Vec<String> = crate::syntax::keywords()
        .iter()
        .chain(Type::NAMES)
        .copied()
        .chain(visible)
        .filter(|n| !n.starts_with("__"))
        .map(str::to_string)
        .chain(methods)
        .collect();
    names.sort();
    names.dedup();
    names
}

fn is_ident_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The start (byte offset) of the identifier that ends at `pos`.
fn word_start(line: &str, pos: usize) -> usize {
    line[..pos]
        .char_indices()
        .rev()
        .take_while(|&(_, c)| is_ident_char(c))
        .last()
        .map_or(pos, |(i, _)| i)
}

/// What Tab offers at `pos` in `line`: the offset the completion replaces from and the
/// candidates, or `None` when file names should be completed instead.
pub fn complete_at(names: &[String], line: &str, pos: usize) -> Option<(usize, Vec<String>)> {
    let lead = line.len() - line.trim_start().len();
    if line[lead..].starts_with(':') {
        let cmd_start = lead + 1;
        let cmd_end = line[cmd_start..]
            .find(char::is_whitespace)
            .map_or(line.len(), |i| cmd_start + i);
        if (cmd_start..=cmd_end).contains(&pos) {
            let prefix = &line[cmd_start..pos];
            let fits = command::names_starting_with(prefix)
                .into_iter()
                .map(str::to_string)
                .collect();
            return Some((cmd_start, fits));
        }
        let cmd = &line[cmd_start..cmd_end];
        if ["load", "save", "l", "s", "lo", "loa", "sa", "sav"].contains(&cmd) {
            return None;
        }
    }
    let start = word_start(line, pos);
    if let Some(greek) = super::greek::complete(line, start, pos) {
        return Some(greek);
    }
    let prefix = &line[start..pos];
    if prefix.is_empty() || prefix.starts_with(|c: char| c.is_ascii_digit()) {
        return Some((pos, Vec::new()));
    }
    // After `.` come methods (the table's, as `.name`); fields are not offered.
    if line[..start].ends_with('.') {
        let methods = candidates(names, &format!(".{prefix}"))
            .into_iter()
            .map(|m| m[1..].to_string())
            .collect();
        return Some((start, methods));
    }
    Some((start, candidates(names, prefix)))
}

/// The names that begin with `prefix`, in order.
pub fn candidates(names: &[String], prefix: &str) -> Vec<String> {
    names
        .iter()
        .filter(|n| n.starts_with(prefix))
        .cloned()
        .collect()
}

impl Completer for DqHelper {
    type Candidate = Pair;

    fn complete(
        &self,
        line: &str,
        pos: usize,
        _ctx: &Context<'_>,
    ) -> rustyline::Result<(usize, Vec<Pair>)> {
        match complete_at(&self.names, line, pos) {
            Some((start, words)) => Ok((
                start,
                words
                    .into_iter()
                    .map(|w| Pair {
                        display: w.clone(),
                        replacement: w,
                    })
                    .collect(),
            )),
            None => self.files.complete_path(line, pos),
        }
    }
}

impl Hinter for DqHelper {
    type Hint = String;
}

/// What a piece of the line is, for colouring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    Keyword,
    TypeName,
    Number,
    Str,
    Comment,
    Command,
}

impl Class {
    fn style(self) -> &'static str {
        match self {
            Class::Keyword => "\x1b[1;35m",
            Class::TypeName => "\x1b[36m",
            Class::Number => "\x1b[33m",
            Class::Str => "\x1b[32m",
            Class::Comment => "\x1b[2m",
            Class::Command => "\x1b[1m",
        }
    }
}

/// The coloured pieces of `src` as byte ranges; everything else is plain.
pub fn classify(src: &str) -> Vec<(std::ops::Range<usize>, Class)> {
    let mut out = Vec::new();
    let lead = src.len() - src.trim_start().len();
    let mut i = 0;
    if src[lead..].starts_with(':') {
        let end = src[lead..]
            .find(char::is_whitespace)
            .map_or(src.len(), |n| lead + n);
        out.push((lead..end, Class::Command));
        i = end;
    }
    let next_char = |at: usize| src[at..].chars().next();
    while let Some(c) = next_char(i) {
        let start = i;
        let rest = &src[i..];
        if rest.starts_with("//") {
            i = rest.find('\n').map_or(src.len(), |n| i + n);
            out.push((start..i, Class::Comment));
        } else if let Some(body) = rest.strip_prefix("/*") {
            i = body.find("*/").map_or(src.len(), |n| i + 2 + n + 2);
            out.push((start..i, Class::Comment));
        } else if c == '"' || c == '\'' {
            // `"..."` escapes only `\"` and `\\`; `'...'` takes C escapes: either way a
            // backslash protects the next character from ending the string.
            let mut chars = rest.char_indices().skip(1);
            i = src.len();
            while let Some((n, d)) = chars.next() {
                if d == '\\' {
                    chars.next();
                } else if d == c {
                    i = start + n + 1;
                    break;
                }
            }
            out.push((start..i, Class::Str));
        } else if c.is_ascii_digit()
            || (c == '.' && rest[1..].starts_with(|d: char| d.is_ascii_digit()))
        {
            let b = src.as_bytes();
            let digits = |mut j: usize| {
                while j < b.len() && b[j].is_ascii_digit() {
                    j += 1;
                }
                j
            };
            i = digits(i);
            if i < b.len() && b[i] == b'.' {
                i = digits(i + 1);
            }
            if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
                let mut j = i + 1;
                if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                    j += 1;
                }
                if j < b.len() && b[j].is_ascii_digit() {
                    i = digits(j);
                }
            }
            out.push((start..i, Class::Number));
        } else if c.is_alphabetic() || c == '_' {
            i += rest
                .char_indices()
                .find(|&(_, d)| !is_ident_char(d))
                .map_or(rest.len(), |(n, _)| n);
            let word = &src[start..i];
            if crate::syntax::keywords().contains(&word) {
                out.push((start..i, Class::Keyword));
            } else if Type::NAMES.contains(&word) {
                out.push((start..i, Class::TypeName));
            }
        } else {
            i += c.len_utf8();
        }
    }
    out
}

/// `src` with ANSI colours; only escapes are added, so its width on screen is unchanged.
pub fn highlight(src: &str) -> String {
    let mut out = String::with_capacity(src.len() * 2);
    let mut at = 0;
    for (range, class) in classify(src) {
        out.push_str(&src[at..range.start]);
        out.push_str(class.style());
        out.push_str(&src[range.clone()]);
        out.push_str("\x1b[0m");
        at = range.end;
    }
    out.push_str(&src[at..]);
    out
}

impl Highlighter for DqHelper {
    fn highlight<'l>(&self, line: &'l str, _pos: usize) -> Cow<'l, str> {
        if classify(line).is_empty() {
            Cow::Borrowed(line)
        } else {
            Cow::Owned(highlight(line))
        }
    }

    fn highlight_char(&self, _line: &str, _pos: usize, _kind: CmdKind) -> bool {
        true
    }
}

/// Whether the input typed so far (`pending` lines, then `line`) is unfinished.
pub fn input_incomplete(pending: &str, line: &str) -> bool {
    if pending.is_empty() && line.trim_start().starts_with(':') {
        return false;
    }
    crate::syntax::is_incomplete(&join(pending, line))
}

/// The earlier lines and the new one, as one source text.
pub fn join(pending: &str, line: &str) -> String {
    if pending.is_empty() {
        line.to_string()
    } else {
        format!("{pending}\n{line}")
    }
}

impl Validator for DqHelper {
    /// A single typed line is always accepted: the REPL then shows `...> ` and reads the next
    /// line itself (rustyline cannot prompt on continuation lines). A buffer that already holds
    /// several lines — pasted, or recalled from history — is kept open while the parser says
    /// it is incomplete, so Enter adds a line to it.
    fn validate(&self, ctx: &mut ValidationContext) -> rustyline::Result<ValidationResult> {
        let input = ctx.input();
        if input.contains('\n') && input_incomplete(&self.pending, input) {
            Ok(ValidationResult::Incomplete)
        } else {
            Ok(ValidationResult::Valid(None))
        }
    }
}

impl Helper for DqHelper {}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Vec<String> {
        completion_names(["motor", "mine", "__secret", "pi", "x"].into_iter())
    }

    #[test]
    fn the_names_hold_keywords_types_and_the_session() {
        let n = names();
        for w in [
            "for", "while", "dualquat", "real", "motor", "mine", "pi", "x",
        ] {
            assert!(n.iter().any(|m| m == w), "{w} missing");
        }
        assert!(!n.iter().any(|m| m.starts_with("__")));
        let mut sorted = n.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(n, sorted);
    }

    #[test]
    fn the_real_tables_feed_completion() {
        let session = crate::check::Session::new();
        let n = completion_names(session.visible_names().iter().map(|n| &**n));
        for w in ["motor", "dual", "pi", "write", "transform_line"] {
            assert!(n.iter().any(|m| m == w), "{w} missing");
        }
        assert!(!n.iter().any(|m| m.starts_with("__")));
    }

    #[test]
    fn a_prefix_completes_to_every_name_it_begins() {
        let n = names();
        assert_eq!(complete_at(&n, "mo", 2), Some((0, vec!["motor".into()])));
        // The cursor before a command's `:` completes nothing there, and does not fail.
        assert!(complete_at(&n, " :lo", 0).is_none_or(|(_, c)| c.is_empty()));
        // After a character of two bytes, Tab is no Greek name.
        assert!(complete_at(&n, "x°", 3).is_some());
        assert_eq!(
            complete_at(&n, "write(m", 7),
            Some((6, vec!["marker".into(), "mine".into(), "motor".into()]))
        );
        assert_eq!(
            complete_at(&n, "dualq", 5),
            Some((0, vec!["dualquat".into()]))
        );
        assert_eq!(complete_at(&n, "wh", 2), Some((0, vec!["while".into()])));
        // In the middle of a line, only the part before the cursor counts.
        assert_eq!(
            complete_at(&n, "mo + 1", 2),
            Some((0, vec!["motor".into()]))
        );
    }

    #[test]
    fn nothing_is_offered_without_a_word() {
        let n = names();
        assert_eq!(complete_at(&n, "", 0), Some((0, vec![])));
        assert_eq!(complete_at(&n, "1 + ", 4), Some((4, vec![])));
        assert_eq!(complete_at(&n, "2", 1), Some((1, vec![])));
        assert_eq!(complete_at(&n, "Q.zz", 4), Some((2, vec![])));
        assert_eq!(complete_at(&n, "zzz", 3), Some((0, vec![])));
    }

    #[test]
    fn methods_complete_after_a_dot_and_only_there() {
        let n = names();
        assert_eq!(
            complete_at(&n, "currentpicture.em", 17),
            Some((15, vec!["empty".into()]))
        );
        assert_eq!(complete_at(&n, "a.pu", 4), Some((2, vec!["push".into()])));
        // A method is no name of its own.
        assert_eq!(complete_at(&n, "em", 2), Some((0, vec![])));
    }

    #[test]
    fn unicode_names_complete() {
        let n = completion_names(["Θ1", "Θ2", "Λ"].into_iter());
        let line = "write(Θ";
        assert_eq!(
            complete_at(&n, line, line.len()),
            Some((6, vec!["Θ1".into(), "Θ2".into()]))
        );
    }

    #[test]
    fn commands_and_their_arguments_complete() {
        let n = names();
        assert_eq!(complete_at(&n, ":he", 3), Some((1, vec!["help".into()])));
        assert_eq!(complete_at(&n, ":", 1).unwrap().1.len(), 7);
        assert_eq!(
            complete_at(&n, ":help mo", 8),
            Some((6, vec!["motor".into()]))
        );
        assert_eq!(
            complete_at(&n, ":type mi", 8),
            Some((6, vec!["mine".into()]))
        );
        assert_eq!(complete_at(&n, ":load ex", 8), None);
        assert_eq!(complete_at(&n, ":save pic", 9), None);
    }

    fn classes(src: &str) -> Vec<(&str, Class)> {
        classify(src)
            .into_iter()
            .map(|(r, c)| (&src[r], c))
            .collect()
    }

    #[test]
    fn colouring_finds_the_pieces() {
        assert_eq!(
            classes("for (int i = 0; i < 2.5e-3; ++i) write(\"a\\\"b\"); // done"),
            vec![
                ("for", Class::Keyword),
                ("int", Class::TypeName),
                ("0", Class::Number),
                ("2.5e-3", Class::Number),
                ("\"a\\\"b\"", Class::Str),
                ("// done", Class::Comment),
            ]
        );
        assert_eq!(
            classes("dual Θ = .5 + 'x\\'y' /* c */ 2pi"),
            vec![
                ("dual", Class::TypeName),
                (".5", Class::Number),
                ("'x\\'y'", Class::Str),
                ("/* c */", Class::Comment),
                ("2", Class::Number),
            ]
        );
        assert_eq!(classes(":help motor"), vec![(":help", Class::Command)]);
        // Unterminated pieces run to the end; identifiers with digits are not numbers.
        assert_eq!(classes("x1 \"abc"), vec![("\"abc", Class::Str)]);
        assert_eq!(classes("/* open"), vec![("/* open", Class::Comment)]);
    }

    #[test]
    fn colouring_adds_only_escapes() {
        for src in [
            "dual Θ = dual(pi/4, 1); // Θ",
            "write(\"ε\", 'é', 1e5);",
            "∀ ÷ ε 3ε",
            "",
            "\"",
            ".",
            "1e",
        ] {
            let h = highlight(src);
            let mut plain = String::new();
            let mut in_esc = false;
            for c in h.chars() {
                match (in_esc, c) {
                    (false, '\x1b') => in_esc = true,
                    (true, 'm') => in_esc = false,
                    (true, _) => {}
                    (false, c) => plain.push(c),
                }
            }
            assert_eq!(plain, src);
        }
    }

    #[test]
    fn the_validator_asks_the_parser() {
        assert!(input_incomplete("", "real f(real x) {"));
        assert!(input_incomplete("real f(real x) {", "  return 2x;"));
        assert!(!input_incomplete("real f(real x) {\n  return 2x;", "}"));
        assert!(!input_incomplete("", "1+2"));
        assert!(!input_incomplete("", "write(1)"));
        assert!(input_incomplete("", "real x = 1"));
        assert!(!input_incomplete("", ":type (1,"));
        assert_eq!(join("", "a"), "a");
        assert_eq!(join("a", "b"), "a\nb");
    }
}
