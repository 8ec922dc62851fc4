"""Population summaries of tracked cells: the beat-parameter table and tracking accuracy."""

import numpy as np
import pandas as pd

#: measured features: (column, label, unit)
FEATURES = [
    ("frequency_hz", "Dominant frequency", "Hz"),
    ("wavelength_um", "Flag. wavelength", "µm"),
    ("amplitude_um", "Flag. amplitude", "µm"),
    ("flagellum_length_um", "Flag. length", "µm"),
    ("body_length_um", "Body length", "µm"),
]
#: the study's Fig. 4a lists widths taken from Wheeler et al. (2011), not measured
LITERATURE_WIDTHS = [("Body width", 3.5, "µm"), ("Flagellum width", 0.3, "µm")]


def population_summary(beats):
    """Mean and sample SD (ddof 1) of each feature over the cells (rows of ``beats``)."""
    rows = [{"feature": label, "column": column, "mean": beats[column].mean(), "sd": beats[column].std(ddof=1),
             "unit": unit, "cells": int(beats[column].notna().sum())} for column, label, unit in FEATURES]
    return pd.DataFrame(rows)


def tracking_accuracy(tracked, truth):
    """Errors of tracked beat parameters against ground truth, one row per condition and feature.

    ``tracked``: cells with condition, cell, the feature columns (NaN for cells that
    could not be analysed); ``truth``: condition, cell and the true features. Columns:
    median absolute relative error, median signed relative error (the bias) and the
    fraction of the population analysed.
    """
    merged = truth.merge(tracked, on=["condition", "cell"], how="left", suffixes=("_true", ""))
    rows = []
    for condition, group in merged.groupby("condition", sort=False):
        analysed = group["frequency_hz"].notna()
        for column, label, _ in FEATURES:
            relative = (group[column] - group[f"{column}_true"]) / group[f"{column}_true"]
            rows.append({"condition": condition, "feature": label, "cells": len(group),
                         "analysed_fraction": float(analysed.mean()),
                         "median_abs_relative_error": float(np.nanmedian(np.abs(relative))),
                         "median_relative_bias": float(np.nanmedian(relative))})
    return pd.DataFrame(rows)
