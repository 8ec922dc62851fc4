"""Draw the beat-plane tilt against time for runs started with a tilted beat plane, and the
beat-averaged tilt rate of their bodies near the wall."""

from leishsim.analysis.long_time import planar_path
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.plots.long_time import plot_alignment
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    series, labels = [], {}
    for name, path in zip(snakemake.params.names, snakemake.input.runs):
        trajectory, provenance = read_table(path)
        labels[name] = f"{name} (body length {swimmer_of(provenance['parameters']).morphology.body_length:.3g})"
        series.append((labels[name], planar_path(trajectory)))
    rates = read_table(snakemake.input.rates)[0]
    rates = rates.assign(label=rates["run"].map(labels))
    plot_alignment(series, rates).savefig(snakemake.output[0], metadata={"Creator": None, "Producer": None,
                                                                         "CreationDate": None})
