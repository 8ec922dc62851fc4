"""Tabulate every long-time run and sweep value (outcome, end state, contact point), the
smallest and largest value of each sweep, and the step-convergence controls."""

from pathlib import Path

import pandas as pd

from leishsim.analysis.long_time import run_summary, step_check, sweep_ends
from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.latex_tables import long_time_tabular
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    rows, trajectories = [], {}
    for name, path in zip(snakemake.params.names, [*snakemake.input.runs, *snakemake.input.sweeps], strict=True):
        trajectory, provenance = read_table(path)
        parameters = provenance["parameters"]
        cell = swimmer_of(parameters)
        trajectories[name] = trajectory, cell
        spec = RunSpec.from_config(parameters["run"]).as_config()
        rows.append({"run": name, **spec, **run_summary(cell, trajectory)})
    table = pd.DataFrame(rows)
    print(table.to_string())
    table.to_csv(snakemake.output.csv, index=False, float_format="%.6g")
    Path(snakemake.output.tex).write_text(long_time_tabular(table))
    sweep_ends(table, snakemake.params.sweep_parameters).to_csv(snakemake.output.sweep_ends, index=False,
                                                                float_format="%.6g")
    checks = []
    for names in snakemake.params.step_checks:
        runs = [name for name in ("production", "refined", "finest") if name in names]
        steps = [table.set_index("run").loc[names[run], "steps_per_beat"] for run in runs]
        cell = trajectories[names["production"]][1]
        checks.append({**names, **step_check([trajectories[names[run]][0] for run in runs], steps, cell.period)})
    checks = pd.DataFrame(checks)
    print(checks.to_string())
    checks.to_csv(snakemake.output.step_check, index=False, float_format="%.6g")
