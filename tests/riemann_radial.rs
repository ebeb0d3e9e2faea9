//! The Riemann problem in cylindrical and spherical symmetry (`--scene riemann --geometry
//! ...`), scored against the radial fine-grid finite-volume reference: Toro's explosion test
//! ((1, 0, 1) inside r = 0.4, (0.125, 0, 0.1) outside, t = 0.25; Toro 2009, §17.1) and its
//! implosion counterpart. The default scheme converges at order ~1 in L1 (the shock and the
//! contact are first-order features of the norm), every solver and order runs, mass is exact
//! and the energy conserved to round-off, and what the radial problem cannot take is refused
//! by name.

use sphblast::config::SchemeConfig;
use sphblast::diagnostics::l1_errors;
use sphblast::geometry::Geometry;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{self, Layout, Reference, RiemannSpec, SceneKind, SceneParams};

fn params(geometry: Geometry, n: usize, left: [f64; 3], right: [f64; 3], x0: f64, t_end: f64) -> SceneParams {
    SceneParams {
        particles: n,
        tube_geometry: geometry,
        t_end: Some(t_end),
        riemann: RiemannSpec { left, right, x0 },
        ..SceneParams::for_scene(SceneKind::Riemann)
    }
}

fn explosion(geometry: Geometry, n: usize) -> SceneParams {
    params(geometry, n, [1.0, 0.0, 1.0], [0.125, 0.0, 0.1], 0.4, 0.25)
}

/// L1 (ρ, u, p) and the mass and energy drifts of a run.
fn run(p: &SceneParams, config: SchemeConfig) -> ([f64; 3], f64, f64) {
    let scene = scenes::build(SceneKind::Riemann, p).unwrap();
    assert!(matches!(scene.reference, Reference::Radial(_)), "the radial reference");
    let mut sim = scene.start(config).unwrap();
    assert_eq!(sim.geometry(), p.tube_geometry);
    sim.advance_to(scene.t_end).unwrap();
    let l1 = l1_errors(&sim, &scene.reference, scene.window).unwrap();
    let d = sim.drift();
    ([l1.rho, l1.u, l1.p], d.mass.abs(), d.energy.abs())
}

#[test]
fn the_radial_explosion_converges_and_conserves() {
    // Measured (2026-12-25, default scheme: order 2, hllc, window [0, 0.9] clipped to the
    // active range), L1 ρ at N = 100, 200, 400:
    //   cylindrical 5.545e-3, 2.525e-3, 1.288e-3 (orders 1.13, 0.97);
    //   spherical   6.876e-3, 3.075e-3, 1.464e-3 (orders 1.16, 1.07);
    // u and p converge alike (orders 0.9-1.3). Bounds: 1.15 x the N = 400 figure, an order of
    // at least 0.85 on each doubling, in ρ, u and p.
    for (geometry, l1_400) in [(Geometry::Cylindrical, 1.288e-3), (Geometry::Spherical, 1.464e-3)] {
        let r: Vec<_> = [100, 200, 400].iter().map(|&n| run(&explosion(geometry, n), SchemeConfig::default())).collect();
        for w in r.windows(2) {
            for k in 0..3 {
                let order = (w[0].0[k] / w[1].0[k]).log2();
                assert!(order > 0.85, "{geometry:?} variable {k}: L1 {} -> {} (order {order})", w[0].0[k], w[1].0[k]);
            }
        }
        let (l1, dm, de) = r[2];
        assert!(l1[0] < 1.15 * l1_400, "{geometry:?}: L1 rho {} (measured {l1_400})", l1[0]);
        assert!(dm == 0.0 && de < 1e-13, "{geometry:?}: drifts mass {dm}, energy {de}");
    }
}

#[test]
fn every_solver_and_order_runs_the_explosion_and_the_implosion() {
    // Measured at N = 200, spherical explosion, L1 ρ: order 1 llf 2.84e-2, hll 2.82e-2,
    // exact 2.43e-2, hllc 2.39e-2; order 2 llf 4.38e-3, hll 4.29e-3, exact 3.20e-3, hllc
    // 3.08e-3. Bounds: 1.25 x those. The implosion ((0.125, 0, 0.1) inside r = 0.6, (1, 0, 1)
    // outside, t = 0.5: a shock converging on the centre and reflected) must run to its end,
    // conserving.
    let measured = [
        (RiemannSolverKind::Llf, [2.84e-2, 4.38e-3]),
        (RiemannSolverKind::Hll, [2.82e-2, 4.29e-3]),
        (RiemannSolverKind::Exact, [2.43e-2, 3.20e-3]),
        (RiemannSolverKind::Hllc, [2.39e-2, 3.08e-3]),
    ];
    for (solver, l1) in measured {
        for (k, order) in [1u8, 2].into_iter().enumerate() {
            let config = SchemeConfig { solver, order, ..SchemeConfig::default() };
            let (e, dm, de) = run(&explosion(Geometry::Spherical, 200), config);
            assert!(e[0] < 1.25 * l1[k], "{solver:?} order {order}: L1 rho {} (measured {})", e[0], l1[k]);
            assert!(dm == 0.0 && de < 1e-13, "{solver:?} order {order}: drifts {dm} {de}");
            for geometry in [Geometry::Cylindrical, Geometry::Spherical] {
                let implosion = params(geometry, 100, [0.125, 0.0, 0.1], [1.0, 0.0, 1.0], 0.6, 0.5);
                let (e, dm, de) = run(&implosion, config);
                assert!(e.iter().all(|x| x.is_finite()), "{solver:?} order {order} {geometry:?}: {e:?}");
                assert!(dm == 0.0 && de < 1e-13, "{solver:?} order {order} {geometry:?} implosion: drifts {dm} {de}");
            }
        }
    }
}

/// The radial problem has both states at rest (a flow through the centre is singular), the
/// jump at a radius > 0, and shells of equal width (no tube layout): each is refused by name.
#[test]
fn what_the_radial_riemann_problem_cannot_take_is_refused() {
    let msg = |p: SceneParams| match scenes::build(SceneKind::Riemann, &p) {
        Ok(_) => panic!("refused: {p:?}"),
        Err(e) => e.to_string(),
    };
    let e = msg(params(Geometry::Spherical, 100, [1.0, 0.5, 1.0], [0.125, 0.0, 0.1], 0.4, 0.25));
    assert!(e.contains("left.velocity") && e.contains("0 for riemann in spherical geometry"), "{e}");
    let e = msg(params(Geometry::Cylindrical, 100, [1.0, 0.0, 1.0], [0.125, -1.0, 0.1], 0.4, 0.25));
    assert!(e.contains("right.velocity"), "{e}");
    let e = msg(params(Geometry::Spherical, 100, [1.0, 0.0, 1.0], [0.125, 0.0, 0.1], -0.1, 0.25));
    assert!(e.contains("diaphragm_position") && e.contains("0 < x0"), "{e}");
    let e = msg(SceneParams { layout: Some(Layout::EqualMass), ..explosion(Geometry::Spherical, 100) });
    assert!(e.contains("layout") && e.contains("equal widths"), "{e}");
    // Planar riemann is the shock tube, unchanged.
    let planar = scenes::build(SceneKind::Riemann, &explosion(Geometry::Planar, 100)).unwrap();
    assert!(matches!(planar.reference, Reference::Riemann(_)));
}
