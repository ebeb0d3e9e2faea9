//! CSV, JSON and PNG outputs of a run.

use super::CliError;
use super::plot::{Series, plot_profiles};
use super::run::{Outcome, Summary};
use sphblast::geometry::Geometry;
use sphblast::particles::Role;
use sphblast::probes::BlastProbe;
use sphblast::scenes::Scene;
use sphblast::simulation::Simulation;
use std::io::Write;
use std::path::Path;

/// Header of the particle CSV (the public interface: keep it).
pub const CSV_HEADER: &str = "x,rho,u,p,eps,m,h,material,rho_ref,u_ref,p_ref,eps_ref";

/// Shortest round-trip decimal, in exponent form for very small or large magnitudes
/// ([`sphblast::error::shown`]).
pub fn num(v: f64) -> String {
    sphblast::error::shown(v)
}

/// A number for a table column: 6 significant digits, trailing zeros dropped, in exponent
/// form below 1e-4 or from 1e6 on (an automatic probe at 0.6205871442264471 m shows as
/// 0.620587; what was computed stays in the JSON and CSV outputs at full precision).
pub fn compact(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if !(1e-4..1e6).contains(&a) {
        let s = format!("{v:.5e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        return format!("{m}e{e}");
    }
    let decimals = (5 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

/// Fail early if `path` cannot be created (missing directory, or a directory itself).
pub fn check_output_path(path: &Path) -> Result<(), CliError> {
    if path.is_dir() {
        return Err(CliError::Usage(format!("{} is a directory, not a file name", path.display())));
    }
    if let Some(dir) = path.parent()
        && !dir.as_os_str().is_empty()
        && !dir.is_dir()
    {
        return Err(CliError::Usage(format!("cannot write {}: directory {} does not exist", path.display(), dir.display())));
    }
    // Open it for writing (without truncating an existing file; a file created only for the
    // test is removed again): a read-only place or a missing permission shows now, not
    // after the run.
    let existed = path.exists();
    match std::fs::OpenOptions::new().write(true).create(true).truncate(false).open(path) {
        Ok(_) if !existed => {
            let _ = std::fs::remove_file(path);
            Ok(())
        }
        Ok(_) => Ok(()),
        Err(e) => Err(CliError::Usage(format!("cannot write {}: {e}", path.display()))),
    }
}

fn write_file(path: &Path, f: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<(), CliError> {
    let file = std::fs::File::create(path).map_err(|e| CliError::io(path, e))?;
    let mut w = std::io::BufWriter::new(file);
    f(&mut w).and_then(|_| w.flush()).map_err(|e| CliError::io(path, e))
}

/// One row per particle (active and frozen buffers, in x order); the reference columns are
/// empty where the scene has no reference at this time (or it is not finite).
pub fn write_csv(path: &Path, sim: &Simulation, scene: &Scene) -> Result<(), CliError> {
    let p = sim.particles();
    let t = sim.time();
    write_file(path, |w| {
        writeln!(w, "{CSV_HEADER}")?;
        for i in 0..p.len() {
            let x = p.x[i][0];
            write!(
                w,
                "{},{},{},{},{},{},{},{},",
                num(x),
                num(p.rho[i]),
                num(p.u[i][0]),
                num(sim.pressure(i)),
                num(p.eps(i)),
                num(p.m[i]),
                num(sim.smoothing_length(i)),
                p.material[i]
            )?;
            match scene.reference.sample(x, t).filter(|r| [r.rho, r.u, r.p, r.eps].iter().all(|v| v.is_finite())) {
                Some(r) => writeln!(w, "{},{},{},{}", num(r.rho), num(r.u), num(r.p), num(r.eps))?,
                None => writeln!(w, ",,,")?,
            }
        }
        Ok(())
    })
}

pub fn write_json(path: &Path, summary: &Summary) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(summary).map_err(|e| CliError::Failed(format!("JSON summary: {e}")))?;
    write_file(path, |w| writeln!(w, "{text}"))
}

/// The summary JSON on stdout (`--summary-json -`); a reader that closed the pipe early
/// (`| head`) is not an error.
pub fn print_json(summary: &Summary) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(summary).map_err(|e| CliError::Failed(format!("JSON summary: {e}")))?;
    stdout(&format!("{text}\n")).map_err(|e| CliError::io(Path::new("stdout"), e))
}

/// Whether a write to stdout found the pipe closed (then nothing more is written there).
static STDOUT_CLOSED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Writes `s` to stdout. A pipe closed by its reader (`sphblast scenes | head -1`) ends the
/// printing, quietly, and not the command: the files it writes are still written (Rust's
/// `print!` would panic there). Other write errors are returned.
pub fn stdout(s: &str) -> std::io::Result<()> {
    use std::sync::atomic::Ordering::Relaxed;
    if STDOUT_CLOSED.load(Relaxed) {
        return Ok(());
    }
    let mut out = std::io::stdout().lock();
    match out.write_all(s.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            STDOUT_CLOSED.store(true, Relaxed);
            Ok(())
        }
        r => r,
    }
}

/// [`stdout`] for the human-readable lines, whose loss (a full disk behind a redirection)
/// is reported on stderr but does not fail the command.
pub fn say(s: &str) {
    if let Err(e) = stdout(s) {
        eprintln!("warning: writing to stdout: {e}");
    }
}

/// The times t0 + k dt (k = 0, 1, ...) up to `t_last` (a time within 1e-9 dt past it
/// counts as reached, so that an end time that is a multiple of dt gets its row).
pub fn grid_times(t0: f64, dt: f64, t_last: f64) -> Vec<f64> {
    let n = ((t_last - t0) / dt + 1e-9).floor().max(0.0) as usize;
    // (t_last itself where the grid's last time rounds past it: 0.21, not 0.21000000000000002.)
    (0..=n).map(|k| (t0 + k as f64 * dt).min(t_last)).collect()
}

/// Linear interpolation of a history (t, p) at the increasing times `ts`, held constant
/// beyond its first and last sample.
pub fn resample(history: &[(f64, f64)], ts: &[f64]) -> Vec<f64> {
    let mut j = 0;
    ts.iter()
        .map(|&t| {
            while j + 1 < history.len() && history[j + 1].0 < t {
                j += 1;
            }
            match (history.get(j), history.get(j + 1)) {
                (Some(&(ta, pa)), Some(&(tb, pb))) if t > ta => {
                    if t >= tb {
                        pb
                    } else {
                        pa + (pb - pa) * (t - ta) / (tb - ta)
                    }
                }
                (Some(&(_, pa)), _) => pa,
                (None, _) => f64::NAN,
            }
        })
        .collect()
}

/// Title of a profile plot.
pub fn plot_title(s: &Summary) -> String {
    format!("{}: {} solver, {} mode, N = {} ({} particles), t = {}", s.scene, s.solver, s.mode, s.particles, s.particle_count, s.time)
}

/// The four profiles: active particles as dots, frozen buffers as grey dots, the reference
/// (sampled at 2001 points over the particles' extent) as a line.
pub fn write_plot(path: &Path, o: &Outcome) -> Result<(), CliError> {
    let sim = &o.sim;
    let p = sim.particles();
    let mut active = (Vec::new(), [Vec::new(), Vec::new(), Vec::new(), Vec::new()]);
    let mut frozen = (Vec::new(), [Vec::new(), Vec::new(), Vec::new(), Vec::new()]);
    for i in 0..p.len() {
        let s = if p.role[i] == Role::Active { &mut active } else { &mut frozen };
        s.0.push(p.x[i][0]);
        s.1[0].push(p.rho[i]);
        s.1[1].push(p.u[i][0]);
        s.1[2].push(sim.pressure(i));
        s.1[3].push(p.eps(i));
    }
    let mut series = vec![Series::points(format!("SPH ({})", o.summary.solver), active.0, active.1).with_color((31, 119, 180))];
    if !frozen.0.is_empty() {
        series.push(Series::points("frozen buffer", frozen.0, frozen.1).with_color((150, 150, 150)));
    }
    if p.len() >= 2 {
        let (a, b) = (p.x[0][0], p.x[p.len() - 1][0]);
        let t = sim.time();
        let k = 2001;
        let mut xs = Vec::with_capacity(k);
        let mut ys = [Vec::with_capacity(k), Vec::with_capacity(k), Vec::with_capacity(k), Vec::with_capacity(k)];
        for j in 0..k {
            let x = a + (b - a) * j as f64 / (k - 1) as f64;
            if let Some(r) = o.scene.reference.sample(x, t) {
                xs.push(x);
                ys[0].push(r.rho);
                ys[1].push(r.u);
                ys[2].push(r.p);
                ys[3].push(r.eps);
            }
        }
        if !xs.is_empty() {
            let label = if o.summary.reference == "exact_riemann" { "exact" } else { "reference" };
            series.push(Series::line(label, xs, ys).with_color((214, 39, 40)));
        }
    }
    plot_profiles(path, &plot_title(&o.summary), &series)?;
    Ok(())
}

/// The probe table printed after a run: one row per probe, SI units in the header.
///
/// `si`: the scene is in SI units (charge, free_air), so the columns name them; the
/// dimensionless scenes' columns are in the units of their inputs and name none.
pub fn probe_table(probes: &[BlastProbe], geometry: Geometry, si: bool) -> String {
    let Some(first) = probes.first() else { return String::new() };
    let u = |name: &str, unit: &str| if si { format!("{name} [{unit}]") } else { name.to_string() };
    let pos = u(if geometry.is_radial() { "r" } else { "x" }, "m");
    let mut out = format!(
        "probes (overpressure = p - p_ambient, p_ambient = {}{}; positive phase: the first one, up to the end time if still going on{}):\n",
        num(first.ambient()),
        if si { " Pa" } else { "" },
        if si { "" } else { "; a dimensionless scene: values in the units of its inputs" }
    );
    out += &format!(
        "{:>5}  {:>10}  {:>22}  {:>16}  {:>21}  {:>14}  {:>7}  {:>18}  {:>20}  {:>21}  {}\n",
        "probe",
        pos,
        u("peak overpressure", "Pa"),
        u("arrival time", "s"),
        u("positive duration", "s"),
        u("impulse", "Pa s"),
        "decay b",
        u("underpressure", "Pa"),
        u("neg. impulse", "Pa s"),
        u("negative duration", "s"),
        "phases (positive, negative)"
    );
    let e = |v: f64| format!("{v:.4e}");
    let dash = || "-".to_string();
    for (k, p) in probes.iter().enumerate() {
        let (arrival, duration, impulse, phase) = if p.arrived() {
            (e(p.arrival_time()), e(p.positive_duration()), e(p.impulse()), if p.phase_ended() { "ended" } else { "running" })
        } else {
            (dash(), dash(), dash(), "not arrived")
        };
        let decay = p.decay_coefficient().map_or_else(dash, |b| format!("{b:.3}"));
        let (under, neg_i, neg_d) = if p.phase_ended() {
            (e(p.peak_underpressure()), e(p.negative_impulse()), e(p.negative_duration()))
        } else {
            (dash(), dash(), dash())
        };
        // The phases' state: a run that ends inside a phase reports it so far.
        let phase = match (phase, p.phase_ended() && !p.negative_phase_ended()) {
            ("ended", true) => "ended, negative running",
            ("ended", false) => "ended, negative ended",
            (other, _) => other,
        };
        out += &format!(
            "{:>5}  {:>10}  {:>22}  {:>16}  {:>21}  {:>14}  {:>7}  {:>18}  {:>20}  {:>21}  {}\n",
            k + 1,
            compact(p.position()),
            e(p.peak_overpressure()),
            arrival,
            duration,
            impulse,
            decay,
            under,
            neg_i,
            neg_d,
            phase
        );
    }
    out
}

/// Header of the probe CSV: `t`, then `p@<position>` per probe (s, Pa).
pub fn probe_csv_header(probes: &[BlastProbe]) -> String {
    std::iter::once("t".to_string()).chain(probes.iter().map(|p| format!("p@{}", num(p.position())))).collect::<Vec<_>>().join(",")
}

/// The pressure histories of the probes, one row per sample time (all probes are sampled at
/// the same times: the start and after every substep). With `grid = Some((t0, dt))` one row
/// per time of [`grid_times`] instead, linearly interpolated ([`resample`]).
pub fn write_probe_csv(path: &Path, probes: &[BlastProbe], grid: Option<(f64, f64)>) -> Result<(), CliError> {
    let n = probes.first().map_or(0, |p| p.history().len());
    if let Some(p) = probes.iter().find(|p| p.history().len() != n || !p.records()) {
        return Err(CliError::Failed(format!("probe at {} has no complete pressure history", num(p.position()))));
    }
    if let Some((t0, dt)) = grid {
        let t_last = probes.first().and_then(|p| p.history().last()).map_or(t0, |h| h.0);
        let ts = grid_times(t0, dt, t_last);
        let cols: Vec<Vec<f64>> = probes.iter().map(|p| resample(p.history(), &ts)).collect();
        return write_file(path, |w| {
            writeln!(w, "{}", probe_csv_header(probes))?;
            for (i, t) in ts.iter().enumerate() {
                write!(w, "{}", num(*t))?;
                for c in &cols {
                    write!(w, ",{}", num(c[i]))?;
                }
                writeln!(w)?;
            }
            Ok(())
        });
    }
    write_file(path, |w| {
        writeln!(w, "{}", probe_csv_header(probes))?;
        for i in 0..n {
            write!(w, "{}", num(probes[0].history()[i].0))?;
            for p in probes {
                write!(w, ",{}", num(p.history()[i].1))?;
            }
            writeln!(w)?;
        }
        Ok(())
    })
}

/// Write the wall gauge's pressure history (t, p) as CSV: one row per sample, or with
/// `grid = Some((t0, dt))` one per time of [`grid_times`] ([`resample`]).
pub fn write_wall_csv(path: &Path, gauge: &BlastProbe, grid: Option<(f64, f64)>) -> Result<(), CliError> {
    if !gauge.records() {
        return Err(CliError::Failed("the wall gauge kept no pressure history".into()));
    }
    let rows: Vec<(f64, f64)> = match grid {
        Some((t0, dt)) => {
            let ts = grid_times(t0, dt, gauge.history().last().map_or(t0, |h| h.0));
            let ps = resample(gauge.history(), &ts);
            ts.into_iter().zip(ps).collect()
        }
        None => gauge.history().to_vec(),
    };
    write_file(path, |w| {
        writeln!(w, "t,p")?;
        for (t, p) in &rows {
            writeln!(w, "{},{}", num(*t), num(*p))?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn compact_numbers_keep_six_significant_digits() {
        for (v, s) in [
            (0.6205871442264471, "0.620587"),
            (1.2411742884528942, "1.24117"),
            (10.0, "10"),
            (2.5, "2.5"),
            (123456.7, "123457"),
            (1234567.0, "1.23457e6"),
            (5e-5, "5e-5"),
            (-0.03, "-0.03"),
            (0.0, "0"),
        ] {
            assert_eq!(compact(v), s, "{v}");
        }
    }

    use super::{compact, num};

    #[test]
    fn numbers() {
        assert_eq!(num(0.0), "0");
        assert_eq!(num(0.125), "0.125");
        assert_eq!(num(101325.0), "101325");
        assert_eq!(num(1e-10), "1e-10");
        assert_eq!(num(-2.5e20), "-2.5e20");
        assert_eq!(num(0.1 + 0.2).parse::<f64>().unwrap(), 0.1 + 0.2);
    }

    mod probes {
        use super::super::{probe_csv_header, probe_table, write_probe_csv};
        use sphblast::geometry::Geometry;
        use sphblast::probes::BlastProbe;
        use sphblast::state::Primitive;

        const PA: f64 = 1000.0; // the arrival threshold 0.1 % of it is 1

        fn at(p: f64) -> Primitive {
            Primitive { rho: 1.0, u: 0.0, p, eps: 1.0 }
        }

        /// Three probes sampled at t = 0, 1, 3: one whose phase ends (arrival 0.5, end 2,
        /// impulse 1.75), one still in it (arrival 0.5, impulse 0.75 + 4), one not reached.
        fn three() -> Vec<BlastProbe> {
            let series: [(f64, [f64; 3]); 3] = [(0.5, [0.0, 2.0, -2.0]), (1.0, [0.0, 2.0, 2.0]), (2.5, [0.0, 0.5, 0.25])];
            series
                .iter()
                .map(|(x, d)| {
                    let mut p = BlastProbe::start(*x, PA, 0.0, at(PA + d[0]), true).unwrap();
                    p.observe(1.0, at(PA + d[1]));
                    p.observe(3.0, at(PA + d[2]));
                    p
                })
                .collect()
        }

        #[test]
        fn table_has_one_row_per_probe_with_si_units() {
            let t = probe_table(&three(), Geometry::Spherical, true);
            let lines: Vec<&str> = t.lines().collect();
            assert_eq!(lines.len(), 5, "{t}");
            assert!(lines[0].contains("p_ambient = 1000 Pa"), "{t}");
            for h in ["r [m]", "peak overpressure [Pa]", "arrival time [s]", "positive duration [s]", "impulse [Pa s]"] {
                assert!(lines[1].contains(h), "{h} not in {}", lines[1]);
            }
            let cells = |l: &str| l.split_whitespace().map(String::from).collect::<Vec<_>>();
            // Probe 1: the negative phase runs from t = 2 to 3 (Δp = −2 there): impulse 1,
            // underpressure 2; its positive phase (i / (P T) = 1.75 / 3 > 1/2) is fuller than a
            // triangle, so b < 0.
            let b1 = format!("{:.3}", sphblast::probes::friedlander_decay(1.75 / 3.0).unwrap());
            assert!(b1.starts_with('-'), "{b1}");
            assert_eq!(
                cells(lines[2]),
                [
                    "1",
                    "0.5",
                    "2.0000e0",
                    "5.0000e-1",
                    "1.5000e0",
                    "1.7500e0",
                    &b1,
                    "2.0000e0",
                    "1.0000e0",
                    "1.0000e0",
                    "ended,",
                    "negative",
                    "running"
                ]
            );
            assert_eq!(cells(lines[3]), ["2", "1", "2.0000e0", "5.0000e-1", "2.5000e0", "4.7500e0", "-", "-", "-", "-", "running"]);
            assert_eq!(cells(lines[4]), ["3", "2.5", "5.0000e-1", "-", "-", "-", "-", "-", "-", "-", "not", "arrived"]);
            assert!(probe_table(&three(), Geometry::Planar, true).lines().nth(1).unwrap().contains("x [m]"));
            // A dimensionless scene names no units.
            let t = probe_table(&three(), Geometry::Planar, false);
            assert!(!t.contains("[Pa]") && !t.contains("[m]") && t.contains("units of its inputs"), "{t}");
            assert_eq!(probe_table(&[], Geometry::Planar, true), "");
        }

        #[test]
        fn json_has_exactly_the_eleven_fields() {
            let v = serde_json::to_value(three().iter().map(BlastProbe::summary).collect::<Vec<_>>()).unwrap();
            let a = v.as_array().unwrap();
            assert_eq!(a.len(), 3);
            let mut keys: Vec<&str> = a[0].as_object().unwrap().keys().map(|k| k.as_str()).collect();
            keys.sort();
            assert_eq!(
                keys,
                [
                    "arrival_time",
                    "decay_coefficient",
                    "impulse",
                    "negative_duration",
                    "negative_impulse",
                    "negative_phase_ended",
                    "peak_overpressure",
                    "peak_underpressure",
                    "position",
                    "positive_duration",
                    "positive_phase_ended"
                ]
            );
            assert_eq!(a[0]["negative_impulse"], 1.0);
            assert_eq!(a[0]["peak_underpressure"], 2.0);
            assert!(a[0]["decay_coefficient"].as_f64().unwrap() < 0.0);
            assert!(a[1]["decay_coefficient"].is_null());
            assert_eq!(a[1]["negative_duration"], -1.0);
            assert_eq!(a[0]["positive_duration"], 1.5);
            assert_eq!(a[1]["impulse"], 4.75);
            assert_eq!(a[2]["arrival_time"], -1.0);
            assert_eq!(a[2]["positive_duration"], -1.0);
        }

        #[test]
        fn probe_csv_holds_every_history() {
            let d = std::env::temp_dir().join(format!("sphblast-probe-csv-{}", std::process::id()));
            std::fs::create_dir_all(&d).unwrap();
            let path = d.join("probes.csv");
            let pr = three();
            write_probe_csv(&path, &pr, None).unwrap();
            let text = std::fs::read_to_string(&path).unwrap();
            assert_eq!(probe_csv_header(&pr), "t,p@0.5,p@1,p@2.5");
            assert_eq!(text, "t,p@0.5,p@1,p@2.5\n0,1000,1000,1000\n1,1002,1002,1000.5\n3,998,1002,1000.25\n");
            // Probes without a history cannot be written.
            let bare = vec![BlastProbe::start(0.5, PA, 0.0, at(PA), false).unwrap()];
            assert!(write_probe_csv(&path, &bare, None).unwrap_err().to_string().contains("no complete pressure history"));
            // Every 0.5 from 0 to 3: linear between the samples at 0, 1 and 3.
            write_probe_csv(&path, &pr, Some((0.0, 0.5))).unwrap();
            let text = std::fs::read_to_string(&path).unwrap();
            let rows: Vec<&str> = text.lines().collect();
            assert_eq!(rows.len(), 1 + 7, "{text}");
            assert_eq!(rows[1], "0,1000,1000,1000");
            assert_eq!(rows[2], "0.5,1001,1001,1000.25");
            assert_eq!(rows[3], "1,1002,1002,1000.5");
            assert_eq!(rows[4], "1.5,1001,1002,1000.4375");
            assert_eq!(rows[7], "3,998,1002,1000.25");
            std::fs::remove_dir_all(&d).unwrap();
        }
    }
}
