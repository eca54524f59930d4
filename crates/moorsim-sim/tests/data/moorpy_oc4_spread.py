"""Reference numbers for the spread-semi example: the OC4 DeepCwind mooring
(Robertson et al. 2014, NREL/TP-5000-60601, Table 3-4) in MoorPy 1.3.0.

Three lines at 180, 60, 300 deg: anchors 837.6 m from the centre at 200 m
depth, fairleads 40.868 m from the centre at z = -14 m, L = 835.5 m,
w = 1065.3 N/m in water, EA = 753.6e6 N, no seabed friction. A coupled
body (DOFs fixed) at the origin; the 6x6 stiffness getStiffnessA (analytic,
about the body reference point, earth axes) and the fairlead tensions (every
line solved to 1e-10, not MoorPy's default 1e-4); then
the body displaced by 10 m in surge: the body force.

Run: python3 moorpy_oc4_spread.py > moorpy_oc4_spread.csv (needs moorpy).
Rows: "k,i,j,value" for the 6x6 K at the origin, "t,line,value" fairlead
tensions at the origin, "f10,i,value" the body force at 10 m surge.
"""
import math
import moorpy as mp

# MoorPy's System solves each line to tol = 1e-4 (relative) by default: 3e-4
# off the converged tension here. Solve them to 1e-10 instead.
_solve = mp.Line.staticSolve
mp.Line.staticSolve = lambda self, reset=False, tol=1e-10, profiles=0: _solve(self, reset=reset, tol=1e-10, profiles=profiles)

G = 9.80665
ms = mp.System(depth=200.0)
ms.addBody(-1, [0, 0, 0, 0, 0, 0])
# MoorPy recomputes w = m * 9.81 (its own g) from the mass: give m = w / 9.81.
lt = dict(name="oc4", d_vol=0.0, m=1065.3 / 9.81, w=1065.3, EA=753.6e6, MBL=1e12, cost=0.0, material="chain",
          Cd=0.0, Ca=0.0, CdAx=0.0, CaAx=0.0, input_d=0.0, input_type={})
ms.lineTypes["oc4"] = lt
for k, deg in enumerate([180.0, 60.0, 300.0]):
    a = math.radians(deg)
    ms.addPoint(1, [837.6 * math.cos(a), 837.6 * math.sin(a), -200.0])
    ms.addPoint(1, [40.868 * math.cos(a), 40.868 * math.sin(a), -14.0])
    ms.bodyList[0].attachPoint(2 * k + 2, [40.868 * math.cos(a), 40.868 * math.sin(a), -14.0])
    ms.addLine(835.5, lt, pointA=2 * k + 1, pointB=2 * k + 2)
ms.initialize()
ms.solveEquilibrium()
k = ms.bodyList[0].getStiffnessA(lines_only=True)
for i in range(6):
    for j in range(6):
        print(f"k,{i},{j},{float(k[i][j])!r}")
for n, line in enumerate(ms.lineList):
    print(f"t,{n},{float(math.hypot(math.hypot(line.fB[0], line.fB[1]), line.fB[2]))!r}")
ms.bodyList[0].setPosition([10.0, 0, 0, 0, 0, 0])
ms.solveEquilibrium()
f = ms.bodyList[0].getForces(lines_only=True)
for i in range(6):
    print(f"f10,{i},{float(f[i])!r}")
