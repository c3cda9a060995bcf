"""A rule-based gap-acceptance planner as a plug-in: `--planner examples/gap_acceptance.py:make_planner`.

The IDM lane follower of idm_follower.py (same lanes, no lane changes, same IDM constants),
plus the classic rule for junctions without a traffic light: where the ego's connection must
yield (SUMO's right-of-way table, `Junction.prohibitors`), it treats the stop line as a
standing obstacle until every vehicle on a prohibiting connection arrives at the junction
either before the ego by `clear_before` or after it by at least the critical gap, and no
such vehicle is inside the junction. Once accepted near the line the ego goes (it does not
stop again in the junction). Public API only, as idm_follower.py.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))   # the sibling example, also when loaded by path

from idm_follower import IDMFollower, IDMParams  # noqa: E402

from igp2_sumo import AgentState, Frame  # noqa: E402
from igp2_sumo.map import Connection, Lane, RoadMap  # noqa: E402


@dataclass(frozen=True)
class GapParams:
    """The gap-acceptance rule's constants."""

    critical_gap: float = 4.0        # [s] a foe must arrive this long after the ego reaches the line
    clear_before: float = 1.5        # [s] ... or this long before it (it has gone by then)
    lookahead: float = 40.0          # [m] the rule applies from this distance to the stop line
    commit_distance: float = 3.0     # [m] a gap accepted this close to the line is taken
    approach_length: float = 80.0    # [m] how far up a foe's approach vehicles are considered


class GapAcceptancePlanner(IDMFollower):
    """IDMFollower that waits at give-way lines for a gap of at least `critical_gap` [s]."""

    macro_action = "GapAcceptance"

    def __init__(self, road_map: RoadMap, ego_state: AgentState, goal, params: IDMParams = IDMParams(),
                 gap: GapParams = GapParams()):
        super().__init__(road_map, ego_state, goal, params)
        self.gap = gap
        self.committed: set[str] = set()     # connections whose gap the ego has taken

    def _give_way_lines(self):
        """(path position of the stop line [m], connection, its prohibitors) of the ego's yielding entries."""
        for k, lane in enumerate(self.lanes):
            connection = lane.connection if lane.is_internal else None
            if (connection is None or connection.junction is None or connection.tls_id is not None
                    or connection.via[:1] != (lane,)):
                continue
            foes = connection.junction.prohibitors(connection)
            if foes:
                yield self.lane_starts[k], connection, foes

    def _foe_arrivals(self, frame: Frame, foes: list[Connection]) -> list[float]:
        """Per observed vehicle on a prohibiting connection: its time [s] to the junction (0 inside it)."""
        approach: dict[str, tuple[Lane, float]] = {}    # lane id -> (lane, length between its end and the junction)
        inside: set[str] = set()
        for foe in foes:
            inside.update(lane.id for lane in foe.via)
            frontier = [(foe.from_lane, 0.0)]
            while frontier:
                lane, beyond = frontier.pop()
                if lane.id in approach and approach[lane.id][1] <= beyond:
                    continue
                approach[lane.id] = (lane, beyond)
                if beyond + lane.length < self.gap.approach_length:
                    frontier += [(prev, beyond + lane.length) for prev in lane.previous_lanes]
        times = []
        for agent in frame.others.values():
            lane_id = agent.lane_id
            if lane_id is None:
                lane = self.road_map.best_lane_at(agent.state.position, agent.state.heading)
                lane_id = lane.id if lane is not None else None
            if lane_id in inside:
                times.append(0.0)
            elif lane_id in approach:
                lane, beyond = approach[lane_id]
                s = float(lane.local_coordinates(agent.state.position)[0])
                distance = max(lane.length - s, 0.0) + beyond - agent.state.dims.length / 2
                times.append(max(distance, 0.0) / max(agent.state.speed, 0.5))
        return times

    def obstacles(self, frame: Frame) -> list[tuple[float, float]]:
        found = super().obstacles(frame)
        front = self.s + self.dims.length / 2
        for line, connection, foes in self._give_way_lines():
            key = f"{connection.from_lane.id}>{connection.to_lane.id}"
            distance = line - front
            if key in self.committed or distance < -0.5 or distance > self.gap.lookahead:
                continue
            ego_arrival = distance / max(self.speed, 1.0)
            blocked = any(t == 0.0 or ego_arrival - self.gap.clear_before < t < ego_arrival + self.gap.critical_gap
                          for t in self._foe_arrivals(frame, foes))
            if blocked:
                found.append((distance, 0.0))
            elif distance < self.gap.commit_distance:
                self.committed.add(key)
        return found


def make_planner(planner: str, road_map: RoadMap, ego_state: AgentState, goal, params, seed: int):
    """The factory `--planner examples/gap_acceptance.py:make_planner` calls (constants above)."""
    return GapAcceptancePlanner(road_map, ego_state, goal)


__all__ = ["GapAcceptancePlanner", "GapParams", "make_planner"]
