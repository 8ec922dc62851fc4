"""The scheduler's re-evaluation timer, one at a time (leishsim.scheduler_timers)."""

import threading
import time

from snakemake.scheduling.job_scheduler import JobScheduler

from leishsim.scheduler_timers import TIMER_METHOD, keep_one_reevaluation_timer


class LoopLike:
    """What the timer method touches of Snakemake's scheduler: the semaphore its loop waits on,
    and a timer method that, as Snakemake's does, starts a new timer on every call."""

    def __init__(self):
        self._open_jobs = threading.Semaphore(0)

    def _schedule_reevalutation(self, delay):
        threading.Timer(delay, self._open_jobs.release).start()


def wakes(scheduler, wait=0.3):
    """How many times the loop was woken within ``wait`` seconds."""
    time.sleep(wait)
    count = 0
    while scheduler._open_jobs.acquire(blocking=False):
        count += 1
    return count


def test_passes_that_each_ask_for_a_timer_wake_the_loop_once_a_span():
    class Patched(LoopLike):
        pass

    assert keep_one_reevaluation_timer(Patched)
    unpatched, patched = LoopLike(), Patched()
    for scheduler in (unpatched, patched):
        for _ in range(5):  # five passes before the first timer fires: five chains unpatched
            getattr(scheduler, TIMER_METHOD)(0.05)
    assert wakes(unpatched) == 5
    assert wakes(patched) == 1
    # the pass the timer woke asks again, and is woken again
    getattr(patched, TIMER_METHOD)(0.05)
    assert wakes(patched) == 1


def test_the_timer_does_not_keep_a_finished_run_alive():
    class Patched(LoopLike):
        pass

    keep_one_reevaluation_timer(Patched)
    before = set(threading.enumerate())
    getattr(Patched(), TIMER_METHOD)(10.0)
    started = [thread for thread in threading.enumerate() if thread not in before]
    assert started and all(thread.daemon for thread in started)


def test_the_pinned_snakemake_has_the_method_and_a_scheduler_without_it_is_left_alone():
    class Copy(JobScheduler):
        pass

    assert keep_one_reevaluation_timer(Copy)
    assert getattr(Copy, TIMER_METHOD) is not getattr(JobScheduler, TIMER_METHOD)

    class Other:
        pass

    assert not keep_one_reevaluation_timer(Other)
    assert not hasattr(Other, TIMER_METHOD)
