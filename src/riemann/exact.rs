//! Exact Riemann solver for ideal gases (Toro 2009, *Riemann Solvers and Numerical Methods
//! for Fluid Dynamics*, Ch. 4), used both in the pair loop (`exact` solver) and by the
//! reference solutions of [`crate::reference::riemann`].
//!
//! # Equations
//!
//! Data W_K = (ρ_K, u_K, p_K, γ_K), K = L, R, each side with its own ratio of specific heats
//! (a material interface is allowed: γ_K is used in f_K and in the sampling of side K).
//! c_K = sqrt(γ_K p_K/ρ_K), C_K = ρ_K c_K, Δu = u_R − u_L, a_K = 2 c_K/(γ_K − 1).
//!
//! The star pressure p* is the root of
//!
//! ```text
//!   f(p) = f_L(p) + f_R(p) + Δu = 0,
//!
//!   shock       (p > p_K):  f_K = (p − p_K) sqrt(A_K/(p + B_K)),
//!                           f_K' = sqrt(A_K/(p + B_K)) [1 − (p − p_K)/(2(p + B_K))],
//!                           A_K = 2/((γ_K+1) ρ_K),  B_K = p_K (γ_K−1)/(γ_K+1);
//!   rarefaction (p ≤ p_K):  f_K = a_K [(p/p_K)^z_K − 1],  z_K = (γ_K−1)/(2γ_K),
//!                           f_K' = (p/p_K)^(z_K−1) / C_K,
//! ```
//!
//! and the star (contact) velocity is u* = ½(u_L + u_R) + ½[f_R(p*) − f_L(p*)].
//! f is increasing and concave, so Newton converges monotonically after the first step.
//!
//! * **Vacuum.** A side with ρ_K = 0 is vacuum: p* = 0 and u* is the front of the single
//!   rarefaction into vacuum, u_L + a_L (right vacuum) or u_R − a_R (left vacuum), or
//!   ½(u_L + u_R) if both sides are vacuum. Otherwise the pressure positivity condition
//!   f(0) = Δu − a_L − a_R < 0 must hold; if a_L + a_R ≤ Δu vacuum is generated: p* = 0 and
//!   u* = ½[(u_L + a_L) + (u_R − a_R)], the mean of the two vacuum fronts (METHOD.md §1.4).
//! * **Initial guess** (Toro §4.3.2 and §9.5.1): p_PV = max(0, ½(p_L+p_R) − ⅛Δu(ρ_L+ρ_R)(c_L+c_R));
//!   if p_max < 2 p_min and p_min ≤ p_PV ≤ p_max use p_PV; else if p_PV < p_min the
//!   two-rarefaction value p_TR = [(a_L + a_R − Δu)/(a_L p_L^(−z̄) + a_R p_R^(−z̄))]^(1/z̄),
//!   z̄ = ½(z_L + z_R), the root of Σ a_K((p/p_K)^z̄ − 1) + Δu = 0 (Toro's p_TR when γ_L = γ_R;
//!   its numerator is positive whenever there is no vacuum); else the two-shock value
//!   p_TS = (g_L p_L + g_R p_R − Δu)/(g_L + g_R), g_K = sqrt(A_K/(p_PV + B_K)). A non-finite or
//!   non-positive guess (cold gas, p_K = 0) is replaced by p_max + [Δu < 0] Δu²/(√A_L + √A_R)²
//!   (the exact root for two cold gases).
//! * **Newton** p_{k+1} = p_k − f(p_k)/f'(p_k), safeguarded by a bracket [lo, hi] with
//!   f(lo) < 0 < f(hi) (lo starts at 0, where f < 0 in the non-vacuum case). f is concave in p,
//!   so the only possible overshoot is below the root from above; such a step is replaced
//!   by the Newton step in ln p, p_{k+1} = p_k exp(−f/(p_k f')), which stays positive and, f
//!   being convex in ln p, does not pass the root (this is what makes near-vacuum states
//!   converge in a few steps instead of tens of bisections); if that also leaves the
//!   bracket, bisection ½(lo + hi). The iterate is floored at [`P_FLOOR`].
//! * **Stopping.** With ρ = 2|p_{k+1} − p_k|/(p_{k+1} + p_k): after a Newton step (in p or ln p)
//!   the error of p_{k+1} is about ½|p f''/f'| ρ² ≤ ½ρ² (|p f_K''/f_K'| ≤ 1 on both branches), so
//!   the iteration stops when ρ ≤ sqrt(tol), i.e. `tol` bounds the *relative error of the
//!   returned p** (Toro's criterion ρ ≤ tol applied to the same step would be ~1 iteration
//!   more for nothing); after a bisection step it stops when ρ ≤ tol. At most
//!   [`MAX_ITERATIONS`] steps. Measured on 10⁴ random extreme pairs: mean 3.5, max 12 steps
//!   at tol = 1e-12; pair flux (tol 1e-10) vs tol 1e-12: ≤ 4.2e-11 relative in p*.
//! * The f_K(p*) in u* are taken from the last evaluation, linearised to the final iterate,
//!   f_K(p_{k+1}) ≈ f_K(p_k) + f_K'(p_k)(p_{k+1} − p_k) (error O(ρ²), within the tolerance), which
//!   saves one evaluation.
//!
//! # Exact mirror symmetry
//!
//! Solving (L | R) and the mirror problem (R' | L'), R' = (ρ_R, −u_R, p_R, γ_R),
//! L' = (ρ_L, −u_L, p_L, γ_L), gives bitwise equal p* and bitwise opposite u*: every
//! expression is written so that swapping the sides only swaps the operands of commutative
//! operations (+, ×, min, max) or negates exactly (Δu' = (−u_L) − (−u_R) = Δu bitwise;
//! f_R − f_L flips sign exactly), and the guess, the bracket and the stopping test depend
//! on the sides only through such symmetric combinations. The pair loop of the SPH scheme
//! relies on this for exact conservation (METHOD.md §1.3).
//!
//! # Pair-loop flux
//!
//! [`flux`] returns F* = [−u*, p*, p* u*] as [`InterfaceFlux`] `{u_v: u*, p: p*, pu: p* u*}`
//! with the acoustic dissipation coefficient ½ max(C_L, C_R), to relative tolerance
//! [`PAIR_TOLERANCE`]. It uses `SideState::gamma` and the side's sound speed `c` (which
//! must be the ideal-gas c = sqrt(γ p/ρ); the EOS layer guarantees it).
//!
//! Cost (measured, opt-level 3, loaded 2-core VM, 4096 pairs in a loop): ≈ 60 ns per call for
//! smooth SPH-neighbour pairs (1 Newton step; 36 ns when the branches are predictable),
//! ≈ 120 ns for Sod/blast jumps (3 steps), ≈ 145 ns for random extreme pairs, against
//! ≈ 3.2 ns for LLF and ≈ 10 ns for HLL. Tolerance 1e-8 instead of 1e-10 would save ≈ 5 %.

// `!(x > 0.0)` is deliberate: NaN counts as "not positive" (e.g. a NaN density is vacuum).
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::{InterfaceFlux, SideState};

/// Relative tolerance of the Newton iteration in the pair loop ([`flux`]).
pub const PAIR_TOLERANCE: f64 = 1e-10;
/// Relative tolerance recommended for reference solutions.
pub const REFERENCE_TOLERANCE: f64 = 1e-12;
/// Maximum number of Newton/bisection steps; `StarState::iterations == MAX_ITERATIONS`
/// means the tolerance was not reached (never observed: the random tests need at most
/// 12 steps at tol = 1e-12 for density ratios up to 1e6 and pressure ratios up to 1e8).
pub const MAX_ITERATIONS: u32 = 100;
/// Smallest pressure iterate (the iterate stays strictly positive).
pub const P_FLOOR: f64 = f64::MIN_POSITIVE;

/// An ideal-gas state on one side of a Riemann problem.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GasSide {
    /// Density.
    pub rho: f64,
    /// Velocity.
    pub u: f64,
    /// Pressure.
    pub p: f64,
    /// Ratio of specific heats of this side.
    pub gamma: f64,
}

impl GasSide {
    /// A side state (ρ, u, p, γ).
    pub fn new(rho: f64, u: f64, p: f64, gamma: f64) -> Self {
        GasSide { rho, u, p, gamma }
    }
    /// Whether this side is vacuum (ρ = 0; then p is ignored and taken as 0).
    #[inline]
    pub fn is_vacuum(&self) -> bool {
        !(self.rho > 0.0)
    }
    /// Sound speed c = sqrt(γ p/ρ) (0 for vacuum or p ≤ 0).
    #[inline]
    pub fn sound_speed(&self) -> f64 {
        if self.is_vacuum() { 0.0 } else { (self.gamma * self.p.max(0.0) / self.rho).sqrt() }
    }
    /// The same state seen in the mirrored frame (u → −u).
    pub fn mirrored(&self) -> Self {
        GasSide { u: -self.u, ..*self }
    }
    /// Specific internal energy ε = p/((γ − 1) ρ) (0 for vacuum).
    #[inline]
    pub fn internal_energy(&self) -> f64 {
        if self.is_vacuum() { 0.0 } else { self.p / ((self.gamma - 1.0) * self.rho) }
    }
}

/// The star region of the exact solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StarState {
    /// Star pressure p* (0 if vacuum is generated).
    pub p: f64,
    /// Star (contact) velocity u*.
    pub u: f64,
    /// Newton iterations used.
    pub iterations: u32,
    /// Whether the solution contains a vacuum.
    pub vacuum: bool,
}

/// Per-side constants of the pressure function (non-vacuum side).
#[derive(Debug, Clone, Copy)]
struct Side {
    rho: f64,
    p: f64,
    c: f64,
    /// C = ρ c.
    big_c: f64,
    /// a = 2c/(γ − 1).
    a: f64,
    /// A = 2/((γ + 1) ρ).
    a_s: f64,
    /// B = p (γ − 1)/(γ + 1).
    b_s: f64,
    /// z = (γ − 1)/(2γ).
    z: f64,
}

impl Side {
    #[inline(always)]
    fn new(rho: f64, p: f64, c: f64, gamma: f64) -> Self {
        let gm1 = gamma - 1.0;
        let inv_gp1 = 1.0 / (gamma + 1.0);
        Side { rho, p, c, big_c: rho * c, a: 2.0 * c / gm1, a_s: 2.0 * inv_gp1 / rho, b_s: p * gm1 * inv_gp1, z: gm1 / (2.0 * gamma) }
    }

    #[inline(always)]
    fn from_gas(g: &GasSide) -> Self {
        let p = g.p.max(0.0);
        Side::new(g.rho, p, (g.gamma * p / g.rho).sqrt(), g.gamma)
    }

    /// (f_K(p), f_K'(p)) for p > 0.
    #[inline(always)]
    fn eval(&self, p: f64) -> (f64, f64) {
        if p > self.p {
            let inv = 1.0 / (p + self.b_s);
            let g = (self.a_s * inv).sqrt();
            let dp = p - self.p;
            (dp * g, g * (1.0 - 0.5 * dp * inv))
        } else {
            // p <= p_K with p > 0 implies p_K > 0.
            let ratio = p / self.p;
            // (p/p_K)^z as exp(z ln(p/p_K)): ~2x cheaper than powf, within a few ulp.
            let pz = (self.z * ratio.ln()).exp();
            (self.a * (pz - 1.0), pz / (ratio * self.big_c))
        }
    }
}

/// Initial guess (Toro §9.5.1 adaptive choice), symmetric in the sides.
#[inline(always)]
fn initial_guess(l: &Side, r: &Side, du: f64) -> f64 {
    let pmin = l.p.min(r.p);
    let pmax = l.p.max(r.p);
    let ppv = (0.5 * (l.p + r.p) - 0.125 * du * (l.rho + r.rho) * (l.c + r.c)).max(0.0);
    let guess = if pmax < 2.0 * pmin && pmin <= ppv && ppv <= pmax {
        ppv
    } else if ppv < pmin {
        // Two-rarefaction guess: root of Σ a_K ((p/p_K)^z − 1) + Δu = 0 with the mean
        // exponent z = ½(z_L + z_R) (exact if γ_L = γ_R); a_L + a_R − Δu > 0 here.
        let z = 0.5 * (l.z + r.z);
        let num = (l.a + r.a) - du;
        let den = l.a * l.p.powf(-z) + r.a * r.p.powf(-z);
        (num / den).powf(1.0 / z)
    } else {
        let gl = (l.a_s / (ppv + l.b_s)).sqrt();
        let gr = (r.a_s / (ppv + r.b_s)).sqrt();
        ((gl * l.p + gr * r.p) - du) / (gl + gr)
    };
    if guess > 0.0 && guess.is_finite() {
        guess
    } else {
        let mut fb = pmax;
        if du < 0.0 {
            let s = l.a_s.sqrt() + r.a_s.sqrt();
            fb += (du / s) * (du / s);
        }
        fb.max(P_FLOOR)
    }
}

/// The core solver for two non-vacuum sides.
#[inline(always)]
fn solve_sides(l: &Side, r: &Side, ul: f64, ur: f64, tol: f64) -> StarState {
    let du = ur - ul;
    let half_sum_u = 0.5 * (ul + ur);
    // Pressure positivity: vacuum generated if f(0) = Δu − a_L − a_R >= 0.
    if l.a + r.a <= du {
        return StarState { p: 0.0, u: 0.5 * ((ul + l.a) + (ur - r.a)), iterations: 0, vacuum: true };
    }
    // After a Newton step of relative size ρ the error is ≤ ½ρ² (|p f''/f'| ≤ 1 for both
    // branches of f_K, also in ln p), so a Newton step may stop at ρ ≤ sqrt(tol).
    let sqrt_tol = tol.sqrt();
    let mut p = initial_guess(l, r, du);
    let mut lo = 0.0_f64;
    let mut hi = f64::INFINITY;
    let mut iterations = 0;
    let mut last = (0.0, 0.0, 0.0, 0.0, 0.0); // (f_L, f_L', f_R, f_R', δ)
    while iterations < MAX_ITERATIONS {
        iterations += 1;
        let (fl, dfl) = l.eval(p);
        let (fr, dfr) = r.eval(p);
        let f = (fl + fr) + du;
        if f == 0.0 {
            return StarState { p, u: half_sum_u + 0.5 * (fr - fl), iterations, vacuum: false };
        }
        // Branch-free bracket update (the sign of f is unpredictable).
        hi = if f > 0.0 { p } else { hi };
        lo = if f < 0.0 { p } else { lo };
        let step = f / (dfl + dfr);
        let mut pn = p - step;
        let mut newton = true;
        // Closed bracket: at convergence the step may land exactly on lo = p or hi = p.
        if !(pn >= lo && pn <= hi && pn > 0.0) {
            // Overshoot (from above, f > 0): take the Newton step in ln p instead, which
            // stays positive and, f being convex in ln p, does not pass the root.
            pn = p * (-step / p).exp();
            if !(pn >= lo && pn <= hi && pn > 0.0) {
                newton = false;
                pn = if hi.is_finite() { 0.5 * (lo + hi) } else { 2.0 * p };
            }
        }
        pn = pn.max(P_FLOOR);
        let delta = pn - p;
        last = (fl, dfl, fr, dfr, delta);
        let converged = 2.0 * delta.abs() <= (if newton { sqrt_tol } else { tol }) * (pn + p);
        p = pn;
        if converged {
            break;
        }
    }
    let (fl, dfl, fr, dfr, delta) = last;
    let u = half_sum_u + 0.5 * ((fr + dfr * delta) - (fl + dfl * delta));
    StarState { p, u, iterations, vacuum: false }
}

/// Star state for a vacuum side, or `None` if both sides are gas.
#[inline(always)]
fn vacuum_side_star(l_vac: bool, r_vac: bool, ul: f64, ur: f64, a_l: impl Fn() -> f64, a_r: impl Fn() -> f64) -> Option<StarState> {
    match (l_vac, r_vac) {
        (false, false) => None,
        (true, true) => Some(StarState { p: 0.0, u: 0.5 * (ul + ur), iterations: 0, vacuum: true }),
        (false, true) => Some(StarState { p: 0.0, u: ul + a_l(), iterations: 0, vacuum: true }),
        (true, false) => Some(StarState { p: 0.0, u: ur - a_r(), iterations: 0, vacuum: true }),
    }
}

/// Star state of the Riemann problem (left | right) to relative tolerance `tol`.
///
/// p* ≥ 0 always; p* = 0 exactly when the solution contains vacuum (`vacuum == true`).
/// Bitwise mirror symmetric: `star_state(&r.mirrored(), &l.mirrored(), tol)` returns the
/// same p* and −u*.
pub fn star_state(l: &GasSide, r: &GasSide, tol: f64) -> StarState {
    let a = |g: &GasSide| 2.0 * g.sound_speed() / (g.gamma - 1.0);
    if let Some(s) = vacuum_side_star(l.is_vacuum(), r.is_vacuum(), l.u, r.u, || a(l), || a(r)) {
        return s;
    }
    solve_sides(&Side::from_gas(l), &Side::from_gas(r), l.u, r.u, tol)
}

/// Pair-loop flux: F* = [-u*, p*, p* u*], with the acoustic dissipation ½ max(C_L, C_R).
///
/// Uses `gamma`, `rho`, `u`, `p` and the sound speed `c` of each side; tolerance
/// [`PAIR_TOLERANCE`]. No allocation; per Newton step one `ln` + `exp` on each rarefaction
/// side and one `sqrt` on each shock side. A side with ρ = 0 is vacuum.
#[inline]
pub fn flux(l: &SideState, r: &SideState) -> InterfaceFlux {
    let l_vac = !(l.rho > 0.0);
    let r_vac = !(r.rho > 0.0);
    let star = match vacuum_side_star(l_vac, r_vac, l.u, r.u, || 2.0 * l.c / (l.gamma - 1.0), || 2.0 * r.c / (r.gamma - 1.0)) {
        Some(s) => s,
        None => {
            let sl = Side::new(l.rho, l.p.max(0.0), l.c, l.gamma);
            let sr = Side::new(r.rho, r.p.max(0.0), r.c, r.gamma);
            solve_sides(&sl, &sr, l.u, r.u, PAIR_TOLERANCE)
        }
    };
    let cl = if l_vac { 0.0 } else { l.rho * l.c };
    let cr = if r_vac { 0.0 } else { r.rho * r.c };
    InterfaceFlux { u_v: star.u, p: star.p, pu: star.p * star.u, dissipation: 0.5 * cl.max(cr) }
}

/// The side function and its derivative, (f_K(p), f_K'(p)), for p > 0 and a gas side.
/// For a vacuum side returns (0, 0).
pub fn pressure_function(side: &GasSide, p: f64) -> (f64, f64) {
    if side.is_vacuum() {
        return (0.0, 0.0);
    }
    let s = Side::from_gas(side);
    if p > 0.0 { s.eval(p) } else { (-s.a, f64::INFINITY) }
}

/// The residual f(p) = f_L(p) + f_R(p) + (u_R − u_L) of the star-pressure equation
/// (p ≥ 0; f(0) = Δu − a_L − a_R).
pub fn residual(l: &GasSide, r: &GasSide, p: f64) -> f64 {
    (pressure_function(l, p).0 + pressure_function(r, p).0) + (r.u - l.u)
}

/// Star density behind a shock (p* > p_K):
/// ρ*_K = ρ_K (p* + g p_K)/(g p* + p_K), g = (γ_K − 1)/(γ_K + 1)
/// (= ρ_K [p*/p_K + g]/[g p*/p_K + 1], also valid for p_K = 0).
pub fn shock_star_density(side: &GasSide, p_star: f64) -> f64 {
    let g = (side.gamma - 1.0) / (side.gamma + 1.0);
    side.rho * (p_star + g * side.p) / (g * p_star + side.p)
}

/// Star density behind a rarefaction (p* ≤ p_K): ρ*_K = ρ_K (p*/p_K)^(1/γ_K).
pub fn rarefaction_star_density(side: &GasSide, p_star: f64) -> f64 {
    side.rho * (p_star / side.p).powf(1.0 / side.gamma)
}

/// Star density on side K: shock formula if p* > p_K, rarefaction formula otherwise
/// (0 for p* = 0 or a vacuum side).
pub fn star_density(side: &GasSide, p_star: f64) -> f64 {
    if side.is_vacuum() || !(p_star > 0.0) {
        0.0
    } else if p_star > side.p {
        shock_star_density(side, p_star)
    } else {
        rarefaction_star_density(side, p_star)
    }
}

/// Shock mass flux Q_K = sqrt((p* + B_K)/A_K) = ρ_K |S_K − u_K| for p* > p_K. The left
/// shock moves at S_L = u_L − Q_L/ρ_L, the right one at S_R = u_R + Q_R/ρ_R.
pub fn shock_mass_flux(side: &GasSide, p_star: f64) -> f64 {
    let s = Side::from_gas(side);
    ((p_star + s.b_s) / s.a_s).sqrt()
}

/// Sound speed behind a rarefaction: c*_K = c_K (p*/p_K)^((γ_K−1)/(2γ_K)).
pub fn rarefaction_star_sound_speed(side: &GasSide, p_star: f64) -> f64 {
    side.sound_speed() * (p_star / side.p).powf((side.gamma - 1.0) / (2.0 * side.gamma))
}

/// The escape velocity a_K = 2 c_K/(γ_K − 1) (vacuum fronts are at u_L + a_L, u_R − a_R).
pub fn escape_speed(side: &GasSide) -> f64 {
    2.0 * side.sound_speed() / (side.gamma - 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sod_star_state() {
        let l = GasSide::new(1.0, 0.0, 1.0, 1.4);
        let r = GasSide::new(0.125, 0.0, 0.1, 1.4);
        let s = star_state(&l, &r, 1e-12);
        assert!((s.p - 0.303_130_178_050_646_8).abs() < 1e-13, "{s:?}");
        assert!((s.u - 0.927_452_620_048_95).abs() < 1e-13, "{s:?}");
        let f = flux(&SideState::ideal(1.0, 0.0, 1.0, 1.4), &SideState::ideal(0.125, 0.0, 0.1, 1.4));
        assert!((f.p - s.p).abs() < 1e-11 && (f.u_v - s.u).abs() < 1e-11);
    }
}
