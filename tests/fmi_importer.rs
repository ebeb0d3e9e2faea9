//! Load SphBlast.fmu through the `fmi` crate's importer (dlopen, like a real master):
//! pack the cdylib that `cargo test` built into a temporary .fmu with the same packaging
//! code as `cargo fmu` (fmu/src/pack.rs), then run two instances, save / restore /
//! serialize states, check the stop-time error and reset. The packaging itself is
//! byte-reproducible.

#[path = "../fmu/src/pack.rs"]
mod pack;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance, FmiStatus};
use sphblast::fmi::model_description::{MODEL_IDENTIFIER, model_description};
use sphblast::fmi::variables::{ProbeField, Var, scene_value, variables_markdown, vr_of};
use sphblast::scenes::SceneKind;
use std::path::PathBuf;

/// The cdylib of this build: `cargo test` leaves it in target/<profile>/deps/ (docs/fmi.md).
fn cdylib() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    for dir in [deps, deps.parent().unwrap()] {
        let p = dir.join("libsphblast.so");
        if p.is_file() {
            return p;
        }
    }
    panic!("libsphblast.so not found next to {}", exe.display());
}

fn packed_fmu() -> (tempfile_dir::Dir, PathBuf) {
    let so = std::fs::read(cdylib()).unwrap();
    let bytes = pack::fmu_bytes(&model_description(), &so, MODEL_IDENTIFIER, &variables_markdown()).unwrap();
    let again = pack::fmu_bytes(&model_description(), &so, MODEL_IDENTIFIER, &variables_markdown()).unwrap();
    assert_eq!(bytes, again, "packaging is byte-reproducible");
    let dir = tempfile_dir::Dir::new();
    let path = dir.0.join("SphBlast.fmu");
    std::fs::write(&path, bytes).unwrap();
    (dir, path)
}

/// A minimal temporary directory (no extra dev-dependency).
mod tempfile_dir {
    pub struct Dir(pub std::path::PathBuf);
    impl Dir {
        pub fn new() -> Dir {
            static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
            let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let p = std::env::temp_dir().join(format!("sphblast-fmi-test-{}-{n}", std::process::id()));
            std::fs::create_dir_all(&p).unwrap();
            Dir(p)
        }
    }
    impl Drop for Dir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

fn real(inst: &mut fmi::fmi2::instance::InstanceCS, var: Var) -> f64 {
    let mut v = [0.0];
    Common::get_real(inst, &[vr_of(var)], &mut v).unwrap();
    v[0]
}

fn outputs(inst: &mut fmi::fmi2::instance::InstanceCS) -> Vec<u64> {
    let vrs: Vec<u32> = (0..8)
        .flat_map(|k| [vr_of(Var::Probe(k, ProbeField::Pressure)), vr_of(Var::Probe(k, ProbeField::Impulse))])
        .chain([vr_of(Var::TotalEnergy)])
        .collect();
    let mut v = vec![0.0; vrs.len()];
    Common::get_real(inst, &vrs, &mut v).unwrap();
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn the_fmi_importer_runs_the_packaged_fmu() {
    let _ = env_logger::builder().is_test(true).try_init();
    let (_dir, path) = packed_fmu();
    let import: Fmi2Import = fmi::import::from_path(&path).expect("import");
    assert_eq!(import.model_description().guid, sphblast::fmi::model_description::guid());
    let mut a = import.instantiate_cs("a", false, true).expect("instantiate a");
    let mut b = import.instantiate_cs("b", false, true).expect("instantiate b");
    for inst in [&mut a, &mut b] {
        Common::set_integer(inst, &[vr_of(Var::Scene)], &[scene_value(SceneKind::Sod)]).unwrap();
        Common::set_integer(inst, &[vr_of(Var::Particles)], &[60]).unwrap();
        FmiInstance::enter_initialization_mode(inst, None, 0.0, Some(0.1)).unwrap();
        FmiInstance::exit_initialization_mode(inst).unwrap();
    }
    let h = 0.02;
    for k in 0..2 {
        a.do_step(k as f64 * h, h, true).unwrap();
        b.do_step(k as f64 * h, h, true).unwrap();
    }
    let st = a.get_fmu_state().unwrap();
    let bytes = a.serialize_fmu_state(&st).unwrap();
    for k in 2..5 {
        a.do_step(k as f64 * h, h, true).unwrap();
        b.do_step(k as f64 * h, h, true).unwrap();
    }
    let end = outputs(&mut a);
    assert_eq!(outputs(&mut b), end, "two instances in one process agree");
    assert!(real(&mut a, Var::Probe(3, ProbeField::PeakPressure)) > 0.1);
    // Past the stop time: an error.
    assert!(a.do_step(5.0 * h, h, true).is_err());
    // Restore into b from the serialized bytes and repeat the last three steps.
    let st_b = b.deserialize_fmu_state(&bytes).unwrap();
    b.set_fmu_state(&st_b).ok().expect("restore b");
    for k in 2..5 {
        b.do_step(k as f64 * h, h, true).unwrap();
    }
    assert_eq!(outputs(&mut b), end, "a serialized state continues bitwise identically");
    // Restore a (which is in the error state) from its own saved state.
    a.set_fmu_state(&st).ok().expect("restore a");
    for k in 2..5 {
        a.do_step(k as f64 * h, h, true).unwrap();
    }
    assert_eq!(outputs(&mut a), end);
    // Reset, and a second run gives the same result.
    Common::reset(&mut a).unwrap();
    Common::set_integer(&mut a, &[vr_of(Var::Scene)], &[scene_value(SceneKind::Sod)]).unwrap();
    Common::set_integer(&mut a, &[vr_of(Var::Particles)], &[60]).unwrap();
    FmiInstance::enter_initialization_mode(&mut a, None, 0.0, Some(0.1)).unwrap();
    FmiInstance::exit_initialization_mode(&mut a).unwrap();
    for k in 0..5 {
        a.do_step(k as f64 * h, h, true).unwrap();
    }
    assert_eq!(outputs(&mut a), end);
}
