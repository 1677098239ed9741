//! The CLI flags built from the library's tables: one flag per row of
//! [`granshear::model::inputs::INPUTS`] and [`PARAMETERS`], so that nothing is listed
//! twice. Each subcommand offers only the inputs it can read (`profile` has no `--z`).

use clap::{Arg, ArgMatches, Command, FromArgMatches};
use granshear::eval::{Input, Inputs, Unit};
use granshear::model::inputs::{ParamSpec, PARAMETERS};
use granshear::report::profile::Flow;
use granshear::{Error, Params};
use std::marker::PhantomData;

/// Which inputs a subcommand offers as flags.
pub trait Reads {
    /// The inputs, in the table's order.
    fn inputs() -> Vec<Input>;
}

/// `eval`: every input (each quantity then refuses those it does not read).
pub struct EvalReads;

impl Reads for EvalReads {
    fn inputs() -> Vec<Input> {
        Input::ALL.to_vec()
    }
}

/// `profile`: the inputs some flow's profile reads.
pub struct ProfileReads;

impl Reads for ProfileReads {
    fn inputs() -> Vec<Input> {
        Input::ALL.into_iter().filter(|i| Flow::ALL.iter().any(|f| f.inputs().contains(i))).collect()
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
    /// The library's inputs: θ converted to radians.
    pub fn library(&self) -> Inputs {
        let mut inputs = self.given;
        for (input, value) in self.given.given() {
            if input.spec().unit == Unit::Angle {
                inputs.set(input, value.to_radians());
            }
        }
        inputs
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
            let help = format!("{}, {} ({unit}valid {})", s.symbol, s.description, s.range);
            cmd = cmd.arg(number_flag(s.name, s.flag, s.symbol, help));
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

/// The model parameters given; the others keep [`Params::default`].
pub struct ParamFlags {
    given: Vec<(&'static ParamSpec, f64)>,
}

impl ParamFlags {
    /// The defaults with the given overrides, validated.
    pub fn params(&self) -> Result<Params, Error> {
        let mut params = Params::default();
        for (spec, value) in &self.given {
            (spec.set)(&mut params, *value);
        }
        params.validate()?;
        Ok(params)
    }
}

impl FromArgMatches for ParamFlags {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let given =
            PARAMETERS.iter().filter_map(|s| matches.get_one::<f64>(s.name).map(|&v| (s, v))).collect();
        Ok(ParamFlags { given })
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(matches)?;
        Ok(())
    }
}

impl clap::Args for ParamFlags {
    fn augment_args(mut cmd: Command) -> Command {
        for s in PARAMETERS {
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
