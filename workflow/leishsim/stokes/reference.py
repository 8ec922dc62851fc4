"""Slow, obvious NumPy references of the fast Stokes code, used only by tests and benchmarks.

Kernels are written in tensor notation with ``np.einsum`` straight from the image
system of Blake (1971), independently of the loop code in
:mod:`leishsim.stokes.kernels`, whose docstrings give the formulas and
normalisation. They broadcast: ``x`` and ``y`` of shape (..., 3) give G (..., 3, 3)
and the pressure P (..., 3), with p = P_j F_j / 8π for a point force F (the tests'
check that G solves the Stokes equations, ∇²G_ij = ∂_i P_j). The wall is x̂1 = 0
(index 0).

:func:`single_layer_matrix` re-implements the assembly of
:mod:`leishsim.stokes.assembly` with these kernels: the same discretisation and the
same quadrature decisions, vectorised over the quadrature points of the far elements.
"""

import numpy as np

from leishsim.stokes.assembly import quadrature_arrays
from leishsim.stokes.surface_integrals import element_geometry, split_triangle

IDENTITY = np.eye(3)
WALL_REFLECTION = np.diag([-1.0, 1.0, 1.0])


def _separation(x, y):
    r = np.asarray(x, float) - np.asarray(y, float)
    return r, np.linalg.norm(r, axis=-1)[..., None]


def stokeslet(x, y):
    r, d = _separation(x, y)
    return IDENTITY / d[..., None] + np.einsum("...i,...j->...ij", r, r) / d[..., None] ** 3


def stokeslet_pressure(x, y):
    """P_j = 2 r_j / r³."""
    r, d = _separation(x, y)
    return 2.0 * r / d**3


def _stokeslet_gradient(R, d):
    """``∂_l S_in(R)`` as an array [..., i, n, l]."""
    d = d[..., None, None]
    return (
        -np.einsum("in,...l->...inl", IDENTITY, R)
        + np.einsum("il,...n->...inl", IDENTITY, R)
        + np.einsum("nl,...i->...inl", IDENTITY, R)
    ) / d**3 - 3.0 * np.einsum("...i,...n,...l->...inl", R, R, R) / d**5


def _source_dipole(R, d):
    """``D_il = ∂_l (R_i/|R|³)`` as an array [..., i, l]."""
    d = d[..., None]
    return IDENTITY / d**3 - 3.0 * np.einsum("...i,...l->...il", R, R) / d**5


def _image(x, y):
    """R = x − y*, |R| and the pole height h, broadcast."""
    y = np.asarray(y, float)
    R, d = _separation(x, y @ WALL_REFLECTION)
    return R, d, y[..., 0]


def wall_image(x, y):
    """Blakelet − Stokeslet: the image Stokeslet, source dipole and Stokeslet doublet."""
    R, d, h = _image(x, y)
    h = h[..., None, None]
    inner = h * _source_dipole(R, d) - _stokeslet_gradient(R, d)[..., :, 0, :]  # [..., i, l]
    correction = 2.0 * h * np.einsum("jl,...il->...ij", WALL_REFLECTION, inner)
    return -stokeslet(R, 0.0 * R) + correction


def blakelet(x, y):
    return stokeslet(x, y) + wall_image(x, y)


def blakelet_pressure(x, y):
    """P_j = 2r_j/r³ − 2R_j/R³ − 4h M_jl ∂_l(R_0/R³): the image Stokeslet's and the doublet's
    pressures (the source dipole carries none)."""
    R, d, h = _image(x, y)
    pressure_gradient = 2.0 * (IDENTITY[0] / d**3 - 3.0 * R[..., :1] * R / d**5)  # ∂_l P^S_0(R)
    return (
        stokeslet_pressure(x, y)
        - stokeslet_pressure(R, 0.0 * R)
        - 2.0 * h[..., None] * pressure_gradient @ WALL_REFLECTION
    )


# ---- assembly ------------------------------------------------------------------------

_REFERENCE_KERNELS = {"stokeslet": stokeslet, "wall_image": wall_image}
_WHOLE = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])


def _element_map(g, xi, eta):
    """Quadratic element map: positions (..., 3) and area Jacobians (...) at (ξ, η)."""
    l0 = 1.0 - xi - eta
    shapes = np.stack([l0 * (2 * l0 - 1), xi * (2 * xi - 1), eta * (2 * eta - 1),
                       4 * l0 * xi, 4 * xi * eta, 4 * eta * l0], axis=-1)
    d_xi = np.stack([1 - 4 * l0, 4 * xi - 1, 0 * xi, 4 * (l0 - xi), 4 * eta, -4 * eta], axis=-1)
    d_eta = np.stack([1 - 4 * l0, 0 * xi, 4 * eta - 1, -4 * xi, 4 * xi, 4 * (l0 - eta)], axis=-1)
    positions = np.einsum("...k,...ki->...i", shapes, g)
    jacobians = np.linalg.norm(np.cross(np.einsum("...k,...ki->...i", d_xi, g),
                                        np.einsum("...k,...ki->...i", d_eta, g)), axis=-1)
    return positions, jacobians


def _rule_points(p, bary, weights):
    """Gauss points (ξ, η) and parametric weights on the sub-triangle p (3, 2)."""
    det = abs(np.linalg.det(np.array([p[1] - p[0], p[2] - p[0]])))
    points = bary @ p
    return points[:, 0], points[:, 1], 0.5 * det * weights


def _duffy_points(p, singular, uv, duffy_weights):
    s, a, b = p[singular], p[(singular + 1) % 3], p[(singular + 2) % 3]
    det = abs(np.linalg.det(np.array([a - s, b - a])))
    u, w = uv[:, 0:1], uv[:, 1:2]
    points = s + u * (a - s) + u * w * (b - a)
    return points[:, 0], points[:, 1], det * duffy_weights


def _near(g, p, poles, near_factor):
    corners, _ = _element_map(g, p[:, 0], p[:, 1])
    size = np.linalg.norm(corners - np.roll(corners, -1, axis=0), axis=1).max()
    return any(np.linalg.norm(corners.mean(axis=0) - pole) < near_factor * size for pole in poles)


def _element_points(g, p, singular, xc, image, depth, rules):
    """Quadrature points (ξ, η, weight) of one element by the same recursion as the fast code:
    refined while x_c (not on the part at x_c) or, with ``image``, x_c* is near."""
    bary, weights, uv, duffy_weights, _, _, _, near_factor, max_depth, _, _, _ = rules
    poles = ([xc] if singular < 0 else []) + ([WALL_REFLECTION @ xc] if image else [])
    if depth < max_depth and _near(g, p, poles, near_factor):
        parts = [_element_points(g, child, singular if c == singular else -1, xc, image, depth + 1, rules)
                 for c, child in enumerate(split_triangle(p))]
        return tuple(np.concatenate(arrays) for arrays in zip(*parts))
    if singular >= 0:
        return _duffy_points(p, singular, uv, duffy_weights)
    return _rule_points(p, bary, weights)


def single_layer_matrix(mesh, *, kernel, quadrature=None):
    """NumPy twin of :func:`leishsim.stokes.assembly.single_layer_matrix`."""
    if kernel == "blakelet":
        return (single_layer_matrix(mesh, kernel="stokeslet", quadrature=quadrature)
                + single_layer_matrix(mesh, kernel="wall_image", quadrature=quadrature))
    G = _REFERENCE_KERNELS[kernel]
    rules = quadrature_arrays(quadrature)
    (bary, weights, _, _, far_factor, far_bary, far_weights, near_factor, _, joint_factor, joint_ratio,
     image_far_factor) = rules
    nodes = np.asarray(mesh.vertices, float)
    faces = np.asarray(mesh.faces)
    geometry = element_geometry(mesh)
    corners = geometry[:, :3]
    centres = corners.mean(axis=1)
    sizes = np.linalg.norm(corners - np.roll(corners, -1, axis=1), axis=2).max(axis=1)
    n = len(nodes)
    A = np.zeros((n, n, 3, 3))  # [c, a, i, j]
    # the whole-element rules at every element, applied to all far elements at once
    tiers = []
    for tier_bary, tier_weights in ((far_bary, far_weights), (bary, weights)):
        xi, eta, rule_weights = _rule_points(_WHOLE, tier_bary, tier_weights)
        positions, jacobians = _element_map(geometry[:, None], xi, eta)  # (m, q, 3), (m, q)
        tiers.append((positions, jacobians * rule_weights, np.stack([1 - xi - eta, xi, eta], axis=-1)))
    for c in range(n):
        xc = nodes[c]
        distance = np.linalg.norm(centres - xc, axis=1)
        at_pole = np.any(faces == c, axis=1)
        far = ~at_pole & (distance >= far_factor * sizes)
        middle = ~at_pole & (distance >= near_factor * sizes) & ~far
        if kernel == "wall_image":
            # the Stokeslet's points within joint_factor × size of x_c* or joint_ratio × the
            # distance to x_c; elsewhere the image's own points: the rule of degree, and the far
            # rule beyond image_far_factor × size
            mirrored = np.linalg.norm(centres - WALL_REFLECTION @ xc, axis=1)
            own = (mirrored >= joint_factor * sizes) & (mirrored >= joint_ratio * distance)
            at_pole &= ~own
            far = np.where(own, mirrored >= image_far_factor * sizes, far)
            middle = np.where(own, ~far, middle)
        for selected, (positions, weighted_jacobians, shapes) in zip((far, middle), tiers):
            kernels = G(xc, positions[selected])  # (m_selected, q, 3, 3)
            contributions = np.einsum("eq,qa,eqij->eaij", weighted_jacobians[selected], shapes, kernels)
            np.add.at(A[c], faces[selected], contributions)
        for e in np.flatnonzero(~(far | middle)):
            singular = int(np.flatnonzero(faces[e] == c)[0]) if at_pole[e] else -1
            pxi, peta, pw = _element_points(geometry[e], _WHOLE, singular, xc, kernel == "wall_image", 0, rules)
            y, jac = _element_map(geometry[e], pxi, peta)
            lam = np.stack([1 - pxi - peta, pxi, peta], axis=-1)
            A[c][faces[e]] += np.einsum("q,qa,qij->aij", pw * jac, lam, G(xc, y))
    return A.transpose(0, 2, 1, 3).reshape(3 * n, 3 * n) / (8.0 * np.pi)
