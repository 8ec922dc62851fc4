"""Set-up shared by the workflow's scripts: threads, logging and the failure of one Snakemake job.

A job that fails leaves its reason, one line starting with :data:`REASON_PREFIX`, last in its
log and on the terminal; the Snakefile's ``onerror`` handler prints the reason of every job
that failed once Snakemake has finished reporting (:func:`failure_reasons`), so that it is
what the user reads last.
"""

import contextlib
import logging
import os
import re
import sys
import traceback
from pathlib import Path

#: how a failed job's reason line starts (rule name, then error type and message)
REASON_PREFIX = "leishsim, rule "
#: where the workflow writes its outputs: a damaged file there is rebuilt by deleting it
RESULTS = Path("results")


def configure_threads(threads):
    """Run Numba's parallel loops, and OpenCV's where the job's modules use it, on
    ``threads`` threads (≥ 1). OpenCV is not imported for a job that does not use it (a
    quarter of a second of every solver job's start-up); the package's modules that use
    it import it at their top, before a script enters :func:`snakemake_job`."""
    import numba

    threads = max(1, int(threads))
    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    if "cv2" in sys.modules:
        sys.modules["cv2"].setNumThreads(threads)


@contextlib.contextmanager
def snakemake_job(smk):
    """Context of a script run by Snakemake's ``script:`` directive.

    Sends logging, stdout and stderr to the job's first log file and sets the thread count
    from ``smk.threads``. An error ends the job with exit status 1: its traceback goes to the
    log, followed by the one-line reason (:func:`failure_reason`), which also goes to the
    terminal, without a second copy of the traceback there.
    """
    with open(smk.log[0], "w") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
        logging.basicConfig(stream=log, level=logging.INFO, force=True,
                            format="%(asctime)s %(levelname)s %(name)s: %(message)s")
        configure_threads(smk.threads)
        logging.getLogger("leishsim").info("rule %s, %d thread(s)", smk.rule, smk.threads)
        try:
            yield
        except Exception as error:
            traceback.print_exc(file=log)
            reason = failure_reason(smk.rule, error)
            print(reason, file=log)
            print(reason, file=sys.__stderr__)
            raise SystemExit(1) from None
        except BaseException:  # an interrupt: logged, and left to end the job as it would
            traceback.print_exc(file=log)
            raise


def failure_reason(rule, error):
    """The line that says why a job of ``rule`` failed: "leishsim, rule <rule>: <error type>:
    <message>", the message on one line. A damaged file (:class:`leishsim.io.DamagedFile`)
    under :data:`RESULTS` is a workflow output, so the line adds the command that rebuilds it."""
    reason = f"{REASON_PREFIX}{rule}: {type(error).__name__}: {' '.join(str(error).split())}"
    result_files = sys.modules.get("leishsim.io")  # a job that never imported it raised no DamagedFile
    if result_files is not None and isinstance(error, result_files.DamagedFile) and _under(error.path, RESULTS):
        path = os.path.relpath(error.path)
        reason += (f"; {path} is a workflow output, to rebuild it: rm {path}, then rerun the same "
                   "snakemake command")
    return reason


def _under(path, folder):
    return Path(path).resolve().is_relative_to(folder.resolve())


def failure_reasons(snakemake_logs):
    """The reason line of each job that failed in a run, read from the run's Snakemake log
    files (``snakemake_logs``: a path or a list, the ``log`` of an ``onerror`` handler).

    Snakemake reports a failed job as an "Error in rule <rule>:" block whose "log:" line
    names the job's logs; the reason is the last line of those logs that starts with
    :data:`REASON_PREFIX`, or, for a job that died before writing one (killed, out of
    memory), "rule <rule> failed, see <logs>". (The jobs of a Snakemake group are reported
    inside the group's block and are not read; the workflow defines no groups.)
    """
    paths = [snakemake_logs] if isinstance(snakemake_logs, (str, os.PathLike)) else snakemake_logs
    text = "".join(Path(path).read_text(errors="replace") for path in paths if Path(path).is_file())
    reasons = []
    for rule, block in re.findall(r"^Error in rule (\w+):\n((?:[ \t].*\n)*)", text, re.MULTILINE):
        logs = re.search(r"^\s+log: (.*?) \(check log", block, re.MULTILINE)
        logs = logs.group(1).split(", ") if logs else []
        lines = [line for log in logs if Path(log).is_file()
                 for line in Path(log).read_text(errors="replace").splitlines() if line.startswith(REASON_PREFIX)]
        reasons.append(lines[-1] if lines else f"rule {rule} failed, see {', '.join(logs) or 'the output above'}")
    return list(dict.fromkeys(reasons))
