"""Figure: each tracked cell's outcome and time to contact against body length and amplitude, the
outcome fractions and rank correlations with their intervals."""

import pandas as pd

from leishsim.plots.population import plot_population
from leishsim.runtime import snakemake_job
from leishsim.swimmer.measured import MeasuredCell
from leishsim.video.population import PAPER_DISTRIBUTIONS

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    table = pd.read_csv(snakemake.input.table, keep_default_na=False, na_values=[""])
    summary = pd.read_csv(snakemake.input.summary).set_index("quantity")["value"]
    study_mean_cell = MeasuredCell(**{name: distribution.mean for name, distribution in PAPER_DISTRIBUTIONS.items()})
    plot_population(table, summary, study_mean_cell).savefig(snakemake.output[0])
