//! The FMI 2.0 Co-Simulation interface of `Sdof.fmu`: the common and Co-Simulation
//! functions (34 symbols, no Model Exchange).
//!
//! * Every function taking an instance runs through [`with`]: a null or foreign pointer is
//!   refused (magic number), the call is checked against the allowed states of the FMI 2.0
//!   Co-Simulation state machine (spec. 4.2.4), the body runs inside `catch_unwind` (no panic
//!   crosses the C boundary), and an fmi2Error makes the instance error-state until
//!   fmi2Reset (or fmi2SetFMUstate of a state saved before).
//! * Warnings, errors and discards are always logged, naming the function, the variable, its
//!   value and the allowed range; `logEvents` messages only with debug logging on. An unknown
//!   category given to fmi2SetDebugLogging is ignored with fmi2Warning.
//! * Parameters (fixed) are set in Instantiated or InitializationMode; each value is checked
//!   on its own at fmi2SetReal (finite, within the `min` / `max` of the variable table), the
//!   combination at fmi2ExitInitializationMode (`|initial_displacement| <= yield_resistance /
//!   stiffness`), which also refuses initial outputs that are not finite.
//!   The input `pressure` is set in those states and at communication points; a non-finite
//!   value is an fmi2Error. It is held constant over the following fmi2DoStep.
//! * fmi2DoStep integrates exactly ([`crate::model`]); a step whose result is not finite, or
//!   that would need more than [`crate::model::MAX_WORK`] pieces, is refused with fmi2Discard
//!   and leaves the state unchanged (StepFailed). A step ending after the stop time of
//!   fmi2SetupExperiment by more than round-off (relative 1e-12) is an fmi2Error.
//! * Serialized FMU states carry an FNV-1a 64 checksum and are validated like fmi2SetReal
//!   values before they are accepted.

#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc)]

use crate::model::{Params, State};
use crate::model_description::{LOG_CATEGORIES, fnv1a64, guid};
use crate::variables::{Causality, Id, VARIABLES, by_vr, default_params, num, parameter, parameter_mut};
use std::cell::{Cell, RefCell};
use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Once;

/// `fmi2Component`.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean`.
pub type fmi2Boolean = c_int;
/// `fmi2String`.
pub type fmi2String = *const c_char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;
/// `fmi2Status` (a C enum: kept as an integer, never a Rust enum, so that no value is UB).
pub type fmi2Status = c_uint;
/// `fmi2Type`.
pub type fmi2Type = c_uint;
/// `fmi2StatusKind`.
pub type fmi2StatusKind = c_uint;

/// fmi2OK.
pub const OK: fmi2Status = 0;
/// fmi2Warning.
pub const WARNING: fmi2Status = 1;
/// fmi2Discard.
pub const DISCARD: fmi2Status = 2;
/// fmi2Error.
pub const ERROR: fmi2Status = 3;
const CO_SIMULATION: fmi2Type = 1;
const LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
const TERMINATED: fmi2StatusKind = 3;

/// The master's logger (C-variadic: always called with the format `"%s"` and one argument).
pub type fmi2CallbackLogger = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>;

/// `fmi2CallbackFunctions` (copied at fmi2Instantiate; memory callbacks are not used).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// logger.
    pub logger: fmi2CallbackLogger,
    /// allocateMemory.
    pub allocateMemory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// freeMemory.
    pub freeMemory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// stepFinished.
    pub stepFinished: Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>,
    /// componentEnvironment.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

const MAGIC: u64 = 0x5344_4f46_494e_5354; // "SDOFINST"
/// The relative round-off by which a step may end after the stop time of fmi2SetupExperiment.
pub const STOP_TIME_ROUND_OFF: f64 = 1e-12;
const STATE_MAGIC: u64 = 0x5344_4f46_5354_4154; // "SDOFSTAT"

/// States of the Co-Simulation state machine (bits for the allowed-state masks).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fsm {
    /// After fmi2Instantiate / fmi2Reset.
    Instantiated = 1,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode = 2,
    /// Ready for fmi2DoStep.
    StepComplete = 4,
    /// fmi2DoStep returned fmi2Discard.
    StepFailed = 8,
    /// After fmi2Terminate.
    Terminated = 16,
    /// After an fmi2Error.
    Error = 32,
}

const INST: u32 = 1;
const INIT: u32 = 2;
const DONE: u32 = 4;
const FAIL: u32 = 8;
const TERM: u32 = 16;
const ERR: u32 = 32;
const ANY: u32 = INST | INIT | DONE | FAIL | TERM | ERR;
const READ: u32 = INIT | DONE | FAIL | TERM | ERR;
const STATUS: u32 = DONE | FAIL | TERM;

/// What the instance saves and restores (FMU states are boxed copies of it).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Snapshot {
    fsm: Fsm,
    params: Params,
    pressure: f64,
    start_time: f64,
    state: State,
}

impl Snapshot {
    fn new() -> Snapshot {
        let params = default_params();
        Snapshot { fsm: Fsm::Instantiated, params, pressure: 0.0, start_time: 0.0, state: State::initial(&params, 0.0) }
    }

    /// The state the outputs are computed from (in InitializationMode: from the current parameters).
    fn current(&self) -> State {
        if matches!(self.fsm, Fsm::Instantiated | Fsm::InitializationMode) {
            State::initial(&self.params, self.start_time)
        } else {
            self.state
        }
    }

    fn force(&self) -> f64 {
        self.params.area * (self.pressure - self.params.ambient_pressure)
    }

    fn get(&self, id: Id) -> f64 {
        let p = &self.params;
        if let Some(v) = parameter(p, id) {
            return v;
        }
        let o = self.current().outputs(p);
        match id {
            Id::Mass
            | Id::Stiffness
            | Id::Damping
            | Id::DampingRatio
            | Id::YieldResistance
            | Id::Area
            | Id::AmbientPressure
            | Id::InitialDisplacement
            | Id::InitialVelocity => unreachable!("a parameter, read by variables::parameter"),
            Id::Pressure => self.pressure,
            Id::Displacement => o.displacement,
            Id::Velocity => o.velocity,
            Id::Resistance => o.resistance,
            Id::MaxDisplacement => o.max_displacement,
            Id::Ductility => o.ductility,
            Id::PlasticDisplacement => o.plastic_displacement,
            Id::KineticEnergy => o.kinetic_energy,
            Id::StrainEnergy => o.strain_energy,
            Id::DissipatedEnergy => o.dissipated_energy,
            Id::ExternalWork => o.external_work,
        }
    }

    fn slot(&mut self, id: Id) -> Option<&mut f64> {
        match id {
            Id::Pressure => Some(&mut self.pressure),
            _ => parameter_mut(&mut self.params, id),
        }
    }

    /// The snapshot as little-endian f64s after a tag, followed by the FNV-1a 64 checksum of
    /// everything before it (fmi2SerializeFMUstate).
    fn to_bytes(self) -> Vec<u8> {
        let (p, s) = (&self.params, &self.state);
        let fields = [
            self.fsm as u32 as f64,
            p.mass,
            p.stiffness,
            p.damping,
            p.damping_ratio,
            p.yield_resistance,
            p.area,
            p.ambient_pressure,
            p.initial_displacement,
            p.initial_velocity,
            self.pressure,
            self.start_time,
            s.time,
            s.plastic,
            s.elastic,
            s.velocity,
            s.regime as f64,
            s.max_abs,
            s.external_work,
            s.plastic_work,
            s.damping_work,
        ];
        let mut b = SERIAL_MAGIC.to_le_bytes().to_vec();
        for f in fields {
            b.extend_from_slice(&f.to_le_bytes());
        }
        let sum = checksum(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// The snapshot of [`Snapshot::to_bytes`]: refused when the size, the tag or the checksum
    /// differ, or when the content fails [`Snapshot::validate`].
    fn from_bytes(b: &[u8]) -> Result<Snapshot, String> {
        if b.len() != SERIALIZED_SIZE || b[..8] != SERIAL_MAGIC.to_le_bytes() {
            return Err(format!("not a serialized Sdof state ({} bytes; expected {SERIALIZED_SIZE} starting with the Sdof tag)", b.len()));
        }
        let (payload, tail) = b.split_at(SERIALIZED_SIZE - 8);
        let (stored, computed) = (u64::from_le_bytes(tail.try_into().expect("8 bytes")), checksum(payload));
        if stored != computed {
            return Err(format!(
                "the serialized state is corrupted: its checksum is {stored:#018x}, its content hashes to {computed:#018x} (FNV-1a 64)"
            ));
        }
        let f: Vec<f64> = payload[8..].chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
        let fsm = [Fsm::Instantiated, Fsm::InitializationMode, Fsm::StepComplete, Fsm::StepFailed, Fsm::Terminated, Fsm::Error]
            .into_iter()
            .find(|s| *s as u32 as f64 == f[0])
            .ok_or("bad state-machine state in the serialized state")?;
        let params = Params {
            mass: f[1],
            stiffness: f[2],
            damping: f[3],
            damping_ratio: f[4],
            yield_resistance: f[5],
            area: f[6],
            ambient_pressure: f[7],
            initial_displacement: f[8],
            initial_velocity: f[9],
        };
        let regime = [-1i8, 0, 1]
            .into_iter()
            .find(|r| *r as f64 == f[16])
            .ok_or_else(|| format!("the serialized state has regime = {}: it must be -1, 0 or 1", f[16]))?;
        let state = State {
            time: f[12],
            plastic: f[13],
            elastic: f[14],
            velocity: f[15],
            regime,
            max_abs: f[17],
            external_work: f[18],
            plastic_work: f[19],
            damping_work: f[20],
        };
        let snap = Snapshot { fsm, params, pressure: f[10], start_time: f[11], state };
        snap.validate().map_err(|m| format!("the serialized state is refused: {m}"))?;
        Ok(snap)
    }

    /// What a state of an instance always satisfies: every parameter and the input as
    /// fmi2SetReal checks them, a finite start time and finite state; once initialised
    /// (StepComplete, StepFailed, Terminated) also the combination of fmi2ExitInitializationMode,
    /// `|u| <= x_e` and finite outputs.
    fn validate(&self) -> Result<(), String> {
        for v in &VARIABLES {
            let x = match v.causality {
                Causality::Parameter => parameter(&self.params, v.id).expect("a parameter"),
                Causality::Input => self.pressure,
                Causality::Output => continue,
            };
            v.check(x)?;
        }
        if !self.start_time.is_finite() {
            return Err(format!("start time = {} s is not finite", self.start_time));
        }
        if let Some(bad) = self.state.non_finite() {
            return Err(format!("the state is not finite: {bad}"));
        }
        if matches!(self.fsm, Fsm::StepComplete | Fsm::StepFailed | Fsm::Terminated) {
            let p = &self.params;
            p.validate()?;
            let (u, xe) = (self.state.elastic, p.yield_displacement());
            if u.abs() > xe {
                return Err(format!("the elastic deformation u = {} m is beyond the yield displacement x_e = {} m", num(u), num(xe)));
            }
            if let Some(bad) = self.state.outputs(p).non_finite() {
                return Err(format!("an output is not finite: {bad}"));
            }
        }
        Ok(())
    }
}

/// Bytes of a serialized state: tag + 21 f64 + checksum.
pub const SERIALIZED_SIZE: usize = 8 + 21 * 8 + 8;

/// Tag of a serialized state (its format: the tag, 21 f64, the checksum).
const SERIAL_MAGIC: u64 = 0x5344_4f46_5345_5232; // "SDOFSER2"

/// The checksum of a serialized state: FNV-1a 64 (offset basis 0xcbf29ce484222325) of the
/// bytes before it. A single changed bit always changes it (each step of FNV-1a is a bijection).
fn checksum(payload: &[u8]) -> u64 {
    fnv1a64(0xcbf2_9ce4_8422_2325, payload)
}

#[repr(C)]
struct Instance {
    magic: u64,
    name: CString,
    callbacks: fmi2CallbackFunctions,
    logging: bool,
    /// Bit k: LOG_CATEGORIES[k] enabled (with `logging`).
    categories: u32,
    /// The stop time of fmi2SetupExperiment, if defined: no step may end after it (FMI 2.0,
    /// fmi2SetupExperiment: "If the environment tries to compute past stopTime the FMU has
    /// to return fmi2Error"). Not part of an FMU state; fmi2Reset clears it.
    stop_time: Option<f64>,
    s: Snapshot,
}

impl Instance {
    fn log(&self, status: fmi2Status, category: &str, msg: &str) {
        // A status other than fmi2OK is always told (as SphBlast.fmu does).
        let always = status >= WARNING;
        let k = LOG_CATEGORIES.iter().position(|(n, _)| *n == category).unwrap_or(0);
        if !(always || self.logging && self.categories & (1 << k) != 0) {
            return;
        }
        log_to(&self.callbacks, &self.name, status, category, msg);
    }
}

fn log_to(cb: &fmi2CallbackFunctions, name: &CStr, status: fmi2Status, category: &str, msg: &str) {
    let Some(logger) = cb.logger else { return };
    let cat = CString::new(category).unwrap_or_default();
    let m = CString::new(msg.replace('\0', " ")).unwrap_or_default();
    // SAFETY: the master's logger, with a "%s" format and one C-string argument.
    unsafe { logger(cb.componentEnvironment, name.as_ptr(), status, cat.as_ptr(), c"%s".as_ptr(), m.as_ptr()) };
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(non-string panic)".into())
}

thread_local! {
    /// Is this thread inside [`with`]'s `catch_unwind`? Then a panic's place is kept here for
    /// the log, instead of being printed on the host's stderr. (The model runs on the
    /// caller's thread only, so thread-local state suffices.)
    static IN_GUARD: Cell<bool> = const { Cell::new(false) };
    static PANIC_AT: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Route the panics inside [`with`] to the master's logger: this library's own panic hook (a
/// cdylib carries its own std, so the host's hook is untouched) records where a guarded panic
/// happened and prints nothing; any other panic goes to the hook that was there before.
fn quiet_panics_in_guard() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let before = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            // try_with: a panic while the thread's locals are torn down is not guarded.
            if IN_GUARD.try_with(Cell::get).unwrap_or(false) {
                // The crate's own files only (relative paths): a dependency's path is absolute.
                let at = info.location().filter(|l| !l.file().starts_with('/') && !l.file().contains(':'));
                let _ = PANIC_AT.try_with(|p| *p.borrow_mut() = at.map(|l| format!(" at {}:{}", l.file(), l.line())));
            } else {
                before(info)
            }
        }));
    });
}

/// Runs `f` inside `catch_unwind` with the thread marked as guarded (restoring an outer mark:
/// a logger callback may call into another instance).
fn guarded<T>(f: impl FnOnce() -> T) -> std::thread::Result<T> {
    quiet_panics_in_guard();
    let outer = IN_GUARD.with(|g| g.replace(true));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_GUARD.with(|g| g.set(outer));
    r
}

/// " at FILE:LINE" of the last guarded panic on this thread, if it was in the crate's files.
fn panic_location() -> String {
    PANIC_AT.with(|p| p.borrow_mut().take()).unwrap_or_default()
}

/// A failure: fmi2Discard or fmi2Error, with the message to log.
enum Fail {
    Discard(String),
    Error(String),
}

type Op = Result<fmi2Status, Fail>;

fn error<T>(m: impl Into<String>) -> Result<T, Fail> {
    Err(Fail::Error(m.into()))
}

fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Instance>()) {
        return None;
    }
    // SAFETY: best effort for foreign pointers (the first word); ours come from Box::into_raw
    // and keep the magic until fmi2FreeInstance. FMI 2.0 forbids concurrent calls on one instance.
    unsafe {
        if std::ptr::read_volatile(c as *const u64) != MAGIC {
            return None;
        }
        Some(&mut *(c as *mut Instance))
    }
}

/// The guard around every function taking an instance.
fn with(c: fmi2Component, name: &str, allowed: u32, body: impl FnOnce(&mut Instance) -> Op) -> fmi2Status {
    let Some(inst) = instance(c) else { return ERROR };
    if allowed & inst.s.fsm as u32 == 0 {
        let hint = if inst.s.fsm == Fsm::Error { " (the instance is in the error state: call fmi2Reset)" } else { "" };
        inst.log(ERROR, "logStatusError", &format!("{name}: not allowed in state {:?}{hint}", inst.s.fsm));
        inst.s.fsm = Fsm::Error;
        return ERROR;
    }
    match guarded(|| body(inst)) {
        Ok(Ok(s)) => s,
        Ok(Err(Fail::Discard(m))) => {
            inst.log(DISCARD, "logStatusDiscard", &format!("{name}: {m}"));
            DISCARD
        }
        Ok(Err(Fail::Error(m))) => {
            inst.log(ERROR, "logStatusError", &format!("{name}: {m}"));
            inst.s.fsm = Fsm::Error;
            ERROR
        }
        Err(p) => {
            let at = panic_location();
            inst.log(ERROR, "logStatusError", &format!("{name}: internal panic{at}: {}", panic_message(&*p)));
            inst.s.fsm = Fsm::Error;
            ERROR
        }
    }
}

/// The name of the count argument that goes with the array argument `what`.
fn count_name(what: &str) -> &'static str {
    if what == "categories" { "nCategories" } else { "nvr" }
}

/// A C array: `(NULL, 0)` is empty; NULL with n > 0 is an error.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Fail> {
    match (n, p.is_null()) {
        (0, _) => Ok(&[]),
        (_, true) => error(format!("{what} is NULL but {} = {n}", count_name(what))),
        // SAFETY: the master promises n elements.
        _ => Ok(unsafe { std::slice::from_raw_parts(p, n) }),
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Fail> {
    match (n, p.is_null()) {
        (0, _) => Ok(&mut []),
        (_, true) => error(format!("{what} is NULL but {} = {n}", count_name(what))),
        // SAFETY: the master promises n elements.
        _ => Ok(unsafe { std::slice::from_raw_parts_mut(p, n) }),
    }
}

fn no_vars(kind: &str, vr: &[fmi2ValueReference]) -> Op {
    match vr.first() {
        None => Ok(OK),
        Some(v) => error(format!("this FMU has no {kind} variables (value reference {v}); all its variables are Real")),
    }
}

/// `fmi2GetTypesPlatform`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: Co-Simulation only; the GUID must be this binary's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = (fmuResourceLocation, visible);
    let r = guarded(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, provided by the master for the lifetime of the call; copied.
        let cb = unsafe { *functions };
        let name = if instanceName.is_null() { CString::default() } else { unsafe { CStr::from_ptr(instanceName) }.to_owned() };
        let fail = |m: &str| {
            log_to(&cb, &name, ERROR, "logStatusError", &format!("fmi2Instantiate: {m}"));
            std::ptr::null_mut()
        };
        if instanceName.is_null() || name.is_empty() {
            return fail("instanceName is NULL or empty");
        }
        if fmuType != CO_SIMULATION {
            return fail(&format!("fmuType = {fmuType}: this FMU supports Co-Simulation (fmi2CoSimulation = 1) only"));
        }
        let g = if fmuGUID.is_null() { String::new() } else { unsafe { CStr::from_ptr(fmuGUID) }.to_string_lossy().into_owned() };
        if g != guid() {
            return fail(&format!("GUID {g:?} does not match this binary's {:?}: modelDescription.xml and binary differ", guid()));
        }
        let inst = Box::new(Instance {
            magic: MAGIC,
            name,
            callbacks: cb,
            logging: loggingOn != 0,
            categories: u32::MAX,
            stop_time: None,
            s: Snapshot::new(),
        });
        inst.log(OK, "logEvents", &format!("fmi2Instantiate: Sdof {} instantiated", guid()));
        Box::into_raw(inst) as fmi2Component
    });
    r.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = guarded(|| {
        if let Some(inst) = instance(c) {
            inst.magic = 0;
            // SAFETY: ours (magic matched), from Box::into_raw.
            drop(unsafe { Box::from_raw(inst as *mut Instance) });
        }
    });
}

/// `fmi2SetDebugLogging`: `nCategories = 0` enables (or disables) all categories.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with(c, "fmi2SetDebugLogging", ANY, |inst| {
        let cats = unsafe { slice(categories, nCategories, "categories") }?;
        let mut mask = if cats.is_empty() { u32::MAX } else { 0 };
        let mut unknown = Vec::new();
        for &p in cats {
            if p.is_null() {
                return error("a category is NULL");
            }
            let n = unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
            match LOG_CATEGORIES.iter().position(|(c, _)| *c == n) {
                Some(k) => mask |= 1 << k,
                None => unknown.push(n),
            }
        }
        inst.logging = loggingOn != 0;
        inst.categories = mask;
        if unknown.is_empty() {
            return Ok(OK);
        }
        // FMI 2.0 leaves the category names to the FMU: an unknown one is ignored, not fatal.
        let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
        inst.log(
            WARNING,
            "logStatusWarning",
            &format!("fmi2SetDebugLogging: unknown log categories {unknown:?} ignored; the categories are {known:?}"),
        );
        Ok(WARNING)
    })
}

/// `fmi2SetupExperiment`: the start time, and the stop time no step may pass (the tolerance
/// is not used).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let _ = (toleranceDefined, tolerance);
    with(c, "fmi2SetupExperiment", INST, |inst| {
        if !startTime.is_finite() {
            return error(format!("startTime = {startTime} must be finite"));
        }
        if stopTimeDefined != 0 && (stopTime.is_nan() || stopTime < startTime) {
            return error(format!("stopTime = {stopTime} is before startTime = {startTime}"));
        }
        inst.s.start_time = startTime;
        inst.stop_time = (stopTimeDefined != 0).then_some(stopTime);
        Ok(OK)
    })
}

/// `fmi2EnterInitializationMode`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2EnterInitializationMode", INST, |inst| {
        inst.s.fsm = Fsm::InitializationMode;
        Ok(OK)
    })
}

/// `fmi2ExitInitializationMode`: the parameters are checked together; the state is set up.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2ExitInitializationMode", INIT, |inst| {
        inst.s.params.validate().or_else(error)?;
        let p = &inst.s.params;
        let state = State::initial(p, inst.s.start_time);
        if let Some(bad) = state.outputs(p).non_finite() {
            return error(format!(
                "the initial {bad} is not finite (mass = {} kg, stiffness = {} N/m, yield_resistance = {} N, initial_displacement = {} m, initial_velocity = {} m/s)",
                num(p.mass),
                num(p.stiffness),
                num(p.yield_resistance),
                num(p.initial_displacement),
                num(p.initial_velocity)
            ));
        }
        inst.s.state = state;
        inst.s.fsm = Fsm::StepComplete;
        let p = &inst.s.params;
        let w = (p.stiffness / p.mass).sqrt();
        inst.log(
            OK,
            "logEvents",
            &format!(
                "fmi2ExitInitializationMode: omega = {w} rad/s (T = {} s), zeta = {}, x_e = R_u/K = {} m",
                2.0 * std::f64::consts::PI / w,
                p.c() / (2.0 * (p.stiffness * p.mass).sqrt()),
                p.yield_displacement()
            ),
        );
        Ok(OK)
    })
}

/// `fmi2Terminate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Terminate", DONE | FAIL, |inst| {
        inst.s.fsm = Fsm::Terminated;
        Ok(OK)
    })
}

/// `fmi2Reset`: back to the state after fmi2Instantiate (start values).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Reset", ANY, |inst| {
        inst.s = Snapshot::new();
        inst.stop_time = None;
        Ok(OK)
    })
}

/// `fmi2GetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
    with(c, "fmi2GetReal", READ, |inst| {
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        let out = unsafe { slice_mut(value, nvr, "value") }?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let Some(v) = by_vr(*r) else { return error(format!("unknown value reference {r}")) };
            *o = inst.s.get(v.id);
        }
        Ok(OK)
    })
}

/// `fmi2SetReal`: parameters before fmi2ExitInitializationMode, `pressure` also at
/// communication points; each value checked against its range.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
    with(c, "fmi2SetReal", INST | INIT | DONE, |inst| {
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        let vals = unsafe { slice(value, nvr, "value") }?;
        for (r, &x) in vr.iter().zip(vals) {
            let Some(v) = by_vr(*r) else { return error(format!("unknown value reference {r}")) };
            match v.causality {
                Causality::Output => return error(format!("{} (VR {r}) is an output and cannot be set", v.name)),
                Causality::Parameter if inst.s.fsm == Fsm::StepComplete => {
                    return error(format!("{} is a fixed parameter: set it before fmi2ExitInitializationMode", v.name));
                }
                _ => {}
            }
            v.check(x).or_else(error)?;
            *inst.s.slot(v.id).expect("parameters and inputs have a slot") = x;
        }
        Ok(OK)
    })
}

macro_rules! no_typed_vars {
    ($get:ident, $set:ident, $t:ty, $kind:literal) => {
        #[doc = concat!("`", stringify!($get), "` (no ", $kind, " variables).")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut $t) -> fmi2Status {
            with(c, stringify!($get), READ, |_| {
                unsafe { slice_mut(value, nvr, "value") }?;
                no_vars($kind, unsafe { slice(vr, nvr, "vr") }?)
            })
        }
        #[doc = concat!("`", stringify!($set), "` (no ", $kind, " variables).")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const $t) -> fmi2Status {
            with(c, stringify!($set), INST | INIT | DONE, |_| {
                unsafe { slice(value, nvr, "value") }?;
                no_vars($kind, unsafe { slice(vr, nvr, "vr") }?)
            })
        }
    };
}

no_typed_vars!(fmi2GetInteger, fmi2SetInteger, fmi2Integer, "Integer");
no_typed_vars!(fmi2GetBoolean, fmi2SetBoolean, fmi2Boolean, "Boolean");
no_typed_vars!(fmi2GetString, fmi2SetString, fmi2String, "String");

/// `fmi2GetFMUstate`: a new boxed copy, or an update of `*FMUstate` in place.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    with(c, "fmi2GetFMUstate", ANY, |inst| {
        if FMUstate.is_null() {
            return error("FMUstate is NULL");
        }
        let s = unsafe { *FMUstate };
        if s.is_null() {
            unsafe { *FMUstate = Box::into_raw(Box::new((STATE_MAGIC, inst.s))) as fmi2FMUstate };
        } else {
            *saved(s)? = (STATE_MAGIC, inst.s);
        }
        Ok(OK)
    })
}

fn saved<'a>(s: fmi2FMUstate) -> Result<&'a mut (u64, Snapshot), Fail> {
    if s.is_null() || !(s as usize).is_multiple_of(std::mem::align_of::<(u64, Snapshot)>()) {
        return error("FMUstate is not a state of this FMU");
    }
    // SAFETY: states come from Box::into_raw in fmi2GetFMUstate / fmi2DeSerializeFMUstate.
    let b = unsafe { &mut *(s as *mut (u64, Snapshot)) };
    if b.0 != STATE_MAGIC {
        return error("FMUstate is not a state of this FMU (or was freed)");
    }
    Ok(b)
}

/// `fmi2SetFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with(c, "fmi2SetFMUstate", ANY, |inst| {
        inst.s = saved(FMUstate)?.1;
        Ok(OK)
    })
}

/// `fmi2FreeFMUstate` (`*FMUstate = NULL` afterwards; NULL is a no-op).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    with(c, "fmi2FreeFMUstate", ANY, |_| {
        if FMUstate.is_null() || unsafe { *FMUstate }.is_null() {
            return Ok(OK);
        }
        let b = saved(unsafe { *FMUstate })?;
        b.0 = 0;
        // SAFETY: ours (tag matched), from Box::into_raw.
        drop(unsafe { Box::from_raw(b as *mut (u64, Snapshot)) });
        unsafe { *FMUstate = std::ptr::null_mut() };
        Ok(OK)
    })
}

/// `fmi2SerializedFMUstateSize`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    with(c, "fmi2SerializedFMUstateSize", ANY, |_| {
        saved(FMUstate)?;
        if size.is_null() {
            return error("size is NULL");
        }
        unsafe { *size = SERIALIZED_SIZE };
        Ok(OK)
    })
}

/// `fmi2SerializeFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with(c, "fmi2SerializeFMUstate", ANY, |_| {
        let bytes = saved(FMUstate)?.1.to_bytes();
        if size < bytes.len() {
            return error(format!("size = {size} is smaller than fmi2SerializedFMUstateSize = {}", bytes.len()));
        }
        let out = unsafe { slice_mut(serializedState as *mut u8, size, "serializedState") }?;
        out[..bytes.len()].copy_from_slice(&bytes);
        Ok(OK)
    })
}

/// `fmi2DeSerializeFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, "fmi2DeSerializeFMUstate", ANY, |_| {
        if FMUstate.is_null() {
            return error("FMUstate is NULL");
        }
        let bytes = unsafe { slice(serializedState as *const u8, size, "serializedState") }?;
        let snap = Snapshot::from_bytes(bytes).or_else(error)?;
        let s = unsafe { *FMUstate };
        if s.is_null() {
            unsafe { *FMUstate = Box::into_raw(Box::new((STATE_MAGIC, snap))) as fmi2FMUstate };
        } else {
            *saved(s)? = (STATE_MAGIC, snap);
        }
        Ok(OK)
    })
}

fn unsupported(c: fmi2Component, name: &str, why: &str) -> fmi2Status {
    with(c, name, ANY, |_| error(format!("not supported: {why}")))
}

/// `fmi2GetDirectionalDerivative` (providesDirectionalDerivative="false").
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown);
    unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\"")
}

/// `fmi2SetRealInputDerivatives` (canInterpolateInputs="false").
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\" (the input is held constant over a step)")
}

/// `fmi2GetRealOutputDerivatives` (maxOutputDerivativeOrder="0").
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"")
}

/// `fmi2DoStep`: exact integration over `[t, t + h]` with the pressure held constant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with(c, "fmi2DoStep", DONE, |inst| {
        let (t, h) = (currentCommunicationPoint, communicationStepSize);
        if !(h.is_finite() && h > 0.0) {
            return error(format!("communicationStepSize = {h} s is out of range: it must be finite and > 0"));
        }
        // A master's clock (t0 + k h, or a running sum) and ours differ by round-off: up to
        // 1e-9 |t| + 1e-6 h is the same point, and the master's value is taken.
        let now = inst.s.state.time;
        if !(t.is_finite() && (t - now).abs() <= 1e-9 * now.abs() + 1e-6 * h) {
            return error(format!("currentCommunicationPoint = {t} s is not the FMU's time {now} s (the end of the previous step)"));
        }
        // FMI 2.0 (fmi2SetupExperiment): "if the environment tries to compute past stopTime the
        // FMU has to return fmi2Status = fmi2Error". Only the round-off of the master's clock is
        // allowed: t + h <= stop + 1e-12 max(|stop|, |t + h|) + 1e-300.
        if let Some(stop) = inst.stop_time {
            let end = t + h;
            if end - stop > STOP_TIME_ROUND_OFF * stop.abs().max(end.abs()) + 1e-300 {
                return error(format!(
                    "the step from t = {t} s with h = {h} s ends at {end} s and goes past the stop time {stop} s of fmi2SetupExperiment (by {} s; round-off of relative {STOP_TIME_ROUND_OFF:e} is allowed)",
                    num(end - stop)
                ));
            }
        }
        inst.s.state.time = t;
        let f = inst.s.force();
        let before = inst.s.state.regime;
        if let Err(m) = inst.s.state.step(&inst.s.params, f, h) {
            inst.s.fsm = Fsm::StepFailed;
            return Err(Fail::Discard(format!("t = {t} s: {m}")));
        }
        let after = inst.s.state.regime;
        if after != before {
            inst.log(
                OK,
                "logEvents",
                &format!("fmi2DoStep: t = {} s: regime {before} -> {after} (0 elastic, +-1 yielding)", inst.s.state.time),
            );
        }
        Ok(OK)
    })
}

/// `fmi2CancelStep` (fmi2DoStep never returns fmi2Pending).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsupported(c, "fmi2CancelStep", "canRunAsynchronuously=\"false\": fmi2DoStep never returns fmi2Pending")
}

/// `fmi2GetStatus` (fmi2DoStepStatus is only defined after fmi2Pending: fmi2Discard).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    let _ = value;
    with(c, "fmi2GetStatus", STATUS, |_| {
        Err(Fail::Discard(format!("status kind {s} is not available (fmi2DoStep never returns fmi2Pending)")))
    })
}

/// `fmi2GetRealStatus` (fmi2LastSuccessfulTime).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    with(c, "fmi2GetRealStatus", STATUS, |inst| {
        if s != LAST_SUCCESSFUL_TIME {
            return Err(Fail::Discard(format!("status kind {s} is not available as a Real")));
        }
        if value.is_null() {
            return error("value is NULL");
        }
        unsafe { *value = inst.s.state.time };
        Ok(OK)
    })
}

/// `fmi2GetIntegerStatus` (nothing available).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
    let _ = value;
    with(c, "fmi2GetIntegerStatus", STATUS, |_| Err(Fail::Discard(format!("status kind {s} is not available as an Integer"))))
}

/// `fmi2GetBooleanStatus` (fmi2Terminated: always false).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    with(c, "fmi2GetBooleanStatus", STATUS, |_| {
        if s != TERMINATED {
            return Err(Fail::Discard(format!("status kind {s} is not available as a Boolean")));
        }
        if value.is_null() {
            return error("value is NULL");
        }
        unsafe { *value = 0 };
        Ok(OK)
    })
}

/// `fmi2GetStringStatus` (fmi2PendingStatus is only defined after fmi2Pending: fmi2Discard).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    let _ = value;
    with(c, "fmi2GetStringStatus", STATUS, |_| {
        Err(Fail::Discard(format!("status kind {s} is not available (fmi2DoStep never returns fmi2Pending)")))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

    unsafe extern "C" fn logger(
        _env: *mut c_void,
        _name: fmi2String,
        _status: fmi2Status,
        _category: fmi2String,
        _fmt: fmi2String,
        arg: *const c_char,
    ) {
        LOG.lock().unwrap().push(unsafe { CStr::from_ptr(arg) }.to_string_lossy().into());
    }

    type Fixed = unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);

    #[test]
    fn a_panic_is_logged_with_its_place_and_the_instance_resets() {
        // SAFETY: as in the integration tests, the fixed-argument logger is called through
        // the variadic type with exactly "%s" and one string.
        let l = unsafe {
            std::mem::transmute::<Fixed, unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>(logger)
        };
        let cb = fmi2CallbackFunctions {
            logger: Some(l),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let g = CString::new(guid()).unwrap();
        let c = unsafe { fmi2Instantiate(c"panic".as_ptr(), 1, g.as_ptr(), c"file:///nowhere".as_ptr(), &cb, 0, 0) };
        assert!(!c.is_null());
        assert_eq!(with(c, "fmi2Test", ANY, |_| panic!("boom 100%")), ERROR);
        let m = LOG.lock().unwrap().last().cloned().unwrap();
        assert!(m.starts_with("fmi2Test: internal panic at src/fmi.rs:") && m.ends_with(": boom 100%"), "{m}");
        assert_eq!(instance(c).unwrap().s.fsm, Fsm::Error);
        assert_eq!(unsafe { fmi2Reset(c) }, OK);
        assert_eq!(instance(c).unwrap().s.fsm, Fsm::Instantiated);
        unsafe { fmi2FreeInstance(c) };
    }
}
