"""Single-layer boundary element matrix on a triangulated surface, Stokeslet or Blakelet.

Discretisation (the element type, chosen on measured accuracy per cost):

- geometry: 6-node quadratic triangles, the three vertices and three edge midpoints
  of each face on the exact surface (flat triangles when the midpoints are the
  chords' midpoints); the map from the reference triangle is
  ``x(ξ, η) = Σ_k N_k(ξ, η) g_k`` with the quadratic Lagrange functions N_k;
- density: continuous and linear on each element, ``q(ξ, η) = Σ_a λ_a q_a`` with the
  barycentric λ_a, unknowns q_a at the vertices;
- collocation at the vertices.

Why: a vertex-based density has half as many unknowns as one constant per face on
a closed triangulation, so the dense LU, the cost that grows fastest, is eight times
cheaper; and with the same unknowns and the same run time, curved geometry is 30 to
300 times more accurate than flat faces, whose O(h²) inscribed-polyhedron error
dominates (``tests/benchmarks/bem_elements.py``, 320 elements: sphere rotation 1.5e-2
flat, 4.7e-4 curved; spheroid r = 3.14 axial drag 5.4e-3 against 3.5e-5; sphere at
h/a = 1.54 parallel drag 8.9e-3 against 1.1e-4). A quadratic density would need four
times the unknowns (64 times the LU) for the study's cell.

With µ = 1 the matrix is

    A[3c + i, 3a + j] = (1/8π) ∫_S G_ij(x_c, y) λ_a(y) dS(y),

so that ``A @ q`` is the velocity at the collocation points of the single layer of
force density q (the force per area the surface exerts on the fluid).

The Blakelet's matrix is the sum of two parts: the Stokeslet's, singular at x_c, and the
wall image's (Blakelet − Stokeslet), whose pole is the image x_c* = (−x_c1, x_c2, x_c3) of
the collocation point in the wall x̂1 = 0. The Stokeslet's part depends on the surface
alone, not on where it is (S(R r) = R S(r) Rᵀ), so a rigid surface moved about near the
wall keeps it and assembles only the image part (``SingleLayer.near_wall``).

Integration of each (collocation point, element) pair, with the distance d from x_c to
the element's centroid:

- Stokeslet: the element holding x_c as a vertex takes the Duffy rule at that vertex;
  a (sub-)element whose centroid lies within ``near_factor`` × its size of x_c is split
  into four at its parametric edge midpoints, recursively to ``max_depth``; every other
  (sub-)element a symmetric Gauss rule, of lower degree for whole elements farther than
  ``far_factor`` × their size.
- Wall image, with d* the distance from x_c* to the centroid: where the two poles are close
  on the scale of the element or of their distance from it, d* < ``joint_factor`` × size or
  d* < ``joint_ratio`` × d, the element takes the Stokeslet's points (by d, as above), and
  on the element at x_c the subdivision towards x_c* as well. There the two parts are large
  and nearly cancel (the Blakelet vanishes on the wall), and on the same points so do their
  quadrature errors: on a tube 0.003 above the wall (tests/validation/test_resistance.py)
  the image on its own points wherever d* ≥ 2 sizes was 21 times less accurate than on the
  Stokeslet's, 1.7e-3 against 8.0e-5, the far pairs of points near the wall (d* ≈ d, where
  both parts take the far rule) included. Elsewhere the image, smooth on the scale of d*,
  takes its own points: the rule of ``degree`` within ``image_far_factor`` × size of x_c*
  and the far rule beyond (at 10 sizes its error is far below that of the Stokeslet's own
  far rule at 5). Putting every element within 10 sizes of x_c* on the Stokeslet's points
  instead (joint_factor = image_far_factor = 10) subdivides towards x_c for points several
  sizes above the wall, at no gain: against a converged quadrature, on the paper's cell, the
  rules here are as accurate, largest error 4.4e-5 in U and 2.4e-5 in Ω at the gaps of its
  runs (0.02 to 0.5; 4.5e-5 and 2.8e-5 that way) and 1.1e-4 and 3.7e-4 at 0.004 above
  contact (1.0e-4 and 3.8e-4), and the image takes a third less time at the runs' gaps
  and a quarter less near contact (0.094 s against 0.145 s over eight configurations, and
  0.117 s against 0.160 s; one thread, tests/benchmarks/image_quadrature.py, 2026-12-24).

How it runs: the rule of every pair is decided first (``_pair_rules``). The pairs on a
whole-element Gauss rule, about 97 % of them for the study's cell, are integrated a block
of 32 collocation points at a time: the kernel at one quadrature point for the whole
block, from scalars (``*_components`` of leishsim.stokes.kernels), which the compiler
turns into vector instructions; the few pairs that need subdivision or Duffy's rule are
integrated one by one. The block form made the wall image of the study's cell 2.6 times
faster far from the wall and 1.6-1.9 times at a gap of 0.05, with the same values to
round-off (measured against the pair-by-pair loop of commit 28d0377, one thread).
"""

import numpy as np
from numba import njit, prange, types

from leishsim.stokes.kernels import stokeslet_components, stokeslet_into, wall_image_components, wall_image_into
from leishsim.stokes.quadrature import duffy_rule, triangle_rule
from leishsim.stokes.surface_integrals import (compiled_array, element_geometry, element_point, element_samples,
                                               split_in_place)

#: Integration settings: Duffy with ``duffy_points``² points at the pole; subdivision
#: while distance < ``near_factor`` × size, to ``max_depth``; the rule of ``degree``
#: up to ``far_factor`` × size and of ``far_degree`` beyond; the wall image on the
#: Stokeslet's points where its pole is nearer than ``joint_factor`` × size, on the rule
#: of ``degree`` up to ``image_far_factor`` × size and of ``far_degree`` beyond.
DEFAULT_QUADRATURE = {"degree": 5, "far_degree": 2, "far_factor": 5.0, "duffy_points": 8,
                      "near_factor": 1.0, "max_depth": 6, "joint_factor": 2.0, "joint_ratio": 1.5,
                      "image_far_factor": 10.0}

_STACK_SIZE = 64  # depth-first subdivision holds at most 1 + 3 · max_depth entries

# The helpers called once per quadrature point are inlined by Numba (inline="always") down to
# the kernel: a call of a separately compiled function is opaque to the compiler, and inlining
# makes the whole assembly about twice as fast (tests/benchmarks/bem_solve.py). Those called
# once per (sub-)element are not, which keeps the first compilation at about 25 s.


#: The kernels the assembly integrates, by the number its compiled loops take (``kind``):
#: called by name, so that Numba inlines them (see leishsim.stokes.kernels). The Blakelet
#: is the sum of the two.
KERNEL_KINDS = {"stokeslet": 0, "wall_image": 1}
KERNELS = (*KERNEL_KINDS, "blakelet")


@njit(cache=True, fastmath=False, error_model="numpy", inline="always")
def _kernel(kind, x, y, G):
    """G = the velocity kernel ``kind`` (0 Stokeslet, 1 wall image) at (x, y), written into G."""
    if kind == 1:
        wall_image_into(x, y, G)
    else:
        stokeslet_into(x, y, G)


@njit(cache=True, fastmath=False, error_model="numpy", inline="always")
def _add_point(kind, xc, g, xi, eta, weight, y, G, out):
    """out[a] += weight · J · λ_a · G(x_c, x(ξ, η)) for the three vertices a.

    ``y`` (3,) and ``G`` (3, 3) are scratch space, so that the hot loop allocates nothing.
    """
    y[0], y[1], y[2], jac = element_point(g, xi, eta)
    _kernel(kind, xc, y, G)
    shape = (1.0 - xi - eta, xi, eta)
    for a in range(3):
        w = weight * jac * shape[a]
        for i in range(3):
            for j in range(3):
                out[a, i, j] += w * G[i, j]


@njit(cache=True, fastmath=False, error_model="numpy")
def _regular(kind, xc, g, p, bary, weights, y, G, out):
    """Gauss rule on the parametric sub-triangle with corners p (3, 2)."""
    det = abs((p[1, 0] - p[0, 0]) * (p[2, 1] - p[0, 1]) - (p[2, 0] - p[0, 0]) * (p[1, 1] - p[0, 1]))
    for q in range(weights.shape[0]):
        xi = bary[q, 0] * p[0, 0] + bary[q, 1] * p[1, 0] + bary[q, 2] * p[2, 0]
        eta = bary[q, 0] * p[0, 1] + bary[q, 1] * p[1, 1] + bary[q, 2] * p[2, 1]
        _add_point(kind, xc, g, xi, eta, 0.5 * det * weights[q], y, G, out)


@njit(cache=True, fastmath=False, error_model="numpy")
def _duffy(kind, xc, g, p, singular, uv, weights, y, G, out):
    """Duffy rule on the parametric sub-triangle p (3, 2), singular at its corner ``singular``."""
    s0, s1 = p[singular, 0], p[singular, 1]
    a0, a1 = p[(singular + 1) % 3, 0], p[(singular + 1) % 3, 1]
    b0, b1 = p[(singular + 2) % 3, 0], p[(singular + 2) % 3, 1]
    det = abs((a0 - s0) * (b1 - a1) - (a1 - s1) * (b0 - a0))
    for q in range(weights.shape[0]):
        u = uv[q, 0]
        w = uv[q, 1]
        xi = s0 + u * (a0 - s0) + u * w * (b0 - a0)
        eta = s1 + u * (a1 - s1) + u * w * (b1 - a1)
        _add_point(kind, xc, g, xi, eta, det * weights[q], y, G, out)


@njit(cache=True, fastmath=False, error_model="numpy", inline="always")
def _distance(c0, c1, c2, xc, direct, image):
    """Distance from the point c to x_c (if ``direct``) and to its wall image (if ``image``)."""
    distance = np.inf
    if direct:
        distance = np.sqrt((c0 - xc[0]) ** 2 + (c1 - xc[1]) ** 2 + (c2 - xc[2]) ** 2)
    if image:
        distance = min(distance, np.sqrt((c0 + xc[0]) ** 2 + (c1 - xc[1]) ** 2 + (c2 - xc[2]) ** 2))
    return distance


@njit(cache=True, fastmath=False, error_model="numpy")
def _is_near(g, p, xc, direct, image, near_factor):
    """Whether x_c (if ``direct``) or its wall image (if ``image``) lies within
    near_factor × size of the centroid of the parametric sub-triangle p (3, 2);
    size is the longest of the chords between its corners."""
    a0, a1, a2, _ = element_point(g, p[0, 0], p[0, 1])
    b0, b1, b2, _ = element_point(g, p[1, 0], p[1, 1])
    c0, c1, c2, _ = element_point(g, p[2, 0], p[2, 1])
    size = np.sqrt(max((a0 - b0) ** 2 + (a1 - b1) ** 2 + (a2 - b2) ** 2,
                       (b0 - c0) ** 2 + (b1 - c1) ** 2 + (b2 - c2) ** 2,
                       (c0 - a0) ** 2 + (c1 - a1) ** 2 + (c2 - a2) ** 2))
    distance = _distance((a0 + b0 + c0) / 3.0, (a1 + b1 + c1) / 3.0, (a2 + b2 + c2) / 3.0, xc, direct, image)
    return distance < near_factor * size


@njit(cache=True, fastmath=False, error_model="numpy")
def integrate_element(kind, xc, g, singular, bary, weights, uv, duffy_weights,
                      near_factor, max_depth, stack, depth, corner, y, G, out):
    """∫ G(x_c, y) λ_a(y) dS(y) over one element, added to out[a] (3, 3, 3).

    ``singular`` is the element corner at x_c (0, 1, 2) or −1; a part is refined while
    x_c or, for the wall image (``kind`` 1), x_c* is near. Depth-first adaptive
    subdivision in the parametric plane (see the module docstring); ``stack`` (s, 3, 2),
    ``depth`` and ``corner`` (s,), ``y`` (3,) and ``G`` (3, 3) are scratch space.
    """
    stack[0, 0, 0], stack[0, 0, 1] = 0.0, 0.0
    stack[0, 1, 0], stack[0, 1, 1] = 1.0, 0.0
    stack[0, 2, 0], stack[0, 2, 1] = 0.0, 1.0
    depth[0] = 0
    corner[0] = singular
    top = 1
    while top > 0:
        top -= 1
        p = stack[top]
        level = depth[top]
        s = corner[top]
        # the part at x_c itself is refined only for the wall image: Duffy takes the pole
        if level < max_depth and _is_near(g, p, xc, s < 0, kind == 1, near_factor):
            # child c keeps corner c of its parent, so it inherits the singular corner
            split_in_place(stack, top)
            for c in range(4):
                depth[top + c] = level + 1
                corner[top + c] = s if c == s else -1
            top += 4
        elif s >= 0:
            _duffy(kind, xc, g, p, s, uv, duffy_weights, y, G, out)
        else:
            _regular(kind, xc, g, p, bary, weights, y, G, out)


#: How a (collocation point, element) pair is integrated (module docstring): the far rule,
#: the rule of ``degree``, or subdivision and Duffy (``integrate_element``).
FAR, REGULAR, REFINED = 0, 1, 2

_BLOCK = 32  # collocation points per pass of the vectorised loop: its sums stay in cache


@njit(cache=True, fastmath=False, error_model="numpy")
def _pair_rules(kind, nodes, faces, centres, sizes, far_factor, near_factor, joint_factor, joint_ratio,
                image_far_factor):
    """The rule of every pair, shape (m, n) int8: element e, collocation point c."""
    n = nodes.shape[0]
    m = faces.shape[0]
    x = np.ascontiguousarray(nodes.T)
    rules = np.empty((m, n), np.int8)
    for e in range(m):
        z0, z1, z2 = centres[e, 0], centres[e, 1], centres[e, 2]
        far = (far_factor * sizes[e]) ** 2
        regular = (near_factor * sizes[e]) ** 2
        joint = (joint_factor * sizes[e]) ** 2
        image_far = (image_far_factor * sizes[e]) ** 2
        ratio = joint_ratio ** 2
        for c in range(n):
            lateral = (x[1, c] - z1) ** 2 + (x[2, c] - z2) ** 2
            direct = (x[0, c] - z0) ** 2 + lateral
            mirrored = (x[0, c] + z0) ** 2 + lateral
            if kind == 1 and mirrored >= joint and mirrored >= ratio * direct:
                rule = FAR if mirrored >= image_far else REGULAR  # the image on its own points
            elif c == faces[e, 0] or c == faces[e, 1] or c == faces[e, 2]:
                rule = REFINED  # the element at x_c: Duffy
            elif direct >= far:
                rule = FAR
            elif direct >= regular:
                rule = REGULAR
            else:
                rule = REFINED
            rules[e, c] = rule
    return rules


@njit(cache=True, fastmath=False, error_model="numpy", inline="always")
def _store_column(K, c, g, keep):
    """K[:, c] = the nine components g if ``keep``, else 0 (unrolled by hand: a tuple
    indexed by a loop variable would keep the loop out of vector registers)."""
    K[0, c] = g[0] if keep else 0.0
    K[1, c] = g[1] if keep else 0.0
    K[2, c] = g[2] if keep else 0.0
    K[3, c] = g[3] if keep else 0.0
    K[4, c] = g[4] if keep else 0.0
    K[5, c] = g[5] if keep else 0.0
    K[6, c] = g[6] if keep else 0.0
    K[7, c] = g[7] if keep else 0.0
    K[8, c] = g[8] if keep else 0.0


@njit(cache=True, fastmath=False, error_model="numpy", inline="always")
def _add_rule_on_block(kind, x, rules, rule, points, samples, vertices, K, sums):
    """sums[v_a, (3i + j) · B + c] += Σ_q samples[q, a] G_ij(x_c, points[q]) over one
    element's rule points, for the block's B collocation points c (x (3, B)) whose pair
    takes ``rule``.

    ``points`` (q, 3), ``samples`` (q, 3) and ``vertices`` (3,) are the element's; ``K``
    (9, B) is scratch, allocated by the caller's loop (so that the compiler knows it
    aliases nothing). The loops over c hold no branch but a select, which the compiler
    turns into vector instructions; each vertex's addition runs over all 9 B components at
    once, one long loop rather than nine short ones.
    """
    block = x.shape[1]
    width = 9 * block
    flat = K.reshape(width)
    for q in range(points.shape[0]):
        y0, y1, y2 = points[q, 0], points[q, 1], points[q, 2]
        for c in range(block):
            if kind == 1:
                g = wall_image_components(x[0, c], x[1, c], x[2, c], y0, y1, y2)
            else:
                g = stokeslet_components(x[0, c] - y0, x[1, c] - y1, x[2, c] - y2)
            _store_column(K, c, g, rules[c] == rule)
        for a in range(3):
            row = sums[vertices[a]]
            w = samples[q, a]
            for kc in range(width):
                row[kc] += w * flat[kc]


_F1, _F2, _F3 = types.float64[::1], types.float64[:, ::1], types.float64[:, :, ::1]
_ASSEMBLE_SIGNATURE = _F2(types.int64, _F2, types.int64[:, ::1], _F3, _F2, _F1, _F2, _F1, _F2, _F1,
                          types.float64, _F2, _F1, types.float64, types.int64, types.float64, types.float64,
                          types.float64)


# an explicit signature, the kernel chosen by number: compiled once and cached
@njit(_ASSEMBLE_SIGNATURE, parallel=True, cache=True, fastmath=False, error_model="numpy")
def _assemble(kind, nodes, faces, geometry, centres, sizes, bary, weights, uv, duffy_weights,
              far_factor, far_bary, far_weights, near_factor, max_depth, joint_factor, joint_ratio, image_far_factor):
    n = nodes.shape[0]
    m = faces.shape[0]
    A = np.zeros((3 * n, 3 * n))
    rules = _pair_rules(kind, nodes, faces, centres, sizes, far_factor, near_factor, joint_factor, joint_ratio,
                        image_far_factor)
    far_points, far_samples = element_samples(geometry, far_bary, far_weights)
    points, samples = element_samples(geometry, bary, weights)
    # Pairs on a fixed rule, most of them: a block of collocation points at a time, the
    # kernel at one rule point for the whole block, so that the loops run in vector registers.
    for b in prange((n + _BLOCK - 1) // _BLOCK):
        first = b * _BLOCK
        block = min(n, first + _BLOCK) - first
        x = np.ascontiguousarray(nodes[first:first + block].T)
        sums = np.zeros((n, 9 * block))
        K = np.empty((9, block))
        for e in range(m):
            far = near = False  # a rule no pair of the block takes is skipped
            for c in range(block):
                far = far or rules[e, first + c] == FAR
                near = near or rules[e, first + c] == REGULAR
            if far:
                _add_rule_on_block(kind, x, rules[e, first:first + block], FAR, far_points[e], far_samples[e],
                                   faces[e], K, sums)
            if near:
                _add_rule_on_block(kind, x, rules[e, first:first + block], REGULAR, points[e], samples[e],
                                   faces[e], K, sums)
        for c in range(block):
            for a in range(n):
                for i in range(3):
                    for j in range(3):
                        A[3 * (first + c) + i, 3 * a + j] = sums[a, (3 * i + j) * block + c]
    # The pairs that need subdivision or Duffy's rule, a few per collocation point
    for c in prange(n):
        xc = nodes[c].copy()
        out = np.zeros((3, 3, 3))
        y = np.empty(3)
        G = np.empty((3, 3))
        stack = np.empty((_STACK_SIZE, 3, 2))
        depth = np.empty(_STACK_SIZE, np.int64)
        corner = np.empty(_STACK_SIZE, np.int64)
        for e in range(m):
            if rules[e, c] != REFINED:
                continue
            out[:] = 0.0
            singular = -1
            for k in range(3):
                if faces[e, k] == c:
                    singular = k
            integrate_element(kind, xc, geometry[e], singular, bary, weights, uv, duffy_weights,
                              near_factor, max_depth, stack, depth, corner, y, G, out)
            for a in range(3):
                col = 3 * faces[e, a]
                for i in range(3):
                    for j in range(3):
                        A[3 * c + i, col + j] += out[a, i, j]
    A /= 8.0 * np.pi  # in place: the same quotients without a second matrix
    return A


def quadrature_arrays(quadrature=None):
    """Rule arrays for the assembly from a settings dict (see ``DEFAULT_QUADRATURE``)."""
    settings = {**DEFAULT_QUADRATURE, **(quadrature or {})}
    unknown = set(settings) - set(DEFAULT_QUADRATURE)
    if unknown:
        raise ValueError(f"unknown quadrature settings {sorted(unknown)}; known: {sorted(DEFAULT_QUADRATURE)}")
    if not 0 <= settings["max_depth"] <= (_STACK_SIZE - 1) // 3:
        raise ValueError(f"quadrature max_depth must lie in [0, {(_STACK_SIZE - 1) // 3}]")
    if not settings["far_factor"] >= settings["near_factor"]:
        raise ValueError("quadrature far_factor must be at least near_factor")
    if not 0 < settings["joint_factor"] <= settings["image_far_factor"]:
        raise ValueError("quadrature joint_factor must be positive and at most image_far_factor")
    if not settings["joint_ratio"] >= 1:
        raise ValueError("quadrature joint_ratio must be at least 1 (x_c* is never nearer an element than x_c)")
    bary, weights = triangle_rule(settings["degree"])
    far_bary, far_weights = triangle_rule(settings["far_degree"])
    uv, duffy_weights = duffy_rule(settings["duffy_points"])
    return (compiled_array(bary, np.float64), weights, compiled_array(uv, np.float64), duffy_weights,
            float(settings["far_factor"]), compiled_array(far_bary, np.float64), far_weights,
            float(settings["near_factor"]), int(settings["max_depth"]), float(settings["joint_factor"]),
            float(settings["joint_ratio"]), float(settings["image_far_factor"]))


def _compiled_mesh(mesh):
    """(nodes (n, 3), faces (m, 3), geometry (m, 6, 3), centroids (m, 3), sizes (m,)) of ``mesh``
    for the compiled loops: an element's size is the longest of the chords between its corners."""
    geometry = element_geometry(mesh)
    corners = geometry[:, :3]
    centres = np.ascontiguousarray(corners.mean(axis=1))
    sizes = np.linalg.norm(corners - np.roll(corners, -1, axis=1), axis=2).max(axis=1)
    return compiled_array(mesh.vertices, np.float64), compiled_array(mesh.faces, np.int64), geometry, centres, sizes


def pair_rules(mesh, *, kernel, quadrature=None):
    """The rule of every (element, collocation point) pair of ``mesh``, shape (m, n) int8:
    :data:`FAR`, :data:`REGULAR` or :data:`REFINED` (module docstring); ``kernel`` is
    "stokeslet" or "wall_image"."""
    nodes, faces, _, centres, sizes = _compiled_mesh(mesh)
    (_, _, _, _, far_factor, _, _, near_factor, _, joint_factor, joint_ratio,
     image_far_factor) = quadrature_arrays(quadrature)
    return _pair_rules(KERNEL_KINDS[kernel], nodes, faces, centres, sizes, far_factor, near_factor, joint_factor,
                       joint_ratio, image_far_factor)


def single_layer_matrix(mesh, *, kernel, quadrature=None):
    """Single-layer matrix A (3n, 3n) on the vertices of ``mesh``, see the module docstring.

    Parameters
    ----------
    mesh : object with ``vertices`` (n, 3), ``faces`` (m, 3) and optionally ``edge_midpoints``
    kernel : "stokeslet" (free space), "wall_image" (the wall's part of the Blakelet, wall
        x̂1 = 0) or "blakelet" (their sum)
    quadrature : dict, optional
        Overrides of ``DEFAULT_QUADRATURE``.
    """
    if kernel not in KERNELS:
        raise ValueError(f"the assembly knows the kernels {list(KERNELS)}, not {kernel!r}")
    if kernel == "blakelet":
        return (single_layer_matrix(mesh, kernel="stokeslet", quadrature=quadrature)
                + single_layer_matrix(mesh, kernel="wall_image", quadrature=quadrature))
    return _assemble(KERNEL_KINDS[kernel], *_compiled_mesh(mesh), *quadrature_arrays(quadrature))
