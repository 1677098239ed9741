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
