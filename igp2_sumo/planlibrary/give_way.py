"""When a vehicle about to cross a junction must wait: conflict zones and the give-way test.

A connection's conflict zone is the part of its path that the connections it must yield to
(SUMO's response table) pass through or merge into; its priority region is the lanes of
those connections, reaching `approach` metres upstream. Given the other vehicles' predicted
motion (`PredictedAgents`), a vehicle must wait while some vehicle on a priority lane is
predicted in the conflict zone around the time it would get there (policy "predicted",
used by IGP2 and the CVel baselines), or, for the conservative baseline, while any vehicle
is on a priority lane at all (policy "conservative": wait until all have passed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from igp2_sumo.core.predicted import PredictedAgents
from igp2_sumo.map.lane import Connection, Lane
from igp2_sumo.planlibrary.paths import flows_freely

PREDICTED = "predicted"
CONSERVATIVE = "conservative"


@dataclass(frozen=True)
class GiveWayParams:
    """Give-way constants."""

    time_gap: float = 3.0            # [s] a priority vehicle this close in time to the conflict blocks us
    arrival_margin: float = 1.0      # [s] vehicles leaving the zone this long before we arrive still count
    approach: float = 50.0           # [m] how far upstream priority lanes are watched
    conflict_distance: float = 2.0   # [m] our path points this close to a foe's path form the zone
    zone_radius: float = 2.5         # [m] a vehicle centre this close to the zone is in it
    lane_radius: float = 1.6         # [m] a vehicle centre this close to a priority lane is on it
    risk_threshold: float = 0.15     # wait when a vehicle's predicted conflict probability exceeds this
    merge_length: float = 12.0       # [m] of the outgoing lane included in the zone (merges)
    standing_speed: float = 0.5      # [m/s] conservative policy: slower than this on the approach of
                                     # a link that yields itself is waiting at its own line, not oncoming

    RANGES = {"time_gap": ">= 0", "arrival_margin": ">= 0", "approach": "> 0", "conflict_distance": "> 0",
              "zone_radius": ">= 0", "lane_radius": ">= 0", "risk_threshold": "[0, 1]", "merge_length": ">= 0",
              "standing_speed": ">= 0"}


def _sample(lanes, spacing: float = 0.5, head: float | None = None) -> np.ndarray:
    pts = []
    for i, lane in enumerate(lanes):
        line = lane.centre
        if head is not None and i == len(lanes) - 1:
            line = line.slice(0.0, head)
        pts.append(line.resampled(spacing))
    return np.vstack(pts) if pts else np.zeros((0, 2))


def _upstream(lane: Lane, distance: float) -> list[Lane]:
    """The lane and the lanes whose traffic flows into it without yielding, up to `distance` [m]
    back. Upstream junctions are crossed only along connections that flow freely: a vehicle
    waiting to enter from a minor approach (a roundabout entry, a side road) must give way
    itself and is not yet on a priority lane; once it is inside the junction (on the
    connection's internal lanes) it is."""
    seen = {lane.id: lane}
    frontier = [(lane, 0.0)]
    while frontier:
        current, acc = frontier.pop()
        if acc >= distance:
            continue
        for link in current.predecessors:
            prev = link.lane
            if not prev.is_internal and link.connection is not None and not flows_freely(link.connection):
                continue
            if prev.id not in seen:
                seen[prev.id] = prev
                frontier.append((prev, acc + current.length))
    return list(seen.values())


@dataclass(frozen=True, eq=False)
class ConflictZone:
    """Geometry for yielding at one connection."""

    connection: Connection
    zone_points: np.ndarray          # (M, 2) [m]
    zone_start_s: float              # distance [m] from the junction entry to the first zone point
    priority_lanes: frozenset        # ids of lanes whose vehicles have priority over us
    zone_tree: cKDTree | None
    priority_tree: cKDTree | None
    junction_tree: cKDTree | None = None   # the foe links' internal lanes up to where they meet our path
    free_tree: cKDTree | None = None       # approach lanes of foe links that yield to nobody

    @property
    def must_yield(self) -> bool:
        return self.priority_tree is not None


def conflict_zone(connection: Connection, params: GiveWayParams = GiveWayParams()) -> ConflictZone:
    """The conflict zone of a connection, built once per give-way parameters and kept on it."""
    return connection.cached(("conflict zone", params), lambda: _build_conflict_zone(connection, params))


def _build_conflict_zone(connection: Connection, params: GiveWayParams) -> ConflictZone:
    ours = _sample(list(connection.via) + [connection.to_lane], head=params.merge_length)
    junction = connection.junction
    prohibitors = junction.prohibitors(connection) if junction is not None else []
    zone_mask = np.zeros(len(ours), dtype=bool)
    priority_ids: set[str] = set()
    priority_pts = []
    junction_pts = []
    free_pts = []
    for other in prohibitors:
        theirs = _sample(list(other.via) + [other.to_lane], head=params.merge_length)
        via_pts = _sample(other.via) if other.via else np.zeros((0, 2))
        if len(theirs) and len(ours):
            d, _ = cKDTree(theirs).query(ours, distance_upper_bound=params.conflict_distance)
            zone_mask |= np.isfinite(d)
            if len(via_pts):
                # A vehicle on the link's internal lanes has passed once it is beyond the last
                # point where its path meets ours (+ the zone radius): it is no longer oncoming.
                dv, _ = cKDTree(ours).query(via_pts, distance_upper_bound=params.conflict_distance)
                hits = np.nonzero(np.isfinite(dv))[0]
                if len(hits):
                    steps = np.linalg.norm(np.diff(via_pts, axis=0), axis=1)
                    along = np.concatenate([[0.0], np.cumsum(steps)])
                    via_pts = via_pts[along <= along[hits[-1]] + params.zone_radius]
        if len(via_pts):
            priority_pts.append(via_pts)
            junction_pts.append(via_pts)
        priority_ids.update(lane.id for lane in other.via)
        upstream = _upstream(other.from_lane, params.approach)
        for lane in upstream:
            if lane.id not in priority_ids:
                priority_ids.add(lane.id)
                priority_pts.append(lane.centre.resampled(1.0))
        if flows_freely(other):
            free_pts.extend(lane.centre.resampled(1.0) for lane in upstream if not lane.is_internal)
    if prohibitors and not zone_mask.any():
        zone_mask[: max(1, len(ours) // 2)] = True   # foes per SUMO but no geometric overlap found
    zone_points = ours[zone_mask] if prohibitors else np.zeros((0, 2))
    if len(zone_points):
        first = int(np.argmax(zone_mask))
        zone_start = float(np.sum(np.linalg.norm(np.diff(ours[: first + 1], axis=0), axis=1))) if first else 0.0
    else:
        zone_start = 0.0
    return ConflictZone(
        connection=connection, zone_points=zone_points, zone_start_s=zone_start,
        priority_lanes=frozenset(priority_ids),
        zone_tree=cKDTree(zone_points) if len(zone_points) else None,
        priority_tree=cKDTree(np.vstack(priority_pts)) if priority_pts else None,
        junction_tree=cKDTree(np.vstack(junction_pts)) if junction_pts else None,
        free_tree=cKDTree(np.vstack(free_pts)) if free_pts else None)


def signal_blocks(signal: str | None) -> bool:
    """Whether a traffic-light link state forbids entering (red, yellow, red-yellow, off-stop)."""
    return signal is not None and signal in "ryus"


def _near_points(tree: cKDTree | None, xy: np.ndarray, radius: float) -> np.ndarray:
    """Per position (M, 2) [m]: whether a point of `tree` is within `radius` [m] (None: no points)."""
    if tree is None:
        return np.zeros(len(xy), dtype=bool)
    d, _ = tree.query(xy, distance_upper_bound=radius)
    return np.isfinite(d)


class GiveWayMonitor:
    """Answers "must we wait?" at every step of a prediction grid, for one conflict zone."""

    def __init__(self, zone: ConflictZone, others: PredictedAgents, steps: int,
                 params: GiveWayParams = GiveWayParams(), policy: str = PREDICTED,
                 signal: str | None = None):
        self.zone = zone
        self.params = params
        self.policy = policy
        self.signal = signal
        self.steps = steps
        self.active = zone.must_yield and others.count > 0 and signal != "G"
        self._blocked_by_signal = signal_blocks(signal)
        if not self.active:
            return
        xy, _, speed = others.window(0, steps)
        n, t = xy.shape[0], xy.shape[1]
        keys, memo = others.row_keys, others.memo
        if memo is None or not keys:
            self.in_zone, self.on_priority = self._relevance(xy.reshape(-1, 2), speed.reshape(-1))
            self.in_zone = self.in_zone.reshape(n, t)
            self.on_priority = self.on_priority.reshape(n, t)
        else:
            # rows that are sampled hypotheses: a row's relevance to this zone is the same in
            # every simulation that sampled it
            store = memo.setdefault(("give-way", zone, policy, params, t), {})
            missing = [i for i in range(n) if keys[i] not in store]
            if missing:
                zin, prio = self._relevance(xy[missing].reshape(-1, 2), speed[missing].reshape(-1))
                zin = zin.reshape(len(missing), t)
                prio = prio.reshape(len(missing), t)
                for r, i in enumerate(missing):
                    store[keys[i]] = (zin[r], prio[r])
            self.in_zone = np.stack([store[keys[i]][0] for i in range(n)])
            self.on_priority = np.stack([store[keys[i]][1] for i in range(n)])
        self.cum_zone = np.concatenate([np.zeros((n, 1), dtype=np.int32),
                                        np.cumsum(self.in_zone, axis=1, dtype=np.int32)], axis=1)
        self.ids = others.ids
        self.weights = np.ones(n) if others.weights is None else np.asarray(others.weights, dtype=float)
        self.dt = others.dt
        groups: dict[str, list[int]] = {}
        for row, agent in enumerate(others.ids):
            groups.setdefault(agent, []).append(row)
        self._groups = [np.array(rows) for rows in groups.values()]
        self._any_priority = self.on_priority.any(axis=0).tolist()   # per grid step: anyone relevant at all

    def _relevance(self, xy: np.ndarray, speed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(in the conflict zone, oncoming on a priority lane) for vehicle positions (M, 2) [m] and
        speeds (M,) [m/s]. Under the conservative policy (the paper's Cons: wait until all
        oncoming vehicles on priority lanes have passed) a vehicle standing on the approach of a
        link that itself yields (a roundabout entry, a minor road, a left turn across traffic)
        waits at its own line and is not oncoming: it would block us for as long as it stands.
        One standing where it has the free right of way (stopping to let us in, or queued on the
        priority road) has not passed and still counts, as do vehicles in the zone or on a foe
        link's internal lanes (inside the junction, not yet past our path)."""
        zone, params = self.zone, self.params
        in_zone = _near_points(zone.zone_tree, xy, params.zone_radius)
        on_priority = _near_points(zone.priority_tree, xy, params.lane_radius)
        if self.policy == CONSERVATIVE:
            inside = _near_points(zone.junction_tree, xy, params.lane_radius)
            free = _near_points(zone.free_tree, xy, params.lane_radius)
            on_priority &= inside | free | (speed >= params.standing_speed)
        return in_zone, on_priority | in_zone

    def must_wait_observed(self, xy: np.ndarray, speed: np.ndarray) -> bool:
        """Conservative policy, executing for real: whether any vehicle seen now (positions (M, 2)
        [m], speeds (M,) [m/s]) is in the conflict zone or oncoming on a priority lane."""
        if self._blocked_by_signal:
            return True
        if not self.zone.must_yield or self.signal == "G" or len(xy) == 0:
            return False
        _, relevant = self._relevance(np.asarray(xy, dtype=float).reshape(-1, 2), np.asarray(speed, dtype=float))
        return bool(relevant.any())

    def must_wait(self, k: int, arrival_time: float = 0.0) -> bool:
        """Whether to hold before the junction at grid step k, arriving at the zone in arrival_time [s]."""
        if self._blocked_by_signal:
            return True
        if not self.active:
            return False
        k = min(max(k, 0), self.steps - 1)
        if not self._any_priority[k]:
            return False
        relevant = self.on_priority[:, k]
        if self.policy == CONSERVATIVE:
            conflict = relevant
        else:
            lo = min(self.steps, max(k, k + int(round((arrival_time - self.params.arrival_margin) / self.dt))))
            hi = min(self.steps, k + int(round((arrival_time + self.params.time_gap) / self.dt)) + 1)
            conflict = relevant & ((self.cum_zone[:, hi] - self.cum_zone[:, lo]) > 0) if hi > lo else relevant & False
            conflict |= self.in_zone[:, k]
        if not conflict.any():
            return False
        risk = self.weights * conflict
        threshold = self.params.risk_threshold
        return any(float(risk[rows].sum()) > threshold for rows in self._groups)


def arrival_time(distance: float, speed: float, acceleration: float) -> float:
    """Time [s] to cover distance [m] from speed [m/s] at constant acceleration [m/s^2]."""
    if distance <= 0.0:
        return 0.0
    return 2.0 * distance / (speed + math.sqrt(speed * speed + 2.0 * acceleration * distance))
