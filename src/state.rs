//! Plain primitive states shared by scenes, references and diagnostics.

use serde::{Deserialize, Serialize};

/// A primitive gas state at a point: density, velocity, pressure and specific internal
/// energy (ε is carried so that references with different EOS on each side stay exact).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Primitive {
    /// Density ρ.
    pub rho: f64,
    /// Velocity u.
    pub u: f64,
    /// Pressure p.
    pub p: f64,
    /// Specific internal energy ε.
    pub eps: f64,
}
