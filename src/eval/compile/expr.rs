//! Expressions compiled to boxed results ([`Value`]): the forms on strings, arrays, paths and
//! the other drawing values, built-in calls, closures; a plain expression in a boxed place is
//! compiled plain and boxed once at the top.

use super::census::made;
use super::{not_a, Compiler, Repr, ValFn};
use crate::check::ir::{Ex, ExKind, Place};
use crate::eval::{index_error, Closure, Machine, RtError};
use crate::ops::{self, convert, field};
use crate::value::{Array, Value};
use std::rc::Rc;

impl Compiler {
    /// An expression for its value.
    pub(super) fn value(&mut self, e: &Ex) -> ValFn {
        match Repr::of(e) {
            Repr::Int => {
                made!("value Int");
                let f = self.int(e);
                Box::new(move |m| f(m).map(Value::Int))
            }
            Repr::Real => {
                made!("value Real");
                let f = self.real(e);
                Box::new(move |m| f(m).map(Value::Real))
            }
            Repr::DualQuat => {
                made!("value DualQuat");
                let f = self.dualquat(e);
                Box::new(move |m| f(m).map(Value::DualQuat))
            }
            Repr::Bool => {
                made!("value Bool");
                let f = self.bool(e);
                Box::new(move |m| f(m).map(Value::Bool))
            }
            Repr::Value => {
                made!("value Value");
                self.boxed(e)
            }
        }
    }

    /// An expression that is an array.
    fn array(&mut self, e: &Ex) -> super::Compiled<Array> {
        let span = e.span;
        let f = self.value(e);
        Box::new(move |m| match f(m)? {
            Value::Array(a) => Ok(a),
            _ => Err(not_a("an array", span)),
        })
    }

    /// An expression compiled on values, whatever its type (its operands by their own).
    pub(super) fn boxed(&mut self, e: &Ex) -> ValFn {
        self.nest(|c| c.boxed_node(e))
    }

    fn boxed_node(&mut self, e: &Ex) -> ValFn {
        let span = e.span;
        if let Some(element) = self.index_in_slot::<Value>(e) {
            made!("index read");
            return element;
        }
        match &e.kind {
            ExKind::Const(v) => {
                made!("boxed Const");
                let v = v.clone();
                Box::new(move |_| Ok(v.clone()))
            }
            ExKind::Load(Place::Local(s)) => {
                made!("boxed Load local");
                let s = *s as usize;
                Box::new(move |m| match m.frames.stack.get(m.frames.base + s) {
                    Some(v) => Ok(v.clone()),
                    None => Err(RtError::new("internal error: variable slot out of range")),
                })
            }
            ExKind::Load(Place::Global(s)) => {
                made!("boxed Load global");
                let s = *s as usize;
                Box::new(move |m| match m.globals.get(s) {
                    Some(v) => Ok(v.clone()),
                    None => Err(RtError::new("internal error: variable slot out of range")),
                })
            }
            ExKind::Load(p) => {
                made!("boxed Load");
                let p = *p;
                Box::new(move |m| m.load(p))
            }
            ExKind::Store(p, value) => {
                made!("boxed Store");
                let (p, value) = (*p, self.value(value));
                Box::new(move |m| {
                    let v = value(m)?;
                    m.store(p, v.clone())?;
                    Ok(v)
                })
            }
            ExKind::Update {
                place,
                op,
                value,
                yield_old,
            } => {
                made!("boxed Update");
                let (place, op, yield_old, value) = (*place, *op, *yield_old, self.value(value));
                Box::new(move |m| {
                    let old = m.load(place)?;
                    let rhs = value(m)?;
                    let new = m
                        .binary_charged(op, old.clone(), rhs)
                        .map_err(|err| err.at(span))?;
                    m.store(place, new.clone())?;
                    Ok(if yield_old { old } else { new })
                })
            }
            ExKind::Unary(op, x) => {
                made!("boxed Unary");
                let (op, x) = (*op, self.value(x));
                Box::new(move |m| {
                    let v = x(m)?;
                    m.unary_charged(op, v).map_err(|err| err.at(span))
                })
            }
            ExKind::Inline(k, op, a, b) => {
                made!("boxed Inline");
                let (run, a, b) = (ops::inline_binary(*k, *op), self.value(a), self.value(b));
                Box::new(move |m| {
                    let x = a(m)?;
                    let y = b(m)?;
                    run(x, y).map_err(|msg| RtError::new(msg).at(span))
                })
            }
            ExKind::Binary(op, a, b) | ExKind::Unboxed(_, op, a, b) => {
                made!("boxed Binary");
                let (op, a, b) = (*op, self.value(a), self.value(b));
                Box::new(move |m| {
                    let x = a(m)?;
                    let y = b(m)?;
                    m.binary_charged(op, x, y).map_err(|err| err.at(span))
                })
            }
            ExKind::Ternary(c, a, b) => {
                made!("boxed Ternary");
                let (c, a, b) = (self.bool(c), self.value(a), self.value(b));
                Box::new(move |m| if c(m)? { a(m) } else { b(m) })
            }
            ExKind::Convert(conversion, x) => {
                made!("boxed Convert");
                let (conversion, x) = (*conversion, self.value(x));
                Box::new(move |m| {
                    let v = x(m)?;
                    convert(conversion, v).map_err(|msg| RtError::new(msg).at(span))
                })
            }
            ExKind::CallBuiltin { id, args } => {
                made!("boxed CallBuiltin");
                self.call_builtin(*id, args, span)
            }
            ExKind::CallValue { callee, args, .. } => {
                made!("boxed CallValue");
                self.call(callee, args, span)
            }
            ExKind::Index { array, index } => {
                made!("boxed Index");
                let (a, i, index_span) = (self.array(array), self.int(index), index.span);
                Box::new(move |m| {
                    let a = a(m)?;
                    let i = i(m)?;
                    let items = a.borrow();
                    match usize::try_from(i).ok().and_then(|i| items.get(i)) {
                        Some(v) => Ok(v.clone()),
                        None => Err(index_error(i, items.len()).at(index_span)),
                    }
                })
            }
            ExKind::Field(x, f) => {
                made!("boxed Field");
                let (x, f) = (self.value(x), *f);
                Box::new(move |m| {
                    let v = x(m)?;
                    field(v, f).map_err(|msg| RtError::new(msg).at(span))
                })
            }
            _ => {
                made!("boxed other");
                self.boxed_rare(e)
            }
        }
    }

    /// The rarer forms: stores into arrays and fields, closures, array literals and methods.
    fn boxed_rare(&mut self, e: &Ex) -> ValFn {
        if let Some(f) = self.struct_node(e) {
            return f;
        }
        let span = e.span;
        match &e.kind {
            ExKind::StoreIndex {
                array,
                index,
                value,
            } => {
                made!("boxed_rare StoreIndex");
                let index_span = index.span;
                let (a, i, value) = (self.array(array), self.int(index), self.value(value));
                Box::new(move |m| {
                    let a = a(m)?;
                    let i = i(m)?;
                    let v = value(m)?;
                    let mut items = a.borrow_mut();
                    let len = items.len();
                    match usize::try_from(i).ok().and_then(|i| items.get_mut(i)) {
                        Some(slot) => *slot = v.clone(),
                        None => return Err(index_error(i, len).at(index_span)),
                    }
                    Ok(v)
                })
            }
            ExKind::StoreField {
                place,
                field,
                value,
            } => {
                made!("boxed_rare StoreField");
                let (place, field, value) = (*place, *field, self.value(value));
                Box::new(move |m| {
                    let v = value(m)?;
                    let target = m.load(place)?;
                    let updated = ops::set_field(target, field, v.clone())
                        .map_err(|msg| RtError::new(msg).at(span))?;
                    m.store(place, updated)?;
                    Ok(v)
                })
            }
            ExKind::UpdateIndex {
                array,
                index,
                op,
                value,
                yield_old,
            } => {
                made!("boxed_rare UpdateIndex");
                let index_span = index.span;
                let (op, yield_old) = (*op, *yield_old);
                let (a, i, value) = (self.array(array), self.int(index), self.value(value));
                Box::new(move |m| {
                    let a = a(m)?;
                    let i = i(m)?;
                    let rhs = value(m)?;
                    let len = a.borrow().len();
                    let Some(iu) = usize::try_from(i).ok().filter(|&i| i < len) else {
                        return Err(index_error(i, len).at(index_span));
                    };
                    let old = a.borrow()[iu].clone();
                    let new = m
                        .binary_charged(op, old.clone(), rhs)
                        .map_err(|err| err.at(span))?;
                    a.borrow_mut()[iu] = new.clone();
                    Ok(if yield_old { old } else { new })
                })
            }
            ExKind::BuiltinValue(id) => {
                made!("boxed_rare BuiltinValue");
                let id = *id;
                Box::new(move |m| {
                    Ok(Value::Function(Rc::new(Closure::Builtin {
                        id,
                        name: m.library.name(id),
                    })))
                })
            }
            ExKind::MakeClosure { func, captures } => {
                made!("boxed_rare MakeClosure");
                let code = super::call::function(func);
                let captures: Vec<Place> = captures.clone();
                Box::new(move |m| {
                    let cells = captures
                        .iter()
                        .map(|p| m.cell(*p))
                        .collect::<Result<Vec<_>, _>>()?;
                    Ok(Value::Function(Rc::new(Closure::User {
                        code: code.clone(),
                        captures: cells.into(),
                    })))
                })
            }
            ExKind::MakeArray(items) => {
                made!("boxed_rare MakeArray");
                let items: Vec<ValFn> = items.iter().map(|x| self.value(x)).collect();
                Box::new(move |m| {
                    m.check_array_len(items.len()).map_err(|err| err.at(span))?;
                    let mut out = Vec::with_capacity(items.len());
                    for x in &items {
                        out.push(x(m)?);
                    }
                    Ok(Value::array(out))
                })
            }
            ExKind::NewArray { sizes, fill } => {
                made!("boxed_rare NewArray");
                let sizes: Vec<_> = sizes.iter().map(|s| (self.int(s), s.span)).collect();
                let fill = fill.clone();
                Box::new(move |m| {
                    let mut dims = Vec::with_capacity(sizes.len());
                    for (s, at) in &sizes {
                        let n = s(m)?;
                        let n = usize::try_from(n).map_err(|_| {
                            RtError::new(format!("negative array length {n}")).at(*at)
                        })?;
                        dims.push(n);
                    }
                    let total = dims
                        .iter()
                        .try_fold(1usize, |acc, &n| acc.checked_mul(n.max(1)))
                        .unwrap_or(usize::MAX);
                    m.check_array_len(total).map_err(|err| err.at(span))?;
                    Ok(ops::new_array(&dims, &fill))
                })
            }
            ExKind::MakePair(x, y) => {
                made!("boxed_rare MakePair");
                let (x, y) = (self.value(x), self.value(y));
                Box::new(move |m| {
                    let (x, y) = (x(m)?, y(m)?);
                    ops::make_pair(x, y).map_err(|msg| RtError::new(msg).at(span))
                })
            }
            ExKind::MakeTriple(x, y, z) => {
                made!("boxed_rare MakeTriple");
                let (x, y, z) = (self.value(x), self.value(y), self.value(z));
                Box::new(move |m| {
                    let (x, y, z) = (x(m)?, y(m)?, z(m)?);
                    ops::make_triple(x, y, z).map_err(|msg| RtError::new(msg).at(span))
                })
            }
            ExKind::ArrayPush(x, v) => {
                made!("boxed_rare ArrayPush");
                let (x, v) = (self.array(x), self.value(v));
                Box::new(move |m| {
                    let a = x(m)?;
                    let v = v(m)?;
                    let (len, capacity) = {
                        let items = a.borrow();
                        (items.len(), items.capacity())
                    };
                    m.check_push(len, capacity).map_err(|err| err.at(span))?;
                    a.borrow_mut().push(v);
                    Ok(Value::Void)
                })
            }
            ExKind::ArrayPop(x) => {
                made!("boxed_rare ArrayPop");
                let x = self.array(x);
                Box::new(move |m| {
                    let a = x(m)?;
                    let popped = a.borrow_mut().pop();
                    popped.ok_or_else(|| RtError::new("pop from an empty array").at(span))
                })
            }
            ExKind::ArrayAppend(x, y) => {
                made!("boxed_rare ArrayAppend");
                let (x, y) = (self.array(x), self.array(y));
                Box::new(move |m| {
                    let a = x(m)?;
                    let b = y(m)?;
                    let n = a.borrow().len();
                    m.check_array_len(n.saturating_add(b.borrow().len()))
                        .map_err(|err| err.at(span))?;
                    let extra: Vec<Value> = b.borrow().clone();
                    a.borrow_mut().extend(extra);
                    Ok(Value::Void)
                })
            }
            // `&&`, `||` and `.length` are always compiled plain (see `Repr::of`); every other
            // form is handled above, and a new one reaches this until it is.
            _ => Box::new(move |_: &mut Machine| {
                Err(RtError::new("internal error: expression form not compiled").at(span))
            }),
        }
    }
}
