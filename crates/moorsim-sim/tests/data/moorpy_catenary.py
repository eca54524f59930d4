"""Reference numbers for moorsim's catenary tests, from MoorPy 1.3.0.

Run: python3 moorpy_catenary.py > moorpy_catenary.csv  (needs `pip install moorpy`).

Single segments: moorpy.Catenary.catenary(XF, ZF, L, EA, W, CB) in the line
plane (anchor at the origin). Columns: case, XF_m, ZF_m, L_m, EA_N, W_N_m,
CB, then MoorPy's HF_N, VF_N, HA_N, VA_N, LBot_m and the in-plane stiffness
stiffnessB = d(HF, VF)/d(XF, ZF) (N/m) as KXX, KXZ, KZX, KZZ.

Multi-segment (case names starting "multi"): a MoorPy System with a fixed
anchor point, free joint points (clump mass / buoyancy) and a fixed
fairlead, solved by solveEquilibrium; the joint weight is in the column
JOINT_N (net, + down) and the segments in the SEG columns. The stiffness
columns are NaN for these (MoorPy's system stiffness is of the free points).
"""
import math
import numpy as np
from moorpy.Catenary import catenary
import moorpy as mp

G = 9.80665
D = 0.1
CHAIN_W = 0.87 * 19.9e3 * D * D * G  # N/m submerged
CHAIN_EA = 85.4e9 * D * D
POLY_W = 0.05 * 9.0 * G
POLY_EA = 1.5e8

single = [
    # name, XF, ZF, L, EA, W, CB
    ("suspended_uplift", 400.0, 150.0, 420.0, CHAIN_EA, CHAIN_W, 0.0),
    ("touchdown", 400.0, 150.0, 500.0, CHAIN_EA, CHAIN_W, 0.0),
    ("touchdown_friction", 600.0, 150.0, 700.0, CHAIN_EA, CHAIN_W, 0.05),
    ("friction_exhausted", 780.0, 200.0, 950.0, CHAIN_EA, CHAIN_W, 3.0),
    ("taut_polyester", 390.0, 150.0, 400.0, POLY_EA, POLY_W, 0.0),
    ("nearly_slack", 660.0, 150.0, 800.0, CHAIN_EA, CHAIN_W, 0.0),
    ("deep_wire", 1500.0, 1000.0, 2000.0, 1.0e9, 60.0, 0.0),
]

print("case,XF_m,ZF_m,L_m,EA_N,W_N_m,CB,HF_N,VF_N,HA_N,VA_N,LBot_m,KXX,KXZ,KZX,KZZ")
for name, xf, zf, l, ea, w, cb in single:
    fah, fav, fbh, fbv, info = catenary(xf, zf, l, ea, w, CB=cb, Tol=1e-12, MaxIter=500)
    k = info["stiffnessB"]
    vals = [info["HF"], info["VF"], abs(fah), abs(fav), info["LBot"], k[0][0], k[0][1], k[1][0], k[1][1]]
    print(f"{name},{xf},{zf},{l},{ea!r},{w!r},{cb}," + ",".join(repr(float(v)) for v in vals))


def multi(name, depth, fair_x, fair_z, segs, joint_weights):
    """segs: [(L, W, EA)] from the anchor; joint_weights: net weight (N, + down)."""
    ms = mp.System(depth=depth)
    ms.addPoint(1, [0.0, 0.0, -depth])
    total = sum(s[0] for s in segs)
    x = 0.0
    for i, (l, w, ea) in enumerate(segs[:-1]):
        x += l / total * fair_x
        jw = joint_weights[i]
        ms.addPoint(0, [x, 0.0, -depth + 0.5 * (depth + fair_z) * x / fair_x], m=max(jw, 0.0) / 9.81, v=max(-jw, 0.0) / (1025.0 * 9.81))
    ms.addPoint(1, [fair_x, 0.0, fair_z])
    for i, (l, w, ea) in enumerate(segs):
        # MoorPy derives w from m and d: choose d tiny so w = m g (no buoyancy).
        # MoorPy recomputes w = m * 9.81 (its own g) from the mass: m = w / 9.81.
        lt = dict(name=f"t{i}", d_vol=0.0, m=w / 9.81, w=w, EA=ea, MBL=1e12, cost=0.0, material="chain",
                  Cd=0.0, Ca=0.0, CdAx=0.0, CaAx=0.0, input_d=0.0, input_type={})
        ms.lineTypes[f"t{i}"] = lt
        ms.addLine(l, lt, pointA=i + 1, pointB=i + 2)
    ms.initialize()
    ms.solveEquilibrium(tol=1e-9, maxIter=2000)
    top = ms.lineList[-1]
    bottom = ms.lineList[0]
    hf = math.hypot(top.fB[0], top.fB[1])
    vf = -top.fB[2]
    ha = math.hypot(bottom.fA[0], bottom.fA[1])
    va = bottom.fA[2]
    lbot = sum(getattr(l, "LBot", 0.0) for l in ms.lineList)
    seg_text = ";".join(f"{l}:{w!r}:{ea!r}" for l, w, ea in segs)
    jt = ";".join(repr(j) for j in joint_weights)
    vals = [hf, vf, ha, va, lbot]
    print(f"{name},{fair_x},{fair_z + depth},{total},SEG[{seg_text}],JOINT[{jt}],0.0," + ",".join(repr(float(v)) for v in vals) + ",nan,nan,nan,nan")


multi(
    "multi_clump",
    150.0,
    900.0,
    -10.0,
    [(300.0, CHAIN_W, CHAIN_EA), (500.0, POLY_W, POLY_EA), (150.0, CHAIN_W, CHAIN_EA)],
    [4.0e4, 0.0],
)
multi(
    "multi_buoy",
    150.0,
    930.0,
    -10.0,
    [(250.0, CHAIN_W, CHAIN_EA), (600.0, POLY_W, POLY_EA), (100.0, CHAIN_W, CHAIN_EA)],
    [-2.0e4, 0.0],
)
