//! The vertical chute's shear layer near the plug edge (section "Vertical chute flows").
//!
//! In the layer, eq. (velochute) with P − F(φ) = F0 ln(u/u*) (u = φM − φ, u* = φM − φ*)
//! and eq. (denschute), dz = F0 du/(r u φ) with r = μN/μT, give
//!
//! $$ \frac{dV}{du} = \left(\frac{F_0 \ln(u/u^{\ast})}{r\\,\mu_{T0}}\right)^{1/2} \frac{F_0}{r\\,\Delta\\,\phi}. $$
//!
//! For x = u − u* = φ* − φ ≪ u*, ln(u/u*) ≈ x/u* (1 − x/(2u*)) and 1/φ ≈ (1 + x/φ*)/φ*, so
//! V_plug − V grows as x^{3/2}: the exponent of the paper's fit (eq. eq:fit) is the exact
//! plug-edge exponent. The layer's width (eq. eq:phic) vanishes linearly as φw → φ*.

use super::Asymptote;
use crate::analytic::chute::{layer_length, plug_compaction, VerticalChute};
use crate::error::{check, Error, Range, Result};
use crate::model::{Compaction, Params};

/// The plug, with u* > 0 (P small enough that φM − φ* does not underflow).
fn plug(p: &Params, pressure: f64) -> Result<Compaction> {
    let plug = plug_compaction(p, pressure)?;
    if plug.gap > 0.0 {
        return Ok(plug);
    }
    let largest = p.f0 * (p.delta() / f64::MIN_POSITIVE).ln();
    Err(Error::out_of_range("p", pressure, Range::open(0.0, largest), "(phi_max - phi_star underflows)"))
}

/// Vplug − V(u) where the gap is u = φM − φ, for φ → φ* (eqs. velochute, denschute):
///
/// $$ V_{plug} - V \simeq \frac23\left(\frac{F_0}{r\\,\mu_{T0}\\,u^{\ast}}\right)^{1/2}\frac{F_0}{r\\,\Delta\\,\phi^{\ast}}
///    (\phi^{\ast} - \phi)^{3/2}\left(1 + \frac35\left(\frac{u^{\ast}}{\phi^{\ast}} - \frac14\right)\frac{\phi^{\ast} - \phi}{u^{\ast}}\right), $$
///
/// ε = (φ* − φ)/u*, q = 1. Needs u* < u ≤ Δ. With u = u_w it is the velocity jump Vplug − Vw.
///
/// ```
/// use granshear::{Params, analytic::chute, asymptotics::chute_limits};
/// let p = Params::default();
/// let star = chute::plug_compaction(&p, 3.0)?.gap;
/// let (near, nearer) = (chute_limits::velocity_loss_near_plug(&p, 3.0, 1.01 * star)?,
///                       chute_limits::velocity_loss_near_plug(&p, 3.0, 1.0025 * star)?);
/// assert!((near.leading / nearer.leading - 4f64.powf(1.5)).abs() < 1e-9);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn velocity_loss_near_plug(p: &Params, pressure: f64, gap: f64) -> Result<Asymptote> {
    let plug = plug(p, pressure)?;
    let gap =
        check("gap", gap, Range { low_open: true, ..Range::closed(plug.gap, p.delta()) }, "(u_star, delta]")?;
    let x = gap - plug.gap;
    let r = p.dilatancy;
    let scale = (p.f0 / (r * p.mu_t0 * plug.gap)).sqrt() * p.f0 / (r * p.delta() * plug.phi);
    Ok(Asymptote {
        leading: 2.0 / 3.0 * scale * x.powf(1.5),
        correction: 0.6 * (plug.gap / plug.phi - 0.25),
        small: x / plug.gap,
        order: 1.0,
    })
}

/// The shear-layer width zw − z* for φw → φ* (eq. eq:phic and the width after it):
///
/// $$ z_w - z^{\ast} \simeq L^{\ast}\\,\frac{\phi_M\\,(\phi^{\ast} - \phi_w)}{u^{\ast}\\,\phi^{\ast}}
///    \left(1 + \frac12\left(\frac{u^{\ast}}{\phi^{\ast}} - 1\right)\frac{\phi^{\ast} - \phi_w}{u^{\ast}}\right), $$
///
/// ε = (φ* − φw)/u*, q = 1. φm < φw < φ*.
///
/// ```
/// use granshear::{Params, analytic::chute::VerticalChute, asymptotics::chute_limits};
/// let p = Params::default();
/// let star = VerticalChute::new(&p, 3.0, 0.6)?.plug();
/// let phi_w = star.phi - 1e-6;
/// let law = chute_limits::layer_width_near_plug(&p, 3.0, phi_w)?;
/// let exact = VerticalChute::new(&p, 3.0, phi_w)?.layer_width();
/// assert!((exact / law.corrected() - 1.0).abs() < 1e-6);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn layer_width_near_plug(p: &Params, pressure: f64, phi_w: f64) -> Result<Asymptote> {
    let plug = plug(p, pressure)?;
    VerticalChute::new(p, pressure, phi_w)?;
    let x = (p.phi_max - phi_w) - plug.gap;
    Ok(Asymptote {
        leading: layer_length(p)? * p.phi_max * x / (plug.gap * plug.phi),
        correction: 0.5 * (plug.gap / plug.phi - 1.0),
        small: x / plug.gap,
        order: 1.0,
    })
}
