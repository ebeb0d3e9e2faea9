//! Cost of the reference solutions the tests and the report compare with: the Sedov-Taylor
//! family (`reference::sedov`), sampled at 10⁴ radii across the blast (r up to 1.1 R) in the
//! geometries and γ of `tests/sedov_exact.rs`, and built (the energy quadrature that fixes α)
//! for 100 values of γ. These were timed asserts in a unit test before; speed lives here.

use criterion::{Criterion, criterion_group, criterion_main};
use sphblast::reference::sedov::{Geometry, SedovSolution};
use std::hint::black_box;

fn sedov_profiles(c: &mut Criterion) {
    let mut g = c.benchmark_group("sedov_profile_1e4_samples");
    for (geo, gamma) in [(Geometry::Spherical, 1.4), (Geometry::Planar, 1.4), (Geometry::Spherical, 8.0), (Geometry::Cylindrical, 1.1)] {
        let s = SedovSolution::new(geo, gamma, 1.0, 1.0).unwrap();
        let big_r = s.shock_radius(1.0);
        let r: Vec<f64> = (0..10_000).map(|k| 1.1 * big_r * k as f64 / 9_999.0).collect();
        g.bench_function(format!("{geo}_gamma_{gamma}"), |b| b.iter(|| black_box(s.profile(black_box(&r), 1.0))));
    }
    g.finish();
    c.bench_function("sedov_construction_spherical_100_gammas", |b| {
        b.iter(|| {
            for k in 0..100 {
                black_box(SedovSolution::new(Geometry::Spherical, 1.05 + 0.09 * k as f64, 1.0, 1.0).unwrap());
            }
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = sedov_profiles
}
criterion_main!(benches);
