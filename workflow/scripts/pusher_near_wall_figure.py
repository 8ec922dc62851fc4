"""Draw h̄(t) and θ̄(t) of the pusher runs near the wall (running period means), the
study's window shaded."""

from leishsim.analysis.long_time import STUDY_WINDOW, configuration_path, run_summary, running_period_mean
from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.plots.long_time import SECONDS_PER_TIME_UNIT, plot_running_means
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    members = []
    for name, path in zip(snakemake.params.names, snakemake.input.runs):
        trajectory, provenance = read_table(path)
        run, cell = RunSpec.from_config(provenance["parameters"]["run"]), swimmer_of(provenance["parameters"])
        label = f"{name} ({run.wall_force_label}, T/{run.steps_per_beat}): {run_summary(cell, trajectory)['outcome']}"
        configuration = configuration_path(trajectory)
        members.append((label, configuration, running_period_mean(configuration, cell.period)))
    window = [beats * cell.period * SECONDS_PER_TIME_UNIT for beats in STUDY_WINDOW]
    band = (*window, f"beats {STUDY_WINDOW[0]:g}–{STUDY_WINDOW[1]:g}, the study's run of 1.4 s")
    plot_running_means(members, ("h", "theta"), title="pusher near the wall", band=band).savefig(
        snakemake.output[0], metadata={"Creator": None, "Producer": None, "CreationDate": None})
