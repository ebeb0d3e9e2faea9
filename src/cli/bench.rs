//! `sphblast bench`: the work-precision report.
//!
//! Runs the ladder of [`super::lab::work_precision`] (every benchmark scene × solver × mode ×
//! resolution), then optionally the hard cases and the largest-stable-CFL table, a thread
//! scaling check, reads the criterion pair-flux costs, and writes into the output directory:
//! `work_precision.csv` (one row per run), `work_precision.md` (the report),
//! `wp_<scene>.png` (L1(ρ) against CPU seconds) and `profile_<scene>.png` (profiles against the
//! reference at one resolution).

use super::CliError;
use super::args::{mode_parser, parse_count, scene_parser, solver_parser};
use super::lab::work_precision::{
    self as wp, ChargeReference, Headline, LadderResult, LadderSpec, Reach, RssMeasure, RunRecord, Variable, Variant,
};
use super::machine;
use super::plot::{LineStyle, LogLogSeries, Series, plot_loglog_styled, plot_profiles};
use clap::Args;
use sphblast::SolverError;
use sphblast::config::Mode;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{self, SceneKind};
use sphblast::simulation::Simulation;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Pair states per iteration of `benches/pair_flux.rs` (64 neighbour pairs and 4 initial
/// jumps), used when criterion did not record a throughput.
pub const PAIR_FLUX_STATES: u64 = 68;
/// An ε overshoot above this counts as a contact spike.
pub const SPIKE_THRESHOLD: f64 = 0.01;
/// A relative density jump across the exact contact below this makes the contact trivial.
pub const TRIVIAL_CONTACT_JUMP: f64 = 1e-6;
/// A relative conservation drift at or below this counts as round-off.
pub const ROUNDOFF_DRIFT: f64 = 1e-10;
/// Runs shorter than this (CPU seconds) are left out of throughput medians and CPU exponents
/// (timer resolution and start-up dominate them).
pub const MIN_TIMED_CPU: f64 = 0.02;
/// Thread scaling re-runs the most expensive finest-resolution run of at most this many CPU
/// seconds.
pub const SCALING_MAX_SECONDS: f64 = 30.0;

#[derive(Debug, Clone, Args)]
pub struct BenchArgs {
    /// Ladder of resolutions, strictly increasing [default: 100,200,400,800,1600,3200; with
    /// --quick 100,200,400].
    #[arg(long, value_name = "N,N,...", value_parser = parse_count, value_delimiter = ',', allow_hyphen_values = true)]
    pub particles: Vec<usize>,
    /// Only these scenes [default: sod, sjogreen, blast_left, blast_right, collision,
    /// woodward_colella, charge].
    #[arg(long, value_parser = scene_parser(), value_delimiter = ',')]
    pub scene: Vec<SceneKind>,
    /// Only these solvers [default: the paper's, llf,hll,exact, and at order 2 also hllc].
    /// Combinations that are not a valid scheme (hllc or order 2 with mode paper) are left out.
    #[arg(long, value_parser = solver_parser(), value_delimiter = ',')]
    pub solver: Vec<RiemannSolverKind>,
    /// Only these modes [default: both; order 2 runs mode corrected only].
    #[arg(long, value_parser = mode_parser(), value_delimiter = ',')]
    pub mode: Vec<Mode>,
    /// Orders of accuracy, each run with every solver and mode: 1 (the face form in mode
    /// corrected, the paper's pair form in mode paper), 2 (the face form; mode corrected only),
    /// or both (`--order 1,2`).
    #[arg(long, value_name = "1|2,...", value_delimiter = ',', default_values_t = [1u8])]
    pub order: Vec<u8>,
    /// Timed runs per point; the median wall and CPU time are reported [default: 3; with
    /// --quick 1]. Only runs shorter than --repeat-below are repeated.
    #[arg(long, value_name = "K", value_parser = parse_count, allow_hyphen_values = true)]
    pub repeats: Option<usize>,
    /// Repeat only runs whose first wall time is below this (seconds).
    #[arg(long, value_name = "SECONDS", default_value_t = LadderSpec::default().repeat_below_seconds, allow_hyphen_values = true)]
    pub repeat_below: f64,
    /// Threads of the pair loop (recorded with every run).
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = parse_count, allow_hyphen_values = true)]
    pub threads: usize,
    /// Directory of the report (created if missing). The committed report is regenerated
    /// with `--out-dir docs/benchmarks`; the default keeps a trial run out of the tracked files.
    #[arg(long, value_name = "DIR", default_value = "out/bench")]
    pub out_dir: PathBuf,
    /// A small ladder (100,200,400, one timed run) for a quick look.
    #[arg(long)]
    pub quick: bool,
    /// Also the hard cases (every hard-case scene × solver × mode at --hard-particles) and the
    /// largest-stable-CFL table.
    #[arg(long)]
    pub hard: bool,
    /// Resolutions of the hard cases (the CFL table uses the first).
    #[arg(long, value_name = "N,N", value_parser = parse_count, value_delimiter = ',', default_values_t = [200, 800], allow_hyphen_values = true)]
    pub hard_particles: Vec<usize>,
    /// Criterion output directory with the `cargo bench --bench pair_flux` results.
    #[arg(long, value_name = "DIR", default_value = "target/criterion")]
    pub pair_costs: PathBuf,
    /// The charge scene's reference: the exact solver in corrected mode at this multiple of
    /// the finest ladder resolution.
    #[arg(long, value_name = "K", default_value_t = ChargeReference::default().factor, value_parser = parse_count, allow_hyphen_values = true)]
    pub charge_reference_factor: usize,
    /// Resolution of the profile plots (the nearest ladder resolution is used).
    #[arg(long, value_name = "N", default_value_t = 400, value_parser = parse_count, allow_hyphen_values = true)]
    pub profile_particles: usize,
    /// Thread counts of the scaling check [default: 1 and the number of logical CPUs].
    #[arg(long, value_name = "N,N", value_parser = parse_count, value_delimiter = ',', allow_hyphen_values = true)]
    pub scaling_threads: Vec<usize>,
    /// Skip the thread scaling check.
    #[arg(long)]
    pub no_scaling: bool,
}

fn spec_from_args(a: &BenchArgs) -> Result<LadderSpec, CliError> {
    super::table::require_references(&a.scene, "bench", &[SceneKind::Charge])?;
    let particles = if !a.particles.is_empty() {
        a.particles.clone()
    } else if a.quick {
        wp::QUICK_LADDER.to_vec()
    } else {
        wp::DEFAULT_LADDER.to_vec()
    };
    for &o in &a.order {
        if !(o == 1 || o == 2) {
            return Err(SolverError::invalid("order", o as f64, "1 or 2 (a list: 1,2)").into());
        }
    }
    if let Some(w) = a.order.iter().enumerate().find(|(k, o)| a.order[..*k].contains(o)) {
        return Err(SolverError::invalid("order", *w.1 as f64, "each order once").into());
    }
    let modes = if a.mode.is_empty() { Mode::ALL.to_vec() } else { a.mode.clone() };
    let solvers = (!a.solver.is_empty()).then_some(a.solver.as_slice());
    let variants = LadderSpec::variants_for(&a.order, solvers, &modes);
    for &o in &a.order {
        if !variants.iter().any(|v| v.order == o) {
            return Err(SolverError::invalid(
                "order",
                o as f64,
                "an order with at least one valid solver and mode (order 2 and hllc need --mode corrected)",
            )
            .into());
        }
    }
    let max_order = a.order.iter().copied().max().unwrap_or(1);
    let spec = LadderSpec {
        scenes: if a.scene.is_empty() { scenes::BENCHMARK_SCENES.to_vec() } else { a.scene.clone() },
        variants,
        particles,
        repeats: a.repeats.unwrap_or(if a.quick { 1 } else { 3 }),
        repeat_below_seconds: a.repeat_below,
        threads: a.threads,
        charge_energy: super::lab::stability::BENCHMARK_CHARGE_ENERGY,
        charge_reference: ChargeReference { factor: a.charge_reference_factor, order: max_order, ..ChargeReference::default() },
        profile_particles: Some(a.profile_particles),
    };
    spec.validate()?;
    if a.hard {
        if a.hard_particles.is_empty() {
            return Err(SolverError::invalid("hard-particles", "(none)", "one or more resolutions").into());
        }
        for &n in &a.hard_particles {
            if !(2..=10_000_000).contains(&n) {
                return Err(SolverError::invalid("hard-particles", n, "2 <= particles <= 10000000").into());
            }
        }
    }
    for &t in &a.scaling_threads {
        if !(1..=wp::MAX_THREADS).contains(&t) {
            return Err(SolverError::invalid("scaling-threads", t, format!("1 <= threads <= {}", wp::MAX_THREADS)).into());
        }
    }
    Ok(spec)
}

// ---------------------------------------------------------------------------------------
// Number formatting.

const DASH: &str = "–";

fn e3(v: f64) -> String {
    if v.is_finite() { format!("{v:.3e}") } else { DASH.into() }
}

fn e2(v: f64) -> String {
    if v.is_finite() { format!("{v:.2e}") } else { DASH.into() }
}

fn pct(v: Option<f64>) -> String {
    v.filter(|v| v.is_finite()).map_or(DASH.into(), |v| format!("{:+.1} %", 100.0 * v))
}

fn opt2(v: Option<f64>) -> String {
    v.filter(|v| v.is_finite()).map_or(DASH.into(), |v| format!("{v:.2}"))
}

fn secs(v: f64) -> String {
    if !v.is_finite() {
        DASH.into()
    } else if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

fn md_escape(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

// ---------------------------------------------------------------------------------------
// Pair costs from criterion.

#[derive(Debug, Clone)]
struct PairCost {
    solver: RiemannSolverKind,
    /// Median time per iteration and its 95 % interval (ns).
    median_ns: f64,
    lower_ns: f64,
    upper_ns: f64,
    pairs: u64,
    pairs_from_criterion: bool,
    measured: Option<String>,
}

/// The criterion groups of `benches/pair_flux.rs`: name and what one iteration does.
const PAIR_GROUPS: [(&str, &str); 3] = [
    ("pair_flux", "the Riemann flux of synthetic pair states (neighbour-like jumps and the Sod, Toro 3, Toro 5 and 123 jumps)"),
    ("sph_pairs", "the Riemann flux of every interacting pair of real SPH states (Sod and Toro 3, N = 400, at their end times)"),
    (
        "pair_interaction",
        "one whole time step (load and EOS, neighbours and W', B, Riemann flux, scatter to both partners, time-step limits, \
         update) of a mid-run Sod state, N = 3200, one thread; per pair = step time / interacting pairs",
    ),
];

/// One criterion group: its name, what an iteration does, the cost per solver.
type GroupCosts = (&'static str, &'static str, Vec<PairCost>);

/// The costs of every group found: `pair_flux` must be there, the others are optional.
fn read_pair_costs(dir: &Path) -> Result<Vec<GroupCosts>, String> {
    let mut out = Vec::new();
    for (group, what) in PAIR_GROUPS {
        match read_group_costs(dir, group) {
            Ok(c) => out.push((group, what, c)),
            Err(e) if group == "pair_flux" => return Err(e),
            Err(_) => {}
        }
    }
    Ok(out)
}

fn read_group_costs(dir: &Path, group: &str) -> Result<Vec<PairCost>, String> {
    let mut out = Vec::new();
    for solver in RiemannSolverKind::ALL {
        let base = dir.join(group).join(solver.name()).join("new");
        let est_path = base.join("estimates.json");
        let text = std::fs::read_to_string(&est_path).map_err(|e| format!("{}: {e}", est_path.display()))?;
        let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", est_path.display()))?;
        let m = &v["median"];
        let num = |x: &serde_json::Value| x.as_f64().ok_or_else(|| format!("{}: no median estimate", est_path.display()));
        let median_ns = num(&m["point_estimate"])?;
        let lower_ns = num(&m["confidence_interval"]["lower_bound"])?;
        let upper_ns = num(&m["confidence_interval"]["upper_bound"])?;
        let throughput = std::fs::read_to_string(base.join("benchmark.json"))
            .ok()
            .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
            .and_then(|b| b["throughput"]["Elements"].as_u64());
        if throughput.is_none() && group != "pair_flux" {
            return Err(format!("{}: no pair count recorded", base.display()));
        }
        let measured = std::fs::metadata(&est_path)
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok())
            .map(|d| machine::utc_from_unix(d.as_secs()));
        out.push(PairCost {
            solver,
            median_ns,
            lower_ns,
            upper_ns,
            pairs: throughput.unwrap_or(PAIR_FLUX_STATES),
            pairs_from_criterion: throughput.is_some(),
            measured,
        });
    }
    Ok(out)
}

// ---------------------------------------------------------------------------------------
// Hard cases, CFL table, thread scaling.

/// One cell of the largest-stable-CFL table: scene, variant, result, seconds.
type CflCell = (SceneKind, Variant, Result<f64, String>, f64);
/// The exact solver's overshoot per N of one (scene, order, mode).
type ExactOvershoots = (SceneKind, u8, Mode, Vec<(usize, f64)>);

struct HardCases {
    particles: Vec<usize>,
    rows: Vec<(RunRecord, bool)>,
    cfl_particles: usize,
    cfl: Vec<CflCell>,
}

fn hard_cases(a: &BenchArgs, spec: &LadderSpec, ladder: &LadderResult) -> Result<HardCases, CliError> {
    let kinds: Vec<SceneKind> = scenes::HARD_CASES.iter().copied().filter(|k| a.scene.is_empty() || a.scene.contains(k)).collect();
    let mut rows = Vec::new();
    for &kind in &kinds {
        for &v in &spec.variants {
            for &n in &a.hard_particles {
                let reuse = ladder.records.iter().find(|r| r.scene == kind && r.variant() == v && r.particles == n);
                let (rec, reused) = match reuse {
                    Some(r) => (r.clone(), true),
                    None => {
                        let (r, _) = wp::run_single(kind, v, n, spec.threads, spec.charge_energy)?;
                        (r, false)
                    }
                };
                eprintln!("hard case {}: {}", rec.label(), rec.error.as_deref().unwrap_or("ok"));
                rows.push((rec, reused));
            }
        }
    }
    let n = a.hard_particles[0];
    let mut cfl = Vec::new();
    for &kind in &kinds {
        for &v in &spec.variants {
            let t = Instant::now();
            let r = super::lab::stability::largest_stable_cfl_with(kind, v.config(), n).map(|s| s.cfl).map_err(|e| e.to_string());
            let dt = t.elapsed().as_secs_f64();
            eprintln!("largest stable CFL {} {} N={n}: {r:?} ({dt:.1} s)", kind.name(), v.name());
            cfl.push((kind, v, r, dt));
        }
    }
    Ok(HardCases { particles: a.hard_particles.clone(), rows, cfl_particles: n, cfl })
}

struct Scaling {
    base: RunRecord,
    runs: Vec<(usize, RunRecord, bool)>,
}

fn thread_scaling(a: &BenchArgs, spec: &LadderSpec, ladder: &LadderResult) -> Result<Option<Scaling>, CliError> {
    if a.no_scaling {
        return Ok(None);
    }
    let finest = *spec.particles.last().expect("validated");
    let Some(base) = ladder
        .records
        .iter()
        // charge is scored against the ladder's refined run, which a single run does not have.
        .filter(|r| r.ok() && r.particles == finest && r.cpu_seconds <= SCALING_MAX_SECONDS && r.scene != SceneKind::Charge)
        .max_by(|x, y| x.cpu_seconds.total_cmp(&y.cpu_seconds))
    else {
        return Ok(None);
    };
    let mut threads = a.scaling_threads.clone();
    if threads.is_empty() {
        threads = vec![1, machine::logical_cpus()];
    }
    threads.dedup();
    let mut runs = Vec::new();
    let mut first: Option<Simulation> = None;
    for t in threads {
        let (r, sim) = wp::run_single(base.scene, base.variant(), base.particles, t, spec.charge_energy)?;
        // The same L1, steps and drifts as the ladder's run, and the same final state, bit for
        // bit, as the first thread count's run.
        let identical = r.l1.map(|l| l.bits()) == base.l1.map(|l| l.bits())
            && r.steps == base.steps
            && r.drift == base.drift
            && r.error == base.error
            && first.as_ref().is_none_or(|f| *f == sim);
        first.get_or_insert(sim);
        eprintln!("thread scaling {} threads={t}: wall {:.2} s, cpu {:.2} s", r.label(), r.wall_seconds, r.cpu_seconds);
        runs.push((t, r, identical));
    }
    Ok(Some(Scaling { base: base.clone(), runs }))
}

// ---------------------------------------------------------------------------------------
// Plots.

/// One colour per solver in every plot (the reference is red).
fn solver_color(s: RiemannSolverKind) -> (u8, u8, u8) {
    match s {
        RiemannSolverKind::Llf => (31, 119, 180),
        RiemannSolverKind::Hll => (44, 160, 44),
        RiemannSolverKind::Exact => (255, 127, 14),
        RiemannSolverKind::Hllc => (148, 103, 189),
    }
}

/// The grid anchor: a second-order grid code (clawpack 5.14 classic, Roe solver with entropy
/// fix, MC limiter, CFL 0.9) on the same problem with 400 cells: (CPU seconds, L1 ρ). The
/// times are the minima of 21 rounds of its time stepping on one core of this 2-core machine,
/// built with gfortran -O3, in the same speed state of the VM as the committed work-precision
/// report (the second run of docs/benchmarks/grid_anchor/results.md; that folder reproduces
/// the times and the errors).
fn grid_anchor_400(kind: SceneKind) -> Option<(f64, f64)> {
    match kind {
        SceneKind::Sod => Some((0.0058, 1.13e-3)),
        SceneKind::BlastLeft => Some((0.0064, 2.75e-2)),
        SceneKind::BlastRight => Some((0.0062, 2.77e-2)),
        SceneKind::Collision => Some((0.0093, 0.114)),
        SceneKind::WoodwardColella => Some((0.0164, 0.098)),
        _ => None,
    }
}

/// The line style of a variant in the work-precision plots: order 2 solid, order 1 dashed
/// (mode corrected) or dotted (mode paper).
fn variant_style(v: Variant) -> LineStyle {
    match (v.order, v.mode) {
        (2, _) => LineStyle::Solid,
        (_, Mode::Corrected) => LineStyle::Dashed,
        _ => LineStyle::Dotted,
    }
}

fn write_plots(dir: &Path, ladder: &LadderResult) -> Result<Vec<String>, CliError> {
    let spec = &ladder.spec;
    let mut written = Vec::new();
    for &kind in &spec.scenes {
        let mut series = Vec::new();
        for &v in &spec.variants {
            let points: Vec<(f64, f64)> = ladder.series(kind, v).iter().filter_map(|r| r.l1.map(|l| (r.cpu_seconds, l.rho))).collect();
            series.push(LogLogSeries { label: v.name(), points, color: Some(solver_color(v.solver)), style: variant_style(v) });
        }
        // The anchor's mark where its CPU time is known.
        if let Some((time, l1)) = grid_anchor_400(kind).filter(|a| a.0.is_finite()) {
            series.push(LogLogSeries {
                label: "grid code, 400 cells".into(),
                points: vec![(time, l1)],
                color: Some((0, 0, 0)),
                style: LineStyle::Solid,
            });
        }
        if series.iter().any(|s| !s.points.is_empty()) {
            let what = if kind == SceneKind::Charge { "self-convergence L1(ρ)" } else { "L1(ρ)" };
            let path = dir.join(format!("wp_{}.png", kind.name()));
            plot_loglog_styled(&path, &format!("{}: {what} against CPU time", kind.name()), "CPU seconds", what, &series)?;
            written.push(path.file_name().unwrap().to_string_lossy().into_owned());
        }
        let profiles: Vec<&wp::Profile> = ladder.profiles.iter().filter(|p| p.scene == kind).collect();
        if let Some(first) = profiles.first() {
            let mut s = Vec::new();
            if !first.reference_x.is_empty() {
                let label = match kind {
                    SceneKind::Charge => {
                        let cr = spec.charge_reference;
                        format!(
                            "reference: SPH {} {} order {} N = {}",
                            cr.solver.name(),
                            cr.mode.name(),
                            cr.order,
                            spec.particles.last().unwrap() * cr.factor
                        )
                    }
                    SceneKind::WoodwardColella => "reference (fine-grid MUSCL-Hancock)".into(),
                    _ => "exact solution".into(),
                };
                s.push(Series::line(label, first.reference_x.clone(), first.reference_y.clone()).with_color((214, 39, 40)));
            }
            for p in &profiles {
                s.push(Series::points(format!("SPH {}", p.solver.name()), p.x.clone(), p.y.clone()).with_color(solver_color(p.solver)));
            }
            let path = dir.join(format!("profile_{}.png", kind.name()));
            let title =
                format!("{}: order {}, {} mode, N = {}, t = {}", kind.name(), first.order, first.mode.name(), first.particles, first.time);
            plot_profiles(&path, &title, &s)?;
            written.push(path.file_name().unwrap().to_string_lossy().into_owned());
        }
    }
    Ok(written)
}

// ---------------------------------------------------------------------------------------
// The report.

struct Context<'a> {
    command: String,
    date: String,
    machine: String,
    load_start: Option<String>,
    load_end: Option<String>,
    ladder: &'a LadderResult,
    costs: Result<Vec<GroupCosts>, String>,
    pair_dir: &'a Path,
    /// How the report links to the other reports of docs/benchmarks ([`doc_links`]).
    links: Option<&'static str>,
    hard: Option<HardCases>,
    scaling: Option<Scaling>,
    total_seconds: f64,
    plots: Vec<String>,
}

fn reach_cell(r: &Reach) -> String {
    match *r {
        Reach::AtCoarsest { particles, cpu_seconds } => format!("≤ {particles:.0} (≤ {} s)", secs(cpu_seconds)),
        Reach::Interpolated { particles, cpu_seconds } => format!("{particles:.0} ({} s)", secs(cpu_seconds)),
        Reach::NotReached { best } => format!("not reached (best {})", e2(best)),
    }
}

fn reach_cpu(r: &Reach) -> Option<f64> {
    match *r {
        Reach::AtCoarsest { cpu_seconds, .. } | Reach::Interpolated { cpu_seconds, .. } => Some(cpu_seconds).filter(|c| c.is_finite()),
        Reach::NotReached { .. } => None,
    }
}

/// The anchor table: per scene with a grid anchor, each variant's CPU time to
/// reach the anchor's 400-cell L1(ρ) and its ratio to the anchor's CPU time.
fn anchor_section(md: &mut String, c: &Context) {
    let spec = &c.ladder.spec;
    let solvers = spec.solvers();
    let scenes: Vec<(SceneKind, (f64, f64))> = spec.scenes.iter().filter_map(|&k| grid_anchor_400(k).map(|a| (k, a))).collect();
    if scenes.is_empty() {
        return;
    }
    md.push_str(
        "## Headline: CPU time to reach the grid code's 400-cell error

",
    );
    md.push_str(&format!(
        "The anchor: a second-order grid code (clawpack 5.14 classic, Roe solver, MC limiter, CFL 0.9) on the same problem \
         with 400 cells, one core of this 2-core machine: the minimum of 21 rounds of its time stepping, gfortran -O3, \
         timed in the VM's fast speed state (2026-12-24 14:39 UTC, the second run of \
         {}; {} reproduces it). This VM \
         drifts between speed states by up to 1.6x: compare a report with the anchor only if both ran in the same state \
         (the load and the whole command's time below tell). Each cell: the particles N and the CPU seconds that variant needs \
         to reach the anchor's L1(ρ) (interpolated log-log between the two ladder points that bracket it; \"≤\": already \
         at the coarsest resolution; no extrapolation), and **×r**, that CPU time over the anchor's (the goal is r ≤ 2). \
         \"not reached\": the best L1(ρ) over the ladder.\n\n",
        doc_link(c.links, "grid_anchor/results.md", "grid_anchor/results.md"),
        doc_link(c.links, "grid_anchor/README.md", "grid_anchor/"),
    ));
    md.push_str("| scene | anchor L1(ρ) | anchor CPU s | order | mode |");
    for &s in &solvers {
        let _ = write!(md, " {} |", s.name());
    }
    md.push_str(" cheapest (× anchor) |\n|---|---:|---:|---:|---|");
    for _ in &solvers {
        md.push_str("---:|");
    }
    md.push_str("---|\n");
    for (kind, (time, l1)) in scenes {
        for (order, mode) in spec.groups() {
            // Four decimals: the anchor's times are a few milliseconds (sod 0.0058 s).
            let anchor_time = if time.is_finite() { format!("{time:.4}") } else { DASH.into() };
            let _ = write!(md, "| {} | {} | {anchor_time} | {order} | {} |", kind.name(), e2(l1), mode.name());
            let mut best: Option<(RiemannSolverKind, f64)> = None;
            for &s in &solvers {
                let Some(v) = spec.variant(s, order, mode) else {
                    md.push_str(" · |");
                    continue;
                };
                let r = wp::reach(&c.ladder.series(kind, v), l1);
                let ratio = reach_cpu(&r).map(|cpu| cpu / time);
                match ratio {
                    Some(x) if x.is_finite() => {
                        let _ = write!(md, " {} **×{}** |", reach_cell(&r), ratio_text(x));
                    }
                    _ => {
                        let _ = write!(md, " {} |", reach_cell(&r));
                    }
                }
                if let Some(cpu) = reach_cpu(&r)
                    && best.is_none_or(|b| cpu < b.1)
                {
                    best = Some((s, cpu));
                }
            }
            let _ = writeln!(
                md,
                " {} |",
                best.map_or(DASH.into(), |b| if time.is_finite() {
                    format!("{} (×{})", b.0.name(), ratio_text(b.1 / time))
                } else {
                    b.0.name().to_string()
                })
            );
        }
    }
    md.push_str("\n(\"·\": that solver does not run in this mode and order.)\n\n");
}

fn ratio_text(x: f64) -> String {
    if x >= 10.0 { format!("{x:.0}") } else { format!("{x:.1}") }
}

fn headline_section(md: &mut String, c: &Context, heads: &[((u8, Mode), Headline)]) {
    let spec = &c.ladder.spec;
    let solvers = spec.solvers();
    md.push_str("## Cost to reach a given accuracy\n\n");
    md.push_str(
        "Per scene, order and mode the target L1(ρ) is the smallest round value (a multiple of 0.5·10^k) at or above the best \
         error over the ladder of the least accurate solver, so every solver reaches it within the ladder. Each cell: the \
         particles N and the CPU seconds that solver needs to reach it, interpolated log-log between the two ladder points \
         that bracket it (\"≤\": already at the coarsest resolution; no extrapolation; \"·\": not run in this mode and order).\n\n",
    );
    md.push_str("| scene | order | mode | target L1(ρ) | set by |");
    for &s in &solvers {
        let _ = write!(md, " {}: N (CPU s) |", s.name());
    }
    md.push_str(" cheapest |\n|---|---:|---|---:|---|");
    for _ in &solvers {
        md.push_str("---:|");
    }
    md.push_str("---|\n");
    for ((order, m), h) in heads {
        let _ = write!(md, "| {} | {order} | {} | {} | {} |", h.scene.name(), m.name(), e2(h.target), h.set_by.solver.name());
        for &s in &solvers {
            match h.entries.iter().find(|(v, _)| v.solver == s) {
                Some((_, r)) => {
                    let _ = write!(md, " {} |", reach_cell(r));
                }
                None => md.push_str(" · |"),
            }
        }
        let best = h.entries.iter().filter_map(|(v, r)| reach_cpu(r).map(|c| (v.solver, c))).min_by(|x, y| x.1.total_cmp(&y.1));
        let _ = writeln!(md, " {} |", best.map_or(DASH.into(), |b| b.0.name().to_string()));
    }
    md.push('\n');
}

fn orders_section(md: &mut String, c: &Context) {
    let spec = &c.ladder.spec;
    md.push_str("## Observed convergence orders\n\n");
    let _ = writeln!(
        md,
        "q = −slope of the least-squares line through (ln N, ln L1) over the ladder N = {}; \"last\": the order of the last \
         doubling, log₂(L1(N/2)/L1(N)). charge: self-convergence against the refined run.\n",
        spec.particles.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", ")
    );
    md.push_str(
        "| scene | solver | mode | order | q ρ | last ρ | q u | q p | q ε | last ε |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for &kind in &spec.scenes {
        for &v in &spec.variants {
            let ser = c.ladder.series(kind, v);
            if ser.iter().all(|r| r.l1.is_none()) {
                continue;
            }
            let o = |x| wp::series_order(&ser, x);
            let (rho, eps) = (o(Variable::Rho), o(Variable::Eps));
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                kind.name(),
                v.solver.name(),
                v.mode.name(),
                v.order,
                opt2(rho.least_squares),
                opt2(rho.last_doubling),
                opt2(o(Variable::U).least_squares),
                opt2(o(Variable::P).least_squares),
                opt2(eps.least_squares),
                opt2(eps.last_doubling)
            );
        }
    }
    md.push('\n');
}

/// Total CPU / total particle-steps of a series' timed runs (None if nothing was timed).
fn cpu_per_particle_step(ser: &[&RunRecord]) -> Option<f64> {
    let (cpu, ps) =
        ser.iter().filter(|r| r.cpu_seconds.is_finite()).fold((0.0, 0.0), |a, r| (a.0 + r.cpu_seconds, a.1 + r.particle_steps()));
    (ps > 0.0 && cpu > 0.0).then(|| 1e9 * cpu / ps)
}

fn claims_section(md: &mut String, c: &Context) {
    let spec = &c.ladder.spec;
    let recs = &c.ladder.records;
    md.push_str("## The paper's claims against our figures\n\n");

    // 1. LLF cheapest.
    md.push_str("### 1. LLF is the cheapest solver\n\n");
    md.push_str(
        "CPU nanoseconds per particle-step (total CPU seconds / total active-particle × steps over the ladder; the pair \
         loop dominates it, but the per-particle update and pair search are the same for every solver):\n\n",
    );
    let solvers = spec.solvers();
    md.push_str("| scene | order | mode |");
    for &s in &solvers {
        let _ = write!(md, " {} |", s.name());
    }
    md.push_str(" cheapest |\n|---|---:|---|");
    for _ in &solvers {
        md.push_str("---:|");
    }
    md.push_str("---|\n");
    let (mut llf_wins, mut total) = (0, 0);
    for &kind in &spec.scenes {
        for (order, m) in spec.groups() {
            let costs: Vec<(RiemannSolverKind, Option<f64>)> = solvers
                .iter()
                .map(|&s| (s, spec.variant(s, order, m).and_then(|v| cpu_per_particle_step(&c.ladder.series(kind, v)))))
                .collect();
            let cheapest = costs.iter().filter_map(|(s, v)| v.map(|v| (s, v))).min_by(|a, b| a.1.total_cmp(&b.1));
            let _ = write!(md, "| {} | {order} | {} |", kind.name(), m.name());
            for (_, v) in &costs {
                let _ = write!(md, " {} |", v.map_or(DASH.into(), |v| format!("{v:.0}")));
            }
            let _ = writeln!(md, " {} |", cheapest.map_or(DASH.into(), |c| c.0.name().to_string()));
            if let Some(ch) = cheapest {
                total += 1;
                llf_wins += (*ch.0 == RiemannSolverKind::Llf) as usize;
            }
        }
    }
    let _ = writeln!(
        md,
        "\n**Verdict:** LLF is the cheapest per particle-step in {llf_wins} of {total} (scene, order, mode) series{}. \
         Per pair flux alone see [Cost of one pair interaction](#cost-of-one-pair-interaction). The cheapest way to reach \
         a given accuracy is a different question: see the headline table (a more accurate solver can need fewer particles).\n",
        if solvers.contains(&RiemannSolverKind::Llf) { "" } else { " (LLF was not run)" }
    );

    // 2. Contact spikes.
    md.push_str("### 2. HLL and LLF are free of contact spikes, the exact solver is not\n\n");
    let _ = writeln!(
        md,
        "ε overshoot at the contact, max ε_i / max(ε*_L, ε*_R) − 1 within half the distance to the nearer other wave \
         (≤ 0: smeared but monotone; a spike is an overshoot above {:.0} %), for every scene with an exact Riemann reference \
         and every N:\n",
        100.0 * SPIKE_THRESHOLD
    );
    md.push_str("| scene | order | mode | N |");
    for &s in &solvers {
        let _ = write!(md, " {} |", s.name());
    }
    md.push_str("\n|---|---:|---|---:|");
    for _ in &solvers {
        md.push_str("---:|");
    }
    md.push('\n');
    let mut worst_dissipative: Option<(f64, &RunRecord)> = None;
    let mut exact_rows: Vec<ExactOvershoots> = Vec::new();
    let mut trivial_scenes = Vec::new();
    for &kind in &spec.scenes {
        let trivial = wp::contact_density_jump(kind).is_some_and(|j| j < TRIVIAL_CONTACT_JUMP);
        if trivial && recs.iter().any(|r| r.scene == kind && r.eps_overshoot.is_some()) {
            trivial_scenes.push(kind.name());
        }
        for (order, m) in spec.groups() {
            if !recs.iter().any(|r| r.scene == kind && r.mode == m && r.order == order && r.eps_overshoot.is_some()) {
                continue;
            }
            let mut ex = Vec::new();
            for &n in &spec.particles {
                let label = if trivial { format!("{} ¹", kind.name()) } else { kind.name().to_string() };
                let _ = write!(md, "| {label} | {order} | {} | {n} |", m.name());
                for &s in &solvers {
                    let r = recs
                        .iter()
                        .find(|r| r.scene == kind && r.mode == m && r.order == order && r.solver == s && r.particles == n && r.ok());
                    let o = r.and_then(|r| r.eps_overshoot);
                    let cell = pct(o);
                    let bold = o.is_some_and(|o| o > SPIKE_THRESHOLD);
                    let _ = write!(md, " {} |", if bold { format!("**{cell}**") } else { cell });
                    if let (Some(o), Some(r), false) = (o, r, trivial) {
                        // The claim is about the paper's dissipative solvers; hllc keeps
                        // contacts like the exact solver and is in neither group.
                        if s == RiemannSolverKind::Exact {
                            ex.push((n, o));
                        } else if matches!(s, RiemannSolverKind::Llf | RiemannSolverKind::Hll) && worst_dissipative.is_none_or(|w| o > w.0)
                        {
                            worst_dissipative = Some((o, r));
                        }
                    }
                }
                md.push('\n');
            }
            if !trivial {
                exact_rows.push((kind, order, m, ex));
            }
        }
    }
    if !trivial_scenes.is_empty() {
        let _ = writeln!(
            md,
            "\n¹ {}: a trivial contact (ρ*_L = ρ*_R, the symmetric 123 problem; \"–\" where no particle lies near it): the ε \
             excess there sits in the near-vacuum centre where every solver overshoots, not at a material contact; it is \
             left out of the verdicts.",
            trivial_scenes.join(", ")
        );
    }
    match worst_dissipative {
        Some((o, r)) => {
            let _ = writeln!(
                md,
                "\n**Verdict:** the largest overshoot of LLF/HLL is {} ({}): {}.\n",
                pct(Some(o)),
                r.label(),
                if o <= SPIKE_THRESHOLD {
                    "free of contact spikes at every N, as the paper says"
                } else {
                    "a spike: the claim does not hold here"
                }
            );
        }
        None => md.push_str("\n**Verdict:** no LLF/HLL run with a contact to check.\n\n"),
    }

    // 3. Exact spikes persist.
    md.push_str("### 3. The exact solver's spikes persist under refinement\n\n");
    if exact_rows.iter().all(|r| r.3.len() < 2) {
        md.push_str("Not checked: fewer than two exact-solver resolutions with a contact.\n\n");
    } else {
        md.push_str(
            "| scene | order | mode | overshoot at the coarsest N | at the finest N | finest / coarsest | persists |\n\
             |---|---:|---|---:|---:|---:|---|\n",
        );
        let (mut persists, mut checked) = (0, 0);
        for (kind, order, m, ex) in &exact_rows {
            if ex.len() < 2 {
                continue;
            }
            let (a, b) = (ex[0], ex[ex.len() - 1]);
            let ratio = b.1 / a.1;
            let yes = b.1 > SPIKE_THRESHOLD && ratio >= 0.5;
            checked += 1;
            persists += yes as usize;
            let _ = writeln!(
                md,
                "| {} | {order} | {} | {} (N = {}) | {} (N = {}) | {} | {} |",
                kind.name(),
                m.name(),
                pct(Some(a.1)),
                a.0,
                pct(Some(b.1)),
                b.0,
                opt2(Some(ratio)),
                if yes { "yes" } else { "no" }
            );
        }
        let _ = writeln!(
            md,
            "\n**Verdict:** the exact solver's spike persists (above {:.0} % at the finest N and at least half its height at \
             the coarsest) in {persists} of {checked} (scene, order, mode) series.\n",
            100.0 * SPIKE_THRESHOLD
        );
    }

    // 4. Conservation.
    md.push_str("### 4. Conservation to round-off\n\n");
    let w = wp::worst_drifts(recs);
    md.push_str("Largest relative drift over every successful run (after booking boundary work and deposited energy, `Simulation::drift`):\n\n| quantity | worst drift | run |\n|---|---:|---|\n");
    for (k, q) in ["mass", "momentum", "total energy"].iter().enumerate() {
        let _ = writeln!(md, "| {q} | {} | {} |", e2(w[k].0), w[k].1.map_or(DASH.into(), |r| r.label()));
    }
    let worst = w.iter().map(|x| x.0).fold(0.0, f64::max);
    let _ = writeln!(
        md,
        "\n**Verdict:** worst drift {}: {} (threshold {ROUNDOFF_DRIFT:.0e}).\n",
        e2(worst),
        if worst <= ROUNDOFF_DRIFT { "conserved to round-off" } else { "NOT at round-off" }
    );
}

fn pair_cost_section(md: &mut String, c: &Context) {
    md.push_str("## Cost of one pair interaction\n\n");
    match &c.costs {
        Ok(groups) => {
            let _ = writeln!(
                md,
                "From `cargo bench --bench pair_flux` (criterion; `benches/pair_flux.rs`); per pair = median / pairs per \
                 iteration{}. Measured {}.\n",
                if groups[0].2[0].pairs_from_criterion { " (criterion's recorded throughput)" } else { " (the bench's state count)" },
                groups[0].2[0].measured.as_deref().unwrap_or("at an unknown date")
            );
            for (group, what, costs) in groups {
                let llf = costs.iter().find(|p| p.solver == RiemannSolverKind::Llf).map(|p| p.median_ns / p.pairs as f64);
                let _ = writeln!(md, "`{group}`: {what}; {} pairs per iteration.\n", costs[0].pairs);
                md.push_str("| solver | median per iteration | 95 % interval | per pair | vs LLF |\n|---|---:|---:|---:|---:|\n");
                for p in costs {
                    let per = p.median_ns / p.pairs as f64;
                    let _ = writeln!(
                        md,
                        "| {} | {:.1} ns | {:.1} – {:.1} ns | {:.1} ns | {} |",
                        p.solver.name(),
                        p.median_ns,
                        p.lower_ns,
                        p.upper_ns,
                        per,
                        llf.map_or(DASH.into(), |l| format!("{:.1}", per / l))
                    );
                }
                md.push('\n');
            }
        }
        Err(e) => {
            let _ = writeln!(
                md,
                "Not measured: no criterion results in `{}` ({}). Run `cargo bench --bench pair_flux` before `sphblast bench` \
                 (or pass `--pair-costs DIR`).\n",
                c.pair_dir.display(),
                md_escape(e)
            );
        }
    }
}

fn throughput_section(md: &mut String, c: &Context) {
    let spec = &c.ladder.spec;
    let recs = &c.ladder.records;
    md.push_str("## Throughput and scaling\n\n");
    let _ = writeln!(
        md,
        "Throughput = active particles × steps / wall second, median over the runs with at least {MIN_TIMED_CPU} CPU s, \
         {} thread{} (`--threads`).\n",
        spec.threads,
        if spec.threads == 1 { "" } else { "s" }
    );
    md.push_str(
        "| solver | mode | order | median particle-steps/s | min | max | median CPU ns per particle-step |\n\
         |---|---|---:|---:|---:|---:|---:|\n",
    );
    for &x in &spec.variants {
        let timed = || recs.iter().filter(|r| r.ok() && r.variant() == x && r.cpu_seconds >= MIN_TIMED_CPU);
        let mut v: Vec<f64> = timed().map(|r| r.particle_steps_per_second()).collect();
        let mut ns: Vec<f64> = timed().map(|r| r.cpu_ns_per_particle_step()).collect();
        if v.is_empty() {
            continue;
        }
        v.sort_by(f64::total_cmp);
        ns.sort_by(f64::total_cmp);
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {:.0} |",
            x.solver.name(),
            x.mode.name(),
            x.order,
            e2(v[v.len() / 2]),
            e2(v[0]),
            e2(v[v.len() - 1]),
            ns[ns.len() / 2]
        );
    }
    md.push_str(
        "\nGrowth of the CPU time with resolution: the exponent k of CPU ∝ N^k (least squares over the timed runs). \
         Particles ∝ N and steps ∝ N (CFL), so k ≈ 2 means a constant cost per particle-step.\n\n",
    );
    md.push_str("| scene |");
    for &v in &spec.variants {
        let _ = write!(md, " {} |", v.name());
    }
    md.push_str("\n|---|");
    for _ in &spec.variants {
        md.push_str("---:|");
    }
    md.push('\n');
    for &kind in &spec.scenes {
        let _ = write!(md, "| {} |", kind.name());
        for &v in &spec.variants {
            let pts: Vec<(f64, f64)> = c
                .ladder
                .series(kind, v)
                .iter()
                .filter(|r| r.cpu_seconds >= MIN_TIMED_CPU)
                .map(|r| (r.particles as f64, 1.0 / r.cpu_seconds))
                .collect();
            let _ = write!(md, " {} |", opt2(wp::convergence_order(&pts).least_squares));
        }
        md.push('\n');
    }
    md.push('\n');
    let rss = recs.iter().filter_map(|r| r.peak_rss_kib.map(|k| (k, r))).max_by_key(|x| x.0);
    if let Some((k, r)) = rss {
        let _ = writeln!(
            md,
            "Peak resident set size: {:.1} MiB at most ({}; {}).\n",
            k as f64 / 1024.0,
            r.label(),
            match c.ladder.rss {
                RssMeasure::PerRun => "the high-water mark was reset before each run",
                RssMeasure::ProcessPeak => "the process's peak so far: it includes earlier runs",
                RssMeasure::Unavailable => "not measurable here",
            }
        );
    }
    match &c.scaling {
        Some(sc) => {
            let _ = writeln!(
                md,
                "Thread scaling: the most expensive finest-resolution run of the ladder of at most {SCALING_MAX_SECONDS} CPU \
                 seconds ({}), re-run with each thread count, one timed run each (the machine's other load is not \
                 controlled: compare the cores busy with the thread count):\n",
                sc.base.label()
            );
            md.push_str(
                "| threads | wall s | CPU s | cores busy (CPU / wall) | speed-up (wall) | results identical to the ladder run |\n\
                 |---:|---:|---:|---:|---:|---|\n",
            );
            let w0 = sc.runs.first().map(|r| r.1.wall_seconds).unwrap_or(f64::NAN);
            for (t, r, same) in &sc.runs {
                let _ = writeln!(
                    md,
                    "| {t} | {} | {} | {:.2} | {:.2} | {} |",
                    secs(r.wall_seconds),
                    secs(r.cpu_seconds),
                    r.cpu_seconds / r.wall_seconds,
                    w0 / r.wall_seconds,
                    if *same { "yes (bitwise L1, steps, drifts; final state bitwise equal across thread counts)" } else { "NO" }
                );
            }
            md.push('\n');
        }
        None => md.push_str("Thread scaling: not run.\n\n"),
    }
    let _ = write!(
        md,
        "The fast pair loop's throughput and thread-scaling targets (one core on `sod` at N = 3200, two threads \
         at 3200 particles or more, memory per particle) are measured apart from this ladder, best of repeated \
         runs and step by step with one- and two-thread copies in lockstep: \
         {} (`scripts/throughput.py`); the pair-flux costs in {}.\n\n",
        doc_link(c.links, "throughput.md", "throughput.md"),
        doc_link(c.links, "pair_flux.md", "pair_flux.md"),
    );
}

/// How a report written to `out_dir` links to the other reports of docs/benchmarks: relative
/// links from docs/benchmarks itself (`""`) or from a folder in it (`"../"`), else `None`
/// (the reports are named by their path, not linked).
fn doc_links(out_dir: &Path) -> Option<&'static str> {
    if out_dir.ends_with("docs/benchmarks") {
        Some("")
    } else if out_dir.parent().is_some_and(|p| p.ends_with("docs/benchmarks")) {
        Some("../")
    } else {
        None
    }
}

/// A link to the report `path` of docs/benchmarks, shown as `text` ([`doc_links`]).
fn doc_link(links: Option<&str>, path: &str, text: &str) -> String {
    match links {
        Some(prefix) => format!("[{text}]({prefix}{path})"),
        None => format!("docs/benchmarks/{path}"),
    }
}

fn scene_sections(md: &mut String, c: &Context) {
    let spec = &c.ladder.spec;
    md.push_str("## Per scene\n\n");
    for &kind in &spec.scenes {
        let _ = writeln!(md, "### {}\n\n{}\n", kind.name(), kind.description());
        if kind == SceneKind::Charge {
            match &c.ladder.charge_reference_run {
                Some(r) => {
                    let _ = writeln!(
                        md,
                        "No exact solution: the L1 figures are **self-convergence errors** against a refined SPH run ({} solver, \
                         {} mode, order {}, N = {} = {}× the finest ladder resolution, {} particles, {} steps, {} CPU s{}), interpolated \
                         linearly between its particles. Charge energy {} J/m². The reference shares the exact solver's own \
                         structure (sharp contact, its spike), which favours the exact solver in these figures.\n",
                        r.solver.name(),
                        r.mode.name(),
                        r.order,
                        r.particles,
                        spec.charge_reference.factor,
                        r.particle_count,
                        r.steps,
                        secs(r.cpu_seconds),
                        r.error.as_ref().map_or(String::new(), |e| format!("; FAILED: {}", md_escape(e))),
                        spec.charge_energy
                    );
                }
                None => md.push_str("No reference run.\n\n"),
            }
        }
        for f in [format!("wp_{}.png", kind.name()), format!("profile_{}.png", kind.name())] {
            if c.plots.contains(&f) {
                let _ = write!(md, "![{f}]({f}) ");
            }
        }
        md.push_str("\n\n");
        md.push_str("| solver | mode | order | N | particles | steps | L1 ρ | L1 u | L1 p | L1 ε | ε overshoot | CPU s | wall s | particle-steps/s | clipped pairs | p floors | outcome |\n");
        md.push_str("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
        for r in c.ladder.records.iter().filter(|r| r.scene == kind) {
            let l = |v: Variable| r.l1.map_or(DASH.into(), |l| e3(v.of(&l)));
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                r.solver.name(),
                r.mode.name(),
                r.order,
                r.particles,
                r.particle_count,
                r.steps,
                l(Variable::Rho),
                l(Variable::U),
                l(Variable::P),
                l(Variable::Eps),
                pct(r.eps_overshoot),
                secs(r.cpu_seconds),
                secs(r.wall_seconds),
                e2(r.particle_steps_per_second()),
                r.clipped_pairs,
                r.pressure_floors,
                r.error.as_ref().map_or("ok".into(), |e| md_escape(e))
            );
        }
        md.push('\n');
    }
}

fn hard_section(md: &mut String, h: &HardCases) {
    md.push_str("## Hard cases\n\n");
    let _ = writeln!(
        md,
        "Every hard-case scene with every solver and mode at N = {}: it must reach its end time with ρ > 0, p ≥ 0 and \
         finite values, or stop with a clear error. \"physical\": min ρ > 0, min p ≥ 0 and every value finite in the final \
         (or last) state. Runs that are also ladder points are taken from the ladder.\n",
        h.particles.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(" and ")
    );
    md.push_str("| scene | solver | mode | order | N | outcome | physical | min ρ | min p | L1 ρ | L1 u | L1 p | L1 ε | steps | clipped pairs | p floors |\n");
    md.push_str("|---|---|---|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    let mut bad = 0;
    for (r, _) in &h.rows {
        let l = |v: Variable| r.l1.map_or(DASH.into(), |l| e3(v.of(&l)));
        let physical = r.physical();
        if r.ok() && !physical {
            bad += 1;
        }
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.scene.name(),
            r.solver.name(),
            r.mode.name(),
            r.order,
            r.particles,
            r.error.as_ref().map_or("ok".into(), |e| format!("error: {}", md_escape(e))),
            if physical { "yes" } else { "**no**" },
            e3(r.min_rho),
            e3(r.min_p),
            l(Variable::Rho),
            l(Variable::U),
            l(Variable::P),
            l(Variable::Eps),
            r.steps,
            r.clipped_pairs,
            r.pressure_floors
        );
    }
    let errors = h.rows.iter().filter(|r| !r.0.ok()).count();
    let _ = writeln!(
        md,
        "\n{} of {} runs reached their end time; {} stopped with an error; {} finished with a non-physical state.\n",
        h.rows.len() - errors,
        h.rows.len(),
        errors,
        bad
    );
    let _ = writeln!(
        md,
        "### Largest stable CFL number\n\n`largest_stable_cfl_with(scene, config, {})` (src/cli/lab/stability.rs); a cell shows \
         the value or the error the function returned, and the seconds the call took.\n",
        h.cfl_particles
    );
    md.push_str("| scene | solver | mode | order | largest stable CFL | s |\n|---|---|---|---:|---|---:|\n");
    for (k, v, r, t) in &h.cfl {
        let cell = match r {
            Ok(x) => format!("{x:.3}"),
            Err(e) => md_escape(e),
        };
        let _ = writeln!(md, "| {} | {} | {} | {} | {cell} | {} |", k.name(), v.solver.name(), v.mode.name(), v.order, secs(*t));
    }
    md.push('\n');
}

fn report(c: &Context) -> String {
    let spec = &c.ladder.spec;
    let mut md = String::new();
    md.push_str("# Work-precision report\n\n");
    let _ = writeln!(
        md,
        "Generated by `{}` on {}, {} ({} build). Load average at the start {} and at the end {} (this machine may be \
         shared). The whole command took {} s.\n",
        c.command,
        c.date,
        c.machine,
        machine::build_profile(),
        c.load_start.as_deref().unwrap_or(DASH),
        c.load_end.as_deref().unwrap_or(DASH),
        secs(c.total_seconds)
    );
    let _ = writeln!(
        md,
        "Every scene ({}) with {} at N = {} particles per unit length (per metre for charge), {} thread{} of the pair \
         loop, each scene in its default particle layout (sod: geometric). Mode corrected runs the face form (order 1: \
         piecewise-constant face states; order 2: limited reconstruction, {} limiter), mode paper the paper's pair form \
         (order 1). Times \
         are of the time integration only (scene set-up and scoring excluded): wall seconds and process CPU seconds, {}. \
         The plots draw a colour per solver, order 2 solid, order 1 dashed (mode corrected) or dotted (mode paper), and a \
         black mark where a second-order grid code (clawpack classic, Roe, MC, CFL 0.9, 400 cells, one core of this \
         2-core machine) stands. All data: [work_precision.csv](work_precision.csv).\n",
        spec.scenes.iter().map(|k| k.name()).collect::<Vec<_>>().join(", "),
        spec.orders()
            .iter()
            .map(|&o| {
                let sv: Vec<String> =
                    spec.variants.iter().filter(|v| v.order == o).map(|v| format!("{} {}", v.solver.name(), v.mode.name())).collect();
                format!("at order {o} {}", sv.join(", "))
            })
            .collect::<Vec<_>>()
            .join("; "),
        spec.particles.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
        spec.threads,
        if spec.threads == 1 { "" } else { "s" },
        sphblast::config::SchemeConfig::default().limiter.name(),
        if spec.repeats == 1 {
            "one timed run per point".to_string()
        } else {
            format!(
                "the median of {} timed runs for the points whose first run took less than {} s, one run for the longer ones",
                spec.repeats, spec.repeat_below_seconds
            )
        }
    );
    md.push_str(
        "L1(f) = Σ v_i |f_i − f_ref(x_i)| / |window| over the scene's evaluation window at t_end. References: the exact \
         Riemann solution for the shock tubes, the stored fine-grid MUSCL-Hancock/HLLC table for Woodward-Colella, a \
         refined SPH run for charge (self-convergence, see its section).\n\n",
    );
    let failed: Vec<&RunRecord> = c.ladder.records.iter().filter(|r| !r.ok()).collect();
    if !failed.is_empty() {
        let _ = writeln!(md, "**{} run(s) failed:** {}.\n", failed.len(), failed.iter().map(|r| r.label()).collect::<Vec<_>>().join(", "));
    }
    let groups = spec.groups();
    let heads: Vec<((u8, Mode), Headline)> = spec
        .scenes
        .iter()
        .flat_map(|&k| groups.iter().map(move |&g| (k, g)))
        .filter_map(|(k, (o, m))| {
            let vs: Vec<Variant> = spec.variants.iter().copied().filter(|v| v.order == o && v.mode == m).collect();
            wp::headline(&c.ladder.records, k, &vs).map(|h| ((o, m), h))
        })
        .collect();
    anchor_section(&mut md, c);
    headline_section(&mut md, c, &heads);
    orders_section(&mut md, c);
    claims_section(&mut md, c);
    pair_cost_section(&mut md, c);
    throughput_section(&mut md, c);
    if let Some(h) = &c.hard {
        hard_section(&mut md, h);
    }
    scene_sections(&mut md, c);
    md
}

pub fn bench_command(a: &BenchArgs) -> Result<(), CliError> {
    let spec = spec_from_args(a)?;
    if a.out_dir.exists() && !a.out_dir.is_dir() {
        return Err(CliError::Usage(format!("--out-dir {}: not a directory", a.out_dir.display())));
    }
    std::fs::create_dir_all(&a.out_dir).map_err(|e| CliError::io(&a.out_dir, e))?;
    let t0 = Instant::now();
    let date = machine::utc_now();
    let load_start = machine::load_average();
    let command: Vec<String> = std::iter::once("sphblast".to_string()).chain(std::env::args().skip(1)).collect();
    let ladder = wp::run_ladder(&spec, &mut |r| {
        let l1 = r.l1.map_or(String::new(), |l| format!(", L1 rho {:.3e}", l.rho));
        let status = r.error.as_ref().map_or(String::new(), |e| format!(" FAILED: {e}"));
        eprintln!("{}: {} steps, {:.3} s cpu{l1}{status}", r.label(), r.steps, r.cpu_seconds);
    })?;
    let scaling = thread_scaling(a, &spec, &ladder)?;
    let hard = if a.hard { Some(hard_cases(a, &spec, &ladder)?) } else { None };
    let costs = read_pair_costs(&a.pair_costs);
    let plots = write_plots(&a.out_dir, &ladder)?;
    let (cpu_model, cpus) = (machine::cpu_model(), machine::logical_cpus());
    let csv_path = a.out_dir.join("work_precision.csv");
    let text = wp::csv(&ladder.records, &date, &cpu_model, cpus).map_err(|e| CliError::io(&csv_path, e.into()))?;
    std::fs::write(&csv_path, text).map_err(|e| CliError::io(&csv_path, e))?;
    let ctx = Context {
        command: command.join(" "),
        date,
        machine: machine::machine(),
        load_start,
        load_end: machine::load_average(),
        ladder: &ladder,
        costs,
        pair_dir: &a.pair_costs,
        links: doc_links(&a.out_dir),
        hard,
        scaling,
        total_seconds: t0.elapsed().as_secs_f64(),
        plots,
    };
    let md_path = a.out_dir.join("work_precision.md");
    std::fs::write(&md_path, report(&ctx)).map_err(|e| CliError::io(&md_path, e))?;
    super::output::say(&format!(
        "wrote {} and {} ({} runs, {:.0} s)\n",
        csv_path.display(),
        md_path.display(),
        ladder.records.len(),
        ctx.total_seconds
    ));
    for p in &ctx.plots {
        super::output::say(&format!("wrote {}\n", a.out_dir.join(p).display()));
    }
    Ok(())
}
