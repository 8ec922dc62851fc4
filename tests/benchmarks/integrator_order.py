"""Benchmark: solves per beat against accuracy, Heun's method and higher-order Runge–Kutta.

Whether a higher-order integrator reaches Heun's accuracy at T/20 (the paper's step) with
fewer solves per beat, each solve being a near-wall boundary element solve. From the start
of a paper run (the paper's cell and mesh, the wall force g = 1e4), for a few beats at fixed
steps on the phase grid, it integrates

- with Heun's method (:func:`leishsim.dynamics.integrate.simulate`, 2 solves a step) at
  T/20, T/40, T/80 and T/160;
- with the Runge–Kutta–Munthe-Kaas methods (Munthe-Kaas 1998, BIT 38, 92; Hairer, Lubich &
  Wanner 2006, *Geometric Numerical Integration*, §IV.8.2) of Kutta's third-order and the
  classical fourth-order tableau, at T/10, T/8 and T/5: the position by the tableau, the
  orientation by Q = exp([u]×) Q₀ with u = Δt Σ b_i k_i, k_i = dexp⁻¹_{u_i}(Ω_i) truncated
  after its [u, [u, Ω]]/12 term (exact to the methods' order); stages at t + Δt/2 lie on the
  grid of T/(2N), so the phase states are met again as in a run;

and prints each end state's distance from the Richardson extrapolation of Heun at T/80 and
T/160 (position x0 in units of 10 µm, θ and ψ over π), with the solves each beat costs.
Run: python tests/benchmarks/integrator_order.py START [beats, default 2]
with START one of the names below.
"""

import sys
import time

from yardstick import one_thread_like_a_job  # tests/benchmarks/

one_thread_like_a_job()

import numba  # noqa: E402 (after the thread limit)
import numpy as np  # noqa: E402

from leishsim.analysis.run_spec import RunSpec  # noqa: E402
from leishsim.analysis.runs import run_swimmer  # noqa: E402
from leishsim.dynamics.integrate import StepControl, simulate, trajectory_state  # noqa: E402
from leishsim.dynamics.rotations import nearest_rotation, rotation_from_vector  # noqa: E402
from leishsim.dynamics.velocity import instantaneous_solve  # noqa: E402
from leishsim.dynamics.wall_force import WallForce  # noqa: E402
from leishsim.swimmer.frames import axis_angle, roll_angle, rolled_orientation  # noqa: E402
from leishsim.swimmer.morphology import Morphology  # noqa: E402

#: starts of the paper's runs (config/config.yaml, long_time.runs), all with g = 1e4; the
#: rolled tip-first start is the alignment run's, lowered from h = 1.4 so that the tip meets
#: the wall within two beats
STARTS = {
    "puller_parallel": {"mode": "puller", "theta_over_pi": 0.5, "h": 0.25},
    "pusher_parallel": {"mode": "pusher", "theta_over_pi": 0.5, "h": 0.4},
    "pusher_arriving": {"mode": "pusher", "theta_over_pi": 0.55, "h": 0.8},
    "tip_first_rolled": {"mode": "puller", "theta_over_pi": 0.35, "h": 0.7, "roll_over_pi": 0.1},
}
#: Butcher tableaus (a, b, c) of the explicit Runge–Kutta methods
TABLEAUS = {
    "RKMK3": ([[], [0.5], [-1.0, 2.0]], [1 / 6, 2 / 3, 1 / 6], [0.0, 0.5, 1.0]),
    "RKMK4": ([[], [0.5], [0.0, 0.5], [0.0, 0.0, 1.0]], [1 / 6, 1 / 3, 1 / 3, 1 / 6], [0.0, 0.5, 0.5, 1.0]),
}


def dexp_inverse(u, omega):
    """dexp⁻¹_u(Ω) of so(3) ≅ R³ to second order in u: Ω − u × Ω / 2 + u × (u × Ω) / 12."""
    return omega - 0.5 * np.cross(u, omega) + np.cross(u, np.cross(u, omega)) / 12.0


def munthe_kaas(cell, x, orientation, *, steps_per_beat, beats, wall_force, tableau):
    """End (x, Q) and solves of fixed steps T/steps_per_beat of the Runge–Kutta–Munthe-Kaas method."""
    a, b, c = TABLEAUS[tableau]
    grid = 2 * steps_per_beat  # stage times are whole multiples of T/grid
    dt = cell.period / steps_per_beat
    solves = 0
    for step in range(round(beats * steps_per_beat)):
        velocities, rotations = [], []
        for i in range(len(b)):
            shift = dt * sum((a[i][j] * velocities[j] for j in range(i)), np.zeros(3))
            turn = dt * sum((a[i][j] * rotations[j] for j in range(i)), np.zeros(3))
            phase = (2 * step + round(2 * c[i])) % grid
            stage = instantaneous_solve(cell, phase * cell.period / grid, x0=x + shift,
                                        orientation=rotation_from_vector(turn) @ orientation, wall=True,
                                        wall_force=wall_force)
            solves += 1
            velocities.append(stage.velocity)
            rotations.append(dexp_inverse(turn, stage.angular_velocity))
        x = x + dt * sum(bi * k for bi, k in zip(b, velocities))
        orientation = nearest_rotation(rotation_from_vector(dt * sum(bi * k for bi, k in zip(b, rotations)))
                                       @ orientation)
    return x, orientation, solves


def heun(cell, x, orientation, *, steps_per_beat, beats, wall_force):
    """End (x, Q) and solves of the package's Heun steps, fixed at T/steps_per_beat."""
    trajectory = simulate(cell, x0=x, orientation=orientation, duration=beats * cell.period,
                          control=StepControl.fixed(cell.period / steps_per_beat), wall=True, wall_force=wall_force)
    _, x_end, orientation_end = trajectory_state(trajectory.iloc[-1])
    return x_end, orientation_end, 2 * (len(trajectory) - 1)


def end_state(x, orientation):
    """x0_1, x0_2, x0_3, θ/π, ψ/π."""
    return np.array([*x, axis_angle(orientation) / np.pi, roll_angle(orientation) / np.pi])


def main(start, beats=2.0):
    numba.set_num_threads(1)  # as in a long_time_run job
    entry = STARTS[start]
    beat = {"amplitude": 0.18, "wavelength": 1.3, "frequency": 2.8, "mode": entry["mode"]}
    run = RunSpec.from_config({**entry, "beats": beats, "wall_force": 1e4}, steps_per_beat=20)
    cell = run_swimmer({"body_subdivisions": Morphology().body_subdivisions}, beat, run)
    x0, orientation = np.array([run.h, 0.0, 0.0]), rolled_orientation(run.theta, run.roll)
    common = {"beats": beats, "wall_force": WallForce(run.wall_force)}
    methods = {f"Heun T/{n}": (heun, {"steps_per_beat": n}) for n in (160, 80, 40, 20)}
    methods.update({f"{tableau} T/{n}": (munthe_kaas, {"steps_per_beat": n, "tableau": tableau})
                    for tableau in TABLEAUS for n in (10, 8, 5)})
    ends = {}
    print(f"{start}, {beats:g} beats from (θ, h, ψ) = ({run.theta / np.pi:g}π, {run.h:g}, {run.roll / np.pi:g}π)")
    print("method        solves/beat  s/beat   |error|: x0_1      x0_2      x0_3      θ/π       ψ/π")
    for name, (method, settings) in methods.items():
        begin = time.perf_counter()
        x, Q, solves = method(cell, x0, orientation, **settings, **common)
        ends[name] = (end_state(x, Q), solves / beats, (time.perf_counter() - begin) / beats)
    reference = (4 * ends["Heun T/160"][0] - ends["Heun T/80"][0]) / 3
    for name, (state, solves, seconds) in ends.items():
        errors = "  ".join(f"{value:.2e}" for value in np.abs(state - reference))
        print(f"{name:13s} {solves:8.0f}  {seconds:7.2f}            {errors}")


if __name__ == "__main__":
    main(sys.argv[1], *(float(argument) for argument in sys.argv[2:]))
