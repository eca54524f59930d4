"""Wave spectra and seeded long-crested sea synthesis (moorsim-waves).

Spectra are one-sided, per rad/s: S(ω)Δω = ½ζ_a². A :class:`Sea` made with
the same spectrum, options and seed is the same on every machine, and both
pickle (as their recipe), so they can be sent to worker processes.
"""

from __future__ import annotations

from ._moorsim import Sea, Spectrum

__all__ = ["Sea", "Spectrum", "jonswap", "ochi_hubble", "pierson_moskowitz", "synthesise", "tabulated"]

pierson_moskowitz = Spectrum.pierson_moskowitz
jonswap = Spectrum.jonswap
ochi_hubble = Spectrum.ochi_hubble
tabulated = Spectrum.tabulated


def synthesise(
    spectrum: Spectrum,
    n_components: int,
    duration_s: float,
    seed: int,
    repeat_period_s: float | None = None,
    band_rad_s: tuple[float, float] | None = None,
) -> Sea:
    """A seeded long-crested sea of ``n_components`` components from
    ``spectrum``, not repeating within ``duration_s`` (see :meth:`Sea.long_crested`)."""
    return Sea.long_crested(spectrum, n_components, duration_s, seed, repeat_period_s, band_rad_s)
