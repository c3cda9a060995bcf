"""Random ego routes through a town and the files of one town instance (route file + config).

`random_ego_route` draws shortest lane routes between random edges until one is long enough
[m], crosses enough junctions (a roundabout counts once) and, if asked, a roundabout.
`write_town_instance` writes the ego's route file (vTypes `ego_car` and `car` as in
routes/s2.rou.xml) and a `.sumocfg` whose `<?igp2-traffic ...?>` instruction asks for the
ego-ring traffic (read by `igp2_sumo.sumo.ego_ring_traffic.traffic_settings_for_config`).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from igp2_sumo.map import Lane, RoadMap
from igp2_sumo.sumo.ego_ring_traffic import PI_TARGET, EgoRingParams

__all__ = ["RouteStats", "random_ego_route", "route_lanes", "route_stats", "write_town_instance"]

#: An ego starts and ends on edges at least this long [m] (room to depart and to stop).
MIN_END_EDGE_LENGTH = 40.0
#: Where the ego departs on its first edge [m] (front bumper) and its goal before the end [m].
DEPART_POS = 15.0
GOAL_BEFORE_END = 10.0
GOAL_RADIUS = 3.5


@dataclass(frozen=True)
class RouteStats:
    """Length driven [m], junctions crossed (a roundabout counts once), roundabouts crossed,
    and how often a junction (a ring node counts on its own) is crossed a second time."""

    length: float
    junctions: int
    roundabouts: int
    revisits: int = 0


def _edge_lanes(road_map: RoadMap, edge: str) -> list[Lane]:
    lanes = road_map.edge_lanes(edge)
    if not lanes:
        raise ValueError(f"edge {edge!r} is not a drivable edge of {road_map.source}")
    return lanes


def route_lanes(road_map: RoadMap, edges: list[str]) -> list[Lane] | None:
    """A lane sequence (internal lanes included) driving the edges in order, or None if two
    consecutive edges are not connected."""
    lanes: list[Lane] = []
    for a, b in zip(edges, edges[1:]):
        link = None
        for lane in _edge_lanes(road_map, a):
            for connection in lane.outgoing_connections:
                if connection.to_lane.edge_id == b:
                    link = connection
                    break
            if link is not None:
                break
        if link is None:
            return None
        lanes += [link.from_lane, *link.via]
    lanes.append(_edge_lanes(road_map, edges[-1])[0])
    return lanes


def route_stats(road_map: RoadMap, edges: list[str]) -> RouteStats | None:
    """Length [m] and crossings of an edge route, or None if it is not connected."""
    lanes = route_lanes(road_map, edges)
    if lanes is None:
        return None
    ring_of: dict[str, int] = {}
    for k, ra in enumerate(road_map.roundabouts):
        for junction in ra.junction_ids:
            ring_of[junction] = k
    crossed: list[str] = []
    nodes: list[str] = []
    for lane in lanes:
        if lane.is_internal and lane.junction_id is not None:
            if not nodes or nodes[-1] != lane.junction_id:
                nodes.append(lane.junction_id)
            key = f"roundabout {ring_of[lane.junction_id]}" if lane.junction_id in ring_of else lane.junction_id
            if not crossed or crossed[-1] != key:
                crossed.append(key)
    roundabouts = len({k for k in crossed if k.startswith("roundabout ")})
    return RouteStats(length=float(sum(lane.length for lane in lanes)), junctions=len(crossed),
                      roundabouts=roundabouts, revisits=len(nodes) - len(set(nodes)))


def _edges_of(lanes: list[Lane]) -> list[str]:
    edges: list[str] = []
    for lane in lanes:
        if not lane.is_internal and (not edges or edges[-1] != lane.edge_id):
            edges.append(lane.edge_id)
    return edges


def random_ego_route(road_map: RoadMap, rng, min_length: float = 300.0, min_junctions: int = 3,
                     require_roundabout: bool = False, max_length: float = 1500.0,
                     attempts: int = 500) -> list[str] | None:
    """Edges of a random shortest route between two random edges, at least `min_length` [m]
    long (at most `max_length`), through `min_junctions` junctions (and a roundabout if
    required), never through a junction twice (no laps of a roundabout to turn back); None
    if `attempts` draws found none. `rng`: numpy Generator or seed."""
    rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    ring_edges = {e for ra in road_map.roundabouts for e in ra.edge_ids}
    ends = sorted(e for e in road_map.edge_ids if e not in ring_edges
                  and _edge_lanes(road_map, e)[0].length >= MIN_END_EDGE_LENGTH)
    if len(ends) < 2:
        return None
    for _ in range(attempts):
        start, goal = (ends[int(i)] for i in rng.choice(len(ends), size=2, replace=False))
        lanes = road_map.route(_edge_lanes(road_map, start)[0], _edge_lanes(road_map, goal)[0])
        if lanes is None:
            continue
        edges = _edges_of(lanes)
        stats = route_stats(road_map, edges)
        if stats is None or not min_length <= stats.length <= max_length:
            continue
        if stats.junctions < min_junctions or (require_roundabout and stats.roundabouts == 0):
            continue
        if stats.revisits:
            continue
        return edges
    return None


def _depart_lane(road_map: RoadMap, edges: list[str]) -> int:
    """The rightmost lane of the first edge with a connection to the second edge."""
    lanes = _edge_lanes(road_map, edges[0])
    if len(edges) > 1:
        for lane in lanes:
            if any(c.to_lane.edge_id == edges[1] for c in lane.outgoing_connections):
                return lane.index
    return lanes[0].index


def _goal(road_map: RoadMap, edge: str) -> tuple[float, float]:
    """A point [m] GOAL_BEFORE_END before the end of the edge, midway across its lanes."""
    lanes = _edge_lanes(road_map, edge)
    points = [lane.position(max(0.0, lane.length - GOAL_BEFORE_END)) for lane in (lanes[0], lanes[-1])]
    x, y = (points[0] + points[1]) / 2.0
    return float(x), float(y)


def _relative(path: Path, start: Path) -> str:
    return Path(os.path.relpath(path.resolve(), start.resolve())).as_posix()


def _pi(traffic: EgoRingParams) -> str:
    lo, hi = traffic.speed_range
    return (f'<?{PI_TARGET} mode="{traffic.mode}" count="{traffic.count}" '
            f'observation-radius="{traffic.observation_radius:g}" spawn-radius="{traffic.spawn_radius:g}" '
            f'min-gap="{traffic.min_gap:g}" speed-range="{lo:g},{hi:g}" vtype="{traffic.vtype}"?>')


def write_town_instance(road_map: RoadMap, net_file: Path, route_file: Path, config_file: Path,
                        edges: list[str], traffic: EgoRingParams = EgoRingParams(),
                        depart_speed: float = 5.0, end: float = 300.0, note: str = "") -> None:
    """Write the ego's route file and the instance's `.sumocfg` (step 0.1 s, 0..`end` s,
    ego-ring traffic) for an edge route; paths in the config are relative to it."""
    stats = route_stats(road_map, edges)
    if stats is None:
        raise ValueError(f"route {' '.join(edges)} is not connected in {road_map.source}")
    gx, gy = _goal(road_map, edges[-1])
    first = _edge_lanes(road_map, edges[0])[0]
    depart_pos = min(DEPART_POS, first.length / 2.0)
    speed = min(depart_speed, first.speed_limit)
    summary = (f"{stats.length:.0f} m, {stats.junctions} junctions, {stats.roundabouts} roundabout(s)"
               + (f"; {note}" if note else ""))
    route_file.parent.mkdir(parents=True, exist_ok=True)
    config_file.parent.mkdir(parents=True, exist_ok=True)
    route_file.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f"<!-- Town ego route ({summary}), written by networks/make_town_routes.py.\n"
        "     Other traffic comes from the ego-ring spawner the config asks for. -->\n"
        '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">\n'
        '    <vType id="ego_car" vClass="passenger" length="4.5" width="1.8" sigma="0" speedFactor="1" '
        'speedDev="0" timeToTeleport="-1"/>\n'
        '    <vType id="car" vClass="passenger" length="4.5" width="1.8" sigma="0" speedFactor="1" '
        'speedDev="0"/>\n\n'
        f'    <vehicle id="ego" type="ego_car" depart="0" departPos="{depart_pos:g}" '
        f'departLane="{_depart_lane(road_map, edges)}" departSpeed="{speed:g}">\n'
        f'        <route edges="{" ".join(edges)}"/>\n'
        f'        <param key="igp2.goal" value="{gx:.2f},{gy:.2f},{GOAL_RADIUS:g}"/>\n'
        "    </vehicle>\n"
        "</routes>\n", encoding="utf-8")
    config_file.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f"{_pi(traffic)}\n"
        "<!-- The ego's goal rolls along its route (the farthest route point within its observation\n"
        "     radius); the run succeeds at the route's end and fails on a wrong turn. -->\n"
        '<?igp2-set bridge.rolling_goal="true"?>\n'
        "<!-- Goals of the other vehicles are the road ends visible in the ego's view region, its\n"
        "     observation circle (paper, III-D: goals bounded by the ego vehicle's view region). -->\n"
        f'<?igp2-set recognition.goal_generation.view_radius="{traffic.observation_radius:g}"?>\n'
        '<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">\n'
        "    <input>\n"
        f'        <net-file value="{_relative(net_file, config_file.parent)}"/>\n'
        f'        <route-files value="{_relative(route_file, config_file.parent)}"/>\n'
        "    </input>\n"
        "    <time>\n"
        '        <begin value="0"/>\n'
        f'        <end value="{end:g}"/>\n'
        '        <step-length value="0.1"/>\n'
        "    </time>\n"
        "    <processing>\n"
        "        <!-- SUMO vehicles change lanes continuously over 2 s instead of jumping in one step -->\n"
        '        <lanechange.duration value="2.0"/>\n'
        "    </processing>\n"
        "</configuration>\n", encoding="utf-8")
