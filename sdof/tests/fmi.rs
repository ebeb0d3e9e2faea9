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
        ("mass", 0.0, "[1e-6, 1e12] kg"),
        ("stiffness", -5.0, "[0.001, 1e15] N/m"),
        ("yield_resistance", 0.0, "[1e-6, 1e30] N"),
        ("area", -1.0, "[1e-6, 1e6] m2"),
        ("damping", -1.0, "[0, 1e15] N.s/m"),
        ("damping_ratio", -0.1, "[0, 100]"),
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

// ---------------------------------------------------------------------------------------
// The audit's defects: bounded work per step, physical ranges, finite outputs, unknown log
// categories, the stop time, and the integrity of serialized states.
// ---------------------------------------------------------------------------------------

impl Fmu {
    /// Initialise with the given parameters (each set must return fmi2OK) and stop time.
    fn init_with(&self, params: &[(&str, f64)], stop: Option<f64>) -> fmi2Status {
        for (n, x) in params {
            assert_eq!(self.set(n, *x), OK, "{n} = {x}");
        }
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.0, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0)), OK);
            assert_eq!(fmi2EnterInitializationMode(self.0), OK);
            fmi2ExitInitializationMode(self.0)
        }
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.0, t, h, 1) }
    }
    fn outputs(&self) -> Vec<f64> {
        VARIABLES.iter().filter(|v| v.causality == Causality::Output).map(|v| self.get(v.name)).collect()
    }
    fn last_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi2GetRealStatus(self.0, 2, &mut t) }, OK);
        t
    }
    fn serialize(&self) -> Vec<u8> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0;
        unsafe {
            assert_eq!(fmi2GetFMUstate(self.0, &mut s), OK);
            assert_eq!(fmi2SerializedFMUstateSize(self.0, s, &mut size), OK);
            let mut b = vec![0u8; size];
            assert_eq!(fmi2SerializeFMUstate(self.0, s, b.as_mut_ptr() as *mut c_char, size), OK);
            assert_eq!(fmi2FreeFMUstate(self.0, &mut s), OK);
            b
        }
    }
    /// fmi2DeSerializeFMUstate of `b`, then fmi2SetFMUstate when accepted.
    fn deserialize(&self, b: &[u8]) -> fmi2Status {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        unsafe {
            let r = fmi2DeSerializeFMUstate(self.0, b.as_ptr() as *const c_char, b.len(), &mut s);
            if r == OK {
                assert_eq!(fmi2SetFMUstate(self.0, s), OK);
                assert_eq!(fmi2FreeFMUstate(self.0, &mut s), OK);
            }
            r
        }
    }
}

/// D1: a step is bounded work. Whatever the parameters (in range) and the step size, fmi2DoStep
/// returns: a step that needs more than the cap of pieces (250 000: quarter periods, quadrature
/// pieces, phases) is fmi2Discard with a message naming the cause, the counts and the rates,
/// and the state is unchanged. Before the cap these steps ran for seconds to forever.
#[test]
fn a_step_needing_too_many_pieces_is_discarded_naming_the_cause() {
    for (name, params, pressure, h, cause) in [
        // The defaults (T = 62.8 ms) over h = 1e6 s: 6.4e7 quarter periods, under a load that
        // turns the velocity every half period (a bisection per turning point).
        ("h1e6", vec![], 2.0e4, 1e6, "quarter period(s) pi / (2 omega_d) = 0.015707963267948967 s"),
        // In range, but omega = 3.2e10 rad/s: 2e7 quarter periods in 1 ms.
        ("stiff", vec![("mass", 1e-6), ("stiffness", 1e15)], 1e3, 1e-3, "quarter period(s)"),
        // In range, but C / M = 1e21 1/s: 1e18 quadrature pieces, refused before the first.
        ("viscous", vec![("mass", 1e-6), ("damping", 1e15)], 1e3, 1e-3, "quadrature piece(s) of the damping work"),
        // zeta = 100 at the defaults over 1e4 s: 2e8 quadrature pieces.
        ("zeta100", vec![("damping_ratio", 100.0)], 1e3, 1e4, "quadrature piece(s) of the damping work"),
    ] {
        let f = Fmu::new(&format!("work_{name}"));
        assert_eq!(f.init_with(&params, None), OK, "{name}");
        assert_eq!(f.set("pressure", pressure), OK);
        let before = f.outputs();
        assert_eq!(f.step(0.0, h), DISCARD, "{name}");
        let m: Vec<_> =
            messages(&format!("fmi2DoStep: t = 0 s: the step of {} s needs more than the 250000 pieces", sdof::variables::num(h)))
                .into_iter()
                .filter(|m| m.2.contains(cause))
                .collect();
        assert_eq!(m.len(), 1, "{name}: {m:?}");
        let (status, cat, msg) = &m[0];
        assert!(*status == DISCARD && cat == "logStatusDiscard", "{m:?}");
        assert!(msg.contains(cause) && msg.contains("omega = ") && msg.contains("take communication steps of at most about"), "{msg}");
        // The counts add up to the cap (or the quadrature pieces were refused up front).
        let n: Vec<u64> = ["phase(s)", "quarter-period piece(s)", "quadrature piece(s),"]
            .iter()
            .map(|k| {
                let i = msg.find(k).unwrap();
                msg[..i].trim_end().rsplit(' ').next().unwrap().trim_start_matches('(').parse().unwrap()
            })
            .collect();
        assert!(n.iter().sum::<u64>() <= 250_000, "{name}: {n:?}");
        // Unchanged: time, outputs; StepFailed: no further step, but the state can be read.
        assert_eq!(f.last_time(), 0.0);
        assert_eq!(f.outputs().iter().map(|x| x.to_bits()).collect::<Vec<_>>(), before.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
        assert_eq!(f.step(0.0, 1e-4), ERROR);
    }
    // A long step that fits (63 662 quarter periods) is taken.
    let f = Fmu::new("work_long_ok");
    assert_eq!(f.init_with(&[], None), OK);
    assert_eq!(f.set("pressure", 2.0e4), OK);
    assert_eq!(f.step(0.0, 1e3), OK);
    assert_eq!(f.last_time(), 1e3);
}

/// D1 / D10: the audit's hanging values are outside the documented physical ranges and refused
/// at fmi2SetReal; every range bound is accepted and the next double beyond it is refused;
/// modelDescription.xml states the same ranges as min / max.
#[test]
fn parameters_outside_the_physical_ranges_are_refused_at_set_time() {
    for (name, bad) in [
        ("mass", 1e-300),
        ("stiffness", 1e300),
        ("damping", 1e300),
        ("damping_ratio", 1e300),
        ("damping_ratio", 1e8),
        ("stiffness", 1e308),
        ("yield_resistance", 5e-324),
        ("area", 1e300),
    ] {
        let f = Fmu::new(&format!("range_{name}_{bad:e}"));
        assert_eq!(f.set(name, bad), ERROR, "{name} = {bad}");
        let m = messages(&format!("fmi2SetReal: {name} = {} ", sdof::variables::num(bad)));
        assert!(m.iter().any(|m| m.0 == ERROR && m.2.contains("is out of range: it must lie in [")), "{m:?}");
    }
    let xml = model_description();
    for v in VARIABLES.iter().filter(|v| v.causality == Causality::Parameter) {
        let Some((lo, hi)) = v.range else { continue };
        let f = Fmu::new(&format!("bounds_{}", v.name));
        assert_eq!(f.set(v.name, lo), OK, "{} = {lo}", v.name);
        assert_eq!(f.set(v.name, hi), OK, "{} = {hi}", v.name);
        assert_eq!(f.set(v.name, lo.next_down()), ERROR, "{}", v.name);
        assert_eq!(unsafe { fmi2Reset(f.0) }, OK);
        assert_eq!(f.set(v.name, hi.next_up()), ERROR, "{}", v.name);
        let decl = &xml[xml.find(&format!(r#"name="{}""#, v.name)).unwrap()..];
        let real = &decl[decl.find("<Real").unwrap()..decl.find("/>").unwrap()];
        let attr = |a: &str| -> f64 {
            let i = real.find(&format!(r#" {a}=""#)).unwrap_or_else(|| panic!("{}: no {a} in {real}", v.name)) + a.len() + 3;
            real[i..i + real[i..].find('"').unwrap()].parse().unwrap()
        };
        assert_eq!((attr("min"), attr("max")), (lo, hi), "{}", v.name);
    }
    // Positive minima where the model needs > 0 (audit D10).
    for name in ["mass", "stiffness", "yield_resistance", "area"] {
        let (lo, _) = VARIABLES.iter().find(|v| v.name == name).unwrap().range.unwrap();
        assert!(lo > 0.0, "{name}");
    }
    // The defaults and the extreme corners of the ranges initialise with finite outputs.
    let f = Fmu::new("corner_defaults");
    assert_eq!(f.init_with(&[], None), OK);
    for (i, corner) in [
        [("mass", 1e-6), ("stiffness", 1e15), ("yield_resistance", 1e-6), ("damping", 1e15), ("area", 1e6)],
        [("mass", 1e12), ("stiffness", 1e-3), ("yield_resistance", 1e30), ("damping_ratio", 100.0), ("area", 1e-6)],
    ]
    .iter()
    .enumerate()
    {
        let f = Fmu::new(&format!("corner_{i}"));
        assert_eq!(f.init_with(corner, None), OK, "{corner:?}");
        assert!(f.outputs().iter().all(|x| x.is_finite()));
    }
}

/// D2: the outputs are finite after fmi2ExitInitializationMode (else fmi2Error) and after each
/// fmi2DoStep (else fmi2Discard, state unchanged), with a message naming the output.
#[test]
fn non_finite_outputs_are_refused_at_initialisation_and_discarded_at_a_step() {
    // M v0^2 / 2 overflows: kinetic_energy = inf.
    let f = Fmu::new("inf_ke");
    assert_eq!(f.init_with(&[("initial_velocity", 1e300)], None), ERROR);
    let m = messages("fmi2ExitInitializationMode: the initial kinetic_energy = inf J is not finite");
    assert!(m.len() == 1 && m[0].0 == ERROR && m[0].2.contains("initial_velocity = 1e300 m/s"), "{m:?}");
    assert_eq!(unsafe { fmi2DoStep(f.0, 0.0, 1e-3, 1) }, ERROR, "the instance is in the error state");
    // In range: x_e = 1e-21 m; a plastic run to x = 5e287 m gives ductility = inf while x, v,
    // the energies and the external work are finite.
    let f = Fmu::new("inf_mu");
    assert_eq!(f.init_with(&[("mass", 1e12), ("stiffness", 1e15), ("yield_resistance", 1e-6)], None), OK);
    assert_eq!(f.set("pressure", 1e20), OK);
    let before = f.outputs();
    assert_eq!(f.step(0.0, 1e140), DISCARD);
    let m = messages("is not finite: ductility = inf (x = 5e287 m");
    assert!(m.len() == 1 && m[0].0 == DISCARD && m[0].2.starts_with("fmi2DoStep: t = 0 s: the result of the step of 1e140 s"), "{m:?}");
    assert_eq!(f.last_time(), 0.0);
    assert_eq!(f.outputs(), before);
    assert!(before.iter().all(|x| x.is_finite()));
}

/// D4: an undeclared category is ignored with fmi2Warning and a message naming it, whatever
/// the logging switch; the declared ones in the same call take effect; the instance lives on.
#[test]
fn an_unknown_log_category_is_a_warning_and_the_instance_lives_on() {
    let f = Fmu::new("cats");
    for (on, cat) in [(1, c"bogusCategoryOn"), (0, c"bogusCategoryOff")] {
        let cats = [c"logEvents".as_ptr(), cat.as_ptr()];
        assert_eq!(unsafe { fmi2SetDebugLogging(f.0, on, 2, cats.as_ptr()) }, WARNING);
        let m = messages(&format!("fmi2SetDebugLogging: unknown log categories [{:?}] ignored", cat.to_str().unwrap()));
        assert!(m.len() == 1 && m[0].0 == WARNING && m[0].1 == "logStatusWarning" && m[0].2.contains("logEvents"), "{m:?}");
    }
    // The declared ones: logStatusWarning itself is a category now.
    let cats = [c"logEvents".as_ptr(), c"logStatusWarning".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(f.0, 1, 2, cats.as_ptr()) }, OK);
    assert_eq!(f.init_with(&[("mass", 123.0)], None), OK);
    assert!(!messages("fmi2ExitInitializationMode: omega = 90.").is_empty(), "logEvents is on");
    assert_eq!(f.step(0.0, 1e-3), OK);
    // A NULL category name is still a contract violation.
    let cats = [std::ptr::null()];
    assert_eq!(unsafe { fmi2SetDebugLogging(f.0, 1, 1, cats.as_ptr()) }, ERROR);
}

/// D5: with a stop time, a step may end after it only by round-off: t + h - stop <=
/// 1e-12 max(|stop|, |t + h|) + 1e-300; beyond, fmi2Error naming t, h and the stop time.
#[test]
fn the_stop_time_allows_only_round_off() {
    for (stop, h, want) in [
        (1e-3, 1e-3, OK),
        (1e-3, 1e-3 * (1.0 + 5e-13), OK),
        (1e-3, 1e-3 * (1.0 + 2e-12), ERROR),
        (1e-3, 1e-3 * (1.0 + 1e-9), ERROR),
        (1e-3, 1e-3 * (1.0 + 1e-7), ERROR),
        (1e6, 1e6 * (1.0 + 5e-13), OK),
        (1e6, 1e6 * (1.0 + 2e-12), ERROR),
        (0.0, 1e-9, ERROR),
    ] {
        let f = Fmu::new("stop_round_off");
        // A soft structure (T = 1.2 h at K = 1e-3 N/m, M = 1 kg) so that h = 1e6 s fits in a step.
        assert_eq!(f.init_with(&[("mass", 1.0), ("stiffness", 1e-3)], Some(stop)), OK);
        assert_eq!(f.step(0.0, h), want, "stop {stop}, h {h}");
        if want == ERROR {
            let m =
                messages(&format!("fmi2DoStep: the step from t = 0 s with h = {h} s ends at {h} s and goes past the stop time {stop} s"));
            assert!(m.len() == 1 && m[0].0 == ERROR, "{m:?}");
        }
    }
    // A master's accumulated clock: 1000 steps of 1e-6 to the stop time 1e-3 (round-off 1e-16).
    let f = Fmu::new("stop_sum");
    assert_eq!(f.init_with(&[], Some(1e-3)), OK);
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(f.step(t, 1e-6), OK, "t = {t}");
        t += 1e-6;
    }
}

/// The FNV-1a 64 of the bytes (written out here independently of the crate).
fn fnv1a(b: &[u8]) -> u64 {
    b.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &x| (h ^ x as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

/// A serialized state of a run that yielded, with damping.
fn yielded_state() -> Vec<u8> {
    let f = Fmu::new("state_src");
    assert_eq!(f.init_with(&[("damping_ratio", 0.05)], None), OK);
    assert_eq!(f.set("pressure", 8.0e4), OK);
    for i in 0..30 {
        assert_eq!(f.step(i as f64 * 1e-3, 1e-3), OK);
    }
    assert!(f.get("ductility") > 1.0);
    f.serialize()
}

/// D8: every single-bit change of a serialized state is refused with fmi2Error (FNV-1a 64
/// checksum over the payload, 184 bytes: tag, 21 f64, checksum), and the instance is usable
/// after fmi2Reset.
#[test]
fn a_serialized_state_with_any_flipped_bit_is_refused() {
    let b = yielded_state();
    assert_eq!(b.len(), 184);
    assert_eq!(u64::from_le_bytes(b[176..].try_into().unwrap()), fnv1a(&b[..176]), "the checksum is FNV-1a 64 of the payload");
    let f = Fmu::new("flips");
    assert_eq!(f.deserialize(&b), OK);
    let mut refused = 0;
    for bit in 0..b.len() * 8 {
        let mut c = b.clone();
        c[bit / 8] ^= 1 << (bit % 8);
        let r = f.deserialize(&c);
        refused += (r == ERROR) as usize;
        assert_eq!(r, ERROR, "bit {bit}");
        assert_eq!(unsafe { fmi2Reset(f.0) }, OK);
    }
    assert_eq!(refused, 184 * 8);
    assert!(!messages("fmi2DeSerializeFMUstate: the serialized state is corrupted: its checksum is 0x").is_empty());
    assert_eq!(f.deserialize(&b), OK);
    assert_eq!(f.step(0.03, 1e-3), OK);
}

/// D8: a well-formed (re-checksummed) state with values fmi2SetReal would refuse, or a state
/// that is not finite, is refused with fmi2Error naming the value.
#[test]
fn a_serialized_state_with_bad_values_is_refused_naming_them() {
    let b = yielded_state();
    // Field k (0 fsm, 1 mass, 2 stiffness, ... 10 pressure, 11 start time, 12 time, 13 x_p,
    // 14 u, 15 v, 16 regime, 17 max |x|, ...) at byte 8 + 8 k.
    for (k, x, says) in [
        (1, -1.0, "mass = -1 kg is out of range"),
        (1, f64::NAN, "mass = NaN kg is out of range: it must be finite"),
        (2, 0.0, "stiffness = 0 N/m is out of range"),
        (5, -5.0e4, "yield_resistance = -5e4 N is out of range"),
        (3, 1e300, "damping = 1e300 N.s/m is out of range"),
        (10, f64::INFINITY, "pressure = inf Pa is out of range"),
        (8, 1.0, "initial_displacement = 1 m is out of range"),
        (11, f64::NAN, "start time = NaN s is not finite"),
        (15, f64::NAN, "the state is not finite: velocity = NaN"),
        (17, f64::INFINITY, "the state is not finite: max_abs = inf"),
        (14, 1.0, "the elastic deformation u = 1 m is beyond the yield displacement"),
        (16, 0.5, "regime = 0.5: it must be -1, 0 or 1"),
        (16, 2.0, "regime = 2: it must be -1, 0 or 1"),
        (0, 64.0, "bad state-machine state"),
    ] {
        let mut c = b.clone();
        c[8 + 8 * k..16 + 8 * k].copy_from_slice(&x.to_le_bytes());
        let sum = fnv1a(&c[..176]);
        c[176..].copy_from_slice(&sum.to_le_bytes());
        let f = Fmu::new("bad_state");
        assert_eq!(f.deserialize(&c), ERROR, "field {k} = {x}");
        let m = messages(says);
        assert!(m.iter().any(|m| m.0 == ERROR && m.2.starts_with("fmi2DeSerializeFMUstate: ")), "{says}: {m:?}");
    }
}

/// D8: the validation accepts every state the FMU produces: after each of 400 random steps
/// (yielding both ways, damping) and in every state-machine state, a serialized state
/// deserializes in another instance and continues bit for bit.
#[test]
fn serialized_states_of_random_runs_are_accepted_and_continue_bit_for_bit() {
    let mut seed = 7u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let f = Fmu::new("rand_src");
    let g = Fmu::new("rand_dst");
    // Instantiated and InitializationMode states (parameters not yet combined), and an error state.
    assert_eq!(f.set("initial_displacement", 0.04), OK);
    assert_eq!(g.deserialize(&f.serialize()), OK);
    let e = Fmu::new("rand_err");
    assert_eq!(e.init_with(&[("initial_displacement", 0.2)], None), ERROR);
    assert_eq!(g.deserialize(&e.serialize()), OK);
    assert_eq!(f.init_with(&[("damping_ratio", 0.03), ("initial_velocity", -0.5)], None), OK);
    let mut t = 0.0;
    for i in 0..400 {
        let h = 10f64.powf(-5.0 + 3.0 * rnd());
        let p = (rnd() - 0.5) * 4.0 * 5.0e4;
        assert_eq!(f.set("pressure", p), OK);
        assert_eq!(f.step(t, h), OK);
        t += h;
        let b = f.serialize();
        assert_eq!(g.deserialize(&b), OK, "step {i}");
        assert_eq!(
            g.outputs().iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            f.outputs().iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        if i % 50 == 0 {
            assert_eq!(g.set("pressure", 3.0e4), OK);
            assert_eq!(f.set("pressure", 3.0e4), OK);
            assert_eq!(g.step(t, 1e-3), OK);
            assert_eq!(f.step(t, 1e-3), OK);
            t += 1e-3;
            assert_eq!(g.outputs(), f.outputs());
        }
    }
    assert!(f.get("ductility") > 1.0 && f.get("plastic_displacement") != 0.0);
    assert_eq!(unsafe { fmi2Terminate(f.0) }, OK);
    assert_eq!(g.deserialize(&f.serialize()), OK, "Terminated");
}
