"""Benchmark: the paper configuration's costliest jobs, run as the workflow runs them.

In a copy of the workflow (the repository's own files, no results), with the paper's
config/config.yaml, it runs Snakemake on

- two long-time runs of the pusher near the wall (h = 0.4, θ = π/2, g = 1e4, the paper's
  mesh and step), of 2 and of 6 beats: their difference over 4 is one beat near the wall,
  without the job's start-up and first beat;
- the puller's phase plane (Fig. 6a, 21 angles in the config's chunk jobs): its
  job-seconds over 21 are one angle as workflow jobs, start-up and phase states included;
- the near-contact study (results/tables/near_contact_convergence.csv): its job-seconds in
  all, and whether every row converged.

A one-beat run compiles the kernels first, so that no timed job carries the compilation.
The long-time runs and the plane run on one core (--cores 1, so no job shares the machine);
the near-contact jobs, of one thread each as every job, on two (two at a time). Each figure is printed in
seconds and in dense-LU equivalents: the seconds over scipy.linalg.lu_factor of the paper's
984 × 984 system with the default threads, timed in the same run.
Run: python tests/benchmarks/workflow_jobs.py [long_time] [phase_plane] [near_contact] [--keep DIR]
(default: all three; --keep leaves the workflow copy and its results in DIR).
"""

import sys
import tempfile
from pathlib import Path

import pandas as pd
import yaml

from workflow_copy import benchmark_seconds, copy_workflow, snakemake  # tests/benchmarks/
from yardstick import lu_seconds_default_threads  # tests/benchmarks/

SIZE = 984
NEAR_WALL = {"mode": "pusher", "theta_over_pi": 0.5, "h": 0.4, "wall_force": 10000.0}
RUNS = {"bench_near_wall_2": 2, "bench_near_wall_6": 6}
#: a run that compiles the package's kernels into the copy's Numba cache before the timed jobs
#: (the cache is keyed on the source files' paths, so the copy starts without one, and the
#: first job would carry the compilation); its start differs, so it is not cut from them
WARM_UP = {"bench_warm_up": {**NEAR_WALL, "h": 0.5, "beats": 1}}


def run(root, cores, *targets):
    """Snakemake on ``cores`` cores with the paper config and the benchmark's runs."""
    snakemake(root, "--cores", str(cores), targets=targets, configfiles=("config/config.yaml", "bench.yaml"))


def main(parts, keep=None):
    lu = lu_seconds_default_threads(SIZE)
    print(f"yardstick: scipy.linalg.lu_factor of {SIZE} x {SIZE}, default threads: {1e3 * lu:.1f} ms")
    with tempfile.TemporaryDirectory() as folder:
        root = copy_workflow(Path(keep or folder) / "workflow")
        config = yaml.safe_load((root / "config" / "config.yaml").read_text())
        runs = {name: {**NEAR_WALL, "beats": beats} for name, beats in RUNS.items()}
        (root / "bench.yaml").write_text(yaml.safe_dump({"long_time": {"runs": {**runs, **WARM_UP}}}))
        run(root, 1, *(f"results/trajectories/{name}.parquet" for name in WARM_UP))
        if "long_time" in parts:
            run(root, 1, *(f"results/trajectories/{name}.parquet" for name in RUNS))
            beat = (benchmark_seconds(root, "trajectories/bench_near_wall_6.tsv")
                    - benchmark_seconds(root, "trajectories/bench_near_wall_2.tsv")) / 4
            print(f"one beat near the wall in a long-time run job: {beat:.2f} s = {beat / lu:.0f} LU")
        if "phase_plane" in parts:
            run(root, 1, "results/phase_planes/puller.parquet")
            chunks = sorted((root / "results" / "benchmarks" / "phase_planes" / "puller").glob("*.tsv"))
            plane = sum(benchmark_seconds(root, path.relative_to(root / "results" / "benchmarks")) for path in chunks)
            angles = config["phase_planes"]["planes"]["puller"]["theta_over_pi"]["points"]
            print(f"the puller's phase plane: {len(chunks)} chunk jobs, {plane:.0f} job-seconds; one angle "
                  f"{plane / angles:.1f} s = {plane / angles / lu:.0f} LU")
        if "near_contact" in parts:
            run(root, 2, "results/tables/near_contact_convergence.csv")
            records = sorted((root / "results" / "benchmarks" / "validation").glob("near_contact_*.tsv"))
            jobs = [benchmark_seconds(root, path.relative_to(root / "results" / "benchmarks")) for path in records]
            table = pd.read_csv(root / "results" / "tables" / "near_contact_convergence.csv")
            print(f"near-contact study: {len(jobs)} jobs, {sum(jobs) / 60:.1f} job-minutes "
                  f"({', '.join(f'{job:.0f}' for job in jobs)} s); {int(table['converged'].sum())} of {len(table)} "
                  f"rows converged to {config['validation']['near_contact']['tolerance']:g}")
            print(table.to_string())
        print(f"yardstick again: {1e3 * lu_seconds_default_threads(SIZE):.1f} ms")


if __name__ == "__main__":
    arguments = sys.argv[1:]
    keep = arguments[arguments.index("--keep") + 1] if "--keep" in arguments else None
    chosen = [part for part in arguments if part in ("long_time", "phase_plane", "near_contact")]
    main(chosen or ["long_time", "phase_plane", "near_contact"], keep)
