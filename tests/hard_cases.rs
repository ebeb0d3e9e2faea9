//! The hard cases (`scenes::HARD_CASES`) with every solver, corrected mode, at
//! N = 400: each finishes with ρ > 0, p ≥ 0, finite values and L1(ρ) within 1.5 times the
//! measured value, or stops with the clear error measured for it; plus the Noh plateau, shock
//! position and wall heating, the scene definitions, the step budget and the CFL search.
//!
//! The measurement that fills docs/benchmarks/hard_cases.md is the ignored test
//! `measure_hard_cases` (run it in release: `cargo test --release --test hard_cases --
//! --ignored --nocapture measure_hard_cases`; HARD_CASES_OUT=FILE.md writes the tables,
//! HARD_CASES_CFL=0 skips the CFL search, HARD_CASES_MODES=corrected skips paper mode).

// The hard-case runner of `sphblast bench --hard` (binary-only, not in the library).
#[allow(dead_code)]
#[path = "../src/cli/lab/stability.rs"]
mod stability;

use sphblast::config::{Mode, SchemeConfig};
use sphblast::reference::riemann::{ExactRiemann, Wave};
use sphblast::riemann::RiemannSolverKind::{self, Exact, Hll, Llf};
use sphblast::riemann::exact::GasSide;
use sphblast::scenes::{self, HARD_CASES, Noh, Reference, SceneKind, SceneParams};
use sphblast::simulation::Simulation;
use stability::{CaseFailure, CaseOutcome, largest_stable_cfl, largest_stable_cfl_with, run_case, run_hard_case};

/// Resolution of the tests (the tables of docs/benchmarks/hard_cases.md are at 400 and 800).
const N: usize = 400;

/// What a (scene, solver) pair must do at N = 400, corrected mode, first order, CFL 0.5.
#[derive(Debug, Clone, Copy)]
enum Expect {
    /// Finish with ρ > 0, p ≥ 0, finite values and L1(ρ) below HEADROOM x this measured value.
    Finish(f64),
}
use Expect::Finish;

/// Bound = HEADROOM x the L1(ρ) measured at N = 400 (docs/benchmarks/hard_cases.md).
const HEADROOM: f64 = 1.5;

fn check(kind: SceneKind, expect: [(RiemannSolverKind, Expect); 3]) {
    for (solver, e) in expect {
        let o = run_hard_case(kind, solver, Mode::Corrected, N).unwrap();
        let what = format!("{} {} (N = {N})", kind.name(), solver.name());
        match (e, &o.result) {
            (Finish(measured), Ok(f)) => {
                assert_eq!(o.time, o.t_end, "{what}: must land on t_end");
                assert!(f.min_rho > 0.0 && f.min_rho.is_finite(), "{what}: min rho = {}", f.min_rho);
                assert!(f.min_p >= 0.0 && f.min_p.is_finite(), "{what}: min p = {}", f.min_p);
                let l1 = f.l1.expect("hard cases have a reference at t_end");
                for v in [l1.rho, l1.u, l1.p, l1.eps] {
                    assert!(v.is_finite(), "{what}: L1 {l1:?}");
                }
                assert!(l1.rho < HEADROOM * measured, "{what}: L1(rho) = {:.4e} >= {HEADROOM} x measured {measured:.4e}", l1.rho);
            }
            (e, r) => panic!("{what}: expected {e:?}, got {r:?}"),
        }
    }
}

// The numbers are the L1(ρ) measured at N = 400, corrected mode (the face form), first order,
// CFL 0.5 and volume limit 0.4 (the defaults), each scene in its default layout (sod geometric).

#[test]
fn sod() {
    check(SceneKind::Sod, [(Llf, Finish(1.140e-02)), (Hll, Finish(1.127e-02)), (Exact, Finish(6.472e-03))]);
}

#[test]
fn sjogreen() {
    check(SceneKind::Sjogreen, [(Llf, Finish(9.360e-03)), (Hll, Finish(9.325e-03)), (Exact, Finish(9.350e-03))]);
}

#[test]
fn blast_left() {
    check(SceneKind::BlastLeft, [(Llf, Finish(7.193e-02)), (Hll, Finish(6.939e-02)), (Exact, Finish(9.850e-03))]);
}

#[test]
fn blast_right() {
    check(SceneKind::BlastRight, [(Llf, Finish(6.887e-02)), (Hll, Finish(6.666e-02)), (Exact, Finish(1.017e-02))]);
}

#[test]
fn collision() {
    check(SceneKind::Collision, [(Llf, Finish(2.511e-01)), (Hll, Finish(2.464e-01)), (Exact, Finish(3.724e-02))]);
}

#[test]
fn woodward_colella() {
    check(SceneKind::WoodwardColella, [(Llf, Finish(2.170e-01)), (Hll, Finish(2.178e-01)), (Exact, Finish(8.415e-02))]);
}

#[test]
fn leblanc() {
    check(SceneKind::Leblanc, [(Llf, Finish(9.589e-03)), (Hll, Finish(9.562e-03)), (Exact, Finish(8.364e-03))]);
}

#[test]
fn vacuum() {
    check(SceneKind::Vacuum, [(Llf, Finish(1.146e-02)), (Hll, Finish(1.122e-02)), (Exact, Finish(1.203e-02))]);
}

#[test]
fn noh() {
    // LLF and HLL need the two-shock impedance in compression (SideState::wave_impedance):
    // with the acoustic ρc of the cold inflow (c ~ 1e-3) the first particle crossed the wall
    // in the 4th step.
    check(SceneKind::Noh, [(Llf, Finish(4.618e-03)), (Hll, Finish(4.001e-03)), (Exact, Finish(3.917e-03))]);
}

#[test]
fn blast_1e10() {
    check(SceneKind::Blast1e10, [(Llf, Finish(7.225e-02)), (Hll, Finish(6.825e-02)), (Exact, Finish(1.014e-02))]);
}

#[test]
fn mach100() {
    check(SceneKind::Mach100, [(Llf, Finish(4.381e-02)), (Hll, Finish(3.836e-02)), (Exact, Finish(3.546e-02))]);
}

#[test]
fn every_hard_case_has_a_test_above() {
    // Keep this list in step with HARD_CASES (a new hard case needs its own test).
    let tested = [
        SceneKind::Sod,
        SceneKind::Sjogreen,
        SceneKind::BlastLeft,
        SceneKind::BlastRight,
        SceneKind::Collision,
        SceneKind::WoodwardColella,
        SceneKind::Leblanc,
        SceneKind::Vacuum,
        SceneKind::Noh,
        SceneKind::Blast1e10,
        SceneKind::Mach100,
    ];
    assert_eq!(HARD_CASES, &tested[..]);
}

/// Noh with the exact solver: post-shock plateau, shock position, wall heating.
#[test]
fn noh_plateau_shock_position_and_wall_heating() {
    let scene = scenes::build(SceneKind::Noh, &SceneParams { particles: N, ..Default::default() }).unwrap();
    let Reference::Noh(noh) = scene.reference else { panic!("noh has the analytic Noh reference") };
    assert_eq!(noh.gamma, 5.0 / 3.0);
    let mut sim = Simulation::new(scene.setup.clone(), SchemeConfig { solver: Exact, ..SchemeConfig::first_order() }).unwrap();
    sim.advance_to(scene.t_end).unwrap();
    let xs = noh.shock_position(sim.time());
    assert!((xs - 0.2).abs() < 1e-15, "t/3 at t = 0.6");
    let p = sim.particles();
    // Plateau density away from the wall and the shock: total mass / total volume of the
    // particles in [xs/4, 3xs/4]. Measured 3.625 at N = 400 (the cold inflow clumps before it
    // is shocked, see docs/benchmarks/hard_cases.md); bound 0.6 around 4.
    let plateau = sphblast::diagnostics::mean_density(&sim, 0.25 * xs, 0.75 * xs).unwrap();
    assert!((plateau - 4.0).abs() < 0.6, "plateau density {plateau} (exact 4)");
    // Shock position: midway between the last particle slowed below |u| = 1/2 and the next
    // (the inflow keeps u = -1 exactly until the shock). Measured 0.20145 at N = 400 (exact
    // 0.2); bound 2 initial particle spacings.
    let k = (0..p.len()).rev().find(|&i| p.u[i][0] > -0.5).unwrap();
    let x_num = 0.5 * (p.x[k][0] + p.x[k + 1][0]);
    assert!((x_num - xs).abs() < 2.0 / N as f64, "shock at {x_num}, exact {xs}");
    // Wall heating: the first particle is too hot and too thin (measured ε = 0.765,
    // ρ = 2.50 at N = 400 against 1/2 and 4). The bounds catch a worse (or no) wall heating.
    let (eps0, rho0) = (p.eps(0), p.rho[0]);
    assert!(eps0 > 0.5 && eps0 < 1.0, "wall eps {eps0}");
    assert!(rho0 > 2.0 && rho0 < 4.0, "wall rho {rho0}");
}

#[test]
fn noh_reference_matches_the_mirrored_riemann_problem() {
    // The wall is the mirror plane of (ρ0, +1, p0) | (ρ0, -1, p0): two shocks, u* = 0.
    let g = 5.0 / 3.0;
    let noh = Noh { gamma: g, rho0: 1.0, speed: 1.0, p0: scenes::NOH_P0, wall: 0.0, geometry: sphblast::geometry::Geometry::Planar };
    let r = ExactRiemann::new(GasSide::new(1.0, 1.0, noh.p0, g), GasSide::new(1.0, -1.0, noh.p0, g), 0.0);
    let sol = r.solution();
    let post = noh.post_shock();
    assert!(sol.star.u.abs() < 1e-12);
    // With p0 = 1e-6 the exact jump differs from the p0 = 0 limit by O(1e-6).
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    assert!(rel(sol.star.p, post.p) < 1e-5, "p* {} vs {}", sol.star.p, post.p);
    assert!(rel(sol.rho_star_right, post.rho) < 1e-5, "rho* {} vs {}", sol.rho_star_right, post.rho);
    let (_, smax) = sol.extreme_wave_speeds();
    assert!(rel(smax, noh.shock_speed()) < 1e-5, "shock speed {smax} vs {}", noh.shock_speed());
    // The classic numbers for γ = 5/3, ρ0 = 1, |u0| = 1.
    assert!((noh.shock_speed() - 1.0 / 3.0).abs() < 1e-15);
    assert!((post.rho - 4.0).abs() < 1e-14 && (post.p - 4.0 / 3.0).abs() < 1e-14 && post.eps == 0.5 && post.u == 0.0);
    let up = noh.sample(0.3, 0.6);
    assert_eq!((up.rho, up.u, up.p), (1.0, -1.0, noh.p0));
    assert_eq!(noh.sample(0.1, 0.6), post);
}

#[test]
fn mach100_is_a_single_shock() {
    let scene = scenes::build(SceneKind::Mach100, &SceneParams::default()).unwrap();
    let Reference::Riemann(r) = scene.reference else { panic!("exact reference") };
    let sol = r.solution();
    let (l, rt) = (r.left, r.right);
    assert_eq!((rt.rho, rt.u, rt.p), (1.0, 0.0, 1.0));
    let s = 100.0 * 1.4f64.sqrt();
    // The rounded values in the description are those computed.
    let d = SceneKind::Mach100.description();
    for v in [format!("rho {:.4}", l.rho), format!("u {:.3}", l.u), format!("p {:.1}", l.p)] {
        assert!(d.contains(&v), "description lacks {v}: {d}");
    }
    // Rankine-Hugoniot: mass and momentum fluxes through the shock agree.
    let (j0, j1) = (rt.rho * (rt.u - s), l.rho * (l.u - s));
    assert!(((j0 - j1) / j0).abs() < 1e-13);
    let (f0, f1) = (rt.p + rt.rho * (rt.u - s).powi(2), l.p + l.rho * (l.u - s).powi(2));
    assert!(((f0 - f1) / f0).abs() < 1e-13);
    // The exact solution: p* = p_L, u* = u_L (no reflected wave), the right shock at M c0.
    assert!(((sol.star.p - l.p) / l.p).abs() < 1e-10, "p* = {} vs p_L = {}", sol.star.p, l.p);
    assert!(((sol.star.u - l.u) / l.u).abs() < 1e-10);
    match sol.right_wave {
        Wave::Shock { speed } => assert!(((speed - s) / s).abs() < 1e-10, "{speed} vs {s}"),
        w => panic!("right wave {w:?}"),
    }
    // A left wave, if any, has zero strength: the state just right of it is the left state.
    let (smin, _) = sol.extreme_wave_speeds();
    let inside = sol.sample_self_similar(smin + 1e-6);
    assert!(((inside.rho - l.rho) / l.rho).abs() < 1e-9 && ((inside.p - l.p) / l.p).abs() < 1e-9);
}

#[test]
fn scene_definitions() {
    let build = |k, params: SceneParams| scenes::build(k, &params).unwrap();
    // Leblanc: γ = 5/3, p = (γ − 1) ρ ε, equal spacing, masses 1000:1.
    let lb = build(SceneKind::Leblanc, SceneParams::default());
    let Reference::Riemann(r) = &lb.reference else { panic!("exact reference") };
    assert_eq!(r.left.gamma, 5.0 / 3.0);
    assert!(((r.left.p - 0.1 * 2.0 / 3.0) / r.left.p).abs() < 1e-15);
    assert!(((r.right.p - 1e-10 * 2.0 / 3.0) / r.right.p).abs() < 1e-15);
    assert_eq!((r.left.rho, r.right.rho, r.x0, lb.t_end), (1.0, 1e-3, 1.0 / 3.0, 2.0 / 3.0));
    let p = &lb.setup.particles;
    let k = p.material.iter().position(|&m| m == 1).unwrap();
    assert!(((p.x[k + 1][0] - p.x[k][0]) - (p.x[k - 1][0] - p.x[k - 2][0])).abs() < 1e-12, "equal spacing");
    assert!(((p.m[k - 1] / p.m[k]) - 1000.0).abs() < 1e-9);
    let (_, smax) = r.extreme_wave_speeds();
    assert!(r.x0 + smax * lb.t_end < 1.0, "the Leblanc shock ends inside the window");
    // A γ given explicitly (not the default 1.4) overrides the scene's own.
    let lb2 = build(SceneKind::Leblanc, SceneParams { gamma: 2.0, ..Default::default() });
    let Reference::Riemann(r2) = &lb2.reference else { panic!("exact reference") };
    assert_eq!(r2.left.gamma, 2.0);
    // Vacuum: the exact solution has a vacuum around x0.
    let vac = build(SceneKind::Vacuum, SceneParams::default());
    let Reference::Riemann(r) = &vac.reference else { panic!("exact reference") };
    assert!(r.star().vacuum);
    let mid = r.sample(0.5, vac.t_end);
    assert_eq!((mid.rho, mid.p), (0.0, 0.0));
    // blast_1e10: pressure ratio 1e10; the waves stay in the window.
    let b = build(SceneKind::Blast1e10, SceneParams::default());
    let Reference::Riemann(r) = &b.reference else { panic!("exact reference") };
    assert_eq!(r.left.p / r.right.p, 1e10);
    let (smin, smax) = r.extreme_wave_speeds();
    assert!(r.x0 + smax * b.t_end < 1.0 && r.x0 + smin * b.t_end > 0.0);
    // Noh: a wall at 0 and inflow at u = -1 everywhere.
    let n = build(SceneKind::Noh, SceneParams::default());
    assert!(matches!(n.setup.boundaries.left, sphblast::boundary::End::Wall { position: 0.0, .. }));
    assert!(n.setup.particles.u.iter().all(|u| u[0] == -1.0));
    // New scenes come after Charge (the FMU keeps the old enumeration values).
    let pos = |k| SceneKind::ALL.iter().position(|&s| s == k).unwrap();
    assert_eq!(pos(SceneKind::Charge), 7);
    for k in [SceneKind::Leblanc, SceneKind::Vacuum, SceneKind::Noh, SceneKind::Blast1e10, SceneKind::Mach100] {
        assert!(pos(k) > pos(SceneKind::Charge));
        assert!(HARD_CASES.contains(&k));
        assert_eq!(SceneKind::from_name(k.name()), Some(k));
    }
}

#[test]
fn a_run_that_would_take_forever_stops_on_its_budget() {
    // The exact solver in paper mode on the vacuum case: the time step keeps shrinking
    // (measured at N = 400: 72801 steps reached only t = 0.0115 of 0.1); the budget (100 x the
    // steps of the first Δt, + 1000) stops it with a clear message instead of a hang.
    let o = run_case(SceneKind::Vacuum, SchemeConfig { solver: Exact, ..SchemeConfig::first_order_in(Mode::Paper) }, 100).unwrap();
    match &o.result {
        Err(CaseFailure::StepBudget { steps, time, t_end }) => {
            assert!(*steps > 1000 && *time < *t_end);
            assert!(o.result.as_ref().unwrap_err().to_string().contains("step budget"));
        }
        r => panic!("expected the step budget to stop it, got {r:?} after {} steps", o.steps),
    }
}

#[test]
fn largest_stable_cfl_is_stable_and_its_bisection_partner_is_not() {
    let base = SchemeConfig { solver: Llf, ..SchemeConfig::first_order() };
    let s = largest_stable_cfl_with(SceneKind::Sod, base, 100).unwrap();
    assert!(s.cfl >= 0.25 && s.cfl <= 1.0, "{s:?}");
    let f = largest_stable_cfl(SceneKind::Sod, Llf, Mode::Corrected, 100).unwrap();
    assert_eq!(f, s.cfl, "deterministic");
    let base_l1 = run_case(SceneKind::Sod, base, 100).unwrap().l1_rho().unwrap();
    let at = run_case(SceneKind::Sod, SchemeConfig { cfl: s.cfl, ..base }, 100).unwrap();
    assert!(at.l1_rho().is_some_and(|l| l <= 2.0 * base_l1), "{at:?}");
    if let Some((hi, why)) = &s.first_unstable {
        assert!(hi - s.cfl <= 0.01 + 1e-12);
        let o = run_case(SceneKind::Sod, SchemeConfig { cfl: *hi, ..base }, 100).unwrap();
        assert!(o.l1_rho().is_none_or(|l| l > 2.0 * base_l1), "CFL {hi} ({why}) must fail the criterion: {o:?}");
    }
}

fn limits(o: &CaseOutcome) -> String {
    let l = o.limited_by;
    format!("{}/{}/{}", l.cfl, l.volume, l.dissipation)
}

fn fmt_outcome(o: &CaseOutcome) -> String {
    let c = &o.config;
    let head = format!("| {} | {} | {} | {} | {} |", o.kind.name(), c.solver.name(), c.mode.name(), o.particles, o.particle_count);
    match &o.result {
        Ok(f) => {
            let l1 = |g: fn(&sphblast::diagnostics::L1) -> f64| f.l1.as_ref().map_or("–".to_string(), |l| format!("{:.3e}", g(l)));
            format!(
                "{head} ok | {} | {} | {} | {} | {} | {} | {} | {} | {:.3e} | {:.3e} | {:.2} |",
                l1(|l| l.rho),
                l1(|l| l.u),
                l1(|l| l.p),
                l1(|l| l.eps),
                o.steps,
                limits(o),
                o.clipped_pairs,
                o.pressure_floors,
                f.min_rho,
                f.min_p,
                o.wall_seconds
            )
        }
        Err(e) => format!(
            "{head} **stopped**: {} | | | | | {} | {} | {} | {} | | | {:.2} |",
            e.to_string().replace('|', "\\|"),
            o.steps,
            limits(o),
            o.clipped_pairs,
            o.pressure_floors,
            o.wall_seconds
        ),
    }
}

#[test]
#[ignore = "measurement for docs/benchmarks/hard_cases.md (minutes in release)"]
fn measure_hard_cases() {
    // HARD_CASES_ORDER=2: the defaults (order 2, hybrid limiter, CFL 0.5, mode corrected) with
    // every solver, hllc included; otherwise the first-order scheme of issue 4 with the paper's
    // three solvers in both modes (HARD_CASES_MODES=corrected: that mode only).
    let second_order = std::env::var("HARD_CASES_ORDER").as_deref() == Ok("2");
    let modes: Vec<Mode> = match std::env::var("HARD_CASES_MODES").as_deref() {
        _ if second_order => vec![Mode::Corrected],
        Ok("corrected") => vec![Mode::Corrected],
        _ => Mode::ALL.to_vec(),
    };
    let solvers: &[RiemannSolverKind] = if second_order { &RiemannSolverKind::ALL } else { &RiemannSolverKind::PAPER };
    let scheme = |solver: RiemannSolverKind, mode: Mode| {
        if second_order {
            SchemeConfig { solver, ..SchemeConfig::default() }
        } else {
            SchemeConfig { solver, ..SchemeConfig::first_order_in(mode) }
        }
    };
    let mut md = String::new();
    md += "| scene | solver | mode | N | particles | result | L1 ρ | L1 u | L1 p | L1 ε | steps | limited by cfl/volume/dissipation | clipped pairs | pressure floors | min ρ | min p | wall s |\n";
    md += "|---|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for n in [400, 800] {
        for &kind in HARD_CASES {
            for &solver in solvers {
                for &mode in &modes {
                    let o = run_case(kind, scheme(solver, mode), n).unwrap();
                    let row = fmt_outcome(&o);
                    eprintln!("{row}");
                    md += &row;
                    md += "\n";
                }
            }
        }
    }
    if std::env::var("HARD_CASES_CFL").as_deref() != Ok("0") {
        md += "\n| scene | solver | mode | N | largest stable CFL | runs | first unstable CFL: how it ended | steps at CFL 1 limited by cfl/volume/dissipation |\n|---|---|---|---:|---:|---:|---|---|\n";
        let cfl_scenes = [
            SceneKind::Sod,
            SceneKind::BlastLeft,
            SceneKind::Collision,
            SceneKind::WoodwardColella,
            SceneKind::Leblanc,
            SceneKind::Vacuum,
            SceneKind::Noh,
            SceneKind::Blast1e10,
            SceneKind::Mach100,
        ];
        for kind in cfl_scenes {
            for &solver in solvers {
                for &mode in &modes {
                    let base = scheme(solver, mode);
                    let at1 = run_case(kind, SchemeConfig { cfl: 1.0, ..base }, 400).unwrap();
                    let row = match largest_stable_cfl_with(kind, base, 400) {
                        Ok(s) => format!(
                            "| {} | {} | {} | 400 | {}{:.3} | {} | {} | {} |",
                            kind.name(),
                            solver.name(),
                            mode.name(),
                            if s.at_upper_end { "≥ " } else { "" },
                            s.cfl,
                            s.runs,
                            s.first_unstable.map_or("–".to_string(), |(c, w)| format!("{c:.3}: {}", w.replace('|', "\\|"))),
                            limits(&at1)
                        ),
                        Err(e) => format!(
                            "| {} | {} | {} | 400 | none | | {} | {} |",
                            kind.name(),
                            solver.name(),
                            mode.name(),
                            e.to_string().replace('|', "\\|"),
                            limits(&at1)
                        ),
                    };
                    eprintln!("{row}");
                    md += &row;
                    md += "\n";
                }
            }
        }
    }
    println!("{md}");
    if let Ok(path) = std::env::var("HARD_CASES_OUT") {
        std::fs::write(path, &md).unwrap();
    }
}
