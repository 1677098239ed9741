//! Rows checked against numbers published outside the paper: Basilisk's μ(I) test
//! `bagnold_periodic.c`, whose analytic Bagnold surface velocity is printed to six digits.
//! The row does not depend on the paper's parameters (μ(I) has its own), so it reads the
//! same under every `verify` parameter set.

use super::support::{half_unit, relative, rounds_text, rounds_to, row, verdict, Check};
use crate::analytic::mu_i::incline::Incline;
use crate::error::Result;
use crate::model::mu_i::MuIParams;
use crate::numeric::quad::TanhSinh;
use crate::numeric::roots::Brent;

/// Basilisk `src/test/bagnold_periodic.c` (P.-Y. Lagrée): μs = 0.38, Δμ = 0.26, I0 = 0.3,
/// slope α = 0.43 rad, grain size d/h = 0.04, bulk fraction 1.
const BASILISK_MU_S: f64 = 0.38;
const BASILISK_DELTA_MU: f64 = 0.26;
const BASILISK_I0: f64 = 0.3;
const BASILISK_SLOPE: f64 = 0.43;
const BASILISK_GRAIN_OVER_DEPTH: f64 = 0.04;
/// The surface velocity the test prints, in units of √(gh).
const BASILISK_SURFACE_VELOCITY: f64 = 2.06631;

/// The μ(I) surface velocity of a rough incline against Basilisk's printed 2.06631 √(gh):
/// our closed form V(0) = (2/3) I_θ (φ cosθ)^{1/2} h^{3/2} (grain units, h = D/0.04 = 25 D,
/// converted by √(D/h)), and a second route that inverts μ(I) = tanθ by Brent and
/// integrates the shear rate I_θ (φ z cosθ)^{1/2} over the depth by tanh-sinh.
pub(super) fn basilisk_bagnold() -> Result<Check> {
    let params = MuIParams::new(BASILISK_MU_S, BASILISK_MU_S + BASILISK_DELTA_MU, BASILISK_I0, 1.0)?;
    let h = 1.0 / BASILISK_GRAIN_OVER_DEPTH;
    let flow = Incline::new(&params, BASILISK_SLOPE, h)?;
    let to_depth_units = (1.0 / h).sqrt();
    let closed = flow.surface_velocity() * to_depth_units;
    // Second route: μ(I) = tanθ by Brent on the friction law itself, V(0) = ∫₀ʰ γ̇ dz.
    let tan = BASILISK_SLOPE.tan();
    let i_theta = Brent::default().find(|i| params.friction(i).unwrap_or(f64::NAN) - tan, 0.0, 1e3)?.value;
    let cos = BASILISK_SLOPE.cos();
    let integral = TanhSinh::default().integrate_fn(|z| i_theta * (params.phi * cos * z).sqrt(), 0.0, h);
    let quadrature = integral.value * to_depth_units;
    let routes = relative(quadrature, closed);
    let printed = BASILISK_SURFACE_VELOCITY;
    let rounds = rounds_to(closed, printed, 5);
    Ok(row(
        "Basilisk bagnold_periodic.c",
        "μ(I) on a rough incline (μs = 0.38, Δμ = 0.26, I0 = 0.3, α = 0.43 rad, d/h = 0.04, bulk \
         fraction 1): analytic surface velocity 2.06631 √(gh)",
        "the μ(I) incline closed form in grain units (h = 25 D), and Brent on μ(I) = tan α with \
         tanh-sinh over the shear rate, both converted by √(D/h)",
        format!(
            "V(0) = {closed:.9} √(gh) (closed form), {quadrature:.9} (quadrature), relative \
             difference {routes:.1e}; {:.6} √(gD) in grain units, which {} to the printed {printed}",
            closed / to_depth_units,
            rounds_text(rounds)
        ),
        verdict((closed - printed).abs().max(routes), half_unit(5), "2.06631", &format!("{closed:.6}")),
        true,
    ))
}
