"""Side by side: the SPM results of two runs (e.g. spm-tanker, fed by Table 6.1,
and spm-tanker-from-hull, fed by the panel method), per environment.

  python3 chain_spm_table.py A/summary.json B/summary.json
"""
import json, sys

TF = 9806.65


def rows(path):
    s = json.load(open(path))
    out = {}
    for lc in s["load_cases"]:
        st = lc.get("stability", {})
        eq = st.get("equilibrium", {})
        sim = lc.get("simulate", {})
        t = sim.get("hawser_tension_n", {})
        h = sim.get("heading_deg", {})
        out[lc["name"]] = {
            "heading at equilibrium (deg)": eq.get("heading_deg"),
            "classification": st.get("classification"),
            "static hawser tension (tf)": eq.get("hawser_tension_n", float("nan")) / TF,
            "simulated mean / σ / max tension (tf)": (t.get("mean", float("nan")) / TF, t.get("sigma", float("nan")) / TF, t.get("max", float("nan")) / TF),
            "simulated mean / σ heading (deg)": (h.get("mean"), h.get("sigma")),
            "yaw period (s)": sim.get("yaw_period_s"),
            "drift model": sim.get("drift_model_used"),
        }
    return out


def fmt(v):
    if isinstance(v, tuple):
        return " / ".join(fmt(x) for x in v)
    if isinstance(v, float):
        return f"{v:.1f}"
    return str(v)


a, b = rows(sys.argv[1]), rows(sys.argv[2])
print(f"| env | quantity | {sys.argv[1]} | {sys.argv[2]} |")
print("|---|---|---|---|")
for name in a:
    for q in a[name]:
        print(f"| {name} | {q} | {fmt(a[name][q])} | {fmt(b.get(name, {}).get(q))} |")
