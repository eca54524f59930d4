//! Case-file schema of the 6-DOF time-domain analysis `[analysis.cummins]`
//! (issue 16): the Cummins equation with radiation memory of the vessel's
//! hydrodynamic database, moored by the case's `[mooring]`. Defaults live
//! in `moorsim_sim::cummins` (`post::DEFAULT_*`, `CumminsOptions`);
//! docs/case-files.md documents each key.

use serde::Deserialize;

/// How the radiation memory is evaluated.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum MemorySpec {
    StateSpace,
    Direct,
}

/// Which motion the slow loads see (`slow_loads`).
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum SlowLoadsSpec {
    /// The total motion (the default).
    Total,
    /// The thesis' LF/WF decomposition (`SlowLoadMotion::LowFrequencyPart`).
    LowFrequencyPart,
}

/// A named body point whose motion is written out.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointSpec {
    pub name: String,
    /// From G, body axes, m.
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
}

/// A regular wave instead of `[environment.waves]` (the RAO check).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CumminsRegularWaveSpec {
    pub amplitude_m: f64,
    pub omega_rad_s: f64,
    /// Direction the waves travel towards, degrees from earth x (default 180).
    pub direction_deg: Option<f64>,
}

/// cos-2s directional spreading of `[environment.waves]` (short-crested sea).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShortCrestedSpec {
    pub spreading_s: f64,
    pub directions: usize,
    /// Half width of the spread about the mean direction (default 90 deg).
    pub half_width_deg: Option<f64>,
}

/// `[analysis.cummins]`.
#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct CumminsSpec {
    pub duration_s: f64,
    pub time_step_s: Option<f64>,
    pub output_step_s: Option<f64>,
    pub transient_s: Option<f64>,
    /// Seeds of the irregular sea (default: `[environment.waves.synthesis]` seed).
    pub seeds: Option<Vec<u64>>,
    pub memory: Option<MemorySpec>,
    pub memory_s: Option<f64>,
    pub points: Option<Vec<PointSpec>>,
    pub regular_wave: Option<CumminsRegularWaveSpec>,
    pub short_crested: Option<ShortCrestedSpec>,
    /// Second-order slow drift from the QTF (default true with irregular waves).
    pub slow_drift: Option<bool>,
    pub ramp_s: Option<f64>,
    pub split_rad_s: Option<f64>,
    pub initial_position_m: Option<[f64; 2]>,
    pub initial_heading_deg: Option<f64>,
    pub roll_damping_linear_n_m_s: Option<f64>,
    pub roll_damping_quadratic_n_m_s2: Option<f64>,
    pub surge_drift_damping_n_s_m: Option<f64>,
    pub tabulate_lines: Option<bool>,
    /// Which motion the slow loads see (default total).
    pub slow_loads: Option<SlowLoadsSpec>,
    /// With `slow_loads = "low-frequency-part"`: the mooring on the total pose.
    pub wave_frequency_mooring: Option<bool>,
    /// With `[mooring.calm_buoy]`: the buoy's hydrodynamic database
    /// (moorsim-hydrodb JSON, path from the case file): the two-body model.
    pub buoy_hydrodb: Option<String>,
    /// With `buoy_hydrodb`: the diameter of the buoy's skirt (a flat ring
    /// at the keel from the hull's diameter out), m; its quadratic drag
    /// damps the buoy's heave, roll and pitch (`cummins::SkirtDrag`).
    pub buoy_skirt_diameter_m: Option<f64>,
    /// The skirt's drag coefficient on the ring's area (default
    /// `SkirtDrag::DEFAULT_DRAG_COEFFICIENT`, a flat plate's 2.0).
    pub buoy_skirt_drag_coefficient: Option<f64>,
}
