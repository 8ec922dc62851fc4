"""Movies of a swimmer's trajectory: its mesh at each frame, seen in the beat plane."""

import os
from pathlib import Path

import cv2
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from leishsim.plots.virtual_promastigote import draw_mesh_2d  # noqa: E402


def render_frames(meshes, paths, *, width_px=960, dpi=160, margin=0.15, wall=False):
    """RGB frames (height, width, 3) uint8 of projected meshes on fixed axes.

    ``meshes``: per frame a dict part -> TriangleMesh in the lab frame, drawn projected
    on the x̂1x̂2 plane (the beat plane of a planar run) with the parts' colours;
    ``paths``: per frame the points (k, 2) of the x0 path so far, drawn dashed. With
    ``wall``, the wall x̂1 = 0 is drawn at the bottom (x̂2 across, x̂1 up); without,
    x̂1 runs across and x̂2 up. One scale on both axes.
    """
    across, up = (1, 0) if wall else (0, 1)
    points = np.vstack([m.vertices[:, :2] for frame in meshes for m in frame.values()])
    low, high = points.min(axis=0) - margin, points.max(axis=0) + margin
    if wall:
        low[0] = min(low[0], -0.05)
    span = high - low
    height_px = int(round(width_px * span[up] / span[across] / 2)) * 2  # even, for the codec
    figure = plt.figure(figsize=(width_px / dpi, height_px / dpi), dpi=dpi)
    ax = figure.add_axes([0, 0, 1, 1])
    frames = []
    for parts, path in zip(meshes, paths):
        ax.clear()
        ax.set_xlim(low[across], high[across])
        ax.set_ylim(low[up], high[up])
        ax.set_aspect("equal")
        ax.set_axis_off()
        if wall:
            ax.axhspan(low[0], 0.0, color="0.75")
        draw_mesh_2d(ax, parts, across=across, up=up, linewidth=0.2)
        if len(path) > 1:
            ax.plot(path[:, across], path[:, up], "k--", lw=0.8, zorder=3)
        figure.canvas.draw()
        frames.append(np.asarray(figure.canvas.buffer_rgba())[:, :, :3].copy())
    plt.close(figure)
    return frames


def write_webm(frames, path, fps):
    """Write RGB frames (height, width, 3) uint8 as VP9 in a WebM file, a codec every current
    browser plays (the HTML report embeds the movies); the file appears only once complete."""
    if not frames:
        raise ValueError(f"{path}: no frames to write")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.stem + ".partial" + path.suffix)
    height, width = frames[0].shape[:2]
    # FFmpeg warns on stderr that "VP90" is not WebM's own tag, then writes VP9 all the same
    writer = cv2.VideoWriter(str(partial), cv2.VideoWriter_fourcc(*"VP90"), float(fps), (width, height))
    if not writer.isOpened():
        raise OSError(f"{path}: OpenCV cannot open a VP9/WebM writer (its FFmpeg lacks libvpx)")
    try:
        for frame in frames:
            writer.write(cv2.cvtColor(frame, cv2.COLOR_RGB2BGR))
    finally:
        writer.release()
    os.replace(partial, path)
