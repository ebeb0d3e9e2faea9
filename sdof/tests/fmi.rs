//! The FMI layer in-process: the exported functions called as a master would, the logger's
//! messages, the state machine, FMU states, and `modelDescription.xml` (golden copy
//! `sdof/modelDescription.xml`, rewritten with `UPDATE_GOLDEN=1`, plus structural checks).

#![cfg(feature = "fmi")]

use sdof::fmi::*;
use sdof::model_description::{guid, model_description};
use sdof::variables::{Causality, VARIABLES};
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

static LOG: Mutex<Vec<(u32, String, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    _env: *mut c_void,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    fmt: fmi2String,
    arg: *const c_char,
) {
    let (cat, fmt, arg) = unsafe { (CStr::from_ptr(category), CStr::from_ptr(fmt), CStr::from_ptr(arg)) };
    assert_eq!(fmt.to_str().unwrap(), "%s");
    LOG.lock().unwrap().push((status, cat.to_string_lossy().into(), arg.to_string_lossy().into()));
}

type Fixed = unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);

fn callbacks() -> fmi2CallbackFunctions {
    // SAFETY: on the C ABIs we build for, a function with the fixed arguments can be called
    // through the variadic type with exactly those arguments ("%s" and one string).
    let l = unsafe {
        std::mem::transmute::<Fixed, unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>(logger)
    };
    fmi2CallbackFunctions {
        logger: Some(l),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

fn vr(name: &str) -> u32 {
    VARIABLES.iter().find(|v| v.name == name).unwrap().vr
}

/// An instance; the callbacks are copied by fmi2Instantiate.
struct Fmu(fmi2Component);

impl Fmu {
    fn new(name: &str) -> Fmu {
        let cb = callbacks();
        let n = CString::new(name).unwrap();
        let g = CString::new(guid()).unwrap();
        let c = unsafe { fmi2Instantiate(n.as_ptr(), 1, g.as_ptr(), c"file:///nowhere".as_ptr(), &cb, 0, 0) };
        assert!(!c.is_null());
        Fmu(c)
    }
    fn set(&self, name: &str, x: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.0, &vr(name), 1, &x) }
    }
    fn get(&self, name: &str) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.0, &vr(name), 1, &mut x) }, OK, "get {name}");
        x
    }
    fn init(&self) -> fmi2Status {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.0, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.0), OK);
            fmi2ExitInitializationMode(self.0)
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) };
    }
}

fn messages(name_part: &str) -> Vec<(u32, String, String)> {
    LOG.lock().unwrap().iter().filter(|m| m.2.contains(name_part)).cloned().collect()
}

#[test]
fn step_load_through_the_fmi_functions() {
    // Undamped elastic step load: x = F/K (1 - cos wt), F = A (p - p_amb).
    let f = Fmu::new("step");
    assert_eq!(f.set("area", 2.0), OK);
    assert_eq!(f.set("ambient_pressure", 1.0e5), OK);
    assert_eq!(f.set("yield_resistance", 1e9), OK);
    assert_eq!(f.init(), OK);
    assert_eq!(f.set("pressure", 1.1e5), OK);
    let (k, m) = (f.get("stiffness"), f.get("mass"));
    let xs = 2.0 * 1.0e4 / k;
    let w = (k / m).sqrt();
    let h = 1e-4;
    let mut worst: f64 = 0.0;
    for i in 0..2000 {
        assert_eq!(unsafe { fmi2DoStep(f.0, i as f64 * h, h, 1) }, OK);
        let t = (i + 1) as f64 * h;
        worst = worst.max((f.get("displacement") - xs * (1.0 - (w * t).cos())).abs() / xs);
    }
    println!("FMI step load: max |x - F/K (1 - cos wt)| / (F/K) = {worst:.2e}");
    assert!(worst < 1e-12);
    let e = f.get("external_work");
    let bal = (e - f.get("kinetic_energy") - f.get("strain_energy") - f.get("dissipated_energy")).abs() / e;
    assert!(bal < 1e-12, "{bal:e}");
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(f.0, 2, &mut t) }, OK);
    assert!((t - 0.2).abs() < 1e-12);
    assert_eq!(unsafe { fmi2Terminate(f.0) }, OK);
}

#[test]
fn bad_parameters_and_inputs_are_fmi2error_with_the_name_and_range() {
    for (name, bad, range) in [
        ("mass", 0.0, "> 0"),
        ("stiffness", -5.0, "> 0"),
        ("yield_resistance", 0.0, "> 0"),
        ("area", -1.0, "> 0"),
        ("damping", -1.0, ">= 0"),
        ("damping_ratio", -0.1, ">= 0"),
        ("pressure", f64::NAN, "finite"),
        ("ambient_pressure", f64::INFINITY, "finite"),
    ] {
        let f = Fmu::new(&format!("bad_{name}"));
        assert_eq!(f.set(name, bad), ERROR, "{name}");
        let m = messages(&format!("fmi2SetReal: {name} = {bad}"));
        assert!(m.len() == 1 && m[0].0 == ERROR && m[0].2.contains(range) && m[0].1 == "logStatusError", "{m:?}");
        // Sticky: nothing but reset / free until fmi2Reset.
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.0) }, ERROR);
        assert_eq!(unsafe { fmi2Reset(f.0) }, OK);
        assert_eq!(f.init(), OK);
    }
    // The combination is checked at fmi2ExitInitializationMode.
    let f = Fmu::new("bad_x0");
    assert_eq!(f.set("initial_displacement", 0.2), OK);
    assert_eq!(f.init(), ERROR);
    let m = messages("fmi2ExitInitializationMode: initial_displacement = 0.2 m is out of range");
    assert_eq!(m.len(), 1, "{m:?}");
    // Parameters are fixed after initialisation.
    let f = Fmu::new("fixed");
    assert_eq!(f.init(), OK);
    assert_eq!(f.set("mass", 5.0), ERROR);
    assert_eq!(messages("mass is a fixed parameter").len(), 1);
}

#[test]
fn state_machine_and_instantiate_refusals() {
    let cb = callbacks();
    let n = c"wrong";
    let c = unsafe { fmi2Instantiate(n.as_ptr(), 1, c"{00000000-0000-0000-0000-000000000000}".as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(c.is_null());
    assert_eq!(messages("does not match this binary").len(), 1);
    let g = CString::new(guid()).unwrap();
    let c = unsafe { fmi2Instantiate(c"me".as_ptr(), 0, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(!messages("Co-Simulation (fmi2CoSimulation = 1) only").is_empty());
    let f = Fmu::new("fsm");
    assert_eq!(unsafe { fmi2DoStep(f.0, 0.0, 1e-3, 1) }, ERROR);
    assert_eq!(messages("fmi2DoStep: not allowed in state Instantiated").len(), 1);
    assert_eq!(unsafe { fmi2Reset(f.0) }, OK);
    assert_eq!(f.init(), OK);
    // Round-off of the master's clock is accepted, a skipped interval is not.
    assert_eq!(unsafe { fmi2DoStep(f.0, 0.0, 0.1, 1) }, OK);
    assert_eq!(unsafe { fmi2DoStep(f.0, 0.1 + 1e-12, 0.1, 1) }, OK);
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(f.0, 2, &mut t) }, OK);
    assert_eq!(t, 0.1 + 1e-12 + 0.1);
    assert_eq!(unsafe { fmi2DoStep(f.0, 0.5, 1e-3, 1) }, ERROR);
    assert_eq!(messages("currentCommunicationPoint = 0.5 s is not the FMU's time").len(), 1);
    assert_eq!(unsafe { fmi2Reset(f.0) }, OK);
    assert_eq!(f.init(), OK);
    assert_eq!(unsafe { fmi2DoStep(f.0, 0.0, 0.0, 1) }, ERROR);
    assert_eq!(unsafe { fmi2Reset(f.0) }, OK);
    assert_eq!(f.init(), OK);
    let mut x = 0;
    assert_eq!(unsafe { fmi2GetInteger(f.0, std::ptr::null(), 0, &mut x) }, OK);
    assert_eq!(unsafe { fmi2GetInteger(f.0, &0, 1, &mut x) }, ERROR);
    assert_eq!(unsafe { fmi2GetReal(std::ptr::null_mut(), std::ptr::null(), 0, std::ptr::null_mut()) }, ERROR);
}

#[test]
fn fmu_states_restore_and_serialize_bit_for_bit() {
    let f = Fmu::new("states");
    assert_eq!(f.set("damping_ratio", 0.05), OK);
    assert_eq!(f.init(), OK);
    assert_eq!(f.set("pressure", 8.0e4), OK);
    for i in 0..50 {
        assert_eq!(unsafe { fmi2DoStep(f.0, i as f64 * 1e-3, 1e-3, 0) }, OK);
    }
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.0, &mut s) }, OK);
    let mut size = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(f.0, s, &mut size) }, OK);
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(f.0, s, bytes.as_mut_ptr(), size) }, OK);
    let run = |f: &Fmu, t0: usize| {
        for i in t0..t0 + 50 {
            assert_eq!(unsafe { fmi2DoStep(f.0, i as f64 * 1e-3, 1e-3, 0) }, OK);
        }
        VARIABLES.iter().filter(|v| v.causality == Causality::Output).map(|v| f.get(v.name).to_bits()).collect::<Vec<_>>()
    };
    let first = run(&f, 50);
    assert_eq!(unsafe { fmi2SetFMUstate(f.0, s) }, OK);
    assert_eq!(run(&f, 50), first);
    let g = Fmu::new("states2");
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(g.0, bytes.as_ptr(), size, &mut s2) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(g.0, s2) }, OK);
    assert_eq!(run(&g, 50), first);
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(g.0, bytes.as_ptr(), size - 1, &mut s2) }, ERROR);
    unsafe {
        assert_eq!(fmi2FreeFMUstate(f.0, &mut s), OK);
        assert_eq!(fmi2FreeFMUstate(g.0, &mut s2), OK);
    }
    assert!(s.is_null() && s2.is_null());
}

#[test]
fn model_description_matches_golden_and_the_fmi2_rules() {
    let xml = model_description();
    let golden = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription.xml");
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&golden, &xml).unwrap();
    }
    let committed = std::fs::read_to_string(&golden).unwrap_or_default();
    assert!(
        committed == xml,
        "sdof/modelDescription.xml differs from the table: UPDATE_GOLDEN=1 cargo test --manifest-path sdof/Cargo.toml"
    );
    assert!(xml.contains(&format!(r#"guid="{}""#, guid())));
    let mut vrs: Vec<u32> = VARIABLES.iter().map(|v| v.vr).collect();
    vrs.sort();
    vrs.dedup();
    assert_eq!(vrs.len(), VARIABLES.len(), "unique value references");
    for v in &VARIABLES {
        // FMI 2.0 table of causality / variability / initial: parameter fixed exact with a
        // start; input continuous with a start and no initial; output continuous calculated
        // with no start.
        match v.causality {
            Causality::Parameter | Causality::Input => assert!(v.start.is_some(), "{}", v.name),
            Causality::Output => assert!(v.start.is_none(), "{}", v.name),
        }
    }
    let outputs: Vec<usize> = VARIABLES.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect();
    let structure = &xml[xml.find("<ModelStructure>").unwrap()..];
    for i in &outputs {
        assert_eq!(structure.matches(&format!(r#"<Unknown index="{i}""#)).count(), 2, "index {i} in Outputs and InitialUnknowns");
    }
    assert_eq!(structure.matches("<Unknown ").count(), 2 * outputs.len());
    for name in [
        "pressure",
        "displacement",
        "velocity",
        "resistance",
        "max_displacement",
        "ductility",
        "kinetic_energy",
        "strain_energy",
        "dissipated_energy",
        "external_work",
    ] {
        assert!(xml.contains(&format!(r#"name="{name}""#)), "{name}");
    }
}

/// FMI 2.0, fmi2SetupExperiment: "If the environment tries to compute past stopTime the FMU
/// has to return fmi2Error." A step that ends on the stop time (within round-off of the
/// master's clock) is taken; one past it is an error that names both times; fmi2Reset
/// forgets the stop time.
#[test]
fn a_step_past_the_stop_time_is_an_error() {
    let f = Fmu::new("stop");
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.0, 0, 0.0, 0.0, 1, 1e-3), OK);
        assert_eq!(fmi2EnterInitializationMode(f.0), OK);
        assert_eq!(fmi2ExitInitializationMode(f.0), OK);
        let h = 1e-4;
        let mut t = 0.0;
        for _ in 0..10 {
            assert_eq!(fmi2DoStep(f.0, t, h, 1), OK);
            t += h; // accumulated: within round-off of 1e-3 after ten steps
        }
        assert_eq!(fmi2DoStep(f.0, t, h, 1), ERROR);
        let m = messages("goes past the stop time");
        assert!(m.iter().any(|m| m.0 == ERROR && m.2.contains("0.001")), "{m:?}");
        assert_eq!(fmi2Reset(f.0), OK);
        assert_eq!(f.init(), OK);
        assert_eq!(fmi2DoStep(f.0, 0.0, 5e-3, 1), OK, "no stop time after the reset");
    }
}
