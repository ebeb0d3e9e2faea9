//! The SDOF model of blast design practice (UFC 3-340-02 ch. 3, Biggs 1964 ch. 2 and 5),
//! integrated exactly for a load held constant over each communication step.
//!
//! # Equation of motion
//!
//! ```text
//! M x'' + C x' + R(x) = F,        F = A (p - p_amb)   (held constant over a step)
//! ```
//!
//! `x` is positive away from the blast (the sign of the velocity fed back to the blast FMU
//! as `wall_velocity`). `C = damping + 2 damping_ratio sqrt(K M)`. The resistance is
//! elastic-perfectly-plastic: `x = x_p + u`, with the plastic offset (permanent set) `x_p`
//! and the elastic deformation `u`, `|u| <= x_e = R_u / K`, `R = K u`.
//!
//! * **Elastic** (`|u| < x_e`, or `|u| = x_e` and moving inwards): `x_p` is constant and
//!   `y = u - F/K` obeys `y'' + 2 zeta omega y' + omega^2 y = 0`, `omega = sqrt(K/M)`,
//!   `zeta = C / (2 sqrt(K M))`. With the impulse response `psi` (`psi(0) = 0`,
//!   `psi'(0) = 1`) and `phi = psi' + 2 zeta omega psi` (`phi(0) = 1`, `phi'(0) = 0`):
//!   `u(t) = u0 + y0 (phi(t) - 1) + v0 psi(t)`, `v(t) = -omega^2 y0 psi(t) + v0 psi'(t)`, where
//!   * undamped / underdamped (`zeta < 1`, `omega_d = omega sqrt(1 - zeta^2)`):
//!     `psi = exp(-zeta omega t) sin(omega_d t) / omega_d`;
//!   * critically damped (`zeta = 1`): `psi = t exp(-omega t)`;
//!   * overdamped (`zeta > 1`, `omega_h = omega sqrt(zeta^2 - 1)`):
//!     `psi = exp(-zeta omega t) sinh(omega_h t) / omega_h
//!          = (exp(r1 t) - exp(r2 t)) / (2 omega_h)`, `r1,2 = -zeta omega +- omega_h`
//!     (`r1 = -omega^2 / (zeta omega + omega_h)` without cancellation; the exponential form is
//!     used for `omega_h t > 1`, where `exp(-zeta omega t)` could underflow).
//!
//!   `phi - 1` is evaluated with `expm1` and `1 - cos a = 2 sin^2(a/2)` so that small steps lose
//!   no digits.
//! * **Plastic** (`u = s x_e`, `s = +-1`, `s v > 0`): `R = s R_u` and with `G = F - s R_u`,
//!   `beta = C / M`: `v(t) = v0 exp(-beta t) + (G/M) E1(t)`, `x_p(t) = x_p0 + v0 E1(t) + (G/M) E2(t)`,
//!   `E1 = (1 - exp(-beta t)) / beta`, `E2 = (t - E1) / beta` (`t` and `t^2/2` for `beta = 0`;
//!   a series for `beta t < 1/2`). The velocity reverses at
//!   `t* = ln(1 - v0 beta M / G) / beta` (`-v0 M / G` undamped) when `s G < 0`; the motion then
//!   continues elastically from `u = s x_e`, `v = 0` (unloading from the plastic offset).
//!
//! # Transitions inside a step
//!
//! In an elastic phase the velocity zeros are `pi / omega_d` apart (at most one for
//! `zeta >= 1`), so the phase is cut into pieces of `pi / (2 omega_d)` with at most one sign
//! change of `v` each; a sign change is located by bisection, and `u` is monotone between the
//! turning points. In each monotone part a crossing of `+-x_e` (yield) is located by bisection
//! on the closed form down to adjacent doubles of the local time (relative 2.2e-16). A yield
//! ends the phase: `u` is set to `s x_e` exactly and `x_p` takes the difference, so `x` is
//! continuous. The answer is therefore independent of the communication step for a
//! piecewise-constant load up to round-off.
//!
//! # Bounded work
//!
//! Every phase, quarter-period piece and quadrature piece of one step is counted ([`Work`]); a
//! step that would need more than [`MAX_WORK`] is refused before it runs away (a long step of a
//! stiff or heavily damped structure), and the state is left unchanged. So is a step whose
//! outputs are not all finite.
//!
//! # Energies
//!
//! `external_work = sum F dx` (exact for a load constant over each step: `int F v dt = F dx`),
//! `kinetic = M v^2 / 2`, `strain = K u^2 / 2` (recoverable), `dissipated = R_u sum |dx_p| +
//! int C v^2 dt`; the damping integral is 8-point Gauss-Legendre quadrature of the closed-form
//! velocity on pieces with `(omega + 2 zeta omega) dt <= 1` (relative error below 1e-16), not a
//! residual of the balance. With initial conditions, `external_work + E0 = kinetic + strain +
//! dissipated`, `E0 = M v0^2/2 + K x0^2/2`.

use crate::variables::{Causality, VARIABLES, num, parameter};

/// Parameters of the structure and its load (ranges: [`crate::variables`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass `M` (kg), [`crate::variables::MASS_RANGE`].
    pub mass: f64,
    /// Stiffness `K` (N/m), [`crate::variables::STIFFNESS_RANGE`].
    pub stiffness: f64,
    /// Viscous damping coefficient (N s/m), [`crate::variables::DAMPING_RANGE`].
    pub damping: f64,
    /// Damping ratio added to `damping` as `2 zeta sqrt(K M)`, [`crate::variables::DAMPING_RATIO_RANGE`].
    pub damping_ratio: f64,
    /// Yield resistance `R_u` (N), [`crate::variables::YIELD_RESISTANCE_RANGE`] (use a large
    /// value for a purely elastic structure).
    pub yield_resistance: f64,
    /// Loaded area `A` (m^2), [`crate::variables::AREA_RANGE`].
    pub area: f64,
    /// Pressure subtracted from the input before it is multiplied by the area (Pa), finite.
    pub ambient_pressure: f64,
    /// Displacement at the start time (m), `|x0| <= R_u / K` (elastic, no permanent set).
    pub initial_displacement: f64,
    /// Velocity at the start time (m/s), finite.
    pub initial_velocity: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            mass: 100.0,
            stiffness: 1.0e6,
            damping: 0.0,
            damping_ratio: 0.0,
            yield_resistance: 5.0e4,
            area: 1.0,
            ambient_pressure: 0.0,
            initial_displacement: 0.0,
            initial_velocity: 0.0,
        }
    }
}

impl Params {
    /// Total damping coefficient `C` (N s/m).
    pub fn c(&self) -> f64 {
        self.damping + 2.0 * self.damping_ratio * (self.stiffness * self.mass).sqrt()
    }

    /// Elastic limit `x_e = R_u / K` (m).
    pub fn yield_displacement(&self) -> f64 {
        self.yield_resistance / self.stiffness
    }

    /// Every parameter in its range (the ranges of [`crate::variables::VARIABLES`], as
    /// `fmi2SetReal` checks them) and `|initial_displacement| <= R_u / K`, or a message naming
    /// the first bad one and its range.
    pub fn validate(&self) -> Result<(), String> {
        for v in VARIABLES.iter().filter(|v| v.causality == Causality::Parameter) {
            v.check(parameter(self, v.id).expect("a parameter"))?;
        }
        let xe = self.yield_displacement();
        let x0 = self.initial_displacement;
        if !(x0.is_finite() && x0.abs() <= xe) {
            return Err(format!(
                "initial_displacement = {} m is out of range: it must lie in the elastic range [-{xe}, {xe}] m (yield_resistance / stiffness)",
                num(x0),
                xe = num(xe)
            ));
        }
        Ok(())
    }
}

/// Damping regime of the elastic phase.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    /// `zeta < 1`: `omega_d`.
    Under(f64),
    /// `zeta = 1`.
    Critical,
    /// `zeta > 1`: `omega_h`.
    Over(f64),
}

/// Constants of the oscillator derived from the parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Osc {
    w: f64,
    zw: f64,
    kind: Kind,
}

impl Osc {
    fn new(p: &Params) -> Osc {
        let w = (p.stiffness / p.mass).sqrt();
        let z = p.c() / (2.0 * (p.stiffness * p.mass).sqrt());
        let kind = if z < 1.0 {
            Kind::Under(w * ((1.0 - z) * (1.0 + z)).sqrt())
        } else if z == 1.0 {
            Kind::Critical
        } else {
            Kind::Over(w * ((z - 1.0) * (z + 1.0)).sqrt())
        };
        Osc { w, zw: z * w, kind }
    }

    /// `(phi - 1, psi, psi')` at `t >= 0`.
    fn kernel(&self, t: f64) -> (f64, f64, f64) {
        let zw = self.zw;
        match self.kind {
            Kind::Under(wd) => {
                let e = (-zw * t).exp();
                let em1 = (-zw * t).exp_m1();
                let (s, c) = (wd * t).sin_cos();
                let h = (0.5 * wd * t).sin();
                let s_wd = s / wd;
                (em1 * c - 2.0 * h * h + e * zw * s_wd, e * s_wd, e * (c - zw * s_wd))
            }
            Kind::Critical => {
                let e = (-zw * t).exp();
                ((-zw * t).exp_m1() + e * zw * t, e * t, e * (1.0 - zw * t))
            }
            Kind::Over(wh) if wh * t <= 1.0 => {
                let e = (-zw * t).exp();
                let em1 = (-zw * t).exp_m1();
                let (sh, ch) = ((wh * t).sinh(), (wh * t).cosh());
                let h = (0.5 * wh * t).sinh();
                let sh_wh = sh / wh;
                (em1 * ch + 2.0 * h * h + e * zw * sh_wh, e * sh_wh, e * (ch - zw * sh_wh))
            }
            Kind::Over(wh) => {
                let r1 = -self.w * self.w / (zw + wh);
                let r2 = -zw - wh;
                let (e1, e2) = ((r1 * t).exp(), (r2 * t).exp());
                let d = 2.0 * wh;
                ((-r2 * (r1 * t).exp_m1() + r1 * (r2 * t).exp_m1()) / d, (e1 - e2) / d, (r1 * e1 - r2 * e2) / d)
            }
        }
    }

    /// Rate that bounds the variation of the elastic solution (for quadrature pieces).
    fn rate(&self) -> f64 {
        self.w + 2.0 * self.zw
    }
}

/// 8-point Gauss-Legendre nodes and weights on [-1, 1].
const GL: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// `int_0^T f dt` by 8-point Gauss-Legendre on pieces with `rate * dt <= 1`, the pieces
/// counted in `work` (and refused before any is computed when they would pass the cap).
fn quad(f: impl Fn(f64) -> f64, t_end: f64, rate: f64, work: &mut Work) -> Result<f64, Overrun> {
    if t_end <= 0.0 {
        return Ok(0.0);
    }
    let n = (t_end * rate).ceil().max(1.0);
    work.take(Piece::Quadrature, n, t_end / n)?;
    let n = n as usize;
    let dt = t_end / n as f64;
    let mut s = 0.0;
    for i in 0..n {
        let c = (i as f64 + 0.5) * dt;
        let h = 0.5 * dt;
        for (x, w) in GL {
            s += w * h * (f(c - h * x) + f(c + h * x));
        }
    }
    Ok(s)
}

/// First `t` in `(lo, hi]` with `pred(t)` true, given `!pred(lo)` and `pred(hi)`, to adjacent doubles.
fn bisect(mut lo: f64, mut hi: f64, pred: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if pred(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The most pieces one step may take: elastic and plastic phases, pieces of a quarter period
/// `pi / (2 omega_d)` of an elastic phase, and quadrature pieces `1 / (omega + 2 zeta omega)`
/// (elastic) or `1 / beta` (plastic) of the damping work, all counted together. Each piece is
/// bounded work (a few closed-form evaluations, at most two bisections of at most 200
/// halvings, 8 quadrature nodes), so one step is bounded; a step that would need more is
/// refused (the FMI layer: fmi2Discard) and leaves the state unchanged.
pub const MAX_WORK: u64 = 250_000;

/// What a piece of work is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Piece {
    /// An elastic or plastic phase (between two transitions).
    Phase,
    /// A quarter-period piece of an elastic phase.
    Elastic,
    /// A quadrature piece of the damping work.
    Quadrature,
}

/// The pieces one step took (see [`MAX_WORK`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Work {
    /// Elastic and plastic phases.
    pub phases: u64,
    /// Quarter-period pieces of elastic phases.
    pub elastic_pieces: u64,
    /// Quadrature pieces of the damping work.
    pub quadrature_pieces: u64,
}

/// The cap was reached: `wanted` more pieces of the kind `piece`, each `len` seconds long
/// (0 for phases), did not fit.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Overrun {
    piece: Piece,
    wanted: f64,
    len: f64,
}

impl Work {
    /// All pieces.
    pub fn total(&self) -> u64 {
        self.phases + self.elastic_pieces + self.quadrature_pieces
    }

    fn take(&mut self, piece: Piece, n: f64, len: f64) -> Result<(), Overrun> {
        // A non-finite count does not fit either.
        if n.is_nan() || n > (MAX_WORK - self.total()) as f64 {
            return Err(Overrun { piece, wanted: n, len });
        }
        let n = n as u64;
        match piece {
            Piece::Phase => self.phases += n,
            Piece::Elastic => self.elastic_pieces += n,
            Piece::Quadrature => self.quadrature_pieces += n,
        }
        Ok(())
    }
}

/// The state of the structure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Time (s).
    pub time: f64,
    /// Plastic offset `x_p` (m).
    pub plastic: f64,
    /// Elastic deformation `u` (m), `|u| <= x_e`.
    pub elastic: f64,
    /// Velocity (m/s).
    pub velocity: f64,
    /// 0 elastic, +-1 yielding in the positive / negative direction.
    pub regime: i8,
    /// `max |x|` so far (m).
    pub max_abs: f64,
    /// `sum F dx` (J).
    pub external_work: f64,
    /// `R_u sum |dx_p|` (J).
    pub plastic_work: f64,
    /// `int C v^2 dt` (J).
    pub damping_work: f64,
}

/// Derived outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// `x = x_p + u` (m).
    pub displacement: f64,
    /// `v` (m/s).
    pub velocity: f64,
    /// `R = K u` (N).
    pub resistance: f64,
    /// `max |x|` (m).
    pub max_displacement: f64,
    /// `max |x| / x_e`.
    pub ductility: f64,
    /// `x_p` (m).
    pub plastic_displacement: f64,
    /// `M v^2 / 2` (J).
    pub kinetic_energy: f64,
    /// `K u^2 / 2` (J).
    pub strain_energy: f64,
    /// Plastic work plus damping work (J).
    pub dissipated_energy: f64,
    /// `int F v dt` (J).
    pub external_work: f64,
}

impl Outputs {
    /// The outputs with their variable names and units.
    pub fn named(&self) -> [(&'static str, f64, &'static str); 10] {
        [
            ("displacement", self.displacement, " m"),
            ("velocity", self.velocity, " m/s"),
            ("resistance", self.resistance, " N"),
            ("max_displacement", self.max_displacement, " m"),
            ("ductility", self.ductility, ""),
            ("plastic_displacement", self.plastic_displacement, " m"),
            ("kinetic_energy", self.kinetic_energy, " J"),
            ("strain_energy", self.strain_energy, " J"),
            ("dissipated_energy", self.dissipated_energy, " J"),
            ("external_work", self.external_work, " J"),
        ]
    }

    /// The first output that is not finite, as `name = value unit`, if any.
    pub fn non_finite(&self) -> Option<String> {
        self.named().into_iter().find(|(_, v, _)| !v.is_finite()).map(|(n, v, u)| format!("{n} = {v}{u}"))
    }
}

impl State {
    /// The state at the start time: elastic, no permanent set.
    pub fn initial(p: &Params, t0: f64) -> State {
        State {
            time: t0,
            plastic: 0.0,
            elastic: p.initial_displacement,
            velocity: p.initial_velocity,
            regime: 0,
            max_abs: p.initial_displacement.abs(),
            external_work: 0.0,
            plastic_work: 0.0,
            damping_work: 0.0,
        }
    }

    /// Displacement `x` (m).
    pub fn displacement(&self) -> f64 {
        self.plastic + self.elastic
    }

    /// The outputs.
    pub fn outputs(&self, p: &Params) -> Outputs {
        let xe = p.yield_displacement();
        Outputs {
            displacement: self.displacement(),
            velocity: self.velocity,
            resistance: p.stiffness * self.elastic,
            max_displacement: self.max_abs,
            ductility: self.max_abs / xe,
            plastic_displacement: self.plastic,
            kinetic_energy: 0.5 * p.mass * self.velocity * self.velocity,
            strain_energy: 0.5 * p.stiffness * self.elastic * self.elastic,
            dissipated_energy: self.plastic_work + self.damping_work,
            external_work: self.external_work,
        }
    }

    fn note_position(&mut self) {
        self.max_abs = self.max_abs.max(self.displacement().abs());
    }

    /// The first field that is not finite, as `name = value`, if any.
    pub fn non_finite(&self) -> Option<String> {
        [
            ("time", self.time),
            ("plastic", self.plastic),
            ("elastic", self.elastic),
            ("velocity", self.velocity),
            ("max_abs", self.max_abs),
            ("external_work", self.external_work),
            ("plastic_work", self.plastic_work),
            ("damping_work", self.damping_work),
        ]
        .into_iter()
        .find(|(_, v)| !v.is_finite())
        .map(|(n, v)| format!("{n} = {v}"))
    }

    /// Advance by `h > 0` under the constant force `force` (N); returns the pieces it took.
    /// Refused, leaving `self` unchanged: a non-finite or non-positive `h`, a non-finite force,
    /// a step needing more than [`MAX_WORK`] pieces, and a result with an output (or a state
    /// field) that is not finite.
    pub fn step(&mut self, p: &Params, force: f64, h: f64) -> Result<Work, String> {
        if !(h.is_finite() && h > 0.0 && force.is_finite()) {
            return Err(format!("step of {h} s under {force} N: the step must be finite and > 0 and the force finite"));
        }
        let mut s = *self;
        let osc = Osc::new(p);
        let mut work = Work::default();
        let mut done = 0.0;
        while done < h {
            let dt = s.phase(p, &osc, force, h - done, &mut work).map_err(|o| overrun_message(p, &osc, h, &work, o))?;
            done = if dt >= h - done { h } else { done + dt };
        }
        s.time = self.time + h;
        if let Some(bad) = s.outputs(p).non_finite().or_else(|| s.non_finite()) {
            let o = s.outputs(p);
            return Err(format!(
                "the result of the step of {} s under {} N is not finite: {bad} (x = {} m, v = {} m/s)",
                num(h),
                num(force),
                num(o.displacement),
                num(o.velocity)
            ));
        }
        *self = s;
        Ok(work)
    }

    /// One phase (elastic or plastic) for up to `rem`; returns its duration.
    fn phase(&mut self, p: &Params, osc: &Osc, force: f64, rem: f64, work: &mut Work) -> Result<f64, Overrun> {
        work.take(Piece::Phase, 1.0, 0.0)?;
        self.decide(p, force);
        if self.regime == 0 { self.elastic_phase(p, osc, force, rem, work) } else { self.plastic_phase(p, force, rem, work) }
    }

    /// Enter or leave yielding at the start of a phase.
    fn decide(&mut self, p: &Params, f: f64) {
        let xe = p.yield_displacement();
        let pushes = |s: f64, v: f64| s * v > 0.0 || (v == 0.0 && s * (f - s * p.yield_resistance) > 0.0);
        if self.regime != 0 {
            if !pushes(self.regime as f64, self.velocity) {
                self.regime = 0;
            }
        } else if self.elastic.abs() >= xe {
            let s = self.elastic.signum();
            if pushes(s, self.velocity) {
                self.regime = s as i8;
                self.plastic += self.elastic - s * xe;
                self.elastic = s * xe;
            }
        }
    }

    /// Elastic motion for up to `rem`; returns its duration (`rem` when it does not yield).
    fn elastic_phase(&mut self, p: &Params, osc: &Osc, f: f64, rem: f64, work: &mut Work) -> Result<f64, Overrun> {
        let xe = p.yield_displacement();
        let (u0, v0) = (self.elastic, self.velocity);
        let y0 = u0 - f / p.stiffness;
        let w2 = osc.w * osc.w;
        let at = |t: f64| {
            let (phim1, psi, dpsi) = osc.kernel(t);
            (u0 + y0 * phim1 + v0 * psi, -w2 * y0 * psi + v0 * dpsi)
        };
        let piece = match osc.kind {
            Kind::Under(wd) => 0.5 * std::f64::consts::PI / wd,
            _ => f64::INFINITY,
        };
        let mut end = rem;
        let mut yielded = None;
        let mut a = 0.0;
        let (mut ua, mut va) = (u0, v0);
        'pieces: while a < rem {
            work.take(Piece::Elastic, 1.0, piece)?;
            let b = (a + piece).min(rem);
            let (ub, vb) = at(b);
            // Monotone parts of [a, b]: split at the turning point, if any.
            let mut parts = [(a, ua, b, ub); 2];
            let mut n = 1;
            if va * vb < 0.0 {
                let tv = bisect(a, b, |t| at(t).1 * va <= 0.0);
                let (uv, _) = at(tv);
                parts = [(a, ua, tv, uv), (tv, uv, b, ub)];
                n = 2;
            }
            for &(ta, u_a, tb, u_b) in &parts[..n] {
                let cross = if u_a < xe && u_b >= xe {
                    Some(1.0)
                } else if u_a > -xe && u_b <= -xe {
                    Some(-1.0)
                } else {
                    None
                };
                if let Some(sg) = cross {
                    let t = bisect(ta, tb, |t| sg * at(t).0 >= xe);
                    end = t;
                    yielded = Some(sg);
                    break 'pieces;
                }
                self.max_abs = self.max_abs.max((self.plastic + u_b).abs());
            }
            a = b;
            (ua, va) = (ub, vb);
        }
        let (u1, v1) = at(end);
        let c = p.c();
        if c > 0.0 {
            self.damping_work += c * quad(|t| at(t).1.powi(2), end, osc.rate(), work)?;
        }
        self.external_work += f * (u1 - u0);
        self.elastic = u1;
        self.velocity = v1;
        if let Some(sg) = yielded {
            self.plastic += u1 - sg * xe;
            self.elastic = sg * xe;
            self.regime = sg as i8;
        }
        self.note_position();
        Ok(end)
    }

    /// Plastic motion for up to `rem`; returns its duration (`rem` when the velocity does not reverse).
    fn plastic_phase(&mut self, p: &Params, f: f64, rem: f64, work: &mut Work) -> Result<f64, Overrun> {
        let s = self.regime as f64;
        let g = (f - s * p.yield_resistance) / p.mass;
        let beta = p.c() / p.mass;
        let v0 = self.velocity;
        let e1 = |t: f64| if beta == 0.0 { t } else { -(-beta * t).exp_m1() / beta };
        let e2 = |t: f64| {
            let bt = beta * t;
            if bt < 0.5 {
                // t^2 sum_n (-beta t)^n / (n + 2)!
                let (mut term, mut sum) = (0.5, 0.5);
                for n in 1..30 {
                    term *= -bt / (n as f64 + 2.0);
                    sum += term;
                }
                t * t * sum
            } else {
                (t - e1(t)) / beta
            }
        };
        let vel = |t: f64| v0 * (-beta * t).exp() + g * e1(t);
        let reverse = if s * g < 0.0 { if beta == 0.0 { -v0 / g } else { (-v0 * beta / g).ln_1p() / beta } } else { f64::INFINITY };
        let end = reverse.min(rem);
        let dx = v0 * e1(end) + g * e2(end);
        if beta > 0.0 {
            self.damping_work += p.c() * quad(|t| vel(t).powi(2), end, beta, work)?;
        }
        self.external_work += f * dx;
        self.plastic_work += p.yield_resistance * s * dx;
        self.plastic += dx;
        if reverse <= rem {
            self.velocity = 0.0;
            self.regime = 0;
        } else {
            self.velocity = vel(end);
        }
        self.note_position();
        Ok(end)
    }
}

/// The message of a step refused at [`MAX_WORK`]: the cause, the pieces so far, the rates that
/// set their number and the longest step that would fit.
fn overrun_message(p: &Params, osc: &Osc, h: f64, work: &Work, o: Overrun) -> String {
    let beta = p.c() / p.mass;
    let wd = match osc.kind {
        Kind::Under(wd) => wd,
        _ => 0.0,
    };
    // Pieces per second: quarter periods of the elastic motion, and with damping the
    // quadrature pieces of an elastic (omega + 2 zeta omega) or plastic (beta) phase.
    let damped = if p.c() > 0.0 { 1.0 } else { 0.0 };
    let per_s = 2.0 * wd / std::f64::consts::PI + damped * osc.rate().max(beta);
    let cause = match o.piece {
        Piece::Phase => "elastic/plastic phase (transition)".to_string(),
        Piece::Elastic => format!("quarter period(s) pi / (2 omega_d) = {} s of elastic motion", num(o.len)),
        Piece::Quadrature => format!("quadrature piece(s) of the damping work ({} s each)", num(o.len)),
    };
    let hint =
        if per_s > 0.0 { format!("; take communication steps of at most about {} s", num(MAX_WORK as f64 / per_s)) } else { String::new() };
    format!(
        "the step of {} s needs more than the {MAX_WORK} pieces of work one step may take: after {} phase(s), {} quarter-period piece(s) and {} quadrature piece(s), {} more {cause} did not fit (omega = {} rad/s, zeta = {}, beta = C / M = {} 1/s){hint}",
        num(h),
        work.phases,
        work.elastic_pieces,
        work.quadrature_pieces,
        num(o.wanted),
        num(osc.w),
        num(osc.zw / osc.w),
        num(beta)
    )
}
