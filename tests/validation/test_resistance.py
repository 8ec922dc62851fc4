"""Rigid-body resistances from the boundary element solver against exact solutions.

References (leishsim.stokes.exact): Stokes' sphere; Chwang & Wu (1975) spheroids;
Brenner (1961), O'Neill (1964), Goldman, Cox & Brenner (1967) for a sphere near a
wall; Jeffery (1922) orbits; slender-body theory for the flagellum. The study's body
mesh has 320 elements (2 subdivisions).
"""

import math

import numpy as np
import pytest

from leishsim.analysis import solver_validation as sv
from leishsim.analysis.convergence import observed_order
from leishsim.geometry import capped_tube, icosphere, merge
from leishsim.stokes import exact
from leishsim.stokes.solve import resistance_matrix

BODY_SUBDIVISIONS = 2  # 320 elements


def assert_within(rows, tolerance):
    for row in rows:
        assert row["relative_error"] <= tolerance, row


def test_sphere_in_free_space():
    assert_within(sv.sphere_free_space(BODY_SUBDIVISIONS), 1e-2)


def test_force_driven_sphere_moves_at_stokes_speed():
    assert_within(sv.sedimenting_sphere(BODY_SUBDIVISIONS), 1e-2)


@pytest.mark.parametrize("aspect_ratio", sv.SPHEROID_ASPECT_RATIOS)
def test_prolate_spheroid_matches_chwang_wu(aspect_ratio):
    assert_within(sv.prolate_spheroid(aspect_ratio, BODY_SUBDIVISIONS), 1e-2)


@pytest.mark.parametrize("height", exact.SPHERE_NEAR_WALL[1:, 0])
def test_sphere_near_wall_matches_bispherical_solutions(height):
    assert_within(sv.sphere_near_wall(height, BODY_SUBDIVISIONS), 1e-2)


def test_sphere_nearest_the_wall_converges_to_the_bispherical_solutions():
    """h/a = 1.1276, a gap of 0.13 radii: the lubrication layer needs a finer mesh.

    At 320 elements the perpendicular drag is 2.5 % and the coupling 4 % off; the
    error falls at order ≈ 3 to ≤ 0.5 % at 1280 elements.
    """
    height = exact.SPHERE_NEAR_WALL[0, 0]
    coarse = sv.sphere_near_wall(height, BODY_SUBDIVISIONS)
    fine = sv.sphere_near_wall(height, BODY_SUBDIVISIONS + 1)
    assert_within(fine, 5e-3)
    for c, f in zip(coarse, fine):
        # one subdivision halves the mesh size: order = log2 of the error ratio
        assert math.log2(c["relative_error"] / f["relative_error"]) >= 2.0, (c, f)


def test_jeffery_orbit_period():
    assert_within(sv.jeffery_orbit(3.14, BODY_SUBDIVISIONS), 1e-2)


def test_resistance_matrix_is_symmetric_positive_definite_near_the_wall():
    """The cell's body and flagellum near the wall (collocation makes R symmetric only
    to discretisation accuracy)."""
    body = icosphere(2, radius=0.3, centre=(0.4, 0.0, 0.0))
    flagellum = capped_tube(np.array([[0.4, 0.32, 0.0], [0.6, 1.2, 0.2]]), 0.015,
                            n_bands=13, points_per_band=6, cap_rings=1)
    R = resistance_matrix(merge(body, flagellum), wall=True, centre=(0.4, 0.0, 0.0))
    scale = np.sqrt(np.outer(np.diag(R), np.diag(R)))
    assert np.max(np.abs(R - R.T) / scale) <= 1e-3
    assert np.all(np.linalg.eigvalsh((R + R.T) / 2) > 0)


def test_wall_resistance_tends_to_free_space():
    free = resistance_matrix(icosphere(2), wall=False, centre=(0, 0, 0))
    differences = []
    for height in (3.0, 30.0, 300.0):
        centre = (height, 0.0, 0.0)
        wall = resistance_matrix(icosphere(2, centre=centre), wall=True, centre=centre)
        differences.append(np.max(np.abs(wall - free)) / np.max(np.abs(free)))
    # the leading wall correction is (9/16) a/h
    assert differences[-1] <= 3e-3
    assert differences[0] / differences[1] > 5 and differences[1] / differences[2] > 5


def test_thin_flagellum_converges_and_agrees_with_slender_body_theory():
    """Tube 1.3 × 0.03 (aspect 43): BEM self-converged; slender-body theory to O(1/ln(ℓ/r))."""
    default = sv.thin_tube(6, 25, 1)
    refined = sv.thin_tube(12, 49, 3)
    epsilon = 1.0 / math.log(1.3 / 0.015)
    for d, r in zip(default, refined):
        assert abs(d["computed"] / r["computed"] - 1) <= 5e-3, (d, r)
        assert r["relative_error"] <= 1.5 * epsilon, r


def test_a_tube_bent_to_the_mesh_rules_limit_converges_with_elements_of_one_shape():
    """One sine wave bent at its crests to 1.1 tube radii, the least the population's mesh rule
    admits (leishsim.swimmer.mesh_rule): on meshes refined in both directions, the bands and the
    points per ring together as the rule's ``max_element_aspect`` keeps them, every diagonal
    entry of the resistance converges at an observed order of 3.4 to 6.2 (measured 2026-12-23),
    and the last refinement changes none by more than 1.3e-4."""
    radius, wavelength = 0.015, 0.35
    k = 2 * math.pi / wavelength
    x = np.linspace(0.0, wavelength, 801)
    centreline = np.column_stack([x, np.sin(k * x) / (1.1 * radius * k * k), np.zeros_like(x)])
    points = (6, 8, 10, 12)
    diagonals = np.array([np.diag(resistance_matrix(
        capped_tube(centreline, radius, n_bands=math.ceil(35 * p / 6), points_per_band=p, cap_rings=1),
        wall=False, centre=(wavelength / 2, 0.0, 0.0))) for p in points])
    for column in diagonals.T:
        assert observed_order(column[1:], points[1:]) >= 2.5, column
        assert abs(column[-2] / column[-1] - 1) <= 3e-4, column


ACCURATE_QUADRATURE = {"near_factor": 3.0, "max_depth": 9, "duffy_points": 16, "far_factor": 12.0,
                       "far_degree": 5, "joint_factor": 1e9}


def test_opposite_sides_of_the_flagellum_do_not_spoil_the_quadrature():
    """Opposite walls of the tube are 0.03 apart, less than an element's length (0.05):
    the default rules agree with a far more accurate integration."""
    default = sv.thin_tube(6, 25, 1)
    converged = sv.thin_tube(6, 25, 1, quadrature=ACCURATE_QUADRATURE)
    for d, c in zip(default, converged):
        assert abs(d["computed"] / c["computed"] - 1) <= 2e-4, (d, c)


@pytest.mark.parametrize("gap", [0.01, 0.003])
def test_flagellum_along_the_wall_is_integrated_accurately(gap):
    """A tube lying a gap of 0.01 or 0.003 above the wall: its elements are near-singular
    for their own wall images too. Adaptive subdivision, and the Stokeslet's points for
    the wall image near x_c*, bring the default rules within 2.5e-4 of the converged
    integration; without subdivision the error is several times larger."""
    radius = 0.015
    axis = np.array([[gap + radius, 0.0, 0.0], [gap + radius, 1.3, 0.0]])
    tube = capped_tube(axis, radius, n_bands=25, points_per_band=6, cap_rings=1)
    centre = (gap + radius, 0.65, 0.0)

    def diagonal(quadrature):
        return np.diag(resistance_matrix(tube, wall=True, centre=centre, quadrature=quadrature))

    converged = diagonal(ACCURATE_QUADRATURE)
    assert np.max(np.abs(diagonal(None) / converged - 1)) <= 2.5e-4
    assert np.max(np.abs(diagonal({"max_depth": 0}) / converged - 1)) >= 2e-3


def test_convergence_study_shows_at_least_second_order():
    table = sv.convergence_study([1, 2, 3])
    orders = sv.convergence_orders(table)
    assert len(orders) == 3
    assert all(order >= 2.0 for order in orders.values()), orders
    finest = table[table["elements"] == table["elements"].max()]
    assert finest["relative_error"].max() <= 2e-3
