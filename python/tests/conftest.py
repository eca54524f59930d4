"""Shared fixtures: small meshes and mass properties."""

import math

import pytest

import moorsim

RHO = 1025.0
G = 9.81


def hemisphere_mass(radius_m: float = 1.0) -> moorsim.MassProperties:
    """A floating hemisphere's mass (ρ·2/3·πR³) at its centre of buoyancy
    z = −3R/8, radii of gyration √0.4·R (the Rust test's body)."""
    mass = RHO * 2.0 / 3.0 * math.pi * radius_m**3
    k = math.sqrt(0.4) * radius_m
    return moorsim.MassProperties(mass, [0.0, 0.0, -3.0 / 8.0 * radius_m], [k, k, k])


@pytest.fixture
def small_hemisphere() -> moorsim.Mesh:
    # 16 x 6 = 96 panels on the full body, 24 stored with both symmetry planes
    return moorsim.Mesh.hemisphere(1.0, 16, 6, xz_symmetry=True, yz_symmetry=True)
