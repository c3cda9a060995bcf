"""A plain IDM lane follower as a plug-in planner.

    igp2-sumo run CONFIG --planner examples/idm_follower.py:make_planner

It follows the lanes from its start lane towards the goal through junction connections only
and never changes lanes (if the goal is not reachable without a lane change it follows its
lane on). Its speed comes from the Intelligent Driver Model (Treiber, Hennecke and Helbing,
2000) behind the nearest observed vehicle on its path, or in front of a red or yellow
traffic light; it ignores right of way at junctions without a light. Written against the
public API only: `igp2_sumo` (Frame, AgentState, EgoCommand, PlanningReport) and
`igp2_sumo.map` (RoadMap, Lane, Polyline).
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass

import numpy as np

from igp2_sumo import AgentState, EgoCommand, Frame, PlanningReport
from igp2_sumo.map import Lane, Polyline, RoadMap


@dataclass(frozen=True)
class IDMParams:
    """The Intelligent Driver Model's constants (the common textbook values for city traffic)."""

    desired_speed: float = 13.89     # v0 [m/s]; the lane's speed limit caps it
    time_headway: float = 1.5        # T [s]
    min_gap: float = 2.0             # s0 [m], bumper to bumper when standing
    max_acceleration: float = 1.5    # a [m/s^2]
    comfortable_deceleration: float = 2.0   # b [m/s^2]
    exponent: float = 4.0            # delta
    max_deceleration: float = 8.0    # [m/s^2] the braking the car can do (IDM's demand is clipped to it)
    path_half_width: float = 1.6     # [m] a vehicle this close to the path's centre line is on it
    report_period: float = 1.0       # [s] how often a PlanningReport is returned (1 Hz, as IGP2 replans)


#: SUMO traffic-light states that mean stop (red, red-yellow, yellow): stopping at a yellow
#: light only when the ego can still stop comfortably.
RED, YELLOW = set("rRu"), set("yY")


def idm_acceleration(speed: float, desired: float, gap: float | None, closing: float, p: IDMParams) -> float:
    """IDM's acceleration [m/s^2] at `speed` [m/s] with `gap` [m] to the leader (None: free road)
    closing at `closing` [m/s] (own speed minus the leader's)."""
    free = 1.0 - (max(speed, 0.0) / max(desired, 0.1)) ** p.exponent
    if gap is None:
        return p.max_acceleration * free
    wanted = p.min_gap + max(0.0, speed * p.time_headway
                             + speed * closing / (2.0 * math.sqrt(p.max_acceleration * p.comfortable_deceleration)))
    return p.max_acceleration * (free - (wanted / max(gap, 0.1)) ** 2)


def lanes_without_lane_changes(road_map: RoadMap, start: Lane, goal, horizon: float = 300.0) -> list[Lane]:
    """The shortest lane sequence from `start` to the goal through junction connections only; if
    the goal cannot be reached that way, `start` and the straightest successors for `horizon` [m]."""
    reach = max(float(getattr(goal, "radius", 3.5)), 0.5)      # [m] a box goal has no radius
    targets = {lane.id for lane in road_map.lanes_at(goal.point, max_distance=reach)}
    best, parent, queue = {start.id: 0.0}, {start.id: None}, [(0.0, start.id)]
    lanes_by_id = {start.id: start}
    while queue:                                     # Dijkstra over lengths [m]
        cost, lane_id = heapq.heappop(queue)
        lane = lanes_by_id[lane_id]
        if cost > best[lane_id]:
            continue
        if lane.id in targets:
            path = [lane]
            while parent[path[-1].id] is not None:
                path.append(lanes_by_id[parent[path[-1].id]])
            return path[::-1]
        for nxt in lane.next_lanes:
            new = cost + lane.length
            if new < best.get(nxt.id, math.inf):
                best[nxt.id], parent[nxt.id], lanes_by_id[nxt.id] = new, lane.id, nxt
                heapq.heappush(queue, (new, nxt.id))
    path, travelled = [start], start.length
    while travelled < horizon and path[-1].next_lanes:
        here = path[-1]
        nxt = min(here.next_lanes, key=lambda n: abs(math.remainder(float(n.heading_at(0.0)) -
                                                                    float(here.heading_at(here.length)), math.tau)))
        path.append(nxt)
        travelled += nxt.length
    return path


class IDMFollower:
    """Drives along its lane path with IDM's acceleration; an EgoAgent (igp2_sumo.core.ego)."""

    macro_action = "IDM"

    def __init__(self, road_map: RoadMap, ego_state: AgentState, goal, params: IDMParams = IDMParams()):
        self.road_map, self.params, self.dims = road_map, params, ego_state.dims
        start = road_map.best_lane_at(ego_state.position, ego_state.heading)
        if start is None:
            raise ValueError(f"no lane at the ego's start ({ego_state.x:.1f}, {ego_state.y:.1f})")
        self._follow(lanes_without_lane_changes(road_map, start, goal), ego_state)
        self.speed = float(ego_state.speed)
        self._next_report = ego_state.time

    def _follow(self, lanes: list[Lane], ego_state: AgentState) -> None:
        """Make `lanes` the path: one polyline of their centre lines from the ego's position on."""
        self.lanes = lanes
        points, self.lane_starts, travelled = [], [], 0.0
        s0 = float(max(lanes[0].local_coordinates(ego_state.position)[0], 0.0))
        for k, lane in enumerate(lanes):
            begin = s0 if k == 0 else 0.0
            ss = np.linspace(begin, lane.length, max(2, int((lane.length - begin) / 2.0) + 2))
            pts = lane.position(ss)
            if points:
                travelled += float(np.linalg.norm(pts[0] - points[-1][-1]))
            self.lane_starts.append(travelled)
            travelled += float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
            points.append(pts)
        end, before = points[-1][-1], points[-1][-2]
        direction = (end - before) / max(float(np.linalg.norm(end - before)), 1e-9)
        points.append(np.vstack([end + direction, end + 200.0 * direction]))   # never run out of path
        self.path = Polyline(np.vstack(points))
        self.s = float(self.path.local_coordinates(ego_state.position)[0])

    def set_goal(self, goal) -> None:
        """The bridge moved the goal (rolling goals): follow the lanes to the new one."""
        lane = self.lanes[self._lane_index()]
        state = AgentState(0.0, self.path.position(self.s), float(self.path.heading_at(self.s)), self.speed,
                           dims=self.dims)
        self._follow(lanes_without_lane_changes(self.road_map, lane, goal), state)

    def _lane_index(self) -> int:
        return max(k for k, start in enumerate(self.lane_starts) if start <= self.s + 1e-6) if self.lane_starts else 0

    # -- what is ahead -------------------------------------------------------------------------
    def leader(self, frame: Frame) -> tuple[float, float] | None:
        """(gap [m], speed along the path [m/s]) of the nearest observed vehicle on the path ahead."""
        best = None
        for agent in frame.others.values():
            s, d = self.path.local_coordinates(agent.state.position)
            s, d = float(s), float(d)
            if s <= self.s or abs(d) > self.params.path_half_width + agent.state.dims.width / 2 - 0.9:
                continue
            gap = s - self.s - (self.dims.length + agent.state.dims.length) / 2
            along = agent.state.speed * math.cos(math.remainder(agent.state.heading -
                                                                float(self.path.heading_at(s)), math.tau))
            if best is None or gap < best[0]:
                best = (gap, along)
        return best

    def stop_lines(self, frame: Frame) -> list[float]:
        """Path positions [m] of the stop lines ahead where the ego must stop (red or yellow lights)."""
        stops = []
        for k, lane in enumerate(self.lanes):
            connection = lane.connection if lane.is_internal else None
            if connection is None or connection.tls_id is None or connection.via[:1] != (lane,):
                continue
            line = self.lane_starts[k]
            front = self.s + self.dims.length / 2
            if line < front - 0.5:
                continue    # already past it
            light = frame.signals.get(f"{connection.tls_id}:{connection.tl_link_index}", "G")
            braking = self.speed ** 2 / (2 * self.params.comfortable_deceleration)
            if light in RED or (light in YELLOW and line - front > braking):
                stops.append(line)
        return stops

    def obstacles(self, frame: Frame) -> list[tuple[float, float]]:
        """Everything the ego follows: (gap [m], speed [m/s]) of the leader and of each stop line."""
        found = [(line - self.s - self.dims.length / 2, 0.0) for line in self.stop_lines(frame)]
        if (lead := self.leader(frame)) is not None:
            found.append(lead)
        return found

    # -- EgoAgent --------------------------------------------------------------------------------
    def step(self, frame: Frame, dt: float) -> EgoCommand:
        started = time.perf_counter()
        p = self.params
        index = self._lane_index()
        desired = min(p.desired_speed, self.lanes[index].speed_limit or p.desired_speed)
        accelerations = [idm_acceleration(self.speed, desired, None, 0.0, p)]
        accelerations += [idm_acceleration(self.speed, desired, gap, self.speed - v, p)
                          for gap, v in self.obstacles(frame)]
        acceleration = max(min(accelerations), -p.max_deceleration)
        speed = max(0.0, self.speed + acceleration * dt)
        self.s += 0.5 * (self.speed + speed) * dt
        actual = (speed - self.speed) / dt
        self.speed = speed
        state = AgentState(time=frame.time + dt, position=self.path.position(self.s),
                           heading=float(self.path.heading_at(self.s)), speed=speed, acceleration=actual,
                           dims=self.dims)
        report = None
        if frame.time >= self._next_report - 1e-9:   # a planning report at 1 Hz: what the run records
            self._next_report = frame.time + p.report_period
            report = PlanningReport(time=frame.time, chosen_macro_action=self.macro_action,
                                    planning_time=time.perf_counter() - started)
        lane = self.lanes[self._lane_index()]
        return EgoCommand(state=state, route_lane_ids=tuple(l.id for l in self.lanes[self._lane_index():]),
                          macro_action=self.macro_action, maneuver="turn" if lane.is_internal else "lane-follow",
                          report=report)


def make_planner(planner: str, road_map: RoadMap, ego_state: AgentState, goal, params, seed: int) -> IDMFollower:
    """The factory `--planner examples/idm_follower.py:make_planner` calls (the IDM constants above)."""
    return IDMFollower(road_map, ego_state, goal)
