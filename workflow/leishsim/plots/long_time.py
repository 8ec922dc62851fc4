"""Long-time trajectories (Fig. 8), beat-plane alignment and the sweeps of Appendix C."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from leishsim.plots.virtual_promastigote import draw_mesh_2d  # noqa: E402

SECONDS_PER_TIME_UNIT = 0.1


def plot_long_time(runs):
    """One panel per run: the wall (grey, below x̂1 = 0), the cell at the start (faint) and
    at the end, and the running period mean of the path of the flagellar base x0 (black).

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


def _elapsed_seconds(path, start):
    return (path["t"] - start) * SECONDS_PER_TIME_UNIT


def _draw_running_mean(ax, column, scale, label, path, averaged, **style):
    """The beat-resolved ``column`` of ``path`` faint and its running period mean over it,
    divided by ``scale``, against the time since the path's start in seconds."""
    start = path["t"].iloc[0]
    (line,) = ax.plot(_elapsed_seconds(averaged, start), averaged[column] / scale, lw=1.2, label=label, **style)
    ax.plot(_elapsed_seconds(path, start), path[column] / scale, lw=0.4, alpha=0.25, color=line.get_color(),
            linestyle=line.get_linestyle())
    return line


#: (column, divisor, axis label) of the running means drawn against time
RUNNING_MEAN_AXES = {"h": ("h", 1.0, r"$\bar h$ (10 µm)"), "theta": ("theta", np.pi, r"$\bar\theta/\pi$"),
                     "roll": ("roll", np.pi, r"$\bar\psi/\pi$")}


def plot_running_means(members, columns, *, title="", band=None):
    """One panel per column of ``columns`` (keys of :data:`RUNNING_MEAN_AXES`): each member's
    running period mean against the time since its start (s), over its beat-resolved
    signal drawn faint, and the start in red. ``members``: list of (label, path, running
    mean), both tables of :func:`leishsim.analysis.long_time.configuration_path` columns;
    ``band``: optional (start, end, label), a span of time (s) shaded in every panel."""
    figure, axes = plt.subplots(1, len(columns), figsize=(4.8 * len(columns), 3.2), squeeze=False)
    for ax, key in zip(axes[0], columns):
        column, scale, axis_label = RUNNING_MEAN_AXES[key]
        if band is not None:
            ax.axvspan(band[0], band[1], color="0.9", lw=0, label=band[2], zorder=0)
        for label, path, averaged in members:
            _draw_running_mean(ax, column, scale, label, path, averaged)
            ax.plot(0.0, path[column].iloc[0] / scale, "o", color="tab:red", ms=4)
        ax.set_xlabel("time since the start (s)")
        ax.set_ylabel(axis_label)
    axes[0, 0].legend(fontsize=7, frameon=False)
    if title:
        figure.suptitle(title, fontsize=9)
    figure.tight_layout()
    return figure


def plot_alignment(series, rates):
    """Beat-plane alignment (§3.2). Left, one row per start (θ₀/π, h₀): the roll ψ̄/π and the
    angle θ̄/π (running period means) against the time since the start, colour by body and
    force, line style by the start roll ψ₀. Right: the beat-averaged roll rate ψ̇ (°/s) of
    frozen configurations against h, one line per θ, one style per body (negative: the beat
    plane turns toward the wall normal, for ψ > 0).

    ``series``: list of (start label, line label, start roll ψ₀/π, path, running mean), the
    paths with t, theta and roll in radians; ``rates``: rows of
    :func:`leishsim.analysis.beat_plane.roll_rate_table` with ``run`` and ``label`` columns.
    """
    starts = list(dict.fromkeys(start for start, *_ in series))
    rolls = sorted({roll for _, _, roll, _, _ in series})
    labels = list(dict.fromkeys(label for _, label, *_ in series))
    colours = dict(zip(labels, plt.cm.tab10.colors))
    styles = dict(zip(rolls, ["-", "--", ":", "-."]))
    figure = plt.figure(figsize=(12.0, 2.8 * len(starts) + 0.6))
    grid = figure.add_gridspec(len(starts), 3)
    for row, start in enumerate(starts):
        roll_ax, theta_ax = (figure.add_subplot(grid[row, col]) for col in (0, 1))
        for ax, (column, scale, axis_label), letter in ((roll_ax, RUNNING_MEAN_AXES["roll"], "a"),
                                                        (theta_ax, RUNNING_MEAN_AXES["theta"], "b")):
            for this_start, label, roll, path, averaged in series:
                if this_start == start:
                    _draw_running_mean(ax, column, scale, label if roll == rolls[0] else None, path, averaged,
                                       color=colours[label], linestyle=styles[roll])
            ax.set_ylabel(axis_label)
            ax.set_title(f"({letter}{row + 1}) start {start}", fontsize=9)
            if row == len(starts) - 1:
                ax.set_xlabel("time since the start (s)")
        if row == 0:
            handles = [plt.Line2D([], [], color="0.3", linestyle=styles[roll]) for roll in rolls]
            roll_ax.legend(handles, [rf"$\psi_0 = {roll:.3g}\pi$" for roll in rolls], fontsize=7, frameon=False)
            theta_ax.legend(fontsize=6, frameon=False)
    right = figure.add_subplot(grid[:, 2])
    angles = sorted(rates["theta"].unique())
    colour_map = plt.cm.viridis(np.linspace(0.0, 0.9, len(angles)))
    for style, (run, body) in zip(["-", "--", ":", "-."], rates.groupby("run", sort=False)):
        for colour, theta in zip(colour_map, angles):
            line = body[body["theta"] == theta].sort_values("h")
            ax_label = rf"$\theta = {theta / np.pi:.3g}\pi$" if style == "-" else None
            right.plot(line["h"], np.degrees(line["rolldot"]) / SECONDS_PER_TIME_UNIT, style, color=colour,
                       marker=".", ms=3, lw=1.0, label=ax_label)
        right.plot([], [], style, color="0.3", label=body["label"].iloc[0])
    right.axhline(0.0, color="0.5", lw=0.5)
    right.set_xlabel(r"$h$ (10 µm)")
    right.set_ylabel(r"beat-averaged roll rate $\dot\psi$ (°/s)")
    right.set_yscale("symlog", linthresh=0.1)
    right.legend(fontsize=6, frameon=False, ncol=2)
    right.set_title(rf"(c) frozen configurations at $\psi = {rates['roll'].iloc[0] / np.pi:.3g}\pi$", fontsize=9)
    figure.tight_layout()
    return figure


def plot_sweep_paths(members, *, title):
    """Running-mean paths in the (θ̄/π, h̄) plane, start red, ends blue; ``members``: list of
    (label, path, running mean), paths with theta and h (the first is not drawn)."""
    figure, ax = plt.subplots(figsize=(4.8, 3.6))
    for label, _, averaged in members:
        ax.plot(averaged["theta"] / np.pi, averaged["h"], lw=1.0, label=label)
        ax.plot(averaged["theta"].iloc[-1] / np.pi, averaged["h"].iloc[-1], "o", color="tab:blue", ms=3)
    if members:
        start = members[0][2].iloc[0]
        ax.plot(start["theta"] / np.pi, start["h"], "o", color="tab:red", ms=5)
    ax.set_xlabel(r"$\bar\theta/\pi$")
    ax.set_ylabel(r"$\bar h$ (10 µm)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, frameon=False)
    figure.tight_layout()
    return figure
