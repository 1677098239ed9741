//! The heap closed forms after the fast angle path (issue 6): every case of the mpmath
//! references within 1e-14 relative, including θ within 1e-9 of θmin and θmax, and the
//! angle sweep identical to one `Heap` per angle.

mod common;

use common::{load, relative_error};
use granshear::analytic::heap::{self, Heap};

fn worst(quantity: &str, value: impl Fn(&Heap) -> f64) -> (f64, String) {
    let mut worst = (0.0f64, String::new());
    for case in load(quantity).cases {
        let theta = case.inputs.theta.expect("heap cases have theta");
        let got = value(&Heap::new(&case.params, theta).unwrap());
        let e = relative_error(got, case.value.expect("closed forms always have a value"));
        if e > worst.0 {
            worst = (e, format!("{} {}", case.set, case.note));
        }
    }
    worst
}

#[test]
fn heap_flux_and_surface_velocity_within_1e_14_of_mpmath() {
    for (quantity, f) in [
        ("heap-flux", Heap::flux as fn(&Heap) -> f64),
        ("heap-surface-velocity", Heap::surface_velocity),
        ("heap-thickness", Heap::thickness),
    ] {
        let (e, at) = worst(quantity, f);
        println!("{quantity}: worst relative error {e:.2e} ({at})");
        assert!(e <= 1e-14, "{quantity}: {e:e} at {at}");
    }
}

#[test]
fn angle_sweep_equals_one_heap_per_angle() {
    for case in load("heap-flux").cases {
        let theta = case.inputs.theta.unwrap();
        let row = heap::angle_sweep(&case.params, &[theta]).unwrap()[0];
        let one = Heap::new(&case.params, theta).unwrap();
        assert_eq!(
            (row.flux, row.surface_velocity, row.thickness),
            (one.flux(), one.surface_velocity(), one.thickness())
        );
    }
}

#[test]
fn angle_sweep_rejects_an_angle_out_of_range() {
    let p = granshear::Params::default();
    assert!(heap::angle_sweep(&p, &[0.45, 0.7]).is_err());
}

#[test]
fn the_batch_kernel_is_within_1e_14_of_mpmath_and_refuses_what_heap_refuses() {
    use granshear::analytic::heap_batch::{HeapColumn, HeapKernel};
    for (quantity, column) in [
        ("heap-flux", HeapColumn::Flux),
        ("heap-surface-velocity", HeapColumn::SurfaceVelocity),
        ("heap-thickness", HeapColumn::Thickness),
    ] {
        let mut worst = 0.0f64;
        for case in load(quantity).cases {
            let theta = case.inputs.theta.expect("heap cases have theta");
            let kernel = HeapKernel::new(&case.params, column).unwrap();
            let got = kernel.at(theta).expect("reference angles are inside (θmin, θmax)");
            worst = worst.max(relative_error(got, case.value.unwrap()));
        }
        println!("{quantity}: batch kernel worst relative error {worst:.2e}");
        assert!(worst <= 1e-14, "{quantity}: {worst:e}");
    }
    let p = granshear::Params::default();
    let kernel = HeapKernel::new(&p, HeapColumn::Flux).unwrap();
    let (low, high) = (p.mu.atan(), (p.mu + 1.0 / p.dilatancy).atan());
    for outside in [low - 1e-3, high + 1e-3, f64::NAN] {
        assert_eq!(kernel.at(outside), None, "θ = {outside}");
        assert!(Heap::new(&p, outside).is_err());
    }
}
