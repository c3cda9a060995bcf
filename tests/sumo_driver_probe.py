"""Run one episode and print the ego's SUMO speed mode and lane-change mode as SUMO reports them.

Used by tests/test_sumo_planner.py in a subprocess (libsumo allows one simulation per
process): `python tests/sumo_driver_probe.py CONFIG PLANNER OUT`. A run hook reads both modes
from SUMO at the start and after every step; one JSON line: the distinct (speed mode,
lane-change mode) pairs seen, the outcome and the number of steps read.
"""

from __future__ import annotations

import json
import sys


class ModeProbe:
    """Run hook: the ego's (speed mode, lane-change mode) at the start and after every step."""

    def __init__(self):
        self.context = None
        self.modes: set[tuple[int, int]] = set()
        self.reads = 0

    def _read(self) -> None:
        vehicle, ego = self.context.sim.vehicle, self.context.ego_id
        if ego in vehicle.getIDList():
            self.modes.add((int(vehicle.getSpeedMode(ego)), int(vehicle.getLaneChangeMode(ego))))
            self.reads += 1

    def on_start(self, context) -> None:
        self.context = context
        self._read()

    def on_step(self, now, cmd) -> None:
        self._read()


def main(config: str, planner: str, out: str) -> None:
    from igp2_sumo.experiments.run import run_episode

    probe = ModeProbe()
    summary = run_episode(config, planner=planner, out_dir=out, hooks=[probe], explanations=False)
    print(json.dumps({"modes": sorted(probe.modes), "outcome": summary.outcome, "reads": probe.reads,
                      "steps": summary.steps}))


if __name__ == "__main__":
    main(*sys.argv[1:4])
