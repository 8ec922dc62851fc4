"""Video I/O refusals, the sine fit, the spectral peak, tracking of one synthetic frame, and
the spectrum and fits a tracking job stores."""

import cv2
import numpy as np
import pytest

from leishsim.io import read_table, write_table
from leishsim.swimmer.beat import Beat
from leishsim.video.analysis import (
    FIT_PARAMETERS,
    TABLE_ORDER,
    TrackingFailure,
    _sine_fits,
    analyse_video,
    analyse_traces,
    dominant_frequency,
    fit_sine,
    fits_from_table,
    per_beat_standard_error,
    spectral_peak,
    spectrum_from_table,
    tracking_tables,
    waveforms_from_table,
)
from leishsim.io import DamagedFile
from leishsim.video.io import DamagedVideo, VideoError, read_video, tiff_page_count, write_avi
from leishsim.video.synth import CellParameters, Imaging, render_video
from leishsim.video.track import ARCLENGTH_STEP_UM, FrameTrace, track_frame


def test_unreadable_empty_and_short_videos_are_refused_by_name(tmp_path):
    with pytest.raises(VideoError, match="missing.avi: no such video"):
        read_video(tmp_path / "missing.avi")
    (tmp_path / "notes.txt").write_text("x")
    with pytest.raises(VideoError, match="notes.txt: not a video"):
        read_video(tmp_path / "notes.txt")
    (tmp_path / "broken.avi").write_bytes(b"not a video at all")
    with pytest.raises(VideoError, match="broken.avi"):
        read_video(tmp_path / "broken.avi")
    write_avi(tmp_path / "short.avi", np.zeros((3, 16, 16), np.uint8), fps=200)
    with pytest.raises(VideoError, match="short.avi: the video has 3 frames, fewer than the 64"):
        read_video(tmp_path / "short.avi", min_frames=64)


def test_a_video_without_a_cell_is_not_analysed_and_says_why(tmp_path):
    # readable videos of an empty field: a tracking outcome (TrackingFailure) naming the
    # file, not a crash; with no darkness at all, not even the flagellum's blur is measurable
    write_avi(tmp_path / "blank.avi", np.full((64, 64, 64), 170, np.uint8), fps=200)
    with pytest.raises(TrackingFailure, match="blank.avi: no frame shows a cell body with a flagellum beside it"):
        analyse_video(tmp_path / "blank.avi", fps=200, um_per_px=0.25)
    rng = np.random.default_rng(1)
    noise = np.clip(170 + 3 * rng.standard_normal((64, 64, 64)), 0, 255).astype(np.uint8)
    write_avi(tmp_path / "noise.avi", noise, fps=200)
    with pytest.raises(TrackingFailure, match="noise.avi: the longest run of tracked frames"):
        analyse_video(tmp_path / "noise.avi", fps=200, um_per_px=0.25)


def _cut(path, fraction):
    data = path.read_bytes()
    cut = path.with_name(f"cut_{fraction}_{path.name}")
    cut.write_bytes(data[:int(len(data) * fraction)])
    return cut


def test_a_video_cut_short_is_refused_as_damaged_with_its_unreadable_frames(tmp_path):
    """A copy cut to half its bytes decodes 127 of its 256 frames; analysed, it would give the
    cell the numbers of half a video. Cut to 1 % (less than a frame of noise), it is damaged,
    not merely short or empty."""
    frames = np.random.default_rng(2).integers(0, 256, size=(256, 48, 64)).astype(np.uint8)
    write_avi(tmp_path / "cell.avi", frames, fps=200)
    assert read_video(tmp_path / "cell.avi").shape == frames.shape
    with pytest.raises(DamagedVideo, match=r"cut_0.5_cell.avi: damaged: frames 128–256 of 256 unreadable"):
        read_video(_cut(tmp_path / "cell.avi", 0.5), min_frames=64)
    with pytest.raises(DamagedVideo, match=r"cut_0.01_cell.avi: damaged: frames 1–256 of 256 unreadable: the file is "
                                           r"cut \(its RIFF chunk at byte 0 runs to byte \d+, the file ends at byte \d+\)"):
        read_video(_cut(tmp_path / "cell.avi", 0.01), min_frames=64)
    # a whole file whose frames do not all decode is refused, but not called cut
    data = bytearray((tmp_path / "cell.avi").read_bytes())
    data[len(data) // 2:len(data) // 2 + 20000] = bytes(20000)
    (tmp_path / "overwritten.avi").write_bytes(bytes(data))
    with pytest.raises(VideoError, match=r"overwritten.avi: \d+ of the 256 frames its header lists decode, though "
                                         r"the file is whole") as error:
        read_video(tmp_path / "overwritten.avi")
    assert not isinstance(error.value, DamagedVideo)
    assert cv2.imwritemulti(str(tmp_path / "cell.tif"), list(frames))
    assert tiff_page_count(tmp_path / "cell.tif") == 256 and len(read_video(tmp_path / "cell.tif")) == 256
    with pytest.raises(DamagedVideo, match=r"cut_0.5_cell.tif: damaged: frames after 12\d unreadable: the file is cut"):
        read_video(_cut(tmp_path / "cell.tif", 0.5))
    # a damaged video is a VideoError for the video's readers, and a DamagedFile for the job runner
    assert issubclass(DamagedVideo, VideoError) and issubclass(DamagedVideo, DamagedFile)


def test_tiff_pages_are_counted_along_their_chain_and_a_loop_is_damage(tmp_path):
    """A BigTIFF (8-byte offsets) of two empty directories, and a classic TIFF whose last
    directory points back at its first."""
    big = tmp_path / "big.tif"
    big.write_bytes(b"II" + (43).to_bytes(2, "little") + (8).to_bytes(2, "little") + bytes(2)
                    + (16).to_bytes(8, "little") + bytes(8) + (32).to_bytes(8, "little") + bytes(16))
    assert tiff_page_count(big) == 2
    path = tmp_path / "loop.tif"
    assert cv2.imwritemulti(str(path), [np.zeros((4, 4), np.uint8)] * 2)
    data = bytearray(path.read_bytes())
    first = int.from_bytes(data[4:8], "little")
    second = int.from_bytes(data[first + 2 + 12 * int.from_bytes(data[first:first + 2], "little"):][:4], "little")
    link = second + 2 + 12 * int.from_bytes(data[second:second + 2], "little")
    data[link:link + 4] = first.to_bytes(4, "little")
    path.write_bytes(bytes(data))
    with pytest.raises(DamagedVideo, match="loop.tif: damaged: its chain of pages loops back after page 2"):
        tiff_page_count(path)
    (tmp_path / "text.tif").write_text("not an image")
    with pytest.raises(VideoError, match="text.tif: not a TIFF file"):
        read_video(tmp_path / "text.tif")


def test_a_16_bit_tiff_stack_is_read_frame_exactly(tmp_path):
    rng = np.random.default_rng(0)
    stack = rng.integers(1000, 60000, size=(5, 12, 10)).astype(np.uint16)
    path = tmp_path / "stack.tif"
    assert cv2.imwritemulti(str(path), list(stack))
    frames = read_video(path)
    assert frames.shape == (5, 12, 10) and frames.dtype == np.uint8
    # one linear map for the whole stack, so frame-to-frame contrast is kept
    scaled = (stack.astype(float) - stack.min()) * 255.0 / (stack.max() - stack.min())
    assert np.max(np.abs(frames - scaled)) <= 0.5 + 1e-9


def test_sine_fit_recovers_the_single_sine_beat_against_x1():
    x1 = np.linspace(0.0, 7.0, 120)
    A, k, phase = 1.77, 2 * np.pi / 4.21, 0.9
    x2 = A * (np.sin(k * x1 + phase) - np.sin(phase))
    amplitude, wavenumber, fitted_phase, offset, rms = fit_sine(x1, x2 + 0.3)
    assert amplitude == pytest.approx(A, rel=1e-8)
    assert wavenumber == pytest.approx(k, rel=1e-8)
    assert fitted_phase == pytest.approx(phase, abs=1e-6) and offset == pytest.approx(0.3, abs=1e-6)
    assert rms < 1e-6
    model = Beat(amplitude=amplitude, wavelength=2 * np.pi / wavenumber).displacement(x1, fitted_phase) + offset
    np.testing.assert_allclose(model, x2 + 0.3, rtol=0, atol=1e-6)


def test_each_wavenumbers_sine_fit_is_the_least_squares_solution():
    rng = np.random.default_rng(5)
    x1 = np.sort(rng.uniform(0.0, 8.0, 70))
    x2 = 1.3 * np.sin(1.7 * x1 + 0.4) + 0.2 + rng.normal(0.0, 0.2, len(x1))
    wavenumbers = np.array([0.3, 1.0, 1.7, 4.0, 9.0])
    coefficients, residuals = _sine_fits(x1, x2, wavenumbers)
    for k, fitted, residual in zip(wavenumbers, coefficients, residuals):
        design = np.column_stack([np.sin(k * x1), np.cos(k * x1), np.ones_like(x1)])
        expected, (expected_residual,), _, _ = np.linalg.lstsq(design, x2, rcond=None)
        np.testing.assert_allclose(fitted, expected, rtol=1e-10, atol=1e-12)
        assert residual == pytest.approx(expected_residual, rel=1e-10)


def test_spectral_peak_is_refined_between_bins():
    fps, frames = 200.0, 256
    t = np.arange(frames) / fps
    series = np.column_stack([np.sin(2 * np.pi * 31.4 * t + s) for s in np.linspace(0, 3, 12)])
    frequency, *_ = dominant_frequency(series, fps)
    assert abs(frequency / 31.4 - 1) < 2e-3  # the bin is 0.78 Hz, 2.5 % of the frequency


def test_a_synthetic_frame_is_traced_in_the_cell_frame():
    cell, imaging = CellParameters(), Imaging(n_frames=1)
    frames, truth = render_video(cell, imaging, seed=3)
    trace = track_frame(frames[0], imaging.um_per_px)
    assert trace.ok
    frame = truth["frames"].iloc[0]
    centroid = np.array([frame.centroid_x_um, frame.centroid_y_um])
    base = np.array([frame.base_x_um, frame.base_y_um])
    assert np.linalg.norm(trace.centroid - centroid) < 0.2  # µm: one pixel
    assert np.linalg.norm(trace.base - base) < 0.6
    assert abs(trace.flagellum_length / cell.flagellum_length_um - 1) < 0.1
    # the waveform starts at the base, with x1 along the body axis
    np.testing.assert_allclose(trace.waveform[0], 0.0, atol=1e-12)
    assert trace.waveform[-1, 0] > 0.3 * cell.flagellum_length_um


FPS, BEAT_HZ, WAVELENGTH_UM, AMPLITUDE_UM = 200.0, 18.7, 8.0, 1.5
#: frames of the run that fail to track, bridged in time for the spectrum
BAD = (17, 40, 41)


def _beating_run(frames=100):
    """Traces of a run of the single-sine beat x2 = A[sin(k s + ωt) − sin(ωt)] along a
    flagellum straight in x1 (so x1 = s), with the frames BAD failed."""
    s = ARCLENGTH_STEP_UM * np.arange(60)
    traces = []
    for n in range(frames):
        if n in BAD:
            traces.append(FrameTrace(False))
            continue
        phase = 2 * np.pi * BEAT_HZ * n / FPS
        x2 = AMPLITUDE_UM * (np.sin(2 * np.pi * s / WAVELENGTH_UM + phase) - np.sin(phase))
        traces.append(FrameTrace(True, body_length=10.0, flagellum_length=s[-1], waveform=np.column_stack([s, x2])))
    return traces


def _stored(table, name, tmp_path):
    write_table(table, tmp_path / f"{name}.parquet", parameters={"fps": FPS}, sort_by=TABLE_ORDER[name])
    return read_table(tmp_path / f"{name}.parquet")[0]


def test_the_stored_spectrum_is_the_one_the_frequency_was_measured_from(tmp_path):
    analysis = analyse_traces(_beating_run(), FPS, start=7)
    stored = spectrum_from_table(_stored(tracking_tables(analysis)["spectrum"], "spectrum", tmp_path))
    for read, kept in zip(stored, analysis.spectrum):
        np.testing.assert_array_equal(read, kept)
    frequencies, arclengths, power = stored
    # the whole run, its bad frames bridged: the frame rate kept, no frames closed up
    np.testing.assert_array_equal(frequencies, np.fft.rfftfreq(analysis.run_length, 1 / FPS))
    assert spectral_peak(frequencies, power)[0] == analysis.parameters()["frequency_hz"]
    assert analysis.frequency_hz == pytest.approx(BEAT_HZ, rel=4e-3)  # 1.5e-3 (2026-12-24)
    assert arclengths[1] == ARCLENGTH_STEP_UM and power.shape == (len(frequencies), 60)


def test_the_fits_table_has_a_row_per_analysed_frame_and_pairs_with_the_waveforms(tmp_path):
    analysis = analyse_traces(_beating_run(), FPS, start=7)
    tables = {name: _stored(table, name, tmp_path) for name, table in tracking_tables(analysis).items()}
    fits = tables["fits"]
    assert len(fits) == analysis.run_length
    np.testing.assert_array_equal(fits["frame"], 7 + np.arange(analysis.run_length))
    np.testing.assert_array_equal(np.flatnonzero(~fits["fitted"]), BAD)
    assert fits.loc[~fits["fitted"], list(FIT_PARAMETERS)].isna().all().all()
    frames, parameters = fits_from_table(fits)
    np.testing.assert_array_equal(parameters, analysis.fits)
    assert np.median(np.abs(parameters[:, 0])) == analysis.amplitude_um == pytest.approx(AMPLITUDE_UM, rel=1e-6)
    shapes = waveforms_from_table(tables["waveform"])
    assert list(shapes) == list(frames)
    for shape, waveform in zip([shapes[frame] for frame in frames], analysis.waveforms):
        np.testing.assert_array_equal(shape, waveform)


def test_a_video_that_did_not_track_stores_empty_tables_with_the_same_columns():
    analysis = analyse_traces(_beating_run(), FPS)
    for name, empty in tracking_tables(None).items():
        table = tracking_tables(analysis)[name]
        assert empty.empty and list(empty.columns) == list(table.columns), name
        assert list(empty.dtypes) == list(table.dtypes), name


def test_the_per_beat_standard_error_is_the_spread_of_whole_beats_over_their_root_count():
    frames_per_beat = 6.4
    frames = np.arange(3, 3 + 64)  # ten whole beats from frame 3 (the run's start)
    beat_values = np.array([1.0, 1.3, 0.8, 1.1, 0.9, 1.2, 1.0, 0.7, 1.4, 1.05])
    beat_of_frame = np.floor((frames - 3) / frames_per_beat).astype(int)
    values = beat_values[beat_of_frame] + 1e-9 * np.sin(frames)  # the within-beat scatter leaves the medians
    expected = np.std(beat_values, ddof=1) / np.sqrt(10)
    assert per_beat_standard_error(values, frames, frames_per_beat) == pytest.approx(expected, rel=1e-6)
    # a beat short of half its frames is left out (16 frames: the third beat has 3 of 6.4),
    # and under two beats there is no estimate
    def first(n):
        return per_beat_standard_error(values[:n], frames[:n], frames_per_beat)

    assert first(16) == pytest.approx(np.std(beat_values[:2], ddof=1) / np.sqrt(2), rel=1e-6)
    assert first(17) == pytest.approx(np.std(beat_values[:3], ddof=1) / np.sqrt(3), rel=1e-6)
    assert np.isnan(first(9))


def test_each_measured_parameter_carries_a_standard_error():
    analysis = analyse_traces(_beating_run(), FPS, start=7).parameters()
    # a noiseless beat of fixed shape: every error is that of the fit's tolerance, the
    # frequency's a small part of a bin
    for name in ("wavelength_um", "amplitude_um", "flagellum_length_um", "body_length_um"):
        error = analysis[name.replace("_um", "_se_um")]
        assert 0.0 <= error < 1e-8 * analysis[name], name
    assert 0.0 <= analysis["frequency_se_hz"] < 1.5e-3 * analysis["frequency_hz"]  # 6.2e-4 (2026-12-24)
