//! The bounds of a run, which the evaluator keeps to and built-ins read.

use std::time::Duration;

/// The default memory budget of a run: with the interpreter's own needs it keeps a run
/// under 1 GiB.
pub const DEFAULT_MAX_MEMORY: usize = 512 << 20;

/// Bounds that end a runaway script with a clear error.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Loop iterations plus calls, and built-ins' work in proportion to its cost.
    pub max_steps: Option<u64>,
    /// The most bytes a run may hold (see [`crate::metered`]): `None` for no bound.
    pub max_memory: Option<usize>,
    pub max_call_depth: usize,
    pub max_array_len: usize,
    /// Bytes that `write` may print.
    pub max_output: usize,
    pub timeout: Option<Duration>,
    /// Pictures `shipout` may write in one run.
    pub max_files: usize,
    /// Bytes of one script or import (which must be a regular file).
    pub max_source: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_steps: None,
            max_memory: Some(DEFAULT_MAX_MEMORY),
            max_call_depth: 10_000,
            max_array_len: 100_000_000,
            max_output: usize::MAX,
            timeout: None,
            max_files: crate::files::DEFAULT_MAX_FILES,
            max_source: crate::files::DEFAULT_MAX_SOURCE,
        }
    }
}
