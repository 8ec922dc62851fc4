"""Draw one sweep: beat-averaged (θ/π, h) paths, or θ/π against time, one curve per value."""

from leishsim.analysis.long_time import beat_averaged_path, planar_path
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.plots.long_time import plot_sweep_angles, plot_sweep_paths
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    parameter = snakemake.params.parameter
    members = []
    for path in snakemake.input.members:
        trajectory, provenance = read_table(path)
        run = provenance["parameters"]["run"]
        cell = swimmer_of(provenance["parameters"])
        planar = planar_path(trajectory)
        members.append((f"{parameter} = {run[parameter]:g}", planar, beat_averaged_path(planar, cell.period)))
    title = f"{snakemake.wildcards.sweep.replace('_', ' ')}"
    plot = plot_sweep_paths if snakemake.params.plot == "path" else plot_sweep_angles
    plot(members, title=title).savefig(snakemake.output[0], metadata={"Creator": None, "Producer": None,
                                                                      "CreationDate": None})
