//! Reference solutions: the exact Riemann solution sampled at any (x, t), and a fine-grid
//! finite-volume solver for problems without a closed-form solution (Woodward-Colella).

pub mod finite_volume;
pub mod riemann;
