"""Test-suite set-up shared by every tier, and the quick workflow run of the workflow tier."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

# Numba's on-disk cache lives under .cache/ (git-ignored), as in the workflow.
os.environ.setdefault("NUMBA_CACHE_DIR", str(REPO / ".cache" / "numba"))


def missing_tools(*tools):
    """The tools of ``tools`` that are not on PATH. .ci/run installs every tool the suite uses,
    so under CI (CI set) a missing one is a failure of the set-up, never a reason to skip."""
    missing = [tool for tool in tools if shutil.which(tool) is None]
    if missing and os.environ.get("CI"):
        raise RuntimeError(f"CI lacks {missing}: .ci/run should have installed them")
    return missing


COPIED = ["Snakefile", "config", "envs", "workflow", "paper"]


def snakemake(*arguments, cwd, env=None):
    return subprocess.run([sys.executable, "-m", "snakemake", *arguments], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=3600)


def job_counts(dry_run_output):
    """{rule: job count} from the "Job stats" table of a dry run."""
    table = dry_run_output.split("Job stats:")[1].split("total")[0]
    return {name: int(count) for name, count in re.findall(r"^(\w+)\s+(\d+)\s*$", table, re.MULTILINE)}


def copy_workflow(destination):
    """Copy the workflow's own files (no results) into ``destination``; returns it."""
    destination.mkdir(parents=True, exist_ok=True)
    for name in COPIED:
        source = REPO / name
        if source.is_dir():
            shutil.copytree(source, destination / name, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy2(source, destination / name)
    return destination


@pytest.fixture(scope="session")
def quick_run(tmp_path_factory):
    """A copy of the workflow after ``snakemake all --cores 2 --configfile config/quick.yaml``
    (``--configfile`` takes several files, so the target goes first)."""
    root = copy_workflow(tmp_path_factory.mktemp("workflow"))
    run = snakemake("all", "--cores", "2", "--configfile", "config/quick.yaml", cwd=root)
    assert run.returncode == 0, run.stderr[-4000:]
    return root
