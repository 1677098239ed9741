//! One flow's profile by name: the request `granshear profile`, `granshear.profile` and
//! `GET /api/profile` make, and its outcome, written as CSV or JSON while it is read.
//!
//! Why streamed: a profile of 10⁶ points is 6·10⁶ numbers; building the whole text before
//! writing it tripled the memory (312 MB for CSV, 1.06 GB for JSON at 10⁶ points). The
//! writers here format each number into one reused buffer and hand it to the writer, so the
//! peak is the profile's own columns. The number text is the same as before:
//! [`crate::format::write_shortest`] for CSV, serde_json's for JSON. Tested by the doctests,
//! `tests/api.rs` (CSV and JSON equal the columns, meta as the CLI prints it) and
//! `tests/cli.rs`.

use super::meta::{ClosureMeta, ModelParams, SCHEMA_VERSION};
use super::settings::Settings;
use crate::error::{Error, Result};
use crate::eval::Rheology;
use crate::model::inputs::Inputs;
use crate::numeric::flows::profile::Profile;
use crate::profile::{flow_profile, Flow};
use serde::Serialize;
use std::io::Write;

/// The heap profile's extent when none is given, in units of L(θ).
pub const DEFAULT_HEAP_DEPTH: f64 = 5.0;

/// A profile's grid points when none are given.
pub const DEFAULT_POINTS: usize = 101;

/// What a profile records beside its columns; the JSON's `meta` object.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProfileMeta {
    /// The flow's name.
    pub flow: &'static str,
    /// How it was computed.
    pub method: &'static str,
    /// An estimate of the largest absolute error of V over the grid.
    pub velocity_error: f64,
    /// Closure evaluations spent.
    pub evaluations: u32,
    /// Validity warnings.
    pub warnings: Vec<String>,
    /// The parameters of the flow's model.
    pub params: ModelParams,
    /// The inputs given, in the clients' units.
    pub inputs: Inputs,
    /// The closure of the paper's model; `None` (JSON `null`) for another model.
    pub closure: Option<ClosureMeta>,
    /// Grid points.
    pub points: usize,
    /// The heap profile's extent in units of L(θ) (absent for the other flows).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub depth: Option<f64>,
    /// The version of this JSON schema.
    pub schema_version: u32,
}

/// A computed profile and its meta.
///
/// ```
/// use granshear::api::{profile, Settings};
/// let p = profile("heap", &Settings::new().with("theta", 25.0)?.with("points", 11.0)?)?;
/// assert_eq!((p.meta.points, p.meta.depth), (11, Some(5.0)));
/// let mut csv = Vec::new();
/// p.write_csv(&mut csv)?;
/// let text = String::from_utf8(csv).unwrap();
/// assert!(text.starts_with("z,phi,gap,velocity,tau_xz,tau_zz\n0,"));
/// assert_eq!(text.lines().count(), 12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileOutcome {
    /// The columns.
    pub profile: Profile,
    /// What they are.
    pub meta: ProfileMeta,
}

/// Computes the profile of the flow named `flow` under `settings` (`points`, `depth`, the
/// closure, the inputs and the parameters of the flow's model).
pub fn profile(flow: &str, settings: &Settings) -> Result<ProfileOutcome> {
    let flow = Flow::from_name(flow)?;
    let consumer = format!("profile {}", flow.name());
    settings.refuse_other_model(&consumer, flow.rheology(), flow.name())?;
    let params = settings.params()?;
    let options = settings.options()?;
    let depth = match (flow.has_depth(), settings.depth()) {
        (true, depth) => Some(depth.unwrap_or(DEFAULT_HEAP_DEPTH)),
        (false, None) => None,
        (false, Some(_)) => {
            let reads: Vec<&str> = flow.inputs().iter().map(|i| i.name()).collect();
            return Err(Error::UnusedInput { consumer, unused: vec!["depth"], reads: reads.join(", ") });
        }
    };
    let points = settings.points().unwrap_or(DEFAULT_POINTS);
    let inputs = settings.library_inputs();
    let profile = flow_profile(flow, &params, &options, &inputs, points, depth.unwrap_or(0.0))?;
    for (name, values) in profile.columns() {
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(Error::NotFiniteResult {
                what: format!("{consumer}: {name} at z = {}", crate::format::shortest(profile.z[k])),
                value: values[k],
            });
        }
    }
    if !profile.velocity_error.is_finite() {
        return Err(Error::NotFiniteResult {
            what: format!("{consumer}: velocity_error"),
            value: profile.velocity_error,
        });
    }
    let rheology = flow.rheology();
    let meta = ProfileMeta {
        flow: flow.name(),
        method: flow.method(),
        velocity_error: profile.velocity_error,
        evaluations: profile.evaluations,
        warnings: profile.warnings.clone(),
        params: ModelParams::of(rheology, &params, &options),
        inputs: settings.given_inputs(),
        closure: match rheology {
            Rheology::Paper => Some(ClosureMeta::of(&options.closure, &params)),
            _ => None,
        },
        points,
        depth,
        schema_version: SCHEMA_VERSION,
    };
    Ok(ProfileOutcome { profile, meta })
}

impl ProfileOutcome {
    /// The filled columns, named as in the CSV header ([`Profile::columns`]).
    pub fn columns(&self) -> Vec<(&'static str, &[f64])> {
        self.profile.columns()
    }

    /// Writes the profile as CSV (a header row, then one row per point, shortest
    /// round-trip numbers), row by row into `out` (wrap a file or stdout in a
    /// [`std::io::BufWriter`]).
    pub fn write_csv<W: Write>(&self, out: &mut W) -> std::io::Result<()> {
        let columns = self.columns();
        let header: Vec<&str> = columns.iter().map(|(name, _)| *name).collect();
        writeln!(out, "{}", header.join(","))?;
        let mut line = String::with_capacity(160);
        for k in 0..self.profile.z.len() {
            line.clear();
            for (c, (_, values)) in columns.iter().enumerate() {
                if c > 0 {
                    line.push(',');
                }
                crate::format::write_shortest(&mut line, values[k]);
            }
            line.push('\n');
            out.write_all(line.as_bytes())?;
        }
        Ok(())
    }

    /// Writes the profile as one JSON object `{"columns": {name: [values…]}, "meta": {…}}`,
    /// number by number into `out`; the bytes are those of serde_json's serialisation of the
    /// same object.
    #[cfg(feature = "json")]
    pub fn write_json<W: Write>(&self, out: &mut W) -> std::io::Result<()> {
        out.write_all(b"{\"columns\":{")?;
        for (c, (name, values)) in self.columns().iter().enumerate() {
            if c > 0 {
                out.write_all(b",")?;
            }
            write!(out, "\"{name}\":[")?;
            for (k, v) in values.iter().enumerate() {
                if k > 0 {
                    out.write_all(b",")?;
                }
                serde_json::to_writer(&mut *out, v)?;
            }
            out.write_all(b"]")?;
        }
        out.write_all(b"},\"meta\":")?;
        serde_json::to_writer(&mut *out, &self.meta)?;
        out.write_all(b"}")
    }
}
