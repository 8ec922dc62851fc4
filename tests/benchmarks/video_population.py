"""Benchmark: synthesis and tracking of the paper-size population (126 cells) on 2 cores.

Each cell is rendered, written as FFV1 AVI, read back and analysed, in a pool of two
worker processes (one per core, each single-threaded). Also reports the tracking rate
on one core for 256 × 256 frames. Run: python tests/benchmarks/video_population.py [cells]
"""

import os
import sys
import tempfile
import time
from multiprocessing import Pool

os.environ.setdefault("OMP_NUM_THREADS", "1")

import cv2  # noqa: E402

from leishsim.video.analysis import analyse_video  # noqa: E402
from leishsim.video.io import write_avi  # noqa: E402
from leishsim.video.population import population_video  # noqa: E402
from leishsim.video.synth import render_video  # noqa: E402
from leishsim.video.track import TrackingSettings, line_scale_um, track_frame  # noqa: E402

SETTINGS = {"seed": 2019, "conditions": {"default": {}}}


def synthesise_and_track(index):
    cv2.setNumThreads(1)
    cell, imaging, seed, _ = population_video(SETTINGS, "default", f"cell_{index:03d}")
    frames, _ = render_video(cell, imaging, seed)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "cell.avi")
        write_avi(path, frames, imaging.fps)
        start = time.perf_counter()
        analyse_video(path, fps=imaging.fps, um_per_px=imaging.um_per_px)
        return len(frames), time.perf_counter() - start


def main():
    cells = int(sys.argv[1]) if len(sys.argv) > 1 else 126
    start = time.perf_counter()
    with Pool(2) as pool:
        results = pool.map(synthesise_and_track, range(cells), chunksize=1)
    wall = time.perf_counter() - start
    frames = sum(n for n, _ in results)
    tracking = sum(t for _, t in results)
    print(f"{cells} cells, {frames} frames: synthesis + tracking {wall / 60:.1f} min on 2 cores")
    print(f"read + track + analyse: {frames / tracking:.0f} frames/s per core (256 x 256 frames)")
    cv2.setNumThreads(1)
    cell, imaging, seed, _ = population_video(SETTINGS, "default", "cell_000")
    video, _ = render_video(cell, imaging, seed)
    begin = time.perf_counter()
    settings = TrackingSettings(ridge_scale_um=line_scale_um(video, imaging.um_per_px))
    print(f"the flagellum's blur measured in {time.perf_counter() - begin:.2f} s on one core")
    track_frame(video[0], imaging.um_per_px, settings)
    begin = time.perf_counter()
    for frame in video:
        track_frame(frame, imaging.um_per_px, settings)
    print(f"tracking alone: {len(video) / (time.perf_counter() - begin):.0f} frames/s on one core")


if __name__ == "__main__":
    main()
