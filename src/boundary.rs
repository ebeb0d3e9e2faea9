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

    /// The end on `side`.
    pub fn end(&self, side: Side) -> End {
        match side {
            Side::Left => self.left,
            Side::Right => self.right,
        }
    }

    /// The end on `side`, to change.
    pub fn end_mut(&mut self, side: Side) -> &mut End {
        match side {
            Side::Left => &mut self.left,
            Side::Right => &mut self.right,
        }
    }
}

/// Which end of the domain a wall query or command is about: the left (smallest x; in radial
/// geometry the centre r = 0, which cannot move) or the right (largest x or r: the charge
/// tube's far wall, the free-air wall at standoff, the piston scene's wall is the left one).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Side {
    /// The end at the smallest x (or r).
    Left,
    /// The end at the largest x (or r).
    Right,
}

impl Side {
    /// 0 for the left end, 1 for the right: the index of the end in the two-element arrays of
    /// [`crate::simulation::Simulation::end_fluxes`].
    pub fn index(self) -> usize {
        match self {
            Side::Left => 0,
            Side::Right => 1,
        }
    }
}
