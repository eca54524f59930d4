//! Low forward speed to first order in τ = Uω/g (Wichers 1988 §2.6 and
//! Appendix; Hermans & Huijsmans): the same zero-speed influence matrix, a
//! second solve with a modified right-hand side, and the wave drift damping
//! B₁ = −∂F̄/∂U from the mean drift at speeds ±U (docs/theory/bem.md §7).
//!
//! * [`double_body`]: the double-body basis flow φ̄ (rigid wall z = 0), its
//!   velocity, second derivatives and m-terms.
//! * [`free_surface_forcing`]: the double-body flow's free-surface terms of
//!   A.25 as a source sheet on z = 0 (the O(τ) right-hand side's forcing).
//! * `green_o_tau`: the O(τ) part G₁ of the source potential.
//! * [`solve`]: the O(τ) radiation/diffraction solve, A(U), B(U), X(U), RAOs.
//! * [`low_speed_drift`]: the near-field mean drift at speed U (D/Dt = ∂_t − U∂ₓ)
//!   and B₁ by the central difference of ±U.
//! * [`mean_second_order`]: the steady second-order potential's hull
//!   pressure −ρW·∇φ̄⁽²⁾ (O(U)) that the near field adds about the double body.
//! * [`far_field`]: the same mean drift and B₁ by the momentum flux through a
//!   control surface in the moving frame (the independent check).
//! * [`sway_velocity`]: the derivatives of a slow sway velocity (`velocity_dof`
//!   1) by the same solve on the body turned by −90° about z.
//! * [`database`]: the tables of both for a body's `HydroDb`.

pub mod database;
pub mod double_body;
pub mod far_field;
pub mod free_surface_forcing;
pub(crate) mod green_o_tau;
pub mod low_speed_drift;
pub mod mean_second_order;
pub mod solve;
pub mod sway_velocity;
#[cfg(test)]
pub(crate) mod test_bodies;

pub use database::{add_wave_drift_damping, wave_drift_damping_tables};
pub use double_body::{BasisFlow, DoubleBodyFlow, double_body_flow};
pub use far_field::{LowSpeedFarDrift, mean_drift_low_speed_far, wave_drift_damping_far};
pub use free_surface_forcing::FreeSurfaceMesh;
pub use low_speed_drift::{
    LowSpeedDrift, PANEL_LOW_SPEED, WaveDriftDamping, low_speed_method, mean_drift_low_speed,
    wave_drift_damping, wave_drift_damping_table,
};
pub use mean_second_order::{SteadySecondOrderB1, steady_second_order_b1};
pub use solve::{
    LowSpeedFrequency, basis_flow, encounter_frequency, solve_low_speed, solve_low_speed_given_flow,
};
pub use sway_velocity::{
    sway_wave_drift_damping, sway_wave_drift_damping_far, sway_wave_drift_damping_table,
};
