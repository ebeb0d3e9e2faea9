//! The error measures every accuracy bound relies on, on states set by hand:
//! `diagnostics::l1_errors` (the volume-weighted L1 norm per variable over a window) and the
//! contact measures `contact_eps_overshoot` and `contact_width`.

use nalgebra::SVector;
use sphblast::boundary::Boundaries;
use sphblast::config::SchemeConfig;
use sphblast::diagnostics::{contact_eps_overshoot, contact_width, l1_errors};
use sphblast::eos::Material;
use sphblast::particles::{Particles, Role};
use sphblast::reference::riemann::ExactRiemann;
use sphblast::riemann::exact::GasSide;
use sphblast::scenes::Reference;
use sphblast::simulation::{Setup, Simulation};

const GAMMA: f64 = 1.4;

/// N particles of width 1/N on [0, 1] at time `t`, particle i at x_i = (i + 1/2)/N with the
/// state `state(x_i) = (rho, u, eps)` and mass rho/N (so its thickness is exactly 1/N).
fn simulation(n: usize, t: f64, state: impl Fn(f64) -> (f64, f64, f64)) -> Simulation {
    let dx = 1.0 / n as f64;
    let mut p = Particles::<1>::default();
    for i in 0..n {
        let x = (i as f64 + 0.5) * dx;
        let (rho, u, eps) = state(x);
        p.push(SVector::from([x]), SVector::from([u]), rho * dx, rho, eps, 0, Role::Active);
    }
    let mut setup = Setup::planar(p, vec![Material::ideal("gas", GAMMA)], Boundaries::free());
    setup.time = t;
    Simulation::new(setup, SchemeConfig::default()).expect("a valid hand-made state")
}

fn side(rho: f64, u: f64, p: f64) -> GasSide {
    GasSide { rho, u, p, gamma: GAMMA }
}

fn uniform_reference(rho: f64, u: f64, p: f64) -> Reference {
    Reference::Riemann(ExactRiemann::new(side(rho, u, p), side(rho, u, p), 0.5))
}

fn sod() -> ExactRiemann {
    ExactRiemann::new(side(1.0, 0.0, 1.0), side(0.125, 0.0, 0.1), 0.5)
}

/// The exact sod state at (x, t) as (rho, u, eps).
fn sod_state(x: f64, t: f64) -> (f64, f64, f64) {
    let s = sod().sample(x, t);
    (s.rho, s.u, s.p / ((GAMMA - 1.0) * s.rho))
}

#[test]
fn l1_of_a_constant_offset_is_the_offset_per_variable() {
    // State (1, 0, p = 1) against the reference (1.5, 0.2, 2): every particle is off by the
    // same amount, so L1 is that amount on any window the particles tile.
    let sim = simulation(100, 0.1, |_| (1.0, 0.0, 1.0 / ((GAMMA - 1.0) * 1.0)));
    let reference = uniform_reference(1.5, 0.2, 2.0);
    let eps_offset = 1.0 / (GAMMA - 1.0) - 2.0 / ((GAMMA - 1.0) * 1.5);
    for window in [(0.0, 1.0), (0.0, 0.5), (0.25, 0.5)] {
        let e = l1_errors(&sim, &reference, window).unwrap();
        for (name, got, want) in [("rho", e.rho, 0.5), ("u", e.u, 0.2), ("p", e.p, 1.0), ("eps", e.eps, eps_offset.abs())] {
            assert!((got - want).abs() < 1e-13, "{name} on {window:?}: {got} != {want}");
        }
    }
}

#[test]
fn l1_is_the_integral_of_the_error_over_the_window() {
    // rho = 1 + x, eps = 2.5/(1 + x): p = 1 everywhere. Against (1, 0, 1):
    // L1(rho) = ∫_0^1 x dx = 1/2 (the midpoint sum is exact for a linear function),
    // L1(p) = 0, L1(eps) = 2.5 ∫_0^1 (1 − 1/(1 + x)) dx = 2.5 (1 − ln 2) (midpoint error O(1/N²)).
    // On [0.5, 1], L1(rho) = 2 ∫_0.5^1 x dx = 3/4.
    let n = 400;
    let sim = simulation(n, 0.1, |x| (1.0 + x, 0.0, 2.5 / (1.0 + x)));
    let reference = uniform_reference(1.0, 0.0, 1.0);
    let e = l1_errors(&sim, &reference, (0.0, 1.0)).unwrap();
    assert!((e.rho - 0.5).abs() < 1e-13, "L1 rho = {}", e.rho);
    assert!(e.u == 0.0 && e.p < 1e-14, "L1 u = {}, p = {}", e.u, e.p);
    let eps_exact = 2.5 * (1.0 - 2f64.ln());
    // Midpoint rule: |error| ≤ max|f''| /24 / N² = 2.5 · 2 / 24 / N² (f = 2.5/(1+x), f'' ≤ 5).
    assert!((e.eps - eps_exact).abs() < 5.0 / 24.0 / (n * n) as f64, "L1 eps = {} against {eps_exact}", e.eps);
    let half = l1_errors(&sim, &reference, (0.5, 1.0)).unwrap();
    assert!((half.rho - 0.75).abs() < 1e-13, "L1 rho on [0.5, 1] = {}", half.rho);
}

#[test]
fn l1_needs_a_reference_at_the_time() {
    let sim = simulation(10, 0.1, |_| (1.0, 0.0, 2.5));
    assert!(l1_errors(&sim, &Reference::None, (0.0, 1.0)).is_none());
}

#[test]
fn the_exact_state_has_no_contact_overshoot_and_a_sharp_contact() {
    let t = 0.2;
    let sim = simulation(800, t, |x| sod_state(x, t));
    let reference = Reference::Riemann(sod());
    let o = contact_eps_overshoot(&sim, &reference).unwrap();
    assert!(o.abs() < 1e-12, "overshoot of the exact state = {o}");
    assert_eq!(contact_width(&sim, &reference), Some(0));
}

#[test]
fn a_spike_at_the_contact_is_measured_and_one_far_from_it_is_not() {
    let t = 0.2;
    let star = sod().star();
    let xc = 0.5 + star.u * t;
    let n = 800;
    let dx = 1.0 / n as f64;
    let eps_high = sod_state(xc + 2.0 * dx, t).2;
    // A 5 % spike on the particle nearest the contact (right, hot side), and a 50 % one at
    // x = 0.95, beyond the shock (0.5 + 1.75 t = 0.85): outside the window.
    let sim = simulation(n, t, |x| {
        let (rho, u, eps) = sod_state(x, t);
        if (x - xc).abs() < 0.5 * dx {
            (rho, u, 1.05 * eps_high)
        } else if (x - 0.95).abs() < 0.5 * dx {
            (rho, u, 1.5 * eps)
        } else {
            (rho, u, eps)
        }
    });
    let reference = Reference::Riemann(sod());
    let o = contact_eps_overshoot(&sim, &reference).unwrap();
    assert!((o - 0.05).abs() < 1e-12, "overshoot = {o}, want 0.05");
}

#[test]
fn a_smeared_contact_counts_the_particles_of_its_ramp() {
    // Three particles on a linear ramp between the two star values (at 25, 50, 75 % of the
    // jump), one at 5 % (below the 10 % mark): width 3, and no overshoot.
    let t = 0.2;
    let xc = 0.5 + sod().star().u * t;
    let n = 800;
    let dx = 1.0 / n as f64;
    let (lo, hi) = (sod_state(xc - 10.0 * dx, t).2, sod_state(xc + 10.0 * dx, t).2);
    let k0 = ((xc - 0.5 * dx) / dx).round() as i64; // the particle index nearest xc
    let sim = simulation(n, t, |x| {
        let (rho, u, eps) = sod_state(x, t);
        let k = ((x - 0.5 * dx) / dx).round() as i64 - k0;
        match k {
            -2 => (rho, u, lo + 0.05 * (hi - lo)),
            -1 => (rho, u, lo + 0.25 * (hi - lo)),
            0 => (rho, u, lo + 0.50 * (hi - lo)),
            1 => (rho, u, lo + 0.75 * (hi - lo)),
            _ => (rho, u, eps),
        }
    });
    let reference = Reference::Riemann(sod());
    assert_eq!(contact_width(&sim, &reference), Some(3));
    assert!(contact_eps_overshoot(&sim, &reference).unwrap() < 1e-12);
}

#[test]
fn contact_measures_need_a_riemann_reference_after_t0() {
    let reference = Reference::Riemann(sod());
    let at_start = simulation(100, 0.0, |x| sod_state(x, 0.0));
    assert!(contact_eps_overshoot(&at_start, &reference).is_none());
    assert!(contact_width(&at_start, &reference).is_none());
    // A double rarefaction into vacuum has no contact.
    let vacuum = Reference::Riemann(ExactRiemann::new(side(1.0, -4.0, 0.4), side(1.0, 4.0, 0.4), 0.5));
    let sim = simulation(100, 0.1, |_| (1.0, 0.0, 1.0));
    assert!(contact_eps_overshoot(&sim, &vacuum).is_none());
    assert!(contact_eps_overshoot(&sim, &Reference::None).is_none());
}
