"""Occlusion: scripted hiding from the scenario events (paper, Section IV-C) and the
line-of-sight sensor (buildings and other vehicles block the ego's view).

Real libsumo runs, each in its own process: tests/occlusion_probe.py (SUMO drives every
vehicle; the observer with the events' hiding / a line-of-sight sensor) and `igp2-sumo run`.
The screenshot test of the greyed hidden vehicle is in tests/test_gui.py (its one Xvfb display).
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


def test_timed_hide_and_show_events(tmp_path):
    """A hide with a duration covers [trigger, trigger + duration); one without lasts until its
    show event. Both leave V1 out of exactly those steps."""
    events = tmp_path / "timed.events.xml"
    events.write_text("""<events>
        <event vehicle="V1" time="1.0" action="hide" duration="1.5"/>
        <event vehicle="V1" time="3.0" action="hide"/>
        <event vehicle="V1" time="3.5" action="show"/>
    </events>""")
    cfg = tmp_path / "s1_timed.sumocfg"
    source = (ROOT / "experiments" / "s1.sumocfg").read_text()
    cfg.write_text(source.replace('href="../routes/s1.events.xml"', f'href="{events.name}"')
                   .replace('value="../', f'value="{ROOT}/'))
    rows, _ = probe(cfg, 45)
    unseen = [r["t"] for r in rows if "V1" in r["unseen"]]
    # event times are SUMO's simulation.getTime(), which after a step is one step past the time
    # of the states it holds (the frames' time, SumoSession.state_time)
    expected = [round(0.9 + DT * i, 3) for i in range(15)] + [round(2.9 + DT * i, 3) for i in range(5)]
    assert unseen == expected
    assert all("V1" in r["others"] for r in rows if r["t"] not in expected)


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


# -- line of sight -----------------------------------------------------------------------------
#: A crossing: W-E main road (2 lanes eastbound), S-N side road; the ego stands on s_in 40 m south.
NODES = """<node id="W" x="-100" y="0"/><node id="C" x="0" y="0" type="priority"/><node id="E" x="100" y="0"/>
<node id="S" x="0" y="-100"/><node id="N" x="0" y="100"/>"""
EDGES = """<edge id="w_in" from="W" to="C" numLanes="2" priority="2"/><edge id="e_out" from="C" to="E" priority="2"/>
<edge id="s_in" from="S" to="C" priority="1"/><edge id="n_out" from="C" to="N" priority="1"/>
<edge id="s_out" from="C" to="S" priority="1"/>"""

VTYPES = """<vType id="car" length="4.5" width="1.8" sigma="0" speedFactor="1" speedDev="0"/>
<vType id="slow_car" length="4.5" width="1.8" maxSpeed="5" sigma="0" speedFactor="1" speedDev="0"/>
<vType id="truck" vClass="truck" length="15" width="2.5" sigma="0" speedFactor="1" speedDev="0"/>"""
#: The ego waits 40 m south of the crossing (front bumper at s_in 60 m).
EGO = """<vehicle id="ego" type="car" depart="0" departPos="59" departSpeed="0" departLane="0">
    <route edges="s_in n_out"/><stop lane="s_in_0" endPos="60" duration="1000"/></vehicle>"""

#: A building south-west of the crossing (between the ego and w_in's western part) and a
#: non-occluding park south-east of it (between the ego and e_out).
POLYGONS = """<additional>
    <poly id="block" type="building" color="200,150,100" fill="1" layer="-1" shape="-30,-30 -8,-30 -8,-10 -30,-10 -30,-30"/>
    <poly id="park" type="park" color="0,200,0" fill="1" layer="-1" shape="8,-30 25,-30 25,-10 8,-10 8,-30"/>
</additional>"""


def _scenario(folder: Path, net: Path, name: str, vehicles: str, polygons: bool) -> Path:
    (folder / f"{name}.rou.xml").write_text(f"<routes>{VTYPES}{EGO}{vehicles}</routes>")
    extra = ""
    if polygons:
        (folder / f"{name}.poly.xml").write_text(POLYGONS)
        extra = f'<additional-files value="{name}.poly.xml"/>'
    cfg = folder / f"{name}.sumocfg"
    cfg.write_text(f"""<configuration><input><net-file value="{net}"/><route-files value="{name}.rou.xml"/>{extra}
</input><time><begin value="0"/><step-length value="0.1"/></time></configuration>""")
    return cfg


@pytest.fixture(scope="module")
def crossing(netconvert_plain):
    return netconvert_plain("occlusion_crossing", NODES, EDGES)


def test_a_vehicle_behind_a_building_is_not_observed_and_one_in_the_open_is(tmp_path, crossing):
    vehicles = """<vehicle id="hidden" type="car" depart="0" departPos="58" departSpeed="0" departLane="1">
        <route edges="w_in e_out"/><stop lane="w_in_1" endPos="60" duration="1000"/></vehicle>
    <vehicle id="open" type="car" depart="0" departPos="28" departSpeed="0" departLane="0">
        <route edges="e_out"/><stop lane="e_out_0" endPos="30" duration="1000"/></vehicle>"""
    cfg = _scenario(tmp_path, crossing, "building", vehicles, polygons=True)
    rows, _ = probe(cfg, 30, "--line-of-sight", "building", "--watch", "hidden")
    last = rows[-1]
    assert last["unseen"] == ["hidden"]
    assert last["others"] == ["open"]       # the park (not an occluder type) does not hide it
    # without the building as an occluder type, both are observed
    rows, _ = probe(cfg, 30, "--line-of-sight", "wall", "--watch", "hidden")
    assert rows[-1]["others"] == ["hidden", "open"] and rows[-1]["unseen"] == []


def test_a_vehicle_hidden_behind_a_truck_is_recognised_after_it_reappears(tmp_path, crossing):
    """V drives east on w_in's left lane past a truck standing in the right lane between it
    and the ego: unseen for about 2 s, then seen again with a gap that recognition fills."""
    vehicles = """<vehicle id="truck" type="truck" depart="0" departPos="70" departSpeed="0" departLane="0">
        <route edges="w_in e_out"/><stop lane="w_in_0" endPos="71" duration="1000"/></vehicle>
    <vehicle id="V" type="slow_car" depart="0" departPos="5" departSpeed="5" departLane="1">
        <route edges="w_in e_out"/></vehicle>"""
    cfg = _scenario(tmp_path, crossing, "truck", vehicles, polygons=False)
    rows, end = probe(cfg, 150, "--line-of-sight", "building", "--watch", "V", "--recognise")
    unseen = [r["t"] for r in rows if "V" in r["unseen"]]
    seen = [r["t"] for r in rows if "V" in r["others"]]
    assert 1.5 <= len(unseen) * DT <= 3.0, unseen
    assert all(abs(b - a - DT) < 1e-6 for a, b in zip(unseen, unseen[1:])), "one contiguous window"
    assert seen[0] < unseen[0] and seen[-1] > unseen[-1]
    after = next(r for r in rows if r["t"] > unseen[-1] and "V" in r["others"])
    assert after["gaps"] == [len([t for t in seen if t < unseen[0]])]
    # the gap is filled: samples inside the window, no jump of more than a few metres
    filled, xy = end["filled_t"], end["filled_xy"]
    assert len([t for t in filled if unseen[0] <= t <= unseen[-1]]) >= 3
    assert all(b > a for a, b in zip(filled, filled[1:]))
    assert max(((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) ** 0.5 for a, b in zip(xy, xy[1:])) < 3.0
    assert end["recognised_at"] > unseen[-1]
    goals = end["goals"]
    assert abs(sum(goals.values()) - 1.0) < 1e-6
    assert max(goals, key=goals.get).startswith("e_out"), goals


def test_visible_fractions_of_boxes_in_the_open_and_behind_a_truck():
    """Geometry alone: from the origin, a car straight behind a truck is hidden, a car beside
    it in the open is fully visible, and the truck itself is seen (its own box does not hide it)."""
    import numpy as np

    from igp2_sumo.sumo.line_of_sight import LineOfSight

    sight = LineOfSight()
    centres = np.array([[20.0, 0.0], [40.0, 0.0], [20.0, 15.0]])    # truck, car behind it, car in the open
    fractions = sight.visible_fractions((0.0, 0.0), centres, np.zeros(3), np.array([12.0, 4.5, 4.5]),
                                        np.array([2.5, 1.8, 1.8]))
    assert fractions[0] > 0.25 and fractions[2] == 1.0
    assert fractions[1] == 0.0
    # a building edge across the view to the car in the open hides it too
    sight.edge_a, sight.edge_b = np.array([[10.0, 5.0]]), np.array([[10.0, 12.0]])
    fractions = sight.visible_fractions((0.0, 0.0), centres, np.zeros(3), np.array([12.0, 4.5, 4.5]),
                                        np.array([2.5, 1.8, 1.8]))
    assert fractions[2] < 0.25 and fractions[0] > 0.25

