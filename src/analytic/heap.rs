//! Flow down a heap: the free-surface flow whose velocity vanishes deep down
//! (section "Heap flows").
//!
//! With τxz = tanθ τzz everywhere, eqs. (stress), (tzz), (txz) give τzz = F cosθ/K and
//! μT V′² = s F/K, where
//!
//! $$ K(\theta) = 1 - \frac{\mu_N}{\mu_T}(\tan\theta - \mu), \qquad s(\theta) = \sin\theta - \mu\cos\theta. $$
//!
//! A stationary flow needs s > 0 and K > 0: θmin < θ < θmax with tanθmin = μ and
//! tanθmax = μ + μT/μN. Both factors vanish at an edge of that range, so they are computed
//! from the exact differences tanθ − μ and tanθmax − tanθ in double-double arithmetic:
//! K = (μN/μT)(tanθmax − tanθ) and s = cosθ (tanθ − μ) keep full relative precision for θ
//! within 1e-12 rad of either edge, where the naive forms have lost four to ten digits.

use super::{check_depth, logistic};
use crate::error::{check, Error, Range, Result};
use crate::model::{Compaction, Params};
use crate::special::double_double::{tan as tan_dd, DoubleDouble};
use crate::special::polylog::log_power_integral;

/// θmin = atan μ, the angle below which the heap does not flow.
///
/// ```
/// use granshear::{Params, analytic::heap};
/// let p = Params::default();
/// assert!((heap::theta_min(&p)?.tan() - 0.36).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn theta_min(p: &Params) -> Result<f64> {
    Ok(angle_range(p)?.0)
}

/// (θmin, θmax), refused when no angle lies strictly between them (θmin ≥ θmax in
/// doubles: μ so large that atan μ and atan(μ + μT/μN) round to one angle), so that no
/// angle limit is ever printed for parameters that leave no stationary range.
///
/// ```
/// use granshear::{Params, analytic::heap};
/// let (low, high) = heap::angle_range(&Params::default())?;
/// assert!(low < high);
/// assert!(heap::angle_range(&Params { mu: 1e308, ..Params::default() }).is_err());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn angle_range(p: &Params) -> Result<(f64, f64)> {
    p.validate()?;
    let (low, high) = (p.mu.atan(), theta_max_unchecked(p));
    no_stationary_range(low, high)?;
    Ok((low, high))
}

/// An error naming μ when θmin ≥ θmax: no angle lies between the two limits.
pub(crate) fn no_stationary_range(theta_min: f64, theta_max: f64) -> Result<()> {
    if theta_min < theta_max {
        return Ok(());
    }
    Err(Error::InvalidInput {
        name: "mu",
        reason: format!(
            "no stationary range of angles: θmin = {}° is not below θmax = {}° (tanθmin = sup μ, \
             tanθmax = inf(μ + μT/μN); lower mu or raise μT/μN = 1/dilatancy)",
            crate::format::rounded(theta_min.to_degrees(), 8),
            crate::format::rounded(theta_max.to_degrees(), 8)
        ),
    })
}

/// θmax = atan(μ + μT/μN), the angle above which no stationary flow exists (K ≤ 0).
///
/// ```
/// use granshear::{Params, analytic::heap};
/// let p = Params::default();
/// assert!((heap::theta_max(&p)?.tan() - (0.36 + 1.0 / 4.7)).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn theta_max(p: &Params) -> Result<f64> {
    Ok(angle_range(p)?.1)
}

fn theta_max_unchecked(p: &Params) -> f64 {
    let tan_max = tan_theta_max(p).to_f64();
    // μ + μT/μN may exceed the largest double while θmax = atan of it is π/2 − (less than
    // 1e-308): the double nearest θmax is the double nearest π/2, which atan(∞) gives.
    if tan_max.is_nan() {
        f64::INFINITY.atan()
    } else {
        tan_max.atan()
    }
}

/// The largest tanθ of a double angle below π/2, ≈ 1.6e16: a μ at or above it leaves no
/// angle θmin < θ < π/2 to flow at, and is refused naming μ.
pub(crate) fn largest_tan() -> f64 {
    f64::from_bits(std::f64::consts::FRAC_PI_2.to_bits() - 1).tan()
}

/// Refuses a friction coefficient (or its supremum over the dense range) that leaves no
/// double angle between θmin = atan μ and π/2.
pub(crate) fn check_friction_below_vertical(mu: f64) -> Result<f64> {
    check(
        "mu",
        mu,
        Range::closed_open(0.0, largest_tan()),
        "(theta_min = atan(mu) must be an angle below 90 degrees)",
    )
}

/// `value` if finite, else [`Error::Overflow`] blaming `cause`.
///
/// ```
/// use granshear::analytic::heap::finite_or_overflow;
/// assert_eq!(finite_or_overflow(2.0, "heap-flux", "f0").unwrap(), 2.0);
/// assert!(finite_or_overflow(f64::INFINITY, "heap-flux", "f0").is_err());
/// ```
pub fn finite_or_overflow(value: f64, quantity: &str, cause: &'static str) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::Overflow {
            name: cause,
            detail: format!("{quantity} exceeds the largest double (1.8e308)"),
        })
    }
}

/// tanθmax = μ + 1/(μN/μT) in double-double.
fn tan_theta_max(p: &Params) -> DoubleDouble {
    // 1/(μN/μT) as a double-double over a double (one two_prod, relative error ≤ 3u²):
    // the double-double long division cost most of θmin's and θmax's time.
    DoubleDouble::from(p.mu) + DoubleDouble::from(1.0) / p.dilatancy
}

/// The velocity coefficient of eq. (vheap) for the paper's closure with F0 = μT0 = 1:
///
/// $$ c_V = \int_{\phi_m}^{\phi_M} \left(\frac{F}{\mu_T}\right)^{1/2} F^{\prime} \frac{d\phi}{\phi}
///      = \int_0^1 \frac{(-\ln t)^{1/2}}{\phi_M - \Delta t}\\,dt
///      = \frac{\Gamma(3/2)\\,\mathrm{Li}_{3/2}(x)}{\Delta}, \qquad x = \frac{\Delta}{\phi_M}, $$
///
/// by t = u/Δ and the expansion of 1/(φM − Δt) in powers of t. It depends on φm, φM only.
///
/// ```
/// use granshear::{Params, analytic::heap};
/// let c = heap::velocity_coefficient(&Params::default())?;
/// assert!(c > 1.45 && c < 1.55);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn velocity_coefficient(p: &Params) -> Result<f64> {
    p.validate()?;
    Ok(heap_integral(p, 0.5))
}

/// The flux coefficient of eq. (qheap) for the paper's closure with F0 = μT0 = 1:
///
/// $$ c_Q = \int_{\phi_m}^{\phi_M} \left(\frac{F^3}{\mu_T}\right)^{1/2} F^{\prime} \frac{d\phi}{\phi}
///      = \int_0^1 \frac{(-\ln t)^{3/2}}{\phi_M - \Delta t}\\,dt
///      = \frac{\Gamma(5/2)\\,\mathrm{Li}_{5/2}(x)}{\Delta}. $$
///
/// The paper prints 1.4 for φm = 0.5, φM = 0.65; the integral is 2.14 (see the report).
///
/// ```
/// use granshear::{Params, analytic::heap};
/// let c = heap::flux_coefficient(&Params::default())?;
/// assert!(c > 2.1 && c < 2.2);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn flux_coefficient(p: &Params) -> Result<f64> {
    p.validate()?;
    Ok(heap_integral(p, 1.5))
}

/// The fast path of [`tan_differences`] is taken when tanθ is at most this many times the
/// smaller of tanθ − μ and tanθmax − tanθ. libm's tan is within 1 ulp, so each difference
/// is then within 1.5 ulp·8 = 12ε relative, and Q ∝ s^{1/2} K^{−5/2} within about 3.5 × 12ε
/// ≈ 9·10⁻¹⁵ at worst (measured: ≤ 2.3·10⁻¹⁵ against the mpmath references).
const FAST_TAN_MARGIN: f64 = 8.0;

/// (tanθ − μ, tanθmax − tanθ), each to full relative precision: from the double tanθ
/// when θ is well inside (θmin, θmax) (≈ 20 ns), else from the double-double tanθ
/// (≈ 500 ns), which keeps the digits of both differences as θ → θmin or θmax.
fn tan_differences(p: &Params, theta: f64) -> (f64, f64) {
    let tan_max = tan_theta_max(p);
    let t = theta.tan();
    // tan_max.hi − t is exact (Sterbenz) when the two are within a factor 2.
    let (excess, deficit) = (t - p.mu, (tan_max.hi - t) + tan_max.lo);
    if t.is_finite() && t <= FAST_TAN_MARGIN * excess.min(deficit) {
        return (excess, deficit);
    }
    let tan_theta = tan_dd(theta);
    ((tan_theta - DoubleDouble::from(p.mu)).to_f64(), (tan_max - tan_theta).to_f64())
}

/// r^{3/2} = r √r and r^{5/2} = r² √r: two to three roundings, a third of `powf`'s cost.
fn three_halves(r: f64) -> f64 {
    r * r.sqrt()
}

fn five_halves(r: f64) -> f64 {
    r * r * r.sqrt()
}

/// One angle of [`angle_sweep`]: the curves of the paper's Fig. 4 and V(0).
///
/// ```
/// use granshear::{Params, analytic::heap};
/// let row = heap::angle_sweep(&Params::default(), &[0.45])?[0];
/// assert_eq!(row.theta, 0.45);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AngleSample {
    /// θ (radians).
    pub theta: f64,
    /// L(θ) (eq. ltetha); the paper's Fig. 4 plots l = φM L.
    pub thickness: f64,
    /// V_heap(0) (eq. vheap).
    pub surface_velocity: f64,
    /// Q_heap (eq. qheap).
    pub flux: f64,
}

/// L(θ), V_heap(0) and Q_heap over a list of angles (the paper's Fig. 4), each exactly as
/// [`Heap`] gives it. The angle enters eqs. (vheap), (qheap) only through the prefactors
/// s^{1/2}/K^{3/2} and s^{1/2}/K^{5/2}; the integrals c_V, c_Q depend on φm, φM alone, so
/// they are computed once for the whole sweep.
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}};
/// let p = Params::default();
/// let thetas = [0.36, 0.40, 0.45, 0.50];
/// let rows = heap::angle_sweep(&p, &thetas)?;
/// assert_eq!(rows[2].flux, Heap::new(&p, 0.45)?.flux());
/// assert!(rows.windows(2).all(|w| w[1].flux > w[0].flux));
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn angle_sweep(p: &Params, thetas: &[f64]) -> Result<Vec<AngleSample>> {
    p.validate()?;
    let (c_v, c_q) = (heap_integral(p, 0.5), heap_integral(p, 1.5));
    thetas
        .iter()
        .map(|&theta| {
            let heap = Heap::new(p, theta)?;
            Ok(AngleSample {
                theta,
                thickness: heap.thickness(),
                surface_velocity: heap.surface_velocity_from(c_v),
                flux: heap.flux_from(c_q),
            })
        })
        .collect()
}

/// ∫₀¹ (−ln t)^a/(φM − Δt) dt = I_a(Δ/φM)/φM.
fn heap_integral(p: &Params, a: f64) -> f64 {
    log_power_integral(a, p.delta() / p.phi_max) / p.phi_max
}

/// A heap flowing at angle θ, with the angle factors computed once.
///
/// ```
/// use granshear::{Params, analytic::heap::Heap};
/// let heap = Heap::new(&Params::default(), 25f64.to_radians())?;
/// assert!(heap.thickness() > 1.0 / 0.65);
/// assert!(Heap::new(&Params::default(), 40f64.to_radians()).is_err());
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Heap {
    params: Params,
    theta: f64,
    /// tanθ − μ, exact to full relative precision.
    tan_excess: f64,
    /// tanθmax − tanθ, exact to full relative precision.
    tan_deficit: f64,
}

impl Heap {
    /// The heap at angle θ (radians); θ must lie in (θmin, θmax).
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap, Error};
    /// let err = Heap::new(&Params::default(), 0.3).unwrap_err();
    /// assert!(matches!(err, Error::OutOfRange { name: "theta", .. }));
    /// ```
    pub fn new(params: &Params, theta: f64) -> Result<Self> {
        params.validate()?;
        check_friction_below_vertical(params.mu)?;
        let params = *params;
        // The printed range costs two atans: built only for the error.
        let out = || {
            let range = Range::open(params.mu.atan(), tan_theta_max(&params).to_f64().atan()).as_angle();
            Error::out_of_range("theta", theta, range, "(theta_min, theta_max)")
        };
        // tan is monotone on (0, π/2), so the exact signs of tanθ − μ and tanθmax − tanθ
        // decide membership, even where atan has rounded the printed bounds.
        check("theta", theta, Range::open(0.0, std::f64::consts::FRAC_PI_2).as_angle(), "")
            .map_err(|_| out())?;
        let (tan_excess, tan_deficit) = tan_differences(&params, theta);
        if !(tan_excess > 0.0 && tan_deficit > 0.0) {
            return Err(out());
        }
        Ok(Heap { params, theta, tan_excess, tan_deficit })
    }

    /// The parameters.
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// assert_eq!(Heap::new(&Params::default(), 0.4)?.params().mu, 0.36);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The angle θ in radians.
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// assert_eq!(Heap::new(&Params::default(), 0.4)?.theta(), 0.4);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn theta(&self) -> f64 {
        self.theta
    }

    /// The dilatancy factor K(θ) = 1 − (μN/μT)(tanθ − μ) = (μN/μT)(tanθmax − tanθ),
    /// in (0, 1); it vanishes at θmax.
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// let p = Params::default();
    /// let heap = Heap::new(&p, 0.4)?;
    /// assert!((heap.dilatancy_factor() - (1.0 - 4.7 * (0.4f64.tan() - 0.36))).abs() < 1e-14);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn dilatancy_factor(&self) -> f64 {
        self.params.dilatancy * self.tan_deficit
    }

    /// The driving factor s(θ) = sinθ − μ cosθ = cosθ (tanθ − μ); it vanishes at θmin.
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// let heap = Heap::new(&Params::default(), 0.4)?;
    /// assert!((heap.driving_factor() - (0.4f64.sin() - 0.36 * 0.4f64.cos())).abs() < 1e-15);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn driving_factor(&self) -> f64 {
        self.theta.cos() * self.tan_excess
    }

    /// The thickness of the flowing layer, in grain diameters (eq. ltetha):
    ///
    /// $$ L(\theta) = \frac{F_0}{\phi_M \left(1 - \frac{\mu_N}{\mu_T}(\tan\theta - \mu)\right)}, $$
    ///
    /// from F0/φM at θmin to infinity at θmax.
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// let l = Heap::new(&Params::default(), 25f64.to_radians())?.thickness();
    /// assert!(l > 1.0 / 0.65);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn thickness(&self) -> f64 {
        self.params.f0 / (self.params.phi_max * self.dilatancy_factor())
    }

    /// The compaction φ_heap(z) and its gap φM − φ at depth z ≥ 0 below the free surface
    /// (eq. plog):
    ///
    /// $$ \phi_{heap}(z) = \frac{\phi_M}{1 + \left(\frac{\phi_M}{\phi_m} - 1\right) e^{-z/L(\theta)}}. $$
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// let heap = Heap::new(&Params::default(), 0.45)?;
    /// assert_eq!(heap.compaction(0.0)?.phi, 0.5);
    /// assert!(heap.compaction(1e3)?.gap < 1e-100);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn compaction(&self, z: f64) -> Result<Compaction> {
        let z = check_depth(z)?;
        Ok(logistic::profile(self.params.phi_max, self.surface(), z / self.thickness()))
    }

    /// The reduced compaction (φ_heap(z) − φm)/(φM − φm) of eq. (vsimpl), without the
    /// cancellation of φ − φm near the surface.
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// let heap = Heap::new(&Params::default(), 0.45)?;
    /// assert_eq!(heap.reduced_compaction(0.0)?, 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn reduced_compaction(&self, z: f64) -> Result<f64> {
        let z = check_depth(z)?;
        Ok(logistic::reduced(self.surface(), z / self.thickness()))
    }

    /// The paper's fit of the relative velocity (eq. vsimpl):
    ///
    /// $$ \frac{V_{heap}(z)}{V_{heap}(0)} \approx 1 - \left(\frac{\phi_{heap}(z) - \phi_m}{\phi_M - \phi_m}\right)^{3/2}. $$
    ///
    /// An approximation; its error against the exact profile is measured by the report.
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// let heap = Heap::new(&Params::default(), 0.45)?;
    /// assert_eq!(heap.velocity_fit(0.0)?, 1.0);
    /// assert!(heap.velocity_fit(100.0)? < 1e-6);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn velocity_fit(&self, z: f64) -> Result<f64> {
        // 1 − (φ − φm)/Δ = u/Δ: the gap gives the complement without cancellation deep down.
        let below_max = self.compaction(z)?.gap / self.params.delta();
        Ok(logistic::one_minus_three_halves_power(self.reduced_compaction(z)?, below_max))
    }

    /// The free-surface velocity in units of √(gD) (eq. vheap) for the paper's closure:
    ///
    /// $$ V_{heap}(0) = \frac{s^{1/2}}{K^{3/2}} \frac{F_0^{3/2}}{\mu_{T0}^{1/2}} c_V, $$
    ///
    /// with c_V the [`velocity_coefficient`].
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// let v = Heap::new(&Params::default(), 0.45)?.surface_velocity();
    /// assert!(v > 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn surface_velocity(&self) -> f64 {
        self.surface_velocity_from(heap_integral(&self.params, 0.5))
    }

    /// V(0) from the velocity coefficient c_V.
    fn surface_velocity_from(&self, c_v: f64) -> f64 {
        let p = &self.params;
        (self.driving_factor() / p.mu_t0).sqrt() * three_halves(p.f0 / self.dilatancy_factor()) * c_v
    }

    /// The grain volume flux in units of D√(gD) (eq. qheap) for the paper's closure:
    ///
    /// $$ Q_{heap} = \frac{s^{1/2}}{K^{5/2}} \frac{F_0^{5/2}}{\mu_{T0}^{1/2}} c_Q, $$
    ///
    /// with c_Q the [`flux_coefficient`].
    ///
    /// ```
    /// use granshear::{Params, analytic::heap::Heap};
    /// let p = Params::default();
    /// let (low, high) = (Heap::new(&p, 0.40)?.flux(), Heap::new(&p, 0.45)?.flux());
    /// assert!(high > low);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn flux(&self) -> f64 {
        self.flux_from(heap_integral(&self.params, 1.5))
    }

    /// Q from the flux coefficient c_Q.
    fn flux_from(&self, c_q: f64) -> f64 {
        let p = &self.params;
        (self.driving_factor() / p.mu_t0).sqrt() * five_halves(p.f0 / self.dilatancy_factor()) * c_q
    }

    fn surface(&self) -> Compaction {
        Compaction { phi: self.params.phi_m, gap: self.params.delta() }
    }
}
