//! Fine-grid Eulerian finite-volume reference solver for the 1D Euler equations of an
//! ideal gas, used where no closed-form solution exists (Woodward-Colella blast waves, the
//! Shu-Osher shock / entropy-wave interaction).
//!
//! The solver is deliberately self-contained: it shares no code with the SPH scheme or
//! with the Riemann solvers of [`crate::riemann`], so that agreement between the two is
//! evidence and not an artefact of a shared routine.
//!
//! # Equations
//!
//! ```text
//!   ∂U/∂t + ∂F(U)/∂x = 0,   U = [ρ, ρu, E],   F(U) = [ρu, ρu² + p, u(E + p)],
//!   E = p/(γ − 1) + ρu²/2,   c² = γ p / ρ            (ideal gas, constant γ > 1)
//! ```
//!
//! on a uniform grid of `N` cells `[x_min + i Δx, x_min + (i+1) Δx]`, `Δx = (x_max − x_min)/N`,
//! with cell averages `U_i`.
//!
//! # Scheme: MUSCL-Hancock + HLLC (Toro, *Riemann Solvers and Numerical Methods for Fluid
//! Dynamics*, 3rd ed., §14.4 and §10.4)
//!
//! Each step of size Δt:
//!
//! 1. **Reconstruction.** Primitive states `W_i = (ρ, u, p)_i`; one-sided differences
//!    `Δ⁻ = W_i − W_{i−1}`, `Δ⁺ = W_{i+1} − W_i` are limited to a slope `Δ_i`, either
//!    component by component in primitive variables ([`LimitedVariables::Primitive`]) or on
//!    the characteristic amplitudes of the primitive system linearised about `W_i`
//!    ([`LimitedVariables::Characteristic`], default):
//!    `α₁ = (δp − ρcδu)/(2c²)` (u−c), `α₂ = δρ − δp/c²` (entropy), `α₃ = (δp + ρcδu)/(2c²)`
//!    (u+c), back-transformed with `r₁ = (1, −c/ρ, c²)`, `r₂ = (1, 0, 0)`, `r₃ = (1, c/ρ, c²)`.
//!    Limiters ([`Limiter`]): minmod, van Leer (default) `2ab/(a+b)`, monotonised central
//!    `minmod(2a, 2b, (a+b)/2)`, all zero where `ab ≤ 0`. Boundary-extrapolated values
//!    `W^L = W_i − Δ_i/2`, `W^R = W_i + Δ_i/2`.
//! 2. **Hancock half step** (Toro Eq. 14.35): in conserved variables,
//!    `Ū^{L,R} = U(W^{L,R}) + ½ (Δt/Δx) [F(U(W^L)) − F(U(W^R))]`.
//! 3. **Positivity fallback.** If `W^L`, `W^R`, `Ū^L` or `Ū^R` has non-positive (or
//!    non-finite) density or pressure, the cell falls back to first order
//!    (`Ū^L = Ū^R = U_i`). If after the update some cell still is non-physical, the step is
//!    recomputed with that cell and its neighbours forced to first order; if an all-first-
//!    order step still fails, Δt is halved (never needed for the problems of this crate; the
//!    counters in [`FvGrid::fallback_cells`] / [`FvGrid::redone_steps`] tell).
//! 4. **HLLC flux** (Toro §10.4) at every face from `Ū^R_{i}` (left) and `Ū^L_{i+1}` (right),
//!    with the Einfeldt (HLLE) wave-speed bounds from Roe averages,
//!    `S_L = min(u_L − c_L, ũ − c̃)`, `S_R = max(u_R + c_R, ũ + c̃)`, which make HLLC
//!    positively conservative (Batten et al. 1997), and the contact speed (Toro Eq. 10.37)
//!    `S* = [p_R − p_L + ρ_L u_L (S_L − u_L) − ρ_R u_R (S_R − u_R)] / [ρ_L (S_L − u_L) − ρ_R (S_R − u_R)]`.
//! 5. **Update** `U_i ← U_i − (Δt/Δx) (F_{i+½} − F_{i−½})`.
//!
//! Δt = CFL · Δx / S_max with `S_max = max_i (|u_i| + c_i)` (Toro Eq. 6.17); default CFL 0.8.
//! The last step is cut to land exactly on the requested time.
//!
//! # Boundaries ([`FvBoundary`])
//!
//! Ghost states are built per end. At a **reflecting wall** the ghost is the mirror image
//! `(ρ, −u, p)` of the adjacent interior state (for the slope of the first cell and, at the
//! face itself, of the evolved boundary-extrapolated state), and the wall flux is set to
//! `[0, p*, 0]` exactly, so that mass and energy are conserved to round-off.
//! A **transmissive** end copies the interior state (zero gradient), so the face flux is the
//! physical flux of the interior face state.
//!
//! # Radial symmetry ([`FvGrid::new_radial`])
//!
//! In cylindrical (j = 1) or spherical (j = 2) symmetry with r = x on `[0, r_max]`,
//!
//! ```text
//!   ∂(r^j U)/∂t + ∂(r^j F)/∂r = [0, j r^(j−1) p, 0]
//! ```
//!
//! is discretised on shells of volume V_i between faces of area A_{i±½} = A(r_{i±½}):
//! `U_i ← U_i − (Δt/V_i) (A_{i+½} F_{i+½} − A_{i−½} F_{i−½}) + (Δt/V_i) [0, p̄_i (A_{i+½} − A_{i−½}), 0]`
//! with p̄_i the mean pressure of cell i's two half-step face states, so mass and total energy
//! Σ U_i V_i are conserved to round-off and a gas at rest in uniform pressure stays at rest.
//! The Hancock half step adds the geometric source of the non-conservative form,
//! ½ Δt (−j/r_i) [ρu, ρu², u(E + p)] at the cell centre. The centre is a wall (its face area is
//! 0). Used for the radial `riemann` scene's reference ([`radial_riemann`]).
//!
//! # Output
//!
//! [`FvSolution`] holds the cell centres and the primitive cell values, with point sampling
//! ([`FvSolution::sample`], linear between centres; [`FvSolution::sample_cell`],
//! piecewise constant), conservative restriction to a coarser grid, L1 differences and a
//! CSV round trip. [`woodward_colella_reference`] returns the stored high-resolution
//! reference of the Woodward-Colella problem (`data/reference/woodward_colella.csv`, made
//! by `tests/woodward_colella_reference.rs`, see `data/reference/README.md`), and
//! [`shu_osher_reference`] that of the Shu-Osher problem (`data/reference/shu_osher.csv`,
//! made by `tests/shu_osher_reference.rs`), both embedded in the library so that no file is
//! needed at run time.

use crate::error::{Result, SolverError};
use crate::geometry::Geometry;
use crate::state::Primitive;
use serde::{Deserialize, Serialize};
use std::sync::{Arc, OnceLock};

/// Boundary condition at one end of the finite-volume grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum FvBoundary {
    /// Reflecting solid wall: ghost state (ρ, −u, p), flux [0, p*, 0].
    Wall,
    /// Transmissive (zero-gradient) end: ghost state equals the interior state.
    Transmissive,
}

/// Slope limiter of the MUSCL reconstruction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Limiter {
    /// Zero slopes: the first-order Godunov scheme with the HLLC flux.
    FirstOrder,
    /// minmod(a, b): the most dissipative TVD limiter.
    Minmod,
    /// van Leer's harmonic limiter 2ab/(a+b) (default).
    VanLeer,
    /// Monotonised central minmod(2a, 2b, (a+b)/2): the least dissipative of the three.
    MonotonizedCentral,
}

/// Which variables the slopes are limited in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum LimitedVariables {
    /// Component-wise on (ρ, u, p).
    Primitive,
    /// On the characteristic amplitudes of the primitive system about the cell state
    /// (default): fewer oscillations behind strong shocks.
    Characteristic,
}

/// Numerical options of the finite-volume solver.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FvOptions {
    /// Courant number in (0, 1]; default 0.8.
    pub cfl: f64,
    /// Slope limiter; default van Leer.
    pub limiter: Limiter,
    /// Limited variables; default characteristic.
    pub variables: LimitedVariables,
    /// Safety bound on the number of steps of one [`FvGrid::advance_to`]; default 10⁸.
    pub max_steps: usize,
}

impl Default for FvOptions {
    fn default() -> Self {
        FvOptions { cfl: 0.8, limiter: Limiter::VanLeer, variables: LimitedVariables::Characteristic, max_steps: 100_000_000 }
    }
}

impl FvOptions {
    /// Default options with the given Courant number.
    pub fn with_cfl(cfl: f64) -> Self {
        FvOptions { cfl, ..FvOptions::default() }
    }
}

/// Conserved state [ρ, ρu, E] per unit length.
type Cons = [f64; 3];
/// Primitive state [ρ, u, p].
type Prim = [f64; 3];

#[inline]
fn to_cons(w: Prim, gamma: f64) -> Cons {
    [w[0], w[0] * w[1], w[2] / (gamma - 1.0) + 0.5 * w[0] * w[1] * w[1]]
}

#[inline]
fn to_prim(q: Cons, gamma: f64) -> Prim {
    let rho = q[0];
    let u = q[1] / rho;
    [rho, u, (gamma - 1.0) * (q[2] - 0.5 * q[1] * u)]
}

#[inline]
fn physical(w: Prim) -> bool {
    // `> 0.0` is false for NaN, so this also rejects non-finite values (bar +inf).
    w[0] > 0.0 && w[2] > 0.0 && w[0].is_finite() && w[1].is_finite() && w[2].is_finite()
}

#[inline]
fn mirror(w: Prim) -> Prim {
    [w[0], -w[1], w[2]]
}

#[inline]
fn phys_flux(w: Prim, gamma: f64) -> Cons {
    let e = w[2] / (gamma - 1.0) + 0.5 * w[0] * w[1] * w[1];
    [w[0] * w[1], w[0] * w[1] * w[1] + w[2], w[1] * (e + w[2])]
}

#[inline]
fn sound_speed(w: Prim, gamma: f64) -> f64 {
    (gamma * w[2] / w[0]).sqrt()
}

/// Einfeldt (HLLE) wave-speed bounds from Roe averages.
#[inline]
fn wave_speeds(l: Prim, r: Prim, gamma: f64) -> (f64, f64) {
    let cl = sound_speed(l, gamma);
    let cr = sound_speed(r, gamma);
    let sl = l[0].sqrt();
    let sr = r[0].sqrt();
    let hl = gamma / (gamma - 1.0) * l[2] / l[0] + 0.5 * l[1] * l[1];
    let hr = gamma / (gamma - 1.0) * r[2] / r[0] + 0.5 * r[1] * r[1];
    let inv = 1.0 / (sl + sr);
    let u_roe = (sl * l[1] + sr * r[1]) * inv;
    let h_roe = (sl * hl + sr * hr) * inv;
    let c_roe = ((gamma - 1.0) * (h_roe - 0.5 * u_roe * u_roe)).max(0.0).sqrt();
    ((l[1] - cl).min(u_roe - c_roe), (r[1] + cr).max(u_roe + c_roe))
}

/// HLLC flux (Toro §10.4) between the primitive states `l` and `r`; returns the flux and
/// the contact speed S*.
#[inline]
fn hllc(l: Prim, r: Prim, gamma: f64) -> (Cons, f64) {
    let (s_l, s_r) = wave_speeds(l, r, gamma);
    let (rl, ul, pl) = (l[0], l[1], l[2]);
    let (rr, ur, pr) = (r[0], r[1], r[2]);
    let ml = rl * (s_l - ul);
    let mr = rr * (s_r - ur);
    let s_star = (pr - pl + ml * ul - mr * ur) / (ml - mr);
    if s_l >= 0.0 {
        return (phys_flux(l, gamma), s_star);
    }
    if s_r <= 0.0 {
        return (phys_flux(r, gamma), s_star);
    }
    // F*_K = F_K + S_K (U*_K − U_K), U*_K = ρ_K (S_K − u_K)/(S_K − S*) [1, S*, E_K/ρ_K +
    // (S* − u_K)(S* + p_K/(ρ_K (S_K − u_K)))]   (Toro Eqs. 10.38-10.39).
    let star = |w: Prim, s: f64, m: f64| -> Cons {
        let (rho, u, p) = (w[0], w[1], w[2]);
        let mom = rho * u;
        let e = p / (gamma - 1.0) + 0.5 * mom * u;
        let factor = m / (s - s_star);
        let e_star = factor * (e / rho + (s_star - u) * (s_star + p / m));
        [mom + s * (factor - rho), mom * u + p + s * (factor * s_star - mom), u * (e + p) + s * (e_star - e)]
    };
    if s_star >= 0.0 { (star(l, s_l, ml), s_star) } else { (star(r, s_r, mr), s_star) }
}

#[inline]
fn limit(limiter: Limiter, a: f64, b: f64) -> f64 {
    if a * b <= 0.0 {
        return 0.0;
    }
    match limiter {
        Limiter::FirstOrder => 0.0,
        Limiter::Minmod => {
            if a.abs() < b.abs() {
                a
            } else {
                b
            }
        }
        Limiter::VanLeer => 2.0 * a * b / (a + b),
        Limiter::MonotonizedCentral => {
            let m = (2.0 * a.abs()).min(2.0 * b.abs()).min(0.5 * (a + b).abs());
            m.copysign(a)
        }
    }
}

/// The evolving state of the finite-volume solver on a uniform grid.
///
/// Use [`FvGrid::new`], then [`FvGrid::advance_to`] (or [`FvGrid::step`]) and
/// [`FvGrid::solution`]; [`solve`] does all three.
#[derive(Debug, Clone)]
pub struct FvGrid {
    x_min: f64,
    x_max: f64,
    dx: f64,
    gamma: f64,
    left: FvBoundary,
    right: FvBoundary,
    options: FvOptions,
    /// Symmetry: planar, or radial with the cells as shells and r = x ([`FvGrid::new_radial`]).
    geometry: Geometry,
    /// Radial: face areas A(r_j) (j = 0..=n) and cell volumes V_i; empty when planar.
    area: Vec<f64>,
    volume: Vec<f64>,
    time: f64,
    steps: usize,
    fallback_cells: usize,
    redone_steps: usize,
    /// Conserved cell averages.
    q: Vec<Cons>,
    // Scratch, reused every step.
    w: Vec<Prim>,
    face_l: Vec<Prim>,
    face_r: Vec<Prim>,
    flux: Vec<Cons>,
    q_new: Vec<Cons>,
    first_order: Vec<bool>,
}

/// Number of sub-points per cell used to average the initial condition.
const INITIAL_SUBPOINTS: usize = 8;

impl FvGrid {
    /// A grid of `cells` cells on `[x_min, x_max]` with cell averages of `initial` (the
    /// conserved state is averaged over 8 equally spaced sub-points per cell, so a jump inside
    /// a cell is represented by its mixture; the `eps` field of `initial` is ignored and ε is
    /// taken from the ideal-gas law).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        x_min: f64,
        x_max: f64,
        cells: usize,
        initial: impl Fn(f64) -> Primitive,
        gamma: f64,
        left: FvBoundary,
        right: FvBoundary,
        options: FvOptions,
    ) -> Result<Self> {
        Self::weighted(x_min, x_max, cells, initial, |_| 1.0, gamma, left, right, options)
    }

    /// [`FvGrid::new`] with the sub-points of a cell weighted by `weight(x)` (1 planar, r^j
    /// radial: the volume element) in its average.
    #[allow(clippy::too_many_arguments)]
    fn weighted(
        x_min: f64,
        x_max: f64,
        cells: usize,
        initial: impl Fn(f64) -> Primitive,
        weight: impl Fn(f64) -> f64,
        gamma: f64,
        left: FvBoundary,
        right: FvBoundary,
        options: FvOptions,
    ) -> Result<Self> {
        if !(x_min.is_finite() && x_max.is_finite() && x_max > x_min) {
            return Err(SolverError::invalid("x_max", x_max, format!("finite and > x_min = {x_min}")));
        }
        if cells < 2 {
            return Err(SolverError::invalid("cells", cells, ">= 2"));
        }
        if !(gamma > 1.0 && gamma.is_finite()) {
            return Err(SolverError::invalid("gamma", gamma, "> 1"));
        }
        if !(options.cfl > 0.0 && options.cfl <= 1.0) {
            return Err(SolverError::invalid("cfl", options.cfl, "(0, 1]"));
        }
        let dx = (x_max - x_min) / cells as f64;
        let mut q = Vec::with_capacity(cells);
        for i in 0..cells {
            let (mut acc, mut wsum) = ([0.0; 3], 0.0);
            for k in 0..INITIAL_SUBPOINTS {
                let x = x_min + (i as f64 + (k as f64 + 0.5) / INITIAL_SUBPOINTS as f64) * dx;
                let wgt = weight(x);
                wsum += wgt;
                let s = initial(x);
                let w = [s.rho, s.u, s.p];
                if !physical(w) {
                    return Err(SolverError::Reference(format!(
                        "initial state at x = {x} is not physical: rho = {}, u = {}, p = {}",
                        s.rho, s.u, s.p
                    )));
                }
                let c = to_cons(w, gamma);
                for m in 0..3 {
                    acc[m] += wgt * c[m];
                }
            }
            // (Weights 1: the plain mean, bit for bit, wsum being 8 exactly.)
            q.push(acc.map(|a| a / wsum));
        }
        Ok(FvGrid {
            x_min,
            x_max,
            dx,
            gamma,
            left,
            right,
            options,
            geometry: Geometry::Planar,
            area: Vec::new(),
            volume: Vec::new(),
            time: 0.0,
            steps: 0,
            fallback_cells: 0,
            redone_steps: 0,
            q,
            w: vec![[0.0; 3]; cells + 2],
            face_l: vec![[0.0; 3]; cells],
            face_r: vec![[0.0; 3]; cells],
            flux: vec![[0.0; 3]; cells + 1],
            q_new: vec![[0.0; 3]; cells],
            first_order: vec![false; cells],
        })
    }

    /// A grid of `cells` shells on `[0, r_max]` in cylindrical or spherical symmetry (r = x):
    /// a wall at the centre (the axis or the point), `right` at r_max, cell averages of
    /// `initial` weighted by the volume element (8 sub-points per cell, weights r^j). The
    /// equations are those of the module documentation with the geometric terms (its
    /// "Radial symmetry"); mass and total energy are conserved to round-off, Σ U_i V_i.
    pub fn new_radial(
        geometry: Geometry,
        r_max: f64,
        cells: usize,
        initial: impl Fn(f64) -> Primitive,
        gamma: f64,
        right: FvBoundary,
        options: FvOptions,
    ) -> Result<Self> {
        if !geometry.is_radial() {
            return Err(SolverError::invalid("geometry", geometry.name(), "cylindrical or spherical (planar: FvGrid::new)"));
        }
        let j = geometry.dimension() as i32 - 1;
        let mut grid = FvGrid::weighted(0.0, r_max, cells, initial, |r| r.powi(j), gamma, FvBoundary::Wall, right, options)?;
        let dx = grid.dx;
        grid.area = (0..=cells).map(|f| geometry.area(f as f64 * dx)).collect();
        grid.volume = (0..cells).map(|i| geometry.shell_volume(i as f64 * dx, (i + 1) as f64 * dx)).collect();
        grid.geometry = geometry;
        Ok(grid)
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.q.len()
    }
    /// Cell width Δx.
    pub fn dx(&self) -> f64 {
        self.dx
    }
    /// Current time.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Steps taken so far.
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// How many cell reconstructions fell back to first order because a reconstructed or
    /// half-step state was non-physical (summed over all steps).
    pub fn fallback_cells(&self) -> usize {
        self.fallback_cells
    }
    /// How many step attempts were recomputed because the update produced a non-physical
    /// cell (with more first-order cells or a halved Δt).
    pub fn redone_steps(&self) -> usize {
        self.redone_steps
    }
    /// Centre of cell `i`.
    pub fn centre(&self, i: usize) -> f64 {
        self.x_min + (i as f64 + 0.5) * self.dx
    }
    /// Totals [mass, momentum, total energy] = Σ U_i Δx (radial: Σ U_i V_i, whose momentum
    /// is the radial momentum, not conserved).
    pub fn totals(&self) -> [f64; 3] {
        if self.geometry.is_radial() {
            let mut t = [0.0; 3];
            for (q, v) in self.q.iter().zip(&self.volume) {
                for m in 0..3 {
                    t[m] += q[m] * v;
                }
            }
            return t;
        }
        let mut t = [0.0; 3];
        for q in &self.q {
            for m in 0..3 {
                t[m] += q[m];
            }
        }
        t.map(|v| v * self.dx)
    }

    /// Fill `self.w` with the cell primitives and one ghost per end; returns S_max.
    fn primitives(&mut self) -> Result<f64> {
        let n = self.cells();
        let g = self.gamma;
        let mut s_max: f64 = 0.0;
        for i in 0..n {
            let w = to_prim(self.q[i], g);
            if !physical(w) {
                return Err(SolverError::Reference(format!(
                    "non-physical cell {i} (x = {:.6e}) at t = {:.9e}: rho = {}, u = {}, p = {}",
                    self.centre(i),
                    self.time,
                    w[0],
                    w[1],
                    w[2]
                )));
            }
            s_max = s_max.max(w[1].abs() + sound_speed(w, g));
            self.w[i + 1] = w;
        }
        self.w[0] = match self.left {
            FvBoundary::Wall => mirror(self.w[1]),
            FvBoundary::Transmissive => self.w[1],
        };
        self.w[n + 1] = match self.right {
            FvBoundary::Wall => mirror(self.w[n]),
            FvBoundary::Transmissive => self.w[n],
        };
        Ok(s_max)
    }

    /// Limited slope of cell `i` (ghosted neighbours `wm`, `wp`).
    #[inline]
    fn slope(&self, wm: Prim, w: Prim, wp: Prim) -> Prim {
        let lim = self.options.limiter;
        let dm = [w[0] - wm[0], w[1] - wm[1], w[2] - wm[2]];
        let dp = [wp[0] - w[0], wp[1] - w[1], wp[2] - w[2]];
        match self.options.variables {
            LimitedVariables::Primitive => [limit(lim, dm[0], dp[0]), limit(lim, dm[1], dp[1]), limit(lim, dm[2], dp[2])],
            LimitedVariables::Characteristic => {
                let rho = w[0];
                let c2 = self.gamma * w[2] / rho;
                let c = c2.sqrt();
                let z = rho * c;
                let amp = |d: Prim| -> Prim { [(d[2] - z * d[1]) / (2.0 * c2), d[0] - d[2] / c2, (d[2] + z * d[1]) / (2.0 * c2)] };
                let am = amp(dm);
                let ap = amp(dp);
                let a = [limit(lim, am[0], ap[0]), limit(lim, am[1], ap[1]), limit(lim, am[2], ap[2])];
                [a[0] + a[1] + a[2], (c / rho) * (a[2] - a[0]), c2 * (a[0] + a[2])]
            }
        }
    }

    /// One attempt of a step of size `dt` into `self.q_new`; returns the index of the first
    /// non-physical updated cell, if any.
    fn try_step(&mut self, dt: f64) -> Option<usize> {
        let n = self.cells();
        let g = self.gamma;
        let half = 0.5 * dt / self.dx;
        let radial = self.geometry.is_radial();
        let j = self.geometry.dimension() as f64 - 1.0;
        for i in 0..n {
            let w = self.w[i + 1];
            let mut done = false;
            if self.options.limiter != Limiter::FirstOrder && !self.first_order[i] {
                let d = self.slope(self.w[i], w, self.w[i + 2]);
                if d != [0.0; 3] {
                    let wl = [w[0] - 0.5 * d[0], w[1] - 0.5 * d[1], w[2] - 0.5 * d[2]];
                    let wr = [w[0] + 0.5 * d[0], w[1] + 0.5 * d[1], w[2] + 0.5 * d[2]];
                    if physical(wl) && physical(wr) {
                        let fl = phys_flux(wl, g);
                        let fr = phys_flux(wr, g);
                        let mut du = [half * (fl[0] - fr[0]), half * (fl[1] - fr[1]), half * (fl[2] - fr[2])];
                        if radial {
                            // Radial: ∂U/∂t + ∂F/∂r = −(j/r) [ρu, ρu², u(E + p)], the source
                            // taken at the cell centre for the half step.
                            let k = -0.5 * dt * j / self.centre(i);
                            let f = phys_flux(w, g);
                            du = [du[0] + k * f[0], du[1] + k * (f[1] - w[2]), du[2] + k * f[2]];
                        }
                        let ql = to_cons(wl, g);
                        let qr = to_cons(wr, g);
                        let el = to_prim([ql[0] + du[0], ql[1] + du[1], ql[2] + du[2]], g);
                        let er = to_prim([qr[0] + du[0], qr[1] + du[1], qr[2] + du[2]], g);
                        if physical(el) && physical(er) {
                            self.face_l[i] = el;
                            self.face_r[i] = er;
                            done = true;
                        }
                    }
                    if !done {
                        self.fallback_cells += 1;
                    }
                }
            }
            if !done {
                self.face_l[i] = w;
                self.face_r[i] = w;
            }
        }
        // Faces: face j lies between cell j-1 and cell j.
        for j in 0..=n {
            let (l, r, wall) = if j == 0 {
                let r = self.face_l[0];
                match self.left {
                    FvBoundary::Wall => (mirror(r), r, true),
                    FvBoundary::Transmissive => (r, r, false),
                }
            } else if j == n {
                let l = self.face_r[n - 1];
                match self.right {
                    FvBoundary::Wall => (l, mirror(l), true),
                    FvBoundary::Transmissive => (l, l, false),
                }
            } else {
                (self.face_r[j - 1], self.face_l[j], false)
            };
            let (mut f, _) = hllc(l, r, g);
            if wall {
                f[0] = 0.0;
                f[2] = 0.0;
            }
            self.flux[j] = f;
        }
        let r = dt / self.dx;
        let mut bad = None;
        for i in 0..n {
            let q = self.q[i];
            let (fm, fp) = (self.flux[i], self.flux[i + 1]);
            let qn = if radial {
                // V_i dU_i/dt = −(A_{i+½} F_{i+½} − A_{i−½} F_{i−½}) + [0, p̄_i (A_{i+½} − A_{i−½}), 0],
                // p̄_i the mean of the two half-step face pressures (time-centred); a state
                // at rest in uniform pressure stays so up to round-off.
                let (am, ap, v) = (self.area[i], self.area[i + 1], self.volume[i]);
                let p_bar = 0.5 * (self.face_l[i][2] + self.face_r[i][2]);
                let c = dt / v;
                [
                    q[0] - c * (ap * fp[0] - am * fm[0]),
                    q[1] - c * (ap * fp[1] - am * fm[1] - p_bar * (ap - am)),
                    q[2] - c * (ap * fp[2] - am * fm[2]),
                ]
            } else {
                [q[0] - r * (fp[0] - fm[0]), q[1] - r * (fp[1] - fm[1]), q[2] - r * (fp[2] - fm[2])]
            };
            if bad.is_none() && !physical(to_prim(qn, g)) {
                bad = Some(i);
            }
            self.q_new[i] = qn;
        }
        bad
    }

    /// Take one step of at most `dt_max` (the CFL step, or less); returns the step taken.
    pub fn step(&mut self, dt_max: f64) -> Result<f64> {
        if dt_max.is_nan() || dt_max <= 0.0 {
            return Err(SolverError::Reference(format!("step: dt_max = {dt_max} must be > 0")));
        }
        let s_max = self.primitives()?;
        if !(s_max > 0.0 && s_max.is_finite()) {
            return Err(SolverError::Reference(format!("signal speed {s_max} at t = {}", self.time)));
        }
        let mut dt = (self.options.cfl * self.dx / s_max).min(dt_max);
        let n = self.cells();
        self.first_order.iter_mut().for_each(|f| *f = false);
        let mut attempts = 0usize;
        loop {
            match self.try_step(dt) {
                None => break,
                Some(_) => {
                    attempts += 1;
                    self.redone_steps += 1;
                    if attempts > 64 {
                        return Err(SolverError::Reference(format!(
                            "step at t = {:.9e} stays non-physical after {attempts} attempts (dt = {dt:.3e})",
                            self.time
                        )));
                    }
                    // Force first order around every bad cell and retry; if that changes
                    // nothing (all those cells are first order already), halve the step.
                    let g = self.gamma;
                    let mut changed = false;
                    if self.options.limiter != Limiter::FirstOrder {
                        for i in 0..n {
                            if !physical(to_prim(self.q_new[i], g)) {
                                for k in i.saturating_sub(1)..=(i + 1).min(n - 1) {
                                    changed |= !self.first_order[k];
                                    self.first_order[k] = true;
                                }
                            }
                        }
                    }
                    if !changed {
                        dt *= 0.5;
                    }
                }
            }
        }
        std::mem::swap(&mut self.q, &mut self.q_new);
        self.time += dt;
        self.steps += 1;
        Ok(dt)
    }

    /// Advance to `t_end` (≥ the current time), landing on it exactly.
    pub fn advance_to(&mut self, t_end: f64) -> Result<()> {
        if !(t_end.is_finite() && t_end >= self.time) {
            return Err(SolverError::TimeBeforeCurrent { target: t_end, time: self.time });
        }
        let mut taken = 0usize;
        while self.time < t_end {
            if taken >= self.options.max_steps {
                return Err(SolverError::Reference(format!(
                    "max_steps = {} reached at t = {:.9e} < t_end = {t_end}",
                    self.options.max_steps, self.time
                )));
            }
            let remaining = t_end - self.time;
            let dt = self.step(remaining)?;
            if dt >= remaining {
                self.time = t_end;
            }
            taken += 1;
        }
        Ok(())
    }

    /// The current state as an [`FvSolution`].
    pub fn solution(&self) -> FvSolution {
        let n = self.cells();
        let mut s = FvSolution {
            x_min: self.x_min,
            x_max: self.x_max,
            gamma: self.gamma,
            time: self.time,
            steps: self.steps,
            x: Vec::with_capacity(n),
            rho: Vec::with_capacity(n),
            u: Vec::with_capacity(n),
            p: Vec::with_capacity(n),
        };
        for i in 0..n {
            let w = to_prim(self.q[i], self.gamma);
            s.x.push(self.centre(i));
            s.rho.push(w[0]);
            s.u.push(w[1]);
            s.p.push(w[2]);
        }
        s
    }
}

/// Solve the 1D Euler equations of an ideal gas on `[x_min, x_max]` with `cells` cells from
/// `initial` to `t_end` with the default options ([`FvOptions::default`]) and Courant number
/// `cfl`. See the module documentation for the scheme.
#[allow(clippy::too_many_arguments)]
pub fn solve(
    x_min: f64,
    x_max: f64,
    cells: usize,
    initial: impl Fn(f64) -> Primitive,
    gamma: f64,
    left_bc: FvBoundary,
    right_bc: FvBoundary,
    t_end: f64,
    cfl: f64,
) -> Result<FvSolution> {
    solve_with(x_min, x_max, cells, initial, gamma, left_bc, right_bc, t_end, FvOptions::with_cfl(cfl))
}

/// [`solve`] with explicit [`FvOptions`] (limiter, limited variables, CFL).
#[allow(clippy::too_many_arguments)]
pub fn solve_with(
    x_min: f64,
    x_max: f64,
    cells: usize,
    initial: impl Fn(f64) -> Primitive,
    gamma: f64,
    left_bc: FvBoundary,
    right_bc: FvBoundary,
    t_end: f64,
    options: FvOptions,
) -> Result<FvSolution> {
    let mut grid = FvGrid::new(x_min, x_max, cells, initial, gamma, left_bc, right_bc, options)?;
    grid.advance_to(t_end)?;
    Ok(grid.solution())
}

/// Cell-centred primitive solution on a uniform grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FvSolution {
    /// Left end of the domain.
    pub x_min: f64,
    /// Right end of the domain.
    pub x_max: f64,
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Time of the solution.
    pub time: f64,
    /// Steps the solver took (0 for a loaded table).
    pub steps: usize,
    /// Cell centres (uniform, increasing).
    pub x: Vec<f64>,
    /// Density per cell.
    pub rho: Vec<f64>,
    /// Velocity per cell.
    pub u: Vec<f64>,
    /// Pressure per cell.
    pub p: Vec<f64>,
}

impl FvSolution {
    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.x.len()
    }
    /// Cell width.
    pub fn dx(&self) -> f64 {
        (self.x_max - self.x_min) / self.cells() as f64
    }

    fn primitive_at(&self, i: usize) -> Primitive {
        let (rho, u, p) = (self.rho[i], self.u[i], self.p[i]);
        Primitive { rho, u, p, eps: p / ((self.gamma - 1.0) * rho) }
    }

    /// The state at `x`, linearly interpolated between cell centres (ρ, u and p separately;
    /// ε from the ideal-gas law); constant beyond the first and last centre.
    pub fn sample(&self, x: f64) -> Primitive {
        let n = self.cells();
        let s = (x - self.x_min) / self.dx() - 0.5;
        if s.is_nan() || s <= 0.0 {
            return self.primitive_at(0);
        }
        let i = s.floor() as usize;
        if i + 1 >= n {
            return self.primitive_at(n - 1);
        }
        let t = s - i as f64;
        let lerp = |v: &[f64]| v[i] + t * (v[i + 1] - v[i]);
        let (rho, u, p) = (lerp(&self.rho), lerp(&self.u), lerp(&self.p));
        Primitive { rho, u, p, eps: p / ((self.gamma - 1.0) * rho) }
    }

    /// The value of the cell containing `x` (piecewise constant); the end cells beyond the
    /// domain.
    pub fn sample_cell(&self, x: f64) -> Primitive {
        let n = self.cells();
        let s = (x - self.x_min) / self.dx();
        let i = if s > 0.0 { (s.floor() as usize).min(n - 1) } else { 0 };
        self.primitive_at(i)
    }

    /// Totals [mass, momentum, total energy] = Σ U_i Δx.
    pub fn totals(&self) -> [f64; 3] {
        let mut t = [0.0; 3];
        for i in 0..self.cells() {
            let q = to_cons([self.rho[i], self.u[i], self.p[i]], self.gamma);
            for m in 0..3 {
                t[m] += q[m];
            }
        }
        t.map(|v| v * self.dx())
    }

    /// Conservative restriction onto `cells` coarser cells (`cells` must divide the current
    /// number): the conserved variables are averaged over each group of fine cells and
    /// converted back to primitives.
    pub fn restrict(&self, cells: usize) -> Result<FvSolution> {
        let n = self.cells();
        if cells == 0 || !n.is_multiple_of(cells) {
            return Err(SolverError::invalid("cells", cells, format!("a divisor of {n}")));
        }
        let k = n / cells;
        let dx = (self.x_max - self.x_min) / cells as f64;
        let mut out = FvSolution {
            x_min: self.x_min,
            x_max: self.x_max,
            gamma: self.gamma,
            time: self.time,
            steps: self.steps,
            x: Vec::with_capacity(cells),
            rho: Vec::with_capacity(cells),
            u: Vec::with_capacity(cells),
            p: Vec::with_capacity(cells),
        };
        for c in 0..cells {
            let mut acc = [0.0; 3];
            for i in c * k..(c + 1) * k {
                let q = to_cons([self.rho[i], self.u[i], self.p[i]], self.gamma);
                for m in 0..3 {
                    acc[m] += q[m];
                }
            }
            let w = to_prim(acc.map(|a| a / k as f64), self.gamma);
            out.x.push(self.x_min + (c as f64 + 0.5) * dx);
            out.rho.push(w[0]);
            out.u.push(w[1]);
            out.p.push(w[2]);
        }
        Ok(out)
    }

    /// L1 differences `[Σ|Δρ|Δx, Σ|Δu|Δx, Σ|Δp|Δx]` to `other` on the same grid; if `other`
    /// is finer by an integer factor it is first restricted onto this grid.
    pub fn l1_difference(&self, other: &FvSolution) -> Result<[f64; 3]> {
        let n = self.cells();
        let restricted;
        let o = if other.cells() == n {
            other
        } else {
            restricted = other.restrict(n)?;
            &restricted
        };
        if (o.x_min - self.x_min).abs() > 1e-12 * self.dx() || (o.x_max - self.x_max).abs() > 1e-12 * self.dx() {
            return Err(SolverError::Reference(format!(
                "l1_difference: domains differ ([{}, {}] vs [{}, {}])",
                self.x_min, self.x_max, o.x_min, o.x_max
            )));
        }
        let mut d = [0.0; 3];
        for i in 0..n {
            d[0] += (self.rho[i] - o.rho[i]).abs();
            d[1] += (self.u[i] - o.u[i]).abs();
            d[2] += (self.p[i] - o.p[i]).abs();
        }
        Ok(d.map(|v| v * self.dx()))
    }

    /// CSV text: `# key = value` metadata lines (`x_min`, `x_max`, `gamma`, `time`, then the
    /// lines of `comment`, each prefixed with `# `), the header `x,rho,u,p` and one row per
    /// cell with 9 significant digits.
    pub fn to_csv(&self, comment: &str) -> String {
        let mut s = String::with_capacity(60 * self.cells() + 1024);
        s.push_str(&format!("# x_min = {:?}\n# x_max = {:?}\n", self.x_min, self.x_max));
        s.push_str(&format!("# gamma = {:?}\n# time = {:?}\n", self.gamma, self.time));
        for line in comment.lines() {
            s.push_str("# ");
            s.push_str(line);
            s.push('\n');
        }
        s.push_str("x,rho,u,p\n");
        for i in 0..self.cells() {
            s.push_str(&format!("{:.8},{:.8e},{:.8e},{:.8e}\n", self.x[i], self.rho[i], self.u[i], self.p[i]));
        }
        s
    }

    /// Parse the output of [`FvSolution::to_csv`]. The metadata lines `x_min`, `x_max`,
    /// `gamma` and `time` are required; the cell centres must be those of the uniform grid.
    pub fn from_csv(text: &str) -> Result<FvSolution> {
        let err = |m: String| SolverError::Reference(format!("reference CSV: {m}"));
        let (mut x_min, mut x_max, mut gamma, mut time) = (None, None, None, None);
        let mut s = FvSolution {
            x_min: 0.0,
            x_max: 0.0,
            gamma: 0.0,
            time: 0.0,
            steps: 0,
            x: Vec::new(),
            rho: Vec::new(),
            u: Vec::new(),
            p: Vec::new(),
        };
        let mut header_seen = false;
        for (ln, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() {
                continue;
            }
            if let Some(meta) = line.strip_prefix('#') {
                if let Some((k, v)) = meta.split_once('=') {
                    let slot = match k.trim() {
                        "x_min" => &mut x_min,
                        "x_max" => &mut x_max,
                        "gamma" => &mut gamma,
                        "time" => &mut time,
                        _ => continue,
                    };
                    *slot = Some(v.trim().parse::<f64>().map_err(|e| err(format!("line {}: {e}", ln + 1)))?);
                }
                continue;
            }
            if !header_seen {
                if line != "x,rho,u,p" {
                    return Err(err(format!("line {}: expected header `x,rho,u,p`, got `{line}`", ln + 1)));
                }
                header_seen = true;
                continue;
            }
            let mut vals = [0.0; 4];
            let mut it = line.split(',');
            for v in vals.iter_mut() {
                let field = it.next().ok_or_else(|| err(format!("line {}: fewer than 4 fields", ln + 1)))?;
                *v = field.trim().parse::<f64>().map_err(|e| err(format!("line {}: {e}", ln + 1)))?;
            }
            if it.next().is_some() {
                return Err(err(format!("line {}: more than 4 fields", ln + 1)));
            }
            if !(vals[1] > 0.0 && vals[3] > 0.0 && vals[2].is_finite()) {
                return Err(err(format!("line {}: non-physical state", ln + 1)));
            }
            s.x.push(vals[0]);
            s.rho.push(vals[1]);
            s.u.push(vals[2]);
            s.p.push(vals[3]);
        }
        let need = |v: Option<f64>, k: &str| v.ok_or_else(|| err(format!("missing `# {k} = ...`")));
        s.x_min = need(x_min, "x_min")?;
        s.x_max = need(x_max, "x_max")?;
        s.gamma = need(gamma, "gamma")?;
        s.time = need(time, "time")?;
        if s.cells() < 2 {
            return Err(err("fewer than 2 rows".into()));
        }
        let dx = s.dx();
        for (i, &x) in s.x.iter().enumerate() {
            let xc = s.x_min + (i as f64 + 0.5) * dx;
            if (x - xc).abs() > 1e-6 * dx {
                return Err(err(format!("row {i}: x = {x} is not the centre {xc} of a uniform grid")));
            }
        }
        Ok(s)
    }
}

/// Ratio of specific heats of the Woodward-Colella problem.
pub const WOODWARD_COLELLA_GAMMA: f64 = 1.4;
/// Final time of the Woodward-Colella problem.
pub const WOODWARD_COLELLA_TIME: f64 = 0.038;

/// Initial condition of the Woodward-Colella interacting blast waves on [0, 1]
/// (reflecting walls at both ends): ρ = 1, u = 0; p = 1000 on [0, 0.1), 0.01 on [0.1, 0.9),
/// 100 on [0.9, 1].
pub fn woodward_colella_initial(x: f64) -> Primitive {
    let p = if x < 0.1 {
        1000.0
    } else if x < 0.9 {
        0.01
    } else {
        100.0
    };
    Primitive { rho: 1.0, u: 0.0, p, eps: p / ((WOODWARD_COLELLA_GAMMA - 1.0) * 1.0) }
}

/// Finite-volume solution of the Woodward-Colella problem at t = 0.038 with `cells` cells.
pub fn solve_woodward_colella(cells: usize, options: FvOptions) -> Result<FvSolution> {
    solve_with(
        0.0,
        1.0,
        cells,
        woodward_colella_initial,
        WOODWARD_COLELLA_GAMMA,
        FvBoundary::Wall,
        FvBoundary::Wall,
        WOODWARD_COLELLA_TIME,
        options,
    )
}

/// The stored high-resolution reference of the Woodward-Colella problem at t = 0.038: cell
/// averages on 4000 cells of a 64000-cell run of this solver (MUSCL-Hancock + HLLC, van Leer
/// limiter on characteristic variables, CFL 0.8), embedded from
/// `data/reference/woodward_colella.csv` (its header and `data/reference/README.md` record
/// how it was made and the measured convergence). Use [`FvSolution::sample`] to evaluate it
/// at particle positions.
pub fn woodward_colella_reference() -> Arc<FvSolution> {
    static TABLE: OnceLock<Arc<FvSolution>> = OnceLock::new();
    embedded(&TABLE, include_str!("../../data/reference/woodward_colella.csv"))
}

/// A table embedded from `data/reference/`, parsed once into `cell` and shared from there
/// (the scenes hold the same `Arc`, no copy).
fn embedded(cell: &'static OnceLock<Arc<FvSolution>>, csv: &'static str) -> Arc<FvSolution> {
    cell.get_or_init(|| Arc::new(FvSolution::from_csv(csv).expect("the embedded tables of data/reference/ are valid (checked by tests)")))
        .clone()
}

/// Ratio of specific heats of the Shu-Osher problem.
pub const SHU_OSHER_GAMMA: f64 = 1.4;
/// Final time of the Shu-Osher problem.
pub const SHU_OSHER_TIME: f64 = 1.8;
/// Position of the Mach-3 shock at t = 0.
pub const SHU_OSHER_SHOCK: f64 = -4.0;
/// The state behind the shock, (ρ, u, p) (Shu & Osher 1989): a Mach-3 shock into (1, 0, 1).
pub const SHU_OSHER_LEFT: [f64; 3] = [3.857143, 2.629369, 10.333333];
/// Amplitude and wavenumber of the density wave ahead of the shock, ρ = 1 + A sin(k x).
pub const SHU_OSHER_WAVE: (f64, f64) = (0.2, 5.0);

/// Initial condition of the Shu-Osher shock / entropy-wave interaction (Shu & Osher 1989,
/// J. Comput. Phys. 83): on x < −4 the post-shock state [`SHU_OSHER_LEFT`], on x ≥ −4 gas at
/// rest, p = 1, with the density wave ρ = 1 + 0.2 sin(5x). The domain is [−5, 5], the time
/// 1.8; the inflow on the left is supersonic (u − c = 0.69 > 0), so that end stays at the
/// post-shock state.
pub fn shu_osher_initial(x: f64) -> Primitive {
    let [rho, u, p] = if x < SHU_OSHER_SHOCK {
        SHU_OSHER_LEFT
    } else {
        let (a, k) = SHU_OSHER_WAVE;
        [1.0 + a * (k * x).sin(), 0.0, 1.0]
    };
    Primitive { rho, u, p, eps: p / ((SHU_OSHER_GAMMA - 1.0) * rho) }
}

/// Finite-volume solution of the Shu-Osher problem on [−5, 5] (transmissive ends) at
/// t = 1.8 with `cells` cells.
pub fn solve_shu_osher(cells: usize, options: FvOptions) -> Result<FvSolution> {
    solve_with(
        -5.0,
        5.0,
        cells,
        shu_osher_initial,
        SHU_OSHER_GAMMA,
        FvBoundary::Transmissive,
        FvBoundary::Transmissive,
        SHU_OSHER_TIME,
        options,
    )
}

/// The stored high-resolution reference of the Shu-Osher problem at t = 1.8: cell averages
/// on 16000 cells of a 64000-cell run of this solver (MUSCL-Hancock + HLLC, van Leer limiter
/// on characteristic variables, CFL 0.8), embedded from `data/reference/shu_osher.csv` (its
/// header and `data/reference/README.md` record how it was made and the measured
/// convergence).
pub fn shu_osher_reference() -> Arc<FvSolution> {
    static TABLE: OnceLock<Arc<FvSolution>> = OnceLock::new();
    embedded(&TABLE, include_str!("../../data/reference/shu_osher.csv"))
}

/// The solution of the Riemann problem `left` | `right` (ρ, u, p) with the jump at r = `x0`
/// in cylindrical or spherical symmetry at time `t`, on `cells` shells of `[0, r_max]` (a
/// wall at the centre and at r_max), with the default options (MUSCL-Hancock, van Leer on the
/// characteristic variables, HLLC, CFL 0.8).
#[allow(clippy::too_many_arguments)]
pub fn radial_riemann(
    geometry: Geometry,
    left: [f64; 3],
    right: [f64; 3],
    x0: f64,
    gamma: f64,
    t: f64,
    r_max: f64,
    cells: usize,
) -> Result<FvSolution> {
    let state = |w: [f64; 3]| Primitive { rho: w[0], u: w[1], p: w[2], eps: w[2] / ((gamma - 1.0) * w[0]) };
    let initial = |r: f64| if r < x0 { state(left) } else { state(right) };
    let mut grid = FvGrid::new_radial(geometry, r_max, cells, initial, gamma, FvBoundary::Wall, FvOptions::default())?;
    grid.advance_to(t)?;
    Ok(grid.solution())
}

#[cfg(test)]
mod radial_tests {
    use super::*;

    /// A gas at rest in uniform pressure stays at rest (the momentum source balances the
    /// pressure's face fluxes), and a radial explosion conserves mass and energy to round-off.
    /// Measured: |u| at rest up to 5.5e-16 (cylindrical) and 3.5e-14 (spherical) after
    /// t = 0.5 on 200 shells; mass and energy drifts ≤ 5.3e-16 on 400. Bounds 1e-13.
    #[test]
    fn radial_grid_is_well_balanced_and_conservative() {
        for geometry in [Geometry::Cylindrical, Geometry::Spherical] {
            let rest = |_r: f64| Primitive { rho: 1.3, u: 0.0, p: 0.7, eps: 0.7 / (0.4 * 1.3) };
            let mut g = FvGrid::new_radial(geometry, 1.0, 200, rest, 1.4, FvBoundary::Wall, FvOptions::default()).unwrap();
            g.advance_to(0.5).unwrap();
            let s = g.solution();
            let worst = s.u.iter().map(|u| u.abs()).fold(0.0, f64::max);
            println!("{geometry:?}: |u| at rest up to {worst:.2e}");
            assert!(worst < 1e-13, "{geometry:?}: |u| up to {worst:e}");
            let sod = |r: f64| {
                if r < 0.4 { Primitive { rho: 1.0, u: 0.0, p: 1.0, eps: 2.5 } } else { Primitive { rho: 0.125, u: 0.0, p: 0.1, eps: 2.0 } }
            };
            let mut g = FvGrid::new_radial(geometry, 1.0, 400, sod, 1.4, FvBoundary::Wall, FvOptions::default()).unwrap();
            let t0 = g.totals();
            g.advance_to(0.25).unwrap();
            let t1 = g.totals();
            for m in [0, 2] {
                println!("{geometry:?}: total {m} drift {:.2e}", (t1[m] - t0[m]) / t0[m]);
                assert!(((t1[m] - t0[m]) / t0[m]).abs() < 1e-13, "{geometry:?}: total {m} {} -> {}", t0[m], t1[m]);
            }
        }
    }

    /// Self-convergence of Toro's explosion test (ρ, p = 1, 1 inside r = 0.4, 0.125, 0.1
    /// outside, t = 0.25): the L1 difference between successive doublings (400-800-1600
    /// shells) falls at order ≥ 0.8 in ρ, u and p (measured 0.94 / 0.91 / 1.03 cylindrical,
    /// 0.98 / 1.10 / 1.08 spherical: the shock and the contact are first-order features in
    /// L1), so the finest grid's error is about its last difference.
    #[test]
    fn radial_explosion_converges() {
        for geometry in [Geometry::Cylindrical, Geometry::Spherical] {
            let run = |n| radial_riemann(geometry, [1.0, 0.0, 1.0], [0.125, 0.0, 0.1], 0.4, 1.4, 0.25, 1.0, n).unwrap();
            let (a, b, c) = (run(400), run(800), run(1600));
            let d1 = a.l1_difference(&b).unwrap();
            let d2 = b.l1_difference(&c).unwrap();
            for k in 0..3 {
                let order = (d1[k] / d2[k]).log2();
                println!("{geometry:?} variable {k}: L1 differences {:.3e} {:.3e}, order {order:.2}", d1[k], d2[k]);
                assert!(order > 0.8, "{geometry:?} variable {k}: order {order}");
            }
        }
    }
}
