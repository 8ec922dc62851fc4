"""One re-evaluation timer for Snakemake's job scheduler, where its own code starts one a pass.

Snakemake 9's ``JobScheduler`` (snakemake/scheduling/job_scheduler.py, 9.27) ends every pass
of its scheduling loop by starting a ``threading.Timer`` that wakes the loop again one
rate-limit span later (``--max-jobs-per-timespan``, 1 s by default), so that jobs held back
by the limit are started once it allows. The pass that timer wakes starts a timer in its
turn, and so does every pass woken by anything else (a job that finished). Each finished job
therefore starts a chain of timers that lasts until the run ends: after k jobs the loop is
woken k times a second, and each pass looks at every job ready to run. In the paper run the
``snakemake`` process took a quarter of a core by its last hour (README, Performance).

:func:`keep_one_reevaluation_timer` replaces the method that starts the timer by one that
starts it only when none is pending. The loop is still woken one span after every pass that
needs it, which is all the rate limit asks for, but once a span rather than once a span per
finished job. The timer is a daemon thread, so a finished run exits at once instead of
waiting out its last timers. Nothing is changed where the scheduler has no such method (a
Snakemake whose loop works otherwise).
"""

import threading

#: the method of Snakemake 9.27's JobScheduler that starts the timer (its name's spelling)
TIMER_METHOD = "_schedule_reevalutation"


def _schedule_one_reevaluation(scheduler, delay):
    """Start the timer that wakes ``scheduler``'s loop (its ``_open_jobs`` semaphore) after
    ``delay`` seconds, unless one is pending. The flag is cleared before the loop is woken,
    so the pass the timer wakes can start the next."""
    if getattr(scheduler, "_leishsim_reevaluation_pending", False):
        return
    scheduler._leishsim_reevaluation_pending = True

    def wake():
        scheduler._leishsim_reevaluation_pending = False
        scheduler._open_jobs.release()

    timer = threading.Timer(delay, wake)
    timer.daemon = True
    timer.start()


def keep_one_reevaluation_timer(scheduler_class):
    """Make ``scheduler_class`` (Snakemake's ``JobScheduler``) keep at most one pending
    re-evaluation timer (module docstring); True if it had the method to replace."""
    if not callable(getattr(scheduler_class, TIMER_METHOD, None)):
        return False
    setattr(scheduler_class, TIMER_METHOD, _schedule_one_reevaluation)
    return True
