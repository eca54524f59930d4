//! Free-surface Green functions (wave parts) for infinite and finite depth.

pub mod deep;
pub mod finite;
pub mod finite_table;
