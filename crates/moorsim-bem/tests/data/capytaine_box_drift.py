"""Capytaine 3.0 far-field mean drift of the box barge 100 x 20 x 10 m (issue 14 sec. 2),
for the comparison with moorsim-bem's examples/box_drift.rs on the same mesh.

Usage (capytaine from PyPI, 3.0.0; OMP_NUM_THREADS=2):
    GDF=/tmp/box.gdf cargo run --release -p moorsim-bem --example box_drift   # writes hull + lid
    python capytaine_box_drift.py /tmp/box.gdf OMEGAS [fixed] [nolid]

Same body as the example: free floating about the waterline centre, G at z = -2 m,
radii of gyration 7 / 28.75 / 28.75 m, soft springs 1e5 N/m (surge, sway), 1e8 N m/rad
(yaw); "fixed": stiff springs on all 6 DOF. Deep water, rho = 1025, g = 9.81, headings
180, 135, 90 deg (direction of travel, as moorsim). Indirect method (sources, as
moorsim's default), lid from path.lid.gdf. Far field: capytaine.post_pro.
far_field_mean_drift_force on Kochin functions sampled every 0.25 deg. Prints per omega
and heading F_x, F_y (N/m^2) and M_z (N m/m^2) per unit amplitude squared, and the
motion RAO moduli.
"""
import sys
import numpy as np
import xarray as xr
import capytaine as cpt
from capytaine.io.xarray import kochin_data_array

path = sys.argv[1]
omegas = [float(w) for w in sys.argv[2].split(",")]
fixed = "fixed" in sys.argv[3:]
nolid = "nolid" in sys.argv[3:]
rho, g = 1025.0, 9.81
L, B, T, zg = 100.0, 20.0, 10.0, -2.0

hull = cpt.load_mesh(path, file_format="gdf")
lid = None if nolid else cpt.load_mesh(path + ".lid.gdf", file_format="gdf")
body = cpt.FloatingBody(mesh=hull, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)))
dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]

vol = L * B * T
m = rho * vol
M = np.zeros((6, 6))
M[0, 0] = M[1, 1] = M[2, 2] = m
M[0, 4] = M[4, 0] = m * zg
M[1, 3] = M[3, 1] = -m * zg
M[3, 3] = m * (7.0**2 + zg**2)
M[4, 4] = m * (28.75**2 + zg**2)
M[5, 5] = m * 28.75**2
zb = -0.5 * T
C = np.zeros((6, 6))
C[2, 2] = rho * g * L * B
C[3, 3] = rho * g * vol * (B * B / (12 * T) + zb - zg)
C[4, 4] = rho * g * vol * (L * L / (12 * T) + zb - zg)
if fixed:
    K = np.diag([1e12, 1e12, 1e12, 1e15, 1e15, 1e15])
else:
    K = np.diag([1e5, 1e5, 0.0, 0.0, 0.0, 1e8])

headings = np.radians([180.0, 135.0, 90.0])
problems = []
for w in omegas:
    problems += [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, water_depth=np.inf, rho=rho, g=g) for d in dofs]
    problems += [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, water_depth=np.inf, rho=rho, g=g) for b in headings]
solver = cpt.BEMSolver(method="indirect")
results = solver.solve_all(problems, keep_details=True, progress_bar=False)
ds = cpt.assemble_dataset(results, hydrostatics=False)
theta = np.linspace(0.0, 2.0 * np.pi, 1441)
kds = kochin_data_array(results, theta)
dof = [str(d) for d in ds.coords["influenced_dof"].values]
ds = ds.assign_coords(influenced_dof=dof, radiating_dof=dof)
kds = kds.assign_coords(radiating_dof=[str(d) for d in kds.coords["radiating_dof"].values])
for name in ["wavenumber", "water_depth", "rho", "g"]:
    if name not in kds.coords and name not in kds:
        kds = kds.assign_coords({name: ds[name]})
ds["inertia_matrix"] = xr.DataArray(M, dims=["influenced_dof", "radiating_dof"], coords={"influenced_dof": dof, "radiating_dof": dof})
ds["hydrostatic_stiffness"] = xr.DataArray(C, dims=["influenced_dof", "radiating_dof"], coords={"influenced_dof": dof, "radiating_dof": dof})
stiff = xr.DataArray(K, dims=["influenced_dof", "radiating_dof"], coords={"influenced_dof": dof, "radiating_dof": dof})
X = cpt.post_pro.rao(ds, stiffness=stiff)
X = X.assign_coords(radiating_dof=[str(d) for d in X.coords['radiating_dof'].values])
drift = cpt.post_pro.far_field_mean_drift_force(X, kds)
for w in omegas:
    print(f"omega {w:.3f} A33 {float(ds.added_mass.sel(omega=w, influenced_dof='Heave', radiating_dof='Heave')):.5e} "
          f"B33 {float(ds.radiation_damping.sel(omega=w, influenced_dof='Heave', radiating_dof='Heave')):.5e} "
          f"B22 {float(ds.radiation_damping.sel(omega=w, influenced_dof='Sway', radiating_dof='Sway')):.5e}")
    for b in headings:
        sel = dict(omega=w, wave_direction_k=b, wave_direction_l=b)
        fx = float(np.real(drift.drift_force_surge.sel(**sel)))
        fy = float(np.real(drift.drift_force_sway.sel(**sel)))
        mz = float(np.real(drift.drift_force_yaw.sel(**sel)))
        x = np.abs(X.sel(omega=w, wave_direction=b).values)
        print(f"  {np.degrees(b):5.1f}: far {fx:+.5e} {fy:+.5e} {mz:+.5e} | rao |x| " + " ".join(f"{v:.3e}" for v in x))
