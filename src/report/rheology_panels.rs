//! The "Beyond the paper" figures: the paper's model beside Jop's μ(I) rheology and the
//! glass-bead data laws, on the same flows, for the scenes of `reports/scenes/`.
//!
//! Why: a physicist will ask how the model compares with the rheology most of the field
//! uses and with measurements. Each function here draws one comparison and returns, beside
//! its panels, the sentences its caption needs, every number in them computed from the
//! curves it drew (misfits, widths, limits), so the report never states a number that the
//! figure does not carry.
//!
//! What:
//! - [`friction_law`]: the model's plane-shear friction μ_eff(I) = S/P at several P
//!   ([`plane_effective_friction`]) beside μ(I) = μs + (μ2 − μs) I/(I0 + I), and the model's
//!   small-I law μ_eff ≈ μ + c I² ([`low_inertia_law`]);
//! - [`flow_rule`]: the Froude number Fr = ū/√(g h cosθ) of a layer on a rough incline
//!   against h/h_stop(θ): the model's no-slip plate layer (ū = Q_plate/G(φ(h)), as `report::calibration::plate_mean_velocity`), μ(I)'s
//!   Bagnold layer ([`Incline`]) and the glass-bead flow rule Fr = β h/h_stop
//!   ([`GlassBeads`]), with the local exponent d ln Q/d ln h;
//! - [`chute_profiles`] and [`chute_widths`]: the vertical chute of both models at the same
//!   pressure, profiles and the plug and shear-layer widths against P;
//! - [`heap_statement`]: the line saying that μ(I) has no heap profile, from the library's
//!   own typed error.
//!
//! The model's parameters are the caller's (the scenes calibrate μ and μN/μT to μ(I) by
//! [`calibrated_params`] and say so). How tested: `tests/scenes.rs` runs the beyond-the-paper
//! scenes and checks the limits stated here (μ_eff between μ and μ + μT/μN, μ(I) and the
//! data law at Fr ∝ h, the exponents 5/2), and `reproduce` regenerates them byte for byte.

use super::figure::{Panel, Role, Series};
use crate::analytic::chute::{layer_length, VerticalChute};
use crate::analytic::glass_beads::GlassBeads;
use crate::analytic::mu_i::{chute::Chute, heap, incline::Incline};
use crate::error::Result;
use crate::model::mu_i::MuIParams;
use crate::model::{Closure, PaperClosure, Params};
use crate::numeric::flows::chute::ChuteSolver;
use crate::numeric::flows::free_surface::FreeSurface;
use crate::numeric::flows::friction_law::{
    calibrated_params, low_inertia_law, max_inertial_number, plane_effective_friction,
};
use crate::numeric::grid::{log_grid, uniform_grid};

/// Which models a comparison draws.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Models {
    /// The paper's model.
    pub paper: bool,
    /// Its small-I law (friction law only).
    pub low_inertia: bool,
    /// Jop's μ(I).
    pub mu_i: bool,
    /// The glass-bead data law (incline only).
    pub data: bool,
}

/// Panels and the computed sentences of their caption.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Drawn {
    /// The panels, in reading order.
    pub panels: Vec<Panel>,
    /// Sentences for the caption, numbers computed from the curves.
    pub notes: Vec<String>,
    /// Closure evaluations spent by the numeric solvers.
    pub evaluations: u64,
}

/// Four significant digits, for the notes: fixed notation from 10⁻³ to 10⁶ with trailing
/// zeros dropped, else an exponent.
pub(super) fn sig(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor() as i32;
    if !(-3..6).contains(&magnitude) {
        return format!("{x:.3e}");
    }
    let decimals = (3 - magnitude).max(0) as usize;
    let text = format!("{x:.decimals$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// The label of a pressure P in units of ρgD F0.
fn pressure_tag(p: f64, params: &Params) -> String {
    format!("P/(ρgDF_{{0}}) = {}", p / params.f0)
}

/// The model's μ_eff(I) at each P (log-spaced I from 10⁻³ to just below I_max, where
/// φ → φm), μ(I) over [10⁻³, 1], and the small-I law μ + c I² up to where it reaches the
/// model's top μ + μT/μN; any closure.
///
/// ```
/// use granshear::{model::{mu_i::MuIParams, PaperClosure}, Params};
/// use granshear::report::rheology_panels::{friction_law, Models};
/// let closure = PaperClosure::new(Params::default())?;
/// let models = Models { paper: true, mu_i: true, ..Models::default() };
/// let drawn = friction_law(&Params::default(), &closure, &MuIParams::default(), &[1.0, 2.0], 50, models)?;
/// assert_eq!(drawn.panels[0].series.len(), 3);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn friction_law<C: Closure>(
    params: &Params,
    closure: &C,
    mu_i: &MuIParams,
    pressures: &[f64],
    points: usize,
    models: Models,
) -> Result<Drawn> {
    let top = params.mu + 1.0 / params.dilatancy;
    let mut drawn = Drawn::default();
    let mut series = Vec::new();
    for &p in pressures {
        let tag = pressure_tag(p, params);
        let i_max = max_inertial_number(closure, p)?;
        // The last point stays a relative 1e-6 inside I_max, where φ − φm is still resolved.
        let grid = log_grid(1e-3, i_max * (1.0 - 1e-6), points);
        let mut model = Vec::with_capacity(grid.len());
        for &i in &grid {
            let state = plane_effective_friction(closure, i, p)?;
            drawn.evaluations += u64::from(state.evaluations);
            model.push((i, state.friction));
        }
        let law = low_inertia_law(closure, p)?;
        if models.paper {
            series.push(
                Series::new(format!("model, {tag}"), model.clone()).with_parameter(P_UNIT, p / params.f0),
            );
        }
        if models.low_inertia {
            let points: Vec<(f64, f64)> =
                grid.iter().map(|&i| (i, law.friction(i))).take_while(|&(_, m)| m <= top).collect();
            series.push(
                Series::new(format!("law μ + c I^{{2}}, {tag}"), points)
                    .dashed()
                    .with_parameter(P_UNIT, p / params.f0)
                    .with_role(Role::Law),
            );
        }
        // Where the small-I law is within 1 % of μ_eff − μ: the first grid point beyond.
        let valid_to = model
            .iter()
            .find(|&&(i, m)| ((law.friction(i) - m) / (m - law.static_friction)).abs() > 0.01)
            .map_or(i_max, |&(i, _)| i);
        let misfit = model
            .iter()
            .map(|&(i, m)| mu_i.friction(i).map(|j| ((m / j - 1.0).abs(), i)))
            .collect::<Result<Vec<_>>>()?
            .into_iter()
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
        drawn.notes.push(format!(
            "P/F0 = {}: μ_eff → μ + c I² with c = {} (within 1 % of μ_eff − μ up to I ≈ {}); a dense \
             state up to I_max = {}, where φ → φm; largest |μ_eff/μ(I) − 1| = {} % at I = {}",
            sig(p / params.f0),
            sig(law.coefficient),
            sig(valid_to),
            sig(i_max),
            sig(100.0 * misfit.0),
            sig(misfit.1)
        ));
    }
    if models.mu_i {
        let points = log_grid(1e-3, 1.0, points)
            .into_iter()
            .map(|i| Ok((i, mu_i.friction(i)?)))
            .collect::<Result<Vec<_>>>()?;
        series
            .push(Series::new("μ(I), Jop et al. 2006 (any P)".to_string(), points).dashed().in_own_colour());
    }
    drawn.panels.push(Panel::new("inertial number I", "μ_{eff} = S/P", series).log_x());
    Ok(drawn)
}

/// The swept pressure as every figure names it, P/(ρgDF0) (the CSV's `parameter` column).
const P_UNIT: &str = "P/(ρgDF_{0})";
/// The swept angle's name with its unit.
const THETA_UNIT: &str = "θ/°";

/// Local exponents d ln y/d ln x of a curve on a log grid, by centred differences (one-sided
/// at the ends): the curves are smooth, and the grid is the figure's own.
fn local_exponents(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = points.len();
    (0..n)
        .map(|k| {
            let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
            let (x0, y0) = points[a];
            let (x1, y1) = points[b];
            (points[k].0, (y1 / y0).ln() / (x1 / x0).ln())
        })
        .collect()
}

/// √(mean of ln² (model/data)): the misfit of a law in decades' natural units.
fn log_rms(model: &[(f64, f64)], data: &[(f64, f64)]) -> f64 {
    let sum: f64 = model.iter().zip(data).map(|(m, d)| (m.1 / d.1).ln().powi(2)).sum();
    (sum / model.len() as f64).sqrt()
}

/// Fr = ū/√(g h cosθ) against h/h_stop(θ) for h from h_stop to `h_max` (log-spaced), one
/// panel per angle (degrees), and below each the local exponent d ln Q/d ln h of the flux
/// Q = φ̄ ū h. The model's ū is Q_plate(h, Vs = 0)/G(φ(h)) with the paper's closure.
///
/// ```
/// use granshear::{model::mu_i::MuIParams, analytic::glass_beads::GlassBeads, Params};
/// use granshear::report::rheology_panels::{flow_rule, Models};
/// let models = Models { mu_i: true, data: true, ..Models::default() };
/// let drawn = flow_rule(&Params::default(), &MuIParams::default(), &GlassBeads::default(),
///                       &[25.0], 50.0, 20, models)?;
/// assert_eq!(drawn.panels.len(), 2);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn flow_rule(
    params: &Params,
    mu_i: &MuIParams,
    beads: &GlassBeads,
    thetas: &[f64],
    h_max: f64,
    points: usize,
    models: Models,
) -> Result<Drawn> {
    let mut drawn = Drawn::default();
    let mut exponents = Vec::new();
    let closure = PaperClosure::new(*params)?;
    for &degrees in thetas {
        let theta = degrees.to_radians();
        let h_stop = beads.h_stop(theta)?;
        let depths = log_grid(h_stop, h_max, points);
        let froude = |h: f64, u: f64| u / (h * theta.cos()).sqrt();
        let data = depths
            .iter()
            .map(|&h| Ok((h / h_stop, beads.froude_number(theta, h)?)))
            .collect::<Result<Vec<_>>>()?;
        let (mut fr, mut flux) = (Vec::new(), Vec::new());
        let (mut fr_mu_i, mut flux_mu_i) = (Vec::new(), Vec::new());
        let flow = FreeSurface::new(&closure, theta)?;
        for &h in &depths {
            let (u, q) = flow.plate_mean_velocity(h)?;
            drawn.evaluations += u64::from(q.evaluations);
            fr.push((h / h_stop, froude(h, u)));
            flux.push((h / h_stop, q.value));
            let incline = Incline::new(mu_i, theta, h)?;
            fr_mu_i.push((h / h_stop, froude(h, incline.mean_velocity())));
            flux_mu_i.push((h / h_stop, incline.flux()));
        }
        let tag = format!("θ = {degrees}°");
        let mut series = Vec::new();
        let mut exponent = Vec::new();
        if models.paper {
            series.push(
                Series::new("model (no slip)".to_string(), fr.clone()).with_parameter(THETA_UNIT, degrees),
            );
            exponent.push(
                Series::new("model".to_string(), local_exponents(&flux)).with_parameter(THETA_UNIT, degrees),
            );
        }
        if models.mu_i {
            let mu_i_curve = |points| {
                Series::new("μ(I)", points).dashed().in_own_colour().with_parameter(THETA_UNIT, degrees)
            };
            series.push(mu_i_curve(fr_mu_i.clone()));
            exponent.push(mu_i_curve(local_exponents(&flux_mu_i)));
        }
        if models.data {
            series.push(
                Series::new("bead law Fr = β h/h_{stop}".to_string(), data.clone())
                    .in_own_colour()
                    .with_parameter(THETA_UNIT, degrees)
                    .with_role(Role::Law),
            );
        }
        drawn
            .panels
            .push(Panel::new(format!("h/h_{{stop}}, {tag}"), "Fr = ū/√(gh cosθ)", series).log_x().log_y());
        exponents.push(Panel::new(format!("h/h_{{stop}}, {tag}"), "d ln Q/d ln h", exponent).log_x());
        let model_exponent = local_exponents(&flux);
        // The data law's flux is φ ū h with a constant φ: its exponent is that of ū h.
        let data_flux: Vec<(f64, f64)> =
            data.iter().zip(&depths).map(|(&(x, fr), &h)| (x, fr * h.powf(1.5))).collect();
        let off_five_halves = |points: &[(f64, f64)]| {
            local_exponents(points).iter().map(|&(_, e)| (e - 2.5).abs()).fold(0.0, f64::max)
        };
        let (low, high) = (model_exponent[0].1, model_exponent[model_exponent.len() - 1].1);
        drawn.notes.push(format!(
            "{tag} (h_stop = {} D): misfit to the data law, rms |ln(Fr/Fr_data)|: model {}, μ(I) {}; \
             at h = h_stop the data law has Fr = β = {} and stops below, the model has Fr = {} and \
             μ(I) Fr = {} and both keep flowing; the model's exponent d ln Q/d ln h falls from {} \
             to {} as h/L(θ) grows, while μ(I)'s and the data law's stay within {} and {} of 5/2",
            sig(h_stop),
            sig(log_rms(&fr, &data)),
            sig(log_rms(&fr_mu_i, &data)),
            sig(data[0].1),
            sig(fr[0].1),
            sig(fr_mu_i[0].1),
            sig(low),
            sig(high),
            sig(off_five_halves(&flux_mu_i)),
            sig(off_five_halves(&data_flux)),
        ));
    }
    // With μs = tanθ1 and μ2 = tanθ2, μ(I)'s Fr = (2/5) I0 φ^{1/2} h (tanθ − μs)/(μ2 − tanθ)
    // and the data law's β h/h_stop = (β/A) h (tanθ − tanθ1)/(tanθ2 − tanθ) have one shape:
    // their ratio is the constant (2/5) I0 φ^{1/2} A/β.
    let same_angles = (mu_i.mu_s - beads.theta_1.tan()).abs() <= 4.0 * f64::EPSILON * mu_i.mu_s
        && (mu_i.mu_2 - beads.theta_2.tan()).abs() <= 4.0 * f64::EPSILON * mu_i.mu_2;
    if same_angles {
        let ratio = 0.4 * mu_i.i0 * mu_i.phi.sqrt() * beads.a / beads.beta;
        drawn.notes.push(format!(
            "with μs = tanθ1 and μ2 = tanθ2, μ(I)'s Bagnold Fr and the data law are the same function \
             of h and θ up to the constant factor (2/5) I0 √φ A/β = {}: they coincide for \
             I0 = 5β/(2A √φ) = {} (here I0 = {})",
            sig(ratio),
            sig(2.5 * beads.beta / (beads.a * mu_i.phi.sqrt())),
            sig(mu_i.i0)
        ));
    }
    drawn.panels.extend(exponents);
    Ok(drawn)
}

/// (V − Vw)/(Vplug − Vw) against the distance from the mid-plane at each P: the model's
/// exact profile to its wall at φw (paper closure), and μ(I)'s in the chute of the same
/// half-width W = zw(P), the model's wall position (μ(I) flows there when
/// μs P/φ < W < μ2 P/φ; otherwise the note says it rests or accelerates).
///
/// ```
/// use granshear::{model::mu_i::MuIParams, Params};
/// use granshear::report::rheology_panels::{chute_profiles, Models};
/// let models = Models { paper: true, mu_i: true, ..Models::default() };
/// let drawn = chute_profiles(&Params::default(), &MuIParams::default(), &[4.0], 0.52, 20, models)?;
/// assert_eq!(drawn.panels[0].series.len(), 2);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn chute_profiles(
    params: &Params,
    mu_i: &MuIParams,
    pressures: &[f64],
    phi_w: f64,
    points: usize,
    models: Models,
) -> Result<Drawn> {
    let closure = PaperClosure::new(*params)?;
    let mut drawn = Drawn::default();
    let mut series = Vec::new();
    for &p in pressures {
        let tag = pressure_tag(p, params);
        let solver = ChuteSolver::new(&closure, p)?;
        let profile = solver.profile(phi_w, points)?;
        drawn.evaluations += u64::from(profile.evaluations);
        let jump = solver.velocity_jump(phi_w)?.value;
        let half_width = profile.z[profile.z.len() - 1];
        if models.paper {
            let curve = profile.z.iter().copied().zip(profile.velocity.iter().copied()).collect();
            series.push(Series::new(format!("model, {tag}"), curve).with_parameter(P_UNIT, p / params.f0));
        }
        let mu_i_text = match mu_i_chute(mu_i, p, half_width)? {
            MuIChute::Flows(chute) => {
                if models.mu_i {
                    let curve = uniform_grid(0.0, half_width, points)
                        .into_iter()
                        .map(|x| Ok((x, chute.velocity(x)? / chute.plug_velocity())))
                        .collect::<Result<Vec<_>>>()?;
                    series.push(
                        Series::new(format!("μ(I), {tag}"), curve)
                            .dashed()
                            .with_parameter(P_UNIT, p / params.f0),
                    );
                }
                format!(
                    "μ(I) in the same chute: plug to x* = {} D, Vplug − Vw = {} √(gD)",
                    sig(chute.plug_half_width()),
                    sig(chute.plug_velocity())
                )
            }
            MuIChute::Rests => "μ(I) in the same chute is at rest (μs P/φ ≥ W)".to_string(),
            MuIChute::Accelerates => {
                "μ(I) in the same chute has no stationary state (W ≥ μ2 P/φ)".to_string()
            }
        };
        drawn.notes.push(format!(
            "{tag}: model: plug to z* = {} D, wall at W = {} D, Vplug − Vw = {} √(gD); {mu_i_text}",
            sig(solver.plug_half_width()),
            sig(half_width),
            sig(jump),
        ));
    }
    drawn.panels.push(Panel::new("distance from the mid-plane/D", "(V − V_{w})/(V_{plug} − V_{w})", series));
    Ok(drawn)
}

/// The plug half-width and the shear-layer width against P: the model's z*(P) and
/// zw − z* at the wall compaction φw, with its layer length L* (independent of P), and
/// μ(I)'s x* = μs P/φ and W − x* in the chute of the model's half-width W = zw(P) (drawn
/// where that μ(I) chute flows).
///
/// ```
/// use granshear::{model::mu_i::MuIParams, Params};
/// use granshear::report::rheology_panels::{chute_widths, Models};
/// let models = Models { paper: true, mu_i: true, ..Models::default() };
/// let drawn = chute_widths(&Params::default(), &MuIParams::default(), &[2.0, 4.0, 8.0], 0.52, models)?;
/// assert_eq!(drawn.panels.len(), 2);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn chute_widths(
    params: &Params,
    mu_i: &MuIParams,
    pressures: &[f64],
    phi_w: f64,
    models: Models,
) -> Result<Drawn> {
    let mut drawn = Drawn::default();
    let length = layer_length(params)?;
    let (mut plug, mut layer, mut plug_mu_i, mut layer_mu_i) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for &p in pressures {
        let chute = VerticalChute::new(params, p, phi_w)?;
        plug.push((p / params.f0, chute.plug_half_width()));
        layer.push((p / params.f0, chute.layer_width()));
        if let MuIChute::Flows(flow) = mu_i_chute(mu_i, p, chute.wall_position())? {
            plug_mu_i.push((p / params.f0, flow.plug_half_width()));
            layer_mu_i.push((p / params.f0, flow.shear_layer_width()));
        }
    }
    let (mut plugs, mut layers) = (Vec::new(), Vec::new());
    if models.paper {
        plugs.push(Series::new("model: z^{*}".to_string(), plug.clone()).keyed("model"));
        layers.push(
            Series::new(format!("model: z_{{w}} − z^{{*}} (φ_{{w}} = {phi_w})"), layer.clone())
                .keyed("model"),
        );
        let flat = pressures.iter().map(|&p| (p / params.f0, length)).collect();
        layers.push(Series::new("model: L^{*} (any P)".to_string(), flat).dashed());
    }
    if models.mu_i {
        plugs.push(
            Series::new("μ(I): x^{*} = μ_{s} P/φ".to_string(), plug_mu_i.clone())
                .dashed()
                .in_own_colour()
                .keyed("mu_i"),
        );
        layers.push(
            Series::new("μ(I): W − x^{*}, W = z_{w}".to_string(), layer_mu_i.clone())
                .dashed()
                .in_own_colour()
                .keyed("mu_i"),
        );
    }
    let x = "P/(ρgDF_{0})";
    drawn.panels.push(Panel::new(x, "plug half-width/D", plugs));
    drawn.panels.push(Panel::new(x, "shear-layer width/D", layers));
    let ends = |v: &[(f64, f64)]| match (v.first(), v.last()) {
        (Some(a), Some(b)) => {
            format!("from {} D at P/F0 = {} to {} D at {}", sig(a.1), sig(a.0), sig(b.1), sig(b.0))
        }
        _ => "nowhere (at rest)".to_string(),
    };
    drawn.notes.push(format!(
        "model: the plug half-width z* grows {}, the layer width zw − z* runs {}, while its \
         length L* = μT F0/(μN φM) = {} D whatever P",
        ends(&plug),
        ends(&layer),
        sig(length)
    ));
    drawn.notes.push(format!(
        "μ(I) in the chute of the same width W = zw(P): x* = μs P/φ grows {}, and the sheared \
         layer W − x* runs {}; at a fixed W instead, μ(I) flows only for φW/μ2 < P < φW/μs \
         (a factor μ2/μs = {} in P), its layer shrinking from W (1 − μs/μ2) to 0",
        ends(&plug_mu_i),
        ends(&layer_mu_i),
        sig(mu_i.mu_2 / mu_i.mu_s)
    ));
    Ok(drawn)
}

/// What μ(I) does in a chute of half-width W at pressure P.
enum MuIChute {
    /// A plug and sheared layers.
    Flows(Chute),
    /// W ≤ μs P/φ: the wall friction φW/P is below μs.
    Rests,
    /// W ≥ μ2 P/φ: the walls cannot hold the weight.
    Accelerates,
}

/// The μ(I) chute of half-width W at P, or what happens instead.
fn mu_i_chute(mu_i: &MuIParams, p: f64, half_width: f64) -> Result<MuIChute> {
    if half_width >= mu_i.mu_2 * p / mu_i.phi {
        return Ok(MuIChute::Accelerates);
    }
    let chute = Chute::new(mu_i, p, half_width)?;
    Ok(if chute.is_static() { MuIChute::Rests } else { MuIChute::Flows(chute) })
}

/// The line saying that μ(I) has no heap profile at the given angles (degrees): the
/// library's own typed error for the first angle that flows, and the angles at rest.
///
/// ```
/// use granshear::{model::mu_i::MuIParams, report::rheology_panels::heap_statement};
/// let line = heap_statement(&MuIParams::default(), &[22.0, 25.0])?;
/// assert!(line.contains("no stationary state on a heap"), "{line}");
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn heap_statement(mu_i: &MuIParams, thetas: &[f64]) -> Result<String> {
    let (mut rest, mut flowing, mut reason) = (Vec::new(), Vec::new(), None);
    for &degrees in thetas {
        match heap::surface_velocity(mu_i, degrees.to_radians()) {
            Ok(_) => rest.push(format!("{degrees}°")),
            Err(e @ crate::Error::NoStationaryState { .. }) => {
                flowing.push(format!("{degrees}°"));
                reason.get_or_insert(format!("at {degrees}° the library says: {e}"));
            }
            Err(other) => return Err(other),
        }
    }
    let mut line = String::from("μ(I) with the same μs, μ2");
    if !flowing.is_empty() {
        line.push_str(&format!(
            " has no heap profile at θ = {}; {}",
            flowing.join(", "),
            reason.unwrap_or_default()
        ));
    }
    if !rest.is_empty() {
        line.push_str(&format!("; at θ = {} the μ(I) heap is at rest", rest.join(", ")));
    }
    Ok(line)
}

/// The mapping between the model's parameters and μ(I)'s, as a Markdown table: the
/// limits μ_eff → μ as I → 0 and μ_eff → μ + μT/μN as φ → φm set θmin = atan μ and
/// θmax = atan(μ + μT/μN) beside μ(I)'s atan μs and atan μ2, for the paper's parameters,
/// the glass beads and the model calibrated to them ([`calibrated_params`]).
///
/// ```
/// use granshear::{model::mu_i::MuIParams, Params, report::rheology_panels::parameter_mapping};
/// let table = parameter_mapping(&Params::default(), &MuIParams::default())?;
/// assert!(table.contains("19.8"), "{table}");
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn parameter_mapping(paper: &Params, mu_i: &MuIParams) -> Result<String> {
    let calibrated = calibrated_params(paper, mu_i)?;
    let degrees = |x: f64| sig(x.atan().to_degrees());
    let model_row = |name: &str, p: &Params| {
        let top = p.mu + 1.0 / p.dilatancy;
        format!(
            "| {name} | μ = {} | μ + μT/μN = {} (μN/μT = {}) | {}° | {}° |\n",
            sig(p.mu),
            sig(top),
            sig(p.dilatancy),
            degrees(p.mu),
            degrees(top)
        )
    };
    let mut table = String::from(
        "| parameter set | friction at I → 0 | friction at the dense limit | θmin | θmax |\n|---|---|---|---|---|\n",
    );
    table.push_str(&model_row("the paper's model (its defaults)", paper));
    table.push_str(&format!(
        "| glass beads, μ(I) (Jop et al. 2006) | μs = {} | μ2 = {} (I → ∞) | {}° | {}° |\n",
        sig(mu_i.mu_s),
        sig(mu_i.mu_2),
        degrees(mu_i.mu_s),
        degrees(mu_i.mu_2)
    ));
    table.push_str(&model_row("the model calibrated to μ(I): μ = μs, μN/μT = 1/(μ2 − μs)", &calibrated));
    Ok(table)
}
