//! `free_air` with a rigid wall at standoff (issue 18): the layout ends on the wall, the
//! reflected peak against the normal reflection of the measured incident shock and against the
//! Kingery-Bulmash normally reflected curves, the wall's work, and the refusals.

use sphblast::SolverError;
use sphblast::boundary::{End, Side};
use sphblast::config::SchemeConfig;
use sphblast::geometry::Geometry;
use sphblast::probes::{self, BlastProbe};
use sphblast::reference::kingery_bulmash::KingeryBulmash;
use sphblast::scenes::blast::{BlastSpec, ChargeModel};
use sphblast::scenes::{self, SceneKind, SceneParams};
use sphblast::simulation::Simulation;

const P0: f64 = 101_325.0;

fn params(blast: BlastSpec) -> SceneParams {
    SceneParams { particles: 20, blast, ..SceneParams::default() }
}

/// Run `free_air` with `blast`; returns the simulation, its probes and the wall gauge.
fn run(blast: BlastSpec, wall_velocity: f64) -> (Simulation, Vec<BlastProbe>, BlastProbe) {
    let s = scenes::build(SceneKind::FreeAir, &params(blast)).unwrap();
    let mut sim = s.start(SchemeConfig::default()).unwrap();
    sim.set_wall_velocity(Side::Right, wall_velocity).unwrap();
    let mut pr = probes::probes_at(&sim, &s.probes, s.ambient_pressure, false).unwrap();
    let mut gauge = probes::wall_gauge(&sim, s.ambient_pressure, false).unwrap();
    probes::advance_with_gauges(&mut sim, s.t_end, &mut pr, Some(&mut gauge)).unwrap();
    (sim, pr, gauge)
}

/// Normal reflection of a shock of overpressure `p` in an ideal gas (γ) at rest at `p0`:
/// the reflected overpressure P_r = 2 p + (γ + 1) p² / ((γ − 1) p + 2 γ p0).
fn normal_reflection(p: f64, p0: f64, gamma: f64) -> f64 {
    2.0 * p + (gamma + 1.0) * p * p / ((gamma - 1.0) * p + 2.0 * gamma * p0)
}

#[test]
fn the_shells_end_on_the_wall_and_probes_default_inside_it() {
    for g in Geometry::ALL {
        let b = BlastSpec { geometry: g, wall_standoff: Some(3.0), ..BlastSpec::default() };
        let s = scenes::build(SceneKind::FreeAir, &params(b)).unwrap();
        assert_eq!(s.setup.boundaries.right, End::wall(3.0), "{g:?}");
        assert_eq!(s.probes, vec![0.75, 1.5, 2.25]);
        let p = &s.setup.particles;
        let n = p.len();
        // The outermost shell's outer face is the wall.
        let last = s.setup.geometry.thickness(p.m[n - 1] / p.rho[n - 1], p.x[n - 1][0]);
        assert!((p.x[n - 1][0] + 0.5 * last - 3.0).abs() < 1e-9, "{g:?}: {} + {last}/2", p.x[n - 1][0]);
    }
}

#[test]
fn a_bad_standoff_is_refused_naming_it() {
    for (w, probes) in [(0.05, None), (f64::NAN, None), (-1.0, None), (2.0, Some(vec![1.0, 2.5]))] {
        let b = BlastSpec { wall_standoff: Some(w), probe_radii: probes, ..BlastSpec::default() };
        match scenes::build(SceneKind::FreeAir, &params(b)) {
            Err(SolverError::InvalidConfig { field, allowed, .. }) => {
                assert_eq!(field, "wall_standoff");
                assert!(allowed.contains("beyond 2 charge radii") && allowed.contains("every probe"), "{allowed}");
            }
            other => panic!("wall at {w}: {other:?}"),
        }
    }
}

/// 1 kg TNT, a wall at 5 m: the reflected peak over the incident one measured at 5 m without
/// the wall is the normal reflection of that incident shock (the issue asks 2 %), and peak
/// and impulse are near Kingery-Bulmash's normally reflected curves (10 % and 15 %).
#[test]
fn reflection_at_a_wall_follows_the_normal_shock_reflection_and_kingery_bulmash() {
    let r = 5.0;
    let (_, free, _) = run(BlastSpec { probe_radii: Some(vec![r]), ..BlastSpec::default() }, 0.0);
    let (sim, _, wall) = run(BlastSpec { wall_standoff: Some(r), ..BlastSpec::default() }, 0.0);
    let incident = free[0].peak_overpressure();
    let reflected = wall.peak_overpressure();
    let theory = normal_reflection(incident, P0, 1.4);
    let (kb_p, kb_i) = KingeryBulmash::reflected(1.0, r).unwrap();
    println!(
        "R = {r} m: incident {incident:.4e} Pa, reflected {reflected:.4e} Pa (normal reflection {theory:.4e}: {:+.2} %), \
         KB P_r {kb_p:.4e} ({:.3}), impulse {:.4e} Pa s, KB i_r {kb_i:.4e} ({:.3})",
        100.0 * (reflected / theory - 1.0),
        reflected / kb_p,
        wall.impulse(),
        wall.impulse() / kb_i
    );
    // Measured at N = 20: +1.4 % against the normal reflection; P_r / KB 0.954, i_r / KB 1.029.
    assert!((reflected / theory - 1.0).abs() < 0.02, "{reflected} against {theory}");
    assert!((reflected / kb_p - 1.0).abs() < 0.10 && (wall.impulse() / kb_i - 1.0).abs() < 0.15);
    // The arrival is the incident one's (the wall is where the free probe was), to 1 %.
    assert!((wall.arrival_time() / free[0].arrival_time() - 1.0).abs() < 0.01);
    // A wall at rest does no work; energy to round-off.
    assert_eq!(sim.wall_load(Side::Right).work, 0.0);
    assert!(sim.drift().energy.abs() < 1e-12, "{:e}", sim.drift().energy);
}

/// A planar wall moving away from the charge: the work the gas does on it, Σ p* u_w dt per unit
/// area, is the energy the ledger books through the boundary, to round-off.
#[test]
fn a_moving_wall_takes_the_work_the_gas_loses() {
    let b = BlastSpec {
        geometry: Geometry::Planar,
        charge_model: ChargeModel::Balloon,
        charge_radius: Some(0.05),
        charge_energy: Some(1e6),
        wall_standoff: Some(2.0),
        ..BlastSpec::default()
    };
    let (sim, _, wall) = run(b, 20.0);
    let w = sim.wall_load(Side::Right).work;
    let (_, inflow) = sim.boundary_inflow();
    println!("work on the wall {w:.6e} J/m2, energy booked through the boundaries {inflow:.6e}, peak {:.4e} Pa", wall.peak_overpressure());
    assert!(w > 0.0 && wall.peak_overpressure() > 0.1 * P0);
    assert!((w + inflow).abs() <= 1e-12 * w, "{w} against {inflow}");
    assert!(sim.drift().energy.abs() < 1e-12, "{:e}", sim.drift().energy);
}

/// Walls close to the charge (1 kg TNT, 0.2-0.5 m, N = 20 and 40): the wall pressure does not
/// dip below the ambient one before the reflected shock, and the wall's positive-phase
/// impulse is the integral of its own recorded history over the positive phase that starts
/// with the shock. (Before the wall face's limiter bound and the layout's last shells were
/// mended, a dip of 0.4-3 kPa ahead of the shock, after a rise above the arrival threshold,
/// ended the "first positive phase" there: the reported impulse at 0.5 m was 6e-4 Pa s for
/// about 2600.)
#[test]
fn a_close_wall_is_loaded_by_the_shock_alone() {
    for (n, r) in [(20, 0.2), (20, 0.3), (20, 0.5), (40, 0.4)] {
        let b = BlastSpec { wall_standoff: Some(r), ..BlastSpec::default() };
        let s = scenes::build(SceneKind::FreeAir, &SceneParams { particles: n, blast: b, ..SceneParams::default() }).unwrap();
        let mut sim = s.start(SchemeConfig::default()).unwrap();
        let mut gauge = probes::wall_gauge(&sim, s.ambient_pressure, true).unwrap();
        probes::advance_with_gauges(&mut sim, s.t_end, &mut [], Some(&mut gauge)).unwrap();
        let h = gauge.history();
        let peak = h.iter().map(|&(_, p)| p - P0).fold(f64::MIN, f64::max);
        // The shock: the first sample above 5 % of the peak overpressure.
        let i0 = h.iter().position(|&(_, p)| p - P0 > 0.05 * peak).unwrap();
        let dip = h[..i0].iter().map(|&(_, p)| p - P0).fold(0.0, f64::min);
        let mut own = 0.0;
        for w in h[i0.saturating_sub(1)..].windows(2) {
            if w[1].1 <= P0 {
                break;
            }
            own += 0.5 * (w[0].1 + w[1].1 - 2.0 * P0).max(0.0) * (w[1].0 - w[0].0);
        }
        let (_, kb_i) = KingeryBulmash::reflected(1.0, r).unwrap();
        println!(
            "N = {n}, R = {r} m: lowest overpressure before the shock {dip:.3e} Pa, impulse {:.5e} Pa s, own integral {own:.5e}, KB {kb_i:.4e}",
            gauge.impulse()
        );
        // Measured: no dip at all (0 Pa) and the two integrals within 3e-4.
        assert!(dip > -1e-6 * P0, "N = {n}, R = {r}: the wall pressure fell {dip} Pa below ambient before the shock");
        assert!((gauge.impulse() / own - 1.0).abs() < 0.01, "N = {n}, R = {r}: impulse {} against {own}", gauge.impulse());
        assert!(gauge.impulse() > 0.5 * kb_i, "N = {n}, R = {r}: impulse {} against KB {kb_i}", gauge.impulse());
    }
}
