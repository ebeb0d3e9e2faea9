//! Per-doStep overhead of the FMI layer against the bare solver, on the same steps.
//! A measurement, not a check: run it with
//!
//! ```text
//! cargo test --release --test fmi_overhead -- --ignored --nocapture
//! ```
//!
//! Both sides run 1000 steps of a tiny `sod` (one CFL substep per step, so the per-call
//! cost is not hidden behind physics): through `fmi2DoStep` (guard, copy of the run for
//! fmi2Discard, probe tracking at every substep, outputs) and through
//! `Simulation::advance_to` directly (best of 5 each; both with the default scheme); then the same for the default
//! `charge` scene (20 substeps per step: there the probe tracking at every substep shows).

use sphblast::config::SchemeConfig;
use sphblast::fmi::exports::*;
use sphblast::fmi::model_description::guid;
use sphblast::fmi::types::*;
use sphblast::fmi::variables::{Var, scene_value, vr_of};
use sphblast::scenes::{SceneKind, SceneParams};
use sphblast::simulation::Simulation;
use std::ffi::CString;
use std::time::Instant;

fn fmu_run(scene: SceneKind, particles: i32, stop: f64, steps: usize) -> (f64, u64) {
    let cb = fmi2CallbackFunctions::NONE;
    let g = CString::new(guid()).unwrap();
    let c = unsafe { fmi2Instantiate(c"bench".as_ptr(), FMI2_CO_SIMULATION, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null());
    unsafe {
        fmi2SetInteger(c, [vr_of(Var::Scene), vr_of(Var::Particles)].as_ptr(), 2, [scene_value(scene), particles].as_ptr());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, stop), FMI2_OK);
        fmi2EnterInitializationMode(c);
        assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK);
    }
    let h = stop / steps as f64;
    let vr = [vr_of(Var::TotalEnergy)];
    let mut v = [0.0];
    let t0 = Instant::now();
    for k in 0..steps {
        assert_eq!(unsafe { fmi2DoStep(c, k as f64 * h, h, 1) }, FMI2_OK);
        unsafe { fmi2GetReal(c, vr.as_ptr(), 1, v.as_mut_ptr()) };
    }
    let dt = t0.elapsed().as_secs_f64();
    let mut n = [0];
    unsafe { fmi2GetInteger(c, [vr_of(Var::StepCount)].as_ptr(), 1, n.as_mut_ptr()) };
    unsafe { fmi2FreeInstance(c) };
    (dt, n[0] as u64)
}

fn bare_run(scene: SceneKind, particles: usize, stop: f64, steps: usize) -> (f64, u64) {
    bare_run_probes(scene, particles, stop, steps, false)
}

/// The bare solver, optionally sampling 8 probes with `Simulation::interpolate` after every
/// substep (what the FMU's probe tracking costs by itself).
fn bare_run_probes(scene: SceneKind, particles: usize, stop: f64, steps: usize, probes: bool) -> (f64, u64) {
    let t_end = if scene == SceneKind::Charge { None } else { Some(stop) };
    let mut params = SceneParams { particles, t_end, ..Default::default() };
    if scene == SceneKind::Charge {
        params.t_end = Some(f64::MAX);
    }
    let s = sphblast::scenes::build(scene, &params).unwrap();
    let mut sim = Simulation::new(s.setup, SchemeConfig::default()).unwrap();
    if let Some(m) = s.charge_material {
        sim.deposit_energy(m, 1e8).unwrap();
    }
    let pool = std::sync::Arc::new(rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap());
    sim.set_thread_pool(Some(pool));
    let h = stop / steps as f64;
    let t0 = Instant::now();
    for k in 0..steps {
        if probes {
            sim.advance_to_with(k as f64 * h + h, &mut |s, _| {
                for j in 0..8 {
                    std::hint::black_box(s.interpolate(0.05 + (j as f64 + 0.5) * 0.1));
                }
            })
            .unwrap();
        } else {
            sim.advance_to(k as f64 * h + h).unwrap();
        }
        std::hint::black_box(sim.totals());
    }
    (t0.elapsed().as_secs_f64(), sim.stats().steps)
}

#[test]
#[ignore = "measurement; run with --ignored --nocapture"]
fn fmi_layer_overhead_per_do_step() {
    for (scene, particles, stop, steps) in
        [(SceneKind::Sod, 20, 0.1, 1000), (SceneKind::Sod, 400, 0.02, 1000), (SceneKind::Charge, 400, 1e-4, 200)]
    {
        // Best of 5 alternating runs (the machine is shared: minima are the stable figure).
        let (mut tf, mut tb, mut tp, mut nf, mut nb) = (f64::INFINITY, f64::INFINITY, f64::INFINITY, 0, 0);
        for _ in 0..5 {
            let (t, n) = fmu_run(scene, particles, stop, steps);
            (tf, nf) = (tf.min(t), n);
            let (t, n) = bare_run(scene, particles as usize, stop, steps);
            (tb, nb) = (tb.min(t), n);
            tp = tp.min(bare_run_probes(scene, particles as usize, stop, steps, true).0);
        }
        assert_eq!(nf, nb, "same substeps");
        println!(
            "{:>6} N={particles:>4}: {steps} doSteps, {nf} substeps: FMU {:.1} us/doStep, bare {:.1} us/step, overhead {:.1} us/doStep ({:+.1} %); bare + 8 interpolations per substep {:.1} us/step",
            scene.name(),
            tf / steps as f64 * 1e6,
            tb / steps as f64 * 1e6,
            (tf - tb) / steps as f64 * 1e6,
            (tf / tb - 1.0) * 100.0,
            tp / steps as f64 * 1e6
        );
    }
}
