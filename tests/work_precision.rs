//! The work-precision ladder in small (the full ladder runs in `sphblast bench`, not here):
//! N = 100, 200, 400 on sod and blast_left with every solver in corrected mode, through the
//! library module; then `sphblast bench` on a tiny ladder writing its files.
//!
//! Bounds are measured values with headroom (the measured value is in the comment next to
//! each bound; measured 2026-12-12 with the pair loop of that day).

use sphblast::config::Mode;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::SceneKind;
use sphblast::work_precision::{self as wp, LadderResult, LadderSpec, Reach, Variable, Variant};
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

const LADDER: [usize; 3] = [100, 200, 400];

fn ladder() -> &'static LadderResult {
    static L: OnceLock<LadderResult> = OnceLock::new();
    L.get_or_init(|| {
        let spec = LadderSpec {
            scenes: vec![SceneKind::Sod, SceneKind::BlastLeft],
            variants: LadderSpec::variants_for(&[1], None, &[Mode::Corrected]),
            particles: LADDER.to_vec(),
            repeats: 1,
            threads: 1,
            profile_particles: Some(200),
            ..LadderSpec::default()
        };
        wp::run_ladder(&spec, &mut |_| {}).expect("ladder runs")
    })
}

/// (scene, solver, least-squares order of L1(ρ) at least, L1(ρ) at N = 400 at most).
const BOUNDS: [(SceneKind, RiemannSolverKind, f64, f64); 6] = [
    (SceneKind::Sod, RiemannSolverKind::Llf, 0.49, 1.37e-2),   // measured 0.59, 1.245e-2
    (SceneKind::Sod, RiemannSolverKind::Hll, 0.47, 1.39e-2),   // measured 0.57, 1.265e-2
    (SceneKind::Sod, RiemannSolverKind::Exact, 0.57, 1.01e-2), // measured 0.67, 9.16e-3
    (SceneKind::BlastLeft, RiemannSolverKind::Llf, 0.50, 9.1e-2), // measured 0.60, 8.29e-2
    (SceneKind::BlastLeft, RiemannSolverKind::Hll, 0.47, 9.3e-2), // measured 0.57, 8.45e-2
    (SceneKind::BlastLeft, RiemannSolverKind::Exact, 0.44, 3.12e-2), // measured 0.54, 2.83e-2
];

#[test]
fn every_run_finishes_physical_and_conserving() {
    let l = ladder();
    assert_eq!(l.records.len(), 2 * 3 * LADDER.len());
    for r in &l.records {
        assert!(r.ok(), "{}: {:?}", r.label(), r.error);
        assert!(r.physical(), "{}: min rho {} min p {}", r.label(), r.min_rho, r.min_p);
        assert!(r.steps > 0 && r.cpu_seconds > 0.0 && r.wall_seconds > 0.0, "{}", r.label());
        assert_eq!(r.reference, "exact_riemann");
        // Measured worst 5.0e-15 (energy).
        for d in [r.drift.mass, r.drift.momentum, r.drift.energy] {
            assert!(d.abs() < 1e-13, "{}: drift {d:e}", r.label());
        }
    }
    let w = wp::worst_drifts(&l.records);
    assert!(w.iter().all(|x| x.1.is_some() && x.0 < 1e-13));
}

#[test]
fn o1(solver: RiemannSolverKind) -> Variant {
    Variant { solver, mode: Mode::Corrected, order: 1 }
}

#[test]
fn orders_and_errors_within_measured_bounds() {
    let l = ladder();
    for (scene, solver, min_order, max_l1) in BOUNDS {
        let s = l.series(scene, o1(solver));
        assert_eq!(s.len(), LADDER.len());
        // Errors fall with every doubling.
        for w in s.windows(2) {
            let (a, b) = (w[0].l1.unwrap().rho, w[1].l1.unwrap().rho);
            assert!(b < a, "{} {}: L1 rho {a:e} -> {b:e}", scene.name(), solver.name());
        }
        let o = wp::series_order(&s, Variable::Rho);
        let q = o.least_squares.unwrap();
        assert!(q > min_order, "{} {}: order {q:.3} <= {min_order}", scene.name(), solver.name());
        assert!(o.last_doubling.unwrap() > 0.25, "{} {}: last-doubling order {:?}", scene.name(), solver.name(), o.last_doubling);
        // Pressure converges too (measured orders 0.59-0.72).
        assert!(wp::series_order(&s, Variable::P).least_squares.unwrap() > 0.45);
        let finest = s.last().unwrap().l1.unwrap().rho;
        assert!(finest < max_l1, "{} {}: L1 rho at 400 {finest:e} >= {max_l1:e}", scene.name(), solver.name());
    }
}

#[test]
fn contact_spikes_as_the_paper_says() {
    let l = ladder();
    for scene in [SceneKind::Sod, SceneKind::BlastLeft] {
        for solver in RiemannSolverKind::PAPER {
            for r in l.series(scene, o1(solver)) {
                let o = r.eps_overshoot.unwrap();
                if solver == RiemannSolverKind::Exact {
                    // Measured +7.9 % (sod) and +5.1..5.3 % (blast_left) at every N.
                    assert!(o > 0.04, "{}: exact overshoot {o}", r.label());
                } else {
                    // Measured -0.53 % at most (sod llf, N = 400).
                    assert!(o < 0.01, "{}: {o}", r.label());
                }
            }
        }
    }
}

#[test]
fn headline_targets_are_reached_within_the_ladder() {
    let l = ladder();
    for scene in [SceneKind::Sod, SceneKind::BlastLeft] {
        let h = wp::headline(&l.records, scene, &l.spec.variants).unwrap();
        // The least accurate series sets the target: its best error is at most the target.
        let best = l.series(scene, h.set_by).iter().map(|r| r.l1.unwrap().rho).fold(f64::INFINITY, f64::min);
        assert!(best <= h.target && h.target <= 1.5 * best, "{}: target {} best {best}", scene.name(), h.target);
        for (v, reach) in &h.entries {
            match *reach {
                Reach::Interpolated { particles, cpu_seconds } => {
                    assert!((100.0..=400.0).contains(&particles), "{}: N {particles}", v.name());
                    assert!(cpu_seconds > 0.0);
                }
                Reach::AtCoarsest { particles, .. } => assert_eq!(particles, 100.0),
                Reach::NotReached { best } => panic!("{} {}: not reached (best {best})", scene.name(), v.name()),
            }
        }
    }
}

#[test]
fn profiles_are_kept_at_the_profile_resolution() {
    let l = ladder();
    assert_eq!(l.profiles.len(), 2 * 3);
    for p in &l.profiles {
        assert_eq!(p.particles, 200);
        assert!(!p.x.is_empty() && p.y.iter().all(|v| v.len() == p.x.len()));
        assert_eq!(p.reference_x.len(), wp::REFERENCE_SAMPLES);
    }
}

#[test]
fn csv_rows_are_well_formed() {
    let l = ladder();
    let text = wp::csv(&l.records, "2026-12-12 00:00 UTC", "Some CPU, with a comma", 2);
    let mut lines = text.lines();
    let header: Vec<String> = wp::parse_csv_line(lines.next().unwrap());
    assert_eq!(header.len(), wp::csv_columns());
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    let rows: Vec<Vec<String>> = lines.map(wp::parse_csv_line).collect();
    assert_eq!(rows.len(), l.records.len());
    for (row, r) in rows.iter().zip(&l.records) {
        assert_eq!(row.len(), header.len(), "{row:?}");
        assert_eq!(row[col("scene")], r.scene.name());
        assert_eq!(row[col("solver")], r.solver.name());
        assert_eq!(row[col("particles")].parse::<usize>().unwrap(), r.particles);
        assert_eq!(row[col("outcome")], "ok");
        assert_eq!(row[col("l1_rho")].parse::<f64>().unwrap(), r.l1.unwrap().rho);
        assert_eq!(row[col("cpu_s")].parse::<f64>().unwrap(), r.cpu_seconds);
        assert_eq!(row[col("threads")], "1");
        assert_eq!(row[col("cpu_model")], "Some CPU, with a comma");
        assert!(row[col("particle_steps_per_s")].parse::<f64>().unwrap() > 0.0);
        assert!(row[col("energy_drift")].parse::<f64>().is_ok());
    }
}

// ---------------------------------------------------------------------------------------
// The command.

const BIN: &str = env!("CARGO_BIN_EXE_sphblast");

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphblast-wp-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A fake criterion directory with known medians (ns per iteration).
fn fake_criterion(dir: &std::path::Path) {
    for (solver, ns) in [("llf", 238.0), ("hll", 680.0), ("exact", 6800.0), ("hllc", 900.0)] {
        let d = dir.join("pair_flux").join(solver).join("new");
        std::fs::create_dir_all(&d).unwrap();
        let est = format!(
            r#"{{"median":{{"confidence_interval":{{"confidence_level":0.95,"lower_bound":{},"upper_bound":{}}},"point_estimate":{ns},"standard_error":1.0}}}}"#,
            ns - 1.0,
            ns + 1.0
        );
        std::fs::write(d.join("estimates.json"), est).unwrap();
    }
}

#[test]
fn bench_command_writes_the_report() {
    let dir = scratch("report");
    let out = dir.join("bench");
    let crit = dir.join("criterion");
    fake_criterion(&crit);
    let o = Command::new(BIN)
        .args(["bench", "--quick", "--scene", "sod", "--mode", "corrected", "--particles", "100,200", "--no-scaling", "--hard"])
        .args(["--hard-particles", "100", "--out-dir"])
        .arg(&out)
        .arg("--pair-costs")
        .arg(&crit)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}\n{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    for f in ["work_precision.csv", "work_precision.md", "wp_sod.png", "profile_sod.png"] {
        let p = out.join(f);
        assert!(p.is_file(), "missing {}", p.display());
    }
    let png = std::fs::read(out.join("wp_sod.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let csv = std::fs::read_to_string(out.join("work_precision.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], wp::CSV_HEADER);
    assert_eq!(lines.len(), 1 + 3 * 2, "one row per solver and N:\n{csv}");
    assert!(lines[1..].iter().all(|l| wp::parse_csv_line(l).len() == wp::csv_columns()));
    let md = std::fs::read_to_string(out.join("work_precision.md")).unwrap();
    for needle in
        ["## Headline", "## Observed convergence orders", "### 4. Conservation to round-off", "## Hard cases", "Largest stable CFL"]
    {
        assert!(md.contains(needle), "no '{needle}' in the report");
    }
    // Per pair = median / 68 states: 238 / 68 = 3.5 ns, 6800 / 68 = 100.0 ns.
    assert!(md.contains("| llf | 238.0 ns | 237.0 – 239.0 ns | 3.5 ns | 1.0 |"), "{md}");
    assert!(md.contains("| exact | 6800.0 ns | 6799.0 – 6801.0 ns | 100.0 ns | 28.6 |"), "{md}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bench_without_pair_costs_says_so() {
    let dir = scratch("nocost");
    let o = Command::new(BIN)
        .args(["bench", "--scene", "sod", "--solver", "llf", "--mode", "paper", "--particles", "100,200", "--repeats", "1"])
        .args(["--no-scaling", "--out-dir"])
        .arg(&dir)
        .arg("--pair-costs")
        .arg(dir.join("absent"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(dir.join("work_precision.md")).unwrap();
    assert!(md.contains("Not measured: no criterion results"), "{md}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_bench_values_name_the_value_and_range() {
    let dir = scratch("bad");
    for (args, needles) in [
        (vec!["--particles", "100,1"], vec!["particles", "1", "2 <= particles <= 10000000"]),
        (vec!["--particles", "200,100"], vec!["200,100", "strictly increasing"]),
        (vec!["--repeats", "0"], vec!["repeats", "1 <= repeats <= 100"]),
        (vec!["--threads", "0"], vec!["threads", "1 <= threads <= 1024"]),
        (vec!["--charge-reference-factor", "1"], vec!["charge-reference-factor", "2 <= factor <= 16"]),
        (vec!["--repeat-below", "-1"], vec!["repeat-below", ">= 0"]),
        (vec!["--scene", "nowhere"], vec!["nowhere", "sod"]),
        (vec!["--order", "3"], vec!["order", "3", "1 or 2"]),
        (vec!["--order", "1,1"], vec!["order", "each order once"]),
        (vec!["--order", "2", "--mode", "paper"], vec!["order", "2", "--mode corrected"]),
    ] {
        let o = Command::new(BIN).arg("bench").args(&args).arg("--out-dir").arg(&dir).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: '{n}' not in {err}");
        }
    }
    // Nothing was written.
    assert!(!dir.join("work_precision.md").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_order_2_ladder_records_its_order_and_beats_order_1() {
    let spec = LadderSpec {
        scenes: vec![SceneKind::Sod],
        variants: LadderSpec::variants_for(&[2], Some(&[RiemannSolverKind::Hll, RiemannSolverKind::Hllc]), &[Mode::Corrected]),
        particles: vec![100, 200],
        repeats: 1,
        profile_particles: None,
        ..LadderSpec::default()
    };
    let l2 = wp::run_ladder(&spec, &mut |_| {}).expect("order-2 ladder runs");
    assert_eq!(l2.records.len(), 4);
    let csv = wp::csv(&l2.records, "2026-12-23", "cpu", 2);
    let header = wp::parse_csv_line(csv.lines().next().unwrap());
    let col = header.iter().position(|h| h == "order").expect("an order column");
    for (line, r) in csv.lines().skip(1).zip(&l2.records) {
        assert_eq!(r.order, 2);
        assert_eq!(wp::parse_csv_line(line)[col], "2", "{}", r.label());
        assert!(r.ok() && r.drift.energy.abs() < 1e-13, "{}", r.label());
    }
    // Order 2 with HLL against the order-1 ladder's HLL at the same N (measured at N = 200:
    // 9.35e-3 against 1.95e-2).
    let n200 = |records: &[wp::RunRecord], s| records.iter().find(|r| r.solver == s && r.particles == 200).unwrap().l1.unwrap().rho;
    assert!(n200(&l2.records, RiemannSolverKind::Hll) < 0.6 * n200(&ladder().records, RiemannSolverKind::Hll));
    // Order 2 needs mode corrected, and only 1 and 2 exist: refused before anything runs.
    let paper2 = Variant { solver: RiemannSolverKind::Hll, mode: Mode::Paper, order: 2 };
    let order3 = Variant { solver: RiemannSolverKind::Hll, mode: Mode::Corrected, order: 3 };
    for bad in [vec![paper2], vec![order3], vec![], vec![spec.variants[0], spec.variants[0]]] {
        let bad = LadderSpec { variants: bad, ..spec.clone() };
        assert!(bad.validate().is_err(), "{bad:?}");
    }
    // The variant lists leave out what is not a scheme: paper mode at order 2, hllc with paper.
    let both = LadderSpec::variants_for(&[1, 2], None, &Mode::ALL);
    let names: Vec<String> = both.iter().map(|v| v.name()).collect();
    assert_eq!(
        names,
        [
            "llf corrected o1",
            "llf paper o1",
            "hll corrected o1",
            "hll paper o1",
            "exact corrected o1",
            "exact paper o1",
            "llf corrected o2",
            "hll corrected o2",
            "exact corrected o2",
            "hllc corrected o2"
        ]
    );
}

#[test]
fn bench_with_two_orders_keys_every_table_by_order() {
    let dir = scratch("orders");
    let o = Command::new(BIN)
        .args(["bench", "--scene", "sod", "--solver", "hll", "--order", "1,2", "--particles", "100,200,400", "--repeats", "1"])
        .args(["--no-scaling", "--profile-particles", "100", "--out-dir"])
        .arg(&dir)
        .arg("--pair-costs")
        .arg(dir.join("absent"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("work_precision.csv")).unwrap();
    let header = wp::parse_csv_line(csv.lines().next().unwrap());
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let rows: Vec<Vec<String>> = csv.lines().skip(1).map(wp::parse_csv_line).collect();
    // hll corrected and paper at order 1, hll corrected at order 2, three N each.
    assert_eq!(rows.len(), 3 * 3, "{csv}");
    let keys: Vec<(String, String)> = rows.iter().map(|r| (r[col("mode")].clone(), r[col("order")].clone())).collect();
    for (mode, order, count) in [("corrected", "1", 3), ("paper", "1", 3), ("corrected", "2", 3)] {
        assert_eq!(keys.iter().filter(|k| k.0 == mode && k.1 == order).count(), count, "{mode} {order}: {csv}");
    }
    let md = std::fs::read_to_string(dir.join("work_precision.md")).unwrap();
    // The anchor table: sod's grid error and time, one row per (order, mode).
    assert!(md.contains("## Headline: CPU time to reach the grid code's 400-cell error"), "{md}");
    for row in
        ["| sod | 1.13e-3 | 0.009 | 2 | corrected |", "| sod | 1.13e-3 | 0.009 | 1 | corrected |", "| sod | 1.13e-3 | 0.009 | 1 | paper |"]
    {
        assert!(md.contains(row), "no '{row}' in the report");
    }
    // The per-run table of the scene names the order of every run.
    assert!(md.contains("| hll | corrected | 2 | 400 |"), "{md}");
    assert!(md.contains("| hll | paper | 1 | 100 |"), "{md}");
    let _ = std::fs::remove_dir_all(&dir);
}
