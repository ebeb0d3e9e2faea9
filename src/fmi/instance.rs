//! One FMU instance: the FMI 2.0 state machine (an allowed-state table), the logger bridge,
//! the per-instance thread pool and the operations behind the exported functions.
//!
//! Layout: [`Instance`] is boxed and its address is the `fmi2Component`. Its first field is a
//! magic number checked on every call. The [`Header`] (name, logger, flags) is only read
//! through shared references and atomics, so it may be used to log a refused re-entrant call
//! while another call holds the mutable [`Body`] (in an `UnsafeCell`, taken only under the
//! `busy` flag; docs/fmi.md §8).
//!
//! Everything that evolves lives in [`Core`], which is `Clone + Serialize`: FMU states are
//! copies of it, and it holds no thread pool (the pool is re-attached after a restore).

use super::model::{Outputs, Run, Values, check_int, check_real, fmi_message, is_step_failure};
use super::model_description::{LOG_CATEGORIES, guid};
use super::types::*;
use super::variables::{BaseType, Causality, Var, by_vr};
use crate::error::{SolverError, shown};
use serde::{Deserialize, Serialize};
use std::cell::UnsafeCell;
use std::collections::HashSet;
use std::ffi::{CStr, CString, c_void};
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

/// Magic number at the start of a live instance.
pub const INSTANCE_MAGIC: u64 = 0x5350_4842_4c41_5354; // "SPHBLAST"
/// Magic number at the start of a live saved FMU state.
pub const STATE_MAGIC: u64 = 0x5350_4842_5354_4154; // "SPHBSTAT"

/// The states of the FMI 2.0 Co-Simulation state machine that this FMU can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Fsm {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between Enter- and ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// After a step returned fmi2Discard.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// After any fmi2Error; left by fmi2Reset (or by restoring a saved state).
    Error,
}

impl Fsm {
    const fn bit(self) -> u32 {
        match self {
            Fsm::Instantiated => 1,
            Fsm::InitializationMode => 2,
            Fsm::StepComplete => 4,
            Fsm::StepFailed => 8,
            Fsm::Terminated => 16,
            Fsm::Error => 32,
        }
    }
}

const INST: u32 = Fsm::Instantiated.bit();
const INIT: u32 = Fsm::InitializationMode.bit();
const DONE: u32 = Fsm::StepComplete.bit();
const FAIL: u32 = Fsm::StepFailed.bit();
const TERM: u32 = Fsm::Terminated.bit();
const ERR: u32 = Fsm::Error.bit();
const LIVE: u32 = INST | INIT | DONE | FAIL | TERM | ERR;
const READ: u32 = INIT | DONE | FAIL | TERM | ERR;
const WRITE: u32 = INST | INIT | DONE;
const STATUS: u32 = DONE | FAIL | TERM;

/// Every exported function that takes an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

/// Why a function is never allowed.
const ME: &str = "this FMU is Co-Simulation only (Model Exchange functions are exported as stubs)";

impl Func {
    /// The allowed-state table: name, allowed states, and for never-allowed functions why.
    pub fn spec(self) -> (&'static str, u32, &'static str) {
        use Func::*;
        match self {
            SetDebugLogging => ("fmi2SetDebugLogging", LIVE, ""),
            FreeInstance => ("fmi2FreeInstance", LIVE, ""),
            SetupExperiment => ("fmi2SetupExperiment", INST, ""),
            EnterInitializationMode => ("fmi2EnterInitializationMode", INST, ""),
            ExitInitializationMode => ("fmi2ExitInitializationMode", INIT, ""),
            Terminate => ("fmi2Terminate", DONE | FAIL, ""),
            Reset => ("fmi2Reset", LIVE, ""),
            GetReal => ("fmi2GetReal", READ, ""),
            GetInteger => ("fmi2GetInteger", READ, ""),
            GetBoolean => ("fmi2GetBoolean", READ, ""),
            GetString => ("fmi2GetString", READ, ""),
            SetReal => ("fmi2SetReal", WRITE, ""),
            SetInteger => ("fmi2SetInteger", WRITE, ""),
            SetBoolean => ("fmi2SetBoolean", WRITE, ""),
            SetString => ("fmi2SetString", WRITE, ""),
            GetFMUstate => ("fmi2GetFMUstate", LIVE, ""),
            SetFMUstate => ("fmi2SetFMUstate", LIVE, ""),
            FreeFMUstate => ("fmi2FreeFMUstate", LIVE, ""),
            SerializedFMUstateSize => ("fmi2SerializedFMUstateSize", LIVE, ""),
            SerializeFMUstate => ("fmi2SerializeFMUstate", LIVE, ""),
            DeSerializeFMUstate => ("fmi2DeSerializeFMUstate", LIVE, ""),
            GetDirectionalDerivative => ("fmi2GetDirectionalDerivative", 0, "providesDirectionalDerivative=\"false\""),
            SetRealInputDerivatives => ("fmi2SetRealInputDerivatives", 0, "canInterpolateInputs=\"false\""),
            GetRealOutputDerivatives => ("fmi2GetRealOutputDerivatives", 0, "maxOutputDerivativeOrder=\"0\""),
            DoStep => ("fmi2DoStep", DONE, ""),
            CancelStep => ("fmi2CancelStep", 0, "fmi2DoStep never returns fmi2Pending (canRunAsynchronuously=\"false\")"),
            GetStatus => ("fmi2GetStatus", STATUS, ""),
            GetRealStatus => ("fmi2GetRealStatus", STATUS, ""),
            GetIntegerStatus => ("fmi2GetIntegerStatus", STATUS, ""),
            GetBooleanStatus => ("fmi2GetBooleanStatus", STATUS, ""),
            GetStringStatus => ("fmi2GetStringStatus", STATUS, ""),
            EnterEventMode => ("fmi2EnterEventMode", 0, ME),
            NewDiscreteStates => ("fmi2NewDiscreteStates", 0, ME),
            EnterContinuousTimeMode => ("fmi2EnterContinuousTimeMode", 0, ME),
            CompletedIntegratorStep => ("fmi2CompletedIntegratorStep", 0, ME),
            SetTime => ("fmi2SetTime", 0, ME),
            SetContinuousStates => ("fmi2SetContinuousStates", 0, ME),
            GetDerivatives => ("fmi2GetDerivatives", 0, ME),
            GetEventIndicators => ("fmi2GetEventIndicators", 0, ME),
            GetContinuousStates => ("fmi2GetContinuousStates", 0, ME),
            GetNominalsOfContinuousStates => ("fmi2GetNominalsOfContinuousStates", 0, ME),
        }
    }

    /// The C name.
    pub fn name(self) -> &'static str {
        self.spec().0
    }

    /// Is the function allowed in `s`?
    pub fn allowed(self, s: Fsm) -> bool {
        self.spec().1 & s.bit() != 0
    }
}

/// A failed operation: the status and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub enum Fail {
    /// fmi2Discard (the instance is unchanged; a failed step also enters StepFailed).
    Discard(String),
    /// fmi2Error (the instance becomes sticky-Error).
    Error(String),
}

/// Result of an operation: fmi2OK or fmi2Warning, or a failure.
pub type Op = Result<fmi2Status, Fail>;

fn err<T>(msg: impl Into<String>) -> Result<T, Fail> {
    Err(Fail::Error(msg.into()))
}

/// A solver error becomes fmi2Error with its FMI log line ([`fmi_message`]).
impl From<SolverError> for Fail {
    fn from(e: SolverError) -> Self {
        Fail::Error(fmi_message(&e))
    }
}

/// A fall of charge_energy by at most this fraction is round-off of the master's input
/// interpolation and is ignored (the larger value is kept).
pub const ROUND_OFF_FALL: f64 = 1e-12;

/// All evolving state of an instance (what an FMU state holds).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Core {
    /// State-machine state.
    pub fsm: Fsm,
    /// Parameters and inputs.
    pub values: Values,
    /// Start time (fmi2SetupExperiment).
    pub start_time: f64,
    /// Stop time, if defined.
    pub stop_time: Option<f64>,
    /// Current communication point.
    pub time: f64,
    /// The running scene (built at ExitInitializationMode, or earlier when outputs are read
    /// in initialisation mode).
    pub run: Option<Run>,
    /// Outputs at the current communication point.
    pub outputs: Outputs,
    /// The warning about running past the modelled time was given.
    pub warned_beyond: bool,
}

impl Core {
    /// A fresh core with the table's start values.
    pub fn new() -> Self {
        Core {
            fsm: Fsm::Instantiated,
            values: Values::from_table(),
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            run: None,
            outputs: Outputs::default(),
            warned_beyond: false,
        }
    }
}

impl Default for Core {
    fn default() -> Self {
        Self::new()
    }
}

/// A thread pool owned by one instance; its threads are joined in [`Pool::shutdown`].
pub struct Pool {
    /// Thread count.
    pub threads: usize,
    pool: Arc<rayon::ThreadPool>,
    handles: Arc<Mutex<Vec<JoinHandle<()>>>>,
}

impl Pool {
    /// A pool of `threads` workers whose threads we spawn ourselves, to join them later.
    pub fn new(threads: usize, name: &str) -> Result<Pool, String> {
        let handles: Arc<Mutex<Vec<JoinHandle<()>>>> = Arc::default();
        let h2 = handles.clone();
        let tname = format!("sphblast-{}", name.chars().take(8).collect::<String>());
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .spawn_handler(move |t| {
                let h = std::thread::Builder::new().name(tname.clone()).spawn(move || {
                    // Its panics go to the master's logger, as the calling thread's do.
                    super::exports::guarded_thread();
                    t.run()
                })?;
                h2.lock().unwrap_or_else(|e| e.into_inner()).push(h);
                Ok(())
            })
            .build()
            .map_err(|e| format!("cannot create a thread pool of {threads} threads: {e}"))?;
        Ok(Pool { threads, pool: Arc::new(pool), handles })
    }

    /// A handle for the simulation.
    pub fn handle(&self) -> Arc<rayon::ThreadPool> {
        self.pool.clone()
    }

    /// Stop the workers and join them. Returns false (and joins nothing, rather than hang)
    /// if a handle to the pool is still held somewhere.
    pub fn shutdown(self) -> bool {
        match Arc::try_unwrap(self.pool) {
            Ok(pool) => {
                drop(pool);
                let hs = std::mem::take(&mut *self.handles.lock().unwrap_or_else(|e| e.into_inner()));
                for h in hs {
                    let _ = h.join();
                }
                true
            }
            Err(_) => false,
        }
    }
}

/// The immutable part of an instance, safe to read during another call.
pub struct Header {
    /// Instance name.
    pub name: CString,
    /// The master's logger.
    pub logger: fmi2CallbackLogger,
    /// The master's environment.
    pub env: fmi2ComponentEnvironment,
    /// loggingOn.
    pub logging_on: AtomicBool,
    /// Enabled categories (bit i = `LOG_CATEGORIES[i]`).
    pub categories: AtomicU32,
    /// A call is running.
    pub busy: AtomicBool,
}

/// Logging categories by index in [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cat {
    /// logEvents.
    Events = 0,
    /// logStatusWarning.
    Warning = 1,
    /// logStatusDiscard.
    Discard = 2,
    /// logStatusError.
    Error = 3,
    /// logStep.
    Step = 4,
}

const CATEGORY_NAMES: [&CStr; 5] = [c"logEvents", c"logStatusWarning", c"logStatusDiscard", c"logStatusError", c"logStep"];

impl Header {
    /// Log `msg`: errors always, everything else only with loggingOn and the category on.
    /// The logger is always called with the format "%s".
    pub fn log(&self, status: fmi2Status, cat: Cat, msg: &str) {
        let Some(logger) = self.logger else { return };
        // A status other than fmi2OK is always told, whatever loggingOn and the categories:
        // a master that sees fmi2Warning, fmi2Discard or fmi2Error must be able to say why.
        let on = status >= FMI2_WARNING
            || (self.logging_on.load(Ordering::Relaxed) && self.categories.load(Ordering::Relaxed) & (1 << cat as u32) != 0);
        if !on {
            return;
        }
        let m = CString::new(msg.replace('\0', "\\0")).unwrap_or_default();
        // SAFETY: a C-variadic logger called with "%s" and one NUL-terminated string.
        unsafe { logger(self.env, self.name.as_ptr(), status, CATEGORY_NAMES[cat as usize].as_ptr(), c"%s".as_ptr(), m.as_ptr()) };
    }
}

/// A saved FMU state.
pub struct SavedState {
    /// [`STATE_MAGIC`] while alive.
    pub magic: u64,
    /// The saved core (no thread pool attached).
    pub core: Core,
    /// Serialized form, computed on demand.
    pub bytes: Option<Vec<u8>>,
}

/// The mutable part of an instance.
pub struct Body {
    /// All evolving state.
    pub core: Core,
    /// The thread pool (created when a run starts).
    pub pool: Option<Pool>,
    /// Saved states handed out by this instance.
    pub states: HashSet<usize>,
    /// Resource directory (decoded from the URI), unused by this model.
    pub resources: Option<std::path::PathBuf>,
}

/// One instance.
#[repr(C)]
pub struct Instance {
    /// [`INSTANCE_MAGIC`] while alive.
    pub magic: u64,
    /// Immutable part.
    pub header: Header,
    /// Mutable part (accessed only under `header.busy`).
    pub body: UnsafeCell<Body>,
}

/// Decode a `file:` URI (`file:///p`, `file:/p`, `file://localhost/p`, percent-encoded).
pub fn file_uri_to_path(uri: &str) -> Result<std::path::PathBuf, String> {
    let rest = uri.strip_prefix("file:").ok_or_else(|| format!("resource location {uri:?} is not a file: URI"))?;
    let path = if let Some(r) = rest.strip_prefix("//") {
        let slash = r.find('/').unwrap_or(r.len());
        let host = &r[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!("resource location {uri:?} names a remote host {host:?}"));
        }
        &r[slash..]
    } else {
        rest
    };
    let b = path.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok()).and_then(|h| u8::from_str_radix(h, 16).ok());
            match hex {
                Some(v) => {
                    out.push(v);
                    i += 3;
                }
                None => return Err(format!("resource location {uri:?} has a bad percent escape")),
            }
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    let s = String::from_utf8(out).map_err(|_| format!("resource location {uri:?} is not UTF-8"))?;
    Ok(std::path::PathBuf::from(s))
}

impl Body {
    fn ensure_pool(&mut self, header: &Header) -> Result<(), Fail> {
        let want = self.core.values.threads.max(1) as usize;
        if self.pool.as_ref().is_some_and(|p| p.threads == want) {
            return Ok(());
        }
        // Detach the old pool from the run before shutting it down.
        if let Some(run) = self.core.run.as_mut() {
            run.sim.set_thread_pool(None);
        }
        if let Some(old) = self.pool.take()
            && !old.shutdown()
        {
            header.log(FMI2_WARNING, Cat::Warning, "old thread pool still referenced; its threads were not joined");
        }
        let name = header.name.to_string_lossy().into_owned();
        self.pool = Some(Pool::new(want, &name).map_err(Fail::Error)?);
        Ok(())
    }

    /// Give the run this instance's pool and the step budget `max_steps` (configuration, not
    /// state, so neither is in a saved or serialized state: after init or a restore).
    fn attach_pool(&mut self, header: &Header) -> Result<(), Fail> {
        if self.core.run.is_none() {
            return Ok(());
        }
        self.ensure_pool(header)?;
        let h = self.pool.as_ref().map(|p| p.handle());
        // (max_steps >= 1: its range is checked when set.)
        let budget = u64::try_from(self.core.values.max_steps).unwrap_or(1);
        if let Some(run) = self.core.run.as_mut() {
            run.sim.set_thread_pool(h);
            run.sim.set_step_budget(Some(budget));
        }
        Ok(())
    }

    /// Release everything (fmi2FreeInstance): states, run, then the pool's threads.
    pub fn free(&mut self, header: &Header) {
        for p in self.states.drain() {
            // SAFETY: pointers in `states` were created by Box::into_raw in get_state.
            let mut b = unsafe { Box::from_raw(p as *mut SavedState) };
            b.magic = 0;
        }
        self.core.run = None;
        if let Some(p) = self.pool.take()
            && !p.shutdown()
        {
            header.log(FMI2_WARNING, Cat::Warning, "thread pool still referenced at fmi2FreeInstance; its threads were not joined");
        }
    }

    // --- lifecycle -----------------------------------------------------------------------

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, tolerance_defined: bool, tolerance: f64, start: f64, stop_defined: bool, stop: f64) -> Op {
        let _ = (tolerance_defined, tolerance); // fixed-step CFL scheme: the tolerance is not used
        if !start.is_finite() {
            return err(format!("startTime = {start} is not finite"));
        }
        if stop_defined && !(stop.is_finite() && stop >= start) {
            return err(format!("stopTime = {stop} must be finite and >= startTime = {start}"));
        }
        self.core.start_time = start;
        self.core.time = start;
        self.core.stop_time = stop_defined.then_some(stop);
        self.core.run = None;
        Ok(FMI2_OK)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> Op {
        self.core.fsm = Fsm::InitializationMode;
        Ok(FMI2_OK)
    }

    fn ensure_run(&mut self) -> Result<(), Fail> {
        if self.core.run.is_none() {
            let run = Run::new(&self.core.values, self.core.start_time, self.core.stop_time)?;
            self.core.outputs = run.outputs();
            self.core.run = Some(run);
            // From now on an Enumeration reads the item its Integer twin chose (Run::new took
            // the same resolution, so it cannot fail here).
            if let Ok(v) = self.core.values.resolved() {
                self.core.values = v;
            }
        }
        Ok(())
    }

    /// fmi2ExitInitializationMode: build the scene (all cross-field checks), deposit the
    /// initial charge energy, start the pool.
    pub fn exit_initialization(&mut self, header: &Header) -> Op {
        self.ensure_run()?;
        self.attach_pool(header)?;
        self.core.time = self.core.start_time;
        self.core.fsm = Fsm::StepComplete;
        if let Some(run) = &self.core.run {
            let c = run.sim.config();
            header.log(
                FMI2_OK,
                Cat::Events,
                &format!(
                    "scene {} ({} particles), solver {} [{}], mode {}, cfl {}, {} thread(s); probes at {:?}",
                    run.kind.name(),
                    run.sim.particles().len(),
                    c.solver.name(),
                    c.solver.citation(),
                    c.mode.name(),
                    c.cfl,
                    self.core.values.threads,
                    run.probes.iter().map(|p| p.position()).collect::<Vec<_>>()
                ),
            );
            for note in &run.notes {
                header.log(FMI2_OK, Cat::Events, note);
            }
            for w in &run.warnings {
                header.log(FMI2_WARNING, Cat::Warning, &format!("fmi2ExitInitializationMode: {w}"));
            }
            if !run.warnings.is_empty() {
                return Ok(FMI2_WARNING);
            }
        }
        Ok(FMI2_OK)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Op {
        self.core.fsm = Fsm::Terminated;
        Ok(FMI2_OK)
    }

    /// fmi2Reset: start values, time 0, no stop time; logging, pool and saved states stay.
    pub fn reset(&mut self) -> Op {
        self.core = Core::new();
        Ok(FMI2_OK)
    }

    // --- values --------------------------------------------------------------------------

    /// fmi2GetReal / fmi2GetInteger.
    pub fn get<T>(
        &mut self,
        vrs: &[fmi2ValueReference],
        out: &mut [T],
        base: BaseType,
        read: impl Fn(&super::variables::VarDef, &Values, &Outputs) -> Option<T>,
    ) -> Op {
        let needs_outputs = vrs.iter().any(|&vr| by_vr(vr).is_some_and(|d| d.causality == Causality::Output));
        if needs_outputs && self.core.fsm == Fsm::InitializationMode {
            self.ensure_run()?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let Some(d) = by_vr(vr) else { return err(format!("no variable with value reference {vr}")) };
            if d.kind.base() != base {
                return err(format!("{} (VR {vr}) is {:?}, not {:?}", d.name, d.kind.base(), base));
            }
            match read(d, &self.core.values, &self.core.outputs) {
                Some(v) => out[i] = v,
                None => return err(format!("{} (VR {vr}) cannot be read as {base:?}", d.name)),
            }
        }
        Ok(FMI2_OK)
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vrs: &[fmi2ValueReference], out: &mut [f64]) -> Op {
        self.get(vrs, out, BaseType::Real, |d, v, o| d.access.real(v, o))
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[fmi2ValueReference], out: &mut [i32]) -> Op {
        self.get(vrs, out, BaseType::Integer, |d, v, o| d.access.int(v, o))
    }

    fn check_settable(&self, vr: fmi2ValueReference, base: BaseType) -> Result<&'static super::variables::VarDef, Fail> {
        let Some(d) = by_vr(vr) else { return err(format!("no variable with value reference {vr}")) };
        if d.kind.base() != base {
            return err(format!("{} (VR {vr}) is {:?}; it cannot be set as {:?}", d.name, d.kind.base(), base));
        }
        match d.causality {
            Causality::Output => err(format!("{} is an output and cannot be set", d.name)),
            Causality::Parameter if self.core.fsm == Fsm::StepComplete => {
                err(format!("{} is a fixed parameter and cannot be changed after initialisation (use fmi2Reset)", d.name))
            }
            _ => Ok(d),
        }
    }

    /// Validate the whole vector on a copy, then apply it: all or nothing.
    fn set_values(&mut self, apply: impl Fn(&Self, &mut Values) -> Result<(), Fail>) -> Op {
        let mut v = self.core.values.clone();
        apply(self, &mut v)?;
        self.core.values = v;
        if self.core.fsm != Fsm::StepComplete {
            self.core.run = None; // rebuilt from the new values when needed
        }
        Ok(FMI2_OK)
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[fmi2ValueReference], vals: &[f64]) -> Op {
        self.set_values(|me, v| {
            for (&vr, &x) in vrs.iter().zip(vals) {
                let d = me.check_settable(vr, BaseType::Real)?;
                check_real(d, x)?;
                if me.core.fsm == Fsm::StepComplete {
                    // A fall is measured against what the steps have released so far, not the
                    // last value set: a master may set an input any number of times before
                    // the step that uses it (FMI 2.0; Simulink's minor steps, an iterating
                    // master), so 3e8 then 2.5e8 after a step at 2e8 is a rise to 2.5e8.
                    let released = me.core.run.as_ref().map_or(v.charge_energy, |r| r.released);
                    // Only a run that uses the input holds it to being cumulative (the other
                    // scenes and free_air tnt ignore it: any value in range is taken).
                    let used = me.core.run.as_ref().is_none_or(|r| r.charge_material.is_some());
                    if used && d.var == Var::ChargeEnergy && x < released && released - x <= ROUND_OFF_FALL * released {
                        // Masters interpolating the input may jitter by an ulp: not a fall.
                        *d.access.real_mut(v).expect("settable Real") = released;
                        continue;
                    }
                    if used && d.var == Var::ChargeEnergy && x < released {
                        return err(format!(
                            "charge_energy must not fall: {x} < {released} released by the steps so far (J/m2, J/m or J by geometry; it is the cumulative energy released); nothing was applied"
                        ));
                    }
                    if d.var == Var::WallVelocity
                        && x != 0.0
                        && let Some(run) = &me.core.run
                        && !run.movable_wall
                    {
                        return err(super::model::no_wall_to_move(x, run.kind));
                    }
                }
                *d.access.real_mut(v).expect("settable Real") = x;
            }
            Ok(())
        })
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[fmi2ValueReference], vals: &[i32]) -> Op {
        self.set_values(|me, v| {
            for (&vr, &x) in vrs.iter().zip(vals) {
                let d = me.check_settable(vr, BaseType::Integer)?;
                check_int(d, x)?;
                *d.access.int_mut(v).expect("settable Integer") = x;
            }
            Ok(())
        })
    }

    // --- stepping ------------------------------------------------------------------------

    /// fmi2DoStep: advance exactly to t + h by CFL substeps on a copy of the run; commit only
    /// on success, so that a failed step (fmi2Discard) leaves the instance unchanged.
    pub fn do_step(&mut self, header: &Header, t: f64, h: f64) -> Op {
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return err(format!(
                "currentCommunicationPoint = {}, communicationStepSize = {}: need finite values and a step size > 0",
                shown(t),
                shown(h)
            ));
        }
        let now = self.core.time;
        // A master's sum of steps is off by round-off of t (1e-9 relative holds ~1e6 steps'
        // worth); 1e-6 of the step allows for a master that computes t from a coarser clock
        // (integer nanoseconds). Near t = 0 the step term rules, so a point a whole step off
        // is refused at any step size; far from 0 (1e-9 |t| > h, e.g. t = 1e9 s, h = 1e-5 s)
        // the time itself has only that many digits, and a mismatch below 1e-9 |t| is taken.
        let tol = 1e-9 * now.abs() + 1e-6 * h;
        if (t - now).abs() > tol {
            return err(format!(
                "currentCommunicationPoint = {} does not match the FMU's time {} (tolerance {tol:e}); to go back in time use fmi2SetFMUstate",
                shown(t),
                shown(now)
            ));
        }
        let target = t + h;
        // Past a defined stop time is an error (FMI 2.0, fmi2SetupExperiment), up to the
        // round-off of a master's time sum: 1e-12 relative.
        if let Some(stop) = self.core.stop_time
            && target > stop + 1e-12 * stop.abs().max(target.abs())
        {
            return err(format!(
                "step {} + {} = {} goes past the stop time {} set in fmi2SetupExperiment",
                shown(t),
                shown(h),
                shown(target),
                shown(stop)
            ));
        }
        if target <= now {
            return err(format!("step size {} is below the round-off of the time {}", shown(h), shown(now)));
        }
        let Some(run) = self.core.run.as_ref() else { return err("no simulation (ExitInitializationMode was not completed)") };
        let mut trial = run.clone();
        let (e, w) = (self.core.values.charge_energy, self.core.values.wall_velocity);
        match trial.step(target, e, w) {
            Ok(rep) => {
                let outputs = trial.outputs();
                // (Up to the round-off of the time sum, 1e-12 relative, whatever the sign of the time.)
                let beyond = trial.modelled_until.is_some_and(|u| target > u + 1e-12 * u.abs().max(target.abs()));
                self.core.run = Some(trial);
                self.core.outputs = outputs;
                self.core.time = target;
                header.log(
                    FMI2_OK,
                    Cat::Step,
                    &format!("step {t} -> {target}: {} substeps, dt in [{:e}, {:e}]", rep.substeps, rep.dt_min, rep.dt_max),
                );
                if beyond && !self.core.warned_beyond {
                    self.core.warned_beyond = true;
                    let until = self.core.run.as_ref().and_then(|r| r.modelled_until).unwrap_or(0.0);
                    let hint = match self.core.stop_time {
                        None => "define the stop time in fmi2SetupExperiment to size the tube",
                        Some(_) => "the tube was sized to the stop time of fmi2SetupExperiment",
                    };
                    header.log(
                        FMI2_WARNING,
                        Cat::Warning,
                        &format!(
                            "time {target} is past {until}, the time up to which this shock tube models the gas its waves reach; {hint}"
                        ),
                    );
                    return Ok(FMI2_WARNING);
                }
                Ok(FMI2_OK)
            }
            Err(e) if is_step_failure(&e) => {
                self.core.fsm = Fsm::StepFailed;
                // The budget counts the run's steps: a retry from a saved state meets it again.
                let retry = match e {
                    SolverError::StepBudget { .. } => "start again (fmi2Reset) with a larger max_steps",
                    _ => "restore a state with fmi2SetFMUstate to retry, e.g. with a smaller step",
                };
                Err(Fail::Discard(format!(
                    "step {} -> {} failed and was discarded ({}); the instance is unchanged at t = {}: {retry}",
                    shown(t),
                    shown(target),
                    fmi_message(&e),
                    shown(now)
                )))
            }
            Err(e) => err(format!("step {} -> {}: {}", shown(t), shown(target), fmi_message(&e))),
        }
    }

    // --- FMU states ----------------------------------------------------------------------

    fn owned_state(&mut self, s: fmi2FMUstate) -> Result<&mut SavedState, Fail> {
        if s.is_null() || !self.states.contains(&(s as usize)) {
            return err("FMU state pointer is not a live state of this instance");
        }
        // SAFETY: the pointer is one we created and have not freed.
        let st = unsafe { &mut *(s as *mut SavedState) };
        if st.magic != STATE_MAGIC {
            return err("FMU state pointer is not a live state");
        }
        Ok(st)
    }

    fn snapshot(&self) -> Core {
        let mut c = self.core.clone();
        if let Some(run) = c.run.as_mut() {
            run.sim.set_thread_pool(None);
        }
        c
    }

    fn adopt(&mut self, core: Core) -> *mut c_void {
        let b = Box::new(SavedState { magic: STATE_MAGIC, core, bytes: None });
        let p = Box::into_raw(b) as *mut c_void;
        self.states.insert(p as usize);
        p
    }

    /// fmi2GetFMUstate (a non-null *state of this instance is overwritten in place).
    ///
    /// # Safety
    /// Pointer arguments are NULL or valid for reads and writes, as fmi2Functions.h promises.
    pub unsafe fn get_state(&mut self, state: *mut fmi2FMUstate) -> Op {
        if state.is_null() {
            return err("FMUstate argument is NULL");
        }
        let snap = self.snapshot();
        // SAFETY: non-null pointer to the master's fmi2FMUstate variable.
        let cur = unsafe { *state };
        if !cur.is_null() {
            let st = self.owned_state(cur)?;
            st.core = snap;
            st.bytes = None;
        } else {
            let p = self.adopt(snap);
            // SAFETY: as above.
            unsafe { *state = p };
        }
        Ok(FMI2_OK)
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&mut self, header: &Header, state: fmi2FMUstate) -> Op {
        let core = self.owned_state(state)?.core.clone();
        self.core = core;
        self.attach_pool(header)?;
        Ok(FMI2_OK)
    }

    /// fmi2FreeFMUstate (NULL is a no-op).
    ///
    /// # Safety
    /// Pointer arguments are NULL or valid for reads and writes, as fmi2Functions.h promises.
    pub unsafe fn free_state(&mut self, state: *mut fmi2FMUstate) -> Op {
        if state.is_null() {
            return Ok(FMI2_OK);
        }
        // SAFETY: non-null pointer to the master's variable.
        let s = unsafe { *state };
        if s.is_null() {
            return Ok(FMI2_OK);
        }
        self.owned_state(s)?;
        self.states.remove(&(s as usize));
        // SAFETY: created by Box::into_raw in adopt, removed from the set just now.
        let mut b = unsafe { Box::from_raw(s as *mut SavedState) };
        b.magic = 0;
        drop(b);
        // SAFETY: as above.
        unsafe { *state = std::ptr::null_mut() };
        Ok(FMI2_OK)
    }

    fn state_bytes(&mut self, state: fmi2FMUstate) -> Result<&[u8], Fail> {
        let st = self.owned_state(state)?;
        if st.bytes.is_none() {
            st.bytes = Some(super::state::serialize(&st.core, guid()).map_err(Fail::Error)?);
        }
        Ok(st.bytes.as_deref().expect("just set"))
    }

    /// fmi2SerializedFMUstateSize.
    ///
    /// # Safety
    /// Pointer arguments are NULL or valid for reads and writes, as fmi2Functions.h promises.
    pub unsafe fn serialized_size(&mut self, state: fmi2FMUstate, size: *mut usize) -> Op {
        if size.is_null() {
            return err("size argument is NULL");
        }
        let n = self.state_bytes(state)?.len();
        // SAFETY: non-null out pointer.
        unsafe { *size = n };
        Ok(FMI2_OK)
    }

    /// fmi2SerializeFMUstate.
    ///
    /// # Safety
    /// Pointer arguments are NULL or valid for reads and writes, as fmi2Functions.h promises.
    pub unsafe fn serialize_state(&mut self, state: fmi2FMUstate, out: *mut fmi2Byte, size: usize) -> Op {
        if out.is_null() && size > 0 {
            return err("serializedState is NULL");
        }
        let bytes = self.state_bytes(state)?;
        if bytes.len() != size {
            return err(format!("size = {size} but the serialized state has {} bytes (ask fmi2SerializedFMUstateSize)", bytes.len()));
        }
        if size > 0 {
            // SAFETY: out has room for `size` bytes, as the master promised.
            unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), out as *mut u8, size) };
        }
        Ok(FMI2_OK)
    }

    /// fmi2DeSerializeFMUstate.
    ///
    /// # Safety
    /// Pointer arguments are NULL or valid for reads and writes, as fmi2Functions.h promises.
    pub unsafe fn deserialize_state(&mut self, data: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> Op {
        if state.is_null() {
            return err("FMUstate argument is NULL");
        }
        if data.is_null() {
            return err("serializedState is NULL");
        }
        // SAFETY: data points to `size` bytes.
        let bytes = unsafe { std::slice::from_raw_parts(data as *const u8, size) };
        let core = super::state::deserialize(bytes, guid()).map_err(Fail::Error)?;
        // SAFETY: non-null pointer to the master's variable.
        let cur = unsafe { *state };
        if !cur.is_null() && self.states.contains(&(cur as usize)) {
            let st = self.owned_state(cur)?;
            st.core = core;
            st.bytes = None;
        } else {
            let p = self.adopt(core);
            // SAFETY: as above.
            unsafe { *state = p };
        }
        Ok(FMI2_OK)
    }

    // --- status --------------------------------------------------------------------------

    /// fmi2GetRealStatus.
    pub fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, Fail> {
        if kind == FMI2_LAST_SUCCESSFUL_TIME {
            Ok(self.core.time)
        } else {
            Err(Fail::Discard(format!("status kind {} is not available here (only fmi2LastSuccessfulTime)", status_kind_name(kind))))
        }
    }

    /// fmi2GetBooleanStatus.
    pub fn boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, Fail> {
        if kind == FMI2_TERMINATED {
            Ok(false)
        } else {
            Err(Fail::Discard(format!("status kind {} is not available here (only fmi2Terminated)", status_kind_name(kind))))
        }
    }
}

/// `fmi2StatusKind` by name, for the log (an unknown value by number).
pub fn status_kind_name(kind: fmi2StatusKind) -> String {
    match kind {
        0 => "fmi2DoStepStatus".into(),
        1 => "fmi2PendingStatus".into(),
        2 => "fmi2LastSuccessfulTime".into(),
        3 => "fmi2Terminated".into(),
        k => format!("{k} (not an fmi2StatusKind)"),
    }
}

impl Instance {
    /// Create an instance (after the arguments of fmi2Instantiate were checked).
    pub fn new(
        name: CString,
        logger: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        logging_on: bool,
        resources: Option<std::path::PathBuf>,
    ) -> Box<Self> {
        Box::new(Instance {
            magic: INSTANCE_MAGIC,
            header: Header {
                name,
                logger,
                env,
                logging_on: AtomicBool::new(logging_on),
                categories: AtomicU32::new((1 << LOG_CATEGORIES.len()) - 1),
                busy: AtomicBool::new(false),
            },
            body: UnsafeCell::new(Body { core: Core::new(), pool: None, states: HashSet::new(), resources }),
        })
    }

    /// fmi2SetDebugLogging (works on the header only).
    pub fn set_debug_logging(&self, on: bool, categories: &[String]) -> Op {
        self.header.logging_on.store(on, Ordering::Relaxed);
        if categories.is_empty() {
            self.header.categories.store((1 << LOG_CATEGORIES.len()) - 1, Ordering::Relaxed);
            return Ok(FMI2_OK);
        }
        let mut mask = 0;
        let mut unknown = Vec::new();
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => mask |= 1 << i,
                None => unknown.push(c.clone()),
            }
        }
        self.header.categories.store(mask, Ordering::Relaxed);
        if unknown.is_empty() {
            Ok(FMI2_OK)
        } else {
            let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
            self.header.log(FMI2_WARNING, Cat::Warning, &format!("unknown log categories {unknown:?} ignored (known: {known:?})"));
            Ok(FMI2_WARNING)
        }
    }
}
