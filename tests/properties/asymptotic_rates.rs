//! Every asymptotic law against the exact result: the leading law's relative error must
//! shrink at the predicted rate q (measured between ε and ε/4), with the predicted
//! coefficient, and the corrected law's error faster than ε^q.

use crate::strategies::{
    angle_at, angle_width, config, fraction, frictional_params, observed_order, params,
    params_with_dilatant_friction,
};
use granshear::analytic::chute::{self, VerticalChute};
use granshear::analytic::gravity;
use granshear::analytic::heap::{self, Heap};
use granshear::analytic::plate::Plate;
use granshear::asymptotics::{
    angle_limits, chute_limits, flux_thickness, gravity_limits, heap_surface, heap_tail, plate_limits,
    Asymptote,
};
use granshear::model::{Closure, PaperClosure};
use granshear::numeric::flows::chute::ChuteSolver;
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::numeric::flows::gravity::{GravityShear, ShearState};
use granshear::numeric::quad::TanhSinh;
use granshear::Params;
use proptest::prelude::*;

/// What a law did at two points ε1 > ε2 = ε1/4.
#[derive(Debug)]
pub struct Rate {
    /// Observed power of the leading law's relative error.
    pub order: f64,
    /// Leading error at ε1 over the predicted c ε1^q.
    pub coefficient_ratio: f64,
    /// Whether c ε^q dominated the residual enough to measure the order.
    pub measured: bool,
}

/// Checks the law (at ε1, ε2) against exact values; `noise` is the exact values' relative
/// accuracy.
pub fn check_rate(
    name: &str,
    (law1, exact1): (Asymptote, f64),
    (law2, exact2): (Asymptote, f64),
    noise: f64,
) -> Result<Rate, TestCaseError> {
    let (e1, e2) = (law1.relative_error(exact1), law2.relative_error(exact2));
    let (r1, r2) = (exact1 / law1.corrected() - 1.0, exact2 / law2.corrected() - 1.0);
    let context = || {
        format!(
            "{name}: ε = {:e}, {:e}: leading errors {e1:e}, {e2:e}; corrected {r1:e}, {r2:e}; law {law1:?}",
            law1.small, law2.small
        )
    };
    prop_assert!(e1.is_finite() && e2.is_finite() && r1.is_finite() && r2.is_finite(), "{}", context());
    let predicted = law1.correction * law1.small.powf(law1.order);
    // The corrected law's residual shrinks faster than ε^q, wherever it is above the noise.
    if r1.abs() > 1e4 * noise {
        let corrected_order = observed_order(r1, law1.small, r2.abs().max(noise), law2.small);
        prop_assert!(corrected_order >= law1.order + 0.5, "corrected order {corrected_order}: {}", context());
    } else {
        prop_assert!(r2.abs() <= 1e4 * noise, "{}", context());
    }
    let measured = predicted.abs() > 20.0 * r1.abs().max(noise) && predicted.abs() > 1e3 * noise;
    let order = observed_order(e1, law1.small, e2, law2.small);
    let coefficient_ratio = e1 / predicted;
    if measured {
        prop_assert!((order - law1.order).abs() <= 0.1, "order {order} vs {}: {}", law1.order, context());
        prop_assert!(
            (coefficient_ratio - 1.0).abs() <= 0.1,
            "coefficient ratio {coefficient_ratio}: {}",
            context()
        );
    }
    Ok(Rate { order, coefficient_ratio, measured })
}

/// [`check_rate`] between ε and ε/4, moving towards the limit (ε/4, ε/16, ε/64) while it
/// fails: a law holds as ε → 0, and its next two terms may cancel at the first ε (the
/// corrected residual d2ε² + d3ε³ changes sign at ε = −d2/d3, where no order can be read).
/// A wrong law stays wrong all the way down; only the last failure is reported.
pub fn check_rate_towards_limit(
    name: &str,
    at: impl Fn(f64) -> (Asymptote, f64),
    epsilon: f64,
    noise: f64,
) -> Result<Rate, TestCaseError> {
    let mut eps = epsilon;
    loop {
        match check_rate(name, at(eps), at(eps / 4.0), noise) {
            Err(_) if eps > epsilon / 64.0 => eps /= 4.0,
            outcome => return outcome,
        }
    }
}

/// The deep-plate law for Q_heap − Q_plate(h, V_heap(h)) at the depth where u = Δ e^{−log},
/// and the exact deficit ∫_h^∞ φV dz = (F0/K)∫₀^{u_h} V(u) du/u by nested quadrature of the
/// general path's V(u); z(u) from eq. (plog).
fn flux_deficit_at(heap: &Heap, flow: &FreeSurface<PaperClosure>, log: f64) -> (Asymptote, f64) {
    let p = heap.params();
    let gap = p.delta() * (-log).exp();
    let rule = TanhSinh { rel_tol: 1e-13, ..TanhSinh::default() };
    let tail = rule.integrate(|u, _, _| flow.velocity_at_gap(u).value / u, 0.0, gap);
    let z =
        heap.thickness() * (log + (p.phi_max / p.phi_m).ln() - (p.delta() / p.phi_m * (-log).exp()).ln_1p());
    (plate_limits::flux_deficit_deep(heap, z).unwrap(), p.f0 / heap.dilatancy_factor() * tail.value)
}

/// V(0) − V(z) of the heap by quadrature in depth of |V′| = (s/μT0)^{1/2}(u/Δ) m^{1/2},
/// with m = ∫₀ᶻ φ = φM L ln(1 + (e^{z/L} − 1)φm/φM) and u from eq. (plog): an
/// independent route from the laws (no change of variable to φ).
fn velocity_loss_by_depth(heap: &Heap, z: f64) -> (f64, f64) {
    let p = heap.params();
    let l = heap.thickness();
    let rate = (heap.driving_factor() / p.mu_t0).sqrt();
    let integral = TanhSinh { rel_tol: 1e-14, ..TanhSinh::default() }.integrate(
        |x, _, _| {
            let zeta = x / l;
            let mass = p.phi_max * l * (zeta.exp_m1() * p.phi_m / p.phi_max).ln_1p();
            let gap = heap.compaction(x).map_or(f64::NAN, |c| c.gap);
            rate * gap / p.delta() * mass.sqrt()
        },
        0.0,
        z,
    );
    (integral.value, integral.error_estimate / integral.value.abs())
}

fn heap_and_flow(p: &Params, theta: f64) -> (Heap, PaperClosure) {
    (Heap::new(p, theta).unwrap(), PaperClosure::new(*p).unwrap())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn heap_surface_layer_is_bagnold_z_three_halves(p in params(), f in fraction()) {
        let heap = Heap::new(&p, angle_at(&p, f)).unwrap();
        let l = heap.thickness();
        let at = |zeta: f64| {
            let (exact, noise) = velocity_loss_by_depth(&heap, zeta * l);
            (heap_surface::velocity_loss(&heap, zeta * l).unwrap(), exact, noise)
        };
        let ((law1, x1, n1), (law2, x2, n2)) = (at(1e-3), at(2.5e-4));
        check_rate("heap surface", (law1, x1), (law2, x2), n1.max(n2).max(1e-13))?;
    }

    #[test]
    fn heap_velocity_tail_is_u_sqrt_log(p in params(), f in fraction()) {
        let (heap, closure) = heap_and_flow(&p, angle_at(&p, f));
        let flow = FreeSurface::new(&closure, heap.theta()).unwrap();
        let at = |log: f64| {
            let gap = p.delta() * (-log).exp();
            (heap_tail::velocity_at_gap(&heap, gap).unwrap(), flow.velocity_at_gap(gap).value)
        };
        check_rate("heap tail in u", at(40.0), at(160.0), 1e-13)?;
    }

    #[test]
    fn heap_velocity_tail_is_sqrt_z_exp(p in params(), f in fraction()) {
        let (heap, closure) = heap_and_flow(&p, angle_at(&p, f));
        let flow = FreeSurface::new(&closure, heap.theta()).unwrap();
        let at = |zeta: f64| {
            let z = zeta * heap.thickness();
            let gap = heap.compaction(z).unwrap().gap;
            (heap_tail::velocity(&heap, z).unwrap(), flow.velocity_at_gap(gap).value)
        };
        check_rate("heap tail in z", at(50.0), at(200.0), 1e-13)?;
    }

    #[test]
    fn heap_compaction_tail_is_exponential(p in params(), f in fraction()) {
        let heap = Heap::new(&p, angle_at(&p, f)).unwrap();
        let at = |zeta: f64| {
            let z = zeta * heap.thickness();
            (heap_tail::gap(&heap, z).unwrap(), heap.compaction(z).unwrap().gap)
        };
        check_rate("heap gap tail", at(12.0), at(12.0 + 4f64.ln()), 1e-14)?;
    }

    #[test]
    fn surface_velocity_and_flux_vanish_as_square_root_at_theta_min(p in params()) {
        let (low, width) = (heap::theta_min(&p).unwrap(), angle_width(&p));
        let at = |eps: f64, flux: bool| {
            let theta = low + eps * width;
            let exact = Heap::new(&p, theta).unwrap();
            if flux {
                (angle_limits::flux_near_min(&p, theta).unwrap(), exact.flux())
            } else {
                (angle_limits::surface_velocity_near_min(&p, theta).unwrap(), exact.surface_velocity())
            }
        };
        check_rate("V(0) near θmin", at(1e-3, false), at(2.5e-4, false), 1e-13)?;
        check_rate("Q near θmin", at(1e-3, true), at(2.5e-4, true), 1e-13)?;
    }

    #[test]
    fn thickness_and_flux_diverge_at_theta_max(p in params()) {
        let (high, width) = (heap::theta_max(&p).unwrap(), angle_width(&p));
        let laws = [angle_limits::thickness_near_max, angle_limits::surface_velocity_near_max, angle_limits::flux_near_max];
        for (k, law) in laws.iter().enumerate() {
            let at = |eps: f64| {
                let theta = high - eps * width;
                let exact = Heap::new(&p, theta).unwrap();
                let value = [exact.thickness(), exact.surface_velocity(), exact.flux()][k];
                (law(&p, theta).unwrap(), value)
            };
            check_rate_towards_limit(["L", "V(0)", "Q"][k], at, 1e-3, 1e-13)?;
        }
    }

    #[test]
    fn thickness_grows_as_flux_to_two_fifths_near_theta_max(p in params()) {
        let (high, width) = (heap::theta_max(&p).unwrap(), angle_width(&p));
        let at = |eps: f64| {
            let heap = Heap::new(&p, high - eps * width).unwrap();
            (flux_thickness::thickness_from_flux(&heap).unwrap(), heap.thickness())
        };
        check_rate("L(Q)", at(1e-3), at(2.5e-4), 1e-13)?;
        let exponent = |eps: f64| {
            let heap = Heap::new(&p, high - eps * width).unwrap();
            (flux_thickness::local_exponent_near_max(&heap), flux_thickness::local_exponent(&heap))
        };
        check_rate("d ln L/d ln Q", exponent(1e-3), exponent(2.5e-4), 1e-12)?;
    }

    #[test]
    fn local_exponent_is_the_slope_of_ln_l_against_ln_q(p in params(), f in 0.05..0.95f64) {
        let theta = angle_at(&p, f);
        let step = 1e-5 * angle_width(&p);
        let logs = |t: f64| { let h = Heap::new(&p, t).unwrap(); (h.thickness().ln(), h.flux().ln()) };
        let ((l1, q1), (l2, q2)) = (logs(theta - step), logs(theta + step));
        let slope = (l2 - l1) / (q2 - q1);
        let exact = flux_thickness::local_exponent(&Heap::new(&p, theta).unwrap());
        prop_assert!(exact > 0.0 && exact < 0.4);
        prop_assert!((slope - exact).abs() <= 1e-6 * exact.max(1e-3), "{slope} vs {exact}");
    }

    #[test]
    fn plate_flux_tends_to_qsimp_for_thin_layers(p in params(), f in fraction()) {
        let (heap, closure) = heap_and_flow(&p, angle_at(&p, f));
        let flow = FreeSurface::new(&closure, heap.theta()).unwrap();
        let at = |eps: f64| {
            let h = eps * heap.thickness();
            let plate = Plate::new(&p, heap.theta(), h, 0.0).unwrap();
            (plate_limits::flux_thin(&plate), flow.plate_flux(h, 0.0).unwrap().value)
        };
        check_rate("qsimp", at(1e-3), at(2.5e-4), 1e-12)?;
    }

    #[test]
    fn plate_flux_tends_to_the_heap_flux_for_thick_layers(p in params(), f in fraction()) {
        let (heap, closure) = heap_and_flow(&p, angle_at(&p, f));
        let flow = FreeSurface::new(&closure, heap.theta()).unwrap();
        let at = |log: f64| flux_deficit_at(&heap, &flow, log);
        check_rate("Q_heap − Q_plate", at(40.0), at(160.0), 1e-11)?;
    }

    #[test]
    fn gravity_top_compaction_for_thin_layers(p in params(), reduced in 0.0..0.99f64) {
        let phi0 = p.phi_m + reduced * p.delta();
        let l0 = gravity::static_length(&p).unwrap();
        let at = |eps: f64| (gravity_limits::phi_top_thin(&p, eps * l0, phi0).unwrap(),
                             gravity::phi_top_uniform(&p, eps * l0, phi0).unwrap().phi);
        // The corrected law's residual is d2 ε² + d3 ε³ + … with, from the series of the
        // closed form in ε = h/L0 (sympy; a = u0/φM, λ = 1 + μ μN/μT),
        //   d2 = a(2a − 1)(λ − 2)(λ − 1)/12,
        //   d3 = a(λ − 1)[a²(λ − 2)(λ + 1) − 2a(λ − 2) + λ − 1]/24 > 0 for λ > 1.
        // d2 vanishes at φ0(0) = φM/2 and at λ = 2, and near there the two terms are equal at
        // ε× = |d2/d3|: a residual order measured across ε× (it changes sign there when d2 < 0)
        // says nothing about the law. Where ε× is within a factor 20 of [ε/4, ε], measure
        // at ε = ε×/20 instead, where d2 ε² rules (or the residual is below the noise).
        let (a, lambda) = ((p.phi_max - phi0) / p.phi_max, 1.0 + p.mu * p.dilatancy);
        let d2 = a * (2.0 * a - 1.0) * (lambda - 2.0) * (lambda - 1.0) / 12.0;
        let d3 = a * (lambda - 1.0) * (a * a * (lambda - 2.0) * (lambda + 1.0) - 2.0 * a * (lambda - 2.0) + lambda - 1.0) / 24.0;
        let crossover = if d3 > 0.0 { (d2 / d3).abs() } else { f64::INFINITY };
        let eps = if (2.5e-4 / 20.0..=20.0 * 1e-3).contains(&crossover) { crossover / 20.0 } else { 1e-3 };
        check_rate("φ(0), h → 0", at(eps), at(eps / 4.0), 1e-14)?;
    }

    #[test]
    fn gravity_top_compaction_for_thick_moving_layers(p in params_with_dilatant_friction(1.0), reduced in 0.0..0.99f64) {
        // The next term is O(e^{−λh/L0}): measure the first where λ = 1 + μ μN/μT ≥ 2.
        let phi0 = p.phi_m + reduced * p.delta();
        let l0 = gravity::static_length(&p).unwrap();
        let at = |big_h: f64| (gravity_limits::phi_top_deep_moving(&p, big_h * l0, phi0).unwrap(),
                               gravity::phi_top_uniform(&p, big_h * l0, phi0).unwrap().phi);
        check_rate("φ(0), h ≫ L moving", at(10.0), at(10.0 + 4f64.ln()), 1e-12)?;
    }

    #[test]
    fn gravity_top_compaction_for_thick_localized_layers(p in frictional_params(), reduced in 0.0..0.9f64, k in 0.3..3.0f64) {
        let phi0 = p.phi_m + reduced * p.delta();
        let rest_gap = p.phi_max - phi0;
        let s = p.mu * p.contact_stress_at_gap(rest_gap * 10f64.powf(-k));
        let closure = PaperClosure::new(p).unwrap();
        let l0 = gravity::static_length(&p).unwrap();
        let at = |big_h: f64| {
            let solution = GravityShear::new(&closure, big_h * l0, phi0, s).unwrap().solve().unwrap();
            (gravity_limits::phi_top_deep_localized(&p, big_h * l0, phi0, s).unwrap(), solution)
        };
        let ((law1, s1), (law2, s2)) = (at(8.0), at(8.0 + 4f64.ln()));
        // φ(0) far below φm (1e-46 at λ ≈ 40) is outside the model and below what φM − u carries.
        prop_assume!(law1.leading >= 1e-3 * p.phi_m);
        // A thick layer localizes unless φ* is so close to φM that φ(h) stays below it.
        prop_assume!(s1.state == ShearState::Localized);
        prop_assert_eq!(s2.state, ShearState::Localized);
        let noise = (s1.phi_top_error / s1.phi_top.phi).max(s2.phi_top_error / s2.phi_top.phi).max(1e-13);
        check_rate("φ(0), h ≫ L localized", (law1, s1.phi_top.phi), (law2, s2.phi_top.phi), noise)?;
    }

    #[test]
    fn chute_velocity_near_the_plug_edge_is_three_halves(p in frictional_params(), pressure_decades in -1.0..1.3f64) {
        let pressure = p.f0 * 10f64.powf(pressure_decades);
        let closure = PaperClosure::new(p).unwrap();
        let solver = ChuteSolver::new(&closure, pressure).unwrap();
        let star = chute::plug_compaction(&p, pressure).unwrap();
        let at = |eps: f64| {
            let gap = star.gap * (1.0 + eps);
            let phi_w = closure.phi_max() - gap;
            let jump = solver.velocity_jump(phi_w).unwrap();
            let law = chute_limits::velocity_loss_near_plug(&p, pressure, p.phi_max - phi_w).unwrap();
            (law, jump.value, jump.error_estimate / jump.value)
        };
        let ((law1, x1, n1), (law2, x2, n2)) = (at(1e-3), at(2.5e-4));
        check_rate("Vplug − V", (law1, x1), (law2, x2), n1.max(n2).max(1e-12))?;
    }

    #[test]
    fn chute_layer_width_vanishes_linearly_at_the_plug(p in frictional_params(), pressure_decades in -1.0..1.3f64) {
        let pressure = p.f0 * 10f64.powf(pressure_decades);
        let star = chute::plug_compaction(&p, pressure).unwrap();
        let at = |eps: f64| {
            let phi_w = p.phi_max - star.gap * (1.0 + eps);
            let exact = VerticalChute::new(&p, pressure, phi_w).unwrap().layer_width();
            (chute_limits::layer_width_near_plug(&p, pressure, phi_w).unwrap(), exact)
        };
        check_rate("zw − z*", at(1e-3), at(2.5e-4), 1e-12)?;
    }
}

/// The closing note's table: each law's observed order at the default parameters
/// (printed with `--nocapture`), asserted like the properties above.
#[test]
fn measured_exponents_at_the_default_parameters() {
    let p = Params::default();
    let theta = 0.45;
    let (heap, closure) = heap_and_flow(&p, theta);
    let flow = FreeSurface::new(&closure, theta).unwrap();
    let mut rows: Vec<(&str, f64, Rate)> = Vec::new();
    let l = heap.thickness();
    // The leading laws' own powers, measured from the exact values.
    let power = |a: (f64, f64), b: (f64, f64)| (a.1 / b.1).ln() / (a.0 / b.0).ln();
    let loss = |z: f64| (z, velocity_loss_by_depth(&heap, z).0);
    println!("law | measured power | predicted");
    println!("V(0) − V(z), z → 0 | {:.4} | 1.5", power(loss(1e-4 * l), loss(2.5e-5 * l)));
    let (low, high, width) = (heap::theta_min(&p).unwrap(), heap::theta_max(&p).unwrap(), angle_width(&p));
    let near_min = |e: f64| (e, Heap::new(&p, low + e).unwrap().flux());
    let v_min = |e: f64| (e, Heap::new(&p, low + e).unwrap().surface_velocity());
    let near_max = |e: f64| (e, Heap::new(&p, high - e).unwrap());
    println!("V(0) ∝ (θ − θmin)^q | {:.4} | 0.5", power(v_min(1e-7 * width), v_min(2.5e-8 * width)));
    println!("Q ∝ (θ − θmin)^q | {:.4} | 0.5", power(near_min(1e-7 * width), near_min(2.5e-8 * width)));
    let (a, b) = (near_max(1e-7 * width), near_max(2.5e-8 * width));
    println!("L ∝ (θmax − θ)^q | {:.4} | -1", power((a.0, a.1.thickness()), (b.0, b.1.thickness())));
    println!("Q ∝ (θmax − θ)^q | {:.4} | -2.5", power((a.0, a.1.flux()), (b.0, b.1.flux())));
    let lq = (a.1.thickness() / b.1.thickness()).ln() / (a.1.flux() / b.1.flux()).ln();
    println!("L ∝ Q^q near θmax | {lq:.4} | 0.4");
    let mid = Heap::new(&p, 0.5 * (low + high)).unwrap();
    println!(
        "d ln L/d ln Q at mid-range | {:.4} | (paper: 2/5 away from θmin)",
        flux_thickness::local_exponent(&mid)
    );
    let star = chute::plug_compaction(&p, 3.0).unwrap();
    let solver = ChuteSolver::new(&closure, 3.0).unwrap();
    let jump = |x: f64| (x, solver.velocity_jump(p.phi_max - (star.gap + x)).unwrap().value);
    println!("Vplug − V ∝ (φ* − φ)^q | {:.4} | 1.5", power(jump(1e-6 * star.gap), jump(2.5e-7 * star.gap)));
    let width_at =
        |x: f64| (x, VerticalChute::new(&p, 3.0, p.phi_max - (star.gap + x)).unwrap().layer_width());
    println!(
        "zw − z* ∝ (φ* − φw)^q | {:.4} | 1",
        power(width_at(1e-6 * star.gap), width_at(2.5e-7 * star.gap))
    );
    let plate = |e: f64| (e, flow.plate_flux(e * l, 0.0).unwrap().value);
    println!("Q_plate ∝ h^q, h → 0 (eq. qsimp) | {:.4} | 2.5", power(plate(1e-5), plate(2.5e-6)));
    let tail = |zeta: f64| {
        let z = zeta * l;
        let v = flow.velocity_at_gap(heap.compaction(z).unwrap().gap).value;
        (zeta, v * zeta.exp())
    };
    println!(
        "V e^{{z/L}} ∝ (z/L)^q | {:.4} | 0.5 (→ as z → ∞; 1/ζ corrections)",
        power(tail(100.0), tail(300.0))
    );

    // The relative errors' orders (leading law against exact) for the same limits.
    let r = |name, a: (Asymptote, f64), b: (Asymptote, f64), noise| {
        let rate = check_rate(name, a, b, noise).unwrap();
        (name, a.0.order, rate)
    };
    rows.push(r(
        "surface",
        (heap_surface::velocity_loss(&heap, 1e-3 * l).unwrap(), loss(1e-3 * l).1),
        (heap_surface::velocity_loss(&heap, 2.5e-4 * l).unwrap(), loss(2.5e-4 * l).1),
        1e-13,
    ));
    let u_at = |log: f64| p.delta() * (-log).exp();
    rows.push(r(
        "tail in u",
        (heap_tail::velocity_at_gap(&heap, u_at(40.0)).unwrap(), flow.velocity_at_gap(u_at(40.0)).value),
        (heap_tail::velocity_at_gap(&heap, u_at(160.0)).unwrap(), flow.velocity_at_gap(u_at(160.0)).value),
        1e-13,
    ));
    let z_tail = |zeta: f64| {
        (
            heap_tail::velocity(&heap, zeta * l).unwrap(),
            flow.velocity_at_gap(heap.compaction(zeta * l).unwrap().gap).value,
        )
    };
    rows.push(r("tail in z", z_tail(50.0), z_tail(200.0), 1e-13));
    let qmin = |e: f64| {
        (
            angle_limits::flux_near_min(&p, low + e * width).unwrap(),
            Heap::new(&p, low + e * width).unwrap().flux(),
        )
    };
    rows.push(r("Q near θmin", qmin(1e-3), qmin(2.5e-4), 1e-13));
    let qmax = |e: f64| {
        (
            angle_limits::flux_near_max(&p, high - e * width).unwrap(),
            Heap::new(&p, high - e * width).unwrap().flux(),
        )
    };
    rows.push(r("Q near θmax", qmax(1e-3), qmax(2.5e-4), 1e-13));
    let lmax = |e: f64| {
        (
            angle_limits::thickness_near_max(&p, high - e * width).unwrap(),
            Heap::new(&p, high - e * width).unwrap().thickness(),
        )
    };
    rows.push(r("L near θmax", lmax(1e-3), lmax(2.5e-4), 1e-13));
    let thin = |e: f64| {
        (
            plate_limits::flux_thin(&Plate::new(&p, theta, e * l, 0.0).unwrap()),
            flow.plate_flux(e * l, 0.0).unwrap().value,
        )
    };
    rows.push(r("qsimp", thin(1e-3), thin(2.5e-4), 1e-12));
    let deficit = |log: f64| flux_deficit_at(&heap, &flow, log);
    rows.push(r("Q_heap − Q_plate, h ≫ L", deficit(40.0), deficit(160.0), 1e-11));
    // Plane shear with gravity, φ0(0) = 0.55: h → 0 and h ≫ L0 (whole layer moving).
    let (phi0, l0) = (0.55, gravity::static_length(&p).unwrap());
    let gravity_thin = |e: f64| {
        (
            gravity_limits::phi_top_thin(&p, e * l0, phi0).unwrap(),
            gravity::phi_top_uniform(&p, e * l0, phi0).unwrap().phi,
        )
    };
    rows.push(r("gravity φ(0), h → 0", gravity_thin(1e-3), gravity_thin(2.5e-4), 1e-14));
    let gravity_thick = |big_h: f64| {
        (
            gravity_limits::phi_top_deep_moving(&p, big_h * l0, phi0).unwrap(),
            gravity::phi_top_uniform(&p, big_h * l0, phi0).unwrap().phi,
        )
    };
    rows.push(r("gravity φ(0), h ≫ L0 moving", gravity_thick(10.0), gravity_thick(10.0 + 4f64.ln()), 1e-12));
    for (name, order, rate) in &rows {
        println!(
            "{name}: relative error ∝ ε^{:.4} (predicted {order}), coefficient ratio {:.4}",
            rate.order, rate.coefficient_ratio
        );
        assert!(rate.measured, "{name}");
    }
}
