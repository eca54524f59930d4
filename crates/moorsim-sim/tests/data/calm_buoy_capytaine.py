"""Surge added mass and radiation damping of the CALM buoy hull (a floating
vertical cylinder, D = 10 m, draft T = 3 m, water depth 82.5 m) from
Capytaine (BEM), at slow-drift and wave frequencies. Writes
calm_buoy_capytaine.csv: omega_rad_s, a11_kg, b11_n_s_m, ca = a11/(rho pi R^2 T).
Run: python3 calm_buoy_capytaine.py (capytaine 3.0; not needed by the tests)."""
import numpy as np
import capytaine as cpt

rho, r, t, depth = 1025.0, 5.0, 3.0, 82.5
mesh = cpt.mesh_vertical_cylinder(length=t + 2.0, radius=r, center=(0, 0, -(t + 2.0) / 2 + 2.0),
                                  resolution=(6, 40, 24))
mesh = mesh.immersed_part()
body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)))
solver = cpt.BEMSolver()
vol = np.pi * r * r * t
rows = []
for w in [0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0]:
    pb = cpt.RadiationProblem(body=body, radiating_dof="Surge", omega=w, water_depth=depth, rho=rho)
    res = solver.solve(pb, keep_details=False)
    a = res.added_masses["Surge"]
    b = res.radiation_dampings["Surge"]
    rows.append((w, a, b, a / (rho * vol)))
    print(w, a, b, a / (rho * vol), flush=True)
with open("calm_buoy_capytaine.csv", "w") as f:
    f.write("# capytaine 3.0, vertical cylinder D=10 m T=3 m, depth 82.5 m, rho 1025\n")
    f.write("omega_rad_s,a11_kg,b11_n_s_m,ca\n")
    for row in rows:
        f.write(",".join(f"{v:.6e}" for v in row) + "\n")
