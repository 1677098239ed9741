//! The CLI flags built from the library's tables: one flag per row of
//! [`granshear::model::inputs::INPUTS`], [`PARAMETERS`] and [`MU_I_PARAMETERS`], so that
//! nothing is listed twice. Each subcommand offers only the inputs it can read (`profile` has no `--z`).

use clap::{Arg, ArgMatches, Command, FromArgMatches};
use granshear::api::{Name, Settings, Value};
use granshear::eval::{Input, Inputs, Unit};
use granshear::flows::FlowSpec;
use granshear::model::inputs::{ParamSpec, MU_I_PARAMETERS, NGF_PARAMETERS, PARAMETERS};
use granshear::model::mu_i::MuIParams;
use granshear::model::ngf::NgfParams;
use granshear::report::profile::Flow;
use granshear::{Error, Params};
use std::marker::PhantomData;

/// Which inputs a subcommand offers as flags.
pub trait Reads {
    /// The inputs, in the table's order.
    fn inputs() -> Vec<Input>;
    /// The flows that read `input` here, in the registry's order (for the flag's help).
    fn readers(input: Input) -> Vec<&'static str>;
}

/// `eval`: every input (each quantity then refuses those it does not read).
pub struct EvalReads;

impl Reads for EvalReads {
    fn inputs() -> Vec<Input> {
        Input::ALL.to_vec()
    }

    fn readers(input: Input) -> Vec<&'static str> {
        let reads = |flow: &&&FlowSpec| flow.quantities.iter().any(|q| q.inputs().contains(&input));
        granshear::flows::ALL.iter().filter(reads).map(|f| f.name).collect()
    }
}

/// `profile`: the inputs some flow's profile reads.
pub struct ProfileReads;

impl Reads for ProfileReads {
    fn inputs() -> Vec<Input> {
        Input::ALL.into_iter().filter(|&i| !Self::readers(i).is_empty()).collect()
    }

    fn readers(input: Input) -> Vec<&'static str> {
        Flow::all().filter(|f| f.inputs().contains(&input)).map(Flow::name).collect()
    }
}

/// A number flag: `-inf`, `-1e3` are values, never flags.
fn number_flag(id: &'static str, flag: &'static str, value_name: &'static str, help: String) -> Arg {
    Arg::new(id)
        .long(flag)
        .value_name(value_name)
        .value_parser(clap::value_parser!(f64))
        .allow_hyphen_values(true)
        .help(help)
}

/// The flow inputs given, in CLI units (θ in degrees).
pub struct InputFlags<R> {
    /// As given on the command line: θ in degrees.
    pub given: Inputs,
    reads: PhantomData<R>,
}

impl<R> InputFlags<R> {
    /// The inputs given, into the request (θ in degrees, as given).
    pub fn fill(&self, settings: &mut Settings) -> Result<(), Error> {
        for (input, value) in self.given.given() {
            settings.set_name(Name::Input(input), Value::Number(value))?;
        }
        Ok(())
    }
}

impl<R: Reads> FromArgMatches for InputFlags<R> {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let mut given = Inputs::default();
        for input in R::inputs() {
            if let Some(&value) = matches.get_one::<f64>(input.name()) {
                given.set(input, value);
            }
        }
        Ok(InputFlags { given, reads: PhantomData })
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(matches)?;
        Ok(())
    }
}

impl<R: Reads> clap::Args for InputFlags<R> {
    fn augment_args(mut cmd: Command) -> Command {
        for input in R::inputs() {
            let s = input.spec();
            let unit = if s.unit == Unit::One { String::new() } else { format!("{}; ", s.unit.cli()) };
            let readers = R::readers(input).join(", ");
            let help =
                format!("{}, {}; read by {readers} ({unit}valid {})", s.symbol, s.description, s.range);
            cmd = cmd.arg(number_flag(s.name, s.flag, s.symbol, help));
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

/// A parameter set with its table of rows: [`Params`] (the paper's closure) or
/// [`MuIParams`] (μ(I)).
pub trait ParamTable: Default + Sized + 'static {
    /// The rows, one flag each.
    const TABLE: &'static [ParamSpec<Self>];
    /// Checks the assembled set.
    fn validate(&self) -> Result<(), Error>;
}

impl ParamTable for Params {
    const TABLE: &'static [ParamSpec<Self>] = PARAMETERS;
    fn validate(&self) -> Result<(), Error> {
        Params::validate(self)
    }
}

impl ParamTable for NgfParams {
    const TABLE: &'static [ParamSpec<Self>] = NGF_PARAMETERS;
    fn validate(&self) -> Result<(), Error> {
        NgfParams::validate(self)
    }
}

impl ParamTable for MuIParams {
    const TABLE: &'static [ParamSpec<Self>] = MU_I_PARAMETERS;
    fn validate(&self) -> Result<(), Error> {
        MuIParams::validate(self)
    }
}

/// The parameters given; the others keep `T::default()`.
pub struct ParamFlags<T: ParamTable = Params> {
    given: Vec<(&'static ParamSpec<T>, f64)>,
}

impl<T: ParamTable> ParamFlags<T> {
    /// The defaults with the given overrides, validated.
    pub fn params(&self) -> Result<T, Error> {
        let mut params = T::default();
        for (spec, value) in &self.given {
            (spec.set)(&mut params, *value);
        }
        params.validate()?;
        Ok(params)
    }

    /// The parameters given, into the request (which validates the assembled set).
    pub fn fill(&self, settings: &mut Settings) -> Result<(), Error> {
        for (spec, value) in &self.given {
            settings.set(spec.name, Value::Number(*value))?;
        }
        Ok(())
    }
}

impl<T: ParamTable> FromArgMatches for ParamFlags<T> {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let given = T::TABLE.iter().filter_map(|s| matches.get_one::<f64>(s.name).map(|&v| (s, v))).collect();
        Ok(ParamFlags { given })
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(matches)?;
        Ok(())
    }
}

impl<T: ParamTable> clap::Args for ParamFlags<T> {
    fn augment_args(mut cmd: Command) -> Command {
        for s in T::TABLE {
            let help =
                format!("{}, {}; valid {} [default: {}]", s.symbol, s.description, s.range, s.default());
            cmd = cmd.arg(number_flag(s.name, s.flag, s.symbol, help));
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}
