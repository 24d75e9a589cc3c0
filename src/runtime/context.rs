//! What a built-in may do to the run: call a function value, charge work and reserve memory
//! against the limits, print, and reach the host parts (the picture, the files, the settings).
//! The evaluator's machine implements it; the library sees nothing else of the machine, so
//! each can be read and tested alone.

use super::{Host, Limits, RtError};
use crate::guard::Guard;
use crate::span::Span;
use crate::value::Value;

/// The run as a built-in sees it. `m.picture`, `m.files`, … reach the [`Host`] through `Deref`.
pub trait Runtime {
    /// Calls a function value with argument values (`diff`, `surface` call back into the
    /// script).
    fn call_value(&mut self, f: &Value, args: &[Value], span: Span) -> Result<Value, RtError>;
    /// Counts `cost` steps of work against the step limit, asking the guard now and then.
    fn charge(&mut self, cost: u64) -> Result<(), RtError>;
    /// Whether `bytes` more may be allocated (asked before an allocation the script sized).
    fn reserve(&self, bytes: usize) -> Result<(), RtError>;
    /// Whether an array of `n` elements may be made; the work of filling it is charged.
    fn check_array_len(&mut self, n: usize) -> Result<(), RtError>;
    /// Whether `n` bytes of text may be made or walked: the memory reserved, the work charged.
    fn check_text_len(&mut self, n: usize) -> Result<(), RtError>;
    /// The bounds of the current run, for built-ins that work long.
    fn guard(&self) -> &Guard;
    fn limits(&self) -> &Limits;
    /// Prints text as `write` does, within the output limit.
    fn print(&mut self, text: &str) -> Result<(), RtError>;
    /// Formats values as `write` prints them, within the output (`for_output`) and memory
    /// limits.
    fn format_values(&mut self, values: &[Value], for_output: bool) -> Result<String, RtError>;
    /// `write(args)` in the Asymptote dialect.
    fn write_asy(&mut self, args: &[Value], newline: bool) -> Result<(), RtError>;
    /// `string(x)` in the Asymptote dialect.
    fn string_asy(&mut self, x: &Value) -> Result<String, RtError>;
    /// Records that an Asymptote setting is ignored (one line says so at the end of the run).
    fn asy_ignored(&mut self, key: &str, item: String, why: &str);
    /// Brings the picture up to date with `currentprojection`, `currentpicture` and `render`.
    fn sync_picture(&mut self);
    /// The global in `slot`: the well-known globals the host parts name (`picture_slot`…).
    fn global_mut(&mut self, slot: u32) -> Option<&mut Value>;
    fn host(&self) -> &Host;
    fn host_mut(&mut self) -> &mut Host;
}

impl std::ops::Deref for dyn Runtime + '_ {
    type Target = Host;
    fn deref(&self) -> &Host {
        self.host()
    }
}

impl std::ops::DerefMut for dyn Runtime + '_ {
    fn deref_mut(&mut self) -> &mut Host {
        self.host_mut()
    }
}
