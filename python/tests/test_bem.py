"""moorsim.bem: the panel method on the floating hemisphere against Hulme
(1982), the dataset layout against Capytaine's names, the GIL, errors; and,
where Capytaine is installed, the same mesh solved by Capytaine."""

import math
import threading
import time

import numpy as np
import pytest

import moorsim
from conftest import G, RHO, hemisphere_mass

VOLUME = 2.0 / 3.0 * math.pi  # R = 1 m


def test_hulme_heave_and_surge():
    # Hulme (1982) Tables 1 and 2 (the numbers of crates/moorsim-bem/tests/
    # hemisphere.rs), A/(ρV) and B/(ρωV). Same mesh as that test: 48 x 16 =
    # 768 panels, both symmetry planes. Tolerance 3 % (B11 5 %): the
    # constant-panel source method's discretisation error at this resolution
    # (A33 at KR = 1: 2.3 % / 1.9 % / 1.4 % at 384 / 768 / 1536 panels,
    # docs/validation/bem.md).
    mesh = moorsim.Mesh.hemisphere(1.0, 48, 16, xz_symmetry=True, yz_symmetry=True)
    table = [(0.5, 0.5861, 0.3391, 0.6439, 0.0987), (1.0, 0.4284, 0.2484, 0.5740, 0.3535)]
    omega = [math.sqrt(kr * G) for kr, *_ in table]
    ds = moorsim.bem.solve(mesh, omega, [180.0], mass=hemisphere_mass(), rho_kg_m3=RHO, g_m_s2=G)
    for k, (kr, a33, b33, a11, b11) in enumerate(table):
        w = omega[k]
        a = ds["added_mass"].isel(omega=k)
        b = ds["radiation_damping"].isel(omega=k)
        na33 = float(a.sel(radiating_dof="Heave", influenced_dof="Heave")) / (RHO * VOLUME)
        nb33 = float(b.sel(radiating_dof="Heave", influenced_dof="Heave")) / (RHO * w * VOLUME)
        na11 = float(a.sel(radiating_dof="Surge", influenced_dof="Surge")) / (RHO * VOLUME)
        nb11 = float(b.sel(radiating_dof="Surge", influenced_dof="Surge")) / (RHO * w * VOLUME)
        print(f"KR={kr}: A33 {na33:.4f} ({a33}) B33 {nb33:.4f} ({b33}) A11 {na11:.4f} ({a11}) B11 {nb11:.4f} ({b11})")
        assert na33 == pytest.approx(a33, rel=0.03)
        assert nb33 == pytest.approx(b33, rel=0.03)
        assert na11 == pytest.approx(a11, rel=0.03)
        assert nb11 == pytest.approx(b11, rel=0.05)


def test_heave_rao_tends_to_one(small_hemisphere):
    # Long waves: the body follows the surface, |ξ3/ζ| → 1 (hydrostatic
    # limit); at KR = 0.01 the dynamic terms are O(KR) = 1 %: tolerance 2 %.
    w = math.sqrt(0.01 * G)
    ds = moorsim.bem.solve(small_hemisphere, [w], [180.0], mass=hemisphere_mass())
    heave = complex(ds["rao"].sel(radiating_dof="Heave").values[0, 0])
    assert abs(heave) == pytest.approx(1.0, abs=0.02)


def test_dataset_names_and_conventions(small_hemisphere):
    ds = moorsim.bem.solve(small_hemisphere, [1.0, 2.0], [180.0, 90.0], mass=hemisphere_mass(),
                           drift=["far_field", "near_field"], limits=True)
    # Capytaine's variable and dimension names (capytaine.io.xarray)
    assert ds["added_mass"].dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds["radiation_damping"].dims == ("omega", "radiating_dof", "influenced_dof")
    for name in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
        assert ds[name].dims == ("omega", "wave_direction", "influenced_dof")
    assert ds["rao"].dims == ("omega", "wave_direction", "radiating_dof")
    assert ds["inertia_matrix"].dims == ("influenced_dof", "radiating_dof")
    np.testing.assert_allclose(ds["wave_direction"].values, [math.pi, math.pi / 2])
    assert "exp(+i omega t)" == ds.attrs["time_convention"]
    assert "Capytaine" in ds.attrs["conventions"]
    assert {"mean_drift_far_field", "mean_drift_near_field", "added_mass_infinite_frequency"} <= set(ds)
    # excitation = Froude-Krylov + diffraction
    np.testing.assert_allclose(ds["excitation_force"], ds["Froude_Krylov_force"] + ds["diffraction_force"],
                               rtol=1e-12, atol=1e-9 * float(abs(ds["excitation_force"]).max()))
    # and back to a HydroDb without loss
    db = moorsim.HydroDb.from_dataset(ds)
    assert db == moorsim.bem.solve_hydrodb(small_hemisphere, [1.0, 2.0], [180.0, 90.0], mass=hemisphere_mass(),
                                           drift=["far_field", "near_field"], limits=True)


def test_gil_is_released_while_solving():
    mesh = moorsim.Mesh.hemisphere(1.0, 48, 16, xz_symmetry=True, yz_symmetry=True)
    done = threading.Event()
    ticks = 0

    def work():
        moorsim.bem.solve(mesh, [1.0, 2.0, 3.0], [180.0], mass=hemisphere_mass())
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    # with the GIL held the loop could not run until the solve returned
    assert ticks > 10


def test_bad_inputs_raise_moorsim_error(small_hemisphere):
    mass = hemisphere_mass()
    with pytest.raises(moorsim.Error, match="omega"):
        moorsim.bem.solve(small_hemisphere, [], [180.0], mass=mass)
    with pytest.raises(moorsim.Error, match="drift"):
        moorsim.bem.solve(small_hemisphere, [1.0], [180.0], mass=mass, drift=["mid_field"])
    with pytest.raises(moorsim.Error, match="water_depth_m"):
        moorsim.bem.solve(small_hemisphere, [1.0], [180.0], mass=mass, water_depth_m=-5.0)
    with pytest.raises(moorsim.Error, match="formulation"):
        moorsim.bem.solve(small_hemisphere, [1.0], [180.0], mass=mass, formulation="vortex")


def test_against_capytaine_if_installed():
    # The peer comparison of crates/moorsim-bem/tests/capytaine.rs, live: the
    # same 64 x 16 = 1024-panel hemisphere given to Capytaine, KR = 1, deep
    # water. Both are constant-panel source methods with exact near-field
    # Rankine integrals: on the same mesh they agree to 0.5 % of the largest
    # diagonal term (that test's tolerance), far closer than either agrees
    # with Hulme. Capytaine's e^{-iωt} excitation is conjugated.
    cpt = pytest.importorskip("capytaine")
    import xarray as xr

    quarter = moorsim.Mesh.hemisphere(1.0, 64, 16, xz_symmetry=True, yz_symmetry=True)
    full = quarter.full()
    w = math.sqrt(G)
    ours = moorsim.bem.solve(quarter, [w], [180.0], mass=hemisphere_mass(), rho_kg_m3=RHO, g_m_s2=G)
    cmesh = cpt.Mesh(vertices=full.vertices, faces=full.panels)
    body = cpt.FloatingBody(mesh=cmesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)))
    test_matrix = xr.Dataset(coords={"omega": [w], "wave_direction": [math.pi],
                                     "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                                     "rho": [RHO], "g": [G]})
    theirs = cpt.BEMSolver().fill_dataset(test_matrix, body, hydrostatics=False, progress_bar=False).squeeze()
    for name in ("added_mass", "radiation_damping"):
        a = ours[name].isel(omega=0)
        b = theirs[name].transpose("radiating_dof", "influenced_dof")
        assert set(ours[name].dims) == set(theirs[name].dims) | {"omega"}
        s = max(abs(float(a.sel(radiating_dof=d, influenced_dof=d))) for d in ("Surge", "Heave"))
        for d in ("Surge", "Sway", "Heave"):
            x = float(a.sel(radiating_dof=d, influenced_dof=d))
            y = float(b.sel(radiating_dof=d, influenced_dof=d))
            print(f"{name} {d}: moorsim {x:.6e} Capytaine {y:.6e}")
            assert abs(x - y) < 0.005 * s
    fo = ours["excitation_force"].isel(omega=0, wave_direction=0)
    ft = np.conj(theirs["excitation_force"].transpose("influenced_dof").values)
    s = float(abs(fo).max())
    for i, d in enumerate(moorsim.hydrodb.DOF_NAMES[:3]):
        x = complex(fo.sel(influenced_dof=d))
        print(f"excitation {d}: moorsim {x:.6e} Capytaine {ft[i]:.6e}")
        assert abs(x - ft[i]) < 0.005 * s


def _fixed_cylinder():
    # the fixed cylinder R = 1 m, T = 2 m of crates/moorsim-bem/tests/
    # forward_speed_far.rs (32 around, 8 down the side, 4 rings on the
    # bottom, both symmetry planes), held by stiff springs
    mesh = moorsim.Mesh.cylinder(1.0, 2.0, 32, 8, panels_radial=4, xz_symmetry=True, yz_symmetry=True)
    mass = moorsim.MassProperties(RHO * math.pi * 2.0, [0.0, 0.0, -1.0], [0.5, 0.8, 0.8])
    return mesh, mass, np.eye(6) * 1.0e12


def test_wave_drift_damping_against_aranha_on_the_fixed_cylinder():
    # B1 = -dX/dU by the low-speed panel method (double-body basis flow, the
    # default) through the Python interface, head seas, KR = 1, against
    # Aranha's (1994) estimate from the same database's zero-speed near-field
    # drift P(w): B1 = -(w/g)(4P + w dP/dw), dP/dw by central differences at
    # +-2 %. Aranha's formula is an estimate that the literature finds close
    # to full steady-flow results for a vertical cylinder; the Rust test of
    # the same body (double_body_far_and_near_b1_agree_on_the_fixed_cylinder)
    # holds the far field within 10 % of it: the same band here.
    mesh, mass, stiff = _fixed_cylinder()
    w = math.sqrt(1.0 * G)
    omega = [0.98 * w, w, 1.02 * w]
    db = moorsim.bem.solve_hydrodb(mesh, omega, [180.0], mass=mass, rho_kg_m3=RHO, g_m_s2=G,
                                   external_stiffness=stiff, drift=["near_field"],
                                   drift_damping_speed_m_s=0.05)
    (table,) = db.wave_drift_damping
    assert table["method"] == "panel_low_speed_double_body"
    assert table["velocity_dof"] == 0
    b1 = table["values"][0, 1, 0]
    p = db.mean_drift["near_field"][0, :, 0]
    dp = (p[2] - p[0]) / (0.04 * w)
    aranha = -(w / G) * (4.0 * p[1] + w * dp)
    print(f"B1 {b1:.4e} Aranha {aranha:.4e} ratio {b1 / aranha:.4f}")
    assert b1 > 0.0
    assert b1 / aranha == pytest.approx(1.0, abs=0.10)


def test_wave_drift_damping_tables_in_the_dataset_and_back(small_hemisphere):
    # head and following seas of the fore-aft symmetric hemisphere give the
    # same B1 (an exact mirror of the problem: rounding); both slow velocities;
    # the dataset's variables carry the method and survive the round trip
    db = moorsim.bem.solve_hydrodb(small_hemisphere, [3.0], [180.0, 0.0], mass=hemisphere_mass(),
                                   drift_damping_speed_m_s=0.05, drift_damping_velocity_dofs=["surge", "sway"])
    ds = db.to_dataset()
    b1 = ds["wave_drift_damping"]
    assert b1.dims == ("omega", "wave_direction", "influenced_dof")
    assert b1.attrs["method"] == "panel_low_speed_double_body"
    assert ds["wave_drift_damping_sway"].attrs["velocity_dof"] == 1
    head, following = (float(b1.sel(influenced_dof="Surge").isel(omega=0, wave_direction=i)) for i in (0, 1))
    assert head == pytest.approx(following, rel=1e-9)
    assert [t["velocity_dof"] for t in db.wave_drift_damping] == [0, 1]
    assert moorsim.HydroDb.from_dataset(ds) == db


def test_wave_drift_damping_bad_inputs_name_the_argument(small_hemisphere):
    with pytest.raises(moorsim.Error, match="drift_damping_basis_flow"):
        moorsim.bem.solve(small_hemisphere, [3.0], [180.0], mass=hemisphere_mass(),
                          drift_damping_speed_m_s=0.05, drift_damping_basis_flow="potential_flow")
    with pytest.raises(moorsim.Error, match="drift_damping_velocity_dofs"):
        moorsim.bem.solve(small_hemisphere, [3.0], [180.0], mass=hemisphere_mass(),
                          drift_damping_speed_m_s=0.05, drift_damping_velocity_dofs=["heave"])
    with pytest.raises(moorsim.Error, match="deep water"):
        moorsim.bem.solve(small_hemisphere, [3.0], [180.0], mass=hemisphere_mass(), water_depth_m=10.0,
                          drift_damping_speed_m_s=0.05)
    with pytest.raises(moorsim.Error, match="lid"):
        moorsim.bem.solve(small_hemisphere, [3.0], [180.0], mass=hemisphere_mass(), lid=True,
                          drift_damping_speed_m_s=0.05)
    with pytest.raises(moorsim.Error, match="speed step"):
        moorsim.bem.solve(small_hemisphere, [3.0], [180.0], mass=hemisphere_mass(),
                          drift_damping_speed_m_s=-0.05)
