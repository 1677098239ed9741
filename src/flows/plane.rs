//! Plane shear without gravity (section "Without gravity"), as one problem: a layer of
//! uniform compaction φ0 under shear stress S. For any closure the balance is algebraic
//! (eqs. tzzbis, txz at fixed φ0): P = ((μN/μT) S + F)/(1 + μ μN/μT) and
//! γ̇ = μT^{−1/2} (S − μP)^{1/2} where S > μF, else P = F and γ̇ = 0.

use super::Estimate;
use crate::analytic::plane::PlaneShear;
use crate::error::{check, Range, Result};
use crate::model::{AnyClosure, Closure, ClosureSpec, Compaction, Params};

/// Plane shear of a layer at φ0 under S, for a closure.
///
/// ```
/// use granshear::{Params, flows::plane::PlaneFlow, model::ClosureSpec};
/// let plane = PlaneFlow::new(&Params::default(), ClosureSpec::Paper, 0.6, 1.5)?;
/// let (exact, general) = (plane.closed_form().unwrap(), plane.solve());
/// assert!((general.pressure.value / exact.pressure.value - 1.0).abs() < 1e-14);
/// assert!((general.shear_rate.value / exact.shear_rate.value - 1.0).abs() < 1e-14);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct PlaneFlow<C: Closure = AnyClosure> {
    closure: C,
    compaction: Compaction,
    s: f64,
    closed: Option<PlaneShear>,
}

/// What plane shear gives.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PlaneSolution {
    /// P(S), the plate pressure.
    pub pressure: Estimate,
    /// dV/dz, the uniform shear rate (0 at rest).
    pub shear_rate: Estimate,
    /// S/P, the effective friction.
    pub friction: Estimate,
}

impl PlaneFlow<AnyClosure> {
    /// φm < φ0 < φM, S ≥ 0.
    ///
    /// ```
    /// use granshear::{Params, flows::plane::PlaneFlow, model::ClosureSpec};
    /// assert!(PlaneFlow::new(&Params::default(), ClosureSpec::Paper, 0.65, 1.0).is_err());
    /// ```
    pub fn new(params: &Params, spec: ClosureSpec, phi0: f64, s: f64) -> Result<Self> {
        let closed = if spec.is_paper() { Some(PlaneShear::new(params, phi0, s)?) } else { None };
        let flow = PlaneFlow::with_closure(spec.build(params)?, phi0, s)?;
        Ok(PlaneFlow { closed, ..flow })
    }
}

impl<C: Closure> PlaneFlow<C> {
    /// Any closure (no closed form).
    pub fn with_closure(closure: C, phi0: f64, s: f64) -> Result<Self> {
        let dense = Range::open(closure.phi_m(), closure.phi_max());
        check("phi0", phi0, dense, "(phi_m, phi_max)")?;
        check("s", s, Range::at_least(0.0), "")?;
        let compaction = Compaction::from_phi(closure.phi_max(), phi0);
        Ok(PlaneFlow { closure, compaction, s, closed: None })
    }

    /// The closed forms of the paper's closure.
    pub fn closed_form(&self) -> Option<PlaneSolution> {
        self.closed.map(|plane| PlaneSolution {
            pressure: Estimate::exact(plane.pressure()),
            shear_rate: Estimate::exact(plane.shear_rate()),
            friction: Estimate::exact(plane.friction()),
        })
    }

    /// The algebraic balance for any closure (see the module docs); it cannot fail.
    pub fn solve(&self) -> PlaneSolution {
        let (cl, c, s) = (&self.closure, self.compaction, self.s);
        let rest = cl.contact_stress(c);
        let (pressure, rate) = if s <= cl.friction(c) * rest {
            (rest, 0.0)
        } else {
            let ratio = cl.dilatancy(c);
            let pressure = (ratio * s + rest) / (1.0 + cl.friction(c) * ratio);
            (pressure, cl.shear_mobility(c) * (s - cl.friction(c) * pressure).max(0.0).sqrt())
        };
        PlaneSolution {
            pressure: Estimate::exact(pressure),
            shear_rate: Estimate::exact(rate),
            friction: Estimate::exact(s / pressure),
        }
    }
}
