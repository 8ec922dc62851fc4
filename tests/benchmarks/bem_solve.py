"""Benchmark: one full boundary element solve of the study's cell near the wall.

The 644-element mesh (320-element body, 324-element flagellum) with x0 at x̂1 = 0.3 and
the cell axis parallel to the wall. Times the Numba assembly plus the mobility solve on 1
and 2 threads (median of repeats, after a warm-up), each also as a multiple of the time of
``scipy.linalg.lu_factor`` of a matrix of the system's size in the same run (default
threads: the yardstick that makes figures of machines of different speed comparable), the
NumPy reference assembly of the same discretisation, and the peak memory.
Run: python tests/benchmarks/bem_solve.py
"""

import resource
import time

import numba
import numpy as np
from yardstick import lu_seconds, median_time  # tests/benchmarks/, beside this script

from leishsim.geometry import merge
from leishsim.stokes import reference
from leishsim.stokes.assembly import single_layer_matrix
from leishsim.stokes.solve import SingleLayer, solve_mobility
from leishsim.swimmer.morphology import Morphology


def cell_near_wall():
    cell = Morphology()
    along_wall = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # cell x1 -> lab x2
    return merge(cell.body_mesh(), cell.flagellum_mesh()).transformed(along_wall, (0.3, 0.0, 0.0))


def full_solve(mesh):
    layer = SingleLayer.assemble(mesh, wall=True)
    return solve_mobility(mesh, wall=True, centre=(0.3, 0.0, 0.0), force=(1.0, 0.0, 0.0), layer=layer)


def main():
    mesh = cell_near_wall()
    print(f"mesh: {len(mesh.faces)} elements, {len(mesh.vertices)} vertices, "
          f"{3 * len(mesh.vertices) + 6} unknowns, lowest point x̂1 = {mesh.vertices[:, 0].min():.3f}")
    size = 3 * len(mesh.vertices) + 6
    lu = lu_seconds(size)
    print(f"yardstick: scipy.linalg.lu_factor of {size} x {size}, default threads: {1e3 * lu:.1f} ms")
    default_threads = numba.get_num_threads()
    fast = {}
    for threads in (1, 2):
        numba.set_num_threads(threads)
        assembly = median_time(lambda: single_layer_matrix(mesh, kernel="blakelet"))
        solve = median_time(lambda: full_solve(mesh))
        fast[threads] = assembly
        print(f"{threads} thread(s): assembly {assembly:.3f} s ({assembly / lu:.1f} LU), full solve (assembly + "
              f"moments + LU) {solve:.3f} s ({solve / lu:.1f} LU)")
    numba.set_num_threads(default_threads)
    start = time.perf_counter()
    slow = reference.single_layer_matrix(mesh, kernel="blakelet")
    numpy_time = time.perf_counter() - start
    difference = np.max(np.abs(single_layer_matrix(mesh, kernel="blakelet") - slow)) / np.max(np.abs(slow))
    print(f"NumPy reference assembly: {numpy_time:.1f} s, {numpy_time / fast[2]:.0f}x the 2-thread assembly, "
          f"{numpy_time / fast[1]:.0f}x the 1-thread assembly; max relative difference {difference:.1e}")
    print(f"peak resident memory: {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")


if __name__ == "__main__":
    main()
