"""Convergence of a measured cell's swimming with its flagellum mesh: the basis of the mesh
rule's defaults (leishsim.swimmer.mesh_rule.MeshRule, as config/config.yaml sets it).

For each cell, on the rule's mesh (its bands refined by the rule's speed check) and on meshes
of twice and four times as many bands:

- U, the free-space swimming speed: the beat average over 8 phases of the axial velocity
  (10 µm per 0.1 s);
- ḣ and θ̇ near the wall, beat-averaged over 16 phases
  (leishsim.analysis.phase_plane.beat_averaged_velocity) at θ = 0.35π with the cell's lowest
  point over the beat 0.3 (3 µm) above the wall. The gap, not the height of the flagellar
  base, is held: a base at h = 0.3 would put a long flagellum through the wall at this angle.

The error of each is against the finest mesh, by default four times the bands (no Richardson
estimate: below a few 1e-4 the fixed six points around the tube, not the bands, set the
error, and the differences stop shrinking regularly). Cells:

- the study's mean cell (Fig. 4a; bend radius 0.254 µm, 1.7 flagellum radii);
- the paper population's tightest cell that the rule admits (drawn as the workflow draws it,
  config video: seed, population);
- the rule's limit, the bend radius ``min_bend_radius_per_flagellum_radius`` flagellum radii
  (λ 3.5 µm, the study's mean lengths).

The seconds per solve (default threads) are given beside the yardstick, a dense LU of the
rule mesh's system timed in the same run (``yardstick.py``).

Run: python tests/benchmarks/measured_mesh.py [--cells mean tightest limit] [--refinements 1 2 4]
(2026-12-23, on 2 cores shared with a workflow run: the limit cell 29 minutes, 6 GB. The
tightest admitted cell's check refines it to 269 bands, whose four times would take hours and
about 20 GB: ``--cells tightest --refinements 1 2`` measures it against twice, 18 minutes.)
"""

import argparse
import math
import time
from dataclasses import replace
from pathlib import Path

import yaml
from yardstick import lu_seconds_default_threads  # tests/benchmarks/

from leishsim.analysis.phase_plane import beat_averaged_velocity, contact_height
from leishsim.dynamics.velocity import free_space_swimming_speed, release_phase_states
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
    return beat_averaged_velocity(swimmer, h, THETA, n_phases=WALL_PHASES)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cells", nargs="+", choices=("mean", "tightest", "limit"),
                        default=("mean", "tightest", "limit"))
    parser.add_argument("--refinements", nargs="+", type=int, default=(1, 2, 4),
                        help="multiples of the rule's bands; errors are against the last")
    arguments = parser.parse_args()
    rule = replace(RULE, max_bands=10 ** 6)
    cells = {"mean": ("study's mean cell",
                      lambda: MeasuredCell(**{name: law.mean for name, law in PAPER_DISTRIBUTIONS.items()})),
             "tightest": ("population's tightest admitted", tightest_admissible_cell),
             "limit": (f"limit, {RULE.min_bend_radius_per_flagellum_radius:g} flagellum radii", limit_cell)}
    cells = {cells[key][0]: cells[key][1]() for key in arguments.cells}
    print(f"rule: bands of {RULE.band_length_per_bend_radius:g} ρ refined until U changes by at most "
          f"{RULE.swimming_speed_tolerance:.2%}, ρ ≥ {RULE.min_bend_radius_per_flagellum_radius:g}"
          f" flagellum radii; near the wall θ = 0.35π, lowest point {GAP:g} above the wall", flush=True)
    print(f"{'cell':32s} {'ρ/r':>5s} {'bands':>5s} {'U':>10s} {'error':>8s} {'hdot':>10s} {'error':>8s} "
          f"{'thetadot':>10s} {'error':>8s} {'s/solve':>8s} {'LU':>5s}", flush=True)
    for name, cell in cells.items():
        start = time.perf_counter()
        swimmer = measured_promastigote(cell, rule)
        bands = swimmer.morphology.flagellum_bands
        print(f"{'':32s} the speed check: {rule.bands(cell)} -> {bands} bands, {time.perf_counter() - start:.0f} s",
              flush=True)
        h = contact_height(swimmer, THETA, n_phases=WALL_PHASES) + GAP
        lu = lu_seconds_default_threads(3 * len(swimmer.mesh(0.0).vertices) + 6)
        results = []
        for factor in arguments.refinements:
            morphology = Morphology(**{**swimmer.morphology.as_dict(), "flagellum_bands": bands * factor})
            refined = VirtualPromastigote(morphology, swimmer.beat)
            start = time.perf_counter()
            speed = free_space_swimming_speed(refined, FREE_SPACE_PHASES)
            rates = near_wall_rates(refined, h)
            seconds = (time.perf_counter() - start) / (FREE_SPACE_PHASES + WALL_PHASES)
            release_phase_states()
            results.append((bands * factor, speed, *rates, seconds))
        finest = results[-1]
        for n, speed, hdot, thetadot, seconds in results:
            print(f"{name:32s} {cell.bend_radius_um / (FLAGELLUM_WIDTH_UM / 2):5.3f} {n:5d} "
                  f"{speed:10.6f} {abs(speed / finest[1] - 1):8.3%} {hdot:10.6f} {abs(hdot / finest[2] - 1):8.3%} "
                  f"{thetadot:10.6f} {abs(thetadot / finest[3] - 1):8.3%} {seconds:8.2f} {seconds / lu:5.0f}",
                  flush=True)
        print(f"{name:32s} h = {h:.4f}, LU of the rule mesh's {3 * len(swimmer.mesh(0.0).vertices) + 6} unknowns "
              f"{lu * 1e3:.1f} ms", flush=True)


if __name__ == "__main__":
    main()
