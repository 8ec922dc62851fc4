"""Benchmark: a workflow job on two threads against the same job on one.

On the 2 cores the paper run is timed on, a job of two threads holds both cores, so it pays
only if it runs at least twice as fast as on one: otherwise two jobs of one thread side by
side do more. This runs each named job in a copy of the workflow (the repository's own
files, the paper's config/config.yaml), after a run that builds its inputs and compiles the
kernels: alone on two threads (``--cores 2 --set-threads RULE=2``) and alone on one
(``--cores 1``), interleaved ``repeats`` times, and prints each job's seconds from its
``benchmark:`` record and the work two threads do per core, t₁ / (2 t₂) (1 would be
perfect), against the LU yardstick (984 × 984, default threads) timed before and after.
Run: python tests/benchmarks/job_threads.py [JOB ...] [--repeats N]
(JOB: a name of JOBS below; default: near_contact_000 near_contact_001 drag_difference).
"""

import argparse
import statistics
import tempfile
from pathlib import Path

from workflow_copy import benchmark_seconds, copy_workflow, snakemake  # tests/benchmarks/
from yardstick import lu_seconds_default_threads  # tests/benchmarks/

#: name: (rule, output, benchmark record below results/benchmarks/)
JOBS = {
    **{f"near_contact_{k:03d}": ("near_contact_configuration", f"results/validation/near_contact/{k:03d}.parquet",
                                 f"validation/near_contact_{k:03d}.tsv") for k in range(6)},
    "drag_difference": ("drag_difference", "results/drag/drag_difference.parquet", "drag_difference.tsv"),
    "drag_illustration": ("drag_illustration", "results/drag/cumulative_axial_drag.parquet", "drag_illustration.tsv"),
    "free_swimming": ("free_swimming", "results/trajectories/free_swimming.parquet", "free_swimming.tsv"),
    "beat_plane_roll_rates": ("beat_plane_roll_rates", "results/trajectories/beat_plane_roll_rates.parquet",
                              "trajectories/beat_plane_roll_rates.tsv"),
    "solver_validation": ("solver_validation", "results/validation/solver_cases.parquet", "solver_validation.tsv"),
    "solver_convergence": ("solver_convergence", "results/validation/solver_convergence.parquet",
                           "solver_convergence.tsv"),
}


def job_seconds(root, job, threads):
    """The job's seconds on ``threads`` threads, alone on the machine, from its benchmark record."""
    rule, output, record = JOBS[job]
    (root / output).unlink(missing_ok=True)
    snakemake(root, "--cores", str(threads), "--set-threads", f"{rule}={threads}", targets=[output])
    return benchmark_seconds(root, record)


def main(jobs, repeats):
    lu = lu_seconds_default_threads(984)
    print(f"yardstick: scipy.linalg.lu_factor of 984 x 984, default threads: {1e3 * lu:.1f} ms")
    with tempfile.TemporaryDirectory() as folder:
        root = copy_workflow(Path(folder) / "workflow")
        for job in jobs:
            snakemake(root, "--cores", "2", targets=[JOBS[job][1]])  # its inputs, and the kernels compiled
            times = {2: [], 1: []}
            for _ in range(repeats):
                for threads in times:
                    times[threads].append(job_seconds(root, job, threads))
            two, one = statistics.median(times[2]), statistics.median(times[1])
            print(f"{job}: two threads {', '.join(f'{t:.1f}' for t in times[2])} s; "
                  f"one thread {', '.join(f'{t:.1f}' for t in times[1])} s; "
                  f"work per core on two threads {one / (2 * two):.2f}")
    print(f"yardstick after: {1e3 * lu_seconds_default_threads(984):.1f} ms")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("jobs", nargs="*", default=["near_contact_000", "near_contact_001", "drag_difference"],
                        help=f"any of {', '.join(JOBS)}")
    parser.add_argument("--repeats", type=int, default=2)
    arguments = parser.parse_args()
    unknown = sorted(set(arguments.jobs) - set(JOBS))
    if unknown:
        parser.error(f"no such job: {', '.join(unknown)} (the jobs: {', '.join(JOBS)})")
    main(arguments.jobs, arguments.repeats)
