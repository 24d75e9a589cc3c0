//! Snapshots of the diagnostics for each class of error, as `dq` prints them (no colour when
//! stderr is not a terminal), with the exit status.

use std::path::Path;
use std::process::Command;

fn dq_in(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_dq"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run dq");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn errors_dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/errors"))
}

/// Runs tests/errors/NAME.dq (or NAME.asy) and snapshots "exit status, stdout, stderr".
fn snapshot(name: &str, expected_status: i32) {
    let script = if errors_dir().join(format!("{name}.dq")).exists() {
        format!("{name}.dq")
    } else {
        format!("{name}.asy")
    };
    let (status, stdout, stderr) = dq_in(errors_dir(), &[&script]);
    assert_eq!(
        status, expected_status,
        "exit status of {script}; stderr:\n{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    insta::assert_snapshot!(
        name,
        format!("status: {status}\n--- stdout\n{stdout}--- stderr\n{stderr}")
    );
}

macro_rules! cases {
    ($($name:ident => $status:expr),* $(,)?) => {
        $(#[test] fn $name() { snapshot(stringify!($name), $status); })*
    };
}

cases! {
    lexical => 1,
    syntax_several => 1,
    unknown_name => 1,
    use_before_declaration => 1,
    no_overload => 1,
    ambiguous_call => 1,
    wrong_return => 1,
    abort_is_a_name => 1,
    type_mismatch => 1,
    dual_inverse => 1,
    index_range => 1,
    domain => 1,
    assert_message => 1,
    int_overflow => 1,
    recursion => 1,
    cycle_a => 1,
    bad_import => 1,
    assign_to_function => 1,
    include_missing => 1,
    include_cycle_a => 1,
    include_error_inside => 1,
    tan_undefined => 1,
    asin_degrees_domain => 1,
    cast_missing => 1,
    cast_not_a_type => 1,
    cast_sign => 1,
    redeclare_clash => 1,
    unknown_method => 1,
    struct_misuse => 1,
    struct_null_field => 1,
    struct_method_misuse => 1,
    struct_static_misuse => 1,
    user_operator_misuse => 1,
    array_generic => 1,
    array_empty_max => 1,
    matrix_singular => 1,
    matrix_not_square => 1,
    slice_negative => 1,
    slice_types => 1,
    transpose_ragged => 1,
}

#[test]
fn a_linked_list_of_a_million_structs_drops_without_overflowing_the_stack() {
    let script = "struct Node { int v; Node next; }\n\
                  Node head = null;\n\
                  for (int i = 0; i < 1000000; ++i) { Node c; c.v = i; c.next = head; head = c; }\n\
                  write(head.next.v);\n\
                  head = null;\n\
                  write(\"freed\");";
    let (status, stdout, stderr) = dq_in(errors_dir(), &["-e", script]);
    assert_eq!(
        (status, stdout.as_str()),
        (0, "999998\nfreed\n"),
        "{stderr}"
    );
}

#[test]
fn a_struct_whose_default_makes_another_ends_at_the_recursion_limit() {
    let script = "struct R { R r = new R; } R a;";
    let (status, _, stderr) = dq_in(errors_dir(), &["-e", script]);
    assert_eq!(status, 1);
    assert!(stderr.contains("recursion too deep"), "{stderr}");
}

#[test]
fn type_errors_stop_anything_from_running() {
    let (status, stdout, _) = dq_in(errors_dir(), &["-e", "write(\"ran\"); real x = \"no\";"]);
    assert_eq!(status, 1);
    assert_eq!(
        stdout, "",
        "nothing may run when the program does not check"
    );
}

#[test]
fn a_missing_file_is_an_io_error() {
    let (status, _, stderr) = dq_in(errors_dir(), &["no_such_file.dq"]);
    assert_eq!(status, 2);
    assert!(stderr.contains("no_such_file.dq"), "{stderr}");
}

#[test]
fn check_runs_nothing_and_reports_every_error() {
    let (status, stdout, stderr) = dq_in(errors_dir(), &["check", "unknown_name.dq"]);
    assert_eq!(status, 1);
    assert_eq!(stdout, "");
    assert_eq!(stderr.matches("unknown name").count(), 2, "{stderr}");
    let (status, stdout, _) = dq_in(errors_dir(), &["-e", "write(1);"]);
    assert_eq!((status, stdout.as_str()), (0, "1\n"));
}

#[test]
fn deep_nesting_and_recursion_end_in_clear_errors() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let deep = format!("write({}1{});", "(".repeat(100_000), ")".repeat(100_000));
    std::fs::write(dir.join("deep_parens.dq"), deep).expect("write script");
    let (status, _, stderr) = dq_in(dir, &["deep_parens.dq"]);
    assert_eq!(status, 1, "{stderr}");
    assert!(stderr.contains("nest"), "{stderr}");
    // A flat sum is no nesting, however long: it checks and runs.
    let long_sum = format!("write({});", vec!["1"; 100_000].join("+"));
    std::fs::write(dir.join("long_sum.dq"), long_sum).expect("write script");
    let (status, stdout, stderr) = dq_in(dir, &["long_sum.dq"]);
    assert_eq!((status, stdout.as_str()), (0, "100000\n"), "{stderr}");
    let (status, _, stderr) = dq_in(dir, &["-e", "void f() { f(); } f();"]);
    assert_eq!(status, 1);
    assert!(stderr.contains("recursion too deep"), "{stderr}");
}
