//! The budget of a run: its bounds ([`Limits`]) and how the evaluator keeps to them, steps
//! charged by cost, the guard (interrupt, deadline, memory) asked every [`CHECK_EVERY`] steps,
//! and the bytes `write` printed.

use super::{Machine, RtError};
use crate::guard::{Guard, InterruptHandle};
pub use crate::runtime::{Limits, DEFAULT_MAX_MEMORY};

/// How often (in steps) the evaluator asks its [`Guard`].
pub(super) const CHECK_EVERY: u64 = 1024;

/// What a run may still spend, and what it has.
pub struct Budget {
    pub(super) steps: u64,
    /// The step count at which the guard is asked next (see [`Machine::charge`]).
    pub(super) next_check: u64,
    /// The bounds of the current run: interrupt, deadline, memory (see [`Guard`]).
    pub(super) guard: Guard,
    pub limits: Limits,
    /// Bytes printed by `write` in this run (against [`Limits::max_output`]).
    pub(super) written: usize,
}

impl Default for Budget {
    fn default() -> Self {
        Budget {
            steps: 0,
            next_check: CHECK_EVERY,
            guard: Guard::default(),
            limits: Limits::default(),
            written: 0,
        }
    }
}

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
        self.budget.steps = self.budget.steps.saturating_add(cost);
        if self.budget.steps >= self.budget.next_check {
            self.checkpoint()?;
        }
        Ok(())
    }

    /// Starts counting a run's steps from nothing.
    pub(super) fn restart_clock(&mut self) {
        self.budget.steps = 0;
        self.budget.next_check = self.check_after(0);
    }

    /// Where [`Machine::charge`] next leaves its fast path: the next guard check, or the first
    /// step past the step limit if that comes first.
    fn check_after(&self, steps: u64) -> u64 {
        let next = steps.saturating_add(CHECK_EVERY);
        match self.budget.limits.max_steps {
            Some(max) => next.min(max.saturating_add(1)),
            None => next,
        }
    }

    #[cold]
    #[inline(never)]
    pub(super) fn checkpoint(&mut self) -> Result<(), RtError> {
        if let Some(max) = self.budget.limits.max_steps {
            if self.budget.steps > max {
                return Err(RtError::new(format!(
                    "step limit reached: more than {max} steps"
                )));
            }
        }
        self.budget.next_check = self.check_after(self.budget.steps);
        self.host.progress.set_steps(self.budget.steps);
        self.budget
            .guard
            .check()
            .map_err(|stop| RtError::new(stop.to_string()))
    }

    /// Starts the bounds of a run (its clock and memory count) now; the interpreter calls it
    /// before checking, so that the limits cover checking, running and writing the picture.
    /// A pending interrupt from between runs is not this run's.
    pub fn start_guard(&mut self) -> &Guard {
        self.budget.guard.interrupt_handle().take();
        self.budget.guard = Guard::start(
            self.budget.guard.interrupt_handle().clone(),
            self.budget.limits.timeout,
            self.budget.limits.max_memory,
        );
        &self.budget.guard
    }

    /// The bounds of the current run, for built-ins and stages that work long.
    pub fn guard(&self) -> &Guard {
        &self.budget.guard
    }

    /// Whether `bytes` more may be allocated for the script (a string, an array, points):
    /// asked before an allocation whose size the script chose.
    pub fn reserve(&self, bytes: usize) -> Result<(), RtError> {
        self.budget
            .guard
            .reserve(bytes)
            .map_err(|stop| RtError::new(stop.to_string()))
    }

    /// A handle that stops the run from another thread.
    pub fn interrupt_handle(&self) -> InterruptHandle {
        self.budget.guard.interrupt_handle().clone()
    }
}
