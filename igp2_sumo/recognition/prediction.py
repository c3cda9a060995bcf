"""How inverse planning sees the vehicles it does not plan for (paper, Inverse Planning):
their observed trajectories, then constant-velocity lane following
(`planlibrary.constant_velocity`)."""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np

from igp2_sumo.core.predicted import PredictedAgents
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.lane import Lane
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.planlibrary.constant_velocity import lane_following_lanes, lane_following_trajectory
from igp2_sumo.planlibrary.give_way import GiveWayMonitor, conflict_zone
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.planlibrary.paths import LaneSequence


#: [m] where vehicles are put on the prediction grid before they were first observed
FAR_AWAY = 1.0e7


def constant_velocity_lane_following(agent_states: Mapping[str, tuple[AgentState, str | None]],
                                     road_map: RoadMap, t0: float, dt: float, steps: int,
                                     histories: Mapping[str, Trajectory] | None = None) -> PredictedAgents:
    """Vehicles on the grid t0 + k dt (k < steps): their observed trajectory (`histories`, up
    to their state's time) and then constant-velocity lane following.

    agent_states: id -> (current state, lane id or None). Before a vehicle's first observation
    it holds its first observed state.
    """
    ids: list[str] = []
    trajectories: list[Trajectory] = []
    lane_ids: list[str | None] = []
    end = t0 + dt * (steps - 1)
    for agent_id, (state, lane_id) in agent_states.items():
        lane = road_map.lanes.get(lane_id) if lane_id else None
        if lane is None:
            lane = road_map.best_lane_at(state.position, state.heading)
        future = lane_following_trajectory(state, lane, max(end - state.time, dt) + dt, dt)
        past = histories.get(agent_id) if histories else None
        if past is not None and len(past) > 1 and past.start_time < state.time - 1e-9:
            traj = past.slice(None, state.time - 1e-9).concat(future)
        else:
            traj = future
        ids.append(agent_id)
        trajectories.append(traj)
        lane_ids.append(lane.id if lane is not None else None)
    predicted = PredictedAgents.from_trajectories(ids, trajectories, t0, dt, steps, tuple(lane_ids))
    # Before its first observation a vehicle is unknown: put it far away rather than holding it
    # where it was first seen (a vehicle seen now at a junction would block it in the past).
    times = t0 + dt * np.arange(steps)
    xy = np.array(predicted.xy)
    speed = np.array(predicted.speed)
    for i, traj in enumerate(trajectories):
        unseen = times < traj.start_time - 1e-9
        if unseen.any():
            xy[i, unseen] = FAR_AWAY
            speed[i, unseen] = 0.0
    return PredictedAgents(predicted.ids, predicted.t0, predicted.dt, xy, predicted.heading, speed,
                           predicted.length, predicted.width, predicted.lane_ids, predicted.weights)


def is_ahead_on_chain(state: AgentState, lane: Lane, other: AgentState, other_lane: Lane | None,
                      length: float = 200.0) -> bool:
    """Whether `other` is ahead of `state` on the lanes a lane-following vehicle on `lane`
    drives (within `length` [m]), going the same way."""
    if other_lane is None:
        return False
    chain = lane_following_lanes(lane, length)
    if other_lane not in chain:
        return False
    seq = LaneSequence(tuple(chain))
    s_self, _ = seq.local_coordinates(state.position)
    s_other, _ = seq.local_coordinates(other.position)
    same_way = math.cos(other.heading - state.heading) > 0.0 or other_lane is not lane
    return s_other > s_self + 0.1 and same_way


def _others_rows(agent_id: str, frame, include_ego: bool):
    rows = [(other_id, other.state, other.lane_id, other.history)
            for other_id, other in frame.others.items() if other_id != agent_id]
    if include_ego and frame.ego is not None:
        rows.append(("ego", frame.ego, frame.ego_lane_id, None))
    return rows


def _is_leader(road_map: RoadMap, ahead_of: tuple[AgentState, Lane], state: AgentState, lane_id, history) -> bool:
    """Whether a vehicle was ahead of `ahead_of` (state, lane) on its lane chain at that state's time."""
    # Where was it when the planned vehicle was at ahead_of's state?
    past = history.trajectory() if history is not None and len(history) > 1 else None
    then = past.at(ahead_of[0].time) if past is not None and abs(ahead_of[0].time - state.time) > 1e-9 else state
    then_lane = road_map.lanes.get(lane_id) if lane_id and then is state else None
    if then_lane is None:
        then_lane = road_map.best_lane_at(then.position, then.heading)
    return is_ahead_on_chain(ahead_of[0], ahead_of[1], then, then_lane)


def others_for(agent_id: str, frame, road_map: RoadMap, t0: float, dt: float, steps: int,
               include_ego: bool = True, ahead_of: tuple[AgentState, Lane] | None = None) -> PredictedAgents:
    """The PredictedAgents inverse planning uses for `agent_id`: every other vehicle of the
    frame (and the ego) with its observed history, then constant-velocity lane following.
    With `ahead_of` = (state, lane) of the planned vehicle, vehicles ahead of it on its lane
    chain (its leaders) are left out."""
    states: dict[str, tuple[AgentState, str | None]] = {}
    histories: dict[str, Trajectory] = {}
    for other_id, state, lane_id, history in _others_rows(agent_id, frame, include_ego):
        if ahead_of is not None and _is_leader(road_map, ahead_of, state, lane_id, history):
            continue
        states[other_id] = (state, lane_id)
        if history is not None and len(history) > 1:
            histories[other_id] = history.trajectory()
    return constant_velocity_lane_following(states, road_map, t0, dt, steps, histories)


class FramePredictions:
    """Every vehicle of a frame (and the ego) predicted once on one grid (t0, dt, steps), as
    `others_for` predicts them; `others_for(agent_id, ahead_of)` is then a row subset (the
    rows do not depend on which vehicle is planned for). Built once per frame, it saves
    predicting each vehicle again for every other one."""

    def __init__(self, frame, road_map: RoadMap, t0: float, dt: float, steps: int, include_ego: bool = True):
        self.road_map = road_map
        self.t0, self.dt, self.steps = t0, dt, steps
        self.rows = _others_rows(None, frame, include_ego)
        states = {other_id: (state, lane_id) for other_id, state, lane_id, _ in self.rows}
        histories = {other_id: history.trajectory() for other_id, _, _, history in self.rows
                     if history is not None and len(history) > 1}
        self.all = constant_velocity_lane_following(states, road_map, t0, dt, steps, histories)
        self.index = {other_id: i for i, (other_id, *_) in enumerate(self.rows)}
        self._leaders: dict = {}

    def row_indices(self, agent_id: str, ahead_of: tuple[AgentState, Lane] | None = None) -> tuple[int, ...]:
        key = (agent_id, None if ahead_of is None else (ahead_of[0].time, ahead_of[0].x, ahead_of[0].y,
                                                         ahead_of[0].heading, ahead_of[1].id))
        found = self._leaders.get(key)
        if found is None:
            found = tuple(i for i, (other_id, state, lane_id, history) in enumerate(self.rows)
                          if other_id != agent_id and not (ahead_of is not None and _is_leader(
                              self.road_map, ahead_of, state, lane_id, history)))
            self._leaders[key] = found
        return found

    def others_for(self, agent_id: str, ahead_of: tuple[AgentState, Lane] | None = None) -> PredictedAgents:
        rows = self.row_indices(agent_id, ahead_of)
        if not rows:
            return constant_velocity_lane_following({}, self.road_map, self.t0, self.dt, self.steps)
        return self.all.subset(list(rows))


def subset_monitor(full: GiveWayMonitor, rows) -> GiveWayMonitor:
    """`full` (a monitor over every vehicle of a frame) restricted to some of its rows: the same
    answers as a GiveWayMonitor built on those vehicles alone (its arrays are row-wise), without
    querying the conflict zone again."""
    if not full.active:
        return full
    rows = np.asarray(rows, dtype=int)
    mon = GiveWayMonitor.__new__(GiveWayMonitor)
    mon.__dict__.update(full.__dict__)
    mon.active = len(rows) > 0
    mon.in_zone = full.in_zone[rows]
    mon.on_priority = full.on_priority[rows]
    mon.cum_zone = full.cum_zone[rows]
    mon.ids = tuple(full.ids[i] for i in rows)
    mon.weights = full.weights[rows]
    groups: dict[str, list[int]] = {}
    for row, agent in enumerate(mon.ids):
        groups.setdefault(agent, []).append(row)
    mon._groups = [np.array(r) for r in groups.values()]
    return mon


def _zone_box(zone, margin: float) -> np.ndarray | None:
    """(xmin, ymin, xmax, ymax) [m] of a conflict zone's points and priority lanes, widened."""
    pts = [t.data for t in (zone.zone_tree, zone.priority_tree, getattr(zone, "junction_tree", None))
           if t is not None]
    if not pts:
        return None
    allp = np.vstack(pts)
    return np.concatenate([allp.min(axis=0) - margin, allp.max(axis=0) + margin])


class FrameMonitors:
    """Give-way monitors over the vehicles of a `FramePredictions`, one per (connection,
    signal, policy, give-way params, horizon), built once per frame and shared (as row subsets)
    by the contexts of all planned vehicles. A monitor is built on the vehicles whose predicted
    motion comes near the connection's conflict zone or priority lanes only (the others can
    never be in them)."""

    def __init__(self, predictions: FramePredictions):
        self.predictions = predictions
        self._full: dict = {}
        xy = predictions.all.xy
        if predictions.all.count:
            self._boxes = np.concatenate([xy.min(axis=1), xy.max(axis=1)], axis=1)    # (N, 4)
        else:
            self._boxes = np.zeros((0, 4))

    def _relevant(self, zone, params) -> np.ndarray:
        box = _zone_box(zone, max(params.zone_radius, params.lane_radius) + 1.0)
        if box is None or not len(self._boxes):
            return np.zeros(0, dtype=int)
        b = self._boxes
        hit = (b[:, 0] <= box[2]) & (b[:, 2] >= box[0]) & (b[:, 1] <= box[3]) & (b[:, 3] >= box[1])
        return np.flatnonzero(hit)

    def monitor(self, connection, signal, policy, params, steps: int, rows) -> GiveWayMonitor:
        key = (connection, signal, policy, params, steps)      # connections compare by identity
        found = self._full.get(key)
        if found is None:
            zone = conflict_zone(connection, params)
            relevant = self._relevant(zone, params)
            full = GiveWayMonitor(zone, self.predictions.all.subset(relevant), steps, params, policy, signal)
            found = self._full[key] = (full, {int(r): k for k, r in enumerate(relevant)})
        full, position = found
        return subset_monitor(full, [position[r] for r in rows if r in position])


class SharedMonitorContext(DrivingContext):
    """A DrivingContext whose other vehicles are rows `rows` of a frame's predictions and whose
    give-way monitors come from the frame's shared `FrameMonitors`."""

    def __init__(self, *args, frame_monitors: FrameMonitors, rows, **kwargs):
        super().__init__(*args, **kwargs)
        self.frame_monitors = frame_monitors
        self.rows = tuple(rows)

    def monitor(self, connection):
        mon = self._monitors.get(connection)       # keyed on the connection itself (identity)
        if mon is None:
            mon = self.frame_monitors.monitor(connection, self.signal_of(connection), self.give_way_policy,
                                              self.params.give_way, self.horizon_steps, self.rows)
            self._monitors[connection] = mon
        return mon


__all__: Sequence[str] = ("FrameMonitors", "FramePredictions", "SharedMonitorContext", "constant_velocity_lane_following",
                          "is_ahead_on_chain", "others_for", "subset_monitor")
