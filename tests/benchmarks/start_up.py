"""Benchmark: a workflow job's start-up, the imports of its script and the job set-up.

Each job is a fresh Python process that imports its script's modules and then sets its
threads (``leishsim.runtime.configure_threads``, which every ``snakemake_job`` calls).
This times exactly that, in a fresh interpreter per repeat (the median of seven), for
the scripts named on the command line (default: the long-time run's), against the LU
yardstick of the paper's system (984 unknowns, default threads) timed in the same run.
The package's Numba cache is warmed first, as a workflow run leaves it.
Run: python tests/benchmarks/start_up.py [workflow/scripts/<script>.py ...]
"""

import ast
import statistics
import subprocess
import sys
from pathlib import Path

from yardstick import lu_seconds_default_threads  # tests/benchmarks/

REPOSITORY = Path(__file__).resolve().parents[2]
SIZE = 984  # the paper's cell: 3 × 326 vertices + 6


def script_imports(script):
    """The import statements at the top level of a script, as source lines."""
    tree = ast.parse(Path(script).read_text())
    return [ast.unparse(node) for node in tree.body if isinstance(node, (ast.Import, ast.ImportFrom))]


def start_up_seconds(script, repeats=7):
    """Median seconds of a fresh interpreter's imports of ``script`` and the job's thread set-up."""
    program = "\n".join(["import time", "start = time.perf_counter()", *script_imports(script),
                         "from leishsim.runtime import configure_threads", "configure_threads(1)",
                         "print(time.perf_counter() - start)"])
    run = [sys.executable, "-c", program]
    subprocess.run(run, check=True, capture_output=True, cwd=REPOSITORY)  # warm the caches
    return statistics.median(float(subprocess.run(run, check=True, capture_output=True, text=True,
                                                  cwd=REPOSITORY).stdout) for _ in range(repeats))


def main(scripts):
    lu = lu_seconds_default_threads(SIZE)
    print(f"yardstick: scipy.linalg.lu_factor of {SIZE} x {SIZE}, default threads: {1e3 * lu:.1f} ms")
    for script in scripts or ["workflow/scripts/long_time_run.py"]:
        seconds = start_up_seconds(REPOSITORY / script)
        print(f"{script}: start-up {seconds:.2f} s = {seconds / lu:.0f} LU equivalents")


if __name__ == "__main__":
    main(sys.argv[1:])
