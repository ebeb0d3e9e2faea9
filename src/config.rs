//! Scheme configuration with validation.

use crate::error::{Result, SolverError};
use crate::kernel::KernelKind;
use crate::riemann::RiemannSolverKind;
use serde::{Deserialize, Serialize};

/// How the pairwise gradient weight k_ij is formed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Symmetric first-moment renormalisation: k_ij = (B_i + B_j) W'_ij with
    /// B_i = 1 / Σ_j v_j |x_ij| |W'_ij| (our extension, METHOD.md §1.8; conservative).
    #[default]
    Corrected,
    /// As in the paper: k_ij = 2 W'_ij.
    Paper,
}

impl Mode {
    /// Both modes.
    pub const ALL: [Mode; 2] = [Mode::Corrected, Mode::Paper];
    /// Name as used on the command line and in the FMU.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Corrected => "corrected",
            Mode::Paper => "paper",
        }
    }
    /// Parse a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }
}

/// Numerical parameters of the scheme.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SchemeConfig {
    /// Riemann solver of the pair interaction.
    pub solver: RiemannSolverKind,
    /// Gradient weight mode.
    pub mode: Mode,
    /// Smoothing kernel.
    pub kernel: KernelKind,
    /// Smoothing-length factor η in h_i = η v_i^{1/D}.
    pub eta: f64,
    /// Acoustic Courant number: Δt ≤ CFL · h_ij / (max(c_i, c_j) − min(0, (u_i − u_j)·e_ij)).
    pub cfl: f64,
    /// Volume-change limit: Δt ≤ volume_limit / max |(∇·u)_i|.
    pub volume_limit: f64,
}

impl Default for SchemeConfig {
    fn default() -> Self {
        SchemeConfig {
            solver: RiemannSolverKind::Hll,
            mode: Mode::Corrected,
            kernel: KernelKind::CubicSpline,
            eta: 1.3,
            cfl: 0.25,
            volume_limit: 0.2,
        }
    }
}

impl SchemeConfig {
    /// Check every field against its allowed range.
    pub fn validate(&self) -> Result<()> {
        if !(self.eta.is_finite() && self.eta >= 0.8 && self.eta <= 4.0) {
            return Err(SolverError::invalid("eta", self.eta, "0.8 <= eta <= 4"));
        }
        if !(self.cfl.is_finite() && self.cfl > 0.0 && self.cfl <= 1.0) {
            return Err(SolverError::invalid("cfl", self.cfl, "0 < cfl <= 1"));
        }
        if !(self.volume_limit.is_finite() && self.volume_limit > 0.0 && self.volume_limit < 1.0) {
            return Err(SolverError::invalid("volume_limit", self.volume_limit, "0 < volume_limit < 1"));
        }
        Ok(())
    }
}
