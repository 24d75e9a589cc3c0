//! Every input the fuzzer (`fuzz/`) ever found a problem with, kept in
//! `tests/fuzz_regressions/*.dq`: through the library with the fuzz target's limits it must
//! not panic, and through the `dq` command it must end with exit status 0 or 1.

use dq::{Interpreter, Limits};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn cases() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "dq"))
        .collect();
    v.sort();
    v
}

/// The limits of `fuzz/fuzz_targets/run.rs`.
fn fuzz_limits() -> Limits {
    Limits {
        max_steps: Some(20_000),
        max_call_depth: 200,
        max_array_len: 10_000,
        max_output: 1 << 16,
        timeout: Some(Duration::from_secs(2)),
        max_memory: Some(256 << 20),
        max_files: 4, // shipout renders, a few times a run
        max_source: 1 << 20,
    }
}

#[test]
fn fuzz_regressions_do_not_panic_in_the_library() {
    let cases = cases();
    assert!(!cases.is_empty());
    for path in cases {
        let source = String::from_utf8_lossy(&std::fs::read(&path).unwrap()).into_owned();
        let name = path.display().to_string();
        let result = std::thread::Builder::new()
            .stack_size(64 << 20)
            .spawn(move || {
                let mut dq = Interpreter::new();
                dq.capture_output();
                dq.set_default_output(std::env::temp_dir().join("dq-fuzz-regression.png"));
                dq.set_limits(fuzz_limits());
                if let Err(d) = dq.run("case.dq", &source) {
                    let _ = dq.render(&d, false);
                    let _ = dq.render(&d, true);
                }
                if let Some(line) = source.lines().next() {
                    if let Err(d) = dq.eval(line) {
                        let _ = dq.render(&d, false);
                    }
                }
            })
            .unwrap()
            .join();
        assert!(result.is_ok(), "{name} panicked");
    }
}

#[test]
fn fuzz_regressions_end_cleanly_in_the_command() {
    for path in cases() {
        let start = Instant::now();
        let mut child = Command::new(env!("CARGO_BIN_EXE_dq"))
            .args([
                "--max-steps",
                "20000",
                "--timeout",
                "5",
                "--max-array",
                "10000",
            ])
            .args(["--max-output", "65536", "-o"])
            .arg(std::env::temp_dir().join("dq-fuzz-regression.png"))
            .arg(&path)
            .current_dir(std::env::temp_dir())
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break s;
            }
            if start.elapsed() > Duration::from_secs(30) {
                let _ = child.kill();
                panic!("{} hung", path.display());
            }
            std::thread::sleep(Duration::from_millis(10));
        };
        assert!(
            matches!(status.code(), Some(0 | 1)),
            "{}: {status:?}",
            path.display()
        );
    }
}
