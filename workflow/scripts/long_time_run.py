"""Simulate one long-time run (or sweep value) near the wall, resuming from its checkpoint."""

from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import run_swimmer, simulate_run
from leishsim.dynamics.checkpoint import Checkpoint
from leishsim.io import write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    run = RunSpec.from_config(params.run)
    parameters = {"swimmer": params.swimmer, "beat": params.beat, "run": run.as_config()}
    cell = run_swimmer(params.swimmer, params.beat, run)
    checkpoint = Checkpoint(params.checkpoint, {**parameters, "code": params.code},
                            every=params.checkpoint_beats * cell.period)
    trajectory = simulate_run(cell, run, checkpoint=checkpoint)
    print(trajectory[["t", "x0_1", "x0_2", "theta", "roll", "min_gap", "step", "status"]].to_string())
    write_table(trajectory, snakemake.output[0], parameters=parameters)
    checkpoint.remove()
