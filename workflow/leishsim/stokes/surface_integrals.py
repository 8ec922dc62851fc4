"""Integrals over a surface of curved triangles: whole elements, subdivided elements, and
the parts of a surface on one side of planes.

The element: a 6-node quadratic triangle, its three vertices and the three midpoints of
its edges 01, 12, 20 on the exact surface (the chords' midpoints for flat faces), mapped
from the reference triangle T = {(ξ, η): ξ, η ≥ 0, ξ + η ≤ 1} by

    x(ξ, η) = Σ_k N_k(ξ, η) g_k,   dS = |∂x/∂ξ × ∂x/∂η| dξ dη,

N_k the quadratic Lagrange functions. A density q is linear on each element,
q = Σ_a λ_a q_a with the barycentric λ = (1 − ξ − η, ξ, η), values q_a at the vertices.

Subdivision is in the parametric plane: a (sub-)triangle p (3, 2) of T splits at its edge
midpoints into four children, (0, 01, 20), (01, 1, 12), (20, 12, 2), (01, 12, 20), so that
child c keeps corner c of its parent (a singular corner stays with one child). The
boundary element assembly (:mod:`leishsim.stokes.assembly`) refines towards a pole this
way, the wall force (:mod:`leishsim.dynamics.wall_force`) integrates on uniformly divided
elements, and :func:`region_integral` cuts elements at planes.

Rules: :mod:`leishsim.stokes.quadrature` (barycentric points, weights summing to 1).
"""

from functools import lru_cache

import numpy as np
from numba import njit

from leishsim.stokes.quadrature import triangle_rule


@njit(cache=True, fastmath=False, inline="always")
def element_frame(g, xi, eta):
    """Position and area vector of the quadratic element ``g`` (6, 3) at (ξ, η).

    ``g`` rows: vertices 0, 1, 2, then the midpoints of edges 01, 12, 20. Returns
    (x1, x2, x3, a1, a2, a3) with a = ∂x/∂ξ × ∂x/∂η: the outward normal times the
    area Jacobian for faces ordered counter-clockwise seen from outside.
    """
    l0 = 1.0 - xi - eta
    n = (l0 * (2.0 * l0 - 1.0), xi * (2.0 * xi - 1.0), eta * (2.0 * eta - 1.0),
         4.0 * l0 * xi, 4.0 * xi * eta, 4.0 * eta * l0)
    dxi = (1.0 - 4.0 * l0, 4.0 * xi - 1.0, 0.0, 4.0 * (l0 - xi), 4.0 * eta, -4.0 * eta)
    deta = (1.0 - 4.0 * l0, 0.0, 4.0 * eta - 1.0, -4.0 * xi, 4.0 * xi, 4.0 * (l0 - eta))
    x0 = x1 = x2 = 0.0
    a0 = a1 = a2 = 0.0
    b0 = b1 = b2 = 0.0
    for k in range(6):
        x0 += n[k] * g[k, 0]
        x1 += n[k] * g[k, 1]
        x2 += n[k] * g[k, 2]
        a0 += dxi[k] * g[k, 0]
        a1 += dxi[k] * g[k, 1]
        a2 += dxi[k] * g[k, 2]
        b0 += deta[k] * g[k, 0]
        b1 += deta[k] * g[k, 1]
        b2 += deta[k] * g[k, 2]
    return x0, x1, x2, a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True, fastmath=False, inline="always")
def element_point(g, xi, eta):
    """Position and area Jacobian J = |∂x/∂ξ × ∂x/∂η| of element ``g`` at (ξ, η)."""
    x0, x1, x2, a0, a1, a2 = element_frame(g, xi, eta)
    return x0, x1, x2, np.sqrt(a0 * a0 + a1 * a1 + a2 * a2)


def element_geometry(mesh):
    """The 6-node geometry of every face, shape (m, 6, 3): vertices, then edge midpoints.

    Uses ``mesh.edge_midpoints`` (m, 3, 3) — points on the exact surface halfway along
    the edges 01, 12, 20 — when the mesh has them, else the chord midpoints (flat faces).
    """
    corners = mesh.vertices[mesh.faces]
    midpoints = getattr(mesh, "edge_midpoints", None)
    if midpoints is None:
        midpoints = 0.5 * (corners + np.roll(corners, -1, axis=1))
    return compiled_array(np.concatenate([corners, midpoints], axis=1), np.float64)


def compiled_array(array, dtype):
    """``array`` as the C-contiguous, writeable ``dtype`` array that compiled signatures expect
    (a copy only when needed; meshes hold read-only arrays)."""
    return np.require(array, dtype, ["C_CONTIGUOUS", "WRITEABLE", "ALIGNED"])


@njit(cache=True, fastmath=False)
def element_samples(geometry, bary, weights):
    """A Gauss rule on every whole element: points (m, q, 3) and weights (m, q, 3).

    ``samples[e, q, a] = ½ w_q J(ξ_q, η_q) λ_a(ξ_q, η_q)``, so that
    ``∫_e f λ_a dS ≈ Σ_q samples[e, q, a] f(points[e, q])``. Computed once per mesh,
    not once per collocation point.
    """
    m = geometry.shape[0]
    points = np.empty((m, weights.shape[0], 3))
    samples = np.empty((m, weights.shape[0], 3))
    for e in range(m):
        for q in range(weights.shape[0]):
            xi = bary[q, 1]
            eta = bary[q, 2]
            points[e, q, 0], points[e, q, 1], points[e, q, 2], jac = element_point(geometry[e], xi, eta)
            w = 0.5 * weights[q] * jac
            samples[e, q, 0] = w * (1.0 - xi - eta)
            samples[e, q, 1] = w * xi
            samples[e, q, 2] = w * eta
    return points, samples


@njit(cache=True, fastmath=False)
def vertex_moments(geometry, faces, n_vertices, bary, weights):
    """∫ λ_a dS, ∫ λ_a y dS and ∫ λ_a n dS for every vertex a: (n,), (n, 3), (n, 3)."""
    area = np.zeros(n_vertices)
    position = np.zeros((n_vertices, 3))
    normal = np.zeros((n_vertices, 3))
    for e in range(faces.shape[0]):
        for q in range(weights.shape[0]):
            xi = bary[q, 1]
            eta = bary[q, 2]
            x0, x1, x2, a0, a1, a2 = element_frame(geometry[e], xi, eta)
            jac = np.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
            shape = (1.0 - xi - eta, xi, eta)
            for k in range(3):
                v = faces[e, k]
                w = 0.5 * weights[q] * shape[k]
                area[v] += w * jac
                position[v, 0] += w * jac * x0
                position[v, 1] += w * jac * x1
                position[v, 2] += w * jac * x2
                normal[v, 0] += w * a0
                normal[v, 1] += w * a1
                normal[v, 2] += w * a2
    return area, position, normal


@njit(cache=True, fastmath=False, inline="always")
def split_in_place(stack, top):
    """Replace the parametric triangle ``stack[top]`` (3, 2) by its four children (module
    docstring: child c keeps corner c) in ``stack[top:top + 4]``."""
    p00, p01, p10, p11, p20, p21 = (stack[top, 0, 0], stack[top, 0, 1], stack[top, 1, 0], stack[top, 1, 1],
                                    stack[top, 2, 0], stack[top, 2, 1])
    v = ((p00, p01), (p10, p11), (p20, p21),
         (0.5 * (p00 + p10), 0.5 * (p01 + p11)),
         (0.5 * (p10 + p20), 0.5 * (p11 + p21)),
         (0.5 * (p20 + p00), 0.5 * (p21 + p01)))
    children = ((0, 3, 5), (3, 1, 4), (5, 4, 2), (3, 4, 5))
    for c in range(4):
        for k in range(3):
            stack[top + c, k, 0] = v[children[c][k]][0]
            stack[top + c, k, 1] = v[children[c][k]][1]


def split_triangle(p):
    """The four children (each (3, 2)) of the parametric triangle p (3, 2), child c keeping corner c."""
    stack = np.empty((4, 3, 2))
    stack[0] = p
    split_in_place(stack, 0)
    return list(stack)


@lru_cache(maxsize=None)
def composite_rule(level, degree=5):
    """The Gauss rule of ``degree`` on each of the 4^level equal parts of the reference
    triangle: barycentric points (p, 3) and weights (p,) summing to 1, as
    :func:`leishsim.stokes.quadrature.triangle_rule` gives for the whole triangle."""
    parts = [np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])]
    for _ in range(level):
        parts = [child for p in parts for child in split_triangle(p)]
    bary, weights = triangle_rule(degree)
    local = np.concatenate([bary @ p for p in parts])
    rule = np.ascontiguousarray(np.column_stack([1.0 - local.sum(axis=1), local]))
    return rule, np.tile(weights, len(parts)) / len(parts)


#: Subdivision depth of the elements that a cutting plane crosses: the part of a
#: crossed leaf assigned to the wrong side shrinks by half per level.
CUT_DEPTH = 10
#: the points of a (sub-)triangle, barycentric, tested against the planes: its corners,
#: edge midpoints and centroid
_CUT_TESTS = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0],
                       [0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5], [1 / 3, 1 / 3, 1 / 3]])


@njit(cache=True, fastmath=False)
def _inside(g, xi, eta, points, normals):
    """Whether the element point (ξ, η) has (y − p_j)·n_j < 0 for every plane j, and its Jacobian."""
    x0, x1, x2, jac = element_point(g, xi, eta)
    for j in range(points.shape[0]):
        if (x0 - points[j, 0]) * normals[j, 0] + (x1 - points[j, 1]) * normals[j, 1] \
                + (x2 - points[j, 2]) * normals[j, 2] >= 0.0:
            return False, jac
    return True, jac


@njit(cache=True, fastmath=False)
def _region_integral(geometry, faces, density, points, normals, bary, weights, tests, max_depth):
    """∫ q dS over the part of the surface with (y − p_j)·n_j < 0 for every j, shape (3,).

    q is linear on each element from its vertex values ``density`` (n, 3). Elements
    (and sub-elements) with test points inside and outside the region are split into
    four, to ``max_depth`` levels; at the deepest level each Gauss point is decided.
    """
    total = np.zeros(3)
    stack = np.empty((1 + 3 * max_depth, 3, 2))
    levels = np.empty(1 + 3 * max_depth, dtype=np.int64)
    for e in range(faces.shape[0]):
        g = geometry[e]
        stack[0] = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
        levels[0] = 0
        top = 1
        while top > 0:
            top -= 1
            p = stack[top].copy()
            level = levels[top]
            inner = outer = 0
            for t in range(tests.shape[0]):
                xi = tests[t, 0] * p[0, 0] + tests[t, 1] * p[1, 0] + tests[t, 2] * p[2, 0]
                eta = tests[t, 0] * p[0, 1] + tests[t, 1] * p[1, 1] + tests[t, 2] * p[2, 1]
                inside, _ = _inside(g, xi, eta, points, normals)
                if inside:
                    inner += 1
                else:
                    outer += 1
            if inner == 0:
                continue
            if outer > 0 and level < max_depth:
                split_in_place(stack, top)
                for c in range(4):
                    levels[top + c] = level + 1
                top += 4
                continue
            det = abs((p[1, 0] - p[0, 0]) * (p[2, 1] - p[0, 1]) - (p[2, 0] - p[0, 0]) * (p[1, 1] - p[0, 1]))
            for q in range(weights.shape[0]):
                xi = bary[q, 0] * p[0, 0] + bary[q, 1] * p[1, 0] + bary[q, 2] * p[2, 0]
                eta = bary[q, 0] * p[0, 1] + bary[q, 1] * p[1, 1] + bary[q, 2] * p[2, 1]
                inside, jac = _inside(g, xi, eta, points, normals)
                if outer > 0 and not inside:
                    continue
                w = 0.5 * det * weights[q] * jac
                l0 = 1.0 - xi - eta
                for i in range(3):
                    total[i] += w * (l0 * density[faces[e, 0], i] + xi * density[faces[e, 1], i]
                                     + eta * density[faces[e, 2], i])
    return total


def region_integral(mesh, density, points, normals):
    """∫ q dS over the part of ``mesh`` where (y − p_j)·n_j < 0 for every plane j, shape (3,).

    ``density`` (n, 3): vertex values of q, linear on each curved element; ``points``,
    ``normals`` (k, 3): a point and a normal of each plane (k ≥ 1). Elements that a plane
    crosses are cut by subdivision (:data:`CUT_DEPTH` levels), each a degree-5 rule.
    """
    bary, weights = triangle_rule(5)
    points, normals = np.atleast_2d(np.asarray(points, dtype=float)), np.atleast_2d(np.asarray(normals, dtype=float))
    return _region_integral(element_geometry(mesh), np.ascontiguousarray(mesh.faces, dtype=np.int64),
                            np.ascontiguousarray(density, dtype=float), np.ascontiguousarray(points),
                            np.ascontiguousarray(normals), bary, weights, _CUT_TESTS, CUT_DEPTH)
