"""Long-time trajectories (Fig. 8), beat-plane alignment and the sweeps of Appendix C."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from leishsim.plots.virtual_promastigote import draw_mesh_2d  # noqa: E402

SECONDS_PER_TIME_UNIT = 0.1


def plot_long_time(runs):
    """One panel per run: the wall (grey, below x̂1 = 0), the cell at the start (faint) and
    at the end, and the beat-averaged path of the flagellar base x0 (black).

    ``runs``: list of (title, (start meshes, end meshes), averaged path with x0_1, x0_2).
    """
    figure, axes = plt.subplots(len(runs), 1, figsize=(6.0, 2.4 * len(runs)), squeeze=False)
    for ax, (title, (start, end), path) in zip(axes[:, 0], runs):
        draw_mesh_2d(ax, start, alpha=0.3)
        draw_mesh_2d(ax, end)
        ax.plot(path["x0_2"], path["x0_1"], "k-", lw=1.0)
        points = np.vstack([m.vertices[:, [1, 0]] for parts in (start, end) for m in parts.values()])
        low, high = points.min(axis=0) - 0.2, points.max(axis=0) + 0.2
        ax.axhspan(min(low[1], -0.1), 0.0, color="0.8", lw=0)
        ax.set_xlim(low[0], high[0])
        ax.set_ylim(min(low[1], -0.1), high[1])
        ax.set_aspect("equal")
        ax.set_xlabel(r"$\hat{x}_2$ (10 µm)")
        ax.set_ylabel(r"$\hat{x}_1$ (10 µm)")
        ax.set_title(title, fontsize=9)
    figure.tight_layout()
    return figure


def plot_alignment(series, rates):
    """(a) Beat-plane tilt away from the wall normal, degrees, against time in seconds, for
    each run; (b) the beat-averaged tilt rate of each run's body, degrees per second,
    against h at fixed θ (negative: turning toward the normal).

    ``series``: list of (label, path with t and tilt in radians); ``rates``: table of
    :func:`leishsim.analysis.beat_plane.tilt_rate_table` rows with ``run`` and ``label``
    columns, in the order of ``series``.
    """
    figure, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.4))
    for label, path in series:
        left.plot(path["t"] * SECONDS_PER_TIME_UNIT, np.degrees(path["tilt"]), label=label)
    left.set_xlabel("time (s)")
    left.set_ylabel("beat-plane tilt (°)")
    left.set_ylim(bottom=0)
    left.legend(fontsize=7, frameon=False)
    left.set_title("(a) long-time runs", fontsize=9)
    angles = sorted(rates["theta"].unique())
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, len(angles)))
    for style, (run, body) in zip(["-", "--", ":", "-."], rates.groupby("run", sort=False)):
        for colour, theta in zip(colours, angles):
            line = body[body["theta"] == theta].sort_values("h")
            ax_label = rf"$\theta = {theta / np.pi:.3g}\pi$" if style == "-" else None
            right.plot(line["h"], np.degrees(line["tilt_rate"]) / SECONDS_PER_TIME_UNIT, style, color=colour,
                       marker=".", ms=3, lw=1.0, label=ax_label)
        right.plot([], [], style, color="0.3", label=body["label"].iloc[0])
    right.axhline(0.0, color="0.5", lw=0.5)
    right.set_xlabel(r"$h$ (10 µm)")
    right.set_ylabel("beat-averaged tilt rate (°/s)")
    right.set_yscale("symlog", linthresh=0.1)
    right.legend(fontsize=6, frameon=False, ncol=2)
    right.set_title(f"(b) frozen configurations, tilt {np.degrees(rates['tilt'].iloc[0]):.3g}° about the axis",
                    fontsize=9)
    figure.tight_layout()
    return figure


def plot_sweep_paths(members, *, title):
    """Beat-averaged paths in the (θ/π, h) plane, start red, ends blue; ``members``: list of
    (label, path, beat-averaged path), paths with theta and h (the first is not drawn)."""
    figure, ax = plt.subplots(figsize=(4.8, 3.6))
    for label, _, averaged in members:
        ax.plot(averaged["theta"] / np.pi, averaged["h"], lw=1.0, label=label)
        ax.plot(averaged["theta"].iloc[-1] / np.pi, averaged["h"].iloc[-1], "o", color="tab:blue", ms=3)
    if members:
        start = members[0][2].iloc[0]
        ax.plot(start["theta"] / np.pi, start["h"], "o", color="tab:red", ms=5)
    ax.set_xlabel(r"$\theta/\pi$")
    ax.set_ylabel(r"$h$ (10 µm)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, frameon=False)
    figure.tight_layout()
    return figure


def plot_sweep_angles(members, *, title):
    """θ/π against time in seconds: the beat-averaged curve of each member, over its
    beat-resolved signal drawn faint, and the common start in red; ``members``: list of
    (label, path, beat-averaged path), paths with t and theta."""
    figure, ax = plt.subplots(figsize=(4.8, 3.2))
    for label, path, averaged in members:
        (line,) = ax.plot(averaged["t"] * SECONDS_PER_TIME_UNIT, averaged["theta"] / np.pi, lw=1.2, label=label)
        ax.plot(path["t"] * SECONDS_PER_TIME_UNIT, path["theta"] / np.pi, lw=0.4, alpha=0.25,
                color=line.get_color())
    if members:
        start = members[0][1].iloc[0]
        ax.plot(start["t"] * SECONDS_PER_TIME_UNIT, start["theta"] / np.pi, "o", color="tab:red", ms=5)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(r"$\theta/\pi$")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, frameon=False)
    figure.tight_layout()
    return figure
