"""Synthetic videos: determinism, ground truth consistent with the cell model, realistic
phase-contrast images, motion blur, the paper's population, lossless FFV1 round trip."""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.ndimage import map_coordinates

from leishsim.video.io import read_video, write_avi
from leishsim.swimmer.measured import MeasuredCell
from leishsim.swimmer.mesh_rule import MeshRule, measured_promastigote
from leishsim.video.population import (
    AMPLITUDE_WAVELENGTH_LOG_CORRELATION,
    FLAGELLUM_RADIUS_UM,
    FRAME_MARGIN_UM,
    PAPER_DISTRIBUTIONS,
    amplitude_wavelength_log_correlation,
    draw_population,
    population_imaging,
    population_table,
)
from leishsim.video.synth import (
    CellParameters,
    Imaging,
    beat_parameters,
    centreline,
    frame_limits_um,
    placement,
    render_video,
)

CELL = CellParameters()
IMAGING = Imaging(n_frames=40)


@pytest.fixture(scope="module")
def video():
    return render_video(CELL, IMAGING, seed=3)


@pytest.fixture(scope="module")
def still_video():
    """No motion blur: the flagellum's optical width alone."""
    return render_video(CELL, replace(IMAGING, exposure=0.0), seed=3)


def sample(frames, points_um, um_per_px):
    """Grey levels (n_frames, …) at lab points (n_frames, …, 2) µm, bilinear."""
    px = points_um / um_per_px
    return np.stack([map_coordinates(frame.astype(float), [p[..., 1].ravel(), p[..., 0].ravel()], order=1)
                     .reshape(p.shape[:-1]) for frame, p in zip(frames, px)])


def truth_centrelines(truth):
    line = truth["centreline"]
    n_frames = line["frame"].nunique()
    return line["s_um"].to_numpy()[:101], line[["x_um", "y_um"]].to_numpy().reshape(n_frames, 101, 2)


def cell_frame(truth, points):
    """Lab points (n_frames, n, 2) µm in each frame's cell frame (x1, x2)."""
    frames = truth["frames"]
    base = frames[["base_x_um", "base_y_um"]].to_numpy()[:, None, :]
    heading = frames["heading"].to_numpy()[:, None]
    d = points - base
    return (d[..., 0] * np.cos(heading) + d[..., 1] * np.sin(heading),
            -d[..., 0] * np.sin(heading) + d[..., 1] * np.cos(heading))


def test_same_seed_gives_identical_frames_and_another_seed_other_noise():
    imaging = Imaging(n_frames=6)
    first, truth = render_video(CELL, imaging, seed=11)
    again, truth_again = render_video(CELL, imaging, seed=11)
    other, truth_other = render_video(CELL, imaging, seed=12)
    assert first.dtype == np.uint8 and first.shape == (6, 256, 256)
    np.testing.assert_array_equal(first, again)
    assert truth["centreline"].equals(truth_again["centreline"]) and truth["centreline"].equals(truth_other["centreline"])
    difference = first.astype(float) - other.astype(float)
    assert np.mean(difference != 0) > 0.5 and np.std(difference) > 2.0


def test_centreline_is_the_model_flagellum_of_conserved_length(video):
    _, truth = video
    frames = truth["frames"]
    s, points = truth_centrelines(truth)
    a, k = CELL.amplitude_um, 2 * math.pi / CELL.wavelength_um
    np.testing.assert_allclose(s, np.linspace(0.0, CELL.flagellum_length_um, 101), rtol=0, atol=1e-12)
    np.testing.assert_allclose(frames["t"], np.arange(IMAGING.n_frames) / IMAGING.fps)
    # it starts at the base, which is the body's anterior pole
    np.testing.assert_allclose(points[:, 0], frames[["base_x_um", "base_y_um"]], atol=1e-12)
    pole = frames[["centroid_x_um", "centroid_y_um"]].to_numpy() + 0.5 * CELL.body_length_um * np.column_stack(
        [np.cos(frames["heading"]), np.sin(frames["heading"])])
    np.testing.assert_allclose(pole, frames[["base_x_um", "base_y_um"]], atol=1e-12)
    x1, x2 = cell_frame(truth, points)
    phase = 2 * math.pi * CELL.frequency_hz * frames["t"].to_numpy()[:, None] + CELL.initial_phase
    np.testing.assert_allclose(x2, a * (np.sin(k * x1 + phase) - np.sin(phase)), atol=1e-10)
    for frame in (0, 7, 23):
        def speed(xi):
            return math.sqrt(1 + (a * k * math.cos(k * xi + phase[frame, 0])) ** 2)
        length = quad(speed, 0.0, x1[frame, -1], limit=200, epsabs=1e-13)[0]
        assert length == pytest.approx(CELL.flagellum_length_um, rel=1e-6)
        pieces = [quad(speed, x1[frame, j], x1[frame, j + 1], epsabs=1e-13)[0] for j in range(0, 100, 9)]
        np.testing.assert_allclose(pieces, CELL.flagellum_length_um / 100, rtol=1e-6)


def test_population_cells_stay_inside_the_frame(frame_margin_um):
    cells = draw_population(4, seed=5)
    for i, cell in enumerate(cells):
        imaging = population_imaging(i)
        assert frame_margin_um(cell, imaging) >= FRAME_MARGIN_UM
        t = np.arange(imaging.n_frames) / imaging.fps
        _, points = centreline(cell, t)
        base, heading = placement(cell, t)
        centroid = base - 0.5 * cell.body_length_um * np.column_stack([np.cos(heading), np.sin(heading)])
        a, b = 0.5 * cell.body_length_um, 0.5 * cell.body_width_um
        reach = np.column_stack([np.hypot(a * np.cos(heading), b * np.sin(heading)),
                                 np.hypot(a * np.sin(heading), b * np.cos(heading))])
        left, right, top, bottom = frame_limits_um(imaging)
        low = np.minimum(points.min(axis=1), centroid - reach)
        high = np.maximum(points.max(axis=1), centroid + reach)
        assert np.all(low - (left, top) >= FRAME_MARGIN_UM) and np.all((right, bottom) - high >= FRAME_MARGIN_UM)


def test_flagellum_is_dark_and_about_two_pixels_wide(video, still_video):
    frames, truth = video
    s, points = truth_centrelines(truth)
    shaft = (s > 1.0) & (s < CELL.flagellum_length_um - 0.5)
    background = np.median(frames, axis=(1, 2))
    along = sample(frames, points[:, shaft], IMAGING.um_per_px).mean(axis=1)
    assert np.all(along < 0.85 * background)

    frames, truth = still_video
    _, points = truth_centrelines(truth)
    normal = np.gradient(points, axis=1)[..., ::-1] * (-1.0, 1.0)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    offsets_px = np.linspace(-5.0, 5.0, 81)
    across = points[:, shaft, None, :] + offsets_px[:, None] * IMAGING.um_per_px * normal[:, shaft, None, :]
    profile = np.median(sample(frames, across, IMAGING.um_per_px), axis=(0, 1))
    darkness = np.mean(profile[[0, -1]]) - profile
    above = offsets_px[darkness >= 0.5 * darkness.max()]
    fwhm = above.max() - above.min()
    assert 1.5 <= fwhm <= 3.0


def test_body_is_darker_than_the_flagellum_and_haloed(video):
    frames, truth = video
    s, points = truth_centrelines(truth)
    flagellum = sample(frames, points[:, (s > 1.0)], IMAGING.um_per_px).mean()
    info = truth["frames"]
    centroid = info[["centroid_x_um", "centroid_y_um"]].to_numpy()
    heading = info["heading"].to_numpy()
    e1 = np.column_stack([np.cos(heading), np.sin(heading)])[:, None, :]
    e2 = np.column_stack([-np.sin(heading), np.cos(heading)])[:, None, :]
    a, b = 0.5 * CELL.body_length_um, 0.5 * CELL.body_width_um

    def around(angle, outside_um, scale=1.0):
        """Points at outside_um beyond the body edge (along its normal), or inside it scaled."""
        c, s_ = np.cos(angle), np.sin(angle)
        normal = np.column_stack([b * c, a * s_])
        normal /= np.linalg.norm(normal, axis=1, keepdims=True)
        x1, x2 = scale * a * c + outside_um * normal[:, 0], scale * b * s_ + outside_um * normal[:, 1]
        return centroid[:, None, :] + x1[None, :, None] * e1 + x2[None, :, None] * e2

    inside = np.linspace(0, 2 * math.pi, 60, endpoint=False)
    body = sample(frames, np.concatenate([around(inside, 0.0, f) for f in (0.2, 0.4, 0.6)], axis=1),
                  IMAGING.um_per_px).mean()
    assert body < flagellum - 20
    posterior = np.linspace(0.6 * math.pi, 1.4 * math.pi, 40)  # away from the flagellum
    ring = np.concatenate([around(posterior, d) for d in (0.4, 0.6, 0.8)], axis=1)
    far = np.concatenate([around(posterior, d) for d in (5.0, 5.5, 6.0)], axis=1)
    halo = sample(frames, ring, IMAGING.um_per_px).mean() - sample(frames, far, IMAGING.um_per_px).mean()
    assert halo > 1.0  # ≈ 2.5 levels at halo_strength 0.25


def test_noise_matches_shot_and_read_noise(video):
    frames, _ = video
    corner = frames[:, :40, :40].astype(float)  # 8 µm square, far from the cell
    mean, sd = corner.mean(axis=0), corner.std(axis=0, ddof=1)
    model = np.sqrt(mean / IMAGING.photons_per_level + IMAGING.read_noise ** 2 + 1 / 12)  # + rounding
    # 0.7 % below the model (2026-12-24); the sample SD of 40 frames scatters by about 0.3 %
    assert np.mean(sd) == pytest.approx(np.mean(model), rel=0.02)


def test_illumination_is_a_ramp_of_ten_percent():
    imaging = Imaging(n_frames=8, body_contrast=0.0, flagellum_contrast=0.0)
    frames, _ = render_video(CELL, imaging, seed=4)
    mean = frames.mean(axis=0)
    y, x = np.mgrid[0:256, 0:256]
    design = np.column_stack([np.ones(x.size), x.ravel(), y.ravel()])
    fit = design @ np.linalg.lstsq(design, mean.ravel(), rcond=None)[0]
    # the ramp 2.6e-5 and the mean 4.0e-5 (relative) off (2026-12-24)
    assert (fit.max() - fit.min()) / (fit.max() + fit.min()) == pytest.approx(imaging.illumination_gradient, abs=1e-4)
    assert np.mean(fit) == pytest.approx(imaging.background, rel=1e-4)


def test_motion_blur_spreads_the_beating_tip():
    imaging = Imaging(n_frames=24)
    darkness = []
    for exposure in (0.0, 0.9):
        frames, truth = render_video(CELL, replace(imaging, exposure=exposure), seed=8)
        s, points = truth_centrelines(truth)
        tip = sample(frames, points[:, s > 0.85 * CELL.flagellum_length_um], imaging.um_per_px)
        darkness.append(np.mean(np.median(frames, axis=(1, 2))[:, None] - tip))
    assert darkness[1] < 0.72 * darkness[0]  # 0.65 measured (2026-12-24)


@pytest.fixture(scope="module")
def paper_population():
    """The paper config's population: 126 cells, seed 2019."""
    return draw_population(126, seed=2019)


def test_population_follows_the_paper(paper_population):
    cells = paper_population
    table = population_table(cells, [population_imaging(i) for i in range(126)])
    assert list(table["cell"][:2]) == ["cell_000", "cell_001"]
    assert (table["fps"] == 200).sum() == (table["fps"] == 400).sum() == 63
    assert np.all(table["n_frames"] / table["fps"] == 1.28)
    # the study's Fig. 4a; measured 2026-12-22: means within 0.6 %, SDs within 3.8 % (body length)
    for name, law in PAPER_DISTRIBUTIONS.items():
        assert table[name].mean() == pytest.approx(law.mean, rel=1.5e-2), name
        assert table[name].std() == pytest.approx(law.sd, rel=8e-2), name
    assert (table["wavelength_um"] ** 2 / (4 * math.pi ** 2 * table["amplitude_um"]) >= FLAGELLUM_RADIUS_UM).all()
    for cell in cells:
        assert 2 <= cell.swim_speed_um_s <= 10 and abs(cell.turning_rate) <= 0.5
    assert draw_population(3, seed=2019) == cells[:3]


def _log_normal_pair(correlation, n, seed):
    """(A, λ) µm of n independent draws of the lognormal pair of log correlation ``correlation``."""
    amplitude, wavelength = PAPER_DISTRIBUTIONS["amplitude_um"], PAPER_DISTRIBUTIONS["wavelength_um"]
    rng = np.random.default_rng(seed)
    z = rng.standard_normal((2, n))
    z_wavelength = correlation * z[0] + math.sqrt(1.0 - correlation ** 2) * z[1]
    return (np.exp(amplitude.log_mean + amplitude.log_sd * z[0]),
            np.exp(wavelength.log_mean + wavelength.log_sd * z_wavelength))


def test_the_lognormal_marginals_have_the_studys_mean_and_sd():
    rng = np.random.default_rng(4)
    for name, law in PAPER_DISTRIBUTIONS.items():
        values = np.exp(law.log_mean + law.log_sd * rng.standard_normal(400_000))
        # sampling error of 4e5 draws: 1.5e-3 of the SD for the mean
        assert values.mean() == pytest.approx(law.mean, abs=5e-3 * law.sd), name
        assert values.std() == pytest.approx(law.sd, rel=1e-2), name


def test_the_amplitude_wavelength_correlation_expects_one_folded_cell_in_the_studys_126():
    correlation = AMPLITUDE_WAVELENGTH_LOG_CORRELATION
    n = 2_000_000
    amplitude, wavelength = _log_normal_pair(correlation, n, seed=9)
    folded = np.mean(wavelength ** 2 / (4 * math.pi ** 2 * amplitude) < FLAGELLUM_RADIUS_UM)
    assert folded == pytest.approx(1 / 126, abs=4 * math.sqrt(folded / n))  # 4 binomial SDs
    assert 0.86 < correlation < 0.87
    # independent draws fold a fifth of the cells
    amplitude, wavelength = _log_normal_pair(0.0, n, seed=9)
    assert np.mean(wavelength ** 2 / (4 * math.pi ** 2 * amplitude) < FLAGELLUM_RADIUS_UM) > 0.18
    assert amplitude_wavelength_log_correlation(1e-9) < 1.0  # a law nearly of one bend radius
    for fraction in (0.3, 0.5, 0.9):  # more than independence folds: no positive correlation gives it
        with pytest.raises(ValueError, match=f"no correlation of ln A and ln λ in \\[0, 1\\] puts {fraction:g}"):
            amplitude_wavelength_log_correlation(fraction)


def test_the_conditioned_law_keeps_the_studys_amplitude_and_wavelength():
    """The law given ρ ≥ r, in closed form: with X = ln A and W = ln(ρ/r) jointly normal,
    E[e^(nX) | W ≥ 0] = e^(nμ_X + n²σ_X²/2) Φ((μ_W + n Cov(X, W))/σ_W) / Φ(μ_W/σ_W) (the
    exponential tilt of a normal), and the same for ln λ; the module docstring quotes
    A = 1.765 ± 0.872 and λ = 4.215 ± 1.000 µm."""
    from scipy.special import ndtr

    c = AMPLITUDE_WAVELENGTH_LOG_CORRELATION
    a, w = PAPER_DISTRIBUTIONS["amplitude_um"], PAPER_DISTRIBUTIONS["wavelength_um"]
    mean_w = 2 * w.log_mean - a.log_mean - math.log(4 * math.pi ** 2 * FLAGELLUM_RADIUS_UM)
    sd_w = math.sqrt(4 * w.log_sd ** 2 + a.log_sd ** 2 - 4 * c * w.log_sd * a.log_sd)
    covariances = {"amplitude_um": c * 2 * w.log_sd * a.log_sd - a.log_sd ** 2,
                   "wavelength_um": 2 * w.log_sd ** 2 - c * w.log_sd * a.log_sd}

    def moment(law, covariance, n):
        return (math.exp(n * law.log_mean + 0.5 * n * n * law.log_sd ** 2)
                * ndtr((mean_w + n * covariance) / sd_w) / ndtr(mean_w / sd_w))

    quoted = {"amplitude_um": (1.765, 0.872), "wavelength_um": (4.215, 1.000)}
    for name, law in (("amplitude_um", a), ("wavelength_um", w)):
        mean = moment(law, covariances[name], 1)
        sd = math.sqrt(moment(law, covariances[name], 2) - mean ** 2)
        assert (round(mean, 3), round(sd, 3)) == quoted[name]
        # the study's mean ± SD: measured 0.3 % (A's mean) and 0.6 % (A's SD) off at most
        assert mean == pytest.approx(law.mean, rel=6e-3) and sd == pytest.approx(law.sd, rel=1.2e-2)


def test_every_flagellum_of_the_paper_sample_clears_its_body(paper_population):
    """The module docstring's argument, on the paper's 32 simulated cells: a base gap of the
    mesh rule's keeps every flagellum vertex out of the body over a beat, at any bend."""
    rule = MeshRule(band_length_per_bend_radius=8.0, min_bend_radius_per_flagellum_radius=1.0, max_bands=10 ** 6,
                    min_bands=6, body_subdivisions=1, swimming_speed_tolerance=None)
    for cell in paper_population[:32]:
        swimmer = measured_promastigote(MeasuredCell(**beat_parameters(cell)), rule)
        assert swimmer.morphology.flagellum_base_gap <= 0.03


def test_ffv1_round_trip_is_lossless(video, tmp_path):
    frames, _ = video
    write_avi(tmp_path / "cell.avi", frames, IMAGING.fps)
    np.testing.assert_array_equal(read_video(tmp_path / "cell.avi"), frames)
