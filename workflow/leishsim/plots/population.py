"""The population's boundary behaviour: each cell's outcome and time to contact against its
body length and beat amplitude, the study's mean cell marked."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from leishsim.analysis.population import NOT_SIMULATED  # noqa: E402

#: marker of each outcome (contact is coloured by its time to contact)
OUTCOME_MARKERS = {"contact": "o", "deflected": "^", "stable near wall": "s", "undetermined": "D",
                   NOT_SIMULATED: "x"}


def plot_population(table, mean_cell):
    """Two panels from a population table (:mod:`leishsim.analysis.population`).

    (a) every sampled cell at its measured (body length, amplitude), marked by outcome,
    the touching cells coloured by their time to contact, the cells not simulated in grey;
    (b) time to contact against amplitude, coloured by body length. ``mean_cell``: the
    study's mean cell (a :class:`~leishsim.swimmer.measured.MeasuredCell`), a star in (a)
    and its amplitude in (b).
    """
    figure, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.8))
    touching = table[table["outcome"] == "contact"]
    times = touching["time_to_contact_s"]
    norm = matplotlib.colors.Normalize(*(np.nanmin(times), np.nanmax(times)) if len(touching) else (0.0, 1.0))
    for outcome, marker in OUTCOME_MARKERS.items():
        cells = table[table["outcome"] == outcome]
        if cells.empty:
            continue
        label = f"{outcome} ({len(cells)})"
        if outcome == "contact":
            points = left.scatter(cells["body_length_um"], cells["amplitude_um"], c=cells["time_to_contact_s"],
                                  cmap="viridis", norm=norm, marker=marker, edgecolors="k", linewidths=0.4,
                                  label=label, zorder=3)
            figure.colorbar(points, ax=left, label="time to contact (s)")
        else:
            left.scatter(cells["body_length_um"], cells["amplitude_um"], marker=marker, label=label, zorder=2,
                         color="0.6" if outcome == NOT_SIMULATED else "C3", linewidths=1.0)
    left.scatter([mean_cell.body_length_um], [mean_cell.amplitude_um], marker="*", s=180, color="gold",
                 edgecolors="k", zorder=4, label="study's mean cell")
    left.set_xlabel("body length (µm)")
    left.set_ylabel("beat amplitude (µm)")
    left.legend(fontsize=7, loc="best")
    left.set_title("(a) outcome of the tip-first approach", fontsize=9)
    if len(touching):
        points = right.scatter(touching["amplitude_um"], times, c=touching["body_length_um"], cmap="plasma",
                               edgecolors="k", linewidths=0.4)
        figure.colorbar(points, ax=right, label="body length (µm)")
    right.axvline(mean_cell.amplitude_um, color="gold", lw=1.5, label="study's mean amplitude")
    right.set_xlabel("beat amplitude (µm)")
    right.set_ylabel("time to contact (s)")
    right.legend(fontsize=7, loc="best")
    right.set_title("(b) time to contact", fontsize=9)
    figure.tight_layout()
    return figure
