"""Interpolated phase portraits on fields with known answers: fixed points and their type,
trajectories against closed-form solutions, the ends of trajectories."""

import numpy as np
import pandas as pd
import pytest

from leishsim.analysis.phase_portrait import (PlanarField, fixed_points, h_nullcline, plane_summary,
                                             sample_trajectories, trajectory)


def linear_field(jacobian, centre, h=np.linspace(0.2, 3.0, 15), theta=np.linspace(0, np.pi, 13), masked_below=None):
    """Table of the field (ḣ, θ̇) = J ((h, θ) − centre), exact under bilinear interpolation."""
    hh, tt = np.meshgrid(h, theta, indexing="ij")
    offset = np.stack([hh - centre[0], tt - centre[1]])
    rate = np.einsum("ij,j...->i...", np.asarray(jacobian, float), offset)
    frame = pd.DataFrame({"h": hh.ravel(), "theta": tt.ravel(), "hdot": rate[0].ravel(), "thetadot": rate[1].ravel(),
                          "hdot_error": 1e-6, "thetadot_error": 1e-6})
    edge = 0.0 if masked_below is None else masked_below
    frame["min_gap"] = frame["h"] - edge
    frame["masked"] = frame["h"] < edge
    frame.loc[frame["masked"], ["hdot", "thetadot"]] = np.nan
    return frame


@pytest.mark.parametrize("jacobian, kind", [
    ([[-1.0, 0.0], [0.0, -2.0]], "stable node"),
    ([[1.0, 0.3], [0.0, 2.0]], "unstable node"),
    ([[-0.1, 1.0], [-1.0, -0.1]], "stable focus"),
    ([[0.1, -1.0], [1.0, 0.1]], "unstable focus"),
    ([[1.0, 0.0], [0.0, -1.0]], "saddle"),
])
def test_fixed_point_is_found_with_its_type(jacobian, kind):
    centre = (1.37, 1.21)
    points = fixed_points(PlanarField.from_frame(linear_field(jacobian, centre)))
    assert len(points) == 1
    assert points.loc[0, "h"] == pytest.approx(centre[0], abs=1e-12)
    assert points.loc[0, "theta"] == pytest.approx(centre[1], abs=1e-12)
    assert points.loc[0, "kind"] == kind
    assert points.loc[0, "trace"] == pytest.approx(np.trace(jacobian), abs=1e-9)


def test_a_field_without_zeros_has_no_fixed_points():
    frame = linear_field([[0.0, 0.0], [0.0, 1.0]], (0.0, 1.0))
    frame["hdot"] = -0.1  # always towards the wall
    assert fixed_points(PlanarField.from_frame(frame)).empty


def test_trajectory_matches_the_exponential_solution():
    field = PlanarField.from_frame(linear_field([[-0.5, 0.0], [0.0, 0.2]], (0.0, 0.5)))
    path, end = trajectory(field, 2.5, 1.0, duration=2.0, step=0.01)
    assert end == "duration"
    t = path["t"].to_numpy()
    assert np.allclose(path["h"], 2.5 * np.exp(-0.5 * t), rtol=1e-9)
    assert np.allclose(path["theta"], 0.5 + 0.5 * np.exp(0.2 * t), rtol=1e-9)


def test_trajectories_end_at_contact_or_in_the_far_field():
    frame = linear_field([[0.0, 0.0], [0.0, 0.0]], (0.0, 0.0), masked_below=0.6)
    frame.loc[~frame["masked"], "hdot"] = np.where(frame.loc[~frame["masked"], "theta"] < np.pi / 2, -0.3, 0.3)
    field = PlanarField.from_frame(frame)
    paths = sample_trajectories(field, [[0.2, 2.0], [0.8, 2.0]], duration=100.0, step=0.05)
    ends = paths.groupby("trajectory").tail(1)
    assert ends["end"].tolist() == ["contact", "far field"]
    assert ends["h"].iloc[0] > 0.6 and ends["h"].iloc[1] < 3.0
    beside = sample_trajectories(field, [[0.2, 2.0]], duration=100.0, step=0.05)
    assert beside.groupby("trajectory").tail(1)["end"].tolist() == ["contact"]
    frame.loc[~frame["masked"], "thetadot"] = -0.1  # now it turns out of the grid at θ = 0 first
    sideways = sample_trajectories(PlanarField.from_frame(frame), [[0.1, 2.9]], duration=100.0, step=0.05)
    assert sideways.groupby("trajectory").tail(1)["end"].tolist() == ["grid edge"]
    summary = plane_summary(frame, paths, fixed_points(field))
    assert summary["ending_contact"] == 1 and summary["ending_far_field"] == 1
    assert summary["fixed_points"] == 0 and summary["masked_points"] == frame["masked"].sum()


def test_a_ragged_table_is_refused():
    frame = linear_field([[1.0, 0.0], [0.0, 1.0]], (1.0, 1.0)).iloc[:-1]
    with pytest.raises(ValueError, match="not a full grid"):
        PlanarField.from_frame(frame)


def test_the_nullclines_near_the_parallel_and_the_wall():
    """A stable node at (h, θ) = (0.62, 0.51π), off the grid's nodes: the θ-nullcline is
    θ = 0.51π, on which ḣ = 0.62 − h runs from 0.42 (h = 0.2) to −0.18 (h = 0.8) within
    h ≤ 0.8; the h-nullcline h = 0.62 + 0.3 (θ − 0.51π) crosses the three columns within
    0.1π of the parallel there."""
    centre = (0.62, 0.51 * np.pi)
    frame = linear_field([[-1.0, 0.3], [0.0, -2.0]], centre, h=np.linspace(0.2, 3.0, 15))
    field = PlanarField.from_frame(frame)
    crossings = h_nullcline(field)
    assert np.allclose(crossings["h"], centre[0] + 0.3 * (crossings["theta"] - centre[1]), atol=1e-12)
    inside = int(np.sum(centre[0] + 0.3 * (field.theta - centre[1]) >= field.h[0]))  # one column's is below the grid
    assert crossings["dF_dh"].tolist() == pytest.approx([-1.0] * inside)
    paths = sample_trajectories(field, [[0.5, 2.0]], duration=1.0, step=0.05)
    summary = plane_summary(frame, paths, fixed_points(field))
    assert summary["parallel_theta_nullcline_hdot_min"] == pytest.approx(-0.18)
    assert summary["parallel_theta_nullcline_hdot_max"] == pytest.approx(0.42)
    assert summary["parallel_h_nullcline_points"] == 3 and summary["parallel_fixed_points"] == 1
