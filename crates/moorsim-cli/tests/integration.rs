//! The integration tests of moorsim-cli, one module per file of `tests/`, in one
//! test binary: each test binary is compiled and linked on its own, and one
//! binary instead of one per file saves minutes of CI. Run one file with
//! `cargo test -p moorsim-cli --test integration -- FILE::`. A new test file is
//! listed here (the crate's Cargo.toml sets `autotests = false`).

/// Helpers shared by the files (each takes it with `use crate::common;`).
mod common;

#[path = "bem.rs"]
mod bem;
#[path = "cache.rs"]
mod cache;
#[path = "calm_6dof_case.rs"]
mod calm_6dof_case;
#[path = "chain.rs"]
mod chain;
#[path = "cli.rs"]
mod cli;
#[path = "cummins_case.rs"]
mod cummins_case;
#[path = "hydrodb_seam.rs"]
mod hydrodb_seam;
#[path = "mooring.rs"]
mod mooring;
#[path = "morison.rs"]
mod morison;
#[path = "mutations.rs"]
mod mutations;
#[path = "reproducible.rs"]
mod reproducible;
#[path = "safety.rs"]
mod safety;
#[path = "spm.rs"]
mod spm;
#[path = "spm_drift_damping.rs"]
mod spm_drift_damping;
#[path = "strip.rs"]
mod strip;
#[path = "surge_hydrodb.rs"]
mod surge_hydrodb;
