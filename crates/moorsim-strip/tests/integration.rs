//! The integration tests of moorsim-strip, one module per file of `tests/`, in one
//! test binary: each test binary is compiled and linked on its own, and one
//! binary instead of one per file saves minutes of CI. Run one file with
//! `cargo test -p moorsim-strip --test integration -- FILE::`. A new test file is
//! listed here (the crate's Cargo.toml sets `autotests = false`).

#[path = "motions.rs"]
mod motions;
#[path = "published_sections.rs"]
mod published_sections;
#[path = "sections.rs"]
mod sections;
#[path = "spectra.rs"]
mod spectra;
