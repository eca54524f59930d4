//! The integration tests of moorsim-morison, one module per file of `tests/`, in one
//! test binary: each test binary is compiled and linked on its own, and one
//! binary instead of one per file saves minutes of CI. Run one file with
//! `cargo test -p moorsim-morison --test integration -- FILE::`. A new test file is
//! listed here (the crate's Cargo.toml sets `autotests = false`).

#[path = "frequency_domain.rs"]
mod frequency_domain;
#[path = "panel_method.rs"]
mod panel_method;
#[path = "time_domain.rs"]
mod time_domain;
