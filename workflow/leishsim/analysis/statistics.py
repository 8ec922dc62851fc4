"""Interval estimates for a population's summary: Wilson's interval of a proportion, and
Spearman's rank correlation with a bootstrap interval.

A sample of a few dozen simulated cells gives fractions and correlations with wide
uncertainty; these state it, at 95 % unless asked otherwise.
"""

import math
import warnings

import numpy as np
from scipy.special import ndtri

#: the fewest pairs a rank correlation is given for (with fewer, NaN)
MIN_CORRELATION_PAIRS = 4


def wilson_interval(successes, trials, confidence=0.95):
    """(low, high) of the Wilson score interval of the proportion successes/trials:

        (p̂ + z²/2n ± z √(p̂(1 − p̂)/n + z²/4n²)) / (1 + z²/n),   z = Φ⁻¹((1 + confidence)/2).

    Wilson (1927), J. Am. Stat. Assoc. 22, 209; Newcombe (1998), Stat. Med. 17, 857, method
    3: unlike p̂ ± z √(p̂(1 − p̂)/n) it stays inside [0, 1] and keeps its coverage for small n
    and p̂ near 0 or 1. (NaN, NaN) for no trials.
    """
    if not (0 <= successes <= trials and 0.0 < confidence < 1.0):
        raise ValueError(f"a proportion needs 0 <= successes <= trials and a confidence in (0, 1), got "
                         f"{successes!r} of {trials!r} at {confidence!r}")
    if trials == 0:
        return math.nan, math.nan
    z = float(ndtri(0.5 + 0.5 * confidence))
    p = successes / trials
    centre = p + z * z / (2.0 * trials)
    half = z * math.sqrt(p * (1.0 - p) / trials + z * z / (4.0 * trials * trials))
    scale = 1.0 + z * z / trials
    # the interval holds p̂, but rounding can leave a bound an ulp short of a p̂ of 0 or 1
    # (1 − 1.1e-16 for 2 of 2), which an error bar drawn from p̂ cannot take
    return min(p, max(0.0, (centre - half) / scale)), max(p, min(1.0, (centre + half) / scale))


def spearman_interval(x, y, *, confidence=0.95, resamples=4000, seed=0):
    """(ρ_s, low, high): Spearman's rank correlation of the pairs (x_i, y_i) (arrays (n,)) and
    its bootstrap interval (:func:`rank_correlation`; the pairs resampled ``resamples`` times with the seed's
    generator; bias-corrected and accelerated percentiles, Efron 1987, J. Am. Stat. Assoc.
    82, 171; where every resample gives the same ρ_s, their plain percentiles). Pairs with
    a NaN are left out; with fewer than :data:`MIN_CORRELATION_PAIRS`
    left, or a constant variable, all three are NaN.
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    kept = np.isfinite(x) & np.isfinite(y)
    x, y = x[kept], y[kept]
    if len(x) < MIN_CORRELATION_PAIRS or np.ptp(x) == 0 or np.ptp(y) == 0:
        return math.nan, math.nan, math.nan

    from scipy.stats import bootstrap  # here: a job that only simulates a cell imports this module

    with warnings.catch_warnings():
        # resamples that repeat few pairs make BCa warn (DegenerateDataWarning, a RuntimeWarning);
        # a NaN interval is handled below
        warnings.simplefilter("ignore", RuntimeWarning)
        result = bootstrap((x, y), rank_correlation, paired=True, vectorized=True, n_resamples=resamples,
                           confidence_level=confidence, method="BCa", rng=np.random.default_rng(seed))
        low, high = result.confidence_interval
        if not (math.isfinite(low) and math.isfinite(high)):  # a degenerate bootstrap: all resamples alike
            tail = 50.0 * (1.0 - confidence)
            low, high = np.nanpercentile(result.bootstrap_distribution, [tail, 100.0 - tail])
    return float(rank_correlation(x, y)), float(low), float(high)


def rank_correlation(x, y, axis=-1):
    """Spearman's ρ_s of x and y (arrays, the samples along ``axis``): Pearson's correlation of
    their ranks, ties given their mean rank (as scipy.stats.spearmanr); NaN where a sample
    is constant."""
    from scipy.stats import rankdata

    x_ranks, y_ranks = rankdata(x, axis=axis), rankdata(y, axis=axis)
    x_ranks = x_ranks - x_ranks.mean(axis=axis, keepdims=True)
    y_ranks = y_ranks - y_ranks.mean(axis=axis, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return (np.sum(x_ranks * y_ranks, axis=axis)
                / np.sqrt(np.sum(x_ranks ** 2, axis=axis) * np.sum(y_ranks ** 2, axis=axis)))
