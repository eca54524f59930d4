"""The 60 % loaded (70 % draft) tanker body plan from the loaded one.

Wichers (1988) Table 2.1, intermediate condition: draft 13.23 m (70 % of 18.90 m).
Floats the loaded table (wichers-tanker-offsets.csv, waterline z = 0 at T = 18.90 m)
at the lighter draft: every z raised by 18.90 - 13.23 = 5.67 m; the offsets that end
above the new waterline are kept (the mesh generator cuts them at z = 0), the same as
moorsim_mesh::OffsetTable::translated_z. Nothing is fitted.
Run from examples/data: python3 make_tanker_offsets_60pct.py > wichers-tanker-offsets-60pct.csv
"""
import csv, sys

DZ = 18.90 - 13.23
rows = []
with open("wichers-tanker-offsets.csv") as f:
    for line in f:
        s = line.strip()
        if not s or s.startswith("#") or s.startswith("x_m"):
            continue
        x, z, y = (float(v) for v in s.split(","))
        rows.append((x, z + DZ, y))
print("# Body plan of the 200 kDWT tanker (wichers-tanker-offsets.csv, a geometry construction")
print("# approximating Wichers (1988) Table 2.1) floated at the 60 % loaded draft T = 13.23 m:")
print("# z raised by 5.67 m (make_tanker_offsets_60pct.py). z_m from the 13.23 m waterline (keel at")
print("# -13.23); offsets above z = 0 are cut at the waterline by the mesh generator.")
print("x_m, z_m, half_breadth_m")
for x, z, y in rows:
    print(f"{x:.3f}, {z:.3f}, {y:.4f}")
