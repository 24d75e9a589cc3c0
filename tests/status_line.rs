//! The status line that `dq` shows on a terminal during long work, driven in a pseudo-terminal;
//! and its absence when standard error is not a terminal.

use rexpect::process::wait::WaitStatus;
use rexpect::session::spawn_command;
use std::process::Command;

fn scratch(name: &str, script: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("dq-status-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    std::fs::write(dir.join("forever.dq"), script).expect("the script");
    dir
}

#[test]
fn a_long_run_shows_its_steps_and_erases_the_line_before_the_report() {
    let dir = scratch(
        "pty",
        "write(\"spin\" + \"ning\"); int n = 0; while (true) ++n;",
    );
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_dq"));
    cmd.arg("forever.dq")
        .env("NO_COLOR", "1")
        .env("TERM", "xterm")
        .current_dir(&dir);
    let mut p = spawn_command(cmd, Some(20_000)).expect("dq starts in a pty");
    p.exp_string("spinning\r\n").expect("the script's output");
    // After a second: the status line, drawn after carriage return and erase-line.
    p.exp_string("\r\x1b[2Krunning forever.dq: ")
        .expect("a status line");
    p.exp_string(" steps (Ctrl-C stops it)")
        .expect("the steps and how to stop");
    p.send_control('c').unwrap();
    let before = p
        .exp_string("runtime error: interrupted")
        .expect("the interruption reported");
    // The last thing before the report erases the status line.
    let erased = before.rfind("\r\x1b[2K").expect("the line erased");
    assert!(
        !before[erased..].contains("running"),
        "the status line was redrawn after being erased: {before:?}"
    );
    p.exp_eof().expect("dq ends");
    assert!(matches!(p.process.wait(), Ok(WaitStatus::Exited(_, 1))));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ctrl_c_while_drawing_ends_at_once_and_leaves_no_file() {
    let dir = scratch(
        "draw",
        "triple f(pair p) { return (p.x, p.y, sin(3p.x) * cos(2p.y)); }
         draw(surface(f, (0, 0), (pi, pi), 600, 400), nolight);",
    );
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_dq"));
    cmd.args(["forever.dq", "-o", "pic.png"])
        .env("NO_COLOR", "1")
        .env("TERM", "xterm")
        .current_dir(&dir);
    let mut p = spawn_command(cmd, Some(60_000)).expect("dq starts in a pty");
    // The script has run; the picture is being prepared or painted. (240,000 faces take
    // seconds to draw in a debug build, long past the status line's first second, on any
    // machine this suite runs on; Ctrl-C ends the wait as soon as the line shows.)
    p.exp_string("\r\x1b[2Kdrawing: ")
        .expect("the drawing status");
    p.send_control('c').unwrap();
    p.exp_eof().expect("dq ends");
    // No script is running to notice an interrupt, so the first Ctrl-C ends dq.
    assert!(matches!(p.process.wait(), Ok(WaitStatus::Exited(_, 130))));
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(left, ["forever.dq"], "no picture and no temporary file");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn no_status_line_when_standard_error_is_not_a_terminal() {
    // 1.6 s: long enough for a status line on a terminal.
    let dir = scratch("pipe", "write(1); while (true) {}");
    let out = Command::new(env!("CARGO_BIN_EXE_dq"))
        .args(["--timeout", "1.6", "forever.dq"])
        .current_dir(&dir)
        .output()
        .expect("run dq");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert_eq!(String::from_utf8_lossy(&out.stdout), "1\n");
    assert!(
        stderr.starts_with("Error: runtime error: time limit reached"),
        "{stderr:?}"
    );
    assert!(
        !stderr.contains('\r') && !stderr.contains("running"),
        "{stderr:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn progress_counts_steps_and_painted_primitives_and_ends_idle() {
    use dq::progress::Stage;
    let mut dq = dq::Interpreter::new();
    dq.capture_output();
    let progress = dq.progress();
    assert_eq!(progress.stage(), Stage::Idle);
    dq.run(
        "surface.dq",
        "int n = 0; for (int k = 0; k < 5000; ++k) ++n;
         triple f(pair p) { return (p.x, p.y, p.x * p.y); }
         draw(surface(f, (0, 0), (1, 1), 40, 30), nolight);
         draw(O -- X);",
    )
    .unwrap();
    assert_eq!(progress.stage(), Stage::Idle);
    // Steps are published every 1024: the 5,000 iterations make at least 4,096.
    assert!(progress.steps() >= 4096, "{progress:?}");
    for svg in [false, true] {
        let drawn = if svg {
            dq.picture().to_svg().map(|_| ())
        } else {
            dq.png().map(|_| ())
        };
        drawn.unwrap();
        let (done, total) = progress.drawn();
        // 1,200 faces and the line, all painted.
        assert!(total > 1200, "{progress:?}");
        assert_eq!(done, total);
        assert_eq!(progress.stage(), Stage::Idle);
    }
}
