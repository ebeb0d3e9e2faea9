//! Thread scaling measured step by step, for a machine whose speed drifts.
//!
//! Two copies of a scene advance in lockstep: one on a team of two threads (`advance_to_with`,
//! one hand-over to the pool for the whole run, as `sphblast run` does), the other on one
//! thread, stepped from the first one's observer after each of its steps. Both take the same
//! steps (the results do not depend on the thread count, bit for bit), so step i costs t1[i]
//! on one thread and t2[i] on two, measured within a step's time of each other:
//! a slow spell of a shared host (which stretches whole runs by 10-100 % for seconds) hits
//! both sides of most pairs alike, where alternating whole runs compares different spells.
//! The speed-up is the median of the per-step ratios t1[i]/t2[i] (also printed: the ratio of
//! the median step times and of the sums).
//!
//! `cargo run --release --example paired_scaling -- sod llf 3200 [t_end]`
//!
//! The one-thread side runs while the team's second thread waits for the next step, which
//! may then find it asleep (it sleeps once its spin of a few µs is over): that can only make
//! the two-thread side look slower. The two copies share
//! the first core's cache, which makes the one-thread side slower once they outgrow it: the
//! one-thread copy is then run again alone, and its median step printed beside the paired
//! one (sod and woodward_colella: 0-3 % less alone up to 5400 particles, 7 % at 12800).

use sphblast::config::SchemeConfig;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{SceneKind, SceneParams, build};
use sphblast::simulation::Simulation;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// A run that failed, or copies that differ (not a usage error): exit 1.
fn fail(why: &str) -> ! {
    eprintln!("error: {why}");
    std::process::exit(1);
}

fn usage(why: &str) -> ! {
    eprintln!("error: {why}\nusage: paired_scaling <scene> <llf|hll|exact> <particles >= 2> [t_end > 0]");
    std::process::exit(2);
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    if a.len() < 3 || a.len() > 4 {
        usage("expected 3 or 4 arguments");
    }
    let kind = SceneKind::from_name(&a[0]).unwrap_or_else(|| usage(&format!("scene {:?}: not a scene (`sphblast scenes`)", a[0])));
    let solver = RiemannSolverKind::from_name(&a[1]).unwrap_or_else(|| usage(&format!("solver {:?}: one of llf, hll, exact", a[1])));
    let particles = match a[2].parse::<usize>() {
        Ok(n) if n >= 2 => n,
        _ => usage(&format!("particles {:?}: an integer >= 2", a[2])),
    };
    let t_end = a.get(3).map(|s| match s.parse::<f64>() {
        Ok(t) if t > 0.0 && t.is_finite() => t,
        _ => usage(&format!("t_end {s:?}: a number > 0")),
    });
    let scene = build(kind, &SceneParams { particles, t_end, ..Default::default() }).unwrap_or_else(|e| usage(&e.to_string()));
    let config = SchemeConfig { solver, ..Default::default() };
    let pool = |n: usize| Arc::new(rayon::ThreadPoolBuilder::new().num_threads(n).build().expect("a thread pool"));
    let mut one = Simulation::new(scene.setup.clone(), config).expect("a valid scene");
    let mut two = Simulation::new(scene.setup.clone(), config).expect("a valid scene");
    one.set_thread_pool(Some(pool(1)));
    two.set_thread_pool(Some(pool(2)));
    let t_end = scene.t_end;
    let (mut t1, mut t2) = (Vec::new(), Vec::new());
    let mut last = Instant::now();
    let mut failed = None;
    two.advance_to_with(t_end, &mut |_, info| {
        t2.push(last.elapsed());
        let start = Instant::now();
        // The same step: its Δt caps this one's, whose stable step is the same.
        if let Err(e) = one.step(info.dt) {
            failed.get_or_insert(e.to_string());
        }
        t1.push(start.elapsed());
        last = Instant::now();
    })
    .unwrap_or_else(|e| fail(&format!("the two-thread run failed: {e}")));
    if let Some(e) = failed {
        fail(&format!("the one-thread run failed: {e}"));
    }
    if one.particles().x != two.particles().x {
        fail("the one- and two-thread runs differ (they must agree bit for bit)");
    }
    let us = |d: &Duration| d.as_secs_f64() * 1e6;
    // The one-thread copy again, alone.
    let mut alone = Simulation::new(scene.setup.clone(), config).expect("a valid scene");
    alone.set_thread_pool(Some(pool(1)));
    let mut s_alone = Vec::with_capacity(t1.len());
    while alone.time() < t_end && s_alone.len() < t1.len() {
        let start = Instant::now();
        alone.step(t_end - alone.time()).unwrap_or_else(|e| fail(&format!("the one-thread run alone failed: {e}")));
        s_alone.push(us(&start.elapsed()));
    }
    let (mut s1, mut s2): (Vec<f64>, Vec<f64>) = (t1.iter().map(us).collect(), t2.iter().map(us).collect());
    let (sum1, sum2) = (s1.iter().sum::<f64>(), s2.iter().sum::<f64>());
    let mut ratio: Vec<f64> = s1.iter().zip(&s2).map(|(a, b)| a / b).collect();
    let (m1, m2) = (median(&mut s1), median(&mut s2));
    let steps = ratio.len();
    let mut sorted = ratio.clone();
    sorted.sort_by(f64::total_cmp);
    let q = |p: f64| sorted[((steps - 1) as f64 * p) as usize];
    println!(
        "{} {} N = {particles}: {} particles, {steps} steps; median step 1 thread {m1:.2} µs, 2 threads {m2:.2} µs; \
         speed-up: median of per-step ratios {:.3} (quartiles {:.3} / {:.3}), ratio of medians {:.3}, ratio of sums {:.3}; \
         one thread alone: median step {:.2} µs",
        kind.name(),
        solver.name(),
        two.particles().len(),
        median(&mut ratio),
        q(0.25),
        q(0.75),
        m1 / m2,
        sum1 / sum2,
        median(&mut s_alone)
    );
}
