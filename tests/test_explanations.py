"""Explanations of predictions and decisions (explanations.jsonl/.md, `igp2-sumo explain`).

S2 and S3 are driven by IGP2 once each in a subprocess of the CLI (libsumo allows one
simulation per process); the tests compare what the explanations say with the run's own
records: goals.csv (goal probabilities per planning step), steps.csv (the macro action the ego
executed) and fcd.xml (what V1 actually did).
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


@pytest.fixture(scope="module")
def s3(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("explain") / "s3-igp2"
    result = cli("run", str(REPO / "experiments" / "s3.sumocfg"), "--planner", "igp2", "--out", str(out))
    assert result.returncode in (0, 1), result.stderr
    return out


def records(run: Path) -> list[dict]:
    return [json.loads(line) for line in (run / "explanations.jsonl").read_text().splitlines() if line.strip()]


def test_one_record_and_one_markdown_section_per_planning_step(s2):
    recs = records(s2)
    goals = pd.read_csv(s2 / "goals.csv")
    assert [r["time"] for r in recs] == sorted(goals["time"].unique().tolist())
    md = (s2 / "explanations.md").read_text()
    assert len(re.findall(r"^### t = ", md, flags=re.M)) == len(recs)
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
        # The text names V1, its most probable goal and that probability, formatted from the value
        # (or, when goals lie within the margin of it, that they are about equally likely).
        head = re.match(r"V1 will most likely (.+?) \(p = ([0-9.]+)", v1["text"]) or \
            re.match(r"V1's goals are (?:still )?about equally likely \(within [0-9.]+\): it may (.+?) \(p = ([0-9.]+)",
                     v1["text"])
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

    from igp2_sumo.experiments.explanations.records import round2

    rng = np.random.default_rng(7)
    plain = rng.uniform(-500.0, 500.0, 20000)
    halves = (np.round(plain * 100.0) + 0.5) / 100.0
    values = np.concatenate([plain, halves, np.nextafter(halves, np.inf), np.nextafter(halves, -np.inf),
                             [0.0, -0.0, -0.001, 0.005, 0.015, 0.125, 2.675, -2.675, 1.005, 1e13, -3e14]])
    got = round2(values)
    expected = [round(float(v), 2) for v in values]
    assert [repr(v) for v in got] == [repr(v) for v in expected]
    assert all(type(v) is float for v in got)


OUTCOMES = r"(\d+) reached the goal|(\d+) collided|(\d+) hit the depth limit|(\d+) found no applicable macro action"


def _outcome_counts(text: str) -> dict[str, int]:
    found = {"goals_reached": 0, "collisions": 0, "depth_limits": 0, "stuck": 0}
    for match in re.finditer(OUTCOMES, text):
        key = ("goals_reached", "collisions", "depth_limits", "stuck")[match.lastindex - 1]
        found[key] += int(match.group(match.lastindex))
    return found


def test_simulation_outcomes_in_the_texts_add_up_to_the_visits(s3):
    """Every simulation of a root macro action ends one way (goal, collision, depth limit, or no
    applicable macro action): the counts the ego text gives add up to the visits, and a macro
    action that never reached the goal is not said to have hit the limit in 0 of its simulations."""
    recs = records(s3)
    stuck = 0
    for r in recs:
        ego = r["ego"]
        rows = [ego, *ego["alternatives"]]
        for row in rows:
            assert row["goals_reached"] + row["collisions"] + row["depth_limits"] + row["stuck"] == row["visits"]
            stuck += row["stuck"]
        chosen = re.search(r"(\d+) of (\d+) simulations: (.*?)\)\.", ego["text"])
        assert chosen, ego["text"]
        assert int(chosen.group(1)) == ego["visits"]
        counts = _outcome_counts(chosen.group(3))
        assert sum(counts.values()) == ego["visits"], ego["text"]
        assert counts == {k: ego[k] for k in counts}
        for alt in ego["alternatives"]:
            if alt["visits"] == 0 or alt["collisions"] or alt["goals_reached"] == alt["visits"]:
                continue
            said = _outcome_counts(alt["text"])
            if alt["goals_reached"]:
                said["goals_reached"] = alt["goals_reached"]      # "reached the goal in only N of M"
            assert sum(said.values()) == alt["visits"], alt["text"]
            assert not re.search(r"\b0 of \d+ simulations hit", alt["text"]), alt["text"]
    assert stuck, "S3 has simulations that end with no applicable macro action (t = 0: 2 of 18)"


def test_safety_sentence_names_every_sampled_goal_with_its_count(s3):
    """In S3 V1 has four goals; all that were sampled for the chosen action are listed with counts."""
    four = 0
    for r in records(s3):
        ego = r["ego"]
        sampled = {k: n for k, n in ego["sampled_goals"].items() if k.startswith("V1:")}
        four += len(sampled) >= 4
        if ego["colliding_with"].get("V1"):
            continue
        for key, n in sampled.items():
            assert f"{n} where V1 went to {key.split(':', 1)[1]}" in ego["text"], ego["text"]
    assert four, "no step sampled all four of V1's goals"


def test_goals_within_the_margin_are_not_called_most_likely(s2):
    from igp2_sumo.experiments.explanations import BehaviourParams

    margin = BehaviourParams().likely_margin
    equal = 0
    for r in records(s2):
        for vid, v in r["vehicles"].items():
            ps = sorted((g["posterior"] for g in v["goals"] if g["feasible"]), reverse=True)
            if len(ps) < 2:
                continue
            if ps[0] - ps[1] < margin:
                equal += 1
                assert "most likely" not in v["text"] and "about equally likely" in v["text"], v["text"]
            else:
                assert v["text"].startswith(f"{vid} will most likely"), v["text"]
    assert equal, "S2 starts with V2's three goals near 1/3 each"
    md = (s2 / "explanations.md").read_text()
    assert f"within {margin:.2f} of the most probable one" in md


def test_a_positive_r_bar_minus_r_hat_is_explained(s3):
    """A positive r_bar - r_hat (V1 in S3 at t = 0) is said to beat the search's plan, not the optimum."""
    recs = records(s3)
    positive = [(r, v) for r in recs for v in r["vehicles"].values()
                if any((g["r_bar_minus_r_hat"] or 0) > 0.005 and g["feasible"] for g in v["goals"])]
    assert positive
    first, vehicle = positive[0]
    assert "not the exact optimum" in vehicle["text"]
    md = (s3 / "explanations.md").read_text()
    assert "not better than optimal" in md.split("## Summary")[0]


def test_each_step_has_a_short_summary_on_top_of_the_details(s2, s3):
    """One sentence per vehicle whose goal distribution changed, one for the ego's choice; the
    summary section comes first and is a small part of the document."""
    for run in (s2, s3):
        recs = records(run)
        md = (run / "explanations.md").read_text()
        summary, details = md.split("## Summary", 1)[1].split("## Details", 1)
        lines = [line for line in summary.splitlines() if line.startswith("- ")]
        assert len(lines) == len(recs)
        for line, r in zip(lines, recs):
            assert line.startswith(f"- **t = {r['time']:.1f} s** ")
            assert r["summary"] in line
            assert f"Ego chose {r['ego']['chosen']}" in r["summary"]
            for vid, v in r["vehicles"].items():
                changed = any(g.get("change") is not None and abs(g["change"]) >= 0.03 for g in v["goals"])
                if changed or v.get("previous_time") is None:
                    assert r["summary"].count(vid) >= 1 and v["summary"] in r["summary"]
                elif not v.get("goals_added") and not v.get("goals_dropped"):
                    assert v["summary"] not in r["summary"]
            assert len(re.findall(r"[.!?](?:\s|$)", r["summary"])) <= len(r["vehicles"]) + 1
        assert len(summary.split()) * 4 < len(details.split())
