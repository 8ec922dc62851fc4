"""The yardstick of the benchmarks: a dense LU of the system's size, timed in the same run.

Absolute times on these machines drift 2-3x from day to day; a figure stated as a multiple
of ``scipy.linalg.lu_factor`` of a matrix of the same size, timed in the same run with the
default threads, compares across machines and days.
"""

import os
import statistics
import subprocess
import sys
import time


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
    import numpy as np  # here, so that importing this module leaves the BLAS threads unset
    import scipy.linalg

    matrix = np.random.default_rng(0).standard_normal((size, size)) + size * np.eye(size)
    return median_time(lambda: scipy.linalg.lu_factor(matrix), repeats)


#: the variables by which Snakemake sets a job's BLAS threads
THREAD_VARIABLES = ("OMP_NUM_THREADS", "GOTO_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                    "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS")


def one_thread_like_a_job():
    """Limit BLAS to one thread, as Snakemake does for a ``threads: 1`` job; call before
    NumPy is imported (the thread count is read when the library loads)."""
    if "numpy" in sys.modules:
        raise RuntimeError("one_thread_like_a_job() must run before NumPy is imported")
    for name in THREAD_VARIABLES:
        os.environ[name] = "1"


def lu_seconds_default_threads(size):
    """:func:`lu_seconds` in a fresh interpreter with the default BLAS threads, for a
    benchmark that itself runs on one thread."""
    environment = {key: value for key, value in os.environ.items() if key not in THREAD_VARIABLES}
    result = subprocess.run([sys.executable, __file__, str(size)], env=environment, check=True,
                            capture_output=True, text=True)
    return float(result.stdout)


if __name__ == "__main__":
    print(lu_seconds(int(sys.argv[1])))
