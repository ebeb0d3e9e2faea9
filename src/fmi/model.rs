//! The FMU's model in plain Rust, without any FFI: parameter and input values, the running
//! simulation with its probes, and the outputs. Only the public solver API is used
//! ([`crate::scenes::build`], [`Simulation`]); there is no physics here.
//!
//! Get/set dispatch is an exhaustive `match` on [`Var`], so every variable of the table is
//! handled (a new one that is not does not compile).

use super::variables::{
    self, AUTO_PROBE, AUTO_RADIUS, BaseType, Causality, EnumType, Kind, PROBES, ProbeField, Var, VarDef, charge_model_of, geometry_of,
    limiter_of, mode_of, scene_of, solver_of,
};
use crate::config::SchemeConfig;
use crate::error::SolverError;
use crate::geometry::Geometry;
use crate::probes::BlastProbe;
use crate::riemann::RiemannSolverKind;
use crate::scenes::{self, ChargeSpec, RiemannSpec, SceneKind, SceneParams};
use crate::scenes::{BlastSpec, ChargeModel};
use crate::simulation::{AdvanceReport, Heating, Simulation};
use serde::{Deserialize, Serialize};

/// Values of all parameters and inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Values {
    /// Enumeration value of the scene.
    pub scene: i32,
    /// Enumeration value of the Riemann solver.
    pub riemann_solver: i32,
    /// Enumeration value of the mode.
    pub mode: i32,
    /// Resolution.
    pub particles: i32,
    /// Thread count of the instance's pool.
    pub threads: i32,
    /// Courant number.
    pub cfl: f64,
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Enumeration value of the geometry.
    #[serde(default = "planar_value")]
    pub geometry: i32,
    /// Order of accuracy (1 or 2).
    #[serde(default = "order_one")]
    pub order: i32,
    /// Enumeration value of the limiter.
    #[serde(default = "van_leer_value")]
    pub limiter: i32,
    /// riemann scene: left (ρ, u, p).
    pub left: [f64; 3],
    /// riemann scene: right (ρ, u, p).
    pub right: [f64; 3],
    /// riemann scene: diaphragm position.
    pub diaphragm_position: f64,
    /// charge scene: width.
    pub charge_width: f64,
    /// charge scene: ambient density.
    pub ambient_density: f64,
    /// charge scene: ambient pressure.
    pub ambient_pressure: f64,
    /// charge scene: tube length.
    pub tube_length: f64,
    /// free_air: enumeration value of the charge model.
    #[serde(default = "tnt_value")]
    pub charge_model: i32,
    /// free_air: charge mass.
    #[serde(default = "one")]
    pub charge_mass: f64,
    /// free_air balloon: charge radius (−1 = automatic).
    #[serde(default = "auto_radius")]
    pub charge_radius: f64,
    /// free_air: distance of the wall at standoff (0 = none).
    #[serde(default)]
    pub wall_standoff: f64,
    /// Integer twins of the Enumeration parameters, by position in [`EnumType::ALL`]
    /// (0 = use the Enumeration).
    #[serde(default)]
    pub enum_ids: [i32; EnumType::ALL.len()],
    /// Probe positions (−1 = automatic).
    pub probe_position: [f64; PROBES],
    /// Input: cumulative charge energy.
    pub charge_energy: f64,
    /// Input: right wall velocity.
    pub wall_velocity: f64,
}

fn planar_value() -> i32 {
    variables::geometry_value(Geometry::Planar)
}
fn order_one() -> i32 {
    1
}
fn van_leer_value() -> i32 {
    variables::limiter_value(crate::config::Limiter::VanLeer)
}
fn tnt_value() -> i32 {
    variables::charge_model_value(ChargeModel::Tnt)
}
fn one() -> f64 {
    1.0
}
fn auto_radius() -> f64 {
    AUTO_RADIUS
}

impl Values {
    /// All start values, read from the table.
    pub fn from_table() -> Self {
        let mut v = Values {
            scene: 0,
            riemann_solver: 0,
            mode: 0,
            particles: 0,
            threads: 0,
            cfl: 0.0,
            gamma: 0.0,
            geometry: 0,
            order: 0,
            limiter: 0,
            left: [0.0; 3],
            right: [0.0; 3],
            diaphragm_position: 0.0,
            charge_width: 0.0,
            ambient_density: 0.0,
            ambient_pressure: 0.0,
            tube_length: 0.0,
            charge_model: 0,
            charge_mass: 0.0,
            charge_radius: 0.0,
            wall_standoff: 0.0,
            enum_ids: [0; EnumType::ALL.len()],
            probe_position: [0.0; PROBES],
            charge_energy: 0.0,
            wall_velocity: 0.0,
        };
        for d in variables::variables() {
            match d.kind {
                Kind::Real { start: Some(s), .. } => *v.real_mut(d.var).expect("Real start value of a settable variable") = s,
                Kind::Integer { start: Some(s), .. } | Kind::Enumeration { start: s, .. } if d.causality != Causality::Output => {
                    *v.int_mut(d.var).expect("Integer start value of a settable variable") = s
                }
                _ => {}
            }
        }
        v
    }

    /// The storage of a settable Real (parameters and inputs); None for outputs and Integers.
    pub fn real_mut(&mut self, var: Var) -> Option<&mut f64> {
        Some(match var {
            Var::Cfl => &mut self.cfl,
            Var::Gamma => &mut self.gamma,
            Var::LeftDensity => &mut self.left[0],
            Var::LeftVelocity => &mut self.left[1],
            Var::LeftPressure => &mut self.left[2],
            Var::RightDensity => &mut self.right[0],
            Var::RightVelocity => &mut self.right[1],
            Var::RightPressure => &mut self.right[2],
            Var::DiaphragmPosition => &mut self.diaphragm_position,
            Var::ChargeWidth => &mut self.charge_width,
            Var::AmbientDensity => &mut self.ambient_density,
            Var::AmbientPressure => &mut self.ambient_pressure,
            Var::TubeLength => &mut self.tube_length,
            Var::ChargeMass => &mut self.charge_mass,
            Var::ChargeRadius => &mut self.charge_radius,
            Var::WallStandoff => &mut self.wall_standoff,
            Var::ProbePosition(k) => &mut self.probe_position[k],
            Var::ChargeEnergy => &mut self.charge_energy,
            Var::WallVelocity => &mut self.wall_velocity,
            Var::Scene
            | Var::RiemannSolver
            | Var::Mode
            | Var::Particles
            | Var::Threads
            | Var::Geometry
            | Var::Order
            | Var::Limiter
            | Var::ChargeModel
            | Var::EnumId(_)
            | Var::TotalMass
            | Var::TotalMomentum
            | Var::TotalEnergy
            | Var::InterfacePosition
            | Var::ParticleCount
            | Var::StepCount
            | Var::ClippedPairs
            | Var::WallPressure
            | Var::WallPeakPressure
            | Var::WallImpulse
            | Var::WallArrivalTime
            | Var::WallPosition
            | Var::WallWork
            | Var::Probe(..) => return None,
        })
    }

    /// The storage of a settable Integer or Enumeration; None otherwise.
    pub fn int_mut(&mut self, var: Var) -> Option<&mut i32> {
        Some(match var {
            Var::Scene => &mut self.scene,
            Var::RiemannSolver => &mut self.riemann_solver,
            Var::Mode => &mut self.mode,
            Var::Particles => &mut self.particles,
            Var::Threads => &mut self.threads,
            Var::Geometry => &mut self.geometry,
            Var::Order => &mut self.order,
            Var::Limiter => &mut self.limiter,
            Var::ChargeModel => &mut self.charge_model,
            Var::EnumId(t) => &mut self.enum_ids[t.index()],
            Var::Cfl
            | Var::Gamma
            | Var::LeftDensity
            | Var::LeftVelocity
            | Var::LeftPressure
            | Var::RightDensity
            | Var::RightVelocity
            | Var::RightPressure
            | Var::DiaphragmPosition
            | Var::ChargeWidth
            | Var::AmbientDensity
            | Var::AmbientPressure
            | Var::TubeLength
            | Var::ChargeMass
            | Var::ChargeRadius
            | Var::WallStandoff
            | Var::ProbePosition(_)
            | Var::ChargeEnergy
            | Var::WallVelocity
            | Var::TotalMass
            | Var::TotalMomentum
            | Var::TotalEnergy
            | Var::InterfacePosition
            | Var::ParticleCount
            | Var::StepCount
            | Var::ClippedPairs
            | Var::WallPressure
            | Var::WallPeakPressure
            | Var::WallImpulse
            | Var::WallArrivalTime
            | Var::WallPosition
            | Var::WallWork
            | Var::Probe(..) => return None,
        })
    }

    /// The values with every Integer twin that is set (≠ 0) in place of its Enumeration. A
    /// twin and its Enumeration that are both set (the Enumeration away from its start value)
    /// to different items are an error naming both.
    pub fn resolved(&self) -> Result<Values, String> {
        let mut out = self.clone();
        for ty in EnumType::ALL {
            let id = self.enum_ids[ty.index()];
            if id == 0 {
                continue;
            }
            let d = variables::variables().iter().find(|d| d.var == ty.var()).expect("the Enumeration parameter is in the table");
            let Kind::Enumeration { start, .. } = d.kind else { unreachable!("an Enumeration") };
            let slot = out.int_mut(ty.var()).expect("a settable Enumeration");
            if *slot != start && *slot != id {
                return Err(format!(
                    "{} = {id} and {} = {} disagree: set one of them (leave {} = 0 or {} = {start}, its start value) or both to the same item",
                    ty.twin_name(),
                    d.name,
                    *slot,
                    ty.twin_name(),
                    d.name
                ));
            }
            *slot = id;
        }
        Ok(out)
    }

    /// The scene.
    pub fn scene_kind(&self) -> SceneKind {
        scene_of(self.scene).unwrap_or(SceneKind::Charge)
    }
}

/// Check a Real against the table's type and range. The message names the variable, the
/// value and the allowed range.
pub fn check_real(d: &VarDef, x: f64) -> Result<(), String> {
    let Kind::Real { min, min_exclusive, max, .. } = d.kind else {
        return Err(format!("{} (VR {}) is not a Real; use fmi2SetInteger", d.name, d.vr));
    };
    if !x.is_finite() {
        return Err(format!("{} = {x} is not a finite number", d.name));
    }
    let range = || {
        let lo = match min {
            Some(m) if min_exclusive => format!("> {m}"),
            Some(m) => format!(">= {m}"),
            None => String::new(),
        };
        let hi = max.map(|m| format!("<= {m}")).unwrap_or_default();
        [lo, hi].into_iter().filter(|s| !s.is_empty()).collect::<Vec<_>>().join(" and ")
    };
    if let Some(m) = min
        && (x < m || (min_exclusive && x == m))
    {
        return Err(format!("{} = {x} is out of range (allowed: {})", d.name, range()));
    }
    if let Some(m) = max
        && x > m
    {
        return Err(format!("{} = {x} is out of range (allowed: {})", d.name, range()));
    }
    Ok(())
}

/// Check an Integer or Enumeration value against the table.
pub fn check_int(d: &VarDef, x: i32) -> Result<(), String> {
    match d.kind {
        Kind::Integer { min, max, .. } => {
            if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
                return Err(format!(
                    "{} = {x} is out of range (allowed: {} <= {} <= {})",
                    d.name,
                    min.map(|m| m.to_string()).unwrap_or("-inf".into()),
                    d.name,
                    max.map(|m| m.to_string()).unwrap_or("inf".into())
                ));
            }
            Ok(())
        }
        Kind::Enumeration { ty, .. } => {
            if ty.contains(x) {
                Ok(())
            } else {
                let items: Vec<String> = ty.items().iter().map(|i| format!("{}={}", i.value, i.name)).collect();
                Err(format!("{} = {x} is not an item of {} ({})", d.name, ty.type_name(), items.join(", ")))
            }
        }
        Kind::Real { .. } => Err(format!("{} (VR {}) is a Real; use fmi2SetReal", d.name, d.vr)),
    }
}

/// Outputs of one probe.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct ProbeOutputs {
    /// Pressure.
    pub pressure: f64,
    /// Density.
    pub density: f64,
    /// Velocity.
    pub velocity: f64,
    /// Peak pressure.
    pub peak_pressure: f64,
    /// Positive-phase impulse.
    pub impulse: f64,
    /// Arrival time (−1 before).
    pub arrival_time: f64,
    /// First positive phase duration (time since arrival while it goes on, −1 before).
    pub positive_duration: f64,
    /// Peak underpressure of the following negative phase (a magnitude, 0 before it).
    pub peak_underpressure: f64,
    /// Negative impulse of that phase (a magnitude).
    pub negative_impulse: f64,
    /// Duration of that phase (time since its start while it goes on, −1 before).
    pub negative_duration: f64,
}

/// All outputs at a communication point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Outputs {
    /// Σ m.
    pub total_mass: f64,
    /// Σ m u.
    pub total_momentum: f64,
    /// Σ m E.
    pub total_energy: f64,
    /// First interface, −1 if none.
    pub interface_position: f64,
    /// Right wall: the face pressure of the last substep; free right end: the pressure at
    /// the last particle.
    pub wall_pressure: f64,
    /// Largest wall pressure (0 without a right wall).
    #[serde(default)]
    pub wall_peak_pressure: f64,
    /// Positive-phase impulse of the wall overpressure (0 without a right wall).
    #[serde(default)]
    pub wall_impulse: f64,
    /// Arrival time at the wall (−1 before or without a right wall).
    #[serde(default)]
    pub wall_arrival_time: f64,
    /// Position of the right wall (0 without one).
    #[serde(default)]
    pub wall_position: f64,
    /// Work of the gas on the right wall per unit area, Σ p* u_w Δt (0 without one).
    #[serde(default)]
    pub wall_work: f64,
    /// Particle count.
    pub particle_count: i32,
    /// Substeps.
    pub step_count: i32,
    /// Clipped pairs.
    pub clipped_pairs: i32,
    /// Per probe.
    pub probes: [ProbeOutputs; PROBES],
}

/// Read any variable: parameters and inputs from `values`, outputs from `outputs`.
pub fn get_real(var: Var, values: &Values, outputs: &Outputs) -> Option<f64> {
    Some(match var {
        Var::Cfl => values.cfl,
        Var::Gamma => values.gamma,
        Var::LeftDensity => values.left[0],
        Var::LeftVelocity => values.left[1],
        Var::LeftPressure => values.left[2],
        Var::RightDensity => values.right[0],
        Var::RightVelocity => values.right[1],
        Var::RightPressure => values.right[2],
        Var::DiaphragmPosition => values.diaphragm_position,
        Var::ChargeWidth => values.charge_width,
        Var::AmbientDensity => values.ambient_density,
        Var::AmbientPressure => values.ambient_pressure,
        Var::TubeLength => values.tube_length,
        Var::ChargeMass => values.charge_mass,
        Var::ChargeRadius => values.charge_radius,
        Var::WallStandoff => values.wall_standoff,
        Var::ProbePosition(k) => values.probe_position[k],
        Var::ChargeEnergy => values.charge_energy,
        Var::WallVelocity => values.wall_velocity,
        Var::TotalMass => outputs.total_mass,
        Var::TotalMomentum => outputs.total_momentum,
        Var::TotalEnergy => outputs.total_energy,
        Var::InterfacePosition => outputs.interface_position,
        Var::WallPressure => outputs.wall_pressure,
        Var::WallPeakPressure => outputs.wall_peak_pressure,
        Var::WallImpulse => outputs.wall_impulse,
        Var::WallArrivalTime => outputs.wall_arrival_time,
        Var::WallPosition => outputs.wall_position,
        Var::WallWork => outputs.wall_work,
        Var::Probe(k, f) => {
            let p = &outputs.probes[k];
            match f {
                ProbeField::Pressure => p.pressure,
                ProbeField::Density => p.density,
                ProbeField::Velocity => p.velocity,
                ProbeField::PeakPressure => p.peak_pressure,
                ProbeField::Impulse => p.impulse,
                ProbeField::ArrivalTime => p.arrival_time,
                ProbeField::PositiveDuration => p.positive_duration,
                ProbeField::PeakUnderpressure => p.peak_underpressure,
                ProbeField::NegativeImpulse => p.negative_impulse,
                ProbeField::NegativeDuration => p.negative_duration,
            }
        }
        Var::Scene
        | Var::RiemannSolver
        | Var::Mode
        | Var::Particles
        | Var::Threads
        | Var::Geometry
        | Var::Order
        | Var::Limiter
        | Var::ChargeModel
        | Var::EnumId(_)
        | Var::ParticleCount
        | Var::StepCount
        | Var::ClippedPairs => {
            return None;
        }
    })
}

/// Read an Integer or Enumeration variable.
pub fn get_int(var: Var, values: &Values, outputs: &Outputs) -> Option<i32> {
    Some(match var {
        Var::Scene => values.scene,
        Var::RiemannSolver => values.riemann_solver,
        Var::Mode => values.mode,
        Var::Particles => values.particles,
        Var::Threads => values.threads,
        Var::Geometry => values.geometry,
        Var::Order => values.order,
        Var::Limiter => values.limiter,
        Var::ChargeModel => values.charge_model,
        Var::EnumId(t) => values.enum_ids[t.index()],
        Var::ParticleCount => outputs.particle_count,
        Var::StepCount => outputs.step_count,
        Var::ClippedPairs => outputs.clipped_pairs,
        Var::Cfl
        | Var::Gamma
        | Var::LeftDensity
        | Var::LeftVelocity
        | Var::LeftPressure
        | Var::RightDensity
        | Var::RightVelocity
        | Var::RightPressure
        | Var::DiaphragmPosition
        | Var::ChargeWidth
        | Var::AmbientDensity
        | Var::AmbientPressure
        | Var::TubeLength
        | Var::ChargeMass
        | Var::ChargeRadius
        | Var::WallStandoff
        | Var::ProbePosition(_)
        | Var::ChargeEnergy
        | Var::WallVelocity
        | Var::TotalMass
        | Var::TotalMomentum
        | Var::TotalEnergy
        | Var::InterfacePosition
        | Var::WallPressure
        | Var::WallPeakPressure
        | Var::WallImpulse
        | Var::WallArrivalTime
        | Var::WallPosition
        | Var::WallWork
        | Var::Probe(..) => return None,
    })
}

/// Base type of a VR's variable, for error messages.
pub fn base_of(d: &VarDef) -> BaseType {
    d.kind.base()
}

// ---------------------------------------------------------------------------------------
// Probes: the library's (crate::probes); the FMU keeps no history.
// ---------------------------------------------------------------------------------------

pub use crate::probes::{ARRIVAL_FRACTION, sample};

/// The FMU outputs of one library probe.
fn probe_outputs(p: &BlastProbe) -> ProbeOutputs {
    let last = p.last();
    ProbeOutputs {
        pressure: last.p,
        density: last.rho,
        velocity: last.u,
        peak_pressure: p.peak_pressure(),
        impulse: p.impulse(),
        arrival_time: p.arrival_time(),
        positive_duration: p.positive_duration(),
        peak_underpressure: p.peak_underpressure(),
        negative_impulse: p.negative_impulse(),
        negative_duration: p.negative_duration(),
    }
}

/// A running scene: the simulation, its probes and the energy bookkeeping of the charge.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Run {
    /// The simulation.
    pub sim: Simulation,
    /// Which scene.
    pub kind: SceneKind,
    /// Material of the charge (charge scene).
    pub charge_material: Option<u16>,
    /// Ambient pressure of the probe overpressures.
    pub ambient: f64,
    /// Tube scenes model only the gas their waves reach up to this time.
    pub modelled_until: Option<f64>,
    /// The probes (sampled after every substep, no history kept).
    pub probes: [BlastProbe; PROBES],
    /// Charge energy released into the gas so far (J/m²).
    pub released: f64,
    /// Has the scene a right wall?
    pub right_wall: bool,
    /// The gauge on the right wall (scenes with one), fed the face pressure every substep.
    #[serde(default)]
    pub wall_gauge: Option<BlastProbe>,
    /// Messages for the log at initialisation (info).
    #[serde(default)]
    pub notes: Vec<String>,
}

/// Is the scene a free-end shock tube whose particle range is sized by its end time?
/// Is the scene one of the radial blasts (x is the radius, geometry any)?
fn is_blast(kind: SceneKind) -> bool {
    matches!(kind, SceneKind::Sedov | SceneKind::FreeAir)
}

fn sized_by_end_time(kind: SceneKind) -> bool {
    !matches!(kind, SceneKind::WoodwardColella | SceneKind::Charge)
}

/// Automatic probe positions over the window (a, b).
pub fn auto_probe(k: usize, a: f64, b: f64) -> f64 {
    a + (k as f64 + 0.5) * (b - a) / PROBES as f64
}

impl Run {
    /// Build the scene from the parameter values, place the probes, deposit the initial
    /// charge energy. Errors name the offending parameter.
    pub fn new(v: &Values, start_time: f64, stop_time: Option<f64>) -> Result<Run, String> {
        let v = &v.resolved()?;
        let kind = scene_of(v.scene).ok_or_else(|| format!("scene = {} is not a scene", v.scene))?;
        let solver = solver_of(v.riemann_solver).ok_or_else(|| format!("riemann_solver = {} is not a solver", v.riemann_solver))?;
        let mode = mode_of(v.mode).ok_or_else(|| format!("mode = {} is not a mode", v.mode))?;
        let limiter = limiter_of(v.limiter).ok_or_else(|| format!("limiter = {} is not a limiter", v.limiter))?;
        let order = u8::try_from(v.order).map_err(|_| format!("order = {} is out of range (1 or 2)", v.order))?;
        let config = SchemeConfig { solver, mode, cfl: v.cfl, order, limiter, ..Default::default() };
        if mode == crate::config::Mode::Paper && (order != 1 || solver == RiemannSolverKind::Hllc) {
            // The defaults (order 2, hllc) are not the paper's scheme: say what to set.
            return Err(format!(
                "mode = {} (paper) is the paper's first-order scheme: set order = 1 (got {}) and riemann_solver = {}, {} or {} (llf, hll, exact; got {}, {})",
                v.mode,
                v.order,
                variables::solver_value(RiemannSolverKind::Llf),
                variables::solver_value(RiemannSolverKind::Hll),
                variables::solver_value(RiemannSolverKind::Exact),
                v.riemann_solver,
                solver.name()
            ));
        }
        config.validate().map_err(|e| e.to_string())?;
        let geometry = geometry_of(v.geometry).ok_or_else(|| format!("geometry = {} is not a geometry", v.geometry))?;
        let charge_model =
            charge_model_of(v.charge_model).ok_or_else(|| format!("charge.model = {} is not a charge model", v.charge_model))?;
        if !is_blast(kind) && geometry != Geometry::Planar {
            return Err(format!(
                "geometry = {} ({}) but scene {} is planar: set geometry = {} (planar); only sedov and free_air take other geometries",
                v.geometry,
                geometry.name(),
                kind.name(),
                variables::geometry_value(Geometry::Planar)
            ));
        }
        if v.wall_standoff != 0.0 && kind != SceneKind::FreeAir {
            return Err(format!(
                "wall.standoff = {} but scene {} takes no wall at standoff (allowed: 0; > 0 only for free_air)",
                v.wall_standoff,
                kind.name()
            ));
        }
        let mut notes = Vec::new();
        let blast = if is_blast(kind) {
            let tnt = kind == SceneKind::FreeAir && charge_model == ChargeModel::Tnt;
            if tnt {
                notes.push(format!(
                    "free_air with charge.model = tnt: the energy comes from the JWL products of charge.mass = {} {}; the charge_energy input ({}) is ignored",
                    v.charge_mass,
                    geometry.mass_unit(),
                    v.charge_energy
                ));
            }
            let free_air = kind == SceneKind::FreeAir;
            if free_air && v.particles > 100 {
                notes.push(format!(
                    "free_air with particles = {}: that many shells across the charge radius; the cost grows like N^2 (1 kg TNT to Z = 20 takes 17 CPU s at 20 and 75 s at 40)",
                    v.particles
                ));
            }
            if !free_air {
                notes.push(format!(
                    "sedov: the gas is rho0 = 1 with p0 = 1e-6 E/R^j; ambient.density ({}) and ambient.pressure ({}) are not used",
                    v.ambient_density, v.ambient_pressure
                ));
            }
            if free_air && !tnt && !(v.charge_radius == AUTO_RADIUS || (v.charge_radius.is_finite() && v.charge_radius > 0.0)) {
                return Err(format!("charge.radius = {} is out of range (allowed: > 0, or -1 for automatic)", v.charge_radius));
            }
            let explicit: Vec<f64> = v.probe_position.iter().copied().filter(|&x| x != AUTO_PROBE).collect();
            for (k, &x) in v.probe_position.iter().enumerate() {
                if x != AUTO_PROBE && !(x.is_finite() && x > 0.0) {
                    return Err(format!("probe[{}].position = {x} is out of range (allowed: a radius > 0, or -1 for automatic)", k + 1));
                }
            }
            BlastSpec {
                geometry,
                charge_model,
                charge_mass: v.charge_mass,
                charge_radius: (free_air && !tnt && v.charge_radius != AUTO_RADIUS).then_some(v.charge_radius),
                charge_energy: (!tnt).then_some(v.charge_energy),
                probe_radii: (!explicit.is_empty()).then_some(explicit),
                ambient_density: free_air.then_some(v.ambient_density),
                ambient_pressure: free_air.then_some(v.ambient_pressure),
                far_spacing: None,
                wall_standoff: (free_air && v.wall_standoff != 0.0).then_some(v.wall_standoff),
            }
        } else {
            BlastSpec::default()
        };
        let duration = stop_time.map(|s| s - start_time);
        // Tube scenes size their particle range by the end time: give them the experiment's
        // duration. The others do not depend on it; a t_end that matches no tabulated
        // reference keeps `build` from preparing a reference the FMU never uses.
        let t_end = if sized_by_end_time(kind) { duration.filter(|d| *d > 0.0) } else { Some(f64::MAX) };
        let params = SceneParams {
            particles: usize::try_from(v.particles).map_err(|_| format!("particles = {} is out of range", v.particles))?,
            gamma: v.gamma,
            t_end,
            riemann: RiemannSpec { left: v.left, right: v.right, x0: v.diaphragm_position },
            charge: ChargeSpec {
                width: v.charge_width,
                ambient_density: v.ambient_density,
                ambient_pressure: v.ambient_pressure,
                tube_length: v.tube_length,
            },
            eta: config.eta,
            blast,
            layout: None,
            piston_velocity: None,
        };
        let mut scene = scenes::build(kind, &params).map_err(|e| match e {
            SolverError::InvalidConfig { field, value, allowed } if field == "wall_standoff" => {
                format!("wall.standoff = {value} m is out of range for this free_air charge (allowed: {allowed})")
            }
            e => e.to_string(),
        })?;
        let (a, b) = if kind == SceneKind::Charge { (v.charge_width, v.tube_length) } else { scene.window };
        let (lo, hi) = if kind == SceneKind::Charge { (0.0, v.tube_length) } else { scene.window };
        // Radial scenes: automatic probe k at k/8 of the farthest probe radius of the scene
        // (the explicit ones if any, else the scene's defaults).
        let r_far = scene.probes.iter().copied().fold(0.0, f64::max);
        let mut xs = [0.0; PROBES];
        for (k, x) in xs.iter_mut().enumerate() {
            let given = v.probe_position[k];
            *x = if given != AUTO_PROBE {
                given
            } else if is_blast(kind) {
                r_far * (k + 1) as f64 / PROBES as f64
            } else {
                auto_probe(k, a, b)
            };
            if given != AUTO_PROBE && !(given >= lo && given <= hi) {
                return Err(format!(
                    "probe[{}].position = {given} lies outside the {} domain [{lo}, {hi}] (use -1 for automatic placement)",
                    k + 1,
                    kind.name()
                ));
            }
        }
        let right_wall = matches!(scene.setup.boundaries.right, crate::boundary::End::Wall { .. });
        if v.wall_velocity != 0.0 && !right_wall {
            return Err(format!("wall_velocity = {} but scene {} has no right wall (it must stay 0)", v.wall_velocity, kind.name()));
        }
        scene.setup.time = start_time;
        let mut sim = Simulation::new(scene.setup, config).map_err(|e| e.to_string())?;
        if right_wall && v.wall_velocity != 0.0 {
            sim.set_wall_velocity(false, v.wall_velocity).map_err(|e| e.to_string())?;
        }
        if let Some(m) = scene.charge_material
            && v.charge_energy > 0.0
        {
            sim.deposit_energy(m, v.charge_energy).map_err(|e| e.to_string())?;
        }
        let ambient = scene.ambient_pressure;
        let probes: [BlastProbe; PROBES] = crate::probes::probes_at(&sim, &xs, ambient, false)
            .map_err(|e| e.to_string())?
            .try_into()
            .map_err(|_| "internal error: one probe per position expected".to_string())?;
        let wall_gauge = if right_wall { Some(crate::probes::wall_gauge(&sim, ambient, false).map_err(|e| e.to_string())?) } else { None };
        Ok(Run {
            sim,
            kind,
            charge_material: scene.charge_material,
            ambient,
            modelled_until: if sized_by_end_time(kind) { Some(start_time + scene.t_end) } else { None },
            probes,
            released: v.charge_energy,
            right_wall,
            wall_gauge,
            notes,
        })
    }

    /// Advance to `target`, releasing the charge energy rise up to `charge_energy` uniformly
    /// over the step and moving the right wall at `wall_velocity`. On error the run is left
    /// part-way: callers step a clone.
    pub fn step(&mut self, target: f64, charge_energy: f64, wall_velocity: f64) -> Result<AdvanceReport, SolverError> {
        let h = target - self.sim.time();
        let rise = charge_energy - self.released;
        if let Some(m) = self.charge_material
            && rise > 0.0
        {
            self.sim.set_heating(Some(Heating { material: m, power: rise / h }))?;
        }
        if self.right_wall {
            self.sim.set_wall_velocity(false, wall_velocity)?;
        }
        let rep = crate::probes::advance_with_gauges(&mut self.sim, target, &mut self.probes, self.wall_gauge.as_mut())?;
        self.sim.set_heating(None)?;
        self.released = charge_energy;
        Ok(rep)
    }

    /// The outputs now.
    pub fn outputs(&self) -> Outputs {
        let sim = &self.sim;
        let t = sim.totals();
        let st = sim.stats();
        let n = sim.particles().len();
        let clamp = |x: u64| i32::try_from(x).unwrap_or(i32::MAX);
        let wall = match (sim.boundaries().right, &self.wall_gauge) {
            (crate::boundary::End::Wall { position, .. }, Some(g)) => Some((position, g)),
            _ => None,
        };
        let wall_pressure = match wall {
            // Before the first substep there is no face pressure yet: that of the particle
            // next to the wall (the gas is at rest there).
            Some(_) => sim.wall_pressure(false).unwrap_or_else(|| if n > 0 { sim.pressure(n - 1) } else { 0.0 }),
            None if n > 0 => sample(sim, sim.particles().x[n - 1][0]).p,
            None => 0.0,
        };
        Outputs {
            total_mass: t.mass,
            total_momentum: t.momentum,
            total_energy: t.energy,
            interface_position: sim.interface_positions().first().copied().unwrap_or(-1.0),
            wall_pressure,
            wall_peak_pressure: wall.map_or(0.0, |(_, g)| g.peak_pressure().max(wall_pressure)),
            wall_impulse: wall.map_or(0.0, |(_, g)| g.impulse()),
            wall_arrival_time: wall.map_or(-1.0, |(_, g)| g.arrival_time()),
            wall_position: wall.map_or(0.0, |(x, _)| x),
            wall_work: wall.map_or(0.0, |_| sim.wall_load(true).work),
            particle_count: clamp(n as u64),
            step_count: clamp(st.steps),
            clipped_pairs: clamp(st.clipped_pairs),
            probes: std::array::from_fn(|k| probe_outputs(&self.probes[k])),
        }
    }
}

/// Is this solver error a failed step (→ fmi2Discard) rather than a usage error?
pub fn is_step_failure(e: &SolverError) -> bool {
    matches!(e, SolverError::NonPhysicalState { .. } | SolverError::StepSizeTooSmall { .. })
}
