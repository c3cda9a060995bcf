"""Wall and CPU time of one recognition call by activity (A*, smoothing), for `RecognitionTimings`."""

from __future__ import annotations

import time

from igp2_sumo.recognition.results import RecognitionTimings


class ActivityClock:
    """Wall and CPU time of one call by activity; sections may nest (the outer one counts)."""

    __slots__ = ("astar", "smoothing", "astar_cpu", "smoothing_cpu", "searches", "expansions", "smoothings",
                 "plans_reused", "smoothings_reused", "_open")

    def __init__(self):
        self.astar = self.smoothing = self.astar_cpu = self.smoothing_cpu = 0.0
        self.searches = self.expansions = self.smoothings = self.plans_reused = self.smoothings_reused = 0
        self._open = None

    def start(self, what: str):
        if self._open is not None:
            return None
        self._open = what
        return (what, time.perf_counter(), time.process_time())

    def stop(self, token) -> None:
        if token is None:
            return
        what, wall, cpu = token
        self._open = None
        setattr(self, what, getattr(self, what) + time.perf_counter() - wall)
        setattr(self, what + "_cpu", getattr(self, what + "_cpu") + time.process_time() - cpu)


    def timings(self, started: float, started_cpu: float, r_hat: float = 0.0,
                r_hat_cached: int = 0) -> RecognitionTimings:
        """The call's timings; `started`, `started_cpu` are its perf_counter and process_time at the start."""
        return RecognitionTimings(total=time.perf_counter() - started, astar=self.astar, smoothing=self.smoothing,
                                  r_hat=r_hat, searches=self.searches, expansions=self.expansions,
                                  smoothings=self.smoothings, r_hat_cached=r_hat_cached,
                                  total_cpu=time.process_time() - started_cpu, astar_cpu=self.astar_cpu,
                                  smoothing_cpu=self.smoothing_cpu, plans_reused=self.plans_reused,
                                  smoothings_reused=self.smoothings_reused)
