//! The one number formatter: how `write`, `string`, `format` and every error message print a
//! real, and the sum notation of duals and quaternions built on it.

use std::fmt::{self, Write};

/// Appends a real the way the language prints it: the shortest decimal that reads back to
/// the same f64, without a decimal point when integral, in exponent form (`1e-20`, `1.5e+16`)
/// outside 1e-5 ≤ |x| < 1e16. Zero prints `0` whatever its sign (a sign on zero says nothing
/// to the reader); infinities print `inf`, `-inf`; a NaN prints `nan`, or `-nan` when its
/// sign bit is set.
pub fn write_real(out: &mut impl Write, x: f64) -> fmt::Result {
    if x == 0.0 {
        return out.write_char('0');
    }
    if !x.is_finite() {
        let sign = if x.is_sign_negative() { "-" } else { "" };
        let name = if x.is_nan() { "nan" } else { "inf" };
        return write!(out, "{sign}{name}");
    }
    if (1e-5..1e16).contains(&x.abs()) {
        return write!(out, "{x}");
    }
    let s = format!("{x:e}");
    match s.split_once('e') {
        Some((m, e)) if !e.starts_with('-') => write!(out, "{m}e+{e}"),
        _ => out.write_str(&s),
    }
}

/// Appends `x` as a signed term (`+2`, `-2`, `+0`, `+nan`, `-nan`) of the sum notation of
/// duals and quaternions: every term carries its sign.
pub fn write_term(out: &mut impl Write, x: f64) -> fmt::Result {
    // Zero prints unsigned, so it takes a `+` even when negative.
    if x == 0.0 || x.is_sign_positive() {
        out.write_char('+')?;
    }
    write_real(out, x)
}

/// A real as the language prints it (see [`write_real`]).
pub fn fmt_real(x: f64) -> String {
    let mut s = String::new();
    let _ = write_real(&mut s, x);
    s
}

/// `x` with `digits` decimals (`format(pi, 3)` is `3.142`). Exact zero prints unsigned and
/// infinities and NaN print as [`write_real`] does, so `format` and `write` agree on every
/// value they both show; a negative value that rounds to zero keeps its sign (`-0.00`).
pub fn fmt_fixed(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return fmt_real(x);
    }
    let x = if x == 0.0 { 0.0 } else { x };
    format!("{x:.digits$}")
}

/// The pair `(x,y)`.
pub fn write_pair(out: &mut impl Write, x: f64, y: f64) -> fmt::Result {
    out.write_char('(')?;
    write_real(out, x)?;
    out.write_char(',')?;
    write_real(out, y)?;
    out.write_char(')')
}

/// The triple `(x,y,z)`.
pub fn write_triple(out: &mut impl Write, x: f64, y: f64, z: f64) -> fmt::Result {
    out.write_char('(')?;
    write_real(out, x)?;
    out.write_char(',')?;
    write_real(out, y)?;
    out.write_char(',')?;
    write_real(out, z)?;
    out.write_char(')')
}

/// Appends a real the way Asymptote's `write` prints it: C++'s default stream format with
/// Asymptote's precision of 15 significant digits (`%.15g`): trailing zeros dropped, exponent
/// form (`1e+20`, `6.12323399573677e-17`) when the decimal exponent is below −4 or at least 15,
/// and a negative zero keeps its sign (`-0`), as `asy` prints them.
pub fn write_asy_real(out: &mut impl Write, x: f64) -> fmt::Result {
    const DIGITS: i32 = 15;
    if !x.is_finite() {
        let sign = if x.is_sign_negative() { "-" } else { "" };
        let name = if x.is_nan() { "nan" } else { "inf" };
        return write!(out, "{sign}{name}");
    }
    if x == 0.0 {
        return out.write_str(if x.is_sign_negative() { "-0" } else { "0" });
    }
    // The exponent after rounding to 15 digits decides the form, as `%g` does.
    let sci = format!("{x:.*e}", (DIGITS - 1) as usize);
    let (mantissa, exp) = sci.split_once('e').unwrap_or((sci.as_str(), "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if !(-4..DIGITS).contains(&exp) {
        let mantissa = trim_fraction(mantissa);
        let sign = if exp < 0 { '-' } else { '+' };
        write!(out, "{mantissa}e{sign}{:02}", exp.abs())
    } else {
        let fixed = format!("{x:.*}", (DIGITS - 1 - exp) as usize);
        out.write_str(trim_fraction(&fixed))
    }
}

/// `1.500` → `1.5`, `2.000` → `2`, `120` → `120`.
fn trim_fraction(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// A real as Asymptote prints it (see [`write_asy_real`]).
pub fn fmt_asy_real(x: f64) -> String {
    let mut s = String::new();
    let _ = write_asy_real(&mut s, x);
    s
}

/// A tuple `(x,y)` or `(x,y,z)` as Asymptote prints it.
pub fn write_asy_tuple(out: &mut impl Write, xs: &[f64]) -> fmt::Result {
    out.write_char('(')?;
    for (i, &x) in xs.iter().enumerate() {
        if i > 0 {
            out.write_char(',')?;
        }
        write_asy_real(out, x)?;
    }
    out.write_char(')')
}

/// `x` rounded to `digits` decimal places, for output that hides rounding noise
/// (`write(x, digits=4)`): a value that rounds to zero is `0` (not `-0`), and a value too
/// large to have that many decimals, or not finite, is left as it is.
pub fn round_to_decimals(x: f64, digits: u32) -> f64 {
    let scale = 10f64.powi(digits.min(300) as i32);
    let scaled = x * scale;
    // Beyond 2^52 a double has no fraction left to round.
    if !scaled.is_finite() || scaled.abs() >= 4.5e15 {
        return x;
    }
    let r = scaled.round() / scale;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// One C conversion (`%+08.3f`): its flags, width, precision and letter.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CSpec {
    pub left: bool,
    pub plus: bool,
    pub space: bool,
    pub alternate: bool,
    pub zero_pad: bool,
    pub width: usize,
    pub precision: Option<usize>,
    pub conversion: char,
}

/// A format string as Asymptote's `format` reads it: the text before the first conversion
/// (with `%%` made `%`), the conversion, and the text after it as it is.
#[derive(Clone, Debug, PartialEq)]
pub struct CFormat {
    pub prefix: String,
    pub spec: Option<CSpec>,
    pub tail: String,
    /// The prefix opens TeX math (an unescaped `$`): exponents are then written as TeX.
    pub texify: bool,
}

/// The longest width or precision a conversion may ask for (C's own limit is the memory).
pub const MAX_C_FIELD: usize = 1000;

impl CFormat {
    /// Parses `s`; an error says what is wrong with the conversion.
    pub fn parse(s: &str) -> Result<CFormat, String> {
        let mut prefix = String::new();
        let mut texify = false;
        let mut prev = '\0';
        let mut chars = s.char_indices().peekable();
        let mut start = None;
        while let Some((i, c)) = chars.next() {
            if c == '$' && prev != '\\' {
                texify = true;
            }
            prev = c;
            if c == '%' {
                if let Some(&(_, '%')) = chars.peek() {
                    chars.next();
                    prefix.push('%');
                    continue;
                }
                start = Some(i + 1);
                break;
            }
            prefix.push(c);
        }
        let Some(start) = start else {
            return Ok(CFormat {
                prefix,
                spec: None,
                tail: String::new(),
                texify,
            });
        };
        let rest = &s[start..];
        let mut spec = CSpec::default();
        let bytes = rest.as_bytes();
        let mut i = 0;
        while let Some(&b) = bytes.get(i) {
            match b {
                b'-' => spec.left = true,
                b'+' => spec.plus = true,
                b' ' => spec.space = true,
                b'#' => spec.alternate = true,
                b'0' => spec.zero_pad = true,
                _ => break,
            }
            i += 1;
        }
        let number = |i: &mut usize| -> Result<usize, String> {
            let begin = *i;
            while bytes.get(*i).is_some_and(u8::is_ascii_digit) {
                *i += 1;
            }
            let digits = &rest[begin..*i];
            // No digits is 0; digits past usize are as much too large as any above the limit.
            let n: usize = match digits.parse() {
                Ok(n) => n,
                Err(_) if digits.is_empty() => 0,
                Err(_) => usize::MAX,
            };
            if n > MAX_C_FIELD {
                return Err(format!(
                    "a width or precision of at most {MAX_C_FIELD}, not {digits}"
                ));
            }
            Ok(n)
        };
        spec.width = number(&mut i)?;
        if bytes.get(i) == Some(&b'.') {
            i += 1;
            spec.precision = Some(number(&mut i)?);
        }
        while bytes.get(i).is_some_and(|b| b"hlLqjzt".contains(b)) {
            i += 1;
        }
        match rest[i..].chars().next() {
            Some(c) if c.is_ascii_alphabetic() => spec.conversion = c,
            Some('*') => return Err("`*` widths are not supported".into()),
            Some(c) => return Err(format!("`{c}` is not a conversion")),
            None => return Err("the conversion letter is missing after `%`".into()),
        }
        let tail = rest[i + 1..].to_string();
        Ok(CFormat {
            prefix,
            spec: Some(spec),
            tail,
            texify,
        })
    }
}

/// Pads a converted number to the spec's width: spaces before it (after it for `-`), or
/// zeros after its sign for `0` when `zeros` allows.
fn pad(spec: &CSpec, sign: &str, digits: &str, zeros: bool) -> String {
    let len = sign.len() + digits.chars().count();
    let fill = spec.width.saturating_sub(len);
    if spec.left {
        format!("{sign}{digits}{}", " ".repeat(fill))
    } else if spec.zero_pad && zeros {
        format!("{sign}{}{digits}", "0".repeat(fill))
    } else {
        format!("{}{sign}{digits}", " ".repeat(fill))
    }
}

/// `3.141593e0` (Rust) as C writes it: `3.141593e+00`.
fn c_exponent(rust: &str, upper: bool) -> String {
    let (m, e) = rust.split_once('e').unwrap_or((rust, "0"));
    let e: i32 = e.parse().unwrap_or(0);
    let sign = if e < 0 { '-' } else { '+' };
    let letter = if upper { 'E' } else { 'e' };
    format!("{m}{letter}{sign}{:02}", e.abs())
}

/// Removes the trailing zeros of a fraction, and the point if nothing is left after it.
fn strip_zeros(s: &str) -> String {
    match s.split_once(['e', 'E']) {
        Some((m, e)) => {
            let letter = &s[m.len()..m.len() + 1];
            format!("{}{letter}{e}", trim_fraction(m))
        }
        None => trim_fraction(s).to_string(),
    }
}

/// `x` through the C conversion `spec` (`f F e E g G`), as `printf` writes it.
pub fn c_real(spec: &CSpec, x: f64) -> String {
    let upper = spec.conversion.is_ascii_uppercase();
    let sign = if x.is_sign_negative() {
        "-"
    } else if spec.plus {
        "+"
    } else if spec.space {
        " "
    } else {
        ""
    };
    if !x.is_finite() {
        let name = match (x.is_nan(), upper) {
            (true, false) => "nan",
            (true, true) => "NAN",
            (false, false) => "inf",
            (false, true) => "INF",
        };
        return pad(spec, sign, name, false);
    }
    let a = x.abs();
    let p = spec.precision.unwrap_or(6);
    let point = |s: String| {
        if spec.alternate && !s.contains('.') {
            match s.split_once(['e', 'E']) {
                Some((m, e)) => format!("{m}.{}{e}", &s[m.len()..m.len() + 1]),
                None => s + ".",
            }
        } else {
            s
        }
    };
    let digits = match spec.conversion.to_ascii_lowercase() {
        'f' => point(format!("{a:.p$}")),
        'e' => point(c_exponent(&format!("{a:.p$e}"), upper)),
        _ => {
            // %g: %e's exponent at precision P decides between %f and %e.
            let p = p.max(1);
            let e: i32 = format!("{a:.*e}", p - 1)
                .split_once('e')
                .and_then(|(_, e)| e.parse().ok())
                .unwrap_or(0);
            let s = if a != 0.0 && (e < -4 || e >= p as i32) {
                c_exponent(&format!("{a:.*e}", p - 1), upper)
            } else {
                format!("{a:.*}", (p as i32 - 1 - e).max(0) as usize)
            };
            if spec.alternate {
                point(s)
            } else {
                strip_zeros(&s)
            }
        }
    };
    pad(spec, sign, &digits, true)
}

/// `n` through the C conversion `spec` (`d i u o x X c`), as `printf` writes it (of the
/// 64-bit value: `%x` of -1 is `ffffffffffffffff`).
pub fn c_int(spec: &CSpec, n: i64) -> String {
    if spec.conversion == 'c' {
        let c = u32::try_from(n)
            .ok()
            .and_then(char::from_u32)
            .unwrap_or('\u{FFFD}');
        return pad(spec, "", &c.to_string(), false);
    }
    let (sign, mut digits) = match spec.conversion {
        'o' => ("", format!("{:o}", n as u64)),
        'x' => ("", format!("{:x}", n as u64)),
        'X' => ("", format!("{:X}", n as u64)),
        'u' => ("", (n as u64).to_string()),
        _ => {
            let sign = if n < 0 {
                "-"
            } else if spec.plus {
                "+"
            } else if spec.space {
                " "
            } else {
                ""
            };
            (sign, n.unsigned_abs().to_string())
        }
    };
    if let Some(p) = spec.precision {
        if digits.len() < p {
            digits = format!("{}{digits}", "0".repeat(p - digits.len()));
        }
    }
    if spec.alternate && n != 0 {
        match spec.conversion {
            'o' if !digits.starts_with('0') => digits.insert(0, '0'),
            'x' => digits.insert_str(0, "0x"),
            'X' => digits.insert_str(0, "0X"),
            _ => {}
        }
    }
    pad(spec, sign, &digits, spec.precision.is_none())
}

/// What Asymptote's `format` makes of a number `printf` wrote: a sign before a number that
/// is all zeros dropped (`-0.00` is `0`), the zeros that end a fraction dropped with a point
/// left bare (`2.50` is `2.5`, `1.00` is `1`) unless the spec has `#`, and, in TeX math, a
/// leading space made `\phantom{+}` and an exponent `separator10^{n}` (`1\!\times\!10^{-16}`).
pub fn asy_number(spec: &CSpec, printed: &str, texify: bool, separator: &str) -> String {
    const PHANTOM: &str = "\\phantom{+}";
    let mut out = String::new();
    let mut q = printed;
    if texify && q.starts_with(' ') {
        out.push_str(PHANTOM);
        q = &q[1..];
    }
    if let Some(rest) = q.strip_prefix(['-', '+']) {
        let number: String = rest
            .chars()
            .take_while(|c| c.is_ascii_digit() || *c == '.')
            .collect();
        if !number.chars().any(|c| c.is_ascii_digit() && c != '0') {
            q = rest;
            if (spec.plus || spec.space) && texify {
                out.push_str(PHANTOM);
            }
        }
    }
    let run = q
        .find(|c: char| !(c.is_whitespace() || c.is_ascii_digit() || "+-.".contains(c)))
        .unwrap_or(q.len());
    let (body, rest) = q.split_at(run);
    let stripped = body.contains('.') && !spec.alternate;
    let kept = if stripped { trim_fraction(body) } else { body };
    // A number that is all zeros loses its TeX exponent (`0`, not `0\times 10^{0}`).
    let zero = stripped && kept == "0";
    out.push_str(kept);
    let mut chars = rest.chars().peekable();
    while let Some(c) = chars.next() {
        if texify && (c == 'e' || c == 'E') && matches!(chars.peek(), Some('+') | Some('-')) {
            let negative = chars.next() == Some('-');
            let digits: String = chars.by_ref().take_while(|d| d.is_ascii_digit()).collect();
            let digits = digits.trim_start_matches('0');
            if !zero {
                out.push_str(separator);
                out.push_str("10^{");
                if negative {
                    out.push('-');
                }
                out.push_str(if digits.is_empty() { "0" } else { digits });
                out.push('}');
            }
            out.extend(chars.by_ref());
            break;
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_print_like_asymptote() {
        // Each expected string is what `asy` 2.85 prints for `write(x)`.
        assert_eq!(fmt_asy_real(std::f64::consts::PI), "3.14159265358979");
        assert_eq!(fmt_asy_real(1e20), "1e+20");
        assert_eq!(fmt_asy_real(-0.0), "-0");
        assert_eq!(fmt_asy_real(1.0 / 3.0), "0.333333333333333");
        assert_eq!(fmt_asy_real(0.1 + 0.2), "0.3");
        assert_eq!(fmt_asy_real(1e-5), "1e-05");
        assert_eq!(fmt_asy_real(0.125), "0.125");
        assert_eq!(fmt_asy_real(-0.46650635094611), "-0.46650635094611");
        assert_eq!(fmt_asy_real(6.123233995736766e-17), "6.12323399573677e-17");
        assert_eq!(fmt_asy_real(0.9659258262890683), "0.965925826289068");
        assert_eq!(fmt_asy_real(123456789012345.0), "123456789012345");
        assert_eq!(fmt_asy_real(1234567890123456.0), "1.23456789012346e+15");
        assert_eq!(fmt_asy_real(0.0001), "0.0001");
        // Rounding that carries into a new digit changes the exponent, as in `%g`.
        assert_eq!(fmt_asy_real(9.999999999999999e14), "1e+15");
        assert_eq!(fmt_asy_real(f64::NEG_INFINITY), "-inf");
        let mut s = String::new();
        write_asy_tuple(&mut s, &[0.0, -0.0, 1.0]).unwrap();
        assert_eq!(s, "(0,-0,1)");
    }

    #[test]
    fn reals_print_like_the_language() {
        assert_eq!(fmt_real(2.0), "2");
        assert_eq!(fmt_real(0.1), "0.1");
        assert_eq!(fmt_real(-0.5), "-0.5");
        assert_eq!(fmt_real(1e-20), "1e-20");
        assert_eq!(fmt_real(1.5e16), "1.5e+16");
        assert_eq!(fmt_real(1e-5), "0.00001");
        assert_eq!(fmt_real(9.999e15), "9999000000000000");
        assert_eq!(fmt_real(1.0 / 3.0), "0.3333333333333333");
        assert_eq!(fmt_real(-0.0), "0");
        assert_eq!(fmt_real(f64::INFINITY), "inf");
        assert_eq!(fmt_real(f64::NEG_INFINITY), "-inf");
        assert_eq!(fmt_real(f64::MIN_POSITIVE / 4.0), "5.562684646268003e-309");
    }

    fn fmt_term(x: f64) -> String {
        let mut s = String::new();
        write_term(&mut s, x).unwrap();
        s
    }

    #[test]
    fn nan_prints_with_its_sign() {
        let nan = f64::NAN;
        assert_eq!(fmt_real(nan), "nan");
        assert_eq!(fmt_real(-nan), "-nan");
        assert_eq!(fmt_term(nan), "+nan");
        assert_eq!(fmt_term(-nan), "-nan");
        assert_eq!(fmt_term(f64::INFINITY), "+inf");
        assert_eq!(fmt_term(-0.0), "+0");
        assert_eq!(fmt_term(-2.0), "-2");
    }

    #[test]
    fn fixed_decimals_agree_with_write_where_both_print() {
        assert_eq!(fmt_fixed(std::f64::consts::PI, 3), "3.142");
        assert_eq!(fmt_fixed(2.0, 0), "2");
        assert_eq!(fmt_fixed(-0.0, 2), "0.00");
        assert_eq!(fmt_fixed(-0.001, 2), "-0.00");
        assert_eq!(fmt_fixed(f64::NAN, 2), "nan");
        assert_eq!(fmt_fixed(-f64::NAN, 2), "-nan");
        assert_eq!(fmt_fixed(f64::NEG_INFINITY, 2), "-inf");
    }

    #[test]
    fn pairs_and_triples() {
        let mut s = String::new();
        write_pair(&mut s, 1.0, -0.0).unwrap();
        s.push(' ');
        write_triple(&mut s, 1e-20, f64::NAN, 3.0).unwrap();
        assert_eq!(s, "(1,0) (1e-20,nan,3)");
    }
}
