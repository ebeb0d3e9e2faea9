//! Finite-volume reference solver (`sphblast::reference::finite_volume`) and the stored
//! Woodward-Colella reference table `data/reference/woodward_colella.csv`.
//!
//! Default tests (release/test profile, a few seconds in total):
//! - `fv_converges_to_exact_sod`: L1(ρ) against the exact Sod solution at 200/400/800 cells
//!   decreases, with the observed order printed and bounded from below;
//! - `fv_conserves_mass_and_energy_between_walls`: WC between two walls, mass and energy
//!   conserved to round-off;
//! - `stored_table_matches_fresh_run`: the embedded table agrees with a fresh 4000-cell run
//!   within the measured bound (keeps the stored file honest).
//!
//! Ignored (run explicitly, release mode):
//! - `regenerate`: rewrites the table,
//!   `cargo test --release --test woodward_colella_reference -- --ignored regenerate --nocapture`;
//! - `convergence_study`: L1 differences between successive resolutions.

use sphblast::reference::finite_volume::{
    FvBoundary, FvGrid, FvOptions, FvSolution, LimitedVariables, Limiter, WOODWARD_COLELLA_GAMMA, WOODWARD_COLELLA_TIME, solve,
    solve_woodward_colella, woodward_colella_initial, woodward_colella_reference,
};
use sphblast::state::Primitive;
use std::time::Instant;

/// Exact solution of the ideal-gas Riemann problem (Toro Ch. 4), independent of the crate.
struct ExactSod {
    l: [f64; 3],
    r: [f64; 3],
    gamma: f64,
    p_star: f64,
    u_star: f64,
}

impl ExactSod {
    fn new(l: [f64; 3], r: [f64; 3], gamma: f64) -> Self {
        let g = gamma;
        let f = |p: f64, w: [f64; 3]| -> (f64, f64) {
            let c = (g * w[2] / w[0]).sqrt();
            if p > w[2] {
                let a = 2.0 / ((g + 1.0) * w[0]);
                let b = (g - 1.0) / (g + 1.0) * w[2];
                let q = (a / (p + b)).sqrt();
                ((p - w[2]) * q, q * (1.0 - 0.5 * (p - w[2]) / (p + b)))
            } else {
                let pr = p / w[2];
                (2.0 * c / (g - 1.0) * (pr.powf((g - 1.0) / (2.0 * g)) - 1.0), 1.0 / (w[0] * c) * pr.powf(-(g + 1.0) / (2.0 * g)))
            }
        };
        let mut p = 0.5 * (l[2] + r[2]);
        for _ in 0..100 {
            let (fl, dl) = f(p, l);
            let (fr, dr) = f(p, r);
            let p_new = (p - (fl + fr + r[1] - l[1]) / (dl + dr)).max(1e-12);
            let done = (p_new - p).abs() < 1e-15 * p;
            p = p_new;
            if done {
                break;
            }
        }
        let u = 0.5 * (l[1] + r[1]) + 0.5 * (f(p, r).0 - f(p, l).0);
        ExactSod { l, r, gamma, p_star: p, u_star: u }
    }

    /// State at similarity coordinate s = (x − x0)/t, as (ρ, u, p).
    fn sample(&self, s: f64) -> [f64; 3] {
        let g = self.gamma;
        let (ps, us) = (self.p_star, self.u_star);
        // Work on the left side; mirror the right side into it.
        let (w, s, sign) = if s <= us { (self.l, s, 1.0) } else { ([self.r[0], -self.r[1], self.r[2]], -s, -1.0) };
        let us = sign * us;
        let c = (g * w[2] / w[0]).sqrt();
        let out = if ps > w[2] {
            let shock = w[1] - c * ((g + 1.0) / (2.0 * g) * ps / w[2] + (g - 1.0) / (2.0 * g)).sqrt();
            if s <= shock {
                w
            } else {
                let pr = ps / w[2];
                let gr = (g - 1.0) / (g + 1.0);
                [w[0] * (pr + gr) / (gr * pr + 1.0), us, ps]
            }
        } else {
            let head = w[1] - c;
            let c_star = c * (ps / w[2]).powf((g - 1.0) / (2.0 * g));
            let tail = us - c_star;
            if s <= head {
                w
            } else if s >= tail {
                [w[0] * (ps / w[2]).powf(1.0 / g), us, ps]
            } else {
                let k = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * c) * (w[1] - s);
                let rho = w[0] * k.powf(2.0 / (g - 1.0));
                let u = 2.0 / (g + 1.0) * (c + (g - 1.0) / 2.0 * w[1] + s);
                [rho, u, w[2] * k.powf(2.0 * g / (g - 1.0))]
            }
        };
        [out[0], sign * out[1], out[2]]
    }
}

fn sod_initial(x: f64) -> Primitive {
    if x < 0.5 { Primitive { rho: 1.0, u: 0.0, p: 1.0, eps: 2.5 } } else { Primitive { rho: 0.125, u: 0.0, p: 0.1, eps: 2.0 } }
}

#[test]
fn exact_sod_star_state_matches_toro() {
    let e = ExactSod::new([1.0, 0.0, 1.0], [0.125, 0.0, 0.1], 1.4);
    assert!((e.p_star - 0.30313).abs() < 1e-5, "p* = {}", e.p_star);
    assert!((e.u_star - 0.92745).abs() < 1e-5, "u* = {}", e.u_star);
}

/// The test's own exact sampler agrees with the crate's `ExactRiemann` (two independent
/// implementations of Toro Ch. 4).
#[test]
fn exact_sod_matches_crate_exact_riemann() {
    use sphblast::reference::riemann::ExactRiemann;
    use sphblast::riemann::exact::GasSide;
    let e = ExactSod::new([1.0, 0.0, 1.0], [0.125, 0.0, 0.1], 1.4);
    let c = ExactRiemann::new(GasSide::new(1.0, 0.0, 1.0, 1.4), GasSide::new(0.125, 0.0, 0.1, 1.4), 0.5);
    let t = 0.2;
    for k in 0..=200 {
        let x = k as f64 / 200.0;
        let a = e.sample((x - 0.5) / t);
        let b = c.sample(x, t);
        for (va, vb) in [(a[0], b.rho), (a[1], b.u), (a[2], b.p)] {
            assert!((va - vb).abs() < 1e-9, "x = {x}: {a:?} vs {b:?}");
        }
    }
}

#[test]
fn fv_converges_to_exact_sod() {
    let exact = ExactSod::new([1.0, 0.0, 1.0], [0.125, 0.0, 0.1], 1.4);
    let t = 0.2;
    let mut errors = Vec::new();
    for &n in &[200usize, 400, 800] {
        let s = solve(0.0, 1.0, n, sod_initial, 1.4, FvBoundary::Transmissive, FvBoundary::Transmissive, t, 0.8).unwrap();
        assert_eq!(s.time, t);
        let dx = s.dx();
        let mut l1 = [0.0; 3];
        for i in 0..n {
            let e = exact.sample((s.x[i] - 0.5) / t);
            l1[0] += (s.rho[i] - e[0]).abs() * dx;
            l1[1] += (s.u[i] - e[1]).abs() * dx;
            l1[2] += (s.p[i] - e[2]).abs() * dx;
        }
        println!("Sod N = {n:4}: L1(rho) = {:.4e}, L1(u) = {:.4e}, L1(p) = {:.4e}, steps = {}", l1[0], l1[1], l1[2], s.steps);
        errors.push(l1);
    }
    for k in 1..errors.len() {
        let order = (errors[k - 1][0] / errors[k][0]).log2();
        println!("observed order L1(rho) {} -> {}: {order:.3}", 200 << (k - 1), 200 << k);
        // Measured: 0.88 and 0.84 (first order at the contact and shock, as expected).
        assert!(order > 0.75, "observed order {order:.3}");
    }
    // Measured: 2.60e-3 at 200 cells (Toro's MUSCL-Hancock results are of this size).
    assert!(errors[0][0] < 3.0e-3 && errors[2][0] < 1.0e-3, "{errors:?}");
}

#[test]
fn fv_conserves_mass_and_energy_between_walls() {
    let mut g = FvGrid::new(
        0.0,
        1.0,
        1000,
        woodward_colella_initial,
        WOODWARD_COLELLA_GAMMA,
        FvBoundary::Wall,
        FvBoundary::Wall,
        FvOptions::default(),
    )
    .unwrap();
    let t0 = g.totals();
    // Exact initial totals: mass 1, energy (1000·0.1 + 0.01·0.8 + 100·0.1)/(γ − 1).
    assert!((t0[0] - 1.0).abs() < 1e-14);
    assert!((t0[2] - 110.008 / 0.4).abs() < 1e-12 * t0[2]);
    let mut worst = [0.0f64; 2];
    for k in 1..=19 {
        g.advance_to(0.002 * k as f64).unwrap();
        let t = g.totals();
        worst[0] = worst[0].max(((t[0] - t0[0]) / t0[0]).abs());
        worst[1] = worst[1].max(((t[2] - t0[2]) / t0[2]).abs());
    }
    assert_eq!(g.time(), WOODWARD_COLELLA_TIME);
    let s = g.solution();
    let ts = s.totals();
    println!("relative drift over {} steps: mass {:.2e}, energy {:.2e}", g.steps(), worst[0], worst[1]);
    assert!(worst[0] < 1e-12 && worst[1] < 1e-12, "drift {worst:?}");
    assert!(((ts[2] - t0[2]) / t0[2]).abs() < 1e-12);
}

/// A blast in the middle of a closed tube stays mirror symmetric (tests the wall boundary and
/// the left-right symmetry of HLLC and the reconstruction).
#[test]
fn wall_problem_stays_mirror_symmetric() {
    let init = |x: f64| {
        let p = if (x - 0.5).abs() < 0.1 { 1000.0 } else { 0.01 };
        Primitive { rho: 1.0, u: 0.0, p, eps: p / 0.4 }
    };
    let s = solve(0.0, 1.0, 400, init, 1.4, FvBoundary::Wall, FvBoundary::Wall, 0.03, 0.8).unwrap();
    let n = s.cells();
    let mut worst: f64 = 0.0;
    for i in 0..n / 2 {
        let j = n - 1 - i;
        worst = worst.max((s.rho[i] - s.rho[j]).abs() / s.rho[i]);
        worst = worst.max((s.p[i] - s.p[j]).abs() / s.p[i]);
        worst = worst.max((s.u[i] + s.u[j]).abs() / 10.0);
    }
    println!("mirror asymmetry: {worst:.2e}");
    assert!(worst < 1e-9, "asymmetry {worst:.3e}");
}

#[test]
fn csv_round_trip_and_sampling() {
    let s = solve(0.0, 2.0, 50, sod_initial, 1.4, FvBoundary::Wall, FvBoundary::Transmissive, 0.1, 0.8).unwrap();
    let back = FvSolution::from_csv(&s.to_csv("a comment\nover two lines")).unwrap();
    assert_eq!((back.x_min, back.x_max, back.gamma, back.time), (0.0, 2.0, 1.4, 0.1));
    let d = back.l1_difference(&s).unwrap();
    assert!(d.iter().all(|&v| v < 1e-7), "{d:?}");
    // Linear sampling reproduces the cell values at the centres, is clamped outside them and
    // interpolates in between.
    for i in [0, 7, 49] {
        let a = s.sample(s.x[i]);
        assert!((a.rho - s.rho[i]).abs() < 1e-12 && (a.p - s.p[i]).abs() < 1e-12);
        assert!((a.eps - s.p[i] / (0.4 * s.rho[i])).abs() < 1e-12);
        assert_eq!(s.sample_cell(s.x[i]).rho, s.rho[i]);
    }
    assert_eq!(s.sample(-1.0).rho, s.rho[0]);
    assert_eq!(s.sample(5.0).rho, s.rho[49]);
    let mid = s.sample(0.5 * (s.x[20] + s.x[21]));
    assert!((mid.rho - 0.5 * (s.rho[20] + s.rho[21])).abs() < 1e-12);
    assert!(FvSolution::from_csv("x,rho,u,p\n0.5,1,0,1\n").is_err());
    assert!(solve(0.0, 1.0, 1, sod_initial, 1.4, FvBoundary::Wall, FvBoundary::Wall, 0.1, 0.8).is_err());
    assert!(solve(0.0, 1.0, 10, sod_initial, 1.0, FvBoundary::Wall, FvBoundary::Wall, 0.1, 0.8).is_err());
    assert!(solve(0.0, 1.0, 10, sod_initial, 1.4, FvBoundary::Wall, FvBoundary::Wall, 0.1, 1.5).is_err());
}

/// The embedded table is the stored file, with the WC metadata and the known structure.
#[test]
fn stored_table_is_woodward_colella() {
    let r = woodward_colella_reference();
    let file = FvSolution::from_csv(&std::fs::read_to_string(TABLE_PATH).unwrap()).unwrap();
    assert_eq!(*r, file, "embedded table differs from {TABLE_PATH}: rebuild");
    assert_eq!(r.cells(), TABLE_CELLS);
    assert_eq!((r.x_min, r.x_max, r.gamma, r.time), (0.0, 1.0, 1.4, 0.038));
    // Mass is conserved exactly by the walls: it must still be 1 (to the 9 stored digits).
    let t = r.totals();
    assert!((t[0] - 1.0).abs() < 1e-7, "mass {}", t[0]);
    // Energy: 110.008/0.4 initially.
    assert!((t[2] - 275.02).abs() < 1e-5 * 275.02, "energy {}", t[2]);
    // The density maximum of the shell between the two contacts lies at x ≈ 0.78, ≈ 6.45.
    let (xp, rp) = density_peak(&r);
    assert!((0.77..0.79).contains(&xp) && (6.3..6.6).contains(&rp), "peak {rp} at {xp}");
    // Velocity vanishes at both walls (first and last cell centres are Δx/2 from them).
    assert!(r.u[0].abs() < 0.01 && r.u[TABLE_CELLS - 1].abs() < 0.01);
}

/// Measured L1 differences [ρ, u, p] between a fresh 4000-cell run and the stored table
/// (64000 cells averaged onto 4000), see data/reference/README.md; the bound allows 20 %.
const FRESH_4000_VS_TABLE: [f64; 3] = [1.691e-2, 1.734e-2, 3.581e-1];

#[test]
fn stored_table_matches_fresh_run() {
    let r = woodward_colella_reference();
    let t0 = Instant::now();
    let s = solve_woodward_colella(TABLE_CELLS, FvOptions::default()).unwrap();
    let d = s.l1_difference(&r).unwrap();
    println!(
        "fresh {TABLE_CELLS}-cell run ({:.2} s) vs stored table: L1 rho {:.4e}, u {:.4e}, p {:.4e}",
        t0.elapsed().as_secs_f64(),
        d[0],
        d[1],
        d[2]
    );
    for k in 0..3 {
        assert!(d[k] < 1.2 * FRESH_4000_VS_TABLE[k], "component {k}: {:.4e} vs bound {:.4e}", d[k], 1.2 * FRESH_4000_VS_TABLE[k]);
        // …and not suspiciously small either: the table is not a 4000-cell run itself.
        assert!(d[k] > 0.5 * FRESH_4000_VS_TABLE[k], "component {k}: {:.4e}", d[k]);
    }
}

/// Options from the environment (for the ignored studies): `FV_LIMITER` = minmod | vanleer |
/// mc | first, `FV_VARS` = char | prim, `FV_CFL`.
fn env_options() -> FvOptions {
    let mut o = FvOptions::default();
    if let Ok(v) = std::env::var("FV_LIMITER") {
        o.limiter = match v.as_str() {
            "minmod" => Limiter::Minmod,
            "vanleer" => Limiter::VanLeer,
            "mc" => Limiter::MonotonizedCentral,
            "first" => Limiter::FirstOrder,
            _ => panic!("FV_LIMITER={v}"),
        };
    }
    if let Ok(v) = std::env::var("FV_VARS") {
        o.variables = match v.as_str() {
            "char" => LimitedVariables::Characteristic,
            "prim" => LimitedVariables::Primitive,
            _ => panic!("FV_VARS={v}"),
        };
    }
    if let Ok(v) = std::env::var("FV_CFL") {
        o.cfl = v.parse().unwrap();
    }
    o
}

fn density_peak(s: &FvSolution) -> (f64, f64) {
    let (i, r) = s.rho.iter().enumerate().fold((0, 0.0), |a, (i, &r)| if r > a.1 { (i, r) } else { a });
    (s.x[i], r)
}

/// L1 differences between successive resolutions (`FV_NS`, comma separated, each twice the
/// previous; default 1000..32000) and of each against the finest on the 4000-cell table grid.
#[test]
#[ignore]
fn convergence_study() {
    let o = env_options();
    let ns: Vec<usize> = std::env::var("FV_NS")
        .unwrap_or_else(|_| "1000,2000,4000,8000,16000,32000".into())
        .split(',')
        .map(|v| v.trim().parse().unwrap())
        .collect();
    println!("options: {o:?}");
    let mut sols = Vec::new();
    for &n in &ns {
        let t0 = Instant::now();
        let s = solve_woodward_colella(n, o).unwrap();
        let (xp, rp) = density_peak(&s);
        println!("N = {n:6}: {:8.2} s, {:7} steps, rho_max = {rp:.5} at x = {xp:.5}", t0.elapsed().as_secs_f64(), s.steps);
        if let Some(prev) = sols.last() {
            let prev: &FvSolution = prev;
            let d = prev.l1_difference(&s).unwrap();
            println!("   L1(N/2 vs N, on N/2 grid): rho {:.4e}  u {:.4e}  p {:.4e}", d[0], d[1], d[2]);
            if prev.cells() >= 4000 {
                let d = prev.restrict(4000).unwrap().l1_difference(&s).unwrap();
                println!("   L1(N/2 vs N, on 4000 grid): rho {:.4e}  u {:.4e}  p {:.4e}", d[0], d[1], d[2]);
            }
        }
        sols.push(s);
    }
    let finest = sols.last().unwrap();
    for s in &sols[..sols.len() - 1] {
        let coarse = if s.cells() >= 4000 { s.restrict(4000).unwrap() } else { s.clone() };
        let d = coarse.l1_difference(finest).unwrap();
        println!(
            "N = {:6} vs finest ({}) on {} grid: rho {:.4e}  u {:.4e}  p {:.4e}",
            s.cells(),
            finest.cells(),
            coarse.cells(),
            d[0],
            d[1],
            d[2]
        );
    }
}

/// Number of cells of the stored table.
const TABLE_CELLS: usize = 4000;
/// Path of the stored table.
const TABLE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/reference/woodward_colella.csv");

/// Rewrites `data/reference/woodward_colella.csv`: runs the WC problem on `FV_REF_CELLS`
/// (default 64000) cells and on a half and a quarter of that for the convergence figures,
/// averages the finest run conservatively onto 4000 cells and writes the table with a header
/// recording how it was made.
#[test]
#[ignore]
fn regenerate() {
    let n_ref: usize = std::env::var("FV_REF_CELLS").map(|v| v.parse().unwrap()).unwrap_or(64000);
    assert!(n_ref.is_multiple_of(4 * TABLE_CELLS), "FV_REF_CELLS must be a multiple of {}", 4 * TABLE_CELLS);
    let o = FvOptions::default();
    let mut runs = Vec::new();
    for n in [n_ref / 4, n_ref / 2, n_ref] {
        let t0 = Instant::now();
        let mut g =
            FvGrid::new(0.0, 1.0, n, woodward_colella_initial, WOODWARD_COLELLA_GAMMA, FvBoundary::Wall, FvBoundary::Wall, o).unwrap();
        let m0 = g.totals();
        g.advance_to(WOODWARD_COLELLA_TIME).unwrap();
        let m1 = g.totals();
        let secs = t0.elapsed().as_secs_f64();
        let s = g.solution();
        let (xp, rp) = density_peak(&s);
        println!(
            "N = {n:6}: {secs:8.1} s, {} steps, fallbacks {} cells / {} redone steps, mass drift {:.2e}, energy drift {:.2e}, rho_max {rp:.5} at x = {xp:.5}",
            g.steps(),
            g.fallback_cells(),
            g.redone_steps(),
            (m1[0] - m0[0]) / m0[0],
            (m1[2] - m0[2]) / m0[2]
        );
        runs.push((n, secs, g.steps(), s));
    }
    let tables: Vec<FvSolution> = runs.iter().map(|r| r.3.restrict(TABLE_CELLS).unwrap()).collect();
    let d_q = tables[0].l1_difference(&tables[1]).unwrap();
    let d_h = tables[1].l1_difference(&tables[2]).unwrap();
    let (n4, n2, n1) = (runs[0].0, runs[1].0, runs[2].0);
    let finest = &runs[2].3;
    let table = &tables[2];
    // Representation error of the table: sampled at the fine centres, against the fine run.
    let mut rep_lin = [0.0; 3];
    let mut rep_cell = [0.0; 3];
    for i in 0..finest.cells() {
        let (a, b) = (table.sample(finest.x[i]), table.sample_cell(finest.x[i]));
        let f = [finest.rho[i], finest.u[i], finest.p[i]];
        for (k, (va, vb)) in [(a.rho, b.rho), (a.u, b.u), (a.p, b.p)].into_iter().enumerate() {
            rep_lin[k] += (va - f[k]).abs() * finest.dx();
            rep_cell[k] += (vb - f[k]).abs() * finest.dx();
        }
    }
    let (xp, rp) = density_peak(table);
    let figures = format!(
        "L1 differences [rho, u, p] on the {TABLE_CELLS}-cell table grid (finer run averaged onto it):\n\
         \x20 {n4} vs {n2} cells: {:.3e}, {:.3e}, {:.3e}\n\
         \x20 {n2} vs {n1} cells: {:.3e}, {:.3e}, {:.3e}\n\
         Representation error of this table against the {n1}-cell run (L1 [rho, u, p]):\n\
         \x20 linear interpolation (FvSolution::sample): {:.3e}, {:.3e}, {:.3e}\n\
         \x20 piecewise constant (FvSolution::sample_cell): {:.3e}, {:.3e}, {:.3e}\n\
         Table density maximum: {rp:.5} at x = {xp:.5}",
        d_q[0], d_q[1], d_q[2], d_h[0], d_h[1], d_h[2], rep_lin[0], rep_lin[1], rep_lin[2], rep_cell[0], rep_cell[1], rep_cell[2]
    );
    println!("{figures}");
    let comment = format!(
        "Woodward-Colella interacting blast waves at t = 0.038: ideal gas gamma = 1.4 on [0, 1], rho = 1, u = 0,\n\
         p = 1000 on [0, 0.1), 0.01 on [0.1, 0.9), 100 on [0.9, 1], reflecting walls at x = 0 and x = 1.\n\
         Made by sphblast::reference::finite_volume: MUSCL-Hancock + HLLC (Einfeldt wave speeds), {:?} limiter on\n\
         {:?} variables, CFL {}, {n1} cells ({} steps), averaged conservatively onto {TABLE_CELLS} cells:\n\
         rows are cell centres and the primitives of the cell-averaged conserved variables.\n\
         Regenerate: cargo test --release --test woodward_colella_reference -- --ignored regenerate --nocapture\n\
         {figures}",
        o.limiter, o.variables, o.cfl, runs[2].2
    );
    let csv = table.to_csv(&comment);
    let back = FvSolution::from_csv(&csv).unwrap();
    let d = back.l1_difference(table).unwrap();
    assert!(d.iter().all(|&v| v < 1e-6), "CSV round trip: {d:?}");
    std::fs::create_dir_all(std::path::Path::new(TABLE_PATH).parent().unwrap()).unwrap();
    std::fs::write(TABLE_PATH, &csv).unwrap();
    println!("wrote {TABLE_PATH}: {} bytes", csv.len());
    for r in &runs {
        println!("timing: {} cells, {} steps, {:.1} s", r.0, r.2, r.1);
    }
}
