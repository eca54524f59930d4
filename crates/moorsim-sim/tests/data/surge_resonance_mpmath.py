"""Reference integrals for the surge resonance quadrature (surge_spectral.rs tests).

sigma^2 = int S_X(mu) |H(mu)|^2 dmu and int S_X^2 |H|^4 dmu, |H|^2 = 1/((c - m mu^2)^2 + b^2 mu^2),
by mpmath's tanh-sinh quadrature at 40 digits, split at the table nodes and at
omega_d +- gamma 10^k around the peak (an algorithm independent of the Rust
split into a closed-form Lorentzian and a folded remainder). Loaded Wichers
tanker: m = 26,147 tf s^2/m, c = 13.6 tf/m, 1 tf = 9806.65 N.

Run: python3 surge_resonance_mpmath.py   (needs mpmath)
"""
import mpmath as mp

mp.mp.dps = 40
TF = mp.mpf("9806.65")  # N per tonne-force
M = 26147 * TF
C = mp.mpf("13.6") * TF
S0 = 132625 * TF**2
T_D = 9000


def table(mu):
    # S_X falling linearly from S0 at 0 to 0.3 S0 at 0.1 rad/s, zero outside.
    return S0 * (1 - 7 * mu) if 0 <= mu <= mp.mpf("0.1") else mp.mpf(0)


def constant(mu):
    return S0


def h2(mu, b):
    return 1 / ((C - M * mu**2) ** 2 + (b * mu) ** 2)


def points(b, hi):
    gamma = b / (2 * M)
    mu1 = mp.sqrt(C / M)
    wd = mp.sqrt(mu1**2 - gamma**2)
    pts = [mp.mpf(0)] + [mp.mpf(i) / 100 for i in range(1, 11)]
    for k in range(-2, 40):
        d = gamma * mp.mpf(10) ** k
        if d < wd / 2:
            pts += [wd - d, wd + d]
    pts.append(wd)
    pts = sorted(set(p for p in pts if p <= hi))
    if hi == mp.inf:
        pts.append(mp.inf)
    return pts


def integrals(spectrum, b, hi):
    pts = points(b, hi)
    i1 = mp.quad(lambda x: spectrum(x) * h2(x, b), pts)
    i2 = mp.quad(lambda x: (spectrum(x) * h2(x, b)) ** 2, pts)
    return i1, i2


for name, spectrum, hi in [("table", table, mp.mpf("0.1")), ("constant", constant, mp.inf)]:
    for b in [mp.mpf("73.15") * TF, mp.mpf(1000), mp.mpf(1), mp.mpf("0.01")]:
        i1, i2 = integrals(spectrum, b, hi)
        sigma = mp.sqrt(i1)
        tucker = mp.sqrt(2 * mp.pi / T_D * i2) / i1
        print(f"{name:8s} b = {mp.nstr(b, 10):>14s} N s/m: sigma = {mp.nstr(sigma, 15)} m, tucker = {mp.nstr(tucker, 15)}")
