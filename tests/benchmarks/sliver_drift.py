"""Why the mesh rule refines the rings with the bands: a tube bent tightly, meshed with more
and more bands at a fixed number of points around, turns its elements into slivers, and its
resistance then drifts instead of converging (leishsim.swimmer.mesh_rule, max_element_aspect).

The tube is one sine wave (λ 3.5 µm, flagellum radius 0.15 µm) bent at its crests to
``--bend`` flagellum radii, in free space; for each mesh it prints the element aspect (the
spacing 2πr/P around a ring over the band length), the diagonal of the rigid resistance about
the wave's middle, and the largest change of it from the mesh before.
Run: python tests/benchmarks/sliver_drift.py [--bend 1.1]
"""

import argparse
import math
import time

import numpy as np

from leishsim.geometry import capped_tube
from leishsim.stokes.solve import resistance_matrix

RADIUS, WAVELENGTH = 0.015, 0.35
#: (bands, points per ring): the bands doubled at six points, then twelve points
MESHES = ((70, 6), (139, 6), (277, 6), (553, 6), (139, 12), (277, 12))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bend", type=float, default=1.1, help="bend radius at the crests, in tube radii")
    bend = parser.parse_args().bend
    k = 2.0 * math.pi / WAVELENGTH
    x = np.linspace(0.0, WAVELENGTH, 801)
    centreline = np.column_stack([x, np.sin(k * x) / (bend * RADIUS * k * k), np.zeros_like(x)])
    length = float(np.sum(np.linalg.norm(np.diff(centreline, axis=0), axis=1)))
    before = {}
    for bands, points in MESHES:
        start = time.perf_counter()
        tube = capped_tube(centreline, RADIUS, n_bands=bands, points_per_band=points, cap_rings=1)
        diagonal = np.diag(resistance_matrix(tube, wall=False, centre=(WAVELENGTH / 2, 0.0, 0.0)))
        aspect = (2.0 * math.pi * RADIUS / points) / ((length - 2.0 * RADIUS) / (bands - 1))
        change = np.max(np.abs(diagonal / before[points] - 1)) if points in before else math.nan
        before[points] = diagonal
        print(f"{bands:4d} bands x {points:2d} points, aspect {aspect:5.2f}: R11..R66 "
              + " ".join(f"{value:.6f}" for value in diagonal)
              + f", largest change {change:.1e} ({time.perf_counter() - start:.1f} s)", flush=True)


if __name__ == "__main__":
    main()
