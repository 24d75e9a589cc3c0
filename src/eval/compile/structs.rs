//! Struct instances: making one, and reading, storing and updating a field by its slot (the
//! checker resolved every field name; nothing is looked up by name here).

use super::census::made;
use super::{Compiler, ValFn};
use crate::check::ir::{Ex, ExKind};
use crate::eval::{Machine, RtError};
use crate::span::Span;
use crate::value::{Instance, Value};
use std::rc::Rc;

/// The instance a field is read from or written to; `null` (or anything else) is an error at
/// the object's span.
fn instance(v: Value, field: &str, at: Span) -> Result<Rc<Instance>, RtError> {
    match v {
        Value::Struct(inst) => Ok(inst),
        Value::Null => {
            Err(RtError::new(format!("this value is null, so it has no field `{field}`")).at(at))
        }
        _ => Err(RtError::new("internal error: expected a struct instance").at(at)),
    }
}

fn slot_error(at: Span) -> RtError {
    RtError::new("internal error: field slot out of range").at(at)
}

impl Compiler {
    /// The struct forms, or `None` for any other.
    pub(super) fn struct_node(&mut self, e: &Ex) -> Option<ValFn> {
        let span = e.span;
        Some(match &e.kind {
            ExKind::MakeStruct { ty, fields } => {
                made!("struct MakeStruct");
                let ty = ty.clone();
                let fields: Vec<ValFn> = fields.iter().map(|x| self.value(x)).collect();
                Box::new(move |m: &mut Machine| {
                    let mut values = Vec::with_capacity(fields.len());
                    for f in &fields {
                        values.push(f(m)?);
                    }
                    Ok(Value::Struct(Instance::new(ty.clone(), values)))
                })
            }
            ExKind::StructField { object, slot, name } => {
                made!("struct StructField");
                let (at, slot, name) = (object.span, *slot as usize, name.clone());
                let object = self.value(object);
                Box::new(move |m| {
                    let inst = instance(object(m)?, &name, at)?;
                    let fields = inst.fields.borrow();
                    fields.get(slot).cloned().ok_or_else(|| slot_error(span))
                })
            }
            ExKind::StoreStructField {
                object,
                slot,
                name,
                value,
            } => {
                made!("struct StoreStructField");
                let (at, slot, name) = (object.span, *slot as usize, name.clone());
                let (object, value) = (self.value(object), self.value(value));
                Box::new(move |m| {
                    let inst = instance(object(m)?, &name, at)?;
                    let v = value(m)?;
                    let mut fields = inst.fields.borrow_mut();
                    let field = fields.get_mut(slot).ok_or_else(|| slot_error(span))?;
                    // The old value is dropped after the borrow ends (its drop may be deep).
                    let old = std::mem::replace(field, v.clone());
                    drop(fields);
                    drop(old);
                    Ok(v)
                })
            }
            ExKind::UpdateStructField {
                object,
                slot,
                name,
                op,
                value,
                yield_old,
            } => {
                made!("struct UpdateStructField");
                let (at, slot, name) = (object.span, *slot as usize, name.clone());
                let (op, yield_old) = (*op, *yield_old);
                let (object, value) = (self.value(object), self.value(value));
                Box::new(move |m| {
                    let inst = instance(object(m)?, &name, at)?;
                    let rhs = value(m)?;
                    let old = inst
                        .fields
                        .borrow()
                        .get(slot)
                        .cloned()
                        .ok_or_else(|| slot_error(span))?;
                    let new = m
                        .binary_charged(op, old.clone(), rhs)
                        .map_err(|err| err.at(span))?;
                    if let Some(field) = inst.fields.borrow_mut().get_mut(slot) {
                        *field = new.clone();
                    }
                    Ok(if yield_old { old } else { new })
                })
            }
            _ => return None,
        })
    }
}
