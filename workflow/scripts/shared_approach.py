"""Simulate the approach shared by runs that differ in their wall force alone, until the
swimmer first comes within the force's reach (leishsim.analysis.runs.simulate_shared_approach)."""

from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import run_swimmer, simulate_shared_approach
from leishsim.dynamics.checkpoint import Checkpoint
from leishsim.io import write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    approach = RunSpec.from_config(params.run)
    parameters = {"swimmer": params.swimmer, "beat": params.beat, "run": approach.as_config(),
                  "stop_gap": params.stop_gap}
    cell = run_swimmer(params.swimmer, params.beat, approach)
    checkpoint = Checkpoint(params.checkpoint, {**parameters, "code": params.code},
                            every=params.checkpoint_beats * cell.period)
    table = simulate_shared_approach(cell, approach, params.stop_gap, checkpoint=checkpoint)
    print(table[["t", "x0_1", "x0_2", "theta", "roll", "min_gap", "step", "status"]].to_string())
    write_table(table, snakemake.output[0], parameters=parameters)
    checkpoint.remove()
