"""The beat-averaged field: time reversal (pusher = reversed puller), the mirror symmetry
θ → −θ, the free-space limit far from the wall, the averaging-error estimate and the mask."""

import numpy as np
import pytest

from leishsim.analysis.phase_plane import (COLUMNS, averaging_error, clear_heights, contact_height,
                                           phase_plane_chunk, phase_samples, planar_rates, plane_swimmer,
                                           time_reversed)
from leishsim.dynamics import instantaneous_velocity
from leishsim.dynamics.velocity import lab_mesh, minimum_gap
from leishsim.swimmer.frames import planar_configuration
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote

COARSE = Morphology(body_subdivisions=1, flagellum_bands=11)
PULLER = VirtualPromastigote(COARSE)
PUSHER = PULLER.with_mode("pusher")


def phase_velocities(swimmer, h, theta, *, n_phases):
    """(ḣ, θ̇) = (U₁, −Ω₃) of the frozen planar configuration (h, θ) at n phases, shape (n, 2)."""
    x0, orientation = planar_configuration(h, theta)
    return phase_samples(swimmer, x0, orientation, planar_rates, n_phases=n_phases)


@pytest.mark.parametrize("h, theta", [(0.8, 0.4 * np.pi), (1.5, 0.7 * np.pi)])
def test_pusher_field_is_the_reversed_puller(h, theta):
    """The pusher's shape at t is the puller's at −t, so each of its velocities is the
    puller's at the mirrored phase, negated; the averages are negatives up to the
    round-off of the phase differences, ε/h_φ ≈ 2e-11 relative (phases −φ and 2π − φ)."""
    puller = np.array(phase_velocities(PULLER, h, theta, n_phases=8).mean(axis=0))
    pusher = np.array(phase_velocities(PUSHER, h, theta, n_phases=8).mean(axis=0))
    scale = np.abs(phase_velocities(PULLER, h, theta, n_phases=8)).max()
    assert np.max(np.abs(pusher + puller)) < 1e-9 * scale


def test_a_derived_pusher_column_is_the_solved_one():
    """What the workflow derives (:func:`time_reversed` of the puller's chunk) against the
    pusher's chunk solved from its own beat, over two angles, one height masked: the same
    mask, gaps and averaging errors, and F, G to the round-off of the phase differences."""
    edge = contact_height(PULLER, 0.5 * np.pi, n_phases=16)
    heights, thetas = [edge - 0.05, 1.2], [0.35 * np.pi, 0.5 * np.pi]
    derived = time_reversed(phase_plane_chunk(PULLER, heights, thetas, n_phases=4, contact_gap=1e-3))
    solved = phase_plane_chunk(PUSHER, heights, thetas, n_phases=4, contact_gap=1e-3)
    assert list(derived.columns) == list(solved.columns) == list(COLUMNS) and len(solved) == 4
    assert derived["masked"].tolist() == solved["masked"].tolist() == [True, False, True, False]
    np.testing.assert_allclose(derived[["h", "theta", "min_gap"]], solved[["h", "theta", "min_gap"]],
                               rtol=0, atol=1e-12)
    computed = ~solved["masked"]
    scale = np.abs(solved.loc[computed, ["hdot", "thetadot"]].to_numpy()).max()
    for column in ("hdot", "thetadot", "hdot_error", "thetadot_error"):
        assert np.max(np.abs(derived.loc[computed, column] - solved.loc[computed, column])) < 1e-9 * scale


def test_plane_chunks_and_time_reversal_twins():
    from leishsim.analysis.phase_plane import theta_chunks, time_reversal_sources

    assert theta_chunks(21, 7) == [list(range(0, 7)), list(range(7, 14)), list(range(14, 21))]
    assert theta_chunks(3, 2) == [[0, 1], [2]] and theta_chunks(2, 5) == [[0, 1]]
    with pytest.raises(ValueError, match="thetas_per_job"):
        theta_chunks(3, 0)
    grid = {"h": {"start": 0.3, "stop": 3.0, "points": 19}, "theta_over_pi": {"start": 0.0, "stop": 1.0, "points": 21}}
    planes = {"puller": {"mode": "puller", "body_volume_factor": 1.0, **grid},
              "pusher": {"mode": "pusher", "body_volume_factor": 1.0, **grid},
              "small_pusher": {"mode": "pusher", "body_volume_factor": 0.01, **grid},  # no puller twin
              "coarse_pusher": {"mode": "pusher", "body_volume_factor": 1.0, **grid,
                                "h": {"start": 0.3, "stop": 3.0, "points": 10}}}
    assert time_reversal_sources(planes) == {"pusher": "puller"}


@pytest.mark.parametrize("h, theta", [(0.9, 0.35 * np.pi), (1.6, 0.8 * np.pi)])
def test_field_is_mirror_symmetric_in_theta(h, theta):
    """F(h, −θ) = F(h, θ) and G(h, −θ) = −G(h, θ): the mirror image is the cell half a
    beat on, and the staggered mesh makes the discrete problem mirror-symmetric too."""
    hdot, thetadot = phase_velocities(PULLER, h, theta, n_phases=8).mean(axis=0)
    hdot_mirror, thetadot_mirror = phase_velocities(PULLER, h, -theta, n_phases=8).mean(axis=0)
    scale = np.abs(phase_velocities(PULLER, h, theta, n_phases=8)).max()
    assert abs(hdot_mirror - hdot) < 1e-10 * scale
    assert abs(thetadot_mirror + thetadot) < 1e-10 * scale
    assert abs(thetadot) > 1e-4  # the test is not trivially about zeros


@pytest.mark.parametrize("theta", [0.0, np.pi])
def test_no_turning_head_on_or_facing_away(theta):
    _, thetadot = phase_velocities(PULLER, 1.6, theta, n_phases=8).mean(axis=0)
    scale = np.abs(phase_velocities(PULLER, 1.6, theta, n_phases=8)).max()
    assert abs(thetadot) < 1e-10 * scale


def test_far_from_the_wall_the_field_decays_to_free_swimming_as_a_force_dipole():
    """ḣ → −U cos θ and θ̇ → 0, U the free-space beat-averaged speed (no wall in its solves).

    A force-free swimmer's far field is a force dipole, whose wall image moves it by O(h⁻²) and
    turns it at O(h⁻³) (Berke, Turner, Berg & Lauga 2008, PRL 101, 038102): each doubling of h
    divides the deviations by 4 and 8. Measured 2026-12-24 at θ = 0.35π: exponents 1.86 and 1.91
    for ḣ, 3.07 and 3.05 for θ̇ over h = 10, 20, 40; at h = 40, 2.1e-5 U and 1.0e-6 U.
    """
    theta = 0.35 * np.pi
    x0, orientation = planar_configuration(40.0, theta)
    times = np.arange(8) * PULLER.period / 8
    free = np.mean([instantaneous_velocity(PULLER, t, x0=x0, orientation=orientation, wall=False)[0]
                    for t in times], axis=0)
    speed = np.linalg.norm(free)
    assert free[0] == pytest.approx(-np.cos(theta) * speed, rel=1e-9)  # swims along its axis (5e-11)
    heights = np.array([10.0, 20.0, 40.0])
    rates = np.array([phase_velocities(PULLER, h, theta, n_phases=8).mean(axis=0) for h in heights])
    hdot_deviation, thetadot_deviation = np.abs(rates[:, 0] - free[0]) / speed, np.abs(rates[:, 1]) / speed
    assert np.all(np.abs(np.log2(hdot_deviation[:-1] / hdot_deviation[1:]) - 2.0) <= 0.25), hdot_deviation
    assert np.all(np.abs(np.log2(thetadot_deviation[:-1] / thetadot_deviation[1:]) - 3.0) <= 0.15), thetadot_deviation
    assert hdot_deviation[-1] <= 5e-5 and thetadot_deviation[-1] <= 2.5e-6


def test_the_production_mesh_is_converged_at_a_mid_field_point():
    """(ḣ, θ̇) at h = 1, θ = 0.35π, averaged over 8 phases, on the paper's mesh (body 320 elements,
    flagellum 6 points × 25 bands) and two finer ones (flagellum 9 × 37; body 1280 elements and
    flagellum 12 × 49). Measured 2026-12-24 against the finest: the paper's mesh 4.0e-4 off in ḣ
    and 1.8e-3 in θ̇, the middle one 9.2e-5 and 4.5e-4."""
    x0, orientation = planar_configuration(1.0, 0.35 * np.pi)
    meshes = [Morphology(), Morphology(flagellum_points_per_band=9, flagellum_bands=37, flagellum_cap_rings=2),
              Morphology(body_subdivisions=3, flagellum_points_per_band=12, flagellum_bands=49, flagellum_cap_rings=3)]
    rates = np.array([phase_samples(VirtualPromastigote(mesh), x0, orientation, planar_rates, n_phases=8,
                                    keep_states=False).mean(axis=0) for mesh in meshes])
    production_error, middle_error = (np.abs(rates[:2] / rates[2] - 1))
    assert np.all(production_error <= 2.5 * np.array([4.0e-4, 1.8e-3])), production_error
    assert np.all(middle_error <= 0.5 * production_error), (middle_error, production_error)


def test_averaging_error_estimate_bounds_the_doubled_average():
    h, theta = 0.7, 0.45 * np.pi
    samples = phase_velocities(PULLER, h, theta, n_phases=16)
    estimate = averaging_error(samples[::2])  # |8-point − 4-point|
    doubled = np.abs(samples.mean(axis=0) - samples[::2].mean(axis=0))  # |16-point − 8-point|
    assert np.all(doubled < estimate)


def test_contact_height_is_where_the_lowest_phase_touches():
    theta, n_phases = 0.3 * np.pi, 8
    edge = contact_height(PULLER, theta, n_phases=n_phases)
    times = np.arange(n_phases) * PULLER.period / n_phases
    x0, orientation = planar_configuration(edge, theta)
    gaps = [minimum_gap(lab_mesh(PULLER, t, x0, orientation)) for t in times]
    assert min(gaps) == pytest.approx(0.0, abs=1e-12)
    # facing away, the body's rear pole is lowest: h at contact is the body length
    assert contact_height(PULLER, np.pi, n_phases=n_phases) == pytest.approx(COARSE.body_length, rel=1e-12)


def test_clear_heights_bound_the_mask_from_above():
    """The config check's heights (exact surfaces, no mesh) against the mask's (the paper
    mesh's contact height at 4n phases, plus the contact gap): never below, so a grid the
    check refuses has no point the job would solve, and within the documented 0.007."""
    cell = VirtualPromastigote()
    thetas = np.pi * np.array([0.1, 0.35, 0.5, 0.65, 0.9])
    clear = clear_heights(cell, thetas, n_phases=4, contact_gap=1e-3)
    mask = np.array([contact_height(cell, theta, n_phases=16) for theta in thetas]) + 1e-3
    # measured 2026-12-20: 0 to 6.3e-3 above on the paper planes' grids (n = 16)
    assert np.all(clear - mask >= -1e-12) and np.all(clear - mask < 0.007)


def test_chunk_masks_configurations_that_touch_the_wall():
    theta = 0.5 * np.pi
    edge = contact_height(PULLER, theta, n_phases=16)
    column = phase_plane_chunk(PULLER, [edge - 0.05, edge + 0.05], theta, n_phases=4, contact_gap=1e-3)
    assert column["masked"].tolist() == [True, False]
    assert column.loc[0, ["hdot", "thetadot"]].isna().all()
    assert np.isfinite(column.loc[1, ["hdot", "thetadot", "hdot_error", "thetadot_error"]].to_numpy(float)).all()


def test_a_configuration_through_the_wall_is_refused():
    with pytest.raises(ValueError, match="intersects the wall"):
        phase_velocities(PULLER, 0.5, 0.1 * np.pi, n_phases=4).mean(axis=0)


def test_odd_phase_counts_are_refused():
    with pytest.raises(ValueError, match="even"):
        phase_velocities(PULLER, 2.0, 0.5 * np.pi, n_phases=5).mean(axis=0)


def test_plane_swimmer_scales_the_body_volume():
    plane = {"mode": "pusher", "body_volume_factor": 0.01}
    cell = plane_swimmer({"body_length": 1.1, "body_diameter": 0.35}, {"amplitude": 0.18}, plane)
    m = cell.morphology
    assert cell.beat.mode == "pusher"
    assert m.body_length * m.body_diameter**2 == pytest.approx(0.01 * 1.1 * 0.35**2, rel=1e-12)
    assert m.body_length / m.body_diameter == pytest.approx(1.1 / 0.35, rel=1e-12)
