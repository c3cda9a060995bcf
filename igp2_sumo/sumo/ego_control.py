"""Putting the ego where the agent says, every step, and keeping its SUMO route meaningful.

Measured (DESIGN.md): `moveToXY(ego, "", -1, x_front, y_front, angle, keepRoute=2)` then
`setSpeed(ego, v)` places the ego with zero error through lane changes and junctions.
SUMO's junction foes yield to the ego only if its SUMO route continues past the junction,
so when the agent commits to other lanes the route becomes [current edge, next edges...].
While the ego is inside a junction SUMO's current route edge is still the edge before it
(`getRoute()[getRouteIndex()]`), and a route must start with that edge.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

from igp2_sumo.core.ego import EgoCommand
from igp2_sumo.core.state import AgentState
from igp2_sumo.map import RoadMap
from igp2_sumo.sumo.observer import VehicleSample, front_from_centre, sumo_angle

log = logging.getLogger(__name__)


def route_edges(road_map: RoadMap, lane_ids) -> list[str]:
    """The distinct consecutive normal edges of a lane sequence (internal lanes skipped)."""
    edges: list[str] = []
    for lane_id in lane_ids:
        lane = road_map.lanes.get(lane_id)
        edge = lane.edge_id if lane is not None else lane_id.rsplit("_", 1)[0]
        if edge.startswith(":"):
            continue
        if not edges or edges[-1] != edge:
            edges.append(edge)
    return edges


def edge_successors(road_map: RoadMap) -> dict[str, set[str]]:
    """Normal edge -> the normal edges a connection leads to from any of its lanes."""
    successors: dict[str, set[str]] = {}
    for lane in road_map.lanes.values():
        if lane.is_internal:
            continue
        targets = successors.setdefault(lane.edge_id, set())
        for connection in lane.outgoing_connections:
            targets.add(connection.to_lane.edge_id)
    return successors


@dataclass(frozen=True)
class RouteUpdate:
    """One attempt to change the ego's SUMO route (for the run log)."""

    time: float
    edges: tuple[str, ...]
    accepted: bool
    message: str = ""


#: [m] moveToXY looks for the ego's lane within this distance of the commanded front bumper. A
#: lane more than about 3.5 m further than the nearest one never wins SUMO's lane choice, and
#: one more than half a lane width beyond its edge takes the ego off the network anyway.
MATCH_THRESHOLD = 10.0


class EgoController:
    """Commands the ego in SUMO: position and speed each step, route on commitment changes."""

    def __init__(self, sim, road_map: RoadMap, ego_id: str, exceptions: tuple[type, ...] = (Exception,)):
        self.sim = sim
        self.road_map = road_map
        self.ego_id = ego_id
        self.exceptions = exceptions or (Exception,)
        self.length = 4.5
        self._lane_ids: tuple[str, ...] = ()
        self._pending: list[str] | None = None
        self._successors = edge_successors(road_map)
        self.route_updates: list[RouteUpdate] = []

    def inserted(self) -> bool:
        """Whether the ego is in the simulation now."""
        return self.ego_id in self.sim.vehicle.getIDList()

    def take_control(self) -> None:
        """At insertion: SUMO must neither limit the ego's speed nor change its lanes."""
        self.sim.vehicle.setSpeedMode(self.ego_id, 0)
        self.sim.vehicle.setLaneChangeMode(self.ego_id, 0)
        self.length = float(self.sim.vehicle.getLength(self.ego_id))

    def initial_state(self, time: float) -> AgentState:
        """The ego's centre state as SUMO inserted it."""
        v = self.sim.vehicle
        x, y = v.getPosition(self.ego_id)
        sample = VehicleSample(self.ego_id, (float(x), float(y)), float(v.getAngle(self.ego_id)),
                               float(v.getSpeed(self.ego_id)), 0.0, str(v.getLaneID(self.ego_id)),
                               float(v.getLength(self.ego_id)), float(v.getWidth(self.ego_id)))
        return sample.state(time)

    def command(self, cmd: EgoCommand, time: float) -> tuple[float, float]:
        """Move the ego to the command's state (applied during the next step); returns its front [m]."""
        state = cmd.state
        fx, fy = front_from_centre(state.position, state.heading, self.length)
        v = self.sim.vehicle
        # the commanded front is always near a lane: a small matchThreshold (SUMO's default is
        # 100 m) lets SUMO match it against fewer lanes (costs: benchmarks/README.md, "Bridge")
        v.moveToXY(self.ego_id, "", -1, fx, fy, sumo_angle(state.heading), keepRoute=2, matchThreshold=MATCH_THRESHOLD)
        v.setSpeed(self.ego_id, max(float(state.speed), 0.0))
        lane_ids = tuple(cmd.route_lane_ids or ())
        if lane_ids and lane_ids != self._lane_ids:
            self._lane_ids = lane_ids
            self._pending = route_edges(self.road_map, lane_ids)
        if self._pending:
            self._apply_route(time)
        return fx, fy

    def _apply_route(self, time: float) -> None:
        edges = self._pending
        v = self.sim.vehicle
        try:
            route = v.getRoute(self.ego_id)
            index = v.getRouteIndex(self.ego_id)
        except self.exceptions:
            return
        current = route[index] if 0 <= index < len(route) else v.getRoadID(self.ego_id)
        if current.startswith(":"):
            return      # try again once SUMO knows the ego's edge
        if current in edges:
            new = edges[edges.index(current):]
        else:
            new = [current, *edges]
        self._pending = None
        if tuple(new) == tuple(route[index:]):
            return
        gaps = [(a, b) for a, b in zip(new[:-1], new[1:]) if b not in self._successors.get(a, ())]
        if gaps:
            # SUMO would reject it too (and print to the console): keep the current route.
            message = f"no connection from edge {gaps[0][0]!r} to {gaps[0][1]!r}"
            log.warning("t=%.2f s: ego route %s not applied: %s", time, new, message)
            self.route_updates.append(RouteUpdate(time, tuple(new), False, message))
            return
        try:
            v.setRoute(self.ego_id, new)
            self.route_updates.append(RouteUpdate(time, tuple(new), True))
        except self.exceptions as exc:
            message = " ".join(str(exc).split())
            log.warning("t=%.2f s: SUMO rejected the ego route %s: %s", time, new, message)
            self.route_updates.append(RouteUpdate(time, tuple(new), False, message))
