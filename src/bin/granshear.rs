//! `granshear`: the command line over the library. Angles are taken and printed in degrees.
//!
//! Every failure is one line on stderr (at most 200 characters) with nothing on stdout:
//! exit code 2 for invalid or unused inputs, non-finite results and library errors; 1 when
//! `verify` finds a check that fails; 74 when stdout cannot be written (e.g. `> /dev/full`);
//! 141, quietly, when the reader closes the pipe (`| head`). The input and parameter flags
//! are built from the library's tables (`granshear::model::inputs`).

// The binary's own modules sit in `src/bin/granshear/` (a crate root resolves modules
// beside itself, hence the paths).
#[path = "granshear/flags.rs"]
mod flags;
#[path = "granshear/output.rs"]
mod output;

use clap::builder::PossibleValuesParser;
use clap::{Args, Parser, Subcommand};
use flags::{EvalReads, InputFlags, ParamFlags, ProfileReads};
use granshear::eval::{evaluate_with, Input, Method, Options, Quantity, Rheology};
use granshear::format::shortest;
use granshear::model::inputs::{MU_I_PARAMETERS, PARAMETERS};
use granshear::model::mu_i::MuIParams;
use granshear::report::profile::{flow_profile, Flow};
use granshear::report::verify;
use granshear::{Error, Params};
use output::Failure;
use serde_json::{json, Value};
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
    /// List every quantity with the inputs it needs and its unit.
    Quantities {
        /// Print the README's Markdown table instead.
        #[arg(long)]
        markdown: bool,
    },
    /// Check every equation and printed number of the paper under the given parameters; exit 1
    /// if one expected to hold does not.
    Verify(Box<VerifyArgs>),
    /// Fit free parameters of a quantity or a profile to CSV data (Levenberg–Marquardt).
    Fit(Box<FitCmd>),
    /// Serve the explorer page and its JSON API on this machine until Ctrl-C.
    #[cfg(feature = "serve")]
    Serve {
        /// The port (0 picks a free one).
        #[arg(long, default_value_t = 8737)]
        port: u16,
        /// The address to bind; the default serves this machine only.
        #[arg(long, default_value = "127.0.0.1")]
        host: String,
    },
}

/// The closure: `--closure` and its parameter `--mu-loose`.
#[derive(Args)]
struct ClosureFlags {
    /// The closure: paper (eq. eq:FmuT) or linear-friction (μ from --mu-loose at φm to --mu at φM).
    #[arg(long, value_enum)]
    closure: Option<ClosureArg>,
    /// μ(φm) of the linear-friction closure; given alone, it selects that closure.
    #[arg(long, allow_hyphen_values = true)]
    mu_loose: Option<f64>,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum ClosureArg {
    Paper,
    LinearFriction,
}

impl ClosureFlags {
    /// The closure chosen, as the library's options take it today: `None` for the paper's
    /// closure, `Some(μ(φm))` for the linear-friction one. The one place that reads the two
    /// flags (when `ClosureSpec` lands: Paper → `ClosureSpec::Paper`, `Some(x)` →
    /// `ClosureSpec::LinearFriction { mu_loose: x }`).
    fn chosen(&self) -> Result<Option<f64>, Failure> {
        match (self.closure, self.mu_loose) {
            (None | Some(ClosureArg::LinearFriction), Some(mu_loose)) => Ok(Some(mu_loose)),
            (None | Some(ClosureArg::Paper), None) => Ok(None),
            (Some(ClosureArg::Paper), Some(_)) => Err(Failure::Usage(
                "--mu-loose is a parameter of --closure linear-friction, not of the paper's closure"
                    .to_string(),
            )),
            (Some(ClosureArg::LinearFriction), None) => {
                Err(Failure::Usage("--closure linear-friction needs --mu-loose, its μ(φm)".to_string()))
            }
        }
    }
}

/// The closure as every JSON output records it.
fn closure_json(mu_loose: Option<f64>, params: &Params) -> Value {
    match mu_loose {
        None => json!({"kind": "paper"}),
        Some(mu_loose) => json!({"kind": "linear-friction", "mu_loose": mu_loose, "mu_dense": params.mu}),
    }
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum MethodArg {
    Analytic,
    Numeric,
}

/// The flags that choose how a quantity is computed, shared by `eval` and `fit`: the
/// closure, the method and the quantity's inputs.
#[derive(Args)]
struct ModelFlags {
    #[command(flatten)]
    closure: ClosureFlags,
    /// analytic (closed forms where they exist) or numeric (the general path).
    #[arg(long, value_enum, default_value_t = MethodArg::Analytic)]
    method: MethodArg,
    #[command(flatten)]
    inputs: InputFlags<EvalReads>,
}

#[derive(Args)]
struct EvalArgs {
    /// The quantity's name, e.g. heap-thickness.
    quantity: String,
    #[command(flatten)]
    params: ParamFlags,
    #[command(flatten)]
    mu_i: ParamFlags<MuIParams>,
    #[command(flatten)]
    model: ModelFlags,
    /// Print one JSON object instead of the bare value.
    #[arg(long)]
    json: bool,
    /// Evaluate N times in-process and add `seconds_per_call` (median over batches) to the
    /// JSON (needs --json); a rough timing for scripts, not a benchmark (`cargo bench`).
    #[arg(long, requires = "json", value_parser = clap::value_parser!(u32).range(1..))]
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

#[derive(Clone, Copy, clap::ValueEnum)]
enum FormatArg {
    /// Comma-separated, one header row.
    Csv,
    /// `{"columns": {name: [values…]}, "meta": {…}}`.
    Json,
}

#[derive(Args)]
struct ProfileArgs {
    /// The flow.
    #[arg(value_parser = PossibleValuesParser::new(Flow::all().map(Flow::name)))]
    flow: String,
    #[command(flatten)]
    params: ParamFlags,
    #[command(flatten)]
    mu_i: ParamFlags<MuIParams>,
    #[command(flatten)]
    closure: ClosureFlags,
    #[command(flatten)]
    inputs: InputFlags<ProfileReads>,
    /// Number of grid points.
    #[arg(long, default_value_t = 101)]
    points: usize,
    /// Depth of the heap profile in units of L(θ) (heap only; the heap has no bottom) [default: 5].
    #[arg(long, allow_hyphen_values = true)]
    depth: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = FormatArg::Csv)]
    format: FormatArg,
}

/// The heap profile's default depth, in units of L(θ).
const DEFAULT_HEAP_DEPTH: f64 = 5.0;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Eval(args) => run_eval(&args),
        Command::Profile(args) => run_profile(&args),
        Command::Scene { file, out } => run_scene(&file, &out),
        Command::Reproduce { scenes, out } => granshear::report::reproduce::reproduce(&scenes, &out)
            .map(|w| listing(&w.files))
            .map_err(Failure::from),
        Command::Quantities { markdown } => Ok(list_quantities(markdown)),
        Command::Verify(params) => return run_verify(&params),
        Command::Fit(args) => args.to_library().and_then(|a| Ok(granshear::fit::cli::run(&a)?)),
        #[cfg(feature = "serve")]
        Command::Serve { port, host } => return run_serve(&host, port),
    };
    match result {
        Ok(text) => emit(&text, ExitCode::SUCCESS),
        Err(failure) => fail(&failure),
    }
}

/// `serve`: prints the URL once bound, serves until Ctrl-C; a failure to bind is one line
/// and exit 2.
#[cfg(feature = "serve")]
fn run_serve(host: &str, port: u16) -> ExitCode {
    let ready = |address: std::net::SocketAddr| {
        if !address.ip().is_loopback() {
            output::note(&format!("warning: serving on {address}, reachable from other machines"));
        }
        // Printed and flushed at once, so that a script can read the URL from the pipe.
        let _ = output::print(&format!("granshear serve: http://{address}/ (Ctrl-C stops)"));
    };
    match granshear::serve::run(host, port, ready) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => fail(&Failure::Usage(format!("cannot serve on {host}:{port}: {e}"))),
    }
}

/// One line on stderr and exit 2.
fn fail(failure: &Failure) -> ExitCode {
    output::note(&output::one_line(&failure.to_string(), output::MAX_ERROR_CHARS - "granshear: ".len()));
    ExitCode::from(2)
}

/// Prints `text` and exits with `code`; a closed pipe exits quietly, a failed write with
/// one line.
fn emit(text: &str, code: ExitCode) -> ExitCode {
    match output::print(text) {
        Ok(()) => code,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::from(output::EXIT_CLOSED_PIPE),
        Err(e) => {
            output::note(&output::one_line(&format!("cannot write the output: {e}"), 180));
            ExitCode::from(output::EXIT_WRITE_FAILED)
        }
    }
}

/// `verify`: the parameters only. The report checks the paper's closure, so `--closure`
/// and `--mu-loose` are not offered (clap refuses them, exit 2).
#[derive(Args)]
struct VerifyArgs {
    #[command(flatten)]
    params: ParamFlags,
}

/// Prints the verification table; exit 1 if a check expected to hold fails, 2 on error.
fn run_verify(args: &VerifyArgs) -> ExitCode {
    match args.params.params().and_then(|p| verify::run_with(&p)) {
        Ok(checks) => {
            let failed = verify::failures(&checks);
            for check in &failed {
                output::note(&format!("verify: {} failed: {}", check.label, check.status.text()));
            }
            let code = if failed.is_empty() { ExitCode::SUCCESS } else { ExitCode::from(1) };
            emit(&verify::render_table(&checks), code)
        }
        Err(error) => fail(&Failure::Model(error)),
    }
}

/// `value` if finite, else a [`Failure::NotFinite`] naming `what`.
fn finite(what: impl FnOnce() -> String, value: f64) -> Result<f64, Failure> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Failure::NotFinite { what: what(), value })
    }
}

/// A parameter of another model than the quantity's (or profile's) is refused like an
/// unused input: the paper's parameters for a μ(I) or data quantity, μ(I)'s for any other.
fn refuse_other_parameters(
    consumer: &str,
    rheology: Rheology,
    params: &ParamFlags,
    mu_i: &ParamFlags<MuIParams>,
) -> Result<(), Failure> {
    let (paper, mu_i) = (params.given_names(), mu_i.given_names());
    let names = |table: Vec<&str>| format!("the parameters {}", table.join(", "));
    let (unused, reads) = match rheology {
        Rheology::MuI => (paper, names(MU_I_PARAMETERS.iter().map(|s| s.name).collect())),
        Rheology::Paper => (mu_i, names(PARAMETERS.iter().map(|s| s.name).collect())),
        _ => ([paper, mu_i].concat(), "no parameter (a fit to glass-bead data)".to_string()),
    };
    if unused.is_empty() {
        return Ok(());
    }
    Err(Error::UnusedInput { consumer: consumer.to_string(), unused, reads }.into())
}

fn run_eval(args: &EvalArgs) -> Result<String, Failure> {
    let quantity = Quantity::from_name(&args.quantity)?;
    refuse_other_parameters(quantity.name(), quantity.rheology(), &args.params, &args.mu_i)?;
    let params = args.params.params()?;
    let mu_i = args.mu_i.params()?;
    let mu_loose = args.model.closure.chosen()?;
    let method = match args.model.method {
        MethodArg::Analytic => Method::Analytic,
        MethodArg::Numeric => Method::Numeric,
    };
    let options = Options { method, mu_loose, mu_i, ..Options::default() };
    let inputs = args.model.inputs.library();
    let evaluation = evaluate_with(quantity, &params, &inputs, &options)?;
    let to_cli_units = |v: f64| if quantity.is_angle() { v.to_degrees() } else { v };
    let value = evaluation.value.map(to_cli_units);
    if let Some(v) = value {
        finite(|| quantity.name().to_string(), v)?;
    }
    let estimate = evaluation.error_estimate.map(to_cli_units);
    if let Some(e) = estimate {
        finite(|| format!("the error estimate of {}", quantity.name()), e)?;
    }
    let timing = match args.repeat {
        Some(n) => Some(seconds_per_call(n, || {
            std::hint::black_box(evaluate_with(quantity, &params, std::hint::black_box(&inputs), &options)?);
            Ok(())
        })?),
        None => None,
    };
    if !args.json {
        for warning in &evaluation.warnings {
            output::note(&format!("warning: {warning}"));
        }
        return Ok(value.map_or_else(|| "none".to_string(), shortest));
    }
    let mut object = json!({
        "quantity": quantity.name(),
        "value": value,
        "unit": quantity.unit().cli(),
        "inputs": args.model.inputs.given,
        "params": match quantity.rheology() {
            Rheology::Paper => json!(params),
            Rheology::MuI => json!(mu_i),
            _ => json!({}),
        },
        "closure": match quantity.rheology() {
            Rheology::Paper => closure_json(mu_loose, &params),
            _ => Value::Null,
        },
        "method": evaluation.method,
        "error_estimate": estimate,
        "warnings": evaluation.warnings,
    });
    if let (Some(map), Some(seconds)) = (object.as_object_mut(), timing) {
        map.insert("repeat".to_string(), json!(args.repeat));
        map.insert("seconds_per_call".to_string(), json!(seconds));
    }
    Ok(object.to_string())
}

fn run_profile(args: &ProfileArgs) -> Result<String, Failure> {
    let flow = Flow::from_name(&args.flow)?;
    refuse_other_parameters(&format!("profile {}", flow.name()), flow.rheology(), &args.params, &args.mu_i)?;
    let params = args.params.params()?;
    let mu_i = args.mu_i.params()?;
    let mu_loose = args.closure.chosen()?;
    let options = Options { mu_loose, mu_i, ..Options::default() };
    let depth = match (flow.has_depth(), args.depth) {
        (true, depth) => depth.unwrap_or(DEFAULT_HEAP_DEPTH),
        (false, None) => 0.0,
        (false, Some(_)) => {
            let reads: Vec<&str> = flow.inputs().iter().map(|i| i.name()).collect();
            return Err(Failure::Model(Error::UnusedInput {
                consumer: format!("profile {}", flow.name()),
                unused: vec!["depth"],
                reads: reads.join(", "),
            }));
        }
    };
    let profile = flow_profile(flow, &params, &options, &args.inputs.library(), args.points, depth)?;
    let columns = profile.columns();
    for (name, values) in &columns {
        for (k, &v) in values.iter().enumerate() {
            finite(|| format!("profile {}: {name} at z = {}", flow.name(), shortest(profile.z[k])), v)?;
        }
    }
    finite(|| format!("profile {}: velocity_error", flow.name()), profile.velocity_error)?;
    for warning in &profile.warnings {
        output::note(&format!("warning: {warning}"));
    }
    Ok(match args.format {
        FormatArg::Csv => {
            let header: Vec<&str> = columns.iter().map(|(name, _)| *name).collect();
            let rows = (0..profile.z.len())
                .map(|k| columns.iter().map(|(_, values)| shortest(values[k])).collect::<Vec<_>>().join(","));
            std::iter::once(header.join(",")).chain(rows).collect::<Vec<_>>().join("\n")
        }
        FormatArg::Json => {
            let columns: serde_json::Map<String, Value> =
                columns.iter().map(|(name, values)| (name.to_string(), json!(values))).collect();
            let mut meta = json!({
                "flow": flow.name(),
                "method": flow.method(),
                "velocity_error": profile.velocity_error,
                "evaluations": profile.evaluations,
                "warnings": profile.warnings,
                "params": match flow.rheology() {
                    Rheology::MuI => json!(mu_i),
                    _ => json!(params),
                },
                "inputs": args.inputs.given,
                "closure": match flow.rheology() {
                    Rheology::MuI => Value::Null,
                    _ => closure_json(mu_loose, &params),
                },
                "points": args.points,
            });
            if let (Some(map), true) = (meta.as_object_mut(), flow.has_depth()) {
                map.insert("depth".to_string(), json!(depth));
            }
            json!({"columns": columns, "meta": meta}).to_string()
        }
    })
}

fn run_scene(file: &std::path::Path, out: &std::path::Path) -> Result<String, Failure> {
    let scene = granshear::report::reproduce::load_scene(file)?;
    let (_, written) = granshear::report::reproduce::write_scenes(std::slice::from_ref(&scene), out)?;
    Ok(listing(&written.files))
}

fn listing(files: &[std::path::PathBuf]) -> String {
    files.iter().map(|f| format!("wrote {}", f.display())).collect::<Vec<_>>().join("\n")
}

fn list_quantities(markdown: bool) -> String {
    let flag = |i: &Input| format!("--{}", i.spec().flag);
    let rows = Quantity::ALL.iter().map(|q| {
        let inputs = q.inputs().iter().map(flag).collect::<Vec<_>>().join(" ");
        let unit = q.unit().cli();
        if markdown {
            format!("| `{}` | {inputs} | {unit} | {} |", q.name(), q.summary())
        } else {
            format!("{:<28} {:<24} {:<7} {}", q.name(), inputs, unit, q.summary())
        }
    });
    let header = if markdown { "| quantity | inputs | unit | what it is |\n|---|---|---|---|\n" } else { "" };
    format!("{header}{}", rows.collect::<Vec<_>>().join("\n"))
}

/// `granshear fit QUANTITY --data FILE.csv --free NAME[,NAME…]` (or `--profile FLOW`).
#[derive(Args)]
struct FitCmd {
    /// The quantity's name (`granshear quantities`); omit with --profile.
    quantity: Option<String>,
    /// Fit a profile column of this flow instead (a flow of `granshear profile`).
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
    params: ParamFlags,
    #[command(flatten)]
    model: ModelFlags,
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
    fn to_library(&self) -> Result<granshear::fit::cli::FitArgs, Failure> {
        Ok(granshear::fit::cli::FitArgs {
            quantity: self.quantity.clone(),
            profile: self.profile.clone(),
            column: self.column.clone(),
            data: self.data.clone(),
            free: self.free.clone(),
            start: self.start.clone(),
            params: self.params.params()?,
            // θ stays in degrees: the library's fit CLI converts it with the data.
            inputs: self.model.inputs.given,
            model: granshear::fit::quantity::ModelChoice {
                numeric: matches!(self.model.method, MethodArg::Numeric),
                mu_loose: self.model.closure.chosen()?,
            },
            json: self.json,
            plot: self.plot.clone(),
        })
    }
}
