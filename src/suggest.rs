//! "Did you mean": the one rule the checker's errors and the REPL's `:help` share for the
//! known name closest to a misspelt one.
//!
//! Distance is the optimal string alignment distance over characters: an insertion, a deletion,
//! a substitution or a swap of two neighbours costs 1 (`sni` is one edit from `sin`). A name of
//! at most three characters may be one edit away, a longer one two. Among the closest, a name
//! that differs only in case wins (`x` → `X`), then one that starts in the same case (`nan` →
//! `tan`, not `Tan`), then the shorter, then the first in code-point order, so the answer never
//! depends on the order the candidates come in.

/// The candidate closest to `name`, if one is close enough to be a likely misspelling; never
/// `name` itself.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = if name.chars().count() <= 3 { 1 } else { 2 };
    let folded = name.to_lowercase();
    let initial_case = |s: &str| s.chars().next().map(char::is_uppercase);
    // Edits, then: not the same letters, not the same initial case, the length.
    type Rank = (usize, bool, bool, usize);
    let mut best: Option<(Rank, &'a str)> = None;
    for c in candidates {
        let Some(d) = distance_within(name, c, limit) else {
            continue;
        };
        if d == 0 {
            continue;
        }
        let key = (
            d,
            c.to_lowercase() != folded,
            initial_case(c) != initial_case(name),
            c.len(),
        );
        if best.is_none_or(|(bk, bc)| (key, c) < (bk, bc)) {
            best = Some((key, c));
        }
    }
    best.map(|(_, c)| c)
}

/// The optimal string alignment distance of `a` and `b` if it is at most `limit`. Only the band
/// of the table within `limit` of its diagonal can hold such a distance, so only it is
/// computed: two long names (a script can make them a megabyte long) cost their length times
/// the band, not the product of their lengths.
pub fn distance_within(a: &str, b: &str, limit: usize) -> Option<usize> {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > limit {
        return None;
    }
    // Beyond the band: more than `limit` whatever follows.
    let far = limit + 1;
    let width = 2 * limit + 1;
    // row[k] is the distance of a[..i] and b[..j] for j = i + k − limit; a swap reaches back
    // two rows to the same k.
    let column = |i: usize, k: usize| (i + k).checked_sub(limit).filter(|&j| j <= b.len());
    let mut before: Vec<usize> = vec![far; width];
    let mut row: Vec<usize> = (0..width).map(|k| column(0, k).unwrap_or(far)).collect();
    for (i, ca) in a.iter().enumerate().map(|(i, c)| (i + 1, c)) {
        let mut next = vec![far; width];
        for k in 0..width {
            let Some(j) = column(i, k) else { continue };
            next[k] = if j == 0 {
                i
            } else {
                let replace = row[k] + usize::from(*ca != b[j - 1]);
                let delete = row.get(k + 1).map_or(far, |d| d + 1);
                let insert = k.checked_sub(1).map_or(far, |l| next[l] + 1);
                let swap = if i > 1 && j > 1 && *ca == b[j - 2] && a[i - 2] == b[j - 1] {
                    before[k] + 1
                } else {
                    far
                };
                replace.min(delete).min(insert).min(swap).min(far)
            };
        }
        before = std::mem::replace(&mut row, next);
    }
    let d = row[b.len() + limit - a.len()];
    (d <= limit).then_some(d)
}

#[cfg(test)]
mod tests {
    use super::{closest, distance_within};

    /// The whole table, the reference.
    fn distance(a: &str, b: &str) -> usize {
        let a: Vec<char> = a.chars().collect();
        let b: Vec<char> = b.chars().collect();
        let mut d = vec![vec![0; b.len() + 1]; a.len() + 1];
        for (i, row) in d.iter_mut().enumerate() {
            row[0] = i;
        }
        for (j, cell) in d[0].iter_mut().enumerate() {
            *cell = j;
        }
        for i in 1..=a.len() {
            for j in 1..=b.len() {
                let mut v = (d[i - 1][j - 1] + usize::from(a[i - 1] != b[j - 1]))
                    .min(d[i - 1][j] + 1)
                    .min(d[i][j - 1] + 1);
                if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                    v = v.min(d[i - 2][j - 2] + 1);
                }
                d[i][j] = v;
            }
        }
        d[a.len()][b.len()]
    }

    /// Every string over {a, b, Θ} of at most `n` characters.
    fn words(n: usize) -> Vec<String> {
        let mut all = vec![String::new()];
        let mut last = vec![String::new()];
        for _ in 0..n {
            last = last
                .iter()
                .flat_map(|w| ['a', 'b', 'Θ'].map(|c| format!("{w}{c}")))
                .collect();
            all.extend(last.iter().cloned());
        }
        all
    }

    #[test]
    fn the_band_agrees_with_the_whole_table() {
        let words = words(4);
        for a in &words {
            for b in &words {
                let d = distance(a, b);
                for limit in 0..=3 {
                    let expected = (d <= limit).then_some(d);
                    assert_eq!(
                        distance_within(a, b, limit),
                        expected,
                        "{a:?} {b:?} {limit}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_swap_of_neighbours_is_one_edit() {
        assert_eq!(distance("sni", "sin"), 1);
        assert_eq!(distance("motr", "motor"), 1);
        assert_eq!(distance("Θ", "Λ"), 1);
        assert_eq!(distance("", "abc"), 3);
        assert_eq!(distance("ab", "ba"), 1);
        assert_eq!(distance("abc", "ca"), 3);
    }

    #[test]
    fn ties_go_to_the_same_letters_then_the_same_initial_case_then_the_shorter() {
        let names = ["sin", "sinh", "asin", "E", "X", "i", "j", "Tan", "tan"];
        assert_eq!(closest("nan", names), Some("tan"));
        assert_eq!(closest("sni", names), Some("sin"));
        assert_eq!(closest("x", names), Some("X"));
        assert_eq!(closest("q", names), Some("i"));
        assert_eq!(closest("Q", names), Some("E"));
        // The order of the candidates does not matter.
        let mut reversed = names;
        reversed.reverse();
        assert_eq!(closest("q", reversed), Some("i"));
        assert_eq!(closest("sinhh", reversed), Some("sinh"));
        assert_eq!(closest("sin", ["sin"]), None);
        assert_eq!(closest("zzzz", names), None);
    }

    #[test]
    fn long_names_cost_their_length() {
        // The whole table of two 200,000-character names has 4·10¹⁰ cells.
        let a = "y".repeat(200_000);
        let b = format!("{}z", "y".repeat(199_999));
        let start = std::time::Instant::now();
        assert_eq!(distance_within(&a, &b, 2), Some(1));
        assert_eq!(distance_within(&a, &"x".repeat(200_000), 2), None);
        assert!(start.elapsed() < std::time::Duration::from_secs(5));
    }
}
