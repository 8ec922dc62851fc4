"""Write Table 1 as CSV and as a LaTeX tabular."""

from pathlib import Path

from leishsim.analysis.drag import drag_table_latex
from leishsim.io import read_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    table, _ = read_table(snakemake.input[0])
    table.to_csv(snakemake.output.csv, index=False, float_format="%.6g")
    Path(snakemake.output.tex).write_text(drag_table_latex(table))
