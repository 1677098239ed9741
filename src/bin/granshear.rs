//! `granshear`: the command line over the library. Angles are taken and printed in degrees.
//!
//! Every failure is one line on stderr (at most 200 characters) with nothing on stdout:
//! exit code 2 for invalid or unused inputs, non-finite results and library errors; 1 when
//! `verify` finds a check that fails; 73 when an output file cannot be created (a path under a
//! regular file, a read-only folder) and 74 when output cannot be written (e.g. `> /dev/full`),
//! both by the library's one mapping `granshear::error::write_exit_code`;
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
use granshear::api::{self, Name, PreparedEval, Settings, Value};
use granshear::format::shortest;
use granshear::model::mu_i::MuIParams;
use granshear::model::ngf::{NgfForm, NgfParams, NgfWall};
use granshear::model::ClosureSpec;
use granshear::report::profile::Flow;
use granshear::Error;
use output::Failure;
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
    /// Compute one scene (TOML) and write its figure, CSV and JSON sidecar into --out.
    Scene {
        /// The scene file.
        file: std::path::PathBuf,
        /// The output folder.
        #[arg(long, default_value = ".")]
        out: std::path::PathBuf,
        /// The figure's formats, comma separated: svg, pdf (vector, font embedded), png (600 dpi at print size).
        #[arg(long, default_value = "svg")]
        format: String,
    },
    /// Run every scene of reports/scenes and write the figures and reports/REPORT.md.
    Reproduce {
        /// The scenes folder.
        #[arg(long, default_value = "reports/scenes")]
        scenes: std::path::PathBuf,
        /// The output folder.
        #[arg(long, default_value = "reports")]
        out: std::path::PathBuf,
        /// The figures' formats, comma separated: svg, pdf, png (CSV, JSON and REPORT.md always).
        #[arg(long, default_value = "svg")]
        format: String,
    },
    /// List every quantity with the inputs it needs and its unit.
    Quantities {
        /// Print the Markdown table of docs/quantities.md instead.
        #[arg(long, conflicts_with = "json")]
        markdown: bool,
        /// Print one JSON object (`{"schema_version", "quantities": [...]}`) instead.
        #[arg(long)]
        json: bool,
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
    /// μ(φm) of the linear-friction closure these flags choose (None for the paper's), by
    /// the request layer's rules.
    fn mu_loose_chosen(&self) -> Result<Option<f64>, Error> {
        let mut settings = Settings::new();
        self.fill(&mut settings)?;
        Ok(match settings.closure()? {
            ClosureSpec::LinearFriction { mu_loose } => Some(mu_loose),
            _ => None,
        })
    }

    /// Hands the two flags to the request layer, which owns the closure's rules.
    fn fill(&self, settings: &mut Settings) -> Result<(), Error> {
        if let Some(kind) = self.closure {
            let name = match kind {
                ClosureArg::Paper => "paper",
                ClosureArg::LinearFriction => "linear-friction",
            };
            settings.set_name(Name::Closure, Value::Text(name))?;
        }
        if let Some(mu_loose) = self.mu_loose {
            settings.set_name(Name::MuLoose, Value::Number(mu_loose))?;
        }
        Ok(())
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
    ngf: NgfFlags,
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
    ngf: NgfFlags,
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

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return clap_exit(&e),
    };
    let result = match cli.command {
        Command::Eval(args) => run_eval(&args),
        Command::Profile(args) => run_profile(&args),
        Command::Scene { file, out, format } => run_scene(&file, &out, &format).map(Output::Text),
        Command::Reproduce { scenes, out, format } => formats(&format)
            .and_then(|f| granshear::report::reproduce::reproduce_as(&scenes, &out, &f))
            .map(|w| Output::Text(listing(&w.files)))
            .map_err(|e| match e {
                Error::Io { ref path, writing: false, .. }
                    if e.io_kind() == Some(std::io::ErrorKind::NotFound)
                        && *path == scenes.display().to_string() =>
                {
                    Failure::Usage(format!(
                        "{path}: no scenes folder here; run `granshear reproduce` in a granshear checkout, \
                         or name the folder with --scenes DIR"
                    ))
                }
                e => Failure::from(e),
            }),
        Command::Quantities { markdown, json } => list_quantities(markdown, json).map(Output::Text),
        Command::Verify(args) => return run_verify(&args),
        Command::Fit(args) => args.to_library().and_then(|a| Ok(Output::Text(granshear::fit::cli::run(&a)?))),
        #[cfg(feature = "serve")]
        Command::Serve { port, host } => return run_serve(&host, port),
    };
    match result {
        Ok(out) => emit(&out, ExitCode::SUCCESS),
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

/// What a command prints: text, or a profile streamed as it is written.
enum Output {
    Text(String),
    Profile(Box<api::ProfileOutcome>, output::ProfileFormat),
}

/// One line on stderr and exit 2 (73 or 74 for a failed write, by
/// [`granshear::error::write_exit_code`]).
fn fail(failure: &Failure) -> ExitCode {
    output::note(&output::one_line(&failure.to_string(), output::MAX_ERROR_CHARS - "granshear: ".len()));
    ExitCode::from(match failure {
        Failure::Model(error) => error.exit_code(),
        _ => 2,
    })
}

/// clap's help, version or usage error, written and flushed here so that a failed write
/// (`--help > /dev/full`) exits by the same mapping as any other output.
fn clap_exit(error: &clap::Error) -> ExitCode {
    use std::io::Write;
    let code = ExitCode::from(error.exit_code().clamp(0, 255) as u8);
    let flushed = error.print().and_then(|()| std::io::stdout().flush());
    match flushed {
        Ok(()) => code,
        Err(e) => ExitCode::from(granshear::error::write_exit_code(e.kind())),
    }
}

/// Prints `out` and exits with `code`; a closed pipe exits quietly, a failed write with
/// one line.
fn emit(out: &Output, code: ExitCode) -> ExitCode {
    let written = match out {
        Output::Text(text) => output::print(text),
        Output::Profile(profile, format) => output::print_profile(profile, *format),
    };
    match written {
        Ok(()) => code,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::from(output::EXIT_CLOSED_PIPE),
        Err(e) => {
            output::note(&output::one_line(&format!("cannot write the output: {e}"), 180));
            ExitCode::from(granshear::error::write_exit_code(e.kind()))
        }
    }
}

/// `verify`: the parameters only. The report checks the paper's closure, so `--closure`
/// and `--mu-loose` are not offered (clap refuses them, exit 2).
#[derive(Args)]
struct VerifyArgs {
    #[command(flatten)]
    params: ParamFlags,
    /// Print one JSON object (`{"params", "rows", "failures", "schema_version"}`) instead of the table.
    #[arg(long)]
    json: bool,
}

/// Prints the verification table; exit 1 if a check expected to hold fails, 2 on error.
fn run_verify(args: &VerifyArgs) -> ExitCode {
    let mut settings = Settings::new();
    let report = args.params.fill(&mut settings).and_then(|()| api::verify(&settings));
    match report {
        Ok(report) => {
            for row in report.rows.iter().filter(|r| r.expected_to_hold && !r.holds) {
                output::note(&format!("verify: {} failed: {}", row.label, row.status));
            }
            let code = if report.failures == 0 { ExitCode::SUCCESS } else { ExitCode::from(1) };
            let text = match args.json {
                true => match serde_json::to_string(&report) {
                    Ok(text) => text,
                    Err(e) => return fail(&Failure::Usage(e.to_string())),
                },
                false => report.to_markdown(),
            };
            emit(&Output::Text(text), code)
        }
        Err(error) => fail(&Failure::Model(error)),
    }
}

/// The NGF flags: A (`--ngf-a`, from the parameter table) and the form.
#[derive(Args)]
struct NgfFlags {
    #[command(flatten)]
    amplitude: ParamFlags<NgfParams>,
    /// The NGF form: steady (Kamrin & Koval 2012) or dynamic (its steady state; flows only
    /// above h_stop) [default: steady]; read by the ngf- quantities and profiles.
    #[arg(long, value_parser = ["steady", "dynamic"])]
    ngf_form: Option<String>,
    /// The fluidity's condition at a confining wall (the ngf-gravity plates, the ngf-chute
    /// walls): neumann (dg/dn = 0) or dirichlet (g = 0) [default: neumann].
    #[arg(long, value_parser = ["neumann", "dirichlet"])]
    ngf_wall: Option<String>,
}

impl NgfFlags {
    /// A and the form, into the request.
    fn fill(&self, settings: &mut Settings) -> Result<(), Error> {
        self.amplitude.fill(settings)?;
        if let Some(form) = &self.ngf_form {
            settings.set_name(Name::NgfForm, Value::Text(form))?;
        }
        if let Some(wall) = &self.ngf_wall {
            settings.set_name(Name::NgfWall, Value::Text(wall))?;
        }
        Ok(())
    }
}

impl ModelFlags {
    /// The closure, the method and the inputs, into the request.
    fn fill(&self, settings: &mut Settings) -> Result<(), Error> {
        self.closure.fill(settings)?;
        if let MethodArg::Numeric = self.method {
            settings.set_name(Name::Method, Value::Text("numeric"))?;
        }
        self.inputs.fill(settings)
    }
}

fn run_eval(args: &EvalArgs) -> Result<Output, Failure> {
    let mut settings = Settings::new();
    args.params.fill(&mut settings)?;
    args.mu_i.fill(&mut settings)?;
    args.ngf.fill(&mut settings)?;
    args.model.fill(&mut settings)?;
    let request = PreparedEval::new(&args.quantity, &settings)?;
    let outcome = request.outcome(request.evaluate()?)?;
    if !args.json {
        for warning in &outcome.warnings {
            output::note(&format!("warning: {warning}"));
        }
        return Ok(Output::Text(outcome.value.map_or_else(|| "none".to_string(), shortest)));
    }
    let mut object = serde_json::to_value(&outcome).map_err(|e| Failure::Usage(e.to_string()))?;
    if let Some(n) = args.repeat {
        let seconds = seconds_per_call(n, || {
            std::hint::black_box(std::hint::black_box(&request).evaluate()?);
            Ok(())
        })?;
        if let Some(map) = object.as_object_mut() {
            map.insert("repeat".to_string(), json!(n));
            map.insert("seconds_per_call".to_string(), json!(seconds));
        }
    }
    Ok(Output::Text(object.to_string()))
}

fn run_profile(args: &ProfileArgs) -> Result<Output, Failure> {
    let mut settings = Settings::new();
    args.params.fill(&mut settings)?;
    args.mu_i.fill(&mut settings)?;
    args.ngf.fill(&mut settings)?;
    args.closure.fill(&mut settings)?;
    args.inputs.fill(&mut settings)?;
    settings.set_name(Name::Points, Value::Number(args.points as f64))?;
    if let Some(depth) = args.depth {
        settings.set_name(Name::Depth, Value::Number(depth))?;
    }
    let outcome = api::profile(&args.flow, &settings)?;
    for warning in &outcome.meta.warnings {
        output::note(&format!("warning: {warning}"));
    }
    Ok(match args.format {
        FormatArg::Csv => Output::Profile(Box::new(outcome), output::ProfileFormat::Csv),
        FormatArg::Json => Output::Profile(Box::new(outcome), output::ProfileFormat::Json),
    })
}

fn run_scene(file: &std::path::Path, out: &std::path::Path, format: &str) -> Result<String, Failure> {
    let formats = formats(format)?;
    let scene = granshear::report::reproduce::load_scene(file)?;
    let (_, written) =
        granshear::report::reproduce::write_scenes_as(std::slice::from_ref(&scene), out, &formats)?;
    Ok(listing(&written.files))
}

/// `svg,pdf` as formats, each once, in the order given.
fn formats(list: &str) -> Result<Vec<granshear::report::figure::Format>, granshear::Error> {
    let mut formats = Vec::new();
    for name in list.split(',') {
        let format = granshear::report::figure::Format::from_name(name)?;
        if !formats.contains(&format) {
            formats.push(format);
        }
    }
    Ok(formats)
}

fn listing(files: &[std::path::PathBuf]) -> String {
    files.iter().map(|f| format!("wrote {}", f.display())).collect::<Vec<_>>().join("\n")
}

fn list_quantities(markdown: bool, json: bool) -> Result<String, Failure> {
    if json {
        return serde_json::to_string(&api::quantity_table()).map_err(|e| Failure::Usage(e.to_string()));
    }
    let flag = |name: &&str| format!("--{}", name.replace('_', "-"));
    let rows = api::quantities().into_iter().map(|q| {
        let inputs = q.inputs.iter().map(flag).collect::<Vec<_>>().join(" ");
        if markdown {
            format!("| `{}` | {inputs} | {} | {} |", q.name, q.unit, q.summary)
        } else {
            format!("{:<28} {:<24} {:<7} {}", q.name, inputs, q.unit, q.summary)
        }
    });
    let header = if markdown { "| quantity | inputs | unit | what it is |\n|---|---|---|---|\n" } else { "" };
    Ok(format!("{header}{}", rows.collect::<Vec<_>>().join("\n")))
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
    mu_i: ParamFlags<MuIParams>,
    #[command(flatten)]
    ngf: NgfFlags,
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
        // The other model's parameters are refused as eval refuses them.
        let mut given = Settings::default();
        self.params.fill(&mut given)?;
        self.mu_i.fill(&mut given)?;
        self.ngf.fill(&mut given)?;
        given.refuse_other_model_for_fit(self.quantity.as_deref(), self.profile.as_deref())?;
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
                mu_loose: self.model.closure.mu_loose_chosen()?,
                mu_i: self.mu_i.params()?,
                ngf: NgfParams {
                    ngf_form: self
                        .ngf
                        .ngf_form
                        .as_deref()
                        .map(NgfForm::from_name)
                        .transpose()?
                        .unwrap_or_default(),
                    ngf_wall: self
                        .ngf
                        .ngf_wall
                        .as_deref()
                        .map(NgfWall::from_name)
                        .transpose()?
                        .unwrap_or_default(),
                    ..self.ngf.amplitude.params()?
                },
            },
            json: self.json,
            plot: self.plot.clone(),
        })
    }
}
