//! The stored Shu-Osher reference table `data/reference/shu_osher.csv` (the finite-volume
//! reference solver, `sphblast::reference::finite_volume`).
//!
//! Default test: `stored_table_matches_fresh_run`: the embedded table agrees with a fresh
//! 4000-cell run of the same solver within the measured bound, and its two ends hold the
//! states no wave reaches (the supersonic inflow on the left, the undisturbed density wave on
//! the right).
//!
//! Ignored (run explicitly, release mode): `regenerate` rewrites the table,
//! `cargo test --release --test shu_osher_reference -- --ignored regenerate --nocapture`.

use sphblast::reference::finite_volume::{
    FvOptions, FvSolution, SHU_OSHER_LEFT, SHU_OSHER_TIME, shu_osher_initial, shu_osher_reference, solve_shu_osher,
};
use std::time::Instant;

/// Number of cells of the stored table: fine enough that representing the shock by its cell
/// average (a jump of 2.6 in u across one cell) costs under 1e-4 of the SPH runs' L1 norm up
/// to N = 800 (a 4000-cell table costs 1.6e-4, half the error of N = 800 at the shock).
const TABLE_CELLS: usize = 16000;
/// The fresh run the default test compares with, and the grid it compares on.
const CHECK_CELLS: usize = 4000;
/// Path of the stored table.
const TABLE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/reference/shu_osher.csv");

/// The stored table against a fresh 4000-cell run: at that resolution the solver is
/// 2.25e-2 / 3.54e-3 / 1.97e-2 (Σ |Δ| Δx of ρ, u, p over [−5, 5]) from the 64000-cell run the
/// table holds (the `regenerate` output in the table's header; 4.0e-3 / 4.3e-4 / 3.1e-3 at
/// 16000 cells, 1.4e-3 / 1.4e-4 / 1.0e-3 at 32000); the solver is deterministic, so the bound
/// is 1.2 times that: a table that no longer is this solver's 64000-cell answer fails.
#[test]
fn stored_table_matches_fresh_run() {
    let table = shu_osher_reference();
    assert_eq!(table.cells(), TABLE_CELLS);
    assert!((table.time - SHU_OSHER_TIME).abs() < 1e-12);
    let fresh = solve_shu_osher(CHECK_CELLS, FvOptions::default()).unwrap();
    let d = fresh.l1_difference(&table.restrict(CHECK_CELLS).unwrap()).unwrap();
    for (k, (v, bound)) in d.iter().zip([2.7e-2, 4.3e-3, 2.4e-2]).enumerate() {
        assert!(*v < bound, "variable {k}: L1 {v:.3e} >= {bound:.1e} against a fresh run ({d:?})");
    }
    // The left end stays at the inflow state (u − c > 0 there: no wave runs upstream).
    let l = table.sample(-4.9);
    for (got, want) in [l.rho, l.u, l.p].into_iter().zip(SHU_OSHER_LEFT) {
        assert!((got / want - 1.0).abs() < 1e-6, "inflow state {got} against {want}");
    }
    // Ahead of the shock (x > 2.6 at t = 1.8) the density wave is untouched: linear between
    // the table's cell averages it is within 0.2 · 25 · Δx²/8 = 3e-7 of the sine (Δx = 6.25e-4).
    for x in [3.0, 3.7, 4.5] {
        let (s, i) = (table.sample(x), shu_osher_initial(x));
        assert!((s.rho - i.rho).abs() < 2e-6 && s.u.abs() < 1e-9 && (s.p - 1.0).abs() < 1e-9, "x = {x}: {s:?} against {i:?}");
    }
}

/// Rewrites `data/reference/shu_osher.csv`: runs the problem on `FV_REF_CELLS` (default
/// 64000) cells and on a quarter and a half of that (and 4000 cells), averages the finest run
/// conservatively onto 16000 cells and writes the table with a header recording how it was made and the
/// measured differences.
#[test]
#[ignore]
fn regenerate() {
    let n_ref: usize = std::env::var("FV_REF_CELLS").map(|v| v.parse().unwrap()).unwrap_or(64000);
    assert!(n_ref.is_multiple_of(TABLE_CELLS), "FV_REF_CELLS must be a multiple of {TABLE_CELLS}");
    let o = FvOptions::default();
    let mut runs = Vec::new();
    for n in [CHECK_CELLS, n_ref / 4, n_ref / 2, n_ref] {
        let t0 = Instant::now();
        let s = solve_shu_osher(n, o).unwrap();
        let secs = t0.elapsed().as_secs_f64();
        println!("N = {n:6}: {secs:8.1} s, {} steps", s.steps);
        runs.push((n, secs, s));
    }
    let table = runs[3].2.restrict(TABLE_CELLS).unwrap();
    let mut lines = Vec::new();
    for r in runs.iter().take(3) {
        // On the coarser grid of the run and the table.
        let g = r.0.min(TABLE_CELLS);
        let d = r.2.restrict(g).unwrap().l1_difference(&table.restrict(g).unwrap()).unwrap();
        lines.push(format!("  {} vs {} cells, on {g} cells: {:.3e}, {:.3e}, {:.3e}", r.0, n_ref, d[0], d[1], d[2]));
    }
    let figures =
        format!("L1 differences sum |d| dx of [rho, u, p] over [-5, 5] (both runs averaged onto the grid named):\n{}", lines.join("\n"));
    println!("{figures}");
    let comment = format!(
        "Shu-Osher shock / entropy-wave interaction at t = 1.8: ideal gas gamma = 1.4 on [-5, 5], (rho, u, p) =\n\
         (3.857143, 2.629369, 10.333333) on x < -4, (1 + 0.2 sin 5x, 0, 1) on x >= -4, transmissive ends.\n\
         Made by sphblast::reference::finite_volume: MUSCL-Hancock + HLLC (Einfeldt wave speeds), {:?} limiter on\n\
         {:?} variables, CFL {}, {n_ref} cells ({} steps), averaged conservatively onto {TABLE_CELLS} cells:\n\
         rows are cell centres and the primitives of the cell-averaged conserved variables.\n\
         Regenerate: cargo test --release --test shu_osher_reference -- --ignored regenerate --nocapture\n\
         {figures}",
        o.limiter, o.variables, o.cfl, runs[3].2.steps
    );
    let csv = table.to_csv(&comment);
    let back = FvSolution::from_csv(&csv).unwrap();
    let d = back.l1_difference(&table).unwrap();
    assert!(d.iter().all(|&v| v < 1e-6), "CSV round trip: {d:?}");
    std::fs::write(TABLE_PATH, &csv).unwrap();
    println!("wrote {TABLE_PATH}: {} bytes", csv.len());
    for r in &runs {
        println!("timing: {} cells, {} steps, {:.1} s", r.0, r.2.steps, r.1);
    }
}

/// The grid solver's own ladder against the table (docs/benchmarks/shu_osher.md): L1 of
/// (ρ, u, p) normalised by the window's length 10, as the SPH runs' L1, and the CPU time, at
/// 100 ... 800 cells per unit length.
/// `cargo test --release --test shu_osher_reference -- --ignored grid_ladder --nocapture`
#[test]
#[ignore]
fn grid_ladder() {
    let table = shu_osher_reference();
    for per_unit in [100, 200, 400, 800] {
        let cells = 10 * per_unit;
        let t0 = Instant::now();
        let s = solve_shu_osher(cells, FvOptions::default()).unwrap();
        let secs = t0.elapsed().as_secs_f64();
        // Compare on the run's own grid: the table averaged onto it.
        let d = s.l1_difference(&table.restrict(cells).unwrap()).unwrap().map(|v| v / 10.0);
        println!(
            "grid {per_unit:4} per unit ({cells} cells, {} steps, {secs:.2} s): L1 rho {:.3e} u {:.3e} p {:.3e}",
            s.steps, d[0], d[1], d[2]
        );
    }
}
