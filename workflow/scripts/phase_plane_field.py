"""Merge a phase plane's chunk tables into one, checking that they share their parameters."""

import pandas as pd

from leishsim.io import read_table, write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    frames, parameters = [], None
    for path in snakemake.input.chunks:
        frame, provenance = read_table(path)
        shared = {k: v for k, v in provenance["parameters"].items() if k != "thetas"}
        if parameters is not None and shared != parameters:
            raise ValueError(f"{path} was computed with other parameters than {snakemake.input.chunks[0]}")
        parameters = shared
        frames.append(frame)
    write_table(pd.concat(frames), snakemake.output[0], sort_by=["h", "theta"], parameters=parameters)
