"""Drag difference between the wall-facing and bulk-facing halves of a translating cell (Table 1).

Walker et al. (2019), §3.2 and Table 1; convention in the package conventions (README.md). The cell, with its
flagellum straight, is held in the phase-plane configuration (h, θ) of
:mod:`leishsim.swimmer.frames` and translated rigidly at unit speed along its x1 axis,
without rotation. Its surface is split by the plane through x0 spanned by x1 and the
beat-plane normal x3, i.e. by the sign of (y − x0)·m with m = ±x2 the plane's normal
pointing away from the wall. With q the force per area on the fluid (for rigid
motion the single-layer density is the physical traction), the axial drag of a half is

    D_half = ∫_half q·x1 dS,

and the drag difference is 100 (D_wall − D_bulk) / D_bulk percent.

The single-layer density is fixed only up to multiples of the normal n on each closed
part (see :mod:`leishsim.stokes.solve`). Each half of a part closes with a flat
section in the cutting plane, whose normal is ±m ⟂ x1, so ∫_half n·x1 dS = 0 and D_half
does not depend on that choice.
"""

import logging
from typing import NamedTuple

import numpy as np
import pandas as pd

from leishsim.dynamics.velocity import minimum_gap
from leishsim.geometry import TriangleMesh, merge
from leishsim.progress import Progress
from leishsim.stokes.solve import SingleLayer, solve_dense
from leishsim.stokes.surface_integrals import region_integral
from leishsim.swimmer.frames import planar_configuration
from leishsim.swimmer.morphology import Morphology

log = logging.getLogger(__name__)

#: element geometries of the table: "curved" (6-node, the exact surface between the
#: vertices) and "flat" (the chord triangles, as in the study's BEM code, most likely)
ELEMENTS = ("curved", "flat")


def straight_cell(h, theta, morphology, *, elements="curved"):
    """Body and straight flagellum of ``morphology`` in the configuration (h, θ), lab frame,
    with curved or flat ``elements`` (:data:`ELEMENTS`)."""
    if elements not in ELEMENTS:
        raise ValueError(f"elements must be one of {ELEMENTS}, got {elements!r}")
    x0, orientation = planar_configuration(h, theta)
    cell = merge(morphology.body_mesh(), morphology.flagellum_mesh())
    return (cell if elements == "curved" else cell.flattened()).transformed(orientation, x0)


class AxialTranslation(NamedTuple):
    """The straight cell translating at unit speed along its axis (µ = 1), lab frame."""

    mesh: TriangleMesh  # body faces, then flagellum faces
    density: np.ndarray  # (n_vertices, 3): vertex values of q, the force per area on the fluid
    base: np.ndarray  # x0, the flagellar base, on the cutting plane
    axis: np.ndarray  # x1, the direction of translation
    away: np.ndarray  # m, the cutting plane's unit normal pointing away from the wall


def axial_translation(h, theta, *, morphology=None, elements="curved", quadrature=None):
    """Solve the straight cell of ``morphology`` (with ``elements`` of :data:`ELEMENTS`) at
    (h, θ) translated along x1 without rotation; lengths in units of 10 µm. Raises
    ValueError if θ is 0 or π (the cutting plane then contains the wall normal and neither
    half faces the wall)."""
    morphology = Morphology() if morphology is None else morphology
    x0, orientation = planar_configuration(h, theta)
    axis, lateral = orientation[:, 0], orientation[:, 1]
    if abs(lateral[0]) < 1e-12:
        raise ValueError(f"θ = {theta:g}: the cutting plane contains the wall normal, so no half faces the wall")
    mesh = straight_cell(h, theta, morphology, elements=elements)
    layer = SingleLayer.assemble(mesh, wall=True, quadrature=quadrature)
    density = solve_dense(layer.matrix, np.tile(axis, len(layer.nodes))).reshape(-1, 3)
    return AxialTranslation(mesh, density, x0, axis, lateral if lateral[0] > 0 else -lateral)


def half_drags(h, theta, *, morphology=None, elements="curved", quadrature=None):
    """Axial drags (D_wall, D_bulk) of the two halves of the translating straight cell
    (:func:`axial_translation`). Raises ValueError if the cell reaches the wall or if θ
    is 0 or π."""
    translation = axial_translation(h, theta, morphology=morphology, elements=elements, quadrature=quadrature)
    return tuple(region_integral(translation.mesh, translation.density, translation.base, sign * translation.away)
                 @ translation.axis for sign in (1.0, -1.0))


def cumulative_axial_drag(translation, stations=41):
    """Axial drag of the wall and bulk halves accumulated along the cell axis.

    At each of ``stations`` equally spaced axial coordinates s, from just behind the cell's
    rear end to just past its front, the drag of each half on the part of the cell with
    (y − x0)·x1 < s: the cut of :func:`half_drags` with a second plane. The last station
    gives D_wall and D_bulk. Returns a DataFrame with ``s`` (units of 10 µm from x0) and ``wall``,
    ``bulk`` (µUL at unit speed U).
    """
    mesh, density, base, axis, away = translation
    extent = (mesh.vertices - base) @ axis
    margin = 0.01 * (extent.max() - extent.min())  # curved elements may bulge past the vertices
    s = np.linspace(extent.min() - margin, extent.max() + margin, stations)
    drags = {half: [region_integral(mesh, density, [base, base + station * axis], [sign * away, axis]) @ axis
                    for station in s]
             for half, sign in (("wall", 1.0), ("bulk", -1.0))}
    return pd.DataFrame({"s": s, **drags})


def drag_difference(h, theta, *, body_length=1.1, morphology=None, elements="curved", quadrature=None):
    """100 (D_wall − D_bulk) / D_bulk, percent, at separation h and angle θ (radians).

    ``body_length`` scales the body at fixed aspect ratio; ``morphology`` gives the other
    dimensions and the mesh resolution (default: the paper's cell); ``elements``: curved
    or flat (:data:`ELEMENTS`). See the module docstring for the definition; raises
    ValueError for a configuration through the wall.
    """
    morphology = Morphology() if morphology is None else morphology
    scaled = morphology.with_body_scaled(body_length / morphology.body_length)
    wall_side, bulk_side = half_drags(h, theta, morphology=scaled, elements=elements, quadrature=quadrature)
    return 100.0 * (wall_side - bulk_side) / bulk_side


TABLE_COLUMNS = ("elements", "part", "h", "theta_over_pi", "body_length", "min_gap", "drag_difference", "status")
#: ``status`` of a grid cell: computed, or left out because the straight cell crosses the wall.
COMPUTED, INSIDE_THE_WALL = "computed", "inside the wall"


def drag_difference_table(settings, *, morphology=None, elements="curved", quadrature=None):
    """Table 1: the drag difference over the grid of the ``drag_difference`` config section.

    ``settings``: dict with ``h``, ``theta_over_pi``, ``body_lengths`` and
    ``body_length_theta_over_pi``. Part "angle" varies θ at the morphology's body length,
    part "body length" varies the body at θ = ``body_length_theta_over_pi`` π. A
    configuration whose straight cell reaches the wall (``min_gap`` ≤ 0) has a NaN drag
    difference and ``status`` "inside the wall", and is logged as a warning. ``elements``:
    curved or flat (:data:`ELEMENTS`). Returns a DataFrame with :data:`TABLE_COLUMNS`.
    """
    morphology = Morphology() if morphology is None else morphology
    cases = [("angle", h, t, morphology.body_length) for h in settings["h"] for t in settings["theta_over_pi"]]
    cases += [("body length", h, settings["body_length_theta_over_pi"], length)
              for h in settings["h"] for length in settings["body_lengths"]]
    progress = Progress(f"drag-difference table, {elements} elements", len(cases), unit="cells")
    rows = []
    for part, h, theta_over_pi, length in cases:
        scaled = morphology.with_body_scaled(length / morphology.body_length)
        gap = minimum_gap(straight_cell(h, np.pi * theta_over_pi, scaled, elements=elements))
        value, status = np.nan, INSIDE_THE_WALL
        if gap > 0:
            value, status = drag_difference(h, np.pi * theta_over_pi, body_length=length, morphology=morphology,
                                            elements=elements, quadrature=quadrature), COMPUTED
        else:
            log.warning("drag_difference: at h = %g, θ = %gπ, body length %g the straight cell reaches %.3g "
                        "into the wall; the cell is marked '%s'", h, theta_over_pi, length, -gap, INSIDE_THE_WALL)
        rows.append((elements, part, float(h), float(theta_over_pi), float(length), float(gap), value, status))
        progress.update(len(rows))
    progress.finish(len(rows))
    return pd.DataFrame(rows, columns=list(TABLE_COLUMNS))


#: Walker et al. (2019), Table 1, in per cent: for each h, the values at θ/π = 0.2, 0.3,
#: 0.4, 0.5 (body length 1.1), then at body length 0.11, 0.44, 0.77, 1.1 (θ = 0.4π);
#: None where the straight cell intersects the wall.
PUBLISHED_TABLE_1 = {
    0.6: (None, None, 11.0, 13.5, 2.8, 3.9, 6.9, 11.0),
    0.8: (None, 8.7, 7.2, 8.3, 1.4, 2.2, 4.3, 7.2),
    1.0: (None, 5.1, 5.1, 5.7, 0.9, 1.5, 3.0, 5.1),
    1.2: (3.5, 3.9, 3.9, 4.1, 0.6, 1.1, 2.3, 3.9),
}
#: The original prints one decimal, so a published value v stands for [v − 0.05, v + 0.05].
PUBLISHED_HALF_INTERVAL = 0.05
_KEYS = ["part", "h", "theta_over_pi", "body_length"]
COMPARISON_COLUMNS = ("elements", "part", "cells", "min_difference_percent", "max_difference_percent",
                      "max_abs_difference_percent", "within_rounding", "max_beyond_rounding_percent",
                      "omitted_by_both", "omitted_by_one")


def published_table():
    """:data:`PUBLISHED_TABLE_1` as rows of ``_KEYS`` and ``published`` (NaN: omitted)."""
    rows = []
    for h, values in PUBLISHED_TABLE_1.items():
        for theta_over_pi, value in zip((0.2, 0.3, 0.4, 0.5), values[:4]):
            rows.append(("angle", h, theta_over_pi, 1.1, value))
        for length, value in zip((0.11, 0.44, 0.77, 1.1), values[4:]):
            rows.append(("body length", h, 0.4, length, value))
    return pd.DataFrame(rows, columns=_KEYS + ["published"]).astype({"published": float})


def with_published(table, how="left"):
    """``table`` (:data:`TABLE_COLUMNS`) joined with :func:`published_table` (``how``:
    "left" keeps every row, "inner" only the grid points the original has), adding
    ``difference_from_published_percent`` = 100 (ours / published − 1) and
    ``beyond_rounding_percent`` = 100 max(0, |ours − published| − 0.05) / published, how far
    ours lies outside the interval the printed value stands for
    (:data:`PUBLISHED_HALF_INTERVAL`; 0 inside it). The grid values are rounded to 6
    decimals, as they come from the config and from literals."""
    rounded = {key: table[key].round(6) for key in _KEYS[1:]}
    out = table.assign(**rounded).merge(published_table(), on=_KEYS, how=how)
    difference = out["drag_difference"] - out["published"]
    out["difference_from_published_percent"] = 100.0 * difference / out["published"]
    out["beyond_rounding_percent"] = 100.0 * (difference.abs() - PUBLISHED_HALF_INTERVAL).clip(lower=0.0) / out[
        "published"]
    return out


def published_comparison(table):
    """Our Table 1 against the original's, one row per element geometry and part, over the
    grid points both have (:data:`COMPARISON_COLUMNS`): ``cells`` with two values, the range
    ``min/max_difference_percent`` of their difference and its largest magnitude
    ``max_abs_difference_percent``; ``within_rounding``, the cells whose value lies within
    the interval the printed one stands for, and ``max_beyond_rounding_percent``, the
    farthest of the others beyond it (per cent of the published value, 0 if none);
    ``omitted_by_both`` and ``omitted_by_one``, the cells where both or only one of the two
    find that the straight cell meets the wall."""
    rows = []
    for (elements, part), group in with_published(table, how="inner").groupby(["elements", "part"], sort=False):
        ours, theirs = group["drag_difference"].isna(), group["published"].isna()
        difference = group["difference_from_published_percent"].dropna()
        beyond = group["beyond_rounding_percent"].dropna()
        rows.append({"elements": elements, "part": part, "cells": len(difference),
                     "min_difference_percent": difference.min(), "max_difference_percent": difference.max(),
                     "max_abs_difference_percent": difference.abs().max(), "within_rounding": int((beyond == 0).sum()),
                     "max_beyond_rounding_percent": beyond.max() if len(beyond) else np.nan,
                     "omitted_by_both": int((ours & theirs).sum()), "omitted_by_one": int((ours ^ theirs).sum())})
    return pd.DataFrame(rows, columns=list(COMPARISON_COLUMNS))
