"""Surface meshes: counts, convergence to exact area and volume, closure, orientation,
edge midpoints of the quadratic elements.

Exact references: sphere and ellipsoid volume 4/3 π abc; ellipsoid area
4π abc R_G(a⁻², b⁻², c⁻²) (Carlson's symmetric integral, DLMF 19.33.1), checked
against the closed-form prolate spheroid; capsule area 2π r (L − 2r) + 4π r² and
volume π r² (L − 2r) + 4/3 π r³. Geometric errors of a flat-faced inscribed mesh
are O(h²), so halving h must divide them by ≈ 4. The area of the 6-node quadratic
elements through vertices and edge midpoints on the exact surface converges at
O(h⁴), so halving h divides its error by ≈ 16. A tube about a curved centreline
has the capsule's area too: by Weyl's tube formula the cylinder part has area
2π r × its length whatever the curvature.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq
from scipy.spatial import cKDTree
from scipy.special import elliprg

from leishsim.geometry import TriangleMesh, capped_tube, ellipsoid, icosphere, merge, ringed_spheroid

CELL_BODY_AXES = (0.55, 0.175, 0.175)
TRIAXIAL_AXES = (1.0, 0.7, 0.4)
FLAGELLUM_LENGTH = 1.3
FLAGELLUM_RADIUS = 0.015
# x2 = AMPLITUDE [sin(WAVENUMBER x1 + PHASE) − sin PHASE], x3 = 0
AMPLITUDE, WAVENUMBER, PHASE = 0.18, 2 * np.pi / 1.3, 0.7


def ellipsoid_area(a, b, c):
    return 4 * np.pi * a * b * c * elliprg(a**-2, b**-2, c**-2)


def capsule_area(length, radius):
    return 2 * np.pi * radius * (length - 2 * radius) + 4 * np.pi * radius**2


def capsule_volume(length, radius):
    return np.pi * radius**2 * (length - 2 * radius) + 4 / 3 * np.pi * radius**3


def orders(errors):
    """Observed orders log2(e_k / e_{k+1}) for a mesh size halving per level."""
    errors = np.asarray(errors)
    return np.log2(errors[:-1] / errors[1:])


def assert_second_order(errors):
    assert np.all(np.diff(errors) < 0), errors
    assert 1.8 <= orders(errors)[-1] <= 2.2, (errors, orders(errors))


def assert_fourth_order(errors):
    assert np.all(np.diff(errors) < 0), errors
    assert np.all((3.5 <= orders(errors)) & (orders(errors) <= 4.5)), (errors, orders(errors))


def collapsed_gauss_rule(n):
    """Points ξ, η (n²,) and weights (n²,) on the triangle ξ, η ≥ 0, ξ + η ≤ 1: n-point
    Gauss–Legendre in u, v ∈ [0, 1] mapped by ξ = u, η = (1 − u) v, weight × (1 − u)."""
    nodes, weights = np.polynomial.legendre.leggauss(n)
    u, w = (nodes + 1) / 2, weights / 2
    xi, eta = np.repeat(u, n), np.tile(u, n) * (1 - np.repeat(u, n))
    return xi, eta, np.repeat(w, n) * np.tile(w, n) * (1 - xi)


def quadratic_area(mesh, n_gauss=8):
    """Σ_f ∫ |∂x/∂ξ × ∂x/∂η| dξ dη of the 6-node Lagrange map x = Σ_i N_i(ξ, η) x_i, nodes
    v0, v1, v2 at (0, 0), (1, 0), (0, 1) and the edge midpoints of 01, 12, 20 at (½, 0),
    (½, ½), (0, ½); with λ = (1 − ξ − η, ξ, η): N_k = λ_k (2λ_k − 1), N_kl = 4 λ_k λ_l."""
    xi, eta, weights = collapsed_gauss_rule(n_gauss)
    l0, l1, l2 = 1 - xi - eta, xi, eta
    zero = np.zeros_like(xi)
    d_xi = np.stack([1 - 4 * l0, 4 * l1 - 1, zero, 4 * (l0 - l1), 4 * l2, -4 * l2])
    d_eta = np.stack([1 - 4 * l0, zero, 4 * l2 - 1, -4 * l1, 4 * l1, 4 * (l0 - l2)])
    nodes = np.concatenate([mesh.vertices[mesh.faces], mesh.edge_midpoints], axis=1)
    tangent_xi = np.einsum("nq,fnc->fqc", d_xi, nodes)
    tangent_eta = np.einsum("nq,fnc->fqc", d_eta, nodes)
    return float(np.sum(np.linalg.norm(np.cross(tangent_xi, tangent_eta), axis=2) @ weights))


def chord_midpoints(mesh):
    corners = mesh.vertices[mesh.faces]
    return 0.5 * (corners + np.roll(corners, -1, axis=1))


def cylinder_faces(n_bands, points_per_band, cap_rings):
    """Face slice between the first and last band: strips of 2P faces per ring pair after
    the P faces of the start fan."""
    return slice(points_per_band * (1 + 2 * cap_rings), points_per_band * (1 + 2 * (cap_rings + n_bands - 1)))


def flagellum_centreline(n_points=200):
    """Planar sinusoid in x1x2, sampled at n_points, its x1 range cut to arclength 1.3."""

    def speed(x1):
        return np.hypot(1.0, AMPLITUDE * WAVENUMBER * np.cos(WAVENUMBER * x1 + PHASE))

    end = brentq(lambda x1: quad(speed, 0, x1)[0] - FLAGELLUM_LENGTH, 0.5, FLAGELLUM_LENGTH)
    x1 = np.linspace(0, end, n_points)
    x2 = AMPLITUDE * (np.sin(WAVENUMBER * x1 + PHASE) - np.sin(PHASE))
    return np.stack([x1, x2, np.zeros_like(x1)], axis=1)


def chord_spline(points):
    """The interpolant the tube is defined on: not-a-knot cubic in cumulative chord length."""
    knots = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    return CubicSpline(knots, points, axis=0)


def arclength_of(spline):
    """s(t) of a spline by adaptive quadrature, knot interval by knot interval (its speed
    is only C² at the knots)."""

    def integral(a, b):
        return quad(lambda u: np.linalg.norm(spline(u, 1)), a, b, epsabs=1e-15, epsrel=1e-13)[0]

    knots = spline.x
    at_knots = np.concatenate([[0], np.cumsum([integral(a, b) for a, b in zip(knots[:-1], knots[1:])])])

    def arclength(t):
        i = min(np.searchsorted(knots, t, side="right") - 1, len(knots) - 2)
        return at_knots[i] + integral(knots[i], t)

    return arclength


def nearest_parameters(spline, points, n_samples=20001, newton_steps=6):
    """Spline parameters of the points nearest to ``points`` (n, 3): sampling, then Newton."""
    t_samples = np.linspace(spline.x[0], spline.x[-1], n_samples)
    _, nearest = cKDTree(spline(t_samples)).query(points)
    t = t_samples[nearest]
    for _ in range(newton_steps):
        offset = spline(t) - points
        velocity = spline(t, 1)
        slope = np.sum(velocity**2, axis=1) + np.sum(offset * spline(t, 2), axis=1)
        t = np.clip(t - np.sum(offset * velocity, axis=1) / slope, spline.x[0], spline.x[-1])
    return t


def ring_slices(n_bands, points_per_band, cap_rings):
    """Vertex slices of each ring in the documented order (start pole, rings, end pole)."""
    n_rings = n_bands + 2 * cap_rings
    return [slice(1 + i * points_per_band, 1 + (i + 1) * points_per_band) for i in range(n_rings)]


def straight_centreline(n_points=2):
    """Oblique straight centreline of length 1.3 through (0.1, −0.2, 0.3), unevenly sampled."""
    start, direction = np.array([0.1, -0.2, 0.3]), np.array([2.0, -1.0, 2.0]) / 3.0
    s = FLAGELLUM_LENGTH * np.linspace(0, 1, n_points) ** 1.5
    return start + s[:, None] * direction


MESHES = {
    "icosphere": lambda: icosphere(3, radius=0.7, centre=(1.0, -2.0, 0.5)),
    "cell body": lambda: ellipsoid(CELL_BODY_AXES, 2, centre=(0.3, 0.0, 1.0)),
    "triaxial ellipsoid": lambda: ellipsoid(TRIAXIAL_AXES, 3),
    "straight tube": lambda: capped_tube(straight_centreline(), FLAGELLUM_RADIUS),
    "curved tube": lambda: capped_tube(flagellum_centreline(), FLAGELLUM_RADIUS),
    "slender spheroid": lambda: ringed_spheroid(1.0, 1.0 / 43, rings=24, points_per_ring=6),
}


# ---- counts ------------------------------------------------------------------------


@pytest.mark.parametrize("k", range(5))
def test_icosphere_counts(k):
    mesh = icosphere(k)
    assert mesh.faces.shape == (20 * 4**k, 3)
    assert mesh.vertices.shape == (10 * 4**k + 2, 3)


@pytest.mark.parametrize(
    "points_per_band, n_bands, cap_rings", [(6, 25, 1), (3, 2, 0), (8, 5, 3), (5, 11, 2)]
)
def test_tube_counts(points_per_band, n_bands, cap_rings):
    mesh = capped_tube(
        straight_centreline(),
        FLAGELLUM_RADIUS,
        n_bands=n_bands,
        points_per_band=points_per_band,
        cap_rings=cap_rings,
    )
    rings = n_bands + 2 * cap_rings
    assert len(mesh.faces) == 2 * points_per_band * rings
    assert len(mesh.vertices) == points_per_band * rings + 2


def test_study_resolutions():
    assert len(capped_tube(flagellum_centreline(), FLAGELLUM_RADIUS).faces) == 324
    assert len(ellipsoid(CELL_BODY_AXES, 2).faces) == 320


# ---- convergence -------------------------------------------------------------------


def test_carlson_area_matches_closed_forms():
    a, b = CELL_BODY_AXES[:2]
    e = np.sqrt(1 - (b / a) ** 2)
    prolate = 2 * np.pi * b**2 * (1 + a / (b * e) * np.arcsin(e))
    assert ellipsoid_area(a, b, b) == pytest.approx(prolate, rel=1e-13)
    assert ellipsoid_area(0.7, 0.7, 0.7) == pytest.approx(4 * np.pi * 0.49, rel=1e-14)


def test_sphere_converges_at_second_order():
    radius = 0.7
    meshes = [icosphere(k, radius, centre=(1.0, 2.0, 3.0)) for k in range(2, 6)]
    assert_second_order([abs(m.area / (4 * np.pi * radius**2) - 1) for m in meshes])
    assert_second_order([abs(m.volume / (4 / 3 * np.pi * radius**3) - 1) for m in meshes])


@pytest.mark.parametrize("semi_axes", [CELL_BODY_AXES, TRIAXIAL_AXES])
def test_ellipsoid_converges_at_second_order(semi_axes):
    meshes = [ellipsoid(semi_axes, k) for k in range(2, 6)]
    assert_second_order([abs(m.area / ellipsoid_area(*semi_axes) - 1) for m in meshes])
    assert_second_order([abs(m.volume / (4 / 3 * np.pi * np.prod(semi_axes)) - 1) for m in meshes])


def test_straight_tube_converges_at_second_order():
    # doubling the intervals (n_bands − 1, cap_rings + 1) and points_per_band halves h exactly
    levels = [(6 * 2**i, 24 * 2**i + 1, 2 ** (i + 1) - 1) for i in range(4)]
    meshes = [
        capped_tube(straight_centreline(), FLAGELLUM_RADIUS, points_per_band=p, n_bands=n, cap_rings=c)
        for p, n, c in levels
    ]
    exact_area = capsule_area(FLAGELLUM_LENGTH, FLAGELLUM_RADIUS)
    exact_volume = capsule_volume(FLAGELLUM_LENGTH, FLAGELLUM_RADIUS)
    assert_second_order([abs(m.area / exact_area - 1) for m in meshes])
    assert_second_order([abs(m.volume / exact_volume - 1) for m in meshes])


# ---- closure, orientation, quality ---------------------------------------------------


@pytest.mark.parametrize("name", MESHES)
def test_closed_outward_and_well_shaped(name):
    mesh = MESHES[name]()
    assert mesh.is_watertight()
    assert mesh.normals_outward() and mesh.volume > 0
    assert mesh.degenerate_faces().size == 0
    # a much stricter shape bound than degeneracy: area > 0.01 (longest edge)²
    assert mesh.degenerate_faces(tol=0.01).size == 0
    mesh.check()


@pytest.mark.parametrize(
    "mesh, centre",
    [
        (icosphere(3, radius=0.7, centre=(1.0, -2.0, 0.5)), (1.0, -2.0, 0.5)),
        (ellipsoid(CELL_BODY_AXES, 2, centre=(0.3, 0.0, 1.0)), (0.3, 0.0, 1.0)),
        (ellipsoid(TRIAXIAL_AXES, 3), (0.0, 0.0, 0.0)),
    ],
)
def test_star_shaped_normals_point_away_from_centre(mesh, centre):
    assert np.all(np.sum(mesh.normals * (mesh.centroids - centre), axis=1) > 0)
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, rtol=0, atol=1e-14)


@pytest.mark.parametrize(
    "centreline", [straight_centreline(), flagellum_centreline()], ids=["straight", "curved"]
)
def test_tube_normals_point_away_from_core(centreline):
    # the core is the centreline over [r, L − r]: every cap is star-shaped about its end,
    # while the centreline's own ends touch the cap apexes
    mesh = capped_tube(centreline, FLAGELLUM_RADIUS)
    spline = chord_spline(centreline)
    t = np.linspace(spline.x[0], spline.x[-1], 20001)
    points = spline(t)
    s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    core = points[(s >= FLAGELLUM_RADIUS) & (s <= s[-1] - FLAGELLUM_RADIUS)]
    _, nearest = cKDTree(core).query(mesh.centroids)
    assert np.all(np.sum(mesh.normals * (mesh.centroids - core[nearest]), axis=1) > 0)


@pytest.mark.parametrize("n_points", [2, 5])
@pytest.mark.parametrize("points_per_band, n_bands, cap_rings", [(7, 6, 3), (3, 2, 0), (6, 25, 1)])
def test_straight_tube_nodes_lie_on_the_capsule(n_points, points_per_band, n_bands, cap_rings):
    centreline = straight_centreline(n_points)
    start, end = centreline[0], centreline[-1]
    direction = (end - start) / np.linalg.norm(end - start)
    resolution = dict(points_per_band=points_per_band, n_bands=n_bands, cap_rings=cap_rings)
    mesh = capped_tube(centreline, FLAGELLUM_RADIUS, **resolution)
    core_start, core_end = FLAGELLUM_RADIUS, FLAGELLUM_LENGTH - FLAGELLUM_RADIUS
    for points in (mesh.vertices, mesh.edge_midpoints.reshape(-1, 3)):
        axial = np.clip((points - start) @ direction, core_start, core_end)
        distance = np.linalg.norm(points - (start + axial[:, None] * direction), axis=1)
        assert np.max(np.abs(distance - FLAGELLUM_RADIUS)) < 1e-14
    assert np.allclose(mesh.vertices[[0, -1]], [start, end], rtol=0, atol=1e-14)


def test_curved_tube_bands_sit_at_radius_and_equal_arclength():
    centreline = flagellum_centreline()
    n_bands, points_per_band, cap_rings = 25, 6, 1
    mesh = capped_tube(centreline, FLAGELLUM_RADIUS)
    spline = chord_spline(centreline)
    arclength = arclength_of(spline)
    length = arclength(spline.x[-1])
    assert length == pytest.approx(FLAGELLUM_LENGTH, rel=1e-6)

    bands = ring_slices(n_bands, points_per_band, cap_rings)[cap_rings : cap_rings + n_bands]
    cylinder = np.concatenate([mesh.vertices[band] for band in bands])
    foot = spline(nearest_parameters(spline, cylinder))
    assert np.max(np.abs(np.linalg.norm(cylinder - foot, axis=1) - FLAGELLUM_RADIUS)) < 1e-9

    # a regular polygon's vertex mean is its centre, here the band's centreline point
    centres = np.array([mesh.vertices[band].mean(axis=0) for band in bands])
    t_centres = nearest_parameters(spline, centres)
    assert np.max(np.linalg.norm(spline(t_centres) - centres, axis=1)) < 1e-12
    s_centres = np.array([arclength(t) for t in t_centres])
    expected = np.linspace(FLAGELLUM_RADIUS, length - FLAGELLUM_RADIUS, n_bands)
    assert np.max(np.abs(s_centres - expected)) < 1e-10

    # cap apexes are within O(κ r²) of the centreline ends
    assert np.max(np.linalg.norm(mesh.vertices[[0, -1]] - centreline[[0, -1]], axis=1)) < 1e-3


def test_planar_tube_is_symmetric_about_its_plane():
    mesh = capped_tube(flagellum_centreline(), FLAGELLUM_RADIUS, points_per_band=7, cap_rings=2)
    for points in (mesh.vertices, mesh.edge_midpoints.reshape(-1, 3)):
        distance, _ = cKDTree(points).query(points * [1.0, 1.0, -1.0])
        assert np.max(distance) < 1e-13


def face_set(mesh, decimals=12):
    """The faces of a mesh as a set of unordered corner triples (rounded coordinates)."""
    corners = np.round(mesh.vertices[mesh.faces], decimals) + 0.0  # + 0.0 turns −0.0 into 0.0
    return {tuple(sorted(map(tuple, face))) for face in corners}


@pytest.mark.parametrize("mirror", [[1.0, 1.0, -1.0], [1.0, -1.0, 1.0]], ids=["own plane", "in-plane normal"])
def test_planar_tube_triangulation_is_mirror_symmetric(mirror):
    # staggered rings with even P: the tube about the mirrored centreline is the mirrored
    # tube, faces included (mirroring x2 is the beat half a period on, workflow/leishsim/README.md)
    centreline = flagellum_centreline()
    mirrored_tube = capped_tube(centreline * mirror, FLAGELLUM_RADIUS)
    tube = capped_tube(centreline, FLAGELLUM_RADIUS)
    image = TriangleMesh(tube.vertices * mirror, tube.faces[:, ::-1])
    assert face_set(mirrored_tube) == face_set(image)


def test_tube_frame_does_not_twist_about_a_helix():
    # helix of radius R and pitch R per radian: curvature = torsion = 1/(2R)
    helix_radius, turns = 0.25, 1.5
    u = np.linspace(0, 2 * np.pi * turns, 600)
    centreline = np.stack([helix_radius * np.cos(u), helix_radius * np.sin(u), helix_radius * u], axis=1)
    n_bands, points_per_band = 101, 8
    mesh = capped_tube(centreline, 0.05, n_bands=n_bands, points_per_band=points_per_band, cap_rings=0)
    # rings of the same stagger: every other one
    bands = ring_slices(n_bands, points_per_band, 0)[::2]
    centres = np.array([mesh.vertices[band].mean(axis=0) for band in bands])
    # in an even ring vertex 0 is at angle 0 (normal N), vertex P/4 at angle π/2 (binormal T × N)
    normal = np.array([mesh.vertices[band][0] for band in bands]) - centres
    binormal = np.array([mesh.vertices[band][points_per_band // 4] for band in bands]) - centres
    spacing = np.linalg.norm(np.diff(centres, axis=0), axis=1).mean()
    rotation_about_tangent = np.sum(normal[1:] * binormal[:-1], axis=1) / 0.05**2
    # a Frenet frame would turn by torsion × spacing per band; the RMF only at O(spacing²)
    torsion = 1 / (2 * helix_radius)
    assert np.max(np.abs(rotation_about_tangent)) < 0.1 * torsion * spacing


# ---- rigid motions and merging -----------------------------------------------------


def test_rigid_motion_preserves_area_volume_and_closure():
    mesh = capped_tube(flagellum_centreline(), FLAGELLUM_RADIUS)
    q, r = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))
    rotation = q * np.sign(np.diag(r))
    rotation *= np.sign(np.linalg.det(rotation))
    offset = np.array([0.4, -1.0, 2.5])
    moved = mesh.transformed(rotation, offset)
    assert moved.area == pytest.approx(mesh.area, rel=1e-13)
    assert moved.volume == pytest.approx(mesh.volume, rel=1e-12)
    assert moved.is_watertight()
    assert np.allclose(moved.normals, mesh.normals @ rotation.T, rtol=0, atol=1e-12)
    assert np.allclose(moved.edge_midpoints, mesh.edge_midpoints @ rotation.T + offset, rtol=0, atol=1e-14)
    shifted = mesh.translated(offset)
    assert np.allclose(shifted.centroids, mesh.centroids + offset, rtol=0, atol=1e-15)
    assert np.array_equal(shifted.edge_midpoints, mesh.edge_midpoints + offset)
    assert shifted.volume == pytest.approx(mesh.volume, rel=1e-12)
    flat = TriangleMesh(mesh.vertices, mesh.faces)
    assert flat.translated(offset).edge_midpoints is None
    assert flat.transformed(rotation, offset).edge_midpoints is None


def test_merge_sums_parts():
    small, large = icosphere(2, 0.3), icosphere(1, 0.5, centre=(2.0, 0.0, 0.0))
    merged = merge(small, large)
    assert merged.area == pytest.approx(small.area + large.area, rel=1e-14)
    assert merged.volume == pytest.approx(small.volume + large.volume, rel=1e-14)
    assert len(merged.faces) == len(small.faces) + len(large.faces)
    assert np.array_equal(merged.faces[len(small.faces) :], large.faces + len(small.vertices))
    assert np.array_equal(merged.edge_midpoints, np.concatenate([small.edge_midpoints, large.edge_midpoints]))
    merged.check()


def test_merge_gives_flat_parts_their_chord_midpoints():
    curved, flat = icosphere(1, 0.5), TriangleMesh(*RIGHT_TRIANGLE)
    merged = merge(flat, curved)
    assert np.array_equal(merged.edge_midpoints[:1], [[[0.5, 0, 0], [0.5, 0.5, 0], [0, 0.5, 0]]])
    assert np.array_equal(merged.edge_midpoints[1:], curved.edge_midpoints)
    assert merge(flat, flat).edge_midpoints is None


def test_element_size_is_longest_edge():
    mesh = TriangleMesh([[0, 0, 0], [3, 0, 0], [0, 4, 0]], [[0, 1, 2]])
    assert np.allclose(mesh.edge_lengths, [[3, 5, 4]])
    assert mesh.element_size[0] == 5
    assert mesh.areas[0] == 6 and np.allclose(mesh.normals, [[0, 0, 1]])


# ---- quadratic elements --------------------------------------------------------------

def test_quadratic_area_of_chord_midpoints_is_the_flat_area():
    mesh = ellipsoid(TRIAXIAL_AXES, 2)
    flat = TriangleMesh(mesh.vertices, mesh.faces, chord_midpoints(mesh))
    assert quadratic_area(flat) == pytest.approx(mesh.area, rel=1e-14)


def assert_shared_edges_have_identical_midpoints(mesh):
    start, end = mesh.faces, np.roll(mesh.faces, -1, axis=1)
    key = (np.minimum(start, end) * len(mesh.vertices) + np.maximum(start, end)).ravel()
    order = np.argsort(key, kind="stable")
    # a closed mesh holds each undirected edge exactly twice, so sorted keys pair up
    pairs = key[order].reshape(-1, 2)
    assert np.all(pairs[:, 0] == pairs[:, 1]) and np.all(np.diff(pairs[:, 0]) > 0)
    midpoints = mesh.edge_midpoints.reshape(-1, 3)[order].reshape(-1, 2, 3)
    assert np.array_equal(midpoints[:, 0], midpoints[:, 1])


def assert_midpoints_are_near_their_chord_midpoints(mesh):
    assert mesh.edge_midpoints.shape == (len(mesh.faces), 3, 3)
    assert not mesh.edge_midpoints.flags.writeable
    offset = np.linalg.norm(mesh.edge_midpoints - chord_midpoints(mesh), axis=2)
    assert np.all(offset < 0.3 * mesh.edge_lengths)


@pytest.mark.parametrize("name", MESHES)
def test_midpoints_are_shared_and_near_their_chord_midpoints(name):
    mesh = MESHES[name]()
    assert_shared_edges_have_identical_midpoints(mesh)
    assert_midpoints_are_near_their_chord_midpoints(mesh)


@pytest.mark.parametrize("points_per_band, n_bands, cap_rings", [(3, 2, 0), (8, 5, 3), (7, 4, 2)])
def test_tube_midpoints_are_shared_and_near_chords_at_any_resolution(points_per_band, n_bands, cap_rings):
    resolution = dict(points_per_band=points_per_band, n_bands=n_bands, cap_rings=cap_rings)
    mesh = capped_tube(flagellum_centreline(), FLAGELLUM_RADIUS, **resolution)
    assert_shared_edges_have_identical_midpoints(mesh)
    assert_midpoints_are_near_their_chord_midpoints(mesh)


@pytest.mark.parametrize(
    "semi_axes, centre", [(TRIAXIAL_AXES, (0.0, 0.0, 0.0)), (CELL_BODY_AXES, (0.3, -0.1, 1.0))]
)
def test_ellipsoid_midpoints_lie_on_it_and_are_the_next_refinement(semi_axes, centre):
    for k in range(4):
        mesh = ellipsoid(semi_axes, k, centre=centre)
        midpoints = mesh.edge_midpoints.reshape(-1, 3)
        residual = np.sum(((midpoints - centre) / semi_axes) ** 2, axis=1) - 1
        assert np.max(np.abs(residual)) <= 1e-14
        distance, _ = cKDTree(ellipsoid(semi_axes, k + 1, centre=centre).vertices).query(midpoints)
        assert np.max(distance) == 0


@pytest.mark.parametrize("semi_axes", [CELL_BODY_AXES, TRIAXIAL_AXES, (0.7, 0.7, 0.7)])
def test_ellipsoid_quadratic_area_converges_at_fourth_order(semi_axes):
    meshes = [ellipsoid(semi_axes, k) for k in range(1, 5)]
    exact = ellipsoid_area(*semi_axes)
    flat_errors = [abs(m.area / exact - 1) for m in meshes]
    quadratic_errors = [abs(quadratic_area(m) / exact - 1) for m in meshes]
    assert_fourth_order(quadratic_errors)
    assert np.all(np.array(quadratic_errors) < np.array(flat_errors))


@pytest.mark.parametrize(
    "centreline", [straight_centreline(), flagellum_centreline()], ids=["straight", "curved"]
)
def test_tube_quadratic_area_converges_at_fourth_order(centreline):
    # doubling the intervals (n_bands − 1, cap_rings + 1) and points_per_band halves h exactly
    levels = [(6 * 2**i, 24 * 2**i + 1, 2 ** (i + 1) - 1) for i in range(4)]
    meshes = [
        capped_tube(centreline, FLAGELLUM_RADIUS, points_per_band=p, n_bands=n, cap_rings=c)
        for p, n, c in levels
    ]
    spline = chord_spline(centreline)
    exact = capsule_area(arclength_of(spline)(spline.x[-1]), FLAGELLUM_RADIUS)
    flat_errors = [abs(m.area / exact - 1) for m in meshes]
    quadratic_errors = [abs(quadratic_area(m) / exact - 1) for m in meshes]
    assert_second_order(flat_errors)
    assert_fourth_order(quadratic_errors)
    assert np.all(np.array(quadratic_errors) < np.array(flat_errors))


@pytest.mark.parametrize("rings, points_per_ring", [(2, 3), (7, 6), (24, 8)])
def test_ringed_spheroid_nodes_lie_on_it(rings, points_per_ring):
    a, b = 1.0, 1.0 / 43
    mesh = ringed_spheroid(a, b, rings=rings, points_per_ring=points_per_ring)
    assert len(mesh.faces) == 2 * rings * points_per_ring and len(mesh.vertices) == rings * points_per_ring + 2
    for points in (mesh.vertices, mesh.edge_midpoints.reshape(-1, 3)):
        residual = (points[:, 0] / a) ** 2 + (points[:, 1] ** 2 + points[:, 2] ** 2) / b**2 - 1
        assert np.max(np.abs(residual)) <= 1e-13
    assert_shared_edges_have_identical_midpoints(mesh)
    assert_midpoints_are_near_their_chord_midpoints(mesh)


def test_ringed_spheroid_quadratic_area_converges_at_fourth_order():
    """Against the prolate spheroid's area 2πb² (1 + a arcsin(e)/(b e)); halving the polar and
    the angular spacing together halves h."""
    a, b = 1.0, 0.2
    e = math.sqrt(1 - (b / a) ** 2)
    exact = 2 * np.pi * b**2 * (1 + a / (b * e) * math.asin(e))
    meshes = [ringed_spheroid(a, b, rings=8 * 2**i - 1, points_per_ring=6 * 2**i) for i in range(4)]
    assert_second_order([abs(m.area / exact - 1) for m in meshes])
    assert_fourth_order([abs(quadratic_area(m) / exact - 1) for m in meshes])


def test_curved_tube_midpoints_sit_at_radius_and_half_band_arclength():
    centreline = flagellum_centreline()
    n_bands, points_per_band, cap_rings = 25, 6, 1
    mesh = capped_tube(centreline, FLAGELLUM_RADIUS)
    spline = chord_spline(centreline)
    cylinder = mesh.edge_midpoints[cylinder_faces(n_bands, points_per_band, cap_rings)]
    points = cylinder.reshape(-1, 3)
    foot = spline(nearest_parameters(spline, points))
    assert np.max(np.abs(np.linalg.norm(points - foot, axis=1) - FLAGELLUM_RADIUS)) < 1e-9

    # each strip between rings lists the P faces with an edge on the nearer ring
    # (A_p, A_{p+1}, B) or (A_p, B_{p+1}, B_p), then the P others; edge 20 of the first
    # kind, B_p → A_p, joins the rings at the angle halfway between those two vertices,
    # so these midpoints form, per ring pair, a regular polygon about the half band
    strips = cylinder.reshape(n_bands - 1, 2, points_per_band, 3, 3)
    halfway = strips[:, 0, :, 2]
    centres = halfway.mean(axis=1)
    t_centres = nearest_parameters(spline, centres)
    assert np.max(np.linalg.norm(spline(t_centres) - centres, axis=1)) < 1e-12
    arclength = arclength_of(spline)
    length = arclength(spline.x[-1])
    band_arclengths = np.linspace(FLAGELLUM_RADIUS, length - FLAGELLUM_RADIUS, n_bands)
    expected = 0.5 * (band_arclengths[:-1] + band_arclengths[1:])
    assert np.max(np.abs([arclength(t) for t in t_centres] - expected)) < 1e-10


# ---- quality checks detect defects -------------------------------------------------


def test_checks_detect_defects():
    sphere = icosphere(1)
    open_mesh = TriangleMesh(sphere.vertices, sphere.faces[1:])
    assert not open_mesh.is_watertight()
    with pytest.raises(ValueError, match="no oppositely oriented partner"):
        open_mesh.check()

    one_flipped = sphere.faces.copy()
    one_flipped[0] = one_flipped[0, ::-1]
    assert not TriangleMesh(sphere.vertices, one_flipped).is_watertight()
    with pytest.raises(ValueError, match="more than one face"):
        TriangleMesh(sphere.vertices, one_flipped).check()

    inverted = TriangleMesh(sphere.vertices, sphere.faces[:, ::-1])
    assert inverted.is_watertight() and not inverted.normals_outward()
    assert inverted.volume == pytest.approx(-sphere.volume, rel=1e-14)
    with pytest.raises(ValueError, match="oriented inward"):
        inverted.check()

    vertices = np.vstack([sphere.vertices, [[0, 0, 5], [1, 0, 5], [2, 0, 5]]])
    n = len(sphere.vertices)
    faces = np.vstack([sphere.faces, [[n, n + 1, n + 2], [0, 0, 1]]])
    flawed = TriangleMesh(vertices, faces)
    assert flawed.degenerate_faces().tolist() == [len(sphere.faces), len(sphere.faces) + 1]
    with pytest.raises(ValueError, match="2 degenerate faces"):
        flawed.check()


RIGHT_TRIANGLE = ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
REFLECTION = np.diag([1.0, 1.0, -1.0])
# three quarters of a circle of radius 0.1: curvature 10, too tight for a tube of radius 0.12
TIGHT_ARC = [[0.1 * np.cos(u), 0.1 * np.sin(u), 0.0] for u in np.linspace(0, 1.5 * np.pi, 20)]


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: TriangleMesh(np.zeros((3, 2)), [[0, 1, 2]]), r"vertices must have shape \(n, 3\)"),
        (lambda: TriangleMesh(RIGHT_TRIANGLE[0], [0, 1, 2]), r"faces must have shape \(m, 3\)"),
        (lambda: TriangleMesh(RIGHT_TRIANGLE[0], [[0.0, 1.0, 2.0]]), "integer vertex indices"),
        (lambda: TriangleMesh(RIGHT_TRIANGLE[0], [[0, 1, 3]]), r"face indices must lie in \[0, 3\)"),
        (lambda: TriangleMesh([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]), "finite"),
        (lambda: TriangleMesh(*RIGHT_TRIANGLE, np.zeros((1, 3))), r"edge_midpoints must have shape \(m, 3"),
        (lambda: TriangleMesh(*RIGHT_TRIANGLE, np.zeros((2, 3, 3))), r"edge_midpoints must have shape"),
        (lambda: TriangleMesh(*RIGHT_TRIANGLE, np.full((1, 3, 3), np.inf)), "edge_midpoints must be finite"),
        (lambda: TriangleMesh(*RIGHT_TRIANGLE, np.full((1, 3, 3), "a")), "edge_midpoints must be real"),
        (lambda: TriangleMesh(*RIGHT_TRIANGLE).transformed(REFLECTION), "proper"),
        (lambda: TriangleMesh(*RIGHT_TRIANGLE).transformed(2 * np.eye(3)), "orthogonal"),
        (lambda: TriangleMesh(*RIGHT_TRIANGLE).translated([1, 2]), "offset must be 3"),
        (lambda: merge(), "at least one mesh"),
        (lambda: icosphere(-1), "subdivisions must be an integer >= 0"),
        (lambda: icosphere(1.5), "subdivisions must be an integer"),
        (lambda: icosphere(True), "subdivisions must be an integer"),
        (lambda: icosphere(1, radius=0.0), "radius must be a positive"),
        (lambda: ellipsoid((1.0, -0.5, 1.0), 1), "semi_axes must be positive"),
        (lambda: ellipsoid((1.0, 0.5), 1), "semi_axes must be 3"),
        (lambda: capped_tube([[0, 0, 0]], 0.1), r"k >= 2"),
        (lambda: capped_tube([[0, 0, 0], [0, 0, 0], [1, 0, 0]], 0.1), "distinct"),
        (lambda: capped_tube([[0, 0, 0], [1, 0, 0]], -0.1), "radius must be a positive"),
        (lambda: capped_tube([[0, 0, 0], [0.2, 0, 0]], 0.1), "must exceed the cap diameter"),
        (lambda: capped_tube([[0, 0, 0], [1, 0, 0]], 0.1, n_bands=1), "n_bands must be an integer >= 2"),
        (lambda: capped_tube([[0, 0, 0], [1, 0, 0]], 0.1, points_per_band=2), "points_per_band"),
        (lambda: capped_tube([[0, 0, 0], [1, 0, 0]], 0.1, cap_rings=-1), "cap_rings"),
        (lambda: capped_tube(TIGHT_ARC, 0.12), "curvature"),
        (lambda: ringed_spheroid(1.0, 0.0, rings=4, points_per_ring=6), "semi_minor must be a positive"),
        (lambda: ringed_spheroid(1.0, 0.1, rings=1, points_per_ring=6), "rings must be an integer >= 2"),
        (lambda: ringed_spheroid(1.0, 0.1, rings=4, points_per_ring=2), "points_per_ring"),
    ],
)
def test_invalid_input_raises(build, message):
    with pytest.raises(ValueError, match=message):
        build()


@pytest.mark.parametrize("knots", [2, 3, 4, 7, 60])
def test_not_a_knot_spline_is_scipys(knots):
    """The tube's own spline against SciPy's CubicSpline (not-a-knot ends by default): values,
    first and second derivatives inside and beyond the knots, to round-off."""
    from leishsim.geometry.spline import NotAKnotSpline

    rng = np.random.default_rng(knots)
    x, y = np.cumsum(rng.random(knots) + 0.1), rng.standard_normal((knots, 3))
    t = np.linspace(x[0] - 0.2, x[-1] + 0.2, 301)
    ours, scipys = NotAKnotSpline(x, y), CubicSpline(x, y, axis=0)
    for derivative in range(3):
        reference = scipys(t, derivative)
        scale = max(np.abs(reference).max(), 1.0)
        assert np.abs(ours(t, derivative) - reference).max() < 1e-13 * scale


def test_not_a_knot_spline_reproduces_a_cubic():
    from leishsim.geometry.spline import NotAKnotSpline

    x = np.array([0.0, 0.3, 1.0, 1.2, 2.5])
    cubic = np.stack([1 - 2 * x + 0.5 * x**3, x**2], axis=1)
    t = np.linspace(-0.5, 3.0, 41)
    np.testing.assert_allclose(NotAKnotSpline(x, cubic)(t), np.stack([1 - 2 * t + 0.5 * t**3, t**2], axis=1),
                               atol=1e-12)
    with pytest.raises(ValueError, match="increasing knots"):
        NotAKnotSpline([0.0, 0.0, 1.0], np.zeros((3, 2)))
