//! Case-file schema of the 3-D panel method (issue 4): `[body]` and
//! `[analysis.bem]`. Keys are documented in `docs/theory/bem.md` and
//! `docs/validation/bem.md`.

use serde::Deserialize;

/// The body's wetted surface: a mesh file (path relative to the case file)
/// or a generator table (moorsim-mesh `MeshGenerator`, e.g.
/// `{ type = "hemisphere", radius_m = 1.0, panels_around = 32, panels_polar = 12 }`).
/// Deserialised in `either.rs`.
#[derive(Debug, Clone)]
pub enum MeshSpec {
    File(String),
    Generator(moorsim_mesh::MeshGenerator),
}

/// `[body]`: a meshed rigid body.
#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Mesh file or generator table (required by `[analysis.bem]`).
    pub mesh: Option<MeshSpec>,
    /// Body mass, kg; default: the displaced mass ρ∇ (freely floating).
    pub mass_kg: Option<f64>,
    /// Centre of gravity, m, body axes; default: the centre of buoyancy.
    pub cog_m: Option<[f64; 3]>,
    /// Radii of gyration about the COG (k_xx, k_yy, k_zz), m.
    pub radii_of_gyration_m: Option<[f64; 3]>,
    /// Inertia tensor about the COG, kg·m² (instead of radii of gyration).
    pub inertia_kg_m2: Option<[[f64; 3]; 3]>,
    /// Also use the y–z plane (x → −x) as a plane of symmetry: the panels with
    /// centroid x < 0 are dropped (the mesh must be symmetric fore–aft).
    #[serde(default)]
    pub yz_symmetry: bool,
    /// Cut the mesh at the free surface z = 0 before solving (a mesh drawn
    /// to the deck, say); default false: panels above z = 0 are an error.
    #[serde(default)]
    pub clip_at_free_surface: bool,
}

/// Frequencies: a list, or an evenly spaced range.
/// Deserialised in `either.rs`.
#[derive(Debug, Clone)]
pub enum OmegaSpec {
    List(Vec<f64>),
    Range { start: f64, stop: f64, count: usize },
}

impl Default for OmegaSpec {
    fn default() -> Self {
        OmegaSpec::List(Vec::new())
    }
}

/// `[analysis.bem]`.
#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct BemSpec {
    /// Wave frequencies, rad/s (> 0, increasing).
    pub omega_rad_s: OmegaSpec,
    /// Wave directions (travelling towards), degrees; default [180].
    pub headings_deg: Option<Vec<f64>>,
    /// Interior lid for irregular-frequency removal (default false):
    /// `moorsim_bem::lid::default_lid`, its edge half a lid panel inside the
    /// waterline.
    #[serde(default)]
    pub irregular_frequency_removal: bool,
    /// Target lid panel size, m (default: the mean body panel size).
    pub lid_panel_size_m: Option<f64>,
    /// Mean drift methods: "far_field", "near_field".
    #[serde(default)]
    pub drift: Vec<String>,
    /// Also solve ω → 0 and ω → ∞ (default true).
    pub limits: Option<bool>,
    /// External linear damping for the RAOs, 6×6, SI.
    pub external_damping: Option<[[f64; 6]; 6]>,
    /// External linear stiffness for the RAOs (moorings), 6×6, SI.
    pub external_stiffness: Option<[[f64; 6]; 6]>,
    /// Write WAMIT files (default true).
    pub wamit: Option<bool>,
    /// Exact Rankine integration within this many panel radii (default 8).
    pub near_field_ratio: Option<f64>,
    /// Boundary integral equation: "potential" (Green's identity, as WAMIT's
    /// low-order method: the more accurate forces), "source" (source
    /// distribution: needed for near-field drift) or "auto" (default:
    /// potential unless near-field drift asks for sources).
    pub formulation: Option<String>,
    /// Wave drift damping B₁ = −∂F̄/∂U by the low-speed (O(τ)) panel method:
    /// the near-field mean drift at ±U with this speed step, m/s, stored in
    /// the database as `wave_drift_damping` method "panel_low_speed" (surge
    /// velocity). Deep water, the source formulation, no lid (issue 17).
    /// The step must be small against the frequency scale of the drift
    /// (k·U ≪ the width of a drift peak) and on long bodies τ·k·L ≪ 1 (τ =
    /// Uω/g): on the 310 m tanker B₁ at 0.88 rad/s changed from 1.10 to −0.07
    /// tf·s/m³ between ±0.5 and ±0.2 m/s (docs/validation/bem.md): compare
    /// two steps.
    pub drift_damping_speed_m_s: Option<f64>,
    /// The slow velocities of the wave drift damping: `["surge"]` (default:
    /// `velocity_dof` 0, B₁ = −∂F̄/∂U) or `["surge", "sway"]` (also
    /// `velocity_dof` 1, −∂F̄/∂V, by the same solve on the body turned by
    /// −90°: twice the O(τ) cost). Needs `drift_damping_speed_m_s`.
    pub drift_damping_velocity_dofs: Option<Vec<String>>,
    /// The steady basis flow of the low-speed problem
    /// (`moorsim_bem::forward_speed::BasisFlow`): "uniform" (default, the
    /// stream −U x̂ of Wichers §2.6) or "double_body" (the double-body flow
    /// in the hull terms and the free-surface forcing of A.25, on a
    /// truncated free-surface mesh; a study option, docs/theory/bem.md §7).
    /// Needs `drift_damping_speed_m_s`.
    pub drift_damping_basis_flow: Option<String>,
    /// The free-surface mesh of "double_body"
    /// (`moorsim_bem::forward_speed::FreeSurfaceMesh`): its outer radius R_F
    /// over the largest waterline radius (> 1; library default 8).
    pub free_surface_outer_radius_over_waterline: Option<f64>,
    /// Its largest panel: the encounter wavelength over this (> 0; default 8).
    pub free_surface_panels_per_wavelength: Option<f64>,
    /// Its first ring's width over the mean waterline segment (> 0; default 0.5).
    pub free_surface_first_ring_over_segment: Option<f64>,
    /// The ratio of successive ring widths (≥ 1; default 1.25).
    pub free_surface_ring_growth: Option<f64>,
    /// H-matrix compression of the far interactions (default true: the
    /// library's rule, compressed from
    /// `moorsim_bem::solver::DEFAULT_COMPRESSION_MIN_UNKNOWNS` elements per
    /// parity, dense below); false: the dense matrices at every size.
    pub compression: Option<bool>,
}
