//! μ(I) on a heap: the answer is that there is no localized stationary flow.
//!
//! On a heap (an infinitely deep pile at angle θ, z the depth below the free surface) the
//! weight gives τxz = φ sinθ z and τzz = φ cosθ z, so τxz/τzz = tanθ at every depth, and
//! the local law μ(I) = tanθ fixes the same I = I_θ everywhere. The shear rate
//! γ̇ = I_θ (φ cosθ z)^{1/2} then grows as √z without bound, and V(0) − V(z) ∝ z^{3/2}
//! diverges: the whole pile flows, and no velocity decays to rest at depth. Only for
//! tanθ ≤ μs is the heap at rest. This is exactly what the paper's model adds: its
//! compaction rises with depth until F/K stops the shear, so its heap flows in a layer of
//! finite thickness L(θ) (eq. ltetha).

use crate::error::{check, Error, Range, Result};
use crate::model::mu_i::MuIParams;

/// The surface velocity of a steady heap flow relative to the deep pile: 0 for a heap at
/// rest (tanθ ≤ μs); for tanθ > μs an [`Error::NoStationaryState`] whose reason says why
/// μ(I) has none (said once: the variant's message already says "no stationary state").
/// θ must lie in [0, π/2).
///
/// ```
/// use granshear::{analytic::mu_i::heap, model::mu_i::MuIParams};
/// let p = MuIParams::default();
/// assert_eq!(heap::surface_velocity(&p, 15f64.to_radians())?, 0.0);
/// let e = heap::surface_velocity(&p, 25f64.to_radians()).unwrap_err().to_string();
/// assert!(e.starts_with("mu(I) has no stationary state on a heap: "), "{e}");
/// assert_eq!(e.matches("stationary").count(), 1, "{e}");
/// assert!(e.len() <= 200, "{e}");
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn surface_velocity(params: &MuIParams, theta: f64) -> Result<f64> {
    params.validate()?;
    let range = Range::closed_open(0.0, std::f64::consts::FRAC_PI_2).as_angle();
    check("theta", theta, range, "")?;
    let tan = theta.tan();
    if tan <= params.mu_s {
        return Ok(0.0);
    }
    let reason = if tan < params.mu_2 {
        format!(
            "tan(theta) = {tan} fixes the same I at every depth, so the shear rate grows as sqrt(z) and V \
             diverges with depth"
        )
    } else {
        format!("tan(theta) = {tan} >= mu_2 = {}: the whole pile accelerates", params.mu_2)
    };
    Err(Error::NoStationaryState { rheology: "mu(I)", flow: "heap", reason })
}
