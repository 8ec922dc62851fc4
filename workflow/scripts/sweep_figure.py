"""Draw one sweep: running-mean (θ̄/π, h̄) paths, or θ̄/π against time, one curve per value."""

from leishsim.analysis.long_time import configuration_path, running_period_mean
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.plots.long_time import plot_running_means, plot_sweep_paths
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    parameter = snakemake.params.parameter
    members = []
    for path in snakemake.input.members:
        trajectory, provenance = read_table(path)
        run = provenance["parameters"]["run"]
        cell = swimmer_of(provenance["parameters"])
        configuration = configuration_path(trajectory)
        members.append((f"{parameter} = {run[parameter]:g}", configuration,
                        running_period_mean(configuration, cell.period)))
    title = f"{snakemake.wildcards.sweep.replace('_', ' ')}"
    if snakemake.params.plot == "path":
        figure = plot_sweep_paths(members, title=title)
    else:
        figure = plot_running_means(members, ("theta",), title=title)
    figure.savefig(snakemake.output[0], metadata={"Creator": None, "Producer": None, "CreationDate": None})
