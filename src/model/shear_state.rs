//! What plane shear with gravity has in common between its closed form
//! ([`crate::analytic::gravity`]) and its general-closure solver
//! ([`crate::numeric::flows::gravity`]): how the layer responds to the shear stress, and the
//! warning both give when mass conservation loosens the top below φm. Kept in the model
//! so that the two solvers, one layer up, share it without importing each other; tested
//! through both (`tests/analytic_gravity_layer.rs`, `tests/numeric_gravity.rs`).

/// How the layer responds to the shear stress.
///
/// ```
/// use granshear::model::ShearState;
/// assert_eq!(serde_json::to_string(&ShearState::Localized).unwrap(), "\"localized\"");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ShearState {
    /// S ≤ μ P0(0): nothing moves.
    Static,
    /// The whole layer moves.
    Moving,
    /// The layer moves above a depth and rests below it.
    Localized,
}

/// The warning every gravity solver gives when mass conservation puts φ(0) below φm,
/// outside the dense range where the model holds.
pub(crate) fn loose_top_warning(phi_top: f64, phi_m: f64) -> Option<String> {
    (phi_top < phi_m).then(|| {
        format!("phi(0) = {phi_top} is below phi_m = {phi_m}: mass conservation leaves the dense range where the model holds")
    })
}
