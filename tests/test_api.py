"""The Python API (igp2_sumo.api): `run` gives what `igp2-sumo run` gives for the same arguments,
also several times from one process and on a network; bad input raises the CLI's one line;
the README's example runs as written; `sweep` and `load_results` agree with the sweep's CSV."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

import igp2_sumo
from igp2_sumo.experiments.results import read_results

REPO = Path(__file__).resolve().parents[1]
#: summary.json entries that depend on the wall clock or the output folder, not on the run.
VOLATILE = {"wall_time_s", "real_time_factor", "out_dir", "planning_time_s", "timing_ms_per_step", "sumo_command"}


def cli(*args, cwd=REPO) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "igp2_sumo.cli", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=600)


def stable(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in VOLATILE}


def test_run_gives_the_cli_summary_steps_and_goals(tmp_path):
    """IGP2 on S2 instance 1 with an override: the same summary (but timings), steps.csv and goals.csv."""
    done = cli("run", REPO / "experiments/s2.sumocfg", "--planner", "igp2", "--instance", "1", "--seed", "2",
               "--set", "mcts.simulations=20", "--out", tmp_path / "cli")
    assert done.returncode in (0, 1), done.stderr
    result = igp2_sumo.run(REPO / "experiments/s2.sumocfg", planner="igp2", instance=1, seed=2,
                           params={"mcts.simulations": 20}, out=tmp_path / "api")
    expected = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert stable(result.summary) == stable(expected)
    assert result.summary["parameters"]["planner"]["mcts"]["simulations"] == 20
    assert (tmp_path / "api" / "steps.csv").read_bytes() == (tmp_path / "cli" / "steps.csv").read_bytes()
    assert (tmp_path / "api" / "goals.csv").read_bytes() == (tmp_path / "cli" / "goals.csv").read_bytes()
    assert result.out_dir == tmp_path / "api"
    assert len(result.steps) == result.summary["steps"]
    assert set(result.goals.vehicle) >= {"V1"} and result.goals.probability.between(0, 1).all()


def test_run_on_a_network_twice_in_one_process(tmp_path):
    """`net=` draws the route as `run --net` does; two calls in one process both run (own processes)."""
    net = REPO / "networks/town1/town1.net.xml"
    done = cli("run", "--net", net, "--route-seed", "4", "--planner", "cvel", "--max-time", "8",
               "--out", tmp_path / "cli")
    assert done.returncode in (0, 1), done.stderr
    first = igp2_sumo.run(net=net, route_seed=4, planner="cvel", max_time=8, out=tmp_path / "api")
    other = igp2_sumo.run(net=net, route_seed=5, planner="cvel", max_time=8, out=tmp_path / "api5")
    expected = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert stable({**first.summary, "config": ""}) == stable({**expected, "config": ""})
    assert first.steps.equals(igp2_sumo.read_run(tmp_path / "cli").steps)
    assert first.summary["route"]["length_m"] >= 300 and other.summary["route"]["edges"] != \
        first.summary["route"]["edges"]


@pytest.mark.parametrize("kwargs, cli_args", [
    ({"planner": "igp3"}, ["--planner", "igp3"]),
    ({"params": {"mcts.simulations": 0}}, ["--set", "mcts.simulations=0"]),
    ({"params": {"bridge.obsrvation_radius": 60}}, ["--set", "bridge.obsrvation_radius=60"]),
    ({"seed": -1}, ["--seed", "-1"]),
])
def test_bad_input_raises_the_cli_line(tmp_path, kwargs, cli_args):
    done = cli("run", REPO / "experiments/s1.sumocfg", *cli_args, "--out", tmp_path / "cli")
    assert done.returncode == 2
    line = done.stderr.strip().splitlines()[-1].removeprefix("igp2-sumo: error: ")
    with pytest.raises(igp2_sumo.RunInputError) as caught:
        igp2_sumo.run(REPO / "experiments/s1.sumocfg", out=tmp_path / "api", **kwargs)
    assert str(caught.value) == line
    assert "\n" not in line


def readme_block(heading: str) -> str:
    """The first ```python block of the README section under `heading`."""
    text = (REPO / "README.md").read_text()
    section = text.split(f"\n{heading}\n", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_readme_example_runs_and_sweep_results_match_the_csv(tmp_path, monkeypatch):
    for folder in ("experiments", "networks", "routes"):
        (tmp_path / folder).symlink_to(REPO / folder)
    (tmp_path / "example.py").write_text(readme_block("## Python API"))
    done = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert re.match(r"igp2 reached \d+\.\d s top speed \d+\.\d m/s", lines[0]) and lines[1].startswith("cons ")
    assert "refused: mcts.simulations: must be >= 1" in done.stdout
    csv = tmp_path / "runs/api-example/s1.csv"
    table = igp2_sumo.load_results(csv)
    rows = read_results(csv).rows
    assert len(table) == len(rows) == 4
    assert sorted(set(table.planner)) == ["cvel", "igp2"] and sorted(set(table.instance)) == [1, 2]
    assert list(table.driving_time_s) == [float(r["driving_time_s"]) for r in rows]
    # the same sweep again from the API: every run is in the CSV already, nothing runs
    monkeypatch.chdir(tmp_path)
    again = igp2_sumo.sweep({"configs": ["experiments/s1.sumocfg"], "planners": ["igp2", "cvel"],
                             "instances": [1, 2]}, out=csv)
    assert (again.total, again.skipped, again.ran) == (4, 4, 0)
    assert again.results.equals(table)
