"""Reference files from Capytaine (an independent BEM program) for moorsim-hydro's readers.

Solves a small floating box barge (4 m x 2 m, draft 1 m, 8 x 4 x 2 panels per half-length, deep
water, rho = 1025, g = 9.81) at 4 wave frequencies and 5 headings with Capytaine, then writes
  box.1 box.3 box.3fk box.3sc box.8 box.hst  with Capytaine's own WAMIT exporter (ULEN = 1),
  box_ulen2.1 box_ulen2.3 box_ulen2.hst        the same with ULEN = 2 m (length_scale=2),
  box_limits.1                                  A(0) and A(inf) from a radiation-only run,
  box.nc                                        Capytaine's NetCDF dataset, written as NETCDF3 by
                                                scipy (complex values split on a `complex` dim),
  reference.json                                the SI values straight from the xarray dataset,
                                                conjugated to e^{+i omega t}, for the Rust tests.
Run:  pip install capytaine==3.0.0 ; python3 make_capytaine_box.py   (about a minute on 1 core)
"""
import json
import numpy as np
import xarray as xr
import capytaine as cpt
from capytaine.io import wamit
from capytaine.io.xarray import separate_complex_values
from capytaine.post_pro.mean_drift_force import far_field_mean_drift_force

cpt.set_logging("WARNING")
RHO, G = 1025.0, 9.81
mesh = cpt.mesh_parallelepiped(size=(4.0, 2.0, 2.0), center=(0.0, 0.0, 0.0), resolution=(12, 6, 6),
                               name="box").immersed_part()
body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
                        center_of_mass=(0.0, 0.0, -0.2), name="box")
body.inertia_matrix = body.compute_rigid_body_inertia(rho=RHO)
body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)

omega = np.array([0.8, 1.4, 2.0, 2.6])
beta = np.radians([0.0, 45.0, 90.0, 135.0, 180.0])
theta = np.linspace(-np.pi / 36, 2 * np.pi + np.pi / 36, 148)
solver = cpt.BEMSolver()
tm = xr.Dataset(coords={"omega": omega, "wave_direction": beta, "radiating_dof": list(body.dofs),
                        "water_depth": [np.inf], "rho": [RHO], "g": [G], "theta": theta})
ds = solver.fill_dataset(tm, body, progress_bar=False)
rao = cpt.post_pro.rao(ds)
drift = far_field_mean_drift_force(rao, ds)
ds = ds.drop_vars(["kochin", "kochin_radiation", "kochin_diffraction"], errors="ignore").drop_dims("theta", errors="ignore")
ds = ds.squeeze()
for k in ("water_depth", "rho", "g"):
    if k in ds.dims:
        ds = ds.squeeze(k)
ds_drift = ds.copy()
for v in drift.data_vars:
    ds_drift[v] = drift[v].squeeze()
wamit.export_to_wamit(ds_drift, "box", exports=("1", "3", "3fk", "3sc", "8", "hst"))
wamit.export_wamit_1(ds, "box_ulen2.1", length_scale=2.0)
wamit._export_wamit_excitation_force(ds, "excitation_force", "box_ulen2.3", length_scale=2.0)
wamit.export_wamit_hst(ds, "box_ulen2.hst", length_scale=2.0)

lim = solver.fill_dataset(xr.Dataset(coords={"omega": [0.0, np.inf], "radiating_dof": list(body.dofs),
                                             "water_depth": [np.inf], "rho": [RHO], "g": [G]}),
                          body, progress_bar=False).squeeze()
wamit.export_wamit_1(lim, "box_limits.1")

nc = separate_complex_values(ds[["added_mass", "radiation_damping", "excitation_force", "Froude_Krylov_force",
                                 "diffraction_force", "hydrostatic_stiffness", "inertia_matrix"]])
for k in list(nc.coords):
    if nc[k].dtype.kind in "OU":
        nc[k] = nc[k].astype(str)
nc.attrs = {}
nc.to_netcdf("box.nc", format="NETCDF3_64BIT", engine="scipy")

c = lambda z: [float(np.real(z)), -float(np.imag(z))]  # conjugate: e^{-i omega t} -> e^{+i omega t}
dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
ref = {"rho": RHO, "g": G, "omega_rad_s": omega.tolist(), "headings_deg": np.degrees(beta).tolist(),
       "added_mass": ds["added_mass"].sel(influenced_dof=dofs, radiating_dof=dofs).values.tolist(),
       "radiation_damping": ds["radiation_damping"].sel(influenced_dof=dofs, radiating_dof=dofs).values.tolist(),
       "added_mass_zero": lim["added_mass"].sel(omega=0.0, influenced_dof=dofs, radiating_dof=dofs).values.tolist(),
       "added_mass_infinite": lim["added_mass"].sel(omega=np.inf, influenced_dof=dofs, radiating_dof=dofs).values.tolist(),
       "hydrostatic_stiffness": ds["hydrostatic_stiffness"].sel(influenced_dof=dofs, radiating_dof=dofs).values.tolist(),
       "inertia_matrix": ds["inertia_matrix"].sel(influenced_dof=dofs, radiating_dof=dofs).values.tolist()}
for name in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
    v = ds[name].transpose("wave_direction", "omega", "influenced_dof").sel(influenced_dof=dofs).values
    ref[name] = [[[c(z) for z in row] for row in h] for h in v]
ref["rao"] = [[[c(z) for z in row] for row in h] for h in
              rao.squeeze().transpose("wave_direction", "omega", "radiating_dof").sel(radiating_dof=dofs).values]
drift_diag = {}
for name in ("drift_force_surge", "drift_force_sway", "drift_force_yaw"):
    d = drift[name].squeeze()
    drift_diag[name] = [[float(np.real(d.isel(wave_direction_k=h, wave_direction_l=h).sel(omega=w)))
                         for w in omega] for h in range(len(beta))]
ref["mean_drift_far_field"] = drift_diag
with open("reference.json", "w") as f:
    json.dump(ref, f, indent=1)
print("ok", ds["added_mass"].sel(influenced_dof="Heave", radiating_dof="Heave").values)
