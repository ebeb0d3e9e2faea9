//! The benchmark lab of `sphblast bench`: the work-precision ladder, its analyses and its CSV
//! (binary-only: the library stays the solver).

pub mod work_precision;
