//! The integration loop shared by every public entry point of [`super::Dop853`]:
//! attempt a step, then either reject it (one path, whatever the cause) or accept
//! it, propagate the error estimates, record the output points it covers and stop
//! at `x_end` or at an event.

use super::controller::{error_factor, initial_step, next_step, Interval, Rejection};
use super::dense::Dense;
use super::event::{check_event, locate, EventFn};
use super::solution::{Event, Solution};
use super::step::{is_finite, stages, Rhs, Tolerance, Trial};
use super::State;
use crate::error::{check, Error, Range};

/// Name of the method in [`Error::NoConvergence`].
pub(super) const METHOD: &str = "DOP853 integration";

/// The initial value problem of one run: `y(x0) = y0`, output wanted at `x_out`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Problem<'a, const N: usize> {
    pub(super) x0: f64,
    pub(super) y0: State<N>,
    pub(super) x_out: &'a [f64],
}

/// How one run works: tolerances, the step budget and the first step.
#[derive(Debug, Clone, Copy)]
pub(super) struct Settings {
    pub(super) tol: Tolerance,
    /// Most attempted steps (accepted plus rejected).
    pub(super) max_steps: u32,
    /// Magnitude of the first step, or `None` for HINIT.
    pub(super) first_step: Option<f64>,
}

/// One output point as recorded by a run.
pub(super) struct Record<const N: usize> {
    pub(super) x: f64,
    pub(super) y: State<N>,
    /// Accumulated local error estimates up to the point (or, after
    /// `solve_with_global_estimate`, the difference of the two runs).
    pub(super) local: State<N>,
    /// Accumulated rounding bound up to the point.
    pub(super) rounding: State<N>,
}

/// What a run produced, before the error estimates are combined into a [`Solution`].
pub(super) struct Run<const N: usize> {
    pub(super) records: Vec<Record<N>>,
    pub(super) event: Option<Record<N>>,
    pub(super) evaluations: u32,
    pub(super) steps: u32,
    pub(super) rejected: u32,
}

impl<const N: usize> Record<N> {
    /// The error estimate of a plain run: accumulated local errors plus rounding.
    pub(super) fn total_error(&self) -> State<N> {
        self.local + self.rounding
    }
}

impl<const N: usize> Run<N> {
    /// The solution, with `err(record)` as the error estimate of each point.
    pub(super) fn into_solution(self, err: impl Fn(&Record<N>) -> State<N>) -> Solution<N> {
        let y_error: Vec<State<N>> = self.records.iter().map(&err).collect();
        let event = self.event.map(|r| Event { x: r.x, y: r.y, y_error: err(&r) });
        let mut error_estimate = y_error.iter().map(|e| e.max()).fold(0.0, f64::max);
        if let Some(e) = &event {
            error_estimate = error_estimate.max(e.y_error.max());
        }
        Solution {
            x: self.records.iter().map(|r| r.x).collect(),
            y: self.records.iter().map(|r| r.y).collect(),
            y_error,
            evaluations: self.evaluations,
            steps: self.steps,
            rejected: self.rejected,
            error_estimate,
            event,
        }
    }
}

pub(super) fn check_state<const N: usize>(name: &'static str, y: &State<N>) -> Result<(), Error> {
    for v in y.iter() {
        check(name, *v, Range::open(f64::NEG_INFINITY, f64::INFINITY), "(every component must be finite)")?;
    }
    Ok(())
}

/// Checks `x0` and `x_out`; returns `x_end` and the direction (+1, −1, or 0 when
/// every point equals `x0`).
fn check_grid(x0: f64, x_out: &[f64]) -> Result<(f64, f64), Error> {
    let finite = Range::open(f64::NEG_INFINITY, f64::INFINITY);
    check("x0", x0, finite, "")?;
    let Some(&x_end) = x_out.last() else {
        return Err(Error::out_of_range(
            "x_out.len()",
            0.0,
            Range::at_least(1.0),
            "(at least one output point is needed)",
        ));
    };
    for &v in x_out {
        check("x_out", v, finite, "(every output point must be finite)")?;
    }
    let dir = if x_end > x0 {
        1.0
    } else if x_end < x0 {
        -1.0
    } else {
        0.0
    };
    let mut prev = x0;
    for &v in x_out {
        let range = if dir >= 0.0 { Range::closed(prev, x_end) } else { Range::closed(x_end, prev) };
        check(
            "x_out",
            v,
            range,
            "(x_out must be sorted in the direction of integration, from x0 to its last point)",
        )?;
        prev = v;
    }
    Ok((x_end, dir))
}

/// A step that passed the error test and whose evaluations were all finite.
struct Accepted<const N: usize> {
    y_new: State<N>,
    /// `f(x_new, y_new)`, the next step's first stage (FSAL).
    k13: State<N>,
    /// Componentwise local error estimate of the step.
    local: State<N>,
    /// `|h|·Σ|bⱼ||kⱼ|`, for the rounding bound.
    update_magnitude: State<N>,
    /// `err^(1/8)`, which sizes the next step.
    fac11: f64,
    /// Growth rate of perturbations measured in the step, if measurable.
    rate: Option<f64>,
    /// The step's dense output, if it contains an output point or an event.
    dense: Option<Dense<N>>,
    /// `g(x_new, y_new)` (0 without an event function) and whether `g` changed sign.
    g_new: f64,
    crossed: bool,
}

/// Attempts one step: its stages, error test, FSAL evaluation, event function and,
/// if the step contains an output point (`inside`) or an event, its dense output.
/// `Err` only for a non-finite event function; a step that fails is a [`Rejection`].
fn attempt<const N: usize, F>(
    rhs: &mut Rhs<'_, F>,
    event: Option<&mut EventFn<'_, N>>,
    trial: &Trial<'_, N>,
    tol: Tolerance,
    g_old: f64,
    inside: bool,
) -> Result<Result<Accepted<N>, Rejection>, Error>
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let Trial { x_new, h, y, .. } = *trial;
    let Some(st) = stages(rhs, trial) else {
        return Ok(Err(Rejection::NonFiniteRhs));
    };
    let (err, local) = st.error(y, h, tol);
    if err.is_nan() {
        return Ok(Err(Rejection::NonFiniteError));
    }
    let fac11 = error_factor(err);
    if err > 1.0 {
        return Ok(Err(Rejection::ErrorTooLarge { fac11 }));
    }
    // Accepted by the error test; the FSAL evaluation (and, if needed, the dense
    // output stages) must also be finite before the step is committed.
    let k13 = rhs.eval(x_new, &st.y_new);
    if !is_finite(&k13) {
        return Ok(Err(Rejection::NonFiniteRhs));
    }
    let y_new = st.y_new;
    let mut g_new = 0.0;
    let mut crossed = false;
    if let Some(g) = event {
        g_new = check_event(g(x_new, &y_new))?;
        crossed = g_new == 0.0 || (g_new > 0.0) != (g_old > 0.0);
    }
    let update_magnitude = st.update_magnitude;
    let rate = st.growth_rate(&k13);
    let dense = if inside || crossed {
        let Some(d) = st.dense(rhs, trial, &k13) else {
            return Ok(Err(Rejection::NonFiniteRhs));
        };
        Some(d)
    } else {
        None
    };
    Ok(Ok(Accepted { y_new, k13, local, update_magnitude, fac11, rate, dense, g_new, crossed }))
}

/// Integrates `problem` with `f` (and the event function, if any) under `settings`.
pub(super) fn integrate<const N: usize, F>(
    f: &mut F,
    mut event: Option<EventFn<'_, N>>,
    problem: Problem<'_, N>,
    settings: Settings,
) -> Result<Run<N>, Error>
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let Problem { x0, y0, x_out } = problem;
    let (x_end, dir) = check_grid(x0, x_out)?;
    check_state("y0", &y0)?;
    let mut rhs = Rhs { f, count: 0 };
    let zero = State::<N>::zeros();
    let mut run =
        Run { records: Vec::with_capacity(x_out.len()), event: None, evaluations: 0, steps: 0, rejected: 0 };
    let mut next = 0;
    // Output points at x0 get the initial value itself.
    while next < x_out.len() && x_out[next] == x0 {
        run.records.push(Record { x: x0, y: y0, local: zero, rounding: zero });
        next += 1;
    }
    let mut g_old = 0.0;
    if let Some(g) = event.as_mut() {
        g_old = check_event(g(x0, &y0))?;
        if g_old == 0.0 {
            run.event = Some(Record { x: x0, y: y0, local: zero, rounding: zero });
            // The condition already holds at the start: nothing beyond x0 is reached.
            run.records.truncate(next);
            return Ok(run);
        }
    }
    if next == x_out.len() {
        return Ok(run);
    }

    let mut k1 = rhs.eval(x0, &y0);
    for v in k1.iter() {
        check(
            "f(x0, y0)",
            *v,
            Range::open(f64::NEG_INFINITY, f64::INFINITY),
            "(the right-hand side must be finite at the initial point)",
        )?;
    }
    let interval = Interval { x0, x_end, dir, span: (x_end - x0).abs() };
    let mut h = match settings.first_step {
        Some(h) => h.min(interval.span),
        None => initial_step(&mut rhs, &interval, &y0, &k1, settings.tol),
    } * dir;
    // Below this the step no longer changes x meaningfully.
    let h_min = 10.0 * f64::EPSILON * x0.abs().max(x_end.abs());

    let mut x = x0;
    let mut y = y0;
    let mut local_acc = zero;
    let mut rounding_acc = zero;
    // Last measured growth rate of perturbations (see Stages::growth_rate); kept when
    // a step cannot measure it.
    let mut rate = 0.0;
    let mut attempts: u32 = 0;
    let mut reject = false;
    let mut last_non_finite: Option<f64> = None;

    loop {
        if attempts >= settings.max_steps {
            run.evaluations = rhs.count;
            return Err(Error::NoConvergence {
                method: METHOD,
                detail: format!(
                    "more than max_steps = {} steps needed; stopped at x = {x} on the way to {x_end}",
                    settings.max_steps
                ),
            });
        }
        // An interval shorter than h_min (x_end a few ulps from x, as when an output
        // point sits next to a localization depth) is crossed in one step.
        let remaining = (x_end - x).abs();
        if h.is_nan() || (h.abs() <= h_min && remaining > h_min) {
            let why = match last_non_finite {
                Some(xn) if reject => {
                    format!(" (the right-hand side was not finite in the step from x = {xn})")
                }
                _ => String::new(),
            };
            return Err(Error::NoConvergence {
                method: METHOD,
                detail: format!("step size underflow, |h| = {:e} at x = {x}{why}", h.abs()),
            });
        }
        let mut last = false;
        if remaining <= h_min || (x + 1.01 * h - x_end) * dir > 0.0 {
            h = x_end - x;
            last = true;
        }
        let x_new = if last { x_end } else { x + h };
        // Step by what x really advances: x + h is rounded to the grid of doubles near
        // x (an ulp is 1.2e-10 at x = 1e6), and integrating over h while moving x by
        // fl(x + h) − x would add that mismatch to the error at every step.
        h = x_new - x;
        attempts += 1;

        let inside = next < x_out.len() && (x_out[next] - x_new) * dir < 0.0;
        let trial = Trial { x, x_new, h, y: &y, k1: &k1 };
        let step = match attempt(&mut rhs, event.as_mut(), &trial, settings.tol, g_old, inside)? {
            Ok(step) => step,
            Err(rejection) => {
                // The one rejection path: count it, remember a non-finite f for the
                // underflow message, and retry shorter without growing next time.
                run.rejected += 1;
                if let Rejection::NonFiniteRhs = rejection {
                    last_non_finite = Some(x);
                }
                reject = true;
                h = rejection.retry(h);
                continue;
            }
        };

        run.steps += 1;
        if let Some(r) = step.rate {
            rate = r;
        }
        // Propagate the errors made so far through this step, then add its own.
        // Only growth is applied (factor ≥ 1): contraction is not relied upon, since
        // the rate is measured in one direction only and can be non-representative.
        let growth = (rate * h).max(0.0).exp();
        local_acc = local_acc * growth + step.local;
        rounding_acc *= growth;
        // Rounding of the update y + h·Σbⱼkⱼ: half an ulp of the sum plus the sum of
        // the magnitudes of its terms times ε.
        rounding_acc += (step.y_new.abs() + step.update_magnitude) * f64::EPSILON;

        // Where this step's output ends: at the event if there is one in it.
        let mut stop_at = x_new;
        if step.crossed {
            let (x_ev, y_ev, interpolation) = match step.dense.as_ref() {
                Some(d) if step.g_new != 0.0 => {
                    let (x_ev, y_ev) = locate(event.as_mut(), d, x, x_new, g_old, step.g_new)?;
                    (x_ev, y_ev, d.error_at(x_ev))
                }
                _ => (x_new, step.y_new, zero),
            };
            stop_at = x_ev;
            run.event =
                Some(Record { x: x_ev, y: y_ev, local: local_acc + interpolation, rounding: rounding_acc });
        }
        while next < x_out.len() && (x_out[next] - stop_at) * dir <= 0.0 {
            let xk = x_out[next];
            let (yk, interpolation) = match step.dense.as_ref() {
                Some(d) if xk != x_new => (d.at(xk), d.error_at(xk)),
                _ => (step.y_new, zero),
            };
            run.records.push(Record {
                x: xk,
                y: yk,
                local: local_acc + interpolation,
                rounding: rounding_acc,
            });
            next += 1;
        }
        if step.crossed || last || next == x_out.len() {
            run.evaluations = rhs.count;
            return Ok(run);
        }

        h = next_step(h, step.fac11, reject, &interval);
        reject = false;
        x = x_new;
        y = step.y_new;
        k1 = step.k13;
        g_old = step.g_new;
    }
}
