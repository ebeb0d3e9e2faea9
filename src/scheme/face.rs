//! The face form of the step: a frame-independent Lagrangian finite-volume reading of the
//! pair interaction, first or second order (the `corrected` mode of [`SchemeConfig`], with
//! every solver; only `mode paper` runs the pair form).
//!
//! # Why
//!
//! The pair form of the parent module adds each pair's flux to both partners with the weight
//! v_i v_j k_ij. In uniform flow (u*, p*, (pu)*) = (U, p, pU) for every pair, and particle i
//! receives U·S_i, p·S_i, pU·S_i with S_i = Σ_j ±v_j k_ij: zero only on a regular lattice.
//! The momentum and energy rows stay consistent with each other under a boost (ε does not
//! change), but the volume row does not: (∇·u)_i = U S_i makes the density of a translating
//! gas drift, and above Mach ≈ 2 the drift grows (the instability of uniform supersonic flow
//! in docs/benchmarks/hard_cases.md).
//!
//! # The form
//!
//! In 1D the slots are ordered by x, and between slots s and s + 1 lies the *face* s + ½,
//! shared by the two neighbours: each particle is the Lagrangian cell between its two faces.
//! The Riemann problem of the neighbour pair (s, s + 1) gives the face's flux, and a particle
//! changes by the difference of its two faces:
//!
//! ```text
//!   V_i (∇·u)_i   = A_{i+½} u*_{i+½} − A_{i−½} u*_{i−½}
//!   ℓ_i (∂p/∂x)_i = p*_{i+½} − p*_{i−½}
//!   V_i (∇·pu)_i  = A_{i+½} (pu)*_{i+½} − A_{i−½} (pu)*_{i−½}
//! ```
//!
//! (A: the area at the face, 1 in planar; ℓ: the thickness), then the update of SY13 Eq. 11
//! as in the pair form. The SPH kernel supplies the gradients of the reconstruction below, the
//! smoothing lengths of the time step, and the pair form's weights where that form runs.
//! Properties:
//! * conservative: a face's flux leaves one particle and enters its neighbour (telescoping),
//!   so mass is exact and momentum and total energy are conserved to round-off;
//! * frame independent: in uniform flow every face carries the same flux, and the
//!   differences vanish whatever the particle spacing (the faces of every particle close:
//!   the zeroth-order consistency the kernel-weighted pair sums lack);
//! * the Riemann solvers are called once per face, behind their one contract.
//!
//! The particle at an end without a neighbour slot (a free end without a buffer) has a free
//! surface there: p* = 0, (pu)* = 0, and the face moves with the particle.
//!
//! Where vacuum opens between two planar particles, the face splits into two free surfaces
//! (`face_fluxes`): when the gases' escape fronts separate,
//!
//! ```text
//!   S_L = u_L + 2 c_L/(Γ_L − 1)  ≤  S_R = u_R − 2 c_R/(Γ_R − 1)      (Γ = γ for a γ-law gas)
//! ```
//!
//! (the Riemann problem's vacuum condition, from the two particles' states), the face
//! carries p* = 0 and (pu)* = 0, the left partner's side moves at S_L and the right partner's
//! at S_R, and the right partner is placed from its own moved position. No mass, momentum or
//! energy crosses it. Where the condition fails again the face is shared, and the placement
//! closes the gap. A common face there (u* of the Riemann solver, p* clipped to 0) kept the
//! two innermost particles glued at x0, each spanning the vacuum and part of its fan.
//!
//! Why the nearest neighbours and not every kernel pair: a face carrying the normalised,
//! kernel-weighted mean of the fluxes of every pair spanning it is frame independent and
//! conservative too, but its long pairs spread a wave over two faces and weaken a wall's push
//! on the first particle; it was measured less accurate on every shock tube
//! (docs/benchmarks/second_order.md).
//!
//! # Order 2
//!
//! The two slots at the ends of the slot array, which have only one face, get the renormalised
//! SPH gradient in difference form, exact for linear fields,
//!
//! ```text
//!   (∂q/∂x)_i = B_i Σ_j ℓ_j (q_j − q_i) |W'_ij| sgn(x_j − x_i),   q ∈ {ρ, u, p}
//! ```
//!
//! (a ghost's is the mirror of its source's: ρ and p slopes change sign, u's does not; a
//! frozen slot's is 0). At the face between a and b = a + 1, each side takes two one-sided
//! slopes of (ρ, u, p): g1 = (q_b − q_a)/(x_b − x_a) across the face and g2 across its other
//! face (to a − 1 for a, to b + 1 for b); only a slot at an end of the slot array, which has
//! no other face, takes g2 = 2 g_c − g1 from its SPH slope g_c. (Taking g2 = 2 g_c − g1
//! everywhere lets a kernel-wide gradient reach an undisturbed particle next to a strong
//! shock, whose face state then undershoots: a precursor runs ahead of the shock;
//! docs/benchmarks/second_order.md, "Slopes and limiter".)
//!
//! The slopes are limited per characteristic field of the Lagrangian system
//! ρ_t + ρ u_x = 0, u_t + p_x/ρ = 0, p_t + ρc² u_x = 0 (waves +c, −c, 0 relative to the gas;
//! right eigenvectors r± = (±ρ/c, 1, ±ρc), r0 = (1, 0, 0)), projected with the slot's own ρ
//! and c:
//!
//! ```text
//!   α± = ½(g_u ± g_p/(ρc)),   α0 = g_ρ − g_p/c²,   a_k = lim(α_k(g1), α_k(g2))
//! ```
//!
//! ([`crate::config::Limiter`]), so a slot's slopes are the same at both its faces and a
//! contact (α0) is limited apart from the sound waves. With `hybrid` (the default) the contact
//! wave takes superbee and the sound waves MC, or van Leer in a slot inside a compressive shock
//! (u_{s+1} < u_{s−1}, |p_{s+1} − p_{s−1}| > 0.3 min p_{s±1}; an end slot keeps MC). The face lies half the slot's
//! thickness away, δ = ℓ/2 (the particle sits midway between its faces, see Positions). The face
//! state advanced by half a step keeps only the waves that reach the face in that time, each
//! taken at the foot of its characteristic (characteristic tracing in the Lagrangian frame:
//! no advection term, so nothing depends on the frame):
//!
//! ```text
//!   left partner a (face at +δ):   q_f = q + max(0, δ − ½Δt c) a_+ r_+ + δ a_0 r_0
//!   right partner b (face at −δ):  q_f = q − max(0, δ − ½Δt c) a_− r_− − δ a_0 r_0
//! ```
//!
//! A slot without a sound speed (ρc = 0, a cold gas) takes the primitive slopes lim(g1, g2)
//! and the MUSCL-Hancock predictor ρ_f = ρ ± g_ρ δ − ½Δt ρ g_u, u_f = u ± g_u δ − ½Δt g_p/ρ,
//! p_f = p ± g_p δ − ½Δt ρc² g_u. ε_f and c_f come from the material's EOS. If either face
//! state has ρ_f ≤ [`FACE_DENSITY_FLOOR`] ρ, p_f < 0 or is not finite, the face uses the first-order states (counted
//! in [`Rates::fallbacks`]). The predictor needs Δt before the fluxes: it is the CFL step of
//! the pairs (which reads only the states), and if the volume or dissipation limit of the
//! fluxes is stricter the fluxes are evaluated again with that step.
//!
//! # Positions
//!
//! After the update every live particle is placed midway between its two faces, the faces
//! following from the volumes, r_{i+½} = R(r_{i−½}, m_i/ρ_i) (the inverse of the shell
//! volume, [`Geometry::outer_radius`]), outward from the left wall (its position after the
//! step) or from the right face of the non-active particle before it. So the positions, the
//! thicknesses ℓ_i and the face fluxes stay consistent in every geometry, and neighbours keep
//! their order while their volumes stay positive. (Moving a particle with its own velocity
//! while its volume moves with the faces lets the two drift apart: in free_air's thin layer
//! at the charge surface, particles overtook each other and the volume limit stalled the
//! step.)
//!
//! # Solvers
//!
//! Every solver of [`RiemannSolverKind`] runs here; [`RiemannSolverKind::Hllc`] only here,
//! at both orders (see [`SchemeConfig::face_form`]).
//!
//! # Threads
//!
//! A step is one job of the step's [`Team`] over contiguous blocks of slots, like the pair
//! form's (see [`Work::evaluate_face_with`] for the phases and their barriers): each slot is
//! loaded, gets its kernel pairs' CFL step, its slopes, its rates and its update from its own
//! block, and each face's flux is computed once, by the block of its left slot. A slot's
//! CFL step takes its pairs in the order of one sequential scan (the pairs from before its
//! block's edge first), the end slots' SPH slopes read the blocks' pair lists in block order,
//! and the step limits are minima in a total order: every value is the one-thread value,
//! bitwise, for any split. The predictor loop runs in every block, which all take the same
//! decision from the same minima. The placement between the faces is a chain from the left
//! (each face radius from the one before it) and runs on the leader after the job. Steps of
//! fewer than [`FACE_PAR_MIN`] slots run on the leader alone, and so do larger ones where the
//! measured step times say the leader alone is faster on this machine ([`super::ParChoice`]:
//! bursts of steps each way per size class; the bits are the same either way).

use super::*;
use crate::config::{Limiter, SHOCK_PRESSURE_JUMP};

/// A kernel pair (slots a < b and W' of the pair) that contains a slot whose SPH slope is
/// wanted: its B and gradient ([`sph_slope`]).
#[derive(Debug, Clone, Copy, Default)]
struct FacePair {
    a: u32,
    b: u32,
    dw: f64,
}

/// The flux through one face, area included (see the module docs): A u*_V, u*_V, p*,
/// A (pu)* and A w_LR, as the left partner sees it; `v_r`, `u_r` are the volume flux and the
/// face velocity the right partner sees, the same but at a face that vacuum has opened
/// (`open`: two free surfaces, [`face_fluxes`]).
#[derive(Debug, Clone, Copy, Default)]
struct CutFlux {
    v: f64,
    /// u*_V itself (the face's velocity, which moves the particles: see [`slot_rates`]).
    u: f64,
    p: f64,
    e: f64,
    d: f64,
    v_r: f64,
    u_r: f64,
    open: bool,
}

impl CutFlux {
    /// A face shared by its two partners (volume flux `v`, velocity `u`).
    #[inline(always)]
    fn shared(v: f64, u: f64, p: f64, e: f64, d: f64) -> Self {
        CutFlux { v, u, p, e, d, v_r: v, u_r: u, open: false }
    }
}

/// The speed 2c/(Γ − 1) at which a gas escapes into vacuum ahead of its state (the edge of
/// the rarefaction of a γ-law gas, Γ = γ; other materials with their Γ = ρc²/p), or infinity
/// where Γ ≤ 1 (no vacuum ever opens).
#[inline(always)]
fn escape_speed(s: &SideState) -> f64 {
    let big_gamma = 4.0 * s.shock - 1.0;
    if big_gamma > 1.0 { 2.0 * s.c / (big_gamma - 1.0) } else { f64::INFINITY }
}

/// Fewest slots for which a face-form step is split into blocks over the threads of a team
/// (below it the step runs on the leader alone; docs/benchmarks/face_form.md, "Threads").
pub(crate) const FACE_PAR_MIN: usize = crate::team::PAR_MIN;

/// Kernel pairs of the end slots that a block's list has room for from the start (a few
/// supports' worth; the list grows between steps when it fills).
const KEEP_PAIRS: usize = 64;

/// A reconstructed face density below this fraction of its particle's density is taken as
/// non-physical: the face falls back to first order. A face density between the two
/// neighbours' stays above it wherever they differ by less than 10x: behind the strongest
/// ideal-gas shock of γ = 1.4 (compression 6) and across most contacts. The characteristic
/// projection and the half step can go below both neighbours across a steep density
/// gradient at uniform pressure (a fireball's hot rarefied edge); there the face's tiny
/// impedance ρ_f c_f turns a round-off pressure difference into a face velocity of 1e8 m/s
/// and the volume limit collapses the step (docs/method.md §6.4 has the case that showed it:
/// a hot balloon in air). Jumps of more than 10x (shocks of
/// γ < 1.22, contacts of density ratio > 10) may put their faces at first order: a little
/// accuracy at those faces, no loss of conservation.
const FACE_DENSITY_FLOOR: f64 = 0.1;

/// What one block of a face-form step keeps besides its slots, alone on its cache lines.
#[derive(Debug, Clone)]
#[repr(align(128))]
struct FaceBlock {
    /// The kernel pairs owned by the block (left partner a in the block) that contain a slot
    /// whose SPH slope is wanted, in (a, b) order: the blocks' lists in block order are
    /// the pairs of one sequential scan.
    pairs: Vec<FacePair>,
}

impl FaceBlock {
    fn new() -> Self {
        FaceBlock { pairs: Vec::with_capacity(KEEP_PAIRS) }
    }
}

/// Scratch arrays of the face form (reused between steps).
#[derive(Debug, Clone, Default)]
pub(crate) struct FaceWork {
    /// Per block of the step.
    blocks: Vec<FaceBlock>,
    /// Per face (between slot c and c + 1).
    cuts: Vec<CutFlux>,
    /// Material per slot.
    mat: Vec<u16>,
    /// Per face: take the first-order states (the positivity fallback).
    first: Vec<bool>,
    /// Per slot: the update with the predictor's step would not stay positive (order 2).
    bad: Vec<bool>,
    /// Per slot: the limited slopes (order 2).
    slopes: Vec<SlotSlopes>,
    /// Per live particle: the volume and position after the update, before the placement.
    moved: Vec<(f64, f64)>,
}

/// The limited slopes of one slot (order 2), the same at both its faces: the characteristic
/// ones a_± and a_0 with ρ/c and ρc, or, without a sound speed, the primitive ones of ρ, u,
/// p (`imp` 0).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SlotSlopes {
    a: [f64; 3],
    /// ρ/c.
    rc: f64,
    /// ρc if positive and finite, else 0 (a cold gas: primitive slopes).
    imp: f64,
}

/// The one-sided slope of ρ, u, p across face c (between slots c and c + 1).
#[inline(always)]
fn face_slope(st: &[SlotState], c: usize) -> [f64; 3] {
    let (sa, sb) = (&st[c].side, &st[c + 1].side);
    let inv = 1.0 / (st[c + 1].x - st[c].x);
    [(sb.rho - sa.rho) * inv, (sb.u - sa.u) * inv, (sb.p - sa.p) * inv]
}

/// The limited slopes of a slot from its one-sided slopes across its right face (`g_hi`)
/// and its left face (`g_lo`), with the limiter's bounds `k` = (k_hi, k_lo) of those faces
/// ([`face_bound`], [`Limiter::apply`]). The limiters are symmetric in their two slopes, so a
/// slot's slopes serve both its faces (as the left partner its first slope is across its
/// right face, as the right partner across its left face).
#[inline(always)]
fn slot_slope(side: &SideState, g_hi: [f64; 3], g_lo: [f64; 3], lim: Limiter, shock: bool, k: (f64, f64)) -> SlotSlopes {
    let imp = side.rho * side.c;
    let sound = if shock { lim.in_shock() } else { lim };
    let (k1, k2) = k;
    if imp > 0.0 && imp.is_finite() {
        // Characteristic slopes (waves +c, −c, 0; module docs).
        let (iz, ic2) = (1.0 / imp, 1.0 / (side.c * side.c));
        let wave = |g: [f64; 3]| [0.5 * (g[1] + g[2] * iz), 0.5 * (g[1] - g[2] * iz), g[0] - g[2] * ic2];
        let (w1, w2) = (wave(g_hi), wave(g_lo));
        let a = [sound.apply(w1[0], w2[0], k1, k2), sound.apply(w1[1], w2[1], k1, k2), lim.contact(w1[2], w2[2], k1, k2)];
        SlotSlopes { a, rc: side.rho / side.c, imp }
    } else {
        // No sound speed (a cold gas): the primitive slopes, MUSCL-Hancock.
        let a = [sound.apply(g_hi[0], g_lo[0], k1, k2), sound.apply(g_hi[1], g_lo[1], k1, k2), sound.apply(g_hi[2], g_lo[2], k1, k2)];
        SlotSlopes { a, rc: 0.0, imp: 0.0 }
    }
}

/// The limiter's bound k of the face between slots `c` and `c + 1` for slot `s` (one of the
/// two; [`Limiter::apply`]): 2 (the face value ℓ/2 · slope may reach the neighbour's value on
/// equal spacing), but d/ℓ at a wall face (a real slot and its mirror ghost, d the distance
/// between their centres, ℓ the thickness of `s`: d = ℓ, so k = 1): there the face value may
/// reach the midpoint of the slot's and its mirror's values, which is what the face carries
/// (u relative to the wall is 0 there), but not the mirror's value. With k = 2 a particle
/// that the smeared foot of an incoming shock had set moving toward the wall at u reached
/// u_f = 0 and p_f = p − ρc u at the wall face in the characteristic reconstruction, so the
/// wall pressure p_f + ρc u_f dipped below the ambient one just before the shock arrived (by
/// 2 kPa at a 0.5 m wall, 1 kg TNT), which ended the wall's positive phase there.
#[inline(always)]
fn face_bound(st: &[SlotState], c: usize, s: usize) -> f64 {
    if st[c].slot.is_ghost() != st[c + 1].slot.is_ghost() { (st[c + 1].x - st[c].x) / st[s].v } else { 2.0 }
}

/// The limited slopes of the slots `s0..s1`, none at an end of the slot array (0 < s0,
/// s1 < n): each face's one-sided slope is computed once and serves its two slots.
fn interior_slopes(st: &[SlotState], (s0, s1): (usize, usize), lim: Limiter, out: &mut [SlotSlopes]) {
    if s0 >= s1 {
        return;
    }
    let mut g_lo = face_slope(st, s0 - 1);
    let switched = lim.in_shock() != lim;
    for (s, o) in (s0..s1).zip(out.iter_mut()) {
        let g_hi = face_slope(st, s);
        // Inside a compressive shock (config::SHOCK_PRESSURE_JUMP) the sound waves take the
        // shock's limiter.
        let (a, b) = (&st[s - 1].side, &st[s + 1].side);
        let shock = switched && b.u < a.u && (b.p - a.p).abs() > SHOCK_PRESSURE_JUMP * a.p.min(b.p);
        *o = slot_slope(&st[s].side, g_hi, g_lo, lim, shock, (face_bound(st, s, s), face_bound(st, s - 1, s)));
        g_lo = g_hi;
    }
}

/// The limited slopes of the end slot `s` (0 or n − 1, n ≥ 2), which has one face: its other
/// one-sided slope is 2 g_c − g1 from its SPH slope g_c (`sph`).
fn end_slot_slopes(st: &[SlotState], s: usize, sph: [f64; 3], lim: Limiter) -> SlotSlopes {
    let reflect = |g: [f64; 3]| [2.0 * sph[0] - g[0], 2.0 * sph[1] - g[1], 2.0 * sph[2] - g[2]];
    if s == 0 {
        let g_hi = face_slope(st, 0);
        slot_slope(&st[0].side, g_hi, reflect(g_hi), lim, false, (face_bound(st, 0, 0), 2.0))
    } else {
        let g_lo = face_slope(st, s - 1);
        slot_slope(&st[s].side, reflect(g_lo), g_lo, lim, false, (2.0, face_bound(st, s - 1, s)))
    }
}

/// What the flux phase reads besides the slots.
struct FluxCtx<'a> {
    st: &'a [SlotState],
    /// The limited slopes of the slots `base..base + slopes.len()` (order 2), those of the
    /// faces evaluated.
    slopes: &'a [SlotSlopes],
    base: usize,
    materials: &'a [Material],
    /// Material per slot (a ghost's is its source's).
    mat: &'a [u16],
    /// Order 2.
    second: bool,
    dt: f64,
    /// Burn fraction per particle while a programmed burn goes on: a face next to a slot
    /// that is still burning (F < 1) takes the first-order states (not a fallback: the
    /// burning slots are the detonation front).
    burn: Option<&'a [f64]>,
}

impl FluxCtx<'_> {
    /// The face state of slot `s`: `sign` +1 for the left partner (its face is to its right),
    /// −1 for the right one; `None` if not physical. `LEAN`: without τ and √ρ, which the
    /// hllc solver does not read.
    #[inline(always)]
    fn face_state<const LEAN: bool>(&self, s: usize, sign: f64) -> Option<SideState> {
        let st = &self.st[s].side;
        let sl = &self.slopes[s - self.base];
        // The face lies half the slot's thickness from its centre (each particle sits midway
        // between its two faces).
        let half = 0.5 * sign * self.st[s].v;
        let hdt = 0.5 * self.dt;
        let (rho, u, p) = if sl.imp > 0.0 {
            let (imp, a) = (sl.imp, &sl.a);
            // Only the waves that reach the face: +c and the contact for the left partner,
            // −c and the contact for the right one, each from the foot of its characteristic.
            let reach = fmax(half.abs() - hdt * st.c, 0.0);
            let (fp, fm) = if sign > 0.0 { (reach * a[0], 0.0) } else { (0.0, -reach * a[1]) };
            let f0 = half * a[2];
            (st.rho + sl.rc * (fp - fm) + f0, st.u + fp + fm, st.p + imp * (fp - fm))
        } else {
            let sl = &sl.a;
            (
                st.rho + sl[0] * half - hdt * st.rho * sl[1],
                st.u + sl[1] * half - hdt * sl[2] * st.tau,
                st.p + sl[2] * half - hdt * st.rho * st.c * st.c * sl[1],
            )
        };
        if !(rho > FACE_DENSITY_FLOOR * st.rho && p >= 0.0 && u.is_finite() && rho.is_finite() && p.is_finite()) {
            return None;
        }
        let (eps, c) = match &self.materials[self.mat[s] as usize].eos {
            Eos::Ideal(g) => {
                let eps = g.internal_energy(rho, p);
                (eps, g.sound_speed(rho, eps, p))
            }
            other => {
                let eos = other.as_dyn();
                let eps = eos.internal_energy(rho, p);
                (eps, eos.sound_speed(rho, eps, p))
            }
        };
        let side = if LEAN {
            SideState::lean(rho, u, p, c, eps + 0.5 * u * u, st.gamma)
        } else {
            SideState::new(rho, u, p, c, eps + 0.5 * u * u, st.gamma)
        };
        (side.c.is_finite() && side.e_total.is_finite()).then_some(side)
    }

    /// The two states at the face between slots a and b = a + 1, reconstructed for order 2
    /// (first order on a fallback), and whether it fell back.
    #[inline(always)]
    fn states<const LEAN: bool>(&self, a: usize, b: usize) -> (SideState, SideState, bool) {
        let (sa, sb) = (&self.st[a].side, &self.st[b].side);
        if !self.second {
            return (*sa, *sb, false);
        }
        if let Some(f) = self.burn
            && (f[self.st[a].slot.particle()] < 1.0 || f[self.st[b].slot.particle()] < 1.0)
        {
            return (*sa, *sb, false);
        }
        match (self.face_state::<LEAN>(a, 1.0), self.face_state::<LEAN>(b, -1.0)) {
            (Some(l), Some(r)) => (l, r, false),
            _ => (*sa, *sb, true),
        }
    }
}

/// The lowest slot j < `edge` that may interact with a slot ≥ `edge`, when no slot before
/// `edge` has a smoothing length above `h_left` and no slot from `edge` on reaches left of
/// `l_right` (the slots are in x order).
#[inline]
fn lowest_partner_st(st: &[SlotState], edge: usize, l_right: f64, h_left: f64) -> usize {
    let mut j = edge;
    while j > 0 && st[j - 1].x + HALF_SUPPORT * h_left + slack(st[j - 1].x, h_left) >= l_right {
        j -= 1;
    }
    j
}

/// The kernel pairs of the owners `start..end` of one block: every (a, b), a < b, that
/// [`interacts`], in (a, b) order. Each pair's CFL step h_ab/sig goes into both partners'
/// `cfl_dt` (`rates` are the block's slots; a partner past the block gets it from its own
/// block); only the pairs that contain a slot of `keep` (the slots whose SPH slopes are
/// wanted, [`end_slope`]) are stored, with W'.
///
/// `l_from(b)` is min_{c ≥ b} L_c of the left reach L_c = x_c − ½·SUPPORT·h_c over all
/// slots, so the scan from a stops at the first b with l_from(b) > x_a + ½·SUPPORT·h_a
/// (exact: no later slot can interact with a). The block's first slots take the steps of
/// the pairs whose left partner lies before the block first (no slot before it has h above
/// `cpre`), ascending, so that every slot gets its pairs' steps in the order of one
/// sequential scan (the minimum is then the same bits whatever the blocks).
#[allow(clippy::too_many_arguments)]
fn block_pairs(
    st: &[SlotState],
    kernel: KernelKind,
    keep: &[usize],
    (start, end): (usize, usize),
    l_from: &impl Fn(usize) -> f64,
    cpre: f64,
    pairs: &mut Vec<FacePair>,
    rates: &mut [SlotRates],
) {
    pairs.clear();
    let geo = |s: &SlotState| Geo::of(s);
    let cfl = |ga: &Geo, gb: &Geo, sa: &SideState, sb: &SideState| {
        let sig = fmax(sa.c, sb.c) - fmin(sb.u - sa.u, 0.0);
        0.5 * (ga.h + gb.h) / sig
    };
    if start > 0 && start < end {
        // Seeds: pairs (j, b) with j < start <= b, ascending j for every b.
        let lo = lowest_partner_st(st, start, l_from(start), cpre);
        let x_left = st[start - 1].x;
        let r_left = x_left + HALF_SUPPORT * cpre + slack(x_left, cpre);
        let mut b = start;
        while b < end && l_from(b) <= r_left {
            let gb = geo(&st[b]);
            let sb = &st[b].side;
            let rb = &mut rates[b - start];
            for sj in &st[lo..start] {
                let gj = geo(sj);
                if interacts(&gj, &gb).is_some() {
                    rb.cfl_dt = fmin(cfl(&gj, &gb, &sj.side, sb), rb.cfl_dt);
                }
            }
            b += 1;
        }
    }
    for a in start..end {
        let ga = geo(&st[a]);
        let r_a = ga.x + HALF_SUPPORT * ga.h + slack(ga.x, ga.h);
        let keep_a = keep.contains(&a);
        let sa = &st[a].side;
        for b in a + 1..st.len() {
            if l_from(b) > r_a {
                break;
            }
            let gb = geo(&st[b]);
            if let Some(d) = interacts(&ga, &gb) {
                let dt = cfl(&ga, &gb, sa, &st[b].side);
                let ra = &mut rates[a - start];
                ra.cfl_dt = fmin(dt, ra.cfl_dt);
                if b < end {
                    let rb = &mut rates[b - start];
                    rb.cfl_dt = fmin(dt, rb.cfl_dt);
                }
                if keep_a || keep.contains(&b) {
                    pairs.push(FacePair { a: a as u32, b: b as u32, dw: pair_dw(kernel, &ga, &gb, d) });
                }
            }
        }
    }
}

/// The slots whose SPH slopes [`end_slope`] reads for the end slots `ends` (the slot, or a
/// ghost's source), at most four.
fn slope_slots(st: &[SlotState], offset: usize, ends: [usize; 2], out: &mut [usize; 4]) -> usize {
    let mut k = 0;
    for s in ends {
        out[k] = s;
        k += 1;
        if let Slot::Ghost(g) = st[s].slot {
            out[k] = offset + g as usize;
            k += 1;
        }
    }
    k
}

/// The renormalised SPH slope of ρ, u, p (difference form) of slot `i` (not a ghost) from
/// the kernel pairs that contain it, in pair order (the blocks' lists in block order):
/// B_i = 1/Σ_j ℓ_j |x_ij| |W'_ij| (1 for a slot without neighbours), then the slope.
fn sph_slope(st: &[SlotState], lists: &[FaceBlock], i: usize) -> [f64; 3] {
    let pairs = || lists.iter().flat_map(|l| &l.pairs).filter(|pr| pr.a as usize == i || pr.b as usize == i);
    let mut sum = 0.0;
    for pr in pairs() {
        let (a, b) = (pr.a as usize, pr.b as usize);
        let g = -pr.dw * (st[b].x - st[a].x);
        sum += if a == i { st[b].v } else { st[a].v } * g;
    }
    let bi = if sum > 0.0 { 1.0 / sum } else { 1.0 };
    let mut g = [0.0; 3];
    for pr in pairs() {
        let (a, bb) = (pr.a as usize, pr.b as usize);
        let (sa, sb) = (&st[a].side, &st[bb].side);
        let w = -pr.dw * if a == i { st[bb].v } else { st[a].v };
        let dq = [sb.rho - sa.rho, sb.u - sa.u, sb.p - sa.p];
        for q in 0..3 {
            g[q] += w * dq[q];
        }
    }
    g.map(|x| x * bi)
}

/// The SPH slope of slot `s` at an end of the slots: a ghost's mirrored from its source's (ρ
/// and p change sign, u does not), a frozen slot's 0 (and a right ghost's whose source is
/// frozen).
fn end_slope(st: &[SlotState], lists: &[FaceBlock], offset: usize, s: usize) -> [f64; 3] {
    match st[s].slot {
        Slot::Frozen(_) => [0.0; 3],
        Slot::Ghost(k) => {
            let src = offset + k as usize;
            if s > src && matches!(st[src].slot, Slot::Frozen(_)) {
                return [0.0; 3];
            }
            let g = sph_slope(st, lists, src);
            [-g[0], g[1], -g[2]]
        }
        Slot::Active(_) => sph_slope(st, lists, s),
    }
}

/// The flux of the faces `c0..c0 + cuts.len()` next to an active slot, area included (the
/// wall's for the right wall's face), at first order where `first` says so; returns
/// (clipped, fallbacks, whether the left wall face is free).
///
/// A planar left wall face whose gas and mirror image separate into vacuum (p* = 0 with
/// u_b > u_a: the gas moves away from the wall faster than it can expand after it, e.g. a
/// piston withdrawn faster than 2c/(γ − 1)) is the gas's free surface instead: p* = 0,
/// (pu)* = 0 and the face moves with the particle, like a free end. (The mirror problem's u*
/// is the wall's velocity: kept, it would stretch the particle from the wall to its other
/// face.) The centre of a radial run is not such a wall: the face at r = 0 stays there.
#[allow(clippy::too_many_arguments)]
fn face_fluxes<F: Fn(&SideState, &SideState) -> InterfaceFlux, const LEAN: bool>(
    ctx: &FluxCtx,
    solver: &F,
    geometry: Geometry,
    right_ghosts: usize,
    right_wall_area: f64,
    c0: usize,
    first: &[bool],
    cuts: &mut [CutFlux],
) -> (u64, u64, bool) {
    let (mut clipped, mut fallbacks) = (0u64, 0u64);
    let mut left_free = false;
    let st = ctx.st;
    let radial = geometry.is_radial();
    for ((c, o), &first) in (c0..).zip(cuts.iter_mut()).zip(first) {
        let (a, b) = (c, c + 1);
        if !(st[a].slot.is_active() || st[b].slot.is_active()) {
            *o = CutFlux::default();
            continue;
        }
        let (l, r, fell) = if first { (st[a].side, st[b].side, false) } else { ctx.states::<LEAN>(a, b) };
        fallbacks += fell as u64;
        let (ga, gb) = (st[a].slot.is_ghost(), st[b].slot.is_ghost());
        // Planar, between two particles: vacuum opens where the gases' escape fronts separate,
        // u_L + 2c_L/(Γ_L − 1) ≤ u_R − 2c_R/(Γ_R − 1) (the Riemann problem's vacuum condition,
        // from the two particles' states). The face is then two free surfaces: p = 0 and
        // (pu) = 0 on both sides, each partner's face moving at its own escape front (the
        // exact solution's vacuum edge), so that a particle next to the vacuum holds only its
        // own gas; mass, momentum and energy are untouched (no flux). Where the condition no
        // longer holds the face is shared again (the chain of faces closes the gap).
        if !radial && !ga && !gb {
            let (sa, sb) = (&st[a], &st[b]);
            let (s_l, s_r) = (sa.side.u + escape_speed(&sa.side), sb.side.u - escape_speed(&sb.side));
            if s_l <= s_r {
                // (Planar: the face's area is 1, so the volume fluxes are the velocities.)
                *o = CutFlux { v: s_l, u: s_l, v_r: s_r, u_r: s_r, open: true, ..CutFlux::default() };
                continue;
            }
        }
        let mut f = solver(&l, &r);
        if !radial && ga && !gb && !(f.p > 0.0) && r.u > l.u {
            let g = &st[b];
            *o = CutFlux::shared(g.area * g.side.u, g.side.u, 0.0, 0.0, 0.0);
            left_free = true;
            continue;
        }
        if f.p < 0.0 {
            clipped += 1;
            f.pu = 0.0;
        }
        f.p = fmax(f.p, 0.0);
        let area = if !radial {
            1.0
        } else if b == right_ghosts {
            right_wall_area
        } else {
            geometry.area(0.5 * (st[a].x + st[b].x).abs())
        };
        *o = CutFlux::shared(area * f.u_v, f.u_v, f.p, area * f.pu, area * f.dissipation);
    }
    (clipped, fallbacks, left_free)
}

/// The rates of the active slots `s0..s0 + rates.len()` from their two faces (`cuts`: every
/// face), their boundary parts (faces next to a slot that is not active) and the runs of
/// boundary slots; returns the step limit.
fn slot_rates(
    cfg: &SchemeConfig,
    st: &[SlotState],
    cuts: &[CutFlux],
    s0: usize,
    rates: &mut [SlotRates],
    runs: &mut Vec<(usize, usize)>,
) -> Limit {
    let mut lim = Limit::NONE;
    runs.clear();
    let n = st.len();
    for (s, r) in (s0..).zip(rates.iter_mut()) {
        if !st[s].slot.is_active() {
            continue;
        }
        // An end without a neighbour slot is a free surface.
        let au = st[s].area * st[s].side.u;
        let free = CutFlux::shared(au, st[s].side.u, 0.0, 0.0, 0.0);
        let lo = if s > 0 { &cuts[s - 1] } else { &free };
        let hi = if s + 1 < n { &cuts[s] } else { &free };
        let (vol, thick) = (st[s].v * st[s].area, st[s].v);
        let (inv_v, inv_l) = (1.0 / vol, 1.0 / thick);
        // (The slot is the right partner of its left face `lo`.)
        r.divu = (hi.v - lo.v_r) * inv_v;
        r.gradp = (hi.p - lo.p) * inv_l;
        r.divpu = (hi.e - lo.e) * inv_v;
        r.diss = (hi.d + lo.d) * inv_v;
        r.xvel = 0.5 * (lo.u_r + hi.u);
        r.bnd_gradp = 0.0;
        r.bnd_divpu = 0.0;
        if s + 1 < n && !st[s + 1].slot.is_active() {
            r.bnd_gradp += hi.p * inv_l;
            r.bnd_divpu += hi.e * inv_v;
        }
        if s > 0 && !st[s - 1].slot.is_active() {
            r.bnd_gradp -= lo.p * inv_l;
            r.bnd_divpu -= lo.e * inv_v;
        }
        lim = lim.min(slot_limit(cfg, &st[s], r, s));
        if r.bnd_gradp != 0.0 || r.bnd_divpu != 0.0 {
            match runs.last_mut() {
                Some(run) if run.1 == s => run.1 = s + 1,
                _ => runs.push((s, s + 1)),
            }
        }
    }
    lim
}

/// Places the active particles `0..n` between their faces after the update (the cell
/// picture of the face form): along each run of active particles the faces follow from the
/// volumes, r_{i+½} = R(r_{i−½}, m_i/ρ_i) ([`Geometry::outer_radius`]), and x_i is midway
/// between its two faces, so that the positions, the thicknesses and the face fluxes agree
/// in every geometry and neighbours keep their order. A run starts at the left wall (its
/// position after the step), at the right face of the non-active particle before it, or,
/// at a free left end, at the face left of the first particle as moved by its face
/// velocity. Returns the largest η ℓ of the placed particles.
fn place_between_faces(
    x: &mut [SVector<f64, 1>],
    (m, rho, role): (&[f64], &[f64], &[Role]),
    geometry: Geometry,
    eta: f64,
    left_wall: Option<f64>,
    open_left: impl Fn(usize) -> bool,
) -> f64 {
    let mut h_max: f64 = 0.0;
    let mut r_in: Option<f64> = left_wall;
    for i in 0..x.len() {
        let v = m[i] / rho[i];
        if role[i] != Role::Active {
            r_in = Some(x[i][0] + 0.5 * geometry.thickness(v, x[i][0]));
            continue;
        }
        // A face that vacuum opened: a free left face, from the particle's moved position.
        if open_left(i) {
            r_in = None;
        }
        let start = match r_in {
            Some(r) => r,
            // A free left end: the particle's left face from its position (already moved).
            None => x[i][0] - 0.5 * geometry.thickness(v, x[i][0]),
        };
        let r_out = geometry.outer_radius(start, v);
        x[i][0] = 0.5 * (start + r_out);
        h_max = fmax(h_max, eta * (r_out - start));
        r_in = Some(r_out);
    }
    h_max
}

/// Flux evaluations of one order-2 step before it falls back to first order everywhere.
const MAX_TRIES: u32 = 8;

/// Whether the update of SY13 Eq. 11 with these rates keeps ρ > 0 and ε ≥ 0 (heating aside).
#[inline]
fn update_keeps_positive(s: &SlotState, r: &SlotRates, dt: f64) -> bool {
    let inv_rho = s.side.tau;
    let u = s.side.u - dt * r.gradp * inv_rho;
    let e = s.side.e_total - dt * r.divpu * inv_rho;
    1.0 + dt * r.divu > 0.0 && e - 0.5 * u * u >= 0.0
}

/// The CFL part of the step limit (pairs and own h) of the active slots `s0..s0 + rates.len()`.
fn cfl_limit(cfg: &SchemeConfig, st: &[SlotState], s0: usize, rates: &[SlotRates]) -> Limit {
    let mut lim = Limit::NONE;
    for (s, r) in (s0..).zip(rates) {
        let si = &st[s];
        if si.slot.is_active() {
            let only = SlotRates { cfl_dt: r.cfl_dt, ..SlotRates::ZERO };
            lim = lim.min(slot_limit(cfg, si, &only, s));
        }
    }
    lim
}

/// One block's part of a face-form step, combined over the blocks (commutative and
/// associative; the step and its limit are the same in every block).
#[derive(Clone, Copy)]
struct FaceEval {
    floors: u64,
    clipped: u64,
    fallbacks: u64,
    left_free: bool,
    stable: Limit,
    dt: Option<f64>,
    updated: Option<Updated>,
}

impl FaceEval {
    const NONE: FaceEval = FaceEval { floors: 0, clipped: 0, fallbacks: 0, left_free: false, stable: Limit::NONE, dt: None, updated: None };
    fn join(self, o: FaceEval) -> FaceEval {
        let updated = match (self.updated, o.updated) {
            (Some(a), Some(b)) => Some(Updated::join(a, b)),
            (a, b) => a.or(b),
        };
        FaceEval {
            floors: self.floors + o.floors,
            clipped: self.clipped + o.clipped,
            fallbacks: self.fallbacks + o.fallbacks,
            left_free: self.left_free || o.left_free,
            stable: self.stable.min(o.stable),
            dt: self.dt.or(o.dt),
            updated,
        }
    }
}

impl Work {
    /// One step of the face form (see the module docs): load, pairs, slopes, face fluxes,
    /// rates and limits, update, as one job of the team (block k on thread k), then the
    /// placement between the faces on the leader.
    pub(crate) fn evaluate_face(&mut self, parts: &mut Particles<1>, inp: &StepInput, cfg: &SchemeConfig, team: &Team) -> Evaluated {
        match cfg.solver {
            RiemannSolverKind::Llf => self.evaluate_face_with::<_, false>(parts, inp, cfg, team, crate::riemann::llf::flux),
            RiemannSolverKind::Hll => self.evaluate_face_with::<_, false>(parts, inp, cfg, team, crate::riemann::hll::flux),
            RiemannSolverKind::Exact => self.evaluate_face_with::<_, false>(parts, inp, cfg, team, crate::riemann::exact::flux),
            // hllc reads neither τ nor √ρ of the face states.
            RiemannSolverKind::Hllc => self.evaluate_face_with::<_, true>(parts, inp, cfg, team, crate::riemann::hllc::flux),
        }
    }

    /// The step as one job over contiguous blocks of slots (see the module docs, "Threads"):
    ///
    /// 1. load: each block its slots (state, EOS, material), its suffix minima of the left
    ///    reach, its largest h and smallest left reach; barrier.
    /// 2. pairs: each block the kernel pairs of its owner slots (the CFL step of its slots,
    ///    seeded with the pairs from before its left edge, and the pairs of the end slots),
    ///    then, order 2, the slopes of its slots away from the ends and its CFL limit;
    ///    barrier. Every block takes the predictor's step from the minimum of the limits; the
    ///    block of face 0 and that of the last face compute the end slots' slopes (from every
    ///    block's pair list, in block order).
    /// 3. fluxes: each face by the block of its left slot; barrier.
    /// 4. rates: each slot by its block, with its limit and (order 2) whether its update would
    ///    stay positive; barrier. Every block takes the same decision from the minimum and
    ///    the flags: accept, or flag faces (each block its own) and evaluate again from 3.
    /// 5. update: each block the particles of its slots.
    ///
    /// Each value is computed by one block from the same operands as in a sequential loop,
    /// and the reductions are minima with a total order, so the bits do not depend on the
    /// split.
    fn evaluate_face_with<F: Fn(&SideState, &SideState) -> InterfaceFlux + Sync, const LEAN: bool>(
        &mut self,
        parts: &mut Particles<1>,
        inp: &StepInput,
        cfg: &SchemeConfig,
        team: &Team,
        solver: F,
    ) -> Evaluated {
        let started = std::time::Instant::now();
        let n_left = self.lay_out(parts, inp, team);
        let total = self.st.len();
        // Below FACE_PAR_MIN slots, or where the timings say the leader alone is faster
        // ([`ParChoice`]), one block.
        let timed = total >= FACE_PAR_MIN && team.threads() > 1;
        let on_team = timed && self.par.team(total);
        let blocks = if on_team { team.blocks(total) } else { 1 };
        self.partition(total, blocks);
        let StepInput { materials, bnd, eta, geometry, live, frozen_from, advance, burn, .. } = *inp;
        let n = live;
        let radial = geometry.is_radial();
        let wall = |e: End| match e {
            End::Wall { position, velocity } => Some((position, velocity)),
            End::Free => None,
        };
        let (left, right) = (wall(bnd.left), wall(bnd.right));
        let room = self.room;
        let ncut = total.saturating_sub(1);
        {
            let fw = &mut self.face;
            resize_within(&mut fw.cuts, ncut, room, CutFlux::default());
            resize_within(&mut fw.mat, total, room, 0);
            resize_within(&mut fw.first, ncut, room, false);
            resize_within(&mut fw.bad, total, room, false);
            resize_within(&mut fw.slopes, total, room, SlotSlopes::default());
            resize_within(&mut fw.moved, n, room, (0.0, 0.0));
            if fw.blocks.len() < team.threads() {
                fw.blocks.resize_with(team.threads(), FaceBlock::new);
            }
            // A list that filled two thirds of its room grows to three times its last
            // length (once in a while, not step after step).
            for b in &mut fw.blocks[..blocks] {
                if 3 * b.pairs.len() > 2 * b.pairs.capacity() {
                    let want = 3 * b.pairs.len();
                    b.pairs.clear();
                    b.pairs.reserve_exact(want);
                }
            }
        }
        let limiter0 = (cfg.order == 2).then_some(cfg.limiter);
        let (offset, right_ghosts, right_wall_area) = (self.offset, n_left + n, self.right_wall_area);
        let Particles { x, u, m, rho, energy, material, role } = parts;
        let (m, material, role) = (&m[..], &material[..], &role[..]);
        let bounds = &self.bounds;
        let pb = &self.particle_bounds;
        let st_b = Blocks::split(&mut self.st, bounds, 1);
        let lsuf_b = Blocks::split(&mut self.l_suffix_min, bounds, 1);
        let rates_b = Blocks::split(&mut self.rates, bounds, 1);
        let out_b = Blocks::new(&mut self.block_out, 1);
        let exchange = &self.exchange;
        let fw = &mut self.face;
        let cuts_b = Blocks::split(&mut fw.cuts, bounds, 1);
        let first_b = Blocks::split(&mut fw.first, bounds, 1);
        let bad_b = Blocks::split(&mut fw.bad, bounds, 1);
        let mat_b = Blocks::split(&mut fw.mat, bounds, 1);
        let slopes_b = Blocks::split(&mut fw.slopes, bounds, 1);
        let lists_b = Blocks::new(&mut fw.blocks[..blocks], 1);
        let moved_b = Blocks::split(&mut fw.moved[..n], pb, 1);
        let (x_b, u_b, rho_b, e_b) = (
            Blocks::split(&mut x[..n], pb, 1),
            Blocks::split(&mut u[..n], pb, 1),
            Blocks::split(&mut rho[..n], pb, 1),
            Blocks::split(&mut energy[..n], pb, 1),
        );
        // The blocks' costs (for the balance; not timed with one block).
        let now = || (blocks > 1).then(std::time::Instant::now);
        let span = |a: Option<std::time::Instant>| a.map_or(0.0, |a| a.elapsed().as_secs_f64());
        let job = |k: usize| -> FaceEval {
            let (start, end) = (bounds[k], bounds[k + 1]);
            // This block's faces (face c between slots c and c + 1).
            let (c0, c1) = (start.min(ncut), end.min(ncut));
            let counts = |j: usize| &exchange[j].passed;
            let mut r = FaceEval::NONE;
            // SAFETY (every `get`, `view` and `range` below): `run_reduce` takes every block
            // index once, so block k's `get(k)` are exclusive; a phase's `get` references are
            // used only inside the phase, and the shared views only where no block writes
            // what they cover (after the barrier that ends those writes and before the next
            // writes, which follow a later barrier).
            let BlockOut { cost, runs, carry_suf } = unsafe { &mut out_b.get(k)[0] };
            let t = now();
            {
                // Every particle up to `live` (a ghost's source may be in another block).
                let (rho, u, energy, x) = unsafe { (rho_b.view(), u_b.view(), e_b.view(), x_b.view()) };
                let ctx = LoadCtx { rho, u, energy, m, x, material, materials, geometry, radial, eta, frame: 0.0, burn };
                let st = unsafe { st_b.get(k) };
                r.floors = load_range(&ctx, start, st, (n_left, n, frozen_from), role, (left, right));
                let (mut hmax, mut lmin) = (0.0f64, f64::INFINITY);
                for (o, s) in unsafe { lsuf_b.get(k) }.iter_mut().zip(st.iter()).rev() {
                    hmax = fmax(s.h, hmax);
                    lmin = fmin(s.x - HALF_SUPPORT * s.h, lmin);
                    *o = lmin;
                }
                exchange[k].h_max.store(hmax.to_bits(), Relaxed);
                exchange[k].l_min.store(lmin.to_bits(), Relaxed);
                for (o, s) in unsafe { mat_b.get(k) }.iter_mut().zip(st.iter()) {
                    *o = material[s.slot.particle()];
                }
                unsafe { rates_b.get(k) }.fill(SlotRates::ZERO);
                unsafe { first_b.get(k) }.fill(false);
            }
            *cost = span(t);
            team.barrier_on(k, blocks, counts);
            let t = now();
            let (st, lsuf) = unsafe { (st_b.view(), lsuf_b.view()) };
            // Carries: the largest h before this block and the smallest left reach after
            // each block.
            let ext = |j: usize| (f64::from_bits(exchange[j].h_max.load(Relaxed)), f64::from_bits(exchange[j].l_min.load(Relaxed)));
            let cpre = (0..k).map(|j| ext(j).0).fold(0.0, f64::max);
            carry_suf.clear();
            carry_suf.resize(blocks, f64::INFINITY);
            for j in (0..blocks.saturating_sub(1)).rev() {
                carry_suf[j] = carry_suf[j + 1].min(ext(j + 1).1);
            }
            let csuf = &carry_suf[..];
            // min_{c ≥ b} L_c over all slots: this block's suffix minimum and the carry of
            // the blocks after b's.
            let l_from = |b: usize| {
                let kb = if b < end { k } else { bounds.partition_point(|&e| e <= b) - 1 };
                reach_floor(lsuf, csuf, b, kb)
            };
            // Order 2 reads the SPH slopes of the two end slots only.
            let mut keep = [0; 4];
            let nkeep = match (limiter0, total) {
                (Some(_), 1..) => slope_slots(st, n_left, [0, total - 1], &mut keep),
                _ => 0,
            };
            {
                let rates = unsafe { rates_b.get(k) };
                let list = unsafe { &mut lists_b.get(k)[0].pairs };
                block_pairs(st, cfg.kernel, &keep[..nkeep], (start, end), &l_from, cpre, list, rates);
                if let Some(lim) = limiter0 {
                    // Only the two end slots use their SPH slope (every other slot has two faces).
                    let (s0, s1) = (start.max(1), end.min(total.saturating_sub(1)));
                    if s0 < s1 {
                        interior_slopes(st, (s0, s1), lim, unsafe { &mut slopes_b.get(k)[s0 - start..s1 - start] });
                    }
                    // SAFETY: block k's own cell, read by the others after the barrier.
                    unsafe { *exchange[k].lim.get() = cfl_limit(cfg, st, start, rates) };
                }
            }
            *cost += span(t);
            // Order 2: the predictor's step from the CFL limit (the states alone), and again
            // from the full limit if the fluxes ask for less.
            let mut stable = Limit::NONE;
            if let Some(lim) = limiter0 {
                team.barrier_on(k, blocks, counts);
                stable = (0..blocks).map(|j| unsafe { *exchange[j].lim.get() }).fold(Limit::NONE, Limit::min);
                // The end slots' slopes, by the blocks that evaluate their faces (no other block
                // reads them: the views of the flux phase cover the block's faces' slots).
                if c0 < c1 {
                    let lists = unsafe { lists_b.view() };
                    if c0 == 0 {
                        let sph = end_slope(st, lists, n_left, 0);
                        unsafe { slopes_b.write(0, end_slot_slopes(st, 0, sph, lim)) };
                    }
                    if c1 == ncut {
                        let sph = end_slope(st, lists, n_left, total - 1);
                        unsafe { slopes_b.write(total - 1, end_slot_slopes(st, total - 1, sph, lim)) };
                    }
                }
            }
            let (mut clipped, mut fallbacks) = (0, 0);
            // Planar: the gas has left the left wall (no ghost within reach, or a free wall face).
            let mut left_free = n_left == 0 && !radial;
            let mut tries = 0;
            // After MAX_TRIES evaluations the step is taken at first order with its own limit.
            let mut limiter = limiter0;
            let dt = loop {
                let dt_pred = match limiter {
                    Some(_) => match advance.dt(stable.dt) {
                        Some(dt) => dt,
                        None => break None,
                    },
                    None => 0.0,
                };
                let t = now();
                {
                    let slopes = if c0 < c1 { unsafe { slopes_b.range(c0, c1 + 1) } } else { &[] };
                    let mat = unsafe { mat_b.view() };
                    let ctx = FluxCtx { st, slopes, base: c0, materials, mat, second: limiter.is_some(), dt: dt_pred, burn };
                    let (first, cuts) = unsafe { (first_b.get(k), cuts_b.get(k)) };
                    let free;
                    (clipped, fallbacks, free) =
                        face_fluxes::<_, LEAN>(&ctx, &solver, geometry, right_ghosts, right_wall_area, c0, first, cuts);
                    left_free = (n_left == 0 && !radial) || free;
                }
                *cost += span(t);
                team.barrier_on(k, blocks, counts);
                let t = now();
                let newly = {
                    let cuts = unsafe { cuts_b.view() };
                    let rates = unsafe { rates_b.get(k) };
                    let lim = slot_rates(cfg, st, cuts, start, rates, runs);
                    // SAFETY: block k's own cell, read by the others after the barrier.
                    unsafe { *exchange[k].lim.get() = lim };
                    // Order 2, a posteriori: a slot whose update with the predictor's step
                    // would leave ρ ≤ 0 or ε < 0 takes its two faces at first order (both
                    // neighbours see the same face flux, so conservation holds); whether a
                    // face would be newly flagged.
                    let mut newly = false;
                    if limiter.is_some() {
                        let first = unsafe { first_b.view() };
                        let bad = unsafe { bad_b.get(k) };
                        for ((s, o), rr) in (start..).zip(bad.iter_mut()).zip(rates.iter()) {
                            *o = st[s].slot.is_active() && !update_keeps_positive(&st[s], rr, dt_pred);
                            if *o {
                                newly |= (s > 0 && !first[s - 1]) || (s < ncut && !first[s]);
                            }
                        }
                    }
                    newly
                };
                exchange[k].need.store(newly as usize, Relaxed);
                *cost += span(t);
                team.barrier_on(k, blocks, counts);
                let lim = (0..blocks).map(|j| unsafe { *exchange[j].lim.get() }).fold(Limit::NONE, Limit::min);
                if limiter.is_none() {
                    stable = lim;
                    break advance.dt(lim.dt);
                }
                tries += 1;
                match advance.dt(lim.dt) {
                    None => {
                        stable = lim;
                        break None;
                    }
                    _ if tries >= MAX_TRIES => {
                        limiter = None;
                        unsafe { first_b.get(k) }.fill(true);
                    }
                    // The fluxes' limit is stricter than the predictor's step: again with 0.9 of it
                    // (the limit moves with the step through the predictor; the margin ends the
                    // iteration in one or two rounds).
                    Some(dt) if dt < dt_pred => stable = Limit { dt: 0.9 * lim.dt, ..lim },
                    Some(_) if (0..blocks).any(|j| exchange[j].need.load(Relaxed) != 0) => {
                        // Each block flags its own faces, from the flags of both their slots.
                        let bad = unsafe { bad_b.view() };
                        for (c, f) in (c0..).zip(unsafe { first_b.get(k) }.iter_mut()) {
                            *f |= bad[c] || bad[c + 1];
                        }
                    }
                    Some(_) => break Some(dt_pred),
                }
            };
            r.clipped = clipped;
            r.fallbacks = fallbacks + unsafe { first_b.get(k) }.iter().filter(|&&b| b).count() as u64;
            r.left_free = left_free;
            r.stable = stable;
            r.dt = dt;
            let Some(dt) = dt else { return r };
            let rates = unsafe { rates_b.get(k) };
            // The boundary fluxes of the step for the ledger, with the volumes before the
            // update: dt·V·(∇p)_bnd and dt·V·(∇·pu)_bnd, in place of the rates.
            for &(a0, a1) in runs.iter() {
                for a in a0..a1 {
                    let v = st[a].v * st[a].area;
                    let rr = &mut rates[a - start];
                    rr.bnd_gradp *= dt * v;
                    rr.bnd_divpu *= dt * v;
                }
            }
            let (p0, p1) = (pb[k], pb[k + 1]);
            r.updated = Some(if p0 < p1 {
                let (rho, u, e, x) = unsafe { (rho_b.get(k), u_b.get(k), e_b.get(k), x_b.get(k)) };
                update_block(
                    p0,
                    (rho, u, e, x),
                    (m, role, material),
                    &rates[offset + p0 - start..offset + p1 - start],
                    dt,
                    advance.heat_per_mass(dt),
                    eta,
                    geometry,
                    frozen_from,
                    Some(unsafe { moved_b.get(k) }),
                    0.0,
                )
            } else {
                Updated::NONE
            });
            r
        };
        let r = if blocks <= 1 {
            stats::solo(|| job(0))
        } else {
            let r = team.run_reduce(blocks, FaceEval::NONE, job, FaceEval::join);
            self.rebalance();
            r
        };
        let (st, cuts) = (&self.st[..], &self.face.cuts[..]);
        // The wall faces: between the last ghost and the first real slot, and between the
        // last real slot and the first ghost.
        if n_left > 0 && st[n_left - 1].slot.is_ghost() && st[n_left].slot.is_active() {
            self.wall_p[0] = cuts[n_left - 1].p;
        }
        if right_ghosts > 0 && right_ghosts < total && st[right_ghosts].slot.is_ghost() && st[right_ghosts - 1].slot.is_active() {
            self.wall_p[1] = cuts[right_ghosts - 1].p;
        }
        let stable = r.stable;
        let limit_slot = if stable.slot == usize::MAX { self.offset } else { stable.slot };
        let out_rates = Rates { dt: stable.dt, limit: stable.limit, limit_slot, clipped: r.clipped, fallbacks: r.fallbacks };
        let floors = r.floors;
        if timed {
            self.par.record(total, on_team, started.elapsed().as_secs_f64());
        }
        let (Some(dt), Some(mut upd)) = (r.dt, r.updated) else { return Evaluated { rates: out_rates, floors, updated: None } };
        let Particles { x, m, rho, role, .. } = parts;
        // The placement between the faces: a chain from the left, on the leader.
        // A left wall that the gas has left does not place it: its left face is free.
        let left_wall = left.filter(|_| !r.left_free).map(|(position, velocity)| position + dt * velocity);
        // Particle i is slot n_left + i; its left face is face n_left + i − 1.
        let cuts = &self.face.cuts;
        let open_left = |i: usize| i >= 1 && cuts.get(n_left + i - 1).is_some_and(|c| c.open);
        let h = place_between_faces(&mut x[..n], (&m[..n], &rho[..n], &role[..n]), geometry, eta, left_wall, open_left);
        // The largest η ℓ over the placed particles and the updated ones (their volume at
        // the moved position): an updated particle's thickness only where its cheap upper
        // bound reaches the largest so far.
        let mut h_max = h;
        for &(vol, xm) in &self.face.moved[..n] {
            if eta * geometry.thickness_bound(vol, xm) >= h_max {
                h_max = h_max.max(eta * geometry.thickness(vol, xm));
            }
        }
        upd.h_max = h_max;
        upd.sorted = x[..n].windows(2).all(|w| w[0][0] <= w[1][0]);
        Evaluated { rates: out_rates, floors, updated: Some((dt, upd)) }
    }
}
