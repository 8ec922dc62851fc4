"""Time stepping of a swimmer's position and orientation: Heun's method, adaptive near the wall.

Heun's predictor–corrector (Smith et al. 2009; Walker et al. 2019, §2.5), with the
orientation Q (columns: cell axes in the lab frame) advanced by the exponential map:

    x_p = x + Δt U(t, x, Q),                    Q_p = exp(Δt [Ω(t, x, Q)]×) Q,
    x⁺ = x + Δt/2 [U(t, x, Q) + U(t + Δt, x_p, Q_p)],
    Q⁺ = exp(Δt/2 [Ω(t, x, Q) + Ω(t + Δt, x_p, Q_p)]×) Q,

second order in Δt; Q⁺ is projected onto SO(3) so it stays a proper rotation to round-off.
The solve at (t + Δt, x⁺, Q⁺) that starts the next step is of the predictor's time and
O(Δt²) from its state, so its GMRES starts from the predictor's solution
(:func:`~leishsim.dynamics.velocity.instantaneous_solve`, ``guess``): the same solution to
the solver's tolerance, in fewer iterations.

Why each step assembles the wall image twice, though it is most of a near-wall solve and
the two solves at a time level are O(Δt²) apart: solving the second with the first's image
(O(Δt³) per step, the order of Heun's own error) left the error of the end state at T/20
(against T/160, the quick mesh, 6 to 10 beats, 2026-12-19) up to 2.6 times Heun's in θ and
1.8 times in the gap, an image halfway between the predictor and its extrapolated correction
(errors cancelling to O(Δt⁴)) up to 5.7 times in θ with the wall force, and an
Adams–Bashforth predictor with the trapezoidal corrector (PECE, error constant 1/12, the
image shared likewise) 3.6 times Heun's in position in the bulk and 11 times in θ with the
force. On this problem, where the velocity depends on the state mostly through the fast
rotation of the cell, Heun's error is the smaller one.

Why not a higher-order method with fewer solves a beat: the Runge–Kutta–Munthe-Kaas methods
of order 3 and 4 (Munthe-Kaas 1998, BIT 38, 92) at T/10, T/8 and T/5, against Heun at T/20,
over two beats from four of the paper's starts with the force (tests/benchmarks/integrator_order.py,
2026-12-22; errors against Heun at T/80 and T/160 extrapolated). The fourth-order method at
T/8 (32 solves a beat against Heun's 40) is 3 to 9 times more accurate for the pushers
coming down to the wall and about as accurate for the rolled tip-first start, but 8 times
less accurate in the height of the base for the puller held against the wall (5.6e-4 against 7.2e-5);
even at T/10, Heun's cost, it is 3 times less accurate there, and at T/5 (20 solves) 5 to 45
times less accurate in that height at every start. The third-order method at T/10 (30 solves) is
less accurate than Heun in the height, θ or the lateral position at every start. No method
reached Heun's accuracy at every start with fewer solves.

Step size (:class:`StepControl`): near the wall the velocities change over a distance
comparable with the gap d between the swimmer's lowest point and the wall, so the step
shrinks with it: Δt is the largest Δt_max/2^k not above clip(Δt_max · d / d_ref, Δt_min,
Δt_max). Steps that halve one another keep every state on a grid of times, counted
exactly in whole ticks of Δt_max/2^K; where Δt_max divides the beat period the grid
repeats every period, and the swimmer's own part of each solve (its mesh, surface
velocity and free-space operator: :func:`leishsim.dynamics.velocity.phase_state`) is
built once per phase and met again every beat. Without a wall force, a trial state
whose gap falls below ``contact_gap`` is refused and the step halved, down to Δt_min;
if that too is refused, the run ends with status "contact" at the last accepted
state, before any surface point can cross the wall. With the force, a trial state
through the wall is refused and the step halved until one is accepted (at most ten
halvings below Δt_min).

A long run logs its progress every few seconds (:class:`leishsim.progress.Progress`) and,
given a :class:`~leishsim.dynamics.checkpoint.Checkpoint`, saves its table every few beats
and resumes from the saved state, row for row the uninterrupted trajectory.

Runs that differ only in their wall force share their approach: the force is exactly zero
while every surface node lies at or above its reach (:attr:`WallForce.reach
<leishsim.dynamics.wall_force.WallForce.reach>`), so until a step first evaluates the
swimmer below it, the runs with the force and the run without take the same steps, to the
bit. A run without the force given ``stop_gap`` ends there (status "stopped"), its table
keeps the start velocities (``keep_start_velocities``), and each run of the group goes on
from it (``resume_from``) as from its own checkpoint.
"""

import logging
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from leishsim.dynamics.rotations import nearest_rotation, rotation_from_vector
from leishsim.dynamics.velocity import instantaneous_solve, lab_mesh, minimum_gap
from leishsim.progress import Progress
from leishsim.swimmer.frames import axis_angle, roll_angle

log = logging.getLogger(__name__)


#: halvings of a refused step allowed below the smallest step, with the wall force
FORCE_HALVINGS = 10


@dataclass(frozen=True)
class StepControl:
    """Step-size rule: Δt = the largest max_step/2^k not above
    clip(max_step · gap / reference_gap, min_step, max_step), k ≤ :attr:`finest_level`.

    Times in units of 0.1 s (the beat period is 1/f = 0.357); gaps in units of 10 µm.
    """

    max_step: float
    min_step: float
    reference_gap: float = 0.1
    contact_gap: float = 1e-3

    def __post_init__(self):
        if not 0 < self.min_step <= self.max_step:
            raise ValueError(f"StepControl needs 0 < min_step ≤ max_step, got {self.min_step}, {self.max_step}")
        if not self.reference_gap > 0 or not self.contact_gap >= 0:
            raise ValueError("StepControl needs reference_gap > 0 and contact_gap ≥ 0")

    @classmethod
    def fixed(cls, step):
        return cls(max_step=step, min_step=step)

    @property
    def finest_level(self):
        """The k of the smallest step, max_step/2^k ≤ min_step."""
        return math.ceil(math.log2(self.max_step / self.min_step) - 1e-12)

    def level(self, gap):
        """The k of the step Δt = max_step/2^k for the gap (see the class docstring)."""
        wanted = float(np.clip(self.max_step * gap / self.reference_gap, self.min_step, self.max_step))
        return min(max(math.ceil(math.log2(self.max_step / wanted) - 1e-12), 0), self.finest_level)


class _Clock:
    """Time counted exactly, t = t0 + ticks · tick, tick = max_step/2^K (K: the finest step
    of the control and its halvings); ``beat_time`` folds t into the first period when
    max_step divides the period, so that a phase met again is the same float."""

    def __init__(self, control, t0, period):
        self.levels = control.finest_level + FORCE_HALVINGS
        self.t0, self.tick = float(t0), control.max_step / 2 ** self.levels
        per_period = period / control.max_step
        whole = round(per_period)
        self.period_ticks = whole * 2 ** self.levels if whole >= 1 and abs(per_period - whole) <= 1e-9 * whole else None

    def time(self, ticks):
        return self.t0 + ticks * self.tick

    def beat_time(self, ticks):
        return self.time(ticks if self.period_ticks is None else ticks % self.period_ticks)

    def ticks(self, t):
        return round((t - self.t0) / self.tick)

    def step_ticks(self, level):
        return 2 ** (self.levels - level)


#: the lab-frame (U, Ω) of each row's first solve, kept in a checkpoint's rows (the next steps
#: are made from them) and dropped from the trajectory table
VELOCITY_COLUMNS = ("start_U_1", "start_U_2", "start_U_3", "start_W_1", "start_W_2", "start_W_3")


def _row(swimmer, t, x0, orientation, gap, step, status):
    """A table row, its start velocity to be filled by the step that starts from it."""
    row = {"t": t, "x0_1": x0[0], "x0_2": x0[1], "x0_3": x0[2]}
    for i in range(3):
        for j in range(3):
            row[f"q_{i + 1}{j + 1}"] = orientation[i, j]
    row.update(theta=float(axis_angle(orientation)), roll=float(roll_angle(orientation)), min_gap=gap, step=step,
               beat_phase=swimmer.beat_phase(t), status=status)
    row.update(dict.fromkeys(VELOCITY_COLUMNS, np.nan))
    return row


def _start_velocity(row):
    values = np.array([row[name] for name in VELOCITY_COLUMNS])
    return values[:3], values[3:]


def simulate(swimmer, *, x0, orientation, duration, control, wall=True, wall_force=None, t0=0.0,
             quadrature=None, checkpoint=None, resume_from=None, stop_gap=None, keep_start_velocities=False):
    """Integrate the swimmer from (x0, orientation) at t0 for ``duration``: a trajectory table.

    Columns: t, x0_1..x0_3, q_11..q_33 (the rotation Q row by row), theta and roll (the
    axis angle θ and the roll ψ of :mod:`leishsim.swimmer.frames`, radians), min_gap (lowest
    x̂1 of the surface; +inf without a wall), step (the Δt that led to the row), beat_phase
    (fraction of the cycle) and status ("running", and on the last row "completed",
    "contact" or "stopped"). The run ends on the clock's tick nearest t0 + duration (within
    max_step/2^(K+1), K = finest_level + FORCE_HALVINGS). With a ``checkpoint`` whose
    saved table belongs to these parameters, the run goes on from its last row; the table
    is saved every ``checkpoint.every`` time units.
    The caller removes the checkpoint once the table is safely written.

    ``resume_from``: where the checkpoint holds nothing, a table of ``keep_start_velocities``
    whose rows this run's would be (a shared approach, module docstring; the caller
    vouches for it): the run goes on from its last row at or before the run's end.
    ``stop_gap``: the run ends (status "stopped") at the last accepted state from which its
    next step would evaluate the swimmer (predictor or corrector) with a gap below it.
    ``keep_start_velocities``: keep the columns :data:`VELOCITY_COLUMNS` (NaN on a last row
    that no step started from), which a run resuming from the table needs.
    """
    x = np.asarray(x0, dtype=float).copy()
    Q = nearest_rotation(np.asarray(orientation, dtype=float))
    clock = _Clock(control, t0, swimmer.period)
    ticks, end = 0, clock.ticks(float(t0) + float(duration))

    # the swimmer's shape and surface velocity depend on the phase alone: asked for at the
    # time folded into the first period, a phase met again is the same float
    def gap_of(at, position, rotation):
        return minimum_gap(lab_mesh(swimmer, clock.beat_time(at), position, rotation)) if wall else np.inf

    def solve(at, position, rotation, guess=None):
        return instantaneous_solve(swimmer, clock.beat_time(at), x0=position, orientation=rotation, wall=wall,
                                   wall_force=wall_force, quadrature=quadrature, guess=guess)

    def admissible(gap):
        if stop_gap is not None and gap < stop_gap:
            raise _BelowStopGap
        return gap > (control.contact_gap if wall_force is None else 0.0)

    def predict(start_ticks, steps, position, rotation, U, W):
        """(Δt, the predictor's solve) of the step of ``steps`` ticks from ``start_ticks`` at
        (position, rotation) with start velocity (U, Ω), or None if the predictor's state is
        inadmissible; _BelowStopGap if it is below ``stop_gap``."""
        at = start_ticks + steps
        dt = clock.time(at) - clock.time(start_ticks)
        x_p, Q_p = position + dt * U, rotation_from_vector(dt * W) @ rotation
        if not admissible(gap_of(at, x_p, Q_p)):
            return None
        return dt, solve(at, x_p, Q_p)

    def heun_step(steps, start):
        """(state, gap, predictor's solve) ``steps`` ticks on from the ``start`` solve, or
        None if the predictor or the corrector is inadmissible."""
        U, W = start.velocity, start.angular_velocity
        prediction = predict(ticks, steps, x, Q, U, W)
        if prediction is None:
            return None
        dt, predicted = prediction
        x_new = x + 0.5 * dt * (U + predicted.velocity)
        Q_new = nearest_rotation(rotation_from_vector(0.5 * dt * (W + predicted.angular_velocity)) @ Q)
        new_gap = gap_of(ticks + steps, x_new, Q_new)
        return ((x_new, Q_new), new_gap, predicted) if admissible(new_gap) else None

    saved = checkpoint.load() if checkpoint is not None else None
    source = None if saved is None else f"checkpoint {checkpoint.path}"
    if saved is None and resume_from is not None:
        ending = [clock.ticks(t) <= end for t in resume_from["t"]]
        saved, source = resume_from[ending].reset_index(drop=True).assign(status="running"), "the table given"
    predicted = None  # the last step's predictor solve: the same time, nearly the same state
    if saved is None:
        gap = gap_of(ticks, x, Q)
        rows = [_row(swimmer, clock.time(ticks), x, Q, gap, 0.0, "running")]
    else:
        rows = saved.to_dict("records")
        t, x, Q = trajectory_state(rows[-1])
        ticks, gap = clock.ticks(t), rows[-1]["min_gap"]
        if len(rows) > 1:  # the last step's predictor solve, as the uninterrupted run had it
            t_before, x_before, Q_before = trajectory_state(rows[-2])
            ticks_before = clock.ticks(t_before)
            _, predicted = predict(ticks_before, ticks - ticks_before, x_before, Q_before, *_start_velocity(rows[-2]))
        log.info("resumed from %s at t = %.6g (%d steps done)", source, t, len(rows) - 1)

    def next_save(time):
        """The first multiple of ``checkpoint.every`` after ``time``, counted from t0."""
        if checkpoint is None:
            return math.inf
        return t0 + (math.floor((time - t0) / checkpoint.every) + 1) * checkpoint.every

    save_at = next_save(clock.time(ticks))
    progress = Progress("trajectory", duration, unit="time units")
    # a refused step is halved: with the force until it is accepted (the force must stop
    # the swimmer), without it down to min_step, so that contact is declared close to it
    finest = clock.levels if wall_force is not None else control.finest_level
    status = "completed"
    while ticks < end and status == "completed":
        # GMRES starts from the predictor's solution at this time, O(Δt²) away
        start = solve(ticks, x, Q, guess=None if predicted is None else predicted.mobility)
        rows[-1].update(zip(VELOCITY_COLUMNS, [*start.velocity, *start.angular_velocity]))
        level = control.level(gap)
        # a step starts on its own grid and ends by the end of the run
        while ticks % clock.step_ticks(level) or ticks + clock.step_ticks(level) > end:
            level += 1
        try:
            state = heun_step(clock.step_ticks(level), start)
            while state is None and level < finest:
                level += 1
                state = heun_step(clock.step_ticks(level), start)
        except _BelowStopGap:
            status = "stopped"
            break
        if state is None and wall_force is not None:
            raise RuntimeError(f"step size underflow at t = {clock.time(ticks):g}: "
                               "the wall force does not stop the swimmer")
        if state is None:
            status = "contact"
        else:
            dt = clock.time(ticks + clock.step_ticks(level)) - clock.time(ticks)
            ticks += clock.step_ticks(level)
            (x, Q), gap, predicted = state
            t = clock.time(ticks)
            rows.append(_row(swimmer, t, x, Q, gap, dt, "running"))
            progress.update(t - t0, steps=len(rows) - 1, gap=gap, step=dt)
            if t >= save_at:
                checkpoint.save(rows)
                save_at = next_save(t)
    rows[-1]["status"] = status
    progress.finish(clock.time(ticks) - t0, steps=len(rows) - 1, gap=gap, status=status)
    table = pd.DataFrame(rows)
    return table if keep_start_velocities else table.drop(columns=list(VELOCITY_COLUMNS))


class _BelowStopGap(Exception):
    """A step of :func:`simulate` would evaluate the swimmer below its ``stop_gap``."""


def trajectory_prefix(trajectory, *, duration, control, t0, period):
    """The rows of a trajectory of :func:`simulate` that a run of the same start and step
    control for the shorter ``duration`` would have: those up to t0 + duration, the last
    one "completed", or all of them if the trajectory ended in contact before.

    Exact, row for row, when the end is on the grid of the largest step (a whole number of
    Δt_max): every step starts on its own grid, so it lands on that end rather than passing
    it, and no step before depends on where the run ends. A ValueError otherwise, and for a
    trajectory that completed before the end.
    """
    clock = _Clock(control, t0, period)
    end = clock.ticks(float(t0) + float(duration))
    if end % clock.step_ticks(0):
        raise ValueError(f"a run of duration {duration:g} does not end on the grid of the largest step "
                         f"{control.max_step:g}, so it is not the first part of a longer run")
    ticks = np.array([clock.ticks(t) for t in trajectory["t"]])
    prefix = trajectory[ticks <= end].reset_index(drop=True)
    if ticks[len(prefix) - 1] == end:
        prefix.loc[len(prefix) - 1, "status"] = "completed"
    elif trajectory["status"].iloc[-1] != "contact":
        raise ValueError(f"the trajectory ends at t = {trajectory['t'].iloc[-1]:g} ({trajectory['status'].iloc[-1]}), "
                         f"before t = {clock.time(end):g}")
    return prefix


def trajectory_state(row):
    """(t, x0 (3,), Q (3, 3)) of one row of a trajectory table."""
    x0 = np.array([row["x0_1"], row["x0_2"], row["x0_3"]])
    Q = np.array([[row[f"q_{i + 1}{j + 1}"] for j in range(3)] for i in range(3)])
    return float(row["t"]), x0, Q
