//! Named scenes: initial data, boundaries, end time, evaluation window and reference solution.
//!
//! Particle masses are equal across the tube: `particles = N` sets m = ρ_L · 1 / N, so that N
//! particles fill unit length at the left-state density (left spacing 1/N, right spacing
//! ρ_L/(N ρ_R)). Shock-tube scenes follow Toro (2009), Table 4.1: domain [0, 1], diaphragm at
//! x0 = 0.5, γ = 1.4; the L1 errors are taken over the evaluation window [0, 1].
//!
//! | scene | left (ρ, u, p) | right (ρ, u, p) | t_end | ends |
//! |---|---|---|---|---|
//! | `sod` (Toro 1) | 1, 0, 1 | 0.125, 0, 0.1 | 0.25 | free |
//! | `sjogreen` (Toro 2, "123") | 1, −2, 0.4 | 1, 2, 0.4 | 0.15 | free |
//! | `blast_left` (Toro 3) | 1, 0, 1000 | 1, 0, 0.01 | 0.012 | free |
//! | `blast_right` (Toro 4) | 1, 0, 0.01 | 1, 0, 100 | 0.035 | free |
//! | `collision` (Toro 5) | 5.99924, 19.5975, 460.894 | 5.99242, −6.19633, 46.0950 | 0.035 | free |
//! | `woodward_colella` | ρ = 1, u = 0; p = 1000 / 0.01 / 100 on [0, 0.1] / [0.1, 0.9] / [0.9, 1] | | 0.038 | walls at 0 and 1 |
//! | `riemann` | given | given | given (0.2) | free |
//! | `charge` | charge [0, w]: ambient gas + deposited energy | ambient | given | walls at 0 and L |
//! | `leblanc` (γ = 5/3) | 1, 0, ε = 0.1 (p = 0.0667) | 0.001, 0, ε = 1e-7 (p = 6.67e-11) | 2/3 (x0 = 1/3) | free |
//! | `vacuum` | 1, −4, 0.4 | 1, 4, 0.4 | 0.1 | free |
//! | `noh` (γ = 5/3) | wall at x = 0 | 1, −1, 1e-6 | 0.6 | wall at 0, free |
//! | `blast_1e10` | 1, 0, 1e4 | 1, 0, 1e-6 | 0.0038 | free |
//! | `mach100` (x0 = 0.2) | Rankine-Hugoniot state behind a Mach-100 shock | 1, 0, 1 | 0.005 | free |
//! | `sedov` (planar, cylindrical, spherical) | E in the 4 innermost shells | ρ0 = 1, u = 0, p0 = 1e-6 E/R^j | 1 (R ≈ 1) | centre, wall at 1.25 R |
//! | `free_air` (planar, cylindrical, spherical) | tnt (JWL) or balloon charge of radius r_c | air 1.225 kg/m3, 101325 Pa | KB t_a + 2 t_o at the farthest probe | centre, wall beyond the shock |
//! | `piston` | piston at x = 0 moving at V | 1, 0, 1 | 0.8 / leading wave speed | piston, wall beyond the waves |
//!
//! The radial scenes `sedov` and `free_air` are described in [`blast`].
//!
//! **The hard cases** ([`HARD_CASES`]) add to Toro 1-5 and Woodward-Colella:
//!
//! * `leblanc`: Leblanc's tube on [0, 9] with x0 = 3 and t = 6, scaled by 1/9 to [0, 1]
//!   (x0 = 1/3, t_end = 2/3; the Euler equations are invariant under x, t → x/9, t/9). With
//!   equal masses the right gas (ρ = 0.001) would get 1000 times the left spacing: at N = 400
//!   the whole shocked region (about 0.005 of mass) would hold two particles. This scene
//!   therefore uses **equal spacing** 1/N on both sides, masses 1/N and 0.001/N, and a
//!   margin of 50 % of the wave travel instead of 10 % ([`LEBLANC_MARGIN`]).
//! * `vacuum`: the 123 states with u = ∓4; a_L + a_R = 7.48 < Δu = 8, so the exact solution
//!   has a vacuum between the fan fronts x0 ∓ 0.2583 t (Toro §4.6).
//! * `noh`: see [`Noh`]; the upstream pressure is [`NOH_P0`] = 1e-6 (the problem is posed cold).
//! * `blast_1e10`: Toro 3 with a pressure ratio 1e10 instead of 1e5; t_end = 0.0038 puts the
//!   shock (speed ≈ 74.4) at x ≈ 0.78 and the fan head (−118.3) at x ≈ 0.05, as in Toro 3.
//! * `mach100`: the left state is computed from the Mach number ([`post_shock_state`]), so the
//!   exact Riemann solution is the single shock (speed M c0 = 118.3) and no reflected wave
//!   (p* = p_L to the solver tolerance); x0 = 0.2 and t_end = 0.005 put it at x ≈ 0.79.
//!
//! Leblanc and Noh are defined with γ = 5/3 ([`SceneKind::own_gamma`]); `gamma` overrides
//! it only when it is changed from the default 1.4 ([`SceneKind::effective_gamma`]).
//!
//! **A scene models only the gas its waves reach.** For free-end scenes the exact solution
//! gives the leftmost and rightmost wave speeds s_min, s_max; a particle starting at X is
//! reached by t_end iff X ≥ x0 + (s_min − u_L) t_end (left) or X ≤ x0 + (s_max − u_R) t_end
//! (right). The active particles span that range plus a margin (10 % of the wave travel and
//! three kernel supports); beyond it lie two kernel supports of frozen buffer particles
//! (undisturbed far field, moving with the gas). Everything outside is undisturbed gas whose
//! error would be exactly zero, so the window's L1 norm (∫|f − f_ref| dx / |window|) is the
//! same as if it were modelled.

use crate::boundary::{Boundaries, End};
use crate::config::SchemeConfig;
use crate::eos::Material;
use crate::error::{Result, SolverError};
use crate::geometry::Geometry;
use crate::kernel::SUPPORT;
use crate::particles::{Particles, Role};
use crate::reference::finite_volume::{
    FvSolution, SHU_OSHER_GAMMA, SHU_OSHER_LEFT, SHU_OSHER_SHOCK, SHU_OSHER_TIME, SHU_OSHER_WAVE, shu_osher_reference,
    woodward_colella_reference,
};
use crate::reference::piston::Piston;
use crate::reference::riemann::ExactRiemann;
use crate::riemann::exact::GasSide;
use crate::simulation::{Setup, Simulation};
use crate::state::Primitive;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

pub mod blast;
use crate::reference::sedov::SedovSolution;
pub use blast::{AfterburnSpec, BlastSpec, ChargeModel, ResolvedBlast, measured_shock_radius};

/// The scenes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SceneKind {
    /// Sod's shock tube (Toro test 1).
    Sod,
    /// Sjögreen's double rarefaction, the "123 problem" (Toro test 2).
    Sjogreen,
    /// Left half of the Woodward-Colella blast (Toro test 3).
    BlastLeft,
    /// Right half of the Woodward-Colella blast (Toro test 4).
    BlastRight,
    /// Collision of two strong shocks (Toro test 5).
    Collision,
    /// Two interacting blast waves between reflecting walls.
    WoodwardColella,
    /// Any Riemann problem.
    Riemann,
    /// A planar charge next to a wall in a closed tube, energy from the `charge_energy` input.
    Charge,
    /// Leblanc's shock tube (γ = 5/3, density ratio 1000, energy ratio 1e6).
    Leblanc,
    /// Double rarefaction that opens a vacuum (the 123 states with u = ∓4).
    Vacuum,
    /// Planar Noh problem: cold gas streaming into a reflecting wall (wall heating).
    Noh,
    /// Planar blast with a pressure ratio of 1e10.
    Blast1e10,
    /// A single Mach-100 shock running into gas at rest.
    Mach100,
    /// Point blast in a cold gas (planar, cylindrical, spherical), exact Sedov reference.
    Sedov,
    /// A TNT or balloon charge in free air (planar, cylindrical, spherical).
    FreeAir,
    /// A piston (the left wall) moving at constant velocity into or out of gas at rest.
    Piston,
    /// The Shu-Osher problem: a Mach-3 shock running into a density wave.
    ShuOsher,
}

impl SceneKind {
    /// The scenes the FMU enumerates, in a fixed order (its enumeration values 1, 2, ...). New
    /// FMU scenes are appended, so that the existing enumeration values keep their numbers.
    /// [`SceneKind::NOT_IN_FMU`] lists the scenes of the library and the command line that the
    /// FMU does not offer, [`SceneKind::EVERY`] all of them.
    pub const ALL: [SceneKind; 15] = [
        SceneKind::Sod,
        SceneKind::Sjogreen,
        SceneKind::BlastLeft,
        SceneKind::BlastRight,
        SceneKind::Collision,
        SceneKind::WoodwardColella,
        SceneKind::Riemann,
        SceneKind::Charge,
        SceneKind::Leblanc,
        SceneKind::Vacuum,
        SceneKind::Noh,
        SceneKind::Blast1e10,
        SceneKind::Mach100,
        SceneKind::Sedov,
        SceneKind::FreeAir,
    ];

    /// Scenes outside the FMU's enumeration ([`SceneKind::ALL`]): `piston` and `shu_osher`
    /// (their moving wall is the left end, the FMU's `wall_velocity` input moves the right
    /// one; neither is a load a co-simulation takes).
    pub const NOT_IN_FMU: [SceneKind; 2] = [SceneKind::Piston, SceneKind::ShuOsher];

    /// Every scene: [`SceneKind::ALL`], then [`SceneKind::NOT_IN_FMU`].
    pub const EVERY: [SceneKind; 17] = [
        SceneKind::Sod,
        SceneKind::Sjogreen,
        SceneKind::BlastLeft,
        SceneKind::BlastRight,
        SceneKind::Collision,
        SceneKind::WoodwardColella,
        SceneKind::Riemann,
        SceneKind::Charge,
        SceneKind::Leblanc,
        SceneKind::Vacuum,
        SceneKind::Noh,
        SceneKind::Blast1e10,
        SceneKind::Mach100,
        SceneKind::Sedov,
        SceneKind::FreeAir,
        SceneKind::Piston,
        SceneKind::ShuOsher,
    ];

    /// Name as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            SceneKind::Sod => "sod",
            SceneKind::Sjogreen => "sjogreen",
            SceneKind::BlastLeft => "blast_left",
            SceneKind::BlastRight => "blast_right",
            SceneKind::Collision => "collision",
            SceneKind::WoodwardColella => "woodward_colella",
            SceneKind::Riemann => "riemann",
            SceneKind::Charge => "charge",
            SceneKind::Leblanc => "leblanc",
            SceneKind::Vacuum => "vacuum",
            SceneKind::Noh => "noh",
            SceneKind::Blast1e10 => "blast_1e10",
            SceneKind::Mach100 => "mach100",
            SceneKind::Sedov => "sedov",
            SceneKind::FreeAir => "free_air",
            SceneKind::Piston => "piston",
            SceneKind::ShuOsher => "shu_osher",
        }
    }

    /// Parse a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::EVERY.into_iter().find(|k| k.name() == s)
    }

    /// One-line description (states, domain, x0, t_end, reference).
    pub fn description(self) -> &'static str {
        match self {
            SceneKind::Sod => "Sod shock tube (Toro test 1): (1, 0, 1) | (0.125, 0, 0.1), x0 = 0.5, t_end = 0.25; exact Riemann reference",
            SceneKind::Sjogreen => {
                "Sjogreen / 123 double rarefaction (Toro test 2): (1, -2, 0.4) | (1, 2, 0.4), x0 = 0.5, t_end = 0.15; exact"
            }
            SceneKind::BlastLeft => {
                "blast, left half of Woodward-Colella (Toro test 3): (1, 0, 1000) | (1, 0, 0.01), x0 = 0.5, t_end = 0.012; exact"
            }
            SceneKind::BlastRight => {
                "blast, right half of Woodward-Colella (Toro test 4): (1, 0, 0.01) | (1, 0, 100), x0 = 0.5, t_end = 0.035; exact"
            }
            SceneKind::Collision => {
                "collision of two strong shocks (Toro test 5): (5.99924, 19.5975, 460.894) | (5.99242, -6.19633, 46.0950), x0 = 0.5, t_end = 0.035; exact"
            }
            SceneKind::WoodwardColella => {
                "Woodward-Colella interacting blasts: rho = 1, p = 1000 | 0.01 | 100 on [0,0.1] [0.1,0.9] [0.9,1], walls at 0 and 1, t_end = 0.038; fine-grid MUSCL-Hancock reference"
            }
            SceneKind::Riemann => {
                "any Riemann problem: left/right (rho, u, p), gamma, x0 (default 0.5), t_end (default 0.2); exact (planar; --geometry cylindrical|spherical: both states at rest, the jump at r = x0, a radial fine-grid reference)"
            }
            SceneKind::Charge => {
                "planar charge: wall at x = 0, charge gas on [0, width] heated by charge_energy, ambient gas to the wall at tube length; planar Sedov law"
            }
            SceneKind::Leblanc => {
                "Leblanc shock tube, gamma = 5/3: (rho, u, eps) = (1, 0, 0.1) | (0.001, 0, 1e-7), i.e. p = 0.0667 | 6.67e-11; [0, 9], x0 = 3, t = 6 scaled to [0, 1], x0 = 1/3, t_end = 2/3; equal particle spacing (masses 1000:1); exact"
            }
            SceneKind::Vacuum => {
                "double rarefaction opening a vacuum: (1, -4, 0.4) | (1, 4, 0.4), x0 = 0.5, t_end = 0.1; exact (vacuum between x0 -/+ 0.26 t)"
            }
            SceneKind::Noh => {
                "Noh, gamma = 5/3: rho = 1, u = -1, p = 1e-6 into a wall at x = 0 (planar; --geometry cylindrical|spherical: into the axis or centre), t_end = 0.6; analytic: shock at x = t/3, behind it rho = 4, 16 or 64, u = 0, p = 4/3, 16/3 or 64/3, eps = 1/2"
            }
            SceneKind::Blast1e10 => "planar blast, pressure ratio 1e10: (1, 0, 1e4) | (1, 0, 1e-6), x0 = 0.5, t_end = 0.0038; exact",
            SceneKind::Mach100 => {
                "single Mach-100 shock into (1, 0, 1): left state from Rankine-Hugoniot (rho 5.9970, u 98.591, p 11666.5 at gamma = 1.4), x0 = 0.2, t_end = 0.005; exact (one shock)"
            }
            SceneKind::Sedov => {
                "Sedov point blast (planar/cylindrical/spherical): charge_energy (default 1) in the 4 innermost shells of a cold gas rho0 = 1, p0 = 1e-6 E/R^j, t_end = 1 (shock at R ~ 1), N shells across R, wall at 1.25 R; exact Sedov reference"
            }
            SceneKind::FreeAir => {
                "charge in free air (planar/cylindrical/spherical): tnt (JWL, 1 kg) or balloon at r = 0 in air (1.225 kg/m3, 101325 Pa), N shells across the charge radius, then growing; probes 1, 2, 5, 10 m; t_end = KB t_a + 2 t_o at the farthest probe"
            }
            SceneKind::ShuOsher => {
                "Shu-Osher shock / entropy-wave interaction: a Mach-3 shock at x = -4, (rho, u, p) = (3.857143, 2.629369, 10.333333) behind it, (1 + 0.2 sin 5x, 0, 1) ahead, on [-5, 5] (the inflow held by a piston moving with it), t_end = 1.8; fine-grid MUSCL-Hancock reference"
            }
            SceneKind::Piston => {
                "planar piston: gas (1, 0, 1) at rest on x > 0, the left wall moves from x = 0 at piston_velocity V (default 1, > 0 into the gas: shock; < 0: fan; <= -2c/(gamma-1): vacuum gap), t_end = 0.8 / leading wave speed, wall at rest beyond the waves; exact piston reference and wall pressure"
            }
        }
    }

    /// Is the scene one of the radial blasts (`sedov`, `free_air`: x is the radius r, any
    /// geometry)?
    pub fn is_radial(self) -> bool {
        matches!(self, SceneKind::Sedov | SceneKind::FreeAir)
    }

    /// Is the scene in SI units with a charge of its own (`charge`, `free_air`)? The others
    /// are dimensionless (docs/cli.md, "Units").
    pub fn is_si(self) -> bool {
        matches!(self, SceneKind::Charge | SceneKind::FreeAir)
    }

    /// Does the scene take a geometry other than planar: the radial blasts, `noh` (the Noh
    /// problem in cylindrical and spherical symmetry) and `riemann` (a radial Riemann problem,
    /// e.g. Toro's explosion test), both planar by default?
    pub fn takes_geometry(self) -> bool {
        self.is_radial() || matches!(self, SceneKind::Noh | SceneKind::Riemann)
    }

    /// The defaults of this scene where scenes differ: the one table that the command line
    /// (for every value not given) and the FMU (its start values are those of
    /// [`DEFAULT_SCENE`]; docs/cli.md lists what a master sees for the other scenes) read.
    ///
    /// | scene | particles | geometry | charge energy |
    /// |---|---|---|---|
    /// | `charge` | [`DEFAULT_PARTICLES`] per metre | planar | [`DEFAULT_CHARGE_ENERGY`] J/m² |
    /// | `sedov` | [`DEFAULT_PARTICLES`] shells across the shock radius | spherical | [`blast::SEDOV_ENERGY`] |
    /// | `free_air` | [`blast::FREE_AIR_PARTICLES`] shells across the charge radius | spherical | none (TNT: from the JWL products) |
    /// | the others | [`DEFAULT_PARTICLES`] per unit length | planar | none |
    pub fn defaults(self) -> SceneDefaults {
        let (particles, charge_energy) = match self {
            SceneKind::Charge => (DEFAULT_PARTICLES, Some(DEFAULT_CHARGE_ENERGY)),
            SceneKind::Sedov => (DEFAULT_PARTICLES, Some(blast::SEDOV_ENERGY)),
            SceneKind::FreeAir => (blast::FREE_AIR_PARTICLES, None),
            _ => (DEFAULT_PARTICLES, None),
        };
        let geometry = if self.is_radial() { BlastSpec::default().geometry } else { Geometry::Planar };
        // The shock tubes with a density jump in their initial states take the geometric
        // layout (of the three, the least work to a given error: docs/benchmarks/
        // second_order.md "Particle layout"); leblanc's 1000:1 jump needs equal
        // spacing (its low-density side is where the waves are); the tubes whose two densities
        // are equal (or within 0.1 %: collision) are the same in every layout and keep equal
        // masses, as mach100 (a single shock, no density jump at t = 0 in the gas it models).
        let layout = match self {
            SceneKind::Sod | SceneKind::Riemann => Layout::Geometric,
            SceneKind::Leblanc => Layout::EqualSpacing,
            _ => Layout::EqualMass,
        };
        SceneDefaults { particles, geometry, charge_energy, layout }
    }

    /// Is the scene a shock tube laid out by [`SceneParams::layout`] (the Riemann problems:
    /// sod, sjogreen, blast_left, blast_right, collision, riemann, leblanc, vacuum, blast_1e10,
    /// mach100)? The others have layouts of their own.
    pub fn takes_layout(self) -> bool {
        use SceneKind::*;
        matches!(self, Sod | Sjogreen | BlastLeft | BlastRight | Collision | Riemann | Leblanc | Vacuum | Blast1e10 | Mach100)
    }

    /// Does the scene size its particle range by its end time (the free-end shock tubes
    /// model only the gas their waves reach by then, `piston` and the radial blasts place
    /// their far wall beyond the waves)? `charge` and `woodward_colella` have fixed walls.
    pub fn sized_by_end_time(self) -> bool {
        !matches!(self, SceneKind::WoodwardColella | SceneKind::Charge)
    }

    /// The ratio of specific heats that defines the scene, if it has one of its own (Leblanc
    /// and Noh: 5/3). See [`SceneParams::gamma`] for how it combines with the parameter.
    pub fn own_gamma(self) -> Option<f64> {
        match self {
            SceneKind::Leblanc | SceneKind::Noh => Some(5.0 / 3.0),
            _ => None,
        }
    }

    /// The γ a scene is built with: its own γ ([`SceneKind::own_gamma`]) while `params_gamma`
    /// is the library default 1.4 (i.e. was not changed), else `params_gamma`.
    pub fn effective_gamma(self, params_gamma: f64) -> f64 {
        match self.own_gamma() {
            Some(g) if params_gamma == DEFAULT_GAMMA => g,
            _ => params_gamma,
        }
    }
}

/// Default ratio of specific heats of [`SceneParams`].
pub const DEFAULT_GAMMA: f64 = 1.4;

/// The scenes of the work-precision benchmark (`sphblast bench`), in report order.
pub const BENCHMARK_SCENES: [SceneKind; 7] = [
    SceneKind::Sod,
    SceneKind::Sjogreen,
    SceneKind::BlastLeft,
    SceneKind::BlastRight,
    SceneKind::Collision,
    SceneKind::WoodwardColella,
    SceneKind::Charge,
];

/// The hard cases: every one must finish with ρ > 0, p ≥ 0 and finite values, or
/// stop with a clear error. Reported by `sphblast bench` with each solver.
pub const HARD_CASES: &[SceneKind] = &[
    SceneKind::Sod,
    SceneKind::Sjogreen,
    SceneKind::BlastLeft,
    SceneKind::BlastRight,
    SceneKind::Collision,
    SceneKind::WoodwardColella,
    SceneKind::Leblanc,
    SceneKind::Vacuum,
    SceneKind::Noh,
    SceneKind::Blast1e10,
    SceneKind::Mach100,
];

/// The left and right states of a Riemann problem.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RiemannSpec {
    /// Left (ρ, u, p).
    pub left: [f64; 3],
    /// Right (ρ, u, p).
    pub right: [f64; 3],
    /// Diaphragm position.
    pub x0: f64,
}

impl Default for RiemannSpec {
    fn default() -> Self {
        RiemannSpec { left: [1.0, 0.0, 1.0], right: [0.125, 0.0, 0.1], x0: 0.5 }
    }
}

/// Parameters of the `charge` scene (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ChargeSpec {
    /// Width of the charge next to the wall at x = 0 (m).
    pub width: f64,
    /// Ambient density (kg/m³).
    pub ambient_density: f64,
    /// Ambient pressure (Pa).
    pub ambient_pressure: f64,
    /// Tube length (m); a wall closes the tube there.
    pub tube_length: f64,
}

impl Default for ChargeSpec {
    fn default() -> Self {
        ChargeSpec { width: 0.05, ambient_density: 1.225, ambient_pressure: 101325.0, tube_length: 2.5 }
    }
}

/// Everything a scene builder needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneParams {
    /// Resolution: N particles per unit length (shock tubes: see [`Layout`] for which side).
    pub particles: usize,
    /// Ratio of specific heats (all scenes). Leblanc and Noh are defined with γ = 5/3: they
    /// use 5/3 while this is the default [`DEFAULT_GAMMA`] = 1.4, and this value if it was
    /// changed ([`SceneKind::effective_gamma`]; the exact reference follows).
    pub gamma: f64,
    /// End time; `None` takes the scene's default.
    pub t_end: Option<f64>,
    /// States of the `riemann` scene.
    pub riemann: RiemannSpec,
    /// Parameters of the `charge` scene.
    pub charge: ChargeSpec,
    /// Smoothing-length factor η used to size margins and buffers (kernel supports).
    pub eta: f64,
    /// Parameters of the `sedov` and `free_air` scenes (N = particles across the shock
    /// radius at t_end for `sedov`, across the charge radius for `free_air`).
    #[serde(default)]
    pub blast: BlastSpec,
    /// Particle layout of the shock tubes (the Riemann-problem scenes); `None` takes the
    /// scene's own ([`SceneDefaults::layout`]: [`Layout::Geometric`] for `sod` and `riemann`,
    /// [`Layout::EqualSpacing`] for `leblanc`, [`Layout::EqualMass`] for the others).
    #[serde(default)]
    pub layout: Option<Layout>,
    /// Velocity V of the piston of the `piston` scene (dimensionless, > 0 into the gas);
    /// `None` takes [`DEFAULT_PISTON_VELOCITY`].
    #[serde(default)]
    pub piston_velocity: Option<f64>,
    /// Symmetry of the `noh` and `riemann` scenes: planar (the default), or the problem
    /// about the axis (cylindrical) or the centre (spherical): Noh's converging flow, a
    /// radial Riemann problem. The other scenes refuse anything but planar here
    /// ([`BlastSpec::geometry`] is the radial blasts' own, and these two ignore it).
    #[serde(default, alias = "noh_geometry")]
    pub tube_geometry: Geometry,
}

impl SceneParams {
    /// The defaults of the library with those of `kind` ([`SceneKind::defaults`]): its
    /// resolution and, for the radial scenes, its geometry.
    pub fn for_scene(kind: SceneKind) -> SceneParams {
        let d = kind.defaults();
        let mut p = SceneParams { particles: d.particles, ..SceneParams::default() };
        p.blast.geometry = d.geometry;
        p
    }
}

impl Default for SceneParams {
    fn default() -> Self {
        SceneParams {
            particles: DEFAULT_PARTICLES,
            gamma: DEFAULT_GAMMA,
            t_end: None,
            riemann: RiemannSpec::default(),
            charge: ChargeSpec::default(),
            eta: 1.3,
            blast: BlastSpec::default(),
            layout: None,
            piston_velocity: None,
            tube_geometry: Geometry::Planar,
        }
    }
}

/// A reference solution to score a run against.
#[derive(Debug, Clone)]
pub enum Reference {
    /// The exact Riemann solution.
    Riemann(ExactRiemann),
    /// A tabulated fine-grid solution, valid at time `t` only.
    Table {
        /// Time of the table.
        t: f64,
        /// The solution.
        solution: Arc<FvSolution>,
    },
    /// The analytic Noh solution (planar, cylindrical or spherical).
    Noh(Noh),
    /// The radial Riemann problem's fine-grid finite-volume solution, computed on first use.
    Radial(Arc<RadialReference>),
    /// The exact piston problem.
    Piston(Piston),
    /// The exact Sedov-Taylor blast (r is the radius).
    Sedov(SedovSolution),
    /// No reference.
    None,
}

impl Reference {
    /// The reference state at (x, t), if known.
    pub fn sample(&self, x: f64, t: f64) -> Option<Primitive> {
        match self {
            Reference::Riemann(r) => Some(r.sample(x, t)),
            Reference::Noh(n) => Some(n.sample(x, t)),
            Reference::Radial(r) => r.sample(x, t),
            Reference::Piston(p) => Some(p.sample(x, t)),
            Reference::Sedov(s) => Some(s.sample(x, t)),
            Reference::Table { t: tt, solution } => at_time(t, *tt).then(|| solution.sample(x)),
            Reference::None => None,
        }
    }
}

/// Is `t` the time `t_ref` of a reference that holds at one time only (a table), up to the
/// round-off of a time sum: 1e-9 relative to max(|t_ref|, 1)?
fn at_time(t: f64, t_ref: f64) -> bool {
    (t - t_ref).abs() <= 1e-9 * t_ref.abs().max(1.0)
}

/// The reference of the radial `riemann` scene: the fine-grid finite-volume solution
/// ([`crate::reference::finite_volume::radial_riemann`], MUSCL-Hancock + HLLC on
/// `cells_per_unit` shells per unit radius, [`RadialReference::cells_for`]) at `t`, computed
/// the first time it is sampled (a run that is not scored, e.g. in the FMU, never computes it)
/// and shared by the clones of the scene.
#[derive(Debug)]
pub struct RadialReference {
    /// Symmetry (cylindrical or spherical).
    pub geometry: Geometry,
    /// Inner state (ρ, u, p), r < `x0`.
    pub left: [f64; 3],
    /// Outer state.
    pub right: [f64; 3],
    /// Radius of the jump.
    pub x0: f64,
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Time of the solution.
    pub t: f64,
    /// Outer end of the grid (a wall no wave reaches by `t`).
    pub r_max: f64,
    /// Shells per unit radius of the grid.
    pub cells_per_unit: f64,
    solution: std::sync::OnceLock<std::result::Result<Arc<FvSolution>, String>>,
}

impl RadialReference {
    /// Shells per unit radius of the reference of a run at N particles per unit radius:
    /// 10 N, at least 2000 and at most 20 000. On Toro's explosion test both converge at
    /// order ~1 in L1(ρ), the grid's error about 0.5/cells (`radial_explosion_converges`:
    /// 3.3e-4 between 800 and 1600 cells in cylindrical symmetry) and the particles' about
    /// 0.5/N (6.1e-4 at N = 800), so the reference's error is a tenth of the run's up to
    /// N = 2000. Its cost grows like the square of the shells per unit radius (shells times
    /// steps); at t = 0.25 and 7 200 shells on [0, 0.9] it takes ~6 CPU s, the run's largest
    /// part.
    pub fn cells_for(n: usize) -> f64 {
        (10.0 * n as f64).clamp(2000.0, 20_000.0)
    }

    /// Most shells of a reference grid (memory ~150 MB): a wide domain (x0 = 1e4) gets
    /// fewer per unit radius instead of a grid of 1e8 shells.
    pub const MAX_CELLS: usize = 1_000_000;

    /// The solution (computed now if not yet); `None` if the reference solver failed
    /// ([`RadialReference::failure`] says why).
    pub fn solution(&self) -> Option<Arc<FvSolution>> {
        self.computed().as_ref().ok().cloned()
    }

    /// Why the reference solver failed, if it was run and did.
    pub fn failure(&self) -> Option<String> {
        self.solution.get().and_then(|r| r.as_ref().err().cloned())
    }

    fn computed(&self) -> &std::result::Result<Arc<FvSolution>, String> {
        self.solution.get_or_init(|| {
            let cells = ((self.r_max * self.cells_per_unit).ceil().min(Self::MAX_CELLS as f64) as usize).max(64);
            crate::reference::finite_volume::radial_riemann(
                self.geometry,
                self.left,
                self.right,
                self.x0,
                self.gamma,
                self.t,
                self.r_max,
                cells,
            )
            .map(Arc::new)
            .map_err(|e| e.to_string())
        })
    }

    /// The reference state at radius `r` and time `t` (only at the reference's own time).
    pub fn sample(&self, r: f64, t: f64) -> Option<Primitive> {
        if !at_time(t, self.t) {
            return None;
        }
        self.solution().map(|s| s.sample(r))
    }
}

/// The analytic solution of the Noh problem (Noh 1987, J. Comput. Phys. 72, 78-120) in
/// planar, cylindrical or spherical symmetry (j = 1, 2, 3): an ideal gas (γ) of density ρ0 and
/// pressure p0 streams with speed `speed` = |u0| into a reflecting wall at `wall` (planar; the
/// gas lies at x > wall and moves towards it) or into the axis or centre r = 0 (radial; `wall`
/// is then 0). In the limit p0 → 0 a shock leaves the wall at
///
/// ```text
///   D = (γ − 1)/2 · |u0|                 (1/3 for γ = 5/3, |u0| = 1)
///   behind it (r < D t):   ρ = ρ0 ((γ + 1)/(γ − 1))^j,   u = 0,   ε = u0²/2,
///                          p = (γ − 1) ρ ε = ρ0 u0² (γ + 1)/2 · ((γ + 1)/(γ − 1))^(j−1)
///   ahead of it:           ρ = ρ0 (1 + |u0| t / r)^(j−1),   u = −|u0|,
///                          p = p0 (ρ/ρ0)^γ,   ε = p/((γ − 1) ρ)
/// ```
///
/// (γ = 5/3, ρ0 = 1, |u0| = 1: ρ = 4, 16, 64 and p = 4/3, 16/3, 64/3 behind the shock.)
/// Ahead of the shock the cold gas moves ballistically, so the radial flow converges: each
/// shell keeps its mass while its area shrinks. The post-shock state is the p0 = 0 limit;
/// with p0 > 0 the exact jump differs by O(p0/(ρ0 u0²)) (1e-6 in the `noh` scene; the test
/// `noh_reference_matches_the_mirrored_riemann_problem` measures it in the planar case
/// against the exact Riemann solution of the mirrored problem).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Noh {
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Upstream density ρ0.
    pub rho0: f64,
    /// Upstream speed towards the wall |u0| (> 0).
    pub speed: f64,
    /// Upstream pressure p0 (≈ 0).
    pub p0: f64,
    /// Wall position (0 in radial geometry: the axis or centre).
    pub wall: f64,
    /// Symmetry (planar by default).
    #[serde(default)]
    pub geometry: Geometry,
}

impl Noh {
    /// Shock speed D = (γ − 1)/2 · |u0| (away from the wall).
    pub fn shock_speed(&self) -> f64 {
        0.5 * (self.gamma - 1.0) * self.speed
    }
    /// Shock position at time t.
    pub fn shock_position(&self, t: f64) -> f64 {
        self.wall + self.shock_speed() * t.max(0.0)
    }
    /// The compression of the shock beyond the planar one, ((γ + 1)/(γ − 1))^(j−1).
    fn radial_compression(&self) -> f64 {
        let g = self.gamma;
        ((g + 1.0) / (g - 1.0)).powi(self.geometry.dimension() as i32 - 1)
    }
    /// The post-shock (stagnation) state.
    pub fn post_shock(&self) -> Primitive {
        let g = self.gamma;
        let k = self.radial_compression();
        let rho = self.rho0 * (g + 1.0) / (g - 1.0) * k;
        let p = self.rho0 * self.speed * (self.shock_speed() + self.speed) * k;
        Primitive { rho, u: 0.0, p, eps: 0.5 * self.speed * self.speed }
    }
    /// The upstream state at t = 0 (and everywhere upstream in planar geometry).
    pub fn upstream(&self) -> Primitive {
        Primitive { rho: self.rho0, u: -self.speed, p: self.p0, eps: self.p0 / ((self.gamma - 1.0) * self.rho0) }
    }
    /// The upstream state at (r, t): compressed by the convergence (1 + |u0| t/r)^(j−1) in
    /// radial geometry, adiabatically.
    fn upstream_at(&self, x: f64, t: f64) -> Primitive {
        let j = self.geometry.dimension() as i32;
        let r = x - self.wall;
        if j == 1 || t <= 0.0 || !(r > 0.0) {
            return self.upstream();
        }
        let f = (1.0 + self.speed * t / r).powi(j - 1);
        let rho = self.rho0 * f;
        let p = self.p0 * f.powf(self.gamma);
        Primitive { rho, u: -self.speed, p, eps: p / ((self.gamma - 1.0) * rho) }
    }
    /// The state at (x, t) (t ≤ 0: the upstream state everywhere).
    pub fn sample(&self, x: f64, t: f64) -> Primitive {
        if t > 0.0 && x < self.shock_position(t) { self.post_shock() } else { self.upstream_at(x, t) }
    }
}

/// A scene ready to run.
#[derive(Debug, Clone)]
pub struct Scene {
    /// Which scene.
    pub kind: SceneKind,
    /// Initial data.
    pub setup: Setup,
    /// End time.
    pub t_end: f64,
    /// Evaluation window [a, b] of the L1 norms.
    pub window: (f64, f64),
    /// Reference solution.
    pub reference: Reference,
    /// Material id of the charge (for energy deposition), if the scene has one.
    pub charge_material: Option<u16>,
    /// Energy the scene is sized for, to be deposited into `charge_material` at the start
    /// with `Simulation::deposit_energy` (`sedov`, `free_air` balloon); `None` for the others
    /// (`charge`: the caller chooses the energy).
    pub charge_energy: Option<f64>,
    /// Ambient pressure (for overpressure-based probe outputs).
    pub ambient_pressure: f64,
    /// The radial scenes (`sedov`, `free_air`): the values they were built with, defaults
    /// filled in; `None` for the others.
    pub blast: Option<ResolvedBlast>,
    /// Probe positions (x or r) of the scene, empty if it defines none.
    pub probes: Vec<f64>,
    /// Particle layout of a shock tube ([`Layout`]); `None` for the other scenes.
    pub layout: Option<Layout>,
}

/// Largest ratio of the initial particle spacings in a shock tube ([`Scene::spacing_warning`])
/// before the coarse side's waves are said to be under-resolved: below Leblanc's 1000:1 tube
/// in the geometric layout (31.6x), which needs equal spacing (docs/benchmarks/
/// second_order.md, "Particle layout": its low-density side is where the waves are).
pub const SPACING_RATIO_WARN: f64 = 30.0;

impl Scene {
    /// For a shock tube whose layout leaves one side's particles far apart (the largest over
    /// the smallest initial spacing above [`SPACING_RATIO_WARN`]: a density ratio above 900
    /// with the geometric layout, above 30 with equal masses), a warning that the waves in
    /// that gas get few particles and that `equal_spacing` gives both sides N per unit length;
    /// `None` otherwise (and for the other scenes, whose layouts are their own).
    pub fn spacing_warning(&self) -> Option<String> {
        let layout = self.layout.filter(|l| *l != Layout::EqualSpacing)?;
        let p = &self.setup.particles;
        let spacing = |i: usize| p.volume(i);
        let active = (0..p.len()).filter(|&i| p.role[i] == crate::particles::Role::Active);
        let (lo, hi) = active.fold((f64::INFINITY, 0.0f64), |(lo, hi), i| (lo.min(spacing(i)), hi.max(spacing(i))));
        let ratio = hi / lo;
        (ratio > SPACING_RATIO_WARN).then(|| {
            format!(
                "with layout {} the particles of the lighter gas start {}x farther apart than those of the denser one: the waves in it get few particles; the equal_spacing layout (command line: --layout equal_spacing; library: SceneParams::layout; not settable in the FMU, whose tubes take their own layout) gives both sides N per unit length",
                layout.name(),
                crate::error::rounded(ratio)
            )
        })
    }

    /// A simulation of this scene with `config`, ready to run: its initial data and, where the
    /// scene has an energy of its own ([`Scene::charge_energy`]: `sedov`, the `free_air`
    /// balloon), that energy deposited into its charge. A caller that chooses the energy
    /// (`charge`, a sweep) calls `Simulation::deposit_energy` itself.
    pub fn start(&self, config: SchemeConfig) -> Result<Simulation> {
        let mut sim = Simulation::new(self.setup.clone(), config)?;
        if let (Some(m), Some(e)) = (self.charge_material, self.charge_energy) {
            sim.deposit_energy(m, e)?;
        }
        Ok(sim)
    }

    /// The evaluation window at time t: [`Scene::window`], moved by U t for a planar
    /// `riemann` problem, U = (u_L + u_R)/2 the mean of its two velocities. U is a velocity
    /// (a boost by u0 adds u0 to it), so the window follows the waves in every frame and
    /// the L1 of a boosted problem is that of the problem at rest; a window left behind would
    /// hold no particle and score a false L1 of 0. Problems with U = 0 (e.g. the double
    /// rarefaction) and the named tubes keep their fixed windows.
    pub fn window_at(&self, t: f64) -> (f64, f64) {
        let (a, b) = self.window;
        match &self.reference {
            Reference::Riemann(r) if self.kind == SceneKind::Riemann && r.left.u + r.right.u != 0.0 => {
                let shift = 0.5 * (r.left.u + r.right.u) * t;
                (a + shift, b + shift)
            }
            _ => (a, b),
        }
    }
}

fn check_gamma(gamma: f64) -> Result<()> {
    crate::eos::IdealGas::check_gamma("gamma", gamma)
}

/// Largest magnitude of a shock-tube state's density, velocity and pressure, and of the
/// diaphragm position: beyond it the layout's spacings and the wave speeds leave the range
/// where the particles' positions keep their digits (a density of 1e300 put every particle
/// beyond 1e147).
pub const STATE_LIMIT: f64 = 1e15;

/// `v` in (0, `hi`], finite; the error names `name`, the value and the range in `unit`.
fn within(name: &str, v: f64, hi: f64, unit: &str) -> Result<f64> {
    if v.is_finite() && v > 0.0 && v <= hi {
        Ok(v)
    } else {
        Err(SolverError::invalid(name, crate::error::shown(v), format!("0 < {name} <= {hi:e} {unit}")))
    }
}

/// An ambient density in [1/STATE_LIMIT, STATE_LIMIT] (kg/m³).
fn ambient_density(v: f64) -> Result<f64> {
    let lim = STATE_LIMIT;
    if v.is_finite() && (1.0 / lim..=lim).contains(&v) {
        Ok(v)
    } else {
        Err(SolverError::invalid("ambient.density", crate::error::shown(v), format!("{:e} <= ambient.density <= {lim:e} kg/m3", 1.0 / lim)))
    }
}

fn check_state(name: &str, s: [f64; 3]) -> Result<()> {
    let [rho, u, p] = s;
    let lim = STATE_LIMIT;
    if !(rho.is_finite() && rho > 0.0 && (1.0 / lim..=lim).contains(&rho)) {
        return Err(SolverError::invalid(
            format!("{name}.density"),
            crate::error::shown(rho),
            format!("{:e} <= density <= {lim:e}", 1.0 / lim),
        ));
    }
    if !(u.is_finite() && u.abs() <= lim) {
        return Err(SolverError::invalid(format!("{name}.velocity"), crate::error::shown(u), format!("finite, |u| <= {lim:e}")));
    }
    if !(p.is_finite() && p >= 0.0 && p <= lim) {
        return Err(SolverError::invalid(format!("{name}.pressure"), crate::error::shown(p), format!("0 <= p <= {lim:e}")));
    }
    Ok(())
}

/// The per-scene defaults of [`SceneKind::defaults`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneDefaults {
    /// Resolution N ([`SceneParams::particles`]).
    pub particles: usize,
    /// Geometry: planar, except the radial scenes' [`BlastSpec::geometry`] (spherical).
    pub geometry: Geometry,
    /// Energy deposited at the start when none is given: into the charge of `charge` (J/m²),
    /// the blast energy E of `sedov`; `None` where the scene deposits none of its own
    /// (`free_air`'s TNT charge brings the JWL products' energy).
    pub charge_energy: Option<f64>,
    /// Particle layout of a shock tube ([`SceneParams::layout`] when `None`): geometric for
    /// `sod` and `riemann`, equal spacing for `leblanc`, equal masses for the others.
    pub layout: Layout,
}

/// The scene of the FMU's start values (its `scene` parameter) and of its default experiment.
pub const DEFAULT_SCENE: SceneKind = SceneKind::Charge;

/// Energy deposited in the `charge` scene (J/m²) when none is given: the command line's
/// default and the start value of the FMU's `charge_energy` input.
pub const DEFAULT_CHARGE_ENERGY: f64 = 1.0e8;
/// End time of the `charge` scene when none is given (s): the command line's default and the
/// stop time of the FMU's default experiment. With [`DEFAULT_CHARGE_ENERGY`] the planar Sedov
/// shock R(t) = 1.229 (E t²/ρ0)^(1/3) reaches the wall at 2.5 m near 3.2e-4 s.
pub const DEFAULT_CHARGE_T_END: f64 = 3.5e-4;
/// Default resolution of [`SceneParams::particles`] and of every scene but `free_air`
/// ([`SceneKind::defaults`]; the start value of the FMU's `particles`).
pub const DEFAULT_PARTICLES: usize = 400;
/// Number of probes the FMU has, and the command line places on a scene that defines none.
pub const PROBES: usize = 8;

/// Automatic position of probe k (0-based) of [`PROBES`] evenly spaced probes over (a, b):
/// x_k = a + (k + 1/2)(b − a)/8, the midpoints of eight equal parts.
pub fn auto_probe(k: usize, a: f64, b: f64) -> f64 {
    a + (k as f64 + 0.5) * (b - a) / PROBES as f64
}

/// The interval (a, b) over which the automatic probes of a planar scene are spread: the
/// gas outside the charge for `charge` (charge.width, tube.length), else the scene's window.
pub fn probe_window(kind: SceneKind, params: &SceneParams, scene: &Scene) -> (f64, f64) {
    if kind == SceneKind::Charge { (params.charge.width, params.charge.tube_length) } else { scene.window }
}

/// The [`PROBES`] probe positions of a built scene. `given[k]` is an explicit position, or
/// `None` for automatic placement:
///
/// * radial scenes (`sedov`, `free_air`): automatic probe k at (k + 1)/8 of the farthest probe
///   radius of the scene ([`Scene::probes`]: the explicit radii if any were given, else the
///   scene's own); explicit radii must be > 0 (they are also the scene's probe radii);
/// * planar scenes: automatic probe k at [`auto_probe`] over [`probe_window`]; an explicit
///   position must lie in the scene's window (for `charge` [0, tube.length]).
///
/// The error names the probe (`probe[k].position`, k from 1), the value and the range.
pub fn probe_positions(kind: SceneKind, params: &SceneParams, scene: &Scene, given: &[Option<f64>; PROBES]) -> Result<[f64; PROBES]> {
    let (a, b) = probe_window(kind, params, scene);
    let (lo, hi) = scene.window;
    let r_far = scene.probes.iter().copied().fold(0.0, f64::max);
    let mut xs = [0.0; PROBES];
    for (k, x) in xs.iter_mut().enumerate() {
        let field = || format!("probe[{}].position", k + 1);
        *x = match given[k] {
            Some(g) if kind.is_radial() => {
                if !(g.is_finite() && g > 0.0) {
                    return Err(SolverError::invalid(field(), g, "a radius > 0, or -1 for automatic"));
                }
                g
            }
            Some(g) => {
                if !(g >= lo && g <= hi) {
                    return Err(SolverError::invalid(
                        field(),
                        g,
                        format!(
                            "inside the {} {} [{lo}, {hi}], or -1 for automatic",
                            kind.name(),
                            // Radial noh is scored (and probed) near its shock, not over the
                            // whole gas.
                            if matches!(kind, SceneKind::Noh | SceneKind::Riemann) && params.tube_geometry != Geometry::Planar {
                                "scored window"
                            } else {
                                "domain"
                            }
                        ),
                    ));
                }
                g
            }
            None if kind.is_radial() => r_far * (k + 1) as f64 / PROBES as f64,
            None => auto_probe(k, a, b),
        };
    }
    Ok(xs)
}

/// A scene's geometry must be planar unless the scene takes one ([`SceneKind::takes_geometry`]).
pub fn check_geometry(kind: SceneKind, geometry: crate::geometry::Geometry) -> Result<()> {
    if kind.takes_geometry() || geometry == crate::geometry::Geometry::Planar {
        Ok(())
    } else {
        Err(SolverError::invalid(
            "geometry",
            geometry.name(),
            format!("planar for scene {} (only sedov, free_air, noh and riemann take other geometries)", kind.name()),
        ))
    }
}

/// Largest particle count a scene may create (memory guard).
pub const MAX_PARTICLES: usize = 20_000_000;

/// The range of the resolution N ([`SceneParams::particles`]) every scene takes; the command
/// line's `--particles` and the FMU's `particles` say the same.
pub const RESOLUTION: std::ops::RangeInclusive<usize> = 2..=10_000_000;

/// `n` within [`RESOLUTION`], else an error that says the range.
pub fn check_resolution(n: usize) -> Result<()> {
    if RESOLUTION.contains(&n) {
        Ok(())
    } else {
        Err(SolverError::invalid("particles", n, format!("{} <= particles <= {}", RESOLUTION.start(), RESOLUTION.end())))
    }
}

/// The error of a scene whose particle count (`total`, grown with the distance the waves
/// travel by `t_end`) exceeds [`MAX_PARTICLES`]: it names both the resolution and the end
/// time, either of which sets it.
fn too_many_for(n: usize, total: f64, t_end: f64) -> SolverError {
    SolverError::invalid(
        "particles",
        n,
        format!(
            "a value giving at most {MAX_PARTICLES} particles (this scene would need {total:.4e} by t_end = {t_end} s: lower N or t_end)"
        ),
    )
}

/// [`too_many_for`] for a shock tube, whose length follows its waves: it names their speed,
/// since the states (not N) are what a user changes when that speed is absurd.
fn too_many_for_waves(n: usize, total: f64, t_end: f64, speed: f64) -> SolverError {
    SolverError::invalid(
        "particles",
        n,
        format!(
            "a value giving at most {MAX_PARTICLES} particles (this scene would need {total:.4e} by t_end = {t_end} s, its fastest wave running at {speed:.4e} per unit time: lower N or t_end, or check the states)"
        ),
    )
}

/// Build a scene.
pub fn build(kind: SceneKind, params: &SceneParams) -> Result<Scene> {
    if !matches!(kind, SceneKind::Noh | SceneKind::Riemann) && params.tube_geometry != Geometry::Planar {
        return Err(SolverError::invalid(
            "tube_geometry",
            params.tube_geometry.name(),
            format!("planar for scene {} (the geometry of the noh and riemann scenes only)", kind.name()),
        ));
    }
    let n = params.particles;
    check_resolution(n)?;
    check_gamma(params.gamma)?;
    if !(params.eta.is_finite() && (0.8..=4.0).contains(&params.eta)) {
        return Err(SolverError::invalid("eta", params.eta, "0.8 <= eta <= 4"));
    }
    // A parameter of another scene is an error, not silently dropped (`blast` excepted: its
    // defaults are those of the radial scenes, which read it).
    if params.layout.is_some() && !kind.takes_layout() {
        return Err(SolverError::Conflict(format!("layout applies only to the shock tubes, not to scene {}", kind.name())));
    }
    if params.piston_velocity.is_some() && kind != SceneKind::Piston {
        return Err(SolverError::Conflict(format!("piston_velocity applies only to scene piston, not to {}", kind.name())));
    }
    if let Some(t) = params.t_end
        && !(t.is_finite() && t > 0.0)
    {
        return Err(SolverError::invalid("t_end", t, "> 0 and finite"));
    }
    let g = kind.effective_gamma(params.gamma);
    let tube = |l: [f64; 3], r: [f64; 3], t_default: f64, x0: f64| -> Result<Scene> {
        let t_end = params.t_end.unwrap_or(t_default);
        riemann_tube(kind, l, r, g, x0, t_end, n, params.eta, params.layout.unwrap_or(kind.defaults().layout), 0.1)
    };
    match kind {
        SceneKind::Sod => tube([1.0, 0.0, 1.0], [0.125, 0.0, 0.1], 0.25, 0.5),
        SceneKind::Sjogreen => tube([1.0, -2.0, 0.4], [1.0, 2.0, 0.4], 0.15, 0.5),
        SceneKind::BlastLeft => tube([1.0, 0.0, 1000.0], [1.0, 0.0, 0.01], 0.012, 0.5),
        SceneKind::BlastRight => tube([1.0, 0.0, 0.01], [1.0, 0.0, 100.0], 0.035, 0.5),
        SceneKind::Collision => tube([5.99924, 19.5975, 460.894], [5.99242, -6.19633, 46.0950], 0.035, 0.5),
        SceneKind::Riemann => {
            let s = &params.riemann;
            check_state("left", s.left)?;
            check_state("right", s.right)?;
            if !(s.x0.is_finite() && s.x0.abs() <= 1e6) {
                return Err(SolverError::invalid("diaphragm_position", crate::error::shown(s.x0), "finite, |x0| <= 1e6"));
            }
            if params.tube_geometry.is_radial() {
                radial_riemann(s.left, s.right, s.x0, g, params.t_end.unwrap_or(0.2), n, params.eta, params.tube_geometry, params.layout)
            } else {
                tube(s.left, s.right, 0.2, s.x0)
            }
        }
        SceneKind::WoodwardColella => woodward_colella(n, g, params.t_end.unwrap_or(0.038)),
        SceneKind::Leblanc => {
            // (ρ, u, ε) = (1, 0, 0.1) | (0.001, 0, 1e-7): p = (γ − 1) ρ ε.
            let (l, r) = ([1.0, 0.0, (g - 1.0) * 0.1], [1e-3, 0.0, (g - 1.0) * 1e-3 * 1e-7]);
            let t_end = params.t_end.unwrap_or(LEBLANC_T_END);
            riemann_tube(kind, l, r, g, LEBLANC_X0, t_end, n, params.eta, params.layout.unwrap_or(kind.defaults().layout), LEBLANC_MARGIN)
        }
        SceneKind::Vacuum => tube([1.0, -4.0, 0.4], [1.0, 4.0, 0.4], 0.1, 0.5),
        SceneKind::Noh => noh(n, g, params.t_end.unwrap_or(0.6), params.eta, params.tube_geometry),
        SceneKind::Blast1e10 => tube([1.0, 0.0, 1e4], [1.0, 0.0, 1e-6], 0.0038, 0.5),
        SceneKind::Mach100 => {
            let ahead = [1.0, 0.0, 1.0];
            let behind = post_shock_state(ahead, MACH100_MACH, g);
            tube(behind, ahead, 0.005, 0.2)
        }
        SceneKind::Charge => charge(n, g, &params.charge, params.t_end.unwrap_or(DEFAULT_CHARGE_T_END)),
        SceneKind::Sedov => blast::sedov(params),
        SceneKind::FreeAir => blast::free_air(params),
        SceneKind::Piston => piston(n, g, params.piston_velocity.unwrap_or(DEFAULT_PISTON_VELOCITY), params.t_end, params.eta),
        SceneKind::ShuOsher => shu_osher(n, g, params.t_end.unwrap_or(SHU_OSHER_TIME)),
    }
}

/// Latest end time of the `shu_osher` scene: the shock (x = −4 + 3.55 t) is then at 4.5,
/// short of the wall at x = 5.
pub const SHU_OSHER_MAX_T_END: f64 = 2.4;

/// The Shu-Osher problem (Shu & Osher 1989): on [−5, 5] a Mach-3 shock at x = −4 with the
/// post-shock state (ρ, u, p) = [`SHU_OSHER_LEFT`] behind it runs into gas at rest, p = 1,
/// with the density wave ρ = 1 + 0.2 sin(5x); t_end = 1.8. A grid code holds the left end at
/// the inflow state; here the gas that flows in by t_end is there from the start, on
/// [−5 − u_L t_end, −4], pushed by a piston (the left wall) moving at u_L, so the gas on
/// [−5, 5] at t_end is the grid code's. (The inflow is supersonic, u_L − c_L = 0.69: no wave
/// runs upstream, and the piston sees the uniform state.) Equal spacing 1/N everywhere, the
/// masses the densities' integrals over the cells: ρ_L/N behind the shock,
/// ∫ (1 + 0.2 sin 5x) dx = Δx − 0.04 (cos 5b − cos 5a) over each cell [a, b] ahead of it. A
/// wall at rest at x = 5, which the shock (at x ≈ 2.4 at t_end) does not reach. Reference:
/// the stored fine-grid table at t = 1.8 and γ = 1.4 ([`shu_osher_reference`]), L1 over
/// [−5, 5].
fn shu_osher(n: usize, gamma: f64, t_end: f64) -> Result<Scene> {
    if !(t_end > 0.0 && t_end <= SHU_OSHER_MAX_T_END) {
        return Err(SolverError::invalid(
            "t_end",
            t_end,
            format!(
                "0 < t_end <= {SHU_OSHER_MAX_T_END} for shu_osher (the shock, at 3.55 per unit time, reaches the wall at x = 5 at t = 2.53)"
            ),
        ));
    }
    let dx = 1.0 / n as f64;
    let [rho_l, u_l, p_l] = SHU_OSHER_LEFT;
    let x_piston = -5.0 - u_l * t_end;
    let n_left = ((SHU_OSHER_SHOCK - x_piston) / dx).ceil();
    let n_right = ((5.0 - SHU_OSHER_SHOCK) / dx).round();
    if !(n_left + n_right <= MAX_PARTICLES as f64) {
        return Err(too_many_for(n, n_left + n_right, t_end));
    }
    let (n_left, n_right) = (n_left as usize, n_right as usize);
    // The piston stands a whole number of cells behind the shock.
    let x_piston = SHU_OSHER_SHOCK - n_left as f64 * dx;
    let dx_r = (5.0 - SHU_OSHER_SHOCK) / n_right as f64;
    let materials = vec![Material::ideal("gas", gamma)];
    let mut p = Particles::<1>::default();
    for k in 0..n_left {
        let x = x_piston + (k as f64 + 0.5) * dx;
        p.push(SVector::from([x]), SVector::from([u_l]), rho_l * dx, rho_l, p_l / ((gamma - 1.0) * rho_l), 0, Role::Active);
    }
    let (amp, wave) = SHU_OSHER_WAVE;
    for k in 0..n_right {
        let (a, b) = (SHU_OSHER_SHOCK + k as f64 * dx_r, SHU_OSHER_SHOCK + (k + 1) as f64 * dx_r);
        let m = dx_r - amp / wave * ((wave * b).cos() - (wave * a).cos());
        let rho = m / dx_r;
        p.push(SVector::from([0.5 * (a + b)]), SVector::from([0.0]), m, rho, 1.0 / ((gamma - 1.0) * rho), 0, Role::Active);
    }
    let reference = if (t_end - SHU_OSHER_TIME).abs() < 1e-12 && gamma == SHU_OSHER_GAMMA {
        Reference::Table { t: SHU_OSHER_TIME, solution: shu_osher_reference() }
    } else {
        Reference::None
    };
    Ok(Scene {
        kind: SceneKind::ShuOsher,
        setup: Setup::planar(p, materials, Boundaries { left: End::Wall { position: x_piston, velocity: u_l }, right: End::wall(5.0) }),
        t_end,
        window: (-5.0, 5.0),
        reference,
        charge_material: None,
        charge_energy: None,
        ambient_pressure: 1.0,
        blast: None,
        probes: Vec::new(),
        layout: None,
    })
}

/// Diaphragm position of the `leblanc` scene (Leblanc's x0 = 3 on [0, 9], scaled by 1/9).
pub const LEBLANC_X0: f64 = 1.0 / 3.0;
/// End time of the `leblanc` scene (Leblanc's t = 6, scaled by 1/9).
pub const LEBLANC_T_END: f64 = 2.0 / 3.0;
/// Margin of the `leblanc` scene as a fraction of the wave travel (the others: 0.1). Its
/// numerical shock runs ahead of the exact one (the well-known Leblanc overshoot, driven by
/// the ε error at the contact): measured at N = 800 with the exact solver 12 % further from
/// x0 than the exact shock, which a 10 % margin lets reach the frozen buffer.
pub const LEBLANC_MARGIN: f64 = 0.5;
/// Shock Mach number of the `mach100` scene.
pub const MACH100_MACH: f64 = 100.0;

/// The state behind a shock of Mach number `mach` (> 1) moving in the +x direction into
/// `ahead` = (ρ0, u0, p0), from the Rankine-Hugoniot conditions of an ideal gas (Toro 2009,
/// §3.1.3): with c0 = sqrt(γ p0/ρ0) and shock speed S = u0 + M c0,
///
/// ```text
///   ρ1 = ρ0 (γ + 1) M² / ((γ − 1) M² + 2),
///   p1 = p0 (2γ M² − (γ − 1)) / (γ + 1),
///   u1 = S − (S − u0) ρ0/ρ1          (mass flux through the shock conserved).
/// ```
pub fn post_shock_state(ahead: [f64; 3], mach: f64, gamma: f64) -> [f64; 3] {
    let [rho0, u0, p0] = ahead;
    let m2 = mach * mach;
    let c0 = (gamma * p0 / rho0).sqrt();
    let s = u0 + mach * c0;
    let rho1 = rho0 * (gamma + 1.0) * m2 / ((gamma - 1.0) * m2 + 2.0);
    let p1 = p0 * (2.0 * gamma * m2 - (gamma - 1.0)) / (gamma + 1.0);
    let u1 = s - (s - u0) * rho0 / rho1;
    [rho1, u1, p1]
}

/// How particles are placed on the two sides of a shock tube.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Layout {
    /// Equal masses m = ρ_L/N: spacing 1/N left, ρ_L/(N ρ_R) right.
    EqualMass,
    /// Equal spacing 1/N on both sides, masses ρ_K/N (a grid's resolution on both sides).
    EqualSpacing,
    /// Masses m_K = √(ρ_K ρ_max)/N, the geometric mean of the other two: spacing 1/N on the
    /// denser side, √(ρ_max/ρ_K)/N on the lighter one. Equal masses leave the light side's
    /// compressed gas (sod's shock region) coarse; equal spacing over-resolves it, and its
    /// small particles set the time step of the whole tube. Both sides' particles meet at the
    /// contact, which a Lagrangian method cannot re-grid, so the layout is a compromise:
    /// sod's spacings at the end are 2.35/N left of the contact and 1.33/N right of it
    /// (equal masses: 2.35/N and 3.76/N; equal spacing: 2.35/N and 0.47/N).
    Geometric,
}

impl Layout {
    /// Every layout.
    pub const ALL: [Layout; 3] = [Layout::EqualMass, Layout::EqualSpacing, Layout::Geometric];
    /// Name as used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Layout::EqualMass => "equal_mass",
            Layout::EqualSpacing => "equal_spacing",
            Layout::Geometric => "geometric",
        }
    }
    /// Parse a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }
}

#[allow(clippy::too_many_arguments)]
fn riemann_tube(
    kind: SceneKind,
    l: [f64; 3],
    r: [f64; 3],
    gamma: f64,
    x0: f64,
    t_end: f64,
    n: usize,
    eta: f64,
    spacing: Layout,
    margin_fraction: f64,
) -> Result<Scene> {
    let left = GasSide { rho: l[0], u: l[1], p: l[2], gamma };
    let right = GasSide { rho: r[0], u: r[1], p: r[2], gamma };
    let exact = ExactRiemann::new(left, right, x0);
    let (smin, smax) = exact.extreme_wave_speeds();
    let (m_l, m_r) = match spacing {
        Layout::EqualMass => (left.rho / n as f64, left.rho / n as f64),
        Layout::EqualSpacing => (left.rho / n as f64, right.rho / n as f64),
        Layout::Geometric => {
            let dense = left.rho.max(right.rho);
            ((left.rho * dense).sqrt() / n as f64, (right.rho * dense).sqrt() / n as f64)
        }
    };
    let dx_l = m_l / left.rho;
    let dx_r = m_r / right.rho;
    // Distances (initial coordinates) the waves eat into each side by t_end.
    let travel_l = ((left.u - smin) * t_end).max(0.0);
    let travel_r = ((smax - right.u) * t_end).max(0.0);
    // Margin: `margin_fraction` (10 %) of the travel, three kernel supports, and three
    // numerical diffusion lengths sqrt(c h t_end) of a first-order scheme (the smeared foot
    // of a fan head).
    let diff_l = (left.sound_speed() * eta * dx_l * t_end).sqrt();
    let diff_r = (right.sound_speed() * eta * dx_r * t_end).sqrt();
    let margin_l = margin_fraction * travel_l + 3.0 * SUPPORT * eta * dx_l + 3.0 * diff_l;
    let margin_r = margin_fraction * travel_r + 3.0 * SUPPORT * eta * dx_r + 3.0 * diff_r;
    let buffer_l = 2.0 * SUPPORT * eta * dx_l;
    let buffer_r = 2.0 * SUPPORT * eta * dx_r;
    // Counted in f64 (a huge t_end must not wrap an integer sum) and checked before the casts
    // (NaN fails the check too).
    let counts = [(travel_l + margin_l) / dx_l, (travel_r + margin_r) / dx_r, buffer_l / dx_l, buffer_r / dx_r].map(f64::ceil);
    let total: f64 = counts.iter().sum();
    if !(total <= MAX_PARTICLES as f64) {
        return Err(too_many_for_waves(n, total, t_end, smin.abs().max(smax.abs())));
    }
    let [n_act_l, n_act_r, n_buf_l, n_buf_r] = counts.map(|c| c as usize);
    // Two materials with the same EOS, so that the contact is tracked as an interface.
    let materials = vec![Material::ideal("left", gamma), Material::ideal("right", gamma)];
    let mut p = Particles::<1>::default();
    let eps_l = left.p / ((gamma - 1.0) * left.rho);
    let eps_r = right.p / ((gamma - 1.0) * right.rho);
    for k in (0..n_act_l + n_buf_l).rev() {
        let role = if k >= n_act_l { Role::Frozen } else { Role::Active };
        p.push(SVector::from([x0 - (k as f64 + 0.5) * dx_l]), SVector::from([left.u]), m_l, left.rho, eps_l, 0, role);
    }
    for k in 0..n_act_r + n_buf_r {
        let role = if k >= n_act_r { Role::Frozen } else { Role::Active };
        p.push(SVector::from([x0 + (k as f64 + 0.5) * dx_r]), SVector::from([right.u]), m_r, right.rho, eps_r, 1, role);
    }
    let window = if kind == SceneKind::Riemann { (x0 - 0.5, x0 + 0.5) } else { (0.0, 1.0) };
    Ok(Scene {
        kind,
        setup: Setup::planar(p, materials, Boundaries::free()),
        t_end,
        window,
        reference: Reference::Riemann(exact),
        charge_material: None,
        charge_energy: None,
        ambient_pressure: right.p.min(left.p),
        blast: None,
        probes: Vec::new(),
        layout: Some(spacing),
    })
}

fn woodward_colella(n: usize, gamma: f64, t_end: f64) -> Result<Scene> {
    let dx = 1.0 / n as f64;
    // One material per initial region (same EOS), so both contacts are tracked.
    let materials = vec![Material::ideal("left", gamma), Material::ideal("middle", gamma), Material::ideal("right", gamma)];
    let mut p = Particles::<1>::default();
    for k in 0..n {
        let x = (k as f64 + 0.5) * dx;
        let (pr, mat) = if x < 0.1 {
            (1000.0, 0)
        } else if x < 0.9 {
            (0.01, 1)
        } else {
            (100.0, 2)
        };
        p.push(SVector::from([x]), SVector::from([0.0]), dx, 1.0, pr / ((gamma - 1.0) * 1.0), mat, Role::Active);
    }
    let reference = if (t_end - 0.038).abs() < 1e-12 && gamma == 1.4 {
        Reference::Table { t: 0.038, solution: woodward_colella_reference() }
    } else {
        Reference::None
    };
    Ok(Scene {
        kind: SceneKind::WoodwardColella,
        setup: Setup::planar(p, materials, Boundaries { left: End::wall(0.0), right: End::wall(1.0) }),
        t_end,
        window: (0.0, 1.0),
        reference,
        charge_material: None,
        charge_energy: None,
        ambient_pressure: 0.01,
        blast: None,
        probes: Vec::new(),
        layout: None,
    })
}

/// Upstream pressure of the `noh` scene (the problem is posed for cold gas, p0 = 0).
pub const NOH_P0: f64 = 1e-6;

/// Noh: gas (ρ0 = 1, u = −1, p0 = [`NOH_P0`]) on x > 0 against a wall at x = 0 (planar), or
/// on r > 0 streaming into the axis or centre (cylindrical, spherical: shells of equal width
/// dr = 1/n, each of mass ρ0 times its volume). Gas that starts at X meets the shock (at t/3
/// for γ = 5/3) at t = X/(1 + D), so by t_end the particles with X ≤ (1 + D) t_end have been
/// shocked; the active range covers that plus the margin of the tube scenes (10 % of it, three
/// kernel supports, three diffusion lengths sqrt(c h t_end) with the post-shock c), followed
/// by two supports of frozen upstream gas (in radial geometry its density lags the
/// convergence, which only matters at the free end, where p ≈ 0).
fn noh(n: usize, gamma: f64, t_end: f64, eta: f64, geometry: Geometry) -> Result<Scene> {
    let noh = Noh { gamma, rho0: 1.0, speed: 1.0, p0: NOH_P0, wall: 0.0, geometry };
    let dx = 1.0 / n as f64;
    let travel = (1.0 + noh.shock_speed()) * t_end;
    let post = noh.post_shock();
    let c_post = (gamma * post.p / post.rho).sqrt();
    let margin = 0.1 * travel + 3.0 * SUPPORT * eta * dx + 3.0 * (c_post * eta * dx * t_end).sqrt();
    let n_act = ((travel + margin) / dx).ceil();
    let n_buf = (2.0 * SUPPORT * eta).ceil();
    if !(n_act + n_buf <= MAX_PARTICLES as f64) {
        return Err(too_many_for(n, n_act + n_buf, t_end));
    }
    let (n_act, n_buf) = (n_act as usize, n_buf as usize);
    let up = noh.upstream();
    let materials = vec![Material::ideal("gas", gamma)];
    let mut p = Particles::<1>::default();
    for k in 0..n_act + n_buf {
        let role = if k >= n_act { Role::Frozen } else { Role::Active };
        let m = match geometry {
            Geometry::Planar => noh.rho0 * dx,
            _ => noh.rho0 * geometry.shell_volume(k as f64 * dx, (k + 1) as f64 * dx),
        };
        p.push(SVector::from([(k as f64 + 0.5) * dx]), SVector::from([up.u]), m, up.rho, up.eps, 0, role);
    }
    Ok(Scene {
        kind: SceneKind::Noh,
        setup: Setup { geometry, ..Setup::planar(p, materials, Boundaries { left: End::wall(0.0), right: End::Free }) },
        t_end,
        // Radial: the shocked core and the converging gas just ahead of the shock, up to 1.2
        // shock radii (the active gas ends beyond 1.4 shock radii at t_end, where the frozen
        // buffer's density lags the convergence); planar: the unit interval.
        window: if geometry == Geometry::Planar { (0.0, 1.0) } else { (0.0, 1.2 * noh.shock_position(t_end)) },
        reference: Reference::Noh(noh),
        charge_material: None,
        charge_energy: None,
        ambient_pressure: noh.p0,
        blast: None,
        probes: Vec::new(),
        layout: None,
    })
}

/// The Riemann problem in cylindrical or spherical symmetry (Toro 2009, §17.1: the
/// explosion test is (1, 0, 1) inside r = 0.4 and (0.125, 0, 0.1) outside at t = 0.25): the
/// gas at rest, `left` for r < `x0` and `right` beyond, a wall at the centre. Both states must
/// be at rest (a flow through the centre is singular, and an outer state in motion would need
/// an inflow boundary). Shells of equal width 1/N (masses ρ × shell volume; the tubes'
/// layouts do not apply), two materials so that the contact is tracked. The active shells
/// reach beyond the fastest outgoing wave of the planar problem by 25 % of its travel plus
/// the tubes' other margins, then two kernel supports of frozen gas and a free end. (An
/// outgoing shock weakens as it spreads, so it is slower than the planar one; but the shock
/// that an implosion reflects from the centre runs into gas already set moving and could,
/// given a long enough t_end, overtake the leading wave; the 25 % is a margin, not a bound.) Scored along r over [0, x0 + 0.5] (the radial analogue of the tubes' unit window
/// around x0), clipped to the active range. Reference: [`RadialReference`], fine-grid
/// MUSCL-Hancock on the active range.
#[allow(clippy::too_many_arguments)]
fn radial_riemann(
    l: [f64; 3],
    r: [f64; 3],
    x0: f64,
    gamma: f64,
    t_end: f64,
    n: usize,
    eta: f64,
    geometry: Geometry,
    layout: Option<Layout>,
) -> Result<Scene> {
    if let Some(lay) = layout {
        return Err(SolverError::invalid(
            "layout",
            lay.name(),
            format!("unset for riemann in {} geometry (its shells have equal widths 1/N)", geometry.name()),
        ));
    }
    for (name, w) in [("left", l), ("right", r)] {
        if w[1] != 0.0 {
            return Err(SolverError::invalid(
                format!("{name}.velocity"),
                crate::error::shown(w[1]),
                format!("0 for riemann in {} geometry (both states at rest)", geometry.name()),
            ));
        }
    }
    if !(x0.is_finite() && x0 > 0.0 && x0 <= 1e6) {
        return Err(SolverError::invalid(
            "diaphragm_position",
            crate::error::shown(x0),
            format!("a radius 0 < x0 <= 1e6 for riemann in {} geometry", geometry.name()),
        ));
    }
    if !(t_end.is_finite() && t_end > 0.0) {
        return Err(SolverError::invalid("t_end", t_end, "> 0"));
    }
    let left = GasSide { rho: l[0], u: 0.0, p: l[2], gamma };
    let right = GasSide { rho: r[0], u: 0.0, p: r[2], gamma };
    let (_, smax) = ExactRiemann::new(left, right, x0).extreme_wave_speeds();
    let dx = 1.0 / n as f64;
    let travel = (smax * t_end).max(0.0);
    let diff = (right.sound_speed().max(left.sound_speed()) * eta * dx * t_end).sqrt();
    let margin = 0.25 * travel + 3.0 * SUPPORT * eta * dx + 3.0 * diff;
    let n_act = ((x0 + travel + margin) / dx).ceil();
    let n_buf = (2.0 * SUPPORT * eta).ceil();
    if !(n_act + n_buf <= MAX_PARTICLES as f64) {
        return Err(too_many_for_waves(n, n_act + n_buf, t_end, smax));
    }
    let (n_act, n_buf) = (n_act as usize, n_buf as usize);
    let r_act = n_act as f64 * dx;
    let materials = vec![Material::ideal("left", gamma), Material::ideal("right", gamma)];
    let mut p = Particles::<1>::default();
    let eps = |w: [f64; 3]| w[2] / ((gamma - 1.0) * w[0]);
    for k in 0..n_act + n_buf {
        let role = if k >= n_act { Role::Frozen } else { Role::Active };
        let (a, b) = (k as f64 * dx, (k + 1) as f64 * dx);
        // A shell straddling x0 takes the side of its centre (x0 on a face when N x0 is whole).
        let (w, mat) = if 0.5 * (a + b) < x0 { (l, 0) } else { (r, 1) };
        p.push(SVector::from([0.5 * (a + b)]), SVector::from([0.0]), w[0] * geometry.shell_volume(a, b), w[0], eps(w), mat, role);
    }
    let reference = RadialReference {
        geometry,
        left: l,
        right: r,
        x0,
        gamma,
        t: t_end,
        r_max: r_act,
        cells_per_unit: RadialReference::cells_for(n),
        solution: std::sync::OnceLock::new(),
    };
    Ok(Scene {
        kind: SceneKind::Riemann,
        setup: Setup { geometry, ..Setup::planar(p, materials, Boundaries { left: End::wall(0.0), right: End::Free }) },
        t_end,
        window: (0.0, (x0 + 0.5).min(r_act)),
        reference: Reference::Radial(Arc::new(reference)),
        charge_material: None,
        charge_energy: None,
        ambient_pressure: r[2],
        blast: None,
        probes: Vec::new(),
        layout: None,
    })
}

fn charge(n: usize, gamma: f64, c: &ChargeSpec, t_end: f64) -> Result<Scene> {
    ambient_density(c.ambient_density)?;
    within("ambient.pressure", c.ambient_pressure, STATE_LIMIT, "Pa")?;
    if !(c.tube_length.is_finite() && c.tube_length > 0.0 && c.tube_length * n as f64 <= MAX_PARTICLES as f64) {
        return Err(SolverError::invalid(
            "tube.length",
            crate::error::shown(c.tube_length),
            format!("> 0 and at most {MAX_PARTICLES} / particles = {:e} m (particles = {n} per metre)", MAX_PARTICLES as f64 / n as f64),
        ));
    }
    let dx = 1.0 / n as f64;
    let n_charge = (c.width / dx).round();
    if !(c.width.is_finite() && c.width > 0.0 && c.width < c.tube_length) || n_charge < 2.0 {
        return Err(SolverError::invalid(
            "charge.width",
            c.width,
            format!("0 < width < tube.length = {} and at least 2 particles wide (>= {:.3e} m at particles = {n})", c.tube_length, 2.0 * dx),
        ));
    }
    // At most MAX_PARTICLES: tube.length × particles is (checked above).
    let total = (c.tube_length / dx).round();
    let (n_charge, total) = (n_charge as usize, total as usize);
    // Equal spacing; the charge is exactly n_charge particles, the rest ambient.
    let dx = c.tube_length / total as f64;
    let m = c.ambient_density * dx;
    let eps = c.ambient_pressure / ((gamma - 1.0) * c.ambient_density);
    let materials = vec![Material::ideal("ambient", gamma), Material::ideal("charge", gamma)];
    let mut p = Particles::<1>::default();
    for k in 0..total {
        let mat = if k < n_charge { 1 } else { 0 };
        p.push(SVector::from([(k as f64 + 0.5) * dx]), SVector::from([0.0]), m, c.ambient_density, eps, mat, Role::Active);
    }
    Ok(Scene {
        kind: SceneKind::Charge,
        setup: Setup::planar(p, materials, Boundaries { left: End::wall(0.0), right: End::wall(c.tube_length) }),
        t_end,
        window: (0.0, c.tube_length),
        reference: Reference::None,
        charge_material: Some(1),
        charge_energy: None,
        ambient_pressure: c.ambient_pressure,
        blast: None,
        probes: Vec::new(),
        layout: None,
    })
}

/// Default piston velocity of the `piston` scene (into the gas: a shock).
pub const DEFAULT_PISTON_VELOCITY: f64 = 1.0;
/// Largest |V| of the `piston` scene (dimensionless; c0 = sqrt(γ) ≈ 1.18 for γ = 1.4).
pub const MAX_PISTON_SPEED: f64 = 1000.0;
/// Where the leading wave of the `piston` scene is at the default end time.
pub const PISTON_TRAVEL: f64 = 0.8;

/// The piston problem ([`Piston`]): gas (ρ0, u, p0) = (1, 0, 1) at rest on [0, L] between the
/// piston, the left wall, which starts at x = 0 with velocity V, and a wall at rest at L.
/// Equal spacing 1/N (m = 1/N). The default end time puts the leading wave (the shock, or
/// the fan head c0) at x = [`PISTON_TRAVEL`]; L covers that travel plus the margin of the tube
/// scenes (10 % of it, three kernel supports and three diffusion lengths sqrt(c h t_end), c
/// the larger of c0 and the star sound speed), so that no wave reaches the right wall by
/// t_end. The L1 window is [max(min(0, V t_end), −2 c0 t_end/(γ − 1)), max(1, 1.1 × travel)]
/// (independent of N): it starts at the piston, or, when the piston outruns the gas (a vacuum
/// gap, V ≤ −2 c0/(γ − 1)), at the gas's edge, so that the empty gap does not dilute the norm
/// and every V past the gap scores the same gas alike.
fn piston(n: usize, gamma: f64, v: f64, t_end: Option<f64>, eta: f64) -> Result<Scene> {
    if !(v.is_finite() && v.abs() <= MAX_PISTON_SPEED) {
        return Err(SolverError::invalid("piston_velocity", v, format!("finite, -{MAX_PISTON_SPEED} <= V <= {MAX_PISTON_SPEED}")));
    }
    let exact = Piston::new(gamma, 1.0, 1.0, v);
    let c0 = exact.sound_speed();
    let lead = exact.leading_speed().max(c0);
    let t_end = t_end.unwrap_or(PISTON_TRAVEL / lead);
    let dx = 1.0 / n as f64;
    let travel = lead * t_end;
    let c_max = exact.star().map_or(c0, |s| (gamma * s.p / s.rho).sqrt().max(c0));
    let margin = 0.1 * travel + 3.0 * SUPPORT * eta * dx + 3.0 * (c_max * eta * dx * t_end).sqrt();
    let total = ((travel + margin) / dx).ceil();
    if !(total <= MAX_PARTICLES as f64) {
        return Err(too_many_for(n, total, t_end));
    }
    let total = total as usize;
    let rest = exact.at_rest();
    let materials = vec![Material::ideal("gas", gamma)];
    let mut p = Particles::<1>::default();
    for k in 0..total {
        p.push(SVector::from([(k as f64 + 0.5) * dx]), SVector::from([0.0]), dx * rest.rho, rest.rho, rest.eps, 0, Role::Active);
    }
    let left = End::Wall { position: 0.0, velocity: v };
    Ok(Scene {
        kind: SceneKind::Piston,
        setup: Setup::planar(p, materials, Boundaries { left, right: End::wall(total as f64 * dx) }),
        t_end,
        window: ((v * t_end).min(0.0).max(-2.0 * c0 / (gamma - 1.0) * t_end), (1.1 * travel).max(1.0)),
        reference: Reference::Piston(exact),
        charge_material: None,
        charge_energy: None,
        ambient_pressure: rest.p,
        blast: None,
        probes: Vec::new(),
        layout: None,
    })
}
