"""The beat-averaged (ḣ, θ̇) of one near-contact configuration on every refinement level."""

from leishsim.analysis.near_contact import near_contact_rows
from leishsim.io import write_table
from leishsim.runtime import snakemake_job
from leishsim.swimmer.morphology import Morphology

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    rows = near_contact_rows(Morphology(**params.swimmer), params.beat, params.configuration,
                             params.flagellum_meshes, params.refined_quadrature, n_phases=params.n_phases,
                             refine_below_gap=params.refine_below_gap)
    print(rows.to_string())
    write_table(rows, snakemake.output[0], parameters={
        "swimmer": params.swimmer, "beat": params.beat, "configuration": params.configuration,
        "flagellum_meshes": params.flagellum_meshes, "refined_quadrature": params.refined_quadrature,
        "n_phases": params.n_phases, "refine_below_gap": params.refine_below_gap})
