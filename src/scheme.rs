//! The pair loop: pairwise Riemann problems and the SPH divergences (1D).
//!
//! For every interacting pair (j left, i right, e_ij = +1 along x, r = x_i − x_j < 2 h_ij,
//! h_ij = ½(h_i + h_j)) the Riemann problem (ρ_j, u_j, p_j) | (ρ_i, u_i, p_i) gives the
//! interface flux (u*, p*, (pu)*) (see [`crate::riemann`]). With the weight
//!
//! ```text
//!   k_ij = 2 W'(r, h_ij)              (the paper's weight; the pair form runs in mode paper only,
//!                                      mode corrected runs the face form, [`face`])
//! ```
//!
//! the pair adds to the divergences of both partners with opposite sign:
//!
//! ```text
//!   (∇·u)_i += v_j k u*      (∇·u)_j −= v_i k u*
//!   (∇p)_i  += v_j k p*      (∇p)_j  −= v_i k p*
//!   (∇·pu)_i += v_j k (pu)*  (∇·pu)_j −= v_i k (pu)*
//! ```
//!
//! so that Σ_i v_i (∇p)_i = 0 and Σ_i v_i (∇·pu)_i = 0 exactly: momentum and total energy are
//! conserved to round-off (docs/method.md §3.3). A negative p* is clipped to 0 together with
//! (pu)* (docs/method.md §8), symmetrically, and counted.
//!
//! In cylindrical and spherical geometry (docs/radial.md) x is the radius, the kernel sums
//! are weighted by the particle thickness ℓ_j instead of v_j, and the volume and energy
//! fluxes carry the pair's interface area A_ij = A(|x_i + x_j|/2), divided by the
//! particle's centroid area A_i = V_i/ℓ_i once all its pairs are in:
//!
//! ```text
//!   (∇·u)_i = (1/A_i) Σ_j ± ℓ_j k_ij A_ij u*    (∂p/∂r)_i = Σ_j ± ℓ_j k_ij p*    (∇·pu)_i = (1/A_i) Σ_j ± ℓ_j k_ij A_ij (pu)*
//! ```
//!
//! so that Σ_i V_i (∇·pu)_i telescopes: total energy is conserved to round-off.
//!
//! The time step is the minimum of (docs/method.md §7)
//! * the acoustic CFL limit  CFL · h_ij / (max(c_i, c_j) − min(0, u_i − u_j)) over pairs;
//! * the volume limit        volume_limit / |(∇·u)_i|;
//! * the dissipation limit   ρ_i / Σ_j v_j |k_ij| w_LR,ij (positivity of the dissipative part).
//!
//! # How the loop is organised
//!
//! A step is one job of the step's [`Team`] ([`Work::evaluate`]): the
//! *slots* (ghosts behind walls, then the real particles in x order, then ghosts) are split
//! into contiguous blocks, one per thread (block k on thread k; the threads stay in one
//! parallel region for the whole advance, see [`crate::team`]), and each block runs five
//! phases with a barrier between two ([`Team::barrier_on`], whose counts sit in each block's
//! exchange line with the values it tells the others there, so that the wait brings them in
//! the same transfer between the cores; between the edge pairs and the fluxes only the half
//! of one: a block waits for another's edge list where it reads it), so that a block reads
//! its neighbours' edge slots only once they are written; the leader does no sequential work
//! in between:
//!
//! 1. load: per slot, the state and the EOS (p, c, 1/ρ), once per particle, not per pair;
//!    per block the suffix minima of the left reach L_c = x_c − ½·SUPPORT·h_c, and the
//!    block's largest h and smallest L, which every block then carries over the others.
//! 2. neighbours: per owner slot a, its right neighbours b > a with W'_ab. Pair (a, b)
//!    interacts iff L_b < R_a = x_a + ½·SUPPORT·h_a, so the scan from a stops at the first b
//!    with min_{c≥b} L_c > R_a (exact: a dense gas next to a dilute one scans only its own
//!    neighbours); stored in a fixed-stride table (`stride` entries per slot; when a slot
//!    needs more, every block sees it after the barrier and the job returns, the table grows
//!    and the job runs again from this phase). The sums of B are scattered to both partners
//!    in pair order; a ghost's B is then its source's.
//! 3. edge pairs: block k ≥ 1 solves the pairs straddling its left edge (a in an earlier
//!    block, b in this or a later one), once each, into its edge list, and announces it
//!    ([`Team::arrive`]); block k − 1 waits for it ([`Team::wait_for`]) only when its loop
//!    reaches its last slots.
//! 4. fluxes: per pair, the Riemann flux, once per pair, scattered to both partners in pair
//!    order (a straddling pair's flux from the edge lists); then each slot's time-step
//!    limits (a pair's CFL step h/sig is one division per pair, its minimum per slot one
//!    `minsd`: no data-dependent branch).
//!
//! 5. update: every block takes the minimum of all blocks' limits (the same in each) and the
//!    step from it ([`Advance::dt`]), then updates the particles of its slots (SY13 Eq. 11,
//!    [`update_block`]); a boundary particle's rates become its boundary fluxes of the step
//!    for the ledger, which the leader sums in particle order after the job.
//!
//! A hand-over between jobs costs the leader's wait, its sequential work and the worker's
//! first reads of the new job; a barrier costs a cache-line transfer each way (measured with `team-stats` and
//! `examples/core_to_core`: docs/benchmarks/throughput.md), so the step is one job, and a phase
//! that starts after a meeting first reads what the other core wrote, so the values told at a barrier travel
//! with its count.
//!
//! The pair order is (a, b) lexicographic, so every slot receives its contributions in the
//! same order whatever the blocks are: first from its left partners j (ascending), then from
//! its right partners. A block seeds its first slots with the contributions of the pairs that
//! straddle its left edge before its own loop (for B by evaluating W' of those few pairs again,
//! from the same operands in the same order; for the fluxes from the edge lists). So the sums
//! are the ones of a single sequential loop, bitwise, for any number of threads; the minimum
//! of Δt (earliest slot wins ties) and the integer counts are exact.
//!
//! Nothing is allocated inside a step once the first has run: the per-slot tables reserve
//! room for every particle (the dormant ones of an active front included) plus an eighth
//! for ghosts, the block tables are sized for the team's threads at the first step, and a
//! re-sort of the particles is done in place (`tests/no_allocation.rs` counts the allocator
//! calls of every substep). Reserved but untouched room costs address space, not memory.
//!
//! Memory per slot: 112 B of state (the solvers' side state with 1/ρ, the shock slope and √ρ,
//! and the centroid area of radial geometry), 32 B of search copy, 8 B of reach bound, 12 B
//! of neighbour count and B, 56 B of rates, and 16 B per neighbour table entry (`stride` per
//! slot: 4 for uniform 1D spacing with η = 1.3 and the M4 kernel); plus the particles' own
//! 50 B (x, u, m, ρ, E, material, role).

use crate::boundary::{Boundaries, End};
use crate::config::{Mode, SchemeConfig};
use crate::eos::{Eos, EquationOfState, Material};
use crate::geometry::Geometry;
use crate::kernel::{KernelKind, SUPPORT};
use crate::num::{fmax, fmin};
use crate::particles::{Particles, Role};
use crate::riemann::{InterfaceFlux, RiemannSolverKind, SideState};
use crate::team::{Blocks, Team, stats};
use nalgebra::SVector;
use std::cell::UnsafeCell;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering::Relaxed};

mod face;
mod par_choice;
pub(crate) use face::FACE_PAR_MIN;
pub(crate) use par_choice::ParChoice;

/// What a slot of the work arrays holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Slot {
    /// Real particle (index into `Particles`) that the scheme updates.
    Active(u32),
    /// Real frozen buffer particle.
    Frozen(u32),
    /// Mirror ghost of a real particle behind a wall.
    Ghost(u32),
}

impl Slot {
    #[inline]
    fn is_active(self) -> bool {
        matches!(self, Slot::Active(_))
    }
    #[inline]
    fn is_ghost(self) -> bool {
        matches!(self, Slot::Ghost(_))
    }
    /// The real particle this slot stands for.
    #[inline]
    pub(crate) fn particle(self) -> usize {
        match self {
            Slot::Active(i) | Slot::Frozen(i) | Slot::Ghost(i) => i as usize,
        }
    }
}

impl Default for Slot {
    /// A placeholder until [`Work::evaluate`] fills the slot.
    fn default() -> Self {
        Slot::Frozen(0)
    }
}

/// State of one slot for one step.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SlotState {
    /// ρ, 1/ρ, u, p, c, E, γ: what the Riemann solvers read (by reference, no copy).
    pub side: SideState,
    pub x: f64,
    /// Thickness ℓ (the volume in planar geometry): the weight of the kernel sums.
    pub v: f64,
    /// Centroid area A = V/ℓ (1 in planar geometry).
    pub area: f64,
    pub h: f64,
    pub slot: Slot,
}

/// What the neighbour search reads of a slot (a compact copy of [`SlotState`]).
#[derive(Debug, Clone, Copy, Default)]
struct Geo {
    x: f64,
    h: f64,
    ghost: bool,
}

impl Geo {
    #[inline(always)]
    fn of(s: &SlotState) -> Geo {
        Geo { x: s.x, h: s.h, ghost: s.slot.is_ghost() }
    }
}

/// A right neighbour of a slot and W' of the pair.
#[derive(Debug, Clone, Copy, Default)]
struct Neighbour {
    b: u32,
    dw: f64,
}

/// Flux and weight of one pair.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct PairFlux {
    /// Gradient weight k_ij (negative).
    pub k: f64,
    /// Interface flux (already clipped).
    pub f: InterfaceFlux,
    /// CFL step of the pair (before the CFL number): h_ij / sig with h_ij = ½(h_i + h_j) and
    /// the signal speed sig = max(c_i, c_j) − min(0, u_i − u_j) ≥ 0 (+∞ if sig = 0).
    pub dt: f64,
    /// Interface area A(|x_a + x_b|/2) of the pair (radial geometry; 1 in planar).
    pub area: f64,
}

/// A pair whose partners lie in different blocks, solved once before the flux pass.
#[derive(Debug, Clone, Copy)]
struct EdgePair {
    a: u32,
    b: u32,
    pf: PairFlux,
}

/// Rates of one slot (zero for slots that are not active).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SlotRates {
    /// (∇·u)_i.
    pub divu: f64,
    /// (∇p)_i.
    pub gradp: f64,
    /// (∇·(pu))_i.
    pub divpu: f64,
    /// Σ_j v_j |k_ij| w_LR,ij.
    diss: f64,
    /// The parts of (∇p)_i and (∇·(pu))_i from pairs with a non-active partner (boundary
    /// fluxes, booked in the conservation ledger); after the update phase of
    /// [`Work::evaluate`], the step's dt·V_i·(∇p)_bnd and dt·V_i·(∇·pu)_bnd with the volume
    /// before the update, which the simulation sums into the ledger.
    pub bnd_gradp: f64,
    /// See `bnd_gradp`.
    pub bnd_divpu: f64,
    /// Smallest CFL step h_ij / sig of the slot's pairs (+∞: none).
    cfl_dt: f64,
    /// The face form's velocity of the particle's position: the mean of its two faces'
    /// u*_V, so that x_i stays midway between its faces (the pair form moves with u_i).
    xvel: f64,
}

impl SlotRates {
    const ZERO: SlotRates =
        SlotRates { divu: 0.0, gradp: 0.0, divpu: 0.0, diss: 0.0, bnd_gradp: 0.0, bnd_divpu: 0.0, cfl_dt: f64::INFINITY, xvel: 0.0 };

    /// Contribution of pair (j, i) to its right partner i (`other` = the state of j); `BND`:
    /// whether `other` may be a ghost or frozen (then the part is also booked as a boundary
    /// flux; `false` when the caller knows that both partners are active). In
    /// radial geometry (`RADIAL`) the volume and energy fluxes are weighted by the pair's
    /// area (divided by the slot's own area in [`SlotRates::finish_radial`]); the pressure
    /// gradient is the one along r.
    #[inline(always)]
    fn add_as_right<const RADIAL: bool, const BND: bool>(&mut self, other: &SlotState, pf: &PairFlux) {
        let vk = other.v * pf.k;
        let vka = if RADIAL { vk * pf.area } else { vk };
        self.divu += vka * pf.f.u_v;
        self.gradp += vk * pf.f.p;
        self.divpu += vka * pf.f.pu;
        let ka = if RADIAL { pf.k.abs() * pf.area } else { pf.k.abs() };
        self.diss += other.v * (ka * pf.f.dissipation);
        if BND && !other.slot.is_active() {
            self.bnd_gradp += vk * pf.f.p;
            self.bnd_divpu += vka * pf.f.pu;
        }
        self.cfl_pair(pf);
    }

    /// Contribution of pair (i, b) to its left partner i (`other` = the state of b).
    #[inline(always)]
    fn add_as_left<const RADIAL: bool, const BND: bool>(&mut self, other: &SlotState, pf: &PairFlux) {
        let vk = other.v * pf.k;
        let vka = if RADIAL { vk * pf.area } else { vk };
        self.divu -= vka * pf.f.u_v;
        self.gradp -= vk * pf.f.p;
        self.divpu -= vka * pf.f.pu;
        let ka = if RADIAL { pf.k.abs() * pf.area } else { pf.k.abs() };
        self.diss += other.v * (ka * pf.f.dissipation);
        if BND && !other.slot.is_active() {
            self.bnd_gradp -= vk * pf.f.p;
            self.bnd_divpu -= vka * pf.f.pu;
        }
        self.cfl_pair(pf);
    }

    /// Keep the pair's CFL step if it is the smallest so far (a NaN step sets no limit). One
    /// `minsd`: which pair sets the step is data-dependent, so a compare-and-keep branch would
    /// be mispredicted about once per particle-step.
    #[inline(always)]
    fn cfl_pair(&mut self, pf: &PairFlux) {
        self.cfl_dt = fmin(pf.dt, self.cfl_dt);
    }

    /// Radial geometry, once all pairs are in: divide the area-weighted sums by the slot's
    /// centroid area A_i.
    #[inline(always)]
    fn finish_radial(&mut self, own: &SlotState) {
        let inv = 1.0 / own.area;
        self.divu *= inv;
        self.divpu *= inv;
        self.diss *= inv;
        self.bnd_divpu *= inv;
    }
}

/// Time-step limit found by a pass: the step, the criterion and the slot.
#[derive(Debug, Clone, Copy)]
struct Limit {
    dt: f64,
    limit: &'static str,
    slot: usize,
}

impl Limit {
    const NONE: Limit = Limit { dt: f64::INFINITY, limit: "cfl", slot: usize::MAX };
    /// The smaller of two limits in a total order: a number before NaN, then the smaller
    /// step, then the earlier slot. Commutative and associative, so the result does not
    /// depend on how the slots were split into blocks nor on the order blocks finish.
    #[inline]
    fn min(self, o: Limit) -> Limit {
        let first = match (self.dt.is_nan(), o.dt.is_nan()) {
            (false, true) => true,
            (true, false) => false,
            _ if self.dt != o.dt && !self.dt.is_nan() => self.dt < o.dt,
            _ => self.slot <= o.slot,
        };
        if first { self } else { o }
    }
}

/// What one block of a step writes besides its slots, alone on its cache lines (the
/// threads of a team would otherwise write to one line, which then moves between their cores
/// at every write; the leader reads it after the job).
#[derive(Debug, Clone)]
#[repr(align(128))]
struct BlockOut {
    /// Seconds of the block's load, neighbour and flux phases in the last step (not its
    /// waits at the barriers).
    cost: f64,
    /// The runs of consecutive slots with boundary fluxes (start, one past the end), in
    /// increasing order.
    runs: Vec<(usize, usize)>,
    /// The smallest left reach of the slots after each block (+∞ for the last), as this
    /// block computed it from the blocks' extents.
    carry_suf: Vec<f64>,
}

impl BlockOut {
    /// For a team of `threads`.
    fn new(threads: usize) -> Self {
        // Runs of boundary slots in a block: at a wall, at the frozen gas, rarely more.
        BlockOut { cost: 0.0, runs: Vec::with_capacity(8), carry_suf: Vec::with_capacity(threads) }
    }
}

/// What a block tells the others at the barriers of [`Work::evaluate`], in one cache line
/// with the count of the barriers it has passed ([`Team::barrier_on`]), so that the wait for
/// a block brings what it wrote before it arrived (one transfer between the cores instead of
/// two): its largest h and smallest left reach (f64 bits) after the load phase, its largest
/// neighbour count after the neighbour phase, its time-step limit after the fluxes.
#[derive(Debug)]
#[repr(align(128))]
struct Exchange {
    passed: AtomicUsize,
    h_max: AtomicU64,
    l_min: AtomicU64,
    need: AtomicUsize,
    /// Written by its block only, before it arrives at the update's barrier; read by the
    /// others after they have waited for it there.
    lim: UnsafeCell<Limit>,
}

// SAFETY: `lim` is written by one block and read by the others only across a barrier (see
// the field); the rest are atomics.
unsafe impl Sync for Exchange {}

impl Default for Exchange {
    fn default() -> Self {
        Exchange {
            passed: AtomicUsize::new(0),
            h_max: AtomicU64::new(0),
            l_min: AtomicU64::new(0),
            need: AtomicUsize::new(0),
            lim: UnsafeCell::new(Limit::NONE),
        }
    }
}

impl Clone for Exchange {
    /// Scratch: every evaluation writes the values before it reads them (a count left by an
    /// earlier job is older than any of the next job's, whatever the team).
    fn clone(&self) -> Self {
        Exchange::default()
    }
}

/// The pairs straddling one block edge, alone on its cache lines.
#[derive(Debug, Clone)]
#[repr(align(128))]
struct EdgeList(Vec<EdgePair>);

/// Scratch arrays of one step (not part of the simulation state). Reused between steps so
/// that a step allocates nothing once the buffers have grown.
#[derive(Debug, Clone, Default)]
pub(crate) struct Work {
    /// Per-slot state (ghosts, real particles, ghosts; sorted by x).
    pub st: Vec<SlotState>,
    /// Position, smoothing length, volume and ghost flag per slot.
    geo: Vec<Geo>,
    /// Offset of real particle 0 in the work arrays (number of left ghosts).
    pub offset: usize,
    /// Number of real particles.
    n_real: usize,
    /// Area of the right wall (radial geometry; pairs with its ghosts use it).
    right_wall_area: f64,
    /// The face pressure p* at the left and right wall of the last evaluation (the face
    /// form's Riemann solution between the particle next to the wall and its mirror); NaN
    /// where no wall face was computed (a free end, the pair form, a wall not reached yet).
    pub wall_p: [f64; 2],
    /// Suffix minima within each block of the left reach L_c = x_c − ½·SUPPORT·h_c
    /// (`min_{c ≥ s, c in the block of s} L_c`): no slot c ≥ s reaches left of it.
    l_suffix_min: Vec<f64>,
    /// What each block writes besides its slots.
    block_out: Vec<BlockOut>,
    /// What each block tells the others at the barriers of an evaluation.
    exchange: Vec<Exchange>,
    /// Per block k ≥ 1: the pairs straddling its left edge (a < `bounds[k]` <= b), in pair order.
    edges: Vec<EdgeList>,
    /// Block k of the step over the slots is `bounds[k]..bounds[k + 1]`.
    bounds: Vec<usize>,
    /// Block k's real particles, `particle_bounds[k]..particle_bounds[k + 1]`: those of its
    /// slots (see [`Work::particle_bounds`]).
    particle_bounds: Vec<usize>,
    /// Share of the slots per block, balanced on the measured cost of the phases (any
    /// split gives the same bits, so the balance may follow the timings).
    share: Vec<f64>,
    /// Entries per slot of `nb`.
    stride: usize,
    /// Right-neighbour count per slot.
    count: Vec<u32>,
    /// Right neighbours, `stride` entries per slot.
    nb: Vec<Neighbour>,
    /// Per-slot rates.
    pub rates: Vec<SlotRates>,
    /// Slots the per-slot tables have room for (see [`resize_within`]).
    room: usize,
    /// Scratch of the face form ([`face`]).
    face: face::FaceWork,
    /// Whether a step of the face form runs on the team or on the leader alone, by timing.
    pub(crate) par: ParChoice,
}

/// Ghost slots beyond today's that the tables keep room for.
const GHOST_MARGIN: usize = 16;

/// Pairs straddling a block edge that the edge table has room for from the start (a
/// handful in 1D: the pairs of the few slots within a support of the edge).
const EDGE_PAIRS_PER_EDGE: usize = 64;

/// `v.resize(len, fill)`, reserving room for `room` items whenever it must grow its buffer
/// (so that it grows once to the size the run can reach, not by doubling step after step).
fn resize_within<T: Clone>(v: &mut Vec<T>, len: usize, room: usize, fill: T) {
    if len > v.capacity() {
        v.reserve_exact(room.max(len) - v.len());
    }
    v.resize(len, fill);
}

/// Result of the rate evaluation of one step.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rates {
    /// Largest stable step and the criterion that set it.
    pub dt: f64,
    pub limit: &'static str,
    pub limit_slot: usize,
    /// Pairs whose p* was clipped in this evaluation.
    pub clipped: u64,
    /// Pairs whose reconstructed states were not physical and fell back to first order.
    pub fallbacks: u64,
}

const HALF_SUPPORT: f64 = 0.5 * SUPPORT;

/// Pressure, sound speed and ideal-gas γ (NaN if none) of a particle: ideal gas inline,
/// other equations of state through the trait.
#[inline]
fn eos_pc(eos: &Eos, rho: f64, eps: f64) -> (f64, f64, f64) {
    #[allow(unreachable_patterns)]
    match eos {
        Eos::Ideal(g) => (g.pressure(rho, eps), g.sound_speed_of_eps(eps), g.gamma),
        other => {
            let e = other.as_dyn();
            let p = e.pressure(rho, eps);
            (p, e.sound_speed(rho, eps, p.max(0.0)), e.ideal_gamma().unwrap_or(f64::NAN))
        }
    }
}

/// Whether slots a < b interact, and the distance: r < ½·SUPPORT·(h_a + h_b), not two ghosts.
#[inline(always)]
fn interacts(sa: &Geo, sb: &Geo) -> Option<f64> {
    let d = sb.x - sa.x;
    (d < HALF_SUPPORT * (sa.h + sb.h) && !(sa.ghost && sb.ghost)).then_some(d)
}

/// W' of pair (a, b) at distance d, always from the operands in this order.
#[inline(always)]
fn pair_dw(kernel: KernelKind, sa: &Geo, sb: &Geo, d: f64) -> f64 {
    kernel.dw_1d(d, 0.5 * (sa.h + sb.h))
}

/// Rounding allowance of the scan bounds at position x and smoothing length h: a scan stops
/// only when a bound is passed by more than this, so that a pair that [`interacts`] (which
/// compares the distance with the summed reach, rounded differently) is never cut off.
#[inline(always)]
fn slack(x: f64, h: f64) -> f64 {
    1e-13 * (x.abs() + h)
}

/// A floor of the left reach of the slots from `b` on, exact: no slot c ≥ b has
/// L_c = x_c − ½·SUPPORT·h_c below it (`lsuf[b]`, the suffix minimum within b's block `k`,
/// and `carry_suf[k]`, the minimum over the blocks after it).
#[inline(always)]
fn reach_floor(lsuf: &[f64], carry_suf: &[f64], b: usize, k: usize) -> f64 {
    fmin(lsuf[b], carry_suf[k])
}

/// The lowest slot j < `edge` that may interact with a slot ≥ `edge`, when no slot before
/// `edge` has a smoothing length above `h_left` and no slot from `edge` on reaches left of
/// `l_right` (pair (j, c) interacts iff L_c < x_j + ½·SUPPORT·h_j).
#[inline]
fn lowest_partner(st: &[Geo], edge: usize, l_right: f64, h_left: f64) -> usize {
    let mut j = edge;
    while j > 0 && st[j - 1].x + HALF_SUPPORT * h_left + slack(st[j - 1].x, h_left) >= l_right {
        j -= 1;
    }
    j
}

/// Solves the pairs of one flux pass (see [`PairSolver::solve`]).
struct PairSolver<'a, F> {
    st: &'a [SlotState],
    right_ghosts: usize,
    right_wall_area: f64,
    geometry: Geometry,
    solver: F,
}

impl<F: Fn(&SideState, &SideState) -> InterfaceFlux> PairSolver<'_, F> {
    /// The flux of pair (a, b) and whether p* was clipped; `None` if neither is active.
    #[inline(always)]
    fn solve<const RADIAL: bool>(&self, a: usize, e: &Neighbour) -> Option<(PairFlux, bool)> {
        let b = e.b as usize;
        let (sa, sb) = (&self.st[a], &self.st[b]);
        if !(sa.slot.is_active() || sb.slot.is_active()) {
            return None;
        }
        let mut f = (self.solver)(&sa.side, &sb.side);
        let clip = f.p < 0.0;
        // Clipped: p* = 0 and (pu)* = 0, as selects (with `if clip`, or with the same
        // comparison for p*, the compiler builds a vector mask through an integer register
        // on every pair). fmax(p, 0) turns a NaN p* into 0, but then u*_V or (pu)* is NaN too
        // (tests/riemann_properties.rs), so the update still stops on the state.
        f.pu = if f.p < 0.0 { 0.0 } else { f.pu };
        f.p = fmax(f.p, 0.0);
        let sig = fmax(sa.side.c, sb.side.c) - fmin(sb.side.u - sa.side.u, 0.0);
        // One division per pair, off the flux's dependency chain (see `SlotRates::cfl_pair`).
        let dt = 0.5 * (sa.h + sb.h) / sig;
        let k = 2.0 * e.dw;
        // Radial geometry: the pair's interface area A(|x_a + x_b|/2) (even in r, so a
        // ghost across the centre pairs with the even extension); a pair with a ghost of
        // the outer wall uses the wall's area, so that the pairs (i, ghost of k) and
        // (k, ghost of i) cancel and a wall at rest does no work.
        let area = if !RADIAL {
            1.0
        } else if b >= self.right_ghosts {
            self.right_wall_area
        } else {
            self.geometry.area(0.5 * (sa.x + sb.x))
        };
        Some((PairFlux { k, f, dt, area }, clip))
    }
}

/// One particle's values that a slot state is derived from.
#[derive(Clone, Copy)]
struct Source {
    rho: f64,
    u: f64,
    energy: f64,
    m: f64,
    x: f64,
    material: u16,
    /// Burn fraction F of a programmed burn (1: no burn, or burnt): p = F p_EOS, c = c_EOS
    /// ([`crate::simulation::ProgrammedBurn`]).
    burn: f64,
}

/// What the load phase of [`Work::evaluate`] derives a slot state from.
struct LoadCtx<'a> {
    rho: &'a [f64],
    u: &'a [SVector<f64, 1>],
    energy: &'a [f64],
    m: &'a [f64],
    x: &'a [SVector<f64, 1>],
    material: &'a [u16],
    materials: &'a [Material],
    geometry: Geometry,
    radial: bool,
    eta: f64,
    /// Velocity of the frame the slot states are expressed in (the pair form's wall frame,
    /// see [`wall_frame`]; 0: the lab frame).
    frame: f64,
    /// Burn fraction per particle while a programmed burn goes on (`None`: F = 1 for all).
    burn: Option<&'a [f64]>,
}

/// The frame of the pair form: the velocity V_w of a planar left wall that retreats from the
/// gas (V_w < 0) while the gas follows it, else 0 (the lab frame).
///
/// The pair form is not Galilean invariant: in flow at speed U its volume row gains U S_i
/// with S_i = Σ_j v_j k_ij, which vanishes only on a regular lattice. The mirror ghosts of a
/// wall are the exact mirror image of the gas only in the wall's frame, and next to a moving
/// wall S_i ≠ 0 (the particles keep their distance to the wall while the gas expands or is
/// compressed): in the lab frame, V S_i then drives the volumes of the gas along the wall
/// away from their spacing (a piston withdrawn at V = −1: the star density 57 % high at
/// order 1). So the pair form solves its pairs in the wall's frame: u' = u − V_w for every
/// slot (E' = ε + u'²/2; the ghosts u_g' = −u'). p* and the volume rate are taken there, and
/// as the solvers are Galilean covariant ((pu)*' = (pu)* − V_w p*), the energy rate and the
/// boundary work return to the lab frame exactly: ∇·(pu) = ∇·(pu)' + V_w ∇p.
///
/// Only a retreating wall takes its frame: in front of a piston driven into the gas the lab
/// frame was measured as accurate or more (order 1 at N = 400, V = 1: L1(ρ) 2.5e-3 in the
/// lab frame, 3.8e-3 in the wall's). Once the gas cannot follow the wall (the first particle
/// separates from its mirror into vacuum: u_0 − V_w ≥ 2c_0/(γ − 1); a non-ideal EOS has no γ
/// and keeps the lab frame) its ghost pairs carry p* = 0 and the lab frame returns: in the
/// wall's frame all the gas would stream at −V_w, and uniform flow
/// above Mach ≈ 2 is unstable in the pair form (docs/benchmarks/hard_cases.md). The right
/// wall, which the FMU moves, stays in the lab frame.
pub(crate) fn wall_frame(bnd: &Boundaries, geometry: Geometry, parts: &Particles<1>, materials: &[Material]) -> f64 {
    match bnd.left {
        End::Wall { velocity, .. } if velocity < 0.0 && !geometry.is_radial() && !parts.x.is_empty() => {
            let (rho, u, eps) = (parts.rho[0], parts.u[0][0], parts.eps(0));
            let (_, c, gamma) = eos_pc(&materials[parts.material[0] as usize].eos, rho, eps);
            if u - velocity < 2.0 * c / (gamma - 1.0) { velocity } else { 0.0 }
        }
        _ => 0.0,
    }
}

impl LoadCtx<'_> {
    /// The state of slot `o` from particle `i` (mirrored across a wall at x_w moving with
    /// u_w if `mirror` is `Some((x_w, u_w))`); whether its pressure had to be floored.
    #[inline(always)]
    fn derive(&self, o: &mut SlotState, i: usize, slot: Slot, mirror: Option<(f64, f64)>) -> bool {
        let src = Source {
            rho: self.rho[i],
            u: self.u[i][0],
            energy: self.energy[i],
            m: self.m[i],
            x: self.x[i][0],
            material: self.material[i],
            burn: self.burn.map_or(1.0, |b| b[i]),
        };
        self.derive_from(o, src, slot, mirror)
    }

    /// [`LoadCtx::derive`] from the particle's values.
    #[inline(always)]
    fn derive_from(&self, o: &mut SlotState, src: Source, slot: Slot, mirror: Option<(f64, f64)>) -> bool {
        let Source { rho, u, energy, m, x, material, burn } = src;
        let tau = 1.0 / rho;
        let eps = energy - 0.5 * u * u;
        let (u, energy, mirror) = if self.frame == 0.0 {
            (u, energy, mirror)
        } else {
            let u = u - self.frame;
            (u, eps + 0.5 * u * u, mirror.map(|(xw, uw)| (xw, uw - self.frame)))
        };
        let vol = m * tau;
        let v = self.geometry.thickness(vol, x);
        let area = if self.radial { vol / v } else { 1.0 };
        let (mut p, c, gamma) = eos_pc(&self.materials[material as usize].eos, rho, eps);
        let floored = p < 0.0;
        if floored {
            p = 0.0;
        }
        let (x, u, e_total) = match mirror {
            None => (x, u, energy),
            Some((xw, uw)) => {
                let ug = 2.0 * uw - u;
                (2.0 * xw - x, ug, eps + 0.5 * ug * ug)
            }
        };
        let mut side = SideState::new(rho, u, p, c, e_total, gamma);
        // A programmed burn's unburnt share: p = F p_EOS, while the sound speed and the shock
        // slope stay those of the full EOS (the unburnt explosive answers a compression with
        // the products' impedance, as the solid it is, instead of as a gas without pressure;
        // F = 1 leaves the bits alone).
        if burn < 1.0 {
            side.p *= burn;
        }
        *o = SlotState { side, x, v, area, h: self.eta * v, slot };
        floored
    }
}

/// A wall end of the slot range: its position and velocity (`None`: a free end).
type WallAt = Option<(f64, f64)>;

/// The load phase over slots `start..start + st.len()`: left-wall ghosts (mirrors of the
/// particles next to the wall, in increasing x), real particles, right-wall ghosts, each
/// range filled by its own loop. `(n_left, n, frozen_from)`: the left ghosts, the live
/// particles and the first frozen one; `walls`: the mirror (position, velocity) of each
/// end. Returns the number of pressures floored.
#[inline(always)]
fn load_range(
    ctx: &LoadCtx,
    start: usize,
    st: &mut [SlotState],
    (n_left, n, frozen_from): (usize, usize, usize),
    role: &[Role],
    (left, right): (WallAt, WallAt),
) -> u64 {
    let mut floors = 0;
    let end = start + st.len();
    let (r0, r1) = (n_left.clamp(start, end), (n_left + n).clamp(start, end));
    let (st_l, rest) = st.split_at_mut(r0 - start);
    let (st_r, st_g) = rest.split_at_mut(r1 - r0);
    for (o, s) in st_l.iter_mut().zip(start..) {
        let k = n_left - 1 - s;
        ctx.derive(o, k, Slot::Ghost(k as u32), left);
    }
    // (Empty, and in bounds, for a block of ghosts only.)
    let reals = (r0.saturating_sub(n_left)).min(n)..(r1.saturating_sub(n_left)).min(n);
    let fields = ctx.rho[reals.clone()]
        .iter()
        .zip(&ctx.u[reals.clone()])
        .zip(&ctx.energy[reals.clone()])
        .zip(&ctx.m[reals.clone()])
        .zip(&ctx.x[reals.clone()])
        .zip(&ctx.material[reals.clone()])
        .zip(&role[reals.clone()]);
    for ((o, i), ((((((&rho, u), &energy), &m), x), &material), &role)) in st_r.iter_mut().zip(reals).zip(fields) {
        let slot = match role {
            _ if i >= frozen_from => Slot::Frozen(i as u32),
            Role::Active => Slot::Active(i as u32),
            Role::Frozen => Slot::Frozen(i as u32),
        };
        let src = Source { rho, u: u[0], energy, m, x: x[0], material, burn: ctx.burn.map_or(1.0, |b| b[i]) };
        floors += ctx.derive_from(o, src, slot, None) as u64;
    }
    for (o, s) in st_g.iter_mut().zip(r1..) {
        let k = n - 1 - (s - n_left - n);
        ctx.derive(o, k, Slot::Ghost(k as u32), right);
    }
    floors
}

/// Blocks of a team job that found a neighbour list past the stride (tests).
#[cfg(test)]
pub(crate) static STRIDE_RETRIES: AtomicUsize = AtomicUsize::new(0);

/// What a step's [`Work::evaluate`] reads of the simulation.
#[derive(Clone, Copy)]
pub(crate) struct StepInput<'a> {
    pub materials: &'a [Material],
    pub bnd: &'a Boundaries,
    pub eta: f64,
    /// Largest smoothing length of the particles.
    pub h_max: f64,
    pub geometry: Geometry,
    /// Only the particles `0..live` are loaded (the rest are dormant, see
    /// [`crate::simulation::ActiveFront`]); those from `frozen_from` on are frozen slots.
    pub live: usize,
    pub frozen_from: usize,
    /// How the step goes on once the rates are known.
    pub advance: Advance,
    /// The burn fraction of every particle while a programmed burn goes on (`None`: none).
    pub burn: Option<&'a [f64]>,
}

/// The time step from the stable one, and the update's heating: what every block of the
/// job derives, the same way, from the rates of all blocks (and the simulation again after
/// the job, to report a step that stops).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Advance {
    /// Longest step wanted (the time left to the target).
    pub dt_cap: f64,
    /// A cap between one and two stable steps is reached in two equal halves.
    pub halve_if_close: bool,
    /// The stable step of the first step (a step 1e-9 times shorter stops the run), `None`
    /// at the first step.
    pub dt_first: Option<f64>,
    /// Heating of one material over the step (or part of it).
    pub heat: Option<Heat>,
}

/// A heat source over a step: `power` into the particles of `material` (whose active
/// particles weigh `mass`), on for the part of the step between `from` and `to` (times
/// relative to the step's start; 0 and ∞ for a source on over the whole step).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Heat {
    pub material: u16,
    pub power: f64,
    pub mass: f64,
    pub from: f64,
    pub to: f64,
}

impl Heat {
    /// Energy released in a step of length dt: power × |[0, dt] ∩ [from, to]|
    /// (= power × dt, bitwise, for a source on over the whole step).
    #[inline]
    pub(crate) fn energy(&self, dt: f64) -> f64 {
        self.power * fmax(dt.min(self.to) - fmax(self.from, 0.0), 0.0)
    }
}

impl Advance {
    /// The step to take for the stable step `dt_stable`, or `None` if the step stops (no
    /// valid stable step, or one below 1e-9 of the first).
    #[inline]
    pub(crate) fn dt(&self, dt_stable: f64) -> Option<f64> {
        if !(dt_stable > 0.0) || dt_stable.is_nan() {
            return None;
        }
        if let Some(first) = self.dt_first
            && dt_stable < 1e-9 * first
        {
            return None;
        }
        let mut dt = dt_stable.min(self.dt_cap);
        if self.halve_if_close && self.dt_cap > dt_stable && self.dt_cap < 2.0 * dt_stable {
            dt = 0.5 * self.dt_cap;
        }
        Some(dt)
    }

    /// The step's heating: the step's energy spread over the charge in proportion to mass.
    #[inline]
    pub(crate) fn heat_per_mass(&self, dt: f64) -> Option<(u16, f64)> {
        self.heat.map(|h| (h.material, h.energy(dt) / h.mass))
    }
}

/// What the update phase found: the first particle with a non-physical state, if any, and
/// the largest new smoothing length.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Updated {
    pub first_bad: Option<usize>,
    pub h_max: f64,
    /// Active particles updated (not frozen by the active front).
    pub computed: u64,
    /// Whether each block's particles are still in x order (the block edges and the first
    /// dormant particle are checked after the job).
    pub sorted: bool,
}

impl Updated {
    const NONE: Updated = Updated { first_bad: None, h_max: 0.0, computed: 0, sorted: true };
    fn join(a: Updated, b: Updated) -> Updated {
        // The first bad particle is the lowest index: the combination is commutative.
        let first_bad = match (a.first_bad, b.first_bad) {
            (Some(i), Some(j)) => Some(i.min(j)),
            (i, j) => i.or(j),
        };
        Updated { first_bad, h_max: a.h_max.max(b.h_max), computed: a.computed + b.computed, sorted: a.sorted && b.sorted }
    }
}

/// A block's ρ, u, E and x (the fields the update writes).
type BlockState<'a> = (&'a mut [f64], &'a mut [SVector<f64, 1>], &'a mut [f64], &'a mut [SVector<f64, 1>]);

/// The update of SY13 Eq. 11, row by row, for the active particles of one block (particles
/// `start..start + rho.len()`, `rates[i - start]` are particle i's rates), then x += Δt u for
/// every particle of the block. Each particle's update reads only its own data, so the
/// result does not depend on the blocks. `centred` (the face form, which then places the
/// particles between their faces) gets each particle's new volume and moved position, and
/// the largest h is left to the caller ([`face`] computes only the thicknesses that can
/// set it).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn update_block(
    start: usize,
    (rho, u, e, x): BlockState,
    (m, role, material): (&[f64], &[Role], &[u16]),
    rates: &[SlotRates],
    dt: f64,
    heat: Option<(u16, f64)>,
    eta: f64,
    geometry: Geometry,
    frozen_from: usize,
    mut centred: Option<&mut [(f64, f64)]>,
    frame: f64,
) -> Updated {
    let mut out = Updated::NONE;
    let own = start..start + rho.len();
    let fixed = m[own.clone()].iter().zip(&role[own.clone()]).zip(&material[own.clone()]).zip(rates);
    let state = rho.iter_mut().zip(u.iter_mut()).zip(e.iter_mut()).zip(x.iter_mut());
    for ((i, (((rho, u), e), x)), (((&m, &role), &mat), r)) in own.zip(state).zip(fixed) {
        let u = &mut u[0];
        let x = &mut x[0];
        let inv_rho0 = 1.0 / *rho;
        // The new volume m/ρ' = (m/ρ)(1 + Δt ∇·u) without a second division.
        let mut vol = m * inv_rho0;
        let active = role == Role::Active;
        if active {
            out.computed += (i < frozen_from) as u64;
            let expansion = 1.0 + dt * r.divu;
            *rho /= expansion;
            vol *= expansion;
            *u -= dt * r.gradp * inv_rho0;
            // Rates from the frame of velocity `frame` ([`wall_frame`]): back to the lab.
            let divpu = if frame == 0.0 { r.divpu } else { r.divpu + frame * r.gradp };
            *e -= dt * divpu * inv_rho0;
            if let Some((hm, de)) = heat
                && mat == hm
            {
                *e += de;
            }
        }
        // The face form moves an active particle with the mean velocity of its two faces
        // (then places it between them: `face::place_between_faces`, which only a free left
        // end leaves to this velocity); the pair form with the new u.
        *x += if centred.is_some() && active { dt * r.xvel } else { dt * *u };
        // 0·z is ±0 for a finite z and NaN otherwise: one test for all four values.
        let ok = *rho > 0.0 && 0.0 * *rho + 0.0 * *u + 0.0 * *e + 0.0 * *x == 0.0;
        if !ok && active && out.first_bad.is_none() {
            out.first_bad = Some(i);
        }
        match centred.as_deref_mut() {
            Some(moved) => moved[i - start] = (vol, *x),
            None => out.h_max = out.h_max.max(eta * geometry.thickness(vol, *x)),
        }
    }
    out.sorted = x.windows(2).all(|w| w[0][0] <= w[1][0]);
    out
}

/// Result of [`Work::evaluate`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Evaluated {
    /// The rates' time step and clipped pairs.
    pub rates: Rates,
    /// Particles whose pressure had to be floored.
    pub floors: u64,
    /// The step taken and what the update found; `None` if [`Advance::dt`] stopped the step
    /// (the particles are then as they were).
    pub updated: Option<(f64, Updated)>,
}

/// One block's part of an evaluation, combined over the blocks (commutative and associative).
#[derive(Clone, Copy)]
struct BlockEval {
    floors: u64,
    /// Largest neighbour count of a slot when it exceeded the table's stride (0: it fitted,
    /// the flux phase ran).
    retry: usize,
    lim: Limit,
    clipped: u64,
    /// The step and the update's findings (`None`: no update).
    updated: Option<(f64, Updated)>,
}

impl BlockEval {
    const NONE: BlockEval = BlockEval { floors: 0, retry: 0, lim: Limit::NONE, clipped: 0, updated: None };
    fn join(self, o: BlockEval) -> BlockEval {
        // Every block takes the same step (from the same minimum), or none does.
        let updated = match (self.updated, o.updated) {
            (Some((dt, a)), Some((_, b))) => Some((dt, Updated::join(a, b))),
            (a, b) => a.or(b),
        };
        BlockEval {
            floors: self.floors + o.floors,
            retry: self.retry.max(o.retry),
            lim: self.lim.min(o.lim),
            clipped: self.clipped + o.clipped,
            updated,
        }
    }
}

impl Work {
    /// Load the slot states, find the pairs and evaluate the pair fluxes and the rates: one
    /// job of the team, block k on thread k, with barriers between the phases (see the module
    /// docs). Returns the stable time step and the counts.
    ///
    /// Slots: left-wall ghosts, real particles, right-wall ghosts, all sorted by x. A right
    /// wall gets ghosts only when every particle is live.
    pub(crate) fn evaluate(&mut self, parts: &mut Particles<1>, inp: &StepInput, cfg: &SchemeConfig, team: &Team) -> Evaluated {
        self.wall_p = [f64::NAN; 2];
        if cfg.face_form() {
            return self.evaluate_face(parts, inp, cfg, team);
        }
        let radial = inp.geometry.is_radial();
        match cfg.solver {
            RiemannSolverKind::Llf if radial => self.evaluate_with::<_, true>(parts, inp, cfg, team, crate::riemann::llf::flux),
            RiemannSolverKind::Hll if radial => self.evaluate_with::<_, true>(parts, inp, cfg, team, crate::riemann::hll::flux),
            RiemannSolverKind::Exact if radial => self.evaluate_with::<_, true>(parts, inp, cfg, team, crate::riemann::exact::flux),
            RiemannSolverKind::Llf => self.evaluate_with::<_, false>(parts, inp, cfg, team, crate::riemann::llf::flux),
            RiemannSolverKind::Hll => self.evaluate_with::<_, false>(parts, inp, cfg, team, crate::riemann::hll::flux),
            RiemannSolverKind::Exact => self.evaluate_with::<_, false>(parts, inp, cfg, team, crate::riemann::exact::flux),
            RiemannSolverKind::Hllc if radial => self.evaluate_with::<_, true>(parts, inp, cfg, team, crate::riemann::hllc::flux),
            RiemannSolverKind::Hllc => self.evaluate_with::<_, false>(parts, inp, cfg, team, crate::riemann::hllc::flux),
        }
    }

    /// The slots of a step and the block tables: ghosts next to the walls, the table sizes,
    /// the partition into blocks. Returns the number of left ghosts.
    fn lay_out(&mut self, parts: &Particles<1>, inp: &StepInput, team: &Team) -> usize {
        let StepInput { bnd, eta, h_max, geometry, live, .. } = *inp;
        let n = live;
        let thickness = |k: usize| geometry.thickness(parts.m[k] / parts.rho[k], parts.x[k][0]);
        let near = |k: usize, dist: f64| dist < eta * thickness(k) + h_max;
        let mut n_left = 0;
        if let End::Wall { position: xw, .. } = bnd.left {
            while n_left < n && near(n_left, parts.x[n_left][0] - xw) {
                n_left += 1;
            }
        }
        let mut k_start = n;
        if let End::Wall { position: xw, .. } = bnd.right
            && live == parts.len()
        {
            while k_start > 0 && near(k_start - 1, xw - parts.x[k_start - 1][0]) {
                k_start -= 1;
            }
        }
        let total = n_left + n + (n - k_start);
        // Room for every particle with today's ghosts and a margin (more ghosts when gas
        // piles up at a wall): an active front that wakes the dormant particles then grows
        // the tables without reallocating.
        let all = total + (parts.len() - live);
        self.room = self.room.max(all + all / 8 + GHOST_MARGIN);
        let room = self.room;
        resize_within(&mut self.st, total, room, SlotState::default());
        resize_within(&mut self.geo, total, room, Geo::default());
        resize_within(&mut self.l_suffix_min, total, room, 0.0);
        resize_within(&mut self.count, total, room, 0);
        resize_within(&mut self.rates, total, room, SlotRates::ZERO);
        self.offset = n_left;
        self.n_real = n;
        self.right_wall_area = match bnd.right {
            End::Wall { position, .. } => geometry.area(position),
            End::Free => f64::NAN,
        };
        // The block tables, once, for as many blocks as the team can run (a run that grows
        // past `PAR_MIN` slots goes from one block to several): they keep an entry per such
        // block, and only the first `blocks` are this step's.
        if self.block_out.len() < team.threads() {
            let t = team.threads();
            self.block_out.resize_with(t, || BlockOut::new(t));
            self.exchange.resize_with(t, Exchange::default);
            self.edges.resize_with(t, || EdgeList(Vec::with_capacity(EDGE_PAIRS_PER_EDGE)));
            for v in [&mut self.bounds, &mut self.particle_bounds] {
                v.reserve_exact((t + 1).saturating_sub(v.len()));
            }
            self.share.reserve_exact(t.saturating_sub(self.share.len()));
        }
        let blocks = team.blocks(total);
        self.partition(total, blocks);
        if self.stride == 0 {
            self.stride = 4;
        }
        n_left
    }

    #[inline(always)]
    fn evaluate_with<F, const RADIAL: bool>(
        &mut self,
        parts: &mut Particles<1>,
        inp: &StepInput,
        cfg: &SchemeConfig,
        team: &Team,
        solver: F,
    ) -> Evaluated
    where
        F: Fn(&SideState, &SideState) -> InterfaceFlux + Sync,
    {
        let n_left = self.lay_out(parts, inp, team);
        let StepInput { materials, bnd, eta, geometry, live, frozen_from, advance, burn, .. } = *inp;
        let n = live;
        let radial = geometry.is_radial();
        let frame = wall_frame(bnd, geometry, parts, materials);
        // The particles: read by the load phase, the live ones written by the update phase
        // (after barriers), each block its own.
        let Particles { x, u, m, rho, energy, material, role } = parts;
        let (m, material, role) = (&m[..], &material[..], &role[..]);
        let wall = |e: End| match e {
            End::Wall { position, velocity } => Some((position, velocity)),
            End::Free => None,
        };
        let (left, right) = (wall(bnd.left), wall(bnd.right));
        let total = self.st.len();
        let kernel = cfg.kernel;
        debug_assert_eq!(cfg.mode, Mode::Paper, "the pair form runs in mode paper only");
        let (offset, right_ghosts, right_wall_area) = (self.offset, self.offset + self.n_real, self.right_wall_area);

        // Load phase, one block: left-wall ghosts (mirrors of the particles next to the wall,
        // in increasing x), real particles, right-wall ghosts; then the block's suffix minima
        // of the left reach, its largest h and its smallest left reach.
        let fill = |ctx: &LoadCtx, start: usize, st: &mut [SlotState], geo: &mut [Geo], lsuf: &mut [f64]| -> (u64, (f64, f64)) {
            let floors = load_range(ctx, start, st, (n_left, n, frozen_from), role, (left, right));
            for (g, o) in geo.iter_mut().zip(st.iter()) {
                *g = Geo::of(o);
            }
            let (mut hmax, mut lmin) = (0.0f64, f64::INFINITY);
            for (o, g) in lsuf.iter_mut().zip(geo.iter()).rev() {
                hmax = fmax(g.h, hmax);
                lmin = fmin(g.x - HALF_SUPPORT * g.h, lmin);
                *o = lmin;
            }
            (floors, (hmax, lmin))
        };

        let mut floors = 0u64;
        let mut load = true;
        loop {
            let stride = self.stride;
            resize_within(&mut self.nb, total * stride, self.room * stride, Neighbour::default());
            let blocks = self.bounds.len() - 1;
            let bounds = &self.bounds;
            let st_b = Blocks::split(&mut self.st, bounds, 1);
            let geo_b = Blocks::split(&mut self.geo, bounds, 1);
            let lsuf_b = Blocks::split(&mut self.l_suffix_min, bounds, 1);
            let count_b = Blocks::split(&mut self.count, bounds, 1);
            let nb_b = Blocks::split(&mut self.nb, bounds, stride);
            let rates_b = Blocks::split(&mut self.rates, bounds, 1);
            let out_b = Blocks::new(&mut self.block_out, 1);
            let edges_b = Blocks::new(&mut self.edges, 1);
            let exchange = &self.exchange;
            let pb = &self.particle_bounds;
            let (x_b, u_b, rho_b, e_b) = (
                Blocks::split(&mut x[..n], pb, 1),
                Blocks::split(&mut u[..n], pb, 1),
                Blocks::split(&mut rho[..n], pb, 1),
                Blocks::split(&mut energy[..n], pb, 1),
            );

            // Neighbour phase, one block: owners start..start + count.len(). No slot from b on
            // reaches left of `l_from(b)` (exact inside the block, a lower bound past it). These
            // bound the scans only: the pairs themselves are decided by `interacts`.
            let neighbours =
                |blk: usize, start: usize, count: &mut [u32], nbs: &mut [Neighbour], st: &[Geo], lsuf: &[f64], csuf: &[f64]| -> usize {
                    let end = start + count.len();
                    let own = csuf[blk];
                    // `reach_floor` of b with the carry of the block b is in: this block's (hoisted)
                    // or, past it, the next ones' (a scan from near the edge stops there too,
                    // instead of running to the end).
                    let l_from = |b: usize| {
                        if b < end { fmin(lsuf[b], own) } else { reach_floor(lsuf, csuf, b, bounds.partition_point(|&e| e <= b) - 1) }
                    };
                    let mut need = 0usize;
                    for (k, nb) in nbs.chunks_exact_mut(stride).enumerate() {
                        let a = start + k;
                        let sa = &st[a];
                        let mut cnt = 0usize;
                        // Right partners b > a: L_b < R_a = x_a + ½·SUPPORT·h_a.
                        let r_a = sa.x + HALF_SUPPORT * sa.h + slack(sa.x, sa.h);
                        for (b, sb) in st.iter().enumerate().skip(a + 1) {
                            if l_from(b) > r_a {
                                break;
                            }
                            if let Some(d) = interacts(sa, sb) {
                                let dw = pair_dw(kernel, sa, sb, d);
                                if cnt < stride {
                                    nb[cnt] = Neighbour { b: b as u32, dw };
                                }
                                cnt += 1;
                            }
                        }
                        need = need.max(cnt);
                        count[k] = cnt.min(stride) as u32;
                    }
                    need
                };

            // The blocks' costs (for the balance; not timed with one block).
            let now = || (blocks > 1 || cfg!(feature = "team-stats")).then(std::time::Instant::now);
            let span = |a: Option<std::time::Instant>, b: Option<std::time::Instant>| match (a, b) {
                (Some(a), Some(b)) => (b - a).as_secs_f64(),
                _ => 0.0,
            };
            // The job: block k of every phase on thread k.
            let job = |k: usize| -> BlockEval {
                let (start, end) = (bounds[k], bounds[k + 1]);
                let t0 = now();
                let mut r = BlockEval::NONE;
                // SAFETY (every `get` and `view` below): `run_reduce` takes every block index
                // once, so block k's `get(k)` are exclusive; a phase's `get` references are
                // used only inside the phase, and the `view`s (the whole table, shared) only
                // in later phases, after a barrier.
                let o = unsafe { &mut out_b.get(k)[0] };
                if load {
                    // Every particle up to `live` (a ghost's source may be in another block).
                    let (rho, u, energy, x) = unsafe { (rho_b.view(), u_b.view(), e_b.view(), x_b.view()) };
                    let ctx = LoadCtx { rho, u, energy, m, x, material, materials, geometry, radial, eta, frame, burn };
                    let (f, (h, l)) = unsafe { fill(&ctx, start, st_b.get(k), geo_b.get(k), lsuf_b.get(k)) };
                    r.floors = f;
                    exchange[k].h_max.store(h.to_bits(), Relaxed);
                    exchange[k].l_min.store(l.to_bits(), Relaxed);
                }
                let t1 = now();
                // (The counts sit in each block's exchange line: the wait brings the values.)
                let counts = |j: usize| &exchange[j].passed;
                team.barrier_on(k, blocks, counts);
                // Carries: the largest h before this block and the smallest left reach after
                // each block.
                let t2 = now();
                let ext = |j: usize| (f64::from_bits(exchange[j].h_max.load(Relaxed)), f64::from_bits(exchange[j].l_min.load(Relaxed)));
                let cpre = (0..k).map(|j| ext(j).0).fold(0.0, f64::max);
                o.carry_suf.clear();
                o.carry_suf.resize(blocks, f64::INFINITY);
                for j in (0..blocks.saturating_sub(1)).rev() {
                    o.carry_suf[j] = o.carry_suf[j + 1].min(ext(j + 1).1);
                }
                let (geo, lsuf, st) = unsafe { (geo_b.view(), lsuf_b.view(), st_b.view()) };
                let need = unsafe { neighbours(k, start, count_b.get(k), nb_b.get(k), geo, lsuf, &o.carry_suf) };
                exchange[k].need.store(need, Relaxed);
                let t3 = now();
                team.barrier_on(k, blocks, counts);
                let t4 = now();
                let need = (0..blocks).map(|j| exchange[j].need.load(Relaxed)).max().unwrap_or(0);
                if need > stride {
                    #[cfg(test)]
                    if blocks > 1 {
                        STRIDE_RETRIES.fetch_add(1, Relaxed);
                    }
                    r.retry = need;
                    o.cost = span(t0, t1) + span(t2, t3);
                    return r;
                }
                let (count, nb) = unsafe { (count_b.view(), nb_b.view()) };
                let solve = PairSolver { st, right_ghosts, right_wall_area, geometry, solver: &solver };
                let solve = |a: usize, e: &Neighbour| solve.solve::<RADIAL>(a, e);
                // Pairs straddling this block's left edge, solved once here, in pair order.
                let mut edge = if k > 0 { Some(unsafe { &mut edges_b.get(k)[0].0 }) } else { None };
                if let Some(edge) = edge.as_mut() {
                    edge.clear();
                }
                // (No pair straddles an edge at the end of the slots: an empty last block.)
                if let Some(edge) = edge
                    && start < total
                {
                    let l_right = reach_floor(lsuf, &o.carry_suf, start, k);
                    let lo = lowest_partner(geo, start, l_right, cpre).max(bounds[k - 1]);
                    for a in lo..start {
                        for e in &nb[a * stride..a * stride + count[a] as usize] {
                            if e.b as usize >= start
                                && let Some((pf, clip)) = solve(a, e)
                            {
                                r.clipped += clip as u64;
                                edge.push(EdgePair { a: a as u32, b: e.b, pf });
                            }
                        }
                    }
                }
                let t5 = now();
                // The edge lists are ready: a block waits for another's list only where it
                // reads it (the seeds from the lists before its own, at the start; the next
                // edge's at its last slots, long after that block wrote it).
                let ticket = team.arrive(k, blocks);
                let t6 = now();
                let out = unsafe { rates_b.get(k) };
                out.fill(SlotRates::ZERO);
                // Seeds: straddling pairs into this block's slots (from the edges before it,
                // in pair order).
                for j in 1..=k {
                    if j < k {
                        team.wait_for(j, ticket);
                    }
                    let list = unsafe { &edges_b.block(j)[0].0 };
                    for ep in list.iter().filter(|ep| (start..end).contains(&(ep.b as usize))) {
                        let b = ep.b as usize;
                        if st[b].slot.is_active() {
                            out[b - start].add_as_right::<RADIAL, true>(&st[ep.a as usize], &ep.pf);
                        }
                    }
                }
                // The straddling pairs of this block's owners: those of the next edge (a
                // partner past the block's end means that there is a next block).
                let mut next_edge: Option<&[EdgePair]> = None;
                let mut cursor = 0;
                let mut lim = Limit::NONE;
                o.runs.clear();
                for a in start..end {
                    let sa = &st[a];
                    let act_a = sa.slot.is_active();
                    for e in &nb[a * stride..a * stride + count[a] as usize] {
                        let b = e.b as usize;
                        let sb = &st[b];
                        if b < end {
                            let Some((pf, clip)) = solve(a, e) else { continue };
                            r.clipped += clip as u64;
                            let act_b = sb.slot.is_active();
                            if act_a && act_b {
                                out[a - start].add_as_left::<RADIAL, false>(sb, &pf);
                                out[b - start].add_as_right::<RADIAL, false>(sa, &pf);
                            } else if act_a {
                                out[a - start].add_as_left::<RADIAL, true>(sb, &pf);
                            } else if act_b {
                                out[b - start].add_as_right::<RADIAL, true>(sa, &pf);
                            }
                        } else {
                            let edge = *next_edge.get_or_insert_with(|| {
                                team.wait_for(k + 1, ticket);
                                unsafe { &edges_b.block(k + 1)[0].0 }
                            });
                            if cursor < edge.len() && edge[cursor].a as usize == a && edge[cursor].b == e.b {
                                if act_a {
                                    out[a - start].add_as_left::<RADIAL, true>(sb, &edge[cursor].pf);
                                }
                                cursor += 1;
                            }
                        }
                    }
                    // Slot a has all its contributions now: its time-step limits.
                    if act_a {
                        if RADIAL {
                            out[a - start].finish_radial(sa);
                        }
                        let r = &out[a - start];
                        lim = lim.min(slot_limit(cfg, sa, r, a));
                        if r.bnd_gradp != 0.0 || r.bnd_divpu != 0.0 {
                            match o.runs.last_mut() {
                                Some(run) if run.1 == a => run.1 = a + 1,
                                _ => o.runs.push((a, a + 1)),
                            }
                        }
                    }
                }
                r.lim = lim;
                let t7 = now();
                o.cost = span(t0, t1) + span(t2, t3) + span(t4, t5) + span(t6, t7);
                // Update phase: the step from the minimum over all blocks (the same in each),
                // then this block's particles (those of its slots).
                // SAFETY: block k's own cell, read by the others after the barrier.
                unsafe { *exchange[k].lim.get() = lim };
                team.barrier_on(k, blocks, counts);
                #[cfg(feature = "team-stats")]
                let t8 = now();
                let step = (0..blocks).map(|j| unsafe { *exchange[j].lim.get() }).fold(Limit::NONE, Limit::min);
                let Some(dt) = advance.dt(step.dt) else { return r };
                let (p0, p1) = (pb[k], pb[k + 1]);
                let mut upd = Updated::NONE;
                if p0 < p1 {
                    let (rho, u, e, x) = unsafe { (rho_b.get(k), u_b.get(k), e_b.get(k), x_b.get(k)) };
                    // The boundary fluxes of the step for the ledger, with the volumes before
                    // the update: dt·V·(∇p)_bnd and dt·V·(∇·pu)_bnd, in place of the rates.
                    for &(a0, a1) in &o.runs {
                        for a in a0..a1 {
                            let i = a - offset;
                            let v = m[i] / rho[i - p0];
                            let rr = &mut out[a - start];
                            if frame != 0.0 {
                                rr.bnd_divpu += frame * rr.bnd_gradp;
                            }
                            rr.bnd_gradp *= dt * v;
                            rr.bnd_divpu *= dt * v;
                        }
                    }
                    let rates = &out[offset + p0 - start..offset + p1 - start];
                    upd = update_block(
                        p0,
                        (rho, u, e, x),
                        (m, role, material),
                        rates,
                        dt,
                        advance.heat_per_mass(dt),
                        eta,
                        geometry,
                        frozen_from,
                        None,
                        frame,
                    );
                }
                r.updated = Some((dt, upd));
                #[cfg(feature = "team-stats")]
                stats::phases(k == 0, [span(t0, t1), span(t2, t3), span(t4, t5), span(t6, t7), span(t8, now())]);
                r
            };
            let r = if blocks <= 1 {
                stats::solo(|| job(0))
            } else {
                let r = team.run_reduce(blocks, BlockEval::NONE, job, BlockEval::join);
                if r.retry == 0 {
                    self.rebalance();
                }
                r
            };
            floors += r.floors;
            if r.retry > 0 {
                self.stride = r.retry.next_power_of_two();
                load = false;
                continue;
            }
            let limit_slot = if r.lim.slot == usize::MAX { self.offset } else { r.lim.slot };
            let rates = Rates { dt: r.lim.dt, limit: r.lim.limit, limit_slot, clipped: r.clipped, fallbacks: 0 };
            return Evaluated { rates, floors, updated: r.updated };
        }
    }
}

impl Work {
    /// Force the block shares of the next step (tests: any split must give the same bits).
    #[cfg(test)]
    pub(crate) fn set_shares(&mut self, s: &[f64]) {
        self.share = s.to_vec();
    }

    /// Split `total` slots into `blocks` blocks by the current shares, and the real particles
    /// with them (`particle_bounds`, after `offset` and `n_real` are set).
    fn partition(&mut self, total: usize, blocks: usize) {
        if self.share.len() != blocks {
            self.share.clear();
            self.share.resize(blocks, 1.0 / blocks as f64);
        }
        self.bounds.clear();
        self.bounds.push(0);
        let mut acc = 0.0;
        for s in &self.share[..blocks - 1] {
            acc += s;
            let prev = *self.bounds.last().unwrap_or(&0);
            self.bounds.push(((acc * total as f64).round() as usize).clamp(prev, total));
        }
        self.bounds.push(total);
        let (off, n) = (self.offset, self.n_real);
        self.particle_bounds.clear();
        self.particle_bounds.extend(self.bounds.iter().map(|&b| b.saturating_sub(off).min(n)));
    }

    /// Move the shares towards equal block times: block k's cost per slot d_k = t_k/n_k
    /// asks for shares ∝ 1/d_k; a step moves a fifth of the way (the timings are noisy), and
    /// no block falls below a quarter of an equal share.
    fn rebalance(&mut self) {
        let blocks = self.share.len();
        // Diagnostics (team-stats): TEAMSTATS_SHARES=0.97,0.03 holds the shares of a
        // two-block team fixed (any split gives the same bits), to see what a phase costs a
        // block beyond its share of the slots.
        #[cfg(feature = "team-stats")]
        if let Some(fixed) = stats::fixed_shares()
            && fixed.len() == blocks
        {
            self.share.copy_from_slice(fixed);
            return;
        }
        let (bounds, out) = (&self.bounds, &self.block_out);
        let speed = |k: usize| (bounds[k + 1] - bounds[k]).max(1) as f64 / out[k].cost;
        if (0..blocks).any(|k| !(speed(k) > 0.0 && speed(k).is_finite())) {
            return;
        }
        let speed_sum: f64 = (0..blocks).map(speed).sum();
        let floor = 0.25 / blocks as f64;
        let mut sum = 0.0;
        for (k, s) in self.share.iter_mut().enumerate() {
            *s = (0.8 * *s + 0.2 * speed(k) / speed_sum).max(floor);
            sum += *s;
        }
        self.share.iter_mut().for_each(|s| *s /= sum);
    }

    /// The real particles of each block of slots of this step, as bounds (0 first, the
    /// particle count last): the update runs on these blocks, so that each thread updates the
    /// particles whose slots it loaded and whose rates it summed, and loads them again at the
    /// next step (the data stays in that core's cache instead of crossing to the other core
    /// at a shifted edge).
    pub(crate) fn particle_bounds(&self) -> &[usize] {
        &self.particle_bounds
    }

    /// The real particles with boundary fluxes (a partner that is a ghost or frozen), as
    /// ranges of particle indices in increasing order: every other particle has
    /// `bnd_gradp == bnd_divpu == 0`.
    pub(crate) fn boundary_ranges(&self) -> impl Iterator<Item = std::ops::Range<usize>> + '_ {
        self.block_out[..self.bounds.len() - 1].iter().flat_map(|o| &o.runs).map(|r| r.0 - self.offset..r.1 - self.offset)
    }
}

/// The time-step limit of active slot `i`: CFL of its pairs, acoustic CFL on its own h (an
/// isolated particle), volume change and dissipation positivity, in this order (the first
/// wins a tie). The candidates are compared as ratios num/den (den > 0) by cross products
/// and only the smallest is divided out (the pairs' CFL step is already a quotient).
#[inline(always)]
fn slot_limit(cfg: &SchemeConfig, si: &SlotState, r: &SlotRates, i: usize) -> Limit {
    let (mut num, mut den, mut limit) = (cfg.cfl * r.cfl_dt, 1.0, "cfl");
    let mut take = |n: f64, d: f64, name: &'static str| {
        if d > 0.0 && n * den < num * d {
            (num, den, limit) = (n, d, name);
        }
    };
    take(cfg.cfl * si.h, si.side.c, "cfl");
    take(cfg.volume_limit, r.divu.abs(), "volume");
    take(si.side.rho, r.diss, "dissipation");
    Limit { dt: num / den, limit, slot: i }
}
