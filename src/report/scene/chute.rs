//! The vertical chute's scenes (`flow = "chute"`): velocity and compaction profiles and the
//! error of the paper's fit (eq. eq:fit) against the exact profile.
//!
//! Its rows of [`super::layouts`] are [`LAYOUTS`]; how tested: `tests/scenes.rs` and
//! `granshear reproduce` (byte-identical reports in CI).

use super::{panel, series, Layout, LayoutSpec, Output, Run, Scene, SceneFlow, P};
use crate::analytic::chute::{self as closed_chute, VerticalChute};
use crate::error::Result;
use crate::model::inputs::Input;
use crate::numeric::flows::chute::ChuteSolver;
use crate::report::figure::{Panel, Role};

/// The (flow, layout) rows drawn here.
pub(super) const LAYOUTS: &[LayoutSpec] = &[
    LayoutSpec {
        flow: SceneFlow::Chute,
        layout: Layout::Profiles,
        outputs: &[Output::Velocity, Output::VelocityFit, Output::Compaction],
        general: &[],
        reads: &[Input::P, Input::PhiW],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::chute_profiles,
    },
    LayoutSpec {
        flow: SceneFlow::Chute,
        layout: Layout::FitError,
        outputs: &[Output::VelocityFit],
        general: &[],
        reads: &[Input::P, Input::PhiW],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::chute_fit_error,
    },
];

impl Scene {
    /// Velocity (exact and eq. eq:fit) and compaction profiles, one curve per P.
    fn chute_profiles(&self, run: &mut Run) -> Result<Vec<Panel>> {
        self.chute(run, Layout::Profiles)
    }

    /// The fit of eq. eq:fit minus the exact velocity, one curve per P.
    fn chute_fit_error(&self, run: &mut Run) -> Result<Vec<Panel>> {
        self.chute(run, Layout::FitError)
    }

    /// The chute's profiles and fit error share the exact profile, so one function draws
    /// both rows (the layout picks the panels).
    fn chute(&self, run: &mut Run, layout: Layout) -> Result<Vec<Panel>> {
        let params = run.params;
        let phi_w = self.need(Input::PhiW)?;
        let length = closed_chute::layer_length(&params)?;
        let mut velocity = Vec::new();
        let mut compaction = Vec::new();
        for p in self.cases(Input::P)? {
            let solver = ChuteSolver::new(&run.closure, p)?;
            let fit = VerticalChute::new(&params, p, phi_w)?;
            let tag = format!("P/(ρgDF_{{0}}) = {}", p / params.f0);
            let needs_velocity = self.wants(Output::Velocity) || layout == Layout::FitError;
            let profile = if needs_velocity { Some(solver.profile(phi_w, self.points)?) } else { None };
            let z: Vec<f64> = self.grid(fit.wall_position());
            if let Some(profile) = &profile {
                run.evaluations += u64::from(profile.evaluations);
                let exact: Vec<(f64, f64)> =
                    z.iter().zip(&profile.velocity).map(|(&x, &v)| (x / length, v)).collect();
                if layout == Layout::FitError {
                    let points = exact
                        .iter()
                        .zip(&z)
                        .map(|(&(x, v), &zz)| Ok((x, fit.velocity_fit(zz)? - v)))
                        .collect::<Result<_>>()?;
                    velocity.push(
                        series(format!("fit (20) − exact, {tag}"), points, false)
                            .with_parameter(P, p / params.f0)
                            .with_role(Role::Fit),
                    );
                    continue;
                }
                velocity.push(series(format!("exact, {tag}"), exact, false).with_parameter(P, p / params.f0));
            }
            if self.wants(Output::VelocityFit) && layout == Layout::Profiles {
                let points =
                    z.iter().map(|&zz| Ok((zz / length, fit.velocity_fit(zz)?))).collect::<Result<_>>()?;
                velocity.push(
                    series(format!("fit, eq. (20), {tag}"), points, true)
                        .with_parameter(P, p / params.f0)
                        .with_role(Role::Fit),
                );
            }
            if self.wants(Output::Compaction) && layout == Layout::Profiles {
                let points = z
                    .iter()
                    .map(|&zz| {
                        Ok((zz / length, closed_chute::compaction(&params, p, zz)?.phi / params.phi_max))
                    })
                    .collect::<Result<_>>()?;
                compaction.push(
                    series(format!("φ/φ_{{M}}, {tag}"), points, false).with_parameter(P, p / params.f0),
                );
            }
        }
        let x = "z μ_{N} φ_{M}/(D μ_{T} F_{0})";
        let mut panels = Vec::new();
        if !velocity.is_empty() {
            let y = if layout == Layout::FitError {
                "(V − V_{w})/(V_{plug} − V_{w}): fit − exact"
            } else {
                "(V − V_{w})/(V_{plug} − V_{w})"
            };
            panels.push(panel(x, y, velocity));
        }
        if !compaction.is_empty() {
            panels.push(panel(x, "φ/φ_{M}", compaction));
        }
        Ok(panels)
    }
}
