//! Every call the explorer makes into the library: thin calls into the request layer
//! [`crate::api`], whose outcomes serialise to the JSON the CLI prints.
//!
//! Why one module: the handlers (`mod.rs`) only move bytes and status codes; what a request
//! means lives in `api`, as it does for the CLI and Python, so the three cannot disagree.
//! What: one function per endpoint, `fn(&Pairs) -> Result<_, String>`, the error being the
//! CLI's one-line message ([`api::message`]; the server answers it as a 400), and the
//! explorer's own limit on grid points. How tested: `tests/serve.rs` compares every
//! endpoint with the CLI's output for the same request, and checks the 400s.

use crate::api::{self, Name, Settings};
use crate::eval::Rheology;
use crate::model::inputs::{MU_I_PARAMETERS, NGF_PARAMETERS, PARAMETERS};
use crate::report::profile::Flow;
use crate::Error;
use serde_json::{json, Value};

/// The most grid points a profile of the explorer may ask for (the CLI takes up to 10⁷;
/// a page needs a few hundred, and a bound keeps one request from holding a solver long).
pub const MAX_POINTS: usize = 10_000;

/// A request's query: its key–value pairs in the order given.
pub type Pairs = [(String, String)];

/// An endpoint's answer: its value, or the one-line message of a bad request.
pub type Outcome<T = Value> = Result<T, String>;

fn fail(error: Error) -> String {
    api::message(&error)
}

/// The endpoint's own key `name` (`quantity`, `flow`, …), if given.
pub(super) fn key<'a>(pairs: &'a Pairs, name: &str) -> Option<&'a str> {
    pairs.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
}

/// The request layer's settings from every pair but the endpoint's own keys `own`.
pub(super) fn settings(pairs: &Pairs, own: &[&str]) -> Outcome<Settings> {
    let rest = pairs.iter().filter(|(k, _)| !own.contains(&k.as_str()));
    let settings = Settings::from_pairs(rest.map(|(k, v)| (k.as_str(), v.as_str()))).map_err(fail)?;
    if let Some(points) = settings.points().filter(|&p| p > MAX_POINTS) {
        return Err(format!(
            "points = {points} is outside [2, {MAX_POINTS}] (the explorer's limit; the CLI takes up to 10^7)"
        ));
    }
    Ok(settings)
}

fn required<'a>(pairs: &'a Pairs, name: &str, example: &str) -> Outcome<&'a str> {
    key(pairs, name).ok_or_else(|| format!("{name} is required, e.g. {name}={example}"))
}

fn to_json(value: impl serde::Serialize) -> Outcome {
    serde_json::to_value(value).map_err(|e| format!("cannot write the JSON: {e}"))
}

/// A parameter table as the page's controls need it.
fn parameter_rows(rheology: Rheology) -> Value {
    let row = |name, flag, symbol, range, description, default: f64| {
        json!({"name": name, "flag": flag, "symbol": symbol, "range": range,
               "description": description, "default": default})
    };
    let rows: Vec<Value> = match rheology {
        Rheology::Paper => PARAMETERS
            .iter()
            .map(|s| row(s.name, s.flag, s.symbol, s.range, s.description, s.default()))
            .collect(),
        Rheology::MuI => MU_I_PARAMETERS
            .iter()
            .map(|s| row(s.name, s.flag, s.symbol, s.range, s.description, s.default()))
            .collect(),
        // NGF reads μ(I)'s parameters and adds its amplitude A (its form, steady or
        // dynamic, is a choice the page leaves at its default).
        Rheology::Ngf => MU_I_PARAMETERS
            .iter()
            .map(|s| row(s.name, s.flag, s.symbol, s.range, s.description, s.default()))
            .chain(
                NGF_PARAMETERS
                    .iter()
                    .map(|s| row(s.name, s.flag, s.symbol, s.range, s.description, s.default())),
            )
            .collect(),
        _ => vec![],
    };
    Value::Array(rows)
}

/// `GET /api/flows`: every flow with a profile, from the registry (a flow that registers
/// a profile appears here and on the page with no other edit), with its inputs, its
/// parameter table, its quantities and its μ(I) counterpart.
///
/// ```
/// let flows = granshear::serve::backend::flows();
/// assert_eq!(flows["flows"][0]["name"], "heap");
/// assert!(flows["flows"][0]["mu_i"]["reason"].is_string()); // a heap has no μ(I) state
/// ```
pub fn flows() -> Value {
    let table = api::quantities();
    let rows: Vec<Value> = Flow::all()
        .map(|flow| {
            let quantities: Vec<&str> =
                table.iter().filter(|q| q.flow == flow.name()).map(|q| q.name).collect();
            let overlay = match super::overlay::mu_i_counterpart(flow.name()) {
                Ok(other) => json!({"flow": other}),
                Err(reason) => json!({"reason": reason}),
            };
            json!({
                "name": flow.name(),
                "model": api::model_name(flow.rheology()),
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
    json!({"flows": rows, "mu_i_params": parameter_rows(Rheology::MuI), "max_points": MAX_POINTS})
}

/// `GET /api/quantities`: the object of `granshear quantities --json`.
pub fn quantities() -> Value {
    to_json(api::quantity_table()).unwrap_or(Value::Null)
}

/// `GET /api/eval?quantity=…`: the object of `granshear eval --json`.
///
/// ```
/// use granshear::serve::backend;
/// let pairs = |list: &[(&str, &str)]| list.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect::<Vec<_>>();
/// let flux = backend::eval(&pairs(&[("quantity", "heap-flux"), ("theta", "25")]))?;
/// assert_eq!(flux["unit"], "D√(gD)");
/// let e = backend::eval(&pairs(&[("quantity", "heap-flux"), ("theta", "25"), ("h", "3")])).unwrap_err();
/// assert_eq!(e, "heap-flux does not use the input h (it reads: theta)");
/// # Ok::<(), String>(())
/// ```
pub fn eval(pairs: &Pairs) -> Outcome {
    let quantity = required(pairs, "quantity", "heap-flux")?;
    to_json(api::eval(quantity, &settings(pairs, &["quantity"])?).map_err(fail)?)
}

/// The profile of a request (`flow` and the settings).
pub(super) fn profile_outcome(pairs: &Pairs) -> Outcome<api::ProfileOutcome> {
    let flow = required(pairs, "flow", "heap")?;
    api::profile(flow, &settings(pairs, &["flow"])?).map_err(fail)
}

/// `GET /api/profile?flow=…`: the bytes of `granshear profile FLOW --format json`.
///
/// ```
/// use granshear::serve::backend;
/// let pairs = |list: &[(&str, &str)]| list.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect::<Vec<_>>();
/// let json = backend::profile_json(&pairs(&[("flow", "heap"), ("theta", "25"), ("points", "3")]))?;
/// assert!(json.starts_with(b"{\"columns\":{\"z\":[0.0,"));
/// assert!(backend::profile_json(&pairs(&[("flow", "heap"), ("theta", "25"), ("points", "20000")])).is_err());
/// # Ok::<(), String>(())
/// ```
pub fn profile_json(pairs: &Pairs) -> Outcome<Vec<u8>> {
    let mut out = Vec::new();
    profile_outcome(pairs)?.write_json(&mut out).map_err(|e| format!("cannot write the JSON: {e}"))?;
    Ok(out)
}

/// `GET /api/profile?flow=…&format=csv`: the CSV of `granshear profile FLOW`.
pub fn profile_csv(pairs: &Pairs) -> Outcome<Vec<u8>> {
    let mut out = Vec::new();
    profile_outcome(pairs)?.write_csv(&mut out).map_err(|e| format!("cannot write the CSV: {e}"))?;
    Ok(out)
}

/// Whether a query key names an input.
fn is_input(key: &str) -> Option<crate::eval::Input> {
    match Name::resolve(key) {
        Ok(Name::Input(input)) => Some(input),
        _ => None,
    }
}

/// `GET /api/summary?flow=…`: each scalar quantity of the flow at the inputs given, as
/// `eval --json` gives it (or `{"quantity", "error"}`); a quantity that reads an input not
/// given (z, an imposed flux) is listed with the inputs it `needs`.
///
/// ```
/// use granshear::serve::backend;
/// let pairs = |list: &[(&str, &str)]| list.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect::<Vec<_>>();
/// let rows = backend::summary(&pairs(&[("flow", "heap"), ("theta", "25")]))?;
/// let phi = rows["quantities"].as_array().unwrap().iter().find(|r| r["quantity"] == "heap-phi").unwrap();
/// assert_eq!(phi["needs"][0], "z");
/// # Ok::<(), String>(())
/// ```
pub fn summary(pairs: &Pairs) -> Outcome {
    let flow = Flow::from_name(required(pairs, "flow", "heap")?).map_err(fail)?;
    let given = settings(pairs, &["flow"])?.given_inputs();
    let rows: Vec<Value> = api::quantities()
        .into_iter()
        .filter(|q| q.flow == flow.name())
        .map(|q| {
            let base = json!({"quantity": q.name, "unit": q.unit, "summary": q.summary});
            let needs: Vec<&str> = q
                .inputs
                .iter()
                .copied()
                .filter(|&i| is_input(i).is_none_or(|i| given.get(i).is_none()))
                .collect();
            if !needs.is_empty() {
                return json!({"quantity": q.name, "unit": q.unit, "summary": q.summary, "needs": needs});
            }
            // The quantity's own inputs only (any other would be refused as unused).
            let own: Vec<(String, String)> = pairs
                .iter()
                .filter(|(k, _)| k != "flow" && is_input(k).is_none_or(|i| q.inputs.contains(&i.name())))
                .cloned()
                .collect();
            let outcome =
                settings(&own, &[]).and_then(|s| api::eval(q.name, &s).map_err(fail)).and_then(to_json);
            match outcome {
                Ok(mut row) => {
                    row["summary"] = json!(q.summary);
                    row
                }
                Err(error) => {
                    let mut row = base;
                    row["error"] = json!(error);
                    row
                }
            }
        })
        .collect();
    Ok(json!({"flow": flow.name(), "quantities": rows}))
}

/// Where the page's slider of an input starts when the request does not give it: inside
/// the input's range at the default parameters (θ starts mid-range instead), and for NGF's
/// gravity shear where it shears (S/P = 0.5 > μs) with a creeping zone below.
fn start(flow: &str, input: crate::eval::Input) -> f64 {
    use crate::eval::Input::*;
    match (flow, input) {
        ("ngf-gravity", H) => return 20.0,
        ("ngf-gravity", S) => return 1.0,
        ("ngf-gravity", P) => return 2.0,
        _ => {}
    }
    match input {
        Theta => 25.0,
        Z => 1.0,
        H => 10.0,
        Vs => 0.0,
        Phi0 => 0.6,
        S => 0.9,
        P => 3.0,
        PhiW => 0.55,
        Q => 10.0,
        PhiTop => 0.52,
        InertialNumber => 0.1,
        HalfWidth => 2.5,
    }
}

/// `GET /api/ranges?flow=…`: [`api::ranges`] (each input's valid range at the parameters
/// given, θ in degrees, `null` for an infinite bound), each input with its CLI flag, its
/// description and the `value` the page shows (the one given, else a start inside the range).
///
/// ```
/// use granshear::serve::backend;
/// let pairs = |list: &[(&str, &str)]| list.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect::<Vec<_>>();
/// let r = backend::ranges(&pairs(&[("flow", "heap"), ("mu", "0.4")]))?;
/// let theta = &r["inputs"][0];
/// let (low, high, start) = (theta["low"].as_f64().unwrap(), theta["high"].as_f64().unwrap(), theta["value"].as_f64().unwrap());
/// assert!(low < start && start < high && (low - 0.4f64.atan().to_degrees()).abs() < 1e-12);
/// # Ok::<(), String>(())
/// ```
pub fn ranges(pairs: &Pairs) -> Outcome {
    let flow = Flow::from_name(required(pairs, "flow", "heap")?).map_err(fail)?;
    let settings = settings(pairs, &["flow"])?;
    let mut answer = to_json(api::ranges(flow.name(), &settings).map_err(fail)?)?;
    if let Some(rows) = answer.get_mut("inputs").and_then(Value::as_array_mut) {
        for row in rows {
            let Some(input) = row["name"].as_str().and_then(is_input) else { continue };
            let given = settings.input(input);
            let value = given.unwrap_or_else(|| match (row["low"].as_f64(), row["high"].as_f64()) {
                // Mid-range, to 0.01: a start value reads well in a permalink.
                (Some(low), Some(high)) if input == crate::eval::Input::Theta => {
                    (50.0 * (low + high)).round() / 100.0
                }
                _ => start(flow.name(), input),
            });
            row["flag"] = json!(input.spec().flag);
            row["description"] = json!(input.spec().description);
            row["value"] = json!(value);
            row["given"] = json!(given.is_some());
        }
    }
    Ok(answer)
}

/// `GET /api/verify?mu=…`: the object of `granshear verify --json`.
///
/// ```
/// use granshear::serve::backend;
/// let pairs = |list: &[(&str, &str)]| list.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect::<Vec<_>>();
/// let report = backend::verify(&pairs(&[("mu", "0.5")]))?;
/// assert_eq!(report["params"]["mu"], 0.5);
/// assert!(backend::verify(&pairs(&[("theta", "25")])).is_err()); // verify reads no input
/// # Ok::<(), String>(())
/// ```
pub fn verify(pairs: &Pairs) -> Outcome {
    to_json(api::verify(&settings(pairs, &[])?).map_err(fail)?)
}
