//! The exact piecewise integration against closed forms written out independently here
//! (Biggs 1964 ch. 2; Chopra, Dynamics of Structures, ch. 2-4 and 7), the energy balance,
//! and the independence of the answer from the communication step.
//!
//! Tolerances sit 5 to 20 times above the measured errors (printed with `--nocapture`).

use sdof::model::{Params, State};
use std::f64::consts::PI;

/// A deterministic generator in [0, 1) (64-bit LCG, top 53 bits).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn params(zeta: f64) -> Params {
    Params { damping_ratio: zeta, yield_resistance: 1e30, ..Params::default() }
}

fn omega(p: &Params) -> f64 {
    (p.stiffness / p.mass).sqrt()
}

/// Sample `x(t)` at `n` equal communication steps up to `t_end` under the force `f(t_k)` of
/// the start of each step, returning the largest |x - exact| over the samples.
fn worst(p: &Params, f: impl Fn(f64) -> f64, exact: impl Fn(f64) -> f64, t_end: f64, n: usize) -> f64 {
    let mut s = State::initial(p, 0.0);
    let h = t_end / n as f64;
    let mut e: f64 = 0.0;
    for k in 0..n {
        s.step(p, f(k as f64 * h), h).unwrap();
        let t = (k + 1) as f64 * h;
        e = e.max((s.displacement() - exact(t)).abs());
    }
    e
}

#[test]
fn step_load_elastic_undamped_underdamped_critical_overdamped() {
    let f0 = 2.0e4;
    for (zeta, tol) in [(0.0, 1e-12), (0.05, 1e-12), (0.7, 1e-12), (1.0, 1e-12), (2.5, 1e-12)] {
        let p = params(zeta);
        let w = omega(&p);
        let xs = f0 / p.stiffness;
        let exact = |t: f64| -> f64 {
            if zeta < 1.0 {
                let wd = w * (1.0 - zeta * zeta).sqrt();
                xs * (1.0 - (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin()))
            } else if zeta == 1.0 {
                xs * (1.0 - (-w * t).exp() * (1.0 + w * t))
            } else {
                let q = w * (zeta * zeta - 1.0).sqrt();
                let (r1, r2) = (-zeta * w + q, -zeta * w - q);
                xs * (1.0 + (r2 * (r1 * t).exp() - r1 * (r2 * t).exp()) / (r1 - r2))
            }
        };
        let period = 2.0 * PI / w;
        for n in [1, 7, 1000, 20000] {
            let e = worst(&p, |_| f0, exact, 5.0 * period, n) / xs;
            println!("step load zeta = {zeta}: {n} steps over 5 periods, max |x - exact| / (F/K) = {e:.2e}");
            assert!(e < tol, "zeta = {zeta}, {n} steps: {e:e}");
        }
    }
}

#[test]
fn free_vibration_from_initial_displacement_and_velocity() {
    for zeta in [0.0, 0.1, 1.0, 3.0] {
        let mut p = params(zeta);
        p.yield_resistance = 5.0e4;
        p.initial_displacement = 0.02;
        p.initial_velocity = -3.0;
        let (x0, v0) = (p.initial_displacement, p.initial_velocity);
        let w = omega(&p);
        let exact = |t: f64| -> f64 {
            if zeta < 1.0 {
                let wd = w * (1.0 - zeta * zeta).sqrt();
                (-zeta * w * t).exp() * (x0 * (wd * t).cos() + (v0 + zeta * w * x0) / wd * (wd * t).sin())
            } else if zeta == 1.0 {
                (-w * t).exp() * (x0 + (v0 + w * x0) * t)
            } else {
                let q = w * (zeta * zeta - 1.0).sqrt();
                let (r1, r2) = (-zeta * w + q, -zeta * w - q);
                let a = (v0 - r2 * x0) / (r1 - r2);
                a * (r1 * t).exp() + (x0 - a) * (r2 * t).exp()
            }
        };
        // Amplitude of the undamped motion: sqrt(x0^2 + (v0/w)^2) = 0.036 m < x_e = 0.05 m.
        let amp = (x0 * x0 + (v0 / w).powi(2)).sqrt();
        let e = worst(&p, |_| 0.0, exact, 3.0 * 2.0 * PI / w, 3001) / amp;
        println!("free vibration zeta = {zeta}: max |x - exact| / amplitude = {e:.2e}");
        assert!(e < 1e-12, "zeta = {zeta}: {e:e}");
    }
}

#[test]
fn triangular_pulse_as_fine_piecewise_constant_load() {
    // F(t) = F0 (1 - t/td) for t < td, undamped; exact response (Biggs 1964 eq. 2.27):
    // x = F0/K (1 - cos wt + sin wt / (w td) - t/td)              t <= td
    // x = F0/K ((sin wt - sin w(t - td)) / (w td) - cos wt)        t >= td
    let p = params(0.0);
    let w = omega(&p);
    let period = 2.0 * PI / w;
    let f0 = 3.0e4;
    let xs = f0 / p.stiffness;
    for td_over_t in [0.1, 0.5, 2.0] {
        let td = td_over_t * period;
        let force = |t: f64| if t < td { f0 * (1.0 - t / td) } else { 0.0 };
        let exact = |t: f64| {
            if t <= td {
                xs * (1.0 - (w * t).cos() + (w * t).sin() / (w * td) - t / td)
            } else {
                xs * (((w * t).sin() - (w * (t - td)).sin()) / (w * td) - (w * t).cos())
            }
        };
        let t_end = td + 2.0 * period;
        let mut errs = Vec::new();
        for m in [100usize, 200, 400, 800, 1600] {
            // Steps of td / m (td is a communication point), the load at each step's midpoint.
            let h = td / m as f64;
            let n = (t_end / h).round() as usize;
            let e = worst(&p, |t| force(t + 0.5 * h), exact, n as f64 * h, n) / xs;
            errs.push(e);
        }
        let orders: Vec<f64> = errs.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
        println!(
            "triangular pulse td/T = {td_over_t}: midpoint-sampled errors / (F0/K){}, orders {orders:.3?}",
            errs.iter().fold(String::new(), |s, e| format!("{s} {e:.2e}"))
        );
        for o in &orders {
            assert!((o - 2.0).abs() < 0.1, "td/T = {td_over_t}: order {o}");
        }
        // Measured at td / 1600: 1.3e-8 (td/T = 0.1), 2.0e-7 (0.5), 4.1e-7 (2).
        assert!(errs[4] < 1e-6, "td/T = {td_over_t}: {:e}", errs[4]);
    }
}

#[test]
fn elastic_plastic_step_load_max_displacement_from_energy_balance() {
    // Undamped EPP under a step load R_u/2 < F < R_u: F x_m = R_u (x_m - x_e/2), so
    // x_m = R_u x_e / (2 (R_u - F)); permanent set x_m - x_e; time of the maximum
    // t_m = t_y + v_y M / (R_u - F) with cos(w t_y) = 1 - R_u/F, v_y = w (F/K) sin(w t_y).
    let p = Params::default();
    let (ru, xe, w) = (p.yield_resistance, p.yield_displacement(), omega(&p));
    let period = 2.0 * PI / w;
    for ratio in [0.55, 0.75, 0.9, 0.99] {
        let f = ratio * ru;
        let xm = ru * xe / (2.0 * (ru - f));
        let ty = (1.0 - ru / f).acos() / w;
        let vy = w * f / p.stiffness * (w * ty).sin();
        let tm = ty + vy * p.mass / (ru - f);
        let mut finals = Vec::new();
        for n in [1usize, 3, 100, 10000] {
            let mut s = State::initial(&p, 0.0);
            let t_end = tm + 1.3 * period;
            for _ in 0..n {
                s.step(&p, f, t_end / n as f64).unwrap();
            }
            let o = s.outputs(&p);
            let e_max = (o.max_displacement - xm).abs() / xm;
            let e_set = (o.plastic_displacement - (xm - xe)).abs() / xm;
            println!("EPP F/R_u = {ratio}, {n} steps: |x_m - exact| / x_m = {e_max:.2e}, permanent set {e_set:.2e}");
            assert!(e_max < 1e-12 && e_set < 1e-12, "F/R_u = {ratio}, {n} steps: {e_max:e} {e_set:e}");
            assert!((o.ductility - xm / xe).abs() < 1e-12 * xm / xe);
            finals.push(s);
        }
        // Before t_m the maximum is not yet reached: the peak happens at t_m, not earlier.
        let mut s = State::initial(&p, 0.0);
        s.step(&p, f, tm * (1.0 - 1e-6)).unwrap();
        assert!(s.outputs(&p).max_displacement < xm * (1.0 - 1e-13));
        s.step(&p, f, tm * 2e-6).unwrap();
        assert!((s.outputs(&p).max_displacement - xm).abs() < 1e-12 * xm);
    }
}

/// A random sequence of (step, force): steps from 1e-4 T to 2 T, forces in [-2 R_u, 2 R_u].
fn random_loads(p: &Params, seed: u64, n: usize) -> Vec<(f64, f64)> {
    let period = 2.0 * PI / omega(p);
    let mut g = Lcg(seed);
    (0..n).map(|_| (period * 10f64.powf(-4.0 + 4.3 * g.next()), p.yield_resistance * (4.0 * g.next() - 2.0))).collect()
}

#[test]
fn energy_balance_with_damping_and_plasticity() {
    for (zeta, damping) in [(0.0, 0.0), (0.05, 0.0), (0.0, 3000.0), (1.0, 0.0), (4.0, 0.0)] {
        let p = Params { damping_ratio: zeta, damping, initial_displacement: 0.01, initial_velocity: 0.7, ..Params::default() };
        let e0 = 0.5 * p.mass * p.initial_velocity.powi(2) + 0.5 * p.stiffness * p.initial_displacement.powi(2);
        let mut s = State::initial(&p, 0.0);
        let mut worst: f64 = 0.0;
        let mut plastic = 0;
        for (h, f) in random_loads(&p, 7 + zeta as u64, 3000) {
            s.step(&p, f, h).unwrap();
            let o = s.outputs(&p);
            let scale = o.external_work.abs() + e0 + o.dissipated_energy;
            let r = (o.external_work + e0 - o.kinetic_energy - o.strain_energy - o.dissipated_energy).abs() / scale;
            worst = worst.max(r);
            plastic += (s.regime != 0) as usize;
        }
        let o = s.outputs(&p);
        println!(
            "energy balance zeta = {zeta}, C = {damping}: worst relative residual {worst:.2e} (ductility {:.1}, plastic work {:.3e} J, dissipated {:.3e} J, {plastic} steps ending plastic)",
            o.ductility, s.plastic_work, o.dissipated_energy
        );
        assert!(s.plastic_work > 0.0 && o.ductility > 1.0);
        assert!(worst < 1e-12, "zeta = {zeta}, C = {damping}: {worst:e}");
    }
}

#[test]
fn answer_independent_of_the_communication_step() {
    for zeta in [0.0, 0.2, 1.5] {
        let p = Params { damping_ratio: zeta, ..Params::default() };
        let loads = random_loads(&p, 11, 400);
        let mut a = State::initial(&p, 0.0);
        let mut b = State::initial(&p, 0.0);
        let mut g = Lcg(5);
        let mut worst = [0.0f64; 3];
        for &(h, f) in &loads {
            a.step(&p, f, h).unwrap();
            // The same constant load as 1 to 20 substeps of random lengths.
            let k = 1 + (20.0 * g.next()) as usize;
            let cuts: Vec<f64> = (0..k).map(|_| 0.05 + g.next()).collect();
            let total: f64 = cuts.iter().sum();
            for c in &cuts {
                b.step(&p, f, h * c / total).unwrap();
            }
            let (oa, ob) = (a.outputs(&p), b.outputs(&p));
            let xe = p.yield_displacement();
            let ve = xe * omega(&p);
            worst[0] = worst[0].max((oa.displacement - ob.displacement).abs() / (xe + oa.max_displacement));
            worst[1] = worst[1].max((oa.velocity - ob.velocity).abs() / ve);
            worst[2] = worst[2].max((oa.dissipated_energy - ob.dissipated_energy).abs() / (oa.external_work.abs() + oa.dissipated_energy));
        }
        println!(
            "step independence zeta = {zeta}: worst relative differences x {:.2e}, v {:.2e}, dissipated {:.2e}",
            worst[0], worst[1], worst[2]
        );
        assert!(worst.iter().all(|w| *w < 1e-11), "zeta = {zeta}: {worst:?}");
    }
}

#[test]
fn bad_parameters_are_named_with_their_range() {
    type Spoil = fn(&mut Params);
    let cases: [(&str, Spoil); 7] = [
        ("mass", |p| p.mass = 0.0),
        ("stiffness", |p| p.stiffness = -1.0),
        ("yield_resistance", |p| p.yield_resistance = f64::NAN),
        ("area", |p| p.area = 0.0),
        ("damping", |p| p.damping = -1e-3),
        ("damping_ratio", |p| p.damping_ratio = f64::INFINITY),
        ("initial_displacement", |p| p.initial_displacement = 0.06),
    ];
    assert!(Params::default().validate().is_ok());
    for (name, f) in cases {
        let mut p = Params::default();
        f(&mut p);
        let m = p.validate().unwrap_err();
        assert!(m.starts_with(name) && m.contains("range"), "{m}");
    }
    let p = Params::default();
    let mut s = State::initial(&p, 0.0);
    assert!(s.step(&p, f64::NAN, 1e-3).is_err());
    assert!(s.step(&p, 1.0, 0.0).is_err());
    assert_eq!(s, State::initial(&p, 0.0));
}

/// Central differences with a return-mapped EPP resistance at `dt`: (max |x|, final x_p).
fn central_difference(p: &Params, f: f64, t_end: f64, dt: f64) -> (f64, f64) {
    let (m, k, c, ru) = (p.mass, p.stiffness, p.c(), p.yield_resistance);
    let (mut x, mut v_half, mut r, mut xmax) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    // v(-dt/2) from a(0) = F / M.
    v_half -= 0.5 * dt * f / m;
    let n = (t_end / dt).round() as usize;
    for _ in 0..n {
        let g = c * dt / (2.0 * m);
        let v_next = (v_half * (1.0 - g) + dt * (f - r) / m) / (1.0 + g);
        let x_next = x + dt * v_next;
        r = (r + k * (x_next - x)).clamp(-ru, ru);
        x = x_next;
        v_half = v_next;
        xmax = xmax.max(x.abs());
    }
    (xmax, x - r / k)
}

#[test]
fn damped_elastic_plastic_step_load_vs_fine_central_differences() {
    // No closed form for x_m with damping: the exact piecewise solution against an independent
    // explicit integration at dt = T/4e4 and T/8e4. Measured |x_m - CD| / x_m: 1.9e-9 -> 2.6e-10
    // (zeta = 0.02), 7.2e-10 -> 4.4e-11 (zeta = 0.1); the permanent set alike.
    for zeta in [0.02, 0.1] {
        let p = Params { damping_ratio: zeta, ..Params::default() };
        let period = 2.0 * PI / omega(&p);
        let f = 0.8 * p.yield_resistance;
        let t_end = 1.5 * period;
        let mut s = State::initial(&p, 0.0);
        for _ in 0..150 {
            s.step(&p, f, t_end / 150.0).unwrap();
        }
        let o = s.outputs(&p);
        let mut errs = Vec::new();
        for d in [4e4, 8e4] {
            let (xm, xp) = central_difference(&p, f, t_end, period / d);
            errs.push(((xm - o.max_displacement).abs() / o.max_displacement, (xp - o.plastic_displacement).abs() / o.max_displacement));
        }
        println!(
            "damped EPP zeta = {zeta}: x_m = {:.6e} m, |x_m - CD| / x_m at T/4e4, T/8e4: {:.2e}, {:.2e}; permanent set {:.2e}, {:.2e}",
            o.max_displacement, errs[0].0, errs[1].0, errs[0].1, errs[1].1
        );
        assert!(o.ductility > 1.5);
        // The differences shrink with dt (the exact solution is the limit) and are small.
        assert!(errs[1].0 < 0.5 * errs[0].0 && errs[1].0 < 3e-9, "{errs:?}");
        assert!(errs[1].1 < 3e-9, "{errs:?}");
    }
}
