"""Occlusion: scripted hiding from the scenario events (paper, Section IV-C) and the
line-of-sight sensor (buildings and other vehicles block the ego's view).

Real libsumo runs, each in its own process: tests/occlusion_probe.py (SUMO drives every
vehicle; the observer with the events' hiding / a line-of-sight sensor) and `igp2-sumo run`.
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

from igp2_sumo.sumo.scenario_events import load_events

ROOT = Path(__file__).resolve().parents[1]
PROBE = ROOT / "tests" / "occlusion_probe.py"
DT = 0.1


def probe(config: Path, steps: int, *args: str) -> tuple[list[dict], dict]:
    """Run the occlusion probe; its step rows and its end row."""
    proc = subprocess.run([sys.executable, str(PROBE), str(config), str(steps), *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    rows = [json.loads(line) for line in proc.stdout.splitlines() if line.startswith("{")]
    return rows[:-1], rows[-1]


# -- scripted occlusion ----------------------------------------------------------------------
def test_scripted_occlusion_removes_exactly_v1s_lane_change():
    """s1_occluded hides V1 from the first to the last step of its lane change; its history
    then has one gap there, which fill_gaps bridges at the step length."""
    rows, end = probe(ROOT / "experiments" / "s1_occluded.sumocfg", 60)
    changing = [r["t"] for r in rows if abs(r.get("lateral_speed", 0.0)) > 1e-3]
    unseen = [r["t"] for r in rows if "V1" in r["unseen"]]
    assert len(changing) >= 10, "V1 should change lanes within the first 6 s"
    assert unseen == changing
    # the lane change is one contiguous window, with lane following before and after it
    assert all(abs(b - a - DT) < 1e-6 for a, b in zip(changing, changing[1:]))
    seen = [r["t"] for r in rows if "V1" in r["others"]]
    assert seen[0] < changing[0] and seen[-1] > changing[-1]
    assert set(seen).isdisjoint(unseen)
    hidden_from = next(r for r in rows if r["t"] == changing[0])
    assert "hide" in hidden_from["fired"] or any("hide" in r["fired"] for r in rows if r["t"] <= changing[0])
    after = next(r for r in rows if r["t"] > changing[-1])
    before = [t for t in seen if t < changing[0]]
    assert after["gaps"] == [len(before)]
    # the gap is filled: no step longer than about one step length, covering the window
    filled = end["filled_t"]
    assert filled[0] == end["history_t"][0] and filled[-1] == end["history_t"][-1]
    assert max(b - a for a, b in zip(filled, filled[1:])) < 1.5 * DT
    inside = [t for t in filled if changing[0] - 1e-6 <= t <= changing[-1] + 1e-6]
    assert len(inside) >= len(changing) - 2
    # the filled path moves V1 across to the right lane (y goes down) inside the window
    ys = [xy[1] for t, xy in zip(filled, end["filled_xy"]) if changing[0] - DT <= t <= changing[-1] + DT]
    assert ys[0] - ys[-1] > 2.0


def test_scripted_occlusion_run_recognises_v1_after_the_gap(tmp_path):
    """`igp2-sumo run` on s1_occluded: no goal beliefs about V1 while it is hidden, and its true
    goal is the most probable one once it is seen again."""
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "igp2_sumo.cli", "run", str(ROOT / "experiments" / "s1_occluded.sumocfg"),
                           "--planner", "igp2", "--instance", "1", "--out", str(out)], capture_output=True, text=True,
                          cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "reached"
    assert any(e.startswith("V1 hide(") for e in summary["events_fired"])
    rows = [r for r in csv.DictReader(open(out / "goals.csv")) if r["vehicle"] == "V1"]
    times = sorted({float(r["time"]) for r in rows})
    assert times[0] == 0.0
    missing = [t for t in (1.0, 2.0) if t not in times]
    assert missing, "V1 should be hidden at a planning step during its lane change"
    later = [t for t in times if t > max(missing)]
    assert later
    first_after = [r for r in rows if float(r["time"]) == later[0]]
    best = max(first_after, key=lambda r: float(r["probability"]))
    assert best["is_true_goal"] == "true"


@pytest.mark.parametrize("body, message", [
    ('<event vehicle="V1" time="1" action="hide" maneuver="u_turn"/>', "maneuver 'u_turn' is not one of"),
    ('<event vehicle="V1" time="1" action="hide" maneuver="lane_change" duration="2"/>', "not both"),
    ('<event vehicle="V1" time="1" action="show" duration="2"/>', "does not take duration"),
    ('<event vehicle="V1" time="1" action="slowDown" speed="1" duration="1" maneuver="lane_change"/>',
     "does not take maneuver"),
])
def test_bad_hide_events_are_one_line_errors(tmp_path, body, message):
    path = tmp_path / "bad.events.xml"
    path.write_text(f"<events>{body}</events>")
    with pytest.raises(ValueError, match=message) as info:
        load_events(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)
