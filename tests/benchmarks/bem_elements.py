"""Benchmark: accuracy per cost of flat against curved (6-node quadratic) elements.

Both carry the same continuous linear density collocated at the vertices; they differ
only in the geometry between the vertices (chords or the exact surface). Errors against
Stokes (sphere rotation), Chwang & Wu (spheroid r = 3.14) and O'Neill / Goldman, Cox &
Brenner (sphere at h/a = 1.5431, parallel translation); time of one resistance solve.
Run: python tests/benchmarks/bem_elements.py
"""

import statistics
import time

import numpy as np

from leishsim.geometry import ellipsoid, icosphere
from leishsim.stokes import exact
from leishsim.stokes.solve import resistance_matrix


def errors_and_time(mesh_of, case):
    mesh, wall, centre, entry, reference = case
    mesh = mesh_of(mesh)
    times = []
    for _ in range(3):
        start = time.perf_counter()
        R = resistance_matrix(mesh, wall=wall, centre=centre)
        times.append(time.perf_counter() - start)
    return abs(R[entry] / reference - 1), statistics.median(times)


def cases(subdivisions):
    h = exact.SPHERE_NEAR_WALL[1, 0]
    spheroid = exact.prolate_spheroid_resistance(1.0, 1 / 3.14)
    return {
        "sphere rotation": (icosphere(subdivisions), False, (0, 0, 0), (3, 3), exact.sphere_resistance(1.0)[1]),
        "spheroid axial translation": (ellipsoid((1, 1 / 3.14, 1 / 3.14), subdivisions), False, (0, 0, 0),
                                       (0, 0), spheroid[0]),
        "spheroid transverse rotation": (ellipsoid((1, 1 / 3.14, 1 / 3.14), subdivisions), False, (0, 0, 0),
                                         (4, 4), spheroid[3]),
        "sphere h/a=1.5431 parallel": (icosphere(subdivisions, centre=(h, 0, 0)), True, (h, 0, 0), (1, 1),
                                       exact.sphere_wall_resistance(1.0, h)[1, 1]),
    }


def main():
    print(f"{'case':32s} {'elements':>8s} {'flat error':>11s} {'curved error':>13s} {'flat s':>8s} {'curved s':>9s}")
    for subdivisions in (1, 2, 3):
        for name, case in cases(subdivisions).items():
            flat_error, flat_time = errors_and_time(lambda m: m.flattened(), case)
            curved_error, curved_time = errors_and_time(lambda m: m, case)
            print(f"{name:32s} {20 * 4**subdivisions:8d} {flat_error:11.2e} {curved_error:13.2e} "
                  f"{flat_time:8.3f} {curved_time:9.3f}")


if __name__ == "__main__":
    np.set_printoptions(precision=3)
    main()
