"""Maneuver detection (paper, Section III-D): p(current maneuver) of an observed vehicle.

`ManeuverDetector` is the interface; `SimulatedManeuverDetector` is the paper's simulated
detector (Section IV-B): 0.9 on the maneuver the vehicle is actually executing (the bridge
reads it from SUMO into `ObservedAgent.true_maneuver`), the rest spread uniformly over the
other maneuvers that are applicable in the vehicle's situation. Without the truth it is
uniform over the applicable maneuvers.

Applicability (`applicable_maneuvers`): lane-follow always; lane-change-left/right with a
lane on that side (or while still moving into that side's lane after the lane id switched);
turn-left/right only inside a junction on a connection of that direction; give-way inside a
junction whose connection yields, or on the last stretch before a junction that needs
yielding or a traffic light; stop only when (nearly) standing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from igp2_sumo.core.observation import ManeuverKind, ObservedAgent
from igp2_sumo.map.lane import Lane
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.planlibrary.paths import free_to_pass


@dataclass(frozen=True)
class DetectionParams:
    """Simulated maneuver detector settings."""

    accuracy: float = 0.9            #: probability of the executed maneuver (paper: 0.9)
    stop_speed: float = 0.3          #: [m/s] stop is applicable below this speed
    give_way_distance: float = 30.0  #: [m] give-way is applicable this close to a yielding junction
    lane_change_offset: float = 0.3  #: [m] off-centre towards a side: a lane change into this lane

    RANGES = {"accuracy": "[0, 1]", "stop_speed": ">= 0", "give_way_distance": ">= 0", "lane_change_offset": ">= 0"}


class ManeuverDetector(Protocol):
    """Anything that gives p(current maneuver) for an observed vehicle."""

    def probabilities(self, agent: ObservedAgent, context: DrivingContext) -> dict[ManeuverKind, float]: ...


def agent_lane(agent: ObservedAgent, road_map: RoadMap) -> Lane | None:
    """The planner lane of an observed vehicle: its reported lane id, else the best match."""
    lane = road_map.lanes.get(agent.lane_id) if agent.lane_id else None
    if lane is None:
        lane = road_map.best_lane_at(agent.state.position, agent.state.heading)
    return lane


def _yields_ahead(lane: Lane) -> bool:
    """Whether a vehicle at the end of this normal lane may have to give way (or meet a light)."""
    return any(not free_to_pass(link) for link in lane.successors)


def applicable_maneuvers(agent: ObservedAgent, lane: Lane | None,
                         params: DetectionParams = DetectionParams()) -> list[ManeuverKind]:
    """The maneuvers that make sense for the vehicle where it is, in ManeuverKind order."""
    state = agent.state
    kinds = [ManeuverKind.LANE_FOLLOW]
    if lane is None:
        if state.speed < params.stop_speed:
            kinds.append(ManeuverKind.STOP)
        return kinds
    if lane.is_internal:
        connection = lane.connection
        if connection is not None:
            if connection.direction.is_left:
                kinds.append(ManeuverKind.TURN_LEFT)
            elif connection.direction.is_right:
                kinds.append(ManeuverKind.TURN_RIGHT)
            junction = connection.junction
            if connection.tls_id is not None or (junction is not None and junction.prohibitors(connection)):
                kinds.append(ManeuverKind.GIVE_WAY)
    else:
        _, d = lane.local_coordinates(state.position)
        if lane.left is not None or d < -params.lane_change_offset:
            kinds.append(ManeuverKind.LANE_CHANGE_LEFT)
        if lane.right is not None or d > params.lane_change_offset:
            kinds.append(ManeuverKind.LANE_CHANGE_RIGHT)
        s, _ = lane.local_coordinates(state.position)
        if lane.length - s <= params.give_way_distance and _yields_ahead(lane):
            kinds.append(ManeuverKind.GIVE_WAY)
    if state.speed < params.stop_speed:
        kinds.append(ManeuverKind.STOP)
    order = list(ManeuverKind)
    return sorted(set(kinds), key=order.index)


class SimulatedManeuverDetector:
    """The paper's simulated detector: `accuracy` on the true maneuver, the rest uniform over
    the other applicable maneuvers (renormalised); uniform when the truth is unknown."""

    def __init__(self, params: DetectionParams = DetectionParams()):
        self.params = params

    def probabilities(self, agent: ObservedAgent, context: DrivingContext) -> dict[ManeuverKind, float]:
        lane = agent_lane(agent, context.road_map)
        kinds = applicable_maneuvers(agent, lane, self.params)
        truth = agent.true_maneuver
        if truth is None:
            return {k: 1.0 / len(kinds) for k in kinds}
        others = [k for k in kinds if k is not truth]
        if not others:
            return {truth: 1.0}
        rest = (1.0 - self.params.accuracy) / len(others)
        out = {truth: self.params.accuracy}
        out.update({k: rest for k in others})
        total = sum(out.values())
        return {k: v / total for k, v in out.items()}
