//! Asymptote's array functions: generic ones (`T[] reverse(T[] a)`, bound per call by the
//! checker, src/check/generic.rs) and those of the ordered types int, real and string.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::Builtin;
use crate::runtime::{RtError, Runtime};
use crate::span::Span;
use crate::value::{Array, Value};
use std::cmp::Ordering;

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Arrays", table())]
}

/// A copy of `v` as Asymptote's `copy` makes it: arrays inside arrays copied too.
fn deep_copy(m: &mut dyn Runtime, v: &Value) -> Result<Value, RtError> {
    match v {
        Value::Array(a) => {
            let items = a.borrow();
            m.check_array_len(items.len())?;
            let copied = items
                .iter()
                .map(|x| deep_copy(m, x))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(Value::array(copied))
        }
        other => Ok(other.clone()),
    }
}

/// The order of two values of an ordered type (int, real, string); `None` for NaN.
fn order(a: &Value, b: &Value) -> Result<Option<Ordering>, RtError> {
    match (a, b) {
        (Value::Int(x), Value::Int(y)) => Ok(Some(x.cmp(y))),
        (Value::Str(x), Value::Str(y)) => Ok(Some(x.cmp(y))),
        _ => match (a.as_real(), b.as_real()) {
            (Some(x), Some(y)) => Ok(x.partial_cmp(&y)),
            _ => Err(RtError::new(
                "internal error: an ordered built-in got a value with no order",
            )),
        },
    }
}

fn less_than(a: &Value, b: &Value) -> Result<bool, RtError> {
    Ok(order(a, b)? == Some(Ordering::Less))
}

/// A comparison of two elements that may call the script (and so fail).
type Less<'a> = dyn FnMut(&mut dyn Runtime, &Value, &Value) -> Result<bool, RtError> + 'a;

/// A stable merge sort whose comparison may fail (a script's `less` may stop with an error)
/// and need not be a total order (Rust's own sorts may panic on one that is not). Each
/// comparison is charged to the step budget.
fn merge_sort(
    m: &mut dyn Runtime,
    items: Vec<Value>,
    less: &mut Less,
) -> Result<Vec<Value>, RtError> {
    let n = items.len();
    let mut src = items;
    let mut dst: Vec<Value> = Vec::with_capacity(n);
    let mut width = 1;
    while width < n {
        dst.clear();
        let mut start = 0;
        while start < n {
            let mid = (start + width).min(n);
            let end = (start + 2 * width).min(n);
            let (mut i, mut j) = (start, mid);
            while i < mid && j < end {
                m.charge(1)?;
                // Take from the right only when it is strictly less: equal keys keep order.
                if less(m, &src[j], &src[i])? {
                    dst.push(src[j].clone());
                    j += 1;
                } else {
                    dst.push(src[i].clone());
                    i += 1;
                }
            }
            dst.extend_from_slice(&src[i..mid]);
            dst.extend_from_slice(&src[j..end]);
            start = end;
        }
        std::mem::swap(&mut src, &mut dst);
        width *= 2;
    }
    Ok(src)
}

fn sort_ordered(m: &mut dyn Runtime, a: &Array) -> Result<Value, RtError> {
    let items = a.borrow().clone();
    m.check_array_len(items.len())?;
    let sorted = merge_sort(m, items, &mut |_, x, y| less_than(x, y))?;
    Ok(Value::array(sorted))
}

/// Asymptote's `search`: in a sorted array, the index of the last element ≤ key, −1 if key
/// is below the first (by bisection).
fn search_sorted(
    m: &mut dyn Runtime,
    a: &Array,
    key: &Value,
    less: &mut Less,
) -> Result<Value, RtError> {
    let items = a.borrow().clone();
    // The first index whose element is greater than key.
    let (mut lo, mut hi) = (0, items.len());
    while lo < hi {
        m.charge(1)?;
        let mid = lo + (hi - lo) / 2;
        if less(m, key, &items[mid])? {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    Ok(Value::Int(lo as i64 - 1))
}

/// The extreme element of a non-empty array of an ordered type: the first of the greatest
/// (`want` = Greater) or of the smallest (Less).
fn extreme(name: &str, a: &Array, want: Ordering) -> Result<Value, RtError> {
    let items = a.borrow();
    let mut best = items
        .first()
        .ok_or_else(|| RtError::new(format!("{name} of an empty array")))?;
    for v in items.iter().skip(1) {
        if order(v, best)? == Some(want) {
            best = v;
        }
    }
    Ok(best.clone())
}

/// Calls a script's comparison function.
fn call_less(m: &mut dyn Runtime, f: &Value, a: &Value, b: &Value) -> Result<bool, RtError> {
    match m.call_value(f, &[a.clone(), b.clone()], Span::default())? {
        Value::Bool(b) => Ok(b),
        _ => Err(RtError::new(
            "internal error: a comparison returned no bool",
        )),
    }
}

fn concat_all(m: &mut dyn Runtime, arrays: &[&Array]) -> Result<Value, RtError> {
    let len = arrays.iter().map(|a| a.borrow().len()).sum();
    m.check_array_len(len)?;
    let mut out = Vec::with_capacity(len);
    for a in arrays {
        out.extend(a.borrow().iter().cloned());
    }
    Ok(Value::array(out))
}

/// `a[start:end]` (`end` none: to the end): a copy, with the bounds cut to the array as in
/// Asymptote; a negative bound or an end before the start is an error.
fn slice_of(
    m: &mut dyn Runtime,
    a: &Array,
    start: i64,
    end: Option<i64>,
) -> Result<Value, RtError> {
    let items = a.borrow();
    let len = items.len();
    let bound = |i: i64| {
        usize::try_from(i)
            .map(|i| i.min(len))
            .map_err(|_| RtError::new(format!("the slice bound {i} is negative")))
    };
    let from = bound(start)?;
    let to = match end {
        Some(e) if e < start => {
            return Err(RtError::new(format!(
                "the slice [{start}:{e}] ends before it begins"
            )))
        }
        Some(e) => bound(e)?,
        None => len,
    };
    let part = &items[from..to.max(from)];
    m.check_array_len(part.len())?;
    Ok(Value::array(part.to_vec()))
}

fn table() -> Vec<Builtin> {
    vec![
        builtin!("T[] __slice(T[] a, int start, int end)", "a[start:end]", m; |a: Array, start: i64, end: i64| {
            slice_of(m, &a, start, Some(end))
        }),
        builtin!("T[] __slice_from(T[] a, int start)", "a[start:]", m; |a: Array, start: i64| {
            slice_of(m, &a, start, None)
        }),
        builtin!("T[] reverse(T[] a)", "The elements of a in reverse order (a new array).", m; |a: Array| {
            let items = a.borrow();
            m.check_array_len(items.len())?;
            Ok::<_, RtError>(Value::array(items.iter().rev().cloned().collect()))
        }),
        builtin!("T[] copy(T[] a)", "A copy of a; arrays inside it are copied too, as in Asymptote.", m; |a: Value| {
            deep_copy(m, &a)
        }),
        builtin!("T[] concat(T[] a, T[] b)", "The elements of a, then those of b (a new array).", m; |a: Array, b: Array| {
            concat_all(m, &[&a, &b])
        }),
        builtin!("T[] concat(T[] a, T[] b, T[] c)", "The elements of a, b and c in turn (a new array).", m; |a: Array, b: Array, c: Array| {
            concat_all(m, &[&a, &b, &c])
        }),
        builtin!("T[] array(int n, T value)", "An array of n copies of value (arrays copied, as by copy).", m; |n: i64, value: Value| {
            let len = usize::try_from(n).map_err(|_| RtError::new(format!("array({n}, …): the length must be ≥ 0")))?;
            m.check_array_len(len)?;
            let items = (0..len).map(|_| deep_copy(m, &value)).collect::<Result<Vec<_>, _>>()?;
            Ok::<_, RtError>(Value::array(items))
        }),
        builtin!("T[] sequence(T f(int), int n)", "The array {f(0), f(1), …, f(n−1)}.", m; |f: Value, n: i64| {
            let len = usize::try_from(n).map_err(|_| RtError::new(format!("sequence(f, {n}): the length must be ≥ 0")))?;
            m.check_array_len(len)?;
            let items = (0..n).map(|i| m.call_value(&f, &[Value::Int(i)], Span::default())).collect::<Result<Vec<_>, _>>()?;
            Ok::<_, RtError>(Value::array(items))
        }),
        builtin!("T[] map(T f(T), T[] a)", "The array {f(a[0]), f(a[1]), …}.", m; |f: Value, a: Array| {
            let items = a.borrow().clone();
            m.check_array_len(items.len())?;
            let out = items.iter().map(|x| m.call_value(&f, std::slice::from_ref(x), Span::default())).collect::<Result<Vec<_>, _>>()?;
            Ok::<_, RtError>(Value::array(out))
        }),
        builtin!("int find(bool[] a, int n = 1)", "The index of the n-th true element of a (counted from the end for negative n), or −1.", m; |a: Array, n: i64| {
            let items = a.borrow();
            m.charge(items.len() as u64)?;
            let trues = |i: &usize| matches!(items[*i], Value::Bool(true));
            let found = match usize::try_from(n.unsigned_abs()) {
                Ok(0) | Err(_) => None,
                Ok(k) if n > 0 => (0..items.len()).filter(trues).nth(k - 1),
                Ok(k) => (0..items.len()).rev().filter(trues).nth(k - 1),
            };
            Ok::<_, RtError>(found.map_or(-1, |i| i as i64))
        }),
        builtin!("T[] sort(T[] a, bool less(T, T))", "The elements of a in the order of less (a stable sort; a new array).", m; |a: Array, f: Value| {
            let items = a.borrow().clone();
            m.check_array_len(items.len())?;
            let sorted = merge_sort(m, items, &mut |m, x, y| call_less(m, &f, x, y))?;
            Ok::<_, RtError>(Value::array(sorted))
        }),
        builtin!("int search(T[] a, T key, bool less(T, T))", "In a sorted by less, the index of the last element not above key; −1 if key is below a[0].", m; |a: Array, key: Value, f: Value| {
            search_sorted(m, &a, &key, &mut |m, x, y| call_less(m, &f, x, y))
        }),
        builtin!("int[] sort(int[] a)", "The elements of a in increasing order (a new array).", m; |a: Array| sort_ordered(m, &a)),
        builtin!("real[] sort(real[] a)", "The elements of a in increasing order (a new array).", m; |a: Array| sort_ordered(m, &a)),
        builtin!("string[] sort(string[] a)", "The elements of a in increasing order (a new array).", m; |a: Array| sort_ordered(m, &a)),
        builtin!("int search(int[] a, int key)", "In a sorted a, the index of the last element ≤ key; −1 if key < a[0].", m; |a: Array, key: Value| {
            search_sorted(m, &a, &key, &mut |_, x, y| less_than(x, y))
        }),
        builtin!("int search(real[] a, real key)", "In a sorted a, the index of the last element ≤ key; −1 if key < a[0].", m; |a: Array, key: Value| {
            search_sorted(m, &a, &key, &mut |_, x, y| less_than(x, y))
        }),
        builtin!("int search(string[] a, string key)", "In a sorted a, the index of the last element ≤ key; −1 if key < a[0].", m; |a: Array, key: Value| {
            search_sorted(m, &a, &key, &mut |_, x, y| less_than(x, y))
        }),
        builtin!("int max(int[] a)", "The largest element of a non-empty array.", m; |a: Array| {
            m.charge(a.borrow().len() as u64)?;
            extreme("max", &a, Ordering::Greater)
        }),
        builtin!("int min(int[] a)", "The smallest element of a non-empty array.", m; |a: Array| {
            m.charge(a.borrow().len() as u64)?;
            extreme("min", &a, Ordering::Less)
        }),
        builtin!("string max(string[] a)", "The last element of a non-empty array in alphabetical order.", m; |a: Array| {
            m.charge(a.borrow().len() as u64)?;
            extreme("max", &a, Ordering::Greater)
        }),
        builtin!("string min(string[] a)", "The first element of a non-empty array in alphabetical order.", m; |a: Array| {
            m.charge(a.borrow().len() as u64)?;
            extreme("min", &a, Ordering::Less)
        }),
    ]
}
