//! The hard cases and the stability limit of the scheme: [`run_case`] runs one
//! scene with one scheme configuration and reports how it ended; [`largest_stable_cfl`]
//! bisects the CFL number.
//!
//! Lab tooling of `sphblast bench --hard`, not part of the library: it uses the library's
//! public API only, and tests/hard_cases.rs and tests/second_order.rs include this file by
//! path (`#[path]`), so the one copy serves the binary and those tests.
//!
//! # What a run reports
//!
//! A run ends in one of two ways ([`CaseOutcome::result`]):
//!
//! * **finished**: the simulation reached t_end and every particle has ρ > 0, p ≥ 0 and finite
//!   u, E, x (checked after every step by the simulation and again at the end); reported
//!   with the L1 errors of ρ, u, p, ε over the scene's window (`None` without a reference),
//!   min ρ and min p over the particles at t_end;
//! * **stopped** with a [`CaseFailure`]: the simulation's own error
//!   ([`SolverError::NonPhysicalState`] naming the particle, its position, the time and the
//!   cause, or [`SolverError::StepSizeTooSmall`]), or the step budget ran out
//!   ([`CaseFailure::StepBudget`]: more than [`STEP_BUDGET_FACTOR`] times the number of steps
//!   the first step's Δt would need, plus 1000), so that no run can hang.
//!
//! Either way the counters are reported: steps, pairs whose p* was clipped at 0 and particle
//! pressures floored at 0 (the positivity safeguards of the scheme, docs/method.md §8), and the
//! time reached.
//!
//! The stepping is that of [`Simulation::advance_to`] (same steps, bit for bit, as
//! `sphblast run`) except that the budget is checked after every step: steps are taken with
//! [`Simulation::step`] while the remaining time exceeds three times the last stable Δt (where
//! `advance_to` would neither shorten nor halve the step), and the last few by `advance_to`.
//!
//! # Stability criterion
//!
//! A CFL number is **stable** for (scene, solver, mode, N) iff the run finishes (as above) and,
//! if the scene has a reference, L1(ρ) ≤ 2 · L1(ρ) of the same run at CFL 0.25 (mode paper's
//! default, the baseline of every search).
//! [`largest_stable_cfl`] first checks CFL 0.25 (if it is not stable, 0.05), then 1.0, the
//! largest value [`SchemeConfig::validate`] accepts (if stable, 1.0 is returned: the limit is
//! at least that), then bisects between the largest stable and the smallest unstable value
//! until they differ by at most [`CFL_RESOLUTION`] = 0.01 and returns the stable end. This
//! assumes one transition from stable to unstable; a non-monotone case is found at one of
//! its transitions.

use sphblast::config::{Mode, SchemeConfig};
use sphblast::diagnostics::{L1, l1_errors};
use sphblast::error::{Result, SolverError};
use sphblast::particles::Role;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{self, Scene, SceneKind, SceneParams};
use sphblast::simulation::Simulation;
use std::fmt;
use std::time::Instant;

/// Energy of the `charge` scene in the work-precision benchmark and the stability runs
/// (J/m²); their reports are measured with it.
pub const BENCHMARK_CHARGE_ENERGY: f64 = 1.0e6;
/// End time of the `charge` scene in the work-precision benchmark and the stability runs (s).
pub const BENCHMARK_CHARGE_T_END: f64 = 1.0e-3;
/// A run may take this many times the steps that the first step's Δt would need (plus 1000)
/// before it is stopped with [`CaseFailure::StepBudget`].
pub const STEP_BUDGET_FACTOR: f64 = 100.0;
/// Resolution of the CFL bisection.
pub const CFL_RESOLUTION: f64 = 0.01;
/// Smallest CFL number tried by [`largest_stable_cfl`].
pub const CFL_MIN: f64 = 0.05;
/// Largest CFL number tried (the upper bound of [`SchemeConfig::validate`]).
pub const CFL_MAX: f64 = 1.0;
/// The CFL number whose L1(ρ) is the baseline of the stability criterion (mode paper's default).
pub const CFL_BASELINE: f64 = sphblast::config::PAPER_CFL;

/// Why a run stopped before t_end.
#[derive(Debug, Clone, PartialEq)]
pub enum CaseFailure {
    /// The simulation stopped with this error.
    Solver(SolverError),
    /// The step budget was used up.
    StepBudget {
        /// Steps taken.
        steps: u64,
        /// Time reached.
        time: f64,
        /// End time of the scene.
        t_end: f64,
    },
}

impl fmt::Display for CaseFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CaseFailure::Solver(e) => write!(f, "{e}"),
            CaseFailure::StepBudget { steps, time, t_end } => {
                write!(f, "step budget exhausted: {steps} steps reached only t = {time:.9e} of t_end = {t_end:.9e}")
            }
        }
    }
}

/// How many steps each time-step criterion limited (the step shortened to land on t_end
/// counts for the criterion that set its stable Δt).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LimitCounts {
    /// Acoustic CFL limit.
    pub cfl: u64,
    /// Volume-change limit.
    pub volume: u64,
    /// Dissipation-positivity limit.
    pub dissipation: u64,
}

impl LimitCounts {
    fn add(&mut self, limit: &str) {
        match limit {
            "volume" => self.volume += 1,
            "dissipation" => self.dissipation += 1,
            _ => self.cfl += 1,
        }
    }
}

/// The state of a finished run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Finished {
    /// L1 errors over the scene's window (`None` without a reference at t_end).
    pub l1: Option<L1>,
    /// Smallest density over the active particles at t_end.
    pub min_rho: f64,
    /// Smallest pressure p(ρ, ε) of the EOS over the active particles at t_end, before the
    /// scheme's floor at 0 (negative: ε < 0 somewhere, the floor is active).
    pub min_p: f64,
}

/// How one run of a hard case ended.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseOutcome {
    /// Scene.
    pub kind: SceneKind,
    /// Scheme configuration of the run.
    pub config: SchemeConfig,
    /// Resolution N.
    pub particles: usize,
    /// Number of particles (active and frozen).
    pub particle_count: usize,
    /// Steps taken.
    pub steps: u64,
    /// Pair interactions whose p* was clipped at 0 (cumulative over the steps).
    pub clipped_pairs: u64,
    /// Particle pressures floored at 0 because ε < 0 (cumulative over the steps).
    pub pressure_floors: u64,
    /// Steps whose Δt was set by the acoustic CFL, the volume and the dissipation limit.
    pub limited_by: LimitCounts,
    /// Time reached (t_end if finished).
    pub time: f64,
    /// End time of the scene.
    pub t_end: f64,
    /// Wall time of the time integration (s).
    pub wall_seconds: f64,
    /// Finished, or why not.
    pub result: std::result::Result<Finished, CaseFailure>,
}

impl CaseOutcome {
    /// L1(ρ) of a finished run with a reference.
    pub fn l1_rho(&self) -> Option<f64> {
        self.result.as_ref().ok().and_then(|f| f.l1).map(|l| l.rho)
    }
}

/// Build `kind` at resolution `particles` (default scene parameters, η of `config`) and run it
/// with `config` ([`run_scene`]).
pub fn run_case(kind: SceneKind, config: SchemeConfig, particles: usize) -> Result<CaseOutcome> {
    let t_end = (kind == SceneKind::Charge).then_some(BENCHMARK_CHARGE_T_END);
    let params = SceneParams { particles, eta: config.eta, t_end, ..SceneParams::default() };
    let scene = scenes::build(kind, &params)?;
    run_scene(&scene, config, particles)
}

/// [`run_case`] at first order with the default configuration of `solver` and `mode` (CFL 0.5 in
/// mode corrected, 0.25 in mode paper).
pub fn run_hard_case(kind: SceneKind, solver: RiemannSolverKind, mode: Mode, particles: usize) -> Result<CaseOutcome> {
    run_case(kind, SchemeConfig { solver, ..SchemeConfig::first_order_in(mode) }, particles)
}

/// Run a built scene to its end time (see the module docs). Errors only for an invalid
/// configuration or setup (`Simulation::new`); a failed run is an `Ok` outcome whose
/// `result` is the failure. The charge scene gets [`BENCHMARK_CHARGE_ENERGY`].
pub fn run_scene(scene: &Scene, config: SchemeConfig, particles: usize) -> Result<CaseOutcome> {
    let mut sim = Simulation::new(scene.setup.clone(), config)?;
    if let Some(m) = scene.charge_material {
        sim.deposit_energy(m, BENCHMARK_CHARGE_ENERGY)?;
    }
    let t_end = scene.t_end;
    let start = Instant::now();
    let mut limited_by = LimitCounts::default();
    let stepped = advance_with_budget(&mut sim, t_end, &mut limited_by);
    let wall_seconds = start.elapsed().as_secs_f64();
    let result = stepped.and_then(|()| final_check(&sim)).map(|(min_rho, min_p)| Finished {
        l1: l1_errors(&sim, &scene.reference, scene.window_at(sim.time())),
        min_rho,
        min_p,
    });
    let st = sim.stats();
    Ok(CaseOutcome {
        kind: scene.kind,
        config,
        particles,
        particle_count: sim.particles().len(),
        steps: st.steps,
        clipped_pairs: st.clipped_pairs,
        pressure_floors: st.pressure_floors,
        limited_by,
        time: sim.time(),
        t_end,
        wall_seconds,
        result,
    })
}

fn advance_with_budget(sim: &mut Simulation, t_end: f64, limits: &mut LimitCounts) -> std::result::Result<(), CaseFailure> {
    let mut budget: Option<u64> = None;
    while sim.time() < t_end {
        let remaining = t_end - sim.time();
        let last = sim.stats().dt_last;
        if sim.stats().steps > 0 && remaining <= 3.0 * last {
            // The last few steps exactly as advance_to takes them (it may halve or land).
            let before = sim.stats().steps;
            sim.advance_to_with(t_end, &mut |_, info| limits.add(info.limit)).map_err(CaseFailure::Solver)?;
            if sim.stats().steps > budget.unwrap_or(u64::MAX) || sim.stats().steps - before > 1000 {
                return Err(CaseFailure::StepBudget { steps: sim.stats().steps, time: sim.time(), t_end });
            }
            break;
        }
        let info = sim.step(remaining).map_err(CaseFailure::Solver)?;
        limits.add(info.limit);
        let b = *budget.get_or_insert_with(|| {
            let estimate = (t_end / info.dt_stable.max(f64::MIN_POSITIVE)).ceil();
            (STEP_BUDGET_FACTOR * estimate + 1000.0).min(u64::MAX as f64 / 2.0) as u64
        });
        if sim.stats().steps > b {
            return Err(CaseFailure::StepBudget { steps: sim.stats().steps, time: sim.time(), t_end });
        }
    }
    Ok(())
}

/// ρ > 0, p ≥ 0, finite u, E, x for every particle; returns (min ρ, min p).
fn final_check(sim: &Simulation) -> std::result::Result<(f64, f64), CaseFailure> {
    let p = sim.particles();
    let (mut min_rho, mut min_p) = (f64::INFINITY, f64::INFINITY);
    for i in 0..p.len() {
        let (rho, u, e, x) = (p.rho[i], p.u[i][0], p.energy[i], p.x[i][0]);
        let eos = sim.materials()[p.material[i] as usize].eos.as_dyn();
        let pr = eos.pressure(rho, p.eps(i));
        let bad = |cause: String| {
            CaseFailure::Solver(SolverError::NonPhysicalState { particle: i, x, time: sim.time(), cause: format!("at the end: {cause}") })
        };
        if !(rho > 0.0 && rho.is_finite()) {
            return Err(bad(format!("density {rho}")));
        }
        if !(u.is_finite() && e.is_finite() && x.is_finite() && pr.is_finite()) {
            return Err(bad(format!("non-finite state u = {u}, E = {e}, x = {x}, p = {pr}")));
        }
        if p.role[i] == Role::Active {
            min_rho = min_rho.min(rho);
            // The EOS pressure before the scheme's floor at 0 (a negative value means that
            // the floor, counted in pressure_floors, is active at t_end).
            min_p = min_p.min(pr);
        }
    }
    Ok((min_rho, min_p))
}

/// Is this CFL number stable (module docs), given the baseline L1(ρ)?
fn is_stable(kind: SceneKind, base: SchemeConfig, particles: usize, cfl: f64, baseline: Option<f64>) -> Result<(bool, CaseOutcome)> {
    let o = run_case(kind, SchemeConfig { cfl, ..base }, particles)?;
    let ok = match (&o.result, baseline) {
        (Err(_), _) => false,
        (Ok(_), None) => true,
        (Ok(_), Some(b)) => o.l1_rho().is_some_and(|l| l <= 2.0 * b),
    };
    Ok((ok, o))
}

/// The largest stable CFL number of `solver` in `mode` on scene `kind` at `particles`, to
/// ±[`CFL_RESOLUTION`] (criterion and search: module docs). Errors if the scene cannot be
/// built, or if even CFL [`CFL_MIN`] is not stable (the error then names the failure).
pub fn largest_stable_cfl(kind: SceneKind, solver: RiemannSolverKind, mode: Mode, particles: usize) -> Result<f64> {
    largest_stable_cfl_with(kind, SchemeConfig { solver, ..SchemeConfig::first_order_in(mode) }, particles).map(|s| s.cfl)
}

/// Result of a CFL search.
#[derive(Debug, Clone, PartialEq)]
pub struct CflSearch {
    /// The largest stable CFL number found.
    pub cfl: f64,
    /// Whether it is the upper end [`CFL_MAX`] of the search (the limit may be higher).
    pub at_upper_end: bool,
    /// Runs made.
    pub runs: u32,
    /// The smallest unstable CFL number found and how that run ended, if any.
    pub first_unstable: Option<(f64, String)>,
}

/// [`largest_stable_cfl`] for any configuration (its `cfl` is ignored), with details.
pub fn largest_stable_cfl_with(kind: SceneKind, base: SchemeConfig, particles: usize) -> Result<CflSearch> {
    let mut runs = 0u32;
    let describe = |o: &CaseOutcome, baseline: Option<f64>| -> String {
        match &o.result {
            Err(e) => e.to_string(),
            Ok(_) => match (o.l1_rho(), baseline) {
                (Some(l), Some(b)) => format!("L1(rho) = {l:.4e} > 2 x {b:.4e}"),
                _ => "unstable".into(),
            },
        }
    };
    // Baseline at the default CFL (or the smallest one).
    let (mut lo, baseline) = {
        runs += 1;
        let o = run_case(kind, SchemeConfig { cfl: CFL_BASELINE, ..base }, particles)?;
        if o.result.is_ok() {
            (CFL_BASELINE, o.l1_rho())
        } else {
            runs += 1;
            let o2 = run_case(kind, SchemeConfig { cfl: CFL_MIN, ..base }, particles)?;
            match &o2.result {
                Ok(_) => (CFL_MIN, o2.l1_rho()),
                Err(e) => {
                    return Err(SolverError::Unsupported(format!(
                        "{} with {} ({}) is not stable even at CFL {CFL_MIN}: {e}",
                        kind.name(),
                        base.solver.name(),
                        base.mode.name()
                    )));
                }
            }
        }
    };
    runs += 1;
    let (ok, o) = is_stable(kind, base, particles, CFL_MAX, baseline)?;
    if ok {
        return Ok(CflSearch { cfl: CFL_MAX, at_upper_end: true, runs, first_unstable: None });
    }
    let mut hi = CFL_MAX;
    let mut first_unstable = (hi, describe(&o, baseline));
    while hi - lo > CFL_RESOLUTION {
        let mid = 0.5 * (lo + hi);
        runs += 1;
        let (ok, o) = is_stable(kind, base, particles, mid, baseline)?;
        if ok {
            lo = mid;
        } else {
            hi = mid;
            first_unstable = (hi, describe(&o, baseline));
        }
    }
    Ok(CflSearch { cfl: lo, at_upper_end: false, runs, first_unstable: Some(first_unstable) })
}
