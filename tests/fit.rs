//! `granshear fit`: recovery of known parameters from synthetic data (exact and noisy),
//! standard errors against a Monte-Carlo spread, and every error path.
//!
//! Synthetic data come from granshear's own model at chosen "true" parameters, plus
//! Gaussian noise from a seeded generator (splitmix64 + Box–Muller, below), so every run
//! draws the same numbers.

use granshear::eval::Inputs;
use granshear::fit::data::Dataset;
use granshear::fit::quantity::{ModelChoice, ProfileColumn, ProfileFit, QuantityFit};
use granshear::fit::result::FitResult;
use granshear::fit::solver::fit;
use granshear::{Error, Params};

/// splitmix64 (Steele, Lea & Flood 2014) with Box–Muller normals.
struct Normal(u64);

impl Normal {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // 53 random bits in (0, 1).
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn sample(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}

/// A closed-form quantity case: swept column(s), their rows, fixed inputs, free names,
/// the true values of the free names, the noise σ relative to the value scale.
struct Case {
    quantity: &'static str,
    columns: Vec<&'static str>,
    rows: Vec<Vec<f64>>,
    inputs: Inputs,
    free: Vec<&'static str>,
    truth: Vec<f64>,
    noise: f64,
    with_sigma: bool,
}

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| a + (b - a) * i as f64 / (n - 1) as f64).collect()
}

fn column(values: Vec<f64>) -> Vec<Vec<f64>> {
    values.into_iter().map(|v| vec![v]).collect()
}

fn problem(case: &Case, values: Vec<f64>, sigma: Option<Vec<f64>>) -> QuantityFit {
    let data = Dataset::new(
        case.columns.iter().map(|c| c.to_string()).collect(),
        case.rows.clone(),
        values,
        sigma,
        "synthetic",
    )
    .unwrap();
    QuantityFit::new(case.quantity, data, &case.free, Params::default(), case.inputs, ModelChoice::default())
        .unwrap()
}

fn exact_values(case: &Case) -> Vec<f64> {
    let shape = problem(case, vec![0.0; case.rows.len()], None);
    shape.model_values(&case.truth).unwrap()
}

/// Noisy data: value + σ·scale·N(0, 1), σ·scale the same for every point.
fn noisy(case: &Case, exact: &[f64], rng: &mut Normal) -> (Vec<f64>, Option<Vec<f64>>) {
    let scale = exact.iter().map(|v| v.abs()).sum::<f64>() / exact.len() as f64;
    let sd = case.noise * scale;
    let values = exact.iter().map(|v| v + sd * rng.sample()).collect();
    (values, case.with_sigma.then(|| vec![sd; exact.len()]))
}

fn fit_case(case: &Case, values: Vec<f64>, sigma: Option<Vec<f64>>) -> FitResult {
    let p = problem(case, values, sigma);
    let start = p.start(&[]).unwrap();
    fit(&p, &start).unwrap_or_else(|e| panic!("{}: {e}", case.quantity))
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            quantity: "heap-flux",
            columns: vec!["theta"],
            rows: column(linspace(deg(22.0), deg(29.0), 30)),
            inputs: Inputs::default(),
            free: vec!["mu", "dilatancy"],
            truth: vec![0.38, 4.5],
            noise: 0.02,
            with_sigma: true,
        },
        Case {
            quantity: "heap-thickness",
            columns: vec!["theta"],
            rows: column(linspace(deg(21.0), deg(29.0), 25)),
            inputs: Inputs::default(),
            free: vec!["f0", "dilatancy"],
            truth: vec![1.4, 4.2],
            noise: 0.02,
            with_sigma: false,
        },
        Case {
            quantity: "plane-friction",
            columns: vec!["s"],
            rows: column(linspace(0.5, 3.0, 30)),
            inputs: Inputs { phi0: Some(0.6), ..Inputs::default() },
            free: vec!["mu", "dilatancy"],
            truth: vec![0.3, 5.0],
            noise: 0.01,
            with_sigma: false,
        },
        Case {
            quantity: "chute-phi",
            columns: vec!["z"],
            rows: column(linspace(0.0, 2.0, 40)),
            inputs: Inputs { p: Some(3.0), ..Inputs::default() },
            free: vec!["f0", "mu", "dilatancy"],
            truth: vec![1.2, 0.4, 5.0],
            noise: 0.002,
            with_sigma: true,
        },
        Case {
            quantity: "gravity-static-phi",
            columns: vec!["z"],
            rows: column(linspace(0.0, 10.0, 30)),
            inputs: Inputs { phi0: Some(0.52), ..Inputs::default() },
            free: vec!["f0"],
            truth: vec![0.8],
            noise: 0.002,
            with_sigma: false,
        },
        Case {
            quantity: "heap-phi",
            columns: vec!["theta", "z"],
            rows: linspace(deg(22.0), deg(28.0), 4)
                .into_iter()
                .flat_map(|t| linspace(0.0, 8.0, 12).into_iter().map(move |z| vec![t, z]))
                .collect(),
            inputs: Inputs::default(),
            // μ fixed: φ(z) reads F0, μ, μN/μT only through L(θ), whose inverse is linear
            // in tanθ (eq. ltetha), so two of the three are determined.
            free: vec!["phi_m", "phi_max", "f0", "dilatancy"],
            truth: vec![0.51, 0.64, 1.1, 4.9],
            noise: 0.001,
            with_sigma: false,
        },
    ]
}

fn relative(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn exact_data_recover_the_parameters_to_1e_8() {
    for case in cases() {
        let result = fit_case(&case, exact_values(&case), None);
        for ((name, got), want) in result.names.iter().zip(&result.values).zip(&case.truth) {
            assert!(relative(*got, *want) <= 1e-8, "{} {name}: {got} vs {want}", case.quantity);
        }
    }
}

#[test]
fn noisy_data_recover_the_parameters_within_3_standard_errors() {
    let mut rng = Normal(20261216);
    for case in cases() {
        let exact = exact_values(&case);
        let (values, sigma) = noisy(&case, &exact, &mut rng);
        let result = fit_case(&case, values, sigma);
        for i in 0..case.truth.len() {
            let (got, se, want) = (result.values[i], result.standard_errors[i], case.truth[i]);
            assert!(se > 0.0 && se.is_finite(), "{} {}: se {se}", case.quantity, result.names[i]);
            assert!(
                (got - want).abs() <= 3.0 * se,
                "{} {}: {got} ± {se} vs {want}",
                case.quantity,
                result.names[i]
            );
        }
        assert_eq!(result.dof, exact.len() - case.truth.len());
        assert!(result.correlation[(0, 0)] == 1.0 || (result.correlation[(0, 0)] - 1.0).abs() < 1e-12);
    }
}

/// The standard errors of one fit against the spread of the best fits over 200 replicas.
fn monte_carlo(case: &Case, seed: u64) {
    let exact = exact_values(case);
    let mut rng = Normal(seed);
    let replicas = 200;
    let n = case.truth.len();
    let mut fits: Vec<Vec<f64>> = Vec::with_capacity(replicas);
    let mut errors = vec![0.0; n];
    for _ in 0..replicas {
        let (values, sigma) = noisy(case, &exact, &mut rng);
        let result = fit_case(case, values, sigma);
        for (e, se) in errors.iter_mut().zip(&result.standard_errors) {
            *e += se / replicas as f64;
        }
        fits.push(result.values);
    }
    for k in 0..n {
        let mean = fits.iter().map(|f| f[k]).sum::<f64>() / replicas as f64;
        let spread = (fits.iter().map(|f| (f[k] - mean).powi(2)).sum::<f64>() / (replicas - 1) as f64).sqrt();
        assert!(
            relative(errors[k], spread) <= 0.3,
            "{} {}: mean standard error {} vs Monte-Carlo spread {spread}",
            case.quantity,
            case.free[k],
            errors[k]
        );
    }
}

#[test]
fn standard_errors_match_the_monte_carlo_spread() {
    let all = cases();
    monte_carlo(&all[0], 1); // heap-flux, σ given
    monte_carlo(&all[1], 2); // heap-thickness, σ from the scatter
    monte_carlo(&all[4], 3); // gravity-static-phi, one parameter
}

fn heap_profile(values: Vec<f64>, free: &[&str]) -> ProfileFit {
    let z = linspace(0.0, 6.0, 31);
    let data = Dataset::new(vec!["z".into()], column(z), values, None, "synthetic").unwrap();
    let inputs = Inputs { theta: Some(deg(25.0)), ..Inputs::default() };
    ProfileFit::new(
        "heap",
        ProfileColumn::Velocity,
        data,
        free,
        Params::default(),
        inputs,
        ModelChoice::default(),
    )
    .unwrap()
}

#[test]
fn a_heap_velocity_profile_recovers_mu_and_mu_t0() {
    let truth = [0.37, 1.3];
    let exact = heap_profile(vec![0.0; 31], &["mu", "mu_t0"]).model_values(&truth).unwrap();
    let mut rng = Normal(7);
    let scale = exact[0];
    let values = exact.iter().map(|v| v + 0.01 * scale * rng.sample()).collect();
    let problem = heap_profile(values, &["mu", "mu_t0"]);
    let result = fit(&problem, &problem.start(&[]).unwrap()).unwrap();
    for (i, want) in truth.iter().enumerate() {
        let (got, se) = (result.values[i], result.standard_errors[i]);
        assert!((got - want).abs() <= 3.0 * se, "{}: {got} ± {se} vs {want}", result.names[i]);
    }
}

fn error_of(case: &Case, values: Vec<f64>) -> Error {
    let p = problem(case, values, None);
    fit(&p, &p.start(&[]).unwrap()).unwrap_err()
}

#[test]
fn unknown_quantity_and_parameter_are_refused() {
    let data =
        Dataset::new(vec!["theta".into()], column(vec![0.4, 0.42]), vec![1.0, 2.0], None, "x").unwrap();
    let new = |q: &str, free: &[&str]| {
        QuantityFit::new(q, data.clone(), free, Params::default(), Inputs::default(), ModelChoice::default())
    };
    assert!(matches!(new("heap-flx", &["mu"]), Err(Error::UnknownQuantity { .. })));
    assert!(
        matches!(new("heap-flux", &["mu_x"]), Err(Error::UnknownParameter { name, .. }) if name == "mu_x")
    );
    // An input the quantity does not read (heap-flux has no z).
    assert!(matches!(new("heap-flux", &["z"]), Err(Error::UnusedParameter { name, .. }) if name == "z"));
}

#[test]
fn a_parameter_the_quantity_does_not_read_is_refused() {
    // L(θ) = F0/(φM K) does not contain μT0 (eq. ltetha).
    let mut case = cases().remove(1);
    case.free = vec!["f0", "mu_t0"];
    case.truth = vec![1.4, 1.0];
    let err = error_of(&case, exact_values(&case));
    assert!(matches!(&err, Error::UnusedParameter { name, .. } if name == "mu_t0"), "{err}");
}

#[test]
fn fewer_points_than_parameters_are_refused() {
    let mut case = cases().remove(0);
    case.rows.truncate(2);
    let err = error_of(&case, exact_values(&case));
    assert!(matches!(err, Error::TooFewPoints { points: 2, free: 2, needed: 3 }), "{err}");
}

#[test]
fn non_finite_data_are_refused() {
    let csv = "theta,value\n0.40,1.0\n0.41,nan\n";
    let err = Dataset::from_csv_reader(csv.as_bytes(), "d.csv", &["theta"]).unwrap_err();
    assert!(matches!(&err, Error::Input { line: 3, message, .. } if message.contains("not finite")), "{err}");
    let err = Dataset::new(vec![], vec![vec![]], vec![1.0], Some(vec![0.0]), "x").unwrap_err();
    assert!(err.to_string().contains("sigma = 0 is not positive"));
    let err = Dataset::from_csv_reader("theta\n0.4\n".as_bytes(), "d.csv", &["theta"]).unwrap_err();
    assert!(err.to_string().contains("missing column `value`"));
}

#[test]
fn an_out_of_range_start_is_refused() {
    let case = cases().remove(1);
    let p = problem(&case, exact_values(&case), None);
    let start = p.start(&[("f0".to_string(), -1.0)]).unwrap();
    let err = fit(&p, &start).unwrap_err();
    assert!(matches!(err, Error::OutOfRange { name: "f0", .. }), "{err}");
}

#[test]
fn degenerate_parameters_are_named() {
    // V(0) ∝ F0^{3/2} μT0^{−1/2} (eq. vheap): only F0³/μT0 is determined.
    let case = Case {
        quantity: "heap-surface-velocity",
        columns: vec!["theta"],
        rows: column(linspace(deg(22.0), deg(29.0), 12)),
        inputs: Inputs::default(),
        free: vec!["f0", "mu_t0"],
        truth: vec![1.2, 0.9],
        noise: 0.0,
        with_sigma: false,
    };
    let err = error_of(&case, exact_values(&case));
    let Error::SingularFit { parameters, .. } = &err else { panic!("{err}") };
    let mut named = parameters.clone();
    named.sort();
    assert_eq!(named, ["f0", "mu_t0"]);
    // 1/L = φM(1 + μN/μT μ)/F0 − φM (μN/μT) tanθ/F0 is linear in tanθ: three parameters,
    // two combinations.
    let mut three = cases().remove(1);
    three.free = vec!["f0", "mu", "dilatancy"];
    three.truth = vec![1.4, 0.36, 4.2];
    assert!(matches!(error_of(&three, exact_values(&three)), Error::SingularFit { .. }));
}

#[test]
fn a_fit_driven_out_of_the_valid_range_is_reported() {
    // θmin below zero asks for μ = tan θmin < 0: μ runs to its bound 0.
    let data = Dataset::new(vec![], vec![vec![]; 3], vec![-0.10, -0.11, -0.12], None, "x").unwrap();
    let p = QuantityFit::new(
        "theta-min",
        data,
        &["mu"],
        Params::default(),
        Inputs::default(),
        ModelChoice::default(),
    )
    .unwrap();
    let err = fit(&p, &[0.3]).unwrap_err();
    assert!(matches!(&err, Error::FitOutOfRange { name, .. } if name == "mu"), "{err}");
}

/// A temporary folder that removes itself.
struct TempDir(std::path::PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!("granshear-fit-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn the_cli_fits_a_csv_and_prints_json() {
    let case = cases().remove(1); // heap-thickness: f0, dilatancy
    let exact = exact_values(&case);
    let mut rng = Normal(11);
    let (values, _) = noisy(&case, &exact, &mut rng);
    let dir = TempDir::new("cli");
    let csv: String = std::iter::once("theta,value\n".to_string())
        .chain(case.rows.iter().zip(&values).map(|(r, v)| format!("{},{v}\n", r[0].to_degrees())))
        .collect();
    let file = dir.0.join("thickness.csv");
    std::fs::write(&file, csv).unwrap();
    let svg = dir.0.join("fit.svg");
    let run = |extra: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_granshear"))
            .args(["fit", "heap-thickness", "--data"])
            .arg(&file)
            .args(extra)
            .output()
            .unwrap()
    };
    let out = run(&["--free", "f0,dilatancy", "--json", "--plot", svg.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["names"], serde_json::json!(["f0", "dilatancy"]));
    for (k, want) in case.truth.iter().enumerate() {
        let (got, se) = (json["values"][k].as_f64().unwrap(), json["standard_errors"][k].as_f64().unwrap());
        assert!((got - want).abs() <= 3.0 * se, "{got} ± {se} vs {want}");
    }
    assert_eq!(json["dof"], 23);
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    // A typed error: exit 2, nothing on stdout, no plot written.
    std::fs::remove_file(&svg).unwrap();
    let out = run(&["--free", "f0,mu_t0", "--plot", svg.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty() && !svg.exists());
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not depend on mu_t0"));
}

#[test]
fn the_inertial_friction_law_matches_plane_shear_and_is_recovered() {
    use granshear::analytic::plane::PlaneShear;
    use granshear::fit::inertial::{effective_friction, fit_inertial_friction};
    let truth = Params { mu: 0.38, dilatancy: 4.0, mu_t0: 0.8, ..Params::default() };
    // Independent route: plane shear at (φ0, S) gives P and γ̇; then I = γ̇/√P, μ_eff = S/P.
    for (phi0, s) in [(0.55, 2.0), (0.6, 5.0), (0.62, 3.0)] {
        let shear = PlaneShear::new(&truth, phi0, s).unwrap();
        let (pressure, rate) = (shear.pressure(), shear.shear_rate());
        let i = rate / pressure.sqrt();
        let mu = effective_friction(&truth, pressure / truth.f0, i).unwrap();
        assert!(relative(mu, s / pressure) < 1e-12, "{mu} vs {}", s / pressure);
    }
    let points: Vec<(f64, f64)> = [1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.2, 0.3, 0.4]
        .iter()
        .map(|&i| (i, effective_friction(&truth, 20.0, i).unwrap()))
        .collect();
    let result =
        fit_inertial_friction(&points, None, 20.0, &["mu", "dilatancy", "mu_t0"], &Params::default())
            .unwrap();
    for (got, want) in result.values.iter().zip([0.38, 4.0, 0.8]) {
        assert!(relative(*got, want) <= 1e-8, "{got} vs {want}");
    }
    let err = fit_inertial_friction(&points, None, 20.0, &["phi_m"], &Params::default()).unwrap_err();
    assert!(matches!(err, Error::UnusedParameter { .. }), "{err}");
}

/// A profile column a flow does not fill (μ(I) has no gap u = φM − φ) is refused by name
/// before any solve, not read as an empty column.
#[test]
fn a_profile_column_the_flow_does_not_fill_is_refused() {
    use granshear::fit::data::Dataset;
    use granshear::fit::quantity::{ModelChoice, ProfileColumn, ProfileFit};
    let data = Dataset::from_columns(
        vec![("z".into(), vec![0.0, 1.0, 2.0]), ("value".into(), vec![0.1, 0.1, 0.1])],
        "gap",
        &["z"],
    )
    .unwrap();
    let inputs = granshear::eval::Inputs { theta: Some(0.45), h: Some(2.0), ..Default::default() };
    let e = ProfileFit::new(
        "mui-plate",
        ProfileColumn::Gap,
        data,
        &["mu"],
        granshear::Params::default(),
        inputs,
        ModelChoice::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("mui-plate") && e.contains("gap") && e.contains("velocity"), "{e}");
}

#[test]
fn csv_errors_carry_the_files_own_line_with_the_header_counted() {
    use granshear::fit::data::Dataset;
    // Line 1 is the header; σ = 0 sits on line 4.
    let text = "theta,value,sigma\n24,1,0.1\n25,2,0.1\n26,3,0\n";
    let err = Dataset::from_csv_reader(text.as_bytes(), "s.csv", &["theta"]).unwrap_err().to_string();
    assert!(err.starts_with("s.csv:4: sigma = 0 is not positive"), "{err}");
    let err = Dataset::from_csv_reader("theta,value\n24,1\n25,nan\n".as_bytes(), "n.csv", &["theta"])
        .unwrap_err()
        .to_string();
    assert!(err.starts_with("n.csv:3: value = NaN is not finite"), "{err}");
    // Rows built in code name the row, and no `:0:` appears.
    let err = Dataset::new(vec!["z".into()], vec![vec![0.0]; 2], vec![1.0, f64::NAN], None, "data")
        .unwrap_err()
        .to_string();
    assert_eq!(err, "data: row 2: value = NaN is not finite");
}

#[test]
fn a_swept_input_out_of_range_names_the_data_line_or_label() {
    use granshear::fit::cli::{fit_labelled_columns, run, FitArgs};
    // θ = 40° lies above θmax = 29.8° at the defaults: on line 4 of the file (a comment
    // line counted), at index label 30 of a DataFrame, at row 2 of a dict of arrays.
    let dir = std::env::temp_dir().join(format!("granshear-fit-line-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("flux.csv");
    std::fs::write(&file, "theta,value\n22,1.0\n# a comment\n40,2.0\n24,3.0\n").unwrap();
    let args = FitArgs {
        quantity: Some("heap-flux".into()),
        data: file.clone(),
        free: vec!["mu".into()],
        ..FitArgs::default()
    };
    let err = run(&args).unwrap_err().to_string();
    std::fs::remove_dir_all(&dir).unwrap();
    let expected = format!("{}:4: theta = 40° ", file.display());
    assert!(err.starts_with(&expected) && err.contains("(theta_min, theta_max)"), "{err}");
    let columns =
        || vec![("theta".to_string(), vec![22.0, 40.0, 24.0]), ("value".to_string(), vec![1.0, 2.0, 3.0])];
    let labels = Some(vec!["10".to_string(), "30".to_string(), "50".to_string()]);
    let err = fit_labelled_columns(&args, columns(), labels).unwrap_err().to_string();
    assert!(err.starts_with("data: index 30: theta = 40° "), "{err}");
    let err = fit_labelled_columns(&args, columns(), None).unwrap_err().to_string();
    assert!(err.starts_with("data: row 2: theta = 40° "), "{err}");
}

#[test]
fn the_nonlocal_amplitude_and_the_local_law_can_be_fitted() {
    use granshear::eval::{evaluate_with, Options, Quantity};
    use granshear::model::mu_i::MuIParams;
    use granshear::model::ngf::NgfParams;
    // Data of the model itself at A = 0.7 (h_stop ∝ A exactly), then at μs = 0.36 with
    // A = 0.48 (the local law reached through μ(I)'s table): each fit must come back.
    let thetas: Vec<f64> = [22.0f64, 24.0, 26.0, 28.0, 30.0].iter().map(|t| t.to_radians()).collect();
    let model_at = |mu_i: MuIParams, ngf_a: f64, quantity: &str| -> Vec<f64> {
        let ngf = NgfParams::with_local(&mu_i, ngf_a, Default::default());
        let options = Options { mu_i, ngf, ..Options::default() };
        let q = Quantity::from_name(quantity).unwrap();
        thetas
            .iter()
            .map(|&t| {
                let h = (quantity != "ngf-h-stop").then_some(30.0);
                let inputs = Inputs { theta: Some(t), h, ..Inputs::default() };
                evaluate_with(q, &Params::default(), &inputs, &options).unwrap().value.unwrap()
            })
            .collect()
    };
    let rows: Vec<Vec<f64>> = thetas.iter().map(|&t| vec![t]).collect();
    let data = |values| Dataset::new(vec!["theta".into()], rows.clone(), values, None, "x").unwrap();
    let problem = QuantityFit::new(
        "ngf-h-stop",
        data(model_at(MuIParams::default(), 0.7, "ngf-h-stop")),
        &["ngf_a"],
        Params::default(),
        Inputs::default(),
        ModelChoice::default(),
    )
    .unwrap();
    let result = fit(&problem, &problem.start(&[]).unwrap()).unwrap();
    assert_eq!(result.names, vec!["ngf_a"]);
    assert!((result.values[0] - 0.7).abs() < 1e-10, "{:?}", result.values);
    let local = MuIParams { mu_s: 0.36, ..MuIParams::default() };
    let problem = QuantityFit::new(
        "ngf-plate-flux",
        data(model_at(local, 0.48, "ngf-plate-flux")),
        &["mu_s"],
        Params::default(),
        Inputs { h: Some(30.0), ..Inputs::default() },
        ModelChoice::default(),
    )
    .unwrap();
    let result = fit(&problem, &problem.start(&[]).unwrap()).unwrap();
    assert!((result.values[0] - 0.36).abs() < 1e-9, "{:?}", result.values);
    // A paper parameter does not move an NGF quantity: refused by name.
    let err = QuantityFit::new(
        "ngf-h-stop",
        data(model_at(MuIParams::default(), 0.7, "ngf-h-stop")),
        &["mu"],
        Params::default(),
        Inputs::default(),
        ModelChoice::default(),
    )
    .and_then(|p| fit(&p, &p.start(&[])?))
    .unwrap_err()
    .to_string();
    assert!(err.contains("mu"), "{err}");
}

#[test]
fn the_output_states_the_data_behind_the_fit() {
    use granshear::fit::cli::{run, FitArgs};
    // h_stop of the fluidity at A = 0.7 over θ = 22°–26°: the output names the three points
    // and the angle range in the file's degrees, in text and in JSON.
    let dir = std::env::temp_dir().join(format!("granshear-fit-range-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("h_stop.csv");
    let value = |t: f64| {
        let options = granshear::eval::Options {
            ngf: granshear::model::ngf::NgfParams { ngf_a: 0.7, ..Default::default() },
            ..Default::default()
        };
        let inputs = Inputs { theta: Some(t.to_radians()), ..Inputs::default() };
        let q = granshear::eval::Quantity::from_name("ngf-h-stop").unwrap();
        granshear::eval::evaluate_with(q, &Params::default(), &inputs, &options).unwrap().value.unwrap()
    };
    let text: String = [26.0, 22.0, 24.0].iter().map(|&t| format!("{t},{}\n", value(t))).collect();
    std::fs::write(&file, format!("theta,value\n{text}")).unwrap();
    let args = FitArgs {
        quantity: Some("ngf-h-stop".into()),
        data: file,
        free: vec!["ngf_a".into()],
        ..FitArgs::default()
    };
    let out = run(&args).unwrap();
    let json = run(&FitArgs { json: true, ..args }).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(out.starts_with("data: 3 points; theta from 22 to 26\nngf_a "), "{out}");
    let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(doc["data"]["points"], 3);
    assert_eq!(doc["data"]["ranges"]["theta"], serde_json::json!([22.0, 26.0]));
    assert!((doc["values"][0].as_f64().unwrap() - 0.7).abs() < 1e-10, "{json}");
}
