//! Blast probes: the gas sampled at a fixed position (x, or the radius r in cylindrical and
//! spherical geometry) after every substep, reduced to the quantities blast engineers use.
//!
//! A [`BlastProbe`] keeps, in SI units, with overpressure Δp = p − p_a against the scene's
//! ambient pressure p_a:
//!
//! * the peak pressure and the peak overpressure max Δp over the whole run (a later reflection
//!   counts if it is higher);
//! * the arrival time t_a: the first time Δp exceeds [`ARRIVAL_FRACTION`] · p_a, linearly
//!   interpolated between the two samples that bracket the crossing (−1 before);
//! * the positive-phase duration: the length of the **first** positive phase, from t_a to the
//!   first later time t_e at which Δp falls to ≤ 0 (interpolated the same way). While that phase
//!   is still going on it is the time since arrival, t − t_a ([`BlastProbe::phase_ended`] tells
//!   which); −1 before arrival;
//! * the positive-phase impulse i_s = ∫ Δp dt over [t_a, t_e] (Kingery-Bulmash definition),
//!   trapezoidal over the substeps, with the partial substeps at t_a and t_e integrated up to the
//!   interpolated crossing. While the phase is going on it is the integral up to now. Later
//!   positive phases (a reflection, a second shock) add nothing. The part of the shock ramp
//!   below the arrival threshold, before t_a, is not counted (at most 0.1 % of p_a times the ramp
//!   time);
//! * the negative phase that follows the first positive phase, from t_e to the first later
//!   time t_n at which Δp rises back to ≥ 0 (interpolated the same way): its duration t_n − t_e
//!   (the time since t_e while it goes on, −1 before t_e), the peak underpressure
//!   max(p_a − p) ≥ 0 over it and the negative impulse ∫ (p_a − p) dt ≥ 0 over it, both
//!   magnitudes, as blast design charts give them;
//! * the Friedlander decay coefficient b of the first positive phase, once it has ended: the b
//!   for which Δp(τ) = P (1 − τ/T) e^{−bτ/T}, with the phase's peak P and duration T, has the
//!   measured impulse i_s, i.e. the root of
//!   i_s / (P T) = 1/b − (1 − e^{−b}) / b²  (right side falling from 1/2 at b = 0;
//!   b < 0 for a phase fuller than a triangle);
//! * optionally (the `record` flag: the command line writes it, the FMU does not keep it) the
//!   pressure history (t, p), one sample at the start and one after every substep.
//!
//! [`advance_with_probes`] is the one place where probes are run: it advances a
//! [`Simulation`] and updates every probe after every substep. The command line and the FMU
//! both call it.

use crate::boundary::Side;
use crate::error::{Result, SolverError};
use crate::simulation::{AdvanceReport, Simulation};
use crate::state::Primitive;
use serde::{Deserialize, Serialize};

/// Arrival threshold, as a fraction of the ambient pressure: the blast has arrived when the
/// overpressure exceeds `ARRIVAL_FRACTION · p_ambient` (0.1 %: low enough for the weakest
/// blast of the Kingery-Bulmash range, 1.7 % of p_a at Z = 40, even when a coarse run
/// under-predicts it; ahead of a wave the gas is exactly at rest, so no noise reaches it).
pub const ARRIVAL_FRACTION: f64 = 0.001;

/// The gas state at `x` (or r): kernel interpolation ([`Simulation::interpolate`]), or, where no
/// particle's kernel reaches (beyond the modelled part of a shock tube, which is undisturbed
/// gas by construction of the scenes), the state of the nearest end particle.
pub fn sample(sim: &Simulation, x: f64) -> Primitive {
    if let Some(s) = sim.interpolate(x) {
        return s;
    }
    let p = sim.particles();
    let i = if p.is_empty() || x < p.x[0][0] { 0 } else { p.len() - 1 };
    Primitive { rho: p.rho[i], u: p.u[i][0], p: sim.pressure(i), eps: p.eps(i) }
}

/// The reduced results of one probe (the command line's JSON summary), SI units; −1 for the
/// arrival time and the positive duration before arrival.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProbeSummary {
    /// Probe position x or r, m.
    pub position: f64,
    /// max(p − p_ambient), Pa.
    pub peak_overpressure: f64,
    /// Arrival time, s (−1: not arrived).
    pub arrival_time: f64,
    /// Duration of the first positive phase (time since arrival while it goes on), s.
    pub positive_duration: f64,
    /// Positive-phase impulse ∫ (p − p_ambient) dt over the first positive phase, Pa·s.
    pub impulse: f64,
    /// max(p_ambient − p) over the negative phase that follows the first positive phase
    /// (a magnitude, ≥ 0), Pa; 0 before it.
    pub peak_underpressure: f64,
    /// Duration of that negative phase (time since its start while it goes on), s; −1 before.
    pub negative_duration: f64,
    /// Negative impulse ∫ (p_ambient − p) dt over that negative phase (a magnitude), Pa·s.
    pub negative_impulse: f64,
    /// Friedlander decay coefficient b of the first positive phase, matched to its peak,
    /// duration and impulse; `None` (JSON null) until the phase has ended.
    pub decay_coefficient: Option<f64>,
    /// Has the first positive phase ended? While it goes on (or before arrival), its duration
    /// and impulse are those so far.
    #[serde(default)]
    pub positive_phase_ended: bool,
    /// Has the negative phase ended (the pressure back up to ambient)? While it goes on, its
    /// duration, peak underpressure and impulse are those so far: a run that ends inside it
    /// reports a partial negative phase (rerun with a later end time for the whole of it).
    #[serde(default)]
    pub negative_phase_ended: bool,
}

/// Peak, arrival, positive phase and impulse at one position, tracked at every substep (see
/// the module docs for the definitions).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BlastProbe {
    position: f64,
    ambient: f64,
    last: Primitive,
    last_time: f64,
    peak: f64,
    arrival: Option<f64>,
    phase_end: Option<f64>,
    impulse: f64,
    phase_peak: f64,
    under: f64,
    negative_end: Option<f64>,
    negative_impulse: f64,
    record: bool,
    history: Vec<(f64, f64)>,
}

impl BlastProbe {
    /// A probe at `position` in `sim` against the ambient pressure `ambient`, with its first
    /// sample taken now. `record` keeps the pressure history.
    pub fn new(sim: &Simulation, position: f64, ambient: f64, record: bool) -> Result<Self> {
        Self::check(position, ambient)?;
        Self::start(position, ambient, sim.time(), sample(sim, position), record)
    }

    fn check(position: f64, ambient: f64) -> Result<()> {
        if !position.is_finite() {
            return Err(SolverError::invalid("probe position", position, "finite"));
        }
        if !(ambient.is_finite() && ambient >= 0.0) {
            return Err(SolverError::invalid("probe ambient pressure", ambient, ">= 0 and finite (Pa)"));
        }
        Ok(())
    }

    /// A probe whose first sample is `state` at time `t` (for histories that do not come from
    /// a [`Simulation`]). If the overpressure already exceeds the threshold, the blast counts
    /// as arrived at `t`.
    pub fn start(position: f64, ambient: f64, t: f64, state: Primitive, record: bool) -> Result<Self> {
        Self::check(position, ambient)?;
        if !t.is_finite() {
            return Err(SolverError::invalid("probe start time", t, "finite"));
        }
        let arrival = (state.p - ambient > ARRIVAL_FRACTION * ambient).then_some(t);
        let history = if record { vec![(t, state.p)] } else { Vec::new() };
        Ok(BlastProbe {
            position,
            ambient,
            last: state,
            last_time: t,
            peak: state.p,
            arrival,
            phase_end: None,
            impulse: 0.0,
            phase_peak: if arrival.is_some() { state.p - ambient } else { 0.0 },
            under: 0.0,
            negative_end: None,
            negative_impulse: 0.0,
            record,
            history,
        })
    }

    /// Sample `sim` now (call after every substep).
    pub fn update(&mut self, sim: &Simulation) {
        self.observe(sim.time(), sample(sim, self.position));
    }

    /// Take the sample `state` at time `t` (t ≥ the previous sample's time).
    pub fn observe(&mut self, t: f64, state: Primitive) {
        let (t0, dt) = (self.last_time, t - self.last_time);
        let a = self.ambient;
        let thr = ARRIVAL_FRACTION * a;
        let (d0, d1) = (self.last.p - a, state.p - a);
        self.peak = self.peak.max(state.p);
        match (self.arrival, self.phase_end, self.negative_end) {
            (None, _, _) if d1 > thr => {
                // d0 <= thr < d1: the threshold is crossed within the substep, where the linear
                // interpolant of Δp equals thr.
                let ta = t0 + dt * (thr - d0) / (d1 - d0);
                self.arrival = Some(ta);
                self.impulse += 0.5 * (thr + d1) * (t - ta);
                self.phase_peak = d1;
            }
            (Some(_), None, _) if d1 > 0.0 => {
                self.impulse += 0.5 * (d0 + d1) * dt;
                self.phase_peak = self.phase_peak.max(d1);
            }
            (Some(_), None, _) => {
                // d1 <= 0 < d0 (the previous sample was inside the phase): it ends within the
                // substep, where the interpolant crosses 0; the negative phase starts there.
                let te = t0 + dt * d0 / (d0 - d1);
                self.impulse += 0.5 * d0 * (te - t0);
                self.phase_end = Some(te);
                self.negative_impulse += 0.5 * (-d1) * (t - te);
                self.under = -d1;
            }
            (Some(_), Some(_), None) if d1 < 0.0 => {
                self.negative_impulse += 0.5 * (-d0 - d1) * dt;
                self.under = self.under.max(-d1);
            }
            (Some(_), Some(_), None) => {
                // d0 <= 0 <= d1: the negative phase ends where the interpolant rises through 0
                // (at the previous sample if it was already 0).
                let tn = if d0 < 0.0 { t0 + dt * (-d0) / (d1 - d0) } else { t0 };
                self.negative_impulse += 0.5 * (-d0) * (tn - t0);
                self.negative_end = Some(tn);
            }
            _ => {}
        }
        self.last = state;
        self.last_time = t;
        if self.record {
            self.history.push((t, state.p));
        }
    }

    /// Probe position (x, or r in radial geometry), m.
    pub fn position(&self) -> f64 {
        self.position
    }
    /// Ambient pressure of the overpressures, Pa.
    pub fn ambient(&self) -> f64 {
        self.ambient
    }
    /// The last sample.
    pub fn last(&self) -> Primitive {
        self.last
    }
    /// Time of the last sample.
    pub fn time(&self) -> f64 {
        self.last_time
    }
    /// Largest pressure sampled, Pa.
    pub fn peak_pressure(&self) -> f64 {
        self.peak
    }
    /// max(p − p_ambient), Pa.
    pub fn peak_overpressure(&self) -> f64 {
        self.peak - self.ambient
    }
    /// Arrival time, or −1 before arrival.
    pub fn arrival_time(&self) -> f64 {
        self.arrival.unwrap_or(-1.0)
    }
    /// Has the blast arrived?
    pub fn arrived(&self) -> bool {
        self.arrival.is_some()
    }
    /// Has the first positive phase ended? (false before arrival)
    pub fn phase_ended(&self) -> bool {
        self.phase_end.is_some()
    }
    /// Duration of the first positive phase if it has ended, the time since arrival while it
    /// goes on, −1 before arrival.
    pub fn positive_duration(&self) -> f64 {
        match (self.arrival, self.phase_end) {
            (None, _) => -1.0,
            (Some(ta), Some(te)) => te - ta,
            (Some(ta), None) => self.last_time - ta,
        }
    }
    /// Positive-phase impulse ∫ (p − p_ambient) dt from arrival to the end of the first
    /// positive phase (to now while it goes on; 0 before arrival), Pa·s.
    pub fn impulse(&self) -> f64 {
        self.impulse
    }
    /// Has the negative phase after the first positive phase ended?
    pub fn negative_phase_ended(&self) -> bool {
        self.negative_end.is_some()
    }
    /// max(p_ambient − p) over the negative phase (a magnitude; 0 before it), Pa.
    pub fn peak_underpressure(&self) -> f64 {
        self.under
    }
    /// Duration of the negative phase if it has ended, the time since its start while it goes
    /// on, −1 before it starts.
    pub fn negative_duration(&self) -> f64 {
        match (self.phase_end, self.negative_end) {
            (None, _) => -1.0,
            (Some(te), Some(tn)) => tn - te,
            (Some(te), None) => self.last_time - te,
        }
    }
    /// Negative impulse ∫ (p_ambient − p) dt over the negative phase (to now while it goes on;
    /// a magnitude), Pa·s.
    pub fn negative_impulse(&self) -> f64 {
        self.negative_impulse
    }
    /// Largest overpressure of the first positive phase (0 before arrival), Pa.
    pub fn phase_peak_overpressure(&self) -> f64 {
        self.phase_peak
    }
    /// Friedlander decay coefficient of the first positive phase (module docs), once it has
    /// ended and has a positive peak, duration and impulse.
    pub fn decay_coefficient(&self) -> Option<f64> {
        let (ta, te) = (self.arrival?, self.phase_end?);
        friedlander_decay(self.impulse / (self.phase_peak * (te - ta)))
    }
    /// Is the pressure history kept?
    pub fn records(&self) -> bool {
        self.record
    }
    /// The pressure history (t, p): empty unless recording.
    pub fn history(&self) -> &[(f64, f64)] {
        &self.history
    }
    /// The reduced results.
    pub fn summary(&self) -> ProbeSummary {
        ProbeSummary {
            position: self.position,
            peak_overpressure: self.peak_overpressure(),
            arrival_time: self.arrival_time(),
            positive_duration: self.positive_duration(),
            impulse: self.impulse,
            peak_underpressure: self.under,
            negative_duration: self.negative_duration(),
            negative_impulse: self.negative_impulse,
            decay_coefficient: self.decay_coefficient(),
            positive_phase_ended: self.phase_ended(),
            negative_phase_ended: self.negative_phase_ended(),
        }
    }
}

/// Friedlander's impulse ratio g(b) = i_s / (P T) = 1/b − (1 − e^{−b}) / b² (1/2 at b = 0,
/// where the series 1/2 − b/6 + b²/24 − b³/120 is used for |b| < 1e-3: its truncation error
/// b⁴/720 < 2e-15 there).
pub fn friedlander_impulse_ratio(b: f64) -> f64 {
    if b.abs() < 1e-3 {
        0.5 - b / 6.0 + b * b / 24.0 - b * b * b / 120.0
    } else {
        // (b − (1 − e^{−b})) / b² with expm1: no cancellation in 1 − e^{−b}.
        (b + (-b).exp_m1()) / (b * b)
    }
}

/// The decay coefficient b with g(b) = `ratio` ([`friedlander_impulse_ratio`], strictly
/// falling), by bisection on b ∈ [−50, 1e4] to 1e-12 relative; `None` when the ratio is not
/// finite and positive or lies outside g's range there (g(1e4) ≈ 1e-4: a phase thinner than
/// that has no meaningful Friedlander fit).
pub fn friedlander_decay(ratio: f64) -> Option<f64> {
    let (mut lo, mut hi) = (-50.0_f64, 1.0e4_f64);
    if !(ratio.is_finite() && ratio < friedlander_impulse_ratio(lo) && ratio > friedlander_impulse_ratio(hi)) {
        return None;
    }
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if friedlander_impulse_ratio(m) > ratio {
            lo = m;
        } else {
            hi = m;
        }
        if hi - lo <= 1e-12 * hi.abs().max(1.0) {
            break;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The positions that lie inside the charge at the start, as (index, position, the charge's
/// edge): for scenes whose first material from the left is the charge (`free_air`, TNT
/// products or a balloon, and `charge`), up to its first interface. Such a probe reads the
/// charge's own gas, not a blast that arrives through the air (its arrival time is 0).
pub fn inside_charge(sim: &Simulation, positions: &[f64]) -> Vec<(usize, f64, f64)> {
    let Some(&edge) = sim.interface_positions().first() else { return Vec::new() };
    positions.iter().enumerate().filter(|&(_, &x)| x < edge).map(|(k, &x)| (k, x, edge)).collect()
}

/// Probes at `positions` in `sim`, first sample now.
pub fn probes_at(sim: &Simulation, positions: &[f64], ambient: f64, record: bool) -> Result<Vec<BlastProbe>> {
    positions.iter().map(|&x| BlastProbe::new(sim, x, ambient, record)).collect()
}

/// Advance `sim` to `t` ([`Simulation::advance_to_with`]), updating every probe after every
/// substep.
pub fn advance_with_probes(sim: &mut Simulation, t: f64, probes: &mut [BlastProbe]) -> Result<AdvanceReport> {
    advance_with_gauges(sim, t, probes, None)
}

/// A gauge on the right wall: a [`BlastProbe`] at the wall's position that
/// [`advance_with_gauges`] feeds with the wall pressure of every substep
/// ([`Simulation::wall_load`]: the face pressure the step applied to the wall), so that its
/// peak, arrival, positive phase and impulse are those of the load on the wall. Its state's
/// u is the wall's velocity, ρ that of the particle next to the wall.
pub fn wall_gauge(sim: &Simulation, ambient: f64, record: bool) -> Result<BlastProbe> {
    BlastProbe::start(wall_position(sim), ambient, sim.time(), wall_state(sim, ambient), record)
}

fn wall_position(sim: &Simulation) -> f64 {
    match sim.boundaries().right {
        crate::boundary::End::Wall { position, .. } => position,
        crate::boundary::End::Free => f64::NAN,
    }
}

fn wall_state(sim: &Simulation, p: f64) -> Primitive {
    let n = sim.particles().len();
    let rho = if n > 0 { sim.particles().rho[n - 1] } else { f64::NAN };
    let u = match sim.boundaries().right {
        crate::boundary::End::Wall { velocity, .. } => velocity,
        crate::boundary::End::Free => 0.0,
    };
    Primitive { rho, u, p, eps: f64::NAN }
}

/// [`advance_with_probes`], and the wall gauge (if any, [`wall_gauge`]) after every substep.
pub fn advance_with_gauges(
    sim: &mut Simulation,
    t: f64,
    probes: &mut [BlastProbe],
    wall: Option<&mut BlastProbe>,
) -> Result<AdvanceReport> {
    advance_with_gauges_observed(sim, t, probes, wall, &mut |_| {})
}

/// [`advance_with_gauges`], calling `after` after every substep once the probes are updated
/// (e.g. a progress display; it cannot change the simulation).
pub fn advance_with_gauges_observed(
    sim: &mut Simulation,
    t: f64,
    probes: &mut [BlastProbe],
    mut wall: Option<&mut BlastProbe>,
    after: &mut (dyn FnMut(&Simulation) + Send),
) -> Result<AdvanceReport> {
    sim.advance_to_with(t, &mut |s, _| {
        for p in probes.iter_mut() {
            p.update(s);
        }
        if let Some(g) = wall.as_deref_mut() {
            g.observe(s.time(), wall_state(s, s.wall_load(Side::Right).pressure));
        }
        after(s);
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const PA: f64 = 101_325.0;

    fn at(p: f64) -> Primitive {
        Primitive { rho: 1.0, u: 0.0, p, eps: 1.0 }
    }

    /// Feed p(t) sampled at t0, t0 + dt, ... up to t1 (the last step shortened to land on t1).
    fn feed(p: &dyn Fn(f64) -> f64, t0: f64, t1: f64, dt: f64, record: bool) -> BlastProbe {
        let mut pr = BlastProbe::start(1.0, PA, t0, at(p(t0)), record).unwrap();
        let mut k = 1u64;
        loop {
            let t = (t0 + k as f64 * dt).min(t1);
            pr.observe(t, at(p(t)));
            if t >= t1 {
                return pr;
            }
            k += 1;
        }
    }

    /// Friedlander waveform arriving at `ts`: p_a + P (1 − τ/T) e^{−b τ/T}, τ = t − ts ≥ 0.
    struct Friedlander {
        ts: f64,
        peak: f64,
        duration: f64,
        b: f64,
    }

    impl Friedlander {
        fn p(&self, t: f64) -> f64 {
            let tau = t - self.ts;
            if tau < 0.0 { PA } else { PA + self.peak * (1.0 - tau / self.duration) * (-self.b * tau / self.duration).exp() }
        }
        /// ∫_0^τ of the overpressure.
        fn impulse_until(&self, tau: f64) -> f64 {
            // ∫ (1 − s/T) e^{−b s/T} ds = T/b [1 − e^{−bx}] − T/b² [1 − (1 + b x) e^{−b x}], x = τ/T
            let (p, t, b) = (self.peak, self.duration, self.b);
            let x = tau / t;
            let e = (-b * x).exp();
            p * t * ((1.0 - e) / b - (1.0 - (1.0 + b * x) * e) / (b * b))
        }
        fn impulse(&self) -> f64 {
            let (p, t, b) = (self.peak, self.duration, self.b);
            p * t * (1.0 / b - (1.0 - (-b).exp()) / (b * b))
        }
    }

    const F: Friedlander = Friedlander { ts: 1.0e-3, peak: 5.0e5, duration: 2.0e-3, b: 1.5 };

    #[test]
    fn friedlander_closed_form_impulse_is_its_integral() {
        assert!((F.impulse_until(F.duration) - F.impulse()).abs() < 1e-12 * F.impulse());
        // ... and a fine midpoint rule agrees.
        let n = 200_000;
        let h = F.duration / n as f64;
        let s: f64 = (0..n).map(|i| (F.p(F.ts + (i as f64 + 0.5) * h) - PA) * h).sum();
        assert!((s - F.impulse()).abs() < 1e-9 * F.impulse(), "{s} vs {}", F.impulse());
    }

    /// Errors (peak, arrival, duration, impulse), relative to (P, T, T, i_s).
    fn errors(pr: &BlastProbe) -> [f64; 4] {
        assert!(pr.phase_ended());
        [
            (pr.peak_overpressure() - F.peak).abs() / F.peak,
            (pr.arrival_time() - F.ts).abs() / F.duration,
            (pr.positive_duration() - F.duration).abs() / F.duration,
            (pr.impulse() - F.impulse()).abs() / F.impulse(),
        ]
    }

    #[test]
    fn friedlander_jump_between_samples_converges_first_order() {
        // The jump at ts falls strictly inside a substep (sampling from 0.37 dt, the jump 0.63 dt
        // into a substep at every n): the interpolated arrival lies ~0.63 dt before ts, so all
        // four are first order in dt.
        let mut prev: Option<[f64; 4]> = None;
        for n in [50u32, 100, 200, 400, 800, 1600] {
            let dt = F.duration / n as f64;
            let pr = feed(&|t| F.p(t), 0.37 * dt, 3.0 * F.duration, dt, false);
            let e = errors(&pr);
            // Bounds: twice the measured constants of the leading term e · n (0.92, 0.63, 0.63,
            // 0.40 for peak, arrival, duration, impulse, the same from n = 50 to 1600).
            let h = 1.0 / n as f64; // dt / T
            assert!(e[0] < 2.0 * 0.93 * h, "peak {e:?} at n = {n}");
            assert!(e[1] < 2.0 * 0.63 * h, "arrival {e:?} at n = {n}");
            assert!(e[2] < 2.0 * 0.64 * h, "duration {e:?} at n = {n}");
            assert!(e[3] < 2.0 * 0.41 * h, "impulse {e:?} at n = {n}");
            if let Some(p) = prev {
                for k in 0..4 {
                    let order = (p[k] / e[k]).log2();
                    assert!(order > 0.8, "field {k}: order {order} at n = {n}: {p:?} -> {e:?}");
                }
            }
            prev = Some(e);
        }
    }

    #[test]
    fn friedlander_sampled_from_the_jump_converges_second_order() {
        // The first sample is the peak: arrival and peak exact, duration and impulse second
        // order (dt = T/(n + 0.3), so that the zero crossing at ts + T is not a sample).
        let mut prev: Option<[f64; 4]> = None;
        for n in [50u32, 100, 200, 400, 800] {
            let dt = F.duration / (n as f64 + 0.3);
            let pr = feed(&|t| F.p(t), F.ts, 3.0 * F.duration, dt, false);
            let e = errors(&pr);
            assert_eq!(pr.arrival_time(), F.ts);
            assert_eq!(pr.peak_overpressure(), F.peak);
            // Bounds: twice the measured constants e · n² (0.315 duration, 0.59 impulse).
            let h2 = (1.0 / n as f64).powi(2);
            assert!(e[2] < 2.0 * 0.315 * h2, "duration {e:?} at n = {n}");
            assert!(e[3] < 2.0 * 0.59 * h2, "impulse {e:?} at n = {n}");
            if let Some(p) = prev {
                for k in [2, 3] {
                    let order = (p[k] / e[k]).log2();
                    assert!(order > 1.8, "field {k}: order {order} at n = {n}: {p:?} -> {e:?}");
                }
            }
            prev = Some(e);
        }
    }

    #[test]
    fn no_arrival_below_the_threshold() {
        let small = |t: f64| PA + 0.5 * ARRIVAL_FRACTION * PA * (t * 1e3).sin().abs();
        let pr = feed(&small, 0.0, 5e-3, 1e-5, false);
        assert_eq!(pr.arrival_time(), -1.0);
        assert_eq!(pr.positive_duration(), -1.0);
        assert_eq!(pr.impulse(), 0.0);
        assert!(!pr.phase_ended());
        assert!(pr.peak_overpressure() > 0.0 && pr.peak_overpressure() <= 0.5 * ARRIVAL_FRACTION * PA);
    }

    #[test]
    fn phase_still_going_on() {
        // Stop at ts + 0.4 T: the duration is the time since arrival, the impulse the integral
        // so far (second order).
        let dt = F.duration / 400.0;
        let stop = F.ts + 0.4 * F.duration;
        let pr = feed(&|t| F.p(t), F.ts, stop, dt, false);
        assert!(!pr.phase_ended());
        assert_eq!(pr.arrival_time(), F.ts);
        assert!((pr.positive_duration() - 0.4 * F.duration).abs() < 1e-15);
        let want = F.impulse_until(0.4 * F.duration);
        // measured relative error 3.1e-6 (trapezoid, O(dt²))
        assert!((pr.impulse() - want).abs() < 6.2e-6 * want, "{} vs {want}", pr.impulse());
    }

    #[test]
    fn substeps_that_jump_over_the_crossings_are_interpolated() {
        // Samples of Δp: 0 at t = 0, 2 at t = 1, −2 at t = 3 (thr = 1): the piecewise-linear
        // interpolant crosses thr at 0.5 and 0 at 2; impulse 0.5 (1 + 2) 0.5 + 0.5 · 2 · 1.
        let a = 1000.0; // thr = ARRIVAL_FRACTION · a = 1
        let mut pr = BlastProbe::start(0.0, a, 0.0, at(a), true).unwrap();
        pr.observe(1.0, at(a + 2.0));
        assert_eq!((pr.arrival_time(), pr.positive_duration(), pr.impulse()), (0.5, 0.5, 0.75));
        pr.observe(3.0, at(a - 2.0));
        assert!(pr.phase_ended());
        assert_eq!((pr.arrival_time(), pr.positive_duration(), pr.impulse()), (0.5, 1.5, 1.75));
        // A later positive phase (a reflection) raises the peak but not the first phase.
        pr.observe(4.0, at(a + 10.0));
        pr.observe(5.0, at(a - 1.0));
        assert_eq!((pr.positive_duration(), pr.impulse(), pr.peak_overpressure()), (1.5, 1.75, 10.0));
        assert_eq!(pr.history(), &[(0.0, a), (1.0, a + 2.0), (3.0, a - 2.0), (4.0, a + 10.0), (5.0, a - 1.0)]);
        // One substep from an underpressure straight over the threshold.
        let mut q = BlastProbe::start(0.0, a, 0.0, at(a - 1.0), false).unwrap();
        q.observe(1.0, at(a + 3.0));
        assert_eq!(q.arrival_time(), 0.5);
        assert!(q.history().is_empty());
        // One substep over the whole positive phase is not seen: no arrival.
        let mut r = BlastProbe::start(0.0, a, 0.0, at(a), false).unwrap();
        r.observe(1.0, at(a - 1.0));
        assert_eq!((r.arrival_time(), r.positive_duration()), (-1.0, -1.0));
    }

    /// A triangle (peak P, duration T) followed by a negative half sine of depth Pn and
    /// length Tn, then ambient: negative impulse 2 Pn Tn / π.
    struct TwoPhase {
        ts: f64,
        peak: f64,
        duration: f64,
        depth: f64,
        neg: f64,
    }

    impl TwoPhase {
        fn p(&self, t: f64) -> f64 {
            let tau = t - self.ts;
            if tau < 0.0 {
                PA
            } else if tau < self.duration {
                PA + self.peak * (1.0 - tau / self.duration)
            } else if tau < self.duration + self.neg {
                PA - self.depth * (std::f64::consts::PI * (tau - self.duration) / self.neg).sin()
            } else {
                PA
            }
        }
    }

    #[test]
    fn negative_phase_converges_to_the_closed_form() {
        let w = TwoPhase { ts: 1.0e-3, peak: 5.0e4, duration: 2.0e-3, depth: 8.0e3, neg: 5.0e-3 };
        let want_i = 2.0 * w.depth * w.neg / std::f64::consts::PI;
        let mut prev: Option<[f64; 3]> = None;
        for n in [50u32, 100, 200, 400, 800] {
            // Sampling offset 0.37 dt: no crossing falls on a sample.
            let dt = w.duration / n as f64;
            let pr = feed(&|t| w.p(t), 0.37 * dt, w.ts + 3.0 * (w.duration + w.neg), dt, false);
            assert!(pr.negative_phase_ended(), "n = {n}");
            let e = [
                (pr.peak_underpressure() - w.depth).abs() / w.depth,
                (pr.negative_duration() - w.neg).abs() / w.neg,
                (pr.negative_impulse() - want_i).abs() / want_i,
            ];
            // The peak of a sine sampled at spacing dt: error ≤ (π dt / Tn)² / 8; the
            // duration's crossings are interpolated on linear pieces (exact at the start, where
            // the triangle is linear; second order at the end, where the sine meets 0 with a
            // kink only in the derivative); the trapezoid impulse is second order.
            let h = dt / w.neg;
            assert!(e[0] <= (std::f64::consts::PI * h).powi(2) / 8.0 + 1e-15, "peak {e:?} at n = {n}");
            assert!(e[1] < 0.5 * h, "duration {e:?} at n = {n}");
            assert!(e[2] < 2.0 * h * h, "impulse {e:?} at n = {n}");
            if let Some(p) = prev {
                let order = (p[2] / e[2]).log2();
                assert!(order > 1.8, "negative impulse: order {order} at n = {n}: {p:?} -> {e:?}");
            }
            prev = Some(e);
            // After the negative phase nothing changes any more.
            let mut later = pr.clone();
            later.observe(pr.time() + 1.0, at(PA - 1.0e4));
            later.observe(pr.time() + 2.0, at(PA));
            assert_eq!(
                (later.peak_underpressure(), later.negative_duration(), later.negative_impulse()),
                (pr.peak_underpressure(), pr.negative_duration(), pr.negative_impulse())
            );
        }
    }

    #[test]
    fn negative_phase_is_reported_while_it_goes_on_and_not_before() {
        let w = TwoPhase { ts: 1.0e-3, peak: 5.0e4, duration: 2.0e-3, depth: 8.0e3, neg: 5.0e-3 };
        let dt = 1.0e-5;
        let before = feed(&|t| w.p(t), 0.0, w.ts + 0.5 * w.duration, dt, false);
        assert_eq!(
            (before.peak_underpressure(), before.negative_duration(), before.negative_impulse(), before.decay_coefficient()),
            (0.0, -1.0, 0.0, None)
        );
        let stop = w.ts + w.duration + 0.25 * w.neg;
        let during = feed(&|t| w.p(t), 0.0, stop, dt, false);
        assert!(during.phase_ended() && !during.negative_phase_ended());
        assert!((during.negative_duration() - 0.25 * w.neg).abs() < 1e-3 * w.neg, "{}", during.negative_duration());
        // ∫_0^{Tn/4} Pn sin(π s / Tn) ds = Pn Tn (1 − cos(π/4)) / π
        let want = w.depth * w.neg * (1.0 - std::f64::consts::FRAC_1_SQRT_2) / std::f64::consts::PI;
        assert!((during.negative_impulse() - want).abs() < 1e-3 * want, "{} vs {want}", during.negative_impulse());
        let s = during.summary();
        assert_eq!((s.peak_underpressure, s.negative_impulse), (during.peak_underpressure(), during.negative_impulse()));
    }

    #[test]
    fn friedlander_decay_inverts_the_impulse_ratio() {
        for b in [-5.0, -0.5, -1e-4, 0.0, 2e-4, 0.5, 1.5, 10.0, 100.0, 3000.0] {
            let g = friedlander_impulse_ratio(b);
            let back = friedlander_decay(g).unwrap();
            assert!((back - b).abs() < 1e-9 * b.abs().max(1.0), "b = {b}: g = {g}, back {back}");
        }
        // Continuity at the series switch |b| = 1e-3.
        for b in [1e-3, -1e-3] {
            let (s, f) = (friedlander_impulse_ratio(b * (1.0 - 1e-12)), friedlander_impulse_ratio(b * (1.0 + 1e-12)));
            assert!((s - f).abs() < 1e-13, "{s} vs {f}");
        }
        // A triangle is b = 0 (ratio 1/2); no fit outside g's range or for nonsense.
        assert!(friedlander_decay(0.5).unwrap().abs() < 1e-9);
        for r in [0.0, -0.1, f64::NAN, f64::INFINITY, 1e-6] {
            assert_eq!(friedlander_decay(r), None, "{r}");
        }
    }

    #[test]
    fn decay_coefficient_of_a_sampled_friedlander_phase() {
        // Sampled from the jump (peak and arrival exact), the impulse is second order, and so
        // is b: measured |b − 1.5| = 2.4e-4 at n = 100.
        for n in [100u32, 400] {
            let dt = F.duration / (n as f64 + 0.3);
            let pr = feed(&|t| F.p(t), F.ts, 3.0 * F.duration, dt, false);
            let b = pr.decay_coefficient().unwrap();
            assert!((b - F.b).abs() < 0.1 * (100.0 / n as f64).powi(2), "b = {b} at n = {n}");
        }
    }

    #[test]
    fn already_arrived_at_the_start() {
        let pr = BlastProbe::start(0.0, PA, 2.0, at(2.0 * PA), false).unwrap();
        assert_eq!((pr.arrival_time(), pr.positive_duration(), pr.impulse()), (2.0, 0.0, 0.0));
    }

    #[test]
    fn bad_position_or_ambient_is_refused() {
        let e = BlastProbe::start(f64::NAN, PA, 0.0, at(PA), false).unwrap_err().to_string();
        assert!(e.contains("probe position") && e.contains("NaN"), "{e}");
        let e = BlastProbe::start(0.0, -1.0, 0.0, at(PA), false).unwrap_err().to_string();
        assert!(e.contains("ambient") && e.contains("-1"), "{e}");
    }

    #[test]
    fn state_survives_serialisation_bit_for_bit() {
        let dt = F.duration / 100.0;
        let pr = feed(&|t| F.p(t), 0.3 * dt, 0.5 * F.duration + F.ts, dt, true);
        let bytes = postcard::to_stdvec(&pr).unwrap();
        let back: BlastProbe = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(back, pr);
        let (mut a, mut b) = (pr.clone(), back);
        for t in [2.5e-3, 3.5e-3, 6e-3] {
            a.observe(t, at(F.p(t)));
            b.observe(t, at(F.p(t)));
        }
        assert_eq!(a, b);
        assert!(a.phase_ended());
    }
}
