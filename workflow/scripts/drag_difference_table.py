"""Write Table 1 as CSV (with the original's values) and as a LaTeX tabular, and the
comparison with the original's table."""

from pathlib import Path

from leishsim.analysis.drag import published_comparison, with_published
from leishsim.io import read_table
from leishsim.latex_tables import drag_difference_tabular
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    table, _ = read_table(snakemake.input.drag)
    with_published(table).to_csv(snakemake.output.csv, index=False, float_format="%.6g")
    published_comparison(table).to_csv(snakemake.output.comparison, index=False, float_format="%.6g")
    Path(snakemake.output.tex).write_text(drag_difference_tabular(table))
