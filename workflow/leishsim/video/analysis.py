"""Beat parameters of one cell from its video: good frames, Fourier spectrum, sine fit.

- Bad frames (Walker & Wheeler's criterion): tracking failed, or the traced flagellum or
  body length is more than ``length_tolerance`` (relative) from the video's median; the
  longest run of frames with no more than ``MAX_GAP`` bad frames in a row is analysed.
- Frequency: the transverse displacement x2(s, t) (µm, cell frame) at fixed arclengths s
  (µm from the base) along the flagellum, not the tangent angle; each series less its
  mean and Hann-windowed, power P(f, s) = |Σ_t w_t (x2(s, t) − ⟨x2(s)⟩) e^(−2πi f t)|²
  (µm²). The power summed over s peaks at the dominant frequency, refined between bins
  by a parabola through the log power (exact for a Gaussian peak, the Hann window's
  near-Gaussian main lobe: error ≪ a bin). Bad frames inside the run are interpolated
  in time, so the series keep the video's frame rate.
- Wavelength and amplitude against x1 (not along arclength): each good frame's waveform
  is fitted by least squares with the beat of the virtual promastigote
  (:meth:`leishsim.swimmer.beat.Beat.displacement`, Walker et al. 2019, eq. 6) shifted
  by a base offset d, x2 = A [sin(k x1 + φ) − sin φ] + d: d takes up the traced base's
  distance from the beat's axis; λ = 2π/k and A are the medians over the run.
- Lengths: the flagellum and body lengths are the medians of the traced lengths over
  the run's good frames.
- Blur: unless the settings fix it, the flagellum's image width σ_l (µm) is measured once
  per video by scale selection (:func:`leishsim.video.track.line_scale_um`) and every frame
  is traced at it; it is reported as ``flagellum_blur_um``.
- Uncertainty of each parameter (``<parameter>_se``, its units): for λ, A and the two
  lengths the standard error of the run's median estimated from whole beats, SD of the
  per-beat medians / √(beats) (:func:`per_beat_standard_error`; frames within a beat are
  correlated, beats are nearly independent); for the frequency |f₁ − f₂|/2 of the
  dominant frequencies f₁, f₂ of the run's two halves, the standard error of their mean,
  which bounds that of the whole run's estimate from above.

The spectrum and the fits are kept in the BeatAnalysis and stored by the tracking job as
tables (:func:`tracking_tables`), so the figures show the data the parameters came from.
"""

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from numba import njit
from scipy.optimize import minimize_scalar

from leishsim.video.io import read_video
from leishsim.video.track import ARCLENGTH_STEP_UM, TrackingSettings, line_scale_um, track_frame

MIN_FRAMES = 64
#: a frame whose traced flagellum or body length is this far from the median is bad: the
#: faint, motion-blurred tip makes the traced length vary by ±10 % over a beat
LENGTH_TOLERANCE = 0.2
#: bad frames in a row allowed inside an analysed run (bridged by interpolation in time)
MAX_GAP = 2
#: the columns of a fits table after ``frame`` and ``fitted``: the sine fit's A (µm),
#: k (rad/µm), φ (rad), base offset d (µm) and its rms residual (µm), in BeatAnalysis.fits's order
FIT_PARAMETERS = ("amplitude_um", "wavenumber_rad_per_um", "phase_rad", "offset_um", "rms_um")
#: the columns that fix the row order of each table of :func:`tracking_tables` (for ``sort_by``)
TABLE_ORDER = {"waveform": ["frame", "index"], "spectrum": ["frequency_hz", "arclength_um"], "fits": ["frame"]}


@dataclass(frozen=True)
class BeatAnalysis:
    """Beat parameters (Hz, µm) and quality figures of one video, with the data behind them.

    spectrum: (frequencies (F,) Hz, arclengths (J,) µm, power (F, J) µm²), the spectrum of
    x2 from which ``frequency_hz`` was taken; fitted: (run_length,) bool, the frames of the
    run that were good, hence fitted (the others were bridged in time for the spectrum);
    waveforms: list of the fitted frames' (k, 2) cell-frame waveforms (x1, x2), µm; fits:
    (n_fitted, 5) their sine fits, columns as FIT_PARAMETERS.
    """

    frequency_hz: float
    wavelength_um: float
    amplitude_um: float
    flagellum_length_um: float
    body_length_um: float
    good_fraction: float
    run_start: int
    run_length: int
    fit_rms_um: float
    spectral_prominence: float
    frequency_se_hz: float
    wavelength_se_um: float
    amplitude_se_um: float
    flagellum_length_se_um: float
    body_length_se_um: float
    flagellum_blur_um: float
    spectrum: tuple
    fitted: np.ndarray
    waveforms: list
    fits: np.ndarray

    PARAMETERS = ("frequency_hz", "wavelength_um", "amplitude_um", "flagellum_length_um", "body_length_um",
                  "good_fraction", "run_start", "run_length", "fit_rms_um", "spectral_prominence",
                  "frequency_se_hz", "wavelength_se_um", "amplitude_se_um", "flagellum_length_se_um",
                  "body_length_se_um", "flagellum_blur_um")

    def parameters(self):
        """The scalar results as a dict (for tables)."""
        return {name: getattr(self, name) for name in self.PARAMETERS}

    @property
    def frames(self):
        """The video's frame numbers of the analysed run, (run_length,) int."""
        return np.arange(self.run_start, self.run_start + self.run_length)


def analyse_video(path, *, fps, um_per_px, settings=TrackingSettings(), min_frames=MIN_FRAMES,
                  length_tolerance=LENGTH_TOLERANCE):
    """Track every frame of the video at ``path`` and measure its beat; see the module docstring.

    Raises VideoError for a video that cannot be read or is shorter than ``min_frames``,
    and ValueError naming the file if fewer than ``min_frames`` consecutive frames track.
    """
    frames = read_video(path, min_frames=min_frames)
    if settings.ridge_scale_um is None:
        try:
            settings = replace(settings, ridge_scale_um=line_scale_um(frames, um_per_px, settings))
        except ValueError as error:
            raise TrackingFailure(f"{path}: {error}") from None
    traces = [track_frame(frame, um_per_px, settings) for frame in frames]
    start, length = longest_good_run(traces, length_tolerance)
    if length < min_frames:
        raise TrackingFailure(f"{path}: the longest run of tracked frames has {length} frames, "
                              f"fewer than {min_frames}")
    return analyse_traces(traces[start:start + length], fps, start=start, tolerance=length_tolerance,
                          good_fraction=float(good_frames(traces, length_tolerance).mean()),
                          blur_um=settings.ridge_scale_um)


class TrackingFailure(ValueError):
    """The video was read but too few frames could be tracked to measure a beat."""


def good_frames(traces, tolerance):
    """Whether each frame tracked with lengths within ``tolerance`` of the medians, (n,) bool."""
    ok = np.array([t.ok for t in traces])
    if not ok.any():
        return ok
    for lengths in (np.array([t.flagellum_length for t in traces]), np.array([t.body_length for t in traces])):
        median = np.median(lengths[ok])
        ok &= np.abs(lengths - median) <= tolerance * median
    return ok


def longest_good_run(traces, tolerance, max_gap=MAX_GAP):
    """(start, length) of the longest run of frames, beginning and ending with good frames,
    with at most ``max_gap`` bad frames in a row inside it."""
    good = np.flatnonzero(good_frames(traces, tolerance))
    if len(good) == 0:
        return 0, 0
    breaks = np.flatnonzero(np.diff(good) > max_gap + 1)
    starts = np.concatenate([[0], breaks + 1])
    stops = np.concatenate([breaks, [len(good) - 1]])
    lengths = good[stops] - good[starts] + 1
    best = int(np.argmax(lengths))
    return int(good[starts[best]]), int(lengths[best])


def analyse_traces(traces, fps, *, start=0, good_fraction=1.0, tolerance=LENGTH_TOLERANCE, blur_um=np.nan):
    """Beat parameters from a run of frames (list of FrameTrace) whose bad frames are
    isolated: their waveform is interpolated in time for the spectrum and left out of
    the fits and lengths. ``blur_um``: the ridge scale the frames were traced at, reported."""
    good = good_frames(traces, tolerance)
    usable = [t for t, g in zip(traces, good) if g]
    shortest = min(len(t.waveform) for t in usable)
    times = np.flatnonzero(good)
    x2_good = np.array([t.waveform[:shortest, 1] for t in usable])
    x2 = np.column_stack([np.interp(np.arange(len(traces)), times, x2_good[:, j]) for j in range(shortest)])
    arclengths = ARCLENGTH_STEP_UM * np.arange(shortest)
    frequency, frequencies, power, prominence = dominant_frequency(x2, fps)
    half = len(traces) // 2
    halves = [dominant_frequency(part, fps)[0] for part in (x2[:half], x2[half:])]
    fits = np.array([fit_sine(t.waveform[:, 0], t.waveform[:, 1]) for t in usable])
    per_frame = {"wavelength_um": 2 * np.pi / fits[:, 1], "amplitude_um": np.abs(fits[:, 0]),
                 "flagellum_length_um": np.array([t.flagellum_length for t in usable]),
                 "body_length_um": np.array([t.body_length for t in usable])}
    frames_per_beat = fps / frequency
    return BeatAnalysis(
        frequency_hz=frequency,
        **{name: float(np.median(values)) for name, values in per_frame.items()},
        good_fraction=float(good_fraction), run_start=int(start), run_length=len(traces),
        fit_rms_um=float(np.median(fits[:, 4])), spectral_prominence=prominence,
        frequency_se_hz=0.5 * abs(halves[0] - halves[1]),
        **{name.replace("_um", "_se_um"): per_beat_standard_error(values, times, frames_per_beat)
           for name, values in per_frame.items()},
        flagellum_blur_um=float(blur_um),
        spectrum=(frequencies, arclengths, power), fitted=good, waveforms=[t.waveform for t in usable], fits=fits,
    )


def per_beat_standard_error(values, frames, frames_per_beat):
    """Standard error of the median of a per-frame quantity over a run, from whole beats.

    ``values`` (n,) at ``frames`` (n,) (frame numbers, increasing); the frames are cut into
    beats of ``frames_per_beat`` frames from the first, the median taken within each beat
    that has at least half its frames, and the result is SD(ddof 1) of those medians / √beats.
    NaN with fewer than two such beats.
    """
    beats = np.floor((np.asarray(frames) - frames[0]) / frames_per_beat).astype(int)
    medians = [np.median(values[beats == beat]) for beat in np.unique(beats)
               if np.count_nonzero(beats == beat) >= 0.5 * frames_per_beat]
    if len(medians) < 2:
        return float("nan")
    return float(np.std(medians, ddof=1) / np.sqrt(len(medians)))


def dominant_frequency(series, fps):
    """Dominant frequency (Hz) of the columns of ``series`` (T, J) and the spectrum.

    power[f, j] = |Σ_t w_t (series[t, j] − mean_t series[:, j]) e^(−2πi f t / fps)|² with
    w the Hann window, in the units of ``series`` squared. Returns (frequency,
    frequencies (F,), power (F, J), prominence) as :func:`spectral_peak`.
    """
    T = len(series)
    detrended = series - series.mean(axis=0)
    window = np.hanning(T)[:, None]
    power = np.abs(np.fft.rfft(detrended * window, axis=0)) ** 2
    frequencies = np.fft.rfftfreq(T, 1.0 / fps)
    frequency, prominence = spectral_peak(frequencies, power)
    return frequency, frequencies, power, prominence


def spectral_peak(frequencies, power):
    """(frequency (Hz), prominence) of the peak of the power summed over arclength.

    ``frequencies`` (F,): the equally spaced bins from 0 Hz; ``power`` (F, J). The peak
    bin above 1 Hz is refined by a parabola through the log power of it and its
    neighbours; prominence is the summed power there over its median above 1 Hz.
    """
    total = power.sum(axis=1)
    total[frequencies < 1.0] = 0.0  # drift, not beat
    k = int(np.argmax(total))
    if 0 < k < len(total) - 1:
        a, b, c = np.log(total[k - 1:k + 2])
        shift = 0.5 * (a - c) / (a - 2 * b + c)
    else:
        shift = 0.0
    frequency = frequencies[k] + shift * (frequencies[1] - frequencies[0])
    prominence = float(total[k] / np.median(total[frequencies >= 1.0]))
    return float(frequency), prominence


def fit_sine(x1, x2, wavelengths=(1.0, 30.0)):
    """Least-squares x2 = A [sin(k x1 + φ) − sin φ] + d: returns (A, k, φ, d, rms).

    The model is the beat's displacement (:class:`~leishsim.swimmer.beat.Beat` with A and
    λ = 2π/k) plus a base offset d. Written A sin(k x1 + φ) + c, c = d − A sin φ, it is
    linear in (A cos φ, A sin φ, c) for each k; k is found by a scan of wavelengths in
    ``wavelengths`` (µm) and refined by Brent's method.
    """
    x1, x2 = np.ascontiguousarray(x1, dtype=float), np.ascontiguousarray(x2, dtype=float)
    grid = 2 * np.pi / np.geomspace(wavelengths[1], wavelengths[0], 120)
    values = _sine_fits(x1, x2, grid)[1]
    best = int(np.argmin(values))
    bracket = (grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)])
    k = minimize_scalar(lambda k: _sine_fits(x1, x2, np.array([k]))[1][0], bounds=bracket, method="bounded",
                        options={"xatol": 1e-10}).x
    (a, b, c), residual = (value[0] for value in _sine_fits(x1, x2, np.array([k])))
    return np.hypot(a, b), k, np.arctan2(b, a), c + b, np.sqrt(residual / len(x1))


@njit(cache=True)
def _sine_fits(x1, x2, wavenumbers):
    """The least-squares (A cos φ, A sin φ, c) of x2 ≈ A sin(k x1 + φ) + c at each k, and the
    residual sum of squares: (K, 3) and (K,). Each k's 3 × 3 normal equations are solved by
    Gaussian elimination with partial pivoting, in a compiled loop: the scan over 120
    wavenumbers and the Brent steps of every frame made this a tenth of the tracker's time
    in NumPy."""
    n = x1.shape[0]
    coefficients = np.empty((wavenumbers.shape[0], 3))
    residuals = np.empty(wavenumbers.shape[0])
    design = np.empty((n, 3))
    for index in range(wavenumbers.shape[0]):
        for point in range(n):
            phase = wavenumbers[index] * x1[point]
            design[point, 0], design[point, 1], design[point, 2] = np.sin(phase), np.cos(phase), 1.0
        system = np.zeros((3, 4))  # the normal equations' matrix, then their right-hand side
        for point in range(n):
            for i in range(3):
                for j in range(3):
                    system[i, j] += design[point, i] * design[point, j]
                system[i, 3] += design[point, i] * x2[point]
        for column in range(3):
            pivot = column + np.argmax(np.abs(system[column:, column]))
            for j in range(4):
                system[column, j], system[pivot, j] = system[pivot, j], system[column, j]
            for row in range(column + 1, 3):
                factor = system[row, column] / system[column, column]
                for j in range(column, 4):
                    system[row, j] -= factor * system[column, j]
        for row in range(2, -1, -1):
            value = system[row, 3]
            for j in range(row + 1, 3):
                value -= system[row, j] * coefficients[index, j]
            coefficients[index, row] = value / system[row, row]
        total = 0.0
        for point in range(n):
            misfit = -x2[point]
            for i in range(3):
                misfit += design[point, i] * coefficients[index, i]
            total += misfit * misfit
        residuals[index] = total
    return coefficients, residuals


def tracking_tables(analysis):
    """The tables a tracking job stores beside its parameters, as {name: DataFrame}.

    - ``waveform``: one row per point of each fitted frame's waveform: frame (the video's
      frame number), index (from the base, ARCLENGTH_STEP_UM apart), x1_um, x2_um;
    - ``spectrum``: BeatAnalysis.spectrum in long form, one row per (frequency, arclength):
      frequency_hz, arclength_um, power_um2, sorted by frequency then arclength;
    - ``fits``: one row per frame of the analysed run: frame, fitted (False for a bad frame
      bridged in time, whose fit columns are NaN), then FIT_PARAMETERS.

    ``analysis`` None (the video did not track) gives the same tables with no rows.
    """
    if analysis is None:
        frames, fitted, waveforms = np.empty(0, np.int64), np.empty(0, bool), []
        frequencies, arclengths, power = np.empty(0), np.empty(0), np.empty((0, 0))
        fits = np.empty((0, len(FIT_PARAMETERS)))
    else:
        frames, fitted, waveforms = analysis.frames, analysis.fitted, analysis.waveforms
        (frequencies, arclengths, power), fits = analysis.spectrum, analysis.fits
    points = np.concatenate([np.empty((0, 2)), *waveforms])
    waveform = pd.DataFrame({
        "frame": np.repeat(frames[fitted], [len(w) for w in waveforms]).astype(np.int64),
        "index": np.concatenate([np.empty(0, np.int64), *(np.arange(len(w)) for w in waveforms)]),
        "x1_um": points[:, 0], "x2_um": points[:, 1]})
    F, J = power.shape
    spectrum = pd.DataFrame({"frequency_hz": np.repeat(frequencies, J), "arclength_um": np.tile(arclengths, F),
                             "power_um2": power.ravel()})
    values = np.full((len(frames), len(FIT_PARAMETERS)), np.nan)
    values[fitted] = fits
    fit_table = pd.DataFrame({"frame": frames.astype(np.int64), "fitted": fitted,
                              **dict(zip(FIT_PARAMETERS, values.T))})
    return {"waveform": waveform, "spectrum": spectrum, "fits": fit_table}


def waveforms_from_table(table):
    """{frame: (k, 2) cell-frame waveform (x1, x2), µm} from a waveform table."""
    return {int(frame): group.sort_values("index")[["x1_um", "x2_um"]].to_numpy()
            for frame, group in table.groupby("frame")}


def spectrum_from_table(table):
    """(frequencies (F,) Hz, arclengths (J,) µm, power (F, J) µm²) from a spectrum table,
    the inverse of its making in :func:`tracking_tables`; refuses an incomplete grid."""
    frequencies, arclengths = np.unique(table["frequency_hz"]), np.unique(table["arclength_um"])
    if len(table) != len(frequencies) * len(arclengths):
        raise ValueError(f"a spectrum table of {len(table)} rows is not a grid of {len(frequencies)} "
                         f"frequencies by {len(arclengths)} arclengths")
    ordered = table.sort_values(["frequency_hz", "arclength_um"], kind="stable")
    return frequencies, arclengths, ordered["power_um2"].to_numpy().reshape(len(frequencies), len(arclengths))


def fits_from_table(table):
    """(frames (n,), fits (n, 5)) of the fitted rows of a fits table, by frame; the fit
    columns as FIT_PARAMETERS (µm, rad/µm, rad, µm, µm)."""
    rows = table[table["fitted"]].sort_values("frame")
    return rows["frame"].to_numpy(), rows[list(FIT_PARAMETERS)].to_numpy()
