"""Benchmark: one column of a beat-averaged phase plane at paper fidelity, as one job.

The puller plane of Fig. 6a (config/config.yaml, ``phase_planes: planes: puller``): 19
heights from 0.3 to 3.0 at θ = 0.45π, 16 phases each, the paper's cell and mesh (984
unknowns), as in a ``phase_plane_chunk`` job (one thread, Numba's and BLAS's). Prints
the seconds, the solves and the cost in dense-LU equivalents (the seconds over the time
of ``scipy.linalg.lu_factor`` of a matrix of the system's size, default threads, timed in
the same run). The 16 phase states are built once and met again at every height.
Run: python tests/benchmarks/phase_plane.py
"""

import time

from yardstick import lu_seconds_default_threads, one_thread_like_a_job  # tests/benchmarks/

one_thread_like_a_job()

import numba  # noqa: E402 (after the thread limit)
import numpy as np  # noqa: E402

import leishsim.analysis.phase_plane as phase_plane  # noqa: E402
from leishsim.swimmer.promastigote import VirtualPromastigote  # noqa: E402

HEIGHTS = np.linspace(0.3, 3.0, 19)
THETA = 0.45 * np.pi
N_PHASES = 16


def main():
    cell = VirtualPromastigote()
    size = 3 * len(cell.mesh(0.0).vertices) + 6
    phase_plane.phase_plane_chunk(cell, [2.0], THETA, n_phases=2, contact_gap=1e-3)  # compile outside the timing
    lu = lu_seconds_default_threads(size)
    print(f"yardstick: scipy.linalg.lu_factor of {size} x {size}, default threads: {1e3 * lu:.1f} ms")
    numba.set_num_threads(1)  # as in a phase_plane_chunk job
    start = time.perf_counter()
    column = phase_plane.phase_plane_chunk(cell, HEIGHTS, THETA, n_phases=N_PHASES, contact_gap=1e-3)
    seconds = time.perf_counter() - start
    solves = N_PHASES * int((~column["masked"]).sum())
    print(f"column θ = {THETA / np.pi:.2f}π, {len(HEIGHTS)} heights ({int(column['masked'].sum())} masked), "
          f"{N_PHASES} phases: {seconds:.1f} s = {seconds / lu:.0f} LU equivalents, {solves} solves, "
          f"{seconds / solves / lu:.2f} LU equivalents per solve")


if __name__ == "__main__":
    main()
