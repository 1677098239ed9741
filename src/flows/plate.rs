//! The rough inclined plate: a layer of height h on a plate at θ sliding at Vs.

use crate::analytic::plate::Plate as ClosedPlate;
use crate::error::Result;
use crate::model::{PaperClosure, Params};
use crate::numeric::free_surface::FreeSurface;

/// The relative error of the small-h flux (eq. qsimp) against the exact plate flux
/// (eq. qplate) for the paper's closure: (Q_qsimp − Q_plate)/Q_plate.
///
/// ```
/// use granshear::{Params, flows::plate::small_h_error};
/// let p = Params::default();
/// let (thin, thick) = (small_h_error(&p, 0.45, 0.01, 0.0)?, small_h_error(&p, 0.45, 1.0, 0.0)?);
/// assert!(thin.abs() < thick.abs());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn small_h_error(params: &Params, theta: f64, h: f64, vs: f64) -> Result<f64> {
    let small_h = ClosedPlate::new(params, theta, h, vs)?.flux_small_h();
    let closure = PaperClosure::new(*params)?;
    let exact = FreeSurface::new(&closure, theta)?.plate_flux(h, vs)?.value;
    Ok((small_h - exact) / exact)
}
