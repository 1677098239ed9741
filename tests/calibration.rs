//! The report's calibration (`report::calibration`): the fits recover known parameters
//! when the "data" are the model's own μ_eff(I) and ū(h), and the report's numbers are
//! those of the returned fits (χ² recomputed from the printed parameters).

use granshear::fit::inertial::effective_friction;
use granshear::report::calibration::{
    self, fit_flow_rule, inertial_data, inertial_start, plate_mean_velocity, with_fitted, INERTIAL_FREE,
};
use granshear::Params;

#[test]
fn inertial_fit_recovers_the_models_own_friction() {
    let truth = Params { mu: 0.4, dilatancy: 3.5, mu_t0: 0.6, ..Params::default() };
    for &pi in &calibration::PRESSURES {
        let points: Vec<(f64, f64)> = inertial_data()
            .unwrap()
            .iter()
            .map(|&(i, _)| (i, effective_friction(&truth, pi, i).unwrap()))
            .collect();
        let fit = granshear::fit::inertial::fit_inertial_friction(
            &points,
            None,
            pi,
            &INERTIAL_FREE,
            &inertial_start(),
        )
        .unwrap();
        let found = with_fitted(&inertial_start(), &fit).unwrap();
        for (got, want) in
            [(found.mu, truth.mu), (found.dilatancy, truth.dilatancy), (found.mu_t0, truth.mu_t0)]
        {
            assert!((got / want - 1.0).abs() <= 1e-8, "P/F0 = {pi}: {got} against {want}");
        }
    }
}

#[test]
fn flow_rule_fit_recovers_the_models_own_mean_velocity() {
    let theta = calibration::FLOW_RULE_ANGLE_DEG.to_radians();
    let truth = Params { mu: 0.38, mu_t0: 3.0, ..Params::default() };
    let points: Vec<(f64, f64)> = calibration::flow_rule_data()
        .unwrap()
        .iter()
        .map(|&(h, _)| (h, plate_mean_velocity(&truth, theta, h).unwrap()))
        .collect();
    let fit =
        fit_flow_rule(&points, theta, &calibration::FLOW_RULE_FREE, &calibration::flow_rule_start()).unwrap();
    let found = with_fitted(&calibration::flow_rule_start(), &fit).unwrap();
    assert!((found.mu / truth.mu - 1.0).abs() <= 1e-8, "mu = {}", found.mu);
    assert!((found.mu_t0 / truth.mu_t0 - 1.0).abs() <= 1e-8, "mu_t0 = {}", found.mu_t0);
}

#[test]
fn report_numbers_come_from_the_fits() {
    let inertial = calibration::inertial().unwrap();
    let data = inertial_data().unwrap();
    assert!(!inertial.fits.is_empty(), "{}", inertial.text);
    for (pi, fit) in &inertial.fits {
        let pi = *pi;
        let p = with_fitted(&inertial_start(), fit).unwrap();
        let chi2: f64 =
            data.iter().map(|&(i, mu)| (effective_friction(&p, pi, i).unwrap() - mu).powi(2)).sum();
        assert!((chi2 / fit.chi2 - 1.0).abs() < 1e-9, "P/F0 = {pi}: {chi2} against {}", fit.chi2);
        let rms = (chi2 / data.len() as f64).sqrt();
        let printed = format!("{:.4e}", rms).parse::<f64>().unwrap();
        assert!(inertial.text.contains(&granshear::format::shortest(printed)), "RMS {rms} not in the text");
    }
    let flow = calibration::flow_rule().unwrap();
    let theta = calibration::FLOW_RULE_ANGLE_DEG.to_radians();
    let fit = &flow.fits[0].1;
    let p = with_fitted(&calibration::flow_rule_start(), fit).unwrap();
    let data = calibration::flow_rule_data().unwrap();
    let chi2: f64 = data.iter().map(|&(h, u)| (plate_mean_velocity(&p, theta, h).unwrap() - u).powi(2)).sum();
    assert!((chi2 / fit.chi2 - 1.0).abs() < 1e-9);
    let printed = format!("{:.4e}", fit.residual_rms).parse::<f64>().unwrap();
    assert!(flow.text.contains(&granshear::format::shortest(printed)));
    eprintln!("{}\n{}", inertial.text, flow.text);
}
