"""Virtual cell populations drawn from the study's beat-parameter distributions.

Walker et al. (2019), Fig. 4a, mean ± SD over the tracked promastigotes; each parameter is
drawn independently from a normal truncated (by redrawing) to a physical range:

    frequency           31.4  ± 9.42  Hz   in [12, 60] Hz
    wavelength          4.21  ± 1.00  µm   in [2.5, 8] µm
    amplitude           1.77  ± 0.877 µm   in [0.6, 3.5] µm
    flagellum length    14.9  ± 4.90  µm   in [7, 25] µm
    body length         9.81  ± 3.29  µm   in [5, 17] µm

The truncation shifts the means slightly (amplitude most, by ≈ +6 %; the others by
≤ 4 %). Initial beat phase: uniform in [0, 2π). Kinematics: heading ψ0 uniform in
[0, 2π), swimming speed v uniform in [2, 10] µm/s, turning rate ω uniform in
[−0.5, 0.5] rad/s, redrawn until the whole cell can stay ≥ 3 µm inside the frame for the
whole video; the initial base p0 is then uniform over the positions where it does.

Frame: every video is 256 × 256 px, the tracker benchmark's size. At the study's
0.2 µm/px that is 51.2 µm, too tight for the longest cells (17 µm body + 25 µm
flagellum, drifting up to 12.8 µm in a video), so populations are imaged at
0.25 µm/px (64 µm). Cells alternate between 200 frames/s (256 frames) and 400 frames/s
(512 frames): the same 1.28 s, half the population at each rate.
"""

import math
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from leishsim.video.synth import CellParameters, Imaging, beat_parameters, cell_bounds_um, frame_limits_um


@dataclass(frozen=True)
class Distribution:
    """A normal of mean ± sd truncated to [low, high]."""

    mean: float
    sd: float
    low: float
    high: float


PAPER_DISTRIBUTIONS = {
    "frequency_hz": Distribution(31.4, 9.42, 12.0, 60.0),
    "wavelength_um": Distribution(4.21, 1.00, 2.5, 8.0),
    "amplitude_um": Distribution(1.77, 0.877, 0.6, 3.5),
    "flagellum_length_um": Distribution(14.9, 4.90, 7.0, 25.0),
    "body_length_um": Distribution(9.81, 3.29, 5.0, 17.0),
}

POPULATION_UM_PER_PX = 0.25
POPULATION_SIZE = (256, 256)
DURATION_FRAMES = {200.0: 256, 400.0: 512}  # frames per video at each rate: 1.28 s
SWIM_SPEED_UM_S = (2.0, 10.0)
MAX_TURNING_RATE = 0.5  # rad/s
FRAME_MARGIN_UM = 3.0
_MAX_KINEMATIC_DRAWS = 1000


def population_imaging(index):
    """Imaging of the population's cell ``index``: 200 frames/s for even, 400 for odd."""
    fps = 200.0 if index % 2 == 0 else 400.0
    return Imaging(fps=fps, n_frames=DURATION_FRAMES[fps], size=POPULATION_SIZE, um_per_px=POPULATION_UM_PER_PX)


def _truncated_normal(rng, distribution):
    while True:
        value = rng.normal(distribution.mean, distribution.sd)
        if distribution.low <= value <= distribution.high:
            return float(value)


def _draw_cell(rng, imaging):
    beat = {name: _truncated_normal(rng, distribution) for name, distribution in PAPER_DISTRIBUTIONS.items()}
    phase = rng.uniform(0.0, 2.0 * math.pi)
    left, right, top, bottom = frame_limits_um(imaging)
    for _ in range(_MAX_KINEMATIC_DRAWS):
        cell = CellParameters(**beat, initial_phase=phase, swim_speed_um_s=rng.uniform(*SWIM_SPEED_UM_S),
                              turning_rate=rng.uniform(-MAX_TURNING_RATE, MAX_TURNING_RATE),
                              initial_heading=rng.uniform(0.0, 2.0 * math.pi), initial_base_um=(0.0, 0.0))
        # the bounds move rigidly with p0: solve for the p0 that keep the margin
        x_min, x_max, y_min, y_max = cell_bounds_um(cell, imaging)
        x_range = (left + FRAME_MARGIN_UM - x_min, right - FRAME_MARGIN_UM - x_max)
        y_range = (top + FRAME_MARGIN_UM - y_min, bottom - FRAME_MARGIN_UM - y_max)
        if x_range[0] <= x_range[1] and y_range[0] <= y_range[1]:
            return replace(cell, initial_base_um=(float(rng.uniform(*x_range)), float(rng.uniform(*y_range))))
    raise RuntimeError(f"no swimming path keeps the cell {beat} {FRAME_MARGIN_UM} µm inside the frame")


def draw_population(n, seed):
    """n independent cells (list of CellParameters) for the imagings population_imaging(i).

    Cell i has its own random stream (the seed's i-th spawned child), so the first cells
    of a larger population are the cells of a smaller one.
    """
    streams = np.random.SeedSequence(seed).spawn(n)
    return [_draw_cell(np.random.default_rng(stream), population_imaging(i)) for i, stream in enumerate(streams)]


def population_table(cells, imagings):
    """One row per cell: cell ("cell_000", …), fps, um_per_px, n_frames and the ground-truth
    beat parameters (frequency_hz, wavelength_um, amplitude_um, flagellum_length_um,
    body_length_um)."""
    return pd.DataFrame([{"cell": f"cell_{i:03d}", "fps": imaging.fps, "um_per_px": imaging.um_per_px,
                          "n_frames": imaging.n_frames, **beat_parameters(cell)}
                         for i, (cell, imaging) in enumerate(zip(cells, imagings, strict=True))])


def population_video(settings, condition, cell_id):
    """Everything needed to render one video of the workflow's population.

    ``settings``: the config's ``video`` section (seed, conditions: Imaging overrides per
    condition); ``cell_id``: "cell_007" and the like. Returns (CellParameters, Imaging,
    noise seed, ground-truth row with condition and cell).
    """
    index = int(cell_id.split("_")[1])
    conditions = list(settings["conditions"])
    if condition not in conditions:
        raise ValueError(f"unknown imaging condition {condition!r}; the config has {conditions}")
    cell = draw_population(index + 1, settings["seed"])[index]
    try:
        imaging = replace(population_imaging(index), **settings["conditions"][condition])
    except TypeError as error:
        raise ValueError(f"video.conditions.{condition}: {error}") from None
    seed = int(np.random.SeedSequence([settings["seed"], conditions.index(condition), index]).generate_state(1)[0])
    return cell, imaging, seed, {"condition": condition, "cell": cell_id, **beat_parameters(cell)}
