//! Instances of user-defined structs: shared, mutable records of field values by slot.

use super::Value;
use crate::types::StructType;
use std::cell::RefCell;
use std::rc::Rc;

/// One instance of a struct. Values of struct type share it (`Value::Struct`): assignment
/// copies the reference, as in Asymptote.
#[derive(Debug)]
pub struct Instance {
    pub ty: Rc<StructType>,
    /// The fields in declaration order; the checker resolved each name to its slot here.
    pub fields: RefCell<Vec<Value>>,
}

impl Instance {
    pub fn new(ty: Rc<StructType>, fields: Vec<Value>) -> Rc<Instance> {
        Rc::new(Instance {
            ty,
            fields: RefCell::new(fields),
        })
    }
}

impl Drop for Instance {
    /// A linked list of a million nodes would drop one nested call per node: the fields of
    /// instances (and arrays) owned by this one alone are taken out into a work list instead.
    fn drop(&mut self) {
        let mut pending: Vec<Value> = std::mem::take(self.fields.get_mut());
        while let Some(v) = pending.pop() {
            match v {
                Value::Struct(inst) => {
                    if let Ok(mut inst) = Rc::try_unwrap(inst) {
                        pending.append(inst.fields.get_mut());
                    }
                }
                Value::Array(a) => {
                    if let Ok(items) = Rc::try_unwrap(a) {
                        pending.extend(items.into_inner());
                    }
                }
                Value::Cell(c) => {
                    if let Ok(cell) = Rc::try_unwrap(c) {
                        pending.push(cell.into_inner());
                    }
                }
                _ => {}
            }
        }
    }
}
