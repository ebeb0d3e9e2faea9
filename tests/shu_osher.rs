//! The `shu_osher` scene (a Mach-3 shock running into a density wave, Shu & Osher 1989)
//! against the stored fine-grid reference (`data/reference/shu_osher.csv`, 64000 cells of the
//! crate's own MUSCL-Hancock grid solver averaged onto 16000):
//! - the default scheme (order 2, hllc) converges in L1 of every variable, at the measured
//!   rate;
//! - every solver at both orders runs it, conserves mass exactly and the energy (the piston's
//!   work booked) to round-off, and lands within its measured L1;
//! - a grid code at the same spacing (the reference solver on 4000 cells, 400 per unit
//!   length) has the larger error, as measured.
//!
//! Figures: docs/benchmarks/shu_osher.md.

use sphblast::config::SchemeConfig;
use sphblast::diagnostics::l1_errors;
use sphblast::reference::finite_volume::{FvOptions, shu_osher_reference, solve_shu_osher};
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{self, SceneKind, SceneParams};

/// L1 of (ρ, u, p) of a run at N particles per unit length, and its mass and energy drifts.
fn run(n: usize, solver: RiemannSolverKind, order: u8) -> ([f64; 3], f64, f64) {
    let scene = scenes::build(SceneKind::ShuOsher, &SceneParams { particles: n, ..SceneParams::default() }).unwrap();
    let mut sim = scene.start(SchemeConfig { solver, order, ..SchemeConfig::default() }).unwrap();
    sim.advance_to(scene.t_end).unwrap();
    let l1 = l1_errors(&sim, &scene.reference, scene.window).expect("a reference at t = 1.8");
    // The drifts book the piston's work and momentum (Simulation::drift).
    let d = sim.drift();
    ([l1.rho, l1.u, l1.p], d.mass, d.energy)
}

#[test]
fn the_default_scheme_converges_to_the_reference() {
    let ns = [100, 200, 400];
    let r: Vec<[f64; 3]> = ns.iter().map(|&n| run(n, RiemannSolverKind::Hllc, 2).0).collect();
    for (n, l) in ns.iter().zip(&r) {
        println!("shu_osher hllc order 2 N = {n}: L1 rho {:.3e} u {:.3e} p {:.3e}", l[0], l[1], l[2]);
    }
    for k in 0..3 {
        let q = (r[0][k] / r[2][k]).log2() / 2.0;
        println!("  variable {k}: observed order over N = 100..400: {q:.2}");
        // Measured 1.02 (ρ), 1.10 (u), 1.10 (p) (and 0.96, 1.50, 1.38 from 400 to 800): the
        // shock and the steepened waves behind it hold it near 1.
        assert!(q > 0.75, "variable {k}: order {q:.2} ({:?})", r.iter().map(|l| l[k]).collect::<Vec<_>>());
    }
    // Measured at N = 400: 7.96e-4, 3.56e-4, 1.65e-3 (bounds 1.25 times that).
    for (k, bound) in [1.0e-3, 4.45e-4, 2.06e-3].into_iter().enumerate() {
        assert!(r[2][k] < bound, "variable {k}: L1 {:.3e} at N = 400", r[2][k]);
    }
}

#[test]
fn every_solver_and_order_runs_it_and_conserves() {
    // L1 ρ at N = 100, measured: order 1 llf/hll/exact/hllc, then order 2.
    let cases = [
        (RiemannSolverKind::Llf, 1, 6.90e-2),
        (RiemannSolverKind::Hll, 1, 6.87e-2),
        (RiemannSolverKind::Exact, 1, 1.83e-2),
        (RiemannSolverKind::Hllc, 1, 1.82e-2),
        (RiemannSolverKind::Llf, 2, 5.79e-3),
        (RiemannSolverKind::Hll, 2, 5.46e-3),
        (RiemannSolverKind::Exact, 2, 3.28e-3),
        (RiemannSolverKind::Hllc, 2, 3.26e-3),
    ];
    for (solver, order, measured) in cases {
        let (l1, dm, de) = run(100, solver, order);
        println!(
            "{} order {order}: L1 rho {:.3e} u {:.3e} p {:.3e}; drifts mass {dm:.1e} energy {de:.1e}",
            solver.name(),
            l1[0],
            l1[1],
            l1[2]
        );
        assert!(l1.iter().all(|v| v.is_finite()));
        assert!(l1[0] < 1.25 * measured, "{} order {order}: L1 rho {:.3e} against {measured:.1e} measured", solver.name(), l1[0]);
        assert_eq!(dm, 0.0, "mass");
        assert!(de.abs() < 1e-12, "energy drift {de:e} (the piston's work is booked)");
    }
}

/// The grid code at the same spacing: the reference solver (MUSCL-Hancock, HLLC, van Leer on
/// characteristic variables, CFL 0.8) on 4000 cells, 400 per unit length, is 2.25e-3 / 3.54e-4
/// / 1.97e-3 from the table (normalised by the window's length 10, as the SPH L1 is); the SPH
/// run at N = 400 (5894 particles: the 2294 behind the shock include the gas the piston
/// pushes in) measured 7.96e-4 / 3.56e-4 / 1.65e-3: 2.8 times below it in ρ, below it in p,
/// level in u.
#[test]
fn a_grid_code_at_the_same_spacing_has_the_larger_density_error() {
    let table = shu_osher_reference().restrict(4000).unwrap();
    let grid = solve_shu_osher(4000, FvOptions::default()).unwrap();
    let d = grid.l1_difference(&table).unwrap().map(|v| v / 10.0);
    let (sph, _, _) = run(400, RiemannSolverKind::Hllc, 2);
    println!(
        "grid 4000 cells: L1 rho {:.3e} u {:.3e} p {:.3e}; SPH N = 400: {:.3e} {:.3e} {:.3e}",
        d[0], d[1], d[2], sph[0], sph[1], sph[2]
    );
    assert!(sph[0] < 0.5 * d[0] && sph[2] < d[2], "SPH {sph:?} against the grid code's {d:?}");
}

/// An end time past the shock's arrival at the right wall is refused with the allowed range;
/// one that is not the reference's runs without a reference.
#[test]
fn end_times_are_checked() {
    let p = |t: f64| SceneParams { particles: 50, t_end: Some(t), ..SceneParams::default() };
    let e = scenes::build(SceneKind::ShuOsher, &p(3.0)).unwrap_err().to_string();
    assert!(e.contains("t_end") && e.contains("2.4"), "{e}");
    let s = scenes::build(SceneKind::ShuOsher, &p(2.4)).unwrap();
    assert!(matches!(s.reference, scenes::Reference::None));
}
