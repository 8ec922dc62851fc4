"""Convergence of a measured cell's swimming with its flagellum mesh: the basis of the mesh
rule's defaults (leishsim.swimmer.mesh_rule.MeshRule, as config/config.yaml sets it).

For each cell, on the rule's mesh (its bands refined by the rule's speed check, its points per
ring raised where the bands would make slivers) and on two finer meshes, with two and four more
points per ring and the bands in proportion, so that every mesh has elements of the same shape:

- U, the free-space swimming speed: the beat average over 8 phases of the axial velocity
  (10 µm per 0.1 s);
- ḣ and θ̇ near the wall, beat-averaged over 16 phases
  (leishsim.analysis.phase_plane.phase_samples) at θ = 0.35π with the cell's lowest
  point over the beat 0.3 (3 µm) above the wall. The gap, not the height of the flagellar
  base, is held: a base at h = 0.3 would put a long flagellum through the wall at this angle.

The error of each is against the Richardson extrapolation of the three meshes, with the
observed order (leishsim.analysis.convergence; the mesh's scale is its points per ring). The
meshes are refined in both directions because the bands alone, at a fixed number of points
around, make slivers on which the solution drifts instead of converging (the mesh rule's
docstring). Cells:

- the study's mean cell (Fig. 4a; bend radius 0.254 µm, 1.7 flagellum radii);
- the paper population's tightest cell that the rule admits (drawn as the workflow draws it,
  config video: seed, population);
- the rule's limit, the bend radius ``min_bend_radius_per_flagellum_radius`` flagellum radii
  (λ 3.5 µm, the study's mean lengths).

The seconds per solve (default threads) are given beside the yardstick, a dense LU of the
rule mesh's system timed in the same run (``yardstick.py``).

Run: python tests/benchmarks/measured_mesh.py [--cells mean tightest limit] [--extra-points 0 2 4]
"""

import argparse
import math
import time
from dataclasses import replace
from fractions import Fraction
from pathlib import Path

import numpy as np
import yaml
from yardstick import lu_seconds_default_threads  # tests/benchmarks/

from leishsim.analysis.convergence import richardson
from leishsim.analysis.phase_plane import contact_height, phase_samples, planar_rates
from leishsim.dynamics.velocity import free_space_swimming_speed, release_phase_states
from leishsim.swimmer.frames import planar_configuration
from leishsim.swimmer.measured import FLAGELLUM_WIDTH_UM, MeasuredCell
from leishsim.swimmer.mesh_rule import MeshRule, measured_promastigote
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote
from leishsim.video.population import PAPER_DISTRIBUTIONS, draw_population
from leishsim.video.synth import beat_parameters

CONFIG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config" / "config.yaml").read_text())
RULE = MeshRule.from_config(CONFIG["population_runs"]["mesh"], CONFIG["swimmer"])
FREE_SPACE_PHASES = 8
WALL_PHASES = 16
THETA = 0.35 * math.pi
GAP = 0.3


def tightest_admissible_cell():
    """The cell of the paper's population with the smallest bend radius the rule admits."""
    cells = [MeasuredCell(**beat_parameters(cell))
             for cell in draw_population(CONFIG["video"]["population"], CONFIG["video"]["seed"])]
    limit = RULE.min_bend_radius_per_flagellum_radius * FLAGELLUM_WIDTH_UM / 2.0
    return min((cell for cell in cells if cell.bend_radius_um >= limit), key=lambda cell: cell.bend_radius_um)


def limit_cell(wavelength_um=3.5):
    """The study's mean lengths and frequency, λ = 3.5 µm, A at the rule's least bend radius."""
    radius = RULE.min_bend_radius_per_flagellum_radius * FLAGELLUM_WIDTH_UM / 2.0
    means = {name: law.mean for name, law in PAPER_DISTRIBUTIONS.items()}
    return MeasuredCell(**{**means, "wavelength_um": wavelength_um,
                           "amplitude_um": wavelength_um ** 2 / (4.0 * math.pi ** 2 * radius)})


def near_wall_rates(swimmer, h):
    """(ḣ, θ̇) beat-averaged at (h, θ = 0.35π)."""
    x0, orientation = planar_configuration(h, THETA)
    return phase_samples(swimmer, x0, orientation, planar_rates, n_phases=WALL_PHASES).mean(axis=0)


def refined(swimmer, extra_points):
    """``swimmer`` with ``extra_points`` more points per ring and its bands in proportion, so that
    the elements keep their shape and shrink by P/(P + extra_points): (swimmer, scale)."""
    morphology = swimmer.morphology
    scale = Fraction(morphology.flagellum_points_per_band + extra_points, morphology.flagellum_points_per_band)
    return VirtualPromastigote(Morphology(**{**morphology.as_dict(),
                                             "flagellum_bands": math.ceil(morphology.flagellum_bands * scale),
                                             "flagellum_points_per_band": morphology.flagellum_points_per_band
                                             + extra_points}), swimmer.beat), scale


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cells", nargs="+", choices=("mean", "tightest", "limit"),
                        default=("mean", "tightest", "limit"))
    parser.add_argument("--extra-points", nargs="+", type=int, default=(0, 2, 4),
                        help="points per ring added to the rule's mesh, the bands refined in proportion; the "
                             "last three meshes are extrapolated")
    arguments = parser.parse_args()
    rule = replace(RULE, max_bands=10 ** 6)
    cells = {"mean": ("study's mean cell",
                      lambda: MeasuredCell(**{name: law.mean for name, law in PAPER_DISTRIBUTIONS.items()})),
             "tightest": ("population's tightest admitted", tightest_admissible_cell),
             "limit": (f"limit, {RULE.min_bend_radius_per_flagellum_radius:g} flagellum radii", limit_cell)}
    cells = {cells[key][0]: cells[key][1]() for key in arguments.cells}
    print(f"rule: bands of {RULE.band_length_per_bend_radius:g} ρ refined until U changes by at most "
          f"{RULE.swimming_speed_tolerance:.2%}, elements at most {RULE.max_element_aspect:g} times longer around "
          f"than along, ρ ≥ {RULE.min_bend_radius_per_flagellum_radius:g} flagellum radii; near the wall "
          f"θ = 0.35π, lowest point {GAP:g} above the wall; errors against the extrapolation of the last three "
          f"meshes", flush=True)
    print(f"{'cell':32s} {'ρ/r':>5s} {'scale':>5s} {'bands':>5s} {'P':>3s} {'U':>10s} {'error':>8s} "
          f"{'hdot':>10s} {'error':>8s} {'thetadot':>10s} {'error':>8s} {'s/solve':>8s} {'LU':>5s}", flush=True)
    for name, cell in cells.items():
        start = time.perf_counter()
        swimmer = measured_promastigote(cell, rule)
        print(f"{'':32s} the speed check: {rule.bands(cell)} -> {swimmer.morphology.flagellum_bands} bands, "
              f"{swimmer.morphology.flagellum_points_per_band} points per ring, "
              f"{time.perf_counter() - start:.0f} s", flush=True)
        h = contact_height(swimmer, THETA, n_phases=WALL_PHASES) + GAP
        unknowns = 3 * len(swimmer.mesh(0.0).vertices) + 6
        lu = lu_seconds_default_threads(unknowns)
        meshes, values, seconds = [], [], []
        for extra in arguments.extra_points:
            mesh, scale = refined(swimmer, extra)
            start = time.perf_counter()
            values.append((free_space_swimming_speed(mesh, FREE_SPACE_PHASES), *near_wall_rates(mesh, h)))
            seconds.append((time.perf_counter() - start) / (FREE_SPACE_PHASES + WALL_PHASES))
            release_phase_states()
            meshes.append((scale, mesh.morphology.flagellum_bands, mesh.morphology.flagellum_points_per_band))
        columns = np.array(values).T  # (U, ḣ, θ̇) × meshes
        estimates = [richardson(column[-3:], [float(scale) for scale, _, _ in meshes[-3:]]) for column in columns]
        for (scale, bands, points), row, time_per_solve in zip(meshes, values, seconds):
            cells_text = " ".join(f"{value:10.6f} {abs(value / limit - 1):8.3%}"
                                  for value, (_, limit) in zip(row, estimates))
            print(f"{name:32s} {cell.bend_radius_um / (FLAGELLUM_WIDTH_UM / 2):5.3f} {str(scale):>5s} {bands:5d} "
                  f"{points:3d} {cells_text} {time_per_solve:8.2f} {time_per_solve / lu:5.0f}", flush=True)
        print(f"{name:32s} extrapolated: " + ", ".join(f"{label} {limit:.6f} (order {order:.2f})" for label, (order, limit)
                                                    in zip(("U", "hdot", "thetadot"), estimates)), flush=True)
        print(f"{name:32s} h = {h:.4f}, LU of the rule mesh's {unknowns} unknowns {lu * 1e3:.1f} ms", flush=True)


if __name__ == "__main__":
    main()
