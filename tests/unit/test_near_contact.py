"""The near-contact refinement study: the same (h, θ) on every level, the observed order,
Richardson's error estimate and the verdict."""

import numpy as np
import pandas as pd
import pytest

from leishsim.analysis.convergence import observed_order
from leishsim.analysis.beat_plane import configuration_rates
from leishsim.analysis.near_contact import ROW_COLUMNS, convergence_summary, mesh_swimmer, near_contact_rows
from leishsim.analysis.phase_plane import phase_samples
from leishsim.swimmer.frames import rolled_orientation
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
                             [[6, 11, 1], [8, 15, 1]], {"near_factor": 2.0}, n_phases=2, refine_below_gap=0.05)
    assert list(rows.columns) == list(ROW_COLUMNS)
    assert rows["refined_quadrature"].tolist() == [False, False, True]
    assert rows["level"].tolist() == ["6×11×1", "8×15×1", "6×11×1, refined quadrature"]
    assert rows["h"].nunique() == 1
    assert rows["min_gap"].iloc[0] == pytest.approx(0.01, abs=1e-12)
    assert rows["min_gap"].iloc[1] == pytest.approx(0.01, abs=2e-3)  # the same tube, other vertices
    # each level's rates are the beat average of its own swimmer's phases at the production height
    for level, mesh in enumerate([[6, 11, 1], [8, 15, 1]]):
        swimmer = mesh_swimmer(COARSE, BEAT, "puller", mesh)
        samples = phase_samples(swimmer, np.array([rows["h"].iloc[0], 0.0, 0.0]), rolled_orientation(0.5 * np.pi, 0.0),
                                configuration_rates, n_phases=2)
        assert rows[["hdot", "thetadot"]].iloc[level].tolist() == pytest.approx(samples.mean(axis=0)[:2], rel=1e-10)
    assert np.all(np.abs(rows["rolldot"]) < 1e-9 * np.abs(rows["thetadot"]).max())  # planar: no roll by symmetry


def test_a_rolled_configuration_sits_at_its_own_contact_height_and_rolls():
    configuration = {"mode": "puller", "theta_over_pi": 0.35, "roll_over_pi": 0.1, "gap": 0.01}
    rows = near_contact_rows(COARSE, BEAT, configuration, [[6, 11, 1], [8, 15, 1]], {"near_factor": 2.0}, n_phases=2,
                             refine_below_gap=0.05)
    assert rows["roll_over_pi"].tolist() == [0.1] * 3
    assert rows["min_gap"].iloc[0] == pytest.approx(0.01, abs=1e-12)
    # a roll of 0.1π turns the beat plane: ψ̇ is 0.22 θ̇ (2026-12-24), not the planar round-off (< 1e-9 θ̇)
    assert np.all(np.abs(rows["rolldot"]) > 0.1 * np.abs(rows["thetadot"]))
    planar = near_contact_rows(COARSE, BEAT, {**configuration, "roll_over_pi": 0.0}, [[6, 11, 1], [8, 15, 1]],
                               {"near_factor": 2.0}, n_phases=2, refine_below_gap=0.05)
    assert planar["h"].iloc[0] != pytest.approx(rows["h"].iloc[0], abs=1e-3)  # rolling moves the contact


def test_only_the_phases_that_nearly_touch_are_solved_beyond_three_meshes():
    """Four meshes, four phases, one of them 0.01 from the wall: the fourth mesh solves that
    phase alone and keeps the far phases' part of the third; the refined quadrature solves
    every phase."""
    meshes = [[4, 7, 1], [6, 11, 1], [8, 15, 1], [10, 19, 1]]
    rows = near_contact_rows(COARSE, BEAT, {"mode": "puller", "theta_over_pi": 0.5, "gap": 0.01}, meshes,
                             {"near_factor": 2.0}, n_phases=4, refine_below_gap=0.03)
    assert rows["near_phases"].tolist() == [1] * 5
    assert rows["far_solved"].tolist() == [True, True, True, False, True]
    far = rows["hdot"] - rows["hdot_near"]
    # the whole beat less its near part: the third mesh's far part to round-off
    assert far[3] == pytest.approx(far[2], rel=1e-13) and far[1] != pytest.approx(far[2], rel=1e-9)
    assert rows["hdot_near"][3] != pytest.approx(rows["hdot_near"][2], rel=1e-9)
    assert far[4] != pytest.approx(far[0], rel=1e-12)  # the refined quadrature's own far part
    everything = near_contact_rows(COARSE, BEAT, {"mode": "puller", "theta_over_pi": 0.5, "gap": 0.01}, meshes[:3],
                                   {"near_factor": 2.0}, n_phases=4, refine_below_gap=1.0)
    assert everything["near_phases"].tolist() == [4] * 4
    np.testing.assert_allclose(everything["hdot"], everything["hdot_near"], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(everything["hdot"][:3], rows["hdot"][:3], rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("order", [1.0, 2.0, 3.5])
def test_observed_order_recovers_a_power_law(order):
    resolutions = [6, 12, 18]
    assert observed_order([2.0 + 3.0 * n**-order for n in resolutions], resolutions) == pytest.approx(order, rel=1e-9)
    with pytest.raises(ValueError, match="no asymptotic convergence"):
        observed_order([1.0, 2.0, 1.0], resolutions)


def _rows(points, refined, near_phases=0, far_solved=None, **rates):
    """A table of near_contact_rows' shape: the rates (whole beat) given, their near parts
    ``<rate>_near`` given or 0."""
    table = pd.DataFrame({"mode": "puller", "theta_over_pi": 0.5, "roll_over_pi": 0.0, "gap": 0.005, "h": 0.38,
                          "points_per_band": points, "refined_quadrature": refined, "near_phases": near_phases,
                          "far_solved": True if far_solved is None else far_solved, **rates})
    for rate in ("hdot", "thetadot", "rolldot"):
        table[f"{rate}_near"] = table.get(f"{rate}_near", 0.0)
    return table


def test_summary_extrapolates_and_judges_each_rate():
    """ḣ = 1 + 0.5 N⁻² converges: Richardson's estimate is exact for an exact power law;
    θ̇ oscillates between meshes, so it has no order and is not converged."""
    points = np.array([6, 12, 18])
    hdot = 1.0 + 0.5 * points**-2.0
    rows = _rows([6, 12, 18, 6], [False, False, False, True], hdot=[*hdot, hdot[0] * 1.001],
                 thetadot=[1.0, 2.0, 1.0, 1.0], rolldot=0.0)
    summary = convergence_summary(rows, tolerance=0.01).set_index("rate")
    assert summary.index.tolist() == ["hdot", "thetadot"]  # no roll rate to judge at ψ = 0
    assert summary.loc["hdot", "observed_order"] == pytest.approx(2.0)
    assert summary.loc["hdot", "extrapolated"] == pytest.approx(1.0, rel=1e-12)
    assert summary.loc["hdot", "finest_error"] == pytest.approx(0.5 / 18**2 / hdot[2], rel=1e-9)
    assert summary.loc["hdot", "production_error"] == pytest.approx(0.5 / 36, rel=1e-9)
    assert summary.loc["hdot", "quadrature_effect"] == pytest.approx(1e-3)
    assert summary.loc["hdot", "converged"]
    assert np.isnan(summary.loc["thetadot", "observed_order"]) and not summary.loc["thetadot", "converged"]


def test_summary_adds_the_near_and_far_parts():
    """Five meshes: the near part 0.2 + 0.3 N⁻³ on all, the far part 0.8 − 0.5 N⁻² on the
    first three (kept on the others). The limit is 1.0; the finest value's error is the sum
    of the parts' signed errors, the near part's at N = 30 and the far part's at N = 18,
    which partly cancel."""
    points = np.array([6, 12, 18, 24, 30])
    near = 0.2 + 0.3 * points**-3.0
    far = 0.8 - 0.5 * np.minimum(points, 18) ** -2.0
    rows = _rows([*points, 6], [False] * 5 + [True], near_phases=1, far_solved=[True] * 3 + [False] * 2 + [True],
                 hdot=[*(near + far), near[0] + far[0]], hdot_near=[*near, near[0]],
                 thetadot=[*(near + far), near[0] + far[0]], thetadot_near=[*near, near[0]], rolldot=0.0)
    summary = convergence_summary(rows, tolerance=0.01).set_index("rate").loc["hdot"]
    finest = near[4] + far[2]
    assert summary["near_phases"] == 1 and summary["finest"] == pytest.approx(finest, rel=1e-14)
    assert summary["observed_order"] == pytest.approx(3.0) and summary["far_observed_order"] == pytest.approx(2.0)
    assert summary["extrapolated"] == pytest.approx(1.0, rel=1e-12)
    assert summary["finest_error"] == pytest.approx(abs(0.3 * 30**-3.0 - 0.5 * 18**-2.0) / finest, rel=1e-9)
    assert summary["production_error"] == pytest.approx(abs(0.3 / 216 - 0.5 / 36), rel=1e-9)
    assert summary["converged"]


def test_summary_judges_the_roll_rate_of_a_rolled_configuration():
    points = np.array([6, 12, 18])
    rolldot = -0.2 + 0.1 * points**-2.0
    rows = _rows([6, 12, 18, 6], [False, False, False, True], hdot=[*-rolldot, -rolldot[0]],
                 thetadot=[*-rolldot, -rolldot[0]], rolldot=[*rolldot, rolldot[0]]).assign(roll_over_pi=0.1)
    summary = convergence_summary(rows, tolerance=0.01).set_index("rate")
    assert summary.index.tolist() == ["hdot", "thetadot", "rolldot"]
    assert summary.loc["rolldot", "extrapolated"] == pytest.approx(-0.2, rel=1e-12)
    assert summary.loc["rolldot", "converged"] and summary.loc["rolldot", "roll_over_pi"] == 0.1
