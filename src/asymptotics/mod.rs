//! The limits the paper states or implies, each as its leading-order law with the first
//! correction, for the paper's closure (eq. eq:FmuT) with constant μ and μN/μT.
//!
//! Every law is an [`Asymptote`]: exact ≈ leading · (1 + c ε^q), with ε the small
//! parameter of the limit. The tests in `tests/properties/asymptotic_rates.rs` measure
//! the observed q and c against the exact closed forms and numeric solutions.
//!
//! | limit | function | leading law | ε | q |
//! |---|---|---|---|---|
//! | heap, z → 0 | [`heap_surface::velocity_loss`] | V(0) − V(z) = (2/3)(sφm/μT0)^{1/2} z^{3/2} | z/L | 1 |
//! | heap, z → ∞ | [`heap_tail::velocity`] | V = (s/μT0)^{1/2}(F0/K)^{3/2} ζ^{1/2} e^{−ζ}/φm | L/z | 1 |
//! | heap, u → 0 | [`heap_tail::velocity_at_gap`] | V = (s/μT0)^{1/2}(F0/K)^{3/2} u ℓ^{1/2}/(Δ φM) | 1/ℓ | 1 |
//! | heap, z → ∞ | [`heap_tail::gap`] | φM − φ = Δ(φM/φm) e^{−z/L} | e^{−z/L} | 1 |
//! | θ → θmin | [`angle_limits::surface_velocity_near_min`], [`angle_limits::flux_near_min`] | V(0), Q ∝ (θ − θmin)^{1/2} | θ − θmin | 1 |
//! | θ → θmax | [`angle_limits::thickness_near_max`], [`angle_limits::flux_near_max`] | L ∝ (θmax − θ)^{−1}, Q ∝ (θmax − θ)^{−5/2} | θmax − θ | 1 |
//! | L(Q) | [`flux_thickness::thickness_from_flux`], [`flux_thickness::local_exponent`] | L ∝ Q^{2/5} | θmax − θ | 1 |
//! | plate, h → 0 | [`plate_limits::flux_thin`] | eq. qsimp | h/L | 1 |
//! | plate, h → ∞ | [`plate_limits::flux_deficit_deep`] | Q_heap − Q_plate = (F0/K)(s/μT0)^{1/2}(F0/K)^{3/2} u ℓ^{1/2}/(Δ φM) | 1/ℓ | 1 |
//! | gravity, h → 0 | [`gravity_limits::phi_top_thin`] | φ(0) = φ0(0) | h/L0 | 1 |
//! | gravity, h ≫ L | [`gravity_limits::phi_top_deep_moving`], [`gravity_limits::phi_top_deep_localized`] | φ(0)/φe = (φ0/φe)^{1+μ μN/μT} | e^{−h/L0} | 1 |
//! | chute, plug edge | [`chute_limits::velocity_loss_near_plug`] | Vplug − V ∝ (φ* − φ)^{3/2} | (φ* − φ)/u* | 1 |
//! | chute, φw → φ* | [`chute_limits::layer_width_near_plug`] | zw − z* = L* φM (φ* − φw)/(u* φ*) | (φ* − φw)/u* | 1 |
//!
//! ```
//! use granshear::{Params, analytic::heap::Heap, asymptotics::angle_limits};
//! let p = Params::default();
//! let theta = granshear::analytic::heap::theta_max(&p)? - 1e-4;
//! let law = angle_limits::thickness_near_max(&p, theta)?;
//! let exact = Heap::new(&p, theta)?.thickness();
//! assert!((exact / law.corrected() - 1.0).abs() < 1e-6);
//! # Ok::<(), granshear::Error>(())
//! ```

pub mod angle_limits;
pub mod chute_limits;
pub mod flux_thickness;
pub mod gravity_limits;
pub mod heap_surface;
pub mod heap_tail;
pub mod plate_limits;

/// A leading-order law with its first relative correction:
///
/// $$ \text{exact} = \text{leading}\\,\big(1 + c\\,\varepsilon^{q} + o(\varepsilon^{q})\big), $$
///
/// where ε → 0 is the limit's small parameter, c the `correction` and q the `order`.
///
/// ```
/// use granshear::asymptotics::Asymptote;
/// let law = Asymptote { leading: 2.0, correction: 0.5, small: 0.1, order: 1.0 };
/// assert!((law.corrected() - 2.1).abs() < 1e-15);
/// assert!((law.relative_error(2.1) - 0.05).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Asymptote {
    /// The leading-order value.
    pub leading: f64,
    /// c, the coefficient of the first relative correction.
    pub correction: f64,
    /// ε, the small parameter at this point.
    pub small: f64,
    /// q, the power of ε in the first correction (the predicted rate at which the leading
    /// law's relative error shrinks).
    pub order: f64,
}

impl Asymptote {
    /// leading · (1 + c ε^q), the law with its first correction.
    ///
    /// ```
    /// use granshear::asymptotics::Asymptote;
    /// let law = Asymptote { leading: 1.0, correction: -2.0, small: 1e-3, order: 1.0 };
    /// assert!((law.corrected() - 0.998).abs() < 1e-15);
    /// ```
    pub fn corrected(&self) -> f64 {
        self.leading * (1.0 + self.correction * self.small.powf(self.order))
    }

    /// exact/leading − 1, the leading law's relative error against an exact value.
    ///
    /// ```
    /// use granshear::asymptotics::Asymptote;
    /// let law = Asymptote { leading: 4.0, correction: 0.0, small: 0.1, order: 1.0 };
    /// assert_eq!(law.relative_error(5.0), 0.25);
    /// ```
    pub fn relative_error(&self, exact: f64) -> f64 {
        exact / self.leading - 1.0
    }
}
