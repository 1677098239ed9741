//! `granshear profile FLOW`: one flow's z ↦ (φ, u, V, τxz, τzz) on a grid.
//!
//! [`Flow`] names the flows, the inputs each reads ([`Flow::inputs`]; any other input given
//! is an [`Error::UnusedInput`]) and how each is computed; [`flow_profile`] computes one.
//! The CLI prints it as CSV or JSON (the formats belong to the binary, so that the library
//! carries no CLI type). Tested by the doctests and by `tests/cli.rs`.

use crate::analytic::mu_i::{chute::Chute, incline::Incline};
use crate::analytic::plane::PlaneShear;
use crate::error::{check, Error, Range, Result};
use crate::eval::Rheology;
use crate::eval::{refuse_unused, Input, Inputs, Options};
use crate::model::mu_i::MuIParams;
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
    /// μ(I) on a rough incline (Jop et al. 2006): z = depth below the free surface to h,
    /// uniform φ, the Bagnold V(z). Needs θ, h.
    MuIPlate,
    /// μ(I) in a vertical chute between walls at ±W: z from the mid-plane to the wall; V is
    /// (V − Vw)/(Vplug − Vw) as for the paper's chute. Needs P, W.
    MuIChute,
}

impl Flow {
    /// Every flow with a profile.
    pub const ALL: [Flow; 7] =
        [Flow::Heap, Flow::Plate, Flow::Plane, Flow::Gravity, Flow::Chute, Flow::MuIPlate, Flow::MuIChute];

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
            Flow::MuIPlate => "mui-plate",
            Flow::MuIChute => "mui-chute",
        }
    }

    /// The model it belongs to: μ(I) for the `mui-` flows, else the paper's.
    ///
    /// ```
    /// use granshear::{eval::Rheology, report::profile::Flow};
    /// assert_eq!(Flow::MuIChute.rheology(), Rheology::MuI);
    /// ```
    pub fn rheology(self) -> Rheology {
        match self {
            Flow::MuIPlate | Flow::MuIChute => Rheology::MuI,
            _ => Rheology::Paper,
        }
    }

    /// The columns its profile fills, in order: μ(I) is incompressible at a uniform φ and
    /// has no gap u = φM − φ.
    ///
    /// ```
    /// use granshear::report::profile::Flow;
    /// assert_eq!(Flow::Heap.columns().len(), 6);
    /// assert!(!Flow::MuIPlate.columns().contains(&"gap"));
    /// ```
    pub fn columns(self) -> &'static [&'static str] {
        match self.rheology() {
            Rheology::MuI => &["z", "phi", "velocity", "tau_xz", "tau_zz"],
            _ => &["z", "phi", "gap", "velocity", "tau_xz", "tau_zz"],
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
            Flow::MuIPlate => &[Input::Theta, Input::H],
            Flow::MuIChute => &[Input::P, Input::HalfWidth],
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
            Flow::MuIPlate => "closed form (mu(I) Bagnold profile, Jop et al. 2006)",
            Flow::MuIChute => "closed form (mu(I) vertical chute, plane Basilisk bagnoldtube.c)",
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
/// `options.mu_loose`, the linear-friction closure; the `mui-` flows with `options.mu_i`
/// (they take no closure, and leave `gap` empty: see [`Flow::columns`]). `depth` is the
/// heap's extent in units of its depth scale L(θ).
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
    if flow.rheology() == Rheology::MuI {
        if options.mu_loose.is_some() {
            return Err(Error::Unavailable {
                quantity: format!("profile {}", flow.name()),
                reason: "mu(I) takes no closure of the paper's model".to_string(),
            });
        }
        return mu_i_profile(flow, &options.mu_i, inputs, points);
    }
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

/// The value of an input the profile of `flow` reads, or the error naming it.
fn required(flow: Flow, inputs: &Inputs, input: Input) -> Result<f64> {
    inputs.get(input).ok_or_else(|| Error::MissingInput {
        quantity: format!("profile {}", flow.name()),
        name: input.name(),
    })
}

/// The μ(I) profiles, from their closed forms.
fn mu_i_profile(flow: Flow, mu_i: &MuIParams, inputs: &Inputs, points: usize) -> Result<Profile> {
    let need = |input: Input| required(flow, inputs, input);
    let (z, velocity, tau_xz, tau_zz) = if flow == Flow::MuIPlate {
        let theta = need(Input::Theta)?;
        let profile = Incline::new(mu_i, theta, need(Input::H)?)?.profile(points)?;
        // The weight of the layer above: τxz = φ z sinθ, τzz = φ z cosθ.
        let stress = |f: f64| profile.z.iter().map(|&z| mu_i.phi * z * f).collect();
        let (tau_xz, tau_zz) = (stress(theta.sin()), stress(theta.cos()));
        (profile.z, profile.velocity, tau_xz, tau_zz)
    } else {
        let pressure = need(Input::P)?;
        let chute = Chute::new(mu_i, pressure, need(Input::HalfWidth)?)?;
        let profile = chute.profile(points)?;
        let plug = chute.plug_velocity();
        // A chute at rest (μs P/φ ≥ W) has V − Vw = 0 everywhere; its relative velocity is
        // taken as 0, not 0/0.
        let velocity = profile.velocity.iter().map(|&v| if plug > 0.0 { v / plug } else { 0.0 }).collect();
        // The walls carry the weight: τxz = φ x from the mid-plane; the normal stress is P.
        let tau_xz = profile.z.iter().map(|&x| mu_i.phi * x).collect();
        (profile.z, velocity, tau_xz, vec![pressure; points])
    };
    Ok(Profile {
        phi: vec![mu_i.phi; z.len()],
        gap: Vec::new(),
        z,
        velocity,
        tau_xz,
        tau_zz,
        velocity_error: 0.0,
        evaluations: 0,
        warnings: Vec::new(),
    })
}

fn profile_for<C: Closure>(
    flow: Flow,
    closure: &C,
    params: &Params,
    inputs: &Inputs,
    points: usize,
    depth: f64,
) -> Result<Profile> {
    let need = |input: Input| required(flow, inputs, input);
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
        Flow::MuIPlate | Flow::MuIChute => Err(Error::Unavailable {
            quantity: format!("profile {}", flow.name()),
            reason: "mu(I) takes no closure of the paper's model".to_string(),
        }),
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
