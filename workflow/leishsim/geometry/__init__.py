"""Closed surface meshes of the swimmer: the cell body (ellipsoid) and flagellum (capped tube).

:class:`TriangleMesh` holds vertices and outward oriented faces with their geometry
and quality checks; :func:`icosphere` and :func:`ellipsoid` build geodesic
triangulations, :func:`capped_tube` a twist-free tube about a centreline, :func:`ringed_spheroid` a
slender spheroid by rings of latitude, and :func:`merge` joins parts into one mesh.
"""

from .mesh import TriangleMesh, merge
from .sphere import ellipsoid, icosphere
from .tube import capped_tube, ringed_spheroid

__all__ = ["TriangleMesh", "capped_tube", "ellipsoid", "icosphere", "merge", "ringed_spheroid"]
