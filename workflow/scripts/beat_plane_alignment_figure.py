"""Draw the beat-plane tilt against time for runs started with a tilted beat plane."""

from leishsim.analysis.long_time import planar_path
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.plots.long_time import plot_alignment
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    series = []
    for name, path in zip(snakemake.params.names, snakemake.input.runs):
        trajectory, provenance = read_table(path)
        length = swimmer_of(provenance["parameters"]).morphology.body_length
        series.append((f"{name} (body length {length:.3g})", planar_path(trajectory)))
    plot_alignment(series).savefig(snakemake.output[0], metadata={"Creator": None, "Producer": None,
                                                                  "CreationDate": None})
