//! The bounds of a run ([`Limits`]) and how the evaluator keeps to them: steps charged by
//! cost, and the guard (interrupt, deadline, memory) asked every [`CHECK_EVERY`] steps.

use super::{Machine, RtError};
use crate::guard::{Guard, InterruptHandle};
pub use crate::runtime::{Limits, DEFAULT_MAX_MEMORY};

/// How often (in steps) the evaluator asks its [`Guard`].
pub(super) const CHECK_EVERY: u64 = 1024;

impl Machine {
    #[inline]
    pub(super) fn tick(&mut self) -> Result<(), RtError> {
        self.charge(1)
    }

    /// Counts `cost` steps of work (a loop iteration or a call is one; a built-in charges in
    /// proportion to what it does) against the step limit, and asks the guard (interrupt,
    /// deadline, memory) whenever another 1024 steps have passed. One comparison on the way:
    /// the step limit is nearer than the next check only near its end (see
    /// [`Machine::restart_clock`]).
    #[inline]
    pub fn charge(&mut self, cost: u64) -> Result<(), RtError> {
        self.steps = self.steps.saturating_add(cost);
        if self.steps >= self.next_check {
            self.checkpoint()?;
        }
        Ok(())
    }

    /// Starts counting a run's steps from nothing.
    pub(super) fn restart_clock(&mut self) {
        self.steps = 0;
        self.next_check = self.check_after(0);
    }

    /// Where [`Machine::charge`] next leaves its fast path: the next guard check, or the first
    /// step past the step limit if that comes first.
    fn check_after(&self, steps: u64) -> u64 {
        let next = steps.saturating_add(CHECK_EVERY);
        match self.limits.max_steps {
            Some(max) => next.min(max.saturating_add(1)),
            None => next,
        }
    }

    #[cold]
    #[inline(never)]
    pub(super) fn checkpoint(&mut self) -> Result<(), RtError> {
        if let Some(max) = self.limits.max_steps {
            if self.steps > max {
                return Err(RtError::new(format!(
                    "step limit reached: more than {max} steps"
                )));
            }
        }
        self.next_check = self.check_after(self.steps);
        self.host.progress.set_steps(self.steps);
        self.guard
            .check()
            .map_err(|stop| RtError::new(stop.to_string()))
    }

    /// Starts the bounds of a run (its clock and memory count) now; the interpreter calls it
    /// before checking, so that the limits cover checking, running and writing the picture.
    /// A pending interrupt from between runs is not this run's.
    pub fn start_guard(&mut self) -> &Guard {
        self.guard.interrupt_handle().take();
        self.guard = Guard::start(
            self.guard.interrupt_handle().clone(),
            self.limits.timeout,
            self.limits.max_memory,
        );
        &self.guard
    }

    /// The bounds of the current run, for built-ins and stages that work long.
    pub fn guard(&self) -> &Guard {
        &self.guard
    }

    /// Whether `bytes` more may be allocated for the script (a string, an array, points):
    /// asked before an allocation whose size the script chose.
    pub fn reserve(&self, bytes: usize) -> Result<(), RtError> {
        self.guard
            .reserve(bytes)
            .map_err(|stop| RtError::new(stop.to_string()))
    }

    /// A handle that stops the run from another thread.
    pub fn interrupt_handle(&self) -> InterruptHandle {
        self.guard.interrupt_handle().clone()
    }
}
