"""Green's functions of Stokes flow: the Stokeslet and the Blakelet.

Every kernel is a small ``@njit`` function ``kernel(x, y)`` with ``x`` the field point
and ``y`` the pole (float64 arrays of shape (3,)), compiled on its first call (and then
loaded from Numba's cache): a job that only assembles matrices does not load the
Python-callable kernels at all, which keeps its start-up short. The velocity kernels also come as
``*_into(x, y, G)``, which overwrite a (3, 3) array instead of allocating one (three
times faster), and as ``*_components``, functions of scalars that return the nine
components: the assembly's loops over many points call those, which the compiler
inlines and vectorises. The Blakelet's wall part, Blakelet − Stokeslet, is a kernel of
its own (``wall_image``): the assembly integrates the two parts separately, each refined
near its own pole. The helpers are compiled with ``inline="always"``, so that Numba
inlines them where the assembly calls them by name: a call of a first-class function is
opaque to the compiler (2.3-2.5 times slower, ``tests/benchmarks/bem_solve.py``).

Normalisation (Pozrikidis 1992, *Boundary Integral and Singularity Methods*,
§2.2 and §2.5): a point force ``F`` at ``y`` in fluid of viscosity µ drives the
velocity ``u_i(x) = G_ij(x, y) F_j / (8πµ)``; ``G[i, j]`` has shape (3, 3). The
pressure and stress of these kernels are not needed by a single-layer solver; the
NumPy pressures of :mod:`leishsim.stokes.reference` let the tests check that G
solves the Stokes equations.

The Blakelet (Blake 1971, Proc. Camb. Phil. Soc. 70, 303) is the Green's function
for a no-slip plane wall. Here the wall is the plane x̂1 = 0 (array index 0), the
fluid fills x̂1 > 0, and the pole lies at height ``h = y[0] > 0``. With the image
point ``y* = (−y1, y2, y3)``, ``r = x − y``, ``R = x − y*`` and
``M = diag(−1, 1, 1)`` (−1 normal to the wall, +1 along it):

    G_ij = S_ij(r) − S_ij(R) + 2h M_jl [h D_il(R) − Q_i0l(R)],

where ``S_ij(r) = δ_ij/|r| + r_i r_j/|r|³`` is the Stokeslet,
``D_il(R) = ∂_l(R_i/|R|³)`` the source dipole and ``Q_inl(R) = ∂_l S_in(R)`` the
Stokeslet doublet.
"""

import numpy as np
from numba import njit


@njit(cache=True, fastmath=False, inline="always")
def stokeslet_components(r0, r1, r2):
    """The Stokeslet ``S_ij = δ_ij/r + r_i r_j/r³`` of the separation r = (r0, r1, r2), as nine
    scalars in row order: the form a loop over many points vectorises (no arrays touched)."""
    inv = 1.0 / np.sqrt(r0 * r0 + r1 * r1 + r2 * r2)
    inv3 = inv * inv * inv
    s01 = r0 * r1 * inv3
    s02 = r0 * r2 * inv3
    s12 = r1 * r2 * inv3
    return (r0 * r0 * inv3 + inv, s01, s02,
            s01, r1 * r1 * inv3 + inv, s12,
            s02, s12, r2 * r2 * inv3 + inv)


@njit(cache=True, fastmath=False, inline="always")
def _write(G, g):
    """G (3, 3) = the nine components g in row order."""
    for i in range(3):
        for j in range(3):
            G[i, j] = g[3 * i + j]


@njit(cache=True, fastmath=False, inline="always")
def stokeslet_into(x, y, G):
    """Free-space Stokeslet ``G_ij = δ_ij/r + r_i r_j/r³``, r = x − y, written into G (3, 3)."""
    _write(G, stokeslet_components(x[0] - y[0], x[1] - y[1], x[2] - y[2]))


@njit(cache=True, fastmath=False)
def stokeslet(x, y):
    """Free-space Stokeslet ``G_ij = δ_ij/r + r_i r_j/r³``, r = x − y; shape (3, 3)."""
    G = np.empty((3, 3))
    stokeslet_into(x, y, G)
    return G


@njit(cache=True, fastmath=False, inline="always")
def wall_image_components(x0, x1, x2, y0, y1, y2):
    """The wall image of the Stokeslet at y, ``−S_ij(R) + 2h M_jl [h D_il(R) − Q_i0l(R)]``
    with h = y0, as nine scalars in row order (see :func:`stokeslet_components`).

    Collected by structure (m_j = M_jj): ``G_ij = a_j R_iR_j + δ_ij d_j + 2h m_j (δ_i0 R_j −
    δ_j0 R_i)/R³`` with ``a_j = −1/R³ − 6h m_j (h − R_0)/R⁵`` and ``d_j = −1/R + 2h m_j
    (h − R_0)/R³``, so that G_00 = a_0 R_0² + d_0, G_i0 = a_0 R_iR_0 + 2h R_i/R³ and
    G_0j = a_1 R_0R_j + 2h R_j/R³ (i, j > 0).
    """
    h = y0
    R0 = x0 + h
    R1 = x1 - y1
    R2 = x2 - y2
    inv = 1.0 / np.sqrt(R0 * R0 + R1 * R1 + R2 * R2)
    inv3 = inv * inv * inv
    lever = 2.0 * h * (h - R0) * inv3  # 2h (h − R_0)/R³
    normal = -inv3 + 3.0 * lever * inv * inv  # a_0
    along = -inv3 - 3.0 * lever * inv * inv  # a_1 = a_2
    cross = 2.0 * h * inv3
    diagonal = -inv + lever  # d_1 = d_2
    g12 = along * R1 * R2
    return (normal * R0 * R0 - inv - lever, along * R0 * R1 + cross * R1, along * R0 * R2 + cross * R2,
            normal * R1 * R0 + cross * R1, along * R1 * R1 + diagonal, g12,
            normal * R2 * R0 + cross * R2, g12, along * R2 * R2 + diagonal)


@njit(cache=True, fastmath=False, inline="always")
def wall_image_into(x, y, G):
    """The wall's part of the Blakelet, Blakelet − Stokeslet, written into G (3, 3):

    ``G_ij = −S_ij(R) + 2h M_jl [h D_il(R) − Q_i0l(R)]``, regular wherever x and y are in
    the fluid (its pole is the image point y*); the assembly integrates it apart from the
    Stokeslet, each refined near its own pole.
    """
    _write(G, wall_image_components(x[0], x[1], x[2], y[0], y[1], y[2]))


@njit(cache=True, fastmath=False)
def wall_image(x, y):
    """The wall's part of the Blakelet, shape (3, 3); see :func:`wall_image_into`."""
    G = np.empty((3, 3))
    wall_image_into(x, y, G)
    return G


@njit(cache=True, fastmath=False, inline="always")
def blakelet_into(x, y, G):
    """Blakelet for the wall x̂1 = 0: velocity Green's function, written into G (3, 3).

    ``G_ij = S_ij(r) − S_ij(R) + 2h M_jl [h D_il(R) − Q_i0l(R)]`` with
    ``D_il = δ_il/R³ − 3R_iR_l/R⁵`` and
    ``Q_i0l = (δ_il R_0 + δ_0l R_i − δ_i0 R_l)/R³ − 3 R_i R_0 R_l/R⁵``.
    Zero for x on the wall; see the module docstring for the notation.
    """
    direct = stokeslet_components(x[0] - y[0], x[1] - y[1], x[2] - y[2])
    image = wall_image_components(x[0], x[1], x[2], y[0], y[1], y[2])
    for i in range(3):
        for j in range(3):
            G[i, j] = direct[3 * i + j] + image[3 * i + j]


@njit(cache=True, fastmath=False)
def blakelet(x, y):
    """Blakelet for the wall x̂1 = 0, shape (3, 3); see :func:`blakelet_into`."""
    G = np.empty((3, 3))
    blakelet_into(x, y, G)
    return G
