//! Equations of state.
//!
//! The scheme only needs, per particle and per step, the pressure p(ρ, ε) and the
//! (Eulerian) sound speed c(ρ, ε); the Riemann solvers then work with the Lagrangian
//! sound speed (acoustic impedance) C = ρc. The exact Riemann solver additionally needs an
//! ideal-gas exponent γ on each side ([`EquationOfState::ideal_gamma`]); an EOS that is not
//! an ideal gas returns `None` there, the scheme passes γ = NaN, and a simulation with the exact
//! solver and such a material stops at its first step with a non-physical-state error (NaN
//! density) instead of returning a state (tests/jwl.rs). LLF and HLL use only ρ, u, p, c and E
//! of each side and work with any EOS here.
//!
//! Ideal gas: p = (γ − 1) ρ ε, c² = γ p / ρ.
//!
//! JWL detonation products ([`Jwl`], Lee, Hornig & Kury 1968; parameters from the LLNL
//! Explosives Handbook, Dobratz & Crawford 1985):
//!
//! ```text
//!   p(ρ, ε) = f(V) + ω ρ ε,     f(V) = A (1 − ω/(R1 V)) e^(−R1 V) + B (1 − ω/(R2 V)) e^(−R2 V),
//!   V = ρ0/ρ,                    c² = [(1 + ω) p − f(V) − V f'(V)] / ρ,
//! ```
//!
//! derived and discussed in the [`Jwl`] docs. It is not a γ-law gas, so
//! [`EquationOfState::ideal_gamma`] is `None`: the LLF and HLL solvers work with it (they only use ρ,
//! u, p, c and E of each side); the exact solver does not.

use crate::error::{Result, SolverError};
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
    /// The range of γ every builder of a γ-law gas accepts: 1 < γ ≤ [`IdealGas::GAMMA_MAX`].
    pub const GAMMA_MAX: f64 = 10.0;

    /// A γ-law gas. γ must lie in (1, [`IdealGas::GAMMA_MAX`]] ([`IdealGas::check_gamma`]:
    /// the scene builders and `Simulation::new` check it).
    pub fn new(gamma: f64) -> Self {
        IdealGas { gamma }
    }

    /// `gamma` within (1, [`IdealGas::GAMMA_MAX`]], else an error naming `field`.
    pub fn check_gamma(field: impl Into<String>, gamma: f64) -> crate::Result<()> {
        if gamma.is_finite() && gamma > 1.0 && gamma <= Self::GAMMA_MAX {
            Ok(())
        } else {
            Err(crate::SolverError::invalid(field, gamma, "1 < gamma <= 10"))
        }
    }

    /// Sound speed from ε alone, c = sqrt(γ (γ − 1) max(ε, 0)) (= sqrt(γ p / ρ) without a
    /// division; the pair loop's per-particle pass uses it).
    #[inline]
    pub fn sound_speed_of_eps(&self, eps: f64) -> f64 {
        (self.gamma * (self.gamma - 1.0) * crate::num::fmax(eps, 0.0)).sqrt()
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

/// JWL (Jones-Wilkins-Lee) equation of state of detonation products (Lee, Hornig & Kury 1968,
/// UCRL-50422; the parameter form of the LLNL Explosives Handbook, Dobratz & Crawford 1985):
///
/// ```text
///   p(ρ, ε) = A (1 − ω/(R1 V)) e^(−R1 V) + B (1 − ω/(R2 V)) e^(−R2 V) + ω ρ ε,    V = ρ0/ρ,
/// ```
///
/// with ρ0 the density of the unreacted explosive, V the relative volume and ε the specific
/// internal energy of the products [J/kg]. `e0` is the detonation energy per unit volume of
/// unreacted explosive, E0 [J/m³]; the products of an instantaneous (constant-volume)
/// detonation start at V = 1 with ε0 = E0/ρ0.
///
/// # Sound speed
///
/// Write p = f(V) + ω ρ ε. Then (∂p/∂ε)_ρ = ω ρ and, with dV/dρ = −V/ρ,
/// (∂p/∂ρ)_ε = −(V/ρ) f'(V) + ω ε, where
///
/// ```text
///   f'(V) = Σ_k A_k e^(−R_k V) [ω/(R_k V²) + ω/V − R_k],     (A_1, A_2) = (A, B).
/// ```
///
/// The isentropic sound speed c² = (∂p/∂ρ)_s = (∂p/∂ρ)_ε + (p/ρ²)(∂p/∂ε)_ρ (from dε = (p/ρ²) dρ
/// at constant entropy) becomes, eliminating ω ε = (p − f)/ρ,
///
/// ```text
///   c² = [(1 + ω) p − f(V) − V f'(V)] / ρ = [(1 + ω) p − d(V f)/dV] / ρ .
/// ```
///
/// For V → ∞ the exponentials vanish and c² → (1 + ω) p/ρ: an ideal gas with γ = ω + 1.
/// [`EquationOfState::sound_speed`] uses the pressure it is given (the scheme passes p(ρ, ε),
/// floored at 0), so it depends on (ρ, p) only.
///
/// **Loss of hyperbolicity.** c² ≤ 0 needs d(Vf)/dV ≥ (1 + ω) p ≥ 0. For the TNT set
/// d(Vf)/dV > 0 only for V < 0.3191 (ρ > 3.13 ρ0); for 0.1549 < V < 0.3191 it then needs
/// p < d(Vf)/dV/(1 + ω) < f(V), i.e. ε < 0 (below the cold curve; at V = 0.3: p < 6.4 GPa while
/// f = 81 GPa), and only beyond ρ > 6.46 ρ0 (V < 0.1549) can it happen with ε ≥ 0. Every state with
/// p ≥ 0 and V ≥ 0.3191, and the products' isentrope from V = 1 to 1000, have c² > 0
/// (tests/jwl.rs). Where c² ≤ 0 anyway (e.g. a compressed particle whose
/// pressure the scheme floored at 0) [`EquationOfState::sound_speed`] returns 0, the same
/// convention as the ideal gas at p ≤ 0 (zero impedance, no wave speed); [`Jwl::sound_speed_squared`]
/// gives the raw value for callers that want to detect it. A NaN input gives NaN.
///
/// # States of the LLNL TNT set ([`Jwl::tnt`], tests/jwl.rs)
///
/// * Constant-volume (instantaneous) detonation, V = 1, ε = ε0: p = 8.384 GPa, c = 4080 m/s.
///   A γ-law products gas would give exactly p_CJ/2; the JWL gives 0.399 p_CJ.
/// * Chapman-Jouguet point ([`Jwl::chapman_jouguet`]): V_CJ = 0.7317, p_CJ = 21.00 GPa,
///   D = 6929 m/s (handbook: 21 GPa, 6.93 km/s). The sonic condition c_CJ = D V_CJ, which ties the
///   c² above to the Hugoniot, holds to 3e-10.
/// * c² agrees with finite-difference isentropes (dε = −p dv) to 6e-9 at states with
///   0.35 ≤ V ≤ 1000, 0 ≤ ε ≤ 20 MJ/kg, and to 8e-8 along the products' isentrope from V = 1 to
///   1000, on which c² > 0 everywhere (smallest at V = 1000: c = 359 m/s); there c²ρ/p − (1 + ω)
///   falls from 1.9 at V = 1 to 3e-2 at V = 10, 2e-9 at V = 30 and 0 (underflow) at V = 100.
///
/// # Energy bookkeeping
///
/// For the LLNL TNT set ε0 = E0/ρ0 = 7.0e9/1630 = 4.294 MJ/kg, 2.6 % more than the TNT
/// equivalence 4.184 MJ/kg (1 kg TNT := 4.184 MJ, the definition used by blast-curve scaling
/// such as [`crate::reference::kingery_bulmash`]). A JWL charge of mass W thus carries the energy
/// of 1.026 W kg TNT-equivalent; expanding the products isentropically from V = 1 to V = 1000
/// releases 3.96 MJ/kg of it (92 %), the rest stays as internal energy of the expanded gas.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Jwl {
    /// Density of the unreacted explosive ρ0 [kg/m³].
    pub rho0: f64,
    /// A \[Pa\].
    pub a: f64,
    /// B \[Pa\].
    pub b: f64,
    /// R1 [-].
    pub r1: f64,
    /// R2 [-].
    pub r2: f64,
    /// ω (Grüneisen coefficient of the products at large expansion) [-].
    pub omega: f64,
    /// Detonation energy per unit volume of unreacted explosive E0 [J/m³].
    pub e0: f64,
}

/// The Chapman-Jouguet state of a [`Jwl`] parameter set (see [`Jwl::chapman_jouguet`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChapmanJouguet {
    /// Relative volume V_CJ = ρ0/ρ_CJ.
    pub relative_volume: f64,
    /// CJ pressure \[Pa\].
    pub pressure: f64,
    /// Detonation velocity D_CJ [m/s].
    pub detonation_velocity: f64,
}

impl Jwl {
    /// A JWL parameter set. Checks: ρ0 > 0, A ≥ 0, B ≥ 0, R1 > 0, R2 > 0, ω > 0, E0 ≥ 0, all finite
    /// (ω = 0 would make the energy undefined from the pressure).
    pub fn new(rho0: f64, a: f64, b: f64, r1: f64, r2: f64, omega: f64, e0: f64) -> Result<Self> {
        let check = |name: &str, v: f64, ok: bool, allowed: &str| {
            if v.is_finite() && ok { Ok(()) } else { Err(SolverError::invalid(format!("JWL {name}"), v, allowed)) }
        };
        check("rho0", rho0, rho0 > 0.0, "finite and > 0 [kg/m^3]")?;
        check("A", a, a >= 0.0, "finite and >= 0 [Pa]")?;
        check("B", b, b >= 0.0, "finite and >= 0 [Pa]")?;
        check("R1", r1, r1 > 0.0, "finite and > 0")?;
        check("R2", r2, r2 > 0.0, "finite and > 0")?;
        check("omega", omega, omega > 0.0, "finite and > 0")?;
        check("E0", e0, e0 >= 0.0, "finite and >= 0 [J/m^3]")?;
        Ok(Jwl { rho0, a, b, r1, r2, omega, e0 })
    }

    /// TNT (ρ0 = 1630 kg/m³) from the LLNL Explosives Handbook (Dobratz & Crawford 1985):
    /// A = 371.2 GPa, B = 3.231 GPa, R1 = 4.15, R2 = 0.95, ω = 0.30, E0 = 7.0 GJ/m³
    /// (D_CJ = 6.93 km/s, p_CJ = 21 GPa in the handbook).
    pub fn tnt() -> Self {
        Jwl { rho0: 1630.0, a: 371.2e9, b: 3.231e9, r1: 4.15, r2: 0.95, omega: 0.30, e0: 7.0e9 }
    }

    /// TNT's detonation velocity D_CJ (m/s) and Chapman-Jouguet pressure p_CJ (Pa) in the LLNL
    /// handbook, the data of [`Jwl::tnt`]'s fit (a programmed burn's front speed and CJ volume).
    pub const TNT_DETONATION: (f64, f64) = (6930.0, 21.0e9);

    /// ε0 = E0/ρ0, the specific internal energy of the products of a constant-volume detonation.
    pub fn initial_specific_energy(&self) -> f64 {
        self.e0 / self.rho0
    }

    /// The relative volume V = ρ0/ρ.
    #[inline]
    pub fn relative_volume(&self, rho: f64) -> f64 {
        self.rho0 / rho
    }

    /// f(V) = A (1 − ω/(R1 V)) e^(−R1 V) + B (1 − ω/(R2 V)) e^(−R2 V), the pressure at ε = 0.
    #[inline]
    pub fn reference_pressure(&self, v: f64) -> f64 {
        let w = self.omega;
        self.a * (1.0 - w / (self.r1 * v)) * (-self.r1 * v).exp() + self.b * (1.0 - w / (self.r2 * v)) * (-self.r2 * v).exp()
    }

    /// d(V f)/dV = Σ_k A_k e^(−R_k V) (1 + ω − R_k V), the term that enters c².
    #[inline]
    pub fn d_vf_dv(&self, v: f64) -> f64 {
        let w = self.omega;
        self.a * (-self.r1 * v).exp() * (1.0 + w - self.r1 * v) + self.b * (-self.r2 * v).exp() * (1.0 + w - self.r2 * v)
    }

    /// The raw c² = [(1 + ω) p − d(Vf)/dV] / ρ (may be ≤ 0 outside the hyperbolic domain).
    #[inline]
    pub fn sound_speed_squared(&self, rho: f64, p: f64) -> f64 {
        let v = self.relative_volume(rho);
        ((1.0 + self.omega) * p - self.d_vf_dv(v)) / rho
    }

    /// The Chapman-Jouguet point: the tangency of the Rayleigh line p = ρ0² D² (1/ρ0 − 1/ρ) with
    /// the products' Hugoniot from the unreacted state (p ≈ 0, ε = ε0),
    /// ε = ε0 + ½ p (1/ρ0 − 1/ρ), i.e. p_H(V) = [f(V) + ω ρ0 ε0/V] / [1 − ω (1 − V)/(2V)],
    /// found as the minimum of D² = p_H(V)/(ρ0 (1 − V)) over ω/(2 + ω) < V < 1 (golden-section
    /// search, 200 steps, relative volume to ~1e-12).
    pub fn chapman_jouguet(&self) -> ChapmanJouguet {
        let w = self.omega;
        let e0 = self.initial_specific_energy();
        let p_h = |v: f64| (self.reference_pressure(v) + w * self.rho0 * e0 / v) / (1.0 - w * (1.0 - v) / (2.0 * v));
        let d2 = |v: f64| p_h(v) / (self.rho0 * (1.0 - v));
        let v_lo = w / (2.0 + w);
        let (mut lo, mut hi) = (v_lo + 1e-6 * (1.0 - v_lo), 1.0 - 1e-9);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let mut x1 = hi - g * (hi - lo);
        let mut x2 = lo + g * (hi - lo);
        let (mut f1, mut f2) = (d2(x1), d2(x2));
        for _ in 0..200 {
            if f1 < f2 {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - g * (hi - lo);
                f1 = d2(x1);
            } else {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + g * (hi - lo);
                f2 = d2(x2);
            }
        }
        let v = 0.5 * (lo + hi);
        ChapmanJouguet { relative_volume: v, pressure: p_h(v), detonation_velocity: d2(v).sqrt() }
    }
}

impl EquationOfState for Jwl {
    #[inline]
    fn pressure(&self, rho: f64, eps: f64) -> f64 {
        self.reference_pressure(self.relative_volume(rho)) + self.omega * rho * eps
    }
    #[inline]
    fn sound_speed(&self, rho: f64, _eps: f64, p: f64) -> f64 {
        let c2 = self.sound_speed_squared(rho, p);
        if c2 > 0.0 {
            c2.sqrt()
        } else if c2.is_nan() {
            f64::NAN
        } else {
            0.0
        }
    }
    #[inline]
    fn internal_energy(&self, rho: f64, p: f64) -> f64 {
        (p - self.reference_pressure(self.relative_volume(rho))) / (self.omega * rho)
    }
    fn ideal_gamma(&self) -> Option<f64> {
        None
    }
    fn name(&self) -> String {
        format!(
            "JWL (rho0 = {}, A = {:e}, B = {:e}, R1 = {}, R2 = {}, omega = {}, E0 = {:e})",
            self.rho0, self.a, self.b, self.r1, self.r2, self.omega, self.e0
        )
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
    /// JWL detonation products.
    Jwl(Jwl),
}

impl Eos {
    /// The EOS as a trait object.
    #[inline]
    pub fn as_dyn(&self) -> &dyn EquationOfState {
        match self {
            Eos::Ideal(g) => g,
            Eos::Jwl(j) => j,
        }
    }
}

impl Material {
    /// An ideal-gas material.
    pub fn ideal(name: &str, gamma: f64) -> Self {
        Material { name: name.to_string(), eos: Eos::Ideal(IdealGas::new(gamma)) }
    }
    /// A material of JWL detonation products (see [`Jwl::new`] for the parameter checks).
    pub fn jwl(name: &str, jwl: Jwl) -> Self {
        Material { name: name.to_string(), eos: Eos::Jwl(jwl) }
    }
}
