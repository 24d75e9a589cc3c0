//! `dq fmt FILE…` (rewrite in place), `dq fmt --check FILE…` (name the files that would
//! change, exit 1) and `dq fmt -` (standard input to standard output).

use super::{format_source, write, FmtError};
use crate::diagnostic::SourceMap;
use crate::files::{read_bounded, SessionFiles};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Runs the command; gives the exit status: 0 all formatted (or, with `check`, nothing to
/// change), 1 a file that does not parse or (with `check`) would change, 2 an I/O error.
pub fn run(files: &[PathBuf], check: bool, max_source: usize, color: bool) -> u8 {
    let mut status = 0;
    for path in files {
        let code = if path == Path::new("-") {
            one_stdin(check, max_source, color)
        } else {
            one_file(path, check, max_source, color)
        };
        status = status.max(code);
    }
    status
}

/// Formats `text` named `name`: `Ok(formatted)`, or the status after reporting why not.
fn formatted(name: &str, text: &str, color: bool) -> Result<String, u8> {
    let mut map = SourceMap::default();
    let id = map.add(name, text);
    match format_source(text, id) {
        Ok(t) => Ok(t),
        Err(FmtError::Syntax(diags)) => {
            eprint!("{}", map.render(&diags, color));
            eprintln!("dq fmt: {name} not formatted: it does not parse");
            Err(1)
        }
        Err(FmtError::Changed(why)) => {
            eprintln!("dq fmt: {name} not formatted: {why} (a bug in dq fmt; please report it)");
            Err(1)
        }
    }
}

fn one_file(path: &Path, check: bool, max_source: usize, color: bool) -> u8 {
    let name = path.display().to_string();
    let files = SessionFiles::default();
    files.set_max_source(max_source);
    let text = match files.read_source(path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("dq fmt: cannot read {name}: {e}");
            return 2;
        }
    };
    let new = match formatted(&name, &text, color) {
        Ok(t) => t,
        Err(code) => return code,
    };
    if new == text {
        return 0;
    }
    if check {
        println!("{name}");
        return 1;
    }
    match write::replace(path, &new) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("dq fmt: cannot write {name}: {e}");
            2
        }
    }
}

fn one_stdin(check: bool, max_source: usize, color: bool) -> u8 {
    let text = match read_bounded(std::io::stdin().lock(), max_source) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("dq fmt: cannot read standard input: {e}");
            return 2;
        }
    };
    let new = match formatted("<stdin>", &text, color) {
        Ok(t) => t,
        Err(code) => return code,
    };
    if check {
        if new == text {
            return 0;
        }
        println!("<stdin>");
        return 1;
    }
    let mut out = std::io::stdout().lock();
    match out.write_all(new.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("dq fmt: cannot write standard output: {e}");
            2
        }
    }
}
