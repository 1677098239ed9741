//! The nonlocal granular fluidity (Kamrin & Koval 2012) registered as the flow `ngf-plate`
//! (rough incline): a thin registration over [`crate::analytic::ngf::incline`] (the steady
//! form's closed form) and [`crate::numeric::flows::ngf`] (the dynamic form's boundary-value
//! problem, and h_stop). It reads the NGF parameters ([`Request::ngf`]: μ(I)'s μs, μ2, I0, φ
//! and A, `ngf_form`) and no closure; `--method numeric` is refused as for μ(I), and the
//! general solver of the steady form is in the library (`numeric::flows::ngf::steady_incline`),
//! held to the closed form by `tests/ngf.rs`. Tested by `tests/ngf.rs` against
//! `tools/reference/ngf.py` (mpmath) and through `granshear::eval` and `granshear::profile`.

use super::quantity::{Evaluation, Quantity};
use super::spec::{no_closed_form, FlowSpec, ProfileCompute, ProfileGrid, ProfileSpec, Request, Rheology};
use crate::analytic::ngf::incline::Incline;
use crate::error::Result;
use crate::model::inputs::Input;
use crate::model::ngf::NgfForm;
use crate::numeric::flows::ngf::{dynamic_incline, h_stop, InclineSolution};
use crate::numeric::profile::Profile;

/// NGF on a rough incline.
pub static PLATE: FlowSpec = FlowSpec {
    name: "ngf-plate",
    rheology: Rheology::Ngf,
    quantities: &[
        Quantity::NgfPlateVelocity,
        Quantity::NgfPlateSurfaceVelocity,
        Quantity::NgfPlateFlux,
        Quantity::NgfHStop,
    ],
    closed_form: plate,
    general: None,
    profile: Some(ProfileSpec {
        inputs: &[Input::Theta, Input::H],
        method: "NGF incline: steady form in closed form (erfcx/Dawson), dynamic form by finite volumes",
        depth: false,
        compute: ProfileCompute::ClosedForm {
            compute: plate_profile,
            refusal: "NGF takes no closure of the paper's model",
        },
    }),
};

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

fn plate(quantity: Quantity, request: &Request) -> Result<Evaluation> {
    let steady = request.ngf.ngf_form == NgfForm::Steady;
    Ok(match quantity {
        Quantity::NgfHStop => {
            // h_stop needs θ only: the layer's thickness is what it bounds.
            let flow = Incline::new(request.ngf, request.need(Input::Theta)?, 1.0)?;
            Evaluation::closed_form(
                h_stop(&flow),
                "closed form: h_stop = (pi/2) xi(tan theta) (dynamic form's onset)",
            )
        }
        Quantity::NgfPlateSurfaceVelocity if steady => Evaluation::closed_form(
            incline(request)?.surface_velocity(),
            "closed form (steady NGF): V(0) = I_theta sqrt(phi cos theta) xi^3/2 B0(h/xi)",
        ),
        Quantity::NgfPlateFlux if steady => Evaluation::closed_form(
            incline(request)?.flux(),
            "closed form (steady NGF): Q = phi I_theta sqrt(phi cos theta) xi^5/2 BQ(h/xi)",
        ),
        Quantity::NgfPlateVelocity if steady => Evaluation::closed_form(
            incline(request)?.velocity(request.need(Input::Z)?)?,
            "closed form (steady NGF): V(z) by variation of parameters (erfcx, Dawson)",
        ),
        Quantity::NgfPlateSurfaceVelocity | Quantity::NgfPlateFlux => {
            let flow = incline(request)?;
            let s = dynamic_incline(&flow, None)?;
            match quantity {
                Quantity::NgfPlateFlux => dynamic(&s, s.flux, s.error_estimates[1], &flow),
                _ => dynamic(&s, s.surface_velocity, s.error_estimates[0], &flow),
            }
        }
        Quantity::NgfPlateVelocity => {
            let flow = incline(request)?;
            let z = crate::error::check(
                "z",
                request.need(Input::Z)?,
                crate::error::Range::closed(0.0, flow.h()),
                "(0 <= z <= h)",
            )?;
            let s = dynamic_incline(&flow, Some(z))?;
            dynamic(&s, s.velocity.unwrap_or(0.0), s.error_estimates.last().copied().unwrap_or(0.0), &flow)
        }
        _ => return Err(no_closed_form(quantity)),
    })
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
            let mut velocity = Vec::with_capacity(p.len());
            let mut error = 0.0f64;
            let mut warnings = Vec::new();
            for &depth in &p {
                let s = dynamic_incline(&flow, Some(depth))?;
                if s.at_rest && warnings.is_empty() {
                    warnings.push(format!("at rest: h = {} ≤ h_stop = {}", flow.h(), h_stop(&flow)));
                }
                velocity.push(s.velocity.unwrap_or(0.0));
                error = error.max(s.error_estimates.last().copied().unwrap_or(0.0));
            }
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
