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
//!   u* = ½[(u_L + a_L) + (u_R − a_R)], the mean of the two vacuum fronts (docs/method.md §4.5).
//! * **Initial guess** (Toro §4.3.2 and §9.5.1): p_PV = max(0, ½(p_L+p_R) − ⅛Δu(ρ_L+ρ_R)(c_L+c_R));
//!   if p_max < 2 p_min and p_min ≤ p_PV ≤ p_max use p_PV; else if p_PV < p_min the
//!   two-rarefaction value p_TR = [(a_L + a_R − Δu)/(a_L p_L^(−z̄) + a_R p_R^(−z̄))]^(1/z̄),
//!   z̄ = ½(z_L + z_R), the root of Σ a_K((p/p_K)^z̄ − 1) + Δu = 0 (Toro's p_TR when γ_L = γ_R;
//!   its numerator is positive whenever there is no vacuum), evaluated with two powers as
//!   w = (a_L + a_R − Δu)/(a_H + a_O/q), q = (p_O/p_H)^z̄, p_TR = p_H w^(1/z̄) (H the side of
//!   the higher pressure, O the other); when γ_L = γ_R, w = (p_TR/p_H)^z and w/q = (p_TR/p_O)^z
//!   are the rarefaction factors of the first Newton evaluation, which then needs no
//!   `ln`/`exp` (for two rarefactions p_TR is the root, so that is the only one); else the two-shock value
//!   p_TS = (g_L p_L + g_R p_R − Δu)/(g_L + g_R), g_K = sqrt(A_K/(p_PV + B_K)). A non-finite or
//!   non-positive guess (cold gas, p_K = 0) is replaced by p_max + \[Δu < 0\] Δu²/(√A_L + √A_R)²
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
//! relies on this for exact conservation (docs/method.md §3.3).
//!
//! # Pair-loop flux
//!
//! [`flux`] returns F* = [−u*, p*, p* u*] as [`InterfaceFlux`] `{u_v: u*, p: p*, pu: p* u*}`
//! with the acoustic dissipation coefficient ½ max(C_L, C_R), p* to relative tolerance
//! [`PAIR_TOLERANCE`]. It uses `SideState::gamma` and the side's sound speed `c` (which
//! must be the ideal-gas c = sqrt(γ p/ρ); the EOS layer guarantees it). In mass coordinates
//! the pair interface is the contact (m = 0 is the t-axis of the Lagrangian problem), so
//! the flux is always the star state and (pu)* = p* u*: no star density, no sampling of fans.
//!
//! Three paths, the first that applies:
//!
//! 1. **Equal p and u** on both sides (a contact or no wave, ρ_K > 0, p ≥ 0): p* = p,
//!    u* = u exactly.
//! 2. **Series path**, for both sides gas with p_K > 0, γ_K > 1, moderate magnitudes
//!    (2^−200 ≤ C_K, p_K, γ_K − 1 < 2^200) and |x_K| ≤ [`SERIES_X`] = 1/8 at the iterates,
//!    x_K = p/p_K − 1. Writing f_K = (p − p_K) g_K(x_K)/C_K, f_K' = h_K(x_K)/C_K, β_K = 1 − z_K
//!    = (γ_K + 1)/(2γ_K):
//!
//!    ```text
//!      shock (x > 0):       g = (1 + βx)^(−1/2),              h = (1 + βx/2)(1 + βx)^(−3/2)
//!      rarefaction (x ≤ 0): g = ((1 + x)^z − 1)/(z x)          h = (1 + x)^(z−1)
//!                             = ℓ(x) (e^(zL) − 1)/(zL),           = e^(−βL),
//!                           L = ln(1 + x) = x ℓ(x)
//!    ```
//!
//!    (both branches are 1 − βx/2 + O(x²) and 1 − βx + O(x²): f is C² at p_K), evaluated
//!    by truncated power series with fixed coefficients (binom(−1/2, k) in y = βx;
//!    (−1)^k/(k+1) for ℓ; 1/(m+1)! and 1/k! for the exponentials) of a degree chosen by
//!    max_K |x_K| ("tier"):
//!
//!    | tier | max |x_K| | shock g, h (degree in y) | rarefaction ℓ, (e^w−1)/w, e^v | E_g | η |
//!    |---|---|---|---|---|---|
//!    | 1 | 2^−10 | 1 − βx/2 + c₂x², 1 − βx (c₂ = 3β²/8 or β(1+β)/6) | (same) | 3.5e-13 | 1.3e-6 |
//!    | 2 | 2^−6 | 4, 3 | 4, 3, 3 | 5e-12 | 1.3e-7 |
//!    | 3 | 2^−4 | 7, 5 | 7, 4, 4 | 5e-12 | 1.3e-7 |
//!    | 4 | 2^−3 | 10, 7 | 10, 5, 5 | 5e-12 | 1.3e-7 |
//!
//!    E_g bounds |x| |ĝ − g|/(h(1 + x)), which bounds the shift of the root of the truncated
//!    f relative to p* (|δp*| ≤ max_K |x_K| p_K |ĝ_K − g_K|/h_K by the mediant inequality), and
//!    η the relative error of the derivative; both are the first omitted terms of the series
//!    (alternating or positive, with decreasing terms) plus 25 % headroom, checked on a grid by
//!    the unit test `series_truncation_bounds`. The guess is Toro's PVRS p_PV; if
//!    max |x_K| ≤ 2^−6 there, one Newton step from it with the tier-1 or tier-2 series
//!    (PVRS has error O(x²), ≤ 1e-6 in tier 1, so that step passes the stopping test below;
//!    in tier 2 it passes for most neighbour pairs, whose jumps are close to simple waves,
//!    for which PVRS is more accurate). Otherwise, or if that step does not pass, one step of
//!    the quadratic model of f with the acoustic derivative,
//!
//!    ```text
//!      p₂ = p_PV − [Σ_K (p_PV − p_K)(1 − β_K x_K/2)/C_K + Δu] / Σ_K 1/C_K      (error O(x³)),
//!    ```
//!
//!    then Newton steps (at most four) with the tier's series. Stopping as in the general
//!    iteration, ρ ≤ sqrt(tol); the error of the returned p* is then at most
//!    ½ρ² + ρη + E_g ≤ 5e-11 + 1.3e-11 + 5e-12 < 1e-10 = tol. u* = ½(u_L + u_R) + ½(f_R − f_L)
//!    with the series f_K linearised to the final iterate. All arithmetic is plain `*`/`+`
//!    (no fused multiply-add, whose rounding would depend on the CPU); two divisions give
//!    1/(C_L C_R), 1/(C_L + C_R), 1/p_L, 1/p_R, 1/γ_L, 1/γ_R, plus one per Newton step. The
//!    series path never generates vacuum: its root satisfies p* ≥ (1 − 1/8) p_min > 0, so
//!    f(0) < 0 there; vacuum, near-vacuum, cold and strong-jump pairs fall through.
//! 3. **General path**: the vacuum cases and the safeguarded Newton iteration above, with
//!    `sqrt` and `ln`/`exp` (out of line).
//!
//! Every path is exactly mirror symmetric (the series path's expressions are symmetric in
//! the sense above; the tier depends on max(|x_L|, |x_R|)). The accuracy of [`flux`] is
//! checked in `tests/exact_riemann.rs` on 175 000 random pairs (neighbour-like jumps from
//! 1e-9 to 60 %, strong jumps, perturbed Toro 1-5, near vacuum, vacuum) against a bisection
//! to adjacent doubles on the textbook f: worst relative p* error 4.7e-11.
//!
//! Its cost per pair against LLF and HLL, by path: `cargo bench --bench pair_flux`
//! (docs/benchmarks/pair_flux.md).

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

    /// (f_K(p), f_K'(p)) for p > 0; `known` is (p/p_K)^z if already known (NaN if not).
    #[inline(always)]
    fn eval(&self, p: f64, known: f64) -> (f64, f64) {
        if p > self.p {
            let inv = 1.0 / (p + self.b_s);
            let g = (self.a_s * inv).sqrt();
            let dp = p - self.p;
            (dp * g, g * (1.0 - 0.5 * dp * inv))
        } else {
            // p <= p_K with p > 0 implies p_K > 0.
            let ratio = p / self.p;
            // (p/p_K)^z as exp(z ln(p/p_K)): ~2x cheaper than powf, within a few ulp.
            let pz = if known.is_nan() { (self.z * ratio.ln()).exp() } else { known };
            (self.a * (pz - 1.0), pz / (ratio * self.big_c))
        }
    }
}

/// Initial guess (Toro §9.5.1 adaptive choice), symmetric in the sides, with
/// (p/p_L)^z_L and (p/p_R)^z_R at the guess when they come for free (NaN otherwise).
#[inline(always)]
fn initial_guess(l: &Side, r: &Side, du: f64) -> (f64, f64, f64) {
    let pmin = l.p.min(r.p);
    let pmax = l.p.max(r.p);
    let ppv = (0.5 * (l.p + r.p) - 0.125 * du * (l.rho + r.rho) * (l.c + r.c)).max(0.0);
    let mut known = (f64::NAN, f64::NAN);
    let guess = if pmax < 2.0 * pmin && pmin <= ppv && ppv <= pmax {
        ppv
    } else if ppv < pmin {
        // Two-rarefaction guess: root of Σ a_K ((p/p_K)^z − 1) + Δu = 0 with the mean
        // exponent z = ½(z_L + z_R) (exact if γ_L = γ_R); a_L + a_R − Δu > 0 here. With
        // H the side of the higher pressure, q = (p_min/p_max)^z and w = (p/p_H)^z:
        // w = (a_L + a_R − Δu)/(a_H + a_other/q), p = p_H w^(1/z) (two powers, and
        // (p/p_K)^z on both sides for the first evaluation when γ_L = γ_R).
        let z = 0.5 * (l.z + r.z);
        let num = (l.a + r.a) - du;
        let (h, o) = if l.p >= r.p { (l, r) } else { (r, l) };
        let q = (z * (o.p / h.p).ln()).exp();
        let w = num / (h.a + o.a / q);
        if l.z == r.z {
            let wo = w / q;
            known = if l.p >= r.p { (w, wo) } else { (wo, w) };
        }
        h.p * (w.ln() / z).exp()
    } else {
        let gl = (l.a_s / (ppv + l.b_s)).sqrt();
        let gr = (r.a_s / (ppv + r.b_s)).sqrt();
        ((gl * l.p + gr * r.p) - du) / (gl + gr)
    };
    if guess > 0.0 && guess.is_finite() {
        (guess, known.0, known.1)
    } else {
        let mut fb = pmax;
        if du < 0.0 {
            let s = l.a_s.sqrt() + r.a_s.sqrt();
            fb += (du / s) * (du / s);
        }
        (fb.max(P_FLOOR), f64::NAN, f64::NAN)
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
    let (mut p, mut known_l, mut known_r) = initial_guess(l, r, du);
    let mut lo = 0.0_f64;
    let mut hi = f64::INFINITY;
    let mut iterations = 0;
    let mut last = (0.0, 0.0, 0.0, 0.0, 0.0); // (f_L, f_L', f_R, f_R', δ)
    while iterations < MAX_ITERATIONS {
        iterations += 1;
        let (fl, dfl) = l.eval(p, known_l);
        let (fr, dfr) = r.eval(p, known_r);
        (known_l, known_r) = (f64::NAN, f64::NAN);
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

// ---------------------------------------------------------------------------------------
// Pair-loop flux: the series path (see the module docs, "Pair-loop flux").

/// Largest |x_K| = |p/p_K − 1| (both sides) at which [`flux`] evaluates f_K by truncated
/// series instead of `sqrt`/`ln`/`exp`.
pub const SERIES_X: f64 = 1.0 / 8.0;
/// Tier limits of |x| = max_K |x_K| at the evaluation point (degrees in the module docs).
const TIER1_X: f64 = 1.0 / 1024.0;
const TIER2_X: f64 = 1.0 / 64.0;
const TIER3_X: f64 = 1.0 / 16.0;
/// Most Newton steps of the series path before it hands over to the general iteration.
const SERIES_MAX_STEPS: u32 = 4;

/// G_k = binom(−1/2, k): (1 + y)^(−1/2) = Σ G_k y^k.
const SHOCK_G: [f64; 12] = [
    1.0,
    -0.5,
    0.375,
    -0.3125,
    0.2734375,
    -0.24609375,
    0.2255859375,
    -0.20947265625,
    0.196380615234375,
    -0.1854705810546875,
    0.17619705200195312,
    -0.16818809509277344,
];
/// (k + 1) G_k: (1 + y/2)(1 + y)^(−3/2) = d/dy [y (1 + y)^(−1/2)] = Σ (k + 1) G_k y^k.
const SHOCK_H: [f64; 9] = [1.0, -1.0, 1.125, -1.25, 1.3671875, -1.4765625, 1.5791015625, -1.67578125, 1.767425537109375];
/// (−1)^k/(k + 1): ln(1 + x)/x = Σ (−1)^k x^k/(k + 1).
const LN1P_OVER_X: [f64; 12] = [1.0, -0.5, 1.0 / 3.0, -0.25, 0.2, -1.0 / 6.0, 1.0 / 7.0, -0.125, 1.0 / 9.0, -0.1, 1.0 / 11.0, -1.0 / 12.0];
/// 1/(m + 1)!: (e^w − 1)/w = Σ w^m/(m + 1)!.
const EXPM1_OVER_W: [f64; 7] = [1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0, 1.0 / 720.0, 1.0 / 5040.0];
/// 1/k!: e^v = Σ v^k/k!.
const EXP: [f64; 7] = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0, 1.0 / 720.0];

/// The first N entries of a coefficient table.
#[inline(always)]
fn head<const N: usize, const M: usize>(c: &[f64; M]) -> &[f64; N] {
    c[..N].try_into().unwrap()
}

/// Σ_{k<N} c_k x^k (N ≤ 12): Horner for N ≤ 3, else Estrin's scheme (shorter dependency
/// chains; no fused multiply-add, so the result does not depend on the CPU).
#[inline(always)]
fn poly<const N: usize>(c: &[f64; N], x: f64) -> f64 {
    if N <= 3 {
        let mut s = c[N - 1];
        let mut k = N - 1;
        while k > 0 {
            k -= 1;
            s = s * x + c[k];
        }
        return s;
    }
    let pair = |k: usize| if k + 1 < N { c[k] + c[k + 1] * x } else { c[k] };
    let x2 = x * x;
    let p03 = pair(0) + pair(2) * x2;
    if N <= 4 {
        return p03;
    }
    let x4 = x2 * x2;
    if N <= 6 {
        return p03 + pair(4) * x4;
    }
    let p07 = p03 + (pair(4) + pair(6) * x2) * x4;
    if N <= 8 {
        return p07;
    }
    let hi = if N <= 10 { pair(8) } else { pair(8) + pair(10) * x2 };
    p07 + hi * (x4 * x4)
}

/// (g, h) of one side at x = p/p_K − 1 by truncated series, where f_K = (p − p_K) g/C_K and
/// f_K' = h/C_K (module docs):
///
/// * shock (x > 0): g = (1 + y)^(−1/2), h = (1 + y/2)(1 + y)^(−3/2), y = βx, to NG and NH
///   terms;
/// * rarefaction (x ≤ 0): L = ln(1 + x) = x ℓ(x) with ℓ to NG terms,
///   g = ℓ (e^(zL) − 1)/(zL) with (e^w − 1)/w to NE terms, h = (1 + x)^(z−1) = e^(−βL) to
///   NV terms.
#[inline(always)]
fn series_side<const NG: usize, const NH: usize, const NE: usize, const NV: usize>(x: f64, beta: f64) -> (f64, f64) {
    if x > 0.0 {
        let y = beta * x;
        (poly(head::<NG, 12>(&SHOCK_G), y), poly(head::<NH, 9>(&SHOCK_H), y))
    } else {
        let ell = poly(head::<NG, 12>(&LN1P_OVER_X), x);
        let big_l = x * ell;
        let g = ell * poly(head::<NE, 7>(&EXPM1_OVER_W), (1.0 - beta) * big_l);
        (g, poly(head::<NV, 7>(&EXP), -beta * big_l))
    }
}

/// (g, h) for |x| ≤ TIER1_X: g = 1 − βx/2 + c₂x², h = 1 − βx, c₂ = 3β²/8 (shock) or
/// β(1 + β)/6 (rarefaction, binom(z, 3)/z with z = 1 − β); the branches agree to first
/// order.
#[inline(always)]
fn tier1_side(x: f64, beta: f64) -> (f64, f64) {
    let c2 = if x > 0.0 { 0.375 * beta * beta } else { beta * (1.0 + beta) * (1.0 / 6.0) };
    (1.0 + x * (c2 * x - 0.5 * beta), 1.0 - beta * x)
}

/// Whether v is positive and finite with 2^−200 ≤ v < 2^200 (a test of the exponent bits:
/// NaN, ±∞, zero, negative and subnormal values fail), so that the products formed by the
/// series path stay normal.
#[inline(always)]
fn moderate(v: f64) -> bool {
    (v.to_bits() >> 52).wrapping_sub(1023 - 200) < 400
}

/// Per-pair constants of the series path.
#[derive(Clone, Copy)]
struct Pair {
    cl: f64,
    cr: f64,
    /// 1/(C_L C_R).
    inv_cc: f64,
    /// 1/(C_L + C_R).
    inv_s: f64,
    /// 1/p_L, 1/p_R.
    ql: f64,
    qr: f64,
    /// β_K = (γ_K + 1)/(2γ_K) = 1 − z_K.
    bl: f64,
    br: f64,
    half_sum_u: f64,
    /// C_L C_R Δu.
    cdu: f64,
}

impl Pair {
    /// `None` unless both sides are gas with p_K > 0, γ_K > 1 and moderate magnitudes
    /// (this also rejects NaN, i.e. a non-ideal EOS, vacuum and cold sides).
    #[inline(always)]
    fn new(l: &SideState, r: &SideState, cl: f64, cr: f64, du: f64) -> Option<Pair> {
        if !(moderate(cl) & moderate(cr) & moderate(l.p) & moderate(r.p) & moderate(l.gamma - 1.0) & moderate(r.gamma - 1.0)) {
            return None;
        }
        // Two divisions give the six reciprocals.
        let ccp = cl * cr;
        let s = cl + cr;
        let t1 = 1.0 / (ccp * s);
        let pp = l.p * r.p;
        let gg = l.gamma * r.gamma;
        let t2 = 1.0 / (pp * gg);
        let inv_gg = pp * t2;
        Some(Pair {
            cl,
            cr,
            inv_cc: s * t1,
            inv_s: ccp * t1,
            ql: r.p * (gg * t2),
            qr: l.p * (gg * t2),
            bl: 0.5 + 0.5 * (r.gamma * inv_gg),
            br: 0.5 + 0.5 * (l.gamma * inv_gg),
            half_sum_u: 0.5 * (l.u + r.u),
            cdu: ccp * du,
        })
    }

    /// One Newton step at p from (g, h) of both sides (dl = p − p_L, dr = p − p_R):
    /// (δ, u*(p + δ)) with u* = ½(u_L + u_R) + ½(f_R − f_L), f_K linearised to p + δ.
    #[inline(always)]
    fn newton(&self, dl: f64, dr: f64, (gl, hl): (f64, f64), (gr, hr): (f64, f64)) -> (f64, f64) {
        // C_L C_R f and C_L C_R f'.
        let fl = self.cr * (dl * gl);
        let fr = self.cl * (dr * gr);
        let dfl = self.cr * hl;
        let dfr = self.cl * hr;
        let f = (fl + fr) + self.cdu;
        let a = self.half_sum_u + 0.5 * ((fr - fl) * self.inv_cc);
        let b = 0.5 * ((dfr - dfl) * self.inv_cc);
        let delta = -f / (dfl + dfr);
        (delta, a + b * delta)
    }
}

/// Star state (p*, u*) of the series path, or `None` (then [`general_star`] solves it).
#[inline(always)]
fn series_star(l: &SideState, r: &SideState, cl: f64, cr: f64) -> Option<(f64, f64)> {
    let sqrt_tol = PAIR_TOLERANCE.sqrt();
    let du = r.u - l.u;
    let pv = 0.5 * (l.p + r.p) - 0.125 * du * (l.rho + r.rho) * (l.c + r.c);
    let mut dl = pv - l.p;
    let mut dr = pv - r.p;
    // |x_K| at the PVRS guess, without a division (false for NaN).
    let (al, ar) = (dl.abs(), dr.abs());
    if !((al <= SERIES_X * l.p) & (ar <= SERIES_X * r.p)) {
        return None;
    }
    let pair = Pair::new(l, r, cl, cr, du)?;
    let mut xl = dl * pair.ql;
    let mut xr = dr * pair.qr;
    if (al <= TIER1_X * l.p) & (ar <= TIER1_X * r.p) {
        let (delta, u) = pair.newton(dl, dr, tier1_side(xl, pair.bl), tier1_side(xr, pair.br));
        if 2.0 * delta.abs() <= sqrt_tol * (2.0 * pv + delta) {
            return Some((pv + delta, u));
        }
    } else if (al <= TIER2_X * l.p) & (ar <= TIER2_X * r.p) {
        let (delta, u) = pair.newton(dl, dr, series_side::<5, 4, 4, 4>(xl, pair.bl), series_side::<5, 4, 4, 4>(xr, pair.br));
        if 2.0 * delta.abs() <= sqrt_tol * (2.0 * pv + delta) {
            return Some((pv + delta, u));
        }
    }
    // One step of the quadratic model of f (g_K ≈ 1 − β_K x_K/2 on both branches) with the
    // acoustic derivative Σ 1/C_K: error O(|x|³) instead of the O(|x|²) of PVRS.
    let fl = pair.cr * (dl * (1.0 - 0.5 * pair.bl * xl));
    let fr = pair.cl * (dr * (1.0 - 0.5 * pair.br * xr));
    let mut p = pv - ((fl + fr) + pair.cdu) * pair.inv_s;
    for _ in 0..SERIES_MAX_STEPS {
        dl = p - l.p;
        dr = p - r.p;
        xl = dl * pair.ql;
        xr = dr * pair.qr;
        let m = xl.abs().max(xr.abs());
        let (delta, u) = if m <= TIER2_X {
            pair.newton(dl, dr, series_side::<5, 4, 4, 4>(xl, pair.bl), series_side::<5, 4, 4, 4>(xr, pair.br))
        } else if m <= TIER3_X {
            pair.newton(dl, dr, series_side::<8, 6, 5, 5>(xl, pair.bl), series_side::<8, 6, 5, 5>(xr, pair.br))
        } else if m <= SERIES_X {
            pair.newton(dl, dr, series_side::<11, 8, 6, 6>(xl, pair.bl), series_side::<11, 8, 6, 6>(xr, pair.br))
        } else {
            return None;
        };
        if 2.0 * delta.abs() <= sqrt_tol * (2.0 * p + delta) {
            return Some((p + delta, u));
        }
        p += delta;
    }
    None
}

/// Pair-loop flux: F* = [−u*, p*, p* u*], with the acoustic dissipation ½ max(C_L, C_R).
///
/// Uses `gamma`, `rho`, `u`, `p` and the sound speed `c` of each side; p* to relative
/// tolerance [`PAIR_TOLERANCE`] (module docs, "Pair-loop flux"). No allocation. A side with
/// ρ = 0 is vacuum; vacuum and cold states take the general path.
#[inline]
pub fn flux(l: &SideState, r: &SideState) -> InterfaceFlux {
    let cl = if l.rho > 0.0 { l.rho * l.c } else { 0.0 };
    let cr = if r.rho > 0.0 { r.rho * r.c } else { 0.0 };
    let dissipation = 0.5 * cl.max(cr);
    // Equal pressures and velocities: p* = p, u* = u exactly (a contact, or no wave).
    if l.p == r.p && l.u == r.u && l.p >= 0.0 && l.rho > 0.0 && r.rho > 0.0 {
        return InterfaceFlux { u_v: l.u, p: l.p, pu: l.p * l.u, dissipation };
    }
    let (p, u) = match series_star(l, r, cl, cr) {
        Some(s) => s,
        None => general_star(l, r),
    };
    InterfaceFlux { u_v: u, p, pu: p * u, dissipation }
}

/// The general path of [`flux`]: vacuum cases and [`solve_sides`] (out of line, so that
/// the series path stays small).
#[inline(never)]
fn general_star(l: &SideState, r: &SideState) -> (f64, f64) {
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
    (star.p, star.u)
}

/// The side function and its derivative, (f_K(p), f_K'(p)), for p > 0 and a gas side.
/// For a vacuum side returns (0, 0).
pub fn pressure_function(side: &GasSide, p: f64) -> (f64, f64) {
    if side.is_vacuum() {
        return (0.0, 0.0);
    }
    let s = Side::from_gas(side);
    if p > 0.0 { s.eval(p, f64::NAN) } else { (-s.a, f64::INFINITY) }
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

    /// Truncation errors of the series of the pair-loop flux against the closed forms
    /// (ln_1p/exp_m1 for the rarefaction, sqrt for the shock) on a grid of x ∈ [−X, X] per
    /// tier and β ∈ [½, 1] (γ from ∞ to 1): E_g = |x| |ĝ − g|/(h (1 + x)) bounds the shift
    /// of p* relative to p*, η = |ĥ − h|/h the relative error of f'.
    #[test]
    fn series_truncation_bounds() {
        type SideFn = fn(f64, f64) -> (f64, f64);
        let tiers: [(&str, f64, SideFn, f64, f64); 4] = [
            // name, X, series, bound on E_g, bound on η: the module docs' budget (the analytic
            // first omitted terms with 25 % headroom; measured maxima, attained at |x| = X:
            // E_g 2.8e-13 / 3.5e-12 / 2.7e-12 / 3.9e-12, η 1.07e-6 / 8.1e-8 / 9.4e-8 / 1.05e-7).
            ("tier 1", TIER1_X, tier1_side, 3.5e-13, 1.3e-6),
            ("tier 2", TIER2_X, series_side::<5, 4, 4, 4>, 5e-12, 1.3e-7),
            ("tier 3", TIER3_X, series_side::<8, 6, 5, 5>, 5e-12, 1.3e-7),
            ("tier 4", SERIES_X, series_side::<11, 8, 6, 6>, 5e-12, 1.3e-7),
        ];
        for (name, xmax, side, bound_g, bound_h) in tiers {
            let (mut worst_g, mut worst_h) = (0.0f64, 0.0f64);
            for ib in 0..=50 {
                let beta = 0.5 + 0.5 * ib as f64 / 50.0;
                let z = 1.0 - beta;
                for ix in -2000..=2000 {
                    let x = xmax * ix as f64 / 2000.0;
                    if x == 0.0 {
                        continue;
                    }
                    let (g, h) = if x > 0.0 {
                        let s = (1.0 + beta * x).sqrt();
                        (1.0 / s, (1.0 + 0.5 * beta * x) / (s * s * s))
                    } else if z > 0.0 {
                        let big_l = x.ln_1p();
                        ((z * big_l).exp_m1() / (z * x), ((z - 1.0) * big_l).exp())
                    } else {
                        (x.ln_1p() / x, 1.0 / (1.0 + x))
                    };
                    let (gs, hs) = side(x, beta);
                    worst_g = worst_g.max(x.abs() * (gs - g).abs() / (h * (1.0 + x)));
                    worst_h = worst_h.max((hs - h).abs() / h);
                }
            }
            println!("{name} (|x| <= {xmax}): max E_g {worst_g:.2e} (bound {bound_g:.1e}), max eta {worst_h:.2e} (bound {bound_h:.1e})");
            assert!(worst_g <= bound_g && worst_h <= bound_h, "{name}");
        }
    }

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
