"""Fig. 4c: the extracted waveform of a sample cell against its stored single-sine fits."""

from leishsim.io import read_table
from leishsim.plots.beat import plot_model_beat
from leishsim.runtime import snakemake_job
from leishsim.video.analysis import fits_from_table, waveforms_from_table

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    waveform, _ = read_table(snakemake.input.waveform)
    fits, _ = read_table(snakemake.input.fits)
    shapes = waveforms_from_table(waveform)
    frames, parameters = fits_from_table(fits)
    figure = plot_model_beat([shapes[frame] for frame in frames], parameters)
    figure.savefig(snakemake.output[0], dpi=snakemake.params.dpi, metadata={"Software": None})
