//! The `dq` command: a thin user of the library.

use clap::{Parser, Subcommand};
use dq::progress::{Stage, StatusLine};
use dq::render::Failure;
use dq::{Diagnostic, Diagnostics, Interpreter, Limits, Phase};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

// Counts the bytes the interpreter holds, so that --max-memory bounds a run's total.
#[global_allocator]
static ALLOC: dq::metered::Metered = dq::metered::Metered;

const ABOUT: &str = "DQ: compute with dual numbers, quaternions and dual quaternions, and draw the screw motions they describe.";

const LONG_ABOUT: &str = "\
DQ: compute with dual numbers, quaternions and dual quaternions, and draw the screw
motions they describe.

  dq FILE.dq            check, then run FILE.dq; if it drew anything, write FILE.png here
                        (FILE.asy: the same)
  dq FILE.dq -o OUT.png the same, picture to OUT.png (OUT.svg: as SVG; OUT.pdf: as PDF)
  dq FILE.dq --render 4 the same, the PNG at 4 pixels per bp (default 2)
  dq check FILE.dq      report every error in FILE.dq; run nothing
  dq fmt FILE.dq        format FILE.dq in place (--check: only name it if it would change)
  dq -e 'CODE'          run CODE as a script
  dq -                  read the script from standard input
  dq                    the interactive REPL (also `dq repl`)

A first script:

  dual Θ = dual(pi/4, 1);                    // turn π/4, slide 1
  dualquat L = line(O, (1, 1, 0));           // the line through O along (1,1,0)
  write(transform_line(motor(Θ, line(O, Z)), L));

Limits, for scripts you do not trust: see the flags below. A run never writes a picture
over its script or an import, and `shipout` writes at most --max-files pictures.

Exit status: 0 success; 1 an error in the script (a limit reached, too); 2 a usage or I/O
error (a file that cannot be read or written, a failed write to standard output); 141
standard output closed (`dq … | head`); 130, 143, 129 ended by SIGINT, SIGTERM, SIGHUP.
Documentation: docs/ in the DQ repository (language reference, library, drawing).";

#[derive(Parser, Debug)]
#[command(name = "dq", version, about = ABOUT, long_about = LONG_ABOUT, args_conflicts_with_subcommands = true)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,

    /// The script to run (`-` reads standard input).
    file: Option<PathBuf>,

    /// Run CODE as a script instead of a file.
    #[arg(
        short = 'e',
        long = "eval",
        value_name = "CODE",
        conflicts_with = "file"
    )]
    code: Option<String>,

    /// Where to write the picture: a .png, .svg or .pdf name, the extension choosing the
    /// format (default: the script's name with .png, in the current directory).
    #[arg(short = 'o', long = "output", value_name = "OUT.png")]
    output: Option<PathBuf>,

    /// Pixels per bp of the PNG, 1 to 100, whatever the script's `render = N` says
    /// (Asymptote's `-render N` is accepted too). Sizes stay in bp: `--render 4` draws the
    /// same picture twice as many pixels across as `--render 2`, lines, labels and dots with
    /// it [default: the script's render when positive, else 2].
    #[arg(long = "render", value_name = "N",
          value_parser = clap::value_parser!(u32).range(1..=dq::render::MAX_PX_PER_BP as i64))]
    render: Option<u32>,

    #[command(flatten)]
    limits: LimitArgs,
}

#[derive(clap::Args, Debug, Clone)]
#[command(
    next_help_heading = "Limits (each ends the run with an error naming it; BYTES takes K, M, G suffixes: 512M)"
)]
struct LimitArgs {
    /// Stop after N steps: loop iterations and calls, and long built-ins' work by its cost
    /// [default: no limit].
    #[arg(long, global = true, value_name = "N")]
    max_steps: Option<u64>,
    /// Stop after this many seconds, counting checking, running, drawing and writing the
    /// picture [default: no limit].
    #[arg(long, global = true, value_name = "SECONDS")]
    timeout: Option<f64>,
    /// The deepest nesting of calls, at most 100000 (each level needs native stack, which
    /// counts against --max-memory).
    #[arg(long, global = true, value_name = "N", default_value_t = 10_000)]
    max_depth: usize,
    /// The most memory the run may hold: values, strings, arrays, the picture, output text;
    /// `none` for no limit.
    #[arg(long, global = true, value_name = "BYTES", value_parser = parse_memory,
          default_value_t = Memory(dq::Limits::default().max_memory))]
    max_memory: Memory,
    /// The longest array, in elements [default: 100000000].
    #[arg(long, global = true, value_name = "N")]
    max_array: Option<usize>,
    /// The most bytes `write` may print [default: no limit].
    #[arg(long, global = true, value_name = "BYTES", value_parser = parse_bytes)]
    max_output: Option<Bytes>,
    /// The most pictures `shipout` may write in one run.
    #[arg(long, global = true, value_name = "N", default_value_t = dq::files::DEFAULT_MAX_FILES)]
    max_files: usize,
    /// The largest script or import (which must be a regular file; standard input is read
    /// up to this much too).
    #[arg(long, global = true, value_name = "BYTES", value_parser = parse_bytes,
          default_value_t = Bytes(dq::files::DEFAULT_MAX_SOURCE))]
    max_source: Bytes,
}

/// The deepest `--max-depth`: deeper recursion needs so much native stack (tens of KiB a
/// level in a debug build) that the memory budget would end it anyway.
const MAX_DEPTH: usize = 100_000;

/// A memory budget: a number of bytes or none.
#[derive(Clone, Copy, Debug)]
struct Memory(Option<usize>);

fn parse_memory(text: &str) -> Result<Memory, String> {
    if text.eq_ignore_ascii_case("none") {
        return Ok(Memory(None));
    }
    parse_bytes(text).map(|n| Memory(Some(n.0)))
}

impl std::fmt::Display for Memory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.0 {
            Some(n) => Bytes(n).fmt(f),
            None => f.write_str("none"),
        }
    }
}

/// A size in bytes, shown with the largest binary suffix that divides it (`16M`).
#[derive(Clone, Copy, Debug)]
struct Bytes(usize);

impl std::fmt::Display for Bytes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (suffix, shift) in [("T", 40), ("G", 30), ("M", 20), ("K", 10)] {
            if self.0 != 0 && self.0.is_multiple_of(1usize << shift) {
                return write!(f, "{}{suffix}", self.0 >> shift);
            }
        }
        write!(f, "{}", self.0)
    }
}

/// `1000`, `64K`, `512M`, `1.5G`, `2GiB`: bytes, with binary multiples.
fn parse_bytes(text: &str) -> Result<Bytes, String> {
    let t = text.trim();
    let digits = t
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(t.len());
    let (number, unit) = t.split_at(digits);
    let shift = match unit.trim().to_ascii_uppercase().as_str() {
        "" | "B" => 0,
        "K" | "KB" | "KIB" => 10,
        "M" | "MB" | "MIB" => 20,
        "G" | "GB" | "GIB" => 30,
        "T" | "TB" | "TIB" => 40,
        _ => {
            return Err(format!(
                "`{text}` is not a size: write bytes, or 64K, 512M, 1G"
            ))
        }
    };
    let x: f64 = number
        .parse()
        .map_err(|_| format!("`{text}` is not a size: write bytes, or 64K, 512M, 1G"))?;
    let bytes = (x * (1u64 << shift) as f64).round();
    // The number is digits and a point, so never NaN; usize::MAX as f64 rounds up to 2^64,
    // which is already too large.
    if bytes >= usize::MAX as f64 {
        return Err(format!("`{text}` is too large a size"));
    }
    Ok(Bytes(bytes as usize))
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Parse and type-check a script; report every error and run nothing.
    Check {
        /// The script to check (`-` reads standard input).
        file: PathBuf,
    },
    /// Format scripts in place: a statement a line, four-space indentation, comments kept.
    /// A script that does not parse is left untouched.
    Fmt {
        /// Name the files that would change and exit 1, changing nothing.
        #[arg(long)]
        check: bool,
        /// The scripts (`-` reads standard input and writes standard output).
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// The interactive REPL.
    Repl,
    /// A language server over standard input and output, for editors (diagnostics as you
    /// type, hover, completion, signature help, go to definition, document symbols, formatting).
    Lsp,
}

impl LimitArgs {
    fn to_limits(&self) -> Result<Limits, String> {
        if self.max_depth > MAX_DEPTH {
            return Err(format!(
                "--max-depth is at most {MAX_DEPTH}: deeper recursion needs more stack than \
                 dq has (the interpreter grows its stack as it recurses, outside --max-memory)"
            ));
        }
        let timeout = match self.timeout {
            None => None,
            Some(t) if t > 0.0 && t.is_finite() => {
                // A timeout too long for a `Duration` (1e19 s) is no deadline at all.
                Some(Duration::try_from_secs_f64(t).unwrap_or(Duration::MAX))
            }
            Some(t) => {
                return Err(format!(
                    "--timeout must be a positive number of seconds, not {t}"
                ))
            }
        };
        let mut limits = Limits {
            max_steps: self.max_steps,
            max_memory: self.max_memory.0,
            max_call_depth: self.max_depth,
            timeout,
            max_files: self.max_files,
            max_source: self.max_source.0,
            ..Limits::default()
        };
        if let Some(n) = self.max_array {
            limits.max_array_len = n;
        }
        if let Some(n) = self.max_output {
            limits.max_output = n.0;
        }
        Ok(limits)
    }
}

/// The command line with Asymptote's single-dash `-render N` (`-render=N`) spelt as DQ's
/// `--render`.
fn asy_spellings(args: impl Iterator<Item = std::ffi::OsString>) -> Vec<std::ffi::OsString> {
    args.map(|a| match a.to_str() {
        Some(s) if s == "-render" || s.starts_with("-render=") => format!("-{s}").into(),
        _ => a,
    })
    .collect()
}

fn main() -> ExitCode {
    let cli = Cli::parse_from(asy_spellings(std::env::args_os()));
    end_quietly_when_stdout_closes();
    // Deep (but legal) programs recurse deeply; give the interpreter room.
    let worker = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || run(cli));
    match worker.map(|h| h.join()) {
        Ok(Ok(code)) => code,
        _ => {
            eprintln!("dq: internal error (please report it with the script that caused it)");
            ExitCode::from(70)
        }
    }
}

/// Status 141 (128 + SIGPIPE): standard output was closed, as for a tool SIGPIPE ended.
const STDOUT_CLOSED: u8 = 141;

/// `print!` panics when standard output is gone (the REPL's answers, piped into `head`): that
/// ends `dq` with status 141 and no report, as a closed stdout ends a script's run. Any other
/// panic is reported as before.
fn end_quietly_when_stdout_closes() {
    let report = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let message = info.payload_as_str().unwrap_or_default();
        if message.starts_with("failed printing to stdout") && message.contains("Broken pipe") {
            std::process::exit(STDOUT_CLOSED.into());
        }
        report(info)
    }));
}

fn report(interp: &Interpreter, d: &Diagnostics) -> ExitCode {
    // The reader of our output has gone (`dq … | head -1`): nothing to tell anyone.
    if dq::stdout::state() == dq::stdout::State::Closed {
        return ExitCode::from(STDOUT_CLOSED);
    }
    if dq::stdout::state() == dq::stdout::State::Failed {
        // The run stopped because its output could not be written: an I/O error.
        let mut d = d.clone();
        for item in &mut d.items {
            if item.phase == Phase::Runtime {
                item.phase = Phase::Io;
            }
        }
        eprint!("{}", interp.render(&d, std::io::stderr().is_terminal()));
        return ExitCode::from(d.exit_code() as u8);
    }
    eprint!("{}", interp.render(d, std::io::stderr().is_terminal()));
    ExitCode::from(d.exit_code() as u8)
}

fn usage_error(msg: &str) -> ExitCode {
    eprintln!("dq: {msg}");
    ExitCode::from(2)
}

/// Reads the script on standard input, at most `--max-source` bytes; a script redirected
/// from a file is protected like any other source.
fn read_stdin(interp: &Interpreter) -> Result<String, String> {
    if let Some(file) = dq::files::stdin_identity() {
        interp.files().protect(PathBuf::from("<stdin>"), file);
    }
    dq::files::read_bounded(std::io::stdin().lock(), interp.limits().max_source)
        .map_err(|e| format!("cannot read standard input: {e}"))
}

fn run(cli: Cli) -> ExitCode {
    let limits = match cli.limits.to_limits() {
        Ok(l) => l,
        Err(e) => return usage_error(&e),
    };
    // Never dropped: the process ends when `run` returns, and freeing the session's tables
    // and the compiled program first took 8% of a one-line script's start-up. (Nothing in
    // it needs its drop: output is written as it goes, a picture file is committed or
    // removed by the renderer.)
    let mut interp = std::mem::ManuallyDrop::new(Interpreter::new());
    interp.set_limits(limits);
    if let Some(k) = cli.render {
        if let Err(e) = interp.picture_mut().set_resolution(k as f64) {
            return usage_error(&format!("--render: {e}"));
        }
    }
    match (&cli.command, &cli.file, &cli.code) {
        (Some(Command::Check { file }), _, _) => {
            let result = if file.as_os_str() == "-" {
                match read_stdin(&interp) {
                    Ok(src) => interp.check("<stdin>", &src),
                    Err(e) => return usage_error(&e),
                }
            } else {
                interp.check_path(file)
            };
            match result {
                Ok(()) => ExitCode::SUCCESS,
                Err(d) => report(&interp, &d),
            }
        }
        (Some(Command::Fmt { check, files }), _, _) => ExitCode::from(dq::fmt::command::run(
            files,
            *check,
            interp.limits().max_source,
            std::io::stderr().is_terminal(),
        )),
        (Some(Command::Lsp), _, _) => match dq::lsp::run() {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("dq lsp: {e}");
                ExitCode::from(2)
            }
        },
        (Some(Command::Repl), _, _) | (None, None, None) => {
            stop_on_signals(&interp, true);
            dq::repl::run(std::mem::ManuallyDrop::into_inner(interp))
        }
        (None, _, Some(code)) => {
            stop_on_signals(&interp, false);
            interp.set_default_output(default_output(cli.output.as_deref(), Path::new("out")));
            interp.set_default_movie_output(movie_output(cli.output.as_deref(), Path::new("out")));
            let status = StatusLine::start(&interp.progress(), "the script");
            let result = interp.run("<command line>", code);
            finish(
                &mut interp,
                result,
                status,
                cli.output.as_deref(),
                Path::new("out"),
            )
        }
        (None, Some(file), None) => {
            stop_on_signals(&interp, false);
            let (result, status, stem) = if file.as_os_str() == "-" {
                match read_stdin(&interp) {
                    Ok(src) => {
                        interp.set_default_output(default_output(
                            cli.output.as_deref(),
                            Path::new("out"),
                        ));
                        interp.set_default_movie_output(movie_output(
                            cli.output.as_deref(),
                            Path::new("out"),
                        ));
                        let status = StatusLine::start(&interp.progress(), "the script");
                        (interp.run("<stdin>", &src), status, PathBuf::from("out"))
                    }
                    Err(e) => return usage_error(&e),
                }
            } else {
                let stem = file
                    .file_stem()
                    .map(PathBuf::from)
                    .unwrap_or_else(|| PathBuf::from("out"));
                interp.set_default_output(default_output(cli.output.as_deref(), &stem));
                interp.set_default_movie_output(movie_output(cli.output.as_deref(), &stem));
                interp.set_dialect(dq::Dialect::of_path(file));
                let name = file.file_name().map_or(file.as_os_str(), |n| n);
                let status = StatusLine::start(&interp.progress(), &name.to_string_lossy());
                (interp.run_path(file), status, stem)
            };
            finish(&mut interp, result, status, cli.output.as_deref(), &stem)
        }
    }
}

/// Ctrl-C (SIGINT) stops the running script with the error `interrupted`: no picture is
/// written and the REPL keeps its state. A second Ctrl-C before the interpreter has noticed
/// the first (it is inside one long built-in call) ends the process with status 130. Outside
/// the REPL, so does a first Ctrl-C when no script is running to notice it (while checking,
/// or while the picture is drawn after the run). SIGTERM and SIGHUP end the process at once
/// (status 143, 129). Whatever ends it removes the temporary file of a picture being written.
fn stop_on_signals(interp: &Interpreter, in_repl: bool) {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let handle = interp.interrupt_handle();
    let progress = interp.progress();
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
        return;
    };
    std::thread::spawn(move || {
        for signal in signals.forever() {
            let unnoticed = !in_repl && progress.stage() != Stage::Running;
            if signal != SIGINT || handle.is_pending() || unnoticed {
                progress.clear();
                dq::render::exit_removing_partial_files(128 + signal);
            }
            handle.interrupt();
        }
    });
}

fn default_output(output: Option<&Path>, stem: &Path) -> PathBuf {
    output
        .map(Path::to_path_buf)
        .unwrap_or_else(|| stem.with_extension("png"))
}

/// Where `a.movie()` writes: the `-o` file, or the script's name with `.gif`.
fn movie_output(output: Option<&Path>, stem: &Path) -> PathBuf {
    output
        .map(Path::to_path_buf)
        .unwrap_or_else(|| stem.with_extension("gif"))
}

/// After a run: report errors, or write the picture if the script drew one.
fn finish(
    interp: &mut Interpreter,
    result: Result<(), Diagnostics>,
    status: StatusLine,
    output: Option<&Path>,
    stem: &Path,
) -> ExitCode {
    if let Err(d) = result {
        drop(status);
        return report(interp, &d);
    }
    if let Err(e) = dq::stdout::flush() {
        drop(status);
        return match dq::stdout::state() {
            dq::stdout::State::Closed => ExitCode::from(STDOUT_CLOSED),
            _ => usage_error(&e),
        };
    }
    if interp.machine().host.shipped {
        return ExitCode::SUCCESS;
    }
    // `settings.outformat = "svg";` chooses the format of a picture named after the script.
    let out = match (output, interp.outformat()) {
        (None, Some(format)) => stem.with_extension(format.extension()),
        _ => default_output(output, stem),
    };
    if interp.picture().is_empty() {
        return ExitCode::SUCCESS;
    }
    let written = interp.write_picture(&out);
    drop(status);
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // The picture's own faults (and the run's limits) are the script's: status 1.
            let phase = match e.failure {
                Failure::Picture => Phase::Runtime,
                Failure::Output => Phase::Io,
            };
            let d = Diagnostics::from(vec![Diagnostic::unplaced(phase, e.message)]);
            report(interp, &d)
        }
    }
}
