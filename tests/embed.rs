//! The embedding API as a host uses it: run, eval, globals, native functions, output,
//! pictures and limits.

use dq::algebra::{Dual, DualQuat, Quat, Vec2, Vec3};
use dq::{Interpreter, Limits, Phase, Type, Value};
use std::rc::Rc;
use std::time::{Duration, Instant};

fn interpreter() -> Interpreter {
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

// ----- running and diagnostics -----

#[test]
fn run_succeeds_and_state_persists_between_runs() {
    let mut dq = interpreter();
    dq.run("a.dq", "int n = 2; real f(real x) { return n * x; }")
        .unwrap();
    dq.run("b.dq", "write(f(1.5)); n = 10;").unwrap();
    assert_eq!(dq.take_output(), "3\n");
    assert_eq!(dq.eval("f(1)").unwrap().as_real(), Some(10.0));
}

#[test]
fn errors_are_diagnostics_with_phases_spans_and_renderings() {
    let mut dq = interpreter();
    let err = dq
        .run("lesson.dq", "int x = 1;\nreal y = x + \"a\";\n")
        .unwrap_err();
    assert_eq!(err.exit_code(), 1);
    assert_eq!(err.items.len(), 1);
    let d = &err.items[0];
    assert_eq!(d.phase, Phase::Type);
    assert!(d.span.is_some());
    let plain = dq.render(&err, false);
    assert!(plain.contains("lesson.dq:2:"), "{plain}");
    assert!(plain.contains("real y = x + \"a\";"), "{plain}");
    assert!(!plain.contains('\x1b'), "{plain}");
    let coloured = dq.render(&err, true);
    assert!(coloured.contains('\x1b'), "{coloured}");
    // Display gives the messages without source.
    assert!(err.to_string().contains("type error"), "{err}");
}

#[test]
fn syntax_errors_recover_and_nothing_runs() {
    let mut dq = interpreter();
    let err = dq
        .run("s.dq", "write(\"ran\");\nint x = ;\nreal = 2;\n")
        .unwrap_err();
    assert!(err.items.len() >= 2, "{err}");
    assert_eq!(err.items[0].phase, Phase::Syntax, "{err}");
    assert_eq!(dq.take_output(), "");
}

#[test]
fn a_runtime_error_keeps_earlier_state_and_shows_call_sites() {
    let mut dq = interpreter();
    let err = dq
        .run(
            "r.dq",
            "int kept = 7;\nint at(int[] a, int i) { return a[i]; }\nat(new int[2], 5);\n",
        )
        .unwrap_err();
    assert_eq!(err.items[0].phase, Phase::Runtime);
    assert!(!err.items[0].secondary.is_empty(), "{err:?}");
    let text = dq.render(&err, false);
    assert!(text.contains("called from here"), "{text}");
    assert_eq!(dq.global("kept").unwrap().as_int(), Some(7));
}

#[test]
fn check_runs_nothing_and_keeps_nothing() {
    let mut dq = interpreter();
    dq.check("c.dq", "int fresh = 1; write(fresh);").unwrap();
    assert_eq!(dq.take_output(), "");
    assert!(dq.global("fresh").is_none());
    assert!(dq.eval("fresh").is_err());
}

#[test]
fn run_path_reads_a_file_and_reports_a_missing_one_as_io() {
    let dir = std::env::temp_dir().join(format!("dq-embed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("lesson.dq");
    std::fs::write(&path, "write(quat(1,2,3,4) * quat(0,1,0,0));").unwrap();
    let mut dq = interpreter();
    dq.run_path(&path).unwrap();
    assert_eq!(dq.take_output(), "-2+1i+4j-3k\n");
    let err = dq.run_path(&dir.join("missing.dq")).unwrap_err();
    assert_eq!(err.exit_code(), 2);
    assert_eq!(err.items[0].phase, Phase::Io);
    let _ = dq.render(&err, false);
    let _ = std::fs::remove_dir_all(&dir);
}

// ----- values -----

#[test]
fn eval_gives_values_of_every_type() {
    let mut dq = interpreter();
    assert_eq!(dq.eval("1 < 2").unwrap().as_bool(), Some(true));
    assert_eq!(dq.eval("7 # 2").unwrap().as_int(), Some(3));
    assert_eq!(dq.eval("7 / 2").unwrap().as_real(), Some(3.5));
    assert_eq!(
        dq.eval("(1, 2) + (3, 4)").unwrap().as_pair(),
        Some(Vec2 { x: 4.0, y: 6.0 })
    );
    assert_eq!(
        dq.eval("(1, 2, 3) * 2").unwrap().as_triple(),
        Some(Vec3::new(2.0, 4.0, 6.0))
    );
    assert_eq!(
        dq.eval("dual(1, 2) * dual(3, 4)").unwrap().as_dual(),
        Some(Dual { a: 3.0, b: 10.0 })
    );
    assert_eq!(
        dq.eval("quat(0, 1, 0, 0) * quat(0, 0, 1, 0)")
            .unwrap()
            .as_quat(),
        Some(Quat {
            w: 0.0,
            x: 0.0,
            y: 0.0,
            z: 1.0
        })
    );
    let m: DualQuat = dq
        .eval("translator(2, (1, 0, 0))")
        .unwrap()
        .as_dualquat()
        .unwrap();
    assert_eq!(m.q.w, 1.0);
    assert!(close(m.qo.x, -1.0) || close(m.qo.x, 1.0), "{m:?}");
    assert_eq!(dq.eval("\"a\" + \"b\"").unwrap().as_str(), Some("ab"));
    let a = dq.eval("new real[] {1, 2.5}").unwrap().as_array().unwrap();
    assert_eq!(a, vec![Value::Real(1.0), Value::Real(2.5)]);
    assert!(dq.eval("red").unwrap().as_pen().is_some());
    assert!(dq.eval("(0,0)--(1,1)").unwrap().as_path().is_some());
    assert!(dq.eval("(0,0,0)--(1,1,1)").unwrap().as_path3().is_some());
    assert!(dq
        .eval("currentprojection")
        .unwrap()
        .as_projection()
        .is_some());
    dq.run("g.dq", "real g(real x) { return x; }").unwrap();
    let g = dq.eval("g").unwrap();
    assert_eq!(g.as_function().unwrap().name(), "g");
    assert!(dq.eval("write(1)").unwrap().is_void());
}

#[test]
fn accessors_do_not_convert_between_types() {
    let v = Value::Int(3);
    assert_eq!(v.as_int(), Some(3));
    assert_eq!(v.as_real(), Some(3.0), "int widens to real");
    assert_eq!(v.as_bool(), None);
    assert_eq!(v.as_dual(), None);
    assert_eq!(Value::Real(1.0).as_int(), None);
    assert_eq!(Value::Real(1.0).as_dual(), None);
    assert_eq!(Value::string("x").as_array(), None);
    assert_eq!(Value::Void.as_str(), None);
    assert!(Value::Void.is_void());
}

#[test]
fn values_convert_from_rust_types() {
    assert_eq!(Value::from(2.5), Value::Real(2.5));
    assert_eq!(Value::from(2i64), Value::Int(2));
    assert_eq!(Value::from(2i32), Value::Int(2));
    assert_eq!(Value::from(true), Value::Bool(true));
    assert_eq!(Value::from("s"), Value::string("s"));
    assert_eq!(
        Value::from(vec![1.0, 2.0]),
        Value::array(vec![Value::Real(1.0), Value::Real(2.0)])
    );
    let d = Dual { a: 1.0, b: 0.0 };
    assert_eq!(Value::from(d).as_dual(), Some(d));
}

#[test]
fn shared_arrays_are_seen_by_the_script() {
    let mut dq = interpreter();
    dq.run("a.dq", "int[] xs = {1, 2};").unwrap();
    let xs = dq.global("xs").unwrap();
    xs.as_shared_array()
        .unwrap()
        .borrow_mut()
        .push(Value::Int(3));
    assert_eq!(dq.eval("xs.length").unwrap().as_int(), Some(3));
}

// ----- globals -----

#[test]
fn set_global_value_infers_the_type() {
    let mut dq = interpreter();
    let dq_m = DualQuat {
        q: Quat {
            w: 1.0,
            x: 0.0,
            y: 0.0,
            z: 0.0,
        },
        qo: Quat {
            w: 0.0,
            x: 0.5,
            y: 0.0,
            z: 0.0,
        },
    };
    dq.set_global_value("b", true.into()).unwrap();
    dq.set_global_value("n", 4i64.into()).unwrap();
    dq.set_global_value("x", 0.5.into()).unwrap();
    dq.set_global_value("p", Vec2 { x: 1.0, y: 2.0 }.into())
        .unwrap();
    dq.set_global_value("t", Vec3::new(1.0, 2.0, 3.0).into())
        .unwrap();
    dq.set_global_value("d", Dual { a: 1.0, b: 1.0 }.into())
        .unwrap();
    dq.set_global_value(
        "q",
        Quat {
            w: 0.0,
            x: 1.0,
            y: 0.0,
            z: 0.0,
        }
        .into(),
    )
    .unwrap();
    dq.set_global_value("M", dq_m.into()).unwrap();
    dq.set_global_value("s", "hi".into()).unwrap();
    dq.set_global_value("xs", vec![1.0, 2.0].into()).unwrap();
    dq.set_global_value("grid", Value::array(vec![vec![1i64].into()]))
        .unwrap();
    dq.run(
        "g.dq",
        "write(b, n + 1, x * 2, p.x, t.z, d * d, q * q, s + \"!\", xs[1], grid[0][0]);\n\
         triple moved = topoint(M * point((0, 0, 0)) * dagger(M));\n",
    )
    .unwrap();
    assert_eq!(dq.take_output(), "true 5 1 1 3 1+2ε -1+0i+0j+0k hi! 2 1\n");
    assert!(dq.global("moved").unwrap().as_triple().is_some());
    assert_eq!(dq.type_of("grid").unwrap().to_string(), "int[][]");
}

#[test]
fn set_global_value_refuses_what_it_cannot_type() {
    let mut dq = interpreter();
    assert!(dq.set_global_value("v", Value::Void).is_err());
    assert!(dq.set_global_value("e", Value::array(vec![])).is_err());
    assert!(dq
        .set_global_value("m", Value::array(vec![Value::Int(1), Value::Real(1.0)]))
        .is_err());
    // With the type given, an empty array is fine.
    dq.set_global("e", Value::array(vec![]), Type::Array(Rc::new(Type::Dual)));
    dq.run("e.dq", "e.push(dual(1, 2)); write(e.length);")
        .unwrap();
    assert_eq!(dq.take_output(), "1\n");
}

#[test]
fn globals_are_read_and_replaced() {
    let mut dq = interpreter();
    dq.run("g.dq", "real r = 1; r += 1;").unwrap();
    assert_eq!(dq.global("r").unwrap().as_real(), Some(2.0));
    dq.set_global_value("r", Value::Real(10.0)).unwrap();
    assert_eq!(dq.eval("r + 1").unwrap().as_real(), Some(11.0));
    // A different type replaces the declaration.
    dq.set_global_value("r", Value::string("now a string"))
        .unwrap();
    assert_eq!(dq.type_of("r").unwrap(), Type::String);
    assert!(dq.check("g.dq", "real z = r;").is_err());
    assert!(dq.global("never").is_none());
}

#[test]
fn globals_captured_by_closures_read_through_the_cell() {
    let mut dq = interpreter();
    dq.run(
        "c.dq",
        "int counter = 0; void bump() { ++counter; } bump(); bump();",
    )
    .unwrap();
    assert_eq!(dq.global("counter").unwrap().as_int(), Some(2));
}

// ----- native functions -----

fn with_natives() -> Interpreter {
    let mut dq = interpreter();
    dq.register("real twice(real x)", |a| {
        Ok(Value::Real(2.0 * a[0].as_real().unwrap()))
    })
    .unwrap();
    dq.register("string twice(string s)", |a| {
        Ok(Value::string(a[0].as_str().unwrap().repeat(2)))
    })
    .unwrap();
    dq.register("dual twice(dual d)", |a| {
        let d = a[0].as_dual().unwrap();
        Ok(Value::Dual(Dual {
            a: 2.0 * d.a,
            b: 2.0 * d.b,
        }))
    })
    .unwrap();
    dq.register("real checked_sqrt(real x)", |a| {
        let x = a[0].as_real().unwrap();
        if x < 0.0 {
            Err(format!("checked_sqrt of a negative number ({x})"))
        } else {
            Ok(Value::Real(x.sqrt()))
        }
    })
    .unwrap();
    dq.register("real magnify(real x, real by = 10)", |a| {
        Ok(Value::Real(
            a[0].as_real().unwrap() * a[1].as_real().unwrap(),
        ))
    })
    .unwrap();
    dq.register("real[] range(int n)", |a| {
        let n = a[0].as_int().unwrap();
        Ok(Value::array(
            (0..n).map(|i| Value::Real(i as f64)).collect(),
        ))
    })
    .unwrap();
    dq
}

#[test]
fn natives_are_called_with_converted_arguments() {
    let mut dq = with_natives();
    dq.run(
        "n.dq",
        "write(twice(2), twice(\"ab\"), twice(dual(1, 2)), magnify(2), magnify(2, 3), range(3));",
    )
    .unwrap();
    assert_eq!(dq.take_output(), "4 abab 2+4ε 20 6 {0,1,2}\n");
    assert_eq!(dq.type_of("twice(1)").unwrap(), Type::Real);
    assert_eq!(dq.type_of("twice(\"x\")").unwrap(), Type::String);
}

#[test]
fn natives_can_overload_built_ins() {
    let mut dq = interpreter();
    dq.register("string sin(string s)", |a| {
        Ok(Value::string(format!("sin of {}", a[0].as_str().unwrap())))
    })
    .unwrap();
    assert_eq!(dq.eval("sin(\"x\")").unwrap().as_str(), Some("sin of x"));
    assert_eq!(dq.eval("sin(0)").unwrap().as_real(), Some(0.0));
}

#[test]
fn calling_a_native_with_wrong_types_is_a_type_error() {
    let mut dq = with_natives();
    for bad in [
        "twice(true);",
        "twice(quat(1, 0, 0, 0));",
        "real r = twice(\"s\");",
        "checked_sqrt();",
        "checked_sqrt(1, 2);",
        "range(1.5);",
    ] {
        let err = dq.run("bad.dq", bad).unwrap_err();
        assert!(
            err.items.iter().all(|d| d.phase == Phase::Type),
            "{bad}: {err}"
        );
        let text = dq.render(&err, false);
        assert!(text.contains("bad.dq:1:"), "{text}");
    }
}

#[test]
fn a_native_error_is_a_spanned_runtime_error() {
    let mut dq = with_natives();
    let source = "real ok = checked_sqrt(4);\nreal bad = checked_sqrt(-1);\n";
    let err = dq.run("native.dq", source).unwrap_err();
    let d = &err.items[0];
    assert_eq!(d.phase, Phase::Runtime);
    assert_eq!(d.message, "checked_sqrt of a negative number (-1)");
    let span = d.span.expect("the error is placed");
    let at = &source[span.start as usize..span.end as usize];
    assert!(at.starts_with("checked_sqrt(-1"), "{at:?}");
    let text = dq.render(&err, false);
    assert!(text.contains("native.dq:2:"), "{text}");
    assert_eq!(dq.global("ok").unwrap().as_real(), Some(2.0));
}

#[test]
fn a_native_error_inside_a_function_shows_the_call_sites() {
    let mut dq = with_natives();
    let err = dq
        .run(
            "native.dq",
            "real f(real x) { return checked_sqrt(x); }\nf(-2);\n",
        )
        .unwrap_err();
    assert!(dq.render(&err, false).contains("called from here"));
}

#[test]
fn natives_are_function_values() {
    let mut dq = with_natives();
    dq.run(
        "f.dq",
        "real apply(real f(real), real x) { return f(x); }\nwrite(apply(twice, 4));",
    )
    .unwrap();
    assert_eq!(dq.take_output(), "8\n");
}

#[test]
fn a_bad_signature_is_refused() {
    let mut dq = interpreter();
    assert!(dq.register("not a signature", |_| Ok(Value::Void)).is_err());
    assert!(dq.register("real f(", |_| Ok(Value::Void)).is_err());
}

// ----- output and pictures -----

#[test]
fn output_is_captured_and_taken() {
    let mut dq = interpreter();
    dq.run("o.dq", "write(1); write(\"a\", 2.5);").unwrap();
    assert_eq!(dq.take_output(), "1\na 2.5\n");
    assert_eq!(dq.take_output(), "");
    dq.run("o.dq", "write(dual(0, 1));").unwrap();
    assert_eq!(dq.take_output(), "0+1ε\n");
    // Output written before an error is kept.
    assert!(dq.run("o.dq", "write(\"before\"); assert(false);").is_err());
    assert_eq!(dq.take_output(), "before\n");
}

#[test]
fn the_picture_comes_as_png_bytes() {
    let mut dq = interpreter();
    dq.run(
        "p.dq",
        "dualquat M = motor(dual(pi/2, 1), line((0,0,0), (0,0,1)));\n\
         draw((0,0,0)--(1,0,0), red);\n\
         draw(topoint(M*point((1,0,0))*dagger(M))--(0,0,0), blue);\n",
    )
    .unwrap();
    let png = dq.png().unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(png.len() > 100);
    // An empty picture renders too.
    let mut empty = interpreter();
    assert_eq!(&empty.png().unwrap()[..4], b"\x89PNG");
}

// ----- limits -----

fn limited(limits: Limits) -> Interpreter {
    let mut dq = interpreter();
    dq.set_limits(limits);
    dq
}

#[test]
fn the_step_limit_ends_a_runaway_loop() {
    let mut dq = limited(Limits {
        max_steps: Some(10_000),
        ..Limits::default()
    });
    let err = dq.run("loop.dq", "while (true) {}").unwrap_err();
    assert_eq!(err.items[0].phase, Phase::Runtime);
    assert!(err.to_string().contains("step limit"), "{err}");
    assert!(err.items[0].span.is_some(), "{err:?}");
    // The count starts afresh for the next run and eval.
    dq.run("ok.dq", "for (int i = 0; i < 9000; ++i) {}")
        .unwrap();
    dq.run("ok.dq", "for (int i = 0; i < 9000; ++i) {}")
        .unwrap();
    assert!(dq.eval("1 + 1").is_ok());
    assert_eq!(dq.limits().max_steps, Some(10_000));
}

#[test]
fn the_time_limit_ends_a_runaway_loop() {
    let mut dq = limited(Limits {
        timeout: Some(Duration::from_millis(200)),
        ..Limits::default()
    });
    let start = Instant::now();
    let err = dq
        .run("loop.dq", "int i; while (true) { ++i; }")
        .unwrap_err();
    assert!(err.to_string().contains("time limit"), "{err}");
    assert!(start.elapsed() < Duration::from_secs(10));
    // Recursion without loops is timed too.
    let err = dq
        .run(
            "fib.dq",
            "int fib(int n) { return n < 2 ? n : fib(n-1) + fib(n-2); } fib(60);",
        )
        .unwrap_err();
    assert!(err.to_string().contains("time limit"), "{err}");
}

#[test]
fn the_call_depth_limit_ends_deep_recursion() {
    let mut dq = limited(Limits {
        max_call_depth: 50,
        ..Limits::default()
    });
    let err = dq
        .run("r.dq", "int f(int n) { return f(n + 1); }\nf(0);")
        .unwrap_err();
    assert!(
        err.to_string().contains("recursion too deep: more than 50"),
        "{err}"
    );
    let text = dq.render(&err, false);
    assert!(text.contains("times, recursively"), "{text}");
    assert!(dq.eval("f").is_ok());
}

#[test]
fn default_limits_end_deep_recursion_without_overflowing_the_stack() {
    let mut dq = interpreter();
    let err = dq
        .run("r.dq", "real f(real n) { return 1 + f(n + 1); }\nf(0);")
        .unwrap_err();
    assert!(err.to_string().contains("recursion too deep"), "{err}");
}

#[test]
fn the_array_limit_ends_huge_arrays() {
    let mut dq = limited(Limits {
        max_array_len: 1000,
        ..Limits::default()
    });
    let err = dq.run("a.dq", "real[] a = new real[10^9];").unwrap_err();
    assert!(
        err.to_string().contains("exceeds the limit of 1000"),
        "{err}"
    );
    let err = dq.run("a.dq", "int[] b; for (;;) b.push(1);").unwrap_err();
    assert!(
        err.to_string().contains("exceeds the limit of 1000"),
        "{err}"
    );
    dq.run("a.dq", "real[] ok = new real[1000];").unwrap();
}

#[test]
fn the_output_limit_ends_huge_output() {
    let mut dq = limited(Limits {
        max_output: 1000,
        ..Limits::default()
    });
    let err = dq
        .run("o.dq", "while (true) write(\"0123456789\");")
        .unwrap_err();
    assert!(err.to_string().contains("output limit"), "{err}");
    let out = dq.take_output();
    assert!(out.len() <= 1000 && out.len() > 900, "{}", out.len());
    // A new run may write again.
    dq.run("o.dq", "write(\"again\");").unwrap();
    assert_eq!(dq.take_output(), "again\n");
}

#[test]
fn a_host_method_of_a_built_in_type_takes_its_receiver_first_and_named_defaults() {
    let mut dq = dq::Interpreter::new();
    // z.along(w, scale=k): the receiver arrives as the first argument.
    dq.register("real pair.along(pair w, real scale = 1)", |a| {
        let (z, w) = (a[0].as_pair().unwrap(), a[1].as_pair().unwrap());
        Ok(Value::Real(
            (z.x * w.x + z.y * w.y) * a[2].as_real().unwrap(),
        ))
    })
    .unwrap();
    assert_eq!(
        dq.eval("(1, 2).along((3, 4))").unwrap().as_real(),
        Some(11.0)
    );
    dq.run("t.dq", "pair z = (1, 2);").unwrap();
    assert_eq!(
        dq.eval("z.along(scale = 2, w = (3, 4))").unwrap().as_real(),
        Some(22.0)
    );
    // Not a function of its own name, and only of its own type.
    assert!(dq.check("t.dq", "along((1, 2), (3, 4));").is_err());
    let err = dq.check("t.dq", "triple t; t.along((3, 4));").unwrap_err();
    assert!(
        dq.render(&err, false)
            .contains("triple has no method `along`"),
        "{}",
        dq.render(&err, false)
    );
    let err = dq.check("t.dq", "(1, 2).along(\"x\", 2);").unwrap_err();
    let text = dq.render(&err, false);
    assert!(
        text.contains("argument `w` of `pair.along` must be pair, found string"),
        "{text}"
    );
}

#[test]
fn a_host_chooses_where_a_movie_is_written() {
    let dir = std::env::temp_dir().join(format!("dq-embed-movie-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("frames.png");
    let mut dq = dq::Interpreter::new();
    dq.set_default_movie_output(&path);
    dq.run(
        "m.dq",
        "animation a; for (int k = 0; k < 3; ++k) { dot((k, 0)); a.add(); erase(); } a.movie();",
    )
    .unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let control = reader.info().animation_control.unwrap();
    assert_eq!((control.num_frames, control.num_plays), (3, 0));
    std::fs::remove_dir_all(&dir).unwrap();
}
