"""Interval estimates: Wilson's interval against Newcombe's published values, Spearman's ρ
against scipy and its bootstrap interval's coverage of a known correlation."""

import math

import numpy as np
import pytest
from scipy.stats import spearmanr

from leishsim.analysis.statistics import rank_correlation, spearman_interval, wilson_interval


def test_wilson_interval_matches_newcombes_table():
    # Newcombe (1998), Stat. Med. 17, 857, Table I, method 3 (four decimals)
    for (successes, trials), expected in {(81, 263): (0.2553, 0.3662), (15, 148): (0.0624, 0.1605),
                                          (0, 20): (0.0, 0.1611), (1, 29): (0.0061, 0.1718)}.items():
        assert wilson_interval(successes, trials) == pytest.approx(expected, abs=5e-5)
    low, high = wilson_interval(20, 20)
    assert high == 1.0 and low == pytest.approx(1 - 0.1611, abs=5e-5)  # the mirror of 0 in 20
    assert all(math.isnan(bound) for bound in wilson_interval(0, 0))
    assert wilson_interval(5, 10, confidence=0.5)[1] - wilson_interval(5, 10, confidence=0.5)[0] < \
        wilson_interval(5, 10)[1] - wilson_interval(5, 10)[0]
    for bad in ((3, 2), (-1, 2)):
        with pytest.raises(ValueError, match="a proportion needs 0 <= successes <= trials"):
            wilson_interval(*bad)


def test_wilson_interval_holds_the_proportion_exactly_at_its_ends():
    """low <= p̂ <= high for every count to 60 trials, and exactly 0 and 1 at 0 and n
    successes (rounding left 2 of 2 at 1 − 1.1e-16, which no error bar from p̂ could draw)."""
    for trials in range(1, 61):
        for successes in range(trials + 1):
            low, high = wilson_interval(successes, trials)
            assert 0.0 <= low <= successes / trials <= high <= 1.0
        assert wilson_interval(trials, trials)[1] == 1.0 and wilson_interval(0, trials)[0] == 0.0


def test_rank_correlation_is_spearmans_with_ties():
    rng = np.random.default_rng(3)
    x, y = np.round(rng.standard_normal(50), 1), rng.standard_normal(50)  # x has ties
    assert rank_correlation(x, y) == pytest.approx(spearmanr(x, y).statistic, abs=1e-14)
    assert rank_correlation(x, x ** 3) == pytest.approx(1.0)


def test_spearman_interval_covers_the_correlation_of_a_known_law():
    """Pairs of a bivariate normal of correlation r have ρ_s = (6/π) arcsin(r/2) (Pearson 1907);
    the 95 % interval of 20 independent samples of 40 pairs covers it in about 19."""
    r = 0.5
    truth = 6.0 / math.pi * math.asin(r / 2.0)
    covered = 0
    for seed in range(20):
        z = np.random.default_rng(seed).standard_normal((2, 40))
        estimate, low, high = spearman_interval(z[0], r * z[0] + math.sqrt(1 - r * r) * z[1], resamples=2000)
        assert low < estimate < high
        covered += low <= truth <= high
    assert covered >= 16  # 16 or more of 20 has probability 0.98 at 95 % coverage
    assert spearman_interval([1, 2, 3, 4, 5], [2, 4, 6, 8, 10]) == (1.0, 1.0, 1.0)
    too_few = spearman_interval([1, 2, 3, np.nan], [3, 1, 2, 4])
    assert all(math.isnan(value) for value in too_few)
    assert all(math.isnan(value) for value in spearman_interval([1, 1, 1, 1], [1, 2, 3, 4]))
