//! The examples' exit convention, shared by those that read arguments: bad input (an angle
//! outside (θmin, θmax), an unwritable path) is one line on stderr and exit status 2, as on
//! the CLI.

/// Runs `run`, turning its error into `error: …` on stderr and exit status 2.
pub fn report<E: std::fmt::Display>(run: impl FnOnce() -> Result<(), E>) -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(2)
        }
    }
}
