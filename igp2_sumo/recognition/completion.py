"""Completing a vehicle's current maneuver before inverse planning (paper, Section III-D,
Inverse Planning: "A* starts after completing the current maneuver"): the trajectory that
finishes it, the lane the vehicle is on then and the macro actions the search may start with."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.lane import Lane
from igp2_sumo.map.road_map import RoadMap, wrap_angle
from igp2_sumo.planlibrary.give_way import arrival_time, conflict_zone
from igp2_sumo.planlibrary.macro_actions import MacroKind
from igp2_sumo.planlibrary.maneuvers import (DrivingContext, Maneuver, ManeuverNotApplicable, follow_lane,
                                             lane_change, turn)
from igp2_sumo.planlibrary.paths import LaneSequence
from igp2_sumo.planlibrary.speed_profile import stationary


@dataclass(frozen=True, eq=False)
class Completion:
    """The completed current maneuver: its trajectory (from the vehicle's state; one sample
    when there is nothing to complete), the lane the vehicle is on afterwards, and the macro
    actions the search may start with (None: any)."""

    maneuver: ManeuverKind
    trajectory: Trajectory
    lane: Lane
    first_kinds: frozenset | None = None


def _single(state: AgentState) -> Trajectory:
    return Trajectory.from_states([state])


def _lane_change_target(state: AgentState, lane: Lane, left: bool, offset: float = 0.3) -> tuple[Lane, bool] | None:
    """(target lane, already in it) of a lane change in progress, or None when impossible.

    SUMO switches the lane id half-way: a vehicle already on the far side of the new lane's
    centre (left of it when moving right) is in its target lane and only aligns."""
    if lane.is_internal:
        return None
    _, d = lane.local_coordinates(state.position)
    coming_from_other_side = d < -offset if left else d > offset
    neighbour = lane.left if left else lane.right
    if coming_from_other_side or neighbour is None:
        return (lane, True) if (coming_from_other_side or abs(d) > 0.05) else None
    return neighbour, False


def _align(state: AgentState, lane: Lane, context: DrivingContext, kind: ManeuverKind) -> Trajectory:
    """Blend onto the centre line of `lane` (the end of a lane change)."""
    p = context.params
    s0, _ = lane.local_coordinates(state.position)
    # Stay on this lane: driving on into the junction ahead would pass its exits.
    end = min(lane.length - 0.5, s0 + min(max(3.0, state.speed), 8.0) + 2.0)
    try:
        m = follow_lane(state, [lane], p, end_s=end, kind=kind)
    except ManeuverNotApplicable:
        return _single(state)
    return m.open_loop(state, context)


def _wait_in_junction(state: AgentState, lane: Lane, context: DrivingContext) -> Trajectory:
    """Give-way inside a junction (a left turn at its internal stop line): stand until the
    predictions say the conflict zone is clear, then drive out along the internal lanes."""
    p = context.params
    connection = lane.connection
    others = context.others
    traj = _single(state)
    start = state
    if others is not None and others.count:
        mon = context.monitor(connection)
        zone = conflict_zone(connection, p.give_way)
        s_in, _ = LaneSequence(tuple(connection.via)).local_coordinates(state.position)
        arrival = arrival_time(max(zone.zone_start_s - s_in, 0.0), 0.0, p.acceleration)
        k = others.index(state.time)
        k0 = k
        while k < context.horizon_steps - 1 and mon.must_wait(k, arrival):
            k += 1
        if k > k0:
            t_go = others.t0 + k * others.dt
            traj = stationary(state.position, state.heading, state.time, max(t_go - state.time, 0.1), 0.5,
                              state.dims)
            start = traj.final_state
    try:
        rest = turn(start, connection, p).open_loop(start, context)
    except ManeuverNotApplicable:
        return traj
    return traj.concat(rest) if len(traj) > 1 else rest


def complete_maneuver(kind: ManeuverKind, state: AgentState, lane: Lane, context: DrivingContext
                      ) -> Trajectory | None:
    """The trajectory that completes maneuver `kind` from `state` on `lane` (one sample when
    there is nothing to complete), or None when the maneuver does not apply there."""
    done = completion(kind, state, lane, context)
    return None if done is None else done.trajectory


def completion(kind: ManeuverKind, state: AgentState, lane: Lane, context: DrivingContext) -> Completion | None:
    """`complete_maneuver` with the lane afterwards and the allowed first macro actions.

    lane-follow: nothing to complete (inside a junction: drive out of it).
    lane-change-left/right: finish the change into the neighbour lane (align when already in
    it). turn-left/right (inside a junction): follow the internal lanes out. give-way: nothing to complete before a junction, but the first
    macro action must be an Exit; inside a junction, wait for the conflict zone to clear,
    then drive out. stop: stand still where it is for the stop duration."""
    p = context.params
    try:
        if kind is ManeuverKind.LANE_FOLLOW:
            if lane.is_internal and lane.connection is not None:
                # Inside a junction the only macro action is a long Continue that would drive
                # past every exit (in a roundabout): finish the junction first.
                m = turn(state, lane.connection, p)
                return Completion(kind, m.open_loop(state, context), lane.connection.to_lane)
            return Completion(kind, _single(state), lane)
        if kind in (ManeuverKind.LANE_CHANGE_LEFT, ManeuverKind.LANE_CHANGE_RIGHT):
            left = kind is ManeuverKind.LANE_CHANGE_LEFT
            target = _lane_change_target(state, lane, left)
            if target is None:
                return None
            target_lane, aligned = target
            if aligned:
                return Completion(kind, _align(state, target_lane, context, kind), target_lane)
            # Mid-change, only the rest of the lateral move remains: shorten the maneuver.
            _, d_target = target_lane.local_coordinates(state.position)
            frac = min(max(abs(d_target) / max(target_lane.width, 0.1), 0.2), 1.0)
            pc = replace(p, lane_change_time=p.lane_change_time * frac,
                         min_lane_change_length=p.min_lane_change_length * frac)
            m = lane_change(state, lane, left, pc)
            traj = m.open_loop(state, context)
            return Completion(kind, traj, lane_at_end(m, traj.final_state, context.road_map))
        if kind in (ManeuverKind.TURN_LEFT, ManeuverKind.TURN_RIGHT):
            connection = lane.connection if lane.is_internal else None
            if connection is None:
                return None
            m = turn(state, connection, p)
            return Completion(kind, m.open_loop(state, context), connection.to_lane)
        if kind is ManeuverKind.GIVE_WAY:
            if lane.is_internal:
                if lane.connection is None:
                    return None
                return Completion(kind, _wait_in_junction(state, lane, context), lane.connection.to_lane)
            if not lane.outgoing_connections:
                return None
            return Completion(kind, _single(state), lane, frozenset({MacroKind.EXIT}))
        if kind is ManeuverKind.STOP:
            traj = stationary(state.position, state.heading, state.time, p.stop_duration, 0.5, state.dims)
            return Completion(kind, traj, lane)
    except ManeuverNotApplicable:
        return None
    return None


def lane_at_end(maneuver: Maneuver, state: AgentState, road_map: RoadMap) -> Lane:
    """The lane (of those a maneuver drives) the vehicle is on at `state`."""
    best, best_score = None, math.inf
    x, y = float(state.position[0]), float(state.position[1])
    for lane in maneuver.lanes:
        s, d, dist = lane.centre.project_xy(x, y)
        if s < -1.0 or s > lane.length + 1.0:
            continue
        dh = abs(wrap_angle(state.heading - lane.heading_at(min(max(s, 0.0), lane.length))))
        score = float(dist) + 2.0 * dh
        if score < best_score - 1e-9 or (abs(score - best_score) < 0.05 and best is not None):
            best, best_score = lane, score
    if best is None:
        best = road_map.best_lane_at(state.position, state.heading) or maneuver.lanes[-1]
    return best


__all__ = ["Completion", "complete_maneuver", "completion", "lane_at_end"]
