"""`--planner sumo`: SUMO's own driver as the reference, on real `igp2-sumo run` subprocesses.

- On S2 and a town route (ring traffic, rolling goal) SUMO's driver reaches the goal, with the
  same steps.csv and goals.csv columns as the planners (goals.csv: the header only), steps.csv
  rows that are SUMO's own state of the ego (its fcd output), and explanations that say so.
- The ego's speed mode and lane-change mode stay SUMO's (a run hook reads them every step);
  the same probe sees both set to 0 when a planner drives.
- `--set bridge.sumo_vtype=ID` gives the ego another vType (here an IDM one), which changes how
  it drives; an unknown vType, or the key with another planner, is a one-line input error.
- A sweep runs it beside another planner and `report` puts its row next to that planner's.
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest
from lxml import etree

from conftest import Run

from igp2_sumo.experiments.outputs import GOAL_COLUMNS, STEP_COLUMNS

REPO = Path(__file__).resolve().parents[1]
EXPERIMENTS = REPO / "experiments"
TOWN_ROUTE = EXPERIMENTS / "town1" / "route_00.sumocfg"

IDM_TYPE = '<additional>\n    <vType id="idm" carFollowModel="IDM" accel="1.5" decel="3.0"/>\n</additional>\n'


def igp2_run(out: Path, *args: str) -> Run:
    result = subprocess.run([sys.executable, "-m", "igp2_sumo.cli", "run", *args, "--out", str(out)],
                            capture_output=True, text=True, cwd=REPO)
    return Run(result.returncode, result.stdout, result.stderr, out)


def rows(path: Path) -> tuple[list[str], list[dict]]:
    with open(path, newline="") as handle:
        reader = csv.DictReader(handle)
        return list(reader.fieldnames or []), list(reader)


@pytest.fixture(scope="module")
def s2_run(tmp_path_factory) -> Run:
    return igp2_run(tmp_path_factory.mktemp("sumo") / "s2", str(EXPERIMENTS / "s2.sumocfg"), "--planner", "sumo")


@pytest.fixture(scope="module")
def town_run(tmp_path_factory) -> Run:
    return igp2_run(tmp_path_factory.mktemp("sumo") / "town", str(TOWN_ROUTE), "--planner", "sumo")


@pytest.mark.parametrize("which", ["s2_run", "town_run"])
def test_sumo_driver_reaches_the_goal_with_the_planners_output_columns(which, request):
    run = request.getfixturevalue(which)
    assert run.returncode == 0, run.stderr
    summary = run.summary
    assert summary["planner"] == "sumo"
    assert summary["outcome"] == "reached", summary["failure_reason"]
    assert summary["driving_time_s"] > 0 and not summary["collision"]
    step_header, steps = rows(run.out / "steps.csv")
    goal_header, goals = rows(run.out / "goals.csv")
    assert tuple(step_header) == STEP_COLUMNS and tuple(goal_header) == GOAL_COLUMNS
    assert len(steps) == summary["steps"] and goals == []
    assert {r["macro_action"] for r in steps} == {"SUMO"}
    assert "driven by SUMO" in (run.out / "explanations.md").read_text()


def test_the_town_run_keeps_its_ring_traffic_and_completes_the_rolling_route(town_run):
    summary = town_run.summary
    assert summary["route"]["completed"] is True and summary["route"]["length_m"] > 100
    # the ring traffic spawns vehicles around the ego: SUMO's fcd output holds more than the route file's
    vehicles = {v.get("id") for v in etree.parse(str(town_run.out / "fcd.xml")).iter("vehicle")}
    assert len(vehicles - {summary["ego_id"]}) >= 3


def test_steps_csv_is_sumos_state_of_the_ego(s2_run):
    """Every steps.csv row is the ego as SUMO's own fcd output has it at that time."""
    ego = s2_run.summary["ego_id"]
    fcd = {}
    for step in etree.parse(str(s2_run.out / "fcd.xml")).iter("timestep"):
        for v in step.iter("vehicle"):
            if v.get("id") == ego:
                fcd[round(float(step.get("time")), 3)] = (float(v.get("x")), float(v.get("y")), float(v.get("speed")))
    _, steps = rows(s2_run.out / "steps.csv")
    assert len(steps) > 50
    for r in steps:
        x, y, speed = fcd[round(float(r["time"]), 3)]
        assert float(r["sumo_front_x"]) == pytest.approx(x, abs=1e-2)
        assert float(r["sumo_front_y"]) == pytest.approx(y, abs=1e-2)
        assert float(r["speed"]) == pytest.approx(speed, abs=1e-2)
        assert float(r["position_error"]) == pytest.approx(0.0, abs=1e-6)


def probe_modes(tmp_path: Path, planner: str) -> dict:
    result = subprocess.run([sys.executable, str(REPO / "tests" / "sumo_driver_probe.py"),
                             str(EXPERIMENTS / "s2.sumocfg"), planner, str(tmp_path / planner)],
                            capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


def test_the_ego_keeps_sumos_speed_mode_and_lane_change_mode(tmp_path):
    released = probe_modes(tmp_path, "sumo")
    assert released["outcome"] == "reached" and released["reads"] == released["steps"] + 1
    # SUMO's defaults for every vehicle: all speed checks on (31), lane changing by LC2013's rules (1621)
    assert released["modes"] == [[31, 1621]]
    driven = probe_modes(tmp_path, "cvel")
    assert driven["modes"] == [[0, 0]]


def test_sumo_vtype_gives_the_ego_another_driver(tmp_path, s2_run):
    (tmp_path / "idm.add.xml").write_text(IDM_TYPE)
    config = (EXPERIMENTS / "s2.sumocfg").read_text()
    config = config.replace('value="../', f'value="{EXPERIMENTS.parent}/').replace(
        "</input>", '    <additional-files value="idm.add.xml"/>\n    </input>')
    (tmp_path / "s2_idm.sumocfg").write_text(config)
    idm = igp2_run(tmp_path / "idm", str(tmp_path / "s2_idm.sumocfg"), "--planner", "sumo",
                   "--set", "bridge.sumo_vtype=idm")
    assert idm.returncode == 0, idm.stderr
    assert idm.summary["outcome"] == "reached" and idm.summary["sumo_driver"] == {"vtype": "idm"}
    assert s2_run.summary["sumo_driver"]["vtype"] != "idm"
    assert idm.summary["driving_time_s"] != s2_run.summary["driving_time_s"]

    unknown = igp2_run(tmp_path / "unknown", str(tmp_path / "s2_idm.sumocfg"), "--planner", "sumo",
                       "--set", "bridge.sumo_vtype=krauss2")
    assert unknown.returncode == 2
    assert len(unknown.stderr.strip().splitlines()) == 1 and "'krauss2'" in unknown.stderr

    other = igp2_run(tmp_path / "other", str(EXPERIMENTS / "s2.sumocfg"), "--planner", "cvel",
                     "--set", "bridge.sumo_vtype=idm")
    assert other.returncode == 2 and "--planner sumo" in other.stderr
    assert len(other.stderr.strip().splitlines()) == 1


def test_a_sweep_and_its_report_put_sumo_beside_the_planners(tmp_path):
    (tmp_path / "ref.toml").write_text(f'name = "ref"\nconfigs = ["{EXPERIMENTS / "s2.sumocfg"}"]\n'
                                       'planners = ["cvel", "sumo"]\ninstances = {start = 1, stop = 2}\n'
                                       'seeds = [0]\n')
    cli = [sys.executable, "-m", "igp2_sumo.cli"]
    sweep = subprocess.run([*cli, "sweep", "ref.toml", "--out", "results.csv"], capture_output=True, text=True,
                           cwd=tmp_path)
    assert sweep.returncode == 0, sweep.stderr
    _, results = rows(tmp_path / "results.csv")
    assert sorted((r["planner"], r["outcome"]) for r in results) == [("cvel", "reached"), ("sumo", "reached")]
    report = subprocess.run([*cli, "report", "results.csv", "--out", "report"], capture_output=True, text=True,
                            cwd=tmp_path)
    assert report.returncode == 0, report.stderr
    summary = (tmp_path / "report" / "summary.md").read_text()
    table = summary[summary.index("## Driving time"):summary.index("## Outcomes")]
    lines = [line for line in table.splitlines() if line.startswith("| CVel |") or line.startswith("| SUMO driver |")]
    assert [line.split("|")[1].strip() for line in lines][:2] == ["CVel", "SUMO driver"]
