//! Exact Riemann solver for ideal gases (Toro 2009, Ch. 4), used both in the pair loop
//! (`exact` solver) and by the reference solutions of `reference::riemann`.
//! (Stub: being written.)

use super::{InterfaceFlux, SideState};

/// An ideal-gas state on one side of a Riemann problem.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GasSide {
    /// Density.
    pub rho: f64,
    /// Velocity.
    pub u: f64,
    /// Pressure.
    pub p: f64,
    /// Ratio of specific heats of this side.
    pub gamma: f64,
}

/// The star region of the exact solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StarState {
    /// Star pressure p* (0 if vacuum is generated).
    pub p: f64,
    /// Star (contact) velocity u*.
    pub u: f64,
    /// Newton iterations used.
    pub iterations: u32,
    /// Whether the solution contains a vacuum.
    pub vacuum: bool,
}

/// Star state of the Riemann problem (left | right) to relative tolerance `tol`.
pub fn star_state(_l: &GasSide, _r: &GasSide, _tol: f64) -> StarState {
    unimplemented!("exact solver being written")
}

/// Pair-loop flux: F* = [-u*, p*, p* u*].
#[inline]
pub fn flux(_l: &SideState, _r: &SideState) -> InterfaceFlux {
    unimplemented!("exact solver being written")
}
