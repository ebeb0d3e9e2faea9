//! In-process tests of the exported C functions (called directly, as a master would).

#![allow(non_upper_case_globals)]

use super::exports::*;
use super::instance::{Fsm, Func, INSTANCE_MAGIC, Instance, file_uri_to_path};
use super::model_description::guid;
use super::types::*;
use super::variables::{self, ProbeField, Var, vr_of};
use crate::config::SchemeConfig;
use crate::riemann::RiemannSolverKind;
use crate::scenes::{SceneKind, SceneParams};
use crate::simulation::Simulation;
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

// --- compile-time signature check against the official headers (via fmi-sys) ---------

#[allow(dead_code)]
mod signatures {
    use super::*;
    use fmi_sys::fmi2 as sys;
    const _: sys::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    const _: sys::fmi2GetVersionTYPE = Some(fmi2GetVersion);
    const _: sys::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    const _: sys::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    const _: sys::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    const _: sys::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    const _: sys::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    const _: sys::fmi2TerminateTYPE = Some(fmi2Terminate);
    const _: sys::fmi2ResetTYPE = Some(fmi2Reset);
    const _: sys::fmi2GetRealTYPE = Some(fmi2GetReal);
    const _: sys::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    const _: sys::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    const _: sys::fmi2GetStringTYPE = Some(fmi2GetString);
    const _: sys::fmi2SetRealTYPE = Some(fmi2SetReal);
    const _: sys::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    const _: sys::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    const _: sys::fmi2SetStringTYPE = Some(fmi2SetString);
    const _: sys::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    const _: sys::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    const _: sys::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    const _: sys::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    const _: sys::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    const _: sys::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    const _: sys::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    const _: sys::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    const _: sys::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    const _: sys::fmi2DoStepTYPE = Some(fmi2DoStep);
    const _: sys::fmi2CancelStepTYPE = Some(fmi2CancelStep);
    const _: sys::fmi2GetStatusTYPE = Some(fmi2GetStatus);
    const _: sys::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    const _: sys::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    const _: sys::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    const _: sys::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
    const _: sys::fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);
    const _: sys::fmi2EnterContinuousTimeModeTYPE = Some(fmi2EnterContinuousTimeMode);
    const _: sys::fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);
    const _: sys::fmi2SetTimeTYPE = Some(fmi2SetTime);
    const _: sys::fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);
    const _: sys::fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);
    const _: sys::fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);
    const _: sys::fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);
    const _: sys::fmi2GetNominalsOfContinuousStatesTYPE = Some(fmi2GetNominalsOfContinuousStates);
    // The two functions taking structs fail nominally against our own structs: compare
    // the layouts instead (docs/fmi.md §1.1).
    const _: () = assert!(std::mem::size_of::<fmi2CallbackFunctions>() == std::mem::size_of::<sys::fmi2CallbackFunctions>());
    const _: () = assert!(std::mem::size_of::<fmi2EventInfo>() == std::mem::size_of::<sys::fmi2EventInfo>());
    const _: () = assert!(std::mem::align_of::<fmi2EventInfo>() == std::mem::align_of::<sys::fmi2EventInfo>());
    // Our instantiate / new-discrete-states, with the struct types swapped for the headers'.
    const _: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component = fmi2Instantiate;
    const _: unsafe extern "C" fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status = fmi2NewDiscreteStates;
    const _: () = assert!(super::FMI2_CO_SIMULATION == sys::fmi2Type_fmi2CoSimulation);
    const _: () = assert!(super::FMI2_DISCARD == sys::fmi2Status_fmi2Discard);
    const _: () = assert!(super::FMI2_LAST_SUCCESSFUL_TIME == sys::fmi2StatusKind_fmi2LastSuccessfulTime);
    const _: () = assert!(super::FMI2_TERMINATED == sys::fmi2StatusKind_fmi2Terminated);
}

// --- a test master ---------------------------------------------------------------------

/// What the test logger collects; `reenter` makes it call back into the instance.
#[derive(Default, Debug)]
pub(crate) struct Env {
    pub log: Mutex<Vec<(fmi2Status, String, String)>>,
    pub reenter: Mutex<Option<(usize, fmi2Status)>>,
}

unsafe extern "C" fn test_logger(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    fmt: fmi2String,
    arg: *const c_char,
) {
    let env = unsafe { &*(env as *const Env) };
    assert_eq!(unsafe { CStr::from_ptr(fmt) }, c"%s", "the logger must be called with \"%s\"");
    let msg = unsafe { CStr::from_ptr(arg) }.to_string_lossy().into_owned();
    let cat = unsafe { CStr::from_ptr(category) }.to_string_lossy().into_owned();
    env.log.lock().unwrap().push((status, cat, msg));
    // Take the request out first: the refused inner call logs too (re-entering this logger).
    let req = env.reenter.lock().unwrap().take();
    if let Some((c, 99)) = req {
        let vr = [vr_of(Var::TotalMass)];
        let mut v = [0.0];
        let s = unsafe { fmi2GetReal(c as fmi2Component, vr.as_ptr(), 1, v.as_mut_ptr()) };
        *env.reenter.lock().unwrap() = Some((c, s));
    } else if let Some(r) = req {
        *env.reenter.lock().unwrap() = Some(r);
    }
}

fn callbacks(env: &Env) -> fmi2CallbackFunctions {
    // A Rust test logger cannot be C-variadic; with the fixed (fmt, arg) signature it is
    // called correctly on x86_64 SysV, which is all this test needs (docs/fmi.md §6).
    type Fixed = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);
    let f: Fixed = test_logger;
    fmi2CallbackFunctions {
        logger: Some(unsafe {
            std::mem::transmute::<Fixed, unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>(
                f,
            )
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: env as *const Env as *mut c_void,
    }
}

pub(crate) struct Fmu {
    pub c: fmi2Component,
    pub env: Box<Env>,
}

unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(name: &str) -> Fmu {
        Self::try_new(name, guid()).expect("instantiate")
    }

    pub fn try_new(name: &str, g: &str) -> Result<Fmu, Box<Env>> {
        let env = Box::<Env>::default();
        let cb = callbacks(&env);
        let n = CString::new(name).unwrap();
        let g = CString::new(g).unwrap();
        let c = unsafe { fmi2Instantiate(n.as_ptr(), FMI2_CO_SIMULATION, g.as_ptr(), c"file:///tmp/res%20dir".as_ptr(), &cb, 0, 1) };
        if c.is_null() { Err(env) } else { Ok(Fmu { c, env }) }
    }

    pub fn set_real(&self, var: Var, x: f64) -> fmi2Status {
        let vr = [vr_of(var)];
        unsafe { fmi2SetReal(self.c, vr.as_ptr(), 1, [x].as_ptr()) }
    }
    pub fn set_int(&self, var: Var, x: i32) -> fmi2Status {
        let vr = [vr_of(var)];
        unsafe { fmi2SetInteger(self.c, vr.as_ptr(), 1, [x].as_ptr()) }
    }
    pub fn real(&self, var: Var) -> f64 {
        let vr = [vr_of(var)];
        let mut v = [f64::NAN];
        assert_eq!(unsafe { fmi2GetReal(self.c, vr.as_ptr(), 1, v.as_mut_ptr()) }, FMI2_OK, "get {var:?}: {:?}", self.messages());
        v[0]
    }
    pub fn int(&self, var: Var) -> i32 {
        let vr = [vr_of(var)];
        let mut v = [i32::MIN];
        assert_eq!(unsafe { fmi2GetInteger(self.c, vr.as_ptr(), 1, v.as_mut_ptr()) }, FMI2_OK);
        v[0]
    }
    /// All Real outputs, as bits.
    pub fn outputs(&self) -> Vec<u64> {
        let vrs: Vec<u32> = variables::variables()
            .iter()
            .filter(|d| d.causality == variables::Causality::Output && d.kind.base() == variables::BaseType::Real)
            .map(|d| d.vr)
            .collect();
        let mut v = vec![0.0; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) }, FMI2_OK);
        let mut bits: Vec<u64> = v.iter().map(|x| x.to_bits()).collect();
        bits.push(self.int(Var::StepCount) as u64);
        bits
    }
    pub fn setup(&self, t0: f64, stop: Option<f64>) -> fmi2Status {
        unsafe { fmi2SetupExperiment(self.c, 0, 0.0, t0, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }
    pub fn init(&self, t0: f64, stop: Option<f64>) {
        assert_eq!(self.init_status(t0, stop), FMI2_OK, "{:?}", self.messages());
    }
    /// Set up and enter initialisation; the status of fmi2ExitInitializationMode.
    pub fn init_status(&self, t0: f64, stop: Option<f64>) -> fmi2Status {
        assert_eq!(self.setup(t0, stop), FMI2_OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, FMI2_OK);
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    /// The messages logged with status fmi2Warning in the category logStatusWarning.
    pub fn warnings(&self) -> Vec<String> {
        self.env
            .log
            .lock()
            .unwrap()
            .iter()
            .filter(|(s, c, _)| *s == FMI2_WARNING && c == "logStatusWarning")
            .map(|(_, _, m)| m.clone())
            .collect()
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn fsm(&self) -> Fsm {
        let inst = unsafe { &*(self.c as *const Instance) };
        unsafe { (*inst.body.get()).core.fsm }
    }
    pub fn messages(&self) -> Vec<String> {
        self.env.log.lock().unwrap().iter().map(|(_, _, m)| m.clone()).collect()
    }
    pub fn last_error(&self) -> String {
        self.env.log.lock().unwrap().iter().rev().find(|(s, _, _)| *s >= FMI2_ERROR).map(|(_, _, m)| m.clone()).unwrap_or_default()
    }
}

impl Fmu {
    /// fmi2FreeInstance, keeping the environment (and so the log) for inspection.
    pub fn free(self) -> Box<Env> {
        let me = std::mem::ManuallyDrop::new(self);
        unsafe { fmi2FreeInstance(me.c) };
        // SAFETY: `me` is never used or dropped again; the Box is moved out exactly once.
        unsafe { std::ptr::read(&me.env) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// A small, fast sod run.
fn sod(f: &Fmu, particles: i32) {
    assert_eq!(f.set_int(Var::Scene, variables::scene_value(SceneKind::Sod)), FMI2_OK);
    assert_eq!(f.set_int(Var::Particles, particles), FMI2_OK);
    assert_eq!(f.set_int(Var::RiemannSolver, variables::solver_value(RiemannSolverKind::Hll)), FMI2_OK);
}

fn small_charge(f: &Fmu) {
    assert_eq!(f.set_int(Var::Particles, 100), FMI2_OK);
    assert_eq!(f.set_real(Var::TubeLength, 1.0), FMI2_OK);
}

// --- tests -------------------------------------------------------------------------------

#[test]
fn platform_and_version() {
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }, c"default");
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }, c"2.0");
}

#[test]
fn instantiate_refuses_wrong_guid_type_and_name() {
    let env = Fmu::try_new("a", "{00000000-0000-0000-0000-000000000000}").err().expect("wrong GUID refused");
    let log = env.log.lock().unwrap();
    assert!(log.iter().any(|(s, _, m)| *s == FMI2_ERROR && m.contains("wrong GUID") && m.contains(guid())), "{log:?}");
    drop(log);
    let env = Box::<Env>::default();
    let cb = callbacks(&env);
    let g = CString::new(guid()).unwrap();
    let c = unsafe { fmi2Instantiate(c"me".as_ptr(), FMI2_MODEL_EXCHANGE, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(c.is_null());
    let c = unsafe { fmi2Instantiate(c"".as_ptr(), FMI2_CO_SIMULATION, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(c.is_null());
    let c = unsafe { fmi2Instantiate(std::ptr::null(), FMI2_CO_SIMULATION, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(c.is_null());
    let c = unsafe { fmi2Instantiate(c"x".as_ptr(), FMI2_CO_SIMULATION, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) };
    assert!(c.is_null());
    let log = env.log.lock().unwrap();
    assert!(log.iter().any(|(_, _, m)| m.contains("Co-Simulation only")));
    assert!(log.iter().any(|(_, _, m)| m.contains("instanceName is empty")));
    assert!(log.iter().any(|(_, _, m)| m.contains("instanceName is NULL")));
}

#[test]
fn null_and_foreign_pointers_are_refused() {
    let vr = [0u32];
    let mut v = [0.0];
    assert_eq!(unsafe { fmi2GetReal(std::ptr::null_mut(), vr.as_ptr(), 1, v.as_mut_ptr()) }, FMI2_ERROR);
    assert_eq!(unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1.0, 1) }, FMI2_ERROR);
    let mut foreign = [0u64; 64];
    let p = foreign.as_mut_ptr() as fmi2Component;
    assert_eq!(unsafe { fmi2Reset(p) }, FMI2_ERROR);
    assert_eq!(unsafe { fmi2DoStep(p, 0.0, 1.0, 1) }, FMI2_ERROR);
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
    unsafe { fmi2FreeInstance(p) };
    foreign[0] = 1;
    assert_ne!(foreign[0], INSTANCE_MAGIC);
}

#[test]
fn call_order_is_enforced_and_error_is_sticky_until_reset() {
    let f = Fmu::new("order");
    sod(&f, 50);
    // DoStep before initialisation.
    assert_eq!(f.step(0.0, 0.01), FMI2_ERROR);
    assert!(f.last_error().contains("illegal call sequence"), "{}", f.last_error());
    assert_eq!(f.fsm(), Fsm::Error);
    // Sticky: even a legal-looking call is refused now.
    assert_eq!(f.setup(0.0, None), FMI2_ERROR);
    assert!(f.last_error().contains("fmi2Reset"));
    // Reset recovers, with start values.
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    assert_eq!(f.fsm(), Fsm::Instantiated);
    sod(&f, 50);
    f.init(0.0, Some(0.1));
    assert_eq!(f.step(0.0, 0.05), FMI2_OK);
    // ExitInitializationMode again is illegal.
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // Terminate from StepComplete, then DoStep is illegal.
    sod(&f, 50);
    f.init(0.0, None);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, FMI2_OK);
    assert_eq!(f.step(0.0, 0.01), FMI2_ERROR);
}

#[test]
fn unsupported_functions_log_why() {
    let f = Fmu::new("unsupported");
    f.init(0.0, None);
    assert_eq!(unsafe { fmi2CancelStep(f.c) }, FMI2_ERROR);
    assert!(f.last_error().contains("fmi2CancelStep is not supported"), "{}", f.last_error());
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2SetTime(f.c, 0.0) }, FMI2_ERROR);
    assert!(f.last_error().contains("Co-Simulation only"));
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    let mut v = [0.0];
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(f.c, std::ptr::null(), 0, std::ptr::null(), 0, std::ptr::null(), v.as_mut_ptr()) },
        FMI2_ERROR
    );
    assert!(f.last_error().contains("providesDirectionalDerivative"));
}

#[test]
fn bad_values_are_refused_with_a_message_and_no_side_effect() {
    let f = Fmu::new("bad");
    let cases: [(Var, f64, &str); 5] = [
        (Var::Gamma, 1.0, "gamma = 1 is out of range"),
        (Var::Gamma, f64::NAN, "gamma = NaN is not a finite number"),
        (Var::Cfl, 0.0, "cfl = 0 is out of range"),
        (Var::ChargeEnergy, -1.0, "charge_energy = -1 is out of range"),
        (Var::LeftDensity, f64::INFINITY, "not a finite number"),
    ];
    for (var, x, msg) in cases {
        let before = super::model::get_real(var, &super::model::Values::from_table(), &Default::default()).unwrap();
        let vrs = [vr_of(Var::Cfl), vr_of(var)];
        // All or nothing: the valid first element is not applied either.
        assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, [0.5, x].as_ptr()) }, FMI2_ERROR);
        assert!(f.last_error().contains(msg), "{var:?}: {}", f.last_error());
        assert_eq!(f.fsm(), Fsm::Error);
        assert_eq!(f.real(var).to_bits(), before.to_bits());
        assert_eq!(f.real(Var::Cfl), 0.5);
        assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    }
    assert_eq!(f.set_int(Var::Particles, 1), FMI2_ERROR);
    assert!(f.last_error().contains("particles = 1 is out of range"), "{}", f.last_error());
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    assert_eq!(f.set_int(Var::Scene, 99), FMI2_ERROR);
    assert!(f.last_error().contains("not an item of Scene"), "{}", f.last_error());
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // Type mismatch, unknown VR, outputs.
    assert_eq!(f.set_real(Var::Particles, 3.0), FMI2_ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2SetReal(f.c, [9999u32].as_ptr(), 1, [1.0].as_ptr()) }, FMI2_ERROR);
    assert!(f.last_error().contains("no variable with value reference 9999"));
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    assert_eq!(f.set_real(Var::TotalMass, 1.0), FMI2_ERROR);
    assert!(f.last_error().contains("is an output"));
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // A probe outside the domain is refused at ExitInitializationMode.
    small_charge(&f);
    assert_eq!(f.set_real(Var::ProbePosition(2), 1.5), FMI2_OK);
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
    assert!(f.last_error().contains("probe[3].position = 1.5 is out of range (allowed: inside the charge domain"), "{}", f.last_error());
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // Fixed parameters cannot change after initialisation; a falling charge_energy is an error.
    small_charge(&f);
    f.init(0.0, None);
    assert_eq!(f.set_real(Var::Gamma, 1.3), FMI2_ERROR);
    assert!(f.last_error().contains("fixed parameter"));
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    small_charge(&f);
    f.init(0.0, None);
    // An ulp-level jitter of an interpolating master is not a fall.
    assert_eq!(f.set_real(Var::ChargeEnergy, 1e8 * (1.0 - 1e-15)), FMI2_OK);
    assert_eq!(f.real(Var::ChargeEnergy), 1e8);
    assert_eq!(f.set_real(Var::ChargeEnergy, 0.5e8), FMI2_ERROR);
    let m = f.last_error();
    assert!(m.contains("charge_energy must not fall") && m.contains("50000000") && m.contains("100000000"), "{m}");
    assert_eq!(f.real(Var::ChargeEnergy), 1e8);
    // A fall is against what the steps released, not the last value set: before a step a
    // master may set the input again, lower (3e8, then 2.5e8: the step releases up to 2.5e8).
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    small_charge(&f);
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-6), FMI2_OK);
    let e0 = f.real(Var::TotalEnergy);
    assert_eq!(f.set_real(Var::ChargeEnergy, 3e8), FMI2_OK);
    assert_eq!(f.set_real(Var::ChargeEnergy, 2.5e8), FMI2_OK, "{}", f.last_error());
    assert_eq!(f.step(1e-6, 1e-6), FMI2_OK);
    // The second step released 2.5e8 − 1e8 (walls at rest: the rest is conserved to round-off).
    let e1 = f.real(Var::TotalEnergy);
    assert!(((e1 - e0) / 1.5e8 - 1.0).abs() < 1e-12, "released {} instead of 1.5e8", e1 - e0);
    assert_eq!(f.set_real(Var::ChargeEnergy, 2.4e8), FMI2_ERROR);
    let m = f.last_error();
    assert!(m.contains("charge_energy must not fall") && m.contains("240000000") && m.contains("250000000"), "{m}");
}

#[test]
fn null_zero_arrays_are_fine_and_null_nonzero_is_an_error() {
    let f = Fmu::new("arrays");
    f.init(0.0, None);
    let null_vr: *const u32 = std::ptr::null();
    assert_eq!(unsafe { fmi2GetReal(f.c, null_vr, 0, std::ptr::null_mut()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2GetInteger(f.c, null_vr, 0, std::ptr::null_mut()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2GetBoolean(f.c, null_vr, 0, std::ptr::null_mut()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2GetString(f.c, null_vr, 0, std::ptr::null_mut()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2SetReal(f.c, null_vr, 0, std::ptr::null()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2SetInteger(f.c, null_vr, 0, std::ptr::null()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2SetBoolean(f.c, null_vr, 0, std::ptr::null()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2SetString(f.c, null_vr, 0, std::ptr::null()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 0, std::ptr::null()) }, FMI2_OK);
    assert_eq!(unsafe { fmi2GetReal(f.c, null_vr, 2, [0.0; 2].as_mut_ptr()) }, FMI2_ERROR);
    assert!(f.last_error().contains("vr is NULL but nvr = 2"));
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    f.init(0.0, None);
    assert_eq!(unsafe { fmi2GetBoolean(f.c, [1u32].as_ptr(), 1, [0; 1].as_mut_ptr()) }, FMI2_ERROR);
    assert!(f.last_error().contains("no Boolean variables"));
}

#[test]
fn debug_logging_categories() {
    let f = Fmu::new("cats");
    let cats = [c"logStep".as_ptr(), c"nonsense".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 2, cats.as_ptr()) }, FMI2_WARNING);
    sod(&f, 50);
    f.init(0.0, None);
    f.env.log.lock().unwrap().clear();
    assert_eq!(f.step(0.0, 0.01), FMI2_OK);
    let log = f.env.log.lock().unwrap();
    assert!(!log.is_empty() && log.iter().all(|(_, c, _)| c == "logStep"), "{log:?}");
}

#[test]
fn messages_with_percent_signs_are_passed_verbatim() {
    let f = Fmu::new("50% %s %n name");
    sod(&f, 50);
    assert_eq!(f.set_real(Var::ProbePosition(0), 7.0), FMI2_OK);
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
    assert!(f.last_error().contains("probe[1].position = 7"));
    // The name shows up in the instance name argument, not in a format.
}

#[test]
fn a_panic_is_an_error_and_the_instance_stays_resettable() {
    let f = Fmu::new("panic");
    let s = guard(f.c, Func::Reset, |_, _| panic!("boom 100%"));
    assert_eq!(s, FMI2_ERROR);
    // The log says where (the crate's file, not the host's stderr) and what.
    let m = f.last_error();
    assert!(m.contains("internal panic at src/fmi/tests.rs:") && m.ends_with(": boom 100%"), "{m}");
    // A panic on one of an instance's pool threads (a step with threads >= 2) reaches the
    // guard through rayon and is logged with its place too.
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    let pool = super::instance::Pool::new(2, "panic").unwrap();
    let s = guard(f.c, Func::Reset, |_, _| pool.handle().install(|| panic!("pool boom")));
    assert_eq!(s, FMI2_ERROR);
    let m = f.last_error();
    assert!(m.contains("internal panic at src/fmi/tests.rs:") && m.ends_with(": pool boom"), "{m}");
    assert_eq!(f.fsm(), Fsm::Error);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    sod(&f, 50);
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 0.01), FMI2_OK);
}

#[test]
fn reentrant_calls_from_the_logger_are_refused() {
    let f = Fmu::new("reenter");
    sod(&f, 50);
    *f.env.reenter.lock().unwrap() = Some((f.c as usize, 99));
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    // ExitInitializationMode logs (loggingOn), and the logger calls fmi2GetReal.
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_OK);
    let (_, s) = f.env.reenter.lock().unwrap().take().unwrap();
    assert_eq!(s, FMI2_ERROR);
    assert!(f.messages().iter().any(|m| m.contains("re-entrant")));
    assert_eq!(f.step(0.0, 0.01), FMI2_OK);
}

#[test]
fn resource_uris() {
    assert_eq!(file_uri_to_path("file:///a/b%20c").unwrap().to_str(), Some("/a/b c"));
    assert_eq!(file_uri_to_path("file:/a/b").unwrap().to_str(), Some("/a/b"));
    assert_eq!(file_uri_to_path("file://localhost/a/%7Bx%7D").unwrap().to_str(), Some("/a/{x}"));
    assert!(file_uri_to_path("file://remote/a").is_err());
    assert!(file_uri_to_path("http://x/a").is_err());
    assert!(file_uri_to_path("file:///a%2").is_err());
}

#[test]
fn fmu_equals_the_bare_solver_bitwise() {
    let f = Fmu::new("bare");
    sod(&f, 100);
    f.init(0.0, Some(0.2));
    let n = 20;
    let h = 0.2 / n as f64;
    for k in 0..n {
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK);
    }
    let params = SceneParams { particles: 100, t_end: Some(0.2), ..Default::default() };
    let scene = crate::scenes::build(SceneKind::Sod, &params).unwrap();
    let mut sim = Simulation::new(scene.setup, SchemeConfig { solver: RiemannSolverKind::Hll, ..SchemeConfig::default() }).unwrap();
    for k in 0..n {
        sim.advance_to(k as f64 * h + h).unwrap();
    }
    assert_eq!(f.real(Var::TotalEnergy).to_bits(), sim.totals().energy.to_bits());
    assert_eq!(f.int(Var::StepCount) as u64, sim.stats().steps);
    assert_eq!(f.int(Var::ParticleCount) as usize, sim.particles().len());
    let x = f.real(Var::ProbePosition(3));
    assert_eq!(x, -1.0);
    let p = super::model::sample(&sim, 0.4375).p;
    assert_eq!(f.real(Var::Probe(3, ProbeField::Pressure)).to_bits(), p.to_bits());
}

#[test]
fn communication_points_tolerate_round_off_and_refuse_mismatch() {
    let f = Fmu::new("time");
    sod(&f, 50);
    f.init(0.0, Some(0.1));
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(f.step(t, 0.01), FMI2_OK);
        t += 0.01; // accumulated: 0.09999999999999999
    }
    let mut last = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut last) }, FMI2_OK);
    assert!((last - 0.1).abs() < 1e-15);
    assert_eq!(f.step(t, 0.01), FMI2_ERROR, "past the stop time");
    assert!(f.last_error().contains("past the stop time"));
    // Only round-off past a stop time: 1e-6 relative is refused, 1e-14 taken.
    for (over, status) in [(1e-6, FMI2_ERROR), (1e-14, FMI2_OK)] {
        assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
        sod(&f, 50);
        f.init(0.0, Some(1e-4));
        assert_eq!(f.step(0.0, 1e-4 * (1.0 + over)), status, "overshoot {over}");
    }
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    sod(&f, 50);
    f.init(0.0, None);
    assert_eq!(f.step(0.5, 0.01), FMI2_ERROR);
    assert!(f.last_error().contains("does not match"));
    // The tolerance scales with the time and the step, not with 1 s: at t = 1e-10 a
    // communication point 8e-10 ahead is refused.
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    sod(&f, 50);
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-10), FMI2_OK);
    assert_eq!(f.step(9e-10, 1e-10), FMI2_ERROR);
    assert!(f.last_error().contains("does not match"), "{}", f.last_error());
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    f.init(0.0, None);
    assert_eq!(f.step(0.0, -1.0), FMI2_ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    f.init(0.0, None);
    assert_eq!(f.step(0.0, f64::NAN), FMI2_ERROR);
}

fn save(f: &Fmu) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, FMI2_OK);
    s
}

fn serialize(f: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut n) }, FMI2_OK);
    let mut buf = vec![0u8; n];
    assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n) }, FMI2_OK);
    buf
}

/// A second instance `name` (never initialised) set to the state `s` of `f`, serialized and
/// deserialized; with the deserialized state, for the caller to free.
fn resumed(f: &Fmu, s: fmi2FMUstate, name: &str) -> (Fmu, fmi2FMUstate) {
    let bytes = serialize(f, s);
    let g = Fmu::new(name);
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(g.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s2) }, FMI2_OK);
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, s2) }, FMI2_OK);
    (g, s2)
}

#[test]
fn state_round_trip_is_bitwise_and_serializes_into_another_instance() {
    let f = Fmu::new("state-a");
    small_charge(&f);
    f.init(0.0, None);
    let h = 2e-6;
    assert_eq!(f.step(0.0, h), FMI2_OK);
    let s = save(&f);
    assert_eq!(f.set_real(Var::ChargeEnergy, 1.5e8), FMI2_OK);
    for k in 1..4 {
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK);
    }
    let a = f.outputs();
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, FMI2_OK);
    assert_eq!(f.real(Var::ChargeEnergy), 1e8, "inputs are part of the state");
    assert_eq!(f.set_real(Var::ChargeEnergy, 1.5e8), FMI2_OK);
    for k in 1..4 {
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK);
    }
    assert_eq!(f.outputs(), a, "restore + same steps = same bits");
    // Serialized into a second instance (which was never initialised).
    let (g, s2) = resumed(&f, s, "state-b");
    assert_eq!(g.fsm(), Fsm::StepComplete);
    assert_eq!(g.set_real(Var::ChargeEnergy, 1.5e8), FMI2_OK);
    for k in 1..4 {
        assert_eq!(g.step(k as f64 * h, h), FMI2_OK);
    }
    assert_eq!(g.outputs(), a);
    // A state of another instance is refused.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s2) }, FMI2_ERROR);
    assert!(f.last_error().contains("not a live state of this instance"));
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // Overwrite in place, free, double free refused.
    let mut s3 = s;
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s3) }, FMI2_OK);
    assert_eq!(s3, s);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s3) }, FMI2_OK);
    assert!(s3.is_null());
    let mut stale = s;
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut stale) }, FMI2_ERROR);
}

#[test]
fn corrupted_or_foreign_state_buffers_are_refused() {
    let f = Fmu::new("corrupt");
    small_charge(&f);
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-6), FMI2_OK);
    let s = save(&f);
    let good = serialize(&f, s);
    let mut flips = vec![0, 9, 12, 20, good.len() / 2, good.len() - 1];
    flips.dedup();
    for i in flips {
        let mut bad = good.clone();
        bad[i] ^= 0x10;
        let mut s2: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2DeSerializeFMUstate(f.c, bad.as_ptr() as *const fmi2Byte, bad.len(), &mut s2) }, FMI2_ERROR, "byte {i}");
        assert!(s2.is_null());
        assert!(f.last_error().contains("serialized FMU state refused"), "{}", f.last_error());
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, FMI2_OK, "restoring a good state leaves the error state");
    }
    let short = &good[..good.len() - 3];
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(f.c, short.as_ptr() as *const fmi2Byte, short.len(), &mut s2) }, FMI2_ERROR);
    // The wrong size for serialize.
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    let mut buf = vec![0u8; 10];
    assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr() as *mut fmi2Byte, 10) }, FMI2_ERROR);
}

#[test]
fn a_failed_step_is_discarded_and_the_master_can_roll_back() {
    let f = Fmu::new("discard");
    small_charge(&f);
    f.init(0.0, None);
    let h = 2e-6;
    assert_eq!(f.step(0.0, h), FMI2_OK);
    let before = f.outputs();
    let s = save(&f);
    // The right wall rushes into the gas: the step fails (the time step collapses).
    assert_eq!(f.set_real(Var::WallVelocity, -1e6), FMI2_OK);
    assert_eq!(f.step(h, h), FMI2_DISCARD, "{:?}", f.messages());
    assert!(f.messages().iter().any(|m| m.contains("discarded")));
    assert_eq!(f.fsm(), Fsm::StepFailed);
    assert_eq!(f.outputs(), before, "the instance is unchanged");
    let mut last = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut last) }, FMI2_OK);
    assert_eq!(last, h);
    let mut term = 7;
    assert_eq!(unsafe { fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut term) }, FMI2_OK);
    assert_eq!(term, FMI2_FALSE);
    assert_eq!(f.step(h, h), FMI2_ERROR, "no DoStep in StepFailed");
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, FMI2_OK);
    assert_eq!(f.fsm(), Fsm::StepComplete);
    assert_eq!(f.step(h, h), FMI2_OK);
}

#[test]
fn charge_energy_bookkeeping_is_exact() {
    let f = Fmu::new("energy");
    small_charge(&f);
    assert_eq!(f.set_real(Var::ChargeEnergy, 0.0), FMI2_OK);
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    let e_gas = f.real(Var::TotalEnergy);
    // 101325 Pa / 0.4 over 1 m of tube.
    assert!((e_gas - 101325.0 / 0.4).abs() < 1e-6 * e_gas, "{e_gas}");
    assert_eq!(f.set_real(Var::ChargeEnergy, 4e7), FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_OK);
    let h = 2e-6;
    let mut e = 4e7;
    for k in 0..6 {
        if k % 2 == 1 {
            e += 2e7;
            assert_eq!(f.set_real(Var::ChargeEnergy, e), FMI2_OK);
        }
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK);
        let total = f.real(Var::TotalEnergy);
        let want = e_gas + e;
        assert!(((total - want) / want).abs() < 1e-12, "k = {k}: {total} vs {want}");
    }
    assert_eq!(e, 1e8);
    assert!(f.real(Var::Probe(0, ProbeField::PeakPressure)) > 1e6);
}

/// The default scheme (the face form, order 2, hllc) splits a step into one block per thread
/// from `scheme::FACE_PAR_MIN` slots on: a charge of 1600 live particles runs in as many
/// blocks as threads, 2 to 8 (the team may be larger than the machine here), so a block edge
/// that changes a face flux, a slope or a step shows in the outputs.
#[test]
fn outputs_do_not_depend_on_the_thread_count() {
    crate::team::OVERSUBSCRIBE.store(true, std::sync::atomic::Ordering::Relaxed);
    let run = |threads: i32| {
        let f = Fmu::new("threads");
        assert_eq!(f.set_int(Var::Particles, 1600), FMI2_OK);
        assert_eq!(f.set_real(Var::TubeLength, 1.0), FMI2_OK);
        // The default scheme (the face form: mode corrected, order 2, hllc).
        assert_eq!(f.set_int(Var::Mode, variables::mode_value(crate::config::Mode::Corrected)), FMI2_OK);
        assert_eq!(f.set_int(Var::Order, 2), FMI2_OK);
        assert_eq!(f.set_int(Var::RiemannSolver, variables::solver_value(RiemannSolverKind::Hllc)), FMI2_OK);
        assert_eq!(f.set_int(Var::Threads, threads), FMI2_OK);
        f.init(0.0, None);
        let live = || {
            let inst = unsafe { &*(f.c as *const Instance) };
            unsafe { (*inst.body.get()).core.run.as_ref().map_or(0, |r| r.sim.live_particles()) }
        };
        assert!(live() >= 2 * crate::scheme::FACE_PAR_MIN, "{} live particles: one block", live());
        // Every step that can split does (not only where the timings say the team is faster).
        unsafe {
            let inst = &*(f.c as *const Instance);
            if let Some(r) = (*inst.body.get()).core.run.as_mut() {
                r.sim.set_parallel_always(true);
            }
        }
        for k in 0..4 {
            assert_eq!(f.step(k as f64 * 2e-6, 2e-6), FMI2_OK);
        }
        assert!(f.int(Var::StepCount) > 40, "{} substeps", f.int(Var::StepCount));
        f.outputs()
    };
    let one = run(1);
    for threads in [2, 3, 4, 8] {
        assert_eq!(run(threads), one, "{threads} threads");
    }
}

fn sod_outputs(name: &str, particles: i32) -> Vec<u64> {
    let f = Fmu::new(name);
    sod(&f, particles);
    f.init(0.0, Some(0.05));
    for k in 0..5 {
        assert_eq!(f.step(k as f64 * 0.01, 0.01), FMI2_OK);
    }
    f.outputs()
}

#[test]
fn many_instances_on_many_threads_equal_sequential_runs() {
    let seq: Vec<Vec<u64>> = (0..8).map(|i| sod_outputs(&format!("seq{i}"), 40 + 10 * i)).collect();
    let par: Vec<Vec<u64>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..8).map(|i| s.spawn(move || sod_outputs(&format!("par{i}"), 40 + 10 * i))).collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(par, seq);
    // Instances interleaved on one thread do not influence each other.
    let a = Fmu::new("a");
    let b = Fmu::new("b");
    sod(&a, 40);
    sod(&b, 50);
    a.init(0.0, Some(0.05));
    b.init(0.0, Some(0.05));
    for k in 0..5 {
        assert_eq!(a.step(k as f64 * 0.01, 0.01), FMI2_OK);
        assert_eq!(b.step(k as f64 * 0.01, 0.01), FMI2_OK);
    }
    assert_eq!(a.outputs(), seq[0]);
    assert_eq!(b.outputs(), seq[1]);
}

#[test]
fn freeing_joins_the_pool_threads() {
    fn threads() -> usize {
        std::fs::read_dir("/proc/self/task").map(|d| d.count()).unwrap_or(0)
    }
    // Other tests run in parallel threads; so count only our own named threads.
    fn ours(tag: &str) -> usize {
        std::fs::read_dir("/proc/self/task")
            .map(|d| {
                d.filter_map(|e| e.ok())
                    .filter(|e| std::fs::read_to_string(e.path().join("comm")).map(|c| c.trim().contains(tag)).unwrap_or(false))
                    .count()
            })
            .unwrap_or(0)
    }
    let _ = threads();
    for _ in 0..3 {
        let f = Fmu::new("joinme");
        sod(&f, 40);
        assert_eq!(f.set_int(Var::Threads, 4), FMI2_OK);
        f.init(0.0, None);
        assert_eq!(f.step(0.0, 0.01), FMI2_OK);
        // Threads name themselves when they start: wait for all four.
        let t0 = std::time::Instant::now();
        while ours("sphblast-joinme") < 4 && t0.elapsed().as_secs() < 5 {
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        assert_eq!(ours("sphblast-joinme"), 4);
        let env = f.free();
        // fmi2FreeInstance took the join path: it warns when it could not join the threads.
        let log = env.log.lock().unwrap();
        assert!(!log.iter().any(|(_, _, m)| m.contains("not joined")), "{log:?}");
        // A joined thread has left its code; the kernel drops its task entry a moment later
        // (the join returns once the thread cleared its id, before it is reaped).
        let t0 = std::time::Instant::now();
        while ours("sphblast-joinme") > 0 && t0.elapsed().as_secs() < 5 {
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        assert_eq!(ours("sphblast-joinme"), 0);
    }
}

#[test]
fn initial_outputs_are_available_in_initialization_mode() {
    let f = Fmu::new("init-outputs");
    small_charge(&f);
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    let m = f.real(Var::TotalMass);
    assert!((m - 1.225).abs() < 1e-12, "{m}");
    assert_eq!(f.real(Var::Probe(0, ProbeField::ArrivalTime)), -1.0);
    assert_eq!(f.int(Var::ParticleCount), 100);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_OK);
    let x = f.real(Var::InterfacePosition);
    assert!((x - 0.05).abs() < 1e-12, "{x}");
}

/// The Noh problem in spherical symmetry through the FMU (geometry is a noh parameter too):
/// at the stop time 0.6 the probes inside the shocked core read its pressure 64/3, and a
/// planar-only scene still refuses a spherical geometry.
#[test]
fn radial_noh_and_riemann_run_through_the_fmu() {
    use crate::geometry::Geometry;
    let f = Fmu::new("noh");
    assert_eq!(f.set_int(Var::Scene, variables::scene_value(SceneKind::Noh)), FMI2_OK);
    assert_eq!(f.set_int(Var::Geometry, variables::geometry_value(Geometry::Spherical)), FMI2_OK);
    assert_eq!(f.set_int(Var::Particles, 400), FMI2_OK);
    // Probes in the core (r < 0.2 at t = 0.6), away from the centre's wall heating.
    let xs = [0.05, 0.08, 0.11, 0.14, 0.17];
    for (k, x) in xs.iter().enumerate() {
        assert_eq!(f.set_real(Var::ProbePosition(k), *x), FMI2_OK);
    }
    f.init(0.0, Some(0.6));
    for k in 0..6 {
        assert_eq!(f.step(k as f64 * 0.1, 0.1), FMI2_OK, "{:?}", f.messages());
    }
    // Measured at N = 400: p 2.0-2.1 % and rho 1.9-3.8 % below the exact 64/3 and 64 (the
    // plateau's start-up deficit; at N = 200: 3.7-3.9 % and 3.9-7.3 %); bounds 3 % and 5 %.
    for (k, x) in xs.iter().enumerate() {
        let (p, rho) = (f.real(Var::Probe(k, ProbeField::Pressure)), f.real(Var::Probe(k, ProbeField::Density)));
        assert!((p / (64.0 / 3.0) - 1.0).abs() < 0.03 && (rho / 64.0 - 1.0).abs() < 0.05, "probe at {x}: p = {p}, rho = {rho}");
    }
    drop(f);
    // Toro's spherical explosion through the FMU: riemann with geometry = spherical. The
    // probes (auto: spread over the scored window) read the radial fine-grid reference's p
    // at t = 0.25 within 3 % (measured at N = 200: at most 1.5 %, the probe nearest the
    // contact, where the reference jumps).
    let e = Fmu::new("explosion");
    assert_eq!(e.set_int(Var::Scene, variables::scene_value(SceneKind::Riemann)), FMI2_OK);
    assert_eq!(e.set_int(Var::Geometry, variables::geometry_value(Geometry::Spherical)), FMI2_OK);
    assert_eq!(e.set_int(Var::Particles, 200), FMI2_OK);
    for (var, x) in [
        (Var::LeftDensity, 1.0),
        (Var::LeftVelocity, 0.0),
        (Var::LeftPressure, 1.0),
        (Var::RightDensity, 0.125),
        (Var::RightVelocity, 0.0),
        (Var::RightPressure, 0.1),
        (Var::DiaphragmPosition, 0.4),
    ] {
        assert_eq!(e.set_real(var, x), FMI2_OK);
    }
    e.init(0.0, Some(0.25));
    assert_eq!(e.step(0.0, 0.25), FMI2_OK, "{:?}", e.messages());
    let mut params = crate::scenes::SceneParams::for_scene(SceneKind::Riemann);
    params.particles = 200;
    params.tube_geometry = Geometry::Spherical;
    params.t_end = Some(0.25);
    params.riemann = crate::scenes::RiemannSpec { left: [1.0, 0.0, 1.0], right: [0.125, 0.0, 0.1], x0: 0.4 };
    let scene = crate::scenes::build(SceneKind::Riemann, &params).unwrap();
    let xs = crate::scenes::probe_positions(SceneKind::Riemann, &params, &scene, &[None; crate::fmi::variables::PROBES]).unwrap();
    let mut worst: f64 = 0.0;
    for (k, &x) in xs.iter().enumerate() {
        let exact = scene.reference.sample(x, 0.25).expect("the reference at t_end");
        let p = e.real(Var::Probe(k, ProbeField::Pressure));
        worst = worst.max((p / exact.p - 1.0).abs());
    }
    println!("spherical explosion through the FMU: probe pressures within {worst:.2e} of the reference");
    assert!(worst < 0.03, "{worst}");
    let g = Fmu::new("sod-spherical");
    sod(&g, 50);
    assert_eq!(g.set_int(Var::Geometry, variables::geometry_value(Geometry::Spherical)), FMI2_OK);
    assert_eq!(g.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(g.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(g.c) }, FMI2_ERROR);
    assert!(g.last_error().contains("only sedov, free_air, noh and riemann take other geometries"), "{}", g.last_error());
}

// --- the wall at standoff (free_air) ------------------------------------------------------

/// free_air, 1 kg TNT sphere at `particles` shells per charge radius, a wall at `standoff`.
fn free_air_wall(f: &Fmu, particles: i32, standoff: f64) {
    use crate::geometry::Geometry;
    use crate::scenes::ChargeModel;
    assert_eq!(f.set_int(Var::Scene, variables::scene_value(SceneKind::FreeAir)), FMI2_OK);
    assert_eq!(f.set_int(Var::Geometry, variables::geometry_value(Geometry::Spherical)), FMI2_OK);
    assert_eq!(f.set_int(Var::ChargeModel, variables::charge_model_value(ChargeModel::Tnt)), FMI2_OK);
    assert_eq!(f.set_int(Var::Particles, particles), FMI2_OK);
    assert_eq!(f.set_real(Var::WallStandoff, standoff), FMI2_OK);
}

/// 1 kg TNT, a wall at rest at 5 m: the peak reflected overpressure within 10 % of
/// Kingery-Bulmash's normally reflected P_r (70.0 kPa at Z = 5 m/kg^(1/3)); the wall does no work
/// and stays at 5 m; the gauge's arrival lies inside the run and its impulse is positive.
#[test]
fn free_air_wall_at_standoff_sees_the_reflected_peak() {
    use crate::reference::kingery_bulmash::KingeryBulmash;
    let f = Fmu::new("wall");
    free_air_wall(&f, 20, 5.0);
    f.init(0.0, Some(0.01));
    assert_eq!(f.real(Var::WallPosition), 5.0);
    assert_eq!(f.real(Var::WallArrivalTime), -1.0);
    assert!((f.real(Var::WallPressure) / 101_325.0 - 1.0).abs() < 1e-9, "{}", f.real(Var::WallPressure));
    let h = 1e-3;
    for k in 0..10 {
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK, "{:?}", f.messages());
    }
    let (kb_p, _) = KingeryBulmash::reflected(1.0, 5.0).unwrap();
    let peak = f.real(Var::WallPeakPressure) - 101_325.0;
    println!("wall at 5 m: peak overpressure {peak:.4e} Pa, KB P_r {kb_p:.4e} ({:.3})", peak / kb_p);
    assert!((peak / kb_p - 1.0).abs() < 0.10, "{peak} against {kb_p}");
    let ta = f.real(Var::WallArrivalTime);
    assert!(ta > 0.0 && ta < 0.01, "{ta}");
    assert!(f.real(Var::WallImpulse) > 0.0);
    assert!(f.real(Var::WallPeakPressure) >= f.real(Var::WallPressure));
    assert_eq!(f.real(Var::WallWork), 0.0);
    assert_eq!(f.real(Var::WallPosition), 5.0);
    // The last step's mean wall pressure lies within the range the wall saw.
    let pm = f.real(Var::WallMeanPressure);
    assert!(pm > 0.0 && pm <= f.real(Var::WallPeakPressure), "{pm}");
}

/// A wall moving away at 20 m/s: at x = 5 + 20 t, and the gas does work on it at the pressure
/// of the rarefaction it sends into the air at rest (the blast arrives later): the simple wave
/// p = p0 (1 - (γ - 1) u_w / (2 c0))^(2γ/(γ - 1)), c0 = sqrt(γ p0 / ρ0), so W ≈ p u_w t
/// (planar; the wall's radius 5 m is large against the 0.34 m the wave runs, hence 2 %).
#[test]
fn free_air_moving_wall_moves_and_takes_work() {
    let f = Fmu::new("moving-wall");
    free_air_wall(&f, 10, 5.0);
    assert_eq!(f.set_real(Var::WallVelocity, 20.0), FMI2_OK);
    let h = 2e-4;
    f.init(0.0, Some(5.0 * h));
    assert!((f.real(Var::WallMeanPressure) / 101_325.0 - 1.0).abs() < 1e-9, "before the first step: the gas at rest");
    for k in 0..5 {
        let w0 = f.real(Var::WallWork);
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK, "{:?}", f.messages());
        let t = (k + 1) as f64 * h;
        let x = f.real(Var::WallPosition);
        assert!((x - (5.0 + 20.0 * t)).abs() < 1e-12, "{x} at {t}");
        // The step's work is its mean pressure times the wall's displacement, to round-off.
        let (dw, pm) = (f.real(Var::WallWork) - w0, f.real(Var::WallMeanPressure));
        assert!((dw / (pm * 20.0 * h) - 1.0).abs() < 1e-12, "step {k}: work {dw} against mean pressure {pm}");
        assert!(pm < 101_325.0 && pm > 0.9 * 101_325.0, "the rarefaction's pressure: {pm}");
    }
    let w = f.real(Var::WallWork);
    let (g, p0, rho0, u) = (1.4_f64, 101_325.0, 1.225, 20.0);
    let c0 = (g * p0 / rho0).sqrt();
    let p = p0 * (1.0 - 0.5 * (g - 1.0) * u / c0).powf(2.0 * g / (g - 1.0));
    let expected = p * u * 5.0 * h;
    println!("work on the receding wall {w:.6e} J/m2, simple-wave estimate {expected:.6e}");
    assert!((w / expected - 1.0).abs() < 0.02, "{w} against {expected}");
}

/// The afterburn parameters: 0.25 E0 per unit charge volume over [50, 500] µs adds
/// 0.25 E0 / ρ0 = 1.0736 MJ to the total energy of 1 kg TNT (the products and the air it
/// has reached; the dormant air at rest holds the rest), to round-off; refused elsewhere and
/// out of range, with the FMU's names.
#[test]
fn afterburn_adds_its_energy_and_is_refused_where_it_does_not_apply() {
    let f = Fmu::new("afterburn");
    let run = |q: f64| -> f64 {
        free_air_wall(&f, 10, 0.0);
        assert_eq!(f.set_real(Var::AfterburnEnergy, q), FMI2_OK);
        assert_eq!(f.set_real(Var::AfterburnStart, 5e-5), FMI2_OK);
        assert_eq!(f.set_real(Var::AfterburnEnd, 5e-4), FMI2_OK);
        f.init(0.0, Some(1e-3));
        for k in 0..4 {
            assert_eq!(f.step(k as f64 * 2.5e-4, 2.5e-4), FMI2_OK, "{:?}", f.messages());
        }
        let e = f.real(Var::TotalEnergy);
        assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
        e
    };
    let (plain, burnt) = (run(0.0), run(1.75e9));
    let released = 1.75e9 / 1630.0;
    assert!(((burnt - plain) / released - 1.0).abs() < 1e-9, "{} against {released}", burnt - plain);
    assert_eq!(f.set_real(Var::AfterburnEnergy, -1.0), FMI2_ERROR);
    assert!(f.last_error().contains("charge.afterburn_energy = -1 is out of range"), "{}", f.last_error());
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    for (scene_sod, end, msg) in [
        (true, 1e-3, "charge.afterburn_energy = 1750000000 but only free_air with charge.model = tnt"),
        (false, 1e-5, "charge.afterburn_end = 0.00001 is out of range (allowed: > the start of the release (0.00005 s)"),
    ] {
        if scene_sod {
            sod(&f, 50);
        } else {
            free_air_wall(&f, 10, 0.0);
        }
        assert_eq!(f.set_real(Var::AfterburnEnergy, 1.75e9), FMI2_OK);
        assert_eq!(f.set_real(Var::AfterburnStart, 5e-5), FMI2_OK);
        assert_eq!(f.set_real(Var::AfterburnEnd, end), FMI2_OK);
        assert_eq!(f.setup(0.0, Some(1e-3)), FMI2_OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
        let m = f.last_error();
        assert!(m.contains(msg), "{m}");
        assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    }
}

/// A state saved in the middle of the afterburn window continues bitwise, in the same
/// instance and serialized into another one (the window and the energy released so far are
/// part of the state).
#[test]
fn afterburn_state_round_trip_is_bitwise() {
    let f = Fmu::new("afterburn-state");
    free_air_wall(&f, 10, 0.0);
    assert_eq!(f.set_real(Var::AfterburnEnergy, 1.75e9), FMI2_OK);
    assert_eq!(f.set_real(Var::AfterburnStart, 5e-5), FMI2_OK);
    assert_eq!(f.set_real(Var::AfterburnEnd, 5e-4), FMI2_OK);
    f.init(0.0, Some(1e-3));
    let h = 1e-4;
    assert_eq!(f.step(0.0, 2.0 * h), FMI2_OK, "{:?}", f.messages());
    let s = save(&f);
    for k in 2..6 {
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK);
    }
    let a = f.outputs();
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, FMI2_OK);
    for k in 2..6 {
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK);
    }
    assert_eq!(f.outputs(), a, "restore + same steps = same bits");
    let (g, s2) = resumed(&f, s, "afterburn-state-b");
    for k in 2..6 {
        assert_eq!(g.step(k as f64 * h, h), FMI2_OK);
    }
    assert_eq!(g.outputs(), a, "a serialized state continues bitwise identically");
    let (mut s, mut s2) = (s, s2);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, FMI2_OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut s2) }, FMI2_OK);
}

/// charge.programmed_burn: -1 (the start value) detonates free_air tnt from its centre as 1
/// does, 0 releases the products at rest (another run), and a state saved while the burn goes
/// on (its burn fractions are part of it) continues bitwise after a serialization; 1 is
/// refused on other scenes, and 2 is out of range.
#[test]
fn programmed_burn_is_the_default_and_round_trips_mid_burn() {
    let f = Fmu::new("burn");
    let h = 2e-6;
    let run = |burn: i32| {
        free_air_wall(&f, 10, 0.0);
        assert_eq!(f.set_int(Var::ProgrammedBurn, burn), FMI2_OK);
        f.init(0.0, Some(1e-4));
        for k in 0..4 {
            assert_eq!(f.step(k as f64 * h, h), FMI2_OK, "{:?}", f.messages());
        }
        let out = f.outputs();
        assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
        out
    };
    let (auto, on, off) = (run(-1), run(1), run(0));
    assert_eq!(auto, on, "-1 is the burn for tnt");
    assert_ne!(auto, off, "0 is the start at rest");
    // A state in the middle of the burn (the front crosses the charge in r_c/D, several steps
    // of h here).
    free_air_wall(&f, 10, 0.0);
    f.init(0.0, Some(1e-4));
    assert_eq!(f.step(0.0, h), FMI2_OK);
    let s = save(&f);
    for k in 1..4 {
        assert_eq!(f.step(k as f64 * h, h), FMI2_OK);
    }
    let a = f.outputs();
    let (g, s2) = resumed(&f, s, "burn-b");
    for k in 1..4 {
        assert_eq!(g.step(k as f64 * h, h), FMI2_OK);
    }
    assert_eq!(g.outputs(), a, "a state saved mid-burn continues bitwise");
    let (mut s, mut s2) = (s, s2);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, FMI2_OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut s2) }, FMI2_OK);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    assert_eq!(f.set_int(Var::ProgrammedBurn, 2), FMI2_ERROR);
    assert!(f.last_error().contains("charge.programmed_burn = 2 is out of range"), "{}", f.last_error());
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    sod(&f, 50);
    assert_eq!(f.set_int(Var::ProgrammedBurn, 1), FMI2_OK);
    assert_eq!(f.setup(0.0, Some(1e-3)), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
    let m = f.last_error();
    assert!(m.contains("charge.programmed_burn = 1 but only free_air with charge.model = tnt"), "{m}");
}

/// wall.standoff is refused with a message: on a scene other than free_air, and inside
/// 2 charge radii (the library's check, reworded with the FMU's name).
#[test]
fn a_bad_wall_standoff_is_an_error_naming_it() {
    let f = Fmu::new("bad-wall");
    assert_eq!(f.set_real(Var::WallStandoff, -1.0), FMI2_ERROR);
    assert!(f.last_error().contains("wall.standoff = -1 is out of range"), "{}", f.last_error());
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    for (sod_scene, standoff, msg) in
        [(true, 3.0, "wall.standoff = 3 but scene sod"), (false, 0.05, "wall.standoff = 0.05 m is out of range")]
    {
        if sod_scene {
            sod(&f, 50);
            assert_eq!(f.set_real(Var::WallStandoff, standoff), FMI2_OK);
        } else {
            free_air_wall(&f, 10, standoff);
        }
        assert_eq!(f.setup(0.0, Some(1e-3)), FMI2_OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
        let m = f.last_error();
        assert!(m.contains(msg) && m.contains("allowed"), "{m}");
        assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    }
    // Without a wall the wall outputs are 0 and -1.
    sod(&f, 50);
    f.init(0.0, Some(0.1));
    assert_eq!(f.step(0.0, 0.1), FMI2_OK);
    assert_eq!(
        [Var::WallPeakPressure, Var::WallImpulse, Var::WallArrivalTime, Var::WallPosition, Var::WallWork, Var::WallMeanPressure]
            .map(|v| f.real(v)),
        [0.0, 0.0, -1.0, 0.0, 0.0, 0.0]
    );
}

/// wall_velocity moves only a wall that stands for a structure: free_air without a wall at
/// standoff (and sedov) refuse it, naming wall.standoff, at initialisation and in a run; with
/// a wall at standoff it moves the wall.
#[test]
fn wall_velocity_needs_a_wall_at_standoff_in_free_air() {
    let f = Fmu::new("no-wall-to-move");
    // In a run: refused, the input keeps its old value and the far boundary does not move.
    free_air_wall(&f, 10, 0.0);
    f.init(0.0, Some(1e-3));
    assert_eq!(f.set_real(Var::WallVelocity, 5.0), FMI2_ERROR);
    let m = f.last_error();
    assert!(m.contains("wall_velocity = 5 but scene free_air") && m.contains("wall.standoff > 0"), "{m}");
    assert_eq!(f.real(Var::WallVelocity), 0.0);
    // At initialisation.
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    free_air_wall(&f, 10, 0.0);
    assert_eq!(f.set_real(Var::WallVelocity, 5.0), FMI2_OK);
    assert_eq!(f.setup(0.0, Some(1e-3)), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
    assert!(f.last_error().contains("wall.standoff > 0"), "{}", f.last_error());
    // With a wall at 3 m it moves the wall: 5 m/s over a step of 1e-3 s, to 3.005 m.
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    free_air_wall(&f, 10, 3.0);
    f.init(0.0, Some(1e-3));
    assert_eq!(f.set_real(Var::WallVelocity, 5.0), FMI2_OK);
    assert_eq!(f.step(0.0, 1e-3), FMI2_OK, "{:?}", f.messages());
    let x = f.real(Var::WallPosition);
    assert!((x - 3.005).abs() < 1e-12, "{x}");
}

// --- Integer twins of the Enumeration parameters -------------------------------------------

/// All outputs after one step of `h` with the given Integer settings.
fn twin_outputs(name: &str, ints: &[(Var, i32)], h: f64) -> Vec<u64> {
    let f = Fmu::new(name);
    for &(var, x) in ints {
        assert_eq!(f.set_int(var, x), FMI2_OK, "{var:?} = {x}: {}", f.last_error());
    }
    f.init(0.0, Some(h));
    assert_eq!(f.step(0.0, h), FMI2_OK, "{:?}", f.messages());
    f.outputs()
}

/// Each twin selects the same item as its Enumeration, bitwise; the runs differ from the
/// defaults (so the twin is not ignored).
#[test]
fn integer_twins_select_the_same_items_as_the_enumerations() {
    use crate::geometry::Geometry;
    use crate::scenes::ChargeModel;
    use variables::EnumType;
    let id = |t: EnumType| Var::EnumId(t);
    let free_air = [
        (variables::scene_value(SceneKind::FreeAir), EnumType::Scene, Var::Scene),
        (variables::solver_value(RiemannSolverKind::Llf), EnumType::RiemannSolver, Var::RiemannSolver),
        (variables::geometry_value(Geometry::Spherical), EnumType::Geometry, Var::Geometry),
        (variables::charge_model_value(ChargeModel::Tnt), EnumType::ChargeModel, Var::ChargeModel),
        (variables::limiter_value(crate::config::Limiter::Minmod), EnumType::Limiter, Var::Limiter),
    ];
    let by_enum: Vec<(Var, i32)> = free_air.iter().map(|&(x, _, v)| (v, x)).chain([(Var::Particles, 10)]).collect();
    let by_twin: Vec<(Var, i32)> = free_air.iter().map(|&(x, t, _)| (id(t), x)).chain([(Var::Particles, 10)]).collect();
    // Both set to the same item is allowed.
    let both: Vec<(Var, i32)> = by_enum.iter().chain(by_twin.iter()).copied().collect();
    let a = twin_outputs("enum", &by_enum, 2e-4);
    assert_eq!(a, twin_outputs("twin", &by_twin, 2e-4));
    assert_eq!(a, twin_outputs("both", &both, 2e-4));
    // Without the solver's twin (the default hllc) the run differs: the twin is not ignored.
    let hllc: Vec<(Var, i32)> = by_twin.iter().copied().filter(|&(v, _)| v != id(EnumType::RiemannSolver)).collect();
    assert_ne!(a, twin_outputs("hllc", &hllc, 2e-4));
    // mode: paper at order 1 with hll.
    let paper = variables::mode_value(crate::config::Mode::Paper);
    let hll = variables::solver_value(RiemannSolverKind::Hll);
    let base = [(Var::Scene, variables::scene_value(SceneKind::Sod)), (Var::Particles, 50), (Var::Order, 1), (Var::RiemannSolver, hll)];
    let m_enum: Vec<_> = base.iter().copied().chain([(Var::Mode, paper)]).collect();
    let m_twin: Vec<_> = base.iter().copied().chain([(id(EnumType::Mode), paper)]).collect();
    assert_eq!(twin_outputs("mode-enum", &m_enum, 0.1), twin_outputs("mode-twin", &m_twin, 0.1));
}

/// Mode paper on a flow that starts supersonic (sjogreen, |u|/c = 2.67) is a warning at
/// initialisation (fmi2Warning, logStatusWarning); on subsonic sod it is not.
#[test]
fn mode_paper_on_a_supersonic_start_is_logged() {
    let paper = variables::mode_value(crate::config::Mode::Paper);
    let hll = variables::solver_value(RiemannSolverKind::Hll);
    for (scene, warned) in [(SceneKind::Sjogreen, true), (SceneKind::Sod, false)] {
        let f = Fmu::new("paper");
        for (v, x) in [
            (Var::Scene, variables::scene_value(scene)),
            (Var::Particles, 50),
            (Var::Order, 1),
            (Var::RiemannSolver, hll),
            (Var::Mode, paper),
        ] {
            assert_eq!(f.set_int(v, x), FMI2_OK);
        }
        let status = f.init_status(0.0, None);
        assert_eq!(status, if warned { FMI2_WARNING } else { FMI2_OK }, "{scene:?}");
        let logged = f.warnings().iter().any(|m| m.contains("mode paper (the pair form) depends on the frame"));
        assert_eq!(logged, warned, "{scene:?}: {:?}", f.messages());
    }
}

/// A shock tube whose lighter gas starts coarse (riemann, densities 1 | 3.4e-5) is a warning
/// at initialisation, told even with logging off (a status other than fmi2OK always is).
#[test]
fn a_coarse_light_side_is_a_warning_even_with_logging_off() {
    let f = Fmu::new("coarse");
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 0, 0, std::ptr::null()) }, FMI2_OK);
    assert_eq!(f.set_int(Var::Scene, variables::scene_value(SceneKind::Riemann)), FMI2_OK);
    assert_eq!(f.set_int(Var::Particles, 50), FMI2_OK);
    assert_eq!(f.set_real(Var::RightDensity, 3.4e-5), FMI2_OK);
    assert_eq!(f.init_status(0.0, None), FMI2_WARNING);
    let w = f.warnings();
    assert!(w.len() == 1 && w[0].contains("171.499x farther apart"), "{w:?}");
    assert!(f.messages().iter().all(|m| !m.contains("scene riemann (")), "the info lines stay off: {:?}", f.messages());
}

/// The start values of `particles` (-1) and `geometry` (default) are each scene's own
/// defaults, as on the command line: free_air with nothing else set runs spherical at 20
/// shells per charge radius, bitwise as with both set; the tubes run planar at 400; 0 and 1
/// particles are refused with the allowed values.
#[test]
fn particles_and_geometry_start_as_the_scenes_own_defaults() {
    use crate::geometry::Geometry;
    let free_air = variables::scene_value(SceneKind::FreeAir);
    let own = SceneKind::FreeAir.defaults();
    assert_eq!((own.geometry, own.particles), (Geometry::Spherical, 20));
    let implicit = twin_outputs("implicit", &[(Var::Scene, free_air)], 2e-4);
    let explicit =
        [(Var::Scene, free_air), (Var::Geometry, variables::geometry_value(Geometry::Spherical)), (Var::Particles, own.particles as i32)];
    assert_eq!(implicit, twin_outputs("explicit", &explicit, 2e-4));
    // Not what planar or another resolution gives.
    let planar = [(Var::Scene, free_air), (Var::Geometry, variables::geometry_value(Geometry::Planar)), (Var::Particles, 20)];
    assert_ne!(implicit, twin_outputs("planar", &planar, 2e-4));
    assert_ne!(implicit, twin_outputs("n10", &[(Var::Scene, free_air), (Var::Particles, 10)], 2e-4));
    // sod: planar at 400 per unit length, the command line's defaults.
    let sod = variables::scene_value(SceneKind::Sod);
    let f = Fmu::new("sod-default");
    assert_eq!(f.set_int(Var::Scene, sod), FMI2_OK);
    assert_eq!(f.setup(0.0, Some(0.2)), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_OK, "{:?}", f.messages());
    let params = SceneParams { particles: SceneKind::Sod.defaults().particles, t_end: Some(0.2), ..Default::default() };
    let scene = crate::scenes::build(SceneKind::Sod, &params).unwrap();
    let sim = Simulation::new(scene.setup, SchemeConfig::default()).unwrap();
    assert_eq!(f.int(Var::ParticleCount) as usize, sim.particles().len());
    // 0 and 1 fall in the gap between -1 and 2.
    for bad in [0, 1] {
        let f = Fmu::new("gap");
        assert_eq!(f.set_int(Var::Particles, bad), FMI2_ERROR);
        let m = f.last_error();
        assert!(m.contains(&format!("particles = {bad} is out of range (allowed: -1, or 2 <= particles <= 10000000)")), "{m}");
    }
}

#[test]
fn integer_twins_are_range_checked_and_must_agree() {
    use variables::EnumType;
    let f = Fmu::new("twins");
    for t in EnumType::ALL {
        let n = t.max_value();
        for bad in [-1, n + 1] {
            assert_eq!(f.set_int(Var::EnumId(t), bad), FMI2_ERROR);
            let m = f.last_error();
            assert!(m.contains(&format!("{} = {bad} is out of range (allowed: 0 <= {} <= {n})", t.twin_name(), t.twin_name())), "{m}");
            assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
        }
    }
    // scene = sod, scene_id = 2 (sjogreen): they disagree.
    assert_eq!(f.set_int(Var::Scene, variables::scene_value(SceneKind::Sod)), FMI2_OK);
    assert_eq!(f.set_int(Var::EnumId(EnumType::Scene), 2), FMI2_OK);
    assert_eq!(f.setup(0.0, Some(0.1)), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
    let m = f.last_error();
    assert!(m.contains("scene_id = 2 and scene = 1 disagree"), "{m}");
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // The Enumeration written with its start value (a master that writes every start value)
    // counts as not set: the twin chooses.
    let start = variables::scene_value(crate::scenes::DEFAULT_SCENE);
    assert_eq!(f.set_int(Var::Scene, start), FMI2_OK);
    assert_eq!(f.set_int(Var::EnumId(EnumType::Scene), 1), FMI2_OK);
    assert_eq!(f.set_int(Var::Particles, 50), FMI2_OK);
    f.init(0.0, Some(0.1));
    assert_eq!(f.int(Var::Scene), 1);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // scene_id alone: after initialisation `scene` reads the item it chose.
    assert_eq!(f.set_int(Var::EnumId(EnumType::Scene), 2), FMI2_OK);
    assert_eq!(f.set_int(Var::Particles, 50), FMI2_OK);
    assert_eq!(f.setup(0.0, Some(0.1)), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_OK, "{}", f.last_error());
    assert_eq!(f.int(Var::Scene), 2);
    assert_eq!(f.int(Var::EnumId(EnumType::Scene)), 2);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
}

/// Every status other than fmi2OK comes with a message, whatever the logging switch and
/// the categories (docs/fmi.md §4): an unknown category is a warning that names it, also
/// when it leaves no category enabled and when logging is off.
#[test]
fn a_warning_is_told_whatever_the_logging_switch() {
    let f = Fmu::new("warn");
    for on in [1, 0] {
        let cats = [c"bogusCategory".as_ptr()];
        assert_eq!(unsafe { fmi2SetDebugLogging(f.c, on, 1, cats.as_ptr()) }, FMI2_WARNING);
        let log = f.env.log.lock().unwrap();
        let told = log.iter().filter(|(s, _, m)| *s == FMI2_WARNING && m.contains("bogusCategory")).count();
        assert_eq!(told, if on == 1 { 1 } else { 2 }, "loggingOn = {on}: {log:?}");
    }
}

// --- the step budget ---------------------------------------------------------------------

/// max_steps bounds the work of a run: a doStep that would take the run past it is discarded
/// (fmi2Discard, the instance unchanged, the log naming max_steps); with room to spare the
/// same step succeeds, bitwise as with the default budget.
#[test]
fn a_run_past_max_steps_is_discarded_unchanged() {
    let f = Fmu::new("budget");
    sod(&f, 400);
    assert_eq!(f.set_int(Var::MaxSteps, 50), FMI2_OK);
    f.init(0.0, Some(0.25));
    let before = f.outputs();
    assert_eq!(f.step(0.0, 0.25), FMI2_DISCARD);
    let m = f.messages().join("\n");
    assert!(m.contains("beyond the budget of 50") && m.contains("larger max_steps"), "{m}");
    let mut last = -1.0;
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut last) }, FMI2_OK);
    assert_eq!(last, 0.0);
    assert_eq!(f.outputs(), before);
    // Room to spare: the step is taken, as with the default budget.
    let run = |budget: Option<i32>| {
        let g = Fmu::new("budget-ok");
        sod(&g, 400);
        if let Some(b) = budget {
            assert_eq!(g.set_int(Var::MaxSteps, b), FMI2_OK);
        }
        g.init(0.0, Some(0.25));
        assert_eq!(g.step(0.0, 0.25), FMI2_OK, "{:?}", g.messages());
        (g.int(Var::StepCount), g.outputs())
    };
    let (steps, out) = run(Some(2_000));
    assert!(steps > 100 && steps < 2_000, "{steps}");
    assert_eq!(out, run(None).1);
    assert_eq!(f.set_int(Var::MaxSteps, 0), FMI2_ERROR);
    // The budget is the run's, not a step's: communication steps of a substep or two each
    // are stopped at the run's 100th substep (the first check past 50), and again after a
    // restored state (the budget is not part of it).
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    sod(&f, 400);
    assert_eq!(f.set_int(Var::MaxSteps, 50), FMI2_OK);
    f.init(0.0, Some(0.25));
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut state) }, FMI2_OK);
    let h = 1e-3;
    for _round in 0..2 {
        let mut k = 0;
        let status = loop {
            let s = f.step(k as f64 * h, h);
            if s != FMI2_OK || k == 249 {
                break s;
            }
            k += 1;
        };
        assert_eq!(status, FMI2_DISCARD, "after {k} steps");
        let steps = f.int(Var::StepCount);
        assert!((50..100).contains(&steps), "{steps} substeps when the budget stopped the run");
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, state) }, FMI2_OK);
    }
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut state) }, FMI2_OK);
}

/// A status kind that is not provided is fmi2Discard, logged once by name.
#[test]
fn an_unavailable_status_kind_is_named_in_the_log() {
    let f = Fmu::new("status");
    sod(&f, 50);
    f.init(0.0, None);
    let mut x = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, 0, &mut x) }, FMI2_DISCARD);
    let m = f.messages().join("\n");
    assert!(m.contains("fmi2GetRealStatus: status kind fmi2DoStepStatus is not available here"), "{m}");
    assert!(!m.contains("fmi2GetRealStatus: fmi2GetRealStatus"), "{m}");
    let mut b = 0;
    assert_eq!(unsafe { fmi2GetBooleanStatus(f.c, 7, &mut b) }, FMI2_DISCARD);
    let m = f.messages().join("\n");
    assert!(m.contains("fmi2GetBooleanStatus: status kind 7 (not an fmi2StatusKind) is not available here"), "{m}");
}

/// A run that starts and stops at negative times ends on its stop time with fmi2OK: the
/// round-off allowance of "past the modelled time" holds whatever the sign of the time.
#[test]
fn negative_times_reach_the_stop_time_without_a_warning() {
    for (t0, t1) in [(-0.5, -0.25), (-10.0, -9.97), (-0.04, -0.01), (0.1, 0.13)] {
        let f = Fmu::new("negative-time");
        sod(&f, 50);
        f.init(t0, Some(t1));
        assert_eq!(f.step(t0, t1 - t0), FMI2_OK, "{t0} -> {t1}: {:?}", f.messages());
    }
}

/// charge_energy is free in the scenes that ignore it (sod, free_air tnt): lowering it after
/// initialisation is taken and changes nothing; where it is used (charge) a fall is an error.
#[test]
fn an_ignored_charge_energy_may_fall() {
    let run = |lower: bool| {
        let f = Fmu::new("ignored-energy");
        sod(&f, 50);
        f.init(0.0, Some(0.2));
        assert_eq!(f.step(0.0, 0.1), FMI2_OK);
        if lower {
            assert_eq!(f.set_real(Var::ChargeEnergy, 0.0), FMI2_OK, "{}", f.last_error());
            assert_eq!(f.real(Var::ChargeEnergy), 0.0);
        }
        assert_eq!(f.step(0.1, 0.1), FMI2_OK);
        f.outputs()
    };
    assert_eq!(run(true), run(false));
    let f = Fmu::new("used-energy");
    small_charge(&f);
    f.init(0.0, Some(1e-4));
    assert_eq!(f.step(0.0, 5e-5), FMI2_OK);
    assert_eq!(f.set_real(Var::ChargeEnergy, 0.0), FMI2_ERROR);
    assert!(f.last_error().contains("charge_energy must not fall"), "{}", f.last_error());
}

/// A NULL array with a count names the count of that function.
#[test]
fn a_null_category_list_names_n_categories() {
    let f = Fmu::new("categories");
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 1, std::ptr::null()) }, FMI2_ERROR);
    assert!(f.last_error().contains("categories is NULL but nCategories = 1"), "{}", f.last_error());
}

/// A limiter at order 1 is logged as having no effect; a charge.radius out of range is an
/// error with tnt too (which ignores any valid one, with a note).
#[test]
fn settings_without_effect_are_logged_and_bad_radii_refused() {
    use crate::config::Limiter;
    let f = Fmu::new("no-effect");
    sod(&f, 50);
    assert_eq!(f.set_int(Var::Order, 1), FMI2_OK);
    assert_eq!(f.set_int(Var::Limiter, variables::limiter_value(Limiter::Minmod)), FMI2_OK);
    f.init(0.0, Some(0.1));
    let m = f.messages().join("\n");
    assert!(m.contains("limiter = minmod has no effect at order = 1"), "{m}");
    for (radius, ok) in [(-5.0, false), (0.0, false), (0.2, true)] {
        assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
        free_air_wall(&f, 10, 0.0);
        assert_eq!(f.set_real(Var::ChargeRadius, radius), FMI2_OK);
        assert_eq!(f.setup(0.0, Some(1e-4)), FMI2_OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
        let s = unsafe { fmi2ExitInitializationMode(f.c) };
        let m = f.messages().join("\n");
        if ok {
            assert_eq!(s, FMI2_OK, "{m}");
            assert!(m.contains("charge.radius = 0.2 is ignored by charge.model = tnt"), "{m}");
        } else {
            assert_eq!(s, FMI2_ERROR, "{radius}");
            assert!(f.last_error().contains(&format!("charge.radius = {radius}")), "{}", f.last_error());
        }
    }
}

/// Every unit of the UnitDefinitions is some variable's, and every variable's unit is defined.
#[test]
fn the_unit_definitions_are_exactly_the_units_used() {
    use std::collections::BTreeSet;
    let used: BTreeSet<&str> = variables::variables()
        .iter()
        .filter_map(|d| match d.kind {
            variables::Kind::Real { unit, .. } => unit,
            _ => None,
        })
        .collect();
    let defined: BTreeSet<&str> = variables::UNITS.iter().map(|(n, _)| *n).collect();
    assert_eq!(used, defined);
}

/// A probe inside the charge (free_air tnt) is a warning at initialisation: logged with
/// status fmi2Warning in logStatusWarning, and fmi2ExitInitializationMode returns fmi2Warning
/// (the run goes on).
#[test]
fn a_probe_inside_the_charge_is_noted() {
    let f = Fmu::new("probe-in-charge");
    free_air_wall(&f, 10, 0.0);
    assert_eq!(f.set_real(Var::ProbePosition(0), 0.01), FMI2_OK);
    // (The automatic ones then lie at k/8 of the farthest explicit one, 2 m: outside.)
    assert_eq!(f.set_real(Var::ProbePosition(7), 2.0), FMI2_OK);
    assert_eq!(f.init_status(0.0, Some(1e-5)), FMI2_WARNING);
    assert_eq!(f.warnings().len(), 1, "{:?}", f.messages());
    assert_eq!(f.step(0.0, 1e-5), FMI2_OK);
    let m = f.warnings().join("\n");
    assert!(m.contains("probe[1].position = 0.01 m lies inside the charge, whose edge is at 0.052712 m"), "{m}");
    assert!(!m.contains("probe[2].position ="), "{m}");
}

/// The start time of fmi2SetupExperiment only shifts the clock: the programmed burn and the
/// afterburn window count from the detonation at the start, substeps are added to the time
/// since the start (not to a large absolute time), and arrival times come out as master
/// times. Runs started at 0.75 s and 1000 s give the outputs of the run started at 0, up to
/// the round-off of the master's communication points t0 + k h (the arrivals less t0).
#[test]
fn a_start_time_only_shifts_the_clock() {
    let h = 1e-5;
    let steps = 40;
    let run = |t0: f64| {
        let f = Fmu::new("start-time");
        free_air_wall(&f, 10, 0.6);
        assert_eq!(f.set_real(Var::AfterburnEnergy, 2e9), FMI2_OK);
        assert_eq!(f.set_real(Var::AfterburnStart, 2e-5), FMI2_OK);
        assert_eq!(f.set_real(Var::AfterburnEnd, 1e-4), FMI2_OK);
        f.init(t0, Some(t0 + steps as f64 * h));
        let mut t = t0;
        for k in 1..=steps {
            let next = t0 + k as f64 * h;
            assert_eq!(f.step(t, next - t), FMI2_OK, "t0 = {t0}: {:?}", f.messages());
            t = next;
        }
        let probes: Vec<[f64; 4]> = (0..3)
            .map(|k| {
                let at = |field| f.real(Var::Probe(k, field));
                [at(ProbeField::PeakPressure), at(ProbeField::Impulse), at(ProbeField::Pressure), at(ProbeField::ArrivalTime) - t0]
            })
            .collect();
        let wall = [f.real(Var::WallPeakPressure), f.real(Var::WallImpulse), f.real(Var::WallArrivalTime) - t0];
        (probes, wall, f.real(Var::TotalEnergy))
    };
    let (p0, w0, e0) = run(0.0);
    assert!(p0.iter().all(|p| p[3] > 0.0), "the blast reaches every probe: {p0:?}");
    assert!(w0[2] > 0.0, "and the wall: {w0:?}");
    for t0 in [0.75, 1e3] {
        let (p, w, e) = run(t0);
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
        let mut worst = rel(e, e0);
        for (a, b) in p.iter().zip(&p0) {
            for j in 0..4 {
                worst = worst.max(rel(a[j], b[j]));
            }
        }
        for j in 0..3 {
            worst = worst.max(rel(w[j], w0[j]));
        }
        println!("start time {t0}: largest relative difference from the run started at 0: {worst:.2e}");
        assert!(worst < 1e-6, "start time {t0}: {worst:e}");
    }
}
