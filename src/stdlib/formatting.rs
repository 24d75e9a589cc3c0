//! `format` with C-style forms, as Asymptote's (`format("%.3f", x)`, `format(x)` for labels),
//! for every numeric type component by component; and `digits`, which rounds what `write`
//! prints. The number formatting itself is `algebra::format`'s.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::Builtin;
use crate::algebra::format::{asy_number, c_int, c_real, CFormat, CSpec};
use crate::algebra::{Dual, DualQuat, Quat, Vec2, Vec3};
use crate::runtime::{RtError, Runtime};
use crate::value::Value;
use std::rc::Rc;

/// Asymptote's `defaultformat`: four significant digits in TeX math.
const DEFAULT_FORMAT: &str = "$%.4g$";
/// Asymptote's `defaultseparator`, between a mantissa and its power of ten in TeX.
const SEPARATOR: &str = "\\!\\times\\!";

/// The format string parsed, with an error that names the call.
fn parsed(format: &str) -> Result<CFormat, String> {
    CFormat::parse(format).map_err(|e| format!("format(\"{format}\", …): {e}"))
}

/// The conversion of a real, or the error Asymptote gives for an int's conversion.
fn real_spec(format: &str, f: &CFormat) -> Result<Option<CSpec>, String> {
    match &f.spec {
        Some(s) if "fFeEgG".contains(s.conversion) => Ok(Some(s.clone())),
        Some(s) => Err(format!(
            "format(\"{format}\", …): `%{}` is not a conversion of a real (use %f, %e or %g, or \
             F, E, G)",
            s.conversion
        )),
        None => Ok(None),
    }
}

/// The components `xs`, each through the format's conversion as Asymptote's `format`
/// writes a real, joined by `join` (which places each one), inside the format's text.
fn components(
    format: &str,
    xs: &[f64],
    join: impl Fn(&[String]) -> String,
) -> Result<String, String> {
    let f = parsed(format)?;
    let Some(spec) = real_spec(format, &f)? else {
        return Ok(f.prefix);
    };
    let parts: Vec<String> = xs
        .iter()
        .map(|&x| asy_number(&spec, &c_real(&spec, x), f.texify, SEPARATOR))
        .collect();
    Ok(format!("{}{}{}", f.prefix, join(&parts), f.tail))
}

/// A term after the first of a sum (`+2`, `-2`): its sign, `+` when it has none, and no
/// padding (the sign is what separates it from the term before).
fn term(s: &str) -> String {
    let s = s.trim_start();
    if s.starts_with(['-', '+']) {
        s.to_string()
    } else {
        format!("+{s}")
    }
}

fn quat_text(p: &[String]) -> String {
    format!("{}{}i{}j{}k", p[0], term(&p[1]), term(&p[2]), term(&p[3]))
}

fn format_int(format: &str, n: i64) -> Result<String, String> {
    let f = parsed(format)?;
    match &f.spec {
        None => Ok(f.prefix),
        Some(s) if "diuoxXc".contains(s.conversion) => {
            Ok(format!("{}{}{}", f.prefix, c_int(s, n), f.tail))
        }
        // An int where a real's conversion is asked: written as that real.
        Some(_) => components(format, &[n as f64], |p| p[0].clone()),
    }
}

fn set_digits(m: &mut dyn Runtime, n: i64) -> Result<(), RtError> {
    m.write_digits = match n {
        n if n < 0 => None,
        // Past 300 decimals no double has a digit left to round.
        n => Some(u32::try_from(n.min(300)).unwrap_or(300)),
    };
    Ok(())
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Formatting numbers", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        builtin!("string format(string format, real x)", "x through the C conversion in format (%f, %e, %g with flags, width and precision), as Asymptote's format: a fraction's trailing zeros dropped unless the spec has #, no sign on a number that is all zeros, and in TeX math ($…$) an exponent written ×10^{n}.", |f: Rc<str>, x: f64| components(&f, &[x], |p| p[0].clone())),
        builtin!("string format(string format, int n)", "n through the C conversion in format (%d, %i, %x, %o, %u, %c with flags, width and precision); a real's conversion (%f, %e, %g) writes n as that real.", |f: Rc<str>, n: i64| format_int(&f, n)),
        builtin!("string format(real x)", "x for a label, as Asymptote's format(x): four significant digits in TeX math, format(\"$%.4g$\", x).", |x: f64| components(DEFAULT_FORMAT, &[x], |p| p[0].clone())),
        builtin!("string format(string format, dual z)", "Each part of z through the conversion, written as DQ writes a dual (1.5+2ε).", |f: Rc<str>, z: Dual| components(&f, &[z.a, z.b], |p| format!("{}{}ε", p[0], term(&p[1])))),
        builtin!("string format(string format, quat q)", "Each part of q through the conversion, written as DQ writes a quat (1+0.5i-2j+0k).", |f: Rc<str>, q: Quat| components(&f, &[q.w, q.x, q.y, q.z], quat_text)),
        builtin!("string format(string format, dualquat Q)", "Each part of Q through the conversion, written as DQ writes a dualquat ((1+0i+0j+0k)+(0+0.5i+0j+0k)ε).", |f: Rc<str>, d: DualQuat| {
            let xs = [d.q.w, d.q.x, d.q.y, d.q.z, d.qo.w, d.qo.x, d.qo.y, d.qo.z];
            components(&f, &xs, |p| format!("({})+({})ε", quat_text(&p[..4]), quat_text(&p[4..])))
        }),
        builtin!("string format(string format, pair z)", "Each coordinate through the conversion: (x,y).", |f: Rc<str>, z: Vec2| components(&f, &[z.x, z.y], |p| format!("({},{})", p[0], p[1]))),
        builtin!("string format(string format, triple v)", "Each coordinate through the conversion: (x,y,z).", |f: Rc<str>, v: Vec3| components(&f, &[v.x, v.y, v.z], |p| format!("({},{},{})", p[0], p[1], p[2]))),
        builtin!("void digits(int n = -1)", "From now on write (and string) round every real they print to n decimal places, so that 1.1e-16 prints 0 (and a value that rounds to zero prints 0, not -0); digits() or a negative n prints every digit again.", m; |n: i64| set_digits(m, n)),
        builtin!("any __write_digits(any x, int digits)", "x with every real in it rounded to digits decimal places (write's digits=).", |x: Value, d: i64| {
            // A negative count rounds nothing, as digits(-1) does.
            match u32::try_from(d.min(300)) {
                Ok(d) => x.rounded(d),
                Err(_) => x,
            }
        }),
    ]
}
