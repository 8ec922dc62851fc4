"""The population's boundary behaviour: each cell's outcome and time to contact against its
body length and beat amplitude, the study's mean cell marked; the outcome fractions and the
rank correlations with their 95 % intervals."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from leishsim.analysis.long_time import OUTCOMES  # noqa: E402
from leishsim.analysis.population import (CONTACT_QUANTITIES, CORRELATED_PARAMETERS,  # noqa: E402
                                          NOT_SIMULATED)

#: marker of each outcome (contact is coloured by its time to contact)
OUTCOME_MARKERS = {"contact": "o", "deflected": "^", "stable near wall": "s", "undetermined": "D",
                   NOT_SIMULATED: "x"}


def plot_population(table, summary, mean_cell):
    """Four panels from a population table and its summary (:mod:`leishsim.analysis.population`:
    :func:`~leishsim.analysis.population.population_summary`, a Series of value by quantity).

    (a) every sampled cell at its measured (body length, amplitude), marked by outcome,
    the touching cells coloured by their time to contact, the cells not simulated in grey;
    (b) time to contact against amplitude, coloured by body length. ``mean_cell``: the
    study's mean cell (a :class:`~leishsim.swimmer.measured.MeasuredCell`), a star in (a)
    and its amplitude in (b). (c) the fraction of the simulated cells of each outcome and
    of the contacts at the tip, (d) Spearman's ρ of body length, amplitude and wavelength
    against θ at contact and the time to contact, each with its 95 % interval.
    """
    figure, ((left, right), (fractions, correlations)) = plt.subplots(2, 2, figsize=(9.0, 7.4))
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
    _plot_fractions(fractions, summary)
    _plot_correlations(correlations, summary)
    figure.tight_layout()
    return figure


def _interval_bars(axes, values, lows, highs, labels, *, horizontal):
    """Points at ``values`` with bars from ``lows`` to ``highs`` (NaN: not drawn), one per label.

    The bars are drawn from their bounds, not as errors about the points: a bootstrap
    percentile interval need not hold its estimate."""
    values, lows, highs = (np.asarray(v, dtype=float) for v in (values, lows, highs))
    positions = np.arange(len(labels))
    bars = axes.hlines if horizontal else axes.vlines
    bars(positions, lows, highs, color="C0")
    for ends in (lows, highs):
        axes.plot(*((ends, positions) if horizontal else (positions, ends)), "|" if horizontal else "_",
                  color="C0", markersize=6)
    axes.plot(*((values, positions) if horizontal else (positions, values)), "o", color="C0")
    if horizontal:
        axes.set_yticks(positions, labels, fontsize=7)
        axes.invert_yaxis()
    else:
        axes.set_xticks(positions, labels, fontsize=7)


def _plot_fractions(axes, summary):
    names = [*(f"{outcome.replace(' ', '_')}_fraction" for outcome in OUTCOMES), "tip_contact_fraction"]
    labels = [*(outcome.replace(" ", "\n") for outcome in OUTCOMES), "tip contacts\n(of contacts)"]
    _interval_bars(axes, [summary[name] for name in names], [summary[f"{name}_low"] for name in names],
                   [summary[f"{name}_high"] for name in names], labels, horizontal=False)
    axes.set_ylim(0.0, 1.0)
    axes.set_ylabel("fraction (95 % Wilson interval)")
    axes.set_title(f"(c) outcomes of the {int(summary['simulated'])} simulated cells", fontsize=9)


def _plot_correlations(axes, summary):
    names = [f"spearman_{parameter}_{quantity}" for parameter in CORRELATED_PARAMETERS
             for quantity in CONTACT_QUANTITIES]
    labels = [f"{parameter.rsplit('_', 1)[0].replace('_', ' ')} / "
              f"{'θ at contact' if quantity == 'contact_theta_over_pi' else 'time to contact'}"
              for parameter in CORRELATED_PARAMETERS for quantity in CONTACT_QUANTITIES]
    _interval_bars(axes, [summary[name] for name in names], [summary[f"{name}_low"] for name in names],
                   [summary[f"{name}_high"] for name in names], labels, horizontal=True)
    axes.axvline(0.0, color="0.5", lw=0.8)
    axes.set_xlim(-1.0, 1.0)
    axes.set_xlabel("Spearman's ρ over the contacts (95 % interval)")
    axes.set_title("(d) what the contact depends on", fontsize=9)
