//! `granshear serve`'s API answers what the CLI prints: the same JSON objects for eval and
//! profile, the same one-line messages (as 400s) for bad input, and the figure and tables
//! the page shows. The server runs in-process on a free loopback port.

mod http;

use http::{server, server_with, Client, Response};
use serde_json::Value;
use std::process::Command;

fn get(path: &str) -> Response {
    Client::connect(server()).get(path)
}

/// The CLI's stdout (on success) or its one-line message without `granshear: ` (exit 2).
fn cli(args: &[&str]) -> Result<String, String> {
    let out = Command::new(env!("CARGO_BIN_EXE_granshear")).args(args).output().expect("the binary runs");
    if out.status.success() {
        Ok(String::from_utf8(out.stdout).unwrap())
    } else {
        assert_eq!(out.status.code(), Some(2), "{out:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        Err(err.trim().trim_start_matches("granshear: ").to_string())
    }
}

fn parse(text: &str) -> Value {
    serde_json::from_str(text).unwrap()
}

#[test]
fn eval_is_the_cli_json() {
    let cases: &[(&str, &[&str])] = &[
        ("/api/eval?quantity=heap-flux&theta=25", &["eval", "heap-flux", "--theta", "25", "--json"]),
        (
            "/api/eval?quantity=heap-flux&theta=25&mu=0.4&dilatancy=3",
            &["eval", "heap-flux", "--theta", "25", "--mu", "0.4", "--dilatancy", "3", "--json"],
        ),
        (
            "/api/eval?quantity=heap-flux&theta=25&method=numeric&mu_loose=0.3",
            &["eval", "heap-flux", "--theta", "25", "--method", "numeric", "--mu-loose", "0.3", "--json"],
        ),
        (
            "/api/eval?quantity=chute-layer-width&p=3&phi_w=0.55",
            &["eval", "chute-layer-width", "--p", "3", "--phi-w", "0.55", "--json"],
        ),
        (
            "/api/eval?quantity=mui-plate-flux&theta=25&h=10&mu_s=0.4",
            &["eval", "mui-plate-flux", "--theta", "25", "--h", "10", "--mu-s", "0.4", "--json"],
        ),
    ];
    for (path, args) in cases {
        let r = get(path);
        assert_eq!(r.status, 200, "{path}: {}", r.body);
        assert_eq!(r.json(), parse(&cli(args).unwrap()), "{path}");
    }
}

#[test]
fn profile_is_the_cli_json_and_csv() {
    let cases: &[(&str, &[&str])] = &[
        ("flow=heap&theta=26&points=200", &["heap", "--theta", "26", "--points", "200"]),
        (
            "flow=heap&theta=26&depth=3&points=50",
            &["heap", "--theta", "26", "--depth", "3", "--points", "50"],
        ),
        (
            "flow=plate&theta=25&h=10&vs=0.1&mu=0.4",
            &["plate", "--theta", "25", "--h", "10", "--vs", "0.1", "--mu", "0.4"],
        ),
        (
            "flow=chute&p=3&phi_w=0.55&mu_loose=0.3",
            &["chute", "--p", "3", "--phi-w", "0.55", "--mu-loose", "0.3"],
        ),
        ("flow=gravity&h=60&phi0=0.6&s=0.9", &["gravity", "--h", "60", "--phi0", "0.6", "--s", "0.9"]),
        ("flow=mui-chute&p=3&half_width=2.5", &["mui-chute", "--p", "3", "--half-width", "2.5"]),
    ];
    for (query, args) in cases {
        let json = get(&format!("/api/profile?{query}"));
        assert_eq!(json.status, 200, "{query}: {}", json.body);
        let mut cli_args = vec!["profile"];
        cli_args.extend_from_slice(args);
        let csv = cli(&cli_args).unwrap();
        cli_args.extend_from_slice(&["--format", "json"]);
        assert_eq!(json.json(), parse(&cli(&cli_args).unwrap()), "{query}");
        let served_csv = get(&format!("/api/profile?{query}&format=csv"));
        assert_eq!(served_csv.header("content-type"), Some("text/csv; charset=utf-8"));
        assert_eq!(served_csv.body.trim_end(), csv.trim_end(), "{query}");
    }
}

/// Each bad request is a 400 whose message is the CLI's line for the same request.
#[test]
fn bad_input_is_a_400_with_the_cli_message() {
    let cases: &[(&str, &[&str])] = &[
        ("/api/eval?quantity=heap-flux&theta=40", &["eval", "heap-flux", "--theta", "40"]),
        ("/api/eval?quantity=heap-flx&theta=25", &["eval", "heap-flx", "--theta", "25"]),
        ("/api/eval?quantity=heap-flux&theta=25&h=3", &["eval", "heap-flux", "--theta", "25", "--h", "3"]),
        (
            "/api/eval?quantity=heap-flux&theta=25&mu_s=0.3",
            &["eval", "heap-flux", "--theta", "25", "--mu-s", "0.3"],
        ),
        ("/api/eval?quantity=heap-flux", &["eval", "heap-flux"]),
        (
            "/api/eval?quantity=heap-flux&theta=25&phi_m=0.7",
            &["eval", "heap-flux", "--theta", "25", "--phi-m", "0.7"],
        ),
        (
            "/api/profile?flow=plate&theta=25&h=-1&vs=0",
            &["profile", "plate", "--theta", "25", "--h", "-1", "--vs", "0"],
        ),
        (
            "/api/profile?flow=plate&theta=25&h=3&vs=0&depth=2",
            &["profile", "plate", "--theta", "25", "--h", "3", "--vs", "0", "--depth", "2"],
        ),
        ("/api/profile?flow=heap&theta=25&points=1", &["profile", "heap", "--theta", "25", "--points", "1"]),
    ];
    for (path, args) in cases {
        let r = get(path);
        assert_eq!(r.status, 400, "{path}: {}", r.body);
        let served = r.json()["error"].as_str().unwrap().to_string();
        assert_eq!(Err(served), cli(args), "{path}");
    }
}

#[test]
fn the_explorers_own_refusals_are_400s_that_name_the_key() {
    for (path, names) in [
        ("/api/eval?quantity=heap-flux&theta=abc", "theta"),
        ("/api/eval?quantity=heap-flux&theta=", "theta"),
        ("/api/eval?quantity=heap-flux&tehta=25", "tehta"),
        ("/api/eval?quantity=heap-flux&theta=25&theta=26", "theta"),
        ("/api/profile?flow=heap&theta=25&points=20000", "points"),
        ("/api/profile?flow=heap&theta=25&points=many", "points"),
        ("/api/profile?flow=heap&theta=25&format=xml", "format"),
        ("/api/figure?flow=heap&theta=25&overlay=ngf", "overlay"),
        ("/api/verify?theta=25", "verify"),
        ("/api/eval?quantity=heap-flux&theta=25&closure=cubic", "closure"),
        ("/api/nothing", "/api/"),
    ] {
        let r = get(path);
        assert_eq!(r.status, 400, "{path}: {}", r.body);
        let message = r.json()["error"].as_str().unwrap().to_string();
        assert!(message.contains(names), "{path}: {message}");
        assert_eq!(message.lines().count(), 1);
    }
}

#[test]
fn ranges_follow_the_parameters() {
    let r = get("/api/ranges?flow=heap&mu=0.4");
    assert_eq!(r.status, 200, "{}", r.body);
    let theta = &r.json()["inputs"][0];
    assert_eq!(theta["name"], "theta");
    let (low, high) = (theta["low"].as_f64().unwrap(), theta["high"].as_f64().unwrap());
    // tan θmin = μ, tan θmax = μ + μT/μN (eq. tan): the CLI's theta-min and theta-max.
    let min: f64 = cli(&["eval", "theta-min", "--mu", "0.4"]).unwrap().trim().parse().unwrap();
    let max: f64 = cli(&["eval", "theta-max", "--mu", "0.4"]).unwrap().trim().parse().unwrap();
    assert!((low - min).abs() < 1e-12 && (high - max).abs() < 1e-12, "{theta}");
    assert!(low < theta["value"].as_f64().unwrap() && theta["value"].as_f64().unwrap() < high);
    // φw's upper bound is φ*, P = F(φ*): it moves with P.
    let at = |p: f64| {
        let r = get(&format!("/api/ranges?flow=chute&p={p}"));
        r.json()["inputs"][1]["high"].as_f64().unwrap()
    };
    let phi_star: f64 = cli(&["eval", "chute-phi-star", "--p", "5"]).unwrap().trim().parse().unwrap();
    assert!((at(5.0) - phi_star).abs() < 1e-12 && at(2.0) < at(5.0));
}

#[test]
fn summary_rows_are_eval_outcomes() {
    let r = get("/api/summary?flow=heap&theta=25&mu=0.4");
    assert_eq!(r.status, 200, "{}", r.body);
    let rows = r.json()["quantities"].as_array().unwrap().clone();
    let flux = rows.iter().find(|q| q["quantity"] == "heap-flux").expect("heap-flux");
    let cli_flux = parse(&cli(&["eval", "heap-flux", "--theta", "25", "--mu", "0.4", "--json"]).unwrap());
    assert_eq!(flux["value"], cli_flux["value"]);
    let phi = rows.iter().find(|q| q["quantity"] == "heap-phi").expect("heap-phi");
    assert_eq!(phi["needs"], serde_json::json!(["z"]));
}

#[test]
fn verify_and_quantities_are_the_cli_json() {
    let r = get("/api/verify?mu=0.4");
    assert_eq!(r.status, 200, "{}", r.body);
    // verify exits 0 here: every check expected to hold holds at μ = 0.4.
    assert_eq!(r.json(), parse(&cli(&["verify", "--mu", "0.4", "--json"]).unwrap()));
    let q = get("/api/quantities");
    assert_eq!(q.json(), parse(&cli(&["quantities", "--json"]).unwrap()));
}

#[test]
fn figure_draws_the_profile_and_says_why_an_overlay_is_missing() {
    let r = get("/api/figure?flow=plate&theta=25&h=10&vs=0&overlay=mui&points=100");
    assert_eq!(r.status, 200, "{}", r.body);
    assert_eq!(r.header("content-type"), Some("image/svg+xml"));
    assert!(r.body.starts_with("<svg") && r.body.contains("μ(I)") && r.body.contains("JLL 2004"));
    assert!(r.header("x-granshear-note").unwrap().contains("mui-plate"));
    let heap = get("/api/figure?flow=heap&theta=25&overlay=mui");
    assert_eq!(heap.status, 200);
    assert!(!heap.body.contains("μ(I)"));
    assert!(heap.header("x-granshear-note").unwrap().contains("heap"));
    let other = get("/api/figure?flow=heap&theta=27");
    assert_ne!(heap.body, other.body, "the figure follows θ");
}

#[test]
fn the_page_and_the_flow_list_come_from_the_binary_and_the_registry() {
    let page = get("/");
    assert_eq!(page.status, 200);
    assert!(page.body.contains("<script src=\"/app.js\">") && !page.body.contains("http"));
    assert!(get("/app.js").body.contains("/api/figure"));
    let flows = get("/api/flows").json();
    let names: Vec<&str> =
        flows["flows"].as_array().unwrap().iter().map(|f| f["name"].as_str().unwrap()).collect();
    let registry: Vec<&str> = granshear::report::profile::Flow::all().map(|f| f.name()).collect();
    assert_eq!(names, registry);
}

/// A request that outlasts its time limit is answered, with a 503 and a message, not left
/// hanging; the server keeps answering afterwards.
#[test]
fn a_request_past_its_time_limit_is_a_503_not_a_hang() {
    let limits = granshear::serve::Limits { solvers: 1, timeout: std::time::Duration::from_micros(1) };
    let mut client = Client::connect(server_with(limits));
    let r = client.get("/api/profile?flow=heap&theta=25&points=10000");
    assert_eq!(r.status, 503, "{}", r.body);
    assert!(r.json()["error"].as_str().unwrap().contains("took longer than"), "{}", r.body);
    assert_eq!(client.get("/api/flows").status, 200);
}
