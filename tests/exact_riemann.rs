//! Exact Riemann solver (`riemann::exact`) and its self-similar sampler
//! (`reference::riemann`): star states against Toro's tables and 50-digit values,
//! vacuum cases, conservation of the sampled solution, Rankine-Hugoniot at shocks,
//! continuity at contacts and fan tails, different γ on the two sides.
//!
//! High-precision reference values were computed independently with mpmath (50 digits,
//! 400-step bisection on Toro's f(p), same formulas as docs/method.md §4.5), not with this crate.

// The reference values keep the digits they were computed with (more than an f64 holds).
#![allow(clippy::excessive_precision, clippy::inconsistent_digit_grouping)]
// Three parallel tables (computed, 50-digit, Toro's) are compared entry by entry.
#![allow(clippy::needless_range_loop)]

use sphblast::reference::riemann::{ExactRiemann, RiemannSolution, Wave};
use sphblast::riemann::exact::{self, GasSide, star_state};
use sphblast::state::Primitive;

const G: f64 = 1.4;

fn gs(rho: f64, u: f64, p: f64) -> GasSide {
    GasSide::new(rho, u, p, G)
}

/// Independent implementation of Toro's side function f_K(p) (textbook form, powf and
/// sqrt, no shared code with the crate).
fn toro_fk(s: &GasSide, p: f64) -> f64 {
    let g = s.gamma;
    if p > s.p {
        let a = 2.0 / ((g + 1.0) * s.rho);
        let b = (g - 1.0) / (g + 1.0) * s.p;
        (p - s.p) * (a / (p + b)).sqrt()
    } else {
        let c = (g * s.p / s.rho).sqrt();
        2.0 * c / (g - 1.0) * ((p / s.p).powf((g - 1.0) / (2.0 * g)) - 1.0)
    }
}

fn toro_f(l: &GasSide, r: &GasSide, p: f64) -> f64 {
    toro_fk(l, p) + toro_fk(r, p) + (r.u - l.u)
}

/// Velocity scale of a problem, for residuals of f (which has units of velocity).
fn vscale(l: &GasSide, r: &GasSide) -> f64 {
    l.u.abs() + r.u.abs() + l.sound_speed() + r.sound_speed()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

struct ToroCase {
    name: &'static str,
    l: GasSide,
    r: GasSide,
    /// 50-digit values (mpmath): p*, u*, ρ*L, ρ*R.
    hp: [f64; 4],
    /// Toro Table 4.2 values as printed: p*, u*, ρ*L, ρ*R.
    table: [f64; 4],
    /// Allowed |computed − table|, in units of the last printed digit, per entry.
    units: [f64; 4],
    /// The last printed digit's unit per entry.
    ulp: [f64; 4],
}

fn toro_cases() -> Vec<ToroCase> {
    vec![
        ToroCase {
            name: "Toro 1 (Sod)",
            l: gs(1.0, 0.0, 1.0),
            r: gs(0.125, 0.0, 0.1),
            hp: [0.303_130_178_050_646_82, 0.927_452_620_048_949_95, 0.426_319_428_178_495_19, 0.265_573_711_705_307_06],
            table: [0.30313, 0.92745, 0.42632, 0.26557],
            units: [0.5; 4],
            ulp: [1e-5; 4],
        },
        ToroCase {
            name: "Toro 2 (123)",
            l: gs(1.0, -2.0, 0.4),
            r: gs(1.0, 2.0, 0.4),
            hp: [0.001_893_873_420_054_763, 0.0, 0.021_852_118_206_812_831, 0.021_852_118_206_812_831],
            // Toro's table gives ρ*L = ρ*R = 0.02185.
            table: [0.00189, 0.0, 0.02185, 0.02185],
            units: [0.5; 4],
            ulp: [1e-5; 4],
        },
        ToroCase {
            name: "Toro 3 (left blast)",
            l: gs(1.0, 0.0, 1000.0),
            r: gs(1.0, 0.0, 0.01),
            hp: [460.893_787_491_383_54, 19.597_451_388_723_052, 0.575_062_298_476_555_49, 5.999_240_704_796_234],
            table: [460.894, 19.5975, 0.57506, 5.99924],
            units: [0.5; 4],
            ulp: [1e-3, 1e-4, 1e-5, 1e-5],
        },
        ToroCase {
            name: "Toro 4 (right blast)",
            l: gs(1.0, 0.0, 0.01),
            r: gs(1.0, 0.0, 100.0),
            hp: [46.095_044_248_867_966, -6.196_328_249_787_036, 5.992_416_863_515_225, 0.575_112_789_782_412_3],
            table: [46.0950, -6.19633, 5.99242, 0.57511],
            units: [0.5; 4],
            ulp: [1e-4, 1e-5, 1e-5, 1e-5],
        },
        ToroCase {
            name: "Toro 5 (shock collision)",
            l: gs(5.99924, 19.5975, 460.894),
            r: gs(5.99242, -6.19633, 46.0950),
            hp: [1691.646_955_399_126, 8.689_774_411_632_38, 14.282_349_951_978_402, 31.042_601_641_619_876],
            // Toro prints p* = 1691.64 and u* = 8.68975; the converged root (confirmed by the
            // independent 50-digit bisection) is 1691.6470 and 8.689774, i.e. Toro's entries
            // are 0.7 and 2.4 units of their last digit off (his 1e-6 Newton tolerance and
            // truncation); the densities agree to half a unit.
            table: [1691.64, 8.68975, 14.2823, 31.0426],
            units: [1.0, 3.0, 0.5, 0.5],
            ulp: [1e-2, 1e-5, 1e-4, 1e-4],
        },
    ]
}

#[test]
fn toro_star_states() {
    for case in toro_cases() {
        let s = star_state(&case.l, &case.r, 1e-12);
        assert!(!s.vacuum, "{}", case.name);
        let rho_l = exact::star_density(&case.l, s.p);
        let rho_r = exact::star_density(&case.r, s.p);
        let got = [s.p, s.u, rho_l, rho_r];
        // f(p*) = 0 with an independent f, relative to the velocity scale, and the implied
        // relative error of p* (|f|/(p f')), f' by central difference.
        let f = toro_f(&case.l, &case.r, s.p);
        let h = 1e-6 * s.p;
        let fd = (toro_f(&case.l, &case.r, s.p + h) - toro_f(&case.l, &case.r, s.p - h)) / (2.0 * h);
        let vs = vscale(&case.l, &case.r);
        println!(
            "{}: p*={:.17e} u*={:.17e} rho*=({:.17e}, {:.17e}) iters={} |f|/vscale={:.2e} |f/(p f')|={:.2e}",
            case.name,
            s.p,
            s.u,
            rho_l,
            rho_r,
            s.iterations,
            f.abs() / vs,
            (f / (s.p * fd)).abs()
        );
        assert!(f.abs() <= 1e-12 * vs, "{}: f(p*) = {f:e}", case.name);
        assert!((f / (s.p * fd)).abs() <= 1e-12, "{}: implied rel. error {:e}", case.name, f / (s.p * fd));
        // Against the 50-digit values: 1e-12 relative (u* of the symmetric 123 problem exactly 0).
        for k in 0..4 {
            if case.hp[k] == 0.0 {
                assert_eq!(got[k], 0.0, "{} entry {k}", case.name);
            } else {
                assert!(
                    rel(got[k], case.hp[k]) <= 1e-12,
                    "{} entry {k}: {} vs {} (rel {:e})",
                    case.name,
                    got[k],
                    case.hp[k],
                    rel(got[k], case.hp[k])
                );
            }
            // Against Toro's table to its printed precision.
            let d = (got[k] - case.table[k]).abs();
            assert!(d <= case.units[k] * case.ulp[k], "{} entry {k}: {} vs table {} (diff {:e})", case.name, got[k], case.table[k], d);
        }
        // The library's own residual agrees.
        assert!(exact::residual(&case.l, &case.r, s.p).abs() <= 1e-12 * vs);
        // The sampler's cached star densities are the same.
        let sol = RiemannSolution::new(case.l, case.r);
        assert_eq!(sol.rho_star_left, rho_l);
        assert_eq!(sol.rho_star_right, rho_r);
    }
}

#[test]
fn toro_tolerance_1e6_needs_few_iterations_and_pair_flux_matches() {
    use sphblast::riemann::{SideState, exact::flux};
    for case in toro_cases() {
        let s6 = star_state(&case.l, &case.r, 1e-6);
        let s12 = star_state(&case.l, &case.r, 1e-12);
        assert!(s6.iterations <= s12.iterations && s12.iterations <= 8, "{}: {} / {}", case.name, s6.iterations, s12.iterations);
        assert!(rel(s6.p, s12.p) < 1e-6, "{}", case.name);
        let sl = SideState::ideal(case.l.rho, case.l.u, case.l.p, case.l.gamma);
        let sr = SideState::ideal(case.r.rho, case.r.u, case.r.p, case.r.gamma);
        let fl = flux(&sl, &sr);
        assert!(rel(fl.p, s12.p) < 1e-10, "{}: {} vs {}", case.name, fl.p, s12.p);
        assert!((fl.u_v - s12.u).abs() < 1e-10 * vscale(&case.l, &case.r), "{}", case.name);
        assert_eq!(fl.pu, fl.p * fl.u_v);
    }
}

#[test]
fn sod_wave_speeds() {
    // Rounded reference values: shock 1.7522, fan head −1.1832, fan tail −0.0703 (relative to x0).
    let e = ExactRiemann::new(gs(1.0, 0.0, 1.0), gs(0.125, 0.0, 0.1), 0.5);
    let sol = e.solution();
    match (sol.left_wave, sol.right_wave) {
        (Wave::Rarefaction { head, tail }, Wave::Shock { speed }) => {
            assert!((head + 1.1832).abs() < 5e-5, "{head}");
            assert!((tail + 0.0703).abs() < 5e-5, "{tail}");
            assert!((speed - 1.7522).abs() < 5e-5, "{speed}");
        }
        w => panic!("unexpected wave pattern {w:?}"),
    }
    let (a, b) = e.extreme_wave_speeds();
    assert_eq!(a, -(1.4_f64).sqrt());
    assert!((b - 1.7522).abs() < 5e-5);
    // 50-digit values (mpmath) of these speeds: shock 1.75215573203017816, tail −0.0702728125611832693.
    assert!(rel(b, 1.752_155_732_030_178_2) < 1e-12);
    if let Wave::Rarefaction { tail, .. } = sol.left_wave {
        assert!(rel(tail, -0.070_272_812_561_183_27) < 1e-11, "{tail}");
    }
    // Toro 3 and Toro 5 shock speeds (rounded: ≈ 23.52; ≈ 0.80 and ≈ 12.25; 50-digit
    // values 23.5175369669032359, 0.789593919264435182, 12.2507781230843397).
    let t3 = ExactRiemann::new(gs(1.0, 0.0, 1000.0), gs(1.0, 0.0, 0.01), 0.5);
    assert!(rel(t3.extreme_wave_speeds().1, 23.517_536_966_903_236) < 1e-12);
    let t5 = ExactRiemann::new(gs(5.99924, 19.5975, 460.894), gs(5.99242, -6.19633, 46.0950), 0.5);
    let (a, b) = t5.extreme_wave_speeds();
    assert!(rel(a, 0.789_593_919_264_435_2) < 1e-11 && rel(b, 12.250_778_123_084_34) < 1e-12, "{a} {b}");
}

#[test]
fn vacuum_generated_123_with_u4() {
    let l = gs(1.0, -4.0, 0.4);
    let r = gs(1.0, 4.0, 0.4);
    let s = star_state(&l, &r, 1e-12);
    assert!(s.vacuum);
    assert_eq!(s.p, 0.0);
    assert_eq!(s.u, 0.0);
    let c = (1.4_f64 * 0.4).sqrt();
    let front = -4.0 + 2.0 * c / (G - 1.0);
    let e = ExactRiemann::new(l, r, 0.0);
    let sol = e.solution();
    assert_eq!(sol.wave_fronts(), vec![-4.0 - c, front, -front, 4.0 + c]);
    assert_eq!(e.extreme_wave_speeds(), (-4.0 - c, 4.0 + c));
    // Vacuum in the middle, with u = s there.
    let t = 0.1;
    let v = e.sample(0.0, t);
    assert_eq!((v.rho, v.p, v.eps, v.u), (0.0, 0.0, 0.0, 0.0));
    let v = e.sample(0.5 * front * t, t);
    assert_eq!((v.rho, v.p, v.eps), (0.0, 0.0, 0.0));
    assert!((v.u - 0.5 * front).abs() < 1e-15);
    // The fan goes continuously to zero density at the front, with u → front speed.
    let near = e.sample((front - 1e-9) * t, t);
    assert!(near.rho > 0.0 && near.rho < 1e-30, "{near:?}");
    assert!((near.u - front).abs() < 1e-8);
    // Undisturbed outside.
    let w = e.sample(-(4.0 + c + 1e-9) * t, t);
    assert_eq!((w.rho, w.u, w.p), (1.0, -4.0, 0.4));
    assert!(rel(w.eps, 1.0) < 1e-15);
    // The pair-loop flux: p* = 0, u* = 0, pu = 0.
    use sphblast::riemann::{SideState, exact::flux};
    let f = flux(&SideState::ideal(1.0, -4.0, 0.4, 1.4), &SideState::ideal(1.0, 4.0, 0.4, 1.4));
    assert_eq!((f.p, f.u_v, f.pu), (0.0, 0.0, 0.0));
}

#[test]
fn vacuum_threshold_is_continuous() {
    // Just below the vacuum threshold p* > 0 is tiny and f(p*) = 0; at it, p* = 0.
    let c = (1.4_f64 * 0.4).sqrt();
    let crit = 2.0 * c / (G - 1.0); // |u| at which a_L + a_R = Δu
    for &frac in &[0.9, 0.99, 0.999, 0.9999, 1.0, 1.0001] {
        let u = frac * crit;
        let l = gs(1.0, -u, 0.4);
        let r = gs(1.0, u, 0.4);
        let s = star_state(&l, &r, 1e-12);
        if frac < 1.0 {
            assert!(!s.vacuum && s.p > 0.0, "{frac}: {s:?}");
            // Two symmetric rarefactions: p* = p (1 − u/a)^(1/z), z = 1/7 for γ = 1.4.
            let expect = 0.4 * (1.0 - frac).powi(7);
            assert!(rel(s.p, expect) < 1e-9, "{frac}: {} vs {expect}", s.p);
            assert_eq!(s.u, 0.0);
        } else {
            assert!(s.vacuum && s.p == 0.0, "{frac}: {s:?}");
        }
    }
}

#[test]
fn one_side_vacuum() {
    let gas = gs(1.0, 0.0, 1.0);
    let vac = GasSide::new(0.0, 0.0, 0.0, 1.4);
    let a = 2.0 * 1.4_f64.sqrt() / (G - 1.0);
    // Right vacuum: single left fan from −c to +a.
    let s = star_state(&gas, &vac, 1e-12);
    assert!(s.vacuum && s.p == 0.0 && s.u == a, "{s:?}");
    let e = ExactRiemann::new(gas, vac, 0.0);
    assert_eq!(e.extreme_wave_speeds(), (-(1.4_f64).sqrt(), a));
    let t = 0.2;
    let x = 0.9 * a * t;
    let p = e.sample(x, t);
    assert!(p.rho > 0.0 && p.rho < 1e-4 && p.u > 0.9 * a - 1e-12 && p.u < a, "{p:?}");
    let v = e.sample(1.01 * a * t, t);
    assert_eq!((v.rho, v.p, v.eps), (0.0, 0.0, 0.0));
    assert!((v.u - 1.01 * a).abs() < 1e-14, "{v:?}");
    // Left vacuum: the mirror image, bitwise.
    let sm = star_state(&vac, &gas, 1e-12);
    assert!(sm.vacuum && sm.p == 0.0 && sm.u == -a);
    let em = ExactRiemann::new(vac, gas, 0.0);
    assert_eq!(em.extreme_wave_speeds(), (-a, (1.4_f64).sqrt()));
    let pm = em.sample(-x, t);
    assert_eq!((pm.rho, pm.p, pm.eps), (p.rho, p.p, p.eps));
    assert_eq!(pm.u, -p.u);
    // Both vacuum.
    let s2 = star_state(&vac, &vac, 1e-12);
    assert!(s2.vacuum && s2.p == 0.0 && s2.u == 0.0);
    // The pair loop with a vacuum neighbour: p* = 0, u* = escape front, finite dissipation.
    use sphblast::riemann::{SideState, exact::flux};
    let f = flux(&SideState::ideal(1.0, 0.0, 1.0, 1.4), &SideState::ideal(0.0, 0.0, 0.0, 1.4));
    assert_eq!((f.p, f.u_v, f.pu), (0.0, a, 0.0));
    assert_eq!(f.dissipation, 0.5 * 1.4_f64.sqrt());
}

// ---------------------------------------------------------------------------------------
// Conservation of the sampled solution.

/// Gauss-Legendre nodes and weights on [−1, 1] (Newton on P_n).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

fn conserved(w: &Primitive) -> [f64; 3] {
    [w.rho, w.rho * w.u, w.rho * (w.eps + 0.5 * w.u * w.u)]
}

fn eflux(w: &Primitive) -> [f64; 3] {
    let e = w.rho * (w.eps + 0.5 * w.u * w.u);
    [w.rho * w.u, w.rho * w.u * w.u + w.p, w.u * (e + w.p)]
}

/// Integrate [ρ, ρu, ρE] of the sampled solution over [xa, xb] at time t, piecewise between
/// the wave fronts (Gauss-Legendre, 16 points on each of 64 sub-intervals per piece).
fn integrate(e: &ExactRiemann, xa: f64, xb: f64, t: f64) -> [f64; 3] {
    let gl = gauss_legendre(16);
    let mut cuts = vec![xa];
    for s in e.solution().wave_fronts() {
        let x = e.x0 + s * t;
        if x > xa && x < xb {
            cuts.push(x);
        }
    }
    cuts.push(xb);
    let mut sum = [0.0; 3];
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let m = 64;
        let h = (b - a) / m as f64;
        for j in 0..m {
            let c = a + (j as f64 + 0.5) * h;
            for &(xi, wi) in &gl {
                let u = conserved(&e.sample(c + 0.5 * h * xi, t));
                for k in 0..3 {
                    sum[k] += 0.5 * h * wi * u[k];
                }
            }
        }
    }
    sum
}

/// ∫U(t) = ∫U(0) − t [F(W_R) − F(W_L)] on an interval the waves have not left.
/// Returns the largest relative defect.
fn conservation_defect(e: &ExactRiemann, t: f64) -> f64 {
    let (smin, smax) = e.extreme_wave_speeds();
    let half = 1.0 + 1.5 * smin.abs().max(smax.abs()) * t;
    let (xa, xb) = (e.x0 - half, e.x0 + half);
    let got = integrate(e, xa, xb, t);
    let wl = e.sample(xa, 0.0);
    let wr = e.sample(xb, 0.0);
    let (ul, ur) = (conserved(&wl), conserved(&wr));
    let (fl, fr) = (eflux(&wl), eflux(&wr));
    let mut worst: f64 = 0.0;
    for k in 0..3 {
        let init = ul[k] * (e.x0 - xa) + ur[k] * (xb - e.x0);
        let expect = init - t * (fr[k] - fl[k]);
        let scale = ul[k].abs() * (e.x0 - xa) + ur[k].abs() * (xb - e.x0) + t * (fr[k].abs() + fl[k].abs());
        worst = worst.max((got[k] - expect).abs() / scale);
    }
    worst
}

#[test]
fn sampled_solutions_conserve_mass_momentum_energy() {
    let cases: Vec<(&str, GasSide, GasSide, f64)> = vec![
        ("Sod", gs(1.0, 0.0, 1.0), gs(0.125, 0.0, 0.1), 0.25),
        ("123", gs(1.0, -2.0, 0.4), gs(1.0, 2.0, 0.4), 0.15),
        ("Toro 3", gs(1.0, 0.0, 1000.0), gs(1.0, 0.0, 0.01), 0.012),
        ("Toro 4", gs(1.0, 0.0, 0.01), gs(1.0, 0.0, 100.0), 0.035),
        ("Toro 5", gs(5.99924, 19.5975, 460.894), gs(5.99242, -6.19633, 46.0950), 0.035),
        ("vacuum generated", gs(1.0, -4.0, 0.4), gs(1.0, 4.0, 0.4), 0.1),
        ("right vacuum", gs(1.0, 0.3, 1.0), GasSide::new(0.0, 0.0, 0.0, 1.4), 0.2),
        ("left vacuum", GasSide::new(0.0, 0.0, 0.0, 1.4), gs(1.0, -0.3, 1.0), 0.2),
        ("Sod, gamma 1.4 | 1.67", gs(1.0, 0.0, 1.0), GasSide::new(0.125, 0.0, 0.1, 1.67), 0.25),
        ("gamma 1.67 | 1.2, moving", GasSide::new(2.0, 0.7, 3.0, 1.67), GasSide::new(0.5, -0.4, 0.2, 1.2), 0.3),
        ("gamma 3 | 1.1 rarefactions", GasSide::new(1.0, -0.5, 1.0, 3.0), GasSide::new(0.2, 0.8, 0.5, 1.1), 0.3),
    ];
    for (name, l, r, t) in cases {
        let e = ExactRiemann::new(l, r, 0.3);
        let d = conservation_defect(&e, t);
        println!("{name}: relative conservation defect {d:.2e}");
        assert!(d < 1e-12, "{name}: {d:e}");
    }
    // A deliberately wrong solution must fail the check (the test can fail): shift the
    // sampled time.
    let e = ExactRiemann::new(gs(1.0, 0.0, 1.0), gs(0.125, 0.0, 0.1), 0.0);
    let half = 1.0 + 1.5 * 1.76 * 0.25;
    let got = integrate(&e, -half, half, 0.25 * 1.001)[1];
    let expect = 0.25 * (1.0 - 0.1);
    assert!((got - expect).abs() > 1e-5);
}

// ---------------------------------------------------------------------------------------
// Jump conditions and continuity.

fn rankine_hugoniot_defect(a: &Primitive, b: &Primitive, s: f64) -> f64 {
    // F(b) − F(a) = s (U(b) − U(a)), relative to the size of the terms.
    let (ua, ub, fa, fb) = (conserved(a), conserved(b), eflux(a), eflux(b));
    let mut worst: f64 = 0.0;
    for k in 0..3 {
        let d = (fb[k] - fa[k]) - s * (ub[k] - ua[k]);
        let scale = fb[k].abs() + fa[k].abs() + (s * ub[k]).abs() + (s * ua[k]).abs();
        worst = worst.max(d.abs() / scale);
    }
    worst
}

#[test]
fn rankine_hugoniot_at_sampled_shocks() {
    let cases: Vec<(&str, GasSide, GasSide)> = vec![
        ("Sod", gs(1.0, 0.0, 1.0), gs(0.125, 0.0, 0.1)),
        ("Toro 3", gs(1.0, 0.0, 1000.0), gs(1.0, 0.0, 0.01)),
        ("Toro 4", gs(1.0, 0.0, 0.01), gs(1.0, 0.0, 100.0)),
        ("Toro 5", gs(5.99924, 19.5975, 460.894), gs(5.99242, -6.19633, 46.0950)),
        ("gamma 1.4 | 1.67", gs(1.0, 0.0, 1.0), GasSide::new(0.125, 0.0, 0.1, 1.67)),
        ("gamma 1.67 | 1.2 collision", GasSide::new(1.0, 1.0, 1.0, 1.67), GasSide::new(0.3, -2.0, 0.05, 1.2)),
        ("cold gas hit", GasSide::new(1.0, 2.0, 0.0, 1.4), GasSide::new(1.0, -2.0, 0.0, 5.0 / 3.0)),
    ];
    let mut shocks = 0;
    for (name, l, r) in cases {
        let e = ExactRiemann::new(l, r, 0.0);
        let sol = e.solution();
        for wave in [sol.left_wave, sol.right_wave] {
            if let Wave::Shock { speed } = wave {
                let eps = 1e-7 * (1.0 + speed.abs());
                let a = e.sample(speed - eps, 1.0);
                let b = e.sample(speed + eps, 1.0);
                assert!((a.rho - b.rho).abs() > 1e-3 * a.rho.max(b.rho), "{name}: no jump sampled");
                let d = rankine_hugoniot_defect(&a, &b, speed);
                println!("{name}: shock at {speed:.6}: RH defect {d:.2e}");
                assert!(d < 1e-13, "{name}: {d:e}");
                // A wrong speed violates RH (the check can fail).
                assert!(rankine_hugoniot_defect(&a, &b, speed * 1.001 + 1e-3) > 1e-5);
                shocks += 1;
            }
        }
    }
    assert_eq!(shocks, 10);
}

#[test]
fn contact_and_fan_tail_continuity() {
    let cases: Vec<(&str, GasSide, GasSide)> = vec![
        ("Sod", gs(1.0, 0.0, 1.0), gs(0.125, 0.0, 0.1)),
        ("123", gs(1.0, -2.0, 0.4), gs(1.0, 2.0, 0.4)),
        ("Toro 3", gs(1.0, 0.0, 1000.0), gs(1.0, 0.0, 0.01)),
        ("Toro 4", gs(1.0, 0.0, 0.01), gs(1.0, 0.0, 100.0)),
        ("Toro 5", gs(5.99924, 19.5975, 460.894), gs(5.99242, -6.19633, 46.0950)),
        ("gamma 1.4 | 1.67", gs(1.0, 0.0, 1.0), GasSide::new(0.125, 0.0, 0.1, 1.67)),
        ("gamma 3 | 1.1", GasSide::new(1.0, -0.5, 1.0, 3.0), GasSide::new(0.2, 0.8, 0.5, 1.1)),
    ];
    for (name, l, r) in cases {
        let e = ExactRiemann::new(l, r, 0.0);
        let sol = e.solution();
        let u = sol.star.u;
        let d = 1e-9 * (1.0 + u.abs());
        let a = e.sample(u - d, 1.0);
        let b = e.sample(u + d, 1.0);
        // p and u continuous across the contact; ρ and ε jump to the two star densities.
        assert!(rel(a.p, b.p) < 1e-15 && (a.u - b.u).abs() < 1e-15 * (1.0 + u.abs()), "{name}");
        assert_eq!((a.rho, b.rho), (sol.rho_star_left, sol.rho_star_right), "{name}");
        assert!(rel(a.eps, a.p / ((l.gamma - 1.0) * a.rho)) < 1e-15);
        assert!(rel(b.eps, b.p / ((r.gamma - 1.0) * b.rho)) < 1e-15);
        // Fan tails: the fan state at its tail equals the star state (checks the fan
        // formulas against the rarefaction star density ρ_K (p*/p_K)^(1/γ_K)).
        for (wave, star_rho, side) in [(sol.left_wave, sol.rho_star_left, -1.0), (sol.right_wave, sol.rho_star_right, 1.0)] {
            if let Wave::Rarefaction { head, tail } = wave {
                // side = −1 (left fan: head < s < tail), +1 (right fan: tail < s < head).
                let inside = e.sample(tail + side * 1e-12 * (1.0 + tail.abs()), 1.0);
                let star = e.sample(tail - side * 1e-9 * (1.0 + tail.abs()), 1.0);
                assert_eq!(star.rho, star_rho);
                for (x, y) in [(inside.rho, star.rho), (inside.p, star.p), (inside.eps, star.eps)] {
                    assert!(rel(x, y) < 1e-10, "{name}: fan tail {x} vs star {y}");
                }
                assert!((inside.u - star.u).abs() < 1e-10 * (1.0 + u.abs()), "{name}");
                // And at the head the fan equals the undisturbed state.
                let h = e.sample(head - side * 1e-12 * (1.0 + head.abs()), 1.0);
                let w = if side < 0.0 { l } else { r };
                assert!(rel(h.rho, w.rho) < 1e-10 && rel(h.p, w.p) < 1e-10, "{name}: fan head");
            }
        }
    }
}

#[test]
fn different_gamma_per_side() {
    let l = GasSide::new(1.0, 0.0, 1.0, 1.4);
    let r = GasSide::new(0.125, 0.0, 0.1, 1.67);
    let s = star_state(&l, &r, 1e-12);
    let f = toro_f(&l, &r, s.p);
    assert!(f.abs() <= 1e-13 * vscale(&l, &r), "f(p*) = {f:e}");
    // 50-digit mpmath values for this problem.
    assert!(rel(s.p, 0.314_516_663_691_392_74) < 1e-12, "{}", s.p);
    assert!(rel(s.u, 0.901_104_108_813_456_87) < 1e-12, "{}", s.u);
    assert!(rel(exact::star_density(&l, s.p), 0.437_697_476_718_181_43) < 1e-12);
    assert!(rel(exact::star_density(&r, s.p), 0.237_259_218_541_087_82) < 1e-12);
    // Using γ = 1.4 on the right would give Sod's p*; the two must differ.
    assert!(rel(s.p, 0.303_130_178_050_646_82) > 1e-2);
    // Many random pairs with unequal γ: f(p*) = 0 (independent f) and mirror symmetry.
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut checked = 0;
    for _ in 0..2000 {
        let gl = 1.05 + 2.0 * next();
        let gr = 1.05 + 2.0 * next();
        let l = GasSide::new(10f64.powf(4.0 * next() - 2.0), 4.0 * next() - 2.0, 10f64.powf(6.0 * next() - 3.0), gl);
        let r = GasSide::new(10f64.powf(4.0 * next() - 2.0), 4.0 * next() - 2.0, 10f64.powf(6.0 * next() - 3.0), gr);
        let s = star_state(&l, &r, 1e-12);
        let m = star_state(&r.mirrored(), &l.mirrored(), 1e-12);
        assert_eq!(s.p.to_bits(), m.p.to_bits());
        assert_eq!(s.u.to_bits(), (-m.u).to_bits());
        if s.vacuum {
            continue;
        }
        let f = toro_f(&l, &r, s.p);
        let h = 1e-7 * s.p;
        let fd = (toro_f(&l, &r, s.p + h) - toro_f(&l, &r, s.p - h)) / (2.0 * h);
        // Implied relative error of p*, limited by the rounding of f itself.
        let round = 4.0 * f64::EPSILON * vscale(&l, &r) / (s.p * fd);
        assert!((f / (s.p * fd)).abs() <= 1e-12 + round, "{l:?} {r:?}: {s:?} f={f:e}");
        checked += 1;
    }
    assert!(checked > 1000, "{checked}");
}

#[test]
fn serde_roundtrip_and_cache() {
    let e = ExactRiemann::new(gs(1.0, 0.0, 1.0), GasSide::new(0.125, 0.0, 0.1, 1.67), 0.5);
    let json = serde_json::to_string(&e).unwrap();
    assert!(!json.contains("solution"), "{json}");
    let back: ExactRiemann = serde_json::from_str(&json).unwrap();
    assert_eq!(back, e);
    assert_eq!(back.sample(0.7, 0.1), e.sample(0.7, 0.1));
    // Modifying a public field after construction re-solves (no stale cache).
    let mut m = e;
    m.right = gs(0.125, 0.0, 0.1);
    let fresh = ExactRiemann::new(m.left, m.right, m.x0);
    assert_eq!(m.star(), fresh.star());
    assert_eq!(m.sample(0.7, 0.1), fresh.sample(0.7, 0.1));
    assert_ne!(m.star(), e.star());
    // t <= 0: the initial state.
    assert_eq!(e.sample(0.49, 0.0).rho, 1.0);
    assert_eq!(e.sample(0.5, 0.0).rho, 0.125);
}

// ---------------------------------------------------------------------------------------
// The pair-loop flux (series path and general path) against a converged slow solution.

mod pair_flux_sweep {
    use super::{GasSide, toro_fk};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use sphblast::riemann::SideState;
    use sphblast::riemann::exact::{PAIR_TOLERANCE, flux};

    /// Converged reference: bisection on the textbook f (powf and sqrt, [`toro_fk`]) over
    /// the bit patterns of positive doubles (ordered like their values), down to adjacent
    /// doubles. Returns (p*, u*, floor), where floor = 8 ε (|f_L| + |f_R| + |Δu|)/(p f'(p))
    /// is the relative width of the band in which the rounded f has no reliable sign: no
    /// double-precision evaluation of f can locate p* better than that.
    fn reference(l: &GasSide, r: &GasSide) -> (f64, f64, f64) {
        let du = r.u - l.u;
        let f = |p: f64| toro_fk(l, p) + toro_fk(r, p) + du;
        let (mut lo, mut hi) = (0.0f64.to_bits(), f64::MAX.to_bits());
        assert!(f(0.0) < 0.0 && f(f64::MAX) > 0.0, "{l:?} {r:?}");
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            if f(f64::from_bits(mid)) < 0.0 { lo = mid } else { hi = mid }
        }
        let p = f64::from_bits(hi);
        let (fl, fr) = (toro_fk(l, p), toro_fk(r, p));
        let h = 1e-6 * p;
        let dfp = p * (f(p + h) - f(p - h)) / (2.0 * h);
        (p, 0.5 * (l.u + r.u) + 0.5 * (fr - fl), 8.0 * f64::EPSILON * (fl.abs() + fr.abs() + du.abs()) / dfp)
    }

    fn gamma(rng: &mut ChaCha8Rng) -> f64 {
        match rng.random_range(0..3) {
            0 => 1.4,
            1 => 5.0 / 3.0,
            _ => rng.random_range(1.05..3.0),
        }
    }

    fn log_uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
        10f64.powf(rng.random_range(lo.log10()..hi.log10()))
    }

    /// A base state (ρ, p): dimensionless over six and eight decades, or SI-like air.
    fn base(rng: &mut ChaCha8Rng) -> (f64, f64) {
        if rng.random_range(0..4) == 0 {
            (log_uniform(rng, 0.1, 30.0), log_uniform(rng, 1e4, 1e10))
        } else {
            (log_uniform(rng, 1e-3, 1e3), log_uniform(rng, 1e-4, 1e4))
        }
    }

    /// SPH-neighbour-like pair: relative jumps up to `jump` (log-uniform from 1e-9) in ρ, p
    /// and u/c around a moving base state; γ equal on both sides or not.
    fn neighbours(rng: &mut ChaCha8Rng, jump: f64) -> (SideState, SideState) {
        let (rho, p) = base(rng);
        let gl = gamma(rng);
        let gr = if rng.random_range(0..4) == 0 { gamma(rng) } else { gl };
        let c = (gl * p / rho).sqrt();
        let u0 = rng.random_range(-3.0..3.0) * c;
        let d = log_uniform(rng, 1e-9, jump);
        let mut j = || d * rng.random_range(-1.0..1.0);
        let (jr, ju, jp) = (j(), j(), j());
        (SideState::ideal(rho, u0, p, gl), SideState::ideal(rho * (1.0 + jr), u0 + ju * c, p * (1.0 + jp), gr))
    }

    /// Strong jumps: ρ, p log-uniform over six and eight decades per side, velocities up to
    /// 30 sound speeds (as in tests/riemann_properties.rs).
    fn strong(rng: &mut ChaCha8Rng) -> (SideState, SideState) {
        let (rl, pl) = (log_uniform(rng, 1e-3, 1e3), log_uniform(rng, 1e-4, 1e4));
        let (rr, pr) = (log_uniform(rng, 1e-3, 1e3), log_uniform(rng, 1e-4, 1e4));
        let (gl, gr) = (gamma(rng), gamma(rng));
        let c = (gl * pl / rl).sqrt().max((gr * pr / rr).sqrt());
        let s = c * log_uniform(rng, 1e-3, 30.0);
        (SideState::ideal(rl, rng.random_range(-1.0..1.0) * s, pl, gl), SideState::ideal(rr, rng.random_range(-1.0..1.0) * s, pr, gr))
    }

    /// Toro's tests 1-5, each variable perturbed by up to ±10 %, and scaled.
    fn shock_tube(rng: &mut ChaCha8Rng) -> (SideState, SideState) {
        const T: [[f64; 6]; 5] = [
            [1.0, 0.0, 1.0, 0.125, 0.0, 0.1],
            [1.0, -2.0, 0.4, 1.0, 2.0, 0.4],
            [1.0, 0.0, 1000.0, 1.0, 0.0, 0.01],
            [1.0, 0.0, 0.01, 1.0, 0.0, 100.0],
            [5.99924, 19.5975, 460.894, 5.99242, -6.19633, 46.0950],
        ];
        let t = T[rng.random_range(0..5)];
        let mut w = |v: f64| v * (1.0 + 0.1 * rng.random_range(-1.0..1.0));
        let v: Vec<f64> = t.iter().map(|&x| w(x)).collect();
        // Scale ρ by a and p by b: velocities scale by sqrt(b/a).
        let (a, b) = (log_uniform(rng, 1e-2, 1e2), log_uniform(rng, 1e-2, 1e2));
        let us = (b / a).sqrt();
        (SideState::ideal(a * v[0], us * v[1], b * v[2], 1.4), SideState::ideal(a * v[3], us * v[4], b * v[5], 1.4))
    }

    /// Escape speed a = 2c/(γ − 1), computed as the flux does.
    fn escape(s: &SideState) -> f64 {
        2.0 * s.c / (s.gamma - 1.0)
    }

    /// Near the vacuum threshold: Δu = (1 − ε)(a_L + a_R), ε log-uniform in [1e-9, 0.3], or a
    /// pressure ratio up to 1e12 (near-vacuum on one side).
    fn near_vacuum(rng: &mut ChaCha8Rng) -> (SideState, SideState) {
        let (mut l, mut r) = neighbours(rng, 0.3);
        if rng.random_range(0..2) == 0 {
            let e = log_uniform(rng, 1e-9, 0.3);
            let du = (1.0 - e) * (escape(&l) + escape(&r));
            let u0 = l.u;
            l = SideState::ideal(l.rho, u0 - 0.5 * du, l.p, l.gamma);
            r = SideState::ideal(r.rho, u0 + 0.5 * du, r.p, r.gamma);
        } else {
            let k = log_uniform(rng, 1e3, 1e12);
            r = SideState::ideal(r.rho / k.sqrt(), r.u, r.p / k, r.gamma);
        }
        (l, r)
    }

    /// Vacuum generated: Δu = (1 + ε)(a_L + a_R).
    fn vacuum_generating(rng: &mut ChaCha8Rng) -> (SideState, SideState) {
        let (l, r) = neighbours(rng, 0.3);
        let du = (1.0 + log_uniform(rng, 1e-12, 3.0)) * (escape(&l) + escape(&r));
        (SideState::ideal(l.rho, l.u - 0.5 * du, l.p, l.gamma), SideState::ideal(r.rho, l.u + 0.5 * du, r.p, r.gamma))
    }

    const PER_CATEGORY: usize = 25_000;

    /// 175 000 pairs in seven categories: the fast flux (series and general paths) against
    /// the bisection reference on p*, u* and (pu)*.
    ///
    /// Bounds: p*: PAIR_TOLERANCE (the documented meaning, 1e-10 relative) plus the
    /// reference's rounding floor; u*: δu = ½(f_R' − f_L') δp* plus the linearisation of
    /// f_K, |δu| ≤ 2 (1e-10 + floor)(|f_L| + |f_R|) ≤ 2e-10 vscale + floor; (pu)* must be
    /// p* u* bitwise, so its error follows from the two.
    #[test]
    fn pair_flux_against_converged_reference() {
        let mut rng = ChaCha8Rng::seed_from_u64(20261212);
        type Gen = fn(&mut ChaCha8Rng) -> (SideState, SideState);
        let cats: [(&str, Gen); 7] = [
            ("neighbours, jumps <= 1e-3", |r| neighbours(r, 1e-3)),
            ("neighbours, jumps <= 0.15", |r| neighbours(r, 0.15)),
            ("neighbours, jumps <= 0.6", |r| neighbours(r, 0.6)),
            ("strong jumps", strong),
            ("Toro 1-5, perturbed", shock_tube),
            ("near vacuum", near_vacuum),
            ("vacuum generated", vacuum_generating),
        ];
        for (name, gen_pair) in cats {
            let (mut worst_p, mut worst_u, mut worst_pu, mut worst_ratio, mut vacua, mut tiny) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0, 0);
            for _ in 0..PER_CATEGORY {
                let (l, r) = gen_pair(&mut rng);
                let f = flux(&l, &r);
                assert!(f.p.is_finite() && f.u_v.is_finite() && f.p >= 0.0, "{name}: {l:?} {r:?} -> {f:?}");
                assert_eq!(f.pu.to_bits(), (f.p * f.u_v).to_bits());
                let (al, ar) = (escape(&l), escape(&r));
                if al + ar <= r.u - l.u {
                    // Vacuum generated: p* = 0 and u* the mean of the two vacuum fronts.
                    assert_eq!((f.p, f.u_v), (0.0, 0.5 * ((l.u + al) + (r.u - ar))), "{name}: {l:?} {r:?}");
                    vacua += 1;
                    continue;
                }
                let (gl, gr) = (GasSide::new(l.rho, l.u, l.p, l.gamma), GasSide::new(r.rho, r.u, r.p, r.gamma));
                let (p, u, floor) = reference(&gl, &gr);
                let vs = l.u.abs() + r.u.abs() + l.c + r.c;
                if p < 1e-290 * l.p.max(r.p) {
                    // p* below the double range relative to the data (near vacuum with γ
                    // close to 1, p*/p_K ~ ε^(1/z)): only its smallness can be checked.
                    // Both sides are rarefactions there, f_K(p) = a_K (w_K − 1), w_K = (p/p_K)^z_K,
                    // so u*(p) = ½(u_L + u_R) + ½(a_L − a_R) + ½(a_R w_R − a_L w_L): u* is
                    // determined up to Σ a_K w_K(p_cap) for any p* below p_cap (with z_K small,
                    // w_K is not small: 1e-300^0.0245 = 4e-8).
                    let p_cap = f.p.max(1e-290 * l.p.max(r.p));
                    assert!(f.p < 1e-280 * l.p.max(r.p), "{name}: p* {} vs {p:e} {l:?} {r:?}", f.p);
                    let w = |s: &SideState| escape(s) * (p_cap / s.p).powf((s.gamma - 1.0) / (2.0 * s.gamma));
                    let u_lim = 0.5 * (l.u + r.u) + 0.5 * (al - ar);
                    assert!((f.u_v - u_lim).abs() <= w(&l) + w(&r) + 1e-12 * vs, "{name}: u* {} vs {u_lim} {l:?} {r:?}", f.u_v);
                    assert!((u - u_lim).abs() <= w(&l) + w(&r) + 1e-12 * vs);
                    tiny += 1;
                    continue;
                }
                let ep = (f.p - p).abs() / p;
                let eu = (f.u_v - u).abs() / vs;
                let epu = (f.pu - p * u).abs() / (p * vs);
                assert!(ep <= PAIR_TOLERANCE + floor, "{name}: p* {} vs {p} (rel {ep:e}, floor {floor:e}) {l:?} {r:?}", f.p);
                assert!(eu <= 2.0 * PAIR_TOLERANCE + floor, "{name}: u* {} vs {u} ({eu:e}, floor {floor:e}) {l:?} {r:?}", f.u_v);
                assert!(epu <= 3.0 * PAIR_TOLERANCE + 2.0 * floor, "{name}: pu {} vs {} ({epu:e}) {l:?} {r:?}", f.pu, p * u);
                if floor <= 1e-12 {
                    worst_p = worst_p.max(ep);
                    worst_u = worst_u.max(eu);
                    worst_pu = worst_pu.max(epu);
                }
                worst_ratio = worst_ratio.max(ep / (PAIR_TOLERANCE + floor));
            }
            println!(
                "{name}: {PER_CATEGORY} pairs ({vacua} vacuum, {tiny} with p* below 1e-290 p_max); where floor <= 1e-12: \
                 worst rel p* {worst_p:.2e}, |du*|/vscale {worst_u:.2e}, |d(pu)*|/(p* vscale) {worst_pu:.2e}; \
                 worst rel p* / (1e-10 + floor) {worst_ratio:.2}"
            );
            if name == "vacuum generated" {
                assert_eq!(vacua, PER_CATEGORY);
            }
        }
    }
}
