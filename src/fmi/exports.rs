//! The 44 exported FMI 2.0 functions (Co-Simulation, common, and Model Exchange stubs).
//!
//! Every function that takes an instance runs through [`guard`]: a null or foreign
//! pointer is refused (magic number), a re-entrant call is refused (`busy` flag), the state
//! machine is checked against the allowed-state table ([`Func::spec`]), the body runs inside
//! `catch_unwind` (a panic never crosses the C boundary, docs/fmi.md §3.1), and any fmi2Error
//! makes the instance sticky-Error until fmi2Reset (or a restored FMU state).
//! Array arguments: `(NULL, 0)` is accepted, NULL with n > 0 is an error (docs/fmi.md §3.1).

#![allow(non_snake_case, clippy::missing_safety_doc, clippy::not_unsafe_ptr_arg_deref)]

use super::instance::{Body, Cat, Fail, Fsm, Func, Header, INSTANCE_MAGIC, Instance, Op, file_uri_to_path, status_kind_name};
use super::model_description::guid;
use super::types::*;
use std::cell::Cell;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::Ordering;
use std::sync::{Mutex, Once};

use crate::error::panic_message;

/// The instance behind `c`, if `c` is one of ours and alive.
fn instance<'a>(c: fmi2Component) -> Option<&'a Instance> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Instance>()) {
        return None;
    }
    // SAFETY: best effort for foreign pointers (reading the first word); our own pointers
    // come from Box::into_raw and are valid until fmi2FreeInstance clears the magic.
    let magic = unsafe { std::ptr::read_volatile(c as *const u64) };
    if magic != INSTANCE_MAGIC {
        return None;
    }
    // SAFETY: the magic matched: this is a live Instance.
    Some(unsafe { &*(c as *const Instance) })
}

struct Busy<'a>(&'a Header);
impl Drop for Busy<'_> {
    fn drop(&mut self) {
        self.0.busy.store(false, Ordering::Release);
    }
}

thread_local! {
    /// Is this thread inside [`guard`]'s `catch_unwind`, or one of an instance's pool threads
    /// (which only run work of a guarded call)?
    static IN_GUARD: Cell<bool> = const { Cell::new(false) };
}

/// Where the last panic of guarded work happened, for the log: process-wide, since a step's
/// panic may happen on a pool thread and reach the guard through rayon (which runs no hook).
static PANIC_AT: Mutex<Option<String>> = Mutex::new(None);

/// Mark this thread as running guarded work only (an instance's pool threads, at their start).
pub fn guarded_thread() {
    IN_GUARD.with(|g| g.set(true));
}

/// Route the panics inside [`guard`] to the master's logger instead of the host's stderr:
/// the panic hook of this library's own runtime (a cdylib carries its own std, so the host's
/// hook is untouched) records where a panic inside the guard happened and prints nothing;
/// any other panic goes to the hook that was there before.
fn quiet_panics_in_guard() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let before = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            // try_with: a panic while the thread's locals are torn down is not guarded.
            if IN_GUARD.try_with(Cell::get).unwrap_or(false) {
                // The crate's own files only (relative paths): a dependency's path is absolute.
                let at = info.location().filter(|l| !l.file().starts_with('/') && !l.file().contains(':'));
                *PANIC_AT.lock().unwrap_or_else(|e| e.into_inner()) = at.map(|l| format!("{}:{}", l.file(), l.line()));
            } else {
                before(info)
            }
        }));
    });
}

/// Marks the thread as inside the guard while alive (restoring the mark of an outer guard:
/// a logger callback may call into another instance).
struct InGuard(bool);
impl InGuard {
    fn enter() -> Self {
        InGuard(IN_GUARD.with(|g| g.replace(true)))
    }
}
impl Drop for InGuard {
    fn drop(&mut self) {
        IN_GUARD.with(|g| g.set(self.0));
    }
}

/// " at FILE:LINE" of the last panic inside the guard, if it was in the crate's own files.
fn panic_location() -> String {
    PANIC_AT.lock().unwrap_or_else(|e| e.into_inner()).take().map(|at| format!(" at {at}")).unwrap_or_default()
}

/// The single guard around every instance function.
pub fn guard(c: fmi2Component, f: Func, body: impl FnOnce(&mut Body, &Instance) -> Op) -> fmi2Status {
    let Some(inst) = instance(c) else { return FMI2_ERROR };
    quiet_panics_in_guard();
    let header = &inst.header;
    if header.busy.swap(true, Ordering::Acquire) {
        header.log(
            FMI2_ERROR,
            Cat::Error,
            &format!("{}: refused: another call on this instance is running (re-entrant or concurrent call)", f.name()),
        );
        return FMI2_ERROR;
    }
    let _busy = Busy(header);
    // SAFETY: `busy` gives this call exclusive access to the body.
    let b = unsafe { &mut *inst.body.get() };
    let (name, mask, why) = f.spec();
    if mask == 0 {
        header.log(FMI2_ERROR, Cat::Error, &format!("{name} is not supported: {why}"));
        b.core.fsm = Fsm::Error;
        return FMI2_ERROR;
    }
    if !f.allowed(b.core.fsm) {
        let hint = if b.core.fsm == Fsm::Error { " (the instance is in the error state; call fmi2Reset)" } else { "" };
        header.log(FMI2_ERROR, Cat::Error, &format!("{name}: illegal call sequence: not allowed in state {:?}{hint}", b.core.fsm));
        b.core.fsm = Fsm::Error;
        return FMI2_ERROR;
    }
    let caught = {
        let _in = InGuard::enter();
        catch_unwind(AssertUnwindSafe(|| body(&mut *b, inst)))
    };
    match caught {
        Ok(Ok(s)) => s,
        Ok(Err(Fail::Discard(m))) => {
            header.log(FMI2_DISCARD, Cat::Discard, &format!("{name}: {m}"));
            FMI2_DISCARD
        }
        Ok(Err(Fail::Error(m))) => {
            header.log(FMI2_ERROR, Cat::Error, &format!("{name}: {m}"));
            b.core.fsm = Fsm::Error;
            FMI2_ERROR
        }
        Err(p) => {
            header.log(FMI2_ERROR, Cat::Error, &format!("{name}: internal panic{}: {}", panic_location(), panic_message(&*p)));
            b.core.fsm = Fsm::Error;
            FMI2_ERROR
        }
    }
}

/// The name of the count argument that goes with the array argument `what`.
fn count_name(what: &str) -> &'static str {
    if what == "categories" { "nCategories" } else { "nvr" }
}

/// A slice from a C array: `(NULL, 0)` is empty, NULL with n > 0 is an error.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Fail> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(Fail::Error(format!("{what} is NULL but {} = {n}", count_name(what))))
    } else {
        // SAFETY: the master promises n elements.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Fail> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(Fail::Error(format!("{what} is NULL but {} = {n}", count_name(what))))
    } else {
        // SAFETY: the master promises n elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

fn no_vars(kind: &str, vrs: &[fmi2ValueReference]) -> Op {
    if vrs.is_empty() { Ok(FMI2_OK) } else { Err(Fail::Error(format!("this FMU has no {kind} variables (VR {})", vrs[0]))) }
}

// ---------------------------------------------------------------------------------------
// Without an instance.
// ---------------------------------------------------------------------------------------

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

fn log_raw(functions: &fmi2CallbackFunctions, name: fmi2String, msg: &str) {
    if let Some(logger) = functions.logger {
        let m = CString::new(msg.replace('\0', "\\0")).unwrap_or_default();
        let n = if name.is_null() { c"".as_ptr() } else { name };
        // SAFETY: C-variadic logger called with "%s" and one string.
        unsafe { logger(functions.componentEnvironment, n, FMI2_ERROR, c"logStatusError".as_ptr(), c"%s".as_ptr(), m.as_ptr()) };
    }
}

/// `fmi2Instantiate`: checks the name, the type (Co-Simulation only) and the GUID.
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
    let r = catch_unwind(AssertUnwindSafe(|| {
        let _ = visible;
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null pointer to the master's callback struct (copied).
        let cb = unsafe { *functions };
        let fail = |msg: &str| {
            log_raw(&cb, instanceName, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        if instanceName.is_null() {
            return fail("instanceName is NULL");
        }
        // SAFETY: non-null NUL-terminated string.
        let name = unsafe { CStr::from_ptr(instanceName) };
        if name.to_bytes().is_empty() {
            return fail("instanceName is empty");
        }
        if fmuType != FMI2_CO_SIMULATION {
            return fail(&format!("fmuType = {fmuType}: this FMU supports Co-Simulation only (fmi2CoSimulation = 1)"));
        }
        if fmuGUID.is_null() {
            return fail("fmuGUID is NULL");
        }
        // SAFETY: non-null NUL-terminated string.
        let g = unsafe { CStr::from_ptr(fmuGUID) }.to_string_lossy();
        if g != guid() {
            return fail(&format!("wrong GUID {g}, this binary is {} (modelDescription.xml does not match the binary)", guid()));
        }
        let resources = if fmuResourceLocation.is_null() {
            None
        } else {
            // SAFETY: non-null NUL-terminated string.
            let uri = unsafe { CStr::from_ptr(fmuResourceLocation) }.to_string_lossy().into_owned();
            file_uri_to_path(&uri).ok()
        };
        let inst = Instance::new(name.to_owned(), cb.logger, cb.componentEnvironment, loggingOn != 0, resources);
        inst.header.log(FMI2_OK, Cat::Events, &format!("instantiated {} (sphblast {})", guid(), env!("CARGO_PKG_VERSION")));
        Box::into_raw(inst) as fmi2Component
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: frees saved states, the run, and joins the pool's threads.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let Some(inst) = instance(c) else { return };
        if inst.header.busy.swap(true, Ordering::Acquire) {
            inst.header.log(FMI2_ERROR, Cat::Error, "fmi2FreeInstance: refused: another call on this instance is running");
            return;
        }
        // SAFETY: exclusive (busy) access; the pointer came from Box::into_raw.
        let b = unsafe { &mut *inst.body.get() };
        b.free(&inst.header);
        let mut boxed = unsafe { Box::from_raw(c as *mut Instance) };
        boxed.magic = 0;
        drop(boxed);
    }));
}

// ---------------------------------------------------------------------------------------
// Common functions.
// ---------------------------------------------------------------------------------------

/// `fmi2SetDebugLogging`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard(c, Func::SetDebugLogging, |_, inst| {
        let cats = unsafe { slice(categories, nCategories, "categories") }?;
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            if p.is_null() {
                return Err(Fail::Error("a category name is NULL".into()));
            }
            names.push(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        }
        inst.set_debug_logging(loggingOn != 0, &names)
    })
}

/// `fmi2SetupExperiment`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guard(c, Func::SetupExperiment, |b, _| b.setup_experiment(toleranceDefined != 0, tolerance, startTime, stopTimeDefined != 0, stopTime))
}

/// `fmi2EnterInitializationMode`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, Func::EnterInitializationMode, |b, _| b.enter_initialization())
}

/// `fmi2ExitInitializationMode`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, Func::ExitInitializationMode, |b, i| b.exit_initialization(&i.header))
}

/// `fmi2Terminate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, Func::Terminate, |b, _| b.terminate())
}

/// `fmi2Reset`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, Func::Reset, |b, _| b.reset())
}

/// `fmi2GetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
    guard(c, Func::GetReal, |b, _| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let out = unsafe { slice_mut(value, nvr, "value") }?;
        b.get_real(vrs, out)
    })
}

/// `fmi2GetInteger` (Integer and Enumeration variables).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guard(c, Func::GetInteger, |b, _| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let out = unsafe { slice_mut(value, nvr, "value") }?;
        b.get_integer(vrs, out)
    })
}

/// `fmi2GetBoolean` (there are no Boolean variables).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, Func::GetBoolean, |_, _| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let _ = unsafe { slice_mut(value, nvr, "value") }?;
        no_vars("Boolean", vrs)
    })
}

/// `fmi2GetString` (there are no String variables).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    guard(c, Func::GetString, |_, _| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let _ = unsafe { slice_mut(value, nvr, "value") }?;
        no_vars("String", vrs)
    })
}

/// `fmi2SetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
    guard(c, Func::SetReal, |b, _| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let vals = unsafe { slice(value, nvr, "value") }?;
        b.set_real(vrs, vals)
    })
}

/// `fmi2SetInteger` (Integer and Enumeration variables).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guard(c, Func::SetInteger, |b, _| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let vals = unsafe { slice(value, nvr, "value") }?;
        b.set_integer(vrs, vals)
    })
}

/// `fmi2SetBoolean` (there are no Boolean variables).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guard(c, Func::SetBoolean, |_, _| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let _ = unsafe { slice(value, nvr, "value") }?;
        no_vars("Boolean", vrs)
    })
}

/// `fmi2SetString` (there are no String variables).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guard(c, Func::SetString, |_, _| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let _ = unsafe { slice(value, nvr, "value") }?;
        no_vars("String", vrs)
    })
}

/// `fmi2GetFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    guard(c, Func::GetFMUstate, |b, _| unsafe { b.get_state(FMUstate) })
}

/// `fmi2SetFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guard(c, Func::SetFMUstate, |b, i| b.set_state(&i.header, FMUstate))
}

/// `fmi2FreeFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    guard(c, Func::FreeFMUstate, |b, _| unsafe { b.free_state(FMUstate) })
}

/// `fmi2SerializedFMUstateSize`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    guard(c, Func::SerializedFMUstateSize, |b, _| unsafe { b.serialized_size(FMUstate, size) })
}

/// `fmi2SerializeFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard(c, Func::SerializeFMUstate, |b, _| unsafe { b.serialize_state(FMUstate, serializedState, size) })
}

/// `fmi2DeSerializeFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, Func::DeSerializeFMUstate, |b, _| unsafe { b.deserialize_state(serializedState, size, FMUstate) })
}

/// `fmi2GetDirectionalDerivative` (not provided).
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
    guard(c, Func::GetDirectionalDerivative, |_, _| unreachable!("never allowed"))
}

// ---------------------------------------------------------------------------------------
// Co-Simulation.
// ---------------------------------------------------------------------------------------

/// `fmi2SetRealInputDerivatives` (not supported: canInterpolateInputs="false").
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    guard(c, Func::SetRealInputDerivatives, |_, _| unreachable!("never allowed"))
}

/// `fmi2GetRealOutputDerivatives` (not supported: maxOutputDerivativeOrder="0").
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    guard(c, Func::GetRealOutputDerivatives, |_, _| unreachable!("never allowed"))
}

/// `fmi2DoStep`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    guard(c, Func::DoStep, |b, i| b.do_step(&i.header, currentCommunicationPoint, communicationStepSize))
}

/// `fmi2CancelStep` (never allowed: no asynchronous steps).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guard(c, Func::CancelStep, |_, _| unreachable!("never allowed"))
}

/// `fmi2GetStatus` (fmi2DoStepStatus is only defined after fmi2Pending: fmi2Discard).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    let _ = value;
    guard(c, Func::GetStatus, |_, _| {
        Err(Fail::Discard(format!("status kind {} is not available (fmi2DoStep never returns fmi2Pending)", status_kind_name(s))))
    })
}

/// `fmi2GetRealStatus` (fmi2LastSuccessfulTime).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    guard(c, Func::GetRealStatus, |b, _| {
        if value.is_null() {
            return Err(Fail::Error("value is NULL".into()));
        }
        let v = b.real_status(s)?;
        unsafe { *value = v };
        Ok(FMI2_OK)
    })
}

/// `fmi2GetIntegerStatus` (nothing available).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
    let _ = value;
    guard(c, Func::GetIntegerStatus, |_, _| {
        Err(Fail::Discard(format!("status kind {} is not available (no Integer status is defined)", status_kind_name(s))))
    })
}

/// `fmi2GetBooleanStatus` (fmi2Terminated: always false).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    guard(c, Func::GetBooleanStatus, |b, _| {
        if value.is_null() {
            return Err(Fail::Error("value is NULL".into()));
        }
        let v = b.boolean_status(s)?;
        unsafe { *value = if v { FMI2_TRUE } else { FMI2_FALSE } };
        Ok(FMI2_OK)
    })
}

/// `fmi2GetStringStatus` (fmi2PendingStatus is only defined after fmi2Pending: fmi2Discard).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    let _ = value;
    guard(c, Func::GetStringStatus, |_, _| {
        Err(Fail::Discard(format!("status kind {} is not available (fmi2DoStep never returns fmi2Pending)", status_kind_name(s))))
    })
}

// ---------------------------------------------------------------------------------------
// Model Exchange stubs (exported so that importers that resolve every symbol load us).
// ---------------------------------------------------------------------------------------

/// `fmi2EnterEventMode` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    guard(c, Func::EnterEventMode, |_, _| unreachable!("never allowed"))
}

/// `fmi2NewDiscreteStates` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) -> fmi2Status {
    let _ = fmi2eventInfo;
    guard(c, Func::NewDiscreteStates, |_, _| unreachable!("never allowed"))
}

/// `fmi2EnterContinuousTimeMode` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    guard(c, Func::EnterContinuousTimeMode, |_, _| unreachable!("never allowed"))
}

/// `fmi2CompletedIntegratorStep` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    let _ = (noSetFMUStatePriorToCurrentPoint, enterEventMode, terminateSimulation);
    guard(c, Func::CompletedIntegratorStep, |_, _| unreachable!("never allowed"))
}

/// `fmi2SetTime` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    let _ = time;
    guard(c, Func::SetTime, |_, _| unreachable!("never allowed"))
}

/// `fmi2SetContinuousStates` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
    let _ = (x, nx);
    guard(c, Func::SetContinuousStates, |_, _| unreachable!("never allowed"))
}

/// `fmi2GetDerivatives` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status {
    let _ = (derivatives, nx);
    guard(c, Func::GetDerivatives, |_, _| unreachable!("never allowed"))
}

/// `fmi2GetEventIndicators` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status {
    let _ = (eventIndicators, ni);
    guard(c, Func::GetEventIndicators, |_, _| unreachable!("never allowed"))
}

/// `fmi2GetContinuousStates` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
    let _ = (x, nx);
    guard(c, Func::GetContinuousStates, |_, _| unreachable!("never allowed"))
}

/// `fmi2GetNominalsOfContinuousStates` (Model Exchange: not supported).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status {
    let _ = (x_nominal, nx);
    guard(c, Func::GetNominalsOfContinuousStates, |_, _| unreachable!("never allowed"))
}
