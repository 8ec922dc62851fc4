"""The verdicts on the study's findings follow the numbers of the tables they read."""

import numpy as np
import pandas as pd
import pytest

from leishsim.analysis.drag import published_comparison, published_table, with_published
from leishsim.analysis.findings import (VERDICTS, beat_plane_alignment, drag_difference, findings_table,
                                        morphology, puller_without_force, pullers_with_force, pusher_near_wall)
from leishsim.latex_tables import findings_tabular


def run(name, mode="pusher", *, beats=150.0, force=1e4, volume=np.nan, outcome="deflected",
        at_window_end="undetermined", steady=False, theta=0.5, roll=0.0, final_roll=0.0, steps=20):
    return {"run": name, "mode": mode, "beats": beats, "wall_force": force, "body_volume_factor": volume,
            "outcome": outcome, "outcome_at_window_end": at_window_end, "window_h_range": 0.01,
            "window_steady_height": steady,
            "leaving_beat": 60.0, "theta_over_pi": theta, "roll_over_pi": roll, "initial_roll_over_pi": roll,
            "final_roll_over_pi": final_roll, "steps_per_beat": steps}


def long_time(*rows):
    return pd.DataFrame(list(rows))


def test_the_pusher_verdict_reads_the_whole_run_and_the_study_window():
    leaving = long_time(run("a", at_window_end="stable near wall", steady=True), run("b", force=0.0, steady=True),
                        run("short", beats=20.0), run("small", volume=0.01))
    assert pusher_near_wall(leaving)["verdict"] == "reproduced only over the study's window"
    result = pusher_near_wall(leaving)["result"]
    assert "steady in 2 of 2, and 1 would count as stable" in result and "body volume/100: small deflected" in result
    leaving.loc[1, "window_steady_height"] = False
    assert pusher_near_wall(leaving)["verdict"] == "not reproduced"
    leaving.loc[:1, "outcome"] = "stable near wall"
    assert pusher_near_wall(leaving)["verdict"] == "reproduced"
    assert pusher_near_wall(long_time(run("short", beats=20.0)))["verdict"] == "undecided"


@pytest.mark.parametrize("default_drift, small_drift, verdict", [
    (0.05, 0.1, "depends on the reading"),  # ours: away from 0, faster for the small body
    (-0.1, -0.05, "reproduced"),
    (-0.05, -0.1, "not reproduced"),
    (0.0, 0.0, "not reproduced"),
])
def test_the_alignment_verdict_depends_on_the_direction_and_the_body(default_drift, small_drift, verdict):
    runs = long_time(run("tip", "puller", theta=0.35, roll=0.1, final_roll=0.1 + default_drift),
                     run("tip_half", "puller", theta=0.35, roll=0.1, final_roll=0.5, steps=40),
                     run("tip_small", "puller", theta=0.35, roll=0.1, final_roll=0.1 + small_drift, volume=0.01))
    checks = pd.DataFrame([{"production": "tip", "extrapolated_roll_drift_over_pi": 0.07, "drift_beats": 59.0,
                            "observed_order_roll": 1.9}])
    finding = beat_plane_alignment(runs, checks, ["tip", "tip_small"])
    assert finding["verdict"] == verdict
    assert f"by {default_drift:.3g} in 150 beats (default body)" in finding["result"]
    assert "order 1.9" in finding["result"]


def test_the_puller_verdicts_read_fixed_points_and_outcomes():
    planes = pd.DataFrame([{"plane": "puller", "mode": "puller", "fixed_points": 1, "theta_nullcline_repelling": True,
                            "fixed_point_kinds": "saddle at (θ/π, h) = (0.5, 0.6)"},
                           {"plane": "pusher", "mode": "pusher", "fixed_points": 1, "theta_nullcline_repelling": False,
                            "fixed_point_kinds": "stable node at (θ/π, h) = (0.5, 0.6)"}])
    assert puller_without_force(planes)["verdict"] == "reproduced"  # a saddle is no stable swimming
    planes.loc[0, "fixed_point_kinds"] = "stable focus at (θ/π, h) = (0.5, 0.6)"
    assert puller_without_force(planes)["verdict"] == "not reproduced"
    runs = long_time(run("parallel", "puller"), run("sweep/000", "puller", outcome="undetermined"),
                     run("passive", "puller", force=0.0, outcome="contact"))
    assert pullers_with_force(runs)["verdict"] == "reproduced"
    assert pullers_with_force(runs)["result"] == "2 runs with the force: 1 deflected, 1 undetermined"
    runs.loc[1, "outcome"] = "stable near wall"
    assert pullers_with_force(runs)["verdict"] == "not reproduced"


def test_the_drag_verdict_reads_the_trends_and_the_morphology_verdict_the_sweep_ends():
    table = published_table().rename(columns={"published": "drag_difference"}).assign(elements="curved")
    drag, comparison = with_published(table), published_comparison(table)
    finding = drag_difference(drag, comparison)
    assert finding["verdict"] == "reproduced" and "28 of 28 cells within the printed precision" in finding["result"]
    table.loc[(table["part"] == "body length") & (table["h"] == 1.2) & (table["body_length"] == 1.1),
              "drag_difference"] = 0.5  # the largest body below the next: the trend broken
    assert drag_difference(with_published(table), published_comparison(table))["verdict"] == "not reproduced"
    ends = pd.DataFrame({"sweep": ["a", "a", "b", "b"], "end": ["smallest", "largest"] * 2,
                         "outcome": ["deflected", "deflected", "contact", "contact"],
                         "turn_over_pi": [0.1, 0.02, -0.1, -0.3], "rise": [0.5, 0.1, -1.0, -1.0]})
    assert morphology(ends)["verdict"] == "reproduced"
    assert "a: deflected, turn 0.1π, rise 0.5 / deflected, 0.02π, 0.1" in morphology(ends)["result"]
    ends.loc[3, "outcome"] = "deflected"
    assert morphology(ends)["verdict"] == "not reproduced"
    ends.loc[3, "outcome"] = "contact"
    ends.loc[1, "turn_over_pi"] = -0.01  # the largest body turned the other way
    assert morphology(ends)["verdict"] == "not reproduced"


def test_the_findings_table_has_six_rows_and_a_tabular():
    planes = pd.DataFrame([{"plane": "puller", "mode": "puller", "fixed_points": 0, "theta_nullcline_repelling": True,
                            "fixed_point_kinds": "none"}])
    table = published_table().rename(columns={"published": "drag_difference"}).assign(elements="curved")
    ends = pd.DataFrame({"sweep": ["a", "a"], "end": ["smallest", "largest"], "outcome": ["deflected"] * 2,
                         "turn_over_pi": [0.1, 0.1], "rise": [0.1, 0.1]})
    findings = findings_table(phase_planes=planes, long_time=long_time(run("a")),
                              step_check=pd.DataFrame(columns=["production"]), drag=with_published(table),
                              drag_comparison=published_comparison(table), sweep_ends=ends, alignment_runs=[])
    assert findings["finding"].tolist() == [f"F{k}" for k in range(1, 7)]
    assert set(findings["verdict"]) <= set(VERDICTS)
    tabular = findings_tabular(findings)
    assert tabular.count(r"\\") == 7 and "ψ" not in tabular and r"$\theta$-nullcline" in tabular
