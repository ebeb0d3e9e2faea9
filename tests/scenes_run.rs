//! Every scene with every solver runs to its end time with ρ > 0, p ≥ 0 and finite values
//! (except the pairs that tests/hard_cases.rs shows stop with a clear error), and the frozen
//! buffers of the free-end scenes are never reached.

use sphblast::config::{Mode, SchemeConfig};
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{SceneKind, SceneParams, build};
use sphblast::simulation::Simulation;

#[test]
fn every_scene_and_solver_runs_to_the_end() {
    // The radial blasts (their own energy, JWL products that the exact solver refuses, long
    // default end times) are run by tests/scenes_blast.rs.
    for kind in SceneKind::ALL.into_iter().filter(|k| !matches!(k, SceneKind::Sedov | SceneKind::FreeAir)) {
        for solver in RiemannSolverKind::ALL {
            let scene = build(kind, &SceneParams { particles: 150, ..Default::default() }).unwrap();
            let mut sim = Simulation::new(scene.setup.clone(), SchemeConfig { solver, ..SchemeConfig::first_order() }).unwrap();
            if let Some(m) = scene.charge_material {
                sim.deposit_energy(m, 1e6).unwrap();
            }
            let run = sim.advance_to(scene.t_end);
            run.unwrap_or_else(|e| panic!("{} {}: {e}", kind.name(), solver.name()));
            assert_eq!(sim.time(), scene.t_end, "must land exactly on t_end");
            let p = sim.particles();
            for i in 0..p.len() {
                let pr = sim.pressure(i);
                assert!(p.rho[i] > 0.0 && p.rho[i].is_finite(), "{} {}: rho[{i}] = {}", kind.name(), solver.name(), p.rho[i]);
                assert!(pr >= 0.0 && pr.is_finite(), "{} {}: p[{i}] = {pr}", kind.name(), solver.name());
                assert!(p.u[i][0].is_finite() && p.energy[i].is_finite());
            }
            let d = sim.drift();
            assert!(d.momentum.abs() < 1e-12 && d.energy.abs() < 1e-12, "{} {}: drift {d:?}", kind.name(), solver.name());
        }
    }
}

#[test]
fn buffers_are_never_reached() {
    // The active region is sized from the exact wave speeds: the particles next to the
    // frozen buffers must still hold their initial state at t_end.
    for kind in [
        SceneKind::Sod,
        SceneKind::Sjogreen,
        SceneKind::BlastLeft,
        SceneKind::BlastRight,
        SceneKind::Collision,
        SceneKind::Leblanc,
        SceneKind::Vacuum,
        SceneKind::Noh,
        SceneKind::Blast1e10,
        SceneKind::Mach100,
    ] {
        for solver in RiemannSolverKind::ALL {
            let scene = build(kind, &SceneParams { particles: 400, ..Default::default() }).unwrap();
            let init = scene.setup.particles.clone();
            let mut sim = Simulation::new(scene.setup.clone(), SchemeConfig { solver, ..SchemeConfig::first_order() }).unwrap();
            sim.advance_to(scene.t_end).unwrap_or_else(|e| panic!("{} {}: {e}", kind.name(), solver.name()));
            let p = sim.particles();
            let n = p.len();
            let first_active = p.role.iter().position(|r| *r == sphblast::particles::Role::Active).unwrap();
            let last_active = n - 1 - p.role.iter().rev().position(|r| *r == sphblast::particles::Role::Active).unwrap();
            // Noh has a wall on the left: only its right end has a buffer.
            let ends = if kind == SceneKind::Noh { vec![last_active] } else { vec![first_active, last_active] };
            for i in ends {
                let j = i;
                let rel = (p.rho[i] - init.rho[j]).abs() / init.rho[j];
                // Measured at N = 400: < 5e-8 for sod and the blasts. The fast outer states of
                // sjogreen (|u| = 2) and collision (u = 19.6) carry start-up noise (the volume
                // equation is not Galilean invariant, docs/method.md §3.4): up to 7.9e-3 and 8.0e-4.
                // A wave reaching the buffer would change the density by O(1).
                let bound = match kind {
                    SceneKind::Sjogreen => 2e-2,
                    SceneKind::Collision => 2e-3,
                    _ => 1e-6,
                };
                let bound = new_bound(kind, bound);
                assert!(
                    rel < bound,
                    "{} {}: particle {i} next to a buffer disturbed (rel. density change {rel:e})",
                    kind.name(),
                    solver.name()
                );
            }
        }
    }
}

/// Bounds of the relative density change next to a buffer for the scenes added in issue 4,
/// measured at N = 400 (the largest over the three solvers is given).
/// Like sjogreen and collision, the fast outer states carry start-up noise of the volume
/// equation (not Galilean invariant, docs/method.md §3.4): vacuum (|u| = 4) measured 8.7e-2 at
/// both ends, mach100 (left state u = 98.6) 1.09e-1 at its left end, the cold noh inflow
/// (u = -1) 7.6e-4; leblanc 4.0e-13, blast_1e10 1.9e-8. A wave reaching a buffer changes
/// the density by O(1). These bounds see only the particle next to each buffer: further in,
/// the supersonic outer states of vacuum and mach100 carry O(1) noise (an instability of
/// uniform supersonic flow, `supersonic_uniform_flow_stays_uniform` below), so this test
/// guards the buffers, not the scheme's Galilean invariance.
fn new_bound(kind: SceneKind, old: f64) -> f64 {
    match kind {
        SceneKind::Vacuum => 0.15,
        SceneKind::Mach100 => 0.2,
        SceneKind::Noh => 2e-3,
        _ => old,
    }
}

#[test]
#[ignore = "prints the measured buffer disturbances of new_bound"]
fn print_buffer_disturbance() {
    for kind in [SceneKind::Leblanc, SceneKind::Vacuum, SceneKind::Noh, SceneKind::Blast1e10, SceneKind::Mach100] {
        for solver in RiemannSolverKind::ALL {
            let scene = build(kind, &SceneParams { particles: 400, ..Default::default() }).unwrap();
            let init = scene.setup.particles.clone();
            let mut sim = Simulation::new(scene.setup.clone(), SchemeConfig { solver, ..SchemeConfig::first_order() }).unwrap();
            sim.advance_to(scene.t_end).unwrap();
            let p = sim.particles();
            let a = p.role.iter().position(|r| *r == sphblast::particles::Role::Active).unwrap();
            let b = p.len() - 1 - p.role.iter().rev().position(|r| *r == sphblast::particles::Role::Active).unwrap();
            let d = |i: usize| (p.rho[i] - init.rho[i]).abs() / init.rho[i];
            println!("{} {}: first {:e} last {:e}", kind.name(), solver.name(), d(a), d(b));
        }
    }
}

/// Largest |ρ − 1| after translating the uniform state (1, u, p) with the `riemann` scene at
/// `particles` (N) particles per unit length.
fn uniform_flow_deviation(u: f64, p: f64, t_end: f64, solver: RiemannSolverKind, particles: usize) -> Result<f64, String> {
    uniform_flow_deviation_of(u, p, t_end, SchemeConfig { solver, ..SchemeConfig::first_order() }, particles)
}

/// [`uniform_flow_deviation`] with a whole configuration.
fn uniform_flow_deviation_of(u: f64, p: f64, t_end: f64, cfg: SchemeConfig, particles: usize) -> Result<f64, String> {
    let riemann = sphblast::scenes::RiemannSpec { left: [1.0, u, p], right: [1.0, u, p], x0: 0.5 };
    let params = SceneParams { particles, t_end: Some(t_end), riemann, ..Default::default() };
    let scene = build(SceneKind::Riemann, &params).unwrap();
    let mut sim = Simulation::new(scene.setup.clone(), cfg).unwrap();
    sim.advance_to(scene.t_end).map_err(|e| e.to_string())?;
    Ok(sim.particles().rho.iter().map(|r| (r - 1.0).abs()).fold(0.0, f64::max))
}

#[test]
fn subsonic_uniform_flow_stays_uniform() {
    // Measured at N = 400: 8e-14 to 7e-13 over the solvers (u = −1 with p = 1 and p = 0.4,
    // Mach 0.85 and 1.34); an instability of the volume equation would grow to O(1)
    // (the supersonic test below).
    for solver in RiemannSolverKind::ALL {
        for (u, p, t) in [(-1.0, 1.0, 0.6), (-1.0, 0.4, 0.4)] {
            let d = uniform_flow_deviation(u, p, t, solver, 400).unwrap();
            assert!(d < 1e-10, "{} u = {u}, p = {p}: max |rho - 1| = {d:e}", solver.name());
        }
    }
}

#[test]
fn supersonic_uniform_flow_stays_uniform() {
    // Order 2 (the face form, frame independent): round-off, like the subsonic test, up to
    // u = 50 (Mach 42 at p = 1; Mach 67 at p = 0.4).
    for u in [-4.0, -50.0] {
        for solver in RiemannSolverKind::ALL {
            let cfg = SchemeConfig { solver, order: 2, ..SchemeConfig::first_order() };
            let d = uniform_flow_deviation_of(u, 0.4, 2.0 / u.abs(), cfg, 400);
            assert!(matches!(d, Ok(d) if d < 1e-12), "u = {u}, {}: max |rho - 1| = {d:?}", solver.name());
        }
    }
}

/// Order 1 in the corrected mode runs the face form (src/scheme/face.rs), frame independent
/// with every solver: uniform supersonic flow stays at round-off, like the subsonic test.
#[test]
fn supersonic_uniform_flow_stays_uniform_at_order_1() {
    for u in [-4.0, -50.0] {
        for solver in RiemannSolverKind::ALL {
            let d = uniform_flow_deviation(u, 0.4, 2.0 / u.abs(), solver, 400);
            assert!(matches!(d, Ok(d) if d < 1e-12), "u = {u}, {}: max |rho - 1| = {d:?}", solver.name());
        }
    }
}

/// The known defect of the paper's pair form (`mode paper`, docs/benchmarks/hard_cases.md,
/// "Uniform supersonic flow"): its volume row is not zeroth-order consistent, so uniform
/// supersonic flow turns into O(1) density noise. The paper's scheme is kept as published, so
/// this test bounds the defect (measured at N = 400, u = −4, p = 0.4, Mach 5.35, t = 0.1; the
/// bounds are 1.25 times the measured values, so a worsening fails) and the run must finish.
#[test]
fn supersonic_uniform_flow_in_the_paper_mode_stays_within_its_known_defect() {
    for (solver, measured) in PAPER_MODE_DEFECT {
        let cfg = SchemeConfig { solver, ..SchemeConfig::for_mode(Mode::Paper) };
        let d = uniform_flow_deviation_of(-4.0, 0.4, 0.1, cfg, 400);
        eprintln!("{}: max |rho - 1| = {d:?} (measured {measured})", solver.name());
        assert!(matches!(d, Ok(d) if d < 1.25 * measured), "{}: max |rho - 1| = {d:?}, bound {}", solver.name(), 1.25 * measured);
    }
}

/// Measured max |ρ − 1| of the paper mode's pair form in the test above.
const PAPER_MODE_DEFECT: [(RiemannSolverKind, f64); 3] =
    [(RiemannSolverKind::Llf, 2.47), (RiemannSolverKind::Hll, 3.34), (RiemannSolverKind::Exact, 6.54)];

#[test]
#[ignore = "prints the uniform-flow table of docs/benchmarks/hard_cases.md"]
fn print_uniform_flow_deviation() {
    for (u, p, t) in [(-1.0, 1.0, 0.6), (-1.0, 0.4, 0.4), (-2.0, 0.4, 0.2), (-4.0, 0.4, 0.1), (-8.0, 0.4, 0.05)] {
        for solver in RiemannSolverKind::ALL {
            for n in [400, 1600] {
                let d = uniform_flow_deviation(u, p, t, solver, n);
                println!("u = {u}, p = {p}, t = {t}, {} N = {n}: max |rho - 1| = {d:?}", solver.name());
            }
        }
    }
}

/// The riemann scene scores a boosted problem like the problem at rest, also when its two
/// states move at different velocities: its window moves by (u_L + u_R)/2 t. The double
/// rarefaction (1, −2, 0.4) | (1, 2, 0.4) boosted by 5 and 20 gives the L1 of the run at rest
/// to round-off (measured ≤ 1.2e-13 relative at N = 200) with the same step count; before the
/// window moved only for equal velocities, and the boost by 20 had no particle in it.
#[test]
fn a_boosted_riemann_problem_is_scored_like_the_one_at_rest() {
    let run = |u0: f64| {
        let mut params = SceneParams::for_scene(SceneKind::Riemann);
        params.particles = 200;
        params.t_end = Some(0.15);
        params.riemann.left = [1.0, -2.0 + u0, 0.4];
        params.riemann.right = [1.0, 2.0 + u0, 0.4];
        let scene = build(SceneKind::Riemann, &params).unwrap();
        let mut sim = scene.start(SchemeConfig::default()).unwrap();
        sim.advance_to(scene.t_end).unwrap();
        let l1 = sphblast::diagnostics::l1_errors(&sim, &scene.reference, scene.window_at(sim.time())).expect("particles in the window");
        (l1, sim.stats().steps)
    };
    let (rest, steps) = run(0.0);
    for u0 in [5.0, 20.0] {
        let (l1, s) = run(u0);
        assert_eq!(s, steps, "u0 = {u0}: steps");
        for (a, b) in [(l1.rho, rest.rho), (l1.u, rest.u), (l1.p, rest.p)] {
            assert!((a / b - 1.0).abs() < 1e-9, "u0 = {u0}: L1 {a} against {b} at rest");
        }
    }
}
