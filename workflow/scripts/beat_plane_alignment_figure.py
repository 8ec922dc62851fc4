"""Draw the roll ψ̄(t) and angle θ̄(t) of runs started with a rolled beat plane, and the
beat-averaged roll rate of their bodies near the wall."""

from leishsim.analysis.long_time import configuration_path, running_period_mean
from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.plots.long_time import plot_alignment
from leishsim.runtime import snakemake_job


with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    series, labels = [], {}
    for name, path in zip(snakemake.params.names, snakemake.input.runs):
        trajectory, provenance = read_table(path)
        run, cell = RunSpec.from_config(provenance["parameters"]["run"]), swimmer_of(provenance["parameters"])
        labels[name] = f"body length {cell.morphology.body_length:.3g}, {run.wall_force_label}"
        configuration = configuration_path(trajectory)
        series.append((f"({run.theta_over_pi:g}π, {run.h:g})", labels[name], run.roll_over_pi, configuration,
                       running_period_mean(configuration, cell.period)))
    rates = read_table(snakemake.input.rates)[0]
    rates = rates.assign(label=rates["run"].map(labels))
    plot_alignment(series, rates).savefig(snakemake.output[0], metadata={"Creator": None, "Producer": None,
                                                                         "CreationDate": None})
