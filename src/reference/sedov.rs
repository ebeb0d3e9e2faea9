//! Exact Sedov-Taylor (Sedov-von Neumann-Taylor) point-blast solution in planar, cylindrical
//! and spherical geometry, uniform ambient density (ω = 0), any 1 < γ ≤ 10.
//!
//! An energy E is released at t = 0 at the centre r = 0 of a cold gas at rest (ρ = ρ0,
//! u = 0, p = 0, ideal gas p = (γ − 1) ρ ε). The strong shock and the flow behind it are
//! self-similar (Sedov 1959, Ch. IV; the closed form of Kamm 2000, LA-UR-00-6055, and of
//! Kamm & Timmes 2007, "On efficient generation of numerically robust Sedov solutions",
//! LA-UR-07-2849, here with ω = 0). The equations of the module are written out in
//! `docs/sedov.md` too, with the verification figures.
//!
//! # Conventions
//!
//! j = 1, 2, 3 for [`Geometry::Planar`], [`Geometry::Cylindrical`], [`Geometry::Spherical`];
//! r ≥ 0 is the distance from the centre (plane, axis or point). The energy is
//!
//! ```text
//!   E = ∫_0^R (ρ u²/2 + p/(γ − 1)) A_j r^(j−1) dr ,   A_1 = 1,  A_2 = 2π,  A_3 = 4π
//! ```
//!
//! (J, J/m, J/m² in SI): the whole energy for cylinders and spheres, and for the planar blast
//! **the energy per unit area in the half space x ≥ 0**. That is the `charge` scene: a charge
//! next to a reflecting wall at x = 0 with E per unit area deposited in x ≥ 0, which is the
//! same flow as a free symmetric planar blast with the energy 2E on the whole line (build that
//! one with [`SedovSolution::planar_full_line`]). It is also the convention of Kamm's and of
//! LANL's ExactPack planar problem (`dV = dr` on 0 ≤ r ≤ R). With γ = 1.4 it gives
//! ξ0 = 1.228965, the constant 1.2290 of the `charge` scene's Sedov law.
//!
//! # Shock
//!
//! ```text
//!   R(t) = ξ0 (E/ρ0)^(1/(j+2)) t^(2/(j+2)),   ξ0 = α^(−1/(j+2)),   E = α ρ0 R^(j+2) / t²
//!   U(t) = dR/dt = 2 R / ((j + 2) t)
//!   post-shock (strong-shock Rankine-Hugoniot):
//!   ρ2 = ρ0 (γ+1)/(γ−1),  u2 = 2U/(γ+1),  p2 = 2 ρ0 U²/(γ+1),  ε2 = 2U²/(γ+1)²
//! ```
//!
//! # Similarity solution (Kamm & Timmes 2007, Eqs. 13-48 with ω = 0)
//!
//! With λ = r/R ∈ [0, 1] the state inside the shock is ρ = ρ2 g(λ), u = u2 f(λ),
//! p = p2 h(λ), and u = r V / t. Along the parameter V,
//!
//! ```text
//!   a = (j+2)(γ+1)/4,  b = (γ+1)/(γ−1),  c = (j+2)γ/2,  e = (2 + j(γ−1))/2,
//!   D = 3j − 2 − (j − 2)γ,  d = (j+2)(γ+1)/D
//!   x1 = a V,  x2 = b (c V − 1),  x3 = d (1 − e V),  x4 = b (1 − (j+2) V/2)
//!   a0 = 2/(j+2),  a2 = −(γ−1)/(2(γ−1) + j),  a3 = j/(2(γ−1) + j),
//!   a1 = (j+2)γ/(2 + j(γ−1)) · [2j(2−γ)/(γ(j+2)²) − a2],  a4 = (j+2) a1/(2−γ),  a5 = −2/(2−γ)
//!   λ = x1^(−a0) x2^(−a2) x3^(−a1)
//!   f = x1 λ,   g = x2^a3 x3^a4 x4^a5,   h = x1^(j a0) x3^(a4 − 2 a1) x4^(1 + a5)
//! ```
//!
//! (the exponents are Kamm-Timmes' α0 … α5, renamed so as not to clash with the energy
//! constant α). V runs from V2 = 4/((j+2)(γ+1)) at the shock (where x1 = x2 = x3 = x4 = 1,
//! so f = g = h = 1: the Rankine-Hugoniot state) towards the centre.
//!
//! **Families** (Kamm & Timmes §2.2, with ω = 0 and V* = 2/(j(γ−1) + 2)):
//!
//! * *standard*, V2 < V* ⇔ D > 0: every planar and cylindrical case and the spherical
//!   γ < 7. V falls to V0 = 2/((j+2)γ) at the centre (x2 → 0): ρ → 0 like λ^(j/(γ−1)),
//!   p → a finite value p2 h(0), u → 0, and ε = p/((γ−1)ρ) → ∞.
//! * *singular*, V2 = V* ⇔ D = 0: only spherical γ = 7 in 1 < γ ≤ 10. V = V2 throughout and
//!   f = λ, g = λ^(j−2), h = λ^j (Kamm & Timmes Eqs. 57-59); α = (γ+1)/(γ−1) 2^j π /
//!   (j ((γ−1) j + 2)²) = 4π/450 exactly.
//! * *vacuum*, V2 > V* ⇔ D < 0: spherical 7 < γ ≤ 10. V rises to Vv = 2/(j+2) (x4 → 0) at
//!   λv = λ(Vv) > 0: the gas is a shell λv ≤ λ ≤ 1 around a vacuum (ρ = p = ε = 0) of radius
//!   r_v = λv R(t); ρ, p and ε fall to 0 at its edge.
//!
//! The "special singularities" of Kamm & Timmes, ω = ω2 = (2(γ−1) + j)/γ (zero denominator
//! of a2, a3) and ω = ω3 = j(2 − γ) (zero denominator of a4, a5), reduce for ω = 0 to
//! γ = 1 − j/2 (outside the range) and **γ = 2**, where a4 and a5 are infinite while the
//! solution is smooth in γ. This module removes that singularity analytically instead of
//! switching formulas in a band around γ = 2 as Kamm & Timmes do: with P = 2 + j(γ−1),
//! Q = 2(γ−1) + j and the exact identities x3/x4 = 1 + (γ−2) y,
//! y = s w0 j (j+2)(γ+1)² / (2(γ−1) D x4) and (j+2) a1 − 2 = −(γ−2)(j−2) D/(P Q),
//!
//! ```text
//!   a4 ln x3 + a5 ln x4 = (j−2) D/(P Q) · ln x3 − 2 ln(1 + (γ−2) y)/(γ−2)
//! ```
//!
//! whose last term tends to −2y at γ = 2 (evaluated with ln_1p; it reproduces the γ = 2
//! formulas of Kamm & Timmes Eqs. 23-25, with x3 = x4 there). The vacuum family uses the
//! plain a4, a5 (γ > 7 is far from 2).
//!
//! # Numerically robust parametrisation
//!
//! V is never used as the unknown (near the centre and near γ = 7 the interesting range of V
//! shrinks below the resolution of a double). Instead V = V2 − w0 s with w0 = V2 − V_end
//! (V_end = V0 or Vv) and s ∈ [0, 1] from the shock to the inner end, so that exactly
//!
//! ```text
//!   x_i = 1 + k_i s,   k1 = −a w0,  k2 = −b c w0,  k3 = d e w0,  k4 = b (j+2) w0/2
//! ```
//!
//! with k2 = −1 (standard) or k4 = −1 (vacuum): the vanishing factor is 1 − s. The unknown is
//! τ ∈ ℝ with s = 1/(1 + e^(−τ)), 1 − s = 1/(1 + e^τ), so both s (near the shock) and 1 − s
//! (near the centre or the vacuum edge) keep full relative precision, and every logarithm is
//! a `ln_1p` or an exact `−ln(1 + e^(±τ))`. ln λ(τ) is monotonic; `sample` solves
//! ln λ(τ) = ln(r/R) by Newton's method safeguarded by bisection on an expanding bracket
//! (machine precision, about 10 evaluations per point).
//!
//! # Energy integral
//!
//! ```text
//!   J1 = ∫ b g V² λ^(j+1) dλ,   J2 = 8/((j+2)²(γ+1)) ∫ h λ^(j−1) dλ   over the gas
//!   α  = A_j (J1/2 + J2/(γ−1))        (Kamm & Timmes Eqs. 66-69; J1, J2 = their I1, I2)
//! ```
//!
//! computed at construction as integrals over τ ∈ ℝ (dλ = λ (d ln λ/dτ) dτ; the integrands
//! decay exponentially at both ends) with the substitution τ = τ½ + sinh ζ (τ½: λ = ½) and
//! the trapezoidal rule in ζ, halving the step until two levels agree to 1e-13 (relative).
//! Measured against the independent table of Hancock (blast-ips, "alpha table", error
//! ≤ 1e-7) the values agree within his error estimates (1e-9 at γ = 1.4;
//! `tests/sedov_exact.rs`). Kamm & Timmes 2007, Table 4 quote J1 to all 6 digits but J2 a
//! little low, by 4.4e-4 (planar), 4.0e-5 (cylindrical) and 1.8e-5 (spherical) relative at
//! γ = 1.4, hence α by 3.6e-4, 3.4e-5 and 1.4e-5; the energies of the LANL
//! standard problems (0.0673185, 0.311357, 0.851072 for R = 0.5, 0.75, 1 at t = 1 with
//! ρ0 = 1, γ = 1.4) inherit that for the planar case (R = 0.49994 at t = 1).
//!
//! # Outside the shock and ambient pressure
//!
//! For r > R(t) (and for t ≤ 0) the gas is at rest at ρ0 and the ambient pressure
//! `ambient_pressure` (default 0, [`SedovSolution::with_ambient_pressure`]). The ambient
//! pressure is used **only for this outside state**: the solution inside is the strong-shock
//! (p0 = 0) Sedov solution, an approximation with relative errors of order p0/p2 (the shock
//! Mach number is M ≈ U/c0, p2/p0 ≈ 2γ M²/(γ+1)); it is not the solution of a blast with
//! counter-pressure.

use crate::error::{Result, SolverError};
use crate::state::Primitive;
use serde::{Deserialize, Serialize};

pub use crate::geometry::Geometry;

/// The three solution families of Kamm & Timmes for ω = 0 (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SedovFamily {
    /// D > 0: gas down to the centre, ρ → 0 and p → finite there.
    Standard,
    /// D = 0 (spherical γ = 7): f = λ, g = λ^(j−2), h = λ^j.
    Singular,
    /// D < 0 (spherical γ > 7): a shell of gas around a vacuum of radius λv R.
    Vacuum,
}

impl SedovFamily {
    /// Name: "standard", "singular", "vacuum".
    pub fn name(self) -> &'static str {
        match self {
            SedovFamily::Standard => "standard",
            SedovFamily::Singular => "singular",
            SedovFamily::Vacuum => "vacuum",
        }
    }
}

/// The dimensionless similarity functions at one λ = r/R: ρ = ρ2 g, u = u2 f, p = p2 h,
/// u = r V/t (Kamm & Timmes' λ, V, f, g, h).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimilarityPoint {
    /// λ = r/R.
    pub lambda: f64,
    /// V = u t / r.
    pub v: f64,
    /// f = u/u2.
    pub f: f64,
    /// g = ρ/ρ2.
    pub g: f64,
    /// h = p/p2.
    pub h: f64,
}

/// Largest γ accepted.
pub const GAMMA_MAX: f64 = 10.0;

/// Relative tolerance of the energy quadrature (two trapezoid levels agree to this).
const QUAD_TOLERANCE: f64 = 1e-13;

/// The exact Sedov-Taylor blast wave (see the module docs for equations and conventions).
#[derive(Debug, Clone, PartialEq)]
pub struct SedovSolution {
    geometry: Geometry,
    gamma: f64,
    rho0: f64,
    energy: f64,
    ambient_pressure: f64,
    sim: Similarity,
    j1: f64,
    j2: f64,
    alpha: f64,
    xi0: f64,
}

impl SedovSolution {
    /// The blast of energy `energy` (J spherical, J/m cylindrical, J/m² planar: the energy
    /// in the half space x ≥ 0, see the module docs) in gas of density `rho0` and ratio of
    /// specific heats `gamma`, ambient pressure 0.
    ///
    /// Errors: `gamma` not in (1, 10], `rho0` or `energy` not finite and > 0.
    pub fn new(geometry: Geometry, gamma: f64, rho0: f64, energy: f64) -> Result<Self> {
        if !(gamma.is_finite() && gamma > 1.0 && gamma <= GAMMA_MAX) {
            return Err(SolverError::invalid("gamma", gamma, "1 < gamma <= 10 (Sedov solution)"));
        }
        if !(rho0.is_finite() && rho0 > 0.0) {
            return Err(SolverError::invalid("rho0", rho0, "finite and > 0 (ambient density)"));
        }
        if !(energy.is_finite() && energy > 0.0) {
            return Err(SolverError::invalid("energy", energy, "finite and > 0 (blast energy)"));
        }
        let sim = Similarity::new(geometry.dimension(), gamma);
        let (j1, j2) = sim.integrals()?;
        let alpha = geometry.area_factor() * (0.5 * j1 + j2 / (gamma - 1.0));
        if !(alpha.is_finite() && alpha > 0.0) {
            return Err(SolverError::Reference(format!(
                "Sedov energy integral alpha = {alpha} for {geometry}, gamma = {gamma} is not finite and > 0"
            )));
        }
        let xi0 = alpha.powf(-1.0 / (geometry.dimension() as f64 + 2.0));
        Ok(SedovSolution { geometry, gamma, rho0, energy, ambient_pressure: 0.0, sim, j1, j2, alpha, xi0 })
    }

    /// The free symmetric planar blast with `energy_full_line` per unit area on the whole
    /// line (both sides of the plane): the same as `new(Planar, gamma, rho0,
    /// energy_full_line / 2)`.
    pub fn planar_full_line(gamma: f64, rho0: f64, energy_full_line: f64) -> Result<Self> {
        if !(energy_full_line.is_finite() && energy_full_line > 0.0) {
            return Err(SolverError::invalid("energy", energy_full_line, "finite and > 0 (blast energy on the whole line)"));
        }
        Self::new(Geometry::Planar, gamma, rho0, 0.5 * energy_full_line)
    }

    /// The same blast with the ambient pressure `p0` for the state outside the shock (an
    /// approximation: the inside stays the p0 = 0 solution; see the module docs).
    ///
    /// Errors: `p0` not finite and ≥ 0.
    pub fn with_ambient_pressure(mut self, p0: f64) -> Result<Self> {
        if !(p0.is_finite() && p0 >= 0.0) {
            return Err(SolverError::invalid("ambient_pressure", p0, "finite and >= 0"));
        }
        self.ambient_pressure = p0;
        Ok(self)
    }

    /// Geometry.
    pub fn geometry(&self) -> Geometry {
        self.geometry
    }

    /// Ratio of specific heats γ.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// Ambient density ρ0.
    pub fn rho0(&self) -> f64 {
        self.rho0
    }

    /// Blast energy E (per the convention of the module docs).
    pub fn energy(&self) -> f64 {
        self.energy
    }

    /// Ambient pressure used outside the shock (0 unless set).
    pub fn ambient_pressure(&self) -> f64 {
        self.ambient_pressure
    }

    /// Solution family (standard, singular, vacuum).
    pub fn family(&self) -> SedovFamily {
        self.sim.family
    }

    /// The energy constant α(γ, j): E = α ρ0 R^(j+2)/t².
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// ξ0 = α^(−1/(j+2)): R = ξ0 (E/ρ0)^(1/(j+2)) t^(2/(j+2)).
    pub fn xi0(&self) -> f64 {
        self.xi0
    }

    /// The two energy integrals (J1, J2) (Kamm & Timmes' I1, I2; module docs).
    pub fn energy_integrals(&self) -> (f64, f64) {
        (self.j1, self.j2)
    }

    fn exponent(&self) -> f64 {
        1.0 / (self.geometry.dimension() as f64 + 2.0)
    }

    /// Shock radius R(t) = ξ0 (E/ρ0)^(1/(j+2)) t^(2/(j+2)); 0 for t ≤ 0.
    pub fn shock_radius(&self, t: f64) -> f64 {
        if t > 0.0 { self.xi0 * (self.energy / self.rho0 * t * t).powf(self.exponent()) } else { 0.0 }
    }

    /// Shock speed U(t) = 2 R/((j+2) t) (t > 0; +∞ at t = 0 and 0 for t < 0, before the
    /// release).
    pub fn shock_speed(&self, t: f64) -> f64 {
        if t > 0.0 {
            2.0 * self.exponent() * self.shock_radius(t) / t
        } else if t == 0.0 {
            f64::INFINITY
        } else {
            0.0
        }
    }

    /// The time at which the shock reaches the distance |r|: the inverse of
    /// [`SedovSolution::shock_radius`], t = (|r|/ξ0)^((j+2)/2) (ρ0/E)^(1/2).
    pub fn arrival_time(&self, r: f64) -> f64 {
        let j2 = self.geometry.dimension() as f64 + 2.0;
        (r.abs() / self.xi0).powf(0.5 * j2) * (self.rho0 / self.energy).sqrt()
    }

    /// Radius of the central vacuum λv R(t) (vacuum family only).
    pub fn vacuum_radius(&self, t: f64) -> Option<f64> {
        (self.sim.family == SedovFamily::Vacuum).then(|| self.sim.ln_lambda_inner.exp() * self.shock_radius(t))
    }

    /// The ambient state outside the shock: (ρ0, 0, p0, p0/((γ−1)ρ0)).
    pub fn ambient(&self) -> Primitive {
        let p = self.ambient_pressure;
        Primitive { rho: self.rho0, u: 0.0, p, eps: p / ((self.gamma - 1.0) * self.rho0) }
    }

    /// The strong-shock Rankine-Hugoniot state just behind the shock at time t > 0:
    /// ρ2 = ρ0 (γ+1)/(γ−1), u2 = 2U/(γ+1), p2 = 2ρ0U²/(γ+1), ε2 = 2U²/(γ+1)² (for t ≤ 0 the
    /// ambient state).
    pub fn post_shock(&self, t: f64) -> Primitive {
        if t <= 0.0 {
            return self.ambient();
        }
        let g = self.gamma;
        let us = self.shock_speed(t);
        Primitive {
            rho: self.rho0 * (g + 1.0) / (g - 1.0),
            u: 2.0 * us / (g + 1.0),
            p: 2.0 * self.rho0 * us * us / (g + 1.0),
            eps: 2.0 * us * us / ((g + 1.0) * (g + 1.0)),
        }
    }

    /// The similarity functions at λ = r/R ∈ [0, 1] (see [`SimilarityPoint`]). In the
    /// vacuum (λ < λv) g = h = 0, f = a Vv λ and V = Vv (the similarity point's speed,
    /// as in [`SedovSolution::sample`]).
    ///
    /// Errors: λ not in [0, 1].
    pub fn similarity(&self, lambda: f64) -> Result<SimilarityPoint> {
        if !(0.0..=1.0).contains(&lambda) {
            return Err(SolverError::invalid("lambda", lambda, "0 <= lambda <= 1 (r/R inside the shock)"));
        }
        let ln_lambda = if lambda > 0.5 { (lambda - 1.0).ln_1p() } else { lambda.ln() };
        Ok(self.sim.point(lambda, ln_lambda))
    }

    /// The exact state at distance r from the centre at time t.
    ///
    /// * t ≤ 0 or |r| > R(t): the ambient state [`SedovSolution::ambient`];
    /// * |r| ≤ R(t): ρ = ρ2 g, u = u2 f, p = p2 h, ε = ε2 h/g; at |r| = R exactly the
    ///   Rankine-Hugoniot state [`SedovSolution::post_shock`];
    /// * standard family at r = 0: ρ = 0, u = 0, p = p2 h(0) > 0 and ε = +∞ (the exact limit;
    ///   ε is finite for r > 0 until it overflows, like λ^(−j/(γ−1)));
    /// * vacuum family for |r| < λv R: ρ = p = ε = 0 and u = Vv r/t = 2r/((j+2)t), the speed
    ///   of the similarity point, continuous with the gas at the vacuum edge (as the
    ///   Riemann reference reports u in a vacuum).
    ///
    /// r < 0 gives the mirror image (the point on the other side of the centre on a line
    /// through it): ρ, p, ε of |r| and u of opposite sign. NaN input gives NaN values.
    pub fn sample(&self, r: f64, t: f64) -> Primitive {
        if r.is_nan() || t.is_nan() {
            return Primitive { rho: f64::NAN, u: f64::NAN, p: f64::NAN, eps: f64::NAN };
        }
        let big_r = self.shock_radius(t);
        let x = r.abs();
        if t <= 0.0 || x > big_r {
            return self.ambient();
        }
        let lambda = x / big_r;
        let ln_lambda = if lambda > 0.5 { ((x - big_r) / big_r).ln_1p() } else { lambda.ln() };
        let pt = self.sim.point(lambda, ln_lambda);
        let s2 = self.post_shock(t);
        let eps = if pt.g > 0.0 {
            s2.eps * (pt.h / pt.g)
        } else if pt.h > 0.0 {
            f64::INFINITY
        } else {
            0.0
        };
        let u = s2.u * pt.f;
        Primitive { rho: s2.rho * pt.g, u: if r < 0.0 { -u } else { u }, p: s2.p * pt.h, eps }
    }

    /// [`SedovSolution::sample`] at every r of `r` at time t.
    pub fn profile(&self, r: &[f64], t: f64) -> Vec<Primitive> {
        r.iter().map(|&x| self.sample(x, t)).collect()
    }
}

/// ln(1 + e^x) without overflow.
fn softplus(x: f64) -> f64 {
    if x > 0.0 { x + (-x).exp().ln_1p() } else { x.exp().ln_1p() }
}

/// ln(1 + z)/ε with z = ε y, continuous at ε = 0 (= y).
fn ln1p_over(eps: f64, y: f64) -> f64 {
    let z = eps * y;
    if z.abs() < 1e-8 { y * (1.0 - z * (0.5 - z / 3.0)) } else { z.ln_1p() / eps }
}

/// Everything at one value of the parameter τ.
#[derive(Debug, Clone, Copy)]
struct Eval {
    ln_lambda: f64,
    ln_g: f64,
    ln_h: f64,
    ln_x1: f64,
    v: f64,
    /// d ln λ / dτ (< 0).
    dln_lambda: f64,
}

/// The dimensionless similarity solution for (j, γ), ω = 0.
#[derive(Debug, Clone, PartialEq)]
struct Similarity {
    j: f64,
    gamma: f64,
    family: SedovFamily,
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    /// a4, a5 (vacuum family only; the standard family uses `cs`, `cy`).
    a4: f64,
    a5: f64,
    k1: f64,
    k2: f64,
    k3: f64,
    k4: f64,
    /// (j−2) D/(P Q).
    cs: f64,
    /// w0 j (j+2)(γ+1)²/(2(γ−1) D).
    cy: f64,
    b: f64,
    a: f64,
    v2: f64,
    w0: f64,
    /// ln λ at the inner end s = 1 (−∞ standard, ln λv vacuum).
    ln_lambda_inner: f64,
}

impl Similarity {
    fn new(j: u32, gamma: f64) -> Self {
        let g = gamma;
        let j = j as f64;
        let d_big = 3.0 * j - 2.0 - (j - 2.0) * g;
        let p_big = 2.0 + j * (g - 1.0);
        let q_big = 2.0 * (g - 1.0) + j;
        let family = if d_big > 0.0 {
            SedovFamily::Standard
        } else if d_big < 0.0 {
            SedovFamily::Vacuum
        } else {
            SedovFamily::Singular
        };
        let a0 = 2.0 / (j + 2.0);
        let a2 = -(g - 1.0) / q_big;
        let a1 = (j + 2.0) * g / p_big * (2.0 * j * (2.0 - g) / (g * (j + 2.0) * (j + 2.0)) - a2);
        let a3 = j / q_big;
        let a4 = (j + 2.0) * a1 / (2.0 - g);
        let a5 = -2.0 / (2.0 - g);
        let a = 0.25 * (j + 2.0) * (g + 1.0);
        let b = (g + 1.0) / (g - 1.0);
        let v2 = 4.0 / ((j + 2.0) * (g + 1.0));
        let (w0, k1, k2, k3, k4, cs, cy);
        match family {
            SedovFamily::Standard => {
                // V_end = V0 = 2/((j+2)γ): w0 = 2(γ−1)/((j+2)γ(γ+1)); the k simplify exactly
                // to k1 = −(γ−1)/(2γ), k2 = −1, k3 = (γ−1) P/(γ D), k4 = 1/γ.
                w0 = 2.0 * (g - 1.0) / ((j + 2.0) * g * (g + 1.0));
                k1 = -(g - 1.0) / (2.0 * g);
                k2 = -1.0;
                k3 = (g - 1.0) * p_big / (g * d_big);
                k4 = 1.0 / g;
                cs = (j - 2.0) * d_big / (p_big * q_big);
                cy = w0 * j * (j + 2.0) * (g + 1.0) * (g + 1.0) / (2.0 * (g - 1.0) * d_big);
            }
            SedovFamily::Vacuum => {
                // V_end = Vv = 2/(j+2): w0 = −2(γ−1)/((j+2)(γ+1)); k4 = −1, k1 = (γ−1)/2,
                // k2 = γ, k3 = −(γ−1) P/D (> 0 since D < 0).
                w0 = -2.0 * (g - 1.0) / ((j + 2.0) * (g + 1.0));
                k1 = 0.5 * (g - 1.0);
                k2 = g;
                k3 = -(g - 1.0) * p_big / d_big;
                k4 = -1.0;
                cs = 0.0;
                cy = 0.0;
            }
            SedovFamily::Singular => {
                w0 = 0.0;
                k1 = 0.0;
                k2 = 0.0;
                k3 = 0.0;
                k4 = 0.0;
                cs = 0.0;
                cy = 0.0;
            }
        }
        let mut sim = Similarity {
            j,
            gamma,
            family,
            a0,
            a1,
            a2,
            a3,
            a4,
            a5,
            k1,
            k2,
            k3,
            k4,
            cs,
            cy,
            b,
            a,
            v2,
            w0,
            ln_lambda_inner: f64::NEG_INFINITY,
        };
        sim.ln_lambda_inner = match family {
            SedovFamily::Standard | SedovFamily::Singular => f64::NEG_INFINITY,
            SedovFamily::Vacuum => -a0 * k1.ln_1p() - a2 * k2.ln_1p() - a1 * k3.ln_1p(),
        };
        sim
    }

    /// The solution at parameter τ (standard and vacuum families).
    fn eval(&self, tau: f64) -> Eval {
        let ln_s = -softplus(-tau);
        let ln_sig = -softplus(tau);
        let s = ln_s.exp();
        let sig = ln_sig.exp();
        let ln_x1 = (self.k1 * s).ln_1p();
        let ln_x3 = (self.k3 * s).ln_1p();
        let standard = self.family == SedovFamily::Standard;
        let (ln_x2, ln_x4) = if standard { (ln_sig, (self.k4 * s).ln_1p()) } else { ((self.k2 * s).ln_1p(), ln_sig) };
        let ln_lambda = -self.a0 * ln_x1 - self.a2 * ln_x2 - self.a1 * ln_x3;
        let sing = if standard {
            let y = s * self.cy / ln_x4.exp();
            self.cs * ln_x3 - 2.0 * ln1p_over(self.gamma - 2.0, y)
        } else {
            self.a4 * ln_x3 + self.a5 * ln_x4
        };
        let ln_g = self.a3 * ln_x2 + sing;
        let ln_h = self.a0 * self.j * ln_x1 - 2.0 * self.a1 * ln_x3 + ln_x4 + sing;
        let v = self.v2 - self.w0 * s;
        // d/dτ of ln x_i = k_i s(1−s)/x_i; of ln(1−s) = −s.
        let ss = s * sig;
        let t1 = -self.a0 * self.k1 / ln_x1.exp() - self.a1 * self.k3 / ln_x3.exp();
        let dln_lambda = if standard { ss * t1 + self.a2 * s } else { ss * (t1 - self.a2 * self.k2 / ln_x2.exp()) };
        Eval { ln_lambda, ln_g, ln_h, ln_x1, v, dln_lambda }
    }

    /// τ with ln λ(τ) = `ln_lambda` (standard and vacuum families; ln λ in (ln λ_inner, 0)).
    fn solve(&self, ln_lambda: f64) -> f64 {
        let f = |tau: f64| self.eval(tau).ln_lambda - ln_lambda;
        // Bracket: F(lo) > 0 > F(hi) (ln λ falls with τ). At τ = −745, s = 0 and F = −ln λ*.
        let mut lo = -1.0;
        while f(lo) <= 0.0 && lo > -1e3 {
            lo *= 2.0;
        }
        let mut hi = 1.0;
        while f(hi) >= 0.0 && hi < 1e16 {
            hi *= 2.0;
        }
        if f(hi) >= 0.0 {
            return hi;
        }
        let mut tau = 0.5 * (lo + hi);
        for _ in 0..300 {
            let e = self.eval(tau);
            let fv = e.ln_lambda - ln_lambda;
            if fv == 0.0 {
                return tau;
            }
            if fv > 0.0 {
                lo = tau;
            } else {
                hi = tau;
            }
            let newton = tau - fv / e.dln_lambda;
            let next = if e.dln_lambda < 0.0 && newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
            if (next - tau).abs() <= 1e-15 * tau.abs().max(1.0) || next <= lo || next >= hi {
                return next.clamp(lo, hi);
            }
            tau = next;
        }
        tau
    }

    /// The similarity functions at λ (λ = e^ln_lambda given both ways for precision).
    fn point(&self, lambda: f64, ln_lambda: f64) -> SimilarityPoint {
        let j = self.j;
        match self.family {
            SedovFamily::Singular => SimilarityPoint { lambda, v: self.v2, f: lambda, g: lambda.powf(j - 2.0), h: lambda.powf(j) },
            _ if lambda >= 1.0 => SimilarityPoint { lambda, v: self.v2, f: 1.0, g: 1.0, h: 1.0 },
            SedovFamily::Vacuum if ln_lambda <= self.ln_lambda_inner => {
                let vv = self.v2 - self.w0;
                SimilarityPoint { lambda, v: vv, f: self.a * vv * lambda, g: 0.0, h: 0.0 }
            }
            SedovFamily::Standard if lambda == 0.0 => {
                // s = 1, 1 − s = 0: x2 = 0, the other factors finite.
                let (ln_x1, ln_x3, ln_x4) = (self.k1.ln_1p(), self.k3.ln_1p(), self.k4.ln_1p());
                let y = self.cy / ln_x4.exp();
                let sing = self.cs * ln_x3 - 2.0 * ln1p_over(self.gamma - 2.0, y);
                let h = (self.a0 * j * ln_x1 - 2.0 * self.a1 * ln_x3 + ln_x4 + sing).exp();
                SimilarityPoint { lambda, v: self.v2 - self.w0, f: 0.0, g: 0.0, h }
            }
            _ => {
                let e = self.eval(self.solve(ln_lambda));
                SimilarityPoint { lambda, v: e.v, f: e.ln_x1.exp() * lambda, g: e.ln_g.exp(), h: e.ln_h.exp() }
            }
        }
    }

    /// The energy integrals (J1, J2) (module docs).
    fn integrals(&self) -> Result<(f64, f64)> {
        let j = self.j;
        let g = self.gamma;
        let c2 = 8.0 / ((j + 2.0) * (j + 2.0) * (g + 1.0));
        if self.family == SedovFamily::Singular {
            // f = λ, g = λ^(j−2), h = λ^j, V = V2: ∫ λ^(2j−1) dλ = 1/(2j).
            return Ok((self.b * self.v2 * self.v2 / (2.0 * j), c2 / (2.0 * j)));
        }
        // Centre of the map: λ = ½. The integrands decay like s ∝ e^τ towards the shock
        // (beyond the scale τ ≈ −ln(1 + k3) of the steepest factor x3) and like e^(−κτ) inwards
        // (κ = |a2| j for the standard family, ≥ 1 for the vacuum family): cover e^(−60)
        // on both sides. (For γ → 1 the gas sits in a thin shell at τ < 0 while λ = ½ lies at
        // τ ≈ j ln 2/(γ−1), hence the min/max.)
        let tc = self.solve(-std::f64::consts::LN_2);
        let kappa = if self.family == SedovFamily::Standard { -self.a2 * j } else { 1.0 };
        let tau_lo = tc.min(-self.k3.abs().ln_1p()) - 60.0;
        let tau_hi = tc.max(0.0) + 60.0 / kappa + 60.0;
        let z_lo = (tau_lo - tc).asinh();
        let z_hi = (tau_hi - tc).asinh();
        let integrand = |z: f64| -> (f64, f64) {
            let tau = tc + z.sinh();
            let e = self.eval(tau);
            let lam = e.ln_lambda.exp();
            let dl = -lam * e.dln_lambda * z.cosh();
            let i1 = self.b * e.ln_g.exp() * e.v * e.v * lam.powf(j + 1.0) * dl;
            let i2 = c2 * e.ln_h.exp() * lam.powf(j - 1.0) * dl;
            (i1, i2)
        };
        let mut n: usize = 64;
        let mut h = (z_hi - z_lo) / n as f64;
        let (mut s1, mut s2) = (0.0, 0.0);
        for k in 0..=n {
            let (a, b) = integrand(z_lo + k as f64 * h);
            let w = if k == 0 || k == n { 0.5 } else { 1.0 };
            s1 += w * a;
            s2 += w * b;
        }
        let (mut i1, mut i2) = (s1 * h, s2 * h);
        for level in 0..16 {
            // Halve the step: add the midpoints.
            for k in 0..n {
                let (a, b) = integrand(z_lo + (k as f64 + 0.5) * h);
                s1 += a;
                s2 += b;
            }
            n *= 2;
            h *= 0.5;
            let (n1, n2) = (s1 * h, s2 * h);
            let converged = (n1 - i1).abs() <= QUAD_TOLERANCE * n1.abs() && (n2 - i2).abs() <= QUAD_TOLERANCE * n2.abs();
            i1 = n1;
            i2 = n2;
            if converged && level >= 1 {
                return Ok((i1, i2));
            }
        }
        Err(SolverError::Reference(format!(
            "Sedov energy integrals did not converge for j = {j}, gamma = {g} (J1 = {i1}, J2 = {i2} with {n} intervals)"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometry_names_round_trip() {
        for g in Geometry::ALL {
            assert_eq!(Geometry::from_name(g.name()), Some(g));
            assert_eq!(g.to_string(), g.name());
        }
        assert_eq!(Geometry::from_name("conical"), None);
        assert_eq!([1, 2, 3], Geometry::ALL.map(|g| g.dimension()));
        assert_eq!(serde_json::to_string(&Geometry::Cylindrical).unwrap(), "\"cylindrical\"");
    }

    #[test]
    fn bad_parameters_are_errors_with_context() {
        let cases: [(f64, f64, f64, &str); 8] = [
            (1.0, 1.0, 1.0, "gamma"),
            (0.5, 1.0, 1.0, "gamma"),
            (10.5, 1.0, 1.0, "gamma"),
            (f64::NAN, 1.0, 1.0, "gamma"),
            (1.4, 0.0, 1.0, "rho0"),
            (1.4, f64::INFINITY, 1.0, "rho0"),
            (1.4, 1.0, -1.0, "energy"),
            (1.4, 1.0, f64::NAN, "energy"),
        ];
        for (g, rho, e, field) in cases {
            let err = SedovSolution::new(Geometry::Spherical, g, rho, e).unwrap_err();
            let msg = err.to_string();
            assert!(matches!(err, SolverError::InvalidConfig { .. }) && msg.contains(field), "{msg}");
        }
        let s = SedovSolution::new(Geometry::Planar, 1.4, 1.0, 1.0).unwrap();
        assert!(s.clone().with_ambient_pressure(-1.0).unwrap_err().to_string().contains("ambient_pressure"));
        assert!(s.similarity(1.5).is_err() && s.similarity(-0.1).is_err() && s.similarity(f64::NAN).is_err());
        assert!(SedovSolution::planar_full_line(1.4, 1.0, 0.0).is_err());
    }

    #[test]
    fn families_follow_kamm_timmes() {
        let fam = |geo, g| SedovSolution::new(geo, g, 1.0, 1.0).unwrap().family();
        for geo in [Geometry::Planar, Geometry::Cylindrical] {
            for g in [1.01, 2.0, 7.0, 10.0] {
                assert_eq!(fam(geo, g), SedovFamily::Standard);
            }
        }
        assert_eq!(fam(Geometry::Spherical, 6.99), SedovFamily::Standard);
        assert_eq!(fam(Geometry::Spherical, 7.0), SedovFamily::Singular);
        assert_eq!(fam(Geometry::Spherical, 7.01), SedovFamily::Vacuum);
        assert_eq!(fam(Geometry::Spherical, 10.0), SedovFamily::Vacuum);
    }

    #[test]
    fn root_finder_inverts_lambda() {
        // λ(τ(λ*)) = λ* to round-off across the whole range, every family with a root.
        let mut worst: f64 = 0.0;
        for (j, g) in [(1, 1.4), (2, 1.4), (3, 1.4), (1, 1.01), (3, 2.0), (3, 6.999), (3, 8.0), (2, 10.0)] {
            let sim = Similarity::new(j, g);
            for k in 1..200 {
                let lam = (k as f64 / 200.0).powi(3);
                let ll = lam.ln();
                if ll <= sim.ln_lambda_inner {
                    continue;
                }
                let got = sim.eval(sim.solve(ll)).ln_lambda;
                worst = worst.max((got - ll).abs() / ll.abs().max(1e-300));
            }
        }
        // measured 2.4e-16
        assert!(worst < 1e-14, "worst relative error in ln lambda {worst:e}");
    }

    #[test]
    fn lambda_is_monotonic_in_tau() {
        for (j, g) in [(1, 1.4), (3, 1.4), (3, 2.0), (2, 5.0), (3, 9.0)] {
            let sim = Similarity::new(j, g);
            let mut prev = f64::INFINITY;
            for k in -400..=400 {
                let tau = k as f64 * 0.1;
                let e = sim.eval(tau);
                // (up to the round-off of ln λ, where it changes by less than that)
                assert!(e.ln_lambda <= prev + 4e-16 * prev.abs() && e.dln_lambda < 0.0, "j = {j}, gamma = {g}, tau = {tau}: {e:?}, {prev}");
                prev = e.ln_lambda;
            }
        }
    }

    #[test]
    fn gamma_two_is_continuous() {
        // γ = 2 is the removable singularity of a4, a5: the profile at fixed λ and α are
        // continuous through it.
        for geo in Geometry::ALL {
            let at = |g: f64| SedovSolution::new(geo, g, 1.0, 1.0).unwrap();
            let (lo, mid, hi) = (at(2.0 - 1e-7), at(2.0), at(2.0 + 1e-7));
            for lam in [0.05, 0.3, 0.7, 0.95] {
                let (a, b, c) = (lo.similarity(lam).unwrap(), mid.similarity(lam).unwrap(), hi.similarity(lam).unwrap());
                for (x, y, z) in [(a.g, b.g, c.g), (a.h, b.h, c.h), (a.f, b.f, c.f)] {
                    // central value within 1e-9 of the mean of the neighbours (linear in γ)
                    assert!((y - 0.5 * (x + z)).abs() < 1e-9 * y.abs().max(1e-300), "{geo} lambda {lam}: {x} {y} {z}");
                }
            }
            assert!((mid.alpha() - 0.5 * (lo.alpha() + hi.alpha())).abs() < 1e-12, "{geo}");
        }
    }
}
