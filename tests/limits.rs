//! The `dq` command's limit flags, end to end: each runaway script ends quickly, with exit
//! status 1 and a message that names the limit.

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

struct Run {
    status: i32,
    stdout: String,
    stderr: String,
    took: Duration,
}

/// Runs `dq ARGS…`, killing it (and failing the test) if it takes more than 20 s.
fn dq(args: &[&str]) -> Run {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_dq"))
        .args(args)
        .current_dir(std::env::temp_dir())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("dq runs");
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let out_reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = out.read_to_end(&mut s);
        s
    });
    let err_reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        s
    });
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("dq {args:?} hung");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    Run {
        status: status.code().expect("dq exits, not killed by a signal"),
        stdout: String::from_utf8_lossy(&out_reader.join().unwrap()).into_owned(),
        stderr: String::from_utf8_lossy(&err_reader.join().unwrap()).into_owned(),
        took: start.elapsed(),
    }
}

fn assert_limit(r: &Run, message: &str) {
    assert_eq!(r.status, 1, "stderr: {}", r.stderr);
    assert!(
        r.stderr.contains(message),
        "expected {message:?} in stderr:\n{}",
        r.stderr
    );
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    assert!(r.took < Duration::from_secs(15), "took {:?}", r.took);
}

#[test]
fn a_runaway_loop_ends_at_the_step_limit() {
    let r = dq(&["--max-steps", "100000", "-e", "while (true) {}"]);
    assert_limit(&r, "step limit reached: more than 100000 steps");
    assert!(
        r.stderr.contains("<"),
        "the diagnostic is placed: {}",
        r.stderr
    );
}

#[test]
fn a_runaway_loop_ends_at_the_time_limit() {
    let r = dq(&["--timeout", "0.5", "-e", "int i = 0; while (true) { ++i; }"]);
    assert_limit(&r, "time limit reached");
    assert!(r.took >= Duration::from_millis(500), "took {:?}", r.took);
}

#[test]
fn a_runaway_for_loop_inside_a_function_ends_at_the_step_limit() {
    let r = dq(&[
        "--max-steps",
        "5000",
        "-e",
        "void spin() { for (int i = 0; ; ++i) {} }\nspin();",
    ]);
    assert_limit(&r, "step limit reached");
    assert!(r.stderr.contains("called from here"), "{}", r.stderr);
}

#[test]
fn the_timeout_must_be_positive() {
    let r = dq(&["--timeout=-1", "-e", "write(1);"]);
    assert_eq!(r.status, 2, "{}", r.stderr);
    assert!(r.stderr.contains("--timeout"), "{}", r.stderr);
}

#[test]
fn deep_recursion_ends_at_the_depth_limit() {
    let r = dq(&[
        "--max-depth",
        "100",
        "-e",
        "int f(int n) { return f(n + 1); }\nf(0);",
    ]);
    assert_limit(&r, "recursion too deep: more than 100 nested calls");
    assert!(r.stderr.contains("times, recursively"), "{}", r.stderr);
}

#[test]
fn deep_recursion_ends_at_the_default_depth_limit() {
    let r = dq(&["-e", "int f(int n) { return 1 + f(n + 1); }\nf(0);"]);
    assert_limit(&r, "recursion too deep: more than 10000 nested calls");
}

#[test]
fn recursion_within_the_depth_limit_runs() {
    let r = dq(&[
        "--max-depth",
        "1000",
        "-e",
        "int f(int n) { return n == 0 ? 0 : 1 + f(n - 1); }\nwrite(f(900));",
    ]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert_eq!(r.stdout, "900\n");
}

#[test]
fn a_huge_array_ends_at_the_array_limit() {
    let r = dq(&["--max-array", "1000000", "-e", "real[] a = new real[10^9];"]);
    assert_limit(
        &r,
        "array of 1000000000 elements exceeds the limit of 1000000",
    );
}

#[test]
fn growing_an_array_ends_at_the_array_limit() {
    let r = dq(&[
        "--max-array",
        "1000",
        "-e",
        "int[] a; while (true) a.push(1);",
    ]);
    assert_limit(&r, "exceeds the limit of 1000");
}

#[test]
fn array_functions_are_charged_to_the_step_and_array_limits() {
    // Sorting 20,000 ints costs about 280,000 comparisons; inverting a 60×60 matrix 432,000
    // steps.
    let sort = dq(&[
        "--max-steps",
        "100000",
        "-e",
        "int[] a = sort(reverse(sequence(20000)));",
    ]);
    assert_limit(&sort, "step limit reached: more than 100000 steps");
    let inverse = dq(&[
        "--max-steps",
        "100000",
        "-e",
        "real[][] m = inverse(identity(60));",
    ]);
    assert_limit(&inverse, "step limit reached: more than 100000 steps");
    let doubled = dq(&[
        "--max-array",
        "1000",
        "-e",
        "int[] a = sequence(600); int[] b = concat(a, a);",
    ]);
    assert_limit(&doubled, "exceeds the limit of 1000");
    // Within the limits, the same calls run.
    let small = dq(&[
        "--max-steps",
        "100000",
        "-e",
        "write(sort(reverse(sequence(200)))[199], determinant(inverse(identity(20))));",
    ]);
    assert_eq!(small.status, 0, "{}", small.stderr);
    assert_eq!(small.stdout, "199 1\n");
}

#[test]
fn huge_output_ends_at_the_output_limit() {
    let r = dq(&[
        "--max-output",
        "10000",
        "-e",
        "while (true) write(\"all work and no play\");",
    ]);
    assert_limit(&r, "output limit reached: more than 10000 bytes written");
    assert!(r.stdout.len() <= 10000, "{} bytes", r.stdout.len());
    assert!(r.stdout.len() > 9000, "{} bytes", r.stdout.len());
}

#[test]
fn limits_combine() {
    let r = dq(&[
        "--max-steps",
        "1000000",
        "--timeout",
        "5",
        "--max-depth",
        "50",
        "--max-array",
        "10",
        "--max-output",
        "100",
        "-e",
        "int[] a = {1, 2, 3}; write(a.length);",
    ]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert_eq!(r.stdout, "3\n");
}

/// Runs a script written to a file (too long for the command line).
fn dq_file(name: &str, source: &str) -> Run {
    let path = std::env::temp_dir().join(format!("dq-limits-{}-{name}.dq", std::process::id()));
    std::fs::write(&path, source).unwrap();
    let r = dq(&[path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    r
}

#[test]
fn deeply_nested_source_ends_in_a_clear_error() {
    for (name, source) in [
        (
            "parens",
            format!("write({}1{});", "(".repeat(100_000), ")".repeat(100_000)),
        ),
        ("unary", format!("write({}1);", "-".repeat(100_000))),
        (
            "blocks",
            format!("{}{}", "{".repeat(50_000), "}".repeat(50_000)),
        ),
    ] {
        let r = dq_file(name, &source);
        assert_eq!(r.status, 1, "{name}: {}", r.stderr);
        assert!(
            r.stderr.contains("nesting deeper than"),
            "{name}: {}",
            r.stderr
        );
        assert!(!r.stderr.contains("panicked"), "{name}: {}", r.stderr);
        // One message with an excerpt of the long line, not the whole line.
        assert!(r.stderr.len() < 2_000, "{name}: {} bytes", r.stderr.len());
        assert!(
            r.took < Duration::from_secs(15),
            "{name}: took {:?}",
            r.took
        );
    }
}

#[test]
fn checking_ends_at_the_time_limit() {
    let source: String = (0..20_000).map(|i| format!("int g{i} = {i};\n")).collect();
    let path = std::env::temp_dir().join(format!("dq-limits-{}-check.dq", std::process::id()));
    std::fs::write(&path, source).unwrap();
    let r = dq(&["--timeout", "0.05", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(r.status, 1, "{}", r.stderr);
    // One error, at the place where checking stopped.
    assert_eq!(r.stderr.matches("Error:").count(), 1, "{}", r.stderr);
    assert!(
        r.stderr.contains("runtime error: time limit reached"),
        "{}",
        r.stderr
    );
}

#[test]
fn long_flat_chains_are_no_nesting() {
    for (name, source, out) in [
        (
            "sum",
            format!("int one = 1; write(one{});", " + one".repeat(20_000)),
            "20001\n",
        ),
        (
            "product",
            format!("real h = 1; write(h{});", " * h".repeat(20_000)),
            "1\n",
        ),
        (
            "conjunction",
            format!("bool t = true; write(t{});", " && t".repeat(20_000)),
            "true\n",
        ),
        (
            "path",
            format!(
                "path p = (0, 0){}; write(\"drawn\");",
                (1..=20_000)
                    .map(|i| format!("--({i}, {})", i % 2))
                    .collect::<String>()
            ),
            "drawn\n",
        ),
    ] {
        let r = dq_file(name, &source);
        assert_eq!(
            (r.status, r.stdout.as_str()),
            (0, out),
            "{name}: {}",
            r.stderr
        );
    }
}

/// The evaluator grows its stack instead of overflowing it on every recursive path (values,
/// unboxed ints, reals and dual quaternions, conditions, calls), even on a host thread with a
/// small stack.
#[test]
fn deep_evaluation_grows_the_stack_on_a_small_host_thread() {
    let sum = |term: &str, n: usize| vec![term; n].join(" + ");
    let program = format!(
        "int down(int n) {{ return n == 0 ? 0 : 1 + down(n - 1); }}\n\
         real half(int n) {{ return n == 0 ? 0.0 : 0.5 + half(n - 1); }}\n\
         bool even(int n) {{ return n == 0 || !even(n - 1) && n > 0; }}\n\
         dualquat u = 1.0;\n         dualquat twist(int n) {{ return n == 0 ? point((1, 0, 0)) : twist(n - 1) * u; }}\n\
         int one = 1; real h = 0.5;\n\
         write(down(20000), half(20000), even(20000), topoint(twist(20000)));\n\
         write({}, {});\n\
         write(topoint(point((1, 0, 0)) * {}));\n",
        sum("one", 4000),
        sum("h", 4000),
        vec!["u"; 4000].join(" * "),
    );
    let out = std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(move || {
            let mut dq = dq::Interpreter::new();
            dq.capture_output();
            dq.set_limits(dq::Limits {
                max_call_depth: 100_000,
                // The stack segments count against the memory budget, and a debug build's
                // frames take tens of KiB a level: this test is about the stack alone.
                max_memory: None,
                ..dq::Limits::default()
            });
            dq.run("deep.dq", &program)
                .map_err(|d| dq.render(&d, false))?;
            Ok::<_, String>(dq.take_output())
        })
        .unwrap()
        .join()
        .expect("the evaluator overflowed a 256 KiB stack");
    assert_eq!(
        out.unwrap(),
        "20000 10000 true (1,0,0)\n4000 2000\n(1,0,0)\n"
    );
}

/// Ctrl-C (SIGINT) stops a running script with the error `interrupted`, exit status 1, and the
/// picture it had drawn is not written.
#[test]
fn ctrl_c_stops_a_script_and_writes_no_picture() {
    use std::io::{BufRead, BufReader};
    let dir = std::env::temp_dir().join(format!("dq-interrupt-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("spin.dq"),
        "dot((0, 0));\nwrite(\"spinning\");\nint n = 0;\nwhile (true) ++n;\n",
    )
    .unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_dq"))
        .args(["spin.dq", "-o", "pic.png"])
        .current_dir(&dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("dq runs");
    // Once it has written, its handler is in place and the loop is running.
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    assert_eq!(line, "spinning\n");
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            panic!("dq did not stop on SIGINT");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    assert_eq!(status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("interrupted"), "{stderr}");
    assert!(!dir.join("pic.png").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
