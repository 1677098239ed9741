//! The μ(I) rheology (Jop, Forterre & Pouliquen 2006) on the paper's flows, registered as
//! four flows — `mui-plate` (rough incline), `mui-plane`, `mui-chute`, `mui-heap` — whose
//! quantities and profiles are the closed forms of [`crate::analytic::mu_i`]. They read the
//! μ(I) parameters ([`Request::mu_i`]) and no closure, and have no general path: a closure
//! or `--method numeric` is refused before they are asked. One rheology, one file. Tested
//! by `tests/mu_i.rs` (the closed forms against mpmath) and through `granshear::eval` and
//! `granshear::profile`.

use super::quantity::{Evaluation, Quantity};
use super::spec::{no_closed_form, FlowSpec, ProfileCompute, ProfileGrid, ProfileSpec, Request, Rheology};
use crate::analytic::mu_i::{chute::Chute, heap, incline::Incline, plane::PlaneShear};
use crate::error::Result;
use crate::model::inputs::Input;
use crate::numeric::profile::Profile;

/// Why a profile of μ(I) takes no closure.
const NO_CLOSURE: &str = "mu(I) takes no closure of the paper's model";

/// μ(I) on a rough incline: the Bagnold profile.
pub static PLATE: FlowSpec = FlowSpec {
    name: "mui-plate",
    rheology: Rheology::MuI,
    quantities: &[Quantity::MuIPlateVelocity, Quantity::MuIPlateSurfaceVelocity, Quantity::MuIPlateFlux],
    closed_form: plate,
    general: None,
    profile: Some(ProfileSpec {
        inputs: &[Input::Theta, Input::H],
        method: "closed form (mu(I) Bagnold profile, Jop et al. 2006)",
        depth: false,
        compute: ProfileCompute::ClosedForm { compute: plate_profile, refusal: NO_CLOSURE },
    }),
};

/// μ(I) in plane shear without gravity.
pub static PLANE: FlowSpec = FlowSpec {
    name: "mui-plane",
    rheology: Rheology::MuI,
    quantities: &[Quantity::MuIPlaneShearRate, Quantity::MuIPlaneFriction],
    closed_form: plane,
    general: None,
    profile: None,
};

/// μ(I) in a vertical chute between walls at ±W.
pub static CHUTE: FlowSpec = FlowSpec {
    name: "mui-chute",
    rheology: Rheology::MuI,
    quantities: &[
        Quantity::MuIChutePlugHalfWidth,
        Quantity::MuIChuteLayerWidth,
        Quantity::MuIChutePlugVelocity,
    ],
    closed_form: chute,
    general: None,
    profile: Some(ProfileSpec {
        inputs: &[Input::P, Input::HalfWidth],
        method: "closed form (mu(I) vertical chute, plane Basilisk bagnoldtube.c)",
        depth: false,
        compute: ProfileCompute::ClosedForm { compute: chute_profile, refusal: NO_CLOSURE },
    }),
};

/// μ(I) on a heap: at rest, or no localized stationary state.
pub static HEAP: FlowSpec = FlowSpec {
    name: "mui-heap",
    rheology: Rheology::MuI,
    quantities: &[Quantity::MuIHeapSurfaceVelocity],
    closed_form: heap_quantity,
    general: None,
    profile: None,
};

fn incline(request: &Request) -> Result<Incline> {
    Incline::new(request.mu_i, request.need(Input::Theta)?, request.need(Input::H)?)
}

fn plate(quantity: Quantity, request: &Request) -> Result<Evaluation> {
    let closed = Evaluation::closed_form;
    Ok(match quantity {
        Quantity::MuIPlateVelocity => closed(
            incline(request)?.velocity(request.need(Input::Z)?)?,
            "closed form: V = (2/3) I_theta sqrt(phi cos theta) (h^3/2 - z^3/2)",
        ),
        Quantity::MuIPlateSurfaceVelocity => closed(
            incline(request)?.surface_velocity(),
            "closed form: V(0) = (2/3) I_theta sqrt(phi cos theta) h^3/2",
        ),
        Quantity::MuIPlateFlux => {
            closed(incline(request)?.flux(), "closed form: Q = (2/5) phi I_theta sqrt(phi cos theta) h^5/2")
        }
        _ => return Err(no_closed_form(quantity)),
    })
}

fn plane(quantity: Quantity, request: &Request) -> Result<Evaluation> {
    let plane = PlaneShear::new(request.mu_i, request.need(Input::S)?, request.need(Input::P)?)?;
    Ok(match quantity {
        Quantity::MuIPlaneShearRate => Evaluation::closed_form(
            plane.shear_rate(),
            "closed form: I = I0 (S - mu_s P)/(mu_2 P - S), rate = I sqrt(P)",
        ),
        Quantity::MuIPlaneFriction => Evaluation::closed_form(plane.friction(), "closed form: mu(I) = S/P"),
        _ => return Err(no_closed_form(quantity)),
    })
}

fn chute(quantity: Quantity, request: &Request) -> Result<Evaluation> {
    let chute = Chute::new(request.mu_i, request.need(Input::P)?, request.need(Input::HalfWidth)?)?;
    let closed = Evaluation::closed_form;
    Ok(match quantity {
        Quantity::MuIChutePlugHalfWidth => closed(chute.plug_half_width(), "closed form: x* = mu_s P/phi"),
        Quantity::MuIChuteLayerWidth => {
            closed(chute.shear_layer_width(), "closed form: W - x*, x* = mu_s P/phi")
        }
        Quantity::MuIChutePlugVelocity => {
            closed(chute.plug_velocity(), "closed form: V_plug - V_w = I0 sqrt(P) L J(0, s_w)")
        }
        _ => return Err(no_closed_form(quantity)),
    })
}

fn heap_quantity(quantity: Quantity, request: &Request) -> Result<Evaluation> {
    if quantity != Quantity::MuIHeapSurfaceVelocity {
        return Err(no_closed_form(quantity));
    }
    Ok(Evaluation::closed_form(
        heap::surface_velocity(request.mu_i, request.need(Input::Theta)?)?,
        "closed form: at rest for tan(theta) <= mu_s",
    ))
}

/// The Bagnold profile: z = depth below the free surface to h, uniform φ.
fn plate_profile(request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let (mu_i, theta) = (request.mu_i, request.need(Input::Theta)?);
    let profile = incline(request)?.profile(grid.points)?;
    // The weight of the layer above: τxz = φ z sinθ, τzz = φ z cosθ.
    let stress = |f: f64| profile.z.iter().map(|&z| mu_i.phi * z * f).collect();
    let (tau_xz, tau_zz) = (stress(theta.sin()), stress(theta.cos()));
    Ok(uniform_compaction(mu_i.phi, profile.z, profile.velocity, tau_xz, tau_zz))
}

/// The chute from the mid-plane to the wall; V is (V − Vw)/(Vplug − Vw).
fn chute_profile(request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let (mu_i, pressure) = (request.mu_i, request.need(Input::P)?);
    let chute = Chute::new(mu_i, pressure, request.need(Input::HalfWidth)?)?;
    let profile = chute.profile(grid.points)?;
    let plug = chute.plug_velocity();
    // A chute at rest (μs P/φ ≥ W) has V − Vw = 0 everywhere; its relative velocity is
    // taken as 0, not 0/0.
    let velocity = profile.velocity.iter().map(|&v| if plug > 0.0 { v / plug } else { 0.0 }).collect();
    // The walls carry the weight: τxz = φ x from the mid-plane; the normal stress is P.
    let tau_xz = profile.z.iter().map(|&x| mu_i.phi * x).collect();
    Ok(uniform_compaction(mu_i.phi, profile.z, velocity, tau_xz, vec![pressure; grid.points]))
}

/// A μ(I) profile: incompressible at φ, so no gap column (see `Flow::columns`).
fn uniform_compaction(
    phi: f64,
    z: Vec<f64>,
    velocity: Vec<f64>,
    tau_xz: Vec<f64>,
    tau_zz: Vec<f64>,
) -> Profile {
    Profile {
        phi: vec![phi; z.len()],
        gap: Vec::new(),
        z,
        velocity,
        tau_xz,
        tau_zz,
        velocity_error: 0.0,
        evaluations: 0,
        warnings: Vec::new(),
    }
}
