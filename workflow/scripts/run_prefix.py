"""A run that is the first part of a longer one, cut from that run's trajectory (no solve)."""

from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import run_prefix, run_swimmer
from leishsim.io import read_table, write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    run = RunSpec.from_config(params.run)
    trajectory, provenance = read_table(snakemake.input.source)
    source = {"run": params.source, "parameters_sha256": provenance["parameters_sha256"]}
    parameters = {"swimmer": params.swimmer, "beat": params.beat, "run": run.as_config(), "cut_from": source}
    prefix = run_prefix(trajectory, run_swimmer(params.swimmer, params.beat, run), run)
    print(prefix[["t", "x0_1", "theta", "roll", "min_gap", "status"]].tail().to_string())
    write_table(prefix, snakemake.output[0], parameters=parameters)
