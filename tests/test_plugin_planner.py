"""Your own planner by name: `--planner file.py:factory` / `module:factory` in runs and sweeps.

Real SUMO runs in subprocesses with the planners of examples/ (written against the public
API only), and the one-line errors of a factory that raises, returns no agent or cannot be
imported."""

from __future__ import annotations

import csv
import json
import os
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
IDM = "examples/idm_follower.py:make_planner"
GAP = "examples/gap_acceptance.py:make_planner"


def cli(*args, cwd=REPO, env=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "igp2_sumo.cli", *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=600, env={**os.environ, **(env or {})})


def steps(folder: Path) -> list[dict]:
    with open(folder / "steps.csv") as handle:
        return list(csv.DictReader(handle))


def readme_commands(heading: str) -> list[list[str]]:
    """The commands of the first ```sh block of the README section under `heading` (comments dropped)."""
    section = (REPO / "README.md").read_text().split(f"\n{heading}\n", 1)[1]
    block = section.split("```sh\n", 1)[1].split("```", 1)[0]
    return [shlex.split(line.split("#", 1)[0]) for line in block.splitlines() if line.strip()]


def test_example_planner_runs_by_file_name(tmp_path):
    command = readme_commands("## Your own planner")[0]     # the README's own example
    assert command[:2] == ["igp2-sumo", "run"] and GAP in command
    done = cli(*command[1:], "--out", tmp_path / "run")
    assert done.returncode == 0, done.stderr
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["planner"] == GAP and summary["outcome"] == "reached"
    assert {row["macro_action"] for row in steps(tmp_path / "run")} == {"GapAcceptance"}
    assert summary["planning_time_s"]["max"] > 0     # the PlanningReports' planning_time, at 1 Hz
    # the same planner as module:function from the Python path gives the same drive
    again = cli("run", "experiments/s2.sumocfg", "--planner", "gap_acceptance:make_planner", "--instance", "1",
                "--out", tmp_path / "module", env={"PYTHONPATH": str(REPO / "examples")})
    assert again.returncode == 0, again.stderr
    assert [r["x"] for r in steps(tmp_path / "module")] == [r["x"] for r in steps(tmp_path / "run")]


def test_two_instance_sweep_names_the_planner_as_given(tmp_path):
    (tmp_path / "examples").symlink_to(REPO / "examples")
    toml = tmp_path / "mine.toml"
    toml.write_text(f'configs = [{{path = "{REPO / "experiments/s3.sumocfg"}", scenario = "s3"}}]\n'
                    f'planners = ["{IDM}", "cons"]\ninstances = [1, 2]\n')
    done = cli("sweep", toml, "--workers", "2", "--out", tmp_path / "r.csv", "--artifacts", tmp_path / "art",
               cwd=REPO)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "r.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert sorted((r["planner"], r["instance"]) for r in rows) == [("cons", "1"), ("cons", "2"), (IDM, "1"),
                                                                    (IDM, "2")]
    assert all(r["outcome"] != "error" for r in rows), rows
    mine = [r for r in rows if r["planner"] == IDM]
    assert all(float(r["planning_time_mean_s"]) > 0 for r in mine)
    folders = sorted(p.name for p in (tmp_path / "art").iterdir() if "idm" in p.name)
    assert folders == [f"s3__examples-idm_follower.py-make_planner__i{k}__s0__{rows[0]['param_hash']}"
                       for k in (1, 2)]
    assert {r["macro_action"] for r in steps(tmp_path / "art" / folders[0])} == {"IDM"}
    report = cli("report", tmp_path / "r.csv", "--out", tmp_path / "report")
    assert report.returncode == 0, report.stderr
    assert IDM in (tmp_path / "report" / "summary.md").read_text()


FACTORIES = '''
class NoStep:
    pass

def raises(planner, road_map, ego_state, goal, params, seed):
    raise ValueError("this planner needs a map\\nof two lines")

def no_step(planner, road_map, ego_state, goal, params, seed):
    return NoStep()
'''


@pytest.mark.parametrize("name, message", [
    ("raises", "ValueError: this planner needs a map of two lines, raised by planner factory '{spec}'"),
    ("no_step", "planner factory '{spec}' returned NoStep, which has no step(frame, dt) method"),
    ("missing", "planner factory '{spec}': {path} has no function 'missing'"),
])
def test_broken_factory_is_one_line_naming_it(tmp_path, name, message):
    path = tmp_path / "factories.py"
    path.write_text(FACTORIES)
    spec = f"{path}:{name}"
    done = cli("run", "experiments/s1.sumocfg", "--planner", spec, "--out", tmp_path / "run")
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("igp2-sumo: error: ")
    assert message.format(spec=spec, path=path) in lines[0]


def test_factory_file_that_does_not_import_or_exist(tmp_path):
    broken = tmp_path / "broken.py"
    broken.write_text("def make(:\n")
    done = cli("run", "experiments/s1.sumocfg", "--planner", f"{broken}:make", "--out", tmp_path / "run")
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1
    assert f"cannot import planner factory '{broken}:make': SyntaxError" in done.stderr
    assert not (tmp_path / "run").exists()       # refused before SUMO started
    toml = tmp_path / "e.toml"
    toml.write_text(f'configs = ["{REPO / "experiments/s1.sumocfg"}"]\nplanners = ["nowhere.py:make"]\n')
    done = cli("sweep", toml, "--out", tmp_path / "r.csv")
    assert done.returncode == 2
    assert done.stderr.strip() == (f"igp2-sumo: error: {toml}: planners: {tmp_path / 'nowhere.py'}: "
                                   f"planner factory file not found ('{tmp_path / 'nowhere.py'}:make')")


def test_sweep_records_a_factory_failure_and_goes_on(tmp_path):
    (tmp_path / "factories.py").write_text(FACTORIES)
    toml = tmp_path / "e.toml"
    toml.write_text(f'configs = [{{path = "{REPO / "experiments/s1.sumocfg"}", scenario = "s1"}}]\n'
                    f'planners = ["factories.py:no_step", "cvel"]\ninstances = [1]\n')
    done = cli("sweep", toml, "--workers", "1", "--out", tmp_path / "r.csv")
    assert done.returncode == 1
    with open(tmp_path / "r.csv") as handle:
        rows = {r["planner"]: r for r in csv.DictReader(handle)}
    assert rows["cvel"]["outcome"] == "reached"
    assert rows["factories.py:no_step"]["outcome"] == "error"
    assert "returned NoStep, which has no step(frame, dt) method" in rows["factories.py:no_step"]["error"]
