"""Observed order of convergence and Richardson extrapolation from three resolutions.

For values v₁, v₂, v₃ on increasing resolutions N₁ < N₂ < N₃ (mesh sizes, steps per
beat) whose error behaves as C N^−p, the observed order p solves
(N₁^−p − N₂^−p) / (N₂^−p − N₃^−p) = (v₁ − v₂) / (v₂ − v₃), and the extrapolated value
is v₃ + (v₃ − v₂) / ((N₃/N₂)^p − 1) (Roache 1998, ch. 5). Used by the near-contact mesh
study and the long-time step check.
"""

import numpy as np
from scipy.optimize import brentq

#: the orders an observed order is searched in
LOWEST_ORDER, HIGHEST_ORDER = 0.05, 20.0


def observed_order(values, resolutions):
    """The order p of an error C N^−p through three values on resolutions N (increasing).

    Raises ValueError when the differences do not shrink monotonically (no asymptotic order).
    """
    (v1, v2, v3), (n1, n2, n3) = values, np.asarray(resolutions, dtype=float)
    ratio = (v1 - v2) / (v2 - v3)

    def mismatch(p):
        return (n1**-p - n2**-p) / (n2**-p - n3**-p) - ratio

    if not mismatch(LOWEST_ORDER) < 0.0 < mismatch(HIGHEST_ORDER):
        raise ValueError(f"the differences of {v1}, {v2}, {v3} do not shrink like an order in "
                         f"[{LOWEST_ORDER}, {HIGHEST_ORDER}]: no asymptotic convergence to extrapolate")
    return float(brentq(mismatch, LOWEST_ORDER, HIGHEST_ORDER))


def richardson(values, resolutions):
    """(observed order, extrapolated value) from the values on three increasing resolutions
    (module docstring); NaN where the differences show no asymptotic order
    (:func:`observed_order`)."""
    try:
        order = observed_order(values, resolutions)
    except ValueError:  # not yet asymptotic: no estimate, and not converged
        return np.nan, np.nan
    step = (values[2] - values[1]) / ((resolutions[2] / resolutions[1]) ** order - 1.0)
    return order, values[2] + step
