"""moorsim.waves: spectra (analytic moments), seeded synthesis, pickling."""

import math
import pickle

import numpy as np
import pytest

import moorsim
from moorsim import waves


def test_pierson_moskowitz_moments():
    # Hs = 4√m0 by construction; Tp = 2π/ωp analytic; the library's
    # quadrature is converged to well below 1e-4.
    s = waves.pierson_moskowitz(3.9, tp_s=10.0)
    m = s.moments()
    assert m["hs_m"] == pytest.approx(3.9, rel=1e-4)
    assert m["tp_s"] == pytest.approx(10.0, rel=1e-9)
    # the PM density in closed form (DNV-RP-C205 eq. 3.5.5.1)
    wp = 2 * math.pi / 10.0
    w = np.array([0.4, 0.63, 1.0])
    exact = 5 / 16 * 3.9**2 * wp**4 * w**-5 * np.exp(-1.25 * (wp / w) ** 4)
    np.testing.assert_allclose(s.density(w), exact, rtol=1e-10)


def test_jonswap_and_ochi_hubble():
    j = waves.jonswap(5.0, tp_s=12.0, gamma=3.3)
    assert j.moments()["hs_m"] == pytest.approx(5.0, rel=1e-4)
    assert j.moments()["tp_s"] == pytest.approx(12.0, rel=1e-9)
    # each Ochi-Hubble component has m0 = Hs_j²/16 exactly: Hs = √(Hs1² + Hs2²)
    o = waves.ochi_hubble(2.0, 0.5, 3.0, 3.0, 0.9, 1.0)
    assert o.moments()["hs_m"] == pytest.approx(math.hypot(2.0, 3.0), rel=1e-4)
    t = waves.tabulated(np.array([0.2, 0.5, 1.0, 2.0]), np.array([0.0, 1.0, 1.0, 0.0]))
    assert t.kind == "tabulated"


def test_synthesis_is_seeded_and_has_the_spectrum_variance():
    s = waves.jonswap(4.0, tp_s=10.0)
    sea = waves.synthesise(s, 400, 3600.0, 7)
    again = waves.synthesise(s, 400, 3600.0, 7)
    other = waves.synthesise(s, 400, 3600.0, 8)
    np.testing.assert_array_equal(sea.phase_rad, again.phase_rad)
    assert not np.array_equal(sea.phase_rad, other.phase_rad)
    # bin-energy amplitudes: Σζ²/2 = m0 of the band (1e-8 of it left out)
    assert sea.variance_m2() == pytest.approx(s.moments()["m0"], rel=1e-3)
    assert sea.repeat_period_s >= 3600.0
    eta = sea.elevation_series_m(0.0, 0.5, 64)
    np.testing.assert_allclose(eta, sea.elevation_m(np.arange(64) * 0.5), rtol=1e-9, atol=1e-9)


def test_pickle_spectra_and_seas():
    for s in (waves.pierson_moskowitz(3.0, t1_s=8.0), waves.jonswap(5.0, tz_s=9.0, gamma=2.0),
              waves.ochi_hubble(2.0, 0.5, 3.0, 3.0, 0.9, 1.0),
              waves.tabulated(np.array([0.2, 0.5, 1.0]), np.array([0.0, 1.0, 0.0]))):
        back = pickle.loads(pickle.dumps(s))
        w = np.linspace(0.1, 2.0, 7)
        np.testing.assert_array_equal(back.density(w), s.density(w))
    sea = waves.synthesise(waves.jonswap(4.0, tp_s=10.0), 50, 600.0, 3)
    back = pickle.loads(pickle.dumps(sea))
    np.testing.assert_array_equal(back.amplitude_m, sea.amplitude_m)
    np.testing.assert_array_equal(back.phase_rad, sea.phase_rad)


def test_errors():
    with pytest.raises(moorsim.Error, match="hs_m"):
        waves.pierson_moskowitz(-1.0, tp_s=10.0)
    with pytest.raises(moorsim.Error, match="exactly one"):
        waves.jonswap(1.0, tp_s=10.0, tz_s=8.0)
    with pytest.raises(moorsim.Error, match="gamma"):
        waves.jonswap(1.0, tp_s=10.0, gamma=0.5)
