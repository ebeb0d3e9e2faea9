//! Local Lax-Friedrichs (Rusanov) flux of the Lagrangian system (SY13 Sec. 2.2).
//!
//! With one signal speed C_max = max(C_L, C_R), C_K = ρ_K c_K (= sqrt(γ p_K ρ_K) for an
//! ideal gas), raised in compression by the two-shock estimate of
//! [`SideState::wave_impedance`]:
//!
//! ```text
//!   p*    = ½(p_L + p_R)         − ½ C_max (u_R − u_L)
//!   (pu)* = ½(p_L u_L + p_R u_R) − ½ C_max (E_R − E_L)
//!   u*_V  = ½(u_L + u_R)         + ½ C_max (V_R − V_L),    V = 1/ρ
//! ```
//!
//! The volume row is our reconstruction (docs/method.md §4.2): the same Rusanov formula applied
//! to the volume equation dV/dt − du/dm = 0. No iteration, no square root beyond C.

use super::{InterfaceFlux, SideState};
use crate::num::fmax;

/// The LLF interface flux.
#[inline]
pub fn flux(l: &SideState, r: &SideState) -> InterfaceFlux {
    let compression = fmax(l.u - r.u, 0.0);
    let cmax = fmax(l.wave_impedance(compression), r.wave_impedance(compression));
    let half_c = 0.5 * cmax;
    InterfaceFlux {
        u_v: 0.5 * (l.u + r.u) + half_c * (r.tau - l.tau),
        p: 0.5 * (l.p + r.p) - half_c * (r.u - l.u),
        pu: 0.5 * (l.p * l.u + r.p * r.u) - half_c * (r.e_total - l.e_total),
        dissipation: half_c,
    }
}
