"""Virtual cell populations drawn from the study's beat-parameter distributions.

What the study gives: Walker et al. (2019), Fig. 4a, the mean ± SD of each parameter over
its N = 126 tracked promastigotes, and nothing of how the parameters vary together:

    frequency           31.4  ± 9.42  Hz
    wavelength          4.21  ± 1.00  µm
    amplitude           1.77  ± 0.877 µm
    flagellum length    14.9  ± 4.90  µm
    body length         9.81  ± 3.29  µm

The joint law chosen here. Each parameter is lognormal with the study's mean m and SD s
(log-mean ln m − σ²/2, log-SD σ = √ln(1 + s²/m²)): positive, and as skewed as lengths
and rates of cells are. A law of independent parameters cannot be the study's: a
flagellum of radius r = 0.15 µm cannot bend tighter than its own radius, but the beat's
tightest bend, at its crests, has radius

    ρ = 1/(A k²) = λ²/(4π² A),   k = 2π/λ,

and independent draws put ρ below r for 19 % of cells (A = 3.5 µm with λ = 2.5 µm bends
at 0.045 µm), cells the study could not have tracked. So ln A and ln λ are correlated,
with correlation c: ln(ρ/r) = 2 ln λ − ln A − ln(4π² r) is then normal with mean
μ_ρ = 2μ_λ − μ_A − ln(4π² r) and variance σ_ρ² = 4σ_λ² + σ_A² − 4cσ_λσ_A, and the law's
mass at ρ < r is Φ(−μ_ρ/σ_ρ). c is the least correlation at which that mass is one cell in
the study's 126 (:func:`amplitude_wavelength_log_correlation`: c = 0.868), the law closest
to independence that expects no folded cell in the study's sample; the study's own
marginals give 2σ_λ ≈ σ_A, so at c = 1 every cell would bend to the same ρ = 1.79 r.
The other parameters are independent. A drawn cell is then kept only if

- ρ ≥ r (the remaining 1/126 of the law is skipped): the conditioned law has
  A = 1.765 ± 0.872 µm and λ = 4.215 ± 1.000 µm against the study's 1.77 ± 0.877 and
  4.21 ± 1.00, the other parameters exactly the study's;
- the whole cell stays inside the frame for its video with some swimming path (below),
  as the study's cells were those that stayed in view; a cell that cannot is skipped.

Its flagellum also clears its body: x1 = ξ ≥ 0 along the whole flagellum while the body
lies at x1 ≤ 0, so only the tube's own thickness can reach back into the body, at the
base, which the simulated cell's flagellar base gap clears
(:mod:`leishsim.swimmer.mesh_rule`; ``tests/unit/test_synth.py`` checks it on the
paper's population).

Sampling: the shapes are the points of a scrambled Sobol sequence mapped through the law
(:func:`draw_population`), so that a population of a hundred cells has the law's marginals to
within a percent or so, where independent draws scatter by SD/√n.

Kinematics: initial beat phase uniform in [0, 2π), heading ψ0 uniform in [0, 2π),
swimming speed v uniform in [2, 10] µm/s, turning rate ω uniform in [−0.5, 0.5] rad/s,
redrawn until the whole cell can stay ≥ 3 µm inside the frame for the whole video; the
initial base p0 is then uniform over the positions where it does.

Frame: every video is 256 × 256 px, the tracker benchmark's size. At the study's
0.2 µm/px that is 51.2 µm, too tight for the longer cells (a 17 µm body with a 25 µm
flagellum, drifting up to 12.8 µm in a video), so populations are imaged at
0.25 µm/px (64 µm). Cells alternate between 200 frames/s (256 frames) and 400 frames/s
(512 frames): the same 1.28 s, half the population at each rate.
"""

import math
import warnings
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from scipy.special import ndtri

from leishsim.swimmer.beat import Beat
from leishsim.video.synth import CellParameters, Imaging, beat_parameters, cell_bounds_um, frame_limits_um


@dataclass(frozen=True)
class Lognormal:
    """The lognormal law of mean ``mean`` and standard deviation ``sd``."""

    mean: float
    sd: float

    @property
    def log_sd(self):
        """σ = √ln(1 + sd²/mean²), the SD of the logarithm."""
        return math.sqrt(math.log1p((self.sd / self.mean) ** 2))

    @property
    def log_mean(self):
        """ln mean − σ²/2, the mean of the logarithm."""
        return math.log(self.mean) - 0.5 * self.log_sd ** 2

    def value(self, z):
        """The quantile of the standard normal deviate ``z``: exp(log_mean + log_sd · z)."""
        return math.exp(self.log_mean + self.log_sd * z)


#: the study's Fig. 4a, each parameter's marginal law
PAPER_DISTRIBUTIONS = {
    "frequency_hz": Lognormal(31.4, 9.42),
    "wavelength_um": Lognormal(4.21, 1.00),
    "amplitude_um": Lognormal(1.77, 0.877),
    "flagellum_length_um": Lognormal(14.9, 4.90),
    "body_length_um": Lognormal(9.81, 3.29),
}
#: the study's number of tracked cells (Fig. 4a)
STUDY_CELLS = 126
#: the flagellum's radius (µm), the tightest bend a real flagellum can make
FLAGELLUM_RADIUS_UM = CellParameters.flagellum_width_um / 2.0


def amplitude_wavelength_log_correlation(folded_fraction=1.0 / STUDY_CELLS, distributions=PAPER_DISTRIBUTIONS,
                                         radius_um=FLAGELLUM_RADIUS_UM):
    """The correlation c of ln A and ln λ at which the lognormal law puts ``folded_fraction``
    of its cells at a bend radius ρ below ``radius_um`` (module docstring):

        Φ(−μ_ρ/σ_ρ) = folded_fraction,   σ_ρ² = 4σ_λ² + σ_A² − 4cσ_λσ_A.

    ValueError where no correlation in [0, 1] gives it."""
    amplitude, wavelength = distributions["amplitude_um"], distributions["wavelength_um"]
    mean = 2.0 * wavelength.log_mean - amplitude.log_mean - math.log(4.0 * math.pi ** 2 * radius_um)
    deviate = -float(ndtri(folded_fraction))  # σ_ρ = μ_ρ / deviate
    correlation = ((4.0 * wavelength.log_sd ** 2 + amplitude.log_sd ** 2 - (mean / deviate) ** 2)
                   / (4.0 * wavelength.log_sd * amplitude.log_sd)) if deviate > 0 else math.nan
    if not (mean > 0 and 0.0 <= correlation <= 1.0):
        raise ValueError(f"no correlation of ln A and ln λ in [0, 1] puts {folded_fraction:g} of the cells "
                         f"below a bend radius of {radius_um:g} µm")
    return correlation


AMPLITUDE_WAVELENGTH_LOG_CORRELATION = amplitude_wavelength_log_correlation()

POPULATION_UM_PER_PX = 0.25
POPULATION_SIZE = (256, 256)
DURATION_FRAMES = {200.0: 256, 400.0: 512}  # frames per video at each rate: 1.28 s
SWIM_SPEED_UM_S = (2.0, 10.0)
MAX_TURNING_RATE = 0.5  # rad/s
FRAME_MARGIN_UM = 3.0
_MAX_KINEMATIC_DRAWS = 1000
_MAX_SHAPE_DRAWS = 100
# Sobol points drawn per cell: the bend rule keeps 125 in 126, the frame nearly all
_SHAPES_PER_CELL = 2


def population_imaging(index):
    """Imaging of the population's cell ``index``: 200 frames/s for even, 400 for odd."""
    fps = 200.0 if index % 2 == 0 else 400.0
    return Imaging(fps=fps, n_frames=DURATION_FRAMES[fps], size=POPULATION_SIZE, um_per_px=POPULATION_UM_PER_PX)


def _normal_deviates(n, seed):
    """The first n points (n, 5) of the seed's scrambled Sobol sequence in 5 dimensions, as
    standard normal deviates (the inverse normal of each coordinate)."""
    from scipy.stats import qmc  # only the drawing needs it: 1 s of every importer's start-up

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # balance is best at powers of 2, still good at any n
        return ndtri(qmc.Sobol(5, scramble=True, seed=seed).random(n))


def _shape(z):
    """The beat and lengths (µm, Hz) of the normal deviates z (5,) under the joint law, or None
    where the beat bends tighter than the flagellum's radius (module docstring)."""
    laws, c = PAPER_DISTRIBUTIONS, AMPLITUDE_WAVELENGTH_LOG_CORRELATION
    shape = {"frequency_hz": laws["frequency_hz"].value(z[2]),
             "wavelength_um": laws["wavelength_um"].value(c * z[0] + math.sqrt(1.0 - c * c) * z[1]),
             "amplitude_um": laws["amplitude_um"].value(z[0]),
             "flagellum_length_um": laws["flagellum_length_um"].value(z[3]),
             "body_length_um": laws["body_length_um"].value(z[4])}
    bend_radius = Beat(amplitude=shape["amplitude_um"], wavelength=shape["wavelength_um"]).bend_radius
    return shape if bend_radius >= FLAGELLUM_RADIUS_UM else None


def _swimming_path(rng, shape, imaging):
    """The cell of ``shape`` with a swimming path that keeps it FRAME_MARGIN_UM inside the
    frame for the whole video, or None where none of _MAX_KINEMATIC_DRAWS does."""
    phase = rng.uniform(0.0, 2.0 * math.pi)
    left, right, top, bottom = frame_limits_um(imaging)
    for _ in range(_MAX_KINEMATIC_DRAWS):
        cell = CellParameters(**shape, initial_phase=phase, swim_speed_um_s=rng.uniform(*SWIM_SPEED_UM_S),
                              turning_rate=rng.uniform(-MAX_TURNING_RATE, MAX_TURNING_RATE),
                              initial_heading=rng.uniform(0.0, 2.0 * math.pi), initial_base_um=(0.0, 0.0))
        # the bounds move rigidly with p0: solve for the p0 that keep the margin
        x_min, x_max, y_min, y_max = cell_bounds_um(cell, imaging)
        x_range = (left + FRAME_MARGIN_UM - x_min, right - FRAME_MARGIN_UM - x_max)
        y_range = (top + FRAME_MARGIN_UM - y_min, bottom - FRAME_MARGIN_UM - y_max)
        if x_range[0] <= x_range[1] and y_range[0] <= y_range[1]:
            return replace(cell, initial_base_um=(float(rng.uniform(*x_range)), float(rng.uniform(*y_range))))
    return None


def draw_population(n, seed):
    """The population's first n cells (list of CellParameters), cell i for the imaging
    population_imaging(i).

    Shapes (beat and lengths) are the points of the seed's scrambled Sobol sequence taken
    in order, each kept if it bends no tighter than the flagellum's radius and the cell can
    stay in its frame (module docstring): a quasi-random sample, whose marginals follow the
    law far more closely than independent draws (at the paper's 126 cells and seed, A and
    λ within 1 % of the law's mean and SD, where independent draws of the same law were up
    to 13 % off). Cell i's phase and swimming path come from its own random stream (the
    seed's i-th spawned child). The first cells of a larger population are the cells of a
    smaller one.
    """
    streams = np.random.SeedSequence(seed).spawn(n)
    deviates = _normal_deviates(_SHAPES_PER_CELL * n + _MAX_SHAPE_DRAWS, seed)
    shapes = (shape for shape in map(_shape, deviates) if shape is not None)
    cells = []
    for i, stream in enumerate(streams):
        rng, imaging = np.random.default_rng(stream), population_imaging(i)
        for _, shape in zip(range(_MAX_SHAPE_DRAWS), shapes):
            cell = _swimming_path(rng, shape, imaging)
            if cell is not None:
                cells.append(cell)
                break
        else:
            raise RuntimeError(f"no shape drawn for cell {i} stays {FRAME_MARGIN_UM} µm inside the "
                               f"{imaging.size} px frame at {imaging.um_per_px} µm/px")
    return cells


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
