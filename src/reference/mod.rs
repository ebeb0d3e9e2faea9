//! Reference solutions: the exact Riemann solution sampled at any (x, t), a fine-grid
//! finite-volume solver for problems without a closed-form solution (Woodward-Colella), the
//! exact Sedov-Taylor blast wave, the exact piston problem and the Kingery-Bulmash free-air
//! curves.

pub mod finite_volume;
pub mod kingery_bulmash;
pub mod piston;
pub mod riemann;
pub mod sedov;
