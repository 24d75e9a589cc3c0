//! Hostile scripts, end to end: every file in `tests/hostile/` runs through the `dq` command
//! and must end on its own — with the status and message its header names, well within its
//! time, and with its memory (the process's peak resident size) under 1 GiB.
//!
//! A file's header says what it is and what must happen:
//!
//! ```text
//! // What the script does, and why it is hostile.
//! // args: --timeout 2 --max-steps 1000000     (flags before the file; optional)
//! // expect: memory limit reached              (a fragment of standard error)
//! // status: 1                                 (the exit status; 1 unless said)
//! ```

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The most a hostile run may take, whatever it does (debug build, a loaded machine).
const WALL: Duration = Duration::from_secs(30);
/// The most memory a hostile run may hold, with the default budget of 512 MiB.
const MAX_RSS_KB: u64 = 1 << 20;

struct Case {
    path: PathBuf,
    args: Vec<String>,
    expect: String,
    status: i32,
}

fn header(path: &Path) -> Case {
    let text = std::fs::read_to_string(path).unwrap();
    let mut case = Case {
        path: path.to_path_buf(),
        args: Vec::new(),
        expect: String::new(),
        status: 1,
    };
    for line in text.lines().take_while(|l| l.starts_with("//")) {
        let line = line.trim_start_matches("//").trim();
        if let Some(a) = line.strip_prefix("args:") {
            case.args = a.split_whitespace().map(String::from).collect();
        } else if let Some(e) = line.strip_prefix("expect:") {
            case.expect = e.trim().to_string();
        } else if let Some(s) = line.strip_prefix("status:") {
            case.status = s.trim().parse().unwrap();
        }
    }
    assert!(
        !case.expect.is_empty(),
        "{}: the header names no `expect:`",
        path.display()
    );
    case
}

/// The peak resident size of a running process, in KiB (`VmHWM`), if it can still be read.
fn peak_rss_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

struct Outcome {
    status: Option<i32>,
    stderr: String,
    took: Duration,
    peak_kb: u64,
}

fn run(case: &Case) -> Outcome {
    let dir = std::env::temp_dir().join(format!("dq-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_dq"))
        .args(&case.args)
        .arg(std::fs::canonicalize(&case.path).unwrap())
        .current_dir(&dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("dq runs");
    let mut err = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        s
    });
    let mut peak_kb = 0;
    let status = loop {
        // VmHWM only grows, so the last reading before the exit is within a poll of the peak.
        if let Some(kb) = peak_rss_kb(child.id()) {
            peak_kb = peak_kb.max(kb);
        }
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > WALL {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{} hung past {WALL:?}", case.path.display());
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Outcome {
        status: status.code(),
        stderr: String::from_utf8_lossy(&reader.join().unwrap()).into_owned(),
        took: start.elapsed(),
        peak_kb,
    }
}

#[test]
fn every_hostile_script_ends_cleanly_within_its_limits() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/hostile");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "dq"))
        .collect();
    files.sort();
    assert!(files.len() >= 5, "the hostile scripts are there");
    let mut failures = Vec::new();
    for path in &files {
        let case = header(path);
        let out = run(&case);
        let name = path.file_name().unwrap().to_string_lossy();
        if out.status != Some(case.status) {
            failures.push(format!(
                "{name}: status {:?}, expected {}\n{}",
                out.status, case.status, out.stderr
            ));
        } else if !out.stderr.contains(&case.expect) {
            failures.push(format!(
                "{name}: stderr lacks {:?}\n{}",
                case.expect, out.stderr
            ));
        } else if out.stderr.contains("panicked") {
            failures.push(format!("{name}: panicked\n{}", out.stderr));
        } else if out.peak_kb > MAX_RSS_KB {
            failures.push(format!("{name}: peak {} KiB of memory", out.peak_kb));
        }
        eprintln!(
            "{name}: {:?}, {:.2} s, peak {} MiB",
            out.status,
            out.took.as_secs_f64(),
            out.peak_kb >> 10
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}
