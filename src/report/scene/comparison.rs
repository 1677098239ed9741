//! The comparisons of "Beyond the paper": the model beside μ(I) and the glass-bead data laws
//! (plane shear's friction law, the plate's flow rule, the chute's rheologies and widths), each
//! row drawn by [`crate::report::rheology_panels`].
//!
//! Its rows of [`super::layouts`] are [`LAYOUTS`]; how tested: `tests/scenes.rs` and
//! `granshear reproduce` (byte-identical reports in CI).

use super::{Layout, LayoutSpec, Output, Run, Scene, SceneFlow};
use crate::analytic::glass_beads::GlassBeads;
use crate::error::Result;
use crate::model::inputs::Input;
use crate::report::figure::Panel;
use crate::report::rheology_panels::{chute_profiles, chute_widths, flow_rule, friction_law, Models};

/// The (flow, layout) rows drawn here.
pub(super) const LAYOUTS: &[LayoutSpec] = &[
    LayoutSpec {
        flow: SceneFlow::Plane,
        layout: Layout::FrictionLaw,
        outputs: &[Output::PaperModel, Output::LowInertiaLaw, Output::MuI],
        general: &[Output::PaperModel, Output::LowInertiaLaw, Output::MuI],
        reads: &[Input::P],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::friction_law_panels,
    },
    LayoutSpec {
        flow: SceneFlow::Plate,
        layout: Layout::FlowRule,
        outputs: &[Output::PaperModel, Output::MuI, Output::DataLaw],
        general: &[Output::MuI, Output::DataLaw],
        reads: &[Input::Theta, Input::H],
        sweeps: Some(Input::Theta),
        column_per: Some(Input::Theta),
        draw: Scene::flow_rule_panels,
    },
    LayoutSpec {
        flow: SceneFlow::Chute,
        layout: Layout::Rheologies,
        outputs: &[Output::PaperModel, Output::MuI],
        general: &[Output::MuI],
        reads: &[Input::P, Input::PhiW],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::rheologies_panels,
    },
    LayoutSpec {
        flow: SceneFlow::Chute,
        layout: Layout::Widths,
        outputs: &[Output::PaperModel, Output::MuI],
        general: &[Output::MuI],
        reads: &[Input::P, Input::PhiW],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::widths_panels,
    },
];

impl Scene {
    /// μ_eff(I) of plane shear against I, beside μ(I), drawn by [`crate::report::rheology_panels`].
    fn friction_law_panels(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let (mu_i, ps) = (self.mu_i.params()?, self.cases(Input::P)?);
        let drawn = friction_law(&run.params, &run.closure, &mu_i, &ps, self.points, self.models())?;
        Ok(run.take(drawn))
    }

    /// The flow rule on a rough incline beside μ(I) and the data law, drawn by
    /// [`crate::report::rheology_panels`].
    fn flow_rule_panels(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let (mu_i, thetas, h) = (self.mu_i.params()?, self.cases(Input::Theta)?, self.need(Input::H)?);
        let beads = GlassBeads::default();
        let drawn = flow_rule(&run.params, &mu_i, &beads, &thetas, h, self.points, self.models())?;
        Ok(run.take(drawn))
    }

    /// Chute profiles of the paper's model and of μ(I), drawn by [`crate::report::rheology_panels`].
    fn rheologies_panels(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let (mu_i, ps, phi_w) = (self.mu_i.params()?, self.cases(Input::P)?, self.need(Input::PhiW)?);
        let drawn = chute_profiles(&run.params, &mu_i, &ps, phi_w, self.points, self.models())?;
        Ok(run.take(drawn))
    }

    /// Chute plug and shear-layer widths of both models, drawn by [`crate::report::rheology_panels`].
    fn widths_panels(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let (mu_i, ps, phi_w) = (self.mu_i.params()?, self.cases(Input::P)?, self.need(Input::PhiW)?);
        let drawn = chute_widths(&run.params, &mu_i, &ps, phi_w, self.models())?;
        Ok(run.take(drawn))
    }

    /// The models a comparison layout draws, from the outputs asked for.
    fn models(&self) -> Models {
        Models {
            paper: self.wants(Output::PaperModel),
            low_inertia: self.wants(Output::LowInertiaLaw),
            mu_i: self.wants(Output::MuI),
            data: self.wants(Output::DataLaw),
        }
    }
}
