"""Fig. 4b: the stored Fourier power spectrum of a sample cell, the one its frequency came from."""

from leishsim.io import read_table
from leishsim.plots.beat import plot_fourier_spectrum
from leishsim.runtime import snakemake_job
from leishsim.video.analysis import spectrum_from_table

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    spectrum, _ = read_table(snakemake.input.spectrum)
    beat, _ = read_table(snakemake.input.beat)
    figure = plot_fourier_spectrum(*spectrum_from_table(spectrum), frequency=float(beat["frequency_hz"].iloc[0]))
    figure.savefig(snakemake.output[0], dpi=snakemake.params.dpi, metadata={"Software": None})
