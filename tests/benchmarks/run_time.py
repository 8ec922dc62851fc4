"""The job-seconds of a workflow run, per rule family, from its ``benchmark:`` files.

Every heavy rule writes Snakemake's benchmark record (results/benchmarks/**/*.tsv: the
job's wall seconds ``s``, its peak memory, its CPU seconds). This sums the wall seconds per
family, so that a run's time can be read as where it went: the families are the folders and
file names the rules write them under (below). A job of several threads counts its wall
seconds, as the scheduler holds its cores for them. The CPU seconds are left out: Snakemake
samples them every half second for a job's first 15 s and every 30 s after, so a record
misses up to the last 30 s of its job (the paper run's records read about 15, 45, 75, … s).
Run: python tests/benchmarks/run_time.py [results/]
"""

import re
import sys
from pathlib import Path

import pandas as pd

#: (family, pattern of the record's path below results/benchmarks/), the first match wins
FAMILIES = (
    ("phase-plane chunks", r"^phase_planes/"),
    ("near-contact refinement", r"^validation/near_contact_"),
    ("cells as themselves", r"^population/"),
    ("sweep members", r"^sweeps/"),
    ("roll-rate map", r"^trajectories/beat_plane_roll_rates"),
    ("long-time runs", r"^trajectories/"),
    ("shared approaches", r"^approaches/"),
    ("video synthesis", r"^synthesise_video/"),
    ("video tracking", r"^track_video/"),
)


def family(relative):
    """The family of a benchmark record at ``relative`` (a path below results/benchmarks/):
    the first of :data:`FAMILIES` whose pattern matches, else the record's own name."""
    for name, pattern in FAMILIES:
        if re.search(pattern, relative):
            return name
    return Path(relative).stem


def job_seconds(results):
    """One row per family: jobs, job_seconds (wall), longest (wall, one job), sorted by
    job_seconds; a last row "all" sums them."""
    root = Path(results) / "benchmarks"
    records = []
    for path in sorted(root.rglob("*.tsv")):
        record = pd.read_csv(path, sep="\t").iloc[-1]  # the last repeat, as Snakemake writes one per run
        records.append({"family": family(path.relative_to(root).as_posix()), "seconds": float(record["s"])})
    if not records:
        raise FileNotFoundError(f"no benchmark records under {root}: run the workflow first")
    table = pd.DataFrame(records).groupby("family").agg(jobs=("seconds", "size"), job_seconds=("seconds", "sum"),
                                                        longest=("seconds", "max"))
    table = table.sort_values("job_seconds", ascending=False)
    table.loc["all"] = [table["jobs"].sum(), table["job_seconds"].sum(), table["longest"].max()]
    return table


if __name__ == "__main__":
    table = job_seconds(sys.argv[1] if len(sys.argv) > 1 else "results")
    print(table.to_string(float_format=lambda value: f"{value:.0f}"))
