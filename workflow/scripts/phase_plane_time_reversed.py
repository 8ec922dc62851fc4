"""A pusher plane as its puller twin's time-reversed field (no solve)."""

from leishsim.analysis.phase_plane import time_reversed
from leishsim.io import read_table, write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    field, provenance = read_table(snakemake.input.source)
    source = {"plane": snakemake.params.source, "parameters_sha256": provenance["parameters_sha256"]}
    parameters = {**provenance["parameters"], "plane": snakemake.params.plane, "time_reversed_from": source}
    write_table(time_reversed(field), snakemake.output[0], sort_by=["h", "theta"], parameters=parameters)
