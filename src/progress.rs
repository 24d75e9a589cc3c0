//! How far a run has got, readable from another thread. The evaluator counts its steps here
//! and the renderer its primitives; [`StatusLine`] shows them on the terminal when a script
//! (or a REPL input) takes more than a second. Recording costs a relaxed atomic store
//! every 1024 steps and every 4096 primitives.

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicU8, Ordering::Relaxed};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// What the interpreter is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Nothing (between runs).
    Idle,
    /// Running the script.
    Running,
    /// Projecting and sorting the picture's primitives.
    Preparing,
    /// Painting primitives (see [`Progress::drawn`]).
    Drawing,
    /// Compressing and writing the file.
    Writing,
}

impl Stage {
    fn from_u8(n: u8) -> Stage {
        match n {
            1 => Stage::Running,
            2 => Stage::Preparing,
            3 => Stage::Drawing,
            4 => Stage::Writing,
            _ => Stage::Idle,
        }
    }
}

/// A shared view of a run's progress; clones observe the same run.
#[derive(Clone, Default)]
pub struct Progress(Arc<State>);

impl std::fmt::Debug for Progress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Progress")
            .field("stage", &self.stage())
            .field("steps", &self.steps())
            .field("drawn", &self.drawn())
            .finish()
    }
}

#[derive(Default)]
struct State {
    stage: AtomicU8,
    steps: AtomicU64,
    drawn: AtomicU64,
    to_draw: AtomicU64,
    /// Whether a status line is on the terminal now; only [`Progress::show`] sets it.
    shown: Mutex<bool>,
    /// Standard output goes elsewhere than the terminal, so `write` need not clear the line.
    output_elsewhere: AtomicBool,
    /// The script's output so far ends within a line, which a status line would erase.
    output_mid_line: AtomicBool,
}

impl Progress {
    pub fn stage(&self) -> Stage {
        Stage::from_u8(self.0.stage.load(Relaxed))
    }

    /// Steps (loop iterations and calls) of the current run so far, to the last 1024.
    pub fn steps(&self) -> u64 {
        self.0.steps.load(Relaxed)
    }

    /// Primitives painted so far, of how many.
    pub fn drawn(&self) -> (u64, u64) {
        (self.0.drawn.load(Relaxed), self.0.to_draw.load(Relaxed))
    }

    pub(crate) fn set_stage(&self, stage: Stage) {
        self.0.stage.store(stage as u8, Relaxed);
    }

    pub(crate) fn set_steps(&self, steps: u64) {
        self.0.steps.store(steps, Relaxed);
    }

    pub(crate) fn start_drawing(&self, total: usize) {
        self.0.drawn.store(0, Relaxed);
        self.0.to_draw.store(total as u64, Relaxed);
        self.set_stage(Stage::Drawing);
    }

    pub(crate) fn set_drawn(&self, done: usize) {
        self.0.drawn.store(done as u64, Relaxed);
    }

    /// Puts `text` on standard error as a status line, replacing the last one (unless the
    /// script's output has left the cursor within a line).
    pub fn show(&self, text: &str) {
        let Ok(mut shown) = self.0.shown.lock() else {
            return;
        };
        if self.0.output_mid_line.load(Relaxed) {
            return;
        }
        let mut err = std::io::stderr().lock();
        // Carriage return and erase-line: the line is redrawn in place.
        let _ = write!(err, "\r\x1b[2K{text}");
        let _ = err.flush();
        *shown = true;
    }

    /// Tells whether standard output goes to the terminal that shows the status line.
    pub fn set_output_to_terminal(&self, yes: bool) {
        self.0.output_elsewhere.store(!yes, Relaxed);
    }

    /// Erases the status line before the script writes `text` to the same terminal.
    pub(crate) fn before_output(&self, text: &str) {
        if !self.0.output_elsewhere.load(Relaxed) {
            self.clear();
            if let Some(last) = text.chars().last() {
                self.0.output_mid_line.store(last != '\n', Relaxed);
            }
        }
    }

    /// Erases the status line, if one is shown (before other output, and at the end).
    pub fn clear(&self) {
        let Ok(mut shown) = self.0.shown.lock() else {
            return;
        };
        if *shown {
            let mut err = std::io::stderr().lock();
            let _ = write!(err, "\r\x1b[2K");
            let _ = err.flush();
            *shown = false;
        }
    }
}

/// A status line on a terminal's standard error for long work: after a second, what the
/// run is doing (steps so far, or primitives painted), redrawn four times a second and erased
/// when the line is dropped, before any report. Nothing when standard error is not a terminal.
pub struct StatusLine {
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl StatusLine {
    const DELAY: Duration = Duration::from_secs(1);
    const PERIOD: Duration = Duration::from_millis(250);

    /// Starts the line for work on `progress`; `what` names it ("helicoid.dq").
    pub fn start(progress: &Progress, what: &str) -> StatusLine {
        let stop = Arc::new(AtomicBool::new(false));
        if !std::io::stderr().is_terminal() {
            return StatusLine { stop, thread: None };
        }
        let progress = progress.clone();
        progress.set_output_to_terminal(std::io::stdout().is_terminal());
        let what = what.to_string();
        let stopped = stop.clone();
        let thread = std::thread::Builder::new()
            .name("status line".into())
            .spawn(move || {
                let start = Instant::now();
                loop {
                    std::thread::park_timeout(Self::PERIOD);
                    if stopped.load(Relaxed) {
                        break;
                    }
                    let t = start.elapsed();
                    if t >= Self::DELAY {
                        match status_text(&progress, &what, t.as_secs_f64()) {
                            Some(text) => progress.show(&text),
                            None => progress.clear(),
                        }
                    }
                }
                progress.clear();
            })
            .ok();
        StatusLine { stop, thread }
    }
}

impl Drop for StatusLine {
    fn drop(&mut self) {
        self.stop.store(true, Relaxed);
        if let Some(t) = self.thread.take() {
            t.thread().unpark();
            let _ = t.join();
        }
    }
}

/// A status line for the stage, or `None` when there is nothing to say (idle).
pub fn status_text(progress: &Progress, what: &str, seconds: f64) -> Option<String> {
    let text = match progress.stage() {
        Stage::Idle => return None,
        Stage::Running => format!(
            "running {what}: {seconds:.0} s, {} steps (Ctrl-C stops it)",
            grouped(progress.steps())
        ),
        Stage::Preparing => "drawing: projecting and depth-sorting the picture".to_string(),
        Stage::Drawing => {
            let (done, total) = progress.drawn();
            let pct = if total == 0 {
                0.0
            } else {
                100.0 * done as f64 / total as f64
            };
            format!(
                "drawing: {} of {} primitives ({pct:.0}%)",
                grouped(done),
                grouped(total)
            )
        }
        Stage::Writing => "drawing: compressing and writing the file".to_string(),
    };
    Some(text)
}

/// 1234567 → "1,234,567".
fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_grouped_in_thousands() {
        assert_eq!(grouped(0), "0");
        assert_eq!(grouped(999), "999");
        assert_eq!(grouped(1000), "1,000");
        assert_eq!(grouped(1234567), "1,234,567");
        assert_eq!(grouped(u64::MAX), "18,446,744,073,709,551,615");
    }

    #[test]
    fn the_status_follows_the_stage() {
        let p = Progress::default();
        assert_eq!(status_text(&p, "a.dq", 1.0), None);
        p.set_stage(Stage::Running);
        p.set_steps(12_345_678);
        assert_eq!(
            status_text(&p, "a.dq", 3.4).as_deref(),
            Some("running a.dq: 3 s, 12,345,678 steps (Ctrl-C stops it)")
        );
        p.start_drawing(600_000);
        p.set_drawn(150_000);
        assert_eq!(
            status_text(&p, "a.dq", 9.0).as_deref(),
            Some("drawing: 150,000 of 600,000 primitives (25%)")
        );
    }
}
