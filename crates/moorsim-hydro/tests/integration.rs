//! The integration tests of moorsim-hydro, one module per file of `tests/`, in one
//! test binary: each test binary is compiled and linked on its own, and one
//! binary instead of one per file saves minutes of CI. Run one file with
//! `cargo test -p moorsim-hydro --test integration -- FILE::`. A new test file is
//! listed here (the crate's Cargo.toml sets `autotests = false`).

#[path = "fuzz_wamit.rs"]
mod fuzz_wamit;
#[path = "simulation_inputs.rs"]
mod simulation_inputs;
#[path = "wamit_read.rs"]
mod wamit_read;
