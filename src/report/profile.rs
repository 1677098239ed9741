//! `granshear profile FLOW`: one flow's z ↦ (φ, u, V, τxz, τzz) on a grid, as CSV or JSON.

use crate::analytic::plane::PlaneShear;
use crate::error::{check, Error, Range, Result};
use crate::eval::{Input, Inputs, Options};
use crate::model::{Closure, LinearFrictionClosure, PaperClosure, Params};
use crate::numeric::chute::ChuteSolver;
use crate::numeric::free_surface::FreeSurface;
use crate::numeric::gravity::GravityShear;
use crate::numeric::profile::{uniform_grid, Profile};

/// The flows that have a profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Flow {
    /// Heap: z = depth below the free surface, down to `depth`·L(θ). Needs θ.
    Heap,
    /// Rough plate: the core layer 0 ≤ z ≤ h above the slip velocity Vs. Needs θ, h, Vs.
    Plate,
    /// Plane shear without gravity: uniform φ0, V from γ̇h at the upper plate to 0. Needs φ0, S, h.
    Plane,
    /// Plane shear with gravity: z from the upper plate to h. Needs h, φ0, S.
    Gravity,
    /// Vertical chute: z from the mid-plane to the wall; V is (V − Vw)/(Vplug − Vw). Needs P, φw.
    Chute,
}

/// How to print a profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ProfileFormat {
    /// Comma-separated, one header row.
    Csv,
    /// One JSON object of columns.
    Json,
}

impl ProfileFormat {
    /// The profile in this format.
    ///
    /// ```
    /// use granshear::{Params, eval::{Inputs, Options}, report::profile::{flow_profile, Flow, ProfileFormat}};
    /// let inputs = Inputs { theta: Some(0.45), ..Inputs::default() };
    /// let profile = flow_profile(Flow::Heap, &Params::default(), &Options::default(), &inputs, 5, 3.0)?;
    /// assert!(ProfileFormat::Json.render(&profile).starts_with("{\"z\":[0.0,"));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn render(self, profile: &Profile) -> String {
        match self {
            ProfileFormat::Csv => profile.to_csv(),
            ProfileFormat::Json => serde_json::to_string(profile).unwrap_or_default(),
        }
    }
}

/// The profile of `flow` at `points` grid points, for the paper's closure or, with
/// `options.mu_loose`, the linear-friction closure. `depth` is the heap's extent in units
/// of its depth scale L(θ).
///
/// ```
/// use granshear::{Params, eval::{Inputs, Options}, report::profile::{flow_profile, Flow}};
/// let inputs = Inputs { h: Some(60.0), phi0: Some(0.55), s: Some(0.9), ..Inputs::default() };
/// let profile = flow_profile(Flow::Gravity, &Params::default(), &Options::default(), &inputs, 61, 0.0)?;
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
    check("points", points as f64, Range::closed(2.0, 1e7), "")?;
    if flow == Flow::Plane && options.mu_loose.is_some() {
        return Err(Error::Unavailable {
            quantity: "profile plane".to_string(),
            reason: "plane shear without gravity uses the paper's closure's closed forms".to_string(),
        });
    }
    match options.mu_loose {
        None => profile_for(flow, &PaperClosure::new(*params)?, params, inputs, points, depth),
        Some(mu_loose) => {
            let closure = LinearFrictionClosure::new(*params, mu_loose, params.mu)?;
            profile_for(flow, &closure, params, inputs, points, depth)
        }
    }
}

fn profile_for<C: Closure>(
    flow: Flow,
    closure: &C,
    params: &Params,
    inputs: &Inputs,
    points: usize,
    depth: f64,
) -> Result<Profile> {
    let need = |input: Input| {
        inputs
            .get(input)
            .ok_or_else(|| Error::MissingInput { quantity: format!("profile {flow:?}"), name: input.name() })
    };
    let grid = |end: f64| uniform_grid(0.0, end, points);
    match flow {
        Flow::Heap => {
            let surface = FreeSurface::new(closure, need(Input::Theta)?)?;
            check("depth", depth, Range::positive_from(0.0), "(in units of L(theta))")?;
            surface.profile(&grid(depth * surface.depth_scale()))
        }
        Flow::Plate => {
            let surface = FreeSurface::new(closure, need(Input::Theta)?)?;
            let h = check("h", need(Input::H)?, Range::positive_from(0.0), "")?;
            surface.plate_profile(&grid(h), need(Input::Vs)?)
        }
        Flow::Gravity => {
            GravityShear::new(closure, need(Input::H)?, need(Input::Phi0)?, need(Input::S)?)?.profile(points)
        }
        Flow::Chute => ChuteSolver::new(closure, need(Input::P)?)?.profile(need(Input::PhiW)?, points),
        Flow::Plane => {
            let shear = PlaneShear::new(params, need(Input::Phi0)?, need(Input::S)?)?;
            let h = check("h", need(Input::H)?, Range::positive_from(0.0), "")?;
            let z = grid(h);
            let phi0 = need(Input::Phi0)?;
            Ok(Profile {
                velocity: z.iter().map(|&x| shear.shear_rate() * (h - x)).collect(),
                phi: vec![phi0; points],
                gap: vec![params.phi_max - phi0; points],
                tau_xz: vec![need(Input::S)?; points],
                tau_zz: vec![shear.pressure(); points],
                z,
                velocity_error: 0.0,
                evaluations: 0,
                warnings: if shear.is_static() {
                    vec!["S <= mu P0: the layer is at rest".to_string()]
                } else {
                    vec![]
                },
            })
        }
    }
}
