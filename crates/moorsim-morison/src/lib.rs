//! Frame structures of slender Morison members and footings in waves and
//! current: 6-DOF frequency-domain motions with iteratively linearised drag
//! and the viscous drift force, after R. Wahab (1974), *Waves induced motions
//! and drift forces on a floating structure*, NSRC TNO Report 186 S (checked
//! extraction: `shared/reference/wahab-tasai.md`, part A).
//!
//! * [`structure`]: tubes, rectangular pontoons, footings (equal-volume
//!   spheres or boxes), their discretisation into Morison elements, mass
//!   properties and hydrostatics (waterplane of the piercing tubes and the
//!   buoyancy term of the roll/pitch restoring).
//! * [`kinematics`]: linear waves at any depth, current and mass transport.
//! * [`linearise`]: the drag linearisation of one element (energy-equivalent
//!   8/(3π) and Borgman √(8/π) rules, or Wahab's RMS rule) and the mean drag.
//! * [`frequency`]: the coupled 6×6 complex solve, the linearisation
//!   iteration (regular waves and stochastic linearisation in irregular
//!   seas) and the viscous drift force.
//! * [`time_domain`]: the same structure with the full quadratic drag on the
//!   relative velocity, integrated with `moorsim-core`'s integrators (the
//!   check of the linearisation).
//! * [`hydrodb`]: filling a [`moorsim_hydro::HydroDb`].
//!
//! Conventions: ARCHITECTURE.md (SI, body axes x forward, y port, z up,
//! z = 0 the mean free surface, complex amplitudes Re{X e^{iωt}} with the wave
//! crest at G's vertical at t = 0, directions travelled towards). All
//! moments, rotations and matrices are about the centre of gravity G. See
//! `docs/theory/morison.md`.

// `!(a > b)` is used on purpose: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![allow(clippy::needless_range_loop)]

pub mod frequency;
pub mod hydrodb;
pub mod kinematics;
pub mod linearise;
pub mod structure;
pub mod time_domain;

pub use frequency::{IrregularResponse, IterationHistory, IterationSettings, MorisonModel, RegularResponse};
pub use kinematics::{Current, LinearKinematics};
pub use linearise::Linearisation;
pub use structure::{
    Element, ElementKind, Footing, Hydrostatics, MassProperties, Member, Pontoon, Structure, Tube,
};
