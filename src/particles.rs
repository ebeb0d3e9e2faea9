//! Particle data in structure-of-arrays form.
//!
//! Each particle i has a position x_i and velocity u_i (nalgebra `SVector<f64, D>`), a mass
//! m_i (constant), a density ρ_i (evolved by the volume equation), a specific total energy
//! E_i = ε_i + |u_i|²/2, a material id and a role. Derived per step: v_i = m_i/ρ_i,
//! h_i = η v_i^{1/D}, p_i = p(ρ_i, ε_i), c_i.
//!
//! Roles: `Active` particles are updated; `Frozen` particles (buffers at free ends) keep
//! their state and only move with their velocity, acting as an undisturbed far field.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// What the scheme does with a particle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Role {
    /// Evolved by the scheme.
    Active,
    /// Buffer particle: state frozen, moves with its velocity.
    Frozen,
}

/// A set of particles, structure of arrays, kept sorted by position in 1D.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Particles<const D: usize> {
    /// Positions.
    pub x: Vec<SVector<f64, D>>,
    /// Velocities.
    pub u: Vec<SVector<f64, D>>,
    /// Masses (per unit area in planar 1D).
    pub m: Vec<f64>,
    /// Densities.
    pub rho: Vec<f64>,
    /// Specific total energies E = ε + |u|²/2.
    pub energy: Vec<f64>,
    /// Material index into the simulation's material table.
    pub material: Vec<u16>,
    /// Role of each particle.
    pub role: Vec<Role>,
}

impl<const D: usize> Particles<D> {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.m.len()
    }
    /// Whether there are no particles.
    pub fn is_empty(&self) -> bool {
        self.m.is_empty()
    }
    /// Append one particle.
    #[allow(clippy::too_many_arguments)]
    pub fn push(&mut self, x: SVector<f64, D>, u: SVector<f64, D>, m: f64, rho: f64, eps: f64, material: u16, role: Role) {
        self.energy.push(eps + 0.5 * u.norm_squared());
        self.x.push(x);
        self.u.push(u);
        self.m.push(m);
        self.rho.push(rho);
        self.material.push(material);
        self.role.push(role);
    }
    /// Specific internal energy ε_i = E_i − |u_i|²/2.
    #[inline]
    pub fn eps(&self, i: usize) -> f64 {
        self.energy[i] - 0.5 * self.u[i].norm_squared()
    }
    /// Volume v_i = m_i / ρ_i.
    #[inline]
    pub fn volume(&self, i: usize) -> f64 {
        self.m[i] / self.rho[i]
    }
    /// Number of active particles.
    pub fn active_count(&self) -> usize {
        self.role.iter().filter(|r| **r == Role::Active).count()
    }
    /// Copy particle `from` over particle `to` (compaction passes).
    pub fn move_within(&mut self, from: usize, to: usize) {
        if from != to {
            self.x[to] = self.x[from];
            self.u[to] = self.u[from];
            self.m[to] = self.m[from];
            self.rho[to] = self.rho[from];
            self.energy[to] = self.energy[from];
            self.material[to] = self.material[from];
            self.role[to] = self.role[from];
        }
    }
    /// Remove the particles of `range` (the others keep their order), in one pass.
    pub fn remove_range(&mut self, range: std::ops::Range<usize>) {
        self.x.drain(range.clone());
        self.u.drain(range.clone());
        self.m.drain(range.clone());
        self.rho.drain(range.clone());
        self.energy.drain(range.clone());
        self.material.drain(range.clone());
        self.role.drain(range);
    }
    /// Apply a permutation: new[k] = old[perm[k]].
    pub fn permute(&mut self, perm: &[usize]) {
        fn apply<T: Clone>(v: &mut Vec<T>, perm: &[usize]) {
            let old = std::mem::take(v);
            v.extend(perm.iter().map(|&k| old[k].clone()));
        }
        apply(&mut self.x, perm);
        apply(&mut self.u, perm);
        apply(&mut self.m, perm);
        apply(&mut self.rho, perm);
        apply(&mut self.energy, perm);
        apply(&mut self.material, perm);
        apply(&mut self.role, perm);
    }
}

impl Particles<1> {
    /// Whether positions are in non-decreasing order.
    pub fn is_sorted(&self) -> bool {
        self.x.windows(2).all(|w| w[0][0] <= w[1][0])
    }
    /// Sort by position if the first `min(n, len)` + 1 particles are out of order (the rest
    /// is known to be sorted and right of them, e.g. the dormant gas of an active front).
    /// Returns whether the order changed.
    pub fn sort_prefix_by_position(&mut self, n: usize) -> bool {
        let k = (n + 1).min(self.len());
        if self.x[..k].windows(2).all(|w| w[0][0] <= w[1][0]) {
            return false;
        }
        self.sort_by_position()
    }
    /// Sort by position (stable, so the result is deterministic). Returns whether the
    /// order changed.
    pub fn sort_by_position(&mut self) -> bool {
        if self.is_sorted() {
            return false;
        }
        let mut perm: Vec<usize> = (0..self.len()).collect();
        perm.sort_by(|&a, &b| self.x[a][0].total_cmp(&self.x[b][0]));
        self.permute(&perm);
        true
    }
}
