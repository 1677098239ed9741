//! Every named quantity of the model, one row each ([`Quantity`]), and what evaluating one
//! gives ([`Evaluation`]).
//!
//! The `quantities!` macro turns the table into the enum and its lookups (name, inputs,
//! unit, summary, whether the paper's closure gives it in closed form), so that a quantity
//! is one row. Which flow computes it is the flow's business: each flow's
//! [`FlowSpec`](super::spec::FlowSpec) lists its quantities, and [`Quantity::flow`] finds it
//! in the registry [`crate::flows::ALL`]. Tested by the doctests, `tests/registry.rs` and
//! every test that evaluates a quantity by name.

use super::estimate::Estimate;
use crate::error::{Error, Result};
use crate::model::inputs::{Input, Inputs, Unit};
use serde::Serialize;

/// The result of one evaluation.
///
/// ```
/// use granshear::{Params, eval::{evaluate, Inputs, Quantity}};
/// let r = evaluate(Quantity::ThetaMin, &Params::default(), &Inputs::default())?;
/// assert_eq!(r.method, "closed form: tan(theta_min) = mu");
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// The value (radians for angles), or `None` where the quantity does not exist for
    /// these inputs (e.g. no localization depth when the shear does not localize).
    pub value: Option<f64>,
    /// How it was computed (closed form and equation, or numeric method).
    pub method: &'static str,
    /// An estimate of the absolute error, where the method gives one. Closed forms in
    /// floating point give none; their measured error is in docs/accuracy.md.
    pub error_estimate: Option<f64>,
    /// Validity warnings (e.g. a compaction outside the dense range).
    pub warnings: Vec<String>,
}

impl Evaluation {
    /// A closed-form value: no error estimate, no warning.
    pub fn closed_form(value: f64, method: &'static str) -> Self {
        Evaluation { value: Some(value), method, error_estimate: None, warnings: Vec::new() }
    }

    /// A value with its error estimate and no warning.
    pub fn solved(value: f64, error_estimate: f64, method: &'static str) -> Self {
        Evaluation { value: Some(value), method, error_estimate: Some(error_estimate), warnings: Vec::new() }
    }

    /// A problem type's [`Estimate`], warning when its method fell short of its tolerance.
    pub fn estimated(estimate: Estimate, method: &'static str) -> Self {
        let mut warnings = Vec::new();
        if !estimate.converged {
            warnings.push(format!(
                "quadrature did not reach its tolerance after {} evaluations",
                estimate.evaluations
            ));
        }
        if estimate.value == 0.0 && estimate.error_estimate.is_some_and(|e| e > 0.0) {
            // A deep-layer value below what a double carries (see FreeSurface::velocity_at_depth).
            warnings.push(format!(
                "underflow: the value is below {:e}, given as 0",
                estimate.error_estimate.unwrap_or_default()
            ));
        }
        Evaluation { value: Some(estimate.value), method, error_estimate: estimate.error_estimate, warnings }
    }
}

/// Turns the quantity table into [`Quantity`] and its lookups. A row is
/// `Variant = "cli-name", [inputs], Unit, PATHS, "summary";` where PATHS says how its flow
/// computes it: `closed` in closed form only (the paper's closure, or the flow's own model),
/// `general` on the general path only (for any closure), `both` either way.
macro_rules! quantities {
    ($( $variant:ident = $name:literal, [$($input:ident),*], $unit:ident, $form:ident, $summary:literal; )*) => {
        /// A named quantity of the model.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Quantity {
            $( #[doc = $summary] $variant, )*
        }

        impl Quantity {
            /// Every quantity, in the order of docs/quantities.md.
            pub const ALL: &'static [Quantity] = &[$(Quantity::$variant),*];

            /// The CLI name (`heap-thickness`, …).
            ///
            /// ```
            /// assert_eq!(granshear::eval::Quantity::HeapFlux.name(), "heap-flux");
            /// ```
            pub fn name(self) -> &'static str {
                match self { $(Quantity::$variant => $name,)* }
            }

            /// The inputs it needs.
            ///
            /// ```
            /// use granshear::eval::{Input, Quantity};
            /// assert_eq!(Quantity::HeapPhi.inputs(), &[Input::Theta, Input::Z]);
            /// ```
            pub fn inputs(self) -> &'static [Input] {
                match self { $(Quantity::$variant => &[$(Input::$input),*],)* }
            }

            /// The unit of its value (an angle is radians in the library, degrees in the CLI).
            ///
            /// ```
            /// use granshear::eval::{Quantity, Unit};
            /// assert_eq!(Quantity::HeapFlux.unit(), Unit::Flux);
            /// assert_eq!(Quantity::PlaneShearRate.unit().cli(), "√(g/D)");
            /// ```
            pub fn unit(self) -> Unit {
                match self { $(Quantity::$variant => Unit::$unit,)* }
            }

            /// One line saying what it is.
            ///
            /// ```
            /// assert!(granshear::eval::Quantity::HeapThickness.summary().contains("ltetha"));
            /// ```
            pub fn summary(self) -> &'static str {
                match self { $(Quantity::$variant => $summary,)* }
            }

            /// Whether the paper's closure (or the flow's own model) gives it in closed form;
            /// else only the general path does.
            ///
            /// ```
            /// use granshear::eval::Quantity;
            /// assert!(Quantity::HeapFlux.has_closed_form() && !Quantity::PlateFlux.has_closed_form());
            /// ```
            pub fn has_closed_form(self) -> bool {
                match self { $(Quantity::$variant => quantities!(@closed $form),)* }
            }

            /// Whether its flow computes it on the general path, for any closure (else only
            /// the closed form of the paper's closure or of the flow's own model gives it).
            ///
            /// ```
            /// use granshear::eval::Quantity;
            /// assert!(Quantity::HeapFlux.has_general_path() && !Quantity::HeapThickness.has_general_path());
            /// ```
            pub fn has_general_path(self) -> bool {
                match self { $(Quantity::$variant => quantities!(@general $form),)* }
            }
        }
    };
    (@closed closed) => { true };
    (@closed both) => { true };
    (@closed general) => { false };
    (@general closed) => { false };
    (@general both) => { true };
    (@general general) => { true };
}

quantities! {
    ThetaMin = "theta-min", [], Angle, both, "θmin = atan μ, the lowest flowing angle";
    ThetaMax = "theta-max", [], Angle, both, "θmax = atan(μ + μT/μN), the highest stationary angle";
    HeapThickness = "heap-thickness", [Theta], Length, closed, "L(θ), thickness of the flowing layer (eq. ltetha)";
    HeapPhi = "heap-phi", [Theta, Z], One, both, "φ_heap(z), compaction at depth z (eq. plog)";
    HeapVelocityFit = "heap-velocity-fit", [Theta, Z], One, closed, "V/V(0) by the paper's fit (eq. vsimpl)";
    HeapVelocityCoefficient = "heap-velocity-coefficient", [], One, closed, "∫(F/μT)^½ F′ dφ/φ with F0 = μT0 = 1 (eq. vheap), exact series";
    HeapFluxCoefficient = "heap-flux-coefficient", [], One, closed, "∫(F³/μT)^½ F′ dφ/φ with F0 = μT0 = 1 (eq. qheap), exact series";
    HeapSurfaceVelocity = "heap-surface-velocity", [Theta], Velocity, both, "V_heap(0), free-surface velocity (eq. vheap)";
    HeapFlux = "heap-flux", [Theta], Flux, both, "Q_heap, grain volume flux (eq. qheap)";
    HeapVelocity = "heap-velocity", [Theta, Z], Velocity, general, "V_heap(z), exact velocity at depth z (eq. vprof)";
    PlateFluxSmallH = "plate-flux-small-h", [Theta, H, Vs], Flux, closed, "Q_plate for h/L ≲ 0.2 (eq. qsimp)";
    PlateFlux = "plate-flux", [Theta, H, Vs], Flux, general, "Q_plate, exact flux of a core layer h (eq. qplate)";
    PlateSlidingAngle = "plate-sliding-angle", [Theta, Q], Angle, general, "α with Q_heap(θ + α) = Q (immature sliding)";
    PlanePressure = "plane-pressure", [Phi0, S], Stress, closed, "P(S), plate pressure without gravity";
    PlaneShearRate = "plane-shear-rate", [Phi0, S], ShearRate, closed, "dV/dz, uniform shear rate without gravity (0 at rest)";
    PlaneFriction = "plane-friction", [Phi0, S], One, closed, "S/P, effective friction without gravity";
    GravityStaticLength = "gravity-static-length", [], Length, closed, "L0 = F0/φM, static compaction length";
    GravityMovingLength = "gravity-moving-length", [], Length, closed, "L = L0/(1 + μ μN/μT), moving compaction length";
    GravityPhiStar = "gravity-phi-star", [S], One, both, "φ* with S = μF(φ*)";
    GravityStaticPhi = "gravity-static-phi", [Phi0, Z], One, closed, "φ0(z), static profile through φ0(0)";
    GravityMovingPhi = "gravity-moving-phi", [PhiTop, Z], One, closed, "φ(z), moving profile through φ(0)";
    GravityPhiTopUniform = "gravity-phi-top-uniform", [H, Phi0], One, closed, "φ(0) by mass conservation if the whole layer moves (closed form)";
    GravityPhiTop = "gravity-phi-top", [H, Phi0, S], One, both, "φ(0) by mass conservation, with localization";
    GravityPhiBottom = "gravity-phi-bottom", [H, Phi0, S], One, both, "φ(h) at the lower plate, with localization";
    GravityLocalizationDepth = "gravity-localization-depth", [H, Phi0, S], Length, both, "depth where the shear stops (null if none)";
    GravityVelocityDrop = "gravity-velocity-drop", [H, Phi0, S], Velocity, general, "V(0) − V(h)";
    ChutePhiStar = "chute-phi-star", [P], One, both, "φ*, plug compaction, P = F(φ*)";
    ChutePlugHalfWidth = "chute-plug-half-width", [P], Length, both, "z* = μF(φ*)/φ*, plug half-width";
    ChuteLayerLength = "chute-layer-length", [], Length, closed, "L* = μT F0/(μN φM), shear-layer length";
    ChuteLayerWidth = "chute-layer-width", [P, PhiW], Length, both, "zw − z*, shear-layer width from φw";
    ChutePhi = "chute-phi", [P, Z], One, closed, "φ(z) from the mid-plane (eq. eq:phic)";
    ChuteVelocityFit = "chute-velocity-fit", [P, PhiW, Z], One, closed, "(V − Vw)/(Vplug − Vw) by the paper's fit (eq. eq:fit)";
    ChuteVelocityJump = "chute-velocity-jump", [P, PhiW], Velocity, general, "Vplug − Vw across the shear layer";
    PlaneEffectiveFriction = "plane-effective-friction", [InertialNumber, P], One, general, "μ_eff = S/P = μ + μT I², μN I² = 1 − F/P (eqs. tzzbis, txz), any closure";
    PlaneEffectiveCompaction = "plane-effective-compaction", [InertialNumber, P], One, general, "φ with μN(φ) I² = 1 − F(φ)/P (eq. tzzbis), any closure";
    PlaneMaxInertialNumber = "plane-max-inertial-number", [P], One, general, "I_max = ((1 − F(φm)/P)/μN(φm))^½, largest I of a dense state (eq. tzzbis)";
    MuIPlateVelocity = "mui-plate-velocity", [Theta, H, Z], Velocity, closed, "μ(I) V(z) = ⅔ I_θ √(φ cosθ)(h^{3/2} − z^{3/2}), rough incline (Jop, Forterre & Pouliquen 2006)";
    MuIPlateSurfaceVelocity = "mui-plate-surface-velocity", [Theta, H], Velocity, closed, "μ(I) V(0) on a rough incline (Jop et al. 2006; checked against Basilisk bagnold_periodic.c)";
    MuIPlateFlux = "mui-plate-flux", [Theta, H], Flux, closed, "μ(I) Q = ⅖ φ I_θ √(φ cosθ) h^{5/2}, rough incline (Jop et al. 2006)";
    MuIPlaneShearRate = "mui-plane-shear-rate", [S, P], ShearRate, closed, "μ(I) γ̇ = I√P with μ(I) = S/P, plane shear (0 at rest; Jop et al. 2006)";
    MuIPlaneFriction = "mui-plane-friction", [S, P], One, closed, "μ(I) = S/P of a stationary plane shear, S < μ2 P (Jop et al. 2006)";
    MuIChutePlugHalfWidth = "mui-chute-plug-half-width", [P, HalfWidth], Length, closed, "μ(I) x* = μs P/φ, plug half-width of a vertical chute (plane Basilisk bagnoldtube.c)";
    MuIChuteLayerWidth = "mui-chute-layer-width", [P, HalfWidth], Length, closed, "μ(I) W − x*, sheared-layer width of a vertical chute (plane bagnoldtube.c)";
    MuIChutePlugVelocity = "mui-chute-plug-velocity", [P, HalfWidth], Velocity, closed, "μ(I) V_plug − Vw = I0 √P L J(0, s_w), vertical chute (plane bagnoldtube.c)";
    MuIHeapSurfaceVelocity = "mui-heap-surface-velocity", [Theta], Velocity, closed, "μ(I) heap: 0 at rest (tanθ ≤ μs), else no localized stationary state (an error)";
    NgfPlateVelocity = "ngf-plate-velocity", [Theta, H, Z], Velocity, closed, "NGF V(z) on a rough incline (Kamrin & Koval 2012; steady: erfcx/Dawson closed form, dynamic: BVP)";
    NgfPlateSurfaceVelocity = "ngf-plate-surface-velocity", [Theta, H], Velocity, closed, "NGF V(0) on a rough incline; → μ(I)'s Bagnold V(0)·(1 − (3/2)ξ/h) as h/ξ → ∞";
    NgfPlateFlux = "ngf-plate-flux", [Theta, H], Flux, closed, "NGF Q = ∫ φ V dz on a rough incline (Kamrin & Koval 2012)";
    NgfHStop = "ngf-h-stop", [Theta], Length, closed, "NGF h_stop = (π/2) ξ(tanθ), onset of the dynamic form on a rough incline (Henann & Kamrin 2013, our ξ)";
    NgfGravityVelocityDrop = "ngf-gravity-velocity-drop", [H, S, P], Velocity, closed, "NGF V(0) − V(h), plane shear with gravity under the upper plate's pressure P (Kamrin & Koval 2012; creeps below z_y)";
    NgfGravityYieldDepth = "ngf-gravity-yield-depth", [H, S, P], Length, closed, "NGF z_y = (S/μs − P)/φ where μ = S/(P + φz) = μs (null if μ > μs throughout)";
    NgfGravityCreepLength = "ngf-gravity-creep-length", [H, S, P, Z], Length, closed, "NGF −γ̇/γ̇′ at a depth z below z_y: the creep tail's local decay length (→ ξ(μ) deep down)";
    NgfChutePlugVelocity = "ngf-chute-plug-velocity", [P, HalfWidth], Velocity, closed, "NGF V_plug − Vw, vertical chute between walls at ±W (Kamrin & Koval 2012)";
    NgfChuteLayerWidth = "ngf-chute-layer-width", [P, HalfWidth], Length, closed, "NGF wall-layer width: from the wall to where V − Vw is 99 % of V_plug − Vw";
    DataHStop = "data-h-stop", [Theta], Length, closed, "h_stop(θ) of glass beads, θ1 = 20.9°, θ2 = 32.76°, A = 1.65 (Pouliquen 1999; Forterre & Pouliquen 2003)";
    DataFlowRuleVelocity = "data-flow-rule-velocity", [Theta, H], Velocity, closed, "ū = β (h/h_stop) √(g h cosθ), β = 0.136 (Pouliquen 1999; Forterre & Pouliquen 2003)";
}

impl Quantity {
    /// Whether its value is an angle (radians in the library, degrees in the CLI).
    ///
    /// ```
    /// assert!(granshear::eval::Quantity::ThetaMax.is_angle());
    /// ```
    pub fn is_angle(self) -> bool {
        self.unit() == Unit::Angle
    }

    /// The quantity of a CLI name.
    ///
    /// ```
    /// use granshear::eval::Quantity;
    /// assert_eq!(Quantity::from_name("theta-max")?, Quantity::ThetaMax);
    /// assert!(Quantity::from_name("theta-mux").is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn from_name(name: &str) -> Result<Quantity> {
        Quantity::ALL.iter().copied().find(|q| q.name() == name).ok_or_else(|| Error::UnknownQuantity {
            name: name.to_string(),
            known: Quantity::ALL.iter().map(|q| q.name()).collect::<Vec<_>>().join(", "),
        })
    }
}

/// An [`Error::UnusedInput`] naming every input given that `reads` does not contain.
///
/// ```
/// use granshear::{Error, eval::{refuse_unused, Input, Inputs}};
/// let inputs = Inputs { theta: Some(0.4), p: Some(3.0), z: Some(9.0), ..Inputs::default() };
/// let err = refuse_unused("heap-thickness", &inputs, &[Input::Theta]).unwrap_err();
/// assert!(matches!(err, Error::UnusedInput { ref unused, .. } if unused == &["z", "p"]));
/// ```
pub fn refuse_unused(consumer: &str, inputs: &Inputs, reads: &[Input]) -> Result<()> {
    // The consumer's name is copied only for an error: eval calls this on every evaluation.
    let unused: Vec<&'static str> =
        inputs.given().filter(|(i, _)| !reads.contains(i)).map(|(i, _)| i.name()).collect();
    if unused.is_empty() {
        return Ok(());
    }
    let names: Vec<&str> = reads.iter().map(|i| i.name()).collect();
    let reads = if names.is_empty() { "nothing".to_string() } else { names.join(", ") };
    Err(Error::UnusedInput { consumer: consumer.to_string(), unused, reads })
}
