//! Plane shear with gravity (section "With gravity"), as one problem, and its one answer
//! type, [`GravitySolution`], which both the closed-form layer
//! ([`crate::analytic::gravity::layer`]) and the general solve
//! ([`crate::numeric::gravity::GravityShear`]) are read into.

use super::Estimate;
use crate::analytic::gravity::{self as closed, GravityLayer};
use crate::error::Result;
use crate::model::{loose_top_warning, AnyClosure, Closure, ClosureSpec, Compaction, Params, ShearState};
use crate::numeric::gravity::{GravityShear, GravityShearSolution};

/// A layer of height h, at rest with φ0(0) at the upper plate, under shear stress S.
///
/// ```
/// use granshear::{Params, flows::gravity::GravityFlow, model::{ClosureSpec, ShearState}};
/// let flow = GravityFlow::new(&Params::default(), ClosureSpec::Paper, 60.0, 0.55, 0.9)?;
/// let (exact, general) = (flow.closed_form().unwrap()?, flow.solve()?);
/// assert_eq!((exact.state, general.state), (ShearState::Localized, ShearState::Localized));
/// assert!((general.phi_top.value / exact.phi_top.value - 1.0).abs() < 1e-11);
/// assert!(exact.velocity_drop.is_none() && general.velocity_drop.is_some());
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct GravityFlow<C: Closure = AnyClosure> {
    closure: C,
    h: f64,
    phi0: f64,
    s: f64,
    params: Option<Params>,
}

/// The solved layer, from either method.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GravitySolution {
    /// Static, moving all the way down, or localized.
    pub state: ShearState,
    /// φ(0), the compaction at the upper plate.
    pub phi_top: Estimate,
    /// φ(h), the compaction at the lower plate.
    pub phi_bottom: Estimate,
    /// The depth where the shear stops (0 at rest, None when the whole layer moves).
    pub localization_depth: Option<Estimate>,
    /// φ* with S = μF(φ*) where the general solve found it (None at rest or without
    /// friction, and from the closed form).
    pub phi_star: Option<Compaction>,
    /// V(0) − V(h), from the general solve only (the closed form has no velocity).
    pub velocity_drop: Option<Estimate>,
    /// Closure evaluations (general solve) or mass-balance evaluations (closed form).
    pub evaluations: u32,
    /// Validity warnings: φ(0) below φm.
    pub warnings: Vec<String>,
}

impl GravitySolution {
    /// The closed-form layer, with the loose-top warning for φm.
    pub fn from_layer(layer: &GravityLayer, phi_m: f64) -> Self {
        // A localized layer's root search carries estimates; the other states are closed forms.
        let with = |value: f64, error: Option<f64>| match error {
            Some(e) => Estimate::estimated(value, e, layer.evaluations),
            None => Estimate::exact(value),
        };
        let errors = layer.errors;
        GravitySolution {
            state: layer.state,
            phi_top: with(layer.phi_top.phi, errors.map(|e| e.phi_top)),
            phi_bottom: with(layer.phi_bottom.phi, errors.map(|e| e.phi_bottom)),
            localization_depth: layer
                .localization_depth
                .map(|z| with(z, errors.map(|e| e.localization_depth))),
            phi_star: None,
            velocity_drop: None,
            evaluations: layer.evaluations,
            warnings: loose_top_warning(layer.phi_top.phi, phi_m).into_iter().collect(),
        }
    }

    /// The general solve's answer, its error estimates attached.
    pub fn from_general(solution: &GravityShearSolution) -> Self {
        let with = |value: f64, error: f64| Estimate::estimated(value, error, solution.evaluations);
        GravitySolution {
            state: solution.state,
            phi_top: with(solution.phi_top.phi, solution.phi_top_error),
            phi_bottom: with(solution.phi_bottom.phi, solution.phi_bottom_error),
            localization_depth: solution
                .localization_depth
                .map(|z| with(z, solution.localization_depth_error)),
            phi_star: solution.phi_star,
            velocity_drop: Some(with(solution.velocity_drop, solution.velocity_drop_error)),
            evaluations: solution.evaluations,
            warnings: solution.warnings.clone(),
        }
    }
}

impl GravityFlow<AnyClosure> {
    /// h > 0, φm ≤ φ0(0) < φM, S ≥ 0.
    ///
    /// ```
    /// use granshear::{Params, flows::gravity::GravityFlow, model::ClosureSpec};
    /// assert!(GravityFlow::new(&Params::default(), ClosureSpec::Paper, 60.0, 0.7, 0.9).is_err());
    /// ```
    pub fn new(params: &Params, spec: ClosureSpec, h: f64, phi0: f64, s: f64) -> Result<Self> {
        let flow = GravityFlow::with_closure(spec.build(params)?, h, phi0, s)?;
        Ok(GravityFlow { params: spec.is_paper().then_some(*params), ..flow })
    }
}

impl<C: Closure> GravityFlow<C> {
    /// Any closure (no closed form).
    pub fn with_closure(closure: C, h: f64, phi0: f64, s: f64) -> Result<Self> {
        GravityShear::new(&closure, h, phi0, s)?;
        Ok(GravityFlow { closure, h, phi0, s, params: None })
    }

    /// The closed-form layer of the paper's closure (closed-form masses, Brent on ln u(0),
    /// which can in principle fail to bracket, hence the inner `Result`).
    pub fn closed_form(&self) -> Option<Result<GravitySolution>> {
        let params = self.params?;
        Some(
            closed::layer(&params, self.h, self.phi0, self.s)
                .map(|layer| GravitySolution::from_layer(&layer, params.phi_m)),
        )
    }

    /// The general solve: Brent on mass conservation, DOP853 on the moving and static laws.
    pub fn solve(&self) -> Result<GravitySolution> {
        Ok(GravitySolution::from_general(&self.general()?.solve()?))
    }

    /// The general solver underneath, for profiles.
    pub fn general(&self) -> Result<GravityShear<'_, C>> {
        GravityShear::new(&self.closure, self.h, self.phi0, self.s)
    }
}
