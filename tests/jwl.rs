//! JWL equation of state (src/eos.rs): inverse energy, thermodynamic consistency of c² against
//! finite-difference isentropes, hyperbolicity along the products' isentrope, the ideal-gas limit
//! γ = ω + 1, the constant-volume and Chapman-Jouguet states of the LLNL TNT set, the energy
//! bookkeeping, and how the Riemann solvers cope with a non-ideal EOS.

use nalgebra::SVector;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sphblast::SolverError;
use sphblast::boundary::Boundaries;
use sphblast::config::SchemeConfig;
use sphblast::eos::{Eos, EquationOfState, Jwl, Material};
use sphblast::particles::{Particles, Role};
use sphblast::reference::kingery_bulmash::TNT_SPECIFIC_ENERGY;
use sphblast::riemann::{RiemannSolverKind, SideState};
use sphblast::simulation::{Setup, Simulation};

fn logspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|k| a * (b / a).powf(k as f64 / n as f64)).collect()
}

/// States (ρ, ε) with 0.35 ≤ V ≤ 1000 and 0 ≤ ε ≤ 20 MJ/kg.
fn states(j: &Jwl) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for v in logspace(0.35, 1000.0, 60) {
        for eps in [0.0, 1e3, 1e5, 1e6, j.initial_specific_energy(), 2e7] {
            // At ε = 0 and V > 200 the pressure underflows to 0.
            if eps > 0.0 || v < 200.0 {
                out.push((j.rho0 / v, eps));
            }
        }
    }
    out
}

/// The products' isentrope through (V0, ε0): dε/dV = −p/ρ0, integrated in ln V with RK4,
/// `n` steps to V1. Returns the nodes (V, ε).
fn isentrope(j: &Jwl, v0: f64, eps0: f64, v1: f64, n: usize) -> Vec<(f64, f64)> {
    let rhs = |l: f64, e: f64| {
        let v = l.exp();
        -j.pressure(j.rho0 / v, e) / j.rho0 * v
    };
    let (l0, l1) = (v0.ln(), v1.ln());
    let h = (l1 - l0) / n as f64;
    let mut e = eps0;
    let mut out = vec![(v0, eps0)];
    for k in 0..n {
        let l = l0 + k as f64 * h;
        let k1 = rhs(l, e);
        let k2 = rhs(l + 0.5 * h, e + 0.5 * h * k1);
        let k3 = rhs(l + 0.5 * h, e + 0.5 * h * k2);
        let k4 = rhs(l + h, e + h * k3);
        e += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        out.push(((l + h).exp(), e));
    }
    out
}

#[test]
fn parameters_are_checked() {
    let t = Jwl::tnt();
    assert_eq!(Jwl::new(t.rho0, t.a, t.b, t.r1, t.r2, t.omega, t.e0).unwrap(), t);
    let bad = [
        ("rho0", Jwl::new(0.0, t.a, t.b, t.r1, t.r2, t.omega, t.e0)),
        ("A", Jwl::new(t.rho0, -1.0, t.b, t.r1, t.r2, t.omega, t.e0)),
        ("B", Jwl::new(t.rho0, t.a, f64::NAN, t.r1, t.r2, t.omega, t.e0)),
        ("R1", Jwl::new(t.rho0, t.a, t.b, 0.0, t.r2, t.omega, t.e0)),
        ("R2", Jwl::new(t.rho0, t.a, t.b, t.r1, -0.95, t.omega, t.e0)),
        ("omega", Jwl::new(t.rho0, t.a, t.b, t.r1, t.r2, 0.0, t.e0)),
        ("E0", Jwl::new(t.rho0, t.a, t.b, t.r1, t.r2, t.omega, f64::INFINITY)),
    ];
    for (name, r) in bad {
        match r {
            Err(SolverError::InvalidConfig { field, allowed, .. }) => {
                assert!(field.contains(name), "{field}");
                assert!(!allowed.is_empty());
            }
            other => panic!("{name}: expected InvalidConfig, got {other:?}"),
        }
    }
}

#[test]
fn internal_energy_inverts_pressure() {
    let j = Jwl::tnt();
    let mut worst = 0.0f64;
    for (rho, eps) in states(&j) {
        let p = j.pressure(rho, eps);
        let back = j.internal_energy(rho, p);
        // Round-off scale: the terms of p, divided by ω ρ.
        let scale = (j.reference_pressure(j.relative_volume(rho)).abs() + j.omega * rho * eps) / (j.omega * rho);
        worst = worst.max((back - eps).abs() / scale);
    }
    eprintln!("internal_energy(pressure(rho, eps)) - eps: <= {worst:.2e} of the term scale");
    // Measured 2.0e-16.
    assert!(worst < 4e-15, "{worst:e}");
}

#[test]
fn sound_speed_is_the_isentropic_derivative() {
    let j = Jwl::tnt();
    // (1) At arbitrary states: a local isentrope ρ ± δ with dε = (p/ρ²) dρ (RK4), central difference.
    let mut worst = 0.0f64;
    for (rho, eps) in states(&j) {
        // Step small against the scale ρ/(R2 V) of the exponential terms.
        let d = 1e-4 * rho / (j.r2 * j.relative_volume(rho)).max(1.0);
        let step = |sign: f64| {
            let f = |r: f64, e: f64| j.pressure(r, e) / (r * r);
            let h = sign * d;
            let k1 = f(rho, eps);
            let k2 = f(rho + 0.5 * h, eps + 0.5 * h * k1);
            let k3 = f(rho + 0.5 * h, eps + 0.5 * h * k2);
            let k4 = f(rho + h, eps + h * k3);
            j.pressure(rho + h, eps + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4))
        };
        let c2_fd = (step(1.0) - step(-1.0)) / (2.0 * d);
        let c2 = j.sound_speed_squared(rho, j.pressure(rho, eps));
        let c = j.sound_speed(rho, eps, j.pressure(rho, eps));
        assert!((c * c - c2).abs() <= 1e-14 * c2.abs());
        let rel = (c2 - c2_fd).abs() / c2.abs();
        assert!(rel.is_finite(), "rho = {rho}, eps = {eps}");
        worst = worst.max(rel);
    }
    eprintln!("c^2 vs local finite-difference isentrope: max rel diff {worst:.2e}");
    // Measured 6.0e-9 (truncation of the central difference).
    assert!(worst < 1e-6, "{worst:e}");

    // (2) Along the products' isentrope from the constant-volume state V = 1, ε = ε0 to V = 1000:
    // dp/dρ between neighbouring nodes.
    let path = isentrope(&j, 1.0, j.initial_specific_energy(), 1000.0, 40_000);
    let mut worst = 0.0f64;
    for w in path.windows(3) {
        let p = |(v, e): (f64, f64)| j.pressure(j.rho0 / v, e);
        let dp = p(w[2]) - p(w[0]);
        let drho = j.rho0 / w[2].0 - j.rho0 / w[0].0;
        let (v, e) = w[1];
        let c2 = j.sound_speed_squared(j.rho0 / v, j.pressure(j.rho0 / v, e));
        let rel = (dp / drho - c2).abs() / c2;
        assert!(rel.is_finite(), "V = {v}");
        worst = worst.max(rel);
    }
    eprintln!("c^2 vs isentrope from V = 1: max rel diff {worst:.2e}");
    // Measured 7.6e-8 (step 1.7e-4 in ln V).
    assert!(worst < 1e-6, "{worst:e}");
}

#[test]
fn products_isentrope_is_hyperbolic_and_tends_to_an_ideal_gas() {
    let j = Jwl::tnt();
    let path = isentrope(&j, 1.0, j.initial_specific_energy(), 1000.0, 40_000);
    let (mut min_c2, mut at) = (f64::INFINITY, 0.0);
    for &(v, e) in &path {
        let rho = j.rho0 / v;
        let c2 = j.sound_speed_squared(rho, j.pressure(rho, e));
        if c2 < min_c2 {
            min_c2 = c2;
            at = v;
        }
    }
    let (v_end, e_end) = *path.last().unwrap();
    eprintln!("min c^2 along the isentrope {min_c2:.4e} m^2/s^2 at V = {at:.1}; eps(V = 1000) = {e_end:.4e} J/kg");
    // Measured 1.2876e5 m²/s² (c = 359 m/s) at V = 1000: the minimum is at the end.
    assert!(min_c2 > 0.0);
    assert!(e_end > 0.0);
    // Ideal-gas limit γ = ω + 1: c² ρ/p → 1 + ω and p → ω ρ ε (the exponentials decay as e^(−R2 V)).
    let dev = |&(v, e): &(f64, f64)| {
        let rho = j.rho0 / v;
        let p = j.pressure(rho, e);
        ((j.sound_speed_squared(rho, p) * rho / p - (1.0 + j.omega)).abs(), (p - j.omega * rho * e).abs() / p)
    };
    let tail: Vec<_> = path.iter().filter(|s| s.0 >= 5.0).collect();
    for w in tail.windows(2) {
        // (until round-off, 1e-13, is reached)
        let (a, b) = (dev(w[0]), dev(w[1]));
        assert!((b.0 <= a.0 || b.0 < 1e-13) && (b.1 <= a.1 || b.1 < 1e-13), "not converging at V = {}", w[1].0);
    }
    for vv in [1.0, 3.0, 5.0, 10.0, 30.0, 100.0] {
        let s = path.iter().find(|s| s.0 >= vv).unwrap();
        eprintln!("V = {:.1}: |c^2 rho/p - (1 + omega)| = {:.2e}, |p - omega rho eps|/p = {:.2e}", s.0, dev(s).0, dev(s).1);
    }
    // Measured: 3.1e-2 and 3.6e-3 at V = 10, 2.4e-9 and 8.7e-11 at V = 30, 0 at V = 100.
    let at = |vv: f64| dev(path.iter().find(|s| s.0 >= vv).unwrap());
    assert!(at(10.0).0 < 0.05 && at(10.0).1 < 0.006);
    assert!(at(30.0).0 < 5e-9 && at(30.0).1 < 2e-10);
    assert!(at(100.0) == (0.0, 0.0));
    let rho = j.rho0 / v_end;
    assert_eq!(j.sound_speed_squared(rho, j.pressure(rho, e_end)) * rho / j.pressure(rho, e_end), 1.0 + j.omega);
    // Energy released by the isentropic expansion V = 1 → 1000.
    let released = j.initial_specific_energy() - e_end;
    eprintln!("released to V = 1000: {released:.4e} J/kg ({:.1} % of eps0)", 100.0 * released / j.initial_specific_energy());
    assert!(released > 0.9 * j.initial_specific_energy() && released < j.initial_specific_energy());
}

#[test]
fn constant_volume_and_chapman_jouguet_states_of_tnt() {
    let j = Jwl::tnt();
    // Instantaneous (constant-volume) detonation: V = 1, ε = ε0 = E0/ρ0.
    let p_cv = j.pressure(j.rho0, j.initial_specific_energy());
    let c_cv = j.sound_speed(j.rho0, j.initial_specific_energy(), p_cv);
    // CJ point from the Hugoniot and the Rayleigh line (no sound speed involved).
    let cj = j.chapman_jouguet();
    let rho_cj = j.rho0 / cj.relative_volume;
    let c_cj = j.sound_speed(rho_cj, j.internal_energy(rho_cj, cj.pressure), cj.pressure);
    eprintln!(
        "constant volume: p = {:.4} GPa, c = {c_cv:.1} m/s; CJ: V = {:.4}, p = {:.3} GPa, D = {:.1} m/s, \
         c_CJ = {c_cj:.2} m/s vs D V_CJ = {:.2} m/s (rel {:.1e}); p_cv/p_CJ = {:.4}",
        p_cv * 1e-9,
        cj.relative_volume,
        cj.pressure * 1e-9,
        cj.detonation_velocity,
        cj.detonation_velocity * cj.relative_volume,
        c_cj / (cj.detonation_velocity * cj.relative_volume) - 1.0,
        p_cv / cj.pressure
    );
    // LLNL Explosives Handbook, TNT at 1.630 g/cm³: D = 6.93 km/s, p_CJ = 0.210 Mbar.
    assert!((cj.detonation_velocity / 6930.0 - 1.0).abs() < 0.002, "D = {}", cj.detonation_velocity);
    assert!((cj.pressure / 21.0e9 - 1.0).abs() < 0.01, "p_CJ = {}", cj.pressure);
    // Sonic condition at CJ: D − u_CJ = c_CJ with u_CJ = D (1 − V_CJ), checks c² against the
    // Hugoniot independently of the finite differences above. Measured 3.3e-10 relative.
    let sonic = cj.detonation_velocity * cj.relative_volume;
    assert!((c_cj / sonic - 1.0).abs() < 1e-7, "c_CJ = {c_cj}, D V_CJ = {sonic}");
    // The constant-volume state: 8.384 GPa. For a γ-law products gas p_cv = p_CJ/2 exactly; the
    // JWL gives 0.40 p_CJ (its effective γ falls from 3.0 at CJ towards 1.3).
    assert!(p_cv > 0.35 * cj.pressure && p_cv < 0.5 * cj.pressure);
    assert!((p_cv - (j.reference_pressure(1.0) + j.omega * j.e0)).abs() < 1e-6 * p_cv);
}

#[test]
fn energy_bookkeeping_against_tnt_equivalence() {
    let j = Jwl::tnt();
    let eps0 = j.initial_specific_energy();
    eprintln!("eps0 = E0/rho0 = {eps0:.6e} J/kg, {:.4} x TNT equivalence", eps0 / TNT_SPECIFIC_ENERGY);
    assert_eq!(eps0, 7.0e9 / 1630.0);
    // 4.294 MJ/kg vs 4.184 MJ/kg: a JWL charge of W kg carries the energy of 1.026 W kg TNT.
    assert!((eps0 / TNT_SPECIFIC_ENERGY - 1.0 - 0.0264).abs() < 5e-4);
}

#[test]
fn material_dispatch_and_serialisation() {
    let m = Material::jwl("charge", Jwl::tnt());
    assert_eq!(m.eos, Eos::Jwl(Jwl::tnt()));
    let eos = m.eos.as_dyn();
    assert_eq!(eos.ideal_gamma(), None);
    assert!(eos.name().starts_with("JWL"));
    let j = Jwl::tnt();
    assert_eq!(eos.pressure(1000.0, 2e6), j.pressure(1000.0, 2e6));
    let json = serde_json::to_string(&m).unwrap();
    assert_eq!(serde_json::from_str::<Material>(&json).unwrap(), m);
    let bin = postcard::to_allocvec(&vec![Material::ideal("air", 1.4), m.clone()]).unwrap();
    assert_eq!(postcard::from_bytes::<Vec<Material>>(&bin).unwrap(), vec![Material::ideal("air", 1.4), m]);
}

/// A side state of JWL products as the scheme builds it (γ = NaN: not an ideal gas).
fn jwl_side(j: &Jwl, rho: f64, u: f64, eps: f64) -> SideState {
    let p = j.pressure(rho, eps);
    SideState::new(rho, u, p, j.sound_speed(rho, eps, p), eps + 0.5 * u * u, j.ideal_gamma().unwrap_or(f64::NAN))
}

#[test]
fn llf_and_hll_fluxes_are_consistent_and_symmetric_with_jwl_sides() {
    let j = Jwl::tnt();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for _ in 0..1000 {
        let v = 10f64.powf(rng.random_range(0.0..3.0));
        let l = jwl_side(&j, j.rho0 / v, rng.random_range(-2000.0..2000.0), rng.random_range(1e5..5e6));
        let air = SideState::ideal(rng.random_range(0.5..50.0), rng.random_range(-500.0..500.0), rng.random_range(1e4..1e8), 1.4);
        for solver in [RiemannSolverKind::Llf, RiemannSolverKind::Hll] {
            // Consistency: equal states give the physical flux.
            let f = solver.flux(&l, &l);
            let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs();
            assert!(close(f.p, l.p) && close(f.u_v, l.u) && close(f.pu, l.p * l.u), "{solver:?}: {f:?} vs {l:?}");
            // Mirror symmetry, JWL | air.
            let mirror = |s: &SideState| SideState { u: -s.u, ..*s };
            let a = solver.flux(&l, &air);
            let b = solver.flux(&mirror(&air), &mirror(&l));
            assert_eq!(a.p, b.p, "{solver:?}");
            assert_eq!(a.u_v, -b.u_v, "{solver:?}");
            assert_eq!(a.pu, -b.pu, "{solver:?}");
            assert!(a.p.is_finite() && a.u_v.is_finite() && a.pu.is_finite());
        }
    }
}

/// An isolated cloud: JWL products (V from 3 to 30) on the left, air on the right.
fn products_and_air(n: usize) -> Setup {
    let j = Jwl::tnt();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut p = Particles::<1>::default();
    let mut x = 0.0;
    for k in 0..n {
        let dx = 1e-3 * rng.random_range(0.8..1.2);
        x += dx;
        let (rho, eps, mat) = if k < n / 2 {
            (j.rho0 / rng.random_range(3.0..30.0), rng.random_range(1e6..3e6), 0)
        } else {
            (rng.random_range(1.0..2.0), rng.random_range(2e5..6e5), 1)
        };
        p.push(SVector::from([x]), SVector::from([rng.random_range(-50.0..50.0)]), rho * dx, rho, eps, mat, Role::Active);
    }
    Setup::planar(p, vec![Material::jwl("products", j), Material::ideal("air", 1.4)], Boundaries::free())
}

#[test]
fn llf_and_hll_run_jwl_products_conservatively() {
    for solver in [RiemannSolverKind::Llf, RiemannSolverKind::Hll] {
        let cfg = SchemeConfig { solver, ..SchemeConfig::first_order() };
        let setup = products_and_air(200);
        let air_momentum = |p: &Particles<1>| (0..p.len()).filter(|&i| p.material[i] == 1).map(|i| p.m[i] * p.u[i][0]).sum::<f64>();
        let p_air0 = air_momentum(&setup.particles);
        let mut sim = Simulation::new(setup, cfg).unwrap();
        for _ in 0..300 {
            sim.step(f64::INFINITY).unwrap();
        }
        let d = sim.drift();
        eprintln!("{solver:?}: t = {:.3e} s, drifts mass {:e}, momentum {:e}, energy {:e}", sim.time(), d.mass, d.momentum, d.energy);
        assert_eq!(d.mass, 0.0);
        assert!(d.momentum.abs() < 1e-13 && d.energy.abs() < 1e-13, "{solver:?}: {d:?}");
        let parts = sim.particles();
        assert!((0..parts.len()).all(|i| parts.rho[i] > 0.0 && parts.energy[i].is_finite()));
        // The products (p ~ 1e8 Pa) push the air (p ~ 2e5 Pa) to the right.
        let p_air1 = air_momentum(parts);
        eprintln!("{solver:?}: air momentum {p_air0:.4e} -> {p_air1:.4e} kg m/s per m^2");
        assert!(p_air1 > p_air0 + 1.0, "{solver:?}: air momentum {p_air0} -> {p_air1}");
    }
}

#[test]
fn exact_solver_refuses_jwl_clearly() {
    // The exact solver needs γ on each side; a JWL side has none (`ideal_gamma() == None`). The
    // simulation must refuse to be built, naming the material and the solvers that can do it.
    let cfg = SchemeConfig { solver: RiemannSolverKind::Exact, ..SchemeConfig::first_order() };
    match Simulation::new(products_and_air(200), cfg) {
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.contains("exact") && msg.contains("llf, hll or hllc") && msg.contains("JWL"), "unclear refusal: {msg}");
        }
        Ok(_) => panic!("the exact solver accepted a JWL material"),
    }
}
