//! `granshear fit` as a library function: [`run`] takes the parsed arguments as a plain
//! [`FitArgs`] and returns the text to print, or the typed error the binary turns into
//! exit code 2. Nothing is written unless the fit succeeded; the plot goes to a temporary
//! file renamed into place, so a failed run leaves no partial SVG.
//!
//! CLI units: θ (a fixed `--theta`, a `theta` data column, a free θ) and angle-valued
//! quantities (`theta-min`, …) in degrees, converted to the library's radians here.

use super::data::Dataset;
use super::plot;
use super::problem::FitProblem;
use super::quantity::{ModelChoice, ProfileColumn, ProfileFit, QuantityFit};
use super::result::FitResult;
use super::solver::fit;
use crate::error::{Error, Result};
use crate::eval::Inputs;
use crate::format::shortest;
use crate::model::Params;
use std::path::PathBuf;

/// The arguments of `granshear fit`, as the binary parses them.
///
/// ```
/// let args = granshear::fit::cli::FitArgs::default();
/// assert!(args.quantity.is_none() && args.column == "velocity");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FitArgs {
    /// The quantity's name (`heap-flux`, …); or None with `profile`.
    pub quantity: Option<String>,
    /// The flow of a profile fit: a flow of [`Flow::all`](crate::profile::Flow::all) (`heap`, …).
    pub profile: Option<String>,
    /// The profile column (`velocity`, `phi`, `gap`, `tau_xz`, `tau_zz`).
    pub column: String,
    /// The CSV data file.
    pub data: PathBuf,
    /// The free parameters and inputs.
    pub free: Vec<String>,
    /// `--start NAME=VALUE` overrides (θ in degrees).
    pub start: Vec<(String, f64)>,
    /// The fixed parameters (and the defaults of the free ones).
    pub params: Params,
    /// The fixed inputs, θ in degrees.
    pub inputs: Inputs,
    /// The closure and path.
    pub model: ModelChoice,
    /// Print JSON instead of a table.
    pub json: bool,
    /// Draw data, fit and residuals into this SVG.
    pub plot: Option<PathBuf>,
}

impl Default for FitArgs {
    fn default() -> Self {
        FitArgs {
            quantity: None,
            profile: None,
            column: "velocity".to_string(),
            data: PathBuf::new(),
            free: Vec::new(),
            start: Vec::new(),
            params: Params::default(),
            inputs: Inputs::default(),
            model: ModelChoice::default(),
            json: false,
            plot: None,
        }
    }
}

/// Either problem, with what the output and the plot need.
enum Problem {
    Quantity(QuantityFit, bool),
    Profile(ProfileFit),
}

impl Problem {
    fn as_fit(&self) -> &dyn FitProblem {
        match self {
            Problem::Quantity(q, _) => q,
            Problem::Profile(p) => p,
        }
    }
    fn data(&self) -> &Dataset {
        match self {
            Problem::Quantity(q, _) => q.data(),
            Problem::Profile(p) => p.data(),
        }
    }
}

fn degrees_to_radians(name: &str, v: f64) -> f64 {
    if name == "theta" {
        v.to_radians()
    } else {
        v
    }
}

/// Runs `granshear fit` and returns its output (see the module doc).
///
/// ```
/// use granshear::fit::cli::{run, FitArgs};
/// let dir = std::env::temp_dir().join(format!("granshear-fit-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let file = dir.join("tmin.csv");
/// std::fs::write(&file, "value\n20.0\n20.2\n19.8\n").unwrap();
/// let args = FitArgs { quantity: Some("theta-min".into()), data: file, free: vec!["mu".into()],
///     json: true, ..FitArgs::default() };
/// let out = run(&args)?;
/// assert!(out.contains("\"names\":[\"mu\"]"));
/// std::fs::remove_dir_all(&dir).unwrap(); // leave nothing in the temporary folder
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn run(args: &FitArgs) -> Result<String> {
    // The plot's format comes from its file's extension, checked before any work is done.
    let format = args.plot.as_deref().map(crate::report::figure::Format::from_path).transpose()?;
    // What the fit saw, so that a result is never read beyond the data behind it: the
    // points and each swept input's range, in the file's units (θ in degrees).
    let mut ranges: Vec<(String, f64, f64)> = Vec::new();
    let read = |allowed: &[&str]| {
        let data = Dataset::from_csv_path(&args.data, allowed)?;
        ranges = input_ranges(&data);
        Ok(data)
    };
    let (problem, mut result) = solve(args, read)?;
    let plot = match format {
        Some(format) => Some(figure(&problem, &result, args)?.render(format)?),
        None => None,
    };
    to_degrees(&mut result);
    let data = problem.data();
    let text = if args.json {
        let span: serde_json::Map<String, serde_json::Value> =
            ranges.iter().map(|(name, lo, hi)| (name.clone(), serde_json::json!([lo, hi]))).collect();
        let mut what = match (&args.quantity, &args.profile) {
            (Some(q), _) => serde_json::json!({ "quantity": q }),
            (_, Some(f)) => serde_json::json!({ "profile": f, "column": args.column }),
            _ => serde_json::json!({}),
        };
        if let Some(map) = what.as_object_mut() {
            map.insert("data".into(), serde_json::json!({ "points": data.values.len(), "ranges": span }));
        }
        let mut object = serde_json::to_value(&result).map_err(|e| Error::NoSolution(e.to_string()))?;
        if let (Some(map), Some(head)) = (object.as_object_mut(), what.as_object()) {
            for (k, v) in head {
                map.insert(k.clone(), v.clone());
            }
        }
        object.to_string()
    } else {
        let spans: Vec<String> = ranges
            .iter()
            .map(|(name, lo, hi)| format!("{name} from {} to {}", shortest(*lo), shortest(*hi)))
            .collect();
        let mut text = format!("data: {} points", data.values.len());
        if !spans.is_empty() {
            text.push_str(&format!("; {}", spans.join(", ")));
        }
        text.push('\n');
        text.push_str(&result.to_text());
        for w in &result.warnings {
            text.push_str(&format!("\nwarning: {w}"));
        }
        text
    };
    if let (Some(path), Some(bytes)) = (&args.plot, plot) {
        write_atomically(path, &bytes)?;
    }
    Ok(text)
}

/// Each swept input's (name, min, max) over the rows of `data`.
fn input_ranges(data: &Dataset) -> Vec<(String, f64, f64)> {
    let span = |k: usize| {
        data.rows.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| (lo.min(r[k]), hi.max(r[k])))
    };
    data.columns
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let (lo, hi) = span(k);
            (name.clone(), lo, hi)
        })
        .collect()
}

/// `granshear fit` on data in memory instead of [`FitArgs::data`]'s file (the Python
/// package's `granshear.fit`): named columns in CLI units (θ and angle-valued quantities in
/// degrees), checked by [`Dataset::from_columns`]; the result in CLI units too (θ in
/// degrees). Every other argument and every error is the CLI's.
///
/// ```
/// use granshear::fit::cli::{fit_columns, FitArgs};
/// let args = FitArgs { quantity: Some("theta-min".into()), free: vec!["mu".into()], ..FitArgs::default() };
/// let result = fit_columns(&args, vec![("value".into(), vec![20.0, 20.2, 19.8])])?;
/// assert!((result.values[0] - 20f64.to_radians().tan()).abs() < 1e-3);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn fit_columns(args: &FitArgs, columns: Vec<(String, Vec<f64>)>) -> Result<FitResult> {
    fit_labelled_columns(args, columns, None)
}

/// [`fit_columns`] with each row's label (a DataFrame's index), which messages about a
/// row name instead of its position.
pub fn fit_labelled_columns(
    args: &FitArgs,
    columns: Vec<(String, Vec<f64>)>,
    labels: Option<Vec<String>>,
) -> Result<FitResult> {
    let read = |allowed: &[&str]| Dataset::from_labelled_columns(columns, labels, "data", allowed);
    let (_, mut result) = solve(args, read)?;
    to_degrees(&mut result);
    Ok(result)
}

/// The problem of `args` on the data `read` returns (given the input columns it may
/// have), and its fit, in library units (θ in radians).
fn solve(args: &FitArgs, read: impl FnOnce(&[&str]) -> Result<Dataset>) -> Result<(Problem, FitResult)> {
    let free: Vec<&str> = args.free.iter().map(String::as_str).collect();
    let inputs = Inputs { theta: args.inputs.theta.map(f64::to_radians), ..args.inputs };
    let problem = match (&args.quantity, &args.profile) {
        (Some(quantity), None) => {
            let allowed = QuantityFit::columns(quantity)?;
            let angle = QuantityFit::is_angle(quantity)?;
            let data = to_radians(read(&allowed)?, angle);
            Problem::Quantity(
                QuantityFit::new(quantity, data, &free, args.params, inputs, args.model)?,
                angle,
            )
        }
        (None, Some(flow)) => {
            let column = ProfileColumn::from_name(&args.column)?;
            let data = read(&["z"])?;
            Problem::Profile(ProfileFit::new(flow, column, data, &free, args.params, inputs, args.model)?)
        }
        _ => {
            return Err(Error::Input {
                file: "granshear fit".to_string(),
                line: 0,
                message: "give either a QUANTITY or --profile FLOW".to_string(),
            })
        }
    };
    let overrides: Vec<(String, f64)> =
        args.start.iter().map(|(n, v)| (n.clone(), degrees_to_radians(n, *v))).collect();
    let start = match &problem {
        Problem::Quantity(q, _) => q.start(&overrides)?,
        Problem::Profile(p) => p.start(&overrides)?,
    };
    let result = fit(problem.as_fit(), &start)?;
    Ok((problem, result))
}

/// θ back to degrees for the output (correlations do not change under scaling).
fn to_degrees(result: &mut FitResult) {
    for (k, name) in result.names.iter().enumerate() {
        if name == "theta" {
            result.values[k] = result.values[k].to_degrees();
            result.standard_errors[k] = result.standard_errors[k].to_degrees();
        }
    }
}

/// The data with θ (and an angle-valued quantity's values and σ) converted to radians;
/// the rows keep their source and origins, so that messages still name the file's line.
fn to_radians(mut data: Dataset, angle: bool) -> Dataset {
    if let Some(theta) = data.columns.iter().position(|c| c == "theta") {
        for row in &mut data.rows {
            row[theta] = row[theta].to_radians();
        }
    }
    if angle {
        let sigma = data.sigma.iter_mut().flatten();
        for v in data.values.iter_mut().chain(sigma) {
            *v = v.to_radians();
        }
    }
    data
}

/// Data, best fit and residuals against the swept input (z for a profile; the point index
/// when there is no single swept input).
fn figure(problem: &Problem, result: &FitResult, args: &FitArgs) -> Result<crate::report::figure::Figure> {
    let data = problem.data();
    let angle = matches!(problem, Problem::Quantity(_, true));
    let shown = |v: f64| if angle { v.to_degrees() } else { v };
    let model = match problem {
        Problem::Quantity(q, _) => q.model_values(&result.values)?,
        Problem::Profile(p) => p.model_values(&result.values)?,
    };
    let single = data.columns.len() == 1;
    let x_of = |i: usize| -> f64 {
        if single {
            let v = data.rows[i][0];
            if data.columns[0] == "theta" {
                v.to_degrees()
            } else {
                v
            }
        } else {
            i as f64
        }
    };
    // The axis label is the input's symbol and CLI unit from the one input table (z, the
    // depth of a profile, is an input too).
    let x_label = if single {
        match crate::model::inputs::Input::from_name(&data.columns[0]) {
            // One unit style across the figures: quantity/unit, θ/°, and no unit when none.
            Some(input) => match input.spec().unit.cli() {
                "" | "1" | "-" => input.spec().symbol.to_string(),
                "deg" => format!("{}/°", input.spec().symbol),
                unit if unit.chars().count() == 1 || unit.starts_with('√') => {
                    format!("{}/{unit}", input.spec().symbol)
                }
                unit => format!("{}/({unit})", input.spec().symbol),
            },
            None => data.columns[0].clone(),
        }
    } else {
        "data point".to_string()
    };
    let mut order: Vec<usize> = (0..data.values.len()).collect();
    order.sort_by(|&a, &b| x_of(a).total_cmp(&x_of(b)));
    let points: Vec<(f64, f64)> = order.iter().map(|&i| (x_of(i), shown(data.values[i]))).collect();
    // A smooth fit curve through the swept range where there is one swept input.
    let curve: Vec<(f64, f64)> = match problem {
        Problem::Quantity(q, _) if single => {
            let (a, b) = (data.rows[order[0]][0], data.rows[order[order.len() - 1]][0]);
            (0..=200)
                .map(|k| a + (b - a) * k as f64 / 200.0)
                .map(|x| {
                    q.model_at(&result.values, &[x])
                        .map(|v| (if data.columns[0] == "theta" { x.to_degrees() } else { x }, shown(v)))
                })
                .collect::<Result<_>>()?
        }
        Problem::Profile(p) => {
            let (a, b) = (data.rows[order[0]][0], data.rows[order[order.len() - 1]][0]);
            let z: Vec<f64> = (0..=200).map(|k| a + (b - a) * k as f64 / 200.0).collect();
            z.iter().copied().zip(p.model_at_depths(&result.values, &z)?.into_iter().map(shown)).collect()
        }
        _ => order.iter().map(|&i| (x_of(i), shown(model[i]))).collect(),
    };
    let residuals: Vec<(f64, f64)> =
        order.iter().map(|&i| (x_of(i), shown(data.values[i] - model[i]))).collect();
    let what = args
        .quantity
        .clone()
        .unwrap_or_else(|| format!("profile {} {}", args.profile.clone().unwrap_or_default(), args.column));
    // The paper's symbols (μT0, not the code name mu_t0, which the label markup would
    // subscript), from the one parameter and input tables.
    fn symbol(n: &str) -> &str {
        crate::model::inputs::ParamSpec::from_name(n)
            .map(|s| s.symbol)
            .or_else(|| crate::model::inputs::Input::from_name(n).map(|i| i.spec().symbol))
            .unwrap_or(n)
    }
    let fitted: Vec<String> = result
        .names
        .iter()
        .zip(&result.values)
        .map(|(n, &v)| match n.as_str() {
            "theta" => format!("{} = {:.5}°", symbol(n), v.to_degrees()),
            _ => format!("{} = {v:.5}", symbol(n)),
        })
        .collect();
    Ok(plot::FitFigure {
        title: format!("fit of {what}: {}", fitted.join(", ")),
        x_label,
        y_label: if angle { format!("{what}/°") } else { what.clone() },
        data: points,
        fit: curve,
        residuals,
    }
    .figure())
}

fn write_atomically(path: &std::path::Path, bytes: &[u8]) -> Result<()> {
    let failed = |e: std::io::Error| Error::io_write(path.display(), e);
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(format!(".tmp{}", std::process::id()));
    let temporary = PathBuf::from(temporary);
    std::fs::write(&temporary, bytes).map_err(failed)?;
    std::fs::rename(&temporary, path).map_err(|e| {
        let _ = std::fs::remove_file(&temporary);
        failed(e)
    })
}
