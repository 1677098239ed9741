//! The glass-bead measurements on a rough incline (Pouliquen 1999; Forterre & Pouliquen
//! 2003), registered as the flow `glass-beads`: h_stop(θ) and the flow rule
//! Fr = β h/h_stop, fits of [`crate::analytic::glass_beads`] that read no parameter and no
//! closure. Tested by `tests/scenes.rs` (the laws recomputed from their formulas) and
//! through `granshear::eval`.

use super::quantity::Evaluation;
use super::request::{Request, Rheology};
use super::spec::flow;
use crate::analytic::glass_beads::GlassBeads;
use crate::error::Result;
use crate::model::inputs::Input;

flow! {
    /// The glass-bead fits.
    pub static FLOW = "glass-beads", Rheology::Data, profile: None;
    DataHStop = "data-h-stop", [Theta], Length,
        "h_stop(θ) of glass beads, θ1 = 20.9°, θ2 = 32.76°, A = 1.65 (Pouliquen 1999; Forterre & Pouliquen 2003)",
        closed: h_stop;
    DataFlowRuleVelocity = "data-flow-rule-velocity", [Theta, H], Velocity,
        "ū = β (h/h_stop) √(g h cosθ), β = 0.136 (Pouliquen 1999; Forterre & Pouliquen 2003)",
        closed: flow_rule_velocity;
}

fn h_stop(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        GlassBeads::default().h_stop(request.need(Input::Theta)?)?,
        "fit to glass-bead data (Pouliquen 1999; Forterre & Pouliquen 2003)",
    ))
}

fn flow_rule_velocity(request: &Request) -> Result<Evaluation> {
    let (theta, h) = (request.need(Input::Theta)?, request.need(Input::H)?);
    Ok(Evaluation::closed_form(
        GlassBeads::default().mean_velocity(theta, h)?,
        "flow rule Fr = beta h/h_stop (Pouliquen 1999; Forterre & Pouliquen 2003)",
    ))
}
