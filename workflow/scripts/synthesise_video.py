"""Render a batch of the population's synthetic videos, each with its ground truth."""

from dataclasses import asdict

from leishsim.io import write_table
from leishsim.runtime import snakemake_job
from leishsim.video.io import write_avi
from leishsim.video.population import population_video
from leishsim.video.synth import render_video

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    settings, condition = snakemake.params.video, snakemake.params.condition
    for cell_id, video, truth_path in zip(snakemake.params.cells, snakemake.output.videos, snakemake.output.truths):
        cell, imaging, seed, truth_row = population_video(settings, condition, cell_id)
        frames, truth = render_video(cell, imaging, seed)
        write_avi(video, frames, imaging.fps)
        table = truth["centreline"].merge(truth["frames"], on="frame")
        write_table(table, truth_path, sort_by=["frame", "index"],
                    parameters={"imaging": asdict(imaging), "cell": asdict(cell), "truth": truth_row, "seed": seed})
        print(f"{condition} {cell_id}: {video}")
