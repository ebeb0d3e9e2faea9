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

/// `sphblast run --particles 20 <extra>` exits 2 with every one of `expect` in its stderr.
fn refused(extra: &[&str], expect: &[&str]) {
    let mut args = vec!["run", "--particles", "20"];
    args.extend_from_slice(extra);
    let o = sphblast(&args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    for e in expect {
        assert!(err.contains(e), "{args:?}: '{e}' not in: {err}");
    }
}

fn json(path: &PathBuf) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn scenes_lists_every_scene_with_its_description() {
    let out = stdout(&ok(&["scenes"]));
    for k in SceneKind::EVERY {
        let line =
            out.lines().find(|l| l.split_whitespace().next() == Some(k.name())).unwrap_or_else(|| panic!("{} missing:\n{out}", k.name()));
        assert!(line.contains(k.description()), "{line}");
    }
    let md = stdout(&ok(&["scenes", "--markdown"]));
    assert_eq!(md.lines().count(), SceneKind::EVERY.len() + 2);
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
        (&["--particles", "1"], &["invalid value '1' for '--particles <N>'", "2 <= N <= 10000000"]),
        (&["--particles", "-5"], &["invalid value '-5' for '--particles <N>'", "2 <= N <= 10000000"]),
        (&["--threads", "0"], &["invalid value '0' for '--threads <N>'", "1 <= N <= 1024"]),
        (&["--particles", "-5"], &["-5", "whole number"]),
        (&["--solver", "foo"], &["foo", "llf", "hll", "exact"]),
        (&["--mode", "bar"], &["bar", "corrected", "paper"]),
        (&["--cfl", "2"], &["cfl: 2", "0 < cfl <= 1"]),
        (&["--cfl", "nan"], &["cfl: NaN", "0 < cfl <= 1"]),
        (&["--gamma", "1"], &["gamma: 1", "1 < gamma <= 10"]),
        (&["--eta", "-1"], &["eta: -1", "0.8 <= eta <= 4"]),
        (&["--t-end", "0"], &["t-end: 0", "> 0"]),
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
        (&["--left", "-1,0,1"], &["left (rho): -1", "1e-15 <= density <= 1e15"]),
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

/// 2000 particles per unit length give sod 911 particles (the gas its waves reach), past the
/// 512 slots from which the step of the default scheme (the face form, order 2, hllc) splits
/// into a block per thread (at most the machine's logical CPUs).
#[test]
fn one_and_two_threads_give_the_same_csv() {
    let d = scratch("threads");
    let csv = |n: &str| {
        let p = d.join(format!("t{n}.csv"));
        ok(&["run", "--scene", "sod", "--particles", "2000", "--threads", n, "--out", p.to_str().unwrap()]);
        std::fs::read(p).unwrap()
    };
    let one = csv("1");
    let rows = one.iter().filter(|&&b| b == b'\n').count();
    assert!(rows > 1 + 512, "{rows} CSV lines: one block");
    assert_eq!(csv("2"), one);
    assert_eq!(csv("8"), one);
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
    assert!(o.status.code() == Some(2) && stderr(&o).contains("2 <= N <= 10000000"), "{}", stderr(&o));
}

/// The rows of a CSV file after its header, as numbers.
fn csv_rows(path: &PathBuf) -> (String, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_string();
    (header, lines.map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect()).collect())
}

/// Every scene has probes: a scene without its own gets the FMU's eight automatic ones
/// (x_k = a + (k + 1/2)(b - a)/8 over its window, for charge over (charge.width, tube.length)).
#[test]
fn probe_csv_works_on_every_scene_at_the_fmu_positions() {
    let d = scratch("probe-csv");
    let csv = d.join("probes.csv");
    let js = d.join("s.json");
    let o =
        ok(&["run", "--scene", "sod", "--particles", "50", "--probe-csv", csv.to_str().unwrap(), "--summary-json", js.to_str().unwrap()]);
    assert!(stdout(&o).contains("peak overpressure"), "{}", stdout(&o));
    let (header, rows) = csv_rows(&csv);
    let xs: Vec<f64> = header.split(',').skip(1).map(|c| c.strip_prefix("p@").unwrap().parse().unwrap()).collect();
    assert_eq!(xs, (0..8).map(|k| (k as f64 + 0.5) / 8.0).collect::<Vec<_>>(), "{header}");
    let s = json(&js);
    assert_eq!(rows.len() as u64, s["steps"].as_u64().unwrap() + 1, "one row at the start and one per substep");
    assert_eq!(s["probes"].as_array().unwrap().len(), 8);
    assert_eq!(rows[0][0], 0.0);
    assert_eq!(rows.last().unwrap()[0], 0.25);
    // charge (refused before): its probes lie in the gas outside the charge.
    let o = ok(&["run", "--scene", "charge", "--particles", "40", "--t-end", "1e-4", "--probe-csv", csv.to_str().unwrap()]);
    let (header, rows) = csv_rows(&csv);
    let (w, l) = (0.05, 2.5);
    let xs: Vec<f64> = header.split(',').skip(1).map(|c| c.strip_prefix("p@").unwrap().parse().unwrap()).collect();
    assert_eq!(xs, (0..8).map(|k| w + (k as f64 + 0.5) * (l - w) / 8.0).collect::<Vec<_>>(), "{header}");
    assert!(rows.iter().all(|r| r.len() == 9), "{}", stdout(&o));
    let missing = d.join("no-such-dir").join("p.csv");
    let o = sphblast(&["run", "--scene", "sod", "--particles", "50", "--probe-csv", missing.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
}

/// `--probe-dt`: rows at t = k dt, each the linear interpolation of the substep samples of the
/// same run; the wall gauge's CSV too. Bad values exit 2 naming the value and the range.
#[test]
fn probe_dt_gives_evenly_spaced_rows_interpolated_from_the_substeps() {
    let d = scratch("probe-dt");
    let (every, grid) = (d.join("every.csv"), d.join("grid.csv"));
    ok(&["run", "--scene", "sod", "--particles", "100", "--probe-csv", every.to_str().unwrap()]);
    ok(&["run", "--scene", "sod", "--particles", "100", "--probe-csv", grid.to_str().unwrap(), "--probe-dt", "0.01"]);
    let (h1, sub) = csv_rows(&every);
    let (h2, rows) = csv_rows(&grid);
    assert_eq!(h1, h2);
    // t_end = 0.25 = 25 dt: 26 rows, the last one at the end time.
    assert_eq!(rows.len(), 26);
    for (k, r) in rows.iter().enumerate() {
        let t = k as f64 * 0.01;
        assert_eq!(r[0], t);
        let j = sub.iter().rposition(|s| s[0] <= t).unwrap();
        for c in 1..r.len() {
            let want = if sub[j][0] == t || j + 1 == sub.len() {
                sub[j][c]
            } else {
                let (a, b) = (&sub[j], &sub[j + 1]);
                a[c] + (b[c] - a[c]) * (t - a[0]) / (b[0] - a[0])
            };
            assert!((r[c] - want).abs() <= 1e-14 * want.abs(), "t = {t}, column {c}: {} against {want}", r[c]);
        }
    }
    assert!(sub.len() > rows.len(), "the substeps are finer than dt ({} rows)", sub.len());
    // The wall gauge: rows every 1e-4 s up to the scene's end time, the peak among them no
    // higher than the gauge's (a peak between two grid times is missed, never exceeded).
    let (wall, js) = (d.join("wall.csv"), d.join("wall.json"));
    let args = ["run", "--scene", "free_air", "--particles", "10", "--wall-standoff", "3", "--threads", "1", "--probe-dt", "1e-4"];
    let mut a = args.to_vec();
    a.extend(["--wall-csv", wall.to_str().unwrap(), "--summary-json", js.to_str().unwrap()]);
    ok(&a);
    let j = json(&js);
    let (h, rows) = csv_rows(&wall);
    assert_eq!(h, "t,p");
    let t_end = j["t_end"].as_f64().unwrap();
    assert_eq!(rows.len(), (t_end / 1e-4 + 1e-9).floor() as usize + 1);
    assert!(rows.iter().enumerate().all(|(k, r)| r[0] == k as f64 * 1e-4), "{rows:?}");
    assert_eq!(rows[0][1], 101325.0);
    let peak = rows.iter().map(|r| r[1]).fold(f64::MIN, f64::max);
    let gauge = j["wall"]["wall_peak_pressure"].as_f64().unwrap();
    assert!(peak <= gauge && peak > 101325.0 + 0.1 * (gauge - 101325.0), "{peak} against {gauge}");
    for (dt, msg) in [("0", "probe-dt: 0"), ("-1e-3", "probe-dt: -0.001"), ("nan", "probe-dt: NaN"), ("1e-12", "probe-dt: 0.000000000001")]
    {
        let o = sphblast(&["run", "--scene", "sod", "--particles", "50", "--probe-csv", grid.to_str().unwrap(), "--probe-dt", dt]);
        assert_eq!(o.status.code(), Some(2), "{dt}: {}", stderr(&o));
        assert!(stderr(&o).contains(msg) && stderr(&o).contains("> 0 and finite"), "{dt}: {}", stderr(&o));
    }
    let o = sphblast(&["run", "--scene", "sod", "--particles", "50", "--probe-dt", "0.01"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--probe-dt applies only with --probe-csv or --wall-csv"), "{}", stderr(&o));
}

/// `--summary-json -`: stdout holds the JSON and nothing else; the rest goes to stderr.
#[test]
fn summary_json_dash_writes_only_the_json_to_stdout() {
    let d = scratch("json-stdout");
    let csv = d.join("p.csv");
    let o = ok(&["run", "--scene", "sod", "--particles", "50", "--summary-json", "-", "--out", csv.to_str().unwrap()]);
    let s: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("stdout is one JSON document");
    assert_eq!(s["scene"], "sod");
    assert!(stderr(&o).contains("sod | solver hllc") && stderr(&o).contains("wrote"), "{}", stderr(&o));
    assert!(csv.exists());
    assert!(!d.join("-").exists());
}

/// The start value of a variable in the committed modelDescription.xml.
fn fmu_start(xml: &str, name: &str) -> f64 {
    let at = xml.find(&format!("<ScalarVariable name=\"{name}\"")).unwrap_or_else(|| panic!("{name} in the XML"));
    let rest = &xml[at..];
    let s = &rest[rest.find("start=\"").expect("a start value") + 7..];
    s[..s.find('"').unwrap()].parse().unwrap()
}

/// The command line's charge scene is the FMU's default: energy, geometry, gas, resolution,
/// scheme and the end time of the default experiment.
#[test]
fn charge_defaults_are_the_fmu_start_values() {
    let xml = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/modelDescription.xml")).unwrap();
    let d = scratch("charge-defaults");
    let js = d.join("s.json");
    ok(&["run", "--scene", "charge", "--t-end", "1e-5", "--summary-json", js.to_str().unwrap()]);
    let s = json(&js);
    assert_eq!(s["charge_energy"].as_f64().unwrap(), fmu_start(&xml, "charge_energy"));
    assert_eq!(s["charge_energy"].as_f64().unwrap(), 1e8);
    assert_eq!(s["deposited_energy"].as_f64().unwrap(), 1e8);
    for (json_name, fmu_name) in [
        ("width", "charge.width"),
        ("tube_length", "tube.length"),
        ("ambient_density", "ambient.density"),
        ("ambient_pressure", "ambient.pressure"),
    ] {
        assert_eq!(s["charge"][json_name].as_f64().unwrap(), fmu_start(&xml, fmu_name), "{json_name}");
    }
    // The FMU's particles start at -1, "the scene's own default": the command line's.
    assert_eq!(fmu_start(&xml, "particles"), -1.0);
    assert_eq!(s["particles"].as_f64().unwrap(), SceneKind::Charge.defaults().particles as f64);
    assert_eq!(s["cfl"].as_f64().unwrap(), fmu_start(&xml, "cfl"));
    assert_eq!(s["gamma"].as_f64().unwrap(), fmu_start(&xml, "gamma"));
    assert_eq!(s["order"].as_f64().unwrap(), fmu_start(&xml, "order"));
    ok(&["run", "--scene", "charge", "--particles", "40", "--summary-json", js.to_str().unwrap()]);
    let stop = xml.find("stopTime=\"").map(|i| &xml[i + 10..]).map(|r| r[..r.find('"').unwrap()].parse::<f64>().unwrap()).unwrap();
    assert_eq!(json(&js)["t_end"].as_f64().unwrap(), stop);
}

/// The progress bar draws on a terminal (here a pseudo-terminal from `script`, with the
/// delay set to 0), never into a pipe, and not with --no-progress.
#[test]
fn progress_bar_only_on_a_terminal() {
    let run = [BIN, "run", "--scene", "sod", "--particles", "200"];
    let o = Command::new(BIN).args(&run[1..]).env("SPHBLAST_PROGRESS_AFTER", "0").output().unwrap();
    assert!(o.status.success() && !stderr(&o).contains("(eta"), "{}", stderr(&o));
    if !std::path::Path::new("/usr/bin/script").exists() {
        eprintln!("no /usr/bin/script: the terminal half of this test is skipped");
        return;
    }
    let pty = |extra: &str| {
        let cmd = format!("{} {extra}", run.join(" "));
        let o = Command::new("/usr/bin/script").args(["-qec", &cmd, "/dev/null"]).env("SPHBLAST_PROGRESS_AFTER", "0").output().unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o)
    };
    let shown = pty("");
    assert!(shown.contains("(eta") && shown.contains("t = "), "{shown}");
    assert!(shown.contains("sod | solver"), "{shown}");
    let quiet = pty("--no-progress");
    assert!(!quiet.contains("(eta") && quiet.contains("sod | solver"), "{quiet}");
}

/// Each blast flag with a scene it does not apply to, and bad blast values: exit 2, naming
/// the flag and what is allowed.
#[test]
fn blast_flags_are_usage_errors_elsewhere_and_check_their_values() {
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--scene", "sod", "--geometry", "spherical"],
            &["--geometry applies only to --scene sedov or --scene free_air or --scene noh", "got --scene sod"],
        ),
        (&["--scene", "charge", "--probe-radii", "1,2"], &["--probe-radii applies only to --scene sedov or --scene free_air"]),
        (&["--scene", "sedov", "--charge-model", "tnt"], &["--charge-model applies only to --scene free_air", "got --scene sedov"]),
        (&["--scene", "sedov", "--charge-mass", "2"], &["--charge-mass applies only to --scene free_air"]),
        (&["--scene", "charge", "--charge-radius", "0.1"], &["--charge-radius applies only to --scene free_air"]),
        (&["--scene", "sedov", "--ambient-pressure", "1"], &["--ambient-pressure applies only to --scene charge or --scene free_air"]),
        (
            &["--scene", "sod", "--ambient-density", "1"],
            &["--ambient-density applies only to --scene charge or --scene sedov or --scene free_air"],
        ),
        (&["--scene", "free_air", "--charge-radius", "0.1"], &["--charge-radius applies only to --charge-model balloon"]),
        (&["--scene", "free_air", "--charge-energy", "1e6"], &["--charge-energy applies only to --charge-model balloon"]),
        (&["--scene", "free_air", "--geometry", "conical"], &["conical", "planar", "cylindrical", "spherical"]),
        (&["--scene", "free_air", "--charge-model", "c4"], &["c4", "balloon", "tnt"]),
        (&["--scene", "free_air", "--charge-mass", "-1"], &["charge-mass: -1", "0 < charge.mass <= 1e12 kg"]),
        (&["--scene", "free_air", "--geometry", "cylindrical", "--charge-mass", "0"], &["charge-mass: 0", "<= 1e12 kg/m"]),
        (
            &["--scene", "free_air", "--charge-model", "balloon", "--charge-radius", "-0.1"],
            &["charge-radius: -0.1", "0 < charge.radius <= 1e7 m"],
        ),
        (&["--scene", "free_air", "--probe-radii", "1,x"], &["--probe-radii", "'x'"]),
        (&["--scene", "sedov", "--far-spacing", "0.01"], &["--far-spacing applies only to --scene free_air", "got --scene sedov"]),
        (&["--scene", "free_air", "--far-spacing", "0.2"], &["far-spacing: 0.2", "0 < far_spacing <= 0.05"]),
        (&["--scene", "free_air", "--probe-radii", "1,-2"], &["probe-radii: -2", "0 < probe_radii <= 1e7 m"]),
        (&["--scene", "sedov", "--charge-energy", "0"], &["charge-energy: 0", "0 < charge_energy <= 1e20 J"]),
        (&["--scene", "sedov", "--geometry", "planar", "--charge-energy", "nan"], &["charge-energy: NaN", "<= 1e20 J/m2"]),
        (&["--scene", "sedov", "--ambient-density", "0"], &["ambient-density: 0", "1e-15 <= ambient.density <= 1e15 kg/m3"]),
        (&["--scene", "sedov", "--afterburn-energy", "1e9"], &["--afterburn-energy applies only to --scene free_air", "got --scene sedov"]),
        (&["--scene", "free_air", "--afterburn-energy", "1e9"], &["--afterburn-energy needs --afterburn-end"]),
        (&["--scene", "free_air", "--afterburn-end", "1e-3"], &["--afterburn-start and --afterburn-end need --afterburn-energy"]),
        (
            &["--scene", "free_air", "--charge-model", "balloon", "--afterburn-energy", "1e9", "--afterburn-end", "1e-3"],
            &["--afterburn-energy applies only to --charge-model tnt"],
        ),
        (
            &["--scene", "free_air", "--afterburn-energy", "-1", "--afterburn-end", "1e-3"],
            &["afterburn-energy: -1", "0 <= Q <= 2.1e10 J/m3"],
        ),
        (
            &["--scene", "free_air", "--afterburn-energy", "1e9", "--afterburn-start", "2e-3", "--afterburn-end", "1e-3"],
            &["afterburn-end: 0.001", "> the start of the release (0.002 s)"],
        ),
        (&["--scene", "sedov", "--programmed-burn"], &["--programmed-burn applies only to --scene free_air", "got --scene sedov"]),
        (
            &["--scene", "free_air", "--charge-model", "balloon", "--programmed-burn", "true"],
            &["--programmed-burn applies only to --charge-model tnt"],
        ),
        (
            &["--scene", "free_air", "--charge-model", "balloon", "--programmed-burn", "false"],
            &["--programmed-burn false: --programmed-burn applies only to --charge-model tnt"],
        ),
        (&["--scene", "free_air", "--programmed-burn", "maybe"], &["invalid value 'maybe' for '--programmed-burn [<BOOL>]'"]),
    ];
    for (extra, expect) in cases {
        refused(extra, expect);
    }
    // The exact solver cannot take the JWL products: a clear refusal of the arguments (exit 2),
    // not numbers.
    let o = sphblast(&["run", "--scene", "free_air", "--particles", "10", "--solver", "exact"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("exact Riemann solver needs ideal-gas") && stderr(&o).contains("use llf, hll or hllc"), "{}", stderr(&o));
}

/// A small spherical Sedov run: the JSON has the numerical and exact shock radius, within 2 %
/// at N = 100 (measured +0.89 % with hll; +0.45 % at N = 200, +0.11 % at N = 800).
#[test]
fn sedov_reports_its_shock_radius() {
    let d = scratch("sedov");
    let js = d.join("sedov.json");
    let o = ok(&["run", "--scene", "sedov", "--solver", "hll", "--particles", "100", "--summary-json", js.to_str().unwrap()]);
    let s = json(&js);
    let (r, re) = (s["shock_radius"].as_f64().unwrap(), s["shock_radius_exact"].as_f64().unwrap());
    assert!((re - 1.0327775).abs() < 1e-6, "exact spherical R at E = rho0 = t = 1 is xi0 = 1.0327775: {re}");
    assert!((r / re - 1.0).abs() < 0.02, "shock radius {r} vs {re}");
    assert_eq!(s["geometry"], "spherical");
    assert_eq!(s["reference"], "sedov");
    assert_eq!(s["deposited_energy"].as_f64(), Some(1.0));
    assert!(s["energy_drift"].as_f64().unwrap().abs() < 1e-12);
    assert!(s["particle_steps"].as_u64().unwrap() < s["steps"].as_u64().unwrap() * s["particle_count"].as_u64().unwrap());
    let out = stdout(&o);
    assert!(out.contains("shock radius") && out.contains("exact 1.03277"), "{out}");
    // Planar and cylindrical through the same flags, with the default scheme (order 2,
    // hllc; measured at N = 100: planar -1.38 %, cylindrical +0.29 %).
    for (g, xi0) in [("planar", 1.2289650), ("cylindrical", 1.0040216)] {
        ok(&["run", "--scene", "sedov", "--geometry", g, "--particles", "100", "--summary-json", js.to_str().unwrap()]);
        let s = json(&js);
        assert!((s["shock_radius_exact"].as_f64().unwrap() - xi0).abs() < 1e-6, "{g}");
        assert!((s["shock_radius"].as_f64().unwrap() / xi0 - 1.0).abs() < 0.02, "{g}");
    }
}

/// A free_air tnt run finishes (short end time; the products/air interface is tracked).
#[test]
fn free_air_tnt_runs() {
    let d = scratch("free_air");
    let js = d.join("fa.json");
    ok(&[
        "run",
        "--scene",
        "free_air",
        "--charge-mass",
        "1",
        "--particles",
        "10",
        "--t-end",
        "2e-4",
        "--summary-json",
        js.to_str().unwrap(),
    ]);
    let s = json(&js);
    assert_eq!(s["time"].as_f64(), Some(2e-4));
    assert_eq!(s["blast"]["charge_model"], "tnt");
    // The summary records what was run, defaults filled in: 1 kg at 1630 kg/m³ is a sphere
    // of (3/(4π 1630))^(1/3) m holding the JWL E0 = 7e9 J/m³ × its volume, detonated.
    let b = &s["blast"];
    let r_c = (3.0 / (4.0 * std::f64::consts::PI * 1630.0)).cbrt();
    assert!((b["charge_radius"].as_f64().unwrap() / r_c - 1.0).abs() < 1e-12, "{b}");
    assert!((b["charge_energy"].as_f64().unwrap() / (7e9 / 1630.0) - 1.0).abs() < 1e-12, "{b}");
    assert_eq!((b["ambient_density"].as_f64(), b["ambient_pressure"].as_f64()), (Some(1.225), Some(101325.0)), "{b}");
    assert_eq!(b["programmed_burn"], true, "{b}");
    assert_eq!(b["probe_radii"].as_array().unwrap().len(), s["probes"].as_array().unwrap().len(), "{b}");
    assert!(b["far_spacing"].as_f64().unwrap() > 0.0 && b["outer_radius"].as_f64().unwrap() > 10.0, "{b}");
    assert_eq!(s["interface_positions"].as_array().unwrap().len(), 1);
    let x = s["interface_positions"][0].as_f64().unwrap();
    assert!(x > 0.0527 && x < 1.0, "the products expand: interface at {x}");
    assert!(s["energy_drift"].as_f64().unwrap().abs() < 1e-12);
    // Not yet arrived at the default probes (1 m and beyond) at 0.2 ms: KB values without
    // ratios of the times.
    let kb = s["kingery_bulmash"].as_array().unwrap();
    assert_eq!(kb.len(), s["probes"].as_array().unwrap().len());
    assert_eq!(kb[0]["scaled_distance"].as_f64(), Some(1.0));
    assert!((kb[0]["peak_overpressure"].as_f64().unwrap() / 9.3486e5 - 1.0).abs() < 1e-4, "KB P_so at Z = 1: {}", kb[0]);
    assert!(kb[0]["arrival_ratio"].is_null() && kb[0]["impulse_ratio"].is_null());
    // Arrived at 0.5 m by 0.3 ms: the ratios are there (measured at N = 10: peak 0.905,
    // arrival 1.012).
    ok(&[
        "run",
        "--scene",
        "free_air",
        "--particles",
        "10",
        "--probe-radii",
        "0.5",
        "--t-end",
        "3e-4",
        "--summary-json",
        js.to_str().unwrap(),
    ]);
    let s = json(&js);
    let kb = &s["kingery_bulmash"][0];
    let (peak, arrival) = (kb["peak_ratio"].as_f64().unwrap(), kb["arrival_ratio"].as_f64().unwrap());
    assert!(peak > 0.8 && peak < 1.1 && (arrival - 1.0).abs() < 0.05, "{kb}");
    // A balloon, cylindrical, with its own radius and energy.
    ok(&[
        "run",
        "--scene",
        "free_air",
        "--charge-model",
        "balloon",
        "--geometry",
        "cylindrical",
        "--charge-radius",
        "0.1",
        "--charge-energy",
        "1e6",
        "--probe-radii",
        "0.5,1",
        "--particles",
        "10",
        "--t-end",
        "2e-4",
        "--summary-json",
        js.to_str().unwrap(),
    ]);
    let s = json(&js);
    assert_eq!(s["deposited_energy"].as_f64(), Some(1e6));
    assert_eq!(s["geometry"], "cylindrical");
}

/// free_air counts shells across the charge radius: its default resolution is 20, not the
/// tubes' 400 (which would cost 400x as much).
#[test]
fn free_air_default_resolution_is_twenty_shells_across_the_charge() {
    let o = ok(&["run", "--scene", "free_air", "--t-end", "2e-4", "--probe-radii", "0.3"]);
    assert!(stdout(&o).contains("N = 20 ("), "{}", stdout(&o));
    let o = ok(&["run", "--scene", "sedov", "--t-end", "0.05"]);
    assert!(stdout(&o).contains("N = 400 ("), "{}", stdout(&o));
}

#[test]
fn piston_reports_the_wall_pressure_and_checks_its_velocity() {
    let d = scratch("piston");
    let js = d.join("piston.json");
    let o = ok(&["run", "--scene", "piston", "--piston-velocity", "-1", "--particles", "100", "--summary-json", js.to_str().unwrap()]);
    let out = stdout(&o);
    assert!(out.contains("L1 (piston)") && out.contains("wall pressure 0.27") && out.contains("(exact 0.273586"), "{out}");
    let j = json(&js);
    assert_eq!(j["scene"], "piston");
    assert_eq!(j["reference"], "piston");
    assert_eq!(j["piston_velocity"], -1.0);
    let (p, pe) = (j["wall_pressure"].as_f64().unwrap(), j["wall_pressure_exact"].as_f64().unwrap());
    assert!((pe - 0.273586).abs() < 1e-6 && (p / pe - 1.0).abs() < 0.01, "{p} vs {pe}");
    assert!(j["l1"]["rho"].as_f64().unwrap() < 0.05);
    // Absent for the other scenes.
    let js2 = d.join("sod.json");
    ok(&["run", "--scene", "sod", "--particles", "50", "--summary-json", js2.to_str().unwrap()]);
    assert!(json(&js2).get("wall_pressure").is_none());
    let cases: &[(&[&str], &[&str])] = &[
        (&["--scene", "sod", "--piston-velocity", "1"], &["--piston-velocity applies only to --scene piston", "got --scene sod"]),
        (&["--scene", "piston", "--piston-velocity", "nan"], &["piston-velocity: NaN", "finite, -1000 <= V <= 1000"]),
        (&["--scene", "piston", "--piston-velocity", "-inf"], &["piston-velocity: -inf", "finite"]),
        (&["--scene", "piston", "--piston-velocity", "2000"], &["piston-velocity: 2000", "-1000 <= V <= 1000"]),
        (&["--scene", "piston", "--piston-velocity", "fast"], &["fast"]),
    ];
    for (extra, expect) in cases {
        let mut args = vec!["run", "--particles", "20"];
        args.extend_from_slice(extra);
        let o = sphblast(&args);
        let err = stderr(&o);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert_ne!(o.status.code(), Some(101), "{args:?} panicked: {err}");
        for e in *expect {
            assert!(err.contains(e), "{args:?}: '{e}' not in: {err}");
        }
    }
}

/// `--wall-csv`: the wall gauge's (t, p) history of a free_air run with a wall at standoff,
/// one row at the start and one per substep, whose peak and positive-phase impulse are the
/// summary's; a usage error (exit 2, nothing run) without a wall.
#[test]
fn wall_csv_writes_the_wall_pressure_history() {
    let d = scratch("wall-csv");
    let csv = d.join("wall.csv");
    let js = d.join("s.json");
    let args = ["run", "--scene", "free_air", "--particles", "10", "--wall-standoff", "3", "--threads", "1"];
    let mut a = args.to_vec();
    a.extend(["--wall-csv", csv.to_str().unwrap(), "--summary-json", js.to_str().unwrap()]);
    ok(&a);
    let j = json(&js);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,p"));
    let rows: Vec<(f64, f64)> = lines
        .map(|l| {
            let (t, p) = l.split_once(',').unwrap();
            (t.parse().unwrap(), p.parse().unwrap())
        })
        .collect();
    assert_eq!(rows.len() as u64, j["steps"].as_u64().unwrap() + 1);
    assert_eq!(rows[0], (0.0, 101325.0));
    assert!(rows.windows(2).all(|w| w[1].0 > w[0].0));
    assert!((rows.last().unwrap().0 - j["t_end"].as_f64().unwrap()).abs() < 1e-12);
    let w = &j["wall"];
    let peak = rows.iter().map(|r| r.1).fold(f64::MIN, f64::max);
    assert_eq!(peak, w["wall_peak_pressure"].as_f64().unwrap());
    // Positive-phase impulse from the history (trapezoids of the overpressure from the
    // arrival while it stays >= 0) against the gauge's own.
    let ta = w["wall_arrival_time"].as_f64().unwrap();
    let mut imp = 0.0;
    let mut started = false;
    for r in rows.windows(2) {
        let (q0, q1) = (r[0].1 - 101325.0, r[1].1 - 101325.0);
        if r[1].0 >= ta {
            started = true;
        }
        if started {
            if q1 < 0.0 {
                break;
            }
            imp += 0.5 * (q0.max(0.0) + q1) * (r[1].0 - r[0].0);
        }
    }
    let i_w = w["wall_impulse"].as_f64().unwrap();
    assert!(i_w > 0.0 && (imp - i_w).abs() < 0.05 * i_w, "history {imp} vs gauge {i_w}");
    // Without a wall: a usage error before the run.
    let other = d.join("none.csv");
    let o = sphblast(&["run", "--scene", "free_air", "--particles", "10", "--wall-csv", other.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--wall-csv needs --scene free_air with --wall-standoff"), "{}", stderr(&o));
    assert!(!other.exists());
}

/// Found by an outside user's audit (2026-12-24), each a wrong or falsely perfect answer
/// with exit 0 before: a boosted Riemann problem is scored in its own frame (its L1 equals
/// the one at rest to round-off, instead of 0 once the waves left a window fixed in the
/// lab); a huge end time is refused instead of wrapping the particle count to 10 particles;
/// extreme states are refused; the pair form's Sedov shock radius is the shock's, not the
/// half-crossing of its hot centre (it was −74 %); an unwritable output path and a
/// combination the library does not run exit 2 before the run.
#[test]
fn audit_findings_stay_fixed() {
    let l1 = |u: &str| {
        let left = format!("1,{u},1");
        let right = format!("0.125,{u},0.1");
        let o = ok(&["run", "--scene", "riemann", "--particles", "200", "--left", &left, "--right", &right, "--summary-json", "-"]);
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        v["l1"]["rho"].as_f64().expect("an L1 for the boosted problem")
    };
    let rest = l1("0");
    assert!(rest > 1e-4, "{rest}");
    for u in ["5", "-20"] {
        let e = l1(u);
        assert!((e / rest - 1.0).abs() < 1e-9, "boost {u}: L1 rho {e} against {rest} at rest");
    }
    for (args, expect) in [
        (&["run", "--scene", "sod", "--t-end", "1e17"][..], "this scene would need 7.9319e19 by t_end = 100000000000000000 s"),
        (&["run", "--scene", "riemann", "--left", "1e300,0,1"][..], "left (rho): 1e300 (allowed: 1e-15 <= density <= 1e15)"),
        (&["run", "--scene", "riemann", "--x0", "1e17"][..], "|x0| <= 1e6"),
        (&["run", "--scene", "sod", "--solver", "hllc", "--mode", "paper"][..], "hllc"),
        (&["run", "--scene", "sod", "--particles", "50", "--out", "/proc/no/x.csv"][..], "/proc/no"),
        (&["run", "--scene", "sod", "--particles", "50", "--summary-json", "/proc/x.json"][..], "cannot write /proc/x.json"),
    ] {
        let o = sphblast(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(expect), "{args:?}: '{expect}' not in {}", stderr(&o));
        assert!(stdout(&o).is_empty(), "{args:?}: refused before the run, no summary");
    }
    let o = ok(&[
        "run",
        "--scene",
        "sedov",
        "--geometry",
        "spherical",
        "--solver",
        "llf",
        "--mode",
        "paper",
        "--particles",
        "200",
        "--summary-json",
        "-",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let (r, exact) = (v["shock_radius"].as_f64().unwrap(), v["shock_radius_exact"].as_f64().unwrap());
    // Measured +0.71 %.
    assert!((r / exact - 1.0).abs() < 0.02, "pair-form Sedov shock radius {r} against {exact}");
    // A probe ten thousand kilometres away (t_end 6e4 s) is refused by the step budget after
    // 100 steps instead of running for ever (one beyond 1e7 m at parsing); `--max-steps`
    // takes a whole number.
    let o = sphblast(&["run", "--scene", "free_air", "--probe-radii", "1e7"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("beyond the budget of 100000000"), "{}", stderr(&o));
    let o = sphblast(&["run", "--scene", "free_air", "--probe-radii", "1e7", "--max-steps", "-3"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// Flags that would be ignored, outputs that would overwrite each other, and `-` where only a
/// file makes sense are refused (exit 2, the flag named); mode paper refuses a TNT charge
/// before the run instead of failing in it.
#[test]
fn flags_that_would_be_ignored_or_clobber_an_output_are_refused() {
    let d = scratch("refused");
    let o_csv = d.join("o.csv");
    let o = o_csv.to_str().unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (&["--scene", "sedov", "--layout", "equal_mass"], &["--layout applies only to --scene sod", "got --scene sedov"]),
        (&["--scene", "charge", "--layout", "geometric"], &["--layout applies only to", "got --scene charge"]),
        (&["--scene", "sod", "--order", "1", "--limiter", "minmod"], &["--limiter applies only to --order 2", "--order 1"]),
        (&["--scene", "sod", "--mode", "paper", "--limiter", "mc"], &["--limiter applies only to --order 2", "--mode paper"]),
        (&["--scene", "sod", "--out", o, "--probe-csv", o], &["--probe-csv", "is also the path of --out"]),
        (&["--scene", "sod", "--out", o, "--summary-json", o], &["--summary-json", "is also the path of --out"]),
        (&["--scene", "sod", "--out", "-"], &["--out -", "only --summary-json takes - (stdout)"]),
        (&["--scene", "sod", "--probe-csv", "-"], &["--probe-csv -"]),
        (&["--scene", "free_air", "--mode", "paper"], &["mode paper", "JWL", "use mode corrected"]),
    ];
    for (extra, expect) in cases {
        refused(extra, expect);
        assert!(!o_csv.exists(), "{extra:?} wrote {o}");
    }
    // A tube takes --layout, order 2 takes --limiter, distinct files are fine.
    let js = d.join("s.json");
    ok(&[
        "run",
        "--scene",
        "sod",
        "--particles",
        "50",
        "--layout",
        "equal_mass",
        "--limiter",
        "minmod",
        "--out",
        o,
        "--summary-json",
        js.to_str().unwrap(),
    ]);
    assert!(o_csv.exists() && js.exists());
}

/// A reader that closes stdout early (`sphblast ... | head -1`) ends the printing, not the
/// command: no panic, exit 0, and the files are written.
#[test]
fn a_closed_stdout_pipe_ends_the_printing_quietly() {
    use std::process::Stdio;
    // `sphblast <args>` with stdout's read end closed before the run prints (it computes first).
    let with_closed_stdout = |args: &[&str]| {
        let mut child = Command::new(BIN).args(args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("start sphblast");
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{args:?}: {}", stderr(&o));
    };
    let d = scratch("pipe");
    let js = d.join("s.json");
    let csv = d.join("p.csv");
    with_closed_stdout(&[
        "run",
        "--scene",
        "sod",
        "--particles",
        "400",
        "--out",
        csv.to_str().unwrap(),
        "--summary-json",
        js.to_str().unwrap(),
    ]);
    assert!(js.exists() && csv.exists());
    // The summary to a closed stdout too.
    with_closed_stdout(&["run", "--scene", "sod", "--particles", "400", "--summary-json", "-"]);
}

/// The summary's gamma is the one the run used: noh and leblanc are defined with 5/3; a value
/// other than 1.4 replaces it.
#[test]
fn the_summary_reports_the_gamma_the_run_used() {
    for scene in ["noh", "leblanc"] {
        let s: serde_json::Value =
            serde_json::from_str(&stdout(&ok(&["run", "--scene", scene, "--particles", "50", "--summary-json", "-"]))).unwrap();
        assert_eq!(s["gamma"].as_f64().unwrap(), 5.0 / 3.0, "{scene}");
        let s: serde_json::Value =
            serde_json::from_str(&stdout(&ok(&["run", "--scene", scene, "--particles", "50", "--gamma", "1.3", "--summary-json", "-"])))
                .unwrap();
        assert_eq!(s["gamma"].as_f64().unwrap(), 1.3, "{scene}");
    }
    let s: serde_json::Value =
        serde_json::from_str(&stdout(&ok(&["run", "--scene", "sod", "--particles", "50", "--summary-json", "-"]))).unwrap();
    assert_eq!(s["gamma"].as_f64().unwrap(), 1.4);
}

/// Before the blast arrives a Kingery-Bulmash row has no ratios (null, not 0); a probe outside
/// the curves' range is named in a note instead of silently left out.
#[test]
fn kingery_bulmash_rows_before_arrival_and_out_of_range() {
    let s: serde_json::Value =
        serde_json::from_str(&stdout(&ok(&["run", "--scene", "free_air", "--particles", "10", "--t-end", "1e-7", "--summary-json", "-"])))
            .unwrap();
    let kb = &s["kingery_bulmash"][0];
    assert!(kb["peak_ratio"].is_null() && kb["arrival_ratio"].is_null(), "{kb}");
    let o = ok(&["run", "--scene", "free_air", "--particles", "10", "--probe-radii", "1,50", "--t-end", "2e-3"]);
    let out = stdout(&o);
    assert!(out.contains("not compared with Kingery-Bulmash: the probes at r = 50 m"), "{out}");
}

/// `table --solver hllc` runs hllc in mode corrected only (it has no pair form), as its help
/// says, instead of a failed paper row.
#[test]
fn table_runs_hllc_in_mode_corrected_only() {
    let o = ok(&["table", "--scene", "sod", "--particles", "50", "--solver", "hllc"]);
    let out = stdout(&o);
    assert!(out.contains("| sod | hllc | corrected |"), "{out}");
    assert!(!out.contains("paper"), "{out}");
    let o = sphblast(&["table", "--scene", "sod", "--particles", "50", "--threads", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("threads") && !stderr(&o).contains("sod llf"), "{}", stderr(&o));
}

/// Values that would overflow a layout, and choices that leave nothing to run, are refused
/// with exit 2, naming the value and its range (an outside audit: 1e308 gave infinite masses
/// or an internal panic, a sedov probe beyond the outer wall only "not arrived", `table
/// --solver hllc --mode paper` an empty table with exit 0).
#[test]
fn values_beyond_the_layouts_range_are_refused_naming_them() {
    let cases: &[(&[&str], &[&str])] = &[
        (&["--scene", "charge", "--ambient-density", "1e308"], &["ambient-density", "1e308", "<= 1e15"]),
        (&["--scene", "charge", "--tube-length", "1e308"], &["tube-length", "1e308"]),
        (&["--scene", "free_air", "--charge-mass", "1e308"], &["charge-mass", "1e308", "<= 1e12"]),
        (&["--scene", "free_air", "--wall-standoff", "1e308"], &["wall-standoff", "1e308", "at most 1e7 m"]),
        (&["--scene", "free_air", "--charge-model", "balloon", "--charge-radius", "1e308"], &["charge-radius", "1e308"]),
        (&["--scene", "free_air", "--ambient-pressure", "1e308"], &["ambient-pressure", "1e308"]),
        (&["--scene", "sedov", "--probe-radii", "2"], &["probe-radii", "inside the outer wall"]),
    ];
    for (extra, expect) in cases {
        refused(extra, expect);
    }
    let o = sphblast(&["table", "--particles", "20", "--scene", "sod", "--solver", "hllc", "--mode", "paper"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--mode corrected only"), "{}", stderr(&o));
}

/// Two outputs naming one file are refused however the path is spelled: through `..`, or a
/// symbolic link to it.
#[test]
fn one_file_named_twice_is_refused_through_dot_dot_and_links() {
    let d = scratch("same-file");
    let a = d.join("a.csv");
    std::fs::write(&a, "keep").unwrap();
    let dotdot = d.join("..").join(d.file_name().unwrap()).join("a.csv");
    let link = d.join("link.csv");
    std::os::unix::fs::symlink(&a, &link).unwrap();
    for other in [&dotdot, &link] {
        refused(&["--scene", "sod", "--out", a.to_str().unwrap(), "--probe-csv", other.to_str().unwrap()], &["is also the path of --out"]);
    }
    assert_eq!(std::fs::read_to_string(&a).unwrap(), "keep", "nothing was written");
    // A link to a file that does not exist yet (writing through it would create it), in a
    // chain of two links with a relative target.
    let (b, dangling, chain) = (d.join("b.csv"), d.join("dangling.csv"), d.join("chain.csv"));
    std::os::unix::fs::symlink("b.csv", &dangling).unwrap();
    std::os::unix::fs::symlink("dangling.csv", &chain).unwrap();
    for other in [&dangling, &chain] {
        refused(&["--scene", "sod", "--out", b.to_str().unwrap(), "--probe-csv", other.to_str().unwrap()], &["is also the path of --out"]);
    }
    assert!(!b.exists() && std::fs::symlink_metadata(&dangling).unwrap().file_type().is_symlink());
}

/// `--max-steps` takes the notation the docs use (1e8) and refuses 0 with its range.
#[test]
fn max_steps_takes_exponent_notation_and_refuses_zero() {
    ok(&["run", "--scene", "sod", "--particles", "20", "--max-steps", "1e8"]);
    for bad in ["0", "-3", "0.5", "x"] {
        refused(&["--scene", "sod", "--max-steps", bad], &["--max-steps", "a whole number >= 1"]);
    }
}

/// `table` and `bench` score errors against a reference: a scene without one is refused at
/// once (exit 2), naming the scenes that have one.
#[test]
fn table_and_bench_refuse_a_scene_without_a_reference() {
    let d = scratch("no-reference");
    for args in [
        vec!["table", "--scene", "free_air", "--particles", "5"],
        vec!["bench", "--quick", "--scene", "free_air", "--no-scaling", "--out-dir", d.to_str().unwrap()],
    ] {
        let o = sphblast(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("--scene free_air: the scene has no reference") && err.contains("sod,"), "{err}");
    }
}

/// A probe inside the charge (TNT, the default model) is run but warned about: it reads the
/// products, not a blast arriving through the air.
#[test]
fn a_probe_inside_the_charge_is_warned_about() {
    let o = ok(&["run", "--scene", "free_air", "--particles", "5", "--probe-radii", "0.01,1", "--t-end", "1e-5"]);
    let err = stderr(&o);
    assert!(err.contains("warning: probe 1 at 0.01 m lies inside the charge, whose edge is at 0.0527118 m"), "{err}");
    assert!(!err.contains("probe 2"), "{err}");
}

/// A shock tube whose layout leaves the lighter gas's particles far apart says so (riemann
/// with a density ratio 3.4e-5: 171x with the geometric layout); equal spacing and sod do not.
#[test]
fn a_coarse_light_side_is_warned_about() {
    let warned = |args: &[&str]| stderr(&ok(args)).contains("farther apart than those of the denser one");
    let riemann = ["run", "--scene", "riemann", "--left", "1,0,1", "--right", "3.4e-5,0,0.1", "--particles", "50"];
    assert!(stderr(&ok(&riemann)).contains("start 171.499x farther apart"));
    assert!(!warned(&[&riemann[..], &["--layout", "equal_spacing"]].concat()));
    assert!(!warned(&["run", "--scene", "sod", "--particles", "50"]));
    // The threshold (30x): leblanc's 1000:1 in the geometric layout (31.6x) warns, a density
    // ratio of 800 (28.3x) does not; equal masses warn from a ratio of 30 on.
    assert!(warned(&["run", "--scene", "leblanc", "--layout", "geometric", "--particles", "50"]));
    let tube = |right: &'static str, layout: &'static str| {
        ["run", "--scene", "riemann", "--left", "1,0,1", "--right", right, "--layout", layout, "--particles", "50"]
    };
    assert!(!warned(&tube("1.25e-3,0,0.1", "geometric")));
    assert!(warned(&tube("0.025,0,0.1", "equal_mass")));
}

/// `--mode paper` on a flow that starts supersonic in the scene's frame (sjogreen: |u|/c =
/// 2.67) warns that the pair form depends on the frame; subsonic sod and the face form do not.
#[test]
fn mode_paper_warns_on_a_supersonic_start() {
    let warned = |args: &[&str]| stderr(&ok(args)).contains("mode paper (the pair form) depends on the frame");
    assert!(warned(&["run", "--scene", "sjogreen", "--mode", "paper", "--particles", "50"]));
    // In a retreating piston's frame (the pair form's), the gas at rest moves at 3 > c = 1.18.
    assert!(warned(&["run", "--scene", "piston", "--piston-velocity", "-3", "--mode", "paper", "--particles", "50"]));
    assert!(!warned(&["run", "--scene", "piston", "--piston-velocity", "-1", "--mode", "paper", "--particles", "50"]));
    assert!(!warned(&["run", "--scene", "sod", "--mode", "paper", "--particles", "50"]));
    assert!(!warned(&["run", "--scene", "sjogreen", "--particles", "50"]));
}
