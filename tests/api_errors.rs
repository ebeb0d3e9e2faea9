//! The library's public API refuses bad input with a typed error naming the value, and leaves
//! the state as it was: a step cap, scene parameters of other scenes, a hand-made setup with a
//! non-physical material or state, a paper-mode TNT charge, an L1 window that is no interval.

use sphblast::SolverError;
use sphblast::config::{Mode, SchemeConfig};
use sphblast::diagnostics::l1_errors;
use sphblast::eos::Material;
use sphblast::scenes::{Layout, SceneKind, SceneParams, build};
use sphblast::simulation::Simulation;

fn sod(n: usize) -> (Simulation, sphblast::scenes::Scene) {
    let scene = build(SceneKind::Sod, &SceneParams { particles: n, ..Default::default() }).unwrap();
    (Simulation::new(scene.setup.clone(), SchemeConfig::default()).unwrap(), scene)
}

/// The bits of every particle's state.
fn bits(sim: &Simulation) -> Vec<u64> {
    let p = sim.particles();
    (0..p.len()).flat_map(|i| [p.x[i][0], p.u[i][0], p.rho[i], p.energy[i]]).map(f64::to_bits).collect()
}

#[test]
fn a_step_cap_that_is_not_positive_is_refused_and_changes_nothing() {
    let (mut sim, _) = sod(100);
    sim.step(f64::INFINITY).unwrap();
    let before = (bits(&sim), sim.time(), sim.stats().steps);
    for cap in [f64::NAN, -1.0, 0.0, f64::NEG_INFINITY] {
        match sim.step(cap) {
            Err(SolverError::InvalidConfig { field, .. }) => assert_eq!(field, "dt_cap"),
            other => panic!("step({cap}): {other:?}"),
        }
        assert_eq!((bits(&sim), sim.time(), sim.stats().steps), before, "step({cap}) changed the state");
    }
    // And the run goes on as if nothing had been asked.
    sim.advance_to(0.25).unwrap();
    assert_eq!(sim.time(), 0.25);
}

#[test]
fn scene_parameters_of_other_scenes_and_a_bad_eta_are_refused() {
    let sedov_layout = SceneParams { layout: Some(Layout::EqualMass), ..Default::default() };
    match build(SceneKind::Sedov, &sedov_layout) {
        Err(SolverError::Conflict(m)) => assert!(m.contains("layout applies only to the shock tubes"), "{m}"),
        other => panic!("{:?}", other.map(|_| ())),
    }
    // A tube takes it.
    assert!(build(SceneKind::Sod, &SceneParams { particles: 50, ..sedov_layout }).is_ok());
    let piston = SceneParams { piston_velocity: Some(3.0), ..Default::default() };
    match build(SceneKind::Sod, &piston) {
        Err(SolverError::Conflict(m)) => assert!(m.contains("piston_velocity applies only to scene piston"), "{m}"),
        other => panic!("{:?}", other.map(|_| ())),
    }
    for eta in [0.0, 0.5, 100.0, f64::NAN] {
        match build(SceneKind::Sod, &SceneParams { eta, ..Default::default() }) {
            Err(SolverError::InvalidConfig { field, allowed, .. }) => {
                assert_eq!((field.as_str(), allowed.as_str()), ("eta", "0.8 <= eta <= 4"))
            }
            other => panic!("eta {eta}: {:?}", other.map(|_| ())),
        }
    }
}

#[test]
fn a_hand_made_setup_with_a_non_physical_gas_is_refused() {
    let (_, scene) = sod(50);
    for gamma in [1.0, 0.5, -1.0, f64::NAN, 11.0] {
        let mut setup = scene.setup.clone();
        setup.materials = setup.materials.iter().map(|m| Material::ideal(&m.name, gamma)).collect();
        let first = setup.materials[0].name.clone();
        match Simulation::new(setup, SchemeConfig::default()) {
            Err(SolverError::InvalidConfig { field, .. }) => assert_eq!(field, format!("material '{first}' gamma")),
            other => panic!("gamma {gamma}: {:?}", other.map(|_| ())),
        }
    }
    // A negative internal energy (E < u²/2).
    let mut setup = scene.setup.clone();
    setup.particles.energy[3] = -1.0;
    match Simulation::new(setup, SchemeConfig::default()) {
        Err(SolverError::InvalidConfig { field, .. }) => assert_eq!(field, "particle 3 internal energy"),
        other => panic!("{:?}", other.map(|_| ())),
    }
    // The scene's own setup is fine.
    assert!(Simulation::new(scene.setup.clone(), SchemeConfig::default()).is_ok());
}

#[test]
fn mode_paper_refuses_the_jwl_products_of_a_tnt_charge() {
    let scene = build(SceneKind::FreeAir, &SceneParams { particles: 10, ..SceneParams::for_scene(SceneKind::FreeAir) }).unwrap();
    match Simulation::new(scene.setup.clone(), SchemeConfig::for_mode(Mode::Paper)) {
        Err(SolverError::Unsupported(m)) => assert!(m.contains("mode paper") && m.contains("JWL"), "{m}"),
        other => panic!("{:?}", other.map(|_| ())),
    }
    assert!(Simulation::new(scene.setup, SchemeConfig::default()).is_ok());
}

#[test]
fn an_l1_window_that_is_no_interval_gives_none() {
    let (mut sim, scene) = sod(100);
    sim.advance_to(scene.t_end).unwrap();
    assert!(l1_errors(&sim, &scene.reference, scene.window).is_some());
    for w in [(f64::NAN, 1.0), (0.0, f64::NAN), (1.0, 0.0), (0.0, f64::INFINITY)] {
        assert!(l1_errors(&sim, &scene.reference, w).is_none(), "{w:?}");
    }
}

/// Particles has public vectors: vectors of unequal lengths are refused, not a panic.
#[test]
fn particle_vectors_of_unequal_lengths_are_refused() {
    let (_, scene) = sod(50);
    for (field, cut) in [("x", 0), ("rho", 1), ("energy", 2), ("role", 3)] {
        let mut setup = scene.setup.clone();
        let p = &mut setup.particles;
        match cut {
            0 => drop(p.x.pop()),
            1 => drop(p.rho.pop()),
            2 => drop(p.energy.pop()),
            _ => drop(p.role.pop()),
        }
        match Simulation::new(setup, SchemeConfig::default()) {
            Err(SolverError::InvalidConfig { field: f, allowed, .. }) => {
                assert_eq!(f, format!("particles.{field} length"));
                assert!(allowed.contains("the length of particles.m"), "{allowed}");
            }
            other => panic!("{field}: {:?}", other.map(|_| ())),
        }
    }
}

/// JWL parameters built as a struct literal (skipping Jwl::new) are checked by Simulation::new.
#[test]
fn jwl_parameters_are_checked_by_the_simulation() {
    use sphblast::eos::{Eos, Jwl};
    let scene = build(SceneKind::FreeAir, &SceneParams { particles: 10, ..SceneParams::for_scene(SceneKind::FreeAir) }).unwrap();
    for (bad, field) in [(Jwl { omega: 0.0, ..Jwl::tnt() }, "JWL omega"), (Jwl { a: f64::NAN, ..Jwl::tnt() }, "JWL A")] {
        let mut setup = scene.setup.clone();
        let k = setup.materials.iter().position(|m| matches!(m.eos, Eos::Jwl(_))).expect("TNT products");
        setup.materials[k].eos = Eos::Jwl(bad);
        let name = setup.materials[k].name.clone();
        match Simulation::new(setup, SchemeConfig::default()) {
            Err(SolverError::InvalidConfig { field: f, .. }) => assert_eq!(f, format!("material '{name}' {field}")),
            other => panic!("{field}: {:?}", other.map(|_| ())),
        }
    }
}

/// A negative deposit (it could leave ε < 0) is refused and changes nothing.
#[test]
fn a_negative_energy_deposit_is_refused() {
    let scene = build(SceneKind::Charge, &SceneParams { particles: 100, ..SceneParams::for_scene(SceneKind::Charge) }).unwrap();
    let mut sim = Simulation::new(scene.setup.clone(), SchemeConfig::default()).unwrap();
    let m = scene.charge_material.expect("the charge");
    let before = bits(&sim);
    for e in [-1e6, f64::NAN] {
        match sim.deposit_energy(m, e) {
            Err(SolverError::InvalidConfig { field, .. }) => assert_eq!(field, "deposited energy"),
            other => panic!("{e}: {other:?}"),
        }
    }
    assert_eq!(bits(&sim), before);
    sim.deposit_energy(m, 1e6).unwrap();
}

/// An edited JSON state is checked as a setup is: each broken field is refused with its name,
/// and the unedited file still loads.
#[test]
fn an_edited_json_state_is_refused_with_the_field_it_got_wrong() {
    let (mut sim, _) = sod(50);
    sim.step(f64::INFINITY).unwrap();
    let good: serde_json::Value = serde_json::to_value(&sim).unwrap();
    let load = |v: &serde_json::Value| serde_json::from_value::<Simulation>(v.clone()).map(|_| ()).map_err(|e| e.to_string());
    assert_eq!(load(&good), Ok(()));
    type Edit = fn(&mut serde_json::Value);
    let edits: [(&str, Edit); 9] = [
        ("particle 3 density", |v| v["particles"]["rho"][3] = (-1.0).into()),
        ("particles.u length", |v| {
            v["particles"]["u"].as_array_mut().unwrap().pop();
        }),
        ("particle 7 material", |v| v["particles"]["material"][7] = 9.into()),
        ("particle 10 position", |v| v["particles"]["x"][10] = serde_json::json!([-5.0])),
        ("live", |v| v["live"] = 100_000.into()),
        // Without an active front every particle is live.
        ("invalid value for live", |v| v["live"] = (v["live"].as_u64().unwrap() - 1).into()),
        ("invalid value for material: 9", |v| v["heating"] = serde_json::json!({"material": 9, "power": 1.0})),
        ("cfl", |v| v["config"]["cfl"] = 7.0.into()),
        ("material 'left' gamma", |v| v["materials"][0]["eos"]["Ideal"]["gamma"] = 0.5.into()),
    ];
    for (field, edit) in edits {
        let mut v = good.clone();
        edit(&mut v);
        let e = load(&v).expect_err(field);
        assert!(e.contains(field), "{field}: {e}");
    }
}

/// A Simulation goes through JSON and back (its no-burn sentinels ±inf are written as text,
/// JSON having no infinities) and continues with the same bits; postcard too.
#[test]
fn a_simulation_round_trips_through_json_and_postcard() {
    for kind in [SceneKind::Sod, SceneKind::Sedov, SceneKind::Charge, SceneKind::FreeAir, SceneKind::Noh] {
        let params = SceneParams { particles: if kind == SceneKind::FreeAir { 10 } else { 100 }, ..SceneParams::for_scene(kind) };
        let scene = build(kind, &params).unwrap();
        let mut sim = scene.start(SchemeConfig::default()).unwrap();
        for _ in 0..5 {
            sim.step(f64::INFINITY).unwrap();
        }
        let json = serde_json::to_string(&sim).unwrap();
        let mut from_json: Simulation = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{kind:?}: {e}"));
        let mut from_bin: Simulation = postcard::from_bytes(&postcard::to_allocvec(&sim).unwrap()).unwrap();
        for _ in 0..20 {
            sim.step(f64::INFINITY).unwrap();
            from_json.step(f64::INFINITY).unwrap();
            from_bin.step(f64::INFINITY).unwrap();
        }
        assert_eq!(bits(&from_json), bits(&sim), "{kind:?} from JSON");
        assert_eq!(bits(&from_bin), bits(&sim), "{kind:?} from postcard");
        assert_eq!(from_json.time().to_bits(), sim.time().to_bits());
    }
}
