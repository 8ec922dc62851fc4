"""Closed tubes around a space curve: hemispherically capped, twist-free.

The centreline samples are interpolated by a cubic spline in chord length, which is
re-parameterised by true arclength so that bands of vertices sit at equal arclength.
Cross-sections are oriented by a rotation-minimising frame, so the tube's vertex
lines do not twist about the centreline.
"""

import math

import numpy as np
from numba import njit

from .mesh import TriangleMesh, require_int, require_positive
from .spline import NotAKnotSpline

# 10-point Gauss–Legendre integrates the smooth spline speed |dX/dt| over one
# segment to round-off
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(10)
_ARCLENGTH_TOL = 1e-13  # relative to the curve length
_NEWTON_ITERATIONS = 30
# The double-reflection frame has a step-size error; march it on at least this many
# steps whatever the band count, so the frame hardly depends on the resolution.
_MIN_FRAME_STEPS = 256


class _ArclengthCurve:
    """Cubic spline X(t) through points, t the cumulative chord length, inverted in arclength."""

    def __init__(self, points):
        chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
        if np.any(chords == 0):
            raise ValueError("consecutive centreline points must be distinct")
        self._knots = np.concatenate([[0.0], np.cumsum(chords)])
        # not-a-knot ends reproduce cubic curves exactly; two points give a line
        self._spline = NotAKnotSpline(self._knots, points)
        segment_lengths = self._integrated_speed(self._knots[:-1], self._knots[1:])
        self._knot_arclengths = np.concatenate([[0.0], np.cumsum(segment_lengths)])
        self.length = float(self._knot_arclengths[-1])

    def _speed(self, t):
        return np.linalg.norm(self._spline(t, 1), axis=-1)

    def _integrated_speed(self, start, stop):
        """∫ |dX/dt| dt from start to stop (arrays within one segment each) by Gauss–Legendre."""
        half = 0.5 * (stop - start)
        nodes = (start + half)[:, None] + half[:, None] * _GAUSS_NODES
        return half * (self._speed(nodes) @ _GAUSS_WEIGHTS)

    def parameter_at(self, arclength):
        """Spline parameter t with s(t) = arclength, by Newton's method, shape of arclength."""
        segment = np.clip(
            np.searchsorted(self._knot_arclengths, arclength, side="right") - 1,
            0,
            len(self._knots) - 2,
        )
        t0, t1 = self._knots[segment], self._knots[segment + 1]
        s0, s1 = self._knot_arclengths[segment], self._knot_arclengths[segment + 1]
        # chord length is close to arclength, so linear interpolation starts Newton close
        t = t0 + (arclength - s0) / (s1 - s0) * (t1 - t0)
        for _ in range(_NEWTON_ITERATIONS):
            residual = s0 + self._integrated_speed(t0, t) - arclength
            converged = np.max(np.abs(residual)) <= _ARCLENGTH_TOL * self.length
            t = np.clip(t - residual / self._speed(t), t0, t1)
            if converged:
                # one step past the tolerance: Newton then sits at round-off, so vertex
                # positions vary smoothly with the centreline (velocities are differences)
                return t
        raise ValueError("arclength inversion did not converge: the centreline spline is nearly stationary")

    def evaluate(self, arclength):
        """Positions (n, 3), unit tangents (n, 3) and curvatures (n,) at the given arclengths."""
        t = self.parameter_at(arclength)
        velocity, acceleration = self._spline(t, 1), self._spline(t, 2)
        speed = np.linalg.norm(velocity, axis=1)
        curvature = np.linalg.norm(np.cross(velocity, acceleration), axis=1) / speed**3
        return self._spline(t), velocity / speed[:, None], curvature


def _initial_normal(tangent):
    """A unit vector ⟂ tangent: normalised tangent × x̂3, or tangent × x̂1 near x̂3.

    For a centreline in the x1x2 plane the first normal is thus in that plane.
    """
    normal = np.cross(tangent, [0.0, 0.0, 1.0])
    if np.linalg.norm(normal) < 0.5:
        normal = np.cross(tangent, [1.0, 0.0, 0.0])
    return normal / np.linalg.norm(normal)


@njit(cache=True)
def _reflect(vector, mirror_normal):
    """Reflection of vector (3,) in the plane through 0 perpendicular to mirror_normal (3,)."""
    along = vector[0] * mirror_normal[0] + vector[1] * mirror_normal[1] + vector[2] * mirror_normal[2]
    norm2 = mirror_normal[0] ** 2 + mirror_normal[1] ** 2 + mirror_normal[2] ** 2
    return vector - (2.0 * along / norm2) * mirror_normal


@njit(cache=True)
def _rotation_minimising_normals(positions, tangents, first_normal):
    """Rotation-minimising frame normals along sampled curve points (n, 3), shape (n, 3).

    Double reflection method (Wang, Jüttler, Zheng & Liu 2008, ACM Trans. Graph.
    27(1):2): reflect the frame in the bisecting plane of the chord x_{i+1} − x_i,
    then in the plane that carries the reflected tangent onto t_{i+1}. Both maps are
    orthogonal, so each normal stays a unit vector ⟂ its tangent. Compiled: a tube marches
    its frame over hundreds of steps, three reflections each, for every flagellum mesh.
    """
    normals = np.empty_like(positions)
    normals[0] = first_normal
    for i in range(len(positions) - 1):
        chord = positions[i + 1] - positions[i]
        reflected_normal = _reflect(normals[i], chord)
        reflected_tangent = _reflect(tangents[i], chord)
        normals[i + 1] = _reflect(reflected_normal, tangents[i + 1] - reflected_tangent)
    return normals


def _ring_faces(n_rings, points_per_band):
    """Faces of rings 0..n_rings−1 (vertex 1 + i·P + p) between a start pole 0 and an end
    pole, and the points of the refined grid that are their edge midpoints.

    The rings are staggered: ring i holds its P vertices at the angles
    2π (p + o_i) / P with o_i = ½ (i mod 2), so each vertex of one ring lies halfway in
    angle between two vertices of the next. Between two rings every triangle is an edge
    of one ring and the vertex of the other that faces it; the triangulation is then
    fixed by the vertices, with no choice of quad diagonal. For even P the vertex angles
    of every ring are unchanged by α → −α and by α → π − α, so a tube about a planar
    centreline is symmetric about that plane, and the tube about the centreline's
    mirror image in any plane that contains the tangent's normal is the mirror image of
    the tube: a planar beat moves in its plane, and a beat whose half-period shape is
    the mirror image of the shape gives exactly mirror-symmetric motion.

    Rings are ordered from the start to the end of the tube and run counter-clockwise
    about the local tangent; a face (A_p, A_{p+1}, B) with A the ring nearer the start,
    or (A, B_{p+1}, B_p), points outward.

    The refined grid has rings R = 0..2 n_rings and 4P angles K π / (2P): ring i is
    R = 2i + 1, R = 2i + 2 lies halfway between rings i and i + 1, R = 0 and
    R = 2 n_rings halfway to the poles; vertex p of ring i is K = 4p + 4 o_i. An
    edge's midpoint is the grid point halfway in both ring position and angle between
    its ends (at the other end's angle for an edge from a pole).

    Returns
    -------
    faces : ndarray of int, shape (m, 3)
    midpoint_nodes : ndarray of int, shape (m, 3)
        For the edges 01, 12, 20 of each face the flat grid index 4P·R + K.
    """
    P = points_per_band
    p = np.arange(P)
    q = (p + 1) % P
    faces = [np.stack([np.zeros_like(p), 1 + q, 1 + p], -1)]
    for i in range(n_rings - 1):
        a, b = 1 + P * i + p, 1 + P * (i + 1) + p
        a_next, b_next = 1 + P * i + q, 1 + P * (i + 1) + q
        if i % 2 == 0:  # B_p lies between A_p and A_{p+1}
            faces += [np.stack([a, a_next, b], -1), np.stack([a_next, b_next, b], -1)]
        else:  # A_p lies between B_p and B_{p+1}
            faces += [np.stack([a, b_next, b], -1), np.stack([a, a_next, b_next], -1)]
    end_pole = 1 + P * n_rings
    last = end_pole - P
    faces.append(np.stack([last + p, last + q, np.full_like(p, end_pole)], -1))
    faces = np.concatenate(faces)

    # grid position (R, K) of every vertex; the poles take the other end's angle
    ring = np.repeat(np.arange(n_rings), P)
    grid_ring = np.concatenate([[-1], 2 * ring + 1, [2 * n_rings + 1]])
    grid_angle = np.concatenate([[-1], 4 * np.tile(p, n_rings) + 2 * (ring % 2), [-1]])
    start, stop = faces, np.roll(faces, -1, axis=1)
    k_start, k_stop = grid_angle[start], grid_angle[stop]
    k_start = np.where(k_start < 0, k_stop, k_start)
    k_stop = np.where(k_stop < 0, k_start, k_stop)
    turn = (k_stop - k_start + 2 * P) % (4 * P) - 2 * P  # the shorter way round, |turn| ≤ 2
    midpoint_angle = (k_start + turn // 2) % (4 * P)
    midpoint_ring = (grid_ring[start] + grid_ring[stop]) // 2
    return faces, 4 * P * midpoint_ring + midpoint_angle


def _rings(centres, tangents, normals, radius, cap_rings, points_per_band):
    """Ring points, shape (n_bands + 2c, P, 3), of bands with the given frames (n_bands, 3)
    and c cap rings per cap.

    Ring k with centre C_k, radius ρ_k, unit tangent T_k and normal N_k holds the points
    C_k + ρ_k (cos θ_p N_k + sin θ_p T_k × N_k), θ_p = 2π p / P (every ring at every angle:
    the staggered vertices are picked from it). Cap rings at polar angle
    φ from the pole take the frame of their end band (centre X, tangent T) and have
    C_k = X ∓ r cos φ T, ρ_k = r sin φ: they lie on the hemisphere of radius r about X.
    """
    n_bands = len(centres)
    polar = np.arange(1, cap_rings + 1) * (0.5 * np.pi / (cap_rings + 1))
    frame_of_ring = np.concatenate(
        [np.zeros(cap_rings, int), np.arange(n_bands), np.full(cap_rings, n_bands - 1)]
    )
    axial_offset = radius * np.concatenate([-np.cos(polar), np.zeros(n_bands), np.cos(polar[::-1])])
    ring_radii = radius * np.concatenate([np.sin(polar), np.ones(n_bands), np.sin(polar[::-1])])
    ring_tangents, ring_normals = tangents[frame_of_ring], normals[frame_of_ring]
    ring_centres = centres[frame_of_ring] + axial_offset[:, None] * ring_tangents
    ring_binormals = np.cross(ring_tangents, ring_normals)

    angle = 2.0 * np.pi * np.arange(points_per_band) / points_per_band
    return ring_centres[:, None] + ring_radii[:, None, None] * (
        np.cos(angle)[:, None] * ring_normals[:, None] + np.sin(angle)[:, None] * ring_binormals[:, None]
    )


def capped_tube(centreline, radius, *, n_bands=25, points_per_band=6, cap_rings=1):
    """Closed tube of given radius about a centreline, with hemispherical end caps.

    The surface occupies the centreline's arclength L: a cylinder of radius r about
    the arclength interval [r, L − r] and hemispheres of radius r centred at its two
    end points X(r), X(L − r), their axes along the tangent there, so the apexes are
    X(r) − r T(r) and X(L − r) + r T(L − r) (the ends of a straight centreline; off
    them by O(κ r²) where the centreline has curvature κ).

    Parameters
    ----------
    centreline : array_like, shape (k, 3)
        Points along the centreline, k ≥ 2, consecutive points distinct. They are
        interpolated by a not-a-knot cubic spline in cumulative chord length
        (a straight line for k = 2) and re-parameterised by arclength s.
    radius : float
        Tube radius r > 0, with L > 2 r and curvature κ < 1/r along the cylinder.
    n_bands : int
        Circular bands, ≥ 2, at equal arclength spacing over [r, L − r] (both ends
        included; the end bands are the caps' equators).
    points_per_band : int
        Vertices P ≥ 3 per band (and per cap ring), equally spaced in angle, every
        other ring turned by half their spacing (staggered).
    cap_rings : int
        Latitude rings c ≥ 0 per cap between equator and pole, at polar angles
        φ_i = i π / (2 (c + 1)), i = 1..c, from the pole.

    Returns
    -------
    TriangleMesh
        Outward oriented, 2 P (n_bands + 2 c) faces and P (n_bands + 2 c) + 2
        vertices, ordered: start pole, the rings from start to end (P each), end
        pole. The defaults are the study's flagellum (length 1.3, radius 0.015):
        2 · 6 · (25 + 2) = 324 faces. Its edge midpoints lie on the exact surface,
        halfway between the edge's ends in the surface parameters (see Notes).

    Notes
    -----
    Ring i of radius ρ about centre C with unit tangent T holds the points
    C + ρ (cos θ_p N + sin θ_p T × N), θ_p = 2π (p + ½ (i mod 2)) / P, N the rotation-minimising
    normal (double reflection, Wang et al. 2008) started from ``T × x̂3`` (or
    ``T × x̂1`` if T is within 30° of x̂3) at s = r. Cap rings use the frame of
    their end band, so each cap is an exact (inscribed) hemisphere.

    The edge midpoints are points of the same construction at twice the resolution
    in arclength and polar angle (2 n_bands − 1 bands, 2c + 1 cap rings) and four
    times in angle (4P points per ring): halfway in angle along a ring, θ_p + π/P;
    between consecutive rings halfway in arclength s on the cylinder, in polar angle φ
    on a cap (a pole at φ = 0, an end band at φ = π/2), and in angle. The refined
    construction contains the vertices themselves, which are taken from it.
    """
    points = np.asarray(centreline, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3 or len(points) < 2:
        raise ValueError(f"centreline must have shape (k, 3) with k >= 2, got {points.shape}")
    if not np.all(np.isfinite(points)):
        raise ValueError("centreline must be finite")
    radius = require_positive("radius", radius)
    n_bands = require_int("n_bands", n_bands, 2)
    points_per_band = require_int("points_per_band", points_per_band, 3)
    cap_rings = require_int("cap_rings", cap_rings, 0)

    curve = _ArclengthCurve(points)
    if curve.length <= 2.0 * radius:
        raise ValueError(
            f"centreline length {curve.length:.6g} must exceed the cap diameter 2*radius = {2 * radius:.6g}"
        )
    # an even number of frame steps per band interval puts the half-band points, where
    # edge midpoints lie, on the frame grid
    half_substeps = math.ceil(_MIN_FRAME_STEPS / (2 * (n_bands - 1)))
    frame_arclengths = np.linspace(radius, curve.length - radius, 2 * (n_bands - 1) * half_substeps + 1)
    positions, tangents, curvature = curve.evaluate(frame_arclengths)
    if np.max(curvature) * radius >= 1.0:
        raise ValueError(
            f"centreline curvature up to {np.max(curvature):.6g} exceeds 1/radius: the tube would fold"
        )
    normals = _rotation_minimising_normals(positions, tangents, _initial_normal(tangents[0]))
    grid = _rings(
        positions[::half_substeps],
        tangents[::half_substeps],
        normals[::half_substeps],
        radius,
        2 * cap_rings + 1,
        4 * points_per_band,
    )
    # the refined grid's odd rings (the original ones) at every fourth angle, every other
    # ring turned by half a vertex spacing, are the vertices
    rings = grid[1::2]
    stagger = 2 * (np.arange(len(rings)) % 2)
    ring_vertices = np.stack([ring[k::4] for ring, k in zip(rings, stagger)])
    vertices = np.concatenate([
        [positions[0] - radius * tangents[0]],
        ring_vertices.reshape(-1, 3),
        [positions[-1] + radius * tangents[-1]],
    ])
    faces, midpoint_nodes = _ring_faces(n_bands + 2 * cap_rings, points_per_band)
    return TriangleMesh(vertices, faces, grid.reshape(-1, 3)[midpoint_nodes])


def ringed_spheroid(semi_major, semi_minor, *, rings, points_per_ring):
    """Prolate spheroid (x1/a)² + (x2² + x3²)/b² = 1 meshed by rings of latitude, for slender ones.

    The icosphere's :func:`~leishsim.geometry.ellipsoid` stretches its triangles by the aspect
    ratio a/b; here the elements keep their shape at any a/b. Ring i (i = 0..n−1) lies at the
    polar angle φ_i = π (i + 1)/(n + 1) from the pole (−a, 0, 0), its points at
    (−a cos φ, b sin φ cos α, b sin φ sin α) with α = 2π (p + ½ (i mod 2))/P, staggered and
    triangulated as the rings of :func:`capped_tube`; the elements' edge midpoints lie on the
    spheroid halfway between their ends in (φ, α). Along the equator an element spans π a/(n + 1)
    axially and 2π b/P around; both shrink towards the poles with the ring radius b sin φ.

    Parameters
    ----------
    semi_major, semi_minor : float
        a > 0 along x̂1 and b > 0 across it (a > b: prolate).
    rings : int
        n ≥ 2 rings between the two poles.
    points_per_ring : int
        P ≥ 3 vertices a ring.

    Returns
    -------
    TriangleMesh
        Outward oriented, 2 P n faces and P n + 2 vertices, centred at the origin.
    """
    a = require_positive("semi_major", semi_major)
    b = require_positive("semi_minor", semi_minor)
    rings = require_int("rings", rings, 2)
    P = require_int("points_per_ring", points_per_ring, 3)
    # the refined grid of _ring_faces: 2n + 1 rings halfway in φ, 4P angles halfway in α
    polar = np.pi * (np.arange(2 * rings + 1) + 1) / (2 * (rings + 1))
    angle = 2.0 * np.pi * np.arange(4 * P) / (4 * P)
    ring_radius = b * np.sin(polar)[:, None]
    grid = np.stack(np.broadcast_arrays(-a * np.cos(polar)[:, None], ring_radius * np.cos(angle),
                                        ring_radius * np.sin(angle)), axis=-1)
    stagger = 2 * (np.arange(rings) % 2)
    ring_vertices = np.stack([ring[k::4] for ring, k in zip(grid[1::2], stagger)])
    vertices = np.concatenate([[[-a, 0.0, 0.0]], ring_vertices.reshape(-1, 3), [[a, 0.0, 0.0]]])
    faces, midpoint_nodes = _ring_faces(rings, P)
    return TriangleMesh(vertices, faces, grid.reshape(-1, 3)[midpoint_nodes])
