//! `granshear profile FLOW`: one flow's z ↦ (φ, u, V, τxz, τzz) on a grid.
//!
//! [`Flow`] names the flows, the inputs each reads ([`Flow::inputs`]; any other input given
//! is an [`Error::UnusedInput`]) and how each is computed; [`flow_profile`] computes one.
//! The CLI prints it as CSV or JSON (the formats belong to the binary, so that the library
//! carries no CLI type). Tested by the doctests and by `tests/cli.rs`.

use crate::analytic::plane::PlaneShear;
use crate::error::{check, Error, Range, Result};
use crate::eval::{refuse_unused, Input, Inputs, Options};
use crate::model::{Closure, LinearFrictionClosure, PaperClosure, Params};
use crate::numeric::chute::ChuteSolver;
use crate::numeric::free_surface::FreeSurface;
use crate::numeric::gravity::GravityShear;
use crate::numeric::profile::{uniform_grid, Profile};

/// The flows that have a profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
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

impl Flow {
    /// Every flow with a profile.
    pub const ALL: [Flow; 5] = [Flow::Heap, Flow::Plate, Flow::Plane, Flow::Gravity, Flow::Chute];

    /// Its name on the CLI and in the JSON output.
    ///
    /// ```
    /// assert_eq!(granshear::report::profile::Flow::Gravity.name(), "gravity");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Flow::Heap => "heap",
            Flow::Plate => "plate",
            Flow::Plane => "plane",
            Flow::Gravity => "gravity",
            Flow::Chute => "chute",
        }
    }

    /// The flow of a name.
    ///
    /// ```
    /// use granshear::report::profile::Flow;
    /// assert_eq!(Flow::from_name("chute")?, Flow::Chute);
    /// assert!(Flow::from_name("silo").is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn from_name(name: &str) -> Result<Flow> {
        Flow::ALL.into_iter().find(|f| f.name() == name).ok_or_else(|| Error::Unavailable {
            quantity: format!("profile {name}"),
            reason: format!("no such flow; flows: {}", Flow::ALL.map(Flow::name).join(", ")),
        })
    }

    /// The inputs its profile reads; any other input given is refused.
    ///
    /// ```
    /// use granshear::{eval::Input, report::profile::Flow};
    /// assert_eq!(Flow::Heap.inputs(), &[Input::Theta]);
    /// ```
    pub fn inputs(self) -> &'static [Input] {
        match self {
            Flow::Heap => &[Input::Theta],
            Flow::Plate => &[Input::Theta, Input::H, Input::Vs],
            Flow::Plane => &[Input::Phi0, Input::S, Input::H],
            Flow::Gravity => &[Input::H, Input::Phi0, Input::S],
            Flow::Chute => &[Input::P, Input::PhiW],
        }
    }

    /// How its profile is computed, for the JSON output's `meta.method`.
    ///
    /// ```
    /// assert!(granshear::report::profile::Flow::Heap.method().contains("DOP853"));
    /// ```
    pub fn method(self) -> &'static str {
        match self {
            Flow::Heap | Flow::Plate => "numeric: DOP853 on eq. dens, cumulative quadrature on eq. velo",
            Flow::Plane => "closed form (section Without gravity)",
            Flow::Gravity => {
                "numeric: mass conservation by Brent, moving and static laws, running integral for V"
            }
            Flow::Chute => "numeric: DOP853 on eq. denschute, running integral on eq. velochute",
        }
    }
}

impl std::str::FromStr for Flow {
    type Err = Error;
    fn from_str(name: &str) -> Result<Flow> {
        Flow::from_name(name)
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
    refuse_unused(format!("profile {}", flow.name()), inputs, flow.inputs())?;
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
        inputs.get(input).ok_or_else(|| Error::MissingInput {
            quantity: format!("profile {}", flow.name()),
            name: input.name(),
        })
    };
    let grid = |end: f64| uniform_grid(0.0, end, points);
    match flow {
        Flow::Heap => {
            let surface = FreeSurface::new(closure, need(Input::Theta)?)?;
            // The grid's extent depth·L(θ) must be a finite double (beyond, z = NaN).
            let reachable = Range::open(0.0, f64::MAX / surface.depth_scale());
            check(
                "depth",
                depth,
                reachable,
                "(in units of L(theta): depth L(theta) must stay below 1.8e308)",
            )?;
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
            // V(0) = (dV/dz) h must be a finite double.
            let thickest = if shear.shear_rate() > 0.0 { f64::MAX / shear.shear_rate() } else { f64::MAX };
            let h = check(
                "h",
                need(Input::H)?,
                Range::open(0.0, thickest),
                "(V(0) = h dV/dz must stay below 1.8e308)",
            )?;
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
