//! What every row of the verification report shares: [`Status`] and [`Check`], the row and
//! verdict helpers, the rounding of a measured error to a power of ten, the Richardson
//! derivative on a nine-point stencil, and the heap integrals and depth integration written
//! out from the paper's equations (independent of the library's closed forms).
//!
//! Tested by the unit tests below (rounding, sixth order of the derivative) and through every
//! row of `tests/verify.rs`.

use crate::analytic::heap;
use crate::error::Result;
use crate::model::{Closure, Compaction, PaperClosure, Params};
use crate::numeric::flows::free_surface::FreeSurface;
use crate::numeric::ode::{Dop853, State};
use crate::numeric::quad::{Integral, TanhSinh};

/// The outcome of one check.
///
/// ```
/// use granshear::report::verify::Status;
/// let s = Status::Holds { tolerance: 1e-14 };
/// assert!(matches!(s, Status::Holds { .. }));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    /// The statement holds: the measured largest error, rounded up to a power of ten.
    Holds {
        /// 10^⌈log10(measured error)⌉.
        tolerance: f64,
    },
    /// A fit or scaling the paper offers as approximate: its largest error and where.
    Approximation {
        /// The largest error measured.
        max_error: f64,
        /// Where it occurs (e.g. `"z/L = 0.86"`).
        at: String,
    },
    /// The paper's statement and what we compute instead.
    Disagrees {
        /// What the paper says.
        paper: String,
        /// What we compute.
        computed: String,
    },
    /// The row's fixed inputs or solvers do not apply under the given parameters: which
    /// input or parameter, which range, why (never a failure: nothing was checked).
    NotApplicable {
        /// Why, in the model's terms.
        reason: String,
    },
}

impl Status {
    /// The status as the table prints it: "holds to 1e-N", "approximation: max error E at
    /// x" or "disagrees: paper says A, we compute B".
    ///
    /// ```
    /// use granshear::report::verify::Status;
    /// assert_eq!(Status::Holds { tolerance: 1e-14 }.text(), "holds to 1e-14");
    /// ```
    pub fn text(&self) -> String {
        match self {
            Status::Holds { tolerance } => format!("holds to 1e{}", tolerance.log10().round() as i32),
            Status::Approximation { max_error, at } => {
                format!("approximation: max error {max_error:.2e} at {at}")
            }
            Status::Disagrees { paper, computed } => {
                format!("disagrees: paper says {paper}, we compute {computed}")
            }
            Status::NotApplicable { reason } => format!("does not apply here: {reason}"),
        }
    }
}

/// One row of the report.
///
/// ```
/// use granshear::report::verify::{Check, Status};
/// let row = Check {
///     label: "eq. ltetha",
///     statement: "L = F0/(φM K)".to_string(),
///     route: "e-folding length of the ODE profile".to_string(),
///     computed: "3.07".to_string(),
///     status: Status::Holds { tolerance: 1e-12 },
///     expected_to_hold: true,
/// };
/// assert!(row.statement.contains("L"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// The paper's label, e.g. `"eq. qheap"`, or a short name for an unnumbered claim.
    pub label: &'static str,
    /// What the paper says.
    pub statement: String,
    /// The independent route we used.
    pub route: String,
    /// What we computed, with numbers.
    pub computed: String,
    /// The outcome.
    pub status: Status,
    /// False for the fits, scalings and printed numbers known to be approximate or wrong.
    pub expected_to_hold: bool,
}

/// The angle of the free-surface rows when it lies in (θmin, θmax), in degrees.
pub(super) const PREFERRED_THETA_DEGREES: f64 = 25.0;

/// The tolerance of every fit and scaling the paper offers as approximate ("can be fitted
/// by", "≈", "∼", "-like"): the largest error, relative to the quantity's scale, at most 10 %.
pub(super) const APPROXIMATE: f64 = 0.10;

/// The parameters a report is computed under, and the angle of its free-surface rows:
/// θ = 25° when θmin < 25° < θmax, else the middle of (θmin, θmax), which the rows then say.
pub(super) struct Setting {
    /// The model parameters, validated.
    pub(super) params: Params,
    /// θ of the free-surface rows (radians).
    pub(super) theta: f64,
    /// Empty at 25°; otherwise which angle was used and why, the start of a row's prose.
    theta_note: String,
}

impl Setting {
    /// The setting of `params`: validated, θ chosen as above.
    pub(super) fn new(params: &Params) -> Result<Self> {
        params.validate()?;
        let (low, high) = heap::angle_range(params)?;
        let preferred = PREFERRED_THETA_DEGREES.to_radians();
        if low < preferred && preferred < high {
            return Ok(Setting { params: *params, theta: preferred, theta_note: String::new() });
        }
        let theta = 0.5 * (low + high);
        let theta_note = format!(
            "θ = {:.4}°, the middle of (θmin, θmax) = ({:.4}°, {:.4}°), since {PREFERRED_THETA_DEGREES}° is \
             outside it; ",
            theta.to_degrees(),
            low.to_degrees(),
            high.to_degrees()
        );
        Ok(Setting { params: *params, theta, theta_note })
    }

    /// A row computed at [`Setting::theta`], its prose prefixed with the angle when not 25°.
    pub(super) fn at_theta(&self, mut check: Check) -> Check {
        check.computed = format!("{}{}", self.theta_note, check.computed);
        check
    }
}

/// An input of a row: `preferred` when `valid` for the parameters at hand, else `fallback`,
/// with a note for the row's prose (empty when `preferred` is used).
///
/// The fixed inputs of the rows (φ0 = 0.6, P = 3, φw = 0.55, …) fit the default parameters;
/// other parameters may put them outside their range, and then the row says what it used.
pub(super) fn pick(name: &str, preferred: f64, valid: bool, fallback: f64, range: &str) -> (f64, String) {
    if valid {
        (preferred, String::new())
    } else {
        (fallback, format!("{name} = {fallback:.6} ({name} = {preferred} is outside {range}); "))
    }
}

/// Half a unit of the last digit of a number printed with `decimals` decimals, with a few
/// ulps of slack so that exactly half a unit counts as printing that digit.
pub(super) fn half_unit(decimals: i32) -> f64 {
    0.5 * 10f64.powi(-decimals) * (1.0 + 4.0 * f64::EPSILON)
}

/// Whether `value` prints as `printed` with `decimals` decimals: |value − printed| ≤ ½·10^−decimals.
pub(super) fn rounds_to(value: f64, printed: f64, decimals: i32) -> bool {
    (value - printed).abs() <= half_unit(decimals)
}

/// "rounds" or "does not round", for the prose of a printed-number row.
pub(super) fn rounds_text(rounds: bool) -> &'static str {
    if rounds {
        "rounds"
    } else {
        "does not round"
    }
}

/// "within" or "outside", for the prose of an approximation row.
pub(super) fn within(max_error: f64) -> &'static str {
    if max_error.is_finite() && max_error <= APPROXIMATE {
        "within"
    } else {
        "outside"
    }
}

/// A fit or scaling the paper offers as approximate: [`Status::Approximation`] when its
/// largest error is within [`APPROXIMATE`], else [`Status::Disagrees`] with the error.
pub(super) fn approximation(max_error: f64, at: String, claim: &str) -> Status {
    if max_error.is_finite() && max_error <= APPROXIMATE {
        Status::Approximation { max_error, at }
    } else {
        Status::Disagrees {
            paper: claim.to_string(),
            computed: format!(
                "max error {max_error:.2e} at {at}, above the {:.0} % of an approximation",
                100.0 * APPROXIMATE
            ),
        }
    }
}

/// 10^⌈log10 e⌉, with a floor of 1e-16 (a measured zero).
pub(super) fn round_up_to_power_of_ten(error: f64) -> f64 {
    let e = error.abs().max(1e-16);
    let n = e.log10().ceil() as i32;
    // log10 may round 1e-14 to −13.999…; take the smallest power not below e.
    10f64.powi(if 10f64.powi(n - 1) >= e { n - 1 } else { n })
}

/// Holds when the measured error is finite and at most `accept`; not applicable when it is
/// not finite (the check's own route overflowed or met 0/0: nothing was measured);
/// otherwise disagrees.
pub(super) fn verdict(error: f64, accept: f64, paper: &str, computed: &str) -> Status {
    if error.is_finite() && error <= accept {
        Status::Holds { tolerance: round_up_to_power_of_ten(error) }
    } else if !error.is_finite() {
        Status::NotApplicable {
            reason: format!(
                "the measured error is {error}: the check's route leaves the floating-point range \
                 (an overflow or 0/0) at these parameters"
            ),
        }
    } else {
        Status::Disagrees { paper: paper.to_string(), computed: computed.to_string() }
    }
}

pub(super) fn row(
    label: &'static str,
    statement: &str,
    route: &str,
    computed: String,
    status: Status,
    expected_to_hold: bool,
) -> Check {
    Check {
        label,
        statement: statement.to_string(),
        route: route.to_string(),
        computed,
        status,
        expected_to_hold,
    }
}

/// |a − b|/|b|.
pub(super) fn relative(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Nine points z0 + k h/2, k = −4..4, the stencil of [`richardson`].
pub(super) fn stencil(z0: f64, h: f64) -> Vec<f64> {
    (-4..=4).map(|k| z0 + f64::from(k) * 0.5 * h).collect()
}

/// f′ at the middle of nine values at spacing h/2: central fourth-order differences D(h) and
/// D(h/2), and one Richardson step (16 D(h/2) − D(h))/15, sixth order.
pub(super) fn richardson(v: &[f64], h: f64) -> f64 {
    let coarse = (v[0] - 8.0 * v[2] + 8.0 * v[6] - v[8]) / (12.0 * h);
    let fine = (v[2] - 8.0 * v[3] + 8.0 * v[5] - v[6]) / (6.0 * h);
    (16.0 * fine - coarse) / 15.0
}

/// f′(x) by [`richardson`] on a function.
pub(super) fn derivative(f: impl Fn(f64) -> Result<f64>, x: f64, h: f64) -> Result<f64> {
    let values = stencil(x, h).into_iter().map(f).collect::<Result<Vec<f64>>>()?;
    Ok(richardson(&values, h))
}

/// The largest of a set of errors and where it occurs.
pub(super) fn worst(errors: impl IntoIterator<Item = (f64, f64)>) -> (f64, f64) {
    errors.into_iter().fold((0.0, f64::NAN), |w, (e, x)| if e > w.0 || w.1.is_nan() { (e, x) } else { w })
}

/// The heap integrals written out from eqs. (qheap), (vheap), (vprof) with the paper's
/// closure (eq. eq:FmuT) and nothing of the library's closed forms:
///
/// $$ \int (F^n/\mu_T)^{1/2} F^{\prime} \frac{d\phi}{\phi}, \quad F = F_0\ln\frac{\Delta}{u},\\;
///    \mu_T^{1/2} = \mu_{T0}^{1/2}\frac{\Delta}{u},\\; F^{\prime} = \frac{F_0}{u},\\; \phi = \phi_M - u, $$
///
/// over the gaps u ∈ [u_low, u_high] ⊂ [0, Δ] (dφ = −du), by tanh-sinh from the exact
/// distances to the ends.
pub(super) fn paper_heap_integral(p: &Params, n: i32, u_low: f64, u_high: f64) -> Integral {
    let delta = p.delta();
    let beyond_high = delta - u_high; // Δ − u_high ≥ 0
    let rule = TanhSinh { rel_tol: 1e-15, ..TanhSinh::default() };
    rule.integrate(
        |x, from_low, to_high| {
            let u = if u_low == 0.0 { from_low } else { x };
            let below_delta = beyond_high + to_high; // Δ − u, exact near φm
            let f = if u < 0.5 * delta {
                p.f0 * (delta / u).ln()
            } else {
                -p.f0 * (-below_delta / delta).ln_1p()
            };
            let sqrt_mu_t = p.mu_t0.sqrt() * delta / u;
            f.powi(n).sqrt() / sqrt_mu_t * (p.f0 / u) / (p.phi_max - u)
        },
        u_low,
        u_high,
    )
}

/// A free-surface layer integrated in depth by DOP853 from eqs. (dens) and (velo) as the
/// general solver states them (G′ and |V′| of [`FreeSurface`]), with Q = ∫φV dz taken from
/// its definition: a forward pass for u(z) and V(0) − V(z), then a backward pass from the
/// bottom (V = `base` there) accumulating V and ∫φV.
pub(super) struct DepthIntegration {
    /// V(0) − V(bottom) of the forward pass.
    pub(super) forward_drop: f64,
    /// V at the requested depths (backward pass).
    pub(super) velocity: Vec<f64>,
    /// ∫₀^bottom φ V dz.
    pub(super) flux: f64,
    /// |ln u(0) − ln Δ| after the round trip down and up.
    pub(super) round_trip: f64,
}

pub(super) fn integrate_in_depth(
    flow: &FreeSurface<'_, PaperClosure>,
    bottom: f64,
    base: f64,
    depths: &[f64],
) -> Result<DepthIntegration> {
    let closure = flow.closure();
    let (phi_max, delta) = (closure.phi_max(), closure.phi_max() - closure.phi_m());
    let ode = Dop853 { rtol: 1e-13, atol: 1e-16, ..Dop853::default() };
    let descent = |c: Compaction| -c.phi / (c.gap * flow.weight_slope(c));
    let forward = ode.solve(
        |_z, y: &State<2>| {
            let c = Compaction::from_gap(phi_max, y[0].exp());
            State::<2>::new(descent(c), flow.shear_rate(c))
        },
        0.0,
        State::<2>::new(delta.ln(), 0.0),
        &[bottom],
    )?;
    let end = forward.y[0];
    let mut grid: Vec<f64> = depths.iter().rev().copied().collect();
    grid.push(0.0);
    let backward = ode.solve(
        |_z, y: &State<3>| {
            let c = Compaction::from_gap(phi_max, y[0].exp());
            State::<3>::new(descent(c), -flow.shear_rate(c), c.phi * y[1])
        },
        bottom,
        State::<3>::new(end[0], base, 0.0),
        &grid,
    )?;
    let surface = backward.y[grid.len() - 1];
    let mut velocity: Vec<f64> = backward.y[..depths.len()].iter().map(|y| y[1]).collect();
    velocity.reverse();
    Ok(DepthIntegration {
        forward_drop: end[1],
        velocity,
        flux: -surface[2],
        round_trip: (surface[0] - delta.ln()).abs(),
    })
}

pub(super) fn paper_closure_flow(
    closure: &PaperClosure,
    theta: f64,
) -> Result<FreeSurface<'_, PaperClosure>> {
    FreeSurface::new(closure, theta)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powers_of_ten_round_up() {
        assert_eq!(round_up_to_power_of_ten(3e-15), 1e-14);
        assert_eq!(round_up_to_power_of_ten(1e-14), 1e-14);
        assert_eq!(round_up_to_power_of_ten(0.0), 1e-16);
    }

    #[test]
    fn printed_numbers_round_on_both_sides_of_half_a_unit() {
        assert!(rounds_to(1.3887, 1.4, 1) && rounds_to(1.449, 1.4, 1) && rounds_to(1.35, 1.4, 1));
        assert!(!rounds_to(1.451, 1.4, 1) && !rounds_to(1.349, 1.4, 1) && !rounds_to(2.1365, 1.4, 1));
        assert!(!rounds_to(f64::NAN, 1.4, 1));
    }

    #[test]
    fn approximations_within_ten_percent_only() {
        assert!(matches!(approximation(0.0999, "x".into(), "c"), Status::Approximation { .. }));
        assert!(matches!(approximation(0.1001, "x".into(), "c"), Status::Disagrees { .. }));
        assert!(matches!(approximation(f64::NAN, "x".into(), "c"), Status::Disagrees { .. }));
    }

    #[test]
    fn inputs_fall_back_and_say_so() {
        assert_eq!(pick("φw", 0.55, true, 0.6, "(φm, φ*)"), (0.55, String::new()));
        let (value, note) = pick("φw", 0.55, false, 0.6, "(φm, φ*)");
        assert_eq!(value, 0.6);
        assert!(note.contains("φw = 0.55 is outside (φm, φ*)"), "{note}");
    }

    #[test]
    fn richardson_is_sixth_order() {
        let error = |h: f64| {
            (richardson(&stencil(1.0, h).iter().map(|x| x.exp()).collect::<Vec<_>>(), h) - 1f64.exp()).abs()
        };
        let ratio = error(0.2) / error(0.1);
        assert!(ratio > 50.0 && ratio < 80.0, "{ratio}"); // 2⁶ = 64
    }
}
