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

/// Lower bound of a parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Lower {
    /// Any finite value.
    None,
    /// `> 0` (not expressible as an XML `min`; stated in the description).
    Positive,
    /// `>= 0` (`min="0"`).
    NonNegative,
}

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
    /// Range of a parameter.
    pub lower: Lower,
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

const fn par(id: Id, name: &'static str, vr: u32, start: f64, lower: Lower, unit: Option<&'static str>, description: &'static str) -> Var {
    Var { id, name, vr, causality: Causality::Parameter, start: Some(start), lower, unit, description }
}

const fn out(id: Id, name: &'static str, vr: u32, unit: Option<&'static str>, description: &'static str) -> Var {
    Var { id, name, vr, causality: Causality::Output, start: None, lower: Lower::None, unit, description }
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

/// The variables, in `modelDescription.xml` order (index = position + 1).
pub const VARIABLES: [Var; 20] = [
    par(Id::Mass, "mass", 0, D.mass, Lower::Positive, Some("kg"), "Mass M (> 0)"),
    par(Id::Stiffness, "stiffness", 1, D.stiffness, Lower::Positive, Some("N/m"), "Elastic stiffness K (> 0)"),
    par(
        Id::Damping,
        "damping",
        2,
        D.damping,
        Lower::NonNegative,
        Some("N.s/m"),
        "Viscous damping coefficient; the total is C = damping + 2 damping_ratio sqrt(K M)",
    ),
    par(
        Id::DampingRatio,
        "damping_ratio",
        3,
        D.damping_ratio,
        Lower::NonNegative,
        None,
        "Damping ratio zeta added to damping as 2 zeta sqrt(K M)",
    ),
    par(
        Id::YieldResistance,
        "yield_resistance",
        4,
        D.yield_resistance,
        Lower::Positive,
        Some("N"),
        "Yield resistance R_u of the elastic-perfectly-plastic resistance (> 0; a huge value gives an elastic structure)",
    ),
    par(Id::Area, "area", 5, D.area, Lower::Positive, Some("m2"), "Loaded area A: force = area (pressure - ambient_pressure) (> 0)"),
    par(
        Id::AmbientPressure,
        "ambient_pressure",
        6,
        D.ambient_pressure,
        Lower::None,
        Some("Pa"),
        "Subtracted from the input pressure: 0 for an overpressure input, the ambient pressure (e.g. 101325) for an absolute one",
    ),
    par(
        Id::InitialDisplacement,
        "initial_displacement",
        7,
        D.initial_displacement,
        Lower::None,
        Some("m"),
        "Displacement at the start time, elastic: |x0| <= yield_resistance / stiffness",
    ),
    par(Id::InitialVelocity, "initial_velocity", 8, D.initial_velocity, Lower::None, Some("m/s"), "Velocity at the start time"),
    Var {
        id: Id::Pressure,
        name: "pressure",
        vr: 100,
        causality: Causality::Input,
        start: Some(0.0),
        lower: Lower::None,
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
