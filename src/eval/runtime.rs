//! The machine as built-ins see it ([`Runtime`]): each method the machine's own.

use super::{Machine, RtError};
use crate::guard::Guard;
use crate::runtime::{Host, Limits, Runtime};
use crate::span::Span;
use crate::value::Value;

impl Runtime for Machine {
    fn call_value(&mut self, f: &Value, args: &[Value], span: Span) -> Result<Value, RtError> {
        Machine::call_value(self, f, args, span)
    }
    fn charge(&mut self, cost: u64) -> Result<(), RtError> {
        Machine::charge(self, cost)
    }
    fn reserve(&self, bytes: usize) -> Result<(), RtError> {
        Machine::reserve(self, bytes)
    }
    fn check_array_len(&mut self, n: usize) -> Result<(), RtError> {
        Machine::check_array_len(self, n)
    }
    fn check_text_len(&mut self, n: usize) -> Result<(), RtError> {
        Machine::check_text_len(self, n)
    }
    fn guard(&self) -> &Guard {
        Machine::guard(self)
    }
    fn limits(&self) -> &Limits {
        &self.budget.limits
    }
    fn print(&mut self, text: &str) -> Result<(), RtError> {
        Machine::print(self, text)
    }
    fn format_values(&mut self, values: &[Value], for_output: bool) -> Result<String, RtError> {
        Machine::format_values(self, values, for_output)
    }
    fn write_asy(&mut self, args: &[Value], newline: bool) -> Result<(), RtError> {
        Machine::write_asy(self, args, newline)
    }
    fn string_asy(&mut self, x: &Value) -> Result<String, RtError> {
        Machine::string_asy(self, x)
    }
    fn asy_ignored(&mut self, key: &str, item: String, why: &str) {
        Machine::asy_ignored(self, key, item, why)
    }
    fn sync_picture(&mut self) {
        Machine::sync_picture(self)
    }
    fn global_mut(&mut self, slot: u32) -> Option<&mut Value> {
        self.globals.get_mut(slot as usize)
    }
    fn host(&self) -> &Host {
        &self.host
    }
    fn host_mut(&mut self) -> &mut Host {
        &mut self.host
    }
}
