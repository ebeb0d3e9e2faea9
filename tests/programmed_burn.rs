//! The programmed burn of `free_air` tnt (the default start of the charge): the burn itself
//! (the lighting front runs at D from the centre, nothing ahead of it moves, every shell is
//! burnt by the time it should be), conservation, and the near-field blast against the
//! independent Lagrangian code's detonated charge (docs/benchmarks/blast_reference, mode 3,
//! the same burn).
//!
//! ```text
//! cargo test --release --test programmed_burn -- --nocapture
//! ```

use sphblast::config::SchemeConfig;
use sphblast::eos::Jwl;
use sphblast::probes;
use sphblast::scenes::blast::BlastSpec;
use sphblast::scenes::{self, SceneKind, SceneParams};
use sphblast::simulation::{BURN_WIDTH, Simulation};

const RADII: [f64; 4] = [0.2, 0.3, 0.5, 0.7];

fn start(n: usize, burn: Option<bool>, probe_radii: &[f64], t_end: f64) -> (scenes::Scene, Simulation) {
    let blast = BlastSpec { probe_radii: Some(probe_radii.to_vec()), programmed_burn: burn, ..BlastSpec::default() };
    let s = scenes::build(SceneKind::FreeAir, &SceneParams { particles: n, blast, t_end: Some(t_end), ..SceneParams::default() }).unwrap();
    let sim = s.start(SchemeConfig::default()).unwrap();
    (s, sim)
}

/// Peak overpressures (Pa) at `RADII` at resolution N, detonated (the default).
fn near_peaks(n: usize) -> Vec<f64> {
    let (s, mut sim) = start(n, None, &RADII, 1e-3);
    let mut pr = probes::probes_at(&sim, &s.probes, s.ambient_pressure, false).unwrap();
    probes::advance_with_gauges(&mut sim, s.t_end, &mut pr, None).unwrap();
    let d = sim.drift();
    assert!(d.energy.abs() < 1e-13 && d.mass.abs() < 1e-15, "{d:?}");
    pr.iter()
        .map(|p| {
            assert!(p.phase_ended(), "the positive phase at {} m has ended", p.position());
            p.peak_overpressure()
        })
        .collect()
}

/// The lighting front: halfway through the burn, every explosive shell lit long enough ago
/// (t ≥ t_l + 1.5 Δr0/D) is burnt, every one the front will reach only after more than three
/// shells is all but untouched (nothing outruns the detonation), and once the front has
/// crossed the charge every shell is burnt and the run is an ordinary JWL run.
#[test]
fn the_front_runs_at_the_detonation_velocity() {
    let (d, _) = Jwl::TNT_DETONATION;
    let rho0 = Jwl::tnt().rho0;
    let (_, mut sim) = start(20, None, &[1.0], 1e-4);
    let n_charge = (0..sim.particles().len()).filter(|&i| sim.particles().material[i] == 0).count();
    assert_eq!(n_charge, 20);
    let r_c = (3.0 / (4.0 * std::f64::consts::PI * rho0)).cbrt();
    let dr = r_c / 20.0;
    // Nothing is lit at the start.
    assert!((0..n_charge).all(|i| sim.burn_fraction(i) == 0.0));
    let t_half = 0.5 * r_c / d;
    sim.advance_to(t_half).unwrap();
    for i in 0..n_charge {
        // The initial centre radius of shell i (equal shells of Δr0 = r_c/N at ρ0).
        let r0 = (i as f64 + 0.5) * dr;
        let t_l = r0 / d;
        let f = sim.burn_fraction(i);
        if t_half >= t_l + BURN_WIDTH * dr / d {
            assert_eq!(f, 1.0, "shell {i} (r0 = {r0}) lit at {t_l} s is burnt by {t_half} s");
        } else if t_l > t_half + 3.0 * dr / d {
            // Unlit: only the ambient air's 1 atm (1e-5 of the CJ pressure) and the foot of
            // the front's own shock reach it (measured at most F 1e-4, ρ/ρ0 − 1 4e-5,
            // 0.15 m/s against the front's 750 m/s).
            let (rho, u) = (sim.particles().rho[i], sim.particles().u[i][0]);
            assert!(f < 1e-3, "shell {i} ahead of the front: F = {f}");
            assert!((rho / rho0 - 1.0).abs() < 1e-4 && u.abs() < 1.0, "shell {i} ahead of the front: rho {rho}, u {u}");
        }
    }
    sim.advance_to(1.05 * (r_c + BURN_WIDTH * dr) / d).unwrap();
    assert!((0..sim.particles().len()).all(|i| sim.burn_fraction(i) == 1.0), "every shell burnt");
    let dft = sim.drift();
    assert!(dft.energy.abs() < 1e-13 && dft.mass == 0.0, "{dft:?}");
}

/// `programmed_burn: None` is the burn: the same run, bitwise, as `Some(true)`; at rest
/// (`Some(false)`) the charge has no burn fractions at all.
#[test]
fn the_burn_is_the_default_and_can_be_turned_off() {
    let run = |burn| {
        let (_, mut sim) = start(10, burn, &[1.0], 2e-5);
        sim.advance_to(2e-5).unwrap();
        sim
    };
    let (auto, on, off) = (run(None), run(Some(true)), run(Some(false)));
    assert_eq!(auto.particles(), on.particles());
    assert_ne!(auto.particles(), off.particles());
    let (_, fresh) = start(10, Some(false), &[1.0], 2e-5);
    assert!((0..fresh.particles().len()).all(|i| fresh.burn_fraction(i) == 1.0));
}

/// The independent code's detonated charge, its near-field probes (NEAR=1, level 5:
/// results/near_det_L5_summary.txt): peak overpressure (Pa) at `RADII`; levels 3, 4 and 5
/// agree within 1.1-2.2 % at 0.2-0.3 m and 0.4 % at 0.5-0.7 m.
fn reference() -> Vec<f64> {
    let summary = include_str!("../docs/benchmarks/blast_reference/results/near_det_L5_summary.txt");
    RADII
        .iter()
        .map(|&r| {
            let row = summary
                .lines()
                .filter(|l| !l.starts_with('#'))
                .map(|l| l.split_whitespace().map(|x| x.parse::<f64>().unwrap()).collect::<Vec<_>>())
                .find(|v| v[0] == r)
                .unwrap_or_else(|| panic!("no row for R = {r}"));
            row[1] * 1e3
        })
        .collect()
}

/// Near the charge (Z = 0.2-0.7 m/kg^(1/3)) the blast of the detonated charge converges to
/// the independent code's. Measured (peak − reference)/reference at 0.2 / 0.3 / 0.5 / 0.7 m:
/// N = 20 (the default) −30.5 / −17.2 / −7.2 / −2.4 %, N = 40 −14.3 / −6.5 / −4.7 / −0.6 %,
/// N = 80 −4.9 / −5.5 / −2.6 / −1.1 %: the steep peak close in needs many shells (the default
/// resolves Z ≥ 0.5 within 8 %). Asserted: N = 40 closer than N = 20 at every probe, and
/// within 20 / 10 / 8 / 3 %.
#[test]
fn near_field_converges_to_the_independent_detonated_charge() {
    let reference = reference();
    let coarse = near_peaks(20);
    let fine = near_peaks(40);
    let bounds = [0.20, 0.10, 0.08, 0.03];
    for (k, r) in RADII.iter().enumerate() {
        let (c, f) = (coarse[k] / reference[k] - 1.0, fine[k] / reference[k] - 1.0);
        println!("R = {r} m: N = 20 {:+.2} %, N = 40 {:+.2} % (reference {:.4e} Pa)", 100.0 * c, 100.0 * f, reference[k]);
        assert!(f.abs() < c.abs(), "R = {r}: N = 40 ({f:+.4}) not closer than N = 20 ({c:+.4})");
        assert!(f.abs() < bounds[k], "R = {r}: N = 40 {:+.2} % of the reference", 100.0 * f);
    }
}
