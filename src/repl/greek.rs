//! Greek letters typed by their TeX names: `\Theta` then Tab gives `Θ`, as in Julia's REPL.
//! `\epsilon` (and `\eps`) give `ε`, the dual unit DQ writes, where TeX's `\epsilon` is the
//! lunate ϵ; the other names are TeX's.

use crate::render::tex::GREEK;

/// The letter a name stands for.
fn letter(name: &str) -> Option<char> {
    match name {
        "epsilon" | "eps" => Some('ε'),
        _ => GREEK.iter().find(|(n, _)| *n == name).map(|&(_, c)| c),
    }
}

/// What Tab offers for a `\name` that ends at `pos`, where `start` is where the name begins
/// (after the backslash): the offset the completion replaces from and the candidates. A whole
/// name becomes its letter; a prefix offers the names it begins (`\The` → `\Theta`, `\theta`
/// is another case). `None` when no backslash comes before the name.
pub fn complete(line: &str, start: usize, pos: usize) -> Option<(usize, Vec<String>)> {
    // A backslash is one byte: just before the name it starts at `start - 1`.
    let slash = line[..start].ends_with('\\').then(|| start - 1)?;
    let name = &line[start..pos];
    if let Some(c) = letter(name) {
        return Some((slash, vec![c.to_string()]));
    }
    let mut names: Vec<String> = GREEK
        .iter()
        .map(|(n, _)| *n)
        .chain(["eps"])
        .filter(|n| n.starts_with(name))
        .map(|n| format!("\\{n}"))
        .collect();
    names.sort();
    Some((slash, names))
}

#[cfg(test)]
mod tests {
    use super::complete;

    fn at_end(line: &str) -> Option<(usize, Vec<String>)> {
        let start = line.rfind('\\').map_or(line.len(), |s| s + 1);
        complete(line, start, line.len())
    }

    #[test]
    fn a_whole_name_becomes_its_letter() {
        assert_eq!(at_end("dual \\Theta"), Some((5, vec!["Θ".to_string()])));
        assert_eq!(at_end("2\\epsilon"), Some((1, vec!["ε".to_string()])));
        assert_eq!(at_end("\\eps"), Some((0, vec!["ε".to_string()])));
        assert_eq!(at_end("\\varepsilon"), Some((0, vec!["ε".to_string()])));
        assert_eq!(at_end("\\Lambda"), Some((0, vec!["Λ".to_string()])));
    }

    #[test]
    fn a_prefix_offers_the_names_it_begins() {
        let (from, names) = at_end("x = \\Th").unwrap();
        assert_eq!(from, 4);
        assert_eq!(names, vec!["\\Theta"]);
        let (_, names) = at_end("\\va").unwrap();
        assert!(names.contains(&"\\varepsilon".to_string()), "{names:?}");
        assert!(at_end("\\zz").unwrap().1.is_empty());
        // No backslash: not a Greek name; a character of two bytes before it is no backslash.
        assert_eq!(complete("Theta", 0, 5), None);
        assert_eq!(complete("x°", 3, 3), None);
    }
}
