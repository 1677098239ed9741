//! The glass-bead measurements on a rough incline (Pouliquen 1999; Forterre & Pouliquen
//! 2003), registered as the flow `glass-beads`: h_stop(θ) and the flow rule
//! Fr = β h/h_stop, fits of [`crate::analytic::glass_beads`] that read no parameter and no
//! closure. Tested by `tests/scenes.rs` (the laws recomputed from their formulas) and
//! through `granshear::eval`.

use super::quantity::{Evaluation, Quantity};
use super::spec::{no_closed_form, FlowSpec, Request, Rheology};
use crate::analytic::glass_beads::GlassBeads;
use crate::error::Result;
use crate::model::inputs::Input;

/// The glass-bead fits.
pub static FLOW: FlowSpec = FlowSpec {
    name: "glass-beads",
    rheology: Rheology::Data,
    quantities: &[Quantity::DataHStop, Quantity::DataFlowRuleVelocity],
    closed_form,
    general: None,
    profile: None,
};

fn closed_form(quantity: Quantity, request: &Request) -> Result<Evaluation> {
    let beads = GlassBeads::default();
    let theta = request.need(Input::Theta)?;
    Ok(match quantity {
        Quantity::DataHStop => Evaluation::closed_form(
            beads.h_stop(theta)?,
            "fit to glass-bead data (Pouliquen 1999; Forterre & Pouliquen 2003)",
        ),
        Quantity::DataFlowRuleVelocity => Evaluation::closed_form(
            beads.mean_velocity(theta, request.need(Input::H)?)?,
            "flow rule Fr = beta h/h_stop (Pouliquen 1999; Forterre & Pouliquen 2003)",
        ),
        _ => return Err(no_closed_form(quantity)),
    })
}
