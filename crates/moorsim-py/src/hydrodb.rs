//! `moorsim._moorsim.HydroDb`: the hydrodynamic database (moorsim-hydro),
//! its JSON file, the WAMIT and Capytaine readers, and numpy views of its
//! tables. `python/moorsim/hydrodb.py` wraps it with the xarray layout.

use std::collections::HashMap;
use std::path::PathBuf;

use num_complex::Complex64;
use numpy::{PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::convert::{
    complex_table, matrices6, matrix6, py_complex_table, py_matrices6, py_matrix6, py_real_table, vec1,
};
use crate::error::{IntoPy, invalid};
use moorsim_hydro::hydro_db::{HeadingFrequencyTable, WaveDriftDampingTable};
use moorsim_hydro::wamit::{self, WamitFrequencyColumn, WamitOptions};
use moorsim_hydro::{BodySymmetry, CapytaineOptions, HydroDb, MeanDriftTable};

/// The hydrodynamic database: A(ω), B(ω), excitation, RAOs, drift, with
/// moorsim's conventions (SI; DOF order surge … yaw; Re{X e^{iωt}}; wave
/// headings = direction of travel, degrees, 180° = head seas; moments about
/// `reference_point_m`).
#[pyclass(module = "moorsim._moorsim", name = "HydroDb", frozen)]
#[derive(Clone)]
pub struct PyHydroDb {
    pub(crate) inner: HydroDb,
}

pub(crate) fn symmetry_of(s: &str) -> PyResult<BodySymmetry> {
    match s {
        "undeclared" => Ok(BodySymmetry::Undeclared),
        "port_starboard" => Ok(BodySymmetry::PortStarboard),
        "doubly" => Ok(BodySymmetry::Doubly),
        other => Err(invalid(
            "symmetry",
            format!("unknown symmetry `{other}`; use \"undeclared\", \"port_starboard\" or \"doubly\""),
        )),
    }
}

fn symmetry_name(s: BodySymmetry) -> &'static str {
    match s {
        BodySymmetry::Undeclared => "undeclared",
        BodySymmetry::PortStarboard => "port_starboard",
        BodySymmetry::Doubly => "doubly",
    }
}

fn depth_of(water_depth_m: Option<f64>) -> Option<f64> {
    water_depth_m.filter(|h| h.is_finite())
}

#[pymethods]
impl PyHydroDb {
    /// Read `hydrodb.json` text (the library's file format).
    #[staticmethod]
    #[pyo3(signature = (text, source_name="hydrodb.json"))]
    fn from_json(py: Python<'_>, text: &str, source_name: &str) -> PyResult<Self> {
        let inner = py.detach(|| HydroDb::from_json(text, source_name)).py_err()?;
        Ok(PyHydroDb { inner })
    }

    /// The database as `hydrodb.json` text.
    fn to_json(&self, py: Python<'_>) -> PyResult<String> {
        py.detach(|| self.inner.to_json()).py_err()
    }

    /// Read a WAMIT file set `prefix.1`, `prefix.3`, `.4`, `.hst`, `.8`, …
    /// (those that exist). WAMIT files are non-dimensional: give the run's
    /// `ulen_m`, `rho_kg_m3`, `g_m_s2`, `water_depth_m` (None = infinite),
    /// where WAMIT's origin lies (`reference_point_m`), the first column
    /// ("period" or "omega"), the mass matrix the files lack, the symmetry.
    #[staticmethod]
    #[pyo3(signature = (prefix, *, ulen_m=1.0, rho_kg_m3=1025.0, g_m_s2=9.81, water_depth_m=None, reference_point_m=[0.0; 3], frequency_column="period", mass_matrix=None, symmetry="undeclared"))]
    #[allow(clippy::too_many_arguments)]
    fn read_wamit(
        py: Python<'_>,
        prefix: PathBuf,
        ulen_m: f64,
        rho_kg_m3: f64,
        g_m_s2: f64,
        water_depth_m: Option<f64>,
        reference_point_m: [f64; 3],
        frequency_column: &str,
        mass_matrix: Option<PyReadonlyArray2<'_, f64>>,
        symmetry: &str,
    ) -> PyResult<Self> {
        let frequency_column = match frequency_column {
            "period" => WamitFrequencyColumn::PeriodS,
            "omega" => WamitFrequencyColumn::OmegaRadS,
            other => {
                return Err(invalid(
                    "frequency_column",
                    format!("unknown `{other}`; use \"period\" (IPEROUT = 1) or \"omega\" (IPEROUT = 2)"),
                ));
            }
        };
        let options = WamitOptions {
            ulen_m,
            rho_kg_m3,
            g_m_s2,
            water_depth_m: depth_of(water_depth_m),
            reference_point_m,
            frequency_column,
            mass_matrix: mass_matrix.map(|m| matrix6("mass_matrix", &m)).transpose()?,
            symmetry: symmetry_of(symmetry)?,
        };
        let set = py.detach(|| wamit::read_wamit(&prefix, &options)).py_err()?;
        Ok(PyHydroDb { inner: set.db })
    }

    /// Read a Capytaine dataset saved as NetCDF-3 (complex values split on
    /// a `complex` dimension, as `capytaine.io.xarray.separate_complex_values`
    /// does), from a path or from the file's bytes. Capytaine's e^{−iωt}
    /// amplitudes are conjugated and the phases moved to `rotation_center_m`.
    #[staticmethod]
    #[pyo3(signature = (source, *, rotation_center_m=[0.0; 3], symmetry="undeclared", source_name="dataset.nc"))]
    fn read_capytaine_netcdf(
        py: Python<'_>,
        source: &Bound<'_, PyAny>,
        rotation_center_m: [f64; 3],
        symmetry: &str,
        source_name: &str,
    ) -> PyResult<Self> {
        let options = CapytaineOptions {
            rotation_center_m,
            symmetry: symmetry_of(symmetry)?,
        };
        let inner = if let Ok(bytes) = source.extract::<Vec<u8>>() {
            py.detach(|| moorsim_hydro::read_capytaine_netcdf(bytes, source_name, &options))
        } else {
            let path: PathBuf = source.extract()?;
            py.detach(|| moorsim_hydro::read_capytaine_netcdf_file(&path, &options))
        }
        .py_err()?;
        Ok(PyHydroDb { inner })
    }

    /// A database from arrays (the inverse of the getters), checked by the
    /// library (`HydroDb::validate`). Shapes: `added_mass`,
    /// `radiation_damping` (n_omega, 6, 6) with `[k, i, j]` = force in DOF i
    /// due to motion j; `excitation`, `froude_krylov`, `diffraction`, `rao`
    /// (n_headings, n_omega, 6) complex, e^{iωt}; `mean_drift` a dict
    /// method → (n_headings, n_omega, 6); `wave_drift_damping` a list of
    /// (method, velocity_dof, (n_headings, n_omega, 6)).
    #[staticmethod]
    #[pyo3(signature = (name, source, omega_rad_s, headings_deg, added_mass, radiation_damping, excitation, *, rho_kg_m3=1025.0, g_m_s2=9.81, water_depth_m=None, forward_speed_m_s=0.0, reference_point_m=[0.0; 3], mass_matrix=None, hydrostatic_stiffness=None, external_damping=None, external_stiffness=None, added_mass_zero_frequency=None, added_mass_infinite_frequency=None, froude_krylov=None, diffraction=None, rao=None, mean_drift=None, wave_drift_damping=None, symmetry="undeclared"))]
    #[allow(clippy::too_many_arguments)]
    fn from_arrays(
        name: &str,
        source: &str,
        omega_rad_s: PyReadonlyArray1<'_, f64>,
        headings_deg: PyReadonlyArray1<'_, f64>,
        added_mass: PyReadonlyArray3<'_, f64>,
        radiation_damping: PyReadonlyArray3<'_, f64>,
        excitation: PyReadonlyArray3<'_, Complex64>,
        rho_kg_m3: f64,
        g_m_s2: f64,
        water_depth_m: Option<f64>,
        forward_speed_m_s: f64,
        reference_point_m: [f64; 3],
        mass_matrix: Option<PyReadonlyArray2<'_, f64>>,
        hydrostatic_stiffness: Option<PyReadonlyArray2<'_, f64>>,
        external_damping: Option<PyReadonlyArray2<'_, f64>>,
        external_stiffness: Option<PyReadonlyArray2<'_, f64>>,
        added_mass_zero_frequency: Option<PyReadonlyArray2<'_, f64>>,
        added_mass_infinite_frequency: Option<PyReadonlyArray2<'_, f64>>,
        froude_krylov: Option<PyReadonlyArray3<'_, Complex64>>,
        diffraction: Option<PyReadonlyArray3<'_, Complex64>>,
        rao: Option<PyReadonlyArray3<'_, Complex64>>,
        mean_drift: Option<HashMap<String, PyReadonlyArray3<'_, f64>>>,
        wave_drift_damping: Option<Vec<(String, usize, PyReadonlyArray3<'_, f64>)>>,
        symmetry: &str,
    ) -> PyResult<Self> {
        let mut db = HydroDb::new(name, source, vec1(&omega_rad_s), vec1(&headings_deg));
        let (nw, nh) = (db.omega_rad_s.len(), db.headings_deg.len());
        db.rho_kg_m3 = rho_kg_m3;
        db.g_m_s2 = g_m_s2;
        db.water_depth_m = depth_of(water_depth_m);
        db.forward_speed_m_s = forward_speed_m_s;
        db.reference_point_m = reference_point_m;
        db.symmetry = symmetry_of(symmetry)?;
        db.added_mass = matrices6("added_mass", &added_mass, nw)?;
        db.radiation_damping = matrices6("radiation_damping", &radiation_damping, nw)?;
        let table = |what: &str, a: &PyReadonlyArray3<'_, Complex64>| -> PyResult<HeadingFrequencyTable> {
            Ok(HeadingFrequencyTable {
                values: complex_table(what, a, nh, nw)?,
            })
        };
        db.excitation = table("excitation", &excitation)?;
        db.froude_krylov = froude_krylov.map(|a| table("froude_krylov", &a)).transpose()?;
        db.diffraction = diffraction.map(|a| table("diffraction", &a)).transpose()?;
        db.rao = rao.map(|a| table("rao", &a)).transpose()?;
        let m6 = |what: &str, a: Option<PyReadonlyArray2<'_, f64>>| a.map(|a| matrix6(what, &a)).transpose();
        if let Some(m) = m6("mass_matrix", mass_matrix)? {
            db.mass_matrix = m;
        }
        if let Some(m) = m6("hydrostatic_stiffness", hydrostatic_stiffness)? {
            db.hydrostatic_stiffness = m;
        }
        if let Some(m) = m6("external_damping", external_damping)? {
            db.external_damping = m;
        }
        if let Some(m) = m6("external_stiffness", external_stiffness)? {
            db.external_stiffness = m;
        }
        db.added_mass_zero_frequency = m6("added_mass_zero_frequency", added_mass_zero_frequency)?;
        db.added_mass_infinite_frequency =
            m6("added_mass_infinite_frequency", added_mass_infinite_frequency)?;
        let mut drift: Vec<(String, PyReadonlyArray3<'_, f64>)> =
            mean_drift.unwrap_or_default().into_iter().collect();
        drift.sort_by(|a, b| a.0.cmp(&b.0));
        for (method, a) in drift {
            let v = a.as_array();
            if v.shape() != [nh, nw, 6] {
                return Err(invalid(
                    &format!("mean_drift[{method:?}]"),
                    format!("must have shape ({nh}, {nw}, 6), got {:?}", v.shape()),
                ));
            }
            let values = (0..nh)
                .map(|h| (0..nw).map(|w| std::array::from_fn(|d| v[[h, w, d]])).collect())
                .collect();
            db.mean_drift.push(MeanDriftTable { method, values });
        }
        for (i, (method, velocity_dof, a)) in wave_drift_damping.unwrap_or_default().into_iter().enumerate() {
            let v = a.as_array();
            if v.shape() != [nh, nw, 6] {
                return Err(invalid(
                    &format!("wave_drift_damping[{i}]"),
                    format!("must have shape ({nh}, {nw}, 6), got {:?}", v.shape()),
                ));
            }
            let values = (0..nh)
                .map(|h| (0..nw).map(|w| std::array::from_fn(|d| v[[h, w, d]])).collect())
                .collect();
            db.wave_drift_damping.push(WaveDriftDampingTable {
                method,
                velocity_dof,
                values,
            });
        }
        db.validate().py_err()?;
        Ok(PyHydroDb { inner: db })
    }

    /// WAMIT numeric files of the database: a dict extension → text
    /// (`"1"`, `"3"`, `"4"`, `"hst"`, and `"8"`/`"9"` with drift).
    fn wamit_files(&self) -> HashMap<&'static str, String> {
        let db = &self.inner;
        let mut out = HashMap::new();
        out.insert("1", wamit::added_mass_damping_1(db));
        out.insert("3", wamit::excitation_3(db));
        if db.rao.is_some() {
            out.insert("4", wamit::rao_4(db));
        }
        out.insert("hst", wamit::hydrostatics_hst(db));
        if let Some(t) = wamit::mean_drift(db, "far_field", &[1, 2]) {
            out.insert("8", t);
        }
        if let Some(t) = wamit::mean_drift(db, "near_field", &[1, 2, 3, 4, 5, 6]) {
            out.insert("9", t);
        }
        out
    }

    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }
    #[getter]
    fn source(&self) -> &str {
        &self.inner.source
    }
    #[getter]
    fn rho_kg_m3(&self) -> f64 {
        self.inner.rho_kg_m3
    }
    #[getter]
    fn g_m_s2(&self) -> f64 {
        self.inner.g_m_s2
    }
    /// Water depth, m; None = infinite.
    #[getter]
    fn water_depth_m(&self) -> Option<f64> {
        self.inner.water_depth_m
    }
    #[getter]
    fn forward_speed_m_s(&self) -> f64 {
        self.inner.forward_speed_m_s
    }
    #[getter]
    fn reference_point_m(&self) -> [f64; 3] {
        self.inner.reference_point_m
    }
    /// "undeclared", "port_starboard" or "doubly".
    #[getter]
    fn symmetry(&self) -> &'static str {
        symmetry_name(self.inner.symmetry)
    }
    #[getter]
    fn omega_rad_s(&self) -> Vec<f64> {
        self.inner.omega_rad_s.clone()
    }
    #[getter]
    fn headings_deg(&self) -> Vec<f64> {
        self.inner.headings_deg.clone()
    }
    #[getter]
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        py_matrix6(py, &self.inner.mass_matrix)
    }
    #[getter]
    fn hydrostatic_stiffness<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        py_matrix6(py, &self.inner.hydrostatic_stiffness)
    }
    #[getter]
    fn external_damping<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        py_matrix6(py, &self.inner.external_damping)
    }
    #[getter]
    fn external_stiffness<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        py_matrix6(py, &self.inner.external_stiffness)
    }
    /// (n_omega, 6, 6), `[k, i, j]` = force in DOF i due to motion j.
    #[getter]
    fn added_mass<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        py_matrices6(py, &self.inner.added_mass)
    }
    /// (n_omega, 6, 6), as `added_mass`.
    #[getter]
    fn radiation_damping<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        py_matrices6(py, &self.inner.radiation_damping)
    }
    #[getter]
    fn added_mass_zero_frequency<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        self.inner
            .added_mass_zero_frequency
            .as_ref()
            .map(|m| py_matrix6(py, m))
    }
    #[getter]
    fn added_mass_infinite_frequency<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        self.inner
            .added_mass_infinite_frequency
            .as_ref()
            .map(|m| py_matrix6(py, m))
    }
    /// (n_headings, n_omega, 6) complex, per unit wave amplitude, e^{iωt}.
    #[getter]
    fn excitation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<Complex64>> {
        py_complex_table(py, &self.inner.excitation.values)
    }
    #[getter]
    fn froude_krylov<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray3<Complex64>>> {
        self.inner
            .froude_krylov
            .as_ref()
            .map(|t| py_complex_table(py, &t.values))
    }
    #[getter]
    fn diffraction<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray3<Complex64>>> {
        self.inner
            .diffraction
            .as_ref()
            .map(|t| py_complex_table(py, &t.values))
    }
    /// (n_headings, n_omega, 6) complex motion RAOs (m/m, rad/m), e^{iωt}.
    #[getter]
    fn rao<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray3<Complex64>>> {
        self.inner.rao.as_ref().map(|t| py_complex_table(py, &t.values))
    }
    /// Mean drift per method: dict method → (n_headings, n_omega, 6), N/m², N·m/m².
    #[getter]
    fn mean_drift<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for t in &self.inner.mean_drift {
            d.set_item(&t.method, py_real_table(py, &t.values))?;
        }
        Ok(d)
    }

    /// Wave drift damping tables: a list of dicts with `method` (e.g.
    /// "panel_low_speed_double_body"), `velocity_dof` (0 surge, 1 sway: the
    /// slow velocity the derivative is taken along) and `values`
    /// (n_headings, n_omega, 6): −∂X̄_k/∂u per unit amplitude², N·s/m³ (k = 1,
    /// 2, 3), N·s/m² (k = 4, 5, 6).
    #[getter]
    fn wave_drift_damping<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.inner
            .wave_drift_damping
            .iter()
            .map(|t| {
                let d = PyDict::new(py);
                d.set_item("method", &t.method)?;
                d.set_item("velocity_dof", t.velocity_dof)?;
                d.set_item("values", py_real_table(py, &t.values))?;
                Ok(d)
            })
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "HydroDb(name={:?}, source={:?}, {} frequencies, {} headings)",
            self.inner.name,
            self.inner.source,
            self.inner.omega_rad_s.len(),
            self.inner.headings_deg.len()
        )
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.inner == other.inner
    }

    /// Pickle through the JSON file format (serde round trip).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let text = slf.get().inner.to_json().py_err()?;
        let ctor = slf.get_type().getattr("from_json")?;
        Ok((ctor, (text,).into_pyobject(py)?))
    }
}
