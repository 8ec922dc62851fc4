"""A trajectory resumed from its checkpoint is the uninterrupted one, row for row; a
checkpoint of other parameters is discarded, never resumed."""

import logging

import numpy as np
import pandas as pd

from leishsim.dynamics import StepControl, WallForce, simulate
from leishsim.dynamics.checkpoint import Checkpoint
from leishsim.swimmer.frames import planar_configuration
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote

COARSE = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=11))
PERIOD = COARSE.period
PARAMETERS = {"run": "near the wall", "g": 1e4}


def near_wall_run(checkpoint):
    """Eight steps of a rolled cell near the wall with the force, the step shrinking with the gap."""
    x0, orientation = planar_configuration(0.6, 0.4 * np.pi)
    return simulate(COARSE, x0=x0, orientation=orientation, duration=0.8 * PERIOD, wall_force=WallForce(1e4),
                    control=StepControl(max_step=PERIOD / 10, min_step=PERIOD / 1000), checkpoint=checkpoint)


def test_a_resumed_run_is_the_uninterrupted_one(tmp_path, caplog):
    checkpoint = Checkpoint(tmp_path / "run.parquet", PARAMETERS, every=0.3 * PERIOD)
    uninterrupted = near_wall_run(checkpoint)
    # the run saved at 0.3 and 0.6 periods; not removed, the file is where a killed job left it
    saved = pd.read_parquet(checkpoint.path)
    assert 0.6 * PERIOD <= saved["t"].iloc[-1] < uninterrupted["t"].iloc[-1]
    with caplog.at_level(logging.INFO, logger="leishsim"):
        resumed = near_wall_run(checkpoint)
    assert f"at t = {saved['t'].iloc[-1]:.6g} ({len(saved) - 1} steps done)" in caplog.text
    pd.testing.assert_frame_equal(resumed, uninterrupted, check_exact=True)


def test_a_checkpoint_of_other_parameters_is_discarded(tmp_path, caplog):
    path = tmp_path / "run.parquet"
    Checkpoint(path, {**PARAMETERS, "g": 1e3}, every=PERIOD).save([{"t": 0.0, "x0_1": 0.6}])
    with caplog.at_level(logging.WARNING, logger="leishsim"):
        assert Checkpoint(path, PARAMETERS, every=PERIOD).load() is None
    assert "belongs to other parameters or code: discarded" in caplog.text
    assert not path.exists()
