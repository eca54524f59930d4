"""Compare a panel-method run of the 60 % loaded tanker (bem_summary.json of
`moorsim run --example spm-tanker-from-hull`, or of the measuring cases) with the
thesis' tables: Table 6.1 (diagonal drift QTFs vs heading, 60 % loaded, 82.5 m),
Table 2.3(b)/(c) (loaded, head seas, 82.5 m / deep water) and Table 2.1
(low-frequency added masses, intermediate condition).

  python3 chain_compare.py OUT/env1/bem_summary.json [--qtf-csv FILE]

--qtf-csv writes the computed far-field drift in the layout of
examples/data/wichers-qtf-table-6-1.csv (to feed spm-tanker by hand).
Prints Markdown tables. Needs only the Python standard library.
"""
import csv, json, math, os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "..", "..", "examples", "data")
TF = 9806.65


def read_table(path):
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#") or s.startswith("omega"):
                continue
            rows.append([float(v) for v in s.split(",")])
    return rows


def interp(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    for i in range(1, len(xs)):
        if x <= xs[i]:
            f = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + f * (ys[i] - ys[i - 1])
    return ys[-1]


def main():
    summary = json.load(open(sys.argv[1]))
    w = summary["omega_rad_s"]
    hd = summary["headings_deg"]
    out_csv = sys.argv[sys.argv.index("--qtf-csv") + 1] if "--qtf-csv" in sys.argv else None
    t61 = read_table(os.path.join(DATA, "wichers-qtf-table-6-1.csv"))
    print(f"panels {summary['panel_count']} (+ lid {summary['lid_panel_count']}), {len(w)} frequencies {w[0]}..{w[-1]}, headings {hd}")
    # Added mass: A(0) where finite, else lowest frequency
    a0 = summary.get("added_mass_zero_frequency")
    alow = summary["added_mass"][0]
    ref = {"a11": (0, 0, 7.404021e06), "a22": (1, 1, 1.072848e08), "a26": (1, 5, -2.981222e08), "a66": (5, 5, 5.845519e11)}
    print("\n| coefficient | Table 2.1 (intermediate, 82.5 m) | ours A(0) | diff | ours A(ω=%.2f) | diff |" % w[0])
    print("|---|---|---|---|---|---|")
    for name, (i, j, r) in ref.items():
        v0 = a0[i][j] if a0 and a0[i][j] is not None else float("nan")
        vl = alow[i][j]
        print(f"| {name} | {r:.4g} | {v0:.4g} | {100*(v0/r-1):+.1f} % | {vl:.4g} | {100*(vl/r-1):+.1f} % |")
    for method in ("drift_far_field", "drift_near_field"):
        d = summary.get(method)
        if d is None:
            continue
        print(f"\n{method}: against Table 6.1, per heading: mean over ω = 0.30..1.10 of |ours - thesis|, as % of the thesis' peak |value| at that heading and mode; thesis peak (tf/m², tf·m/m²)")
        print("| ψ_r (deg) | surge diff | surge peak | sway diff | sway peak | yaw diff | yaw peak |")
        print("|---|---|---|---|---|---|---|")
        for ib, h in enumerate(hd):
            rows = [r for r in t61 if abs(r[1] - h) < 1e-6]
            if not rows:
                continue
            cells = []
            for k, dof in ((2, 0), (3, 1), (4, 5)):
                ours = [interp(w, [d[ib][iw][dof] for iw in range(len(w))], r[0]) for r in rows]
                th = [r[k] for r in rows]
                peak = max(abs(v) for v in th)
                unit = TF
                if peak == 0:
                    cells += ["–", "0"]
                    continue
                diff = sum(abs(a - b) for a, b in zip(ours, th)) / len(th)
                cells += [f"{100*diff/peak:.0f} %", f"{peak/unit:.1f}"]
            print(f"| {h:g} | " + " | ".join(cells) + " |")
        # head seas point by point against 6.1 / 2.3(b) / 2.3(c)
        ib = hd.index(180.0) if 180.0 in hd else None
        if ib is not None:
            t23b = read_table(os.path.join(DATA, "wichers-qtf-82m.csv"))
            t23c = [(0.253, 0.462), (0.354, 1.7), (0.444, 5.68), (0.523, 12.79), (0.560, 14.17), (0.600, 13.34), (0.630, 14.50), (0.713, 8.28)]
            print(f"\n{method}, head seas, surge drift −P11 (tf/m²):")
            print("| ω (rad/s) | ours (60 %, 82.5 m) | Table 6.1 (60 %, 82.5 m) | Table 2.3(b) (loaded, 82.5 m) | Table 2.3(c) (loaded, deep) |")
            print("|---|---|---|---|---|")
            grid = sorted(set([round(r[0], 3) for r in t61 if abs(r[1] - 180) < 1e-6] + [x for x, _ in t23c]))
            for x in grid:
                ours = -interp(w, [d[ib][iw][0] for iw in range(len(w))], x) / TF
                r61 = [r for r in t61 if abs(r[1] - 180) < 1e-6 and abs(r[0] - x) < 1e-6]
                rb = [r for r in t23b if abs(r[0] - x) < 1e-6]
                rc = [v for xx, v in t23c if abs(xx - x) < 1e-6]
                fmt = lambda v: f"{v:.2f}" if v is not None else ""
                print(f"| {x:.3f} | {ours:.2f} | {fmt(-r61[0][2]/TF if r61 else None)} | {fmt(-rb[0][2]/TF if rb else None)} | {fmt(rc[0] if rc else None)} |")
    if out_csv:
        d = summary["drift_far_field"]
        with open(out_csv, "w") as f:
            f.write("# Far-field mean drift of the panel method (spm-tanker-from-hull), in the layout of wichers-qtf-table-6-1.csv\n")
            f.write("omega_rad_s,heading_deg,surge_n_m2,sway_n_m2,yaw_nm_m2\n")
            for ib, h in enumerate(hd):
                for iw, x in enumerate(w):
                    f.write(f"{x:.6g},{h:g},{d[ib][iw][0]:.6e},{d[ib][iw][1]:.6e},{d[ib][iw][5]:.6e}\n")


main()
