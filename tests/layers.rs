//! The layers of the crate stay acyclic: every `crate::…` path in src/ (outside comments and
//! test code) names a module of the same layer or one below, in the order `src/lib.rs`'s
//! module doc gives, and the modules' imports form no cycle.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The layers, lowest first; the same order as `src/lib.rs` writes down. `<root>` stands for
/// the crate root's re-exports (`crate::Interpreter`, `crate::Value`, …).
const LAYERS: &[(&str, &[&str])] = &[
    (
        "foundations",
        &[
            "algebra",
            "span",
            "guard",
            "metered",
            "dialect",
            "files",
            "progress",
            "stdout",
            "deep_drop",
            "diagnostic",
            "suggest",
        ],
    ),
    ("vocabulary", &["types", "operator"]),
    ("pictures", &["render"]),
    ("values", &["value", "signature", "ops"]),
    ("syntax", &["syntax"]),
    ("runtime", &["runtime"]),
    ("checker", &["check"]),
    ("evaluator and library", &["eval", "stdlib"]),
    ("hosts", &["interpreter", "repl", "lsp", "fmt", "<root>"]),
];

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|(_, ms)| ms.contains(&module))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("read src/")
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The module a file of src/ belongs to: its first path component (`<root>` for lib.rs).
fn module_of(src: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(src).expect("a file under src/");
    let first = rel
        .components()
        .next()
        .expect("a path component")
        .as_os_str()
        .to_string_lossy()
        .into_owned();
    match first.strip_suffix(".rs") {
        Some("lib") => "<root>".to_string(),
        Some(m) => m.to_string(),
        None => first,
    }
}

/// The modules a source text names through `crate::`, with the line of each: comments are
/// left out, and so is everything from a `#[cfg(test)]` on (the test modules at the end of a
/// file may drive the whole interpreter).
fn references(text: &str) -> Vec<(String, usize)> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        if code.trim_start().starts_with("#[cfg(test)]") {
            break;
        }
        let mut rest = code;
        while let Some(i) = rest.find("crate::") {
            let preceded = rest[..i]
                .chars()
                .next_back()
                .is_some_and(|c| c.is_alphanumeric() || c == '_');
            rest = &rest[i + "crate::".len()..];
            if preceded {
                continue;
            }
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if name.starts_with(|c: char| c.is_uppercase()) {
                out.push(("<root>".to_string(), n + 1));
            } else if let Some(group) = rest.strip_prefix('{') {
                // `use crate::{a::X, b::Y}`: each item's first segment.
                let group = group.split('}').next().unwrap_or("");
                for item in group.split(',') {
                    let item = item.trim();
                    let first: String = item
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect();
                    if first.starts_with(|c: char| c.is_uppercase()) {
                        out.push(("<root>".to_string(), n + 1));
                    } else if !first.is_empty() {
                        out.push((first, n + 1));
                    }
                }
            } else if !name.is_empty() {
                out.push((name, n + 1));
            }
        }
    }
    out
}

/// Every module's imports of other modules, and the violations of the layer order.
fn scan() -> (BTreeMap<String, BTreeSet<String>>, Vec<String>) {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut bad = Vec::new();
    for file in files {
        // The binary is a host of the library, above every layer; test files are test code.
        if file == src.join("main.rs") || file.file_name().is_some_and(|n| n == "tests.rs") {
            continue;
        }
        let module = module_of(&src, &file);
        let Some(own) = layer_of(&module) else {
            bad.push(format!(
                "{}: module `{module}` has no layer: add it to LAYERS here and to src/lib.rs",
                file.display()
            ));
            continue;
        };
        let text = std::fs::read_to_string(&file).expect("read a source file");
        for (used, line) in references(&text) {
            if used == module {
                continue;
            }
            match layer_of(&used) {
                None => bad.push(format!(
                    "{}:{line}: `crate::{used}` is no module with a layer",
                    file.display()
                )),
                Some(l) if l > own => bad.push(format!(
                    "{}:{line}: `{module}` ({}) imports `{used}` ({}), a higher layer",
                    file.display(),
                    LAYERS[own].0,
                    LAYERS[l].0
                )),
                Some(_) => {}
            }
            graph.entry(module.clone()).or_default().insert(used);
        }
    }
    (graph, bad)
}

/// A cycle of the graph, if it has one.
fn cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        m: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = path.iter().position(|p| p == m) {
            let mut c = path[i..].to_vec();
            c.push(m.to_string());
            return Some(c);
        }
        if done.contains(m) {
            return None;
        }
        path.push(m.to_string());
        for next in graph.get(m).into_iter().flatten() {
            if let Some(c) = visit(next, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(m.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|m| visit(m, graph, &mut Vec::new(), &mut done))
}

#[test]
fn every_import_goes_to_the_same_layer_or_below() {
    let (_, bad) = scan();
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn the_modules_import_each_other_in_no_cycle() {
    let (graph, _) = scan();
    assert_eq!(cycle(&graph), None);
}

#[test]
fn values_the_ir_and_the_checker_import_nothing_above_them() {
    // The three edges issue 13 named: values held the evaluator's closures, the IR held
    // values (allowed: values are below it), the checker folded constants through `eval`.
    let (graph, _) = scan();
    let above = |m: &str, of: &[&str]| {
        graph
            .get(m)
            .into_iter()
            .flatten()
            .filter(|u| of.contains(&u.as_str()))
            .cloned()
            .collect::<Vec<_>>()
    };
    assert_eq!(
        above("value", &["eval", "check", "stdlib", "runtime"]),
        Vec::<String>::new()
    );
    assert_eq!(above("check", &["eval", "stdlib"]), Vec::<String>::new());
    assert_eq!(above("stdlib", &["eval", "check"]), Vec::<String>::new());
    assert_eq!(above("eval", &["stdlib"]), Vec::<String>::new());
}

#[test]
fn the_scanner_sees_imports_and_skips_comments_and_tests() {
    // The scan itself, on text whose answer is known: a layering test that saw nothing would
    // pass whatever src/ holds.
    let text = "use crate::eval::Machine;\n\
                // crate::stdlib in a comment\n\
                let x = crate::ops::binary(op, a, b); // crate::repl\n\
                use crate::{check::ir::Ex, Value};\n\
                some_crate::thing();\n\
                #[cfg(test)]\n\
                use crate::interpreter::Interpreter;\n";
    let found: Vec<(String, usize)> = references(text);
    let expect = [("eval", 1), ("ops", 3), ("check", 4), ("<root>", 4)];
    assert_eq!(
        found,
        expect
            .iter()
            .map(|(m, l)| (m.to_string(), *l))
            .collect::<Vec<_>>()
    );
    let mut g = BTreeMap::new();
    g.insert("a".to_string(), BTreeSet::from(["b".to_string()]));
    g.insert("b".to_string(), BTreeSet::from(["a".to_string()]));
    assert!(cycle(&g).is_some());
    g.remove("b");
    assert_eq!(cycle(&g), None);
}
