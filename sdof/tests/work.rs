//! The work of one step is counted and bounded (model level, no FMI): every elastic and
//! plastic phase, quarter-period piece of an elastic phase and quadrature piece of the damping
//! work counts; a step needing more than `MAX_WORK` pieces is refused and leaves the state
//! unchanged. The values that hung the FMU before the cap (an audit) are among the cases:
//! outside the FMU's parameter ranges, which the model alone does not check.

use sdof::model::{MAX_WORK, Params, State, Work};
use std::f64::consts::PI;

#[test]
fn the_pieces_of_a_step_are_counted() {
    // Free vibration from rest over 1000 s: one elastic phase of ceil(1000 / (pi / (2 omega)))
    // quarter periods (omega = 100 rad/s), no quadrature without damping.
    let p = Params::default();
    let mut s = State::initial(&p, 0.0);
    let w = s.step(&p, 0.0, 1000.0).unwrap();
    assert_eq!(w, Work { phases: 1, elastic_pieces: (1000.0 / (PI / 200.0)).ceil() as u64, quadrature_pieces: 0 });
    assert_eq!(w.elastic_pieces, 63_662);
    // zeta = 0.05: quarter periods of omega_d = omega sqrt(1 - zeta^2), and the damping work
    // on pieces of 1 / (omega + 2 zeta omega) = 1 / 110 s.
    let p = Params { damping_ratio: 0.05, ..Params::default() };
    let mut s = State::initial(&p, 0.0);
    let w = s.step(&p, 0.0, 1000.0).unwrap();
    let wd = 100.0 * (1.0f64 - 0.05 * 0.05).sqrt();
    assert_eq!(w, Work { phases: 1, elastic_pieces: (1000.0 / (PI / (2.0 * wd))).ceil() as u64, quadrature_pieces: 110_000 });
    // Yielding: elastic, plastic, elastic (unloading) phases in one step.
    let p = Params::default();
    let mut s = State::initial(&p, 0.0);
    let w = s.step(&p, 0.9 * p.yield_resistance, 0.2).unwrap();
    assert!(w.phases >= 3 && s.plastic > 0.0, "{w:?}");
    assert_eq!(w.total(), w.phases + w.elastic_pieces + w.quadrature_pieces);
}

#[test]
fn a_step_over_the_cap_is_refused_and_leaves_the_state_unchanged() {
    assert_eq!(MAX_WORK, 250_000);
    let d = Params::default();
    for (name, p, f, h, cause) in [
        ("defaults, h = 1e6 s", d, 2.0e4, 1e6, "quarter period(s)"),
        ("mass = 1e-300 kg", Params { mass: 1e-300, ..d }, 1e3, 1e-3, "quarter period(s)"),
        ("stiffness = 1e300 N/m", Params { stiffness: 1e300, ..d }, 1e3, 1e-3, "quarter period(s)"),
        ("damping = 1e300 N s/m", Params { damping: 1e300, ..d }, 1e3, 1e-3, "quadrature piece(s)"),
        ("damping_ratio = 1e300", Params { damping_ratio: 1e300, ..d }, 1e3, 1e-3, "quadrature piece(s)"),
        ("damping_ratio = 1e8", Params { damping_ratio: 1e8, ..d }, 1e3, 1e-3, "quadrature piece(s)"),
        // Plastic with a huge damping: the quadrature of the plastic phase.
        ("plastic, beta = 1e15 1/s", Params { damping: 1e17, yield_resistance: 1e-6, ..d }, 1e9, 1e-3, "quadrature piece(s)"),
    ] {
        let mut s = State::initial(&p, 0.0);
        let before = s;
        let m = s.step(&p, f, h).unwrap_err();
        assert!(m.contains("needs more than the 250000 pieces of work one step may take") && m.contains(cause), "{name}: {m}");
        assert_eq!(s, before, "{name}");
    }
}
