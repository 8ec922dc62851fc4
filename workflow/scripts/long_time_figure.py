"""Draw Fig. 8: the cell at the start and the end of long runs, with the running-mean path."""

from leishsim.analysis.long_time import configuration_path, run_summary, running_period_mean, start_and_end_meshes
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.plots.long_time import plot_long_time
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    runs = []
    for name, path in zip(snakemake.params.names, snakemake.input.runs):
        trajectory, provenance = read_table(path)
        cell = swimmer_of(provenance["parameters"])
        outcome = run_summary(cell, trajectory)["outcome"]
        title = f"{name} ({cell.beat.mode}, g = {provenance['parameters']['run']['wall_force']:g}): {outcome}"
        runs.append((title, start_and_end_meshes(cell, trajectory),
                     running_period_mean(configuration_path(trajectory), cell.period)))
    plot_long_time(runs).savefig(snakemake.output[0], metadata={"Creator": None, "Producer": None,
                                                                "CreationDate": None})
