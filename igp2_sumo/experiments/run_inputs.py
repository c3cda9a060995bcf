"""Checks of a run's inputs before SUMO starts, each failing with one line naming what to fix.

SUMO itself only finds a broken route when it inserts the vehicle, and an ego that departs
after the end of the run is never inserted: both would end a started run as outcome "error"
instead of being reported as bad input (exit 2).
"""

from __future__ import annotations

import math

from igp2_sumo.map import RoadMap


def non_negative_integer(value, what: str) -> str | None:
    """Why `value` is not a valid seed or instance number (an int >= 0), or None when it is."""
    if isinstance(value, bool) or not isinstance(value, int):
        return f"{what} must be an integer >= 0, got {value!r}"
    if value < 0:
        return f"{what} must be >= 0, got {value}"
    return None


def _connected(road_map: RoadMap, from_edge: str, to_edge: str) -> bool:
    return any(c.to_lane.edge_id == to_edge for lane in road_map.edge_lanes(from_edge)
               for c in lane.outgoing_connections)


def routed_by_sumo(trees) -> set[str]:
    """Ids of the vehicles, trips and flows given as from/via/to, which SUMO routes itself."""
    found = set()
    for _, tree in trees:
        for element in tree.getroot():
            if isinstance(element.tag, str) and element.get("id") and element.find("route") is None \
                    and element.get("route") is None and (element.get("from") or element.get("to")):
                found.add(element.get("id"))
    return found


def route_gap(road_map: RoadMap, scenario, trees) -> str | None:
    """One line naming the first vehicle whose route has two consecutive edges without a
    connection between them in the network, or None. Edges the map does not hold (not drivable
    by cars) are left for SUMO to judge."""
    skip = routed_by_sumo(trees)
    known = set(road_map.edge_ids)
    for spec in scenario.vehicles.values():
        if spec.vehicle_id in skip:
            continue
        edges = spec.route_edges
        for a, b in zip(edges, edges[1:]):
            if a in known and b in known and not _connected(road_map, a, b):
                who = "the ego" if spec.vehicle_id == scenario.ego_id else spec.tag
                return (f"{spec.source}: {who} {spec.vehicle_id!r}: its route goes from edge {a!r} to {b!r}, "
                        f"which {road_map.source} does not connect; fix the route's edges (SUMO's duarouter "
                        f"can complete a route)")
    return None


def late_departure(scenario, end_of_run: float, limit_source: str) -> str | None:
    """One line when the ego departs at or after the end of the run [s], else None."""
    ego = scenario.ego
    try:
        depart = float(ego.depart)
    except (TypeError, ValueError):
        return None   # 'triggered', 'now', ...: SUMO decides
    if math.isfinite(depart) and depart >= end_of_run - 1e-9:
        return (f"{ego.source}: the ego {ego.vehicle_id!r} departs at t={depart:g} s, but the run ends at "
                f"t={end_of_run:g} s ({limit_source}); make it depart earlier or give a later --max-time")
    return None
