//! Runs every `tests/scripts/NAME.dq` (or `NAME.asy`, run the same way) with the real `dq`
//! binary and compares its standard output with `NAME.out`, exactly.

use std::path::{Path, PathBuf};
use std::process::Command;

fn dq() -> Command {
    Command::new(env!("CARGO_BIN_EXE_dq"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("scripts")
        .join(name);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn run_script(name: &str) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scripts");
    let dq_script = root.join(format!("{name}.dq"));
    let script = if dq_script.exists() {
        dq_script
    } else {
        root.join(format!("{name}.asy"))
    };
    let expected =
        std::fs::read_to_string(root.join(format!("{name}.out"))).expect("expected output");
    let out = dq()
        .arg(&script)
        .current_dir(scratch(name))
        .output()
        .expect("run dq");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "{} failed ({:?}):\n{stderr}",
        script.display(),
        out.status
    );
    if stdout != expected {
        let diff: Vec<String> = stdout
            .lines()
            .zip(expected.lines())
            .enumerate()
            .filter(|(_, (a, b))| a != b)
            .map(|(i, (a, b))| format!("line {}: got {a:?}, expected {b:?}", i + 1))
            .collect();
        panic!(
            "{name}: output differs ({} lines vs {} expected)\n{}\n--- full output ---\n{stdout}",
            stdout.lines().count(),
            expected.lines().count(),
            diff.join("\n")
        );
    }
}

macro_rules! scripts {
    ($($name:ident),* $(,)?) => {
        $(#[test] fn $name() { run_script(stringify!($name)); })*
    };
}

scripts!(
    statements,
    operators,
    write_format,
    widening,
    functions,
    formulas,
    imports,
    closures,
    asymptote_file,
    includes,
    degree_trig,
    casts,
    redeclaration,
    paths2d,
    transforms2d,
    methods,
    strings,
    graphs,
    format_c,
    format_digits,
    digits_asy,
    structs,
    struct_methods,
    struct_statics,
    user_operators,
    struct_typedefs,
    arrays,
    matrices,
    slices,
);
