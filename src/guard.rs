//! What ends long work early: a Ctrl-C or a host's stop button, the run's deadline, and its
//! memory budget. One [`Guard`] is made when a run starts (before checking) and handed to
//! every stage that can take long — the checker, the evaluator, built-ins of unbounded cost,
//! the renderer and the encoder — so that `--timeout` and `--max-memory` bound the whole run.
//!
//! Asking costs a relaxed atomic load, a clock read and a thread-local read; callers ask
//! every so much work (see [`Guard::check`]), not at every step.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Asks a running interpreter to stop, from any thread: a Ctrl-C handler, a host's "stop"
/// button. The run ends with the runtime error `interrupted` at its next check, which comes
/// after a bounded amount of work (a long built-in call checks as it goes).
///
/// ```
/// let mut dq = dq::Interpreter::new();
/// let stop = dq.interrupt_handle();
/// std::thread::spawn(move || {
///     std::thread::sleep(std::time::Duration::from_millis(50));
///     stop.interrupt();
/// });
/// let err = dq.run("spin.dq", "while (true) {}").unwrap_err();
/// assert!(err.to_string().contains("interrupted"));
/// ```
#[derive(Clone, Debug, Default)]
pub struct InterruptHandle(Arc<AtomicBool>);

impl InterruptHandle {
    pub fn interrupt(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether an interrupt is waiting for the interpreter to reach a check.
    pub fn is_pending(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// Takes a pending interrupt (true) or finds none (false).
    pub(crate) fn take(&self) -> bool {
        self.0.swap(false, Ordering::Relaxed)
    }
}

/// Why long work stopped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Stop {
    Interrupted,
    /// The run took longer than this.
    TimeLimit(Duration),
    /// The run would hold more than this many bytes.
    MemoryLimit(usize),
}

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stop::Interrupted => write!(f, "interrupted"),
            Stop::TimeLimit(t) => write!(f, "time limit reached: the run took more than {t:?}"),
            Stop::MemoryLimit(n) => write!(
                f,
                "memory limit reached: the run would hold more than {} (raise it with --max-memory)",
                human_bytes(*n)
            ),
        }
    }
}

impl std::error::Error for Stop {}

/// `1.5 GiB`, `64 MiB`, `512 bytes`.
pub fn human_bytes(n: usize) -> String {
    const UNITS: [(&str, usize); 3] = [("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)];
    for (name, size) in UNITS {
        if n >= size {
            let x = n as f64 / size as f64;
            return if x.fract() == 0.0 {
                format!("{x} {name}")
            } else {
                format!("{x:.1} {name}")
            };
        }
    }
    format!("{n} bytes")
}

/// The bounds of one run, in force from its start: see the module's doc.
#[derive(Clone, Debug, Default)]
pub struct Guard {
    interrupt: InterruptHandle,
    deadline: Option<Instant>,
    timeout: Duration,
    /// The most bytes the run may hold beyond what the thread held when it started.
    max_memory: Option<usize>,
    /// What the thread held at the start ([`crate::metered::held`]), if that can be measured.
    memory_base: Option<isize>,
}

impl Guard {
    /// Starts the clock and the memory count of a run now. A timeout too long to be
    /// represented as an instant (`Duration::MAX`) means no deadline.
    pub fn start(
        interrupt: InterruptHandle,
        timeout: Option<Duration>,
        max_memory: Option<usize>,
    ) -> Guard {
        let deadline = timeout.and_then(|t| Instant::now().checked_add(t));
        Guard {
            interrupt,
            deadline,
            timeout: timeout.unwrap_or_default(),
            max_memory,
            memory_base: max_memory.and(crate::metered::held()),
        }
    }

    /// A guard that never stops anything but an interrupt.
    pub fn unbounded(interrupt: InterruptHandle) -> Guard {
        Guard {
            interrupt,
            ..Guard::default()
        }
    }

    pub fn interrupt_handle(&self) -> &InterruptHandle {
        &self.interrupt
    }

    /// Whether the work may go on: no interrupt waits, the deadline has not passed, and the
    /// run holds no more memory than its budget. Takes a waiting interrupt.
    pub fn check(&self) -> Result<(), Stop> {
        if self.interrupt.take() {
            return Err(Stop::Interrupted);
        }
        if let Some(deadline) = self.deadline {
            if Instant::now() > deadline {
                return Err(Stop::TimeLimit(self.timeout));
            }
        }
        self.reserve(0)
    }

    /// Whether `bytes` more may be allocated within the memory budget; asked before an
    /// allocation whose size the script chose (a string, an array, a picture's points).
    pub fn reserve(&self, bytes: usize) -> Result<(), Stop> {
        let Some(max) = self.max_memory else {
            return Ok(());
        };
        let held = match (self.memory_base, crate::metered::held()) {
            (Some(base), Some(now)) => now.saturating_sub(base).max(0) as usize,
            // Without the metered allocator only single allocations can be bounded.
            _ => 0,
        };
        if held.saturating_add(bytes) > max {
            return Err(Stop::MemoryLimit(max));
        }
        Ok(())
    }

    /// How many more bytes the run may allocate, if it has a memory budget.
    pub fn memory_room(&self) -> Option<usize> {
        let max = self.max_memory?;
        Some(max.saturating_sub(self.memory_used().unwrap_or(0)))
    }

    /// The bytes held beyond the run's start, when the metered allocator measures them.
    pub fn memory_used(&self) -> Option<usize> {
        let base = self.memory_base.or_else(crate::metered::held)?;
        Some(crate::metered::held()?.saturating_sub(base).max(0) as usize)
    }
}

/// When less than this much stack is left, deep recursion (the checker's, the evaluator's)
/// continues on a fresh segment…
pub const STACK_RED_ZONE: usize = 128 * 1024;
/// …of this size.
pub const STACK_GROWTH: usize = 4 * 1024 * 1024;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_interrupt_stops_once() {
        let g = Guard::unbounded(InterruptHandle::default());
        assert_eq!(g.check(), Ok(()));
        g.interrupt_handle().interrupt();
        assert_eq!(g.check(), Err(Stop::Interrupted));
        assert_eq!(g.check(), Ok(()));
    }

    #[test]
    fn a_passed_deadline_stops_and_a_huge_timeout_is_none() {
        let g = Guard::start(InterruptHandle::default(), Some(Duration::ZERO), None);
        std::thread::sleep(Duration::from_millis(2));
        assert!(matches!(g.check(), Err(Stop::TimeLimit(_))));
        let g = Guard::start(InterruptHandle::default(), Some(Duration::MAX), None);
        assert_eq!(g.check(), Ok(()));
    }

    #[test]
    fn a_single_allocation_over_the_budget_is_refused() {
        let g = Guard::start(InterruptHandle::default(), None, Some(1 << 20));
        assert_eq!(g.reserve(1 << 10), Ok(()));
        assert_eq!(g.reserve(2 << 20), Err(Stop::MemoryLimit(1 << 20)));
    }

    #[test]
    fn sizes_read_as_people_write_them() {
        assert_eq!(human_bytes(512), "512 bytes");
        assert_eq!(human_bytes(64 << 20), "64 MiB");
        assert_eq!(human_bytes(3 << 29), "1.5 GiB");
    }
}
