//! Radial (cylindrical and spherical) geometry of the scheme (docs/radial.md):
//!
//! * a uniform gas at rest between the centre and a wall stays at rest (the pressure
//!   gradient along r of a uniform pressure vanishes, also next to the centre);
//! * an irregular cloud of shells with random velocities, closed by the centre and a wall:
//!   mass exact, total energy to round-off, and the centre and the wall at rest do no work;
//! * the Sedov point blast against the exact solution (src/reference/sedov.rs): shock radius
//!   within 1 %, L1 errors of ρ that fall with resolution;
//! * the active front changes the result by round-off only and saves work.
//!
//! Bounds are 1.5x the measured values (2026-12-12; the Sedov figures are those of
//! docs/blast_validation.md, `cargo run --release --example blast_validation`).

use nalgebra::SVector;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sphblast::boundary::{Boundaries, End};
use sphblast::config::{Mode, SchemeConfig};
use sphblast::diagnostics;
use sphblast::eos::Material;
use sphblast::geometry::Geometry;
use sphblast::particles::{Particles, Role};
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{self, BlastSpec, Reference, SceneKind, SceneParams, measured_shock_radius};
use sphblast::simulation::{ActiveFront, Setup, Simulation};
use sphblast::state::Primitive;

const RADIAL: [Geometry; 2] = [Geometry::Cylindrical, Geometry::Spherical];

/// Shells [r_k, r_{k+1}] of the given edges, particle at the midpoint.
fn shells(geometry: Geometry, edges: &[f64], state: impl Fn(usize, f64) -> (f64, f64, f64)) -> Particles<1> {
    let mut p = Particles::<1>::default();
    for k in 0..edges.len() - 1 {
        let r = 0.5 * (edges[k] + edges[k + 1]);
        let (rho, u, eps) = state(k, r);
        p.push(SVector::from([r]), SVector::from([u]), rho * geometry.shell_volume(edges[k], edges[k + 1]), rho, eps, 0, Role::Active);
    }
    p
}

fn closed(geometry: Geometry, particles: Particles<1>, r_out: f64) -> Setup {
    Setup {
        particles,
        materials: vec![Material::ideal("gas", 1.4), Material::ideal("core", 1.4)],
        boundaries: Boundaries { left: End::wall(0.0), right: End::wall(r_out) },
        time: 0.0,
        geometry,
        active_front: None,
        merge: None,
        afterburn: None,
        burn: None,
    }
}

#[test]
fn uniform_gas_at_rest_stays_at_rest() {
    for geometry in RADIAL {
        for solver in RiemannSolverKind::ALL {
            for mode in Mode::ALL {
                if solver == RiemannSolverKind::Hllc && mode == Mode::Paper {
                    continue; // hllc is not one of the paper's pair solvers (an error)
                }
                let n = 60;
                let edges: Vec<f64> = (0..=n).map(|k| k as f64 / n as f64).collect();
                let p = shells(geometry, &edges, |_, _| (1.0, 0.0, 2.5));
                let mut sim =
                    Simulation::new(closed(geometry, p, 1.0), SchemeConfig { solver, ..SchemeConfig::first_order_in(mode) }).unwrap();
                for _ in 0..200 {
                    sim.step(f64::INFINITY).unwrap();
                }
                let ps = sim.particles();
                let umax = ps.u.iter().map(|u| u[0].abs()).fold(0.0, f64::max);
                let drho = ps.rho.iter().map(|r| (r - 1.0).abs()).fold(0.0, f64::max);
                // c = 1.18: 1e-13 c is round-off after 200 steps.
                assert!(umax < 1e-13 && drho < 1e-13, "{geometry} {solver:?} {mode:?}: |u| {umax:e}, |rho - 1| {drho:e}");
            }
        }
    }
}

#[test]
fn irregular_shells_conserve_mass_and_energy() {
    for geometry in RADIAL {
        for solver in RiemannSolverKind::ALL {
            let mut rng = ChaCha8Rng::seed_from_u64(11);
            let n = 200;
            let mut edges = vec![0.0];
            for _ in 0..n {
                let last = *edges.last().unwrap();
                edges.push(last + rng.random_range(0.6..1.4) / n as f64);
            }
            let r_out = *edges.last().unwrap() * (1.0 + 0.3 / n as f64);
            let states: Vec<(f64, f64, f64)> =
                (0..n).map(|_| (rng.random_range(0.5..2.0), rng.random_range(-0.3..0.3), rng.random_range(1.0..3.0))).collect();
            // The shell at the centre must not move inwards through it in the first steps.
            let p = shells(geometry, &edges, |k, _| if k == 0 { (states[k].0, 0.1, states[k].2) } else { states[k] });
            let mut sim = Simulation::new(closed(geometry, p, r_out), SchemeConfig { solver, ..SchemeConfig::first_order() }).unwrap();
            let e0 = sim.totals().energy;
            let m0 = sim.totals().mass;
            for _ in 0..300 {
                sim.step(f64::INFINITY).unwrap();
            }
            let t = sim.totals();
            let (_, e_bnd) = sim.boundary_inflow();
            let d = sim.drift();
            assert_eq!(t.mass, m0, "{geometry} {solver:?}: mass");
            assert!(d.energy.abs() < 1e-13, "{geometry} {solver:?}: energy drift {:e}", d.energy);
            // The centre and the wall are at rest: the energy booked through them is round-off
            // (the mirror pairs cancel), so the energy itself is conserved.
            assert!(e_bnd.abs() < 1e-12 * e0, "{geometry} {solver:?}: boundary energy {e_bnd:e} of {e0:e}");
            assert!(((t.energy - e0) / e0).abs() < 1e-12, "{geometry} {solver:?}: energy {} -> {}", e0, t.energy);
            // Something happened.
            let p = sim.particles();
            let moved = (0..n).map(|i| (p.u[i][0] - states[i].1).abs()).fold(0.0, f64::max);
            assert!(moved > 0.05, "{geometry} {solver:?}: velocities barely changed ({moved})");
        }
    }
}

struct SedovRun {
    shock_error: f64,
    l1_rho: f64,
    l1_p: f64,
    energy_drift: f64,
    particle_steps: u64,
    full_steps: u64,
    state: Vec<[f64; 4]>,
}

/// The `sedov` scene (E = 1, ρ0 = 1, N shells across R(1), wall at 1.25 R), with or without
/// its active front, run to t = 1; shock radius from `scenes::measured_shock_radius`, L1 from
/// `diagnostics::l1_errors` over [0, 1.25 R].
fn sedov(geometry: Geometry, n: usize, solver: RiemannSolverKind, front: bool) -> SedovRun {
    let params = SceneParams { particles: n, blast: BlastSpec { geometry, ..BlastSpec::default() }, ..SceneParams::default() };
    let mut scene = scenes::build(SceneKind::Sedov, &params).unwrap();
    if !front {
        scene.setup.active_front = None;
    }
    let Reference::Sedov(exact) = &scene.reference else { panic!("sedov has the exact Sedov reference") };
    let r_shock = exact.shock_radius(scene.t_end);
    let mut sim = Simulation::new(scene.setup.clone(), SchemeConfig { solver, ..SchemeConfig::first_order() }).unwrap();
    sim.deposit_energy(scene.charge_material.unwrap(), scene.charge_energy.unwrap()).unwrap();
    sim.advance_to(scene.t_end).unwrap();
    let l1 = diagnostics::l1_errors(&sim, &scene.reference, scene.window).unwrap();
    let ps = sim.particles();
    SedovRun {
        shock_error: measured_shock_radius(&sim, scene.ambient_pressure).unwrap() / r_shock - 1.0,
        l1_rho: l1.rho,
        l1_p: l1.p,
        energy_drift: sim.drift().energy,
        particle_steps: sim.stats().particle_steps,
        full_steps: sim.stats().steps * ps.len() as u64,
        state: (0..ps.len()).map(|i| [ps.x[i][0], ps.rho[i], ps.u[i][0], ps.energy[i]]).collect(),
    }
}

#[test]
fn sedov_shock_radius_and_convergence() {
    // Measured (docs/blast_validation.md; shock radius error at N = 200; L1 rho at 100 / 200):
    //   cylindrical llf +0.32 %, 0.0928 / 0.0489; spherical llf +0.49 %, 0.102 / 0.0537;
    //   spherical hll +0.45 %, 0.0927 / 0.0485.
    for (geometry, solver, l1_200) in [
        (Geometry::Cylindrical, RiemannSolverKind::Llf, 0.0489),
        (Geometry::Spherical, RiemannSolverKind::Llf, 0.0537),
        (Geometry::Spherical, RiemannSolverKind::Hll, 0.0485),
    ] {
        let coarse = sedov(geometry, 100, solver, false);
        let fine = sedov(geometry, 200, solver, false);
        assert!(fine.shock_error.abs() < 0.01, "{geometry} {solver:?}: shock radius off by {:+.3} %", 100.0 * fine.shock_error);
        assert!(fine.l1_rho < 1.5 * l1_200, "{geometry} {solver:?}: L1 rho {:.4e}", fine.l1_rho);
        // Measured ratio 1.9 for one doubling.
        assert!(coarse.l1_rho > 1.5 * fine.l1_rho, "{geometry} {solver:?}: L1 rho {:.4e} -> {:.4e}", coarse.l1_rho, fine.l1_rho);
        assert!(fine.l1_p < coarse.l1_p, "{geometry} {solver:?}: L1 p {:.4e} -> {:.4e}", coarse.l1_p, fine.l1_p);
        assert!(fine.energy_drift.abs() < 1e-13, "{geometry} {solver:?}: energy drift {:e}", fine.energy_drift);
    }
}

#[test]
fn active_front_changes_nothing_but_round_off_and_saves_work() {
    let full = sedov(Geometry::Spherical, 200, RiemannSolverKind::Llf, false);
    let front = sedov(Geometry::Spherical, 200, RiemannSolverKind::Llf, true);
    assert_eq!(full.full_steps, full.particle_steps);
    // Measured at N = 200: 53 % of the particle-steps (the domain is only 1.25 R).
    let share = front.particle_steps as f64 / front.full_steps as f64;
    assert!(share < 0.6, "active front computed {:.1} % of the particle-steps", 100.0 * share);
    let mut worst = 0.0f64;
    for (a, b) in full.state.iter().zip(&front.state) {
        for k in [0, 1, 3] {
            worst = worst.max((a[k] - b[k]).abs() / a[k].abs().max(1e-300));
        }
        worst = worst.max((a[2] - b[2]).abs() / 0.1);
    }
    // Measured 1.1e-12 (the undisturbed gas differs from the ambient state by round-off).
    assert!(worst < 1e-10, "active front changed the solution by {worst:e}");
}

/// 1 kg of TNT (JWL products at rest at ρ0 with E0) in air, `nc` uniform shells across the
/// charge and the same spacing in the air out to `r_out`.
fn tnt_in_air(nc: usize, r_out: f64, merge: bool) -> Simulation {
    use sphblast::eos::Jwl;
    use sphblast::simulation::MergeRule;
    let g = Geometry::Spherical;
    let jwl = Jwl::tnt();
    let rc = (3.0 / (4.0 * std::f64::consts::PI * jwl.rho0)).cbrt();
    let (rho_a, p_a) = (1.225, 101325.0);
    let eps_a = p_a / (0.4 * rho_a);
    let dr = rc / nc as f64;
    let n = (r_out / dr).round() as usize;
    let edges: Vec<f64> = (0..=n).map(|k| k as f64 * dr).collect();
    let mut p = shells(g, &edges, |k, _| if k < nc { (jwl.rho0, 0.0, jwl.initial_specific_energy()) } else { (rho_a, 0.0, eps_a) });
    for k in 0..nc {
        p.material[k] = 1;
    }
    let setup = Setup {
        particles: p,
        materials: vec![Material::ideal("air", 1.4), Material::jwl("tnt", jwl)],
        boundaries: Boundaries { left: End::wall(0.0), right: End::wall(edges[n]) },
        time: 0.0,
        geometry: g,
        active_front: Some(ActiveFront::new(Primitive { rho: rho_a, u: 0.0, p: p_a, eps: eps_a }, (1.4 * p_a / rho_a).sqrt())),
        merge: merge.then_some(MergeRule {
            dr0: dr,
            growth: 0.0,
            fraction: 0.25,
            hot_density: 0.0,
            hot_fraction: 0.0,
            trail: 0.0,
            trail_fraction: 0.0,
        }),
        afterburn: None,
        burn: None,
    };
    Simulation::new(setup, SchemeConfig { solver: RiemannSolverKind::Hll, ..SchemeConfig::first_order() }).unwrap()
}

#[test]
fn merging_thin_shells_conserves_and_saves_steps() {
    // The air swept outwards from the charge surface thins like 1/r²: without merging, the
    // first air shells set Δt (measured: 243 502 steps to 0.55 ms with 20 shells across the
    // charge, 5 225 with merging, peak overpressure at 1 m 877.9 vs 877.4 kPa).
    let t_end = 6e-5;
    let mut plain = tnt_in_air(10, 0.4, false);
    let mut merged = tnt_in_air(10, 0.4, true);
    plain.advance_to(t_end).unwrap();
    merged.advance_to(t_end).unwrap();
    let (sp, sm) = (plain.stats(), merged.stats());
    assert!(sm.merges > 0, "no merges");
    assert!(sm.steps * 5 < sp.steps, "steps {} (merging) vs {} (plain)", sm.steps, sp.steps);
    assert!((merged.totals().mass / plain.totals().mass - 1.0).abs() < 1e-14);
    assert!(merged.drift().energy.abs() < 1e-13, "energy drift {:e}", merged.drift().energy);
    assert!(merged.particles().len() + sm.merges as usize == plain.particles().len());
    // The air shock is where it was without merging: outermost particle with p > 2 p_a.
    let front =
        |s: &Simulation| (0..s.particles().len()).rev().find(|&i| s.pressure(i) > 2.0 * 101325.0).map(|i| s.particles().x[i][0]).unwrap();
    let (fp, fm) = (front(&plain), front(&merged));
    assert!((fm / fp - 1.0).abs() < 0.02, "shock at {fm} (merging) vs {fp} (plain)");
}
