"""Simulate the virtual promastigote swimming freely in the bulk (no wall)."""

import numpy as np

from leishsim.dynamics import StepControl, simulate
from leishsim.io import write_table
from leishsim.runtime import snakemake_job
from leishsim.swimmer.promastigote import VirtualPromastigote

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    cell = VirtualPromastigote.from_config(params.swimmer, params.beat)
    run = params.run
    trajectory = simulate(cell, x0=np.zeros(3), orientation=np.eye(3), duration=run["beats"] * cell.period,
                          control=StepControl.fixed(cell.period / run["steps_per_beat"]), wall=False)
    print(trajectory[["t", "x0_1", "x0_2", "x0_3", "status"]].to_string())
    write_table(trajectory, snakemake.output[0], parameters={"swimmer": params.swimmer, "beat": params.beat,
                                                             "free_swimming": run})
