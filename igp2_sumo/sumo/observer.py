"""What the ego observes each step: a context subscription around it, converted to the planner frame.

A context subscription (radius = observation radius [m]) returns every vehicle nearby with
what changes every step: front position, SUMO angle, speed, acceleration, lane and lateral
speed. A vehicle's length and width are read once, when it is first seen (SUMO keeps them
for the vehicle's life); its stop state, lane position and next link only when the
true-maneuver reader needs them (a nearly standing vehicle). Each subscribed value costs
about 0.25 us to read per vehicle and step (libsumo 1.28), so the subscription holds only
what every step needs. It is anchored on an invisible POI that the bridge moves to the
ego's commanded front bumper before each step, not on the ego itself: measured, once
moveToXY puts the ego more than about half a lane width beyond a lane edge, SUMO takes it
off the network (lane "") and a context subscription on the ego returns nothing at all,
while one on a POI keeps working. The ego's own values come from the context results while
it is on a lane and from a plain subscription otherwise.
Conversion: heading = radians(90 - angle) wrapped to (-pi, pi]; centre = front - (length /
2)(cos h, sin h). Histories start at first sighting; re-entering the radius after an absence
records a gap; arrived vehicles are dropped.
Occlusion: vehicles in `hidden` (a live set, e.g. the scenario events' scripted hiding) and,
with a line-of-sight sensor, vehicles whose outline the ego cannot see enough of are left out
of the frames (kept in `unseen` for the GUI); when they are seen again their history has a gap.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Collection

import numpy as np

from igp2_sumo.core.observation import Frame, History, ManeuverKind, ObservedAgent
from igp2_sumo.core.state import AgentState, VehicleDims
from igp2_sumo.map import RoadMap
from igp2_sumo.sumo.maneuver_truth import ManeuverTruthParams, SumoQueries, classify

# TraCI variable ids (identical in libsumo and traci; see traci.constants).
VAR_SPEED = 0x40
VAR_POSITION = 0x42
VAR_ANGLE = 0x43
VAR_LENGTH = 0x44
VAR_WIDTH = 0x4d
VAR_SPEED_LAT = 0x32
VAR_ROAD_ID = 0x50
VAR_LANE_ID = 0x51
VAR_LANEPOSITION = 0x56
VAR_ACCELERATION = 0x72
VAR_STOPSTATE = 0xb5
VAR_ARRIVED_VEHICLES_IDS = 0x7a
CMD_GET_VEHICLE_VARIABLE = 0xa4

#: Id of the POI that anchors the observation (moved to the ego's front every step).
OBSERVER_POI = "igp2.observer"

#: Variables of the context subscription and of the ego's subscription: what changes every step.
SUBSCRIBED = (VAR_POSITION, VAR_ANGLE, VAR_SPEED, VAR_ACCELERATION, VAR_LANE_ID, VAR_SPEED_LAT)

#: Reference wheelbase / length of the default car (VehicleDims), to scale other vehicles.
_WHEELBASE_RATIO = 2.7 / 4.5


def heading_from_sumo(angle_deg: float) -> float:
    """SUMO angle (degrees clockwise from north) -> heading [rad] CCW from +x in (-pi, pi]."""
    h = math.radians(90.0 - angle_deg)
    h = math.atan2(math.sin(h), math.cos(h))
    return math.pi if h == -math.pi else h


def sumo_angle(heading: float) -> float:
    """Heading [rad] -> SUMO angle [deg] in [0, 360)."""
    return (90.0 - math.degrees(heading)) % 360.0


def centre_from_front(front, heading: float, length: float) -> np.ndarray:
    """Vehicle centre [m] from SUMO's front-bumper position."""
    return np.array([front[0] - 0.5 * length * math.cos(heading), front[1] - 0.5 * length * math.sin(heading)])


def front_from_centre(centre, heading: float, length: float) -> tuple[float, float]:
    """SUMO's front-bumper position [m] from the vehicle centre."""
    return (float(centre[0]) + 0.5 * length * math.cos(heading), float(centre[1]) + 0.5 * length * math.sin(heading))


def _plain_fields(cls, names: tuple[str, ...]) -> bool:
    """Whether the frozen dataclass `cls` has exactly the fields `names`, no __post_init__ and
    instances with a __dict__ (so that filling the __dict__ is what its __init__ does)."""
    return (tuple(f.name for f in dataclasses.fields(cls)) == names
            and getattr(cls, "__post_init__", None) is None and "__slots__" not in vars(cls))


_new = object.__new__
_store = object.__setattr__


def _fast_observed_agent(agent_id, state, lane_id, history, true_maneuver, gaps) -> ObservedAgent:
    agent = _new(ObservedAgent)
    _store(agent, "__dict__", {"agent_id": agent_id, "state": state, "lane_id": lane_id, "history": history,
                               "true_maneuver": true_maneuver, "gaps": gaps})
    return agent


def _fast_frame(time, ego, ego_lane_id, others, signals) -> Frame:
    frame = _new(Frame)
    _store(frame, "__dict__", {"time": time, "ego": ego, "ego_lane_id": ego_lane_id, "others": others,
                               "signals": signals})
    return frame


# ObservedAgent and Frame are frozen dataclasses without __post_init__: their __init__ only
# stores the fields, one object.__setattr__ each (about twice the time of filling the
# instance's __dict__ in one go; one ObservedAgent per vehicle and one Frame per step). The
# fast constructors are used only while the classes have exactly these fields.
_observed_agent = (_fast_observed_agent if _plain_fields(
    ObservedAgent, ("agent_id", "state", "lane_id", "history", "true_maneuver", "gaps")) else ObservedAgent)
_frame = _fast_frame if _plain_fields(Frame, ("time", "ego", "ego_lane_id", "others", "signals")) else Frame


class VehicleSample:
    """One vehicle at one step, as SUMO reports it (front position, SUMO angle).

    A plain class with slots rather than a frozen dataclass: the observer builds one per
    vehicle per step, and a frozen dataclass's __init__ (one object.__setattr__ per field) was
    most of Observer.read. Treat it as immutable; the heading is computed once.
    """

    __slots__ = ("vehicle_id", "front", "angle", "speed", "acceleration", "lane_id", "length", "width",
                 "lateral_speed", "lane_position", "stop_state", "_heading")

    _FIELDS = __slots__[:-1]

    def __init__(self, vehicle_id: str, front: tuple[float, float], angle: float, speed: float,
                 acceleration: float, lane_id: str, length: float, width: float, lateral_speed: float = 0.0,
                 lane_position: float = 0.0, stop_state: int = 0):
        self.vehicle_id = vehicle_id
        self.front = front                  # [m]
        self.angle = angle                  # [deg] clockwise from north
        self.speed = speed                  # [m/s]
        self.acceleration = acceleration    # [m/s^2]
        self.lane_id = lane_id
        self.length = length                # [m]
        self.width = width                  # [m]
        self.lateral_speed = lateral_speed  # [m/s], positive to the left
        self.lane_position = lane_position  # [m]
        self.stop_state = stop_state
        self._heading = None

    @classmethod
    def from_results(cls, vehicle_id: str, values: dict, length: float, width: float, lane_position: float = 0.0,
                     stop_state: int = 0) -> "VehicleSample":
        """A sample from one vehicle's subscription results (SUBSCRIBED) and its size [m]."""
        # libsumo's subscription results are already Python floats, str and int
        return cls(vehicle_id, values[VAR_POSITION][:2], values[VAR_ANGLE], values[VAR_SPEED],
                   values[VAR_ACCELERATION], values[VAR_LANE_ID], length, width, values.get(VAR_SPEED_LAT, 0.0),
                   lane_position, stop_state)

    def _values(self) -> tuple:
        return tuple(getattr(self, name) for name in self._FIELDS)

    def __eq__(self, other) -> bool:
        if other.__class__ is not self.__class__:
            return NotImplemented
        return self._values() == other._values()

    def __hash__(self) -> int:
        return hash(self._values())

    def __repr__(self) -> str:
        return "VehicleSample(" + ", ".join(f"{n}={getattr(self, n)!r}" for n in self._FIELDS) + ")"

    @property
    def heading(self) -> float:
        h = self._heading
        if h is None:
            h = self._heading = heading_from_sumo(self.angle)
        return h

    @property
    def centre(self) -> np.ndarray:
        return centre_from_front(self.front, self.heading, self.length)

    def dims(self) -> VehicleDims:
        return VehicleDims(length=self.length, width=self.width, wheelbase=_WHEELBASE_RATIO * self.length)

    def state(self, time: float, dims: VehicleDims | None = None) -> AgentState:
        """The sample in the planner frame: centre [m], heading [rad], speed, acceleration."""
        return AgentState(time=time, position=self.centre, heading=self.heading, speed=self.speed,
                          acceleration=self.acceleration, dims=dims or self.dims())


class _Track:
    """Per-vehicle record: size (read once), history, gaps (a tuple, as frames hand it out),
    last sighting."""

    __slots__ = ("length", "width", "half_length", "dims", "history", "gaps", "last_time")

    def __init__(self, length: float, width: float):
        self.length = length                # [m]
        self.width = width                  # [m]
        self.half_length = 0.5 * length     # [m] front bumper -> centre
        self.dims = VehicleDims(length=length, width=width, wheelbase=_WHEELBASE_RATIO * length)
        self.history = History()
        self.gaps: tuple[int, ...] = ()
        self.last_time = -math.inf


class Observer:
    """Reads the ego's surroundings from SUMO every step and keeps per-vehicle histories."""

    def __init__(self, sim, road_map: RoadMap, ego_id: str, radius: float = 50.0,
                 truth_params: ManeuverTruthParams = ManeuverTruthParams(), step_length: float = 0.1,
                 hidden: Collection[str] = (), line_of_sight=None):
        self.sim = sim
        self.road_map = road_map
        self.ego_id = ego_id
        self.radius = float(radius)
        self.truth_params = truth_params
        self.step_length = float(step_length)
        self.queries = SumoQueries(sim, road_map)
        self._tracks: dict[str, _Track] = {}
        self._ego_size: tuple[float, float] | None = None
        self._results: dict[str, dict] = {}          # this step's subscription values, ego excluded
        self._samples: dict[str, VehicleSample] | None = None
        self._signal_cache: dict[str, tuple[str, dict[str, str]]] = {}
        self._signals_key: list = []
        self._signals: dict[str, str] = {}
        self._tls_positions: list[tuple[str, tuple[float, float]]] | None = None
        self.ego_sample: VehicleSample | None = None
        self.hidden = hidden                # vehicle ids left out of the frames (scripted occlusion)
        self.line_of_sight = line_of_sight  # a line_of_sight.LineOfSight, or None: everything in the radius
        #: This step's vehicles in the radius that the ego cannot see (id -> subscription values).
        self.unseen: dict[str, dict] = {}
        #: Whether SUMO reported the ego as arrived (the end of its SUMO route) in the last read.
        self.ego_arrived = False

    def subscribe(self) -> None:
        """Create the subscriptions (after the ego was inserted)."""
        x, y = self.sim.vehicle.getPosition(self.ego_id)
        if OBSERVER_POI not in self.sim.poi.getIDList():
            self.sim.poi.add(OBSERVER_POI, float(x), float(y), (0, 0, 0, 0), "igp2", 0)
        self.sim.poi.subscribeContext(OBSERVER_POI, CMD_GET_VEHICLE_VARIABLE, self.radius, list(SUBSCRIBED))
        self.sim.vehicle.subscribe(self.ego_id, list(SUBSCRIBED))
        self._ego_size = (float(self.sim.vehicle.getLength(self.ego_id)), float(self.sim.vehicle.getWidth(self.ego_id)))
        if self.line_of_sight is not None:
            self.line_of_sight.read_occluders(self.sim)

    def move_to(self, x: float, y: float) -> None:
        """Centre the observation [m] on where the ego's front will be after the next step."""
        self.sim.poi.setPosition(OBSERVER_POI, float(x), float(y))

    def read(self) -> bool:
        """Read this step's subscription results; False when the ego is no longer in SUMO."""
        sim = self.sim
        results = sim.poi.getContextSubscriptionResults(OBSERVER_POI) or {}
        ego_id = self.ego_id
        # The ego is in the context results while it is on a lane (the same values as its own
        # subscription's); reading those as well would cost as much as another vehicle.
        ego_values = results.pop(ego_id, None) or sim.vehicle.getSubscriptionResults(ego_id)
        arrived = sim.simulation.getArrivedIDList()
        if arrived:
            tracks = self._tracks
            for vid in arrived:
                tracks.pop(vid, None)
            self.ego_arrived = ego_id in arrived
        self._results = results
        self._samples = None
        if ego_values:
            if self._ego_size is None:
                self._ego_size = (float(sim.vehicle.getLength(ego_id)), float(sim.vehicle.getWidth(ego_id)))
            self.ego_sample = VehicleSample.from_results(ego_id, ego_values, *self._ego_size)
        else:
            self.ego_sample = None
        if self.unseen:
            self.unseen = {}
        if results and (self.hidden or self.line_of_sight is not None):
            self._occlude(results, ego_values)
        return self.ego_sample is not None

    def _occlude(self, results: dict[str, dict], ego_values) -> None:
        """Move the vehicles the ego cannot see from this step's results to `unseen`."""
        unseen = [vid for vid in self.hidden if vid in results]
        if self.line_of_sight is not None and ego_values:
            sample = self.ego_sample
            unseen += self.line_of_sight.unseen(sample.centre, results, self._size)
        self.unseen = {vid: results.pop(vid) for vid in unseen if vid in results}

    @property
    def samples(self) -> dict[str, VehicleSample]:
        """This step's other vehicles as VehicleSamples (built on demand: the frame reads the
        subscription values directly; stop state and lane position are asked from SUMO here)."""
        if self._samples is None:
            queries = self.queries
            self._samples = {vid: VehicleSample.from_results(vid, values, *self._size(vid), queries.lane_position(vid),
                                                             queries.stop_state(vid))
                             for vid, values in self._results.items()}
        return self._samples

    def _size(self, vehicle_id: str) -> tuple[float, float]:
        """(length, width) [m] of a vehicle, from its track or SUMO."""
        track = self._tracks.get(vehicle_id)
        if track is not None:
            return track.length, track.width
        vehicle = self.sim.vehicle
        return float(vehicle.getLength(vehicle_id)), float(vehicle.getWidth(vehicle_id))

    def lane_id(self, sumo_lane_id: str) -> str | None:
        """The planner's lane id for a SUMO lane id (the same string), or None if not mapped."""
        return sumo_lane_id if sumo_lane_id in self.road_map.lanes else None

    def true_maneuver(self, sample: VehicleSample) -> ManeuverKind:
        """The maneuver SUMO's vehicle is executing (see maneuver_truth)."""
        return self._true_maneuver(sample.vehicle_id, sample.speed, sample.lateral_speed, sample.lane_id)

    def _true_maneuver(self, vehicle_id: str, speed: float, lateral_speed: float, lane_id: str) -> ManeuverKind:
        if not lane_id:
            return ManeuverKind.LANE_FOLLOW     # off the network (only happens to moved vehicles)
        return classify(speed, lateral_speed, lane_id, self.road_map.lanes.get(lane_id), vehicle_id, self.queries,
                        self.truth_params)

    def frame(self, time: float, ego_state: AgentState, true_maneuvers: bool = True) -> Frame:
        """The Frame at `time` [s]: the ego's state and every vehicle in the radius, with each
        vehicle's true maneuver if `true_maneuvers` (else None: for a nearly standing vehicle it
        costs SUMO queries, and an agent reads it only when it plans)."""
        others: dict[str, ObservedAgent] = {}
        contiguous = 1.5 * self.step_length
        tracks = self._tracks
        lanes = self.road_map.lanes
        make_agent, new_state = _observed_agent, AgentState.from_xy
        cos, sin = math.cos, math.sin
        queries, truth_params, follow = self.queries, self.truth_params, ManeuverKind.LANE_FOLLOW
        for vid, values in self._results.items():
            track = tracks.get(vid)
            if track is None:
                track = tracks[vid] = _Track(*self._size(vid))
            elif time - track.last_time > contiguous and len(track.history):
                track.gaps = (*track.gaps, len(track.history))
            heading = heading_from_sumo(values[VAR_ANGLE])
            half = track.half_length
            front = values[VAR_POSITION]    # centre = centre_from_front(front, heading, length), inlined
            speed = values[VAR_SPEED]
            state = new_state(time, front[0] - half * cos(heading), front[1] - half * sin(heading), heading, speed,
                              values[VAR_ACCELERATION], track.dims)
            track.history.append(state)
            track.last_time = time
            lane_id = values[VAR_LANE_ID]
            lane = lanes.get(lane_id)
            # the true maneuver (_true_maneuver, inlined); off the network: lane following
            maneuver = (classify(speed, values.get(VAR_SPEED_LAT, 0.0), lane_id, lane, vid, queries, truth_params)
                        if lane_id else follow) if true_maneuvers else None
            others[vid] = make_agent(vid, state, lane_id if lane is not None else None, track.history, maneuver,
                                     track.gaps)
        ego_lane = self.lane_id(self.ego_sample.lane_id) if self.ego_sample is not None else None
        return _frame(time, ego_state, ego_lane, others,
                      self.signals(ego_state.position) if ego_state is not None else {})

    def signals(self, ego_xy) -> dict[str, str]:
        """Link states ("tls_id:link_index" -> SUMO state character) of the traffic lights whose
        junction is within the observation radius (plus 50 m) of the ego.

        While the lights in reach and their states stay the same (seconds at a time), every
        frame gets the same dict: treat it as read-only.
        """
        reach = (self.radius + 50.0) ** 2
        ex, ey = ego_xy[0], ego_xy[1]
        get_state = self.sim.trafficlight.getRedYellowGreenState
        key = []        # tls id, state, tls id, state, ... of the lights in reach
        for tls_id, (x, y) in self._traffic_lights():
            if not (x - ex) ** 2 + (y - ey) ** 2 > reach:
                key += (tls_id, get_state(tls_id))
        if key != self._signals_key:
            out: dict[str, str] = {}
            cache = self._signal_cache
            for tls_id, state in zip(key[::2], key[1::2]):
                cached = cache.get(tls_id)
                if cached is None or cached[0] != state:
                    cached = cache[tls_id] = (state, {f"{tls_id}:{index}": char for index, char in enumerate(state)})
                out.update(cached[1])
            self._signals_key, self._signals = key, out
        return self._signals

    def _traffic_lights(self) -> list[tuple[str, tuple[float, float]]]:
        """(tls id, junction position [m]) of every traffic light of the map, cached."""
        cached = self._tls_positions
        if cached is None:
            cached = []
            seen = set()
            for junction in self.road_map.junctions.values():
                if junction.tls_id and junction.tls_id not in seen:
                    seen.add(junction.tls_id)
                    cached.append((junction.tls_id, (float(junction.position[0]), float(junction.position[1]))))
            self._tls_positions = cached
        return cached

    def tracked_ids(self) -> list[str]:
        """Vehicles with a history (seen at least once and not arrived)."""
        return list(self._tracks)
