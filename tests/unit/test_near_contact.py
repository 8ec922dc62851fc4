"""The near-contact refinement study: the same (h, θ) on every level, the observed order,
Richardson's error estimate and the verdict."""

import numpy as np
import pandas as pd
import pytest

from leishsim.analysis.near_contact import (ROW_COLUMNS, convergence_summary, mesh_swimmer, near_contact_rows,
                                            observed_order)
from leishsim.swimmer.morphology import Morphology

COARSE = Morphology(body_subdivisions=1, flagellum_bands=11)
BEAT = {"amplitude": 0.18, "wavelength": 1.3, "frequency": 2.8, "mode": "puller"}


def test_mesh_swimmer_changes_the_flagellum_mesh_and_the_mode_only():
    cell = mesh_swimmer(COARSE, BEAT, "pusher", [8, 13, 2])
    morphology = cell.morphology
    assert (morphology.flagellum_points_per_band, morphology.flagellum_bands, morphology.flagellum_cap_rings) == (8, 13, 2)
    assert morphology.body_subdivisions == 1 and cell.beat.mode == "pusher" and cell.beat.amplitude == 0.18


def test_every_level_solves_the_production_height():
    rows = near_contact_rows(COARSE, BEAT, {"mode": "puller", "theta_over_pi": 0.5, "gap": 0.01},
                             [[6, 11, 1], [8, 15, 1]], {"near_factor": 2.0}, n_phases=2)
    assert list(rows.columns) == list(ROW_COLUMNS)
    assert rows["refined_quadrature"].tolist() == [False, False, True]
    assert rows["level"].tolist() == ["6×11×1", "8×15×1", "6×11×1, refined quadrature"]
    assert rows["h"].nunique() == 1
    assert rows["min_gap"].iloc[0] == pytest.approx(0.01, abs=1e-12)
    assert rows["min_gap"].iloc[1] == pytest.approx(0.01, abs=2e-3)  # the same tube, other vertices
    assert np.all(np.isfinite(rows[["hdot", "thetadot"]].to_numpy()))
    assert np.all(np.abs(rows["rolldot"]) < 1e-9 * np.abs(rows["thetadot"]).max())  # planar: no roll by symmetry


def test_a_rolled_configuration_sits_at_its_own_contact_height_and_rolls():
    configuration = {"mode": "puller", "theta_over_pi": 0.35, "roll_over_pi": 0.1, "gap": 0.01}
    rows = near_contact_rows(COARSE, BEAT, configuration, [[6, 11, 1], [8, 15, 1]], {"near_factor": 2.0}, n_phases=2)
    assert rows["roll_over_pi"].tolist() == [0.1] * 3
    assert rows["min_gap"].iloc[0] == pytest.approx(0.01, abs=1e-12)
    assert np.all(np.abs(rows["rolldot"]) > 0.0)
    planar = near_contact_rows(COARSE, BEAT, {**configuration, "roll_over_pi": 0.0}, [[6, 11, 1], [8, 15, 1]],
                               {"near_factor": 2.0}, n_phases=2)
    assert planar["h"].iloc[0] != pytest.approx(rows["h"].iloc[0], abs=1e-3)  # rolling moves the contact


@pytest.mark.parametrize("order", [1.0, 2.0, 3.5])
def test_observed_order_recovers_a_power_law(order):
    resolutions = [6, 12, 18]
    assert observed_order([2.0 + 3.0 * n**-order for n in resolutions], resolutions) == pytest.approx(order, rel=1e-9)
    with pytest.raises(ValueError, match="no asymptotic convergence"):
        observed_order([1.0, 2.0, 1.0], resolutions)


def test_summary_extrapolates_and_judges_each_rate():
    """ḣ = 1 + 0.5 N⁻² converges: Richardson's estimate is exact for an exact power law;
    θ̇ oscillates between meshes, so it has no order and is not converged."""
    points = np.array([6, 12, 18])
    hdot = 1.0 + 0.5 * points**-2.0
    rows = pd.DataFrame({"mode": "puller", "theta_over_pi": 0.5, "roll_over_pi": 0.0, "gap": 0.005, "h": 0.38,
                         "points_per_band": [6, 12, 18, 6], "refined_quadrature": [False, False, False, True],
                         "hdot": [*hdot, hdot[0] * 1.001], "thetadot": [1.0, 2.0, 1.0, 1.0], "rolldot": 0.0})
    summary = convergence_summary(rows, tolerance=0.01).set_index("rate")
    assert summary.index.tolist() == ["hdot", "thetadot"]  # no roll rate to judge at ψ = 0
    assert summary.loc["hdot", "observed_order"] == pytest.approx(2.0)
    assert summary.loc["hdot", "extrapolated"] == pytest.approx(1.0, rel=1e-12)
    assert summary.loc["hdot", "finest_error"] == pytest.approx(0.5 / 18**2 / hdot[2], rel=1e-9)
    assert summary.loc["hdot", "production_error"] == pytest.approx(0.5 / 36, rel=1e-9)
    assert summary.loc["hdot", "quadrature_effect"] == pytest.approx(1e-3)
    assert summary.loc["hdot", "converged"]
    assert np.isnan(summary.loc["thetadot", "observed_order"]) and not summary.loc["thetadot", "converged"]


def test_summary_judges_the_roll_rate_of_a_rolled_configuration():
    points = np.array([6, 12, 18])
    rolldot = -0.2 + 0.1 * points**-2.0
    rows = pd.DataFrame({"mode": "puller", "theta_over_pi": 0.35, "roll_over_pi": 0.1, "gap": 0.005, "h": 0.7,
                         "points_per_band": [6, 12, 18, 6], "refined_quadrature": [False, False, False, True],
                         "hdot": [*-rolldot, -rolldot[0]], "thetadot": [*-rolldot, -rolldot[0]],
                         "rolldot": [*rolldot, rolldot[0]]})
    summary = convergence_summary(rows, tolerance=0.01).set_index("rate")
    assert summary.index.tolist() == ["hdot", "thetadot", "rolldot"]
    assert summary.loc["rolldot", "extrapolated"] == pytest.approx(-0.2, rel=1e-12)
    assert summary.loc["rolldot", "converged"] and summary.loc["rolldot", "roll_over_pi"] == 0.1
