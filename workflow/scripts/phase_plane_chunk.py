"""Compute a chunk of a beat-averaged phase plane: the columns of a few consecutive angles."""

import numpy as np

from leishsim.analysis.phase_plane import grid_values, phase_plane_chunk, plane_swimmer
from leishsim.io import write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    plane = params.plane
    thetas = np.pi * grid_values(plane["theta_over_pi"])[params.theta_indices]
    cell = plane_swimmer(params.swimmer, params.beat, plane)
    chunk = phase_plane_chunk(cell, grid_values(plane["h"]), thetas, n_phases=params.n_phases,
                              contact_gap=params.contact_gap)
    print(chunk.to_string())
    write_table(chunk, snakemake.output[0], sort_by=["theta", "h"],
                parameters={"swimmer": params.swimmer, "beat": params.beat, "plane": plane,
                            "n_phases": params.n_phases, "contact_gap": params.contact_gap,
                            "thetas": thetas.tolist()})
