"""From a measured cell to its own virtual promastigote: units, the mesh rule and its refusals."""

import math

import numpy as np
import pytest

from leishsim.swimmer.beat import Beat
from leishsim.swimmer.measured import MeasuredCell, NotSimulated, standard_error_column
from leishsim.swimmer.mesh_rule import MeshRule, body_clearance, measured_promastigote
from leishsim.swimmer.promastigote import VirtualPromastigote
from leishsim.video.population import PAPER_DISTRIBUTIONS

#: the study's simulated cell in the video's units: 28 Hz, λ 13 µm, A 1.8 µm, flagellum 13 µm, body 11 µm
STUDY_CELL = MeasuredCell(frequency_hz=28.0, wavelength_um=13.0, amplitude_um=1.8, flagellum_length_um=13.0,
                          body_length_um=11.0)

#: the mean cell of the study's Fig. 4a (N = 126 tracked cells)
STUDY_MEAN_CELL = MeasuredCell(**{name: distribution.mean for name, distribution in PAPER_DISTRIBUTIONS.items()})


def test_the_study_cell_measured_in_micrometres_is_the_papers_virtual_promastigote():
    # its bend radius (2.4 µm) asks for fewer bands than the study's 25 and its base clears the body
    assert measured_promastigote(STUDY_CELL) == VirtualPromastigote()


def test_the_bend_radius_is_the_inverse_of_the_largest_curvature_of_the_beat():
    cell = STUDY_MEAN_CELL
    beat = Beat(cell.amplitude_um, cell.wavelength_um, 1.0)
    xi, phase = np.meshgrid(np.linspace(0.0, cell.wavelength_um, 2001), np.linspace(0.0, 2 * np.pi, 9))
    largest = np.max(np.abs(beat.curvature(xi, phase)))
    assert cell.bend_radius_um == pytest.approx(1.0 / largest, rel=1e-6)


def test_standard_errors_are_carried_into_the_simulation_units():
    row = {"frequency_hz": 31.0, "wavelength_um": 4.0, "amplitude_um": 1.5, "flagellum_length_um": 15.0,
           "body_length_um": 10.0, "frequency_se_hz": 0.2, "wavelength_se_um": 0.05, "amplitude_se_um": 0.03}
    cell = MeasuredCell.from_row(row)
    simulated = cell.simulation_parameters()
    assert simulated["frequency"] == pytest.approx((3.1, 0.02))
    assert simulated["wavelength"] == pytest.approx((0.4, 0.005))
    assert simulated["amplitude"] == pytest.approx((0.15, 0.003))
    assert simulated["body_length"][0] == pytest.approx(1.0) and math.isnan(simulated["body_length"][1])
    assert standard_error_column("flagellum_length_um") == "flagellum_length_se_um"
    assert cell.beat() == Beat(amplitude=0.15, wavelength=0.4, frequency=3.1, mode="puller")


def test_a_bad_measurement_is_refused_by_name():
    with pytest.raises(NotSimulated, match=r"amplitude_um = nan"):
        MeasuredCell(31.0, 4.0, float("nan"), 15.0, 10.0)
    with pytest.raises(NotSimulated, match=r"body_length_um = -1"):
        MeasuredCell(31.0, 4.0, 1.5, 15.0, -1.0)


def test_the_bands_keep_a_fixed_fraction_of_the_tightest_bend():
    rule = MeshRule()
    cell = STUDY_MEAN_CELL  # bend radius 0.254 µm, flagellum 14.9 µm
    assert rule.bands(cell) == math.ceil(14.9 / (0.75 * cell.bend_radius_um))
    swimmer = measured_promastigote(cell, rule)
    assert swimmer.morphology.flagellum_bands == rule.bands(cell)
    assert swimmer.morphology.flagellum_length == pytest.approx(1.49)
    assert swimmer.beat.frequency == pytest.approx(3.14) and swimmer.beat.wavelength == pytest.approx(0.421)


def test_a_steep_base_gets_the_smallest_base_gap_that_clears_the_body():
    # the study's mean beat leaves the base at up to 69° from the axis: at the study's base gap
    # of 0.1 µm its tube enters the body's anterior pole
    rule = MeshRule()
    swimmer = measured_promastigote(STUDY_MEAN_CELL, rule)
    gap = swimmer.morphology.flagellum_base_gap
    assert gap > rule.base_gaps[0]
    phases = 2 * np.pi * np.arange(rule.clearance_phases) / rule.clearance_phases
    assert body_clearance(swimmer, phases) > 1.0
    closer = VirtualPromastigote(swimmer.morphology.__class__(**{**swimmer.morphology.as_dict(),
                                                                 "flagellum_base_gap": gap - 0.01}), swimmer.beat)
    assert body_clearance(closer, phases) <= 1.0


def test_cells_outside_the_validated_range_are_refused_with_the_reason():
    tight = MeasuredCell(31.0, 2.6, 3.0, 15.0, 10.0)  # bend radius 0.057 µm, under the tube's 0.15
    with pytest.raises(NotSimulated, match=r"bends the flagellum to a radius of 0.0571 µm, below 1.2 × its radius "
                                           r"\(0.15 µm\): the flagellum would fold through itself"):
        measured_promastigote(tight)
    nearly = MeasuredCell(31.0, 3.5, 2.2, 15.0, 10.0)  # 0.141 µm: folds
    unvalidated = MeasuredCell(31.0, 3.5, 2.0, 15.0, 10.0)  # 0.155 µm, 1.03 radii
    with pytest.raises(NotSimulated, match=r"radius of 0.141 µm, .*: the flagellum would fold through itself"):
        measured_promastigote(nearly)
    with pytest.raises(NotSimulated, match=r"radius of 0.155 µm, below 1.2 × .*: the least the mesh is validated for"):
        measured_promastigote(unvalidated)
    with pytest.raises(NotSimulated, match=r"would need \d+ mesh bands .* more than max_bands = 30"):
        measured_promastigote(STUDY_MEAN_CELL, MeshRule(max_bands=30))
    with pytest.raises(NotSimulated, match=r"enters the body over a beat for every base gap up to 0.1 µm"):
        measured_promastigote(STUDY_MEAN_CELL, MeshRule(base_gaps=(0.0, 0.01)))
