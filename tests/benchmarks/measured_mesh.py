"""Convergence of a measured cell's swimming speed with its flagellum mesh: the basis of the
mesh rule's defaults (leishsim.swimmer.mesh_rule.MeshRule).

For cells whose beat bends the flagellum tightly, the free-space swimming speed U (the
beat average over 8 phases of the axial velocity, 10 µm per 0.1 s) on the rule's mesh and
on meshes of 1.5, 2, 3 and 4 times as many bands; the error of each is against the finest.
(No Richardson estimate: below a few 1e-4 the fixed six points around the tube, not the
bands, set the error, and the differences stop shrinking regularly.) Cells:

- the study's mean cell (Fig. 4a; bend radius 0.254 µm, 1.7 flagellum radii);
- the rule's limit, bend radius 1.5 flagellum radii (λ 3.5 µm, A 1.38 µm);
- beyond it, 1.33 radii (A 1.55 µm), which the rule refuses.

The seconds per solve (one thread, as a job runs) are also given over the yardstick, a
dense LU of the rule mesh's system timed in the same run (``yardstick.py``).

Run: python tests/benchmarks/measured_mesh.py  (about 8 minutes on one core, 9 GB at the
finest mesh)
"""

import time

from yardstick import lu_seconds_default_threads, one_thread_like_a_job  # tests/benchmarks/

one_thread_like_a_job()

import numpy as np  # noqa: E402 (after the thread limit)

from leishsim.dynamics.velocity import instantaneous_velocity, release_phase_states  # noqa: E402
from leishsim.swimmer.measured import MeasuredCell  # noqa: E402
from leishsim.swimmer.mesh_rule import MeshRule, measured_promastigote  # noqa: E402
from leishsim.swimmer.morphology import Morphology  # noqa: E402
from leishsim.swimmer.promastigote import VirtualPromastigote  # noqa: E402

CELLS = {
    "study's mean cell": MeasuredCell(31.4, 4.21, 1.77, 14.9, 9.81),
    "bend radius 1.5 flagellum radii": MeasuredCell(31.4, 3.5, 1.3789, 14.9, 9.81),
    "bend radius 1.33 flagellum radii": MeasuredCell(31.4, 3.5, 1.5513, 14.9, 9.81),
}
REFINEMENTS = (1.0, 1.5, 2.0, 3.0, 4.0)
N_PHASES = 8


def swimming_speed(swimmer):
    """Beat-averaged axial velocity in free space, and the seconds per solve."""
    start = time.perf_counter()
    speeds = [instantaneous_velocity(swimmer, k * swimmer.period / N_PHASES, x0=np.zeros(3), orientation=np.eye(3),
                                     wall=False)[0][0] for k in range(N_PHASES)]
    release_phase_states()
    return float(np.mean(speeds)), (time.perf_counter() - start) / N_PHASES


def main():
    rule = MeshRule(min_bend_radius_per_flagellum_radius=1.0)  # measure beyond the limit too
    print(f"{'cell':34s} {'bands':>5s} {'band/ρ':>7s} {'U':>10s} {'error':>9s} {'s/solve':>8s} {'LU':>6s}", flush=True)
    for name, cell in CELLS.items():
        swimmer = measured_promastigote(cell, rule)
        bands = swimmer.morphology.flagellum_bands
        unknowns = 3 * len(swimmer.mesh(0.0).vertices) + 6
        lu = lu_seconds_default_threads(unknowns)
        print(f"{name:34s} yardstick: LU of {unknowns} unknowns {lu * 1e3:.1f} ms", flush=True)
        results = []
        for factor in REFINEMENTS:
            n = int(round(bands * factor))
            morphology = Morphology(**{**swimmer.morphology.as_dict(), "flagellum_bands": n})
            results.append((n, *swimming_speed(VirtualPromastigote(morphology, swimmer.beat))))
        finest = results[-1][1]
        for n, u, seconds in results:
            band = cell.flagellum_length_um / n / cell.bend_radius_um
            print(f"{name:34s} {n:5d} {band:7.3f} {u:10.6f} {abs(u / finest - 1):9.3%} {seconds:8.2f} "
                  f"{seconds / lu:6.0f}", flush=True)


if __name__ == "__main__":
    main()
