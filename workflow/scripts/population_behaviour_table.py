"""The population's boundary behaviour: one row per simulated (or refused) cell, and its summary."""

import pandas as pd

from leishsim.analysis.population import population_summary
from leishsim.io import read_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    table = pd.concat([read_table(path)[0] for path in snakemake.input.rows], ignore_index=True)
    print(table.to_string())
    table.to_csv(snakemake.output.table, index=False, float_format="%.6g")
    summary = population_summary(table)
    print(summary.to_string())
    summary.to_csv(snakemake.output.summary, index=False, float_format="%.6g")
