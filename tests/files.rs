//! The files `dq` reads and writes, end to end: no picture replaces a source of the run; a
//! target that is no regular file is written in place; a signal leaves no temporary file;
//! a closed or full standard output ends the run as other tools do; sources are read only
//! from regular files and only so much; and the command line's limit flags hold at their
//! extremes.

use std::fs;
use std::io::{BufRead, BufReader, Read, Write};
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// A fresh directory of its own for each test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dq-files-{}-{name}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

struct Run {
    status: ExitStatus,
    stdout: Vec<u8>,
    stderr: String,
}

impl Run {
    fn code(&self) -> i32 {
        self.status
            .code()
            .expect("dq exits, not killed by a signal")
    }
}

fn spawn(dir: &Path, args: &[&str], stdin: Stdio, stdout: Stdio) -> Child {
    Command::new(env!("CARGO_BIN_EXE_dq"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .stdin(stdin)
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .expect("dq runs")
}

/// Waits for `child`, killing it (and failing the test) after `limit`.
fn wait(child: &mut Child, limit: Duration, what: &str) -> ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: dq did not end within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Runs `dq ARGS…` in `dir` with `stdin`, failing the test if it takes more than 20 s.
fn dq_with(dir: &Path, args: &[&str], stdin: Stdio) -> Run {
    let mut child = spawn(dir, args, stdin, Stdio::piped());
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
    let status = wait(&mut child, Duration::from_secs(20), &format!("{args:?}"));
    Run {
        status,
        stdout: out_reader.join().unwrap(),
        stderr: String::from_utf8_lossy(&err_reader.join().unwrap()).into_owned(),
    }
}

fn dq(dir: &Path, args: &[&str]) -> Run {
    dq_with(dir, args, Stdio::null())
}

const DRAWS: &str = "draw((0,0)--(1,1), red);\n";

fn is_png(path: &Path) -> bool {
    fs::read(path).is_ok_and(|b| b.starts_with(b"\x89PNG\r\n\x1a\n"))
}

#[test]
fn an_asymptote_script_runs_and_its_picture_is_named_after_it() {
    let dir = scratch("asy-picture");
    fs::create_dir_all(dir.join("figures")).unwrap();
    fs::write(dir.join("figures/fig.asy"), DRAWS).unwrap();
    let r = dq(&dir, &["figures/fig.asy"]);
    assert_eq!(r.code(), 0, "{}", r.stderr);
    // As for a .dq script: FILE.png, in the current directory.
    assert!(is_png(&dir.join("fig.png")));
    assert_eq!(names(&dir), ["fig.png", "figures"]);
}

#[test]
fn included_text_is_bounded_like_one_source() {
    // Each level includes the next twice: 2^40 copies of the last file, were it not bounded.
    let dir = scratch("include-doubling");
    for level in 0..40 {
        let next = format!("l{}.asy", level + 1);
        let text = format!("include \"{next}\";\ninclude \"{next}\";\n");
        fs::write(dir.join(format!("l{level}.asy")), text).unwrap();
    }
    fs::write(dir.join("l40.asy"), "int n = 1;\n").unwrap();
    let start = Instant::now();
    let r = dq(&dir, &["--max-source", "64K", "l0.asy"]);
    assert_eq!(r.code(), 1, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("the included text together is larger than the limit of 64 KiB"),
        "{}",
        r.stderr
    );
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_script_named_like_its_picture_is_left_intact() {
    let dir = scratch("script-png");
    fs::write(dir.join("s.png"), DRAWS).unwrap();
    // The picture's default name is the script's own: s.png.
    let r = dq(&dir, &["s.png"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("'s.png' is a source of this run"),
        "{}",
        r.stderr
    );
    assert!(r.stderr.contains("-o OUT.png"), "{}", r.stderr);
    assert_eq!(fs::read_to_string(dir.join("s.png")).unwrap(), DRAWS);
    assert_eq!(names(&dir), ["s.png"], "no picture, no temporary file");
    // A script without an extension, written to its own name.
    fs::write(dir.join("s"), DRAWS).unwrap();
    let r = dq(&dir, &["s", "-o", "s"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert_eq!(fs::read_to_string(dir.join("s")).unwrap(), DRAWS);
    // Another name for the same file (a hard link) is the same file.
    fs::hard_link(dir.join("s.png"), dir.join("alias.png")).unwrap();
    let r = dq(&dir, &["s.png", "-o", "alias.png"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("'alias.png' is the same file as 's.png'"),
        "{}",
        r.stderr
    );
    assert_eq!(fs::read_to_string(dir.join("alias.png")).unwrap(), DRAWS);
    // A script on standard input, redirected from the file it would write.
    let r = dq_with(
        &dir,
        &["-", "-o", "s.png"],
        Stdio::from(fs::File::open(dir.join("s.png")).unwrap()),
    );
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(r.stderr.contains("<stdin>"), "{}", r.stderr);
    assert_eq!(fs::read_to_string(dir.join("s.png")).unwrap(), DRAWS);
    // With another name it runs and writes.
    let r = dq(&dir, &["s.png", "-o", "pic.png"]);
    assert_eq!(r.code(), 0, "{}", r.stderr);
    assert!(is_png(&dir.join("pic.png")));
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn an_import_is_protected_from_the_picture_and_from_shipout() {
    let dir = scratch("import");
    fs::create_dir(dir.join("lib")).unwrap();
    let lib = "pen house = blue;\n";
    fs::write(dir.join("lib/style.png"), lib).unwrap();
    fs::write(
        dir.join("main.dq"),
        "import \"lib/style.png\";\ndraw((0,0)--(1,1), house);\n",
    )
    .unwrap();
    let r = dq(&dir, &["main.dq", "-o", "lib/style.png"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(r.stderr.contains("lib/style.png"), "{}", r.stderr);
    // Through a symbolic link to it, too.
    std::os::unix::fs::symlink("lib/style.png", dir.join("link.png")).unwrap();
    let r = dq(&dir, &["main.dq", "-o", "link.png"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("'link.png' is the same file as 'lib/style.png'"),
        "{}",
        r.stderr
    );
    // `shipout` in the script is refused the same way, at its call.
    fs::write(
        dir.join("ship.dq"),
        "import \"lib/style.png\";\ndraw((0,0)--(1,1), house);\nshipout(\"lib/style.png\");\n",
    )
    .unwrap();
    let r = dq(&dir, &["ship.dq"]);
    assert_eq!(r.code(), 1, "{}", r.stderr);
    assert!(r.stderr.contains("ship.dq:3:1"), "{}", r.stderr);
    assert!(r.stderr.contains("a source of this run"), "{}", r.stderr);
    assert_eq!(fs::read_to_string(dir.join("lib/style.png")).unwrap(), lib);
    assert_eq!(names(&dir.join("lib")), ["style.png"]);
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_device_or_fifo_target_is_written_in_place() {
    let dir = scratch("devices");
    fs::write(dir.join("d.dq"), DRAWS).unwrap();
    let r = dq(&dir, &["d.dq", "-o", "/dev/null"]);
    assert_eq!(r.code(), 0, "{}", r.stderr);
    let null = fs::symlink_metadata("/dev/null").unwrap();
    assert!(
        null.file_type().is_char_device(),
        "/dev/null is still a device"
    );
    // A FIFO: the picture goes to its reader, and the FIFO stays.
    let status = Command::new("mkfifo")
        .arg(dir.join("pipe"))
        .status()
        .unwrap();
    assert!(status.success());
    let fifo = dir.join("pipe");
    let reader = std::thread::spawn(move || fs::read(fifo).unwrap());
    let r = dq(&dir, &["d.dq", "-o", "pipe"]);
    assert_eq!(r.code(), 0, "{}", r.stderr);
    let bytes = reader.join().unwrap();
    assert!(bytes.starts_with(b"\x89PNG"), "{} bytes", bytes.len());
    let kind = fs::symlink_metadata(dir.join("pipe")).unwrap().file_type();
    assert!(kind.is_fifo(), "still a FIFO");
    assert_eq!(names(&dir), ["d.dq", "pipe"]);
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_failed_picture_write_is_exit_2_with_a_message() {
    let dir = scratch("full");
    fs::write(dir.join("d.dq"), DRAWS).unwrap();
    let r = dq(&dir, &["d.dq", "-o", "/dev/full"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("cannot write '/dev/full'") && r.stderr.contains("No space left"),
        "{}",
        r.stderr
    );
    assert!(fs::symlink_metadata("/dev/full")
        .unwrap()
        .file_type()
        .is_char_device());
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_symbolic_link_to_a_file_survives_and_its_target_is_replaced() {
    let dir = scratch("symlink");
    fs::create_dir(dir.join("real")).unwrap();
    fs::write(dir.join("real/pic.png"), "old").unwrap();
    std::os::unix::fs::symlink("real/pic.png", dir.join("link.png")).unwrap();
    fs::write(dir.join("d.dq"), DRAWS).unwrap();
    let r = dq(&dir, &["d.dq", "-o", "link.png"]);
    assert_eq!(r.code(), 0, "{}", r.stderr);
    assert!(fs::symlink_metadata(dir.join("link.png"))
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(is_png(&dir.join("real/pic.png")));
    assert_eq!(names(&dir), ["d.dq", "link.png", "real"]);
    // The replaced file keeps its mode: a private picture does not become readable by all.
    use std::os::unix::fs::PermissionsExt;
    let mode = |p: &str| fs::metadata(dir.join(p)).unwrap().permissions().mode() & 0o777;
    fs::set_permissions(dir.join("real/pic.png"), fs::Permissions::from_mode(0o600)).unwrap();
    let r = dq(&dir, &["d.dq", "-o", "link.png"]);
    assert_eq!(r.code(), 0, "{}", r.stderr);
    assert_eq!(mode("real/pic.png"), 0o600);
    let r = dq(&dir, &["d.dq", "-o", "new.png"]);
    assert_eq!(r.code(), 0, "{}", r.stderr);
    assert_eq!(
        mode("new.png") & 0o600,
        0o600,
        "a new picture is readable by its owner"
    );
    fs::remove_file(dir.join("new.png")).unwrap();
    assert_eq!(names(&dir.join("real")), ["pic.png"]);
    // A link to nothing is refused, not replaced by a file.
    std::os::unix::fs::symlink("nowhere.png", dir.join("dangling.png")).unwrap();
    let r = dq(&dir, &["d.dq", "-o", "dangling.png"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(fs::symlink_metadata(dir.join("dangling.png"))
        .unwrap()
        .file_type()
        .is_symlink());
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn names_up_to_the_file_system_limit_work() {
    let dir = scratch("long");
    fs::write(dir.join("d.dq"), DRAWS).unwrap();
    for len in [250, 255] {
        let name = format!("{}.png", "a".repeat(len - 4));
        let r = dq(&dir, &["d.dq", "-o", &name]);
        assert_eq!(r.code(), 0, "{len} bytes: {}", r.stderr);
        assert!(is_png(&dir.join(&name)));
        // Written again over itself: the temporary name does not grow with the target's.
        let r = dq(&dir, &["d.dq", "-o", &name]);
        assert_eq!(r.code(), 0, "{len} bytes, again: {}", r.stderr);
        fs::remove_file(dir.join(&name)).unwrap();
    }
    assert_eq!(names(&dir), ["d.dq"]);
    let _ = fs::remove_dir_all(&dir);
}

/// A picture that takes seconds to draw in a debug build; the test ends it as soon as its
/// temporary file appears, at the start of the drawing.
const SLOW_PICTURE: &str = "size(1000, 1000);
for (int i = 0; i < 3000; ++i) draw((0,0)..(i,1)..(1,i), linewidth(3));\n";

#[test]
fn a_signal_while_drawing_leaves_no_temporary_file() {
    let dir = scratch("signals");
    fs::write(dir.join("slow.dq"), SLOW_PICTURE).unwrap();
    for (signal, status) in [("TERM", 143), ("HUP", 129), ("INT", 130)] {
        let mut child = spawn(
            &dir,
            &["slow.dq", "-o", "pic.png"],
            Stdio::null(),
            Stdio::null(),
        );
        let start = Instant::now();
        let temporary = loop {
            let found = names(&dir).into_iter().find(|n| n.ends_with(".tmp"));
            if let Some(name) = found {
                break name;
            }
            if let Some(s) = child.try_wait().unwrap() {
                panic!("dq ended ({s}) before drawing; no temporary file was seen");
            }
            assert!(
                start.elapsed() < Duration::from_secs(30),
                "no temporary file"
            );
            std::thread::sleep(Duration::from_millis(2));
        };
        assert!(temporary.len() <= 25, "a short temporary name: {temporary}");
        let killed = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let ended = wait(&mut child, Duration::from_secs(20), signal);
        assert_eq!(ended.code(), Some(status), "SIG{signal}");
        assert_eq!(names(&dir), ["slow.dq"], "after SIG{signal}");
    }
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_closed_standard_output_ends_the_run_quietly() {
    let dir = scratch("pipe");
    let mut child = spawn(
        &dir,
        &["-e", "while (true) write(1);"],
        Stdio::null(),
        Stdio::piped(),
    );
    // `| head -1`: read one line, then close the pipe.
    let mut line = String::new();
    let mut out = BufReader::new(child.stdout.take().unwrap());
    out.read_line(&mut line).unwrap();
    assert_eq!(line, "1\n");
    drop(out);
    let status = wait(
        &mut child,
        Duration::from_secs(20),
        "write to a closed pipe",
    );
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    assert_eq!(status.code(), Some(141), "{stderr}");
    assert_eq!(stderr, "", "no error spew");
    // The same for the REPL's answers (`dq < inputs | head -2`).
    let inputs: String = (0..5000).map(|i| format!("1 + {i}\n")).collect();
    let mut child = spawn(&dir, &[], Stdio::piped(), Stdio::piped());
    let mut stdin = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || {
        let _ = stdin.write_all(inputs.as_bytes());
    });
    let mut out = BufReader::new(child.stdout.take().unwrap());
    for _ in 0..2 {
        line.clear();
        out.read_line(&mut line).unwrap();
    }
    assert_eq!(line, "1\n", "the first answer");
    drop(out);
    let status = wait(
        &mut child,
        Duration::from_secs(20),
        "the REPL, its stdout closed",
    );
    feeder.join().unwrap();
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    assert_eq!(status.code(), Some(141), "{stderr}");
    assert_eq!(stderr, "", "no error spew");
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_full_standard_output_is_exit_2_with_a_message() {
    let dir = scratch("stdout-full");
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let mut child = spawn(&dir, &["-e", "write(1);"], Stdio::null(), Stdio::from(full));
    let status = wait(&mut child, Duration::from_secs(20), "write to /dev/full");
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    assert_eq!(status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("I/O error: cannot write to standard output: No space left on device"),
        "{stderr}"
    );
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn shipout_in_a_loop_stops_at_the_file_limit() {
    let dir = scratch("shipout");
    let script = "for (int i = 0; ; ++i) { dot((i, 0)); shipout(\"p\" + string(i)); }";
    let r = dq(&dir, &["--max-files", "3", "-e", script]);
    assert_eq!(r.code(), 1, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("file limit reached: shipout already wrote 3 files in this run"),
        "{}",
        r.stderr
    );
    assert_eq!(names(&dir), ["p0.png", "p1.png", "p2.png"]);
    // The default is 100 a run.
    for f in names(&dir) {
        fs::remove_file(dir.join(f)).unwrap();
    }
    let r = dq(&dir, &["-e", script]);
    assert!(r.stderr.contains("already wrote 100 files"), "{}", r.stderr);
    assert_eq!(names(&dir).len(), 100);
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn endless_sources_end_in_an_error_quickly() {
    let dir = scratch("sources");
    let start = Instant::now();
    // Standard input that never ends: read up to the limit, then refused.
    let r = dq_with(
        &dir,
        &["--max-source", "1M", "-"],
        Stdio::from(fs::File::open("/dev/zero").unwrap()),
    );
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("cannot read standard input: it is larger than the limit of 1 MiB"),
        "{}",
        r.stderr
    );
    // The same at the default limit (16 MiB).
    let r = dq_with(
        &dir,
        &["-"],
        Stdio::from(fs::File::open("/dev/zero").unwrap()),
    );
    assert!(r.stderr.contains("limit of 16 MiB"), "{}", r.stderr);
    // An import of a device or a FIFO: an error at the import, without reading or waiting.
    let status = Command::new("mkfifo")
        .arg(dir.join("fifo.dq"))
        .status()
        .unwrap();
    assert!(status.success());
    for (target, what) in [
        ("/dev/zero", "a character device"),
        ("fifo.dq", "a FIFO"),
        (".", "a directory"),
    ] {
        fs::write(
            dir.join("main.dq"),
            format!("write(1);\nimport \"{target}\";\n"),
        )
        .unwrap();
        let r = dq(&dir, &["main.dq"]);
        assert_eq!(r.code(), 1, "{}", r.stderr);
        assert!(
            r.stderr
                .contains(&format!("cannot import `{target}`: it is {what}")),
            "{}",
            r.stderr
        );
        assert!(
            r.stderr.contains("main.dq:2:8"),
            "at the import: {}",
            r.stderr
        );
        assert!(r.stdout.is_empty(), "nothing ran");
    }
    // The script itself must be a regular file too.
    let r = dq(&dir, &["fifo.dq"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(r.stderr.contains("it is a FIFO"), "{}", r.stderr);
    // A regular file over the limit, as the script and as an import.
    let mut big = fs::File::create(dir.join("big.dq")).unwrap();
    big.write_all(&b"// padding\n".repeat(20_000)).unwrap();
    drop(big);
    let r = dq(&dir, &["--max-source", "100K", "big.dq"]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("larger than the limit of 100 KiB"),
        "{}",
        r.stderr
    );
    fs::write(dir.join("main.dq"), "import \"big.dq\";\n").unwrap();
    let r = dq(&dir, &["--max-source", "100K", "main.dq"]);
    assert_eq!(r.code(), 1, "{}", r.stderr);
    assert!(r.stderr.contains("main.dq:1:8"), "{}", r.stderr);
    let r = dq(&dir, &["main.dq"]);
    assert_eq!(r.code(), 0, "within the default limit: {}", r.stderr);
    assert!(
        start.elapsed() < Duration::from_secs(20),
        "{:?}",
        start.elapsed()
    );
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn limit_flags_hold_at_their_extremes() {
    let dir = scratch("flags");
    // A timeout too long for a `Duration` is no deadline, not a panic.
    for t in ["1e19", "1e300"] {
        let r = dq(&dir, &["--timeout", t, "-e", "write(1);"]);
        assert_eq!(
            (r.code(), r.stdout.as_slice()),
            (0, &b"1\n"[..]),
            "{t}: {}",
            r.stderr
        );
    }
    for t in ["0", "-1", "inf", "NaN"] {
        let r = dq(&dir, &[&format!("--timeout={t}"), "-e", "write(1);"]);
        assert_eq!(r.code(), 2, "{t}: {}", r.stderr);
        assert!(
            r.stderr.contains("--timeout must be a positive number"),
            "{}",
            r.stderr
        );
    }
    // A depth the stack cannot hold is refused before anything runs.
    let deep = "int f(int n) { return f(n + 1); } f(0);";
    let r = dq(&dir, &["--max-depth", "100000000", "-e", deep]);
    assert_eq!(r.code(), 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("--max-depth is at most 100000"),
        "{}",
        r.stderr
    );
    let r = dq(&dir, &["--max-depth", "50", "-e", deep]);
    assert_eq!(r.code(), 1, "{}", r.stderr);
    assert!(
        r.stderr.contains("more than 50 nested calls"),
        "{}",
        r.stderr
    );
    // --max-memory takes sizes with suffixes and bounds the run.
    // 300,000 reals hold more than 4 MiB.
    let grow = "real[] a; for (int i = 0; i < 300000; ++i) a.push(i); write(a.length);";
    let r = dq(&dir, &["--max-memory", "4M", "-e", grow]);
    assert_eq!(r.code(), 1, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("memory limit reached: the run would hold more than 4 MiB"),
        "{}",
        r.stderr
    );
    for ok in ["1G", "1.5GiB", "600000000", "none"] {
        let r = dq(&dir, &["--max-memory", ok, "-e", grow]);
        assert_eq!(r.code(), 0, "{ok}: {}", r.stderr);
    }
    for bad in ["12Q", "-5", "1e9", "99999999999T", ""] {
        let r = dq(&dir, &[&format!("--max-memory={bad}"), "-e", "1;"]);
        assert_eq!(r.code(), 2, "{bad:?}: {}", r.stderr);
        assert!(
            r.stderr.contains("is not a size") || r.stderr.contains("too large"),
            "{}",
            r.stderr
        );
    }
    // --help describes every limit.
    let r = dq(&dir, &["--help"]);
    let help = String::from_utf8_lossy(&r.stdout);
    for flag in [
        "--max-steps",
        "--timeout",
        "--max-depth",
        "--max-memory",
        "--max-array",
        "--max-output",
        "--max-files",
        "--max-source",
    ] {
        assert!(help.contains(flag), "{flag} in --help:\n{help}");
    }
    assert!(help.contains("[default: 512M]"), "{help}");
    let _ = fs::remove_dir_all(&dir);
}

/// `-o /dev/stdout` with standard output redirected to a file writes into that file in place:
/// renaming over it would leave the shell's descriptor on an unlinked file.
#[test]
fn a_descriptor_path_to_a_regular_file_is_written_in_place() {
    use std::os::unix::fs::MetadataExt;
    let dir = scratch("descriptor");
    let target = dir.join("redirected.png");
    fs::write(&target, "old contents, longer than nothing").unwrap();
    let inode = fs::metadata(&target).unwrap().ino();
    let out = fs::OpenOptions::new().write(true).open(&target).unwrap();
    let mut child = spawn(
        &dir,
        &["-e", "draw((0,0)--(1,1));", "-o", "/dev/stdout"],
        Stdio::null(),
        Stdio::from(out),
    );
    assert!(wait(&mut child, Duration::from_secs(20), "dq").success());
    assert_eq!(fs::metadata(&target).unwrap().ino(), inode, "the same file");
    assert!(is_png(&target), "the picture is in the redirected file");
}
