//! The 6-DOF time-domain model of a moored floating body: the Cummins
//! (1962) equation with radiation memory, first-order and slow-drift wave
//! loads, current, wind, viscous roll damping and any mooring element
//! (Wichers 1988 eq. 6.2.2, §2.2). See `docs/theory/time-domain.md`.
//!
//! * [`retardation`]: K(t) from B(ω), A∞ (database or Ogilvie), and the
//!   check that both rebuild A(ω), B(ω).
//! * [`state_space`]: the stable state-space fit of K per DOF pair
//!   (frequency-domain identification, Perez & Fossen 2008/2009).
//! * [`wave_loads`]: first-order wave loads from the excitation, long- and
//!   short-crested, at the relative heading and the slow position.
//! * [`model`]: the equation of motion, its frames and terms.
//! * [`line_table`]: tabulated catenary lines (bicubic Hermite) for the
//!   turret's lines in the time domain.
//! * [`simulation`]: RK4 integration with state-space or direct convolution.
//! * [`two_body`]: two bodies on a hawser (tanker + CALM buoy), each its
//!   own model, integrated together.
//! * [`post`]: the defaults of a 6-DOF analysis, the LF/WF split,
//!   harmonic fits and point kinematics of a record.
//! * [`extremes`]: peaks and the most probable maximum (Rayleigh,
//!   Weibull, Gumbel over seeds).

pub mod extremes;
pub mod line_table;
pub mod model;
pub mod post;
pub mod retardation;
pub mod simulation;
pub mod state_space;
pub mod two_body;
pub mod wave_loads;

pub use extremes::{Extremes, SpectralMoments, gaussian_maximum_mode, gaussian_maximum_sd, gumbel_mpm};
pub use line_table::{LineTableOptions, TabulatedTurret};
pub use model::{CumminsModel, CumminsOptions, MemoryMethod, MooringStep, RollDamping, SlowLoadMotion};
pub use retardation::{HighFrequencyTail, ReconstructionCheck, Retardation, RetardationOptions};
pub use simulation::{InitialState, MooringUpdate, SimulationSettings, TimeDomainRecord, simulate};
pub use state_space::{FitOptions, FitSource, FitWeighting, StateSpaceMemory};
pub use two_body::{
    BodyHawser, BuoyCurrentDrag, HawserLoad, SkirtDrag, TwoBodyModel, TwoBodyRecord, simulate_two_bodies,
};
pub use wave_loads::{DirectionalComponents, FirstOrderWaveLoads, directional_weights};

#[cfg(test)]
mod tests;
