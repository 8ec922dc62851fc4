"""Fig. 4c: the extracted waveform of a sample cell against the fitted single-sine beat."""

from leishsim.io import read_table
from leishsim.plots.beat import plot_model_beat
from leishsim.runtime import snakemake_job
from leishsim.video.analysis import waveform_fits

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    waveform, _ = read_table(snakemake.input.waveform)
    waveforms, fits = waveform_fits(waveform)
    figure = plot_model_beat(waveforms, fits)
    figure.savefig(snakemake.output[0], dpi=snakemake.params.dpi, metadata={"Software": None})
