//! What the CLI writes, and how it fails: one-line errors of at most [`MAX_ERROR_CHARS`]
//! characters, and stdout written through one locked handle so that a closed pipe ends the
//! run quietly instead of panicking. Its numbers are the library's
//! [`granshear::format::shortest`].

use granshear::Error;
use std::fmt;
use std::io::Write;

/// The longest error line printed (longer messages are cut at a word with `…`).
pub const MAX_ERROR_CHARS: usize = 200;

/// Exit code when the reader closed the pipe (128 + SIGPIPE, as a shell reports it).
pub const EXIT_CLOSED_PIPE: u8 = 141;

/// Why a command failed; printed as one line on stderr with exit code 2.
#[derive(Debug)]
pub enum Failure {
    /// The library refused the inputs or could not compute.
    Model(Error),
    /// Flags that contradict each other.
    Usage(String),
}

impl From<Error> for Failure {
    fn from(error: Error) -> Self {
        Failure::Model(error)
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            // Worded in the library, so that the explorer's 400s say the same.
            Failure::Model(error) => write!(f, "{}", granshear::api::message(error)),
            Failure::Usage(message) => write!(f, "{message}"),
        }
    }
}

/// `text` on one line, cut to at most `max` characters at a word boundary, with `…`.
pub use granshear::api::one_line;

/// Writes `text` and a newline to stdout through one locked, flushed handle.
pub fn print(text: &str) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    if !text.ends_with('\n') {
        out.write_all(b"\n")?;
    }
    out.flush()
}

/// How a profile is printed.
#[derive(Debug, Clone, Copy)]
pub enum ProfileFormat {
    /// CSV with a header row.
    Csv,
    /// One JSON object.
    Json,
}

/// Streams a profile to stdout through one locked, buffered handle (so that 10⁶ points
/// need no text of 10⁸ bytes in memory), then a newline, flushed.
pub fn print_profile(profile: &granshear::api::ProfileOutcome, format: ProfileFormat) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    match format {
        ProfileFormat::Csv => profile.write_csv(&mut out)?,
        ProfileFormat::Json => {
            profile.write_json(&mut out)?;
            out.write_all(b"\n")?;
        }
    }
    out.flush()
}

/// A line on stderr; a failure to write it is ignored (there is nowhere left to report it).
pub fn note(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "granshear: {line}");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_lines_are_cut_at_a_word() {
        let long = "word ".repeat(100);
        let cut = one_line(&long, 50);
        assert!(cut.chars().count() <= 50 && cut.ends_with("word…"), "{cut}");
        assert_eq!(one_line("a b\nc", 10), "a b c");
    }
}
