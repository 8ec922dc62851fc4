"""Write every cell of the manuscript's tables, the config sections it quotes and the study's
window of the long-time runs, as LaTeX values."""

from pathlib import Path

import pandas as pd

from leishsim.analysis.long_time import study_window
from leishsim.io import read_table
from leishsim.manuscript import mapping_values, table_values, values_tex
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    values = mapping_values("config", snakemake.params.config)
    values.update(mapping_values("study_window", study_window(snakemake.params.config["beat"]["frequency"])))
    for name, keys, path in zip(snakemake.params.names, snakemake.params.row_keys, snakemake.input.tables):
        table = read_table(path)[0] if path.endswith(".parquet") else pd.read_csv(path)
        values.update(table_values(name, table, keys))
    print(f"{len(values)} values")
    Path(snakemake.output[0]).write_text(values_tex(values))
