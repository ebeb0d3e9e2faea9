//! The exact Sedov-Taylor solution (`sphblast::reference::sedov`) against published values
//! and against the physics it must satisfy.
//!
//! * α, ξ0 against Hancock's independent table (blast-ips `AlphaTable.pm`, obtained by
//!   integrating von Neumann's analytic solution, stated error ≤ 1.1e-7), Kamm & Timmes 2007
//!   (LA-UR-07-2849) Table 4, the LANL standard problems, ξ0 = 1.15167 (spherical, γ = 5/3),
//!   Taylor's 1.033 (spherical, γ = 1.4), the closed form of the singular case (γ = 7), and
//!   the `charge` scene's planar constant 1.2290;
//! * the similarity functions V, f, g, h against Kamm 2000 (LA-UR-00-6055) Tables 1-3
//!   (γ = 1.4, 4 decimals);
//! * the post-shock state against the Rankine-Hugoniot conservation laws;
//! * the energy and mass integrals of the sampled profile (tanh-sinh quadrature in r);
//! * the Euler equations (mass, momentum, entropy) by finite differences in (r, t);
//! * self-similarity, behaviour at the centre and at the vacuum edge, speed.
//!
//! Tolerances are the measured values (in the comments) with headroom.

use sphblast::reference::sedov::{Geometry, SedovFamily, SedovSolution};
use sphblast::state::Primitive;
use std::f64::consts::PI;

const PLANAR: Geometry = Geometry::Planar;
const CYL: Geometry = Geometry::Cylindrical;
const SPH: Geometry = Geometry::Spherical;

fn sedov(geo: Geometry, gamma: f64) -> SedovSolution {
    SedovSolution::new(geo, gamma, 1.0, 1.0).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn finite(p: &Primitive) -> bool {
    p.rho.is_finite() && p.u.is_finite() && p.p.is_finite() && p.eps.is_finite()
}

/// Hancock, blast-ips `lib/Blast/IPS/AlphaTable.pm`: γ, then (α, Hancock's error estimate)
/// for planar, cylindrical, spherical. His γ = 2 row is left out: it departs from his own
/// neighbours 1.99 and 2.02 (which we match to 1e-9) by 5.8e-8 / 1.7e-8 / 4.3e-9 relative
/// (planar / cylindrical / spherical), while our α is smooth through γ = 2 (the unit test
/// `gamma_two_is_continuous`); his spherical γ = 7 value 0.02793122 differs from the closed
/// form 4π/450 = 0.02792527 by 2.1e-4 and is left out too.
const HANCOCK: [(f64, [(f64, f64); 3]); 10] = [
    (1.1, [(2.25347305, 1.11e-7), (4.00063127, 1.75e-7), (3.41954113, 1.43e-7)]),
    (1.2, [(1.11957392, 2.01e-8), (2.00518581, 2.47e-8), (1.71980350, 1.82e-8)]),
    (1.3, [(0.73420803, 6.13e-9), (1.32797110, 5.55e-9), (1.143600075, 3.52e-9)]),
    (1.4, [(0.538742794, 2.45e-9), (0.984074018, 1.6e-9), (0.851071855, 8.56e-10)]),
    (1.67, [(0.2996919740, 4.33e-10), (0.561119777, 8.35e-10), (0.490890966, 7.83e-10)]),
    (1.99, [(0.1855289657, 2.9e-10), (0.356219620, 8.2e-10), (0.315663456, 5.12e-10)]),
    (2.02, [(0.1785843497, 2.63e-10), (0.343623955, 7.01e-10), (0.3048536275, 4.15e-10)]),
    (3.0, [(0.0709617182, 2.2e-10), (0.144403229, 5.57e-10), (0.13252408365, 2.01e-11)]),
    (5.0, [(0.0241337010, 2.46e-10), (0.05249806329, 1.46e-11), (0.05089411159, 4.45e-14)]),
    (6.9, [(0.0125149199, 2.63e-10), (0.02824861700, 1.8e-12), (0.02863838298, 8.76e-14)]),
];

#[test]
fn alpha_matches_hancock_table() {
    let mut worst: f64 = 0.0;
    for (g, row) in HANCOCK {
        for (geo, (want, err)) in Geometry::ALL.into_iter().zip(row) {
            let s = sedov(geo, g);
            let d = (s.alpha() - want).abs();
            eprintln!("{geo:>11} gamma {g:<5} alpha {:.11} Hancock {want:.11} rel {:.1e} xi0 {:.8}", s.alpha(), d / want, s.xi0());
            // Within twice Hancock's error estimate plus the rounding of his 10 digits.
            assert!(d <= 2.0 * err + 2e-10 * want, "{geo} gamma {g}: {} vs {want} (error estimate {err})", s.alpha());
            worst = worst.max(d / want);
        }
    }
    // measured 4.3e-8 (at γ = 1.1, where Hancock's own estimate is 4.9e-8)
    assert!(worst < 1e-7, "worst relative difference {worst:e}");
}

#[test]
fn kamm_timmes_table4_energy_integrals() {
    // Kamm & Timmes 2007, Table 4 (γ = 1.4): J1 (their I1), J2 (I2), α.
    let table = [(PLANAR, 0.197928, 0.175834, 0.538548), (CYL, 6.54053e-2, 4.95650e-2, 0.984041), (SPH, 2.96269e-2, 2.11647e-2, 0.851060)];
    for (geo, j1k, j2k, ak) in table {
        let s = sedov(geo, 1.4);
        let (j1, j2) = s.energy_integrals();
        eprintln!(
            "{geo}: J1 {j1:.9} (KT {j1k}, diff {:.1e}), J2 {j2:.9} (KT {j2k}, diff {:.1e}), alpha {:.9} (KT {ak}, rel {:.1e})",
            j1 - j1k,
            j2 - j2k,
            s.alpha(),
            rel(s.alpha(), ak)
        );
        // J1 agrees to all 6 published digits (measured |diff| <= 1.8e-7) ...
        assert!((j1 - j1k).abs() <= 1e-6 * j1k.max(0.1), "{geo} J1");
        // ... J2 and α of the table are slightly low (measured: J2 +7.8e-5 / +2.0e-6 / +3.8e-7,
        // α +3.6e-4 / +3.4e-5 / +1.4e-5 relative): we agree with Hancock there, see
        // alpha_matches_hancock_table and the LANL energies below.
        assert!((j2 - j2k).abs() < 1e-4 && rel(s.alpha(), ak) < 5e-4, "{geo} J2 / alpha");
        // α = A_j (J1/2 + J2/(γ−1)) (Kamm & Timmes Eqs. 66-69).
        let a = geo.area_factor() * (0.5 * j1 + j2 / 0.4);
        assert!(rel(s.alpha(), a) < 1e-15);
    }
}

#[test]
fn lanl_standard_problems() {
    // ExactPack's standard problems (ρ0 = 1, γ = 1.4): E = 0.0673185 (planar, R = 0.5 at
    // t = 1), 0.311357 (cylindrical, R = 0.75), 0.851072 (spherical, R = 1). The planar energy
    // is 0.538548/8 with Kamm & Timmes' α, 3.6e-4 below ours: R(1) = 0.49994.
    let cases = [(PLANAR, 0.0673185, 0.5, 1.3e-4), (CYL, 0.311357, 0.75, 1e-5), (SPH, 0.851072, 1.0, 1e-6)];
    for (geo, e, r_want, tol) in cases {
        let s = SedovSolution::new(geo, 1.4, 1.0, e).unwrap();
        let r = s.shock_radius(1.0);
        eprintln!("{geo}: E = {e}: R(1) = {r:.7} (standard {r_want}, rel {:.1e})", rel(r, r_want));
        // measured rel 1.2e-4 / 8.2e-6 / 3.4e-8
        assert!(rel(r, r_want) < tol, "{geo}");
    }
}

#[test]
fn literature_constants() {
    // Spherical γ = 5/3: ξ0 = 1.15167, the value quoted in the astrophysics literature;
    // measured 1.1516664.
    let x = sedov(SPH, 5.0 / 3.0).xi0();
    assert!((x - 1.15167).abs() < 5e-6, "{x}");
    // Spherical γ = 1.4: Taylor (1950) 1.033; measured 1.0327775.
    let x = sedov(SPH, 1.4).xi0();
    assert!((x - 1.033).abs() < 5e-4, "{x}");
    // Singular case (spherical γ = 7), Kamm & Timmes: α = (γ+1)/(γ−1) 2^j π/(j((γ−1)j + 2)²)
    // = 4π/450.
    let s = sedov(SPH, 7.0);
    assert_eq!(s.family(), SedovFamily::Singular);
    assert!(rel(s.alpha(), 4.0 * PI / 450.0) < 1e-15, "{}", s.alpha());
}

#[test]
fn charge_scene_constant_is_the_half_space_convention() {
    // The `charge` scene (python_tests/test_charge.py, scripts/run_charge.py) uses
    // R = 1.2290 (E t²/ρ0)^(1/3) with E per unit area deposited in x >= 0 next to the wall.
    let s = sedov(PLANAR, 1.4);
    eprintln!("planar gamma 1.4: xi0 = {:.9}, alpha = {:.10}", s.xi0(), s.alpha());
    // measured ξ0 = 1.228964984: 1.2290 is its 5-digit rounding (rel 2.9e-5).
    assert!(rel(s.xi0(), 1.2290) < 5e-5);
    // With E counted on the whole line the constant would be ξ0 / 2^(1/3) = 0.9754.
    let full = SedovSolution::planar_full_line(1.4, 1.0, 1.0).unwrap();
    assert!(rel(full.shock_radius(1.0), s.xi0() / 2f64.cbrt()) < 1e-15);
    assert!(rel(full.shock_radius(1.0), 1.2290) > 0.2);
    // Charge defaults: E = 1e8 J/m², ρ0 = 1.225 kg/m³: the shock reaches the farthest probe
    // (2.347 m) after 0.292 ms by the scene's law; the same from arrival_time.
    let c = SedovSolution::new(PLANAR, 1.4, 1.225, 1e8).unwrap();
    let t_scene = (2.347f64 / 1.2290).powf(1.5) * (1.225f64 / 1e8).sqrt();
    assert!(rel(c.arrival_time(2.347), t_scene) < 1e-4);
}

/// Kamm 2000 Tables 1-3 (γ = 1.4, Kamm's columns): (λ, V, f, g, h).
const KAMM_PLANAR: [[f64; 5]; 18] = [
    [0.9797, 0.5500, 0.9699, 0.8620, 0.9159],
    [0.9420, 0.5400, 0.9157, 0.6662, 0.7917],
    [0.9013, 0.5300, 0.8598, 0.5159, 0.6922],
    [0.8565, 0.5200, 0.8017, 0.3981, 0.6119],
    [0.8050, 0.5100, 0.7390, 0.3020, 0.5458],
    [0.7419, 0.5000, 0.6677, 0.2201, 0.4905],
    [0.7029, 0.4950, 0.6263, 0.1823, 0.4661],
    [0.6553, 0.4900, 0.5780, 0.1453, 0.4437],
    [0.5925, 0.4850, 0.5173, 0.1075, 0.4230],
    [0.5396, 0.4820, 0.4682, 0.0826, 0.4112],
    [0.4912, 0.4800, 0.4244, 0.0641, 0.4037],
    [0.4589, 0.4790, 0.3957, 0.0535, 0.4001],
    [0.4161, 0.4780, 0.3580, 0.0415, 0.3964],
    [0.3480, 0.4770, 0.2988, 0.0263, 0.3929],
    [0.2810, 0.4765, 0.2410, 0.0153, 0.3911],
    [0.2320, 0.4763, 0.1989, 0.0095, 0.3905],
    [0.1680, 0.4762, 0.1440, 0.0042, 0.3901],
    [0.1040, 0.4762, 0.0891, 0.0013, 0.3900],
];
const KAMM_CYLINDRICAL: [[f64; 5]; 23] = [
    [0.9998, 0.4166, 0.9996, 0.9972, 0.9984],
    [0.9802, 0.4100, 0.9645, 0.7651, 0.8658],
    [0.9644, 0.4050, 0.9374, 0.6281, 0.7829],
    [0.9476, 0.4000, 0.9097, 0.5161, 0.7122],
    [0.9295, 0.3950, 0.8812, 0.4233, 0.6513],
    [0.9096, 0.3900, 0.8514, 0.3450, 0.5982],
    [0.8725, 0.3820, 0.7999, 0.2427, 0.5266],
    [0.8442, 0.3770, 0.7638, 0.1892, 0.4884],
    [0.8094, 0.3720, 0.7226, 0.1415, 0.4545],
    [0.7629, 0.3670, 0.6720, 0.0974, 0.4241],
    [0.7242, 0.3640, 0.6327, 0.0718, 0.4074],
    [0.6894, 0.3620, 0.5990, 0.0545, 0.3969],
    [0.6390, 0.3600, 0.5521, 0.0362, 0.3867],
    [0.5745, 0.3585, 0.4943, 0.0208, 0.3794],
    [0.5180, 0.3578, 0.4448, 0.0123, 0.3760],
    [0.4748, 0.3575, 0.4074, 0.0079, 0.3746],
    [0.4222, 0.3573, 0.3620, 0.0044, 0.3737],
    [0.3654, 0.3572, 0.3133, 0.0021, 0.3732],
    [0.3000, 0.3572, 0.2572, 0.0008, 0.3730],
    [0.2500, 0.3571, 0.2143, 0.0003, 0.3729],
    [0.2000, 0.3571, 0.1714, 0.0001, 0.3729],
    [0.1500, 0.3571, 0.1286, 0.0000, 0.3729],
    [0.1000, 0.3571, 0.0857, 0.0000, 0.3729],
];
const KAMM_SPHERICAL: [[f64; 5]; 16] = [
    [0.9913, 0.3300, 0.9814, 0.8388, 0.9116],
    [0.9773, 0.3250, 0.9529, 0.6454, 0.7992],
    [0.9622, 0.3200, 0.9238, 0.4984, 0.7082],
    [0.9342, 0.3120, 0.8745, 0.3248, 0.5929],
    [0.9080, 0.3060, 0.8335, 0.2275, 0.5238],
    [0.8747, 0.3000, 0.7872, 0.1508, 0.4674],
    [0.8359, 0.2950, 0.7398, 0.0968, 0.4273],
    [0.7950, 0.2915, 0.6952, 0.0620, 0.4021],
    [0.7493, 0.2890, 0.6497, 0.0379, 0.3857],
    [0.6788, 0.2870, 0.5844, 0.0174, 0.3732],
    [0.5794, 0.2860, 0.4971, 0.0052, 0.3672],
    [0.4560, 0.2857, 0.3909, 0.0009, 0.3656],
    [0.3600, 0.2857, 0.3086, 0.0001, 0.3655],
    [0.2960, 0.2857, 0.2537, 0.0000, 0.3655],
    [0.2000, 0.2857, 0.1714, 0.0000, 0.3655],
    [0.1040, 0.2857, 0.0891, 0.0000, 0.3655],
];

#[test]
fn similarity_functions_match_kamm_tables() {
    let mut worst: f64 = 0.0;
    for (geo, table) in [(PLANAR, &KAMM_PLANAR[..]), (CYL, &KAMM_CYLINDRICAL[..]), (SPH, &KAMM_SPHERICAL[..])] {
        let s = sedov(geo, 1.4);
        for row in table {
            let p = s.similarity(row[0]).unwrap();
            for (got, want) in [(p.v, row[1]), (p.f, row[2]), (p.g, row[3]), (p.h, row[4])] {
                worst = worst.max((got - want).abs());
            }
        }
    }
    eprintln!("Kamm tables: max |diff| {worst:.1e}");
    // 4-decimal table at 4-decimal λ; measured max |diff| 5.0e-5 (the table's own rounding).
    assert!(worst <= 1e-4, "worst {worst:e}");
}

const CASES: [(Geometry, f64); 16] = [
    (PLANAR, 1.4),
    (CYL, 1.4),
    (SPH, 1.4),
    (PLANAR, 1.1),
    (SPH, 5.0 / 3.0),
    (PLANAR, 2.0),
    (CYL, 2.0),
    (SPH, 2.0),
    (CYL, 3.0),
    (SPH, 6.9),
    (SPH, 7.0),
    (SPH, 7.5),
    (SPH, 10.0),
    (PLANAR, 10.0),
    (CYL, 10.0),
    (CYL, 1.2),
];

#[test]
fn post_shock_state_is_rankine_hugoniot() {
    let mut worst: f64 = 0.0;
    for (geo, g) in CASES {
        let s = SedovSolution::new(geo, g, 1.3, 2.7).unwrap();
        for t in [1e-3, 0.5, 2.0] {
            let (r, us) = (s.shock_radius(t), s.shock_speed(t));
            let st = s.post_shock(t);
            assert_eq!(s.sample(r, t), st, "the state at r = R is the post-shock state");
            // Shock frame, upstream (ρ0, −U, p = 0), downstream (ρ2, u2 − U, p2):
            let (w0, w2, rho0) = (us, us - st.u, s.rho0());
            let mass = rel(rho0 * w0, st.rho * w2);
            let momentum = rel(rho0 * w0 * w0, st.rho * w2 * w2 + st.p);
            let energy = rel(0.5 * w0 * w0, st.eps + st.p / st.rho + 0.5 * w2 * w2);
            let eos = rel(st.p, (g - 1.0) * st.rho * st.eps);
            worst = worst.max(mass).max(momentum).max(energy).max(eos);
            // Just outside: the ambient state.
            assert_eq!(s.sample(r * (1.0 + 1e-15), t), s.ambient());
        }
    }
    eprintln!("Rankine-Hugoniot: worst relative residual {worst:.1e}");
    // measured 1.5e-15
    assert!(worst < 1e-14, "{worst:e}");
    // R = 1 at t = 1 (E = α, ρ0 = 1, γ = 1.4, spherical): Kamm & Timmes' Eqs. 13-18.
    let s0 = sedov(SPH, 1.4);
    let s = SedovSolution::new(SPH, 1.4, 1.0, s0.alpha()).unwrap();
    let st = s.post_shock(1.0);
    for (got, want) in [(s.shock_radius(1.0), 1.0), (st.rho, 6.0), (st.u, 1.0 / 3.0), (st.p, 2.0 / 15.0), (st.eps, 1.0 / 18.0)] {
        assert!(rel(got, want) < 1e-14, "{got} {want}");
    }
}

/// ∫_a^b f by tanh-sinh quadrature (step halving to `tol`), robust to endpoint power laws.
fn tanh_sinh(f: impl Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    let half = 0.5 * (b - a);
    let node = |t: f64| -> f64 {
        let u = 0.5 * PI * t.sinh();
        let w = 0.5 * PI * t.cosh() / (u.cosh() * u.cosh());
        // x − a and b − x without cancellation.
        let x = if u < 0.0 { a + (b - a) / (1.0 + (-2.0 * u).exp()) } else { b - (b - a) / (1.0 + (2.0 * u).exp()) };
        if x <= a || x >= b { 0.0 } else { half * w * f(x) }
    };
    let tmax = 4.0;
    let mut h = 0.5;
    let mut sum: f64 = (0..=16).map(|k| node(-tmax + k as f64 * h)).sum();
    let mut prev = sum * h;
    for _ in 0..12 {
        let n = (2.0 * tmax / h) as usize;
        sum += (0..n).map(|k| node(-tmax + (k as f64 + 0.5) * h)).sum::<f64>();
        h *= 0.5;
        let cur = sum * h;
        if (cur - prev).abs() <= tol * cur.abs() {
            return cur;
        }
        prev = cur;
    }
    prev
}

#[test]
fn sampled_profile_carries_the_energy_and_the_mass() {
    let (mut worst_e, mut worst_m): (f64, f64) = (0.0, 0.0);
    for (geo, g) in CASES {
        let (rho0, e, t) = (1.7, 3.1, 0.8);
        let s = SedovSolution::new(geo, g, rho0, e).unwrap();
        let big_r = s.shock_radius(t);
        let r_in = s.vacuum_radius(t).unwrap_or(0.0);
        let (a, jm1) = (geo.area_factor(), geo.dimension() as f64 - 1.0);
        let energy = tanh_sinh(
            |r| {
                let p = s.sample(r, t);
                (0.5 * p.rho * p.u * p.u + p.p / (g - 1.0)) * a * r.powf(jm1)
            },
            r_in,
            big_r,
            1e-13,
        );
        let mass = tanh_sinh(|r| s.sample(r, t).rho * a * r.powf(jm1), r_in, big_r, 1e-13);
        let mass_want = rho0 * a * big_r.powf(jm1 + 1.0) / (jm1 + 1.0);
        let (de, dm) = (rel(energy, e), rel(mass, mass_want));
        eprintln!("{geo:>11} gamma {g:<6.4} {:>8}: energy rel {de:.1e}, mass rel {dm:.1e}", s.family().name());
        worst_e = worst_e.max(de);
        worst_m = worst_m.max(dm);
    }
    // measured: energy 4.2e-15, mass 3.1e-15
    assert!(worst_e < 1e-13 && worst_m < 1e-13, "energy {worst_e:e}, mass {worst_m:e}");
    // The planar energy is the half-space energy: the whole line holds 2E.
    let s = SedovSolution::new(PLANAR, 1.4, 1.0, 1.0).unwrap();
    let big_r = s.shock_radius(1.0);
    let full = tanh_sinh(
        |x| {
            let p = s.sample(x, 1.0);
            0.5 * p.rho * p.u * p.u + p.p / 0.4
        },
        -big_r,
        big_r,
        1e-13,
    );
    eprintln!("planar whole line: energy {full:.15} (2E = 2), rel {:.1e}", rel(full, 2.0));
    // measured 2.6e-15
    assert!(rel(full, 2.0) < 1e-13, "{full}");
}

/// 4th-order central difference of f at x with step h.
fn d4(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (8.0 * (f(x + h) - f(x - h)) - (f(x + 2.0 * h) - f(x - 2.0 * h))) / (12.0 * h)
}

#[test]
fn profile_solves_the_euler_equations() {
    // ρ_t + u ρ_r + ρ (u_r + (j−1) u/r) = 0,  u_t + u u_r + p_r/ρ = 0,
    // (∂_t + u ∂_r)(ln p − γ ln ρ) = 0: residual / Σ|terms| at interior points.
    let mut worst: f64 = 0.0;
    for (geo, g) in CASES {
        let s = SedovSolution::new(geo, g, 1.0, 1.0).unwrap();
        let jm1 = geo.dimension() as f64 - 1.0;
        let t = 1.0;
        let big_r = s.shock_radius(t);
        let lam_in = s.vacuum_radius(t).map_or(0.0, |rv| rv / big_r);
        for k in 1..10 {
            let lam = lam_in + (0.97 - lam_in) * k as f64 / 10.0;
            let r = lam * big_r;
            let (hr, ht) = (1e-4 * big_r, 1e-4 * t);
            let at = |r: f64, t: f64| s.sample(r, t);
            let q = at(r, t);
            let rho_r = d4(|x| at(x, t).rho, r, hr);
            let rho_t = d4(|y| at(r, y).rho, t, ht);
            let u_r = d4(|x| at(x, t).u, r, hr);
            let u_t = d4(|y| at(r, y).u, t, ht);
            let p_r = d4(|x| at(x, t).p, r, hr);
            let ent = |x: f64, y: f64| {
                let w = at(x, y);
                w.p.ln() - g * w.rho.ln()
            };
            let s_r = d4(|x| ent(x, t), r, hr);
            let s_t = d4(|y| ent(r, y), t, ht);
            let res = |terms: &[f64]| terms.iter().sum::<f64>().abs() / terms.iter().map(|x| x.abs()).sum::<f64>();
            let mass = res(&[rho_t, q.u * rho_r, q.rho * u_r, q.rho * jm1 * q.u / r]);
            // Where ρ ≪ ρ2 (near the centre) p is flat to ~1e-8 and p_r/ρ from differences of
            // p is round-off (measured 3.6e-5 at spherical γ = 1.4, λ = 0.1, ρ = 2.5e-8 ρ2):
            // the momentum balance is checked where ρ > 1e-3 ρ2.
            let momentum = if q.rho > 1e-3 * s.post_shock(t).rho { res(&[u_t, q.u * u_r, p_r / q.rho]) } else { 0.0 };
            let entropy = res(&[s_t, q.u * s_r]);
            worst = worst.max(mass).max(momentum).max(entropy);
            assert!(mass < 1e-6 && momentum < 1e-6 && entropy < 1e-6, "{geo} gamma {g} lambda {lam}: {mass:e} {momentum:e} {entropy:e}");
        }
    }
    eprintln!("worst relative PDE residual {worst:.1e}");
    // measured 1.6e-10 (finite-difference truncation and round-off)
    assert!(worst < 2e-9, "{worst:e}");
}

#[test]
fn self_similarity_and_energy_scaling() {
    let mut worst: f64 = 0.0;
    for (geo, g) in CASES {
        let s = SedovSolution::new(geo, g, 1.0, 1.0).unwrap();
        let n = geo.dimension() as f64 + 2.0;
        let (t1, kappa) = (0.3, 7.0);
        let (r1, r2) = (s.shock_radius(t1), s.shock_radius(kappa * t1));
        assert!(rel(r2, r1 * kappa.powf(2.0 / n)) < 1e-14);
        // Energy μE: R scales by μ^(1/(j+2)).
        let mu = 5.0;
        let s5 = SedovSolution::new(geo, g, 1.0, mu).unwrap();
        assert!(rel(s5.shock_radius(t1), r1 * mu.powf(1.0 / n)) < 1e-14);
        for lam in [0.2, 0.5, 0.8, 0.99] {
            let (a, b) = (s.sample(lam * r1, t1), s.sample(lam * r2, kappa * t1));
            // ρ(λ) fixed, u ∝ R/t, p ∝ (R/t)², ε ∝ (R/t)².
            let su = (r2 / (kappa * t1)) / (r1 / t1);
            for (x, y) in [(a.rho, b.rho), (a.u * su, b.u), (a.p * su * su, b.p), (a.eps * su * su, b.eps)] {
                if x != 0.0 || y != 0.0 {
                    worst = worst.max(rel(y, x));
                }
            }
        }
    }
    eprintln!("self-similarity: worst relative difference {worst:.1e}");
    // measured 4.0e-15
    assert!(worst < 1e-13, "{worst:e}");
}

#[test]
fn centre_and_vacuum_edge_without_nan() {
    let t = 1.0;
    // Standard family: ρ → 0, p → p2 h(0) > 0, u → 0, ε → ∞ (exactly ∞ at r = 0).
    for (geo, g) in [(PLANAR, 1.4), (CYL, 1.4), (SPH, 1.4), (SPH, 2.0), (PLANAR, 10.0), (SPH, 6.999)] {
        let s = sedov(geo, g);
        let big_r = s.shock_radius(t);
        let p0 = s.sample(0.0, t);
        assert!(p0.rho == 0.0 && p0.u == 0.0 && p0.p > 0.0 && p0.eps == f64::INFINITY, "{geo} {g}: {p0:?}");
        let mut prev = p0;
        for e in (1..=300).rev() {
            let r = big_r * 10f64.powf(-(e as f64));
            let q = s.sample(r, t);
            assert!(!q.rho.is_nan() && !q.u.is_nan() && !q.p.is_nan() && !q.eps.is_nan(), "{geo} {g} r {r:e}: {q:?}");
            assert!(q.rho >= prev.rho && q.u >= prev.u, "{geo} {g} r {r:e}: rho, u rise outwards");
            if e < 20 {
                assert!(finite(&q));
            }
            prev = q;
        }
        // Pressure at the centre: the limit of the profile.
        let q = s.sample(1e-12 * big_r, t);
        assert!(rel(q.p, p0.p) < 1e-6, "{geo} {g}: {} vs {}", q.p, p0.p);
    }
    // Spherical γ = 1.4: h(0) = 0.3655 (Kamm Table 3) = p(0)/p2.
    let s = sedov(SPH, 1.4);
    assert!((s.sample(0.0, t).p / s.post_shock(t).p - 0.3655).abs() < 1e-4);
    // Singular family: everything → 0 at the centre, linearly in ρ and u.
    let s = sedov(SPH, 7.0);
    let c = s.sample(0.0, t);
    assert!(c.rho == 0.0 && c.u == 0.0 && c.p == 0.0 && c.eps == 0.0, "{c:?}");
    let q = s.sample(0.25 * s.shock_radius(t), t);
    let st = s.post_shock(t);
    assert!(rel(q.rho, 0.25 * st.rho) < 1e-15 && rel(q.u, 0.25 * st.u) < 1e-15 && rel(q.p, 0.25f64.powi(3) * st.p) < 1e-15);
    // Vacuum family: nothing inside r_v, ρ, p, ε → 0 at its edge, u = 2r/((j+2)t).
    let s = sedov(SPH, 8.0);
    let rv = s.vacuum_radius(t).unwrap();
    let big_r = s.shock_radius(t);
    eprintln!("spherical gamma 8: vacuum radius / R = {:.6}", rv / big_r);
    assert!(rv > 0.0 && rv < big_r);
    for r in [0.0, 0.5 * rv, rv * (1.0 - 1e-12)] {
        let q = s.sample(r, t);
        assert!(q.rho == 0.0 && q.p == 0.0 && q.eps == 0.0 && (q.u - 0.4 * r / t).abs() <= 1e-14 * r / t, "{r}: {q:?}");
    }
    let mut prev = s.sample(rv, t);
    for k in 1..=12 {
        let q = s.sample(rv * (1.0 + 10f64.powi(-k)), t);
        assert!(finite(&q) && q.rho > 0.0 && q.p > 0.0);
        assert!(k == 1 || (q.rho <= prev.rho && q.p <= prev.p && q.eps <= prev.eps), "towards the edge: {q:?}");
        prev = q;
    }
    // The gas speed at the edge is the edge's speed d r_v/dt = 2 r_v/((j+2) t).
    let edge = s.sample(rv * (1.0 + 1e-13), t);
    assert!(rel(edge.u, 0.4 * rv / t) < 1e-9, "{} vs {}", edge.u, 0.4 * rv / t);
}

#[test]
fn continuous_through_the_singular_case() {
    // α and the profile at fixed λ are continuous at spherical γ = 7 (standard below,
    // vacuum above, closed form at 7).
    let mid = sedov(SPH, 7.0);
    for dg in [1e-4, 1e-7, 1e-10] {
        for g in [7.0 - dg, 7.0 + dg] {
            let s = sedov(SPH, g);
            let e = rel(s.alpha(), mid.alpha());
            eprintln!("gamma 7 {:+e}: alpha rel difference {e:.1e}", g - 7.0);
            // measured: rel α difference ≈ 0.25 |γ − 7| (2.5e-5, 2.5e-8, 2.5e-11)
            assert!(e < dg, "gamma {g}: alpha {} vs {}", s.alpha(), mid.alpha());
            for lam in [0.3, 0.6, 0.9] {
                let (a, b) = (s.similarity(lam).unwrap(), mid.similarity(lam).unwrap());
                for (x, y) in [(a.f, b.f), (a.g, b.g), (a.h, b.h), (a.v, b.v)] {
                    assert!((x - y).abs() < 10.0 * dg, "gamma {g} lambda {lam}: {x} vs {y}");
                }
            }
        }
    }
}

#[test]
fn arrival_time_inverts_shock_radius_and_outside_states() {
    for (geo, g) in CASES {
        let s = SedovSolution::new(geo, g, 1.225, 1e6).unwrap().with_ambient_pressure(101325.0).unwrap();
        for r in [1e-6, 0.01, 0.7, 3.0, 250.0] {
            let t = s.arrival_time(r);
            assert!(rel(s.shock_radius(t), r) < 1e-14);
            assert_eq!(s.arrival_time(-r), t);
        }
        assert_eq!(s.arrival_time(0.0), 0.0);
        let amb = s.ambient();
        assert!(amb.rho == 1.225 && amb.u == 0.0 && amb.p == 101325.0 && rel(amb.eps, 101325.0 / ((g - 1.0) * 1.225)) < 1e-15);
        // Outside the shock, before the release: ambient; the mirror image for r < 0.
        assert_eq!(s.sample(2.0 * s.shock_radius(1e-3), 1e-3), amb);
        assert_eq!(s.sample(1.0, 0.0), amb);
        assert_eq!(s.sample(1.0, -1.0), amb);
        let r = 0.5 * s.shock_radius(1e-3);
        let (a, b) = (s.sample(r, 1e-3), s.sample(-r, 1e-3));
        assert!(a.rho == b.rho && a.p == b.p && a.eps == b.eps && a.u == -b.u);
        assert_eq!(s.shock_radius(0.0), 0.0);
        assert_eq!(s.post_shock(0.0), amb);
        let nan = s.sample(f64::NAN, 1.0);
        assert!(nan.rho.is_nan() && nan.p.is_nan());
    }
}

/// Ten thousand samples across the whole blast (r up to 1.1 R) are finite in every
/// geometry, also for γ = 8 (but ε at the centre); and the family builds for 100 values of γ in (1, 10). Their cost
/// is measured by `cargo bench --bench references` (no timing here).
#[test]
fn ten_thousand_samples_and_a_hundred_constructions() {
    for (geo, g) in [(SPH, 1.4), (PLANAR, 1.4), (SPH, 8.0), (CYL, 1.1)] {
        let s = sedov(geo, g);
        let big_r = s.shock_radius(1.0);
        let r: Vec<f64> = (0..10_000).map(|k| 1.1 * big_r * k as f64 / 9_999.0).collect();
        let prof = s.profile(&r, 1.0);
        assert_eq!(prof.len(), r.len());
        // At the centre ρ = 0 and ε = ∞ (the temperature of the similarity solution diverges).
        assert!(prof[0].rho.is_finite() && prof[0].u.is_finite() && prof[0].p.is_finite(), "{geo} gamma {g}: {:?}", prof[0]);
        for (p, x) in prof.iter().zip(&r).skip(1) {
            assert!(finite(p), "{geo} gamma {g}: sample at r = {x} is not finite: {p:?}");
        }
    }
    for k in 0..100 {
        let g = 1.05 + 0.09 * k as f64;
        let s = sedov(SPH, g);
        assert!(s.shock_radius(1.0).is_finite() && s.shock_radius(1.0) > 0.0, "gamma {g}");
    }
}

#[test]
fn gamma_close_to_one_stays_consistent() {
    // γ → 1 concentrates the gas in a thin shell (ρ2/ρ0 = (γ+1)/(γ−1)); α grows like
    // 1/((γ−1)√(γ+1)) (Hancock). Energy and mass of the sampled profile still match.
    for g in [1.01, 1.001] {
        for geo in Geometry::ALL {
            let s = sedov(geo, g);
            let t = 1.0;
            let big_r = s.shock_radius(t);
            let (a, jm1) = (geo.area_factor(), geo.dimension() as f64 - 1.0);
            // The shell is thin: split the quadrature at 0.9 R.
            let part = |f: &dyn Fn(f64) -> f64| tanh_sinh(f, 0.0, 0.9 * big_r, 1e-12) + tanh_sinh(f, 0.9 * big_r, big_r, 1e-12);
            let energy = part(&|r| {
                let p = s.sample(r, t);
                (0.5 * p.rho * p.u * p.u + p.p / (g - 1.0)) * a * r.powf(jm1)
            });
            let mass = part(&|r| s.sample(r, t).rho * a * r.powf(jm1));
            let mass_want = a * big_r.powf(jm1 + 1.0) / (jm1 + 1.0);
            eprintln!(
                "{geo} gamma {g}: alpha {:.6e}, energy rel {:.1e}, mass rel {:.1e}",
                s.alpha(),
                rel(energy, 1.0),
                rel(mass, mass_want)
            );
            // measured: energy ≤ 1.7e-14, mass ≤ 2.9e-13
            assert!(rel(energy, 1.0) < 1e-11 && rel(mass, mass_want) < 1e-11, "{geo} {g}");
        }
    }
}
