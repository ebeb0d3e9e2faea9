//! Galilean invariance check: the same Riemann problem in frames moving with u0 = 0, 1, 5.
//! An invariant scheme gives the same L1 errors in every frame (the window moves with the
//! flow); the conservative volume equation does not (README, "Known limitations").
//!
//! `cargo run --release --example galilean -- 1 0 1 0.125 0 0.1 0.25`   (Sod)
//! `cargo run --release --example galilean -- 1 -2 0.4 1 2 0.4 0.15`    (123 problem)

use sphblast::config::SchemeConfig;
use sphblast::diagnostics::l1_errors;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{RiemannSpec, SceneKind, SceneParams, build};
use sphblast::simulation::Simulation;

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().expect("numbers: rhoL uL pL rhoR uR pR t_end")).collect();
    assert_eq!(a.len(), 7, "usage: galilean rhoL uL pL rhoR uR pR t_end");
    let (l, r, t) = ([a[0], a[1], a[2]], [a[3], a[4], a[5]], a[6]);
    for boost in [0.0, 1.0, 5.0] {
        for solver in RiemannSolverKind::ALL {
            let mut line = format!("u0 = {boost:>3} {:>6}", solver.name());
            for n in [200, 400, 800] {
                let riemann = RiemannSpec { left: [l[0], l[1] + boost, l[2]], right: [r[0], r[1] + boost, r[2]], x0: 0.5 };
                let scene =
                    build(SceneKind::Riemann, &SceneParams { particles: n, t_end: Some(t), riemann, ..Default::default() }).unwrap();
                let mut sim = Simulation::new(scene.setup.clone(), SchemeConfig { solver, ..Default::default() }).unwrap();
                match sim.advance_to(t) {
                    Ok(_) => {
                        let l1 = l1_errors(&sim, &scene.reference, (boost * t, 1.0 + boost * t)).unwrap();
                        line += &format!(" | N {n}: L1 rho {:.4} eps {:.4} ({} steps)", l1.rho, l1.eps, sim.stats().steps);
                    }
                    Err(e) => line += &format!(" | N {n}: {e}"),
                }
            }
            println!("{line}");
        }
    }
}
