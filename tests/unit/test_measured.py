"""From a measured cell to its own virtual promastigote: units, the mesh rule and its refusals."""

import math
from dataclasses import replace

import numpy as np
import pytest

from leishsim.swimmer.beat import Beat
from leishsim.swimmer.measured import MeasuredCell, NotSimulated, standard_error_column
from leishsim.dynamics.velocity import free_space_swimming_speed
from leishsim.swimmer.mesh_rule import BAND_REFINEMENT, MeshRule, body_clearance, measured_promastigote
from leishsim.swimmer.promastigote import VirtualPromastigote
from leishsim.video.population import PAPER_DISTRIBUTIONS

#: the study's simulated cell in the video's units: 28 Hz, λ 13 µm, A 1.8 µm, flagellum 13 µm, body 11 µm
STUDY_CELL = MeasuredCell(frequency_hz=28.0, wavelength_um=13.0, amplitude_um=1.8, flagellum_length_um=13.0,
                          body_length_um=11.0)

#: the mean cell of the study's Fig. 4a (N = 126 tracked cells)
STUDY_MEAN_CELL = MeasuredCell(**{name: distribution.mean for name, distribution in PAPER_DISTRIBUTIONS.items()})
#: the rule's geometry without its speed check (which the tests of the check exercise)
UNCHECKED = MeshRule(swimming_speed_tolerance=None)


def test_the_study_cell_measured_in_micrometres_is_the_papers_virtual_promastigote():
    # its bend radius (2.4 µm) asks for fewer bands than the study's 25, its base clears the body, and
    # its swimming speed on 32 bands is within 0.01 % of that on 25 (measured 2026-12-23), so the
    # speed check keeps the study's mesh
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
    rule = UNCHECKED
    cell = STUDY_MEAN_CELL  # bend radius λ²/(4π² A) = 4.21²/(4π² 1.77) = 0.2537 µm, flagellum 14.9 µm
    assert rule.bands(cell) == 79  # 14.9 / (0.75 × 0.2537) = 78.3 bands, rounded up
    swimmer = measured_promastigote(cell, rule)
    assert swimmer.morphology.flagellum_bands == rule.bands(cell)
    assert swimmer.morphology.flagellum_length == pytest.approx(1.49)
    assert swimmer.beat.frequency == pytest.approx(3.14) and swimmer.beat.wavelength == pytest.approx(0.421)


def test_the_rings_get_more_points_where_the_bands_would_make_slivers():
    rule = UNCHECKED  # six points around, elements at most twice as long around as along
    cell = STUDY_MEAN_CELL  # flagellum 14.9 µm, radius 0.15 µm: six points are 0.157 µm apart
    # six points make elements of aspect 2 at a band of 0.0785 µm, 189.8 bands
    assert [rule.ring_points(cell, bands) for bands in (79, 189, 190, 300, 400)] == [6, 6, 8, 10, 14]
    for bands in (190, 300, 400):  # the fewest even points within the aspect
        points = rule.ring_points(cell, bands)
        assert 2 * math.pi * 0.15 / points <= 2.0 * 14.9 / bands < 2 * math.pi * 0.15 / (points - 2)
    swimmer = measured_promastigote(cell, replace(rule, band_length_per_bend_radius=0.25, max_bands=300))  # 235 bands
    assert (swimmer.morphology.flagellum_bands, swimmer.morphology.flagellum_points_per_band) == (235, 8)


def test_a_steep_base_gets_the_smallest_base_gap_that_clears_the_body():
    # the study's mean beat leaves the base at up to 69° from the axis: at the study's base gap
    # of 0.1 µm its tube enters the body's anterior pole
    rule = UNCHECKED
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
    with pytest.raises(NotSimulated, match=r"bends the flagellum to a radius of 0.0571 µm, below 1.1 × its radius "
                                           r"\(0.15 µm\): the flagellum would fold through itself"):
        measured_promastigote(tight)
    nearly = MeasuredCell(31.0, 3.5, 2.2, 15.0, 10.0)  # 0.141 µm: folds
    unvalidated = MeasuredCell(31.0, 3.5, 2.0, 15.0, 10.0)  # 0.155 µm, 1.03 radii
    with pytest.raises(NotSimulated, match=r"radius of 0.141 µm, .*: the flagellum would fold through itself"):
        measured_promastigote(nearly)
    with pytest.raises(NotSimulated, match=r"radius of 0.155 µm, below 1.1 × .*: the least the mesh is validated for"):
        measured_promastigote(unvalidated)
    with pytest.raises(NotSimulated, match=r"would need \d+ mesh bands .* more than max_bands = 30"):
        measured_promastigote(STUDY_MEAN_CELL, MeshRule(max_bands=30))
    with pytest.raises(NotSimulated, match=r"enters the body over a beat for every base gap up to 0.1 µm"):
        measured_promastigote(STUDY_MEAN_CELL, MeshRule(base_gaps=(0.0, 0.01)))


#: a coarse start for the speed check: the study's mean cell on 15 bands, its body of 80 triangles
COARSE_START = MeshRule(band_length_per_bend_radius=4.0, min_bands=6, body_subdivisions=1, speed_phases=4,
                        max_bands=10 ** 6)


def _refinement_chain(first, last):
    bands = [first]
    while bands[-1] < last:
        bands.append(math.ceil(BAND_REFINEMENT * bands[-1]))
    return bands


def test_the_speed_check_refines_the_bands_until_the_swimming_speed_has_converged():
    swimmer = measured_promastigote(STUDY_MEAN_CELL, COARSE_START)
    chosen = swimmer.morphology.flagellum_bands
    chain = _refinement_chain(COARSE_START.bands(STUDY_MEAN_CELL), chosen)
    assert chain[-1] == chosen and len(chain) > 1  # 15 bands of 1 µm are refined at least once

    def speed(bands):
        return free_space_swimming_speed(measured_promastigote(
            STUDY_MEAN_CELL, replace(COARSE_START, min_bands=bands, swimming_speed_tolerance=None)), 4)

    speeds = {bands: speed(bands) for bands in [*chain, math.ceil(BAND_REFINEMENT * chosen)]}
    changes = [abs(speeds[finer] - speeds[coarser]) / abs(speeds[finer])
               for coarser, finer in zip(speeds, list(speeds)[1:])]
    # every mesh before the chosen one changed by more than the tolerance on refining; the chosen one not
    assert all(change > COARSE_START.swimming_speed_tolerance for change in changes[:-1])
    assert changes[-1] <= COARSE_START.swimming_speed_tolerance


def test_a_mesh_whose_speed_has_not_converged_within_max_bands_is_refused_with_the_change():
    with pytest.raises(NotSimulated, match=r"the flagellum would need more than max_bands = 18 bands: its free-space "
                                           r"swimming speed still changes by \d+\.\d+% from 15 to 19 bands "
                                           r"\(tolerance 0.40%\)"):
        measured_promastigote(STUDY_MEAN_CELL, replace(COARSE_START, max_bands=18))
