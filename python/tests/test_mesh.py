"""moorsim.mesh: files, generators, hydrostatics, pickling, errors."""

import math
import pickle

import numpy as np
import pytest

import moorsim
from conftest import G, RHO


def test_box_hydrostatics_exact():
    # A box is represented exactly by flat panels: volume L·B·T, z_B = −T/2,
    # A_wp = L·B, C33 = ρ g L B, BM_T = B²/(12 T) -- analytic, to rounding.
    L, B, T = 100.0, 20.0, 10.0
    mesh = moorsim.Mesh.box_barge(L, B, T, 10, 4, 3)
    h = mesh.hydrostatics(RHO, G)
    assert h["volume_m3"] == pytest.approx(L * B * T, rel=1e-12)
    assert h["centre_of_buoyancy_m"][2] == pytest.approx(-T / 2, rel=1e-12)
    assert h["waterplane_area_m2"] == pytest.approx(L * B, rel=1e-12)
    assert h["stiffness"][2, 2] == pytest.approx(RHO * G * L * B, rel=1e-12)
    assert h["bm_transverse_m"] == pytest.approx(B**2 / (12 * T), rel=1e-12)
    assert h["gm_transverse_m"] is None
    mass = moorsim.MassProperties(RHO * L * B * T, [0.0, 0.0, -2.0], [7.0, 25.0, 25.0])
    gm = mesh.hydrostatics(RHO, G, mass=mass)["gm_transverse_m"]
    assert gm == pytest.approx(-T / 2 + B**2 / (12 * T) + 2.0, rel=1e-12)


def test_generators_and_symmetry():
    full = moorsim.Mesh.cylinder(5.0, 10.0, 16, 4)
    half = moorsim.Mesh.cylinder(5.0, 10.0, 16, 4, xz_symmetry=True)
    quarter = moorsim.Mesh.cylinder(5.0, 10.0, 16, 4, xz_symmetry=True, yz_symmetry=True)
    assert half.xz_symmetry and not half.yz_symmetry
    assert quarter.n_panels_full == half.n_panels_full == full.n_panels
    assert half.full().n_panels == full.n_panels
    # the Wigley hull's volume is exactly (4/9) L B T (generator docs); the
    # panel approximation converges to it (2 % on this coarse mesh)
    w = moorsim.Mesh.wigley(100.0, 10.0, 6.25, 20, 8, xz_symmetry=True)
    assert w.hydrostatics()["volume_m3"] == pytest.approx(4 / 9 * 100 * 10 * 6.25, rel=0.02)
    s = moorsim.Mesh.sphere(1.0, 3.0, 32, 16)
    assert s.hydrostatics()["volume_m3"] == pytest.approx(4 / 3 * math.pi, rel=0.02)


def test_constructor_and_arrays_round_trip():
    m = moorsim.Mesh.box_barge(10.0, 4.0, 2.0, 4, 2, 2, xz_symmetry=True)
    again = moorsim.Mesh(m.vertices, m.panels, xz_symmetry=True)
    assert again == m
    assert m.vertices.shape[1] == 3 and m.panels.shape[1] == 4


@pytest.mark.parametrize("ext", ["gdf", "stl", "dat"])
def test_read_files(tmp_path, ext):
    # write the box with the library's own writers through the WAMIT GDF text:
    # a hand-written GDF of one panel, and STL/Nemoh of the same panel
    texts = {
        "gdf": "header\n1.0 9.81\n0 0\n1\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n",
        "stl": "solid t\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 -1\nvertex 1 1 -1\nvertex 1 0 -1\n"
               "endloop\nendfacet\nendsolid t\n",
        "dat": "2 0\n1 0 0 -1\n2 1 0 -1\n3 1 1 -1\n4 0 1 -1\n0 0 0 0\n1 2 3 4\n0 0 0 0\n",
    }
    path = tmp_path / f"one.{ext}"
    path.write_text(texts[ext])
    mesh = moorsim.read_mesh(path)
    assert mesh.n_panels == 1
    assert mesh.area_m2 == pytest.approx(1.0 if ext != "stl" else 0.5)
    again = moorsim.mesh.read_mesh_bytes(path.read_bytes(), path.name)
    assert again == mesh


def test_errors_are_moorsim_errors(tmp_path):
    with pytest.raises(moorsim.Error, match="radius_m"):
        moorsim.Mesh.hemisphere(-1.0, 16, 6)
    with pytest.raises(ValueError):  # moorsim.Error is a ValueError
        moorsim.Mesh.box_barge(10.0, 4.0, 2.0, 4, 3, 2)  # panels_across must be even
    bad = tmp_path / "bad.gdf"
    bad.write_text("header\n1.0 9.81\n0 0\n2\n0 0 -1\n")
    with pytest.raises(moorsim.Error, match="bad.gdf"):
        moorsim.read_mesh(bad)
    with pytest.raises(moorsim.Error, match="format"):
        moorsim.read_mesh(bad, format="obj")
    with pytest.raises(moorsim.Error, match="panel 1"):
        moorsim.Mesh(np.zeros((3, 3)), np.array([[0, 1, 2, 5]]))


def test_pickle_mesh_and_mass():
    m = moorsim.Mesh.hemisphere(1.0, 16, 6, xz_symmetry=True)
    assert pickle.loads(pickle.dumps(m)) == m
    mass = moorsim.MassProperties(1000.0, [0.0, 0.0, -0.5], [1.0, 2.0, 3.0])
    back = pickle.loads(pickle.dumps(mass))
    assert back == mass
    np.testing.assert_array_equal(back.mass_matrix(), mass.mass_matrix())
