"""Reading long-time trajectories: the configuration (h, θ, ψ), running period means,
outcomes, the contact point on the mesh, the step comparison, and run specs."""

import numpy as np
import pandas as pd
import pytest

from leishsim.analysis.long_time import (classify, configuration_path, contact_point,
                                         run_summary, running_mean_difference, running_period_mean,
                                         start_and_end_meshes, step_check, sweep_ends, window_drifts)
from leishsim.analysis.phase_plane import contact_height
from leishsim.analysis.run_spec import RunSpec, prefix_sources, shared_approach_groups, step_check_runs
from leishsim.analysis.runs import approach_problem, run_swimmer
from leishsim.swimmer.frames import rolled_orientation
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote

COARSE = Morphology(body_subdivisions=1, flagellum_bands=11)
CELL = VirtualPromastigote(COARSE)
PERIOD = CELL.period


def table(t, h, theta, roll=None, status="completed"):
    """A trajectory table with x0 = (h, 0, 0) and the rolled orientation."""
    roll = np.zeros_like(t) if roll is None else roll
    rows = []
    for time, height, angle, turn in zip(t, h, theta, roll):
        Q = rolled_orientation(angle, turn)
        row = {"t": time, "x0_1": height, "x0_2": 0.0, "x0_3": 0.0, "status": "running", "min_gap": 1.0}
        row.update({f"q_{i + 1}{j + 1}": Q[i, j] for i in range(3) for j in range(3)})
        rows.append(row)
    frame = pd.DataFrame(rows)
    frame.loc[frame.index[-1], "status"] = status
    return frame


def test_configuration_path_recovers_height_angle_and_roll_separately():
    t = np.linspace(0, 1, 5)
    path = configuration_path(table(t, 1 + t, np.pi * (0.3 + 0.1 * t), 0.2 * t))
    assert np.allclose(path["h"], 1 + t)
    assert np.allclose(path["theta"], np.pi * (0.3 + 0.1 * t), rtol=1e-13)
    assert np.allclose(path["roll"], 0.2 * t, rtol=1e-13, atol=1e-15)


def test_roll_stays_continuous_through_a_half_turn():
    t = np.linspace(0, 1, 41)
    path = configuration_path(table(t, np.ones_like(t), np.full_like(t, 0.4 * np.pi), 0.9 * np.pi + 0.3 * t))
    assert np.allclose(path["roll"], 0.9 * np.pi + 0.3 * t, rtol=1e-12)


def test_running_mean_removes_the_beat_and_keeps_the_drift():
    t = np.linspace(0.0, 6 * PERIOD, 601)
    h = 0.8 + 0.05 * t + 0.02 * np.sin(2 * np.pi * t / PERIOD + 0.4)
    averaged = running_period_mean(configuration_path(table(t, h, np.full_like(t, 1.5))), PERIOD)
    assert averaged["t"].iloc[0] == pytest.approx(PERIOD / 2, rel=1e-9)
    assert np.allclose(averaged["h"], 0.8 + 0.05 * averaged["t"], atol=1e-5)


def test_running_mean_difference_measures_the_gap_between_two_runs():
    """A run whose h differs from the reference's by 0.01 t (and whose θ, ψ do not), over
    the reference's shorter span."""
    t = np.linspace(0.0, 6 * PERIOD, 601)
    wobble = 0.02 * np.sin(2 * np.pi * t / PERIOD)
    run = table(t, 0.8 + wobble + 0.01 * t, np.full_like(t, 1.5), np.full_like(t, 0.3))
    short = t <= 4 * PERIOD
    reference = table(t[short], 0.8 + wobble[short], np.full_like(t[short], 1.5), np.full_like(t[short], 0.3))
    difference = running_mean_difference(run, reference, PERIOD)
    assert difference["beats"] == pytest.approx(3.0, abs=0.02)
    assert difference["max_difference_h"] == pytest.approx(0.01 * 3.5 * PERIOD, rel=1e-3)
    assert difference["final_difference_h"] == difference["max_difference_h"]
    assert difference["max_difference_theta_over_pi"] < 1e-12 and difference["max_difference_roll_over_pi"] < 1e-12
    with pytest.raises(ValueError, match="more than one period"):
        running_mean_difference(run, table(t[:10], 0.8 + wobble[:10], np.ones(10)), PERIOD)


def test_three_steps_give_the_order_and_the_extrapolated_roll_drift():
    """Runs whose roll drifts linearly, by 0.3 + 2/N² (π) over their common span at N steps
    a beat: the observed order is 2 and the extrapolated drift 0.3 π; two runs give neither."""
    t = np.linspace(0.0, 6 * PERIOD, 601)
    wobble = 0.02 * np.sin(2 * np.pi * t / PERIOD)
    span = 5 * PERIOD  # the running means cover [T/2, 5.5 T]
    runs = [table(t, 0.8 + wobble, np.full_like(t, 1.5), 0.1 + wobble + np.pi * (0.3 + 2 / steps**2) * t / span)
            for steps in (20, 40, 80)]
    check = step_check(runs, [20, 40, 80], PERIOD)
    assert check["drift_beats"] == pytest.approx(5.5, abs=0.02)
    drifts = [check[f"{run}_roll_drift_over_pi"] for run in ("production", "refined", "finest")]
    assert drifts == pytest.approx([(0.3 + 2 / steps**2) * 5.5 / 5 for steps in (20, 40, 80)], rel=1e-3)
    assert check["observed_order_roll"] == pytest.approx(2.0, rel=1e-6)
    assert check["extrapolated_roll_drift_over_pi"] == pytest.approx(0.3 * 5.5 / 5, rel=1e-3)
    assert check["max_difference_roll_over_pi"] == pytest.approx((2 / 20**2 - 2 / 40**2) * 5.5 / 5, rel=1e-3)
    two = step_check(runs[:2], [20, 40], PERIOD)
    assert np.isnan(two["observed_order_roll"]) and np.isnan(two["finest_roll_drift_over_pi"])


def test_a_run_steady_over_the_study_window_and_leaving_after_it():
    """h̄ steady at 0.4 to beat 40, then rising by 0.01 a beat: flat and "stable near wall"
    over beats 10–40, drifting after, visibly leaving once 0.05 up, at beat 45."""
    beats = np.linspace(0.0, 60.0, 60 * 16 + 1)
    h = 0.4 + 0.01 * np.maximum(beats - 40.0, 0.0) + 0.02 * np.sin(2 * np.pi * beats)
    drifts = window_drifts(table(beats * PERIOD, h, np.full_like(beats, 0.5 * np.pi)), PERIOD)
    assert abs(drifts["window_h_drift"]) < 1e-5 and drifts["window_h_range"] < 2e-3 and drifts["window_steady_height"]
    assert abs(drifts["window_theta_drift_over_pi"]) < 1e-12 and drifts["outcome_at_window_end"] == "stable near wall"
    assert drifts["rest_h_drift"] == pytest.approx(0.01, rel=0.01)
    assert drifts["leaving_beat"] == pytest.approx(45.0, abs=0.1)
    short = window_drifts(table(beats[:481] * PERIOD, h[:481], np.full_like(beats[:481], 0.5 * np.pi)), PERIOD)
    assert np.isnan(short["window_h_drift"]) and np.isnan(short["rest_h_drift"]) and np.isnan(short["leaving_beat"])
    assert short["outcome_at_window_end"] == "" and not short["window_steady_height"]
    rising = window_drifts(table(beats * PERIOD, 0.4 + 0.001 * beats, np.full_like(beats, 0.5 * np.pi)), PERIOD)
    assert rising["window_h_drift"] == pytest.approx(0.001) and not rising["window_steady_height"]  # 0.0028 > 0.002


@pytest.mark.parametrize("h, turn, status, outcome", [
    (lambda t: 1.0 - 0.02 * t, 0.0, "contact", "contact"),
    (lambda t: 0.6 + 0.1 * t, 0.0, "completed", "deflected"),
    (lambda t: 0.45 + 0.001 * np.sin(2 * np.pi * t / PERIOD), 0.0, "completed", "stable near wall"),
    (lambda t: 0.45 + 0.001 * np.sin(2 * np.pi * t / PERIOD), 0.013, "completed", "undetermined"),  # turning
    (lambda t: 0.6 - 0.05 * t, 0.0, "completed", "undetermined"),
])
def test_outcomes(h, turn, status, outcome):
    t = np.linspace(0, 8 * PERIOD, 400)
    assert classify(table(t, h(t), np.pi / 2 - turn * t, status=status), PERIOD) == outcome


def test_contact_point_is_the_flagellar_tip_head_on_and_the_body_facing_away():
    theta = 0.2 * np.pi
    edge = contact_height(CELL, theta, n_phases=64)
    head_on = contact_point(CELL, table(np.zeros(1), np.array([edge + 1e-3]), np.array([theta])).iloc[0])
    assert head_on["part"] == "flagellum" and head_on["distance_from_tip"] < 0.05
    away = contact_point(CELL, table(np.zeros(1), np.array([1.2]), np.array([np.pi])).iloc[0])
    assert away["part"] == "body" and away["gap"] == pytest.approx(0.1, abs=0.01)


def test_start_and_end_meshes_follow_the_trajectory():
    t = np.array([0.0, 0.1])
    start, end = start_and_end_meshes(CELL, table(t, np.array([1.0, 2.0]), np.array([1.0, 1.0])))
    shift = end["body"].vertices.mean(axis=0) - start["body"].vertices.mean(axis=0)
    assert np.allclose(shift, [1.0, 0.0, 0.0], atol=1e-12)


def spec(**changes):
    return RunSpec.from_config({"mode": "puller", "theta_over_pi": 0.35, "h": 1.4, "beats": 2, "wall_force": 0.0,
                                **changes}, steps_per_beat=20)


def test_run_swimmer_applies_the_morphology_keys():
    base = {"body_length": 1.1, "body_diameter": 0.35}
    longer = run_swimmer(base, {}, spec(body_length=1.7)).morphology
    assert longer.body_length == 1.7 and longer.body_diameter == pytest.approx(1.7 * 0.35 / 1.1)
    stubby = run_swimmer(base, {}, spec(mode="pusher", aspect_ratio=2.0))
    assert stubby.beat.mode == "pusher" and stubby.morphology.body_diameter == pytest.approx(0.55)
    small = run_swimmer(base, {}, spec(body_volume_factor=0.01)).morphology
    assert small.body_length * small.body_diameter**2 == pytest.approx(0.01 * 1.1 * 0.35**2)


def test_run_spec_fills_its_defaults_once_and_round_trips():
    run = spec()
    assert (run.roll_over_pi, run.start_phase, run.steps_per_beat, run.body_length) == (0.0, 0.0, 20, None)
    assert RunSpec.from_config(run.as_config()) == run and "body_length" not in run.as_config()
    assert spec(steps_per_beat=40).steps_per_beat == 40  # the run's own step wins
    assert run.with_values(wall_force=3e3).wall_force == 3e3 and run.theta == pytest.approx(0.35 * np.pi)
    assert (run.wall_force_label, run.with_values(wall_force=1e4).wall_force_label) == ("no force", "g = 10000")


@pytest.mark.parametrize("changes, message", [
    ({"tilt_over_pi": 0.1}, r"unknown keys \['tilt_over_pi'\]"),
    ({"mode": "swimmer"}, "mode must be 'puller' or 'pusher'"),
    ({"h": 0.0}, "h must be positive"),
    ({"start_phase": 1.0}, r"start_phase must be in \[0, 1\)"),
    ({"steps_per_beat": 1}, "steps_per_beat must be an integer ≥ 2"),
    ({"wall_force": -1.0}, "wall_force must be ≥ 0"),
    ({"body_volume_factor": 0.0}, "body_volume_factor must be positive"),
    ({"theta_over_pi": 1.7}, r"theta_over_pi must be in \[0, 1\], got 1.7"),
    ({"roll_over_pi": 1000.0}, r"roll_over_pi must be in \[-1, 1\], got 1000.0"),
    ({"theta_over_pi": float("nan")}, r"theta_over_pi must be in \[0, 1\], got nan"),
])
def test_bad_run_specs_are_refused_by_name(changes, message):
    with pytest.raises(ValueError, match=message):
        spec(**changes)
    with pytest.raises(ValueError, match=r"missing keys \['beats'\]"):
        RunSpec.from_config({"mode": "puller", "theta_over_pi": 0.3, "h": 1.0, "wall_force": 0.0}, steps_per_beat=2)


def test_step_check_needs_the_same_run_at_more_steps():
    runs = {"coarse": spec(beats=20), "fine": spec(beats=5, steps_per_beat=40), "other": spec(h=1.0, steps_per_beat=40)}
    assert step_check_runs(runs, production="coarse", refined="fine") == (runs["coarse"], runs["fine"])
    for production, refined in (("coarse", "other"), ("fine", "coarse")):
        with pytest.raises(ValueError, match="must differ in steps_per_beat"):
            step_check_runs(runs, production=production, refined=refined)
    with pytest.raises(ValueError, match=r"lacks: \['missing'\]"):
        step_check_runs(runs, production="coarse", refined="missing")
    runs["finest"] = spec(beats=5, steps_per_beat=80)
    assert step_check_runs(runs, production="coarse", refined="fine", finest="finest")[2] == runs["finest"]
    with pytest.raises(ValueError, match="'finest' and 'fine' must differ"):
        step_check_runs(runs, production="coarse", refined="finest", finest="fine")


def test_a_run_that_is_the_first_part_of_a_longer_one_is_cut_from_the_shortest_one_long_enough():
    base = {"mode": "puller", "theta_over_pi": 0.35, "h": 1.4, "wall_force": 1e4, "steps_per_beat": 20}
    runs = {name: RunSpec.from_config({**base, **changes}) for name, changes in {
        "long": {"beats": 160}, "same_length": {"beats": 160}, "sweep/002": {"beats": 60, "body_length": 1.1},
        "mid": {"beats": 60}, "short": {"beats": 40}, "shorter": {"beats": 25}, "off_grid": {"beats": 20.01},
        "passive": {"beats": 40, "wall_force": 0.0}, "passive_sweep": {"beats": 60, "wall_force": 0.0,
                                                                       "body_volume_factor": 1.0},
        "other_body": {"beats": 20, "body_length": 0.9}, "other_phase": {"beats": 20, "start_phase": 0.5},
        "other_step": {"beats": 20, "steps_per_beat": 40}}.items()}
    # body_length 1.1 is the swimmer's own, a volume factor of 1 no change; "mid" (60) is
    # more than twice shorter than "long" (160), so it is simulated, and the shorter runs
    # are cut from it; "shorter" (25) is more than twice shorter than "mid" and simulated
    assert prefix_sources(runs, {"body_length": 1.1}) == {"same_length": "long", "sweep/002": "mid", "short": "mid",
                                                           "passive": "passive_sweep"}
    assert "sweep/002" not in prefix_sources(runs, {"body_length": 1.0})


def test_runs_that_differ_in_their_wall_force_alone_share_one_approach_of_their_shortest():
    base = {"mode": "puller", "theta_over_pi": 0.35, "h": 1.4, "wall_force": 1e4, "steps_per_beat": 20}
    runs = {name: RunSpec.from_config({**base, **changes}) for name, changes in {
        "forced": {"beats": 160}, "passive": {"beats": 60.01, "wall_force": 0.0},
        "sweep/002": {"beats": 80, "wall_force": 3e3, "body_length": 1.1}, "rolled": {"beats": 60, "roll_over_pi": 0.1},
        "passive_long": {"beats": 60, "wall_force": 0.0, "h": 1.6}, "passive_short": {"beats": 20, "wall_force": 0.0,
                                                                                      "h": 1.6},
        "tiny": {"beats": 0.01, "h": 1.8}, "tiny_passive": {"beats": 0.01, "h": 1.8, "wall_force": 0.0}}.items()}
    # the approach of the first three, without the force, for the 60.01 beats of the shortest
    # down to whole steps of T/20; the rolled start has no partner, the runs at h = 1.6 no
    # force, those at h = 1.8 are shorter than a step
    groups = shared_approach_groups(runs, {"body_length": 1.1})
    assert groups == {"forced": (RunSpec.from_config({**base, "beats": 60.0, "wall_force": 0.0}),
                                 ["forced", "passive", "sweep/002"])}
    assert shared_approach_groups(runs, {"body_length": 1.0}) == {
        "forced": (RunSpec.from_config({**base, "beats": 60.0, "wall_force": 0.0}), ["forced", "passive"])}


def test_a_shared_approach_is_checked_against_the_run_that_resumes_from_it():
    swimmer, beat = {"body_length": 1.1}, {"frequency": 2.8}
    run = RunSpec.from_config({"mode": "puller", "theta_over_pi": 0.35, "h": 1.4, "wall_force": 1e4,
                               "steps_per_beat": 20, "beats": 60})
    approach = {"swimmer": swimmer, "beat": beat, "stop_gap": 0.28,
                "run": run.with_values(wall_force=0.0, beats=20, body_length=1.1).as_config()}
    assert approach_problem(approach, swimmer, beat, run) is None
    assert approach_problem(approach, swimmer, beat, run.with_values(wall_force=0.0)) is None
    problems = {
        "of another swimmer": approach_problem(approach, {"body_length": 1.0}, beat, run),
        "in more than wall_force and beats": approach_problem(approach, swimmer, beat, run.with_values(h=1.5)),
        "below the reach 0.28": approach_problem({**approach, "stop_gap": 0.2}, swimmer, beat, run),
        "simulated with wall_force = 100": approach_problem(
            {**approach, "run": {**approach["run"], "wall_force": 100.0}}, swimmer, beat, run),
    }
    for expected, problem in problems.items():
        assert expected in problem
    # a run without the force goes on from any stop above contact
    assert approach_problem({**approach, "stop_gap": 0.2}, swimmer, beat, run.with_values(wall_force=0.0)) is None


def test_run_summary_reports_the_contact_point_only_for_contact():
    theta = 0.2 * np.pi
    edge = contact_height(CELL, theta, n_phases=64)
    t = np.linspace(0, 2 * PERIOD, 50)
    approach = table(t, edge + 0.2 - 0.1 * t, np.full_like(t, theta), status="contact")
    summary = run_summary(CELL, approach)
    assert summary["outcome"] == "contact" and summary["contact_part"] == "flagellum"
    assert summary["final_theta_over_pi"] == pytest.approx(0.2, abs=1e-12)
    t = np.linspace(0, 6 * PERIOD, 100)
    away = run_summary(CELL, table(t, 0.6 + 0.1 * t, np.full_like(t, np.pi / 2)))
    assert away["outcome"] == "deflected" and away["contact_part"] == "" and np.isnan(away["contact_gap"])


def test_run_summary_finds_where_a_run_lingers_before_it_leaves():
    """h dips to its lowest at t = 3T and rises after; a one-period mean of the parabola
    0.05 (t − 3T)²/T² is the parabola plus 0.05/12 at the same time."""
    t = np.linspace(0, 8 * PERIOD, 400)
    h = 0.8 + 0.05 * ((t - 3 * PERIOD) / PERIOD) ** 2
    summary = run_summary(CELL, table(t, h, np.full_like(t, np.pi / 2)))
    assert summary["lowest_h_time"] == pytest.approx(3 * PERIOD, abs=2 * (t[1] - t[0]))
    assert summary["lowest_h"] == pytest.approx(0.8 + 0.05 / 12, abs=1e-4)


def test_sweep_ends_pick_the_smallest_and_largest_value_of_each_sweep():
    table = pd.DataFrame({
        "run": ["collision", "body/001", "body/000", "body/002", "force/000", "force/001"],
        "theta_over_pi": 0.35, "h": 1.4,
        "body_length": [np.nan, 1.7, 0.7, 1.1, np.nan, np.nan],
        "wall_force": [0.0, 1e4, 1e4, 1e4, 3e4, 1e3],
        "outcome": ["contact", "undetermined", "deflected", "undetermined", "undetermined", "contact"],
        "duration": [5.0, 20.0, 20.0, 20.0, 20.0, 8.0],
        "final_theta_over_pi": [0.3, 0.40, 0.50, 0.45, 0.44, 0.43],
        "final_h": [0.7, 0.6, 0.4, 0.5, 0.51, 0.44]})
    ends = sweep_ends(table, {"body": "body_length", "force": "wall_force"}).set_index(["sweep", "end"])
    assert ends.loc[("body", "smallest"), "value"] == 0.7 and ends.loc[("body", "largest"), "value"] == 1.7
    assert ends.loc[("body", "smallest"), "turn_over_pi"] == pytest.approx(0.15)
    assert ends.loc[("body", "largest"), "rise"] == pytest.approx(-0.8)
    assert ends.loc[("force", "smallest"), "outcome"] == "contact"
    with pytest.raises(ValueError, match="no member of sweep 'shape'"):
        sweep_ends(table, {"shape": "aspect_ratio"})
    with pytest.raises(ValueError, match="with a column 'aspect_ratio'"):
        sweep_ends(table, {"body": "aspect_ratio"})


def test_a_start_is_checked_against_the_wall_held_over_its_first_beat():
    """At (0.5π, 0.25) the parallel cell clears the wall, but its beat, held there, reaches
    0.375 − 0.25 = 0.125 into it (the parallel cell's lowest point, test_promastigote); high
    enough, it clears every phase; pointing into the wall it starts inside it."""
    from leishsim.analysis.runs import start_clearance, start_problem
    from leishsim.swimmer.promastigote import VirtualPromastigote

    cell = VirtualPromastigote()
    at_start, lowest, fraction = start_clearance(cell, spec(theta_over_pi=0.5, h=0.25))
    assert at_start > 0.0 and lowest == pytest.approx(-0.125, abs=2e-3) and 0.0 < fraction < 1.0
    assert start_clearance(cell, spec(theta_over_pi=0.5, h=0.4))[1] > 0.0
    assert start_clearance(cell, spec(theta_over_pi=0.02, h=0.1))[0] < -1.0
    # refused without the force, allowed with it (the force lifts the cell before the beat reaches)
    problem, allowed = start_problem(cell, spec(theta_over_pi=0.5, h=0.25))
    assert "within its first beat" in problem and allowed.startswith("h above 0.37")
    assert start_problem(cell, spec(theta_over_pi=0.5, h=0.25, wall_force=1e4)) is None
    assert "at the start" in start_problem(cell, spec(theta_over_pi=0.02, h=0.1, wall_force=1e4))[0]
