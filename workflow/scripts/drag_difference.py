"""Compute Table 1, the drag difference between the two halves of the translating cell, with
each element geometry of the config."""

import pandas as pd

from leishsim.analysis.drag import drag_difference_table
from leishsim.io import write_table
from leishsim.runtime import snakemake_job
from leishsim.swimmer.morphology import Morphology

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    morphology = Morphology(**params.swimmer)
    table = pd.concat([drag_difference_table(params.table, morphology=morphology, elements=elements)
                       for elements in params.table["elements"]], ignore_index=True)
    print(table.to_string())
    write_table(table, snakemake.output[0], parameters={"swimmer": params.swimmer, "table": params.table})
