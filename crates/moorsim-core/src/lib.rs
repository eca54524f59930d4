//! Shared numerics of moorsim.
//!
//! Everything here is physics-agnostic plumbing that the model crates share:
//! the error type ([`error`]), unit conversions of the thesis' technical system
//! ([`units`]), the water environment ([`environment`]), tabulated functions
//! and interpolation ([`interp`]), quadrature ([`quadrature`]), numeric CSV
//! tables ([`table_io`]), statistics of records ([`stats`]), spectral
//! estimation from records ([`spectral`]), small dense linear algebra
//! ([`linalg`]) and the ODE integrators ([`integrator`]).

pub mod environment;
pub mod error;
pub mod integrator;
pub mod interp;
pub mod linalg;
pub mod quadrature;
pub mod regular_file;
pub mod spectral;
pub mod stats;
pub mod table_io;
pub mod units;

pub use environment::{SpectralDensity, Water, WaterDepth};
pub use error::{Error, Result};
pub use regular_file::{DEFAULT_MAX_DATA_FILE_BYTES, read_regular_file, read_regular_text};
