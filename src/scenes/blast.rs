//! The radial blast scenes `sedov` and `free_air`: a charge at the centre r = 0
//! (a wall at rest, the centre plane, axis or point) of a planar, cylindrical or spherical
//! problem, and an outer wall that no wave reaches before the end time.
//!
//! # `sedov`
//!
//! A point-like release of E = `charge_energy` (default 1; J/m² planar, i.e. the energy in the
//! half space x ≥ 0 as in [`SedovSolution`], J/m cylindrical, J spherical) in a cold uniform gas
//! at rest, ρ0 = `ambient_density` (default 1), γ = `gamma`. The gas is not quite cold: p0 =
//! [`SEDOV_P0_FRACTION`] · E/R^j with R the exact shock radius at t_end (1e-6 of the blast's
//! energy density scale; at t_end the shock pressure is ~1e5 p0, so the counter-pressure
//! changes R by less than 1e-5 relative). The default t_end = 1 puts the shock at
//! R = ξ0 (E/ρ0)^(1/(j+2)) ≈ 1 (ξ0 = 1.033 spherical, 1.004 cylindrical, 1.229 planar at
//! γ = 1.4). Resolution: `particles` = N equal-width shells across R, Δr = R/N; the outer wall
//! is at R_out = [`SEDOV_OUTER`] · R = 1.25 R (the shock never reaches it). The energy goes
//! into the [`SEDOV_CORE_SHELLS`] = 4 innermost shells (material 0, "core"; the rest is
//! material 1, "gas") as internal energy with a uniform specific energy (the caller deposits
//! [`Scene::charge_energy`] with `Simulation::deposit_energy`). Reference: the exact Sedov
//! solution ([`Reference::Sedov`]), L1 window [0, R_out].
//!
//! # `free_air`
//!
//! A charge of radius r_c at the centre in air (ideal gas γ, default ρ_a = 1.225 kg/m³,
//! p_a = 101325 Pa), two materials (0 = products or balloon gas, 1 = air) so the interface is
//! tracked.
//!
//! * `tnt`: TNT with the JWL EOS of the LLNL handbook (`Jwl::tnt`) at ρ0 = 1630 kg/m³ and
//!   ε0 = E0/ρ0, radius from the mass: m = 4/3 π r_c³ ρ0 (kg), m' = π r_c² ρ0 (kg/m),
//!   m'' = r_c ρ0 (kg/m²). By default the charge is detonated from its centre (the centre
//!   plane or axis) by a programmed burn at TNT's D = 6930 m/s and p_CJ = 21 GPa
//!   ([`crate::simulation::ProgrammedBurn`]): each shell is lit at r/D and its pressure rises
//!   over 1.5 shells, or earlier by its compression. `programmed_burn = Some(false)` releases
//!   the products at rest at once instead (a constant-volume detonation: the same energy, a
//!   weaker first shock near the charge; 1 kg at Z = 0.2: peak 0.69 of KB at rest against
//!   1.00 detonated, converged in docs/benchmarks/blast_reference/). The exact Riemann solver
//!   refuses the JWL material (use llf, hll or hllc).
//! * `balloon`: an ideal gas (γ) sphere, cylinder or slab of radius r_c at the ambient state,
//!   plus E = `charge_energy` deposited as internal energy (by the caller, like `charge`).
//!   Defaults: r_c = the radius of a TNT charge of `charge_mass` (0.0527 m for 1 kg), E =
//!   `charge_mass` × 4.184 MJ/kg (the TNT equivalence).
//!
//! **Resolution**: N = `particles` equal shells across r_c (Δ0 = r_c/N), equal width up to
//! [`UNIFORM_RADII`] r_c = 2 r_c, then every shell is [`GROWTH`] = 1.01 times wider than the
//! previous one until its width reaches κ r with κ = min(0.0125/N, 0.02) ([`max_relative_width`]);
//! beyond that Δr/r = κ is kept (ratio from one shell to the next 1 + κ ≤ 1.02).
//!
//! **Merging** ([`MergeRule`]): shells swept thin at the charge surface merge below a
//! quarter of the target spacing max(Δ0, κ r) ([`MERGE_FRACTION`]), the expanded fireball's
//! below twice it ([`HOT_MERGE_FRACTION`]), and behind the blast, inside [`TRAIL_FRACTION`]
//! = 3/4 of the radius it has reached, gas at rest merges up to twice the target spacing at
//! that radius, times c/c_a for hot gas ([`TRAIL_MERGE_FRACTION`]): the resolution follows
//! the blast, and the step is set by the shells at the blast front instead of by the
//! near-field shells long after the blast has left them (1 kg TNT to Z = 40 at N = 20: 12 197
//! steps instead of 51 183 at the same κ).
//!
//! **Outer radius.** The shock is bounded by R_b(t) = R_Sedov(E, t) + c0 t, the strong-shock
//! radius of the charge energy (massless charge, no counter-pressure: faster than the real
//! shock early) plus the acoustic distance (the real shock never moves slower than c0). The
//! outer wall is at R_out = [`OUTER_SAFETY`] · max(R_b(t_end), farthest probe) with a safety
//! factor of 1.25: the shock does not reach the outer end by t_end, so no reflection exists.
//! Measured for 1 kg TNT, probe at 2 m, N = 10, t_end = 5.64 ms: numerical shock 3.56 m,
//! R_b 4.57 m, R_out 5.71 m (`tests/scenes_blast.rs`). With the default probes (farthest
//! 10 m) t_end = 31.1 ms and R_out = 19.9 m.
//!
//! **Default t_end**: spherical charges with the farthest probe at Z = r/W^(1/3) in the
//! Kingery-Bulmash range (W = the TNT mass, or E/4.184 MJ for a balloon): KB t_a + 2 t_o at
//! that probe, the whole positive phase plus as much again; beyond Z = 40 that time at
//! Z = 40 plus (r_max − r_40)/c0, the nearly acoustic blast's travel on; otherwise (the
//! other geometries, Z < 0.147) 2 r_max/c0 (the shock arrives before r/c0).
//!
//! **Probes** ([`Scene::probes`]): `probe_radii`, default 1, 2, 5, 10 m × (W/1 kg)^(1/3)
//! (spherical; 1, 2, 5, 10 m in the other geometries); sedov: 0.25, 0.5, 0.75, 0.9 R.
//!
//! Both scenes set `Setup::active_front` with the ambient state: the gas ahead of the blast is
//! not computed until the blast comes near.

use super::{MAX_PARTICLES, Reference, Scene, SceneKind, SceneParams, ambient_density, within};
use crate::boundary::{Boundaries, End};
use crate::eos::{Jwl, Material};
use crate::error::{Result, SolverError, rounded, shown};
use crate::geometry::Geometry;
use crate::particles::{Particles, Role};
use crate::reference::kingery_bulmash::{KingeryBulmash, TNT_SPECIFIC_ENERGY};
use crate::reference::sedov::SedovSolution;
use crate::simulation::{ActiveFront, Afterburn, MergeRule, ProgrammedBurn, Setup, Simulation};
use crate::state::Primitive;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The charge of the `free_air` scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ChargeModel {
    /// An ideal-gas sphere, cylinder or slab holding `charge_energy`.
    Balloon,
    /// TNT (JWL products), detonated from the centre by a programmed burn (or released at
    /// rest, [`BlastSpec::programmed_burn`]).
    #[default]
    Tnt,
}

impl ChargeModel {
    /// All models (the FMU's enumeration follows this order).
    pub const ALL: [ChargeModel; 2] = [ChargeModel::Balloon, ChargeModel::Tnt];

    /// Name: "balloon", "tnt".
    pub fn name(self) -> &'static str {
        match self {
            ChargeModel::Balloon => "balloon",
            ChargeModel::Tnt => "tnt",
        }
    }

    /// Parse a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == s)
    }

    /// One-line description.
    pub fn description(self) -> &'static str {
        match self {
            ChargeModel::Balloon => "ideal-gas sphere/cylinder/slab of radius charge.radius at ambient density holding charge_energy",
            ChargeModel::Tnt => "TNT products (JWL, LLNL set) at 1630 kg/m3 with E0 = 7 GJ/m3, radius from charge.mass",
        }
    }
}

/// Parameters of the `sedov` and `free_air` scenes (SI units; masses and energies per the
/// geometry: kg, kg/m, kg/m² and J, J/m, J/m²).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BlastSpec {
    /// Symmetry (default spherical).
    pub geometry: Geometry,
    /// `free_air`: the charge (default tnt).
    pub charge_model: ChargeModel,
    /// `free_air`: charge mass (tnt), and the default radius and energy of a balloon
    /// (default 1 kg).
    pub charge_mass: f64,
    /// `free_air` balloon: radius; `None` = the radius of a TNT charge of `charge_mass`.
    /// Must be `None` for tnt (the radius follows from the mass).
    pub charge_radius: Option<f64>,
    /// `sedov`: blast energy (default 1); `free_air` balloon: energy (default
    /// `charge_mass` × 4.184 MJ/kg). Must be `None` for tnt (the energy is the JWL E0).
    pub charge_energy: Option<f64>,
    /// Probe radii; `None` = the scene's default.
    pub probe_radii: Option<Vec<f64>>,
    /// Ambient density; `None` = 1 (sedov), 1.225 kg/m³ (free_air).
    pub ambient_density: Option<f64>,
    /// `free_air`: ambient pressure; `None` = 101325 Pa. Must be `None` for sedov (p0 is set
    /// from E, see the module docs).
    pub ambient_pressure: Option<f64>,
    /// `free_air`: largest relative shell width Δr/r far from the charge (0 < κ ≤ 0.05);
    /// `None` = [`max_relative_width`] of N. The far-field peak overpressure converges with it.
    #[serde(default)]
    pub far_spacing: Option<f64>,
    /// `free_air`: a rigid wall at this distance R from the charge centre (m; the plane
    /// x = R, the cylinder or the sphere of radius R, concentric with the charge), in place of
    /// the far outer wall; `None` = no wall. It must lie beyond 2 charge radii and beyond
    /// every probe; without explicit probes they sit at R/4, R/2 and 3R/4.
    #[serde(default)]
    pub wall_standoff: Option<f64>,
    /// `free_air` tnt: energy released into the products after the detonation, a stand-in
    /// for their afterburning in air ([`AfterburnSpec`]); `None` = none.
    #[serde(default)]
    pub afterburn: Option<AfterburnSpec>,
    /// `free_air` tnt: `Some(true)` detonates the charge from its centre (a programmed burn
    /// at TNT's D = 6930 m/s, [`crate::simulation::ProgrammedBurn`]), `Some(false)` releases
    /// the products at rest at once (a constant-volume detonation); `None` = the default, the
    /// programmed burn for tnt (a balloon has none). Must not be `Some(true)` for a balloon or
    /// sedov.
    #[serde(default)]
    pub programmed_burn: Option<bool>,
}

/// The values a radial scene was built with: those given in its [`BlastSpec`] and the
/// defaults that filled in the rest ([`Scene::blast`]; the run summary's `blast` block).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResolvedBlast {
    /// Symmetry.
    pub geometry: Geometry,
    /// `free_air`: the charge; `None` for sedov.
    pub charge_model: Option<ChargeModel>,
    /// `free_air`: charge mass (kg, kg/m or kg/m² by geometry); `None` for sedov. A balloon
    /// uses it only for the default radius and energy.
    pub charge_mass: Option<f64>,
    /// `free_air`: the TNT mass the defaults (probe radii, end time) scale with: the charge
    /// mass (tnt), the energy over 4.184 MJ/kg (balloon, which differs from `charge_mass`
    /// when the energy was given); `None` for sedov.
    #[serde(default)]
    pub tnt_equivalent_mass: Option<f64>,
    /// Radius of the charge (`free_air`; tnt: from its mass at 1630 kg/m³) or of sedov's
    /// energy core (its first shells), m.
    pub charge_radius: f64,
    /// Energy released: the JWL E0 of the charge (tnt), the balloon's or sedov's energy.
    pub charge_energy: f64,
    /// Ambient density.
    pub ambient_density: f64,
    /// Ambient pressure (sedov: 1e-6 E/R^j).
    pub ambient_pressure: f64,
    /// `free_air`: the largest relative shell width Δr/r far from the charge; `None` for
    /// sedov (uniform shells).
    pub far_spacing: Option<f64>,
    /// `free_air`: the wall at standoff, if any.
    pub wall_standoff: Option<f64>,
    /// `free_air` tnt: the afterburn, if any.
    pub afterburn: Option<AfterburnSpec>,
    /// Whether the charge is detonated from its centre (a programmed burn).
    pub programmed_burn: bool,
    /// The probes' radii.
    pub probe_radii: Vec<f64>,
    /// The outer wall (or the wall at standoff), m.
    pub outer_radius: f64,
    /// Shells at the start.
    pub shells: usize,
}

/// `free_air` tnt: `energy_density` (J per m³ of the unreacted charge, the Eadd of the
/// commercial codes' JWL afterburn option) released into the products at a constant rate
/// from `start` to `end` (s). The products of TNT (CO, C, H₂) can release about twice the
/// detonation energy again when they mix and burn with air; how much of it burns within the
/// positive phase the 1D model cannot tell, so the amount and the window are the user's
/// (docs/radial.md, "Afterburning"). Hopkinson-Cranz scaling holds if the window scales with
/// W^(1/3). Off by default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AfterburnSpec {
    /// Energy per unit volume of the charge before detonation, J/m³
    /// (0 ≤ Q ≤ [`AFTERBURN_MAX_ENERGY_DENSITY`]).
    pub energy_density: f64,
    /// Start of the release, s (≥ 0).
    pub start: f64,
    /// End of the release, s (> start).
    pub end: f64,
}

/// Largest afterburn energy density, J/m³: 3 E0 of the TNT products (21 GJ/m³), beyond the
/// heat of combustion of what they hold.
pub const AFTERBURN_MAX_ENERGY_DENSITY: f64 = 3.0 * 7.0e9;

impl AfterburnSpec {
    /// Check the ranges; the error names the field and its allowed range.
    pub fn validate(&self) -> Result<()> {
        let q = self.energy_density;
        if !(q.is_finite() && (0.0..=AFTERBURN_MAX_ENERGY_DENSITY).contains(&q)) {
            return Err(SolverError::invalid("charge.afterburn_energy", q, format!("0 <= Q <= {AFTERBURN_MAX_ENERGY_DENSITY:e} J/m3")));
        }
        if !(self.start.is_finite() && self.start >= 0.0) {
            return Err(SolverError::invalid("charge.afterburn_start", self.start, ">= 0 s and finite"));
        }
        if !(self.end.is_finite() && self.end > self.start) {
            return Err(SolverError::invalid(
                "charge.afterburn_end",
                self.end,
                format!("> the start of the release ({} s) and finite", self.start),
            ));
        }
        Ok(())
    }
}

impl Default for BlastSpec {
    fn default() -> Self {
        BlastSpec {
            geometry: Geometry::Spherical,
            charge_model: ChargeModel::Tnt,
            charge_mass: 1.0,
            charge_radius: None,
            charge_energy: None,
            probe_radii: None,
            ambient_density: None,
            ambient_pressure: None,
            far_spacing: None,
            wall_standoff: None,
            afterburn: None,
            programmed_burn: None,
        }
    }
}

/// Default blast energy of `sedov`.
pub const SEDOV_ENERGY: f64 = 1.0;
/// Default end time of `sedov`.
pub const SEDOV_T_END: f64 = 1.0;
/// Ambient pressure of `sedov` as a fraction of E/R^j (R: exact shock radius at t_end).
pub const SEDOV_P0_FRACTION: f64 = 1e-6;
/// Innermost shells of `sedov` that receive the energy.
pub const SEDOV_CORE_SHELLS: usize = 4;
/// Outer wall of `sedov` in units of the exact shock radius at t_end.
pub const SEDOV_OUTER: f64 = 1.25;
/// Default ambient density of `free_air` (kg/m³).
pub const AIR_DENSITY: f64 = 1.225;
/// Default ambient pressure of `free_air` (Pa).
pub const AIR_PRESSURE: f64 = 101_325.0;
/// `free_air`: equal-width shells up to this multiple of the charge radius.
pub const UNIFORM_RADII: f64 = 2.0;
/// `free_air`: width ratio of neighbouring shells in the transition zone.
pub const GROWTH: f64 = 1.01;
/// `free_air` with a wall at standoff: how many of the last shells are widened so that the
/// last one ends on the wall (each by at most 1/WALL_STRETCH, see `free_air`).
pub const WALL_STRETCH: usize = 10;
/// `free_air`: two neighbouring shells are merged when together thinner than this fraction
/// of the target spacing max(Δ0, κ r) ([`MergeRule`]): shock-compressed air (1/6 of its
/// width at γ = 1.4, two shells 1/3) is left alone.
pub const MERGE_FRACTION: f64 = 0.25;
/// `free_air`: shells below this fraction of the ambient density count as the expanded
/// fireball ([`MergeRule::hot_density`]); the blast wave's own gas stays above ~0.7 ρ_a
/// from Z = 1 on (its deepest underpressure, 0.34 p_a at Z = 1, expands air to 0.74 ρ_a).
pub const HOT_DENSITY_FRACTION: f64 = 0.5;
/// `free_air`: expanded neighbours merge while together thinner than this multiple of the
/// target spacing ([`MergeRule::hot_fraction`]).
pub const HOT_MERGE_FRACTION: f64 = 2.0;
/// `free_air`: shells inside this fraction of the live end's radius count as left by the
/// blast ([`MergeRule::trail`]).
pub const TRAIL_FRACTION: f64 = 0.75;
/// `free_air`: shells left by the blast merge while together thinner than this multiple of
/// the target spacing at the trail radius ([`MergeRule::trail_fraction`]).
pub const TRAIL_MERGE_FRACTION: f64 = 2.0;
/// `free_air`: default resolution ([`super::SceneKind::defaults`]), shells across the charge radius (its
/// accuracy and cost against Kingery-Bulmash: docs/blast_validation.md).
pub const FREE_AIR_PARTICLES: usize = 20;
/// `free_air`: safety factor of the outer radius over the shock bound.
pub const OUTER_SAFETY: f64 = 1.25;
/// Largest number of probe radii.
pub const MAX_PROBE_RADII: usize = 64;
/// `free_air` with a wall at standoff R and no explicit probes: probes at these fractions of R.
pub const WALL_PROBES: [f64; 3] = [0.25, 0.5, 0.75];
/// `free_air`: default probe radii for 1 kg (m), scaled by (W/1 kg)^(1/3) in spherical geometry.
pub const FREE_AIR_PROBES: [f64; 4] = [1.0, 2.0, 5.0, 10.0];

/// Largest relative shell width Δr/r of `free_air` at resolution N: min(0.0125/N, 0.02).
/// The captured shock spreads over a few shells, so the far-field peak overpressure falls
/// short of the converged one by about the shell width over the positive phase's length:
/// the error halves with κ (docs/blast_validation.md), and the default (κ = 6.25e-4 at
/// N = 20) keeps the peak within 10 % of the converged value out to Z = 40.
pub fn max_relative_width(n: usize) -> f64 {
    (0.0125 / n as f64).min(0.02)
}

/// Radius of a TNT charge (ρ0 = 1630 kg/m³) of mass `m` (kg, kg/m or kg/m²).
pub fn tnt_radius(geometry: Geometry, m: f64) -> f64 {
    let rho0 = Jwl::tnt().rho0;
    match geometry {
        Geometry::Planar => m / rho0,
        Geometry::Cylindrical => (m / (PI * rho0)).sqrt(),
        Geometry::Spherical => (3.0 * m / (4.0 * PI * rho0)).cbrt(),
    }
}

/// Largest radius (m) of a probe, a wall at standoff or a balloon charge: beyond it a
/// layout's shell volumes and masses overflow (a wall at 1e308 m gave shells of infinite
/// mass).
pub const RADIUS_LIMIT: f64 = 1e7;
/// Largest charge mass (kg, kg/m or kg/m² by geometry; 1e12 kg of TNT is a sphere of 527 m)
/// and largest charge energy (J, J/m or J/m²).
pub const CHARGE_LIMITS: (f64, f64) = (1e12, 1e20);

fn check_probes(probes: &Option<Vec<f64>>) -> Result<()> {
    if let Some(p) = probes {
        if p.is_empty() || p.len() > MAX_PROBE_RADII {
            return Err(SolverError::invalid("probe_radii", format!("{} values", p.len()), format!("1 to {MAX_PROBE_RADII} radii")));
        }
        for &r in p {
            within("probe_radii", r, RADIUS_LIMIT, "m")?;
        }
    }
    Ok(())
}

/// Edges 0 = e_0 < e_1 < … of equal shells of width `dr` up to `r_end` (rounded up to a whole
/// number of shells).
fn uniform_edges(dr: f64, r_end: f64) -> Vec<f64> {
    let n = (r_end / dr).round().max(1.0) as usize;
    (0..=n).map(|k| k as f64 * dr).collect()
}

/// Fill shells between consecutive edges with the given state; `material_of(k)` for shell k.
#[allow(clippy::too_many_arguments)]
fn fill(
    p: &mut Particles<1>,
    geometry: Geometry,
    edges: &[f64],
    rho: impl Fn(usize) -> f64,
    eps: impl Fn(usize) -> f64,
    material: impl Fn(usize) -> u16,
) {
    for k in 0..edges.len() - 1 {
        let (a, b) = (edges[k], edges[k + 1]);
        let v = geometry.shell_volume(a, b);
        let r = rho(k);
        p.push(SVector::from([0.5 * (a + b)]), SVector::from([0.0]), r * v, r, eps(k), material(k), Role::Active);
    }
}

fn too_many(n: usize, count: usize) -> SolverError {
    SolverError::invalid("particles", n, format!("a value giving at most {MAX_PARTICLES} particles (this scene would need {count})"))
}

/// Build `sedov`.
pub(super) fn sedov(params: &SceneParams) -> Result<Scene> {
    let b = &params.blast;
    let n = params.particles;
    let g = params.gamma;
    let geometry = b.geometry;
    if b.ambient_pressure.is_some() {
        return Err(SolverError::invalid(
            "ambient.pressure",
            b.ambient_pressure.unwrap_or_default(),
            "unset for sedov (p0 = 1e-6 E/R^j, R the exact shock radius at t_end)",
        ));
    }
    if b.programmed_burn == Some(true) {
        return Err(SolverError::invalid("charge.programmed_burn", true, "unset or false for sedov (free_air tnt only)"));
    }
    if let Some(a) = b.afterburn {
        return Err(SolverError::invalid("charge.afterburn_energy", a.energy_density, "unset for sedov (free_air tnt only)"));
    }
    let rho0 = ambient_density(b.ambient_density.unwrap_or(1.0))?;
    let energy = within("charge_energy", b.charge_energy.unwrap_or(SEDOV_ENERGY), CHARGE_LIMITS.1, geometry.energy_unit())?;
    check_probes(&b.probe_radii)?;
    let t_end = params.t_end.unwrap_or(SEDOV_T_END);
    let exact = SedovSolution::new(geometry, g, rho0, energy)?;
    let r_shock = exact.shock_radius(t_end);
    let p0 = SEDOV_P0_FRACTION * energy / r_shock.powi(geometry.dimension() as i32);
    let exact = exact.with_ambient_pressure(p0)?;
    let count = (SEDOV_OUTER * n as f64).ceil();
    if count > MAX_PARTICLES as f64 {
        return Err(too_many(n, count as usize));
    }
    let count = count as usize;
    if count < SEDOV_CORE_SHELLS + 8 {
        // The smallest N whose ceil(SEDOV_OUTER N) shells leave 8 beyond the energy core.
        let n_min = (1..).find(|&k: &usize| (SEDOV_OUTER * k as f64).ceil() as usize >= SEDOV_CORE_SHELLS + 8).unwrap_or(usize::MAX);
        return Err(SolverError::invalid("particles", n, format!("particles >= {n_min} for sedov")));
    }
    let dr = r_shock / n as f64;
    let edges: Vec<f64> = (0..=count).map(|k| k as f64 * dr).collect();
    let r_out = edges[count];
    let eps0 = p0 / ((g - 1.0) * rho0);
    let mut p = Particles::<1>::default();
    fill(&mut p, geometry, &edges, |_| rho0, |_| eps0, |k| if k < SEDOV_CORE_SHELLS { 0 } else { 1 });
    let ambient = exact.ambient();
    if let Some(&r) = b.probe_radii.as_ref().and_then(|v| v.iter().find(|&&r| r >= r_out)) {
        // A probe beyond the outer wall would only ever report "not arrived".
        return Err(SolverError::invalid(
            "probe_radii",
            shown(r),
            format!(
                "radii inside the outer wall at {SEDOV_OUTER} R = {} (R = {} the exact shock radius at t_end)",
                rounded(r_out),
                rounded(r_shock)
            ),
        ));
    }
    let probes = match &b.probe_radii {
        Some(v) => v.clone(),
        None => [0.25, 0.5, 0.75, 0.9].iter().map(|f| f * r_shock).collect(),
    };
    Ok(Scene {
        kind: SceneKind::Sedov,
        setup: Setup {
            particles: p,
            materials: vec![Material::ideal("core", g), Material::ideal("gas", g)],
            boundaries: Boundaries { left: End::wall(0.0), right: End::wall(r_out) },
            time: 0.0,
            geometry,
            active_front: Some(ActiveFront::new(ambient, (g * p0 / rho0).sqrt())),
            merge: None,
            afterburn: None,
            burn: None,
        },
        t_end,
        window: (0.0, r_out),
        reference: Reference::Sedov(exact),
        charge_material: Some(0),
        charge_energy: Some(energy),
        ambient_pressure: p0,
        blast: Some(ResolvedBlast {
            geometry,
            charge_model: None,
            charge_mass: None,
            tnt_equivalent_mass: None,
            charge_radius: edges[SEDOV_CORE_SHELLS],
            charge_energy: energy,
            ambient_density: rho0,
            ambient_pressure: p0,
            far_spacing: None,
            wall_standoff: None,
            afterburn: None,
            programmed_burn: false,
            probe_radii: probes.clone(),
            outer_radius: r_out,
            shells: count,
        }),
        probes,
        layout: None,
    })
}

/// The shock-radius bound of `free_air` at time t: R_Sedov(E, t) + c0 t.
pub fn shock_radius_bound(geometry: Geometry, gamma: f64, rho_a: f64, p_a: f64, energy: f64, t: f64) -> Result<f64> {
    let c0 = (gamma * p_a / rho_a).sqrt();
    Ok(SedovSolution::new(geometry, gamma, rho_a, energy)?.shock_radius(t) + c0 * t)
}

/// Default end time of `free_air` for the farthest probe `r_max` (see the module docs).
pub fn free_air_default_t_end(geometry: Geometry, tnt_mass: f64, r_max: f64, c0: f64) -> f64 {
    if geometry == Geometry::Spherical {
        if let Ok(kb) = KingeryBulmash::free_air(tnt_mass, r_max) {
            return kb.arrival_time + 2.0 * kb.positive_duration;
        }
        // Beyond the curves' far end Z = 40 the blast is nearly acoustic: the end time there
        // plus the sound's travel from it, so the default does not jump at Z = 40.
        // (Just inside Z = 40: r40 / W^(1/3) may round to one ulp above 40 and out of range.)
        let r40 = 40.0 * tnt_mass.cbrt() * (1.0 - 1e-12);
        if r_max > r40
            && let Ok(kb) = KingeryBulmash::free_air(tnt_mass, r40)
        {
            return kb.arrival_time + 2.0 * kb.positive_duration + (r_max - r40) / c0;
        }
    }
    2.0 * r_max / c0
}

/// Build `free_air`.
pub(super) fn free_air(params: &SceneParams) -> Result<Scene> {
    let b = &params.blast;
    let n = params.particles;
    let g = params.gamma;
    let geometry = b.geometry;
    let rho_a = ambient_density(b.ambient_density.unwrap_or(AIR_DENSITY))?;
    let p_a = within("ambient.pressure", b.ambient_pressure.unwrap_or(AIR_PRESSURE), super::STATE_LIMIT, "Pa")?;
    let mass = within("charge.mass", b.charge_mass, CHARGE_LIMITS.0, geometry.mass_unit())?;
    check_probes(&b.probe_radii)?;
    let eps_a = p_a / ((g - 1.0) * rho_a);
    let c0 = (g * p_a / rho_a).sqrt();
    let jwl = Jwl::tnt();
    // Charge radius, energy (for the sizing), TNT-equivalent mass (for the defaults).
    let (r_c, energy, w_tnt) = match b.charge_model {
        ChargeModel::Tnt => {
            if let Some(r) = b.charge_radius {
                return Err(SolverError::invalid("charge.radius", r, "unset for tnt (the radius follows from charge.mass)"));
            }
            if let Some(e) = b.charge_energy {
                return Err(SolverError::invalid("charge_energy", e, "unset for tnt (the energy is the JWL E0 of the products)"));
            }
            (tnt_radius(geometry, mass), mass * jwl.initial_specific_energy(), mass)
        }
        ChargeModel::Balloon => {
            let r = within("charge.radius", b.charge_radius.unwrap_or_else(|| tnt_radius(geometry, mass)), RADIUS_LIMIT, "m")?;
            let e =
                within("charge_energy", b.charge_energy.unwrap_or(mass * TNT_SPECIFIC_ENERGY), CHARGE_LIMITS.1, geometry.energy_unit())?;
            (r, e, e / TNT_SPECIFIC_ENERGY)
        }
    };
    let afterburn = match b.afterburn {
        Some(a) if b.charge_model == ChargeModel::Tnt => {
            a.validate()?;
            // Q per unit volume of the unreacted charge: Q m / ρ0 in the geometry's units.
            (a.energy_density > 0.0).then_some(Afterburn {
                material: 0,
                energy: a.energy_density * mass / jwl.rho0,
                start: a.start,
                end: a.end,
            })
        }
        Some(a) => return Err(SolverError::invalid("charge.afterburn_energy", a.energy_density, "unset for a balloon (tnt only)")),
        None => None,
    };
    let burn = match (b.programmed_burn, b.charge_model) {
        (Some(false), _) | (None, ChargeModel::Balloon) => None,
        (Some(true) | None, ChargeModel::Tnt) => {
            let (d, p_cj) = Jwl::TNT_DETONATION;
            Some(ProgrammedBurn { material: 0, detonation_velocity: d, rho0: jwl.rho0, cj_pressure: p_cj, ignition: 0.0 })
        }
        (Some(true), ChargeModel::Balloon) => {
            return Err(SolverError::invalid("charge.programmed_burn", true, "unset or false for a balloon (tnt only)"));
        }
    };
    let probes = match (&b.probe_radii, b.wall_standoff) {
        (Some(v), _) => v.clone(),
        (None, Some(w)) => WALL_PROBES.iter().map(|f| f * w).collect(),
        (None, None) => {
            let s = if geometry == Geometry::Spherical { w_tnt.cbrt() } else { 1.0 };
            FREE_AIR_PROBES.iter().map(|r| r * s).collect()
        }
    };
    let r_max = probes.iter().copied().fold(0.0, f64::max);
    if let Some(w) = b.wall_standoff
        && !(w.is_finite() && w > UNIFORM_RADII * r_c && w > r_max && w <= RADIUS_LIMIT)
    {
        let probes = match b.probe_radii {
            Some(_) => format!("every probe (farthest at {r_max} m)"),
            None => "every probe (without probe radii they sit at R/4, R/2, 3R/4)".into(),
        };
        return Err(SolverError::invalid(
            "wall_standoff",
            shown(w),
            format!("beyond 2 charge radii ({} m) and beyond {probes}, at most {RADIUS_LIMIT:e} m", rounded(UNIFORM_RADII * r_c)),
        ));
    }
    let r_max = r_max.max(b.wall_standoff.unwrap_or(0.0));
    let t_end = params.t_end.unwrap_or_else(|| free_air_default_t_end(geometry, w_tnt, r_max, c0));
    // The outer end: the wall at standoff, else beyond the shock at t_end.
    let r_out = match b.wall_standoff {
        Some(w) => w,
        None => OUTER_SAFETY * shock_radius_bound(geometry, g, rho_a, p_a, energy, t_end)?.max(r_max).max(UNIFORM_RADII * r_c),
    };
    // Shell edges: uniform to 2 r_c, then growing by GROWTH up to kappa r.
    let dr0 = r_c / n as f64;
    let mut edges = uniform_edges(dr0, UNIFORM_RADII * r_c);
    let kappa = match b.far_spacing {
        Some(k) if k.is_finite() && k > 0.0 && k <= 0.05 => k,
        Some(k) => return Err(SolverError::invalid("far_spacing", k, "0 < far_spacing <= 0.05 (largest shell width / radius)")),
        None => max_relative_width(n),
    };
    let mut dr = dr0;
    while *edges.last().expect("edges") < r_out {
        let r = *edges.last().expect("edges");
        dr = (dr * GROWTH).min(kappa * r).max(dr);
        edges.push(r + dr);
        if edges.len() > MAX_PARTICLES + 1 {
            return Err(too_many(n, edges.len()));
        }
    }
    if b.wall_standoff.is_some() {
        // The last edge on the wall, and no shell thinner than the one before it: the edge
        // that passed the wall goes, and the last WALL_STRETCH air shells are widened by one
        // factor f = (R − r_s)/(r_last − r_s) ≤ 1 + 1/WALL_STRETCH (r_s their inner edge,
        // r_last the last edge short of the wall) so that the last one ends on it. (A thinner
        // last shell let the reconstructed face state of its thicker neighbour pass its own
        // value when the shock reached that neighbour: the wall pressure dipped by up to 3 %
        // of the ambient pressure just before the shock arrived.)
        edges.pop();
        let k = edges.len() - 1;
        if r_out > edges[k] {
            // The air shells start at edge n (the charge's radius).
            let s = k.saturating_sub(WALL_STRETCH).max(n);
            let (r_s, f) = (edges[s], (r_out - edges[s]) / (edges[k] - edges[s]));
            for e in &mut edges[s + 1..k] {
                *e = r_s + (*e - r_s) * f;
            }
        }
        *edges.last_mut().expect("edges") = r_out;
    }
    let r_out = *edges.last().expect("edges");
    let (materials, rho_c, eps_c) = match b.charge_model {
        ChargeModel::Tnt => (vec![Material::jwl("tnt", jwl), Material::ideal("air", g)], jwl.rho0, jwl.initial_specific_energy()),
        ChargeModel::Balloon => (vec![Material::ideal("balloon", g), Material::ideal("air", g)], rho_a, eps_a),
    };
    let mut p = Particles::<1>::default();
    fill(
        &mut p,
        geometry,
        &edges,
        |k| if k < n { rho_c } else { rho_a },
        |k| if k < n { eps_c } else { eps_a },
        |k| if k < n { 0 } else { 1 },
    );
    let ambient = Primitive { rho: rho_a, u: 0.0, p: p_a, eps: eps_a };
    let (has_afterburn, has_burn) = (afterburn.is_some(), burn.is_some());
    Ok(Scene {
        kind: SceneKind::FreeAir,
        setup: Setup {
            particles: p,
            materials,
            boundaries: Boundaries { left: End::wall(0.0), right: End::wall(r_out) },
            time: 0.0,
            geometry,
            active_front: Some(ActiveFront::new(ambient, c0)),
            // The air swept from the charge surface thins like 1/r²: merge shells thinner
            // together than a quarter of the spacing asked for (see `MergeRule`).
            merge: Some(MergeRule {
                dr0,
                growth: kappa,
                fraction: MERGE_FRACTION,
                hot_density: HOT_DENSITY_FRACTION * rho_a,
                hot_fraction: HOT_MERGE_FRACTION,
                trail: TRAIL_FRACTION,
                trail_fraction: TRAIL_MERGE_FRACTION,
            }),
            afterburn,
            burn,
        },
        t_end,
        window: (0.0, r_out),
        reference: Reference::None,
        charge_material: (b.charge_model == ChargeModel::Balloon).then_some(0),
        charge_energy: (b.charge_model == ChargeModel::Balloon).then_some(energy),
        ambient_pressure: p_a,
        blast: Some(ResolvedBlast {
            geometry,
            charge_model: Some(b.charge_model),
            charge_mass: Some(mass),
            tnt_equivalent_mass: Some(w_tnt),
            charge_radius: r_c,
            charge_energy: energy,
            ambient_density: rho_a,
            ambient_pressure: p_a,
            far_spacing: Some(kappa),
            wall_standoff: b.wall_standoff,
            afterburn: b.afterburn.filter(|_| has_afterburn),
            programmed_burn: has_burn,
            probe_radii: probes.clone(),
            outer_radius: r_out,
            shells: edges.len() - 1,
        }),
        probes,
        layout: None,
    })
}

/// The numerical shock radius of a blast: where the pressure falls through
/// p_a + (p_peak − p_a)/2 outside the outermost pressure peak (linear between the two particles
/// that bracket the crossing); `None` if the pressure is nowhere above ambient. The peak is
/// found from the outside in: the outermost particle whose excess over p_a reaches
/// [`SHOCK_PEAK_SHARE`] of the largest excess, then inward while the pressure still rises. So
/// a pressure maximum elsewhere (the centre of a pair-form run, heated by its wall) does not
/// stand in for the shock's; where the shock's peak is the largest pressure (every
/// face-form run) this is the outermost crossing of half the maximum.
pub fn measured_shock_radius(sim: &Simulation, p_ambient: f64) -> Option<f64> {
    let parts = sim.particles();
    let n = parts.len();
    let pmax = (0..n).map(|i| sim.pressure(i)).fold(f64::NEG_INFINITY, f64::max);
    if pmax.partial_cmp(&p_ambient) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let floor = p_ambient + SHOCK_PEAK_SHARE * (pmax - p_ambient);
    let mut k = (0..n).rev().find(|&i| sim.pressure(i) >= floor)?;
    while k > 0 && sim.pressure(k - 1) >= sim.pressure(k) {
        k -= 1;
    }
    let half = p_ambient + 0.5 * (sim.pressure(k) - p_ambient);
    for i in k + 1..n {
        let (p0, p1) = (sim.pressure(i - 1), sim.pressure(i));
        if p1 < half {
            let (x0, x1) = (parts.x[i - 1][0], parts.x[i][0]);
            return Some(x0 + (x1 - x0) * (p0 - half) / (p0 - p1));
        }
    }
    Some(parts.x[n - 1][0])
}

/// [`measured_shock_radius`]: the share of the largest pressure excess above which the
/// outermost particle counts as on the shock.
pub const SHOCK_PEAK_SHARE: f64 = 0.1;
