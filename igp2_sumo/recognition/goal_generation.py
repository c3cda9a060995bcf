"""Goal generation (paper, Section III-D): the possible goals of an observed vehicle.

Static goals are the visible ends of the vehicle's current road and of the roads it connects
to, bounded by the ego's view region (a circle). We walk the lane graph forward from the
vehicle's lane - successors through junctions, and lateral neighbours on the same edge - and
wherever a route leaves the view circle or ends in a dead end we put a goal at the last visible
point of that road: one goal per road (edge), covering all its lanes, named after the edge.
The road the vehicle came from (driving back along it) and U-turns are excluded.

A dynamic stopping goal is added at the vehicle's position while it stands (near) still
(the S4 case: a vehicle stopping to let the ego merge in front of it), but not inside a
junction, where a standing vehicle waits to clear it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from igp2_sumo.core.goals import Goal, PointGoal, StoppingGoal
from igp2_sumo.core.state import AgentState
from igp2_sumo.map.lane import Lane, TurnDirection
from igp2_sumo.map.road_map import RoadMap


@dataclass(frozen=True)
class GoalGenerationParams:
    """Goal generation settings."""

    view_radius: float = 1000.0      #: [m] ego's view circle (S1-S4: sees everything; towns: 50)
    goal_margin: float = 1.0         #: [m] goal radius = half the road width + this margin
    end_setback: float = 1.0         #: [m] a goal sits this far before the visible end of its road
    stopping_speed: float = 0.3      #: [m/s] below this a vehicle gets a stopping goal where it is
    stopping_radius: float = 2.0     #: [m] radius of a stopping goal
    stopping_max_speed: float = 0.5  #: [m/s] a stopping goal is reached at or below this speed
    max_lanes: int = 400             #: safety bound on the lane-graph walk [lanes]

    RANGES = {"view_radius": "> 0", "goal_margin": ">= 0", "end_setback": ">= 0", "stopping_speed": ">= 0",
              "stopping_radius": "> 0", "stopping_max_speed": ">= 0", "max_lanes": ">= 1"}


@dataclass(frozen=True, eq=False)
class RoadGoal(PointGoal):
    """A goal at the visible end of a road: `edge_id` is the SUMO edge it lies on (matched
    against a vehicle's route in goals.csv), `lane_ids` the edge's lanes it covers."""

    edge_id: str = ""
    lane_ids: tuple[str, ...] = ()


@dataclass(frozen=True, eq=False)
class RoadStoppingGoal(StoppingGoal):
    """A dynamic stopping goal at a standing vehicle's position, on edge `edge_id`."""

    edge_id: str = ""
    lane_ids: tuple[str, ...] = ()


def goal_edge_id(goal: Goal) -> str | None:
    """The SUMO edge a goal lies on, if known."""
    return getattr(goal, "edge_id", None) or None


def goal_lane_ids(goal: Goal) -> tuple[str, ...]:
    """The lanes a goal covers, if known."""
    return tuple(getattr(goal, "lane_ids", ()) or ())


def _lane_bounds(lane: Lane) -> tuple[float, float, float]:
    """(x, y, r): a circle [m] around every point of the lane's centre line, kept on the line."""
    line = lane.centre
    return line.cached("bounding circle", lambda: _bounding_circle(line.points))


def _bounding_circle(pts: np.ndarray) -> tuple[float, float, float]:
    """(x, y, r) [m]: the circle about the middle of the points' bounding box through the
    farthest point (not the smallest enclosing circle; enough to skip lanes wholly inside)."""
    mid = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
    r = float(np.max(np.hypot(pts[:, 0] - mid[0], pts[:, 1] - mid[1])))
    return float(mid[0]), float(mid[1]), r


def _circle_exit(lane: Lane, centre: np.ndarray, radius: float, s_from: float = 0.0) -> float | None:
    """Arc length [m] where the lane's centre line, from s_from [m] on, leaves the view circle
    after being inside it; None if it stays inside to its end; 0.0 if it is never inside."""
    bx, by, br = _lane_bounds(lane)
    gap = math.hypot(bx - centre[0], by - centre[1])
    if gap + br <= radius - 1e-6:
        return None                       # the whole lane is inside the circle
    line = lane.centre
    s_from = min(max(s_from, 0.0), line.length)
    keep = line.s > s_from + 1e-9
    s = np.concatenate([[s_from], line.s[keep]])
    pts = np.vstack([line.position(s_from)[None, :], line.points[keep]])
    inside = np.hypot(pts[:, 0] - centre[0], pts[:, 1] - centre[1]) <= radius
    if not inside.any():
        return 0.0
    first_in = int(np.argmax(inside))
    if inside[first_in:].all():
        return None
    k = first_in + int(np.argmin(inside[first_in:]))          # first point outside after entering
    a, b = pts[k - 1], pts[k]
    # Solve |a + u (b - a) - c| = r for u in [0, 1].
    d, f = b - a, a - centre
    qa, qb, qc = float(d @ d), 2.0 * float(f @ d), float(f @ f) - radius * radius
    disc = max(qb * qb - 4 * qa * qc, 0.0)
    u = (-qb + math.sqrt(disc)) / (2 * qa) if qa > 1e-12 else 0.0
    u = min(max(u, 0.0), 1.0)
    return float(s[k - 1] + u * (s[k] - s[k - 1]))


def _edge_goal(road_map: RoadMap, lane: Lane, s_end: float, params: GoalGenerationParams) -> RoadGoal:
    """A goal across all lanes of `lane`'s edge at distance s_end [m] along `lane`."""
    lanes = road_map.edge_lanes(lane.edge_id) or [lane]
    s = max(0.0, min(s_end - params.end_setback, lane.length))
    # Project the point on this lane to every lane of the edge; the goal sits at their middle.
    heading = lane.heading_at(min(s, lane.length - 1e-6))
    normal = np.array([-math.sin(heading), math.cos(heading)])
    here = lane.position(s)
    offsets = []
    for other in lanes:
        os_, od = other.local_coordinates(here)
        offsets.append(float(np.clip(-od, -50.0, 50.0)))   # the other lane's centre relative to here
    lo, hi = min(offsets), max(offsets)
    point = here + 0.5 * (lo + hi) * normal
    half_width = 0.5 * (hi - lo) + max(other.width for other in lanes) / 2.0
    return RoadGoal(point=point, name=lane.edge_id, radius=half_width + params.goal_margin,
                    edge_id=lane.edge_id, lane_ids=tuple(other.id for other in lanes))


def _edge_ends(road_map: RoadMap, edge_id: str) -> tuple[np.ndarray, np.ndarray] | None:
    lanes = road_map.edge_lanes(edge_id)
    if not lanes:
        return None
    start = np.mean([lane.centre.points[0] for lane in lanes], axis=0)
    end = np.mean([lane.centre.points[-1] for lane in lanes], axis=0)
    return start, end


def is_reverse_edge(road_map: RoadMap, a: str, b: str, tolerance: float = 10.0) -> bool:
    """Whether edge b runs between the same places as edge a in the opposite direction."""
    ea, eb = _edge_ends(road_map, a), _edge_ends(road_map, b)
    if ea is None or eb is None or a == b:
        return False
    return (float(np.hypot(*(ea[0] - eb[1]))) < tolerance and float(np.hypot(*(ea[1] - eb[0]))) < tolerance)


def reverse_edges(road_map: RoadMap, tolerance: float = 10.0) -> dict[str, frozenset]:
    """edge id -> the edges that are its reverse (`is_reverse_edge`, ends within `tolerance` [m]),
    for all normal edges of the map at once; built once per tolerance and kept on the map."""
    return road_map.cached(("reverse edges", tolerance), lambda: _build_reverse_edges(road_map, tolerance))


def _build_reverse_edges(road_map: RoadMap, tolerance: float) -> dict[str, frozenset]:
    ids = [e for e in road_map.edge_ids if _edge_ends(road_map, e) is not None]
    ends = np.array([np.concatenate(_edge_ends(road_map, e)) for e in ids]).reshape(-1, 4)
    out: dict[str, frozenset] = {}
    if len(ids):
        start, end = ends[:, :2], ends[:, 2:]
        # b reverses a: a's start near b's end and a's end near b's start
        d1 = np.hypot(start[:, None, 0] - end[None, :, 0], start[:, None, 1] - end[None, :, 1])
        d2 = np.hypot(end[:, None, 0] - start[None, :, 0], end[:, None, 1] - start[None, :, 1])
        hit = (d1 < tolerance) & (d2 < tolerance)
        np.fill_diagonal(hit, False)
        for i, a in enumerate(ids):
            out[a] = frozenset(ids[j] for j in np.flatnonzero(hit[i]))
    return out


def _normal_edge(lane: Lane) -> str | None:
    """The normal edge a lane belongs to, or (internal lane) the one its connection leaves."""
    if not lane.is_internal:
        return lane.edge_id
    if lane.connection is not None:
        return lane.connection.from_lane.edge_id
    return None


def generate_goals(state: AgentState, lane: Lane | None, road_map: RoadMap,
                   view_centre=None, view_radius: float | None = None,
                   params: GoalGenerationParams = GoalGenerationParams(),
                   came_from: tuple[str, ...] = ()) -> list[Goal]:
    """Possible goals of a vehicle in `state` on `lane` (None: looked up from the position).

    view_centre [m] / view_radius [m]: the ego's view circle (default: the vehicle's position
    and params.view_radius). `came_from`: edges the vehicle was observed on before; goals on
    their reverse edges (driving back) are excluded. Returns RoadGoals (one per edge) and,
    when the vehicle stands still, a RoadStoppingGoal at its position (last).
    """
    if lane is None:
        lane = road_map.best_lane_at(state.position, state.heading)
    goals: list[Goal] = []
    if lane is None:
        return goals
    centre = np.asarray(state.position if view_centre is None else view_centre, dtype=float)
    radius = params.view_radius if view_radius is None else float(view_radius)
    here_edge = _normal_edge(lane)
    behind = {e for e in (*came_from, here_edge) if e}
    reverse = reverse_edges(road_map)
    excluded = set().union(*(reverse.get(b, frozenset()) for b in behind)) if behind else set()

    by_edge: dict[str, RoadGoal] = {}

    def add(goal_lane: Lane, s_end: float) -> None:
        if goal_lane.is_internal or goal_lane.edge_id in by_edge or goal_lane.edge_id in excluded:
            return
        by_edge[goal_lane.edge_id] = _edge_goal(road_map, goal_lane, s_end, params)

    start = [lane]
    if not lane.is_internal:
        for neighbour in road_map.edge_lanes(lane.edge_id):
            if neighbour is not lane:
                start.append(neighbour)
    seen: set[str] = set()
    stack = list(reversed(start))
    while stack and len(seen) < params.max_lanes:
        current = stack.pop()
        if current.id in seen:
            continue
        seen.add(current.id)
        s_from = float(current.local_coordinates(state.position)[0]) if current in start else 0.0
        leave = _circle_exit(current, centre, radius, s_from)
        if leave is not None:
            # The route leaves the view region on this lane: goal at its last visible point
            # (a lane that starts outside the circle belongs to a road we cannot see).
            if leave > 0.5:
                add(current, leave)
            continue
        links = [link for link in current.successors
                 if link.connection.direction not in (TurnDirection.TURNAROUND, TurnDirection.TURNAROUND_LEFTHAND)]
        if not current.successors:
            add(current, current.length)       # dead end: the road ends here
            continue
        for link in links:
            if link.lane.edge_id in excluded:
                continue
            stack.append(link.lane)
        if not current.is_internal:
            for neighbour in (current.left, current.right):
                if neighbour is not None and neighbour.id not in seen:
                    stack.append(neighbour)

    # Order goals by their edge id so results are stable between calls.
    goals = [by_edge[e] for e in sorted(by_edge)]
    # Not inside a junction: a vehicle standing there waits to clear it (a left turn held at
    # SUMO's internal waiting position until the oncoming traffic has passed); it goes on.
    if state.speed < params.stopping_speed and not lane.is_internal:
        edge = lane.edge_id
        goals.append(RoadStoppingGoal(point=np.array(state.position), name=f"stop@{edge}",
                                      radius=params.stopping_radius, max_speed=params.stopping_max_speed,
                                      edge_id=edge, lane_ids=(lane.id,)))
    return goals
