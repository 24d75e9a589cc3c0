//! What operations cost: the work they do, charged to the step clock, and the memory they are
//! about to allocate, reserved from the run's budget before it is allocated.
//!
//! A step is about the cost of one loop iteration of a small body. Operations whose cost grows
//! with their operands (joining strings, whole-array arithmetic, matrix products, path joins,
//! built-ins over arrays) charge in proportion, so that `--max-steps` and the guard's checks
//! (interrupt, deadline, memory) come after a bounded amount of work, whatever one step costs.

use super::{ops, Machine, RtError};
use crate::check::ir::{BinOp, UnOp};
use crate::value::Value;
use std::mem::size_of;

/// Array elements made, copied or visited per step.
pub const ELEMENTS_PER_STEP: u64 = 16;
/// Bytes of text made or copied per step.
pub const BYTES_PER_STEP: u64 = 256;
/// Multiply-adds of a matrix product per step.
pub const FLOPS_PER_STEP: u64 = 64;

/// Steps for work over `n` array elements (at least one, so that no call is free).
pub fn elements(n: usize) -> u64 {
    1 + n as u64 / ELEMENTS_PER_STEP
}

/// Steps for work over `n` bytes of text.
pub fn bytes(n: usize) -> u64 {
    1 + n as u64 / BYTES_PER_STEP
}

/// The bytes an array of `n` elements holds.
pub fn array_bytes(n: usize) -> usize {
    n.saturating_mul(size_of::<Value>())
}

/// The steps of walking a value once: its elements, nodes or bytes (see [`weight`]).
pub fn work(v: &Value) -> u64 {
    match v {
        Value::Str(s) => bytes(s.len()),
        Value::Array(_) | Value::Path(_) | Value::Path3(_) => elements(weight(v)),
        Value::Cell(c) => work(&c.borrow()),
        _ => 0,
    }
}

/// How many elements (or nodes, or bytes) a value carries, for the cost of an operation that
/// walks it. Nested arrays are counted one level down, which is what the operations that
/// receive them walk at once.
pub fn weight(v: &Value) -> usize {
    match v {
        Value::Str(s) => s.len(),
        Value::Array(a) => {
            let items = a.borrow();
            items.len()
                + items
                    .iter()
                    .map(|x| match x {
                        Value::Array(b) => b.borrow().len(),
                        _ => 0,
                    })
                    .sum::<usize>()
        }
        Value::Path(p) => p.nodes.len(),
        Value::Path3(p) => p.nodes.len(),
        Value::Cell(c) => weight(&c.borrow()),
        _ => 0,
    }
}

/// Every element of a nested array, at all depths: what `-a` copies.
fn elements_deep(v: &Value) -> usize {
    match v {
        Value::Array(a) => {
            let items = a.borrow();
            items
                .iter()
                .fold(items.len(), |n, x| n.saturating_add(elements_deep(x)))
        }
        _ => 0,
    }
}

fn array_len(v: &Value) -> usize {
    match v {
        Value::Array(a) => a.borrow().len(),
        _ => 0,
    }
}

fn first_row_len(v: &Value) -> usize {
    match v {
        Value::Array(a) => a.borrow().first().map_or(0, array_len),
        _ => 0,
    }
}

impl Machine {
    /// Before a built-in makes or walks `n` bytes of text: the memory reserved, the work
    /// charged.
    pub fn check_text_len(&mut self, n: usize) -> Result<(), RtError> {
        self.reserve(n)?;
        self.charge(bytes(n))
    }

    /// Whether an array of `n` elements may be made: within the length limit and the memory
    /// budget; the work of filling it is charged.
    pub fn check_array_len(&mut self, n: usize) -> Result<(), RtError> {
        if n > self.limits.max_array_len {
            return Err(RtError::new(format!(
                "array of {n} elements exceeds the limit of {}",
                self.limits.max_array_len
            )));
        }
        self.reserve(array_bytes(n))?;
        self.charge(elements(n))
    }

    /// Before `push` of one element onto an array of `len` elements and `capacity` room: the
    /// length limit, and the memory of the larger buffer when the push must grow it.
    pub(super) fn check_push(&mut self, len: usize, capacity: usize) -> Result<(), RtError> {
        if len >= self.limits.max_array_len {
            return Err(RtError::new(format!(
                "array of {} elements exceeds the limit of {}",
                len.saturating_add(1),
                self.limits.max_array_len
            )));
        }
        if len == capacity {
            // `Vec` doubles (to at least 4); the old buffer is held while the new one fills.
            self.reserve(array_bytes(capacity.saturating_mul(2).max(4)))?;
            self.charge(elements(len))?;
        }
        Ok(())
    }

    /// A binary operation on boxed values, with its cost charged and its result's memory
    /// reserved first; a matrix product also checks the guard as it goes.
    pub(super) fn binary_charged(
        &mut self,
        op: BinOp,
        a: Value,
        b: Value,
    ) -> Result<Value, RtError> {
        match op {
            // Comparing strings or arrays walks them.
            _ if op.is_comparison() => {
                let steps = work(&a).saturating_add(work(&b));
                if steps > 0 {
                    self.charge(steps)?;
                }
            }
            BinOp::Concat => {
                let n = weight(&a).saturating_add(weight(&b));
                // The text is built, then copied into its shared form.
                self.reserve(n.saturating_mul(2))?;
                self.charge(bytes(n))?;
            }
            BinOp::ElementWise { .. } => {
                let n = array_len(&a).max(array_len(&b));
                // Both operands are copied, and the result made.
                self.reserve(array_bytes(n).saturating_mul(3))?;
                self.charge(elements(n))?;
            }
            BinOp::Join { .. } => {
                // The left path is copied, then the right one appended.
                let n = weight(&a).saturating_add(weight(&b));
                self.reserve(n.saturating_mul(64))?;
                self.charge(elements(n))?;
            }
            BinOp::Transform3 => {
                // A path is mapped through its Bézier form (four points a segment), held three
                // times on the way (its cubics, the mapped ones, the new path); a surface point
                // by point, with its copy.
                let n = match &b {
                    Value::Surface(s) => s.points.len().saturating_mul(2),
                    v => weight(v).saturating_mul(12),
                };
                self.reserve(n.saturating_mul(std::mem::size_of::<crate::algebra::Vec3>()))?;
                self.charge(elements(n))?;
            }
            BinOp::MatVec => {
                let (rows, inner) = (array_len(&a), first_row_len(&a));
                self.reserve(array_bytes(rows))?;
                self.charge(1 + (rows as u64).saturating_mul(inner as u64) / FLOPS_PER_STEP)?;
            }
            BinOp::MatMul => {
                let (rows, inner, cols) = (array_len(&a), array_len(&b), first_row_len(&b));
                self.reserve(array_bytes(rows.saturating_mul(cols.saturating_add(1))))?;
                self.charge(elements(rows.saturating_mul(inner)))?;
                let row_cost = 1 + (inner as u64).saturating_mul(cols as u64) / FLOPS_PER_STEP;
                return ops::mat_mul(&a, &b, &mut || self.charge(row_cost));
            }
            _ => {}
        }
        ops::binary(op, a, b).map_err(RtError::new)
    }

    /// A unary operation on a boxed value: `-a` of an array makes a new array of the same
    /// shape, so its memory is reserved and its work charged first.
    pub(super) fn unary_charged(&mut self, op: UnOp, v: Value) -> Result<Value, RtError> {
        if let Value::Array(_) = v {
            let n = elements_deep(&v);
            self.reserve(array_bytes(n))?;
            self.charge(elements(n))?;
        }
        ops::unary(op, v).map_err(RtError::new)
    }

    /// Formats values as `write` prints them (separated by spaces), stopping with an error
    /// as soon as the text would pass what may still be printed (`for_output`) or the memory
    /// budget: the text of a huge array is never built whole.
    pub fn format_values(&mut self, values: &[Value], for_output: bool) -> Result<String, RtError> {
        let output_room = if for_output {
            self.limits.max_output.saturating_sub(self.written)
        } else {
            usize::MAX
        };
        // The text is built, then copied once more (into a string value, or printed).
        let memory_room = self.guard().memory_room().map_or(usize::MAX, |n| n / 2);
        let cap = output_room.min(memory_room);
        let mut s = String::new();
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                s.push(' ');
            }
            if !v.format_bounded(&mut s, cap) {
                self.charge(bytes(s.len()))?;
                return Err(RtError::new(if output_room <= memory_room {
                    format!(
                        "output limit reached: more than {} bytes written",
                        self.limits.max_output
                    )
                } else {
                    crate::guard::Stop::MemoryLimit(self.limits.max_memory.unwrap_or(0)).to_string()
                }));
            }
        }
        self.charge(bytes(s.len()))?;
        Ok(s)
    }

    /// Before a built-in call: the work of walking its array, string and path arguments.
    pub(super) fn charge_arguments(&mut self, args: &[Value]) -> Result<(), RtError> {
        let steps: u64 = args.iter().map(work).sum();
        if steps > 0 {
            self.charge(steps)?;
        }
        Ok(())
    }
}
