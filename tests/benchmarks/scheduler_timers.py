"""Benchmark: Snakemake's own CPU with its re-evaluation timers as they are and one at a time.

Writes a workflow of JOBS independent jobs (each busy for SECONDS of CPU, no inputs) to a
temporary folder and runs it twice with ``scheduler_cpu.py``: first with Snakemake's scheduler
as it is, then with :func:`leishsim.scheduler_timers.keep_one_reevaluation_timer` applied in
its Snakefile, as the project's Snakefile does. Every finished job starts one more chain of
timers in the first run, so Snakemake's own CPU grows with the jobs; in the second it stays.
Run: python tests/benchmarks/scheduler_timers.py [jobs, default 150] [seconds a job, default 1.5]
"""

import os
import sys
import tempfile
from pathlib import Path

from scheduler_cpu import main as run_and_time  # tests/benchmarks/

PACKAGE = Path(__file__).resolve().parents[2] / "workflow"

SNAKEFILE = """\
import os, sys
if os.environ.get("ONE_TIMER"):
    sys.path.insert(0, {package!r})
    from leishsim.scheduler_timers import keep_one_reevaluation_timer
    from snakemake.scheduling.job_scheduler import JobScheduler
    keep_one_reevaluation_timer(JobScheduler)

rule all:
    input: expand("out/{{i}}.txt", i=range({jobs}))

rule job:
    output: "out/{{i}}.txt"
    shell: "python -c 'import time; t = time.process_time()\\nwhile time.process_time() - t < {seconds}: pass' && touch {{output}}"
"""


def main(jobs=150, seconds=1.5):
    for label, one_timer in (("timers as Snakemake starts them", ""), ("one pending timer", "1")):
        with tempfile.TemporaryDirectory() as folder:
            Path(folder, "Snakefile").write_text(SNAKEFILE.format(package=str(PACKAGE), jobs=int(jobs), seconds=seconds))
            os.environ["ONE_TIMER"] = one_timer
            print(f"{label}:")
            run_and_time(folder, ["--cores", "2", "all"])


if __name__ == "__main__":
    main(*(float(argument) for argument in sys.argv[1:]))
