//! Time integration: [`Simulation`] owns the particles and advances them with the first-order
//! update of SY13 Eq. 11 (row by row, see the crate docs), with CFL-limited substeps that land
//! exactly on a requested time ([`Simulation::advance_to`]).
//!
//! It also keeps the conservation ledger: the totals of mass, momentum and total energy of the
//! active particles at the start, plus everything that entered through boundaries (wall force
//! and work, buffer fluxes) and through energy deposition, so that the drifts it reports are
//! pure round-off.

use crate::boundary::{Boundaries, End, Side};
use crate::config::SchemeConfig;
use crate::eos::Material;
use crate::error::{Result, SolverError};
use crate::geometry::Geometry;
use crate::kernel::SUPPORT;
use crate::particles::{Particles, Role};
use crate::scheme::{Advance, Evaluated, Heat, StepInput, Work};
use crate::state::Primitive;
use crate::team::{PAR_MIN, Team, with_team};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Initial data of a simulation: particles, materials and boundaries.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Setup {
    /// The particles (sorted by x).
    pub particles: Particles<1>,
    /// Material table indexed by `particles.material`.
    pub materials: Vec<Material>,
    /// The two ends.
    pub boundaries: Boundaries,
    /// Start time.
    pub time: f64,
    /// Symmetry: planar slabs, cylindrical rings or spherical shells (x is then the radius
    /// and the left end must be a wall at rest at r = 0, the centre).
    #[serde(default)]
    pub geometry: Geometry,
    /// Leave the undisturbed gas ahead of the outgoing waves out of the computation.
    #[serde(default)]
    pub active_front: Option<ActiveFront>,
    /// Merge shells that have become much thinner than the resolution asked for.
    #[serde(default)]
    pub merge: Option<MergeRule>,
    /// Energy released into one material over a time window (the `free_air` charge's
    /// afterburning option).
    #[serde(default)]
    pub afterburn: Option<Afterburn>,
    /// Detonate one material's particles from the centre instead of releasing them at rest
    /// (the `free_air` TNT charge's programmed-burn option).
    #[serde(default)]
    pub burn: Option<ProgrammedBurn>,
}

/// A programmed burn of a high explosive (Wilkins' lighting-time and volume burn, the burn of
/// the JWL charges of hydrocodes): the explosive's particles (material `material`, laid out
/// from the centre r = 0, the centre plane or axis, outward, uniform at ρ0 at the start) hold
/// their detonation energy from the start as internal energy, and their pressure is
/// F p_EOS(ρ, ε) with the burn fraction
///
/// ```text
///   F = clamp(max((t − t_l) D / (w Δr0), (1 − V) / (1 − V_CJ)), 0, 1),
///   t_l = t_i + r0 / D,   V = ρ0 / ρ,   V_CJ = 1 − p_CJ / (ρ0 D²),   w = BURN_WIDTH = 1.5,
/// ```
///
/// r0 and Δr0 the initial centre radius and thickness of the particle (from its mass
/// coordinate: the explosive's mass inside it over ρ0), t_i the ignition time: the
/// detonation front runs out from the centre at D and spreads over 1.5 initial shells, and
/// an explosive compressed ahead of it burns with its compression (F = 1 at the CJ volume).
/// Its sound speed stays c_EOS (the unburnt explosive answers a compression with the
/// products' impedance, like the solid it is, rather than as a gas without pressure, which
/// the ambient air would squeeze), and F never falls once reached. Energy is
/// conserved as without the burn (the energy is there from the start; the burn only decides
/// when it does work). Once every particle has F = 1 the run proceeds as an ordinary JWL
/// run, bitwise. While the burn goes on, the step is at most CFL · Δr0,min / D.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProgrammedBurn {
    /// The explosive's material.
    pub material: u16,
    /// Detonation velocity D (m/s).
    pub detonation_velocity: f64,
    /// Density ρ0 of the unreacted explosive (kg/m³).
    pub rho0: f64,
    /// Chapman-Jouguet pressure p_CJ (Pa).
    pub cj_pressure: f64,
    /// Ignition time t_i at the centre (s).
    pub ignition: f64,
}

/// Substeps between two checks of the step budget ([`Simulation::set_step_budget`]).
pub const BUDGET_CHECK: u64 = 100;
/// The step budget of the command line's and the FMU's runs unless set (`--max-steps`,
/// `max_steps`): some 300 times the steps of the longest default run (planar free_air,
/// about 3e5).
pub const DEFAULT_MAX_STEPS: u64 = 100_000_000;

/// Width of the programmed burn's lighting front in initial shells ([`ProgrammedBurn`]).
pub const BURN_WIDTH: f64 = 1.5;

impl ProgrammedBurn {
    /// Relative volume of the Chapman-Jouguet state, V_CJ = 1 − p_CJ/(ρ0 D²).
    pub fn cj_volume(&self) -> f64 {
        1.0 - self.cj_pressure / (self.rho0 * self.detonation_velocity * self.detonation_velocity)
    }

    fn validate(&self, materials: usize) -> Result<()> {
        let bad = |what: &str, v: f64, range: &str| Err(SolverError::invalid(format!("programmed burn {what}"), v, range.to_string()));
        if self.material as usize >= materials {
            return Err(SolverError::invalid("programmed burn material", self.material, format!("< {materials}")));
        }
        if !(self.detonation_velocity > 0.0 && self.detonation_velocity.is_finite()) {
            return bad("detonation velocity", self.detonation_velocity, "> 0 and finite (m/s)");
        }
        if !(self.rho0 > 0.0 && self.rho0.is_finite()) {
            return bad("density", self.rho0, "> 0 and finite (kg/m3)");
        }
        let v = self.cj_volume();
        if !(self.cj_pressure > 0.0 && v > 0.0 && v < 1.0) {
            return bad("CJ pressure", self.cj_pressure, "> 0 and below rho0 D^2");
        }
        if !self.ignition.is_finite() {
            return bad("ignition time", self.ignition, "finite (s)");
        }
        Ok(())
    }

    /// Per explosive particle (in order from the centre): its lighting time t_l, its initial
    /// thickness Δr0 (from the mass coordinate, as laid out at ρ0).
    fn lighting<'a>(&'a self, p: &'a Particles<1>, geometry: Geometry) -> impl Iterator<Item = (usize, f64, f64)> + 'a {
        let (mut w, mut r_in) = (0.0, 0.0);
        (0..p.len()).filter(move |&i| p.material[i] == self.material).map(move |i| {
            w += p.m[i] / self.rho0;
            let r_out = geometry.outer_radius(0.0, w);
            let (r0, dr) = (0.5 * (r_in + r_out), r_out - r_in);
            r_in = r_out;
            (i, self.ignition + r0 / self.detonation_velocity, dr)
        })
    }
}

/// Energy released into the particles of one material at a constant rate over a time
/// window: a stand-in for the afterburning of detonation products in air, as the linear
/// afterburn option of the JWL products in LS-DYNA and Radioss.
///
/// Over [`start`, `end`] the material's active particles receive the power
/// P = `energy` / (`end` − `start`) as internal energy, in proportion to their masses. A step
/// that straddles an end of the window receives P times the part of it inside the window, so
/// the energy released is `energy` whatever the steps; it is booked like heating (the run's
/// `deposited_energy`), and the energy drift stays at round-off.
///
/// [`start`]: Afterburn::start
/// [`end`]: Afterburn::end
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Afterburn {
    /// Material that receives the energy.
    pub material: u16,
    /// Energy released over the window (J spherical, J/m cylindrical, J/m² planar).
    pub energy: f64,
    /// Start of the window (s).
    pub start: f64,
    /// End of the window (s), > `start`.
    pub end: f64,
}

impl Afterburn {
    /// The release rate `energy` / (`end` − `start`).
    pub fn power(&self) -> f64 {
        self.energy / (self.end - self.start)
    }
}

/// Merging of over-thin shells.
///
/// In a radial blast the air next to the charge is swept outwards into a layer at the
/// contact: a shell that started at radius r0 with thickness ℓ0 is ℓ0 (r0/r)² (ρ0/ρ) thick at
/// radius r (spherical), a hundredth of its start at ten charge radii, and it then sets the
/// time step. Every [`MergeRule::EVERY`] steps, two neighbouring active particles of the same
/// material whose thicknesses add up to less than `fraction` × the target spacing
/// Δ(r) = max(dr0, growth · r) are merged into one: masses, volumes, momenta and total
/// energies add (so mass, momentum and total energy are conserved to round-off; the kinetic
/// energy of their relative motion becomes internal energy), and the new particle is the
/// shell from the inner face of the first to the outer face of the second. Counted in
/// [`Stats::merges`].
///
/// Gas that has expanded far below the ambient density (both shells below `hot_density`:
/// the fireball of shock-heated air and products behind the contact, which the blast wave
/// has left) is merged up to `hot_fraction` × the target: its thin, hot shells would
/// otherwise set the time step of the whole run long after the blast has left them, while
/// the blast outside, whose density stays above the ambient one in the positive phase and
/// near it in the negative phase, keeps the ordinary `fraction`.
///
/// Behind the blast (`trail` > 0), the resolution follows the blast: with R_f the radius the
/// blast has reached (the active front's live end less its margin of undisturbed particles:
/// the last disturbed one, so that the rule never coarsens the pristine gas ahead of the
/// shock), a
/// shell at r < `trail` · R_f takes the target of the radius `trail` · R_f,
/// Δ = max(dr0, growth · trail · R_f), and the fraction `trail_fraction`. The shells there
/// were made for the blast when it passed them; at rest now, at most small waves cross them,
/// and kept thin they would set the step of the whole run (the step is the smallest
/// thickness over the sound speed): merged, the step grows with the blast's radius, and the
/// number of steps to a radius R grows like ln R instead of like R. Only gas at rest in the
/// ambient pressure merges by this rule ([`MergeRule::QUIET`]; it needs the active front's
/// ambient state), and gas hotter than the ambient to a threshold widened by c / c_a (at
/// most [`MergeRule::MAX_SPEED_RATIO`]): the fireball's hot gas then does not hold the
/// step below the blast's own.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MergeRule {
    /// Target spacing near the centre.
    pub dr0: f64,
    /// Target spacing relative to the radius far out (Δ = growth · r).
    pub growth: f64,
    /// Merge when the two thicknesses add up to less than this fraction of the target.
    pub fraction: f64,
    /// Density below which a shell counts as expanded (0: never).
    #[serde(default)]
    pub hot_density: f64,
    /// The fraction for two expanded shells.
    #[serde(default)]
    pub hot_fraction: f64,
    /// Radius behind which the gas counts as left by the blast, as a fraction of the live
    /// end's radius (0: never).
    #[serde(default)]
    pub trail: f64,
    /// The fraction for two shells left by the blast.
    #[serde(default)]
    pub trail_fraction: f64,
}

impl MergeRule {
    /// Steps between two merge passes.
    pub const EVERY: u64 = 8;
    /// Relative tolerance of "at rest" for the trail rule: only two neighbours that both
    /// move slower than QUIET c_a and whose pressures are within QUIET p_a of the ambient
    /// merge by it (gas still moving, or crossed by the fireball's secondary shock, waits).
    pub const QUIET: f64 = 0.05;
    /// Largest factor by which the trail rule widens the threshold of hot gas (c / c_a).
    pub const MAX_SPEED_RATIO: f64 = 4.0;
    /// The target spacing at radius r.
    pub fn target(&self, r: f64) -> f64 {
        self.dr0.max(self.growth * r)
    }
    /// The fraction of the target below which shells of densities `rho_a` and `rho_b` merge.
    pub fn fraction_for(&self, rho_a: f64, rho_b: f64) -> f64 {
        if rho_a < self.hot_density && rho_b < self.hot_density { self.hot_fraction.max(self.fraction) } else { self.fraction }
    }
    /// The thickness below which two neighbours (the inner at radius `r`, densities `rho_a`
    /// and `rho_b`) merge while the live end is at radius `r_front`.
    pub fn threshold(&self, r: f64, rho_a: f64, rho_b: f64, r_front: f64) -> f64 {
        let behind = self.trail * r_front;
        let f = self.fraction_for(rho_a, rho_b);
        if r < behind { self.target(behind) * f.max(self.trail_fraction) } else { self.target(r) * f }
    }
}

impl Setup {
    /// A planar setup at t = 0 without an active front or merging (the shock tubes).
    pub fn planar(particles: Particles<1>, materials: Vec<Material>, boundaries: Boundaries) -> Self {
        Setup {
            particles,
            materials,
            boundaries,
            time: 0.0,
            geometry: Geometry::Planar,
            active_front: None,
            merge: None,
            afterburn: None,
            burn: None,
        }
    }
}

/// The part of a scene that the waves have not reached is not computed.
///
/// The particles right of the *live end* L are dormant: not loaded, not updated. The last
/// `buffer` live particles are frozen (a far field for the kernel sums of the others, like
/// the buffers of a free end) and the `margin` particles before them are computed although
/// still undisturbed. Before every step, the last disturbed particle d (its ρ, u or ε differ
/// from `ambient` by more than `tolerance`, relative, u against the ambient sound speed) is
/// found by scanning down from L, and L grows to d + 1 + margin + buffer. A disturbance
/// crosses at most one kernel support (2.6 particles at η = 1.3) per step, so a margin of a
/// few supports keeps the dormant gas exactly what it would have been, up to the round-off
/// noise that `tolerance` admits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ActiveFront {
    /// The undisturbed state (u must be 0: dormant particles do not move).
    pub ambient: Primitive,
    /// Ambient sound speed (scale of the velocity test).
    pub ambient_sound_speed: f64,
    /// Relative tolerance of "undisturbed".
    pub tolerance: f64,
    /// Undisturbed particles computed ahead of the last disturbed one.
    pub margin: usize,
    /// Frozen particles at the live end.
    pub buffer: usize,
}

impl ActiveFront {
    /// Defaults for `ambient`: tolerance 1e-9, margin 16, buffer 6 particles.
    pub fn new(ambient: Primitive, ambient_sound_speed: f64) -> Self {
        ActiveFront { ambient, ambient_sound_speed, tolerance: 1e-9, margin: 16, buffer: 6 }
    }

    fn disturbed(&self, p: &Particles<1>, i: usize) -> bool {
        let a = &self.ambient;
        let eps = p.eps(i);
        let tol = self.tolerance;
        (p.rho[i] - a.rho).abs() > tol * a.rho
            || p.u[i][0].abs() > tol * self.ambient_sound_speed
            || (eps - a.eps).abs() > tol * a.eps.abs().max(f64::MIN_POSITIVE)
    }
}

/// Totals of the conserved quantities over the active particles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Totals {
    /// Σ m_i.
    pub mass: f64,
    /// Σ m_i u_i.
    pub momentum: f64,
    /// Σ m_i E_i.
    pub energy: f64,
    /// Σ v_i.
    pub volume: f64,
}

/// Relative drifts of the conserved quantities, after booking boundary fluxes and sources.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Drift {
    /// (M − M0)/M0.
    pub mass: f64,
    /// (P − P0 − P_boundary) / Σ m_i sqrt(2 |E_i|).
    pub momentum: f64,
    /// (E − E0 − E_boundary − E_deposited) / max(|E|, |E0 + E_deposited|).
    pub energy: f64,
}

/// Counters of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Stats {
    /// Time steps taken.
    pub steps: u64,
    /// Pair interactions whose p* was clipped at 0 (cumulative).
    pub clipped_pairs: u64,
    /// Pair interactions of order 2 whose reconstructed states were not physical and fell
    /// back to first order (cumulative).
    #[serde(default)]
    pub limited_pairs: u64,
    /// Particle pressures floored at 0 because ε < 0 (cumulative).
    pub pressure_floors: u64,
    /// Times the particle order changed and was re-sorted.
    pub resorts: u64,
    /// The first step's stable Δt (reference for collapse detection).
    pub dt_first: f64,
    /// The last step's Δt.
    pub dt_last: f64,
    /// Pairs of thin particles merged ([`MergeRule`]).
    #[serde(default)]
    pub merges: u64,
    /// Σ over steps of the particles computed (live, not frozen); equals steps × active
    /// particles without an active front.
    #[serde(default)]
    pub particle_steps: u64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
struct Ledger {
    initial: Totals,
    boundary_momentum: f64,
    boundary_energy: f64,
    deposited: f64,
    /// The boundary fluxes by end (left, right), summed over the steps.
    #[serde(default)]
    ends: [EndFlux; 2],
    /// The boundary fluxes by end of the last step.
    #[serde(default)]
    last: [EndFlux; 2],
}

/// Momentum and total energy (per unit area in planar 1D) that entered the active gas through
/// one end of the domain: the wall's force and work, or the pull of the frozen gas.
///
/// A boundary particle i (one with a ghost or frozen partner) books its part to the left end
/// if 2i < live, else to the right end: the two ends' partners never reach the same particle
/// while the live particles span more than two kernel supports.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct EndFlux {
    /// Momentum ∫ F dt (for a wall: ±∫ p_wall dt, + at the left end).
    pub momentum: f64,
    /// Total energy ∫ F u_wall dt (a wall's work on the gas).
    pub energy: f64,
}

/// Continuous energy source: `power` (energy per unit time, per unit area in planar 1D)
/// spread over the particles of `material` in proportion to their mass.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Heating {
    /// Material that receives the energy.
    pub material: u16,
    /// Power.
    pub power: f64,
}

/// What one [`Simulation::step`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInfo {
    /// Step taken.
    pub dt: f64,
    /// Largest stable step of the criteria.
    pub dt_stable: f64,
    /// The criterion that set `dt_stable` ("cfl", "volume", "dissipation").
    pub limit: &'static str,
    /// The particle that set it (its index in [`Simulation::particles`] before the step).
    pub particle: usize,
}

/// The load of the gas on one end of the particles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct WallLoad {
    /// Pressure on the wall over the last step: the face pressure p* of the Riemann problem
    /// between the particle next to the wall and its mirror, which the momentum and energy
    /// updates of that step applied (the face form); in the pair form the momentum the
    /// wall's ghost pairs gave the gas over the step per unit wall area; for a right wall
    /// the active front has not reached, the pressure of the dormant particle next to it.
    /// 0 at a free end or before the first step.
    pub pressure: f64,
    /// Work of the gas on the wall per unit wall area, W = Σ p* u_w dt with u_w the wall's
    /// velocity away from the gas (J/m²; an ideal wall at rest does none).
    pub work: f64,
    /// Time integral of `pressure` since the start, I = Σ p* dt (Pa·s): the mean pressure
    /// over an interval is the difference of I at its ends over its length.
    #[serde(default)]
    pub impulse: f64,
}

/// Summary of an [`Simulation::advance_to`] call.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AdvanceReport {
    /// Substeps taken.
    pub substeps: u64,
    /// Smallest and largest substep.
    pub dt_min: f64,
    /// Largest substep.
    pub dt_max: f64,
}

/// Serde of an `f64` that may be ±∞ or NaN (the burn's sentinels −∞ and +∞ when there is no
/// burn): a human-readable format (JSON, which has no infinities) writes a non-finite value as
/// the string "inf", "-inf" or "NaN"; a binary one (postcard: the FMU's states) writes the
/// f64 as it is.
mod nonfinite {
    use serde::de::Error;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        if s.is_human_readable() && !x.is_finite() {
            s.serialize_str(if x.is_nan() {
                "NaN"
            } else if *x > 0.0 {
                "inf"
            } else {
                "-inf"
            })
        } else {
            s.serialize_f64(*x)
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        if !d.is_human_readable() {
            return f64::deserialize(d);
        }
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Num {
            Finite(f64),
            Text(String),
        }
        match Num::deserialize(d)? {
            Num::Finite(x) => Ok(x),
            Num::Text(t) => match t.as_str() {
                "inf" => Ok(f64::INFINITY),
                "-inf" => Ok(f64::NEG_INFINITY),
                "NaN" => Ok(f64::NAN),
                other => Err(D::Error::custom(format!("{other:?} is not a number, \"inf\", \"-inf\" or \"NaN\""))),
            },
        }
    }
}

/// A running 1D simulation: the particles, their materials and boundaries, the scheme, the
/// time, the statistics and the conservation ledger. [`Simulation::advance_to`] and
/// [`Simulation::step`] advance it; it is `Clone` (a trial step on a copy) and serde
/// `Serialize`/`Deserialize` (binary formats and JSON; continuing a restored copy gives the
/// same bits; a JSON reader must parse floats exactly, e.g. serde_json with its
/// `float_roundtrip` feature, without which the last bit of some numbers changes). Not
/// serialised: the thread pool ([`Simulation::set_thread_pool`]) and the step budget
/// ([`Simulation::set_step_budget`]), which a restored copy must be given again. A
/// deserialised simulation is checked as [`Simulation::new`] checks its setup (lengths,
/// finite values, materials, configuration, particle order, walls outside the particles):
/// an edited file that fails is refused with the field it got wrong.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(remote = "Self")]
pub struct Simulation {
    particles: Particles<1>,
    materials: Vec<Material>,
    boundaries: Boundaries,
    config: SchemeConfig,
    time: f64,
    stats: Stats,
    ledger: Ledger,
    heating: Option<Heating>,
    #[serde(default)]
    afterburn: Option<Afterburn>,
    #[serde(default)]
    burn: Option<ProgrammedBurn>,
    /// While the burn goes on: the time every explosive particle is lit through (F = 1 from
    /// the lighting alone) and the thinnest explosive shell Δr0 (bounds the step).
    #[serde(default, with = "nonfinite")]
    burn_end: f64,
    #[serde(default, with = "nonfinite")]
    burn_dr_min: f64,
    /// The burn fraction F of every particle at the current time and state while the burn
    /// goes on (1 for the other materials); empty once it is over.
    #[serde(default)]
    burn_frac: Vec<f64>,
    /// Largest smoothing length of the current state (bounds the interpolation scan).
    h_max: f64,
    geometry: Geometry,
    active_front: Option<ActiveFront>,
    merge: Option<MergeRule>,
    /// Live end: particles 0..live are computed (all of them without an active front).
    live: usize,
    /// The load on the two ends (left, right) by the gas.
    #[serde(default)]
    walls: [WallLoad; 2],
    /// Largest number of steps a run may take ([`Simulation::set_step_budget`]; `None`: no
    /// limit). Configuration of the caller, not state.
    #[serde(skip)]
    step_budget: Option<u64>,
    /// Suffix maxima of h over the particles (kept for the dormant ones), rebuilt on demand.
    #[serde(skip)]
    h_suffix: Vec<f64>,
    #[serde(skip)]
    work: Work,
    #[serde(skip)]
    pool: Option<Arc<rayon::ThreadPool>>,
}

impl Serialize for Simulation {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        Simulation::serialize(self, s)
    }
}

impl<'de> Deserialize<'de> for Simulation {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let mut sim = Simulation::deserialize(d)?;
        sim.check_restored().map_err(serde::de::Error::custom)?;
        // h_max bounds the neighbour scan: never below the state's largest smoothing length
        // (a saved file has exactly that, and keeps its bits; an edited one may not).
        if !(sim.h_max >= sim.largest_smoothing_length()) {
            sim.update_h_max();
        }
        Ok(sim)
    }
}

impl PartialEq for Simulation {
    fn eq(&self, o: &Self) -> bool {
        self.particles == o.particles
            && self.materials == o.materials
            && self.boundaries == o.boundaries
            && self.config == o.config
            && self.time.to_bits() == o.time.to_bits()
            && self.stats == o.stats
            && self.ledger == o.ledger
            && self.heating == o.heating
            && self.afterburn == o.afterburn
            && self.burn == o.burn
            && self.burn_frac.iter().map(|f| f.to_bits()).eq(o.burn_frac.iter().map(|f| f.to_bits()))
            && self.geometry == o.geometry
            && self.active_front == o.active_front
            && self.merge == o.merge
            && self.live == o.live
            && self.walls == o.walls
    }
}

/// The parts of a simulation that [`Simulation::new`] checks, and a deserialised simulation
/// again (a hand-edited JSON file must not reach the scheme unchecked).
#[derive(Clone, Copy)]
struct Parts<'a> {
    particles: &'a Particles<1>,
    materials: &'a [Material],
    boundaries: &'a Boundaries,
    config: &'a SchemeConfig,
    time: f64,
    geometry: Geometry,
    active_front: &'a Option<ActiveFront>,
    merge: &'a Option<MergeRule>,
    afterburn: &'a Option<Afterburn>,
    burn: &'a Option<ProgrammedBurn>,
}

impl Parts<'_> {
    /// The configuration, the materials and every particle's data, in any order.
    fn check(&self) -> Result<()> {
        let Parts { particles, materials, boundaries, config, time, geometry, active_front, merge, afterburn, burn } = *self;
        config.validate()?;
        if let Some(b) = burn {
            b.validate(materials.len())?;
        }
        if let Some(a) = afterburn {
            if a.material as usize >= materials.len() {
                return Err(SolverError::invalid("afterburn material", a.material, format!("< {}", materials.len())));
            }
            if !(a.energy >= 0.0 && a.energy.is_finite()) {
                return Err(SolverError::invalid("afterburn energy", a.energy, ">= 0 and finite"));
            }
            if !(a.start.is_finite() && a.end.is_finite() && a.end > a.start) {
                return Err(SolverError::invalid("afterburn window", format!("[{}, {}]", a.start, a.end), "finite, with end > start"));
            }
        }
        if let Some(r) = merge
            && !(r.dr0 > 0.0
                && r.dr0.is_finite()
                && r.growth >= 0.0
                && r.growth.is_finite()
                && r.fraction > 0.0
                && r.fraction < 1.0
                && (0.0..1.0).contains(&r.trail))
        {
            return Err(SolverError::invalid("merge rule", format!("{r:?}"), "dr0 > 0, growth >= 0, 0 < fraction < 1, 0 <= trail < 1"));
        }
        let n = particles.len();
        if n < 2 {
            return Err(SolverError::invalid("particle count", n, ">= 2"));
        }
        // Particles has public vectors: one length for all of them (the mass vector's).
        for (field, len) in [
            ("x", particles.x.len()),
            ("u", particles.u.len()),
            ("rho", particles.rho.len()),
            ("energy", particles.energy.len()),
            ("material", particles.material.len()),
            ("role", particles.role.len()),
        ] {
            if len != n {
                return Err(SolverError::invalid(format!("particles.{field} length"), len, format!("{n}, the length of particles.m")));
            }
        }
        if !time.is_finite() {
            return Err(SolverError::invalid("start time", time, "finite"));
        }
        for i in 0..n {
            let (x, u, m, rho, e) = (particles.x[i][0], particles.u[i][0], particles.m[i], particles.rho[i], particles.energy[i]);
            if !(x.is_finite() && u.is_finite() && e.is_finite()) {
                return Err(SolverError::invalid(format!("particle {i} state"), format!("x={x}, u={u}, E={e}"), "finite values"));
            }
            if !(m > 0.0 && m.is_finite()) {
                return Err(SolverError::invalid(format!("particle {i} mass"), m, "> 0"));
            }
            if !(rho > 0.0 && rho.is_finite()) {
                return Err(SolverError::invalid(format!("particle {i} density"), rho, "> 0"));
            }
            if particles.material[i] as usize >= materials.len() {
                return Err(SolverError::invalid(
                    format!("particle {i} material"),
                    particles.material[i],
                    format!("< {}", materials.len()),
                ));
            }
        }
        for m in materials {
            match &m.eos {
                crate::eos::Eos::Ideal(g) => crate::eos::IdealGas::check_gamma(format!("material '{}' gamma", m.name), g.gamma)?,
                // Jwl's fields are public: the checks of Jwl::new again, naming the material.
                crate::eos::Eos::Jwl(j) => {
                    crate::eos::Jwl::new(j.rho0, j.a, j.b, j.r1, j.r2, j.omega, j.e0).map_err(|e| match e {
                        SolverError::InvalidConfig { field, value, allowed } => {
                            SolverError::InvalidConfig { field: format!("material '{}' {field}", m.name), value, allowed }
                        }
                        e => e,
                    })?;
                }
            }
        }
        // The paper's pair form does not hold the JWL products of a charge against the centre:
        // its first particle crosses r = 0, with every solver (docs/cli.md, "Exit status").
        if config.mode == crate::config::Mode::Paper
            && let Some(m) = materials.iter().find(|m| matches!(m.eos, crate::eos::Eos::Jwl(_)))
        {
            return Err(SolverError::Unsupported(format!(
                "mode paper (the paper's pair form) does not run the JWL products of material '{}' (a TNT charge): its first particle crosses the centre within milliseconds; use mode corrected",
                m.name
            )));
        }
        if config.solver == crate::riemann::RiemannSolverKind::Exact
            && let Some(m) = materials.iter().find(|m| m.eos.as_dyn().ideal_gamma().is_none())
        {
            return Err(SolverError::Unsupported(format!(
                "the exact Riemann solver needs ideal-gas (gamma-law) materials; material '{}' is {}: use llf, hll or hllc",
                m.name,
                m.eos.as_dyn().name()
            )));
        }
        if geometry.is_radial() && boundaries.left != End::wall(0.0) {
            return Err(SolverError::invalid(
                "left boundary",
                format!("{:?}", boundaries.left),
                format!("a wall at rest at r = 0 (the centre) in {geometry} geometry"),
            ));
        }
        if let Some(f) = active_front {
            let a = &f.ambient;
            if !(a.rho > 0.0 && a.rho.is_finite() && a.eps.is_finite() && a.u == 0.0) {
                return Err(SolverError::invalid("active front ambient", format!("{a:?}"), "rho > 0, finite eps, u = 0"));
            }
            if !(f.tolerance > 0.0 && f.tolerance < 1e-3 && f.ambient_sound_speed > 0.0 && f.buffer >= 2 && f.margin >= 4) {
                return Err(SolverError::invalid(
                    "active front",
                    format!("{f:?}"),
                    "0 < tolerance < 1e-3, sound speed > 0, buffer >= 2, margin >= 4",
                ));
            }
        }
        Ok(())
    }

    /// A γ-law gas's internal energy is ≥ 0 at the start (up to the round-off of E − u²/2).
    fn check_initial_energy(&self) -> Result<()> {
        let (particles, materials) = (self.particles, self.materials);
        for i in 0..particles.len() {
            let kinetic = 0.5 * particles.u[i][0] * particles.u[i][0];
            let eps = particles.energy[i] - kinetic;
            let ideal = matches!(materials.get(particles.material[i] as usize).map(|m| &m.eos), Some(crate::eos::Eos::Ideal(_)));
            if ideal && eps < -1e-12 * kinetic {
                return Err(SolverError::invalid(format!("particle {i} internal energy"), eps, ">= 0 (E >= u^2/2)"));
            }
        }
        Ok(())
    }
}

/// The walls lie outside the particles, which are in the order of their positions.
fn check_ends(particles: &Particles<1>, boundaries: &Boundaries) -> Result<()> {
    {
        let n = particles.len();
        let xmin = particles.x[0][0];
        let xmax = particles.x[n - 1][0];
        if let End::Wall { position, velocity } = boundaries.left
            && !(position.is_finite() && velocity.is_finite() && position < xmin)
        {
            return Err(SolverError::invalid("left wall position", position, format!("finite and < first particle at {xmin}")));
        }
        if let End::Wall { position, velocity } = boundaries.right
            && !(position.is_finite() && velocity.is_finite() && position > xmax)
        {
            return Err(SolverError::invalid("right wall position", position, format!("finite and > last particle at {xmax}")));
        }
        Ok(())
    }
}

impl Simulation {
    /// Create a simulation, checking the setup and the configuration.
    pub fn new(setup: Setup, config: SchemeConfig) -> Result<Self> {
        let Setup { mut particles, materials, boundaries, time, geometry, active_front, merge, afterburn, burn } = setup;
        let parts = Parts {
            particles: &particles,
            materials: &materials,
            boundaries: &boundaries,
            config: &config,
            time,
            geometry,
            active_front: &active_front,
            merge: &merge,
            afterburn: &afterburn,
            burn: &burn,
        };
        parts.check()?;
        parts.check_initial_energy()?;
        particles.sort_by_position();
        check_ends(&particles, &boundaries)?;
        let n = particles.len();
        let mut sim = Simulation {
            particles,
            materials,
            boundaries,
            config,
            time,
            stats: Stats::default(),
            ledger: Ledger::default(),
            heating: None,
            afterburn,
            burn,
            burn_end: f64::NEG_INFINITY,
            burn_dr_min: f64::INFINITY,
            burn_frac: Vec::new(),
            h_max: 0.0,
            geometry,
            active_front,
            merge,
            live: n,
            walls: [WallLoad::default(); 2],
            step_budget: None,
            h_suffix: Vec::new(),
            work: Work::default(),
            pool: None,
        };
        if sim.active_front.is_some() {
            sim.live = 0;
            sim.advance_front();
        }
        if let Some(b) = sim.burn {
            let d = b.detonation_velocity;
            for (_, t_l, dr) in b.lighting(&sim.particles, geometry) {
                sim.burn_end = sim.burn_end.max(t_l + BURN_WIDTH * dr / d);
                sim.burn_dr_min = sim.burn_dr_min.min(dr);
            }
            sim.update_burn();
        }
        sim.ledger.initial = sim.totals();
        sim.update_h_max();
        Ok(sim)
    }

    /// The checks of [`Simulation::new`] on a deserialised state (not the initial-energy one:
    /// a running γ-law gas may sit at round-off below ε = 0), and that its particles are in
    /// the order of their positions, its live end (all of them without an active front) and
    /// burn fractions fit them, its heating is one [`Simulation::set_heating`] accepts.
    fn check_restored(&self) -> Result<()> {
        Parts {
            particles: &self.particles,
            materials: &self.materials,
            boundaries: &self.boundaries,
            config: &self.config,
            time: self.time,
            geometry: self.geometry,
            active_front: &self.active_front,
            merge: &self.merge,
            afterburn: &self.afterburn,
            burn: &self.burn,
        }
        .check()?;
        let x = &self.particles.x;
        if let Some(i) = (1..x.len()).find(|&i| !(x[i][0] >= x[i - 1][0])) {
            return Err(SolverError::invalid(
                format!("particle {i} position"),
                x[i][0],
                format!(">= particle {}'s {} (the particles are in the order of their positions)", i - 1, x[i - 1][0]),
            ));
        }
        check_ends(&self.particles, &self.boundaries)?;
        let n = self.particles.len();
        if self.live > n || (self.active_front.is_none() && self.live != n) {
            let allowed = if self.active_front.is_some() {
                format!("<= {n}, the particle count")
            } else {
                format!("{n}, every particle (no active front)")
            };
            return Err(SolverError::invalid("live", self.live, allowed));
        }
        if let Some(h) = self.heating {
            self.check_heating(h)?;
        }
        if !(self.burn_frac.is_empty() || self.burn_frac.len() == n) {
            return Err(SolverError::invalid("burn_frac length", self.burn_frac.len(), format!("0 or {n}, the particle count")));
        }
        if let Some(f) = self.burn_frac.iter().find(|f| !(0.0..=1.0).contains(*f)) {
            return Err(SolverError::invalid("burn fraction", f, "in [0, 1]"));
        }
        Ok(())
    }

    /// Run every step of the face form that is large enough to split on the whole team,
    /// instead of choosing between the team and its leader alone by the measured time of the
    /// steps (the default; the results are the same bits either way). For tests of the split.
    pub fn set_parallel_always(&mut self, always: bool) {
        self.work.par.always = always;
    }

    /// Run the pair loop on this thread pool instead of rayon's global one (the FMU gives
    /// every instance its own pool).
    pub fn set_thread_pool(&mut self, pool: Option<Arc<rayon::ThreadPool>>) {
        self.pool = pool;
    }

    /// Current time.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// The particles.
    pub fn particles(&self) -> &Particles<1> {
        &self.particles
    }
    /// The material table.
    pub fn materials(&self) -> &[Material] {
        &self.materials
    }
    /// The scheme configuration.
    pub fn config(&self) -> &SchemeConfig {
        &self.config
    }
    /// Counters.
    pub fn stats(&self) -> &Stats {
        &self.stats
    }
    /// The boundaries (wall positions move with the walls).
    pub fn boundaries(&self) -> &Boundaries {
        &self.boundaries
    }

    /// Set the velocity of the wall at the `side` end (positive: towards larger x or r).
    /// Errors if that end is not a wall, is the centre of a radial geometry, or the value is
    /// not finite.
    pub fn set_wall_velocity(&mut self, side: Side, v: f64) -> Result<()> {
        let left = side == Side::Left;
        if !v.is_finite() {
            return Err(SolverError::invalid("wall velocity", v, "finite"));
        }
        if left && self.geometry.is_radial() {
            return Err(SolverError::Unsupported(format!(
                "the left end of a {} simulation is the centre r = 0; it cannot move",
                self.geometry
            )));
        }
        match self.boundaries.end_mut(side) {
            End::Wall { velocity, .. } => {
                *velocity = v;
                // A moving right wall disturbs the gas next to it: the active front's dormant
                // gas would stay at rest against it, so from now on every particle is computed.
                // A wall slower than the front's own tolerance for disturbed gas,
                // |v| <= tolerance · c_a (the acoustic disturbance ρ_a c_a |v| it sends is below
                // that tolerance times ρ_a c_a²), leaves the front as it is: round-off in a
                // coupled master's velocity must not switch the whole gas on.
                let negligible = self.active_front.is_some_and(|f| v.abs() <= f.tolerance * f.ambient_sound_speed);
                if !left && v != 0.0 && !negligible {
                    self.live = self.particles.len();
                }
                Ok(())
            }
            End::Free => Err(SolverError::Unsupported("wall velocity on a free end".into())),
        }
    }

    /// Momentum and energy that entered the active gas through the left and the right end so
    /// far ([`EndFlux`]; indexed by [`Side::index`]).
    pub fn end_fluxes(&self) -> [EndFlux; 2] {
        self.ledger.ends
    }

    /// The pressure the wall at the `side` end exerted on the gas in the last step
    /// ([`WallLoad::pressure`]); `None` for a free end or before the first step.
    pub fn wall_pressure(&self, side: Side) -> Option<f64> {
        if !matches!(self.boundaries.end(side), End::Wall { .. }) || self.stats.steps == 0 {
            return None;
        }
        Some(self.walls[side.index()].pressure)
    }

    /// Pressure of particle i from its EOS (floored at 0).
    ///
    /// # Panics
    ///
    /// If `i` is not below `self.particles().len()` (as slice indexing does; the per-particle
    /// accessors `burn_fraction`, `smoothing_length` and `thickness` too).
    pub fn pressure(&self, i: usize) -> f64 {
        let eos = self.materials[self.particles.material[i] as usize].eos.as_dyn();
        let p = eos.pressure(self.particles.rho[i], self.particles.eps(i)).max(0.0);
        match self.burn_frac.get(i) {
            Some(&f) if f < 1.0 => f * p,
            _ => p,
        }
    }

    /// The largest Mach number |u − V|/c of the active particles in the frame the pair form
    /// solves its pairs in (V = 0, or the velocity of a retreating planar left wall:
    /// docs/method.md §3.5), with the particle that has it (`None` if every particle is at
    /// rest in it). The pair form (`mode paper`) depends on the frame: where this exceeds 1
    /// its results can be O(1) wrong (§3.4); the face form does not care.
    pub fn max_mach(&self) -> Option<(usize, f64)> {
        let p = &self.particles;
        let frame = crate::scheme::wall_frame(&self.boundaries, self.geometry, p, &self.materials);
        let mut best: Option<(usize, f64)> = None;
        for i in 0..p.len() {
            let u = (p.u[i][0] - frame).abs();
            if u == 0.0 || p.role[i] != Role::Active {
                continue;
            }
            let eos = self.materials[p.material[i] as usize].eos.as_dyn();
            let c = eos.sound_speed(p.rho[i], p.eps(i), self.pressure(i));
            let m = if c > 0.0 { u / c } else { f64::INFINITY };
            if best.is_none_or(|(_, b)| m > b) {
                best = Some((i, m));
            }
        }
        best
    }

    /// A warning for a run of the pair form (`mode paper`) whose flow starts supersonic in the
    /// frame it solves in ([`Simulation::max_mach`] above 1), where its results can be O(1)
    /// wrong and need not converge; `None` for the face form or a subsonic start. The command
    /// line prints it, the FMU logs it at initialisation.
    pub fn paper_frame_warning(&self) -> Option<String> {
        if self.config.mode != crate::config::Mode::Paper {
            return None;
        }
        let (i, m) = self.max_mach().filter(|(_, m)| *m > 1.0)?;
        Some(format!(
            "mode paper (the pair form) depends on the frame, and the flow at the start is supersonic in the frame it solves in (|u - V|/c = {} at particle {i}, x = {}; V = 0, or a retreating left wall's velocity): its results can be O(1) wrong here and need not converge; mode corrected is frame independent",
            crate::error::rounded(m),
            crate::error::rounded(self.particles.x[i][0])
        ))
    }

    /// The burn fraction F of particle i of a programmed burn ([`ProgrammedBurn`]): 1 without
    /// one, once it is over, and for the other materials.
    pub fn burn_fraction(&self, i: usize) -> f64 {
        self.burn_frac.get(i).copied().unwrap_or(1.0)
    }

    /// The burn fractions at the current time and state while a programmed burn goes on
    /// (emptied once every explosive particle is lit through).
    fn update_burn(&mut self) {
        let Some(b) = self.burn else { return };
        if self.time >= self.burn_end {
            self.burn_frac.clear();
            return;
        }
        let (p, frac) = (&self.particles, &mut self.burn_frac);
        // Once burnt, a shell stays burnt: F never falls (kept in place while the particles
        // keep their number, so a step allocates nothing; a merge during the burn starts the
        // fractions afresh).
        let keep = frac.len() == p.len();
        if !keep {
            frac.clear();
            frac.resize(p.len(), 1.0);
        }
        let (d, v_cj) = (b.detonation_velocity, b.cj_volume());
        for (i, t_l, dr) in b.lighting(p, self.geometry) {
            let lit = (self.time - t_l) * d / (BURN_WIDTH * dr);
            let pressed = (1.0 - b.rho0 / p.rho[i]) / (1.0 - v_cj);
            let was = if keep { frac[i] } else { 0.0 };
            frac[i] = lit.max(pressed).clamp(0.0, 1.0).max(was);
        }
    }

    /// Smoothing length of particle i: h = η ℓ_i with ℓ_i its thickness (its volume in
    /// planar geometry, see [`Geometry::thickness`]).
    pub fn smoothing_length(&self, i: usize) -> f64 {
        self.config.eta * self.thickness(i)
    }

    /// Thickness ℓ_i of particle i (the length it occupies along x or r).
    pub fn thickness(&self, i: usize) -> f64 {
        self.geometry.thickness(self.particles.volume(i), self.particles.x[i][0])
    }

    /// The symmetry of the simulation.
    pub fn geometry(&self) -> Geometry {
        self.geometry
    }

    /// Number of live particles (computed in the next step): all of them without an active
    /// front, else the particles up to the live end (see [`ActiveFront`]).
    pub fn live_particles(&self) -> usize {
        self.live
    }

    /// The load of the gas on the `side` end ([`WallLoad`]; all zeros for a free end).
    pub fn wall_load(&self, side: Side) -> WallLoad {
        self.walls[side.index()]
    }

    /// Move the live end of the active front (no-op without one).
    fn advance_front(&mut self) {
        let Some(f) = self.active_front else { return };
        let n = self.particles.len();
        if self.live >= n {
            return;
        }
        let mut d = None;
        let mut i = self.live;
        while i > 0 {
            i -= 1;
            if f.disturbed(&self.particles, i) {
                d = Some(i);
                break;
            }
        }
        let want = d.map_or(0, |d| d + 1) + f.margin + f.buffer;
        self.live = self.live.max(want).min(n);
    }

    /// Merge thin neighbours among the particles `0..end` (see [`MergeRule`]).
    ///
    /// One pass that compacts as it goes: particle `i` (the last one kept) absorbs its right
    /// neighbour `j` while they qualify, else the neighbour is kept next to it; the particles
    /// from `end` on then move down once.
    fn merge_thin(&mut self, rule: MergeRule, end: usize) {
        let end = end.min(self.particles.len());
        if end < 2 {
            return;
        }
        // The radius the blast has reached: the last disturbed particle, `margin` particles
        // before the first frozen one (the live end without its margin of undisturbed gas,
        // which the trail rule must not coarsen ahead of the shock).
        let reached = self.active_front.map_or(end, |f| end.saturating_sub(f.margin).max(1));
        let r_front = self.particles.x[reached - 1][0];
        let ambient = self.active_front.map(|f| (f.ambient.p, f.ambient_sound_speed));
        let n_before = self.particles.len();
        let mut i = 0;
        // The thickness of particle i, carried from the last round (`None` after a merge
        // changed it), and the largest h of the particles kept before i.
        let mut carried = None;
        let mut h_kept: f64 = 0.0;
        for j in 1..end {
            let p = &self.particles;
            let mergeable = p.material[i] == p.material[j] && p.role[i] == Role::Active && p.role[j] == Role::Active;
            let (li, lj) = (carried.unwrap_or_else(|| self.thickness(i)), self.thickness(j));
            // Gas at rest merges by the trail rule, hot gas to a thickness in proportion to its
            // sound speed (up to MergeRule::MAX_SPEED_RATIO), so that its crossing time ℓ/c is
            // that of ambient gas of the target thickness.
            let (r_front, speed_ratio) = match ambient {
                Some((p_a, c_a)) => match (self.quiet(i, p_a, c_a), self.quiet(j, p_a, c_a)) {
                    (Some(ci), Some(cj)) => (r_front, (ci.max(cj) / c_a).clamp(1.0, MergeRule::MAX_SPEED_RATIO)),
                    _ => (0.0, 1.0),
                },
                None => (0.0, 1.0),
            };
            let p = &mut self.particles;
            if mergeable && li + lj < speed_ratio * rule.threshold(p.x[i][0], p.rho[i], p.rho[j], r_front) {
                let r_in = p.x[i][0] - 0.5 * li;
                let r_out = p.x[j][0] + 0.5 * lj;
                let (mi, mj) = (p.m[i], p.m[j]);
                let m = mi + mj;
                let vol = mi / p.rho[i] + mj / p.rho[j];
                let u = (mi * p.u[i][0] + mj * p.u[j][0]) / m;
                let e = (mi * p.energy[i] + mj * p.energy[j]) / m;
                p.x[i][0] = 0.5 * (r_in + r_out);
                p.u[i][0] = u;
                p.m[i] = m;
                p.rho[i] = m / vol;
                p.energy[i] = e;
                carried = None;
            } else {
                h_kept = h_kept.max(self.config.eta * li);
                i += 1;
                p.move_within(j, i);
                carried = Some(lj);
            }
        }
        let merged = (end - 1 - i) as u64;
        self.particles.remove_range(i + 1..end);
        if merged > 0 {
            self.stats.merges += merged;
            self.live -= merged as usize;
            // The dormant particles' suffix maxima move down with them (they did not change).
            if self.h_suffix.len() == n_before + 1 {
                self.h_suffix.drain(i + 1..end);
            } else {
                self.h_suffix.clear();
            }
            // The largest h of every particle, as `update_h_max` would find it: the kept
            // ones' from their thicknesses above, the rest's anew (the dormant ones' from
            // their suffix maxima).
            let last = carried.unwrap_or_else(|| self.thickness(i));
            h_kept = h_kept.max(self.config.eta * last);
            self.h_max = h_kept.max(self.h_max_from(i + 1));
        }
    }

    /// The largest smoothing length of the particles `from..` (live ones computed, dormant
    /// ones from their suffix maxima when those are up to date).
    fn h_max_from(&mut self, from: usize) -> f64 {
        let n = self.particles.len();
        let live = self.live.clamp(from, n);
        let h = (from..live).map(|k| self.smoothing_length(k)).fold(0.0, f64::max);
        if live < n && self.h_suffix.len() == n + 1 {
            h.max(self.h_suffix[live])
        } else {
            (live..n).map(|k| self.smoothing_length(k)).fold(h, f64::max)
        }
    }

    /// The sound speed of particle `i` if it is at rest in the ambient pressure, up to
    /// [`MergeRule::QUIET`]: |u| ≤ QUIET c_a and |p − p_a| ≤ QUIET p_a.
    fn quiet(&self, i: usize, p_a: f64, c_a: f64) -> Option<f64> {
        let (p, rho) = (self.pressure(i), self.particles.rho[i]);
        let at_rest = self.particles.u[i][0].abs() <= MergeRule::QUIET * c_a && (p - p_a).abs() <= MergeRule::QUIET * p_a;
        at_rest.then(|| self.materials[self.particles.material[i] as usize].eos.as_dyn().sound_speed(rho, self.particles.eps(i), p))
    }

    /// Largest h of the dormant particles `live..`.
    fn dormant_h_max(&mut self) -> f64 {
        let n = self.particles.len();
        if self.live >= n {
            return 0.0;
        }
        if self.h_suffix.len() != n + 1 {
            self.h_suffix = vec![0.0; n + 1];
            for i in (0..n).rev() {
                self.h_suffix[i] = self.h_suffix[i + 1].max(self.smoothing_length(i));
            }
        }
        self.h_suffix[self.live]
    }

    /// Totals over the active particles.
    pub fn totals(&self) -> Totals {
        let p = &self.particles;
        let mut t = Totals::default();
        for i in 0..p.len() {
            if p.role[i] == Role::Active {
                t.mass += p.m[i];
                t.momentum += p.m[i] * p.u[i][0];
                t.energy += p.m[i] * p.energy[i];
                t.volume += p.volume(i);
            }
        }
        t
    }

    /// Totals at the start.
    pub fn initial_totals(&self) -> Totals {
        self.ledger.initial
    }

    /// Energy deposited so far by [`Simulation::deposit_energy`] and heating.
    pub fn deposited_energy(&self) -> f64 {
        self.ledger.deposited
    }

    /// Momentum and energy that entered through the boundaries so far.
    pub fn boundary_inflow(&self) -> (f64, f64) {
        (self.ledger.boundary_momentum, self.ledger.boundary_energy)
    }

    /// Relative drifts of mass, momentum and total energy.
    pub fn drift(&self) -> Drift {
        let t = self.totals();
        let l = &self.ledger;
        let p = &self.particles;
        let mut pscale = 0.0;
        for i in 0..p.len() {
            if p.role[i] == Role::Active {
                pscale += p.m[i] * (2.0 * p.energy[i].abs()).sqrt();
            }
        }
        let e_expected = l.initial.energy + l.boundary_energy + l.deposited;
        Drift {
            mass: (t.mass - l.initial.mass) / l.initial.mass,
            momentum: if self.geometry.is_radial() {
                // Radial momentum is not a conserved quantity (the side faces of a shell push).
                0.0
            } else if pscale > 0.0 {
                (t.momentum - l.initial.momentum - l.boundary_momentum) / pscale
            } else {
                0.0
            },
            energy: (t.energy - e_expected) / t.energy.abs().max(e_expected.abs()).max(f64::MIN_POSITIVE),
        }
    }

    /// Add `amount` of energy (per unit area in planar 1D; finite and ≥ 0: a deposit, never an
    /// extraction that could leave ε < 0) at once to the particles of `material`, as internal
    /// energy in proportion to their mass.
    pub fn deposit_energy(&mut self, material: u16, amount: f64) -> Result<()> {
        let mass = self.material_mass(material)?;
        if !(amount.is_finite() && amount >= 0.0) {
            return Err(SolverError::invalid("deposited energy", amount, "finite and >= 0"));
        }
        let de = amount / mass;
        let p = &mut self.particles;
        for i in 0..p.len() {
            if p.material[i] == material && p.role[i] == Role::Active {
                p.energy[i] += de;
            }
        }
        self.ledger.deposited += amount;
        Ok(())
    }

    /// Set (or clear) a continuous energy source, applied in every substep.
    pub fn set_heating(&mut self, heating: Option<Heating>) -> Result<()> {
        if let Some(h) = heating {
            self.check_heating(h)?;
        }
        self.heating = heating;
        Ok(())
    }

    /// A heating this simulation can take: no afterburn beside it, a material with active
    /// particles, a finite power.
    fn check_heating(&self, h: Heating) -> Result<()> {
        if self.afterburn.is_some() {
            return Err(SolverError::Unsupported("heating and an afterburn cannot be combined in one simulation".into()));
        }
        self.material_mass(h.material)?;
        if !h.power.is_finite() {
            return Err(SolverError::invalid("heating power", h.power, "finite"));
        }
        Ok(())
    }

    fn material_mass(&self, material: u16) -> Result<f64> {
        let p = &self.particles;
        let mass: f64 = (0..p.len()).filter(|&i| p.material[i] == material && p.role[i] == Role::Active).map(|i| p.m[i]).sum();
        if mass > 0.0 { Ok(mass) } else { Err(SolverError::invalid("material", material, "a material with active particles")) }
    }

    /// Positions of material interfaces: the midpoints between neighbouring particles of
    /// different material, in increasing x.
    pub fn interface_positions(&self) -> Vec<f64> {
        let p = &self.particles;
        (1..p.len()).filter(|&i| p.material[i] != p.material[i - 1]).map(|i| 0.5 * (p.x[i][0] + p.x[i - 1][0])).collect()
    }

    /// Kernel (Shepard-normalised) interpolation of ρ, u, p, ε at `x` over the real particles:
    /// f(x) = Σ_j v_j f_j W(x − x_j, h_j) / Σ_j v_j W(x − x_j, h_j). `None` if no particle's
    /// support covers x.
    pub fn interpolate(&self, x: f64) -> Option<Primitive> {
        let p = &self.particles;
        let n = p.len();
        if n == 0 || !x.is_finite() {
            return None;
        }
        let kernel = self.config.kernel;
        // First particle with x_j >= x; scan both ways while within reach of any h.
        let start = p.x.partition_point(|xj| xj[0] < x);
        let reach = SUPPORT * self.h_max;
        let (mut sw, mut srho, mut su, mut sp, mut seps) = (0.0, 0.0, 0.0, 0.0, 0.0);
        let eta = self.config.eta;
        let mut add = |j: usize| {
            let dist = (x - p.x[j][0]).abs();
            // Beyond the support of the thickness's upper bound the weight is 0: no cube root.
            if dist >= SUPPORT * eta * self.geometry.thickness_bound(p.volume(j), p.x[j][0]) {
                return;
            }
            let l = self.thickness(j);
            let w = kernel.w(dist, eta * l, 1) * l;
            if w > 0.0 {
                sw += w;
                srho += w * p.rho[j];
                su += w * p.u[j][0];
                sp += w * self.pressure(j);
                seps += w * p.eps(j);
            }
        };
        let mut j = start;
        while j < n && p.x[j][0] - x < reach {
            add(j);
            j += 1;
        }
        let mut j = start;
        while j > 0 && x - p.x[j - 1][0] < reach {
            add(j - 1);
            j -= 1;
        }
        if sw > 0.0 { Some(Primitive { rho: srho / sw, u: su / sw, p: sp / sw, eps: seps / sw }) } else { None }
    }

    /// Fewest particles for which a step may be split over the thread team (the face form's
    /// threshold or the pair form's).
    fn par_min(&self) -> usize {
        if self.config.face_form() { crate::scheme::FACE_PAR_MIN } else { PAR_MIN }
    }

    /// One time step of at most `dt_cap`.
    pub fn step(&mut self, dt_cap: f64) -> Result<StepInfo> {
        if !(dt_cap > 0.0) {
            return Err(SolverError::invalid("dt_cap", dt_cap, "> 0 (f64::INFINITY: no cap)"));
        }
        let pool = self.pool.clone();
        let solo = self.particles.len() < self.par_min();
        with_team(pool.as_deref(), solo, |team| self.step_inner(dt_cap, false, team))
    }

    fn step_inner(&mut self, dt_cap: f64, halve_if_close: bool, team: &Team) -> Result<StepInfo> {
        self.advance_front();
        let live = self.live;
        let frozen_from = match self.active_front {
            Some(f) if live < self.particles.len() => live.saturating_sub(f.buffer),
            _ => live,
        };
        // The first step's stable step bounds the later ones (a step 1e-9 times shorter stops).
        let dt_first = (self.stats.steps > 0 && self.stats.dt_first != 0.0).then_some(self.stats.dt_first);
        let heat = match (self.heating, self.afterburn) {
            (Some(h), _) => {
                Some(Heat { material: h.material, power: h.power, mass: self.material_mass(h.material)?, from: 0.0, to: f64::INFINITY })
            }
            (None, Some(a)) if self.time < a.end && a.energy > 0.0 => Some(Heat {
                material: a.material,
                power: a.power(),
                mass: self.material_mass(a.material)?,
                from: a.start - self.time,
                to: a.end - self.time,
            }),
            _ => None,
        };
        // While a programmed burn goes on, its front moves at most CFL · Δr0,min per step.
        let burning = !self.burn_frac.is_empty();
        let dt_cap = match self.burn {
            Some(b) if burning => dt_cap.min(self.config.cfl * self.burn_dr_min / b.detonation_velocity),
            _ => dt_cap,
        };
        let advance = Advance { dt_cap, halve_if_close, dt_first, heat };
        let input = StepInput {
            materials: &self.materials,
            bnd: &self.boundaries,
            eta: self.config.eta,
            h_max: self.h_max,
            geometry: self.geometry,
            live,
            frozen_from,
            advance,
            burn: burning.then_some(&self.burn_frac[..]),
        };
        let Evaluated { rates, floors, updated } = self.work.evaluate(&mut self.particles, &input, &self.config, team);
        let dt_stable = rates.dt;
        let culprit = |w: &Work, s: usize| w.st[s].slot.particle();
        let limit_particle = culprit(&self.work, rates.limit_slot);
        let Some((dt, mut bad)) = updated else {
            // The step stops (the particles are as they were): say why.
            if !(dt_stable > 0.0) || dt_stable.is_nan() {
                let i = culprit(&self.work, rates.limit_slot);
                return Err(SolverError::NonPhysicalState {
                    particle: i,
                    x: self.particles.x[i][0],
                    time: self.time,
                    cause: format!("no valid time step ({} limit gave {dt_stable})", rates.limit),
                });
            }
            return Err(SolverError::StepSizeTooSmall {
                time: self.time,
                dt: dt_stable,
                limit: rates.limit,
                particle: culprit(&self.work, rates.limit_slot),
            });
        };
        debug_assert_eq!(advance.dt(dt_stable), Some(dt));
        // (A step without a stable limit, e.g. a charge not yet lit by its programmed burn next
        // to frozen air, sets no bound: the first finite one does.)
        if dt_first.is_none() && dt_stable.is_finite() {
            self.stats.dt_first = dt_stable;
        }
        // Boundary fluxes into the ledger, in particle order (the update phase left each
        // boundary particle's dt·V·(∇p)_bnd and dt·V·(∇·pu)_bnd in its rates; only particles
        // next to a boundary contribute).
        let w = &self.work;
        let mut bnd_p = 0.0;
        let mut bnd_e = 0.0;
        let mut last = [EndFlux::default(); 2];
        for i in w.boundary_ranges().flatten() {
            let r = &w.rates[w.offset + i];
            bnd_p -= r.bnd_gradp;
            bnd_e -= r.bnd_divpu;
            let end = &mut last[usize::from(2 * i >= live)];
            end.momentum -= r.bnd_gradp;
            end.energy -= r.bnd_divpu;
        }
        // The order across the block edges and at the first dormant particle.
        let x = &self.particles.x;
        let (n, bounds) = (live, w.particle_bounds());
        let inner = &bounds[1..bounds.len() - 1];
        bad.sorted &=
            inner.iter().all(|&e| e == 0 || e >= n || x[e - 1][0] <= x[e][0]) && (n >= x.len() || n == 0 || x[n - 1][0] <= x[n][0]);
        if let Some(h) = heat {
            self.ledger.deposited += h.energy(dt);
        }
        self.ledger.boundary_momentum += bnd_p;
        self.ledger.boundary_energy += bnd_e;
        for (sum, l) in self.ledger.ends.iter_mut().zip(&last) {
            sum.momentum += l.momentum;
            sum.energy += l.energy;
        }
        self.ledger.last = last;
        let n_all = self.particles.len();
        for (k, end) in [self.boundaries.left, self.boundaries.right].into_iter().enumerate() {
            if let End::Wall { position, velocity } = end {
                let face = self.work.wall_p[k];
                let p = if face.is_finite() {
                    face
                } else if n_all == 0 {
                    0.0
                } else if k == 1 && live < n_all {
                    // The right wall beyond the live end: the dormant gas next to it.
                    let i = n_all - 1;
                    let eos = self.materials[self.particles.material[i] as usize].eos.as_dyn();
                    eos.pressure(self.particles.rho[i], self.particles.eps(i)).max(0.0)
                } else {
                    // The pair form: the momentum the wall's ghost pairs gave the gas over the
                    // step, per unit wall area.
                    let area = if self.geometry.is_radial() { self.geometry.area(position) } else { 1.0 };
                    let m = last[k].momentum / (dt * area);
                    if k == 0 { m } else { -m }
                };
                let away = if k == 0 { -velocity } else { velocity };
                self.walls[k].pressure = p;
                self.walls[k].work += p * away * dt;
                self.walls[k].impulse += p * dt;
            }
        }
        for end in [&mut self.boundaries.left, &mut self.boundaries.right] {
            if let End::Wall { position, velocity } = end {
                *position += dt * *velocity;
            }
        }
        self.stats.clipped_pairs += rates.clipped;
        self.stats.limited_pairs += rates.fallbacks;
        self.stats.pressure_floors += floors;
        self.stats.steps += 1;
        self.stats.dt_last = dt;
        self.stats.particle_steps += bad.computed;
        self.h_max = bad.h_max.max(self.dormant_h_max());
        if let Some(i) = bad.first_bad {
            let p = &self.particles;
            let (rho, u, e, x) = (p.rho[i], p.u[i][0], p.energy[i], p.x[i][0]);
            let cause = if !(rho > 0.0 && rho.is_finite()) {
                format!("density {rho}")
            } else {
                format!("non-finite state u = {u}, E = {e}, x = {x}")
            };
            return Err(SolverError::NonPhysicalState { particle: i, x, time: self.time, cause });
        }
        self.check_walls()?;
        self.time += dt;
        if !bad.sorted && self.particles.sort_prefix_by_position(live) {
            self.stats.resorts += 1;
        }
        if let Some(rule) = self.merge
            && self.stats.steps.is_multiple_of(MergeRule::EVERY)
        {
            self.merge_thin(rule, frozen_from);
        }
        if burning {
            self.update_burn();
        }
        Ok(StepInfo { dt, dt_stable, limit: rates.limit, particle: limit_particle })
    }

    fn update_h_max(&mut self) {
        self.h_max = self.largest_smoothing_length();
        self.h_suffix.clear();
    }

    /// The largest smoothing length of the current state.
    fn largest_smoothing_length(&self) -> f64 {
        (0..self.particles.len()).map(|i| self.smoothing_length(i)).fold(0.0, f64::max)
    }

    fn check_walls(&self) -> Result<()> {
        let p = &self.particles;
        let n = p.len();
        let bad = |i: usize, cause: String| SolverError::NonPhysicalState { particle: i, x: p.x[i][0], time: self.time, cause };
        if let End::Wall { position, .. } = self.boundaries.left
            && p.x[0][0] <= position
        {
            return Err(bad(0, format!("particle crossed the left wall at {position}")));
        }
        if let End::Wall { position, .. } = self.boundaries.right
            && p.x[n - 1][0] >= position
        {
            return Err(bad(n - 1, format!("particle crossed the right wall at {position}")));
        }
        Ok(())
    }

    /// Advance to time `t` by CFL-limited substeps; the last one is shortened so that the
    /// simulation lands exactly on `t` (a step that would leave a sliver shorter than the
    /// stable step is split in two equal halves). `observer` is called after every substep.
    ///
    /// The whole loop runs inside the simulation's thread pool (one hand-over to the pool per
    /// call, not one per substep), or inside rayon's global pool when none is set; the
    /// observer is called on that pool's thread, hence `Send`.
    pub fn advance_to_with(&mut self, t: f64, observer: &mut (dyn FnMut(&Simulation, &StepInfo) + Send)) -> Result<AdvanceReport> {
        if !t.is_finite() {
            return Err(SolverError::invalid("target time", t, "finite"));
        }
        if t < self.time {
            return Err(SolverError::TimeBeforeCurrent { target: t, time: self.time });
        }
        let pool = self.pool.clone();
        let solo = self.particles.len() < self.par_min();
        with_team(pool.as_deref(), solo, |team| self.advance_loop(t, observer, team))
    }

    fn advance_loop(&mut self, t: f64, observer: &mut (dyn FnMut(&Simulation, &StepInfo) + Send), team: &Team) -> Result<AdvanceReport> {
        let mut rep = AdvanceReport { substeps: 0, dt_min: f64::INFINITY, dt_max: 0.0 };
        while self.time < t {
            let remaining = t - self.time;
            let info = self.step_inner(remaining, true, team)?;
            if info.dt >= remaining {
                self.time = t;
            }
            rep.substeps += 1;
            rep.dt_min = rep.dt_min.min(info.dt);
            rep.dt_max = rep.dt_max.max(info.dt);
            observer(self, &info);
            // Every BUDGET_CHECK steps of the run (not of this advance: a caller that
            // advances in short pieces, an FMU master's communication steps, is held to the
            // same cumulative budget).
            if let Some(budget) = self.step_budget
                && self.stats.steps.is_multiple_of(BUDGET_CHECK)
            {
                let projected = self.stats.steps as f64 + (t - self.time) / info.dt;
                if projected > budget as f64 {
                    let i = info.particle.min(self.particles.len().saturating_sub(1));
                    let p = &self.particles;
                    let setter = if p.is_empty() {
                        String::new()
                    } else {
                        let eos = self.materials[usize::from(p.material[i])].eos.as_dyn();
                        let c = eos.sound_speed(p.rho[i], p.eps(i), self.pressure(i));
                        format!(
                            "; the step is set by the {} limit at particle {i}, x = {:.6e}: thickness {:.3e}, density {:.3e}, sound speed {:.3e}",
                            info.limit,
                            p.x[i][0],
                            self.thickness(i),
                            p.rho[i],
                            c
                        )
                    };
                    return Err(SolverError::StepBudget { projected, budget, target: t, time: self.time, dt: info.dt, setter });
                }
            }
        }
        Ok(rep)
    }

    /// Stop an advance with [`SolverError::StepBudget`] once the steps taken plus the time left
    /// over the last step exceed `budget` (checked at every [`BUDGET_CHECK`]-th step of the run; `None`: no
    /// limit, the default). A caller that would rather refuse a run of 1e12 steps (a probe a
    /// million kilometres away) than start it sets one; the command line sets 1e8.
    pub fn set_step_budget(&mut self, budget: Option<u64>) {
        self.step_budget = budget;
    }

    /// [`Simulation::advance_to_with`] without an observer.
    pub fn advance_to(&mut self, t: f64) -> Result<AdvanceReport> {
        self.advance_to_with(t, &mut |_, _| {})
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::SchemeConfig;
    use crate::riemann::RiemannSolverKind;
    use crate::scenes::{SceneKind, SceneParams, build};

    /// Steps of `one` (one thread) and `three` (three blocks with skewed random splits) side
    /// by side: the same bits at every step and at the end.
    fn skewed_splits(one: &mut Simulation, three: &mut Simulation, steps: usize, what: &str) {
        one.set_thread_pool(Some(Arc::new(rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap())));
        three.set_thread_pool(Some(Arc::new(rayon::ThreadPoolBuilder::new().num_threads(3).build().unwrap())));
        three.set_parallel_always(true);
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut split = 0;
        for step in 0..steps {
            // Shares from 1 % to 98 % of the slots per block.
            let mut w = [0.0; 3];
            for v in &mut w {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                *v = 0.01 + (seed % 1000) as f64 / 1000.0;
            }
            // Every 7th step a first or last block of a slot or two: ghosts and their
            // sources then fall in different blocks.
            match step % 14 {
                0 => w[0] = 1e-4,
                7 => w[2] = 1e-4,
                _ => {}
            }
            let sum: f64 = w.iter().sum();
            three.work.set_shares(&w.map(|v| v / sum));
            let a = one.step(f64::INFINITY).unwrap();
            let b = three.step(f64::INFINITY).unwrap();
            assert_eq!(a.dt.to_bits(), b.dt.to_bits(), "{what} step {step}: dt");
            split += (three.work.particle_bounds().len() == 4) as usize;
        }
        assert!(split > steps / 2, "{what}: {split} of {steps} steps split into three blocks");
        assert!(one == three, "{what}: states differ after skewed splits");
    }

    /// The balancing of the blocks may follow noisy timings, so every split of the slots must
    /// give the same bits: skewed random splits into three blocks against one thread (the team
    /// may be larger than the machine here).
    #[test]
    fn any_block_split_gives_identical_bits() {
        crate::team::OVERSUBSCRIBE.store(true, std::sync::atomic::Ordering::Relaxed);
        let params = SceneParams { particles: 6400, ..Default::default() };
        // The pair form (mode paper).
        for solver in RiemannSolverKind::PAPER {
            let scene = build(SceneKind::WoodwardColella, &params).unwrap();
            let cfg = SchemeConfig { solver, ..SchemeConfig::for_mode(crate::config::Mode::Paper) };
            let mut one = Simulation::new(scene.setup.clone(), cfg).unwrap();
            let mut three = Simulation::new(scene.setup, cfg).unwrap();
            assert!(three.particles().len() > 2 * PAR_MIN);
            skewed_splits(&mut one, &mut three, 300, &format!("pair form {solver:?}"));
        }
        // (The copy of B to ghosts whose sources are in another block, SOURCES_APART, is
        // corrected-mode only: the corrected mode runs the face form.)
        assert!(crate::scheme::STRIDE_RETRIES.load(std::sync::atomic::Ordering::Relaxed) > 0, "no split step outgrew the neighbour stride");
        // The face form (mode corrected): order 2 (the default, hllc, and exact with minmod)
        // and order 1 between walls (woodward_colella); the positivity fallback of order 2
        // (faces flagged to first order, in the blocks of both their slots) in a double
        // rarefaction just short of vacuum (u = ∓3.5, p = 0.4: Δu = 7 < 2(c_L + c_R)/(γ − 1) =
        // 7.48), and the faces that vacuum splits into two free surfaces in the vacuum scene;
        // spherical (sedov; free_air, with its active front and merging: tests/determinism.rs).
        let order1 = SchemeConfig { solver: RiemannSolverKind::Hll, ..SchemeConfig::first_order() };
        let exact = SchemeConfig { solver: RiemannSolverKind::Exact, limiter: crate::config::Limiter::Minmod, ..SchemeConfig::default() };
        let vacuum = SceneParams { particles: 12000, ..Default::default() };
        let near_vacuum = crate::scenes::RiemannSpec { left: [1.0, -3.5, 0.4], right: [1.0, 3.5, 0.4], x0: 0.5 };
        let near_vacuum = SceneParams { particles: 12000, riemann: near_vacuum, ..Default::default() };
        for (kind, params, name, cfg) in [
            (SceneKind::WoodwardColella, &params, "order 2 hllc", SchemeConfig::default()),
            (SceneKind::WoodwardColella, &params, "order 2 exact minmod", exact),
            (SceneKind::WoodwardColella, &params, "order 1 hll", order1),
            (SceneKind::Riemann, &near_vacuum, "order 2 hllc", SchemeConfig::default()),
            (SceneKind::Vacuum, &vacuum, "order 2 hllc", SchemeConfig::default()),
            (SceneKind::Noh, &params, "order 2 hllc", SchemeConfig::default()),
        ] {
            assert!(cfg.face_form());
            let scene = build(kind, params).unwrap();
            let mut one = Simulation::new(scene.setup.clone(), cfg).unwrap();
            let mut three = Simulation::new(scene.setup, cfg).unwrap();
            assert!(three.particles().len() > 2 * crate::scheme::FACE_PAR_MIN, "{kind:?}: {} particles", three.particles().len());
            skewed_splits(&mut one, &mut three, 300, &format!("face form {kind:?} {name}"));
            if kind == SceneKind::Riemann {
                // Measured: 87 faces over the 300 steps.
                assert!(one.stats().limited_pairs > 40, "{kind:?}: {} faces fell back to first order", one.stats().limited_pairs);
            }
            if kind == SceneKind::Vacuum {
                // The two innermost particles are apart: the face between them opened.
                let p = one.particles();
                let k = (0..p.len()).filter(|&i| p.x[i][0] < 0.5).max().unwrap();
                let gap = (p.x[k + 1][0] - 0.5 * one.thickness(k + 1)) - (p.x[k][0] + 0.5 * one.thickness(k));
                assert!(gap > 0.0, "{kind:?}: no gap ({gap})");
            }
        }
        let params = SceneParams { particles: 3000, ..SceneParams::for_scene(SceneKind::Sedov) };
        let mut setup = build(SceneKind::Sedov, &params).unwrap().setup;
        assert_eq!(setup.geometry, crate::geometry::Geometry::Spherical);
        // Every particle live from the start (the active front would keep the first
        // hundreds of steps below the threshold).
        setup.active_front = None;
        let mut one = Simulation::new(setup.clone(), SchemeConfig::default()).unwrap();
        let mut three = Simulation::new(setup, SchemeConfig::default()).unwrap();
        skewed_splits(&mut one, &mut three, 300, "face form sedov (spherical) order 2");
    }
}
