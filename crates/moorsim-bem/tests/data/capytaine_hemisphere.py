"""Capytaine reference numbers and timing for the moorsim-bem comparison.

Usage (capytaine from PyPI, 3.0.0 was used):
    python capytaine_hemisphere.py MESH.gdf [repeats] [method]

method: "indirect" (default, the source formulation) or "direct" (the
potential formulation, Green's second identity).

Solves, at KR = 1 (omega = sqrt(g) for R = 1 m, deep water, rho = 1025, g = 9.81),
the 6 rigid-body radiation problems (rotation centre = the origin) and the
diffraction problems for waves travelling towards 180, 135 and 90 degrees
(Capytaine's wave_direction is the direction of travel, as moorsim's).
Prints A, B (6x6) and the excitation forces converted to the e^{+i omega t}
convention of moorsim (complex conjugate of Capytaine's e^{-i omega t}
values), and the wall time of one frequency (all 9 problems, matrices built
once and reused via solve_all), the best of `repeats` runs.
"""
import json
import sys
import time

import numpy as np
import capytaine as cpt

mesh_file = sys.argv[1]
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
method = sys.argv[3] if len(sys.argv) > 3 else "indirect"
rho, g = 1025.0, 9.81
omega = np.sqrt(1.0 * g)
mesh = cpt.load_mesh(mesh_file, file_format="gdf")
body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)))
dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
headings = [180.0, 135.0, 90.0]


def problems():
    ps = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=omega, water_depth=np.inf, rho=rho, g=g)
          for d in dofs]
    ps += [cpt.DiffractionProblem(body=body, wave_direction=np.radians(b), omega=omega, water_depth=np.inf,
                                  rho=rho, g=g) for b in headings]
    return ps


best = None
for _ in range(repeats):
    solver = cpt.BEMSolver(method=method)  # fresh solver: no cached matrices between repeats
    t0 = time.perf_counter()
    results = solver.solve_all(problems(), progress_bar=False)
    dt = time.perf_counter() - t0
    best = dt if best is None else min(best, dt)

a = np.zeros((6, 6))
b = np.zeros((6, 6))
for r in results[:6]:
    j = dofs.index(r.radiating_dof)
    for k, d in enumerate(dofs):
        a[k, j] = r.added_masses[d]
        b[k, j] = r.radiation_dampings[d]
exc = []
for r in results[6:]:
    fk = r.body.integrate_pressure(r.airy_wave_pressure()) if hasattr(r, "airy_wave_pressure") else None
    diff = np.array([r.forces[d] for d in dofs])
    exc.append(diff)
# Froude-Krylov forces from capytaine's own routine
fk_all = []
for bdeg in headings:
    from capytaine.bem.airy_waves import froude_krylov_force
    pb = cpt.DiffractionProblem(body=body, wave_direction=np.radians(bdeg), omega=omega, water_depth=np.inf,
                                rho=rho, g=g)
    fk = froude_krylov_force(pb)
    fk_all.append(np.array([fk[d] for d in dofs]))
excitation = [np.conj(d + f) for d, f in zip(exc, fk_all)]
out = {
    "capytaine_version": cpt.__version__,
    "method": method,
    "mesh": mesh_file,
    "panels": int(mesh.nb_faces),
    "omega_rad_s": omega,
    "wall_seconds_best": best,
    "added_mass": a.tolist(),
    "damping": b.tolist(),
    "headings_deg": headings,
    "excitation_re": [e.real.tolist() for e in excitation],
    "excitation_im": [e.imag.tolist() for e in excitation],
}
print(json.dumps(out, indent=1))
