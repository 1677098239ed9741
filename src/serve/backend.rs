//! Every call the explorer makes into the library, and the JSON it answers with.
//!
//! Why one module: the request layer of the front-door issue (`granshear::api`) is being
//! built beside this; until it lands, this file reproduces the CLI's `eval --json` and
//! `profile --format json` objects from the library directly, so that swapping it for thin
//! calls into that layer touches this file only. What: one function per endpoint, each
//! `fn(&Pairs) -> Result<_, String>` where the error is the CLI's one-line message (the
//! server answers it as a 400). How tested: `tests/serve.rs` compares every endpoint with
//! the CLI's output for the same request, and checks the 400s.

use super::query::{number, setup, Pairs, Setup};
use crate::error::Range;
use crate::eval::{evaluate_with, Input, Inputs, Options, Quantity, Rheology, Unit};
use crate::format::shortest;
use crate::model::inputs::{MU_I_PARAMETERS, PARAMETERS};
use crate::numeric::flows::profile::Profile;
use crate::report::profile::{flow_profile, Flow};
use crate::report::verify;
use crate::{Error, Params};
use serde_json::{json, Map, Value};

/// The most grid points a profile of the explorer may ask for (the CLI takes up to 10⁷;
/// a page needs a few hundred, and a bound keeps one request from holding a solver long).
pub const MAX_POINTS: usize = 10_000;

/// The profile's grid points when `points` is not given (the CLI's default).
pub const DEFAULT_POINTS: usize = 101;

/// The heap profile's default depth, in units of L(θ) (the CLI's default).
const DEFAULT_HEAP_DEPTH: f64 = 5.0;

/// The longest message returned (the CLI's 200-character line, less its `granshear: `).
const MAX_MESSAGE_CHARS: usize = 189;

/// An endpoint's answer: its value, or the one-line message of a bad request.
pub type Outcome<T = Value> = Result<T, String>;

/// `error` as the CLI prints it: on one line, cut at a word to at most 189 characters.
pub fn message(error: &Error) -> String {
    let text = match error {
        Error::UnknownQuantity { name, .. } => unknown_quantity(name),
        other => other.to_string(),
    };
    one_line(&text)
}

/// The CLI's message for an unknown quantity, with up to four near names.
fn unknown_quantity(name: &str) -> String {
    let head = name.split('-').next().unwrap_or(name);
    let near: Vec<&str> = Quantity::ALL
        .iter()
        .map(|q| q.name())
        .filter(|q| !name.is_empty() && (q.contains(name) || q.split('-').next() == Some(head)))
        .take(4)
        .collect();
    let cut: String = name.chars().take(40).collect();
    let hint = if near.is_empty() { String::new() } else { format!("; did you mean {}?", near.join(", ")) };
    format!("unknown quantity `{cut}`{hint} (`granshear quantities` lists all {})", Quantity::ALL.len())
}

/// `text` on one line of at most [`MAX_MESSAGE_CHARS`] characters, cut at a word with `…`.
fn one_line(text: &str) -> String {
    let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
    if flat.chars().count() <= MAX_MESSAGE_CHARS {
        return flat;
    }
    let cut: String = flat.chars().take(MAX_MESSAGE_CHARS - 1).collect();
    let at_word = cut.rfind(' ').filter(|&i| i > MAX_MESSAGE_CHARS / 2).map_or(cut.as_str(), |i| &cut[..i]);
    format!("{}…", at_word.trim_end_matches([',', ';', ':']))
}

fn fail(error: Error) -> String {
    message(&error)
}

/// `value`, or the CLI's message for a result that is not finite.
fn finite(what: impl FnOnce() -> String, value: f64) -> Outcome<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!(
            "{} = {value} is not finite (overflow or an undefined result at these inputs); nothing printed",
            what()
        ))
    }
}

fn rheology_name(rheology: Rheology) -> &'static str {
    match rheology {
        Rheology::Paper => "paper",
        Rheology::MuI => "mu_i",
        _ => "data",
    }
}

/// The registry's flow of `name` (every flow with a profile is one).
fn spec_of(name: &str) -> Option<&'static crate::flows::spec::FlowSpec> {
    crate::flows::ALL.iter().copied().find(|f| f.name == name)
}

/// The parameter table a model reads, as the page's controls need it.
fn parameter_rows(rheology: Rheology) -> Value {
    let rows: Vec<Value> = match rheology {
        Rheology::Paper => PARAMETERS
            .iter()
            .map(|s| {
                json!({"name": s.name, "flag": s.flag, "symbol": s.symbol, "range": s.range,
                            "description": s.description, "default": s.default()})
            })
            .collect(),
        Rheology::MuI => MU_I_PARAMETERS
            .iter()
            .map(|s| {
                json!({"name": s.name, "flag": s.flag, "symbol": s.symbol, "range": s.range,
                            "description": s.description, "default": s.default()})
            })
            .collect(),
        _ => vec![],
    };
    Value::Array(rows)
}

/// `GET /api/flows`: every flow with a profile, from the registry (a flow that registers
/// a profile appears here and on the page with no other edit).
pub fn flows() -> Value {
    let rows: Vec<Value> = Flow::all()
        .map(|flow| {
            let quantities: Vec<&str> = spec_of(flow.name())
                .map(|s| s.quantities.iter().map(|q| q.name()).collect())
                .unwrap_or_default();
            let overlay = match super::overlay::mu_i_counterpart(flow.name()) {
                Ok(other) => json!({"flow": other}),
                Err(reason) => json!({"reason": reason}),
            };
            json!({
                "name": flow.name(),
                "rheology": rheology_name(flow.rheology()),
                "inputs": flow.inputs().iter().map(|i| i.name()).collect::<Vec<_>>(),
                "has_depth": flow.has_depth(),
                "method": flow.method(),
                "columns": flow.columns(),
                "quantities": quantities,
                "params": parameter_rows(flow.rheology()),
                "closure": flow.rheology() == Rheology::Paper,
                "mu_i": overlay,
            })
        })
        .collect();
    json!({"flows": rows, "mu_i_params": parameter_rows(Rheology::MuI)})
}

/// `GET /api/quantities`: every quantity with its flow, inputs, unit and summary.
pub fn quantities() -> Value {
    let flow_of = |q: Quantity| crate::flows::ALL.iter().find(|f| f.quantities.contains(&q)).map(|f| f.name);
    let rows: Vec<Value> = Quantity::ALL
        .iter()
        .map(|&q| {
            json!({
                "quantity": q.name(),
                "flow": flow_of(q),
                "inputs": q.inputs().iter().map(|i| i.name()).collect::<Vec<_>>(),
                "unit": q.unit().cli(),
                "summary": q.summary(),
                "rheology": rheology_name(q.rheology()),
            })
        })
        .collect();
    Value::Array(rows)
}

/// A parameter of another model than the consumer's is refused like an unused input (the
/// CLI's rule).
fn refuse_other_parameters(consumer: &str, rheology: Rheology, s: &Setup) -> Outcome<()> {
    let names = |table: Vec<&str>| format!("the parameters {}", table.join(", "));
    let (unused, reads) = match rheology {
        Rheology::MuI => (s.paper_given.clone(), names(MU_I_PARAMETERS.iter().map(|p| p.name).collect())),
        Rheology::Paper => (s.mu_i_given.clone(), names(PARAMETERS.iter().map(|p| p.name).collect())),
        _ => (
            [s.paper_given.clone(), s.mu_i_given.clone()].concat(),
            "no parameter (a fit to glass-bead data)".to_string(),
        ),
    };
    if unused.is_empty() {
        return Ok(());
    }
    Err(fail(Error::UnusedInput { consumer: consumer.to_string(), unused, reads }))
}

/// The closure as every JSON output records it.
fn closure_json(mu_loose: Option<f64>, params: &Params) -> Value {
    match mu_loose {
        None => json!({"kind": "paper"}),
        Some(mu_loose) => json!({"kind": "linear-friction", "mu_loose": mu_loose, "mu_dense": params.mu}),
    }
}

/// The inputs given as the JSON's `inputs` object (CLI units).
fn inputs_json(inputs: &Inputs) -> Value {
    json!(inputs)
}

/// `GET /api/eval?quantity=…`: the object of `granshear eval --json`.
pub fn eval(pairs: &Pairs) -> Outcome {
    let s = setup(pairs, &["quantity"])?;
    let name = s.extra("quantity").ok_or("quantity is required, e.g. quantity=heap-flux")?.to_string();
    eval_setup(&name, &s)
}

fn eval_setup(name: &str, s: &Setup) -> Outcome {
    let quantity = Quantity::from_name(name).map_err(fail)?;
    refuse_other_parameters(quantity.name(), quantity.rheology(), s)?;
    s.params.validate().map_err(fail)?;
    s.mu_i.validate().map_err(fail)?;
    let mu_loose = s.chosen_closure()?;
    let options = Options { method: s.method, mu_loose, mu_i: s.mu_i, ..Options::default() };
    let evaluation = evaluate_with(quantity, &s.params, &s.library_inputs(), &options).map_err(fail)?;
    let to_cli_units = |v: f64| if quantity.is_angle() { v.to_degrees() } else { v };
    let value = evaluation.value.map(to_cli_units);
    if let Some(v) = value {
        finite(|| quantity.name().to_string(), v)?;
    }
    let estimate = evaluation.error_estimate.map(to_cli_units);
    if let Some(e) = estimate {
        finite(|| format!("the error estimate of {}", quantity.name()), e)?;
    }
    Ok(json!({
        "quantity": quantity.name(),
        "value": value,
        "unit": quantity.unit().cli(),
        "inputs": inputs_json(&s.inputs),
        "params": match quantity.rheology() {
            Rheology::Paper => json!(s.params),
            Rheology::MuI => json!(s.mu_i),
            _ => json!({}),
        },
        "closure": match quantity.rheology() {
            Rheology::Paper => closure_json(mu_loose, &s.params),
            _ => Value::Null,
        },
        "method": evaluation.method,
        "error_estimate": estimate,
        "warnings": evaluation.warnings,
    }))
}

/// A profile computed for a request, with what its JSON records.
struct Computed {
    flow: Flow,
    profile: Profile,
    mu_loose: Option<f64>,
    points: usize,
    depth: f64,
}

fn flow_of(s: &Setup) -> Outcome<Flow> {
    let name = s.extra("flow").ok_or("flow is required, e.g. flow=heap")?;
    Flow::from_name(name).map_err(fail)
}

fn points_of(s: &Setup) -> Outcome<usize> {
    let Some(text) = s.extra("points") else { return Ok(DEFAULT_POINTS) };
    let points: usize = text.trim().parse().map_err(|_| {
        format!(
            "invalid value '{}' for points: not a whole number",
            text.chars().take(40).collect::<String>()
        )
    })?;
    if points > MAX_POINTS {
        return Err(format!(
            "points = {points} is outside [2, {MAX_POINTS}] (the explorer's limit; the CLI takes up to 10^7)"
        ));
    }
    Ok(points)
}

fn compute(s: &Setup) -> Outcome<Computed> {
    let flow = flow_of(s)?;
    refuse_other_parameters(&format!("profile {}", flow.name()), flow.rheology(), s)?;
    s.params.validate().map_err(fail)?;
    s.mu_i.validate().map_err(fail)?;
    let mu_loose = s.chosen_closure()?;
    if s.method != crate::eval::Method::Analytic {
        return Err("profile takes no method (each flow's profile has one way it is computed)".to_string());
    }
    let options = Options { mu_loose, mu_i: s.mu_i, ..Options::default() };
    let depth = match (flow.has_depth(), s.extra("depth")) {
        (true, None) => DEFAULT_HEAP_DEPTH,
        (true, Some(text)) => number("depth", text)?,
        (false, None) => 0.0,
        (false, Some(_)) => {
            let reads: Vec<&str> = flow.inputs().iter().map(|i| i.name()).collect();
            return Err(fail(Error::UnusedInput {
                consumer: format!("profile {}", flow.name()),
                unused: vec!["depth"],
                reads: reads.join(", "),
            }));
        }
    };
    let points = points_of(s)?;
    let profile =
        flow_profile(flow, &s.params, &options, &s.library_inputs(), points, depth).map_err(fail)?;
    for (name, values) in profile.columns() {
        for (k, &v) in values.iter().enumerate() {
            finite(|| format!("profile {}: {name} at z = {}", flow.name(), shortest(profile.z[k])), v)?;
        }
    }
    finite(|| format!("profile {}: velocity_error", flow.name()), profile.velocity_error)?;
    Ok(Computed { flow, profile, mu_loose, points, depth })
}

/// The keys a profile request reads beside the inputs and parameters.
const PROFILE_KEYS: &[&str] = &["flow", "points", "depth"];

/// `GET /api/profile?flow=…`: the object of `granshear profile FLOW --format json`.
pub fn profile(pairs: &Pairs) -> Outcome {
    let s = setup(pairs, PROFILE_KEYS)?;
    profile_setup(&s)
}

pub(super) fn profile_setup(s: &Setup) -> Outcome {
    let c = compute(s)?;
    let columns: Map<String, Value> =
        c.profile.columns().iter().map(|(name, values)| (name.to_string(), json!(values))).collect();
    let mut meta = json!({
        "flow": c.flow.name(),
        "method": c.flow.method(),
        "velocity_error": c.profile.velocity_error,
        "evaluations": c.profile.evaluations,
        "warnings": c.profile.warnings,
        "params": match c.flow.rheology() {
            Rheology::MuI => json!(s.mu_i),
            _ => json!(s.params),
        },
        "inputs": inputs_json(&s.inputs),
        "closure": match c.flow.rheology() {
            Rheology::MuI => Value::Null,
            _ => closure_json(c.mu_loose, &s.params),
        },
        "points": c.points,
    });
    if let (Some(map), true) = (meta.as_object_mut(), c.flow.has_depth()) {
        map.insert("depth".to_string(), json!(c.depth));
    }
    Ok(json!({"columns": columns, "meta": meta}))
}

/// `GET /api/profile?flow=…&format=csv`: the CSV of `granshear profile FLOW`.
pub fn profile_csv(pairs: &Pairs) -> Outcome<String> {
    let s = setup(pairs, PROFILE_KEYS)?;
    let c = compute(&s)?;
    let columns = c.profile.columns();
    let header: Vec<&str> = columns.iter().map(|(name, _)| *name).collect();
    let rows = (0..c.profile.z.len())
        .map(|k| columns.iter().map(|(_, values)| shortest(values[k])).collect::<Vec<_>>().join(","));
    Ok(std::iter::once(header.join(",")).chain(rows).collect::<Vec<_>>().join("\n") + "\n")
}

/// `GET /api/summary?flow=…`: each scalar quantity of the flow at the inputs given, as
/// `eval --json` gives it (or `{"quantity", "error"}`); a quantity that reads an input the
/// profile does not (z, an imposed flux) is listed with the inputs it `needs`.
pub fn summary(pairs: &Pairs) -> Outcome {
    let s = setup(pairs, &["flow"])?;
    let flow = flow_of(&s)?;
    let spec = spec_of(flow.name()).ok_or_else(|| format!("flow {} is not in the registry", flow.name()))?;
    refuse_other_parameters(&format!("profile {}", flow.name()), flow.rheology(), &s)?;
    let rows: Vec<Value> = spec
        .quantities
        .iter()
        .map(|&q| {
            let needs: Vec<&str> =
                q.inputs().iter().filter(|&&i| s.inputs.get(i).is_none()).map(|i| i.name()).collect();
            if !needs.is_empty() {
                return json!({"quantity": q.name(), "unit": q.unit().cli(), "summary": q.summary(), "needs": needs});
            }
            let mut own = s.clone();
            own.inputs = Inputs::default();
            for &i in q.inputs() {
                *own.inputs.slot_mut(i) = s.inputs.get(i);
            }
            match eval_setup(q.name(), &own) {
                Ok(mut row) => {
                    row["summary"] = json!(q.summary());
                    row
                }
                Err(error) => json!({"quantity": q.name(), "unit": q.unit().cli(), "summary": q.summary(), "error": error}),
            }
        })
        .collect();
    Ok(json!({"flow": flow.name(), "quantities": rows}))
}

/// Where the page's slider of `input` starts when the request does not give it: a value
/// inside the input's range at the default parameters (θ starts mid-range instead).
fn start(input: Input) -> f64 {
    match input {
        Input::Theta => 25.0,
        Input::Z => 1.0,
        Input::H => 10.0,
        Input::Vs => 0.0,
        Input::Phi0 => 0.6,
        Input::S => 0.9,
        Input::P => 3.0,
        Input::PhiW => 0.55,
        Input::Q => 10.0,
        Input::PhiTop => 0.52,
        Input::InertialNumber => 0.1,
        Input::HalfWidth => 2.5,
    }
}

/// The range the library checks for `input` under the request, found by asking it for a
/// two-point profile with `input` = NaN (which no range contains): its
/// [`Error::OutOfRange`] carries the range, so the sliders show exactly what the flows'
/// constructors accept. `Err` is the message when another input is the one refused.
fn probe(s: &Setup, input: Input) -> Outcome<Option<Range>> {
    let mut probe = s.clone();
    probe.inputs.set(input, f64::NAN);
    probe.extra.retain(|(k, _)| *k == "flow");
    probe.extra.push(("points", "2".to_string()));
    let flow = flow_of(&probe)?;
    let options = Options { mu_loose: probe.chosen_closure()?, mu_i: probe.mu_i, ..Options::default() };
    let depth = if flow.has_depth() { DEFAULT_HEAP_DEPTH } else { 0.0 };
    match flow_profile(flow, &probe.params, &options, &probe.library_inputs(), 2, depth) {
        Err(Error::OutOfRange { name, range, .. }) if name == input.name() => Ok(Some(range)),
        // Another input is refused first: its own row says so; this one keeps the table's text.
        Err(Error::OutOfRange { .. }) | Ok(_) => Ok(None),
        Err(other) => Err(message(&other)),
    }
}

/// `GET /api/ranges?flow=…`: each input's valid range at the parameters (and the other
/// inputs) given, in CLI units (θ in degrees; a missing bound is `null`, ±∞), with the
/// value the page starts from; and the flow's parameters with their defaults.
pub fn ranges(pairs: &Pairs) -> Outcome {
    let mut s = setup(pairs, &["flow"])?;
    let flow = flow_of(&s)?;
    refuse_other_parameters(&format!("profile {}", flow.name()), flow.rheology(), &s)?;
    s.params.validate().map_err(fail)?;
    s.mu_i.validate().map_err(fail)?;
    s.chosen_closure()?;
    let given = s.inputs;
    for &input in flow.inputs() {
        if s.inputs.get(input).is_none() {
            s.inputs.set(input, start(input));
        }
    }
    let mut rows = Vec::new();
    for &input in flow.inputs() {
        let spec = input.spec();
        let mut row = json!({
            "name": spec.name, "flag": spec.flag, "symbol": spec.symbol, "unit": spec.unit.cli(),
            "description": spec.description, "range_text": spec.range,
        });
        match probe(&s, input) {
            Ok(Some(range)) => {
                let bound = |x: f64| if range.angle { x.to_degrees() } else { x };
                row["low"] = json!(range.low.is_finite().then(|| bound(range.low)));
                row["high"] = json!(range.high.is_finite().then(|| bound(range.high)));
                row["low_open"] = json!(range.low_open);
                row["high_open"] = json!(range.high_open);
                row["range_text"] = json!(format_range(&range));
                if input == Input::Theta && given.get(input).is_none() {
                    // Mid-range, to 0.01°: a start value reads well in a permalink.
                    let mid = 0.5 * (bound(range.low) + bound(range.high));
                    s.inputs.set(input, (mid * 100.0).round() / 100.0);
                }
            }
            Ok(None) => {}
            Err(error) => row["error"] = json!(error),
        }
        row["value"] = json!(s.inputs.get(input));
        row["given"] = json!(given.get(input).is_some());
        rows.push(row);
    }
    Ok(json!({
        "flow": flow.name(),
        "inputs": rows,
        "params": parameter_rows(flow.rheology()),
        "closure": flow.rheology() == Rheology::Paper,
    }))
}

/// A range in CLI units: angles in degrees only.
fn format_range(range: &Range) -> String {
    if !range.angle {
        return range.to_string();
    }
    let b = |x: f64| {
        if x.is_infinite() {
            if x > 0.0 {
                "∞".into()
            } else {
                "-∞".into()
            }
        } else {
            shortest(x.to_degrees())
        }
    };
    format!(
        "{}{}°, {}°{}",
        if range.low_open { "(" } else { "[" },
        b(range.low),
        b(range.high),
        if range.high_open { ")" } else { "]" }
    )
}

/// `GET /api/verify?mu=…`: every row of `granshear verify` under the parameters given.
pub fn verify(pairs: &Pairs) -> Outcome {
    let s = setup(pairs, &[])?;
    if !s.mu_i_given.is_empty()
        || s.inputs.given().next().is_some()
        || s.closure.is_some()
        || s.mu_loose.is_some()
    {
        return Err(
            "verify reads the paper's parameters only (phi_m, phi_max, f0, mu_t0, mu, dilatancy)".to_string()
        );
    }
    s.params.validate().map_err(fail)?;
    let checks = verify::run_with(&s.params).map_err(fail)?;
    let rows: Vec<Value> = checks
        .iter()
        .map(|c| {
            json!({
                "label": c.label, "statement": c.statement, "route": c.route, "computed": c.computed,
                "status": c.status.text(), "holds": matches!(c.status, verify::Status::Holds { .. }),
                "expected_to_hold": c.expected_to_hold,
            })
        })
        .collect();
    let failed = verify::failures(&checks).len();
    Ok(json!({"params": s.params, "checks": rows, "failures": failed}))
}

/// The setup of a request, for the figure module.
pub(super) fn read(pairs: &Pairs, extras: &[&'static str]) -> Outcome<Setup> {
    setup(pairs, extras)
}

/// The unit of an input on the CLI (for the figure's title).
pub(super) fn input_unit(input: Input) -> &'static str {
    match input.spec().unit {
        Unit::Angle => "°",
        _ => "",
    }
}
