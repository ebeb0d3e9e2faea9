//! THE table of model variables of `Sdof.fmu`. `modelDescription.xml`, the variable list in
//! the .fmu's `documentation/variables.md`, the start values of a new instance and the get/set
//! dispatch (an exhaustive `match` on [`Id`] in [`crate::fmi`]) all derive from it.
//!
//! Value references are pinned here, not derived from the order: 0-99 parameters, 100-199
//! inputs, 200-299 outputs. Every variable is a Real.

use crate::model::Params;

/// Who sets or reads a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before `fmi2ExitInitializationMode` (variability fixed, initial exact, a start value).
    Parameter,
    /// Set by the master at communication points (variability continuous, a start value, no initial).
    Input,
    /// Computed (variability continuous, initial calculated, no start value).
    Output,
}

/// Which variable (the get/set dispatch matches on it exhaustively).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Id {
    Mass,
    Stiffness,
    Damping,
    DampingRatio,
    YieldResistance,
    Area,
    AmbientPressure,
    InitialDisplacement,
    InitialVelocity,
    Pressure,
    Displacement,
    Velocity,
    Resistance,
    MaxDisplacement,
    Ductility,
    PlasticDisplacement,
    KineticEnergy,
    StrainEnergy,
    DissipatedEnergy,
    ExternalWork,
}

/// Smallest and largest accepted value of a parameter (inclusive; both in modelDescription.xml
/// as `min` / `max`). Every value must also be finite.
pub type Range = Option<(f64, f64)>;

/// One variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Var {
    /// Dispatch key.
    pub id: Id,
    /// Name.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Start value (parameters and the input).
    pub start: Option<f64>,
    /// Range of a parameter (`None`: any finite value).
    pub range: Range,
    /// Unit (one of [`UNITS`]), `None` for dimensionless.
    pub unit: Option<&'static str>,
    /// Description.
    pub description: &'static str,
}

/// Units with their SI base-unit exponents (kg, m, s).
pub const UNITS: [(&str, [i32; 3]); 9] = [
    ("J", [1, 2, -2]),
    ("N", [1, 1, -2]),
    ("N.s/m", [1, 0, -1]),
    ("N/m", [1, 0, -2]),
    ("Pa", [1, -1, -2]),
    ("kg", [1, 0, 0]),
    ("m", [0, 1, 0]),
    ("m/s", [0, 1, -1]),
    ("m2", [0, 2, 0]),
];

const fn par(id: Id, name: &'static str, vr: u32, start: f64, range: Range, unit: Option<&'static str>, description: &'static str) -> Var {
    Var { id, name, vr, causality: Causality::Parameter, start: Some(start), range, unit, description }
}

const fn out(id: Id, name: &'static str, vr: u32, unit: Option<&'static str>, description: &'static str) -> Var {
    Var { id, name, vr, causality: Causality::Output, start: None, range: None, unit, description }
}

const D: Params = Params {
    mass: 100.0,
    stiffness: 1.0e6,
    damping: 0.0,
    damping_ratio: 0.0,
    yield_resistance: 5.0e4,
    area: 1.0,
    ambient_pressure: 0.0,
    initial_displacement: 0.0,
    initial_velocity: 0.0,
};

/// `mass` (kg): a milligram to a billion tonnes.
pub const MASS_RANGE: (f64, f64) = (1e-6, 1e12);
/// `stiffness` (N/m). With [`MASS_RANGE`]: `omega = sqrt(K/M)` from 3.2e-8 to 3.2e10 rad/s.
pub const STIFFNESS_RANGE: (f64, f64) = (1e-3, 1e15);
/// `damping` (N s/m).
pub const DAMPING_RANGE: (f64, f64) = (0.0, 1e15);
/// `damping_ratio` (structures: 0.01 to 0.2; up to 100 for heavily overdamped devices).
pub const DAMPING_RATIO_RANGE: (f64, f64) = (0.0, 100.0);
/// `yield_resistance` (N); the top is "never yields" for any load these masses can take.
/// With [`STIFFNESS_RANGE`]: `x_e = R_u / K` from 1e-21 to 1e33 m (never 0 or infinite).
pub const YIELD_RESISTANCE_RANGE: (f64, f64) = (1e-6, 1e30);
/// `area` (m^2): a square millimetre to a square kilometre.
pub const AREA_RANGE: (f64, f64) = (1e-6, 1e6);

/// The variables, in `modelDescription.xml` order (index = position + 1).
pub const VARIABLES: [Var; 20] = [
    par(Id::Mass, "mass", 0, D.mass, Some(MASS_RANGE), Some("kg"), "Mass M (1e-6 to 1e12 kg)"),
    par(Id::Stiffness, "stiffness", 1, D.stiffness, Some(STIFFNESS_RANGE), Some("N/m"), "Elastic stiffness K (1e-3 to 1e15 N/m)"),
    par(
        Id::Damping,
        "damping",
        2,
        D.damping,
        Some(DAMPING_RANGE),
        Some("N.s/m"),
        "Viscous damping coefficient (0 to 1e15 N.s/m); the total is C = damping + 2 damping_ratio sqrt(K M)",
    ),
    par(
        Id::DampingRatio,
        "damping_ratio",
        3,
        D.damping_ratio,
        Some(DAMPING_RATIO_RANGE),
        None,
        "Damping ratio zeta (0 to 100) added to damping as 2 zeta sqrt(K M)",
    ),
    par(
        Id::YieldResistance,
        "yield_resistance",
        4,
        D.yield_resistance,
        Some(YIELD_RESISTANCE_RANGE),
        Some("N"),
        "Yield resistance R_u of the elastic-perfectly-plastic resistance (1e-6 to 1e30 N; a huge value gives an elastic structure)",
    ),
    par(
        Id::Area,
        "area",
        5,
        D.area,
        Some(AREA_RANGE),
        Some("m2"),
        "Loaded area A (1e-6 to 1e6 m2): force = area (pressure - ambient_pressure)",
    ),
    par(
        Id::AmbientPressure,
        "ambient_pressure",
        6,
        D.ambient_pressure,
        None,
        Some("Pa"),
        "Subtracted from the input pressure: 0 for an overpressure input, the ambient pressure (e.g. 101325) for an absolute one",
    ),
    par(
        Id::InitialDisplacement,
        "initial_displacement",
        7,
        D.initial_displacement,
        None,
        Some("m"),
        "Displacement at the start time, elastic: |x0| <= yield_resistance / stiffness",
    ),
    par(Id::InitialVelocity, "initial_velocity", 8, D.initial_velocity, None, Some("m/s"), "Velocity at the start time"),
    Var {
        id: Id::Pressure,
        name: "pressure",
        vr: 100,
        causality: Causality::Input,
        start: Some(0.0),
        range: None,
        unit: Some("Pa"),
        description: "Pressure on the loaded face (finite), held constant over each fmi2DoStep; positive pushes towards positive displacement (away from the blast)",
    },
    out(Id::Displacement, "displacement", 200, Some("m"), "Displacement x, positive away from the blast"),
    out(Id::Velocity, "velocity", 201, Some("m/s"), "Velocity dx/dt, positive away from the blast (the blast FMU's wall_velocity)"),
    out(Id::Resistance, "resistance", 202, Some("N"), "Resistance R = K (x - plastic_displacement), |R| <= R_u"),
    out(Id::MaxDisplacement, "max_displacement", 203, Some("m"), "max |x| since the start time, turning points inside steps included"),
    out(Id::Ductility, "ductility", 204, None, "max_displacement / (R_u / K)"),
    out(Id::PlasticDisplacement, "plastic_displacement", 205, Some("m"), "Plastic offset (permanent set) x_p"),
    out(Id::KineticEnergy, "kinetic_energy", 206, Some("J"), "M v^2 / 2"),
    out(Id::StrainEnergy, "strain_energy", 207, Some("J"), "Recoverable elastic energy R^2 / (2 K)"),
    out(Id::DissipatedEnergy, "dissipated_energy", 208, Some("J"), "Plastic work R_u int |dx_p| plus damping work int C v^2 dt"),
    out(
        Id::ExternalWork,
        "external_work",
        209,
        Some("J"),
        "int F v dt with F = area (pressure - ambient_pressure); equals kinetic + strain + dissipated minus the initial energy",
    ),
];

/// The variable with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    VARIABLES.iter().find(|v| v.vr == vr)
}

/// `x` for a message: plain for moderate magnitudes, else in exponent form (`1e-6`, `1e15`).
pub fn num(x: f64) -> String {
    if x == 0.0 || (1e-3..1e4).contains(&x.abs()) || !x.is_finite() { format!("{x}") } else { format!("{x:e}") }
}

impl Var {
    /// The check of `fmi2SetReal` (and of a deserialized FMU state): finite and in the range.
    pub fn check(&self, x: f64) -> Result<(), String> {
        let unit = self.unit.map(|u| format!(" {u}")).unwrap_or_default();
        let why = match self.range {
            _ if !x.is_finite() => "it must be finite".to_string(),
            Some((lo, hi)) if !(lo..=hi).contains(&x) => format!("it must lie in [{}, {}]{unit}", num(lo), num(hi)),
            _ => return Ok(()),
        };
        Err(format!("{} = {}{unit} is out of range: {why}", self.name, num(x)))
    }
}

/// The value of the parameter `id` in `p` (`None` for the input and the outputs).
pub fn parameter(p: &Params, id: Id) -> Option<f64> {
    let mut q = *p;
    parameter_mut(&mut q, id).map(|v| *v)
}

/// The storage of the parameter `id` in `p` (`None` for the input and the outputs).
pub fn parameter_mut(p: &mut Params, id: Id) -> Option<&mut f64> {
    Some(match id {
        Id::Mass => &mut p.mass,
        Id::Stiffness => &mut p.stiffness,
        Id::Damping => &mut p.damping,
        Id::DampingRatio => &mut p.damping_ratio,
        Id::YieldResistance => &mut p.yield_resistance,
        Id::Area => &mut p.area,
        Id::AmbientPressure => &mut p.ambient_pressure,
        Id::InitialDisplacement => &mut p.initial_displacement,
        Id::InitialVelocity => &mut p.initial_velocity,
        Id::Pressure
        | Id::Displacement
        | Id::Velocity
        | Id::Resistance
        | Id::MaxDisplacement
        | Id::Ductility
        | Id::PlasticDisplacement
        | Id::KineticEnergy
        | Id::StrainEnergy
        | Id::DissipatedEnergy
        | Id::ExternalWork => return None,
    })
}

/// The default parameters (the start values of the table).
pub fn default_params() -> Params {
    D
}

/// The variable list as Markdown (the .fmu's `documentation/variables.md`).
pub fn variables_markdown() -> String {
    let mut s = String::from(
        "# Sdof.fmu variables\n\nGenerated from `sdof/src/variables.rs`. All variables are Real; parameters are fixed with initial exact, \
         the input is continuous, outputs are continuous with initial calculated.\n\n| name | VR | causality | start | unit | description |\n|---|---|---|---|---|---|\n",
    );
    for v in &VARIABLES {
        let c = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        let start = v.start.map(|x| format!("{x:?}")).unwrap_or_default();
        s += &format!("| `{}` | {} | {c} | {start} | {} | {} |\n", v.name, v.vr, v.unit.unwrap_or(""), v.description);
    }
    s
}
