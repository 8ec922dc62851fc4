"""Compute one angle's column of a beat-averaged phase plane."""

import numpy as np

from leishsim.analysis.phase_plane import grid_values, phase_plane_chunk, plane_swimmer
from leishsim.io import write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    plane = params.plane
    theta = np.pi * grid_values(plane["theta_over_pi"])[int(snakemake.wildcards.theta_index)]
    cell = plane_swimmer(params.swimmer, params.beat, plane)
    column = phase_plane_chunk(cell, grid_values(plane["h"]), theta, n_phases=params.n_phases,
                               contact_gap=params.contact_gap)
    print(column.to_string())
    write_table(column, snakemake.output[0], sort_by=["h"],
                parameters={"swimmer": params.swimmer, "beat": params.beat, "plane": plane,
                            "n_phases": params.n_phases, "contact_gap": params.contact_gap, "theta": theta})
