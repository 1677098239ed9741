//! The fit problems of the model: any quantity of `granshear quantities` over swept
//! inputs, and one column of a flow profile over z.
//!
//! This file is the only one of [`crate::fit`] that calls the evaluation API
//! ([`crate::eval`], [`crate::profile`]), so that a change there is adapted here
//! alone.
//!
//! Free names are the six parameters of [`Params`] (`phi_m`, `phi_max`, `f0`, `mu_t0`,
//! `mu`, `dilatancy`), μ(I)'s four (`mu_s`, `mu_2`, `i0`, `phi`, which the nonlocal
//! fluidity reads as its local law), the fluidity's amplitude `ngf_a`, and the inputs (`theta`, `z`, `h`, `vs`, `phi0`, `s`, `p`, `phi_w`,
//! `q`, `phi_top`) of the quantity or flow. Each input the quantity needs is a data column,
//! a fixed value or free; a fixed or free input the quantity does not use is refused.
//!
//! ## Starting values
//!
//! The fixed value given (CLI flag or [`Params`]) or its default, except where the
//! quantity is a power law in one free parameter, Q ∝ a^k with the others fixed: then the
//! start rescales a by (Σ yᵢ mᵢ / Σ mᵢ²)^{1/k}, the least-squares factor between the model
//! mᵢ at the default and the data yᵢ. This holds exactly for L(θ) ∝ F0 (eq. ltetha),
//! V(0) ∝ F0^{3/2} μT0^{−1/2} (eq. vheap), Q ∝ F0^{5/2} μT0^{−1/2} (eq. qheap), and
//! L0, L, L* ∝ F0. For `theta-min`, tanθmin = μ gives μ = tan(mean θmin).
//! `--start NAME=VALUE` ([`QuantityFit::start`]'s overrides) replaces any of them.

use super::data::Dataset;
use super::problem::FitProblem;
use crate::error::{Error, Range, Result};
use crate::eval::{evaluate_with, Input, Inputs, Method, Options, Quantity};
// The parameters that can be freed are the rows of the one parameter table, in `Params`
// order; the inputs are `Input::ALL`, the flows' inputs `Flow::inputs`.
use crate::model::inputs::{MU_I_PARAMETERS, NGF_PARAMETERS, PARAMETERS};
use crate::model::mu_i::MuIParams;
use crate::model::ngf::NgfParams;
use crate::model::Params;
use crate::profile::{flow_profile, Flow};

/// Which closure and path the model is computed with.
///
/// ```
/// let m = granshear::fit::quantity::ModelChoice::default();
/// assert!(!m.numeric && m.mu_loose.is_none() && m.ngf.ngf_a == 0.48);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ModelChoice {
    /// The general numeric path even where a closed form exists.
    pub numeric: bool,
    /// μ(φm) of the linear-friction closure (general path), or the paper's constant μ.
    pub mu_loose: Option<f64>,
    /// μ(I)'s parameters, for the `mui-` quantities and as the `ngf-` ones' local law.
    pub mu_i: MuIParams,
    /// The nonlocal fluidity's amplitude A and form (its local law is `mu_i`).
    pub ngf: NgfParams,
}

impl ModelChoice {
    fn options(&self) -> Options {
        let method = if self.numeric { Method::Numeric } else { Method::Analytic };
        let ngf = self.ngf.over(&self.mu_i);
        Options { method, mu_loose: self.mu_loose, mu_i: self.mu_i, ngf, ..Options::default() }
    }
}

/// One thing a fit may vary: a row of one of the parameter tables, or an input.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Knob {
    Parameter(usize),
    MuI(usize),
    Ngf(usize),
    Input(Input),
}

fn knob(name: &str) -> Result<Knob> {
    if let Some(i) = PARAMETERS.iter().position(|p| p.name == name) {
        return Ok(Knob::Parameter(i));
    }
    if let Some(i) = MU_I_PARAMETERS.iter().position(|p| p.name == name) {
        return Ok(Knob::MuI(i));
    }
    if let Some(i) = NGF_PARAMETERS.iter().position(|p| p.name == name) {
        return Ok(Knob::Ngf(i));
    }
    Input::from_name(name).map(Knob::Input).ok_or_else(|| Error::UnknownParameter {
        name: name.to_string(),
        known: PARAMETERS
            .iter()
            .map(|p| p.name)
            .chain(MU_I_PARAMETERS.iter().map(|p| p.name))
            .chain(NGF_PARAMETERS.iter().map(|p| p.name))
            .chain(Input::ALL.iter().map(|i| i.name()))
            .collect::<Vec<_>>()
            .join(", "),
    })
}

fn knob_name(k: Knob) -> &'static str {
    match k {
        Knob::Parameter(i) => PARAMETERS[i].name,
        Knob::MuI(i) => MU_I_PARAMETERS[i].name,
        Knob::Ngf(i) => NGF_PARAMETERS[i].name,
        Knob::Input(i) => i.name(),
    }
}

/// What is held fixed and what varies: shared by the quantity and the profile problems.
#[derive(Debug, Clone)]
struct Setup {
    params: Params,
    inputs: Inputs,
    options: Options,
    free: Vec<Knob>,
    names: Vec<&'static str>,
    data: Dataset,
    columns: Vec<Input>,
}

impl Setup {
    /// Checks the names against the inputs the model uses (`uses`) and the data columns.
    fn new(
        what: &str,
        uses: &[Input],
        data: Dataset,
        free: &[&str],
        params: Params,
        inputs: Inputs,
        model: ModelChoice,
    ) -> Result<Setup> {
        let free: Vec<Knob> = free.iter().map(|n| knob(n)).collect::<Result<_>>()?;
        let refuse =
            |name: &str| Error::UnusedParameter { quantity: what.to_string(), name: name.to_string() };
        let conflict = |message: String| Error::Input { file: "fit".to_string(), line: 0, message };
        let mut columns = Vec::new();
        for c in &data.columns {
            let input = match knob(c) {
                Ok(Knob::Input(i)) if uses.contains(&i) => i,
                _ => return Err(refuse(c)),
            };
            if inputs.get(input).is_some() || free.contains(&Knob::Input(input)) {
                return Err(conflict(format!("input {c} is a data column and also fixed or free")));
            }
            columns.push(input);
        }
        for (k, &f) in free.iter().enumerate() {
            if free[..k].contains(&f) {
                return Err(conflict(format!("{} is freed twice", knob_name(f))));
            }
            if let Knob::Input(i) = f {
                if !uses.contains(&i) {
                    return Err(refuse(i.name()));
                }
            }
        }
        for i in Input::ALL {
            let given = inputs.get(i).is_some();
            if given && !uses.contains(&i) {
                return Err(refuse(i.name()));
            }
            if uses.contains(&i) && !given && !columns.contains(&i) && !free.contains(&Knob::Input(i)) {
                return Err(Error::MissingInput { quantity: what.to_string(), name: i.name() });
            }
        }
        params.validate()?;
        model.mu_i.validate()?;
        let names = free.iter().map(|&k| knob_name(k)).collect();
        Ok(Setup { params, inputs, options: model.options(), free, names, data, columns })
    }

    /// The parameters, options and fixed inputs with the free values `p` put in.
    fn with(&self, p: &[f64]) -> (Params, Options, Inputs) {
        let (mut params, mut options, mut inputs) = (self.params, self.options, self.inputs);
        for (&k, &v) in self.free.iter().zip(p) {
            match k {
                Knob::Parameter(i) => (PARAMETERS[i].set)(&mut params, v),
                Knob::MuI(i) => (MU_I_PARAMETERS[i].set)(&mut options.mu_i, v),
                Knob::Ngf(i) => (NGF_PARAMETERS[i].set)(&mut options.ngf, v),
                Knob::Input(i) => inputs.set(i, v),
            }
        }
        // The fluidity's local law is μ(I)'s: one copy of μs, μ2, I0, φ for both.
        options.ngf = options.ngf.over(&options.mu_i);
        (params, options, inputs)
    }

    fn value_of(&self, k: Knob) -> f64 {
        match k {
            Knob::Parameter(i) => (PARAMETERS[i].get)(&self.params),
            Knob::MuI(i) => (MU_I_PARAMETERS[i].get)(&self.options.mu_i),
            Knob::Ngf(i) => (NGF_PARAMETERS[i].get)(&self.options.ngf),
            Knob::Input(i) => self.inputs.get(i).unwrap_or(0.0),
        }
    }

    /// The default start: the fixed values, with `overrides` put in (unknown or non-free
    /// names refused).
    fn start(&self, overrides: &[(String, f64)]) -> Result<Vec<f64>> {
        let mut start: Vec<f64> = self.free.iter().map(|&k| self.value_of(k)).collect();
        for (name, value) in overrides {
            let k = knob(name)?;
            let at = self.free.iter().position(|&f| f == k).ok_or_else(|| Error::Input {
                file: "fit".to_string(),
                line: 0,
                message: format!("--start {name}: {name} is not a free parameter"),
            })?;
            start[at] = *value;
        }
        Ok(start)
    }

    fn ranges(&self) -> Vec<Range> {
        let phi_m_alone = !self.free.contains(&Knob::Parameter(1));
        self.free
            .iter()
            .map(|&k| match k {
                // φm < φM is transformed only when φM is fixed; with both free it is a
                // coupled constraint the solver's barrier keeps (see solver).
                Knob::Parameter(0) if phi_m_alone => Range::open(0.0, self.params.phi_max),
                Knob::Parameter(0) | Knob::Parameter(1) => Range::open(0.0, 1.0),
                Knob::Parameter(4) => Range::at_least(0.0),
                Knob::Parameter(_) => Range::positive_from(0.0),
                // μs ≥ 0 (μs < μ2 is a coupled constraint: a step past it is refused by
                // the model and rejected, as φm < φM); φ in (0, 1]; the others positive.
                Knob::MuI(0) => Range::at_least(0.0),
                Knob::MuI(3) => Range::open(0.0, 1.0),
                Knob::MuI(_) | Knob::Ngf(_) => Range::positive_from(0.0),
                Knob::Input(_) => Range::open(f64::NEG_INFINITY, f64::INFINITY),
            })
            .collect()
    }

    fn scales(&self) -> Vec<f64> {
        self.free.iter().map(|&k| self.value_of(k).abs().max(1e-3)).collect()
    }

    fn weighted_residuals(&self, model: &[f64]) -> Vec<f64> {
        let data = &self.data;
        (0..model.len())
            .map(|i| {
                let r = model[i] - data.values[i];
                data.sigma.as_ref().map_or(r, |s| r / s[i])
            })
            .collect()
    }
}

/// The [`FitProblem`] of a problem type with a `setup: Setup` and `model_values`: the
/// residuals from its model, the rest from the setup.
macro_rules! setup_problem {
    ($problem:ty, $describe:expr) => {
        impl FitProblem for $problem {
            fn parameter_names(&self) -> &[&'static str] {
                &self.setup.names
            }
            fn residuals(&self, p: &[f64]) -> Result<Vec<f64>> {
                Ok(self.setup.weighted_residuals(&self.model_values(p)?))
            }
            fn description(&self) -> String {
                ($describe)(self)
            }
            fn weighted(&self) -> bool {
                self.setup.data.sigma.is_some()
            }
            fn parameter_ranges(&self) -> Vec<Range> {
                self.setup.ranges()
            }
            fn parameter_scales(&self) -> Vec<f64> {
                self.setup.scales()
            }
        }
    };
}

/// A fit of one named quantity to data over its swept inputs.
///
/// ```
/// use granshear::fit::{data::Dataset, quantity::{QuantityFit, ModelChoice}, solver::fit};
/// use granshear::{Params, eval::Inputs};
/// // L(θ) = F0/(φM K) at three angles, exact for F0 = 1.3.
/// let truth = Params { f0: 1.3, ..Params::default() };
/// let thetas = [0.40, 0.42, 0.44];
/// let values = thetas.iter().map(|&t| Ok(granshear::analytic::heap::Heap::new(&truth, t)?.thickness()))
///     .collect::<granshear::error::Result<Vec<f64>>>()?;
/// let data = Dataset::new(vec!["theta".into()], thetas.iter().map(|&t| vec![t]).collect(), values, None, "x")?;
/// let problem = QuantityFit::new("heap-thickness", data, &["f0"], Params::default(),
///     Inputs::default(), ModelChoice::default())?;
/// let start = problem.start(&[])?;
/// assert!((start[0] - 1.3).abs() < 1e-12); // the closed-form start is exact here
/// let result = fit(&problem, &start)?;
/// assert!((result.values[0] - 1.3).abs() < 1e-12);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct QuantityFit {
    quantity: Quantity,
    setup: Setup,
}

impl QuantityFit {
    /// The problem of `quantity` (a name of `granshear quantities`) over `data`, freeing
    /// `free`, with everything else from `params` and `inputs` (θ in radians).
    pub fn new(
        quantity: &str,
        data: Dataset,
        free: &[&str],
        params: Params,
        inputs: Inputs,
        model: ModelChoice,
    ) -> Result<QuantityFit> {
        let q = Quantity::from_name(quantity)?;
        let setup = Setup::new(q.name(), q.inputs(), data, free, params, inputs, model)?;
        Ok(QuantityFit { quantity: q, setup })
    }

    /// The input columns a data file for `quantity` may have (its inputs' code names).
    ///
    /// ```
    /// assert_eq!(granshear::fit::quantity::QuantityFit::columns("heap-phi")?, vec!["theta", "z"]);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn columns(quantity: &str) -> Result<Vec<&'static str>> {
        Ok(Quantity::from_name(quantity)?.inputs().iter().map(|i| i.name()).collect())
    }

    /// Whether the quantity's value is an angle (radians).
    ///
    /// ```
    /// # use granshear::fit::quantity::QuantityFit;
    /// assert!(QuantityFit::is_angle("theta-min")?);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn is_angle(quantity: &str) -> Result<bool> {
        Ok(Quantity::from_name(quantity)?.is_angle())
    }

    /// The data the problem fits.
    pub fn data(&self) -> &Dataset {
        &self.setup.data
    }

    /// The start (see the module doc), with `overrides` (name, value) put in.
    pub fn start(&self, overrides: &[(String, f64)]) -> Result<Vec<f64>> {
        let mut start = self.setup.start(&[])?;
        if let Some((at, power)) = self.power_law() {
            let model = self.model_values(&start)?;
            let (dm, mm) = model
                .iter()
                .zip(&self.setup.data.values)
                .fold((0.0, 0.0), |(a, b), (m, d)| (a + m * d, b + m * m));
            let factor = dm / mm;
            if factor.is_finite() && factor > 0.0 {
                start[at] *= factor.powf(1.0 / power);
            }
        }
        if self.quantity == Quantity::ThetaMin {
            if let Some(at) = self.setup.free.iter().position(|&k| k == Knob::Parameter(4)) {
                let values = &self.setup.data.values;
                start[at] = (values.iter().sum::<f64>() / values.len().max(1) as f64).tan();
            }
        }
        let defaults = self.setup.start(overrides)?;
        for (name, _) in overrides {
            if let Some(at) = self.setup.names.iter().position(|n| n == name) {
                start[at] = defaults[at];
            }
        }
        Ok(start)
    }

    /// The free parameter (index) the quantity is a power law in, with the exponent, if
    /// it is the only one of its table entry that is free.
    fn power_law(&self) -> Option<(usize, f64)> {
        let lengths = [
            Quantity::HeapThickness,
            Quantity::GravityStaticLength,
            Quantity::GravityMovingLength,
            Quantity::ChuteLayerLength,
        ];
        let q = self.quantity;
        let table: &[(usize, f64)] = if lengths.contains(&q) {
            &[(2, 1.0)]
        } else if q == Quantity::HeapSurfaceVelocity {
            &[(2, 1.5), (3, -0.5)]
        } else if q == Quantity::HeapFlux {
            &[(2, 2.5), (3, -0.5)]
        } else {
            &[]
        };
        if self.setup.options.mu_loose.is_some() {
            return None;
        }
        let free = &self.setup.free;
        table.iter().find_map(|&(param, power)| {
            free.iter().position(|&k| k == Knob::Parameter(param)).map(|at| (at, power))
        })
    }

    /// The model's value at every data row for free values `p`.
    ///
    /// A swept input outside its range at a row is an error placed at that row's line
    /// (or label), so that a user can find the data point to change.
    pub fn model_values(&self, p: &[f64]) -> Result<Vec<f64>> {
        let data = &self.setup.data;
        let at_row = |i: usize, e: Error| match &e {
            Error::OutOfRange { name, .. } | Error::InvalidInput { name, .. }
                if data.columns.iter().any(|c| c == name) =>
            {
                data.error_at(i, e.to_string())
            }
            _ => e,
        };
        data.rows.iter().enumerate().map(|(i, row)| self.model_at(p, row).map_err(|e| at_row(i, e))).collect()
    }

    /// The model's value at one row of swept inputs (in [`Dataset::columns`] order).
    pub fn model_at(&self, p: &[f64], row: &[f64]) -> Result<f64> {
        let (params, options, mut inputs) = self.setup.with(p);
        for (&input, &v) in self.setup.columns.iter().zip(row) {
            inputs.set(input, v);
        }
        let evaluation = evaluate_with(self.quantity, &params, &inputs, &options)?;
        evaluation
            .value
            .ok_or_else(|| Error::NoSolution(format!("{} has no value at {:?}", self.quantity.name(), row)))
    }
}

setup_problem!(QuantityFit, |q: &QuantityFit| q.quantity.name().to_string());

/// The columns of a profile that can be fitted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProfileColumn {
    /// V(z).
    Velocity,
    /// φ(z).
    Phi,
    /// u(z) = φM − φ(z).
    Gap,
    /// τxz(z).
    TauXz,
    /// τzz(z).
    TauZz,
}

impl ProfileColumn {
    /// The column of a name as `granshear profile` prints it.
    ///
    /// ```
    /// use granshear::fit::quantity::ProfileColumn;
    /// assert_eq!(ProfileColumn::from_name("velocity")?, ProfileColumn::Velocity);
    /// assert!(ProfileColumn::from_name("speed").is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn from_name(name: &str) -> Result<ProfileColumn> {
        Ok(match name {
            "velocity" => ProfileColumn::Velocity,
            "phi" => ProfileColumn::Phi,
            "gap" => ProfileColumn::Gap,
            "tau_xz" => ProfileColumn::TauXz,
            "tau_zz" => ProfileColumn::TauZz,
            _ => {
                let columns = ["velocity", "phi", "gap", "tau_xz", "tau_zz"];
                return Err(Error::InvalidInput {
                    name: "column",
                    reason: format!(
                        "unknown profile column `{name}`{}; the columns are {}",
                        crate::format::suggest::did_you_mean(name, columns),
                        columns.join(", ")
                    ),
                });
            }
        })
    }

    /// Its name as `granshear profile` prints it.
    ///
    /// ```
    /// use granshear::fit::quantity::ProfileColumn;
    /// assert_eq!(ProfileColumn::TauXz.name(), "tau_xz");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            ProfileColumn::Velocity => "velocity",
            ProfileColumn::Phi => "phi",
            ProfileColumn::Gap => "gap",
            ProfileColumn::TauXz => "tau_xz",
            ProfileColumn::TauZz => "tau_zz",
        }
    }
}

/// A fit of one column of a flow's profile to data rows (z, value).
///
/// The profile is computed on a uniform grid by [`flow_profile`] (the heap's down to the
/// deepest data z) and read at the data's z by cubic Lagrange interpolation through the
/// four nearest nodes; when the data z are themselves that uniform grid from 0 (as
/// `granshear profile` prints it), the nodes are the data points and no interpolation error
/// enters. Otherwise the grid has max(4n, 401) nodes, an interpolation error O(Δz⁴ V⁗).
///
/// ```
/// use granshear::fit::{data::Dataset, quantity::{ProfileFit, ProfileColumn, ModelChoice}, solver::fit};
/// use granshear::{Params, eval::Inputs};
/// let inputs = Inputs { theta: Some(0.45), ..Inputs::default() };
/// let truth = Params { mu: 0.38, ..Params::default() };
/// let z: Vec<f64> = (0..21).map(|i| 0.2 * i as f64).collect();
/// let shape = Dataset::new(vec!["z".into()], z.iter().map(|&x| vec![x]).collect(), vec![0.0; 21], None, "x")?;
/// let exact = ProfileFit::new("heap", ProfileColumn::Velocity, shape.clone(), &["mu"], truth, inputs,
///     ModelChoice::default())?.model_values(&[0.38])?;
/// let data = Dataset { values: exact, ..shape };
/// let problem = ProfileFit::new("heap", ProfileColumn::Velocity, data, &["mu"], Params::default(), inputs,
///     ModelChoice::default())?;
/// let result = fit(&problem, &problem.start(&[])?)?;
/// assert!((result.values[0] - 0.38).abs() < 1e-8);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct ProfileFit {
    flow: Flow,
    column: ProfileColumn,
    setup: Setup,
    /// Whether the data z are the uniform grid 0, z_max/(n−1), …, z_max.
    on_grid: bool,
}

impl ProfileFit {
    /// The problem of `column` of the profile of `flow` (`heap`, `plate`, `plane`,
    /// `gravity`, `chute`) over data with one column `z`.
    pub fn new(
        flow: &str,
        column: ProfileColumn,
        data: Dataset,
        free: &[&str],
        params: Params,
        inputs: Inputs,
        model: ModelChoice,
    ) -> Result<ProfileFit> {
        let flow = Flow::from_name(flow)?;
        let what = format!("profile {}", flow.name());
        if !flow.columns().contains(&column.name()) {
            return Err(Error::Unavailable {
                quantity: format!("{what} column {}", column.name()),
                reason: format!("the {} profile has the columns {}", flow.name(), flow.columns().join(", ")),
            });
        }
        if data.columns != ["z"] {
            return Err(Error::Input {
                file: "fit".to_string(),
                line: 1,
                message: format!(
                    "a profile fit needs the columns z and value, not {}",
                    data.columns.join(", ")
                ),
            });
        }
        let mut uses = flow.inputs().to_vec();
        uses.push(Input::Z);
        let setup = Setup::new(&what, &uses, data, free, params, inputs, model)?;
        let z: Vec<f64> = setup.data.rows.iter().map(|r| r[0]).collect();
        let (n, z_max) = (z.len(), z.iter().copied().fold(0.0, f64::max));
        let on_grid = n >= 2
            && z.iter()
                .enumerate()
                .all(|(i, &x)| (x - z_max * i as f64 / (n - 1) as f64).abs() <= 1e-12 * z_max);
        Ok(ProfileFit { flow, column, setup, on_grid })
    }

    /// The data the problem fits.
    pub fn data(&self) -> &Dataset {
        &self.setup.data
    }

    /// The start: the fixed values, with `overrides` (name, value) put in.
    pub fn start(&self, overrides: &[(String, f64)]) -> Result<Vec<f64>> {
        self.setup.start(overrides)
    }

    /// The profile column at every data z for free values `p`.
    pub fn model_values(&self, p: &[f64]) -> Result<Vec<f64>> {
        let z: Vec<f64> = self.setup.data.rows.iter().map(|r| r[0]).collect();
        self.model_at_depths(p, &z)
    }

    /// The profile column at depths `z` (any order) for free values `p`.
    pub fn model_at_depths(&self, p: &[f64], z: &[f64]) -> Result<Vec<f64>> {
        let (params, options, inputs) = self.setup.with(p);
        let options = &options;
        let n = self.setup.data.rows.len();
        let same_grid = self.on_grid && z.len() == n;
        let points = if same_grid { n } else { (4 * z.len()).max(401) };
        let z_max = z.iter().copied().fold(0.0, f64::max);
        let depth = if self.flow.has_depth() {
            // The heap's grid is in units of its depth scale: read that scale off a
            // two-point profile over one scale.
            let scale = flow_profile(self.flow, &params, options, &inputs, 2, 1.0)?.z[1];
            z_max / scale
        } else {
            0.0
        };
        let profile = flow_profile(self.flow, &params, options, &inputs, points, depth)?;
        let column = match self.column {
            ProfileColumn::Velocity => &profile.velocity,
            ProfileColumn::Phi => &profile.phi,
            ProfileColumn::Gap => &profile.gap,
            ProfileColumn::TauXz => &profile.tau_xz,
            ProfileColumn::TauZz => &profile.tau_zz,
        };
        if same_grid {
            return Ok(column.clone());
        }
        z.iter().map(|&x| interpolate(&profile.z, column, x)).collect()
    }
}

/// Cubic Lagrange interpolation of (xs, ys) at x through the four nearest nodes; x must
/// lie in [xs₀, xs_last] (within an ulp-sized slack), else [`Error::OutOfRange`] on z.
fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> Result<f64> {
    let (first, last) = (xs[0], xs[xs.len() - 1]);
    let slack = 1e-12 * last.abs().max(1.0);
    if !(x >= first - slack && x <= last + slack) {
        return Err(Error::out_of_range("z", x, Range::closed(first, last), "(the profile's extent)"));
    }
    let k = xs.partition_point(|&v| v <= x).clamp(1, xs.len() - 1) - 1;
    if xs[k] == x {
        return Ok(ys[k]);
    }
    let lo = k.saturating_sub(1).min(xs.len().saturating_sub(4));
    let hi = (lo + 4).min(xs.len());
    let mut sum = 0.0;
    for i in lo..hi {
        let mut weight = 1.0;
        for j in lo..hi {
            if j != i {
                weight *= (x - xs[j]) / (xs[i] - xs[j]);
            }
        }
        sum += weight * ys[i];
    }
    Ok(sum)
}

setup_problem!(ProfileFit, |p: &ProfileFit| format!("profile {} {}", p.flow.name(), p.column.name()));
