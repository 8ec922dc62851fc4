"""Set-up shared by the workflow's scripts: threads and logging of one Snakemake job."""

import contextlib
import logging
import sys
import traceback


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

    Sends logging, stdout and stderr to the job's first log file, sets the thread
    count from ``smk.threads``, and logs the traceback of any error before Snakemake
    reports the job as failed; the error's message also goes to the terminal.
    """
    with open(smk.log[0], "w") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
        logging.basicConfig(stream=log, level=logging.INFO, force=True,
                            format="%(asctime)s %(levelname)s %(name)s: %(message)s")
        configure_threads(smk.threads)
        logging.getLogger("leishsim").info("rule %s, %d thread(s)", smk.rule, smk.threads)
        try:
            yield
        except BaseException as error:
            traceback.print_exc(file=log)
            print(f"leishsim, rule {smk.rule}: {type(error).__name__}: {error}", file=sys.__stderr__)
            raise
