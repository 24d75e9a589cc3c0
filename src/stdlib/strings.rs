//! Asymptote's string functions: `length`, `find`, `rfind`, `substr`, `insert`, `erase`,
//! `reverse`, `replace`, `split`, `upcase`, `downcase`, `ascii`. Positions and lengths count
//! characters (Unicode scalar values), where Asymptote counts bytes: the same for ASCII text,
//! and `length("Θ")` is 1. Positions out of range give what Asymptote gives (`substr` past
//! the end is empty, `find` from a negative position finds nothing), not an error.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::Builtin;
use crate::eval::{Machine, RtError};
use crate::value::Value;
use std::rc::Rc;

/// The byte offset of character `i` of `s` (its length for `i` = the number of characters),
/// or `None` past the end.
fn byte_at(s: &str, i: usize) -> Option<usize> {
    s.char_indices()
        .map(|(b, _)| b)
        .chain(std::iter::once(s.len()))
        .nth(i)
}

/// The character index of byte offset `b` (a character boundary) of `s`.
fn char_index(s: &str, b: usize) -> i64 {
    s[..b].chars().count() as i64
}

/// A position given by the script, as a character index within `s` (its end included).
fn position(s: &str, pos: i64) -> Option<usize> {
    usize::try_from(pos).ok().and_then(|p| byte_at(s, p))
}

/// Characters from byte offset `from`: `n` of them, or the rest when `n` < 0.
fn span_end(s: &str, from: usize, n: i64) -> usize {
    match usize::try_from(n) {
        Ok(n) => byte_at(&s[from..], n).map_or(s.len(), |b| from + b),
        Err(_) => s.len(),
    }
}

fn text(m: &mut Machine, s: String) -> Result<Value, RtError> {
    m.check_text_len(s.len())?;
    Ok(Value::string(s))
}

fn find(s: &str, t: &str, pos: i64) -> i64 {
    position(s, pos)
        .and_then(|from| s[from..].find(t).map(|b| char_index(s, from + b)))
        .unwrap_or(-1)
}

fn rfind(s: &str, t: &str, pos: i64) -> i64 {
    // Asymptote reads a negative position as the end.
    let last = usize::try_from(pos).ok().and_then(|p| byte_at(s, p));
    let limit = last.map_or(s.len(), |b| (b + t.len()).min(s.len()));
    let limit = (0..=limit)
        .rev()
        .find(|&b| s.is_char_boundary(b))
        .unwrap_or(0);
    s[..limit].rfind(t).map_or(-1, |b| char_index(s, b))
}

fn split(m: &mut Machine, s: &str, delimiter: &str) -> Result<Value, RtError> {
    let parts: Vec<&str> = if delimiter.is_empty() {
        s.split_whitespace().collect()
    } else {
        s.split(delimiter).collect()
    };
    m.check_array_len(parts.len())?;
    m.check_text_len(s.len())?;
    Ok(Value::array(parts.into_iter().map(Value::string).collect()))
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Strings", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        builtin!("int length(string s)", "The number of characters of s (Asymptote counts bytes: the same for ASCII).", m; |s: Rc<str>| {
            m.check_text_len(s.len()).map(|()| s.chars().count() as i64)
        }),
        builtin!("int find(string s, string t, int pos = 0)", "The position of the first t in s at or after pos, or −1.", m; |s: Rc<str>, t: Rc<str>, pos: i64| {
            m.check_text_len(s.len()).map(|()| find(&s, &t, pos))
        }),
        builtin!("int rfind(string s, string t, int pos = -1)", "The position of the last t in s that starts at or before pos (−1: the end), or −1.", m; |s: Rc<str>, t: Rc<str>, pos: i64| {
            m.check_text_len(s.len()).map(|()| rfind(&s, &t, pos))
        }),
        builtin!("string substr(string s, int pos, int n = -1)", "The n characters of s from pos (all the rest for n < 0; empty past the end).", m; |s: Rc<str>, pos: i64, n: i64| {
            let piece = position(&s, pos).map_or("", |from| &s[from..span_end(&s, from, n)]);
            text(m, piece.to_string())
        }),
        builtin!("string insert(string s, int pos, string t)", "s with t inserted before position pos (s itself for a pos outside it).", m; |s: Rc<str>, pos: i64, t: Rc<str>| {
            let out = match position(&s, pos) {
                Some(at) => format!("{}{t}{}", &s[..at], &s[at..]),
                None => s.to_string(),
            };
            text(m, out)
        }),
        builtin!("string erase(string s, int pos, int n)", "s without its n characters from pos (all the rest for n < 0).", m; |s: Rc<str>, pos: i64, n: i64| {
            let out = match position(&s, pos) {
                Some(from) => format!("{}{}", &s[..from], &s[span_end(&s, from, n)..]),
                None => s.to_string(),
            };
            text(m, out)
        }),
        builtin!("string reverse(string s)", "The characters of s in reverse order.", m; |s: Rc<str>| {
            text(m, s.chars().rev().collect())
        }),
        builtin!("string replace(string s, string before, string after)", "s with every before replaced by after (s itself for an empty before).", m; |s: Rc<str>, before: Rc<str>, after: Rc<str>| {
            if before.is_empty() {
                return text(m, s.to_string());
            }
            let count = s.matches(&*before).count();
            let len = s.len() - count * before.len() + count.saturating_mul(after.len());
            m.check_text_len(len)?;
            text(m, s.replace(&*before, &after))
        }),
        builtin!("string[] split(string s, string delimiter = \"\")", "The pieces of s between delimiters (empty pieces kept); with no delimiter, the words between runs of white space.", m; |s: Rc<str>, d: Rc<str>| {
            split(m, &s, &d)
        }),
        builtin!("string upcase(string s)", "s in capitals.", m; |s: Rc<str>| text(m, s.to_uppercase())),
        builtin!("string downcase(string s)", "s in small letters.", m; |s: Rc<str>| text(m, s.to_lowercase())),
        builtin!("int ascii(string s)", "The code of the first character of s (its Unicode code point), or −1 for the empty string.", |s: Rc<str>| {
            s.chars().next().map_or(-1, |c| i64::from(u32::from(c)))
        }),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn find_and_rfind_count_characters_as_asymptote_counts_ascii_bytes() {
        // The values asy 2.85 prints for these calls.
        assert_eq!(find("abcabc", "c", 0), 2);
        assert_eq!(find("abcabc", "c", 3), 5);
        assert_eq!(find("abc", "z", 0), -1);
        assert_eq!(find("abc", "", 0), 0);
        assert_eq!(find("abc", "", 3), 3);
        assert_eq!(find("abc", "", 5), -1);
        assert_eq!(find("abc", "b", -5), -1);
        assert_eq!(rfind("abcabc", "c", -1), 5);
        assert_eq!(rfind("abcabc", "c", 4), 2);
        assert_eq!(rfind("abcabc", "c", -5), 5);
        assert_eq!(rfind("abc", "z", -1), -1);
        assert_eq!(rfind("abc", "", -1), 3);
        // Characters, not bytes.
        assert_eq!(find("ΘΛΘ", "Θ", 1), 2);
        assert_eq!(rfind("ΘΛΘ", "Λ", -1), 1);
        assert_eq!(rfind("ΘΛΘ", "Θ", 1), 0);
    }

    #[test]
    fn spans_stop_at_the_end() {
        let s = "hello";
        let sub = |pos: i64, n: i64| position(s, pos).map_or("", |f| &s[f..span_end(s, f, n)]);
        assert_eq!(sub(1, 3), "ell");
        assert_eq!(sub(2, -1), "llo");
        assert_eq!(sub(4, 10), "o");
        assert_eq!(sub(9, 2), "");
        assert_eq!(sub(-2, 3), "");
        let g = "αβγδ";
        assert_eq!(
            &g[position(g, 1).unwrap()..span_end(g, position(g, 1).unwrap(), 2)],
            "βγ"
        );
    }
}
