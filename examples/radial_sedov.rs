//! Sedov blast in cylindrical or spherical geometry, built directly on the library (no scene),
//! for measuring the radial scheme: shock radius and L1 errors against the exact solution.
//!
//! `cargo run --release --example radial_sedov -- spherical 200 llf corrected`

use nalgebra::SVector;
use sphblast::boundary::{Boundaries, End};
use sphblast::config::{Mode, SchemeConfig};
use sphblast::eos::Material;
use sphblast::geometry::Geometry;
use sphblast::particles::{Particles, Role};
use sphblast::reference::sedov::SedovSolution;
use sphblast::riemann::RiemannSolverKind;
use sphblast::simulation::{Setup, Simulation};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let geometry = Geometry::from_name(a.get(1).map_or("spherical", |s| s)).expect("geometry");
    let n: usize = a.get(2).map_or(200, |s| s.parse().unwrap());
    let solver = RiemannSolverKind::from_name(a.get(3).map_or("llf", |s| s)).expect("solver");
    let mode = Mode::from_name(a.get(4).map_or("corrected", |s| s)).expect("mode");
    let n_dep: usize = a.get(5).map_or(2, |s| s.parse().unwrap());
    let gamma = 1.4;
    let (rho0, e, t_end) = (1.0, 1.0, 1.0);
    let exact = SedovSolution::new(geometry, gamma, rho0, e).unwrap();
    let r_shock = exact.shock_radius(t_end);
    let r_out = 1.25 * r_shock;
    let dr = r_out / n as f64;
    let p0 = 1e-6 * e / r_shock.powi(geometry.dimension() as i32);
    let eps0 = p0 / ((gamma - 1.0) * rho0);
    let mut p = Particles::<1>::default();
    let mut dep_mass = 0.0;
    for k in 0..n {
        let (ri, ro) = (k as f64 * dr, (k + 1) as f64 * dr);
        let m = rho0 * geometry.shell_volume(ri, ro);
        if k < n_dep {
            dep_mass += m;
        }
        p.push(SVector::from([0.5 * (ri + ro)]), SVector::from([0.0]), m, rho0, eps0, (k < n_dep) as u16, Role::Active);
    }
    let materials = vec![Material::ideal("gas", gamma), Material::ideal("core", gamma)];
    let setup = Setup {
        particles: p,
        materials,
        boundaries: Boundaries { left: End::wall(0.0), right: End::wall(r_out) },
        time: 0.0,
        geometry,
        active_front: None,
        merge: None,
        afterburn: None,
        burn: None,
    };
    let mut setup = setup;
    if std::env::var("FRONT").is_ok() {
        setup.active_front = Some(sphblast::simulation::ActiveFront::new(
            sphblast::state::Primitive { rho: rho0, u: 0.0, p: p0, eps: eps0 },
            (gamma * p0 / rho0).sqrt(),
        ));
    }
    let cfg = SchemeConfig { solver, mode, ..SchemeConfig::for_mode(mode) };
    let mut sim = Simulation::new(setup, cfg).unwrap();
    sim.deposit_energy(1, e * geometry_energy_share(geometry)).unwrap();
    let _ = dep_mass;
    let t0 = std::time::Instant::now();
    sim.advance_to(t_end).unwrap();
    let cpu = t0.elapsed().as_secs_f64();
    let ps = sim.particles();
    // L1 over [0, r_out] in r.
    let (mut lr, mut lu, mut lp) = (0.0, 0.0, 0.0);
    let mut imax = 0;
    for i in 0..ps.len() {
        let r = ps.x[i][0];
        let ex = exact.sample(r, t_end);
        let l = sim.thickness(i);
        lr += l * (ps.rho[i] - ex.rho).abs();
        lu += l * (ps.u[i][0] - ex.u).abs();
        lp += l * (sim.pressure(i) - ex.p).abs();
        if ps.rho[i] > ps.rho[imax] {
            imax = i;
        }
    }
    let d = sim.drift();
    let half = 0.5 * (ps.rho[imax] + rho0);
    let k = (imax..ps.len() - 1).find(|&k| ps.rho[k + 1] < half).unwrap();
    let front = ps.x[k][0] + (ps.x[k + 1][0] - ps.x[k][0]) * (ps.rho[k] - half) / (ps.rho[k] - ps.rho[k + 1]);
    println!("front (half-peak density) {front:.5}: {:+.3} %", 100.0 * (front / r_shock - 1.0));
    println!(
        "particle_steps {} of {} ({:.3})",
        sim.stats().particle_steps,
        sim.stats().steps * ps.len() as u64,
        sim.stats().particle_steps as f64 / (sim.stats().steps * ps.len() as u64) as f64
    );
    if let Ok(f) = std::env::var("DUMP") {
        let mut o = String::new();
        for i in 0..ps.len() {
            o += &format!("{:e} {:e} {:e} {:e}\n", ps.x[i][0], ps.rho[i], ps.u[i][0], ps.energy[i]);
        }
        std::fs::write(f, o).unwrap();
    }
    if std::env::var("PROFILE").is_ok() {
        for i in (0..ps.len()).step_by(ps.len() / 40) {
            let ex = exact.sample(ps.x[i][0], t_end);
            println!(
                "r {:.4} l {:.4} rho {:.4} ({:.4}) u {:.4} ({:.4}) p {:.4e} ({:.4e})",
                ps.x[i][0],
                sim.thickness(i),
                ps.rho[i],
                ex.rho,
                ps.u[i][0],
                ex.u,
                sim.pressure(i),
                ex.p
            );
        }
    }
    println!(
        "{geometry} n={n} {} {}: steps {} cpu {cpu:.3}s  R_peak {:.5} (exact {:.5}, {:+.3}%)  rho_max {:.3} (exact {:.3})  L1 rho {:.4e} u {:.4e} p {:.4e}  drift m {:.1e} E {:.1e}  rho0 {:.4} p_c {:.4e} (exact {:.4e})",
        solver.name(),
        mode.name(),
        sim.stats().steps,
        ps.x[imax][0],
        r_shock,
        100.0 * (ps.x[imax][0] / r_shock - 1.0),
        ps.rho[imax],
        rho0 * (gamma + 1.0) / (gamma - 1.0),
        lr / r_out,
        lu / r_out,
        lp / r_out,
        d.mass,
        d.energy,
        ps.rho[0],
        sim.pressure(0),
        exact.sample(ps.x[0][0], t_end).p,
    );
}

/// The energy the exact solution's convention assigns: the whole energy in radial geometry;
/// in planar geometry the half-space x > 0 holds half of the full-line energy.
fn geometry_energy_share(_g: Geometry) -> f64 {
    1.0
}
