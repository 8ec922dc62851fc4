"""Stokeslet and Blakelet: the defining properties of a Stokes Green's function.

Independent checks (no-slip on the wall, reciprocity, incompressibility, the Stokes
equations with the kernels' pressures, the far-from-wall limit), each by finite
differences of the kernels themselves, plus agreement of the Numba kernels with the
NumPy references of :mod:`leishsim.stokes.reference`.
"""

import numpy as np
import pytest

from leishsim.stokes import kernels, reference

KERNELS = {
    "stokeslet": (kernels.stokeslet, reference.stokeslet_pressure),
    "blakelet": (kernels.blakelet, reference.blakelet_pressure),
}
FD_STEP = 1e-4  # central differences: truncation ~ step², round-off ~ 1e-16/step


def random_pairs(n, seed, min_separation=0.3):
    """Field and pole points in the fluid (x̂1 > 0.2), at least min_separation apart."""
    rng = np.random.default_rng(seed)
    pairs = []
    while len(pairs) < n:
        x = rng.uniform([0.2, -1.5, -1.5], [2.5, 1.5, 1.5])
        y = rng.uniform([0.2, -1.5, -1.5], [2.5, 1.5, 1.5])
        if np.linalg.norm(x - y) > min_separation:
            pairs.append((x, y))
    return pairs


def gradient(field, x, y):
    """Central-difference gradient in the field point: result[..., k] = ∂field/∂x_k."""
    columns = []
    for k in range(3):
        step = np.zeros(3)
        step[k] = FD_STEP
        columns.append((field(x + step, y) - field(x - step, y)) / (2 * FD_STEP))
    return np.stack(columns, axis=-1)


def test_blakelet_velocity_vanishes_on_the_wall():
    rng = np.random.default_rng(1)
    for _ in range(200):
        y = rng.uniform([0.05, -2, -2], [3, 2, 2])
        x = np.array([0.0, *rng.uniform(-2, 2, 2)])
        # round-off: 4.4e-16 measured (2026-12-24)
        assert np.max(np.abs(kernels.blakelet(x, y))) <= 2e-15


@pytest.mark.parametrize("name", KERNELS)
def test_reciprocity(name):
    G = KERNELS[name][0]
    for x, y in random_pairs(200, seed=2):
        forward = G(x, y)
        backward = G(y, x)
        # round-off: at most 1.1e-15 measured (2026-12-24)
        assert np.max(np.abs(forward - backward.T)) <= 5e-15 * np.max(np.abs(forward))


@pytest.mark.parametrize("name", KERNELS)
def test_divergence_free(name):
    G = KERNELS[name][0]
    for x, y in random_pairs(30, seed=3):
        divergence = np.einsum("iji->j", gradient(G, x, y))
        # the differences' truncation: at most 4.0e-7 measured (2026-12-24)
        assert np.max(np.abs(divergence)) <= 1e-6 * np.max(np.abs(G(x, y)))


@pytest.mark.parametrize("name", KERNELS)
def test_velocity_and_pressure_solve_the_stokes_equations(name):
    """∇²G_ij = ∂_i P_j (Stokes equations with µ = 1 for the Green's function)."""
    G, P = KERNELS[name]
    for x, y in random_pairs(20, seed=6):
        laplacian = np.zeros((3, 3))
        for k in range(3):
            step = np.zeros(3)
            step[k] = 1e-3
            laplacian += (
                G(x + step, y) - 2 * G(x, y) + G(x - step, y)
            ) / 1e-6
        dP = gradient(P, x, y)  # dP[j, i] = ∂_i P_j
        scale = np.max(np.abs(dP))
        # the differences' truncation: at most 3.9e-6 measured (2026-12-24)
        assert np.max(np.abs(laplacian - dP.T)) <= 1e-5 * scale


@pytest.mark.parametrize("component, order", [(0, 1), (1, 2)])
def test_blakelet_tends_to_stokeslet_far_from_the_wall(component, order):
    """With the pair at height H and separation 1, the wall's effect on G decays like 1/H and on
    P like 1/H²: the image system's leading terms at x* − y* ≈ 2H cancel to that order."""
    separation = np.array([0.3, 0.8, -0.52])
    differences = []
    for height in [1e1, 1e2, 1e3, 1e4]:
        y = np.array([height, 0.2, -0.1])
        x = y + separation
        blake = KERNELS["blakelet"][component](x, y)
        stokes = KERNELS["stokeslet"][component](x, y)
        differences.append(np.max(np.abs(blake - stokes)) / np.max(np.abs(stokes)))
    ratios = np.array(differences[:-1]) / np.array(differences[1:])
    # each tenfold height divides the effect by 10**order: within 1.7 % (G) and 4.0 % (P) at
    # H = 10 to 100, closer above (measured 2026-12-24)
    assert np.all(np.abs(ratios / 10.0**order - 1) <= 2.5 * [0.017, 0.040][component])


@pytest.mark.parametrize("name", KERNELS)
def test_fast_kernel_matches_reference(name):
    fast = KERNELS[name][0]
    slow = getattr(reference, fast.__name__)
    for x, y in random_pairs(100, seed=7, min_separation=0.05):
        expected = slow(x, y)
        # round-off: at most 2.8e-15 measured (2026-12-24)
        assert np.max(np.abs(fast(x, y) - expected)) <= 1e-14 * np.max(np.abs(expected))
