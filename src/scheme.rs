//! The pair loop: pairwise Riemann problems and the SPH divergences (1D).
//!
//! For every interacting pair (j left, i right, e_ij = +1 along x, r = x_i − x_j < 2 h_ij,
//! h_ij = ½(h_i + h_j)) the Riemann problem (ρ_j, u_j, p_j) | (ρ_i, u_i, p_i) gives the
//! interface flux (u*, p*, (pu)*) (see [`crate::riemann`]). With the weight
//!
//! ```text
//!   k_ij = 2 W'(r, h_ij)              (paper mode)
//!   k_ij = (B_i + B_j) W'(r, h_ij)    (corrected mode),   B_i = 1 / Σ_j v_j r_ij |W'_ij|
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
//! conserved to round-off (METHOD.md §1.3). A negative p* is clipped to 0 together with (pu)*
//! (METHOD.md §4.4), symmetrically, and counted.
//!
//! Pair fluxes are computed in parallel (rayon) into a per-pair buffer; the accumulation runs
//! in pair order on one thread, so the result is bitwise independent of the thread count.
//!
//! The time step is the minimum of (METHOD.md §1.9)
//! * the acoustic CFL limit  CFL · h_ij / (max(c_i, c_j) − min(0, u_i − u_j)) over pairs;
//! * the volume limit        volume_limit / |(∇·u)_i|;
//! * the dissipation limit   ρ_i / Σ_j v_j |k_ij| w_LR,ij (positivity of the dissipative part).

use crate::boundary::{Boundaries, End};
use crate::config::{Mode, SchemeConfig};
use crate::eos::Material;
use crate::kernel::SUPPORT;
use crate::particles::{Particles, Role};
use crate::riemann::{InterfaceFlux, SideState};
use rayon::prelude::*;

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
}

/// Flux and weight of one pair.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct PairFlux {
    /// Gradient weight k_ij (negative).
    pub k: f64,
    /// Interface flux (already clipped).
    pub f: InterfaceFlux,
    /// CFL time step of the pair, h_ij / signal speed.
    pub dt_cfl: f64,
    /// Whether p* was clipped.
    pub clipped: bool,
}

/// Scratch arrays of one step (not part of the simulation state). Reused between steps so
/// that a step allocates nothing once the buffers have grown.
#[derive(Debug, Clone, Default)]
pub(crate) struct Work {
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub rho: Vec<f64>,
    pub e_total: Vec<f64>,
    pub p: Vec<f64>,
    pub c: Vec<f64>,
    pub gamma: Vec<f64>,
    pub v: Vec<f64>,
    pub h: Vec<f64>,
    pub b: Vec<f64>,
    pub slot: Vec<Slot>,
    /// Offset of real particle 0 in the work arrays (number of left ghosts).
    pub offset: usize,
    h_suffix_max: Vec<f64>,
    pub pairs: Vec<(u32, u32)>,
    pub flux: Vec<PairFlux>,
    pub divu: Vec<f64>,
    pub gradp: Vec<f64>,
    pub divpu: Vec<f64>,
    pub diss: Vec<f64>,
    pub bnd_gradp: Vec<f64>,
    pub bnd_divpu: Vec<f64>,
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
}

const PAR_MIN: usize = 2048;

impl Work {
    fn clear(&mut self) {
        self.x.clear();
        self.u.clear();
        self.rho.clear();
        self.e_total.clear();
        self.p.clear();
        self.c.clear();
        self.gamma.clear();
        self.v.clear();
        self.h.clear();
        self.slot.clear();
    }

    #[allow(clippy::too_many_arguments)]
    fn push(&mut self, x: f64, u: f64, rho: f64, e_total: f64, p: f64, c: f64, gamma: f64, v: f64, h: f64, slot: Slot) {
        self.x.push(x);
        self.u.push(u);
        self.rho.push(rho);
        self.e_total.push(e_total);
        self.p.push(p);
        self.c.push(c);
        self.gamma.push(gamma);
        self.v.push(v);
        self.h.push(h);
        self.slot.push(slot);
    }

    /// Fill the work arrays: left ghosts, real particles, right ghosts, all sorted by x.
    /// Returns the number of particles whose pressure had to be floored.
    pub(crate) fn load(&mut self, parts: &Particles<1>, materials: &[Material], bnd: &Boundaries, eta: f64) -> u64 {
        self.clear();
        let n = parts.len();
        let mut floors = 0u64;
        // Per-particle EOS pass (done once per particle, not per pair).
        let mut hmax = 0.0f64;
        let derived = |i: usize, floors: &mut u64| {
            let eos = materials[parts.material[i] as usize].eos.as_dyn();
            let rho = parts.rho[i];
            let eps = parts.eps(i);
            let mut p = eos.pressure(rho, eps);
            if p < 0.0 {
                p = 0.0;
                *floors += 1;
            }
            let c = eos.sound_speed(rho, eps, p);
            let gamma = eos.ideal_gamma().unwrap_or(f64::NAN);
            let v = parts.m[i] / rho;
            (eps, p, c, gamma, v, eta * v)
        };
        for i in 0..n {
            hmax = hmax.max(eta * parts.m[i] / parts.rho[i]);
        }
        // Left wall ghosts (mirror of the first particles, in increasing x).
        if let End::Wall { position: xw, velocity: uw } = bnd.left {
            let mut k_end = 0;
            while k_end < n && parts.x[k_end][0] - xw < eta * parts.m[k_end] / parts.rho[k_end] + hmax {
                k_end += 1;
            }
            for k in (0..k_end).rev() {
                let (eps, p, c, gamma, v, h) = derived(k, &mut 0);
                let ug = 2.0 * uw - parts.u[k][0];
                self.push(2.0 * xw - parts.x[k][0], ug, parts.rho[k], eps + 0.5 * ug * ug, p, c, gamma, v, h, Slot::Ghost(k as u32));
            }
        }
        self.offset = self.x.len();
        for i in 0..n {
            let (_eps, p, c, gamma, v, h) = derived(i, &mut floors);
            let slot = match parts.role[i] {
                Role::Active => Slot::Active(i as u32),
                Role::Frozen => Slot::Frozen(i as u32),
            };
            self.push(parts.x[i][0], parts.u[i][0], parts.rho[i], parts.energy[i], p, c, gamma, v, h, slot);
        }
        if let End::Wall { position: xw, velocity: uw } = bnd.right {
            let mut k_start = n;
            while k_start > 0 && xw - parts.x[k_start - 1][0] < eta * parts.m[k_start - 1] / parts.rho[k_start - 1] + hmax {
                k_start -= 1;
            }
            for k in (k_start..n).rev() {
                let (eps, p, c, gamma, v, h) = derived(k, &mut 0);
                let ug = 2.0 * uw - parts.u[k][0];
                self.push(2.0 * xw - parts.x[k][0], ug, parts.rho[k], eps + 0.5 * ug * ug, p, c, gamma, v, h, Slot::Ghost(k as u32));
            }
        }
        floors
    }

    /// Build the list of interacting pairs (a < b in x order, r < SUPPORT · h_ab), skipping
    /// pairs of two ghosts. Uses the sorted order: the scan from a stops once
    /// x_b − x_a ≥ h_a + max_{c ≥ b} h_c, after which no pair can interact.
    pub(crate) fn find_pairs(&mut self) {
        let n = self.x.len();
        self.h_suffix_max.clear();
        self.h_suffix_max.resize(n, 0.0);
        let mut m = 0.0f64;
        for a in (0..n).rev() {
            m = m.max(self.h[a]);
            self.h_suffix_max[a] = m;
        }
        self.pairs.clear();
        let half_support = 0.5 * SUPPORT;
        for a in 0..n {
            let xa = self.x[a];
            let ha = self.h[a];
            let ga = self.slot[a].is_ghost();
            for b in a + 1..n {
                let d = self.x[b] - xa;
                if d >= half_support * (ha + self.h_suffix_max[b]) {
                    break;
                }
                if d < half_support * (ha + self.h[b]) && !(ga && self.slot[b].is_ghost()) {
                    self.pairs.push((a as u32, b as u32));
                }
            }
        }
    }

    /// Evaluate B_i, the pair fluxes and the rates; returns the stable time step.
    pub(crate) fn rates(&mut self, cfg: &SchemeConfig) -> Rates {
        let n = self.x.len();
        let kernel = cfg.kernel;
        // Renormalisation factors.
        self.b.clear();
        match cfg.mode {
            Mode::Paper => self.b.resize(n, 1.0),
            Mode::Corrected => {
                self.b.resize(n, 0.0);
                for &(a, b) in &self.pairs {
                    let (a, b) = (a as usize, b as usize);
                    let r = self.x[b] - self.x[a];
                    let g = -kernel.dw(r, 0.5 * (self.h[a] + self.h[b]), 1) * r;
                    self.b[a] += self.v[b] * g;
                    self.b[b] += self.v[a] * g;
                }
                for a in 0..n {
                    // A particle without neighbours has no gradient to renormalise.
                    self.b[a] = if self.b[a] > 0.0 { 1.0 / self.b[a] } else { 1.0 };
                }
                // A ghost's moment is that of its source (exact mirror).
                for a in 0..n {
                    if let Slot::Ghost(k) = self.slot[a] {
                        self.b[a] = self.b[self.offset + k as usize];
                    }
                }
            }
        }
        // Pair fluxes, in parallel, one result per pair.
        let npairs = self.pairs.len();
        let mut out = std::mem::take(&mut self.flux);
        out.resize(npairs, PairFlux::default());
        {
            let w = &*self;
            let solver = cfg.solver;
            let paper = cfg.mode == Mode::Paper;
            let compute = |&(a, b): &(u32, u32)| -> PairFlux {
                let (a, b) = (a as usize, b as usize);
                if !(w.slot[a].is_active() || w.slot[b].is_active()) {
                    return PairFlux::default();
                }
                let r = w.x[b] - w.x[a];
                let hab = 0.5 * (w.h[a] + w.h[b]);
                let dw = kernel.dw(r, hab, 1);
                let k = if paper { 2.0 * dw } else { (w.b[a] + w.b[b]) * dw };
                // j = a (left), i = b (right); axis along +x.
                let left = SideState { rho: w.rho[a], u: w.u[a], p: w.p[a], c: w.c[a], e_total: w.e_total[a], gamma: w.gamma[a] };
                let right = SideState { rho: w.rho[b], u: w.u[b], p: w.p[b], c: w.c[b], e_total: w.e_total[b], gamma: w.gamma[b] };
                let mut f = solver.flux(&left, &right);
                let clipped = f.p < 0.0;
                if clipped {
                    f.p = 0.0;
                    f.pu = 0.0;
                }
                let sig = w.c[a].max(w.c[b]) - (w.u[b] - w.u[a]).min(0.0);
                let dt_cfl = if sig > 0.0 { hab / sig } else { f64::INFINITY };
                PairFlux { k, f, dt_cfl, clipped }
            };
            let pairs = &w.pairs;
            if npairs >= PAR_MIN {
                out.par_iter_mut().zip(pairs.par_iter()).with_min_len(1024).for_each(|(o, pr)| *o = compute(pr));
            } else {
                for (o, pr) in out.iter_mut().zip(pairs.iter()) {
                    *o = compute(pr);
                }
            }
        }
        self.flux = out;
        // Accumulation in pair order (deterministic).
        for arr in [&mut self.divu, &mut self.gradp, &mut self.divpu, &mut self.diss, &mut self.bnd_gradp, &mut self.bnd_divpu] {
            arr.clear();
            arr.resize(n, 0.0);
        }
        let mut dt = f64::INFINITY;
        let mut limit = "cfl";
        let mut limit_slot = 0usize;
        let mut clipped = 0u64;
        for (&(a, b), pf) in self.pairs.iter().zip(self.flux.iter()) {
            let (a, b) = (a as usize, b as usize);
            let act_a = self.slot[a].is_active();
            let act_b = self.slot[b].is_active();
            if !(act_a || act_b) {
                continue;
            }
            if pf.clipped {
                clipped += 1;
            }
            if pf.dt_cfl < dt {
                dt = pf.dt_cfl;
                limit_slot = if act_b { b } else { a };
            }
            let k = pf.k;
            let f = pf.f;
            let ak = k.abs() * f.dissipation;
            if act_b {
                let vk = self.v[a] * k;
                self.divu[b] += vk * f.u_v;
                self.gradp[b] += vk * f.p;
                self.divpu[b] += vk * f.pu;
                self.diss[b] += self.v[a] * ak;
                if !act_a {
                    self.bnd_gradp[b] += vk * f.p;
                    self.bnd_divpu[b] += vk * f.pu;
                }
            }
            if act_a {
                let vk = self.v[b] * k;
                self.divu[a] -= vk * f.u_v;
                self.gradp[a] -= vk * f.p;
                self.divpu[a] -= vk * f.pu;
                self.diss[a] += self.v[b] * ak;
                if !act_b {
                    self.bnd_gradp[a] -= vk * f.p;
                    self.bnd_divpu[a] -= vk * f.pu;
                }
            }
        }
        dt *= cfg.cfl;
        for a in 0..n {
            if !self.slot[a].is_active() {
                continue;
            }
            // Isolated particle: acoustic limit on its own smoothing length.
            if self.c[a] > 0.0 {
                let d = cfg.cfl * self.h[a] / self.c[a];
                if d < dt {
                    dt = d;
                    limit = "cfl";
                    limit_slot = a;
                }
            }
            let dv = self.divu[a].abs();
            if dv > 0.0 {
                let d = cfg.volume_limit / dv;
                if d < dt {
                    dt = d;
                    limit = "volume";
                    limit_slot = a;
                }
            }
            if self.diss[a] > 0.0 {
                let d = self.rho[a] / self.diss[a];
                if d < dt {
                    dt = d;
                    limit = "dissipation";
                    limit_slot = a;
                }
            }
        }
        Rates { dt, limit, limit_slot, clipped }
    }
}
