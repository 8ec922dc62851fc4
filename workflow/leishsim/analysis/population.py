"""Each tracked cell's own boundary behaviour: the standard approach to the wall, its
outcome, and the population table.

Every cell of a sample (:mod:`leishsim.swimmer.measured` and
:mod:`leishsim.swimmer.mesh_rule` map its measured beat and shape to its own virtual
promastigote) makes the same approach (:class:`StandardApproach`):
a puller without a surface force, its axis at θ₀ from the direction into the wall and its
beat plane containing the wall normal (ψ = 0), started at the beat phase 0 with its lowest
surface point ``start_gap`` above the wall. The start is set by the gap, not by the
height of the flagellar base, because the cells differ in length: at the study's start
(θ₀ = 0.35π, h = 1.4) a straight 25 µm flagellum would reach to 3 µm from the wall, a 7 µm
one to 11 µm.
The run lasts at most ``beats`` beats and ends at contact; its outcome is that of
:func:`~leishsim.analysis.long_time.classify` (contact, deflected, undetermined; a run
without a force does not settle).

One row per cell (:func:`population_row`, columns :data:`POPULATION_COLUMNS`): the
measured parameters and their standard errors, the status ("simulated", or why not), the
mesh used, the outcome, the time to contact (s and beats), the angle θ/π at contact and
the point of contact (body or flagellum, distance from the tip in µm).
"""

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from leishsim.analysis.long_time import OUTCOMES, configuration_path, run_summary
from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.statistics import spearman_interval, wilson_interval
from leishsim.analysis.runs import simulate_run
from leishsim.dynamics.velocity import lab_mesh, minimum_gap
from leishsim.swimmer.frames import rolled_orientation
from leishsim.swimmer.measured import (LENGTH_UNIT_UM, PARAMETERS, TIME_UNIT_S, MeasuredCell, NotSimulated,
                                       standard_error_column)
from leishsim.swimmer.mesh_rule import measured_promastigote

#: columns of the population table, in order
POPULATION_COLUMNS = ("source", "cell", "status", *PARAMETERS, *(standard_error_column(p) for p in PARAMETERS),
                      "bend_radius_um", "flagellum_bands", "flagellum_points_per_band", "flagellum_base_gap_um",
                      "start_h", "outcome", "beats_simulated", "time_to_contact_s", "time_to_contact_beats", "contact_theta_over_pi",
                      "contact_part", "contact_distance_from_tip_um", "final_theta_over_pi", "final_h", "min_gap")
#: the outcome of a cell that was not simulated
NOT_SIMULATED = "not simulated"
#: a contact this close to the flagellar tip (µm, a few flagellum widths) is a tip-first contact;
#: the others are made by a crest of the beat, microns from the tip
TIP_CONTACT_UM = 1.0


@dataclass(frozen=True)
class StandardApproach:
    """The approach every cell makes (module docstring): θ₀/π, the start gap (10 µm), the
    longest run in beats and the largest step T/steps_per_beat."""

    theta_over_pi: float = 0.35
    start_gap: float = 0.5
    beats: float = 60.0
    steps_per_beat: int = 20

    def __post_init__(self):
        if not 0.0 < self.theta_over_pi < 0.5:
            raise ValueError(f"the approach's theta_over_pi must be in (0, 0.5), heading into the wall, "
                             f"got {self.theta_over_pi!r}")
        for name in ("start_gap", "beats"):
            if not getattr(self, name) > 0:
                raise ValueError(f"the approach's {name} must be positive, got {getattr(self, name)!r}")

    def as_dict(self):
        return asdict(self)

    def start_height(self, swimmer):
        """h of the flagellar base at which the swimmer's lowest surface point (vertices and
        edge midpoints, beat phase 0, ψ = 0) is ``start_gap`` above the wall."""
        orientation = rolled_orientation(math.pi * self.theta_over_pi, 0.0)
        return self.start_gap - minimum_gap(lab_mesh(swimmer, 0.0, np.zeros(3), orientation))

    def run_spec(self, swimmer):
        """The :class:`~leishsim.analysis.run_spec.RunSpec` of this approach for ``swimmer``."""
        return RunSpec(mode="puller", theta_over_pi=self.theta_over_pi, h=self.start_height(swimmer),
                       beats=self.beats, wall_force=0.0, steps_per_beat=self.steps_per_beat)


def measured_columns(row):
    """The measured parameters and their standard errors of a beat-table row (NaN where absent)."""
    names = (*PARAMETERS, *(standard_error_column(p) for p in PARAMETERS))
    return {name: float(row.get(name, math.nan)) for name in names}


def population_row(source, row, approach, rule, *, checkpoint=None):
    """Simulate one tracked cell: (trajectory table or None, its population row as a dict).

    ``row``: the cell's beat-table row (a mapping with cell, status and the measured
    columns); ``approach``: a :class:`StandardApproach`; ``rule``: the
    :class:`~leishsim.swimmer.mesh_rule.MeshRule`. A cell that did not track, or that the
    rule refuses, gives no trajectory and a row whose status says why.
    """
    result = {column: math.nan for column in POPULATION_COLUMNS}
    result.update(source=source, cell=str(row["cell"]), outcome=NOT_SIMULATED, contact_part="",
                  **measured_columns(row))
    if row["status"] != "analysed":
        result["status"] = f"not simulated: {row['status']}"
        return None, result
    try:
        cell = MeasuredCell.from_row(row)
        result["bend_radius_um"] = cell.bend_radius_um
        swimmer = measured_promastigote(cell, rule)
    except NotSimulated as reason:
        result["status"] = f"not simulated: {reason}"
        return None, result
    run = approach.run_spec(swimmer)
    trajectory = simulate_run(swimmer, run, checkpoint=checkpoint)
    summary = run_summary(swimmer, trajectory)
    duration = summary["duration"]
    contact = summary["outcome"] == "contact"
    result.update(
        status="simulated", flagellum_bands=swimmer.morphology.flagellum_bands,
        flagellum_points_per_band=swimmer.morphology.flagellum_points_per_band,
        flagellum_base_gap_um=swimmer.morphology.flagellum_base_gap * LENGTH_UNIT_UM, start_h=run.h,
        outcome=summary["outcome"], beats_simulated=duration * swimmer.beat.frequency,
        time_to_contact_s=duration * TIME_UNIT_S if contact else math.nan,
        time_to_contact_beats=duration * swimmer.beat.frequency if contact else math.nan,
        contact_theta_over_pi=float(configuration_path(trajectory)["theta"].iloc[-1] / math.pi) if contact
        else math.nan,
        contact_part=summary["contact_part"],
        contact_distance_from_tip_um=summary["contact_distance_from_tip"] * LENGTH_UNIT_UM,
        final_theta_over_pi=summary["final_theta_over_pi"], final_h=summary["final_h"], min_gap=summary["min_gap"])
    return trajectory, result


def population_table(rows):
    """The population table from :func:`population_row` rows, in :data:`POPULATION_COLUMNS`."""
    return pd.DataFrame(list(rows), columns=list(POPULATION_COLUMNS))


def outcome_counts(table):
    """{outcome: number of cells} over :data:`~leishsim.analysis.long_time.OUTCOMES` and
    "not simulated", every key present (0 where none)."""
    counts = table["outcome"].value_counts()
    return {outcome: int(counts.get(outcome, 0)) for outcome in (*OUTCOMES, NOT_SIMULATED)}


#: the reasons a cell is not simulated, as (summary key, the start of its status)
NOT_SIMULATED_REASONS = (("not_analysed", "not simulated: not analysed"),
                         ("bend_too_tight", "not simulated: the beat bends"),
                         ("flagellum_meets_body", "not simulated: the flagellum enters"),
                         ("mesh_too_large", "not simulated: the flagellum would need"),
                         ("bad_parameters", "not simulated: measured parameters"))


#: the measured parameters whose rank correlation with the contact is given, and the contact's
#: quantities they are ranked against (:func:`population_summary`)
CORRELATED_PARAMETERS = ("body_length_um", "amplitude_um", "wavelength_um")
CONTACT_QUANTITIES = ("contact_theta_over_pi", "time_to_contact_s")
#: the verdicts on the study's claim that larger bodies turn more toward the wall before contact
MORPHOLOGY_VERDICTS = ("agrees", "contradicts", "undecided")


def morphology_verdict(low, high):
    """The population's verdict on the study's single-cell claim (its Appendix C) that a larger
    body turns more toward the wall before contact, from the 95 % interval (low, high) of
    Spearman's ρ of body length against θ at contact: a turn toward the wall lowers θ, so
    "agrees" where the interval lies below 0, "contradicts" above, else (a NaN interval
    included) "undecided"."""
    if high < 0.0:
        return "agrees"
    if low > 0.0:
        return "contradicts"
    return "undecided"


def population_summary(table, *, confidence=0.95, seed=0):
    """Summary numbers of a population table: a frame of (quantity, value).

    Counts: cells, simulated, each outcome (:func:`outcome_counts`) and each reason of
    :data:`NOT_SIMULATED_REASONS` (``not_simulated_<key>``). Over the simulated cells, the
    fraction of each outcome (``<outcome>_fraction``) with its Wilson interval
    (``…_low``, ``…_high``; :func:`~leishsim.analysis.statistics.wilson_interval`). Over the
    cells that touch: the time to contact in s and beats, its median, quartiles (``…_q1``,
    ``…_q3``), least and largest; the median θ/π at contact; how many touch with the
    flagellum, and how many of those within :data:`TIP_CONTACT_UM` of its tip
    (``tip_contacts``; ``tip_contact_fraction`` of all contacts, with its interval); and
    Spearman's ρ of each of :data:`CORRELATED_PARAMETERS` against each of
    :data:`CONTACT_QUANTITIES` (``spearman_<parameter>_<quantity>``) with its bootstrap
    interval (:func:`~leishsim.analysis.statistics.spearman_interval`, the seed's
    resamples). Intervals at ``confidence``; NaN where the cells are too few. The row
    ``morphology_verdict`` has no value and the text of :func:`morphology_verdict` of body
    length against θ at contact (column ``text``, empty in the other rows).
    """
    simulated = table[table["status"] == "simulated"]
    touching = simulated[simulated["outcome"] == "contact"]
    values = {"cells": len(table), "simulated": len(simulated)}
    counts = outcome_counts(table)
    values.update({outcome.replace(" ", "_"): count for outcome, count in counts.items()})
    for key, start in NOT_SIMULATED_REASONS:
        values[f"not_simulated_{key}"] = int(table["status"].str.startswith(start).sum())
    for outcome in OUTCOMES:
        name = f"{outcome.replace(' ', '_')}_fraction"
        values[name] = counts[outcome] / len(simulated) if len(simulated) else np.nan
        values[f"{name}_low"], values[f"{name}_high"] = wilson_interval(counts[outcome], len(simulated), confidence)
    for column in ("time_to_contact_s", "time_to_contact_beats"):
        times = touching[column]
        values.update({f"median_{column}": times.median(), f"{column}_q1": times.quantile(0.25),
                       f"{column}_q3": times.quantile(0.75), f"least_{column}": times.min(),
                       f"largest_{column}": times.max()})
    values["median_contact_theta_over_pi"] = touching["contact_theta_over_pi"].median()
    flagellum = touching[touching["contact_part"] == "flagellum"]
    values["flagellum_contacts"] = len(flagellum)
    values["tip_contacts"] = int((flagellum["contact_distance_from_tip_um"] <= TIP_CONTACT_UM).sum())
    values["tip_contact_um"] = TIP_CONTACT_UM
    values["tip_contact_fraction"] = values["tip_contacts"] / len(touching) if len(touching) else np.nan
    values["tip_contact_fraction_low"], values["tip_contact_fraction_high"] = wilson_interval(
        values["tip_contacts"], len(touching), confidence)
    for parameter in CORRELATED_PARAMETERS:
        for quantity in CONTACT_QUANTITIES:
            name = f"spearman_{parameter}_{quantity}"
            values[name], values[f"{name}_low"], values[f"{name}_high"] = spearman_interval(
                touching[parameter], touching[quantity], confidence=confidence, seed=seed)
    claim = "spearman_body_length_um_contact_theta_over_pi"
    verdict = morphology_verdict(values[f"{claim}_low"], values[f"{claim}_high"])
    return pd.DataFrame({"quantity": [*values, "morphology_verdict"],
                         "value": [float(value) for value in values.values()] + [np.nan],
                         "text": [""] * len(values) + [verdict]})
