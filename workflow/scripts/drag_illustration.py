"""Solve the straight cell translating along its axis at the illustrated (h, θ) and write
each half's axial drag accumulated along the axis."""

import numpy as np

from leishsim.analysis.drag import axial_translation, cumulative_axial_drag
from leishsim.io import write_table
from leishsim.runtime import snakemake_job
from leishsim.swimmer.morphology import Morphology

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    h, theta_over_pi = params.configuration["h"], params.configuration["theta_over_pi"]
    translation = axial_translation(h, np.pi * theta_over_pi, morphology=Morphology(**params.swimmer))
    table = cumulative_axial_drag(translation)
    print(f"(h, θ/π) = ({h:g}, {theta_over_pi:g}): faces summed, wall half {table['wall'].iloc[-1]:.6g}, "
          f"bulk half {table['bulk'].iloc[-1]:.6g}")
    write_table(table, snakemake.output[0], parameters={"swimmer": params.swimmer, "h": h,
                                                        "theta_over_pi": theta_over_pi})
