"""Simulate one long-time run (or sweep value) near the wall, resuming from its checkpoint or
from the approach it shares with runs that differ from it in their wall force alone."""

from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import approach_problem, run_swimmer, simulate_run
from leishsim.dynamics.checkpoint import Checkpoint
from leishsim.io import read_table, write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    run = RunSpec.from_config(params.run)
    parameters = {"swimmer": params.swimmer, "beat": params.beat, "run": run.as_config()}
    cell = run_swimmer(params.swimmer, params.beat, run)
    checkpoint = Checkpoint(params.checkpoint, {**parameters, "code": params.code},
                            every=params.checkpoint_beats * cell.period)
    approach = None
    if snakemake.input.approach:
        approach, provenance = read_table(snakemake.input.approach)
        problem = approach_problem(provenance["parameters"], params.swimmer, params.beat, run)
        if problem:
            raise ValueError(f"{snakemake.input.approach} is not the start of this run: {problem}")
        parameters["resumed_from"] = {"approach": snakemake.input.approach,
                                      "parameters_sha256": provenance["parameters_sha256"]}
    trajectory = simulate_run(cell, run, checkpoint=checkpoint, approach=approach)
    print(trajectory[["t", "x0_1", "x0_2", "theta", "roll", "min_gap", "step", "status"]].to_string())
    write_table(trajectory, snakemake.output[0], parameters=parameters)
    checkpoint.remove()
