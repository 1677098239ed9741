//! Every quantity of the model by name: what `granshear eval QUANTITY` computes.
//!
//! [`Quantity::ALL`] lists them with the inputs each needs; [`evaluate`] computes one from
//! [`Params`] and [`Inputs`] and returns an [`Evaluation`] that says how it was computed.
//! Angles are radians here (the CLI converts from and to degrees).
//!
//! ```
//! use granshear::{Params, eval::{evaluate, Inputs, Quantity}};
//! let q = Quantity::from_name("heap-thickness")?;
//! let inputs = Inputs { theta: Some(25f64.to_radians()), ..Inputs::default() };
//! let result = evaluate(q, &Params::default(), &inputs)?;
//! assert!(result.value.unwrap() > 1.0);
//! # Ok::<(), granshear::Error>(())
//! ```

use crate::analytic::{chute, gravity, heap};
use crate::error::{Error, Result};
use crate::flows::chute::{plug_half_width_estimate, ChuteFlow};
use crate::flows::gravity::{GravityFlow, GravitySolution};
use crate::flows::heap::HeapFlow;
use crate::flows::plane::PlaneFlow;
use crate::flows::plate::PlateFlow;
use crate::flows::Estimate;
use crate::model::mu_i::MuIParams;
use crate::model::Params;
use crate::model::ShearState;
use crate::model::{Closure, ClosureSpec, PaperClosure};
use crate::numeric::chute::ChuteSolver;
use crate::numeric::free_surface::{sliding_angle, FreeSurface};
use crate::numeric::gravity as general_gravity;
use serde::Serialize;

pub use crate::model::inputs::{Input, Inputs, Unit};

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
    /// floating point give none; their measured error is in the README's table.
    pub error_estimate: Option<f64>,
    /// Validity warnings (e.g. a compaction outside the dense range).
    pub warnings: Vec<String>,
}

impl Evaluation {
    fn closed_form(value: f64, method: &'static str) -> Self {
        Evaluation { value: Some(value), method, error_estimate: None, warnings: Vec::new() }
    }

    /// A problem type's [`Estimate`], warning when its method fell short of its tolerance.
    fn estimated(estimate: Estimate, method: &'static str) -> Self {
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

    /// φ(0), φ(h), the localization depth or the velocity drop of a solved gravity layer,
    /// with its warnings and the note that a layer at rest did not move.
    fn gravity(quantity: Quantity, solution: GravitySolution, method: &'static str) -> Self {
        let mut warnings = solution.warnings;
        if solution.state == ShearState::Static {
            warnings.push("S <= mu F(phi0(0)): the whole layer is at rest".to_string());
        }
        let estimate = match quantity {
            Quantity::GravityPhiTop => Some(solution.phi_top),
            Quantity::GravityPhiBottom => Some(solution.phi_bottom),
            Quantity::GravityLocalizationDepth => solution.localization_depth,
            _ => solution.velocity_drop,
        };
        Evaluation {
            value: estimate.map(|e| e.value),
            method,
            error_estimate: estimate.and_then(|e| e.error_estimate),
            warnings,
        }
    }
}

/// The closed form of a problem built for the paper's closure (always there).
fn paper<T>(closed: Option<T>) -> Result<T> {
    closed.ok_or_else(|| Error::Unavailable {
        quantity: "closed form".to_string(),
        reason: "the closure is not the paper's".to_string(),
    })
}

macro_rules! quantities {
    ($( $variant:ident = $name:literal, [$($input:ident),*], $unit:ident, $summary:literal; )*) => {
        /// A named quantity of the model.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Quantity {
            $( #[doc = $summary] $variant, )*
        }

        impl Quantity {
            /// Every quantity, in the order of the README's table.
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

            /// Whether its value is an angle (radians in the library, degrees in the CLI).
            ///
            /// ```
            /// assert!(granshear::eval::Quantity::ThetaMax.is_angle());
            /// ```
            pub fn is_angle(self) -> bool {
                self.unit() == Unit::Angle
            }

            /// One line saying what it is.
            ///
            /// ```
            /// assert!(granshear::eval::Quantity::HeapThickness.summary().contains("ltetha"));
            /// ```
            pub fn summary(self) -> &'static str {
                match self { $(Quantity::$variant => $summary,)* }
            }
        }
    };
}

quantities! {
    ThetaMin = "theta-min", [], Angle, "θmin = atan μ, the lowest flowing angle";
    ThetaMax = "theta-max", [], Angle, "θmax = atan(μ + μT/μN), the highest stationary angle";
    HeapThickness = "heap-thickness", [Theta], Length, "L(θ), thickness of the flowing layer (eq. ltetha)";
    HeapPhi = "heap-phi", [Theta, Z], One, "φ_heap(z), compaction at depth z (eq. plog)";
    HeapVelocityFit = "heap-velocity-fit", [Theta, Z], One, "V/V(0) by the paper's fit (eq. vsimpl)";
    HeapVelocityCoefficient = "heap-velocity-coefficient", [], One, "∫(F/μT)^½ F′ dφ/φ with F0 = μT0 = 1 (eq. vheap), exact series";
    HeapFluxCoefficient = "heap-flux-coefficient", [], One, "∫(F³/μT)^½ F′ dφ/φ with F0 = μT0 = 1 (eq. qheap), exact series";
    HeapSurfaceVelocity = "heap-surface-velocity", [Theta], Velocity, "V_heap(0), free-surface velocity (eq. vheap)";
    HeapFlux = "heap-flux", [Theta], Flux, "Q_heap, grain volume flux (eq. qheap)";
    HeapVelocity = "heap-velocity", [Theta, Z], Velocity, "V_heap(z), exact velocity at depth z (eq. vprof)";
    PlateFluxSmallH = "plate-flux-small-h", [Theta, H, Vs], Flux, "Q_plate for h/L ≲ 0.2 (eq. qsimp)";
    PlateFlux = "plate-flux", [Theta, H, Vs], Flux, "Q_plate, exact flux of a core layer h (eq. qplate)";
    PlateSlidingAngle = "plate-sliding-angle", [Theta, Q], Angle, "α with Q_heap(θ + α) = Q (immature sliding)";
    PlanePressure = "plane-pressure", [Phi0, S], Stress, "P(S), plate pressure without gravity";
    PlaneShearRate = "plane-shear-rate", [Phi0, S], ShearRate, "dV/dz, uniform shear rate without gravity (0 at rest)";
    PlaneFriction = "plane-friction", [Phi0, S], One, "S/P, effective friction without gravity";
    GravityStaticLength = "gravity-static-length", [], Length, "L0 = F0/φM, static compaction length";
    GravityMovingLength = "gravity-moving-length", [], Length, "L = L0/(1 + μ μN/μT), moving compaction length";
    GravityPhiStar = "gravity-phi-star", [S], One, "φ* with S = μF(φ*)";
    GravityStaticPhi = "gravity-static-phi", [Phi0, Z], One, "φ0(z), static profile through φ0(0)";
    GravityMovingPhi = "gravity-moving-phi", [PhiTop, Z], One, "φ(z), moving profile through φ(0)";
    GravityPhiTopUniform = "gravity-phi-top-uniform", [H, Phi0], One, "φ(0) by mass conservation if the whole layer moves (closed form)";
    GravityPhiTop = "gravity-phi-top", [H, Phi0, S], One, "φ(0) by mass conservation, with localization";
    GravityPhiBottom = "gravity-phi-bottom", [H, Phi0, S], One, "φ(h) at the lower plate, with localization";
    GravityLocalizationDepth = "gravity-localization-depth", [H, Phi0, S], Length, "depth where the shear stops (null if none)";
    GravityVelocityDrop = "gravity-velocity-drop", [H, Phi0, S], Velocity, "V(0) − V(h)";
    ChutePhiStar = "chute-phi-star", [P], One, "φ*, plug compaction, P = F(φ*)";
    ChutePlugHalfWidth = "chute-plug-half-width", [P], Length, "z* = μF(φ*)/φ*, plug half-width";
    ChuteLayerLength = "chute-layer-length", [], Length, "L* = μT F0/(μN φM), shear-layer length";
    ChuteLayerWidth = "chute-layer-width", [P, PhiW], Length, "zw − z*, shear-layer width from φw";
    ChutePhi = "chute-phi", [P, Z], One, "φ(z) from the mid-plane (eq. eq:phic)";
    ChuteVelocityFit = "chute-velocity-fit", [P, PhiW, Z], One, "(V − Vw)/(Vplug − Vw) by the paper's fit (eq. eq:fit)";
    ChuteVelocityJump = "chute-velocity-jump", [P, PhiW], Velocity, "Vplug − Vw across the shear layer";
    PlaneEffectiveFriction = "plane-effective-friction", [InertialNumber, P], One, "μ_eff = S/P = μ + μT I², μN I² = 1 − F/P (eqs. tzzbis, txz), any closure";
    PlaneEffectiveCompaction = "plane-effective-compaction", [InertialNumber, P], One, "φ with μN(φ) I² = 1 − F(φ)/P (eq. tzzbis), any closure";
    PlaneMaxInertialNumber = "plane-max-inertial-number", [P], One, "I_max = ((1 − F(φm)/P)/μN(φm))^½, largest I of a dense state (eq. tzzbis)";
    MuIPlateVelocity = "mui-plate-velocity", [Theta, H, Z], Velocity, "μ(I) V(z) = ⅔ I_θ √(φ cosθ)(h^{3/2} − z^{3/2}), rough incline (Jop, Forterre & Pouliquen 2006)";
    MuIPlateSurfaceVelocity = "mui-plate-surface-velocity", [Theta, H], Velocity, "μ(I) V(0) on a rough incline (Jop et al. 2006; checked against Basilisk bagnold_periodic.c)";
    MuIPlateFlux = "mui-plate-flux", [Theta, H], Flux, "μ(I) Q = ⅖ φ I_θ √(φ cosθ) h^{5/2}, rough incline (Jop et al. 2006)";
    MuIPlaneShearRate = "mui-plane-shear-rate", [S, P], ShearRate, "μ(I) γ̇ = I√P with μ(I) = S/P, plane shear (0 at rest; Jop et al. 2006)";
    MuIPlaneFriction = "mui-plane-friction", [S, P], One, "μ(I) = S/P of a stationary plane shear, S < μ2 P (Jop et al. 2006)";
    MuIChutePlugHalfWidth = "mui-chute-plug-half-width", [P, HalfWidth], Length, "μ(I) x* = μs P/φ, plug half-width of a vertical chute (plane Basilisk bagnoldtube.c)";
    MuIChuteLayerWidth = "mui-chute-layer-width", [P, HalfWidth], Length, "μ(I) W − x*, sheared-layer width of a vertical chute (plane bagnoldtube.c)";
    MuIChutePlugVelocity = "mui-chute-plug-velocity", [P, HalfWidth], Velocity, "μ(I) V_plug − Vw = I0 √P L J(0, s_w), vertical chute (plane bagnoldtube.c)";
    MuIHeapSurfaceVelocity = "mui-heap-surface-velocity", [Theta], Velocity, "μ(I) heap: 0 at rest (tanθ ≤ μs), else no localized stationary state (an error)";
    DataHStop = "data-h-stop", [Theta], Length, "h_stop(θ) of glass beads, θ1 = 20.9°, θ2 = 32.76°, A = 1.65 (Pouliquen 1999; Forterre & Pouliquen 2003)";
    DataFlowRuleVelocity = "data-flow-rule-velocity", [Theta, H], Velocity, "ū = β (h/h_stop) √(g h cosθ), β = 0.136 (Pouliquen 1999; Forterre & Pouliquen 2003)";
}

/// Which model a quantity belongs to, and so which parameters it reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Rheology {
    /// The paper's model (its closure from [`Params`] and [`Options::closure`]).
    Paper,
    /// μ(I) rheology ([`Options::mu_i`]).
    MuI,
    /// A fit to glass-bead measurements: reads no parameter.
    Data,
}

impl Quantity {
    /// The model it belongs to.
    ///
    /// ```
    /// use granshear::eval::{Quantity, Rheology};
    /// assert_eq!(Quantity::MuIPlateFlux.rheology(), Rheology::MuI);
    /// assert_eq!(Quantity::PlaneEffectiveFriction.rheology(), Rheology::Paper);
    /// assert_eq!(Quantity::DataHStop.rheology(), Rheology::Data);
    /// ```
    pub fn rheology(self) -> Rheology {
        if self.name().starts_with("mui-") {
            Rheology::MuI
        } else if self.name().starts_with("data-") {
            Rheology::Data
        } else {
            Rheology::Paper
        }
    }
}

impl Quantity {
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

/// How to compute a quantity.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Method {
    /// The closed form of the paper's closure where there is one, else the general path.
    #[default]
    Analytic,
    /// The general numeric path (quadrature, roots, ODE) for any closure.
    Numeric,
}

/// The method and the closure of an evaluation.
///
/// The closure is [`Options::closure`]; the older [`Options::mu_loose`] still works and
/// means the same as `closure: ClosureSpec::LinearFriction { mu_loose }`. Given both, they
/// must agree (or `closure` be the default, the paper's, which `mu_loose` then overrides);
/// otherwise the evaluation is refused with [`Error::Conflict`].
///
/// ```
/// use granshear::{Params, Error, eval::{evaluate_with, Inputs, Method, Options, Quantity}};
/// use granshear::model::ClosureSpec;
/// let options = Options { method: Method::Numeric, mu_loose: Some(0.46), ..Options::default() };
/// assert_eq!(options.closure_spec()?, ClosureSpec::LinearFriction { mu_loose: 0.46 });
/// let both = Options { closure: ClosureSpec::LinearFriction { mu_loose: 0.5 }, ..options };
/// let inputs = Inputs { theta: Some(0.45), ..Inputs::default() };
/// let err = evaluate_with(Quantity::HeapFlux, &Params::default(), &inputs, &both).unwrap_err();
/// assert!(matches!(err, Error::Conflict { first: "closure", second: "mu_loose", .. }));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Options {
    /// Analytic (default) or numeric.
    pub method: Method,
    /// With `Some(μ(φm))`, the [`LinearFrictionClosure`](crate::model::LinearFrictionClosure)
    /// from μ(φm) to μ(φM) = `params.mu` instead of the paper's constant μ; every quantity
    /// then takes the general path. Kept for the CLI's `--mu-loose`; see [`Options::closure`].
    pub mu_loose: Option<f64>,
    /// The closure (default: the paper's). Any closure but the paper's takes the general
    /// path for every quantity.
    pub closure: ClosureSpec,
    /// The μ(I) parameters of the `mui-` quantities (default: Jop et al.'s glass beads).
    pub mu_i: MuIParams,
}

impl Options {
    /// The closure these options choose, from [`Options::closure`] and
    /// [`Options::mu_loose`]: `mu_loose` alone means the linear-friction closure; both
    /// given must name the same one.
    ///
    /// ```
    /// use granshear::{eval::Options, model::ClosureSpec};
    /// assert_eq!(Options::default().closure_spec()?, ClosureSpec::Paper);
    /// let same = ClosureSpec::LinearFriction { mu_loose: 0.4 };
    /// assert_eq!(Options { closure: same, mu_loose: Some(0.4), ..Options::default() }.closure_spec()?, same);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn closure_spec(&self) -> Result<ClosureSpec> {
        match (self.closure, self.mu_loose) {
            (spec, None) => Ok(spec),
            (ClosureSpec::Paper, Some(mu_loose)) => Ok(ClosureSpec::LinearFriction { mu_loose }),
            (ClosureSpec::LinearFriction { mu_loose: a }, Some(b)) if a == b => Ok(self.closure),
            (spec, Some(mu_loose)) => Err(Error::Conflict {
                first: "closure",
                second: "mu_loose",
                detail: format!(
                    "closure = {} ({spec:?}) and mu_loose = {mu_loose} choose different closures; give one",
                    spec.name()
                ),
            }),
        }
    }
}

impl Quantity {
    /// Whether the paper's closure gives it in closed form (else only the numeric path does).
    ///
    /// ```
    /// use granshear::eval::Quantity;
    /// assert!(Quantity::HeapFlux.has_closed_form() && !Quantity::PlateFlux.has_closed_form());
    /// ```
    pub fn has_closed_form(self) -> bool {
        !matches!(
            self,
            Quantity::HeapVelocity
                | Quantity::PlateFlux
                | Quantity::PlateSlidingAngle
                | Quantity::GravityVelocityDrop
                | Quantity::ChuteVelocityJump
                | Quantity::PlaneEffectiveFriction
                | Quantity::PlaneEffectiveCompaction
                | Quantity::PlaneMaxInertialNumber
        )
    }
}

/// Computes `quantity` for `params` from the inputs it needs, by the default method
/// (closed forms of the paper's closure where they exist).
///
/// A missing input is an [`Error::MissingInput`]; an input outside its range an
/// [`Error::OutOfRange`] that names it; an input given that the quantity does not read an
/// [`Error::UnusedInput`].
///
/// ```
/// use granshear::{Params, Error, eval::{evaluate, Inputs, Quantity}};
/// let err = evaluate(Quantity::HeapPhi, &Params::default(), &Inputs::default()).unwrap_err();
/// assert!(matches!(err, Error::MissingInput { name: "theta", .. }));
/// ```
pub fn evaluate(quantity: Quantity, params: &Params, inputs: &Inputs) -> Result<Evaluation> {
    evaluate_with(quantity, params, inputs, &Options::default())
}

/// Computes `quantity` with a chosen method and closure.
///
/// ```
/// use granshear::{Params, eval::{evaluate, evaluate_with, Inputs, Method, Options, Quantity}};
/// let p = Params::default();
/// let inputs = Inputs { theta: Some(0.45), ..Inputs::default() };
/// let exact = evaluate(Quantity::HeapFlux, &p, &inputs)?.value.unwrap();
/// let options = Options { method: Method::Numeric, ..Options::default() };
/// let numeric = evaluate_with(Quantity::HeapFlux, &p, &inputs, &options)?;
/// assert!((numeric.value.unwrap() / exact - 1.0).abs() < 1e-12);
/// assert!(numeric.error_estimate.is_some());
/// // A root by Brent says so, and its bracket bounds the error against the closed form.
/// let s = Inputs { s: Some(0.9), ..Inputs::default() };
/// let star = evaluate_with(Quantity::GravityPhiStar, &p, &s, &options)?;
/// let exact = evaluate(Quantity::GravityPhiStar, &p, &s)?.value.unwrap();
/// assert!(star.method.contains("Brent"));
/// assert!((star.value.unwrap() - exact).abs() <= star.error_estimate.unwrap());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn evaluate_with(
    quantity: Quantity,
    params: &Params,
    inputs: &Inputs,
    options: &Options,
) -> Result<Evaluation> {
    params.validate()?;
    refuse_unused(quantity.name().to_string(), inputs, quantity.inputs())?;
    let spec = options.closure_spec()?;
    if quantity.rheology() != Rheology::Paper {
        return beyond_the_paper(quantity, spec, options, inputs);
    }
    if !spec.is_paper() {
        return numeric(quantity, &spec.build(params)?, inputs);
    }
    if options.method == Method::Numeric || !quantity.has_closed_form() {
        return numeric(quantity, &PaperClosure::new(*params)?, inputs);
    }
    analytic(quantity, params, inputs)
}

/// An [`Error::UnusedInput`] naming every input given that `reads` does not contain.
///
/// ```
/// use granshear::{Error, eval::{refuse_unused, Input, Inputs}};
/// let inputs = Inputs { theta: Some(0.4), p: Some(3.0), z: Some(9.0), ..Inputs::default() };
/// let err = refuse_unused("heap-thickness".into(), &inputs, &[Input::Theta]).unwrap_err();
/// assert!(matches!(err, Error::UnusedInput { ref unused, .. } if unused == &["z", "p"]));
/// ```
pub fn refuse_unused(consumer: String, inputs: &Inputs, reads: &[Input]) -> Result<()> {
    let unused: Vec<&'static str> =
        inputs.given().filter(|(i, _)| !reads.contains(i)).map(|(i, _)| i.name()).collect();
    if unused.is_empty() {
        return Ok(());
    }
    let names: Vec<&str> = reads.iter().map(|i| i.name()).collect();
    let reads = if names.is_empty() { "nothing".to_string() } else { names.join(", ") };
    Err(Error::UnusedInput { consumer, unused, reads })
}

fn required(quantity: Quantity, inputs: &Inputs, input: Input) -> Result<f64> {
    inputs
        .get(input)
        .ok_or_else(|| Error::MissingInput { quantity: quantity.name().to_string(), name: input.name() })
}

fn analytic(quantity: Quantity, params: &Params, inputs: &Inputs) -> Result<Evaluation> {
    let need = |input: Input| required(quantity, inputs, input);
    let paper_closure = ClosureSpec::Paper;
    let heap = || heap::Heap::new(params, need(Input::Theta)?);
    let heap_flow = || paper(HeapFlow::new(params, paper_closure, need(Input::Theta)?)?.closed_form());
    let plane =
        || paper(PlaneFlow::new(params, paper_closure, need(Input::Phi0)?, need(Input::S)?)?.closed_form());
    let closed = Evaluation::closed_form;
    Ok(match quantity {
        Quantity::ThetaMin => closed(heap::theta_min(params)?, "closed form: tan(theta_min) = mu"),
        Quantity::ThetaMax => closed(heap::theta_max(params)?, "closed form: tan(theta_max) = mu + muT/muN"),
        Quantity::HeapThickness => closed(heap()?.thickness(), "closed form (eq. ltetha)"),
        Quantity::HeapPhi => closed(heap()?.compaction(need(Input::Z)?)?.phi, "closed form (eq. plog)"),
        Quantity::HeapVelocityFit => {
            closed(heap()?.velocity_fit(need(Input::Z)?)?, "paper's fit (eq. vsimpl)")
        }
        Quantity::HeapVelocityCoefficient => {
            closed(heap::velocity_coefficient(params)?, "exact series: Gamma(3/2) Li_{3/2}(x)/Delta")
        }
        Quantity::HeapFluxCoefficient => {
            closed(heap::flux_coefficient(params)?, "exact series: Gamma(5/2) Li_{5/2}(x)/Delta")
        }
        Quantity::HeapSurfaceVelocity => {
            Evaluation::estimated(heap_flow()?.surface_velocity, "closed form (eq. vheap), exact series")
        }
        Quantity::HeapFlux => {
            let flux = heap_flow()?.flux;
            heap::finite_or_overflow(flux.value, "heap-flux", "f0 (Q grows like F0^{5/2}/muT0^{1/2})")?;
            Evaluation::estimated(flux, "closed form (eq. qheap), exact series")
        }
        Quantity::PlateFluxSmallH => {
            let (theta, h, vs) = (need(Input::Theta)?, need(Input::H)?, need(Input::Vs)?);
            let plate = paper(PlateFlow::new(params, paper_closure, theta, h, vs)?.closed_form())?;
            heap::finite_or_overflow(
                plate.flux.value,
                "plate-flux-small-h",
                "h or vs (Q grows like h^{5/2} and Vs h)",
            )?;
            Evaluation::estimated(plate.flux, "small-h form (eq. qsimp)")
        }
        Quantity::PlanePressure => {
            Evaluation::estimated(plane()?.pressure, "closed form: P(S) (section Without gravity)")
        }
        Quantity::PlaneShearRate => {
            Evaluation::estimated(plane()?.shear_rate, "closed form (section Without gravity)")
        }
        Quantity::PlaneFriction => {
            Evaluation::estimated(plane()?.friction, "closed form: S/P (section Without gravity)")
        }
        Quantity::GravityStaticLength => {
            closed(gravity::static_length(params)?, "closed form: L0 = F0/phi_M")
        }
        Quantity::GravityMovingLength => {
            closed(gravity::moving_length(params)?, "closed form: L = L0/(1 + mu muN/muT)")
        }
        Quantity::GravityPhiStar => {
            closed(gravity::phi_star(params, need(Input::S)?)?.phi, "closed form: S = mu F(phi*)")
        }
        Quantity::GravityStaticPhi => closed(
            gravity::static_profile(params, need(Input::Phi0)?, need(Input::Z)?)?.phi,
            "closed form: static logistic profile",
        ),
        Quantity::GravityMovingPhi => closed(
            gravity::moving_profile(params, need(Input::PhiTop)?, need(Input::Z)?)?.phi,
            "closed form: moving logistic profile",
        ),
        Quantity::GravityPhiTopUniform => closed(
            gravity::phi_top_uniform(params, need(Input::H)?, need(Input::Phi0)?)?.phi,
            "closed form: mass conservation of two logistic profiles",
        ),
        Quantity::GravityPhiTop | Quantity::GravityPhiBottom | Quantity::GravityLocalizationDepth => {
            let (h, phi0, s) = (need(Input::H)?, need(Input::Phi0)?, need(Input::S)?);
            let solution = paper(GravityFlow::new(params, paper_closure, h, phi0, s)?.closed_form())??;
            // Only a localized layer needs the root search; at rest or moving all the way
            // down the layer is the closed forms alone.
            let method = match solution.state {
                ShearState::Localized => "closed-form masses of the logistic profiles, Brent on ln(u(0)/u*)",
                _ => "closed form: logistic profiles (at rest, or moving through the whole layer)",
            };
            Evaluation::gravity(quantity, solution, method)
        }
        Quantity::ChutePhiStar => {
            closed(chute::plug_compaction(params, need(Input::P)?)?.phi, "closed form: P = F(phi*)")
        }
        Quantity::ChutePlugHalfWidth => {
            closed(chute::plug_half_width(params, need(Input::P)?)?, "closed form: z* = mu F(phi*)/phi*")
        }
        Quantity::ChuteLayerLength => {
            closed(chute::layer_length(params)?, "closed form: L* = muT F0/(muN phi_M)")
        }
        Quantity::ChuteLayerWidth => {
            let flow = ChuteFlow::new(params, paper_closure, need(Input::P)?, need(Input::PhiW)?)?;
            Evaluation::estimated(paper(flow.closed_form())?.layer_width, "closed form: shear-layer width")
        }
        Quantity::ChutePhi => closed(
            chute::compaction(params, need(Input::P)?, need(Input::Z)?)?.phi,
            "closed form (eq. eq:phic)",
        ),
        Quantity::ChuteVelocityFit => closed(
            chute::VerticalChute::new(params, need(Input::P)?, need(Input::PhiW)?)?
                .velocity_fit(need(Input::Z)?)?,
            "paper's fit (eq. eq:fit)",
        ),
        _ => return numeric(quantity, &PaperClosure::new(*params)?, inputs),
    })
}

/// The general numeric path for any closure.
fn numeric<C: Closure + ?Sized>(quantity: Quantity, closure: &C, inputs: &Inputs) -> Result<Evaluation> {
    let need = |input: Input| required(quantity, inputs, input);
    let surface = || FreeSurface::new(closure, need(Input::Theta)?);
    let heap = || HeapFlow::with_closure(closure, need(Input::Theta)?)?.solve();
    let gravity =
        || GravityFlow::with_closure(closure, need(Input::H)?, need(Input::Phi0)?, need(Input::S)?)?.solve();
    let chute = || ChuteSolver::new(closure, need(Input::P)?);
    let chute_flow = || ChuteFlow::with_closure(closure, need(Input::P)?, need(Input::PhiW)?)?.solve();
    let integral =
        |i: crate::numeric::quad::Integral, method: &'static str| Evaluation::estimated(i.into(), method);
    let solved = |value: Option<f64>, error: Option<f64>, method: &'static str, warnings: Vec<String>| {
        Evaluation { value, method, error_estimate: error, warnings }
    };
    let bounds = |value: f64, method: &'static str| Evaluation::closed_form(value, method);
    Ok(match quantity {
        // atan of the closure's bounds on tanθ (no root): the rounding of the bound carried
        // through atan (d atanx = dx/(1 + x²)) and of atan itself.
        Quantity::ThetaMin | Quantity::ThetaMax => {
            let (low, high) = closure.free_surface_tan_range();
            let (tan, method) = if quantity == Quantity::ThetaMin {
                (low, "closed form in the closure: theta_min = atan(sup mu)")
            } else {
                (high, "closed form in the closure: theta_max = atan(inf(mu + muT/muN))")
            };
            let theta = tan.atan();
            // x/(1 + x²) as 1/(1/x + x): finite for x = 0 and x = ∞ (μ + μT/μN overflowing).
            let rounding = 2.0 * f64::EPSILON * (theta + 1.0 / (tan.recip() + tan));
            solved(Some(theta), Some(rounding), method, vec![])
        }
        Quantity::HeapPhi => {
            let found = surface()?.compactions(&[need(Input::Z)?])?;
            // The ODE's error in u, plus the rounding of φ = φM − u itself (an ulp of φM).
            let estimate = Some(found.gap_errors[0] + 2.0 * f64::EPSILON * closure.phi_max());
            solved(Some(found.points[0].phi), estimate, "numeric: DOP853 on eq. dens", vec![])
        }
        Quantity::HeapVelocity => integral(
            surface()?.velocity_at_depth(need(Input::Z)?)?,
            "numeric: DOP853 on eq. dens, tanh-sinh on eq. velo",
        ),
        Quantity::HeapSurfaceVelocity => {
            Evaluation::estimated(heap()?.surface_velocity, "numeric: tanh-sinh on eq. vheap")
        }
        Quantity::HeapFlux => Evaluation::estimated(heap()?.flux, "numeric: tanh-sinh on eq. qheap"),
        Quantity::PlateFlux => {
            let (theta, h, vs) = (need(Input::Theta)?, need(Input::H)?, need(Input::Vs)?);
            Evaluation::estimated(
                PlateFlow::with_closure(closure, theta, h, vs)?.solve()?.flux,
                "numeric: DOP853 for phi(h), tanh-sinh on eq. qplate",
            )
        }
        Quantity::PlateSlidingAngle => {
            let theta_max = closure.free_surface_tan_range().1.atan();
            let flux = |t: f64| Ok(FreeSurface::new(closure, t)?.flux().value);
            let theta = need(Input::Theta)?;
            let root = sliding_angle(flux, theta, theta_max, need(Input::Q)?)?;
            // α = θ′ − θ carries the rounding of θ′ as well as the root's bracket.
            let estimate = root.error_estimate + 4.0 * f64::EPSILON * (theta + root.value);
            solved(Some(root.value), Some(estimate), "numeric: Brent on Q_heap(theta + alpha) = Q", vec![])
        }
        Quantity::GravityPhiStar => {
            let method = "numeric: Brent on S = mu F(phi*)";
            match general_gravity::phi_star_estimated(closure, need(Input::S)?)? {
                Some((star, error)) => solved(Some(star.phi), Some(error), method, vec![]),
                // Without friction at φM the layer always moves: φ* = φM exactly, no root.
                None => solved(
                    Some(closure.phi_max()),
                    Some(0.0),
                    "exact: phi* = phi_M without friction at phi_M",
                    vec![],
                ),
            }
        }
        Quantity::GravityPhiTop
        | Quantity::GravityPhiBottom
        | Quantity::GravityLocalizationDepth
        | Quantity::GravityVelocityDrop => Evaluation::gravity(
            quantity,
            gravity()?,
            "numeric: Brent on mass conservation, DOP853 on the moving and static laws",
        ),
        Quantity::ChutePhiStar => {
            let chute = chute()?;
            solved(Some(chute.plug().phi), Some(chute.plug_error()), "numeric: Brent on P = F(phi*)", vec![])
        }
        Quantity::ChutePlugHalfWidth => Evaluation::estimated(
            plug_half_width_estimate(&chute()?),
            "numeric: Brent on P = F(phi*), z* = mu P/phi*",
        ),
        Quantity::ChuteLayerWidth => {
            Evaluation::estimated(chute_flow()?.layer_width, "numeric: tanh-sinh on eq. denschute")
        }
        Quantity::PlaneEffectiveFriction | Quantity::PlaneEffectiveCompaction => {
            let (i, p) = (need(Input::InertialNumber)?, need(Input::P)?);
            friction_state(quantity, closure, i, p)?
        }
        Quantity::PlaneMaxInertialNumber => bounds(
            crate::numeric::friction_law::max_inertial_number(closure, need(Input::P)?)?,
            "closed form in the closure: I_max^2 = (1 - F(phi_m)/P)/muN(phi_m)",
        ),
        Quantity::ChuteVelocityJump => match chute_flow()?.velocity_jump {
            Some(jump) => Evaluation::estimated(jump, "numeric: tanh-sinh on eq. velochute"),
            None => return Err(Error::NoSolution("the chute's general solve gave no velocity jump".into())),
        },
        _ => {
            return Err(Error::Unavailable {
                quantity: quantity.name().to_string(),
                reason:
                    "it is a closed form or fit of the paper's closure, with no general-closure counterpart; \
                         use the default method and the paper's closure"
                        .to_string(),
            })
        }
    })
}

/// The μ(I) and glass-bead quantities: closed forms of
/// [`crate::analytic::mu_i`] and [`crate::analytic::glass_beads`], which read no closure.
fn beyond_the_paper(
    quantity: Quantity,
    spec: ClosureSpec,
    options: &Options,
    inputs: &Inputs,
) -> Result<Evaluation> {
    use crate::analytic::glass_beads::GlassBeads;
    use crate::analytic::mu_i::{chute::Chute, heap as mu_i_heap, incline::Incline, plane::PlaneShear};
    if !spec.is_paper() {
        return Err(Error::Conflict {
            first: "closure",
            second: "quantity",
            detail: format!(
                "{} does not read a closure of the paper's model; drop --closure",
                quantity.name()
            ),
        });
    }
    if options.method == Method::Numeric {
        return Err(Error::Unavailable {
            quantity: quantity.name().to_string(),
            reason: "it is a closed form with no numeric path; use the default method".to_string(),
        });
    }
    let need = |input: Input| required(quantity, inputs, input);
    let mu_i = &options.mu_i;
    let incline = || Incline::new(mu_i, need(Input::Theta)?, need(Input::H)?);
    let plane = || PlaneShear::new(mu_i, need(Input::S)?, need(Input::P)?);
    let chute = || Chute::new(mu_i, need(Input::P)?, need(Input::HalfWidth)?);
    let beads = GlassBeads::default();
    let closed = Evaluation::closed_form;
    Ok(match quantity {
        Quantity::MuIPlateVelocity => closed(
            incline()?.velocity(need(Input::Z)?)?,
            "closed form: V = (2/3) I_theta sqrt(phi cos theta) (h^3/2 - z^3/2)",
        ),
        Quantity::MuIPlateSurfaceVelocity => closed(
            incline()?.surface_velocity(),
            "closed form: V(0) = (2/3) I_theta sqrt(phi cos theta) h^3/2",
        ),
        Quantity::MuIPlateFlux => {
            closed(incline()?.flux(), "closed form: Q = (2/5) phi I_theta sqrt(phi cos theta) h^5/2")
        }
        Quantity::MuIPlaneShearRate => {
            closed(plane()?.shear_rate(), "closed form: I = I0 (S - mu_s P)/(mu_2 P - S), rate = I sqrt(P)")
        }
        Quantity::MuIPlaneFriction => closed(plane()?.friction(), "closed form: mu(I) = S/P"),
        Quantity::MuIChutePlugHalfWidth => closed(chute()?.plug_half_width(), "closed form: x* = mu_s P/phi"),
        Quantity::MuIChuteLayerWidth => {
            closed(chute()?.shear_layer_width(), "closed form: W - x*, x* = mu_s P/phi")
        }
        Quantity::MuIChutePlugVelocity => {
            closed(chute()?.plug_velocity(), "closed form: V_plug - V_w = I0 sqrt(P) L J(0, s_w)")
        }
        Quantity::MuIHeapSurfaceVelocity => closed(
            mu_i_heap::surface_velocity(mu_i, need(Input::Theta)?)?,
            "closed form: at rest for tan(theta) <= mu_s",
        ),
        Quantity::DataHStop => closed(
            beads.h_stop(need(Input::Theta)?)?,
            "fit to glass-bead data (Pouliquen 1999; Forterre & Pouliquen 2003)",
        ),
        Quantity::DataFlowRuleVelocity => closed(
            beads.mean_velocity(need(Input::Theta)?, need(Input::H)?)?,
            "flow rule Fr = beta h/h_stop (Pouliquen 1999; Forterre & Pouliquen 2003)",
        ),
        _ => unreachable!("{} is a quantity of the paper's model", quantity.name()),
    })
}

/// μ_eff or φ of the plane-shear state at (I, P) by
/// [`plane_effective_friction`](crate::numeric::friction_law::plane_effective_friction).
/// The root's bracket on u = φM − φ carries over to μ_eff(u) = μ(φ) + μT(φ) I² through the
/// change of μ_eff across that bracket (plus rounding), and to φ directly.
fn friction_state<C: Closure + ?Sized>(
    quantity: Quantity,
    closure: &C,
    i: f64,
    p: f64,
) -> Result<Evaluation> {
    let state = crate::numeric::friction_law::plane_effective_friction(closure, i, p)?;
    let gap_error = state.gap_error_estimate;
    let (value, error) = if quantity == Quantity::PlaneEffectiveCompaction {
        (state.compaction.phi, gap_error + 2.0 * f64::EPSILON * closure.phi_max())
    } else {
        let at = |u: f64| {
            let c = closure.at_gap(u);
            let excess = i / closure.shear_mobility(c);
            closure.friction(c) + excess * excess
        };
        let u = state.compaction.gap;
        let spread = [u - gap_error, u + gap_error]
            .into_iter()
            .filter(|&v| v > 0.0)
            .map(|v| (at(v) - state.friction).abs())
            .fold(0.0, f64::max);
        (state.friction, spread + 4.0 * f64::EPSILON * state.friction)
    };
    Ok(Evaluation {
        value: Some(value),
        method: "numeric: Brent on muN(phi) I^2 = 1 - F(phi)/P in u = phi_M - phi",
        error_estimate: Some(error),
        warnings: Vec::new(),
    })
}
