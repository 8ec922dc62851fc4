"""Track one video and measure its beat: a one-row parameter table, and the run's waveforms,
the spectrum its frequency was taken from and the per-frame sine fits (Figs. 4b, 4c)."""

import numpy as np
import pandas as pd

from leishsim.io import read_table, write_table
from leishsim.runtime import snakemake_job
from leishsim.video.analysis import TABLE_ORDER, BeatAnalysis, TrackingFailure, analyse_video, tracking_tables

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    if "truth" in snakemake.input.keys():
        _, provenance = read_table(snakemake.input.truth)
        imaging = provenance["parameters"]["imaging"]
        name, condition = snakemake.wildcards.cell, snakemake.wildcards.condition
    else:
        imaging = snakemake.params.video
        name, condition = snakemake.wildcards.name, imaging["condition"]
    try:
        analysis = analyse_video(snakemake.input.video, fps=imaging["fps"], um_per_px=imaging["um_per_px"])
    except TrackingFailure as failure:
        # a measurement outcome, not a broken input: the cell counts as not analysed
        print(f"not analysed: {failure}")
        analysis = None
        beat = pd.DataFrame([{"condition": condition, "cell": name, "status": f"not analysed: {failure}",
                              **{key: np.nan for key in BeatAnalysis.PARAMETERS}}])
    else:
        print(analysis.parameters())
        beat = pd.DataFrame([{"condition": condition, "cell": name, "status": "analysed", **analysis.parameters()}])
    settings = {"video": str(snakemake.input.video), "fps": imaging["fps"], "um_per_px": imaging["um_per_px"]}
    write_table(beat, snakemake.output.beat, parameters=settings)
    tables = tracking_tables(analysis)
    for table, path in [("waveform", snakemake.output.waveform), ("spectrum", snakemake.output.spectrum),
                        ("fits", snakemake.output.fits)]:
        write_table(tables[table], path, parameters=settings, sort_by=TABLE_ORDER[table])
