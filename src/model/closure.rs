use super::{Compaction, Params};
use crate::error::{check, Range, Result};

/// A constitutive closure: the four functions of the compaction that eqs. (tzz) and (txz)
/// contain, on the dense range φm ≤ φ < φM.
///
/// - F(φ), the contact stress in units of ρgD (zero at φm, infinite at φM), and dF/dφ;
/// - μ(φ), the Coulomb friction coefficient, and dμ/dφ;
/// - μT(φ), the Bagnold shear coefficient of eq. (txz);
/// - μN/μT(φ), the dilatancy ratio (μN of eq. (tzz) is its product with μT), and its slope.
///
/// The slopes are asked for explicitly, not guessed, because eq. (dens) differentiates
/// F/K with K = 1 − (μN/μT)(tanθ − μ), and a closure with φ-dependent μ or μN/μT must say
/// how they vary. Every method receives a [`Compaction`], which carries u = φM − φ exactly,
/// so a closure singular at φM can keep its digits by computing from `c.gap`.
///
/// ```
/// use granshear::{Params, model::{Closure, Compaction, PaperClosure}};
/// let closure = PaperClosure::new(Params::default())?;
/// let c = Compaction::from_gap(closure.phi_max(), 0.15); // φ = φm
/// assert_eq!(closure.contact_stress(c), 0.0);
/// assert!((closure.shear_coefficient(c) - 1.0).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub trait Closure {
    /// φm, the lower end of the dense range (where F = 0).
    fn phi_m(&self) -> f64;
    /// φM, random close packing (where F and μT diverge).
    fn phi_max(&self) -> f64;
    /// F(φ), the contact stress (units ρgD).
    fn contact_stress(&self, c: Compaction) -> f64;
    /// dF/dφ, the compressibility.
    fn contact_stress_slope(&self, c: Compaction) -> f64;
    /// μ(φ), the Coulomb friction coefficient.
    fn friction(&self, c: Compaction) -> f64;
    /// dμ/dφ.
    fn friction_slope(&self, c: Compaction) -> f64;
    /// μT(φ), the Bagnold shear coefficient.
    fn shear_coefficient(&self, c: Compaction) -> f64;
    /// μT^{−1/2}, the shear rate per root of the stress that drives it, |γ̇| = (σ/μT)^{1/2}.
    /// Flows that reach deep into the dense range use it rather than μT: the paper's
    /// μT = μT0 (Δ/u)² overflows below u ≈ 1e-154, its μT^{−1/2} = u/(Δ μT0^{1/2}) does not.
    /// The default is 1/√μT; a closure with a singular μT should override it.
    fn shear_mobility(&self, c: Compaction) -> f64 {
        1.0 / self.shear_coefficient(c).sqrt()
    }
    /// μN/μT(φ), the dilatancy ratio.
    fn dilatancy(&self, c: Compaction) -> f64;
    /// d(μN/μT)/dφ.
    fn dilatancy_slope(&self, c: Compaction) -> f64;
    /// (μ, μN/μT) when neither depends on φ (so both slopes are 0), as in the paper;
    /// flows then build the factors made of them once instead of at every node. The
    /// default, None, is always correct.
    fn constant_friction_and_dilatancy(&self) -> Option<(f64, f64)> {
        None
    }
    /// μN(φ) = (μN/μT)·μT, the Bagnold normal-stress coefficient of eq. (tzz).
    fn normal_coefficient(&self, c: Compaction) -> f64 {
        self.dilatancy(c) * self.shear_coefficient(c)
    }
    /// F at the gap u = e^{ln u}, from ln u. Deep in a layer u underflows while ln u, the
    /// state the depth ODEs integrate, does not, and F (which grows like ln(1/u) for the
    /// paper's closure) must keep growing with it. The default evaluates F at e^{ln u},
    /// right while u is a normal double; a closure singular at φM overrides it.
    ///
    /// ```
    /// use granshear::{Params, model::{Closure, PaperClosure}};
    /// let closure = PaperClosure::new(Params::default())?;
    /// // F = F0 (ln Δ − ln u) at u = e^{-2000}, far below the smallest double.
    /// let f = closure.contact_stress_at_log_gap(-2000.0);
    /// assert!((f - (0.15f64.ln() + 2000.0)).abs() < 1e-12);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    fn contact_stress_at_log_gap(&self, log_gap: f64) -> f64 {
        self.contact_stress(self.at_gap(log_gap.exp()))
    }
    /// u dF/dφ = −dF/d ln u at the gap u = e^{ln u}, from ln u: the compressibility scaled
    /// by the gap, finite as u → 0 for a logarithmic F (F0 for the paper's closure) while
    /// dF/dφ itself overflows. The default is u·F′(e^{ln u}), right while u is normal.
    ///
    /// ```
    /// use granshear::{Params, model::{Closure, PaperClosure}};
    /// let closure = PaperClosure::new(Params::default())?;
    /// assert_eq!(closure.contact_stress_log_slope(-2000.0), 1.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    fn contact_stress_log_slope(&self, log_gap: f64) -> f64 {
        let c = self.at_gap(log_gap.exp());
        c.gap * self.contact_stress_slope(c)
    }
    /// The compaction at gap u = φM − φ.
    fn at_gap(&self, gap: f64) -> Compaction {
        Compaction::from_gap(self.phi_max(), gap)
    }
    /// The range of tanθ over which a free-surface flow is stationary at every compaction
    /// of the dense range: s(φ) > 0 and K(φ) > 0 for all φ, i.e.
    ///
    /// $$ \sup_\phi \mu(\phi) < \tan\theta < \inf_\phi \left(\mu + \frac{\mu_T}{\mu_N}\right). $$
    ///
    /// The default samples 241 compactions, geometrically towards φM (u from Δ down to
    /// 1e-12 Δ) and at u = 0; a closure whose μ or μN/μT has a sharp interior extremum
    /// should override it with the exact bounds, as the closures of this crate do.
    fn free_surface_tan_range(&self) -> (f64, f64) {
        let delta = self.phi_max() - self.phi_m();
        let samples = (0..=240).map(|k| delta * 1e-12f64.powf(f64::from(k) / 240.0)).chain([0.0]);
        samples.map(|u| self.at_gap(u)).fold((f64::NEG_INFINITY, f64::INFINITY), |(low, high), c| {
            let mu = self.friction(c);
            (low.max(mu), high.min(mu + 1.0 / self.dilatancy(c)))
        })
    }
}

/// The paper's closure (eq. eq:FmuT) with constant μ and μN/μT:
///
/// $$ F = F_0 \ln\frac{\Delta}{\phi_M - \phi}, \qquad
///    \mu_T = \mu_{T0} \left(\frac{\Delta}{\phi_M - \phi}\right)^2, \qquad
///    \mu_N = \frac{\mu_N}{\mu_T}\\,\mu_T, \qquad \mu = \text{const}. $$
///
/// Evaluated from u = φM − φ: F = F0 ln(Δ/u), F′ = F0/u, μT = μT0 Δ²/u².
///
/// ```
/// use granshear::{Params, model::{Closure, PaperClosure}};
/// let closure = PaperClosure::new(Params::default())?;
/// let c = closure.at_gap(0.15 * (-2.0f64).exp()); // F = 2 F0
/// assert!((closure.contact_stress(c) - 2.0).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperClosure {
    params: Params,
    /// 1/(Δ μT0^{1/2}), so that μT^{−1/2} costs one product.
    mobility_scale: f64,
}

impl PaperClosure {
    /// The paper's closure for a validated parameter set.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure};
    /// assert!(PaperClosure::new(Params { phi_m: 0.9, ..Params::default() }).is_err());
    /// ```
    pub fn new(params: Params) -> Result<Self> {
        params.validate()?;
        Ok(PaperClosure { params, mobility_scale: 1.0 / (params.delta() * params.mu_t0.sqrt()) })
    }

    /// The parameters.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure};
    /// assert_eq!(PaperClosure::new(Params::two_d())?.params().phi_m, 0.7);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn params(&self) -> &Params {
        &self.params
    }
}

impl Closure for PaperClosure {
    fn phi_m(&self) -> f64 {
        self.params.phi_m
    }
    fn phi_max(&self) -> f64 {
        self.params.phi_max
    }
    fn contact_stress(&self, c: Compaction) -> f64 {
        self.params.contact_stress(c)
    }
    fn contact_stress_slope(&self, c: Compaction) -> f64 {
        self.params.f0 / c.gap
    }
    fn contact_stress_at_log_gap(&self, log_gap: f64) -> f64 {
        self.params.f0 * (self.params.delta().ln() - log_gap)
    }
    fn contact_stress_log_slope(&self, _log_gap: f64) -> f64 {
        self.params.f0
    }
    fn friction(&self, _c: Compaction) -> f64 {
        self.params.mu
    }
    fn friction_slope(&self, _c: Compaction) -> f64 {
        0.0
    }
    fn shear_coefficient(&self, c: Compaction) -> f64 {
        let ratio = self.params.delta() / c.gap;
        self.params.mu_t0 * ratio * ratio
    }
    fn shear_mobility(&self, c: Compaction) -> f64 {
        c.gap * self.mobility_scale
    }
    fn dilatancy(&self, _c: Compaction) -> f64 {
        self.params.dilatancy
    }
    fn dilatancy_slope(&self, _c: Compaction) -> f64 {
        0.0
    }
    fn constant_friction_and_dilatancy(&self) -> Option<(f64, f64)> {
        Some((self.params.mu, self.params.dilatancy))
    }
    fn free_surface_tan_range(&self) -> (f64, f64) {
        (self.params.mu, self.params.mu + 1.0 / self.params.dilatancy)
    }
}

/// The paper's closure with a friction coefficient that varies linearly with φ,
///
/// $$ \mu(\phi) = \mu(\phi_m) + \big(\mu(\phi_M) - \mu(\phi_m)\big)\frac{\phi - \phi_m}{\Delta}, $$
///
/// the paper's own suggestion (section "Rough inclined planes") for a friction that
/// increases towards loose packings. With μ(φm) = μ(φM) it is the paper's closure.
/// It exists to prove that the general solvers do not assume a constant μ.
///
/// ```
/// use granshear::{Params, model::{Closure, LinearFrictionClosure}};
/// let closure = LinearFrictionClosure::new(Params::default(), 0.45, 0.36)?;
/// assert!((closure.friction(closure.at_gap(0.15)) - 0.45).abs() < 1e-15); // at φm
/// assert!((closure.friction(closure.at_gap(0.0)) - 0.36).abs() < 1e-15);  // at φM
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearFrictionClosure {
    paper: PaperClosure,
    mu_loose: f64,
    mu_dense: f64,
}

impl LinearFrictionClosure {
    /// μ(φm) = `mu_loose`, μ(φM) = `mu_dense` (both ≥ 0); `params.mu` is not used.
    ///
    /// ```
    /// use granshear::{Params, model::LinearFrictionClosure};
    /// assert!(LinearFrictionClosure::new(Params::default(), -0.1, 0.36).is_err());
    /// ```
    pub fn new(params: Params, mu_loose: f64, mu_dense: f64) -> Result<Self> {
        check("mu_loose", mu_loose, Range::at_least(0.0), "")?;
        check("mu_dense", mu_dense, Range::at_least(0.0), "")?;
        Ok(LinearFrictionClosure { paper: PaperClosure::new(params)?, mu_loose, mu_dense })
    }
}

impl Closure for LinearFrictionClosure {
    fn phi_m(&self) -> f64 {
        self.paper.phi_m()
    }
    fn phi_max(&self) -> f64 {
        self.paper.phi_max()
    }
    fn contact_stress(&self, c: Compaction) -> f64 {
        self.paper.contact_stress(c)
    }
    fn contact_stress_slope(&self, c: Compaction) -> f64 {
        self.paper.contact_stress_slope(c)
    }
    fn contact_stress_at_log_gap(&self, log_gap: f64) -> f64 {
        self.paper.contact_stress_at_log_gap(log_gap)
    }
    fn contact_stress_log_slope(&self, log_gap: f64) -> f64 {
        self.paper.contact_stress_log_slope(log_gap)
    }
    fn friction(&self, c: Compaction) -> f64 {
        // Written from the dense end so that μ(φM) is exact.
        self.mu_dense + (self.mu_loose - self.mu_dense) * c.gap / self.paper.params.delta()
    }
    fn friction_slope(&self, _c: Compaction) -> f64 {
        (self.mu_dense - self.mu_loose) / self.paper.params.delta()
    }
    fn shear_coefficient(&self, c: Compaction) -> f64 {
        self.paper.shear_coefficient(c)
    }
    fn shear_mobility(&self, c: Compaction) -> f64 {
        self.paper.shear_mobility(c)
    }
    fn dilatancy(&self, c: Compaction) -> f64 {
        self.paper.dilatancy(c)
    }
    fn dilatancy_slope(&self, c: Compaction) -> f64 {
        self.paper.dilatancy_slope(c)
    }
    fn free_surface_tan_range(&self) -> (f64, f64) {
        // μ is monotone, so its extremes are at the ends; μN/μT is constant.
        let ratio = 1.0 / self.paper.params.dilatancy;
        (self.mu_loose.max(self.mu_dense), self.mu_loose.min(self.mu_dense) + ratio)
    }
}

/// Implements [`Closure`] for `$ty` by forwarding every method of the trait, overrides
/// included, to the closure `$inner` (an expression of `self`): the one list of the
/// trait's methods outside the trait, used by `&T` here and by
/// [`super::AnyClosure`]. A method left out would silently fall back to the trait's
/// default and lose the wrapped closure's override (the tests below check each one).
macro_rules! forward_closure {
    ($(#[$attr:meta])* [$($generics:tt)*] $ty:ty, |$this:ident| $inner:expr) => {
        forward_closure!(@impl $(#[$attr])* [$($generics)*] $ty, |$this| $inner,
            phi_m() -> f64;
            phi_max() -> f64;
            contact_stress(c: Compaction) -> f64;
            contact_stress_slope(c: Compaction) -> f64;
            contact_stress_at_log_gap(log_gap: f64) -> f64;
            contact_stress_log_slope(log_gap: f64) -> f64;
            friction(c: Compaction) -> f64;
            friction_slope(c: Compaction) -> f64;
            shear_coefficient(c: Compaction) -> f64;
            shear_mobility(c: Compaction) -> f64;
            dilatancy(c: Compaction) -> f64;
            dilatancy_slope(c: Compaction) -> f64;
            constant_friction_and_dilatancy() -> Option<(f64, f64)>;
            normal_coefficient(c: Compaction) -> f64;
            at_gap(gap: f64) -> Compaction;
            free_surface_tan_range() -> (f64, f64);
        );
    };
    (@impl $(#[$attr:meta])* [$($generics:tt)*] $ty:ty, |$this:ident| $inner:expr,
        $( $name:ident($($arg:ident: $arg_ty:ty),*) -> $out:ty; )*) => {
        $(#[$attr])*
        impl<$($generics)*> Closure for $ty {
            $( fn $name(&$this $(, $arg: $arg_ty)*) -> $out {
                $inner.$name($($arg),*)
            } )*
        }
    };
}
pub(super) use forward_closure;

forward_closure! {
    /// A borrowed closure is a closure, so that a problem type that owns its closure (see
    /// `crate::flows`) can also be given `&closure` or `&dyn Closure`. Every method forwards,
    /// overrides included.
    ///
    /// ```
    /// use granshear::{Params, model::{Closure, PaperClosure}};
    /// let paper = PaperClosure::new(Params::default())?;
    /// let by_ref: &dyn Closure = &paper;
    /// assert_eq!(by_ref.free_surface_tan_range(), paper.free_surface_tan_range());
    /// assert_eq!(Closure::shear_mobility(&by_ref, paper.at_gap(1e-3)), paper.shear_mobility(paper.at_gap(1e-3)));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    [T: Closure + ?Sized] &T, |self| **self
}
