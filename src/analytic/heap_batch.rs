//! A batch kernel for the heap's closed forms over many angles: L(θ) (eq. ltetha), V(0)
//! (eq. vheap) and Q (eq. qheap) for one parameter set, the batch path of
//! `granshear.eval("heap-…", theta=array)` and of any Rust caller with many angles.
//!
//! Why: an array call should cost about what the NumPy closed form s^{1/2} K^{-5/2} c_Q
//! costs, while keeping every digit near θmin and θmax, where that form cancels.
//! [`Heap`](super::heap::Heap) keeps the digits by forming tanθ − μ and tanθmax − tanθ in
//! double-double when either is small (≈ 500 ns an angle). Here the two small factors come
//! from the angle differences instead, with θmin = atan μ and θmax = atan(μ + μT/μN) held
//! in double-double once per parameter set:
//!
//! $$ s = \sin\theta - \mu\cos\theta = \frac{\sin(\theta - \theta_{min})}{\cos\theta_{min}},
//!    \qquad K = \frac{\mu_N}{\mu_T}(\tan\theta_{max} - \tan\theta)
//!      = \frac{\mu_N}{\mu_T}\frac{\sin(\theta_{max} - \theta)}{\cos\theta\\,\cos\theta_{max}}. $$
//!
//! θ − θmin and θmax − θ are each two correctly rounded operations on the double θ, so both
//! factors keep full relative precision (a few ulps) over the whole of (θmin, θmax), for
//! three libm calls an angle. The values agree with `Heap`'s to a few ulps, not bit for
//! bit. How tested: `tests/heap_fast.rs` holds the kernel against the mpmath references
//! (within 1e-14, edges included) and against `Heap`; `python/tests/test_broadcast.py`
//! through the Python package. Angles outside the open range give `None`: the caller asks
//! `Heap`, which names them.

use super::heap;
use crate::error::Error;
use crate::model::Params;
use crate::special::double_double::{tan as tan_dd, DoubleDouble};

/// Which closed form the kernel returns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeapColumn {
    /// L(θ) = F0/(φM K) (eq. ltetha).
    Thickness,
    /// V_heap(0) = (s/μT0)^{1/2} (F0/K)^{3/2} c_V (eq. vheap).
    SurfaceVelocity,
    /// Q_heap = (s/μT0)^{1/2} (F0/K)^{5/2} c_Q (eq. qheap).
    Flux,
}

/// atan of a double-double t: the double atan, then one Newton step on tan x = t in
/// double-double (its error is the square of the double's, below 1e-31).
fn atan_dd(t: DoubleDouble) -> DoubleDouble {
    let hi = t.to_f64().atan();
    let residual = (t - tan_dd(hi)).to_f64();
    DoubleDouble::two_sum(hi, residual / (1.0 + t.to_f64() * t.to_f64()))
}

/// The angle-free part of the heap's closed forms for one parameter set.
pub struct HeapKernel {
    column: HeapColumn,
    theta_min: DoubleDouble,
    theta_max: DoubleDouble,
    cos_min: f64,
    cos_max: f64,
    params: Params,
    /// c_V or c_Q (1 for the thickness), the library's exact series.
    coefficient: f64,
}

impl HeapKernel {
    /// The kernel of one column for a valid parameter set.
    ///
    /// ```
    /// use granshear::{Params, analytic::{heap::Heap, heap_batch::{HeapColumn, HeapKernel}}};
    /// let kernel = HeapKernel::new(&Params::default(), HeapColumn::Flux)?;
    /// let (fast, exact) = (kernel.at(0.45).unwrap(), Heap::new(&Params::default(), 0.45)?.flux());
    /// assert!((fast / exact - 1.0).abs() < 1e-14);
    /// assert_eq!(kernel.at(0.1), None); // below θmin
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn new(params: &Params, column: HeapColumn) -> Result<Self, Error> {
        params.validate()?;
        let tan_max =
            DoubleDouble::from(params.mu) + DoubleDouble::from(1.0) / DoubleDouble::from(params.dilatancy);
        let coefficient = match column {
            HeapColumn::Thickness => 1.0,
            HeapColumn::SurfaceVelocity => heap::velocity_coefficient(params)?,
            HeapColumn::Flux => heap::flux_coefficient(params)?,
        };
        let tan_max_f = tan_max.to_f64();
        Ok(HeapKernel {
            column,
            theta_min: atan_dd(DoubleDouble::from(params.mu)),
            theta_max: atan_dd(tan_max),
            cos_min: 1.0 / (1.0 + params.mu * params.mu).sqrt(),
            cos_max: 1.0 / (1.0 + tan_max_f * tan_max_f).sqrt(),
            params: *params,
            coefficient,
        })
    }

    /// The column at θ (radians), or `None` if θ is not inside (θmin, θmax) (or NaN).
    #[inline]
    pub fn at(&self, theta: f64) -> Option<f64> {
        let above = (theta - self.theta_min.hi) - self.theta_min.lo;
        let below = (self.theta_max.hi - theta) + self.theta_max.lo;
        if !(above > 0.0 && below > 0.0) {
            return None;
        }
        let p = &self.params;
        let k = p.dilatancy * below.sin() / (theta.cos() * self.cos_max);
        let ratio = p.f0 / k;
        Some(match self.column {
            HeapColumn::Thickness => p.f0 / (p.phi_max * k),
            HeapColumn::SurfaceVelocity => {
                (above.sin() / (self.cos_min * p.mu_t0)).sqrt() * ratio * ratio.sqrt() * self.coefficient
            }
            HeapColumn::Flux => {
                (above.sin() / (self.cos_min * p.mu_t0)).sqrt()
                    * ratio
                    * ratio
                    * ratio.sqrt()
                    * self.coefficient
            }
        })
    }
}
