"""The SUMO bridge end to end: real libsumo runs of `igp2-sumo run` with a simple test agent.

libsumo allows one simulation per process, so every run is a subprocess of the CLI with the
lane-following agent of tests/bridge_agents.py (selected by the hidden --agent-factory
option, configured by BRIDGE_AGENT_* variables). The runs are started once per module, a few
at a time, and the tests read their output folders.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from lxml import etree

from conftest import Run as CliRun
from bridge_scenarios import CRASH, FOLLOW, INSTANCES, TURN, build_cross, write_case

REPO = Path(__file__).resolve().parents[1]
AGENT = ["--agent-factory", f"{REPO / 'tests' / 'bridge_agents.py'}:make_agent"]
PARALLEL = 3


class Run(CliRun):
    """A run and the CSV/XML files in its folder."""

    @property
    def steps(self) -> pd.DataFrame:
        return pd.read_csv(self.out / "steps.csv")

    @property
    def goals(self) -> pd.DataFrame:
        return pd.read_csv(self.out / "goals.csv")

    def fcd(self) -> pd.DataFrame:
        rows = []
        for _, step in etree.iterparse(str(self.out / "fcd.xml"), tag="timestep"):
            t = float(step.get("time"))
            for v in step.iter("vehicle"):
                rows.append({"time": t, "id": v.get("id"), "x": float(v.get("x")), "y": float(v.get("y")),
                             "angle": float(v.get("angle")), "speed": float(v.get("speed")),
                             "pos": float(v.get("pos")), "lane": v.get("lane")})
            step.clear()
        return pd.DataFrame(rows)


def run_cli(args, out: Path | None = None, env: dict | None = None, agent: bool = True) -> Run:
    """`python -m igp2_sumo.cli run ARGS` in a subprocess."""
    full_env = {k: v for k, v in os.environ.items() if not k.startswith("BRIDGE_AGENT_")}
    full_env.update(env or {})
    full_env["PYTHONPATH"] = os.pathsep.join([str(REPO), full_env.get("PYTHONPATH", "")])
    command = [sys.executable, "-m", "igp2_sumo.cli", "run", *map(str, args)]
    if out is not None:
        command += ["--out", str(out)]
    if agent:
        command += AGENT
    result = subprocess.run(command, cwd=REPO, capture_output=True, text=True, env=full_env, timeout=120)
    return Run(result.returncode, result.stdout, result.stderr, out or Path())


@pytest.fixture(scope="module")
def cases(netconvert_plain, tmp_path_factory):
    """Configs of the cross-network scenarios."""
    net = build_cross(netconvert_plain)
    folder = tmp_path_factory.mktemp("bridge_cases")
    late = FOLLOW.replace('<vehicle id="ego" type="ego_car" depart="0"', '<vehicle id="ego" type="ego_car" depart="2"')
    configs = {"late": write_case(folder, "late", net, late, end=5.0)}
    # A scenario event removes the ego through the API (SUMO's clock at 1 s).
    (folder / "remove.events.xml").write_text('<events><event vehicle="ego" time="1.0" action="remove"/></events>\n')
    removing = write_case(folder, "remove", net, FOLLOW)
    removing.write_text('<?igp2-events href="remove.events.xml"?>\n' + removing.read_text())
    configs["remove"] = removing
    return configs | {name: write_case(folder, name, net, xml)
                      for name, xml in (("turn", TURN), ("follow", FOLLOW), ("crash", CRASH), ("instances", INSTANCES),
                              ("reroute", TURN.replace('<route edges="WC CN"/>', '<route edges="WC CE"/>', 1)))}


@pytest.fixture(scope="module")
def episodes(cases, tmp_path_factory):
    """Every episode the tests look at, run PARALLEL at a time."""
    root = tmp_path_factory.mktemp("bridge_runs")
    specs = {
        "turn": ([cases["turn"], "--max-time", 30], {}),
        "reroute": ([cases["reroute"], "--max-time", 30], {}),
        "late": ([cases["late"]], {}),
        "follow": ([cases["follow"], "--max-time", 10], {"BRIDGE_AGENT_STOP_AT": "2.0"}),
        "crash": ([cases["crash"], "--max-time", 20], {}),
        "inst3a": ([cases["instances"], "--seed", 1, "--instance", 3, "--max-time", 1], {}),
        "inst3b": ([cases["instances"], "--seed", 1, "--instance", 3, "--max-time", 1], {}),
        "inst4": ([cases["instances"], "--seed", 1, "--instance", 4, "--max-time", 1], {}),
        "inst0": ([cases["instances"], "--seed", 1, "--max-time", 1], {}),
        "raise": ([cases["turn"], "--max-time", 30], {"BRIDGE_AGENT_RAISE_AT": "1.0"}),
        "stuck": ([cases["turn"], "--max-time", 30], {"BRIDGE_AGENT_STUCK_AT": "1.0"}),
        "offroad": ([cases["follow"], "--max-time", 20], {"BRIDGE_AGENT_DRIFT": "-2.0"}),
        "remove": ([cases["remove"], "--max-time", 20], {}),
    }
    with ThreadPoolExecutor(PARALLEL) as pool:
        futures = {name: pool.submit(run_cli, args, root / name, env) for name, (args, env) in specs.items()}
        return {name: future.result() for name, future in futures.items()}


# -- ego control ----------------------------------------------------------------------------
def test_ego_follows_the_commanded_path_through_a_lane_change_and_a_junction(episodes):
    run = episodes["turn"]
    assert run.returncode == 0, run.stderr
    assert run.summary["outcome"] == "reached"
    steps = run.steps
    lanes = steps["sumo_lane"].drop_duplicates().tolist()
    assert lanes[:2] == ["WC_0", "WC_1"] and lanes[-1] == "CN_0"
    assert any(lane.startswith(":") for lane in lanes), lanes
    # SUMO's front bumper, converted to the centre, is where the agent put the ego.
    h = steps["heading"].to_numpy()
    centre_x = steps["sumo_front_x"] - 2.25 * np.cos(h)
    centre_y = steps["sumo_front_y"] - 2.25 * np.sin(h)
    error = np.hypot(centre_x - steps["x"], centre_y - steps["y"])
    assert error.max() < 0.1, error.max()
    assert steps["position_error"].max() < 0.1
    # fcd-output agrees (same time labels), and its angle is the heading in SUMO's convention.
    fcd = run.fcd()
    ego = fcd[fcd.id == "ego"].set_index("time")
    joined = steps.set_index(steps["time"].round(2)).join(ego.add_suffix("_fcd"), how="inner")
    assert len(joined) >= len(steps) - 1
    assert np.hypot(joined["x_fcd"] - joined["sumo_front_x"], joined["y_fcd"] - joined["sumo_front_y"]).max() < 0.02
    dh = np.angle(np.exp(1j * (np.radians(90.0 - joined["angle_fcd"]) - joined["heading"])))
    assert np.abs(dh).max() < math.radians(0.05)
    assert (run.out / "tripinfo.xml").exists()


def test_the_ego_route_follows_the_agents_commitment(episodes):
    # The routes file sends the ego straight on (WC CE); the agent turns left to CN.
    run = episodes["reroute"]
    assert run.summary["outcome"] == "reached"
    updates = run.summary["route_updates"]
    assert updates and updates[0]["accepted"] and updates[0]["edges"] == ["WC", "CN"]
    assert updates[0]["time"] == 0.0
    lanes = set(run.steps["sumo_lane"])
    assert {":C_13_0", ":C_15_0"} <= lanes and ":C_11_1" not in lanes    # SUMO knows it turns left
    assert run.steps["position_error"].max() < 0.1


def test_control_starts_when_the_ego_departs_and_the_limit_comes_from_the_config(episodes):
    s = episodes["late"].summary
    assert s["ego_depart_time_s"] == 2.0 and s["time_limit_s"] == 5.0
    assert s["outcome"] == "timeout" and s["driving_time_s"] == pytest.approx(3.0) and s["steps"] == 30
    assert episodes["late"].steps["time"].iloc[0] == pytest.approx(2.1)


def test_summary_line_and_summary_fields(episodes):
    run = episodes["turn"]
    assert run.stdout.startswith("reached: driving time")
    s = run.summary
    for key in ("config", "planner", "seed", "instance", "parameters", "outcome", "driving_time_s", "collision",
                "failure_reason", "steps", "wall_time_s", "planning_time_s", "real_time_factor"):
        assert key in s
    assert s["steps"] == len(run.steps)
    assert s["driving_time_s"] == pytest.approx(s["steps"] * 0.1, abs=1e-6)
    assert set(s["planning_time_s"]) == {"median", "p95", "max"}
    assert s["parameters"]["bridge"]["observation_radius"] == 50.0
    assert "--lanechange.duration" in s["sumo_command"]


def test_goals_csv_marks_the_goal_on_the_remaining_route(episodes):
    goals = episodes["turn"].goals
    f = goals[goals.vehicle == "F"]
    assert len(f) > 0 and (f.true_goal_edge == "CE").all()
    assert (f[f.goal_edge == "CE"].is_true_goal).all()
    assert not (f[f.goal_edge != "CE"].is_true_goal).any()
    # One planning report per second -> one block of rows per second.
    assert f.time.nunique() >= 10


def test_sumo_follower_brakes_for_the_ego(episodes):
    run = episodes["follow"]
    assert run.summary["outcome"] == "timeout"
    assert run.returncode == 1
    assert not run.summary["collision"]
    fcd = run.fcd()
    follower = fcd[fcd.id == "F"].set_index("time")
    ego = fcd[fcd.id == "ego"].set_index("time")
    assert run.steps["speed"].iloc[-1] == 0.0
    assert follower["speed"].iloc[0] > 7.0 and follower["speed"].min() < 0.5
    gap = ego["pos"] - 4.5 - follower["pos"].reindex(ego.index)
    assert gap.min() > 0.0


def test_a_collision_with_the_ego_ends_the_episode(episodes):
    run = episodes["crash"]
    assert run.returncode == 1
    s = run.summary
    assert s["outcome"] == "collision" and s["collision"] is True
    assert "B" in s["failure_reason"]
    assert s["collisions"][0]["victim"] in ("B", "ego") and {"B", "ego"} == {s["collisions"][0]["victim"],
                                                                             s["collisions"][0]["collider"]}
    # The ego was 40 m - 4.5 m behind B at 8 m/s: the collision comes after about 4.4 s.
    assert 4.0 < s["driving_time_s"] < 5.0


def test_failures_of_the_agent_and_off_road(episodes):
    raised = episodes["raise"]
    assert raised.returncode == 1
    assert raised.summary["outcome"] == "error"
    assert "RuntimeError: test agent failure on purpose" in raised.summary["failure_reason"]
    assert raised.summary["steps"] == 10
    stuck = episodes["stuck"]
    assert stuck.summary["outcome"] == "stuck" and "no applicable macro action" in stuck.summary["failure_reason"]
    off = episodes["offroad"]
    assert off.summary["outcome"] == "off_route", off.summary["failure_reason"]
    # Drifting right at 2 m/s from the lane centre: off the road (1.6 m + 1 m margin) after
    # ~1.3 s, then 1 s of grace.
    assert 2.0 < off.summary["driving_time_s"] < 2.8


def test_an_ego_removed_from_the_simulation_ends_the_run_with_a_reason(episodes):
    # (An ego that SUMO lets arrive is tested with the observer: tests/test_maneuver_truth.py.)
    # A scenario event removes the ego through the API when SUMO's clock reads 1 s (after the
    # step to the state at t = 0.9 s): the run ends there, without a SUMO error, and its
    # outputs are complete.
    removed = episodes["remove"]
    assert removed.returncode == 1, removed.stderr
    s = removed.summary
    assert s["outcome"] == "error"
    assert s["failure_reason"] == ("the ego 'ego' left the simulation at t=0.90 s: it was removed through SUMO's API "
                                   "(a run hook or a scenario event) before the next step")
    assert s["events_fired"] == ["ego remove() at t>=1"]
    assert s["driving_time_s"] == pytest.approx(0.9) and s["steps"] == 9
    assert list(removed.steps["time"])[-1] == pytest.approx(0.9)
    assert removed.fcd().time.max() == pytest.approx(0.9)
    assert "not known" not in (removed.out / "run.log").read_text()


# -- true maneuvers ------------------------------------------------------------------------
RECORDING = ["--agent-factory", f"{REPO / 'tests' / 'bridge_agents.py'}:make_recording_planner"]


@pytest.fixture(scope="module")
def truth_runs(tmp_path_factory):
    """S2 for 4 s under igp2 and cons (their own agents, recorded per step), and under igp2
    with its reads_true_maneuvers hidden."""
    root = tmp_path_factory.mktemp("truth_runs")
    specs = {"igp2": ("igp2", {}), "cons": ("cons", {}), "igp2-no-hint": ("igp2", {"BRIDGE_AGENT_HIDE_HINT": "1"})}

    def run(name, planner, env):
        log = root / f"{name}.jsonl"
        result = run_cli([REPO / "experiments" / "s2.sumocfg", "--planner", planner, "--max-time", 4,
                          "--no-explanations", *RECORDING], root / name, {"BRIDGE_AGENT_LOG": str(log), **env},
                         agent=False)
        assert result.summary["outcome"] == "timeout", result.stderr      # ran the 4 s
        return [json.loads(line) for line in log.read_text().splitlines()]

    with ThreadPoolExecutor(PARALLEL) as pool:
        futures = {name: pool.submit(run, name, planner, env) for name, (planner, env) in specs.items()}
        return {name: future.result() for name, future in futures.items()}


def test_true_maneuvers_are_read_on_the_steps_that_use_them(truth_runs):
    # IGP2 plans at 1 Hz and reads every observed vehicle's true maneuver then, and only then
    igp2 = truth_runs["igp2"]
    planned = [r for r in igp2 if r["planned"]]
    between = [r for r in igp2 if not r["planned"]]
    assert len(planned) >= 4 and len(between) >= 30
    assert all(r["truths"] for r in igp2)          # S2: the ego sees the other vehicles all along
    assert all(None not in r["truths"].values() for r in planned)
    assert all(set(r["truths"].values()) == {None} for r in between)
    # Cons recognises no goals: it never reads them
    cons = truth_runs["cons"]
    assert sum(r["planned"] for r in cons) >= 4 and all(set(r["truths"].values()) == {None} for r in cons)
    # an agent that does not say gets them every step, the same as IGP2's on its planning steps
    hidden = truth_runs["igp2-no-hint"]
    assert len(hidden) == len(igp2) and all(None not in r["truths"].values() for r in hidden)
    assert [r["truths"] for r in hidden if r["planned"]] == [r["truths"] for r in planned]


# -- random instances -----------------------------------------------------------------------
def _initial(run: Run) -> dict:
    fcd = run.fcd()
    first = fcd[fcd.time == fcd.time.min()]
    return {r.id: (r.pos, r.speed) for r in first.itertuples()}


def test_same_seed_and_instance_reproduce_the_run(episodes):
    a, b = episodes["inst3a"], episodes["inst3b"]
    assert a.summary["outcome"] == b.summary["outcome"] == "timeout"
    assert a.summary["steps"] == b.summary["steps"]
    assert (a.out / "steps.csv").read_bytes() == (b.out / "steps.csv").read_bytes()
    assert a.summary["initial_conditions"] == b.summary["initial_conditions"]


def test_instances_draw_offsets_and_speeds_within_the_ranges(episodes):
    written = {"ego": 120.0, "V1": 100.0, "V2": 50.0, "Q1": 85.0, "Q2": 78.0}
    as_written = _initial(episodes["inst0"])
    for vid, pos in written.items():
        assert as_written[vid][0] == pytest.approx(pos, abs=0.01)
    seen = []
    for name in ("inst3a", "inst4"):
        drawn = episodes[name].summary["initial_conditions"]
        actual = _initial(episodes[name])
        for vid, pos in written.items():
            assert abs(drawn[vid]["depart_pos"] - pos) <= 10.0 + 1e-9
            assert actual[vid][0] == pytest.approx(drawn[vid]["depart_pos"], abs=0.01)
            if vid.startswith("Q"):
                assert drawn[vid]["depart_speed"] == 0.0 and actual[vid][1] == 0.0
            else:
                assert 5.0 <= drawn[vid]["depart_speed"] <= 10.0
                assert actual[vid][1] == pytest.approx(drawn[vid]["depart_speed"], abs=0.01)
        # The standing queue never overlaps (4.5 m cars, 2.5 m gap).
        assert abs(drawn["Q1"]["depart_pos"] - drawn["Q2"]["depart_pos"]) >= 7.0 - 1e-9
        seen.append(drawn)
        assert (episodes[name].out / "instances.rou.i{}.xml".format(3 if name == "inst3a" else 4)).exists()
    assert seen[0] != seen[1]


# -- bad input ------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def bad_inputs(netconvert_plain, tmp_path_factory):
    net = build_cross(netconvert_plain)
    folder = tmp_path_factory.mktemp("bad_inputs")
    broken_net = folder / "broken.net.xml"
    broken_net.write_text("<net><edge id='a'")
    cases = {
        "missing_config": (folder / "nope.sumocfg", "nope.sumocfg: file not found"),
        "broken_net": (write_case(folder, "broken_net", broken_net, TURN), "broken.net.xml"),
        "missing_routes": (write_case(folder, "missing_routes", net, TURN, route_files="gone.rou.xml"),
                           "gone.rou.xml: route file not found"),
        "no_ego": (write_case(folder, "no_ego", net, FOLLOW.replace('id="ego"', 'id="car0"')),
                   "no ego vehicle in"),
        "goal_off_net": (write_case(folder, "goal_off_net", net, TURN.replace("1.6,40,3.5", "50,50,2")),
                         "is off the network"),
        "goal_unreachable": (write_case(folder, "goal_unreachable", net, TURN.replace("1.6,40,3.5", "-150,4.8,1")),
                             "cannot be reached"),
    }
    broken_routes = write_case(folder, "broken_routes", net, TURN)
    (folder / "broken_routes.rou.xml").write_text("<routes><vehicle id='ego'")
    cases["broken_routes"] = (broken_routes, "broken_routes.rou.xml: route file is not readable XML")
    return cases, write_case(folder, "good", net, TURN)


@pytest.mark.parametrize("name", ["missing_config", "broken_net", "missing_routes", "broken_routes", "no_ego",
                                  "goal_off_net", "goal_unreachable"])
def test_bad_input_is_one_line_with_exit_code_2(bad_inputs, name, tmp_path):
    cases, _ = bad_inputs
    config, expected = cases[name]
    run = run_cli([config], tmp_path / "out")
    assert run.returncode == 2, (run.stdout, run.stderr)
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("igp2-sumo: error: "), run.stderr
    assert expected in lines[0]
    assert "Traceback" not in run.stderr


def test_no_ego_message_names_the_files_and_the_fix(bad_inputs, tmp_path):
    cases, _ = bad_inputs
    run = run_cli([cases["no_ego"][0]], tmp_path / "out")
    assert "no_ego.rou.xml: add a vehicle with id 'ego' or param igp2.ego=true" in run.stderr


@pytest.mark.parametrize("extra, expected", [
    (["--planner", "astar"], "unknown planner 'astar'"),
    (["--set", "bridge.observation_radis=60"], "did you mean bridge.observation_radius"),
    (["--set", "bridge.observation_radius=far"], "expected a number"),
])
def test_unknown_planner_and_bad_overrides(bad_inputs, extra, expected, tmp_path):
    _, good = bad_inputs
    run = run_cli([good, *extra], tmp_path / "out")
    assert run.returncode == 2
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0], run.stderr
    assert not (tmp_path / "out").exists()


def test_overrides_reach_the_run(bad_inputs, tmp_path):
    _, good = bad_inputs
    run = run_cli([good, "--max-time", "0.5", "--set", "bridge.observation_radius=20",
                   "--set", "bridge.lane_change_duration=3"], tmp_path / "out")
    assert run.returncode == 1 and run.summary["outcome"] == "timeout"
    assert run.summary["parameters"]["bridge"]["observation_radius"] == 20.0
    command = run.summary["sumo_command"]
    assert command[command.index("--lanechange.duration") + 1] == "3.0"
    # 20 m radius: F (40 m behind) is not observed, so no goal rows for it.
    assert "F" not in set(run.goals.vehicle)


# -- parameters and scenario reading (in process, no SUMO) -----------------------------------
from dataclasses import dataclass as _dataclass, field as _field  # noqa: E402

from igp2_sumo.experiments.parameters import (BridgeParams, ParameterError, RunParameters,  # noqa: E402
                                              apply_overrides, parse_assignments)
from igp2_sumo.sumo.scenario import ScenarioError, draw_instance, load_scenario, read_vehicles  # noqa: E402


@_dataclass(frozen=True)
class _Search:
    simulations: int = 30
    ucb: bool = True
    name: str = "mcts"
    weights: tuple[float, ...] = (1.0, 1.0)


@_dataclass(frozen=True)
class _Planner:
    search: _Search = _field(default_factory=_Search)
    horizon: float | None = None


def test_overrides_cast_to_the_field_types():
    params = RunParameters(planner=_Planner())
    new = apply_overrides(params, parse_assignments([
        "bridge.observation_radius=60", "bridge.lane_change_duration=2.5", "bridge.instance_speed=4, 9",
        "planner.search.simulations=7", "search.ucb=false", "planner.search.name=uct",
        "search.weights=(0.5,2,3)", "planner.horizon=none"]))
    assert new.bridge.observation_radius == 60.0 and new.bridge.lane_change_duration == 2.5
    assert new.bridge.instance_speed == (4.0, 9.0)
    assert new.planner.search == _Search(simulations=7, ucb=False, name="uct", weights=(0.5, 2.0, 3.0))
    assert new.planner.horizon is None
    assert params.bridge == BridgeParams() and params.planner.search == _Search()    # frozen originals
    assert apply_overrides(params, {"planner.horizon": "3"}).planner.horizon == 3.0


@pytest.mark.parametrize("key, value, message", [
    ("bridge.stuck_tme", "3", "did you mean bridge.stuck_time"),
    ("serch.simulations", "3", "did you mean planner.search.simulations"),
    ("nonsense", "3", "sections: bridge, truth, planner, planner.search"),
    ("planner.search", "3", "is a section"),
    ("planner.search.simulations", "3.5", "expected an integer"),
    ("search.ucb", "maybe", "expected true or false"),
    ("bridge.instance_speed", "1,2,3", "expected 2 comma-separated values"),
])
def test_bad_overrides_name_the_problem(key, value, message):
    with pytest.raises(ParameterError, match=None) as info:
        apply_overrides(RunParameters(planner=_Planner()), {key: value})
    assert message in str(info.value)
    with pytest.raises(ParameterError):
        parse_assignments(["no-equals-sign"])


@pytest.fixture(scope="module")
def cross_map(netconvert_plain):
    from igp2_sumo.map import RoadMap

    return RoadMap.from_sumo(build_cross(netconvert_plain))


def _routes(tmp_path, xml) -> tuple[Path, ...]:
    path = tmp_path / "r.rou.xml"
    path.write_text(f"<routes>{xml}</routes>")
    return (path,)


def test_ego_goal_from_param_or_route_end(cross_map, tmp_path):
    scenario, _ = load_scenario(_routes(tmp_path, INSTANCES), cross_map)
    assert scenario.ego_id == "ego" and tuple(scenario.goal.point) == (60.0, -4.8) and scenario.goal.radius == 3.5
    assert scenario.true_goal_edges()["V1"] == "CN"
    by_param = INSTANCES.replace('id="ego"', 'id="me"').replace('<param key="igp2.goal" value="60,-4.8,3.5"/>',
                                                               '<param key="igp2.ego" value="true"/>')
    scenario, _ = load_scenario(_routes(tmp_path, by_param), cross_map)
    assert scenario.ego_id == "me" and scenario.goal.name == "end of CE"
    assert scenario.goal.point[0] == pytest.approx(100.0) and scenario.goal.point[1] == pytest.approx(-4.8)
    for bad, message in (("60,x", "must be 'x,y'"), ("60,-4.8,0", "radius must be > 0"),
                         ("500,500", "off the network"), ("-100,4.8,1", "cannot be reached")):
        xml = INSTANCES.replace("60,-4.8,3.5", bad)
        with pytest.raises(ScenarioError, match=None) as info:
            load_scenario(_routes(tmp_path, xml), cross_map)
        assert "vehicle 'ego'" in str(info.value) and message in str(info.value)


def test_instance_draws_are_reproducible_and_respect_stops(cross_map, tmp_path):
    xml = INSTANCES + """
    <vehicle id="P" type="car" depart="0" departPos="150" departLane="0" departSpeed="8">
        <route edges="WC CE"/><stop lane="WC_0" endPos="155" duration="5"/>
    </vehicle>"""
    specs, _ = read_vehicles(_routes(tmp_path, VTYPES_FOR_TESTS + xml))
    first = draw_instance(specs, cross_map, seed=5, instance=2)
    assert first == draw_instance(specs, cross_map, seed=5, instance=2)
    assert first != draw_instance(specs, cross_map, seed=5, instance=3)
    assert first != draw_instance(specs, cross_map, seed=6, instance=2)
    for k in range(1, 30):
        drawn = draw_instance(specs, cross_map, seed=0, instance=k)
        pos, speed = drawn["P"]
        # Room to brake for the stop 155 m along the first edge.
        assert pos <= 155.0 - (speed ** 2 / 9.0 + 1.0) + 1e-9
        assert abs(drawn["Q1"][0] - drawn["Q2"][0]) >= 7.0 - 1e-9
        assert drawn["Q1"][1] == drawn["Q2"][1] == 0.0


VTYPES_FOR_TESTS = """<vType id="ego_car" length="4.5"/><vType id="car" length="4.5"/>"""


#: For the ego controller: "ego" stands where the test commands it; SUMO drives J straight on
#: (WC CE) into the junction, where a second controller asks for a left turn.
EGO_CONTROL = """
<vehicle id="ego" type="ego_car" depart="0" departPos="150" departLane="0" departSpeed="8"><route edges="WC CE"/></vehicle>
<vehicle id="J" type="car" depart="0" departPos="170" departLane="0" departSpeed="8"><route edges="WC CE"/></vehicle>
"""


def test_ego_controller_commands_and_route_updates(cross_map, netconvert_plain, tmp_path):
    from igp2_sumo.sumo.ego_control import route_edges

    assert route_edges(cross_map, ["WC_0", "WC_1", ":C_13_0", ":C_15_0", "CN_0"]) == ["WC", "CN"]
    # libsumo allows one simulation per process: EgoController runs on real SUMO in a subprocess.
    config = write_case(tmp_path, "ego_control", build_cross(netconvert_plain), EGO_CONTROL)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]))
    result = subprocess.run([sys.executable, str(REPO / "tests" / "bridge_probe_ego_control.py"), str(config)],
                            cwd=REPO, capture_output=True, text=True, env=env, timeout=120)
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["inserted"]["route"] == ["WC", "CE"] and out["inserted"]["lane"] == "WC_0"
    # The commanded centre (-50, -4.8), heading 0 becomes the front bumper 2.25 m ahead; after the
    # step SUMO has the ego there, at the commanded speed, with the committed route.
    assert out["front"] == [-47.75, -4.8]
    assert out["after_command"]["route"] == ["WC", "CN"]          # setRoute acts at once
    after = out["after_step"]
    assert after["position"] == pytest.approx([-47.75, -4.8], abs=1e-3)
    assert after["angle"] == pytest.approx(90.0, abs=1e-6) and after["speed"] == pytest.approx(8.0)
    assert after["lane"] == "WC_0" and after["route"] == ["WC", "CN"]
    assert out["updates_1"] == [{"time": 0.0, "edges": ["WC", "CN"], "accepted": True, "message": ""}]
    # Same commitment again: the ego moves, the route is not set again.
    assert out["front_2"] == pytest.approx([-46.95, -4.8])
    assert out["after_step_2"]["position"] == pytest.approx([-46.95, -4.8], abs=1e-3)
    assert out["after_step_2"]["route"] == ["WC", "CN"] and out["updates_2"] == out["updates_1"]
    # A disconnected lane list never reaches SUMO: the route stays, the attempt is recorded.
    assert out["after_step_3"]["route"] == ["WC", "CN"]
    assert out["updates_3"][:1] == out["updates_1"] and len(out["updates_3"]) == 2
    assert out["updates_3"][-1] == {"time": pytest.approx(0.2), "edges": ["WC", "CW"], "accepted": False,
                                    "message": "no connection from edge 'WC' to 'CW'"}
    # Inside the junction SUMO's route edge is still the one before it, and SUMO refuses a route
    # that leaves the junction elsewhere: logged and recorded, the vehicle goes on straight.
    before = out["j_before"]
    assert before["road"].startswith(":") and before["route"][before["route_index"]] == "WC"
    (update,) = out["j_updates"]
    assert update["accepted"] is False and update["edges"] == ["WC", "CN"]
    assert "Route replacement failed" in update["message"]
    assert out["j_after_command"]["route"] == ["WC", "CE"]
    assert out["j_after"]["road"] == "CE" and out["j_after"]["route"] == ["WC", "CE"]
    assert any("rejected the ego route" in m for m in out["log"])
    assert any("no connection from edge 'WC' to 'CW'" in m for m in out["log"])
