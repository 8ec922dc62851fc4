"""The long-time runs are converged in their time step at the production setting.

A run at the paper's step (config/config.yaml, ``long_time: steps_per_beat``: at most
T/20, halved near the wall) against the same run at half that step: Heun's method is
second order, so the production step's error is about 4/3 of their difference, and
the difference stays within the stated tolerances. The runs use the quick config's
mesh (the step error is a property of the dynamics, not of the mesh): the quick
collision run (config/quick.yaml) and ten beats in the bulk.

Measured (2026-12-16, again 2026-12-24): collision, contact at t = 0.4800 and 0.4775 (0.5 %), end x0
3.6e-3 apart, θ 5.5e-3 rad apart (and at a quarter step 0.4769, 0.9e-3 and 1.4e-3: the
differences fall fourfold); bulk, ten beats, end x0 6.9e-4 apart after 0.51 swum, θ
1.2e-5 rad apart.
"""

from pathlib import Path

import numpy as np
import pytest
import yaml

from leishsim.analysis.long_time import configuration_path
from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import run_swimmer, simulate_run

REPO = Path(__file__).resolve().parents[2]
PAPER = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
QUICK = yaml.safe_load((REPO / "config" / "quick.yaml").read_text())
PRODUCTION = PAPER["long_time"]["steps_per_beat"]
SWIMMER = {**PAPER["swimmer"], **QUICK["swimmer"]}

RUNS = {
    "collision": QUICK["long_time"]["runs"]["collision"],
    "bulk": {"mode": "puller", "theta_over_pi": 0.5, "h": 2.0, "beats": 10, "wall_force": 0.0},
}
#: largest allowed difference between the production step and half of it: end time
#: (relative), end position of x0 (units of 10 µm) and end angle θ (radians); measured
#: 2026-12-24 as in the module docstring (collision 5.2e-3, 3.6e-3, 5.5e-3; bulk 0, 6.9e-4,
#: 1.15e-5), about twice that
TOLERANCES = {"collision": (1e-2, 7.5e-3, 1.2e-2), "bulk": (1e-12, 1.5e-3, 3e-5)}


def end_state(entry, steps_per_beat):
    run = RunSpec.from_config({**entry, "steps_per_beat": steps_per_beat})
    trajectory = simulate_run(run_swimmer(SWIMMER, PAPER["beat"], run), run)
    end = configuration_path(trajectory).iloc[-1]
    return trajectory["status"].iloc[-1], end["t"], np.array([end["x0_1"], end["x0_2"]]), end["theta"]


@pytest.mark.parametrize("name", list(RUNS))
def test_the_production_step_agrees_with_half_of_it(name):
    status, t, x0, theta = end_state(RUNS[name], PRODUCTION)
    half_status, half_t, half_x0, half_theta = end_state(RUNS[name], 2 * PRODUCTION)
    assert status == half_status == ("contact" if name == "collision" else "completed")
    time_tolerance, position_tolerance, angle_tolerance = TOLERANCES[name]
    assert abs(t / half_t - 1) <= time_tolerance
    assert np.linalg.norm(x0 - half_x0) <= position_tolerance
    assert abs(theta - half_theta) <= angle_tolerance
