"""Values derived from map objects belong to the objects they come from.

Smoothed lane chains, connection speeds, conflict zones, lane bounding circles and reverse
edges are kept on the lane, connection, line or map they derive from, so they go when it goes.
The suite loads many networks in one process: process-wide caches keyed by `id()` kept every
map they had seen alive (through the lanes their values hold), and once one was cleared, the
`id()`s of freed connections were handed to new ones, whose cached speed was then another
network's. Here networks are loaded one after another, each freed before the next.
"""

from __future__ import annotations

import gc
import weakref

import numpy as np

from conftest import scenario_network
from igp2_sumo.map import RoadMap
from igp2_sumo.map.memo import MEMO_LIMIT
from igp2_sumo.planlibrary.give_way import GiveWayParams, conflict_zone
from igp2_sumo.planlibrary.maneuvers import ManeuverParams, _build_connection_speed, connection_speed
from igp2_sumo.planlibrary.paths import LaneSequence, smoothed_chain
from igp2_sumo.recognition.goal_generation import _lane_bounds, reverse_edges


def _networks(netgen) -> list:
    paths = [netgen("grid", 1, 0), netgen("spider", 1, 5), netgen("random", 2, 8, "--turn-lanes", "1"),
             netgen("grid", 2, 1, "--no-turnarounds")]
    paths += [p for p in (scenario_network(name) for name in ("s1", "s3", "s4")) if p.exists()]
    return paths


def _check_own_values(road_map: RoadMap, params: ManeuverParams) -> int:
    """Assert every connection's derived values come from its own lanes; returns how many
    connections were checked."""
    checked = 0
    for lane in road_map.lanes.values():
        connection = lane.connection
        if connection is None or connection.via[0] is not lane:
            continue                      # each connection once, from its first internal lane
        lanes = tuple(connection.via) + (connection.to_lane,)
        chain = smoothed_chain(lanes)
        assert len(chain.lanes) == len(lanes) and all(a is b for a, b in zip(chain.lanes, lanes))
        assert chain.chain_length == LaneSequence(lanes).length
        # the smoothing spline keeps the chain's first and last points
        assert np.allclose(chain.line.points[0], lanes[0].centre.points[0], atol=1e-6)
        assert np.allclose(chain.line.points[-1], lanes[-1].centre.points[-1], atol=1e-6)
        assert smoothed_chain(list(lanes)) is chain
        assert connection_speed(connection, params) == _build_connection_speed(connection, params)
        assert conflict_zone(connection).connection is connection
        pts = lane.centre.points
        x, y, r = _lane_bounds(lane)
        assert np.all(np.hypot(pts[:, 0] - x, pts[:, 1] - y) <= r + 1e-9)
        checked += 1
    reverse = reverse_edges(road_map)
    assert set(reverse) <= set(road_map.edge_ids)
    assert all(set(others) <= set(road_map.edge_ids) for others in reverse.values())
    return checked


def test_values_derived_from_networks_loaded_one_after_another_are_their_own(netgen):
    params = ManeuverParams()
    checked = 0
    for _ in range(2):                    # a second round reuses the first round's freed ids
        for path in _networks(netgen):
            road_map = RoadMap.from_sumo(path)
            checked += _check_own_values(road_map, params)
            del road_map
            gc.collect()                  # lanes and links form cycles: free them now
    assert checked > 100


def test_derived_values_are_kept_per_parameters_and_bounded(netgen):
    road_map = RoadMap.from_sumo(netgen("grid", 1, 0))
    connection = next(lane.connection for lane in road_map.lanes.values() if lane.connection is not None)
    slow, fast = ManeuverParams(max_lateral_acceleration=2.0), ManeuverParams(max_lateral_acceleration=6.0)
    assert connection_speed(connection, slow) == _build_connection_speed(connection, slow)
    assert connection_speed(connection, fast) == _build_connection_speed(connection, fast)
    wide = GiveWayParams(conflict_distance=4.0)
    assert conflict_zone(connection, wide) is conflict_zone(connection, wide)
    assert conflict_zone(connection, wide) is not conflict_zone(connection)
    # keys from continuous inputs cannot pile up: a full memo is emptied
    for k in range(3 * MEMO_LIMIT):
        reverse_edges(road_map, tolerance=1.0 + k * 1e-3)
    assert len(road_map._memo) <= MEMO_LIMIT
    assert reverse_edges(road_map) == reverse_edges(road_map, tolerance=10.0)


def test_a_lane_chain_is_smoothed_once_per_chain_not_per_first_lane(netgen):
    road_map = RoadMap.from_sumo(netgen("grid", 1, 0))
    start = next(lane for lane in road_map.lanes.values() if not lane.is_internal and len(lane.successors) > 1)
    chains = [smoothed_chain((start, link.lane)) for link in start.successors]
    assert len({id(chain) for chain in chains}) == len(chains)
    for link, chain in zip(start.successors, chains):
        assert chain.lanes == (start, link.lane)


def test_a_freed_road_map_takes_its_derived_values_with_it(netgen):
    road_map = RoadMap.from_sumo(netgen("spider", 1, 5))
    assert _check_own_values(road_map, ManeuverParams()) > 0
    lane = next(lane for lane in road_map.lanes.values() if lane.connection is not None)
    connection = lane.connection
    chain = smoothed_chain(tuple(connection.via) + (connection.to_lane,))
    refs = [weakref.ref(obj) for obj in (road_map, lane, connection, chain, conflict_zone(connection))]
    del road_map, lane, connection, chain
    gc.collect()
    assert [ref() for ref in refs] == [None] * len(refs)   # nothing process-wide holds on to them
