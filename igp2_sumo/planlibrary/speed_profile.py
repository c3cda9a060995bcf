"""Target speeds along a reference path from domain heuristics, and open-loop speed profiles.

Targets: the lane speed limit and a lateral-acceleration limit on curvature. The braking
envelope turns targets ahead into the highest speed from which each can still be met at a
comfortable deceleration; the open-loop profile adds the acceleration limit from a start
speed. Velocity smoothing (IPOPT) later refines whole plans.
"""

from __future__ import annotations

import math

import numpy as np

from igp2_sumo.core.state import VehicleDims
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.polyline import Polyline


def curvature_speed_limit(curvature: np.ndarray, max_lateral_acceleration: float,
                          floor: float = 2.0) -> np.ndarray:
    """Speed [m/s] at which |curvature| [1/m] produces the given lateral acceleration [m/s^2]."""
    with np.errstate(divide="ignore"):
        v = np.sqrt(max_lateral_acceleration / np.maximum(np.abs(curvature), 1e-6))
    return np.maximum(v, floor)


def _envelope(env: list, arc: list, deceleration: float) -> list:
    """`braking_envelope` on plain float lists, in place: comparisons instead of max() (the
    same values: max(x, 0.0) is x unless 0.0 > x)."""
    sqrt = math.sqrt
    two_dec = 2.0 * deceleration
    for i in range(len(env) - 2, -1, -1):
        nxt = env[i + 1]
        gap = arc[i + 1] - arc[i]
        if gap < 0.0:
            gap = 0.0
        reach = sqrt(nxt ** 2 + two_dec * gap)
        if reach < env[i]:
            env[i] = reach
    return env


def braking_envelope(s: np.ndarray, target: np.ndarray, deceleration: float) -> np.ndarray:
    """Highest speed [m/s] at each s [m] from which all later targets are reachable braking at
    `deceleration` [m/s^2]."""
    env = np.array(target, dtype=float).tolist()      # plain floats: this loop runs per maneuver
    arc = np.asarray(s, dtype=float).tolist()
    return np.array(_envelope(env, arc, deceleration))


def open_loop_speeds(s: np.ndarray, target: np.ndarray, initial_speed: float,
                     acceleration: float, deceleration: float) -> np.ndarray:
    """Speeds [m/s] along s [m]: start at initial_speed, accelerate at most `acceleration`,
    meet every target ahead braking at most `deceleration` [m/s^2]."""
    arc = np.asarray(s, dtype=float).tolist()
    env = _envelope(np.array(target, dtype=float).tolist(), arc, deceleration)
    v = [0.0] * len(env)
    if v:
        v[0] = float(initial_speed)
    sqrt = math.sqrt
    two_acc = 2.0 * acceleration
    four_dec = 4.0 * deceleration
    for i in range(1, len(v)):
        ds = arc[i] - arc[i - 1]
        if ds < 0.0:
            ds = 0.0
        prev = v[i - 1] ** 2
        up = sqrt(prev + two_acc * ds)
        # When a target cannot be met comfortably (we start too fast), brake at twice the
        # comfortable deceleration rather than jump.
        rest = prev - four_dec * ds
        down = sqrt(0.0 if 0.0 > rest else rest)         # max(rest, 0.0)
        floor = down if down > env[i] else env[i]      # max(env[i], down)
        v[i] = floor if floor < up else up              # min(up, floor)
    return np.array(v)


def stationary(state_xy: np.ndarray, heading: float, t0: float, duration: float, dt: float,
               dims: VehicleDims) -> Trajectory:
    """Standing still at a point for `duration` [s], sampled every dt [s]."""
    n = max(2, int(np.ceil(duration / dt)) + 1)
    t = t0 + np.linspace(0.0, duration, n)
    return Trajectory(t, np.full(n, state_xy[0]), np.full(n, state_xy[1]), np.full(n, heading),
                      np.zeros(n), np.zeros(n), dims)


def trajectory_along(path: Polyline, speeds: np.ndarray, t0: float, dims: VehicleDims,
                     s_from: float = 0.0, s_to: float | None = None) -> Trajectory:
    """Time-parametrise the part of a path between two arc lengths [m] driven at `speeds`
    (given at the path points)."""
    s_to = path.length if s_to is None else s_to
    s, x, y, ds, crawl, heading = _path_samples(path, s_from, s_to)
    v = np.interp(s, path.s, speeds)
    return Trajectory._along(x, y, ds, crawl, heading, v, t0, dims)


def _path_samples(path: Polyline, s_from: float, s_to: float):
    """The speed-independent part of `trajectory_along` (arc lengths, points, their distances,
    headings) for one path and span, computed once: a maneuver's path is driven from many start
    speeds and times (A* templates, rollouts). Read-only arrays, shared by the trajectories."""
    return path.cached(("trajectory samples", s_from, s_to), lambda: _build_path_samples(path, s_from, s_to))


def _build_path_samples(path: Polyline, s_from: float, s_to: float):
    mask = (path.s > s_from + 1e-6) & (path.s < s_to - 1e-6)
    s = np.concatenate([[s_from], path.s[mask], [s_to]])
    xy = np.asarray(path.position(s), dtype=float).reshape(-1, 2)
    heading = np.array(path.heading_at(np.minimum(s, path.length - 1e-6)), dtype=float).reshape(-1)
    ds = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    crawl = np.where(ds > 1e-6, ds / 1e-3, 0.0)
    x, y = xy[:, 0].copy(), xy[:, 1].copy()
    samples = (s, x, y, ds, crawl, heading)
    for arr in samples:
        arr.setflags(write=False)
    return samples
