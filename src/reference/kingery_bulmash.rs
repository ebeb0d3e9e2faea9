//! Kingery-Bulmash free-air blast curves for spherical TNT charges (UFC 3-340-02, Fig. 2-7).
//!
//! # Equations
//!
//! Every curve is a piecewise polynomial fit in the logarithm of the scaled distance
//! Z = R / W^(1/3) [m/kg^(1/3)] (Kingery & Bulmash 1984, ARBRL-TR-02555, "Airblast parameters
//! from TNT spherical air burst and hemispherical surface burst"; reproduced in UFC 3-340-02
//! and coded in ConWep):
//!
//! ```text
//!   U = u0 + u1 log10 Z,        log10 Y = Σ_{k=0..8} c_k U^k,        z_min ≤ Z ≤ z_max,
//! ```
//!
//! | curve | Y | unit | pieces (Z ranges, m/kg^(1/3)) |
//! |---|---|---|---|
//! | [`INCIDENT_OVERPRESSURE`] | P_so | kPa | [0.0531, 40] |
//! | [`SCALED_ARRIVAL_TIME`] | t_a / W^(1/3) | ms/kg^(1/3) | [0.0531, 40] |
//! | [`SCALED_POSITIVE_DURATION`] | t_o / W^(1/3) | ms/kg^(1/3) | [0.147, 0.888], (0.888, 2.28], (2.28, 40] |
//! | [`SCALED_INCIDENT_IMPULSE`] | i_s / W^(1/3) | kPa·ms/kg^(1/3) | [0.0531, 0.792], (0.792, 40] |
//!
//! A point on a shared boundary belongs to the lower piece. The coefficients are in
//! [`INCIDENT_OVERPRESSURE`] etc. and in `docs/kingery_bulmash.md`. [`KingeryBulmash::free_air`]
//! evaluates all four curves for a charge of W kg TNT at R m and returns SI units (Pa, s, Pa·s);
//! its range is the intersection of the curves, 0.147 ≤ Z ≤ 40 m/kg^(1/3). Outside it, and for a
//! non-positive or non-finite mass or distance, it returns [`SolverError::InvalidConfig`] naming
//! the value and the allowed range. The metric limits are the published ones; the fits were made
//! in ft/lb^(1/3) over 0.134 (0.370 for t_o) to 100 ft/lb^(1/3), i.e. up to 39.67 m/kg^(1/3).
//!
//! Not used here: Swisdak (1994), "Simplified Kingery airblast calculations", whose shorter
//! ln-polynomials are fits to the **hemispherical surface-burst** curves (UFC Fig. 2-15), not the
//! free-air ones.
//!
//! # Which coefficients, and the misprints found
//!
//! Seven independent copies of the spherical free-air coefficients were compared term by term
//! (TypeScript, Fortran, C++, two Python implementations, a Python ConWep port in ft-lb units, and
//! the tabulated Fig. 2-7 of OpenRadioss, `pblast_mod.F90`; details in `docs/kingery_bulmash.md`).
//! The adopted metric set is the one on which all copies agree after removing these misprints:
//!
//! * t_o, piece (0.888, 2.28]: c0 printed as **−0.23031841078** (sign lost; +0.23031841078 is
//!   confirmed by the ft-lb set, 0.115874238335 + log10(lb/kg)^(1/3)); makes t_o 2.9 times too small
//!   there and jumps at both piece ends.
//! * t_o, piece (0.888, 2.28]: c5 printed as **+0.00106321963576** in one metric copy (−0.00106… in
//!   the ft-lb set of the same file and everywhere else): a 14 % jump at the piece ends.
//! * t_o, piece (2.28, 40]: c5 printed as **+0.00246738509321** in one copy (−0.00246… elsewhere):
//!   a 30 % jump at Z = 2.28.
//! * i_s, piece [0.0531, 0.792]: c0 printed as **1.43534136453** with the metric U (that is the
//!   ft-lb constant; the metric one is 2.38830516757): i_s nine times too small.
//! * t_o, piece (2.28, 40], ft-lb set: u0 printed as −4.39590**13**4126 in one copy and the slope as
//!   3.15247252**6**4 in another. Converting to metric units (log10 of 1 m/kg^(1/3) in ft/lb^(1/3),
//!   0.40153998907, the same for all 7 other pieces to 1e-12) singles out u0 = −4.39590184126 and
//!   u1 = 3.1524725364 (metric u0 reproduced to 7e-14). Both misprints change t_o by < 1e-6, so only
//!   the unit-conversion check sees them.
//!
//! Not in the curves used here, but seen on the way: the free-air reflected-pressure c2 printed as
//! 0.35119031446 (0.035119031446 elsewhere) and a shock-velocity c7 printed as 0.098926178054
//! (0.0898926178054).
//!
//! # Consistency checks (tests/kingery_bulmash.rs)
//!
//! * **Units.** The metric curves equal the ft-lb (ConWep) curves converted with
//!   1 ft = 0.3048 m, 1 lb = 0.45359237 kg, 1 psi = 6.894757 kPa to 3.9e-6 (the 1984 report's
//!   factors: log10 of 1 m/kg^(1/3) in ft/lb^(1/3) 0.40153998907 instead of 0.40154028419, and
//!   log10(lb/kg)/3 0.1144442 instead of 0.1144448); the slopes u1 are equal in both systems.
//! * **Continuity** at the piece boundaries: i_s jumps by −0.40 % at Z = 0.792, t_o by +0.92 % at
//!   0.888 and +0.086 % at 2.28.
//! * **Monotonicity.** P_so decreases and t_a increases on the whole range. i_s decreases except on
//!   0.4135 < Z < 0.792, where it rises from 136.6 to 196.6 kPa·ms/kg^(1/3): a feature of the 1984
//!   fit itself (every copy, and the OpenRadioss table of Fig. 2-7, has it), not a misprint. t_o is
//!   not monotonic (minima at Z = 0.261 and 1.540, maximum at 1.089), as in the figure.
//! * **Arrival time vs shock speed.** With the Rankine-Hugoniot shock speed of an ideal gas
//!   (γ = 1.4, p0 = 101.325 kPa, c0 = 340.3 m/s), U = c0 sqrt(1 + (γ+1)/(2γ) P_so/p0)
//!   ([`rankine_hugoniot_shock_speed`]), the fits satisfy d t_a/dR = 1/U to within −6.9 % … +6.6 %
//!   locally, t_a(Z) − t_a(0.0531) = ∫ dZ/U to within 4.8 % for every Z ≥ 0.106 (the largest
//!   deviations close in, where real air is not a γ = 1.4 gas) and to 0.15 % over [0.0531, 40].
//!   Pairing the free-air t_a with the hemispherical P_so fails this check (local ratio up to
//!   1.20, cumulative deviation 18.6 %).
//! * **Reference values.** P_so = 935 kPa at Z = 1 and 11.09 kPa at Z = 10 (Kinney-Graham 1985:
//!   1009 and 9.99 kPa; Henrych 1979: 800 and 11.0 kPa; Brode 1955: 826 and 9.9 kPa). Over the
//!   whole range P_so / P_Kinney-Graham lies in [0.811, 1.112]. The OpenRadioss Fig. 2-7 tables
//!   agree with the adopted curves to < 3e-5 inside the pieces (≤ 0.17 % next to the piece
//!   boundaries and at Z = 40, where the table seems to blend or round).
//! * **Impulse vs pulse shape.** A Friedlander pulse P(t) = P_so (1 − t/t_o) e^(−b t/t_o) has
//!   i/(P_so t_o) = 1/b − (1 − e^(−b))/b² ∈ (0, ½] for b ≥ 0. The fits give 0.078 … 0.4999 on
//!   [0.147, 33.4] (b from 11.8 close in to ≈ 0 far out), and up to 0.5027 (Z = 36.9) on
//!   (33.4, 40]: a 0.5 % excess near the end of the fitted range (no b ≥ 0 fits there).

use crate::error::{Result, SolverError};
use std::borrow::Cow;

/// Ambient pressure of the blast curves, p0 = 101.325 kPa \[Pa\].
pub const AMBIENT_PRESSURE: f64 = 101_325.0;
/// Ambient sound speed used for the shock-speed check, c0 = 340.3 m/s.
pub const AMBIENT_SOUND_SPEED: f64 = 340.3;
/// Ratio of specific heats of air, γ = 1.4.
pub const GAMMA_AIR: f64 = 1.4;
/// TNT equivalence: 1 kg TNT := 4.184 MJ.
pub const TNT_SPECIFIC_ENERGY: f64 = 4.184e6;

/// Shock speed from the incident overpressure by the Rankine-Hugoniot relations of an ideal gas
/// at rest: U = c0 sqrt(1 + (γ + 1)/(2γ) Δp/p0), with [`AMBIENT_SOUND_SPEED`], [`GAMMA_AIR`] and
/// [`AMBIENT_PRESSURE`]; `overpressure` in Pa, result in m/s.
pub fn rankine_hugoniot_shock_speed(overpressure: f64) -> f64 {
    AMBIENT_SOUND_SPEED * (1.0 + (GAMMA_AIR + 1.0) / (2.0 * GAMMA_AIR) * overpressure / AMBIENT_PRESSURE).sqrt()
}

/// One polynomial piece of a curve: log10 Y = Σ c_k U^k with U = u0 + u1 log10 Z, for
/// z_min ≤ Z ≤ z_max (Z in m/kg^(1/3)). Unused high-order coefficients are 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Lower end of the piece [m/kg^(1/3)].
    pub z_min: f64,
    /// Upper end of the piece [m/kg^(1/3)].
    pub z_max: f64,
    /// U = u0 + u1 log10 Z: the constant.
    pub u0: f64,
    /// U = u0 + u1 log10 Z: the slope.
    pub u1: f64,
    /// c_0 … c_9 of log10 Y = Σ c_k U^k.
    pub c: [f64; 10],
}

impl Segment {
    /// log10 Y at Z (no range check).
    #[inline]
    pub fn log10_value(&self, z: f64) -> f64 {
        let u = self.u0 + self.u1 * z.log10();
        self.c.iter().rev().fold(0.0, |acc, &c| acc * u + c)
    }
    /// Y at Z (no range check).
    #[inline]
    pub fn value(&self, z: f64) -> f64 {
        10f64.powf(self.log10_value(z))
    }
}

/// A Kingery-Bulmash curve: its name, unit and pieces in increasing Z (contiguous).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// What the curve gives (for messages).
    pub name: &'static str,
    /// Unit of the value.
    pub unit: &'static str,
    /// The pieces, in increasing Z; piece k covers (z_min_k, z_max_k], the first also z_min_0.
    pub segments: Cow<'static, [Segment]>,
}

impl Curve {
    /// Lower end of the fitted range [m/kg^(1/3)].
    pub fn z_min(&self) -> f64 {
        self.segments.first().map_or(f64::NAN, |s| s.z_min)
    }
    /// Upper end of the fitted range [m/kg^(1/3)].
    pub fn z_max(&self) -> f64 {
        self.segments.last().map_or(f64::NAN, |s| s.z_max)
    }
    /// The piece that covers Z, or `None` outside the range (or for a NaN Z).
    pub fn segment(&self, z: f64) -> Option<&Segment> {
        if !(z >= self.z_min() && z <= self.z_max()) {
            return None;
        }
        self.segments.iter().find(|s| z <= s.z_max)
    }
    /// The curve at scaled distance Z [m/kg^(1/3)], in [`Curve::unit`]; an error outside the
    /// fitted range.
    pub fn eval(&self, z: f64) -> Result<f64> {
        match self.segment(z) {
            Some(s) => Ok(s.value(z)),
            None => Err(SolverError::invalid(
                format!("scaled distance Z = R/W^(1/3) for the Kingery-Bulmash {} curve", self.name),
                z,
                format!("{} <= Z <= {} m/kg^(1/3)", self.z_min(), self.z_max()),
            )),
        }
    }
}

const fn seg(z_min: f64, z_max: f64, u0: f64, u1: f64, c9: [f64; 9]) -> Segment {
    let mut c = [0.0; 10];
    let mut k = 0;
    while k < 9 {
        c[k] = c9[k];
        k += 1;
    }
    Segment { z_min, z_max, u0, u1, c }
}

/// Incident (side-on) peak overpressure P_so \[kPa\], spherical free-air burst.
pub const INCIDENT_OVERPRESSURE: Curve = Curve {
    name: "incident overpressure P_so",
    unit: "kPa",
    segments: Cow::Borrowed(&[seg(
        0.0531,
        40.0,
        -0.214362789151,
        1.35034249993,
        [
            2.611368669,
            -1.69012801396,
            0.00804973591951,
            0.336743114941,
            -0.00516226351334,
            -0.0809228619888,
            -0.00478507266747,
            0.00793030472242,
            0.0007684469735,
        ],
    )]),
};

/// Scaled arrival time t_a / W^(1/3) [ms/kg^(1/3)], spherical free-air burst.
pub const SCALED_ARRIVAL_TIME: Curve = Curve {
    name: "scaled arrival time t_a/W^(1/3)",
    unit: "ms/kg^(1/3)",
    segments: Cow::Borrowed(&[seg(
        0.0531,
        40.0,
        -0.253273111999,
        1.37407043777,
        [
            0.0720707787637,
            1.36456871214,
            -0.0570035692784,
            -0.182832224796,
            0.0118851436014,
            0.0432648687627,
            -0.0007997367834,
            -0.00436073555033,
            0.0,
        ],
    )]),
};

/// Scaled positive-phase duration t_o / W^(1/3) [ms/kg^(1/3)], spherical free-air burst.
pub const SCALED_POSITIVE_DURATION: Curve = Curve {
    name: "scaled positive-phase duration t_o/W^(1/3)",
    unit: "ms/kg^(1/3)",
    segments: Cow::Borrowed(&[
        seg(
            0.147,
            0.888,
            2.26367268496,
            5.11588554305,
            [
                -0.686608550419,
                0.164953518069,
                0.127788499497,
                0.00291430135946,
                0.00187957449227,
                0.0173413962543,
                0.00269739758043,
                -0.00361976502798,
                -0.00100926577934,
            ],
        ),
        seg(
            0.888,
            2.28,
            -1.33361206714,
            9.2996288611,
            [
                0.23031841078,
                -0.0297944268969,
                0.0306329542941,
                0.0183405574074,
                -0.0173964666286,
                -0.00106321963576,
                0.0056206003128,
                0.0001618217499,
                -0.0006860188944,
            ],
        ),
        seg(
            2.28,
            40.0,
            -3.13005805346,
            3.1524725364,
            [
                0.621036276475,
                0.0967031995552,
                -0.00801302059667,
                0.00482705779732,
                0.00187587272287,
                -0.00246738509321,
                -0.000841116668,
                0.0006193291052,
                0.0,
            ],
        ),
    ]),
};

/// Scaled incident positive impulse i_s / W^(1/3) [kPa·ms/kg^(1/3)], spherical free-air burst.
pub const SCALED_INCIDENT_IMPULSE: Curve = Curve {
    name: "scaled incident impulse i_s/W^(1/3)",
    unit: "kPa*ms/kg^(1/3)",
    segments: Cow::Borrowed(&[
        seg(
            0.0531,
            0.792,
            2.34723921354,
            3.24299066475,
            [2.38830516757, -0.443749377691, 0.168825414684, 0.0348138030308, -0.010435192824, 0.0, 0.0, 0.0, 0.0],
        ),
        seg(
            0.792,
            40.0,
            -1.75305660315,
            2.30629231803,
            [
                1.55197227115,
                -0.40463292088,
                -0.0142721946082,
                0.00912366316617,
                -0.0006750681404,
                -0.00800863718901,
                0.00314819515931,
                0.00152044783382,
                -0.0007470265899,
            ],
        ),
    ]),
};

/// Normally reflected peak overpressure P_r \[kPa\], spherical free-air burst (the pressure
/// on a rigid surface facing the charge, the incident shock meeting it head-on; UFC 3-340-02
/// Fig. 2-7). The ft-lb set of the same fits (psi, ft/lb^(1/3)) has c0 = 2.39106134946 and
/// u0 = −0.756579301809: c0 differs by log10(6.894757 kPa/psi) and u0 by u1 log10(3.2808 ×
/// 2.20462^(-1/3)), as for the incident curves. One copy seen prints c9 as −0.00387126276058;
/// the ft-lb set and the other copies have −0.00397126276058.
pub const REFLECTED_OVERPRESSURE: Curve = Curve {
    name: "normally reflected overpressure P_r",
    unit: "kPa",
    segments: Cow::Borrowed(&[Segment {
        z_min: 0.0531,
        z_max: 40.0,
        u0: -0.214362789151,
        u1: 1.35034249993,
        c: [
            3.22958031387,
            -2.21400538997,
            0.035119031446,
            0.657599992109,
            0.0141818951887,
            -0.243076636231,
            -0.0158699803158,
            0.0492741184234,
            0.00227639644004,
            -0.00397126276058,
        ],
    }]),
};

/// Scaled normally reflected impulse i_r / W^(1/3) \[kPa·ms/kg^(1/3)\], spherical free-air
/// burst (ft-lb set: c0 = 1.60579280091 in psi·ms/lb^(1/3), the same c1…c3).
pub const SCALED_REFLECTED_IMPULSE: Curve = Curve {
    name: "scaled normally reflected impulse i_r/W^(1/3)",
    unit: "kPa·ms/kg^(1/3)",
    segments: Cow::Borrowed(&[seg(
        0.0531,
        40.0,
        -0.204004553231,
        1.37882996018,
        [2.55875660396, -0.903118886091, 0.101771877942, -0.0242139751146, 0.0, 0.0, 0.0, 0.0, 0.0],
    )]),
};

/// Blast-wave parameters at a point, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlastParameters {
    /// Incident (side-on) peak overpressure P_so \[Pa\].
    pub peak_overpressure: f64,
    /// Arrival time t_a \[s\].
    pub arrival_time: f64,
    /// Positive-phase duration t_o \[s\].
    pub positive_duration: f64,
    /// Incident positive impulse i_s [Pa·s].
    pub impulse: f64,
}

/// Scaled blast-wave parameters at scaled distance Z, in the units of the curves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaledBlastParameters {
    /// Z = R/W^(1/3) [m/kg^(1/3)].
    pub scaled_distance: f64,
    /// P_so \[kPa\].
    pub peak_overpressure_kpa: f64,
    /// t_a/W^(1/3) [ms/kg^(1/3)].
    pub arrival_time_ms: f64,
    /// t_o/W^(1/3) [ms/kg^(1/3)].
    pub positive_duration_ms: f64,
    /// i_s/W^(1/3) [kPa·ms/kg^(1/3)].
    pub impulse_kpa_ms: f64,
}

/// The Kingery-Bulmash spherical free-air burst of a TNT charge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct KingeryBulmash;

/// The air the blast runs in, for Sachs scaling of the curves ([`KingeryBulmash::free_air_in`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ambient {
    /// Pressure p_a \[Pa\].
    pub pressure: f64,
    /// Sound speed c_a \[m/s\].
    pub sound_speed: f64,
}

impl Ambient {
    /// The sea-level air of the curves: 101 325 Pa, 1.225 kg/m³, γ = 1.4 (c = 340.3 m/s).
    pub fn sea_level() -> Self {
        Ambient { pressure: AMBIENT_PRESSURE, sound_speed: (1.4 * AMBIENT_PRESSURE / 1.225f64).sqrt() }
    }

    /// Sachs' factors against sea level: (s, P, t, i) with s = (p_a/p0)^(1/3) the factor of
    /// the distance, p_a/p0 that of the pressures, (c0/c_a)/s that of the times and
    /// (c0/c_a) s² that of the impulses. Sachs: P/p_a, t c_a (p_a/E)^(1/3) and
    /// i c_a / (p_a^(2/3) E^(1/3)) are functions of R (p_a/E)^(1/3) alone, so the curves at
    /// (W, R) in this air are the sea-level curves at (W, R s) scaled by these factors.
    /// Exactly (1, 1, 1, 1) at sea level.
    pub fn sachs_factors(&self) -> (f64, f64, f64, f64) {
        let sea = Ambient::sea_level();
        if *self == sea {
            return (1.0, 1.0, 1.0, 1.0);
        }
        let (rp, rc) = (self.pressure / sea.pressure, sea.sound_speed / self.sound_speed);
        let s = rp.cbrt();
        (s, rp, rc / s, rc * s * s)
    }
}

impl KingeryBulmash {
    /// Smallest scaled distance at which all four curves are defined [m/kg^(1/3)].
    pub const Z_MIN: f64 = 0.147;
    /// Largest scaled distance of the curves [m/kg^(1/3)].
    pub const Z_MAX: f64 = 40.0;

    /// The four curves: P_so, t_a, t_o, i_s.
    pub fn curves() -> [&'static Curve; 4] {
        [&INCIDENT_OVERPRESSURE, &SCALED_ARRIVAL_TIME, &SCALED_POSITIVE_DURATION, &SCALED_INCIDENT_IMPULSE]
    }

    /// Z = R / W^(1/3) for a TNT mass W \[kg\] and a distance R \[m\], both finite and > 0.
    pub fn scaled_distance(mass_kg: f64, distance_m: f64) -> Result<f64> {
        if !(mass_kg.is_finite() && mass_kg > 0.0) {
            return Err(SolverError::invalid("TNT charge mass W [kg]", mass_kg, "finite and > 0"));
        }
        if !(distance_m.is_finite() && distance_m > 0.0) {
            return Err(SolverError::invalid("distance from the charge centre R [m]", distance_m, "finite and > 0"));
        }
        Ok(distance_m / mass_kg.cbrt())
    }

    /// All four scaled parameters at Z, for [`KingeryBulmash::Z_MIN`] ≤ Z ≤ [`KingeryBulmash::Z_MAX`].
    pub fn scaled(z: f64) -> Result<ScaledBlastParameters> {
        if !(Self::Z_MIN..=Self::Z_MAX).contains(&z) {
            return Err(SolverError::invalid(
                "scaled distance Z = R/W^(1/3) [m/kg^(1/3)]",
                z,
                format!("{} <= Z <= {} (range of all four Kingery-Bulmash free-air curves)", Self::Z_MIN, Self::Z_MAX),
            ));
        }
        Ok(ScaledBlastParameters {
            scaled_distance: z,
            peak_overpressure_kpa: INCIDENT_OVERPRESSURE.eval(z)?,
            arrival_time_ms: SCALED_ARRIVAL_TIME.eval(z)?,
            positive_duration_ms: SCALED_POSITIVE_DURATION.eval(z)?,
            impulse_kpa_ms: SCALED_INCIDENT_IMPULSE.eval(z)?,
        })
    }

    /// The normally reflected peak overpressure (Pa) and impulse (Pa·s) at `distance_m` from a
    /// spherical charge of `mass_kg` kg TNT, for 0.0531 ≤ Z ≤ 40 m/kg^(1/3).
    pub fn reflected(mass_kg: f64, distance_m: f64) -> Result<(f64, f64)> {
        let z = Self::scaled_distance(mass_kg, distance_m)?;
        Ok((REFLECTED_OVERPRESSURE.eval(z)? * 1e3, SCALED_REFLECTED_IMPULSE.eval(z)? * mass_kg.cbrt()))
    }

    /// [`KingeryBulmash::reflected`] in the air `ambient` (Sachs scaling,
    /// [`Ambient::sachs_factors`]); the scaled distance of the curves is Z = R s / W^(1/3).
    pub fn reflected_in(mass_kg: f64, distance_m: f64, ambient: Ambient) -> Result<(f64, f64)> {
        let (s, fp, _, fi) = ambient.sachs_factors();
        let (p, i) = Self::reflected(mass_kg, distance_m * s)?;
        Ok((p * fp, i * fi))
    }

    /// [`KingeryBulmash::free_air`] in the air `ambient` (Sachs scaling,
    /// [`Ambient::sachs_factors`]): the sea-level curves at R s, their pressures times p_a/p0,
    /// times times (c0/c_a)/s, impulses times (c0/c_a) s².
    pub fn free_air_in(mass_kg: f64, distance_m: f64, ambient: Ambient) -> Result<BlastParameters> {
        let (s, fp, ft, fi) = ambient.sachs_factors();
        let b = Self::free_air(mass_kg, distance_m * s)?;
        Ok(BlastParameters {
            peak_overpressure: b.peak_overpressure * fp,
            arrival_time: b.arrival_time * ft,
            positive_duration: b.positive_duration * ft,
            impulse: b.impulse * fi,
        })
    }

    /// Free-air blast parameters (SI units) at `distance_m` from a spherical charge of
    /// `mass_kg` kg TNT. Error if the mass or distance is not finite and > 0, or if
    /// Z = R/W^(1/3) lies outside [0.147, 40] m/kg^(1/3) (the message gives the distances that fit).
    pub fn free_air(mass_kg: f64, distance_m: f64) -> Result<BlastParameters> {
        let z = Self::scaled_distance(mass_kg, distance_m)?;
        let w3 = mass_kg.cbrt();
        if !(Self::Z_MIN..=Self::Z_MAX).contains(&z) {
            return Err(SolverError::invalid(
                "scaled distance Z = R/W^(1/3) [m/kg^(1/3)]",
                format!("{z} (R = {distance_m} m, W = {mass_kg} kg)"),
                format!(
                    "{} <= Z <= {}, i.e. {} m <= R <= {} m for this charge",
                    Self::Z_MIN,
                    Self::Z_MAX,
                    Self::Z_MIN * w3,
                    Self::Z_MAX * w3
                ),
            ));
        }
        let s = Self::scaled(z)?;
        Ok(BlastParameters {
            peak_overpressure: s.peak_overpressure_kpa * 1e3,
            arrival_time: s.arrival_time_ms * 1e-3 * w3,
            positive_duration: s.positive_duration_ms * 1e-3 * w3,
            impulse: s.impulse_kpa_ms * w3,
        })
    }
}
