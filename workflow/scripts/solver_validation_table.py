"""The solver validation table as CSV."""

from leishsim.io import read_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    table, _ = read_table(snakemake.input.cases)
    table.to_csv(snakemake.output[0], index=False, float_format="%.6g")
