"""The virtual promastigote's dynamics: symmetries the equations must keep, agreement with
free space far from the wall, mesh convergence, Heun's order, and the wall's refusals."""

import numpy as np
import pandas as pd
import pytest

from leishsim.dynamics import StepControl, WallForce, instantaneous_velocity, simulate
from leishsim.dynamics.integrate import VELOCITY_COLUMNS, trajectory_prefix, trajectory_state
from leishsim.swimmer.beat import Beat
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote

CELL = VirtualPromastigote()
COARSE = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=11))
PERIOD = CELL.period


def planar(theta):
    """Orientation with the beat plane containing the wall normal: cell x3 = lab x̂3 and
    the cell x1 axis at angle θ from the direction into the wall (θ = π/2: parallel)."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[-c, -s, 0.0], [s, -c, 0.0], [0.0, 0.0, 1.0]])  # columns x1, x3 × x1, x3


def stacked(U, W):
    return np.concatenate([U, W])


def test_planar_configuration_moves_in_its_plane():
    for t in (0.0, 0.1):
        U, W = instantaneous_velocity(CELL, t, x0=(0.5, 0.3, 0.0), orientation=planar(0.4 * np.pi))
        scale = max(np.abs(U).max(), np.abs(W).max())
        assert max(abs(U[2]), abs(W[0]), abs(W[1])) <= 1e-10 * scale


def test_pusher_is_the_time_reversed_puller():
    pusher = CELL.with_mode("pusher")
    for t in (0.03, 0.19):
        puller_motion = stacked(*instantaneous_velocity(CELL, -t, x0=(0.6, 0.0, 0.1), orientation=planar(1.2)))
        pusher_motion = stacked(*instantaneous_velocity(pusher, t, x0=(0.6, 0.0, 0.1), orientation=planar(1.2)))
        assert np.max(np.abs(pusher_motion + puller_motion)) <= 1e-10 * np.max(np.abs(puller_motion))


def test_far_from_the_wall_the_velocities_are_those_of_free_space():
    orientation = planar(0.3 * np.pi)
    for t in (0.0, 0.15):
        near = stacked(*instantaneous_velocity(CELL, t, x0=(50.0, 0.0, 0.0), orientation=orientation))
        free = stacked(*instantaneous_velocity(CELL, t, x0=(0.0, 0.0, 0.0), orientation=orientation, wall=False))
        # 3.8e-6 at h = 50 (2026-12-24): a force dipole's image, O(h⁻²) with a small coefficient
        assert np.max(np.abs(near - free)) <= 1e-5 * np.max(np.abs(free))


def test_moving_along_the_wall_or_turning_about_its_normal_changes_nothing():
    x0, orientation, t = np.array([0.45, 0.2, -0.1]), planar(0.45 * np.pi), 0.07
    U, W = instantaneous_velocity(COARSE, t, x0=x0, orientation=orientation)
    scale = max(np.abs(U).max(), np.abs(W).max())
    shifted = instantaneous_velocity(COARSE, t, x0=x0 + [0.0, 3.7, -1.3], orientation=orientation)
    assert np.max(np.abs(stacked(*shifted) - stacked(U, W))) <= 1e-10 * scale
    angle = 0.83
    turn = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(angle), -np.sin(angle)], [0.0, np.sin(angle), np.cos(angle)]])
    U_t, W_t = instantaneous_velocity(COARSE, t, x0=turn @ x0, orientation=turn @ orientation)
    assert np.max(np.abs(stacked(U_t, W_t) - stacked(turn @ U, turn @ W))) <= 1e-10 * scale


def beat_averaged_speed(cell, phases=6):
    velocities = [instantaneous_velocity(cell, k * cell.period / phases, x0=(0, 0, 0), orientation=np.eye(3),
                                         wall=False)[0] for k in range(phases)]
    return np.linalg.norm(np.mean(velocities, axis=0))


def test_free_swimming_speed_is_converged_at_the_default_mesh():
    refined = VirtualPromastigote(Morphology(body_subdivisions=3, flagellum_points_per_band=12,
                                             flagellum_bands=49, flagellum_cap_rings=3))
    default, fine = beat_averaged_speed(CELL), beat_averaged_speed(refined)
    assert abs(default / fine - 1) < 5e-4  # 2.2e-4 (2026-12-24)


def test_heun_is_second_order_in_the_step():
    """Positions and orientations after 0.1 time units (0.28 beats) in the bulk, against a
    run with a 16 times smaller step."""
    start = dict(x0=(0.0, 0.0, 0.0), orientation=planar(0.3), duration=0.1, wall=False)

    def end_state(steps):
        trajectory = simulate(COARSE, control=StepControl.fixed(0.1 / steps), **start)
        assert len(trajectory) == steps + 1 and trajectory["status"].iloc[-1] == "completed"
        _, x0, Q = trajectory_state(trajectory.iloc[-1])
        return np.concatenate([x0, Q.ravel()])

    reference = end_state(32)
    errors = [np.max(np.abs(end_state(steps) - reference)) for steps in (2, 4, 8)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 1.8), (errors, orders)


def test_orientation_stays_a_proper_rotation():
    trajectory = simulate(COARSE, x0=(0.0, 0.0, 0.0), orientation=planar(0.3), duration=0.2,
                          control=StepControl.fixed(0.02), wall=False)
    for _, row in trajectory.iterrows():
        Q = trajectory_state(row)[2]
        assert np.max(np.abs(Q.T @ Q - np.eye(3))) <= 1e-14 and np.linalg.det(Q) > 0


HEAD_ON = dict(x0=(1.21, 0.0, 0.0), orientation=planar(0.0), duration=1.0,
               control=StepControl(max_step=PERIOD / 10, min_step=1e-4, reference_gap=0.1))


def test_head_on_approach_without_a_wall_force_ends_in_contact_before_crossing():
    trajectory = simulate(COARSE, **HEAD_ON)
    assert trajectory["status"].iloc[-1] == "contact"
    assert (trajectory["status"].iloc[:-1] == "running").all()
    assert trajectory["min_gap"].min() >= HEAD_ON["control"].contact_gap
    assert trajectory["t"].iloc[-1] < HEAD_ON["duration"]
    # refused steps are halved down to min_step, so contact is declared close to the wall
    assert trajectory["min_gap"].iloc[-1] < 0.01


def test_head_on_approach_with_the_wall_force_never_crosses_the_wall():
    trajectory = simulate(COARSE, wall_force=WallForce(1e4), **HEAD_ON)
    assert trajectory["status"].iloc[-1] == "completed"
    assert trajectory["min_gap"].min() > 0.0
    # the swimmer was stopped: it came within a few force ranges of the wall
    assert trajectory["min_gap"].min() < 0.1


def test_runs_that_differ_in_their_wall_force_alone_share_their_approach_row_for_row():
    force = WallForce(1e4)
    # head on from further out: the swimmer comes within the force's reach (0.28) 10 steps in
    start = {**HEAD_ON, "x0": (1.45, 0.0, 0.0), "duration": 16 * HEAD_ON["control"].max_step}
    approach = simulate(COARSE, stop_gap=force.reach, keep_start_velocities=True, **start)
    assert approach["status"].iloc[-1] == "stopped" and len(approach) >= 3
    assert approach["min_gap"].min() >= force.reach
    assert approach[list(VELOCITY_COLUMNS)].iloc[:-1].notna().all().all()
    runs = {}
    for name, wall_force in (("passive", None), ("forced", force)):
        runs[name] = simulate(COARSE, wall_force=wall_force, **start)
        resumed = simulate(COARSE, wall_force=wall_force, resume_from=approach, **start)
        pd.testing.assert_frame_equal(resumed, runs[name], check_exact=True)
    # the two runs are the approach to its last row, and part in the step after it, where
    # the force first acts
    shared = len(approach)
    for run in runs.values():
        pd.testing.assert_frame_equal(run.iloc[:shared].drop(columns="status"),
                                      approach.iloc[:shared].drop(columns=["status", *VELOCITY_COLUMNS]),
                                      check_exact=True)
    assert not runs["passive"].iloc[shared][["x0_1", "q_11"]].equals(runs["forced"].iloc[shared][["x0_1", "q_11"]])
    # a run that ends before the approach does is the approach cut at its end
    short = {**start, "duration": 2 * HEAD_ON["control"].max_step}
    pd.testing.assert_frame_equal(simulate(COARSE, wall_force=force, resume_from=approach, **short),
                                  simulate(COARSE, wall_force=force, **short), check_exact=True)


def test_a_configuration_through_the_wall_is_refused():
    with pytest.raises(ValueError, match="intersects the wall"):
        instantaneous_velocity(CELL, 0.0, x0=(0.1, 0.0, 0.0), orientation=planar(np.pi / 2))


def test_a_wall_force_without_a_wall_is_refused():
    with pytest.raises(ValueError, match="needs the wall"):
        instantaneous_velocity(CELL, 0.0, x0=(0.0, 0.0, 0.0), orientation=np.eye(3), wall=False,
                               wall_force=WallForce(1.0))


def test_unknown_beat_mode_is_refused():
    with pytest.raises(ValueError, match="mode"):
        VirtualPromastigote(beat=Beat(mode="swimmer"))


def test_a_shorter_run_is_the_first_part_of_a_longer_one_row_for_row():
    # the head-on approach cut after 8 of its largest steps, and at 28 (after its contact)
    step = HEAD_ON["control"].max_step
    settings = {**HEAD_ON, "duration": 28 * step}
    full = simulate(COARSE, **settings)
    short = simulate(COARSE, **{**settings, "duration": 8 * step})
    assert full["status"].iloc[-1] == "contact" and short["status"].iloc[-1] == "completed"
    clock = {"control": HEAD_ON["control"], "t0": 0.0, "period": PERIOD}
    pd.testing.assert_frame_equal(trajectory_prefix(full, duration=8 * step, **clock), short, check_exact=True)
    pd.testing.assert_frame_equal(trajectory_prefix(full, duration=28 * step, **clock), full, check_exact=True)
    with pytest.raises(ValueError, match="before t = "):
        trajectory_prefix(short, duration=28 * step, **clock)
    with pytest.raises(ValueError, match="grid of the largest step"):
        trajectory_prefix(full, duration=7.5 * step, **clock)
