//! Cost of one pair interaction's Riemann flux per solver (SY13 Sec. 3.4's comparison of
//! computational load), on two state sets:
//!
//! * `pair_flux/*`: 68 synthetic pairs, 64 neighbour-like jumps plus the Sod, Toro 3, Toro 5
//!   and 123 initial jumps (the set of the first benchmark, kept for comparison);
//! * `sph_pairs/*`: the interacting pairs (r < h_a + h_b, i.e. inside the kernel support
//!   2 h̄) of real SPH states, Sod and Toro 3 (`blast_left`) with N = 400 advanced to
//!   their t_end with the exact solver, in the pair-loop order (sorted by x).
//!
//! Per pair = time per iteration / number of pairs (printed at start-up).
//!
//! * `pair_interaction/*`: the whole pair interaction as the scheme does it, one time step
//!   of a mid-run Sod state (N = 3200: 1403 particles, advanced to t = 0.125 (half its t_end) with the exact
//!   solver, then continued with each solver from the same state) on one thread: load and
//!   EOS, neighbour search and W', B, the Riemann flux, the scatter to both partners, the
//!   time-step limits and the update. Timed over one `advance_to` of 20 steps (the steady
//!   state of a run; a single `step` per iteration also timed the entry into the thread pool
//!   and the first touch of a fresh clone). Per pair = time per step / interacting pairs.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use sphblast::config::SchemeConfig;
use sphblast::riemann::{RiemannSolverKind, SideState};
use sphblast::scenes::{SceneKind, SceneParams, build};
use sphblast::simulation::{Setup, Simulation};
use std::hint::black_box;
use std::sync::Arc;
use std::time::{Duration, Instant};

fn synthetic_states() -> Vec<(SideState, SideState)> {
    let g = 1.4;
    let mut v = Vec::new();
    // A spread of pair states: nearly equal neighbours (the common case in a smooth flow),
    // and jumps as across shocks, contacts and fans.
    for k in 0..64 {
        let a = 1.0 + 0.01 * k as f64;
        v.push((SideState::ideal(1.0, 0.0, 1.0, g), SideState::ideal(a, 0.01 * k as f64, a, g)));
    }
    v.push((SideState::ideal(1.0, 0.0, 1.0, g), SideState::ideal(0.125, 0.0, 0.1, g)));
    v.push((SideState::ideal(1.0, 0.0, 1000.0, g), SideState::ideal(1.0, 0.0, 0.01, g)));
    v.push((SideState::ideal(5.99924, 19.5975, 460.894, g), SideState::ideal(5.99242, -6.19633, 46.0950, g)));
    v.push((SideState::ideal(1.0, -2.0, 0.4, g), SideState::ideal(1.0, 2.0, 0.4, g)));
    v
}

/// Pair states of a scene at its end time (public API only): every pair of particles
/// closer than h_a + h_b, left = smaller x.
fn sph_states(kind: SceneKind, particles: usize) -> Vec<(SideState, SideState)> {
    let params = SceneParams { particles, ..Default::default() };
    let gamma = params.gamma;
    let scene = build(kind, &params).expect("scene");
    let cfg = SchemeConfig { solver: RiemannSolverKind::Exact, ..SchemeConfig::first_order() };
    let mut sim = Simulation::new(scene.setup.clone(), cfg).expect("simulation");
    sim.advance_to(scene.t_end).expect("advance");
    let pt = sim.particles();
    let n = pt.len();
    let side = |i: usize| SideState::ideal(pt.rho[i], pt.u[i][0], sim.pressure(i), gamma);
    let mut v = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            let d = pt.x[b][0] - pt.x[a][0];
            if d >= sim.smoothing_length(a) + sim.smoothing_length(b) {
                break;
            }
            v.push((side(a), side(b)));
        }
    }
    v
}

fn run_group(c: &mut Criterion, name: &str, s: &[(SideState, SideState)]) {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(s.len() as u64));
    for solver in RiemannSolverKind::ALL {
        g.bench_function(solver.name(), |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for (l, r) in s {
                    let f = solver.flux(black_box(l), black_box(r));
                    acc += f.p + f.pu + f.u_v;
                }
                black_box(acc)
            })
        });
    }
    g.finish();
}

/// Steps per timed advance of `pair_interaction`.
const STEPS: usize = 20;

/// Steps of the scheme from the same mid-run Sod state per solver (one thread).
fn run_interaction(c: &mut Criterion) {
    let params = SceneParams { particles: 3200, ..Default::default() };
    let scene = build(SceneKind::Sod, &params).expect("scene");
    let cfg = SchemeConfig { solver: RiemannSolverKind::Exact, ..SchemeConfig::first_order() };
    let mut sim = Simulation::new(scene.setup.clone(), cfg).expect("simulation");
    sim.advance_to(0.5 * scene.t_end).expect("advance");
    let pt = sim.particles();
    let n = pt.len();
    let pairs: usize = (0..n)
        .map(|a| (a + 1..n).take_while(|&b| pt.x[b][0] - pt.x[a][0] < sim.smoothing_length(a) + sim.smoothing_length(b)).count())
        .sum();
    eprintln!("pair_interaction: {n} particles, {pairs} interacting pairs (walls' ghosts not counted)");
    let one = Arc::new(rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("pool"));
    let mut g = c.benchmark_group("pair_interaction");
    g.throughput(Throughput::Elements(pairs as u64));
    for solver in RiemannSolverKind::ALL {
        let setup = Setup {
            particles: pt.clone(),
            materials: sim.materials().to_vec(),
            boundaries: *sim.boundaries(),
            time: sim.time(),
            geometry: sim.geometry(),
            active_front: None,
            merge: None,
            afterburn: None,
            burn: None,
        };
        let mut s = Simulation::new(setup, SchemeConfig { solver, ..SchemeConfig::first_order() }).expect("simulation");
        s.set_thread_pool(Some(one.clone()));
        // One step first, so that the scratch tables have grown (a step allocates nothing after).
        s.step(f64::INFINITY).expect("step");
        // The time of STEPS steps of size cap, and how many steps one advance there takes
        // (the same every time: the scheme is deterministic).
        let mut probe = s.clone();
        for _ in 0..STEPS {
            probe.step(f64::INFINITY).expect("step");
        }
        let t_target = probe.time();
        let mut probe = s.clone();
        probe.advance_to(t_target).expect("advance");
        let steps = (probe.stats().steps - s.stats().steps) as u32;
        // Steady-state steps inside one advance (one entry into the thread pool per advance,
        // as the CLI and the FMU step), per step; the clone is not timed.
        g.bench_function(solver.name(), |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    let mut t = s.clone();
                    let t0 = Instant::now();
                    black_box(t.advance_to(t_target).expect("advance"));
                    total += t0.elapsed();
                }
                total / steps
            })
        });
    }
    g.finish();
}

fn bench(c: &mut Criterion) {
    let synthetic = synthetic_states();
    let mut sph = sph_states(SceneKind::Sod, 400);
    let n_sod = sph.len();
    sph.extend(sph_states(SceneKind::BlastLeft, 400));
    eprintln!("pair_flux: {} pairs; sph_pairs: {} pairs ({} Sod + {} blast_left)", synthetic.len(), sph.len(), n_sod, sph.len() - n_sod);
    run_group(c, "pair_flux", &synthetic);
    run_group(c, "sph_pairs", &sph);
    run_interaction(c);
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(200).measurement_time(Duration::from_secs(6)).warm_up_time(Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
