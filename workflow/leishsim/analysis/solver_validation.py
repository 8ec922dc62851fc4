"""The boundary element solver against exact solutions: the cases, their errors, convergence.

Each case builds a mesh, solves, and compares with an independent reference from
:mod:`leishsim.stokes.exact`. :func:`validation_table` gathers them at one mesh
resolution; :func:`convergence_study` repeats a few of them over refinements. Lengths
are non-dimensional, µ = 1.
"""

import math

import numpy as np
import pandas as pd

from leishsim.geometry import capped_tube, ellipsoid, icosphere, ringed_spheroid
from leishsim.stokes import exact
from leishsim.stokes.solve import resistance_matrix, solve_mobility

SPHEROID_ASPECT_RATIOS = (2.0, 3.14, 5.0)
#: the flagellum's aspect ratio (length 1.3, diameter 0.03) and one between it and the body's
SLENDER_ASPECT_RATIOS = (20.0, 43.0)
SHEAR_RATE = 1.0


def _row(case, quantity, elements, computed, reference):
    return {"case": case, "quantity": quantity, "elements": int(elements), "computed": float(computed),
            "reference": float(reference), "relative_error": float(abs(computed / reference - 1.0))}


def sphere_free_space(subdivisions, quadrature=None):
    """Sphere of radius 1 in unbounded fluid: translation 6π, rotation 8π (Stokes)."""
    mesh = icosphere(subdivisions)
    R = resistance_matrix(mesh, wall=False, centre=(0, 0, 0), quadrature=quadrature)
    translation, rotation = exact.sphere_resistance(1.0)
    m = len(mesh.faces)
    return [_row("sphere", "translation", m, np.trace(R[:3, :3]) / 3, translation),
            _row("sphere", "rotation", m, np.trace(R[3:, 3:]) / 3, rotation)]


def _spheroid_rows(case, mesh, aspect_ratio, quadrature):
    """The four resistances of a spheroid mesh (semi-axes 1, 1/r, 1/r along x̂1) against Chwang & Wu."""
    R = resistance_matrix(mesh, wall=False, centre=(0, 0, 0), quadrature=quadrature)
    computed = (R[0, 0], (R[1, 1] + R[2, 2]) / 2, R[3, 3], (R[4, 4] + R[5, 5]) / 2)
    names = ("axial translation", "transverse translation", "axial rotation", "transverse rotation")
    reference = exact.prolate_spheroid_resistance(1.0, 1.0 / aspect_ratio)
    return [_row(case, name, len(mesh.faces), c, r) for name, c, r in zip(names, computed, reference)]


def prolate_spheroid(aspect_ratio, subdivisions, quadrature=None):
    """Prolate spheroid, semi-axes (1, 1/r, 1/r) along x̂1, in unbounded fluid (Chwang & Wu 1975),
    on the stretched icosphere of the body's mesh."""
    mesh = ellipsoid((1.0, 1.0 / aspect_ratio, 1.0 / aspect_ratio), subdivisions)
    return _spheroid_rows(f"spheroid r={aspect_ratio:g}", mesh, aspect_ratio, quadrature)


def slender_spheroid(aspect_ratio, rings, points_per_ring, quadrature=None):
    """A slender prolate spheroid (semi-axes 1, 1/r, 1/r) in unbounded fluid against Chwang & Wu (1975),
    exact at any aspect ratio, on the ring mesh of :func:`~leishsim.geometry.ringed_spheroid`:
    the stretched icosphere's elements would be r times longer than wide."""
    mesh = ringed_spheroid(1.0, 1.0 / aspect_ratio, rings=rings, points_per_ring=points_per_ring)
    return _spheroid_rows(f"slender spheroid r={aspect_ratio:g}", mesh, aspect_ratio, quadrature)


def slender_spheroid_near_wall(aspect_ratio, rings, points_per_ring, *, gap_radii, quadrature=None):
    """Diagonal of the resistance (6,) about its centre of the spheroid of :func:`slender_spheroid`
    with its axis along x̂2, parallel to the wall, ``gap_radii`` of its minor semi-axes above it
    (no exact reference: the tests check its self-convergence)."""
    b = 1.0 / aspect_ratio
    centre = (b * (1.0 + gap_radii), 0.0, 0.0)
    axis_along_x2 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    mesh = ringed_spheroid(1.0, b, rings=rings, points_per_ring=points_per_ring).transformed(axis_along_x2, centre)
    return np.diag(resistance_matrix(mesh, wall=True, centre=centre, quadrature=quadrature))


def sphere_near_wall(height_over_radius, subdivisions, quadrature=None):
    """Unit sphere centred at x̂1 = h above the wall: Brenner (1961), O'Neill (1964), GCB (1967)."""
    centre = (height_over_radius, 0.0, 0.0)
    mesh = icosphere(subdivisions, centre=centre)
    R = resistance_matrix(mesh, wall=True, centre=centre, quadrature=quadrature)
    reference = exact.sphere_wall_resistance(1.0, height_over_radius)
    case = f"sphere h/a={height_over_radius:.4f}"
    m = len(mesh.faces)
    entries = {"perpendicular translation": [(0, 0)], "parallel translation": [(1, 1), (2, 2)],
               "parallel rotation": [(4, 4), (5, 5)], "coupling": [(1, 5), (5, 1), (2, 4), (4, 2)]}
    rows = []
    for name, indices in entries.items():
        # the coupling's two entries differ in scale (6πa² vs 8πa²): compare each, report the worst
        errors = [(R[i, j], reference[i, j]) for i, j in indices]
        computed, ref = max(errors, key=lambda pair: abs(pair[0] / pair[1] - 1))
        rows.append(_row(case, name, m, computed, ref))
    return rows


def jeffery_orbit(aspect_ratio, subdivisions, *, angles=12, quadrature=None):
    """Tumbling period of a spheroid in the shear u∞ = γ̇ x̂2 ê1 (Jeffery 1922).

    The angular velocity ω(φ) about x̂3 is solved with the body axis at the angles
    φ_k = πk/angles in the shear plane; the period ∫₀^{2π} dφ/|ω| is then the
    trapezoidal rule of a smooth periodic integrand (error ∝ ((r−1)/(r+1))^{2·angles}).
    """
    body = ellipsoid((1.0, 1.0 / aspect_ratio, 1.0 / aspect_ratio), subdivisions)
    rates = []
    for phi in np.pi * np.arange(angles) / angles:
        c, s = math.cos(phi), math.sin(phi)
        rotated = body.transformed(np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]))
        mobility = solve_mobility(rotated, wall=False, centre=(0, 0, 0), quadrature=quadrature,
                                  background_flow=lambda x: SHEAR_RATE * np.outer(x[:, 1], [1.0, 0.0, 0.0]))
        rates.append(mobility.angular_velocity[2])
    period = 2.0 * np.pi / angles * np.sum(1.0 / np.abs(rates))
    return [_row(f"spheroid r={aspect_ratio:g} in shear", "Jeffery period", len(body.faces), period,
                 exact.jeffery_period(aspect_ratio, SHEAR_RATE))]


def sedimenting_sphere(subdivisions, quadrature=None):
    """Force-driven unit sphere in unbounded fluid: speed F/(6πa)."""
    mesh = icosphere(subdivisions)
    force = np.array([0.0, 0.0, 1.0])
    mobility = solve_mobility(mesh, wall=False, centre=(0, 0, 0), force=force, quadrature=quadrature)
    return [_row("sphere under a force", "speed", len(mesh.faces), mobility.velocity[2],
                 1.0 / exact.sphere_resistance(1.0)[0])]


def thin_tube(points_per_band, bands, cap_rings, *, length=1.3, radius=0.015, quadrature=None):
    """Straight capped tube (the flagellum) in unbounded fluid against slender-body theory."""
    axis = np.array([[0.0, 0.0, 0.0], [length, 0.0, 0.0]])
    mesh = capped_tube(axis, radius, n_bands=bands, points_per_band=points_per_band, cap_rings=cap_rings)
    centre = (length / 2, 0.0, 0.0)
    R = resistance_matrix(mesh, wall=False, centre=centre, quadrature=quadrature)
    computed = (R[0, 0], (R[1, 1] + R[2, 2]) / 2, (R[4, 4] + R[5, 5]) / 2)
    names = ("axial translation", "transverse translation", "transverse rotation")
    reference = exact.slender_body_resistance(length, radius)
    return [_row("tube 1.3 x 0.03", name, len(mesh.faces), c, r) for name, c, r in zip(names, computed, reference)]


def validation_table(subdivisions=2, tube_resolutions=((6, 25, 1),), slender_resolutions=((16, 6),),
                     quadrature=None):
    """Every exact-solution case at one body resolution (20·4^subdivisions triangles), the
    slender spheroids at each (rings, points_per_ring) of ``slender_resolutions``, and the
    flagellum at each (points_per_band, bands, cap_rings) of ``tube_resolutions``."""
    rows = sphere_free_space(subdivisions, quadrature) + sedimenting_sphere(subdivisions, quadrature)
    for ratio in SPHEROID_ASPECT_RATIOS:
        rows += prolate_spheroid(ratio, subdivisions, quadrature)
    for ratio in SLENDER_ASPECT_RATIOS:
        for resolution in slender_resolutions:
            rows += slender_spheroid(ratio, *resolution, quadrature)
    for height in exact.SPHERE_NEAR_WALL[:, 0]:
        rows += sphere_near_wall(height, subdivisions, quadrature)
    rows += jeffery_orbit(3.14, subdivisions, quadrature=quadrature)
    for resolution in tube_resolutions:
        rows += thin_tube(*resolution, quadrature=quadrature)
    return pd.DataFrame(rows)


def convergence_study(subdivision_levels, quadrature=None):
    """Relative errors of three demanding cases over mesh refinements, one row per case and level.

    Cases: the cell body's spheroid (r = 3.14) in axial translation and transverse
    rotation, and the sphere nearest the wall (h/a = 1.1276) in parallel translation.
    """
    rows = []
    for level in subdivision_levels:
        spheroid = prolate_spheroid(3.14, level, quadrature)
        rows += [spheroid[0], spheroid[3]]
        rows += [r for r in sphere_near_wall(exact.SPHERE_NEAR_WALL[0, 0], level, quadrature)
                 if r["quantity"] == "parallel translation"]
    return pd.DataFrame(rows)


def convergence_orders(table):
    """Observed order p of each case of a convergence table, error ∝ h^p ∝ elements^(−p/2):
    the least-squares slope of log(error) against log(elements), times −2."""
    orders = {}
    for (case, quantity), group in table.groupby(["case", "quantity"], sort=False):
        slope = np.polyfit(np.log(group["elements"]), np.log(group["relative_error"]), 1)[0]
        orders[f"{case}: {quantity}"] = -2.0 * slope
    return orders
