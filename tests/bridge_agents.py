"""Simple ego agents for the bridge tests: follow the map's lane route to the goal.

`make_agent(planner, road_map, ego_state, goal, params, seed)` has the factory signature the
bridge calls. Behaviour comes from environment variables so that a CLI run in a subprocess
can pick it: BRIDGE_AGENT_SPEED [m/s] (default 8), BRIDGE_AGENT_STOP_AT [s] (brake to a stop
from that time at BRIDGE_AGENT_DECEL m/s^2, default 3), BRIDGE_AGENT_RAISE_AT [s] (raise an
error then), BRIDGE_AGENT_STUCK_AT [s] (report stuck then), BRIDGE_AGENT_DRIFT [m/s] (drift
sideways to the left of the path at that rate, to leave the road).
"""

from __future__ import annotations

import json
import math
import os

import numpy as np

from igp2_sumo.core.ego import EgoCommand, GoalBelief, PlanningReport
from igp2_sumo.core.state import AgentState
from igp2_sumo.map import Polyline

#: Length [m] over which the test agent blends from one lane to its neighbour.
LANE_CHANGE_LENGTH = 25.0


def _env(name: str) -> float | None:
    value = os.environ.get(name)
    return float(value) if value not in (None, "") else None


def lane_route(road_map, ego_state: AgentState, goal):
    """The shortest lane route from the ego's lane to a lane at the goal."""
    start = road_map.best_lane_at(ego_state.position, ego_state.heading)
    if start is None:
        raise RuntimeError(f"no lane at the ego's start {ego_state.position}")
    best = None
    for lane in road_map.lanes_at(goal.point, max_distance=max(goal.radius, 0.5)):
        route = road_map.route(start, lane)
        if route is not None and (best is None or len(route) < len(best)):
            best = route
    if best is None:
        raise RuntimeError("no lane route to the goal")
    return best


def lane_path(lanes, start_xy) -> tuple[Polyline, list[tuple[float, str]]]:
    """A centre-line path along `lanes` from start_xy, blending smoothly through lane changes.

    Returns the path and (path s where a lane begins, lane id) markers.
    """
    points: list[np.ndarray] = []
    markers: list[tuple[float, str]] = []
    s_lane, _ = lanes[0].local_coordinates(start_xy)
    s_lane = float(max(s_lane, 0.0))
    travelled = 0.0
    i = 0

    def add(pts: np.ndarray) -> None:
        nonlocal travelled
        if points:
            travelled += float(np.linalg.norm(pts[0] - points[-1][-1]))
        travelled += float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
        points.append(pts)

    while i < len(lanes):
        lane = lanes[i]
        nxt = lanes[i + 1] if i + 1 < len(lanes) else None
        markers.append((travelled, lane.id))
        if nxt is not None and nxt in (lane.left, lane.right):
            s_end = min(s_lane + LANE_CHANGE_LENGTH, lane.length - 1.0)
            ss = np.linspace(s_lane, s_end, 26)
            w = 0.5 - 0.5 * np.cos(np.pi * (ss - s_lane) / max(s_end - s_lane, 1e-6))
            add(lane.position(ss) * (1 - w[:, None]) + nxt.position(ss) * w[:, None])
            s_lane = s_end + 0.5
            i += 1
            continue
        ss = np.linspace(s_lane, lane.length, max(2, int((lane.length - s_lane) / 2.0) + 1))
        add(lane.position(ss))
        s_lane = 0.0
        i += 1
    # Extend beyond the last lane so the agent never runs out of path.
    last = points[-1]
    direction = last[-1] - last[-2]
    direction = direction / max(np.linalg.norm(direction), 1e-9)
    add(np.vstack([last[-1] + direction * 1.0, last[-1] + direction * 200.0]))
    return Polyline(np.vstack(points)), markers


class LaneFollowerAgent:
    """Drives the path at a set speed, integrating s += v dt each step; reports goals at 1 Hz."""

    def __init__(self, road_map, ego_state: AgentState, goal, speed: float = 8.0,
                 stop_at: float | None = None, decel: float = 3.0, raise_at: float | None = None,
                 stuck_at: float | None = None, drift: float | None = None, replan_period: float = 1.0):
        self.road_map = road_map
        self.dims = ego_state.dims
        self.lanes = lane_route(road_map, ego_state, goal)
        self.path, self.markers = lane_path(self.lanes, ego_state.position)
        self.s = float(self.path.local_coordinates(ego_state.position)[0])
        self.speed = speed
        self.stop_at, self.decel, self.raise_at, self.stuck_at = stop_at, decel, raise_at, stuck_at
        self.drift = drift or 0.0
        self.offset = 0.0
        self.replan_period = replan_period
        self._next_report = ego_state.time
        self.frames = 0

    def _lane_ids(self) -> tuple[str, ...]:
        index = 0
        for k, (s0, _) in enumerate(self.markers):
            if self.s >= s0:
                index = k
        ids = [lane_id for _, lane_id in self.markers[index:]]
        return tuple(dict.fromkeys(ids))

    def _beliefs(self, frame) -> dict:
        beliefs = {}
        for vid, agent in frame.others.items():
            lane = self.road_map.lanes.get(agent.lane_id) if agent.lane_id else None
            if lane is None:
                continue
            targets = [lane.connection.to_lane] if lane.is_internal and lane.connection else \
                [c.to_lane for c in lane.outgoing_connections] or [lane]
            unique = {t.edge_id: t for t in targets}
            p = 1.0 / len(unique)
            beliefs[vid] = tuple(GoalBelief(name=f"end of {edge}", x=float(t.position(t.length)[0]),
                                            y=float(t.position(t.length)[1]), probability=p,
                                            edge_id=edge if k % 2 == 0 else None)
                                 for k, (edge, t) in enumerate(sorted(unique.items())))
        return beliefs

    def step(self, frame, dt: float) -> EgoCommand:
        self.frames += 1
        t = frame.time
        if self.raise_at is not None and t >= self.raise_at - 1e-9:
            raise RuntimeError("test agent failure on purpose")
        if self.stuck_at is not None and t >= self.stuck_at - 1e-9:
            return EgoCommand(state=frame.ego, stuck_reason="no applicable macro action (test)")
        previous = self.speed
        if self.stop_at is not None and t >= self.stop_at - 1e-9:
            self.speed = max(0.0, self.speed - self.decel * dt)
        self.s += 0.5 * (previous + self.speed) * dt
        heading = float(self.path.heading_at(self.s))
        self.offset += self.drift * dt
        position = self.path.position(self.s, self.offset)
        state = AgentState(time=t + dt, position=position, heading=math.atan2(math.sin(heading), math.cos(heading)),
                           speed=self.speed, acceleration=(self.speed - previous) / dt, dims=self.dims)
        report = None
        if t >= self._next_report - 1e-9:
            self._next_report = t + self.replan_period
            report = PlanningReport(time=t, goal_beliefs=self._beliefs(frame), chosen_macro_action="Continue",
                                    planning_time=0.001)
        lane_ids = self._lane_ids()
        lane = self.road_map.lanes.get(lane_ids[0]) if lane_ids else None
        maneuver = "turn" if lane is not None and lane.is_internal else "lane-follow"
        return EgoCommand(state=state, route_lane_ids=lane_ids, macro_action="Continue", maneuver=maneuver,
                          report=report)


def make_agent(planner, road_map, ego_state, goal, params, seed):
    """The bridge's factory signature; behaviour from BRIDGE_AGENT_* environment variables."""
    return LaneFollowerAgent(road_map, ego_state, goal, speed=_env("BRIDGE_AGENT_SPEED") or 8.0,
                             stop_at=_env("BRIDGE_AGENT_STOP_AT"), decel=_env("BRIDGE_AGENT_DECEL") or 3.0,
                             raise_at=_env("BRIDGE_AGENT_RAISE_AT"), stuck_at=_env("BRIDGE_AGENT_STUCK_AT"),
                             drift=_env("BRIDGE_AGENT_DRIFT"),
                             replan_period=params.planner.agent.replan_period)


class RecordingAgent:
    """A real planner agent that also writes, per step, what the bridge gave it: the time,
    whether the step planned and each observed vehicle's true maneuver (JSON lines). With
    `hint` False it hides the agent's `reads_true_maneuvers`, like an agent without one."""

    def __init__(self, agent, log_path: str, hint: bool = True):
        self.agent = agent
        self._log = open(log_path, "w")
        if hint:
            self.reads_true_maneuvers = agent.reads_true_maneuvers

    def step(self, frame, dt):
        cmd = self.agent.step(frame, dt)
        truths = {vid: a.true_maneuver.name if a.true_maneuver is not None else None
                  for vid, a in frame.others.items()}
        self._log.write(json.dumps({"t": frame.time, "planned": cmd.report is not None, "truths": truths}) + "\n")
        self._log.flush()
        return cmd


def make_recording_planner(planner, road_map, ego_state, goal, params, seed):
    """The planner's own agent (make_ego_agent) wrapped in a RecordingAgent writing to
    BRIDGE_AGENT_LOG; BRIDGE_AGENT_HIDE_HINT=1 hides its reads_true_maneuvers."""
    from igp2_sumo.planning import make_ego_agent

    agent = make_ego_agent(planner, road_map, ego_state, goal, params, seed)
    return RecordingAgent(agent, os.environ["BRIDGE_AGENT_LOG"], hint=os.environ.get("BRIDGE_AGENT_HIDE_HINT") != "1")
