"""Benchmark: one beat of a long-time run, in the bulk and near the wall with the force.

The paper's cell and mesh (644 elements, 984 unknowns) and its step settings (at most
T/20, shrinking with the gap), as in a ``long_time_run`` job. Prints, for each run, the
seconds per beat, the instantaneous solves per beat and the cost in dense-LU equivalents:
the seconds per beat over the time of ``scipy.linalg.lu_factor`` of a matrix of the same
size, timed in the same run (default threads), the yardstick that makes figures from
machines of different speed comparable. The runs use one thread, as the workflow's
long-time jobs do (``threads: 1``, so that two run side by side on two cores).
Run: python tests/benchmarks/trajectory.py [beats]
"""

import sys
import time

import numba
from yardstick import lu_seconds  # tests/benchmarks/, beside this script

import leishsim.dynamics.integrate as integrate
from leishsim.analysis.runs import run_swimmer, simulate_run
from leishsim.swimmer import Morphology

RUNS = {
    "bulk (h = 2, θ = π/2, no force)": {"mode": "puller", "theta_over_pi": 0.5, "h": 2.0, "wall_force": 0.0},
    "near the wall (h = 0.4, θ = π/2, g = 1e4)": {"mode": "puller", "theta_over_pi": 0.5, "h": 0.4,
                                                  "wall_force": 1e4},
}
STEPS_PER_BEAT = 20  # config/config.yaml, long_time.steps_per_beat


class CountedVelocity:
    """The integrator's instantaneous velocity, counting its calls (the solves)."""

    def __init__(self, velocity):
        self.velocity, self.calls = velocity, 0

    def __call__(self, *args, **kwargs):
        self.calls += 1
        return self.velocity(*args, **kwargs)


def main(beats=1.0):
    morphology = Morphology()
    size = 3 * (len(morphology.body_mesh().vertices) + len(morphology.flagellum_mesh().vertices)) + 6
    swimmer = {"body_subdivisions": morphology.body_subdivisions}
    beat = {"amplitude": 0.18, "wavelength": 1.3, "frequency": 2.8, "mode": "puller"}
    counted = CountedVelocity(integrate.instantaneous_velocity)
    integrate.instantaneous_velocity = counted
    # compile and warm up outside the timing
    simulate_run(run_swimmer(swimmer, beat, RUNS["bulk (h = 2, θ = π/2, no force)"] | {"beats": 0.05}),
                 {**RUNS["bulk (h = 2, θ = π/2, no force)"], "beats": 0.05}, steps_per_beat=STEPS_PER_BEAT)
    lu = lu_seconds(size)
    print(f"yardstick: scipy.linalg.lu_factor of {size} x {size}: {1e3 * lu:.1f} ms")
    numba.set_num_threads(1)  # as in a long_time_run job
    for name, run in RUNS.items():
        run = {**run, "beats": beats}
        cell = run_swimmer(swimmer, beat, run)
        counted.calls = 0
        start = time.perf_counter()
        trajectory = simulate_run(cell, run, steps_per_beat=STEPS_PER_BEAT)
        seconds = (time.perf_counter() - start) / beats
        print(f"{name}: {seconds:.2f} s per beat = {seconds / lu:.0f} LU equivalents, "
              f"{counted.calls / beats:.0f} solves and {(len(trajectory) - 1) / beats:.0f} steps per beat, "
              f"{seconds / (counted.calls / beats) / lu:.1f} LU equivalents per solve")


if __name__ == "__main__":
    main(*(float(argument) for argument in sys.argv[1:]))
