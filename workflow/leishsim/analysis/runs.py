"""Run specs of the long-time simulations and sweeps: the swimmer, the start, the simulation.

A run spec (config ``long_time: runs:`` and ``sweeps: <sweep>: run:``, schema
``$defs/run``) names the beat ``mode``, the start (θ/π, h, tilt/π) in the phase-plane
configuration of :mod:`leishsim.swimmer.frames`, the duration in ``beats``, the strength
``wall_force`` of the repulsive force (0: none) and optional body changes.
"""

import numpy as np

from leishsim.dynamics import StepControl, WallForce, simulate
from leishsim.swimmer import Morphology, VirtualPromastigote
from leishsim.swimmer.frames import tilted_orientation


def run_swimmer(swimmer, beat, run):
    """The swimmer of a run spec: the ``swimmer`` and ``beat`` config sections (dicts) with the
    run's ``mode`` and, where given, its ``body_length`` (at the swimmer's aspect ratio),
    ``aspect_ratio`` (body length / diameter, at its length) and ``body_volume_factor``."""
    cell = VirtualPromastigote.from_config(swimmer, {**beat, "mode": run["mode"]})
    morphology = cell.morphology
    if "body_length" in run:
        morphology = morphology.with_body_scaled(run["body_length"] / morphology.body_length)
    if "aspect_ratio" in run:
        morphology = Morphology(**{**morphology.as_dict(),
                                   "body_diameter": morphology.body_length / run["aspect_ratio"]})
    if "body_volume_factor" in run:
        morphology = morphology.with_body_scaled(run["body_volume_factor"] ** (1.0 / 3.0))
    return VirtualPromastigote(morphology, cell.beat)


def simulate_run(cell, run, *, steps_per_beat, checkpoint=None):
    """Simulate a run spec from (θ/π, h, tilt/π) for ``beats`` periods: a trajectory table.

    The step is at most T/steps_per_beat and shrinks with the gap (StepControl); a
    positive ``wall_force`` is the strength g of the repulsive force (range 0.02), zero
    means none, and the run then stops at contact. ``checkpoint``: a
    :class:`~leishsim.dynamics.checkpoint.Checkpoint` to resume from and save to.
    """
    x0 = np.array([run["h"], 0.0, 0.0])
    orientation = tilted_orientation(np.pi * run["theta_over_pi"], np.pi * run.get("tilt_over_pi", 0.0))
    max_step = cell.period / steps_per_beat
    control = StepControl(max_step=max_step, min_step=max_step / 1000.0)
    force = WallForce(run["wall_force"]) if run["wall_force"] > 0 else None
    return simulate(cell, x0=x0, orientation=orientation, duration=run["beats"] * cell.period,
                    control=control, wall=True, wall_force=force, checkpoint=checkpoint)


def swimmer_of(parameters):
    """The swimmer that produced a trajectory, from the parameters in its provenance
    (``swimmer``, ``beat`` and, for a run spec, ``run``)."""
    if "run" in parameters:
        return run_swimmer(parameters["swimmer"], parameters["beat"], parameters["run"])
    return VirtualPromastigote.from_config(parameters["swimmer"], parameters["beat"])


