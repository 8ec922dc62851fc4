"""The virtual promastigote's mesh over the beat: element counts, material velocities
against the analytic derivative, no contact between body and flagellum."""

import numpy as np
import pytest
from scipy.integrate import quad

from leishsim.swimmer.beat import Beat
from leishsim.swimmer.promastigote import VirtualPromastigote


def analytic_material_velocity(beat, s, t):
    """Velocity and tangent rate of the centreline point at arclength s, by implicit
    differentiation of s(ξ, φ) = s: ∂ξ/∂t = −(∂s/∂t)/(∂s/∂ξ), ∂s/∂t by adaptive quadrature."""
    k, A, w = beat.wavenumber, beat.amplitude, beat.phase_rate
    phase = beat.phase(t)
    xi = beat.parameter_at(s, phase)
    slope = lambda x: A * k * np.cos(k * x + phase)  # noqa: E731
    slope_rate = lambda x: -A * k * np.sin(k * x + phase) * w  # noqa: E731  ∂/∂t of the slope
    ds_dt, _ = quad(lambda x: slope(x) * slope_rate(x) / np.sqrt(1 + slope(x) ** 2), 0.0, xi,
                    epsabs=1e-13, epsrel=1e-13)
    xi_t = -ds_dt / np.sqrt(1 + slope(xi) ** 2)
    x2_t = slope(xi) * xi_t + A * (np.cos(k * xi + phase) - np.cos(phase)) * w
    # tangent T = (1, m)/√(1 + m²) with m the slope at ξ(s, t)
    m = slope(xi)
    m_t = -A * k * k * np.sin(k * xi + phase) * xi_t + slope_rate(xi)
    tangent_t = np.array([-m, 1.0]) * m_t / (1 + m * m) ** 1.5
    return np.array([xi_t, x2_t, 0.0]), np.array([*tangent_t, 0.0])


def test_default_cell_has_the_papers_mesh():
    cell = VirtualPromastigote()
    mesh = cell.mesh(0.0)
    assert len(mesh.faces) == 644 and mesh.is_watertight()
    assert cell.surface_velocity(0.0).shape == mesh.vertices.shape


@pytest.mark.parametrize("mode", ["puller", "pusher"])
@pytest.mark.parametrize("t", [0.0, 0.0371, 0.21])
def test_flagellar_vertex_velocities_match_the_analytic_derivative(mode, t):
    """Vertex p of ring i at arclength s sits at X(s) + r (cos θ_p (T × x̂3) − sin θ_p x̂3),
    θ_p = 2π (p + ½ (i mod 2)) / P (staggered rings), so it moves with dX/dt + r cos θ_p (dT/dt × x̂3)."""
    cell = VirtualPromastigote(beat=Beat(mode=mode))
    m = cell.morphology
    P, bands, caps, r = m.flagellum_points_per_band, m.flagellum_bands, m.flagellum_cap_rings, m.flagellum_diameter / 2
    velocity = cell.surface_velocity(t)[cell.n_body_vertices:]
    arclengths = np.linspace(m.flagellum_base_gap + r, m.flagellum_length - r, bands)
    worst = 0.0
    for b, s in enumerate(arclengths):
        theta = 2 * np.pi * (np.arange(P) + 0.5 * ((caps + b) % 2)) / P
        centre_velocity, tangent_rate = analytic_material_velocity(cell.beat, s, t)
        expected = centre_velocity + r * np.cos(theta)[:, None] * np.cross(tangent_rate, [0.0, 0.0, 1.0])
        ring = velocity[1 + P * (caps + b): 1 + P * (caps + b + 1)]
        worst = max(worst, np.max(np.abs(ring - expected)))
    scale = np.max(np.abs(velocity))
    assert worst <= 1e-7 * scale


def test_body_and_flagellum_never_intersect():
    """Over a beat, every flagellum surface point lies outside the body ellipsoid, and every
    body vertex outside the flagellum: farther than its radius from the part of the
    centreline between the caps' centres (the tube is the set of points within the
    radius of that part)."""
    cell = VirtualPromastigote()
    m = cell.morphology
    a, b = m.body_length / 2, m.body_diameter / 2
    radius = m.flagellum_diameter / 2
    body = cell.body.vertices
    for phase in np.linspace(0.0, 2 * np.pi, 48, endpoint=False):
        flagellum = cell.flagellum(phase)
        points = np.vstack([flagellum.vertices, flagellum.edge_midpoints.reshape(-1, 3)])
        inside = ((points[:, 0] + a) / a) ** 2 + (points[:, 1] / b) ** 2 + (points[:, 2] / b) ** 2
        assert inside.min() > 1.0
        centreline = cell.centreline(phase, samples=4001)
        arclength = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(centreline, axis=0), axis=1))])
        between_caps = centreline[(arclength >= radius) & (arclength <= 0.3)]  # the part near the body
        distance = np.min(np.linalg.norm(body[:, None, :] - between_caps[None, :, :], axis=2))
        assert distance > radius


def test_a_phase_asked_again_reuses_its_flagellum_and_others_do_not_mix():
    """A time step asks for the same phase several times: the kept mesh is the one built,
    immutable, and cells of other shapes or beats get their own."""
    cell = VirtualPromastigote()
    first = cell.flagellum(0.7)
    assert cell.flagellum(0.7) is first and not first.vertices.flags.writeable
    np.testing.assert_array_equal(first.vertices, cell.morphology.flagellum_mesh(cell.centreline(0.7)).vertices)
    pusher = cell.with_mode("pusher")
    assert pusher.flagellum(0.7) is not first
    np.testing.assert_array_equal(pusher.flagellum(0.7).vertices, first.vertices)  # same φ, same shape
    longer = VirtualPromastigote(cell.morphology.with_body_scaled(1.2), cell.beat)
    assert longer.flagellum(0.7) is not first


def test_lowest_points_lie_just_below_the_meshes_lowest():
    """The exact surfaces' lowest point against the paper mesh's (vertices and edge
    midpoints), both modes, random orientations and times: never above it, and within the
    documented 0.007, most of it at the caps."""
    from leishsim.dynamics.velocity import lab_mesh, minimum_gap
    from leishsim.swimmer.frames import rolled_orientation

    rng = np.random.default_rng(5)
    for mode in ("puller", "pusher"):
        cell = VirtualPromastigote().with_mode(mode)
        orientations = np.stack([rolled_orientation(theta, roll) for theta, roll in
                                 zip(rng.uniform(0.0, np.pi, 12), rng.uniform(-np.pi, np.pi, 12))])
        times = rng.uniform(0.0, cell.period, 3)
        lowest = cell.lowest_points(times, orientations)
        assert lowest.shape == (12, 3)
        meshes = np.array([[minimum_gap(lab_mesh(cell, t, np.zeros(3), q)) for t in times] for q in orientations])
        # measured 2026-12-20: up to 6.6e-3 above, over 60 such configurations of each mode; never
        # below by more than the sampling of the minimum, (Δξ)² A k²/8 = 1e-6
        assert np.all(meshes - lowest >= -1e-6) and np.all(meshes - lowest < 0.007)
        np.testing.assert_array_equal(cell.lowest_points(times, orientations[0]), lowest[0])
    # the parallel cell, beat plane containing the wall normal: the beat reaches 2A = 0.36 below
    # the axis at its deepest, the tube's radius 0.015 below that
    parallel = VirtualPromastigote().lowest_points(np.arange(64) / 64 / 2.8, rolled_orientation(0.5 * np.pi, 0.0))
    assert parallel.min() == pytest.approx(-0.375, abs=1e-6)  # 4.1e-7 (2026-12-24): 64 phases sample the deepest
