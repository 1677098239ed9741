//! Stress tests at the edges of the parameter space: every result is finite, ordered and
//! within tolerance, or a typed error says why. Never NaN, never a panic. The measured
//! errors are printed (`--nocapture`); the ranges of full accuracy they establish are
//! listed in docs/accuracy.md ("Accuracy at the edges").

use granshear::analytic::chute::{self, VerticalChute};
use granshear::analytic::gravity;
use granshear::analytic::heap::{self, Heap};
use granshear::analytic::plate::Plate;
use granshear::asymptotics::{angle_limits, chute_limits, gravity_limits};
use granshear::model::PaperClosure;
use granshear::numeric::flows::chute::ChuteSolver;
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::numeric::flows::gravity::GravityShear;
use granshear::{Error, Params};

fn relative(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

fn stress_sets() -> Vec<Params> {
    let mut sets = vec![Params::default(), Params::two_d()];
    for delta in [1e-6, 1e-4, 1e-2, 0.3, 0.9] {
        sets.push(Params { phi_m: 0.95 - delta, phi_max: 0.95, ..Params::default() });
    }
    for (f0, mu_t0) in [(1e-6, 1.0), (1e6, 1.0), (1.0, 1e-6), (1.0, 1e6), (1e-6, 1e6), (1e6, 1e-6)] {
        sets.push(Params { f0, mu_t0, ..Params::default() });
    }
    sets
}

#[test]
fn heap_within_1e_12_rad_of_either_end_of_the_angle_range() {
    let mut worst = [0.0f64; 4];
    for p in stress_sets() {
        let (low, high) = (heap::theta_min(&p).unwrap(), heap::theta_max(&p).unwrap());
        for theta in [low + 1e-12, low + 1e-9, high - 1e-9, high - 1e-12] {
            let exact = Heap::new(&p, theta).unwrap();
            let (l, v, q) = (exact.thickness(), exact.surface_velocity(), exact.flux());
            assert!(
                l.is_finite() && v.is_finite() && q.is_finite() && l > 0.0 && v > 0.0 && q > 0.0,
                "{p:?} {theta}"
            );
            // The angle laws (first correction included) agree with the closed forms.
            let (lv, lq) = if theta < 0.5 * (low + high) {
                (
                    angle_limits::surface_velocity_near_min(&p, theta).unwrap(),
                    angle_limits::flux_near_min(&p, theta).unwrap(),
                )
            } else {
                (
                    angle_limits::surface_velocity_near_max(&p, theta).unwrap(),
                    angle_limits::flux_near_max(&p, theta).unwrap(),
                )
            };
            let e = relative(v, lv.corrected()).max(relative(q, lq.corrected()));
            assert!(e <= 1e-9, "{p:?} θ = {theta}: laws {e:e}");
            worst[0] = worst[0].max(e);
            // The general path.
            let closure = PaperClosure::new(p).unwrap();
            let flow = FreeSurface::new(&closure, theta).unwrap();
            let (nv, nq) = (flow.surface_velocity(), flow.flux());
            assert!(nv.value.is_finite() && nq.value.is_finite());
            let e = relative(nv.value, v).max(relative(nq.value, q));
            assert!(e <= 1e-11, "{p:?} θ = {theta}: numeric {e:e}");
            worst[1] = worst[1].max(e);
        }
        // Beyond the ends: a typed error. At the printed (rounded) ends: either.
        for theta in [low - 1e-13, high + 1e-13] {
            assert!(matches!(Heap::new(&p, theta), Err(Error::OutOfRange { name: "theta", .. })));
        }
        for theta in [low, high] {
            match Heap::new(&p, theta) {
                Ok(h) => assert!(h.flux().is_finite() && h.flux() > 0.0),
                Err(e) => assert!(matches!(e, Error::OutOfRange { name: "theta", .. })),
            }
        }
    }
    println!("angle ends: laws vs closed forms {:.1e}, numeric vs closed forms {:.1e}", worst[0], worst[1]);
}

#[test]
fn plug_within_1e_14_of_close_packing() {
    let mut worst = 0.0f64;
    for p in stress_sets() {
        // u* = Δ e^{−P/F0} = 1e-14, 1e-100, and beyond the smallest double.
        for gap in [1e-14, 1e-100] {
            let pressure = p.f0 * (p.delta() / gap).ln();
            let closure = PaperClosure::new(p).unwrap();
            let solver = ChuteSolver::new(&closure, pressure).unwrap();
            let star = chute::plug_compaction(&p, pressure).unwrap();
            assert!(relative(solver.plug().gap, star.gap) <= 1e-13);
            for phi_w in [p.phi_m + 1e-12, p.phi_m + 0.5 * p.delta()] {
                let exact = VerticalChute::new(&p, pressure, phi_w).unwrap();
                let width = solver.layer_width(phi_w).unwrap();
                let e = relative(width.value, exact.layer_width());
                assert!(e <= 3e-11, "{p:?} P = {pressure} φw = {phi_w}: {e:e}");
                let jump = solver.velocity_jump(phi_w).unwrap();
                assert!(jump.value.is_finite() && jump.value > 0.0);
                worst = worst.max(e);
            }
            // The plane-shear φ* of the same stress.
            let s = p.mu * pressure;
            assert!(relative(gravity::phi_star(&p, s).unwrap().gap, gap) <= 1e-12);
        }
        let crushed = 1e4 * p.f0;
        let chute = VerticalChute::new(&p, crushed, 0.5 * (p.phi_m + p.phi_max)).unwrap();
        assert!(chute.layer_width().is_finite() && chute.layer_width() > 0.0);
        assert!(matches!(
            chute_limits::velocity_loss_near_plug(&p, crushed, 0.5 * p.delta()),
            Err(Error::OutOfRange { name: "p", .. })
        ));
    }
    println!("φ* within 1e-14..1e-100 of φM: layer width numeric vs closed {worst:.1e}");
}

#[test]
fn wall_within_1e_12_of_phi_m_or_phi_star() {
    let mut worst = [0.0f64; 2];
    for p in stress_sets() {
        for pressure in [0.1 * p.f0, 3.0 * p.f0, 20.0 * p.f0] {
            let star = chute::plug_compaction(&p, pressure).unwrap();
            let closure = PaperClosure::new(p).unwrap();
            let solver = ChuteSolver::new(&closure, pressure).unwrap();
            for (k, phi_w) in [p.phi_m + 1e-12, p.phi_max - star.gap - 1e-12].into_iter().enumerate() {
                if phi_w <= p.phi_m || p.phi_max - phi_w <= star.gap {
                    continue; // not representable for this set
                }
                let exact = VerticalChute::new(&p, pressure, phi_w).unwrap();
                let width = solver.layer_width(phi_w).unwrap();
                assert!(exact.layer_width() > 0.0 && width.value > 0.0, "{p:?} P={pressure} φw={phi_w}");
                // The solver's own estimate (which includes u*'s error) plus the closed form's.
                let e = ((width.value - exact.layer_width()).abs() - width.error_estimate).max(0.0)
                    / exact.layer_width();
                // Near φ* the width is ill-conditioned: rounding P alone moves it by
                // ε (P/F0) u*/(φ* − φw) relative.
                let x = (p.phi_max - phi_w) - star.gap;
                let condition = (pressure / p.f0).max(1.0) * star.gap / x;
                let near_m = if p.delta() >= 1e-3 { 1e-11 } else { 1e-9 };
                let tolerance = if k == 0 { near_m } else { 50.0 * f64::EPSILON * condition };
                assert!(e <= tolerance, "{p:?} P = {pressure} φw = {phi_w}: {e:e}");
                worst[k] = worst[k].max(e);
                if k == 1 {
                    let law = chute_limits::layer_width_near_plug(&p, pressure, phi_w).unwrap();
                    let e = relative(exact.layer_width(), law.corrected());
                    assert!(
                        e <= tolerance.max(4.0 * law.small * law.small),
                        "{p:?} P = {pressure}: law {e:e}"
                    );
                }
            }
        }
    }
    println!("φw near φm: width numeric vs closed {:.1e}; near φ*: {:.1e}", worst[0], worst[1]);
}

#[test]
fn thicknesses_from_1e_minus_8_to_1e6() {
    for p in stress_sets() {
        let closure = PaperClosure::new(p).unwrap();
        let theta = 0.5 * (heap::theta_min(&p).unwrap() + heap::theta_max(&p).unwrap());
        let flow = FreeSurface::new(&closure, theta).unwrap();
        let q_heap = Heap::new(&p, theta).unwrap().flux();
        let l0 = gravity::static_length(&p).unwrap();
        for h in [1e-8, 1e-4, 1.0, 1e2, 1e4, 1e6] {
            let plate = match flow.plate_flux(h, 0.0) {
                Ok(plate) => plate,
                // φM − φ(h) underflows below ~1e-308 beyond h ≈ 700 L: a typed error.
                Err(Error::NoConvergence { .. }) if h > 700.0 * Heap::new(&p, theta).unwrap().thickness() => {
                    continue
                }
                Err(e) => panic!("{p:?} h = {h}: {e}"),
            };
            assert!(
                plate.value.is_finite() && plate.value > 0.0 && plate.value <= q_heap * (1.0 + 1e-11),
                "{p:?} h = {h}: {plate:?}"
            );
            if h / Heap::new(&p, theta).unwrap().thickness() < 1e-6 {
                let qsimp = Plate::new(&p, theta, h, 0.0).unwrap().flux_small_h();
                let e = relative(plate.value, qsimp);
                println!("h = {h:e}, Δ = {:e}: plate flux numeric vs qsimp {e:.1e}", p.delta());
                // The general path loses digits to Δ − u(h) for a thin layer in a narrow range.
                // and to Δ − u(h) itself when h/L is below ~1e-10 (F0 = 1e6).
                let ratio = h / Heap::new(&p, theta).unwrap().thickness();
                let tolerance = if p.delta() >= 1e-3 { 1e-5f64 } else { 1e-3 }.max(1e-13 / ratio);
                assert!(e <= tolerance, "{p:?} h = {h}: {e:e}");
            }
            let phi0 = p.phi_m + 0.3 * p.delta();
            let uniform = gravity::phi_top_uniform(&p, h, phi0).unwrap();
            assert!(uniform.phi.is_finite() && uniform.phi > 0.0 && uniform.phi <= phi0);
            if h / l0 > 40.0 {
                let law = gravity_limits::phi_top_deep_moving(&p, h, phi0).unwrap();
                assert!(relative(uniform.phi, law.leading) <= 1e-14);
            }
            let s = (p.mu * p.contact_stress_at_gap(1e-3 * (p.phi_max - phi0))).max(1e-3);
            match GravityShear::new(&closure, h, phi0, s).unwrap().solve() {
                Ok(solution) => {
                    assert!(
                        solution.phi_top.phi.is_finite() && solution.velocity_drop.is_finite(),
                        "{p:?} h = {h}: {solution:?}"
                    );
                    assert!(solution.phi_top.phi > 0.0 && solution.phi_bottom.gap >= 0.0);
                }
                // φM − φ underflows in the static descent: a typed error; or u* underflows
                // and the layer would localize there: S refused with its range; or the layer
                // is thicker than the general path resolves (1e10 L0): h refused.
                Err(
                    Error::NoConvergence { .. }
                    | Error::NoSolution(_)
                    | Error::OutOfRange { name: "s", .. }
                    | Error::OutOfRange { name: "h", .. },
                ) if h > 700.0 * l0 => {}
                Err(e) => panic!("{p:?} h = {h}: {e}"),
            }
        }
    }
}

#[test]
fn dense_range_from_1e_minus_6_to_0_9() {
    let mut worst = 0.0f64;
    for delta in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.5, 0.9] {
        let p = Params { phi_m: 0.95 - delta, phi_max: 0.95, ..Params::default() };
        let closure = PaperClosure::new(p).unwrap();
        for f in [0.01, 0.5, 0.99] {
            let theta = heap::theta_min(&p).unwrap()
                + f * (heap::theta_max(&p).unwrap() - heap::theta_min(&p).unwrap());
            let exact = Heap::new(&p, theta).unwrap();
            let flow = FreeSurface::new(&closure, theta).unwrap();
            let e = relative(flow.flux().value, exact.flux())
                .max(relative(flow.surface_velocity().value, exact.surface_velocity()));
            assert!(e <= 1e-11, "Δ = {delta}: {e:e}");
            worst = worst.max(e);
        }
    }
    println!("Δ from 1e-6 to 0.9: heap numeric vs closed {worst:.1e}");
}
