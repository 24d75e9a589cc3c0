// TEMPORARY placeholder until the REPL lands (not committed).
pub fn run(_interp: crate::Interpreter) -> std::process::ExitCode {
    eprintln!("the REPL is not built yet");
    std::process::ExitCode::from(2)
}
