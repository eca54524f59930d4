//! Strip theory for ships and catamarans in oblique waves (issue 5; Tasai
//! 1974, Salvesen, Tuck & Faltinsen 1970).
//!
//! - [`e1`], [`green`]: the complex exponential integral and the 2-D deep-water
//!   free-surface Green function.
//! - [`section`]: section contours from offsets, Lewis forms (with the validity
//!   range checked) and multi-parameter close-fit conformal mappings.
//! - [`frank`]: the Frank close-fit source method for one section or a twin
//!   (catamaran) section solved as one 2-D problem: added mass, damping and
//!   exciting forces (Froude–Krylov + diffraction by the Haskind relation) in
//!   sway, heave and roll; optional irregular-frequency removal (interior
//!   water-line lid), the ω → ∞ / rigid-lid limits, and the directly solved
//!   diffraction problem for per-hull exciting forces.
//! - [`ikeda`]: Ikeda's friction, eddy, lift and bilge-keel roll damping
//!   (Himeno 1981), and its catamaran form (demihull terms + heave cross-flow drag).
//! - [`motions`]: STF strip integration with forward speed, RAOs, vertical
//!   loads, added resistance, catamaran cross-deck loads (zero and forward speed).
//! - [`ursell`]: Ursell's multipole solution for the semicircle (the
//!   independent reference for the Frank method).
//!
//! Conventions are those of ARCHITECTURE.md: SI, body axes x forward, y port,
//! z up, harmonic quantities Re{X e^{iωt}}, wave headings = direction the waves
//! travel towards (180° = head seas).

// `!(x > 0.0)` is the NaN-rejecting validation idiom used throughout.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod e1;
pub mod frank;
pub mod green;
pub mod hull;
pub mod ikeda;
pub mod motions;
pub mod section;
pub mod spectra;
pub mod ursell;
