"""Drag on the halves of a translating body: the cut-surface integral against exact
areas and Stokes's uniform traction, and Table 1's trends, omitted cells and values
(Walker et al. 2019, §3.2 and Table 1)."""

import numpy as np
import pandas as pd
import pytest

from leishsim.analysis.drag import (axial_translation, cumulative_axial_drag, drag_difference,
                                    drag_difference_table, half_drags, published_comparison,
                                    published_table, straight_cell)
from leishsim.dynamics.velocity import minimum_gap
from leishsim.geometry import icosphere
from leishsim.latex_tables import drag_difference_tabular
from leishsim.stokes.solve import SingleLayer, solve_dense
from leishsim.stokes.surface_integrals import region_integral
from leishsim.swimmer.morphology import Morphology

COARSE = Morphology(body_subdivisions=1, flagellum_bands=11)


@pytest.mark.parametrize("offset", [0.0, 0.3, -0.55])
def test_cut_area_of_a_sphere_is_its_cap(offset):
    """∫ 1 dS over {(y − p)·m < 0} of the unit sphere is the cap area 2π (1 + d), d = p·m."""
    sphere = icosphere(3)
    normal = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    ones = np.zeros((len(sphere.vertices), 3))
    ones[:, 0] = 1.0
    area = region_integral(sphere, ones, offset * normal, normal)[0]
    assert area == pytest.approx(2 * np.pi * (1 + offset), rel=2.5e-5)  # at most 9.8e-6 (2026-12-24)


@pytest.mark.parametrize("depth", [0.0, 0.4])
def test_cut_area_between_two_planes_is_the_exact_zone_or_quarter(depth):
    """Unit sphere: {y·n < d} ∩ {−y·n < d} is a zone of area 4πd (Archimedes); two
    perpendicular planes through the centre leave a quarter, area π."""
    sphere = icosphere(3)
    ones = np.zeros((len(sphere.vertices), 3))
    ones[:, 0] = 1.0
    n, m = np.array([0.0, 0.6, 0.8]), np.array([1.0, 0.0, 0.0])
    if depth:
        area = region_integral(sphere, ones, [depth * n, -depth * n], [n, -n])[0]
        assert area == pytest.approx(4 * np.pi * depth, rel=1e-5)  # 3.2e-6 (2026-12-24)
    else:
        area = region_integral(sphere, ones, np.zeros((2, 3)), [n, m])[0]
        assert area == pytest.approx(np.pi, rel=2.5e-4)  # 9.7e-5 (2026-12-24)


def test_axial_drag_accumulates_to_the_two_half_drags():
    translation = axial_translation(0.6, 0.4 * np.pi, morphology=COARSE)
    accumulated = cumulative_axial_drag(translation, stations=9)
    wall, bulk = half_drags(0.6, 0.4 * np.pi, morphology=COARSE)
    assert accumulated[["wall", "bulk"]].iloc[0].tolist() == [0.0, 0.0]
    assert accumulated[["wall", "bulk"]].iloc[-1].tolist() == pytest.approx([wall, bulk], rel=1e-12)
    assert np.all(np.diff(accumulated["s"]) > 0)


def test_each_half_of_a_translating_sphere_carries_half_the_stokes_drag():
    """Free space: the traction on a translating sphere is uniform, 3µU/2a (Stokes 1851),
    so any plane through the centre splits the drag 6πµaU into equal halves."""
    radius = 0.4
    sphere = icosphere(3, radius=radius)
    layer = SingleLayer.assemble(sphere, wall=False)
    density = solve_dense(layer.matrix, np.tile([1.0, 0.0, 0.0], len(layer.nodes))).reshape(-1, 3)
    assert np.allclose(density, [1.5 / radius, 0, 0], atol=2.5e-4 * 1.5 / radius)  # 8.8e-5 (2026-12-24)
    for normal in ([0.0, 1.0, 0.0], [1.0, 1.0, 0.0] / np.sqrt(2)):
        half = region_integral(sphere, density, np.zeros(3), np.array(normal))
        assert half[0] == pytest.approx(3 * np.pi * radius, rel=2.5e-5)  # at most 8.5e-6 (2026-12-24)


def test_wall_half_drags_more_and_the_difference_fades_with_height():
    near = drag_difference(0.8, 0.4 * np.pi, morphology=COARSE)
    mid = drag_difference(1.6, 0.4 * np.pi, morphology=COARSE)
    far = drag_difference(30.0, 0.4 * np.pi, morphology=COARSE)
    assert near > mid > far > 0
    assert far < 0.05 * near


def test_table_trends_and_intersections():
    """Table 1: larger at lower h and for larger bodies; "·" where the straight cell
    reaches the wall (θ = 0.2π, h = 0.6: the tip would be 0.45 below it)."""
    settings = {"h": [0.6, 1.2], "theta_over_pi": [0.2, 0.5], "body_lengths": [0.11, 1.1],
                "body_length_theta_over_pi": 0.4}
    table = drag_difference_table(settings, morphology=COARSE)
    assert set(table["elements"]) == {"curved"}
    assert drag_difference_tabular(table).count(r"$\cdot$") == 1
    angle = table[table["part"] == "angle"].set_index(["h", "theta_over_pi"])["drag_difference"]
    assert np.isnan(angle[(0.6, 0.2)]) and np.isfinite(angle[(1.2, 0.2)])
    assert angle[(0.6, 0.5)] > angle[(1.2, 0.5)]
    length = table[table["part"] == "body length"].set_index(["h", "body_length"])["drag_difference"]
    assert length[(0.6, 1.1)] > length[(0.6, 0.11)] > 0
    assert length[(1.2, 1.1)] > length[(1.2, 0.11)] > 0


def test_drag_difference_refuses_bad_configurations():
    with pytest.raises(ValueError, match="intersects the wall"):
        half_drags(0.6, 0.2 * np.pi, morphology=COARSE)
    with pytest.raises(ValueError, match="no half faces the wall"):
        half_drags(2.0, 0.0, morphology=COARSE)


def test_the_original_omits_exactly_the_cells_where_our_straight_cell_meets_the_wall():
    """Table 1's "·" cells follow from the geometry alone (paper morphology, no solve)."""
    cell = Morphology()
    for row in published_table().itertuples():
        scaled = cell.with_body_scaled(row.body_length / cell.body_length)
        gap = minimum_gap(straight_cell(row.h, np.pi * row.theta_over_pi, scaled))
        assert (gap <= 0) == np.isnan(row.published), row


PUBLISHED_CELLS = (published_table().dropna().drop_duplicates(["h", "theta_over_pi", "body_length"])
                   [["h", "theta_over_pi", "body_length", "published"]].itertuples(index=False, name=None))


@pytest.mark.parametrize("h, theta_over_pi, body_length, published", list(PUBLISHED_CELLS))
def test_paper_resolution_drag_difference_matches_the_original_table(h, theta_over_pi, body_length, published):
    """Every value of Table 1 (24 distinct cells, one decimal) at the paper's mesh. Stated
    tolerance: 7 % for the two discretisations (the original's mesh and quadrature are not
    ours) plus half the last published digit. Measured 2026-12-24: ours lies up to 6.1 % below and
    up to 6.0 % above, at most 5.7 % beyond the printed digit; the tolerance is not 2.5 times
    that, since the difference is the two codes', not an error of either."""
    ours = drag_difference(h, np.pi * theta_over_pi, body_length=body_length)
    assert abs(ours - published) <= 0.07 * published + 0.05


def test_flat_elements_are_the_chord_triangles_and_converge_at_second_order():
    """The flat cell has the curved one's vertices and faces and no edge midpoints. Flat
    elements cut the corners of the surface, an error O(h²) in the element size: the half
    drag of a translating sphere (Stokes: 3πµaU) misses by 2.0 % at 80 elements and 0.54 %
    at 320 (measured), where the curved elements miss by 4e-4 and 4e-5."""
    curved, flat = (straight_cell(0.8, 0.4 * np.pi, COARSE, elements=kind) for kind in ("curved", "flat"))
    assert flat.edge_midpoints is None and curved.edge_midpoints is not None
    assert np.array_equal(flat.vertices, curved.vertices) and np.array_equal(flat.faces, curved.faces)
    radius, errors = 0.4, []
    for subdivisions in (1, 2):
        sphere = icosphere(subdivisions, radius=radius).flattened()
        layer = SingleLayer.assemble(sphere, wall=False)
        density = solve_dense(layer.matrix, np.tile([1.0, 0.0, 0.0], len(layer.nodes))).reshape(-1, 3)
        half = region_integral(sphere, density, np.zeros(3), np.array([0.0, 1.0, 0.0]))[0]
        errors.append(abs(half / (3 * np.pi * radius) - 1))
    assert errors[1] < 0.01 and errors[1] < 0.3 * errors[0]
    with pytest.raises(ValueError, match="elements must be one of"):
        straight_cell(0.8, 0.4 * np.pi, COARSE, elements="quadratic")


def test_comparison_counts_differences_and_omissions():
    table = published_table().rename(columns={"published": "drag_difference"})
    table["drag_difference"] *= 1.05
    table.loc[(table["part"] == "angle") & (table["h"] == 1.2) & (table["theta_over_pi"] == 0.2),
              "drag_difference"] = np.nan
    table.loc[len(table)] = ("angle", 2.0, 0.5, 1.1, 1.0)  # a grid point the original lacks
    # within the interval the printed 8.7 stands for
    table.loc[(table["part"] == "angle") & (table["h"] == 0.8) & (table["theta_over_pi"] == 0.3),
              "drag_difference"] = 8.74
    table.loc[(table["part"] == "body length") & (table["body_length"] == 0.11), "drag_difference"] *= 0.9 / 1.05
    table = pd.concat([table.assign(elements="curved"), table.assign(elements="flat", drag_difference=np.nan)])
    assert published_comparison(table).set_index("elements").loc["flat", "cells"].tolist() == [0, 0]
    comparison = published_comparison(table[table["elements"] == "curved"]).set_index("part")
    assert comparison.loc["angle", "cells"] == 11
    assert comparison.loc["angle", "omitted_by_both"] == 4 and comparison.loc["angle", "omitted_by_one"] == 1
    assert comparison.loc["angle", "min_difference_percent"] == pytest.approx(100 * 0.04 / 8.7)
    assert comparison.loc["angle", "max_difference_percent"] == pytest.approx(5)
    # 5 % of 13.5 is 0.675, of which 0.625 lies beyond the printed value's half interval
    assert comparison.loc["angle", "within_rounding"] == 1
    assert comparison.loc["angle", "max_beyond_rounding_percent"] == pytest.approx(100 * 0.625 / 13.5)
    assert comparison.loc["body length", "cells"] == 16 and comparison.loc["body length", "omitted_by_one"] == 0
    assert comparison.loc["body length", "min_difference_percent"] == pytest.approx(-10)
    assert comparison.loc["body length", "max_abs_difference_percent"] == pytest.approx(10)
    # every cell beyond: 10 % of the smallest, 0.6, is 0.06
    assert comparison.loc["body length", "within_rounding"] == 0
    assert comparison.loc["body length", "max_beyond_rounding_percent"] == pytest.approx(100 * (0.1 * 2.8 - 0.05) / 2.8)
