//! Spherical 1 kg TNT in air on uniform shells, peak overpressure at a few radii against
//! Kingery-Bulmash (an experiment on the library alone).
//! `cargo run --release --example tnt_probe -- <shells across the charge> <outer radius> <solver>`
use nalgebra::SVector;
use sphblast::boundary::{Boundaries, End};
use sphblast::config::SchemeConfig;
use sphblast::eos::{Jwl, Material};
use sphblast::geometry::Geometry;
use sphblast::particles::{Particles, Role};
use sphblast::reference::kingery_bulmash::KingeryBulmash;
use sphblast::riemann::RiemannSolverKind;
use sphblast::simulation::{ActiveFront, Setup, Simulation};
use sphblast::state::Primitive;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let nc: usize = a.get(1).map_or(20, |s| s.parse().unwrap());
    let r_out: f64 = a.get(2).map_or(3.0, |s| s.parse().unwrap());
    let solver = RiemannSolverKind::from_name(a.get(3).map_or("llf", |s| s)).unwrap();
    let growth: f64 = a.get(4).map_or(1.0, |s| s.parse().unwrap());
    let g = Geometry::Spherical;
    let jwl = Jwl::tnt();
    let rc = (3.0 / (4.0 * std::f64::consts::PI * jwl.rho0)).cbrt();
    let (rho_a, p_a, gam) = (1.225, 101325.0, 1.4);
    let eps_a = p_a / ((gam - 1.0) * rho_a);
    let mut p = Particles::<1>::default();
    let dr0 = rc / nc as f64;
    let mut r = 0.0;
    let mut k = 0;
    while r < r_out {
        let dr = if r < 2.0 * rc {
            dr0
        } else {
            (dr0 * (growth.powf(((r - 2.0 * rc) / dr0).max(0.0)))).min(r * (growth - 1.0).max(0.0)).max(dr0)
        };
        let (ri, ro) = (r, r + dr);
        let (rho, eps, mat) = if k < nc { (jwl.rho0, jwl.initial_specific_energy(), 1) } else { (rho_a, eps_a, 0) };
        p.push(SVector::from([0.5 * (ri + ro)]), SVector::from([0.0]), rho * g.shell_volume(ri, ro), rho, eps, mat, Role::Active);
        r = ro;
        k += 1;
    }
    let n = p.len();
    let c_a = (gam * p_a / rho_a).sqrt();
    let setup = Setup {
        particles: p,
        materials: vec![Material::ideal("air", gam), Material::jwl("tnt", jwl)],
        boundaries: Boundaries { left: End::wall(0.0), right: End::wall(r) },
        time: 0.0,
        geometry: g,
        active_front: Some(ActiveFront::new(Primitive { rho: rho_a, u: 0.0, p: p_a, eps: eps_a }, c_a)),
        merge: std::env::var("MERGE").ok().map(|f| sphblast::simulation::MergeRule {
            dr0,
            growth: growth - 1.0,
            fraction: f.parse().unwrap(),
            hot_density: 0.0,
            hot_fraction: 0.0,
            trail: 0.0,
            trail_fraction: 0.0,
        }),
        afterburn: None,
        burn: None,
    };
    let mut sim = Simulation::new(setup, SchemeConfig { solver, ..Default::default() }).unwrap();
    let probes = [0.5, 1.0, 2.0, 5.0, 10.0].into_iter().filter(|&x| x < 0.8 * r_out).collect::<Vec<_>>();
    let mut peak = vec![0.0f64; probes.len()];
    let mut arr = vec![-1.0f64; probes.len()];
    let t_end = KingeryBulmash::free_air(1.0, *probes.last().unwrap()).unwrap().arrival_time * 1.3;
    let t0 = std::time::Instant::now();
    let mut last_print = 0.0;
    sim.advance_to_with(t_end, &mut |s, info| {
        if s.time() > last_print * 2.0 + 1e-6 {
            last_print = s.time();
            println!(
                "t {:.3e} dt {:.3e} {} live {} r0 {:.4} l0 {:.4}",
                s.time(),
                info.dt,
                info.limit,
                s.live_particles(),
                s.particles().x[0][0],
                s.thickness(0)
            );
            let ps = s.particles();
            let mut worst = (f64::INFINITY, 0);
            for i in 0..s.live_particles() {
                let l = s.thickness(i);
                if l < worst.0 {
                    worst = (l, i);
                }
            }
            let i = worst.1;
            println!(
                "   thinnest {i}: r {:.5} l {:.3e} rho {:.3e} u {:.1} p {:.3e} mat {}  | nb l {:.3e} {:.3e}",
                ps.x[i][0],
                worst.0,
                ps.rho[i],
                ps.u[i][0],
                s.pressure(i),
                ps.material[i],
                s.thickness(i.saturating_sub(1)),
                s.thickness(i + 1)
            );
        }
        for (k, &x) in probes.iter().enumerate() {
            if let Some(st) = s.interpolate(x) {
                peak[k] = peak[k].max(st.p - p_a);
                if arr[k] < 0.0 && st.p - p_a > 0.01 * p_a {
                    arr[k] = s.time();
                }
            }
        }
    })
    .unwrap();
    println!("merges {}", sim.stats().merges);
    println!(
        "n {n} (charge {nc}), steps {}, cpu {:.2}s, particle-steps share {:.3}, E drift {:.1e}",
        sim.stats().steps,
        t0.elapsed().as_secs_f64(),
        sim.stats().particle_steps as f64 / (sim.stats().steps * n as u64) as f64,
        sim.drift().energy
    );
    for (k, &x) in probes.iter().enumerate() {
        let kb = KingeryBulmash::free_air(1.0, x).unwrap();
        println!(
            "R {x:5.2} m: peak {:9.1} kPa (KB {:9.1}, ratio {:.3})  arrival {:.3} ms (KB {:.3})",
            peak[k] / 1e3,
            kb.peak_overpressure / 1e3,
            peak[k] / kb.peak_overpressure,
            arr[k] * 1e3,
            kb.arrival_time * 1e3
        );
    }
}
