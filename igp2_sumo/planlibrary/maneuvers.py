"""The six maneuvers of the paper (Section III-A): lane-follow, lane-change-left/right,
turn-left/right, give-way and stop.

A maneuver is built for a vehicle state: it fixes a reference path (world coordinates, a
smoothed spline through lane geometry, starting at the vehicle) and target speeds along it
(lane speed limit, lateral-acceleration limit on curvature, slowing for a vehicle ahead and
for stop points). The same object runs open loop (`open_loop`, used by A*) and closed loop
(`closed_loop.MacroActionExecutor`, used by MCTS rollouts and by the ego in SUMO).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from igp2_sumo.core.goals import Goal
from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.core.predicted import PredictedAgents
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.lane import Connection, Lane
from igp2_sumo.map.polyline import Polyline
from igp2_sumo.map.geometry import wrap_angle
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.planlibrary.give_way import (PREDICTED, GiveWayMonitor, GiveWayParams, arrival_time,
                                            conflict_zone)
from igp2_sumo.planlibrary.paths import (LaneSequence, follow_lanes, offset_path, path_curvature,
                                         smoothed_chain)
from igp2_sumo.planlibrary.speed_profile import (braking_envelope, curvature_speed_limit, open_loop_speeds,
                                                 stationary, trajectory_along)


class ManeuverNotApplicable(Exception):
    """The maneuver cannot be built from this state (message says why)."""


@dataclass(frozen=True)
class ManeuverParams:
    """Free parameters and heuristics of the maneuvers."""

    max_lateral_acceleration: float = 4.0   # [m/s^2] curvature speed limit (SUMO turns at up to 5.5)
    acceleration: float = 2.5               # [m/s^2] open-loop comfortable acceleration
    deceleration: float = 3.0               # [m/s^2] comfortable deceleration for targets ahead
    lane_change_time: float = 3.0           # [s] lateral motion of a lane change takes this long
    min_lane_change_length: float = 10.0    # [m]
    lane_change_runout: float = 6.0         # [m] driven along the new lane's centre before the change ends
    follow_horizon: float = 100.0           # [m] "end of the visible lane"
    turn_exit_length: float = 4.0           # [m] a turn ends this far into the outgoing lane
    stop_duration: float = 3.0              # [s] a stop maneuver stands still this long
    stop_approach: float = 25.0             # [m] the Stop macro's lane-follow ends this far before the point
    leader_gap: float = 8.0                 # [m] open loop: slow to a leader's speed this far behind it
    give_way_distance: float = 20.0         # [m] the give-way maneuver covers this much before the line
    leader_min_speed: float = 0.0           # [m/s] open loop: ignore leaders predicted slower than this
                                            # (inverse planning: a standing queue's constant-velocity
                                            # prediction would block every goal behind it for good)
    give_way: GiveWayParams = field(default_factory=GiveWayParams)

    RANGES = {"max_lateral_acceleration": "> 0", "acceleration": "> 0", "deceleration": "> 0", "lane_change_time": "> 0",
              "min_lane_change_length": "> 0", "lane_change_runout": ">= 0", "follow_horizon": "> 0",
              "turn_exit_length": ">= 0", "stop_duration": ">= 0", "stop_approach": ">= 0", "leader_gap": ">= 0",
              "give_way_distance": "> 0", "leader_min_speed": ">= 0"}


@dataclass(eq=False)
class DrivingContext:
    """What maneuvers need besides the vehicle's state: the map, the other vehicles' predicted
    motion, the give-way policy and traffic-light states."""

    road_map: RoadMap
    params: ManeuverParams = field(default_factory=ManeuverParams)
    others: PredictedAgents | None = None
    give_way_policy: str = PREDICTED
    signals: Mapping[str, str] = field(default_factory=dict)   # "tls_id:link_index" -> SUMO state char
    goal: Goal | None = None
    horizon_steps: int = 400
    _monitors: dict = field(default_factory=dict)     # connection -> its GiveWayMonitor
    # Built maneuvers by (macro action, index, rounded start state): maneuvers do not depend on
    # the other vehicles, so contexts made by `with_others` share this cache.
    maneuver_cache: dict = field(default_factory=dict)

    def signal_of(self, connection: Connection) -> str | None:
        if connection.tls_id is None:
            return None
        return self.signals.get(f"{connection.tls_id}:{connection.tl_link_index}")

    def monitor(self, connection: Connection) -> GiveWayMonitor:
        mon = self._monitors.get(connection)
        if mon is None:
            others = self.others if self.others is not None else PredictedAgents.empty()
            mon = GiveWayMonitor(conflict_zone(connection, self.params.give_way), others,
                                 self.horizon_steps, self.params.give_way, self.give_way_policy,
                                 self.signal_of(connection))
            self._monitors[connection] = mon
        return mon

    def with_others(self, others: PredictedAgents | None) -> "DrivingContext":
        return DrivingContext(self.road_map, self.params, others, self.give_way_policy, self.signals,
                              self.goal, self.horizon_steps, maneuver_cache=self.maneuver_cache)


# ---------------------------------------------------------------------------------------------
@dataclass(eq=False)
class Maneuver:
    """A built maneuver: reference path, target speeds, the lanes it drives, stop behaviour."""

    kind: ManeuverKind
    path: Polyline
    target: np.ndarray                      # target speed [m/s] at each path point
    lanes: tuple[Lane, ...]
    connection: Connection | None = None    # turn / give-way: the junction link
    stop_duration: float = 0.0              # stop: time to stand still at the end [s]
    description: str = ""
    envelope: np.ndarray | None = None      # braking envelope of the targets [m/s]
    past_line: bool = False                 # give-way built for a vehicle already over the line
    # closed-loop execution's leader lookups, built on first use (`closed_loop.leader_line`)
    leader_path: Polyline | None = field(default=None, init=False, repr=False)
    leader_box: tuple | None = field(default=None, init=False, repr=False)      # (margin, lower-left, upper-right)
    leader_tree: object = field(default=None, init=False, repr=False)           # cKDTree of leader_path's points

    @property
    def yields(self) -> bool:
        """Give-way: the vehicle may have to hold at the end of the path (the stop line)."""
        return self.kind is ManeuverKind.GIVE_WAY

    @property
    def stops(self) -> bool:
        return self.kind is ManeuverKind.STOP

    @property
    def length(self) -> float:
        return self.path.length

    # -- open loop ------------------------------------------------------------------------
    def open_loop(self, state: AgentState, context: DrivingContext) -> Trajectory:
        """The planned trajectory from `state`, with others following their predictions."""
        p = context.params
        if self.stops and self.path.length < 0.5 and state.speed < 0.1:
            # Standing at the stopping point already: only the wait remains. (Driving the short
            # stub path at zero speed would take length / 1 mm/s, i.e. minutes.)
            return stationary(state.position, state.heading, state.time, self.stop_duration, 0.5, state.dims)
        target = self.target.copy()
        if context.others is not None and context.others.count:
            target = _cap_for_leader(self.path, target, context.others, state, p)
        if self.stops or self.yields:
            target[-1] = 0.0 if self.stops else target[-1]
        speeds = open_loop_speeds(self.path.s, target, state.speed, p.acceleration, p.deceleration)
        traj = trajectory_along(self.path, speeds, state.time, state.dims)
        if self.yields and self.connection is not None:
            traj = self._wait_at_line(traj, target, state, context)
        if self.stops and self.stop_duration > 0:
            end = traj.final_state
            traj = traj.concat(stationary(end.position, end.heading, traj.end_time, self.stop_duration,
                                          0.5, state.dims))
        return traj


    def _wait_at_line(self, traj: Trajectory, target: np.ndarray, state: AgentState,
                      context: DrivingContext) -> Trajectory:
        """Open-loop give-way: if the junction is not clear on arrival, stop at the line and
        stand until the predictions say it is clear."""
        p = context.params
        mon = context.monitor(self.connection)
        zone_start = conflict_zone(self.connection, p.give_way).zone_start_s
        k = _grid_index(context, traj.end_time)
        if not mon.must_wait(k, arrival_time(zone_start, float(traj.speed[-1]), p.acceleration)):
            return traj
        target = target.copy()
        target[-1] = 0.0
        speeds = open_loop_speeds(self.path.s, target, state.speed, p.acceleration, p.deceleration)
        traj = trajectory_along(self.path, speeds, state.time, state.dims)
        from_standstill = arrival_time(zone_start, 0.0, p.acceleration)
        k = _grid_index(context, traj.end_time)
        while k < context.horizon_steps - 1 and mon.must_wait(k, from_standstill):
            k += 1
        t_go = (context.others.t0 if context.others is not None else 0.0) + k * _grid_step(context)
        if t_go > traj.end_time + 1e-6:
            end = traj.final_state
            traj = traj.concat(stationary(end.position, end.heading, traj.end_time, t_go - traj.end_time,
                                          0.5, state.dims))
        return traj


def _grid_step(context: DrivingContext) -> float:
    """Time step [s] of the prediction grid (the rollout default when nobody is predicted)."""
    return context.others.dt if context.others is not None else 0.1


def _grid_index(context: DrivingContext, time: float) -> int:
    if context.others is None:
        return 0
    return context.others.index(time)


def _cap_for_leader(path: Polyline, target: np.ndarray, others: PredictedAgents, state: AgentState,
                    p: ManeuverParams) -> np.ndarray:
    """Open loop: beyond a slower vehicle ahead on the path, drive no faster than it [m/s]."""
    k = others.index(state.time)
    xy, heading, speed = others.window(k, k + 1)
    s, d, _ = path.project(xy[:, 0, :])
    aligned = np.abs(wrap_angle(heading[:, 0] - path.heading_at(np.clip(s, 0, path.length)))) < math.pi / 3
    ahead = (s > 1.0) & (s < path.length) & (np.abs(d) < 1.6) & aligned & (speed[:, 0] >= p.leader_min_speed)
    if not ahead.any():
        return target
    i = int(np.argmin(np.where(ahead, s, np.inf)))
    cap_from = s[i] - p.leader_gap - 0.5 * (others.length[i] + state.dims.length)
    out = target.copy()
    out[path.s >= cap_from] = np.minimum(out[path.s >= cap_from], max(float(speed[i, 0]), 0.0))
    return out


def _targets(path: Polyline, limits: np.ndarray, p: ManeuverParams) -> np.ndarray:
    curv = path_curvature(path)
    return np.minimum(limits, curvature_speed_limit(curv, p.max_lateral_acceleration))


def _build(kind: ManeuverKind, path: Polyline, limits: np.ndarray, lanes: tuple[Lane, ...], p: ManeuverParams,
           connection: Connection | None = None, stop_duration: float = 0.0, description: str = "",
           end_speed: float | None = None) -> Maneuver:
    target = _targets(path, limits, p)
    if kind is ManeuverKind.STOP:
        target[-1] = 0.0
    if end_speed is not None:                 # what the next maneuver allows on entry
        target[-1] = min(target[-1], end_speed)
    return Maneuver(kind=kind, path=path, target=target, lanes=lanes, connection=connection,
                    stop_duration=stop_duration, description=description,
                    envelope=braking_envelope(path.s, target, p.deceleration))


def _blend_distance(state: AgentState, d0: float) -> float:
    """How far [m] a vehicle off the centre line takes to blend back onto it."""
    return min(max(3.0, 1.0 * state.speed), 8.0) if abs(d0) > 0.25 else 1.0


def _tiny_path(state: AgentState, limit: float) -> tuple[Polyline, np.ndarray]:
    ahead = state.position + 0.3 * np.array([math.cos(state.heading), math.sin(state.heading)])
    return Polyline(np.vstack([state.position, ahead])), np.full(2, limit)


# -- lane-follow ------------------------------------------------------------------------------
def follow_lane(state: AgentState, lanes: list[Lane] | tuple[Lane, ...], p: ManeuverParams,
                end_s: float | None = None, kind: ManeuverKind = ManeuverKind.LANE_FOLLOW,
                end_speed: float | None = None) -> Maneuver:
    """Lane-follow along a lane chain from the vehicle to chain distance end_s [m] (default: its end),
    arriving at no more than end_speed [m/s] when given."""
    chain = smoothed_chain(lanes)
    s0, d0 = chain.line.local_coordinates(state.position)
    end = chain.line.length if end_s is None else chain.to_line_s(end_s)
    if end - s0 < 1.0:
        raise ManeuverNotApplicable("lane-follow: already at the end point")
    path, limits = offset_path(chain, state.position, end, _blend_distance(state, d0), start_sd=(s0, d0))
    return _build(kind, path, limits, chain.lanes, p, end_speed=end_speed,
                  description=f"follow {chain.lanes[0].edge_id} to {chain.lanes[-1].edge_id}")


def visible_lanes(lane: Lane, p: ManeuverParams) -> list[Lane]:
    """The lanes a lane-follow from `lane` drives: no choice, no yielding, up to the horizon."""
    return follow_lanes(lane, p.follow_horizon)


# -- lane change ------------------------------------------------------------------------------
def lane_change(state: AgentState, lane: Lane, left: bool, p: ManeuverParams) -> Maneuver:
    """Move to the neighbouring lane, ending on its centre line aligned with it: the lateral
    offset follows a quintic smoothstep over max(min length, speed x lane-change time)."""
    target_lane = lane.left if left else lane.right
    if target_lane is None or lane.is_internal:
        raise ManeuverNotApplicable(f"lane-change-{'left' if left else 'right'}: no lane there")
    chain = smoothed_chain(follow_lanes(target_lane, p.follow_horizon))
    s0, d0 = chain.line.local_coordinates(state.position)
    # The lateral move finishes on the target lane itself, before the junction at its end
    # (cars do not change lanes inside junctions, and there the vehicle may want to turn off).
    limit = chain.to_line_s(target_lane.length) - 0.5 * state.dims.length - 0.5
    if limit - s0 < p.min_lane_change_length * 0.6:
        raise ManeuverNotApplicable("lane change: the target lane ends before the change could finish")
    # A change already under way (replanned half way across) covers only the offset that is
    # left, at the same lateral pace: starting it afresh over the full length from there would
    # crawl across and sideswipe what it was passing.
    spacing = 0.5 * (lane.width + target_lane.width)
    share = min(max(abs(float(d0)) / spacing, 0.3), 1.0) if spacing > 0 else 1.0
    length = min(max(p.min_lane_change_length, state.speed * p.lane_change_time) * share, limit - s0)
    end = min(chain.line.length, s0 + length + p.lane_change_runout)   # aligned in the new lane
    if len(target_lane.successors) > 1:
        end = min(end, max(limit, s0 + length))
    path, limits = offset_path(chain, state.position, end, length, start_sd=(s0, d0))
    kind = ManeuverKind.LANE_CHANGE_LEFT if left else ManeuverKind.LANE_CHANGE_RIGHT
    seq = LaneSequence(chain.lanes)
    end_lane, _ = seq.locate(min(s0 + length, chain.line.length) * chain.chain_length / max(chain.line.length, 1e-9))
    lanes = (lane,) + tuple(chain.lanes[: chain.lanes.index(end_lane) + 1])
    return _build(kind, path, limits, lanes, p,
                  description=f"change {'left' if left else 'right'} to {target_lane.id}")


# -- turn -------------------------------------------------------------------------------------
def turn(state: AgentState, connection: Connection, p: ManeuverParams) -> Maneuver:
    """Drive through the junction along the connection's internal lanes into the outgoing lane."""
    lanes = tuple(connection.via) + (connection.to_lane,)
    chain = smoothed_chain(lanes)
    head = min(p.turn_exit_length, connection.to_lane.length)
    end = chain.to_line_s(chain.chain_length - connection.to_lane.length + head)
    s0, d0 = chain.line.local_coordinates(state.position)
    path, limits = offset_path(chain, state.position, end, _blend_distance(state, d0), start_sd=(s0, d0))
    if connection.direction.is_left:
        kind = ManeuverKind.TURN_LEFT
    elif connection.direction.is_right:
        kind = ManeuverKind.TURN_RIGHT
    else:
        kind = ManeuverKind.LANE_FOLLOW
    return _build(kind, path, limits, lanes, p, connection=connection,
                  description=f"turn {connection.direction.name.lower()} into {connection.to_lane.edge_id}")


# -- give-way ---------------------------------------------------------------------------------
def connection_speed(connection: Connection, p: ManeuverParams) -> float:
    """Highest speed [m/s] at which the connection's path through the junction can be driven
    (lateral-acceleration limit on its curvature, and the internal lanes' speed limits). Kept on
    the connection, per value of the two parameters it depends on."""
    return connection.cached(("connection speed", p.max_lateral_acceleration, p.turn_exit_length),
                             lambda: _build_connection_speed(connection, p))


def _build_connection_speed(connection: Connection, p: ManeuverParams) -> float:
    chain = smoothed_chain(tuple(connection.via) + (connection.to_lane,))
    head = min(p.turn_exit_length, connection.to_lane.length)
    end = chain.to_line_s(chain.chain_length - connection.to_lane.length + head)
    path, limits = offset_path(chain, chain.line.points[0], end, 1.0)
    return float(np.min(_targets(path, limits, p)))

#: [m] a give-way ends with the front bumper this far before the junction entry
GIVE_WAY_LINE_MARGIN = 0.3


def give_way(state: AgentState, connection: Connection, p: ManeuverParams) -> Maneuver:
    """Approach the junction entry (the end of the incoming lane) and hold there while the
    junction is not clear; terminates at the line once it is clear."""
    lane = connection.from_lane
    chain = smoothed_chain((lane,))
    s0, d0 = chain.line.local_coordinates(state.position)
    end = chain.to_line_s(lane.length - 0.5 * state.dims.length - GIVE_WAY_LINE_MARGIN)   # front at the entry
    if s0 < end - 0.5:
        path, limits = offset_path(chain, state.position, end, _blend_distance(state, d0), start_sd=(s0, d0))
    else:
        path, limits = _tiny_path(state, lane.speed_limit)
    m = _build(ManeuverKind.GIVE_WAY, path, limits, (lane,), p, connection=connection,
               end_speed=connection_speed(connection, p),
               description=f"give way at {connection.junction.id if connection.junction else '?'}")
    # A vehicle already over the line (front in the junction) is committed: it never holds there.
    m.past_line = s0 > end + GIVE_WAY_LINE_MARGIN
    return m


# -- stop -------------------------------------------------------------------------------------
def stop(state: AgentState, lanes: list[Lane], stop_s: float, p: ManeuverParams,
         duration: float | None = None) -> Maneuver:
    """Decelerate to a standstill at chain distance stop_s [m] and stay for `duration` [s]."""
    chain = smoothed_chain(lanes)
    s0, d0 = chain.line.local_coordinates(state.position)
    end = chain.to_line_s(stop_s)
    if end - s0 < 0.2:
        path, limits = _tiny_path(state, chain.lanes[0].speed_limit)
    else:
        path, limits = offset_path(chain, state.position, end, _blend_distance(state, d0), start_sd=(s0, d0))
    return _build(ManeuverKind.STOP, path, limits, chain.lanes, p,
                  stop_duration=p.stop_duration if duration is None else duration, description="stop")
