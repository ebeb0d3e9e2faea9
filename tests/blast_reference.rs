//! 1 kg TNT in free air against an independent reference of the same model: a staggered
//! von Neumann-Richtmyer Lagrangian code with artificial viscosity (JWL products, ideal-gas
//! air), converged over six levels (docs/benchmarks/blast_reference/, its source and
//! outputs), for both starts of the charge: detonated from its centre by a programmed burn
//! (the default) and released at rest. Unlike Kingery-Bulmash, which also measures the model
//! (no afterburning, ideal air), this reference isolates sphblast's discretisation error: the
//! default run must sit near it and close in on it as N doubles.
//!
//! ```text
//! cargo test --release --test blast_reference -- --nocapture
//! ```

use sphblast::config::SchemeConfig;
use sphblast::probes::{self, BlastProbe};
use sphblast::scenes::blast::BlastSpec;
use sphblast::scenes::{self, SceneKind, SceneParams};

/// A reference at Z = 1, 2, 5, 10 m (W = 1 kg): (R m, peak overpressure Pa, arrival s,
/// positive impulse Pa·s).
type Reference = [(f64, f64, f64, f64); 4];

/// The products released at rest. Peak: Richardson over the three finest far-field spacings,
/// error bars 0.3 / 2.6 / 0.26 / 0.06 kPa (0.03-1.5 %); arrival and impulse: the finest level,
/// whose change from the next coarser is at most 0.12 % (arrival) and 0.06 % (impulse)
/// (`python3 docs/benchmarks/blast_reference/converged.py`).
const AT_REST: Reference =
    [(1.0, 986.0e3, 0.5115e-3, 123.18), (2.0, 173.0e3, 1.972e-3, 71.88), (5.0, 30.3e3, 9.077e-3, 32.66), (10.0, 10.77e3, 22.78e-3, 16.54)];

/// The charge detonated from its centre (mode 3 of the reference code, the same programmed
/// burn), estimated in the same way: peak error bars 0.7 / 2.5 / 0.24 / 0.06 kPa; arrival and
/// impulse of the finest level (`python3 docs/benchmarks/blast_reference/converged.py
/// results det`).
const DETONATED: Reference =
    [(1.0, 950.8e3, 0.5184e-3, 121.97), (2.0, 172.6e3, 1.984e-3, 71.84), (5.0, 30.2e3, 9.093e-3, 32.62), (10.0, 10.76e3, 22.80e-3, 16.53)];

/// `free_air` 1 kg TNT at the default settings but N and the start of the charge (`None`:
/// the default, the programmed burn), probes at the reference radii.
fn run(particles: usize, burn: Option<bool>) -> Vec<BlastProbe> {
    let blast = BlastSpec { probe_radii: Some(AT_REST.iter().map(|r| r.0).collect()), programmed_burn: burn, ..BlastSpec::default() };
    let s = scenes::build(SceneKind::FreeAir, &SceneParams { particles, blast, ..SceneParams::default() }).unwrap();
    let mut sim = s.start(SchemeConfig::default()).unwrap();
    let mut pr = probes::probes_at(&sim, &s.probes, s.ambient_pressure, false).unwrap();
    probes::advance_with_gauges(&mut sim, s.t_end, &mut pr, None).unwrap();
    pr
}

/// Relative deviations (peak, arrival, impulse) of each probe from the reference.
fn deviations(pr: &[BlastProbe], reference: &Reference) -> Vec<(f64, f64, f64)> {
    pr.iter()
        .zip(reference)
        .map(|(p, &(_, peak, ta, is))| {
            assert!(p.phase_ended(), "the positive phase has ended by t_end");
            (p.peak_overpressure() / peak - 1.0, p.arrival_time() / ta - 1.0, p.impulse() / is - 1.0)
        })
        .collect()
}

/// The default N = 20 within `peak` of the reference and closer than N = 10, the arrival
/// within 1 % and the impulse within 0.5 %.
fn check(burn: Option<bool>, reference: &Reference, peak: f64) {
    let coarse = deviations(&run(10, burn), reference);
    let fine = deviations(&run(20, burn), reference);
    for (k, ((c, f), r)) in coarse.iter().zip(&fine).zip(reference).enumerate() {
        println!(
            "Z = {}: peak {:+.2} % (N = 10: {:+.2} %), arrival {:+.2} %, impulse {:+.2} %",
            r.0,
            100.0 * f.0,
            100.0 * c.0,
            100.0 * f.1,
            100.0 * f.2
        );
        assert!(f.0.abs() < peak, "probe {k}: peak {:+.3} % of the reference", 100.0 * f.0);
        assert!(f.0.abs() < c.0.abs(), "probe {k}: N = 20 ({:+.3}) not closer than N = 10 ({:+.3})", f.0, c.0);
        assert!(f.1.abs() < 0.01, "probe {k}: arrival {:+.3} %", 100.0 * f.1);
        assert!(f.2.abs() < 0.005, "probe {k}: impulse {:+.3} %", 100.0 * f.2);
    }
}

/// Released at rest (`--programmed-burn false`), measured (hllc, order 2, CFL 0.5, hybrid),
/// relative to the reference at Z = 1 / 2 / 5 / 10: N = 10: peak −9.5 / −4.5 / −3.7 / −5.8 %;
/// N = 20: −4.8 / −2.1 / −2.4 / −3.5 %, arrival −0.5 / −0.3 / −0.1 / −0.1 %, impulse −0.1 /
/// 0.0 / +0.1 / +0.2 %. Bounds: the peak within 6.5 % (its worst −4.8 % at Z = 1,
/// under-resolved near the charge, with headroom) and below the reference by less than N = 10
/// is (convergence towards an independent code, not just closeness); arrival within 1 % and
/// impulse within 0.5 % (measured at most 0.49 % and 0.16 %, the reference's own uncertainty
/// 0.12 % and 0.06 %).
#[test]
fn free_air_tnt_at_rest_converges_to_an_independent_lagrangian_code() {
    check(Some(false), &AT_REST, 0.065);
}

/// Detonated by the programmed burn (the default), measured at Z = 1 / 2 / 5 / 10: N = 10:
/// peak −9.3 / −4.0 / −3.7 / −5.9 %; N = 20: −3.7 / −2.6 / −2.3 / −3.6 %, arrival +0.1 / −0.1 /
/// −0.1 / −0.1 %, impulse +0.1 / −0.1 / 0.0 / +0.1 %. The same bounds.
#[test]
fn free_air_tnt_detonated_converges_to_an_independent_lagrangian_code() {
    check(None, &DETONATED, 0.065);
}
