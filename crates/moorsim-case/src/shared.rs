//! Shared inputs of a batch (issue 18 §2): the hydrodynamic databases a
//! case's solvers compute (`[analysis.bem]`), solved once and handed to
//! every run that needs the same one, instead of each run solving again.
//!
//! Each database is kept under the cache key of its solver
//! (`crate::cache`: the 128-bit FNV-1a hash of the mesh and lid after every
//! transformation, the water, the frequencies, headings, masses and solver
//! settings), as the cache's payload (`{"summary": …, "hydrodb": …}`). A
//! run takes a database only when its own solver's key is the same, so a
//! run that varies a key the database depends on (the mesh, the depth, the
//! `[analysis.bem]` table) solves its own; [`SharedDatabases::keys_of`]
//! gives a caller (the Python batch) what to group runs by.
//!
//! A run that takes a shared database writes the same files and the same
//! `summary.json` as one that solves it: both read the database back from
//! the same payload text (as a cache hit does).

use std::collections::BTreeMap;
use std::sync::Arc;

use anyhow::{Result, anyhow};

use crate::analyses;
use crate::cache::Key;
use crate::case::Case;

/// Solved databases by their solver's cache key (cheap to clone).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SharedDatabases {
    entries: Arc<BTreeMap<String, String>>,
}

impl SharedDatabases {
    /// The keys (32 hex digits each, in load-case order, without repeats) of
    /// the databases the solvers of `case` compute; empty when it computes
    /// none. Equal keys: the same database.
    pub fn keys_of(case: &Case) -> Result<Vec<String>> {
        let mut keys: Vec<String> = Vec::new();
        for lc in &case.load_cases {
            if let Some(key) = analyses::bem_database_key(case, lc)? {
                let hex = key.hex();
                if !keys.contains(&hex) {
                    keys.push(hex);
                }
            }
        }
        Ok(keys)
    }

    /// Solve every database the solvers of `case` compute, once per key
    /// (no files are written).
    pub fn solve(case: &Case) -> Result<SharedDatabases> {
        let mut entries = BTreeMap::new();
        for lc in &case.load_cases {
            let Some(key) = analyses::bem_database_key(case, lc)? else {
                continue;
            };
            if entries.contains_key(&key.hex()) {
                continue;
            }
            if let Some((key, payload)) = analyses::bem_solve_payload(case, lc)? {
                entries.insert(key.hex(), payload);
            }
        }
        Ok(SharedDatabases {
            entries: Arc::new(entries),
        })
    }

    /// The keys held, in order.
    pub fn keys(&self) -> Vec<String> {
        self.entries.keys().cloned().collect()
    }

    /// The number of databases held.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// True when none is held.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// As JSON text (an object: key → payload), to send it elsewhere (a
    /// pickle); [`SharedDatabases::from_json`] reads it back.
    pub fn to_json(&self) -> Result<String> {
        Ok(serde_json::to_string(self.entries.as_ref())?)
    }

    /// Read [`SharedDatabases::to_json`]'s text.
    pub fn from_json(text: &str) -> Result<SharedDatabases> {
        let entries: BTreeMap<String, String> = serde_json::from_str(text)
            .map_err(|e| anyhow!("shared databases: not the text SharedDatabases::to_json writes: {e}"))?;
        Ok(SharedDatabases {
            entries: Arc::new(entries),
        })
    }

    /// The payload solved for `key`, if held.
    pub(crate) fn payload(&self, key: &Key) -> Option<&str> {
        self.entries.get(&key.hex()).map(String::as_str)
    }
}

/// The number of panel-method solves made in this process so far (a batch's
/// tests count that a shared database is solved once).
pub fn bem_solve_count() -> u64 {
    analyses::bem_solve_count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn hemisphere() -> Case {
        let text = include_str!("../../../examples/bem-hemisphere.toml")
            .replace(
                "panels_around = 48, panels_polar = 16",
                "panels_around = 8, panels_polar = 3",
            )
            .replace("count = 6", "count = 2");
        Case::from_toml_str(&text, "hemisphere.toml", Path::new(".")).unwrap()
    }

    fn with(case: &Case, key: &str, value: toml::Value) -> Case {
        case.with_overrides(&[(key.to_string(), value)]).unwrap()
    }

    #[test]
    fn the_keys_follow_the_solver_inputs_only() {
        let case = hemisphere();
        let keys = SharedDatabases::keys_of(&case).unwrap();
        assert_eq!(keys.len(), 1);
        assert_eq!(keys[0].len(), 32);
        // the title is no input of the panel method; the depth and the mesh are
        assert_eq!(
            SharedDatabases::keys_of(&with(&case, "title", "x".into())).unwrap(),
            keys
        );
        for (k, v) in [
            ("environment.water_depth_m", toml::Value::Float(20.0)),
            ("body.mesh.panels_around", toml::Value::Integer(12)),
        ] {
            assert_ne!(SharedDatabases::keys_of(&with(&case, k, v)).unwrap(), keys, "{k}");
        }
    }

    #[test]
    fn a_shared_database_round_trips_and_a_run_taking_it_writes_the_same_summary() {
        let case = hemisphere();
        let shared = SharedDatabases::solve(&case).unwrap();
        assert_eq!(shared.keys(), SharedDatabases::keys_of(&case).unwrap());
        let back = SharedDatabases::from_json(&shared.to_json().unwrap()).unwrap();
        assert_eq!(back, shared);
        assert!(SharedDatabases::from_json("[1]").is_err());
        let alone = crate::run_case(&case, &crate::RunOptions::default()).unwrap();
        let options = crate::RunOptions {
            databases: back,
            ..crate::RunOptions::default()
        };
        let taken = crate::run_case(&case, &options).unwrap();
        assert_eq!(taken.summary, alone.summary);
    }
}
