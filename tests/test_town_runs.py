"""Town routes end to end: real `igp2-sumo run` subprocesses (libsumo allows one simulation per
process) with the ego-ring traffic and the rolling goal of the town experiments.

- Cons completes one short route per town without a collision.
- IGP2 completes one short route per town without a collision or a wrong turn. (Full routes:
  a town planning step takes about a second with the current goal recognition, so the two
  routes take about a minute each; `IGP2_MAX_TIME` is the simulated-time limit, generous
  against their ~45-60 s of driving.)
- A deliberate wrong turn (tests/town_agents.py takes another exit than the route at the first
  junction) ends the run as `off_route`, not as a success.
- A random route on an OSM network shipped with SUMO ends with an outcome and, unless it was
  reached, a failure reason in summary.json, one summary line on stdout and no traceback.
- The rolling goal stays on the route where the route loops back past its end.

The runs start once per module, two at a time (the slow IGP2 runs first), and the tests read
their output folders. The whole file takes about two and a half minutes on two cores.
"""

from __future__ import annotations

import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from conftest import Run, sumo_home

REPO = Path(__file__).resolve().parents[1]
EXPERIMENTS = REPO / "experiments"
IGP2_MAX_TIME = 90.0
PARALLEL = 2
OUTCOMES = ("reached", "collision", "off_route", "stuck", "timeout", "error")

#: Short routes: town1/route_09 (385 m) and town2/route_07 (415 m).
SHORT_ROUTES = {"town1": "town1/route_09", "town2": "town2/route_07"}
WRONG_TURN_ROUTE = "town2/route_09"     # first junction: the route turns left, the agent right
OSM_NET = Path("tools") / "game" / "A10KW" / "osm.net.xml"


def route_edges(config: str) -> list[str]:
    """The ego's route edges in a town instance's routes file."""
    name = Path(config).name
    routes = REPO / "routes" / Path(config).parent / f"{name}.rou.xml"
    root = etree.parse(str(routes)).getroot()
    ego = root.find(".//vehicle[@id='ego']")
    return ego.find("route").get("edges").split()


def _cli(args: list[str], out: Path, env: dict | None = None) -> Run:
    cmd = [sys.executable, "-m", "igp2_sumo.cli", "run", *args, "--out", str(out)]
    full_env = {**os.environ, **(env or {})}
    result = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, env=full_env, timeout=600)
    return Run(result.returncode, result.stdout, result.stderr, out)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("town_runs")
    jobs = {}
    for town, config in SHORT_ROUTES.items():
        jobs[("igp2", town)] = ([str(EXPERIMENTS / f"{config}.sumocfg"), "--planner", "igp2",
                                 "--max-time", str(IGP2_MAX_TIME)], None)
    for town, config in SHORT_ROUTES.items():
        jobs[("cons", town)] = ([str(EXPERIMENTS / f"{config}.sumocfg"), "--planner", "cons"], None)
    jobs[("wrong_turn",)] = ([str(EXPERIMENTS / f"{WRONG_TURN_ROUTE}.sumocfg"), "--planner", "cons",
                              "--agent-factory", f"{REPO / 'tests' / 'town_agents.py'}:wrong_turn"],
                             {"TOWN_AGENT_ROUTE": " ".join(route_edges(WRONG_TURN_ROUTE))})
    net = sumo_home() / OSM_NET
    if net.exists():
        jobs[("osm",)] = (["--net", str(net), "--planner", "cons", "--max-time", "60"], None)
    with ThreadPoolExecutor(PARALLEL) as pool:
        futures = {key: pool.submit(_cli, args, base / "-".join(key), env) for key, (args, env) in jobs.items()}
        return {key: future.result() for key, future in futures.items()}


def _describe(run: Run) -> str:
    return f"{run.stdout.strip()} {run.stderr.strip()[-2000:]}"


@pytest.mark.parametrize("town", sorted(SHORT_ROUTES))
def test_cons_completes_a_short_route_without_collision(runs, town):
    run = runs[("cons", town)]
    summary = run.summary
    assert summary["outcome"] == "reached", _describe(run)
    assert not summary["collision"] and summary["route"]["completed"]
    assert run.returncode == 0


@pytest.mark.parametrize("town", sorted(SHORT_ROUTES))
def test_igp2_completes_a_short_route_without_collision_or_wrong_turn(runs, town):
    run = runs[("igp2", town)]
    summary = run.summary
    assert summary["outcome"] not in ("collision", "off_route", "error"), _describe(run)
    assert summary["outcome"] == "reached", _describe(run)
    assert not summary["collision"] and summary["route"]["completed"]


def test_a_deliberate_wrong_turn_is_a_failure(runs):
    run = runs[("wrong_turn",)]
    summary = run.summary
    route = route_edges(WRONG_TURN_ROUTE)
    assert summary["outcome"] == "off_route", _describe(run)
    assert summary["route"]["completed"] is False
    assert "left its route onto" in summary["failure_reason"]
    wrong_edge = summary["failure_reason"].split("onto ")[1].split()[0]
    assert wrong_edge not in route
    assert run.returncode == 1
    assert run.stdout.strip().splitlines()[-1].startswith("off_route (the ego left its route onto")


def test_a_random_route_on_an_osm_network_ends_cleanly(runs):
    if ("osm",) not in runs:
        pytest.skip(f"{OSM_NET} is not shipped with this SUMO")
    run = runs[("osm",)]
    assert "Traceback" not in run.stdout + run.stderr, _describe(run)
    summary = run.summary
    assert summary["outcome"] in OUTCOMES and summary["outcome"] != "error", _describe(run)
    if summary["outcome"] != "reached":
        assert summary["failure_reason"]
    lines = [line for line in run.stdout.splitlines() if line.startswith(OUTCOMES)]
    assert len(lines) == 1 and lines[0].startswith(summary["outcome"]), run.stdout
    assert run.returncode == (0 if summary["outcome"] == "reached" else 1)


def test_rolling_goal_stays_on_a_route_that_loops_back_past_its_end():
    """town2/route_04 enters a roundabout at R11N and leaves it towards J10 only to come back
    to R11W from J01 at the end: passing R11W the first time, the end point is within the
    observation radius, but the goal must stay the farthest route point ahead."""
    from igp2_sumo.core.goals import PointGoal
    from igp2_sumo.core.state import AgentState
    from igp2_sumo.experiments.rolling_goal import RollingGoal
    from igp2_sumo.map import RoadMap

    road_map = RoadMap.from_sumo(REPO / "networks" / "town2" / "town2.net.xml")
    edges = route_edges("town2/route_04")
    end_lane = road_map.edge_lanes(edges[-1])[0]
    final = PointGoal(point=end_lane.position(end_lane.length), radius=3.5, name="end")
    rolling = RollingGoal(road_map, edges, final, radius=50.0)
    # drive the route up to the roundabout's R11W node (first pass)
    ring = road_map.edge_lanes("R11N_R11W")[0]
    path = []
    for edge in edges[: edges.index("R11N_R11W") + 1]:
        lane = road_map.edge_lanes(edge)[0]
        path.extend(lane.position(s) for s in np.linspace(0.0, lane.length, max(2, int(lane.length))))
    for xy in path:
        goal = rolling.update(AgentState(0.0, xy, 0.0, 10.0))
    here = ring.position(ring.length)
    assert final.distance(here) < 50.0                  # the end is in view here ...
    assert goal is not final and goal.name.startswith("route@")   # ... but not yet the goal
    assert rolling.progress_m < rolling.length - 100.0


def test_igp2_takes_its_roundabout_exit_when_a_car_is_predicted_to_cut_in_behind(tmp_path):
    """town2/route_01 leaves the R11 roundabout at R11S for R11S_J10. At t = 37-39 s ring.47
    (inner ring lane, a little behind the ego and faster) was predicted to change into the outer
    lane behind the ego and exit too; counted as the ego's collision, the exit collided in every
    sample and the ego drove on round the ring, off its route, at 41.5 s. Its own run, 43 s of
    simulated time (about 15-25 s of wall time): past the exit, on R11S_J10."""
    config = EXPERIMENTS / "town2" / "route_01.sumocfg"
    run = _cli([str(config), "--planner", "igp2", "--max-time", "43", "--no-explanations"], tmp_path / "run")
    summary = run.summary
    assert summary["outcome"] not in ("collision", "off_route", "error"), _describe(run)
    lanes = [row.split(",")[-1] for row in (run.out / "steps.csv").read_text().splitlines()[1:]]
    assert "R11S_J10_0" in lanes and not any(lane.startswith("R11S_R11E") for lane in lanes), _describe(run)
