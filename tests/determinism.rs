//! Bitwise determinism: the same run on 1 and 2 threads gives identical bits.

use sphblast::config::SchemeConfig;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{SceneKind, SceneParams, build};
use sphblast::simulation::Simulation;
use std::sync::Arc;

fn run(threads: usize, solver: RiemannSolverKind) -> Simulation {
    // Large enough that the pair loop takes its parallel path.
    let scene = build(SceneKind::Sod, &SceneParams { particles: 6000, ..Default::default() }).unwrap();
    let mut sim = Simulation::new(scene.setup, SchemeConfig { solver, ..Default::default() }).unwrap();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    sim.set_thread_pool(Some(Arc::new(pool)));
    sim.advance_to(0.03).unwrap();
    sim
}

#[test]
fn one_and_two_threads_give_identical_bits() {
    for solver in RiemannSolverKind::ALL {
        let a = run(1, solver);
        let b = run(2, solver);
        assert!(a.particles().len() > 2000);
        assert!(a.stats().steps > 50);
        let (pa, pb) = (a.particles(), b.particles());
        for i in 0..pa.len() {
            assert_eq!(pa.x[i][0].to_bits(), pb.x[i][0].to_bits());
            assert_eq!(pa.rho[i].to_bits(), pb.rho[i].to_bits());
            assert_eq!(pa.u[i][0].to_bits(), pb.u[i][0].to_bits());
            assert_eq!(pa.energy[i].to_bits(), pb.energy[i].to_bits());
        }
        assert!(a == b, "{solver:?}: full state differs");
    }
}
