//! A closure of your own, solved on a heap and on a vertical chute, next to the paper's.
//!
//! The closure here is a power law for the contact stress with a friction that grows
//! towards loose packings (u = φM − φ, Δ = φM − φm, r = (φ − φm)/(φM − φ) = (Δ − u)/u):
//!
//! - F(φ) = F0 r^a, so F′(φ) = F0 a r^(a−1) Δ/u² (zero at φm, infinite at φM like the
//!   paper's F0 ln(Δ/u));
//! - μ(φ) = μM + (μm − μM)(u/Δ)², from μm at φm to μM at φM;
//! - μT(φ) = μT0 (Δ/u)^b, and μN/μT constant.
//!
//! Why b = 6 and not the paper's 2: on a heap, F = F0 r lets the gap close only like
//! u ~ 1/z with depth (the paper's logarithmic F closes it exponentially), so
//! |V′| = (sF/(μT K))^{1/2} ~ z^{(1 − b)/2}; V(0) is finite only for b > 3 and the flux only
//! for b > 5. With b = 2 the solver's integrals diverge (the printed estimate shows it).
//!
//! Everything a flow needs comes from the [`Closure`] trait: implement its functions (and
//! their slopes), pass the closure to a problem type's `with_closure`, and call `solve()`,
//! which returns each value with its error estimate. The paper's closure at the same
//! parameters is solved the same way and also in closed form, for comparison.
//!
//!     cargo run --release --example user_closure
use granshear::prelude::*;

/// The power-law closure. Every method computes from the gap u = φM − φ that a
/// [`Compaction`] carries exactly, so nothing is lost near φM.
struct PowerLaw {
    params: Params,
    /// The exponent a of F = F0 r^a. a = 1 keeps F′(φm) = F0/Δ finite and non-zero; with
    /// a > 1, F′(φm) = 0 makes the heap's compaction law dφ/dz singular at the surface.
    exponent: f64,
    /// μ(φm), the loose end's friction.
    mu_loose: f64,
    /// The exponent b of μT = μT0 (Δ/u)^b.
    shear_exponent: f64,
}

impl PowerLaw {
    fn delta(&self) -> f64 {
        self.params.phi_max - self.params.phi_m
    }
    /// r = (φ − φm)/(φM − φ), written from u.
    fn ratio(&self, c: Compaction) -> f64 {
        (self.delta() - c.gap) / c.gap
    }
}

impl Closure for PowerLaw {
    fn phi_m(&self) -> f64 {
        self.params.phi_m
    }
    fn phi_max(&self) -> f64 {
        self.params.phi_max
    }
    fn contact_stress(&self, c: Compaction) -> f64 {
        self.params.f0 * self.ratio(c).powf(self.exponent)
    }
    fn contact_stress_slope(&self, c: Compaction) -> f64 {
        // dr/dφ = Δ/u².
        let a = self.exponent;
        self.params.f0 * a * self.ratio(c).powf(a - 1.0) * self.delta() / (c.gap * c.gap)
    }
    fn friction(&self, c: Compaction) -> f64 {
        let x = c.gap / self.delta();
        self.params.mu + (self.mu_loose - self.params.mu) * x * x
    }
    fn friction_slope(&self, c: Compaction) -> f64 {
        // dμ/dφ = −dμ/du.
        -2.0 * (self.mu_loose - self.params.mu) * c.gap / (self.delta() * self.delta())
    }
    fn shear_coefficient(&self, c: Compaction) -> f64 {
        self.params.mu_t0 * (self.delta() / c.gap).powf(self.shear_exponent)
    }
    fn shear_mobility(&self, c: Compaction) -> f64 {
        // μT^{−1/2} = (u/Δ)^{b/2} μT0^{−1/2}: finite where μT overflows.
        (c.gap / self.delta()).powf(0.5 * self.shear_exponent) / self.params.mu_t0.sqrt()
    }
    fn dilatancy(&self, _c: Compaction) -> f64 {
        self.params.dilatancy
    }
    fn dilatancy_slope(&self, _c: Compaction) -> f64 {
        0.0
    }
    fn free_surface_tan_range(&self) -> (f64, f64) {
        // μ is monotone between μM and μm and μN/μT is constant: the bounds are exact.
        let (high, low) = (self.mu_loose.max(self.params.mu), self.mu_loose.min(self.params.mu));
        (high, low + 1.0 / self.params.dilatancy)
    }
}

/// "value ± error" (or "(closed form)" when the method gives no estimate).
fn show(e: &Estimate) -> String {
    let unconverged = if e.converged { "" } else { " (not converged)" };
    match e.error_estimate {
        Some(err) => format!("{:.12} ± {err:.1e}{unconverged}", e.value),
        None => format!("{:.12} (closed form)", e.value),
    }
}

fn main() -> Result<()> {
    let params = Params::default();
    let power_law = PowerLaw { params, exponent: 1.0, mu_loose: 0.40, shear_exponent: 6.0 };
    let (low, high) = power_law.free_surface_tan_range();
    println!(
        "power law: F = F0 r^{}, μT = μT0 (Δ/u)^{}, μ from {} (φm) to {} (φM); heap stationary for {:.2}° < θ < {:.2}°",
        power_law.exponent,
        power_law.shear_exponent,
        power_law.mu_loose,
        params.mu,
        low.atan().to_degrees(),
        high.atan().to_degrees()
    );

    let theta = 25f64.to_radians();
    println!("\nheap at θ = 25°");
    let own = HeapFlow::with_closure(&power_law, theta)?;
    let reference = HeapFlow::new(&params, ClosureSpec::Paper, theta)?;
    let (own_heap, paper_heap) = (own.solve()?, reference.solve()?);
    let paper_exact = reference.closed_form().ok_or(Error::InvalidInput {
        name: "closure",
        reason: "the paper's closure has a closed form".to_string(),
    })??;
    println!("  V(0)    power law {}", show(&own_heap.surface_velocity));
    println!("          paper     {}", show(&paper_heap.surface_velocity));
    println!("          paper     {}", show(&paper_exact.surface_velocity));
    println!("  Q_heap  power law {}", show(&own_heap.flux));
    println!("          paper     {}", show(&paper_heap.flux));
    println!("          paper     {}", show(&paper_exact.flux));

    let depths = [0.0, 1.0, 2.0, 4.0, 8.0, 16.0];
    let own_profile = own.solver()?.profile(&depths)?;
    let paper_profile = reference.solver()?.profile(&depths)?;
    println!(
        "  profile (V error ≤ {:.1e} / {:.1e}):",
        own_profile.velocity_error, paper_profile.velocity_error
    );
    println!("     z/D   φ power law   V power law   φ paper       V paper");
    for (i, z) in depths.iter().enumerate() {
        let (own, paper) = (
            (own_profile.phi[i], own_profile.velocity[i]),
            (paper_profile.phi[i], paper_profile.velocity[i]),
        );
        println!("  {z:6.1}   {:.9}   {:.5e}   {:.9}   {:.5e}", own.0, own.1, paper.0, paper.1);
    }

    let (pressure, phi_w) = (3.0, 0.55);
    println!("\nchute at P = {pressure} ρgD F0, φw = {phi_w}");
    let own_chute = ChuteFlow::with_closure(&power_law, pressure, phi_w)?.solve()?;
    let reference = ChuteFlow::new(&params, ClosureSpec::Paper, pressure, phi_w)?;
    let paper_chute = reference.solve()?;
    for (label, own, paper) in [
        ("φ*   ", own_chute.plug_compaction, paper_chute.plug_compaction),
        ("z*   ", own_chute.plug_half_width, paper_chute.plug_half_width),
        ("zw−z*", own_chute.layer_width, paper_chute.layer_width),
    ] {
        println!("  {label}  power law {}\n         paper     {}", show(&own), show(&paper));
    }
    if let (Some(own), Some(paper)) = (own_chute.velocity_jump, paper_chute.velocity_jump) {
        println!("  Vplug−Vw  power law {}\n            paper     {}", show(&own), show(&paper));
    }
    if let Some(exact) = reference.closed_form().transpose()? {
        println!("  paper, closed form: zw−z* = {}", show(&exact.layer_width));
    }
    Ok(())
}
