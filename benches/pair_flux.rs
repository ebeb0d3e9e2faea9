//! Cost of one pair interaction's Riemann flux per solver (SY13 Sec. 3.4's comparison of
//! computational load), on states drawn from the Sod, blast and collision problems.

use criterion::{Criterion, criterion_group, criterion_main};
use sphblast::riemann::{RiemannSolverKind, SideState};
use std::hint::black_box;

fn states() -> Vec<(SideState, SideState)> {
    let g = 1.4;
    let mut v = Vec::new();
    // A spread of pair states: nearly equal neighbours (the common case in a smooth flow),
    // and jumps as across shocks, contacts and fans.
    for k in 0..64 {
        let a = 1.0 + 0.01 * k as f64;
        v.push((SideState::ideal(1.0, 0.0, 1.0, g), SideState::ideal(a, 0.01 * k as f64, a, g)));
    }
    v.push((SideState::ideal(1.0, 0.0, 1.0, g), SideState::ideal(0.125, 0.0, 0.1, g)));
    v.push((SideState::ideal(1.0, 0.0, 1000.0, g), SideState::ideal(1.0, 0.0, 0.01, g)));
    v.push((SideState::ideal(5.99924, 19.5975, 460.894, g), SideState::ideal(5.99242, -6.19633, 46.0950, g)));
    v.push((SideState::ideal(1.0, -2.0, 0.4, g), SideState::ideal(1.0, 2.0, 0.4, g)));
    v
}

fn bench(c: &mut Criterion) {
    let s = states();
    let mut g = c.benchmark_group("pair_flux");
    for solver in RiemannSolverKind::ALL {
        g.bench_function(solver.name(), |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for (l, r) in &s {
                    let f = solver.flux(black_box(l), black_box(r));
                    acc += f.p + f.pu + f.u_v;
                }
                black_box(acc)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
