"""Reference numbers for the CALM buoy legs test, from MoorPy 1.3.0.

Six studless chain legs (d = 76 mm, DNV approximations as in MoorPy's line
property file: w = 0.87*19.9e3 d^2 * g N/m submerged, EA = 85.4e9 d^2 N),
375 m long, anchors at 350 m radius on a flat seabed 82.5 m deep at
0, 60, ..., 300 deg, fairleads 5 m from the buoy centre, 3 m deep (the
buoy draft). For each buoy centre position (x, y): every leg solved by
moorpy.Catenary.catenary in its vertical plane (no seabed friction), the
horizontal forces on the buoy summed, and the horizontal stiffness
-dF/dx by central differences (h = 1 mm) of the same sums.

Run: python3 moorpy_calm_legs.py > moorpy_calm_legs.csv (needs moorpy).
Columns: x_m, y_m, Fx_N, Fy_N, Kxx_N_m, Kxy_N_m, Kyx_N_m, Kyy_N_m.
"""
import math
from moorpy.Catenary import catenary

G = 9.80665
D = 0.076
W = 0.87 * 19.9e3 * D * D * G
EA = 85.4e9 * D * D
L = 375.0
DEPTH = 82.5
RA, RF, ZF = 350.0, 5.0, -3.0


def force(x, y):
    fx = fy = 0.0
    for k in range(6):
        a = math.radians(60.0 * k)
        ax, ay = RA * math.cos(a), RA * math.sin(a)
        px, py = x + RF * math.cos(a), y + RF * math.sin(a)
        dx, dy = px - ax, py - ay
        xf = math.hypot(dx, dy)
        fah, fav, fbh, fbv, info = catenary(xf, ZF + DEPTH, L, EA, W, CB=0.0, Tol=1e-12, MaxIter=500)
        h = info["HF"]
        fx -= h * dx / xf
        fy -= h * dy / xf
    return fx, fy


print("x_m,y_m,Fx_N,Fy_N,Kxx_N_m,Kxy_N_m,Kyx_N_m,Kyy_N_m")
h = 1e-3
for x, y in [(0.0, 0.0), (12.0, 7.0), (-20.0, 5.0), (4.0, -9.0)]:
    fx, fy = force(x, y)
    px, py = force(x + h, y), force(x - h, y)
    qx, qy = force(x, y + h), force(x, y - h)
    kxx = -(px[0] - py[0]) / (2 * h)
    kyx = -(px[1] - py[1]) / (2 * h)
    kxy = -(qx[0] - qy[0]) / (2 * h)
    kyy = -(qx[1] - qy[1]) / (2 * h)
    print(",".join(repr(float(v)) for v in [x, y, fx, fy, kxx, kxy, kyx, kyy]))
