//! The flow inputs and the model parameters, each defined once.
//!
//! Why: the CLI's flags, the scene files' `[inputs]` and `[params]` tables, eval's lookup,
//! `granshear quantities` and docs/quantities.md all name the same twelve inputs, the six
//! parameters of the paper's closure and the four of μ(I). They used to be listed in four places (with the parameter defaults copied
//! twice); now [`INPUTS`], [`PARAMETERS`] and [`MU_I_PARAMETERS`] are the only lists, and everything else is
//! generated from them: the CLI builds its flags from the rows, scenes look their keys up
//! in them, and a test checks that [`Inputs`]' serde field names are the table's names.
//!
//! What: [`Input`] (one variant per input) with its [`InputSpec`] row — code name, CLI flag,
//! symbol, [`Unit`], the valid range as the constructors check it, and a one-line
//! description — and [`Inputs`], the bag of given values (θ in radians). The ranges here
//! are documentation (what `--help` shows); the checks themselves stay in the flows'
//! constructors, which know the parameters the bounds depend on.
//!
//! Tested by the doctests below, by `inputs_serde_names_are_the_table_names` in this file,
//! and by `tests/cli.rs` (every flag comes from here) and `tests/errors.rs`.
//!
//! ```
//! use granshear::model::inputs::{Input, Inputs, INPUTS};
//! assert_eq!(INPUTS.len(), Input::ALL.len());
//! let mut given = Inputs::default();
//! given.set(Input::PhiW, 0.55);
//! assert_eq!(given.given().collect::<Vec<_>>(), vec![(Input::PhiW, 0.55)]);
//! assert_eq!(Input::PhiW.spec().symbol, "φw");
//! ```

use super::mu_i::MuIParams;
use super::ngf::NgfParams;
use super::Params;
use serde::{Deserialize, Serialize};

/// The unit of an input or quantity, in the model's units (D = g = ρ = 1).
///
/// ```
/// use granshear::model::inputs::Unit;
/// assert_eq!((Unit::Angle.library(), Unit::Angle.cli()), ("rad", "deg"));
/// assert_eq!(Unit::Flux.cli(), "D√(gD)");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Unit {
    /// An angle: radians in the library, degrees on the CLI.
    Angle,
    /// A length, in grain diameters D.
    Length,
    /// A velocity, in √(gD).
    Velocity,
    /// A stress or pressure, in ρgD.
    Stress,
    /// A grain volume flux per unit width, in D√(gD).
    Flux,
    /// A shear rate, in √(g/D).
    ShearRate,
    /// A pure number (compactions, ratios, friction coefficients).
    One,
}

impl Unit {
    /// The unit of a value as the library takes or returns it.
    pub fn library(self) -> &'static str {
        match self {
            Unit::Angle => "rad",
            other => other.cli(),
        }
    }

    /// The unit as the CLI takes and prints it (and as the JSON's `"unit"` names it).
    pub fn cli(self) -> &'static str {
        match self {
            Unit::Angle => "deg",
            Unit::Length => "D",
            Unit::Velocity => "√(gD)",
            Unit::Stress => "ρgD",
            Unit::Flux => "D√(gD)",
            Unit::ShearRate => "√(g/D)",
            Unit::One => "1",
        }
    }
}

/// One row of the input table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputSpec {
    /// The input.
    pub input: Input,
    /// Its code name (`theta`, `phi_w`, …), as in docs/MODEL.md, scene files and the JSON output.
    pub name: &'static str,
    /// Its CLI flag without the dashes (`phi-w`).
    pub flag: &'static str,
    /// Its symbol in the paper's notation (`θ`, `φw`).
    pub symbol: &'static str,
    /// Its unit.
    pub unit: Unit,
    /// The valid range, as the flows' constructors check it.
    pub range: &'static str,
    /// What it is, in one line, naming no flow (which flows read it comes from the flow
    /// registry: the CLI's help lists them).
    pub description: &'static str,
}

/// An input a quantity, profile or scene may read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Input {
    /// θ, the inclination.
    Theta,
    /// z, the coordinate across the flow.
    Z,
    /// h, the layer thickness or gap.
    H,
    /// Vs, the slip velocity on a plate.
    Vs,
    /// φ0, the compaction at rest.
    Phi0,
    /// S, the shear stress.
    S,
    /// P, the pressure load.
    P,
    /// φw, the wall compaction.
    PhiW,
    /// Q, an imposed flux.
    Q,
    /// φ(0), the top compaction of a moving profile.
    PhiTop,
    /// I, the inertial number γ̇D/√(P/ρp) of a plane-shear state.
    InertialNumber,
    /// W, the half-width of a μ(I) chute.
    HalfWidth,
}

/// Every input, one row each, in the order of [`Input::ALL`].
pub const INPUTS: &[InputSpec] = &[
    InputSpec {
        input: Input::Theta,
        name: "theta",
        flag: "theta",
        symbol: "θ",
        unit: Unit::Angle,
        range: "(θmin, θmax): tan θmin = μ, tan θmax = μ + μT/μN",
        description: "inclination of the free surface",
    },
    InputSpec {
        input: Input::Z,
        name: "z",
        flag: "z",
        symbol: "z",
        unit: Unit::Length,
        range: "[0, ∞); chute: from the mid-plane to the wall",
        description: "coordinate across the flow (depth, or distance from the mid-plane)",
    },
    InputSpec {
        input: Input::H,
        name: "h",
        flag: "h",
        symbol: "h",
        unit: Unit::Length,
        range: "(0, ∞)",
        description: "layer thickness, or gap between the plates",
    },
    InputSpec {
        input: Input::Vs,
        name: "vs",
        flag: "vs",
        symbol: "Vs",
        unit: Unit::Velocity,
        range: "[0, ∞)",
        description: "slip velocity at the base of the layer",
    },
    InputSpec {
        input: Input::Phi0,
        name: "phi0",
        flag: "phi0",
        symbol: "φ0",
        unit: Unit::One,
        range: "[φm, φM) (with gravity); (φm, φM) (without)",
        description: "compaction at rest (uniform, or at the upper plate)",
    },
    InputSpec {
        input: Input::S,
        name: "s",
        flag: "s",
        symbol: "S",
        unit: Unit::Stress,
        range: "[0, ∞); (0, ∞) for φ*",
        description: "imposed shear stress",
    },
    InputSpec {
        input: Input::P,
        name: "p",
        flag: "p",
        symbol: "P",
        unit: Unit::Stress,
        range: "(0, ∞)",
        description: "imposed pressure (normal stress)",
    },
    InputSpec {
        input: Input::PhiW,
        name: "phi_w",
        flag: "phi-w",
        symbol: "φw",
        unit: Unit::One,
        range: "(φm, φ*), P = F(φ*)",
        description: "compaction at the wall",
    },
    InputSpec {
        input: Input::Q,
        name: "q",
        flag: "q",
        symbol: "Q",
        unit: Unit::Flux,
        range: "(Q_heap(θ), ∞)",
        description: "imposed flux",
    },
    InputSpec {
        input: Input::PhiTop,
        name: "phi_top",
        flag: "phi-top",
        symbol: "φ(0)",
        unit: Unit::One,
        range: "(0, φM)",
        description: "compaction at the top of a moving profile",
    },
    InputSpec {
        input: Input::InertialNumber,
        name: "inertial_number",
        flag: "inertial-number",
        symbol: "I",
        unit: Unit::One,
        range: "[0, I_max), I_max = ((1 − F(φm)/P)/μN(φm))^½",
        description: "inertial number γ̇D/√(P/ρp) (grain density ρp)",
    },
    InputSpec {
        input: Input::HalfWidth,
        name: "half_width",
        flag: "half-width",
        symbol: "W",
        unit: Unit::Length,
        range: "(0, μ2 P/φ)",
        description: "half-width between walls at x = ±W",
    },
];

impl Input {
    /// Every input, in the order of [`INPUTS`].
    pub const ALL: [Input; 12] = [
        Input::Theta,
        Input::Z,
        Input::H,
        Input::Vs,
        Input::Phi0,
        Input::S,
        Input::P,
        Input::PhiW,
        Input::Q,
        Input::PhiTop,
        Input::InertialNumber,
        Input::HalfWidth,
    ];

    /// Its row of [`INPUTS`].
    ///
    /// ```
    /// use granshear::model::inputs::{Input, Unit};
    /// assert_eq!(Input::Theta.spec().unit, Unit::Angle);
    /// ```
    pub fn spec(self) -> &'static InputSpec {
        // INPUTS is in the order of ALL (checked by a test), so the index is the position.
        &INPUTS[self as usize]
    }

    /// The input's code name (`theta`, `phi_w`, …), as in docs/MODEL.md and the JSON output.
    ///
    /// ```
    /// assert_eq!(granshear::eval::Input::PhiW.name(), "phi_w");
    /// ```
    pub fn name(self) -> &'static str {
        self.spec().name
    }

    /// The input of a code name, if there is one.
    ///
    /// ```
    /// use granshear::model::inputs::Input;
    /// assert_eq!(Input::from_name("phi_top"), Some(Input::PhiTop));
    /// assert_eq!(Input::from_name("depth"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Input> {
        INPUTS.iter().find(|s| s.name == name).map(|s| s.input)
    }
}

/// The inputs given for one evaluation (θ in radians).
///
/// ```
/// let inputs = granshear::eval::Inputs { z: Some(2.0), ..Default::default() };
/// assert_eq!(inputs.get(granshear::eval::Input::Z), Some(2.0));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inputs {
    /// θ (radians).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub theta: Option<f64>,
    /// z.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z: Option<f64>,
    /// h.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// Vs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vs: Option<f64>,
    /// φ0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi0: Option<f64>,
    /// S.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub s: Option<f64>,
    /// P.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub p: Option<f64>,
    /// φw.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi_w: Option<f64>,
    /// Q.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub q: Option<f64>,
    /// φ(0) of a moving profile.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi_top: Option<f64>,
    /// I of a plane-shear state.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inertial_number: Option<f64>,
    /// W of a μ(I) chute.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub half_width: Option<f64>,
}

impl Inputs {
    /// Gives one input a value.
    ///
    /// ```
    /// use granshear::eval::{Input, Inputs};
    /// let mut inputs = Inputs::default();
    /// inputs.set(Input::S, 0.9);
    /// assert_eq!(inputs.s, Some(0.9));
    /// ```
    pub fn set(&mut self, input: Input, value: f64) {
        *self.slot_mut(input) = Some(value);
    }

    /// The given inputs and their values, in the order of [`INPUTS`].
    ///
    /// ```
    /// use granshear::eval::{Input, Inputs};
    /// let inputs = Inputs { p: Some(3.0), theta: Some(0.4), ..Inputs::default() };
    /// let names: Vec<_> = inputs.given().map(|(i, _)| i.name()).collect();
    /// assert_eq!(names, ["theta", "p"]);
    /// ```
    pub fn given(&self) -> impl Iterator<Item = (Input, f64)> + '_ {
        Input::ALL.into_iter().filter_map(|i| self.get(i).map(|v| (i, v)))
    }
}

/// [`Inputs::get`] and [`Inputs::slot_mut`] from one list of (variant, field), so that the
/// two matches cannot drift apart. `get` reads the field by value: eval reads every input of
/// a request (to refuse those a quantity does not read), and reading through `slot_mut` on
/// a copy of all twelve was most of that cost.
macro_rules! input_slots {
    ($($variant:ident => $field:ident),* $(,)?) => {
        impl Inputs {
            /// The value of one input, if given.
            ///
            /// ```
            /// use granshear::eval::{Input, Inputs};
            /// assert_eq!(Inputs::default().get(Input::Theta), None);
            /// ```
            pub fn get(&self, input: Input) -> Option<f64> {
                match input {
                    $(Input::$variant => self.$field,)*
                }
            }

            /// The slot of one input, to give, change or remove its value.
            ///
            /// ```
            /// use granshear::eval::{Input, Inputs};
            /// let mut inputs = Inputs { h: Some(2.0), ..Inputs::default() };
            /// *inputs.slot_mut(Input::H) = None;
            /// assert_eq!(inputs, Inputs::default());
            /// ```
            pub fn slot_mut(&mut self, input: Input) -> &mut Option<f64> {
                match input {
                    $(Input::$variant => &mut self.$field,)*
                }
            }
        }
    };
}

input_slots!(
    Theta => theta,
    Z => z,
    H => h,
    Vs => vs,
    Phi0 => phi0,
    S => s,
    P => p,
    PhiW => phi_w,
    Q => q,
    PhiTop => phi_top,
    InertialNumber => inertial_number,
    HalfWidth => half_width,
);

/// One row of a parameter table: a field of [`Params`] (the paper's closure, the default
/// `T`) or of [`MuIParams`] (the μ(I) rheology).
#[derive(Debug)]
pub struct ParamSpec<T: 'static = Params> {
    /// Its code name (`phi_m`, …), as in docs/MODEL.md, scene files and the JSON output.
    pub name: &'static str,
    /// Its CLI flag without the dashes (`phi-m`).
    pub flag: &'static str,
    /// Its symbol in the paper's notation.
    pub symbol: &'static str,
    /// The valid range, as [`Params::validate`] checks it.
    pub range: &'static str,
    /// What it is, in one line.
    pub description: &'static str,
    /// Reads the field.
    pub get: fn(&T) -> f64,
    /// Writes the field.
    pub set: fn(&mut T, f64),
}

// Derived Clone/Copy would ask T: Clone; the row holds only references and fn pointers.
impl<T> Clone for ParamSpec<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for ParamSpec<T> {}

// Two rows are the same row when they name the same field (fn pointers do not compare).
impl<T> PartialEq for ParamSpec<T> {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl<T: Default> ParamSpec<T> {
    /// The default value, from `T::default()` ([`Params::default`],
    /// [`MuIParams::default`]; never copied elsewhere).
    ///
    /// ```
    /// use granshear::model::inputs::{MU_I_PARAMETERS, PARAMETERS};
    /// assert_eq!(PARAMETERS[4].name, "mu");
    /// assert_eq!(PARAMETERS[4].default(), granshear::Params::default().mu);
    /// assert_eq!(MU_I_PARAMETERS[2].name, "i0");
    /// assert_eq!(MU_I_PARAMETERS[2].default(), granshear::model::mu_i::MuIParams::default().i0);
    /// ```
    pub fn default(&self) -> f64 {
        (self.get)(&T::default())
    }
}

impl ParamSpec {
    /// The row of a code name, if there is one.
    ///
    /// ```
    /// assert!(granshear::model::inputs::ParamSpec::from_name("dilatancy").is_some());
    /// ```
    pub fn from_name(name: &str) -> Option<&'static ParamSpec> {
        PARAMETERS.iter().find(|s| s.name == name)
    }
}

/// One row of a parameter table, for the field `$field` of the table's struct: its code
/// name is the field's name and `get`/`set` read and write that field, so the three
/// cannot drift apart. `param!(field, "flag", "symbol", "range", "description")`.
macro_rules! param {
    ($field:ident, $flag:literal, $symbol:literal, $range:literal, $description:literal) => {
        ParamSpec {
            name: stringify!($field),
            flag: $flag,
            symbol: $symbol,
            range: $range,
            description: $description,
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

/// Every parameter of the paper's closure (eq. eq:FmuT), one row each, in the order of the
/// fields of [`Params`]. All are pure numbers in the model's units (F0 in ρgD).
pub const PARAMETERS: &[ParamSpec] = &[
    param!(phi_m, "phi-m", "φm", "(0, φM)", "loosest compaction with a contact network"),
    param!(phi_max, "phi-max", "φM", "(0, 1)", "random close packing"),
    param!(f0, "f0", "F0", "(0, ∞)", "scale of the contact stress F(φ)"),
    param!(mu_t0, "mu-t0", "μT0", "(0, ∞)", "scale of the Bagnold shear coefficient μT(φ)"),
    param!(mu, "mu", "μ", "[0, ∞)", "Coulomb friction (μ(φM) of the linear-friction closure)"),
    param!(dilatancy, "dilatancy", "μN/μT", "(0, ∞)", "Reynolds dilatancy ratio"),
];

/// Every parameter of the μ(I) rheology (Jop, Forterre & Pouliquen 2006), one row each, in
/// the order of the fields of [`MuIParams`]; a separate table because its rows read and
/// write [`MuIParams`], not [`Params`]. The `mui-` quantities read these and no others.
pub const MU_I_PARAMETERS: &[ParamSpec<MuIParams>] = &[
    param!(mu_s, "mu-s", "μs", "[0, μ2)", "μ(I) friction as I → 0 (tan θ1)"),
    param!(mu_2, "mu-2", "μ2", "(0, ∞)", "μ(I) friction as I → ∞ (tan θ2)"),
    param!(i0, "i0", "I0", "(0, ∞)", "inertial number at which μ(I) = (μs + μ2)/2"),
    param!(phi, "phi", "φ", "(0, 1]", "bulk solid fraction of the incompressible μ(I) medium"),
];

/// The parameters NGF adds to μ(I)'s ([`MU_I_PARAMETERS`], which it reads too), one row
/// each: the nonlocal amplitude A. (The form, steady or dynamic, is a choice, not a number:
/// `--ngf-form`.)
pub const NGF_PARAMETERS: &[ParamSpec<NgfParams>] = &[param!(
    ngf_a,
    "ngf-a",
    "A",
    "(0, ∞)",
    "NGF nonlocal amplitude in ξ = A √((μ2 − μ)/((μ2 − μs)|μ − μs|))"
)];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_in_the_order_of_all() {
        for (k, input) in Input::ALL.into_iter().enumerate() {
            assert_eq!(INPUTS[k].input, input);
            assert_eq!(INPUTS[k].flag, INPUTS[k].name.replace('_', "-"));
        }
    }

    #[test]
    fn inputs_serde_names_are_the_table_names() {
        let mut all = Inputs::default();
        for (k, input) in Input::ALL.into_iter().enumerate() {
            all.set(input, k as f64);
        }
        let json = serde_json::to_value(all).unwrap();
        let keys: Vec<&str> = json.as_object().unwrap().keys().map(String::as_str).collect();
        let names: Vec<&str> = INPUTS.iter().map(|s| s.name).collect();
        assert_eq!(keys, names);
        for (k, input) in Input::ALL.into_iter().enumerate() {
            assert_eq!(json[input.name()], k as f64);
        }
    }

    /// Each row of `table` names a serde field of `T`, in order, and reads and writes it.
    fn check_parameter_rows<T: Default + Serialize>(table: &[ParamSpec<T>]) {
        let serialized = serde_json::to_value(T::default()).unwrap();
        let keys: Vec<&str> = serialized.as_object().unwrap().keys().map(String::as_str).collect();
        let names: Vec<&str> = table.iter().map(|s| s.name).collect();
        assert_eq!(keys, names);
        for spec in table {
            let mut p = T::default();
            (spec.set)(&mut p, 123.0);
            assert_eq!((spec.get)(&p), 123.0);
            assert_eq!(serde_json::to_value(&p).unwrap()[spec.name], 123.0, "{}", spec.name);
            assert_eq!(spec.flag, spec.name.replace('_', "-"));
        }
    }

    #[test]
    fn parameter_rows_read_and_write_their_own_field() {
        check_parameter_rows(PARAMETERS);
        check_parameter_rows(MU_I_PARAMETERS);
        for spec in NGF_PARAMETERS {
            let mut p = NgfParams::default();
            (spec.set)(&mut p, 123.0);
            assert_eq!((spec.get)(&p), 123.0);
            assert_eq!(serde_json::to_value(p).unwrap()[spec.name], 123.0, "{}", spec.name);
        }
    }
}
