//! The integration tests of moorsim-mesh, one module per file of `tests/`, in one
//! test binary: each test binary is compiled and linked on its own, and one
//! binary instead of one per file saves minutes of CI. Run one file with
//! `cargo test -p moorsim-mesh --test integration -- FILE::`. A new test file is
//! listed here (the crate's Cargo.toml sets `autotests = false`).

#[path = "fuzz_mesh.rs"]
mod fuzz_mesh;
#[path = "tanker.rs"]
mod tanker;
