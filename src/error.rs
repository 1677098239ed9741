//! The one error type of the library.
//!
//! Every fallible public function returns [`Error`]. Each variant names the offending
//! parameter or input and, where there is one, the range it must lie in, so that a user
//! (or the CLI, which prints it on one line and exits with code 2) knows what to change.

use std::fmt;

/// The bounds of a valid range, printed with the right brackets.
///
/// Angles are stored in radians and printed in degrees, with radians in parentheses,
/// because the CLI speaks degrees and the library radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower bound (may be `f64::NEG_INFINITY`).
    pub low: f64,
    /// Upper bound (may be `f64::INFINITY`).
    pub high: f64,
    /// Whether the lower bound itself is excluded.
    pub low_open: bool,
    /// Whether the upper bound itself is excluded.
    pub high_open: bool,
    /// Whether the bounds (and the value) are angles in radians.
    pub angle: bool,
}

impl Range {
    /// The open interval (low, high).
    pub fn open(low: f64, high: f64) -> Self {
        Range { low, high, low_open: true, high_open: true, angle: false }
    }
    /// The interval [low, high).
    pub fn closed_open(low: f64, high: f64) -> Self {
        Range { low, high, low_open: false, high_open: true, angle: false }
    }
    /// The closed interval [low, high].
    pub fn closed(low: f64, high: f64) -> Self {
        Range { low, high, low_open: false, high_open: false, angle: false }
    }
    /// The half line (low, ∞).
    pub fn positive_from(low: f64) -> Self {
        Range::open(low, f64::INFINITY)
    }
    /// The half line [low, ∞).
    pub fn at_least(low: f64) -> Self {
        Range { low, high: f64::INFINITY, low_open: false, high_open: true, angle: false }
    }
    /// The same bounds, marked as angles in radians.
    pub fn as_angle(self) -> Self {
        Range { angle: true, ..self }
    }
    /// Whether `value` lies in the range (NaN never does).
    pub fn contains(&self, value: f64) -> bool {
        let above = if self.low_open { value > self.low } else { value >= self.low };
        let below = if self.high_open { value < self.high } else { value <= self.high };
        above && below
    }
    fn fmt_bound(&self, x: f64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if x.is_infinite() {
            write!(f, "{}", if x > 0.0 { "∞" } else { "-∞" })
        } else if self.angle {
            write!(f, "{:.6}°", x.to_degrees())
        } else {
            write!(f, "{x}")
        }
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", if self.low_open { "(" } else { "[" })?;
        self.fmt_bound(self.low, f)?;
        write!(f, ", ")?;
        self.fmt_bound(self.high, f)?;
        write!(f, "{}", if self.high_open { ")" } else { "]" })?;
        if self.angle {
            write!(f, " = ")?;
            write!(
                f,
                "{}{}, {}{} rad",
                if self.low_open { "(" } else { "[" },
                self.low,
                self.high,
                if self.high_open { ")" } else { "]" }
            )?;
        }
        Ok(())
    }
}

/// Everything that can go wrong in granshear.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A parameter or input lies outside the range where the model (or the formula) holds.
    #[error("{name} = {} is outside {range}{}", fmt_value(*.value, range.angle), note_suffix(.note))]
    OutOfRange {
        /// Code name of the parameter, as in MODEL.md (`theta`, `phi_m`, `s`, …).
        name: &'static str,
        /// The value given (radians for angles).
        value: f64,
        /// The valid range.
        range: Range,
        /// Why the range is what it is (e.g. `"(theta_min, theta_max)"`), or empty.
        note: String,
    },
    /// A quantity needs an input that was not given.
    #[error("{quantity} needs the input {name}")]
    MissingInput {
        /// The quantity asked for.
        quantity: String,
        /// The missing input's code name.
        name: &'static str,
    },
    /// A quantity name that granshear does not know.
    #[error("unknown quantity `{name}`; known quantities: {known}")]
    UnknownQuantity {
        /// What was asked for.
        name: String,
        /// The known names, comma separated.
        known: String,
    },
    /// A quantity whose name is reserved but which this build cannot compute.
    #[error("{quantity} is not available: {reason}")]
    Unavailable {
        /// The quantity asked for.
        quantity: String,
        /// Why not.
        reason: String,
    },
    /// A numerical method did not reach the requested accuracy.
    #[error("{method} did not converge: {detail}")]
    NoConvergence {
        /// The method (e.g. `"tanh-sinh quadrature"`).
        method: &'static str,
        /// What it achieved.
        detail: String,
    },
    /// A problem that has no solution for these inputs (e.g. no sign change for a root).
    #[error("no solution: {0}")]
    NoSolution(String),
    /// A malformed input file (scene), with where the problem is.
    #[error("{file}:{line}: {message}")]
    Input {
        /// The file's path.
        file: String,
        /// The line (1-based; 0 if unknown).
        line: usize,
        /// What is wrong, naming the field.
        message: String,
    },
    /// A result larger than the largest double (≈ 1.8e308), with the input that makes it so.
    #[error("{quantity} overflows (exceeds 1.8e308): caused by {cause}")]
    Overflow {
        /// The quantity asked for.
        quantity: String,
        /// The input (or inputs) that make it overflow, e.g. `"f0 (Q grows like F0^{5/2})"`.
        cause: &'static str,
    },
}

fn fmt_value(value: f64, angle: bool) -> String {
    if angle {
        format!("{:.6}° ({} rad)", value.to_degrees(), value)
    } else {
        format!("{value}")
    }
}

fn note_suffix(note: &str) -> String {
    if note.is_empty() {
        String::new()
    } else {
        format!(" {note}")
    }
}

impl Error {
    /// Shorthand for [`Error::OutOfRange`].
    pub fn out_of_range(name: &'static str, value: f64, range: Range, note: impl Into<String>) -> Self {
        Error::OutOfRange { name, value, range, note: note.into() }
    }
}

/// Checks that `value` is finite and inside `range`, naming `name` in the error.
///
/// ```
/// use granshear::error::{check, Range};
/// assert!(check("h", 2.0, Range::positive_from(0.0), "").is_ok());
/// assert!(check("h", f64::NAN, Range::positive_from(0.0), "").is_err());
/// ```
pub fn check(name: &'static str, value: f64, range: Range, note: &str) -> Result<f64, Error> {
    if range.contains(value) {
        Ok(value)
    } else {
        Err(Error::out_of_range(name, value, range, note))
    }
}

/// The library's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
