//! Consistency checks of the Kingery-Bulmash free-air curves (src/reference/kingery_bulmash.rs):
//! units (metric vs the ft-lb ConWep set), continuity at the piece boundaries, monotonicity,
//! arrival time vs the Rankine-Hugoniot shock speed, reference values (OpenRadioss' Fig. 2-7
//! tables, Kinney-Graham), impulse vs a Friedlander pulse, and that every misprint found in
//! published copies is caught by at least one of these checks.

use sphblast::SolverError;
use sphblast::reference::kingery_bulmash::{
    AMBIENT_PRESSURE, Curve, INCIDENT_OVERPRESSURE, KingeryBulmash, SCALED_ARRIVAL_TIME, SCALED_INCIDENT_IMPULSE, SCALED_POSITIVE_DURATION,
    Segment, rankine_hugoniot_shock_speed,
};

/// log-spaced points on [a, b].
fn logspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|k| a * (b / a).powf(k as f64 / n as f64)).collect()
}

fn ev(c: &Curve, z: f64) -> f64 {
    c.eval(z).unwrap()
}

// ---------------------------------------------------------------------------------------------
// Ranges and errors
// ---------------------------------------------------------------------------------------------

#[test]
fn out_of_range_and_bad_input_give_clear_errors() {
    // Z = 0.1 m/kg^(1/3) is below the duration curve (0.147).
    match KingeryBulmash::free_air(1.0, 0.1) {
        Err(SolverError::InvalidConfig { field, value, allowed }) => {
            assert!(field.contains("scaled distance"), "{field}");
            assert!(value.starts_with("0.1"), "{value}");
            assert!(allowed.contains("0.147") && allowed.contains("40"), "{allowed}");
        }
        other => panic!("expected InvalidConfig, got {other:?}"),
    }
    assert!(KingeryBulmash::free_air(1.0, 41.0).is_err());
    assert!(KingeryBulmash::free_air(8.0, 0.25).is_err()); // Z = 0.125
    for (w, r) in [(0.0, 1.0), (-1.0, 1.0), (f64::NAN, 1.0), (f64::INFINITY, 1.0), (1.0, 0.0), (1.0, -2.0), (1.0, f64::NAN)] {
        match KingeryBulmash::free_air(w, r) {
            Err(SolverError::InvalidConfig { .. }) => {}
            other => panic!("W = {w}, R = {r}: expected InvalidConfig, got {other:?}"),
        }
    }
    // The ends of the range are accepted, every curve refuses just outside its own range.
    assert!(KingeryBulmash::scaled(KingeryBulmash::Z_MIN).is_ok());
    assert!(KingeryBulmash::scaled(KingeryBulmash::Z_MAX).is_ok());
    for c in KingeryBulmash::curves() {
        assert!(c.eval(c.z_min()).is_ok() && c.eval(c.z_max()).is_ok(), "{}", c.name);
        for z in [c.z_min() * (1.0 - 1e-9), c.z_max() * (1.0 + 1e-9), f64::NAN, 0.0, -1.0] {
            match c.eval(z) {
                Err(SolverError::InvalidConfig { field, allowed, .. }) => {
                    assert!(field.contains(c.name), "{field}");
                    assert!(allowed.contains(&c.z_min().to_string()), "{allowed}");
                }
                other => panic!("{} at Z = {z}: expected InvalidConfig, got {other:?}", c.name),
            }
        }
    }
}

#[test]
fn si_units_and_cube_root_scaling() {
    // Hopkinson-Cranz: at the same Z, pressures are equal and times and impulses scale with W^(1/3).
    for z in [0.2, 0.9, 3.0, 17.0] {
        let a = KingeryBulmash::free_air(1.0, z).unwrap();
        let b = KingeryBulmash::free_air(27.0, 3.0 * z).unwrap();
        let s = KingeryBulmash::scaled(z).unwrap();
        assert_eq!(a.peak_overpressure, s.peak_overpressure_kpa * 1e3);
        assert!((a.arrival_time - s.arrival_time_ms * 1e-3).abs() <= 1e-15 * a.arrival_time);
        assert!((a.positive_duration - s.positive_duration_ms * 1e-3).abs() <= 1e-15 * a.positive_duration);
        assert!((a.impulse - s.impulse_kpa_ms).abs() <= 1e-15 * a.impulse);
        let rel = |x: f64, y: f64| (x - y).abs() / y;
        assert!(rel(b.peak_overpressure, a.peak_overpressure) < 1e-12);
        assert!(rel(b.arrival_time, 3.0 * a.arrival_time) < 1e-12);
        assert!(rel(b.positive_duration, 3.0 * a.positive_duration) < 1e-12);
        assert!(rel(b.impulse, 3.0 * a.impulse) < 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------
// (1) Units: the metric set against the ft-lb set of ConWep (Kingery & Bulmash's native units)
// ---------------------------------------------------------------------------------------------

/// The ft-lb pieces (U = u0 + u1 log10 Z_ft; psi, ms/lb^(1/3), psi·ms/lb^(1/3)) as printed in the
/// ConWep-lineage copies; only u0, u1 and c0 differ from the metric pieces. The t_o piece 3 uses
/// u0 = −4.39590184126 with u1 = 3.1524725364 (see `misprints_are_caught`).
fn imperial(c: &Curve) -> Vec<(f64, f64, f64)> {
    match c.name {
        n if n == INCIDENT_OVERPRESSURE.name => vec![(-0.756579301809, 1.35034249993, 1.77284970457)],
        n if n == SCALED_ARRIVAL_TIME.name => vec![(-0.80501734056, 1.37407043777, -0.0423733936826)],
        n if n == SCALED_INCIDENT_IMPULSE.name => {
            vec![(1.04504877747, 3.24299066475, 1.43534136453), (-2.67912519532, 2.30629231803, 0.599008468099)]
        }
        n if n == SCALED_POSITIVE_DURATION.name => vec![
            (0.209440059933, 5.11588554305, -0.801052722864),
            (-5.06778493835, 9.2996288611, 0.115874238335),
            (-4.39590184126, 3.1524725364, 0.50659210403),
        ],
        _ => unreachable!(),
    }
}

const FT_PER_M: f64 = 1.0 / 0.3048;
const LB_PER_KG: f64 = 1.0 / 0.45359237;
const KPA_PER_PSI: f64 = 6.894757293168;

/// Factor from the ft-lb unit of a curve to its metric unit.
fn unit_factor(c: &Curve) -> f64 {
    let t = LB_PER_KG.cbrt();
    match c.name {
        n if n == INCIDENT_OVERPRESSURE.name => KPA_PER_PSI,
        n if n == SCALED_INCIDENT_IMPULSE.name => KPA_PER_PSI * t,
        _ => t,
    }
}

/// (u0, u1, c0) of every ft-lb piece of a curve.
type FtLbPieces = dyn Fn(&Curve) -> Vec<(f64, f64, f64)>;

/// Term-by-term unit check of the metric pieces against the ft-lb pieces: the largest relative
/// difference between the metric curves and the converted ft-lb curves, the spread over all pieces
/// of the log10 length factor implied by (u0_metric − u0_ftlb)/u1, and the largest relative
/// difference of the slopes u1 (a change of units only shifts u0, so the slopes must be equal).
fn unit_check(curves: &[&Curve], imp: &FtLbPieces) -> (f64, f64, f64) {
    let k = FT_PER_M / LB_PER_KG.cbrt();
    let (mut worst, mut slope) = (0.0f64, 0.0f64);
    let mut implied = Vec::new();
    for c in curves {
        for (s, &(u0, u1, c0)) in c.segments.iter().zip(imp(c).iter()) {
            let mut ci = s.c;
            ci[0] = c0;
            let si = Segment { u0, u1, c: ci, ..*s };
            for z in logspace(s.z_min, s.z_max, 200) {
                let metric = s.value(z);
                let converted = si.value(z * k) * unit_factor(c);
                worst = worst.max((metric - converted).abs() / metric);
            }
            implied.push((s.u0 - u0) / s.u1);
            slope = slope.max((s.u1 - u1).abs() / s.u1);
        }
    }
    let lo = implied.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = implied.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    (worst, hi - lo, slope)
}

#[test]
fn metric_set_matches_the_ft_lb_set() {
    let (worst, spread, slope) = unit_check(&KingeryBulmash::curves(), &imperial);
    eprintln!("metric vs converted ft-lb: max rel diff {worst:.3e}, spread of implied log10 factor {spread:.3e}, slopes {slope:.1e}");
    // Measured 3.9e-6 (the report's factors: log10 of 1 m/kg^(1/3) in ft/lb^(1/3) 0.40153998907
    // instead of 0.40154028419, log10(lb/kg)/3 0.1144442 instead of 0.1144448), spread 1.7e-12.
    assert!(worst < 6e-6, "metric and ft-lb curves differ by {worst:e}");
    assert!(spread < 1e-10, "implied unit factors differ by {spread:e}");
    assert_eq!(slope, 0.0, "slopes differ between the unit systems");
}

// ---------------------------------------------------------------------------------------------
// (2) Continuity at the piece boundaries
// ---------------------------------------------------------------------------------------------

/// Relative jumps (upper piece / lower piece − 1) at the inner boundaries of a curve.
fn jumps(c: &Curve) -> Vec<(f64, f64)> {
    c.segments.windows(2).map(|w| (w[0].z_max, w[1].value(w[0].z_max) / w[0].value(w[0].z_max) - 1.0)).collect()
}

fn max_jump(curves: &[&Curve]) -> f64 {
    curves.iter().flat_map(|c| jumps(c)).map(|(_, j)| j.abs()).fold(0.0, f64::max)
}

#[test]
fn curves_are_continuous_at_piece_boundaries() {
    for c in KingeryBulmash::curves() {
        for (z, j) in jumps(c) {
            eprintln!("{} at Z = {z}: jump {:+.3} %", c.name, 100.0 * j);
        }
        for w in c.segments.windows(2) {
            assert_eq!(w[0].z_max, w[1].z_min, "{}: pieces must be contiguous", c.name);
        }
    }
    // Measured: i_s −0.404 % at 0.792, t_o +0.918 % at 0.888 and +0.086 % at 2.28.
    let worst = max_jump(&KingeryBulmash::curves());
    assert!(worst < 0.012, "largest jump {:.3} %", 100.0 * worst);
}

// ---------------------------------------------------------------------------------------------
// (3) Monotonicity
// ---------------------------------------------------------------------------------------------

/// The sub-ranges [z_k, z_{k+1}] of a fine log grid on which the curve increases.
fn increasing_stretches(c: &Curve, n: usize) -> Vec<(f64, f64)> {
    let z = logspace(c.z_min(), c.z_max(), n);
    z.windows(2).filter(|w| ev(c, w[1]) > ev(c, w[0])).map(|w| (w[0], w[1])).collect()
}

#[test]
fn overpressure_falls_arrival_time_rises_impulse_falls_outside_its_hump() {
    let n = 20_000;
    assert!(increasing_stretches(&INCIDENT_OVERPRESSURE, n).is_empty(), "P_so must decrease");
    let z = logspace(SCALED_ARRIVAL_TIME.z_min(), SCALED_ARRIVAL_TIME.z_max(), n);
    assert!(z.windows(2).all(|w| ev(&SCALED_ARRIVAL_TIME, w[1]) > ev(&SCALED_ARRIVAL_TIME, w[0])), "t_a must increase");
    // i_s rises only between its local minimum (Z = 0.4135, 136.6 kPa ms/kg^(1/3)) and the piece
    // boundary 0.792 (196.6): a feature of the 1984 fit, also in OpenRadioss' tabulated Fig. 2-7.
    let up = increasing_stretches(&SCALED_INCIDENT_IMPULSE, n);
    let (lo, hi) = (up.first().unwrap().0, up.last().unwrap().1);
    eprintln!("i_s increases on [{lo:.4}, {hi:.4}] only");
    assert!(lo > 0.40 && hi < 0.80, "i_s increases on [{lo}, {hi}]");
    assert!(up.windows(2).all(|w| (w[1].0 - w[0].1).abs() < 1e-15), "i_s increasing stretch is not one interval");
    let (imin, imax) = (ev(&SCALED_INCIDENT_IMPULSE, lo), ev(&SCALED_INCIDENT_IMPULSE, hi));
    assert!(imax / imin > 1.4 && imax / imin < 1.5, "hump {imin} -> {imax}");
    // t_o: positive, grows monotonically beyond its last local minimum (Z = 1.540).
    let up = increasing_stretches(&SCALED_POSITIVE_DURATION, n);
    let zs = logspace(1.6, 40.0, 4000);
    assert!(zs.windows(2).all(|w| ev(&SCALED_POSITIVE_DURATION, w[1]) > ev(&SCALED_POSITIVE_DURATION, w[0])));
    assert!(!up.is_empty());
}

// ---------------------------------------------------------------------------------------------
// (4) Arrival time against the Rankine-Hugoniot shock speed: d t_a / dR = 1 / U(P_so)
// ---------------------------------------------------------------------------------------------

/// Checks t_a(Z) against the integral of 1/U(P_so(Z)). Returns (min, max) of the local ratio
/// (d t_a/dZ) · U and the largest relative deviation of t_a(Z) − t_a(z0) from ∫_{z0}^{Z} dZ/U for
/// Z ≥ 2 z0, plus the deviation over the whole range.
fn arrival_check(p_kpa: &dyn Fn(f64) -> f64, ta: &dyn Fn(f64) -> f64, z0: f64, z1: f64) -> (f64, f64, f64, f64) {
    let inv_u = |z: f64| 1e3 / rankine_hugoniot_shock_speed(1e3 * p_kpa(z)); // ms per m
    let n = 8000; // Simpson panels in ln Z
    let (l0, l1) = (z0.ln(), z1.ln());
    let h = (l1 - l0) / n as f64;
    let g = |l: f64| {
        let z = l.exp().clamp(z0, z1);
        z * inv_u(z)
    };
    let (mut lo, mut hi, mut worst) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    let mut integral = 0.0;
    for k in 0..n {
        let a = l0 + k as f64 * h;
        integral += h / 6.0 * (g(a) + 4.0 * g(a + 0.5 * h) + g(a + h));
        let z = (a + h).exp().min(z1);
        let dt = ta(z) - ta(z0);
        if z >= 2.0 * z0 {
            worst = worst.max(((dt - integral) / integral).abs());
        }
        let e = 1e-5;
        if z < z1 * (1.0 - 2e-5) {
            let local = (ta(z * (1.0 + e)) - ta(z * (1.0 - e))) / (2.0 * e * z) / inv_u(z);
            lo = lo.min(local);
            hi = hi.max(local);
        }
    }
    let whole = ((ta(z1) - ta(z0)) - integral) / integral;
    (lo, hi, worst, whole)
}

/// Hemispherical surface-burst P_so [kPa] (UFC Fig. 2-15, same U as the free-air curve), used
/// only to show that the arrival-time check tells the two apart.
fn hemispherical_pso(z: f64) -> f64 {
    let c = [
        2.78076916577,
        -1.6958988741,
        -0.154159376846,
        0.514060730593,
        0.0988534365274,
        -0.293912623038,
        -0.0268112345019,
        0.109097496421,
        0.00162846756311,
        -0.0214631030242,
        0.0001456723382,
        0.00167847752266,
    ];
    let u = -0.214362789151 + 1.35034249993 * z.log10();
    10f64.powf(c.iter().rev().fold(0.0, |a, &k| a * u + k))
}

#[test]
fn arrival_time_is_the_integral_of_the_inverse_shock_speed() {
    let p = |z: f64| ev(&INCIDENT_OVERPRESSURE, z);
    let ta = |z: f64| ev(&SCALED_ARRIVAL_TIME, z);
    let (z0, z1) = (SCALED_ARRIVAL_TIME.z_min(), SCALED_ARRIVAL_TIME.z_max());
    let (lo, hi, worst, whole) = arrival_check(&p, &ta, z0, z1);
    eprintln!("free air: (dt_a/dZ) U in [{lo:.4}, {hi:.4}], cumulative deviation <= {worst:.4}, whole range {whole:+.5}");
    // Measured: local ratio 0.9313 .. 1.0664, cumulative deviation 0.0480, whole range +0.00149.
    assert!(lo > 0.92 && hi < 1.08, "local ratio {lo} .. {hi}");
    assert!(worst < 0.06, "cumulative deviation {worst}");
    assert!(whole.abs() < 0.004, "whole-range deviation {whole}");
    // Pairing the free-air t_a with the hemispherical P_so (a common mix-up) fails the check.
    let (lo_h, hi_h, worst_h, whole_h) = arrival_check(&hemispherical_pso, &ta, z0, z1);
    eprintln!("hemispherical P_so: ratio [{lo_h:.4}, {hi_h:.4}], cumulative {worst_h:.4}, whole {whole_h:+.4}");
    // Measured: local ratio up to 1.203, cumulative deviation 0.186.
    assert!(worst_h > 0.12 && hi_h > 1.15, "mixed curves not detected");
}

// ---------------------------------------------------------------------------------------------
// (5) Reference values
// ---------------------------------------------------------------------------------------------

/// A curve, the factor from the table's unit to the curve's, and (table index, value) pairs.
type TablePoints = (&'static Curve, f64, &'static [(u32, f64)]);

/// Points of OpenRadioss' tabulated UFC Fig. 2-7 (`common_source/modules/loads/pblast_mod.F90`,
/// `pblast_init_tables`, units g, cm, µs, Mbar): (table index i, value). The table abscissa is
/// Z_i = 0.5 · 800^(i/255) cm/g^(1/3) = 0.05 · 800^(i/255) m/kg^(1/3).
fn openradioss() -> Vec<TablePoints> {
    vec![
        // P_so [Mbar] -> kPa: x 1e8.
        (
            &INCIDENT_OVERPRESSURE,
            1e8,
            &[(50, 0.16696132626e-3), (100, 0.20878843607e-4), (150, 0.11446364049e-5), (200, 0.11952339208e-6), (255, 0.17222643810e-7)],
        ),
        // t_a/W^(1/3) [µs/g^(1/3)] -> ms/kg^(1/3): x 1e-2.
        (
            &SCALED_ARRIVAL_TIME,
            1e-2,
            &[(50, 0.34710103714e1), (100, 0.26795668781e2), (150, 0.30106192408e3), (200, 0.21228023646e4), (255, 0.10949912549e5)],
        ),
        (
            &SCALED_POSITIVE_DURATION,
            1e-2,
            &[
                (60, 0.18196306879e2),
                (100, 0.78210090804e2),
                (110, 0.16622218744e3),
                (130, 0.16759899122e3),
                (200, 0.41288974290e3),
                (255, 0.61640408737e3),
            ],
        ),
        // i_s/W^(1/3) [Mbar µs/g^(1/3)] -> kPa ms/kg^(1/3): x 1e6.
        (
            &SCALED_INCIDENT_IMPULSE,
            1e6,
            &[
                (27, 0.75245707228e-3),
                (80, 0.13665189262e-3),
                (100, 0.17190725494e-3),
                (105, 0.19427088842e-3),
                (106, 0.19540138575e-3),
                (110, 0.18802517403e-3),
                (200, 0.22282376362e-4),
                (255, 0.53075442983e-5),
            ],
        ),
    ]
}

/// Kinney & Graham (1985), Explosive Shocks in Air, free-air TNT: P_so [kPa].
fn kinney_graham(z: f64) -> f64 {
    let s = |a: f64| 1.0 + (z / a).powi(2);
    AMBIENT_PRESSURE * 1e-3 * 808.0 * s(4.5) / (s(0.048) * s(0.32) * s(1.35)).sqrt()
}

#[test]
fn curves_agree_with_reference_values() {
    let mut worst_inner = 0.0f64;
    let mut worst_all = 0.0f64;
    for (c, factor, pts) in openradioss() {
        for &(i, v) in pts {
            let z = 0.05 * 800f64.powf(i as f64 / 255.0);
            let reference = v * factor;
            let kb = ev(c, z.min(c.z_max()));
            let rel = (kb - reference).abs() / reference;
            let near_boundary = c.segments.windows(2).any(|w| (z / w[0].z_max - 1.0).abs() < 0.02);
            eprintln!("{} Z = {z:.5}: KB {kb:.6e}, OpenRadioss {reference:.6e}, rel {rel:.2e}", c.name);
            worst_all = worst_all.max(rel);
            if !near_boundary && i < 255 {
                worst_inner = worst_inner.max(rel);
            }
        }
    }
    // Measured: 2.9e-5 inside the pieces, 1.65e-3 next to the boundaries and at Z = 40.
    assert!(worst_inner < 5e-5, "OpenRadioss table differs by {worst_inner:e}");
    assert!(worst_all < 3e-3, "OpenRadioss table differs by {worst_all:e}");
    // Kinney-Graham: P_so/P_KG in [0.811, 1.112] over the range (measured).
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for z in logspace(INCIDENT_OVERPRESSURE.z_min(), INCIDENT_OVERPRESSURE.z_max(), 4000) {
        let r = ev(&INCIDENT_OVERPRESSURE, z) / kinney_graham(z);
        lo = lo.min(r);
        hi = hi.max(r);
    }
    eprintln!("P_so / Kinney-Graham in [{lo:.3}, {hi:.3}]");
    assert!(lo > 0.78 && hi < 1.15, "P_so/P_KG in [{lo}, {hi}]");
    // Order of magnitude anchors: ~1 MPa at Z = 1, ~10 kPa at Z = 10.
    let p1 = ev(&INCIDENT_OVERPRESSURE, 1.0);
    let p10 = ev(&INCIDENT_OVERPRESSURE, 10.0);
    eprintln!("P_so(1) = {p1:.1} kPa, P_so(10) = {p10:.2} kPa");
    assert!((800.0..1100.0).contains(&p1) && (9.5..12.0).contains(&p10));
}

// ---------------------------------------------------------------------------------------------
// (6) Impulse against a Friedlander pulse of the same peak and duration
// ---------------------------------------------------------------------------------------------

// i/(P t_o) of a Friedlander pulse with decay b, and its inverse: the probes' functions.
use sphblast::probes::{friedlander_decay, friedlander_impulse_ratio as friedlander_ratio};

#[test]
fn impulse_fits_a_friedlander_pulse() {
    let (mut rmin, mut rmax_in, mut rmax_end) = (f64::INFINITY, 0.0f64, 0.0f64);
    let (mut bmin, mut bmax) = (f64::INFINITY, 0.0f64);
    for z in logspace(KingeryBulmash::Z_MIN, KingeryBulmash::Z_MAX, 8000) {
        let s = KingeryBulmash::scaled(z).unwrap();
        let r = s.impulse_kpa_ms / (s.peak_overpressure_kpa * s.positive_duration_ms);
        rmin = rmin.min(r);
        if z <= 33.4 {
            rmax_in = rmax_in.max(r);
            let b = friedlander_decay(r).expect("0 < r < 1/2");
            bmin = bmin.min(b);
            bmax = bmax.max(b);
        } else {
            rmax_end = rmax_end.max(r);
        }
    }
    eprintln!("i/(P t_o): min {rmin:.4}, max {rmax_in:.5} on Z <= 33.4, max {rmax_end:.5} on (33.4, 40]; b in [{bmin:.3}, {bmax:.2}]");
    // Measured: min 0.0777 (Z = 0.189), max 0.49999 up to Z = 33.4, 0.50270 at Z = 36.9.
    assert!(rmin > 0.0);
    assert!(rmax_in <= 0.5, "ratio {rmax_in} > 1/2 below Z = 33.4");
    assert!(rmax_end < 0.504, "ratio {rmax_end} near Z = 40");
    assert!((friedlander_ratio(1.0) - (1.0 - (1.0 - (-1.0f64).exp()))).abs() < 1e-15);
}

// ---------------------------------------------------------------------------------------------
// (7) Every misprint found in published copies is caught by one of the checks
// ---------------------------------------------------------------------------------------------

/// A copy of `c` with piece `k` modified by `f`.
fn variant(c: &Curve, k: usize, f: impl Fn(&mut Segment)) -> Curve {
    let mut v = c.clone();
    f(&mut v.segments.to_mut()[k]);
    v
}

#[test]
fn misprints_are_caught() {
    let good = max_jump(&KingeryBulmash::curves());
    // Metric copies: jumps at the piece boundaries.
    let printed: [(&str, Curve); 4] = [
        ("t_o piece 2, c0 = -0.23031841078", variant(&SCALED_POSITIVE_DURATION, 1, |s| s.c[0] = -0.23031841078)),
        ("t_o piece 2, c5 = +0.00106321963576", variant(&SCALED_POSITIVE_DURATION, 1, |s| s.c[5] = 0.00106321963576)),
        ("t_o piece 3, c5 = +0.00246738509321", variant(&SCALED_POSITIVE_DURATION, 2, |s| s.c[5] = 0.00246738509321)),
        ("i_s piece 1, c0 = 1.43534136453", variant(&SCALED_INCIDENT_IMPULSE, 0, |s| s.c[0] = 1.43534136453)),
    ];
    for (what, c) in &printed {
        let j = max_jump(&[c]);
        eprintln!("{what}: largest jump {:.1} %", 100.0 * j);
        assert!(j > 5.0 * good, "{what}: jump {j} not detected (good set: {good})");
    }
    // ft-lb copies: u0 = -4.39590134126 or u1 = 3.1524725264 in t_o piece 3 (effect < 1e-6 on
    // t_o): only the unit-conversion check sees them.
    let (_, spread_good, _) = unit_check(&KingeryBulmash::curves(), &imperial);
    let misprinted = |u0: Option<f64>, u1: Option<f64>| {
        move |c: &Curve| {
            let mut v = imperial(c);
            if c.name == SCALED_POSITIVE_DURATION.name {
                v[2].0 = u0.unwrap_or(v[2].0);
                v[2].1 = u1.unwrap_or(v[2].1);
            }
            v
        }
    };
    let (dy_u0, spread_u0, _) = unit_check(&KingeryBulmash::curves(), &misprinted(Some(-4.39590134126), None));
    let (dy_u1, _, slope_u1) = unit_check(&KingeryBulmash::curves(), &misprinted(None, Some(3.1524725264)));
    eprintln!(
        "implied-factor spread: good {spread_good:.2e}, u0 misprint {spread_u0:.2e}; slope misprint {slope_u1:.1e}; \
         curve differences {dy_u0:.1e}, {dy_u1:.1e}"
    );
    assert!(spread_u0 > 1e4 * spread_good, "u0 misprint not detected");
    assert!(slope_u1 > 1e-9, "slope misprint not detected");
}

/// Sachs scaling: at sea level the curves unchanged, bit for bit; in air at p0/8 with the
/// same sound speed the free-air parameters at R are the sea-level ones at R/2 with the
/// pressures /8, the times x2 and the impulses /4 (s = 1/2), and the reflected ones likewise.
#[test]
fn sachs_scaling_to_another_air() {
    use sphblast::reference::kingery_bulmash::Ambient;
    let sea = Ambient::sea_level();
    assert!((sea.sound_speed - 340.29).abs() < 0.01, "{}", sea.sound_speed);
    for (w, r) in [(1.0, 2.0), (8.0, 10.0), (100.0, 30.0)] {
        assert_eq!(KingeryBulmash::free_air_in(w, r, sea).unwrap(), KingeryBulmash::free_air(w, r).unwrap());
        assert_eq!(KingeryBulmash::reflected_in(w, r, sea).unwrap(), KingeryBulmash::reflected(w, r).unwrap());
        let thin = Ambient { pressure: sea.pressure / 8.0, sound_speed: sea.sound_speed * (1.0 + 1e-15) };
        let a = KingeryBulmash::free_air_in(w, r, thin).unwrap();
        let b = KingeryBulmash::free_air(w, r / 2.0).unwrap();
        let close = |x: f64, y: f64| (x / y - 1.0).abs() < 1e-12;
        assert!(close(a.peak_overpressure, b.peak_overpressure / 8.0), "{a:?} {b:?}");
        assert!(close(a.arrival_time, 2.0 * b.arrival_time) && close(a.positive_duration, 2.0 * b.positive_duration));
        assert!(close(a.impulse, b.impulse / 4.0));
        let (pr, ir) = KingeryBulmash::reflected_in(w, r, thin).unwrap();
        let (pr0, ir0) = KingeryBulmash::reflected(w, r / 2.0).unwrap();
        assert!(close(pr, pr0 / 8.0) && close(ir, ir0 / 4.0));
    }
}
