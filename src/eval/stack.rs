//! The value stack of the evaluator's frames.

use crate::value::Value;

/// Slots `0..len` are live; the slots above hold `Void`, ready for reuse, so that a push writes
/// into a slot that exists. With `Vec::push`, an int argument was built as a whole 72-byte
/// `Value` in a temporary and copied, and reading back a temporary just written in narrower
/// pieces stalls the processor (measured: a quarter of the time of a call); see
/// [`Stack::push_int`].
pub(super) struct Stack {
    slots: Vec<Value>,
    len: usize,
}

impl Stack {
    pub(super) fn new() -> Stack {
        let mut slots = Vec::new();
        slots.resize_with(1024, || Value::Void);
        Stack { slots, len: 0 }
    }

    #[inline(always)]
    pub(super) fn len(&self) -> usize {
        self.len
    }

    #[inline(always)]
    pub(super) fn push(&mut self, v: Value) {
        if self.len == self.slots.len() {
            self.grow();
        }
        if let Some(slot) = self.slots.get_mut(self.len) {
            // The slot holds `Void` (nothing to drop), so it is overwritten without a drop.
            std::mem::forget(std::mem::replace(slot, v));
            self.len += 1;
        }
    }

    /// `push(Value::Int(n))`, with the `Value` made in its slot: were it made before a
    /// possible `grow`, it would be built in a temporary and copied whole.
    #[inline(always)]
    pub(super) fn push_int(&mut self, n: i64) {
        if self.len == self.slots.len() {
            self.grow();
        }
        if let Some(slot) = self.slots.get_mut(self.len) {
            std::mem::forget(std::mem::replace(slot, Value::Int(n)));
            self.len += 1;
        }
    }

    /// Makes `len` at least `end`, the new slots `Void` (they are already).
    #[inline(always)]
    pub(super) fn extend_to(&mut self, end: usize) {
        while self.slots.len() < end {
            self.grow();
        }
        self.len = self.len.max(end);
    }

    #[cold]
    #[inline(never)]
    fn grow(&mut self) {
        let n = self.slots.len().max(1024);
        self.slots.resize_with(self.slots.len() + n, || Value::Void);
    }

    /// Drops the values above `len`. Numbers own nothing: they are overwritten in place,
    /// without a call to the general drop.
    #[inline(always)]
    pub(super) fn truncate(&mut self, len: usize) {
        if len < self.len {
            for slot in &mut self.slots[len..self.len] {
                if owns_nothing(slot) {
                    std::mem::forget(std::mem::replace(slot, Value::Void));
                } else {
                    *slot = Value::Void;
                }
            }
            self.len = len;
        }
    }

    pub(super) fn clear(&mut self) {
        self.truncate(0);
    }

    #[inline(always)]
    pub(super) fn get(&self, i: usize) -> Option<&Value> {
        self.slots[..self.len].get(i)
    }

    #[inline(always)]
    pub(super) fn get_mut(&mut self, i: usize) -> Option<&mut Value> {
        self.slots[..self.len].get_mut(i)
    }
}

/// Whether dropping `v` would free nothing.
#[inline(always)]
fn owns_nothing(v: &Value) -> bool {
    matches!(
        v,
        Value::Void
            | Value::Bool(_)
            | Value::Int(_)
            | Value::Real(_)
            | Value::Pair(_)
            | Value::Triple(_)
            | Value::Dual(_)
            | Value::Quat(_)
            | Value::DualQuat(_)
            | Value::Light(_)
            | Value::Arrow(_)
            | Value::Cycle
    )
}

impl std::ops::Index<usize> for Stack {
    type Output = Value;
    fn index(&self, i: usize) -> &Value {
        &self.slots[..self.len][i]
    }
}

impl std::ops::IndexMut<usize> for Stack {
    fn index_mut(&mut self, i: usize) -> &mut Value {
        &mut self.slots[..self.len][i]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::rc::Rc;

    #[test]
    fn pushes_truncates_and_drops_what_it_truncates() {
        let mut s = Stack::new();
        let shared: Rc<str> = Rc::from("x");
        for i in 0..3000 {
            if i % 2 == 0 {
                s.push(Value::Int(i));
            } else {
                s.push_int(i);
            }
        }
        s.push(Value::Str(shared.clone()));
        assert_eq!(s.len(), 3001);
        assert_eq!(Rc::strong_count(&shared), 2);
        assert!(matches!(s.get(2998), Some(Value::Int(2998))));
        assert!(matches!(s.get(2999), Some(Value::Int(2999))));
        assert!(s.get(3001).is_none(), "no slot beyond the live ones");
        s.truncate(10);
        assert_eq!(Rc::strong_count(&shared), 1, "a truncated value is dropped");
        assert_eq!(s.len(), 10);
        assert!(s.get(10).is_none());
        s.push(Value::Real(0.5));
        assert!(matches!(s[10], Value::Real(x) if x == 0.5));
        s[0] = Value::Bool(true);
        assert!(matches!(s.get(0), Some(Value::Bool(true))));
        s.extend_to(5000);
        assert_eq!(s.len(), 5000);
        assert!(matches!(s.get(4999), Some(Value::Void)));
        assert!(
            matches!(s.get(10), Some(Value::Real(_))),
            "extending keeps what is there"
        );
        s.extend_to(3);
        assert_eq!(s.len(), 5000, "never shrinks");
        s.clear();
        assert_eq!(s.len(), 0);
        assert!(s.get(0).is_none());
    }
}
