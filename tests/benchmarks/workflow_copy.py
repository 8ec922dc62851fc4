"""Running Snakemake in a copy of the workflow, for the benchmarks that time its jobs."""

import subprocess
import sys
from pathlib import Path

import pandas as pd

REPOSITORY = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPOSITORY / "tests"))
from conftest import copy_workflow  # noqa: E402 (the tests' copy of the workflow's own files)

__all__ = ["benchmark_seconds", "copy_workflow", "snakemake"]


def snakemake(root, *arguments, targets, configfiles=("config/config.yaml",)):
    """Snakemake in ``root`` with ``arguments`` (such as ``--cores 1``) on ``targets``; the
    config files go before ``--``, as ``--configfile`` takes several."""
    subprocess.run([sys.executable, "-m", "snakemake", *arguments, "--configfile", *configfiles, "--", *targets],
                   cwd=root, check=True, capture_output=True, text=True)


def benchmark_seconds(root, record):
    """The seconds of a job's last run from its ``benchmark:`` record below results/benchmarks/."""
    return float(pd.read_csv(Path(root) / "results" / "benchmarks" / record, sep="\t")["s"].iloc[-1])
