"""Benchmark: the tracker's bias on the paper's synthetic populations, for any tracking settings.

Renders the first cells of each imaging condition of config/config.yaml (``video``), and the
same cells through the independent renderer of ``tests/reference_microscope.py`` (condition
``reference``: 128 frames at 200 frames/s, another PSF, halo, flagellum and body profile and
noise), tracks each with ``TrackingSettings`` changed by the ``name=value`` arguments, and
prints the table of ``leishsim.video.summary.tracking_accuracy`` (median relative bias and
median absolute relative error per condition and parameter) and the run time. Two worker
processes, one per core. Run:

    python tests/benchmarks/tracking_bias.py [cells per condition, default 40] [name=value ...]
    python tests/benchmarks/tracking_bias.py 40 body_smoothing_um=0.15 ridge_scale_um=0.2
"""

import os
import sys
import tempfile
import time
from dataclasses import replace
from multiprocessing import Pool
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import cv2  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from leishsim.video.analysis import TrackingFailure, analyse_video  # noqa: E402
from leishsim.video.io import write_avi  # noqa: E402
from leishsim.video.population import population_video  # noqa: E402
from leishsim.video.summary import FEATURES, tracking_accuracy  # noqa: E402
from leishsim.video.synth import render_video  # noqa: E402
from leishsim.video.track import TrackingSettings  # noqa: E402

TESTS = Path(__file__).resolve().parents[1]
CONFIG = TESTS.parent / "config" / "config.yaml"
sys.path.insert(0, str(TESTS))
import reference_microscope  # noqa: E402

REFERENCE_FPS, REFERENCE_FRAMES = 200.0, 128
COLUMNS = [column for column, _, _ in FEATURES]


def track_one(job):
    """(tracked row, truth row) of one cell of one condition."""
    cv2.setNumThreads(1)
    video_settings, condition, cell_id, settings = job
    if condition == "reference":
        cell, imaging, seed, truth = population_video(video_settings, "default", cell_id)
        imaging = replace(imaging, fps=REFERENCE_FPS, n_frames=REFERENCE_FRAMES)
        frames = reference_microscope.render(cell, n_frames=imaging.n_frames, fps=imaging.fps,
                                             um_per_px=imaging.um_per_px, size=imaging.size, seed=seed)
        truth["condition"] = condition
    else:
        cell, imaging, seed, truth = population_video(video_settings, condition, cell_id)
        frames, _ = render_video(cell, imaging, seed)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "cell.avi")
        write_avi(path, frames, imaging.fps)
        try:
            measured = analyse_video(path, fps=imaging.fps, um_per_px=imaging.um_per_px, settings=settings).parameters()
        except TrackingFailure:
            measured = {}
    tracked = {"condition": condition, "cell": cell_id, **{column: measured.get(column) for column in COLUMNS}}
    return tracked, {key: truth[key] for key in ("condition", "cell", *COLUMNS)}


def main():
    arguments = sys.argv[1:]
    cells = int(arguments.pop(0)) if arguments and "=" not in arguments[0] else 40
    changes = dict(argument.split("=", 1) for argument in arguments)
    settings = replace(TrackingSettings(), **{name: float(value) for name, value in changes.items()})
    video_settings = yaml.safe_load(CONFIG.read_text())["video"]
    conditions = [*video_settings["conditions"], "reference"]
    jobs = [(video_settings, condition, f"cell_{index:03d}", settings)
            for condition in conditions for index in range(cells)]
    start = time.perf_counter()
    with Pool(2) as pool:
        rows = pool.map(track_one, jobs)
    tracked = pd.DataFrame([row for row, _ in rows]).astype({column: float for column in COLUMNS})
    truth = pd.DataFrame([row for _, row in rows])
    print(settings)
    print(tracking_accuracy(tracked, truth).to_string(float_format=lambda value: f"{value:.4f}"))
    print(f"{len(jobs)} videos rendered and tracked in {time.perf_counter() - start:.0f} s on 2 cores")


if __name__ == "__main__":
    main()
