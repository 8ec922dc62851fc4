"""Tabulate the study's findings F1-F6 against ours, from the workflow's tables."""

from pathlib import Path

import pandas as pd

from leishsim.analysis.findings import findings_table
from leishsim.latex_tables import findings_tabular
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    tables = {name: pd.read_csv(path) for name, path in snakemake.input.items()}
    table = findings_table(**tables, alignment_runs=snakemake.params.alignment_runs)
    print(table.to_string())
    table.to_csv(snakemake.output.csv, index=False)
    Path(snakemake.output.tex).write_text(findings_tabular(table))
