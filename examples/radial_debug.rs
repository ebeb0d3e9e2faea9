use nalgebra::SVector;
use sphblast::boundary::{Boundaries, End};
use sphblast::config::SchemeConfig;
use sphblast::eos::Material;
use sphblast::geometry::Geometry;
use sphblast::particles::{Particles, Role};
use sphblast::simulation::{Setup, Simulation};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let geometry = Geometry::from_name(a.get(1).map_or("spherical", |s| s)).expect("geometry");
    let n = 50;
    let dr = 1.0 / n as f64;
    let mut p = Particles::<1>::default();
    for k in 0..n {
        let (ri, ro) = (k as f64 * dr, (k + 1) as f64 * dr);
        let m = geometry.shell_volume(ri, ro);
        let eps = 2.5;
        let r = 0.5 * (ri + ro);
        p.push(SVector::from([r]), SVector::from([r]), m, 1.0, eps, 0, Role::Active);
    }
    let setup = Setup {
        particles: p,
        materials: vec![Material::ideal("gas", 1.4)],
        boundaries: Boundaries { left: End::wall(0.0), right: End::Free },
        time: 0.0,
        geometry,
        active_front: None,
    };
    let mut sim = Simulation::new(setup, SchemeConfig::default()).unwrap();
    for s in 0..2000 {
        let info = sim.step(1.0).unwrap();
        if s % 400 == 0 {
            let ps = sim.particles();
            let row: Vec<String> = (0..6)
                .map(|i| {
                    format!(
                        "r={:.4} u/r={:+.4} rho(1+t)^3={:.4} l={:.4}",
                        ps.x[i][0],
                        ps.u[i][0] / ps.x[i][0],
                        ps.rho[i] * (1.0 + sim.time()).powi(3),
                        sim.thickness(i)
                    )
                })
                .collect();
            println!("step {s} dt {:.2e} {}\n  {}", info.dt, info.limit, row.join("\n  "));
        }
    }
}
