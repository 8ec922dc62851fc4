"""The yardstick of the benchmarks: a dense LU of the system's size, timed in the same run.

Absolute times on these machines drift 2-3x from day to day; a figure stated as a multiple
of ``scipy.linalg.lu_factor`` of a matrix of the same size, timed in the same run with the
default threads, compares across machines and days.
"""

import statistics
import time

import numpy as np
import scipy.linalg


def median_time(function, repeats=7):
    """Median wall time (s) of ``function()`` over ``repeats`` calls, after one warm-up call."""
    function()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def lu_seconds(size, repeats=7):
    """Median time of scipy.linalg.lu_factor of a well-conditioned size × size matrix."""
    matrix = np.random.default_rng(0).standard_normal((size, size)) + size * np.eye(size)
    return median_time(lambda: scipy.linalg.lu_factor(matrix), repeats)
