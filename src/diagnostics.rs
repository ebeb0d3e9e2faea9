//! Error norms and run summaries.
//!
//! L1 error of a field f over the evaluation window [a, b] (volume-weighted, i.e. the
//! particle approximation of ∫_a^b |f − f_ref| dx / (b − a)):
//!
//! ```text
//!   L1(f) = Σ_{i: a ≤ x_i ≤ b} v_i |f_i − f_ref(x_i, t)| / (b − a)
//! ```
//!
//! Gas the scene does not model is undisturbed and exact, so it adds nothing to the sum.
//!
//! One exception: L1(ε) against the Sedov solution is NaN (`null` in the JSON summaries).
//! Its exact ε = p/((γ − 1) ρ) grows like r^(−j/(γ−1)) towards the centre (ρ → 0 with p
//! finite), which is not integrable for γ ≤ 1 + j (every γ the scene is run with but planar
//! γ > 2), so L1(ε) is infinite; and where it is integrable the sum above is still set by
//! the first particle's sample next to the singularity (1.5e7 for the default spherical run
//! at N = 100, 24 for planar γ = 1.4): it is not reported for any γ.

use crate::scenes::Reference;
use crate::simulation::Simulation;
use serde::{Deserialize, Serialize};

/// L1 errors per variable.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct L1 {
    /// Density.
    pub rho: f64,
    /// Velocity.
    pub u: f64,
    /// Pressure.
    pub p: f64,
    /// Specific internal energy (NaN against Sedov, see the module docs; `null` in JSON, and
    /// `null` reads back as NaN).
    #[serde(deserialize_with = "null_as_nan")]
    pub eps: f64,
}

impl L1 {
    /// The four errors as bits, for comparisons in which NaN equals NaN (the same run twice).
    pub fn bits(&self) -> [u64; 4] {
        [self.rho, self.u, self.p, self.eps].map(f64::to_bits)
    }
}

/// A number, or `null` (serde_json's NaN) as NaN.
fn null_as_nan<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// L1 errors of the simulation's current state against `reference` over `window`,
/// Σ_i ℓ_i |f_i − f_ref(x_i)| / (b − a) with ℓ_i the particle thickness (radial geometry: the
/// norm along r, not a volume integral): the reference is sampled at each particle's centre
/// x_i and weighted by the particle's extent (a midpoint rule over its cell, not the integral
/// of |f_h − f_ref| over the cell, which differs where the reference varies inside a cell: at
/// a shock, or across a wide rarefied particle), or
/// `None` if the reference is not available at this time, if no particle lies in the
/// window (the waves have left it: an L1 of 0 would read as an exact answer), or if the
/// window is not a finite interval a < b.
pub fn l1_errors(sim: &Simulation, reference: &Reference, window: (f64, f64)) -> Option<L1> {
    let t = sim.time();
    let p = sim.particles();
    let (a, b) = window;
    if !(a.is_finite() && b.is_finite() && a < b) {
        return None;
    }
    let mut e = L1::default();
    let mut inside = 0usize;
    for i in 0..p.len() {
        let x = p.x[i][0];
        if x < a || x > b {
            continue;
        }
        inside += 1;
        let r = reference.sample(x, t)?;
        // Weight: the particle's extent along x or r (its volume in planar geometry), so the
        // norm is ∫|e| dr / (b − a) in every geometry.
        let v = sim.thickness(i);
        e.rho += v * (p.rho[i] - r.rho).abs();
        e.u += v * (p.u[i][0] - r.u).abs();
        e.p += v * (sim.pressure(i) - r.p).abs();
        e.eps += v * (p.eps(i) - r.eps).abs();
    }
    if inside == 0 {
        return None;
    }
    let len = b - a;
    let eps = if matches!(reference, Reference::Sedov(_)) { f64::NAN } else { e.eps / len };
    Some(L1 { rho: e.rho / len, u: e.u / len, p: e.p / len, eps })
}

/// The mean density Σ m_i / Σ v_i of the particles with centres strictly inside (a, b) (a
/// plateau's density, away from the particles at its edges), or `None` if there is none.
pub fn mean_density(sim: &Simulation, a: f64, b: f64) -> Option<f64> {
    let p = sim.particles();
    let (mut m, mut v) = (0.0, 0.0);
    for i in (0..p.len()).filter(|&i| p.x[i][0] > a && p.x[i][0] < b) {
        m += p.m[i];
        v += p.volume(i);
    }
    (v > 0.0).then(|| m / v)
}

/// The ε overshoot at the contact of a Riemann problem (the "spike" of SY13):
///
/// ```text
///   max_{i: |x_i − x_c| < w} ε_i / max(ε*_L, ε*_R) − 1
/// ```
///
/// with x_c = x0 + u* t the exact contact, ε*_K the exact star values on its two sides, and w
/// half the distance from the contact to the nearer of the two other waves (so smeared shocks
/// and fans stay outside). A smeared but monotone contact gives a value ≤ 0; a spike gives
/// its relative height. `None` without a Riemann reference, with vacuum, or at t = 0.
pub fn contact_eps_overshoot(sim: &Simulation, reference: &Reference) -> Option<f64> {
    let (xc, w, eps_l, eps_r) = contact_window(sim, reference)?;
    let emax = eps_l.max(eps_r);
    let p = sim.particles();
    let mut worst = f64::NEG_INFINITY;
    for i in 0..p.len() {
        if (p.x[i][0] - xc).abs() < w {
            worst = worst.max(p.eps(i) / emax - 1.0);
        }
    }
    worst.is_finite().then_some(worst)
}

/// The contact window of a Riemann reference: (x_c, w, ε*_L, ε*_R) as in
/// [`contact_eps_overshoot`], or `None`.
fn contact_window(sim: &Simulation, reference: &Reference) -> Option<(f64, f64, f64, f64)> {
    let Reference::Riemann(r) = reference else { return None };
    let t = sim.time();
    let sol = r.solution();
    if sol.star.vacuum || t <= 0.0 {
        return None;
    }
    let fronts = sol.wave_fronts();
    let us = sol.star.u;
    let below = fronts.iter().copied().filter(|&s| s < us).fold(f64::NEG_INFINITY, f64::max);
    let above = fronts.iter().copied().filter(|&s| s > us).fold(f64::INFINITY, f64::min);
    let w = 0.5 * t * (us - below).min(above - us);
    if !(w > 0.0) {
        return None;
    }
    let eps_l = sol.star.p / ((sol.left.gamma - 1.0) * sol.rho_star_left);
    let eps_r = sol.star.p / ((sol.right.gamma - 1.0) * sol.rho_star_right);
    Some((r.x0 + us * t, w, eps_l, eps_r))
}

/// The width of the contact in particles: how many particles within the window of
/// [`contact_eps_overshoot`] have an ε strictly between 10 % and 90 % of the way from the
/// lower to the higher exact star value (a contact carried by one jump between two particles
/// gives 0; a smeared one the particles of its ramp). `None` as for the overshoot, or when the
/// two star values are equal (no ε jump).
pub fn contact_width(sim: &Simulation, reference: &Reference) -> Option<usize> {
    let (xc, w, eps_l, eps_r) = contact_window(sim, reference)?;
    let (lo, hi) = (eps_l.min(eps_r), eps_l.max(eps_r));
    let jump = hi - lo;
    if !(jump > 1e-12 * hi) {
        return None;
    }
    let (a, b) = (lo + 0.1 * jump, lo + 0.9 * jump);
    let p = sim.particles();
    Some((0..p.len()).filter(|&i| (p.x[i][0] - xc).abs() < w && p.eps(i) > a && p.eps(i) < b).count())
}
