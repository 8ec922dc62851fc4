"""Benchmark: the phase states a run keeps, by count (48 states) or within
the memory budget ``leishsim.dynamics.velocity.PHASE_STATE_BYTES``.

A run at T/N meets N phases a beat (2N where the step halves near the wall); when it keeps
fewer states than that, it builds again (the free-space matrix and its LU) those that do not
fit, once a beat each (leishsim.dynamics.velocity.phase_state). From the paper's rolled tip-first start (puller, θ = 0.35π, h = 1.4,
ψ = 0.1π, g = 1e4; the step check's runs at T/40 and T/80), after one beat that builds the
states, it times three more beats with each way of keeping them (the count, the budget,
the count again), one thread as in a job, and prints the CPU seconds a beat (the wall
seconds beside them), the states kept and whether the trajectories are the same bit for bit.
Run: python tests/benchmarks/phase_states.py
"""

import time

from yardstick import one_thread_like_a_job  # tests/benchmarks/

one_thread_like_a_job()

import numba  # noqa: E402 (after the thread limit)

import leishsim.dynamics.velocity as velocity  # noqa: E402
from leishsim.analysis.run_spec import RunSpec  # noqa: E402
from leishsim.analysis.runs import run_swimmer, simulate_run  # noqa: E402
from leishsim.swimmer.morphology import Morphology  # noqa: E402

START = {"mode": "puller", "theta_over_pi": 0.35, "h": 1.4, "roll_over_pi": 0.1, "wall_force": 1e4}
BEAT = {"amplitude": 0.18, "wavelength": 1.3, "frequency": 2.8, "mode": "puller"}
COUNT_BEFORE = 48


def main():
    numba.set_num_threads(1)  # as in a long_time_run job
    budget = velocity.PHASE_STATE_BYTES
    for steps_per_beat in (80, 40):
        run = RunSpec.from_config({**START, "beats": 1.0, "steps_per_beat": steps_per_beat}, steps_per_beat=20)
        timed = RunSpec.from_config({**START, "beats": 3.0, "steps_per_beat": steps_per_beat}, steps_per_beat=20)
        cell = run_swimmer({"body_subdivisions": Morphology().body_subdivisions}, BEAT, run)
        state_bytes = velocity.phase_state(cell, 0.0).nbytes
        trajectories = []
        for label, kept_bytes in ((f"{COUNT_BEFORE} states", COUNT_BEFORE * state_bytes),
                                  (f"{budget / 2**30:g} GiB", budget),
                                  (f"{COUNT_BEFORE} states", COUNT_BEFORE * state_bytes)):
            velocity.PHASE_STATE_BYTES = kept_bytes
            velocity.release_phase_states()
            simulate_run(cell, run)  # the first beat builds the states
            cpu, wall = time.process_time(), time.perf_counter()
            trajectories.append(simulate_run(cell, timed))
            print(f"T/{steps_per_beat}, {label}: {(time.process_time() - cpu) / timed.beats:.2f} CPU-s a beat "
                  f"({(time.perf_counter() - wall) / timed.beats:.2f} s wall), "
                  f"{len(velocity._kept_states)} states of {state_bytes / 1e6:.1f} MB kept", flush=True)
        print(f"T/{steps_per_beat}: the trajectories are the same bit for bit: "
              f"{all(trajectory.equals(trajectories[0]) for trajectory in trajectories)}")
    velocity.PHASE_STATE_BYTES = budget


if __name__ == "__main__":
    main()
