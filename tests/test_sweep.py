"""`igp2-sumo sweep` and `report` with real runs: resume, serial = parallel = Dask, kills, errors, report numbers.

The sweeps run CVel and Cons on S2 (a few seconds a run) with a 30 s time limit. Sweeps run in
this process through `cli.main` (the sweep itself never starts SUMO: each run is its own
process) or, where the sweep is to be killed, as a CLI subprocess.
"""

from __future__ import annotations

import csv
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import read_terminal
from igp2_sumo.cli import main
from igp2_sumo.experiments.results import (KEY_COLUMNS, OUTCOME_COLUMNS, RESULT_COLUMNS, ResultsError,
                                           ResultsFile, format_row, read_rows, run_dir_name)
from igp2_sumo.experiments.sweep import load_experiment

REPO = Path(__file__).resolve().parents[1]
S2 = REPO / "experiments" / "s2.sumocfg"
CHILD_MARK = "igp2_sumo.experiments.executors"

pytestmark = pytest.mark.timeout(300)


def experiment(folder: Path, name: str = "t", configs=(str(S2),), planners=("cvel", "cons"), instances="[1, 2]",
               extra: str = "") -> Path:
    path = folder / f"{name}.toml"
    path.write_text(f'name = "{name}"\nconfigs = {json.dumps(list(configs))}\nplanners = {json.dumps(list(planners))}\n'
                    f"instances = {instances}\nmax_time = 30\n{extra}\n")
    return path


def sweep(*args) -> int:
    return main(["sweep", *map(str, args)])


def rows(path: Path) -> pd.DataFrame:
    frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    assert tuple(frame.columns) == RESULT_COLUMNS
    return frame


def by_key(frame: pd.DataFrame, columns=OUTCOME_COLUMNS) -> dict:
    return {tuple(r[c] for c in KEY_COLUMNS): tuple(r[c] for c in columns) for _, r in frame.iterrows()}


def assert_whole_lines(path: Path) -> None:
    text = path.read_text()
    assert text.endswith("\n")
    for fields in csv.reader(text.splitlines()):
        assert len(fields) == len(RESULT_COLUMNS)


def worker_of(parent: int) -> str:
    """The command-line mark of the run worker processes a sweep (or Dask worker) `parent` started."""
    return f"--worker\0{parent}\0"


def children_with(marker: str) -> list[int]:
    """Pids of run worker processes whose command line (NUL-separated) contains `marker`."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                cmdline = Path(f"/proc/{entry}/cmdline").read_bytes().decode(errors="replace")
            except OSError:
                continue
            if CHILD_MARK in cmdline and marker in cmdline:
                found.append(int(entry))
    return found


# -- the experiment file ---------------------------------------------------------------------
@pytest.mark.parametrize("body, message", [
    ("configs = [", "not valid TOML"),
    ('planners = ["cvel"]', "missing 'configs'"),
    ('configs = ["nope.sumocfg"]\nplanners = ["cvel"]', "nope.sumocfg not found"),
    (f'configs = ["{S2}"]\nplanners = ["fast"]', "unknown planner 'fast'"),
    (f'configs = ["{S2}"]\nplanners = ["cvel"]\ninstance = [1]', "unknown key 'instance' (did you mean 'instances'?)"),
    (f'configs = ["{S2}"]\nplanners = ["cvel"]\ninstances = {{start = 5, stop = 5}}', "instances: the range"),
    (f'configs = ["{S2}"]\nplanners = ["cvel"]\ninstances = ["a"]', "instances: expected"),
    (f'configs = ["{S2}"]\nplanners = ["cvel"]\ninstances = {{start = -1, stop = 2}}', "instances: must be >= 0, got -1"),
    (f'configs = ["{S2}"]\nplanners = ["cvel"]\nseeds = [0, -2]', "seeds: must be >= 0, got -2"),
    (f'configs = ["{S2}"]\nplanners = ["cvel"]\nmax_time = -1', "max_time: expected a number > 0"),
    (f'configs = ["{S2}"]\nplanners = ["cvel"]\n[overrides]\nbridge.radius = 3', "unknown parameter 'bridge.radius'"),
    (f'configs = ["{S2}"]\nplanners = ["cvel"]\n[overrides]\nbridge.stuck_time = "soon"', "expected a number"),
])
def test_a_bad_experiment_file_is_one_line_naming_the_file(tmp_path, capsys, body, message):
    path = tmp_path / "bad.toml"
    path.write_text(body + "\n")
    assert sweep(path, "--out", tmp_path / "r.csv") == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert err.startswith("igp2-sumo: error: ") and "bad.toml" in err and message in err, err
    assert not (tmp_path / "r.csv").exists()


def test_a_missing_experiment_file_is_named(tmp_path, capsys):
    assert sweep(tmp_path / "none.toml") == 2
    assert "none.toml: experiment file not found" in capsys.readouterr().err


def test_grid_ranges_and_parameter_hash(tmp_path):
    base = experiment(tmp_path, "a", instances="{start = 1, stop = 4}",
                      extra='seeds = [0, 1]\n[overrides]\nbridge.stuck_time = 20\n"mcts.simulations" = 10')
    exp = load_experiment(base)
    assert exp.instances == (1, 2, 3) and exp.seeds == (0, 1)
    specs = exp.runs()
    assert len(specs) == 2 * 3 * 2 and len({s.key for s in specs}) == len(specs)
    assert [s.instance for s in specs[:4]] == [1, 1, 1, 1]     # instance-major: partial sweeps are balanced
    assert dict(specs[0].overrides) == {"bridge.stuck_time": "20", "mcts.simulations": "10"}
    # Typed and alias-resolved: 20 and 20.0, "mcts." and "planner.mcts.", quoted or nested keys agree.
    same = experiment(tmp_path, "b", instances="[1]",
                      extra='[overrides]\n"bridge.stuck_time" = 20.0\nplanner.mcts.simulations = 10')
    other = experiment(tmp_path, "c", instances="[1]", extra='[overrides]\nbridge.stuck_time = 21')
    no_limit = tmp_path / "d.toml"
    no_limit.write_text(base.read_text().replace("max_time = 30\n", ""))
    assert load_experiment(same).param_hash == exp.param_hash
    assert load_experiment(other).param_hash != exp.param_hash
    assert load_experiment(no_limit).param_hash != exp.param_hash
    assert exp.param_hash == load_experiment(base).param_hash and len(exp.param_hash) == 10
    (tmp_path / "town9").mkdir()
    (tmp_path / "town9" / "route_00.sumocfg").write_text("<configuration/>\n")
    labelled = experiment(tmp_path, "e", configs=["town9/*.sumocfg"], instances="[1]")
    labelled.write_text(labelled.read_text().replace('configs = ["town9/*.sumocfg"]',
                                                     f'configs = ["town9/*.sumocfg", {{path = "{S2}", scenario = "mine"}}]'))
    assert {(s.config, s.scenario) for s in load_experiment(labelled).runs()} == {
        ("town9/route_00.sumocfg", "town9/route_00"), (str(S2), "mine")}
    # Absolute paths are labelled by their file name, with parent folders added where two would
    # clash (town1/route_00 and town2/route_00): their artifact folders stay apart.
    (tmp_path / "town8").mkdir()
    (tmp_path / "town8" / "route_00.sumocfg").write_text("<configuration/>\n")
    clash = [str(tmp_path / "town8" / "route_00.sumocfg"), str(tmp_path / "town9" / "route_00.sumocfg"), str(S2)]
    runs = load_experiment(experiment(tmp_path, "f", configs=clash, instances="[1]")).runs(artifacts=tmp_path / "art")
    assert {s.scenario for s in runs} == {"town8/route_00", "town9/route_00", "s2"}
    assert len({s.artifacts for s in runs}) == len(runs)


# -- results.csv -----------------------------------------------------------------------------
def test_results_file_lines_repair_and_lock(tmp_path):
    path = tmp_path / "r.csv"
    row = {c: "" for c in RESULT_COLUMNS} | {"config": "a.sumocfg", "planner": "cvel", "instance": 1, "seed": 0,
                                             "param_hash": "h", "outcome": "error", "collision": False,
                                             "error": 'bad "thing",\nsecond line'}
    with ResultsFile(path) as results:
        results.append(row)
        with pytest.raises(ResultsError, match="another sweep"):
            ResultsFile(path)
    line = format_row(row)
    assert line.count("\n") == 1 and "bad \"\"thing\"\", second line" in line
    with open(path, "a") as handle:
        handle.write(line[:20])            # a write cut short by a kill
    assert len(read_rows(path)) == 1       # readers ignore the partial line
    with ResultsFile(path) as results:
        assert results.repaired and len(results.rows) == 1
        assert results.done == {("a.sumocfg", "cvel", "1", "0", "h")}
        assert results.drop(results.done) == 1
    assert path.read_text() == ",".join(RESULT_COLUMNS) + "\n"
    (tmp_path / "other.csv").write_text("a,b\n1,2\n")
    with pytest.raises(ResultsError, match="not a sweep results file"):
        ResultsFile(tmp_path / "other.csv")


def cli_sweep(*args, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "igp2_sumo.cli", "sweep", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


def assert_one_line_error(result: subprocess.CompletedProcess, *words: str) -> None:
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("igp2-sumo: error: "), result.stderr
    for word in words:
        assert word in lines[0], lines[0]


@pytest.mark.parametrize("trailing_slash", [False, True])
def test_out_naming_a_folder_is_one_line_and_leaves_no_files(tmp_path, trailing_slash):
    toml = experiment(tmp_path)
    (tmp_path / "results").mkdir()
    before = sorted(tmp_path.rglob("*"))
    out = "results/" if trailing_slash else "results"
    result = cli_sweep(toml, "--out", out, cwd=tmp_path)
    assert_one_line_error(result, "results", "is a folder", "t.csv")
    assert sorted(tmp_path.rglob("*")) == before        # no results.lock, no CSV


def test_a_malformed_scheduler_address_is_one_line(tmp_path):
    pytest.importorskip("distributed")
    toml = experiment(tmp_path)
    result = cli_sweep(toml, "--scheduler", "foo:bar", "--out", tmp_path / "r.csv", cwd=tmp_path)
    assert_one_line_error(result, "foo:bar", "tcp://HOST:PORT")
    assert "Exception ignored" not in result.stderr
    assert not (tmp_path / "r.csv").exists()


def test_dry_run_creates_neither_the_csv_nor_its_lock(tmp_path):
    toml = experiment(tmp_path)
    result = cli_sweep(toml, "--out", tmp_path / "out" / "r.csv", "--dry-run", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "4 runs, 0 already in" in result.stderr and "4 to run (dry run)" in result.stderr
    assert "s2 cvel i1 s0" in result.stderr
    assert not (tmp_path / "out").exists()
    # on an existing CSV the dry run counts its rows and leaves it as it was, a partial last line too
    path = tmp_path / "r.csv"
    row = {c: "" for c in RESULT_COLUMNS} | {"config": str(S2), "planner": "cvel", "instance": 1, "seed": 0,
                                             "param_hash": load_experiment(toml).param_hash, "outcome": "reached",
                                                 "driving_time_s": 9.5, "collision": "false"}
    text = ",".join(RESULT_COLUMNS) + "\n" + format_row(row) + "t,s2"
    path.write_text(text)
    result = cli_sweep(toml, "--out", path, "--dry-run", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "4 runs, 1 already in" in result.stderr and "3 to run (dry run)" in result.stderr
    assert path.read_text() == text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.csv", "t.toml"]


def test_a_second_sweep_through_a_symlink_to_the_same_csv_is_refused(tmp_path):
    toml = experiment(tmp_path)
    real = tmp_path / "data" / "r.csv"
    real.parent.mkdir()
    link = tmp_path / "link.csv"
    link.symlink_to(real)
    with ResultsFile(real):                  # a sweep writing to the file under its own name
        result = cli_sweep(toml, "--out", link, cwd=tmp_path)
    assert_one_line_error(result, "another sweep is writing to this file")
    assert read_rows(real) == []


SLOW_FACTORY = '''
import time
from igp2_sumo.experiments.run import default_agent_factory


def make(*args):
    time.sleep(4)                # the run stays in flight a while
    return default_agent_factory()(*args)
'''


def _slow_sweep(tmp_path: Path, stderr) -> subprocess.Popen:
    factory = tmp_path / "slow.py"
    factory.write_text(SLOW_FACTORY)
    toml = experiment(tmp_path, planners=("cvel",), instances="[1]")
    return subprocess.Popen([sys.executable, "-m", "igp2_sumo.cli", "sweep", str(toml), "--workers", "1", "--out",
                             str(tmp_path / "r.csv"), "--agent-factory", f"{factory}:make"], cwd=tmp_path,
                            stdout=subprocess.DEVNULL, stderr=stderr)


def test_the_progress_bar_moves_on_a_terminal_while_a_run_is_in_flight(tmp_path):
    import fcntl
    import pty
    import struct
    import termios

    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 120, 0, 0))
    process = _slow_sweep(tmp_path, slave)
    os.close(slave)
    output = read_terminal(master)
    os.close(master)
    assert process.wait(timeout=120) == 0
    frames = [f for f in output.decode(errors="replace").replace("\n", "\r").split("\r") if " done, " in f]
    waiting = {f.split("elapsed ")[1].split(",")[0] for f in frames if "0/1 done, 0 failed, 1 left" in f}
    assert len(waiting) >= 2, frames          # elapsed time moved before the run ended
    assert any("1/1 done, 0 failed, 0 left" in f for f in frames), frames


def test_the_progress_bar_off_a_terminal_is_whole_lines(tmp_path):
    process = _slow_sweep(tmp_path, subprocess.PIPE)
    _, err = process.communicate(timeout=120)
    assert process.returncode == 0, err
    text = err.decode()
    assert "\r" not in text and "\x1b" not in text
    lines = [line for line in text.splitlines() if " done, " in line]
    assert "0/1 done, 0 failed, 1 left" in lines[0] and "1/1 done, 0 failed, 0 left" in lines[-1]
    assert len(lines) == 2                     # a line at the start and one at the end, nothing between


# -- local sweeps ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def base(tmp_path_factory):
    """The 2-planner x 2-instance S2 sweep on 2 local workers, with artifacts: (toml, csv, artifacts)."""
    folder = tmp_path_factory.mktemp("sweep")
    toml = experiment(folder)
    out, artifacts = folder / "results.csv", folder / "artifacts"
    assert sweep(toml, "--workers", 2, "--out", out, "--artifacts", artifacts) == 0
    return toml, out, artifacts


def test_local_sweep_writes_a_row_per_run_with_artifacts(base):
    toml, out, artifacts = base
    frame = rows(out)
    assert len(frame) == 4 and len(by_key(frame)) == 4
    assert set(frame["planner"]) == {"cvel", "cons"} and set(frame["instance"]) == {"1", "2"}
    assert set(frame["outcome"]) == {"reached"}, frame[["planner", "instance", "outcome", "error"]]
    assert (frame["experiment"] == "t").all() and (frame["scenario"] == "s2").all()
    assert (frame["host"] == socket.gethostname()).all()
    assert (pd.to_numeric(frame["driving_time_s"]) > 5).all()
    assert (pd.to_numeric(frame["planning_time_mean_s"]) > 0).all()
    assert (pd.to_numeric(frame["planning_time_max_s"]) >= pd.to_numeric(frame["planning_time_mean_s"])).all()
    for r in frame.itertuples():
        run = artifacts / run_dir_name(r.scenario, r.planner, r.instance, r.seed, r.param_hash)
        summary = json.loads((run / "summary.json").read_text())
        assert summary["outcome"] == r.outcome and summary["steps"] == int(r.steps)
        assert (run / "steps.csv").is_file() and (run / "goals.csv").is_file()
    assert_whole_lines(out)


def test_rerun_runs_nothing_and_a_deleted_row_only_that_run(base, tmp_path, capsys):
    toml, out, _ = base
    copy = tmp_path / "results.csv"
    copy.write_text(out.read_text())
    before = copy.read_text()
    assert sweep(toml, "--workers", 2, "--out", copy) == 0
    assert copy.read_text() == before
    assert "ran 0 of 4 runs (4 were done)" in capsys.readouterr().out
    lines = before.splitlines(keepends=True)
    dropped = lines.pop(2)
    copy.write_text("".join(lines))
    assert sweep(toml, "--workers", 2, "--out", copy) == 0
    assert "ran 1 of 4 runs (3 were done)" in capsys.readouterr().out
    again = rows(copy)
    assert len(again) == 4
    assert by_key(again) == by_key(rows(out))
    assert copy.read_text().splitlines()[-1].split(",")[:8] == dropped.rstrip("\n").split(",")[:8]


def test_serial_sweep_gives_the_same_outcomes(base, tmp_path):
    toml, out, _ = base
    serial = tmp_path / "serial.csv"
    assert sweep(toml, "--workers", 1, "--out", serial) == 0
    assert by_key(rows(serial)) == by_key(rows(out))


# -- Dask ------------------------------------------------------------------------------------
def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def dask_cluster(tmp_path):
    """A `dask scheduler` and two `dask worker --nthreads 1` on 127.0.0.1 as processes: (address, worker pids)."""
    pytest.importorskip("distributed")
    from distributed import Client

    dask = [sys.executable, "-m", "dask"]
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    procs = []
    log = open(tmp_path / "dask.log", "w")
    try:
        procs.append(subprocess.Popen([*dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                       "--dashboard-address", ":0"], stdout=log, stderr=log, cwd=tmp_path))
        for _ in range(2):
            procs.append(subprocess.Popen([*dask, "worker", address, "--nthreads", "1", "--no-nanny",
                                           "--dashboard-address", ":0", "--host", "127.0.0.1"],
                                          stdout=log, stderr=log, cwd=tmp_path))
        deadline = time.monotonic() + 60
        while True:
            try:
                with Client(address, timeout="5s") as client:
                    client.wait_for_workers(2, timeout=60)
                break
            except OSError:
                if time.monotonic() > deadline or any(p.poll() is not None for p in procs):
                    pytest.fail(f"the Dask cluster did not start: {(tmp_path / 'dask.log').read_text()[-2000:]}")
                time.sleep(0.5)
        yield address, [p.pid for p in procs[1:]]
    finally:
        for proc in reversed(procs):
            proc.terminate()
        for proc in procs:
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        log.close()


def test_dask_cluster_gives_the_same_rows(base, dask_cluster, tmp_path):
    toml, out, _ = base
    address, _ = dask_cluster
    results = tmp_path / "dask.csv"
    assert sweep(toml, "--scheduler", address, "--out", results) == 0
    frame = rows(results)
    assert len(frame) == 4
    assert by_key(frame) == by_key(rows(out))
    assert_whole_lines(results)


def _parent(pid: int) -> int:
    try:
        return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
    except (OSError, ValueError, IndexError):
        return -1


def test_a_sigkilled_dask_worker_loses_no_run(base, dask_cluster, tmp_path):
    toml, out, _ = base
    address, workers = dask_cluster
    results, artifacts = tmp_path / "r.csv", tmp_path / "dask-killed"
    proc = subprocess.Popen([sys.executable, "-m", "igp2_sumo.cli", "sweep", str(toml), "--scheduler", address,
                             "--out", str(results), "--artifacts", str(artifacts)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path)
    try:
        def running_on_a_worker():
            return [pid for worker in workers for pid in children_with(worker_of(worker))]
        victim = _parent(_wait_for(running_on_a_worker, 60, "a run on a Dask worker")[0])
        os.kill(victim, signal.SIGKILL)      # the scheduler gives its task to the other worker
        stdout, stderr = proc.communicate(timeout=180)
    finally:
        proc.kill()
    assert proc.returncode == 0, stderr
    frame = rows(results)
    assert len(frame) == 4 and by_key(frame) == by_key(rows(out))
    assert_whole_lines(results)


def test_unreachable_scheduler_is_one_line():
    pytest.importorskip("distributed")
    from igp2_sumo.experiments.executors import DaskExecutor, ExecutorError

    address = f"tcp://127.0.0.1:{_free_port()}"
    with pytest.raises(ExecutorError, match=f"cannot connect to the Dask scheduler at {address}"):
        DaskExecutor(address, connect_timeout=1.0)


# -- kills -----------------------------------------------------------------------------------
def _start_sweep(toml: Path, out: Path, artifacts: Path, cwd: Path) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "igp2_sumo.cli", "sweep", str(toml), "--workers", "2",
                             "--out", str(out), "--artifacts", str(artifacts)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)


def _wait_for(condition, timeout: float, what: str):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    pytest.fail(f"timed out waiting for {what}")


def test_a_sigkilled_run_process_is_run_again(base, tmp_path):
    toml, out, _ = base
    results, artifacts = tmp_path / "r.csv", tmp_path / "killed-run"
    proc = _start_sweep(toml, results, artifacts, tmp_path)
    try:
        victim = _wait_for(lambda: children_with(worker_of(proc.pid)), 60, "a run process")[0]
        time.sleep(0.5)          # mid-run (its first): the worker has imported and started SUMO
        os.kill(victim, signal.SIGKILL)
        stdout, stderr = proc.communicate(timeout=180)
    finally:
        proc.kill()
    assert proc.returncode == 0, stderr
    assert "killed by SIGKILL; starting it again" in stderr
    frame = rows(results)
    assert len(frame) == 4 and by_key(frame) == by_key(rows(out))
    assert_whole_lines(results)


def test_a_sigkilled_sweep_resumes_without_duplicates_or_partial_lines(base, tmp_path):
    toml, out, _ = base
    results, artifacts = tmp_path / "r.csv", tmp_path / "killed-sweep"
    proc = _start_sweep(toml, results, artifacts, tmp_path)
    try:
        _wait_for(lambda: results.exists() and len(results.read_text().splitlines()) >= 2, 120, "the first row")
        proc.send_signal(signal.SIGKILL)
        proc.communicate(timeout=30)
    finally:
        proc.kill()
    # Its run processes notice that their parent is gone and exit.
    _wait_for(lambda: not children_with(worker_of(proc.pid)), 10, "orphaned runs to exit")
    done = len(results.read_text().splitlines()) - 1
    assert 1 <= done < 4
    with open(results, "a") as handle:
        handle.write("t,/cut/short,s2,cvel,")   # as if the kill had cut a write in half
    proc = _start_sweep(toml, results, artifacts, tmp_path)
    stdout, stderr = proc.communicate(timeout=180)
    assert proc.returncode == 0, stderr
    assert "dropped a partial last line" in stderr
    assert f"ran {4 - done} of 4 runs ({done} were done)" in stdout
    frame = rows(results)
    assert len(frame) == 4 and by_key(frame) == by_key(rows(out))
    assert_whole_lines(results)


# -- errors ----------------------------------------------------------------------------------
FACTORY = '''
import time
from igp2_sumo.experiments.run import default_agent_factory


def make(planner, *args):
    if planner == "cons":
        raise RuntimeError("boom from the test factory")
    if planner == "cvel-avg":
        time.sleep(600)          # hangs past the sweep's timeout
    return default_agent_factory()(planner, *args)
'''


def test_failing_runs_are_error_rows_and_the_others_run(tmp_path, capsys):
    broken = tmp_path / "broken.sumocfg"
    broken.write_text('<configuration><input><net-file value="missing.net.xml"/>'
                      '<route-files value="missing.rou.xml"/></input></configuration>\n')
    factory = tmp_path / "factory.py"
    factory.write_text(FACTORY)
    toml = experiment(tmp_path, configs=(str(S2), "broken.sumocfg"), planners=("cvel", "cons", "cvel-avg"),
                      instances="[1]")
    results = tmp_path / "r.csv"
    assert sweep(toml, "--workers", 2, "--out", results, "--timeout", 30,
                 "--agent-factory", f"{factory}:make") == 1
    err = capsys.readouterr().err
    frame = rows(results).set_index(["scenario", "planner"])
    assert len(frame) == 6
    assert frame.loc[("s2", "cvel"), "outcome"] == "reached"
    assert frame.loc[("s2", "cons"), "outcome"] == "error"
    assert "RuntimeError: boom from the test factory" in frame.loc[("s2", "cons"), "error"]
    assert frame.loc[("s2", "cvel-avg"), "outcome"] == "error"
    assert "timed out after 30 s" in frame.loc[("s2", "cvel-avg"), "error"]
    for planner in ("cvel", "cons", "cvel-avg"):
        assert frame.loc[("broken", planner), "outcome"] == "error"
        assert "missing.net.xml" in frame.loc[("broken", planner), "error"]
    assert "error: s2 cons i1 s0: RuntimeError: boom" in err
    assert_whole_lines(results)
    # Errors count as done; --retry-errors runs them again and replaces their rows.
    assert sweep(toml, "--out", results, "--dry-run") == 0
    assert "0 to run" in capsys.readouterr().err
    assert sweep(toml, "--workers", 2, "--out", results, "--retry-errors", "--timeout", 30) == 1
    again = rows(results).set_index(["scenario", "planner"])
    assert len(again) == 6
    assert again.loc[("s2", "cons"), "outcome"] == "reached"    # the default agent this time
    assert again.loc[("broken", "cvel"), "outcome"] == "error"


# -- report ----------------------------------------------------------------------------------
def _synthetic(folder: Path) -> tuple[Path, Path]:
    """A results CSV with known numbers, and artifacts with goals.csv for the igp2 runs of s1 / s1_occluded."""
    rng = np.random.default_rng(3)
    records = []
    for scenario in ("s1", "s1_occluded", "s2", "s3_irrational", "town1/route_00", "town1/route_01"):
        for planner in ("igp2", "cons"):
            for instance in range(1, 6):
                outcome = "reached"
                if scenario == "s3_irrational" and planner == "cons" and instance <= 2:
                    outcome = "collision"
                if scenario == "s2" and instance == 5:
                    outcome = ("stuck", "timeout")[planner == "cons"]
                if scenario == "town1/route_01" and planner == "cons":
                    outcome = "off_route"
                records.append({"experiment": "syn", "config": f"{scenario}.sumocfg", "scenario": scenario,
                                "planner": planner, "instance": instance, "seed": 0, "param_hash": "abc",
                                "outcome": outcome, "driving_time_s": f"{rng.uniform(5, 15):.3f}",
                                "collision": outcome == "collision", "error": "" if outcome == "reached" else "x",
                                "steps": 100, "wall_time_s": 1.0, "planning_time_mean_s": 0.1,
                                "planning_time_max_s": 0.2, "host": "h"})
    results = folder / "results.csv"
    with ResultsFile(results) as out:
        for record in records:
            out.append(record)
    artifacts = folder / "artifacts"
    for scenario in ("s1", "s1_occluded"):
        for instance in (1, 2):
            run = artifacts / run_dir_name(scenario, "igp2", instance, 0, "abc")
            run.mkdir(parents=True)
            (run / "summary.json").write_text(json.dumps({"ego_depart_time_s": 0.5}))
            lines = ["time,vehicle,goal,goal_x,goal_y,probability,is_true_goal,true_goal_edge,goal_edge"]
            for k in range(4):
                p = 0.5 + 0.1 * k * instance
                lines += [f"{0.5 + k:.3f},V1,east,0,0,{p:.6f},true,E,E",
                          f"{0.5 + k:.3f},V1,exit,0,0,{1 - p:.6f},false,E,X",
                          f"{0.5 + k:.3f},V2,east,0,0,0.1,true,E,E"]
            # The exit is passed: only 'east' is left, so the series ends (the paper's initial goals).
            lines += ["4.500,V1,east,0,0,1.0,true,E,E"]
            (run / "goals.csv").write_text("\n".join(lines) + "\n")
    return results, artifacts


def test_report_tables_match_pandas_and_figures_are_written(tmp_path, capsys):
    results, artifacts = _synthetic(tmp_path)
    out = tmp_path / "report"
    assert main(["report", str(results), "--artifacts", str(artifacts), "--out", str(out)]) == 0
    for name in ("summary.md", "driving_times.csv", "outcomes.csv", "towns.csv", "goal_probability.csv",
                 "driving_times.png", "goal_probability.png", "town_driving_times.png"):
        assert (out / name).is_file(), name
    for png in out.glob("*.png"):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    raw = pd.read_csv(results)
    reached = raw[raw["outcome"] == "reached"]
    expected = reached.groupby(["scenario", "planner"])["driving_time_s"].agg(["mean", "sem", "count"])
    times = pd.read_csv(out / "driving_times.csv").set_index(["scenario", "planner"])
    summary = (out / "summary.md").read_text()
    for (scenario, planner), r in expected.iterrows():
        if "/" in scenario:
            continue
        assert times.loc[(scenario, planner), "mean_s"] == pytest.approx(r["mean"], abs=1e-6)
        assert times.loc[(scenario, planner), "se_s"] == pytest.approx(r["sem"], abs=1e-6)
        assert times.loc[(scenario, planner), "reached"] == r["count"]
        assert f"{r['mean']:.2f} ± {r['sem']:.2f}" in summary
    assert times.loc[("s2", "igp2"), "runs"] == 5 and times.loc[("s2", "igp2"), "reached"] == 4
    assert "| planner | S1 | s1_occluded | S2 | s3_irrational |" in summary
    outcomes = pd.read_csv(out / "outcomes.csv").set_index(["scenario", "planner"])
    assert outcomes.loc[("s3_irrational", "cons"), "collision_rate"] == pytest.approx(0.4)
    assert outcomes.loc[("s2", "cons"), "failure_rate"] == pytest.approx(0.2)
    assert outcomes.loc[("s2", "igp2"), "stuck"] == 1
    assert "## Irrational variants: collision rate" in summary and "| s3_irrational | Cons | 5 | 2 | 40.0% |" in summary
    towns = pd.read_csv(out / "towns.csv").set_index(["route", "planner"])
    route00 = reached[(reached["scenario"] == "town1/route_00") & (reached["planner"] == "igp2")]["driving_time_s"]
    assert towns.loc[("route_00", "igp2"), "mean_s"] == pytest.approx(route00.mean(), abs=1e-6)
    assert towns.loc[("route_01", "cons"), "reached"] == 0
    assert "### town1" in summary and "off_route 5" in summary and "Routes completed: IGP2 2/2, Cons 1/2." in summary
    goals = pd.read_csv(out / "goal_probability.csv")
    s1 = goals[goals["scenario"] == "s1"].set_index("time_s")
    # P(east) at step k is 0.5 + 0.1 k i for instances 1 and 2: the mean is 0.5 + 0.15 k, times from the start.
    assert list(s1.index) == [0.0, 1.0, 2.0, 3.0]
    assert s1["mean_probability"].tolist() == pytest.approx([0.5 + 0.15 * k for k in range(4)])
    assert (s1["runs"] == 2).all() and set(goals["scenario"]) == {"s1", "s1_occluded"}


def test_report_on_a_real_sweep_and_bad_input(base, tmp_path, capsys):
    _, out, artifacts = base
    assert main(["report", str(out), "--artifacts", str(artifacts), "--out", str(tmp_path / "rep")]) == 0
    table = pd.read_csv(tmp_path / "rep" / "driving_times.csv")
    assert set(table["planner"]) == {"cvel", "cons"} and (table["reached"] == 2).all()
    assert (tmp_path / "rep" / "driving_times.png").is_file()
    (tmp_path / "x.csv").write_text("a,b\n")
    assert main(["report", str(tmp_path / "x.csv"), "--out", str(tmp_path / "r2")]) == 2
    assert "not a sweep results file" in capsys.readouterr().err
    assert main(["report", str(tmp_path / "none.csv")]) == 2
    assert "results file not found" in capsys.readouterr().err
