"""The virtual promastigote's surface mesh with the cell-frame axes (the study's Fig. 2)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from mpl_toolkits.mplot3d import proj3d  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

STYLE = {
    "body": {"facecolor": "#d9544d", "edgecolor": "#5a1410"},
    "flagellum": {"facecolor": "#9aa7b5", "edgecolor": "#3b4652"},
}


def draw_mesh_2d(ax, parts, *, across=1, up=0, alpha=1.0, linewidth=0.1):
    """Project the meshes (dict part -> TriangleMesh) on the plane of coordinates ``across``
    (horizontal) and ``up`` (vertical); default: lab x̂2 across, x̂1 (the height) up."""
    for part, mesh in parts.items():
        triangles = mesh.vertices[mesh.faces][:, :, [across, up]]
        ax.add_collection(PolyCollection(triangles, linewidths=linewidth, alpha=alpha, **STYLE.get(part, {})))


def plot_virtual_promastigote(meshes, *, axis_length=0.45):
    """3D view of the meshes (dict part -> TriangleMesh, cell frame) and the x1x2x3 axes at x0.

    Parts named in ``STYLE`` get its colours; others are grey. Lengths in units of 10 µm.
    """
    figure = plt.figure()
    ax = figure.add_subplot(projection="3d", computed_zorder=False)
    for part, mesh in meshes.items():
        style = STYLE.get(part, {"facecolor": "0.7", "edgecolor": "0.3"})
        ax.add_collection3d(
            Poly3DCollection(mesh.vertices[mesh.faces], linewidths=0.25, zorder=1, **style)
        )
    for axis, label in enumerate(("$x_1$", "$x_2$", "$x_3$")):
        direction = np.zeros(3)
        direction[axis] = axis_length
        # drawn over the surfaces: the x1 axis runs inside the undeformed flagellum
        ax.quiver(0, 0, 0, *direction, color="k", linewidth=1.2, arrow_length_ratio=0.15, zorder=3)
        ax.text(*(1.12 * direction), label, fontsize=11, zorder=3)
    ax.text(0.0, -0.08, -0.08, r"$\mathbf{x}_0$", fontsize=11, zorder=3)

    points = np.vstack([mesh.vertices for mesh in meshes.values()])
    low = np.minimum(points.min(axis=0), -0.1 * axis_length) - 0.05
    high = np.maximum(points.max(axis=0), axis_length) + 0.05
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_zlim(low[2], high[2])
    ax.set_box_aspect(high - low)
    ax.view_init(elev=22, azim=-58)
    ax.set_axis_off()
    _fit_figure_to(ax, np.vstack([points, 1.25 * axis_length * np.eye(3)]), width=6.4, margin=0.1)
    return figure


def _fit_figure_to(ax, points, *, width, margin):
    """Crop the figure around the projection of ``points`` (n, 3), keeping the 3D axes square.

    Matplotlib draws a 3D axes into a square whatever the data's aspect, which leaves
    wide empty bands around an elongated cell. Here the square is ``width`` inches wide
    and the figure is cut to the content plus ``margin`` inches on each side.
    """
    figure = ax.figure
    figure.set_size_inches(width, width)
    ax.set_position([0, 0, 1, 1])
    x, y, _ = proj3d.proj_transform(*points.T, ax.get_proj())
    corners = ax.transAxes.inverted().transform(ax.transData.transform(np.column_stack([x, y])))
    low = corners.min(axis=0) * width - margin
    size = (corners.max(axis=0) - corners.min(axis=0)) * width + 2 * margin
    figure.set_size_inches(*size)
    ax.set_position([-low[0] / size[0], -low[1] / size[1], width / size[0], width / size[1]])
