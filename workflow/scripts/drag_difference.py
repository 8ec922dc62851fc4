"""Compute Table 1, the drag difference between the two halves of the translating cell."""

from leishsim.analysis.drag import drag_difference_table
from leishsim.io import write_table
from leishsim.runtime import snakemake_job
from leishsim.swimmer import Morphology

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    table = drag_difference_table(params.table, morphology=Morphology(**params.swimmer))
    print(table.to_string())
    write_table(table, snakemake.output[0], parameters={"swimmer": params.swimmer, "table": params.table})
