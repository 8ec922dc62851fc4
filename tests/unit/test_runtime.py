"""The job runner's failure: the traceback in the log, one line of reason last (in the log, on
the terminal and, read back from Snakemake's log of the run, at its end), and the command that
rebuilds a damaged workflow output."""

import logging
from types import SimpleNamespace

import pandas as pd
import pytest

from leishsim.io import DamagedFile, read_table, write_table
from leishsim.runtime import REASON_PREFIX, failure_reason, failure_reasons, snakemake_job


def _job(tmp_path, rule="some_rule"):
    return SimpleNamespace(log=[str(tmp_path / f"{rule}.log")], threads=1, rule=rule)


@pytest.fixture
def root_logging():
    """The job sends the root logger to its log file, which it closes: restored after the test."""
    root = logging.getLogger()
    handlers, level = root.handlers[:], root.level
    yield
    root.handlers[:] = handlers
    root.setLevel(level)


def test_a_failed_job_ends_its_log_with_the_reason_and_exits_without_a_second_traceback(tmp_path, capfd,
                                                                                         root_logging):
    job = _job(tmp_path)
    with pytest.raises(SystemExit) as exit_:
        with snakemake_job(job):
            print("working")
            raise ValueError("the grid has no point\nabove contact")
    assert exit_.value.code == 1
    log = (tmp_path / "some_rule.log").read_text().splitlines()
    assert "working" in log and any(line.startswith("Traceback") for line in log)
    reason = "leishsim, rule some_rule: ValueError: the grid has no point above contact"
    assert log[-1] == reason
    terminal = capfd.readouterr().err
    assert terminal.strip() == reason and "Traceback" not in terminal


def test_an_interrupted_job_logs_its_traceback_and_stays_interrupted(tmp_path, root_logging):
    with pytest.raises(KeyboardInterrupt):
        with snakemake_job(_job(tmp_path)):
            raise KeyboardInterrupt
    log = (tmp_path / "some_rule.log").read_text()
    assert "KeyboardInterrupt" in log and REASON_PREFIX not in log


def test_a_damaged_workflow_output_is_named_with_the_command_that_rebuilds_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    table = tmp_path / "results" / "meshes" / "cell.parquet"
    write_table(pd.DataFrame({"x": range(100)}), table, parameters={})
    table.write_bytes(table.read_bytes()[:50])
    with pytest.raises(DamagedFile) as error:
        read_table("results/meshes/cell.parquet")
    reason = failure_reason("a_figure", error.value)
    assert reason.startswith("leishsim, rule a_figure: DamagedFile: results/meshes/cell.parquet: damaged: "
                             "not a readable parquet table")
    assert reason.endswith("; results/meshes/cell.parquet is a workflow output, to rebuild it: "
                           "rm results/meshes/cell.parquet, then rerun the same snakemake command")
    # a user's own file is not the workflow's to rebuild
    own = failure_reason("track_user_video", DamagedFile(tmp_path / "data" / "cell.avi", "frames 3–9 of 9 unreadable"))
    assert own.endswith("cell.avi: damaged: frames 3–9 of 9 unreadable")


SNAKEMAKE_LOG = """\
Select jobs to execute...
Error in rule phase_plane_chunk:
    message: None
    jobid: 4
    output: results/phase_planes/a.parquet
    log: {first} (check log file(s) for error details)
Error in rule long_time_run:
    jobid: 7
    log: {second}, {other} (check log file(s) for error details)
Shutting down, this might take some time.
"""


def test_the_reasons_of_a_runs_failed_jobs_are_read_back_from_its_log(tmp_path):
    first, second, other = (tmp_path / name for name in ("first.log", "second.log", "other.log"))
    first.write_text(f"Traceback ...\n{REASON_PREFIX}phase_plane_chunk: ValueError: no point\n")
    second.write_text("killed before it could say why\n")
    other.write_text("")
    run_log = tmp_path / "run.snakemake.log"
    run_log.write_text(SNAKEMAKE_LOG.format(first=first, second=second, other=other))
    assert failure_reasons([str(run_log)]) == [
        f"{REASON_PREFIX}phase_plane_chunk: ValueError: no point",
        f"rule long_time_run failed, see {second}, {other}"]
    assert failure_reasons(str(tmp_path / "no_such.log")) == []
