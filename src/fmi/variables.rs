//! THE table of model variables: name, value reference, type, causality, variability,
//! initial, start, min, max, unit and description of every variable of the FMU.
//!
//! Everything else is derived from it: `modelDescription.xml` and the variable table in
//! `modelDescription/VARIABLES.md` ([`super::model_description`]), the start values of a new
//! instance ([`super::model::Values::from_table`]), the get/set dispatch (each row carries its
//! [`Access`]: the field of the values or outputs it reads and writes) and the Python tests
//! (they read value references from the XML). Start values are the library's defaults
//! ([`crate::scenes`], [`SchemeConfig::default`]), which the command line uses too.
//!
//! Value references are pinned here, never derived from the order of the entries, in one namespace across base types (docs/fmi.md §2.1), so that a
//! `fmi2SetReal` on an Integer is detected:
//!
//! | range | what |
//! |---|---|
//! | 0–29 | parameters |
//! | 31–38 | `probe[k].position`, VR = 30 + k |
//! | 40–45 | Integer twins of the Enumeration parameters, VR = 40 + position in [`EnumType::ALL`] |
//! | 100–199 | inputs |
//! | 200–299 | global outputs |
//! | 1000–1089 | probe outputs, VR = 1000 + 10 k + field (k = 1..8, field 0..9) |

use super::model::{Outputs, Values};
use crate::config::{Limiter, Mode, SchemeConfig};
use crate::geometry::Geometry;
use crate::riemann::RiemannSolverKind;
use crate::scenes::{self, BlastSpec, ChargeModel, ChargeSpec, RiemannSpec, SceneKind};
use std::collections::HashMap;
use std::sync::OnceLock;

/// Number of probes.
pub const PROBES: usize = scenes::PROBES;

/// Who sets or reads a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialisation, fixed afterwards.
    Parameter,
    /// Set by the master at any communication point.
    Input,
    /// Computed by the FMU.
    Output,
}

/// How a variable may change in time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialisation.
    Fixed,
    /// Changes only at communication points (Integer outputs).
    Discrete,
    /// Real signal.
    Continuous,
}

/// FMI `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is used as given.
    Exact,
    /// Computed by the FMU during initialisation.
    Calculated,
}

/// The enumeration types of the FMU (declared in `<TypeDefinitions>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EnumType {
    /// The scenes of [`SceneKind::ALL`].
    Scene,
    /// The solvers of [`RiemannSolverKind::ALL`].
    RiemannSolver,
    /// The modes of [`Mode::ALL`].
    Mode,
    /// The geometries of [`Geometry::ALL`].
    Geometry,
    /// The charge models of [`ChargeModel::ALL`].
    ChargeModel,
    /// The slope limiters of [`Limiter::ALL`].
    Limiter,
}

/// One item of an enumeration type.
#[derive(Debug, Clone, PartialEq)]
pub struct EnumItem {
    /// Item name (the command line spelling).
    pub name: &'static str,
    /// Integer value (1-based position in the solver's `ALL` list).
    pub value: i32,
    /// Description.
    pub description: String,
}

impl EnumType {
    /// All enumeration types, in declaration order.
    pub const ALL: [EnumType; 6] =
        [EnumType::Scene, EnumType::RiemannSolver, EnumType::Mode, EnumType::Geometry, EnumType::ChargeModel, EnumType::Limiter];

    /// Type name in the XML (`declaredType`).
    pub fn type_name(self) -> &'static str {
        match self {
            EnumType::Scene => "Scene",
            EnumType::RiemannSolver => "RiemannSolver",
            EnumType::Mode => "Mode",
            EnumType::Geometry => "Geometry",
            EnumType::ChargeModel => "ChargeModel",
            EnumType::Limiter => "Limiter",
        }
    }

    /// Description of the type.
    pub fn description(self) -> &'static str {
        match self {
            EnumType::Scene => "Initial-value problem to run",
            EnumType::RiemannSolver => "Riemann solver of the pair interaction",
            EnumType::Mode => "Scheme: corrected (the face form, frame independent, orders 1 and 2) or the paper's pair form (order 1)",
            EnumType::Geometry => "Symmetry of the problem: planar slabs, cylindrical rings or spherical shells",
            EnumType::ChargeModel => "Charge of the free_air scene",
            EnumType::Limiter => "Slope limiter of the second-order reconstruction (order = 2)",
        }
    }

    /// The items; value = 1-based position in the solver's `ALL` list.
    pub fn items(self) -> Vec<EnumItem> {
        let item = |i: usize, name: &'static str, description: String| EnumItem { name, value: i as i32 + 1, description };
        match self {
            EnumType::Scene => SceneKind::ALL.iter().enumerate().map(|(i, k)| item(i, k.name(), k.description().to_string())).collect(),
            EnumType::RiemannSolver => {
                RiemannSolverKind::ALL.iter().enumerate().map(|(i, k)| item(i, k.name(), k.citation().to_string())).collect()
            }
            EnumType::Mode => Mode::ALL
                .iter()
                .enumerate()
                .map(|(i, k)| {
                    let d = match k {
                        Mode::Corrected => "the face form: one Riemann problem per face between neighbouring particles, each particle changed by the difference of its two faces (frame independent; orders 1 and 2, every solver)",
                        Mode::Paper => "the pair form of Sirotkin & Yoh (2013): every kernel pair, weight k_ij = 2 W'_ij (order 1; llf, hll, exact)",
                    };
                    item(i, k.name(), d.to_string())
                })
                .collect(),
            EnumType::Geometry => std::iter::once(EnumItem {
                name: "default",
                value: DEFAULT_GEOMETRY,
                description: "the scene's own, as on the command line: spherical for sedov and free_air, planar for noh, riemann and every other scene (the start value)".to_string(),
            })
            .chain(Geometry::ALL.iter().enumerate().map(|(i, g)| {
                let d = match g {
                    Geometry::Planar => "plane symmetry (x >= 0 next to a wall or the centre plane); energies J/m2, masses kg/m2",
                    Geometry::Cylindrical => "line symmetry, r = distance from the axis; energies J/m, masses kg/m",
                    Geometry::Spherical => "point symmetry, r = distance from the centre; energies J, masses kg",
                };
                item(i, g.name(), d.to_string())
            }))
            .collect(),
            EnumType::ChargeModel => {
                ChargeModel::ALL.iter().enumerate().map(|(i, m)| item(i, m.name(), m.description().to_string())).collect()
            }
            EnumType::Limiter => Limiter::ALL
                .iter()
                .enumerate()
                .map(|(i, l)| {
                    let d = match l {
                        Limiter::Minmod => "minmod: the smaller one-sided slope (the most dissipative)",
                        Limiter::VanLeer => "van Leer: harmonic mean of the one-sided slopes",
                        Limiter::Mc => "monotonised central: min(2|s1|, 2|s2|, |s1 + s2|/2) (the least dissipative)",
                        Limiter::Hybrid => "per wave: MC on the sound waves (van Leer inside compressive shocks), superbee on the contact wave (the default)",
                    };
                    item(i, l.name(), d.to_string())
                })
                .collect(),
        }
    }

    /// Position in [`EnumType::ALL`].
    pub fn index(self) -> usize {
        EnumType::ALL.iter().position(|&t| t == self).expect("type in ALL")
    }

    /// The Enumeration parameter of this type.
    pub fn var(self) -> Var {
        match self {
            EnumType::Scene => Var::Scene,
            EnumType::RiemannSolver => Var::RiemannSolver,
            EnumType::Mode => Var::Mode,
            EnumType::Geometry => Var::Geometry,
            EnumType::ChargeModel => Var::ChargeModel,
            EnumType::Limiter => Var::Limiter,
        }
    }

    /// Name of its Integer twin ([`Var::EnumId`]).
    pub fn twin_name(self) -> &'static str {
        match self {
            EnumType::Scene => "scene_id",
            EnumType::RiemannSolver => "riemann_solver_id",
            EnumType::Mode => "mode_id",
            EnumType::Geometry => "geometry_id",
            EnumType::ChargeModel => "charge_model_id",
            EnumType::Limiter => "limiter_id",
        }
    }

    /// Is `v` one of the item values?
    pub fn contains(self, v: i32) -> bool {
        self.items().iter().any(|it| it.value == v)
    }

    /// The largest item value.
    pub fn max_value(self) -> i32 {
        self.items().iter().map(|it| it.value).max().expect("an Enumeration has items")
    }
}

/// Enumeration value of a scene.
pub fn scene_value(k: SceneKind) -> i32 {
    SceneKind::ALL.iter().position(|&s| s == k).expect("scene in ALL") as i32 + 1
}
/// Scene of an enumeration value.
pub fn scene_of(v: i32) -> Option<SceneKind> {
    usize::try_from(v - 1).ok().and_then(|i| SceneKind::ALL.get(i).copied())
}
/// Enumeration value of a Riemann solver.
pub fn solver_value(k: RiemannSolverKind) -> i32 {
    RiemannSolverKind::ALL.iter().position(|&s| s == k).expect("solver in ALL") as i32 + 1
}
/// Riemann solver of an enumeration value.
pub fn solver_of(v: i32) -> Option<RiemannSolverKind> {
    usize::try_from(v - 1).ok().and_then(|i| RiemannSolverKind::ALL.get(i).copied())
}
/// Enumeration value of a mode.
pub fn mode_value(k: Mode) -> i32 {
    Mode::ALL.iter().position(|&s| s == k).expect("mode in ALL") as i32 + 1
}
/// Mode of an enumeration value.
pub fn mode_of(v: i32) -> Option<Mode> {
    usize::try_from(v - 1).ok().and_then(|i| Mode::ALL.get(i).copied())
}

/// Enumeration value of a geometry.
pub fn geometry_value(g: Geometry) -> i32 {
    Geometry::ALL.iter().position(|&s| s == g).expect("geometry in ALL") as i32 + 1
}
/// Geometry of an enumeration value (None for [`DEFAULT_GEOMETRY`], which the scene resolves,
/// and for a value that is no item).
pub fn geometry_of(v: i32) -> Option<Geometry> {
    usize::try_from(v - 1).ok().and_then(|i| Geometry::ALL.get(i).copied())
}
/// The `geometry` item "default" (the start value): the scene's own geometry, as on the
/// command line ([`SceneKind::defaults`]).
pub const DEFAULT_GEOMETRY: i32 = 0;
/// Enumeration value of a limiter.
pub fn limiter_value(l: Limiter) -> i32 {
    Limiter::ALL.iter().position(|&s| s == l).expect("limiter in ALL") as i32 + 1
}
/// Limiter of an enumeration value.
pub fn limiter_of(v: i32) -> Option<Limiter> {
    usize::try_from(v - 1).ok().and_then(|i| Limiter::ALL.get(i).copied())
}
/// Enumeration value of a charge model.
pub fn charge_model_value(m: ChargeModel) -> i32 {
    ChargeModel::ALL.iter().position(|&s| s == m).expect("charge model in ALL") as i32 + 1
}
/// Charge model of an enumeration value.
pub fn charge_model_of(v: i32) -> Option<ChargeModel> {
    usize::try_from(v - 1).ok().and_then(|i| ChargeModel::ALL.get(i).copied())
}

/// Type, start value and range of a variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    /// `<Real>`.
    Real {
        /// Start value (parameters and inputs).
        start: Option<f64>,
        /// Lower bound (inclusive in the XML; exclusive in the code if `min_exclusive`).
        min: Option<f64>,
        /// The lower bound itself is not allowed (the XSD's `min` is inclusive, so this is
        /// enforced in code and stated in the description).
        min_exclusive: bool,
        /// Upper bound (inclusive).
        max: Option<f64>,
        /// Unit (declared in `<UnitDefinitions>`).
        unit: Option<&'static str>,
    },
    /// `<Integer>`.
    Integer {
        /// Start value.
        start: Option<i32>,
        /// Lower bound.
        min: Option<i32>,
        /// Upper bound.
        max: Option<i32>,
    },
    /// `<Enumeration declaredType=..>`, set and read through the Integer functions.
    Enumeration {
        /// The type.
        ty: EnumType,
        /// Start value.
        start: i32,
    },
}

/// The two base types of the get/set functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    /// `fmi2GetReal`/`fmi2SetReal`.
    Real,
    /// `fmi2GetInteger`/`fmi2SetInteger` (Integer and Enumeration).
    Integer,
}

impl Kind {
    /// The base type used by the get/set functions.
    pub fn base(&self) -> BaseType {
        match self {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } | Kind::Enumeration { .. } => BaseType::Integer,
        }
    }
}

/// The per-probe outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ProbeField {
    /// Kernel-interpolated pressure.
    Pressure,
    /// Kernel-interpolated density.
    Density,
    /// Kernel-interpolated velocity.
    Velocity,
    /// Largest pressure seen at any substep.
    PeakPressure,
    /// Positive-phase impulse ∫ (p − p_ambient) dt over the first positive phase.
    Impulse,
    /// First time p − p_ambient > 0.01 p_ambient, or −1.
    ArrivalTime,
    /// Duration of the first positive phase (time since arrival while it goes on), or −1.
    PositiveDuration,
    /// max(p_ambient − p) over the negative phase after the first positive phase (≥ 0).
    PeakUnderpressure,
    /// ∫ (p_ambient − p) dt over that negative phase (≥ 0).
    NegativeImpulse,
    /// Duration of that negative phase (time since its start while it goes on), or −1.
    NegativeDuration,
}

impl ProbeField {
    /// Read this field of probe k (0-based) from the outputs.
    pub fn getter(self) -> fn(&Outputs, usize) -> f64 {
        match self {
            ProbeField::Pressure => |o, k| o.probes[k].pressure,
            ProbeField::Density => |o, k| o.probes[k].density,
            ProbeField::Velocity => |o, k| o.probes[k].velocity,
            ProbeField::PeakPressure => |o, k| o.probes[k].peak_pressure,
            ProbeField::Impulse => |o, k| o.probes[k].impulse,
            ProbeField::ArrivalTime => |o, k| o.probes[k].arrival_time,
            ProbeField::PositiveDuration => |o, k| o.probes[k].positive_duration,
            ProbeField::PeakUnderpressure => |o, k| o.probes[k].peak_underpressure,
            ProbeField::NegativeImpulse => |o, k| o.probes[k].negative_impulse,
            ProbeField::NegativeDuration => |o, k| o.probes[k].negative_duration,
        }
    }

    /// All fields, in VR order (field index = VR offset).
    pub const ALL: [ProbeField; 10] = [
        ProbeField::Pressure,
        ProbeField::Density,
        ProbeField::Velocity,
        ProbeField::PeakPressure,
        ProbeField::Impulse,
        ProbeField::ArrivalTime,
        ProbeField::PositiveDuration,
        ProbeField::PeakUnderpressure,
        ProbeField::NegativeImpulse,
        ProbeField::NegativeDuration,
    ];
}

/// Every variable of the FMU. `usize` payloads are 0-based probe indices (probe k = index + 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum Var {
    Scene,
    RiemannSolver,
    Mode,
    Particles,
    Threads,
    Cfl,
    Gamma,
    Geometry,
    Order,
    Limiter,
    LeftDensity,
    LeftVelocity,
    LeftPressure,
    RightDensity,
    RightVelocity,
    RightPressure,
    DiaphragmPosition,
    ChargeWidth,
    AmbientDensity,
    AmbientPressure,
    TubeLength,
    ChargeModel,
    ChargeMass,
    ChargeRadius,
    WallStandoff,
    AfterburnEnergy,
    AfterburnStart,
    AfterburnEnd,
    ProgrammedBurn,
    MaxSteps,
    /// The Integer twin of the Enumeration parameter of this type.
    EnumId(EnumType),
    ProbePosition(usize),
    ChargeEnergy,
    WallVelocity,
    TotalMass,
    TotalMomentum,
    TotalEnergy,
    InterfacePosition,
    ParticleCount,
    StepCount,
    ClippedPairs,
    WallPressure,
    WallPeakPressure,
    WallImpulse,
    WallArrivalTime,
    WallPosition,
    WallWork,
    WallMeanPressure,
    Probe(usize, ProbeField),
}

/// Where the value of a variable lives: a field of [`Values`] (parameters and inputs, read
/// and written) or of [`Outputs`] (read only). `index` is passed to the accessor: the probe
/// (0-based) of the per-probe variables, the position in [`EnumType::ALL`] of an Integer
/// twin, else 0. The get/set functions of the FMU dispatch through it and nothing else.
#[derive(Clone, Copy)]
pub enum Access {
    /// A settable Real.
    Real {
        /// Read it.
        get: fn(&Values, usize) -> f64,
        /// Its storage.
        set: fn(&mut Values, usize) -> &mut f64,
        /// Passed to `get` and `set`.
        index: usize,
    },
    /// A settable Integer or Enumeration.
    Int {
        /// Read it.
        get: fn(&Values, usize) -> i32,
        /// Its storage.
        set: fn(&mut Values, usize) -> &mut i32,
        /// Passed to `get` and `set`.
        index: usize,
    },
    /// A Real output.
    OutReal {
        /// Read it.
        get: fn(&Outputs, usize) -> f64,
        /// Passed to `get`.
        index: usize,
    },
    /// An Integer output.
    OutInt {
        /// Read it.
        get: fn(&Outputs) -> i32,
    },
}

impl std::fmt::Debug for Access {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Access::Real { index, .. } => write!(f, "Real[{index}]"),
            Access::Int { index, .. } => write!(f, "Int[{index}]"),
            Access::OutReal { index, .. } => write!(f, "OutReal[{index}]"),
            Access::OutInt { .. } => write!(f, "OutInt"),
        }
    }
}

/// Two accessors are equal if they are of one kind with one index (function pointers are not
/// compared: their addresses are not unique).
impl PartialEq for Access {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Access::Real { index: a, .. }, Access::Real { index: b, .. })
            | (Access::Int { index: a, .. }, Access::Int { index: b, .. })
            | (Access::OutReal { index: a, .. }, Access::OutReal { index: b, .. }) => a == b,
            (Access::OutInt { .. }, Access::OutInt { .. }) => true,
            _ => false,
        }
    }
}

impl Access {
    /// Read a Real (parameter, input or output); None for an Integer.
    pub fn real(&self, values: &Values, outputs: &Outputs) -> Option<f64> {
        match *self {
            Access::Real { get, index, .. } => Some(get(values, index)),
            Access::OutReal { get, index } => Some(get(outputs, index)),
            Access::Int { .. } | Access::OutInt { .. } => None,
        }
    }

    /// Read an Integer or Enumeration; None for a Real.
    pub fn int(&self, values: &Values, outputs: &Outputs) -> Option<i32> {
        match *self {
            Access::Int { get, index, .. } => Some(get(values, index)),
            Access::OutInt { get } => Some(get(outputs)),
            Access::Real { .. } | Access::OutReal { .. } => None,
        }
    }

    /// The storage of a settable Real; None for outputs and Integers.
    pub fn real_mut<'a>(&self, values: &'a mut Values) -> Option<&'a mut f64> {
        match *self {
            Access::Real { set, index, .. } => Some(set(values, index)),
            _ => None,
        }
    }

    /// The storage of a settable Integer or Enumeration; None otherwise.
    pub fn int_mut<'a>(&self, values: &'a mut Values) -> Option<&'a mut i32> {
        match *self {
            Access::Int { set, index, .. } => Some(set(values, index)),
            _ => None,
        }
    }
}

/// [`Access::Real`] of a field of [`Values`] (`real!(left[0])`).
macro_rules! real {
    ($($f:tt)+) => {
        Access::Real { get: |v, _| v.$($f)+, set: |v, _| &mut v.$($f)+, index: 0 }
    };
}
/// [`Access::Int`] of a field of [`Values`].
macro_rules! int {
    ($f:ident) => {
        Access::Int { get: |v, _| v.$f, set: |v, _| &mut v.$f, index: 0 }
    };
}
/// [`Access::OutReal`] of a field of [`Outputs`].
macro_rules! out_real {
    ($f:ident) => {
        Access::OutReal { get: |o, _| o.$f, index: 0 }
    };
}
/// [`Access::OutInt`] of a field of [`Outputs`].
macro_rules! out_int {
    ($f:ident) => {
        Access::OutInt { get: |o| o.$f }
    };
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct VarDef {
    /// Where its value lives (the get/set dispatch).
    pub access: Access,
    /// Which variable (for the few rules that name one, e.g. a falling `charge_energy`).
    pub var: Var,
    /// Value reference (pinned).
    pub vr: u32,
    /// Name (FMI structured naming convention).
    pub name: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute (None for inputs).
    pub initial: Option<Initial>,
    /// Type, start, range, unit.
    pub kind: Kind,
    /// Description.
    pub description: String,
}

/// Units used by the variables: name and SI base-unit exponents (kg, m, s). Each is used by
/// some variable (a test checks it: FMI 2.0 allows unused ones, but a master lists them).
pub const UNITS: [(&str, [i32; 3]); 8] = [
    ("m", [0, 1, 0]),
    ("s", [0, 0, 1]),
    ("m/s", [0, 1, -1]),
    ("kg/m3", [1, -3, 0]),
    ("Pa", [1, -1, -2]),
    ("Pa.s", [1, -1, -1]),
    ("J/m2", [1, 0, -2]),
    ("J/m3", [1, -1, -2]),
];

/// The defaults of the scene of the start values ([`scenes::DEFAULT_SCENE`]), from the table
/// that the command line reads too ([`SceneKind::defaults`]).
fn start_scene() -> scenes::SceneDefaults {
    scenes::DEFAULT_SCENE.defaults()
}
/// Start value of `particles` meaning "the scene's own default, as on the command line"
/// ([`SceneKind::defaults`]: 400 per unit length for the tubes and `charge`, 20 shells across
/// the charge radius for `free_air`).
pub const AUTO_PARTICLES: i32 = -1;
/// Start value of `max_steps`: the command line's default `--max-steps` (it fits an i32).
pub const DEFAULT_MAX_STEPS: i32 = crate::simulation::DEFAULT_MAX_STEPS as i32;
const _: () = assert!(DEFAULT_MAX_STEPS as u64 == crate::simulation::DEFAULT_MAX_STEPS);
/// The Integer values inside `[min, max]` that a variable refuses, as (first, last): FMI 2.0
/// has no way to say so but this table and the vendor annotation ([`super::model_description`]).
pub fn integer_gap(var: Var) -> Option<(i32, i32)> {
    match var {
        // -1 = the scene's default; below the resolutions the scenes take.
        Var::Particles => Some((0, *scenes::RESOLUTION.start() as i32 - 1)),
        _ => None,
    }
}
/// Start value of the `charge_energy` input: the default scene's charge energy (J/m² for `charge`).
pub fn default_charge_energy() -> f64 {
    start_scene().charge_energy.unwrap_or(0.0)
}
/// Start value of the probe positions meaning "automatic".
pub const AUTO_PROBE: f64 = -1.0;
/// Start value of `charge.radius` meaning "the radius of a TNT charge of `charge.mass`".
pub const AUTO_RADIUS: f64 = -1.0;

fn real(start: Option<f64>, min: Option<f64>, min_exclusive: bool, max: Option<f64>, unit: Option<&'static str>) -> Kind {
    Kind::Real { start, min, min_exclusive, max, unit }
}

fn param(access: Access, var: Var, vr: u32, name: &str, kind: Kind, description: &str) -> VarDef {
    VarDef {
        access,
        var,
        vr,
        name: name.to_string(),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind,
        description: description.to_string(),
    }
}

fn input(access: Access, var: Var, vr: u32, name: &str, kind: Kind, description: &str) -> VarDef {
    VarDef {
        access,
        var,
        vr,
        name: name.to_string(),
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        kind,
        description: description.to_string(),
    }
}

fn output(access: Access, var: Var, vr: u32, name: &str, kind: Kind, description: &str) -> VarDef {
    let variability = if kind.base() == BaseType::Real { Variability::Continuous } else { Variability::Discrete };
    VarDef {
        access,
        var,
        vr,
        name: name.to_string(),
        causality: Causality::Output,
        variability,
        initial: Some(Initial::Calculated),
        kind,
        description: description.to_string(),
    }
}

fn build_table() -> Vec<VarDef> {
    // Start values: the defaults of the library, which the command line uses too.
    let cfg = SchemeConfig::default();
    let (rs, cs, bs) = (RiemannSpec::default(), ChargeSpec::default(), BlastSpec::default());
    let pos = Some(0.0);
    let none: Option<f64> = None;
    let nu: Option<&'static str> = None;
    let mut v = vec![
        param(
            int!(scene),
            Var::Scene,
            0,
            "scene",
            Kind::Enumeration { ty: EnumType::Scene, start: scene_value(scenes::DEFAULT_SCENE) },
            "Scene (initial-value problem); the Toro shock tubes are dimensionless, charge is in SI units",
        ),
        param(
            int!(riemann_solver),
            Var::RiemannSolver,
            1,
            "riemann_solver",
            Kind::Enumeration { ty: EnumType::RiemannSolver, start: solver_value(cfg.solver) },
            "Riemann solver of the pair interaction",
        ),
        param(
            int!(mode),
            Var::Mode,
            2,
            "mode",
            Kind::Enumeration { ty: EnumType::Mode, start: mode_value(cfg.mode) },
            "Scheme: corrected (the face form, the default) or paper (the paper's pair form, order 1)",
        ),
        param(
            int!(particles),
            Var::Particles,
            3,
            "particles",
            Kind::Integer { start: Some(AUTO_PARTICLES), min: Some(AUTO_PARTICLES), max: Some(*scenes::RESOLUTION.end() as i32) },
            "Resolution, as on the command line: particles per unit length (per metre for charge; shock tubes: on the left side with equal masses, on the denser side in the geometric layout of sod and riemann, on both sides in leblanc's equal spacing); sedov: shells across the shock radius; free_air: shells across the charge radius (20-40 typical, the cost grows like N^2); -1 (the start value) = the scene's own default, as on the command line: 400, and 20 for free_air; 0 and 1 are refused",
        ),
        param(
            int!(threads),
            Var::Threads,
            4,
            "threads",
            Kind::Integer { start: Some(1), min: Some(1), max: Some(256) },
            "Worker threads of this instance's own pool (joined in fmi2FreeInstance; at most the machine's logical CPUs share the pair loop, from 512 particles on, where the measured step times say it pays); outputs are bitwise identical for any value",
        ),
        param(real!(cfl), Var::Cfl, 5, "cfl", real(Some(cfg.cfl), pos, true, Some(1.0), nu), "Acoustic Courant number, 0 < cfl <= 1"),
        param(
            real!(gamma),
            Var::Gamma,
            6,
            "gamma",
            real(Some(scenes::DEFAULT_GAMMA), Some(1.0), true, Some(10.0), nu),
            "Ratio of specific heats of every gas, 1 < gamma <= 10",
        ),
        param(
            int!(geometry),
            Var::Geometry,
            7,
            "geometry",
            Kind::Enumeration { ty: EnumType::Geometry, start: DEFAULT_GEOMETRY },
            "Symmetry of sedov, free_air, noh and riemann (x is then the radius r from the centre plane, axis or point; radial riemann: both states at rest, the jump at r = diaphragm_position); default (the start value) = the scene's own, as on the command line: spherical for sedov and free_air, planar for noh, riemann and the other scenes; those others take planar only",
        ),
        param(
            int!(order),
            Var::Order,
            8,
            "order",
            Kind::Integer { start: Some(cfg.order as i32), min: Some(1), max: Some(2) },
            "Order of accuracy: 1 (piecewise-constant states at the faces) or 2 (the default: limited linear reconstruction, slopes limited per characteristic and traced to the half step); both frame independent in mode corrected; mode paper needs order = 1",
        ),
        param(
            int!(limiter),
            Var::Limiter,
            9,
            "limiter",
            Kind::Enumeration { ty: EnumType::Limiter, start: limiter_value(cfg.limiter) },
            "Slope limiter of order 2",
        ),
        param(
            real!(left[0]),
            Var::LeftDensity,
            10,
            "left.density",
            real(Some(rs.left[0]), pos, true, none, nu),
            "riemann scene: left density (> 0)",
        ),
        param(
            real!(left[1]),
            Var::LeftVelocity,
            11,
            "left.velocity",
            real(Some(rs.left[1]), none, false, none, nu),
            "riemann scene: left velocity",
        ),
        param(
            real!(left[2]),
            Var::LeftPressure,
            12,
            "left.pressure",
            real(Some(rs.left[2]), pos, false, none, nu),
            "riemann scene: left pressure (>= 0)",
        ),
        param(
            real!(right[0]),
            Var::RightDensity,
            13,
            "right.density",
            real(Some(rs.right[0]), pos, true, none, nu),
            "riemann scene: right density (> 0)",
        ),
        param(
            real!(right[1]),
            Var::RightVelocity,
            14,
            "right.velocity",
            real(Some(rs.right[1]), none, false, none, nu),
            "riemann scene: right velocity",
        ),
        param(
            real!(right[2]),
            Var::RightPressure,
            15,
            "right.pressure",
            real(Some(rs.right[2]), pos, false, none, nu),
            "riemann scene: right pressure (>= 0)",
        ),
        param(
            real!(diaphragm_position),
            Var::DiaphragmPosition,
            16,
            "diaphragm_position",
            real(Some(rs.x0), none, false, none, nu),
            "riemann scene: initial discontinuity position x0",
        ),
        param(
            real!(charge_width),
            Var::ChargeWidth,
            20,
            "charge.width",
            real(Some(cs.width), pos, true, none, Some("m")),
            "charge scene: width of the charge next to the reflecting wall at x = 0 (> 0, < tube.length, >= 2 particle spacings)",
        ),
        param(
            real!(ambient_density),
            Var::AmbientDensity,
            21,
            "ambient.density",
            real(Some(cs.ambient_density), pos, true, none, Some("kg/m3")),
            "charge scene: ambient (and charge) gas density; free_air: air density (> 0). Not used by sedov (rho0 = 1)",
        ),
        param(
            real!(ambient_pressure),
            Var::AmbientPressure,
            22,
            "ambient.pressure",
            real(Some(cs.ambient_pressure), pos, true, none, Some("Pa")),
            "charge and free_air scenes: ambient pressure (> 0). Not used by sedov (p0 = 1e-6 E/R^j)",
        ),
        param(
            real!(tube_length),
            Var::TubeLength,
            23,
            "tube.length",
            real(Some(cs.tube_length), pos, true, none, Some("m")),
            "charge scene: tube length; a reflecting wall closes the tube there (> 0)",
        ),
        param(
            int!(charge_model),
            Var::ChargeModel,
            24,
            "charge.model",
            Kind::Enumeration { ty: EnumType::ChargeModel, start: charge_model_value(bs.charge_model) },
            "free_air scene: tnt (JWL products at 1630 kg/m3 with E0 = 7 GJ/m3, energy from charge.mass; the charge_energy input is ignored) \
             or balloon (ideal gas at ambient density, radius charge.radius, energy from the charge_energy input)",
        ),
        param(
            real!(charge_mass),
            Var::ChargeMass,
            25,
            "charge.mass",
            real(Some(bs.charge_mass), pos, true, none, nu),
            "free_air scene: charge mass in kg (spherical), kg/m (cylindrical), kg/m2 (planar), > 0; tnt: sets the charge radius \
             (m = 4/3 pi r^3 1630 kg/m3, pi r^2 1630, r 1630) and energy; balloon: sets the automatic charge.radius. \
             Automatic probes scale with its cube root",
        ),
        param(
            real!(charge_radius),
            Var::ChargeRadius,
            26,
            "charge.radius",
            real(Some(AUTO_RADIUS), none, false, none, Some("m")),
            "free_air balloon: charge radius (> 0); -1 = automatic: the radius of a TNT charge of charge.mass \
             (0.0527 m for 1 kg spherical). Ignored by tnt (its radius follows from charge.mass)",
        ),
        param(
            real!(wall_standoff),
            Var::WallStandoff,
            27,
            "wall.standoff",
            real(Some(0.0), pos, false, none, Some("m")),
            "free_air scene: a rigid wall (plane, cylinder or sphere) at this distance R from the charge centre, the shells ending on it; \
             0 = no wall (the only value the other scenes allow). R must lie beyond 2 charge radii and beyond every probe \
             (automatic probes then lie within R). The wall_velocity input moves it; its load is in the wall_* outputs",
        ),
        param(
            real!(afterburn_energy),
            Var::AfterburnEnergy,
            28,
            "charge.afterburn_energy",
            real(Some(0.0), pos, false, Some(crate::scenes::blast::AFTERBURN_MAX_ENERGY_DENSITY), Some("J/m3")),
            "free_air tnt: energy per m3 of the unreacted charge released into the products at a constant rate from \
             charge.afterburn_start to charge.afterburn_end, a stand-in for their afterburning in air (the commercial codes' \
             linear JWL afterburn option; E0 = 7e9 J/m3). 0 = none (the only value the other scenes and balloon allow)",
        ),
        param(
            real!(afterburn_start),
            Var::AfterburnStart,
            29,
            "charge.afterburn_start",
            real(Some(0.0), pos, false, none, Some("s")),
            "free_air tnt with charge.afterburn_energy > 0: start of the afterburn release (>= 0; time since the detonation)",
        ),
        param(
            real!(afterburn_end),
            Var::AfterburnEnd,
            30,
            "charge.afterburn_end",
            real(Some(0.0), pos, false, none, Some("s")),
            "free_air tnt with charge.afterburn_energy > 0: end of the afterburn release (> charge.afterburn_start)",
        ),
        param(
            int!(programmed_burn),
            Var::ProgrammedBurn,
            50,
            "charge.programmed_burn",
            Kind::Integer { start: Some(-1), min: Some(-1), max: Some(1) },
            "free_air tnt: 1 = detonate the charge from its centre (a programmed burn: each shell lit at r/D with TNT's \
             D = 6930 m/s, the front spread over 1.5 shells, or burnt by compression to the CJ volume; the energy is the same), \
             0 = release the products at rest at once (a constant-volume detonation), -1 = automatic: 1 for tnt (the default), \
             none for balloon and the other scenes, which allow -1 or 0",
        ),
        param(
            int!(max_steps),
            Var::MaxSteps,
            51,
            "max_steps",
            Kind::Integer { start: Some(DEFAULT_MAX_STEPS), min: Some(1), max: None },
            "Step budget of the run, as the command line's --max-steps: a fmi2DoStep whose substeps, added to those of the \
             steps before it, would exceed it (projected from the current substep, checked every 100 substeps) stops and \
             returns fmi2Discard, the instance unchanged, instead of computing for hours (a tiny hot charge takes tiny \
             steps); the log names the projected count. Raise it for very long or very fine runs",
        ),
    ];
    for k in 0..PROBES {
        v.push(param(
            Access::Real { get: |v, k| v.probe_position[k], set: |v, k| &mut v.probe_position[k], index: k },
            Var::ProbePosition(k),
            31 + k as u32,
            &format!("probe[{}].position", k + 1),
            real(Some(AUTO_PROBE), none, false, none, Some("m")),
            &format!(
                "Position of probe {n}; -1 = automatic: a + ({n} - 0.5)(b - a)/8 over the scene's window (a, b) \
                 (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window \
                 (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = {n}/8 of the farthest \
                 explicit probe radius, or without one of the scene's farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), \
                 W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); \
                 free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact \
                 shock radius at the stop time",
                n = k + 1
            ),
        ));
    }
    for ty in EnumType::ALL {
        let e = v.iter().find(|d| d.var == ty.var()).expect("the Enumeration parameter is in the table");
        let (name, start) = match e.kind {
            Kind::Enumeration { start, .. } => (e.name.clone(), start),
            _ => unreachable!("an Enumeration"),
        };
        let items = ty.items();
        // (An item 0, geometry's "default", is what twin 0 gives anyway: through the Enumeration.)
        let list: Vec<String> = items.iter().filter(|i| i.value != 0).map(|i| format!("{}={}", i.value, i.name)).collect();
        v.push(param(
            Access::Int { get: |v, i| v.enum_ids[i], set: |v, i| &mut v.enum_ids[i], index: ty.index() },
            Var::EnumId(ty),
            40 + ty.index() as u32,
            ty.twin_name(),
            Kind::Integer { start: Some(0), min: Some(0), max: Some(ty.max_value()) },
            &format!(
                "Integer twin of the Enumeration {name}, for masters that ignore Enumeration variables (libcosim, ecos): \
                 0 = use {name}; else the item number ({}), which is then used; with {name} also set away from its start \
                 value ({start}) to a different item, an error ({name} at its start value counts as not set)",
                list.join(", ")
            ),
        ));
    }
    v.push(input(
        real!(charge_energy),
        Var::ChargeEnergy,
        100,
        "charge_energy",
        real(Some(default_charge_energy()), pos, false, none, nu),
        "charge, sedov and free_air balloon: energy released by the charge so far, in J (spherical), J/m (cylindrical), \
         J/m2 (planar, per unit cross-section in x >= 0) (cumulative; a value below what the steps have released so far is an error, \
         except a round-off jitter of at most 1e-12 relative, which is ignored; before a step it may be set again, lower too). \
         Its value at the end of initialisation is deposited at the start time as internal energy of the charge gas \
         (sedov: the 4 innermost shells; it also sizes the scene and its exact reference, so it must be > 0 there; the command line's default E for sedov is 1, the start value is the charge scene's); \
         a rise during a step is deposited uniformly over that step. Ignored by the other scenes and by free_air tnt \
         (the energy comes from the JWL products; logged at initialisation)",
    ));
    /// Largest speed of the moving wall away from the gas, m/s.
    const WALL_SPEED_MAX: f64 = 1e6;
    v.push(input(
        real!(wall_velocity),
        Var::WallVelocity,
        101,
        "wall_velocity",
        real(Some(0.0), none, false, Some(WALL_SPEED_MAX), Some("m/s")),
        "Velocity of the right wall (charge, woodward_colella, and free_air with wall.standoff > 0), positive away from the charge (+x), \
         applied over the next step; must stay 0 for every other scene (sedov's and free_air's outer walls without wall.standoff only bound the modelled range); at most 1e6 m/s away from the gas (faster, \
         the vacuum it opens only costs steps; into the gas a wall far faster than its sound makes the step fail: fmi2Discard)",
    ));
    let outputs: [(Access, Var, u32, &str, Kind, &str); 14] = [
        (
            out_real!(total_mass),
            Var::TotalMass,
            200,
            "total_mass",
            real(none, none, false, none, nu),
            "Total mass of the active particles: kg/m2 (planar), kg/m (cylindrical), kg (spherical)",
        ),
        (
            out_real!(total_momentum),
            Var::TotalMomentum,
            201,
            "total_momentum",
            real(none, none, false, none, nu),
            "Total momentum of the active particles: Pa.s (planar); in radial geometry the sum of m u along r (not a conserved quantity)",
        ),
        (
            out_real!(total_energy),
            Var::TotalEnergy,
            202,
            "total_energy",
            real(none, none, false, none, nu),
            "Total (internal + kinetic) energy of the active particles: J/m2 (planar), J/m (cylindrical), J (spherical); for charge = initial gas energy + charge energy deposited so far + wall work",
        ),
        (
            out_real!(interface_position),
            Var::InterfacePosition,
            203,
            "interface_position",
            real(none, none, false, none, Some("m")),
            "Position of the first material interface (charge: charge gas | ambient; tubes: the contact), -1 if none",
        ),
        (
            out_int!(particle_count),
            Var::ParticleCount,
            204,
            "particle_count",
            Kind::Integer { start: None, min: None, max: None },
            "Number of particles (active and buffer)",
        ),
        (
            out_int!(step_count),
            Var::StepCount,
            205,
            "step_count",
            Kind::Integer { start: None, min: None, max: None },
            "Solver substeps taken so far",
        ),
        (
            out_int!(clipped_pairs),
            Var::ClippedPairs,
            206,
            "clipped_pairs",
            Kind::Integer { start: None, min: None, max: None },
            "Pair interactions whose p* was clipped at 0 so far",
        ),
        (
            out_real!(wall_pressure),
            Var::WallPressure,
            207,
            "wall_pressure",
            real(none, none, false, none, Some("Pa")),
            "Pressure on the right wall (charge, woodward_colella, free_air with wall.standoff > 0): the face pressure p* of the \
             Riemann problem between the particle next to the wall and its mirror that the last substep applied to the wall \
             (the pressure wall_work uses; 0 across a vacuum gap), at the start the pressure of that particle; \
             scenes with a free right end: the kernel-interpolated pressure at the last particle",
        ),
        (
            out_real!(wall_peak_pressure),
            Var::WallPeakPressure,
            208,
            "wall_peak_pressure",
            real(none, none, false, none, Some("Pa")),
            "Largest wall_pressure so far (absolute, tracked at every substep); 0 for scenes with a free right end",
        ),
        (
            out_real!(wall_impulse),
            Var::WallImpulse,
            209,
            "wall_impulse",
            real(none, none, false, none, Some("Pa.s")),
            "Positive-phase impulse on the right wall: integral of (wall_pressure - p_ambient) dt over its first positive phase, \
             as for the probes (p_ambient = ambient.pressure for charge and free_air); 0 for scenes with a free right end",
        ),
        (
            out_real!(wall_arrival_time),
            Var::WallArrivalTime,
            210,
            "wall_arrival_time",
            real(none, none, false, none, Some("s")),
            "First time wall_pressure - p_ambient exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before and for scenes with a free right end",
        ),
        (
            out_real!(wall_position),
            Var::WallPosition,
            211,
            "wall_position",
            real(none, none, false, none, Some("m")),
            "Position of the right wall (x; the radius for free_air): its start (tube.length, wall.standoff) plus the integral of wall_velocity dt; 0 for scenes with a free right end",
        ),
        (
            out_real!(wall_work),
            Var::WallWork,
            212,
            "wall_work",
            real(none, none, false, none, Some("J/m2")),
            "Work of the gas on the right wall per unit wall area, W = sum of p* u_w dt over the substeps (u_w = wall_velocity; 0 for a wall at rest); 0 for scenes with a free right end",
        ),
        (
            out_real!(wall_mean_pressure),
            Var::WallMeanPressure,
            213,
            "wall_mean_pressure",
            real(none, none, false, none, Some("Pa")),
            "Mean of wall_pressure over the last communication step, (sum of p* dt over its substeps) / h: the pressure whose \
             product with the step's wall_velocity is the step's wall_work; a master that extrapolates it (centred at the \
             step's midpoint) couples at second order in h. Before the first step, wall_pressure; 0 for scenes with a free right end",
        ),
    ];
    for (access, var, vr, name, kind, d) in outputs {
        v.push(output(access, var, vr, name, kind, d));
    }
    for k in 0..PROBES {
        for (j, f) in ProbeField::ALL.into_iter().enumerate() {
            let (field, unit, d) = match f {
                ProbeField::Pressure => ("pressure", "Pa", "Kernel-interpolated pressure at probe {n}"),
                ProbeField::Density => ("density", "kg/m3", "Kernel-interpolated density at probe {n}"),
                ProbeField::Velocity => ("velocity", "m/s", "Kernel-interpolated velocity at probe {n}"),
                ProbeField::PeakPressure => ("peak_pressure", "Pa", "Largest pressure at probe {n} so far (tracked at every substep)"),
                ProbeField::Impulse => (
                    "impulse",
                    "Pa.s",
                    "Positive-phase impulse at probe {n}: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to <= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted",
                ),
                ProbeField::ArrivalTime => (
                    "arrival_time",
                    "s",
                    "First time the overpressure at probe {n} exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before",
                ),
                ProbeField::PositiveDuration => (
                    "positive_duration",
                    "s",
                    "Duration of the first positive phase at probe {n}: from the arrival time to the first later time p - p_ambient falls to <= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival",
                ),
                ProbeField::PeakUnderpressure => (
                    "peak_underpressure",
                    "Pa",
                    "Peak underpressure at probe {n}: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, >= 0), 0 before that phase starts",
                ),
                ProbeField::NegativeImpulse => (
                    "negative_impulse",
                    "Pa.s",
                    "Negative-phase impulse at probe {n}: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to >= p_ambient (a magnitude, >= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)",
                ),
                ProbeField::NegativeDuration => (
                    "negative_duration",
                    "s",
                    "Duration of the negative phase at probe {n} (from the end of the first positive phase until p rises back to >= p_ambient); while it goes on, the time since its start; -1 before it starts",
                ),
            };
            v.push(output(
                Access::OutReal { get: f.getter(), index: k },
                Var::Probe(k, f),
                1000 + 10 * (k as u32 + 1) + j as u32,
                &format!("probe[{}].{field}", k + 1),
                real(none, none, false, none, Some(unit)),
                &d.replace("{n}", &(k + 1).to_string()),
            ));
        }
    }
    v
}

/// The table (built once; immutable).
pub fn variables() -> &'static [VarDef] {
    static TABLE: OnceLock<Vec<VarDef>> = OnceLock::new();
    TABLE.get_or_init(build_table)
}

/// Look a variable up by value reference.
pub fn by_vr(vr: u32) -> Option<&'static VarDef> {
    static INDEX: OnceLock<HashMap<u32, usize>> = OnceLock::new();
    let idx = INDEX.get_or_init(|| variables().iter().enumerate().map(|(i, d)| (d.vr, i)).collect());
    idx.get(&vr).map(|&i| &variables()[i])
}

/// Look a variable up by name.
pub fn by_name(name: &str) -> Option<&'static VarDef> {
    variables().iter().find(|d| d.name == name)
}

/// The row of a variable.
pub fn by_var(var: Var) -> &'static VarDef {
    static INDEX: OnceLock<HashMap<Var, usize>> = OnceLock::new();
    let idx = INDEX.get_or_init(|| variables().iter().enumerate().map(|(i, d)| (d.var, i)).collect());
    &variables()[*idx.get(&var).expect("every Var is in the table")]
}

/// Value reference of a variable.
pub fn vr_of(var: Var) -> u32 {
    by_var(var).vr
}

/// The table as a Markdown table (`modelDescription/VARIABLES.md`).
pub fn variables_markdown() -> String {
    let mut s = String::new();
    s.push_str("# SphBlast.fmu variables\n\n");
    s.push_str("Generated from `src/fmi/variables.rs` (`cargo fmu -- variables-md`); do not edit by hand.\n\n");
    s.push_str("| name | VR | type | causality | variability | initial | start | min | max | unit | description |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|---|\n");
    let f = |x: Option<f64>| x.map(super::model_description::fmt_real).unwrap_or_default();
    let fi = |x: Option<i32>| x.map(|v| v.to_string()).unwrap_or_default();
    for d in variables() {
        let (ty, start, min, max, unit) = match &d.kind {
            Kind::Real { start, min, min_exclusive, max, unit } => {
                let min = match (min, min_exclusive) {
                    (Some(m), true) => format!("> {}", f(Some(*m))),
                    (m, _) => f(*m),
                };
                ("Real".to_string(), f(*start), min, f(*max), unit.unwrap_or("").to_string())
            }
            Kind::Integer { start, min, max } => ("Integer".to_string(), fi(*start), fi(*min), fi(*max), String::new()),
            Kind::Enumeration { ty, start } => {
                let items: Vec<String> = ty.items().iter().map(|i| format!("{}={}", i.value, i.name)).collect();
                let sname = ty.items().iter().find(|i| i.value == *start).map(|i| i.name).unwrap_or("");
                (
                    format!("Enumeration {} ({})", ty.type_name(), items.join(", ")),
                    format!("{start} ({sname})"),
                    String::new(),
                    String::new(),
                    String::new(),
                )
            }
        };
        let causality = match d.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        let variability = match d.variability {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        let initial = match d.initial {
            Some(Initial::Exact) => "exact",
            Some(Initial::Calculated) => "calculated",
            None => "",
        };
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            d.name,
            d.vr,
            ty,
            causality,
            variability,
            initial,
            start,
            min,
            max,
            unit,
            d.description.replace('|', "\\|")
        ));
    }
    s
}
