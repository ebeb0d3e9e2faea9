//! CSV, JSON and PNG outputs of a run.

use super::CliError;
use super::run::{Outcome, Summary};
use sphblast::particles::Role;
use sphblast::plot::{Series, plot_profiles};
use sphblast::scenes::Scene;
use sphblast::simulation::Simulation;
use std::io::Write;
use std::path::Path;

/// Header of the particle CSV (the public interface: keep it).
pub const CSV_HEADER: &str = "x,rho,u,p,eps,m,h,material,rho_ref,u_ref,p_ref,eps_ref";

/// Shortest round-trip decimal, in exponent form for very small or large magnitudes.
pub fn num(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-4..1e16).contains(&a) { format!("{v}") } else { format!("{v:e}") }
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
    Ok(())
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

#[cfg(test)]
mod tests {
    use super::num;

    #[test]
    fn numbers() {
        assert_eq!(num(0.0), "0");
        assert_eq!(num(0.125), "0.125");
        assert_eq!(num(101325.0), "101325");
        assert_eq!(num(1e-10), "1e-10");
        assert_eq!(num(-2.5e20), "-2.5e20");
        assert_eq!(num(0.1 + 0.2).parse::<f64>().unwrap(), 0.1 + 0.2);
    }
}
