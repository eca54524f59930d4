"""Panel meshes (moorsim-mesh): read GDF / STL / Nemoh files, generate
hulls, compute hydrostatics.

Generators are static methods of :class:`Mesh`: ``Mesh.box_barge``,
``Mesh.cylinder``, ``Mesh.sphere``, ``Mesh.hemisphere``, ``Mesh.wigley``;
``mesh.hydrostatics(rho_kg_m3, g_m_s2, reference_point_m, mass)`` returns a
dict (volume, centre of buoyancy, waterplane, BM, GM, 6x6 stiffness).
"""

from __future__ import annotations

import os

from ._moorsim import MassProperties, Mesh
from ._moorsim import read_mesh as _read_mesh
from ._moorsim import read_mesh_bytes as _read_mesh_bytes

__all__ = ["MassProperties", "Mesh", "read_mesh", "read_mesh_bytes"]


def read_mesh(path: str | os.PathLike[str], format: str | None = None) -> Mesh:
    """Read a mesh file: WAMIT ``.gdf``, ``.stl`` (ASCII or binary) or Nemoh
    ``.dat``; the format from the extension unless ``format`` ("gdf", "stl",
    "nemoh") is given. Raises :class:`moorsim.Error` naming the file and line."""
    return _read_mesh(os.fspath(path), format)


def read_mesh_bytes(data: bytes, name: str, format: str | None = None) -> Mesh:
    """Read a mesh from a file's bytes; ``name`` is used in errors and, without
    ``format``, for the extension."""
    return _read_mesh_bytes(data, name, format)
