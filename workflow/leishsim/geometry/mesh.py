"""Closed triangulated surfaces: the :class:`TriangleMesh` type and its quality checks.

A mesh is a pair of plain arrays, vertex coordinates and vertex-index triples. Faces
are ordered counter-clockwise seen from outside, so the right-hand normal
``(v1 - v0) × (v2 - v0)`` of every face points out of the enclosed body. All lengths
are in the package's non-dimensional unit (10 µm).

A mesh may also carry, per face, a point on the exact surface near the middle of each
edge: with the corners these are the nodes of 6-node quadratic (curved) triangles.
"""

from dataclasses import dataclass
from functools import cached_property
from numbers import Integral, Real

import numpy as np

_ROTATION_TOL = 1e-10  # |RᵀR − I| allowed of a rotation matrix built in float64


def _read_only(array):
    array.setflags(write=False)
    return array


def _real_array(name, value):
    """``value`` as an array, raising ValueError unless its numbers are real and finite."""
    array = np.asarray(value)
    if not (np.issubdtype(array.dtype, np.integer) or np.issubdtype(array.dtype, np.floating)):
        raise ValueError(f"{name} must be real numbers, got dtype {array.dtype}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite")
    return array


def _chord_midpoints(mesh):
    """(v_k + v_{k+1}) / 2 for the edges 01, 12, 20 of each face, shape (m, 3, 3)."""
    corners = mesh._corners
    return 0.5 * (corners + np.roll(corners, -1, axis=1))


def require_int(name, value, minimum):
    """Return ``value`` as an int, raising ValueError unless it is an integer ≥ minimum."""
    # bool is an Integral, but True as a subdivision count is a caller's mistake
    if isinstance(value, bool) or not isinstance(value, Integral) or value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def require_positive(name, value):
    """Return ``value`` as a float, raising ValueError unless it is finite and > 0."""
    if isinstance(value, bool) or not isinstance(value, Real) or not 0 < value < np.inf:
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return float(value)


def require_vector(name, value):
    """Return ``value`` as a finite float64 array of shape (3,), raising ValueError otherwise."""
    vector = np.asarray(value, dtype=np.float64)
    if vector.shape != (3,) or not np.all(np.isfinite(vector)):
        raise ValueError(f"{name} must be 3 finite numbers, got {value!r}")
    return vector


@dataclass(frozen=True, eq=False, repr=False)
class TriangleMesh:
    """A triangulated surface, normally closed and outward oriented.

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        Vertex coordinates; stored as a read-only float64 copy.
    faces : array_like of int, shape (m, 3)
        Vertex indices of each triangle, counter-clockwise seen from outside;
        stored as a read-only int64 copy.
    edge_midpoints : array_like, shape (m, 3, 3), optional
        ``edge_midpoints[f, k]`` is a point on the exact surface near the middle of
        the edge from corner k to corner (k + 1) % 3 of face f (edges 01, 12, 20);
        with the corners the nodes of a 6-node quadratic triangle. The two faces
        sharing an edge hold the identical point. Stored as a read-only float64
        copy; None (the default) for a purely flat mesh.

    Raises
    ------
    ValueError
        On wrong shapes, non-finite coordinates, non-integer or out-of-range indices.

    Notes
    -----
    All derived quantities (areas, normals, volume, ...) describe the flat
    triangulation of the vertices; ``edge_midpoints`` is carried along, not used.
    They are computed on first access and cached; the arrays are read-only so the
    cache cannot go stale. Equality is identity (comparing arrays element-wise has
    no single truth value).
    """

    vertices: np.ndarray
    faces: np.ndarray
    edge_midpoints: np.ndarray | None = None

    def __post_init__(self):
        vertices = np.asarray(self.vertices)
        faces = np.asarray(self.faces)
        if vertices.ndim != 2 or vertices.shape[1] != 3:
            raise ValueError(f"vertices must have shape (n, 3), got {vertices.shape}")
        vertices = _real_array("vertices", vertices)
        if faces.ndim != 2 or faces.shape[1] != 3:
            raise ValueError(f"faces must have shape (m, 3), got {faces.shape}")
        if faces.size and not np.issubdtype(faces.dtype, np.integer):
            raise ValueError(f"faces must be integer vertex indices, got dtype {faces.dtype}")
        if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
            raise ValueError(
                f"face indices must lie in [0, {len(vertices)}), got range "
                f"[{faces.min()}, {faces.max()}]"
            )
        object.__setattr__(self, "vertices", _read_only(np.array(vertices, dtype=np.float64)))
        object.__setattr__(self, "faces", _read_only(np.array(faces, dtype=np.int64)))
        if self.edge_midpoints is not None:
            midpoints = np.asarray(self.edge_midpoints)
            if midpoints.shape != (len(faces), 3, 3):
                raise ValueError(
                    f"edge_midpoints must have shape (m, 3, 3) = {(len(faces), 3, 3)}, got {midpoints.shape}"
                )
            midpoints = _real_array("edge_midpoints", midpoints)
            object.__setattr__(self, "edge_midpoints", _read_only(np.array(midpoints, dtype=np.float64)))

    def __repr__(self):
        return f"TriangleMesh(n_vertices={len(self.vertices)}, n_faces={len(self.faces)})"

    # ---- per-face geometry -------------------------------------------------------

    @cached_property
    def _corners(self):
        """Face corner coordinates, shape (m, 3 corners, 3 components)."""
        return self.vertices[self.faces]

    @cached_property
    def _doubled_area_vectors(self):
        """(v1 − v0) × (v2 − v0) per face, shape (m, 3): twice the area times the normal."""
        v0, v1, v2 = np.moveaxis(self._corners, 1, 0)
        return np.cross(v1 - v0, v2 - v0)

    @cached_property
    def areas(self):
        """Face areas |(v1 − v0) × (v2 − v0)| / 2, shape (m,)."""
        return _read_only(0.5 * np.linalg.norm(self._doubled_area_vectors, axis=1))

    @cached_property
    def normals(self):
        """Unit outward normals of the flat faces, shape (m, 3); zero for zero-area faces."""
        doubled = self._doubled_area_vectors
        lengths = 2.0 * self.areas[:, None]
        unit = np.divide(doubled, lengths, out=np.zeros_like(doubled), where=lengths > 0)
        return _read_only(unit)

    @cached_property
    def centroids(self):
        """Face centroids (v0 + v1 + v2) / 3, shape (m, 3)."""
        return _read_only(self._corners.mean(axis=1))

    @cached_property
    def edge_lengths(self):
        """Lengths of the edges v0v1, v1v2, v2v0 of each face, shape (m, 3)."""
        corners = self._corners
        return _read_only(np.linalg.norm(np.roll(corners, -1, axis=1) - corners, axis=2))

    @cached_property
    def element_size(self):
        """Characteristic size h of each face: its longest edge, shape (m,)."""
        return _read_only(self.edge_lengths.max(axis=1))

    # ---- whole-surface quantities ------------------------------------------------

    @cached_property
    def area(self):
        """Total surface area Σ areas (float)."""
        return float(self.areas.sum())

    @cached_property
    def volume(self):
        """Enclosed volume by the divergence theorem, V = Σ_f v0 · (v1 × v2) / 6 (float).

        Exact for the polyhedron, independent of the origin when the mesh is closed,
        and positive when the faces are oriented outward.
        """
        v0, v1, v2 = np.moveaxis(self._corners, 1, 0)
        return float(np.einsum("ij,ij->", v0, np.cross(v1, v2)) / 6.0)

    def flattened(self):
        """The same triangulation with flat elements: the edge midpoints dropped, so every
        element is the chord triangle of its vertices (as in BEM codes with flat elements)."""
        return TriangleMesh(self.vertices, self.faces)

    # ---- rigid motions -----------------------------------------------------------

    def _mapped(self, point_map):
        """The mesh with ``point_map`` (acting on (..., 3) arrays) applied to its vertices
        and edge midpoints."""
        midpoints = None if self.edge_midpoints is None else point_map(self.edge_midpoints)
        return TriangleMesh(point_map(self.vertices), self.faces, midpoints)

    def translated(self, offset):
        """The mesh moved by ``offset`` (shape (3,)): x → x + offset."""
        offset = require_vector("offset", offset)
        return self._mapped(lambda points: points + offset)

    def transformed(self, rotation, offset=(0.0, 0.0, 0.0)):
        """The mesh under the rigid motion x → R x + offset.

        Parameters
        ----------
        rotation : array_like, shape (3, 3)
            Proper rotation R (RᵀR = I, det R = +1); a reflection would turn the
            faces inside out, so it is refused.
        offset : array_like, shape (3,)
        """
        rotation = np.asarray(rotation, dtype=np.float64)
        if rotation.shape != (3, 3):
            raise ValueError(f"rotation must have shape (3, 3), got {rotation.shape}")
        if not np.allclose(rotation.T @ rotation, np.eye(3), rtol=0, atol=_ROTATION_TOL):
            raise ValueError("rotation must be orthogonal (RᵀR = I)")
        if np.linalg.det(rotation) < 0:
            raise ValueError("rotation must be proper (det R = +1), not a reflection")
        offset = require_vector("offset", offset)
        return self._mapped(lambda points: points @ rotation.T + offset)

    # ---- quality checks ----------------------------------------------------------

    def _edge_defects(self):
        """Messages describing every way the directed edges fail to pair up; empty if none."""
        directed = self.faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
        n = len(self.vertices)
        # encode an edge (a, b) as one integer so set operations run in numpy
        codes = directed[:, 0] * n + directed[:, 1]
        reversed_codes = directed[:, 1] * n + directed[:, 0]
        _, multiplicity = np.unique(codes, return_counts=True)
        defects = []
        loops = np.count_nonzero(directed[:, 0] == directed[:, 1])
        if loops:
            defects.append(f"{loops} edges join a vertex to itself")
        repeated = np.count_nonzero(multiplicity > 1)
        if repeated:
            defects.append(
                f"{repeated} directed edges occur in more than one face "
                "(inconsistent orientation or an edge shared by more than two faces)"
            )
        unmatched = np.count_nonzero(~np.isin(reversed_codes, codes))
        if unmatched:
            defects.append(f"{unmatched} edges have no oppositely oriented partner (holes)")
        return defects

    def is_watertight(self):
        """Whether the surface is closed and consistently oriented.

        True when every directed edge (a, b), a ≠ b, occurs in exactly one face and
        its reverse (b, a) in exactly one other: each undirected edge is then shared
        by exactly two faces that traverse it in opposite directions.
        """
        return not self._edge_defects()

    def degenerate_faces(self, tol=1e-8):
        """Indices of degenerate faces, shape (d,) int64.

        A face is degenerate if it repeats a vertex index or if its area is at most
        ``tol`` · h², h its longest edge (an equilateral triangle has area 0.433 h²).
        """
        f = self.faces
        repeated = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 2] == f[:, 0])
        flat = self.areas <= tol * self.element_size**2
        return np.flatnonzero(repeated | flat)

    def normals_outward(self):
        """Whether the orientation is outward: the enclosed volume is positive.

        Meaningful for a closed mesh (see :meth:`is_watertight`); reversing every face
        flips the sign of the volume.
        """
        return self.volume > 0

    def check(self, tol=1e-8):
        """Raise ValueError unless the mesh is closed, outward and free of degenerate faces.

        Parameters
        ----------
        tol : float
            Area tolerance passed to :meth:`degenerate_faces`.
        """
        problems = self._edge_defects()
        # the sign of the volume says nothing about an open or inconsistent surface
        if not problems and not self.normals_outward():
            problems.append(f"faces are oriented inward (volume {self.volume:.6g} <= 0)")
        degenerate = self.degenerate_faces(tol)
        if degenerate.size:
            problems.append(f"{degenerate.size} degenerate faces, e.g. {degenerate[:5].tolist()}")
        if problems:
            raise ValueError("invalid mesh: " + "; ".join(problems))


def merge(*meshes):
    """Concatenate meshes into one, offsetting each part's face indices.

    Parameters
    ----------
    *meshes : TriangleMesh
        At least one mesh. Parts are not joined or checked for intersections.

    Returns
    -------
    TriangleMesh
        Vertices and faces of the parts in the order given. Edge midpoints are None
        if no part has them; otherwise a part without them contributes its chord
        midpoints (v_k + v_{k+1}) / 2, i.e. stays flat.
    """
    if not meshes:
        raise ValueError("merge needs at least one mesh")
    if not all(isinstance(mesh, TriangleMesh) for mesh in meshes):
        raise ValueError("merge accepts only TriangleMesh arguments")
    first_vertex = np.cumsum([0] + [len(mesh.vertices) for mesh in meshes[:-1]])
    midpoints = None
    if any(mesh.edge_midpoints is not None for mesh in meshes):
        midpoints = np.concatenate([
            _chord_midpoints(mesh) if mesh.edge_midpoints is None else mesh.edge_midpoints
            for mesh in meshes
        ])
    return TriangleMesh(
        np.concatenate([mesh.vertices for mesh in meshes]),
        np.concatenate([mesh.faces + start for mesh, start in zip(meshes, first_vertex)]),
        midpoints,
    )
