"""Tabulate the near-contact refinement: observed order, error of the finest and the production mesh."""

import pandas as pd

from leishsim.analysis.near_contact import convergence_summary
from leishsim.io import read_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    rows = pd.concat([read_table(path)[0] for path in snakemake.input.configurations], ignore_index=True)
    print(rows.to_string())
    table = convergence_summary(rows, snakemake.params.tolerance)
    print(table.to_string())
    table.to_csv(snakemake.output[0], index=False, float_format="%.6g")
