//! Work-precision benchmark: every benchmark scene with every Riemann solver and
//! gradient mode over a ladder of resolutions, with the error, the cost and the counters of
//! each run, and the analyses of the report written by `sphblast bench`.
//!
//! A ladder runs a list of [`Variant`]s (solver, mode, order of accuracy 1 or 2; mode corrected
//! runs the face form, mode paper the paper's pair form), each recorded with every run and in
//! the CSV's `order` column.
//!
//! For each run (scene, solver, mode, N) the runner records, at the scene's end time:
//!
//! * the L1 errors of ρ, u, p, ε over the scene's evaluation window
//!   ([`diagnostics::l1_errors`]: L1(f) = Σ_{a ≤ x_i ≤ b} v_i |f_i − f_ref(x_i)| / (b − a));
//! * the ε overshoot at the contact of a Riemann problem ([`diagnostics::contact_eps_overshoot`]:
//!   max ε_i / max(ε*_L, ε*_R) − 1 near the exact contact, the "spike" of Sirotkin & Yoh 2013);
//! * steps, wall and process CPU seconds of the time integration (the median over the timed
//!   repeats), particle-steps per second (active particles × steps / wall seconds), the peak
//!   resident set size, the clipped pairs and pressure floors, the conservation drifts
//!   ([`Simulation::drift`]), and the extreme values of the final state (ρ > 0, p ≥ 0, finite).
//!
//! The references are the scene's own: the exact Riemann solution (Toro 2009, ch. 4) for the
//! shock tubes, the stored fine-grid MUSCL-Hancock table for Woodward-Colella. The `charge`
//! scene has none; it is scored against a refined SPH run of the same scene
//! ([`ChargeReference`]: by default the exact solver in corrected mode at 4× the finest
//! ladder resolution, computed once), so its L1 figures are self-convergence errors
//! ‖f_N − f_{4N_max}‖₁, not errors against the true solution.
//!
//! Observed orders ([`convergence_order`]): the least-squares slope q of
//! ln L1 = c − q ln N over the ladder, and the last-doubling order
//! log₂(L1(N_{k−1}) / L1(N_k)). Cost to reach an accuracy ([`headline`]): the first ladder
//! interval [N_k, N_{k+1}] where L1(ρ) falls below the target, interpolated linearly in
//! (ln L1, ln N) and (ln L1, ln CPU).

use sphblast::config::{Mode, SchemeConfig};
use sphblast::diagnostics::{self, L1};
use sphblast::error::{Result, SolverError};
use sphblast::particles::Role;
use sphblast::reference::finite_volume::FvSolution;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{self, Reference, Scene, SceneKind, SceneParams};
use sphblast::simulation::{Drift, Simulation};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::time::Instant;

/// The default ladder of resolutions (particles per unit length), doubling.
pub const DEFAULT_LADDER: [usize; 6] = [100, 200, 400, 800, 1600, 3200];
/// The ladder of `sphblast bench --quick`.
pub const QUICK_LADDER: [usize; 3] = [100, 200, 400];
/// Energy deposited in the charge scene (J/m²) of the benchmark.
pub use super::stability::BENCHMARK_CHARGE_ENERGY as DEFAULT_CHARGE_ENERGY;
/// Largest thread count of a ladder.
pub const MAX_THREADS: usize = 1024;
/// Largest number of timed repeats.
pub const MAX_REPEATS: usize = 100;
/// Points at which a reference curve of a profile plot is sampled.
pub const REFERENCE_SAMPLES: usize = 2001;

/// How the `charge` scene (no exact solution) is scored: against a refined SPH run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChargeReference {
    /// Solver of the refined run.
    pub solver: RiemannSolverKind,
    /// Mode of the refined run.
    pub mode: Mode,
    /// Order of accuracy of the refined run.
    pub order: u8,
    /// Its resolution as a multiple of the finest ladder resolution (2..=16).
    pub factor: usize,
}

impl Default for ChargeReference {
    fn default() -> Self {
        ChargeReference { solver: RiemannSolverKind::Exact, mode: Mode::Corrected, order: 1, factor: 4 }
    }
}

/// What to run.
#[derive(Debug, Clone, PartialEq)]
pub struct LadderSpec {
    /// Scenes, in report order.
    pub scenes: Vec<SceneKind>,
    /// The (solver, mode, order) series, in report order ([`LadderSpec::variants_for`]).
    pub variants: Vec<Variant>,
    /// Resolutions, strictly increasing.
    pub particles: Vec<usize>,
    /// Timed runs per point (the median is reported), 1..=[`MAX_REPEATS`].
    pub repeats: usize,
    /// Only runs whose first wall time is below this many seconds are repeated.
    pub repeat_below_seconds: f64,
    /// Threads of the pair loop (a pool of its own), 1..=[`MAX_THREADS`].
    pub threads: usize,
    /// Energy deposited in the charge at t = 0 (J/m²).
    pub charge_energy: f64,
    /// Reference of the charge scene.
    pub charge_reference: ChargeReference,
    /// Keep the final particle profiles of the runs at this resolution (for profile plots).
    pub profile_particles: Option<usize>,
}

impl Default for LadderSpec {
    fn default() -> Self {
        LadderSpec {
            scenes: scenes::BENCHMARK_SCENES.to_vec(),
            variants: LadderSpec::variants_for(&[1], None, &Mode::ALL),
            particles: DEFAULT_LADDER.to_vec(),
            repeats: 3,
            repeat_below_seconds: 2.0,
            threads: 1,
            charge_energy: DEFAULT_CHARGE_ENERGY,
            charge_reference: ChargeReference::default(),
            profile_particles: Some(400),
        }
    }
}

/// One series of a ladder: a solver in one mode at one order of accuracy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Variant {
    /// Riemann solver.
    pub solver: RiemannSolverKind,
    /// Gradient mode.
    pub mode: Mode,
    /// Order of accuracy (1 or 2; mode corrected runs the face form, mode paper the pair form).
    pub order: u8,
}

impl Variant {
    /// The scheme of this variant: the product's defaults (CFL, limiter, kernel) with this
    /// solver, mode and order.
    pub fn config(self) -> SchemeConfig {
        SchemeConfig { solver: self.solver, order: self.order, ..SchemeConfig::for_mode(self.mode) }
    }
    /// "solver mode oK", e.g. "hll corrected o2".
    pub fn name(self) -> String {
        format!("{} {} o{}", self.solver.name(), self.mode.name(), self.order)
    }
}

/// The default solvers of a ladder at `order`: the paper's three (LLF, HLL, exact), and at
/// order 2 also the contact-keeping HLLC.
pub fn default_solvers(order: u8) -> Vec<RiemannSolverKind> {
    let mut v = RiemannSolverKind::PAPER.to_vec();
    if order == 2 {
        v.push(RiemannSolverKind::Hllc);
    }
    v
}

impl LadderSpec {
    /// The variants of `orders` × `solvers` ([`default_solvers`] of each order if `None`) ×
    /// `modes`, in that nesting, leaving out the combinations that are not a valid scheme
    /// (order 2 or hllc with mode paper). An order with none left gets no variant;
    /// [`LadderSpec::validate`] refuses an empty list.
    pub fn variants_for(orders: &[u8], solvers: Option<&[RiemannSolverKind]>, modes: &[Mode]) -> Vec<Variant> {
        let mut out = Vec::new();
        for &order in orders {
            let solvers = solvers.map_or_else(|| default_solvers(order), <[_]>::to_vec);
            for &solver in &solvers {
                for &mode in modes {
                    let v = Variant { solver, mode, order };
                    if v.config().validate().is_ok() && !out.contains(&v) {
                        out.push(v);
                    }
                }
            }
        }
        out
    }

    /// The distinct solvers of the variants, in first-appearance order.
    pub fn solvers(&self) -> Vec<RiemannSolverKind> {
        let mut v: Vec<RiemannSolverKind> = Vec::new();
        for x in &self.variants {
            if !v.contains(&x.solver) {
                v.push(x.solver);
            }
        }
        v
    }

    /// The distinct (order, mode) groups of the variants: by decreasing order, modes in
    /// first-appearance order.
    pub fn groups(&self) -> Vec<(u8, Mode)> {
        let mut v: Vec<(u8, Mode)> = Vec::new();
        for x in &self.variants {
            if !v.contains(&(x.order, x.mode)) {
                v.push((x.order, x.mode));
            }
        }
        v.sort_by_key(|g| std::cmp::Reverse(g.0));
        v
    }

    /// The distinct orders of the variants, increasing.
    pub fn orders(&self) -> Vec<u8> {
        let mut v: Vec<u8> = self.variants.iter().map(|x| x.order).collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// The variant of (solver, order, mode) if the ladder runs it.
    pub fn variant(&self, solver: RiemannSolverKind, order: u8, mode: Mode) -> Option<Variant> {
        self.variants.iter().copied().find(|v| v.solver == solver && v.order == order && v.mode == mode)
    }

    /// Check every field against its allowed range.
    pub fn validate(&self) -> Result<()> {
        if self.scenes.is_empty() {
            return Err(SolverError::invalid("scene", "(none)", "at least one scene"));
        }
        if self.variants.is_empty() {
            return Err(SolverError::invalid("solver", "(none)", "at least one valid (solver, mode, order)"));
        }
        // Every variant must be a valid scheme (order 1|2, no order 2 or hllc with mode
        // paper): the same check as a single run's.
        for (k, v) in self.variants.iter().enumerate() {
            v.config().validate()?;
            if self.variants[..k].contains(v) {
                return Err(SolverError::invalid("solver", v.name(), "each (solver, mode, order) once"));
            }
        }
        if self.particles.is_empty() {
            return Err(SolverError::invalid("particles", "(none)", "at least one resolution"));
        }
        for &n in &self.particles {
            sphblast::scenes::check_resolution(n)?;
        }
        if let Some(w) = self.particles.windows(2).find(|w| w[1] <= w[0]) {
            return Err(SolverError::invalid("particles", format!("{},{}", w[0], w[1]), "a strictly increasing list"));
        }
        if !(1..=MAX_REPEATS).contains(&self.repeats) {
            return Err(SolverError::invalid("repeats", self.repeats, format!("1 <= repeats <= {MAX_REPEATS}")));
        }
        if !(self.repeat_below_seconds.is_finite() && self.repeat_below_seconds >= 0.0) {
            return Err(SolverError::invalid("repeat-below", self.repeat_below_seconds, ">= 0 and finite (seconds)"));
        }
        if !(1..=MAX_THREADS).contains(&self.threads) {
            return Err(SolverError::invalid("threads", self.threads, format!("1 <= threads <= {MAX_THREADS}")));
        }
        if !(self.charge_energy.is_finite() && self.charge_energy >= 0.0) {
            return Err(SolverError::invalid("charge-energy", self.charge_energy, ">= 0 and finite (J/m2)"));
        }
        if !(2..=16).contains(&self.charge_reference.factor) {
            return Err(SolverError::invalid("charge-reference-factor", self.charge_reference.factor, "2 <= factor <= 16"));
        }
        if let Some(n) = self.profile_particles
            && !(2..=10_000_000).contains(&n)
        {
            return Err(SolverError::invalid("profile-particles", n, "2 <= particles <= 10000000"));
        }
        Ok(())
    }
}

/// One run (or the median of its timed repeats).
#[derive(Debug, Clone, PartialEq)]
pub struct RunRecord {
    /// Scene.
    pub scene: SceneKind,
    /// Solver.
    pub solver: RiemannSolverKind,
    /// Mode.
    pub mode: Mode,
    /// Order of accuracy.
    pub order: u8,
    /// Requested resolution N.
    pub particles: usize,
    /// Actual number of particles (active and frozen buffers).
    pub particle_count: usize,
    /// Active particles.
    pub active_particles: usize,
    /// `None` if the run reached its end time; else the error (or panic) text.
    pub error: Option<String>,
    /// Time steps taken (until the error, if any).
    pub steps: u64,
    /// End time of the scene.
    pub t_end: f64,
    /// Time reached.
    pub time: f64,
    /// Wall seconds of the time integration (median of the timed runs).
    pub wall_seconds: f64,
    /// Process CPU seconds of the time integration (median of the timed runs).
    pub cpu_seconds: f64,
    /// Timed runs behind the medians.
    pub timed_runs: usize,
    /// Threads of the pair loop.
    pub threads: usize,
    /// L1 errors at t_end; `None` without a reference (or after an error).
    pub l1: Option<L1>,
    /// ε overshoot at the contact; `None` without a Riemann reference.
    pub eps_overshoot: Option<f64>,
    /// Pair interactions whose p* was clipped at 0.
    pub clipped_pairs: u64,
    /// Particle pressures floored at 0.
    pub pressure_floors: u64,
    /// Relative conservation drifts.
    pub drift: Drift,
    /// Peak resident set size during the run (KiB), if measurable; see [`RssMeasure`].
    pub peak_rss_kib: Option<u64>,
    /// Smallest density of the final state.
    pub min_rho: f64,
    /// Smallest pressure of the final state.
    pub min_p: f64,
    /// Whether every ρ, u, ε of the final state is finite.
    pub all_finite: bool,
    /// What the errors are measured against: "exact_riemann", "table", "self_convergence", "none".
    pub reference: &'static str,
}

impl RunRecord {
    /// The (solver, mode, order) of the run.
    pub fn variant(&self) -> Variant {
        Variant { solver: self.solver, mode: self.mode, order: self.order }
    }
    /// Whether the run reached its end time.
    pub fn ok(&self) -> bool {
        self.error.is_none()
    }
    /// Active particles × steps.
    pub fn particle_steps(&self) -> f64 {
        self.active_particles as f64 * self.steps as f64
    }
    /// Particle-steps per wall second.
    pub fn particle_steps_per_second(&self) -> f64 {
        self.particle_steps() / self.wall_seconds
    }
    /// CPU nanoseconds per particle-step.
    pub fn cpu_ns_per_particle_step(&self) -> f64 {
        1e9 * self.cpu_seconds / self.particle_steps()
    }
    /// Whether the final state is physical: ρ > 0, p ≥ 0, all finite.
    pub fn physical(&self) -> bool {
        self.all_finite && self.min_rho > 0.0 && self.min_p >= 0.0
    }
    /// "scene solver mode N" for messages.
    pub fn label(&self) -> String {
        format!("{} {} {} order {} N={}", self.scene.name(), self.solver.name(), self.mode.name(), self.order, self.particles)
    }
}

/// Final profiles of one run, with the reference sampled over the particles' extent.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Scene.
    pub scene: SceneKind,
    /// Solver.
    pub solver: RiemannSolverKind,
    /// Mode.
    pub mode: Mode,
    /// Order of accuracy.
    pub order: u8,
    /// Resolution N.
    pub particles: usize,
    /// Time of the profiles.
    pub time: f64,
    /// Active particles: x and (ρ, u, p, ε).
    pub x: Vec<f64>,
    /// (ρ, u, p, ε) of the active particles.
    pub y: [Vec<f64>; 4],
    /// The reference at [`REFERENCE_SAMPLES`] points (empty without a reference).
    pub reference_x: Vec<f64>,
    /// (ρ, u, p, ε) of the reference.
    pub reference_y: [Vec<f64>; 4],
}

/// How the peak RSS of a run was measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RssMeasure {
    /// The process's high-water mark was reset before each run (Linux `clear_refs` 5), so
    /// the value is the peak of that run.
    PerRun,
    /// The reset failed: the value is the process's peak so far (non-decreasing).
    ProcessPeak,
    /// Not available on this system.
    Unavailable,
}

/// Everything a ladder produced.
#[derive(Debug, Clone)]
pub struct LadderResult {
    /// The spec that was run.
    pub spec: LadderSpec,
    /// One record per (scene, solver, mode, N), in run order.
    pub records: Vec<RunRecord>,
    /// Profiles kept at `spec.profile_particles` (or the nearest ladder resolution).
    pub profiles: Vec<Profile>,
    /// The refined run behind the charge scene's reference, if charge was run.
    pub charge_reference_run: Option<RunRecord>,
    /// How RSS was measured.
    pub rss: RssMeasure,
}

impl LadderResult {
    /// The successful runs of one (scene, variant), by increasing N.
    pub fn series(&self, scene: SceneKind, variant: Variant) -> Vec<&RunRecord> {
        series(&self.records, scene, variant)
    }
}

/// The successful runs of one (scene, variant) among `records`, by increasing N.
pub fn series(records: &[RunRecord], scene: SceneKind, variant: Variant) -> Vec<&RunRecord> {
    let mut v: Vec<&RunRecord> = records.iter().filter(|r| r.scene == scene && r.variant() == variant && r.ok()).collect();
    v.sort_by_key(|r| r.particles);
    v
}

// ---------------------------------------------------------------------------------------
// Measuring.

/// Process CPU time in seconds (every thread of the process; `cpu_time::ProcessTime`, i.e.
/// `clock_gettime(CLOCK_PROCESS_CPUTIME_ID)` on Unix), NaN where unavailable.
pub fn process_cpu_seconds() -> f64 {
    cpu_time::ProcessTime::try_now().map_or(f64::NAN, |t| t.as_duration().as_secs_f64())
}

/// Reset the process's peak-RSS high-water mark (Linux only); whether it worked.
fn reset_peak_rss() -> bool {
    cfg!(target_os = "linux") && std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// Peak resident set size of the process (KiB): VmHWM of /proc/self/status (Linux); `None`
/// elsewhere.
pub fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let v = status.lines().find_map(|l| l.strip_prefix("VmHWM:"))?;
    v.trim().trim_end_matches("kB").trim().parse::<u64>().ok()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

struct Timed {
    sim: Simulation,
    error: Option<String>,
    wall: f64,
    cpu: f64,
    rss: Option<u64>,
}

/// One run of `scene` from its initial data; errors of the time integration are kept.
fn run_once(scene: &Scene, config: SchemeConfig, pool: &Arc<rayon::ThreadPool>, charge_energy: f64) -> Result<Timed> {
    let mut sim = Simulation::new(scene.setup.clone(), config)?;
    sim.set_thread_pool(Some(pool.clone()));
    if let Some(material) = scene.charge_material {
        sim.deposit_energy(material, charge_energy)?;
    }
    reset_peak_rss();
    let (c0, t0) = (process_cpu_seconds(), Instant::now());
    let result = catch_unwind(AssertUnwindSafe(|| sim.advance_to(scene.t_end)));
    let wall = t0.elapsed().as_secs_f64();
    let cpu = process_cpu_seconds() - c0;
    let rss = peak_rss_kib();
    let error = match result {
        Ok(Ok(_)) => None,
        Ok(Err(e)) => Some(e.to_string()),
        Err(p) => Some(format!("panicked: {}", sphblast::error::panic_message(p.as_ref()))),
    };
    Ok(Timed { sim, error, wall, cpu, rss })
}

fn reference_name(r: &Reference, self_convergence: bool) -> &'static str {
    match r {
        Reference::Riemann(_) => "exact_riemann",
        Reference::Table { .. } if self_convergence => "self_convergence",
        Reference::Table { .. } => "table",
        Reference::Noh(_) => "noh",
        Reference::Radial(_) => "radial_fine_grid",
        Reference::Sedov(_) => "sedov",
        Reference::Piston(_) => "piston",
        Reference::None => "none",
    }
}

/// Run one (scene, variant) point: the first run, then repeats if it was short.
fn run_point(
    scene: &Scene,
    variant: Variant,
    particles: usize,
    spec: &LadderSpec,
    pool: &Arc<rayon::ThreadPool>,
    self_convergence: bool,
) -> Result<(RunRecord, Simulation)> {
    let Variant { solver, mode, order } = variant;
    let config = variant.config();
    let first = run_once(scene, config, pool, spec.charge_energy)?;
    let (mut walls, mut cpus) = (vec![first.wall], vec![first.cpu]);
    if first.error.is_none() && spec.repeats > 1 && first.wall < spec.repeat_below_seconds {
        for _ in 1..spec.repeats {
            let again = run_once(scene, config, pool, spec.charge_energy)?;
            walls.push(again.wall);
            cpus.push(again.cpu);
        }
    }
    let sim = first.sim;
    let p = sim.particles();
    let stats = *sim.stats();
    let ok = first.error.is_none();
    let (mut min_rho, mut min_p, mut all_finite) = (f64::INFINITY, f64::INFINITY, true);
    for i in 0..p.len() {
        min_rho = min_rho.min(p.rho[i]);
        min_p = min_p.min(sim.pressure(i));
        all_finite &= p.rho[i].is_finite() && p.u[i][0].is_finite() && p.energy[i].is_finite() && p.x[i][0].is_finite();
    }
    let timed_runs = walls.len();
    let record = RunRecord {
        scene: scene.kind,
        solver,
        mode,
        order,
        particles,
        particle_count: p.len(),
        active_particles: p.active_count(),
        error: first.error,
        steps: stats.steps,
        t_end: scene.t_end,
        time: sim.time(),
        wall_seconds: median(&mut walls),
        cpu_seconds: median(&mut cpus),
        timed_runs,
        threads: spec.threads,
        l1: if ok { diagnostics::l1_errors(&sim, &scene.reference, scene.window_at(sim.time())) } else { None },
        eps_overshoot: if ok { diagnostics::contact_eps_overshoot(&sim, &scene.reference) } else { None },
        clipped_pairs: stats.clipped_pairs,
        pressure_floors: stats.pressure_floors,
        drift: sim.drift(),
        peak_rss_kib: first.rss,
        min_rho,
        min_p,
        all_finite,
        reference: reference_name(&scene.reference, self_convergence),
    };
    Ok((record, sim))
}

fn build_scene(kind: SceneKind, particles: usize) -> Result<Scene> {
    let t_end = (kind == SceneKind::Charge).then_some(super::stability::BENCHMARK_CHARGE_T_END);
    let params = SceneParams { particles, eta: SchemeConfig::default().eta, t_end, ..SceneParams::default() };
    scenes::build(kind, &params)
}

/// A tabulated reference from the active particles of a finished run: ρ, u, p linearly
/// interpolated between particle positions onto a uniform grid over `window` with one cell
/// per particle (at least 1000), held constant beyond the end particles. Assumes one ideal
/// gas (γ of the scene) for ε = p / ((γ − 1) ρ).
pub fn particles_as_table(sim: &Simulation, window: (f64, f64), gamma: f64) -> FvSolution {
    let p = sim.particles();
    let mut pts: Vec<(f64, f64, f64, f64)> =
        (0..p.len()).filter(|&i| p.role[i] == Role::Active).map(|i| (p.x[i][0], p.rho[i], p.u[i][0], sim.pressure(i))).collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let cells = pts.len().max(1000);
    let (a, b) = window;
    let dx = (b - a) / cells as f64;
    let (mut x, mut rho, mut u, mut pr) =
        (Vec::with_capacity(cells), Vec::with_capacity(cells), Vec::with_capacity(cells), Vec::with_capacity(cells));
    let mut k = 0;
    for c in 0..cells {
        let xc = a + (c as f64 + 0.5) * dx;
        while k + 1 < pts.len() && pts[k + 1].0 < xc {
            k += 1;
        }
        let v = if pts.is_empty() {
            (xc, f64::NAN, f64::NAN, f64::NAN)
        } else if xc <= pts[0].0 {
            pts[0]
        } else if k + 1 >= pts.len() {
            pts[pts.len() - 1]
        } else {
            let (l, r) = (pts[k], pts[k + 1]);
            let t = if r.0 > l.0 { (xc - l.0) / (r.0 - l.0) } else { 0.5 };
            (xc, l.1 + t * (r.1 - l.1), l.2 + t * (r.2 - l.2), l.3 + t * (r.3 - l.3))
        };
        x.push(xc);
        rho.push(v.1);
        u.push(v.2);
        pr.push(v.3);
    }
    FvSolution { x_min: a, x_max: b, gamma, time: sim.time(), steps: sim.stats().steps as usize, x, rho, u, p: pr }
}

fn profile_of(sim: &Simulation, scene: &Scene, v: Variant, particles: usize) -> Profile {
    let Variant { solver, mode, order } = v;
    let p = sim.particles();
    let mut x = Vec::new();
    let mut y = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    for i in 0..p.len() {
        if p.role[i] == Role::Active {
            x.push(p.x[i][0]);
            y[0].push(p.rho[i]);
            y[1].push(p.u[i][0]);
            y[2].push(sim.pressure(i));
            y[3].push(p.eps(i));
        }
    }
    let mut rx = Vec::new();
    let mut ry = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    if p.len() >= 2 {
        let (a, b) = (p.x[0][0], p.x[p.len() - 1][0]);
        for j in 0..REFERENCE_SAMPLES {
            let xs = a + (b - a) * j as f64 / (REFERENCE_SAMPLES - 1) as f64;
            if let Some(r) = scene.reference.sample(xs, sim.time()) {
                rx.push(xs);
                ry[0].push(r.rho);
                ry[1].push(r.u);
                ry[2].push(r.p);
                ry[3].push(r.eps);
            }
        }
    }
    Profile { scene: scene.kind, solver, mode, order, particles, time: sim.time(), x, y, reference_x: rx, reference_y: ry }
}

/// The ladder resolution nearest (in ln N) to `wanted`.
pub fn nearest_resolution(ladder: &[usize], wanted: usize) -> Option<usize> {
    ladder.iter().copied().min_by(|&a, &b| {
        let d = |n: usize| ((n as f64).ln() - (wanted as f64).ln()).abs();
        d(a).total_cmp(&d(b))
    })
}

/// Run the ladder: for each scene, each solver, mode and resolution (in that order), with
/// `progress` called after every run (and after the charge reference run).
pub fn run_ladder(spec: &LadderSpec, progress: &mut dyn FnMut(&RunRecord)) -> Result<LadderResult> {
    spec.validate()?;
    let pool = Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(spec.threads)
            .build()
            .map_err(|e| SolverError::Unsupported(format!("cannot start {} threads: {e}", spec.threads)))?,
    );
    let rss = if reset_peak_rss() {
        RssMeasure::PerRun
    } else if peak_rss_kib().is_some() {
        RssMeasure::ProcessPeak
    } else {
        RssMeasure::Unavailable
    };
    let profile_n = spec.profile_particles.and_then(|n| nearest_resolution(&spec.particles, n));
    // Profiles of the first (order, mode) group: the highest order's first mode.
    let profile_group = spec.groups().first().copied();
    let mut records = Vec::new();
    let mut profiles = Vec::new();
    let mut charge_reference_run = None;
    let finest = *spec.particles.last().expect("validated: non-empty");
    for &kind in &spec.scenes {
        // The reference of a scene without one: a refined SPH run, computed once.
        let mut refined: Option<Reference> = None;
        if kind == SceneKind::Charge && matches!(build_scene(kind, spec.particles[0])?.reference, Reference::None) {
            let cr = spec.charge_reference;
            let n_ref = finest * cr.factor;
            let scene = build_scene(kind, n_ref)?;
            let v = Variant { solver: cr.solver, mode: cr.mode, order: cr.order };
            let (rec, sim) = run_point(&scene, v, n_ref, &LadderSpec { repeats: 1, ..spec.clone() }, &pool, false)?;
            progress(&rec);
            if rec.ok() {
                let table = particles_as_table(&sim, scene.window, SceneParams::default().gamma);
                refined = Some(Reference::Table { t: scene.t_end, solution: Arc::new(table) });
            }
            charge_reference_run = Some(rec);
        }
        for &v in &spec.variants {
            for &n in &spec.particles {
                let mut scene = build_scene(kind, n)?;
                if let Some(r) = &refined {
                    scene.reference = r.clone();
                }
                let (rec, sim) = run_point(&scene, v, n, spec, &pool, refined.is_some())?;
                progress(&rec);
                if Some(n) == profile_n && Some((v.order, v.mode)) == profile_group && rec.ok() {
                    profiles.push(profile_of(&sim, &scene, v, n));
                }
                records.push(rec);
            }
        }
    }
    Ok(LadderResult { spec: spec.clone(), records, profiles, charge_reference_run, rss })
}

/// Run one point outside a ladder (hard cases, thread scaling): one timed run on a pool of
/// `threads`; the final simulation is returned with its record.
#[allow(clippy::too_many_arguments)]
pub fn run_single(
    kind: SceneKind,
    variant: Variant,
    particles: usize,
    threads: usize,
    charge_energy: f64,
) -> Result<(RunRecord, Simulation)> {
    let spec = LadderSpec {
        scenes: vec![kind],
        variants: vec![variant],
        particles: vec![particles],
        repeats: 1,
        threads,
        charge_energy,
        ..LadderSpec::default()
    };
    spec.validate()?;
    let pool = Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| SolverError::Unsupported(format!("cannot start {threads} threads: {e}")))?,
    );
    let scene = build_scene(kind, particles)?;
    run_point(&scene, variant, particles, &spec, &pool, false)
}

// ---------------------------------------------------------------------------------------
// Analyses.

/// Observed convergence order of an error against N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Order {
    /// −slope of the least-squares line through (ln N, ln L1); `None` with fewer than two points.
    pub least_squares: Option<f64>,
    /// log₂(L1(N_{k−1}) / L1(N_k)) · ln 2 / ln(N_k / N_{k−1}) of the last two points.
    pub last_doubling: Option<f64>,
    /// Points used.
    pub points: usize,
}

/// The order of `points` (N, error): only positive finite errors are used.
pub fn convergence_order(points: &[(f64, f64)]) -> Order {
    let pts: Vec<(f64, f64)> =
        points.iter().filter(|(n, e)| *n > 0.0 && e.is_finite() && *e > 0.0).map(|&(n, e)| (n.ln(), e.ln())).collect();
    let k = pts.len();
    if k < 2 {
        return Order { points: k, ..Order::default() };
    }
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / k as f64;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / k as f64;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let (a, b) = (pts[k - 2], pts[k - 1]);
    Order { least_squares: (sxx > 0.0).then(|| -sxy / sxx), last_doubling: (b.0 > a.0).then(|| -(b.1 - a.1) / (b.0 - a.0)), points: k }
}

/// Which L1 component.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variable {
    /// Density.
    Rho,
    /// Velocity.
    U,
    /// Pressure.
    P,
    /// Specific internal energy.
    Eps,
}

impl Variable {
    /// The component of `l`.
    pub fn of(self, l: &L1) -> f64 {
        match self {
            Variable::Rho => l.rho,
            Variable::U => l.u,
            Variable::P => l.p,
            Variable::Eps => l.eps,
        }
    }
}

/// The order of one variable's L1 error over a series of runs.
pub fn series_order(series: &[&RunRecord], var: Variable) -> Order {
    let pts: Vec<(f64, f64)> = series.iter().filter_map(|r| r.l1.map(|l| (r.particles as f64, var.of(&l)))).collect();
    convergence_order(&pts)
}

/// The smallest round value ≥ `x`: a multiple of 0.5·10^k with k = ⌊log₁₀ x⌋ (so 1.0, 1.5,
/// 2.0, …, 9.5, 10 × 10^k; at most 50 % above `x`). NaN for x ≤ 0 or not finite.
pub fn round_up(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return f64::NAN;
    }
    let k = x.log10().floor() as i32;
    let unit = 0.5 * 10f64.powi(k);
    // Tolerate round-off in the division.
    let m = (x / unit * (1.0 - 1e-12)).ceil();
    m * unit
}

/// How a series reaches a target L1(ρ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reach {
    /// Already at the coarsest resolution (particles, CPU seconds of that run).
    AtCoarsest {
        /// N of the coarsest run.
        particles: f64,
        /// Its CPU seconds.
        cpu_seconds: f64,
    },
    /// Between two ladder points, interpolated log-log.
    Interpolated {
        /// Interpolated N.
        particles: f64,
        /// Interpolated CPU seconds.
        cpu_seconds: f64,
    },
    /// Not within the ladder; the smallest L1(ρ) reached.
    NotReached {
        /// Best L1(ρ) of the series.
        best: f64,
    },
}

/// Where a series (by increasing N) first reaches L1(ρ) ≤ `target`.
pub fn reach(series: &[&RunRecord], target: f64) -> Reach {
    let pts: Vec<(f64, f64, f64)> =
        series.iter().filter_map(|r| r.l1.map(|l| (r.particles as f64, r.cpu_seconds, l.rho))).filter(|p| p.2.is_finite()).collect();
    let Some(first) = pts.first() else { return Reach::NotReached { best: f64::NAN } };
    if first.2 <= target {
        return Reach::AtCoarsest { particles: first.0, cpu_seconds: first.1 };
    }
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if a.2 > target && b.2 <= target {
            let s = (a.2.ln() - target.ln()) / (a.2.ln() - b.2.ln());
            let lerp = |p: f64, q: f64| (p.ln() + s * (q.ln() - p.ln())).exp();
            let cpu = if a.1 > 0.0 && b.1 > 0.0 { lerp(a.1, b.1) } else { f64::NAN };
            return Reach::Interpolated { particles: lerp(a.0, b.0), cpu_seconds: cpu };
        }
    }
    Reach::NotReached { best: pts.iter().map(|p| p.2).fold(f64::INFINITY, f64::min) }
}

/// The headline of one scene: a target L1(ρ) and how each (solver, mode) reaches it.
#[derive(Debug, Clone, PartialEq)]
pub struct Headline {
    /// Scene.
    pub scene: SceneKind,
    /// Target L1(ρ): the smallest [`round_up`] value ≥ the least accurate series' best error,
    /// so that every series reaches it within the ladder.
    pub target: f64,
    /// The variant whose best error set the target.
    pub set_by: Variant,
    /// Per variant, in the given order.
    pub entries: Vec<(Variant, Reach)>,
}

/// The headline of `scene` over `records` for these variants; `None` if no series has an L1
/// error.
pub fn headline(records: &[RunRecord], scene: SceneKind, variants: &[Variant]) -> Option<Headline> {
    let mut worst: Option<(f64, Variant)> = None;
    for &v in variants {
        let best = series(records, scene, v).iter().filter_map(|r| r.l1.map(|l| l.rho)).fold(f64::INFINITY, f64::min);
        if best.is_finite() && worst.is_none_or(|w| best > w.0) {
            worst = Some((best, v));
        }
    }
    let (best, set_by) = worst?;
    let target = round_up(best);
    let entries = variants.iter().map(|&v| (v, reach(&series(records, scene, v), target))).collect();
    Some(Headline { scene, target, set_by, entries })
}

/// The relative density jump |ρ*_L − ρ*_R| / max(ρ*_L, ρ*_R) across the contact of a scene's
/// exact Riemann solution; `None` for scenes without a Riemann reference or with vacuum. A
/// jump of (nearly) zero means the contact is trivial (e.g. the symmetric 123 problem), so an
/// ε excess there is not a contact spike.
pub fn contact_density_jump(kind: SceneKind) -> Option<f64> {
    let Reference::Riemann(r) = build_scene(kind, 100).ok()?.reference else { return None };
    let sol = r.solution();
    if sol.star.vacuum {
        return None;
    }
    let (a, b) = (sol.rho_star_left, sol.rho_star_right);
    Some((a - b).abs() / a.max(b))
}

/// The largest |drift| of mass, momentum and energy over the successful runs, with the run.
pub fn worst_drifts(records: &[RunRecord]) -> [(f64, Option<&RunRecord>); 3] {
    let mut out = [(0.0, None), (0.0, None), (0.0, None)];
    for r in records.iter().filter(|r| r.ok()) {
        for (k, d) in [r.drift.mass, r.drift.momentum, r.drift.energy].into_iter().enumerate() {
            if d.abs() > out[k].0 || out[k].1.is_none() {
                out[k] = (d.abs(), Some(r));
            }
        }
    }
    out
}

// ---------------------------------------------------------------------------------------
// CSV.

/// Header of `work_precision.csv`.
pub const CSV_HEADER: &str = "scene,solver,mode,order,particles,particle_count,active_particles,outcome,steps,t_end,wall_s,cpu_s,timed_runs,\
particle_steps_per_s,cpu_ns_per_particle_step,threads,l1_rho,l1_u,l1_p,l1_eps,eps_overshoot,clipped_pairs,pressure_floors,\
mass_drift,momentum_drift,energy_drift,min_rho,min_p,peak_rss_kib,reference,date,cpu_model,logical_cpus";

fn g(v: f64) -> String {
    if v.is_finite() { format!("{v:e}") } else { String::new() }
}

/// The CSV fields of `r`, with the date and machine of the ladder (the columns of
/// [`CSV_HEADER`]).
pub fn csv_fields(r: &RunRecord, date: &str, cpu_model: &str, logical_cpus: usize) -> Vec<String> {
    let l1 = |v: Variable| r.l1.map_or(String::new(), |l| g(v.of(&l)));
    let outcome = match &r.error {
        None => "ok".to_string(),
        Some(e) => format!("error: {e}"),
    };
    vec![
        r.scene.name().into(),
        r.solver.name().into(),
        r.mode.name().into(),
        r.order.to_string(),
        r.particles.to_string(),
        r.particle_count.to_string(),
        r.active_particles.to_string(),
        outcome,
        r.steps.to_string(),
        g(r.t_end),
        g(r.wall_seconds),
        g(r.cpu_seconds),
        r.timed_runs.to_string(),
        g(r.particle_steps_per_second()),
        g(r.cpu_ns_per_particle_step()),
        r.threads.to_string(),
        l1(Variable::Rho),
        l1(Variable::U),
        l1(Variable::P),
        l1(Variable::Eps),
        r.eps_overshoot.map_or(String::new(), g),
        r.clipped_pairs.to_string(),
        r.pressure_floors.to_string(),
        g(r.drift.mass),
        g(r.drift.momentum),
        g(r.drift.energy),
        g(r.min_rho),
        g(r.min_p),
        r.peak_rss_kib.map_or(String::new(), |v| v.to_string()),
        r.reference.into(),
        date.into(),
        cpu_model.into(),
        logical_cpus.to_string(),
    ]
}

/// The whole CSV (RFC 4180 quoting where a field needs it, `csv` crate): the header and one
/// row per record, each line ending in '\n'.
pub fn csv(records: &[RunRecord], date: &str, cpu_model: &str, logical_cpus: usize) -> std::result::Result<String, csv::Error> {
    let mut w = csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(Vec::new());
    w.write_record(CSV_HEADER.split(','))?;
    for r in records {
        w.write_record(csv_fields(r, date, cpu_model, logical_cpus))?;
    }
    let bytes = w.into_inner().map_err(|e| csv::Error::from(e.into_error()))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

#[cfg(test)]
#[path = "ladder_tests.rs"]
mod ladder_tests;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orders_of_power_laws() {
        let pts: Vec<(f64, f64)> = [100.0f64, 200.0, 400.0, 800.0].iter().map(|&n| (n, 3.0 * n.powf(-0.75))).collect();
        let o = convergence_order(&pts);
        assert!((o.least_squares.unwrap() - 0.75).abs() < 1e-12);
        assert!((o.last_doubling.unwrap() - 0.75).abs() < 1e-12);
        assert_eq!(o.points, 4);
        assert_eq!(convergence_order(&[(100.0, 1.0)]).least_squares, None);
        // Non-positive errors are left out.
        assert_eq!(convergence_order(&[(100.0, 0.0), (200.0, 1.0)]).points, 1);
    }

    #[test]
    fn round_targets() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b;
        assert!(close(round_up(0.0312), 0.035));
        assert!(close(round_up(0.02), 0.02));
        assert!(close(round_up(0.021), 0.025));
        assert!(close(round_up(0.096), 0.1));
        assert!(close(round_up(3.0), 3.0));
        assert!(close(round_up(0.123), 0.15));
        assert!(round_up(0.0).is_nan());
    }

    #[test]
    fn csv_quotes_only_what_needs_it_and_reads_back() {
        let (records, _) = run_single(SceneKind::Sod, Variant { solver: RiemannSolverKind::Llf, mode: Mode::Paper, order: 1 }, 20, 1, 0.0)
            .map(|(r, s)| (vec![r], s))
            .unwrap();
        let model = "Intel(R) Xeon(R), 2 \"cores\"";
        let text = csv(&records, "2026-12-24 01:00 UTC", model, 2).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some(CSV_HEADER));
        let row = lines.next().unwrap();
        // The model's comma and quotes are quoted (RFC 4180), the plain fields are not.
        assert!(row.starts_with("sod,llf,paper,1,20,"), "{row}");
        assert!(row.ends_with(",exact_riemann,2026-12-24 01:00 UTC,\"Intel(R) Xeon(R), 2 \"\"cores\"\"\",2"), "{row}");
        let mut rd = csv::Reader::from_reader(text.as_bytes());
        let back: Vec<csv::StringRecord> = rd.records().collect::<std::result::Result<_, _>>().unwrap();
        assert_eq!(back.len(), 1);
        assert_eq!(back[0].len(), CSV_HEADER.split(',').count());
        assert_eq!(&back[0][CSV_HEADER.split(',').position(|h| h == "cpu_model").unwrap()], model);
    }

    #[test]
    fn contact_jumps() {
        // Sod: ρ*_L = 0.42632, ρ*_R = 0.26557 (Toro 2009, Table 4.3).
        assert!((contact_density_jump(SceneKind::Sod).unwrap() - (0.42632 - 0.26557) / 0.42632).abs() < 1e-4);
        // The symmetric 123 problem has a trivial contact.
        assert!(contact_density_jump(SceneKind::Sjogreen).unwrap() < 1e-12);
        assert_eq!(contact_density_jump(SceneKind::Charge), None);
    }

    #[test]
    fn median_of_repeats() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0]), 2.5);
        assert!(median(&mut []).is_nan());
    }

    #[test]
    fn bad_specs_name_the_field() {
        let bad = |f: &dyn Fn(&mut LadderSpec)| {
            let mut s = LadderSpec::default();
            f(&mut s);
            s.validate().unwrap_err().to_string()
        };
        assert!(bad(&|s| s.particles = vec![100, 1]).contains("particles"));
        assert!(bad(&|s| s.particles = vec![200, 100]).contains("strictly increasing"));
        assert!(bad(&|s| s.repeats = 0).contains("repeats"));
        assert!(bad(&|s| s.threads = 0).contains("threads"));
        assert!(bad(&|s| s.charge_reference.factor = 1).contains("2 <= factor <= 16"));
        assert!(bad(&|s| s.scenes.clear()).contains("scene"));
        assert!(LadderSpec::default().validate().is_ok());
    }
}
