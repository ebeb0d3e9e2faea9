//! # sphblast
//!
//! Godunov-type Smoothed Particle Hydrodynamics for gas dynamics with strong shocks, after
//! Sirotkin & Yoh (2013), "A Smoothed Particle Hydrodynamics method with approximate Riemann
//! solvers for simulation of strong explosions" (Computers & Fluids). SPH is derived as a
//! Lagrangian finite-volume scheme: each particle i (mass m_i, volume v_i = m_i/ρ_i) carries
//! U_i = [1, ρu, ρE] per unit volume and is updated by (SY13 Eq. 11, row by row)
//!
//! ```text
//!   ρ_i^{n+1} = ρ_i^n / (1 + Δt (∇·u)_i)
//!   u_i^{n+1} = u_i^n − Δt (∇p)_i / ρ_i^n
//!   E_i^{n+1} = E_i^n − Δt (∇·(pu))_i / ρ_i^n ,        ε = E − |u|²/2,  p = p(ρ, ε)
//!   x_i^{n+1} = x_i^n + Δt u_i^{n+1}
//! ```
//!
//! with pairwise divergences (docs/method.md §3.1, the factor 2 makes them first-order consistent)
//!
//! ```text
//!   (∇·u)_i    = Σ_j v_j k_ij u*_ij   ,   (∇p)_i = Σ_j v_j k_ij p*_ij e_ij ,
//!   (∇·(pu))_i = Σ_j v_j k_ij (pu)*_ij ,   k_ij = 2 W'(r_ij, h_ij)   ("paper" mode)
//! ```
//!
//! where (u*, p*, (pu)*) is the interface flux of the Riemann problem between j (left) and
//! i (right) along e_ij = (x_i − x_j)/r_ij, from one of four solvers ([`riemann`]): LLF, HLL,
//! exact, or a contact-keeping Lagrangian HLLC (the default). Each pair flux is computed once
//! and added to both partners with opposite sign, so mass, momentum and total energy are
//! conserved to round-off. That is the paper's pair form (`Mode::Paper`, first order).
//!
//! The default scheme (`Mode::Corrected`, [`config::SchemeConfig::default`]) is its
//! Lagrangian finite-volume reading, the face form: between neighbouring particles i and
//! i + 1 lies a face whose Riemann problem gives (u*, p*, (pu)*), and a particle changes by
//! the difference of its two faces, per unit mass (planar; the radial geometries carry the
//! face areas A and the pressure source p (A_{i+½} − A_{i−½})):
//!
//! ```text
//!   m_i dV_i/dt = u*_{i+½} − u*_{i−½},   m_i du_i/dt = −(p*_{i+½} − p*_{i−½}),
//!   m_i dE_i/dt = −((pu)*_{i+½} − (pu)*_{i−½}),
//! ```
//!
//! independent of the frame (a uniform flow gives equal faces). At order 2 (the default) the
//! two face states are reconstructed linearly, limited per characteristic field and traced to
//! the half step (`scheme`'s face module; docs/method.md). Mass is exact and momentum and
//! total energy telescope, conserved to round-off.
//!
//! ## Example
//!
//! Sod's shock tube at the defaults (order 2, hllc), scored against its exact solution, then
//! 1 kg of TNT in free air with a probe at 2 m (docs/library.md has more):
//!
//! ```
//! use sphblast::config::SchemeConfig;
//! use sphblast::diagnostics::l1_errors;
//! use sphblast::probes::{BlastProbe, advance_with_probes};
//! use sphblast::scenes::{self, SceneKind, SceneParams};
//!
//! # fn main() -> Result<(), sphblast::SolverError> {
//! let scene = scenes::build(SceneKind::Sod, &SceneParams { particles: 200, ..SceneParams::for_scene(SceneKind::Sod) })?;
//! let mut sim = scene.start(SchemeConfig::default())?;
//! sim.advance_to(scene.t_end)?; // CFL substeps, landing exactly on t_end
//! let l1 = l1_errors(&sim, &scene.reference, scene.window).expect("sod has an exact reference");
//! assert!(l1.rho < 4e-3, "L1 rho {}", l1.rho); // 2.64e-3 at N = 200
//!
//! // Free air: SceneParams::for_scene gives the scene's own defaults (20 shells across the
//! // charge radius here; the tubes' 400 would cost 400x more), as the command line does.
//! let mut params = SceneParams { particles: 10, ..SceneParams::for_scene(SceneKind::FreeAir) };
//! params.blast.probe_radii = Some(vec![2.0]); // sizes the modelled range and the end time
//! let scene = scenes::build(SceneKind::FreeAir, &params)?;
//! let mut sim = scene.start(SchemeConfig::default())?;
//! let mut probes = vec![BlastProbe::new(&sim, 2.0, scene.ambient_pressure, false)?];
//! advance_with_probes(&mut sim, scene.t_end, &mut probes)?;
//! let peak = probes[0].peak_overpressure(); // Pa above ambient
//! // 1.65e5 Pa at this coarse N = 10 (0.72 of Kingery-Bulmash's 2.30e5; 0.86 at N = 20).
//! assert!((peak / 1.65e5 - 1.0).abs() < 0.1, "peak {peak} Pa");
//! # Ok(())
//! # }
//! ```
//!
//! The crate is a plain library; the command line (`sphblast`, feature `cli`, with the
//! benchmark and plotting tooling in its own modules) and the FMI 2.0 FMU (`src/fmi/`,
//! feature `fmi`) are thin layers over [`simulation::Simulation`] and [`scenes`]. Without
//! default features the library is the solver alone (docs/library.md).

#![deny(missing_docs)]
// `!(x > 0.0)` is how the code rejects NaN together with the out-of-range values; the
// lint's `partial_cmp` rewrite would hide that.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod boundary;
pub mod config;
pub mod diagnostics;
pub mod eos;
pub mod error;
#[cfg(feature = "fmi")]
pub mod fmi;
pub mod geometry;
pub mod kernel;
pub(crate) mod num;
pub mod particles;
pub mod probes;
pub mod reference;
pub mod riemann;
pub mod scenes;
mod scheme;
pub mod simulation;
pub mod state;
mod team;

pub use error::{Result, SolverError};
/// The names most programs need, in one `use sphblast::prelude::*;`: the simulation and its
/// configuration, the scenes, probes and L1 scoring, the wall sides and the error type.
pub mod prelude {
    pub use crate::boundary::{End, Side};
    pub use crate::config::{Limiter, Mode, SchemeConfig};
    pub use crate::diagnostics::{L1, l1_errors};
    pub use crate::error::{Result, SolverError};
    pub use crate::geometry::Geometry;
    pub use crate::probes::{BlastProbe, advance_with_probes};
    pub use crate::riemann::RiemannSolverKind;
    pub use crate::scenes::{self, Scene, SceneKind, SceneParams};
    pub use crate::simulation::{Simulation, WallLoad};
}

/// The linear-algebra crate of the particle vectors ([`particles::Particles`] holds
/// `nalgebra::SVector<f64, D>`), re-exported so that a hand-made [`simulation::Setup`] needs no
/// dependency of its own on a matching version.
pub use nalgebra;
