"""Capytaine timing (and coefficients) of the finite-depth cylinder of issue 14,
for the moorsim-bem comparison (docs/performance.md, docs/validation/bem.md).

Usage (capytaine 3.0.0 from PyPI; OMP_NUM_THREADS=2):
    python capytaine_finite.py HULL.gdf NF [depth_m] [method]

HULL.gdf and HULL.gdf.lid.gdf are written by
`cargo run --release -p moorsim-bem --example finite_timing` with GDF=HULL.gdf
(vertical cylinder R = 10 m, T = 20 m, 1152 hull panels, lid of ~2.5 m panels).
Solves NF frequencies omega = 0.3 ... 1.5 rad/s evenly spaced (NF = 1: 0.8 rad/s),
the 6 rigid-body radiation problems about the origin and one diffraction problem
(waves towards 180 degrees), water depth 50 m unless given, in one solve_all, and
prints per frequency A11, A33, B11, B33 and |X1| (moorsim's e^{+iwt} convention: the
moduli do not change) and the wall time per frequency.
"""
import sys, time
import numpy as np
import capytaine as cpt

hull_file = sys.argv[1]
nf = int(sys.argv[2])
depth = float(sys.argv[3]) if len(sys.argv) > 3 else 50.0
method = sys.argv[4] if len(sys.argv) > 4 else "indirect"
rho, g = 1025.0, 9.81
hull = cpt.load_mesh(hull_file, file_format="gdf")
lid = cpt.load_mesh(hull_file + ".lid.gdf", file_format="gdf")
body = cpt.FloatingBody(mesh=hull, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)))
dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
omegas = np.linspace(0.3, 1.5, nf) if nf > 1 else [0.8]
ps = []
for w in omegas:
    ps += [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, water_depth=depth, rho=rho, g=g) for d in dofs]
    ps += [cpt.DiffractionProblem(body=body, wave_direction=np.pi, omega=w, water_depth=depth, rho=rho, g=g)]
solver = cpt.BEMSolver(method=method)
t0 = time.perf_counter()
res = solver.solve_all(ps, progress_bar=False)
dt = time.perf_counter() - t0
ds = cpt.assemble_dataset(res)
for w in omegas:
    a = ds["added_mass"].sel(omega=w)
    b = ds["radiation_damping"].sel(omega=w)
    x = (ds["diffraction_force"] + ds["Froude_Krylov_force"]).sel(omega=w).isel(wave_direction=0)
    print(f"omega {w:.3f}: A11 {float(a.sel(radiating_dof='Surge', influenced_dof='Surge')):.6e} "
          f"A33 {float(a.sel(radiating_dof='Heave', influenced_dof='Heave')):.6e} "
          f"B11 {float(b.sel(radiating_dof='Surge', influenced_dof='Surge')):.6e} "
          f"B33 {float(b.sel(radiating_dof='Heave', influenced_dof='Heave')):.6e} "
          f"|X1| {abs(complex(x.sel(influenced_dof='Surge'))):.6e}")
print(f"{hull_file} {method} depth {depth} {nf} frequencies: {dt:.3f} s, {dt/nf:.3f} s per frequency")
