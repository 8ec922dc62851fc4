"""The population's beat parameters, mean ± SD (the study's Fig. 4a), as CSV and LaTeX."""

import pandas as pd

from leishsim.io import read_table
from leishsim.latex_tables import beat_parameters_tabular
from leishsim.runtime import snakemake_job
from leishsim.video.summary import population_summary

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    beats = pd.concat([read_table(path)[0] for path in snakemake.input.tracked], ignore_index=True)
    summary = population_summary(beats)
    print(summary.to_string())
    summary.to_csv(snakemake.output.csv, index=False, float_format="%.4g")
    with open(snakemake.output.tex, "w") as tex:
        tex.write(beat_parameters_tabular(summary))
