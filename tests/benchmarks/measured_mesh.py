"""Convergence of a measured cell's swimming with its flagellum mesh: the basis of the mesh
rule's defaults (leishsim.swimmer.mesh_rule.MeshRule, as config/config.yaml sets it).

For each cell, on the rule's mesh and on meshes of twice and four times as many bands:

- U, the free-space swimming speed: the beat average over 8 phases of the axial velocity
  (10 µm per 0.1 s);
- ḣ and θ̇ near the wall, beat-averaged over 16 phases
  (leishsim.analysis.phase_plane.beat_averaged_velocity) at θ = 0.35π with the cell's lowest
  point over the beat 0.3 (3 µm) above the wall. The gap, not the height of the flagellar
  base, is held: a base at h = 0.3 would put a long flagellum through the wall at this angle.

The error of each is against four times the bands (no Richardson estimate: below a few 1e-4
the fixed six points around the tube, not the bands, set the error, and the differences stop
shrinking regularly). Cells:

- the study's mean cell (Fig. 4a; bend radius 0.254 µm, 1.7 flagellum radii);
- the paper population's tightest cell that the rule admits (drawn as the workflow draws it,
  config video: seed, population);
- the rule's limit, the bend radius ``min_bend_radius_per_flagellum_radius`` flagellum radii
  (λ 3.5 µm, the study's mean lengths).

The seconds per solve (default threads) are given beside the yardstick, a dense LU of the
rule mesh's system timed in the same run (``yardstick.py``).

Run: python tests/benchmarks/measured_mesh.py  (about 35 minutes on 2 cores, 8 GB)
"""

import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import yaml
from yardstick import lu_seconds_default_threads  # tests/benchmarks/

from leishsim.analysis.phase_plane import beat_averaged_velocity, contact_height
from leishsim.dynamics.velocity import instantaneous_velocity, release_phase_states
from leishsim.swimmer.measured import FLAGELLUM_WIDTH_UM, MeasuredCell
from leishsim.swimmer.mesh_rule import MeshRule, measured_promastigote
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote
from leishsim.video.population import PAPER_DISTRIBUTIONS, draw_population
from leishsim.video.synth import beat_parameters

CONFIG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config" / "config.yaml").read_text())
RULE = MeshRule.from_config(CONFIG["population_runs"]["mesh"], CONFIG["swimmer"])
REFINEMENTS = (1, 2, 4)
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


def free_space_speed(swimmer):
    """Beat-averaged axial velocity in free space."""
    speeds = [instantaneous_velocity(swimmer, k * swimmer.period / FREE_SPACE_PHASES, x0=np.zeros(3),
                                     orientation=np.eye(3), wall=False)[0][0] for k in range(FREE_SPACE_PHASES)]
    return float(np.mean(speeds))


def near_wall_rates(swimmer, h):
    """(ḣ, θ̇) beat-averaged at (h, θ = 0.35π)."""
    return beat_averaged_velocity(swimmer, h, THETA, n_phases=WALL_PHASES)


def main():
    rule = replace(RULE, max_bands=10 ** 6)
    cells = {"study's mean cell": MeasuredCell(**{name: law.mean for name, law in PAPER_DISTRIBUTIONS.items()}),
             "population's tightest admitted": tightest_admissible_cell(),
             f"limit, {RULE.min_bend_radius_per_flagellum_radius:g} flagellum radii": limit_cell()}
    print(f"rule: bands of {RULE.band_length_per_bend_radius:g} ρ, ρ ≥ {RULE.min_bend_radius_per_flagellum_radius:g}"
          f" flagellum radii; near the wall θ = 0.35π, lowest point {GAP:g} above the wall", flush=True)
    print(f"{'cell':32s} {'ρ/r':>5s} {'bands':>5s} {'U':>10s} {'error':>8s} {'hdot':>10s} {'error':>8s} "
          f"{'thetadot':>10s} {'error':>8s} {'s/solve':>8s} {'LU':>5s}", flush=True)
    for name, cell in cells.items():
        swimmer = measured_promastigote(cell, rule)
        bands = swimmer.morphology.flagellum_bands
        h = contact_height(swimmer, THETA, n_phases=WALL_PHASES) + GAP
        lu = lu_seconds_default_threads(3 * len(swimmer.mesh(0.0).vertices) + 6)
        results = []
        for factor in REFINEMENTS:
            morphology = Morphology(**{**swimmer.morphology.as_dict(), "flagellum_bands": bands * factor})
            refined = VirtualPromastigote(morphology, swimmer.beat)
            start = time.perf_counter()
            speed = free_space_speed(refined)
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
