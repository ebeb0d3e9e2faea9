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
    /// Exchange particles i and j (every field).
    pub fn swap(&mut self, i: usize, j: usize) {
        self.x.swap(i, j);
        self.u.swap(i, j);
        self.m.swap(i, j);
        self.rho.swap(i, j);
        self.energy.swap(i, j);
        self.material.swap(i, j);
        self.role.swap(i, j);
    }

    /// Apply a permutation: `new[k] = old[perm[k]]`.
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
    ///
    /// In a run the particles leave their order only locally (a pair crossing in a strong
    /// collision), so the prefix is sorted in place by insertion, without allocating, as long
    /// as that takes fewer than 8 moves per particle; more disorder falls back to the full
    /// stable sort of [`Particles::sort_by_position`], as does a prefix that ends up out of
    /// order with the rest. Both give the stable order by `f64::total_cmp` (an insertion only
    /// swaps neighbours in strict order, which keeps equal keys in place), so the result is
    /// the one of the full sort.
    pub fn sort_prefix_by_position(&mut self, n: usize) -> bool {
        let k = (n + 1).min(self.len());
        if self.x[..k].windows(2).all(|w| w[0][0] <= w[1][0]) {
            return false;
        }
        let mut budget = 8 * k;
        for i in 1..k {
            let mut j = i;
            while j > 0 && self.x[j - 1][0].total_cmp(&self.x[j][0]).is_gt() {
                if budget == 0 {
                    self.stable_sort();
                    return true;
                }
                budget -= 1;
                self.swap(j - 1, j);
                j -= 1;
            }
        }
        if !self.x.windows(2).all(|w| w[0][0].total_cmp(&w[1][0]).is_le()) {
            // The prefix is out of order with the rest (a particle went past the first
            // dormant ones, or −0 and +0 met at the edge): the whole order, as the full
            // sort gives it.
            self.stable_sort();
        }
        true
    }
    /// Sort by position (stable, so the result is deterministic). Returns whether the
    /// order changed.
    pub fn sort_by_position(&mut self) -> bool {
        if self.is_sorted() {
            return false;
        }
        self.stable_sort();
        true
    }

    /// The stable sort by `f64::total_cmp` of x (allocates a permutation and new arrays).
    fn stable_sort(&mut self) {
        let mut perm: Vec<usize> = (0..self.len()).collect();
        perm.sort_by(|&a, &b| self.x[a][0].total_cmp(&self.x[b][0]));
        self.permute(&perm);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Particles at sorted positions with ties (also −0 and +0), marked by their mass.
    fn cloud(rng: &mut ChaCha8Rng, n: usize) -> Particles<1> {
        let mut p = Particles::default();
        let mut x: f64 = -0.25;
        for i in 0..n {
            if rng.random_range(0..4) != 0 {
                x += rng.random_range(0.0..0.01);
            }
            let xi = if x.abs() < 0.004 { if i % 2 == 0 { -0.0 } else { 0.0 } } else { x };
            let role = if i % 7 == 0 { Role::Frozen } else { Role::Active };
            p.push(SVector::from([xi]), SVector::from([i as f64]), i as f64, 1.0 + i as f64, 2.0 * i as f64, (i % 3) as u16, role);
        }
        p
    }

    fn bits(p: &Particles<1>) -> Vec<[u64; 6]> {
        (0..p.len())
            .map(|i| {
                [
                    p.x[i][0].to_bits(),
                    p.u[i][0].to_bits(),
                    p.m[i].to_bits(),
                    p.rho[i].to_bits(),
                    p.energy[i].to_bits(),
                    p.material[i] as u64 + (((p.role[i] == Role::Active) as u64) << 16),
                ]
            })
            .collect()
    }

    /// The in-place insertion of a prefix re-sort gives the same order as the full stable
    /// sort of the particles (which it replaced) whenever the prefix is out of order: local
    /// disorder (neighbours swapped), a particle thrown far, one past every dormant particle
    /// (the check of the whole order: the fallback), and a reversed prefix (k²/2 moves, past
    /// the budget from k = 17 on: the fallback).
    #[test]
    fn prefix_resort_matches_the_stable_sort() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for case in 0..400 {
            let n = rng.random_range(2..200);
            let mut p = cloud(&mut rng, n);
            let live = rng.random_range(1..=n);
            let k = (live + 1).min(n);
            match case % 4 {
                0 => {
                    for _ in 0..rng.random_range(1..10) {
                        let i = rng.random_range(0..k);
                        let j = (i + rng.random_range(1..4)).min(k - 1);
                        p.x.swap(i, j);
                    }
                }
                1 => {
                    let i = rng.random_range(0..k);
                    p.x[i][0] += rng.random_range(-1.0..1.0);
                }
                2 => {
                    let i = rng.random_range(0..k);
                    p.x[i][0] = p.x[n - 1][0] + 0.5;
                }
                _ => p.x[..k].reverse(),
            }
            // The reference: the full stable sort whenever the prefix is out of order.
            let mut full = p.clone();
            let changed_full = !full.x[..k].windows(2).all(|w| w[0][0] <= w[1][0]) && full.sort_by_position();
            let changed = p.sort_prefix_by_position(live);
            let (bp, bf) = (bits(&p), bits(&full));
            let first = (0..n).find(|&i| bp[i] != bf[i]);
            assert!(
                first.is_none(),
                "case {case}: n {n}, live {live}: first difference at {first:?}: {:?} / {:?}",
                first.map(|i| (p.x[i][0], p.m[i])),
                first.map(|i| (full.x[i][0], full.m[i]))
            );
            assert_eq!(changed, changed_full, "case {case}");
        }
    }
}
