//! The second-order face form (`order = 2`, src/scheme/face.rs): frame independence,
//! conservation, accuracy against exact solutions, convergence, the hard cases, bitwise
//! independence of the thread count.
//!
//! The bounds are the values measured at the resolution named (docs/benchmarks/second_order.md)
//! times a headroom; the figures are printed by `cargo test --release --test second_order --
//! --ignored --nocapture print_second_order_table`.

// The hard-case runner of `sphblast bench --hard` (binary-only, not in the library).
#[allow(dead_code)]
#[path = "../src/cli/lab/stability.rs"]
mod stability;

use sphblast::config::{Limiter, SchemeConfig};
use sphblast::diagnostics::{self, L1};
use sphblast::riemann::RiemannSolverKind::{self, Exact, Hll, Hllc, Llf};
use sphblast::scenes::{self, HARD_CASES, Layout, RiemannSpec, SceneKind, SceneParams};
use sphblast::simulation::Simulation;
use stability::run_case;
use std::sync::Arc;

fn order2(solver: RiemannSolverKind) -> SchemeConfig {
    SchemeConfig { solver, order: 2, ..SchemeConfig::default() }
}

/// Run `kind` at `n` and return the simulation, its L1 errors over the scene's window (or the
/// window shifted by `shift`) and the step count.
fn run(kind: SceneKind, params: SceneParams, cfg: SchemeConfig, shift: f64) -> (Simulation, L1, u64) {
    let scene = scenes::build(kind, &params).unwrap();
    let mut sim = Simulation::new(scene.setup.clone(), cfg).unwrap();
    sim.advance_to(scene.t_end).unwrap();
    let (a, b) = scene.window;
    let l1 = diagnostics::l1_errors(&sim, &scene.reference, (a + shift, b + shift)).expect("a reference");
    let steps = sim.stats().steps;
    (sim, l1, steps)
}

fn params(n: usize) -> SceneParams {
    SceneParams { particles: n, ..SceneParams::default() }
}

/// Largest |ρ − 1| after translating the uniform state (1, u0, 1) with the `riemann` scene.
fn uniform_deviation(u0: f64, t_end: f64, cfg: SchemeConfig) -> f64 {
    let riemann = RiemannSpec { left: [1.0, u0, 1.0], right: [1.0, u0, 1.0], x0: 0.5 };
    let p = SceneParams { particles: 400, t_end: Some(t_end), riemann, ..SceneParams::default() };
    let scene = scenes::build(SceneKind::Riemann, &p).unwrap();
    let mut sim = Simulation::new(scene.setup, cfg).unwrap();
    sim.advance_to(t_end).unwrap();
    assert!(sim.stats().steps > 20, "the flow must have moved");
    sim.particles().rho.iter().map(|r| (r - 1.0).abs()).fold(0.0, f64::max)
}

#[test]
fn uniform_flow_stays_uniform_up_to_mach_42() {
    // c = sqrt(1.4) = 1.18: u0 = 50 is Mach 42. The pair form of order 1 turns this into O(1)
    // noise above Mach ~2 (docs/benchmarks/hard_cases.md); the face form keeps it at round-off.
    for u0 in [-4.0, 5.0, -20.0, 50.0] {
        for solver in RiemannSolverKind::ALL {
            for limiter in Limiter::ALL {
                let d = uniform_deviation(u0, 2.0 / u0.abs(), SchemeConfig { limiter, ..order2(solver) });
                assert!(d < 1e-12, "u0 = {u0}, {} {}: max |rho - 1| = {d:e}", solver.name(), limiter.name());
            }
        }
    }
}

#[test]
fn boosted_sod_matches_the_sod_at_rest() {
    // The exact solution of the boosted problem is the one at rest moved by u0 t; the scene's
    // window moves with it. L1(rho) within 2 % and the step count within 1 %.
    for solver in [Hll, Exact] {
        let rest = RiemannSpec { left: [1.0, 0.0, 1.0], right: [0.125, 0.0, 0.1], x0: 0.5 };
        let p0 = SceneParams { particles: 400, t_end: Some(0.2), riemann: rest, ..SceneParams::default() };
        let (_, l0, s0) = run(SceneKind::Riemann, p0.clone(), order2(solver), 0.0);
        for u0 in [1.0, 5.0, 20.0] {
            let boosted = RiemannSpec { left: [1.0, u0, 1.0], right: [0.125, u0, 0.1], x0: 0.5 };
            let p = SceneParams { riemann: boosted, ..p0.clone() };
            let (_, l, s) = run(SceneKind::Riemann, p, order2(solver), u0 * 0.2);
            let rel = (l.rho - l0.rho).abs() / l0.rho;
            assert!(rel < 0.02, "{} u0 = {u0}: L1(rho) {:.5e} against {:.5e} at rest", solver.name(), l.rho, l0.rho);
            let ds = (s as f64 - s0 as f64).abs() / s0 as f64;
            assert!(ds < 0.01, "{} u0 = {u0}: {s} steps against {s0}", solver.name());
        }
    }
}

#[test]
fn order_2_conserves_mass_momentum_and_energy() {
    // Walls (woodward_colella: the ledger books the wall force and work), JWL products and an
    // energy deposit (charge), buffers (collision), spherical shells (sedov: energy only).
    for kind in [SceneKind::WoodwardColella, SceneKind::Charge, SceneKind::Collision, SceneKind::Sedov] {
        for solver in RiemannSolverKind::ALL {
            let scene = scenes::build(kind, &params(200)).unwrap();
            let mut sim = Simulation::new(scene.setup.clone(), order2(solver)).unwrap();
            if let Some(m) = scene.charge_material {
                // The scene's own energy (sedov), or the command line's default charge.
                sim.deposit_energy(m, scene.charge_energy.unwrap_or(scenes::DEFAULT_CHARGE_ENERGY)).unwrap();
            }
            sim.advance_to(scene.t_end).unwrap();
            let d = sim.drift();
            let what = format!("{} {}", kind.name(), solver.name());
            assert!(sim.stats().steps > 100, "{what}: {} steps", sim.stats().steps);
            // Exact, except that sedov merges thin shells (their masses add, with rounding).
            assert!(d.mass.abs() < 1e-15, "{what}: mass drift {:e}", d.mass);
            if kind != SceneKind::Sedov {
                assert!(d.momentum.abs() < 1e-13, "{what}: momentum drift {:e}", d.momentum);
            }
            assert!(d.energy.abs() < 1e-13, "{what}: energy drift {:e}", d.energy);
            // Walls at rest do no work: a ghost's face state is the mirror of its source's, so
            // u* = 0 at the wall. (The ledger books any wall work, so the drift check above
            // cannot see a wall that wrongly does work; this check can.)
            if matches!(kind, SceneKind::WoodwardColella | SceneKind::Charge) {
                let work = sim.boundary_inflow().1;
                assert!(work.abs() < 1e-13 * sim.totals().energy, "{what}: walls at rest did work {work:e}");
            }
        }
    }
}

/// (scene, layout, solver, L1(ρ) measured at N = 400 with the defaults: limiter hybrid, CFL 0.5).
const MEASURED_400: &[(SceneKind, Layout, RiemannSolverKind, f64)] = &[
    (SceneKind::Sod, Layout::EqualSpacing, Llf, 1.684e-03),
    (SceneKind::Sod, Layout::EqualSpacing, Hll, 1.662e-03),
    (SceneKind::Sod, Layout::EqualSpacing, Exact, 1.078e-03),
    (SceneKind::Sod, Layout::EqualSpacing, Hllc, 1.075e-03),
    (SceneKind::Sod, Layout::Geometric, Llf, 2.443e-03),
    (SceneKind::Sod, Layout::Geometric, Hll, 2.360e-03),
    (SceneKind::Sod, Layout::Geometric, Exact, 1.364e-03),
    (SceneKind::Sod, Layout::Geometric, Hllc, 1.331e-03),
    (SceneKind::BlastLeft, Layout::EqualMass, Llf, 1.180e-02),
    (SceneKind::BlastLeft, Layout::EqualMass, Hll, 1.163e-02),
    (SceneKind::BlastLeft, Layout::EqualMass, Exact, 4.019e-03),
    (SceneKind::BlastLeft, Layout::EqualMass, Hllc, 5.342e-03),
    (SceneKind::BlastRight, Layout::EqualMass, Llf, 1.229e-02),
    (SceneKind::BlastRight, Layout::EqualMass, Hll, 1.023e-02),
    (SceneKind::BlastRight, Layout::EqualMass, Exact, 4.465e-03),
    (SceneKind::BlastRight, Layout::EqualMass, Hllc, 5.781e-03),
    (SceneKind::Collision, Layout::EqualMass, Llf, 4.102e-02),
    (SceneKind::Collision, Layout::EqualMass, Hll, 3.789e-02),
    (SceneKind::Collision, Layout::EqualMass, Exact, 2.436e-02),
    (SceneKind::Collision, Layout::EqualMass, Hllc, 2.524e-02),
    (SceneKind::WoodwardColella, Layout::EqualMass, Llf, 2.669e-02),
    (SceneKind::WoodwardColella, Layout::EqualMass, Hll, 2.613e-02),
    (SceneKind::WoodwardColella, Layout::EqualMass, Exact, 9.937e-03),
    (SceneKind::WoodwardColella, Layout::EqualMass, Hllc, 1.213e-02),
];

/// The second-order grid code of issue 16 (clawpack classic, Roe, MC, CFL 0.9) at 400 cells.
fn grid_anchor_400(kind: SceneKind) -> f64 {
    match kind {
        SceneKind::Sod => 1.13e-3,
        SceneKind::BlastLeft => 2.75e-2,
        SceneKind::BlastRight => 2.77e-2,
        SceneKind::Collision => 0.114,
        SceneKind::WoodwardColella => 0.098,
        _ => unreachable!(),
    }
}

#[test]
fn order_2_l1_density_at_400() {
    for &(kind, layout, solver, measured) in MEASURED_400 {
        // (woodward_colella has its own layout: equal masses.)
        let p = SceneParams { layout: kind.takes_layout().then_some(layout), ..params(400) };
        let (_, l1, _) = run(kind, p, order2(solver), 0.0);
        let what = format!("{} {} {}", kind.name(), solver.name(), layout.name());
        assert!(l1.rho < 1.25 * measured, "{what}: L1(rho) = {:.4e} >= 1.25 x measured {measured:.4e}", l1.rho);
        // Where it was measured below the grid code's 400-cell error, it must stay so.
        if measured < grid_anchor_400(kind) {
            assert!(l1.rho < grid_anchor_400(kind), "{what}: L1(rho) = {:.4e} above the grid anchor", l1.rho);
        }
    }
}

/// Least-squares slope of log L1(ρ) against log N.
fn order_of(ns: &[usize], errs: &[f64]) -> f64 {
    let xs: Vec<f64> = ns.iter().map(|&n| (n as f64).ln()).collect();
    let ys: Vec<f64> = errs.iter().map(|e| e.ln()).collect();
    let (mx, my) = (xs.iter().sum::<f64>() / xs.len() as f64, ys.iter().sum::<f64>() / ys.len() as f64);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    -sxy / sxx
}

#[test]
fn sod_converges_at_order_near_one() {
    // Measured over N = 800, 1600, 3200 with equal masses: HLL 1.07, hllc 1.06, exact 1.06;
    // with the default geometric layout: HLL 0.95, hllc 0.98, exact 0.98 (a first-order
    // scheme: 0.49-0.62 with LLF/HLL). Discontinuities bound L1 convergence to order 1.
    let ns = [800, 1600, 3200];
    for layout in [Layout::EqualMass, Layout::Geometric] {
        for (solver, floor) in [(Hll, 0.85), (Hllc, 0.95), (Exact, 0.95)] {
            let p = |n| SceneParams { layout: Some(layout), ..params(n) };
            let errs: Vec<f64> = ns.iter().map(|&n| run(SceneKind::Sod, p(n), order2(solver), 0.0).1.rho).collect();
            let q = order_of(&ns, &errs);
            assert!(q > floor, "{} {}: observed order {q:.3} <= {floor} ({errs:?})", solver.name(), layout.name());
        }
    }
    // With equal spacing (the layout of the grid anchor), the default solver: measured 0.98
    // (5.20e-4, 2.61e-4, 1.34e-4; with MC at CFL 0.5 it was 0.85: docs/benchmarks/second_order.md).
    let es = |n| SceneParams { layout: Some(Layout::EqualSpacing), ..params(n) };
    let errs: Vec<f64> = ns.iter().map(|&n| run(SceneKind::Sod, es(n), order2(Hllc), 0.0).1.rho).collect();
    let q = order_of(&ns, &errs);
    assert!(q > 0.9, "hllc, equal spacing: observed order {q:.3} <= 0.9 ({errs:?})");
}

/// The particle-steps (the work of a run, independent of the machine) a sod run with `layout`
/// and `solver` needs to reach L1(ρ) = `target`: interpolated log-log between the two N of
/// `ns` that bracket it; `None` if no N of `ns` reaches it.
fn sod_work_to(layout: Layout, solver: RiemannSolverKind, target: f64, ns: &[usize]) -> Option<f64> {
    let mut prev: Option<(f64, f64)> = None;
    for &n in ns {
        let (sim, l1, _) = run(SceneKind::Sod, SceneParams { layout: Some(layout), ..params(n) }, order2(solver), 0.0);
        let work = sim.stats().particle_steps as f64;
        if l1.rho <= target {
            return Some(match prev {
                None => work,
                Some((w0, e0)) => {
                    let f = (e0 / target).ln() / (e0 / l1.rho).ln();
                    (w0.ln() + f * (work / w0).ln()).exp()
                }
            });
        }
        prev = Some((work, l1.rho));
    }
    None
}

#[test]
fn geometric_layout_reaches_the_anchor_on_sod_with_the_least_work() {
    // Particle-steps to the grid anchor's 1.13e-3 with hllc (measured: equal masses 1.622e5,
    // equal spacing 1.611e5, geometric 6.403e4: 0.40x the better of the other two). The
    // default layout of sod must keep most of that lead.
    let ns = [200, 300, 400, 600, 800, 1200, 1600];
    let target = grid_anchor_400(SceneKind::Sod);
    let work = |layout| sod_work_to(layout, Hllc, target, &ns).unwrap_or_else(|| panic!("{layout:?} never reaches {target}"));
    let (mass, spacing, geometric) = (work(Layout::EqualMass), work(Layout::EqualSpacing), work(Layout::Geometric));
    println!("hllc particle-steps to L1 rho = {target}: equal mass {mass:.3e}, equal spacing {spacing:.3e}, geometric {geometric:.3e}");
    assert!(geometric < 0.6 * mass.min(spacing), "geometric {geometric:.3e} against {mass:.3e} / {spacing:.3e}");
    // HLL, printed for docs/benchmarks/second_order.md (no bound: the layout is chosen for the
    // default solver).
    for layout in Layout::ALL {
        println!("hll particle-steps to L1 rho = {target}, {}: {:?}", layout.name(), sod_work_to(layout, Hll, target, &ns));
    }
    assert_eq!(SceneKind::Sod.defaults().layout, Layout::Geometric);
}

/// Sod with equal spacing at `n`: the particles on the contact's ε ramp (10-90 % of the jump)
/// and the ε overshoot at the contact.
fn sod_contact(n: usize, cfg: SchemeConfig) -> (usize, f64) {
    let p = SceneParams { layout: Some(Layout::EqualSpacing), ..params(n) };
    let scene = scenes::build(SceneKind::Sod, &p).unwrap();
    let mut sim = Simulation::new(scene.setup.clone(), cfg).unwrap();
    sim.advance_to(scene.t_end).unwrap();
    (diagnostics::contact_width(&sim, &scene.reference).unwrap(), diagnostics::contact_eps_overshoot(&sim, &scene.reference).unwrap())
}

#[test]
fn contacts_stay_sharp() {
    // Sod at N = 800 with equal spacing (777 particles), the defaults (hybrid, CFL 0.5): the
    // particles on the contact's ε ramp (10-90 % of the jump) and the ε overshoot, measured
    // 3 / +0.027 % (LLF), 3 / +0.051 % (HLL), 0 / +4.84 % (exact), 0 / +0.43 % (hllc: the
    // start-up error of the first steps, the same at every N). With MC LLF/HLL spread it over
    // 9 particles; the first-order pair form over 21.
    for (solver, width, overshoot) in [(Llf, 3, 2.674e-4), (Hll, 3, 5.139e-4), (Exact, 0, 0.0484), (Hllc, 0, 0.0043)] {
        let (w, o) = sod_contact(800, order2(solver));
        assert!(w <= width, "{}: {w} particles on the contact ramp (measured {width})", solver.name());
        assert!(o < 1.25 * overshoot, "{}: eps overshoot {o:.4} (measured {overshoot})", solver.name());
        if solver == Hllc {
            // The target for the contact-keeping solver: at most 4 particles, 2 %.
            assert!(w <= 4 && o <= 0.02, "hllc: {w} particles, overshoot {o:.4}");
        }
        if matches!(solver, Llf | Hll) {
            // The target for the diffusive solvers: overshoot at most 1 %.
            assert!(o <= 0.01, "{}: overshoot {o:.4}", solver.name());
        }
    }
}

/// Particles on a contact's ε ramp (strictly between 10 % and 90 % of the way from `e1` to
/// `e2`) among those with x in [lo, hi], and the ε overshoot there against the reference
/// (max ε / max ε_ref − 1).
fn contact_in_window(sim: &Simulation, scene: &scenes::Scene, (lo, hi): (f64, f64), (e1, e2): (f64, f64)) -> (usize, f64) {
    let (a, b) = (e1.min(e2), e1.max(e2));
    let (t1, t2) = (a + 0.1 * (b - a), a + 0.9 * (b - a));
    let p = sim.particles();
    let (mut n, mut emax, mut emax_ref) = (0, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for i in (0..p.len()).filter(|&i| (lo..=hi).contains(&p.x[i][0])) {
        let e = p.eps(i);
        n += usize::from(t1 < e && e < t2);
        emax = emax.max(e);
        emax_ref = emax_ref.max(scene.reference.sample(p.x[i][0], sim.time()).unwrap().eps);
    }
    (n, emax / emax_ref - 1.0)
}

/// The contact target for the defaults (hllc, order 2, hybrid, each scene's own
/// layout) at N = 800: at most 4 particles on the ε ramp and at most 2 % overshoot, on sod
/// (geometric layout) and on both contacts of woodward_colella (against its refined reference;
/// windows and plateau ε as in docs/benchmarks/second_order.md, "Contacts"). Measured: sod
/// 1 particle, +0.90 %; woodward_colella 0 / +0.67 % at x = 0.60 and 1 / +1.20 % at 0.80.
/// Without hllc's HLL share at strong pressure jumps (src/riemann/hllc.rs) the start-up error
/// of the particle in which a shock is born fails it.
#[test]
fn contacts_of_the_defaults_meet_the_target() {
    let cfg = SchemeConfig::default();
    assert_eq!((cfg.solver, cfg.order), (Hllc, 2));
    let scene = scenes::build(SceneKind::Sod, &params(800)).unwrap();
    let mut sim = Simulation::new(scene.setup.clone(), cfg).unwrap();
    sim.advance_to(scene.t_end).unwrap();
    let w = diagnostics::contact_width(&sim, &scene.reference).unwrap();
    let o = diagnostics::contact_eps_overshoot(&sim, &scene.reference).unwrap();
    println!("sod N = 800, defaults: {w} particles on the ramp, overshoot {:+.3} %", 100.0 * o);
    assert!(w <= 4 && o <= 0.02, "sod: {w} particles, overshoot {o:.4}");
    assert!(w <= 1 && o < 1.25 * 0.0090, "sod: {w} particles, overshoot {o:.4} (measured 1, 0.0090)");

    let scene = scenes::build(SceneKind::WoodwardColella, &params(800)).unwrap();
    let mut sim = Simulation::new(scene.setup.clone(), cfg).unwrap();
    sim.advance_to(scene.t_end).unwrap();
    for (window, plateaus, measured) in [((0.40, 0.64), (1272.0, 124.0), 0.0067), ((0.775, 0.84), (47.4, 290.0), 0.0120)] {
        let (n, o) = contact_in_window(&sim, &scene, window, plateaus);
        println!("woodward_colella N = 800, defaults, contact in {window:?}: {n} particles, overshoot {:+.3} %", 100.0 * o);
        assert!(n <= 4 && o <= 0.02, "woodward_colella {window:?}: {n} particles, overshoot {o:.4}");
        assert!(o < 1.25 * measured, "woodward_colella {window:?}: overshoot {o:.4} (measured {measured})");
    }
}

#[test]
fn hard_cases_finish_at_order_2() {
    for &kind in HARD_CASES {
        for solver in RiemannSolverKind::ALL {
            let o = run_case(kind, order2(solver), 200).unwrap();
            let what = format!("{} {}", kind.name(), solver.name());
            let f = o.result.as_ref().unwrap_or_else(|e| panic!("{what}: {e:?}"));
            assert_eq!(o.time, o.t_end, "{what}: must land on t_end");
            assert!(f.min_rho > 0.0 && f.min_rho.is_finite(), "{what}: min rho = {}", f.min_rho);
            assert!(f.min_p >= 0.0 && f.min_p.is_finite(), "{what}: min p = {}", f.min_p);
        }
    }
}

#[test]
fn order_2_is_bitwise_independent_of_the_thread_count() {
    let go = |threads: usize| {
        let scene = scenes::build(SceneKind::WoodwardColella, &params(1600)).unwrap();
        let mut sim = Simulation::new(scene.setup, order2(Hll)).unwrap();
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        sim.set_thread_pool(Some(Arc::new(pool)));
        sim.set_parallel_always(true);
        sim.advance_to(0.01).unwrap();
        sim
    };
    let one = go(1);
    for t in [2, 8] {
        assert!(one == go(t), "{t} threads differ from one");
    }
}

#[test]
#[ignore = "prints the tables of docs/benchmarks/second_order.md"]
fn print_second_order_table() {
    println!("| scene | layout | solver | order | N | particles | steps | L1 rho | L1 u | L1 p | grid anchor |");
    println!("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for &(kind, layout, solver, _) in MEASURED_400 {
        for order in [1u8, 2] {
            let p = SceneParams { layout: kind.takes_layout().then_some(layout), ..params(400) };
            let cfg = SchemeConfig { solver, order, ..SchemeConfig::default() };
            let (sim, l, steps) = run(kind, p, cfg, 0.0);
            println!(
                "| {} | {} | {} | {order} | 400 | {} | {steps} | {:.3e} | {:.3e} | {:.3e} | {:.3e} |",
                kind.name(),
                layout.name(),
                solver.name(),
                sim.particles().len(),
                l.rho,
                l.u,
                l.p,
                grid_anchor_400(kind)
            );
        }
    }
}

#[test]
#[ignore = "prints the largest stable CFL of order 2 (docs/benchmarks/second_order.md)"]
fn print_largest_stable_cfl_at_order_2() {
    use stability::largest_stable_cfl_with;
    for &kind in HARD_CASES {
        for solver in RiemannSolverKind::ALL {
            let s = largest_stable_cfl_with(kind, order2(solver), 200).unwrap();
            let bound = if s.at_upper_end { ">= " } else { "" };
            println!("{} {}: largest stable CFL {bound}{:.3} ({} runs; {:?})", kind.name(), solver.name(), s.cfl, s.runs, s.first_unstable);
        }
    }
}

/// Whether every live particle sits midway between its faces, the faces following from the
/// volumes outward from r = 0 (the face form's cell picture; a particle moved with its own
/// velocity instead overtook its neighbours in free_air's thin contact layer at order 2).
/// Dormant particles beyond the active front keep their place until the front reaches them.
fn placed_between_faces(sim: &Simulation) -> Result<(), String> {
    let p = sim.particles();
    let g = sim.geometry();
    let mut r_in = 0.0;
    for i in 0..sim.live_particles() {
        let v = p.m[i] / p.rho[i];
        let r_out = g.outer_radius(r_in, v);
        let mid = 0.5 * (r_in + r_out);
        if (p.x[i][0] - mid).abs() > 1e-9 * r_out {
            return Err(format!("particle {i}: x = {} against the midpoint {mid} of [{r_in}, {r_out}]", p.x[i][0]));
        }
        r_in = r_out;
    }
    Ok(())
}

#[test]
fn radial_blasts_finish_at_order_2() {
    use sphblast::geometry::Geometry;
    use sphblast::scenes::{BlastSpec, ChargeModel};
    // sedov in every geometry with every solver (N = 100 shells across the shock radius), and
    // free_air: 1 kg TNT (JWL: llf, hll, hllc) and the TNT-equivalent balloon (ideal gas, every
    // solver) at N = 10, 1 kg to its default end time (Z = 10).
    let mut cases: Vec<(SceneKind, SceneParams, RiemannSolverKind)> = Vec::new();
    for geometry in Geometry::ALL {
        for solver in RiemannSolverKind::ALL {
            let blast = BlastSpec { geometry, ..BlastSpec::default() };
            cases.push((SceneKind::Sedov, SceneParams { blast, ..params(100) }, solver));
        }
    }
    for solver in RiemannSolverKind::ALL {
        if solver != Exact {
            cases.push((SceneKind::FreeAir, params(10), solver));
        }
        let blast = BlastSpec { charge_model: ChargeModel::Balloon, ..BlastSpec::default() };
        cases.push((SceneKind::FreeAir, SceneParams { blast, ..params(10) }, solver));
    }
    for (kind, p, solver) in cases {
        let what = format!("{} {} {:?} {}", kind.name(), p.blast.geometry, p.blast.charge_model, solver.name());
        let scene = scenes::build(kind, &p).unwrap();
        let mut sim = Simulation::new(scene.setup.clone(), order2(solver)).unwrap();
        if let Some(m) = scene.charge_material {
            sim.deposit_energy(m, scene.charge_energy.unwrap()).unwrap();
        }
        sim.advance_to(scene.t_end).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(sim.time(), scene.t_end, "{what}");
        let pa = sim.particles();
        assert!(pa.rho.iter().all(|&r| r > 0.0 && r.is_finite()), "{what}: rho");
        assert!((0..pa.len()).all(|i| pa.eps(i) >= 0.0 && pa.eps(i).is_finite()), "{what}: eps");
        // Energy to round-off (merges add masses, with rounding, as in the order-1 tests).
        assert!(sim.drift().energy.abs() < 1e-12, "{what}: energy drift {:e}", sim.drift().energy);
        placed_between_faces(&sim).unwrap_or_else(|e| panic!("{what}: {e}"));
    }
}

#[test]
fn hybrid_limiter_removes_the_noise_behind_shocks_and_narrows_diffused_contacts() {
    // blast_left and collision at N = 1600, hllc, CFL 0.5 (the defaults): MC's sound-wave
    // slopes at the strong shock leave an odd-even density noise on the plateau behind it that
    // does not shrink with N; van Leer inside the shock (hybrid) removes it. Measured L1(rho),
    // mc against hybrid: blast_left 1.545e-3 / 1.187e-3 (both carry the same start-up smear
    // of its contact, so the ratio is smaller there), collision 1.110e-2 / 6.454e-3.
    for (kind, mc_measured, hybrid_measured, ratio) in
        [(SceneKind::BlastLeft, 1.545e-3, 1.187e-3, 1.15), (SceneKind::Collision, 1.110e-2, 6.454e-3, 1.4)]
    {
        let p = params(1600);
        let with = |limiter| run(kind, p.clone(), SchemeConfig { limiter, ..order2(Hllc) }, 0.0).1.rho;
        let (mc, hybrid) = (with(Limiter::Mc), with(Limiter::Hybrid));
        let what = format!("{}: mc {mc:.4e} (measured {mc_measured:e}), hybrid {hybrid:.4e} (measured {hybrid_measured:e})", kind.name());
        assert!(hybrid < 1.25 * hybrid_measured, "{what}");
        assert!(mc > ratio * hybrid, "{what}: the shock switch has no effect");
    }
    // Superbee on the contact wave: HLL's contact in sod (N = 400, equal spacing) spreads over
    // 8 particles with MC and 3 with hybrid (10-90 % of the eps jump), L1(rho) 2.149e-3
    // against 1.662e-3.
    let width = |limiter| sod_contact(400, SchemeConfig { limiter, ..order2(Hll) }).0;
    let (w_mc, w_hybrid) = (width(Limiter::Mc), width(Limiter::Hybrid));
    assert!(w_hybrid <= 3 && w_mc >= 6, "HLL contact: {w_mc} particles with mc, {w_hybrid} with hybrid");
}

/// A double rarefaction that opens vacuum, (1, ∓5, 0.4) on either side of x0 = 0.5 to
/// t = 0.08 (the exact vacuum spans |x − 0.5| < 0.101): the face between the two gases splits
/// into two free surfaces, so a gap opens (no particle spans x0), nothing crosses it
/// (momentum and energy to round-off), and L1(u), which the two innermost particles held at
/// O(1) while they kept a common face (0.99 at N = 800 with hllc), is small and falls with N.
/// Measured at N = 200 / 400 / 800 (L1 u): llf 1.267e-2 / 9.909e-3 / 8.656e-3, hll 1.745e-2 /
/// 1.178e-2 / 8.363e-3, exact 1.050e-1 / 4.159e-2 / 1.574e-2, hllc 1.083e-1 / 3.759e-2 /
/// 1.200e-2; L1 ρ 2.8e-3 to 3.4e-3 at N = 800 (4.9e-3 to 5.3e-3 with the common face).
#[test]
fn vacuum_opens_between_two_free_surfaces() {
    let measured_800 = [(Llf, 8.656e-3), (Hll, 8.363e-3), (Exact, 1.574e-2), (Hllc, 1.200e-2)];
    let spec = RiemannSpec { left: [1.0, -5.0, 0.4], right: [1.0, 5.0, 0.4], x0: 0.5 };
    for (solver, l1u_800) in measured_800 {
        let mut l1u = Vec::new();
        for n in [200, 800] {
            let p = SceneParams { particles: n, riemann: spec, t_end: Some(0.08), ..SceneParams::default() };
            let (sim, l1, _) = run(SceneKind::Riemann, p, order2(solver), 0.0);
            let d = sim.drift();
            assert!(d.momentum.abs() < 1e-13 && d.energy.abs() < 1e-13, "{} N = {n}: drift {d:?}", solver.name());
            // The gap: the last left particle's right face and the first right particle's
            // left face lie apart, on either side of x0.
            let ps = sim.particles();
            let k = (0..ps.len()).filter(|&i| ps.x[i][0] < 0.5).max().unwrap();
            let (right_face, left_face) = (ps.x[k][0] + 0.5 * sim.thickness(k), ps.x[k + 1][0] - 0.5 * sim.thickness(k + 1));
            assert!(right_face < 0.45 && left_face > 0.55, "{} N = {n}: faces {right_face} | {left_face}", solver.name());
            l1u.push(l1.u);
        }
        println!("{}: L1 u {:.3e} (N = 200), {:.3e} (N = 800)", solver.name(), l1u[0], l1u[1]);
        assert!(l1u[1] < 1.25 * l1u_800, "{}: L1 u {:.4e} at N = 800, measured {l1u_800:.4e}", solver.name(), l1u[1]);
        assert!(l1u[1] < 0.8 * l1u[0], "{}: L1 u does not fall with N: {l1u:?}", solver.name());
    }
}
