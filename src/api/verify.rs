//! The verification table at given parameters: `granshear verify --json`,
//! `granshear.verify(**params)` and `GET /api/verify`.

use super::meta::SCHEMA_VERSION;
use super::settings::Settings;
use crate::error::{Error, Result};
use crate::model::Params;
use crate::report::verify::{self, Status};
use serde::Serialize;

/// One row of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VerifyRow {
    /// The paper's label (its printed equation number, or a short name).
    pub label: &'static str,
    /// What the paper says.
    pub statement: String,
    /// The independent route.
    pub route: String,
    /// What was computed.
    pub computed: String,
    /// The status as the table prints it.
    pub status: String,
    /// Whether the statement holds.
    pub holds: bool,
    /// Whether it is expected to hold (false for the paper's fits and approximate claims).
    pub expected_to_hold: bool,
}

/// The report under one parameter set.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VerifyOutcome {
    /// The parameters.
    pub params: Params,
    /// The rows, in the paper's order.
    pub rows: Vec<VerifyRow>,
    /// How many rows expected to hold do not.
    pub failures: usize,
    /// The version of this JSON schema.
    pub schema_version: u32,
}

/// The verification report under the paper's parameters of `settings` (it reads no input,
/// closure or μ(I) parameter: the report checks the paper's closure).
///
/// ```
/// use granshear::api::{verify, Settings};
/// let report = verify(&Settings::new().with("mu", 0.5)?)?;
/// assert_eq!(report.params.mu, 0.5);
/// assert!(report.rows.iter().any(|r| r.label == "eq. qheap"));
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn verify(settings: &Settings) -> Result<VerifyOutcome> {
    let given: Vec<&'static str> = settings.given_inputs().given().map(|(i, _)| i.name()).collect();
    let (_, mu_i, ngf) = settings.given_parameters();
    let unused: Vec<&'static str> = given.into_iter().chain(mu_i).chain(ngf).collect();
    if !unused.is_empty() || settings.closure_given() {
        let unused = if unused.is_empty() { vec!["closure"] } else { unused };
        return Err(Error::UnusedInput {
            consumer: "verify".into(),
            unused,
            reads: "the paper's parameters only (it checks the paper's closure)".into(),
        });
    }
    let params = settings.params()?;
    let checks = verify::run_with(&params)?;
    let failures = verify::failures(&checks).len();
    let rows = checks
        .into_iter()
        .map(|c| VerifyRow {
            label: c.label,
            holds: matches!(c.status, Status::Holds { .. }),
            status: c.status.text(),
            statement: c.statement,
            route: c.route,
            computed: c.computed,
            expected_to_hold: c.expected_to_hold,
        })
        .collect();
    Ok(VerifyOutcome { params, rows, failures, schema_version: SCHEMA_VERSION })
}

impl VerifyOutcome {
    /// The report as the Markdown table `granshear verify` prints.
    pub fn to_markdown(&self) -> String {
        let cell = |s: &str| s.replace('|', "\\|").replace('\n', " ");
        let mut out = String::from("| statement | we computed | status |\n|---|---|---|\n");
        for r in &self.rows {
            out.push_str(&format!(
                "| **{}**: {} | {}: {} | {} |\n",
                cell(r.label),
                cell(&r.statement),
                cell(&r.route),
                cell(&r.computed),
                cell(&r.status)
            ));
        }
        out
    }
}
