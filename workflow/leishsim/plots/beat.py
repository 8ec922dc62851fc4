"""Figures of the flagellar beat from video: frames (Fig. 1), spectrum and model (Fig. 4)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from leishsim.swimmer.beat import Beat  # noqa: E402


def plot_video_frames(confined, bulk_montage, *, um_per_px, bulk_um_per_px):
    """Fig. 1: two confined phase-contrast frames and a dark-field montage of a bulk cell.

    ``confined``: two uint8 frames; ``bulk_montage``: one uint8 image. Scale bars 10 µm.
    """
    figure, axes = plt.subplots(1, 3, figsize=(7.0, 2.6), gridspec_kw={"width_ratios": [1, 1, 1.2]})
    for ax, image, scale, label in zip(axes, [*confined, bulk_montage], [um_per_px, um_per_px, bulk_um_per_px],
                                       "abc"):
        ax.imshow(image, cmap="gray", vmin=0, vmax=255, interpolation="nearest")
        bar = 10.0 / scale
        h, w = image.shape
        colour = "w" if image.mean() < 100 else "k"
        ax.plot([w - bar - 0.05 * w, w - 0.05 * w], [0.92 * h] * 2, color=colour, lw=2.5)
        ax.set_title(f"({label})", fontsize=9)
        ax.set_axis_off()
    figure.tight_layout()
    return figure


def plot_fourier_spectrum(frequencies, arclengths, power, *, frequency=None, max_frequency=100.0):
    """Fig. 4b: the temporal power spectrum of the transverse displacement x2(s, t) (µm)
    at each arclength s along the flagellum, scaled to its maximum.

    ``frequencies`` (F,) Hz, ``arclengths`` (J,) µm, ``power`` (F, J) µm², as
    BeatAnalysis.spectrum; ``frequency`` (Hz), if given, is marked: the beat frequency
    measured from this spectrum.
    """
    figure, ax = plt.subplots(figsize=(3.6, 2.8))
    shown = frequencies <= max_frequency
    mesh = ax.pcolormesh(arclengths, frequencies[shown], power[shown] / power.max(), shading="auto", cmap="magma")
    figure.colorbar(mesh, ax=ax, label="power of $x_2(s, t)$ / peak\n($x_2$ in µm)")
    if frequency is not None:
        ax.axhline(frequency, color="w", ls=":", lw=0.8)
        ax.annotate("measured $f$", (arclengths[-1], frequency), xytext=(-3, 3), textcoords="offset points",
                    ha="right", va="bottom", color="w", fontsize=7)
    ax.set_xlabel("arclength $s$ from the base (µm)")
    ax.set_ylabel("frequency (Hz)")
    figure.tight_layout()
    return figure


def plot_model_beat(waveforms, fits, *, frames=4):
    """Fig. 4c: extracted waveforms (dashed, less their base offset d) against the
    fitted beat (solid, :meth:`~leishsim.swimmer.beat.Beat.displacement`) at a few frames
    across a beat, each offset vertically.

    ``waveforms``: list of (k, 2) cell-frame waveforms (x1, x2), µm; ``fits`` (n, ≥4):
    their fits x2 = A [sin(k x1 + φ) − sin φ] + d as rows (A µm, k rad/µm, φ rad, d µm, …),
    :func:`leishsim.video.analysis.fit_sine`.
    """
    figure, ax = plt.subplots(figsize=(3.6, 2.8))
    picks = np.linspace(0, len(waveforms) - 1, frames).astype(int)
    spread = 2.5 * np.max(np.abs(fits[picks, 0]))
    for n, k in enumerate(picks):
        x1, x2 = waveforms[k].T
        A, wavenumber, phase, offset = fits[k, :4]
        beat = Beat(amplitude=A, wavelength=2 * np.pi / wavenumber)  # the shape alone: any frequency
        line = np.linspace(x1.min(), x1.max(), 200)
        shift = n * spread
        ax.plot(x1, x2 - offset + shift, "--", color="tab:red", lw=1.2, label="data" if n == 0 else None)
        ax.plot(line, beat.displacement(line, phase) + shift, "-", color="tab:blue", lw=1.0,
                label="single-sine model" if n == 0 else None)
    ax.set_xlabel("$x_1$ (µm)")
    ax.set_ylabel("$x_2$ (µm), offset per frame")
    ax.legend(fontsize=7, frameon=False, loc="upper right")
    figure.tight_layout()
    return figure
