//! Errors of the solver library.
//!
//! Every variant carries the context a user needs to act on it: the bad value and the
//! allowed range for configuration errors, the particle, the time and the cause for a
//! failed step. The FMI adapter maps them to `fmi2Error` / `fmi2Discard` in one place.

use thiserror::Error;

/// A number for a message or a table: the shortest round-trip decimal, in exponent form for
/// very small or large magnitudes (1e300 is not 301 digits).
pub fn shown(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-4..1e16).contains(&a) { format!("{v}") } else { format!("{v:e}") }
}

/// A derived value (a limit computed from the user's input, not the input itself) for a
/// message: six significant digits, in the form of [`shown`].
pub fn rounded(v: f64) -> String {
    shown(format!("{v:.5e}").parse().unwrap_or(v))
}

/// Everything that can go wrong in the solver library.
#[derive(Debug, Clone, Error, PartialEq)]
#[non_exhaustive]
pub enum SolverError {
    /// A configuration value is outside its allowed range.
    #[error("invalid value for {field}: {value} (allowed: {allowed})")]
    InvalidConfig {
        /// Name of the parameter, as the user spells it.
        field: String,
        /// The value that was given, formatted.
        value: String,
        /// The allowed range or set, in words.
        allowed: String,
    },
    /// A particle reached a non-physical state during a step.
    #[error("non-physical state at particle {particle} (x = {x:.6e}) at t = {time:.9e}: {cause}")]
    NonPhysicalState {
        /// Index of the particle (in position order).
        particle: usize,
        /// Its position.
        x: f64,
        /// Simulation time at the start of the failed step.
        time: f64,
        /// What was wrong (e.g. "density is NaN").
        cause: String,
    },
    /// The stable time step collapsed.
    #[error("time step collapsed to {dt:.3e} at t = {time:.9e} (limit {limit}, particle {particle})")]
    StepSizeTooSmall {
        /// Simulation time.
        time: f64,
        /// The step the criteria allowed.
        dt: f64,
        /// Which criterion limited it.
        limit: &'static str,
        /// The particle that set the limit.
        particle: usize,
    },
    /// The run would take more steps than its budget ([`crate::simulation::Simulation::set_step_budget`]).
    #[error(
        "at its current step ({dt:.3e} s at t = {time:.6e}{setter}) the run would take about {projected:.2e} steps to t = {target}, beyond the budget of {budget} (steps usually grow as a blast spreads, so this may overstate it): lower the end time, the distances or the resolution, or raise the budget"
    )]
    StepBudget {
        /// Steps taken plus the time left over the last step.
        projected: f64,
        /// The budget.
        budget: u64,
        /// Target time of the advance.
        target: f64,
        /// Simulation time.
        time: f64,
        /// The last step.
        dt: f64,
        /// Which criterion and particle set that step, and the particle's state (empty
        /// without particles): where a step collapsed, this names the gas that did it.
        setter: String,
    },
    /// The requested target time lies before the current time.
    #[error("target time {target} lies before the current time {time}")]
    TimeBeforeCurrent {
        /// Requested time.
        target: f64,
        /// Current time.
        time: f64,
    },
    /// Parameters that cannot be combined; the message names each of them with its value
    /// and says what to set.
    #[error("{0}")]
    Conflict(String),
    /// A feature that is not available for the chosen combination.
    #[error("unsupported: {0}")]
    Unsupported(String),
    /// A reference solution could not be computed.
    #[error("reference solution: {0}")]
    Reference(String),
}

impl SolverError {
    /// Shorthand for [`SolverError::InvalidConfig`].
    pub fn invalid(field: impl Into<String>, value: impl std::fmt::Display, allowed: impl Into<String>) -> Self {
        SolverError::InvalidConfig { field: field.into(), value: value.to_string(), allowed: allowed.into() }
    }
}

/// Result alias of the library (the error defaults to [`SolverError`], so that
/// `Result<T, E>` with another error still reads as the standard one after
/// `use sphblast::prelude::*`).
pub type Result<T, E = SolverError> = std::result::Result<T, E>;

/// The message of a caught panic's payload (`&str` or `String`, as `panic!` makes them), or
/// "(non-string panic payload)"; for the places that turn a panic into an error.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".to_string()
    }
}
