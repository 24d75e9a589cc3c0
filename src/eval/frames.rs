//! The call frames: the value stack, where the current call's frame starts on it, the cells
//! the running closure captured, the call depth, and the native stack's floor and the segments
//! deep evaluation added (see `Machine::grow`).

use super::stack::Stack;
use super::Cell;
use std::rc::Rc;

pub(super) struct Frames {
    pub(super) stack: Stack,
    /// Where the current call's frame starts on the stack.
    pub(super) base: usize,
    pub(super) captures: Rc<[Cell]>,
    pub(super) depth: usize,
    /// The stack address below which evaluation moves to a fresh stack segment. Comparing
    /// against it costs a few instructions, where asking `stacker` on every node would cost
    /// a call; it is recomputed at each entry point and on each new segment.
    pub(super) stack_floor: usize,
    /// Bytes of the stack segments that deep evaluation has added (see `Machine::grow`).
    pub(super) stack_segments: usize,
}

impl Default for Frames {
    fn default() -> Self {
        Frames {
            stack: Stack::new(),
            base: 0,
            captures: Rc::from(Vec::new()),
            depth: 0,
            stack_floor: usize::MAX,
            stack_segments: 0,
        }
    }
}
