//! Array elements read and written with the array left in its variable's slot: `a[i]`,
//! `a[i] = v;` and `a.push(v);` on an array variable borrow the array where it is, with no
//! copy of the array's handle (and, for an `int` or `real` element, no boxed result).
//!
//! The array is read after the index (and the value), not before as the program says; that
//! is the same only if those cannot change the variable, so these shapes are used only where
//! the index and the value are pure (constants, variables, arithmetic and reads of them).

use super::operand::{Operand, Plain, Src, G, K, L, N};
use super::{not_a, Compiled, Compiler, Flow, Repr, StFn};
use crate::check::ir::{Ex, ExKind, Place};
use crate::eval::{index_error, Machine, RtError};
use crate::syntax::ast::Span;
use crate::value::{Array, Value};

/// An element type: a plain one unwrapped, or the value itself.
pub(super) trait Element: Sized + 'static {
    const NAME: &'static str;
    fn of(v: &Value) -> Option<Self>;
}

impl<T: Plain> Element for T {
    const NAME: &'static str = T::NAME;
    #[inline(always)]
    fn of(v: &Value) -> Option<T> {
        T::from_value(v)
    }
}

impl Element for Value {
    const NAME: &'static str = "a value";
    #[inline(always)]
    fn of(v: &Value) -> Option<Value> {
        Some(v.clone())
    }
}

/// A value that an array element takes: a plain one written over an element of its type in
/// place (nothing to drop), a boxed one moved in.
pub(super) trait Stored: Sized + 'static {
    fn write(slot: &mut Value, x: Self);
}

impl<T: Plain> Stored for T {
    #[inline(always)]
    fn write(slot: &mut Value, x: T) {
        T::write(slot, x)
    }
}

impl Stored for Value {
    #[inline(always)]
    fn write(slot: &mut Value, x: Value) {
        *slot = x;
    }
}

/// `a[i]` with the array in `place`'s slot; `spans` are the element's, the array's and the
/// index's.
fn element<T: Element, I: Src<i64>>(place: Place, i: I, spans: (Span, Span, Span)) -> Compiled<T> {
    let (span, array_span, index_span) = spans;
    Box::new(move |m| {
        let i = i.get(m)?;
        let items = array_in(m, place, array_span)?.borrow();
        match usize::try_from(i).ok().and_then(|i| items.get(i)) {
            Some(v) => T::of(v).ok_or_else(|| not_a(T::NAME, span)),
            None => Err(index_error(i, items.len()).at(index_span)),
        }
    })
}

/// `a[i] = v;` with the array in `place`'s slot.
fn store_element<T: Stored, I: Src<i64>>(
    place: Place,
    i: I,
    v: Compiled<T>,
    array_span: Span,
    index_span: Span,
) -> StFn {
    Box::new(move |m| {
        let i = i.get(m)?;
        let v = v(m)?;
        let mut items = array_in(m, place, array_span)?.borrow_mut();
        let len = items.len();
        match usize::try_from(i).ok().and_then(|i| items.get_mut(i)) {
            Some(slot) => T::write(slot, v),
            None => return Err(index_error(i, len).at(index_span)),
        }
        Ok(Flow::Normal)
    })
}

/// Whether evaluating `e` changes no variable (it may still fail: an index out of range).
fn pure(e: &Ex, depth: u32) -> bool {
    if depth > 8 {
        return false;
    }
    match &e.kind {
        ExKind::Const(_) | ExKind::Load(_) => true,
        ExKind::Unboxed(_, _, a, b) | ExKind::Binary(_, a, b) | ExKind::Inline(_, _, a, b) => {
            pure(a, depth + 1) && pure(b, depth + 1)
        }
        ExKind::Index { array, index } => pure(array, depth + 1) && pure(index, depth + 1),
        ExKind::Convert(_, x) | ExKind::Unary(_, x) | ExKind::ArrayLength(x) => pure(x, depth + 1),
        _ => false,
    }
}

/// The array variable's slot, if the array expression is a variable in one.
fn slot_of(e: &Ex) -> Option<Place> {
    match e.kind {
        ExKind::Load(p @ (Place::Local(_) | Place::Global(_))) => Some(p),
        _ => None,
    }
}

/// The array in a variable's slot.
#[inline(always)]
fn array_in(m: &Machine, place: Place, span: Span) -> Result<&Array, RtError> {
    let slot = match place {
        Place::Local(s) => m.frames.stack.get(m.frames.base + s as usize),
        Place::Global(s) => m.globals.get(s as usize),
        _ => None,
    };
    match slot {
        Some(Value::Array(a)) => Ok(a),
        _ => Err(not_a("an array", span)),
    }
}

impl Compiler {
    /// `a[i]` with `a` an array variable and `i` pure.
    pub(super) fn index_in_slot<T: Element>(&mut self, e: &Ex) -> Option<Compiled<T>> {
        let ExKind::Index { array, index } = &e.kind else {
            return None;
        };
        let place = slot_of(array)?;
        if !pure(index, 0) {
            return None;
        }
        let (span, array_span, index_span) = (e.span, array.span, index.span);
        let spans = (span, array_span, index_span);
        // The index read in place when it is a constant or a variable.
        Some(match self.int_operand(index) {
            Operand::Const(k) => element(place, K(k), spans),
            Operand::Local(s, at) => element(place, L(s, at), spans),
            Operand::Global(s, at) => element(place, G(s, at), spans),
            Operand::Node(f) => element(place, N(f), spans),
        })
    }

    /// The statement `a[i] = v;` with `a` an array variable, `i` and `v` pure.
    pub(super) fn store_index_in_slot(&mut self, e: &Ex) -> Option<StFn> {
        let ExKind::StoreIndex {
            array,
            index,
            value,
        } = &e.kind
        else {
            return None;
        };
        let place = slot_of(array)?;
        if !pure(index, 0) || !pure(value, 0) {
            return None;
        }
        let spans = (array.span, index.span);
        // The index read in place when it is a variable (`a[i] = …` in a loop).
        Some(match self.int_operand(index) {
            Operand::Local(s, at) => self.store_value(place, L(s, at), value, spans),
            Operand::Global(s, at) => self.store_value(place, G(s, at), value, spans),
            Operand::Const(k) => self.store_value(place, K(k), value, spans),
            Operand::Node(f) => self.store_value(place, N(f), value, spans),
        })
    }

    /// `a[i] = v;` by the type of `v`.
    fn store_value<I: Src<i64>>(
        &mut self,
        place: Place,
        i: I,
        value: &Ex,
        (array_span, index_span): (Span, Span),
    ) -> StFn {
        match Repr::of(value) {
            Repr::Int => store_element(place, i, self.int(value), array_span, index_span),
            Repr::Real => store_element(place, i, self.real(value), array_span, index_span),
            _ => {
                let v = self.value(value);
                store_element(place, i, v, array_span, index_span)
            }
        }
    }

    /// The statement `a.push(v);` with `a` an array variable and `v` pure.
    pub(super) fn push_in_slot(&mut self, e: &Ex) -> Option<StFn> {
        let ExKind::ArrayPush(array, value) = &e.kind else {
            return None;
        };
        let place = slot_of(array)?;
        if !pure(value, 0) {
            return None;
        }
        let (span, array_span) = (e.span, array.span);
        Some(match Repr::of(value) {
            // An int computed plain and boxed where it is pushed.
            Repr::Int => push(place, self.int(value), span, array_span),
            Repr::Real => push(place, self.real(value), span, array_span),
            _ => push(place, self.value(value), span, array_span),
        })
    }
}

/// `a.push(v);` with the array in `place`'s slot.
fn push<T: Into<Value> + 'static>(
    place: Place,
    v: Compiled<T>,
    span: Span,
    array_span: Span,
) -> StFn {
    Box::new(move |m| {
        let v: Value = v(m)?.into();
        let max = m.budget.limits.max_array_len;
        let (len, capacity) = {
            let mut items = array_in(m, place, array_span)?.borrow_mut();
            // With room in the buffer and under the length limit, `check_push` has
            // nothing to reserve or charge: the element goes straight in.
            if items.len() < items.capacity() && items.len() < max {
                items.push(v);
                return Ok(Flow::Normal);
            }
            (items.len(), items.capacity())
        };
        m.check_push(len, capacity).map_err(|err| err.at(span))?;
        array_in(m, place, array_span)?.borrow_mut().push(v);
        Ok(Flow::Normal)
    })
}
