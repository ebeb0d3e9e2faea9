//! `sphblast scenes` and `sphblast table`.

use super::CliError;
use super::args::{mode_parser, parse_order, parse_particles, parse_threads, scene_parser, solver_parser};
use super::machine;
use super::run::{RunSpec, execute};
use clap::Args;
use sphblast::config::Mode;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{self, Reference, SceneKind, SceneParams};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

#[derive(Debug, Clone, Args)]
pub struct ScenesArgs {
    /// Print a markdown table instead of plain text.
    #[arg(long)]
    pub markdown: bool,
}

pub fn scenes(a: &ScenesArgs) -> Result<(), CliError> {
    let width = SceneKind::EVERY.iter().map(|k| k.name().len()).max().unwrap_or(0);
    if a.markdown {
        super::output::say("| scene | description |\n|---|---|\n");
        for k in SceneKind::EVERY {
            super::output::say(&format!("| `{}` | {} |\n", k.name(), k.description().replace('|', "\\|")));
        }
    } else {
        super::output::say(&format!("{:width$}  description\n", "scene"));
        for k in SceneKind::EVERY {
            super::output::say(&format!("{:width$}  {}\n", k.name(), k.description()));
        }
    }
    Ok(())
}

#[derive(Debug, Clone, Args)]
pub struct TableArgs {
    /// Resolution N of every run.
    #[arg(long, value_name = "N", default_value_t = SceneParams::default().particles, value_parser = parse_particles, allow_hyphen_values = true)]
    pub particles: usize,
    /// Also write the markdown table to this file.
    #[arg(long, value_name = "FILE.md")]
    pub out: Option<PathBuf>,
    /// Only these scenes (comma-separated or repeated) [default: every scene with a
    /// reference, except `riemann`, whose default states are `sod`'s].
    #[arg(long, value_parser = scene_parser(), value_delimiter = ',')]
    pub scene: Vec<SceneKind>,
    /// Only these solvers [default: the paper's, llf,hll,exact; hllc runs with mode corrected only].
    #[arg(long, value_parser = solver_parser(), value_delimiter = ',')]
    pub solver: Vec<RiemannSolverKind>,
    /// Only these modes [default: both].
    #[arg(long, value_parser = mode_parser(), value_delimiter = ',')]
    pub mode: Vec<Mode>,
    /// Order of the mode-corrected runs (mode paper is always first order; 1, the default, is
    /// the paper's comparison).
    #[arg(long, value_name = "1|2", default_value_t = 1, value_parser = parse_order, allow_hyphen_values = true)]
    pub order: u8,
    /// Threads of the pair loop [default: rayon's global pool].
    #[arg(long, value_name = "N", value_parser = parse_threads, allow_hyphen_values = true)]
    pub threads: Option<usize>,
}

/// Scenes that have a reference at their default end time (building them is cheap except
/// for the Woodward-Colella table, which is computed once and cached).
fn scenes_with_reference(particles: usize) -> Result<Vec<SceneKind>, CliError> {
    let mut out = Vec::new();
    for k in SceneKind::EVERY {
        if k == SceneKind::Riemann {
            continue;
        }
        let params = SceneParams { particles, ..SceneParams::default() };
        let scene = scenes::build(k, &params)?;
        if !matches!(scene.reference, Reference::None) {
            out.push(k);
        }
    }
    Ok(out)
}

/// Has `kind` a reference at its default end time? (Built at N = 50: cheap.)
fn has_reference(kind: SceneKind) -> Result<bool, CliError> {
    let scene = scenes::build(kind, &SceneParams { particles: 50, ..SceneParams::default() })?;
    Ok(!matches!(scene.reference, Reference::None))
}

/// Refuse a scene without a reference for a command that scores errors against one (`table`,
/// `bench`), naming the scenes that have one (riemann's is exact for any states; `also`: the
/// scenes the command scores against a reference of its own, bench's refined charge run).
/// Only the scenes asked for are built, unless one is refused.
pub fn require_references(kinds: &[SceneKind], command: &str, also: &[SceneKind]) -> Result<(), CliError> {
    for &k in kinds {
        if k == SceneKind::Riemann || also.contains(&k) || has_reference(k)? {
            continue;
        }
        let mut with = scenes_with_reference(50)?;
        with.push(SceneKind::Riemann);
        with.extend_from_slice(also);
        let names: Vec<&str> = with.iter().map(|k| k.name()).collect();
        return Err(CliError::Usage(format!(
            "{command} --scene {}: the scene has no reference solution to score errors against (allowed: {})",
            k.name(),
            names.join(", ")
        )));
    }
    Ok(())
}

pub fn table_command(a: &TableArgs) -> Result<(), CliError> {
    if let Some(p) = &a.out {
        super::output::check_output_path(p)?;
    }
    require_references(&a.scene, "table", &[])?;
    let kinds = if a.scene.is_empty() { scenes_with_reference(a.particles)? } else { a.scene.clone() };
    let solvers = if a.solver.is_empty() { RiemannSolverKind::PAPER.to_vec() } else { a.solver.clone() };
    let modes = if a.mode.is_empty() { Mode::ALL.to_vec() } else { a.mode.clone() };
    // hllc runs in mode corrected only: a choice that leaves no run is refused, not ignored.
    if solvers.iter().all(|&s| s == RiemannSolverKind::Hllc) && modes.iter().all(|&m| m == Mode::Paper) {
        return Err(CliError::Usage("--solver hllc runs in --mode corrected only: with --mode paper the table would be empty".into()));
    }
    let command: Vec<String> = std::iter::once("sphblast".to_string()).chain(std::env::args().skip(1)).collect();
    let mut md = format!(
        "L1 errors at t_end over each scene's evaluation window (volume-weighted mean of |f − f_ref|), \
         ε overshoot at the contact (max ε_i / max(ε*_L, ε*_R) − 1 near it; ≤ 0: no spike), steps and wall \
         time of the time integration, at N = {} particles per unit length (`particles`: the actual count, \
         active and frozen buffers).\n\
         Produced by `{}` on {}, {} ({} build, {} thread{}).\n\n",
        a.particles,
        command.join(" "),
        machine::utc_now(),
        machine::machine(),
        machine::build_profile(),
        a.threads.unwrap_or_else(rayon::current_num_threads),
        if a.threads == Some(1) { "" } else { "s" }
    );
    md += "| scene | solver | mode | particles | L1 ρ | L1 u | L1 p | L1 ε | ε overshoot | steps | wall s |\n";
    md += "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    let mut failures = 0;
    for &kind in &kinds {
        for &solver in &solvers {
            for &mode in &modes {
                // hllc has no pair form: mode corrected only (as in the help and the bench).
                if solver == RiemannSolverKind::Hllc && mode == Mode::Paper {
                    continue;
                }
                let order = if mode == Mode::Paper { 1 } else { a.order };
                let mut spec = RunSpec::new(kind, solver, mode, order, a.particles);
                spec.threads = a.threads;
                eprint!("{} {} {} ... ", kind.name(), solver.name(), mode.name());
                let result = catch_unwind(AssertUnwindSafe(|| execute(&spec)));
                let row = match result {
                    Ok(Ok(o)) => {
                        let s = &o.summary;
                        eprintln!("{:.2} s", s.wall_seconds);
                        let l1 = |f: fn(&sphblast::diagnostics::L1) -> f64| match s.l1.as_ref().map(f) {
                            // (NaN: no L1 of that variable, e.g. ε against Sedov.)
                            Some(x) if x.is_finite() => format!("{x:.3e}"),
                            _ => "–".to_string(),
                        };
                        format!(
                            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.3} |",
                            s.scene,
                            s.solver,
                            s.mode,
                            s.particle_count,
                            l1(|l| l.rho),
                            l1(|l| l.u),
                            l1(|l| l.p),
                            l1(|l| l.eps),
                            s.eps_overshoot.map_or("–".to_string(), |o| format!("{:.2} %", 100.0 * o)),
                            s.steps,
                            s.wall_seconds
                        )
                    }
                    Ok(Err(CliError::Solver(e @ sphblast::SolverError::InvalidConfig { .. }))) => return Err(e.into()),
                    Ok(Err(e)) => {
                        failures += 1;
                        eprintln!("failed: {e}");
                        format!(
                            "| {} | {} | {} | – | failed: {} | | | | | | |",
                            kind.name(),
                            solver.name(),
                            mode.name(),
                            e.to_string().replace('|', "\\|")
                        )
                    }
                    Err(p) => {
                        failures += 1;
                        let m = sphblast::error::panic_message(p.as_ref());
                        eprintln!("panicked: {m}");
                        format!(
                            "| {} | {} | {} | – | panicked: {} | | | | | | |",
                            kind.name(),
                            solver.name(),
                            mode.name(),
                            m.replace('|', "\\|")
                        )
                    }
                };
                md += &row;
                md += "\n";
            }
        }
    }
    super::output::say(&md);
    if let Some(p) = &a.out {
        std::fs::write(p, &md).map_err(|e| CliError::io(p, e))?;
        eprintln!("wrote {}", p.display());
    }
    if failures > 0 {
        return Err(CliError::Failed(format!("{failures} run(s) failed (see the table)")));
    }
    Ok(())
}
