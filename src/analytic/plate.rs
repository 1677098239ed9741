//! Flow on a rough inclined plate (section "Chute on rough plates"): the heap's law in a
//! core layer of thickness h above a slip velocity Vs.
//!
//! The exact flux (eq. qplate) is an incomplete heap integral, solved in
//! `numeric`; here is its small-h form (eq. qsimp), where φ ≈ φm, F ≈ φm K z and
//! V′ ≈ −(s φm z/μT0)^{1/2} across the whole layer.

use super::heap::Heap;
use crate::error::{check, Range, Result};
use crate::model::Params;

/// A core layer of thickness h (grain diameters) sliding at Vs (units √(gD)) on a plate
/// inclined at θ.
///
/// ```
/// use granshear::{Params, analytic::plate::Plate};
/// let plate = Plate::new(&Params::default(), 0.45, 2.0, 0.1)?;
/// assert!(plate.flux_small_h() > 0.5 * 0.1 * 2.0);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plate {
    heap: Heap,
    h: f64,
    vs: f64,
}

impl Plate {
    /// θ in (θmin, θmax), h > 0, Vs ≥ 0.
    ///
    /// ```
    /// use granshear::{Params, analytic::plate::Plate};
    /// assert!(Plate::new(&Params::default(), 0.45, -1.0, 0.0).is_err());
    /// ```
    pub fn new(params: &Params, theta: f64, h: f64, vs: f64) -> Result<Self> {
        let heap = Heap::new(params, theta)?;
        check("h", h, Range::positive_from(0.0), "")?;
        check("vs", vs, Range::at_least(0.0), "")?;
        Ok(Plate { heap, h, vs })
    }

    /// The heap of the same angle, whose law holds in the core layer.
    ///
    /// ```
    /// use granshear::{Params, analytic::plate::Plate};
    /// assert_eq!(Plate::new(&Params::default(), 0.45, 2.0, 0.0)?.heap().theta(), 0.45);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn heap(&self) -> &Heap {
        &self.heap
    }

    /// The core thickness h.
    ///
    /// ```
    /// use granshear::{Params, analytic::plate::Plate};
    /// assert_eq!(Plate::new(&Params::default(), 0.45, 2.0, 0.0)?.thickness(), 2.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn thickness(&self) -> f64 {
        self.h
    }

    /// The slip velocity Vs.
    ///
    /// ```
    /// use granshear::{Params, analytic::plate::Plate};
    /// assert_eq!(Plate::new(&Params::default(), 0.45, 2.0, 0.3)?.slip_velocity(), 0.3);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn slip_velocity(&self) -> f64 {
        self.vs
    }

    /// The small-h flux (eq. qsimp), valid for h/L(θ) ≲ 0.2:
    ///
    /// $$ Q_{plate} \approx \phi_m V_s h + \frac25 \phi_m^{3/2}
    ///    \left(\frac{\sin\theta - \mu\cos\theta}{\mu_{T0}}\right)^{1/2} h^{5/2}. $$
    ///
    /// ```
    /// use granshear::{Params, analytic::plate::Plate};
    /// let p = Params::default();
    /// let (q1, q2) = (Plate::new(&p, 0.45, 0.01, 0.0)?.flux_small_h(),
    ///                 Plate::new(&p, 0.45, 0.02, 0.0)?.flux_small_h());
    /// assert!((q2 / q1 - 2f64.powf(2.5)).abs() < 1e-12); // the h^{5/2} law
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn flux_small_h(&self) -> f64 {
        let p = self.heap.params();
        let bagnold = 0.4 * p.phi_m.powf(1.5) * (self.heap.driving_factor() / p.mu_t0).sqrt();
        p.phi_m * self.vs * self.h + bagnold * self.h.powf(2.5)
    }
}
