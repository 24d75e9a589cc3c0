//! Generated programs through the library: well-formed ones (type-correct by construction)
//! either run or end in a runtime error, never a type error; token soup gives diagnostics;
//! nothing panics and every diagnostic renders.
//!
//! The well-formed generator reads its decisions from a proptest-generated `Vec<u32>`, so
//! proptest shrinks a failing program by shrinking the decisions (toward fewer, smaller ones:
//! shorter programs, literals, the first alternatives).

use dq::{Interpreter, Limits, Phase};
use proptest::prelude::*;
use std::time::Duration;

#[path = "generated_programs/generator.rs"]
mod generator;
use generator::Gen;

fn limited() -> Interpreter {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq.set_limits(Limits {
        max_steps: Some(100_000),
        max_call_depth: 100,
        max_array_len: 10_000,
        max_output: 1 << 16,
        timeout: Some(Duration::from_secs(2)),
        max_memory: Some(256 << 20),
        max_files: 4, // shipout renders, a few times a run
        max_source: 1 << 20,
    });
    dq
}

/// Runs a source through the library; every diagnostic must render.
fn run(source: &str) -> Result<(), (Vec<Phase>, String)> {
    let mut dq = limited();
    match dq.run("generated.dq", source) {
        Ok(()) => {
            let _ = dq.take_output();
            Ok(())
        }
        Err(diags) => {
            assert!(!diags.items.is_empty());
            let plain = dq.render(&diags, false);
            let coloured = dq.render(&diags, true);
            assert!(!plain.is_empty() && !coloured.is_empty());
            let _ = diags.to_string();
            Err((diags.items.iter().map(|d| d.phase).collect(), plain))
        }
    }
}

const TOKENS: &[&str] = &[
    "int",
    "real",
    "bool",
    "dual",
    "quat",
    "dualquat",
    "triple",
    "pair",
    "string",
    "void",
    "(",
    ")",
    "{",
    "}",
    "[",
    "]",
    ";",
    ",",
    ".",
    "=",
    "+=",
    "-=",
    "*=",
    "++",
    "--",
    "+",
    "-",
    "*",
    "/",
    "#",
    "%",
    "^",
    "<",
    "<=",
    ">",
    ">=",
    "==",
    "!=",
    "&&",
    "||",
    "!",
    "?",
    ":",
    "..",
    "...",
    "if",
    "else",
    "while",
    "for",
    "do",
    "return",
    "break",
    "continue",
    "new",
    "import",
    "typedef",
    "using",
    "true",
    "false",
    "0",
    "1",
    "2.5",
    "1e308",
    "9223372036854775807",
    "x",
    "y",
    "f",
    "a",
    "write",
    "sin",
    "dual",
    "motor",
    "point",
    "line",
    "draw",
    "eps",
    "ε",
    "i",
    "pi",
    "\"s\"",
    "\"",
    "//",
    "/*",
    "*/",
    "\n",
    " ",
    "'",
    "@",
    "$",
    "\\",
    "é",
];

fn token_soup() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(TOKENS), 0..80).prop_map(|ts| ts.join(" "))
}

/// Well-formed programs with a token or two replaced (near misses).
fn mutated() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(any::<u32>(), 0..200),
        prop::collection::vec(
            (any::<prop::sample::Index>(), prop::sample::select(TOKENS)),
            1..4,
        ),
    )
        .prop_map(|(choices, edits)| {
            let mut src = Gen::new(&choices).program();
            for (at, tok) in edits {
                if src.is_empty() {
                    src.push_str(tok);
                    continue;
                }
                let mut i = at.index(src.len());
                while !src.is_char_boundary(i) {
                    i -= 1;
                }
                src.insert_str(i, tok);
            }
            src
        })
}

/// 100 cases a run, or `PROPTEST_CASES` for a longer search.
fn config() -> ProptestConfig {
    if std::env::var_os("PROPTEST_CASES").is_some() {
        ProptestConfig::default()
    } else {
        ProptestConfig::with_cases(100)
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn well_formed_programs_run_or_fail_at_runtime(
        choices in prop::collection::vec(any::<u32>(), 0..400)
    ) {
        let source = Gen::new(&choices).program();
        if let Err((phases, text)) = run(&source) {
            prop_assert!(
                phases == [Phase::Runtime],
                "a generated program failed to check:\n{source}\n{text}"
            );
        }
    }

    #[test]
    fn token_soup_gives_diagnostics_not_panics(source in token_soup()) {
        let _ = run(&source);
    }

    #[test]
    fn near_misses_give_diagnostics_not_panics(source in mutated()) {
        let _ = run(&source);
    }
}

#[test]
fn the_generator_makes_varied_programs_that_mostly_run() {
    // Fixed pseudo-random decision streams: the programs use every construct, and most run.
    let mut seed = 0x2545_f491_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 32) as u32
    };
    let (mut ran, mut all) = (0, String::new());
    for _ in 0..40 {
        let choices: Vec<u32> = (0..300).map(|_| next()).collect();
        let source = Gen::new(&choices).program();
        match run(&source) {
            Ok(()) => ran += 1,
            Err((phases, text)) => assert_eq!(phases, [Phase::Runtime], "{source}\n{text}"),
        }
        all.push_str(&source);
    }
    assert!(ran >= 10, "only {ran} of 40 ran");
    for construct in [
        "for (", "while (", "if (", "return", "[] ", ".push(", "dualquat", "? ",
    ] {
        assert!(all.contains(construct), "no {construct:?} in:\n{all}");
    }
}

/// The generated programs compile into the compiler's closure kinds: each kind the compiler
/// makes notes its name (`dq::eval::census`, on only here), and the names are read from the
/// compiler's source (`made!("…")`), so that a new kind is asked for as soon as it exists.
#[test]
fn the_generated_programs_reach_the_compilers_closure_kinds() {
    let mut seed = 0x9e37_79b9_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 32) as u32
    };
    dq::eval::census::start();
    for _ in 0..800 {
        let choices: Vec<u32> = (0..400).map(|_| next()).collect();
        let source = Gen::new(&choices).program();
        let _ = run(&source);
    }
    let made = dq::eval::census::take();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/eval/compile");
    let mut kinds = std::collections::BTreeSet::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let text = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        for piece in text.split("made!(\"").skip(1) {
            kinds.insert(piece.split('"').next().unwrap().to_string());
        }
    }
    let missed: Vec<&String> = kinds
        .iter()
        .filter(|k| !made.contains(k.as_str()))
        .collect();
    let fused: Vec<&&str> = made
        .iter()
        .filter(|k| k.contains("_op ") || k.contains("_compare ") || k.contains("_eq "))
        .collect();
    eprintln!(
        "reached {} of {} kinds; missed {missed:?}",
        kinds.len() - missed.len(),
        kinds.len()
    );
    eprintln!("operand shapes reached: {fused:?}");
    assert!(
        missed.is_empty(),
        "kinds no generated program reaches: {missed:?}"
    );
}
