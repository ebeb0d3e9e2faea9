//! The Noh problem in cylindrical and spherical symmetry (`--scene noh --geometry ...`):
//! cold gas streaming into the axis or the centre, a shock leaving it at D = t/3 (γ = 5/3)
//! with ρ = 16 or 64 behind it, the converging gas ahead of it compressed by (1 + t/r)^(j−1).
//! The analytic reference conserves mass and energy; the default scheme converges to it in
//! L1, keeps the plateau and the shock position, and conserves to round-off.

use sphblast::config::SchemeConfig;
use sphblast::diagnostics::l1_errors;
use sphblast::geometry::Geometry;
use sphblast::scenes::{self, Noh, Reference, SceneKind, SceneParams};

fn noh(geometry: Geometry) -> Noh {
    Noh { gamma: 5.0 / 3.0, rho0: 1.0, speed: 1.0, p0: 0.0, wall: 0.0, geometry }
}

/// Simpson's rule for ∫_a^b f (n even).
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let s: f64 = (1..n).map(|k| f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 }).sum();
    (f(a) + f(b) + s) * h / 3.0
}

#[test]
fn the_radial_noh_reference_has_the_textbook_states_and_conserves_mass_and_energy() {
    for (geometry, rho2, p2) in
        [(Geometry::Planar, 4.0, 4.0 / 3.0), (Geometry::Cylindrical, 16.0, 16.0 / 3.0), (Geometry::Spherical, 64.0, 64.0 / 3.0)]
    {
        let n = noh(geometry);
        let post = n.post_shock();
        assert!((post.rho / rho2 - 1.0).abs() < 1e-14 && (post.p / p2 - 1.0).abs() < 1e-14, "{geometry:?}: {post:?}");
        let j = geometry.dimension() as i32;
        // Ahead of the shock: (1 + t/r)^(j-1), here at r = 0.3, t = 0.6.
        let up = n.sample(0.3, 0.6);
        assert!((up.rho - 3f64.powi(j - 1)).abs() < 1e-13 && up.u == -1.0, "{geometry:?}: {up:?}");
        // The gas inside R at t started inside R + t (it moves at -1 until the shock): the
        // mass and the energy (kinetic ahead of the shock, internal behind it, p0 = 0) of
        // [0, R] at t equal those of [0, R + t] at 0.
        let (t, r_out) = (0.6, 0.5);
        let rs = n.shock_position(t);
        let area = |r: f64| geometry.area(r);
        let mass = |a: f64, b: f64| simpson(|r| n.sample(r, t).rho * area(r), a, b, 20_000);
        let energy = |a: f64, b: f64| {
            simpson(
                |r| {
                    let s = n.sample(r, t);
                    s.rho * (s.eps + 0.5 * s.u * s.u) * area(r)
                },
                a,
                b,
                20_000,
            )
        };
        // Each piece is smooth; its ends stay off the jump at rs.
        let (below, above) = (rs * (1.0 - 1e-12), rs * (1.0 + 1e-12));
        let m_now = mass(0.0, below) + mass(above, r_out);
        let e_now = energy(0.0, below) + energy(above, r_out);
        let m0 = geometry.shell_volume(0.0, r_out + t);
        let e0 = 0.5 * m0;
        assert!((m_now / m0 - 1.0).abs() < 1e-9, "{geometry:?} mass {m_now} vs {m0}");
        assert!((e_now / e0 - 1.0).abs() < 1e-9, "{geometry:?} energy {e_now} vs {e0}");
    }
}

/// L1 ρ of the default scheme at N = 100, 200, 400, the plateau density and the shock
/// position at 400, the conservation drifts.
fn run(geometry: Geometry, n: usize) -> (f64, f64, f64, f64, f64) {
    let params = SceneParams { particles: n, tube_geometry: geometry, ..SceneParams::for_scene(SceneKind::Noh) };
    let scene = scenes::build(SceneKind::Noh, &params).unwrap();
    let Reference::Noh(exact) = scene.reference else { panic!("noh has the analytic reference") };
    assert_eq!(exact.geometry, geometry);
    let mut sim = scene.start(SchemeConfig::default()).unwrap();
    assert_eq!(sim.geometry(), geometry);
    sim.advance_to(scene.t_end).unwrap();
    let l1 = l1_errors(&sim, &scene.reference, scene.window).unwrap();
    let xs = exact.shock_position(sim.time());
    // Plateau: mass over volume of the particles in [xs/4, 3 xs/4] (away from the centre's
    // wall heating and from the shock).
    let plateau = sphblast::diagnostics::mean_density(&sim, 0.25 * xs, 0.75 * xs).unwrap();
    let p = sim.particles();
    // Shock: midway between the last particle slowed below |u| = 1/2 and the next.
    let k = (0..p.len()).rev().find(|&i| p.u[i][0] > -0.5).unwrap();
    let x_num = 0.5 * (p.x[k][0] + p.x[k + 1][0]);
    let d = sim.drift();
    (l1.rho, plateau, x_num - xs, d.mass.abs(), d.energy.abs())
}

#[test]
fn radial_noh_converges_with_its_plateau_and_shock_in_place() {
    // Measured (2026-12-25, default scheme: order 2, hllc): L1 ρ over [0, 1.2 xs]
    //   cylindrical 8.528e-1, 4.651e-1, 2.512e-1 at N = 100, 200, 400 (orders 0.87, 0.89);
    //   spherical   8.482,    4.802,    2.665 (orders 0.82, 0.85).
    // Bounds: 1.15 x the N = 400 figure, and an order of at least 0.7 on each doubling.
    for (geometry, l1_400, plateau) in [(Geometry::Cylindrical, 2.512e-1, 16.0), (Geometry::Spherical, 2.665, 64.0)] {
        let r: Vec<_> = [100, 200, 400].iter().map(|&n| run(geometry, n)).collect();
        for w in r.windows(2) {
            let order = (w[0].0 / w[1].0).log2();
            assert!(order > 0.7, "{geometry:?}: L1 rho {} -> {} (order {order})", w[0].0, w[1].0);
        }
        let (l1, rho_plateau, dx_shock, dm, de) = r[2];
        assert!(l1 < 1.15 * l1_400, "{geometry:?}: L1 rho {l1} (measured {l1_400})");
        // Plateau measured 15.88 (cylindrical) and 62.50 (spherical) at N = 400: -0.8 % and
        // -2.3 % (the start-up error of the shock at the centre); bound 4 %. Shock measured
        // 0.4 and 1.0 initial spacings ahead of the exact one; bound 2.
        assert!((rho_plateau / plateau - 1.0).abs() < 0.04, "{geometry:?}: plateau {rho_plateau} (exact {plateau})");
        assert!(dx_shock.abs() < 2.0 / 400.0, "{geometry:?}: shock off by {dx_shock}");
        assert!(dm == 0.0 && de < 1e-13, "{geometry:?}: drifts mass {dm}, energy {de}");
    }
}

/// `tube_geometry` belongs to noh and riemann: another scene refuses anything but planar
/// there, by name.
#[test]
fn another_scene_refuses_a_tube_geometry() {
    let params = SceneParams { tube_geometry: Geometry::Spherical, ..SceneParams::for_scene(SceneKind::Sod) };
    let Err(e) = scenes::build(SceneKind::Sod, &params) else { panic!("sod refuses it") };
    let e = e.to_string();
    assert!(e.contains("tube_geometry") && e.contains("spherical") && e.contains("planar for scene sod"), "{e}");
}
