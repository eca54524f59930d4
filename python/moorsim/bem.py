"""The 3-D linear potential-flow panel method (moorsim-bem).

:func:`solve` returns an ``xarray.Dataset`` with Capytaine's names and
moorsim's conventions (see :mod:`moorsim.hydrodb`); :func:`solve_hydrodb`
returns the :class:`moorsim.HydroDb` itself. The reference point is the mesh
origin; the GIL is released while the library solves.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from . import _moorsim
from ._moorsim import MassProperties, Mesh
from .hydrodb import HydroDb

__all__ = ["solve", "solve_hydrodb"]


def solve_hydrodb(
    mesh: Mesh,
    omega_rad_s: Sequence[float] | np.ndarray,
    headings_deg: Sequence[float] | np.ndarray = (180.0,),
    *,
    mass: MassProperties,
    water_depth_m: float | None = None,
    rho_kg_m3: float = 1025.0,
    g_m_s2: float = 9.81,
    external_damping: np.ndarray | None = None,
    external_stiffness: np.ndarray | None = None,
    drift: Sequence[str] = (),
    limits: bool = False,
    formulation: str = "source",
    name: str = "bem",
    lid: bool | float | Mesh | None = None,
    drift_damping_speed_m_s: float | None = None,
    drift_damping_basis_flow: str = "double_body",
    drift_damping_velocity_dofs: Sequence[str] = ("surge",),
) -> HydroDb:
    """Radiation and diffraction of ``mesh`` (see :func:`solve`) as a HydroDb."""
    db = _moorsim.solve(
        mesh,
        np.atleast_1d(np.asarray(omega_rad_s, dtype=float)),
        np.atleast_1d(np.asarray(headings_deg, dtype=float)),
        mass=mass,
        depth_m=water_depth_m,
        rho_kg_m3=rho_kg_m3,
        g_m_s2=g_m_s2,
        external_damping=None if external_damping is None else np.asarray(external_damping, dtype=float),
        external_stiffness=None if external_stiffness is None else np.asarray(external_stiffness, dtype=float),
        drift=list(drift),
        limits=limits,
        formulation=formulation,
        name=name,
        lid=lid,
        drift_damping_speed_m_s=drift_damping_speed_m_s,
        drift_damping_basis_flow=drift_damping_basis_flow,
        drift_damping_velocity_dofs=list(drift_damping_velocity_dofs),
    )
    return HydroDb(db)


def solve(
    mesh: Mesh,
    omega_rad_s: Sequence[float] | np.ndarray,
    headings_deg: Sequence[float] | np.ndarray = (180.0,),
    *,
    mass: MassProperties,
    water_depth_m: float | None = None,
    rho_kg_m3: float = 1025.0,
    g_m_s2: float = 9.81,
    external_damping: np.ndarray | None = None,
    external_stiffness: np.ndarray | None = None,
    drift: Sequence[str] = (),
    limits: bool = False,
    formulation: str = "source",
    name: str = "bem",
    lid: bool | float | Mesh | None = None,
    drift_damping_speed_m_s: float | None = None,
    drift_damping_basis_flow: str = "double_body",
    drift_damping_velocity_dofs: Sequence[str] = ("surge",),
) -> xr.Dataset:
    """Solve the radiation and diffraction problems of ``mesh``.

    Parameters
    ----------
    mesh : the wetted surface (its symmetry planes are used).
    omega_rad_s : wave frequencies, rad/s, strictly increasing.
    headings_deg : wave directions (direction of travel, degrees
        counter-clockwise from body x; 180 = head seas).
    mass : the body's :class:`moorsim.MassProperties` (mass matrix, and the
        gravity terms of the hydrostatic stiffness), for the RAOs and drift.
    water_depth_m : water depth, m; ``None`` or ``inf`` is deep water.
    rho_kg_m3, g_m_s2 : water density and gravity.
    external_damping, external_stiffness : 6x6 matrices added in the RAOs.
    drift : mean drift methods, any of "far_field", "near_field".
    limits : also solve ω → 0 and ω → ∞ (``added_mass_zero_frequency``,
        ``added_mass_infinite_frequency``).
    formulation : "source" (default) or "potential" (Green's identity).
    lid : irregular-frequency removal (extended boundary integral
        equation): None/False no lid, True the library's default waterplane lid
        (``moorsim_bem::lid::default_lid``, as the case files'
        ``irregular_frequency_removal``: just below the free surface, the
        hull's mean panel size, its edge half a lid panel inside the
        waterline), a number that panel size in m, or a lid :class:`Mesh`
        (panels in a plane z <= 0).
    drift_damping_speed_m_s : also the wave drift damping by the low-speed
        (O(τ)) panel method, with this speed step of the central difference
        in U, m/s (deep water, no lid; keep kU small against the drift
        curve's bends, e.g. 0.1 m/s on a 300 m tanker: docs/theory/bem.md §6,
        §7). As the case files' ``[analysis.bem] drift_damping_speed_m_s``.
    drift_damping_basis_flow : the steady flow of the O(τ) problem,
        "double_body" (default) or "uniform" (the thesis' stream −U x̂).
    drift_damping_velocity_dofs : the slow velocities, "surge" and/or "sway".

    Returns
    -------
    xarray.Dataset with ``added_mass``, ``radiation_damping``
    (omega, radiating_dof, influenced_dof), ``excitation_force``,
    ``Froude_Krylov_force``, ``diffraction_force``
    (omega, wave_direction, influenced_dof), ``rao``
    (omega, wave_direction, radiating_dof), ``inertia_matrix``,
    ``hydrostatic_stiffness`` and, when asked, ``mean_drift_far_field``,
    ``mean_drift_near_field``, ``wave_drift_damping`` (surge velocity) and
    ``wave_drift_damping_sway`` (omega, wave_direction, influenced_dof).
    Complex values are Re{X e^{+iωt}}; conjugate them to compare with
    Capytaine. Raises :class:`moorsim.Error`.
    """
    return solve_hydrodb(
        mesh, omega_rad_s, headings_deg, mass=mass, water_depth_m=water_depth_m,
        rho_kg_m3=rho_kg_m3, g_m_s2=g_m_s2, external_damping=external_damping,
        external_stiffness=external_stiffness, drift=drift, limits=limits,
        formulation=formulation, name=name, lid=lid,
        drift_damping_speed_m_s=drift_damping_speed_m_s,
        drift_damping_basis_flow=drift_damping_basis_flow,
        drift_damping_velocity_dofs=drift_damping_velocity_dofs,
    ).to_dataset()
