"""Reference numbers of `ikeda_components_against_the_simplified_ikeda_method`
(crates/moorsim-strip/tests/motions.rs): the simplified Ikeda method
(Kawahara, Maekawa & Ikeda 2011) as implemented by the PyPI package
rolldecay-estimators 0.6.0 (installed with `pip install --no-deps
rolldecay-estimators==0.6.0`; its package __init__ needs scikit-learn and its
ikeda_speed module matplotlib and scipy.integrate.simps, which are stubbed
here because only `simplified_ikeda.calculate_roll_damping` is used).
Run: python3 simplified_ikeda_reference.py
"""
import importlib.util
import os
import sys
import types

spec = importlib.util.find_spec("rolldecayestimators")
pkg = types.ModuleType("rolldecayestimators")
pkg.__path__ = [os.path.dirname(spec.origin)]
sys.modules["rolldecayestimators"] = pkg
mpl = types.ModuleType("matplotlib")
mpl.pyplot = types.ModuleType("matplotlib.pyplot")
sys.modules["matplotlib"] = mpl
sys.modules["matplotlib.pyplot"] = mpl.pyplot
import scipy.integrate as _integrate  # noqa: E402

_integrate.simps = _integrate.simpson
from rolldecayestimators import simplified_ikeda as si  # noqa: E402

# the `cargo_hull` of the test: L = 150 m, B = 24 m, d = 8 m, C_b and C_m from
# its stations, G 2 m above the water line (OG = -2 m), keels 0.4 m x 45 m
for phi_deg, omega in [(10.0, 0.5), (5.0, 0.5), (10.0, 0.35)]:
    r = si.calculate_roll_damping(
        LPP=150.0, Beam=24.0, CB=0.7787, CMID=0.979, OG=-2.0, PHI=phi_deg,
        BKL=45.0, BKB=0.4, OMEGA=omega, DRAFT=8.0, V=0.0, KVC=1.14e-6, rho=1025.0,
    )
    print(f"phi {phi_deg} omega {omega}: BF {float(r[1]):.6e} BE {float(r[3]):.6e} "
          f"BBK {float(r[4]):.6e} BW {float(r[2]):.6e}")
