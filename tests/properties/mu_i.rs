//! Properties of the μ(I) closed forms and of the paper's friction law: the
//! friction window, the measured Bagnold exponents, Bagnold's τ ∝ γ̇² at fixed θ, the
//! small-I exponent 2, and how the chute's layers scale with P in each model.

use crate::strategies::{config, decades, fraction, frictional_params, params};
use granshear::analytic::chute as paper_chute;
use granshear::analytic::mu_i::{chute::Chute, incline::Incline};
use granshear::model::mu_i::MuIParams;
use granshear::model::PaperClosure;
use granshear::numeric::flows::friction_law;
use proptest::prelude::*;

/// A valid μ(I) set: μs in [0, 1.2], Δμ over two decades, I0 over three, φ in (0.3, 1].
/// (Local to this suite: no other suite uses μ(I) parameters yet.)
fn mu_i_params() -> impl Strategy<Value = MuIParams> {
    (0.0..1.2f64, decades(-1.5, 0.5), decades(-2.0, 1.0), 0.3..=1.0f64)
        .prop_map(|(mu_s, span, i0, phi)| MuIParams { mu_s, mu_2: mu_s + span, i0, phi })
}

/// An angle at fraction `f` of (atan μs, atan μ2).
fn incline_angle(p: &MuIParams, f: f64) -> f64 {
    let (low, high) = (p.mu_s.atan(), p.mu_2.atan());
    low + f * (high - low)
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn paper_effective_friction_lies_between_mu_and_mu_plus_mu_t_over_mu_n(
        p in params(), f in 0.001..0.999f64, pressure in decades(-2.0, 1.0),
    ) {
        let closure = PaperClosure::new(p).unwrap();
        // P/F0 up to 10 keeps the static gap Δ e^{−P/F0} far above the smallest double.
        let pressure = pressure * p.f0;
        let i = f * friction_law::max_inertial_number(&closure, pressure).unwrap();
        let state = friction_law::plane_effective_friction(&closure, i, pressure).unwrap();
        let top = p.mu + 1.0 / p.dilatancy;
        prop_assert!(state.friction > p.mu && state.friction < top * (1.0 + 4.0 * f64::EPSILON),
            "mu_eff = {} outside ({}, {top})", state.friction, p.mu);
        prop_assert!(state.compaction.phi >= p.phi_m && state.compaction.gap > 0.0);
    }

    #[test]
    fn paper_friction_law_rises_as_i_squared_at_small_i(p in frictional_params(), pressure in decades(-1.0, 1.0)) {
        let closure = PaperClosure::new(p).unwrap();
        let pressure = pressure * p.f0;
        let law = friction_law::low_inertia_law(&closure, pressure).unwrap();
        // The next order is smaller by about P μN(φ0) I²/(F0 (u0/Δ)... ) ~ P r μT0 e^{2P/F0} I²/F0:
        // take I a thousandth of the scale where it would be 1.
        let scale = (-pressure / p.f0).exp() / (1.0 + pressure * p.dilatancy * p.mu_t0 / p.f0).sqrt();
        let i = 1e-3 * scale;
        let excess = |i: f64| friction_law::plane_effective_friction(&closure, i, pressure).unwrap().friction - p.mu;
        let (a, b) = (excess(i), excess(2.0 * i));
        let exponent = (b / a).log2();
        prop_assert!((exponent - 2.0).abs() < 1e-3, "measured exponent {exponent}");
        prop_assert!((a / (law.coefficient * i * i) - 1.0).abs() < 1e-3, "{a} vs {}", law.coefficient * i * i);
    }

    #[test]
    fn incline_has_the_bagnold_exponents(p in mu_i_params(), f in fraction(), h in decades(-1.0, 3.0), k in decades(0.1, 1.0)) {
        let theta = incline_angle(&p, f);
        let (a, b) = (Incline::new(&p, theta, h).unwrap(), Incline::new(&p, theta, k * h).unwrap());
        let slope = |x: f64, y: f64| (y / x).ln() / k.ln();
        let v = slope(a.surface_velocity(), b.surface_velocity());
        let q = slope(a.flux(), b.flux());
        // ln k ≥ 0.23, so a few ulps in the values move the measured exponent by < 1e-14.
        prop_assert!((v - 1.5).abs() < 1e-13, "V(0) ∝ h^{v}");
        prop_assert!((q - 2.5).abs() < 1e-13, "Q ∝ h^{q}");
    }

    #[test]
    fn incline_is_a_bagnold_fluid_at_fixed_theta(p in mu_i_params(), f in fraction(), h in decades(-1.0, 3.0), z1 in 0.01..1.0f64, z2 in 0.01..1.0f64) {
        // τxz = φ sinθ z and γ̇ = I_θ (φ cosθ z)^{1/2}: τxz/γ̇² = tanθ/I_θ² at every depth,
        // Bagnold's law with one coefficient, because μ(I) = tanθ fixes I everywhere.
        let theta = incline_angle(&p, f);
        let flow = Incline::new(&p, theta, h).unwrap();
        let coefficient = |z: f64| p.phi * theta.sin() * z / flow.shear_rate(z).unwrap().powi(2);
        let (c1, c2) = (coefficient(z1 * h), coefficient(z2 * h));
        prop_assert!(((c1 - c2) / c2).abs() < 1e-13);
        let bagnold = theta.tan() / flow.inertial_number().powi(2);
        prop_assert!(((c1 - bagnold) / bagnold).abs() < 1e-13);
    }

    #[test]
    fn mu_i_chute_layers_scale_with_p_but_the_paper_layer_length_does_not(
        q in mu_i_params(), p in frictional_params(), wall in 0.01..0.99f64, pressure in decades(-1.0, 1.5), k in decades(0.1, 1.0),
    ) {
        // μ(I): at a fixed wall friction μw = φW/P the plug x* = μs P/φ and the sheared layer
        // W − x* = (μw − μs) P/φ are both proportional to P.
        let mu_wall = q.mu_s + wall * q.friction_span();
        let chute = |pressure: f64| Chute::new(&q, pressure, mu_wall * pressure / q.phi).unwrap();
        let (a, b) = (chute(pressure), chute(k * pressure));
        prop_assert!((b.plug_half_width() / a.plug_half_width() / k - 1.0).abs() < 1e-13 || q.mu_s == 0.0);
        prop_assert!((b.shear_layer_width() / a.shear_layer_width() / k - 1.0).abs() < 1e-9);
        // The paper: φ(z) of eq. (eq:phic) is a logistic whose length, measured from the
        // profile as 1/(d/dz ln(φM/φ − 1)), is L* whatever P (P/F0 up to ~30).
        let length = |pressure: f64| {
            let z_star = paper_chute::plug_half_width(&p, pressure).unwrap();
            let l = paper_chute::layer_length(&p).unwrap();
            let odds = |z: f64| {
                let c = paper_chute::compaction(&p, pressure, z).unwrap();
                (c.phi / c.gap).ln() // ln(φ/u) = −ln(φM/φ − 1)
            };
            let (z1, z2) = (z_star + 0.01 * l, z_star + 0.02 * l);
            let measured = (z1 - z2) / (odds(z2) - odds(z1));
            assert!(((measured - l) / l).abs() < 1e-6, "measured {measured} vs L* {l}");
            measured
        };
        let (la, lb) = (length(p.f0 * pressure), length(p.f0 * k * pressure));
        prop_assert!(((la - lb) / lb).abs() < 1e-6, "L* {la} at P, {lb} at kP");
    }
}
