"""`igp2-sumo report` on results CSVs written here: the sweep's reading rules, rates that add up, figures that say
how many runs each number is over.

The CLI runs as a subprocess (`igp2-sumo report ...`); the figures are checked through the
matplotlib Figure the plot functions return, drawn from the CSVs the report writes beside them.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from igp2_sumo.experiments import report
from igp2_sumo.experiments.results import OUTCOMES, RESULT_COLUMNS, format_row, run_dir_name

REPO = Path(__file__).resolve().parents[1]
CLI = Path(sys.executable).with_name("igp2-sumo")

pytestmark = pytest.mark.timeout(120)


def result(scenario="s1", planner="igp2", instance=1, outcome="reached", driving_time=10.0, **extra) -> dict:
    """One results row as the sweep writes it."""
    return {"experiment": "t", "config": f"{scenario}.sumocfg", "scenario": scenario, "planner": planner,
            "instance": instance, "seed": 0, "param_hash": "abc", "outcome": outcome,
            "driving_time_s": "" if driving_time is None else f"{driving_time:.3f}",
            "collision": outcome == "collision", "error": "" if outcome == "reached" else outcome, "steps": 100,
            "wall_time_s": 1.0, "planning_time_mean_s": 0.1, "planning_time_max_s": 0.2, "host": "h"} | extra


def write_results(path: Path, rows, tail: str = "") -> Path:
    path.write_text(",".join(RESULT_COLUMNS) + "\n" + "".join(format_row(r) for r in rows) + tail)
    return path


def cli(*args, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(CLI), *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=100)


def outcomes_of(folder: Path) -> pd.DataFrame:
    return pd.read_csv(folder / "outcomes.csv").set_index(["scenario", "planner"])


# -- reading by the sweep's rules ------------------------------------------------------------
def test_a_partial_last_line_is_dropped_with_one_warning(tmp_path):
    rows = [result(instance=1, driving_time=9.0), result(instance=2, driving_time=11.0)]
    cut = format_row(result(instance=3, outcome="collision", driving_time=4.0))[:60]   # a write cut by a kill
    results = write_results(tmp_path / "r.csv", rows, tail=cut)
    done = cli("report", results, "--out", tmp_path / "rep", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    warnings = done.stderr.splitlines()
    assert len(warnings) == 1 and "warning" in warnings[0] and "r.csv: line 4 is incomplete" in warnings[0]
    outcomes = outcomes_of(tmp_path / "rep")
    assert outcomes.loc[("s1", "igp2"), "runs"] == 2 and outcomes.loc[("s1", "igp2"), "collision"] == 0
    times = pd.read_csv(tmp_path / "rep" / "driving_times.csv").set_index(["scenario", "planner"])
    assert times.loc[("s1", "igp2"), "mean_s"] == pytest.approx(10.0)


@pytest.mark.parametrize("line, problem", [
    ("this is not a row\n", "1 fields where a results row has 16"),
    ('"' + "x" * 200_000 + '"\n', "not a CSV row (field larger than field limit"),
    (format_row(result(instance=5)).replace(",10.000,", ",fast,"), "driving_time_s 'fast' is not a number"),
    (format_row(result(instance=5)).replace(",reached,", ",crashed,"), "unknown outcome 'crashed'"),
    (format_row(result(instance=5, driving_time=None)), "driving_time_s '' is not a number"),
    (format_row(result(instance=5)).replace(",5,0,abc,", ",one,0,abc,"), "instance 'one' is not an integer"),
], ids=["garbage", "huge-field", "driving-time-text", "unknown-outcome", "no-driving-time", "instance-text"])
def test_a_malformed_row_is_refused_naming_file_and_line(tmp_path, line, problem):
    results = write_results(tmp_path / "r.csv", [result(instance=1), result(instance=2)])
    with open(results, "a") as handle:
        handle.write(line)
        handle.write(format_row(result(instance=3)))
    done = cli("report", results, "--out", tmp_path / "rep", cwd=tmp_path)
    assert done.returncode == 2
    assert done.stderr.splitlines() == [done.stderr.strip()] and "Traceback" not in done.stderr
    assert f"r.csv: line 4: {problem}" in done.stderr
    assert not (tmp_path / "rep").exists()


def test_a_run_that_appears_twice_counts_once_by_its_last_row(tmp_path):
    # As after --retry-errors: the run's error row is replaced by the row of its new run.
    rows = [result(instance=1, outcome="error", driving_time=None), result(instance=2, driving_time=12.0),
            result(instance=1, driving_time=8.0)]
    results = write_results(tmp_path / "r.csv", rows)
    done = cli("report", results, "--out", tmp_path / "rep", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert len(done.stderr.splitlines()) == 1
    assert "1 row was replaced by a later row of the same run" in done.stderr
    assert "line 4 replaces line 2: s1.sumocfg igp2 1 0 abc" in done.stderr
    outcomes = outcomes_of(tmp_path / "rep")
    assert outcomes.loc[("s1", "igp2"), "runs"] == 2 and outcomes.loc[("s1", "igp2"), "error"] == 0
    times = pd.read_csv(tmp_path / "rep" / "driving_times.csv").set_index(["scenario", "planner"])
    assert times.loc[("s1", "igp2"), "mean_s"] == pytest.approx(10.0)


def test_success_collision_and_failure_rates_add_up(tmp_path):
    rows = [result(instance=i, outcome=o, driving_time=5.0 + i) for i, o in enumerate(OUTCOMES, start=1)]
    rows += [result(scenario="s2", instance=i, outcome=o) for i, o in enumerate(("reached", "collision", "stuck"))]
    results = write_results(tmp_path / "r.csv", rows)
    done = cli("report", results, "--out", tmp_path / "rep", cwd=tmp_path)
    assert done.returncode == 0 and done.stderr == ""
    outcomes = outcomes_of(tmp_path / "rep")
    rates = outcomes[["success_rate", "collision_rate", "failure_rate"]].sum(axis=1)
    assert rates.to_numpy() == pytest.approx(1.0, abs=1e-5)
    assert outcomes.loc[("s1", "igp2"), "runs"] == len(OUTCOMES)
    summary = (tmp_path / "rep" / "summary.md").read_text()
    for scenario, runs in (("s1", len(OUTCOMES)), ("s2", 3)):
        cells = next(line for line in summary.splitlines() if line.startswith(f"| {scenario} | IGP2 | {runs} |"))
        percentages = [float(c.strip().rstrip("%")) for c in cells.strip("|").split("|")[3:6]]
        assert sum(percentages) == pytest.approx(100.0), cells


def test_the_sweep_reads_the_csv_by_the_same_rules(tmp_path):
    results = write_results(tmp_path / "r.csv", [result()], tail="garbage\n")
    done = cli("sweep", REPO / "experiments" / "smoke.toml", "--out", results, "--dry-run", cwd=tmp_path)
    assert done.returncode == 2
    assert done.stderr.strip().endswith("r.csv: line 3: 1 fields where a results row has 16; fix or delete the line")


def test_the_results_outcomes_are_the_runs_outcomes():
    from igp2_sumo.experiments.run import OUTCOMES as RUN_OUTCOMES

    assert OUTCOMES == RUN_OUTCOMES


# -- figures ---------------------------------------------------------------------------------
def _overlaps(a, b) -> bool:
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def _legend_covers_a_bar(fig) -> bool:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    bars = [p.get_window_extent(renderer) for ax in fig.axes for p in ax.patches if p.get_height() > 0]
    return any(_overlaps(legend.get_window_extent(renderer), bar) for legend in legends for bar in bars)


def test_driving_time_figure_names_its_axes_and_shows_run_counts(tmp_path):
    rows = []
    for scenario, reached in (("s1", 5), ("s2", 3), ("s3", 0)):
        for planner in ("igp2", "cvel", "cons"):
            rows += [result(scenario, planner, i, "reached" if i <= reached else "timeout", 20.0 + i)
                     for i in range(1, 6)]
    results = write_results(tmp_path / "r.csv", rows)
    done = cli("report", results, "--out", tmp_path / "rep", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    table = pd.read_csv(tmp_path / "rep" / "driving_times.csv")
    fig = report.plot_driving_times(table, tmp_path / "again.png", "t")
    ax = fig.axes[0]
    assert ax.get_xlabel().startswith("scenario") and ax.get_ylabel() == "driving time [s]"
    counts = sorted(t.get_text() for t in ax.texts)
    assert counts == sorted(f"{r.reached}/{r.runs}" for r in table.itertuples()) and "3/5" in counts and "0/5" in counts
    assert not _legend_covers_a_bar(fig)


def test_town_figure_legend_covers_no_bar(tmp_path):
    rows = [result(f"{town}/route_{k:02d}", planner, 0, "reached", 30.0 + (k % 3))
            for town in ("town1", "town2") for k in range(10) for planner in ("igp2", "cons", "sh-cvel")]
    results = write_results(tmp_path / "r.csv", rows)
    done = cli("report", results, "--out", tmp_path / "rep", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    fig = report.plot_towns(pd.read_csv(tmp_path / "rep" / "towns.csv"), tmp_path / "again.png")
    assert sum(len(ax.patches) for ax in fig.axes) == len(rows)
    assert not _legend_covers_a_bar(fig)


def _goal_runs(artifacts: Path, scenario: str, steps: dict[int, int]) -> None:
    """goals.csv of igp2 runs: instance -> planning steps of V1 with both goals (P(true) = 0.1 * step + 0.2)."""
    for instance, count in steps.items():
        run = artifacts / run_dir_name(scenario, "igp2", instance, 0, "abc")
        run.mkdir(parents=True)
        (run / "summary.json").write_text(json.dumps({"ego_depart_time_s": 2.0}))
        lines = ["time,vehicle,goal,goal_x,goal_y,probability,is_true_goal,true_goal_edge,goal_edge"]
        for k in range(count):
            p = 0.1 * k + 0.2
            lines += [f"{2.0 + k:.3f},V1,east,0,0,{p:.6f},true,E,E", f"{2.0 + k:.3f},V1,exit,0,0,{1 - p:.6f},false,E,X"]
        (run / "goals.csv").write_text("\n".join(lines) + "\n")


def test_goal_figure_shows_how_many_runs_each_point_averages(tmp_path):
    steps = {1: 5, 2: 5, 3: 3, 4: 1}   # runs per step: 4, 3, 3, 2, 2: never fewer than half of 4
    artifacts = tmp_path / "artifacts"
    _goal_runs(artifacts, "s1", steps)
    _goal_runs(artifacts, "s2", {1: 3, 2: 3})
    results = write_results(tmp_path / "r.csv", [result("s1", "igp2", i) for i in steps] +
                            [result("s2", "igp2", i) for i in (1, 2)])
    done = cli("report", results, "--artifacts", artifacts, "--out", tmp_path / "rep", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    goals = pd.read_csv(tmp_path / "rep" / "goal_probability.csv")
    s1 = goals[goals["scenario"] == "s1"]
    assert s1["time_s"].tolist() == [0.0, 1.0, 2.0, 3.0, 4.0]
    assert s1["runs"].tolist() == [4, 3, 3, 2, 2] and (s1["of_runs"] == 4).all()
    assert s1["shown"].tolist() == [True, True, True, True, True]
    assert s1["mean_probability"].tolist() == pytest.approx([0.2 + 0.1 * k for k in range(5)])
    # Without run 2: at t = 3 s one of 3 runs remains, so the line stops there.
    shutil.rmtree(artifacts / run_dir_name("s1", "igp2", 2, 0, "abc"))
    done = cli("report", results, "--artifacts", artifacts, "--out", tmp_path / "rep2", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    goals = pd.read_csv(tmp_path / "rep2" / "goal_probability.csv")
    s1 = goals[goals["scenario"] == "s1"]
    assert s1["runs"].tolist() == [3, 2, 2, 1, 1] and s1["shown"].tolist() == [True, True, True, False, False]
    fig = report.plot_goal_probability(goals, tmp_path / "again.png")
    top, bottom = fig.axes
    lines = {line.get_label().split(",")[0]: line for line in top.get_lines()}
    assert list(lines["S1"].get_xdata()) == [0.0, 1.0, 2.0] and list(lines["S2"].get_xdata()) == [0.0, 1.0, 2.0]
    assert lines["S1"].get_label() == "S1, 3 runs"
    counts = {line.get_label(): list(line.get_ydata()) for line in bottom.get_lines()}
    assert counts == {"S1": [3, 2, 2, 1, 1], "S2": [2, 2, 2]}
    assert bottom.get_ylabel() == "runs" and bottom.get_xlabel() == "time since the start [s]"

