//! Exact self-similar solution of the ideal-gas Riemann problem, sampled at (x, t)
//! (Toro 2009, §4.5 and §4.6), with possibly different γ on the two sides.
//!
//! # Equations
//!
//! The star state (p*, u*) comes from [`crate::riemann::exact::star_state`] with tolerance
//! [`REFERENCE_TOLERANCE`] (1e-12). With s = (x − x0)/t, c_K = sqrt(γ_K p_K/ρ_K),
//! a_K = 2c_K/(γ_K − 1), z_K = (γ_K − 1)/(2γ_K), the solution left of the contact (s ≤ u*) is
//!
//! ```text
//!   left shock (p* > p_L):   S_L = u_L − Q_L/ρ_L,   Q_L = sqrt((p* + B_L)/A_L)
//!                            (= u_L − c_L sqrt((γ_L+1)/(2γ_L) p*/p_L + (γ_L−1)/(2γ_L)))
//!                            W = W_L for s < S_L, (ρ*_L, u*, p*) for S_L ≤ s ≤ u*,
//!                            ρ*_L = ρ_L (p* + g_L p_L)/(g_L p* + p_L),  g_L = (γ_L−1)/(γ_L+1)
//!   left rarefaction:        head S_HL = u_L − c_L, tail S_TL = u* − c_L (p*/p_L)^z_L,
//!                            ρ*_L = ρ_L (p*/p_L)^(1/γ_L); inside the fan
//!                            c = 2/(γ_L+1) [c_L + ½(γ_L−1)(u_L − s)],
//!                            u = 2/(γ_L+1) [c_L + ½(γ_L−1) u_L + s],
//!                            ρ = ρ_L (c/c_L)^(2/(γ_L−1)),   p = p_L (c/c_L)^(2γ_L/(γ_L−1))
//! ```
//!
//! and mirrored on the right (S_R = u_R + Q_R/ρ_R; fan head u_R + c_R, tail
//! u* + c_R (p*/p_R)^z_R, c = 2/(γ_R+1)[c_R − ½(γ_R−1)(u_R − s)],
//! u = 2/(γ_R+1)[−c_R + ½(γ_R−1)u_R + s]).
//!
//! Vacuum (Toro §4.6): if vacuum is generated (a_L + a_R ≤ u_R − u_L) the left fan runs from
//! u_L − c_L to the front u_L + a_L, the right fan from u_R − a_R to u_R + c_R, and the gap
//! is vacuum. If the right side is vacuum (ρ_R = 0), the left fan runs from u_L − c_L to
//! u_L + a_L and is followed by vacuum; a vacuum left side is the mirror image.
//!
//! Each region reports ε = p/((γ_K − 1) ρ) with the γ of the side its gas came from.
//! **In vacuum** ρ = p = ε = 0 and u = s = (x − x0)/t, the speed of a front that would pass
//! through x at time t: this is continuous with the fan velocity at both vacuum fronts
//! (a fan's velocity equals its front speed there). For t ≤ 0 the initial state is
//! returned (left for x < x0, right for x ≥ x0; a vacuum side reports its own u).
//!
//! # Caching
//!
//! [`ExactRiemann::new`] solves the star problem once and stores the wave pattern
//! ([`RiemannSolution`]) with the data it was solved for; if the public fields are changed
//! afterwards, [`ExactRiemann::solution`] notices the mismatch and re-solves (correct,
//! but then each call solves again). Serialisation writes only `left`, `right`, `x0`;
//! deserialisation re-solves.

use crate::riemann::exact::{
    GasSide, REFERENCE_TOLERANCE, StarState, escape_speed, rarefaction_star_sound_speed, shock_mass_flux, star_density, star_state,
};
use crate::state::Primitive;
use serde::{Deserialize, Serialize};

/// A Riemann problem with its diaphragm at `x0` at time 0.
///
/// Construct with [`ExactRiemann::new`] (the struct holds a private cache of the solved
/// wave pattern, so it cannot be built with a struct literal).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(from = "ExactRiemannData", into = "ExactRiemannData")]
pub struct ExactRiemann {
    /// Left state.
    pub left: GasSide,
    /// Right state.
    pub right: GasSide,
    /// Initial diaphragm position.
    pub x0: f64,
    /// The wave pattern, solved for `solution.left`, `solution.right`.
    solution: RiemannSolution,
}

/// Serialised form of [`ExactRiemann`] (the cache is not stored).
#[derive(Serialize, Deserialize, Clone, Copy)]
struct ExactRiemannData {
    left: GasSide,
    right: GasSide,
    x0: f64,
}

impl From<ExactRiemannData> for ExactRiemann {
    fn from(d: ExactRiemannData) -> Self {
        ExactRiemann::new(d.left, d.right, d.x0)
    }
}

impl From<ExactRiemann> for ExactRiemannData {
    fn from(e: ExactRiemann) -> Self {
        ExactRiemannData { left: e.left, right: e.right, x0: e.x0 }
    }
}

impl ExactRiemann {
    /// The problem (left | right) with the diaphragm at `x0`; solves the star state.
    pub fn new(left: GasSide, right: GasSide, x0: f64) -> Self {
        ExactRiemann { left, right, x0, solution: RiemannSolution::new(left, right) }
    }

    /// The solved wave pattern (cached; re-solved if `left`/`right` were modified).
    pub fn solution(&self) -> RiemannSolution {
        if self.solution.left == self.left && self.solution.right == self.right {
            self.solution
        } else {
            RiemannSolution::new(self.left, self.right)
        }
    }

    /// The star state (p*, u*).
    pub fn star(&self) -> StarState {
        self.solution().star
    }

    /// The exact state at (x, t); for t <= 0 the initial state.
    pub fn sample(&self, x: f64, t: f64) -> Primitive {
        let sol = self.solution();
        if t > 0.0 {
            sol.sample_self_similar((x - self.x0) / t)
        } else if x < self.x0 {
            side_primitive(&self.left)
        } else {
            side_primitive(&self.right)
        }
    }

    /// Speeds of the leftmost and rightmost waves (lab frame), e.g. to size domains.
    ///
    /// Leftmost: the left shock speed or the left fan head u_L − c_L (for a vacuum left
    /// side: the vacuum front u_R − a_R of the right fan); rightmost mirrored. (0, 0) if
    /// both sides are vacuum.
    pub fn extreme_wave_speeds(&self) -> (f64, f64) {
        self.solution().extreme_wave_speeds()
    }
}

/// One of the two nonlinear waves of the solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Wave {
    /// A shock moving at `speed`.
    Shock {
        /// Shock speed.
        speed: f64,
    },
    /// A rarefaction fan between `head` (the edge facing the undisturbed state) and
    /// `tail` (the edge facing the star region or the vacuum).
    Rarefaction {
        /// Speed of the head.
        head: f64,
        /// Speed of the tail (a vacuum front if the solution contains vacuum).
        tail: f64,
    },
    /// No wave (this side is vacuum).
    None,
}

/// The solved self-similar wave pattern of a Riemann problem (independent of x0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RiemannSolution {
    /// Left state.
    pub left: GasSide,
    /// Right state.
    pub right: GasSide,
    /// Star pressure and velocity (p* = 0 with `vacuum` set if the solution has vacuum).
    pub star: StarState,
    /// Density left of the contact, ρ*_L (0 with vacuum).
    pub rho_star_left: f64,
    /// Density right of the contact, ρ*_R (0 with vacuum).
    pub rho_star_right: f64,
    /// The left-facing wave.
    pub left_wave: Wave,
    /// The right-facing wave.
    pub right_wave: Wave,
    c_left: f64,
    c_right: f64,
}

impl RiemannSolution {
    /// Solve (left | right) to relative tolerance [`REFERENCE_TOLERANCE`].
    pub fn new(left: GasSide, right: GasSide) -> Self {
        let star = star_state(&left, &right, REFERENCE_TOLERANCE);
        let c_left = left.sound_speed();
        let c_right = right.sound_speed();
        let (left_wave, right_wave, rho_star_left, rho_star_right);
        if star.vacuum {
            rho_star_left = 0.0;
            rho_star_right = 0.0;
            left_wave =
                if left.is_vacuum() { Wave::None } else { Wave::Rarefaction { head: left.u - c_left, tail: left.u + escape_speed(&left) } };
            right_wave = if right.is_vacuum() {
                Wave::None
            } else {
                Wave::Rarefaction { head: right.u + c_right, tail: right.u - escape_speed(&right) }
            };
        } else {
            let p = star.p;
            rho_star_left = star_density(&left, p);
            rho_star_right = star_density(&right, p);
            left_wave = if p > left.p {
                Wave::Shock { speed: left.u - shock_mass_flux(&left, p) / left.rho }
            } else {
                Wave::Rarefaction { head: left.u - c_left, tail: star.u - rarefaction_star_sound_speed(&left, p) }
            };
            right_wave = if p > right.p {
                Wave::Shock { speed: right.u + shock_mass_flux(&right, p) / right.rho }
            } else {
                Wave::Rarefaction { head: right.u + c_right, tail: star.u + rarefaction_star_sound_speed(&right, p) }
            };
        }
        RiemannSolution { left, right, star, rho_star_left, rho_star_right, left_wave, right_wave, c_left, c_right }
    }

    /// Speeds of the leftmost and rightmost wave fronts (see
    /// [`ExactRiemann::extreme_wave_speeds`]).
    pub fn extreme_wave_speeds(&self) -> (f64, f64) {
        let fronts = self.wave_fronts();
        match (fronts.first(), fronts.last()) {
            (Some(&a), Some(&b)) => (a, b),
            _ => (0.0, 0.0),
        }
    }

    /// All speeds s at which the solution is discontinuous or has a kink, ascending:
    /// shock speeds, fan heads and tails, the contact u* (not present with vacuum).
    pub fn wave_fronts(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(5);
        match self.left_wave {
            Wave::Shock { speed } => v.push(speed),
            Wave::Rarefaction { head, tail } => {
                v.push(head);
                v.push(tail);
            }
            Wave::None => {}
        }
        if !self.star.vacuum {
            v.push(self.star.u);
        }
        match self.right_wave {
            Wave::Shock { speed } => v.push(speed),
            Wave::Rarefaction { head, tail } => {
                v.push(tail);
                v.push(head);
            }
            Wave::None => {}
        }
        v
    }

    /// The state at the similarity coordinate s = (x − x0)/t (t > 0).
    pub fn sample_self_similar(&self, s: f64) -> Primitive {
        let (l, r) = (&self.left, &self.right);
        if self.star.vacuum {
            if let Wave::Rarefaction { head, tail } = self.left_wave {
                if s <= head {
                    return side_primitive(l);
                }
                if s < tail {
                    return left_fan(l, self.c_left, s);
                }
            }
            if let Wave::Rarefaction { head, tail } = self.right_wave {
                if s >= head {
                    return side_primitive(r);
                }
                if s > tail {
                    return right_fan(r, self.c_right, s);
                }
            }
            return Primitive { rho: 0.0, u: s, p: 0.0, eps: 0.0 };
        }
        let (p, u) = (self.star.p, self.star.u);
        if s <= u {
            let star = Primitive { rho: self.rho_star_left, u, p, eps: p / ((l.gamma - 1.0) * self.rho_star_left) };
            match self.left_wave {
                Wave::Shock { speed } => {
                    if s < speed {
                        side_primitive(l)
                    } else {
                        star
                    }
                }
                Wave::Rarefaction { head, tail } => {
                    if s <= head {
                        side_primitive(l)
                    } else if s >= tail {
                        star
                    } else {
                        left_fan(l, self.c_left, s)
                    }
                }
                Wave::None => star,
            }
        } else {
            let star = Primitive { rho: self.rho_star_right, u, p, eps: p / ((r.gamma - 1.0) * self.rho_star_right) };
            match self.right_wave {
                Wave::Shock { speed } => {
                    if s > speed {
                        side_primitive(r)
                    } else {
                        star
                    }
                }
                Wave::Rarefaction { head, tail } => {
                    if s >= head {
                        side_primitive(r)
                    } else if s <= tail {
                        star
                    } else {
                        right_fan(r, self.c_right, s)
                    }
                }
                Wave::None => star,
            }
        }
    }
}

/// The undisturbed state of one side (vacuum: ρ = p = ε = 0 and the side's own u).
fn side_primitive(g: &GasSide) -> Primitive {
    if g.is_vacuum() {
        Primitive { rho: 0.0, u: g.u, p: 0.0, eps: 0.0 }
    } else {
        Primitive { rho: g.rho, u: g.u, p: g.p, eps: g.internal_energy() }
    }
}

/// Inside a fan, from the local sound speed c_f (fraction q = c_f/c_K of the side's c).
fn fan_state(g: &GasSide, c: f64, q: f64, u: f64) -> Primitive {
    let q = q.max(0.0);
    let gm1 = g.gamma - 1.0;
    let rho = g.rho * q.powf(2.0 / gm1);
    let p = g.p * q.powf(2.0 * g.gamma / gm1);
    // ε = c_f²/(γ(γ−1)) in a fan (isentropic), equal to p/((γ−1)ρ).
    let cf = c * q;
    Primitive { rho, u, p, eps: cf * cf / (g.gamma * gm1) }
}

fn left_fan(g: &GasSide, c: f64, s: f64) -> Primitive {
    let k = 2.0 / (g.gamma + 1.0);
    let gm1 = g.gamma - 1.0;
    let cf = k * (c + 0.5 * gm1 * (g.u - s));
    let u = k * (c + 0.5 * gm1 * g.u + s);
    fan_state(g, c, cf / c, u)
}

fn right_fan(g: &GasSide, c: f64, s: f64) -> Primitive {
    let k = 2.0 / (g.gamma + 1.0);
    let gm1 = g.gamma - 1.0;
    let cf = k * (c - 0.5 * gm1 * (g.u - s));
    let u = k * (-c + 0.5 * gm1 * g.u + s);
    fan_state(g, c, cf / c, u)
}
