//! `dq fmt` from the command line: in place, `--check`, standard input, and a file that does
//! not parse left untouched.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

fn dq() -> Command {
    Command::new(env!("CARGO_BIN_EXE_dq"))
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dq-fmt-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const MESSY: &str = "real x=1;// keep\nif(x>0){write(x);}\n";
const TIDY: &str = "real x = 1; // keep\nif (x > 0) {\n    write(x);\n}\n";

#[test]
fn files_are_formatted_in_place_and_check_names_the_ones_that_would_change() {
    let dir = temp_dir("inplace");
    let messy = dir.join("messy.dq");
    let tidy = dir.join("tidy.dq");
    std::fs::write(&messy, MESSY).unwrap();
    std::fs::write(&tidy, TIDY).unwrap();

    let out = dq()
        .arg("fmt")
        .arg("--check")
        .arg(&messy)
        .arg(&tidy)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let named = String::from_utf8_lossy(&out.stdout);
    assert!(
        named.contains("messy.dq") && !named.contains("tidy.dq"),
        "{named}"
    );
    assert_eq!(
        std::fs::read_to_string(&messy).unwrap(),
        MESSY,
        "--check changed it"
    );

    let out = dq().arg("fmt").arg(&messy).arg(&tidy).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(std::fs::read_to_string(&messy).unwrap(), TIDY);
    assert_eq!(std::fs::read_to_string(&tidy).unwrap(), TIDY);
    // No temporary file is left beside them.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);

    let out = dq().arg("fmt").arg("--check").arg(&messy).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_file_that_does_not_parse_is_left_untouched() {
    let dir = temp_dir("broken");
    let broken = dir.join("broken.dq");
    std::fs::write(&broken, "real x = ;\nwrite( x );\n").unwrap();
    let out = dq().arg("fmt").arg(&broken).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("broken.dq") && err.contains("does not parse"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(&broken).unwrap(),
        "real x = ;\nwrite( x );\n"
    );
    let out = dq()
        .arg("fmt")
        .arg(dir.join("missing.dq"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_dash_formats_standard_input_to_standard_output() {
    let mut child = dq()
        .args(["fmt", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(MESSY.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8_lossy(&out.stdout), TIDY);
}

#[test]
fn a_symbolic_link_stays_and_the_file_it_names_is_formatted() {
    let dir = temp_dir("link");
    let real = dir.join("real.dq");
    let link = dir.join("link.dq");
    std::fs::write(&real, MESSY).unwrap();
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let out = dq().arg("fmt").arg(&link).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert_eq!(std::fs::read_to_string(&real).unwrap(), TIDY);
    std::fs::remove_dir_all(&dir).unwrap();
}
