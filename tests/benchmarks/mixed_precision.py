"""Benchmark: the near-contact study's large solves, double-precision LU against mixed precision.

The near-contact study (config/config.yaml, validation.near_contact) solves each phase that
nearly touches the wall once, on flagellum meshes up to 30 × 121, by a dense solve of the
mobility system (leishsim.stokes.solve.solve_dense). For the pusher at θ = π/2, 0.003 above
contact (the study's third configuration), at its phase nearest the wall, on each mesh given
(default: the study's two finest), this prints

- the assembly of the Blakelet operator and the solve, in seconds, for the double-precision
  LU (``solve_lu``) and for ``solve_dense`` (mixed precision from MIXED_PRECISION_SIZE
  unknowns), with the GMRES iterations the latter took;
- the largest difference of the swimmer's (U, Ω) between the two, over the largest of U (Ω);

against the LU yardstick (984 × 984, default threads) timed before and after. One thread,
as the study's jobs run. Run: python tests/benchmarks/mixed_precision.py [POINTS BANDS RINGS ...]
"""

import os
import sys
import time
from pathlib import Path

from yardstick import THREAD_VARIABLES, lu_seconds_default_threads  # tests/benchmarks/

for variable in THREAD_VARIABLES:  # one thread, as the study's jobs
    os.environ[variable] = "1"

import numpy as np  # noqa: E402 (after the thread count)
import yaml  # noqa: E402

import leishsim.stokes.solve as solve  # noqa: E402
from leishsim.analysis.near_contact import mesh_swimmer  # noqa: E402
from leishsim.analysis.phase_plane import contact_height, phase_times  # noqa: E402
from leishsim.dynamics.velocity import lab_mesh, minimum_gap  # noqa: E402
from leishsim.runtime import configure_threads  # noqa: E402
from leishsim.stokes.solve import SingleLayer, solve_mobility  # noqa: E402
from leishsim.swimmer.frames import rolled_orientation  # noqa: E402
from leishsim.swimmer.morphology import Morphology  # noqa: E402

CONFIG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config" / "config.yaml").read_text())
STUDY = CONFIG["validation"]["near_contact"]
CONFIGURATION = STUDY["configurations"][2]


class Counting(np.ndarray):
    """A matrix that counts its products with vectors in ``Counting.products``."""
    products = 0

    def __matmul__(self, other):
        Counting.products += 1
        return np.asarray(self) @ other


def counting_products():
    """Make solve.solve_preconditioned count its products with the matrix (its iterations, and
    the checks of the residual) in ``Counting.products``."""
    preconditioned = solve.solve_preconditioned
    solve.solve_preconditioned = lambda matrix, *args, **kwargs: preconditioned(matrix.view(Counting), *args, **kwargs)


def main(meshes):
    configure_threads(1)
    counting_products()
    lu = lu_seconds_default_threads(984)
    print(f"yardstick: scipy.linalg.lu_factor of 984 x 984, default threads: {1e3 * lu:.1f} ms")
    theta = np.pi * CONFIGURATION["theta_over_pi"]
    orientation = rolled_orientation(theta, 0.0)
    production = mesh_swimmer(Morphology(**CONFIG["swimmer"]), CONFIG["beat"], CONFIGURATION["mode"],
                              STUDY["flagellum_meshes"][0])
    n_phases = STUDY["n_phases"]
    x0 = np.array([contact_height(production, theta, n_phases=4 * n_phases) + CONFIGURATION["gap"], 0.0, 0.0])
    times = phase_times(production, n_phases)
    t = times[int(np.argmin([minimum_gap(lab_mesh(production, s, x0, orientation)) for s in times]))]
    for flagellum in meshes:
        swimmer = mesh_swimmer(Morphology(**CONFIG["swimmer"]), CONFIG["beat"], CONFIGURATION["mode"], flagellum)
        mesh = lab_mesh(swimmer, t, x0, orientation)
        start = time.perf_counter()
        layer = SingleLayer.assemble(mesh, wall=True)
        assembly = time.perf_counter() - start
        velocity = swimmer.surface_velocity(t) @ orientation.T
        results = {}
        for name, size in (("double-precision LU", 10**9), ("mixed precision", solve.MIXED_PRECISION_SIZE)):
            solve.MIXED_PRECISION_SIZE = size
            Counting.products = 0
            start = time.perf_counter()
            mobility = solve_mobility(mesh, wall=True, centre=x0, deformation_velocity=velocity, layer=layer)
            results[name] = (time.perf_counter() - start, mobility, Counting.products)
        unknowns = 3 * len(layer.nodes) + 6
        print(f"flagellum {flagellum[0]} x {flagellum[1]}, {unknowns} unknowns, gap {minimum_gap(mesh):.4f}: "
              f"assembly {assembly:.1f} s = {assembly / lu:.0f} LU")
        for name, (seconds, mobility, iterations) in results.items():
            print(f"  {name}: solve {seconds:.1f} s = {seconds / lu:.0f} LU, {iterations} GMRES products")
        reference, mixed = results["double-precision LU"][1], results["mixed precision"][1]
        for label, field in (("U", "velocity"), ("Omega", "angular_velocity")):
            exact = getattr(reference, field)
            difference = np.abs(getattr(mixed, field) - exact).max() / np.abs(exact).max()
            print(f"  {label}: mixed against double-precision LU {difference:.1e}")
    print(f"yardstick again: {1e3 * lu_seconds_default_threads(984):.1f} ms")


if __name__ == "__main__":
    arguments = [int(a) for a in sys.argv[1:]]
    main([arguments[k:k + 3] for k in range(0, len(arguments), 3)] or STUDY["flagellum_meshes"][-2:])
