"""The hydrodynamic database (HydroDb) and its conversions: the library's
``hydrodb.json``, WAMIT files, Capytaine NetCDF files and datasets, and an
``xarray.Dataset`` with Capytaine's variable and dimension names.

The dataset keeps moorsim's conventions, stated in its attributes:

* complex amplitudes are Re{X e^{+iωt}} (WAMIT's); Capytaine's are
  Re{X e^{-iωt}}: take the complex conjugate to compare;
* ``wave_direction`` is the direction the waves travel towards, in radians
  counter-clockwise from body x (Capytaine's definition; 180° = π = head seas),
  with the degrees in the coordinate ``wave_direction_deg``;
* moments, rotations and phases refer to the reference point
  (attribute ``reference_point_m``; the mesh origin for ``moorsim.bem``).
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np
import xarray as xr

from . import _moorsim

__all__ = ["DOF_NAMES", "HydroDb", "TIME_CONVENTION"]

#: Capytaine's names of the six rigid-body DOFs, in moorsim's order.
DOF_NAMES = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
# the slow velocity of a wave drift damping table (`velocity_dof`)
_VELOCITY_NAMES = {0: "surge", 1: "sway"}
#: The ``time_convention`` attribute of the datasets moorsim writes.
TIME_CONVENTION = "exp(+i omega t)"

_CONVENTION_NOTE = (
    "moorsim conventions: complex amplitudes are Re{X exp(+i omega t)} (WAMIT); "
    "Capytaine uses exp(-i omega t), so conjugate to compare. wave_direction is the "
    "direction of travel, rad, counter-clockwise from body x (pi = head seas). "
    "Moments and phases refer to reference_point_m. added_mass[omega, radiating_dof=j, "
    "influenced_dof=i] is the force in DOF i due to motion j (Capytaine's layout)."
)


class HydroDb:
    """The hydrodynamic database: added mass and damping per frequency,
    excitation, RAOs and mean drift per heading and frequency, mass and
    stiffness matrices (moorsim-hydro's ``HydroDb``).

    Arrays (numpy): ``omega_rad_s`` (n_omega), ``headings_deg`` (n_headings),
    ``added_mass``, ``radiation_damping`` (n_omega, 6, 6) with ``[k, i, j]`` the
    force in DOF i due to motion j, ``excitation``, ``froude_krylov``,
    ``diffraction``, ``rao`` (n_headings, n_omega, 6) complex (e^{iωt}),
    ``mean_drift`` (dict method -> (n_headings, n_omega, 6)),
    ``wave_drift_damping`` (list of dicts: ``method``, ``velocity_dof`` 0 surge /
    1 sway, ``values`` (n_headings, n_omega, 6) = −∂X̄_k/∂u), ``mass_matrix``,
    ``hydrostatic_stiffness``, ``external_damping``, ``external_stiffness`` (6, 6).
    Pickles through its JSON form.
    """

    __slots__ = ("_db",)

    def __init__(self, db: _moorsim.HydroDb):
        if not isinstance(db, _moorsim.HydroDb):
            raise TypeError("HydroDb wraps a moorsim._moorsim.HydroDb; use HydroDb.from_json, "
                            "read_json, read_wamit, read_capytaine_netcdf or from_dataset")
        self._db = db

    # -- files -----------------------------------------------------------
    @classmethod
    def from_json(cls, text: str, source_name: str = "hydrodb.json") -> HydroDb:
        """From ``hydrodb.json`` text (the file every moorsim solver writes)."""
        return cls(_moorsim.HydroDb.from_json(text, source_name))

    def to_json(self) -> str:
        """The database as ``hydrodb.json`` text."""
        return self._db.to_json()

    @classmethod
    def read_json(cls, path: str | os.PathLike[str]) -> HydroDb:
        """Read a ``hydrodb.json`` file."""
        with open(path, encoding="utf-8") as f:
            return cls.from_json(f.read(), os.fspath(path))

    def write_json(self, path: str | os.PathLike[str]) -> None:
        """Write a ``hydrodb.json`` file."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.to_json())

    @classmethod
    def read_wamit(cls, prefix: str | os.PathLike[str], **options: Any) -> HydroDb:
        """Read the WAMIT files ``prefix.1``, ``.3``, ``.4``, ``.hst``, ``.8``, ...
        that exist. Options (keywords): ``ulen_m``, ``rho_kg_m3``, ``g_m_s2``,
        ``water_depth_m`` (None = infinite), ``reference_point_m``,
        ``frequency_column`` ("period" or "omega"), ``mass_matrix`` (6x6),
        ``symmetry`` ("undeclared", "port_starboard", "doubly")."""
        return cls(_moorsim.HydroDb.read_wamit(os.fspath(prefix), **options))

    def wamit_files(self) -> dict[str, str]:
        """WAMIT numeric files of the database: extension -> text."""
        return self._db.wamit_files()

    @classmethod
    def read_capytaine_netcdf(
        cls,
        source: str | os.PathLike[str] | bytes,
        rotation_center_m: tuple[float, float, float] = (0.0, 0.0, 0.0),
        symmetry: str = "undeclared",
    ) -> HydroDb:
        """Read a Capytaine dataset saved as NetCDF-3 (complex values split with
        ``capytaine.io.xarray.separate_complex_values``), from a path or bytes.
        ``rotation_center_m`` is the body's rotation centre (the reference point)."""
        if not isinstance(source, (bytes, bytearray)):
            source = os.fspath(source)
        return cls(_moorsim.HydroDb.read_capytaine_netcdf(
            source, rotation_center_m=list(rotation_center_m), symmetry=symmetry))

    @classmethod
    def from_capytaine_dataset(
        cls,
        ds: xr.Dataset,
        rotation_center_m: tuple[float, float, float] | None = None,
        symmetry: str = "undeclared",
    ) -> HydroDb:
        """From a dataset made by Capytaine (``fill_dataset``), in memory. It is
        written as NetCDF-3 (needs scipy) and read by the same reader as
        :meth:`read_capytaine_netcdf`, which converts Capytaine's conventions.
        ``rotation_center_m`` defaults to the dataset's ``rotation_center``."""
        if rotation_center_m is None:
            if "rotation_center" in ds.coords:
                rotation_center_m = tuple(float(v) for v in np.ravel(ds.coords["rotation_center"].values))
            else:
                rotation_center_m = (0.0, 0.0, 0.0)
        keep = [v for v in ("added_mass", "radiation_damping", "excitation_force", "Froude_Krylov_force",
                            "diffraction_force", "hydrostatic_stiffness", "inertia_matrix") if v in ds]
        small = ds[keep]
        small = small.drop_vars([c for c in small.coords if c not in small.dims
                                 and c not in ("rho", "g", "water_depth")])
        for name in ("rho", "g", "water_depth"):
            if name in ds.coords or name in ds:
                small[name] = float(np.ravel(ds[name].values)[0])
        data = _separate_complex(small).to_netcdf(format="NETCDF3_64BIT", engine="scipy")
        return cls.read_capytaine_netcdf(bytes(data), rotation_center_m, symmetry)

    # -- xarray ----------------------------------------------------------
    def to_dataset(self) -> xr.Dataset:
        """The database as an ``xarray.Dataset`` with Capytaine's names
        (``added_mass``, ``radiation_damping``, ``excitation_force``,
        ``Froude_Krylov_force``, ``diffraction_force``, ``inertia_matrix``,
        ``hydrostatic_stiffness``; dimensions ``omega``, ``wave_direction``,
        ``radiating_dof``, ``influenced_dof``) and moorsim's conventions
        (module docstring), plus ``rao``, ``mean_drift_<method>``,
        ``wave_drift_damping`` (surge velocity), ``wave_drift_damping_sway``
        (attributes ``method``, ``velocity_dof``),
        ``external_damping``, ``external_stiffness``,
        ``added_mass_zero_frequency``, ``added_mass_infinite_frequency``."""
        db = self._db
        omega = np.asarray(db.omega_rad_s, dtype=float)
        headings = np.asarray(db.headings_deg, dtype=float)
        depth = db.water_depth_m
        coords = {
            "omega": ("omega", omega, {"units": "rad/s", "long_name": "wave angular frequency"}),
            "period": ("omega", 2 * np.pi / omega, {"units": "s"}),
            "wave_direction": ("wave_direction", np.radians(headings),
                               {"units": "rad", "long_name": "direction the waves travel towards, "
                                "counter-clockwise from body x (pi = head seas)"}),
            "wave_direction_deg": ("wave_direction", headings, {"units": "deg"}),
            "radiating_dof": ("radiating_dof", DOF_NAMES),
            "influenced_dof": ("influenced_dof", DOF_NAMES),
            "rho": db.rho_kg_m3,
            "g": db.g_m_s2,
            "water_depth": np.inf if depth is None else depth,
            "forward_speed": db.forward_speed_m_s,
        }
        rad = ("omega", "radiating_dof", "influenced_dof")
        wave = ("omega", "wave_direction", "influenced_dof")
        mat = ("influenced_dof", "radiating_dof")
        data: dict[str, Any] = {
            # [k, i, j] = force i due to motion j  ->  [k, radiating j, influenced i]
            "added_mass": (rad, np.transpose(db.added_mass, (0, 2, 1))),
            "radiation_damping": (rad, np.transpose(db.radiation_damping, (0, 2, 1))),
            "excitation_force": (wave, np.transpose(db.excitation, (1, 0, 2))),
            "inertia_matrix": (mat, db.mass_matrix),
            "hydrostatic_stiffness": (mat, db.hydrostatic_stiffness),
            "external_damping": (mat, db.external_damping),
            "external_stiffness": (mat, db.external_stiffness),
        }
        for name, table in (("Froude_Krylov_force", db.froude_krylov), ("diffraction_force", db.diffraction)):
            if table is not None:
                data[name] = (wave, np.transpose(table, (1, 0, 2)))
        if db.rao is not None:
            data["rao"] = (("omega", "wave_direction", "radiating_dof"), np.transpose(db.rao, (1, 0, 2)))
        for method, table in db.mean_drift.items():
            data[f"mean_drift_{method}"] = (wave, np.transpose(table, (1, 0, 2)))
        for t in db.wave_drift_damping:
            dof = int(t["velocity_dof"])
            name = "wave_drift_damping" if dof == 0 else f"wave_drift_damping_{_VELOCITY_NAMES.get(dof, f'dof{dof}')}"
            data[name] = xr.Variable(wave, np.transpose(t["values"], (1, 0, 2)),
                                     {"method": t["method"], "velocity_dof": dof,
                                      "long_name": "-d(mean drift)/d(slow velocity) per unit amplitude^2",
                                      "units": "N s/m^3 (forces), N s/m^2 (moments)"})
        for name in ("added_mass_zero_frequency", "added_mass_infinite_frequency"):
            m = getattr(db, name)
            if m is not None:
                data[name] = (("radiating_dof", "influenced_dof"), np.transpose(m))
        attrs = {
            "name": db.name,
            "source": db.source,
            "time_convention": TIME_CONVENTION,
            "wave_direction_convention": "direction of travel, counter-clockwise from body x; pi = head seas",
            "reference_point_m": list(db.reference_point_m),
            "symmetry": db.symmetry,
            "conventions": _CONVENTION_NOTE,
            "moorsim_version": _moorsim.__version__,
        }
        return xr.Dataset(data_vars=data, coords=coords, attrs=attrs)

    @classmethod
    def from_dataset(cls, ds: xr.Dataset) -> HydroDb:
        """From a dataset in moorsim's layout (:meth:`to_dataset`). A dataset
        without ``time_convention = "exp(+i omega t)"`` is taken as Capytaine's
        (:meth:`from_capytaine_dataset`, which converts its conventions)."""
        if ds.attrs.get("time_convention") != TIME_CONVENTION:
            return cls.from_capytaine_dataset(ds)
        ds = ds.transpose("omega", "wave_direction", "radiating_dof", "influenced_dof", ...)
        ds = ds.sel(radiating_dof=DOF_NAMES, influenced_dof=DOF_NAMES)

        def wave_table(name: str) -> np.ndarray | None:
            if name not in ds:
                return None
            dims = ("wave_direction", "omega", "radiating_dof" if name == "rao" else "influenced_dof")
            return np.ascontiguousarray(ds[name].transpose(*dims).values, dtype=complex)

        def matrix(name: str) -> np.ndarray | None:
            if name not in ds:
                return None
            return np.ascontiguousarray(ds[name].transpose("influenced_dof", "radiating_dof").values, dtype=float)

        def radiation(name: str) -> np.ndarray:
            return np.ascontiguousarray(
                ds[name].transpose("omega", "influenced_dof", "radiating_dof").values, dtype=float)

        if "wave_direction_deg" in ds.coords:
            headings = np.asarray(ds["wave_direction_deg"].values, dtype=float)
        else:
            headings = np.degrees(np.asarray(ds["wave_direction"].values, dtype=float))
        depth = float(np.ravel(ds["water_depth"].values)[0]) if "water_depth" in ds else np.inf
        drift = {}
        for name in ds.data_vars:
            if str(name).startswith("mean_drift_"):
                drift[str(name)[len("mean_drift_"):]] = np.ascontiguousarray(
                    ds[name].transpose("wave_direction", "omega", "influenced_dof").values, dtype=float)
        damping = []
        for name in ds.data_vars:
            if str(name) == "wave_drift_damping" or str(name).startswith("wave_drift_damping_"):
                da = ds[name]
                damping.append((str(da.attrs.get("method", "table")), int(da.attrs.get("velocity_dof", 0)),
                                np.ascontiguousarray(da.transpose("wave_direction", "omega", "influenced_dof").values,
                                                     dtype=float)))
        damping.sort(key=lambda t: t[1])
        limits = {}
        for name in ("added_mass_zero_frequency", "added_mass_infinite_frequency"):
            if name in ds:
                limits[name] = np.ascontiguousarray(
                    ds[name].transpose("influenced_dof", "radiating_dof").values, dtype=float)
        db = _moorsim.HydroDb.from_arrays(
            str(ds.attrs.get("name", "dataset")),
            str(ds.attrs.get("source", "xarray dataset")),
            np.asarray(ds["omega"].values, dtype=float),
            headings,
            radiation("added_mass"),
            radiation("radiation_damping"),
            wave_table("excitation_force"),
            rho_kg_m3=float(np.ravel(ds["rho"].values)[0]) if "rho" in ds else 1025.0,
            g_m_s2=float(np.ravel(ds["g"].values)[0]) if "g" in ds else 9.81,
            water_depth_m=None if not np.isfinite(depth) else depth,
            forward_speed_m_s=float(np.ravel(ds["forward_speed"].values)[0]) if "forward_speed" in ds else 0.0,
            reference_point_m=[float(v) for v in ds.attrs.get("reference_point_m", (0.0, 0.0, 0.0))],
            mass_matrix=matrix("inertia_matrix"),
            hydrostatic_stiffness=matrix("hydrostatic_stiffness"),
            external_damping=matrix("external_damping"),
            external_stiffness=matrix("external_stiffness"),
            froude_krylov=wave_table("Froude_Krylov_force"),
            diffraction=wave_table("diffraction_force"),
            rao=wave_table("rao"),
            mean_drift=drift,
            wave_drift_damping=damping,
            symmetry=str(ds.attrs.get("symmetry", "undeclared")),
            **limits,
        )
        return cls(db)

    # -- values ----------------------------------------------------------
    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self._db, name)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, HydroDb) and self._db == other._db

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return repr(self._db)

    def __reduce__(self):
        return (HydroDb, (self._db,))


def _separate_complex(ds: xr.Dataset) -> xr.Dataset:
    """Complex variables split on a leading ``complex`` dimension (re, im), as
    Capytaine's ``separate_complex_values`` does."""
    ds = ds.copy()
    for name in list(ds.data_vars):
        da = ds[name]
        if np.iscomplexobj(da.values):
            ds[name] = xr.DataArray(np.asarray((da.values.real, da.values.imag)),
                                    dims=("complex",) + da.dims)
    if "complex" in ds.dims:
        ds.coords["complex"] = ["re", "im"]
    return ds
