//! A long session costs the same per input at the end as at the start: the time and the
//! memory of the last tenth of the inputs are bounded by those of the first tenth, through
//! the library the REPL uses (its completeness check, its per-input evaluation, its
//! completion refresh) and through `Interpreter::eval` in a loop.
//!
//! Memory is what this thread holds, counted by the `Metered` allocator installed below.

use dq::{Interpreter, Value};
use std::time::{Duration, Instant};

#[global_allocator]
static ALLOC: dq::metered::Metered = dq::metered::Metered;

/// Inputs in each session: 3,000 by default, `DQ_LONG_SESSION_INPUTS` to choose (CI runs
/// 100,000 as a step of its own). In a debug build (the dq crate, and the parser combinators
/// instantiated in it, at opt-level 0) one input costs about a millisecond, so 10^5 takes
/// minutes; 3,000 (and two `eval` calls for each in the second test) shows the same thing in
/// a few seconds: before the fix the cost grew with every input (a copy of the whole session
/// at each check, a parser leaked at each parse, every source kept), by kilobytes per input.
fn inputs() -> usize {
    std::env::var("DQ_LONG_SESSION_INPUTS")
        .ok()
        .and_then(|n| n.parse().ok())
        .filter(|&n: &usize| n >= 100)
        .unwrap_or(3_000)
}

/// The time and the memory growth of a stretch of inputs.
#[derive(Debug)]
struct Stretch {
    time: Duration,
    /// Bytes held at its end less bytes held at its start.
    growth: isize,
}

fn held() -> isize {
    dq::metered::held().expect("the Metered allocator is installed")
}

/// Runs `step(0..inputs())`, measuring the first and the last tenth.
fn first_and_last_tenth(mut step: impl FnMut(usize)) -> (Stretch, Stretch) {
    let n = inputs();
    let tenth = n / 10;
    let measure = |range: std::ops::Range<usize>, step: &mut dyn FnMut(usize)| {
        let before = held();
        let start = Instant::now();
        for i in range {
            step(i);
        }
        Stretch {
            time: start.elapsed(),
            growth: held() - before,
        }
    };
    let first = measure(0..tenth, &mut step);
    for i in tenth..n - tenth {
        step(i);
    }
    let last = measure(n - tenth..n, &mut step);
    (first, last)
}

fn assert_constant_cost(what: &str, first: &Stretch, last: &Stretch) {
    let tenth = (inputs() / 10) as isize;
    eprintln!("{what}: first tenth {first:?}, last tenth {last:?}");
    // Thrice, not twice: the tests of this file share two cores, and one may still run in
    // the first tenth of another and be done by its last (a growing cost grows without end).
    assert!(
        last.time < first.time * 3,
        "{what}: the last tenth took {:?}, the first {:?}",
        last.time,
        first.time
    );
    // A few bytes per input may stay (a declaration's global slot); a growing session cost
    // kilobytes per input.
    assert!(
        last.growth / tenth < 64,
        "{what}: the last tenth kept {} bytes per input (the first {})",
        last.growth / tenth,
        first.growth / tenth
    );
}

fn session() -> Interpreter {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq.session_mut().allow_redeclare = true;
    for setup in [
        "real x = 0;",
        "int n = 0;",
        "real sq(real t) { return t * t; }",
        "dualquat M = motor(dual(pi/2, 1), quat(0, 0, 0, 1));",
    ] {
        dq.run("<input>", setup).expect("the setup runs");
    }
    dq
}

/// The inputs a student types: expressions echoed, assignments, loops, declarations, and
/// errors of every stage (syntax, type, runtime).
const REPL_INPUTS: [&str; 10] = [
    "x = x + 1",
    "sq(x) + 2",
    "for (int k = 0; k < 3; ++k) n += k;",
    "write(n);",
    "x +;",
    "undefined_thing(1);",
    "dual(1, 2) * dual(3, 4)",
    "{ x = x - 0.5; }",
    "real y = x * 2;",
    "int z = n # 0;",
];

#[test]
fn repl_inputs_cost_the_same_at_the_end_as_at_the_start() {
    let mut dq = session();
    let mut errors = 0;
    let (first, last) = first_and_last_tenth(|i| {
        let input = REPL_INPUTS[i % REPL_INPUTS.len()];
        assert!(!dq::syntax::is_incomplete(input), "{input}");
        match dq::repl::evaluate(&mut dq, input) {
            Ok(echo) => {
                if let Some(v) = echo {
                    assert!(!v.to_string().is_empty());
                }
            }
            Err(d) => {
                errors += 1;
                assert!(!dq.render(&d, false).is_empty());
                dq.release(d);
            }
        }
        // The REPL refreshes its completions after each input.
        assert!(!dq.session().visible_names().is_empty());
        dq.take_output();
    });
    // Every input did what it says: 3 of the 10 fail, and x moved by +1 and -0.5 each round.
    assert_eq!(errors, inputs() / 10 * 3);
    let rounds = (inputs() / REPL_INPUTS.len()) as f64;
    assert_eq!(dq.global("x").and_then(|v| v.as_real()), Some(rounds * 0.5));
    assert_eq!(
        dq.global("n").and_then(|v| v.as_int()),
        Some(3 * rounds as i64)
    );
    assert_constant_cost("REPL", &first, &last);
}

#[test]
fn eval_in_a_loop_costs_the_same_at_the_end_as_at_the_start() {
    let mut dq = session();
    let (first, last) = first_and_last_tenth(|i| {
        let v = dq.eval(&format!("sq({i}) + x")).expect("eval");
        assert_eq!(v.as_real(), Some((i * i) as f64), "input {i}");
        if i % 100 == 0 {
            let err = dq.eval("sq(\"not a number\")").unwrap_err();
            dq.release(err);
        }
        let _: Value = dq.eval("transform(M, (1, 0, 0))").expect("eval");
    });
    assert_constant_cost("eval", &first, &last);
}

/// A REPL redeclaration of a variable that no function refers to takes over its slot, so that
/// redeclaring costs nothing however often it is done; a variable that a function refers to
/// keeps its slot and value for that function.
#[test]
fn redeclaring_reuses_the_slot_of_an_unreferenced_variable() {
    let mut dq = session();
    dq.run("<input>", "real y = 1;").unwrap();
    let slots = dq.session().global_types.len();
    for i in 0..1000 {
        dq.run("<input>", &format!("real y = {i};")).unwrap();
    }
    assert_eq!(dq.session().global_types.len(), slots);
    assert_eq!(dq.global("y").and_then(|v| v.as_real()), Some(999.0));
    // Another type is another variable: a new slot.
    dq.run("<input>", "int y = 5;").unwrap();
    assert_eq!(dq.session().global_types.len(), slots + 1);
    // A function keeps the variable it refers to.
    dq.run("<input>", "real w = 1; real getw() { return w; }")
        .unwrap();
    dq.run("<input>", "real w = 2;").unwrap();
    assert_eq!(dq.eval("getw()").unwrap().as_real(), Some(1.0));
    assert_eq!(dq.eval("w").unwrap().as_real(), Some(2.0));
    // So does a closure made at the top level.
    dq.run(
        "<input>",
        "real v = 10; typedef real F(); F g = new real() { return v; };",
    )
    .unwrap();
    dq.run("<input>", "real v = 20;").unwrap();
    assert_eq!(dq.eval("g()").unwrap().as_real(), Some(10.0));
    assert_eq!(dq.eval("v").unwrap().as_real(), Some(20.0));
}

#[test]
fn a_block_at_the_top_level_gives_its_variables_slots_back() {
    let mut dq = session();
    dq.run("<input>", "for (int k = 0; k < 3; ++k) n += k;")
        .unwrap();
    let slots = dq.session().global_types.len();
    for _ in 0..1000 {
        dq.run(
            "<input>",
            "for (int k = 0; k < 3; ++k) { int j = k * 2; n += j; }",
        )
        .unwrap();
    }
    assert_eq!(dq.session().global_types.len(), slots + 1);
    assert_eq!(dq.global("n").and_then(|v| v.as_int()), Some(3 + 6 * 1000));
    // A closure made in a block keeps the variable it captured, whatever takes the slot after.
    dq.run(
        "<input>",
        "typedef int G(); G h; { int a = 5; h = new int() { return a; }; }",
    )
    .unwrap();
    dq.run("<input>", "{ int b = 7; n = b; } int c = 9;")
        .unwrap();
    assert_eq!(dq.eval("h()").unwrap().as_int(), Some(5));
    assert_eq!(dq.eval("c").unwrap().as_int(), Some(9));
    // A slot freed by a check that fails is not lost, nor given twice.
    assert!(dq
        .run("<input>", "{ int d = 1; } int e = undefined_thing;")
        .is_err());
    dq.run("<input>", "{ int f = 2; n = f; } int g2 = 3; int g3 = 4;")
        .unwrap();
    assert_eq!(dq.eval("g2 + g3 + c").unwrap().as_int(), Some(16));
    assert_eq!(dq.eval("h()").unwrap().as_int(), Some(5));
}

/// Releasing the diagnostics of an error inside an imported function keeps the import's
/// source: the function lives on, and its next error is shown at its place again.
#[test]
fn an_imported_function_keeps_its_source_after_its_error_is_released() {
    let dir = std::env::temp_dir().join(format!("dq-long-session-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let lib = dir.join("lib.dq");
    std::fs::write(
        &lib,
        "real f(real x) {\n  assert(x > 0, \"x must be positive\");\n  return x;\n}\n",
    )
    .unwrap();
    let mut dq = Interpreter::new();
    dq::repl::evaluate(&mut dq, &format!("import \"{}\";", lib.display())).unwrap();
    for attempt in 0..2 {
        let err = dq::repl::evaluate(&mut dq, "f(-1);").unwrap_err();
        let text = dq.render(&err, false);
        assert!(text.contains("lib.dq:2:3"), "attempt {attempt}: {text}");
        dq.release(err);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn variables_after_a_block_with_a_redeclaration_in_it_are_distinct() {
    // The redeclared variable leaves the block's table, so its slot is given back once.
    let mut dq = session();
    dq.run("<input>", "{ real a = 1; real a = 2; }").unwrap();
    dq.run("<input>", "real p = 3; real q = 4;").unwrap();
    assert_eq!(dq.eval("p").unwrap().as_real(), Some(3.0));
    assert_eq!(dq.eval("q").unwrap().as_real(), Some(4.0));
}
