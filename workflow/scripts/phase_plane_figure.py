"""Draw a beat-averaged phase plane with its nullclines and sample trajectories."""

from leishsim.io import read_table
from leishsim.plots.phase_plane import plot_phase_plane
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    figure = plot_phase_plane(read_table(snakemake.input.field)[0], read_table(snakemake.input.trajectories)[0],
                              read_table(snakemake.input.fixed_points)[0], title=snakemake.params.title)
    figure.savefig(snakemake.output[0], metadata={"Creator": None, "Producer": None, "CreationDate": None})
