"""The beat-averaged field: time reversal (pusher = reversed puller), the mirror symmetry
θ → −θ, the free-space limit far from the wall, the averaging-error estimate and the mask."""

import numpy as np
import pytest

from leishsim.analysis.phase_plane import (averaging_error, beat_averaged_velocity, contact_height,
                                           phase_plane_chunk, phase_velocities, plane_swimmer)
from leishsim.dynamics import instantaneous_velocity
from leishsim.dynamics.velocity import lab_mesh, minimum_gap
from leishsim.swimmer.frames import planar_configuration
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote

COARSE = Morphology(body_subdivisions=1, flagellum_bands=11)
PULLER = VirtualPromastigote(COARSE)
PUSHER = PULLER.with_mode("pusher")


@pytest.mark.parametrize("h, theta", [(0.8, 0.4 * np.pi), (1.5, 0.7 * np.pi)])
def test_pusher_field_is_the_reversed_puller(h, theta):
    """The pusher's shape at t is the puller's at −t, so each of its velocities is the
    puller's at the mirrored phase, negated; the averages are negatives up to the
    round-off of the phase differences, ε/h_φ ≈ 2e-11 relative (phases −φ and 2π − φ)."""
    puller = np.array(beat_averaged_velocity(PULLER, h, theta, n_phases=8))
    pusher = np.array(beat_averaged_velocity(PUSHER, h, theta, n_phases=8))
    scale = np.abs(phase_velocities(PULLER, h, theta, n_phases=8)).max()
    assert np.max(np.abs(pusher + puller)) < 1e-9 * scale


@pytest.mark.parametrize("h, theta", [(0.9, 0.35 * np.pi), (1.6, 0.8 * np.pi)])
def test_field_is_mirror_symmetric_in_theta(h, theta):
    """F(h, −θ) = F(h, θ) and G(h, −θ) = −G(h, θ): the mirror image is the cell half a
    beat on, and the staggered mesh makes the discrete problem mirror-symmetric too."""
    hdot, thetadot = beat_averaged_velocity(PULLER, h, theta, n_phases=8)
    hdot_mirror, thetadot_mirror = beat_averaged_velocity(PULLER, h, -theta, n_phases=8)
    scale = np.abs(phase_velocities(PULLER, h, theta, n_phases=8)).max()
    assert abs(hdot_mirror - hdot) < 1e-10 * scale
    assert abs(thetadot_mirror + thetadot) < 1e-10 * scale
    assert abs(thetadot) > 1e-4  # the test is not trivially about zeros


@pytest.mark.parametrize("theta", [0.0, np.pi])
def test_no_turning_head_on_or_facing_away(theta):
    _, thetadot = beat_averaged_velocity(PULLER, 1.6, theta, n_phases=8)
    scale = np.abs(phase_velocities(PULLER, 1.6, theta, n_phases=8)).max()
    assert abs(thetadot) < 1e-10 * scale


def test_far_from_the_wall_the_field_is_free_swimming():
    """ḣ → x̂1·Q Ū_cell and θ̇ → 0 with Ū_cell the free-space beat-averaged velocity."""
    theta = 0.3 * np.pi
    x0, orientation = planar_configuration(40.0, theta)
    times = np.arange(8) * PULLER.period / 8
    free = np.mean([instantaneous_velocity(PULLER, t, x0=x0, orientation=orientation, wall=False)[0]
                    for t in times], axis=0)
    hdot, thetadot = beat_averaged_velocity(PULLER, 40.0, theta, n_phases=8)
    speed = np.linalg.norm(free)
    assert free[0] == pytest.approx(-np.cos(theta) * speed, rel=1e-6)  # swims along its axis
    assert abs(hdot - free[0]) < 0.01 * speed
    assert abs(thetadot) < 1e-3 * speed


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
    assert contact_height(PULLER, np.pi, n_phases=n_phases) == pytest.approx(COARSE.body_length, rel=0.02)


def test_chunk_masks_configurations_that_touch_the_wall():
    theta = 0.5 * np.pi
    edge = contact_height(PULLER, theta, n_phases=16)
    column = phase_plane_chunk(PULLER, [edge - 0.05, edge + 0.05], theta, n_phases=4, contact_gap=1e-3)
    assert column["masked"].tolist() == [True, False]
    assert column.loc[0, ["hdot", "thetadot"]].isna().all()
    assert np.isfinite(column.loc[1, ["hdot", "thetadot", "hdot_error", "thetadot_error"]].to_numpy(float)).all()


def test_a_configuration_through_the_wall_is_refused():
    with pytest.raises(ValueError, match="intersects the wall"):
        beat_averaged_velocity(PULLER, 0.5, 0.1 * np.pi, n_phases=4)


def test_odd_phase_counts_are_refused():
    with pytest.raises(ValueError, match="even"):
        beat_averaged_velocity(PULLER, 2.0, 0.5 * np.pi, n_phases=5)


def test_plane_swimmer_scales_the_body_volume():
    plane = {"mode": "pusher", "body_volume_factor": 0.01}
    cell = plane_swimmer({"body_length": 1.1, "body_diameter": 0.35}, {"amplitude": 0.18}, plane)
    m = cell.morphology
    assert cell.beat.mode == "pusher"
    assert m.body_length * m.body_diameter**2 == pytest.approx(0.01 * 1.1 * 0.35**2, rel=1e-12)
    assert m.body_length / m.body_diameter == pytest.approx(1.1 / 0.35, rel=1e-12)
