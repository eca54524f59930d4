"""moorsim.HydroDb: JSON, WAMIT and Capytaine readers, the xarray layout,
pickling. Reference numbers: Capytaine 3.0.0's box barge
(crates/moorsim-hydro/tests/data/capytaine, made by make_capytaine_box.py:
its NetCDF dataset, its own WAMIT export and reference.json, the dataset's
values conjugated to e^{+iωt})."""

import json
import pickle
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import moorsim
from moorsim.hydrodb import DOF_NAMES, TIME_CONVENTION

DATA = Path(__file__).resolve().parents[2] / "crates" / "moorsim-hydro" / "tests" / "data" / "capytaine"


@pytest.fixture(scope="module")
def reference():
    r = json.loads((DATA / "reference.json").read_text())
    cplx = lambda t: np.array(t)[..., 0] + 1j * np.array(t)[..., 1]  # noqa: E731
    return {
        "omega": np.array(r["omega_rad_s"]),
        "headings": np.array(r["headings_deg"]),
        "added_mass": np.array(r["added_mass"]),
        "radiation_damping": np.array(r["radiation_damping"]),
        "excitation": cplx(r["excitation_force"]),
        "stiffness": np.array(r["hydrostatic_stiffness"]),
    }


@pytest.fixture(scope="module")
def netcdf_db():
    return moorsim.HydroDb.read_capytaine_netcdf(DATA / "box.nc")


def scale(a):
    return np.max(np.abs(a))


def test_capytaine_netcdf_matches_capytaine_values(netcdf_db, reference):
    db = netcdf_db
    np.testing.assert_allclose(db.omega_rad_s, reference["omega"], rtol=1e-12)
    np.testing.assert_allclose(db.headings_deg, reference["headings"], rtol=1e-12)
    # the file holds the dataset's doubles: equal to 1e-12 (JSON has 17 digits)
    np.testing.assert_allclose(db.added_mass, reference["added_mass"], rtol=1e-12,
                               atol=1e-12 * scale(reference["added_mass"]))
    np.testing.assert_allclose(db.radiation_damping, reference["radiation_damping"], rtol=1e-12,
                               atol=1e-12 * scale(reference["radiation_damping"]))
    np.testing.assert_allclose(db.excitation, reference["excitation"], rtol=1e-12,
                               atol=1e-12 * scale(reference["excitation"]))


def test_capytaine_wamit_export_matches(reference):
    db = moorsim.HydroDb.read_wamit(DATA / "box")
    # Capytaine's exporter prints 7 significant digits (%12.6e) and ω = 2π/PER
    # carries the period's rounding: 1.2e-6 relative, as
    # crates/moorsim-hydro/tests/wamit_read.rs. Its .1 file has I = radiating,
    # J = influenced, the transpose of WAMIT's A_ij (the box's A is not
    # exactly symmetric): compare with the transpose, as that test does.
    np.testing.assert_allclose(db.omega_rad_s, reference["omega"], rtol=1.2e-6)
    np.testing.assert_allclose(db.added_mass, np.transpose(reference["added_mass"], (0, 2, 1)),
                               rtol=1.2e-6, atol=1e-12)
    np.testing.assert_allclose(db.excitation.real, reference["excitation"].real, rtol=1.2e-6, atol=1e-12)
    np.testing.assert_allclose(db.excitation.imag, reference["excitation"].imag, rtol=1.2e-6, atol=1e-12)
    with pytest.raises(moorsim.Error, match="nothing"):
        moorsim.HydroDb.read_wamit(DATA / "nothing")


def test_capytaine_dataset_in_memory(netcdf_db):
    # the NetCDF file opened with xarray and its complex values merged: the
    # in-memory Capytaine layout (e^{-iωt}, radians), read back to the same db
    ds = xr.open_dataset(DATA / "box.nc", engine="scipy").load()
    for name in list(ds.data_vars):
        if "complex" in ds[name].dims:
            ds[name] = ds[name].sel(complex="re") + 1j * ds[name].sel(complex="im")
    ds = ds.drop_vars("complex")
    db = moorsim.HydroDb.from_dataset(ds)
    np.testing.assert_allclose(db.added_mass, netcdf_db.added_mass, rtol=1e-12, atol=0)
    np.testing.assert_allclose(db.excitation, netcdf_db.excitation, rtol=1e-12, atol=0)


def test_dataset_layout_and_round_trip(netcdf_db, reference):
    ds = netcdf_db.to_dataset()
    assert ds.attrs["time_convention"] == TIME_CONVENTION
    assert ds["added_mass"].dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds["excitation_force"].dims == ("omega", "wave_direction", "influenced_dof")
    assert list(ds["radiating_dof"].values) == DOF_NAMES
    np.testing.assert_allclose(ds["wave_direction"].values, np.radians(reference["headings"]))
    # Capytaine's layout: added_mass[radiating j, influenced i] = A_ij (force i due to j)
    a = reference["added_mass"]
    assert ds["added_mass"].sel(radiating_dof="Pitch", influenced_dof="Surge").values[0] == a[0][0][4]
    back = moorsim.HydroDb.from_dataset(ds)
    assert back == netcdf_db


def assert_same_db(a, b):
    # hydrodb.json round trip: serde_json (without its float_roundtrip
    # feature) parses a shortest-digits double to within 1 ulp, so the
    # values agree to 2.3e-16 relative (measured 2.2e-16), not bit for bit
    for name in ("added_mass", "radiation_damping", "excitation", "froude_krylov", "diffraction",
                 "mass_matrix", "hydrostatic_stiffness"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=2.3e-16, atol=0)
    assert (a.name, a.omega_rad_s, a.headings_deg, a.water_depth_m) == (b.name, b.omega_rad_s, b.headings_deg,
                                                                         b.water_depth_m)


def test_json_and_pickle_round_trip(netcdf_db, tmp_path):
    again = moorsim.HydroDb.from_json(netcdf_db.to_json())
    assert_same_db(again, netcdf_db)
    path = tmp_path / "hydrodb.json"
    netcdf_db.write_json(path)
    assert_same_db(moorsim.HydroDb.read_json(path), netcdf_db)
    assert_same_db(pickle.loads(pickle.dumps(netcdf_db)), netcdf_db)
    files = netcdf_db.wamit_files()
    assert {"1", "3", "hst"} <= set(files)


def test_errors_are_located(tmp_path):
    with pytest.raises(moorsim.Error, match="hydrodb.json:1"):
        moorsim.HydroDb.from_json("{ not json")
    with pytest.raises(moorsim.Error, match="excitation"):
        moorsim.hydrodb._moorsim.HydroDb.from_arrays(
            "x", "test", np.array([1.0]), np.array([180.0]), np.zeros((1, 6, 6)), np.zeros((1, 6, 6)),
            np.zeros((2, 1, 6), dtype=complex))
    with pytest.raises(moorsim.Error, match="strictly increasing"):
        moorsim.hydrodb._moorsim.HydroDb.from_arrays(
            "x", "test", np.array([2.0, 1.0]), np.array([180.0]), np.zeros((2, 6, 6)), np.zeros((2, 6, 6)),
            np.zeros((1, 2, 6), dtype=complex))
    with pytest.raises(moorsim.Error):
        moorsim.HydroDb.read_capytaine_netcdf(b"not a netcdf file")
