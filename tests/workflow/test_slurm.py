"""The quick phase-plane chunk jobs through a real single-node SLURM (``--executor slurm``
with the project's profile) give the numbers of the local run."""

import numpy as np
import pytest

from conftest import copy_workflow, job_counts, requires_slurm, snakemake
from local_slurm import PARTITION, local_slurm

pytestmark = pytest.mark.workflow


@requires_slurm
def test_phase_plane_chunks_run_through_slurm(quick_run, tmp_path):
    from leishsim.io import read_table

    root = copy_workflow(tmp_path / "workflow")
    target = "results/phase_planes/puller.parquet"
    with local_slurm(tmp_path / "slurm") as environment:
        run = snakemake(target, "--profile", "config/profiles/slurm", "--configfile", "config/quick.yaml",
                        "--jobs", "3", "--latency-wait", "5", "--slurm-no-account",
                        "--slurm-status-command", "squeue", "--slurm-init-seconds-before-status-checks", "2",
                        "--default-resources", f"slurm_partition={PARTITION}", "runtime=10", "mem_mb=1000",
                        cwd=root, env=environment)
    assert run.returncode == 0, run.stderr[-4000:]
    output = run.stdout + run.stderr
    assert "has been submitted with SLURM jobid" in output
    assert job_counts(output)["phase_plane_chunk"] == 2  # 3 angles, thetas_per_job 2
    cluster, local = read_table(root / target)[0], read_table(quick_run / target)[0]
    numeric = local.select_dtypes("number").columns
    np.testing.assert_allclose(cluster[numeric].to_numpy(), local[numeric].to_numpy(), rtol=1e-12, atol=1e-15)
