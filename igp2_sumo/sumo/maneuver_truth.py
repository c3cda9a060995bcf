"""The true current maneuver of a SUMO vehicle, read from what SUMO exposes each step.

The simulated maneuver detector of the paper (0.9 on the executed maneuver) needs the
maneuver a vehicle is really executing. Measured with SUMO 1.28 and `--lanechange.duration`
> 0: during a continuous lane change the lateral speed (`VAR_SPEED_LAT`) is +w/duration
when moving left and -w/duration when moving right, and 0 otherwise; the lane id jumps
half-way; `getLaneChangeState` does not show the manoeuvre. A scheduled stop sets bit 0 of
`VAR_STOPSTATE`. `getNextLinks` gives (lane, hasPrio, isOpen, hasFoe, via, state, dir,
length) for the junction ahead; a minor-road vehicle waiting at the stop line has
hasPrio False.

Order of the decision: STOP, lane change, GIVE_WAY (nearly standing before or inside a
junction without right of way), TURN_LEFT/TURN_RIGHT inside a junction, else LANE_FOLLOW.
Speed, lateral speed and lane come from the observer's subscription every step; the stop
state, lane position and next link are asked only for (nearly) standing vehicles.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, NamedTuple

from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.map import Lane

#: Bit of SUMO's stop state that means "stopped at a scheduled stop".
STOP_STATE_STOPPED = 1


@dataclass(frozen=True)
class ManeuverTruthParams:
    """Thresholds of the true-maneuver reader."""

    lateral_speed: float = 0.05      # [m/s] |lateral speed| above this: a lane change is under way
    stop_speed: float = 0.1          # [m/s] standing still
    give_way_speed: float = 1.0      # [m/s] nearly standing, for GIVE_WAY
    give_way_distance: float = 15.0  # [m] from the end of the lane before the junction

    RANGES = {"lateral_speed": ">= 0", "stop_speed": ">= 0", "give_way_speed": ">= 0", "give_way_distance": ">= 0"}


class NextLink(NamedTuple):
    """The link a vehicle takes at the junction ahead (from `vehicle.getNextLinks`); a named
    tuple, as the observer makes one per nearly standing vehicle per step."""

    has_priority: bool
    is_open: bool
    state: str = ""        # SUMO link state: M m = s w G g r y o O
    direction: str = ""    # s l r t L R


@dataclass(frozen=True)
class ManeuverInputs:
    """What the reader needs of one vehicle at one step (SUMO units: m, m/s)."""

    speed: float
    lateral_speed: float
    lane_id: str
    lane_position: float           # [m] from the start of the lane (front bumper)
    lane_length: float             # [m] SUMO's length of the lane
    stop_state: int = 0
    lane: Lane | None = None       # the planner's lane, if the map has it


class SumoQueries:
    """What `classify` asks SUMO (libsumo or traci module) only when a decision needs it: a
    vehicle's stop state, lane position [m] and next link, and a lane's SUMO length [m] (from
    the map when it has one, cached)."""

    def __init__(self, sim, road_map=None):
        self.sim = sim
        self.lanes = road_map.lanes if road_map is not None else {}
        self._lane_length: dict[str, float] = {}

    def stop_state(self, vehicle_id: str) -> int:
        return self.sim.vehicle.getStopState(vehicle_id)

    def lane_position(self, vehicle_id: str) -> float:
        return self.sim.vehicle.getLanePosition(vehicle_id)

    def lane_length(self, lane_id: str) -> float:
        length = self._lane_length.get(lane_id)
        if length is None:
            lane = self.lanes.get(lane_id)
            length = lane.sumo_length if lane is not None and lane.sumo_length > 0 else None
            if length is None:
                length = float(self.sim.lane.getLength(lane_id))
            self._lane_length[lane_id] = length
        return length

    def next_link(self, vehicle_id: str) -> NextLink | None:
        links = self.sim.vehicle.getNextLinks(vehicle_id)
        if not links:
            return None
        first = links[0]
        return NextLink(bool(first[1]), bool(first[2]), str(first[5]), str(first[6]))


class _Given:
    """`SumoQueries` answered from a ManeuverInputs and a next_link() callable (no SUMO)."""

    def __init__(self, inputs: ManeuverInputs, next_link: Callable[[], NextLink | None]):
        self.inputs = inputs
        self._next_link = next_link

    def stop_state(self, vehicle_id: str) -> int:
        return self.inputs.stop_state

    def lane_position(self, vehicle_id: str) -> float:
        return self.inputs.lane_position

    def lane_length(self, lane_id: str) -> float:
        return self.inputs.lane_length

    def next_link(self, vehicle_id: str) -> NextLink | None:
        return self._next_link()


def classify_maneuver(inputs: ManeuverInputs, next_link: Callable[[], NextLink | None],
                      params: ManeuverTruthParams = ManeuverTruthParams()) -> ManeuverKind:
    """The maneuver a SUMO vehicle is executing; `next_link()` is called only when needed."""
    return classify(inputs.speed, inputs.lateral_speed, inputs.lane_id, inputs.lane, "", _Given(inputs, next_link),
                    params)


def classify(speed: float, lateral_speed: float, lane_id: str, lane: Lane | None, vehicle_id: str, queries,
             params: ManeuverTruthParams = ManeuverTruthParams()) -> ManeuverKind:
    """`classify_maneuver` on the values the observer reads every step (speed, lateral speed
    [m/s], lane); the rest comes from `queries` (a SumoQueries) only when the decision needs
    it: the stop state of a standing vehicle, the lane position and next link of a vehicle
    nearly standing before a junction."""
    if speed < params.stop_speed and queries.stop_state(vehicle_id) & STOP_STATE_STOPPED:
        return ManeuverKind.STOP
    if lateral_speed > params.lateral_speed:
        return ManeuverKind.LANE_CHANGE_LEFT
    if lateral_speed < -params.lateral_speed:
        return ManeuverKind.LANE_CHANGE_RIGHT
    internal = lane_id.startswith(":")
    if speed < params.give_way_speed:
        if internal:
            # (Nearly) standing inside a junction: waiting for a foe, e.g. a left turn
            # yielding to oncoming traffic at the internal stop line.
            return ManeuverKind.GIVE_WAY
        if queries.lane_length(lane_id) - queries.lane_position(vehicle_id) <= params.give_way_distance:
            link = queries.next_link(vehicle_id)
            if link is not None and (not link.has_priority or not link.is_open):
                return ManeuverKind.GIVE_WAY
    if internal and lane is not None and lane.connection is not None:
        direction = lane.connection.direction
        if direction.is_left:
            return ManeuverKind.TURN_LEFT
        if direction.is_right:
            return ManeuverKind.TURN_RIGHT
    return ManeuverKind.LANE_FOLLOW
