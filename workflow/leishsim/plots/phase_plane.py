"""Beat-averaged phase plane (Figs. 6 and 7): nullclines, masked region, sample trajectories."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from leishsim.analysis.phase_portrait import PlanarField  # noqa: E402


def _arrow(ax, path):
    """An arrowhead halfway along a trajectory (θ/π, h) in its direction of travel."""
    if len(path) < 3:
        return
    k = len(path) // 2
    x, y = path["theta"].to_numpy() / np.pi, path["h"].to_numpy()
    ax.annotate("", xy=(x[k + 1], y[k + 1]), xytext=(x[k], y[k]),
                arrowprops={"arrowstyle": "-|>", "color": "k", "lw": 0.8, "mutation_scale": 8})


def plot_phase_plane(frame, trajectories, fixed_points, *, title):
    """The field of ``frame`` (merged phase-plane table) in the (θ/π, h) plane.

    Nullclines ḣ = 0 (blue, dashed) and θ̇ = 0 (red, dashed); the masked region, where a
    beat phase reaches the wall, shaded below its edge (black, dashed); the sample
    ``trajectories`` (black, arrow halfway); grid points where |θ̇| is within its
    averaging-error estimate (grey dots); ``fixed_points`` (if any, white circles).
    """
    field = PlanarField.from_frame(frame)
    h, theta, edge = field.h, field.theta / np.pi, field.contact
    hdot = np.ma.masked_invalid(field.hdot)
    thetadot = np.ma.masked_invalid(field.thetadot)
    # θ̇ = 0 at θ = 0 and π by symmetry: not drawn as a nullcline
    thetadot[:, np.sin(field.theta) < 1e-9] = np.ma.masked
    grid = frame

    figure, ax = plt.subplots(figsize=(5.0, 4.0))
    ax.fill_between(theta, h[0], np.clip(edge, h[0], h[-1]), color="0.85", lw=0)
    ax.plot(theta, np.clip(edge, h[0], h[-1]), "k--", lw=1.0)
    if np.ptp(hdot.filled(0)) > 0:
        ax.contour(theta, h, hdot, levels=[0.0], colors="tab:blue", linestyles="--", linewidths=1.2)
    if np.ptp(thetadot.filled(0)) > 0:
        ax.contour(theta, h, thetadot, levels=[0.0], colors="tab:red", linestyles="--", linewidths=1.2)
    uncertain = grid[~grid["masked"] & (np.sin(grid["theta"]) > 1e-9)
                     & (grid["thetadot"].abs() <= grid["thetadot_error"])]
    ax.plot(uncertain["theta"] / np.pi, uncertain["h"], ".", color="0.5", ms=3)
    for _, path in trajectories.groupby("trajectory"):
        ax.plot(path["theta"] / np.pi, path["h"], "k-", lw=0.9)
        _arrow(ax, path)
    if len(fixed_points):
        ax.plot(fixed_points["theta"] / np.pi, fixed_points["h"], "o", mfc="w", mec="k", ms=6)
    ax.set_xlim(theta[0], theta[-1])
    ax.set_ylim(h[0], h[-1])
    ax.set_xlabel(r"$\theta/\pi$")
    ax.set_ylabel(r"$h$ (10 µm)")
    ax.set_title(title, fontsize=10)
    handles = [Line2D([], [], color="tab:blue", ls="--", label=r"$\dot h = 0$"),
               Line2D([], [], color="tab:red", ls="--", label=r"$\dot\theta = 0$"),
               Line2D([], [], color="k", ls="--", label="wall contact"),
               Line2D([], [], color="k", label="trajectory")]
    if len(uncertain):
        handles.append(Line2D([], [], color="0.5", marker=".", ls="", label=r"$|\dot\theta| \leq$ error"))
    figure.legend(handles=handles, fontsize=7, loc="lower center", ncol=len(handles), frameon=False)
    figure.tight_layout(rect=(0, 0.06, 1, 1))
    return figure
