//! Boundary conditions at the two ends of a 1D domain.
//!
//! * [`End::Free`]: the particle set ends; scenes put frozen buffer particles
//!   ([`crate::particles::Role::Frozen`]) there, wide enough that no wave reaches them.
//! * [`End::Wall`]: a reflecting wall at `position` moving with `velocity`, enforced by mirror
//!   ghosts: a real particle k near the wall gets a ghost at 2x_w − x_k with velocity
//!   2u_w − u_k and the same ρ, ε. The pair flux between a real particle and a ghost acts on
//!   the real particle only; it is the wall force (and, for a moving wall, the wall work),
//!   booked in the conservation ledger.

use serde::{Deserialize, Serialize};

/// One end of the domain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum End {
    /// Free end (buffer particles or vacuum).
    Free,
    /// Reflecting wall.
    Wall {
        /// Current wall position.
        position: f64,
        /// Wall velocity (moves the wall; two-way coupling input).
        velocity: f64,
    },
}

impl End {
    /// A wall at rest at `position`.
    pub fn wall(position: f64) -> Self {
        End::Wall { position, velocity: 0.0 }
    }
}

/// The two ends of a 1D domain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Boundaries {
    /// Left end (smallest x).
    pub left: End,
    /// Right end (largest x).
    pub right: End,
}

impl Boundaries {
    /// Free at both ends.
    pub fn free() -> Self {
        Boundaries { left: End::Free, right: End::Free }
    }
}
