//! The nonlocal granular fluidity (Kamrin & Koval 2012) registered as three flows:
//! `ngf-plate` (rough incline), `ngf-gravity` (plane shear with gravity) and `ngf-chute`
//! (vertical chute). A thin registration over [`crate::analytic::ngf::incline`] (the steady
//! incline's closed form), [`crate::numeric::flows::ngf`] (the dynamic form's incline, and
//! h_stop) and [`crate::numeric::flows::ngf_confined`] (the flows between walls). It reads
//! the NGF parameters ([`Request::ngf`]: μ(I)'s μs, μ2, I0, φ and A, `ngf_form`, and
//! `ngf_wall` for the flows between walls, [`WALLED`]) and no closure; `--method numeric`
//! is refused as for μ(I), and the general solver of the steady incline is in the library
//! (`numeric::flows::ngf::steady_incline`), held to the closed form by `tests/ngf.rs`. The
//! dynamic form is the incline's only (docs/MODEL.md): between walls, where g_loc = 0 below
//! the yield point, its g²/g_loc has no meaning, and it is refused. Tested by `tests/ngf.rs`
//! against `tools/reference/ngf.py` and `ngf_confined.py` (mpmath) and through
//! `granshear::eval` and `granshear::profile`.

use super::quantity::Evaluation;
use super::request::{Request, Rheology};
use super::spec::{flow, ProfileCompute, ProfileGrid, ProfileSpec};
use crate::analytic::ngf::incline::Incline;
use crate::error::{check, Error, Range, Result};
use crate::model::inputs::Input;
use crate::model::ngf::NgfForm;
use crate::numeric::flows::ngf::{dynamic_incline, dynamic_incline_profile, h_stop, InclineSolution};
use crate::numeric::flows::ngf_confined::{Confined, Solved};
use crate::numeric::flows::profile::Profile;

/// Why a profile of the nonlocal fluidity takes no closure.
const NO_CLOSURE: &str = "NGF takes no closure of the paper's model";

flow! {
    /// NGF on a rough incline.
    pub static PLATE = "ngf-plate", Rheology::Ngf, profile: Some(ProfileSpec {
        inputs: &[Input::Theta, Input::H],
        method: "NGF incline: steady form in closed form (erfcx/Dawson), dynamic form by finite volumes",
        depth: false,
        compute: ProfileCompute::ClosedForm { compute: plate_profile, refusal: NO_CLOSURE },
    });
    NgfPlateVelocity = "ngf-plate-velocity", [Theta, H, Z], Velocity,
        "NGF V(z) on a rough incline (Kamrin & Koval 2012; steady: erfcx/Dawson closed form, dynamic: BVP)",
        closed: plate_velocity;
    NgfPlateSurfaceVelocity = "ngf-plate-surface-velocity", [Theta, H], Velocity,
        "NGF V(0) on a rough incline; → μ(I)'s Bagnold V(0)·(1 − (3/2)ξ/h) as h/ξ → ∞",
        closed: plate_surface_velocity;
    NgfPlateFlux = "ngf-plate-flux", [Theta, H], Flux,
        "NGF Q = ∫ φ V dz on a rough incline (Kamrin & Koval 2012)",
        closed: plate_flux;
    NgfHStop = "ngf-h-stop", [Theta], Length,
        "NGF h_stop = (π/2) ξ(tanθ), onset of the dynamic form on a rough incline (Henann & Kamrin 2013, our ξ)",
        closed: plate_h_stop;
}

flow! {
    /// NGF in plane shear with gravity: the paper's geometry under the upper plate's pressure P.
    pub static GRAVITY = "ngf-gravity", Rheology::Ngf, profile: Some(ProfileSpec {
        inputs: &[Input::H, Input::S, Input::P],
        method: CONFINED,
        depth: false,
        compute: ProfileCompute::ClosedForm { compute: gravity_profile, refusal: NO_CLOSURE },
    });
    NgfGravityVelocityDrop = "ngf-gravity-velocity-drop", [H, S, P], Velocity,
        "NGF V(0) − V(h), plane shear with gravity under the upper plate's pressure P (Kamrin & Koval 2012; creeps below z_y)",
        closed: gravity_velocity_drop;
    NgfGravityYieldDepth = "ngf-gravity-yield-depth", [H, S, P], Length,
        "NGF z_y = (S/μs − P)/φ where μ = S/(P + φz) = μs (null if μ > μs throughout)",
        closed: gravity_yield_depth;
    NgfGravityCreepLength = "ngf-gravity-creep-length", [H, S, P, Z], Length,
        "NGF −γ̇/γ̇′ at a depth z below z_y: the creep tail's local decay length (→ ξ(μ) deep down)",
        closed: gravity_creep_length;
}

flow! {
    /// NGF in a vertical chute between walls at ±W.
    pub static CHUTE = "ngf-chute", Rheology::Ngf, profile: Some(ProfileSpec {
        inputs: &[Input::P, Input::HalfWidth],
        method: CONFINED,
        depth: false,
        compute: ProfileCompute::ClosedForm { compute: chute_profile, refusal: NO_CLOSURE },
    });
    NgfChutePlugVelocity = "ngf-chute-plug-velocity", [P, HalfWidth], Velocity,
        "NGF V_plug − Vw, vertical chute between walls at ±W (Kamrin & Koval 2012)",
        closed: chute_plug_velocity;
    NgfChuteLayerWidth = "ngf-chute-layer-width", [P, HalfWidth], Length,
        "NGF wall-layer width: from the wall to where V − Vw is 99 % of V_plug − Vw",
        closed: chute_layer_width;
}

/// The flows that read `ngf_wall` (the incline's rough base is always g = 0).
pub const WALLED: &[&str] = &["ngf-gravity", "ngf-chute"];

/// The method text of the flows between walls.
const CONFINED: &str =
    "steady NGF between walls: finite volumes split at the yield point, Newton, Richardson over nested meshes";

/// The fraction of Vplug − Vw that bounds the chute's wall layer.
const LAYER_FRACTION: f64 = 0.99;

/// The flows between walls solve the steady form only.
fn steady_only(request: &Request) -> Result<()> {
    if request.ngf.ngf_form == NgfForm::Dynamic {
        return Err(Error::InvalidInput {
            name: "ngf_form",
            reason: "the dynamic form is the incline's only (mu > mu_s throughout there); between walls g_loc = 0 \
                     below the yield point, where its g^2/g_loc has no meaning: use ngf_form = steady"
                .to_string(),
        });
    }
    Ok(())
}

fn confined_gravity(request: &Request) -> Result<Confined> {
    steady_only(request)?;
    Confined::gravity(request.ngf, request.need(Input::H)?, request.need(Input::S)?, request.need(Input::P)?)
}

fn confined_chute(request: &Request) -> Result<Confined> {
    steady_only(request)?;
    Confined::chute(request.ngf, request.need(Input::P)?, request.need(Input::HalfWidth)?)
}

/// A general-path value, warning when the flow is at rest.
fn confined(solved: Solved, flow: &Confined, rest: &str) -> Evaluation {
    let mut evaluation = Evaluation::solved(solved.value, solved.error_estimate, CONFINED);
    if flow.at_rest() {
        evaluation.warnings.push(rest.to_string());
    }
    if !solved.reached {
        evaluation.warnings.push(format!(
            "rounding held the mesh extrapolation short of 1e-11 relative: the error estimate is {:e}",
            solved.error_estimate
        ));
    }
    evaluation
}

/// The yield depth z_y = (S/μs − P)/φ where μ = μs: 0 at rest, absent when the whole layer
/// is sheared.
fn yield_depth(flow: &Confined, request: &Request) -> Result<Evaluation> {
    let method = "closed form: z_y = (S/mu_s - P)/phi, where S/(P + phi z) = mu_s";
    if flow.at_rest() {
        let mut e = Evaluation::closed_form(0.0, method);
        e.warnings.push(GRAVITY_REST.to_string());
        return Ok(e);
    }
    Ok(match flow.yield_point() {
        Some(depth) => Evaluation::closed_form(depth, method),
        None => Evaluation {
            value: None,
            method,
            error_estimate: None,
            warnings: vec![format!(
                "sheared throughout: mu > mu_s down to the lower plate at h = {}, no yield depth in the layer",
                request.need(Input::H)?
            )],
        },
    })
}

const GRAVITY_REST: &str = "at rest: S/P <= mu_s, mu < mu_s throughout, so g = 0 and nothing creeps";
const CHUTE_REST: &str = "at rest: phi W/P <= mu_s, the walls hold the whole chute, so g = 0";

fn gravity_velocity_drop(request: &Request) -> Result<Evaluation> {
    let flow = confined_gravity(request)?;
    Ok(confined(flow.velocity_drop()?, &flow, GRAVITY_REST))
}

fn gravity_yield_depth(request: &Request) -> Result<Evaluation> {
    yield_depth(&confined_gravity(request)?, request)
}

fn gravity_creep_length(request: &Request) -> Result<Evaluation> {
    let flow = confined_gravity(request)?;
    // z before the flow's state: a missing or non-finite z is named first.
    let below = check("z", request.need(Input::Z)?, Range::at_least(0.0), "below the yield depth")?;
    let h = flow.length();
    let top = match (flow.at_rest(), flow.yield_point()) {
        (true, _) => return Err(Error::NoSolution(GRAVITY_REST.to_string())),
        (false, Some(y)) => y,
        (false, None) => {
            return Err(Error::InvalidInput {
                name: "s",
                reason: format!(
                    "sheared throughout: mu > mu_s down to the lower plate at h = {h}, so no creeping zone \
                     (lower S or raise P or h)"
                ),
            })
        }
    };
    let z = check("z", below, Range::closed(0.0, h - top), "[0, h - z_y], below the yield depth")?;
    Ok(confined(flow.decay_length(top + z)?, &flow, GRAVITY_REST))
}

fn chute_plug_velocity(request: &Request) -> Result<Evaluation> {
    let flow = confined_chute(request)?;
    Ok(confined(flow.velocity_drop()?, &flow, CHUTE_REST))
}

fn chute_layer_width(request: &Request) -> Result<Evaluation> {
    let flow = confined_chute(request)?;
    Ok(confined(flow.layer_width(LAYER_FRACTION)?, &flow, CHUTE_REST))
}

/// The gravity shear from the upper plate (z = 0) to the lower (z = h); V is V(z) − V(h).
fn gravity_profile(request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let flow = confined_gravity(request)?;
    let z = crate::analytic::mu_i::grid(flow.length(), grid.points)?;
    let (velocity, error) = flow.velocities(&z)?;
    let (s, p, phi) = (request.need(Input::S)?, request.need(Input::P)?, request.ngf.phi);
    let tau_zz = z.iter().map(|&z| p + phi * z).collect();
    let warnings = if flow.at_rest() { vec![GRAVITY_REST.to_string()] } else { Vec::new() };
    Ok(Profile {
        phi: vec![phi; z.len()],
        gap: Vec::new(),
        tau_xz: vec![s; z.len()],
        tau_zz,
        z,
        velocity,
        velocity_error: error,
        evaluations: 0,
        warnings,
    })
}

/// The chute from the mid-plane to the wall; V is (V − Vw)/(Vplug − Vw), as μ(I)'s.
fn chute_profile(request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let flow = confined_chute(request)?;
    let x = crate::analytic::mu_i::grid(flow.length(), grid.points)?;
    let (velocity, error) = flow.velocities(&x)?;
    let plug = velocity.first().copied().unwrap_or(0.0);
    // At rest V − Vw = 0 everywhere: the relative velocity is taken as 0, not 0/0.
    let (velocity, error) = if plug > 0.0 {
        (velocity.iter().map(|v| v / plug).collect(), error / plug)
    } else {
        (vec![0.0; x.len()], 0.0)
    };
    let (p, phi) = (request.need(Input::P)?, request.ngf.phi);
    let warnings = if flow.at_rest() { vec![CHUTE_REST.to_string()] } else { Vec::new() };
    Ok(Profile {
        phi: vec![phi; x.len()],
        gap: Vec::new(),
        tau_xz: x.iter().map(|&x| phi * x).collect(),
        tau_zz: vec![p; x.len()],
        z: x,
        velocity,
        velocity_error: error,
        evaluations: 0,
        warnings,
    })
}

fn incline(request: &Request) -> Result<Incline> {
    Incline::new(request.ngf, request.need(Input::Theta)?, request.need(Input::H)?)
}

/// The method text of the dynamic form's values.
const DYNAMIC: &str = "dynamic NGF form: finite volumes on nested clustered meshes, Newton, Richardson";

/// A dynamic-form value with its estimate, and the warning of a layer at rest.
fn dynamic(solution: &InclineSolution, value: f64, estimate: f64, flow: &Incline) -> Evaluation {
    let mut evaluation = Evaluation::solved(value, estimate, DYNAMIC);
    if solution.at_rest {
        evaluation.warnings.push(format!(
            "at rest: h = {} is at or below h_stop = {} of the dynamic form, so V = 0 exactly",
            flow.h(),
            h_stop(flow)
        ));
    }
    evaluation
}

fn plate_h_stop(request: &Request) -> Result<Evaluation> {
    // h_stop needs θ only: the layer's thickness is what it bounds.
    let flow = Incline::new(request.ngf, request.need(Input::Theta)?, 1.0)?;
    Ok(Evaluation::closed_form(
        h_stop(&flow),
        "closed form: h_stop = (pi/2) xi(tan theta) (dynamic form's onset)",
    ))
}

fn plate_surface_velocity(request: &Request) -> Result<Evaluation> {
    let flow = incline(request)?;
    if request.ngf.ngf_form == NgfForm::Steady {
        return Ok(Evaluation::closed_form(
            flow.surface_velocity(),
            "closed form (steady NGF): V(0) = I_theta sqrt(phi cos theta) xi^3/2 B0(h/xi)",
        ));
    }
    let s = dynamic_incline(&flow, None)?;
    Ok(dynamic(&s, s.surface_velocity, s.error_estimates[0], &flow))
}

fn plate_flux(request: &Request) -> Result<Evaluation> {
    let flow = incline(request)?;
    if request.ngf.ngf_form == NgfForm::Steady {
        return Ok(Evaluation::closed_form(
            flow.flux(),
            "closed form (steady NGF): Q = phi I_theta sqrt(phi cos theta) xi^5/2 BQ(h/xi)",
        ));
    }
    let s = dynamic_incline(&flow, None)?;
    Ok(dynamic(&s, s.flux, s.error_estimates[1], &flow))
}

fn plate_velocity(request: &Request) -> Result<Evaluation> {
    let flow = incline(request)?;
    if request.ngf.ngf_form == NgfForm::Steady {
        return Ok(Evaluation::closed_form(
            flow.velocity(request.need(Input::Z)?)?,
            "closed form (steady NGF): V(z) by variation of parameters (erfcx, Dawson)",
        ));
    }
    let z = check("z", request.need(Input::Z)?, Range::closed(0.0, flow.h()), "(0 <= z <= h)")?;
    let s = dynamic_incline(&flow, Some(z))?;
    Ok(dynamic(&s, s.velocity.unwrap_or(0.0), s.error_estimates.last().copied().unwrap_or(0.0), &flow))
}

/// The incline's profile: z = depth below the free surface to h, uniform φ.
fn plate_profile(request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let (ngf, theta) = (request.ngf, request.need(Input::Theta)?);
    let flow = incline(request)?;
    let (z, velocity, velocity_error, warnings) = match ngf.ngf_form {
        NgfForm::Steady => {
            let p = flow.profile(grid.points)?;
            (p.z, p.velocity, 0.0, Vec::new())
        }
        NgfForm::Dynamic => {
            let p = crate::analytic::mu_i::grid(flow.h(), grid.points)?;
            // One solve per mesh for the whole grid, not one per depth.
            let (velocity, error, at_rest) = dynamic_incline_profile(&flow, &p)?;
            let warnings = if at_rest {
                vec![format!("at rest: h = {} ≤ h_stop = {}", flow.h(), h_stop(&flow))]
            } else {
                Vec::new()
            };
            (p, velocity, error, warnings)
        }
    };
    let stress = |f: f64| z.iter().map(|&z| ngf.phi * z * f).collect();
    let (tau_xz, tau_zz) = (stress(theta.sin()), stress(theta.cos()));
    Ok(Profile {
        phi: vec![ngf.phi; z.len()],
        gap: Vec::new(),
        z,
        velocity,
        tau_xz,
        tau_zz,
        velocity_error,
        evaluations: 0,
        warnings,
    })
}
