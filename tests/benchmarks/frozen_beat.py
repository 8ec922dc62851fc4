"""Benchmark: the frozen-beat average (the phase planes' and the roll map's rates) against what a
trajectory does over one beat.

The phase planes of Walker et al. (2019), after Ramia et al. (1993), freeze the configuration
(h, θ, ψ) and average the instantaneous velocities over the beat's phases
(:mod:`leishsim.analysis.phase_plane`). A swimmer that moves does not keep its configuration
through the beat: it yaws to and fro as it beats, and the velocities it meets depend on the
configuration it is in. This script starts the paper's cell (the paper's mesh, no wall force) at
a few configurations, integrates one beat with Heun's method at T/64 and T/128
(:func:`leishsim.dynamics.integrate.simulate`, from the phase ``--start-phase``), and prints
the change per unit time of h (the flagellar base's height), θ and ψ over that beat, beside the
frozen-beat rates at the start configuration (16 phases). Free space gives the swimming speed
both ways: the distance swum over the beat against |Ū| of the frozen average.

Run: python tests/benchmarks/frozen_beat.py [--start-phase 0.0]
Units: lengths of 10 µm, time of 0.1 s, angles in radians.
"""

import argparse

from yardstick import one_thread_like_a_job  # tests/benchmarks/

one_thread_like_a_job()

import numpy as np  # noqa: E402

from leishsim.analysis.beat_plane import configuration_rates  # noqa: E402
from leishsim.analysis.phase_plane import phase_samples  # noqa: E402
from leishsim.dynamics import StepControl, instantaneous_velocity, simulate  # noqa: E402
from leishsim.swimmer.frames import rolled_orientation  # noqa: E402
from leishsim.swimmer.promastigote import VirtualPromastigote  # noqa: E402

CELL = VirtualPromastigote()
PHASES = 16
#: (h, θ/π, ψ/π) starts near the wall
STARTS = [(0.9, 0.45, 0.0), (0.9, 0.45, 0.1), (1.5, 0.45, 0.0), (1.0, 0.35, 0.0), (0.8, 0.5, 0.0)]


def one_beat(h, theta, roll, steps, start_phase, wall=True):
    """(Δx0 (3,), Δθ, Δψ) over one beat of the trajectory from (h, θ, ψ) at phase start_phase."""
    period = CELL.period
    trajectory = simulate(CELL, x0=(h, 0.0, 0.0), orientation=rolled_orientation(theta, roll), duration=period,
                          control=StepControl.fixed(period / steps), t0=start_phase * period, wall=wall)
    first, last = trajectory.iloc[0], trajectory.iloc[-1]
    moved = np.array([last[f"x0_{i}"] - first[f"x0_{i}"] for i in (1, 2, 3)])
    return moved, last["theta"] - first["theta"], last["roll"] - first["roll"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--start-phase", type=float, default=0.0, help="the trajectories' start, in beats")
    start_phase = parser.parse_args().start_phase
    period = CELL.period

    orientation = rolled_orientation(0.45 * np.pi, 0.0)
    times = np.arange(PHASES) * period / PHASES
    frozen = np.mean([instantaneous_velocity(CELL, t, x0=np.zeros(3), orientation=orientation, wall=False)[0]
                      for t in times], axis=0)
    print(f"free space: frozen-beat speed |Ū| = {np.linalg.norm(frozen):.5f}")
    for steps in (64, 128):
        moved, _, _ = one_beat(0.0, 0.45 * np.pi, 0.0, steps, start_phase, wall=False)
        print(f"  one beat at T/{steps}: distance / T = {np.linalg.norm(moved) / period:.5f}")

    print(f"\nnear the wall, per time unit (start phase {start_phase:g} of the beat):")
    print(f"{'h':>5} {'θ/π':>5} {'ψ/π':>5} | {'frozen ḣ':>9} {'θ̇':>9} {'ψ̇':>9} | "
          f"{'beat ḣ':>9} {'θ̇':>9} {'ψ̇':>9} (T/64) | {'ḣ':>9} {'θ̇':>9} {'ψ̇':>9} (T/128)")
    for h, theta_over_pi, roll_over_pi in STARTS:
        theta, roll = np.pi * theta_over_pi, np.pi * roll_over_pi
        rates = phase_samples(CELL, np.array([h, 0.0, 0.0]), rolled_orientation(theta, roll), configuration_rates,
                              n_phases=PHASES).mean(axis=0)
        beats = []
        for steps in (64, 128):
            moved, turned, rolled = one_beat(h, theta, roll, steps, start_phase)
            beats.append((moved[0] / period, turned / period, rolled / period))
        print(f"{h:5.2f} {theta_over_pi:5.2f} {roll_over_pi:5.2f} | " + " ".join(f"{r:9.5f}" for r in rates)
              + " | " + " ".join(f"{r:9.5f}" for r in beats[0]) + "        | "
              + " ".join(f"{r:9.5f}" for r in beats[1]), flush=True)


if __name__ == "__main__":
    main()
