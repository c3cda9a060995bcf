"""Occlusion (paper, Section IV-C): gaps in an observed history are filled with A* from the
state before each gap to the state after it, velocity-smoothed, before recognition runs."""

from __future__ import annotations

import math

import numpy as np

from igp2_sumo.core.goals import PointGoal
from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.geometry import wrap_angle_from_minus_pi
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.planlibrary.velocity_smoother import SmootherParams, VelocitySmoother
from igp2_sumo.recognition.astar import AStarParams, astar_search
from igp2_sumo.recognition.clock import ActivityClock
from igp2_sumo.recognition.completion import completion
from igp2_sumo.recognition.piecewise_smoothing import smooth_from


def _retime(traj: Trajectory, t0: float, t1: float) -> Trajectory:
    """The same path with times mapped linearly onto [t0, t1] (speeds and accelerations scaled)."""
    span = traj.end_time - traj.start_time
    if span <= 1e-9 or t1 <= t0:
        return traj
    c = (t1 - t0) / span
    t = t0 + (traj.t - traj.start_time) * c
    return Trajectory(t, traj.x, traj.y, traj.heading, traj.speed / c, traj.acceleration / (c * c), traj.dims)


def _interpolate(a: AgentState, b: AgentState, dt: float = 0.1) -> Trajectory:
    n = max(2, int(math.ceil((b.time - a.time) / dt)) + 1)
    w = np.linspace(0.0, 1.0, n)
    dh = wrap_angle_from_minus_pi(b.heading - a.heading)
    return Trajectory(a.time + w * (b.time - a.time), a.x + w * (b.x - a.x), a.y + w * (b.y - a.y),
                      a.heading + w * dh, a.speed + w * (b.speed - a.speed), np.full(n, (b.speed - a.speed)
                                                                              / max(b.time - a.time, 1e-6)),
                      a.dims)


def fill_gaps(history_trajectory: Trajectory, gaps, context: DrivingContext,
              smoother: VelocitySmoother | None = None, params: AStarParams = AStarParams(plans=1),
              goal_radius: float = 1.5, clock: ActivityClock | None = None) -> Trajectory:
    """The history with each gap filled (paper IV-C): A* from the state before the gap to a
    goal at the state after it, velocity-smoothed and re-timed to fit the gap exactly. A gap
    no plan bridges is filled by linear interpolation. `gaps` are history indices whose sample
    does not follow the previous one in time."""
    traj = history_trajectory
    if not gaps:
        return traj
    road_map = context.road_map
    smoother = smoother if smoother is not None else VelocitySmoother(SmootherParams())
    pieces = []
    prev = 0
    for i in sorted(int(g) for g in gaps if 0 < int(g) < len(traj)):
        before = traj._subset(slice(prev, i))
        a, b = traj.state(i - 1), traj.state(i)
        filled = None
        lane = road_map.best_lane_at(a.position, a.heading)
        if lane is not None:
            start = completion(ManeuverKind.LANE_FOLLOW, a, lane, context)
            goal = PointGoal(point=b.position, name="re-appearance", radius=goal_radius)
            token = clock.start("astar") if clock is not None else None
            result = astar_search(start, goal, context, params)
            if clock is not None:
                clock.stop(token)
                clock.searches += 1
            if result.plans:
                plan_traj, _ = smooth_from(smoother, result.plans[0].trajectory, 1, clock)
                filled = _retime(plan_traj, a.time, b.time)
        if filled is None:
            filled = _interpolate(a, b)
        filled = filled.slice(None, b.time - 1e-6)
        pieces.append(before.concat(filled) if len(filled) else before)
        prev = i
    pieces.append(traj._subset(slice(prev, len(traj))))
    out = pieces[0]
    for piece in pieces[1:]:
        out = out.concat(piece)
    return out


__all__ = ["fill_gaps"]
