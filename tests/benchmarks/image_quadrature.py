"""Benchmark: the wall image's quadrature, its accuracy against a converged one and its cost.

The wall image of the paper's cell (leishsim.stokes.assembly, kernel "wall_image") near the
wall, at configurations of the paper's runs: the gaps of the long-time runs and phase planes
(0.02-0.5) and 0.004 above contact, where the near-contact study looks. For each quadrature
setting below, at each configuration, it prints

- the error of the swimmer's instantaneous velocity U and angular velocity Ω (one thread, the
  paper's mesh) against the same solve with the converged quadrature ``CONVERGED``, as the
  largest component over the largest of U (or Ω); and
- the time of the image's assembly (median of 5, one thread), with their sum over the
  configurations as a multiple of the LU yardstick timed in the same run.

Settings: ``production`` (leishsim.stokes.assembly.DEFAULT_QUADRATURE), ``joint everywhere``
(the image on the Stokeslet's points within 10 sizes of x_c* and on the far rule beyond) and
the near-contact study's refined setting (config/config.yaml). ``CONVERGED`` is itself checked against a still finer setting at the
first configuration of each gap. Run: python tests/benchmarks/image_quadrature.py
"""

import time
from pathlib import Path

from yardstick import lu_seconds_default_threads, median_time, one_thread_like_a_job  # tests/benchmarks/

one_thread_like_a_job()

import numpy as np  # noqa: E402 (after the thread limit)
import yaml  # noqa: E402

from leishsim.analysis.run_spec import RunSpec  # noqa: E402
from leishsim.analysis.runs import run_swimmer  # noqa: E402
from leishsim.dynamics.velocity import instantaneous_solve, minimum_gap, phase_state, release_phase_states  # noqa: E402
from leishsim.stokes.assembly import single_layer_matrix  # noqa: E402
from leishsim.swimmer.frames import rolled_orientation  # noqa: E402

CONFIG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config" / "config.yaml").read_text())
SETTINGS = {
    "production": {},
    "joint everywhere": {"joint_factor": 10.0, "joint_ratio": 1.0, "image_far_factor": 10.0},
    "near-contact refined": CONFIG["validation"]["near_contact"]["refined_quadrature"],
}
CONVERGED = {"near_factor": 3.0, "max_depth": 10, "far_factor": 12.0, "joint_factor": 30.0,
             "image_far_factor": 30.0, "far_degree": 5, "duffy_points": 12}
FINER = {"near_factor": 4.0, "max_depth": 11, "far_factor": 16.0, "joint_factor": 40.0,
         "image_far_factor": 40.0, "far_degree": 5, "duffy_points": 16}
#: (mode, θ/π, ψ/π, h, phase in twentieths of the beat): starts and passages of the paper's runs
CONFIGURATIONS = [("pusher", 0.5, 0.0, 0.4, 0), ("pusher", 0.5, 0.0, 0.4, 5), ("pusher", 0.5, 0.0, 0.3, 0),
                  ("puller", 0.35, 0.1, 0.7, 3), ("puller", 0.5, 0.0, 0.25, 10), ("pusher", 0.55, 0.0, 0.8, 7),
                  ("puller", 0.5, 0.0, 0.2, 2), ("pusher", 0.48, 0.0, 0.3, 15)]
NEAR_CONTACT_GAP = 0.004
SIZE = 984  # the paper's cell: 3 × 326 vertices + 6


def rates(cell, t, x0, orientation, quadrature):
    solve = instantaneous_solve(cell, t, x0=x0, orientation=orientation, wall=True, quadrature=quadrature or None)
    return np.concatenate([solve.velocity, solve.angular_velocity])


def relative_errors(value, reference):
    return (np.abs(value[:3] - reference[:3]).max() / np.abs(reference[:3]).max(),
            np.abs(value[3:] - reference[3:]).max() / np.abs(reference[3:]).max())


def configurations(near_contact):
    """(label, cell, t, x0, orientation) of each configuration; near contact: lowered to the gap."""
    for mode, theta, roll, h, twentieths in CONFIGURATIONS:
        run = RunSpec.from_config({"mode": mode, "theta_over_pi": theta, "roll_over_pi": roll, "h": h, "beats": 1,
                                   "wall_force": 0.0, "steps_per_beat": 20})
        cell = run_swimmer(CONFIG["swimmer"], CONFIG["beat"], run)
        t, orientation = twentieths * cell.period / 20, rolled_orientation(run.theta, run.roll)
        gap = minimum_gap(phase_state(cell, t).mesh.transformed(orientation, np.array([h, 0.0, 0.0])))
        if near_contact:
            h, gap = h - gap + NEAR_CONTACT_GAP, NEAR_CONTACT_GAP
        yield f"{mode} θ/π {theta} ψ/π {roll} phase {twentieths}/20 gap {gap:.3f}", cell, t, np.array([h, 0.0, 0.0]), orientation


def main():
    lu = lu_seconds_default_threads(SIZE)
    print(f"yardstick: scipy.linalg.lu_factor of {SIZE} x {SIZE}, default threads: {1e3 * lu:.1f} ms")
    for near_contact in (False, True):
        print(f"\n{'0.004 above contact' if near_contact else 'the paper runs gaps'}:")
        worst = {name: np.zeros(2) for name in SETTINGS}
        seconds = dict.fromkeys(SETTINGS, 0.0)
        for index, (label, cell, t, x0, orientation) in enumerate(configurations(near_contact)):
            reference = rates(cell, t, x0, orientation, CONVERGED)
            if index == 0:
                check = relative_errors(reference, rates(cell, t, x0, orientation, FINER))
                print(f"  converged quadrature against a finer one: U {check[0]:.1e}, Ω {check[1]:.1e}")
            placed = phase_state(cell, t).mesh.transformed(orientation, x0)
            cells = []
            for name, quadrature in SETTINGS.items():
                errors = relative_errors(rates(cell, t, x0, orientation, quadrature), reference)
                worst[name] = np.maximum(worst[name], errors)
                took = median_time(lambda: single_layer_matrix(placed, kernel="wall_image", quadrature=quadrature
                                                               or None), repeats=5)
                seconds[name] += took
                cells.append(f"{name} {errors[0]:.1e} {errors[1]:.1e} {1e3 * took:.0f} ms")
            release_phase_states()
            print(f"  {label}: " + " | ".join(cells), flush=True)
        for name in SETTINGS:
            print(f"  {name}: worst error U {worst[name][0]:.1e}, Ω {worst[name][1]:.1e}; image assembly "
                  f"{seconds[name]:.3f} s in all = {seconds[name] / lu:.1f} LU")


if __name__ == "__main__":
    start = time.perf_counter()
    main()
    print(f"\n{time.perf_counter() - start:.0f} s")
