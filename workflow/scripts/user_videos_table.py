"""Beat parameters of the users' own videos listed in the config."""

import pandas as pd

from leishsim.io import read_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    table = pd.concat([read_table(path)[0] for path in snakemake.input.tracked], ignore_index=True)
    table.to_csv(snakemake.output[0], index=False, float_format="%.4g")
