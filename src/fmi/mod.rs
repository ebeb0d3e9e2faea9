//! FMI 2.0 Co-Simulation adapter: `SphBlast.fmu`.
//!
//! A thin layer over the public solver API ([`crate::scenes`], [`crate::simulation`]); no
//! physics lives here. One call of `fmi2DoStep(t, h)` goes
//!
//! ```text
//!   exports::fmi2DoStep            C ABI; guard: null/magic check, busy flag, state table,
//!     └ instance::Body::do_step    catch_unwind, sticky error; time check, stop time, copy of
//!                                  the run (for fmi2Discard)
//!         └ model::Run::step       charge-energy rise, wall velocity
//!             └ probes::advance_with_gauges(sim, t + h, probes, wall)
//!                                  charge-energy rise as heating over the step; every probe
//!                                  (peak, arrival, positive phase, impulse) is updated after
//!                                  every substep (Simulation::advance_to_with's observer)
//! ```
//!
//! | file | what |
//! |---|---|
//! | [`types`] | hand-written FMI 2.0 C types |
//! | [`variables`] | THE table of variables (names, VRs, types, starts, ranges, units) |
//! | [`model_description`] | `modelDescription.xml` and the GUID, from the table |
//! | [`model`] | parameter values, the running scene, probes, outputs (no FFI) |
//! | [`instance`] | state machine, logger bridge, thread pool, the operations |
//! | [`state`] | serialized FMU states |
//! | [`exports`] | the 44 exported `fmi2*` functions |

pub mod exports;
pub mod instance;
pub mod model;
pub mod model_description;
pub mod state;
pub mod types;
pub mod variables;

#[cfg(test)]
mod tests;
