//! The interactive REPL (`dq` with no arguments, or `dq repl`).
//!
//! Each input is either a `:command`, an expression (evaluated, and its value echoed in
//! `write`'s format unless it is `void` or an assignment) or a program (declarations and
//! statements, run in the same session, so names persist). Input that the parser finds
//! unfinished continues on the next line after `...> `.

mod command;
mod greek;
mod help;
mod helper;

use crate::diagnostic::Phase;
use crate::progress::StatusLine;
use crate::syntax::{self, ast::ExprKind};
use crate::{Diagnostics, Interpreter, Value};
use command::Command;
use helper::{input_incomplete, join, DqHelper};
use rustyline::error::ReadlineError;
use rustyline::history::FileHistory;
use rustyline::{CompletionType, Config, Editor};
use std::ffi::OsString;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const PROMPT: &str = "dq> ";
const CONTINUATION: &str = "...> ";

/// Runs the REPL until `:quit` or Ctrl-D.
pub fn run(mut interp: Interpreter) -> ExitCode {
    interp.session_mut().allow_redeclare = true;
    let config = Config::builder()
        .max_history_size(1000)
        .and_then(|b| b.history_ignore_dups(true))
        .map(|b| {
            b.completion_type(CompletionType::List)
                .auto_add_history(false)
                .build()
        })
        .unwrap_or_default();
    let mut rl: Editor<DqHelper, FileHistory> = match Editor::with_config(config) {
        Ok(rl) => rl,
        Err(e) => {
            eprintln!("dq: cannot start the line editor: {e}");
            return ExitCode::from(2);
        }
    };
    rl.set_helper(Some(DqHelper::new(&interp.session().visible_names())));
    let history = history_path(std::env::var_os("DQ_HISTORY"), dirs::data_dir());
    if let Some(path) = &history {
        if let Some(dir) = path.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        // A missing file is the first session; an unreadable one only costs the history.
        let _ = rl.load_history(path);
    }
    println!(
        "DQ {} — dual numbers, quaternions, dual quaternions. Type :help for help, Ctrl-D to leave.",
        env!("CARGO_PKG_VERSION")
    );
    let mut repl = Repl {
        interp,
        color: use_color(),
    };
    let mut pending = String::new();
    loop {
        if let Some(h) = rl.helper_mut() {
            h.pending.clone_from(&pending);
        }
        let prompt = if pending.is_empty() {
            PROMPT
        } else {
            CONTINUATION
        };
        match rl.readline(prompt) {
            Ok(line) => {
                if input_incomplete(&pending, &line) {
                    pending = join(&pending, &line);
                    if lacks_only_a_semicolon(&pending) {
                        eprintln!("{SEMICOLON_HINT}");
                    }
                    continue;
                }
                let input = join(&pending, &line);
                pending.clear();
                if input.trim().is_empty() {
                    continue;
                }
                let _ = rl.add_history_entry(input.as_str());
                if let Some(path) = &history {
                    // Saved after every input, so a crash or a kill loses nothing.
                    let _ = rl.append_history(path);
                }
                let flow = repl.handle(&input);
                let _ = std::io::stdout().flush();
                if flow == Flow::Quit {
                    break;
                }
                if let Some(h) = rl.helper_mut() {
                    h.set_session_names(&repl.interp.session().visible_names());
                }
            }
            // Ctrl-C drops what was typed, including earlier lines of an unfinished input.
            Err(ReadlineError::Interrupted) => pending.clear(),
            Err(ReadlineError::Eof) => break,
            Err(e) => {
                eprintln!("dq: cannot read the input: {e}");
                return ExitCode::from(2);
            }
        }
    }
    ExitCode::SUCCESS
}

/// Said when an input would be whole with a `;` at its end, so the `...> ` that follows is
/// not a mystery.
const SEMICOLON_HINT: &str =
    "hint: a statement ends with `;`: type it to run the input (or go on with the next line)";

/// Whether the input parses as a whole program once a `;` is added at its end.
fn lacks_only_a_semicolon(input: &str) -> bool {
    let with = format!("{input};");
    !input.trim_end().ends_with(';') && syntax::parse_program(&with, 0).1.is_empty()
}

/// Where the history lives: `$DQ_HISTORY` if set (empty: keep none), else
/// `DATA_DIR/dq/history`.
fn history_path(env: Option<OsString>, data_dir: Option<PathBuf>) -> Option<PathBuf> {
    match env {
        Some(p) if p.is_empty() => None,
        Some(p) => Some(PathBuf::from(p)),
        None => data_dir.map(|d| d.join("dq").join("history")),
    }
}

/// Colour diagnostics when they go to a terminal and `NO_COLOR` is not set.
fn use_color() -> bool {
    std::io::stderr().is_terminal()
        && std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
        && std::env::var_os("TERM").is_none_or(|t| t != "dumb")
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Flow {
    Continue,
    Quit,
}

struct Repl {
    interp: Interpreter,
    color: bool,
}

/// How a (complete) input is to be run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// An expression whose value is echoed.
    Echo,
    /// An expression evaluated for its effect (an assignment).
    Quiet,
    /// Declarations and statements.
    Program,
}

fn kind_of(input: &str) -> Kind {
    match syntax::parse_expression(input, 0) {
        Ok(e) if matches!(e.kind, ExprKind::Assign { .. }) => Kind::Quiet,
        Ok(_) => Kind::Echo,
        Err(_) => Kind::Program,
    }
}

/// Runs one complete input of the REPL that is not a `:command`, as the REPL does: an
/// expression is evaluated and its value given back to be echoed (unless it is `void` or the
/// expression an assignment); anything else runs as a program in the same session.
pub fn evaluate(interp: &mut Interpreter, input: &str) -> Result<Option<Value>, Diagnostics> {
    let kind = kind_of(input);
    if kind == Kind::Program {
        return interp.run("<input>", input).map(|()| None);
    }
    match interp.eval(input) {
        Ok(v) => {
            let echo = (kind == Kind::Echo && !matches!(v, Value::Void)).then_some(v);
            // `digits(n)` rounds the echo as it rounds `write`.
            Ok(match interp.machine().host.write_digits {
                Some(d) => echo.map(|v| v.rounded(d)),
                None => echo,
            })
        }
        // `{ … }` reads as an array literal and as a block: if it is no array, it is a
        // block (nothing ran, as checking failed).
        Err(d)
            if input.trim_start().starts_with('{')
                && d.items.iter().all(|i| i.phase != Phase::Runtime) =>
        {
            interp.release(d);
            interp.run("<input>", input).map(|()| None)
        }
        Err(d) => Err(d),
    }
}

impl Repl {
    fn handle(&mut self, input: &str) -> Flow {
        match command::parse(input) {
            Some(Ok(cmd)) => self.command(cmd),
            Some(Err(e)) => {
                eprintln!("{e}");
                Flow::Continue
            }
            None => {
                self.evaluate(input);
                Flow::Continue
            }
        }
    }

    /// Shows diagnostics; then their sources are no longer needed.
    fn report(&mut self, d: Diagnostics) {
        let text = self.interp.render(&d, self.color);
        eprint!("{text}");
        if !text.ends_with('\n') {
            eprintln!();
        }
        self.interp.release(d);
    }

    /// Runs `work` on the interpreter with a status line on the terminal should it take more
    /// than a second; the line is gone before the answer is printed.
    fn working<T>(&mut self, work: impl FnOnce(&mut Interpreter) -> T) -> T {
        let _status = StatusLine::start(&self.interp.progress(), "the input");
        work(&mut self.interp)
    }

    fn evaluate(&mut self, input: &str) {
        match self.working(|i| evaluate(i, input)) {
            Ok(Some(v)) => println!("{v}"),
            Ok(None) => {}
            Err(d) => self.report(d),
        }
    }

    fn command(&mut self, cmd: Command) -> Flow {
        match cmd {
            Command::Help(None) => print!("{}", help::overview()),
            Command::Help(Some(name)) => print!("{}", help::about(&self.interp, &name)),
            Command::Type(expr) => match self.interp.type_of(&expr) {
                Ok(t) => println!("{t}"),
                Err(d) => {
                    // A name with several overloads has no one type: list them all.
                    let overloads = self.interp.session().signatures(expr.trim());
                    if overloads.len() > 1 {
                        self.interp.release(d);
                        for sig in overloads {
                            println!("{sig}");
                        }
                    } else {
                        self.report(d);
                    }
                }
            },
            Command::Vars => print!("{}", help::vars(&self.interp)),
            Command::Save(file) => self.save(&file),
            Command::Clear => {
                self.interp.picture_mut().clear();
                println!("the picture is cleared");
            }
            Command::Load(file) => {
                if let Err(d) = self.working(|i| i.run_path(Path::new(&file))) {
                    self.report(d);
                }
            }
            Command::Quit => return Flow::Quit,
        }
        Flow::Continue
    }

    fn save(&mut self, file: &str) {
        let path = save_path(file);
        if self.interp.picture().is_empty() {
            return eprintln!("nothing to save: the picture is empty (draw something first)");
        }
        match self.working(|i| {
            // `:save` is an input of its own, with the limits of one.
            i.start_limits();
            i.write_picture(&path)
        }) {
            Ok(()) => println!("wrote {}", path.display()),
            Err(e) => eprintln!("{}", e.message),
        }
    }
}

/// The file `:save` writes: `.png` is added when there is no extension (`.png`, `.svg`, `.pdf`
/// choose the format; the picture refuses any other).
fn save_path(file: &str) -> PathBuf {
    let path = PathBuf::from(file);
    if path.extension().is_none() {
        path.with_extension("png")
    } else {
        path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn digits_rounds_the_echo_as_it_rounds_write() {
        let mut interp = Interpreter::new();
        let echo = |i: &mut Interpreter, s: &str| evaluate(i, s).unwrap().map(|v| v.to_string());
        assert_eq!(
            echo(&mut interp, "pi").as_deref(),
            Some("3.141592653589793")
        );
        assert_eq!(echo(&mut interp, "digits(2)"), None);
        assert_eq!(
            echo(&mut interp, "(pi, -1e-17)").as_deref(),
            Some("(3.14,0)")
        );
        evaluate(&mut interp, "digits();").unwrap();
        assert_eq!(
            echo(&mut interp, "pi").as_deref(),
            Some("3.141592653589793")
        );
    }

    #[test]
    fn the_history_lives_where_the_environment_says() {
        let data = Some(PathBuf::from("/data"));
        assert_eq!(
            history_path(None, data.clone()),
            Some(PathBuf::from("/data/dq/history"))
        );
        assert_eq!(
            history_path(Some("/tmp/h".into()), data.clone()),
            Some(PathBuf::from("/tmp/h"))
        );
        assert_eq!(history_path(Some("".into()), data), None);
        assert_eq!(history_path(None, None), None);
    }

    #[test]
    fn expressions_echo_and_statements_run() {
        assert_eq!(kind_of("dual(1,2)*dual(3,4)"), Kind::Echo);
        assert_eq!(kind_of("1+2;"), Kind::Echo);
        assert_eq!(kind_of("write(1)"), Kind::Echo);
        assert_eq!(kind_of("x = 3"), Kind::Quiet);
        assert_eq!(kind_of("real x = 1;"), Kind::Program);
        assert_eq!(kind_of("real f(real x) { return x; }"), Kind::Program);
        assert_eq!(
            kind_of("for (int i = 0; i < 2; ++i) write(i);"),
            Kind::Program
        );
        assert_eq!(kind_of("write(1); write(2);"), Kind::Program);
    }

    #[test]
    fn save_adds_png_to_a_bare_name() {
        assert_eq!(save_path("a.png"), PathBuf::from("a.png"));
        assert_eq!(save_path("a.svg"), PathBuf::from("a.svg"));
        assert_eq!(save_path("pic"), PathBuf::from("pic.png"));
        let refused = crate::render::Picture::new().write_file(Path::new("a.jpg"));
        assert!(refused.unwrap_err().message.contains(".png, .svg and .pdf"));
    }

    #[test]
    fn a_session_keeps_its_state_through_errors() {
        let mut repl = Repl {
            interp: Interpreter::new(),
            color: false,
        };
        repl.interp.session_mut().allow_redeclare = true;
        repl.interp.capture_output();
        repl.evaluate("real k = 2;");
        repl.evaluate("real k = k +;");
        repl.evaluate("undefined_thing(1);");
        repl.evaluate("write(k)");
        assert_eq!(repl.interp.take_output(), "2\n");
        repl.evaluate("int k = 5;");
        repl.evaluate("k = k + 1");
        repl.evaluate("{ write(k); }");
        assert_eq!(repl.interp.take_output(), "6\n");
        assert_eq!(repl.handle(":q"), Flow::Quit);
        assert_eq!(repl.handle(":vars"), Flow::Continue);
    }
}
