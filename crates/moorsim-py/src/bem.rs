//! `moorsim.bem.solve`: the 3-D panel method (moorsim-bem) on a mesh, into
//! a HydroDb. The argument mapping is the one of the CLI's `[analysis.bem]`
//! (`crates/moorsim-case/src/analyses/bem.rs`): hydrostatics from the mesh,
//! the mass matrix from the mass properties, the library's solver settings.

use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::convert::{matrix6, vec1};
use crate::error::{IntoPy, invalid};
use crate::hydrodb::PyHydroDb;
use crate::mesh::{PyMassProperties, PyMesh};
use moorsim_bem::analysis::{AnalysisSpec, run};
use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh, add_wave_drift_damping};
use moorsim_bem::solver::Formulation;
use moorsim_bem::{BemBody, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::Hydrostatics;

fn water(depth_m: Option<f64>, rho_kg_m3: f64, g_m_s2: f64) -> PyResult<Water> {
    let depth = match depth_m {
        None => WaterDepth::Infinite,
        Some(h) if h.is_infinite() && h > 0.0 => WaterDepth::Infinite,
        Some(h) => WaterDepth::finite(h).py_err()?,
    };
    Ok(Water {
        depth,
        rho_kg_m3,
        g_m_s2,
    })
}

fn drift_flags(drift: &[String]) -> PyResult<(bool, bool)> {
    let (mut far, mut near) = (false, false);
    for m in drift {
        match m.as_str() {
            "far_field" => far = true,
            "near_field" => near = true,
            other => {
                return Err(invalid(
                    "drift",
                    format!("unknown drift method `{other}`; use \"far_field\" and/or \"near_field\""),
                ));
            }
        }
    }
    Ok((far, near))
}

/// The `lid` argument of [`solve`].
enum Lid {
    None,
    /// A waterplane lid of this panel size (None: the hull's mean).
    Auto(Option<f64>),
    Mesh(moorsim_mesh::Mesh),
}

fn lid_of(lid: Option<&Bound<'_, PyAny>>) -> PyResult<Lid> {
    let Some(lid) = lid.filter(|l| !l.is_none()) else {
        return Ok(Lid::None);
    };
    if let Ok(m) = lid.cast::<PyMesh>() {
        return Ok(Lid::Mesh(m.borrow().inner.clone()));
    }
    if let Ok(flag) = lid.extract::<bool>() {
        return Ok(if flag { Lid::Auto(None) } else { Lid::None });
    }
    match lid.extract::<f64>() {
        Ok(size) if size.is_finite() && size > 0.0 => Ok(Lid::Auto(Some(size))),
        Ok(size) => Err(invalid(
            "lid",
            format!("a lid panel size must be a finite number > 0, got {size}"),
        )),
        Err(_) => Err(invalid(
            "lid",
            "give None/False (no lid), True (a waterplane lid), a panel size in m, or a lid Mesh",
        )),
    }
}

fn formulation_of(name: &str, near: bool) -> PyResult<Formulation> {
    match name {
        "source" => Ok(Formulation::Source),
        "potential" if near => Err(invalid(
            "formulation",
            "\"potential\" gives no body velocities, which the near-field drift and the wave drift damping need; use \"source\"",
        )),
        "potential" => Ok(Formulation::Potential),
        other => Err(invalid(
            "formulation",
            format!("unknown formulation `{other}`; use \"source\" or \"potential\""),
        )),
    }
}

/// The slow-velocity DOFs of `drift_damping_velocity_dofs` ("surge", "sway").
fn velocity_dofs(names: &[String]) -> PyResult<Vec<usize>> {
    names
        .iter()
        .map(|n| match n.as_str() {
            "surge" => Ok(0),
            "sway" => Ok(1),
            other => Err(invalid(
                "drift_damping_velocity_dofs",
                format!("unknown slow velocity `{other}`; use \"surge\" and/or \"sway\""),
            )),
        })
        .collect()
}

/// The basis flow of `drift_damping_basis_flow` (the library's default
/// free-surface mesh for the double body, as the case files without keys).
fn basis_flow_of(name: &str) -> PyResult<BasisFlow> {
    match name {
        "double_body" => Ok(BasisFlow::DoubleBody(FreeSurfaceMesh::default())),
        "uniform" => Ok(BasisFlow::Uniform),
        other => Err(invalid(
            "drift_damping_basis_flow",
            format!("unknown basis flow `{other}`; use \"double_body\" (the default) or \"uniform\""),
        )),
    }
}

/// Radiation and diffraction of `mesh` at the frequencies `omega_rad_s`
/// (rad/s, increasing) and wave headings `headings_deg` (direction of
/// travel, 180° = head seas), reference point the mesh origin. `depth_m`
/// None (or inf) is deep water. `mass` (the body's mass properties) gives
/// the mass matrix and the gravity terms of the hydrostatic stiffness, for
/// the RAOs and the mean drift (`drift=["far_field", "near_field"]`).
/// `limits` also solves ω → 0 and ω → ∞. `lid` removes the irregular
/// frequencies (extended boundary integral equation, moorsim-bem): None or
/// False no lid, True a waterplane lid of the hull's mean panel size, a
/// number that panel size (m), or a lid `Mesh` (panels in a plane z ≤ 0).
/// `drift_damping_speed_m_s` also computes the wave drift damping by the
/// low-speed (O(τ)) panel method with that speed step (deep water, no lid;
/// moorsim-bem `forward_speed`, docs/theory/bem.md §7), about
/// `drift_damping_basis_flow` ("double_body", the default, or "uniform"),
/// for the slow velocities `drift_damping_velocity_dofs` ("surge" and/or
/// "sway"): the database's `wave_drift_damping` tables.
/// The GIL is released while solving.
#[pyfunction]
#[pyo3(signature = (mesh, omega_rad_s, headings_deg, *, mass, depth_m=None, rho_kg_m3=1025.0, g_m_s2=9.81, external_damping=None, external_stiffness=None, drift=Vec::new(), limits=false, formulation="source", name="bem", lid=None, drift_damping_speed_m_s=None, drift_damping_basis_flow="double_body", drift_damping_velocity_dofs=vec!["surge".to_string()]))]
#[allow(clippy::too_many_arguments)]
pub fn solve(
    py: Python<'_>,
    mesh: PyRef<'_, PyMesh>,
    omega_rad_s: PyReadonlyArray1<'_, f64>,
    headings_deg: PyReadonlyArray1<'_, f64>,
    mass: PyRef<'_, PyMassProperties>,
    depth_m: Option<f64>,
    rho_kg_m3: f64,
    g_m_s2: f64,
    external_damping: Option<PyReadonlyArray2<'_, f64>>,
    external_stiffness: Option<PyReadonlyArray2<'_, f64>>,
    drift: Vec<String>,
    limits: bool,
    formulation: &str,
    name: &str,
    lid: Option<&Bound<'_, PyAny>>,
    drift_damping_speed_m_s: Option<f64>,
    drift_damping_basis_flow: &str,
    drift_damping_velocity_dofs: Vec<String>,
) -> PyResult<PyHydroDb> {
    let lid = lid_of(lid)?;
    if drift_damping_speed_m_s.is_some() && !matches!(lid, Lid::None) {
        return Err(invalid(
            "lid",
            "the low-speed wave drift damping (drift_damping_speed_m_s) does not support the irregular-frequency lid yet (docs/theory/bem.md §7): pass lid=None, or solve the database with the lid and the drift damping without it",
        ));
    }
    let water = water(depth_m, rho_kg_m3, g_m_s2)?;
    let (far, near) = drift_flags(&drift)?;
    let damping_dofs = velocity_dofs(&drift_damping_velocity_dofs)?;
    let zero = [[0.0; 6]; 6];
    let settings = SolverSettings {
        velocities: near,
        formulation: formulation_of(formulation, near || drift_damping_speed_m_s.is_some())?,
        low_speed_basis_flow: basis_flow_of(drift_damping_basis_flow)?,
        ..SolverSettings::default()
    };
    let omega = vec1(&omega_rad_s);
    let headings = vec1(&headings_deg);
    if headings.is_empty() || headings.iter().any(|h| !h.is_finite()) {
        return Err(invalid("headings_deg", "needs at least one finite heading"));
    }
    let external_damping = external_damping
        .map(|a| matrix6("external_damping", &a))
        .transpose()?
        .unwrap_or(zero);
    let external_stiffness = external_stiffness
        .map(|a| matrix6("external_stiffness", &a))
        .transpose()?
        .unwrap_or(zero);
    let mesh = mesh.inner.clone();
    let mesh = &mesh;
    let mass = mass.inner;
    let db = py
        .detach(|| -> moorsim_core::Result<_> {
            let hydro = Hydrostatics::compute(mesh, water.rho_kg_m3, water.g_m_s2, [0.0; 3], Some(&mass))?;
            let lid = match lid {
                Lid::None => None,
                Lid::Mesh(m) => Some(m),
                // the library's default lid, as the case files'
                Lid::Auto(size) => Some(moorsim_bem::lid::default_lid(
                    mesh,
                    size.unwrap_or_else(|| moorsim_bem::lid::default_panel_size_m(mesh)),
                )?),
            };
            let body = BemBody::new(mesh, lid.as_ref())?;
            let spec = AnalysisSpec {
                water,
                omega_rad_s: omega,
                headings_deg: headings,
                mass_matrix: mass.mass_matrix([0.0; 3]),
                hydrostatic_stiffness: hydro.stiffness,
                external_damping,
                external_stiffness,
                cog_m: mass.cog_m,
                far_field_drift: far,
                near_field_drift: near,
                limits,
                settings,
            };
            let mut db = run(&body, &spec, name, |_, _| ())?.db;
            if let Some(u) = drift_damping_speed_m_s {
                add_wave_drift_damping(&mut db, &body, &spec, u, &damping_dofs, |_, _| ())?;
            }
            Ok(db)
        })
        .py_err()?;
    Ok(PyHydroDb { inner: db })
}
