"""Explanations of predictions and decisions (explanations.jsonl/.md, `igp2-sumo explain`).

S2 is driven by IGP2 once in a subprocess of the CLI (libsumo allows one simulation per
process); the tests compare what the explanations say with the run's own records: goals.csv
(goal probabilities per planning step), steps.csv (the macro action the ego executed) and
fcd.xml (what V1 actually did).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from lxml import etree

REPO = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "igp2_sumo.cli"]


def cli(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run([*CLI, *args], cwd=REPO, capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def s2(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("explain") / "s2-igp2"
    result = cli("run", str(REPO / "experiments" / "s2.sumocfg"), "--planner", "igp2", "--out", str(out))
    assert result.returncode in (0, 1), result.stderr
    assert (out / "explanations.jsonl").exists(), result.stderr
    return out


def records(run: Path) -> list[dict]:
    return [json.loads(line) for line in (run / "explanations.jsonl").read_text().splitlines() if line.strip()]


def test_one_record_and_one_markdown_section_per_planning_step(s2):
    recs = records(s2)
    goals = pd.read_csv(s2 / "goals.csv")
    assert [r["time"] for r in recs] == sorted(goals["time"].unique().tolist())
    md = (s2 / "explanations.md").read_text()
    assert len(re.findall(r"^## t = ", md, flags=re.M)) == len(recs)
    for r in recs:
        assert set(r) >= {"time", "vehicles", "ego", "text"}
        assert r["ego"]["text"] and all(v["text"] for v in r["vehicles"].values())


def test_v1_most_probable_goal_and_probability_are_those_of_goals_csv(s2):
    goals = pd.read_csv(s2 / "goals.csv")
    recs = records(s2)
    assert recs
    for r in recs:
        v1 = r["vehicles"]["V1"]
        rows = goals[(goals["time"] - r["time"]).abs() < 1e-6]
        rows = rows[rows["vehicle"] == "V1"]
        best = rows.loc[rows["probability"].idxmax()]
        assert v1["most_probable"] == best["goal"]
        assert v1["most_probable_probability"] == pytest.approx(best["probability"], abs=1e-6)
        # The text names V1, its most probable goal and that probability, formatted from the value.
        head = re.match(r"V1 will most likely (.+?) \(p = ([0-9.]+)", v1["text"])
        assert head, v1["text"]
        assert best["goal"] in head.group(1)
        assert float(head.group(2)) == pytest.approx(best["probability"], abs=0.005)
        # Every goal's numbers: the posterior is the CSV's, and its r_bar - r_hat is in the text.
        for g in v1["goals"]:
            row = rows[rows["goal"] == g["goal"]]
            assert g["posterior"] == pytest.approx(float(row["probability"].iloc[0]), abs=1e-6)
            if g["r_bar_minus_r_hat"] is not None and g["feasible"]:
                assert g["r_bar_minus_r_hat"] == pytest.approx(g["r_bar"] - g["r_hat"], abs=1e-5)
                shown = f"{g['goal']} {g['r_bar_minus_r_hat']:+.2f}".replace("-", "\u2212")
                assert shown in v1["text"]


def test_probability_changes_are_against_the_previous_planning_step(s2):
    recs = records(s2)
    for before, after in zip(recs, recs[1:]):
        previous = {g["goal"]: g["posterior"] for g in before["vehicles"]["V1"]["goals"]}
        for g in after["vehicles"]["V1"]["goals"]:
            if g["goal"] in previous:
                assert g["previous_posterior"] == pytest.approx(previous[g["goal"]])
                assert g["change"] == pytest.approx(g["posterior"] - previous[g["goal"]], abs=1e-6)
            else:
                assert g["previous_posterior"] is None


def test_ego_explanation_names_the_macro_action_the_ego_took(s2):
    steps = pd.read_csv(s2 / "steps.csv")
    for r in records(s2):
        taken = steps[steps["time"] > r["time"] + 1e-6].iloc[0]["macro_action"]
        ego = r["ego"]
        assert ego["chosen"] == taken
        assert ego["text"].startswith(f"Ego chose {taken} (Q = ")
        assert f"{ego['visits']} of {ego['simulations']} simulations" in ego["text"]
        q = float(re.search(r"Q = (\S+),", ego["text"]).group(1).replace("\u2212", "-"))
        assert q == pytest.approx(ego["q"], abs=5e-4)
        for alt in ego["alternatives"]:
            assert alt["action"] in ego["text"] and alt["action"] != taken
        # Predictions behind the choice: the sampled goals of every vehicle, with their counts.
        for key, n in ego["sampled_goals"].items():
            vid, goal = key.split(":", 1)
            if not ego["colliding_with"].get(vid):
                assert f"{n} where {vid} went to {goal}" in ego["text"]


def test_texts_follow_the_numbers_not_a_template(s2):
    texts = [r["vehicles"]["V1"]["text"] for r in records(s2)]
    assert len(set(texts)) == len(texts)


def test_slowing_is_read_from_the_observed_history(s2):
    """A 'slowed from A to B m/s' behaviour reports speeds V1 really had (fcd) at its start and end."""
    speeds = {}
    for _, step in etree.iterparse(str(s2 / "fcd.xml"), tag="timestep"):
        for v in step.iter("vehicle"):
            if v.get("id") == "V1":
                speeds[round(float(step.get("time")), 1)] = float(v.get("speed"))
        step.clear()
    found = 0
    for r in records(s2):
        for b in r["vehicles"]["V1"]["behaviours"]:
            if b["kind"] != "slowing":
                continue
            found += 1
            assert b["from_speed"] == pytest.approx(speeds[round(b["start"], 1)], abs=0.05)
            assert b["to_speed"] == pytest.approx(speeds[round(b["end"], 1)], abs=0.05)
            assert b["from_speed"] - b["to_speed"] >= 1.0
            assert f"slowed from {b['from_speed']:.1f} to {b['to_speed']:.1f} m/s" in b["text"]
    assert found, "V1 slows before the junction in S2; no step saw it"


def test_explain_prints_the_step_nearest_a_time(s2):
    recs = records(s2)
    target = recs[len(recs) // 2]
    result = cli("explain", str(s2), "--time", f"{target['time'] + 0.3:.1f}", timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith(f"t = {target['time']:.1f} s")
    assert target["vehicles"]["V1"]["text"] in result.stdout
    assert target["ego"]["text"] in result.stdout
    everything = cli("explain", str(s2), timeout=60)
    assert everything.returncode == 0
    assert everything.stdout.count("\nt = ") + everything.stdout.startswith("t = ") == len(recs)


@pytest.mark.parametrize("case", ["missing", "empty", "corrupt"])
def test_explain_on_a_bad_run_folder_is_one_line_and_exit_2(tmp_path, case):
    folder = tmp_path / "run"
    if case != "missing":
        folder.mkdir()
    if case == "corrupt":
        (folder / "explanations.jsonl").write_text('{"time": 0.0}\n{not json\n')
    result = cli("explain", str(folder), timeout=60)
    assert result.returncode == 2
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("igp2-sumo: error:") and str(folder) in lines[0]


def test_no_explanations_flag(tmp_path):
    out = tmp_path / "cons"
    result = cli("run", str(REPO / "experiments" / "s2.sumocfg"), "--planner", "cons", "--max-time", "2",
                 "--no-explanations", "--out", str(out))
    assert result.returncode in (0, 1), result.stderr
    assert (out / "summary.json").exists() and not (out / "explanations.jsonl").exists()
    assert cli("explain", str(out), timeout=60).returncode == 2


def test_predicted_paths_are_rounded_exactly_as_pythons_round():
    """The vectorised rounding of the drawn paths gives round(float(v), 2) value for value,
    also at halves, where 100 v rounded to a double lands on a half, at -0.0 and for large values."""
    import numpy as np

    from igp2_sumo.experiments.explanations import _round2

    rng = np.random.default_rng(7)
    plain = rng.uniform(-500.0, 500.0, 20000)
    halves = (np.round(plain * 100.0) + 0.5) / 100.0
    values = np.concatenate([plain, halves, np.nextafter(halves, np.inf), np.nextafter(halves, -np.inf),
                             [0.0, -0.0, -0.001, 0.005, 0.015, 0.125, 2.675, -2.675, 1.005, 1e13, -3e14]])
    got = _round2(values)
    expected = [round(float(v), 2) for v in values]
    assert [repr(v) for v in got] == [repr(v) for v in expected]
    assert all(type(v) is float for v in got)
