"""The planner's road map, read from any SUMO network with sumolib.

`RoadMap.from_sumo(path)` keeps every lane that passenger cars may use (junction-internal
lanes included), links them through SUMO's connections, copies SUMO's right-of-way tables
into each junction, and indexes lane centre lines in a k-d tree so that position-to-lane
queries never scan all lanes. A grid of 4 m cells remembers, per cell that a query reached,
the lanes that may be near it; queries skip lanes whose bounding box is already too far.
"""

from __future__ import annotations

import gzip
import heapq
import itertools
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from igp2_sumo.map.geometry import wrap_angle
from igp2_sumo.map.junction import Junction
from igp2_sumo.map.lane import Connection, Lane, LaneLink, RightOfWay, TurnDirection
from igp2_sumo.map.memo import DerivedValueMemo
from igp2_sumo.map.polyline import Polyline, point_xy

# wrap_angle lives in map.geometry; it stays importable from here for older callers
__all__ = ["DRIVING_CLASS", "GRID_CELL", "GRID_REACH", "INDEX_SPACING", "MapLoadError", "RoadMap",
           "Roundabout", "lane_score", "wrap_angle"]

#: Spacing [m] of the lane sample points in the spatial index.
INDEX_SPACING = 1.0
#: Side [m] of the grid cells that remember which lanes may be near a point in them.
GRID_CELL = 4.0
#: Query radius [m] up to which the grid answers (best_lane_at's default 3 m, lanes_at's goal
#: areas of 3.5 m); larger radii ask the k-d tree.
GRID_REACH = 3.5
#: Vehicle class whose lanes count as drivable.
DRIVING_CLASS = "passenger"


class MapLoadError(Exception):
    """A network file that cannot be read as a SUMO road network (message is one line)."""


@dataclass(frozen=True)
class Roundabout:
    """A roundabout: its junctions, ring edges and the drivable ring lanes."""

    junction_ids: tuple[str, ...]
    edge_ids: tuple[str, ...]
    lanes: tuple[Lane, ...]


def _first(item):
    return item[0]


def _root_tag(path: Path) -> str:
    """Name of the first XML element of a (possibly gzipped) file, for a clear error early."""
    from lxml import etree

    opener = gzip.open if path.suffix == ".gz" else open
    try:
        with opener(path, "rb") as handle:
            for _, element in etree.iterparse(handle, events=("start",)):
                return etree.QName(element).localname
    except (etree.XMLSyntaxError, OSError, EOFError) as exc:
        raise MapLoadError(f"{path}: not a readable XML file ({_one_line(exc)})") from None
    raise MapLoadError(f"{path}: the file is empty")


def _one_line(exc: BaseException) -> str:
    if isinstance(exc, KeyError):   # sumolib reading an element that lacks an attribute
        return f"missing {exc.args[0]!r}" if exc.args else "missing attribute"
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


def lane_score(s: float, d: float, dist: float, lane_heading: float, half_width: float, length: float,
               heading: float | None, max_distance: float) -> float | None:
    """`best_lane_at`'s rank of one lane from a point's (s, d, distance, lane heading) on it (lower
    is better; None: not a candidate). On the lane's strip, then only within its rounded end (the
    point is past the lane's end, usually on the next lane), then merely nearby; plus twice the
    heading difference [rad], lanes pointing the other way excluded."""
    if dist > max_distance:
        return None
    if dist > half_width:
        score = dist + 10.0
    elif 0.0 <= s <= length and abs(d) <= half_width:
        score = dist
    else:
        score = dist + 5.0
    if heading is not None:
        dh = abs(math.remainder(heading - lane_heading, math.tau))
        if dh > math.pi / 2:
            return None
        score += 2.0 * dh
    return score


class RoadMap(DerivedValueMemo):
    """Lanes, connections, junctions and roundabouts of a SUMO network, with spatial queries.

    Not changed once loaded: `cached(key, build)` keeps values derived from the whole map (e.g.
    each edge's reverse edges) with it."""

    def __init__(self, lanes: dict[str, Lane], junctions: dict[str, Junction],
                 roundabouts: list[Roundabout], source: str | None = None,
                 edge_count: int = 0, traffic_light_ids: tuple[str, ...] = ()):
        self.lanes = lanes
        self.junctions = junctions
        self.roundabouts = roundabouts
        self.source = source
        self.edge_count = edge_count
        self.traffic_light_ids = traffic_light_ids
        self._edge_lanes: dict[str, list[Lane]] = {}
        for lane in lanes.values():
            self._edge_lanes.setdefault(lane.edge_id, []).append(lane)
        for group in self._edge_lanes.values():
            group.sort(key=lambda lane: lane.index)
        self._lane_list = list(lanes.values())
        self._build_index()

    # -- loading ----------------------------------------------------------------------------
    @classmethod
    def from_sumo(cls, path: str | os.PathLike) -> "RoadMap":
        """Read a `.net.xml` or `.net.xml.gz`; raises MapLoadError with a one-line message."""
        path = Path(path)
        if not path.exists():
            raise MapLoadError(f"{path}: file not found")
        if path.is_dir():
            raise MapLoadError(f"{path}: is a directory, expected a SUMO .net.xml file")
        if path.stat().st_size == 0:
            raise MapLoadError(f"{path}: the file is empty")
        root = _root_tag(path)
        if root != "net":
            raise MapLoadError(f"{path}: not a SUMO network (root element <{root}>, expected <net>); "
                               f"pass a .net.xml file or a .sumocfg that names one")
        import sumolib  # imported lazily: it is slow to import and only needed here

        try:
            net = sumolib.net.readNet(str(path), withInternal=True, withFoes=True)
        except Exception as exc:  # sumolib raises many types on broken input
            raise MapLoadError(f"{path}: cannot read the network ({_one_line(exc)})") from None
        try:
            return cls._from_sumolib(net, str(path))
        except MapLoadError:
            raise
        except Exception as exc:
            raise MapLoadError(f"{path}: inconsistent network ({_one_line(exc)})") from None

    @classmethod
    def _from_sumolib(cls, net, source: str) -> "RoadMap":
        lanes: dict[str, Lane] = {}
        normal_edges = 0
        for edge in net.getEdges(withInternal=True):
            function = edge.getFunction()
            if function in ("crossing", "walkingarea"):
                continue
            internal = function == "internal"
            drivable = [sl for sl in edge.getLanes() if sl.allows(DRIVING_CLASS)]
            if drivable and not internal:
                normal_edges += 1
            for sl in drivable:
                lane_id = sl.getID()
                lanes[lane_id] = Lane(
                    id=lane_id,
                    edge_id=edge.getID(),
                    index=sl.getIndex(),
                    centre=Polyline(np.asarray(sl.getShape(), dtype=float)[:, :2]),
                    width=float(sl.getWidth()),
                    speed_limit=float(sl.getSpeed()),
                    is_internal=internal,
                    junction_id=None,
                    edge_priority=int(edge.getPriority() or 0) if not internal else 0,
                    sumo_length=float(sl.getLength()),
                )
        if not lanes:
            raise MapLoadError(f"{source}: the network has no lanes that passenger cars may use")

        # Same-direction neighbours: adjacent indices of the same edge, both drivable.
        by_edge: dict[str, dict[int, Lane]] = {}
        for lane in lanes.values():
            by_edge.setdefault(lane.edge_id, {})[lane.index] = lane
        for group in by_edge.values():
            for index, lane in group.items():
                lane.left = group.get(index + 1)
                lane.right = group.get(index - 1)

        junctions: dict[str, Junction] = {}
        for node in net.getNodes():
            shape = node.getShape() or []
            junctions[node.getID()] = Junction(
                id=node.getID(), type=node.getType(),
                position=np.asarray(node.getCoord(), dtype=float),
                shape=np.asarray(shape, dtype=float).reshape(-1, 2))

        # Connections from normal lanes, followed through their internal lanes.
        for node in net.getNodes():
            junction = junctions[node.getID()]
            link_index = 0
            indexed: dict[int, Connection] = {}
            for inc_lane_id in node._incLanes or []:
                try:
                    slane = net.getLane(inc_lane_id)
                except Exception:
                    continue
                from_function = slane.getEdge().getFunction()
                for sc in slane.getOutgoing():
                    # SUMO's link numbering: everything but links into walking areas, and
                    # from walking areas only those onto crossings (pedestrian links, not drivable).
                    to_function = sc.getToLane().getEdge().getFunction()
                    if to_function == "walkingarea" or (from_function == "walkingarea"
                                                        and to_function != "crossing"):
                        continue
                    index = link_index
                    link_index += 1
                    connection = cls._make_connection(sc, lanes, net, junction, index)
                    if connection is not None:
                        indexed[index] = connection
            junction.connections = [indexed.get(i) for i in range(link_index)]
            foes = getattr(node, "_foes", {}) or {}
            response = getattr(node, "_prohibits", {}) or {}
            junction.set_tables(foes, response)
            tls = node.getTLSID() if node.getType().startswith("traffic_light") else None
            junction.tls_id = tls

        # Internal lanes that no drivable connection passes through (in OSM networks, e.g.
        # a cycle path's turn whose lane permits all classes) are unreachable by car: drop them.
        for lane_id in [k for k, lane in lanes.items() if lane.is_internal and lane.connection is None]:
            del lanes[lane_id]
        for lane in lanes.values():
            if lane.is_internal and lane.junction_id in junctions:
                junctions[lane.junction_id].internal_lanes.append(lane)

        roundabouts = []
        ring_edges: set[str] = set()
        for ra in net.getRoundabouts():
            edges = tuple(ra.getEdges() or ())
            ring_edges.update(edges)
            ring_lanes = tuple(lane for lane in lanes.values() if lane.edge_id in edges)
            roundabouts.append(Roundabout(tuple(ra.getNodes()), edges, ring_lanes))
        for lane in lanes.values():
            if lane.edge_id in ring_edges:
                lane.in_roundabout = True
            elif lane.is_internal and lane.connection is not None:
                c = lane.connection
                lane.in_roundabout = c.from_lane.edge_id in ring_edges and c.to_lane.edge_id in ring_edges

        tls_ids = tuple(sorted(t.getID() for t in net.getTrafficLights()))
        return cls(lanes, junctions, roundabouts, source=source, edge_count=normal_edges,
                   traffic_light_ids=tls_ids)

    @staticmethod
    def _make_connection(sc, lanes: dict[str, Lane], net, junction: Junction, index: int) -> Connection | None:
        from_lane = lanes.get(sc.getFromLane().getID())
        to_lane = lanes.get(sc.getToLane().getID())
        if from_lane is None or to_lane is None:
            return None
        via: list[Lane] = []
        via_id = sc.getViaLaneID() or ""
        while via_id and via_id in lanes and len(via) < 16:
            via.append(lanes[via_id])
            next_via = ""
            for ic in net.getLane(via_id).getOutgoing():
                if ic.getToLane().getID() == to_lane.id:
                    next_via = ic.getViaLaneID() or ""
                    break
            via_id = next_via
        tls = sc.getTLSID() or None
        connection = Connection(
            from_lane=from_lane, to_lane=to_lane, via=tuple(via),
            direction=TurnDirection.from_sumo(sc.getDirection()),
            state=RightOfWay.from_sumo(sc.getState()),
            junction=junction, link_index=index, tls_id=tls,
            tl_link_index=sc.getTLLinkIndex() if tls else -1)
        chain = [from_lane, *via, to_lane]
        for a, b in zip(chain[:-1], chain[1:]):
            a.successors.append(LaneLink(b, connection))
            b.predecessors.append(LaneLink(a, connection))
        for internal in via:
            internal.connection = connection
            internal.junction_id = junction.id
        return connection

    # -- lookup -----------------------------------------------------------------------------
    def lane(self, lane_id: str) -> Lane:
        try:
            return self.lanes[lane_id]
        except KeyError:
            raise KeyError(f"lane {lane_id!r} is not a drivable lane of {self.source}") from None

    def junction(self, junction_id: str) -> Junction:
        try:
            return self.junctions[junction_id]
        except KeyError:
            raise KeyError(f"junction {junction_id!r} is not in {self.source}") from None

    def edge_lanes(self, edge_id: str) -> list[Lane]:
        """Drivable lanes of an edge, rightmost first."""
        return list(self._edge_lanes.get(edge_id, []))

    @property
    def edge_ids(self) -> list[str]:
        return [e for e in self._edge_lanes if not e.startswith(":")]

    # -- spatial index ----------------------------------------------------------------------
    def _build_index(self) -> None:
        # Sample every segment of every lane at most INDEX_SPACING apart (its start point
        # included), plus each lane's end point; all lanes at once.
        lines = [lane.centre for lane in self._lane_list]
        seg_start = np.concatenate([line._seg_start for line in lines])
        seg_vec = np.concatenate([line._seg_vec for line in lines])
        seg_len = np.concatenate([line._seg_len for line in lines])
        seg_owner = np.repeat(np.arange(len(lines), dtype=np.int32), [len(line) - 1 for line in lines])
        per_segment = np.maximum(1, np.ceil(seg_len / INDEX_SPACING)).astype(int)
        segment = np.repeat(np.arange(len(seg_start)), per_segment)
        first = np.repeat(np.cumsum(per_segment) - per_segment, per_segment)
        fraction = (np.arange(len(segment)) - first) / per_segment[segment]
        along = seg_start[segment] + fraction[:, None] * seg_vec[segment]
        ends = np.array([line.points[-1] for line in lines])
        self._index_points = np.vstack([along, ends])
        self._index_owner = np.concatenate([seg_owner[segment], np.arange(len(lines), dtype=np.int32)])
        self._tree = cKDTree(self._index_points)
        self._max_half_width = max(lane.width for lane in self._lane_list) / 2.0
        lo = self._index_points.min(axis=0)
        hi = self._index_points.max(axis=0)
        self.bounding_box = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

        # The bounding boxes of the lanes' points, all lanes at once; the per-lane entries that
        # the queries read are made when a grid cell first needs them (`_entry`).
        starts = np.concatenate([[0], np.cumsum([len(line) for line in lines])[:-1]])
        points = np.concatenate([line.points for line in lines])
        self._boxes = np.hstack([np.minimum.reduceat(points, starts), np.maximum.reduceat(points, starts)])
        self._entries: list[tuple | None] = [None] * len(lines)
        # Lanes that may lie within `_grid_reach` of some point of a grid cell, per cell, filled
        # in as queries reach the cells; queries with a larger radius ask the k-d tree.
        self._grid_reach = max(GRID_REACH, self._max_half_width)
        self._grid: dict[tuple[int, int], tuple] = {}

    def _candidates(self, xy, radius: float) -> list[Lane]:
        hits = self._tree.query_ball_point(np.asarray(xy, dtype=float), r=radius + INDEX_SPACING / 2 + 1e-6)
        return [self._lane_list[i] for i in sorted(set(self._index_owner[hits].tolist()))]

    def _near(self, x: float, y: float, radius: float) -> tuple | list:
        """Entries (see `_build_index`) of every lane whose centre line may come within `radius`
        [m] of (x, y), and possibly a few more, in lane order."""
        if not (math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"the point must be finite, got ({x}, {y})")
        if radius > self._grid_reach:
            hits = self._tree.query_ball_point((x, y), r=radius + INDEX_SPACING / 2 + 1e-6)
            return [self._entries[i] or self._entry(i) for i in sorted(set(self._index_owner[hits].tolist()))]
        key = (int(x // GRID_CELL), int(y // GRID_CELL))
        entries = self._grid.get(key)
        if entries is None:
            entries = self._grid[key] = self._cell_entries(*key)
        return entries

    def _entry(self, i: int) -> tuple:
        """What the queries read of lane i: (i, lane, centre line, half width, length, and the
        bounding box of the centre line's points: min x, min y, max x, max y)."""
        lane = self._lane_list[i]
        box = tuple(self._boxes[i].tolist())
        if lane.centre._box is None:
            lane.centre._box = box
        entry = self._entries[i] = (i, lane, lane.centre, lane.width / 2, lane.length, *box)
        return entry

    def _cell_entries(self, ix: int, iy: int) -> tuple:
        """The lanes with a sample point near enough to the cell that they may pass within
        `_grid_reach` of a point in it, less those whose bounding box is farther than that from
        the cell (1 mm of slack for rounding)."""
        x0, y0 = ix * GRID_CELL, iy * GRID_CELL
        x1, y1 = x0 + GRID_CELL, y0 + GRID_CELL
        reach = self._grid_reach + 1e-3
        radius = reach + GRID_CELL * math.sqrt(0.5) + INDEX_SPACING / 2
        hits = self._tree.query_ball_point((x0 + GRID_CELL / 2, y0 + GRID_CELL / 2), r=radius)
        entries = []
        for i in sorted(set(self._index_owner[hits].tolist())):
            entry = self._entries[i] or self._entry(i)
            dx = max(entry[5] - x1, x0 - entry[7], 0.0)
            dy = max(entry[6] - y1, y0 - entry[8], 0.0)
            if dx * dx + dy * dy <= reach * reach:
                entries.append(entry)
        return tuple(entries)

    def lanes_at(self, xy, heading: float | None = None, max_distance: float | None = None,
                 heading_tolerance: float = math.pi / 2) -> list[Lane]:
        """Lanes at a point, nearest first.

        With `max_distance` None, lanes whose surface contains the point; otherwise lanes whose
        centre line is within `max_distance` [m]. With a heading [rad], only lanes whose
        direction there is within `heading_tolerance` [rad].
        """
        x, y = point_xy(xy)
        radius = self._max_half_width if max_distance is None else max_distance
        found = []
        for _, lane, centre, half_width, _, bx0, by0, bx1, by1 in self._near(x, y, radius):
            limit = half_width if max_distance is None else max_distance
            # The distance to the box of the line's points is a lower bound of the distance.
            dx = bx0 - x if x < bx0 else (x - bx1 if x > bx1 else 0.0)
            dy = by0 - y if y < by0 else (y - by1 if y > by1 else 0.0)
            if dx * dx + dy * dy > (limit + 1e-6) ** 2:
                continue
            _, _, dist, lane_heading = centre.locate_xy(x, y)
            if dist > limit + 1e-9:
                continue
            if heading is not None and abs(math.remainder(heading - lane_heading, math.tau)) > heading_tolerance:
                continue
            found.append((dist, lane))
        found.sort(key=lambda item: item[0])
        return [lane for _, lane in found]

    def best_lane_at(self, xy, heading: float | None = None, max_distance: float = 3.0) -> Lane | None:
        """The lane a vehicle at `xy` heading `heading` [rad] is most likely on, or None."""
        x, y = point_xy(xy)
        # Lanes nearest to their bounding box first; a lane whose box is farther than the best
        # score so far cannot score better (score >= distance >= box distance). Equal scores go
        # to the lane first in lane order, as when every lane was scored in that order.
        near = []
        reach2 = (max_distance + 1e-6) ** 2
        for entry in self._near(x, y, max_distance):
            _, _, _, _, _, bx0, by0, bx1, by1 = entry
            dx = bx0 - x if x < bx0 else (x - bx1 if x > bx1 else 0.0)
            dy = by0 - y if y < by0 else (y - by1 if y > by1 else 0.0)
            box2 = dx * dx + dy * dy
            if box2 <= reach2:
                near.append((box2, entry))
        if len(near) > 1:
            near.sort(key=_first)
        best, best_score, best_order = None, math.inf, -1
        for box2, (order, lane, centre, half_width, length, *_) in near:
            if box2 > (best_score + 1e-6) ** 2:
                break
            score = lane_score(*centre.locate_xy(x, y), half_width, length, heading, max_distance)
            if score is None:
                continue
            if score < best_score or (score == best_score and order < best_order):
                best, best_score, best_order = lane, score, order
        return best

    def on_road(self, xy, margin: float = 0.0) -> bool:
        """Whether a point [m] lies on the surface of some drivable lane (plus margin [m])."""
        x, y = point_xy(xy)
        point = np.array((x, y))
        for _, lane, centre, half_width, _, bx0, by0, bx1, by1 in self._near(x, y, self._max_half_width + margin):
            dx = bx0 - x if x < bx0 else (x - bx1 if x > bx1 else 0.0)
            dy = by0 - y if y < by0 else (y - by1 if y > by1 else 0.0)
            if dx * dx + dy * dy > (half_width + margin + 1e-6) ** 2:
                continue
            if float(centre.distance(point)) <= lane.width / 2 + margin:
                return True
        return False

    # -- routing ----------------------------------------------------------------------------
    def route(self, from_lane: Lane | str, to_lane: Lane | str,
              lane_change_cost: float = 10.0) -> list[Lane] | None:
        """Shortest lane sequence [from .. to] through the lane graph (lane changes allowed), or None.

        Cost is the length driven [m]; a lane change costs `lane_change_cost` [m] extra.
        """
        start = self.lane(from_lane) if isinstance(from_lane, str) else from_lane
        goal = self.lane(to_lane) if isinstance(to_lane, str) else to_lane
        counter = itertools.count()
        best = {start.id: 0.0}
        parent: dict[str, Lane | None] = {start.id: None}
        heap = [(0.0, next(counter), start)]
        while heap:
            cost, _, lane = heapq.heappop(heap)
            if lane is goal:
                path = [lane]
                while parent[path[-1].id] is not None:
                    path.append(parent[path[-1].id])
                return path[::-1]
            if cost > best.get(lane.id, math.inf):
                continue
            steps = [(link.lane, lane.length) for link in lane.successors]
            if not lane.is_internal:
                steps += [(n, lane_change_cost) for n in (lane.left, lane.right) if n is not None]
            for nxt, step in steps:
                new_cost = cost + step
                if new_cost < best.get(nxt.id, math.inf):
                    best[nxt.id] = new_cost
                    parent[nxt.id] = lane
                    heapq.heappush(heap, (new_cost, next(counter), nxt))
        return None

    # -- summaries --------------------------------------------------------------------------
    def connected_components(self) -> int:
        """Number of weakly connected pieces of the lane graph (links and lane changes)."""
        parent = {lane_id: lane_id for lane_id in self.lanes}

        def find(x):
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        for lane in self._lane_list:
            for other in [link.lane for link in lane.successors] + [lane.left, lane.right]:
                if other is not None:
                    a, b = find(lane.id), find(other.id)
                    if a != b:
                        parent[a] = b
        return len({find(x) for x in parent})

    def dead_end_lanes(self) -> list[Lane]:
        """Normal lanes that lead nowhere (allowed; vehicles there can only stop)."""
        return [lane for lane in self._lane_list if not lane.is_internal and not lane.successors]

    def summary(self) -> dict:
        """Counts that `igp2-sumo check` prints."""
        by_type: dict[str, int] = {}
        for junction in self.junctions.values():
            if junction.type == "internal":
                continue
            by_type[junction.type] = by_type.get(junction.type, 0) + 1
        internal = sum(1 for lane in self._lane_list if lane.is_internal)
        return {
            "edges": self.edge_count,
            "drivable_lanes": len(self._lane_list) - internal,
            "internal_lanes": internal,
            "junctions": dict(sorted(by_type.items())),
            "traffic_lights": len(self.traffic_light_ids),
            "roundabouts": len(self.roundabouts),
            "connected_components": self.connected_components(),
            "dead_end_lanes": len(self.dead_end_lanes()),
            "bounding_box": self.bounding_box,
        }
