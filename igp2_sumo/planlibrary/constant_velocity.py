"""Constant-velocity lane-following predictions (the paper's CVel model).

A vehicle finishes what it is doing (a vehicle inside a junction drives out along its
internal lanes; one off the lane centre, e.g. changing lanes, blends onto the centre line)
and then follows its lane at a constant speed, going straight on where the lane ends in
a junction. Used by A* for the vehicles it does not plan for and by the CVel, CVel-Avg
and Cons baselines.
"""

from __future__ import annotations

import math

import numpy as np

from igp2_sumo.core.predicted import PredictedAgents
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.lane import Lane, TurnDirection
from igp2_sumo.map.polyline import Polyline
from igp2_sumo.planlibrary.paths import LaneSequence, continuation


def _next_link(lane: Lane):
    """The link a lane-following vehicle takes at the end of `lane`: the internal lane's only one,
    else the continuation (only, roundabout-staying or straight link), else the first link."""
    if lane.is_internal:
        return lane.successors[0] if lane.successors else None
    link = continuation(lane)
    if link is not None:
        return link
    straight = [k for k in lane.successors if k.direction is TurnDirection.STRAIGHT]
    return (straight or lane.successors or [None])[0]


def lane_following_lanes(lane: Lane, length: float) -> list[Lane]:
    """Lanes a lane-following vehicle drives from `lane` (inclusive), at least `length` [m] or
    to a dead end."""
    lanes = [lane]
    total = lane.length
    while total < length:
        link = _next_link(lanes[-1])
        if link is None or link.lane in lanes or any(nxt.lane is lane for nxt in link.lane.successors):
            # Never close a loop (a roundabout ring): the last lane would end where the first
            # begins, and a vehicle near its lane's start (its centre still on the lane before)
            # would be projected onto the chain's end and predicted to drive off the road.
            break
        lanes.append(link.lane)
        total += link.lane.length
    return lanes


def lane_following_path(state: AgentState, lane: Lane | None, length: float) -> Polyline:
    """Path [m] a lane-following vehicle drives from its state, at least `length` m long."""
    heading = np.array([math.cos(state.heading), math.sin(state.heading)])
    if lane is None:
        return Polyline(np.vstack([state.position, state.position + max(length, 1.0) * heading]))
    chain = LaneSequence(tuple(lane_following_lanes(lane, length + 20.0)))
    s0, d0 = chain.local_coordinates(state.position)
    blend = min(max(3.0, state.speed), 8.0) if abs(d0) > 0.25 else 1.0
    pts = [state.position[None, :]]
    if chain.length - (s0 + blend) > 0.5:
        pts.append(chain.points(s0 + blend, chain.length))
    path = Polyline(np.vstack(pts))
    if path.length < length:       # the road ends: carry on straight along the last heading
        end = path.points[-1]
        h = path.heading_at(path.length)
        tail = end + (length - path.length + 1.0) * np.array([math.cos(h), math.sin(h)])
        path = Polyline(np.vstack([path.points, tail]))
    return path


def lane_following_trajectory(state: AgentState, lane: Lane | None, duration: float,
                              dt: float = 0.1) -> Trajectory:
    """Constant-speed lane following from `state` for `duration` [s], sampled every dt [s]."""
    v = max(float(state.speed), 0.0)
    n = max(2, int(math.ceil(duration / dt)) + 1)
    t = state.time + dt * np.arange(n)
    if v < 0.05:
        return Trajectory(t, np.full(n, state.x), np.full(n, state.y), np.full(n, state.heading),
                          np.zeros(n), np.zeros(n), state.dims)
    path = lane_following_path(state, lane, v * (t[-1] - t[0]) + 1.0)
    s = np.clip(v * (t - t[0]), 0.0, path.length)
    xy = path.position(s)
    heading = np.asarray(path.heading_at(np.minimum(s, path.length - 1e-6)), dtype=float)
    heading[0] = state.heading
    return Trajectory(t, xy[:, 0], xy[:, 1], heading, np.full(n, v), np.zeros(n), state.dims)


def constant_velocity_prediction(ids: list[str], states: list[AgentState], lanes: list[Lane | None],
                                 t0: float, dt: float, steps: int,
                                 speeds: list[float] | None = None) -> PredictedAgents:
    """Every vehicle follows its lane at a constant speed [m/s] (default: its current speed)."""
    if not states:
        return PredictedAgents.empty(t0, dt)
    n = len(states)
    xy = np.empty((n, steps, 2))
    heading = np.empty((n, steps))
    speed = np.empty((n, steps))
    k = dt * np.arange(steps)
    for i, (state, lane) in enumerate(zip(states, lanes)):
        v = max(float(states[i].speed if speeds is None else speeds[i]), 0.0)
        offset = (t0 - state.time)          # states observed slightly before t0 are advanced
        path = lane_following_path(state, lane, v * (k[-1] + max(offset, 0.0)) + 1.0)
        s = np.clip(v * (k + offset), 0.0, path.length)
        xy[i] = path.position(s)
        heading[i] = path.heading_at(np.minimum(s, path.length - 1e-6))
        if v < 0.05:
            heading[i] = state.heading
        speed[i] = v
    return PredictedAgents(tuple(ids), t0, dt, xy, heading, speed,
                           np.array([s.dims.length for s in states]), np.array([s.dims.width for s in states]),
                           tuple(lane.id if lane is not None else None for lane in lanes))
