"""Benchmark: one beat of a long-time run, in the bulk and near the wall with the force.

The paper's cell and mesh (644 elements, 984 unknowns) and its step settings (at most
T/20, shrinking with the gap), as in a ``long_time_run`` job. Prints, for each run, the
seconds per beat, the instantaneous solves per beat and the cost in dense-LU equivalents:
the seconds per beat over the time of ``scipy.linalg.lu_factor`` of a matrix of the same
size, timed in the same run (default threads), the yardstick that makes figures from
machines of different speed comparable. The runs use one thread, Numba's and BLAS's, as
the workflow's long-time jobs do (``threads: 1``, so that two run side by side on two
cores). The first beat builds the swimmer's phase states (``leishsim.dynamics.velocity``),
later ones meet them again: give more beats to see the steady cost.
Run: python tests/benchmarks/trajectory.py [beats after the first, default 2]
"""

import sys
import time

from yardstick import lu_seconds_default_threads, one_thread_like_a_job  # tests/benchmarks/

one_thread_like_a_job()

import numba  # noqa: E402 (after the thread limit)

import leishsim.dynamics.integrate as integrate  # noqa: E402
import leishsim.dynamics.velocity as velocity  # noqa: E402
from leishsim.analysis.run_spec import RunSpec  # noqa: E402
from leishsim.analysis.runs import run_swimmer, simulate_run  # noqa: E402
from leishsim.swimmer.morphology import Morphology  # noqa: E402

RUNS = {
    "bulk (h = 2, θ = π/2, no force)": {"mode": "puller", "theta_over_pi": 0.5, "h": 2.0, "wall_force": 0.0},
    # the start of the paper's run puller_parallel
    "near the wall (h = 0.25, θ = π/2, g = 1e4)": {"mode": "puller", "theta_over_pi": 0.5, "h": 0.25,
                                                   "wall_force": 1e4},
}
STEPS_PER_BEAT = 20  # config/config.yaml, long_time.steps_per_beat


class CountedSolve:
    """The integrator's instantaneous solve, counting its calls."""

    def __init__(self, solve):
        self.solve, self.calls = solve, 0

    def __call__(self, *args, **kwargs):
        self.calls += 1
        return self.solve(*args, **kwargs)


def main(beats=2.0):
    morphology = Morphology()
    size = 3 * (len(morphology.body_mesh().vertices) + len(morphology.flagellum_mesh().vertices)) + 6
    swimmer = {"body_subdivisions": morphology.body_subdivisions}
    beat = {"amplitude": 0.18, "wavelength": 1.3, "frequency": 2.8, "mode": "puller"}
    counted = CountedSolve(integrate.instantaneous_solve)
    integrate.instantaneous_solve = counted
    # compile and warm up outside the timing
    warm_up = RunSpec.from_config({**RUNS["bulk (h = 2, θ = π/2, no force)"], "beats": 0.05},
                                  steps_per_beat=STEPS_PER_BEAT)
    simulate_run(run_swimmer(swimmer, beat, warm_up), warm_up)
    lu = lu_seconds_default_threads(size)
    print(f"yardstick: scipy.linalg.lu_factor of {size} x {size}, default threads: {1e3 * lu:.1f} ms")
    numba.set_num_threads(1)  # as in a long_time_run job
    for name, entry in RUNS.items():
        cell = run_swimmer(swimmer, beat, RunSpec.from_config({**entry, "beats": 1.0}, steps_per_beat=STEPS_PER_BEAT))
        velocity.release_phase_states()  # the first beat builds every phase state
        for label, beats_run in (("first beat", 1.0), (f"next {beats:g} beats", beats)):
            counted.calls = 0
            start = time.perf_counter()
            run = RunSpec.from_config({**entry, "beats": beats_run}, steps_per_beat=STEPS_PER_BEAT)
            trajectory = simulate_run(cell, run)
            seconds = (time.perf_counter() - start) / beats_run
            solves = counted.calls / beats_run
            print(f"{name}, {label}: {seconds:.2f} s per beat = {seconds / lu:.0f} LU equivalents, "
                  f"{solves:.0f} solves and {(len(trajectory) - 1) / beats_run:.0f} steps per beat, "
                  f"{seconds / solves / lu:.2f} LU equivalents per solve")


if __name__ == "__main__":
    main(*(float(argument) for argument in sys.argv[1:]))
