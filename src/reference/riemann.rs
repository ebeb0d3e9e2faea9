//! Exact self-similar solution of the ideal-gas Riemann problem, sampled at (x, t).
//! (Stub: being written.)

use crate::riemann::exact::GasSide;
use crate::state::Primitive;

/// A Riemann problem with its diaphragm at `x0` at time 0.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ExactRiemann {
    /// Left state.
    pub left: GasSide,
    /// Right state.
    pub right: GasSide,
    /// Initial diaphragm position.
    pub x0: f64,
}

impl ExactRiemann {
    /// The exact state at (x, t); for t <= 0 the initial state.
    pub fn sample(&self, _x: f64, _t: f64) -> Primitive {
        unimplemented!()
    }
    /// Speeds of the leftmost and rightmost waves (lab frame), e.g. to size domains.
    pub fn extreme_wave_speeds(&self) -> (f64, f64) {
        unimplemented!()
    }
}
