//! `granshear profile FLOW`: one flow's z ↦ (φ, u, V, τxz, τzz) on a grid.
//!
//! [`Flow`] is a flow of the registry [`crate::flows::ALL`] that has a profile: its name,
//! the inputs it reads ([`Flow::inputs`]; any other input given is an
//! [`Error::UnusedInput`]) and how it is computed come from its
//! [`ProfileSpec`]; [`flow_profile`] computes one. The CLI prints it as CSV or
//! JSON (the formats belong to the binary, so that the library carries no CLI type). Tested
//! by the doctests and by `tests/cli.rs`.

use crate::error::{check, Error, Range, Result};
use crate::eval::{refuse_unused, Input, Inputs, Options, Rheology};
use crate::flows::{FlowSpec, ProfileCompute, ProfileGrid, ProfileSpec, Request};
use crate::model::{PaperClosure, Params};
use crate::numeric::flows::profile::Profile;

/// A flow that has a profile.
///
/// ```
/// use granshear::report::profile::Flow;
/// let heap = Flow::from_name("heap")?;
/// assert_eq!((heap.name(), heap.has_depth()), ("heap", true));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Clone, Copy)]
pub struct Flow {
    flow: &'static FlowSpec,
    profile: &'static ProfileSpec,
}

impl std::fmt::Debug for Flow {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Flow({})", self.name())
    }
}

impl PartialEq for Flow {
    fn eq(&self, other: &Flow) -> bool {
        self.name() == other.name()
    }
}

impl Eq for Flow {}

impl Flow {
    /// Every flow with a profile, in the registry's order.
    ///
    /// ```
    /// use granshear::report::profile::Flow;
    /// let names: Vec<&str> = Flow::all().map(Flow::name).collect();
    /// assert_eq!(&names[..5], ["heap", "plate", "plane", "gravity", "chute"]);
    /// ```
    pub fn all() -> impl Iterator<Item = Flow> {
        crate::flows::ALL
            .iter()
            .filter_map(|&flow| flow.profile.as_ref().map(|profile| Flow { flow, profile }))
    }

    /// Its name on the CLI and in the JSON output.
    ///
    /// ```
    /// assert_eq!(granshear::report::profile::Flow::from_name("gravity")?.name(), "gravity");
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn name(self) -> &'static str {
        self.flow.name
    }

    /// The model it belongs to.
    ///
    /// ```
    /// use granshear::{eval::Rheology, report::profile::Flow};
    /// assert_eq!(Flow::from_name("mui-chute")?.rheology(), Rheology::MuI);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn rheology(self) -> Rheology {
        self.flow.rheology
    }

    /// The columns its profile fills, in order: μ(I) is incompressible at a uniform φ and
    /// has no gap u = φM − φ.
    ///
    /// ```
    /// use granshear::report::profile::Flow;
    /// assert_eq!(Flow::from_name("heap")?.columns().len(), 6);
    /// assert!(!Flow::from_name("mui-plate")?.columns().contains(&"gap"));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn columns(self) -> &'static [&'static str] {
        match self.rheology() {
            Rheology::MuI | Rheology::Ngf => &["z", "phi", "velocity", "tau_xz", "tau_zz"],
            _ => &["z", "phi", "gap", "velocity", "tau_xz", "tau_zz"],
        }
    }

    /// The flow of a name.
    ///
    /// ```
    /// use granshear::report::profile::Flow;
    /// assert_eq!(Flow::from_name("chute")?.name(), "chute");
    /// assert!(Flow::from_name("silo").is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn from_name(name: &str) -> Result<Flow> {
        Flow::all().find(|f| f.name() == name).ok_or_else(|| Error::Unavailable {
            quantity: format!("profile {name}"),
            reason: format!(
                "no such flow{}; flows: {}",
                crate::format::suggest::did_you_mean(name, Flow::all().map(Flow::name)),
                Flow::all().map(Flow::name).collect::<Vec<_>>().join(", ")
            ),
        })
    }

    /// The inputs its profile reads; any other input given is refused.
    ///
    /// ```
    /// use granshear::{eval::Input, report::profile::Flow};
    /// assert_eq!(Flow::from_name("heap")?.inputs(), &[Input::Theta]);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn inputs(self) -> &'static [Input] {
        self.profile.inputs
    }

    /// Whether its extent is `depth` times its own length scale (the heap's L(θ)); every
    /// other profile spans its flow and takes no depth.
    pub fn has_depth(self) -> bool {
        self.profile.depth
    }

    /// How its profile is computed, for the JSON output's `meta.method`.
    ///
    /// ```
    /// assert!(granshear::report::profile::Flow::from_name("heap")?.method().contains("DOP853"));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn method(self) -> &'static str {
        self.profile.method
    }
}

impl std::str::FromStr for Flow {
    type Err = Error;
    fn from_str(name: &str) -> Result<Flow> {
        Flow::from_name(name)
    }
}

/// The profile of `flow` at `points` grid points, for the closure of `options` (the paper's
/// by default); the `mui-` flows with `options.mu_i` (they take no closure, and leave `gap`
/// empty: see [`Flow::columns`]). `depth` is the heap's extent in units of its depth scale
/// L(θ) (ignored by the flows without [`Flow::has_depth`]).
///
/// ```
/// use granshear::{Params, eval::{Inputs, Options}, report::profile::{flow_profile, Flow}};
/// let inputs = Inputs { h: Some(60.0), phi0: Some(0.55), s: Some(0.9), ..Inputs::default() };
/// let gravity = Flow::from_name("gravity")?;
/// let profile = flow_profile(gravity, &Params::default(), &Options::default(), &inputs, 61, 0.0)?;
/// assert_eq!(profile.velocity[60], 0.0); // the lower part rests
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn flow_profile(
    flow: Flow,
    params: &Params,
    options: &Options,
    inputs: &Inputs,
    points: usize,
    depth: f64,
) -> Result<Profile> {
    params.validate()?;
    let consumer = format!("profile {}", flow.name());
    refuse_unused(&consumer, inputs, flow.inputs())?;
    check("points", points as f64, Range::closed(2.0, 1e7), "")?;
    let spec = options.closure_spec()?;
    let request = Request::new(&consumer, params, &options.mu_i, inputs).with_ngf(&options.ngf);
    let grid = ProfileGrid { points, depth };
    match flow.profile.compute {
        ProfileCompute::ClosedForm { compute, refusal } => {
            if !spec.is_paper() {
                return Err(Error::Unavailable { quantity: consumer, reason: refusal.to_string() });
            }
            compute(&request, grid)
        }
        ProfileCompute::General { paper, any } => match spec.is_paper() {
            true => paper(&PaperClosure::new(*params)?, &request, grid),
            false => any(&spec.build(params)?, &request, grid),
        },
    }
}
