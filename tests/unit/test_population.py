"""Each tracked cell as itself: the standard start, the rows of cells simulated and refused,
and the population's summary."""

import math

import numpy as np
import pandas as pd
import pytest
from scipy.stats import spearmanr

from leishsim.analysis.population import (NOT_SIMULATED, POPULATION_COLUMNS, StandardApproach, morphology_verdict,
                                          population_row, population_summary, population_table)
from leishsim.analysis.statistics import wilson_interval
from leishsim.dynamics.velocity import lab_mesh, minimum_gap
from leishsim.swimmer.frames import rolled_orientation
from leishsim.swimmer.measured import MeasuredCell
from leishsim.swimmer.mesh_rule import MeshRule, measured_promastigote
from leishsim.video.population import PAPER_DISTRIBUTIONS

#: a coarse mesh for tests: the study's mean cell on 12 bands, the body of 80 triangles
COARSE = MeshRule(band_length_per_bend_radius=5.0, min_bands=6, body_subdivisions=1,
                  swimming_speed_tolerance=None)

#: the mean cell of the study's Fig. 4a (N = 126 tracked cells)
STUDY_MEAN_CELL = MeasuredCell(**{name: distribution.mean for name, distribution in PAPER_DISTRIBUTIONS.items()})


def _beat_row(cell="cell_000", status="analysed", **changes):
    values = {"frequency_hz": 31.4, "wavelength_um": 4.21, "amplitude_um": 1.77, "flagellum_length_um": 14.9,
              "body_length_um": 9.81, "frequency_se_hz": 0.05, "amplitude_se_um": 0.02}
    return {"cell": cell, "status": status, **values, **changes}


def test_the_start_puts_the_lowest_point_at_the_start_gap():
    approach = StandardApproach(theta_over_pi=0.35, start_gap=0.5)
    swimmer = measured_promastigote(STUDY_MEAN_CELL, COARSE)
    run = approach.run_spec(swimmer)
    placed = lab_mesh(swimmer, 0.0, np.array([run.h, 0.0, 0.0]), rolled_orientation(run.theta, 0.0))
    assert minimum_gap(placed) == pytest.approx(0.5, abs=1e-12)
    assert (run.mode, run.theta_over_pi, run.wall_force, run.roll_over_pi) == ("puller", 0.35, 0.0, 0.0)


def test_an_approach_that_heads_away_from_the_wall_is_refused():
    with pytest.raises(ValueError, match=r"theta_over_pi must be in \(0, 0.5\)"):
        StandardApproach(theta_over_pi=0.6)


def test_cells_that_did_not_track_or_bend_too_tightly_get_a_row_that_says_why():
    approach = StandardApproach()
    failed = _beat_row("cell_001", status="not analysed: the longest run has 12 frames",
                       **{name: math.nan for name in ("frequency_hz", "wavelength_um", "amplitude_um")})
    trajectory, row = population_row("default", failed, approach, COARSE)
    assert trajectory is None and row["outcome"] == NOT_SIMULATED
    assert row["status"] == "not simulated: not analysed: the longest run has 12 frames"
    trajectory, row = population_row("user", _beat_row("mine", amplitude_um=3.0, wavelength_um=2.6), approach, COARSE)
    assert trajectory is None and row["status"].startswith("not simulated: the beat bends the flagellum")
    assert row["source"] == "user" and row["amplitude_um"] == 3.0 and row["bend_radius_um"] < 0.15


def test_a_simulated_cell_reports_its_run_in_seconds_and_beats():
    approach = StandardApproach(start_gap=0.02, beats=3.0, steps_per_beat=8)
    trajectory, row = population_row("default", _beat_row(), approach, COARSE)
    assert row["status"] == "simulated" and row["flagellum_bands"] == COARSE.bands(STUDY_MEAN_CELL)
    assert row["flagellum_points_per_band"] == COARSE.points_per_band
    assert row["flagellum_base_gap_um"] == pytest.approx(0.2)
    duration = trajectory["t"].iloc[-1] - trajectory["t"].iloc[0]
    assert row["beats_simulated"] == pytest.approx(duration * 3.14)
    # 0.2 µm from the wall, the tip touches within half a beat
    assert row["outcome"] == "contact" and row["contact_part"] == "flagellum"
    assert row["time_to_contact_s"] == pytest.approx(duration * 0.1)
    assert row["time_to_contact_beats"] == pytest.approx(row["beats_simulated"]) and row["beats_simulated"] < 1.0
    assert 0.0 < row["contact_theta_over_pi"] < 0.5
    assert row["frequency_se_hz"] == 0.05 and math.isnan(row["wavelength_se_um"])
    assert list(population_table([row]).columns) == list(POPULATION_COLUMNS)


def test_the_summary_counts_every_cell_once():
    rows = []
    for index, (status, outcome, time) in enumerate([
            ("simulated", "contact", 0.5), ("simulated", "contact", 1.5), ("simulated", "deflected", math.nan),
            ("not simulated: the beat bends the flagellum to …", NOT_SIMULATED, math.nan),
            ("not simulated: not analysed: too few frames", NOT_SIMULATED, math.nan)]):
        row = {column: math.nan for column in POPULATION_COLUMNS}
        row.update(cell=f"cell_{index:03d}", status=status, outcome=outcome, time_to_contact_s=time,
                   time_to_contact_beats=10 * time, contact_part="flagellum" if outcome == "contact" else "",
                   contact_distance_from_tip_um=4.0 * index, contact_theta_over_pi=0.3)
        rows.append(row)
    summary = population_summary(pd.DataFrame(rows)).set_index("quantity")["value"]
    assert summary["cells"] == 5 and summary["simulated"] == 3
    assert (summary["contact"], summary["deflected"], summary["not_simulated"]) == (2, 1, 2)
    assert summary["not_simulated_bend_too_tight"] == 1 and summary["not_simulated_not_analysed"] == 1
    assert summary["contact_fraction"] == pytest.approx(2 / 3)
    assert summary["median_time_to_contact_s"] == 1.0 and summary["largest_time_to_contact_beats"] == 15.0
    assert summary["flagellum_contacts"] == 2 and summary["tip_contacts"] == 1  # at 0 and 4 µm from the tip
    assert (summary["contact_fraction_low"], summary["contact_fraction_high"]) == wilson_interval(2, 3)
    assert summary["deflected_fraction"] == pytest.approx(1 / 3) and summary["undetermined_fraction"] == 0.0
    assert summary["time_to_contact_s_q1"] == 0.75 and summary["time_to_contact_beats_q3"] == 12.5
    assert summary["tip_contact_fraction"] == 0.5
    assert math.isnan(summary["spearman_body_length_um_contact_theta_over_pi"])  # two contacts: too few


def _touching_rows(body_lengths, thetas):
    rows = []
    for index, (body, theta) in enumerate(zip(body_lengths, thetas)):
        row = {column: math.nan for column in POPULATION_COLUMNS}
        row.update(cell=f"cell_{index:03d}", status="simulated", outcome="contact", time_to_contact_s=1.0 + index,
                   time_to_contact_beats=30.0 + index, contact_part="body", body_length_um=body,
                   amplitude_um=1.0 + 0.1 * index, wavelength_um=4.0, contact_theta_over_pi=theta)
        rows.append(row)
    return pd.DataFrame(rows)


def test_the_summary_ranks_body_length_against_the_angle_at_contact():
    bodies = np.linspace(5.0, 17.0, 12)
    thetas = 0.35 - 0.01 * bodies + 0.004 * np.sin(7 * bodies)  # larger bodies turned further
    table = population_summary(_touching_rows(bodies, thetas)).set_index("quantity")
    values = table["value"]
    rho = values["spearman_body_length_um_contact_theta_over_pi"]
    assert rho == pytest.approx(spearmanr(bodies, thetas).statistic) and rho < -0.9
    assert values["spearman_body_length_um_contact_theta_over_pi_high"] < 0
    assert values["spearman_amplitude_um_time_to_contact_s"] == pytest.approx(1.0)
    assert math.isnan(values["spearman_wavelength_um_contact_theta_over_pi"])  # one wavelength: no ranks
    assert table.loc["morphology_verdict", "text"] == "agrees"
    assert population_summary(_touching_rows(bodies, thetas[::-1])).set_index("quantity").loc[
        "morphology_verdict", "text"] == "contradicts"
    assert [morphology_verdict(*interval) for interval in ((-0.5, -0.1), (0.1, 0.4), (-0.2, 0.3), (np.nan, np.nan))] \
        == ["agrees", "contradicts", "undecided", "undecided"]


def test_the_figure_draws_the_intervals_of_a_sample_of_four(tmp_path):
    """The paper run's sample: three cells simulated, two of them touching at the tip (a
    fraction of 2 of 2) and too few for a rank correlation; a bootstrap interval that misses
    its estimate is drawn from its bounds."""
    from matplotlib.collections import LineCollection
    from matplotlib.pyplot import subplots

    from leishsim.plots.population import _interval_bars, plot_population

    rows = []
    for index, (status, outcome, time) in enumerate([
            ("not simulated: the beat bends the flagellum to …", NOT_SIMULATED, math.nan),
            ("simulated", "undetermined", math.nan), ("simulated", "contact", 1.0), ("simulated", "contact", 0.8)]):
        row = {column: math.nan for column in POPULATION_COLUMNS}
        row.update(cell=f"cell_{index:03d}", status=status, outcome=outcome, time_to_contact_s=time,
                   time_to_contact_beats=40 * time, contact_part="flagellum" if outcome == "contact" else "",
                   contact_distance_from_tip_um=0.0, contact_theta_over_pi=0.3, body_length_um=5.0 + 5 * index,
                   amplitude_um=1.0 + 0.3 * index, wavelength_um=4.0)
        rows.append(row)
    summary = population_summary(pd.DataFrame(rows)).set_index("quantity")["value"]
    assert summary["tip_contact_fraction"] == summary["tip_contact_fraction_high"] == 1.0
    plot_population(pd.DataFrame(rows), summary, STUDY_MEAN_CELL).savefig(tmp_path / "population.pdf")
    assert (tmp_path / "population.pdf").stat().st_size > 0
    _, axes = subplots()
    _interval_bars(axes, [0.5], [0.6], [0.9], ["ρ"], horizontal=True)
    (bars,) = [child for child in axes.get_children() if isinstance(child, LineCollection)]
    np.testing.assert_array_equal(bars.get_segments()[0], [[0.6, 0.0], [0.9, 0.0]])
