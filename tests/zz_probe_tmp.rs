use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sphblast::riemann::exact::{GasSide, star_state};
use sphblast::riemann::{SideState, exact, hll, llf};
use std::hint::black_box;
use std::time::Instant;

fn pairs(kind: u32, n: usize) -> Vec<(SideState, SideState)> {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    (0..n).map(|_| match kind {
        0 => { // SPH neighbours: smooth field, relative differences ~ 1e-3..3e-2
            let rho = rng.random_range(0.5..2.0); let p = rng.random_range(0.5..2.0); let u = rng.random_range(-0.5..0.5);
            let d = 10f64.powf(rng.random_range(-3.0..-1.5));
            let r = |x: f64, rng: &mut ChaCha8Rng| x * (1.0 + d * rng.random_range(-1.0..1.0));
            (SideState::ideal(rho, u, p, 1.4), SideState::ideal(r(rho, &mut rng), u + d * rng.random_range(-1.0..1.0), r(p, &mut rng), 1.4))
        }
        3 => { // smooth, sorted: left always the high-pressure side, compression
            let rho = rng.random_range(0.5..2.0); let p = rng.random_range(0.5..2.0); let u = rng.random_range(-0.5..0.5);
            let d = 10f64.powf(rng.random_range(-3.0..-1.5));
            (SideState::ideal(rho, u, p * (1.0 + d), 1.4), SideState::ideal(rho, u - d * rng.random_range(0.0..1.0), p, 1.4))
        }
        1 => { // shock-front pairs: Sod/blast-like jumps
            let k = rng.random_range(0.0..1.0f64);
            if k < 0.5 { (SideState::ideal(1.0, 0.0, 1.0, 1.4), SideState::ideal(0.125, 0.0, 0.1, 1.4)) }
            else { (SideState::ideal(1.0, 0.0, 1000.0, 1.4), SideState::ideal(1.0, 0.0, 0.01, 1.4)) }
        }
        _ => { // random extreme states
            let rl = 10f64.powf(rng.random_range(-3.0..3.0)); let pl = 10f64.powf(rng.random_range(-4.0..4.0));
            let rr = 10f64.powf(rng.random_range(-3.0..3.0)); let pr = 10f64.powf(rng.random_range(-4.0..4.0));
            let c = (1.4 * pl / rl).sqrt().max((1.4 * pr / rr).sqrt());
            let s = c * 10f64.powf(rng.random_range(-3.0..1.5));
            (SideState::ideal(rl, rng.random_range(-1.0..1.0) * s, pl, 1.4), SideState::ideal(rr, rng.random_range(-1.0..1.0) * s, pr, 1.4))
        }
    }).collect()
}

fn time<F: Fn(&SideState, &SideState) -> f64>(ps: &[(SideState, SideState)], f: F) -> f64 {
    let reps = 10;
    let mut best = f64::INFINITY;
    for _ in 0..300 {
        let t = Instant::now();
        let mut acc = 0.0;
        for _ in 0..reps { for (l, r) in ps { acc += f(black_box(l), black_box(r)); } }
        black_box(acc);
        best = best.min(t.elapsed().as_secs_f64() / (reps * ps.len()) as f64 * 1e9);
    }
    best
}

#[test]
fn timing() {
    for (kind, name) in [(3, "smooth, predictable branches"), (0, "SPH-neighbour (smooth)"), (1, "Sod/blast jumps"), (2, "random extreme")] {
        let ps = pairs(kind, 4096);
        let gs: Vec<(GasSide, GasSide)> = ps.iter().map(|(l, r)| (GasSide::new(l.rho, l.u, l.p, 1.4), GasSide::new(r.rho, r.u, r.p, 1.4))).collect();
        let it10: f64 = gs.iter().map(|(l, r)| star_state(l, r, 1e-10).iterations as f64).sum::<f64>() / gs.len() as f64;
        let it8: f64 = gs.iter().map(|(l, r)| star_state(l, r, 1e-8).iterations as f64).sum::<f64>() / gs.len() as f64;
        let t_llf = time(&ps, |l, r| { let f = llf::flux(l, r); f.p + f.u_v + f.pu });
        let t_hll = time(&ps, |l, r| { let f = hll::flux(l, r); f.p + f.u_v + f.pu });
        let t_ex = time(&ps, |l, r| { let f = exact::flux(l, r); f.p + f.u_v + f.pu });
        let t_s10 = time(&ps, |l, r| { let s = star_state(&GasSide::new(l.rho, l.u, l.p, l.gamma), &GasSide::new(r.rho, r.u, r.p, r.gamma), 1e-10); s.p + s.u });
        let t_s8 = time(&ps, |l, r| { let s = star_state(&GasSide::new(l.rho, l.u, l.p, l.gamma), &GasSide::new(r.rho, r.u, r.p, r.gamma), 1e-8); s.p + s.u });
        println!("{name}: llf {t_llf:.2} ns, hll {t_hll:.2} ns, exact::flux {t_ex:.2} ns ({:.1}x llf); star_state tol 1e-10 {t_s10:.2} ns ({it10:.2} it), tol 1e-8 {t_s8:.2} ns ({it8:.2} it)", t_ex / t_llf);
    }
}
