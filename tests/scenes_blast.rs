//! The radial blast scenes `sedov` and `free_air`: particle layout, sizing, the active front,
//! the Sedov shock radius in the three geometries, and the refusals.

use sphblast::SolverError;
use sphblast::config::SchemeConfig;
use sphblast::geometry::Geometry;
use sphblast::reference::kingery_bulmash::TNT_SPECIFIC_ENERGY;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::blast::{self, BlastSpec, ChargeModel};
use sphblast::scenes::{self, Reference, Scene, SceneKind, SceneParams, measured_shock_radius};
use sphblast::simulation::Simulation;

fn params(n: usize, blast: BlastSpec) -> SceneParams {
    SceneParams { particles: n, blast, ..SceneParams::default() }
}

fn hll() -> SchemeConfig {
    SchemeConfig { solver: RiemannSolverKind::Hll, ..SchemeConfig::first_order() }
}

/// Shell thicknesses of the initial particles (the shell widths, by construction).
fn widths(s: &Scene) -> Vec<f64> {
    let p = &s.setup.particles;
    (0..p.len()).map(|i| s.setup.geometry.thickness(p.m[i] / p.rho[i], p.x[i][0])).collect()
}

#[test]
fn free_air_shells_are_uniform_in_the_charge_then_grow_smoothly() {
    let n = 40;
    for g in Geometry::ALL {
        let s = scenes::build(SceneKind::FreeAir, &params(n, BlastSpec { geometry: g, ..BlastSpec::default() })).unwrap();
        let p = &s.setup.particles;
        let r_c = blast::tnt_radius(g, 1.0);
        // The charge: N shells of JWL products holding exactly the charge mass.
        let charge: Vec<usize> = (0..p.len()).filter(|&i| p.material[i] == 0).collect();
        assert_eq!(charge.len(), n, "{g}");
        let m: f64 = charge.iter().map(|&i| p.m[i]).sum();
        assert!((m - 1.0).abs() < 1e-12, "{g}: charge mass {m}");
        assert!(s.setup.materials[0].eos.as_dyn().ideal_gamma().is_none(), "JWL products");
        let w = widths(&s);
        let dr0 = r_c / n as f64;
        let mut edge = 0.0;
        for i in 0..p.len() {
            // The particle is the midpoint of its shell and the shells tile [0, R_out].
            assert!((p.x[i][0] - (edge + 0.5 * w[i])).abs() < 1e-9 * p.x[i][0].max(1.0), "{g} particle {i}");
            edge += w[i];
            if edge <= blast::UNIFORM_RADII * r_c * (1.0 - 1e-9) {
                assert!((w[i] / dr0 - 1.0).abs() < 1e-6, "{g}: shell {i} width {} vs {dr0}", w[i]);
            }
            if i > 0 {
                let ratio = w[i] / w[i - 1];
                assert!((1.0 - 1e-6..=1.02 + 1e-6).contains(&ratio), "{g}: width ratio {ratio} at shell {i}");
                assert!(w[i] / p.x[i][0] <= 0.02 * (1.0 + 1e-6) + dr0 / p.x[i][0], "{g}: dr/r at shell {i}");
            }
        }
        let sphblast::boundary::End::Wall { position, .. } = s.setup.boundaries.right else { panic!("outer wall") };
        assert!((position - edge).abs() < 1e-9 * edge);
        let bound = blast::shock_radius_bound(g, 1.4, 1.225, 101325.0, 1.0 * 7.0e9 / 1630.0, s.t_end).unwrap();
        assert!(position >= blast::OUTER_SAFETY * bound, "{g}: outer wall {position} vs bound {bound}");
        assert!(s.setup.active_front.is_some());
        assert_eq!(s.charge_material, None, "tnt: nothing to deposit");
    }
}

#[test]
fn free_air_defaults_probes_t_end_and_balloon() {
    let s = scenes::build(SceneKind::FreeAir, &SceneParams::default()).unwrap();
    assert_eq!(s.probes, vec![1.0, 2.0, 5.0, 10.0]);
    let kb = sphblast::reference::kingery_bulmash::KingeryBulmash::free_air(1.0, 10.0).unwrap();
    assert!((s.t_end - (kb.arrival_time + 2.0 * kb.positive_duration)).abs() < 1e-15);
    assert_eq!(s.ambient_pressure, 101325.0);
    // 8 kg: probes scale with the cube root.
    let s8 = scenes::build(SceneKind::FreeAir, &params(400, BlastSpec { charge_mass: 8.0, ..BlastSpec::default() })).unwrap();
    assert_eq!(s8.probes, vec![2.0, 4.0, 10.0, 20.0]);
    // Balloon: the radius of the TNT charge and its TNT-equivalent energy, deposited by the caller.
    let b = BlastSpec { charge_model: ChargeModel::Balloon, ..BlastSpec::default() };
    let s = scenes::build(SceneKind::FreeAir, &params(20, b)).unwrap();
    assert_eq!(s.charge_material, Some(0));
    assert_eq!(s.charge_energy, Some(TNT_SPECIFIC_ENERGY));
    let p = &s.setup.particles;
    let r_c: f64 = widths(&s).iter().zip(&p.material).filter(|(_, m)| **m == 0).map(|(w, _)| w).sum();
    assert!((r_c - 0.052_7).abs() < 1e-4 && (r_c - blast::tnt_radius(Geometry::Spherical, 1.0)).abs() < 1e-12);
    assert!((0..p.len()).all(|i| p.rho[i] == 1.225));
}

#[test]
fn bad_blast_parameters_are_refused_naming_them() {
    let field = |kind, b: BlastSpec| match scenes::build(kind, &params(50, b)) {
        Err(SolverError::InvalidConfig { field, allowed, .. }) => (field, allowed),
        other => panic!("{other:?}"),
    };
    let (f, a) = field(SceneKind::FreeAir, BlastSpec { charge_radius: Some(0.1), ..BlastSpec::default() });
    assert_eq!(f, "charge.radius");
    assert!(a.contains("tnt"), "{a}");
    assert_eq!(field(SceneKind::FreeAir, BlastSpec { charge_energy: Some(1.0), ..BlastSpec::default() }).0, "charge_energy");
    assert_eq!(field(SceneKind::FreeAir, BlastSpec { charge_mass: -1.0, ..BlastSpec::default() }).0, "charge.mass");
    assert_eq!(field(SceneKind::FreeAir, BlastSpec { probe_radii: Some(vec![1.0, -2.0]), ..BlastSpec::default() }).0, "probe_radii");
    assert_eq!(field(SceneKind::Sedov, BlastSpec { ambient_pressure: Some(1.0), ..BlastSpec::default() }).0, "ambient.pressure");
    assert_eq!(field(SceneKind::Sedov, BlastSpec { charge_energy: Some(0.0), ..BlastSpec::default() }).0, "charge_energy");
}

#[test]
fn the_exact_solver_refuses_the_jwl_products() {
    let s = scenes::build(SceneKind::FreeAir, &params(20, BlastSpec::default())).unwrap();
    let config = SchemeConfig { solver: RiemannSolverKind::Exact, ..SchemeConfig::first_order() };
    let e = Simulation::new(s.setup, config).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, SolverError::Unsupported(_)), "{e:?}");
    assert!(
        msg.contains("exact Riemann solver needs ideal-gas") && msg.contains("'tnt' is JWL") && msg.contains("use llf, hll or hllc"),
        "{msg}"
    );
}

#[test]
fn sedov_layout_energy_and_reference() {
    for g in Geometry::ALL {
        let s = scenes::build(SceneKind::Sedov, &params(100, BlastSpec { geometry: g, ..BlastSpec::default() })).unwrap();
        let Reference::Sedov(exact) = &s.reference else { panic!("sedov reference") };
        let r = exact.shock_radius(1.0);
        assert_eq!(s.t_end, 1.0);
        assert_eq!(s.setup.particles.len(), 125);
        assert!((s.window.1 - 1.25 * r).abs() < 1e-12);
        assert!((s.ambient_pressure - 1e-6 / r.powi(g.dimension() as i32)).abs() < 1e-18);
        assert_eq!(exact.ambient().p, s.ambient_pressure);
        assert_eq!((0..125).filter(|&i| s.setup.particles.material[i] == 0).count(), blast::SEDOV_CORE_SHELLS);
        assert!(widths(&s).iter().all(|w| (w * 100.0 / r - 1.0).abs() < 1e-9), "{g}: equal shells R/N");
        assert_eq!(s.probes.len(), 4);
        let sim = s.start(hll()).unwrap();
        assert!((sim.deposited_energy() - 1.0).abs() < 1e-15);
    }
}

/// Measured with HLL (|R_num/R_exact − 1| in %, N = 50 / 200 / 800): spherical 1.77 / 0.45 /
/// 0.11, cylindrical 1.11 / 0.29 / 0.08, planar 2.15 / 1.15 / 0.41 (the planar shock lags).
#[test]
fn sedov_shock_radius_converges_in_all_geometries() {
    let limit_200 = [(Geometry::Planar, 0.015), (Geometry::Cylindrical, 0.005), (Geometry::Spherical, 0.007)];
    for (g, limit) in limit_200 {
        let mut errs = Vec::new();
        for n in [200, 400] {
            let s = scenes::build(SceneKind::Sedov, &params(n, BlastSpec { geometry: g, ..BlastSpec::default() })).unwrap();
            let Reference::Sedov(exact) = &s.reference else { panic!() };
            let mut sim = s.start(hll()).unwrap();
            sim.advance_to(s.t_end).unwrap();
            let r = measured_shock_radius(&sim, s.ambient_pressure).unwrap();
            errs.push((r / exact.shock_radius(s.t_end) - 1.0).abs());
            assert!(sim.drift().energy.abs() < 1e-12, "{g}: energy drift {}", sim.drift().energy);
            assert!(sim.live_particles() < sim.particles().len(), "{g}: the blast never reaches the outer wall");
        }
        assert!(errs[0] < limit, "{g}: N = 200 shock radius error {}", errs[0]);
        assert!(errs[1] < 0.75 * errs[0], "{g}: converging {errs:?}");
    }
}

/// The active front computes only the gas the blast has reached and gives the same answer.
#[test]
fn active_front_saving_and_equivalence_on_sedov() {
    let s = scenes::build(SceneKind::Sedov, &params(400, BlastSpec::default())).unwrap();
    let mut with = s.start(hll()).unwrap();
    with.advance_to(s.t_end).unwrap();
    let mut full_scene = s.clone();
    full_scene.setup.active_front = None;
    let mut without = full_scene.start(hll()).unwrap();
    without.advance_to(s.t_end).unwrap();
    let st = with.stats();
    let fraction = st.particle_steps as f64 / (st.steps as f64 * with.particles().len() as f64);
    println!("sedov N = 400: {} steps, particle-steps {} = {:.3} of steps x particles", st.steps, st.particle_steps, fraction);
    // Measured 0.481 (the shock sweeps R ∝ t^0.4 of the 1.25 R range).
    assert!(fraction < 0.55, "{fraction}");
    let p_peak = (0..with.particles().len()).map(|i| with.pressure(i)).fold(0.0, f64::max);
    let dp = (0..with.particles().len()).map(|i| (with.pressure(i) - without.pressure(i)).abs()).fold(0.0, f64::max);
    println!("largest pressure difference with and without the active front: {:.3e} of the peak", dp / p_peak);
    assert!(dp < 1e-6 * p_peak, "active front changes p by {dp} (peak {p_peak})");
}

/// The outer radius bound: the numerical shock stays below R_Sedov + c0 t, and the gas next to
/// the outer wall is ambient up to the scheme's spurious motion in gas at rest (1 kg TNT, probe
/// at 2 m, default t_end = KB t_a + 2 t_o). Measured at N = 10: t_end 5.64 ms, shock 3.56 m,
/// bound 4.57 m, wall 5.71 m; at the wall p/p_a − 1 = −7.3e-4, u = −0.058 m/s. (Uniform air at
/// rest in these growing shells, without a blast, drifts to |u| ≈ 0.2 m/s = 6e-4 c0 within
/// 1 ms: the radial scheme does not keep a non-uniformly spaced rest state exactly. A shock
/// reflected from the wall would be ≥ 1e-2 p_a.)
#[test]
fn free_air_tnt_shock_stays_inside_its_bound() {
    let b = BlastSpec { probe_radii: Some(vec![2.0]), ..BlastSpec::default() };
    let s = scenes::build(SceneKind::FreeAir, &params(10, b)).unwrap();
    let mut sim = s.start(hll()).unwrap();
    sim.advance_to(s.t_end).unwrap();
    let r = measured_shock_radius(&sim, s.ambient_pressure).unwrap();
    let bound = blast::shock_radius_bound(Geometry::Spherical, 1.4, 1.225, 101325.0, 7.0e9 / 1630.0, s.t_end).unwrap();
    println!("t_end {} s: shock {r} m, bound {bound} m, outer wall {} m", s.t_end, s.window.1);
    assert!(r > 2.0, "the shock passed the probe: {r}");
    assert!(r < bound, "shock {r} beyond its bound {bound}");
    let last = sim.particles().len() - 1;
    let (p_last, u_last) = (sim.pressure(last), sim.particles().u[last][0]);
    assert!((p_last / 101325.0 - 1.0).abs() < 2e-3 && u_last.abs() < 0.5, "gas at the outer wall disturbed: p {p_last}, u {u_last}");
    assert!(sim.drift().energy.abs() < 1e-12);
}

/// The fireball's expanded shells merge up to twice the target spacing
/// (`MergeRule::hot_fraction`), and the gas at rest behind the blast up to twice the spacing
/// at 3/4 of its radius (`MergeRule::trail`): far fewer steps, the same blast outside it.
#[test]
fn free_air_merges_the_expanded_fireball_without_touching_the_blast() {
    let b = BlastSpec { probe_radii: Some(vec![1.0, 2.0, 5.0]), ..BlastSpec::default() };
    let s = scenes::build(SceneKind::FreeAir, &params(10, b)).unwrap();
    let rule = s.setup.merge.expect("free_air merges");
    assert!(rule.hot_density > 0.0 && rule.hot_fraction > rule.fraction && rule.trail > 0.0 && rule.trail_fraction > rule.fraction);
    let run = |setup: sphblast::simulation::Setup| {
        let mut sim = Simulation::new(setup, SchemeConfig::default()).unwrap();
        let mut pr = sphblast::probes::probes_at(&sim, &s.probes, s.ambient_pressure, false).unwrap();
        sphblast::probes::advance_with_probes(&mut sim, s.t_end, &mut pr).unwrap();
        (sim, pr)
    };
    let (hot, hot_pr) = run(s.setup.clone());
    let mut plain = s.setup.clone();
    plain.merge = Some(sphblast::simulation::MergeRule { hot_density: 0.0, hot_fraction: 0.0, trail: 0.0, ..rule });
    let (cold, cold_pr) = run(plain);
    let (sh, sc) = (hot.stats().steps, cold.stats().steps);
    println!("steps {sh} with the fireball merged, {sc} without; merges {} / {}", hot.stats().merges, cold.stats().merges);
    for (a, b) in hot_pr.iter().zip(&cold_pr) {
        let d = a.peak_overpressure() / b.peak_overpressure() - 1.0;
        let t = a.arrival_time() / b.arrival_time() - 1.0;
        let i = a.impulse() / b.impulse() - 1.0;
        println!("r = {}: peak {d:+.2e}, arrival {t:+.2e}, impulse {i:+.2e}", a.position());
        // Measured at N = 10 (κ = 0.00125): peak +2.3e-4 / +2.6e-3 / +1.1e-2, arrival ≤ 4.4e-4,
        // impulse ≤ 8.9e-4 at 1 / 2 / 5 m (7897 steps against 15 664).
        assert!(d.abs() < 0.03 && t.abs() < 1e-3 && i.abs() < 5e-3, "r = {}: {d} {t} {i}", a.position());
    }
    assert!(3 * sh < 2 * sc, "{sh} steps against {sc}");
    assert!(hot.drift().energy.abs() < 1e-12, "{:e}", hot.drift().energy);
}

/// Balloons from a weak to a hot charge reach their end time with every solver (issue 17).
/// A balloon of radius r and energy E in given air is one problem per E / r³ (lengths and
/// times scale with r at fixed E / r³: Hopkinson-Cranz, tests/hopkinson_cranz.rs), so the
/// sweep of r = 0.01 … 1 m × E = 1e3 … 1e9 J has five distinct cases, E / r³ = 1e3 … 1e15
/// J/m³; the first four run here (N = 10). The hottest, 1e15 (r = 1 cm with 1 GJ), is out of
/// reach without local time steps: its core's sound speed would take ~5e6 steps. Also a
/// small hot charge, r = 5 cm with 4.184 MJ, with llf and hll at both orders, and E / r³ =
/// 1e12 at the command line's N = 20 with hll at order 2: its fireball's hot rarefied edge
/// collapsed the step (1e-9 s to 6e-11 s, 1.2e8 steps projected) until a face density below a
/// tenth of its particle's falls back to first order (115 264 steps for r = 1 cm). Each run
/// has the command line's budget of 1e8 steps (the projection from the first, short steps is
/// up to 2.8e7), so a collapse fails instead of running for hours.
#[test]
fn balloons_from_weak_to_hot_reach_their_end_time() {
    let mut cases: Vec<(f64, f64, SchemeConfig, usize)> = Vec::new();
    for (r, e) in [(1.0, 1e3), (1.0, 1e6), (1.0, 1e9), (0.1, 1e9)] {
        for solver in RiemannSolverKind::ALL {
            cases.push((r, e, SchemeConfig { solver, ..SchemeConfig::default() }, 10));
        }
    }
    for solver in [RiemannSolverKind::Llf, RiemannSolverKind::Hll] {
        for order in [1, 2] {
            cases.push((0.05, 4.184e6, SchemeConfig { solver, order, ..SchemeConfig::first_order() }, 20));
        }
    }
    cases.push((0.1, 1e9, SchemeConfig { solver: RiemannSolverKind::Hll, ..SchemeConfig::default() }, 20));
    for (r, e, cfg, n) in cases {
        let b = BlastSpec { charge_model: ChargeModel::Balloon, charge_radius: Some(r), charge_energy: Some(e), ..BlastSpec::default() };
        let s = scenes::build(SceneKind::FreeAir, &params(n, b)).unwrap();
        let mut sim = s.start(cfg).unwrap();
        sim.set_step_budget(Some(100_000_000));
        let what = format!("r = {r} m, E = {e} J, N = {n}, {} order {}", cfg.solver.name(), cfg.order);
        sim.advance_to(s.t_end).unwrap_or_else(|err| panic!("{what}: {err}"));
        assert_eq!(sim.time(), s.t_end, "{what}");
        let p = sim.particles();
        assert!((0..p.len()).all(|i| p.rho[i] > 0.0 && sim.pressure(i) >= 0.0), "{what}: rho > 0, p >= 0");
        assert!(sim.drift().energy.abs() < 1e-12, "{what}: energy drift {:e}", sim.drift().energy);
        println!("{what}: {} steps to t_end = {:.4e} s", sim.stats().steps, s.t_end);
    }
}
