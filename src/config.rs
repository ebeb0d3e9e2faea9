//! Scheme configuration with validation.

use crate::error::{Result, SolverError};
use crate::kernel::KernelKind;
use crate::riemann::RiemannSolverKind;
use serde::{Deserialize, Serialize};

/// Which form of the scheme runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The frame-independent face form (docs/method.md §5), orders 1 and 2, every solver.
    #[default]
    Corrected,
    /// As in the paper: the pair form with k_ij = 2 W'_ij (docs/method.md §3), order 1.
    Paper,
}

impl Mode {
    /// Both modes.
    pub const ALL: [Mode; 2] = [Mode::Corrected, Mode::Paper];
    /// Name as used on the command line and in the FMU.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Corrected => "corrected",
            Mode::Paper => "paper",
        }
    }
    /// Parse a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }
}

/// Slope limiter of the second-order reconstruction (the face form, src/scheme/face.rs).
///
/// Each acts on the two one-sided slopes of a particle's characteristic field (the slopes of
/// ρ, u, p projected on the waves +c, −c and the contact, src/scheme/face.rs), s1 across the
/// face being reconstructed and s2 across its other face (at an end of the particles, where
/// there is no other face, from s2 = 2 s_c − s1 with the renormalised SPH gradient s_c), and
/// gives 0 when they differ in sign. The bounds k1, k2 of each face are 2 (the face value,
/// ℓ/2 away, may reach the neighbour's value) except at a wall face, where they are 1 (the
/// face value may reach the midpoint between the particle and its mirror image, not the
/// image's value: src/scheme/face.rs, `face_bound`); every limiter is clipped by them:
///
/// ```text
///   minmod:   sgn · min(|s1|, |s2|)
///   van_leer: 2 s1 s2 / (s1 + s2)
///   mc:       sgn · min(k1|s1|, k2|s2|, |s1 + s2|/2)      (monotonised central)
///   superbee: sgn · max(min(k1|s1|, |s2|), min(|s1|, k2|s2|))  (the contact wave of hybrid only)
///   hybrid:   per characteristic field: the two sound waves mc, or van_leer in a particle
///             inside a compressive shock (u_{i+1} < u_{i−1} and
///             |p_{i+1} − p_{i−1}| > SHOCK_PRESSURE_JUMP · min(p_{i±1})); the contact
///             (entropy) wave superbee
/// ```
///
/// MC's compressive acoustic slopes at a shock leave an odd-even entropy (density) noise
/// behind it that grows with the Courant number and does not shrink with resolution; van Leer
/// in the shock alone removes it and keeps MC's sharper rarefactions elsewhere. A contact does
/// not move in the Lagrangian frame, so the compressive superbee on its wave does not square
/// waves as it does on a grid; it narrows the contact that the dissipation of LLF and HLL
/// spreads and leaves the contact-keeping solvers as they were (measurements:
/// docs/benchmarks/second_order.md, "Default CFL and limiter").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Limiter {
    /// The most dissipative: the smaller slope.
    Minmod,
    /// Van Leer's harmonic mean.
    VanLeer,
    /// Monotonised central (the least dissipative of the three).
    Mc,
    /// MC on the sound waves (van Leer inside compressive shocks), superbee on the contact
    /// wave (the default: the smallest L1 errors at CFL 0.5 on the shock tubes, and the
    /// convergence that MC loses there).
    #[default]
    Hybrid,
}

/// Relative pressure jump |p_{i+1} − p_{i−1}| / min(p_{i+1}, p_{i−1}) above which a
/// compressed particle is inside a shock for [`Limiter::Hybrid`] (sod's shock: 2.03; a
/// 30 % jump across two particles is no smooth wave at the resolutions used).
pub const SHOCK_PRESSURE_JUMP: f64 = 0.3;

impl Limiter {
    /// All limiters, in a fixed order.
    pub const ALL: [Limiter; 4] = [Limiter::Minmod, Limiter::VanLeer, Limiter::Mc, Limiter::Hybrid];
    /// Name as used on the command line and in the FMU.
    pub fn name(self) -> &'static str {
        match self {
            Limiter::Minmod => "minmod",
            Limiter::VanLeer => "van_leer",
            Limiter::Mc => "mc",
            Limiter::Hybrid => "hybrid",
        }
    }
    /// Parse a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }
    /// The sound waves' limiter of a particle inside a compressive shock ([`Limiter::Hybrid`]:
    /// van Leer; the others are their own).
    #[inline(always)]
    pub fn in_shock(self) -> Limiter {
        match self {
            Limiter::Hybrid => Limiter::VanLeer,
            l => l,
        }
    }
    /// The limited slope of the contact (entropy) wave: superbee for [`Limiter::Hybrid`],
    /// [`Limiter::apply`] for the others; `k1`, `k2` as there.
    #[inline(always)]
    pub fn contact(self, s1: f64, s2: f64, k1: f64, k2: f64) -> f64 {
        match self {
            Limiter::Hybrid if s1 * s2 > 0.0 => {
                let (a, b) = (s1.abs(), s2.abs());
                (k1 * a).min(b).max(a.min(k2 * b)).copysign(s1)
            }
            Limiter::Hybrid => 0.0,
            l => l.apply(s1, s2, k1, k2),
        }
    }
    /// The limited slope of the one-sided slopes `s1` and `s2` (away from shocks), with the
    /// bounds `k1`, `k2` of the two faces: |slope| ≤ min(k1|s1|, k2|s2|), the factor 2 of MC
    /// and superbee. With k = 2 (every face but a wall's) the four limiters are the textbook
    /// ones bit for bit (van Leer and minmod never reach the bound); k < 2 clips them all.
    #[inline(always)]
    pub fn apply(self, s1: f64, s2: f64, k1: f64, k2: f64) -> f64 {
        if !(s1 * s2 > 0.0) {
            return 0.0;
        }
        let bound = (k1 * s1.abs()).min(k2 * s2.abs());
        let m = match self {
            Limiter::Minmod => s1.abs().min(s2.abs()),
            Limiter::VanLeer => 2.0 * s1.abs() * s2.abs() / (s1.abs() + s2.abs()),
            Limiter::Mc | Limiter::Hybrid => 0.5 * (s1 + s2).abs(),
        };
        m.min(bound).copysign(s1)
    }
}

/// Numerical parameters of the scheme.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SchemeConfig {
    /// Riemann solver of the pair interaction.
    pub solver: RiemannSolverKind,
    /// Gradient weight mode.
    pub mode: Mode,
    /// Smoothing kernel.
    pub kernel: KernelKind,
    /// Smoothing-length factor η in h_i = η v_i^{1/D}.
    pub eta: f64,
    /// Acoustic Courant number: Δt ≤ CFL · h_ij / (max(c_i, c_j) − min(0, (u_i − u_j)·e_ij)).
    pub cfl: f64,
    /// Volume-change limit: Δt ≤ volume_limit / max |(∇·u)_i|.
    pub volume_limit: f64,
    /// Order of accuracy: 1 (piecewise-constant pair states) or 2 (limited linear
    /// reconstruction with a MUSCL-Hancock half-step predictor). Both use the
    /// frame-independent face form; `paper` mode is first order only.
    pub order: u8,
    /// Slope limiter of order 2.
    pub limiter: Limiter,
}

/// Courant number of mode `paper` (the paper's pair form as published).
pub const PAPER_CFL: f64 = 0.25;
/// Volume-change limit of mode `paper`.
pub const PAPER_VOLUME_LIMIT: f64 = 0.2;

/// The product's defaults: order 2 with the contact-keeping `hllc` solver and the hybrid
/// limiter, in mode corrected, CFL 0.5 and volume limit 0.4: half the steps of CFL 0.25 / 0.2,
/// stable on every hard case at both orders (docs/benchmarks/second_order.md gives the
/// measurements behind the choice). [`SchemeConfig::first_order`] gives the first-order face
/// form's defaults.
impl Default for SchemeConfig {
    fn default() -> Self {
        SchemeConfig {
            solver: RiemannSolverKind::Hllc,
            mode: Mode::Corrected,
            kernel: KernelKind::CubicSpline,
            eta: 1.3,
            cfl: 0.5,
            volume_limit: 0.4,
            order: 2,
            limiter: Limiter::Hybrid,
        }
    }
}

impl SchemeConfig {
    /// The first-order face form with the HLL solver (mode corrected): `SchemeConfig { solver, ..SchemeConfig::first_order() }` is
    /// valid for every one of the paper's solvers; [`SchemeConfig::first_order_in`] gives it in
    /// either mode.
    pub fn first_order() -> Self {
        SchemeConfig::first_order_in(Mode::Corrected)
    }

    /// The defaults for a gradient-weight mode: [`SchemeConfig::default`] for `corrected`,
    /// [`SchemeConfig::first_order`] for `paper` (the paper's scheme is first order with its
    /// own three solvers), so that choosing the mode alone always gives a valid configuration.
    /// The paper's mode also keeps the time-step limits its scheme was published and measured
    /// with ([`PAPER_CFL`], [`PAPER_VOLUME_LIMIT`]): at the face form's CFL 0.5 its pair form
    /// loses accuracy (collision with the exact solver: L1 ρ 2.8x at N = 400).
    pub fn for_mode(mode: Mode) -> Self {
        match mode {
            Mode::Corrected => SchemeConfig::default(),
            Mode::Paper => SchemeConfig { mode, cfl: PAPER_CFL, volume_limit: PAPER_VOLUME_LIMIT, ..SchemeConfig::first_order() },
        }
    }

    /// [`SchemeConfig::first_order`] in `mode`, with that mode's time-step limits.
    pub fn first_order_in(mode: Mode) -> Self {
        SchemeConfig { solver: RiemannSolverKind::Hll, order: 1, ..SchemeConfig::for_mode(mode) }
    }

    /// Check every field against its allowed range.
    pub fn validate(&self) -> Result<()> {
        if !(self.eta.is_finite() && self.eta >= 0.8 && self.eta <= 4.0) {
            return Err(SolverError::invalid("eta", self.eta, "0.8 <= eta <= 4"));
        }
        if !(self.cfl.is_finite() && self.cfl > 0.0 && self.cfl <= 1.0) {
            return Err(SolverError::invalid("cfl", self.cfl, "0 < cfl <= 1"));
        }
        if !(self.volume_limit.is_finite() && self.volume_limit > 0.0 && self.volume_limit < 1.0) {
            return Err(SolverError::invalid("volume_limit", self.volume_limit, "0 < volume_limit < 1"));
        }
        if !(self.order == 1 || self.order == 2) {
            return Err(SolverError::invalid("order", self.order as f64, "1 or 2"));
        }
        if self.solver == RiemannSolverKind::Hllc && self.mode == Mode::Paper {
            return Err(SolverError::Unsupported(
                "solver hllc with mode paper: the paper's pair scheme has the solvers llf, hll and exact (use mode corrected for hllc)"
                    .into(),
            ));
        }
        if self.order == 2 && self.mode == Mode::Paper {
            return Err(SolverError::invalid(
                "order",
                self.order as f64,
                "1 with mode paper (the paper's scheme is first order; use mode corrected for order 2)",
            ));
        }
        Ok(())
    }

    /// Whether the step uses the frame-independent face form (src/scheme/face.rs): the
    /// `corrected` mode at both orders and with every solver. Only `mode paper` (order 1, the
    /// paper's solvers) runs the pair form with the paper's weights, whose volume row is not
    /// Galilean invariant (docs/benchmarks/hard_cases.md); it is kept as published.
    pub fn face_form(&self) -> bool {
        self.mode == Mode::Corrected
    }
}
