"""Quadrature on triangles: symmetric Gauss rules as data, and the Duffy rule.

Rules act on the reference triangle T = {(ξ, η): ξ, η ≥ 0, ξ + η ≤ 1} in barycentric
coordinates (λ0, λ1, λ2) = (1 − ξ − η, ξ, η); the weights sum to 1, so that

    ∫_T f dA ≈ |T| Σ_q w_q f(λ_q),   |T| = 1/2.

Symmetric rules, each exact for polynomials of total degree ≤ ``degree``:

- degree 1, 1 point: the centroid;
- degree 2, 3 points: Strang & Fix (1973), Table 4.1;
- degree 4, 6 points and degree 5, 7 points (Radon 1948): Dunavant (1985),
  Int. J. Numer. Meth. Eng. 21, 1129, Table "n = 4" and "n = 5". The degree-5
  rule has the closed form a = (6 ∓ √15)/21, w = (155 ∓ √15)/1200, centroid 9/40.

The Duffy rule (Duffy 1982, SIAM J. Numer. Anal. 19, 1260) integrates a function
with a 1/r singularity at a vertex: collapsing the unit square onto the triangle,

    p(u, w) = P_s + u (P_a − P_s) + u w (P_b − P_a),   dA = u |det(P_a − P_s, P_b − P_a)| du dw,

whose factor u cancels the singularity; Gauss–Legendre in u and w then converges
exponentially for kernels that are smooth apart from the pole.
"""

import numpy as np


def _orbit(a):
    """The three barycentric points (a, a, 1 − 2a) and its permutations."""
    b = 1.0 - 2.0 * a
    return [(b, a, a), (a, b, a), (a, a, b)]


def _rule(orbits, centroid_weight=None):
    points, weights = [], []
    if centroid_weight is not None:
        points.append((1 / 3, 1 / 3, 1 / 3))
        weights.append(centroid_weight)
    for a, w in orbits:
        points.extend(_orbit(a))
        weights.extend([w] * 3)
    return np.array(points), np.array(weights)


_SQRT15 = np.sqrt(15.0)

#: degree -> (barycentric points (n, 3), weights (n,)), weights summing to 1
TRIANGLE_RULES = {
    1: (np.array([[1 / 3, 1 / 3, 1 / 3]]), np.array([1.0])),
    2: _rule([(1 / 6, 1 / 3)]),
    4: _rule([(0.445948490915965, 0.223381589678011), (0.091576213509771, 0.109951743655322)]),
    5: _rule(
        [((6 - _SQRT15) / 21, (155 - _SQRT15) / 1200), ((6 + _SQRT15) / 21, (155 + _SQRT15) / 1200)],
        centroid_weight=9 / 40,
    ),
}


def triangle_rule(degree):
    """Symmetric rule exact to ``degree``: (barycentric points (n, 3), weights (n,))."""
    try:
        points, weights = TRIANGLE_RULES[degree]
    except KeyError:
        raise ValueError(f"no stored triangle rule of degree {degree}; have {sorted(TRIANGLE_RULES)}") from None
    return points.copy(), weights.copy()


def gauss_legendre_unit(n):
    """n-point Gauss–Legendre rule on [0, 1]: (points (n,), weights (n,)), weights summing to 1."""
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w


def duffy_rule(n):
    """Tensor Gauss–Legendre rule on the unit square for the Duffy map.

    Returns the points (u, w), shape (n², 2), and weights W, shape (n²,), that
    include the Duffy factor u: for a triangle P_s P_a P_b with the singular point
    at P_s, ``∫ f dA ≈ |det(P_a − P_s, P_b − P_a)| Σ_q W_q f(p(u_q, w_q))``.
    """
    x, w = gauss_legendre_unit(n)
    u, v = np.meshgrid(x, x, indexing="ij")
    weights = np.outer(w, w) * u
    return np.column_stack([u.ravel(), v.ravel()]), weights.ravel()
