//! A host program embedding DQ: `cargo run --example embed`.
//!
//! It runs a screw-motion script, reads a dualquat global back, registers a native Rust
//! function that the script calls, captures what the script writes, sets limits and shows a
//! runaway loop ending in a clear error, and takes the picture as PNG bytes.

use dq::{Interpreter, Limits, Value};
use std::time::Duration;

const SCREW: &str = r#"
// A screw motion about the z axis: a quarter turn and a rise of 1 per step.
dualquat axis = line((0, 0, 0), (0, 0, 1));
dualquat M = motor(dual(pi/2, 1), axis);
dualquat P = point((1, 0, 0));
path3 trail = topoint(P);
for (int i = 0; i < steps; ++i) {
    P = M * P * dagger(M);
    trail = trail -- topoint(P);
}
write("after", steps, "steps:", topoint(P));
write("distance from the axis:", radius(topoint(P)));
draw(trail, blue);
"#;

fn main() {
    let mut dq = Interpreter::new();

    // `write` goes into a buffer instead of stdout.
    dq.capture_output();

    // A native function with a typed signature: the checker sees it like a built-in.
    dq.register("real radius(triple p)", |args| {
        let p = args[0].as_triple().expect("the checker passes a triple");
        Ok(Value::Real(p.x.hypot(p.y)))
    })
    .expect("a valid signature");

    // A global set by the host, its type inferred from the value.
    dq.set_global_value("steps", Value::Int(4))
        .expect("an int has a type");

    match dq.run("screw.dq", SCREW) {
        Ok(()) => print!("the script wrote:\n{}", dq.take_output()),
        Err(diags) => {
            eprint!("{}", dq.render(&diags, true));
            std::process::exit(diags.exit_code());
        }
    }

    // Read the motor back as a dual quaternion.
    let m = dq
        .global("M")
        .and_then(|v| v.as_dualquat())
        .expect("M is a dualquat");
    println!(
        "M = {}  (primal w = {:.4}, dual z = {:.4})",
        Value::DualQuat(m),
        m.q.w,
        m.qo.z
    );

    // Evaluate an expression against the script's globals.
    let p = dq.eval("topoint(P)").expect("P is declared");
    println!("eval(\"topoint(P)\") = {p}");

    // A type error in the script, caught before anything runs.
    let err = dq.run("typo.dq", "real r = radius((1, 2));").unwrap_err();
    print!("a type error, rendered:\n{}", dq.render(&err, false));

    // Untrusted code: limits end a runaway loop with a clear runtime error.
    dq.set_limits(Limits {
        max_steps: Some(100_000),
        max_call_depth: 200,
        max_array_len: 1_000_000,
        max_output: 1 << 20,
        timeout: Some(Duration::from_secs(2)),
        max_memory: Some(64 << 20),
        max_files: 0,        // shipout may write no file
        max_source: 1 << 20, // bytes of a script or an import
    });
    let err = dq
        .run("runaway.dq", "int i = 0;\nwhile (true) { ++i; }\n")
        .unwrap_err();
    print!("a runaway loop, stopped:\n{}", dq.render(&err, false));

    // The picture the screw script drew, as PNG bytes.
    let png = dq.png().expect("the picture renders");
    println!("the picture is {} bytes of PNG", png.len());
}
