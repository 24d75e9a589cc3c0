//! `write` and `string` in the Asymptote dialect: the text Asymptote 2.85's `write` prints,
//! and the notes settings lines leave on stderr.
//!
//! What `asy` prints, found by experiment (each form is tested against its output):
//! - values are separated by tabs (`write(1, 2)` is `1\t2`); a leading string is a prefix,
//!   followed by the values without a separator (`write("x=", 1)` is `x=1`);
//! - reals to 15 significant digits (`%.15g`, `-0` keeps its sign), pairs and triples of them;
//!   a bool prints with a trailing space (`true `), as `asy` does;
//! - arrays print one element a line, `i:\tv`; several arrays side by side, `i:\ta[i]\tb[i]`
//!   (a shorter one leaves its column empty); a two-dimensional array one row a line, its
//!   elements separated by tabs; a three-dimensional one its planes separated by an empty
//!   line. A prefix stands on a line of its own before them; an array's lines end it, so no
//!   suffix follows.
//!
//! Forms `asy` rejects (`write(1, "a")`, an array beside a scalar) print in the same
//! notation: tabs between values, arrays inline in DQ's braces. Duals and quaternions have no
//! Asymptote form: they print in DQ's notation with Asymptote's reals.

use super::{cost::bytes, Machine, RtError};
use crate::algebra::format::{write_asy_real, write_asy_tuple};
use crate::value::Value;
use std::fmt::Write;

/// Appends one value in Asymptote's notation; `false` once `out` passes `cap` bytes.
fn scalar(v: &Value, out: &mut String, cap: usize) -> bool {
    match v {
        Value::Real(x) => {
            let _ = write_asy_real(out, *x);
        }
        Value::Bool(b) => out.push_str(if *b { "true " } else { "false " }),
        Value::Pair(p) => {
            let _ = write_asy_tuple(out, &[p.x, p.y]);
        }
        Value::Triple(p) => {
            let _ = write_asy_tuple(out, &[p.x, p.y, p.z]);
        }
        Value::Dual(d) => {
            let _ = write_asy_real(out, d.a);
            term(out, d.b, "ε");
        }
        Value::Quat(q) => quat(out, q),
        Value::DualQuat(dq) => {
            out.push('(');
            quat(out, &dq.q);
            out.push_str(")+(");
            quat(out, &dq.qo);
            out.push_str(")ε");
        }
        Value::Str(s) if out.len().saturating_add(s.len()) > cap => return false,
        Value::Array(a) => {
            out.push('{');
            for (i, v) in a.borrow().iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                if !scalar(v, out, cap) {
                    return false;
                }
            }
            out.push('}');
        }
        Value::Cell(c) => return scalar(&c.borrow(), out, cap),
        v => v.format_into(out),
    }
    out.len() <= cap
}

/// A signed term of DQ's sum notation, with Asymptote's real (`-0` keeps its sign).
fn term(out: &mut String, x: f64, unit: &str) {
    if !x.is_sign_negative() {
        out.push('+');
    }
    let _ = write_asy_real(out, x);
    out.push_str(unit);
}

fn quat(out: &mut String, q: &crate::algebra::Quat) {
    let _ = write_asy_real(out, q.w);
    term(out, q.x, "i");
    term(out, q.y, "j");
    term(out, q.z, "k");
}

/// The elements of an array value (through a cell).
fn items(v: &Value) -> Option<Vec<Value>> {
    match v {
        Value::Array(a) => Some(a.borrow().clone()),
        Value::Cell(c) => items(&c.borrow()),
        _ => None,
    }
}

/// How many array levels `v` has, judged by its first elements (an empty array counts one).
fn depth(v: &Value) -> usize {
    match v {
        Value::Array(a) => 1 + a.borrow().first().map_or(0, depth),
        Value::Cell(c) => depth(&c.borrow()),
        _ => 0,
    }
}

/// The rows of a two-dimensional array, one a line, elements separated by tabs.
fn rows(rows: &[Value], out: &mut String, cap: usize) -> bool {
    for row in rows {
        for (j, v) in items(row).unwrap_or_default().iter().enumerate() {
            if j > 0 {
                out.push('\t');
            }
            if !scalar(v, out, cap) {
                return false;
            }
        }
        out.push('\n');
    }
    out.len() <= cap
}

/// Arrays side by side: line `i` is `i:` and, for each array, a tab and its element `i`.
fn columns(arrays: &[Vec<Value>], out: &mut String, cap: usize) -> bool {
    let lines = arrays.iter().map(Vec::len).max().unwrap_or(0);
    for i in 0..lines {
        let _ = write!(out, "{i}:");
        for a in arrays {
            out.push('\t');
            if let Some(v) = a.get(i) {
                if !scalar(v, out, cap) {
                    return false;
                }
            }
        }
        out.push('\n');
    }
    out.len() <= cap
}

/// The text of `write(args)` as `asy` prints it; `newline` is the suffix (`endl`, or `none`).
/// `Ok(None)` once the text passes `cap` bytes.
fn write_text(args: &[Value], newline: bool, cap: usize) -> Result<Option<String>, String> {
    let mut out = String::new();
    let (prefix, values) = match args {
        [Value::Str(s), rest @ ..] if !rest.is_empty() => (Some(&**s), rest),
        _ => (None, args),
    };
    let depths: Vec<usize> = values.iter().map(depth).collect();
    let arrays = |d: usize| depths.iter().all(|&x| x == d) && !values.is_empty();
    if arrays(1) || (values.len() == 1 && matches!(depths[0], 2 | 3)) {
        if !newline {
            return Err(
                "`suffix=none` cannot follow an array: as in Asymptote, an array's \
                        lines end its output"
                    .into(),
            );
        }
        if let Some(p) = prefix {
            out.push_str(p);
            out.push('\n');
        }
        let ok = match depths[0] {
            1 => {
                let cols: Vec<Vec<Value>> = values
                    .iter()
                    .map(|v| items(v).unwrap_or_default())
                    .collect();
                columns(&cols, &mut out, cap)
            }
            2 => rows(&items(&values[0]).unwrap_or_default(), &mut out, cap),
            _ => {
                let planes = items(&values[0]).unwrap_or_default();
                let mut ok = true;
                for (k, plane) in planes.iter().enumerate() {
                    if k > 0 {
                        out.push('\n');
                    }
                    ok = rows(&items(plane).unwrap_or_default(), &mut out, cap);
                    if !ok {
                        break;
                    }
                }
                ok
            }
        };
        return Ok(ok.then_some(out));
    }
    if let Some(p) = prefix {
        out.push_str(p);
    }
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            out.push('\t');
        }
        if !scalar(v, &mut out, cap) {
            return Ok(None);
        }
    }
    if newline {
        out.push('\n');
    }
    Ok((out.len() <= cap).then_some(out))
}

impl Machine {
    /// `write(args)` in the Asymptote dialect, within the output and memory limits.
    pub fn write_asy(&mut self, args: &[Value], newline: bool) -> Result<(), RtError> {
        let output_room = self
            .budget
            .limits
            .max_output
            .saturating_sub(self.budget.written);
        let memory_room = self.guard().memory_room().map_or(usize::MAX, |n| n / 2);
        let cap = output_room.min(memory_room);
        match write_text(args, newline, cap).map_err(RtError::new)? {
            Some(text) => {
                self.charge(bytes(text.len()))?;
                self.print(&text)
            }
            None => Err(RtError::new(if output_room <= memory_room {
                format!(
                    "output limit reached: more than {} bytes written",
                    self.budget.limits.max_output
                )
            } else {
                crate::guard::Stop::MemoryLimit(self.budget.limits.max_memory.unwrap_or(0))
                    .to_string()
            })),
        }
    }

    /// `string(x)` in the Asymptote dialect: reals (alone, in tuples and in DQ's sums) as
    /// `asy` prints them, so that text built with `string` reads as `write` prints.
    pub fn string_asy(&mut self, x: &Value) -> Result<String, RtError> {
        let memory_room = self.guard().memory_room().map_or(usize::MAX, |n| n / 2);
        let mut out = String::new();
        // `string(true)` has no trailing space: only `write` adds it.
        let ok = match x {
            Value::Bool(b) => {
                out.push_str(if *b { "true" } else { "false" });
                true
            }
            v => scalar(v, &mut out, memory_room),
        };
        self.charge(bytes(out.len()))?;
        if !ok {
            return Err(RtError::new(
                crate::guard::Stop::MemoryLimit(self.budget.limits.max_memory.unwrap_or(0))
                    .to_string(),
            ));
        }
        Ok(out)
    }

    /// Records that an Asymptote setting is ignored (see [`crate::dialect::AsySettings::ignored`]);
    /// the run ends with one line saying so ([`Machine::print_asy_note`]).
    pub fn asy_ignored(&mut self, key: &str, item: String, why: &str) {
        self.host.asy.ignored(key, item, why);
    }

    /// Prints, on stderr, the one line on the settings ignored since the last time, if any.
    pub fn print_asy_note(&mut self) {
        // Label commands DQ does not typeset are told on the same line.
        for name in self.host.picture.take_unsupported_tex() {
            self.host.asy.ignored(
                &format!("tex {name}"),
                name,
                "TeX commands DQ's labels do not typeset, left out",
            );
        }
        if let Some(text) = self.host.asy.note() {
            // After what the script printed, and not over a status line.
            let _ = crate::stdout::flush();
            self.host.progress.clear();
            eprintln!("{text}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(args: Vec<Value>) -> String {
        write_text(&args, true, usize::MAX).unwrap().unwrap()
    }

    // Every expected string is what `asy -noV` 2.85 printed for the same `write` call.
    #[test]
    fn scalars_print_as_asymptote_writes_them() {
        assert_eq!(text(vec![1.into(), 2.into()]), "1\t2\n");
        assert_eq!(text(vec!["a".into(), Value::Real(1.5)]), "a1.5\n");
        assert_eq!(text(vec!["a".into(), "b".into(), "c".into()]), "ab\tc\n");
        assert_eq!(
            text(vec![Value::Real(1.0 / 3.0), Value::Real(2.0 / 3.0)]),
            "0.333333333333333\t0.666666666666667\n"
        );
        assert_eq!(
            text(vec![Value::Real(1e20), Value::Real(-0.0)]),
            "1e+20\t-0\n"
        );
        assert_eq!(
            text(vec![Value::Bool(true), Value::Bool(true)]),
            "true \ttrue \n"
        );
        assert_eq!(text(vec![]), "\n");
        let nonl = write_text(&[Value::Real(1.5)], false, usize::MAX).unwrap();
        assert_eq!(nonl.as_deref(), Some("1.5"));
    }

    #[test]
    fn arrays_print_one_element_a_line() {
        let a = Value::from(vec![
            Value::Real(1.0),
            Value::Real(2.5),
            Value::Real(std::f64::consts::PI),
        ]);
        assert_eq!(text(vec![a]), "0:\t1\n1:\t2.5\n2:\t3.14159265358979\n");
        let ints = Value::from(vec![4, 5]);
        assert_eq!(text(vec!["arr".into(), ints]), "arr\n0:\t4\n1:\t5\n");
        assert_eq!(text(vec![Value::array(vec![])]), "");
        assert_eq!(text(vec!["arr".into(), Value::array(vec![])]), "arr\n");
        let short = Value::from(vec![4]);
        let long = Value::from(vec![1, 2, 3]);
        assert_eq!(text(vec![short, long]), "0:\t4\t1\n1:\t\t2\n2:\t\t3\n");
        let m = Value::from(vec![
            Value::from(vec![1, 2]),
            Value::from(Vec::<i32>::new()),
            Value::from(vec![3]),
        ]);
        assert_eq!(text(vec![m]), "1\t2\n\n3\n");
        let cube = Value::from(vec![
            Value::from(vec![Value::from(vec![1, 2])]),
            Value::from(vec![Value::from(vec![3])]),
            Value::from(vec![Value::from(vec![5])]),
        ]);
        assert_eq!(text(vec![cube]), "1\t2\n\n3\n\n5\n");
        assert!(write_text(&[Value::from(vec![1])], false, usize::MAX).is_err());
    }

    #[test]
    fn the_algebra_keeps_dq_notation_with_asymptote_reals() {
        use crate::algebra::{Dual, DualQuat, Quat};
        let d = Value::Dual(Dual::new(1.0 / 3.0, -0.0));
        assert_eq!(text(vec![d]), "0.333333333333333-0ε\n");
        let q = Quat {
            w: 1.0,
            x: 0.1 + 0.2,
            y: -2.0,
            z: 0.0,
        };
        assert_eq!(text(vec![Value::Quat(q)]), "1+0.3i-2j+0k\n");
        let dq = DualQuat {
            q,
            qo: Quat {
                w: 0.0,
                x: 1.0,
                y: 2.0,
                z: 3.0,
            },
        };
        assert_eq!(
            text(vec![Value::DualQuat(dq)]),
            "(1+0.3i-2j+0k)+(0+1i+2j+3k)ε\n"
        );
    }

    #[test]
    fn long_text_stops_at_the_cap() {
        let a = Value::from(vec![1; 1000]);
        assert_eq!(write_text(&[a], true, 100).unwrap(), None);
    }
}
