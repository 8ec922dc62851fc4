"""Fig. 1: two confined phase-contrast frames and a dark-field montage of a bulk cell."""

from leishsim.plots.beat import plot_video_frames
from leishsim.runtime import snakemake_job
from leishsim.video.io import read_video
from leishsim.video.population import population_video
from leishsim.video.synth import dark_field_montage

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    settings = snakemake.params.video
    cells = settings["figure_cells"]
    confined = [read_video(path)[0] for path in snakemake.input.confined]
    um_per_px = population_video(settings, "default", cells["confined"][0])[1].um_per_px
    cell = population_video(settings, "default", cells["bulk"])[0]
    montage = dark_field_montage(cell, images=settings["bulk_montage_frames"], interval_s=0.5,
                                 um_per_px=settings["bulk_um_per_px"], seed=settings["seed"])
    figure = plot_video_frames(confined, montage, um_per_px=um_per_px, bulk_um_per_px=settings["bulk_um_per_px"])
    figure.savefig(snakemake.output[0], dpi=snakemake.params.dpi, metadata={"Software": None})
