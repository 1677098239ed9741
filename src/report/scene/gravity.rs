//! The scene of plane shear with gravity (`flow = "gravity"`): V, φ and u = φM − φ across the
//! layer, one column per S, the localization depth marked.
//!
//! Its rows of [`super::layouts`] are [`LAYOUTS`]; how tested: `tests/scenes.rs` and
//! `granshear reproduce` (byte-identical reports in CI).

use super::{panel, series, Layout, LayoutSpec, Output, Run, Scene, SceneFlow, S};
use crate::error::Result;
use crate::model::inputs::Input;
use crate::numeric::flows::gravity::GravityShear;
use crate::report::figure::{Marker, Panel};

/// The (flow, layout) rows drawn here.
pub(super) const LAYOUTS: &[LayoutSpec] = &[LayoutSpec {
    flow: SceneFlow::Gravity,
    layout: Layout::Profiles,
    outputs: &[Output::Velocity, Output::Compaction],
    general: &[Output::Velocity, Output::Compaction],
    reads: &[Input::H, Input::Phi0, Input::S],
    sweeps: Some(Input::S),
    column_per: Some(Input::S),
    draw: Scene::gravity_profiles,
}];

impl Scene {
    /// One column per S case (the paper's "left large S, right small S"), rows V, φ and
    /// u = φM − φ on a log axis, where a localized layer's resting part shows as the static
    /// law's steeper decay; the localization depth z_c from the solver marked.
    fn gravity_profiles(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let h = self.need(Input::H)?;
        let phi0 = self.need(Input::Phi0)?;
        let (mut velocity, mut compaction, mut gap) = (Vec::new(), Vec::new(), Vec::new());
        let x = "z/D (upper plate at 0)";
        for s in self.cases(Input::S)? {
            let shear = GravityShear::new(&run.closure, h, phi0, s)?;
            let solution = shear.solve()?;
            let profile = shear.profile(self.points)?;
            run.evaluations += u64::from(solution.evaluations) + u64::from(profile.evaluations);
            let depth = solution.localization_depth.filter(|&d| d > 0.0 && d < h);
            let tag = match depth {
                Some(_) => format!("S/(ρgD) = {s}: localized"),
                None => format!("S/(ρgD) = {s}: the whole layer moves"),
            };
            let mark = |panel: Panel| match depth {
                Some(d) => panel.with_marker(Marker { x: d, label: format!("z_{{c}} = {d:.2} D") }),
                None => panel,
            };
            let curve = |name: &str, values: &[f64]| {
                let points = profile.z.iter().copied().zip(values.iter().copied()).collect();
                vec![series(format!("{name}, {tag}"), points, false).with_parameter(S, s)]
            };
            if self.wants(Output::Velocity) {
                // Linear: on a log axis the resting part's exact zeros and V(h)'s rounding
                // residue would dominate; u below shows the two cases apart.
                velocity.push(mark(panel(x, "V/√(gD)", curve("V", &profile.velocity))));
            }
            if self.wants(Output::Compaction) {
                compaction.push(mark(panel(x, "φ (volume fraction)", curve("φ", &profile.phi))));
                gap.push(mark(panel(x, "u = φ_{M} − φ", curve("u", &profile.gap)).log_y()));
            }
        }
        Ok(velocity.into_iter().chain(compaction).chain(gap).collect())
    }
}
