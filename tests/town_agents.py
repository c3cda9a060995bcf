"""Test-only ego agents for the town runs (tests/test_town_runs.py).

`wrong_turn(planner, road_map, ego_state, goal, params, seed)` has the factory signature the
bridge calls (`igp2-sumo run --agent-factory tests/town_agents.py:wrong_turn`). It drives the
lane-following test agent of tests/bridge_agents.py along a path that leaves the ego's route
at the first junction: from the route's first edge it takes a link into another edge than the
route's second one (a right turn if there is one, else straight on, else left), then follows
that road. The route comes from the environment: TOWN_AGENT_ROUTE, the route's edges separated
by spaces; TOWN_AGENT_SPEED [m/s] sets the speed (default 6).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bridge_agents import LaneFollowerAgent, lane_path  # noqa: E402

from igp2_sumo.map.lane import TurnDirection  # noqa: E402
from igp2_sumo.planlibrary.constant_velocity import lane_following_lanes  # noqa: E402

#: Preference among the links that leave the route (right turns cross the fewest foes).
_PREFERENCE = (TurnDirection.RIGHT, TurnDirection.STRAIGHT, TurnDirection.LEFT)


def wrong_turn_lanes(road_map, ego_state, route_edges: list[str]) -> list:
    """Lanes from the ego's lane through the first junction into an edge off the route."""
    start = road_map.best_lane_at(ego_state.position, ego_state.heading)
    if start is None:
        raise RuntimeError(f"no lane at the ego's start {ego_state.position}")
    first, on_route = route_edges[0], route_edges[1] if len(route_edges) > 1 else None
    options = [c for lane in road_map.edge_lanes(first) for c in lane.outgoing_connections
               if c.to_lane.edge_id != on_route]
    if not options:
        raise RuntimeError(f"no link leaves edge {first} other than along the route")
    options.sort(key=lambda c: _PREFERENCE.index(c.direction) if c.direction in _PREFERENCE else len(_PREFERENCE))
    link = options[0]
    approach = road_map.route(start, link.from_lane)
    if approach is None:
        raise RuntimeError(f"the ego cannot reach lane {link.from_lane.id} from {start.id}")
    return approach + list(link.via) + lane_following_lanes(link.to_lane, 150.0)


class WrongTurnAgent(LaneFollowerAgent):
    """The lane-following test agent (constant speed along a lane path, goals reported at
    1 Hz) on a path that takes another exit than the route at the first junction."""

    def __init__(self, road_map, ego_state, route_edges: list[str], speed: float = 6.0,
                 replan_period: float = 1.0):
        # LaneFollowerAgent.__init__ would plan the path to the goal: set up its fields here.
        self.road_map = road_map
        self.dims = ego_state.dims
        self.lanes = wrong_turn_lanes(road_map, ego_state, route_edges)
        self.path, self.markers = lane_path(self.lanes, ego_state.position)
        self.s = float(self.path.local_coordinates(ego_state.position)[0])
        self.speed = speed
        self.stop_at = self.raise_at = self.stuck_at = None
        self.decel = 3.0
        self.drift = 0.0
        self.offset = 0.0
        self.replan_period = replan_period
        self._next_report = ego_state.time
        self.frames = 0


def wrong_turn(planner, road_map, ego_state, goal, params, seed):
    """The bridge's factory signature; the route from TOWN_AGENT_ROUTE."""
    route = os.environ.get("TOWN_AGENT_ROUTE", "").split()
    if len(route) < 2:
        raise RuntimeError("TOWN_AGENT_ROUTE must name the ego's route edges")
    return WrongTurnAgent(road_map, ego_state, route, speed=float(os.environ.get("TOWN_AGENT_SPEED") or 6.0),
                          replan_period=params.planner.agent.replan_period)
