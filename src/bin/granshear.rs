//! `granshear`: the command line over the library. Angles are taken and printed in degrees.
//!
//! Every library error becomes one line on stderr and exit code 2, with nothing on stdout.

use clap::{Args, Parser, Subcommand};
use granshear::eval::{evaluate_with, Inputs, Method, Options, Quantity};
use granshear::report::profile::{flow_profile, Flow, ProfileFormat};
use granshear::report::verify;
use granshear::{Error, Params};
use serde_json::json;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "granshear",
    version,
    about = "Dense granular shear flows: the Josserand–Lagrée–Lhuillier model"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate one quantity (`granshear quantities` lists them).
    Eval(Box<EvalArgs>),
    /// Print a profile z, φ, u = φM − φ, V, τxz, τzz of one flow.
    Profile(Box<ProfileArgs>),
    /// Compute one scene (TOML) and write its SVG and CSV into --out.
    Scene {
        /// The scene file.
        file: std::path::PathBuf,
        /// The output folder.
        #[arg(long, default_value = ".")]
        out: std::path::PathBuf,
    },
    /// Run every scene of reports/scenes and write the figures and reports/REPORT.md.
    Reproduce {
        /// The scenes folder.
        #[arg(long, default_value = "reports/scenes")]
        scenes: std::path::PathBuf,
        /// The output folder.
        #[arg(long, default_value = "reports")]
        out: std::path::PathBuf,
    },
    /// List every quantity with the inputs it needs.
    Quantities {
        /// Print the README's Markdown table instead.
        #[arg(long)]
        markdown: bool,
    },
    /// Check every equation and printed number of the paper; exit 1 if one expected to hold does not.
    Verify,
    /// Fit free parameters of a quantity or a profile to CSV data (Levenberg–Marquardt).
    Fit(Box<FitCmd>),
}

/// The model parameters, defaults from MODEL.md (3D set).
#[derive(Args)]
struct ParamArgs {
    /// φm, loosest compaction with a contact network.
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    phi_m: f64,
    /// φM, random close packing.
    #[arg(long, default_value_t = 0.65, allow_negative_numbers = true)]
    phi_max: f64,
    /// F0, scale of the contact stress.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    f0: f64,
    /// μT0, scale of the Bagnold shear coefficient.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    mu_t0: f64,
    /// μ, Coulomb friction.
    #[arg(long, default_value_t = 0.36, allow_negative_numbers = true)]
    mu: f64,
    /// μN/μT, dilatancy ratio.
    #[arg(long, default_value_t = 4.7, allow_negative_numbers = true)]
    dilatancy: f64,
    /// μ(φm): use the linear-friction closure from μ(φm) to μ(φM) = --mu (general path).
    #[arg(long, allow_negative_numbers = true)]
    mu_loose: Option<f64>,
    /// analytic (closed forms where they exist) or numeric (the general path).
    #[arg(long, value_enum, default_value_t = MethodArg::Analytic)]
    method: MethodArg,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum MethodArg {
    Analytic,
    Numeric,
}

impl ParamArgs {
    fn options(&self) -> Options {
        let method = match self.method {
            MethodArg::Analytic => Method::Analytic,
            MethodArg::Numeric => Method::Numeric,
        };
        Options { method, mu_loose: self.mu_loose }
    }
}

impl ParamArgs {
    fn params(&self) -> Result<Params, Error> {
        Params::new(self.phi_m, self.phi_max, self.f0, self.mu_t0, self.mu, self.dilatancy)
    }
}

/// The flow inputs; each quantity reads those it needs.
#[derive(Args)]
struct InputArgs {
    /// θ, inclination in degrees.
    #[arg(long, allow_negative_numbers = true)]
    theta: Option<f64>,
    /// z, coordinate across the flow (grain diameters).
    #[arg(long, allow_negative_numbers = true)]
    z: Option<f64>,
    /// h, layer thickness or gap (grain diameters).
    #[arg(long, allow_negative_numbers = true)]
    h: Option<f64>,
    /// Vs, slip velocity on the plate (√(gD)).
    #[arg(long, allow_negative_numbers = true)]
    vs: Option<f64>,
    /// φ0, compaction at rest.
    #[arg(long, allow_negative_numbers = true)]
    phi0: Option<f64>,
    /// S, shear stress (ρgD).
    #[arg(long, allow_negative_numbers = true)]
    s: Option<f64>,
    /// P, pressure load (ρgD).
    #[arg(long, allow_negative_numbers = true)]
    p: Option<f64>,
    /// φw, wall compaction.
    #[arg(long, allow_negative_numbers = true)]
    phi_w: Option<f64>,
    /// Q, imposed flux (D√(gD)).
    #[arg(long, allow_negative_numbers = true)]
    q: Option<f64>,
    /// φ(0), top compaction of a moving profile.
    #[arg(long, allow_negative_numbers = true)]
    phi_top: Option<f64>,
}

impl InputArgs {
    /// The library's inputs: θ converted to radians.
    fn inputs(&self) -> Inputs {
        Inputs {
            theta: self.theta.map(f64::to_radians),
            z: self.z,
            h: self.h,
            vs: self.vs,
            phi0: self.phi0,
            s: self.s,
            p: self.p,
            phi_w: self.phi_w,
            q: self.q,
            phi_top: self.phi_top,
        }
    }
}

#[derive(Args)]
struct EvalArgs {
    /// The quantity's name, e.g. heap-thickness.
    quantity: String,
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    inputs: InputArgs,
    /// Print one JSON object instead of the bare value.
    #[arg(long)]
    json: bool,
    /// Evaluate N times in-process and add `seconds_per_call` (median over batches) to the
    /// JSON; a rough timing for scripts, not a benchmark (those are `cargo bench`).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    repeat: Option<u32>,
}

/// The number of timed batches of `--repeat N` (fewer when N is smaller).
const BATCHES: u32 = 11;

/// Seconds per call of `f`, the median over up to [`BATCHES`] batches of `repeat` calls
/// in all (each batch timed as a whole, so the clock's resolution does not dominate).
fn seconds_per_call(repeat: u32, mut f: impl FnMut() -> Result<(), Error>) -> Result<f64, Error> {
    let batches = BATCHES.min(repeat);
    let per_batch = repeat / batches;
    let mut times = Vec::with_capacity(batches as usize);
    for _ in 0..batches {
        let start = std::time::Instant::now();
        for _ in 0..per_batch {
            f()?;
        }
        times.push(start.elapsed().as_secs_f64() / f64::from(per_batch));
    }
    times.sort_by(f64::total_cmp);
    Ok(times[times.len() / 2])
}

#[derive(Args)]
struct ProfileArgs {
    /// The flow.
    #[arg(value_enum)]
    flow: Flow,
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    inputs: InputArgs,
    /// Number of grid points.
    #[arg(long, default_value_t = 101)]
    points: usize,
    /// Depth of the heap profile in units of L(θ) (heap only; the heap has no bottom).
    #[arg(long, default_value_t = 5.0)]
    depth: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = ProfileFormat::Csv)]
    format: ProfileFormat,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Eval(args) => run_eval(&args),
        Command::Profile(args) => run_profile(&args),
        Command::Scene { file, out } => run_scene(&file, &out),
        Command::Reproduce { scenes, out } => {
            granshear::report::reproduce::reproduce(&scenes, &out).map(|w| listing(&w.files))
        }
        Command::Quantities { markdown } => Ok(list_quantities(markdown)),
        Command::Verify => return run_verify(),
        Command::Fit(args) => args.to_library().and_then(|a| granshear::fit::cli::run(&a)),
    };
    match result {
        Ok(text) => {
            println!("{text}");
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("granshear: {error}");
            ExitCode::from(2)
        }
    }
}

/// Prints the verification table; exit 1 if a check expected to hold fails, 2 on error.
fn run_verify() -> ExitCode {
    match verify::run() {
        Ok(checks) => {
            print!("{}", verify::render_table(&checks));
            let failed = verify::failures(&checks);
            for check in &failed {
                eprintln!("granshear: verify: {} failed: {}", check.label, check.status.text());
            }
            if failed.is_empty() {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            }
        }
        Err(error) => {
            eprintln!("granshear: {error}");
            ExitCode::from(2)
        }
    }
}

fn run_eval(args: &EvalArgs) -> Result<String, Error> {
    let quantity = Quantity::from_name(&args.quantity)?;
    let params = args.params.params()?;
    let (inputs, options) = (args.inputs.inputs(), args.params.options());
    let evaluation = evaluate_with(quantity, &params, &inputs, &options)?;
    let timing = match args.repeat {
        Some(n) => Some(seconds_per_call(n, || {
            std::hint::black_box(evaluate_with(quantity, &params, std::hint::black_box(&inputs), &options)?);
            Ok(())
        })?),
        None => None,
    };
    let to_cli_units = |v: f64| if quantity.is_angle() { v.to_degrees() } else { v };
    let value = evaluation.value.map(to_cli_units);
    if !args.json {
        for warning in &evaluation.warnings {
            eprintln!("granshear: warning: {warning}");
        }
        return Ok(value.map_or_else(|| "none".to_string(), |v| v.to_string()));
    }
    // The inputs echo what was given, in CLI units (θ in degrees).
    let mut inputs =
        serde_json::to_value(granshear::eval::Inputs { theta: args.inputs.theta, ..args.inputs.inputs() })
            .map_err(|e| Error::NoSolution(e.to_string()))?;
    if let Some(map) = inputs.as_object_mut() {
        map.retain(|name, _| quantity.inputs().iter().any(|i| i.name() == name));
    }
    let mut object = json!({
        "quantity": quantity.name(),
        "value": value,
        "unit": if quantity.is_angle() { "degree" } else { "dimensionless" },
        "inputs": inputs,
        "params": params,
        "closure": match args.params.mu_loose {
            None => json!("paper"),
            Some(mu_loose) => json!({"linear_friction": {"mu_loose": mu_loose, "mu_dense": params.mu}}),
        },
        "method": evaluation.method,
        "error_estimate": evaluation.error_estimate.map(to_cli_units),
        "warnings": evaluation.warnings,
    });
    if let (Some(map), Some(seconds)) = (object.as_object_mut(), timing) {
        map.insert("repeat".to_string(), json!(args.repeat));
        map.insert("seconds_per_call".to_string(), json!(seconds));
    }
    Ok(object.to_string())
}

fn run_profile(args: &ProfileArgs) -> Result<String, Error> {
    let params = args.params.params()?;
    let options = args.params.options();
    let profile = flow_profile(args.flow, &params, &options, &args.inputs.inputs(), args.points, args.depth)?;
    for warning in &profile.warnings {
        eprintln!("granshear: warning: {warning}");
    }
    Ok(args.format.render(&profile).trim_end().to_string())
}

fn run_scene(file: &std::path::Path, out: &std::path::Path) -> Result<String, Error> {
    let scene = granshear::report::reproduce::load_scene(file)?;
    let (_, written) = granshear::report::reproduce::write_scenes(std::slice::from_ref(&scene), out)?;
    Ok(listing(&written.files))
}

fn listing(files: &[std::path::PathBuf]) -> String {
    files.iter().map(|f| format!("wrote {}", f.display())).collect::<Vec<_>>().join("\n")
}

fn list_quantities(markdown: bool) -> String {
    let rows = Quantity::ALL.iter().map(|q| {
        let inputs =
            q.inputs().iter().map(|i| format!("--{}", i.name().replace('_', "-"))).collect::<Vec<_>>();
        if markdown {
            format!("| `{}` | {} | {} |", q.name(), inputs.join(" "), q.summary())
        } else {
            format!("{:<28} {:<24} {}", q.name(), inputs.join(" "), q.summary())
        }
    });
    let header = if markdown { "| quantity | inputs | what it is |\n|---|---|---|\n" } else { "" };
    format!("{header}{}", rows.collect::<Vec<_>>().join("\n"))
}

/// `granshear fit QUANTITY --data FILE.csv --free NAME[,NAME…]` (or `--profile FLOW`).
#[derive(Args)]
struct FitCmd {
    /// The quantity's name (`granshear quantities`); omit with --profile.
    quantity: Option<String>,
    /// Fit a profile column of this flow instead (heap, plate, plane, gravity, chute).
    #[arg(long)]
    profile: Option<String>,
    /// The profile column: velocity, phi, gap, tau_xz, tau_zz.
    #[arg(long, default_value = "velocity")]
    column: String,
    /// CSV with columns named after the swept input(s) (θ in degrees), `value` and optionally `sigma`.
    #[arg(long)]
    data: std::path::PathBuf,
    /// The free parameters and inputs, comma separated (phi_m, phi_max, f0, mu_t0, mu, dilatancy, …).
    #[arg(long, value_delimiter = ',', required = true)]
    free: Vec<String>,
    /// A start value, NAME=VALUE (repeatable; θ in degrees).
    #[arg(long, value_parser = parse_start, allow_negative_numbers = true)]
    start: Vec<(String, f64)>,
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    inputs: InputArgs,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
    /// Draw data, fit and residuals into this SVG (written only if the fit succeeds).
    #[arg(long)]
    plot: Option<std::path::PathBuf>,
}

fn parse_start(text: &str) -> Result<(String, f64), String> {
    let (name, value) = text.split_once('=').ok_or_else(|| format!("`{text}` is not NAME=VALUE"))?;
    let value: f64 = value.trim().parse().map_err(|_| format!("`{value}` is not a number"))?;
    Ok((name.trim().to_string(), value))
}

impl FitCmd {
    fn to_library(&self) -> Result<granshear::fit::cli::FitArgs, Error> {
        let options = self.params.options();
        Ok(granshear::fit::cli::FitArgs {
            quantity: self.quantity.clone(),
            profile: self.profile.clone(),
            column: self.column.clone(),
            data: self.data.clone(),
            free: self.free.clone(),
            start: self.start.clone(),
            params: self.params.params()?,
            // θ stays in degrees: the library's fit CLI converts it with the data.
            inputs: Inputs { theta: self.inputs.theta, ..self.inputs.inputs() },
            model: granshear::fit::quantity::ModelChoice {
                numeric: options.method == Method::Numeric,
                mu_loose: options.mu_loose,
            },
            json: self.json,
            plot: self.plot.clone(),
        })
    }
}
