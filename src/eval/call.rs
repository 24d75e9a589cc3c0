//! Calls of built-ins and host functions, and the entry into a call's frame (the depth limit
//! and a step); user functions' calls are compiled (see `compile::call`).

use super::*;
use crate::span::Span;

impl Machine {
    pub(super) fn call_builtin(&mut self, id: u32, args: &[Value]) -> Result<Value, RtError> {
        let table = &self.library.entries;
        if let Some(entry) = table.get(id as usize) {
            self.charge_arguments(args)?;
            return (entry.imp)(self, args);
        }
        let native = self
            .host
            .natives
            .get(id as usize - table.len())
            .cloned()
            .ok_or_else(|| RtError::new("internal error: unknown built-in"))?;
        native(args).map_err(RtError::new)
    }

    #[inline(always)]
    pub(super) fn enter(&mut self, span: Span) -> Result<(), RtError> {
        self.frames.depth += 1;
        if self.frames.depth > self.budget.limits.max_call_depth {
            self.frames.depth -= 1;
            return Err(RtError::new(format!(
                "recursion too deep: more than {} nested calls",
                self.budget.limits.max_call_depth
            ))
            .at(span));
        }
        self.tick().map_err(|e| e.at(span))
    }
}
