"""The not-a-knot cubic spline: the flagellum tube's centreline and the tracker's path.

One compiled solve, :func:`not_a_knot_slopes`, gives the spline's slopes at its knots in
O(n); :class:`NotAKnotSpline` evaluates it. The tube builds a spline through 1025
centreline samples for every flagellum mesh, and a dense solve of that system cost about
as much as an LU factorisation of the solver's own matrix (a mesh per phase, several
phases per time step); the tracker builds four a frame.
"""

import numpy as np
from numba import njit


@njit(cache=True)
def not_a_knot_slopes(x, dx, slope):
    """Slopes s_i, shape (n, d), at the n knots ``x`` (n,) of the not-a-knot cubic spline
    with knot spacings ``dx`` (n − 1,) > 0 and chord slopes ``slope`` (n − 1, d),
    m_i = Δy_i / Δx_i. The spacings are passed beside the knots so that a caller that has
    them from its own geometry (the tracker's chord lengths) keeps them to the bit.

    The spline (de Boor 2001, *A Practical Guide to Splines*, ch. IV) has a continuous third
    derivative at the second and the last but one knot, so it reproduces cubics; through two
    points it is the line, through three the parabola. Its slopes solve the tridiagonal
    system of C² continuity,
    Δ_i s_(i−1) + 2(Δ_(i−1) + Δ_i) s_i + Δ_(i−1) s_(i+1) = 3(Δ_i m_(i−1) + Δ_(i−1) m_i),
    closed by the two not-a-knot rows, here eliminated without pivoting: after the first row
    the system is diagonally dominant. The same spline as ``scipy.interpolate.CubicSpline``'s
    default, to round-off (unit tests).
    """
    n = dx.shape[0] + 1
    d = slope.shape[1]
    s = np.empty((n, d))
    if n == 2:
        s[0], s[1] = slope[0], slope[0]
    elif n == 3:
        # the parabola's slopes: m_0 ± its second derivative's share across each chord
        curvature = (slope[1] - slope[0]) / (dx[0] + dx[1])
        s[0] = slope[0] - dx[0] * curvature
        s[1] = slope[0] + dx[0] * curvature
        s[2] = slope[1] + dx[1] * curvature
    else:
        lower, diagonal, upper = np.zeros(n), np.empty(n), np.zeros(n)
        rhs = np.empty((n, d))
        span = x[2] - x[0]
        diagonal[0], upper[0] = dx[1], span
        rhs[0] = ((dx[0] + 2.0 * span) * dx[1] * slope[0] + dx[0] ** 2 * slope[1]) / span
        for i in range(1, n - 1):
            lower[i], diagonal[i], upper[i] = dx[i], 2.0 * (dx[i - 1] + dx[i]), dx[i - 1]
            rhs[i] = 3.0 * (dx[i] * slope[i - 1] + dx[i - 1] * slope[i])
        span = x[n - 1] - x[n - 3]
        lower[n - 1], diagonal[n - 1] = span, dx[n - 3]
        rhs[n - 1] = (dx[n - 2] ** 2 * slope[n - 3] + (2.0 * span + dx[n - 2]) * dx[n - 3] * slope[n - 2]) / span
        for i in range(1, n):  # forward elimination, then back substitution
            factor = lower[i] / diagonal[i - 1]
            diagonal[i] -= factor * upper[i - 1]
            rhs[i] -= factor * rhs[i - 1]
        s[n - 1] = rhs[n - 1] / diagonal[n - 1]
        for i in range(n - 2, -1, -1):
            s[i] = (rhs[i] - upper[i] * s[i + 1]) / diagonal[i]
    return s


class NotAKnotSpline:
    """The not-a-knot cubic spline through (knots[i], values[i]) (:func:`not_a_knot_slopes`).

    knots : (n,) increasing, n ≥ 2; values : (n, d). On segment i, with u = t − t_i,
    h_i = t_(i+1) − t_i, the chord slope m_i and the knot slopes s_i, the cubic Hermite form

        S(t) = y_i + s_i u + (3 m_i − 2 s_i − s_(i+1)) u²/h_i + (s_i + s_(i+1) − 2 m_i) u³/h_i².

    The end segments continue beyond the first and last knot. Written here rather than taken
    from SciPy, whose interpolate package costs every solver job a third of a second to import.
    """

    def __init__(self, knots, values):
        knots, values = np.asarray(knots, dtype=float), np.asarray(values, dtype=float)
        n = len(knots)
        if n < 2 or values.shape[0] != n or np.any(np.diff(knots) <= 0):
            raise ValueError("a spline needs at least two increasing knots and a value at each")
        h = np.diff(knots)
        chord_slopes = np.diff(values, axis=0) / h[:, None]
        slopes = not_a_knot_slopes(knots, h, np.ascontiguousarray(chord_slopes))
        self.knots, self.values = knots, values
        # the cubic on segment i in powers of u: y_i + s_i u + c2_i u² + c3_i u³
        self._slopes = slopes[:-1]
        self._c2 = (3.0 * chord_slopes - 2.0 * slopes[:-1] - slopes[1:]) / h[:, None]
        self._c3 = (slopes[:-1] + slopes[1:] - 2.0 * chord_slopes) / (h**2)[:, None]

    def __call__(self, t, derivative=0):
        """S(t) (derivative 0), S'(t) (1) or S''(t) (2); t of any shape, result t.shape + (d,)."""
        t = np.asarray(t, dtype=float)
        i = np.clip(np.searchsorted(self.knots, t, side="right") - 1, 0, len(self.knots) - 2)
        u = (t - self.knots[i])[..., None]
        first, c2, c3 = self._slopes[i], self._c2[i], self._c3[i]
        if derivative == 0:
            return self.values[i] + u * (first + u * (c2 + u * c3))
        if derivative == 1:
            return first + u * (2.0 * c2 + u * 3.0 * c3)
        if derivative == 2:
            return 2.0 * c2 + u * 6.0 * c3
        raise ValueError(f"derivative must be 0, 1 or 2, got {derivative!r}")
