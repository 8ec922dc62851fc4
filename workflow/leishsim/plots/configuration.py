"""The configuration (h, θ) and the drag difference behind the turn (the study's Figs. 3, 5)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Arc  # noqa: E402

from leishsim.plots.virtual_promastigote import draw_mesh_2d  # noqa: E402
from leishsim.swimmer.frames import planar_configuration  # noqa: E402

HALF_COLOURS = {"wall": "#c0392b", "bulk": "#2e6da4"}


def plot_configuration_and_drag(meshes, h, theta_over_pi, drag):
    """(a) The cell at (h, θ) in the lab plane (x̂2 across, x̂1 up, wall grey): h from the
    wall to the flagellar base x0, and θ from the direction −x̂1 into the wall to the cell
    axis x1. (b) The axial drag of the wall and bulk halves accumulated along the axis.

    ``meshes``: dict part -> TriangleMesh in the cell frame (flagellum straight); ``drag``:
    table of :func:`leishsim.analysis.drag.cumulative_axial_drag` (s, wall, bulk).
    """
    theta = np.pi * theta_over_pi
    x0, orientation = planar_configuration(h, theta)
    lab = {part: mesh.transformed(orientation, x0) for part, mesh in meshes.items()}
    figure, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.6), gridspec_kw={"width_ratios": [1.1, 1.0]})

    draw_mesh_2d(left, lab)
    points = np.vstack([mesh.vertices[:, [1, 0]] for mesh in lab.values()])
    low, high = points.min(axis=0) - 0.25, points.max(axis=0) + 0.25
    bottom = min(low[1], -0.15)
    left.axhspan(bottom, 0.0, color="0.8", lw=0)
    left.text(high[0] - 0.05, bottom / 2, "wall", ha="right", va="center", fontsize=9)
    base = x0[[1, 0]]
    left.plot(*base, "ko", ms=3, zorder=4)
    left.annotate(r"$\mathbf{x}_0$", base, xytext=(-14, 4), textcoords="offset points", fontsize=10)
    # h: from the wall straight up to x0, beside the base
    side = base[0] - 0.12
    left.annotate("", (side, base[1]), (side, 0.0), arrowprops={"arrowstyle": "<->", "lw": 0.8})
    left.text(side - 0.03, base[1] / 2, "$h$", ha="right", va="center", fontsize=11)
    # θ: from −x̂1 (down) to the cell axis x1, counterclockwise in these axes
    reach = 0.45
    axis = orientation[[1, 0], 0]
    left.plot([base[0], base[0]], [base[1], base[1] - reach], "k--", lw=0.7)
    left.annotate("", base + reach * axis, base, arrowprops={"arrowstyle": "->", "lw": 1.2})
    left.text(*(base + 1.12 * reach * axis), "$x_1$", fontsize=10, ha="center", va="center")
    left.add_patch(Arc(base, 0.5 * reach, 0.5 * reach, theta1=-90.0, theta2=np.degrees(theta) - 90.0, lw=0.8))
    middle = np.radians(np.degrees(theta) / 2 - 90.0)
    left.text(*(base + 0.38 * reach * np.array([np.cos(middle), np.sin(middle)])), r"$\theta$", fontsize=11,
              ha="center", va="center")
    left.set_xlim(min(low[0], side - 0.15), high[0])
    left.set_ylim(bottom, max(high[1], base[1] + 0.2))
    left.set_aspect("equal")
    left.set_xlabel(r"$\hat{x}_2$ (10 µm)")
    left.set_ylabel(r"$\hat{x}_1$ (10 µm)")
    left.set_title(rf"(a) $(h, \theta) = ({h:g}, {theta_over_pi:g}\pi)$", fontsize=9)

    for half, colour in HALF_COLOURS.items():
        right.plot(drag["s"], drag[half], color=colour, lw=1.2, label=f"{half}-facing half")
    right.axvline(0.0, color="0.5", lw=0.6, ls=":")
    for text, align in (("body ", "right"), (" flagellum", "left")):
        right.text(0.0, 0.97, text, ha=align, va="top", fontsize=8, transform=right.get_xaxis_transform())
    right.set_xlabel(r"position along the axis $x_1$ from $\mathbf{x}_0$ (10 µm)")
    right.set_ylabel(r"axial drag so far ($\mu U L$, $L$ = 10 µm)")
    right.legend(fontsize=8, frameon=False, loc="lower right")
    right.set_title("(b) straight cell translating along $x_1$ at unit speed", fontsize=9)
    figure.tight_layout()
    return figure
