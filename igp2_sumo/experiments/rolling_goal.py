"""The ego's rolling goal on a route (paper, Section IV-A, towns): the goal is continually moved
to the outermost point of the ego's route within its observation radius, until the route's
end comes into view. The run succeeds at the route's end and fails when the ego leaves the
route's edges (a wrong turn).
"""

from __future__ import annotations

import numpy as np

from igp2_sumo.core.goals import PointGoal
from igp2_sumo.core.state import AgentState
from igp2_sumo.experiments.town_routes import route_lanes
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.planlibrary.paths import LaneSequence


class RollingGoal:
    """Goals along a route of edges; `update(state)` gives the goal for the ego's position."""

    def __init__(self, road_map: RoadMap, edges: list[str], final_goal: PointGoal, radius: float,
                 goal_radius: float = 3.5, spacing: float = 1.0):
        lanes = route_lanes(road_map, list(edges))
        if lanes is None:
            raise ValueError(f"the ego's route {' '.join(edges)} is not connected in {road_map.source}")
        self.edges = tuple(edges)
        self.edge_set = frozenset(edges)
        self.final_goal = final_goal
        self.radius = radius
        self.goal_radius = goal_radius
        chain = LaneSequence(tuple(lanes))
        self.length = chain.length
        n = max(2, int(np.ceil(chain.length / spacing)) + 1)
        self._s = np.linspace(0.0, chain.length, n)
        self._points = np.array([chain.locate(s)[0].position(chain.locate(s)[1]) for s in self._s])
        self._index = 0
        self.goal: PointGoal = final_goal

    def _progress(self, xy: np.ndarray) -> int:
        """Index of the route point nearest the ego, searching a window ahead of the last one."""
        lo = max(self._index - 5, 0)
        hi = min(self._index + 200, len(self._points))
        window = self._points[lo:hi]
        nearest = lo + int(np.argmin(np.sum((window - xy) ** 2, axis=1)))
        self._index = max(self._index, nearest)
        return self._index

    def _first_outside(self, i: int, xy: np.ndarray, chunk: int = 128) -> int | None:
        """Offset from route point i of the first point farther than the radius from xy, or None.
        Searched a chunk at a time: it is usually within the first radius / spacing points, and
        this runs every SUMO step."""
        points = self._points
        for lo in range(i, len(points), chunk):
            ahead = points[lo:lo + chunk]
            outside = np.flatnonzero(np.hypot(ahead[:, 0] - xy[0], ahead[:, 1] - xy[1]) > self.radius)
            if len(outside):
                return lo - i + int(outside[0])
        return None

    def update(self, state: AgentState) -> PointGoal:
        """The goal for the ego now: the last route point still within the radius, or the final goal."""
        xy = np.asarray(state.position, dtype=float)
        i = self._progress(xy)
        first = self._first_outside(i, xy)
        # The route's end is the goal only once the whole rest of the route is in view: a route
        # that loops back past its end (a roundabout, a block) brings the end point within the
        # radius long before the ego gets there, and aiming at it then cuts the loop short.
        if first is None:
            self.goal = self.final_goal
            return self.goal
        j = i + max(first - 1, 0)
        point = self._points[j]
        if self.goal is self.final_goal or np.hypot(*(self.goal.point - point)) > 1.0:
            self.goal = PointGoal(point=point, radius=self.goal_radius, name=f"route@{self._s[j]:.0f}m")
        return self.goal

    def on_route(self, edge_id: str | None) -> bool:
        """Whether the ego's edge (None or a junction-internal edge: undecided) is one of the route's."""
        return edge_id is None or edge_id.startswith(":") or edge_id in self.edge_set

    @property
    def progress_m(self) -> float:
        """How far along the route the ego has got [m]."""
        return float(self._s[self._index])
