"""MoorPy 1.3.0 timing of the line cases of benches/mooring.rs (one
catenary solve with its stiffness), interleaved rounds; prints µs per call.
Run: python3 benches/moorpy_timing.py  (needs `pip install moorpy`)."""
import time
from moorpy.Catenary import catenary

G = 9.80665
W = 0.87 * 19.9e3 * 0.01 * G
EA = 85.4e9 * 0.01
cases = [
    ("suspended_uplift", 400.0, 150.0, 420.0, 0.0),
    ("touchdown", 400.0, 150.0, 500.0, 0.0),
    ("touchdown_friction", 600.0, 150.0, 700.0, 0.05),
    ("nearly_slack", 660.0, 150.0, 800.0, 0.0),
]
for rnd in range(2):
    for name, xf, zf, l, cb in cases:
        n = 200
        t0 = time.perf_counter()
        for _ in range(n):
            catenary(xf, zf, l, EA, W, CB=cb)
        dt = (time.perf_counter() - t0) / n * 1e6
        print(f"round {rnd} {name}: {dt:.1f} us")
