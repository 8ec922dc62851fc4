"""Fig. 4b: the temporal Fourier power spectrum along the flagellum of a sample cell."""

from leishsim.io import read_table
from leishsim.plots.beat import plot_fourier_spectrum
from leishsim.runtime import snakemake_job
from leishsim.video.analysis import waveform_spectrum

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    waveform, provenance = read_table(snakemake.input.waveform)
    frequencies, arclengths, power = waveform_spectrum(waveform, provenance["parameters"]["fps"])
    figure = plot_fourier_spectrum(frequencies, arclengths, power)
    figure.savefig(snakemake.output[0], dpi=snakemake.params.dpi, metadata={"Software": None})
