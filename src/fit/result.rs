//! What a fit returns: best-fit values with standard errors and correlations, the
//! goodness of fit and what the solver spent.

use nalgebra::DMatrix;
use serde::Serialize;

/// Why Levenberg–Marquardt stopped on a fit that succeeded (its failures are errors:
/// [`crate::Error::NoConvergence`] and the model's own refusals).
///
/// Serialised as the sentence [`Termination`]'s `Display` gives, as `granshear fit --json`
/// always printed it.
///
/// ```
/// use granshear::fit::result::Termination;
/// let t = Termination::Converged { ftol: true, xtol: false };
/// assert_eq!(t.to_string(), "converged: relative change of chi2 (ftol)");
/// assert!(t.is_converged() && !Termination::RoundingLimit { what: "ftol".into() }.is_converged());
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Termination {
    /// The residuals are exactly zero.
    ResidualsZero,
    /// The residuals are orthogonal to the Jacobian's columns (gtol).
    Orthogonal,
    /// The relative change of χ² (ftol), of the parameters (xtol), or both fell below tolerance.
    Converged {
        /// χ²'s relative change fell below ftol.
        ftol: bool,
        /// The parameters' relative change fell below xtol.
        xtol: bool,
    },
    /// No further improvement is possible in floating point.
    RoundingLimit {
        /// In what (the solver's word: ftol, xtol or gtol).
        what: String,
    },
}

impl Termination {
    /// Whether the solver met a tolerance (or zero residuals), rather than stopping at the
    /// rounding limit.
    pub fn is_converged(&self) -> bool {
        !matches!(self, Termination::RoundingLimit { .. })
    }
}

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Termination::ResidualsZero => write!(f, "residuals exactly zero"),
            Termination::Orthogonal => write!(f, "converged: residuals orthogonal to the Jacobian (gtol)"),
            Termination::Converged { ftol, xtol } => write!(
                f,
                "converged: {}",
                match (ftol, xtol) {
                    (true, true) => "relative change of chi2 and of the parameters (ftol, xtol)",
                    (true, false) => "relative change of chi2 (ftol)",
                    _ => "relative change of the parameters (xtol)",
                }
            ),
            Termination::RoundingLimit { what } => {
                write!(f, "converged to rounding: no further improvement possible in {what}")
            }
        }
    }
}

impl Serialize for Termination {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

/// The outcome of a successful fit.
///
/// Standard errors come from the covariance C = s²(JᵀJ)⁻¹ of the linearised problem at the
/// optimum, J the Jacobian of the weighted residuals in the natural parameters; s² = 1 when
/// the data carry σ (χ² then measures the fit), s² = χ²/ν (the reduced χ²) when they do not
/// (the scatter of the residuals then estimates σ). Correlations are Cᵢⱼ/√(CᵢᵢCⱼⱼ).
///
/// ```
/// # use granshear::fit::result::{FitResult, Termination};
/// let r = FitResult { names: vec!["mu".into()], values: vec![0.36], standard_errors: vec![0.01],
///     correlation: nalgebra::DMatrix::identity(1, 1), chi2: 9.0, dof: 9, reduced_chi2: 1.0,
///     residual_rms: 0.95, weighted: false, iterations: 4, evaluations: 12,
///     termination: Termination::ResidualsZero, warnings: vec![] };
/// assert_eq!(r.value("mu"), Some(0.36));
/// assert!(serde_json::to_string(&r).unwrap().contains("\"correlation\":[[1.0]]"));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitResult {
    /// The free parameters' names.
    pub names: Vec<String>,
    /// Their best-fit values.
    pub values: Vec<f64>,
    /// Their standard errors.
    pub standard_errors: Vec<f64>,
    /// The correlation matrix, n × n (serialised as rows).
    #[serde(serialize_with = "rows")]
    pub correlation: DMatrix<f64>,
    /// χ² = Σ rᵢ², r the weighted residuals.
    pub chi2: f64,
    /// Degrees of freedom ν = points − free parameters.
    pub dof: usize,
    /// χ²/ν (NaN-free: 0 when ν = 0).
    pub reduced_chi2: f64,
    /// √(χ²/points): the RMS of the residuals, in the data's unit without σ, in units of
    /// σ with it.
    pub residual_rms: f64,
    /// Whether the data carried σ.
    pub weighted: bool,
    /// Solver iterations (Jacobian evaluations).
    pub iterations: usize,
    /// Residual-vector evaluations by the solver (the final Jacobian's not counted).
    pub evaluations: usize,
    /// Why the solver stopped.
    pub termination: Termination,
    /// Anything the user should know (e.g. steps rejected at a validity boundary).
    pub warnings: Vec<String>,
}

impl FitResult {
    /// The best-fit value of a parameter by name.
    ///
    /// ```
    /// # use granshear::fit::result::{FitResult, Termination};
    /// # let r = FitResult { names: vec!["f0".into()], values: vec![1.5], standard_errors: vec![0.1],
    /// #     correlation: nalgebra::DMatrix::identity(1, 1), chi2: 1.0, dof: 1, reduced_chi2: 1.0,
    /// #     residual_rms: 1.0, weighted: true, iterations: 1, evaluations: 2,
    /// #     termination: Termination::ResidualsZero, warnings: vec![] };
    /// assert_eq!(r.value("f0"), Some(1.5));
    /// assert_eq!(r.value("mu"), None);
    /// ```
    pub fn value(&self, name: &str) -> Option<f64> {
        self.names.iter().position(|n| n == name).map(|i| self.values[i])
    }

    /// The standard error of a parameter by name.
    ///
    /// ```
    /// # use granshear::fit::result::{FitResult, Termination};
    /// # let r = FitResult { names: vec!["f0".into()], values: vec![1.5], standard_errors: vec![0.1],
    /// #     correlation: nalgebra::DMatrix::identity(1, 1), chi2: 1.0, dof: 1, reduced_chi2: 1.0,
    /// #     residual_rms: 1.0, weighted: true, iterations: 1, evaluations: 2,
    /// #     termination: Termination::ResidualsZero, warnings: vec![] };
    /// assert_eq!(r.standard_error("f0"), Some(0.1));
    /// ```
    pub fn standard_error(&self, name: &str) -> Option<f64> {
        self.names.iter().position(|n| n == name).map(|i| self.standard_errors[i])
    }

    /// A plain-text table: one line per parameter (value ± error), then the correlation
    /// matrix and the goodness of fit.
    ///
    /// ```
    /// # use granshear::fit::result::{FitResult, Termination};
    /// # let r = FitResult { names: vec!["f0".into()], values: vec![1.5], standard_errors: vec![0.1],
    /// #     correlation: nalgebra::DMatrix::identity(1, 1), chi2: 1.0, dof: 1, reduced_chi2: 1.0,
    /// #     residual_rms: 1.0, weighted: true, iterations: 1, evaluations: 2,
    /// #     termination: Termination::ResidualsZero, warnings: vec![] };
    /// assert!(r.to_text().starts_with("f0"));
    /// ```
    pub fn to_text(&self) -> String {
        let mut lines: Vec<String> = self
            .names
            .iter()
            .zip(&self.values)
            .zip(&self.standard_errors)
            .map(|((n, v), e)| format!("{n:<10} = {v:<22} ± {e:.3e}"))
            .collect();
        if self.names.len() > 1 {
            lines.push(format!("correlation ({})", self.names.join(", ")));
            for i in 0..self.names.len() {
                let row: Vec<String> =
                    (0..self.names.len()).map(|j| format!("{:>7.4}", self.correlation[(i, j)])).collect();
                lines.push(format!("  {}", row.join(" ")));
            }
        }
        lines.push(format!(
            "chi2 = {:.6e}, dof = {}, reduced chi2 = {:.6e}{}",
            self.chi2,
            self.dof,
            self.reduced_chi2,
            if self.weighted { "" } else { " (no sigma: errors scaled by it)" }
        ));
        lines.push(format!("residual rms = {:.6e}", self.residual_rms));
        lines.push(format!(
            "{} iterations, {} evaluations, {}",
            self.iterations, self.evaluations, self.termination
        ));
        lines.join("\n")
    }
}

fn rows<S: serde::Serializer>(matrix: &DMatrix<f64>, serializer: S) -> Result<S::Ok, S::Error> {
    let rows: Vec<Vec<f64>> =
        (0..matrix.nrows()).map(|i| (0..matrix.ncols()).map(|j| matrix[(i, j)]).collect()).collect();
    serde::Serialize::serialize(&rows, serializer)
}
