"""Benchmark: reading a ~1,000-edge town into a RoadMap, and position-to-lane queries.

Builds a 16x16 grid (960 edges, 2 lanes each, 100 m blocks) with netgenerate, then prints
  - RoadMap.from_sumo vs sumolib's bare readNet on the same file (median of 3, seconds);
  - best_lane_at: 10,000 queries (CPU per query; first pass while the grid cells fill, then
    again) vs the k-d tree + numpy projection of every candidate lane that came before the grid
    (on all 10,000, with the number of identical answers) vs 100 brute-force scans of every lane;
  - lanes_at (max_distance None) on 5,000 of those points, new vs that k-d tree version.
With --fcd FILE (a SUMO fcd output of a run on --net), the queries are every vehicle's
position and heading in that file instead of random points on random lanes.
Usage: python benchmarks/bench_map_load.py [--net FILE] [--fcd FILE] [--profile]
"""

from __future__ import annotations

import argparse
import math
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from igp2_sumo.map import RoadMap, wrap_angle  # noqa: E402
from igp2_sumo.map.road_map import lane_score  # noqa: E402


def netgenerate() -> str:
    """The netgenerate binary of this SUMO installation."""
    here = Path(sys.executable).parent / "netgenerate"
    if here.exists():
        return str(here)
    import sumo

    return str(Path(sumo.SUMO_HOME) / "bin" / "netgenerate")


def build_town(folder: Path) -> Path:
    """A 16x16 grid, 2 lanes per direction, 100 m blocks: 960 edges, 7,424 lanes."""
    net = folder / "town16.net.xml"
    subprocess.run([netgenerate(), "--grid", "--grid.number", "16", "--grid.length", "100",
                    "--default.lanenumber", "2", "--seed", "1", "--no-warnings", "-o", str(net)],
                   check=True, capture_output=True)
    return net


def median_time(fn, repeats: int = 3) -> tuple[float, object]:
    """Median wall time [s] of `repeats` calls, and the last result."""
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def brute_force_best_lane(road_map: RoadMap, xy, heading: float, max_distance: float = 3.0):
    """best_lane_at's ranking evaluated on every lane, no spatial index."""
    best, best_score = None, math.inf
    for lane in road_map.lanes.values():
        s, d, _ = lane.centre.project(xy)
        dist = float(lane.centre.distance(xy))
        if dist > max_distance:
            continue
        if dist > lane.width / 2:
            score = dist + 10.0
        elif 0.0 <= float(s) <= lane.length and abs(float(d)) <= lane.width / 2:
            score = dist
        else:
            score = dist + 5.0
        dh = abs(wrap_angle(heading - lane.heading_at(min(max(float(s), 0.0), lane.length))))
        if dh > math.pi / 2:
            continue
        score += 2.0 * dh
        if score < best_score:
            best, best_score = lane, score
    return best


def kd_tree_locate(line, xy) -> tuple[float, float, float, float]:
    """Polyline.locate as it was computed before (numpy arrays over the segments)."""
    rel = np.asarray(xy, dtype=float).reshape(2) - line._seg_start
    direction = line._seg_dir
    t = rel[:, 0] * direction[:, 0] + rel[:, 1] * direction[:, 1]
    tc = np.minimum(np.maximum(t, 0.0), line._seg_len)
    gap2 = (rel[:, 0] - tc * direction[:, 0]) ** 2 + (rel[:, 1] - tc * direction[:, 1]) ** 2
    dist = float(np.sqrt(gap2.min()))
    last = len(t) - 1
    if t[0] < 0.0 or t[last] > line._seg_len[last]:
        tc, gap2 = tc.copy(), gap2.copy()
        for i in {0, last}:
            if t[i] < 0.0 and i == 0 or t[i] > line._seg_len[i] and i == last:
                tc[i] = t[i]
                gap2[i] = (rel[i, 0] - t[i] * direction[i, 0]) ** 2 + (rel[i, 1] - t[i] * direction[i, 1]) ** 2
    best = int(np.argmin(gap2))
    s = float(line.s[best] + tc[best])
    d = float(direction[best, 0] * rel[best, 1] - direction[best, 1] * rel[best, 0])
    segment = int(np.searchsorted(line.s, min(max(s, 0.0), line.length), side="right")) - 1
    return s, d, dist, float(line._seg_heading[min(max(segment, 0), last)])


def kd_tree_best_lane(road_map: RoadMap, xy, heading, max_distance: float = 3.0):
    """best_lane_at before the grid: every k-d tree candidate projected, in lane order."""
    xy = np.asarray(xy, dtype=float)
    best, best_score = None, math.inf
    for lane in road_map._candidates(xy, max_distance):
        score = lane_score(*kd_tree_locate(lane.centre, xy), lane.width / 2, lane.length, heading, max_distance)
        if score is not None and score < best_score:
            best, best_score = lane, score
    return best


def kd_tree_lanes_at(road_map: RoadMap, xy):
    """lanes_at(xy) before the grid: every k-d tree candidate projected, in lane order."""
    xy = np.asarray(xy, dtype=float)
    found = []
    for lane in road_map._candidates(xy, road_map._max_half_width):
        dist = kd_tree_locate(lane.centre, xy)[2]
        if dist <= lane.width / 2.0 + 1e-9:
            found.append((dist, lane))
    found.sort(key=lambda item: item[0])
    return [lane for _, lane in found]


def fcd_queries(path: Path) -> list[tuple[np.ndarray, float]]:
    """Every vehicle's (x, y) and heading [rad] in a SUMO fcd output (angle: degrees clockwise
    from north)."""
    from lxml import etree

    out = []
    for _, element in etree.iterparse(str(path), tag="{*}vehicle"):
        out.append((np.array([float(element.get("x")), float(element.get("y"))]),
                    math.radians(90.0 - float(element.get("angle")))))
        element.clear()
    return out


def cpu_per_query(fn, items) -> tuple[float, list]:
    """CPU time [s] per item of calling fn on each, and the results."""
    start = time.process_time()
    results = [fn(item) for item in items]
    return (time.process_time() - start) / len(items), results


def queries(road_map: RoadMap, n: int, seed: int = 0) -> list[tuple[np.ndarray, float]]:
    """Random vehicle poses on random lanes: a point on the lane surface and its heading."""
    rng = np.random.default_rng(seed)
    lanes = list(road_map.lanes.values())
    out = []
    for i in rng.integers(0, len(lanes), n):
        lane = lanes[i]
        s = rng.uniform(0.0, lane.length)
        out.append((lane.position(s, rng.uniform(-0.5, 0.5) * lane.width),
                    lane.heading_at(s) + rng.normal(0.0, 0.1)))
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--net", type=Path, help="benchmark this network instead of the 16x16 grid")
    parser.add_argument("--fcd", type=Path, help="query the positions of a SUMO fcd output (needs --net)")
    parser.add_argument("--profile", action="store_true", help="profile one load with pyinstrument")
    args = parser.parse_args(argv)
    if args.fcd and not args.net:
        parser.error("--fcd needs the network of that run (--net)")

    import sumolib

    with tempfile.TemporaryDirectory() as tmp:
        net = args.net or build_town(Path(tmp))
        t_map, road_map = median_time(lambda: RoadMap.from_sumo(net))
        t_bare, _ = median_time(lambda: sumolib.net.readNet(str(net)))
        t_full, _ = median_time(lambda: sumolib.net.readNet(str(net), withInternal=True, withFoes=True))
        s = road_map.summary()
        print(f"network: {net.name}: {s['edges']} edges, {s['drivable_lanes']} lanes + "
              f"{s['internal_lanes']} internal lanes, {sum(s['junctions'].values())} junctions")
        print(f"RoadMap.from_sumo                 {t_map:7.3f} s  (median of 3)")
        print(f"sumolib readNet (bare)            {t_bare:7.3f} s  ratio {t_map / t_bare:5.2f}x")
        print(f"sumolib readNet(withInternal,Foes) {t_full:6.3f} s  ratio {t_map / t_full:5.2f}x "
              f"(what from_sumo reads)")

        fast = fcd_queries(args.fcd) if args.fcd else queries(road_map, 10_000, seed=1)
        kind = f"fcd, {len(fast):,}" if args.fcd else f"{len(fast):,}"
        t_cold, found = cpu_per_query(lambda q: road_map.best_lane_at(*q), fast)
        t_warm, again = cpu_per_query(lambda q: road_map.best_lane_at(*q), fast)
        t_kd, before = cpu_per_query(lambda q: kd_tree_best_lane(road_map, *q), fast)
        same = sum(a is b for a, b in zip(found, before))
        slow = fast[:100]
        t_brute, brute = cpu_per_query(lambda q: brute_force_best_lane(road_map, *q), slow)
        agree = sum(a is b for a, b in zip(found[:100], brute))
        print(f"best_lane_at queries: {kind}; CPU time per query")
        print(f"best_lane_at, cells filling       {t_cold * 1e3:7.3f} ms/query")
        print(f"best_lane_at, cells filled        {t_warm * 1e3:7.3f} ms/query")
        print(f"best_lane_at, k-d tree + numpy    {t_kd * 1e3:7.3f} ms/query  ratio {t_kd / t_warm:6.1f}x; "
              f"same lane in {same:,}/{len(fast):,}")
        print(f"best_lane_at, brute force (100)   {t_brute * 1e3:7.3f} ms/query  "
              f"ratio {t_brute / t_warm:6.1f}x; same lane in {agree}/100")
        points = [xy for xy, _ in fast[:5000]]
        t_at, at = cpu_per_query(road_map.lanes_at, points)
        t_at_kd, at_kd = cpu_per_query(lambda xy: kd_tree_lanes_at(road_map, xy), points)
        same_at = sum(a == b for a, b in zip(at, at_kd))
        print(f"lanes_at ({len(points):,} of the points)  {t_at * 1e3:7.3f} ms/query")
        print(f"lanes_at, k-d tree + numpy        {t_at_kd * 1e3:7.3f} ms/query  ratio {t_at_kd / t_at:6.1f}x; "
              f"same list in {same_at:,}/{len(points):,}")

        if args.profile:
            from pyinstrument import Profiler

            profiler = Profiler(interval=0.001)
            profiler.start()
            RoadMap.from_sumo(net)
            for xy, h in fast[:2000]:
                road_map.best_lane_at(xy, h)
            profiler.stop()
            print(profiler.output_text(unicode=False, color=False, show_all=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
