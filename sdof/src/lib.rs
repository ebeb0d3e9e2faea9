//! `Sdof.fmu`: the single-degree-of-freedom structure of blast design practice
//! (UFC 3-340-02, Biggs), elastic-perfectly-plastic, as an FMI 2.0 Co-Simulation FMU to be
//! coupled with `SphBlast.fmu` (`pressure` in, `velocity` out as its `wall_velocity`).
//! The physics and its exact integration are in [`model`]; the FMI layer in `fmi` (feature
//! `fmi`, on by default), the variable table in [`variables`] and the XML in
//! [`model_description`]. See docs/sdof.md.

#[cfg(feature = "fmi")]
pub mod fmi;
pub mod model;
pub mod model_description;
pub mod variables;
