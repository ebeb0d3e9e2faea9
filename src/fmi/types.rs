//! The FMI 2.0 C types, written by hand after `fmi2TypesPlatform.h` and
//! `fmi2FunctionTypes.h` (docs/fmi.md §1.1: no bindgen, no libclang, no extra exported symbols).
//!
//! Enumerations of the C headers (`fmi2Status`, `fmi2Type`, `fmi2StatusKind`) are plain
//! integers here: a Rust `enum` received from C with an out-of-range value would be
//! undefined behaviour (docs/fmi.md §1.1). The compile-time check against `fmi-sys` in
//! `src/fmi/tests.rs` keeps these definitions honest.

#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// Opaque instance pointer handed to the master.
pub type fmi2Component = *mut c_void;
/// The master's environment pointer, passed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// Value reference.
pub type fmi2ValueReference = c_uint;
/// Real.
pub type fmi2Real = f64;
/// Integer (and enumeration values).
pub type fmi2Integer = c_int;
/// Boolean: 0 false, anything else true; we return exactly 0 or 1.
pub type fmi2Boolean = c_int;
/// Char.
pub type fmi2Char = c_char;
/// NUL-terminated string.
pub type fmi2String = *const fmi2Char;
/// Byte of a serialized FMU state.
pub type fmi2Byte = c_char;

/// `fmi2Status` (an `int`-sized C enum).
pub type fmi2Status = c_uint;
/// `fmi2OK`.
pub const FMI2_OK: fmi2Status = 0;
/// `fmi2Warning`.
pub const FMI2_WARNING: fmi2Status = 1;
/// `fmi2Discard`.
pub const FMI2_DISCARD: fmi2Status = 2;
/// `fmi2Error`.
pub const FMI2_ERROR: fmi2Status = 3;
/// `fmi2Fatal`.
pub const FMI2_FATAL: fmi2Status = 4;
/// `fmi2Pending` (never returned: `canRunAsynchronuously="false"`).
pub const FMI2_PENDING: fmi2Status = 5;

/// `fmi2Type`.
pub type fmi2Type = c_uint;
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: fmi2Type = 1;

/// `fmi2StatusKind`.
pub type fmi2StatusKind = c_uint;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// The master's logger. It is C-variadic: we always call it with the format `"%s"` and the
/// message as the one argument (docs/fmi.md §6).
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
/// Memory allocation callback (ignored: `canNotUseMemoryManagementFunctions="true"`).
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// Memory release callback (ignored).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// Asynchronous step completion callback (ignored: we never return `fmi2Pending`).
pub type fmi2StepFinished = Option<unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger.
    pub logger: fmi2CallbackLogger,
    /// Allocator.
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Deallocator.
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Step-finished notification.
    pub stepFinished: fmi2StepFinished,
    /// Environment pointer passed to the callbacks.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

impl fmi2CallbackFunctions {
    /// No logger, the system allocator, no step notification: what a host that wants no
    /// callbacks passes (the instance then logs nothing).
    pub const NONE: fmi2CallbackFunctions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
}

/// `fmi2EventInfo` (Model Exchange; only used by the `fmi2NewDiscreteStates` stub).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2EventInfo {
    /// newDiscreteStatesNeeded.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// terminateSimulation.
    pub terminateSimulation: fmi2Boolean,
    /// nominalsOfContinuousStatesChanged.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// valuesOfContinuousStatesChanged.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// nextEventTimeDefined.
    pub nextEventTimeDefined: fmi2Boolean,
    /// nextEventTime.
    pub nextEventTime: fmi2Real,
}
