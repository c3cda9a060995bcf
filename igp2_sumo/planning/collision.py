"""Collisions in planning: when the ego's simulated box first overlaps another vehicle's
(`first_collision`), and which of those collisions are the ego's own (`ego_collision`).

The oriented-box test itself (bounding circles, then the separating-axis test) is
`map.geometry.boxes_overlap`.
"""

from __future__ import annotations

import heapq
import math

import numpy as np
from scipy.spatial import cKDTree

from igp2_sumo.core.controllers import IDMParams
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.geometry import box_corners, boxes_overlap, separating_axis_overlap, wrap_angle_from_minus_pi
from igp2_sumo.planlibrary.constant_velocity import lane_following_lanes
from igp2_sumo.planlibrary.maneuvers import DrivingContext

__all__ = ["box_corners", "boxes_overlap", "ego_collision", "first_collision"]


def first_collision(ego_xy: np.ndarray, ego_heading: np.ndarray, ego_length: float, ego_width: float,
                    others_xy: np.ndarray, others_heading: np.ndarray, others_length: np.ndarray,
                    others_width: np.ndarray) -> tuple[int, int] | None:
    """(time index, vehicle index) of the first overlap between the ego over T steps and
    N others over the same T steps, or None. Shapes: ego (T, 2)/(T,), others (N, T, 2)/(N, T).

    The bounding-circle test runs on the (N, T) grid directly (no broadcast copies of the
    sizes); the separating-axis test only on the pairs whose circles touch."""
    if others_xy.shape[0] == 0 or len(ego_xy) == 0:
        return None
    ego_x, ego_y = ego_xy[:, 0], ego_xy[:, 1]
    length = np.asarray(others_length, dtype=float)
    width = np.asarray(others_width, dtype=float)
    reach = 0.5 * (np.hypot(float(ego_length), float(ego_width)) + np.hypot(length, width))   # (N,)
    close = (ego_x - others_xy[..., 0]) ** 2 + (ego_y - others_xy[..., 1]) ** 2 <= (reach ** 2)[:, None]
    vehicle, step = np.nonzero(close)                                      # row-major: by vehicle
    if not len(step):
        return None
    ego_h = np.asarray(ego_heading, dtype=float)
    hit = separating_axis_overlap(ego_x[step], ego_y[step], ego_h[step], float(ego_length), float(ego_width),
                                  others_xy[vehicle, step, 0], others_xy[vehicle, step, 1],
                                  others_heading[vehicle, step], length[vehicle], width[vehicle])
    if not hit.any():
        return None
    vehicle, step = vehicle[hit], step[hit]
    t = int(step.min())
    return t, int(vehicle[step == t].min())


def ego_collision(traj: Trajectory, context: DrivingContext, dt: float, idm: IDMParams) -> str | None:
    """The id of the first vehicle the ego collides with along `traj` (time step `dt` [s]) and is
    to blame for, or None.

    Predictions do not react to the ego, so two kinds of overlap are not counted: a follower
    running into it from behind with room to keep its distance (`_rear_ended_by_follower`;
    SUMO's car-following does, so do people; counting it would make every action that slows
    down look like a collision), and a vehicle that must give way to the ego at a junction
    (`_gives_way_to_ego`). `idm` gives the follower's comfortable braking and gap."""
    others = context.others
    if others is None or others.count == 0 or len(traj) < 2:
        return None
    k0 = others.index(traj.t[0])
    k1 = k0 + len(traj)
    xy, heading, _ = others.window(k0, k1)
    keep = np.ones(others.count, dtype=bool)
    while keep.any():
        rows = np.nonzero(keep)[0]
        hit = first_collision(traj.xy, traj.heading, traj.dims.length, traj.dims.width,
                              xy[rows], heading[rows], others.length[rows], others.width[rows])
        if hit is None:
            return None
        t, i = hit[0], int(rows[hit[1]])
        if not (_rear_ended_by_follower(traj, t, xy[i], heading[i], context, dt, idm)
                or _gives_way_to_ego(traj, t, xy[i], heading[i], context, dt)):
            return others.ids[i]
        keep[i] = False
    return None

def _gives_way_to_ego(traj: Trajectory, t: int, xy: np.ndarray, heading: np.ndarray,
                      context: DrivingContext, dt: float) -> bool:
    """Whether the other vehicle (positions xy (T, 2) and headings over the segment), hitting
    the ego at step t inside a junction, has to give way to the ego there and would not have
    entered the junction more than the give-way time gap before it: it waits in reality
    (SUMO's foes yield to the ego when its route crosses the junction; our own give-way
    waits for a priority vehicle that close), while a constant-velocity prediction drives on
    regardless."""
    road_map = context.road_map

    def link_at(points, headings):
        """The junction link a vehicle drives at the collision (the internal lane it is on then,
        or soon after: where internal lanes overlap, the later one is less ambiguous) and the
        first step it is on an internal lane of that junction."""
        link = None
        for k in range(t, min(len(points), t + 21), 2):
            lane = road_map.best_lane_at(points[k], headings[k])
            if lane is not None and lane.is_internal and lane.connection is not None:
                link = lane.connection
                if k > t:
                    break
        if link is None or link.junction is None:
            return None, None
        for k in range(0, t + 1, 3):
            lane = road_map.best_lane_at(points[k], headings[k])
            if lane is not None and lane.is_internal and lane.junction_id == link.junction.id:
                return link, k
        return link, t

    near = road_map.lanes_at(traj.xy[t]) + road_map.lanes_at(xy[t])
    if not any(lane.is_internal for lane in near):
        return False                       # not a collision inside a junction
    ego_link, k_ego = link_at(traj.xy, traj.heading)
    other_link, k_other = link_at(xy, heading)
    if ego_link is None or other_link is None:
        return False
    junction = ego_link.junction
    if other_link.junction is not junction or other_link is ego_link:
        return False
    if not junction.must_yield(other_link, ego_link) or junction.must_yield(ego_link, other_link):
        return False
    gap = context.params.give_way.time_gap / dt
    return k_other >= k_ego - gap

def _rear_ended_by_follower(traj: Trajectory, t: int, xy: np.ndarray, heading: np.ndarray,
                            context: DrivingContext, dt: float, idm: IDMParams) -> bool:
    """Whether the other vehicle (positions xy (T, 2) and headings over the segment) hits the
    ego from behind at step t as a follower that had room to keep its distance: it was behind
    the ego in its lane when the segment began, or it came into the ego's tracks (where the
    ego had driven before) far enough behind to brake comfortably for it, or it changed
    lanes into the ego's tracks behind the ego while the ego kept to its own lanes (it cut in
    behind; a prediction does not see the ego, but a driver only changes into a gap it can
    keep, and SUMO's lane-change model waits for one). A car the ego cuts in front of
    without that room is the ego's collision; so is one that comes across into the ego
    (side by side, before it is behind the ego in its tracks)."""
    def behind_aligned(k: int) -> bool:
        h = traj.heading[k]
        rel = xy[k] - traj.xy[k]
        along = rel[0] * math.cos(h) + rel[1] * math.sin(h)
        dh = abs(wrap_angle_from_minus_pi(heading[k] - h))
        return along < 0.0 and dh < math.pi / 4

    if not behind_aligned(t):
        return False
    road_map = context.road_map
    ego_lane = road_map.best_lane_at(traj.xy[0], traj.heading[0])
    other_lane = road_map.best_lane_at(xy[0], heading[0])
    if ego_lane is not None and other_lane is not None:
        if other_lane is ego_lane:
            if float(ego_lane.local_coordinates(xy[0])[0]) < float(ego_lane.local_coordinates(traj.xy[0])[0]):
                return True
        else:
            gap = float(np.hypot(*(traj.xy[0] - xy[0])))
            if ego_lane in lane_following_lanes(other_lane, gap + ego_lane.length + other_lane.length):
                return True
    # Came in behind the ego during the segment: the first step its centre is on the ego's
    # own earlier path, heading the same way, and the gap then against its closing speed.
    tree = cKDTree(traj.xy[: t + 1])
    dist, j = tree.query(xy[: t + 1], distance_upper_bound=1.0)
    dh = np.abs(wrap_angle_from_minus_pi(heading[: t + 1] - traj.heading[np.minimum(j, t)]))
    steps = np.arange(t + 1)
    tracks = np.isfinite(dist) & (j < steps) & (dh < math.pi / 4)
    if not tracks.any():
        return False
    k = int(np.argmax(tracks))
    gap = float(np.hypot(*(traj.xy[k] - xy[k]))) - traj.dims.length
    if gap > 0.0 and ego_lane is not None and other_lane is not None and other_lane is not ego_lane:
        joined = road_map.best_lane_at(traj.xy[j[k]], traj.heading[j[k]])
        ego_run = float(np.sum(np.hypot(*np.diff(traj.xy[: j[k] + 1], axis=0).T))) if j[k] else 0.0
        other_run = float(np.sum(np.hypot(*np.diff(xy[: k + 1], axis=0).T))) if k else 0.0
        if joined is not None and _follows(ego_lane, joined, ego_run) \
                and not _follows(other_lane, joined, other_run):
            return True
    v_other = float(np.hypot(*(xy[min(k + 1, t)] - xy[k]))) / dt if k < t else 0.0
    closing = max(v_other - float(traj.speed[k]), 0.0)
    return gap >= closing * closing / (2.0 * idm.comfortable_deceleration) + idm.min_gap


def _follows(start, lane, run: float, margin: float = 5.0) -> bool:
    """Whether `lane` is `start` or lies ahead of it along lane successors (junction links, no
    lane changes), entered within `run` + `margin` [m] of driving from the start of `start`
    plus its length: i.e. whether a vehicle on `start` that drove `run` metres can be on `lane`
    without having changed lanes."""
    if lane is start:
        return True
    limit = start.length + run + margin
    best = {start.id: start.length}          # lane id -> least distance [m] to its end
    frontier = [(start.length, start.id, start)]
    while frontier:
        reach, _, current = heapq.heappop(frontier)
        if reach > limit or reach > best.get(current.id, math.inf):
            continue
        for link in current.successors:
            nxt = link.lane
            if nxt is lane:
                return True
            end = reach + nxt.length
            if end < best.get(nxt.id, math.inf):
                best[nxt.id] = end
                heapq.heappush(frontier, (end, nxt.id, nxt))
    return False
