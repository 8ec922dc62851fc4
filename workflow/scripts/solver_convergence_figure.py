"""Plot the solver's mesh convergence with the fitted orders."""

from leishsim.analysis.solver_validation import convergence_orders
from leishsim.io import read_table
from leishsim.plots.convergence import plot_convergence
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    table, _ = read_table(snakemake.input.convergence)
    figure = plot_convergence(table, convergence_orders(table))
    figure.savefig(snakemake.output[0], dpi=snakemake.params.dpi, metadata={"Software": None})
