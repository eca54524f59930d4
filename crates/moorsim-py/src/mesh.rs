//! `moorsim.Mesh`, `moorsim.MassProperties`, mesh files, generators and
//! hydrostatics (moorsim-mesh).

use std::path::PathBuf;

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::convert::py_matrix6;
use crate::error::{IntoPy, invalid};
use moorsim_mesh::generators::{self, Spacing};
use moorsim_mesh::{Hydrostatics, MassProperties, Mesh, MeshFormat, Panel, Symmetry};

/// A panel mesh of the wetted surface (body axes x forward, y port, z up;
/// z = 0 the free surface; vertices counter-clockwise seen from the fluid).
///
/// `Mesh(vertices, panels, xz_symmetry=False, yz_symmetry=False)`:
/// `vertices` (n, 3) in m, `panels` (m, 4) 0-based vertex indices (a
/// triangle repeats its last index); a symmetry flag means the mesh stores
/// only the part y ≥ 0 (`xz_symmetry`) or x ≥ 0 (`yz_symmetry`).
#[pyclass(module = "moorsim._moorsim", name = "Mesh", frozen)]
#[derive(Clone)]
pub struct PyMesh {
    pub(crate) inner: Mesh,
}

fn format_of(format: Option<&str>) -> PyResult<Option<MeshFormat>> {
    match format {
        None => Ok(None),
        Some("gdf") => Ok(Some(MeshFormat::Gdf)),
        Some("stl") => Ok(Some(MeshFormat::Stl)),
        Some("nemoh") | Some("dat") => Ok(Some(MeshFormat::NemohDat)),
        Some(other) => Err(invalid(
            "format",
            format!("unknown mesh format `{other}`; use \"gdf\", \"stl\" or \"nemoh\""),
        )),
    }
}

/// Read a mesh file (GDF, STL or Nemoh `.dat`; the format from the
/// extension unless `format` is given: "gdf", "stl", "nemoh").
#[pyfunction]
#[pyo3(signature = (path, format=None))]
pub fn read_mesh(py: Python<'_>, path: PathBuf, format: Option<&str>) -> PyResult<PyMesh> {
    let format = format_of(format)?;
    let inner = py
        .detach(|| moorsim_mesh::read_mesh_file(&path, format))
        .py_err()?;
    Ok(PyMesh { inner })
}

/// Read a mesh from the bytes of a file; `name` is used in errors and,
/// without `format`, for the extension.
#[pyfunction]
#[pyo3(signature = (data, name, format=None))]
pub fn read_mesh_bytes(py: Python<'_>, data: Vec<u8>, name: &str, format: Option<&str>) -> PyResult<PyMesh> {
    let format = format_of(format)?;
    let inner = py
        .detach(|| moorsim_mesh::read_mesh(&data, name, format))
        .py_err()?;
    Ok(PyMesh { inner })
}

fn mesh_of(r: moorsim_core::Result<Mesh>, yz_symmetry: bool) -> PyResult<PyMesh> {
    let mesh = r.py_err()?;
    let inner = if yz_symmetry {
        let s = Symmetry {
            yz_plane: true,
            ..mesh.symmetry
        };
        mesh.symmetric_part(s).py_err()?
    } else {
        mesh
    };
    Ok(PyMesh { inner })
}

#[pymethods]
impl PyMesh {
    #[new]
    #[pyo3(signature = (vertices, panels, xz_symmetry=false, yz_symmetry=false))]
    fn new(
        vertices: PyReadonlyArray2<'_, f64>,
        panels: PyReadonlyArray2<'_, i64>,
        xz_symmetry: bool,
        yz_symmetry: bool,
    ) -> PyResult<Self> {
        let v = vertices.as_array();
        let p = panels.as_array();
        if v.ncols() != 3 {
            return Err(invalid(
                "vertices",
                format!("must have shape (n, 3), got {:?}", v.shape()),
            ));
        }
        if p.ncols() != 4 {
            return Err(invalid(
                "panels",
                format!("must have shape (m, 4), got {:?}", p.shape()),
            ));
        }
        let verts: Vec<[f64; 3]> = v.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect();
        let mut pans = Vec::with_capacity(p.nrows());
        for (k, r) in p.rows().into_iter().enumerate() {
            let idx: Vec<usize> = r
                .iter()
                .map(|&i| usize::try_from(i))
                .collect::<Result<_, _>>()
                .map_err(|_| invalid("panels", format!("panel {} has a negative vertex index", k + 1)))?;
            pans.push(Panel::quad(idx[0], idx[1], idx[2], idx[3]));
        }
        let symmetry = Symmetry {
            xz_plane: xz_symmetry,
            yz_plane: yz_symmetry,
        };
        Ok(PyMesh {
            inner: Mesh::new(verts, pans, symmetry, "Mesh").py_err()?,
        })
    }

    /// Box barge: length along x, beam along y, draft; panels along, across
    /// (even) and down; spacing "uniform" or "cosine".
    #[staticmethod]
    #[pyo3(signature = (length_m, beam_m, draft_m, panels_along, panels_across, panels_depth, *, spacing="uniform", xz_symmetry=false, yz_symmetry=false))]
    #[allow(clippy::too_many_arguments)]
    fn box_barge(
        length_m: f64,
        beam_m: f64,
        draft_m: f64,
        panels_along: usize,
        panels_across: usize,
        panels_depth: usize,
        spacing: &str,
        xz_symmetry: bool,
        yz_symmetry: bool,
    ) -> PyResult<Self> {
        let spacing = match spacing {
            "uniform" => Spacing::Uniform,
            "cosine" => Spacing::Cosine,
            other => {
                return Err(invalid(
                    "spacing",
                    format!("unknown spacing `{other}`; use \"uniform\" or \"cosine\""),
                ));
            }
        };
        mesh_of(
            generators::box_barge_spaced(
                length_m,
                beam_m,
                draft_m,
                panels_along,
                panels_across,
                panels_depth,
                xz_symmetry,
                spacing,
            ),
            yz_symmetry,
        )
    }

    /// Vertical circular cylinder on the z axis from z = −draft to the waterline.
    #[staticmethod]
    #[pyo3(signature = (radius_m, draft_m, panels_around, panels_depth, *, panels_radial=4, bottom_mounted=false, xz_symmetry=false, yz_symmetry=false))]
    #[allow(clippy::too_many_arguments)]
    fn cylinder(
        radius_m: f64,
        draft_m: f64,
        panels_around: usize,
        panels_depth: usize,
        panels_radial: usize,
        bottom_mounted: bool,
        xz_symmetry: bool,
        yz_symmetry: bool,
    ) -> PyResult<Self> {
        mesh_of(
            generators::vertical_cylinder(
                radius_m,
                draft_m,
                panels_around,
                panels_radial,
                panels_depth,
                bottom_mounted,
                xz_symmetry,
            ),
            yz_symmetry,
        )
    }

    /// Wetted part of a sphere with its centre at z = −centre_depth_m.
    #[staticmethod]
    #[pyo3(signature = (radius_m, centre_depth_m, panels_around, panels_polar, *, xz_symmetry=false, yz_symmetry=false))]
    fn sphere(
        radius_m: f64,
        centre_depth_m: f64,
        panels_around: usize,
        panels_polar: usize,
        xz_symmetry: bool,
        yz_symmetry: bool,
    ) -> PyResult<Self> {
        mesh_of(
            generators::sphere(radius_m, centre_depth_m, panels_around, panels_polar, xz_symmetry),
            yz_symmetry,
        )
    }

    /// The floating hemisphere (centre on the free surface; Hulme 1982).
    #[staticmethod]
    #[pyo3(signature = (radius_m, panels_around, panels_polar, *, xz_symmetry=false, yz_symmetry=false))]
    fn hemisphere(
        radius_m: f64,
        panels_around: usize,
        panels_polar: usize,
        xz_symmetry: bool,
        yz_symmetry: bool,
    ) -> PyResult<Self> {
        mesh_of(
            generators::hemisphere(radius_m, panels_around, panels_polar, xz_symmetry),
            yz_symmetry,
        )
    }

    /// The Wigley hull y = ±(B/2)(1 − (2x/L)²)(1 − (z/T)²).
    #[staticmethod]
    #[pyo3(signature = (length_m, beam_m, draft_m, panels_along, panels_depth, *, xz_symmetry=false, yz_symmetry=false))]
    fn wigley(
        length_m: f64,
        beam_m: f64,
        draft_m: f64,
        panels_along: usize,
        panels_depth: usize,
        xz_symmetry: bool,
        yz_symmetry: bool,
    ) -> PyResult<Self> {
        mesh_of(
            generators::wigley(length_m, beam_m, draft_m, panels_along, panels_depth, xz_symmetry),
            yz_symmetry,
        )
    }

    /// Vertex coordinates, (n, 3) array, m.
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let v = &self.inner.vertices;
        Array2::from_shape_fn((v.len(), 3), |(i, j)| v[i][j]).into_pyarray(py)
    }

    /// Panels, (m, 4) array of 0-based vertex indices.
    #[getter]
    fn panels<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<i64>> {
        let p = &self.inner.panels;
        Array2::from_shape_fn((p.len(), 4), |(i, j)| p[i].vertices[j] as i64).into_pyarray(py)
    }

    /// True when the mesh stores only y ≥ 0 (the plane y = 0 is a symmetry plane).
    #[getter]
    fn xz_symmetry(&self) -> bool {
        self.inner.symmetry.xz_plane
    }

    /// True when the mesh stores only x ≥ 0 (the plane x = 0 is a symmetry plane).
    #[getter]
    fn yz_symmetry(&self) -> bool {
        self.inner.symmetry.yz_plane
    }

    /// Stored panels (not counting symmetry images).
    #[getter]
    fn n_panels(&self) -> usize {
        self.inner.n_panels()
    }

    /// Panels of the full body (symmetry images included).
    #[getter]
    fn n_panels_full(&self) -> usize {
        self.inner.n_panels_full()
    }

    /// Wetted area of the stored panels, m².
    #[getter]
    fn area_m2(&self) -> f64 {
        self.inner.area_m2()
    }

    /// The full body: the stored part and its mirror images.
    fn full(&self) -> Self {
        PyMesh {
            inner: self.inner.full(),
        }
    }

    /// Hydrostatics in water of density `rho_kg_m3` and gravity `g_m_s2`,
    /// stiffness about `reference_point_m`, with the gravity terms of `mass`
    /// when given: a dict of the `moorsim_mesh::Hydrostatics` fields
    /// (`stiffness` a (6, 6) array; `gm_*` None without mass).
    #[pyo3(signature = (rho_kg_m3=1025.0, g_m_s2=9.81, reference_point_m=[0.0; 3], mass=None))]
    fn hydrostatics<'py>(
        &self,
        py: Python<'py>,
        rho_kg_m3: f64,
        g_m_s2: f64,
        reference_point_m: [f64; 3],
        mass: Option<PyRef<'py, PyMassProperties>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let mesh = &self.inner;
        let mass = mass.map(|m| m.inner);
        let h = py
            .detach(|| Hydrostatics::compute(mesh, rho_kg_m3, g_m_s2, reference_point_m, mass.as_ref()))
            .py_err()?;
        hydrostatics_dict(py, &h)
    }

    fn __repr__(&self) -> String {
        format!(
            "Mesh({} vertices, {} panels, xz_symmetry={}, yz_symmetry={})",
            self.inner.vertices.len(),
            self.inner.n_panels(),
            self.inner.symmetry.xz_plane,
            self.inner.symmetry.yz_plane
        )
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.inner == other.inner
    }

    /// Pickle as the constructor's arguments (vertices, panels, symmetry).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let me = slf.get();
        let args = (me.vertices(py), me.panels(py), me.xz_symmetry(), me.yz_symmetry());
        Ok((slf.get_type().into_any(), args.into_pyobject(py)?))
    }
}

fn hydrostatics_dict<'py>(py: Python<'py>, h: &Hydrostatics) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("volume_m3", h.volume_m3)?;
    d.set_item("volume_forms_m3", h.volume_forms_m3)?;
    d.set_item("volume_spread", h.volume_spread)?;
    d.set_item("centre_of_buoyancy_m", h.centre_of_buoyancy_m)?;
    d.set_item("wetted_area_m2", h.wetted_area_m2)?;
    d.set_item("waterplane_area_m2", h.waterplane_area_m2)?;
    d.set_item("waterplane_centroid_m", h.waterplane_centroid_m)?;
    d.set_item("waterplane_i_transverse_m4", h.waterplane_i_transverse_m4)?;
    d.set_item("waterplane_i_longitudinal_m4", h.waterplane_i_longitudinal_m4)?;
    d.set_item("bm_transverse_m", h.bm_transverse_m)?;
    d.set_item("bm_longitudinal_m", h.bm_longitudinal_m)?;
    d.set_item("gm_transverse_m", h.gm_transverse_m)?;
    d.set_item("gm_longitudinal_m", h.gm_longitudinal_m)?;
    d.set_item("reference_point_m", h.reference_point_m)?;
    d.set_item("stiffness", py_matrix6(py, &h.stiffness))?;
    d.set_item("displaced_mass_kg", h.displaced_mass_kg)?;
    Ok(d)
}

/// Rigid-body mass properties: mass, centre of gravity and the inertia
/// tensor about it. `MassProperties(mass_kg, cog_m, radii_of_gyration_m)`
/// or `MassProperties.from_inertia_tensor(mass_kg, cog_m, inertia_kg_m2)`.
#[pyclass(module = "moorsim._moorsim", name = "MassProperties", frozen)]
#[derive(Clone)]
pub struct PyMassProperties {
    pub(crate) inner: MassProperties,
}

#[pymethods]
impl PyMassProperties {
    /// From the radii of gyration (k_xx, k_yy, k_zz) about the COG, m.
    #[new]
    fn new(mass_kg: f64, cog_m: [f64; 3], radii_of_gyration_m: [f64; 3]) -> PyResult<Self> {
        Ok(PyMassProperties {
            inner: MassProperties::from_radii_of_gyration(mass_kg, cog_m, radii_of_gyration_m).py_err()?,
        })
    }

    /// From the 3×3 inertia tensor about the COG, kg·m².
    #[staticmethod]
    fn from_inertia_tensor(mass_kg: f64, cog_m: [f64; 3], inertia_kg_m2: [[f64; 3]; 3]) -> PyResult<Self> {
        Ok(PyMassProperties {
            inner: MassProperties::from_inertia_tensor(mass_kg, cog_m, inertia_kg_m2).py_err()?,
        })
    }

    #[getter]
    fn mass_kg(&self) -> f64 {
        self.inner.mass_kg
    }

    #[getter]
    fn cog_m(&self) -> [f64; 3] {
        self.inner.cog_m
    }

    /// Inertia tensor about the COG, kg·m².
    #[getter]
    fn inertia_kg_m2(&self) -> [[f64; 3]; 3] {
        self.inner.inertia_cog_kg_m2
    }

    /// The 6×6 rigid-body mass matrix about `reference_point_m`.
    #[pyo3(signature = (reference_point_m=[0.0; 3]))]
    fn mass_matrix<'py>(&self, py: Python<'py>, reference_point_m: [f64; 3]) -> Bound<'py, PyArray2<f64>> {
        py_matrix6(py, &self.inner.mass_matrix(reference_point_m))
    }

    fn __repr__(&self) -> String {
        format!(
            "MassProperties(mass_kg={}, cog_m={:?}, inertia_kg_m2={:?})",
            self.inner.mass_kg, self.inner.cog_m, self.inner.inertia_cog_kg_m2
        )
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.inner == other.inner
    }

    /// Pickle as `from_inertia_tensor(mass, cog, inertia)`.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let m = &slf.get().inner;
        let ctor = slf.get_type().getattr("from_inertia_tensor")?;
        Ok((ctor, (m.mass_kg, m.cog_m, m.inertia_cog_kg_m2).into_pyobject(py)?))
    }
}
