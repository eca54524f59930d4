//! The analyses a case can request, one module each, named as the
//! `[analysis.*]` table and as the object in `summary.json`.

mod bem;
mod build;
mod cummins;
mod decay;
mod mooring;
mod morison;
mod spm;
mod strip;
mod surge_spectral;
mod surge_time;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use anyhow::Result;
use moorsim_hydro::HydroDb;
use serde_json::Value;

use crate::case::schema::AnalysisTables;
use crate::case::{Case, LoadCase};

/// One kind of analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AnalysisKind {
    SurgeSpectral,
    SurgeTime,
    Decay,
    Equilibrium,
    Stability,
    Simulate,
    StabilityMap,
    Bem,
    Strip,
    Morison,
    Mooring,
    Cummins,
}

impl AnalysisKind {
    /// The `[analysis.NAME]` table name and `summary.json` key.
    pub fn name(self) -> &'static str {
        match self {
            AnalysisKind::SurgeSpectral => "surge_spectral",
            AnalysisKind::SurgeTime => "surge_time",
            AnalysisKind::Decay => "decay",
            AnalysisKind::Equilibrium => "equilibrium",
            AnalysisKind::Stability => "stability",
            AnalysisKind::Simulate => "simulate",
            AnalysisKind::StabilityMap => "stability_map",
            AnalysisKind::Bem => "bem",
            AnalysisKind::Strip => "strip",
            AnalysisKind::Morison => "morison",
            AnalysisKind::Mooring => "mooring",
            AnalysisKind::Cummins => "cummins",
        }
    }
}

/// The analyses present in a load case, in a fixed order: the solvers that
/// produce hydrodynamic data first, then the analyses that use it.
pub fn requested(tables: &AnalysisTables) -> Vec<AnalysisKind> {
    use AnalysisKind::*;
    let present = [
        (Bem, tables.bem.is_some()),
        (Strip, tables.strip.is_some()),
        (Morison, tables.morison.is_some()),
        (SurgeSpectral, tables.surge_spectral.is_some()),
        (SurgeTime, tables.surge_time.is_some()),
        (Decay, tables.decay.is_some()),
        (Equilibrium, tables.equilibrium.is_some()),
        (Stability, tables.stability.is_some()),
        (Simulate, tables.simulate.is_some()),
        (StabilityMap, tables.stability_map.is_some()),
        (Mooring, tables.mooring.is_some()),
        (Cummins, tables.cummins.is_some()),
    ];
    present.into_iter().filter(|(_, p)| *p).map(|(k, _)| k).collect()
}

/// What the analyses of one run share: the cache folder of computed
/// databases, and the database each load case's solver produced, which the
/// simulation analyses of that load case read (issue 13 §3).
#[derive(Debug, Default)]
pub struct Session {
    /// `.OUT.cache` beside the output folder (`crate::cache`); None: no cache.
    pub cache_dir: Option<PathBuf>,
    /// Load case name → the database its `[analysis.bem]` computed.
    databases: HashMap<String, HydroDb>,
}

impl Session {
    pub fn new(cache_dir: Option<PathBuf>) -> Self {
        Session {
            cache_dir,
            databases: HashMap::new(),
        }
    }

    /// The database computed in this run for `load_case`, if a solver of
    /// that load case produced one.
    pub fn database(&self, load_case: &LoadCase) -> Option<&HydroDb> {
        self.databases.get(&load_case.name)
    }
}

/// The database the SPM analyses of `load_case` read: the one `[vessel]`
/// names (`hydrodb`, `wamit`, `capytaine`), or the one a solver of this load
/// case computed (`computed`); not both.
pub(crate) fn database(
    case: &Case,
    load_case: &LoadCase,
    computed: Option<&HydroDb>,
) -> Result<Option<HydroDb>> {
    let db = match (computed, spm::vessel_hydrodb(case, load_case)?) {
        (Some(_), Some(_)) => return Err(case.key_error(
            load_case,
            "vessel",
            "the case computes its hydrodynamic database ([analysis.bem]): leave out `hydrodb`, `wamit` and \
             `capytaine`, or the [analysis.bem] table",
        )),
        (Some(db), None) => Some(db.clone()),
        (None, db) => db,
    };
    if let Some(db) = &db {
        let water = build::water(case, load_case)?;
        build::at(
            case,
            load_case,
            "environment.water_depth_m",
            moorsim_hydro::check_water_depth(db, water.depth),
        )?;
    }
    Ok(db)
}

/// Run one analysis of one load case, writing its files into `dir`;
/// returns its `summary.json` object. A solver's database is kept in
/// `session` for the analyses of the same load case that follow it
/// ([`requested`] orders solvers first).
pub fn run(
    kind: AnalysisKind,
    case: &Case,
    load_case: &LoadCase,
    dir: &Path,
    session: &mut Session,
) -> Result<Value> {
    let computed = session.database(load_case);
    match kind {
        AnalysisKind::SurgeSpectral => surge_spectral::run(case, load_case, dir, computed),
        AnalysisKind::SurgeTime => surge_time::run(case, load_case, dir, computed),
        AnalysisKind::Decay => decay::run(case, load_case, dir, computed),
        AnalysisKind::Equilibrium => spm::equilibrium(case, load_case, dir, computed),
        AnalysisKind::Stability => spm::stability(case, load_case, dir, computed),
        AnalysisKind::Simulate => spm::simulate(case, load_case, dir, computed),
        AnalysisKind::StabilityMap => spm::stability_map(case, load_case, dir, computed),
        AnalysisKind::Bem => {
            let (summary, db) = bem::run(case, load_case, dir, session.cache_dir.as_deref())?;
            session.databases.insert(load_case.name.clone(), db);
            Ok(summary)
        }
        AnalysisKind::Strip => strip::run(case, load_case, dir),
        AnalysisKind::Morison => morison::run(case, load_case, dir),
        AnalysisKind::Mooring => mooring::run(case, load_case, dir),
        AnalysisKind::Cummins => cummins::run(case, load_case, dir, computed),
    }
}
