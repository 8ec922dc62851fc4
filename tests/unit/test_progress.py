"""Progress lines: the first at once, then at most one per interval, the last always."""

import logging

from leishsim.progress import Progress


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


def test_lines_are_rate_limited_and_state_rate_and_time_left(caplog):
    clock = Clock()
    progress = Progress("trajectory", 10.0, unit="time units", every=5.0, clock=clock)
    with caplog.at_level(logging.INFO, logger="leishsim"):
        logged = []
        for second in range(1, 13):
            clock.now = float(second)
            logged.append(progress.update(second * 0.5, steps=second, gap=0.0123456))
        progress.finish(6.0, status="completed")
    assert logged == [True, False, False, False, False, True, False, False, False, False, True, False]
    lines = caplog.messages
    assert len(lines) == 4
    # at 6 s: 3 of 10 done since 0.5 at 1 s, i.e. 0.5 per second = 30 per minute, 7 left: 0.2 min
    assert lines[1].startswith("trajectory: 3 of 10 time units (30.0 %), steps 6, gap 0.01235")
    assert "30 time units/min, 6 s so far, about 0.2 min left" in lines[1]
    assert lines[3].startswith("trajectory: 6 of 10 time units (60.0 %), status completed")
