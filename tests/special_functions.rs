//! Accuracy of `granshear::special` against 50-digit mpmath reference values
//! (`tools/reference/special_functions.py` writes `tests/data/special_*.json`).
//!
//! Each test asserts the documented bound and prints the largest relative
//! error it measured, per function and per branch or range; see them with
//! `cargo test --test special_functions -- --nocapture`.

use granshear::special::double_double::{sin_cos, tan, DoubleDouble};
use granshear::special::polylog::{log_power_integral, polylog, polylog_over_x};
use granshear::special::zeta::zeta;
use serde::de::DeserializeOwned;
use serde::Deserialize;
use std::collections::BTreeMap;

/// Bound asserted for `polylog`, `polylog_over_x`, `log_power_integral`, `zeta`.
const F64_BOUND: f64 = 1e-15;
/// Bound asserted for the double-double `sin`, `cos`, `tan`.
const DD_BOUND: f64 = 1e-30;

fn load<T: DeserializeOwned>(name: &str) -> T {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The reference files store numbers as repr strings: `str::parse` rounds
/// correctly, serde_json's default float parser need not.
fn num(text: &str) -> f64 {
    text.parse().unwrap_or_else(|e| panic!("not a number: {text:?}: {e}"))
}

fn dd(pair: &[String; 2]) -> DoubleDouble {
    DoubleDouble { hi: num(&pair[0]), lo: num(&pair[1]) }
}

fn rel(got: f64, want: f64) -> f64 {
    if want == 0.0 {
        got.abs()
    } else {
        ((got - want) / want).abs()
    }
}

/// Largest relative error per label, with the inputs where it occurred.
#[derive(Default)]
struct Maxima(BTreeMap<String, (f64, String)>);

impl Maxima {
    fn record(&mut self, label: String, err: f64, at: String) {
        let entry = self.0.entry(label).or_insert((0.0, String::new()));
        if err.is_nan() || err > entry.0 {
            *entry = (err, at);
        }
    }

    /// Print all maxima and assert they are within `bound`.
    fn report(&self, title: &str, bound: f64) {
        println!("\n{title}: max relative error (bound {bound:e})");
        for (label, (err, at)) in &self.0 {
            println!("  {label:<50} {err:9.2e}   at {at}");
        }
        for (label, (err, at)) in &self.0 {
            assert!(*err <= bound, "{title} {label}: {err:e} at {at}");
        }
    }
}

/// Range label for x; the direct series covers x ≤ 0.69 for integer and
/// half-integer s and x ≤ 0.38 otherwise, the expansion about 1 the rest.
fn band(x: f64) -> &'static str {
    match x {
        x if x <= 0.0 => "x in [-1/2, 0]",
        x if x <= 0.3 => "x in (0, 0.3]",
        x if x <= 0.5 => "x in (0.3, 0.5]",
        x if x <= 0.7 => "x in (0.5, 0.7]",
        x if x <= 0.99 => "x in (0.7, 0.99]",
        _ => "x in (0.99, 1)",
    }
}

/// A reference file: the fixed grid of the brief (`points`, cross-checked by
/// an independent route in the generator) and seeded random cases (`random`).
#[derive(Deserialize)]
struct Reference<T> {
    points: Vec<T>,
    random: Vec<T>,
}

impl<T> Reference<T> {
    /// All cases, each tagged "grid" or "random".
    fn cases(&self) -> impl Iterator<Item = (&'static str, &T)> {
        let grid = self.points.iter().map(|p| ("grid", p));
        grid.chain(self.random.iter().map(|p| ("random", p)))
    }
}

#[derive(Deserialize)]
struct PolylogPoint {
    s: String,
    x: String,
    li: String,
    /// Only on the grid.
    li_over_x: Option<String>,
}

#[test]
fn polylog_matches_mpmath() {
    let data: Reference<PolylogPoint> = load("special_polylog.json");
    assert!(data.points.len() > 1000 && data.random.len() >= 1000);
    let mut by_band = Maxima::default();
    let mut by_order = Maxima::default();
    for (set, p) in data.cases() {
        let (s, x) = (num(&p.s), num(&p.x));
        let at = format!("s = {s}, x = {x:e}");
        let e = rel(polylog(s, x), num(&p.li));
        by_band.record(format!("{set:<6} polylog        {}", band(x)), e, at.clone());
        let mut e_both = e;
        if let Some(over) = &p.li_over_x {
            let e_over = rel(polylog_over_x(s, x), num(over));
            by_band.record(format!("{set:<6} polylog_over_x {}", band(x)), e_over, at.clone());
            e_both = e.max(e_over);
        }
        if set == "grid" {
            by_order.record(format!("polylog s = {s}"), e_both, at);
        }
    }
    by_band.report("polylog by range of x", F64_BOUND);
    by_order.report("polylog and polylog_over_x by order s", F64_BOUND);
}

#[derive(Deserialize)]
struct LogPowerPoint {
    a: String,
    x: String,
    value: String,
}

#[test]
fn log_power_integral_matches_quadrature() {
    let data: Reference<LogPowerPoint> = load("special_log_power_integral.json");
    let mut maxima = Maxima::default();
    for (set, p) in data.cases() {
        let (a, x) = (num(&p.a), num(&p.x));
        let e = rel(log_power_integral(a, x), num(&p.value));
        if set == "grid" {
            maxima.record(format!("grid   a = {a}"), e, format!("x = {x:e}"));
        }
        maxima.record(format!("{set:<6} all a, {}", band(x)), e, format!("a = {a}, x = {x:e}"));
    }
    maxima.report("log_power_integral", F64_BOUND);
}

#[derive(Deserialize)]
struct ZetaPoint {
    s: String,
    zeta: String,
}

#[test]
fn zeta_matches_mpmath() {
    let data: Reference<ZetaPoint> = load("special_zeta.json");
    let mut maxima = Maxima::default();
    let mut zeros = 0;
    for (set, p) in data.cases() {
        let (s, want) = (num(&p.s), num(&p.zeta));
        let got = zeta(s);
        if want == 0.0 {
            assert_eq!(got, 0.0, "ζ({s}) must vanish exactly");
            zeros += 1;
            continue;
        }
        let label = match s {
            s if s < -0.5 => "s in [-40, -1/2): functional equation",
            s if s < 0.5 => "s in [-1/2, 1/2): functional equation",
            s if s <= 1.5 => "s in [1/2, 3/2]: pole + Stieltjes",
            _ => "s in (3/2, 64]: Euler-Maclaurin",
        };
        maxima.record(format!("{set:<6} {label}"), rel(got, want), format!("s = {s}"));
    }
    assert_eq!(zeros, 20, "the grid holds the zeros -2, -4, …, -40");
    maxima.report("zeta", F64_BOUND);
}

#[derive(Deserialize)]
struct TrigPoint {
    x: String,
    sin: [String; 2],
    cos: [String; 2],
    tan: [String; 2],
}

#[derive(Deserialize)]
struct CancellationPoint {
    x: String,
    c: String,
    tan_minus_c: String,
}

#[derive(Deserialize)]
struct TanFile {
    points: Vec<TrigPoint>,
    cancellation: Vec<CancellationPoint>,
}

/// Relative error of a double-double against a double-double reference.
fn rel_dd(got: DoubleDouble, want: DoubleDouble) -> f64 {
    ((got - want).to_f64() / want.hi).abs()
}

#[test]
fn sin_cos_tan_match_mpmath_to_double_double() {
    let data: TanFile = load("special_tan.json");
    assert_eq!(data.points.len(), 100);
    let mut maxima = Maxima::default();
    for p in &data.points {
        let x = num(&p.x);
        let (s, c) = sin_cos(x);
        let range = if x <= std::f64::consts::FRAC_PI_4 {
            "x in (0, π/4]: series at x"
        } else {
            "x in (π/4, π/2): series at π/2 − x"
        };
        let at = format!("x = {x:e}");
        maxima.record(format!("sin {range}"), rel_dd(s, dd(&p.sin)), at.clone());
        maxima.record(format!("cos {range}"), rel_dd(c, dd(&p.cos)), at.clone());
        maxima.record(format!("tan {range}"), rel_dd(tan(x), dd(&p.tan)), at);
    }
    maxima.report("double-double sin, cos, tan", DD_BOUND);
}

#[test]
fn tan_minus_c_keeps_full_relative_precision() {
    let data: TanFile = load("special_tan.json");
    let mut maxima = Maxima::default();
    let mut plain = Maxima::default();
    for p in &data.cancellation {
        let (x, c, want) = (num(&p.x), num(&p.c), num(&p.tan_minus_c));
        let at = format!("x = {x:e}, tan x − c = {want:e}");
        maxima.record("(tan(x) − c).to_f64()".into(), rel((tan(x) - c).to_f64(), want), at.clone());
        plain.record("x.tan() − c in f64".into(), rel(x.tan() - c, want), at);
    }
    maxima.report("tan θ − c near tan θ = c", F64_BOUND);
    // For contrast only (not asserted): plain f64 loses most digits here.
    plain.report("tan θ − c near tan θ = c, f64 for contrast", f64::INFINITY);
}

#[test]
fn out_of_domain_is_nan() {
    for (s, x) in [
        (0.49, 0.3),
        (1.5, 1.0),
        (1.5, -0.51),
        (1.0, 1.0),
        (f64::NAN, 0.3),
        (1.5, f64::NAN),
        (f64::INFINITY, 0.3),
    ] {
        assert!(polylog(s, x).is_nan(), "Li_{s}({x})");
        assert!(polylog_over_x(s, x).is_nan(), "Li_{s}({x})/x");
    }
    assert!(log_power_integral(-0.51, 0.3).is_nan());
    assert!(log_power_integral(0.5, 1.0).is_nan());
    assert!(zeta(1.0).is_nan());
    assert!(zeta(f64::NAN).is_nan());
}

#[test]
fn limits_at_zero() {
    for s in [0.5, 1.0, 1.5, 2.5, 3.7] {
        assert_eq!(polylog(s, 0.0), 0.0);
        assert_eq!(polylog_over_x(s, 0.0), 1.0);
    }
}

#[derive(Deserialize)]
struct ErrorFunctionCase {
    function: String,
    x: String,
    value: String,
}

#[derive(Deserialize)]
struct ErrorFunctionFile {
    cases: Vec<ErrorFunctionCase>,
}

/// Range label for the error functions: each branch and both sides of each switch.
fn error_function_band(x: f64) -> &'static str {
    match x.abs() {
        y if y < 0.5 => "|x| < 0.5",
        y if y < 10.0 => "|x| in [0.5, 10)",
        y if y < 26.0 => "|x| in [10, 26)",
        _ => "|x| >= 26",
    }
}

#[test]
fn error_functions_match_mpmath() {
    use granshear::special::error_function::{dawson, erf, erfc, erfcx};
    let data: ErrorFunctionFile = load("special_error_function.json");
    assert!(data.cases.len() > 1000);
    let mut maxima = Maxima::default();
    for case in &data.cases {
        let (x, want) = (num(&case.x), num(&case.value));
        let got = match case.function.as_str() {
            "erf" => erf(x),
            "erfc" => erfc(x),
            "erfcx" => erfcx(x),
            "dawson" => dawson(x),
            other => panic!("unknown function {other}"),
        };
        let label = format!("{:<7} {}", case.function, error_function_band(x));
        maxima.record(label, rel(got, want), format!("x = {x:e}"));
    }
    maxima.report("error functions", F64_BOUND);
}

#[test]
fn error_functions_edges() {
    use granshear::special::error_function::{dawson, erfcx};
    assert!(dawson(f64::NAN).is_nan() && erfcx(f64::NAN).is_nan());
    assert_eq!(erfcx(f64::INFINITY), 0.0);
    assert_eq!(erfcx(-30.0), f64::INFINITY); // 2e^{900} overflows: an infinity, not NaN
    assert_eq!(dawson(f64::INFINITY), 0.0);
    assert_eq!(dawson(-0.0).to_bits(), (-0.0f64).to_bits());
}
