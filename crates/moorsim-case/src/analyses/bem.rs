//! `[analysis.bem]`: the 3-D panel method (moorsim-bem) on the `[body]` mesh:
//! added mass, damping, excitation, RAOs and mean drift per frequency and
//! heading, into `hydrodb.json`, WAMIT files (`bem.1 .3 .4 .hst .8 .9`), CSV
//! tables and plots. Summary keys: issue 4 §3 (`docs/theory/bem.md`).

use std::collections::HashMap;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::{Result, bail};
use serde_json::{Map, Value, json};

use moorsim_bem::analysis::{AnalysisSpec, run as run_bem};
use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
use moorsim_bem::solver::Formulation;
use moorsim_bem::{BemBody, SolverSettings};
use moorsim_core::WaterDepth;
use moorsim_hydro::HydroDb;
use moorsim_hydro::wamit;
use moorsim_mesh::{Hydrostatics, MassProperties, Mesh, read_mesh};

use super::build::{self, at, positive};
use crate::cache;
use crate::case::schema_bem::{BemSpec, MeshSpec, OmegaSpec};
use crate::case::{Case, LoadCase};
use crate::output::{write_columns, write_json};
use crate::plot::{LinePlot, Series};
use crate::resources;
use crate::shared::{SharedDatabases, Solution};

const DOF: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

fn load_mesh(case: &Case, lc: &LoadCase) -> Result<Mesh> {
    let body = lc
        .spec
        .body
        .as_ref()
        .ok_or_else(|| case.key_error(lc, "analysis.bem", "needs a [body] table with `mesh`"))?;
    let spec = body
        .mesh
        .as_ref()
        .ok_or_else(|| case.key_error(lc, "body", "needs `mesh` (a mesh file or a generator table)"))?;
    let mut mesh = match spec {
        MeshSpec::File(path) => {
            let file = case.read(lc, "body.mesh", path)?;
            at(
                case,
                lc,
                "body.mesh",
                read_mesh(&file.bytes, &file.display_name, None),
            )?
        }
        MeshSpec::Generator(generator) => {
            let read = |p: &str| -> moorsim_core::Result<String> {
                case.read(lc, "body.mesh.offsets", p)
                    .and_then(|f| f.text().map(str::to_string))
                    .map_err(|e| moorsim_core::Error::invalid("offsets", format!("{e:#}")))
            };
            at(case, lc, "body.mesh", generator.build_with(read))?
        }
    };
    if body.yz_symmetry {
        let symmetry = moorsim_mesh::Symmetry {
            yz_plane: true,
            ..mesh.symmetry
        };
        mesh = at(case, lc, "body.yz_symmetry", mesh.symmetric_part(symmetry))?;
    }
    if body.clip_at_free_surface {
        mesh = mesh.clip_at_free_surface();
    }
    // In finite depth a bottom-mounted body's mesh may be open on the sea bed.
    let options = moorsim_mesh::CheckOptions {
        sea_floor_z_m: match build::water(case, lc)?.depth {
            WaterDepth::Finite(h) => Some(-h),
            WaterDepth::Infinite => None,
        },
        ..Default::default()
    };
    at(case, lc, "body.mesh", mesh.check_with(&options).map(|_| ())).map_err(|e| {
        // The mesh library names its own remedy; say it in the case's words.
        let text = format!("{e:#}");
        if text.contains("above the free surface") {
            anyhow::anyhow!(
                "{}; or set `clip_at_free_surface = true` under [body] to cut the mesh at z = 0",
                text.split("; clip them with").next().unwrap_or(&text)
            )
        } else {
            e
        }
    })?;
    Ok(mesh)
}

fn omegas(case: &Case, lc: &LoadCase, spec: &OmegaSpec) -> Result<Vec<f64>> {
    let key = "analysis.bem.omega_rad_s";
    let w = match spec {
        OmegaSpec::List(v) => v.clone(),
        OmegaSpec::Range { start, stop, count } => {
            let a = positive(case, lc, &format!("{key}.start"), *start)?;
            let b = positive(case, lc, &format!("{key}.stop"), *stop)?;
            if *count == 0 || (*count > 1 && b <= a) {
                bail!(case.key_error(lc, key, "needs count >= 1 and stop > start"));
            }
            if *count == 1 {
                vec![a]
            } else {
                (0..*count)
                    .map(|i| a + (b - a) * i as f64 / (*count - 1) as f64)
                    .collect()
            }
        }
    };
    if w.is_empty() {
        bail!(case.key_error(lc, key, "needs at least one frequency"));
    }
    for (i, v) in w.iter().enumerate() {
        if !(v.is_finite() && *v > 0.0) {
            bail!(case.key_error(
                lc,
                key,
                format!("frequency {} is {v}: frequencies must be > 0", i + 1)
            ));
        }
        if i > 0 && *v <= w[i - 1] {
            bail!(case.key_error(lc, key, "frequencies must be strictly increasing"));
        }
    }
    Ok(w)
}

/// Everything the panel method of one load case depends on, checked.
struct Prepared {
    mesh: Mesh,
    lid: Option<Mesh>,
    aspec: AnalysisSpec,
    hydro: Hydrostatics,
    n_full: usize,
    /// The speed step of the wave drift damping (`drift_damping_speed_m_s`).
    drift_damping_speed_m_s: Option<f64>,
    /// Its slow velocities (`drift_damping_velocity_dofs`): 0 surge, 1 sway.
    drift_damping_velocity_dofs: Vec<usize>,
}

fn prepare(case: &Case, lc: &LoadCase, spec: &BemSpec) -> Result<Prepared> {
    let key = "analysis.bem";
    let water = build::water(case, lc)?;
    // Finite depth: the finite-depth Green function, drift (far and near
    // field) and the ω → 0 / ∞ limits with the bed images; the heave (and
    // waterplane-moment) entries of A(0) are not defined there (null).
    let mesh = load_mesh(case, lc)?;
    let body_spec = lc.spec.body.as_ref().expect("checked by load_mesh");
    let omega = omegas(case, lc, &spec.omega_rad_s)?;
    let headings = spec.headings_deg.clone().unwrap_or_else(|| vec![180.0]);
    if headings.is_empty() || headings.iter().any(|h| !h.is_finite()) {
        bail!(case.key_error(lc, &format!("{key}.headings_deg"), "needs finite headings"));
    }
    let mut far = false;
    let mut near = false;
    for m in &spec.drift {
        match m.as_str() {
            "far_field" => far = true,
            "near_field" => near = true,
            other => bail!(case.key_error(
                lc,
                &format!("{key}.drift"),
                format!("unknown drift method `{other}`; use \"far_field\" and/or \"near_field\"")
            )),
        }
    }
    // hydrostatics and mass
    let hydro0 = at(
        case,
        lc,
        "body.mesh",
        Hydrostatics::compute(&mesh, water.rho_kg_m3, water.g_m_s2, [0.0; 3], None),
    )?;
    let mass_kg = match body_spec.mass_kg {
        Some(m) => positive(case, lc, "body.mass_kg", m)?,
        None => hydro0.displaced_mass_kg,
    };
    let cog = body_spec.cog_m.unwrap_or(hydro0.centre_of_buoyancy_m);
    let mass = match (body_spec.radii_of_gyration_m, body_spec.inertia_kg_m2) {
        (Some(r), None) => at(
            case,
            lc,
            "body.radii_of_gyration_m",
            MassProperties::from_radii_of_gyration(mass_kg, cog, r),
        )?,
        (None, Some(i)) => at(
            case,
            lc,
            "body.inertia_kg_m2",
            MassProperties::from_inertia_tensor(mass_kg, cog, i),
        )?,
        (None, None) => bail!(case.key_error(lc, "body", "needs `radii_of_gyration_m` or `inertia_kg_m2`")),
        (Some(_), Some(_)) => bail!(case.key_error(
            lc,
            "body",
            "give only one of `radii_of_gyration_m`, `inertia_kg_m2`"
        )),
    };
    let hydro = at(
        case,
        lc,
        "body.mesh",
        Hydrostatics::compute(&mesh, water.rho_kg_m3, water.g_m_s2, [0.0; 3], Some(&mass)),
    )?;
    // lid
    let n_full = mesh.n_panels_full();
    resources::check_bem_panels(case, lc, n_full)?;
    let lid = if spec.irregular_frequency_removal {
        let size = match spec.lid_panel_size_m {
            Some(s) => positive(case, lc, &format!("{key}.lid_panel_size_m"), s)?,
            None => moorsim_bem::lid::default_panel_size_m(&mesh),
        };
        // At most (the body's size / panel size)² lid panels: refuse a lid
        // too fine to solve before it is built.
        let lid_bound = (mesh.bounding_size_m() / size).powi(2).min(1e12) as usize;
        resources::check_bem_panels(case, lc, n_full.saturating_add(lid_bound))?;
        // The library's lid: just below the waterline, its edge half a lid
        // panel inside it (`moorsim_bem::lid`).
        Some(at(
            case,
            lc,
            &format!("{key}.irregular_frequency_removal"),
            moorsim_bem::lid::default_lid(&mesh, size),
        )?)
    } else {
        None
    };
    let damping_speed = match spec.drift_damping_speed_m_s {
        Some(u) => Some(drift_damping_speed(case, lc, spec, &water, u)?),
        None => None,
    };
    let damping_dofs = drift_damping_velocity_dofs(case, lc, spec)?;
    let basis_flow = drift_damping_basis_flow(case, lc, spec)?;
    let zero = [[0.0; 6]; 6];
    let settings = SolverSettings {
        near_field_ratio: match spec.near_field_ratio {
            Some(r) => positive(case, lc, &format!("{key}.near_field_ratio"), r)?,
            None => SolverSettings::default().near_field_ratio,
        },
        velocities: near,
        formulation: formulation(case, lc, spec, near || damping_speed.is_some())?,
        compression: match spec.compression {
            Some(false) => None,
            Some(true) | None => SolverSettings::default().compression,
        },
        low_speed_basis_flow: basis_flow,
        ..SolverSettings::default()
    };
    let aspec = AnalysisSpec {
        water,
        omega_rad_s: omega,
        headings_deg: headings,
        mass_matrix: mass.mass_matrix([0.0; 3]),
        hydrostatic_stiffness: hydro.stiffness,
        external_damping: spec.external_damping.unwrap_or(zero),
        external_stiffness: spec.external_stiffness.unwrap_or(zero),
        cog_m: cog,
        far_field_drift: far,
        near_field_drift: near,
        limits: spec.limits.unwrap_or(true),
        settings,
    };
    Ok(Prepared {
        mesh,
        lid,
        aspec,
        hydro,
        n_full,
        drift_damping_speed_m_s: damping_speed,
        drift_damping_velocity_dofs: damping_dofs,
    })
}

/// `drift_damping_velocity_dofs`, checked: "surge" and/or "sway", each once,
/// only with `drift_damping_speed_m_s`; default surge alone.
fn drift_damping_velocity_dofs(case: &Case, lc: &LoadCase, spec: &BemSpec) -> Result<Vec<usize>> {
    let key = "analysis.bem.drift_damping_velocity_dofs";
    let Some(names) = &spec.drift_damping_velocity_dofs else {
        return Ok(vec![0]);
    };
    if spec.drift_damping_speed_m_s.is_none() {
        bail!(case.key_error(
            lc,
            key,
            "needs analysis.bem.drift_damping_speed_m_s (the speed step of the wave drift damping)"
        ));
    }
    let mut dofs = Vec::new();
    for n in names {
        let dof = match n.as_str() {
            "surge" => 0,
            "sway" => 1,
            other => bail!(case.key_error(
                lc,
                key,
                format!("`{other}` is not a slow velocity of the wave drift damping: use \"surge\" and/or \"sway\"")
            )),
        };
        if dofs.contains(&dof) {
            bail!(case.key_error(lc, key, format!("`{n}` is listed twice")));
        }
        dofs.push(dof);
    }
    if dofs.is_empty() {
        bail!(case.key_error(
            lc,
            key,
            "is empty: list \"surge\" and/or \"sway\", or drop drift_damping_speed_m_s"
        ));
    }
    Ok(dofs)
}

/// The accepted values of `drift_damping_basis_flow`.
const BASIS_FLOWS: &str = "\"double_body\" (the default) or \"uniform\"";

/// `drift_damping_basis_flow` and the free-surface mesh keys, checked:
/// the library's [`BasisFlow`] (default uniform), the mesh keys only with
/// "double_body", all only with `drift_damping_speed_m_s`.
fn drift_damping_basis_flow(case: &Case, lc: &LoadCase, spec: &BemSpec) -> Result<BasisFlow> {
    let key = "analysis.bem.drift_damping_basis_flow";
    let mesh_keys = [
        (
            "free_surface_outer_radius_over_waterline",
            spec.free_surface_outer_radius_over_waterline,
        ),
        (
            "free_surface_panels_per_wavelength",
            spec.free_surface_panels_per_wavelength,
        ),
        (
            "free_surface_first_ring_over_segment",
            spec.free_surface_first_ring_over_segment,
        ),
        ("free_surface_ring_growth", spec.free_surface_ring_growth),
    ];
    let given_mesh_key = mesh_keys.iter().find(|(_, v)| v.is_some()).map(|(k, _)| *k);
    let name = spec.drift_damping_basis_flow.as_deref();
    if spec.drift_damping_speed_m_s.is_none()
        && let Some(k) = name.map(|_| "drift_damping_basis_flow").or(given_mesh_key)
    {
        bail!(case.key_error(
            lc,
            &format!("analysis.bem.{k}"),
            "needs analysis.bem.drift_damping_speed_m_s (the speed step of the wave drift damping)"
        ));
    }
    // no key: the library's default basis flow
    match name.unwrap_or(basis_flow_name(SolverSettings::default().low_speed_basis_flow)) {
        "uniform" => {
            if let Some(k) = given_mesh_key {
                bail!(case.key_error(
                    lc,
                    &format!("analysis.bem.{k}"),
                    "is a parameter of the free-surface mesh of drift_damping_basis_flow = \"double_body\": set that, or drop this key"
                ));
            }
            Ok(BasisFlow::Uniform)
        }
        "double_body" => Ok(BasisFlow::DoubleBody(free_surface_mesh(case, lc, spec)?)),
        other => bail!(case.key_error(
            lc,
            key,
            format!("unknown basis flow `{other}`: use {BASIS_FLOWS}")
        )),
    }
}

/// The free-surface mesh of the double-body basis flow: the library's
/// [`FreeSurfaceMesh`] defaults, each key checked where it is given.
fn free_surface_mesh(case: &Case, lc: &LoadCase, spec: &BemSpec) -> Result<FreeSurfaceMesh> {
    let d = FreeSurfaceMesh::default();
    let checked =
        |name: &str, value: Option<f64>, default: f64, ok: fn(f64) -> bool, what: &str| -> Result<f64> {
            match value {
                None => Ok(default),
                Some(v) if v.is_finite() && ok(v) => Ok(v),
                Some(v) => Err(case.key_error(
                    lc,
                    &format!("analysis.bem.{name}"),
                    format!("must be {what}, got {v}"),
                )),
            }
        };
    Ok(FreeSurfaceMesh {
        outer_radius_over_waterline: checked(
            "free_surface_outer_radius_over_waterline",
            spec.free_surface_outer_radius_over_waterline,
            d.outer_radius_over_waterline,
            |v| v > 1.0,
            "a finite number > 1 (R_F beyond the waterline)",
        )?,
        panels_per_wavelength: checked(
            "free_surface_panels_per_wavelength",
            spec.free_surface_panels_per_wavelength,
            d.panels_per_wavelength,
            |v| v > 0.0,
            "a finite number > 0",
        )?,
        first_ring_over_segment: checked(
            "free_surface_first_ring_over_segment",
            spec.free_surface_first_ring_over_segment,
            d.first_ring_over_segment,
            |v| v > 0.0,
            "a finite number > 0",
        )?,
        growth: checked(
            "free_surface_ring_growth",
            spec.free_surface_ring_growth,
            d.growth,
            |v| v >= 1.0,
            "a finite number >= 1",
        )?,
        ..d
    })
}

/// The key value of a basis flow (`drift_damping_basis_flow`; the hull
/// terms alone are a library study option with no key).
fn basis_flow_name(basis: BasisFlow) -> &'static str {
    match basis {
        BasisFlow::Uniform => "uniform",
        BasisFlow::DoubleBodyHullTerms => "double_body_hull_terms",
        BasisFlow::DoubleBody(_) => "double_body",
    }
}

/// The summary's record of the basis flow: its key value and, for the
/// double-body flow, the free-surface mesh used (no key otherwise: the
/// summary holds no nulls there).
fn basis_flow_summary(basis: BasisFlow) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("basis_flow".into(), json!(basis_flow_name(basis)));
    if let BasisFlow::DoubleBody(f) = basis {
        m.insert(
            "free_surface_mesh".into(),
            json!({
                "outer_radius_over_waterline": f.outer_radius_over_waterline,
                "panels_per_wavelength": f.panels_per_wavelength,
                "first_ring_over_segment": f.first_ring_over_segment,
                "ring_growth": f.growth,
                "angular_step_by_waterline": f.angular_step_by_waterline,
            }),
        );
    }
    m
}

/// A note on stderr naming the wave drift damping's frequencies at or above
/// the hull's first irregular frequency `w_irr` (estimated,
/// `lid::first_irregular_frequency_estimate_rad_s`): the O(τ) solve has no
/// lid, so B₁ there may be an artefact (docs/theory/bem.md §7).
fn note_irregular_frequencies(omega: &[f64], w_irr: f64) {
    let above: Vec<String> = omega
        .iter()
        .filter(|&&w| w >= w_irr)
        .map(|w| w.to_string())
        .collect();
    if !above.is_empty() {
        eprintln!(
            "note: the wave drift damping at ω = {} rad/s lies at or above the hull's first irregular frequency \
             ≈ {w_irr:.3} rad/s (the interior mode of its waterplane's box), where the low-speed solve has no lid: \
             B₁ there may be an artefact (docs/theory/bem.md §7)",
            above.join(", ")
        );
    }
}

/// `drift_damping_speed_m_s`, checked: positive, deep water, no lid.
fn drift_damping_speed(
    case: &Case,
    lc: &LoadCase,
    spec: &BemSpec,
    water: &moorsim_core::Water,
    u: f64,
) -> Result<f64> {
    let key = "analysis.bem.drift_damping_speed_m_s";
    let u = positive(case, lc, key, u)?;
    if water.depth != WaterDepth::Infinite {
        bail!(case.key_error(
            lc,
            key,
            "the low-speed wave drift damping is implemented for deep water only: set environment.water_depth_m = \"infinite\" or drop this key"
        ));
    }
    if spec.irregular_frequency_removal {
        bail!(case.key_error(
            lc,
            key,
            "the low-speed wave drift damping does not support the irregular-frequency lid: set irregular_frequency_removal = false"
        ));
    }
    Ok(u)
}

/// The cache key of a prepared panel-method run: the mesh and lid after
/// every transformation, and the whole analysis spec (water, frequencies,
/// headings, masses, stiffnesses, drift methods, solver settings).
fn cache_key(p: &Prepared) -> cache::Key {
    let mut k = cache::KeyBuilder::new("bem");
    k.part("mesh", &cache::debug_text(&p.mesh))
        .part("lid", &cache::debug_text(&p.lid))
        .part("spec", &cache::debug_text(&p.aspec))
        .part("hydrostatics", &cache::debug_text(&p.hydro));
    if let Some(u) = p.drift_damping_speed_m_s {
        k.part("drift_damping_speed_m_s", &cache::debug_text(&u));
        if p.drift_damping_velocity_dofs != [0] {
            k.part(
                "drift_damping_velocity_dofs",
                &cache::debug_text(&p.drift_damping_velocity_dofs),
            );
        }
    }
    k.finish()
}

/// How many times this process has solved a panel-method problem (the
/// batch test counts that a shared database is solved once).
static SOLVES: AtomicU64 = AtomicU64::new(0);

/// The number of panel-method solves in this process so far.
pub(crate) fn solve_count() -> u64 {
    SOLVES.load(Ordering::Relaxed)
}

/// The cache key of the database `[analysis.bem]` of `lc` computes (None
/// when the load case has no such table): what a batch groups runs by.
pub(crate) fn database_key(case: &Case, lc: &LoadCase) -> Result<Option<cache::Key>> {
    match lc.spec.analysis.bem.as_ref() {
        Some(spec) => Ok(Some(cache_key(&prepare(case, lc, spec)?))),
        None => Ok(None),
    }
}

/// Solve `[analysis.bem]` of `lc` without writing files: its cache key and
/// cache payload (None when the load case has no such table).
pub(crate) fn solve_payload(case: &Case, lc: &LoadCase) -> Result<Option<(cache::Key, String)>> {
    let Some(spec) = lc.spec.analysis.bem.as_ref() else {
        return Ok(None);
    };
    let prepared = prepare(case, lc, spec)?;
    let (summary, db) = compute(case, lc, &prepared)?;
    Ok(Some((cache_key(&prepared), to_payload(&summary, &db)?)))
}

/// Run `[analysis.bem]` of one load case (or take its result from `shared`,
/// then from an earlier load case of this run in `solved_in_run`, then from
/// the cache in `cache_dir`), write its files into `dir`; returns its
/// `summary.json` object and the database.
pub fn run(
    case: &Case,
    lc: &LoadCase,
    dir: &Path,
    cache_dir: Option<&Path>,
    shared: &SharedDatabases,
    solved_in_run: &mut HashMap<String, (Value, HydroDb)>,
) -> Result<super::Solved> {
    let spec = lc
        .spec
        .analysis
        .bem
        .as_ref()
        .expect("dispatched only when present");
    let key = "analysis.bem";
    let prepared = prepare(case, lc, spec)?;
    let cache_key = cache_key(&prepared);
    // A shared database was read back from its payload like a cache hit; a
    // shared solve that failed is this run's error.
    let from_shared = match shared.solution(&cache_key) {
        Some(found) => {
            let solution = found?;
            let db = solution
                .database
                .clone()
                .map_err(|why| anyhow::anyhow!("{why}"))?;
            Some((solution.summary.clone(), db))
        }
        None => None,
    };
    let from_run = || {
        let earlier = solved_in_run.get(&cache_key.hex()).cloned();
        if earlier.is_some() {
            eprintln!(
                "{} / bem: the panel method's result is an earlier load case's of this run (the same inputs)",
                lc.name
            );
        }
        earlier
    };
    let cached = from_shared.or_else(from_run).or_else(|| match cache_dir {
        Some(d) => match cache::load(d, &cache_key) {
            cache::Lookup::Hit(payload) => match from_payload(&payload) {
                Ok(found) => {
                    eprintln!(
                        "{} / bem: the panel method's result is taken from the cache {} (its inputs are unchanged; \
                         delete that folder, or set MOORSIM_NO_CACHE=1, to recompute)",
                        lc.name,
                        d.display()
                    );
                    Some(found)
                }
                Err(e) => {
                    eprintln!(
                        "{} / bem: a cache entry in {} is corrupt (it does not read: {e:#}): recomputing",
                        lc.name,
                        d.display()
                    );
                    None
                }
            },
            cache::Lookup::Corrupt(why) => {
                eprintln!("{} / bem: a cache entry is corrupt ({why}): recomputing", lc.name);
                None
            }
            cache::Lookup::Miss => None,
        },
        None => None,
    });
    let (summary, mut db) = match cached {
        Some(found) => found,
        None => {
            crate::shared::counted(&cache_key);
            let (summary, db) = compute(case, lc, &prepared)?;
            // Hit and miss give the same bytes: both use the payload as read back.
            let payload = to_payload(&summary, &db)?;
            if let Some(d) = cache_dir
                && let Err(e) = cache::store(d, &cache_key, &payload)
            {
                eprintln!("{} / bem: the result is not cached: {e:#}", lc.name);
            }
            at(
                case,
                lc,
                key,
                from_payload(&payload).map_err(|e| moorsim_core::Error::invalid(key, format!("{e:#}"))),
            )?
        }
    };
    solved_in_run
        .entry(cache_key.hex())
        .or_insert_with(|| (summary.clone(), db.clone()));
    db.name = lc.name.clone();
    write_files(case, lc, spec, dir, &db, &summary)?;
    Ok(super::Solved {
        summary,
        database: Ok(db),
    })
}

/// The cache payload: `{"summary": …, "hydrodb": …}` (a shared solution's).
fn to_payload(summary: &Value, db: &HydroDb) -> Result<String> {
    Solution::payload(summary, Ok(db), &[])
}

fn from_payload(payload: &str) -> Result<(Value, HydroDb)> {
    let solution = Solution::from_payload(payload)?;
    let db = solution.database.map_err(|why| anyhow::anyhow!("{why}"))?;
    Ok((solution.summary, db))
}

/// Solve the prepared panel-method problem: its summary object and database.
fn compute(case: &Case, lc: &LoadCase, p: &Prepared) -> Result<(Value, HydroDb)> {
    let key = "analysis.bem";
    SOLVES.fetch_add(1, Ordering::Relaxed);
    let (omega, headings) = (&p.aspec.omega_rad_s, &p.aspec.headings_deg);
    let body = at(case, lc, "body.mesh", BemBody::new(&p.mesh, p.lid.as_ref()))?;
    let result = at(
        case,
        lc,
        key,
        run_bem(&body, &p.aspec, &lc.name, crate::progress::detail),
    )?;
    // The solver declares the symmetry it used (moorsim-bem's `run`).
    let mut db = result.db.clone();
    let irregular = moorsim_bem::lid::first_irregular_frequency_estimate_rad_s(&p.mesh, p.aspec.water.g_m_s2);
    if let Some(u) = p.drift_damping_speed_m_s {
        if let Some(w_irr) = irregular {
            note_irregular_frequencies(omega, w_irr);
        }
        let added = moorsim_bem::forward_speed::add_wave_drift_damping(
            &mut db,
            &body,
            &p.aspec,
            u,
            &p.drift_damping_velocity_dofs,
            crate::progress::detail,
        );
        at(case, lc, "analysis.bem.drift_damping_speed_m_s", added)?;
    }
    let hydro = &p.hydro;
    let settings = p.aspec.settings;
    // summary
    let re_im = |t: &moorsim_hydro::hydro_db::HeadingFrequencyTable, im: bool| -> Value {
        json!(
            t.values
                .iter()
                .map(|row| row
                    .iter()
                    .map(|v| v.iter().map(|c| if im { c.im } else { c.re }).collect::<Vec<_>>())
                    .collect::<Vec<_>>())
                .collect::<Vec<_>>()
        )
    };
    let drift_of = |method: &str| -> Value {
        match result.results.first() {
            Some(_) => {
                let pick: Vec<Option<Vec<[f64; 6]>>> = result
                    .results
                    .iter()
                    .map(|r| {
                        if method == "far_field" {
                            r.drift_far_field.clone()
                        } else {
                            r.drift_near_field.clone()
                        }
                    })
                    .collect();
                if pick.iter().any(|p| p.is_none()) {
                    return Value::Null;
                }
                let nb = headings.len();
                json!(
                    (0..nb)
                        .map(|ib| pick
                            .iter()
                            .map(|p| p.as_ref().map(|v| v[ib]
                                .iter()
                                .map(|x| if x.is_finite() { json!(x) } else { Value::Null })
                                .collect::<Vec<_>>()))
                            .collect::<Vec<_>>())
                        .collect::<Vec<_>>()
                )
            }
            None => Value::Null,
        }
    };
    let mut s = Map::new();
    s.insert("omega_rad_s".into(), json!(omega));
    s.insert("headings_deg".into(), json!(headings));
    s.insert("added_mass".into(), json!(db.added_mass));
    s.insert("damping".into(), json!(db.radiation_damping));
    s.insert(
        "added_mass_zero_frequency".into(),
        // NaN (finite depth: entries that grow like ln(1/ω)) → null
        json!(result.added_mass_zero),
    );
    s.insert(
        "added_mass_infinite_frequency".into(),
        json!(db.added_mass_infinite_frequency),
    );
    s.insert("excitation_re".into(), re_im(&db.excitation, false));
    s.insert("excitation_im".into(), re_im(&db.excitation, true));
    if let Some(r) = &db.rao {
        s.insert("rao_re".into(), re_im(r, false));
        s.insert("rao_im".into(), re_im(r, true));
    }
    s.insert("drift_far_field".into(), drift_of("far_field"));
    s.insert("drift_near_field".into(), drift_of("near_field"));
    for t in &db.wave_drift_damping {
        // −∂F̄/∂U (surge, `wave_drift_damping`) and −∂F̄/∂V (sway,
        // `wave_drift_damping_sway`) per unit amplitude², [heading][frequency][dof]
        let name = if t.velocity_dof == 0 {
            "wave_drift_damping"
        } else {
            "wave_drift_damping_sway"
        };
        let mut entry = basis_flow_summary(p.aspec.settings.low_speed_basis_flow);
        entry.insert("method".into(), json!(t.method));
        entry.insert("velocity_dof".into(), json!(t.velocity_dof));
        entry.insert("speed_step_m_s".into(), json!(p.drift_damping_speed_m_s));
        // below this, no irregular frequency of the lid-less O(τ) solve
        entry.insert("irregular_frequency_estimate_rad_s".into(), json!(irregular));
        entry.insert("values".into(), json!(t.values));
        s.insert(name.into(), Value::Object(entry));
    }
    if let Some(check) = drift_consistency(&result.results, headings, omega, horizontal_size_m(&body)) {
        s.insert("drift_consistency".into(), check);
    }
    s.insert(
        "hydrostatics".into(),
        json!({
            "volume_m3": hydro.volume_m3,
            "center_of_buoyancy_m": hydro.centre_of_buoyancy_m,
            "waterplane_area_m2": hydro.waterplane_area_m2,
            "stiffness": hydro.stiffness,
        }),
    );
    s.insert(
        "formulation".into(),
        json!(match settings.formulation {
            Formulation::Potential => "potential",
            Formulation::Source => "source",
        }),
    );
    s.insert("panel_count".into(), json!(p.n_full));
    s.insert("lid_panel_count".into(), json!(body.n_lid * body.images.len()));
    // The solver's accuracy warnings (e.g. a mesh too coarse for the drift
    // at a frequency): every one in the summary, the first on stderr.
    let warnings: Vec<&String> = result.results.iter().flat_map(|r| &r.warnings).collect();
    if let Some(first) = warnings.first() {
        let more = match warnings.len() - 1 {
            0 => String::new(),
            n => format!(" (and {n} more: `warnings` in summary.json)"),
        };
        eprintln!("{} / bem: warning: {first}{more}", lc.name);
    }
    s.insert("warnings".into(), json!(warnings));
    Ok((Value::Object(s), db))
}

/// The files of `[analysis.bem]` from its database and summary: `hydrodb.json`,
/// WAMIT files, CSV tables, plots and `bem_summary.json`.
fn write_files(
    case: &Case,
    lc: &LoadCase,
    spec: &BemSpec,
    dir: &Path,
    db: &HydroDb,
    summary: &Value,
) -> Result<()> {
    let key = "analysis.bem";
    let omega = db.omega_rad_s.clone();
    let headings = db.headings_deg.clone();
    // files
    let json_text = at(case, lc, key, db.to_json())?;
    std::fs::write(dir.join("hydrodb.json"), json_text)?;
    if spec.wamit.unwrap_or(true) {
        std::fs::write(dir.join("bem.1"), wamit::added_mass_damping_1(db))?;
        std::fs::write(dir.join("bem.3"), wamit::excitation_3(db))?;
        std::fs::write(dir.join("bem.4"), wamit::rao_4(db))?;
        std::fs::write(dir.join("bem.hst"), wamit::hydrostatics_hst(db))?;
        if let Some(t) = wamit::mean_drift(db, "far_field", &[1, 2, 6]) {
            std::fs::write(dir.join("bem.8"), t)?;
        }
        if let Some(t) = wamit::mean_drift(db, "near_field", &[1, 2, 3, 4, 5, 6]) {
            std::fs::write(dir.join("bem.9"), t)?;
        }
    }
    let diag = |m: &Vec<[[f64; 6]; 6]>, k: usize| -> Vec<f64> { m.iter().map(|a| a[k][k]).collect() };
    let mut header = vec!["omega_rad_s".to_string()];
    for i in 0..6 {
        for j in 0..6 {
            header.push(format!("{}{}", i + 1, j + 1));
        }
    }
    let hdr: Vec<&str> = header.iter().map(|s| s.as_str()).collect();
    for (name, mats) in [
        ("added_mass_kg", &db.added_mass),
        ("damping_n_s_m", &db.radiation_damping),
    ] {
        let cols: Vec<Vec<f64>> = (0..36)
            .map(|c| mats.iter().map(|a| a[c / 6][c % 6]).collect())
            .collect();
        let mut refs: Vec<&[f64]> = vec![&omega];
        refs.extend(cols.iter().map(|c| c.as_slice()));
        write_columns(&dir.join(format!("{name}.csv")), &hdr, &refs)?;
    }
    let cplx_header: Vec<String> = std::iter::once("omega_rad_s".to_string())
        .chain(DOF.iter().flat_map(|d| [format!("{d}_re"), format!("{d}_im")]))
        .collect();
    let chdr: Vec<&str> = cplx_header.iter().map(|s| s.as_str()).collect();
    let table_csv = |stem: &str, t: &moorsim_hydro::hydro_db::HeadingFrequencyTable| -> Result<()> {
        for (ib, h) in headings.iter().enumerate() {
            let cols: Vec<Vec<f64>> = (0..12)
                .map(|c| {
                    t.values[ib]
                        .iter()
                        .map(|v| if c % 2 == 0 { v[c / 2].re } else { v[c / 2].im })
                        .collect()
                })
                .collect();
            let mut refs: Vec<&[f64]> = vec![&omega];
            refs.extend(cols.iter().map(|c| c.as_slice()));
            write_columns(&dir.join(format!("{stem}_heading_{h}.csv")), &chdr, &refs)?;
        }
        Ok(())
    };
    table_csv("excitation", &db.excitation)?;
    if let Some(r) = &db.rao {
        table_csv("rao", r)?;
    }
    let dof_header: Vec<&str> = std::iter::once("omega_rad_s").chain(DOF).collect();
    for d in &db.mean_drift {
        for (ib, h) in headings.iter().enumerate() {
            let cols: Vec<Vec<f64>> = (0..6)
                .map(|k| d.values[ib].iter().map(|v| v[k]).collect())
                .collect();
            let mut refs: Vec<&[f64]> = vec![&omega];
            refs.extend(cols.iter().map(|c| c.as_slice()));
            write_columns(
                &dir.join(format!("drift_{}_heading_{h}.csv", d.method)),
                &dof_header,
                &refs,
            )?;
        }
    }
    // plots
    let a_diag: Vec<Vec<f64>> = (0..6).map(|k| diag(&db.added_mass, k)).collect();
    let b_diag: Vec<Vec<f64>> = (0..6).map(|k| diag(&db.radiation_damping, k)).collect();
    let plot_diag = |title: &str, stem: &str, ylab: &str, d: &[Vec<f64>]| -> Result<()> {
        LinePlot {
            title: title.to_string(),
            x_label: "ω (rad/s)".into(),
            y_label: ylab.to_string(),
            series: (0..6)
                .map(|k| Series {
                    label: format!("{}{}", k + 1, k + 1),
                    x: &omega,
                    y: &d[k],
                })
                .collect(),
        }
        .write(dir, stem)
    };
    plot_diag("Added mass (diagonal)", "added_mass", "A_kk (kg, kg·m²)", &a_diag)?;
    plot_diag(
        "Radiation damping (diagonal)",
        "damping",
        "B_kk (N·s/m, N·m·s)",
        &b_diag,
    )?;
    let abs_of = |t: &moorsim_hydro::hydro_db::HeadingFrequencyTable| -> Vec<Vec<f64>> {
        (0..6)
            .map(|k| t.values[0].iter().map(|v| v[k].norm()).collect())
            .collect()
    };
    let x_abs = abs_of(&db.excitation);
    plot_diag(
        &format!("|X| per unit amplitude, heading {}°", headings[0]),
        "excitation",
        "|X_k| (N/m, N·m/m)",
        &x_abs,
    )?;
    if let Some(r) = &db.rao {
        let r_abs = abs_of(r);
        plot_diag(
            &format!("|RAO|, heading {}°", headings[0]),
            "rao",
            "|ξ_k| (m/m, rad/m)",
            &r_abs,
        )?;
    }
    if !db.mean_drift.is_empty() {
        let curves: Vec<(String, Vec<f64>)> = db
            .mean_drift
            .iter()
            .flat_map(|d| {
                [0usize, 1].into_iter().map(move |k| {
                    (
                        format!("{} {}", d.method, DOF[k]),
                        d.values[0].iter().map(|v| v[k]).collect(),
                    )
                })
            })
            .collect();
        LinePlot {
            title: format!("Mean drift per unit amplitude², heading {}°", headings[0]),
            x_label: "ω (rad/s)".into(),
            y_label: "F (N/m²)".into(),
            series: curves
                .iter()
                .map(|(l, y)| Series {
                    label: l.clone(),
                    x: &omega,
                    y,
                })
                .collect(),
        }
        .write(dir, "drift")?;
    }
    write_json(&dir.join("bem_summary.json"), summary)?;
    Ok(())
}

/// Near against far field per heading ([`moorsim_bem::drift::near_far_consistency`]),
/// when both were computed; a note on stderr where they differ by more than 5 %
/// of the sweep's peak.
fn drift_consistency(
    results: &[moorsim_bem::FrequencyResult],
    headings: &[f64],
    omega: &[f64],
    length_m: f64,
) -> Option<Value> {
    let per_heading: Vec<Value> = headings
        .iter()
        .enumerate()
        .map(|(ib, &h)| {
            let series = |near: bool| -> Option<Vec<[f64; 6]>> {
                results
                    .iter()
                    .map(|r| {
                        let d = if near { &r.drift_near_field } else { &r.drift_far_field };
                        d.as_ref().map(|v| v[ib])
                    })
                    .collect()
            };
            let (far, near) = (series(false)?, series(true)?);
            let c = moorsim_bem::drift::near_far_consistency(&far, &near, length_m)?;
            let worst = c.force.max(c.yaw.unwrap_or(0.0));
            if worst > 0.05 {
                eprintln!(
                    "note: at heading {h}°, near- and far-field drift differ by {:.1} % of the sweep's peak force (at ω = {} rad/s){}; \
                     refine the mesh, and look for an irregular frequency there (irregular_frequency_removal = true); \
                     docs/theory/bem.md, \"Meshing for the near field\"",
                    100.0 * c.force,
                    omega[c.force_at],
                    c.yaw
                        .map(|y| format!(" and {:.1} % of its peak yaw moment (at ω = {} rad/s)", 100.0 * y, omega[c.yaw_at]))
                        .unwrap_or_default()
                );
            }
            Some(json!({
                "heading_deg": h,
                "force_difference": c.force,
                "force_difference_at_omega_rad_s": omega[c.force_at],
                "yaw_difference": c.yaw,
                "yaw_difference_at_omega_rad_s": c.yaw.map(|_| omega[c.yaw_at]),
            }))
        })
        .collect::<Option<Vec<Value>>>()?;
    Some(json!(per_heading))
}

/// The larger horizontal extent of the full body (all symmetry images), m,
/// from its panel centroids.
fn horizontal_size_m(body: &BemBody) -> f64 {
    let extent = |c: usize| {
        let (lo, hi) = body
            .elements
            .iter()
            .map(|e| e.flat.centroid[c])
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        (hi - lo).max(0.0)
    };
    extent(0).max(extent(1))
}

/// `formulation`: "auto" (default) takes the potential formulation unless
/// near-field drift needs the source one (the body velocities).
fn formulation(case: &Case, lc: &LoadCase, spec: &BemSpec, near_field_drift: bool) -> Result<Formulation> {
    let key = "analysis.bem.formulation";
    match spec.formulation.as_deref().unwrap_or("auto") {
        "auto" if near_field_drift => Ok(Formulation::Source),
        "auto" => Ok(Formulation::Potential),
        "potential" if near_field_drift => Err(case.key_error(
            lc,
            key,
            "the potential formulation does not give the body velocities that near-field drift needs: \
             use \"source\" or \"auto\", or drop \"near_field\" from drift",
        )),
        "potential" => Ok(Formulation::Potential),
        "source" => Ok(Formulation::Source),
        other => Err(case.key_error(
            lc,
            key,
            format!("unknown formulation `{other}`; use \"auto\", \"potential\" or \"source\""),
        )),
    }
}
