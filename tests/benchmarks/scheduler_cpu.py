"""Benchmark: the CPU time Snakemake's own process takes while it runs a workflow.

The jobs are other processes; what Snakemake itself spends (parsing, the DAG, and the
scheduler's passes, which look up every input of every job ready to run) is taken from
the two cores the jobs share. This runs ``snakemake ARGS`` in a checkout, reads the main
process's user and system time from /proc every half second until it exits, and prints
them with the wall time and the share of one core. A dense LU of the paper's system (984
unknowns, default threads) is timed before the run, as the yardstick of the day.
Run: python tests/benchmarks/scheduler_cpu.py CHECKOUT snakemake-arguments...
  e.g. python tests/benchmarks/scheduler_cpu.py /tmp/copy --cores 2 --configfile config/quick.yaml -- all
"""

import os
import subprocess
import sys
import time

from yardstick import lu_seconds_default_threads  # tests/benchmarks/

TICKS = os.sysconf("SC_CLK_TCK")


def own_cpu_seconds(pid):
    """User + system seconds of the process ``pid`` itself (not its children), or None once it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as stat:
            fields = stat.read().rsplit(")", 1)[1].split()
    except (FileNotFoundError, ProcessLookupError):
        return None
    return (int(fields[11]) + int(fields[12])) / TICKS  # utime and stime, fields 14 and 15 of stat(5)


def main(checkout, arguments):
    lu = lu_seconds_default_threads(984)
    start = time.perf_counter()
    process = subprocess.Popen([sys.executable, "-m", "snakemake", *arguments], cwd=checkout,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    cpu = 0.0
    while process.poll() is None:
        cpu = own_cpu_seconds(process.pid) or cpu
        time.sleep(0.5)
    wall = time.perf_counter() - start
    print(f"yardstick: scipy.linalg.lu_factor of 984 x 984, default threads: {1e3 * lu:.1f} ms")
    print(f"snakemake {' '.join(arguments)} in {checkout}: exit {process.returncode}, wall {wall:.0f} s, "
          f"Snakemake's own CPU {cpu:.1f} s (at least; read every 0.5 s), {cpu / wall:.1%} of one core")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
