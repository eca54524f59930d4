//! moorsim-bem: a 3-D linear potential-flow panel method (issue 4 §2).
//!
//! * [`special`]: e^z E₁(z), Struve functions, Gauss–Legendre rules.
//! * [`green`]: free-surface Green functions (wave parts) and gradients,
//!   infinite depth ([`green::deep`]) and finite depth ([`green::finite`]).
//! * [`rankine`]: exact 1/r integrals over flat panels (Hess & Smith, Newman 1986).
//! * [`body`]: the panelled body with symmetry images and the lid.
//! * [`solver`]: assembly and LU solution of the source formulation.
//! * [`iterative`], [`preconditioner`]: block GMRES for large systems and its
//!   block-Jacobi preconditioner.
//! * [`analysis`]: per-frequency coefficients, excitation, RAOs, HydroDb.
//! * [`drift`]: far-field and near-field mean drift forces.
//! * [`lid`]: the default irregular-frequency lid (depth, panel size, its
//!   edge inside the waterline) that the case files and Python build.
//! * [`forward_speed`]: low forward speed to O(τ), τ = Uω/g (Wichers 1988
//!   §2.6): the O(τ) Green function and the second solve with the zero-speed
//!   operator ([`forward_speed::solve_low_speed`]; deep water), the near-field
//!   drift at ±U and the wave drift damping B₁ ([`forward_speed::wave_drift_damping`];
//!   a database's tables by [`forward_speed::add_wave_drift_damping`]).
//! * [`cost`]: the memory and work of one frequency before it is solved
//!   ([`frequency_cost`]: peak bytes of the dense matrices, Green-function
//!   pairs, LU flops, from the panel count, symmetry, formulation and drift
//!   options), so that a caller can refuse up front a mesh that does not fit.
//!   The big matrices are allocated fallibly: a size that cannot be had is an
//!   `Err` saying how many bytes were needed, not a panic or an abort.
//!
//! Conventions (ARCHITECTURE.md): SI, body axes x forward, y port, z up, the
//! free surface z = 0, complex amplitudes Re{X e^{iωt}} (WAMIT's convention),
//! wave directions = direction of travel (180° head seas), reference point =
//! the mesh origin. See `docs/theory/bem.md`.

// `!(a > b)` rejects NaN on purpose.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// 6×6 and panel index loops read like the equations.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod body;
pub mod control_surface;
pub mod cost;
pub mod drift;
pub mod edge_refinement;
pub mod forward_speed;
pub mod green;
pub mod hmatrix;
pub mod iterative;
pub(crate) mod kochin;
pub mod lid;
pub mod preconditioner;
pub mod rankine;
pub mod solver;
pub mod special;

pub use analysis::{Analysis, AnalysisSpec, FrequencyResult, run, solve_frequency};
pub use body::BemBody;
pub use cost::{FrequencyCost, SolveSize, frequency_cost};
pub use solver::{Compression, FreeSurface, SolverSettings};
