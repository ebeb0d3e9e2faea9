//! The afterburn option of `free_air` tnt (energy released into the products over a time
//! window): the energy it releases and books, its bitwise absence outside the window, its
//! effect on the blast against the independent Lagrangian code (docs/benchmarks/
//! blast_reference), and the refusals.

use sphblast::SolverError;
use sphblast::config::SchemeConfig;
use sphblast::eos::Jwl;
use sphblast::probes::{self, BlastProbe};
use sphblast::scenes::blast::{AFTERBURN_MAX_ENERGY_DENSITY, AfterburnSpec, BlastSpec, ChargeModel};
use sphblast::scenes::{self, SceneKind, SceneParams};
use sphblast::simulation::Simulation;

/// TNT's JWL (`Jwl::tnt`): ρ0 and the detonation energy per unit volume E0.
const RHO0: f64 = 1630.0;
const E0: f64 = 7.0e9;

#[test]
fn the_constants_are_the_products_own() {
    let jwl = Jwl::tnt();
    assert_eq!((jwl.rho0, jwl.e0), (RHO0, E0));
    assert_eq!(AFTERBURN_MAX_ENERGY_DENSITY, 3.0 * jwl.e0);
}

fn params(n: usize, blast: BlastSpec, t_end: Option<f64>) -> SceneParams {
    SceneParams { particles: n, blast, t_end, ..SceneParams::default() }
}

fn run(n: usize, blast: BlastSpec, t_end: Option<f64>) -> (Simulation, Vec<BlastProbe>) {
    let s = scenes::build(SceneKind::FreeAir, &params(n, blast, t_end)).unwrap();
    let mut sim = s.start(SchemeConfig::default()).unwrap();
    let mut pr = probes::probes_at(&sim, &s.probes, s.ambient_pressure, false).unwrap();
    probes::advance_with_gauges(&mut sim, s.t_end, &mut pr, None).unwrap();
    (sim, pr)
}

fn with(q: f64, start: f64, end: f64) -> BlastSpec {
    BlastSpec { afterburn: Some(AfterburnSpec { energy_density: q, start, end }), ..BlastSpec::default() }
}

/// The release is Q m/ρ0 over the window, the part of it inside [0, t] when the run stops
/// inside it, booked so that the energy drift stays at round-off.
#[test]
fn it_releases_its_energy_and_books_it() {
    let (q, t1, t2) = (0.25 * E0, 5e-5, 5e-4);
    let total = q * 1.0 / RHO0;
    for (t_end, share) in [(2.75e-4, 0.5), (1e-3, 1.0)] {
        let (sim, _) = run(10, with(q, t1, t2), Some(t_end));
        let released = sim.deposited_energy();
        assert!((released - share * total).abs() < 1e-12 * total, "t_end {t_end}: {released} against {}", share * total);
        let d = sim.drift();
        assert!(d.energy.abs() < 1e-13 && d.mass.abs() < 1e-15, "{d:?}");
    }
}

/// A window after the end time, or a zero energy, changes nothing, bitwise.
#[test]
fn outside_its_window_it_changes_nothing() {
    let t_end = Some(2e-4);
    let (plain, _) = run(10, BlastSpec::default(), t_end);
    for b in [with(E0, 3e-4, 4e-4), with(0.0, 0.0, 1e-4)] {
        let (sim, _) = run(10, b.clone(), t_end);
        assert_eq!(sim.particles(), plain.particles(), "{b:?}");
        assert_eq!(sim.deposited_energy(), 0.0);
    }
}

/// The independent code's summary (docs/benchmarks/blast_reference/results, written by its
/// `run.sh`): per probe radius R (m), peak overpressure (kPa) and positive impulse (kPa·ms).
fn reference(summary: &str) -> Vec<(f64, f64, f64)> {
    summary
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            (v[0], v[1], v[4])
        })
        .collect()
}

/// 0.25 E0 over 0.05-0.5 ms raises the peaks and impulses as the independent code says it
/// does: its level 2 with that release (results/ab_1.75e9_5e-5_5e-4) against its level 2
/// without (results/tnt_L2) gives peak ×1.110 / 1.074 and impulse ×1.080 / 1.093 at Z = 2 / 5.
/// Measured at N = 10: peak ×1.111 / 1.075, impulse ×1.083 / 1.095 (within 0.24 % of the
/// reference); the reference's own levels 1 and 2 differ by up to 0.26 % in these ratios.
/// Bound: 1 %.
#[test]
fn it_strengthens_the_blast_as_the_independent_code_does() {
    let with_ab = reference(include_str!("../docs/benchmarks/blast_reference/results/ab_1.75e9_5e-5_5e-4_summary.txt"));
    let without = reference(include_str!("../docs/benchmarks/blast_reference/results/tnt_L2_summary.txt"));
    let radii = [2.0, 5.0];
    let ratio = |r: f64| {
        let (a, b) = (with_ab.iter().find(|x| x.0 == r).unwrap(), without.iter().find(|x| x.0 == r).unwrap());
        (a.1 / b.1, a.2 / b.2)
    };
    // Released at rest, as in the reference's afterburn runs.
    let b = |a: Option<AfterburnSpec>| BlastSpec {
        probe_radii: Some(radii.to_vec()),
        afterburn: a,
        programmed_burn: Some(false),
        ..BlastSpec::default()
    };
    let t_end = Some(13e-3);
    let (_, plain) = run(10, b(None), t_end);
    let (_, burnt) = run(10, b(Some(AfterburnSpec { energy_density: 0.25 * E0, start: 5e-5, end: 5e-4 })), t_end);
    for ((p, a), r) in plain.iter().zip(&burnt).zip(radii) {
        let (rp, ri) = ratio(r);
        let peak = a.peak_overpressure() / p.peak_overpressure();
        let impulse = a.impulse() / p.impulse();
        println!("R = {r}: peak x{peak:.4} (reference x{rp:.4}), impulse x{impulse:.4} (x{ri:.4})");
        assert!((peak / rp - 1.0).abs() < 0.01, "peak at {r}: x{peak} against x{rp}");
        assert!((impulse / ri - 1.0).abs() < 0.01, "impulse at {r}: x{impulse} against x{ri}");
    }
}

#[test]
fn bad_values_and_other_charges_are_refused_naming_the_field() {
    let cases = [
        (with(-1.0, 0.0, 1e-3), "charge.afterburn_energy", "0 <= Q"),
        (with(1e12, 0.0, 1e-3), "charge.afterburn_energy", "0 <= Q"),
        (with(E0, -1e-4, 1e-3), "charge.afterburn_start", ">= 0"),
        (with(E0, 1e-3, 1e-3), "charge.afterburn_end", "> the start of the release"),
        (with(E0, 0.0, f64::NAN), "charge.afterburn_end", "finite"),
        (BlastSpec { charge_model: ChargeModel::Balloon, ..with(E0, 0.0, 1e-3) }, "charge.afterburn_energy", "tnt only"),
    ];
    for (b, field, allowed) in cases {
        match scenes::build(SceneKind::FreeAir, &params(10, b.clone(), None)) {
            Err(SolverError::InvalidConfig { field: f, allowed: a, .. }) => {
                assert_eq!(f, field, "{b:?}");
                assert!(a.contains(allowed), "{b:?}: {a}");
            }
            other => panic!("{b:?}: {:?}", other.map(|s| s.kind)),
        }
    }
    match scenes::build(SceneKind::Sedov, &params(10, with(E0, 0.0, 1e-3), None)) {
        Err(SolverError::InvalidConfig { field, allowed, .. }) => {
            assert_eq!(field, "charge.afterburn_energy");
            assert!(allowed.contains("free_air tnt only"), "{allowed}");
        }
        other => panic!("sedov: {:?}", other.map(|s| s.kind)),
    }
}
