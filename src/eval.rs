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

use crate::analytic::{chute, gravity, heap, plane, plate};
use crate::error::{Error, Result};
use crate::model::Params;
use crate::model::{Closure, LinearFrictionClosure, PaperClosure};
use crate::numeric::chute::ChuteSolver;
use crate::numeric::free_surface::{sliding_angle, FreeSurface};
use crate::numeric::gravity::{self as general_gravity, GravityShear, ShearState};
use crate::numeric::quad::Integral;
use serde::Serialize;

/// An input a quantity may need (code names of MODEL.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// θ, the inclination (radians).
    Theta,
    /// z, the coordinate across the flow.
    Z,
    /// h, the layer thickness or gap.
    H,
    /// Vs, the slip velocity on a plate.
    Vs,
    /// φ0, the compaction at rest (plane shear; upper plate with gravity).
    Phi0,
    /// S, the shear stress.
    S,
    /// P, the pressure load (chute).
    P,
    /// φw, the wall compaction (chute).
    PhiW,
    /// Q, an imposed flux.
    Q,
    /// φ(0), the top compaction of a moving profile (gravity).
    PhiTop,
}

impl Input {
    /// The input's code name (`theta`, `phi_w`, …), as in MODEL.md and the JSON output.
    ///
    /// ```
    /// assert_eq!(granshear::eval::Input::PhiW.name(), "phi_w");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Input::Theta => "theta",
            Input::Z => "z",
            Input::H => "h",
            Input::Vs => "vs",
            Input::Phi0 => "phi0",
            Input::S => "s",
            Input::P => "p",
            Input::PhiW => "phi_w",
            Input::Q => "q",
            Input::PhiTop => "phi_top",
        }
    }
}

/// The inputs given for one evaluation; quantities read only those they need.
///
/// ```
/// let inputs = granshear::eval::Inputs { z: Some(2.0), ..Default::default() };
/// assert_eq!(inputs.get(granshear::eval::Input::Z), Some(2.0));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inputs {
    /// θ (radians).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub theta: Option<f64>,
    /// z.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z: Option<f64>,
    /// h.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// Vs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vs: Option<f64>,
    /// φ0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi0: Option<f64>,
    /// S.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub s: Option<f64>,
    /// P.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub p: Option<f64>,
    /// φw.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi_w: Option<f64>,
    /// Q.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub q: Option<f64>,
    /// φ(0) of a moving profile.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi_top: Option<f64>,
}

impl Inputs {
    /// The value of one input, if given.
    ///
    /// ```
    /// use granshear::eval::{Input, Inputs};
    /// assert_eq!(Inputs::default().get(Input::Theta), None);
    /// ```
    pub fn get(&self, input: Input) -> Option<f64> {
        match input {
            Input::Theta => self.theta,
            Input::Z => self.z,
            Input::H => self.h,
            Input::Vs => self.vs,
            Input::Phi0 => self.phi0,
            Input::S => self.s,
            Input::P => self.p,
            Input::PhiW => self.phi_w,
            Input::Q => self.q,
            Input::PhiTop => self.phi_top,
        }
    }
}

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
}

macro_rules! quantities {
    ($( $variant:ident = $name:literal, [$($input:ident),*], $angle:literal, $summary:literal; )*) => {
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

            /// Whether its value is an angle (radians in the library, degrees in the CLI).
            ///
            /// ```
            /// assert!(granshear::eval::Quantity::ThetaMax.is_angle());
            /// ```
            pub fn is_angle(self) -> bool {
                match self { $(Quantity::$variant => $angle,)* }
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
    ThetaMin = "theta-min", [], true, "θmin = atan μ, the lowest flowing angle";
    ThetaMax = "theta-max", [], true, "θmax = atan(μ + μT/μN), the highest stationary angle";
    HeapThickness = "heap-thickness", [Theta], false, "L(θ), thickness of the flowing layer (eq. ltetha)";
    HeapPhi = "heap-phi", [Theta, Z], false, "φ_heap(z), compaction at depth z (eq. plog)";
    HeapVelocityFit = "heap-velocity-fit", [Theta, Z], false, "V/V(0) by the paper's fit (eq. vsimpl)";
    HeapVelocityCoefficient = "heap-velocity-coefficient", [], false, "∫(F/μT)^½ F′ dφ/φ with F0 = μT0 = 1 (eq. vheap), exact series";
    HeapFluxCoefficient = "heap-flux-coefficient", [], false, "∫(F³/μT)^½ F′ dφ/φ with F0 = μT0 = 1 (eq. qheap), exact series";
    HeapSurfaceVelocity = "heap-surface-velocity", [Theta], false, "V_heap(0), free-surface velocity (eq. vheap)";
    HeapFlux = "heap-flux", [Theta], false, "Q_heap, grain volume flux (eq. qheap)";
    HeapVelocity = "heap-velocity", [Theta, Z], false, "V_heap(z), exact velocity at depth z (eq. vprof)";
    PlateFluxSmallH = "plate-flux-small-h", [Theta, H, Vs], false, "Q_plate for h/L ≲ 0.2 (eq. qsimp)";
    PlateFlux = "plate-flux", [Theta, H, Vs], false, "Q_plate, exact flux of a core layer h (eq. qplate)";
    PlateSlidingAngle = "plate-sliding-angle", [Theta, Q], true, "α with Q_heap(θ + α) = Q (immature sliding)";
    PlanePressure = "plane-pressure", [Phi0, S], false, "P(S), plate pressure without gravity";
    PlaneShearRate = "plane-shear-rate", [Phi0, S], false, "dV/dz, uniform shear rate without gravity (0 at rest)";
    PlaneFriction = "plane-friction", [Phi0, S], false, "S/P, effective friction without gravity";
    GravityStaticLength = "gravity-static-length", [], false, "L0 = F0/φM, static compaction length";
    GravityMovingLength = "gravity-moving-length", [], false, "L = L0/(1 + μ μN/μT), moving compaction length";
    GravityPhiStar = "gravity-phi-star", [S], false, "φ* with S = μF(φ*)";
    GravityStaticPhi = "gravity-static-phi", [Phi0, Z], false, "φ0(z), static profile through φ0(0)";
    GravityMovingPhi = "gravity-moving-phi", [PhiTop, Z], false, "φ(z), moving profile through φ(0)";
    GravityPhiTopUniform = "gravity-phi-top-uniform", [H, Phi0], false, "φ(0) by mass conservation if the whole layer moves (closed form)";
    GravityPhiTop = "gravity-phi-top", [H, Phi0, S], false, "φ(0) by mass conservation, with localization";
    GravityPhiBottom = "gravity-phi-bottom", [H, Phi0, S], false, "φ(h) at the lower plate, with localization";
    GravityLocalizationDepth = "gravity-localization-depth", [H, Phi0, S], false, "depth where the shear stops (null if none)";
    GravityVelocityDrop = "gravity-velocity-drop", [H, Phi0, S], false, "V(0) − V(h)";
    ChutePhiStar = "chute-phi-star", [P], false, "φ*, plug compaction, P = F(φ*)";
    ChutePlugHalfWidth = "chute-plug-half-width", [P], false, "z* = μF(φ*)/φ*, plug half-width";
    ChuteLayerLength = "chute-layer-length", [], false, "L* = μT F0/(μN φM), shear-layer length";
    ChuteLayerWidth = "chute-layer-width", [P, PhiW], false, "zw − z*, shear-layer width from φw";
    ChutePhi = "chute-phi", [P, Z], false, "φ(z) from the mid-plane (eq. eq:phic)";
    ChuteVelocityFit = "chute-velocity-fit", [P, PhiW, Z], false, "(V − Vw)/(Vplug − Vw) by the paper's fit (eq. eq:fit)";
    ChuteVelocityJump = "chute-velocity-jump", [P, PhiW], false, "Vplug − Vw across the shear layer";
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
/// ```
/// use granshear::eval::{Method, Options};
/// let options = Options { method: Method::Numeric, mu_loose: Some(0.46) };
/// assert_ne!(options, Options::default());
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Options {
    /// Analytic (default) or numeric.
    pub method: Method,
    /// With `Some(μ(φm))`, the [`LinearFrictionClosure`] from μ(φm) to μ(φM) = `params.mu`
    /// instead of the paper's constant μ; every quantity then takes the general path.
    pub mu_loose: Option<f64>,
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
        )
    }
}

/// Computes `quantity` for `params` from the inputs it needs, by the default method
/// (closed forms of the paper's closure where they exist).
///
/// A missing input is an [`Error::MissingInput`]; an input outside its range an
/// [`Error::OutOfRange`] that names it.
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
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn evaluate_with(
    quantity: Quantity,
    params: &Params,
    inputs: &Inputs,
    options: &Options,
) -> Result<Evaluation> {
    params.validate()?;
    match options.mu_loose {
        Some(mu_loose) => {
            numeric(quantity, &LinearFrictionClosure::new(*params, mu_loose, params.mu)?, inputs)
        }
        None if options.method == Method::Numeric || !quantity.has_closed_form() => {
            numeric(quantity, &PaperClosure::new(*params)?, inputs)
        }
        None => analytic(quantity, params, inputs),
    }
}

fn required(quantity: Quantity, inputs: &Inputs, input: Input) -> Result<f64> {
    inputs
        .get(input)
        .ok_or_else(|| Error::MissingInput { quantity: quantity.name().to_string(), name: input.name() })
}

fn analytic(quantity: Quantity, params: &Params, inputs: &Inputs) -> Result<Evaluation> {
    let need = |input: Input| required(quantity, inputs, input);
    let heap = || heap::Heap::new(params, need(Input::Theta)?);
    let plane = || plane::PlaneShear::new(params, need(Input::Phi0)?, need(Input::S)?);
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
            closed(heap()?.surface_velocity(), "closed form (eq. vheap), exact series")
        }
        Quantity::HeapFlux => closed(
            heap::finite_or_overflow(heap()?.flux(), "heap-flux", "f0 (Q grows like F0^{5/2}/muT0^{1/2})")?,
            "closed form (eq. qheap), exact series",
        ),
        Quantity::PlateFluxSmallH => closed(
            heap::finite_or_overflow(
                plate::Plate::new(params, need(Input::Theta)?, need(Input::H)?, need(Input::Vs)?)?
                    .flux_small_h(),
                "plate-flux-small-h",
                "h or vs (Q grows like h^{5/2} and Vs h)",
            )?,
            "small-h form (eq. qsimp)",
        ),
        Quantity::PlanePressure => closed(plane()?.pressure(), "closed form: P(S) (section Without gravity)"),
        Quantity::PlaneShearRate => closed(plane()?.shear_rate(), "closed form (section Without gravity)"),
        Quantity::PlaneFriction => closed(plane()?.friction(), "closed form: S/P (section Without gravity)"),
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
            let layer = gravity::layer(params, need(Input::H)?, need(Input::Phi0)?, need(Input::S)?)?;
            let method = "closed-form masses of the logistic profiles, Brent on ln u(0)";
            let value = match quantity {
                Quantity::GravityPhiTop => Some(layer.phi_top.phi),
                Quantity::GravityPhiBottom => Some(layer.phi_bottom.phi),
                _ => layer.localization_depth,
            };
            let mut warnings: Vec<String> =
                crate::model::loose_top_warning(layer.phi_top.phi, params.phi_m).into_iter().collect();
            if layer.state == ShearState::Static {
                warnings.push("S <= mu F(phi0(0)): the whole layer is at rest".to_string());
            }
            Evaluation { value, method, error_estimate: None, warnings }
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
        Quantity::ChuteLayerWidth => closed(
            chute::VerticalChute::new(params, need(Input::P)?, need(Input::PhiW)?)?.layer_width(),
            "closed form: shear-layer width",
        ),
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
fn numeric<C: Closure>(quantity: Quantity, closure: &C, inputs: &Inputs) -> Result<Evaluation> {
    let need = |input: Input| required(quantity, inputs, input);
    let surface = || FreeSurface::new(closure, need(Input::Theta)?);
    let gravity =
        || GravityShear::new(closure, need(Input::H)?, need(Input::Phi0)?, need(Input::S)?)?.solve();
    let chute = || ChuteSolver::new(closure, need(Input::P)?);
    let integral = |i: Integral, method: &'static str| {
        let mut warnings = Vec::new();
        if !i.converged {
            warnings
                .push(format!("quadrature did not reach its tolerance after {} evaluations", i.evaluations));
        }
        if i.value == 0.0 && i.error_estimate > 0.0 {
            // A deep-layer value below what a double carries (see FreeSurface::velocity_at_depth).
            warnings.push(format!("underflow: the value is below {:e}, given as 0", i.error_estimate));
        }
        Evaluation { value: Some(i.value), method, error_estimate: Some(i.error_estimate), warnings }
    };
    let solved = |value: Option<f64>, error: Option<f64>, method: &'static str, warnings: Vec<String>| {
        Evaluation { value, method, error_estimate: error, warnings }
    };
    let rooted = |value: f64, method: &'static str| Evaluation::closed_form(value, method);
    Ok(match quantity {
        Quantity::ThetaMin => rooted(closure.free_surface_tan_range().0.atan(), "closure bounds: sup mu"),
        Quantity::ThetaMax => {
            rooted(closure.free_surface_tan_range().1.atan(), "closure bounds: inf(mu + muT/muN)")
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
            integral(surface()?.surface_velocity(), "numeric: tanh-sinh on eq. vheap")
        }
        Quantity::HeapFlux => integral(surface()?.flux(), "numeric: tanh-sinh on eq. qheap"),
        Quantity::PlateFlux => integral(
            surface()?.plate_flux(need(Input::H)?, need(Input::Vs)?)?,
            "numeric: DOP853 for phi(h), tanh-sinh on eq. qplate",
        ),
        Quantity::PlateSlidingAngle => {
            let theta_max = closure.free_surface_tan_range().1.atan();
            let flux = |t: f64| Ok(FreeSurface::new(closure, t)?.flux().value);
            let theta = need(Input::Theta)?;
            let root = sliding_angle(flux, theta, theta_max, need(Input::Q)?)?;
            // α = θ′ − θ carries the rounding of θ′ as well as the root's bracket.
            let estimate = root.error_estimate + 4.0 * f64::EPSILON * (theta + root.value);
            solved(Some(root.value), Some(estimate), "numeric: Brent on Q_heap(theta + alpha) = Q", vec![])
        }
        Quantity::GravityPhiStar => rooted(
            general_gravity::phi_star(closure, need(Input::S)?)?.map_or(closure.phi_max(), |c| c.phi),
            "numeric: Brent on S = mu F(phi*)",
        ),
        Quantity::GravityPhiTop
        | Quantity::GravityPhiBottom
        | Quantity::GravityLocalizationDepth
        | Quantity::GravityVelocityDrop => {
            let solution = gravity()?;
            let mut warnings = solution.warnings.clone();
            if solution.state == ShearState::Static {
                warnings.push("S <= mu F(phi0(0)): the whole layer is at rest".to_string());
            }
            let method = "numeric: Brent on mass conservation, DOP853 on the moving and static laws";
            match quantity {
                Quantity::GravityPhiTop => {
                    solved(Some(solution.phi_top.phi), Some(solution.phi_top_error), method, warnings)
                }
                Quantity::GravityPhiBottom => {
                    solved(Some(solution.phi_bottom.phi), Some(solution.phi_bottom_error), method, warnings)
                }
                Quantity::GravityLocalizationDepth => {
                    let estimate = solution.localization_depth.map(|_| solution.localization_depth_error);
                    solved(solution.localization_depth, estimate, method, warnings)
                }
                _ => {
                    solved(Some(solution.velocity_drop), Some(solution.velocity_drop_error), method, warnings)
                }
            }
        }
        Quantity::ChutePhiStar => rooted(chute()?.plug().phi, "numeric: Brent on P = F(phi*)"),
        Quantity::ChutePlugHalfWidth => rooted(chute()?.plug_half_width(), "numeric: z* = mu P/phi*"),
        Quantity::ChuteLayerWidth => {
            integral(chute()?.layer_width(need(Input::PhiW)?)?, "numeric: tanh-sinh on eq. denschute")
        }
        Quantity::ChuteVelocityJump => {
            integral(chute()?.velocity_jump(need(Input::PhiW)?)?, "numeric: tanh-sinh on eq. velochute")
        }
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
