"""The true current maneuver of SUMO vehicles, and the observer's conversion and histories.

A real SUMO run (in a subprocess: tests/bridge_truth_probe.py) on the cross network of
tests/bridge_scenarios.py: L1 changes left and turns left, waiting in the junction for the
oncoming flow; R1 changes right and turns right; M1 waits on the minor road; S1 makes a
scheduled stop. The observer's histories, gaps and arrivals come from a second real run
(tests/bridge_probe_observer.py) on a small ring. The reader itself is also tested on
synthetic inputs, without SUMO.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bridge_scenarios import MANEUVERS, build_cross, write_case
from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.sumo.maneuver_truth import ManeuverInputs, ManeuverTruthParams, NextLink, classify_maneuver
from igp2_sumo.sumo.observer import SUBSCRIBED, heading_from_sumo, sumo_angle

REPO = Path(__file__).resolve().parents[1]
L, R, F, G, S = (ManeuverKind.TURN_LEFT, ManeuverKind.TURN_RIGHT, ManeuverKind.LANE_FOLLOW,
                 ManeuverKind.GIVE_WAY, ManeuverKind.STOP)


@pytest.fixture(scope="module")
def observed(netconvert_plain, tmp_path_factory):
    """vehicle id -> list of per-step records from a 25 s run."""
    net = build_cross(netconvert_plain)
    config = write_case(tmp_path_factory.mktemp("truth"), "maneuvers", net, MANEUVERS, end=None)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]))
    result = subprocess.run([sys.executable, str(REPO / "tests" / "bridge_truth_probe.py"), str(config), "250"],
                            cwd=REPO, capture_output=True, text=True, env=env, timeout=120)
    assert result.returncode == 0, result.stderr
    rows = [json.loads(line) for line in result.stdout.splitlines()]
    by_vehicle: dict[str, list] = {}
    for row in rows:
        by_vehicle.setdefault(row["id"], []).append(row)
    return by_vehicle


def phases(records) -> list[tuple[str, str]]:
    """Consecutive (maneuver, lane) phases of one vehicle."""
    return [key for key, _ in itertools.groupby((r["m"], r["lane"]) for r in records)]


def test_lane_change_left_then_turn_left_then_give_way_in_the_junction(observed):
    l1 = observed["L1"]
    changing = [r for r in l1 if r["m"] == "LANE_CHANGE_LEFT"]
    assert len(changing) >= 15                          # about 2 s at lanechange.duration 2
    assert all(r["vlat"] > 0 for r in changing)
    assert {r["lane"] for r in changing} == {"WC_0", "WC_1"}    # the lane id jumps half-way
    assert all(r["m"] != "LANE_CHANGE_LEFT" for r in l1 if abs(r["vlat"]) < 1e-9)
    seq = [m for m, _ in phases(l1)]
    assert seq[:4] == ["LANE_FOLLOW", "LANE_CHANGE_LEFT", "LANE_CHANGE_LEFT", "LANE_FOLLOW"]
    turning = [r for r in l1 if r["m"] == "TURN_LEFT"]
    assert turning and all(r["lane"].startswith(":C_") and r["v"] >= 1.0 for r in turning)
    waiting = [r for r in l1 if r["m"] == "GIVE_WAY"]
    assert len(waiting) > 50 and all(r["lane"].startswith(":C_") and r["v"] < 1.0 for r in waiting)
    assert seq.index("TURN_LEFT") < seq.index("GIVE_WAY")


def test_lane_change_right_then_turn_right(observed):
    r1 = observed["R1"]
    changing = [r for r in r1 if r["m"] == "LANE_CHANGE_RIGHT"]
    assert len(changing) >= 15 and all(r["vlat"] < 0 for r in changing)
    seq = [m for m, _ in phases(r1)]
    assert "TURN_RIGHT" in seq and seq.index("LANE_CHANGE_RIGHT") < seq.index("TURN_RIGHT")
    assert all(r["lane"].startswith(":C_") for r in r1 if r["m"] == "TURN_RIGHT")
    assert seq[-1] == "LANE_FOLLOW" and phases(r1)[-1][1] == "CS_0"


def test_waiting_on_the_minor_road_is_give_way(observed):
    m1 = observed["M1"]
    waiting = [r for r in m1 if r["m"] == "GIVE_WAY"]
    assert len(waiting) > 50
    assert all(r["lane"] == "SC_0" and r["v"] < 1.0 and r["y"] > -25.0 for r in waiting)
    assert m1[0]["m"] == "LANE_FOLLOW"


def test_standing_at_a_scheduled_stop_is_stop(observed):
    s1 = observed["S1"]
    stopped = [r for r in s1 if r["m"] == "STOP"]
    assert 40 <= len(stopped) <= 55                     # duration 5 s
    assert all(r["v"] < 0.1 for r in stopped)
    assert [m for m, _ in phases(s1)] == ["LANE_FOLLOW", "STOP", "LANE_FOLLOW"]


def test_straight_through_traffic_only_follows_its_lane(observed):
    flow = [r for vid, rows in observed.items() if vid.startswith("O.") for r in rows]
    assert flow and {r["m"] for r in flow} == {"LANE_FOLLOW"}
    assert any(r["lane"].startswith(":C_") for r in flow)


def test_observed_states_are_centres_in_the_planner_frame(observed):
    for rows in observed.values():
        for r in rows[::7]:
            h = r["heading"]
            assert -math.pi < h <= math.pi
            front = np.array(r["front"])
            centre = np.array([r["x"], r["y"]])
            np.testing.assert_allclose(front - centre, 2.25 * np.array([math.cos(h), math.sin(h)]), atol=2e-3)
    # Eastbound on WC has heading 0; northbound on CN pi/2; westbound on CW pi.
    assert observed["O.0"][0]["heading"] == pytest.approx(math.pi, abs=1e-3)
    assert observed["R1"][0]["heading"] == pytest.approx(0.0, abs=1e-3)


# -- the reader on synthetic inputs ---------------------------------------------------------
def _inputs(**kw):
    base = dict(speed=8.0, lateral_speed=0.0, lane_id="WC_0", lane_position=50.0, lane_length=190.0)
    base.update(kw)
    return ManeuverInputs(**base)


def _never():
    raise AssertionError("next_link() must not be called here")


def test_classify_priorities():
    assert classify_maneuver(_inputs(), _never) is F
    assert classify_maneuver(_inputs(lateral_speed=1.6), _never) is ManeuverKind.LANE_CHANGE_LEFT
    assert classify_maneuver(_inputs(lateral_speed=-1.6), _never) is ManeuverKind.LANE_CHANGE_RIGHT
    assert classify_maneuver(_inputs(speed=0.0, stop_state=1), _never) is S
    # A stop flag while still rolling is not STOP yet.
    assert classify_maneuver(_inputs(speed=2.0, stop_state=1), _never) is F
    # Standing far from the junction: queueing, not giving way.
    assert classify_maneuver(_inputs(speed=0.0, lane_position=100.0), _never) is F
    near = _inputs(speed=0.2, lane_position=185.0)
    assert classify_maneuver(near, lambda: NextLink(False, True)) is G
    assert classify_maneuver(near, lambda: NextLink(True, False)) is G     # red light
    assert classify_maneuver(near, lambda: NextLink(True, True)) is F
    assert classify_maneuver(near, lambda: None) is F                       # dead end
    assert classify_maneuver(_inputs(speed=0.5, lane_id=":C_13_0"), _never) is G
    params = ManeuverTruthParams(give_way_speed=0.3)
    assert classify_maneuver(_inputs(speed=0.5, lane_id=":C_13_0"), _never, params) is F


def test_angle_conversion_round_trips():
    for heading in np.linspace(-math.pi + 1e-6, math.pi, 37):
        assert heading_from_sumo(sumo_angle(heading)) == pytest.approx(heading, abs=1e-9)
    assert heading_from_sumo(90.0) == 0.0
    assert heading_from_sumo(0.0) == pytest.approx(math.pi / 2)
    assert heading_from_sumo(270.0) == math.pi          # (-pi, pi]: west is +pi


# -- the observer's bookkeeping on a real run ----------------------------------------------
# A 40 m square ring A-B-C-D (one lane each way round, counter-clockwise) and, 12 m south of
# AB, a separate edge PQ where the ego stands until t = 30 s. V starts on DA, passes the ego
# on AB, goes once round the ring (out of the 15 m radius) and arrives on AB near the ego.
RING_NODES = """
<node id="A" x="0" y="0" type="priority"/><node id="B" x="40" y="0" type="priority"/>
<node id="C" x="40" y="40" type="priority"/><node id="D" x="0" y="40" type="priority"/>
<node id="P" x="10" y="-12" type="dead_end"/><node id="Q" x="30" y="-12" type="dead_end"/>
"""
RING_EDGES = """
<edge id="AB" from="A" to="B" numLanes="1" speed="13.9"/><edge id="BC" from="B" to="C" numLanes="1" speed="13.9"/>
<edge id="CD" from="C" to="D" numLanes="1" speed="13.9"/><edge id="DA" from="D" to="A" numLanes="1" speed="13.9"/>
<edge id="PQ" from="P" to="Q" numLanes="1" speed="13.9"/>
"""
RING_VEHICLES = """
<vehicle id="ego" type="car" depart="0" departPos="12" departSpeed="0">
    <route edges="PQ"/><stop lane="PQ_0" endPos="12" until="30"/>
</vehicle>
<vehicle id="V" type="car" depart="0" departPos="30" departSpeed="max" arrivalPos="30">
    <route edges="DA AB BC CD DA AB"/>
</vehicle>
"""
RING_RADIUS = 15.0


@pytest.fixture(scope="module")
def ring_run(netconvert_plain, tmp_path_factory):
    """(first line, per-step rows, end line) of tests/bridge_probe_observer.py on the ring."""
    net = netconvert_plain("observer_ring", RING_NODES, RING_EDGES)
    config = write_case(tmp_path_factory.mktemp("observer"), "ring", net, RING_VEHICLES, end=None)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]))
    result = subprocess.run([sys.executable, str(REPO / "tests" / "bridge_probe_observer.py"), str(config),
                             str(RING_RADIUS), "600"], cwd=REPO, capture_output=True, text=True, env=env, timeout=120)
    assert result.returncode == 0, result.stderr
    lines = [json.loads(line) for line in result.stdout.splitlines()]
    return lines[0], lines[1:-1], lines[-1]["end"]


def test_observer_histories_gaps_and_arrivals(ring_run):
    head, rows, end = ring_run
    # The observation is anchored at the ego's front bumper.
    assert head["poi"] == pytest.approx(head["ego_front"])
    poi = np.array(head["poi"])
    visible = [r for r in rows if "V" in r["others"]]
    assert visible and all(r["context_vars"] == sorted(SUBSCRIBED) for r in visible)
    for r in rows:
        assert "ego" in r["context"] and "ego" not in r["others"]       # the ego is not an "other"
        assert set(r["others"]) <= {"V"}
        if r["present"]:
            # SUMO's context subscription: V is in it while its front is within the radius.
            distance = float(np.hypot(*(np.array(r["v_front"]) - poi)))
            if "V" in r["others"]:
                assert distance <= RING_RADIUS + 0.5, r
            else:
                assert distance > RING_RADIUS - 0.5, r
    # Two sightings: passing the ego, then (after the loop, seconds out of range) arriving.
    runs = [list(group) for seen, group in itertools.groupby(rows, key=lambda r: "V" in r["others"]) if seen]
    assert len(runs) == 2
    first, second = runs
    assert second[0]["t"] - first[-1]["t"] > 5.0
    k = len(first)
    assert k >= 5 and [r["n"] for r in first] == list(range(1, k + 1)) and all(r["gaps"] == [] for r in first)
    assert [r["n"] for r in second] == list(range(k + 1, k + len(second) + 1))
    assert all(r["gaps"] == [k] for r in second)
    assert second[-1]["history_times"] == [r["t"] for r in visible]
    # Out of range, V keeps its history (still tracked) but is not in the frame.
    between = [r for r in rows if first[-1]["t"] < r["t"] < second[0]["t"]]
    assert between and all(r["tracked"] == ["V"] and r["present"] for r in between)
    for r in visible:
        assert r["lane"] == r["sumo_lane"] == "AB_0" and r["m"] == "LANE_FOLLOW"
        assert r["heading"] == pytest.approx(0.0, abs=1e-6)            # eastbound
        assert r["plain_state"] and r["position_read_only"]
        centre = np.array(r["v_front"]) - 2.25 * np.array([math.cos(r["heading"]), math.sin(r["heading"])])
        np.testing.assert_allclose([r["x"], r["y"]], centre, atol=1e-6)
    # V arrives: the step that reports it drops its track; it is neither in the frame nor tracked.
    last = rows[-1]
    assert last["arrived"] == ["V"] and not last["present"]
    assert last["others"] == [] and last["tracked"] == []
    assert rows[-2]["tracked"] == ["V"]
    # Later the ego leaves too: read() says so; the observation POI moves where it is told.
    assert end["ego_left"] is True and end["ego_in_sumo"] is False
    assert end["ego_arrived"] is True       # SUMO reported it arrived (the run names that as the reason)
    assert end["t"] > 30.0 and end["poi"] == pytest.approx([3.0, 4.0]) and end["tracked"] == []
