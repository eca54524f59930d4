//! The analyses a case can request, one module each, named as the
//! `[analysis.*]` table and as the object in `summary.json`.

mod bem;
mod build;
mod decay;
mod mooring;
mod morison;
mod spm;
mod strip;
mod surge_spectral;
mod surge_time;

use std::path::Path;

use anyhow::Result;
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
    ];
    present.into_iter().filter(|(_, p)| *p).map(|(k, _)| k).collect()
}

/// Run one analysis of one load case, writing its files into `dir`;
/// returns its `summary.json` object.
pub fn run(kind: AnalysisKind, case: &Case, load_case: &LoadCase, dir: &Path) -> Result<Value> {
    match kind {
        AnalysisKind::SurgeSpectral => surge_spectral::run(case, load_case, dir),
        AnalysisKind::SurgeTime => surge_time::run(case, load_case, dir),
        AnalysisKind::Decay => decay::run(case, load_case, dir),
        AnalysisKind::Equilibrium => spm::equilibrium(case, load_case, dir),
        AnalysisKind::Stability => spm::stability(case, load_case, dir),
        AnalysisKind::Simulate => spm::simulate(case, load_case, dir),
        AnalysisKind::StabilityMap => spm::stability_map(case, load_case, dir),
        AnalysisKind::Bem => bem::run(case, load_case, dir),
        AnalysisKind::Strip => strip::run(case, load_case, dir),
        AnalysisKind::Morison => morison::run(case, load_case, dir),
        AnalysisKind::Mooring => mooring::run(case, load_case, dir),
    }
}
