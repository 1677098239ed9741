//! The paper's model read as a friction law μ_eff(I), for any closure.
//!
//! # Why
//!
//! μ(I) rheology (`model::mu_i`) states a friction coefficient as a function of the
//! inertial number I = γ̇D/√(P/ρ). The paper's model (eqs. tzzbis, txz) contains one too,
//! but hidden behind the compaction; this module makes it explicit so that the two laws
//! can be laid side by side.
//!
//! # What
//!
//! In plane shear without gravity at pressure P and shear rate γ̇ (section "Without
//! gravity"), in granshear's units (D = g = ρ = 1, ρ the grain density), eqs. (tzzbis)
//! and (txz) read P = μN(φ)γ̇² + F(φ) and S = μT(φ)γ̇² + μ(φ)P. With I² = γ̇²/P, exactly,
//!
//! $$ \mu_N(\phi)\\, I^2 = 1 - \frac{F(\phi)}{P}, \qquad
//!    \mu_{\rm eff} = \frac{S}{P} = \mu(\phi) + \mu_T(\phi)\\, I^2 . $$
//!
//! The first fixes φ(I, P), the second gives μ_eff. [`plane_effective_friction`] solves the
//! first by Brent in u = φM − φ for any [`Closure`].
//!
//! **Largest I.** As φ → φm (F(φm) = 0 for the closures of this crate) the first equation
//! gives I_max² = (1 − F(φm)/P)/μN(φm), i.e. I_max = μN(φm)^{−1/2} independent of P: no
//! dense state carries a larger I ([`max_inertial_number`]). There
//! μ_eff → μ(φm) + μT(φm)/μN(φm).
//!
//! **Small I.** As I → 0, φ → φ0(P), the static compaction F(φ0) = P. With
//! φ = φ0 + φ1 I² + O(I⁴), the first equation gives φ1 = −P μN(φ0)/F′(φ0), and
//!
//! $$ \mu_{\rm eff} - \mu(\phi_0) = c(P)\\, I^2 + O(I^4), \qquad
//!    c(P) = \mu_T(\phi_0) - \mu^{\prime}(\phi_0)\\,\frac{P\\,\mu_N(\phi_0)}{F^{\prime}(\phi_0)} $$
//!
//! ([`low_inertia_law`]): exponent 2, against exponent 1 for μ(I), μ − μs ≈ (Δμ/I0) I.
//! For the paper's closure (eq. eq:FmuT, μ′ = 0) φ0 = φM − Δe^{−P/F0} and
//! c(P) = μT0 e^{2P/F0}: the law depends on P/F0 (μ(I) does not), and steeply.
//!
//! **The paper's closure in closed form.** With t = u/Δ and r = μN/μT constant, the two
//! equations give μ_eff − μ = (1 + (F0/P) ln t)/r and I² = t² (μ_eff − μ)/μT0, hence the
//! explicit inverse ([`paper_inertial_number`])
//!
//! $$ I(\mu_{\rm eff}) = \sqrt{\frac{\mu_{\rm eff} - \mu}{\mu_{T0}}}\\;
//!    \exp\\!\Big(\frac{P}{F_0}\big(r(\mu_{\rm eff} - \mu) - 1\big)\Big),
//!    \qquad \mu < \mu_{\rm eff} < \mu + \frac{\mu_T}{\mu_N}. $$
//!
//! μ_eff climbs from μ at I = 0 to μ + μT/μN at I_max = (r μT0)^{−1/2}, the two angles of
//! the free-surface flows: μ ↔ μs (tanθmin) and μ + μT/μN ↔ μ2 (tanθmax). μ(I) reaches μ2
//! only as I → ∞, the paper's law at a finite I. [`calibrated_params`] sets μ = μs and
//! μN/μT = 1/(μ2 − μs); with the glass-bead values θmin = 20.9°, θmax = 32.76° (μN/μT =
//! 3.82), against the paper's θmin = 19.80°, θmax = 29.80° (μ = 0.36, μN/μT = 4.7).
//!
//! # How tested
//!
//! `tests/mu_i.rs` compares [`plane_effective_friction`] with the mpmath root of the
//! defining equation (`tools/reference/mu_i.py`, `findroot` at 40 digits, not the
//! closed-form inverse) and checks [`paper_inertial_number`] ∘ μ_eff = I;
//! `tests/properties/mu_i.rs` checks μ < μ_eff < μ + μT/μN and the measured exponent 2 of
//! the small-I law. Self-contained (it uses only `model` and `numeric::roots`) so that it
//! can move with the other flow solvers.

use crate::error::{check, Error, Range, Result};
use crate::model::mu_i::MuIParams;
use crate::model::{Closure, Compaction, Params};
use crate::numeric::roots::Brent;

/// A dense plane-shear state at inertial number I and pressure P.
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::friction_law};
/// let closure = PaperClosure::new(Params::default())?;
/// let state = friction_law::plane_effective_friction(&closure, 0.1, 2.0)?;
/// assert!(state.friction > 0.36 && state.friction < 0.36 + 1.0 / 4.7);
/// assert!(state.compaction.phi > 0.5 && state.compaction.phi < 0.65);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionState {
    /// μ_eff = S/P = μ(φ) + μT(φ) I².
    pub friction: f64,
    /// φ, with its gap u = φM − φ, the root of μN I² = 1 − F/P.
    pub compaction: Compaction,
    /// A bound on the error of the gap u (Brent's final bracket).
    pub gap_error_estimate: f64,
    /// Closure evaluations of the root search.
    pub evaluations: u32,
}

/// The largest inertial number of a dense state at pressure P,
/// I_max = ((1 − F(φm)/P)/μN(φm))^{1/2} (= μN(φm)^{−1/2} when F(φm) = 0). Needs P > 0.
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::friction_law};
/// let closure = PaperClosure::new(Params::default())?;
/// let i_max = friction_law::max_inertial_number(&closure, 3.0)?;
/// assert!((i_max - 1.0 / 4.7f64.sqrt()).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn max_inertial_number<C: Closure + ?Sized>(closure: &C, pressure: f64) -> Result<f64> {
    check("p", pressure, Range::open(0.0, f64::INFINITY), "")?;
    let loosest = closure.at_gap(closure.phi_max() - closure.phi_m());
    let slack = 1.0 - closure.contact_stress(loosest) / pressure;
    if slack <= 0.0 {
        return Err(Error::NoSolution(format!(
            "p = {pressure} is not above F(phi_m) = {}: no dense state",
            closure.contact_stress(loosest)
        )));
    }
    Ok((slack / closure.normal_coefficient(loosest)).sqrt())
}

/// The dense state of plane shear at inertial number 0 ≤ I < I_max and pressure P > 0:
/// φ from μN(φ) I² = 1 − F(φ)/P by Brent in u = φM − φ, then
/// μ_eff = μ(φ) + μT(φ) I² (taken as (I μT^{−1/2})², which cannot overflow).
///
/// The bracket is [u_low, Δ]: the residual μN I² + F/P − 1 is negative at φm (I < I_max)
/// and u_low is the first of Δ/2, Δ/4, … at which it is positive. A closure with several
/// roots gets the densest one found this way bracketed, not necessarily the only one.
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::friction_law};
/// let closure = PaperClosure::new(Params::default())?;
/// let at_rest = friction_law::plane_effective_friction(&closure, 0.0, 2.0)?;
/// assert!((at_rest.friction - 0.36).abs() < 1e-15);               // μ at I = 0
/// assert!((at_rest.compaction.gap - 0.15 * (-2.0f64).exp()).abs() < 1e-16); // F(φ0) = P
/// assert!(friction_law::plane_effective_friction(&closure, 0.5, 2.0).is_err()); // > I_max
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn plane_effective_friction<C: Closure + ?Sized>(
    closure: &C,
    inertial_number: f64,
    pressure: f64,
) -> Result<FrictionState> {
    let i_max = max_inertial_number(closure, pressure)?;
    let i = check(
        "inertial_number",
        inertial_number,
        Range::closed_open(0.0, i_max),
        "[0, I_max): beyond, no dense state",
    )?;
    let residual = |u: f64| {
        let c = closure.at_gap(u);
        closure.normal_coefficient(c) * i * i + closure.contact_stress(c) / pressure - 1.0
    };
    let delta = closure.phi_max() - closure.phi_m();
    let mut low = 0.5 * delta;
    let mut evaluations = 0u32;
    loop {
        evaluations += 1;
        if residual(low) > 0.0 {
            break;
        }
        low *= 0.5;
        if low < f64::MIN_POSITIVE {
            return Err(Error::NoSolution(format!(
                "mu_N I^2 = 1 - F/P has no root with phi_max - phi >= {} (i = {i}, p = {pressure})",
                f64::MIN_POSITIVE
            )));
        }
    }
    let high = if low == 0.5 * delta { delta } else { 2.0 * low };
    let root = Brent::default().find(residual, low, high)?;
    let c = closure.at_gap(root.value);
    let excess = i / closure.shear_mobility(c);
    Ok(FrictionState {
        friction: closure.friction(c) + excess * excess,
        compaction: c,
        gap_error_estimate: root.error_estimate,
        evaluations: evaluations + root.evaluations,
    })
}

/// The law as I → 0: μ_eff − μ(φ0) ≈ c(P) I^a.
///
/// ```
/// # use granshear::numeric::flows::friction_law::LowInertiaLaw;
/// let law = LowInertiaLaw { static_friction: 0.36, coefficient: 2.0, exponent: 2.0 };
/// assert!((law.friction(0.1) - 0.38).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowInertiaLaw {
    /// μ(φ0), the friction at I = 0 (φ0: F(φ0) = P).
    pub static_friction: f64,
    /// c(P) = μT(φ0) − μ′(φ0) P μN(φ0)/F′(φ0).
    pub coefficient: f64,
    /// a = 2.
    pub exponent: f64,
}

impl LowInertiaLaw {
    /// μ(φ0) + c(P) I^a.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::friction_law};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let law = friction_law::low_inertia_law(&closure, 1.0)?;
    /// let exact = friction_law::plane_effective_friction(&closure, 1e-4, 1.0)?.friction;
    /// assert!((law.friction(1e-4) - exact).abs() < 1e-12);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn friction(&self, inertial_number: f64) -> f64 {
        self.static_friction + self.coefficient * inertial_number.powf(self.exponent)
    }
}

/// The small-I law of the module docs: φ0 from F(φ0) = P (the state at I = 0), then
/// c(P) = μT(φ0) − μ′(φ0) P μN(φ0)/F′(φ0) and the exponent 2.
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::friction_law};
/// let closure = PaperClosure::new(Params::default())?;
/// let law = friction_law::low_inertia_law(&closure, 2.0)?;
/// assert!((law.coefficient / 4f64.exp() - 1.0).abs() < 1e-14); // μT0 e^{2P/F0}
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn low_inertia_law<C: Closure + ?Sized>(closure: &C, pressure: f64) -> Result<LowInertiaLaw> {
    let rest = plane_effective_friction(closure, 0.0, pressure)?;
    let c = rest.compaction;
    let mobility = closure.shear_mobility(c);
    let slope_term = closure.friction_slope(c) * pressure * closure.normal_coefficient(c)
        / closure.contact_stress_slope(c);
    Ok(LowInertiaLaw {
        static_friction: closure.friction(c),
        coefficient: 1.0 / (mobility * mobility) - slope_term,
        exponent: 2.0,
    })
}

/// The explicit inverse for the paper's closure (module docs):
/// I = ((μ_eff − μ)/μT0)^{1/2} exp((P/F0)((μN/μT)(μ_eff − μ) − 1)), for
/// μ ≤ μ_eff < μ + μT/μN and P > 0.
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::friction_law};
/// let p = Params::default();
/// let state = friction_law::plane_effective_friction(&PaperClosure::new(p)?, 0.2, 1.5)?;
/// let i = friction_law::paper_inertial_number(&p, state.friction, 1.5)?;
/// assert!((i - 0.2).abs() < 1e-14);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn paper_inertial_number(params: &Params, friction: f64, pressure: f64) -> Result<f64> {
    params.validate()?;
    check("p", pressure, Range::open(0.0, f64::INFINITY), "")?;
    let top = params.mu + 1.0 / params.dilatancy;
    check("friction", friction, Range::closed_open(params.mu, top), "[mu, mu + mu_T/mu_N)")?;
    let excess = friction - params.mu;
    let log_t = pressure / params.f0 * (params.dilatancy * excess - 1.0);
    Ok((excess / params.mu_t0).sqrt() * log_t.exp())
}

/// The paper's parameters calibrated to a μ(I) set on the two angles of the free-surface
/// flows: μ = μs (θmin = θ1) and μN/μT = 1/(μ2 − μs) (θmax = θ2); φm, φM, F0, μT0 from
/// `base`.
///
/// ```
/// use granshear::{Params, model::mu_i::MuIParams, numeric::flows::friction_law};
/// let glass = MuIParams::default();
/// let p = friction_law::calibrated_params(&Params::default(), &glass)?;
/// assert!(((p.mu + 1.0 / p.dilatancy).atan().to_degrees() - 32.76).abs() < 1e-12);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn calibrated_params(base: &Params, mu_i: &MuIParams) -> Result<Params> {
    mu_i.validate()?;
    let p = Params { mu: mu_i.mu_s, dilatancy: 1.0 / mu_i.friction_span(), ..*base };
    p.validate()?;
    Ok(p)
}
