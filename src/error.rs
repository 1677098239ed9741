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
            write!(f, "{}", crate::format::shortest(x))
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
                crate::format::shortest(self.low),
                crate::format::shortest(self.high),
                if self.high_open { ")" } else { "]" }
            )?;
        }
        Ok(())
    }
}

/// Everything that can go wrong in granshear.
///
/// Non-exhaustive: a match needs a wildcard arm, so that new variants can be added.
///
/// ```
/// use granshear::{Error, analytic::heap::Heap, Params};
/// let err = Heap::new(&Params::default(), 1.0).unwrap_err();
/// match err {
///     Error::OutOfRange { name, .. } => assert_eq!(name, "theta"),
///     other => panic!("{other}"),
/// }
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter or input lies outside the range where the model (or the formula) holds.
    #[error("{name} = {} is outside {range}{}", fmt_value(*.value, range.angle), note_suffix(.note))]
    OutOfRange {
        /// Code name of the parameter, as in docs/MODEL.md (`theta`, `phi_m`, `s`, …).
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
    /// An input was given that the quantity, profile or scene does not read: refused, so
    /// that a value the user meant to matter is never silently ignored.
    #[error("{consumer} does not use the input{} {} (it reads: {reads})", if .unused.len() > 1 { "s" } else { "" }, .unused.join(", "))]
    UnusedInput {
        /// What was asked for (`heap-thickness`, `profile heap`, `scene "…"`).
        consumer: String,
        /// The code names of the inputs given that it does not read.
        unused: Vec<&'static str>,
        /// The inputs it does read, comma separated (or `nothing`).
        reads: String,
    },
    /// A quantity name that granshear does not know.
    #[error("unknown quantity `{name}`; known quantities: {known}")]
    UnknownQuantity {
        /// What was asked for.
        name: String,
        /// The known names, comma separated.
        known: String,
    },
    /// A name in a request (a keyword, a query key) that is no input, parameter or option.
    #[error("unknown name `{name}`; known names: {known}")]
    UnknownName {
        /// What was given.
        name: String,
        /// The known code names, comma separated.
        known: String,
    },
    /// A result that is not finite (an overflow or an undefined result at these inputs):
    /// never handed to a user as a value.
    #[error(
        "{what} = {value} is not finite (overflow or an undefined result at these inputs); nothing printed"
    )]
    NotFiniteResult {
        /// What it is (`heap-flux`, `profile heap: velocity at z = 3`).
        what: String,
        /// The value.
        value: f64,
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
    /// An input that is finite and in range but unusable as given (e.g. depths out of
    /// order, a layout that does not fit the flow).
    #[error("{name}: {reason}")]
    InvalidInput {
        /// The input's code name.
        name: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// A computation that would leave the floating-point range, naming the input that
    /// drives it there.
    #[error("overflow: {detail} (input {name})")]
    Overflow {
        /// The input (or search variable) whose value overflows.
        name: &'static str,
        /// Where it happened.
        detail: String,
    },
    /// A function handed to a numerical method returned a non-finite value.
    #[error("{method}: {detail}")]
    NonFinite {
        /// The method that met it (e.g. `"Brent"`).
        method: &'static str,
        /// Where, with the argument.
        detail: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {message}")]
    Io {
        /// The file or folder.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// Drawing a figure failed.
    #[error("drawing {what}: {message}")]
    Render {
        /// The figure (its title or file).
        what: String,
        /// The plotting backend's message.
        message: String,
    },
    /// Two inputs that each choose the same thing (e.g. the closure) disagree.
    #[error("{first} and {second} disagree: {detail}")]
    Conflict {
        /// The first input's code name.
        first: &'static str,
        /// The second input's code name.
        second: &'static str,
        /// What each chose.
        detail: String,
    },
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
    /// A fit (`granshear fit`) names a free parameter or input that granshear does not know.
    #[error("unknown fit parameter `{name}`; known: {known}")]
    UnknownParameter {
        /// What was asked for.
        name: String,
        /// The known names, comma separated.
        known: String,
    },
    /// A fit frees a parameter the fitted quantity does not depend on (its Jacobian column
    /// is exactly zero), so the data say nothing about it.
    #[error("{quantity} does not depend on {name}: it cannot be fitted")]
    UnusedParameter {
        /// The fitted quantity.
        quantity: String,
        /// The free parameter.
        name: String,
    },
    /// A fit with fewer data points than free parameters (one more is needed without σ, to
    /// estimate the scatter).
    #[error("{points} data points cannot determine {free} free parameters and their errors (need at least {needed})")]
    TooFewPoints {
        /// The number of data rows.
        points: usize,
        /// The number of free parameters.
        free: usize,
        /// The number of rows needed.
        needed: usize,
    },
    /// A fit whose Jacobian is singular: the data determine only a combination of the named
    /// parameters (the largest components of the Jacobian's null vector).
    #[error("singular fit: the data determine only a combination of {} (condition number {condition:.3e}); fix one of them", .parameters.join(", "))]
    SingularFit {
        /// The degenerate parameters.
        parameters: Vec<String>,
        /// The column-scaled Jacobian's condition number σmax/σmin.
        condition: f64,
    },
    /// A fit driven out of the parameters' valid range: its best fit lies on or beyond a bound.
    #[error("the fit left the valid range: {name} was driven to {value} at the edge of {range}")]
    FitOutOfRange {
        /// The parameter (or input) that reached the edge.
        name: String,
        /// Where it stopped.
        value: f64,
        /// Its valid range, or the constraint it met.
        range: String,
    },
    /// A rheology that has no stationary state of the asked flow at all (e.g. local μ(I) on
    /// a heap: τxz/τzz = tanθ at every depth fixes I, so the shear rate grows as √z), as
    /// opposed to an input outside a range.
    ///
    /// ```
    /// let e = granshear::Error::NoStationaryState { rheology: "mu(I)", flow: "heap", reason: "I is uniform".into() };
    /// assert_eq!(e.to_string(), "mu(I) has no stationary state on a heap: I is uniform");
    /// ```
    #[error("{rheology} has no stationary state on a {flow}: {reason}")]
    NoStationaryState {
        /// The rheology (`mu(I)`).
        rheology: &'static str,
        /// The flow (`heap`).
        flow: &'static str,
        /// Why, in one sentence.
        reason: String,
    },
}

/// The value in shortest round-trip form (an exponent where it is shorter: 1e308, not 309
/// digits), so that a one-line error stays short.
fn fmt_value(value: f64, angle: bool) -> String {
    if angle {
        format!("{:.6}° ({} rad)", value.to_degrees(), crate::format::shortest(value))
    } else {
        crate::format::shortest(value)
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
    /// An [`Error::Io`] for `path` from an I/O error, keeping its message.
    ///
    /// ```
    /// let e = std::fs::read("/no/such/file").map_err(|e| granshear::Error::io("/no/such/file", &e));
    /// assert!(matches!(e, Err(granshear::Error::Io { .. })));
    /// ```
    pub fn io(path: impl std::fmt::Display, source: &std::io::Error) -> Self {
        Error::Io { path: path.to_string(), message: source.to_string() }
    }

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
