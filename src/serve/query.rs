//! The query string of an API request, read into the model's parameters and inputs.
//!
//! Why: every endpoint takes the same keys, the code names of the JSON `inputs` and
//! `params` (`theta`, `phi_w`, `mu_s`, …), plus `closure`, `mu_loose` and `method` as the
//! CLI's flags; they are read here once. What: [`Setup`], the parsed request, and
//! [`setup`], which refuses an unknown key, a key given twice and a value that is not a
//! number, each with a one-line message. Tested by the unit tests below and through the
//! API in `tests/serve.rs`.

use crate::eval::{Input, Inputs, Method, Unit};
use crate::model::inputs::{MU_I_PARAMETERS, PARAMETERS};
use crate::model::mu_i::MuIParams;
use crate::Params;

/// A request's query: its key–value pairs in the order given.
pub type Pairs = [(String, String)];

/// A request read into the model's terms; the parameters not given keep their defaults.
#[derive(Debug, Clone, Default)]
pub struct Setup {
    /// The paper's parameters (defaults with the overrides given; not yet validated).
    pub params: Params,
    /// The μ(I) parameters (defaults with the overrides given; not yet validated).
    pub mu_i: MuIParams,
    /// The code names of the paper's parameters given, in the table's order.
    pub paper_given: Vec<&'static str>,
    /// The code names of the μ(I) parameters given, in the table's order.
    pub mu_i_given: Vec<&'static str>,
    /// The inputs given, in CLI units (θ in degrees).
    pub inputs: Inputs,
    /// `closure`: `paper` or `linear-friction`, if given.
    pub closure: Option<Closure>,
    /// `mu_loose`, μ(φm) of the linear-friction closure, if given.
    pub mu_loose: Option<f64>,
    /// `method` (default analytic).
    pub method: Method,
    /// The endpoint's own keys (`quantity`, `flow`, `points`, …) as given.
    pub extra: Vec<(&'static str, String)>,
}

/// The closure key's two values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Closure {
    /// The paper's closure (eq. eq:FmuT).
    Paper,
    /// μ linear from `mu_loose` at φm to `mu` at φM.
    LinearFriction,
}

impl Setup {
    /// The endpoint key `name`, if given.
    pub fn extra(&self, name: &str) -> Option<&str> {
        self.extra.iter().find(|(k, _)| *k == name).map(|(_, v)| v.as_str())
    }

    /// The inputs as the library takes them: θ in radians.
    pub fn library_inputs(&self) -> Inputs {
        let mut inputs = self.inputs;
        for (input, value) in self.inputs.given() {
            if input.spec().unit == Unit::Angle {
                inputs.set(input, value.to_radians());
            }
        }
        inputs
    }

    /// The closure chosen, as the library's options take it: `None` for the paper's,
    /// `Some(μ(φm))` for the linear-friction one (the CLI's `--closure`/`--mu-loose` rule).
    pub fn chosen_closure(&self) -> Result<Option<f64>, String> {
        match (self.closure, self.mu_loose) {
            (None | Some(Closure::LinearFriction), Some(mu_loose)) => Ok(Some(mu_loose)),
            (None | Some(Closure::Paper), None) => Ok(None),
            (Some(Closure::Paper), Some(_)) => {
                Err("mu_loose is a parameter of closure=linear-friction, not of the paper's closure"
                    .to_string())
            }
            (Some(Closure::LinearFriction), None) => {
                Err("closure=linear-friction needs mu_loose, its μ(φm)".to_string())
            }
        }
    }
}

/// `text` as a number, or the message naming `key`.
pub fn number(key: &str, text: &str) -> Result<f64, String> {
    text.trim().parse::<f64>().map_err(|_| format!("invalid value '{}' for {key}: not a number", short(text)))
}

/// At most 40 characters of a user's text, for a message.
fn short(text: &str) -> String {
    let cut: String = text.chars().take(40).collect();
    if cut.len() < text.len() {
        format!("{cut}…")
    } else {
        cut
    }
}

/// Reads `pairs`: parameters, inputs, `closure`, `mu_loose`, `method`, and the endpoint's
/// own keys `extras`; anything else, a repeated key, or a value that is not a number is refused.
///
/// ```
/// use granshear::serve::query::setup;
/// let pairs = [("theta".to_string(), "25".to_string()), ("mu".to_string(), "0.4".to_string())];
/// let s = setup(&pairs, &[])?;
/// assert_eq!((s.inputs.theta, s.params.mu, s.paper_given.clone()), (Some(25.0), 0.4, vec!["mu"]));
/// assert!(setup(&[("tehta".to_string(), "1".to_string())], &[]).is_err());
/// # Ok::<(), String>(())
/// ```
pub fn setup(pairs: &Pairs, extras: &[&'static str]) -> Result<Setup, String> {
    let mut s = Setup::default();
    let mut seen: Vec<&str> = Vec::new();
    for (key, value) in pairs {
        if seen.contains(&key.as_str()) {
            return Err(format!("{} is given twice", short(key)));
        }
        seen.push(key);
        if let Some(&name) = extras.iter().find(|&&e| e == key) {
            s.extra.push((name, value.clone()));
        } else if let Some(spec) = PARAMETERS.iter().find(|p| p.name == key) {
            (spec.set)(&mut s.params, number(key, value)?);
            s.paper_given.push(spec.name);
        } else if let Some(spec) = MU_I_PARAMETERS.iter().find(|p| p.name == key) {
            (spec.set)(&mut s.mu_i, number(key, value)?);
            s.mu_i_given.push(spec.name);
        } else if let Some(input) = Input::from_name(key) {
            s.inputs.set(input, number(key, value)?);
        } else if key == "closure" {
            s.closure = Some(match value.as_str() {
                "paper" => Closure::Paper,
                "linear-friction" => Closure::LinearFriction,
                other => {
                    return Err(format!(
                        "invalid value '{}' for closure: paper or linear-friction",
                        short(other)
                    ))
                }
            });
        } else if key == "mu_loose" {
            s.mu_loose = Some(number(key, value)?);
        } else if key == "method" {
            s.method = match value.as_str() {
                "analytic" => Method::Analytic,
                "numeric" => Method::Numeric,
                other => {
                    return Err(format!("invalid value '{}' for method: analytic or numeric", short(other)))
                }
            };
        } else {
            return Err(unknown_key(key, extras));
        }
    }
    let order = |table: &[&str], given: &mut Vec<&'static str>| {
        given.sort_by_key(|name| table.iter().position(|t| t == name));
    };
    order(&PARAMETERS.iter().map(|p| p.name).collect::<Vec<_>>(), &mut s.paper_given);
    order(&MU_I_PARAMETERS.iter().map(|p| p.name).collect::<Vec<_>>(), &mut s.mu_i_given);
    Ok(s)
}

/// The message of a key no endpoint reads.
fn unknown_key(key: &str, extras: &[&str]) -> String {
    let own = if extras.is_empty() { String::new() } else { format!("{}, ", extras.join(", ")) };
    format!(
        "unknown key `{}`; this endpoint reads {own}the inputs, the parameters, closure, mu_loose and method",
        short(key)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
    }

    #[test]
    fn bad_keys_and_values_are_named() {
        let e = setup(&pairs(&[("theta", "abc")]), &[]).unwrap_err();
        assert_eq!(e, "invalid value 'abc' for theta: not a number");
        let e = setup(&pairs(&[("theta", "1"), ("theta", "2")]), &[]).unwrap_err();
        assert!(e.contains("twice"), "{e}");
        let e = setup(&pairs(&[("closure", "cubic")]), &[]).unwrap_err();
        assert!(e.contains("paper or linear-friction"), "{e}");
        let e = setup(&pairs(&[("flow", "heap")]), &[]).unwrap_err();
        assert!(e.starts_with("unknown key `flow`"), "{e}");
        assert!(setup(&pairs(&[("flow", "heap")]), &["flow"]).is_ok());
    }

    #[test]
    fn closure_follows_the_cli_rule() {
        let s = setup(&pairs(&[("mu_loose", "0.3")]), &[]).unwrap();
        assert_eq!(s.chosen_closure(), Ok(Some(0.3)));
        let s = setup(&pairs(&[("closure", "linear-friction")]), &[]).unwrap();
        assert!(s.chosen_closure().is_err());
        let s = setup(&pairs(&[("closure", "paper"), ("mu_loose", "0.3")]), &[]).unwrap();
        assert!(s.chosen_closure().is_err());
    }

    #[test]
    fn angles_go_to_radians() {
        let s = setup(&pairs(&[("theta", "30"), ("h", "5")]), &[]).unwrap();
        let lib = s.library_inputs();
        assert!((lib.theta.unwrap() - 30f64.to_radians()).abs() < 1e-15);
        assert_eq!(lib.h, Some(5.0));
    }
}
