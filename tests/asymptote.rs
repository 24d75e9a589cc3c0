//! The Asymptote acceptance corpus: every `tests/asy/NAME.asy` that has a `NAME.out` is run
//! with the real `dq` binary (in `tests/asy`, the picture sent to a scratch directory) and its
//! standard output must be exactly `NAME.out`, which is what Asymptote 2.85 printed for the
//! same script beside the talk's library (`tests/asy/record.sh` regenerates it). The scripts
//! import `../struct/*.asy`, which is not in this repository: DQ recognises the library by its
//! file name. `tests/asy/unsupported/NAME.asy` use Asymptote features DQ lacks; dq must refuse
//! each with an error that names the feature (the text in `NAME.expect`).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/asy")
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("asymptote")
        .join(name);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// Runs `dq NAME.asy` in `dir`, the picture (if any) going to the scratch directory.
fn run_dq(dir: &Path, name: &str) -> Output {
    let picture = scratch(name).join(format!("{name}.png"));
    let out = Command::new(env!("CARGO_BIN_EXE_dq"))
        .arg(format!("{name}.asy"))
        .arg("-o")
        .arg(&picture)
        .args(["--timeout", "30"])
        .current_dir(dir)
        .output()
        .expect("run dq");
    assert!(
        !dir.join(format!("{name}.png")).exists(),
        "{name}: dq left a picture in {}",
        dir.display()
    );
    out
}

/// A line diff of `expected` (asy's output) against `got` (dq's): the longest common
/// subsequence, then `-` for lines only asy printed and `+` for lines only dq printed, with
/// the line numbers of the expected output and two lines of context.
fn line_diff(expected: &str, got: &str) -> String {
    let e: Vec<&str> = expected.lines().collect();
    let g: Vec<&str> = got.lines().collect();
    // lcs[i][j]: the longest common subsequence of e[i..] and g[j..].
    let mut lcs = vec![vec![0usize; g.len() + 1]; e.len() + 1];
    for i in (0..e.len()).rev() {
        for j in (0..g.len()).rev() {
            lcs[i][j] = if e[i] == g[j] {
                lcs[i + 1][j + 1] + 1
            } else {
                lcs[i + 1][j].max(lcs[i][j + 1])
            };
        }
    }
    // Each entry: (mark, expected line number, text).
    let mut ops: Vec<(char, usize, &str)> = Vec::new();
    let (mut i, mut j) = (0, 0);
    while i < e.len() || j < g.len() {
        if i < e.len() && j < g.len() && e[i] == g[j] {
            ops.push((' ', i + 1, e[i]));
            i += 1;
            j += 1;
        } else if j < g.len() && (i == e.len() || lcs[i][j + 1] >= lcs[i + 1][j]) {
            ops.push(('+', i + 1, g[j]));
            j += 1;
        } else {
            ops.push(('-', i + 1, e[i]));
            i += 1;
        }
    }
    const CONTEXT: usize = 2;
    const MOST_LINES: usize = 80;
    let changed: Vec<usize> = (0..ops.len()).filter(|&k| ops[k].0 != ' ').collect();
    let mut text = String::new();
    let mut last_shown: Option<usize> = None;
    for (k, op) in ops.iter().enumerate() {
        let near = changed
            .iter()
            .any(|&c| k + CONTEXT >= c && k <= c + CONTEXT);
        if !near {
            continue;
        }
        if last_shown.is_some_and(|l| l + 1 != k) {
            text.push_str("   ...\n");
        }
        if text.lines().count() >= MOST_LINES {
            text.push_str("   ... (the rest of the diff left off)\n");
            break;
        }
        let shown = op.2.replace('\t', "\\t");
        text.push_str(&format!("{} {:>4} | {shown}\n", op.0, op.1));
        last_shown = Some(k);
    }
    text
}

fn check_against_asy(name: &str) {
    let dir = corpus();
    let expected = std::fs::read_to_string(dir.join(format!("{name}.out"))).expect("NAME.out");
    let out = run_dq(&dir, name);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    if out.status.success() && stdout == expected {
        return;
    }
    let mut report = format!("tests/asy/{name}.asy: ");
    if out.status.success() {
        report.push_str("dq ran it, but its output is not asy's\n");
    } else {
        report.push_str(&format!(
            "dq failed ({}); its standard error:\n{stderr}\n",
            out.status
        ));
    }
    if stdout != expected {
        report.push_str(&format!(
            "output: {} lines from dq, {} from asy (- asy only, + dq only, number = line of {name}.out):\n{}",
            stdout.lines().count(),
            expected.lines().count(),
            line_diff(&expected, &stdout)
        ));
        if !stdout.is_empty() && stdout.ends_with('\n') != expected.ends_with('\n') {
            report.push_str("(the outputs differ in their final newline)\n");
        }
    }
    panic!("{report}");
}

macro_rules! against_asy {
    ($($name:ident),* $(,)?) => {
        $(#[test] fn $name() { check_against_asy(stringify!($name)); })*
        const LISTED: &[&str] = &[$(stringify!($name)),*];
    };
}

against_asy!(
    dual_api,
    quaternion_api,
    dualquaternion_api,
    screw_motions,
    asy_forms,
    transforms,
    paths3,
    figure_calls,
);

/// Every recorded script is run: a new `NAME.asy` + `NAME.out` must be added to the list.
#[test]
fn every_recorded_script_is_listed() {
    let mut recorded: Vec<String> = std::fs::read_dir(corpus())
        .expect("tests/asy")
        .filter_map(|entry| {
            let path = entry.expect("directory entry").path();
            let stem = path.file_stem()?.to_str()?.to_string();
            let is_script = path.extension().is_some_and(|x| x == "asy");
            (is_script && path.with_extension("out").exists()).then_some(stem)
        })
        .collect();
    recorded.sort();
    let mut listed: Vec<String> = LISTED.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(
        recorded, listed,
        "tests/asy scripts with a .out vs the against_asy! list"
    );
}

/// The corpus must not carry the authors' library: the imports resolve by name alone.
#[test]
fn the_library_is_not_in_the_repository() {
    let tests = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    for dir in [tests.join("struct"), tests.join("asy/struct")] {
        assert!(!dir.exists(), "{} must not exist", dir.display());
    }
}

/// Asymptote features DQ lacks: the script is refused before it runs, by an error whose
/// headline names the feature (the text of `unsupported/NAME.expect`).
fn check_refused(name: &str) {
    let dir = corpus().join("unsupported");
    let expect = std::fs::read_to_string(dir.join(format!("{name}.expect")))
        .unwrap_or_else(|_| panic!("unsupported/{name}.expect"));
    let feature = expect.trim();
    let out = run_dq(&dir, name);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    // The headlines only: the quoted source lines would name the feature in any case.
    let names_it = stderr
        .lines()
        .filter(|line| line.trim_start().to_ascii_lowercase().starts_with("error"))
        .any(|line| line.contains(feature));
    assert!(
        !out.status.success() && stdout.is_empty() && names_it,
        "unsupported/{name}.asy: expected a refusal naming {feature:?}; got {} with standard \
         output {stdout:?} and standard error:\n{stderr}",
        out.status
    );
}

macro_rules! refused {
    ($($name:ident),* $(,)?) => {
        mod unsupported {
            $(#[test] fn $name() { super::check_refused(stringify!($name)); })*
        }
        const REFUSED: &[&str] = &[$(stringify!($name)),*];
    };
}

refused!(geometry_import, operator_definition, unknown_library,);

/// Every negative case is run: a new `unsupported/NAME.asy` must be added to the list.
#[test]
fn every_unsupported_case_is_listed() {
    let dir = corpus().join("unsupported");
    let mut cases: Vec<String> = std::fs::read_dir(&dir)
        .expect("tests/asy/unsupported")
        .filter_map(|entry| {
            let path = entry.expect("directory entry").path();
            let is_script = path.extension().is_some_and(|x| x == "asy");
            assert!(
                !is_script || path.with_extension("expect").exists(),
                "{} has no .expect",
                path.display()
            );
            is_script.then(|| path.file_stem()?.to_str().map(str::to_string))?
        })
        .collect();
    cases.sort();
    let mut listed: Vec<String> = REFUSED.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(
        cases, listed,
        "tests/asy/unsupported scripts vs the refused! list"
    );
}
