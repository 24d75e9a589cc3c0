//! The `dq` command: a thin user of the library.

use clap::{Parser, Subcommand};
use dq::progress::{Stage, StatusLine};
use dq::render::Failure;
use dq::{Diagnostic, Diagnostics, Interpreter, Limits, Phase};
use std::io::{IsTerminal, Read};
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
  dq FILE.dq -o OUT.png the same, picture to OUT.png (OUT.svg: as SVG)
  dq check FILE.dq      report every error in FILE.dq; run nothing
  dq -e 'CODE'          run CODE as a script
  dq -                  read the script from standard input
  dq                    the interactive REPL (also `dq repl`)

A first script:

  dual Θ = dual(pi/4, 1);                    // turn π/4, slide 1
  dualquat L = line(O, (1, 1, 0));           // the line through O along (1,1,0)
  write(transform_line(motor(Θ, line(O, Z)), L));

Exit status: 0 success; 1 an error in the script; 2 a usage or I/O error.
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

    /// Where to write the picture: a .png or .svg name (default: the script's name with .png,
    /// in the current directory).
    #[arg(short = 'o', long = "output", value_name = "OUT.png")]
    output: Option<PathBuf>,

    #[command(flatten)]
    limits: LimitArgs,
}

#[derive(clap::Args, Debug, Clone)]
struct LimitArgs {
    /// Stop after this many loop iterations and calls (for untrusted scripts).
    #[arg(long, value_name = "N")]
    max_steps: Option<u64>,
    /// Stop after this many seconds of running.
    #[arg(long, value_name = "SECONDS")]
    timeout: Option<f64>,
    /// The deepest allowed nesting of calls.
    #[arg(long, value_name = "N", default_value_t = 10_000)]
    max_depth: usize,
    /// The longest allowed array.
    #[arg(long, value_name = "N")]
    max_array: Option<usize>,
    /// The most bytes `write` may print.
    #[arg(long, value_name = "BYTES")]
    max_output: Option<usize>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Parse and type-check a script; report every error and run nothing.
    Check {
        /// The script to check (`-` reads standard input).
        file: PathBuf,
    },
    /// The interactive REPL.
    Repl,
}

impl LimitArgs {
    fn to_limits(&self) -> Result<Limits, String> {
        let mut l = Limits {
            max_steps: self.max_steps,
            max_call_depth: self.max_depth,
            ..Limits::default()
        };
        if let Some(t) = self.timeout {
            if !(t > 0.0 && t.is_finite()) {
                return Err(format!(
                    "--timeout must be a positive number of seconds, not {t}"
                ));
            }
            l.timeout = Some(Duration::from_secs_f64(t));
        }
        if let Some(n) = self.max_array {
            l.max_array_len = n;
        }
        if let Some(n) = self.max_output {
            l.max_output = n;
        }
        Ok(l)
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    // Deep (but legal) programs recurse deeply; give the interpreter room.
    let worker = std::thread::Builder::new()
        .stack_size(512 << 20)
        .spawn(move || run(cli));
    match worker.map(|h| h.join()) {
        Ok(Ok(code)) => code,
        _ => {
            eprintln!("dq: internal error (please report it with the script that caused it)");
            ExitCode::from(70)
        }
    }
}

fn report(interp: &Interpreter, d: &Diagnostics) -> ExitCode {
    eprint!("{}", interp.render(d, std::io::stderr().is_terminal()));
    ExitCode::from(d.exit_code() as u8)
}

fn usage_error(msg: &str) -> ExitCode {
    eprintln!("dq: {msg}");
    ExitCode::from(2)
}

fn read_stdin() -> Result<String, String> {
    let mut s = String::new();
    std::io::stdin()
        .read_to_string(&mut s)
        .map_err(|e| format!("cannot read standard input: {e}"))?;
    Ok(s)
}

fn run(cli: Cli) -> ExitCode {
    let limits = match cli.limits.to_limits() {
        Ok(l) => l,
        Err(e) => return usage_error(&e),
    };
    let mut interp = Interpreter::new();
    interp.set_limits(limits);
    match (&cli.command, &cli.file, &cli.code) {
        (Some(Command::Check { file }), _, _) => {
            let result = if file.as_os_str() == "-" {
                match read_stdin() {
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
        (Some(Command::Repl), _, _) | (None, None, None) => {
            stop_on_ctrl_c(&interp, true);
            dq::repl::run(interp)
        }
        (None, _, Some(code)) => {
            stop_on_ctrl_c(&interp, false);
            interp.set_default_output(default_output(cli.output.as_deref(), Path::new("out")));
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
            stop_on_ctrl_c(&interp, false);
            let (result, status, stem) = if file.as_os_str() == "-" {
                match read_stdin() {
                    Ok(src) => {
                        interp.set_default_output(default_output(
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
                let name = file.file_name().map_or(file.as_os_str(), |n| n);
                let status = StatusLine::start(&interp.progress(), &name.to_string_lossy());
                (interp.run_path(file), status, stem)
            };
            finish(&mut interp, result, status, cli.output.as_deref(), &stem)
        }
    }
}

/// Ctrl-C stops the running script with the error `interrupted`: no picture is written and
/// the REPL keeps its state. A second Ctrl-C before the interpreter has noticed the first (it
/// is inside one long built-in call) ends the process with status 130. Outside the REPL, so
/// does a first Ctrl-C when no script is running to notice it (while checking, or while the
/// picture is drawn after the run).
fn stop_on_ctrl_c(interp: &Interpreter, in_repl: bool) {
    let handle = interp.interrupt_handle();
    let progress = interp.progress();
    let _ = ctrlc::set_handler(move || {
        let unnoticed = !in_repl && progress.stage() != Stage::Running;
        if handle.is_pending() || unnoticed {
            progress.clear();
            dq::render::remove_partial_file();
            std::process::exit(130);
        }
        handle.interrupt();
    });
}

fn default_output(output: Option<&Path>, stem: &Path) -> PathBuf {
    output
        .map(Path::to_path_buf)
        .unwrap_or_else(|| stem.with_extension("png"))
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
    if interp.machine().shipped {
        return ExitCode::SUCCESS;
    }
    let out = default_output(output, stem);
    let picture = interp.picture();
    if picture.is_empty() {
        return ExitCode::SUCCESS;
    }
    let written = picture.write_file(&out);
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
