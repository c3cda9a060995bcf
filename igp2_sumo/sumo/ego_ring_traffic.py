"""Random traffic kept around the ego (the paper's town set-up): the "ego-ring" traffic mode.

`EgoRingTraffic.step(sim, ego_id, time)`, called once after every simulation step, keeps the
number of non-ego vehicles within the spawn radius (75 m) of the ego at `count` (8). New
vehicles appear in the ring between the observation radius (50 m) and the spawn radius, on a
random normal lane (never inside a junction), at a random free position, with a random speed
and a random reachable destination; vehicles of ours that drift beyond the spawn radius are
removed, arrivals leave by themselves.

Distances are between SUMO positions (front bumpers) [m]: a vehicle counts when its front is
within the spawn radius of the ego's front; a new one is placed with its front and rear at
least `placement_margin` inside the ring. A vehicle added in one step is inserted by SUMO in
the next `simulationStep`; the following `step` call checks it really appeared and, if SUMO
delayed it (position blocked), withdraws it so that another place is tried.

A config asks for this mode with a processing instruction before its root element
(SUMO ignores it)::

    <?igp2-traffic mode="ego-ring" count="8" observation-radius="50" spawn-radius="75"?>

optionally with `min-gap` [m], `speed-range="5,10"` [m/s] and `vtype`; read it with
:func:`traffic_settings_for_config`. `sim` is the libsumo (or traci) module, passed in.
"""

from __future__ import annotations

import math
import re
from collections import deque
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from igp2_sumo.map import Lane, RoadMap, TurnDirection
from igp2_sumo.map.geometry import boxes_overlap

__all__ = ["EgoRingParams", "EgoRingTraffic", "PI_TARGET", "SpawnRecord", "TRAFFIC_MODES",
           "traffic_settings_for_config"]

#: Processing-instruction target that names a config's traffic mode.
PI_TARGET = "igp2-traffic"
#: SUMO's default standstill gap [m] (vType minGap), part of its insertion check.
SUMO_MIN_GAP = 2.5
#: Lateral offset [m] from its lane's centre above which a vehicle counts as changing lanes.
LANE_CHANGE_OFFSET = 0.05
#: How far [m] along the lane graph a new vehicle's leaders and followers are looked for.
PATH_REACH = 150.0
#: Traffic modes a config may ask for.
TRAFFIC_MODES = ("ego-ring",)
#: Side [m] of the grid cells that index the candidate places (a spawn looks only at the cells
#: around the ego instead of every place of the network).
CELL = 25.0


@dataclass(frozen=True)
class EgoRingParams:
    """Ego-ring traffic: `count` vehicles within `spawn_radius` [m], spawned outside
    `observation_radius` [m], `min_gap` [m] clear on the lane, speeds in `speed_range` [m/s]."""

    mode: str = "ego-ring"
    count: int = 8
    observation_radius: float = 50.0
    spawn_radius: float = 75.0
    min_gap: float = 10.0
    speed_range: tuple[float, float] = (5.0, 10.0)
    vtype: str = "car"
    placement_margin: float = 2.0      # [m] inside the ring, for one step of motion of both
    clearance: float = 1.5             # [m] kept in front of and behind a new vehicle's body
    side_clearance: float = 0.5        # [m] kept beside it (a vehicle on the next lane is fine)
    comfortable_decel: float = 3.0     # [m/s^2] a new vehicle never needs more to stop/follow
    headway: float = 1.0               # [s] time gap a follower keeps on the lane (SUMO's tau)
    attempts_per_step: int = 400       # candidate places checked per step
    sample_spacing: float = 2.0        # [m] between candidate front positions on a lane
    end_clearance: float = 6.0         # [m] from a new vehicle's front to its lane's end
    junction_guard: float = 30.0       # [m] near a junction, nobody else may be this close to it
    id_prefix: str = "ring."

    def __post_init__(self):
        if self.mode not in TRAFFIC_MODES:
            raise ValueError(f"traffic mode {self.mode!r} is not one of {', '.join(TRAFFIC_MODES)}")
        if self.count < 0:
            raise ValueError(f"count must be >= 0, got {self.count}")
        if not 0.0 <= self.observation_radius < self.spawn_radius:
            raise ValueError(f"need 0 <= observation radius < spawn radius, got "
                             f"{self.observation_radius:g} and {self.spawn_radius:g} m")
        lo, hi = self.speed_range
        if not 0.0 <= lo <= hi:
            raise ValueError(f"speed range must be 0 <= min <= max, got {lo:g},{hi:g} m/s")
        if self.min_gap < 0.0:
            raise ValueError(f"min gap must be >= 0, got {self.min_gap:g} m")


@dataclass(frozen=True)
class SpawnRecord:
    """One vehicle the spawner added: when [s], where (lane, front position [m]), how fast
    [m/s], its route, and its front/rear distances to the ego's front at that time [m]."""

    time: float
    vehicle_id: str
    lane_id: str
    pos: float
    speed: float
    route: tuple[str, ...]
    distance: float
    rear_distance: float


@dataclass
class _Other:
    vid: str
    front: np.ndarray
    centre: np.ndarray
    heading: float
    length: float
    speed: float
    lane_id: str
    lane_pos: float
    lateral: float = 0.0        # offset from the lane's centre [m], non-zero while changing lanes
    lane_sumo_length: float = 0.0   # SUMO length of its lane [m]
    width: float = 1.8          # [m]


@dataclass
class _Counters:
    added: int = 0
    inserted: int = 0
    delayed: int = 0           # added but not inserted by SUMO in the next step: withdrawn
    rejected: int = 0          # SUMO refused the add call (e.g. bad speed)
    removed: int = 0           # drifted beyond the spawn radius
    no_place: int = 0          # steps with a deficit but no free candidate place


class EgoRingTraffic:
    """Keeps `params.count` random vehicles within the spawn radius of the ego.

    `rng` is a numpy Generator or a seed; the same seed on the same simulation gives the same
    spawns. `spawns` lists every inserted vehicle, `removed` (time, id) of removals.
    """

    def __init__(self, params: EgoRingParams, road_map: RoadMap, rng=None):
        self.params = params
        self.road_map = road_map
        self.rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        self.spawns: list[SpawnRecord] = []
        self.removed: list[tuple[float, str]] = []
        self.counters = _Counters()
        self._pending: dict[str, SpawnRecord] = {}
        self._ours: set[str] = set()
        self._serial = 0
        self._vtype_ready = False
        self._vehicle_length = 4.5
        self._vehicle_width = 1.8
        self._speed_factor = 1.0
        self._reach: dict[str, tuple[str, ...]] = {}
        self._next_edges = self._edge_graph()
        self._paths: dict[str, tuple[dict[str, float], dict[str, float]]] = {}
        self._junction_cache: dict[str, dict[str, bool]] = {}
        self._sizes: dict[str, tuple[float, float]] = {}     # vehicle -> (length, width) [m], fixed in SUMO
        self._cells: dict[tuple[int, int], np.ndarray] = {}

    # -- set-up -----------------------------------------------------------------------------
    def _edge_graph(self) -> dict[str, set[str]]:
        """Normal edge -> edges it leads to without a U-turn (SUMO's turnaround merges
        produced junction collisions between its own vehicles in OSM networks)."""
        graph: dict[str, set[str]] = {}
        for lane in self.road_map.lanes.values():
            if lane.is_internal:
                continue
            nxt = graph.setdefault(lane.edge_id, set())
            for connection in lane.outgoing_connections:
                if not _is_turnaround(connection):
                    nxt.add(connection.to_lane.edge_id)
        return graph

    def _reachable(self, edge: str) -> tuple[str, ...]:
        """Normal edges reachable from `edge` (itself included), sorted."""
        if edge not in self._reach:
            seen, todo = {edge}, deque([edge])
            while todo:
                for nxt in self._next_edges.get(todo.popleft(), ()):
                    if nxt not in seen:
                        seen.add(nxt)
                        todo.append(nxt)
            self._reach[edge] = tuple(sorted(seen))
        return self._reach[edge]

    def prepare(self, sim) -> None:
        """The one-time set-up (vehicle type, candidate places), before the first `step`; `step`
        does it itself otherwise."""
        self._ensure_vtype(sim)

    def _ensure_vtype(self, sim) -> None:
        if self._vtype_ready:
            return
        vtype = self.params.vtype
        if vtype not in sim.vehicletype.getIDList():
            # A car like routes/*.rou.xml's `car`: 4.5 x 1.8 m, no driver imperfection, exact limits.
            sim.vehicletype.copy("DEFAULT_VEHTYPE", vtype)
            sim.vehicletype.setVehicleClass(vtype, "passenger")
            sim.vehicletype.setLength(vtype, 4.5)
            sim.vehicletype.setWidth(vtype, 1.8)
            sim.vehicletype.setImperfection(vtype, 0.0)
            sim.vehicletype.setSpeedFactor(vtype, 1.0)
            sim.vehicletype.setSpeedDeviation(vtype, 0.0)
        self._vehicle_length = float(sim.vehicletype.getLength(vtype))
        self._vehicle_width = float(sim.vehicletype.getWidth(vtype))
        factor = float(sim.vehicletype.getSpeedFactor(vtype))
        deviation = float(sim.vehicletype.getSpeedDeviation(vtype))
        # Departure speeds above limit x the vehicle's own factor are refused by SUMO.
        self._speed_factor = max(0.1, factor * (1.0 - 2.0 * deviation))
        self._vtype_ready = True
        self._build_candidates()

    def _build_candidates(self) -> None:
        """Front positions [m] on every normal lane where the whole vehicle fits on the lane,
        `end_clearance` before its end."""
        p = self.params
        length = self._vehicle_length
        lanes: list[Lane] = [lane for lane in self.road_map.lanes.values() if not lane.is_internal]
        lane_index, positions, fronts, rears, headings = [], [], [], [], []
        for k, lane in enumerate(lanes):
            # SUMO lane positions (its lane length may differ from the shape's length).
            sumo_length = self._sumo_length(lane)
            scale = lane.length / sumo_length
            first, last = length + 0.5, sumo_length - p.end_clearance
            if last < first:
                continue
            pos = np.arange(first, last + 1e-9, p.sample_spacing)
            lane_index.append(np.full(len(pos), k))
            positions.append(pos)
            fronts.append(lane.position(pos * scale))
            rears.append(lane.position((pos - length) * scale))
            headings.append(np.asarray(lane.heading_at(pos * scale), dtype=float))
        self._lanes = lanes
        if lane_index:
            self._cand_lane = np.concatenate(lane_index)
            self._cand_pos = np.concatenate(positions)
            self._cand_front = np.vstack(fronts)
            self._cand_rear = np.vstack(rears)
            self._cand_heading = np.concatenate(headings)
        else:
            self._cand_lane = np.zeros(0, dtype=int)
            self._cand_pos = np.zeros(0)
            self._cand_front = self._cand_rear = np.zeros((0, 2))
            self._cand_heading = np.zeros(0)
        self._index_cells()

    def _index_cells(self) -> None:
        """Candidate indices (ascending) per CELL x CELL grid cell of their front position."""
        self._cells = {}
        if len(self._cand_pos) == 0:
            return
        keys = np.floor(self._cand_front / CELL).astype(np.int64)
        cells, inverse = np.unique(keys, axis=0, return_inverse=True)
        inverse = inverse.reshape(-1)
        order = np.argsort(inverse, kind="stable")
        ends = np.cumsum(np.bincount(inverse, minlength=len(cells)))
        starts = ends - np.bincount(inverse, minlength=len(cells))
        for (ix, iy), start, end in zip(cells.tolist(), starts.tolist(), ends.tolist()):
            self._cells[(ix, iy)] = order[start:end]

    def _candidates_near(self, xy: np.ndarray, reach: float) -> np.ndarray:
        """Indices (ascending) of every candidate whose front may be within `reach` [m] of `xy`
        (all those within it, and some further away)."""
        lo = np.floor((xy - reach) / CELL).astype(np.int64).tolist()
        hi = np.floor((xy + reach) / CELL).astype(np.int64).tolist()
        cells = self._cells
        parts = [cells[(ix, iy)] for ix in range(lo[0], hi[0] + 1) for iy in range(lo[1], hi[1] + 1)
                 if (ix, iy) in cells]
        return np.sort(np.concatenate(parts)) if parts else np.zeros(0, dtype=np.int64)

    # -- the step ---------------------------------------------------------------------------
    def step(self, sim, ego_id: str, time: float) -> None:
        """Confirm last step's insertions, remove our vehicles beyond the spawn radius, add new
        ones for the shortfall (inserted by SUMO in the next step). `sim`: the libsumo module."""
        self._ensure_vtype(sim)
        present = set(sim.vehicle.getIDList())
        self._confirm_pending(sim, present)
        self._ours &= present
        if len(self._sizes) > 4 * len(present) + 64:
            self._sizes = {vid: size for vid, size in self._sizes.items() if vid in present}
        if ego_id not in present:
            return
        get_position = sim.vehicle.getPosition
        ego = np.asarray(get_position(ego_id), dtype=float)
        p = self.params
        within: list[tuple[str, np.ndarray]] = []     # non-ego vehicles within the spawn radius
        nearby: list[tuple[str, np.ndarray]] = []     # further out: still leaders/followers of a new one
        others = sorted(present)
        others.remove(ego_id)
        # front positions [m] and their distances to the ego's front, in one array operation
        fronts = np.array([get_position(vid) for vid in others], dtype=float).reshape(-1, 2)
        distances = np.hypot(fronts[:, 0] - ego[0], fronts[:, 1] - ego[1]).tolist()
        for vid, front, dist in zip(others, fronts, distances):
            if dist <= p.spawn_radius:
                within.append((vid, front))
            elif vid in self._ours:
                sim.vehicle.remove(vid)
                self._ours.discard(vid)
                self.removed.append((time, vid))
                self.counters.removed += 1
            elif dist <= p.spawn_radius + PATH_REACH:
                nearby.append((vid, front))
        deficit = p.count - len(within)
        if deficit <= 0:
            return
        # Everybody around (the ego too) is an obstacle for a new vehicle's place.
        obstacles = [self._describe(sim, vid, front) for vid, front in within + nearby + [(ego_id, ego)]]
        placed = self._spawn(sim, ego, obstacles, deficit, time)
        if placed < deficit:
            self.counters.no_place += 1

    def _size(self, sim, vid: str) -> tuple[float, float]:
        """(length, width) [m] of a vehicle, read from SUMO once."""
        size = self._sizes.get(vid)
        if size is None:
            size = self._sizes[vid] = (float(sim.vehicle.getLength(vid)), float(sim.vehicle.getWidth(vid)))
        return size

    def _describe(self, sim, vid: str, front: np.ndarray) -> _Other:
        heading = math.radians(90.0 - float(sim.vehicle.getAngle(vid)))
        length, width = self._size(sim, vid)
        centre = front - 0.5 * length * np.array([math.cos(heading), math.sin(heading)])
        lane_id = sim.vehicle.getLaneID(vid)
        lane = self.road_map.lanes.get(lane_id)
        speed = float(sim.vehicle.getSpeed(vid))
        if lane is None:   # e.g. an ego moved off its lane by moveToXY: geometry only
            return _Other(vid, front, centre, heading, length, speed, "", 0.0, width=width)
        return _Other(vid, front, centre, heading, length, speed, lane_id,
                      float(sim.vehicle.getLanePosition(vid)), float(sim.vehicle.getLateralLanePosition(vid)),
                      self._sumo_length(lane), width)

    def _confirm_pending(self, sim, present: set[str]) -> None:
        for vid, record in sorted(self._pending.items()):
            if vid in present:
                self.spawns.append(record)
                self._ours.add(vid)
                self.counters.inserted += 1
            else:
                try:
                    sim.vehicle.remove(vid)   # still in SUMO's insertion queue: withdraw it
                except Exception:  # noqa: BLE001 - already gone is fine
                    pass
                self.counters.delayed += 1
        self._pending.clear()

    # -- choosing a place -------------------------------------------------------------------
    def _spawn(self, sim, ego: np.ndarray, obstacles: list[_Other], wanted: int, time: float) -> int:
        p = self.params
        if len(self._cand_pos) == 0:
            return 0
        inner = p.observation_radius + p.placement_margin
        outer = p.spawn_radius - p.placement_margin
        # Only places whose front may be within `outer` can be in the ring (the same places, in
        # the same order, as testing every place of the network).
        near = self._candidates_near(ego, outer + 1.0)
        d_front = np.hypot(*(self._cand_front[near] - ego).T)
        d_rear = np.hypot(*(self._cand_rear[near] - ego).T)
        ring = near[(np.minimum(d_front, d_rear) >= inner) & (np.maximum(d_front, d_rear) <= outer)]
        if len(ring) == 0:
            return 0
        order = self.rng.permutation(ring)[: p.attempts_per_step]
        placed = 0
        for c in order:
            if placed == wanted:
                break
            lane = self._lanes[int(self._cand_lane[c])]
            pos = round(float(self._cand_pos[c]), 2)
            speed = round(self._draw_speed(lane, pos), 2)
            if not self._is_free(lane, pos, c, speed, obstacles):
                continue
            route = self._draw_route(sim, lane)
            if route is None:
                continue
            vid = f"{p.id_prefix}{self._serial}"
            self._serial += 1
            try:
                sim.route.add(f"{vid}.route", list(route))
                sim.vehicle.add(vid, f"{vid}.route", typeID=p.vtype, departLane=str(lane.index),
                                departPos=f"{pos:.2f}", departSpeed=f"{speed:.2f}")
            except Exception:  # noqa: BLE001 - libsumo.TraCIException: try elsewhere
                self.counters.rejected += 1
                continue
            self.counters.added += 1
            record = SpawnRecord(time=float(time), vehicle_id=vid, lane_id=lane.id, pos=pos,
                                 speed=speed, route=tuple(route),
                                 distance=float(np.hypot(*(self._cand_front[c] - ego))),
                                 rear_distance=float(np.hypot(*(self._cand_rear[c] - ego))))
            self._pending[vid] = record
            front = self._cand_front[c]
            h = float(self._cand_heading[c])
            centre = front - 0.5 * self._vehicle_length * np.array([math.cos(h), math.sin(h)])
            obstacles.append(_Other(vid, front, centre, h, self._vehicle_length, speed, lane.id, pos,
                                    0.0, self._sumo_length(lane), self._vehicle_width))
            placed += 1
        return placed

    def _draw_speed(self, lane: Lane, pos: float) -> float:
        """Uniform in the speed range, at most the lane's limit, and slow enough to stop [m/s]
        comfortably before the lane's end (a junction the vehicle may have to yield at)."""
        lo, hi = self.params.speed_range
        v = float(self.rng.uniform(lo, hi)) if hi > lo else lo
        limit = lane.speed_limit * self._speed_factor
        to_end = max(0.0, self._sumo_length(lane) - pos)
        stop = math.sqrt(2.0 * self.params.comfortable_decel * to_end)
        return max(0.0, min(v, limit - 0.01, stop - 0.01))

    def _is_free(self, lane: Lane, pos: float, c: int, speed: float, obstacles: list[_Other]) -> bool:
        """Whether a new vehicle fits at lane position `pos` [m] with speed `speed` [m/s]: no body
        within `clearance` / `side_clearance` [m]; vehicles ahead/behind on its lane or along
        its path `min_gap` plus a headway/braking margin away; nobody else about to enter the
        junction ahead when it starts within `junction_guard` of it."""
        p = self.params
        length = self._vehicle_length
        front = self._cand_front[c]
        h = float(self._cand_heading[c])
        centre = front - 0.5 * length * np.array([math.cos(h), math.sin(h)])
        path = self._path(lane)
        lane_length = self._sumo_length(lane)
        guarded = self._junction_lanes(lane) if lane_length - pos < p.junction_guard else {}
        if obstacles and boxes_overlap(
                centre[0], centre[1], h, length + 2.0 * p.clearance, self._vehicle_width + 2.0 * p.side_clearance,
                [o.centre[0] for o in obstacles], [o.centre[1] for o in obstacles], [o.heading for o in obstacles],
                [o.length for o in obstacles], [o.width for o in obstacles]).any():
            return False
        for o in obstacles:
            # Close to the junction ahead: nobody else may be about to enter it (a vehicle
            # appearing there would make a committed foe brake hard).
            if o.lane_id in guarded and o.lane_id not in path[1] and (
                    guarded[o.lane_id] or o.lane_sumo_length - o.lane_pos < p.junction_guard):
                return False
            gaps: list[tuple[bool, float]] = []     # (other is ahead, bumper-to-bumper gap [m])
            # A vehicle changing lanes occupies both lanes (SUMO's continuous lane change).
            if o.lane_id == lane.id or (abs(o.lateral) > LANE_CHANGE_OFFSET
                                        and o.lane_id in self._neighbour_ids(lane)):
                ahead = o.lane_pos > pos
                gaps.append((ahead, (o.lane_pos - o.length - pos) if ahead else (pos - length - o.lane_pos)))
            if o.lane_id in path[0]:   # on a lane further along: offset from our lane's end
                gaps.append((True, lane_length - pos + path[0][o.lane_id] + o.lane_pos - o.length))
            if o.lane_id in path[1]:   # on a lane before ours: offset from its end to our start
                gaps.append((False, pos - length + path[1][o.lane_id] + o.lane_sumo_length - o.lane_pos))
            for ahead, gap in gaps:
                v_back, v_front = (speed, o.speed) if ahead else (o.speed, speed)
                need = (max(p.min_gap, SUMO_MIN_GAP + v_back * p.headway)
                        + max(0.0, v_back ** 2 - v_front ** 2) / (2.0 * p.comfortable_decel))
                if gap < need:
                    return False
        return True

    def _junction_lanes(self, lane: Lane) -> dict[str, bool]:
        """Lanes of the junction at this lane's end: its internal lanes (-> True) and the other
        lanes entering it (-> False)."""
        if lane.id not in self._junction_cache:
            found: dict[str, bool] = {}
            for connection in lane.outgoing_connections:
                junction = connection.junction
                if junction is None:
                    continue
                for other in junction.connections:
                    if other is None:
                        continue
                    if other.from_lane is not lane:
                        found[other.from_lane.id] = False
                    for internal in other.via:
                        found[internal.id] = True
            self._junction_cache[lane.id] = found
        return self._junction_cache[lane.id]

    def _sumo_length(self, lane: Lane) -> float:
        return lane.sumo_length if lane.sumo_length > 0 else lane.length

    @staticmethod
    def _neighbour_ids(lane: Lane) -> tuple[str, ...]:
        return tuple(n.id for n in (lane.left, lane.right) if n is not None)

    def _path(self, lane: Lane) -> tuple[dict[str, float], dict[str, float]]:
        """Lanes within `PATH_REACH` [m] after this lane's end (-> distance from its end to
        their start) and before its start (-> distance from their end to its start)."""
        if lane.id in self._paths:
            return self._paths[lane.id]
        result = []
        for forward in (True, False):
            found: dict[str, float] = {}
            todo = [(0.0, lane)]
            while todo:
                offset, current = todo.pop()
                links = current.successors if forward else current.predecessors
                for link in links:
                    nxt = link.lane
                    if nxt is lane or found.get(nxt.id, math.inf) <= offset:
                        continue
                    found[nxt.id] = offset
                    further = offset + self._sumo_length(nxt)
                    if further < PATH_REACH:
                        todo.append((further, nxt))
            result.append(found)
        self._paths[lane.id] = (result[0], result[1])
        return self._paths[lane.id]

    def _draw_route(self, sim, lane: Lane) -> tuple[str, ...] | None:
        """The lane's edge, a next edge this lane leads to directly, then a shortest route to a
        random destination reachable from there; just the edge on a dead-end lane."""
        next_edges = sorted({c.to_lane.edge_id for c in lane.outgoing_connections if not _is_turnaround(c)})
        if not next_edges:
            return (lane.edge_id,)
        for _ in range(4):
            nxt = next_edges[int(self.rng.integers(len(next_edges)))]
            reach = self._reachable(nxt)
            dest = reach[int(self.rng.integers(len(reach)))]
            if dest == nxt:
                return (lane.edge_id, nxt)
            try:
                found = sim.simulation.findRoute(nxt, dest, vType=self.params.vtype)
            except Exception:  # noqa: BLE001 - no route known to SUMO
                continue
            edges = tuple(found.edges)
            if edges and edges[0] == nxt and all(b in self._next_edges.get(a, ()) for a, b in zip(edges, edges[1:])):
                return (lane.edge_id, *edges)
        return None

    # -- summaries --------------------------------------------------------------------------
    def count_within(self, sim, ego_id: str) -> int:
        """Non-ego vehicles whose front is within the spawn radius of the ego's front."""
        ego = np.asarray(sim.vehicle.getPosition(ego_id), dtype=float)
        return sum(1 for vid in sim.vehicle.getIDList() if vid != ego_id
                   and float(np.hypot(*(np.asarray(sim.vehicle.getPosition(vid)) - ego))) <= self.params.spawn_radius)


def _is_turnaround(connection) -> bool:
    return connection.direction in (TurnDirection.TURNAROUND, TurnDirection.TURNAROUND_LEFTHAND)


# -- the config's traffic settings ----------------------------------------------------------
_PI_ATTRS = {"mode", "count", "observation-radius", "spawn-radius", "min-gap", "speed-range", "vtype"}


def traffic_settings_for_config(config: str | Path) -> EgoRingParams | None:
    """The traffic a ``.sumocfg`` asks for via ``<?igp2-traffic mode="ego-ring" ...?>``, or None.

    Raises ValueError (naming the file) on an unknown mode, attribute or a bad value.
    """
    from lxml import etree

    config = Path(config)
    try:
        tree = etree.parse(str(config), etree.XMLParser(resolve_entities=False, no_network=True))
    except (OSError, etree.XMLSyntaxError) as exc:
        raise ValueError(f"{config}: cannot read SUMO configuration: {str(exc).splitlines()[0]}") from None
    node = tree.getroot().getprevious()
    while node is not None:
        if isinstance(node, etree._ProcessingInstruction) and node.target == PI_TARGET:
            return _params_from_pi(config, _pseudo_attributes(config, node.text or ""))
        node = node.getprevious()
    return None


_PSEUDO_ATTR = re.compile(r"""\s*([A-Za-z_][\w.-]*)\s*=\s*(?:"([^"]*)"|'([^']*)')\s*""")


def _pseudo_attributes(config: Path, text: str) -> dict[str, str]:
    """`name="value"` pairs of a processing instruction (lxml's own reader skips names with
    a hyphen such as observation-radius)."""
    attrs: dict[str, str] = {}
    pos = 0
    while text[pos:].strip():
        match = _PSEUDO_ATTR.match(text, pos)
        if match is None:
            raise ValueError(f"{config}: <?{PI_TARGET}?>: cannot read {text[pos:].strip()!r} "
                             f"(expected name=\"value\" pairs)")
        attrs[match.group(1)] = match.group(2) if match.group(2) is not None else match.group(3)
        pos = match.end()
    return attrs


def _params_from_pi(config: Path, attrs: dict[str, str]) -> EgoRingParams:
    where = f"{config}: <?{PI_TARGET}?>"
    unknown = sorted(set(attrs) - _PI_ATTRS)
    if unknown:
        raise ValueError(f"{where}: unknown attribute(s) {', '.join(unknown)} "
                         f"(known: {', '.join(sorted(_PI_ATTRS))})")
    if "mode" not in attrs:
        raise ValueError(f'{where}: without mode="..." (one of {", ".join(TRAFFIC_MODES)})')

    def number(key: str, kind=float):
        raw = attrs[key].strip()
        try:
            value = kind(raw)
        except ValueError:
            raise ValueError(f"{where}: {key}={raw!r} is not a valid {kind.__name__}") from None
        if isinstance(value, float) and not math.isfinite(value):
            raise ValueError(f"{where}: {key}={raw!r} is not a finite number")
        return value

    kwargs: dict = {"mode": attrs["mode"].strip()}
    if "count" in attrs:
        kwargs["count"] = number("count", int)
    if "observation-radius" in attrs:
        kwargs["observation_radius"] = number("observation-radius")
    if "spawn-radius" in attrs:
        kwargs["spawn_radius"] = number("spawn-radius")
    if "min-gap" in attrs:
        kwargs["min_gap"] = number("min-gap")
    if "speed-range" in attrs:
        parts = [v for v in attrs["speed-range"].replace(";", ",").split(",") if v.strip()]
        try:
            lo, hi = (float(v) for v in parts)
        except ValueError:
            raise ValueError(f"{where}: speed-range={attrs['speed-range']!r} must be 'min,max' in m/s") from None
        kwargs["speed_range"] = (lo, hi)
    if "vtype" in attrs:
        kwargs["vtype"] = attrs["vtype"].strip()
    try:
        return EgoRingParams(**kwargs)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None
