//! The REPL, driven like a person would: the real `dq` binary in a pseudo-terminal.
//!
//! The line editor redraws the line (prompt included) as it is typed, so the tests wait for
//! output that only the REPL's answer contains, never for a bare prompt right after typing.

use rexpect::process::wait::WaitStatus;
use rexpect::session::{spawn_command, PtySession};
use std::path::{Path, PathBuf};
use std::process::Command;

const TIMEOUT_MS: u64 = 10_000;

/// A scratch directory for one test, removed when the test ends.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let dir = std::env::temp_dir().join(format!("dq-repl-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a scratch directory");
        Scratch(dir)
    }

    fn history(&self) -> PathBuf {
        self.0.join("history")
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// rexpect reads the terminal byte by byte, each byte a `char`: a UTF-8 needle must be spelt
/// the same way to be found.
fn bytewise(s: &str) -> String {
    s.bytes().map(char::from).collect()
}

/// Waits for `needle` in the output.
fn expect(p: &mut PtySession, needle: &str) -> Result<String, rexpect::error::Error> {
    p.exp_string(&bytewise(needle))
}

/// Starts `dq` with no arguments and waits for its first prompt.
fn start(history: &Path, dir: &Path) -> PtySession {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_dq"));
    cmd.env("DQ_HISTORY", history)
        .env("NO_COLOR", "1")
        .env("TERM", "xterm")
        .current_dir(dir);
    let mut p = spawn_command(cmd, Some(TIMEOUT_MS)).expect("dq starts in a pty");
    expect(&mut p, "Type :help").expect("the banner");
    expect(&mut p, "dq> ").expect("the first prompt");
    p
}

/// Types `line` and Enter; waits for `answer` (which must not occur in `line`, as the typed
/// line is echoed), then for the next prompt. Only then is it safe to type again: like any
/// line editor, rustyline discards what was typed ahead while the input ran.
fn enter(p: &mut PtySession, line: &str, answer: Option<&str>, prompt: &str) {
    p.send_line(line).expect("typing");
    // The editor redraws the line while it is typed; Enter ends it with the first newline.
    if let Err(e) = expect(p, "\r\n") {
        panic!("after {line:?}, expected the end of the line: {e}");
    }
    if let Some(answer) = answer {
        assert!(!line.contains(answer), "{answer:?} is in {line:?}");
        if let Err(e) = expect(p, answer) {
            panic!("after {line:?}, expected {answer:?}: {e}");
        }
    }
    if let Err(e) = expect(p, prompt) {
        panic!("after {line:?}, expected the prompt {prompt:?}: {e}");
    }
}

/// An input that answers.
fn ask(p: &mut PtySession, line: &str, answer: &str) {
    enter(p, line, Some(answer), "dq> ");
}

/// An input that runs quietly.
fn quiet(p: &mut PtySession, line: &str) {
    enter(p, line, None, "dq> ");
}

/// An unfinished input: the continuation prompt follows.
fn more(p: &mut PtySession, line: &str) {
    enter(p, line, None, "...> ");
}

/// At a prompt: leave with Ctrl-D and check the exit status.
fn leave(mut p: PtySession) {
    p.send_control('d').expect("Ctrl-D");
    p.exp_eof().expect("dq ends");
    match p.process.wait() {
        Ok(WaitStatus::Exited(_, 0)) => {}
        other => panic!("dq should exit 0 on Ctrl-D, got {other:?}"),
    }
}

#[test]
fn an_expression_echoes_its_value() {
    let s = Scratch::new("echo");
    let mut p = start(&s.history(), &s.0);
    ask(&mut p, "dual(1,2)*dual(3,4)", "3+10ε");
    // A void expression echoes nothing but what it writes.
    ask(&mut p, "write(\"hi\" + \"there\")", "hithere");
    ask(&mut p, "1.5 + 2", "3.5");
    leave(p);
}

#[test]
fn a_function_spans_lines_and_persists() {
    let s = Scratch::new("multiline");
    let mut p = start(&s.history(), &s.0);
    more(&mut p, "real twice(real x) {");
    more(&mut p, "  return 2x;");
    quiet(&mut p, "}");
    ask(&mut p, "twice(21)", "42");
    // An unfinished declaration waits for its `;`.
    more(&mut p, "real seven = 3 +");
    quiet(&mut p, "4;");
    ask(&mut p, "seven * 11", "77");
    leave(p);
}

#[test]
fn an_error_loses_no_state() {
    let s = Scratch::new("error");
    let mut p = start(&s.history(), &s.0);
    quiet(&mut p, "real base = 20;");
    ask(
        &mut p,
        "real bad = base + nosuchname;",
        "unknown name `nosuchname`",
    );
    ask(&mut p, "base + 0.5", "20.5");
    ask(&mut p, "write(bad)", "unknown name `bad`");
    // Redeclaring replaces the old declaration.
    quiet(&mut p, "int base = 7;");
    ask(&mut p, "base * 6", "42");
    leave(p);
}

#[test]
fn type_help_and_vars() {
    let s = Scratch::new("commands");
    let mut p = start(&s.history(), &s.0);
    ask(&mut p, ":type 1 + 2.5", "real");
    ask(&mut p, ":type motor(dual(1,2), line(O, Z))", "dualquat");
    ask(
        &mut p,
        ":help motor",
        "dualquat motor(dual Theta, dualquat A)",
    );
    ask(&mut p, ":help", ":vars");
    quiet(&mut p, "real alpha = 2.25;");
    quiet(&mut p, "dual beta = dual(1, 3);");
    p.send_line(":vars").unwrap();
    expect(&mut p, "real alpha = 2.25").unwrap();
    expect(&mut p, "dual beta = 1+3ε").unwrap();
    expect(&mut p, "dq> ").unwrap();
    ask(&mut p, ":frobnicate", "unknown command");
    ask(&mut p, ":save pic.png", "the picture is empty");
    leave(p);
}

#[test]
fn history_is_recalled_in_the_next_session() {
    let s = Scratch::new("history");
    let mut p = start(&s.history(), &s.0);
    ask(&mut p, "dual(5,6)*2", "10+12ε");
    leave(p);

    let mut p = start(&s.history(), &s.0);
    p.send("\x1b[A").unwrap();
    p.flush().unwrap();
    expect(&mut p, "dual(5,6)*2").expect("Up recalls the last input");
    ask(&mut p, "", "10+12ε");
    leave(p);
}

#[test]
fn ctrl_c_drops_the_input_and_ctrl_d_leaves() {
    let s = Scratch::new("ctrlc");
    let mut p = start(&s.history(), &s.0);
    more(&mut p, "dual lost = dual(1,");
    p.send("314159").unwrap();
    p.flush().unwrap();
    expect(&mut p, "314159").expect("the half-typed line");
    p.send_control('c').unwrap();
    expect(&mut p, "dq> ").expect("a fresh prompt");
    // Neither line of the unfinished input survives.
    ask(&mut p, ":vars", "no variables or functions yet");
    ask(&mut p, "lost", "unknown name `lost`");
    leave(p);
}

#[test]
fn ctrl_c_interrupts_a_computation_and_keeps_the_session() {
    let s = Scratch::new("interrupt");
    let mut p = start(&s.history(), &s.0);
    quiet(&mut p, "int kept = 42;");
    p.send_line("write(\"spin\" + \"ning\"); int n = 0; while (true) ++n;")
        .unwrap();
    p.flush().unwrap();
    // Once it has written (the echoed line does not contain the word), the loop is running.
    expect(&mut p, "spinning").expect("the loop started");
    p.send_control('c').unwrap();
    expect(&mut p, "runtime error: interrupted").expect("the interruption reported");
    expect(&mut p, "dq> ").expect("a fresh prompt");
    ask(&mut p, "kept + 1", "43");
    leave(p);
}

#[test]
fn quit_leaves_too() {
    let s = Scratch::new("quit");
    let mut p = start(&s.history(), &s.0);
    p.send_line(":quit").unwrap();
    p.exp_eof().expect("dq ends");
    assert!(matches!(p.process.wait(), Ok(WaitStatus::Exited(_, 0))));
}

#[test]
fn a_long_input_shows_a_status_line_that_is_gone_before_the_report() {
    let s = Scratch::new("status");
    let mut p = start(&s.history(), &s.0);
    p.send_line("write(\"spin\" + \"ning\"); int n = 0; while (true) ++n;")
        .unwrap();
    p.flush().unwrap();
    expect(&mut p, "spinning").expect("the loop started");
    expect(&mut p, "\r\x1b[2Krunning the input: ").expect("a status line after a second");
    p.send_control('c').unwrap();
    let before = expect(&mut p, "runtime error: interrupted").expect("the interruption");
    let erased = before.rfind("\r\x1b[2K").expect("the line erased");
    assert!(
        !before[erased..].contains("running"),
        "the status line was drawn again after it was erased: {before:?}"
    );
    expect(&mut p, "dq> ").expect("a fresh prompt");
    ask(&mut p, "1 + 1", "2");
    leave(p);
}

#[test]
fn greek_names_tab_to_letters_a_missing_semicolon_is_hinted_and_overloads_listed() {
    let s = Scratch::new("greek");
    let mut p = start(&s.history(), &s.0);
    // `\Theta` then Tab becomes Θ, `\epsilon` the dual unit ε.
    p.send("dual \\Theta\t").unwrap();
    p.flush().unwrap();
    expect(&mut p, "dual Θ").expect("\\Theta<Tab> gives Θ");
    p.send(" = 1 + 2\\epsilon\t").unwrap();
    p.flush().unwrap();
    expect(&mut p, "2ε").expect("\\epsilon<Tab> gives ε");
    // Without its `;` the declaration waits, and says why.
    enter(&mut p, "", Some("hint: a statement ends with `;`"), "...> ");
    quiet(&mut p, ";");
    ask(&mut p, "Θ * Θ", "1+4ε");
    // An unfinished expression gets no such hint: a `;` would not finish it.
    more(&mut p, "real r = 1 +");
    quiet(&mut p, "2;");
    // `:type` of a name with overloads lists them all.
    p.send_line(":type sin").unwrap();
    expect(&mut p, "real sin(real x)").expect("the real overload");
    expect(&mut p, "dual sin(dual").expect("the dual overload");
    expect(&mut p, "dq> ").unwrap();
    leave(p);
}
