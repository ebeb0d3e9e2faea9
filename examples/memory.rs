//! Memory per particle: the growth of the peak resident set with the particle count.
//!
//! Builds a uniform ideal gas of n particles with a small velocity wave (free ends), takes
//! 3 steps (so every scratch table has grown to its working size), and reads the peak
//! resident set (VmHWM, /proc/self/status). Run once per count, in separate processes:
//!
//! `cargo run --release --example memory -- 1000000`
//!
//! prints `particles <n> peak_rss_kib <k>`; scripts/throughput.py takes the slope between two
//! counts.

use nalgebra::SVector;
use sphblast::boundary::Boundaries;
use sphblast::eos::Material;
use sphblast::particles::{Particles, Role};
use sphblast::simulation::{Setup, Simulation};

fn peak_rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines().find_map(|l| l.strip_prefix("VmHWM:")).and_then(|v| v.split_whitespace().next()).and_then(|v| v.parse().ok()).unwrap_or(0)
}

fn main() {
    let n: usize = match std::env::args().nth(1).map(|s| s.parse()) {
        Some(Ok(n)) if n >= 2 => n,
        _ => {
            eprintln!("usage: memory <particles >= 2>");
            std::process::exit(2);
        }
    };
    let mut particles = Particles::<1>::default();
    let dx = 1.0 / n as f64;
    for i in 0..n {
        let x = (i as f64 + 0.5) * dx;
        let u = 0.01 * (std::f64::consts::TAU * x).sin();
        particles.push(SVector::from([x]), SVector::from([u]), dx, 1.0, 2.5, 0, Role::Active);
    }
    let setup = Setup::planar(particles, vec![Material::ideal("gas", 1.4)], Boundaries::free());
    let mut sim = Simulation::new(setup, Default::default()).expect("valid setup");
    for _ in 0..3 {
        sim.step(f64::INFINITY).expect("a step");
    }
    println!("particles {n} peak_rss_kib {}", peak_rss_kib());
}
