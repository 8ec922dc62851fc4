"""Draw the configuration (h, θ) and the two halves' axial drag there (the study's Figs. 3, 5)."""

from leishsim.io import frame_to_meshes, read_table
from leishsim.plots.configuration import plot_configuration_and_drag
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    drag, provenance = read_table(snakemake.input.drag)
    mesh, _ = read_table(snakemake.input.mesh)
    parameters = provenance["parameters"]
    figure = plot_configuration_and_drag(frame_to_meshes(mesh), parameters["h"], parameters["theta_over_pi"], drag)
    figure.savefig(snakemake.output[0], metadata={"Creator": None, "Producer": None, "CreationDate": None})
