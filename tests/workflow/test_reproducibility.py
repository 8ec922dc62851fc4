"""The numbers reproduce: a fresh quick run against the committed reference values, another
core count, the jobs that an edit or a one-figure request triggers."""

import json
import os

import numpy as np
import pytest

from conftest import copy_workflow, job_counts, snakemake
from reference_values import REFERENCE, differences, key_numbers

pytestmark = pytest.mark.workflow

#: Deterministic code on the same inputs; the slack covers another CPU's floating-point
#: reassociation (SIMD width, thread count) amplified by the solves and time steps.
RTOL, ATOL = 1e-6, 1e-9


def test_key_numbers_match_the_committed_reference(quick_run):
    reference = json.loads(REFERENCE.read_text())
    numbers = key_numbers(quick_run)
    assert len(numbers) > 50
    assert differences(numbers, reference, rtol=RTOL, atol=ATOL) == []


def test_reference_comparison_catches_a_moved_number():
    reference = {"drag/angle/0.6/0.5/1.1": 12.5, "long_time/collision/outcome": "contact"}
    moved = {"drag/angle/0.6/0.5/1.1": 12.5 * (1 + 1e-5), "long_time/collision/outcome": "contact"}
    assert differences(moved, reference, rtol=RTOL, atol=ATOL) == [("drag/angle/0.6/0.5/1.1", moved[
        "drag/angle/0.6/0.5/1.1"], 12.5)]
    assert differences({}, reference, rtol=RTOL, atol=ATOL)[0][1] is None


def test_one_core_gives_the_numbers_of_two(quick_run, tmp_path):
    """The quick run used --cores 2 (two jobs, or two Numba threads per job); here one."""
    from leishsim.io import read_table

    root = copy_workflow(tmp_path)
    targets = ["results/phase_planes/puller.parquet", "results/drag/drag_difference.parquet"]
    run = snakemake(*targets, "--cores", "1", "--configfile", "config/quick.yaml", cwd=root)
    assert run.returncode == 0, run.stderr[-4000:]
    for target in targets:
        one, two = read_table(root / target)[0], read_table(quick_run / target)[0]
        assert list(one.columns) == list(two.columns) and len(one) == len(two)
        numeric = one.select_dtypes("number").columns
        np.testing.assert_allclose(one[numeric].to_numpy(), two[numeric].to_numpy(), rtol=1e-10, atol=1e-13)


def test_a_run_named_alone_builds_the_approach_it_shares_and_no_other_run(tmp_path):
    root = copy_workflow(tmp_path)
    run = snakemake("results/sweeps/body_length_repulsive/000.parquet", "-n", "--configfile", "config/quick.yaml",
                    cwd=root)
    assert run.returncode == 0, run.stderr[-4000:]
    assert job_counts(run.stdout + run.stderr) == {"shared_approach": 1, "sweep_member": 1}
    assert "results/approaches/body_length_passive/000.parquet" in run.stdout


def test_one_figure_builds_only_what_it_needs(tmp_path):
    root = copy_workflow(tmp_path)
    run = snakemake("results/figures/phase_plane_puller.pdf", "-n", "--configfile", "config/quick.yaml", cwd=root)
    assert run.returncode == 0, run.stderr[-4000:]
    chunks = 2  # the quick puller plane's 3 angles, thetas_per_job 2
    assert job_counts(run.stdout + run.stderr) == {"phase_plane_chunk": chunks, "phase_plane_field": 1,
                                                    "phase_portrait": 1, "phase_plane_figure": 1}


def test_editing_a_solver_source_reruns_the_solver_rules(quick_run):
    source = quick_run / "workflow" / "leishsim" / "stokes" / "kernels.py"
    original, before = source.read_text(), source.stat()
    try:
        source.write_text(original + "# edited\n")
        run = snakemake("all", "-n", "--configfile", "config/quick.yaml", cwd=quick_run)
    finally:
        source.write_text(original)
        os.utime(source, ns=(before.st_atime_ns, before.st_mtime_ns))
    assert run.returncode == 0, run.stderr[-4000:]
    jobs = job_counts(run.stdout + run.stderr)
    for rule in ("solver_validation", "drag_difference", "phase_plane_chunk", "long_time_run", "sweep_member",
                 "shared_approach", "free_swimming", "beat_plane_roll_rates"):
        assert rule in jobs, rule
    assert "synthesise_videos" not in jobs and "track_videos" not in jobs
