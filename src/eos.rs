//! Equations of state.
//!
//! The scheme only needs, per particle and per step, the pressure p(ρ, ε) and the
//! (Eulerian) sound speed c(ρ, ε); the Riemann solvers then work with the Lagrangian
//! sound speed (acoustic impedance) C = ρc. The exact Riemann solver additionally needs an
//! ideal-gas exponent γ on each side ([`EquationOfState::ideal_gamma`]); an EOS that is not
//! an ideal gas returns `None` there and the exact solver refuses it with a clear error.
//!
//! Ideal gas: p = (γ − 1) ρ ε, c² = γ p / ρ.

use serde::{Deserialize, Serialize};
use std::fmt::Debug;

/// A caloric equation of state p(ρ, ε).
pub trait EquationOfState: Debug + Send + Sync {
    /// Pressure from density and specific internal energy.
    fn pressure(&self, rho: f64, eps: f64) -> f64;
    /// Eulerian sound speed from density and pressure (and ε where the EOS needs it).
    fn sound_speed(&self, rho: f64, eps: f64, p: f64) -> f64;
    /// Specific internal energy from density and pressure.
    fn internal_energy(&self, rho: f64, p: f64) -> f64;
    /// γ if this is an ideal (γ-law) gas, used by the exact Riemann solver.
    fn ideal_gamma(&self) -> Option<f64>;
    /// Short name for logs.
    fn name(&self) -> String;
}

/// Ideal gas with constant ratio of specific heats γ > 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IdealGas {
    /// Ratio of specific heats.
    pub gamma: f64,
}

impl IdealGas {
    /// A γ-law gas. γ must be > 1 (checked by the scene builders).
    pub fn new(gamma: f64) -> Self {
        IdealGas { gamma }
    }
}

impl EquationOfState for IdealGas {
    #[inline]
    fn pressure(&self, rho: f64, eps: f64) -> f64 {
        (self.gamma - 1.0) * rho * eps
    }
    #[inline]
    fn sound_speed(&self, rho: f64, _eps: f64, p: f64) -> f64 {
        (self.gamma * p.max(0.0) / rho).sqrt()
    }
    #[inline]
    fn internal_energy(&self, rho: f64, p: f64) -> f64 {
        p / ((self.gamma - 1.0) * rho)
    }
    fn ideal_gamma(&self) -> Option<f64> {
        Some(self.gamma)
    }
    fn name(&self) -> String {
        format!("ideal gas (gamma = {})", self.gamma)
    }
}

/// A material: a name and its equation of state (the EOS kinds the library knows, as a
/// closed enum so that simulation states stay serialisable and cloneable).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Name for logs and outputs ("gas", "charge", "air", ...).
    pub name: String,
    /// Its equation of state.
    pub eos: Eos,
}

/// The equations of state available to materials.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Eos {
    /// γ-law ideal gas.
    Ideal(IdealGas),
}

impl Eos {
    /// The EOS as a trait object.
    #[inline]
    pub fn as_dyn(&self) -> &dyn EquationOfState {
        match self {
            Eos::Ideal(g) => g,
        }
    }
}

impl Material {
    /// An ideal-gas material.
    pub fn ideal(name: &str, gamma: f64) -> Self {
        Material { name: name.to_string(), eos: Eos::Ideal(IdealGas::new(gamma)) }
    }
}
