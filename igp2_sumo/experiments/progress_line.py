"""The progress line of `igp2-sumo run` on a terminal: simulated time, ego speed, macro action, planning time.

A run hook that redraws one line in place (carriage return, erase to the end of the line) at
most every `interval` seconds of wall time, and erases it when the run ends so that the
summary line stands alone. The CLI adds it only when stderr is a terminal: logs and pipes
get no control characters.
"""

from __future__ import annotations

import shutil
import time
from typing import TextIO

#: Erase from the cursor to the end of the line (ANSI, understood by every terminal emulator).
ERASE_LINE = "\x1b[K"


class ProgressLine:
    """Run hook: the episode's progress as one line redrawn on `stream` (a terminal)."""

    def __init__(self, stream: TextIO, interval: float = 0.25):
        self.stream = stream
        self.interval = float(interval)      # [s] of wall time between redraws
        self.planning_time: float | None = None   # [s] of the last planning step
        self.plans = 0
        self._last_draw = -float("inf")
        self._drawn = False

    def on_plan(self, now: float, frame, report) -> None:
        self.planning_time = float(report.planning_time)
        self.plans += 1

    def on_step(self, now: float, cmd) -> None:
        wall = time.perf_counter()
        if wall - self._last_draw < self.interval:
            return
        self._last_draw = wall
        self.draw(self.text(now, cmd.state.speed, cmd.macro_action))

    def text(self, now: float, speed: float, macro_action: str) -> str:
        """The line: t [s], ego speed [m/s], macro action, last planning time [ms] and planning steps."""
        planning = (f"  planning {1000.0 * self.planning_time:.0f} ms ({self.plans} steps)"
                    if self.planning_time is not None else "")
        return f"t={now:6.1f} s  ego {speed:4.1f} m/s  {macro_action or '-'}{planning}"

    def draw(self, text: str) -> None:
        width = shutil.get_terminal_size((100, 24)).columns
        self.stream.write("\r" + text[:max(width - 1, 10)] + ERASE_LINE)
        self.stream.flush()
        self._drawn = True

    def on_end(self, summary) -> None:
        if self._drawn:
            self.stream.write("\r" + ERASE_LINE)
            self.stream.flush()
            self._drawn = False
