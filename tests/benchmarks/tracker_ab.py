"""Benchmark: this checkout's tracker against another checkout's, frame by frame in turn.

On these machines the speed drifts within minutes, so two runs one after the other do not
compare. Here both trackers run in one process: the other checkout's package is copied
under the name ``leishsim_other`` and each frame of the paper population's first videos is
traced by one and then the other (``track_frame``, then ``fit_sine`` of its waveform), one
thread each, after each has measured the video's blur (``line_scale_um``, the scale selection
on 16 of its frames). Prints the seconds of each and their ratio, after a warm-up that
compiles both, and the frames whose traces (or videos whose blurs) differ between the two.
Run: python tests/benchmarks/tracker_ab.py OTHER_CHECKOUT [videos, default 3]
"""

import os
import re
import shutil
import sys
import tempfile
import time
from importlib import import_module
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import cv2  # noqa: E402
import numba  # noqa: E402
import numpy as np  # noqa: E402

from leishsim.video.population import population_video  # noqa: E402
from leishsim.video.synth import render_video  # noqa: E402

SETTINGS = {"seed": 2019, "conditions": {"default": {}}}


def other_package(checkout, folder, modules=("video.track", "video.analysis")):
    """Import ``modules`` of the package of ``checkout`` as ``leishsim_other.<module>``, from
    a renamed copy in ``folder``."""
    copy = Path(folder) / "leishsim_other"
    shutil.copytree(Path(checkout) / "workflow" / "leishsim", copy, ignore=shutil.ignore_patterns("__pycache__"))
    for path in copy.rglob("*.py"):
        path.write_text(re.sub(r"\bleishsim\b", "leishsim_other", path.read_text()))
    sys.path.insert(0, str(folder))
    return tuple(import_module(f"leishsim_other.{module}") for module in modules)


def trace(track, analysis, frame, um_per_px, settings):
    """The frame's FrameTrace, the seconds of ``track_frame`` and of ``fit_sine`` on its
    waveform (0 if it did not track)."""
    start = time.perf_counter()
    result = track.track_frame(frame, um_per_px, settings)
    traced = time.perf_counter()
    if result.ok:
        analysis.fit_sine(result.waveform[:, 0], result.waveform[:, 1])
    return result, traced - start, time.perf_counter() - traced


def main(checkout, videos=3):
    cv2.setNumThreads(1)
    numba.set_num_threads(1)
    track, analysis = import_module("leishsim.video.track"), import_module("leishsim.video.analysis")
    with tempfile.TemporaryDirectory() as folder:
        other_track, other_analysis = other_package(checkout, folder)
        totals = {"this": [0.0, 0.0, 0.0], "other": [0.0, 0.0, 0.0]}
        modules = {"this": (track, analysis), "other": (other_track, other_analysis)}
        differing_blurs, differing_frames = 0, 0
        for index in range(videos):
            cell, imaging, seed, _ = population_video(SETTINGS, "default", f"cell_{index:03d}")
            frames, _ = render_video(cell, imaging, seed)
            scales = {}
            for label, (module, _) in modules.items():
                start = time.perf_counter()
                scales[label] = module.line_scale_um(frames, imaging.um_per_px)
                if index:  # the first video compiles
                    totals[label][0] += time.perf_counter() - start
            differing_blurs += scales["this"] != scales["other"]
            settings = {label: module.TrackingSettings(ridge_scale_um=scales["this"])
                        for label, (module, _) in modules.items()}
            for k, frame in enumerate(frames):
                traces = {}
                for label, (module, fits) in modules.items():
                    traces[label], *seconds = trace(module, fits, frame, imaging.um_per_px, settings[label])
                    if index or k >= 3:  # the first frames compile
                        totals[label][1:] = [a + b for a, b in zip(totals[label][1:], seconds)]
                differing_frames += not same_trace(traces["this"], traces["other"])
    for label, (measured, traced, fitted) in totals.items():
        print(f"{label} checkout: line_scale_um {measured:.2f} s, track_frame {traced:.2f} s, "
              f"fit_sine {fitted:.2f} s over {videos} videos")
    ratios = [other / this for other, this in zip(totals["other"], totals["this"])]
    print(f"other / this: line_scale_um {ratios[0]:.2f}, track_frame {ratios[1]:.2f}, fit_sine {ratios[2]:.2f}, "
          f"all {sum(totals['other']) / sum(totals['this']):.2f}")
    print(f"videos whose blur differs: {differing_blurs}; frames whose trace differs: {differing_frames}")


def same_trace(this, other):
    """Whether two FrameTraces are the same to the bit (NaN equal to NaN)."""
    return this.ok == other.ok and all(
        np.array_equal(getattr(this, name), getattr(other, name), equal_nan=True)
        for name in ("centroid", "base", "body_length", "flagellum_length", "points", "waveform"))


if __name__ == "__main__":
    main(sys.argv[1], *(int(argument) for argument in sys.argv[2:]))
