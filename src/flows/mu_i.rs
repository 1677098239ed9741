//! The μ(I) rheology (Jop, Forterre & Pouliquen 2006) on the paper's flows, registered as
//! four flows — `mui-plate` (rough incline), `mui-plane`, `mui-chute`, `mui-heap` — whose
//! quantities and profiles are the closed forms of [`crate::analytic::mu_i`]. They read the
//! μ(I) parameters ([`Request::mu_i`]) and no closure, and have no general path: a closure
//! or `--method numeric` is refused before they are asked. One rheology, one file. Tested
//! by `tests/mu_i.rs` (the closed forms against mpmath) and through `granshear::eval` and
//! `granshear::profile`.

use super::quantity::Evaluation;
use super::request::{Request, Rheology};
use super::spec::{flow, ProfileCompute, ProfileGrid, ProfileSpec};
use crate::analytic::mu_i::{chute::Chute, heap, incline::Incline, plane::PlaneShear};
use crate::error::Result;
use crate::model::inputs::Input;
use crate::numeric::flows::profile::Profile;

/// Why a profile of μ(I) takes no closure.
const NO_CLOSURE: &str = "mu(I) takes no closure of the paper's model";

flow! {
    /// μ(I) on a rough incline: the Bagnold profile.
    pub static PLATE = "mui-plate", Rheology::MuI, profile: Some(ProfileSpec {
        inputs: &[Input::Theta, Input::H],
        method: "closed form (mu(I) Bagnold profile, Jop et al. 2006)",
        depth: false,
        compute: ProfileCompute::ClosedForm { compute: plate_profile, refusal: NO_CLOSURE },
    });
    MuIPlateVelocity = "mui-plate-velocity", [Theta, H, Z], Velocity,
        "μ(I) V(z) = ⅔ I_θ √(φ cosθ)(h^{3/2} − z^{3/2}), rough incline (Jop, Forterre & Pouliquen 2006)",
        closed: plate_velocity;
    MuIPlateSurfaceVelocity = "mui-plate-surface-velocity", [Theta, H], Velocity,
        "μ(I) V(0) on a rough incline (Jop et al. 2006; checked against Basilisk bagnold_periodic.c)",
        closed: plate_surface_velocity;
    MuIPlateFlux = "mui-plate-flux", [Theta, H], Flux,
        "μ(I) Q = ⅖ φ I_θ √(φ cosθ) h^{5/2}, rough incline (Jop et al. 2006)",
        closed: plate_flux;
}

flow! {
    /// μ(I) in plane shear without gravity.
    pub static PLANE = "mui-plane", Rheology::MuI, profile: None;
    MuIPlaneShearRate = "mui-plane-shear-rate", [S, P], ShearRate,
        "μ(I) γ̇ = I√P with μ(I) = S/P, plane shear (0 at rest; Jop et al. 2006)",
        closed: plane_shear_rate;
    MuIPlaneFriction = "mui-plane-friction", [S, P], One,
        "μ(I) = S/P of a stationary plane shear, S < μ2 P (Jop et al. 2006)",
        closed: plane_friction;
}

flow! {
    /// μ(I) in a vertical chute between walls at ±W.
    pub static CHUTE = "mui-chute", Rheology::MuI, profile: Some(ProfileSpec {
        inputs: &[Input::P, Input::HalfWidth],
        method: "closed form (mu(I) vertical chute, plane Basilisk bagnoldtube.c)",
        depth: false,
        compute: ProfileCompute::ClosedForm { compute: chute_profile, refusal: NO_CLOSURE },
    });
    MuIChutePlugHalfWidth = "mui-chute-plug-half-width", [P, HalfWidth], Length,
        "μ(I) x* = μs P/φ, plug half-width of a vertical chute (plane Basilisk bagnoldtube.c)",
        closed: chute_plug_half_width;
    MuIChuteLayerWidth = "mui-chute-layer-width", [P, HalfWidth], Length,
        "μ(I) W − x*, sheared-layer width of a vertical chute (plane bagnoldtube.c)",
        closed: chute_layer_width;
    MuIChutePlugVelocity = "mui-chute-plug-velocity", [P, HalfWidth], Velocity,
        "μ(I) V_plug − Vw = I0 √P L J(0, s_w), vertical chute (plane bagnoldtube.c)",
        closed: chute_plug_velocity;
}

flow! {
    /// μ(I) on a heap: at rest, or no localized stationary state.
    pub static HEAP = "mui-heap", Rheology::MuI, profile: None;
    MuIHeapSurfaceVelocity = "mui-heap-surface-velocity", [Theta], Velocity,
        "μ(I) heap: 0 at rest (tanθ ≤ μs), else no localized stationary state (an error)",
        closed: heap_surface_velocity;
}

fn incline(request: &Request) -> Result<Incline> {
    Incline::new(request.mu_i, request.need(Input::Theta)?, request.need(Input::H)?)
}

fn plate_velocity(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        incline(request)?.velocity(request.need(Input::Z)?)?,
        "closed form: V = (2/3) I_theta sqrt(phi cos theta) (h^3/2 - z^3/2)",
    ))
}

fn plate_surface_velocity(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        incline(request)?.surface_velocity(),
        "closed form: V(0) = (2/3) I_theta sqrt(phi cos theta) h^3/2",
    ))
}

fn plate_flux(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        incline(request)?.flux(),
        "closed form: Q = (2/5) phi I_theta sqrt(phi cos theta) h^5/2",
    ))
}

fn plane_shear(request: &Request) -> Result<PlaneShear> {
    PlaneShear::new(request.mu_i, request.need(Input::S)?, request.need(Input::P)?)
}

fn plane_shear_rate(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        plane_shear(request)?.shear_rate(),
        "closed form: I = I0 (S - mu_s P)/(mu_2 P - S), rate = I sqrt(P)",
    ))
}

fn plane_friction(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(plane_shear(request)?.friction(), "closed form: mu(I) = S/P"))
}

fn chute(request: &Request) -> Result<Chute> {
    Chute::new(request.mu_i, request.need(Input::P)?, request.need(Input::HalfWidth)?)
}

fn chute_plug_half_width(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(chute(request)?.plug_half_width(), "closed form: x* = mu_s P/phi"))
}

fn chute_layer_width(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(chute(request)?.shear_layer_width(), "closed form: W - x*, x* = mu_s P/phi"))
}

fn chute_plug_velocity(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        chute(request)?.plug_velocity(),
        "closed form: V_plug - V_w = I0 sqrt(P) L J(0, s_w)",
    ))
}

fn heap_surface_velocity(request: &Request) -> Result<Evaluation> {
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
