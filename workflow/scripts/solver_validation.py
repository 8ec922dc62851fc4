"""Solve every exact-solution case of the solver validation and store the errors."""

from leishsim.analysis.solver_validation import validation_table
from leishsim.io import write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    settings = snakemake.params.validation
    table = validation_table(settings["body_subdivisions"], [tuple(r) for r in settings["tube_resolutions"]],
                             [tuple(r) for r in settings["slender_spheroid_resolutions"]])
    print(table.to_string())
    write_table(table, snakemake.output[0], parameters=settings)
