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
