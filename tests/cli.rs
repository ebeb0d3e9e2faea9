//! The `sphblast` command line, run as a user would: listing, runs with every output,
//! bad arguments, and the table.

use sphblast::scenes::SceneKind;
use std::path::PathBuf;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_sphblast");
const HEADER: &str = "x,rho,u,p,eps,m,h,material,rho_ref,u_ref,p_ref,eps_ref";

fn sphblast(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("start sphblast")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh scratch directory per test.
fn scratch(name: &str) -> Scratch {
    let d = std::env::temp_dir().join(format!("sphblast-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    Scratch(d)
}

/// Removed when the test ends (kept if it fails, for inspection).
struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = PathBuf;
    fn deref(&self) -> &PathBuf {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

fn ok(args: &[&str]) -> Output {
    let o = sphblast(args);
    assert!(o.status.success(), "sphblast {args:?} failed:\n{}\n{}", stdout(&o), stderr(&o));
    o
}

fn json(path: &PathBuf) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn scenes_lists_every_scene_with_its_description() {
    let out = stdout(&ok(&["scenes"]));
    for k in SceneKind::ALL {
        let line =
            out.lines().find(|l| l.split_whitespace().next() == Some(k.name())).unwrap_or_else(|| panic!("{} missing:\n{out}", k.name()));
        assert!(line.contains(k.description()), "{line}");
    }
    let md = stdout(&ok(&["scenes", "--markdown"]));
    assert_eq!(md.lines().count(), SceneKind::ALL.len() + 2);
}

#[test]
fn run_writes_csv_and_json_summary() {
    let d = scratch("run");
    let (csv, js) = (d.join("sod.csv"), d.join("sod.json"));
    let o = ok(&[
        "run",
        "--scene",
        "sod",
        "--solver",
        "llf",
        "--particles",
        "100",
        "--out",
        csv.to_str().unwrap(),
        "--summary-json",
        js.to_str().unwrap(),
    ]);
    let text = stdout(&o);
    for word in ["sod", "llf", "corrected", "steps", "L1", "drift", "clipped pairs"] {
        assert!(text.contains(word), "summary lacks {word}:\n{text}");
    }

    let s = json(&js);
    for field in [
        "scene",
        "solver",
        "mode",
        "particles",
        "particle_count",
        "steps",
        "t_end",
        "wall_seconds",
        "l1",
        "mass_drift",
        "momentum_drift",
        "energy_drift",
        "clipped_pairs",
        "kernel",
        "eta",
        "cfl",
        "threads",
        "eps_overshoot",
        "pressure_floors",
        "interface_positions",
    ] {
        assert!(s.get(field).is_some(), "JSON lacks {field}: {s}");
    }
    for v in ["rho", "u", "p", "eps"] {
        let e = s["l1"][v].as_f64().unwrap_or_else(|| panic!("l1.{v} in {s}"));
        assert!(e.is_finite() && e > 0.0 && e < 0.2, "l1.{v} = {e}");
    }
    assert_eq!(s["scene"], "sod");
    assert_eq!(s["solver"], "llf");
    assert_eq!(s["mode"], "corrected");
    assert_eq!(s["particles"], 100);
    assert_eq!(s["t_end"], 0.25);
    assert!(s["steps"].as_u64().unwrap() > 10);
    for d in ["mass_drift", "momentum_drift", "energy_drift"] {
        assert!(s[d].as_f64().unwrap().abs() < 1e-12, "{d} = {}", s[d]);
    }
    assert_eq!(s["interface_positions"].as_array().unwrap().len(), 1);

    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(HEADER));
    let rows: Vec<Vec<f64>> =
        lines.map(|l| l.split(',').map(|c| c.parse::<f64>().unwrap_or_else(|_| panic!("cell '{c}' in {l}"))).collect()).collect();
    assert_eq!(rows.len() as u64, s["particle_count"].as_u64().unwrap());
    for r in &rows {
        assert_eq!(r.len(), 12);
        assert!(r.iter().all(|v| v.is_finite()));
    }
    assert!(rows.windows(2).all(|w| w[0][0] <= w[1][0]), "rows in x order");
    // The reference columns are the exact solution at the particle: far to the left it is
    // the undisturbed left state.
    for (got, want) in rows[0][8..].iter().zip([1.0, 0.0, 1.0, 2.5]) {
        assert!((got - want).abs() < 1e-12, "{:?}", &rows[0]);
    }
}

#[test]
fn charge_and_riemann_scenes_take_their_parameters() {
    let d = scratch("scenes");
    let (csv, js) = (d.join("charge.csv"), d.join("charge.json"));
    ok(&[
        "run",
        "--scene",
        "charge",
        "--particles",
        "40",
        "--tube-length",
        "1.5",
        "--charge-width",
        "0.1",
        "--charge-energy",
        "2e5",
        "--t-end",
        "2e-4",
        "--out",
        csv.to_str().unwrap(),
        "--summary-json",
        js.to_str().unwrap(),
    ]);
    let s = json(&js);
    assert!(s["l1"].is_null(), "no reference for charge");
    assert_eq!(s["deposited_energy"], 2e5);
    assert_eq!(s["particle_count"], 60);
    assert!(s["energy_drift"].as_f64().unwrap().abs() < 1e-12);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 61);
    assert!(text.lines().skip(1).all(|l| l.ends_with(",,,,")), "empty reference columns");

    let js = d.join("riemann.json");
    ok(&[
        "run",
        "--scene",
        "riemann",
        "--left",
        "1,-2,0.4",
        "--right",
        "1,2,0.4",
        "--x0",
        "0.25",
        "--gamma",
        "1.4",
        "--t-end",
        "0.05",
        "--particles",
        "100",
        "--summary-json",
        js.to_str().unwrap(),
    ]);
    let s = json(&js);
    assert_eq!(s["riemann"]["x0"], 0.25);
    assert!(s["l1"]["rho"].as_f64().unwrap() > 0.0);
}

#[test]
fn bad_values_exit_nonzero_naming_the_value_and_range() {
    let cases: &[(&[&str], &[&str])] = &[
        (&["--particles", "1"], &["invalid value for particles: 1", "2 <= particles <= 10000000"]),
        (&["--particles", "-5"], &["-5", "whole number"]),
        (&["--solver", "foo"], &["foo", "llf", "hll", "exact"]),
        (&["--mode", "bar"], &["bar", "corrected", "paper"]),
        (&["--cfl", "2"], &["cfl: 2", "0 < cfl <= 1"]),
        (&["--cfl", "nan"], &["cfl: NaN", "0 < cfl <= 1"]),
        (&["--gamma", "1"], &["gamma: 1", "1 < gamma <= 10"]),
        (&["--eta", "-1"], &["eta: -1", "0.8 <= eta <= 4"]),
        (&["--t-end", "0"], &["t-end: 0", "> 0"]),
        (&["--threads", "0"], &["threads: 0", "1 <= threads"]),
        (&["--x0", "0.3"], &["--x0", "riemann"]),
        (&["--plot", "out.jpg"], &["out.jpg", ".png"]),
    ];
    for (extra, expect) in cases {
        let mut args = vec!["run", "--scene", "sod"];
        args.extend_from_slice(extra);
        if !extra.contains(&"--particles") {
            args.extend(["--particles", "50"]);
        }
        let o = sphblast(&args);
        let err = stderr(&o);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert_ne!(o.status.code(), Some(101), "{args:?} panicked: {err}");
        for e in *expect {
            assert!(err.contains(e), "{args:?}: '{e}' not in: {err}");
        }
    }
    let riemann: &[(&[&str], &[&str])] = &[
        (&["--left", "1,0"], &["1,0", "3 comma-separated"]),
        (&["--right", "1,0,x"], &["1,0,x", "'x'"]),
        (&["--left", "1,nan,1"], &["left (u): NaN", "finite"]),
        (&["--left", "-1,0,1"], &["left (rho): -1", "> 0"]),
        (&["--x0", "inf"], &["x0: inf", "finite"]),
        (&["--charge-energy", "1"], &["--charge-energy", "charge"]),
    ];
    for (extra, expect) in riemann {
        let mut args = vec!["run", "--scene", "riemann", "--particles", "50"];
        args.extend_from_slice(extra);
        let o = sphblast(&args);
        let err = stderr(&o);
        assert!(!o.status.success(), "{args:?} succeeded");
        for e in *expect {
            assert!(err.contains(e), "{args:?}: '{e}' not in: {err}");
        }
    }
    let o = sphblast(&["run", "--scene", "charge", "--particles", "40", "--charge-energy", "-1"]);
    assert!(!o.status.success() && stderr(&o).contains("charge-energy: -1"), "{}", stderr(&o));
    let o = sphblast(&["run", "--scene", "nowhere"]);
    assert!(!o.status.success() && stderr(&o).contains("nowhere") && stderr(&o).contains("woodward_colella"));
}

#[test]
fn plot_writes_a_png() {
    let d = scratch("plot");
    let png = d.join("sod.png");
    ok(&["run", "--scene", "sod", "--solver", "hll", "--particles", "100", "--plot", png.to_str().unwrap()]);
    let bytes = std::fs::read(&png).unwrap();
    assert!(bytes.len() > 10_000, "PNG of {} bytes", bytes.len());
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn one_and_two_threads_give_the_same_csv() {
    let d = scratch("threads");
    let csv = |n: &str| {
        let p = d.join(format!("t{n}.csv"));
        ok(&["run", "--scene", "sod", "--particles", "200", "--threads", n, "--out", p.to_str().unwrap()]);
        std::fs::read(p).unwrap()
    };
    assert_eq!(csv("1"), csv("2"));
}

#[test]
fn table_writes_markdown_rows() {
    let d = scratch("table");
    let md = d.join("t.md");
    let o =
        ok(&["table", "--particles", "50", "--scene", "sod", "--solver", "llf,hll", "--mode", "corrected", "--out", md.to_str().unwrap()]);
    let text = std::fs::read_to_string(&md).unwrap();
    assert_eq!(text, stdout(&o));
    assert!(text.contains("UTC") && text.contains("logical CPU"), "{text}");
    assert!(text.contains("| scene | solver | mode | particles | L1 ρ | L1 u | L1 p | L1 ε | ε overshoot | steps | wall s |"));
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with("| sod |")).collect();
    assert_eq!(rows.len(), 2, "{text}");
    assert!(rows[0].contains("| llf | corrected |") && rows[1].contains("| hll | corrected |"));
    let o = sphblast(&["table", "--particles", "1"]);
    assert!(!o.status.success() && stderr(&o).contains("particles: 1"));
}

#[test]
fn probe_csv_needs_a_scene_with_probes_and_a_writable_path() {
    let d = scratch("probe-csv");
    let csv = d.join("probes.csv");
    // sod defines no probes: asking for their histories is a usage error (exit 2), before the
    // run. (The output with probes is tested in src/cli/run.rs on a scene given probes by hand.)
    let o = sphblast(&["run", "--scene", "sod", "--particles", "50", "--probe-csv", csv.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--probe-csv: scene sod defines no probes"), "{}", stderr(&o));
    assert!(!csv.exists());
    let missing = d.join("no-such-dir").join("p.csv");
    let o = sphblast(&["run", "--scene", "sod", "--particles", "50", "--probe-csv", missing.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
    // Without probes the summary has no probe list and no probe table is printed.
    let js = d.join("s.json");
    let o = ok(&["run", "--scene", "sod", "--particles", "50", "--summary-json", js.to_str().unwrap()]);
    assert!(!stdout(&o).contains("peak overpressure"));
    assert!(json(&js).get("probes").is_none());
}
