"""Track a batch of videos and measure each one's beat: per video a one-row parameter table,
and the run's waveforms, the spectrum its frequency was taken from and the per-frame sine
fits (Figs. 4b, 4c). A synthetic video's imaging is read from its ground truth, a user's
from the config."""

import numpy as np
import pandas as pd

from leishsim.io import read_table, write_table
from leishsim.runtime import snakemake_job
from leishsim.video.analysis import TABLE_ORDER, BeatAnalysis, TrackingFailure, analyse_video, tracking_tables


def track(video, imaging, name, condition, outputs):
    """Track one video, write its four tables to ``outputs`` (beat, waveform, spectrum, fits)."""
    try:
        analysis = analyse_video(video, fps=imaging["fps"], um_per_px=imaging["um_per_px"])
    except TrackingFailure as failure:
        # a measurement outcome, not a broken input: the cell counts as not analysed
        print(f"{name} not analysed: {failure}")
        analysis = None
        beat = pd.DataFrame([{"condition": condition, "cell": name, "status": f"not analysed: {failure}",
                              **{key: np.nan for key in BeatAnalysis.PARAMETERS}}])
    else:
        print(name, analysis.parameters())
        beat = pd.DataFrame([{"condition": condition, "cell": name, "status": "analysed", **analysis.parameters()}])
    settings = {"video": str(video), "fps": imaging["fps"], "um_per_px": imaging["um_per_px"]}
    beat_path, *table_paths = outputs
    write_table(beat, beat_path, parameters=settings)
    tables = tracking_tables(analysis)
    for table, path in zip(("waveform", "spectrum", "fits"), table_paths):
        write_table(tables[table], path, parameters=settings, sort_by=TABLE_ORDER[table])


with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    outputs = zip(snakemake.output.beats, snakemake.output.waveforms, snakemake.output.spectra, snakemake.output.fits)
    if "truths" in snakemake.input.keys():
        imagings = [read_table(path)[1]["parameters"]["imaging"] for path in snakemake.input.truths]
        condition = snakemake.params.condition
    else:
        imagings = [snakemake.params.video]
        condition = snakemake.params.video["condition"]
    for video, imaging, name, paths in zip(snakemake.input.videos, imagings, snakemake.params.names, outputs):
        track(video, imaging, name, condition, paths)
