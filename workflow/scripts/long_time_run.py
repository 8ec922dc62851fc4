"""Simulate one long-time run (or sweep value) near the wall, resuming from its checkpoint."""

from leishsim.analysis.runs import run_swimmer, simulate_run
from leishsim.dynamics.checkpoint import Checkpoint, files_sha256
from leishsim.io import write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    parameters = {"swimmer": params.swimmer, "beat": params.beat, "run": params.run,
                  "steps_per_beat": params.steps_per_beat}
    cell = run_swimmer(params.swimmer, params.beat, params.run)
    checkpoint = Checkpoint(params.checkpoint, {**parameters, "code": files_sha256(snakemake.input.sources)},
                            every=params.checkpoint_beats * cell.period)
    trajectory = simulate_run(cell, params.run, steps_per_beat=params.steps_per_beat, checkpoint=checkpoint)
    print(trajectory[["t", "x0_1", "x0_2", "min_gap", "step", "status"]].to_string())
    write_table(trajectory, snakemake.output[0], parameters=parameters)
    checkpoint.remove()
