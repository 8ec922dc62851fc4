"""Progress of a long computation, logged as it goes: at most one line every few seconds.

A Snakemake job sends the ``leishsim`` loggers to its log file (:mod:`leishsim.runtime`),
so ``tail -f results/logs/<job>.log`` shows how far a long-time run or a phase-plane
column has come, how fast it goes and about how long it has left. Outside a job the lines
are INFO records that Python's default logging set-up does not show.
"""

import logging
import time


class Progress:
    """Logs "<task>: <done> of <total> <unit> (p %), <fields>, <rate>/min, about m min left".

    ``total`` is the amount of work (a simulated time, a number of grid points) in ``unit``.
    :meth:`update` logs the first call, then at most once per ``every`` seconds of wall time;
    :meth:`finish` logs the last line whatever the time. ``clock`` is the wall clock (s).
    """

    def __init__(self, task, total, *, unit="", every=5.0, logger=None, clock=time.monotonic):
        self.task, self.total, self.unit, self.every = task, float(total), unit, float(every)
        self.logger = logger or logging.getLogger("leishsim.progress")
        self.clock = clock
        self.started = clock()
        self.first = None  # (time, done) of the first update: a resumed run's rate counts from there
        self.last_logged = None

    def update(self, done, **fields):
        """Record that ``done`` of the total is reached; ``fields`` (name: value) are shown as
        they are. Returns True if a line was logged."""
        now = self.clock()
        if self.first is None:
            self.first = (now, float(done))
        if self.last_logged is not None and now - self.last_logged < self.every:
            return False
        self._log(done, now, fields)
        return True

    def finish(self, done, **fields):
        self._log(done, self.clock(), fields, finished=True)

    def _log(self, done, now, fields, finished=False):
        self.last_logged = now
        elapsed = now - self.started
        first_time, first_done = self.first or (self.started, 0.0)
        parts = [f"{self.task}: {done:.6g} of {self.total:.6g}{' ' + self.unit if self.unit else ''}"
                 f" ({100.0 * done / self.total if self.total else 100.0:.1f} %)"]
        for name, value in fields.items():
            shown = f"{value:.4g}" if isinstance(value, float) else str(value)
            parts.append(f"{name.replace('_', ' ')} {shown}")
        rate = (done - first_done) / (now - first_time) if now > first_time else 0.0
        parts.append(f"{rate * 60.0:.4g} {self.unit or 'units'}/min, {elapsed:.0f} s so far")
        if 0 < rate and done < self.total and not finished:
            parts.append(f"about {(self.total - done) / rate / 60.0:.1f} min left")
        self.logger.info(", ".join(parts))
