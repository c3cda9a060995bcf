"""Invariants of the road map that the planner relies on, checked on many kinds of network.

Each property runs on netgenerate networks (grid, spider, random; 1..4 lanes), on OSM
networks shipped with SUMO and on the scenario networks networks/s1..s4.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import pytest
import sumolib
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import OSM_NETWORKS, osm_network_paths, scenario_network
from igp2_sumo.map import RoadMap, TurnDirection, wrap_angle
from igp2_sumo.map.road_map import lane_score

# (kind, lanes, seed, extra netgenerate options, pedestrians)
NETGEN_SPECS = {
    "grid-1": ("grid", 1, 0, (), False),
    "grid-2-noturn": ("grid", 2, 1, ("--no-turnarounds",), False),
    "grid-3-tls": ("grid", 3, 2, ("--tls.guess",), False),
    "grid-4": ("grid", 4, 3, (), False),
    "grid-2-pedestrians": ("grid", 2, 4, (), True),
    "spider-1": ("spider", 1, 5, (), False),
    "spider-3": ("spider", 3, 6, ("--no-turnarounds",), False),
    "random-1": ("random", 1, 7, (), False),
    "random-2-turnlanes": ("random", 2, 8, ("--turn-lanes", "1"), False),
    "random-4-noturn": ("random", 4, 9, ("--no-turnarounds",), False),
}
OSM_IDS = {f"osm-{rel.split('/')[-2]}": rel for rel in OSM_NETWORKS}
SCENARIOS = ("s1", "s2", "s3", "s4")
NETWORK_IDS = [*NETGEN_SPECS, *OSM_IDS, *SCENARIOS]

#: Headings closer than this [rad] count as the same driving direction.
HEADING_MATCH = math.pi / 4


@pytest.fixture(scope="module", params=NETWORK_IDS)
def network(request, netgen, load_map):
    """(path, RoadMap) for each network under test."""
    name = request.param
    if name in NETGEN_SPECS:
        kind, lanes, seed, extra, pedestrians = NETGEN_SPECS[name]
        path = netgen(kind, lanes, seed, *extra, pedestrians=pedestrians)
    elif name in OSM_IDS:
        paths = [p for p in osm_network_paths() if p.as_posix().endswith(OSM_IDS[name])]
        if not paths:
            pytest.skip(f"{OSM_IDS[name]} is not shipped with this SUMO installation")
        path = paths[0]
    else:
        path = scenario_network(name)
        if not path.exists():
            pytest.skip(f"{path} not built yet (python networks/build_networks.py)")
    return path, load_map(path)


_SUMOLIB_NETS: dict = {}


def sumolib_net(path):
    """sumolib's own reading of the network (with internal lanes and foe tables), cached."""
    if path not in _SUMOLIB_NETS:
        _SUMOLIB_NETS[path] = sumolib.net.readNet(str(path), withInternal=True, withFoes=True)
    return _SUMOLIB_NETS[path]


class SegmentScan:
    """Brute-force distances [m] from a point to every lane, without any spatial index."""

    def __init__(self, road_map: RoadMap):
        self.lanes = list(road_map.lanes.values())
        starts, vecs, owner = [], [], []
        for i, lane in enumerate(self.lanes):
            pts = lane.midline
            starts.append(pts[:-1])
            vecs.append(np.diff(pts, axis=0))
            owner.append(np.full(len(pts) - 1, i))
        self.start = np.vstack(starts)
        self.vec = np.vstack(vecs)
        self.len2 = np.maximum(np.sum(self.vec ** 2, axis=1), 1e-18)
        owner = np.concatenate(owner)
        self.first = np.flatnonzero(np.r_[True, owner[1:] != owner[:-1]])

    def distances(self, xy) -> np.ndarray:
        rel = np.asarray(xy, dtype=float) - self.start
        t = np.clip(np.sum(rel * self.vec, axis=1) / self.len2, 0.0, 1.0)
        gap = np.hypot(*(rel - t[:, None] * self.vec).T)
        return np.minimum.reduceat(gap, self.first)


def sumolib_forbids(node, prohibitor, prohibited) -> bool:
    """sumolib's Node.forbids; junctions without a request table (unregulated) forbid nothing."""
    index = node.getLinkIndex(prohibited)
    if index not in getattr(node, "_prohibits", {}):
        return False
    return node.forbids(prohibitor, prohibited)


def heading_difference(lane, xy, heading) -> float:
    """|heading - lane direction| [rad] at the point's projection onto the lane."""
    return abs(wrap_angle(heading - lane.centre.locate(xy)[3]))


# -- topology -------------------------------------------------------------------------------
def test_every_successor_starts_where_its_predecessor_ends(network):
    _, road_map = network
    gaps, unmirrored, links = [], [], 0
    for lane in road_map.lanes.values():
        for link in lane.successors:
            links += 1
            gap = float(np.linalg.norm(lane.midline[-1] - link.lane.midline[0]))
            if gap > 0.5:
                gaps.append((lane.id, link.lane.id, round(gap, 2)))
            if not any(back.lane is lane and back.connection is link.connection
                       for back in link.lane.predecessors):
                unmirrored.append((lane.id, link.lane.id))
    assert links > 0
    assert not gaps, f"{len(gaps)} of {links} links jump more than 0.5 m: {gaps[:5]}"
    assert not unmirrored, f"successors missing from predecessors: {unmirrored[:5]}"
    n_pred = sum(len(lane.predecessors) for lane in road_map.lanes.values())
    assert n_pred == links


def test_left_and_right_neighbours_are_mutual(network):
    _, road_map = network
    pairs = 0
    for lane in road_map.lanes.values():
        if lane.left is not None:
            pairs += 1
            assert lane.left.right is lane, (lane.id, lane.left.id)
            assert (lane.left.edge_id, lane.left.index) == (lane.edge_id, lane.index + 1)
        if lane.right is not None:
            assert lane.right.left is lane, (lane.id, lane.right.id)
            assert (lane.right.edge_id, lane.right.index) == (lane.edge_id, lane.index - 1)
    multi_lane = any(len(road_map.edge_lanes(e)) > 1 for e in road_map.edge_ids)
    assert (pairs > 0) == multi_lane


def test_internal_lanes_belong_to_a_drivable_connection(network):
    """A junction-internal lane the planner can stand on must lead somewhere drivable."""
    _, road_map = network
    orphans = [lane.id for lane in road_map.lanes.values()
               if lane.is_internal and (lane.connection is None or not lane.successors)]
    assert not orphans, orphans[:10]


# -- Frenet frame ---------------------------------------------------------------------------
def test_frenet_round_trip_on_every_lane(network):
    _, road_map = network
    rng = np.random.default_rng(11)
    worst = (0.0, None)
    for lane in road_map.lanes.values():
        s = rng.uniform(0.0, lane.length, 6)
        d = rng.uniform(-0.499, 0.499, 6) * lane.width
        p = lane.position(s, d)
        s2, d2 = lane.local_coordinates(p)
        err = float(np.max(np.linalg.norm(lane.position(s2, d2) - p, axis=1)))
        if err > worst[0]:
            worst = (err, lane.id)
    assert worst[0] <= 1e-6, f"round trip off by {worst[0]:.3g} m on {worst[1]}"


def _points_near_lanes(road_map: RoadMap, with_lane: bool = False):
    """Hypothesis strategy: a point [m] anywhere around a lane (beside it, past its ends),
    or (lane, point) with `with_lane`."""
    lanes = list(road_map.lanes.values())

    def point(i, fs, fd):
        xy = lanes[i].position(fs * lanes[i].length, fd * lanes[i].width)
        return (lanes[i], xy) if with_lane else xy

    return st.builds(point, st.integers(0, len(lanes) - 1), st.floats(-0.2, 1.2), st.floats(-1.5, 1.5))


def test_locate_agrees_with_project_distance_and_heading(network):
    """The one-pass query the spatial lookups use gives what the separate methods give."""
    _, road_map = network

    @settings(max_examples=80)
    @given(data=_points_near_lanes(road_map, with_lane=True))
    def check(data):
        lane, xy = data
        s, d, dist, heading = lane.centre.locate(xy)
        s_ref, d_ref, _ = lane.centre.project(xy)
        assert s == pytest.approx(float(s_ref), abs=1e-9)
        assert d == pytest.approx(float(d_ref), abs=1e-9)
        assert dist == pytest.approx(lane.distance(xy), abs=1e-9)
        assert heading == lane.heading_at(min(max(float(s_ref), 0.0), lane.length))

    check()


# -- position to lane -----------------------------------------------------------------------
def test_best_lane_at_finds_the_lane_a_point_lies_on(network):
    """The exact lane, or where lanes overlap another lane under the point going the same way."""
    _, road_map = network
    rng = np.random.default_rng(12)
    samples = {"normal": 0, "internal": 0}
    ambiguous = {"normal": 0, "internal": 0}
    folded = 0
    for lane in road_map.lanes.values():
        kind = "internal" if lane.is_internal else "normal"
        margin = 0.0 if lane.is_internal else min(2.0, lane.length / 4)
        for s in rng.uniform(margin, lane.length - margin, 3):
            d = rng.uniform(-0.45, 0.45) * lane.width
            xy = lane.position(s, d)
            heading = lane.heading_at(s)
            samples[kind] += 1
            if heading_difference(lane, xy, heading) >= HEADING_MATCH:
                # Inside a turn tighter than |d| (U-turns) the lane folds over itself: the
                # point's nearest lane point is elsewhere on the lane, with another heading.
                folded += 1
                continue
            found = road_map.best_lane_at(xy, heading)
            if found is lane:
                continue
            assert found is not None, f"nothing found on {lane.id} at s={s:.2f} d={d:.2f}"
            on_surface = found.distance(xy) <= found.width / 2
            assert on_surface and heading_difference(found, xy, heading) <= math.pi / 2, \
                f"{found.id} returned for a point on {lane.id} (s={s:.2f}, d={d:.2f})"
            ambiguous[kind] += 1
    assert folded <= 0.05 * sum(samples.values()), (folded, samples)
    assert ambiguous["normal"] <= 0.01 * samples["normal"] + 1, (ambiguous, samples)
    assert ambiguous["internal"] <= 0.2 * samples["internal"] + 1, (ambiguous, samples)


def test_best_lane_at_prefers_a_lane_the_point_is_on(network):
    """Near lane ends: never a lane whose rounded end merely covers the point, when the point
    lies on the strip of a lane going the same way (e.g. the next lane)."""
    _, road_map = network
    rng = np.random.default_rng(15)
    checked = 0
    for lane in road_map.lanes.values():
        for s in rng.uniform(0.0, lane.length, 2):
            xy = lane.position(s, rng.uniform(-0.5, 0.5) * lane.width)
            heading = lane.heading_at(s) + rng.normal(0.0, 0.1)
            found = road_map.best_lane_at(xy, heading)
            if found is not None and found.contains(xy):
                checked += 1
                continue
            on_strip = [c.id for c in road_map.lanes_at(xy)
                        if c.contains(xy) and heading_difference(c, xy, heading) < HEADING_MATCH]
            assert not on_strip, f"{found} returned at {xy} although {on_strip} contain it"
    assert checked > len(road_map.lanes)


_SCANS: dict = {}




def test_lanes_at_agrees_with_a_brute_force_scan(network):
    path, road_map = network
    scan = _SCANS.setdefault(path, SegmentScan(road_map))
    x0, y0, x1, y1 = road_map.bounding_box
    anywhere = st.tuples(st.floats(x0 - 5, x1 + 5), st.floats(y0 - 5, y1 + 5)).map(np.array)
    checked = {"hits": 0}

    @settings(max_examples=60)
    @given(xy=st.one_of(_points_near_lanes(road_map), anywhere),
           heading=st.one_of(st.none(), st.floats(-math.pi, math.pi)),
           max_distance=st.one_of(st.none(), st.floats(0.1, 8.0)))
    def check(xy, heading, max_distance):
        dist = scan.distances(xy)
        limit = (np.array([lane.width / 2 for lane in scan.lanes]) if max_distance is None
                 else np.full(len(scan.lanes), max_distance))
        borderline = {scan.lanes[i].id for i in np.flatnonzero(np.abs(dist - limit) < 1e-7)}
        expected = {scan.lanes[i].id for i in np.flatnonzero(dist <= limit)}
        if heading is not None:
            expected = {lane_id for lane_id in expected
                        if heading_difference(road_map.lane(lane_id), xy, heading) <= math.pi / 2}
        found = road_map.lanes_at(xy, heading=heading, max_distance=max_distance)
        assert set(lane.id for lane in found) ^ expected <= borderline
        order = [lane.distance(xy) for lane in found]
        assert all(b >= a - 1e-9 for a, b in zip(order, order[1:])), "not nearest first"
        checked["hits"] += len(found)

    check()
    assert checked["hits"] > 0


def scan_best_lane(road_map: RoadMap, xy, heading, max_distance: float = 3.0):
    """best_lane_at's ranking over every lane in lane order, first lowest score wins."""
    best, best_score = None, math.inf
    for lane in road_map.lanes.values():
        score = lane_score(*lane.centre.locate(xy), lane.width / 2, lane.length, heading, max_distance)
        if score is not None and score < best_score:
            best, best_score = lane, score
    return best


def scan_lanes_at(road_map: RoadMap, xy, heading, max_distance, tolerance=math.pi / 2):
    """lanes_at's filter over every lane in lane order, then a stable sort by distance."""
    found = []
    for lane in road_map.lanes.values():
        _, _, dist, lane_heading = lane.centre.locate(xy)
        limit = lane.width / 2 if max_distance is None else max_distance
        if dist > limit + 1e-9:
            continue
        if heading is not None and abs(math.remainder(heading - lane_heading, math.tau)) > tolerance:
            continue
        found.append((dist, lane))
    found.sort(key=lambda item: item[0])
    return [lane for _, lane in found]


def test_queries_pick_what_a_scan_of_every_lane_picks(network):
    """The grid cells and the bounding-box skips only save work: best_lane_at returns the very
    lane, lanes_at the very list and on_road the answer of a scan over all lanes, also for
    points on cell borders, far off the map and radii beyond the grid's reach."""
    path, road_map = network
    scan = _SCANS.setdefault(path, SegmentScan(road_map))
    half_widths = np.array([lane.width / 2 for lane in scan.lanes])
    x0, y0, x1, y1 = road_map.bounding_box
    anywhere = st.tuples(st.floats(x0 - 10, x1 + 10), st.floats(y0 - 10, y1 + 10))
    on_cell_border = st.tuples(st.integers(int(x0 // 4) - 1, int(x1 // 4) + 1),
                               st.integers(int(y0 // 4) - 1, int(y1 // 4) + 1),
                               st.floats(0.0, 4.0)).map(lambda c: (4.0 * c[0], 4.0 * c[1] + c[2]))
    checked = {"best": 0, "at": 0}

    @settings(max_examples=100)
    @given(xy=st.one_of(_points_near_lanes(road_map), _points_near_lanes(road_map), anywhere,
                        on_cell_border),
           heading=st.one_of(st.none(), st.floats(-4.0, 4.0)),
           max_distance=st.one_of(st.none(), st.floats(0.1, 3.0), st.floats(3.0, 9.0)),
           margin=st.floats(-0.5, 3.0))
    def check(xy, heading, max_distance, margin):
        reach = 3.0 if max_distance is None else max_distance
        best = road_map.best_lane_at(xy, heading, reach)
        assert best is scan_best_lane(road_map, xy, heading, reach)
        found = road_map.lanes_at(xy, heading=heading, max_distance=max_distance)
        assert found == scan_lanes_at(road_map, xy, heading, max_distance)
        gap = scan.distances(xy) - (half_widths + margin)     # exact distances near 0 only
        on_road = bool((gap < -1e-6).any()) or any(
            scan.lanes[i].distance(np.asarray(xy)) <= scan.lanes[i].width / 2 + margin
            for i in np.flatnonzero(np.abs(gap) <= 1e-6))
        assert road_map.on_road(xy, margin) == on_road
        checked["best"] += best is not None
        checked["at"] += len(found)

    check()
    assert checked["best"] > 0 and checked["at"] > 0


# -- routing --------------------------------------------------------------------------------
def reachable_from(start) -> set[str]:
    """Lane ids reachable by following successors and lane changes on normal lanes."""
    seen, queue = {start.id}, deque([start])
    while queue:
        lane = queue.popleft()
        steps = [link.lane for link in lane.successors]
        if not lane.is_internal:
            steps += [n for n in (lane.left, lane.right) if n is not None]
        for nxt in steps:
            if nxt.id not in seen:
                seen.add(nxt.id)
                queue.append(nxt)
    return seen


def assert_connected_route(route, start, goal):
    assert route[0] is start and route[-1] is goal
    for a, b in zip(route[:-1], route[1:]):
        assert b in a.next_lanes or b is a.left or b is a.right, f"{a.id} -> {b.id} is not a step"


def test_route_is_connected_and_none_when_unreachable(network):
    _, road_map = network
    rng = np.random.default_rng(13)
    normal = [lane for lane in road_map.lanes.values() if not lane.is_internal]
    routed = unreachable = 0
    for start in rng.choice(normal, size=min(8, len(normal)), replace=False):
        reach = reachable_from(start)
        goals = list(rng.choice(normal, size=min(4, len(normal)), replace=False))
        goals += [lane for lane in normal if lane.id not in reach][:2]
        for goal in goals:
            route = road_map.route(start, goal)
            if goal.id in reach:
                assert route is not None, f"{goal.id} reachable from {start.id} but no route"
                assert_connected_route(route, start, goal)
                routed += 1
            else:
                assert route is None, f"route to unreachable {goal.id}: {route}"
                unreachable += 1
    assert routed > 0


def test_route_on_a_one_way_road(netconvert_plain, load_map):
    path = netconvert_plain(
        "oneway",
        '<node id="a" x="0" y="0"/><node id="b" x="100" y="0"/><node id="c" x="200" y="0"/>',
        '<edge id="ab" from="a" to="b" numLanes="2"/><edge id="bc" from="b" to="c" numLanes="2"/>')
    road_map = load_map(path)
    start, goal = road_map.lane("ab_0"), road_map.lane("bc_1")
    route = road_map.route(start, goal)
    assert route is not None
    assert_connected_route(route, start, goal)
    assert road_map.route(goal, start) is None
    assert road_map.route("bc_0", "ab_0") is None
    assert road_map.route("ab_1", "ab_1") == [road_map.lane("ab_1")]


# -- right of way ---------------------------------------------------------------------------
def _sumolib_connections(node):
    """(sumolib connection, key) for every connection of a node whose from-lane is normal."""
    for edge in node.getIncoming():
        if edge.getFunction() in ("internal", "walkingarea", "crossing"):
            continue
        for lane in edge.getLanes():
            for sc in lane.getOutgoing():
                yield sc, (sc.getFromLane().getID(), sc.getToLane().getID(), sc.getViaLaneID() or "")


def _key(connection):
    return (connection.from_lane.id, connection.to_lane.id, connection.via[0].id if connection.via else "")


def test_link_indices_agree_with_sumolib(network):
    path, road_map = network
    net = sumolib_net(path)
    compared = 0
    for node in net.getNodes():
        junction = road_map.junction(node.getID())
        ours = {_key(c): c for c in junction.connections if c is not None}
        for sc, key in _sumolib_connections(node):
            if key[0] not in road_map.lanes or key[1] not in road_map.lanes:
                continue
            assert key in ours, f"{node.getID()}: connection {key} missing"
            connection = ours[key]
            assert connection.link_index == node.getLinkIndex(sc), (node.getID(), key)
            assert junction.connections[connection.link_index] is connection
            compared += 1
    assert compared > 0


def test_must_yield_agrees_with_sumolib_forbids(network):
    path, road_map = network
    net = sumolib_net(path)
    rng = np.random.default_rng(14)
    compared = yields = 0
    for node in net.getNodes():
        junction = road_map.junction(node.getID())
        by_key = {key: sc for sc, key in _sumolib_connections(node)}
        connections = [c for c in junction.connections if c is not None and _key(c) in by_key]
        if len(connections) < 2:
            continue
        for _ in range(min(12, len(connections) ** 2)):
            a, b = rng.choice(connections, 2, replace=False)
            expected = sumolib_forbids(node, by_key[_key(b)], by_key[_key(a)])
            assert junction.must_yield(a, b) == expected, (node.getID(), a, b)
            if a.link_index in node._foes and b.link_index in node._foes:
                assert junction.are_foes(a, b) == (node.areFoes(a.link_index, b.link_index)
                                                   or node.areFoes(b.link_index, a.link_index))
            else:
                assert not junction.are_foes(a, b)
            compared += 1
            yields += expected
    assert compared > 0
    if any(c.state.value in "ms" for j in road_map.junctions.values() for c in j.connections if c):
        assert yields > 0, "minor links exist but no sampled pair had to yield"


# -- roundabouts ----------------------------------------------------------------------------
def _roundabout_net(netconvert_plain):
    """A four-arm roundabout, ring radius 20 m, that netconvert recognises by its shape."""
    radius, ring = 20.0, {"rE": 0, "rN": 90, "rW": 180, "rS": 270}     # node: angle [deg]

    def at(angle_deg, r=radius):
        return r * math.cos(math.radians(angle_deg)), r * math.sin(math.radians(angle_deg))

    nodes = "".join('<node id="%s" x="%.3f" y="%.3f" type="priority"/>' % (n, *at(a)) for n, a in ring.items())
    nodes += "".join('<node id="a%s" x="%.3f" y="%.3f"/>' % (n, *at(a, 100.0)) for n, a in ring.items())
    order = list(ring)
    ring_edges = set()
    edges = ""
    for a, b in zip(order, order[1:] + order[:1]):
        arc = " ".join("%.3f,%.3f" % at(ring[a] + step) for step in range(0, 91, 15))
        edges += f'<edge id="{a}_{b}" from="{a}" to="{b}" priority="5" shape="{arc}"/>'
        ring_edges.add(f"{a}_{b}")
    for n in ring:
        edges += (f'<edge id="a{n}_in" from="a{n}" to="{n}" priority="1"/>'
                  f'<edge id="a{n}_out" from="{n}" to="a{n}" priority="1"/>')
    return netconvert_plain("roundabout", nodes, edges), ring_edges


@pytest.mark.parametrize("source", ["plain-xml", "s3"])
def test_exactly_one_roundabout_with_its_ring_lanes(source, netconvert_plain, load_map):
    if source == "s3":
        path = scenario_network("s3")
        if not path.exists():
            pytest.skip(f"{path} not built yet")
        ring_edges = None
    else:
        path, ring_edges = _roundabout_net(netconvert_plain)
    road_map = load_map(path)
    assert len(road_map.roundabouts) == 1
    roundabout = road_map.roundabouts[0]
    if ring_edges is not None:
        assert set(roundabout.edge_ids) == ring_edges
    ring = {lane.id for lane in roundabout.lanes}
    assert ring == {lane.id for e in roundabout.edge_ids for lane in road_map.edge_lanes(e)}
    assert all(lane.in_roundabout for lane in roundabout.lanes)
    on_ring = {lane.id for lane in road_map.lanes.values() if lane.in_roundabout and not lane.is_internal}
    assert on_ring == ring
    # Internal lanes: on the ring exactly when they join two ring edges.
    for lane in road_map.lanes.values():
        if lane.is_internal and lane.connection is not None:
            c = lane.connection
            joins_ring = c.from_lane.edge_id in roundabout.edge_ids and c.to_lane.edge_id in roundabout.edge_ids
            assert lane.in_roundabout == joins_ring, lane.id
    # The ring is a cycle: from a ring lane, ring lanes alone lead back to it.
    first = roundabout.lanes[0]
    seen, frontier = set(), [first]
    while frontier:
        lane = frontier.pop()
        for nxt in lane.next_lanes:
            if nxt.in_roundabout and nxt.id not in seen:
                seen.add(nxt.id)
                frontier.append(nxt)
    assert first.id in seen


# -- scenario S2 ----------------------------------------------------------------------------
def test_s2_minor_approaches_yield_to_the_priority_road(load_map):
    path = scenario_network("s2")
    if not path.exists():
        pytest.skip(f"{path} not built yet")
    road_map = load_map(path)
    junction = min((j for j in road_map.junctions.values() if len(j.connections) > 4),
                   key=lambda j: float(np.hypot(*j.position)))
    assert float(np.hypot(*junction.position)) < 20.0

    def approach(connection) -> str:
        h = connection.from_lane.heading_at(connection.from_lane.length)
        return "east-west" if abs(math.cos(h)) > abs(math.sin(h)) else "north-south"

    connections = [c for c in junction.connections if c is not None]
    major = [c for c in connections if approach(c) == "east-west" and c.direction is TurnDirection.STRAIGHT]
    minor = [c for c in connections if approach(c) == "north-south"]
    assert len(major) >= 2 and len(minor) >= 2
    assert all(c.state.has_priority for c in major)
    assert not any(c.state.has_priority for c in minor)
    pairs = 0
    for m in minor:
        for p in major:
            if junction.are_foes(m, p):
                pairs += 1
                assert junction.must_yield(m, p), f"{m} should yield to {p}"
                assert not junction.must_yield(p, m), f"{p} should not yield to {m}"
    assert pairs >= 4
