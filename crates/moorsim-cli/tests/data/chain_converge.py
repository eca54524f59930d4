"""Mesh convergence of the tanker panel-method run: two bem_summary.json of the
same frequencies and headings on a coarse and a finer mesh.

  python3 chain_converge.py COARSE/bem_summary.json FINE/bem_summary.json

Prints, per frequency, the change of a11, a22, a66 (coarse vs fine, % of fine)
and of A(0); and per frequency the largest change of the far- and near-field
surge, sway and yaw drift over the headings, as % of that mode's largest |value|
over all headings and frequencies of the fine mesh (the drift at some headings
is near zero, so a per-entry ratio would be meaningless).
"""
import json, sys

c = json.load(open(sys.argv[1]))
f = json.load(open(sys.argv[2]))
assert c["omega_rad_s"] == f["omega_rad_s"] and c["headings_deg"] == f["headings_deg"]
w = c["omega_rad_s"]
print(f"coarse {c['panel_count']} + lid {c['lid_panel_count']} panels, fine {f['panel_count']} + lid {f['lid_panel_count']} (full body)")
print("\n| ω (rad/s) | a11 | a22 | a66 |")
print("|---|---|---|---|")
for iw, x in enumerate(w):
    cells = [f"{100*(c['added_mass'][iw][k][k]/f['added_mass'][iw][k][k]-1):+.1f} %" for k in (0, 1, 5)]
    print(f"| {x} | " + " | ".join(cells) + " |")
a0c, a0f = c["added_mass_zero_frequency"], f["added_mass_zero_frequency"]
print("| A(0) | " + " | ".join(f"{100*(a0c[k][k]/a0f[k][k]-1):+.1f} %" for k in (0, 1, 5)) + " |")
for method in ("drift_far_field", "drift_near_field"):
    dc, df = c[method], f[method]
    print(f"\n{method}: max over headings of |coarse − fine|, % of the fine mesh's peak |value| of that mode")
    print("| ω (rad/s) | surge | sway | yaw |")
    print("|---|---|---|---|")
    peaks = {k: max(abs(df[ib][iw][k]) for ib in range(len(df)) for iw in range(len(w))) for k in (0, 1, 5)}
    for iw, x in enumerate(w):
        cells = []
        for k in (0, 1, 5):
            diff = max(abs(dc[ib][iw][k] - df[ib][iw][k]) for ib in range(len(df)))
            cells.append(f"{100*diff/peaks[k]:.1f} %")
        print(f"| {x} | " + " | ".join(cells) + " |")
    print("| fine-mesh peak | " + " | ".join(f"{peaks[k]:.4g}" for k in (0, 1, 5)) + " |")
