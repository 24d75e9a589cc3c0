//! Writing to standard output. A closed pipe (`dq … | head -1`) is no error of the script's:
//! the write fails, the run stops, and the `dq` command ends quietly. Any other failure (a
//! full disk) is an I/O error. Standard output is one per process, and so is what became
//! of it.

use std::io::Write;
use std::sync::atomic::{AtomicU8, Ordering};

const OPEN: u8 = 0;
const CLOSED: u8 = 1;
const FAILED: u8 = 2;

static STATE: AtomicU8 = AtomicU8::new(OPEN);

/// What became of standard output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Open,
    /// The reader went away (a broken pipe).
    Closed,
    /// A write failed otherwise (no space left, an I/O error).
    Failed,
}

pub fn state() -> State {
    match STATE.load(Ordering::Relaxed) {
        OPEN => State::Open,
        CLOSED => State::Closed,
        _ => State::Failed,
    }
}

/// Writes `text` to standard output; the error is the message of the run's error.
pub fn write(text: &str) -> Result<(), String> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes()).map_err(failure)
}

/// Flushes what is buffered (at the end of a run).
pub fn flush() -> Result<(), String> {
    std::io::stdout().lock().flush().map_err(failure)
}

fn failure(e: std::io::Error) -> String {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        STATE.store(CLOSED, Ordering::Relaxed);
        "standard output is closed".into()
    } else {
        STATE.store(FAILED, Ordering::Relaxed);
        format!("cannot write to standard output: {e}")
    }
}
