//! The FMU's model in plain Rust, without any FFI: parameter and input values, the running
//! simulation with its probes, and the outputs. Only the public solver API is used
//! ([`crate::scenes::build`], [`crate::scenes::probe_positions`], [`Simulation`]): the
//! variables are mapped to [`SceneParams`] here, every rule of how a scene is built lives in
//! [`crate::scenes`]. Get/set dispatch goes through the [`variables::Access`] of each row of
//! the table. Errors are [`SolverError`]s up to the FMI boundary ([`fmi_message`]).

use super::variables::{
    self, AUTO_PROBE, AUTO_RADIUS, BaseType, Causality, EnumType, Kind, PROBES, Var, VarDef, charge_model_of, geometry_of, limiter_of,
    mode_of, scene_of, solver_of,
};
use crate::boundary::Side;
use crate::config::SchemeConfig;
use crate::error::{SolverError, shown};
use crate::geometry::Geometry;
use crate::probes::BlastProbe;
use crate::riemann::RiemannSolverKind;
use crate::scenes::{self, ChargeSpec, RiemannSpec, SceneKind, SceneParams};
use crate::scenes::{AfterburnSpec, BlastSpec, ChargeModel};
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
    /// free_air tnt: afterburn energy per unit charge volume (0 = none).
    #[serde(default)]
    pub afterburn_energy: f64,
    /// free_air tnt: start of the afterburn release.
    #[serde(default)]
    pub afterburn_start: f64,
    /// free_air tnt: end of the afterburn release.
    #[serde(default)]
    pub afterburn_end: f64,
    /// free_air tnt: 1 = detonate the charge from its centre (programmed burn), 0 = release
    /// the products at rest, −1 = the scene's default (the burn for tnt).
    #[serde(default = "auto_burn")]
    pub programmed_burn: i32,
    /// Step budget of the run, as the command line's `--max-steps`.
    pub max_steps: i32,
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

fn auto_burn() -> i32 {
    -1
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
            afterburn_energy: 0.0,
            afterburn_start: 0.0,
            afterburn_end: 0.0,
            programmed_burn: -1,
            max_steps: 0,
            enum_ids: [0; EnumType::ALL.len()],
            probe_position: [0.0; PROBES],
            charge_energy: 0.0,
            wall_velocity: 0.0,
        };
        for d in variables::variables() {
            match d.kind {
                Kind::Real { start: Some(s), .. } => *d.access.real_mut(&mut v).expect("Real start value of a settable variable") = s,
                Kind::Integer { start: Some(s), .. } | Kind::Enumeration { start: s, .. } if d.causality != Causality::Output => {
                    *d.access.int_mut(&mut v).expect("Integer start value of a settable variable") = s
                }
                _ => {}
            }
        }
        v
    }

    /// The storage of a settable Real (parameters and inputs); None for outputs and Integers.
    pub fn real_mut(&mut self, var: Var) -> Option<&mut f64> {
        variables::by_var(var).access.real_mut(self)
    }

    /// The storage of a settable Integer or Enumeration; None otherwise.
    pub fn int_mut(&mut self, var: Var) -> Option<&mut i32> {
        variables::by_var(var).access.int_mut(self)
    }

    /// The values with every Integer twin that is set (≠ 0) in place of its Enumeration. A
    /// twin and its Enumeration that are both set (the Enumeration away from its start value)
    /// to different items are an error naming both. An Enumeration written with its start
    /// value counts as not set: masters that write every start value (Simulink's parameter
    /// dialog, fmpy's `apply_default_start_values`) must still be able to choose through the
    /// twin.
    pub fn resolved(&self) -> Result<Values, SolverError> {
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
                return Err(SolverError::Conflict(format!(
                    "{} = {id} and {} = {} disagree: set one of them (leave {} = 0 or {} = {start}, its start value) or both to the same item",
                    ty.twin_name(),
                    d.name,
                    *slot,
                    ty.twin_name(),
                    d.name
                )));
            }
            *slot = id;
        }
        Ok(out)
    }

    /// The scene.
    pub fn scene_kind(&self) -> SceneKind {
        scene_of(self.scene).unwrap_or(scenes::DEFAULT_SCENE)
    }
}

/// The allowed range of a Real of the table, in words (`> 0 and <= 1`).
fn real_range(d: &VarDef) -> String {
    let Kind::Real { min, min_exclusive, max, .. } = d.kind else { return String::new() };
    let lo = match min {
        Some(m) if min_exclusive => format!("> {m}"),
        Some(m) => format!(">= {m}"),
        None => String::new(),
    };
    let hi = max.map(|m| format!("<= {m}")).unwrap_or_default();
    [lo, hi].into_iter().filter(|s| !s.is_empty()).collect::<Vec<_>>().join(" and ")
}

/// Check a Real against the table's type and range. The error names the variable, the value
/// and the allowed range.
pub fn check_real(d: &VarDef, x: f64) -> Result<(), SolverError> {
    let Kind::Real { min, min_exclusive, max, .. } = d.kind else {
        return Err(SolverError::Unsupported(format!("{} (VR {}) is not a Real; use fmi2SetInteger", d.name, d.vr)));
    };
    if !x.is_finite() || min.is_some_and(|m| x < m || (min_exclusive && x == m)) || max.is_some_and(|m| x > m) {
        let range = real_range(d);
        return Err(SolverError::invalid(&d.name, x, if range.is_empty() { "a finite number".to_string() } else { range }));
    }
    Ok(())
}

/// Check an Integer or Enumeration value against the table.
pub fn check_int(d: &VarDef, x: i32) -> Result<(), SolverError> {
    match d.kind {
        Kind::Integer { min, max, .. } => {
            if let Some((a, b)) = variables::integer_gap(d.var)
                && (a..=b).contains(&x)
            {
                let hi = max.map(|m| m.to_string()).unwrap_or("inf".into());
                let lo = min.map(|m| m.to_string()).unwrap_or("-inf".into());
                return Err(SolverError::invalid(&d.name, x, format!("{lo}, or {} <= {} <= {hi}", b + 1, d.name)));
            }
            if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
                return Err(SolverError::invalid(
                    &d.name,
                    x,
                    format!(
                        "{} <= {} <= {}",
                        min.map(|m| m.to_string()).unwrap_or("-inf".into()),
                        d.name,
                        max.map(|m| m.to_string()).unwrap_or("inf".into())
                    ),
                ));
            }
            Ok(())
        }
        Kind::Enumeration { ty, .. } => {
            if ty.contains(x) {
                Ok(())
            } else {
                Err(SolverError::invalid(&d.name, x, enum_items(ty)))
            }
        }
        Kind::Real { .. } => Err(SolverError::Unsupported(format!("{} (VR {}) is a Real; use fmi2SetReal", d.name, d.vr))),
    }
}

/// The items of an enumeration type in words: `an item of Limiter (1=minmod, 2=van_leer, 3=mc)`.
fn enum_items(ty: EnumType) -> String {
    let items: Vec<String> = ty.items().iter().map(|i| format!("{}={}", i.value, i.name)).collect();
    format!("an item of {} ({})", ty.type_name(), items.join(", "))
}

/// Library parameter names that the FMU spells differently, with the unit its message adds.
const FMU_NAMES: [(&str, &str, &str); 2] = [("wall_standoff", "wall.standoff", " m"), ("probe_radii", "probe[k].position", "")];

/// The log line of a solver error at the FMI boundary. A bad value reads
/// `name = value is out of range (allowed: ...)` in the FMU's variable names (a NaN or an
/// infinity: `is not a finite number`); an Enumeration value that is not an item reads
/// `name = value is not an item of Type (...)`.
pub fn fmi_message(e: &SolverError) -> String {
    match e {
        SolverError::InvalidConfig { field, value, allowed } => {
            let (name, unit) =
                FMU_NAMES.iter().find(|(lib, _, _)| lib == field).map_or((field.as_str(), ""), |(_, fmu, unit)| (*fmu, *unit));
            if let Some(items) = allowed.strip_prefix("an item of ") {
                format!("{name} = {value} is not an item of {items}")
            } else if value.parse::<f64>().is_ok_and(|x| !x.is_finite()) {
                format!("{name} = {value} is not a finite number (allowed: {allowed})")
            } else {
                format!("{name} = {value}{unit} is out of range (allowed: {allowed})")
            }
        }
        SolverError::StepBudget { .. } => e.to_string().replace("raise the budget", "raise the parameter max_steps"),
        e => e.to_string(),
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
    /// Mean face pressure on the right wall over the last communication step (0 without one).
    #[serde(default)]
    pub wall_mean_pressure: f64,
    /// Particle count.
    pub particle_count: i32,
    /// Substeps.
    pub step_count: i32,
    /// Clipped pairs.
    pub clipped_pairs: i32,
    /// Per probe.
    pub probes: [ProbeOutputs; PROBES],
}

/// Read a Real variable: parameters and inputs from `values`, outputs from `outputs`; None
/// for an Integer or Enumeration.
pub fn get_real(var: Var, values: &Values, outputs: &Outputs) -> Option<f64> {
    variables::by_var(var).access.real(values, outputs)
}

/// Read an Integer or Enumeration variable; None for a Real.
pub fn get_int(var: Var, values: &Values, outputs: &Outputs) -> Option<i32> {
    variables::by_var(var).access.int(values, outputs)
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
fn probe_outputs(p: &BlastProbe, start_time: f64) -> ProbeOutputs {
    let last = p.last();
    ProbeOutputs {
        pressure: last.p,
        density: last.rho,
        velocity: last.u,
        peak_pressure: p.peak_pressure(),
        impulse: p.impulse(),
        arrival_time: absolute_arrival(p.arrival_time(), start_time),
        positive_duration: p.positive_duration(),
        peak_underpressure: p.peak_underpressure(),
        negative_impulse: p.negative_impulse(),
        negative_duration: p.negative_duration(),
    }
}

/// A solver error whose times are the run's clock, with the master's times instead.
fn master_clock(mut e: SolverError, start_time: f64) -> SolverError {
    match &mut e {
        SolverError::NonPhysicalState { time, .. } | SolverError::StepSizeTooSmall { time, .. } => *time += start_time,
        SolverError::StepBudget { time, target, .. } | SolverError::TimeBeforeCurrent { time, target } => {
            *time += start_time;
            *target += start_time;
        }
        _ => {}
    }
    e
}

/// An arrival time of the run's own clock (time since the start; −1: not arrived) as the
/// master's time: `start_time` + τ, the −1 marker kept.
fn absolute_arrival(tau: f64, start_time: f64) -> f64 {
    if tau < 0.0 { tau } else { start_time + tau }
}

/// A running scene: the simulation, its probes and the energy bookkeeping of the charge.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Run {
    /// The simulation. Its clock is the time since the experiment's start,
    /// τ = t − `start_time`: the programmed burn and the afterburn window are timed from the
    /// detonation at τ = 0, and substeps are added to τ, not to a large absolute time.
    pub sim: Simulation,
    /// The start time of fmi2SetupExperiment (s): master time t = `start_time` + τ.
    pub start_time: f64,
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
    /// May the input `wall_velocity` move the right wall? Only where it stands for a
    /// structure: charge, woodward_colella, free_air with a wall at standoff. The outer walls
    /// of sedov and of free_air without one bound the modelled range, which no wave reaches.
    pub movable_wall: bool,
    /// The gauge on the right wall (scenes with one), fed the face pressure every substep.
    #[serde(default)]
    pub wall_gauge: Option<BlastProbe>,
    /// Messages for the log at initialisation (info).
    #[serde(default)]
    pub notes: Vec<String>,
    /// Warnings for the log at initialisation: the run goes on but may not measure what it
    /// seems to (a probe inside the charge, mode paper on a supersonic start, a coarse light
    /// side); fmi2ExitInitializationMode logs them with status fmi2Warning in
    /// logStatusWarning and returns fmi2Warning.
    #[serde(default)]
    pub warnings: Vec<String>,
    /// Mean face pressure on the right wall over the last communication step (Pa):
    /// ΔI / h with I = Σ p* dt ([`crate::simulation::WallLoad::impulse`]); before the first
    /// step, the wall pressure at the start.
    #[serde(default)]
    pub wall_mean_pressure: Option<f64>,
}

impl Run {
    /// Build the scene from the parameter values, place the probes, deposit the initial
    /// charge energy. Errors name the offending parameter.
    pub fn new(v: &Values, start_time: f64, stop_time: Option<f64>) -> Result<Run, SolverError> {
        let v = &v.resolved()?;
        let item = |ty: EnumType, x: i32| SolverError::invalid(variables::by_var(ty.var()).name.as_str(), x, enum_items(ty));
        let kind = scene_of(v.scene).ok_or_else(|| item(EnumType::Scene, v.scene))?;
        let solver = solver_of(v.riemann_solver).ok_or_else(|| item(EnumType::RiemannSolver, v.riemann_solver))?;
        let mode = mode_of(v.mode).ok_or_else(|| item(EnumType::Mode, v.mode))?;
        let limiter = limiter_of(v.limiter).ok_or_else(|| item(EnumType::Limiter, v.limiter))?;
        // "default" (the start value): the scene's own, as on the command line.
        let geometry = match v.geometry {
            variables::DEFAULT_GEOMETRY => kind.defaults().geometry,
            g => geometry_of(g).ok_or_else(|| item(EnumType::Geometry, g))?,
        };
        let charge_model = charge_model_of(v.charge_model).ok_or_else(|| item(EnumType::ChargeModel, v.charge_model))?;
        let order = u8::try_from(v.order).map_err(|_| SolverError::invalid("order", v.order, "1 or 2"))?;
        let config = SchemeConfig { solver, cfl: v.cfl, order, limiter, ..SchemeConfig::for_mode(mode) };
        if mode == crate::config::Mode::Paper && (order != 1 || solver == RiemannSolverKind::Hllc) {
            // The defaults (order 2, hllc) are not the paper's scheme: say what to set, naming
            // only what is wrong.
            let mut set = Vec::new();
            if order != 1 {
                set.push(format!("order = 1 (got {})", v.order));
            }
            if solver == RiemannSolverKind::Hllc {
                set.push(format!(
                    "riemann_solver = {}, {} or {} (llf, hll, exact; got {}, {})",
                    variables::solver_value(RiemannSolverKind::Llf),
                    variables::solver_value(RiemannSolverKind::Hll),
                    variables::solver_value(RiemannSolverKind::Exact),
                    v.riemann_solver,
                    solver.name()
                ));
            }
            return Err(SolverError::Conflict(format!(
                "mode = {} (paper) is the paper's first-order scheme: set {}",
                v.mode,
                set.join(" and ")
            )));
        }
        config.validate()?;
        if scenes::check_geometry(kind, geometry).is_err() {
            return Err(SolverError::Conflict(format!(
                "geometry = {} ({}) but scene {} is planar: set geometry = {} (planar); only sedov, free_air, noh and riemann take other geometries",
                v.geometry,
                geometry.name(),
                kind.name(),
                variables::geometry_value(Geometry::Planar)
            )));
        }
        if v.wall_standoff != 0.0 && kind != SceneKind::FreeAir {
            return Err(SolverError::Conflict(format!(
                "wall.standoff = {} but scene {} takes no wall at standoff (allowed: 0; > 0 only for free_air)",
                v.wall_standoff,
                kind.name()
            )));
        }
        if v.afterburn_energy != 0.0 && !(kind == SceneKind::FreeAir && charge_model == ChargeModel::Tnt) {
            return Err(SolverError::Conflict(format!(
                "charge.afterburn_energy = {} but only free_air with charge.model = tnt has an afterburn (allowed: 0 here)",
                v.afterburn_energy
            )));
        }
        if v.programmed_burn == 1 && !(kind == SceneKind::FreeAir && charge_model == ChargeModel::Tnt) {
            return Err(SolverError::Conflict(format!(
                "charge.programmed_burn = {} but only free_air with charge.model = tnt has a programmed burn (allowed: -1 or 0 here)",
                v.programmed_burn
            )));
        }
        let given: [Option<f64>; PROBES] = std::array::from_fn(|k| Some(v.probe_position[k]).filter(|&x| x != AUTO_PROBE));
        let mut notes = Vec::new();
        // The start values (the default scene's): a note where the master left one that is
        // not this run's own default.
        let start = Values::from_table();
        if mode == crate::config::Mode::Paper && v.cfl == start.cfl && v.cfl != crate::config::PAPER_CFL {
            notes.push(format!(
                "mode = paper with cfl = {} (the start value, mode corrected's default); the paper's scheme is run at cfl = {} on the command line",
                v.cfl,
                crate::config::PAPER_CFL
            ));
        }
        if order == 1 && v.limiter != start.limiter {
            notes.push(format!(
                "limiter = {} has no effect at order = 1 (no reconstruction to limit; the command line refuses --limiter with --order 1)",
                limiter.name()
            ));
        }
        let blast = if kind.is_radial() {
            let free_air = kind == SceneKind::FreeAir;
            let tnt = free_air && charge_model == ChargeModel::Tnt;
            if tnt {
                notes.push(format!(
                    "free_air with charge.model = tnt: the energy comes from the JWL products of charge.mass = {} {}; the charge_energy input ({}) is ignored",
                    v.charge_mass,
                    geometry.mass_unit(),
                    v.charge_energy
                ));
            }
            if free_air && v.particles > 100 {
                notes.push(format!(
                    "free_air with particles = {}: that many shells across the charge radius; the cost grows like N^2 (1 kg TNT to Z = 40 takes 5 CPU s at 20 and 18 s at 40)",
                    v.particles
                ));
            }
            // The charge_energy input starts at the default scene's value; say where this
            // scene's own default (the command line's) differs and the master left it.
            let own = kind.defaults();
            if let Some(e) = own.charge_energy
                && !tnt
                && v.charge_energy == start.charge_energy
                && e != v.charge_energy
            {
                notes.push(format!(
                    "{}: charge_energy = {} {} is the start value (the default of {}); the scene's own default, as on the command line, is {e}",
                    kind.name(),
                    v.charge_energy,
                    geometry.energy_unit(),
                    scenes::DEFAULT_SCENE.name()
                ));
            }
            if !free_air {
                notes.push(format!(
                    "sedov: the gas is rho0 = 1 with p0 = 1e-6 E/R^j; ambient.density ({}) and ambient.pressure ({}) are not used",
                    v.ambient_density, v.ambient_pressure
                ));
            }
            // Range-checked whatever the model (tnt ignores it, with a note), as every value is.
            if free_air && !(v.charge_radius == AUTO_RADIUS || (v.charge_radius.is_finite() && v.charge_radius > 0.0)) {
                return Err(SolverError::invalid("charge.radius", v.charge_radius, "> 0, or -1 for automatic"));
            }
            if tnt && v.charge_radius != AUTO_RADIUS {
                notes.push(format!(
                    "charge.radius = {} is ignored by charge.model = tnt (its radius follows from charge.mass); the command line refuses --charge-radius unless the model is balloon",
                    v.charge_radius
                ));
            }
            for (k, g) in given.iter().enumerate() {
                if let Some(x) = *g
                    && !(x.is_finite() && x > 0.0)
                {
                    return Err(SolverError::invalid(format!("probe[{}].position", k + 1), x, "a radius > 0, or -1 for automatic"));
                }
            }
            let explicit: Vec<f64> = given.iter().flatten().copied().collect();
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
                // Non-zero only on free_air tnt (refused above elsewhere).
                afterburn: (v.afterburn_energy != 0.0).then_some(AfterburnSpec {
                    energy_density: v.afterburn_energy,
                    start: v.afterburn_start,
                    end: v.afterburn_end,
                }),
                // 1 only on free_air tnt (refused above elsewhere); -1: the scene's default.
                programmed_burn: (v.programmed_burn >= 0).then_some(v.programmed_burn == 1),
            }
        } else {
            BlastSpec::default()
        };
        // Scenes sized by their end time get the experiment's duration. The others do not
        // depend on it; a t_end that matches no tabulated reference keeps `build` from
        // preparing a reference the FMU never uses.
        let duration = stop_time.map(|s| s - start_time);
        let t_end = if kind.sized_by_end_time() { duration.filter(|d| *d > 0.0) } else { Some(f64::MAX) };
        let params = SceneParams {
            // (-1: the scene's default; other values as set, range-checked when set and by
            // `scenes::build`.)
            particles: match v.particles {
                variables::AUTO_PARTICLES => kind.defaults().particles,
                n => usize::try_from(n)
                    .map_err(|_| SolverError::invalid("particles", n, "-1 (the scene's default), or a resolution >= 2"))?,
            },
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
            tube_geometry: if matches!(kind, SceneKind::Noh | SceneKind::Riemann) { geometry } else { Geometry::Planar },
        };
        let scene = scenes::build(kind, &params)?;
        if kind == SceneKind::Sedov {
            // Sedov is defined by its end time: the shock radius R at t_end sets the shell
            // width R/N and p0 = 1e-6 E/R^j, so a master that gives no stop time (libcosim,
            // ecos) runs another problem than one that does (fmpy).
            let how = match duration {
                Some(d) if d > 0.0 => "the experiment's duration",
                _ => "the scene's own end time: no stop time after the start time was given",
            };
            notes.push(format!(
                "sedov is sized for t_end = {} ({how}): shells of width R/{} with R the shock radius then, outer wall at {} and p0 = 1e-6 E/R^j; another duration gives another resolution and p0, so its probe loads differ",
                scene.t_end,
                params.particles,
                crate::error::rounded(scene.window.1)
            ));
        }
        let xs = scenes::probe_positions(kind, &params, &scene, &given)?;
        let right_wall = matches!(scene.setup.boundaries.right, crate::boundary::End::Wall { .. });
        let movable_wall = (right_wall && !matches!(kind, SceneKind::Sedov | SceneKind::FreeAir)) || params.blast.wall_standoff.is_some();
        if v.wall_velocity != 0.0 && !movable_wall {
            return Err(SolverError::Conflict(no_wall_to_move(v.wall_velocity, kind)));
        }
        // (The FMU has no layout parameter: its tubes take the scene's own.)
        let mut warnings: Vec<String> = scene.spacing_warning().into_iter().collect();
        let mut sim = Simulation::new(scene.setup, config)?;
        if movable_wall && v.wall_velocity != 0.0 {
            sim.set_wall_velocity(Side::Right, v.wall_velocity)?;
        }
        if let Some(m) = scene.charge_material
            && v.charge_energy > 0.0
        {
            sim.deposit_energy(m, v.charge_energy)?;
        }
        warnings.extend(sim.paper_frame_warning());
        if kind.is_si() {
            warnings.extend(crate::probes::inside_charge(&sim, &xs).into_iter().map(|(k, x, edge)| {
                format!(
                    "probe[{}].position = {} m lies inside the charge, whose edge is at {edge:.6} m at the start: it reads the charge's own gas, not a blast arriving through the air",
                    k + 1,
                    shown(x)
                )
            }));
        }
        let ambient = scene.ambient_pressure;
        let probes: [BlastProbe; PROBES] = crate::probes::probes_at(&sim, &xs, ambient, false)?
            .try_into()
            .map_err(|_| SolverError::Unsupported("internal error: one probe per position expected".into()))?;
        let wall_gauge = if right_wall { Some(crate::probes::wall_gauge(&sim, ambient, false)?) } else { None };
        Ok(Run {
            sim,
            start_time,
            kind,
            charge_material: scene.charge_material,
            ambient,
            modelled_until: kind.sized_by_end_time().then_some(start_time + scene.t_end),
            probes,
            released: v.charge_energy,
            movable_wall,
            wall_gauge,
            notes,
            warnings,
            wall_mean_pressure: None,
        })
    }

    /// Advance to the master time `target` (the run's clock to `target` − `start_time`), releasing the charge energy rise up to `charge_energy` uniformly
    /// over the step and moving the right wall at `wall_velocity`. On error the run is left
    /// part-way: callers step a clone.
    pub fn step(&mut self, target: f64, charge_energy: f64, wall_velocity: f64) -> Result<AdvanceReport, SolverError> {
        let tau = target - self.start_time;
        let h = tau - self.sim.time();
        let rise = charge_energy - self.released;
        if let Some(m) = self.charge_material
            && rise > 0.0
        {
            self.sim.set_heating(Some(Heating { material: m, power: rise / h }))?;
        }
        if self.movable_wall {
            self.sim.set_wall_velocity(Side::Right, wall_velocity)?;
        }
        let impulse = self.sim.wall_load(Side::Right).impulse;
        let rep = crate::probes::advance_with_gauges(&mut self.sim, tau, &mut self.probes, self.wall_gauge.as_mut())
            .map_err(|e| master_clock(e, self.start_time))?;
        self.wall_mean_pressure = Some((self.sim.wall_load(Side::Right).impulse - impulse) / h);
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
            Some(_) => sim.wall_pressure(Side::Right).unwrap_or_else(|| if n > 0 { sim.pressure(n - 1) } else { 0.0 }),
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
            wall_arrival_time: wall.map_or(-1.0, |(_, g)| absolute_arrival(g.arrival_time(), self.start_time)),
            wall_position: wall.map_or(0.0, |(x, _)| x),
            wall_work: wall.map_or(0.0, |_| sim.wall_load(Side::Right).work),
            wall_mean_pressure: wall.map_or(0.0, |_| self.wall_mean_pressure.unwrap_or(wall_pressure)),
            particle_count: clamp(n as u64),
            step_count: clamp(st.steps),
            clipped_pairs: clamp(st.clipped_pairs),
            probes: std::array::from_fn(|k| probe_outputs(&self.probes[k], self.start_time)),
        }
    }
}

/// Why `wall_velocity = w` is refused for `kind`.
pub fn no_wall_to_move(w: f64, kind: SceneKind) -> String {
    let why = match kind {
        SceneKind::FreeAir => "has no wall to move without wall.standoff > 0 (its outer boundary only bounds the modelled range)",
        SceneKind::Sedov => "has no wall to move (its outer wall only bounds the modelled range)",
        _ => "has no right wall",
    };
    format!(
        "wall_velocity = {w} but scene {} {why}; it must stay 0 (allowed: charge, woodward_colella, free_air with wall.standoff > 0)",
        kind.name()
    )
}

/// Is this solver error a failed step (→ fmi2Discard) rather than a usage error?
pub fn is_step_failure(e: &SolverError) -> bool {
    matches!(e, SolverError::NonPhysicalState { .. } | SolverError::StepSizeTooSmall { .. } | SolverError::StepBudget { .. })
}
