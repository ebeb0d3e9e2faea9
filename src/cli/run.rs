//! `sphblast run`: one scene, one solver, one mode.

use super::CliError;
use super::args::{
    charge_model_parser, geometry_parser, kernel_parser, layout_parser, limiter_parser, mode_parser, parse_list, parse_order,
    parse_particles, parse_state, parse_threads, scene_parser, solver_parser,
};
use super::output;
use clap::Args;
use serde::Serialize;
use sphblast::SolverError;
use sphblast::boundary::Side;
use sphblast::config::{Limiter, Mode, SchemeConfig};
use sphblast::diagnostics::{self, L1};
use sphblast::geometry::Geometry;
use sphblast::kernel::KernelKind;
use sphblast::probes::{self, BlastProbe, ProbeSummary};
use sphblast::reference::kingery_bulmash::{Ambient, KingeryBulmash};
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{
    self, AfterburnSpec, BlastSpec, ChargeModel, ChargeSpec, Layout, Reference, ResolvedBlast, RiemannSpec, Scene, SceneKind, SceneParams,
};
use sphblast::simulation::Simulation;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// The file an output path names, so that `o/../o/a.csv` and a symbolic link to `o/a.csv`
/// are seen as `o/a.csv`: an existing file resolved (links followed); a link whose target does
/// not exist yet (writing through it creates the target) followed to that target (up to 40
/// links, the usual limit); else its resolved directory joined with its name, else the
/// absolute path as given.
fn output_identity(path: &std::path::Path) -> PathBuf {
    let mut p = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    for _ in 0..40 {
        if let Ok(c) = std::fs::canonicalize(&p) {
            return c;
        }
        match std::fs::read_link(&p) {
            Ok(t) if t.is_absolute() => p = t,
            Ok(t) => p = p.parent().map_or(t.clone(), |d| d.join(&t)),
            Err(_) => break,
        }
    }
    match (p.parent(), p.file_name()) {
        (Some(dir), Some(name)) => std::fs::canonicalize(dir).map(|d| d.join(name)).unwrap_or(p),
        _ => p,
    }
}

/// Largest number of rows `--probe-dt` may ask for.
pub const MAX_PROBE_ROWS: f64 = 1.0e7;
/// Default of `--max-steps`.
pub use sphblast::simulation::DEFAULT_MAX_STEPS;

/// A run shows the progress bar once it has taken this long (s).
pub const PROGRESS_AFTER: f64 = 2.0;
/// Largest `--threads`.
pub const MAX_THREADS: usize = 1024;

/// A list of radii (an alias, so that clap takes the whole list as one value).
pub type Radii = Vec<f64>;

#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// Scene to run (`sphblast scenes` describes them).
    #[arg(long, value_parser = scene_parser())]
    pub scene: SceneKind,
    /// Riemann solver of the pair interaction [default: hllc; with --mode paper: hll].
    #[arg(long, value_parser = solver_parser())]
    pub solver: Option<RiemannSolverKind>,
    /// Resolution: N particles per unit length (shock tubes: on the left side with equal
    /// masses, on both sides with equal spacing, on the denser side with the geometric
    /// layout); sedov: shells across the shock radius; free_air: shells across the charge
    /// radius (the cost grows like N²) [default: 400; free_air: 20].
    #[arg(long, value_name = "N", value_parser = parse_particles, allow_hyphen_values = true)]
    pub particles: Option<usize>,
    /// `corrected` (the frame-independent face form, at both orders) or `paper` (the paper's
    /// pair form with its gradient factor 2, order 1).
    #[arg(long, value_parser = mode_parser(), default_value = SchemeConfig::default().mode.name())]
    pub mode: Mode,
    /// Order of accuracy: 1 (piecewise-constant states at the faces) or 2 (limited linear
    /// reconstruction, slopes limited per characteristic and traced to the half step; needs
    /// --mode corrected); both frame independent in mode corrected [default: 2; with --mode
    /// paper: 1].
    #[arg(long, value_parser = parse_order, allow_hyphen_values = true)]
    pub order: Option<u8>,
    /// Particle layout of the shock tubes: `equal_mass` (masses ρ_L/N), `equal_spacing`
    /// (spacing 1/N on both sides, masses in proportion to the densities) or `geometric`
    /// (masses √(ρ ρ_max)/N: spacing 1/N on the denser side, √(ρ_max/ρ)/N on the other)
    /// [default: sod and riemann geometric, leblanc equal_spacing, the others equal_mass].
    #[arg(long, value_parser = layout_parser())]
    pub layout: Option<Layout>,
    /// Slope limiter of --order 2 (refused at order 1, which has none) [default: hybrid].
    #[arg(long, value_parser = limiter_parser())]
    pub limiter: Option<Limiter>,
    /// Acoustic Courant number (0 < cfl <= 1) [default: 0.5; with `--mode paper` 0.25].
    #[arg(long, allow_hyphen_values = true)]
    pub cfl: Option<f64>,
    /// Volume-change limit per step, dt <= L / |div u| (0 < L < 1) [default: 0.4; with
    /// `--mode paper` 0.2].
    #[arg(long, allow_hyphen_values = true)]
    pub volume_limit: Option<f64>,
    /// End time [default: the scene's own].
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub t_end: Option<f64>,
    /// Smoothing kernel: the pair weights of mode paper; mode corrected uses it only for the
    /// SPH slopes of the two end particles (and the probes' interpolation), so most of its
    /// runs do not change with it.
    #[arg(long, value_parser = kernel_parser(), default_value = SchemeConfig::default().kernel.name())]
    pub kernel: KernelKind,
    /// Smoothing-length factor eta in h = eta m / rho (0.8 <= eta <= 4).
    #[arg(long, default_value_t = SchemeConfig::default().eta, allow_hyphen_values = true)]
    pub eta: f64,
    /// Ratio of specific heats of every material (1 < gamma <= 10); leblanc and noh are
    /// defined with 5/3, which a value other than 1.4 replaces (the summary's `gamma` is the
    /// one the run used).
    #[arg(long, default_value_t = SceneParams::default().gamma, allow_hyphen_values = true)]
    pub gamma: f64,
    /// Threads of the pair loop [default: rayon's global pool, one per CPU].
    #[arg(long, value_name = "N", value_parser = parse_threads, allow_hyphen_values = true)]
    pub threads: Option<usize>,
    /// Write the particles (one row each, with the reference at their positions) as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Write the run summary as JSON; `-` writes it to stdout, and everything else that
    /// would go to stdout goes to stderr.
    #[arg(long, value_name = "FILE.json")]
    pub summary_json: Option<PathBuf>,
    /// Plot rho, u, p, eps against x (particles and reference) as a PNG.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Write the pressure history at every probe (columns t, then p at each probe; s and Pa;
    /// one row at the start and one per substep, or every --probe-dt) as CSV. A scene without
    /// probes of its own (all but sedov and free_air) gets the FMU's 8 automatic probes.
    #[arg(long, value_name = "FILE.csv")]
    pub probe_csv: Option<PathBuf>,
    /// With --probe-csv or --wall-csv: one row every DT seconds from the start time (t0, t0 +
    /// DT, ... up to the end time), the pressures linearly interpolated between the substep
    /// samples (the run itself is unchanged) [default: one row per substep].
    #[arg(long, value_name = "DT", allow_hyphen_values = true)]
    pub probe_dt: Option<f64>,
    /// Never show the progress bar (it appears on stderr only when stderr is a terminal and
    /// the run takes longer than 2 s).
    #[arg(long)]
    pub no_progress: bool,
    /// `free_air` with `--wall-standoff`: write the wall gauge's pressure history (columns t, p;
    /// s and absolute Pa; one row at the start and one per substep, or every --probe-dt) as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub wall_csv: Option<PathBuf>,
    /// `piston` scene: piston velocity V, dimensionless like the gas (1, 0, 1) at rest
    /// (c0 = sqrt(gamma)); > 0 into the gas (a shock), < 0 out of it (a fan; a vacuum gap
    /// for V <= -2 c0/(gamma - 1)) [default: 1].
    #[arg(long, value_name = "V", allow_hyphen_values = true, help_heading = "Scene piston")]
    pub piston_velocity: Option<f64>,
    /// `riemann` scene: left state [default: 1,0,1].
    #[arg(long, value_name = "RHO,U,P", value_parser = parse_state, allow_hyphen_values = true, help_heading = "Scene riemann")]
    pub left: Option<[f64; 3]>,
    /// `riemann` scene: right state [default: 0.125,0,0.1].
    #[arg(long, value_name = "RHO,U,P", value_parser = parse_state, allow_hyphen_values = true, help_heading = "Scene riemann")]
    pub right: Option<[f64; 3]>,
    /// `riemann` scene: diaphragm position [default: 0.5].
    #[arg(long, allow_hyphen_values = true, help_heading = "Scene riemann")]
    pub x0: Option<f64>,
    /// `charge` scene: width of the charge next to the wall at x = 0, m [default: 0.05].
    #[arg(long, value_name = "M", allow_hyphen_values = true, help_heading = "Scene charge")]
    pub charge_width: Option<f64>,
    /// `charge`, `sedov`, `free_air`: ambient density, kg/m3 [default: 1.225; sedov 1].
    #[arg(long, value_name = "KG_M3", allow_hyphen_values = true, help_heading = "Scene charge")]
    pub ambient_density: Option<f64>,
    /// `charge`, `free_air`: ambient pressure, Pa [default: 101325].
    #[arg(long, value_name = "PA", allow_hyphen_values = true, help_heading = "Scene charge")]
    pub ambient_pressure: Option<f64>,
    /// `charge` scene: tube length (a wall closes it there), m [default: 2.5].
    #[arg(long, value_name = "M", allow_hyphen_values = true, help_heading = "Scene charge")]
    pub tube_length: Option<f64>,
    /// `charge`, `sedov`, `free_air` balloon: energy deposited in the charge at t = 0, J/m2
    /// (charge, planar), J/m (cylindrical), J (spherical) [default: charge 1e8 (the FMU's
    /// charge_energy); sedov 1; balloon charge-mass x 4.184e6].
    #[arg(long, value_name = "J", allow_hyphen_values = true, help_heading = "Scene charge")]
    pub charge_energy: Option<f64>,
    /// `sedov`, `free_air`, `noh`, `riemann`: symmetry; r is the distance from the centre
    /// plane, axis or point (riemann cylindrical or spherical: both states at rest, the jump at
    /// r = x0, a wall at the centre; Toro's explosion test is --left 1,0,1 --right 0.125,0,0.1
    /// --x0 0.4 --t-end 0.25) [default: spherical; noh and riemann: planar].
    #[arg(long, value_parser = geometry_parser(), help_heading = "Scenes sedov, free_air, noh, riemann")]
    pub geometry: Option<Geometry>,
    /// `free_air`: the charge, JWL TNT products or an ideal-gas balloon [default: tnt].
    #[arg(long, value_parser = charge_model_parser(), help_heading = "Scenes sedov, free_air")]
    pub charge_model: Option<ChargeModel>,
    /// `free_air`: charge mass, kg (kg/m cylindrical, kg/m2 planar); a balloon takes its
    /// default radius and energy from it [default: 1].
    #[arg(long, value_name = "KG", allow_hyphen_values = true, help_heading = "Scenes sedov, free_air")]
    pub charge_mass: Option<f64>,
    /// `free_air` balloon: charge radius, m [default: radius of a TNT charge of charge-mass].
    #[arg(long, value_name = "M", allow_hyphen_values = true, help_heading = "Scenes sedov, free_air")]
    pub charge_radius: Option<f64>,
    /// `sedov`, `free_air`: probe radii, m [default: free_air 1,2,5,10 x (W/1 kg)^(1/3);
    /// sedov 0.25,0.5,0.75,0.9 x the shock radius].
    #[arg(long, value_name = "R1,R2,..", value_parser = parse_list, allow_hyphen_values = true, help_heading = "Scenes sedov, free_air")]
    pub probe_radii: Option<Radii>,
    /// `free_air`: largest relative shell width Δr/r far from the charge, 0 < K <= 0.05
    /// [default: min(0.0125/N, 0.02)]; smaller resolves the weak far-field shock better.
    #[arg(long, value_name = "K", allow_hyphen_values = true, help_heading = "Scenes sedov, free_air")]
    pub far_spacing: Option<f64>,
    /// `free_air`: a rigid wall at this distance from the charge centre, m (the plane, cylinder
    /// or sphere of that radius; beyond 2 charge radii and every probe) [default: none; probes
    /// then default to 1/4, 1/2, 3/4 of it]. The run reports its load (`wall` in the JSON).
    #[arg(long, value_name = "R", allow_hyphen_values = true, help_heading = "Scenes sedov, free_air")]
    pub wall_standoff: Option<f64>,
    /// `free_air` tnt: afterburning stand-in, energy per m3 of the unreacted charge released into
    /// the products at a constant rate from --afterburn-start to --afterburn-end, J/m3
    /// (0 <= Q <= 2.1e10; E0 = 7e9) [default: none]. A model input, not a prediction.
    #[arg(long, value_name = "J_M3", allow_hyphen_values = true, help_heading = "Scenes sedov, free_air")]
    pub afterburn_energy: Option<f64>,
    /// `free_air` tnt with --afterburn-energy: start of the release, s after the detonation
    /// [default: 0].
    #[arg(long, value_name = "S", allow_hyphen_values = true, help_heading = "Scenes sedov, free_air")]
    pub afterburn_start: Option<f64>,
    /// `free_air` tnt with --afterburn-energy: end of the release, s (> --afterburn-start; required).
    #[arg(long, value_name = "S", allow_hyphen_values = true, help_heading = "Scenes sedov, free_air")]
    pub afterburn_end: Option<f64>,
    /// Refuse to go on once the run would take more steps than this (the steps taken plus the
    /// time left over the last step, checked every 100 steps): an end time or a distance
    /// far beyond what the resolution can reach stops in seconds instead of running for days.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_STEPS, value_parser = super::args::parse_max_steps, allow_hyphen_values = true)]
    pub max_steps: u64,
    /// `free_air` tnt: `true` detonates the charge from its centre (a programmed burn at
    /// D = 6930 m/s), `false` releases the products at rest at once (a constant-volume
    /// detonation); `--programmed-burn` alone means true [default: true for tnt]. It changes
    /// the near field (Z < 1) most.
    #[arg(long, value_name = "BOOL", num_args = 0..=1, default_missing_value = "true", help_heading = "Scenes sedov, free_air")]
    pub programmed_burn: Option<bool>,
}

/// A fully specified run.
#[derive(Debug, Clone)]
pub struct RunSpec {
    pub kind: SceneKind,
    pub params: SceneParams,
    pub config: SchemeConfig,
    pub threads: Option<usize>,
    /// Step budget of the run ([`Simulation::set_step_budget`]).
    pub max_steps: Option<u64>,
    /// Energy deposited into the charge material at t = 0 (charge scene only).
    pub charge_energy: Option<f64>,
}

impl RunSpec {
    /// Defaults of the library and of `kind` ([`SceneKind::defaults`]), with this solver, mode,
    /// order and resolution.
    pub fn new(kind: SceneKind, solver: RiemannSolverKind, mode: Mode, order: u8, particles: usize) -> Self {
        let config = SchemeConfig { solver, order, ..SchemeConfig::for_mode(mode) };
        let params = SceneParams { particles, eta: config.eta, ..SceneParams::for_scene(kind) };
        let charge_energy = if kind == SceneKind::Charge { kind.defaults().charge_energy } else { None };
        RunSpec { kind, params, config, threads: None, max_steps: None, charge_energy }
    }

    fn from_args(a: &RunArgs) -> Result<Self, CliError> {
        let used = |flags: &[(&str, bool)], scenes: &[SceneKind]| -> Result<(), CliError> {
            match flags.iter().find(|f| f.1) {
                Some((f, _)) if !scenes.contains(&a.scene) => {
                    let names: Vec<String> = scenes.iter().map(|s| format!("--scene {}", s.name())).collect();
                    Err(CliError::Usage(format!("{f} applies only to {} (got --scene {})", names.join(" or "), a.scene.name())))
                }
                _ => Ok(()),
            }
        };
        use SceneKind::{Charge, FreeAir, Noh, Piston, Riemann, Sedov};
        used(&[("--piston-velocity", a.piston_velocity.is_some())], &[Piston])?;
        let tubes: Vec<SceneKind> = SceneKind::ALL.iter().copied().filter(|k| k.takes_layout()).collect();
        used(&[("--layout", a.layout.is_some())], &tubes)?;
        // Every file output its own path; `-` (stdout) only for the summary.
        let files = [
            ("--out", &a.out),
            ("--probe-csv", &a.probe_csv),
            ("--wall-csv", &a.wall_csv),
            ("--plot", &a.plot),
            ("--summary-json", &a.summary_json),
        ];
        let mut seen: Vec<(&str, PathBuf)> = Vec::new();
        for (flag, path) in files {
            let Some(path) = path else { continue };
            if path.as_os_str() == "-" {
                if flag == "--summary-json" {
                    continue;
                }
                return Err(CliError::Usage(format!("{flag} -: {flag} writes a file; only --summary-json takes - (stdout)")));
            }
            let full = output_identity(path);
            if let Some((other, _)) = seen.iter().find(|(_, p)| *p == full) {
                return Err(CliError::Usage(format!(
                    "{flag} {} is also the path of {other}: give each output its own file",
                    path.display()
                )));
            }
            seen.push((flag, full));
        }
        used(&[("--left", a.left.is_some()), ("--right", a.right.is_some()), ("--x0", a.x0.is_some())], &[Riemann])?;
        used(&[("--charge-width", a.charge_width.is_some()), ("--tube-length", a.tube_length.is_some())], &[Charge])?;
        used(&[("--ambient-density", a.ambient_density.is_some())], &[Charge, Sedov, FreeAir])?;
        used(&[("--ambient-pressure", a.ambient_pressure.is_some())], &[Charge, FreeAir])?;
        used(&[("--charge-energy", a.charge_energy.is_some())], &[Charge, Sedov, FreeAir])?;
        used(&[("--geometry", a.geometry.is_some())], &[Sedov, FreeAir, Noh, Riemann])?;
        used(&[("--probe-radii", a.probe_radii.is_some())], &[Sedov, FreeAir])?;
        used(&[("--far-spacing", a.far_spacing.is_some()), ("--wall-standoff", a.wall_standoff.is_some())], &[FreeAir])?;
        used(
            &[
                ("--charge-model", a.charge_model.is_some()),
                ("--charge-mass", a.charge_mass.is_some()),
                ("--charge-radius", a.charge_radius.is_some()),
            ],
            &[FreeAir],
        )?;
        used(
            &[
                ("--afterburn-energy", a.afterburn_energy.is_some()),
                ("--afterburn-start", a.afterburn_start.is_some()),
                ("--afterburn-end", a.afterburn_end.is_some()),
                ("--programmed-burn", a.programmed_burn.is_some()),
            ],
            &[FreeAir],
        )?;
        let bd = BlastSpec::default();
        let charge_model = a.charge_model.unwrap_or(bd.charge_model);
        let afterburn = match (a.afterburn_energy, a.afterburn_start, a.afterburn_end) {
            (None, None, None) => None,
            (None, _, _) => return Err(CliError::Usage("--afterburn-start and --afterburn-end need --afterburn-energy".into())),
            (Some(_), _, None) => {
                return Err(CliError::Usage("--afterburn-energy needs --afterburn-end (the end of the release, s)".into()));
            }
            (Some(q), start, Some(end)) => {
                if charge_model != ChargeModel::Tnt {
                    return Err(CliError::Usage(
                        "--afterburn-energy applies only to --charge-model tnt (the products' afterburning)".into(),
                    ));
                }
                Some(AfterburnSpec { energy_density: q, start: start.unwrap_or(0.0), end })
            }
        };
        if let Some(b) = a.programmed_burn
            && charge_model != ChargeModel::Tnt
        {
            // (false would change nothing: a balloon has no detonation to switch off.)
            return Err(CliError::Usage(format!(
                "--programmed-burn {b}: --programmed-burn applies only to --charge-model tnt (the detonation of the charge; a balloon has none)"
            )));
        }
        if a.scene == FreeAir && charge_model == ChargeModel::Tnt {
            if a.charge_radius.is_some() {
                return Err(CliError::Usage(
                    "--charge-radius applies only to --charge-model balloon (a tnt charge's radius follows from --charge-mass)".into(),
                ));
            }
            if a.charge_energy.is_some() {
                return Err(CliError::Usage(
                    "--charge-energy applies only to --charge-model balloon with --scene free_air (a tnt charge's energy is the JWL E0 of --charge-mass)"
                        .into(),
                ));
            }
        }
        let radial = matches!(a.scene, Sedov | FreeAir);
        // Every value not given is the scene's default, the one table the FMU reads too.
        let sd = a.scene.defaults();
        let blast = BlastSpec {
            geometry: a.geometry.unwrap_or(sd.geometry),
            charge_model,
            charge_mass: a.charge_mass.unwrap_or(bd.charge_mass),
            charge_radius: a.charge_radius,
            charge_energy: if radial { a.charge_energy.or(sd.charge_energy) } else { None },
            probe_radii: a.probe_radii.clone(),
            ambient_density: if radial { a.ambient_density } else { None },
            ambient_pressure: if radial { a.ambient_pressure } else { None },
            far_spacing: a.far_spacing,
            wall_standoff: a.wall_standoff,
            afterburn,
            programmed_burn: a.programmed_burn,
        };
        let base = SchemeConfig::for_mode(a.mode);
        let config = SchemeConfig {
            solver: a.solver.unwrap_or(base.solver),
            mode: a.mode,
            kernel: a.kernel,
            eta: a.eta,
            cfl: a.cfl.unwrap_or(base.cfl),
            volume_limit: a.volume_limit.unwrap_or(base.volume_limit),
            order: a.order.unwrap_or(base.order),
            limiter: a.limiter.unwrap_or(base.limiter),
        };
        if a.limiter.is_some() && config.order == 1 {
            let why = if a.order.is_some() { "--order 1" } else { "--mode paper's order 1" };
            return Err(CliError::Usage(format!("--limiter applies only to --order 2 ({why} has no reconstruction to limit)")));
        }
        let rd = RiemannSpec::default();
        let cd = ChargeSpec::default();
        let params = SceneParams {
            particles: a.particles.unwrap_or(sd.particles),
            gamma: a.gamma,
            t_end: a.t_end,
            riemann: RiemannSpec { left: a.left.unwrap_or(rd.left), right: a.right.unwrap_or(rd.right), x0: a.x0.unwrap_or(rd.x0) },
            charge: ChargeSpec {
                width: a.charge_width.unwrap_or(cd.width),
                ambient_density: a.ambient_density.unwrap_or(cd.ambient_density),
                ambient_pressure: a.ambient_pressure.unwrap_or(cd.ambient_pressure),
                tube_length: a.tube_length.unwrap_or(cd.tube_length),
            },
            eta: a.eta,
            blast: blast.clone(),
            layout: a.layout,
            piston_velocity: a.piston_velocity,
            tube_geometry: if matches!(a.scene, Noh | Riemann) { blast.geometry } else { Geometry::Planar },
        };
        let charge_energy = if a.scene == SceneKind::Charge { a.charge_energy.or(sd.charge_energy) } else { None };
        Ok(RunSpec { kind: a.scene, params, config, threads: a.threads, max_steps: Some(a.max_steps), charge_energy })
    }

    /// Range checks that the library does not do (or does only later).
    fn validate(&self) -> Result<(), CliError> {
        if let Some(n) = self.threads
            && !(1..=MAX_THREADS).contains(&n)
        {
            return Err(SolverError::invalid("threads", n, format!("1 <= threads <= {MAX_THREADS}")).into());
        }
        if let Some(e) = self.charge_energy
            && !(e.is_finite() && e >= 0.0)
        {
            return Err(SolverError::invalid("charge-energy", e, ">= 0 and finite (J/m2)").into());
        }
        self.config.validate().map_err(rename_field)?;
        Ok(())
    }
}

/// Library field names (FMU spelling) to command-line flag names.
fn rename_field(e: SolverError) -> SolverError {
    match e {
        SolverError::InvalidConfig { field, value, allowed } => {
            let flag = match field.as_str() {
                "charge.width" => "charge-width".to_string(),
                "ambient.density" => "ambient-density".to_string(),
                "ambient.pressure" => "ambient-pressure".to_string(),
                "tube.length" => "tube-length".to_string(),
                "charge.mass" => "charge-mass".to_string(),
                "charge.radius" => "charge-radius".to_string(),
                "charge_energy" => "charge-energy".to_string(),
                "probe_radii" => "probe-radii".to_string(),
                "far_spacing" => "far-spacing".to_string(),
                "wall_standoff" => "wall-standoff".to_string(),
                "charge.afterburn_energy" => "afterburn-energy".to_string(),
                "charge.afterburn_start" => "afterburn-start".to_string(),
                "charge.afterburn_end" => "afterburn-end".to_string(),
                "diaphragm_position" => "x0".to_string(),
                "piston_velocity" => "piston-velocity".to_string(),
                "t_end" => "t-end".to_string(),
                "volume_limit" => "volume-limit".to_string(),
                f => match f.split_once('.') {
                    Some((side @ ("left" | "right"), var)) => {
                        let short = match var {
                            "density" => "rho",
                            "velocity" => "u",
                            "pressure" => "p",
                            v => v,
                        };
                        format!("{side} ({short})")
                    }
                    _ => f.to_string(),
                },
            };
            SolverError::InvalidConfig { field: flag, value, allowed }
        }
        e => e,
    }
}

/// Everything a run reports (the JSON summary).
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub scene: &'static str,
    pub solver: &'static str,
    pub mode: &'static str,
    /// Order of accuracy (1 or 2).
    pub order: u8,
    /// Slope limiter (used by order 2).
    pub limiter: &'static str,
    /// Pairs whose second-order states were not physical and fell back to first order
    /// (cumulative over the run).
    pub limited_pairs: u64,
    pub kernel: &'static str,
    /// Requested resolution N.
    pub particles: usize,
    /// Particle layout of a shock tube (`equal_mass`, `equal_spacing`, `geometric`); null for
    /// the other scenes.
    pub layout: Option<&'static str>,
    /// Actual number of particles (active and frozen buffers).
    pub particle_count: usize,
    pub active_particles: usize,
    pub steps: u64,
    pub t_end: f64,
    /// Time reached (equals t_end).
    pub time: f64,
    /// Wall time of the time integration alone.
    pub wall_seconds: f64,
    /// L1 errors over the evaluation window; null without a reference.
    pub l1: Option<L1>,
    /// Why the scene's reference could not be computed (the radial riemann problem's
    /// finite-volume solver failed), when `l1` is null for that reason.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference_failure: Option<String>,
    /// ε overshoot at the contact, max ε_i / max(ε*_L, ε*_R) − 1 near it (≤ 0: no spike); null
    /// without a Riemann reference.
    pub eps_overshoot: Option<f64>,
    /// Particles on the contact's ε ramp (strictly between 10 % and 90 % of the exact star
    /// jump, near the exact contact); null without a Riemann reference.
    pub contact_particles: Option<usize>,
    pub mass_drift: f64,
    pub momentum_drift: f64,
    pub energy_drift: f64,
    pub clipped_pairs: u64,
    pub pressure_floors: u64,
    pub resorts: u64,
    pub dt_first: f64,
    pub dt_last: f64,
    pub interface_positions: Vec<f64>,
    pub cfl: f64,
    pub eta: f64,
    pub volume_limit: f64,
    pub gamma: f64,
    pub threads: usize,
    pub window: (f64, f64),
    /// "exact_riemann", "table" or "none".
    pub reference: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub riemann: Option<RiemannSpec>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub charge: Option<ChargeSpec>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub charge_energy: Option<f64>,
    pub deposited_energy: f64,
    /// piston: the piston velocity V.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub piston_velocity: Option<f64>,
    /// piston: the pressure on the piston face in the last step (the momentum the wall gave
    /// the gas over Δt; [`Simulation::wall_pressure`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wall_pressure: Option<f64>,
    /// piston: the exact wall pressure p* (0 with a vacuum gap).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wall_pressure_exact: Option<f64>,
    /// Per probe of the scene (SI): position, peak_overpressure, arrival_time,
    /// positive_duration, impulse; absent when the scene defines no probes.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub probes: Vec<ProbeSummary>,
    /// free_air with a spherical TNT charge: each probe against the Kingery-Bulmash free-air
    /// curves at its scaled distance (probes outside 0.147 ≤ Z ≤ 40 m/kg^(1/3) are left out:
    /// an empty list when all are); absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kingery_bulmash: Option<Vec<KbComparison>>,
    /// With [`Summary::kingery_bulmash`]: the probe radii (m) it leaves out (Z outside the
    /// curves).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kingery_bulmash_left_out: Option<Vec<f64>>,
    /// free_air with a wall at standoff: its load.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wall: Option<WallSummary>,
    /// planar, cylindrical or spherical.
    pub geometry: &'static str,
    /// sedov and free_air: what the scene was built with, every default filled in (the
    /// charge's radius and energy, the ambient state, the far-field spacing, whether the
    /// charge detonates, the probes, the outer radius, the shells).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub blast: Option<ResolvedBlast>,
    /// sedov: the numerical shock radius at the end time (where p falls through half the
    /// outermost pressure peak's overpressure, outside it; [`scenes::measured_shock_radius`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shock_radius: Option<f64>,
    /// sedov: the exact shock radius at the end time.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shock_radius_exact: Option<f64>,
    /// Σ over steps of the particles computed (the active front leaves the undisturbed
    /// gas out); compare with steps × active_particles.
    pub particle_steps: u64,
    pub version: &'static str,
    pub build: &'static str,
}

/// The load on the wall of a free_air run with a wall at standoff (SI units).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct WallSummary {
    /// Distance of the wall from the charge centre at the start.
    pub standoff: f64,
    /// Wall position at the end.
    pub wall_position: f64,
    /// Wall pressure at the end (the face pressure of the last step).
    pub wall_pressure: f64,
    /// Largest wall pressure (absolute).
    pub wall_peak_pressure: f64,
    /// Largest wall overpressure over the ambient pressure.
    pub wall_peak_overpressure: f64,
    /// Positive-phase impulse of the wall overpressure, Pa·s.
    pub wall_impulse: f64,
    /// First time the wall overpressure exceeds 0.1 % of the ambient, −1 if never.
    pub wall_arrival_time: f64,
    /// Work of the gas on the wall per unit area, J/m².
    pub wall_work: f64,
    /// Spherical TNT in the Kingery-Bulmash range: the normally reflected curves at the
    /// wall's scaled distance, P_r (Pa) and i_r (Pa·s), and this run over them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kb_reflected_overpressure: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kb_reflected_impulse: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_ratio: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub impulse_ratio: Option<f64>,
}

/// The wall's load in words (and against the reflected Kingery-Bulmash curves if known).
fn wall_line(w: &WallSummary) -> String {
    let mut s = format!(
        "wall at {} m (now {:.6} m): peak overpressure {:.4e} Pa, arrival {:.4e} s, impulse {:.4e} Pa s, work {:.4e} J/m2\n",
        w.standoff, w.wall_position, w.wall_peak_overpressure, w.wall_arrival_time, w.wall_impulse, w.wall_work
    );
    if let (Some(p), Some(i)) = (w.kb_reflected_overpressure, w.kb_reflected_impulse) {
        let ratio = |r: Option<f64>| r.map_or("-".to_string(), |r| format!("{r:.3}"));
        s += &format!(
            "against Kingery-Bulmash normally reflected: P_r {p:.4e} Pa (ratio {}), i_r {i:.4e} Pa s (ratio {})\n",
            ratio(w.peak_ratio),
            ratio(w.impulse_ratio)
        );
    }
    s
}

/// One probe of a spherical TNT free_air run against Kingery-Bulmash (SI units): the curves'
/// values at the probe's scaled distance and the run's value over them (`None` while the run
/// has no value: peak and arrival before arrival, duration and impulse while the positive
/// phase goes on).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct KbComparison {
    pub position: f64,
    /// Z = r / W^(1/3), m/kg^(1/3).
    pub scaled_distance: f64,
    pub peak_overpressure: f64,
    pub arrival_time: f64,
    pub positive_duration: f64,
    pub impulse: f64,
    pub peak_ratio: Option<f64>,
    pub arrival_ratio: Option<f64>,
    pub duration_ratio: Option<f64>,
    pub impulse_ratio: Option<f64>,
}

/// [`KbComparison`] rows of the probes of a spherical TNT charge of `mass` kg, and the radii
/// of the probes the curves do not reach.
fn kingery_bulmash_rows(mass: f64, probes: &[BlastProbe], air: Ambient) -> (Vec<KbComparison>, Vec<f64>) {
    let mut left_out = Vec::new();
    let s = air.sachs_factors().0;
    let rows = probes
        .iter()
        .filter_map(|p| {
            let (Ok(kb), Ok(z)) =
                (KingeryBulmash::free_air_in(mass, p.position(), air), KingeryBulmash::scaled_distance(mass, p.position() * s))
            else {
                left_out.push(p.position());
                return None;
            };
            let ended = p.phase_ended();
            Some(KbComparison {
                position: p.position(),
                scaled_distance: z,
                peak_overpressure: kb.peak_overpressure,
                arrival_time: kb.arrival_time,
                positive_duration: kb.positive_duration,
                impulse: kb.impulse,
                peak_ratio: p.arrived().then(|| p.peak_overpressure() / kb.peak_overpressure),
                arrival_ratio: p.arrived().then(|| p.arrival_time() / kb.arrival_time),
                duration_ratio: ended.then(|| p.positive_duration() / kb.positive_duration),
                impulse_ratio: ended.then(|| p.impulse() / kb.impulse),
            })
        })
        .collect();
    (rows, left_out)
}

/// The table of [`KbComparison`] rows printed after the probe table, and a note on the
/// probes it leaves out (`left_out`, m).
pub fn kingery_bulmash_table(rows: &[KbComparison], left_out: &[f64], air: Ambient) -> String {
    let note = if left_out.is_empty() {
        String::new()
    } else {
        let rs: Vec<String> = left_out.iter().map(|&r| output::num(r)).collect();
        format!(
            "not compared with Kingery-Bulmash: the probes at r = {} m (their Z lies outside the curves' {} <= Z <= {} m/kg^(1/3))\n",
            rs.join(", "),
            KingeryBulmash::Z_MIN,
            KingeryBulmash::Z_MAX
        )
    };
    if rows.is_empty() {
        return note;
    }
    let r = |v: Option<f64>| v.map_or_else(|| "-".to_string(), |v| format!("{v:.3}"));
    let scaled = if air == Ambient::sea_level() {
        String::new()
    } else {
        format!(", Sachs-scaled from sea level to this run's air, p_a = {} Pa, c_a = {:.1} m/s", output::num(air.pressure), air.sound_speed)
    };
    let mut out = format!("against Kingery-Bulmash (spherical TNT in free air{scaled}; ratio = this run / KB):\n");
    out += &format!(
        "{:>10}  {:>8}  {:>12}  {:>6}  {:>10}  {:>6}  {:>10}  {:>6}  {:>12}  {:>6}\n",
        "r [m]", "Z", "P_so KB [Pa]", "ratio", "t_a KB [s]", "ratio", "t_o KB [s]", "ratio", "i_s KB [Pa s]", "ratio"
    );
    for k in rows {
        out += &format!(
            "{:>10}  {:>8.3}  {:>12.4e}  {:>6}  {:>10.4e}  {:>6}  {:>10.4e}  {:>6}  {:>12.4e}  {:>6}\n",
            output::compact(k.position),
            k.scaled_distance,
            k.peak_overpressure,
            r(k.peak_ratio),
            k.arrival_time,
            r(k.arrival_ratio),
            k.positive_duration,
            r(k.duration_ratio),
            k.impulse,
            r(k.impulse_ratio)
        );
    }
    out + &note
}

/// A finished run.
pub struct Outcome {
    pub scene: Scene,
    pub sim: Simulation,
    pub summary: Summary,
    /// The scene's probes after the run (with their histories if asked for).
    pub probes: Vec<BlastProbe>,
    /// The wall gauge of a free_air run with a wall at standoff (with its history if asked for).
    pub wall: Option<BlastProbe>,
    /// The air of the run, to which the Kingery-Bulmash comparisons are Sachs-scaled.
    pub air: Ambient,
}

fn reference_name(r: &Reference) -> &'static str {
    match r {
        Reference::Riemann(_) => "exact_riemann",
        Reference::Table { .. } => "table",
        Reference::Noh(_) => "noh",
        Reference::Radial(_) => "radial_fine_grid",
        Reference::Sedov(_) => "sedov",
        Reference::Piston(_) => "piston",
        Reference::None => "none",
    }
}

/// What a run records besides the summary.
#[derive(Debug, Clone, Copy, Default)]
pub struct Recording {
    /// Keep the pressure history of every probe.
    pub probe_history: bool,
    /// Keep the wall gauge's pressure history (free_air with a wall at standoff).
    pub wall_history: bool,
    /// Give a scene without probes of its own the FMU's [`scenes::PROBES`] automatic probes.
    pub default_probes: bool,
    /// Show a progress bar on stderr if it is a terminal and the run takes long.
    pub progress: bool,
}

/// Build, run and score a scene (its own probes only, no histories, no progress bar).
pub fn execute(spec: &RunSpec) -> Result<Outcome, CliError> {
    execute_recording(spec, Recording::default())
}

/// [`execute`], keeping the pressure history of every probe if `probe_history` (an error
/// before the run if the scene has no probes).
#[cfg(test)]
pub fn execute_with(spec: &RunSpec, probe_history: bool) -> Result<Outcome, CliError> {
    execute_recording(spec, Recording { probe_history, ..Recording::default() })
}

/// Build and run a scene, recording what `rec` asks for. Errors before the run: a wall
/// history without a wall at standoff, a probe history of a scene without probes (unless
/// `rec.default_probes` gives it the automatic ones).
pub fn execute_recording(spec: &RunSpec, rec: Recording) -> Result<Outcome, CliError> {
    if rec.wall_history && (spec.kind != SceneKind::FreeAir || spec.params.blast.wall_standoff.is_none()) {
        return Err(CliError::Usage("--wall-csv needs --scene free_air with --wall-standoff".into()));
    }
    spec.validate()?;
    let mut scene = scenes::build(spec.kind, &spec.params).map_err(rename_field)?;
    if rec.default_probes && scene.probes.is_empty() {
        scene.probes = scenes::probe_positions(spec.kind, &spec.params, &scene, &[None; scenes::PROBES])?.to_vec();
    }
    if rec.probe_history && scene.probes.is_empty() {
        return Err(CliError::Usage(format!("--probe-csv: scene {} defines no probes", spec.kind.name())));
    }
    run_scene_with(spec, scene, rec)
}

/// Run a built scene (`spec` gives the scheme, threads and charge energy), sampling its probes
/// (and the wall gauge of a wall at standoff) after every substep; their histories are kept if
/// `probe_history` (`wall_history`).
#[cfg(test)]
pub fn run_scene(spec: &RunSpec, scene: Scene, probe_history: bool, wall_history: bool) -> Result<Outcome, CliError> {
    run_scene_with(spec, scene, Recording { probe_history, wall_history, ..Recording::default() })
}

/// A progress bar over the simulated time that stays hidden for the first
/// [`PROGRESS_AFTER`] seconds, then draws on stderr (only if stderr is a terminal).
struct Progress {
    bar: indicatif::ProgressBar,
    start: Instant,
    last: Instant,
    after: f64,
    t0: f64,
    span: f64,
    shown: bool,
    calls: u32,
}

impl Progress {
    const STEPS: u64 = 1000;

    fn new(t0: f64, t_end: f64) -> Self {
        let bar = indicatif::ProgressBar::with_draw_target(Some(Self::STEPS), indicatif::ProgressDrawTarget::hidden());
        if let Ok(style) = indicatif::ProgressStyle::with_template("{elapsed_precise} [{wide_bar}] {percent:>3}% t = {msg} (eta {eta})") {
            bar.set_style(style.progress_chars("=> "));
        }
        // The delay can be set (in seconds) for a check of the bar on a terminal.
        let after = match std::env::var("SPHBLAST_PROGRESS_AFTER") {
            Ok(v) => match v.trim().parse::<f64>() {
                Ok(x) if x.is_finite() && x >= 0.0 => x,
                _ => {
                    eprintln!(
                        "warning: SPHBLAST_PROGRESS_AFTER = {v:?} is not a number of seconds >= 0; the bar appears after {PROGRESS_AFTER} s"
                    );
                    PROGRESS_AFTER
                }
            },
            Err(_) => PROGRESS_AFTER,
        };
        let now = Instant::now();
        Progress { bar, start: now, last: now, after, t0, span: t_end - t0, shown: false, calls: 0 }
    }

    /// After a substep at time t; looks at the clock every 16 calls and redraws at most 10
    /// times a second.
    fn tick(&mut self, t: f64) {
        self.calls = self.calls.wrapping_add(1);
        if !self.calls.is_multiple_of(16) {
            return;
        }
        let now = Instant::now();
        if now.duration_since(self.start).as_secs_f64() < self.after || (self.shown && now.duration_since(self.last).as_secs_f64() < 0.1) {
            return;
        }
        self.last = now;
        if !self.shown {
            self.shown = true;
            self.bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
        let f = if self.span > 0.0 { ((t - self.t0) / self.span).clamp(0.0, 1.0) } else { 1.0 };
        self.bar.set_message(format!("{t:.4e} s"));
        self.bar.set_position((f * Self::STEPS as f64) as u64);
    }

    fn finish(self) {
        self.bar.finish_and_clear();
    }
}

fn run_scene_with(spec: &RunSpec, scene: Scene, rec: Recording) -> Result<Outcome, CliError> {
    let (probe_history, wall_history) = (rec.probe_history, rec.wall_history);
    let mut sim = Simulation::new(scene.setup.clone(), spec.config).map_err(rename_field)?;
    sim.set_step_budget(spec.max_steps);
    let threads = match spec.threads {
        Some(n) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| CliError::Failed(format!("cannot start {n} threads: {e}")))?;
            sim.set_thread_pool(Some(Arc::new(pool)));
            n
        }
        None => rayon::current_num_threads(),
    };
    if let Some(e) = spec.charge_energy.or(scene.charge_energy) {
        let material = scene.charge_material.ok_or_else(|| CliError::Failed(format!("scene {} has no charge", spec.kind.name())))?;
        sim.deposit_energy(material, e)?;
    }
    for w in sim.paper_frame_warning().into_iter().chain(scene.spacing_warning()) {
        eprintln!("warning: {w}");
    }
    if spec.kind.is_si() {
        for (k, x, edge) in probes::inside_charge(&sim, &scene.probes) {
            eprintln!(
                "warning: probe {} at {} m lies inside the charge, whose edge is at {} m at the start: it reads the charge's own gas, not a blast arriving through the air",
                k + 1,
                output::compact(x),
                output::compact(edge)
            );
        }
    }
    let mut probes = probes::probes_at(&sim, &scene.probes, scene.ambient_pressure, probe_history)?;
    let standoff = spec.params.blast.wall_standoff.filter(|_| spec.kind == SceneKind::FreeAir);
    let mut gauge = match standoff {
        Some(_) => Some(probes::wall_gauge(&sim, scene.ambient_pressure, wall_history)?),
        None => None,
    };
    let start = Instant::now();
    let terminal = std::io::IsTerminal::is_terminal(&std::io::stderr());
    if rec.progress && terminal {
        let mut bar = Progress::new(sim.time(), scene.t_end);
        let r = probes::advance_with_gauges_observed(&mut sim, scene.t_end, &mut probes, gauge.as_mut(), &mut |s| bar.tick(s.time()));
        bar.finish();
        r?;
    } else {
        probes::advance_with_gauges(&mut sim, scene.t_end, &mut probes, gauge.as_mut())?;
    }
    let wall_seconds = start.elapsed().as_secs_f64();
    let stats = *sim.stats();
    let drift = sim.drift();
    let p = sim.particles();
    // The run's air, for Sachs scaling of the Kingery-Bulmash curves (sea level: unscaled).
    let air = match &scene.blast {
        Some(rb) => {
            Ambient { pressure: rb.ambient_pressure, sound_speed: (spec.params.gamma * rb.ambient_pressure / rb.ambient_density).sqrt() }
        }
        None => Ambient::sea_level(),
    };
    let (kingery_bulmash, kingery_bulmash_left_out) = {
        let b = &spec.params.blast;
        let tnt_sphere = spec.kind == SceneKind::FreeAir && b.geometry == Geometry::Spherical && b.charge_model == ChargeModel::Tnt;
        if tnt_sphere {
            let (rows, out) = kingery_bulmash_rows(b.charge_mass, &probes, air);
            (Some(rows), Some(out))
        } else {
            (None, None)
        }
    };
    let summary = Summary {
        scene: spec.kind.name(),
        solver: spec.config.solver.name(),
        mode: spec.config.mode.name(),
        order: spec.config.order,
        limiter: spec.config.limiter.name(),
        limited_pairs: stats.limited_pairs,
        kernel: spec.config.kernel.name(),
        particles: spec.params.particles,
        layout: scene.layout.map(Layout::name),
        particle_count: p.len(),
        active_particles: p.active_count(),
        steps: stats.steps,
        t_end: scene.t_end,
        time: sim.time(),
        wall_seconds,
        l1: diagnostics::l1_errors(&sim, &scene.reference, scene.window_at(sim.time())),
        reference_failure: match &scene.reference {
            Reference::Radial(r) => r.failure(),
            _ => None,
        },
        eps_overshoot: diagnostics::contact_eps_overshoot(&sim, &scene.reference),
        contact_particles: diagnostics::contact_width(&sim, &scene.reference),
        mass_drift: drift.mass,
        momentum_drift: drift.momentum,
        energy_drift: drift.energy,
        clipped_pairs: stats.clipped_pairs,
        pressure_floors: stats.pressure_floors,
        resorts: stats.resorts,
        dt_first: stats.dt_first,
        dt_last: stats.dt_last,
        interface_positions: sim.interface_positions(),
        cfl: spec.config.cfl,
        eta: spec.config.eta,
        volume_limit: spec.config.volume_limit,
        gamma: spec.kind.effective_gamma(spec.params.gamma),
        threads,
        window: scene.window_at(sim.time()),
        reference: reference_name(&scene.reference),
        riemann: (spec.kind == SceneKind::Riemann).then_some(spec.params.riemann),
        charge: (spec.kind == SceneKind::Charge).then_some(spec.params.charge),
        charge_energy: spec.charge_energy.or(scene.charge_energy),
        deposited_energy: sim.deposited_energy(),
        piston_velocity: match &scene.reference {
            Reference::Piston(p) => Some(p.velocity),
            _ => None,
        },
        wall_pressure: match &scene.reference {
            Reference::Piston(_) => sim.wall_pressure(Side::Left),
            _ => None,
        },
        wall_pressure_exact: match &scene.reference {
            Reference::Piston(p) => Some(p.wall_pressure()),
            _ => None,
        },
        probes: probes.iter().map(BlastProbe::summary).collect(),
        kingery_bulmash,
        kingery_bulmash_left_out,
        wall: match (standoff, &gauge) {
            (Some(r0), Some(g)) => {
                let b = &spec.params.blast;
                let tnt_sphere = b.geometry == Geometry::Spherical && b.charge_model == ChargeModel::Tnt;
                let kb = if tnt_sphere { KingeryBulmash::reflected_in(b.charge_mass, r0, air).ok() } else { None };
                let load = sim.wall_load(Side::Right);
                let position = match sim.boundaries().right {
                    sphblast::boundary::End::Wall { position, .. } => position,
                    sphblast::boundary::End::Free => f64::NAN,
                };
                Some(WallSummary {
                    standoff: r0,
                    wall_position: position,
                    wall_pressure: load.pressure,
                    wall_peak_pressure: g.peak_pressure(),
                    wall_peak_overpressure: g.peak_overpressure(),
                    wall_impulse: g.impulse(),
                    wall_arrival_time: g.arrival_time(),
                    wall_work: load.work,
                    kb_reflected_overpressure: kb.map(|k| k.0),
                    kb_reflected_impulse: kb.map(|k| k.1),
                    peak_ratio: kb.map(|k| g.peak_overpressure() / k.0),
                    impulse_ratio: kb.filter(|_| g.phase_ended()).map(|k| g.impulse() / k.1),
                })
            }
            _ => None,
        },
        geometry: sim.geometry().name(),
        blast: scene.blast.clone(),
        shock_radius: match scene.reference {
            Reference::Sedov(_) => scenes::measured_shock_radius(&sim, scene.ambient_pressure),
            _ => None,
        },
        shock_radius_exact: match &scene.reference {
            Reference::Sedov(s) => Some(s.shock_radius(sim.time() - scene.setup.time)),
            _ => None,
        },
        particle_steps: stats.particle_steps,
        version: env!("CARGO_PKG_VERSION"),
        build: super::machine::build_profile(),
    };
    Ok(Outcome { scene, sim, summary, probes, wall: gauge, air })
}

/// The human summary printed by `run`.
pub fn human_summary(s: &Summary) -> String {
    let order = if s.order == 2 { format!("order 2 ({})", s.limiter) } else { "order 1".to_string() };
    let mut out = format!(
        "{} | solver {} | {order} | mode {} | kernel {} | N = {} ({} particles, {} active)\n",
        s.scene, s.solver, s.mode, s.kernel, s.particles, s.particle_count, s.active_particles
    );
    out += &format!(
        "t_end = {}: {} steps in {:.3} s wall ({} thread{})\n",
        output::num(s.t_end),
        s.steps,
        s.wall_seconds,
        s.threads,
        if s.threads == 1 { "" } else { "s" }
    );
    match &s.l1 {
        Some(l) => {
            // (NaN: no L1 of that variable, e.g. ε against Sedov.)
            let e4 = |x: f64| if x.is_finite() { format!("{x:.4e}") } else { "–".to_string() };
            out += &format!("L1 ({}): rho {}  u {}  p {}  eps {}", s.reference, e4(l.rho), e4(l.u), e4(l.p), e4(l.eps));
            if let Some(o) = s.eps_overshoot {
                out += &format!("  | eps overshoot {:.2} %", 100.0 * o);
            }
            out += "\n";
        }
        None if s.reference == "none" => out += "L1: no reference for this scene\n",
        None if s.reference_failure.is_some() => {
            out += &format!("L1: none (the reference solver failed: {})\n", s.reference_failure.as_deref().unwrap_or_default())
        }
        None => {
            out += &format!("L1: none (no reference at this end time, or no particle in the window [{}, {}])\n", s.window.0, s.window.1)
        }
    }
    out += &format!(
        "drift: mass {:.2e}  momentum {:.2e}  energy {:.2e} | clipped pairs {} | pressure floors {}\n",
        s.mass_drift, s.momentum_drift, s.energy_drift, s.clipped_pairs, s.pressure_floors
    );
    if let (Some(p), Some(pe)) = (s.wall_pressure, s.wall_pressure_exact) {
        let rel = if pe > 0.0 { format!(", {:+.3} %", 100.0 * (p / pe - 1.0)) } else { String::new() };
        out += &format!("wall pressure {p:.6} (exact {pe:.6}{rel})\n");
    }
    if let (Some(r), Some(re)) = (s.shock_radius, s.shock_radius_exact) {
        out += &format!("shock radius {} (exact {}, {:+.3} %)\n", output::num(r), output::num(re), 100.0 * (r / re - 1.0));
    }
    let full = s.steps * s.active_particles as u64;
    if s.particle_steps < full {
        out += &format!(
            "active front: {} particle-steps computed of {} (steps x particles), {:.1} %\n",
            s.particle_steps,
            full,
            100.0 * s.particle_steps as f64 / full as f64
        );
    }
    if !s.interface_positions.is_empty() {
        let xs: Vec<String> = s.interface_positions.iter().map(|x| format!("{x:.6}")).collect();
        out += &format!("interfaces at x = {}\n", xs.join(", "));
    }
    out
}

/// `--probe-dt`: finite, > 0, and at most [`MAX_PROBE_ROWS`] rows over the run.
fn check_probe_dt(dt: f64, t0: f64, t_end: f64) -> Result<(), CliError> {
    let span = t_end - t0;
    if !(dt.is_finite() && dt > 0.0 && span / dt < MAX_PROBE_ROWS) {
        return Err(SolverError::invalid(
            "probe-dt",
            dt,
            format!("> 0 and finite, at least (t_end - t0)/{MAX_PROBE_ROWS:e} = {:e} s for this run", span / MAX_PROBE_ROWS),
        )
        .into());
    }
    Ok(())
}

pub fn run_command(a: &RunArgs) -> Result<(), CliError> {
    let spec = RunSpec::from_args(a)?;
    spec.validate()?;
    let json_to_stdout = a.summary_json.as_deref() == Some(std::path::Path::new("-"));
    // Fail on unwritable outputs before a possibly long run.
    for p in [&a.out, &a.probe_csv, &a.wall_csv].into_iter().flatten() {
        output::check_output_path(p)?;
    }
    if let Some(p) = a.summary_json.as_ref().filter(|_| !json_to_stdout) {
        output::check_output_path(p)?;
    }
    if let Some(p) = &a.plot {
        output::check_output_path(p)?;
        if !p.extension().is_some_and(|e| e.eq_ignore_ascii_case("png")) {
            return Err(CliError::Usage(format!("--plot {}: the file name must end in .png", p.display())));
        }
    }
    if a.probe_dt.is_some() && a.probe_csv.is_none() && a.wall_csv.is_none() {
        return Err(CliError::Usage("--probe-dt applies only with --probe-csv or --wall-csv".into()));
    }
    let rec = Recording {
        probe_history: a.probe_csv.is_some(),
        wall_history: a.wall_csv.is_some(),
        default_probes: true,
        progress: !a.no_progress,
    };
    if let Some(dt) = a.probe_dt {
        // The end time is known once the scene is built; check what can be checked before.
        let scene = scenes::build(spec.kind, &spec.params).map_err(rename_field)?;
        check_probe_dt(dt, scene.setup.time, scene.t_end)?;
    }
    let outcome = execute_recording(&spec, rec)?;
    // With the summary on stdout everything else goes to stderr.
    let mut text = String::new();
    text += &human_summary(&outcome.summary);
    if !outcome.probes.is_empty() {
        let si = spec.kind.is_si();
        text += &output::probe_table(&outcome.probes, outcome.sim.geometry(), si);
        text += &kingery_bulmash_table(
            outcome.summary.kingery_bulmash.as_deref().unwrap_or_default(),
            outcome.summary.kingery_bulmash_left_out.as_deref().unwrap_or_default(),
            outcome.air,
        );
    }
    if let Some(w) = &outcome.summary.wall {
        text += &wall_line(w);
    }
    let say = |s: &str| if json_to_stdout { eprint!("{s}") } else { output::say(s) };
    say(&text);
    let t0 = outcome.scene.setup.time;
    if let Some(p) = &a.probe_csv {
        output::write_probe_csv(p, &outcome.probes, a.probe_dt.map(|dt| (t0, dt)))?;
        say(&format!("wrote {}\n", p.display()));
    }
    if let (Some(p), Some(g)) = (&a.wall_csv, &outcome.wall) {
        output::write_wall_csv(p, g, a.probe_dt.map(|dt| (t0, dt)))?;
        say(&format!("wrote {}\n", p.display()));
    }
    if let Some(p) = &a.out {
        output::write_csv(p, &outcome.sim, &outcome.scene)?;
        say(&format!("wrote {}\n", p.display()));
    }
    if let Some(p) = &a.summary_json {
        if json_to_stdout {
            output::print_json(&outcome.summary)?;
        } else {
            output::write_json(p, &outcome.summary)?;
            say(&format!("wrote {}\n", p.display()));
        }
    }
    if let Some(p) = &a.plot {
        output::write_plot(p, &outcome)?;
        say(&format!("wrote {}\n", p.display()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The run path of the command line on a scene with probes: the charge scene with probes
    /// at 0.5 and 1.0 m set by hand.
    #[test]
    fn a_scene_with_probes_reports_them_in_the_summary_and_the_csv() {
        let mut spec = RunSpec::new(SceneKind::Charge, RiemannSolverKind::Hll, Mode::Corrected, 1, 200);
        spec.params.t_end = Some(1.5e-4);
        spec.charge_energy = Some(1e8);
        let mut scene = scenes::build(spec.kind, &spec.params).unwrap();
        scene.probes = vec![0.5, 1.0];
        let o = run_scene(&spec, scene, true, false).unwrap();
        let v = serde_json::to_value(&o.summary).unwrap();
        let probes = v["probes"].as_array().unwrap();
        assert_eq!(probes.len(), 2);
        for (p, x) in probes.iter().zip([0.5, 1.0]) {
            assert_eq!(p.as_object().unwrap().len(), 11, "{p}");
            assert_eq!(p["position"], x);
            // Planar Sedov at 1e8 J/m2 reaches 0.5 m at 28.7 us and 1 m at 81.2 us (this run:
            // 27.9 and 80.9 us) behind a shock of 1.4e8 and 6.9e7 Pa.
            let ta = p["arrival_time"].as_f64().unwrap();
            assert!(ta > 2.0e-5 && ta < 1.0e-4, "{p}");
            assert_eq!(p["positive_duration"].as_f64().unwrap(), 1.5e-4 - ta);
            assert!(p["peak_overpressure"].as_f64().unwrap() > 5e7, "{p}");
            assert!(p["impulse"].as_f64().unwrap() > 1e3, "{p}");
        }
        assert!(probes[0]["arrival_time"].as_f64() < probes[1]["arrival_time"].as_f64());
        assert_eq!(o.probes[0].history().len() as u64, o.summary.steps + 1);
        let table = output::probe_table(&o.probes, o.sim.geometry(), true);
        assert_eq!(table.lines().count(), 4, "{table}");
        assert!(table.contains("running"), "{table}");
    }

    #[test]
    fn probe_history_of_a_scene_without_probes_is_a_usage_error() {
        let spec = RunSpec::new(SceneKind::Sod, RiemannSolverKind::Hll, Mode::Corrected, 1, 50);
        let e = execute_with(&spec, true).err().expect("an error");
        assert!(matches!(&e, CliError::Usage(m) if m.contains("--probe-csv") && m.contains("sod")), "{e}");
        let o = execute(&spec).unwrap();
        assert!(o.probes.is_empty());
        assert!(serde_json::to_value(&o.summary).unwrap().get("probes").is_none());
    }

    /// `sphblast run` gives a scene without probes the FMU's eight automatic ones: for sod
    /// the midpoints of eighths of its window [0, 1], for charge of (charge.width, tube.length).
    #[test]
    fn scenes_without_probes_get_the_fmu_probe_positions() {
        let rec = Recording { probe_history: true, default_probes: true, ..Recording::default() };
        let spec = RunSpec::new(SceneKind::Sod, RiemannSolverKind::Hll, Mode::Corrected, 1, 50);
        let o = execute_recording(&spec, rec).unwrap();
        let xs: Vec<f64> = o.probes.iter().map(BlastProbe::position).collect();
        assert_eq!(xs, (0..8).map(|k| (k as f64 + 0.5) / 8.0).collect::<Vec<_>>());
        assert_eq!(o.probes[0].history().len() as u64, o.summary.steps + 1);
        let mut spec = RunSpec::new(SceneKind::Charge, RiemannSolverKind::Hll, Mode::Corrected, 1, 40);
        spec.params.t_end = Some(2e-5);
        let o = execute_recording(&spec, rec).unwrap();
        let (w, l) = (spec.params.charge.width, spec.params.charge.tube_length);
        let xs: Vec<f64> = o.probes.iter().map(BlastProbe::position).collect();
        assert_eq!(xs, (0..8).map(|k| sphblast::scenes::auto_probe(k, w, l)).collect::<Vec<_>>());
        assert_eq!(xs[0], w + 0.5 * (l - w) / 8.0);
        // Radial scenes keep their own probes.
        let spec = RunSpec::new(SceneKind::Sedov, RiemannSolverKind::Hll, Mode::Corrected, 1, 20);
        let own = scenes::build(spec.kind, &spec.params).unwrap().probes;
        let o = execute_recording(&spec, Recording { default_probes: true, ..Recording::default() }).unwrap();
        assert_eq!(o.probes.iter().map(BlastProbe::position).collect::<Vec<_>>(), own);
    }

    #[test]
    fn probe_dt_must_be_positive_and_give_a_bounded_number_of_rows() {
        for dt in [0.0, -1e-6, f64::NAN, f64::INFINITY, 1e-12] {
            let e = check_probe_dt(dt, 0.0, 1e-3).unwrap_err().to_string();
            assert!(e.contains("probe-dt") && e.contains("> 0 and finite") && e.contains("1e-10 s"), "{dt}: {e}");
        }
        assert!(check_probe_dt(1e-6, 0.0, 1e-3).is_ok());
    }
}
