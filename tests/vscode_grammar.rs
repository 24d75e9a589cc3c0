//! editors/vscode's TextMate grammar is valid JSON, and its lists of keywords, types,
//! built-ins and constants are the interpreter's, so the highlighting cannot drift from the
//! language. `UPDATE_GRAMMAR=1 cargo test --test vscode_grammar` rewrites the lists.

use serde_json::Value;
use std::collections::BTreeSet;

const GRAMMAR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/editors/vscode/syntaxes/dq.tmLanguage.json"
);

/// Keywords highlighted as control flow, and those that are values; the rest of
/// `keywords()` are `keyword.other`.
const CONTROL: &[&str] = &[
    "if", "else", "while", "do", "for", "break", "continue", "return",
];
const LITERALS: &[&str] = &["true", "false", "cycle"];

/// A name as the lexer reads it (so `operator --` and internal names are left out).
fn is_name(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_alphabetic() || c == '_')
        && chars.all(|c| c.is_alphanumeric() || c == '_')
        && !s.starts_with("__")
}

/// Every list of the grammar, by its repository key, as the interpreter has it.
fn expected() -> Vec<(&'static str, BTreeSet<String>)> {
    let keywords: BTreeSet<String> = dq::syntax::keywords()
        .iter()
        .map(|k| k.to_string())
        .collect();
    let set = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<BTreeSet<_>>();
    let other = keywords
        .iter()
        .filter(|k| !CONTROL.contains(&k.as_str()) && !LITERALS.contains(&k.as_str()))
        .cloned()
        .collect();
    let types = set(dq::Type::NAMES);
    let builtins = dq::stdlib::builtins()
        .iter()
        .filter(|e| e.sig.receiver.is_none() && e.module.is_none())
        .map(|e| e.sig.name.to_string())
        .filter(|n| is_name(n) && !keywords.contains(n) && !types.contains(n))
        .collect();
    let constants = dq::stdlib::constants()
        .iter()
        .map(|(c, _)| c.name.to_string())
        .filter(|n| is_name(n))
        .collect();
    vec![
        ("keywords-control", set(CONTROL)),
        ("keywords-other", other),
        ("literals", set(LITERALS)),
        ("types", types),
        ("builtins", builtins),
        ("constants", constants),
    ]
}

/// The regular expression matching exactly the names, not inside a longer name; a digit
/// may come before (`2pi`, `3sin(t)`: implicit scaling).
fn pattern(names: &BTreeSet<String>) -> String {
    let alternatives: Vec<&str> = names.iter().map(String::as_str).collect();
    format!(
        "(?<![\\p{{L}}_])(?:{})(?![\\p{{L}}\\p{{N}}_])",
        alternatives.join("|")
    )
}

/// The names a pattern of [`pattern`]'s form lists.
fn names_of(pattern: &str) -> BTreeSet<String> {
    let inner = pattern
        .split_once("(?:")
        .and_then(|(_, rest)| rest.split_once(")(?!"))
        .map_or("", |(names, _)| names);
    inner
        .split('|')
        .filter(|s| !s.is_empty())
        .map(str::to_string)
        .collect()
}

#[test]
fn the_grammar_is_json_and_its_lists_are_the_languages() {
    let text = std::fs::read_to_string(GRAMMAR).expect("the grammar");
    let expected = expected();
    if std::env::var_os("UPDATE_GRAMMAR").is_some() {
        let mut out = String::new();
        for line in text.lines() {
            let key = expected
                .iter()
                .find(|(k, _)| line.trim_start().starts_with(&format!("\"{k}\": {{")));
            match key {
                Some((k, names)) => {
                    let v: Value = serde_json::from_str(
                        line.trim()
                            .trim_end_matches(',')
                            .split_once(": ")
                            .unwrap()
                            .1,
                    )
                    .expect("a one-line entry");
                    let comma = if line.trim_end().ends_with(',') {
                        ","
                    } else {
                        ""
                    };
                    out.push_str(&format!(
                        "    \"{k}\": {{ \"name\": {}, \"match\": {} }}{comma}\n",
                        v["name"],
                        Value::String(pattern(names))
                    ));
                }
                None => {
                    out.push_str(line);
                    out.push('\n');
                }
            }
        }
        std::fs::write(GRAMMAR, out).expect("rewrite the grammar");
    }
    let text = std::fs::read_to_string(GRAMMAR).expect("the grammar");
    let grammar: Value = serde_json::from_str(&text).expect("the grammar is JSON");
    assert_eq!(grammar["scopeName"], "source.dq");
    for (key, names) in expected {
        let entry = &grammar["repository"][key];
        let pattern = entry["match"].as_str().unwrap_or_default();
        assert_eq!(
            names_of(pattern),
            names,
            "editors/vscode's grammar lists other {key} than the interpreter: \
             run `UPDATE_GRAMMAR=1 cargo test --test vscode_grammar`"
        );
        assert!(names.iter().all(|n| !n.is_empty()));
    }
    // Every pattern the grammar includes is defined.
    for p in grammar["patterns"].as_array().expect("patterns") {
        let name = p["include"]
            .as_str()
            .expect("an include")
            .trim_start_matches('#');
        assert!(
            grammar["repository"].get(name).is_some(),
            "{name} is not defined"
        );
    }
}

#[test]
fn the_extension_registers_dq_files_and_starts_dq_lsp() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/editors/vscode");
    let package: Value =
        serde_json::from_str(&std::fs::read_to_string(format!("{dir}/package.json")).unwrap())
            .expect("package.json is JSON");
    let language = &package["contributes"]["languages"][0];
    assert_eq!(language["id"], "dq");
    assert_eq!(language["extensions"], serde_json::json!([".dq"]));
    assert!(package["contributes"]["configuration"]["properties"]["dq.asyAsDq"].is_object());
    assert_eq!(
        package["contributes"]["grammars"][0]["path"],
        "./syntaxes/dq.tmLanguage.json"
    );
    let config: Value = serde_json::from_str(
        &std::fs::read_to_string(format!("{dir}/language-configuration.json")).unwrap(),
    )
    .expect("language-configuration.json is JSON");
    assert_eq!(config["comments"]["lineComment"], "//");
    let extension = std::fs::read_to_string(format!("{dir}/extension.js")).unwrap();
    assert!(extension.contains("args: ['lsp']"));
    assert!(!std::path::Path::new(&format!("{dir}/node_modules")).exists());
}
