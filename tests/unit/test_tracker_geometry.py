"""The tracker's sub-pixel geometry against analytic images: the scale selection finds a
line's blur, the crest model undoes the inward shift of a blurred bend, and the tip is
placed where a blurred line ends."""

import math

import cv2
import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from scipy.optimize import minimize_scalar
from scipy.special import erf, i0e

from leishsim.video.track import (LINE_SCALES_UM, TrackingSettings, _breadth_first_path, _chain_darkness, _follow_tip,
                                  _line_scale_px, _longest_path_from, _ridge_strength, _spline_resample, _unblur, _upper_percentile)


def _gaussian_line_image(sigma_px, size=(160, 160), row=80.0):
    """A horizontal line of Gaussian profile (σ px) ending at column 120, and a body blob."""
    y, x = np.mgrid[0:size[0], 0:size[1]].astype(float)
    end = 0.5 * (1 + erf((120.0 - x) / (math.sqrt(2) * sigma_px)))
    line = 0.4 * np.exp(-0.5 * ((y - row) / sigma_px) ** 2) * end
    body = np.hypot((x - 20) / 12, (y - row) / 6) < 1
    return (line + 0.6 * body).astype(np.float32), body


@pytest.mark.parametrize("sigma_px", [0.8, 1.1, 1.5])
def test_scale_selection_finds_the_blur_of_a_gaussian_line(sigma_px):
    # Lindeberg (1998): σ^(3/2)|λ_min| of a Gaussian line of width σ_l peaks at σ = σ_l
    darkness, body = _gaussian_line_image(sigma_px)
    px = 4.0  # 0.25 µm per pixel
    step_px = (LINE_SCALES_UM[1] - LINE_SCALES_UM[0]) * px
    selected = _line_scale_px(darkness, body, TrackingSettings(), px)
    assert abs(selected - sigma_px) <= 1.5 * step_px + 0.05 * sigma_px


def _ring_ridge_radius(radius, sigma):
    """Radius of the maximum of a thin ring of ``radius`` blurred by a Gaussian of σ: its
    profile is ∝ exp(−(r² + ρ²)/2σ²) I₀(rρ/σ²)."""
    def minus_profile(r):
        return -(np.log(i0e(r * radius / sigma**2)) + r * radius / sigma**2 - (r - 0) ** 2 / (2 * sigma**2))
    return minimize_scalar(minus_profile, bounds=(0.0, radius), method="bounded",
                           options={"xatol": 1e-10}).x


@pytest.mark.parametrize("radius_px", [3.0, 4.0, 6.0])
def test_the_crest_model_moves_a_blurred_bend_back_to_its_radius(radius_px):
    sigma = 1.3
    ridge = _ring_ridge_radius(radius_px, sigma)
    assert ridge < radius_px - 0.3 * sigma**2 / (2 * radius_px)  # the ridge lies inside
    angle = np.linspace(0.2, 2 * math.pi - 0.2, 200)  # most of a ring, so the ends matter little
    points = 50.0 + ridge * np.column_stack([np.cos(angle), np.sin(angle)])
    restored = _unblur(points, sigma, sigma / math.sqrt(2))
    middle = slice(60, 140)
    # from a shift of 0.34, 0.23 and 0.15 px to within 0.035 px, about the ridge estimators'
    # own difference (parabola vertices at ±1 px against the exact maximum)
    np.testing.assert_allclose(np.linalg.norm(restored[middle] - 50.0, axis=1), radius_px, atol=0.035)


def test_the_crest_model_does_not_amplify_the_tracked_points_noise():
    # a straight line's tracked points jittered across by 0.05 px (white): unblurring is a
    # deconvolution, so unless its steps are smoothed each one adds the jitter again
    # (three steps: ×3.0 rms); smoothed, only the band between the smoothing's width and
    # the model's blur is still sharpened (×1.4)
    rng = np.random.default_rng(7)
    along = np.arange(0.0, 80.0, 1.1)
    jitter = 0.05 * rng.standard_normal(len(along))
    direction, normal = np.array([0.8, 0.6]), np.array([-0.6, 0.8])
    points = 20.0 + along[:, None] * direction + jitter[:, None] * normal
    restored = _unblur(points, 1.4, 1.0)
    across = (restored - 20.0) @ normal
    middle = slice(10, -10)
    assert np.sqrt(np.mean(across[middle] ** 2)) < 1.5 * np.sqrt(np.mean(jitter[middle] ** 2))


def _line_end_profile(end_column, sigma):
    y, x = np.mgrid[0:60, 0:160].astype(np.float32)
    return (0.02 + 0.3 * np.exp(-0.5 * ((y - 30.3) / sigma) ** 2)
            * 0.5 * (1 + erf((end_column - x) / (math.sqrt(2) * sigma)))).astype(np.float32)


@pytest.mark.parametrize("traced_to", [88.0, 104.0])
def test_the_tip_is_placed_where_the_blurred_line_ends(traced_to):
    # a trace stopped short of the end (88) is extended, one past it (104) trimmed
    end, sigma = 100.37, 1.4
    profile = _line_end_profile(end, sigma)
    points = np.column_stack([np.arange(30.0, traced_to + 0.5, 1.0), np.full(int(traced_to - 29), 30.3)])
    followed = _follow_tip(points, profile, side_px=6.0)
    # at most 0.017 px along and 0.018 px across (2026-12-24)
    assert followed[-1, 0] == pytest.approx(end, abs=0.05)
    assert followed[-1, 1] == pytest.approx(30.3, abs=0.05)


def test_a_trace_that_never_reaches_its_line_level_has_no_tip():
    # a 7 px stub on a ramp falling towards its end, the ramp the same beside it: the
    # trimming stops at three points still below the level, so no end can be placed
    y, x = np.mgrid[0:40, 0:40].astype(np.float32)
    profile = np.clip(1.0 - 0.12 * (x - 10.0), 0.0, 1.0).astype(np.float32)
    points = np.column_stack([np.arange(10.0, 17.0), np.full(7, 20.0)])
    assert _follow_tip(points, profile, side_px=4.0) is None


def _scipy_resample(points, step_px):
    """The resampling of :func:`_spline_resample` done with scipy's not-a-knot CubicSpline."""
    chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    fine = CubicSpline(chord, points, axis=0)(np.linspace(0.0, chord[-1], 8 * len(points)))
    length = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(fine, axis=0), axis=1))])
    targets = np.arange(0.0, length[-1] + 1e-9, step_px)
    return np.column_stack([np.interp(targets, length, fine[:, i]) for i in range(2)])


@pytest.mark.parametrize("knots", [2, 3, 4, 5, 12, 80])
def test_the_compiled_spline_is_scipys_not_a_knot_spline(knots):
    rng = np.random.default_rng(knots)
    for _ in range(10):
        t = np.concatenate([[0.0], np.sort(rng.uniform(0.0, 60.0, knots - 1))])
        points = np.column_stack([t + rng.normal(0.0, 0.3, knots), 8 * np.sin(t / 4) + rng.normal(0.0, 0.3, knots)])
        expected = _scipy_resample(points, 0.25)
        resampled = _spline_resample(points, 0.25)
        assert resampled.shape == expected.shape
        # measured 2026-12-19: at most 1.0e-13 of the coordinates (elimination without pivoting)
        assert np.max(np.abs(resampled - expected)) <= 3e-13 * np.max(np.abs(expected))


def test_the_chain_darkness_skips_only_the_terms_beyond_its_cutoff():
    rng = np.random.default_rng(3)
    s = np.linspace(0.0, 12.0, 300)
    line = np.column_stack([10 * np.cos(s), 10 * np.sin(s)]) + 40.0  # a spiral-free coil: runs pass near
    spacing = rng.uniform(0.2, 0.3, len(line))
    at = rng.uniform(20.0, 60.0, (200, 2))
    sigma = 1.3
    squared = ((at[:, None, :] - line[None, :, :]) ** 2).sum(axis=2)
    terms = np.where(squared < 74.0 * sigma**2, spacing * np.exp(-0.5 * squared / sigma**2), 0.0)
    expected = np.array([math.fsum(row) for row in terms])
    assert np.allclose(_chain_darkness(at, line, spacing, sigma), expected, rtol=1e-14, atol=0.0)


def test_the_compiled_ridge_strength_is_the_array_expression_to_the_bit():
    rng = np.random.default_rng(5)
    darkness, _ = _gaussian_line_image(1.1)
    darkness = np.maximum(0.0, darkness + rng.normal(0.0, 0.05, darkness.shape)).astype(np.float32)
    darkness[:40] = 0.0  # a flat stretch: λ_min = ±0 there, and the signs of zero must agree too
    for scale_px in (0.5, 1.37, 2.4):
        smooth = cv2.GaussianBlur(darkness, (0, 0), scale_px)
        dxx, dyy, dxy = (cv2.Sobel(smooth, cv2.CV_32F, dx, dy, ksize=3) / 4.0 for dx, dy in ((2, 0), (0, 2), (1, 1)))
        lowest = 0.5 * (dxx + dyy) - np.sqrt(0.25 * (dxx - dyy) ** 2 + dxy**2)
        expected = scale_px**2 * np.maximum(0.0, -lowest)
        compiled = _ridge_strength(darkness, scale_px)
        assert compiled.dtype == expected.dtype == np.float32
        assert np.array_equal(compiled.view(np.uint32), expected.view(np.uint32))


@pytest.mark.parametrize("percent", [99.9, 99.0, 90.0, 50.0, 33.3])
def test_the_compiled_upper_percentile_is_numpys_to_the_bit(percent):
    # both interpolation branches (γ below and above ½), ties, sorted and tiny images
    rng = np.random.default_rng(11)
    for trial in range(2000):
        shape = (int(rng.integers(2, 60)), int(rng.integers(2, 60)))
        image = (rng.random(shape) ** rng.uniform(0.5, 20.0)).astype(np.float32)
        if trial % 3 == 0:
            image = np.round(image * 20).astype(np.float32) / np.float32(20)
        if trial % 5 == 0:
            image = np.sort(image.ravel()).reshape(shape)
        expected = np.percentile(image, percent)
        found = _upper_percentile(image, percent)
        assert found.dtype == expected.dtype == np.float32
        assert found.view(np.uint32) == expected.view(np.uint32), (trial, shape)


def _reference_breadth_first_path(skeleton, start):
    """The breadth-first path as a dict of parents and a queue, neighbours row by row."""
    parent, queue, last = {start: None}, [start], start
    while queue:
        last = queue.pop(0)
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                n = (last[0] + dy, last[1] + dx)
                if (dy or dx) and 0 <= n[0] < skeleton.shape[0] and 0 <= n[1] < skeleton.shape[1] \
                        and skeleton[n] and n not in parent:
                    parent[n] = last
                    queue.append(n)
    path = []
    while last is not None:
        path.append((last[1], last[0]))
        last = parent[last]
    return np.array(path[::-1])


def test_the_compiled_breadth_first_path_is_the_queue_of_parents():
    rng = np.random.default_rng(13)
    for trial in range(200):
        skeleton = (rng.random((int(rng.integers(1, 30)), int(rng.integers(1, 30)))) < 0.45).astype(np.uint8)
        ys, xs = np.nonzero(skeleton)
        if len(ys) == 0:
            continue
        start = int(rng.integers(len(ys)))
        expected = _reference_breadth_first_path(skeleton, (ys[start], xs[start]))
        assert np.array_equal(_breadth_first_path(skeleton, ys[start], xs[start]), expected), trial


def test_the_path_starts_at_the_skeleton_pixel_nearest_the_body_zone():
    # against the nearest of every zone pixel: zones of blobs and scattered pixels, skeleton
    # pixels outside the zone and inside it
    rng = np.random.default_rng(17)
    for trial in range(300):
        shape = (int(rng.integers(8, 40)), int(rng.integers(8, 40)))
        skeleton = (rng.random(shape) < 0.3).astype(np.uint8)
        y, x = np.mgrid[:shape[0], :shape[1]]
        zone = np.hypot(x - rng.uniform(0, shape[1]), (y - rng.uniform(0, shape[0])) * rng.uniform(0.5, 2)) \
            < rng.uniform(1, 8)
        zone |= rng.random(shape) < 0.01
        if trial % 2:
            skeleton[zone] = 0
        ys, xs = np.nonzero(skeleton)
        zy, zx = np.nonzero(zone)
        if len(ys) == 0 or len(zy) == 0:
            continue
        squared = (xs[:, None] - zx[None]) ** 2 + (ys[:, None] - zy[None]) ** 2
        start = int(np.argmin(squared.min(axis=1)))
        expected = _reference_breadth_first_path(skeleton, (ys[start], xs[start]))
        assert np.array_equal(_longest_path_from(skeleton, zone), expected), trial
