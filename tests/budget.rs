//! The run's budget: one memory limit that every allocation a script causes counts against,
//! and a step clock charged by what operations cost, so that the deadline and the memory are
//! checked after a bounded amount of work even inside one long operation.
//!
//! This test binary installs the metered allocator, as the `dq` command does, and measures
//! the peak a hostile script reaches: it must stay near the budget, however the script
//! allocates.

use dq::{Interpreter, Limits};
use std::time::{Duration, Instant};

#[global_allocator]
static ALLOC: dq::metered::Metered = dq::metered::Metered;

const BUDGET: usize = 64 << 20;

fn budgeted(timeout: Option<Duration>) -> Interpreter {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq.set_limits(Limits {
        max_memory: Some(BUDGET),
        timeout,
        ..Limits::default()
    });
    dq
}

/// Runs `source` under the memory budget and returns its error and the peak bytes held
/// beyond what the thread held before.
fn run_measured(source: &str) -> (String, usize) {
    let mut dq = budgeted(Some(Duration::from_secs(20)));
    let before = dq::metered::held().expect("the metered allocator is installed");
    dq::metered::reset_peak();
    let err = dq
        .run("hostile.dq", source)
        .expect_err("the script must exceed its budget");
    let peak = dq::metered::peak().unwrap() - before;
    (dq.render(&err, false), peak.max(0) as usize)
}

fn assert_memory_error(source: &str) {
    let (text, peak) = run_measured(source);
    assert!(text.contains("memory limit reached"), "{text}");
    assert!(
        text.contains("hostile.dq:"),
        "the error has a place: {text}"
    );
    // The budget plus what one step may allocate before it is seen.
    assert!(
        peak < BUDGET + BUDGET / 4,
        "peak {peak} bytes for a budget of {BUDGET}"
    );
}

#[test]
fn doubling_a_string_stops_at_the_budget() {
    assert_memory_error(
        r#"string s = "ab"; for (int i = 0; i < 40; ++i) s = s + s; write("never");"#,
    );
}

#[test]
fn many_arrays_each_under_the_length_limit_stop_at_the_total() {
    assert_memory_error(
        "real[][] keep; for (int i = 0; i < 100000; ++i) keep.push(new real[100000]);",
    );
}

#[test]
fn pushing_forever_stops_at_the_budget() {
    assert_memory_error("dual[] a; while (true) a.push(dual(1, 2));");
}

#[test]
fn closures_kept_in_an_array_count() {
    assert_memory_error(
        "typedef real F(real); F[] fs; \
         for (int i = 0; i < 100000000; ++i) { real k = i; fs.push(new real(real x) { return x + k; }); }",
    );
}

#[test]
fn appending_arrays_counts() {
    assert_memory_error("int[] a = {1}; while (true) a.append(a);");
}

#[test]
fn whole_array_arithmetic_counts() {
    assert_memory_error(
        "real[] a = new real[200000]; real[][] keep; while (true) keep.push(a + a);",
    );
}

#[test]
fn negating_a_nested_array_counts() {
    // `-a` copies every element of every row: 7 MB here, kept each time (in slots made
    // beforehand, so that nothing but the negation allocates).
    assert_memory_error(
        "real[][] a = new real[100][1000]; real[][][] keep = new real[200][][]; \
         for (int i = 0; i < 200; ++i) keep[i] = -a;",
    );
}

#[test]
fn a_run_within_the_budget_is_untouched() {
    let mut dq = budgeted(None);
    dq.run(
        "fine.dq",
        "real[] a; for (int i = 0; i < 100000; ++i) a.push(i); write(a.length);",
    )
    .unwrap();
    assert_eq!(dq.take_output(), "100000\n");
    // Memory freed by one run is not held against the next.
    for _ in 0..5 {
        dq.run(
            "again.dq",
            "{ real[] b = new real[400000]; write(b.length); }",
        )
        .unwrap();
    }
}

#[test]
fn the_budget_is_per_run_not_per_session() {
    let mut dq = budgeted(None);
    // Each run holds about a third of the budget and frees it at the end.
    for _ in 0..8 {
        dq.run("r.dq", "{ real[] a = new real[300000]; }").unwrap();
    }
}

/// A single long matrix product checks the deadline row by row.
#[test]
fn a_long_matrix_product_stops_at_the_deadline() {
    let mut dq = budgeted(Some(Duration::from_millis(300)));
    dq.set_limits(Limits {
        timeout: Some(Duration::from_millis(300)),
        ..Limits::default()
    });
    let start = Instant::now();
    let err = dq
        .run(
            "mat.dq",
            "real[][] a = new real[700][700]; real[][] b = a * a; write(b.length);",
        )
        .unwrap_err();
    let took = start.elapsed();
    assert!(err.to_string().contains("time limit"), "{err}");
    assert!(took < Duration::from_secs(3), "took {took:?}");
}

/// The step limit counts what operations cost, not how many there are: joining long strings
/// uses up steps in proportion to their length.
#[test]
fn steps_are_charged_by_cost() {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq.set_limits(Limits {
        max_steps: Some(100_000),
        ..Limits::default()
    });
    // 24 iterations, but the strings reach 2^25 bytes: about 260,000 steps of copying
    // (a step is 256 bytes of text).
    let err = dq
        .run(
            "s.dq",
            r#"string s = "ab"; for (int i = 0; i < 24; ++i) s = s + s; write("done");"#,
        )
        .unwrap_err();
    assert!(err.to_string().contains("step limit"), "{err}");
    // The same loop with short strings stays well inside.
    dq.run(
        "s.dq",
        r#"string t = "ab"; for (int i = 0; i < 24; ++i) t = "ab" + "cd"; write("done");"#,
    )
    .unwrap();
    assert_eq!(dq.take_output(), "done\n");
}

/// An interrupt reaches a run inside one long operation, not only between steps.
#[test]
fn an_interrupt_stops_a_long_matrix_product() {
    let mut dq = Interpreter::new();
    let stop = dq.interrupt_handle();
    let t = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(200));
        stop.interrupt();
    });
    let start = Instant::now();
    let err = dq
        .run(
            "mat.dq",
            "real[][] a = new real[900][900]; real[][] b = a * a * a * a;",
        )
        .unwrap_err();
    t.join().unwrap();
    assert!(err.to_string().contains("interrupted"), "{err}");
    assert!(start.elapsed() < Duration::from_secs(3));
}

/// A timeout too long to be a deadline (an embedder's `Duration::MAX`) means no deadline.
#[test]
fn an_endless_timeout_is_no_deadline() {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq.set_limits(Limits {
        timeout: Some(Duration::MAX),
        ..Limits::default()
    });
    dq.run("t.dq", "write(1 + 1);").unwrap();
    assert_eq!(dq.take_output(), "2\n");
}

/// `write` of a value too long for the output limit stops before its text is built whole.
#[test]
fn writing_a_huge_value_stops_at_the_output_limit_without_building_it() {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq.set_limits(Limits {
        max_output: 1000,
        ..Limits::default()
    });
    dq.run("a.dq", "real[] a = new real[1000000];").unwrap();
    let before = dq::metered::held().unwrap();
    dq::metered::reset_peak();
    let err = dq.run("w.dq", "write(a);").unwrap_err();
    let peak = dq::metered::peak().unwrap() - before;
    assert!(err.to_string().contains("output limit"), "{err}");
    assert!(peak < 64 << 10, "formatting held {peak} bytes");
    assert_eq!(dq.take_output(), "");
}

/// `string(x)` of a value whose text would not fit in the memory budget is refused (250,000
/// dual quaternions hold 18 MB; their text, about 170 bytes each, would take 42 MB more).
#[test]
fn the_text_of_a_huge_value_counts_against_the_budget() {
    let (text, _) = run_measured(
        "dualquat M = motor(dual(pi/7, 1/3), line(O, (1, 2, 3))); dualquat[] a; \
         for (int i = 0; i < 250000; ++i) a.push(M); \
         string s = string(a); write(\"never\");",
    );
    assert!(text.contains("memory limit reached"), "{text}");
}

/// The stack segments that deep recursion adds are mapped outside the heap; they count
/// against the budget all the same, so recursion ends with the memory error.
#[test]
fn deep_recursion_counts_its_stack() {
    let mut dq = Interpreter::new();
    dq.set_limits(Limits {
        max_call_depth: 1_000_000,
        max_memory: Some(32 << 20),
        ..Limits::default()
    });
    let err = dq
        .run(
            "deep.dq",
            "int down(int n) { return n == 0 ? 0 : 1 + down(n - 1); } write(down(900000));",
        )
        .unwrap_err();
    assert!(err.to_string().contains("memory limit reached"), "{err}");
}

/// Comparing long strings walks them: the work is charged to the step clock.
#[test]
fn comparing_long_strings_is_charged() {
    let mut dq = Interpreter::new();
    dq.set_limits(Limits {
        max_steps: Some(100_000),
        ..Limits::default()
    });
    // 2^20 bytes compared 100 times: 4,096 steps each, far more than the limit in all.
    let err = dq
        .run(
            "cmp.dq",
            r#"string s = "ab"; for (int i = 0; i < 19; ++i) s = s + s; string t = s;
               int same = 0; for (int i = 0; i < 100; ++i) if (s == t) ++same;"#,
        )
        .unwrap_err();
    assert!(err.to_string().contains("step limit"), "{err}");
}

/// A built-in is charged for the arrays it walks: 100 sums of 10^5 elements are 625,000
/// steps of work, though the loop has only 100 iterations.
#[test]
fn built_ins_over_arrays_are_charged() {
    let mut dq = Interpreter::new();
    dq.set_limits(Limits {
        max_steps: Some(200_000),
        ..Limits::default()
    });
    let err = dq
        .run(
            "sum.dq",
            "real[] a = new real[100000]; real s = 0; for (int i = 0; i < 100; ++i) s += sum(a);",
        )
        .unwrap_err();
    assert!(err.to_string().contains("step limit"), "{err}");
    // Ten sums fit.
    dq.run(
        "sum.dq",
        "real[] b = new real[100000]; real t = 0; for (int i = 0; i < 10; ++i) t += sum(b);",
    )
    .unwrap();
}
