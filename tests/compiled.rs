//! The compiled program: every closure kind the compiler makes (typed int, real, dualquat
//! and bool expressions, the fused operand shapes, statements, function bodies compiled for
//! their result, calls, array elements in their slot), each checked against a value computed
//! another way (by hand, in Rust, or by DQ's algebra called from Rust), errors inside fused
//! nodes with their spans, and limits hit inside fused loops.

use dq::algebra::DualQuat;
use dq::{Interpreter, Limits, Phase, Value};
use std::time::Duration;

fn interpreter() -> Interpreter {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq
}

fn output(source: &str) -> String {
    let mut dq = interpreter();
    if let Err(d) = dq.run("t.dq", source) {
        panic!("{}", dq.render(&d, false));
    }
    dq.take_output()
}

/// The runtime error's message and the source text its span covers.
fn failure(source: &str) -> (String, String) {
    failure_with(interpreter(), source)
}

fn failure_with(mut dq: Interpreter, source: &str) -> (String, String) {
    let err = dq.run("t.dq", source).expect_err("the program fails");
    let d = &err.items[0];
    assert_eq!(d.phase, Phase::Runtime, "{err}");
    let span = d.span.expect("the error is placed");
    let at = source[span.start as usize..span.end as usize].to_string();
    (d.message.clone(), at)
}

// ----- typed expressions -----

#[test]
fn int_operators_on_every_operand_kind() {
    // Constants, locals (in a function), globals and nodes on either side of each operator.
    let source = "int g = 7; int h = -3;\n\
        int f(int a, int b) {\n\
          return a + b * 2 - (a - 1) * (b + 1) + a * 3 - 4 * b + g * a - h * b + (a + g) * (b + h);\n\
        }\n\
        write(f(5, 9), f(-4, 2));\n\
        write(g % 3, -g % 3, g % -3, g # 2, -g # 2, g # -2, 2 ^ 10, (g + 1) % (h + 6));\n\
        int n = 11; write(n % 4, n # 4, -n, n < 2 ? n : n * 2);\n";
    let f = |a: i64, b: i64| {
        let (g, h) = (7, -3);
        a + b * 2 - (a - 1) * (b + 1) + a * 3 - 4 * b + g * a - h * b + (a + g) * (b + h)
    };
    // Asymptote's % and # round toward minus infinity.
    assert_eq!(
        output(source),
        format!(
            "{} {}\n1 2 -2 3 -4 -4 1024 2\n3 2 -11 22\n",
            f(5, 9),
            f(-4, 2)
        )
    );
}

#[test]
fn int_overflow_and_division_errors_keep_their_spans() {
    let (msg, at) = failure("int f(int n) { return n * n; }\nwrite(f(4000000000));");
    assert!(msg.contains("int overflow"), "{msg}");
    assert_eq!(at, "n * n");
    let (msg, at) = failure("int z = 0; int k = 5;\nwrite(k % z);");
    assert!(msg.contains("remainder by zero"), "{msg}");
    assert_eq!(at, "k % z");
    let (msg, at) = failure("int m = -9223372036854775807 - 1;\nint x = -m;");
    assert!(msg.contains("int overflow in -("), "{msg}");
    assert_eq!(at, "-m");
}

#[test]
fn real_expressions_conditionals_and_conversions() {
    let source = "real c = 1.5; int k = 3;\n\
        real f(real x, int n) { return n < 0 ? -x : x * n + c / 2 - (x - c) ^ 2 + n % 2; }\n\
        write(f(2.0, 3), f(2.0, -1), f(0.5, 2));\n\
        real r = 10; r -= 2.5; r *= 2; write(r, r % 4, -r);\n";
    let f = |x: f64, n: i64| {
        if n < 0 {
            -x
        } else {
            x * n as f64 + 1.5 / 2.0 - (x - 1.5).powi(2) + (n % 2) as f64
        }
    };
    let expected = format!(
        "{} {} {}\n15 3 -15\n",
        Value::Real(f(2.0, 3)),
        Value::Real(f(2.0, -1)),
        Value::Real(f(0.5, 2))
    );
    assert_eq!(output(source), expected);
    let (msg, at) = failure("real one = 1; real z = 0;\nwrite(one / z);");
    assert!(msg.contains("division by zero"), "{msg}");
    assert_eq!(at, "one / z");
}

#[test]
fn conditions_compare_every_plain_type_and_short_circuit() {
    let source = "int calls = 0;\n\
        bool noisy(bool b) { ++calls; return b; }\n\
        int i = 2; real x = 0.5; dualquat p = point((1, 2, 3)); dualquat q = point((1, 2, 3));\n\
        write(i < 3, i <= 1, i > 1, i >= 3, i == 2, i != 2);\n\
        write(x < 0.25, x <= 0.5, x > 0, x >= 1, x == 0.5, x != 0.5);\n\
        write(p == q, p != q, p == point((0, 0, 0)));\n\
        write(false && noisy(true), true || noisy(false), !(i < 3), calls);\n\
        write(noisy(true) && noisy(false), calls, i < 3 ? x < 1 : x > 1);\n";
    assert_eq!(
        output(source),
        "true false true false true false\n\
         false true true false true false\n\
         true false false\n\
         false true false 0\n\
         false 2 true\n"
    );
}

#[test]
fn dual_quaternion_products_fused_and_unfused_agree_with_the_algebra() {
    let source = "dualquat A = line((1, 0, 0), (0, 0, 1));\n\
        dualquat M = motor(dual(pi/40, pi/80), A);\n\
        dualquat Md = dagger(M);\n\
        dualquat P0 = point((2, 0, 0));\n\
        dualquat P = P0; dualquat Q = P0; dualquat R = P0;\n\
        dualquat twice(dualquat a, dualquat b) { return a * b; }\n\
        for (int n = 0; n < 100; ++n) P = M * P * Md;\n\
        for (int n = 0; n < 100; ++n) { dualquat t = M * Q; Q = t * Md; }\n\
        for (int n = 0; n < 100; n += 1) R = twice(twice(M, R), Md);\n\
        dualquat S = M + Md - M * Md; dualquat N = -M;\n";
    let mut dq = interpreter();
    dq.run("t.dq", source).unwrap();
    let get = |name: &str| match dq.global(name) {
        Some(Value::DualQuat(q)) => q,
        other => panic!("{name}: {other:?}"),
    };
    let (m, md, p0) = (get("M"), get("Md"), get("P0"));
    let mut p: DualQuat = p0;
    for _ in 0..100 {
        p = m * p * md;
    }
    assert_eq!(get("P"), p, "the fused store");
    assert_eq!(get("Q"), p, "two stores through a local");
    assert_eq!(get("R"), p, "calls returning dualquats");
    assert_eq!(get("S"), m + md - m * md);
    assert_eq!(get("N"), -m);
}

// ----- statements and function bodies -----

#[test]
fn every_way_of_writing_fib_computes_it() {
    let source = "int fa(int n) { return n < 2 ? n : fa(n - 1) + fa(n - 2); }\n\
        int fb(int n) { if (n < 2) return n; return fb(n - 1) + fb(n - 2); }\n\
        int fc(int n) { if (n < 2) return n; int a = fc(n - 1); int b = fc(n - 2); return a + b; }\n\
        int fd(int n) { if (n >= 2) { return fd(n - 1) + fd(n - 2); } else return n; }\n\
        typedef int F(int);\n\
        F fe; fe = new int(int n) { if (n < 2) return n; return fe(n - 1) + fe(n - 2); };\n\
        int ff(int n) { int a = 0, b = 1; for (int i = 0; i < n; ++i) { int t = a + b; a = b; b = t; } return a; }\n\
        real fr(int n) { if (n < 2) return n; return fr(n - 1) + fr(n - 2); }\n\
        write(fa(20), fb(20), fc(20), fd(20), fe(20), ff(20), fr(20));\n";
    assert_eq!(output(source), "6765 6765 6765 6765 6765 6765 6765\n");
}

/// A body's locals of each plain type, each declaration one closure with what follows it (a
/// call of one int argument inside it), between other statements; an error in a declared
/// call keeps its span.
#[test]
fn plain_locals_declared_in_a_body_of_every_type() {
    let source = "int twice(int n) { return 2 * n; }\n\
        real f(real x) {\n\
          real y = x * x;\n\
          write(y);\n\
          bool big = y > 10;\n\
          int k = twice(3);\n\
          dualquat q = point((1, 2, 3)) * point((4, 5, 6));\n\
          write(q);\n\
          if (big) return y + k;\n\
          return -y - k;\n\
        }\n\
        write(f(4), f(1));\n\
        write(point((1, 2, 3)) * point((4, 5, 6)));\n";
    let out = output(source);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 6, "{out}");
    assert_eq!(
        (lines[0], lines[2], lines[4]),
        ("16", "1", "22 -7"),
        "{out}"
    );
    // The local holds what the same product computes at top level.
    assert_eq!((lines[1], lines[3]), (lines[5], lines[5]), "{out}");
    let (msg, at) = failure(
        "int boom(int n) { return 1 # n; }\nint g(int n) { int a = boom(n); return a + 1; }\nwrite(g(0));",
    );
    assert!(msg.contains("division by zero"), "{msg}");
    assert_eq!(at, "1 # n");
}

#[test]
fn early_returns_in_every_position() {
    // Each function is written out in Rust below; both are asked for the same inputs.
    let source = "int a(int n) { if (n > 5) return 1; else if (n > 2) { return 2; } return 3; }\n\
        int b(int n) { if (n > 5) { int k = n * 2; return k; } int s = 0; while (true) { s += n; if (s > 10) return s; } return -1; }\n\
        int c(int n) { for (int i = 0; i < 100; ++i) if (i * i >= n) return i; return -1; }\n\
        int d(int n) { int i = 0; do { if (i == n) return i * 10; ++i; } while (i < 5); return -2; }\n\
        int e(int n) { int[] xs = {4, 8, 15, 16, 23, 42}; for (int x : xs) { if (x > n) return x; } return 0; }\n\
        int f(int n) { for (int i = n; i > 0; i -= 2) { if (i == 3) return 33; } return 7; }\n\
        string g(int n) { if (n == 0) return \"zero\"; for (int i = 1; i < 4; ++i) if (i == n) return \"small\"; return \"big\"; }\n\
        int t = 0; void h(int n) { if (n < 0) return; t += n; }\n\
        for (int n = -1; n < 9; ++n) { h(n); write(a(n), b(n), c(n), d(n), e(n), f(n), g(n), t); }\n";
    let a = |n: i64| {
        if n > 5 {
            1
        } else if n > 2 {
            2
        } else {
            3
        }
    };
    let b = |n: i64| {
        if n > 5 {
            return n * 2;
        }
        if n <= 0 {
            return i64::MIN; // loops forever in DQ: not asked
        }
        let mut s = 0;
        loop {
            s += n;
            if s > 10 {
                return s;
            }
        }
    };
    let c = |n: i64| (0..100).find(|i| i * i >= n).unwrap_or(-1);
    let d = |n: i64| if (0..5).contains(&n) { n * 10 } else { -2 };
    let e = |n: i64| {
        [4, 8, 15, 16, 23, 42]
            .into_iter()
            .find(|&x| x > n)
            .unwrap_or(0)
    };
    let f = |n: i64| {
        let mut i = n;
        while i > 0 {
            if i == 3 {
                return 33;
            }
            i -= 2;
        }
        7
    };
    let g = |n: i64| match n {
        0 => "zero",
        1..=3 => "small",
        _ => "big",
    };
    // b loops forever for n <= 0, so the DQ program adds 20 to such n first.
    let source = source.replace("write(a(n), b(n)", "write(a(n), b(n <= 0 ? n + 20 : n)");
    let mut t = 0;
    let mut expected = String::new();
    for n in -1..9 {
        if n >= 0 {
            t += n;
        }
        let bn = b(if n <= 0 { n + 20 } else { n });
        expected += &format!(
            "{} {} {} {} {} {} {} {}\n",
            a(n),
            bn,
            c(n),
            d(n),
            e(n),
            f(n),
            g(n),
            t
        );
    }
    assert_eq!(output(&source), expected);
}

#[test]
fn loops_break_and_continue() {
    let source = "int s = 0;\n\
        for (int i = 0; i < 20; ++i) { if (i % 3 == 0) continue; if (i > 14) break; s += i; }\n\
        int w = 0; int j = 0; while (j < 100) { ++j; if (j % 2 == 1) continue; if (j > 10) break; w += j; }\n\
        int d = 0; int k = 0; do { ++k; if (k == 2) continue; if (k == 6) break; d += k; } while (k < 100);\n\
        int e = 0; for (int x : new int[] {5, 6, 7, 8, 9}) { if (x == 6) continue; if (x == 9) break; e += x; }\n\
        int m = 0; for (int i = 0; i * i < 50; i = i + 1) { if (i == 2) continue; m += i; }\n\
        write(s, w, d, e, m);\n";
    let s: i64 = (0..20).filter(|i| i % 3 != 0 && *i <= 14).sum();
    let w: i64 = (1..=10).filter(|j| j % 2 == 0).sum();
    let d = 1 + 3 + 4 + 5;
    let e = 5 + 7 + 8;
    let m: i64 = (0..8).filter(|&i| i * i < 50 && i != 2).sum();
    assert_eq!(output(source), format!("{s} {w} {d} {e} {m}\n"));
}

#[test]
fn closures_capture_defaults_fill_and_calls_through_values() {
    let source = "typedef int F(int);\n\
        F counter(int start) { int n = start; return new int(int step) { n += step; return n; }; }\n\
        F c = counter(10); c(1); c(2); write(c(3));\n\
        F[] fs; for (int i = 0; i < 3; ++i) { int k = i * 10; fs.push(new int(int x) { return x + k; }); }\n\
        write(fs[0](1), fs[1](1), fs[2](1));\n\
        real scaled(real x, real by = 2) { return x * by; }\n\
        write(scaled(3), scaled(3, 4));\n\
        int twice(int x) { int inner() { return x * 2; } return inner(); }\n\
        write(twice(21));\n\
        typedef real R(real); R s = sqrt; write(s(16.0));\n";
    assert_eq!(output(source), "16\n1 11 21\n6 12\n42\n4\n");
}

#[test]
fn deep_recursion_in_statement_form_grows_the_stack_on_a_small_thread() {
    let program = "int down(int n) { if (n == 0) return 0; int r = 1 + down(n - 1); return r; }\n\
        real half(int n) { if (n == 0) return 0; return 0.5 + half(n - 1); }\n\
        write(down(20000), half(20000));\n";
    let out = std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(move || {
            let mut dq = Interpreter::new();
            dq.capture_output();
            dq.set_limits(Limits {
                max_call_depth: 100_000,
                max_memory: None,
                ..Limits::default()
            });
            dq.run("deep.dq", program)
                .map_err(|d| dq.render(&d, false))?;
            Ok::<_, String>(dq.take_output())
        })
        .unwrap()
        .join()
        .expect("the compiled program overflowed a 256 KiB stack");
    assert_eq!(out.unwrap(), "20000 10000\n");
}

// ----- arrays in their slots -----

#[test]
fn array_elements_in_their_slots_and_through_values() {
    let source = "int[] a; for (int i = 0; i < 10; ++i) a.push(i * i);\n\
        for (int i = 1; i < 10; ++i) a[i] = (a[i] + a[i - 1]) % 7;\n\
        real[] r = {0.5, 1.5}; real x = r[0] + r[1];\n\
        int[][] g = {{1, 2}, {3, 4}}; int y = g[1][0];\n\
        int[] b = a; b[0] = 99; int last = a[a.length - 1];\n\
        write(x, y, a[0], last, sum(a), sum(r));\n";
    let mut a: Vec<i64> = (0..10).map(|i| i * i).collect();
    for i in 1..10 {
        a[i] = (a[i] + a[i - 1]) % 7;
    }
    a[0] = 99; // arrays are shared: b is a
    let total: i64 = a.iter().sum();
    let mut dq = interpreter();
    dq.run("t.dq", source).unwrap();
    assert_eq!(dq.take_output(), format!("2 3 99 {} {total} 2\n", a[9]));
    let held: Vec<i64> = match dq.global("a") {
        Some(Value::Array(items)) => items.borrow().iter().filter_map(Value::as_int).collect(),
        other => panic!("{other:?}"),
    };
    assert_eq!(held, a);
}

#[test]
fn index_errors_in_fused_nodes_keep_their_spans() {
    let (msg, at) = failure("int[] a = {1, 2, 3}; int i = 5;\nwrite(a[i]);");
    assert_eq!(msg, "index 5 is out of range for an array of length 3");
    assert_eq!(at, "i");
    let (msg, at) = failure("int[] a = {1, 2, 3}; int i = 3;\nint s = a[i - 4] + 1;");
    assert_eq!(msg, "index -1 is out of range for an array of length 3");
    assert_eq!(at, "i - 4");
    let (msg, at) = failure("real[] a = {1, 2}; int i = 2;\na[i] = 4;");
    assert_eq!(msg, "index 2 is out of range for an array of length 2");
    assert_eq!(at, "i");
}

// ----- fused loops: errors and limits -----

#[test]
fn a_counting_loop_overflowing_its_counter_says_where() {
    let (msg, at) =
        failure("int big = 9223372036854775807;\nfor (int i = big - 2; i <= big; ++i) {}");
    assert!(msg.contains("int overflow"), "{msg}");
    assert_eq!(at, "++i");
}

#[test]
fn the_step_limit_stops_a_fused_loop_at_the_loop() {
    let mut dq = interpreter();
    dq.set_limits(Limits {
        max_steps: Some(10_000),
        ..Limits::default()
    });
    let source = "dualquat M = motor(dual(pi/40, pi/80), line((1, 0, 0), (0, 0, 1)));\n\
        dualquat Md = dagger(M); dualquat P = point((2, 0, 0));\n\
        for (int n = 0; n < 1000000; ++n) P = M * P * Md;";
    let (msg, at) = failure_with(dq, source);
    assert!(msg.contains("step limit"), "{msg}");
    assert!(at.starts_with("for (int n = 0;"), "{at}");
}

#[test]
fn an_interrupt_and_the_time_limit_stop_fused_loops() {
    let dq = interpreter();
    let handle = dq.interrupt_handle();
    let stopper = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(100));
        handle.interrupt();
    });
    let (msg, _) = failure_with(
        dq,
        "int s = 0; for (int i = 0; i < 2000000000; ++i) s = (s + i) % 7;",
    );
    stopper.join().unwrap();
    assert!(msg.contains("interrupted"), "{msg}");
    let mut dq = interpreter();
    dq.set_limits(Limits {
        timeout: Some(Duration::from_millis(100)),
        ..Limits::default()
    });
    let (msg, _) = failure_with(
        dq,
        "int f(int n) { if (n < 2) return n; return f(n - 1) + f(n - 2); }\nwrite(f(60));",
    );
    assert!(msg.contains("time limit"), "{msg}");
}

#[test]
fn prefix_and_postfix_updates_yield_the_new_and_the_old_value() {
    let source = "int i = 5; int j = i++; write(i, j, ++i, i--, i);\n\
        real x = 1.5; real y = x++; write(x, y, --x);\n\
        int f(int n) { int k = n; int old = k--; return old * 10 + k; }\n\
        write(f(7));\n";
    assert_eq!(output(source), "6 5 7 7 6\n2.5 1.5 1.5\n76\n");
}

/// A function of thousands of early returns compiles to a chain of conditionals as deep:
/// compiling, running and freeing it grow the stack instead of overflowing it.
#[test]
fn a_long_chain_of_early_returns_runs_on_a_small_thread() {
    let body: String = (0..5000)
        .map(|i| format!("  if (n == {i}) return {i} * 2;\n"))
        .collect();
    let program =
        format!("int f(int n) {{\n{body}  return -1;\n}}\nwrite(f(0), f(4999), f(5000));\n");
    let out = std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(move || {
            let mut dq = Interpreter::new();
            dq.capture_output();
            dq.set_limits(Limits {
                max_memory: None,
                ..Limits::default()
            });
            dq.run("chain.dq", &program)
                .map_err(|d| dq.render(&d, false))?;
            Ok::<_, String>(dq.take_output())
        })
        .unwrap()
        .join()
        .expect("the compiled chain overflowed a 256 KiB stack");
    assert_eq!(out.unwrap(), "0 9998 -1\n");
}

/// 5,000 declarations in a body nest 5,000 closures deep (each runs what follows it): they
/// run, and are freed, on a small thread.
#[test]
fn a_long_run_of_declarations_runs_on_a_small_thread() {
    let body: String = (1..5000)
        .map(|i| format!("  int v{i} = v{} + {i};\n", i - 1))
        .collect();
    let program =
        format!("int f(int n) {{\n  int v0 = n;\n{body}  return v4999;\n}}\nwrite(f(0), f(7));\n");
    let out = std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(move || {
            let mut dq = Interpreter::new();
            dq.capture_output();
            dq.set_limits(Limits {
                max_memory: None,
                ..Limits::default()
            });
            dq.run("decls.dq", &program)
                .map_err(|d| dq.render(&d, false))?;
            Ok::<_, String>(dq.take_output())
        })
        .unwrap()
        .join()
        .expect("the compiled declarations overflowed a 256 KiB stack");
    // v4999 = n + (1 + 2 + … + 4999).
    assert_eq!(out.unwrap(), "12497500 12497507\n");
}

#[test]
fn sum_adds_ints_and_reals_in_place_and_reports_an_overflow() {
    assert_eq!(
        output("int[] a = {1, -2, 40}; real[] r = {0.25, 0.5}; write(sum(a), sum(r));"),
        "39 0.75\n"
    );
    let (msg, _) = failure("int[] a = {9223372036854775807, 1};\nwrite(sum(a));");
    assert!(msg.contains("int overflow"), "{msg}");
}

#[test]
fn a_push_in_its_slot_keeps_to_the_array_length_limit() {
    let mut dq = interpreter();
    dq.set_limits(Limits {
        max_array_len: 5,
        ..Limits::default()
    });
    let (msg, at) = failure_with(
        dq,
        "int[] a; for (int i = 0; i < 10; ++i) a.push(i);\nwrite(a.length);",
    );
    assert_eq!(msg, "array of 6 elements exceeds the limit of 5");
    assert_eq!(at, "a.push(i)");
}

// ----- the IR's plain types -----

/// The closure kinds compiling and running `source` made.
fn kinds_made(source: &str) -> std::collections::BTreeSet<&'static str> {
    dq::eval::census::start();
    let mut dq = interpreter();
    let result = dq.run("t.dq", source);
    let made = dq::eval::census::take();
    if let Err(d) = result {
        panic!("{}", dq.render(&d, false));
    }
    made
}

#[test]
fn a_conditional_of_any_plain_type_runs_plain_wherever_its_value_goes() {
    // The checker keeps each node's plain type in the IR (`Ex::plain`), so a conditional of
    // variables (whose form says nothing of their type) runs unboxed for every type the
    // compiler holds plain, not only ints, even stored, declared or passed in a boxed place.
    for (ty, a, b, kind, printed) in [
        ("int", "3", "4", "int Ternary", "3 4"),
        ("real", "1.5", "2.25", "real Ternary", "1.5 2.25"),
        ("bool", "true", "false", "bool Ternary", "true false"),
        (
            "dualquat",
            "dualquat(quat(1, 0, 0, 0), quat(0, 1, 2, 3))",
            "dualquat(quat(0, 1, 0, 0), quat(0, 0, 0, 0))",
            "dualquat Ternary",
            "",
        ),
    ] {
        let source = format!(
            "{ty} a = {a}; {ty} b = {b}; bool c = true;\n\
             {ty} r = c ? a : b; {ty} s; s = !c ? a : b;\n\
             {}",
            if printed.is_empty() {
                "write(r == a && s == b);".to_string()
            } else {
                "write(r, s);".to_string()
            }
        );
        let made = kinds_made(&source);
        assert!(made.contains(kind), "{ty}: {made:?}");
        assert!(!made.contains("boxed Ternary"), "{ty}: {made:?}");
        let expected = if printed.is_empty() { "true" } else { printed };
        assert_eq!(output(&source), format!("{expected}\n"), "{ty}");
    }
    // A conditional of a type held boxed stays boxed, and gives the same values.
    let source = "pair a = (1, 2); pair b = (3, 4); bool c = false; pair r = c ? a : b; write(r);";
    assert!(kinds_made(source).contains("boxed Ternary"));
    assert_eq!(output(source), "(3,4)\n");
}
