//! The report's "Beyond the paper, part two" section: the nonlocal granular fluidity (NGF)
//! beside the paper's model, μ(I) and the glass-bead laws, where the local models are
//! silent (h_stop, creep below a shear band, wall layers).
//!
//! Why: the report's first comparison says where the paper's model and μ(I) fail; NGF is
//! the model the field uses for exactly those size effects, and a physicist wants the
//! numbers side by side. Each sentence's numbers are computed here from the curves drawn.
//!
//! What (two figures, a page wide):
//! - `ngf-1-incline`: (a) h_stop(θ) of NGF's dynamic form with A = 0.48 and with A fitted
//!   to the glass-bead law by `granshear fit`'s own path ([`fit_columns`], θ = 22–30° in
//!   steps of 2°, unweighted and with σ = 10 % of h_stop), beside the glass-bead law; (b) the Froude number against
//!   h/h_stop at 25°: NGF (steady and dynamic), μ(I)'s Bagnold layer and the flow rule
//!   Fr = β h/h_stop; (c) velocity profiles at 25° and h = 2 h_stop of NGF, μ(I) and the
//!   paper's model (its plate layer, μ and μN/μT calibrated to μs and μ2);
//! - `ngf-2-walls`: (a) plane shear with gravity, V(z) − V(h) on a log scale: the paper's
//!   model (calibrated), which stops at its localization depth, and NGF at the same h and S
//!   with P = τzz(0) of the model's solution, under both wall conditions; (b) the chute's
//!   wall-layer widths against P: the model's zw − z*, μ(I)'s W − x* and NGF's 99 % width
//!   in the chute of the same half-width W = zw(P).
//!
//! How tested: `tests/scenes.rs` checks the section's statements against direct calls, and
//! `granshear reproduce` regenerates it byte for byte in CI.

use super::figure::{Figure, Marker, Panel, Role, Series};
use super::rheology_panels::sig;
use crate::analytic::chute::VerticalChute;
use crate::analytic::glass_beads::GlassBeads;
use crate::analytic::mu_i::{chute::Chute, incline::Incline as Bagnold};
use crate::analytic::ngf::incline::Incline;
use crate::error::Result;
use crate::eval::{evaluate_with, Inputs, Options, Quantity};
use crate::fit::cli::{fit_columns, FitArgs};
use crate::fit::result::FitResult;
use crate::model::mu_i::MuIParams;
use crate::model::ngf::{NgfParams, NgfWall};
use crate::model::Params;
use crate::numeric::flows::friction_law::calibrated_params;
use crate::numeric::flows::ngf::{dynamic_incline, dynamic_incline_profile, h_stop};
use crate::numeric::flows::ngf_confined::Confined;
use crate::numeric::grid::{log_grid, uniform_grid};
use crate::profile::{flow_profile, Flow};
use std::fmt::Write as _;

/// The angles (degrees) of the glass-bead h_stop law that A is fitted to.
pub const FIT_ANGLES: [f64; 5] = [22.0, 24.0, 26.0, 28.0, 30.0];

/// The incline's angle for the Froude number and the profiles (degrees).
const ANGLE: f64 = 25.0;

/// The gravity shear compared: the paper's h, φ0(0) and S.
const GRAVITY: (f64, f64, f64) = (20.0, 0.6, 0.9);

/// The chute's wall compaction and pressures.
const PHI_W: f64 = 0.52;
const PRESSURES: [f64; 6] = [1.0, 2.0, 4.0, 8.0, 16.0, 32.0];

/// The relative uncertainty of the weighted fit: σ = 10 % of h_stop at each angle.
pub const RELATIVE_SIGMA: f64 = 0.1;

/// The fit of A to the glass-bead h_stop law at [`FIT_ANGLES`], through `granshear fit`:
/// unweighted (least squares in D), or `relative` (σ = [`RELATIVE_SIGMA`] h_stop, least
/// squares in the relative misfit, as a `sigma` column gives it).
///
/// ```
/// use granshear::report::nonlocal::fit_amplitude;
/// let (plain, relative) = (fit_amplitude(false)?, fit_amplitude(true)?);
/// assert_eq!(plain.names, ["ngf_a"]);
/// assert!(plain.values[0] > 0.48 && plain.standard_errors[0] > 0.0 && !plain.weighted);
/// assert!(relative.weighted && relative.values[0] < plain.values[0]); // the thin layers count
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn fit_amplitude(relative: bool) -> Result<FitResult> {
    let beads = GlassBeads::default();
    let h: Vec<f64> = FIT_ANGLES.iter().map(|t| beads.h_stop(t.to_radians())).collect::<Result<_>>()?;
    let args =
        FitArgs { quantity: Some("ngf-h-stop".into()), free: vec!["ngf_a".into()], ..FitArgs::default() };
    let mut columns = vec![("theta".into(), FIT_ANGLES.to_vec()), ("value".into(), h.clone())];
    if relative {
        columns.push(("sigma".into(), h.iter().map(|v| RELATIVE_SIGMA * v).collect()));
    }
    fit_columns(&args, columns)
}

/// NGF's h_stop at θ (radians) with amplitude `a`.
fn ngf_h_stop(local: &MuIParams, a: f64, theta: f64) -> Result<f64> {
    let params = NgfParams { ngf_a: a, ..NgfParams::default() }.over(local);
    Ok(h_stop(&Incline::new(&params, theta, 1.0)?))
}

/// rms of ln(a/b) over pairs.
fn log_rms(pairs: &[(f64, f64)]) -> f64 {
    (pairs.iter().map(|(a, b)| (a / b).ln().powi(2)).sum::<f64>() / pairs.len() as f64).sqrt()
}

/// The incline figure and its sentences.
fn incline_figure(
    local: &MuIParams,
    fitted: &FitResult,
    relative: &FitResult,
) -> Result<(Figure, Vec<String>)> {
    let beads = GlassBeads::default();
    let (a0, a, a_rel) = (NgfParams::default().ngf_a, fitted.values[0], relative.values[0]);
    let mut notes = Vec::new();
    // (a) h_stop(θ) from 21.5° to 31.5°.
    let thetas = uniform_grid(21.5, 31.5, 41);
    let law: Vec<(f64, f64)> =
        thetas.iter().map(|&t| Ok((t, beads.h_stop(t.to_radians())?))).collect::<Result<_>>()?;
    let at = |amplitude: f64| -> Result<Vec<(f64, f64)>> {
        thetas.iter().map(|&t| Ok((t, ngf_h_stop(local, amplitude, t.to_radians())?))).collect()
    };
    let (start, best, best_rel) = (at(a0)?, at(a)?, at(a_rel)?);
    let misfit =
        |curve: &[(f64, f64)]| log_rms(&curve.iter().zip(&law).map(|(c, l)| (c.1, l.1)).collect::<Vec<_>>());
    let implied = |t: f64| -> Result<f64> {
        Ok(beads.h_stop(t.to_radians())? / ngf_h_stop(local, 1.0, t.to_radians())?)
    };
    notes.push(format!(
        "h_stop: the fit of A to the glass-bead law at θ = {}° (unweighted, `granshear fit ngf-h-stop --free ngf_a`) \
         gives A = {} ± {} with residual RMS {} D (least squares in D, which the thickest layers, at the \
         smallest angle, dominate); over 21.5–31.5° the misfit rms |ln(h_stop,NGF/h_stop,data)| is {} \
         with A = {a0} and {} with the fitted A. Weighted by σ = {} % of h_stop (least squares in the \
         relative misfit, a `sigma` column), the fit gives A = {} ± {} (χ²/dof = {}) and the misfit {}. \
         No single A fits: NGF's h_stop diverges as (tanθ − μs)^(−1/2), \
         the law's as (tanθ − μs)^(−1), and the A each angle implies runs from {} at 21.5° to {} at 31.5°. \
         The paper's model and μ(I) have no h_stop at all",
        FIT_ANGLES.iter().map(|t| sig(*t)).collect::<Vec<_>>().join(", "),
        sig(a),
        sig(fitted.standard_errors[0]),
        sig(fitted.residual_rms),
        sig(misfit(&start)),
        sig(misfit(&best)),
        sig(100.0 * RELATIVE_SIGMA),
        sig(a_rel),
        sig(relative.standard_errors[0]),
        sig(relative.reduced_chi2),
        sig(misfit(&best_rel)),
        sig(implied(21.5)?),
        sig(implied(31.5)?)
    ));
    let h_stop_panel = Panel::new(
        "θ (°)",
        "h_{stop}/D",
        vec![
            Series::new("glass-bead law", law).with_role(Role::Law).keyed("data"),
            Series::new(format!("NGF, A = {a0}"), start).keyed("ngf"),
            Series::new(format!("NGF, A = {} (fit in D)", sig(a)), best).dashed().keyed("ngf-fit"),
            Series::new(format!("NGF, A = {} (relative fit)", sig(a_rel)), best_rel)
                .dashed()
                .keyed("ngf-fit-relative"),
        ],
    )
    .log_y();

    // (b) Fr against h/h_stop at 25°.
    let theta = ANGLE.to_radians();
    let stop = beads.h_stop(theta)?;
    let steady_params = NgfParams::default().over(local);
    let froude = |h: f64, mean: f64| mean / (h * theta.cos()).sqrt();
    let ratios = log_grid(0.3, 10.0, 61);
    let (mut steady, mut dynamic, mut bagnold, mut rule) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for &r in &ratios {
        let h = r * stop;
        let flow = Incline::new(&steady_params, theta, h)?;
        steady.push((r, froude(h, flow.flux() / (local.phi * h))));
        let moving = dynamic_incline(&flow, None)?;
        dynamic.push((r, froude(h, moving.flux / (local.phi * h))));
        bagnold.push((r, froude(h, Bagnold::new(local, theta, h)?.mean_velocity())));
        if r >= 1.0 {
            rule.push((r, beads.froude_number(theta, h)?));
        }
    }
    let onset = h_stop(&Incline::new(&steady_params, theta, 1.0)?);
    let at_stop = |curve: &[(f64, f64)]| -> f64 {
        curve.iter().min_by(|p, q| (p.0 - 1.0).abs().total_cmp(&(q.0 - 1.0).abs())).map_or(f64::NAN, |p| p.1)
    };
    let just_above = {
        let h = 1.01 * onset;
        let flow = Incline::new(&steady_params, theta, h)?;
        froude(h, dynamic_incline(&flow, None)?.flux / (local.phi * h))
    };
    notes.push(format!(
        "Froude number at 25° (h_stop,data = {} D, A = {a0}): at h = h_stop,data the flow rule has Fr = β = {}, NGF's \
         steady form {}, its dynamic form {} and μ(I) {}; the dynamic form starts at its own h_stop = {} D = {} h_stop,data \
         continuously (Fr = {} at 1.01 times it), where the data law jumps from rest to Fr = β",
        sig(stop),
        sig(beads.beta),
        sig(at_stop(&steady)),
        sig(at_stop(&dynamic)),
        sig(at_stop(&bagnold)),
        sig(onset),
        sig(onset / stop),
        sig(just_above)
    ));
    let froude_panel = Panel::new(
        "h/h_{stop}",
        "Fr = ū/√(gh cosθ)",
        vec![
            Series::new("flow rule Fr = βh/h_{stop}", rule).with_role(Role::Law).keyed("data"),
            Series::new("NGF steady", steady).keyed("ngf"),
            Series::new("NGF dynamic", dynamic).dashed().keyed("ngf-dynamic"),
            Series::new("μ(I)", bagnold).dashed().in_own_colour().keyed("mu_i"),
        ],
    )
    .log_x();

    // (c) profiles at h = 2 h_stop.
    let h = 2.0 * stop;
    let flow = Incline::new(&steady_params, theta, h)?;
    let depths = uniform_grid(0.0, h, 41);
    let ngf: Vec<(f64, f64)> = depths.iter().map(|&z| Ok((z, flow.velocity(z)?))).collect::<Result<_>>()?;
    let ngf_dynamic: Vec<(f64, f64)> =
        depths.iter().copied().zip(dynamic_incline_profile(&flow, &depths)?.0).collect();
    let local_flow = Bagnold::new(local, theta, h)?;
    let mu_i: Vec<(f64, f64)> =
        depths.iter().map(|&z| Ok((z, local_flow.velocity(z)?))).collect::<Result<_>>()?;
    let model = calibrated_params(&Params::default(), local)?;
    let inputs = Inputs { theta: Some(theta), h: Some(h), vs: Some(0.0), ..Inputs::default() };
    let plate = flow_profile(Flow::from_name("plate")?, &model, &Options::default(), &inputs, 41, 0.0)?;
    let paper: Vec<(f64, f64)> = plate.z.iter().copied().zip(plate.velocity.iter().copied()).collect();
    notes.push(format!(
        "profiles at 25°, h = 2 h_stop,data = {} D: V(0) = {} √(gD) (NGF steady), {} (NGF dynamic), {} (μ(I), Bagnold) \
         and {} (the paper's model, calibrated, no slip)",
        sig(h),
        sig(ngf[0].1),
        sig(ngf_dynamic[0].1),
        sig(mu_i[0].1),
        sig(paper[0].1)
    ));
    let profile_panel = Panel::new(
        "z/D",
        "V/√(gD)",
        vec![
            Series::new("model", paper).keyed("model"),
            Series::new("NGF steady", ngf).keyed("ngf"),
            Series::new("NGF dynamic", ngf_dynamic).dashed().keyed("ngf-dynamic"),
            Series::new("μ(I)", mu_i).dashed().in_own_colour().keyed("mu_i"),
        ],
    );
    let figure = Figure::new(
        "NGF on a rough incline: h_stop, Froude number and profiles beside μ(I), the data laws and the model",
        vec![h_stop_panel, froude_panel, profile_panel],
    )
    .in_columns(3)
    .with_model(model, "paper");
    Ok((figure, notes))
}

/// The figure between walls and its sentences.
fn walls_figure(local: &MuIParams) -> Result<(Figure, Vec<String>)> {
    let mut notes = Vec::new();
    let model = calibrated_params(&Params::default(), local)?;
    // (a) the gravity shear: the model's profile fixes P = τzz(0).
    let (h, phi0, s) = GRAVITY;
    let inputs = Inputs { h: Some(h), phi0: Some(phi0), s: Some(s), ..Inputs::default() };
    let points = 81;
    let gravity =
        flow_profile(Flow::from_name("gravity")?, &model, &Options::default(), &inputs, points, 0.0)?;
    let pressure = gravity.tau_zz[0];
    let depth =
        evaluate_with(Quantity::GravityLocalizationDepth, &model, &inputs, &Options::default())?.value;
    let paper: Vec<(f64, f64)> = gravity
        .z
        .iter()
        .zip(&gravity.velocity)
        .map(|(&z, &v)| (z, v - gravity.velocity[points - 1]))
        .filter(|p| p.1 > 0.0)
        .collect();
    let mut series = vec![Series::new("model", paper).keyed("model")];
    let depths = uniform_grid(0.0, h, points);
    let mut creep = Vec::new();
    // The yield depth is the statics', the same under either wall condition.
    let yield_depth =
        Confined::gravity(&NgfParams::default().over(local), h, s, pressure)?.yield_point().unwrap_or(h);
    let below = 5.0f64.min(h - yield_depth);
    for (wall, dashed) in [(NgfWall::Neumann, false), (NgfWall::Dirichlet, true)] {
        let params = NgfParams { ngf_wall: wall, ..NgfParams::default() }.over(local);
        let flow = Confined::gravity(&params, h, s, pressure)?;
        // The grid and the two depths the sentence quotes, from one extrapolation.
        let mut at = depths.clone();
        at.extend([yield_depth, yield_depth + below]);
        let (mut v, _) = flow.velocities(&at)?;
        let quoted = v.split_off(depths.len());
        let top = v[0];
        let curve: Vec<(f64, f64)> = depths.iter().copied().zip(v).filter(|p| p.1 > 0.0).collect();
        let length = flow.decay_length(yield_depth + below)?.value;
        creep.push(format!(
            "{} walls: V(z_y)/V(0) = {}, V(z_y + {} D)/V(0) = {}, decay length −γ̇/γ̇′ = {} D there",
            wall.name(),
            sig(quoted[0] / top),
            sig(below),
            sig(quoted[1] / top),
            sig(length)
        ));
        let label = format!("NGF, {} walls", wall.name());
        let ngf_series = Series::new(label, curve).keyed(format!("ngf-{}", wall.name()));
        series.push(if dashed { ngf_series.dashed() } else { ngf_series });
    }
    let mut creep_panel = Panel::new("z/D", "(V(z) − V(h))/√(gD)", series).log_y();
    if let Some(z) = depth {
        creep_panel = creep_panel.with_marker(Marker { x: z, label: "z_{loc}".into() });
    }
    notes.push(format!(
        "gravity shear, h = {h} D, S = {s} ρgD: the model (φ0(0) = {phi0}, calibrated) localizes at z_loc = {} and is at \
         rest below; NGF at the same h and S with P = τzz(0) of the model's solution = {} ρgD has its yield depth \
         z_y = {} D and creeps below it: {}",
        depth.map_or("none".into(), |z| format!("{} D", sig(z))),
        sig(pressure),
        sig(yield_depth),
        creep.join("; ")
    ));

    // (b) the chute's wall-layer widths.
    let (mut paper_w, mut mu_i_w, mut ngf_w) = (Vec::new(), Vec::new(), Vec::new());
    let ngf = NgfParams::default().over(local);
    for &p in &PRESSURES {
        let chute = VerticalChute::new(&model, p, PHI_W)?;
        let w = chute.wall_position();
        paper_w.push((p, chute.layer_width()));
        if let Ok(flow) = Chute::new(local, p, w) {
            mu_i_w.push((p, flow.shear_layer_width()));
        }
        if let Ok(flow) = Confined::chute(&ngf, p, w) {
            ngf_w.push((p, flow.layer_width(0.99)?.value));
        }
    }
    let ends = |v: &[(f64, f64)]| match (v.first(), v.last()) {
        (Some(a), Some(b)) => format!("{} D at P = {} to {} D at {}", sig(a.1), sig(a.0), sig(b.1), sig(b.0)),
        _ => "nowhere (at rest)".into(),
    };
    // Where both flow, NGF's layer against μ(I)'s W − x* (the fluidity spreads into the plug).
    let wider = ngf_w.iter().filter(|n| mu_i_w.iter().any(|m| m.0 == n.0 && n.1 > m.1)).count();
    let both = ngf_w.iter().filter(|n| mu_i_w.iter().any(|m| m.0 == n.0)).count();
    notes.push(format!(
        "chute wall layers in the chute of the model's width W = zw(P) (φw = {PHI_W}): the model's zw − z* runs from {}; \
         μ(I)'s W − x* from {}; NGF's 99 % width (A = {}, neumann walls) from {}, wider than μ(I)'s at {wider} of the \
         {both} pressures where both flow (the fluidity spreads from the wall layer into the plug)",
        ends(&paper_w),
        ends(&mu_i_w),
        NgfParams::default().ngf_a,
        ends(&ngf_w)
    ));
    let widths_panel = Panel::new(
        "P/(ρgDF_{0})",
        "wall-layer width/D",
        vec![
            Series::new("model: z_{w} − z^{*}", paper_w).keyed("model"),
            Series::new("NGF: 99 % of V_{plug} − V_{w}", ngf_w).keyed("ngf-neumann"),
            Series::new("μ(I): W − x^{*}", mu_i_w).dashed().in_own_colour().keyed("mu_i"),
        ],
    )
    .log_x();
    let figure = Figure::new(
        "NGF between walls: creep below a gravity shear, and the chute's wall layers",
        vec![creep_panel, widths_panel],
    )
    .with_model(model, "paper");
    Ok((figure, notes))
}

/// The section (Markdown) and its figures' files as (stem, figure).
pub fn section() -> Result<(String, Vec<(&'static str, Figure)>)> {
    let local = MuIParams::default();
    let (fitted, relative) = (fit_amplitude(false)?, fit_amplitude(true)?);
    let (incline, incline_notes) = incline_figure(&local, &fitted, &relative)?;
    let (walls, walls_notes) = walls_figure(&local)?;
    let mut md = String::new();
    let _ = writeln!(md, "## Beyond the paper, part two: the nonlocal granular fluidity\n");
    let _ = writeln!(
        md,
        "Kamrin & Koval's nonlocal granular fluidity (PRL 108, 178301 (2012); docs/MODEL.md) over the same \
         glass-bead μ(I) (μs, μ2, I0, φ), with A = 0.48 (Henann & Kamrin, PNAS 110, 6730 (2013), calibrated with \
         their ξ, so a starting value here) unless fitted. h_stop is the onset of the dynamic form \
         (granshear's extension, docs/MODEL.md); the other NGF curves are the steady form unless marked. \
         The paper's model is calibrated to μs and μ2 as above. Every number below is computed from the curves.\n"
    );
    let _ = writeln!(md, "### On a rough incline\n\n![NGF on a rough incline](ngf-1-incline.svg)\n");
    for note in incline_notes {
        let _ = writeln!(md, "- {note}");
    }
    let _ = writeln!(md, "\nData: [`ngf-1-incline.csv`](ngf-1-incline.csv).\n");
    let _ = writeln!(md, "### Between walls\n\n![NGF between walls](ngf-2-walls.svg)\n");
    for note in walls_notes {
        let _ = writeln!(md, "- {note}");
    }
    let _ = writeln!(md, "\nData: [`ngf-2-walls.csv`](ngf-2-walls.csv).\n");
    Ok((md, vec![("ngf-1-incline", incline), ("ngf-2-walls", walls)]))
}
