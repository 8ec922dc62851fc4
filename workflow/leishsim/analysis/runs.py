"""The swimmer and the simulation of a run spec (:class:`~leishsim.analysis.run_spec.RunSpec`)."""

import numpy as np

from leishsim.analysis.run_spec import RunSpec, run_identity
from leishsim.dynamics import StepControl, WallForce, simulate
from leishsim.dynamics.integrate import trajectory_prefix
from leishsim.swimmer.frames import rolled_orientation
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote


def run_swimmer(swimmer, beat, run):
    """The swimmer of a :class:`~leishsim.analysis.run_spec.RunSpec`: the ``swimmer`` and ``beat`` config sections (dicts)
    with the run's ``mode`` and, where set, its ``body_length`` (at the swimmer's aspect
    ratio), ``aspect_ratio`` (body length / diameter, at its length) and
    ``body_volume_factor``, in that order."""
    cell = VirtualPromastigote.from_config(swimmer, {**beat, "mode": run.mode})
    morphology = cell.morphology
    if run.body_length is not None:
        morphology = morphology.with_body_scaled(run.body_length / morphology.body_length)
    if run.aspect_ratio is not None:
        diameter = morphology.body_length / run.aspect_ratio
        morphology = Morphology(**{**morphology.as_dict(), "body_diameter": diameter})
    if run.body_volume_factor is not None:
        morphology = morphology.with_body_scaled(run.body_volume_factor ** (1.0 / 3.0))
    return VirtualPromastigote(morphology, cell.beat)


def simulate_run(cell, run, *, checkpoint=None, approach=None):
    """Simulate a :class:`~leishsim.analysis.run_spec.RunSpec` from (θ, h, ψ) at t0 = start_phase · T for ``beats``
    periods: a trajectory table (:func:`~leishsim.dynamics.integrate.simulate`).

    The step is at most T/steps_per_beat and shrinks with the gap (StepControl); a
    positive ``wall_force`` is the strength g of the repulsive force (range 0.02), zero
    means none, and the run then stops at contact. ``checkpoint``: a
    :class:`~leishsim.dynamics.checkpoint.Checkpoint` to resume from and save to.
    ``approach``: the table of :func:`simulate_shared_approach` for this run's group, checked
    against the run by :func:`approach_problem`; the run goes on from it where the checkpoint
    holds nothing, row for row the run from its start.
    """
    return _simulate_spec(cell, run, checkpoint=checkpoint, resume_from=approach)


def _simulate_spec(cell, run, **options):
    """:func:`~leishsim.dynamics.integrate.simulate` of the run spec's start, duration, step and force."""
    return simulate(cell, x0=np.array([run.h, 0.0, 0.0]), orientation=rolled_orientation(run.theta, run.roll),
                    duration=run.beats * cell.period, t0=run.start_phase * cell.period, control=_control(cell, run),
                    wall=True, wall_force=repulsive_force(run), **options)


def repulsive_force(run):
    """The run's :class:`~leishsim.dynamics.wall_force.WallForce`, or None for ``wall_force`` 0."""
    return WallForce(run.wall_force) if run.wall_force > 0 else None


def approach_stop_gap(members):
    """The gap at which the shared approach of the run specs ``members`` stops: the largest
    reach of their wall forces (:attr:`~leishsim.dynamics.wall_force.WallForce.reach`)."""
    return max(repulsive_force(run).reach for run in members if run.wall_force > 0)


def simulate_shared_approach(cell, approach, stop_gap, *, checkpoint=None):
    """The shared approach of a group of runs that differ in their wall force alone
    (:func:`~leishsim.analysis.run_spec.shared_approach_groups`): the run spec ``approach``
    (no force) until a step would evaluate the swimmer below ``stop_gap``, its table with
    the start velocities a run resumes from (:func:`~leishsim.dynamics.integrate.simulate`)."""
    if approach.wall_force != 0:
        raise ValueError(f"a shared approach is simulated without the force, got wall_force = {approach.wall_force:g}")
    return _simulate_spec(cell, approach, checkpoint=checkpoint, stop_gap=stop_gap, keep_start_velocities=True)


def approach_problem(parameters, swimmer, beat, run):
    """Why the shared approach of provenance ``parameters`` (``swimmer``, ``beat``, ``run``:
    its spec, ``stop_gap``) is not the start of ``run`` of the ``swimmer`` and ``beat``
    config sections, or None: another swimmer or beat, a spec that differs in more than the
    force and the beats, a force or a stop gap below the run's force's reach."""
    approach = RunSpec.from_config(parameters["run"])
    if parameters["swimmer"] != swimmer or parameters["beat"] != beat:
        return "it is of another swimmer or beat"
    if run_identity(approach, swimmer, ignoring=("beats", "wall_force")) != run_identity(
            run, swimmer, ignoring=("beats", "wall_force")):
        return f"its run {approach.as_config()} differs from this one in more than wall_force and beats"
    if approach.wall_force != 0:
        return f"it was simulated with wall_force = {approach.wall_force:g}"
    if run.wall_force > 0 and not parameters["stop_gap"] >= repulsive_force(run).reach:
        return (f"it stops at a gap of {parameters['stop_gap']:g}, below the reach {repulsive_force(run).reach:g} "
                "of this run's force")
    return None


def run_prefix(trajectory, cell, run):
    """The trajectory of ``run`` cut from the trajectory of a longer run of which it is the
    first part (:func:`~leishsim.analysis.run_spec.prefix_sources`), row for row what
    :func:`simulate_run` gives (:func:`~leishsim.dynamics.integrate.trajectory_prefix`)."""
    return trajectory_prefix(trajectory, duration=run.beats * cell.period, control=_control(cell, run),
                             t0=run.start_phase * cell.period, period=cell.period)


def _control(cell, run):
    """The step control of a run: steps of at most T/steps_per_beat, and down to a thousandth of it."""
    max_step = cell.period / run.steps_per_beat
    return StepControl(max_step=max_step, min_step=max_step / 1000.0)


def swimmer_of(parameters):
    """The swimmer that produced a trajectory, from the parameters in its provenance
    (``swimmer``, ``beat`` and, for a run, ``run``: :meth:`RunSpec.as_config`)."""
    if "run" in parameters:
        return run_swimmer(parameters["swimmer"], parameters["beat"], RunSpec.from_config(parameters["run"]))
    return VirtualPromastigote.from_config(parameters["swimmer"], parameters["beat"])


#: phases of the first beat at which a run's start is checked against the wall
START_CHECK_PHASES = 16


def start_clearance(cell, run, phases=START_CHECK_PHASES):
    """The start of ``run`` (a :class:`~leishsim.analysis.run_spec.RunSpec` of swimmer
    ``cell``) against the wall, the configuration held: (gap at t0 = start_phase · T, the
    lowest gap at ``phases`` equally spaced times of the first beat from t0, the beat
    fraction after t0 at which it falls). Gaps from the exact surfaces
    (:meth:`~leishsim.swimmer.promastigote.VirtualPromastigote.lowest_points`), in 10 µm;
    cheap enough to check every run when the workflow reads the config."""
    fractions = np.arange(phases) / phases
    gaps = run.h + cell.lowest_points((run.start_phase + fractions) * cell.period,
                                      rolled_orientation(run.theta, run.roll))
    lowest = int(np.argmin(gaps))
    return float(gaps[0]), float(gaps[lowest]), float(fractions[lowest])


def start_problem(cell, run):
    """Why the start of ``run`` is refused, as (problem, what is allowed), or None: the cell
    meets the wall at its start, or, held there, within its first beat when no wall force
    acts, so that the run would stop at contact before it had beaten once
    (:func:`start_clearance`)."""
    at_start, lowest, fraction = start_clearance(cell, run)
    if at_start <= 0.0:
        return (f"the cell's surface reaches {-at_start:.3g} into the wall at the start (10 µm)",
                f"h above {run.h - at_start:.3g} at this angle, roll and start phase")
    if lowest <= 0.0 and run.wall_force == 0:
        return (f"held at its start, the cell's beat reaches {-lowest:.3g} into the wall {fraction:g} of a beat "
                "later (10 µm): without a wall force the run would stop at contact within its first beat",
                f"h above {run.h - lowest:.3g} at this angle and roll, or a wall_force > 0")
    return None
