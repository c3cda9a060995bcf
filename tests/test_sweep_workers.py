"""Sweep workers that stay up: runs one after another in one worker process give the same files
as runs each in its own process (`igp2-sumo run`), and a run leaves nothing behind for the next.

The kills, timeouts and crashes of workers are tested with whole sweeps in test_sweep.py.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from igp2_sumo.experiments.executors import LocalExecutor, RunSpec

REPO = Path(__file__).resolve().parents[1]
MAX_TIME = 30.0

pytestmark = pytest.mark.timeout(600)


def spec(config: str, planner: str, instance: int, artifacts: Path) -> RunSpec:
    path = REPO / "experiments" / f"{config}.sumocfg"
    return RunSpec(experiment="w", config=str(path), config_path=str(path), scenario=config, planner=planner,
                   instance=instance, seed=0, param_hash="h", max_time=MAX_TIME, artifacts=str(artifacts))


def run_alone(run: RunSpec, out: Path) -> dict:
    """The same run as `igp2-sumo run` in a process of its own; its summary.json."""
    command = [sys.executable, "-m", "igp2_sumo.cli", "run", run.config_path, "--planner", run.planner,
               "--instance", str(run.instance), "--seed", str(run.seed), "--max-time", f"{MAX_TIME:g}",
               "--out", str(out)]
    subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=300)
    return json.loads((out / "summary.json").read_text())


def test_consecutive_runs_in_one_worker_match_runs_each_in_its_own_process(tmp_path):
    # Different networks, planners and instances one after another, then the first run again:
    # nothing of a run (SUMO's state, the road map, the planner, random generators) reaches the next.
    specs = [spec("s2", "igp2", 1, tmp_path / "a"), spec("s1", "cvel", 2, tmp_path / "b"),
             spec("s3", "cons", 1, tmp_path / "c"), spec("s2", "sumo", 2, tmp_path / "d"),
             spec("s2", "igp2", 1, tmp_path / "e")]
    with LocalExecutor(workers=1) as executor:
        rows = {Path(s.artifacts).name: row for s, row in executor.run(specs)}
        assert executor.children.started == 1           # every run in the same worker process
    assert rows["a"]["outcome"] == "reached" and rows["a"]["steps"] > 0
    same_run = [(tmp_path / name / "steps.csv").read_bytes() for name in ("a", "e")]
    assert same_run[0] == same_run[1]
    assert (tmp_path / "a" / "goals.csv").read_bytes() == (tmp_path / "e" / "goals.csv").read_bytes()
    for run in specs[:4]:
        name = Path(run.artifacts).name
        alone = run_alone(run, tmp_path / f"alone-{name}")
        row = rows[name]
        assert (row["outcome"], row["driving_time_s"], row["steps"]) == (
            alone["outcome"], f"{alone['driving_time_s']:.3f}", alone["steps"]), name
        for table in ("steps.csv", "goals.csv"):
            assert (tmp_path / name / table).read_bytes() == (tmp_path / f"alone-{name}" / table).read_bytes(), \
                (name, table)


def test_runs_compute_only_the_outputs_somebody_keeps(tmp_path, capsys):
    from igp2_sumo.cli import main
    from igp2_sumo.experiments.sweep import load_experiment

    def toml(name: str, extra: str) -> Path:
        path = tmp_path / f"{name}.toml"
        path.write_text(f'name = "{name}"\nconfigs = ["{REPO / "experiments" / "s2.sumocfg"}"]\n'
                        f'planners = ["igp2"]\ninstances = [1]\nmax_time = {MAX_TIME:g}\n{extra}\n')
        return path

    plain = load_experiment(toml("plain", ""))
    assert [s.outputs for s in plain.runs()] == [()]                      # no --artifacts: nobody keeps them
    assert [s.outputs for s in plain.runs(artifacts=tmp_path)] == [("explanations", "sumo")]
    # An experiment that names its outputs gets those, kept or not; here none, with artifacts.
    lean = toml("lean", "outputs = []")
    assert [s.outputs for s in load_experiment(lean).runs()] == [()]
    assert main(["sweep", str(lean), "--out", str(tmp_path / "lean.csv"), "--artifacts", str(tmp_path / "la")]) == 0
    assert main(["sweep", str(toml("full", "")), "--out", str(tmp_path / "full.csv"),
                 "--artifacts", str(tmp_path / "fa")]) == 0
    (lean_dir,), (full_dir,) = (tmp_path / "la").iterdir(), (tmp_path / "fa").iterdir()
    for name in ("explanations.jsonl", "explanations.md", "fcd.xml", "tripinfo.xml"):
        assert (full_dir / name).is_file() and not (lean_dir / name).exists(), name
    for name in ("steps.csv", "goals.csv"):
        assert (lean_dir / name).read_bytes() == (full_dir / name).read_bytes(), name
    lean_row, full_row = (json.loads((d / "summary.json").read_text()) for d in (lean_dir, full_dir))
    assert lean_row["outcome"] == full_row["outcome"] == "reached"
    assert lean_row["steps"] == full_row["steps"] and lean_row["driving_time_s"] == full_row["driving_time_s"]
    capsys.readouterr()
    bad = toml("bad", 'outputs = ["fcd"]')
    assert main(["sweep", str(bad), "--out", str(tmp_path / "bad.csv")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "bad.toml" in err and "unknown output 'fcd'" in err, err


def test_a_worker_keeps_a_road_map_until_its_network_file_changes(tmp_path, monkeypatch):
    import os
    import shutil

    from igp2_sumo.experiments import run

    monkeypatch.setattr(run, "_road_maps", None)
    net = tmp_path / "s2.net.xml"
    shutil.copy(REPO / "networks" / "s2" / "s2.net.xml", net)
    assert run.load_road_map(net) is not run.load_road_map(net)      # not kept outside a worker
    run.keep_road_maps()
    first = run.load_road_map(net)
    assert run.load_road_map(net) is first
    stat = net.stat()
    os.utime(net, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000_000))   # the file was rewritten
    again = run.load_road_map(net)
    assert again is not first and run.load_road_map(net) is again
    assert sorted(again.lanes) == sorted(first.lanes)
