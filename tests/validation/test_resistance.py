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

#: the relative error of every (case, quantity) against its reference, measured 2026-12-24 at
#: 320 body elements and on the slender spheroids' 48 × 8 ring mesh
MEASURED_ERROR = {
    ("sphere", "translation"): 2.9e-05,
    ("sphere", "rotation"): 0.00047,
    ("sphere under a force", "speed"): 2.9e-05,
    ("spheroid r=2", "axial translation"): 9.3e-06,
    ("spheroid r=2", "transverse translation"): 1.6e-05,
    ("spheroid r=2", "axial rotation"): 0.00045,
    ("spheroid r=2", "transverse rotation"): 0.00032,
    ("spheroid r=3.14", "axial translation"): 3.5e-05,
    ("spheroid r=3.14", "transverse translation"): 0.0001,
    ("spheroid r=3.14", "axial rotation"): 0.00036,
    ("spheroid r=3.14", "transverse rotation"): 1.6e-05,
    ("spheroid r=5", "axial translation"): 0.00011,
    ("spheroid r=5", "transverse translation"): 0.00032,
    ("spheroid r=5", "axial rotation"): 5.6e-05,
    ("spheroid r=5", "transverse rotation"): 0.00062,
    ("sphere h/a=1.5431", "perpendicular translation"): 0.00053,
    ("sphere h/a=1.5431", "parallel translation"): 0.00011,
    ("sphere h/a=1.5431", "parallel rotation"): 0.00055,
    ("sphere h/a=1.5431", "coupling"): 0.0021,
    ("sphere h/a=2.3524", "perpendicular translation"): 7.1e-05,
    ("sphere h/a=2.3524", "parallel translation"): 4e-05,
    ("sphere h/a=2.3524", "parallel rotation"): 0.00049,
    ("sphere h/a=2.3524", "coupling"): 0.00032,
    ("sphere h/a=3.7622", "perpendicular translation"): 3.7e-05,
    ("sphere h/a=3.7622", "parallel translation"): 3.2e-05,
    ("sphere h/a=3.7622", "parallel rotation"): 0.00048,
    ("sphere h/a=3.7622", "coupling"): 0.00035,
    ("sphere h/a=10.0677", "perpendicular translation"): 3e-05,
    ("sphere h/a=10.0677", "parallel translation"): 2.9e-05,
    ("sphere h/a=10.0677", "parallel rotation"): 0.00047,
    ("sphere h/a=10.0677", "coupling"): 0.00049,
    ("spheroid r=3.14 in shear", "Jeffery period"): 0.001,
    ("slender spheroid r=20", "axial translation"): 4.6e-05,
    ("slender spheroid r=20", "transverse translation"): 6e-06,
    ("slender spheroid r=20", "axial rotation"): 0.00097,
    ("slender spheroid r=20", "transverse rotation"): 8.3e-05,
    ("slender spheroid r=43", "axial translation"): 1.5e-05,
    ("slender spheroid r=43", "transverse translation"): 6.7e-05,
    ("slender spheroid r=43", "axial rotation"): 0.001,
    ("slender spheroid r=43", "transverse rotation"): 0.00029,
}
#: a test fails at this many times the measured error
ERROR_MARGIN = 2.5


def assert_as_measured(rows):
    for row in rows:
        assert row["relative_error"] <= ERROR_MARGIN * MEASURED_ERROR[row["case"], row["quantity"]], row


def assert_within(rows, tolerance):
    for row in rows:
        assert row["relative_error"] <= tolerance, row


def test_sphere_in_free_space():
    assert_as_measured(sv.sphere_free_space(BODY_SUBDIVISIONS))


def test_force_driven_sphere_moves_at_stokes_speed():
    assert_as_measured(sv.sedimenting_sphere(BODY_SUBDIVISIONS))


@pytest.mark.parametrize("aspect_ratio", sv.SPHEROID_ASPECT_RATIOS)
def test_prolate_spheroid_matches_chwang_wu(aspect_ratio):
    assert_as_measured(sv.prolate_spheroid(aspect_ratio, BODY_SUBDIVISIONS))


@pytest.mark.parametrize("aspect_ratio", sv.SLENDER_ASPECT_RATIOS)
def test_slender_spheroid_matches_chwang_wu(aspect_ratio):
    """Aspect ratio 20 and the flagellum's 43 on 48 rings of 8 points (768 elements), where the
    body's stretched icosphere is 38 % off in the axial rotation of the 43 at 320 elements."""
    assert_as_measured(sv.slender_spheroid(aspect_ratio, 48, 8))


def test_the_flagellum_like_spheroid_needs_192_elements_for_one_per_cent():
    """At aspect ratio 43, 16 rings of 6 points (192 elements) bring all four resistances within
    1 % of Chwang & Wu (at most 0.68 %, 2026-12-24); 12 rings (144 elements) leave the transverse
    rotation 1.5 % off."""
    assert_within(sv.slender_spheroid(43.0, 16, 6), 1e-2)
    assert max(row["relative_error"] for row in sv.slender_spheroid(43.0, 12, 6)) > 1e-2


@pytest.mark.parametrize("aspect_ratio", sv.SLENDER_ASPECT_RATIOS)
def test_slender_spheroid_near_the_wall_converges(aspect_ratio):
    """Axis parallel to the wall, two minor radii above it (no exact solution: self-convergence).
    The wall raises the drag 2 to 5 times, and on meshes refined in rings and points together
    every diagonal entry converges at an observed order of 2.3 to 5.6 (2026-12-24)."""
    resolutions = ((16, 6), (24, 8), (32, 10), (40, 12))
    diagonals = np.array([sv.slender_spheroid_near_wall(aspect_ratio, *resolution, gap_radii=2.0)
                          for resolution in resolutions])
    points = [points for _, points in resolutions]
    for column in diagonals.T:
        assert observed_order(column[1:], points[1:]) >= 2.0, column
    # the last refinement changes no entry by more than 1.8e-4 (r = 20) and 8.2e-4 (r = 43)
    assert np.max(np.abs(diagonals[-2] / diagonals[-1] - 1)) <= 2.5 * {20.0: 1.8e-4, 43.0: 8.2e-4}[aspect_ratio]
    free_transverse = exact.prolate_spheroid_resistance(1.0, 1.0 / aspect_ratio)[1]
    assert diagonals[-1][0] > 4.0 * free_transverse  # the wall is felt


@pytest.mark.parametrize("height", exact.SPHERE_NEAR_WALL[1:, 0])
def test_sphere_near_wall_matches_bispherical_solutions(height):
    assert_as_measured(sv.sphere_near_wall(height, BODY_SUBDIVISIONS))


def test_sphere_nearest_the_wall_converges_to_the_bispherical_solutions():
    """h/a = 1.1276, a gap of 0.13 radii: the lubrication layer needs a finer mesh.

    At 320 elements the perpendicular drag is 2.5 % and the coupling 4 % off; the
    error falls at order 2.8 to 3.1 to at most 0.46 % (the coupling) at 1280 elements
    (2026-12-24).
    """
    height = exact.SPHERE_NEAR_WALL[0, 0]
    coarse = sv.sphere_near_wall(height, BODY_SUBDIVISIONS)
    fine = sv.sphere_near_wall(height, BODY_SUBDIVISIONS + 1)
    assert_within(fine, 1.2 * 4.65e-3)  # tighter than 2.5 ×: the order below holds the rest
    for c, f in zip(coarse, fine):
        # one subdivision halves the mesh size: order = log2 of the error ratio
        assert math.log2(c["relative_error"] / f["relative_error"]) >= 2.5, (c, f)


def test_jeffery_orbit_period():
    assert_as_measured(sv.jeffery_orbit(3.14, BODY_SUBDIVISIONS))


def test_resistance_matrix_is_symmetric_positive_definite_near_the_wall():
    """The cell's body and flagellum near the wall (collocation makes R symmetric only
    to discretisation accuracy)."""
    body = icosphere(2, radius=0.3, centre=(0.4, 0.0, 0.0))
    flagellum = capped_tube(np.array([[0.4, 0.32, 0.0], [0.6, 1.2, 0.2]]), 0.015,
                            n_bands=13, points_per_band=6, cap_rings=1)
    R = resistance_matrix(merge(body, flagellum), wall=True, centre=(0.4, 0.0, 0.0))
    scale = np.sqrt(np.outer(np.diag(R), np.diag(R)))
    assert np.max(np.abs(R - R.T) / scale) <= 2.5e-4  # 9.5e-5 measured (2026-12-24)
    assert np.all(np.linalg.eigvalsh((R + R.T) / 2) > 0)


def test_wall_resistance_tends_to_free_space():
    free = resistance_matrix(icosphere(2), wall=False, centre=(0, 0, 0))
    differences = []
    for height in (3.0, 30.0, 300.0):
        centre = (height, 0.0, 0.0)
        wall = resistance_matrix(icosphere(2, centre=centre), wall=True, centre=centre)
        differences.append(np.max(np.abs(wall - free)) / np.max(np.abs(free)))
    # the largest change is the perpendicular drag's leading correction (9/8) a/h (Lorentz), 6π of
    # the rotation's 8π: 0.42 % off at h = 300 (its next order, (9/8)² (a/h)², 2026-12-24)
    assert differences[-1] == pytest.approx(9 / 8 * 6 / 8 / 300.0, rel=1e-2)
    assert differences[0] / differences[1] > 10 and differences[1] / differences[2] == pytest.approx(10, rel=0.1)


#: how far the capped tube's refined resistances lie from slender-body theory (2026-12-24)
TUBE_FROM_SLENDER_BODY_THEORY = {"axial translation": 0.106, "transverse translation": 0.079,
                                 "transverse rotation": 0.224}


def test_thin_flagellum_converges_and_lies_near_slender_body_theory():
    """Tube 1.3 × 0.03 (aspect 43): the study's mesh self-converged (within 3.3e-3 of the refined
    one, 2026-12-24), and slender-body theory an approximation only.

    The theory is the spheroid's expansion in ε = 1/ln(ℓ/r) = 0.22, here applied to a capped
    cylinder, whose blunt ends carry more drag than a spheroid's tapering ones: it is 8 to 22 %
    off, of the order of ε. The exact check of the solver at this aspect ratio is the slender
    spheroid's (above); this one holds the tube's distance from the theory to 1.25 times what
    was measured.
    """
    default = sv.thin_tube(6, 25, 1)
    refined = sv.thin_tube(12, 49, 3)
    for d, r in zip(default, refined):
        assert abs(d["computed"] / r["computed"] - 1) <= 5e-3, (d, r)
        assert r["relative_error"] <= 1.25 * TUBE_FROM_SLENDER_BODY_THEORY[r["quantity"]], r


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
                       "far_degree": 5, "joint_factor": 1e9, "image_far_factor": 1e9}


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
    # orders 2.8, 4.0 and 2.9, and at most 2.9e-4 at 1280 elements (2026-12-24)
    assert all(order >= 2.5 for order in orders.values()), orders
    finest = table[table["elements"] == table["elements"].max()]
    assert finest["relative_error"].max() <= 7.5e-4
