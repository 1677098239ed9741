//! Flow down a vertical chute between two rough plates under a pressure load P
//! (section "Vertical chute flows"); z = 0 is the mid-plane.
//!
//! τzz = P everywhere and τxz = ∫₀ᶻ φ dξ grows from the mid-plane. Where τxz ≤ μP the
//! medium does not shear: a plug of compaction φ*, P = F(φ*), out to z* = μF(φ*)/φ*.
//! Beyond, in the shear layer, eq. (denschute) makes φ fall from φ* along a logistic of
//! length L* = (μT/μN) F0/φM (eq. eq:phic) down to the wall compaction φw at z = zw.

use super::{check_depth, logistic};
use crate::error::{check, Error, Range, Result};
use crate::model::{Compaction, Params};

/// The plug compaction φ*, P = F(φ*): u* = φM − φ* = Δ e^{−P/F0}. Needs P > 0.
///
/// ```
/// use granshear::{Params, analytic::chute};
/// let p = Params::default();
/// let plug = chute::plug_compaction(&p, 3.0)?;
/// assert!((p.contact_stress_at_gap(plug.gap) - 3.0).abs() < 1e-14);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn plug_compaction(p: &Params, pressure: f64) -> Result<Compaction> {
    p.validate()?;
    check("p", pressure, Range::positive_from(0.0), "")?;
    Ok(Compaction::from_gap(p.phi_max, p.gap_at_contact_stress(pressure)))
}

/// The plug half-width z* = μF(φ*)/φ* = μP/φ*, where the wall shear stress ∫₀ᶻ φ dξ = φ* z
/// reaches μP.
///
/// ```
/// use granshear::{Params, analytic::chute};
/// let z = chute::plug_half_width(&Params::default(), 3.0)?;
/// assert!(z > 0.36 * 3.0 / 0.65 && z < 0.36 * 3.0 / 0.5);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn plug_half_width(p: &Params, pressure: f64) -> Result<f64> {
    let plug = plug_compaction(p, pressure)?;
    Ok(half_width(p, pressure, plug))
}

fn half_width(p: &Params, pressure: f64, plug: Compaction) -> f64 {
    p.mu * pressure / plug.phi
}

/// The shear-layer length L* = (μT/μN) F0/φM of eq. (eq:phic).
///
/// ```
/// use granshear::{Params, analytic::chute};
/// assert!((chute::layer_length(&Params::default())? - 1.0 / (4.7 * 0.65)).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn layer_length(p: &Params) -> Result<f64> {
    p.validate()?;
    super::heap::finite_or_overflow(
        star_length(p),
        "chute-layer-length",
        "f0/dilatancy (L* = F0/(dilatancy phi_M))",
    )
}

fn star_length(p: &Params) -> f64 {
    p.f0 / (p.dilatancy * p.phi_max)
}

/// The compaction at distance z ≥ 0 from the mid-plane, φ* in the plug and, for z > z*,
/// eq. (eq:phic):
///
/// $$ \phi(z) = \frac{\phi_M}{1 + \left(\frac{\phi_M}{\phi^{\ast}} - 1\right) e^{(z - z^{\ast})/L^{\ast}}}, $$
///
/// as far as the dense range reaches (φ ≥ φm).
///
/// ```
/// use granshear::{Params, analytic::chute};
/// let p = Params::default();
/// let z_star = chute::plug_half_width(&p, 3.0)?;
/// assert_eq!(chute::compaction(&p, 3.0, 0.5 * z_star)?, chute::plug_compaction(&p, 3.0)?);
/// assert!(chute::compaction(&p, 3.0, z_star + 0.1)?.phi < chute::plug_compaction(&p, 3.0)?.phi);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn compaction(p: &Params, pressure: f64, z: f64) -> Result<Compaction> {
    let plug = plug_compaction(p, pressure)?;
    let z_star = half_width(p, pressure, plug);
    let loosest = z_star + width(p, pressure, plug, Compaction::from_gap(p.phi_max, p.delta()));
    check_depth(z)?;
    check("z", z, Range::closed(0.0, loosest), "(from the mid-plane to where phi reaches phi_m)")?;
    Ok(profile(p, plug, z_star, z))
}

/// φ(z) of the plug and the shear layer, for a checked z.
fn profile(p: &Params, plug: Compaction, z_star: f64, z: f64) -> Compaction {
    if z <= z_star {
        return plug;
    }
    logistic::profile(p.phi_max, plug, -(z - z_star) / star_length(p))
}

/// zw − z*, the width of the shear layer from the plug edge to the wall compaction φw:
///
/// $$ \frac{z_w - z^{\ast}}{L^{\ast}} = \ln\frac{\phi_M/\phi_w - 1}{\phi_M/\phi^{\ast} - 1}
///   = \ln\frac{u_w}{\Delta} + \frac{P}{F_0} + \ln\frac{\phi^{\ast}}{\phi_w}, $$
///
/// written with u = φM − φ so that it holds for P so large that u* underflows.
fn width(p: &Params, pressure: f64, plug: Compaction, wall: Compaction) -> f64 {
    let logs = (wall.gap / p.delta()).ln() + pressure / p.f0 + (plug.phi / wall.phi).ln();
    star_length(p) * logs
}

/// A vertical chute under pressure P with wall compaction φw, φm < φw < φ*.
///
/// ```
/// use granshear::{Params, analytic::chute::VerticalChute};
/// let chute = VerticalChute::new(&Params::default(), 3.0, 0.55)?;
/// assert!(chute.wall_position() > chute.plug_half_width());
/// assert!(VerticalChute::new(&Params::default(), 3.0, 0.649).is_err()); // φw > φ*
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerticalChute {
    params: Params,
    pressure: f64,
    plug: Compaction,
    wall: Compaction,
}

impl VerticalChute {
    /// The chute under pressure P > 0 whose walls sit where φ = φw, φm < φw < φ*.
    ///
    /// ```
    /// use granshear::{Params, analytic::chute::VerticalChute, Error};
    /// let err = VerticalChute::new(&Params::default(), 3.0, 0.5).unwrap_err();
    /// assert!(matches!(err, Error::OutOfRange { name: "phi_w", .. }));
    /// ```
    pub fn new(params: &Params, pressure: f64, phi_w: f64) -> Result<Self> {
        let plug = plug_compaction(params, pressure)?;
        let wall = Compaction::from_phi(params.phi_max, phi_w);
        // φw < φ* is decided on the gaps, exact where φ* has rounded to φM.
        if !(phi_w > params.phi_m && wall.gap > plug.gap) {
            let range = Range::open(params.phi_m, plug.phi);
            return Err(Error::out_of_range("phi_w", phi_w, range, "(phi_m, phi_star)"));
        }
        Ok(VerticalChute { params: *params, pressure, plug, wall })
    }

    /// The plug compaction φ*.
    ///
    /// ```
    /// use granshear::{Params, analytic::chute::VerticalChute};
    /// assert!(VerticalChute::new(&Params::default(), 3.0, 0.55)?.plug().phi > 0.55);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn plug(&self) -> Compaction {
        self.plug
    }

    /// The plug half-width z* = μP/φ*.
    ///
    /// ```
    /// use granshear::{Params, analytic::chute::VerticalChute};
    /// assert!(VerticalChute::new(&Params::default(), 3.0, 0.55)?.plug_half_width() > 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn plug_half_width(&self) -> f64 {
        half_width(&self.params, self.pressure, self.plug)
    }

    /// The shear-layer width zw − z* from the plug edge to the wall compaction φw:
    ///
    /// $$ \frac{z_w - z^{\ast}}{L^{\ast}} = \ln\frac{\phi_M/\phi_w - 1}{\phi_M/\phi^{\ast} - 1}, $$
    ///
    /// evaluated as ln(u_w/Δ) + P/F0 + ln(φ*/φw), which holds where u* underflows.
    ///
    /// ```
    /// use granshear::{Params, analytic::chute::VerticalChute};
    /// let p = Params::default();
    /// let narrow = VerticalChute::new(&p, 3.0, 0.62)?.layer_width();
    /// let wide = VerticalChute::new(&p, 3.0, 0.55)?.layer_width();
    /// assert!(wide > narrow);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn layer_width(&self) -> f64 {
        width(&self.params, self.pressure, self.plug, self.wall)
    }

    /// zw = z* + (zw − z*), the wall's distance from the mid-plane (half the gap).
    ///
    /// ```
    /// use granshear::{Params, analytic::chute::VerticalChute};
    /// let chute = VerticalChute::new(&Params::default(), 3.0, 0.55)?;
    /// assert_eq!(chute.wall_position(), chute.plug_half_width() + chute.layer_width());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn wall_position(&self) -> f64 {
        self.plug_half_width() + self.layer_width()
    }

    /// The paper's fit of the relative velocity (eq. eq:fit), 1 in the plug and
    ///
    /// $$ \frac{V(z) - V_w}{V_{plug} - V_w} \approx 1 - \left(\frac{\phi^{\ast} - \phi(z)}{\phi^{\ast} - \phi_w}\right)^{3/2} $$
    ///
    /// in the shear layer, for 0 ≤ z ≤ zw. Both φ* − φ(z) and φ(z) − φw are taken along the
    /// logistic from their own end, so the fit keeps its digits at the plug edge and at the wall.
    ///
    /// ```
    /// use granshear::{Params, analytic::chute::VerticalChute};
    /// let chute = VerticalChute::new(&Params::default(), 3.0, 0.55)?;
    /// assert_eq!(chute.velocity_fit(0.0)?, 1.0);
    /// assert!(chute.velocity_fit(chute.wall_position())?.abs() < 1e-12);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn velocity_fit(&self, z: f64) -> Result<f64> {
        let z = check("z", z, Range::closed(0.0, self.wall_position()), "(from the mid-plane to the wall)")?;
        let z_star = self.plug_half_width();
        if z <= z_star {
            return Ok(1.0);
        }
        let length = star_length(&self.params);
        let span = self.wall.gap - self.plug.gap;
        // q = (φ* − φ)/(φ* − φw) from the plug side, 1 − q = (φ − φw)/(φ* − φw) from the
        // wall side, each along the same logistic, so neither cancels.
        let q = -self.plug.gap * logistic::reduced(self.plug, -(z - z_star) / length) / span;
        let zw = self.wall_position();
        let complement = self.wall.gap * logistic::reduced(self.wall, (zw - z) / length) / span;
        Ok(logistic::one_minus_three_halves_power(q, complement))
    }
}
