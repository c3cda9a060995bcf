"""Scenario traffic: each config is run for real with libsumo (one subprocess per scenario,
libsumo allows one simulation per process) with SUMO driving the ego like any car, and the
scripted behaviour the scenario relies on is asserted. Plus the event file loader, and the
event runner on a real libsumo run of a small netconvert network (same subprocess).
"""

from __future__ import annotations

import functools
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from igp2_sumo.sumo.scenario_events import (  # noqa: E402
    ScenarioEvent,
    events_path_for_config,
    load_events,
    load_events_for_config,
)

EXPERIMENTS = REPO / "experiments"
ROUTES = REPO / "routes"
CONFIGS = ("s1", "s2", "s3", "s4", "s3_irrational", "s4_irrational")

_CHILD = r"""
import json, math, sys
sys.path.insert(0, sys.argv[2])
import libsumo as sim
from igp2_sumo.sumo.scenario_events import ScenarioEventRunner, load_events_for_config
cfg = sys.argv[1]
sim.start(["sumo", "-c", cfg, "--collision.action", "warn", "--collision.check-junctions", "true",
           "--no-step-log", "true"])
runner = ScenarioEventRunner(load_events_for_config(cfg))
end = sim.simulation.getEndTime()
while sim.simulation.getMinExpectedNumber() > 0 and sim.simulation.getTime() < end - 1e-6:
    sim.simulationStep()
    fired = [e.name or e.action for e in runner.step(sim)]
    vs = {}
    for v in sim.vehicle.getIDList():
        x, y = sim.vehicle.getPosition(v)
        h = math.radians(90.0 - sim.vehicle.getAngle(v))
        half = sim.vehicle.getLength(v) / 2.0
        vs[v] = [sim.vehicle.getRoadID(v), sim.vehicle.getLaneIndex(v),
                 sim.vehicle.getLanePosition(v), x - half * math.cos(h), y - half * math.sin(h),
                 sim.vehicle.getSpeed(v), sim.vehicle.getLateralLanePosition(v)]
    print(json.dumps(dict(
        t=round(sim.simulation.getTime(), 2), veh=vs, fired=fired,
        col=[(c.collider, c.victim) for c in sim.simulation.getCollisions()],
        tele=sim.simulation.getStartingTeleportNumber(),
        tls={tl: sim.trafficlight.getRedYellowGreenState(tl) for tl in sim.trafficlight.getIDList()})))
sim.close()
"""


class State:
    __slots__ = ("edge", "lane", "pos", "x", "y", "v", "lat")

    def __init__(self, edge, lane, pos, x, y, v, lat):
        self.edge, self.lane, self.pos, self.x, self.y, self.v, self.lat = (
            edge, lane, pos, x, y, v, lat)


class Trace:
    def __init__(self, steps: list[dict], stderr: str):
        self.steps = steps
        self.stderr = stderr

    def of(self, vid: str) -> list[tuple[float, State]]:
        return [(d["t"], State(*d["veh"][vid])) for d in self.steps if vid in d["veh"]]

    def at(self, vid: str, t: float) -> State | None:
        for d in self.steps:
            if abs(d["t"] - t) < 1e-6:
                return State(*d["veh"][vid]) if vid in d["veh"] else None
        return None

    def first(self, vid: str, pred) -> tuple[float | None, State | None]:
        for t, s in self.of(vid):
            if pred(s):
                return t, s
        return None, None

    def intervals(self, vid: str, pred, min_len: float = 0.0) -> list[tuple[float, float]]:
        out, start, last = [], None, None
        for t, s in self.of(vid):
            if pred(s):
                start = t if start is None else start
                last = t
            elif start is not None:
                out.append((start, last))
                start = None
        if start is not None:
            out.append((start, last))
        return [(a, b) for a, b in out if b - a >= min_len - 1e-9]


def simulate(cfg: Path) -> Trace:
    """Run `cfg` (and the events its `<?igp2-events?>` names) in a libsumo subprocess."""
    proc = subprocess.run(
        [sys.executable, "-c", _CHILD, str(cfg), str(REPO)],
        capture_output=True, text=True, timeout=120, cwd=str(REPO),
    )
    assert proc.returncode == 0, f"{cfg.name}: simulation failed:\n{proc.stderr[-2000:]}"
    steps = [json.loads(line) for line in proc.stdout.splitlines() if line.startswith("{")]
    assert steps, f"{cfg.name}: no simulation steps"
    return Trace(steps, proc.stderr)


@functools.lru_cache(maxsize=None)
def run_scenario(name: str) -> Trace:
    return simulate(EXPERIMENTS / f"{name}.sumocfg")


def _goal(name: str) -> tuple[float, float, float]:
    from lxml import etree

    root = etree.parse(str(ROUTES / f"{name}.rou.xml")).getroot()
    (ego,) = root.findall("vehicle[@id='ego']")
    (param,) = ego.findall("param[@key='igp2.goal']")
    gx, gy, gr = (float(v) for v in param.get("value").split(","))
    return gx, gy, gr


EXPECTED_VEHICLES = {
    "s1": {"ego", "V1"},
    "s2": {"ego", "V1", "V2"},
    "s3": {"ego", "V1"},
    "s4": {"ego", "V1", "V2", "Q1", "Q2"},
}


# --------------------------------------------------------------------------- common


@pytest.mark.parametrize("name", CONFIGS)
def test_runs_clean_and_ego_reaches_goal(name):
    tr = run_scenario(name)
    assert "Error" not in tr.stderr and "Ignoring" not in tr.stderr, tr.stderr
    collisions = [c for d in tr.steps for c in d["col"]]
    assert not collisions, collisions
    assert tr.steps[-1]["tele"] == 0
    base = name.split("_")[0]
    assert set(tr.steps[0]["veh"]) == EXPECTED_VEHICLES[base], "every vehicle departs at t=0"
    gx, gy, gr = _goal(name)
    reached = [t for t, s in tr.of("ego") if math.hypot(s.x - gx, s.y - gy) <= gr]
    assert reached, f"ego never within {gr} m of its goal ({gx}, {gy})"


# --------------------------------------------------------------------------- S1


def test_s1_v1_changes_to_right_lane_before_side_road_then_exits_south():
    tr = run_scenario("s1")
    _, s0 = tr.first("V1", lambda s: True)
    assert (s0.edge, s0.lane) == ("E_west", 1)
    t_start, s_start = tr.first("V1", lambda s: s.edge == "E_west" and abs(s.lat) > 0.05)
    t_lane0, s_lane0 = tr.first("V1", lambda s: s.edge == "E_west" and s.lane == 0)
    assert t_start is not None and t_lane0 is not None
    # the scripted cut-in (routes/s1.events.xml, at E_west pos 94, x = -6) starts the change
    # 30-40 m before the side road (x=30), and it is over before the junction
    assert 30 - 40 <= s_start.x <= 30 - 30, s_start.x
    t_done, s_done = tr.first(
        "V1", lambda s: s.edge == "E_west" and s.lane == 0 and abs(s.lat) < 0.05 and s.x > s_lane0.x)
    assert t_done is not None and s_done.x < 24.5
    assert t_start > 0.5, "V1 must first be seen driving in the left lane"
    t_exit, _ = tr.first("V1", lambda s: s.edge == "E_south")
    assert t_exit is not None and t_exit > t_lane0
    assert tr.first("V1", lambda s: s.edge == "E_east")[0] is None


# --------------------------------------------------------------------------- S2


def test_s2_v1_waits_in_junction_for_v2_while_ego_arrives():
    tr = run_scenario("s2")
    waits = tr.intervals(
        "V1", lambda s: s.v < 0.5 and (s.edge.startswith(":C") or s.edge == "W_in"), min_len=1.0)
    assert len(waits) == 1, waits
    w0, w1 = waits[0]
    t_v2_in, _ = tr.first("V2", lambda s: s.edge.startswith(":C"))
    t_v2_out, _ = tr.first("V2", lambda s: s.edge == "W_out")
    t_v1_north, _ = tr.first("V1", lambda s: s.edge == "N_out")
    assert w0 <= t_v2_in <= w1 + 0.1, "V2 passes while V1 waits"
    assert t_v2_out < t_v1_north, "V2 is through before V1 completes its left turn"
    assert tr.first("V1", lambda s: s.edge in ("E_out", "S_out"))[0] is None
    t_ego, _ = tr.first("ego", lambda s: s.edge.startswith(":C") or (s.edge == "S_in" and s.pos > 41.5))
    assert w0 - 1.5 <= t_ego <= w1, (t_ego, waits)


# --------------------------------------------------------------------------- S3


def _s3_common(tr: Trace):
    _, s0 = tr.first("V1", lambda s: True)
    assert s0.edge.startswith("R_") and s0.lane == 1, "V1 starts on the inner ring lane"
    t_outer, _ = tr.first("V1", lambda s: s.edge == "R_WS" and s.lane == 0)
    assert t_outer is not None, "V1 moves to the outer lane before the south exit"
    assert tr.first("V1", lambda s: s.edge.startswith("R_") and s.lane == 1 and abs(s.lat) > 0.05)[0] > 1.0
    t_ego, _ = tr.first("ego", lambda s: s.edge.startswith(":RS") or (s.edge == "S_in" and s.pos > 69.9))
    v1 = tr.at("V1", t_ego)
    assert v1 is not None and (v1.edge in ("R_NW", "R_WS") or v1.edge.startswith((":RW", ":RS"))), (
        "V1 is in the ring near the south entry when the ego arrives")
    return t_outer


def test_s3_v1_inner_to_outer_then_exits_south():
    tr = run_scenario("s3")
    t_outer = _s3_common(tr)
    t_exit, _ = tr.first("V1", lambda s: s.edge == "S_out")
    assert t_exit is not None and t_exit > t_outer
    assert tr.first("V1", lambda s: s.edge == "R_SE")[0] is None


def test_s3_irrational_v1_slows_then_continues_round_the_ring():
    tr = run_scenario("s3_irrational")
    _s3_common(tr)
    fired = [f for d in tr.steps for f in d["fired"]]
    assert fired == ["v1_to_outer", "v1_brake", "v1_go"]
    near_exit = [(t, s.v) for t, s in tr.of("V1") if s.edge == "R_WS" or s.edge.startswith(":RS")]
    t_min, v_min = min(near_exit, key=lambda p: p[1])
    assert v_min <= 6.0
    assert max(s.v for t, s in tr.of("V1") if t > t_min) >= v_min + 3.0, "V1 accelerates again"
    assert tr.first("V1", lambda s: s.edge == "R_SE")[0] is not None
    assert tr.first("V1", lambda s: s.edge == "S_out")[0] is None


# --------------------------------------------------------------------------- S4


def _s4_queue_stands(tr: Trace):
    for q in ("Q1", "Q2"):
        moving = [t for t, s in tr.of(q) if 1.0 <= t < 12.0 and s.v >= 0.5]
        assert not moving, f"{q} moves at the red light: {moving[:3]}"
    t_green = next(d["t"] for d in tr.steps if d["tls"]["C"][7] in "Gg")
    assert 12.0 <= t_green <= 15.5


def test_s4_queue_waits_and_v1_stops_to_let_ego_merge():
    tr = run_scenario("s4")
    _s4_queue_stands(tr)
    stops = tr.intervals("V1", lambda s: s.edge == "S_in" and s.v < 0.1, min_len=3.0)
    assert len(stops) == 1, stops
    a, b = stops[0]
    v1, q2 = tr.at("V1", a), tr.at("Q2", a)
    assert v1.y + 2.25 < -47.5, "V1 stops before the T-junction"
    gap = (q2.y - 2.25) - (v1.y + 2.25)  # centres -> Q2 rear to V1 front
    assert gap >= 8.0, gap
    t_ego, _ = tr.first("ego", lambda s: s.edge.startswith(":T") or (s.edge == "TW_in" and s.pos > 66.5))
    assert a <= t_ego <= b, "V1 is standing when the ego arrives at the T-junction"
    t_ego_m, _ = tr.first("ego", lambda s: s.edge == "M_n")
    t_v1_m, _ = tr.first("V1", lambda s: s.edge == "M_n")
    assert t_ego_m < t_v1_m, "the ego merges in front of V1"
    assert tr.first("V1", lambda s: s.edge == "N_out")[0] is not None, "V1 continues north"


def test_s4_irrational_v1_slows_but_does_not_stop():
    tr = run_scenario("s4_irrational")
    _s4_queue_stands(tr)
    fired = [f for d in tr.steps for f in d["fired"]]
    assert fired == ["v1_brake", "v1_hold", "v1_go"]
    on_s_in = [(t, s.v) for t, s in tr.of("V1") if s.edge == "S_in" and t > 1.0]
    t_min, v_min = min(on_s_in, key=lambda p: p[1])
    assert 0.5 < v_min <= 3.0
    t_ego_m, _ = tr.first("ego", lambda s: s.edge == "M_n")
    t_v1_m, _ = tr.first("V1", lambda s: s.edge == "M_n")
    assert t_v1_m < t_ego_m, "V1 drives on through the T-junction before the ego merges"


# --------------------------------------------------------------------------- configs


@pytest.mark.parametrize("name", CONFIGS)
def test_configs_reference_net_routes_and_events(name):
    from lxml import etree

    cfg = EXPERIMENTS / f"{name}.sumocfg"
    root = etree.parse(str(cfg)).getroot()
    base = name.split("_")[0]
    assert root.find("input/net-file").get("value") == f"../networks/{base}/{base}.net.xml"
    assert root.find("input/route-files").get("value") == f"../routes/{name}.rou.xml"
    assert float(root.find("time/step-length").get("value")) == pytest.approx(0.1)
    assert float(root.find("time/begin").get("value")) == 0.0
    events = events_path_for_config(cfg)
    if name.endswith("_irrational") or name in ("s1", "s3"):
        # S1's cut-in and S3's move out and slow-down are scripted, as are the irrational variants
        assert events == (ROUTES / f"{name}.events.xml").resolve()
        assert load_events_for_config(cfg)
    else:
        assert events is None and load_events_for_config(cfg) == []


# --------------------------------------------------------------------------- events


def test_load_events_missing_file_names_it(tmp_path):
    missing = tmp_path / "nope.events.xml"
    with pytest.raises(ValueError) as exc:
        load_events(missing)
    msg = str(exc.value)
    assert "nope.events.xml" in msg and "\n" not in msg


@pytest.mark.parametrize(
    "text, problem",
    [
        ("<events><event vehicle='V1' edge='E' action='slowDown' speed='3'", "malformed XML"),
        ("<foo/>", "root element"),
        ("<events><event vehicle='V1' edge='E' action='fly'/></events>", "fly"),
        ("<events><event vehicle='V1' edge='E' action='slowDown' speed='3'/></events>", "duration"),
        ("<events><event vehicle='V1' action='setSpeed' speed='3'/></events>", "trigger"),
        ("<events><event edge='E' action='setSpeed' speed='3'/></events>", "vehicle"),
        ("<events><event vehicle='V1' edge='E' pos='x' action='setSpeed' speed='3'/></events>", "pos"),
        ("<events><event vehicle='V1' edge='E' action='setSpeed' speed='3' colour='red'/></events>", "colour"),
        ("<events><event vehicle='V1' edge='E' action='changeLane' lane='-1' duration='2'/></events>", "lane"),
    ],
)
def test_load_events_bad_input_raises_value_error_naming_file(tmp_path, text, problem):
    path = tmp_path / "bad.events.xml"
    path.write_text(text)
    with pytest.raises(ValueError) as exc:
        load_events(path)
    msg = str(exc.value)
    assert "bad.events.xml" in msg and problem in msg and "\n" not in msg, msg


def test_load_events_reads_all_fields(tmp_path):
    path = tmp_path / "ok.events.xml"
    path.write_text(
        """<events>
        <!-- comment -->
        <event id="a" vehicle="V1" edge="R_WS" pos="6.5" action="slowDown" speed="3" duration="2"/>
        <event vehicle="V1" edge=":RS_2" delay="1.5" action="setSpeed" speed="-1"/>
        <event vehicle="V2" time="4" action="changeLane" lane="0" duration="3"/>
        <event vehicle="V2" time="5" action="setSpeedMode" mode="31"/>
        </events>"""
    )
    evs = load_events(path)
    assert evs[0] == ScenarioEvent(vehicle="V1", action="slowDown", edge="R_WS", pos=6.5,
                                   speed=3.0, duration=2.0, name="a")
    assert evs[1].edge == ":RS_2" and evs[1].delay == 1.5 and evs[1].speed == -1.0
    assert evs[2].time == 4.0 and evs[2].lane == 0 and evs[2].edge is None
    assert evs[3].mode == 31
    with pytest.raises(Exception):
        evs[0].speed = 1.0  # frozen


# --------------------------------------------------------------------------- event runner
#
# ScenarioEventRunner on a real libsumo run (the same subprocess as the scenarios): four
# disconnected straight roads built by netconvert, one test vehicle each so they never meet.

V_MAX = 13.89           # [m/s] speed limit of every road; the cars drive exactly it (speedDev 0)
BRAKE_POS, BRAKE_TO, BRAKE_FOR = 60.0, 3.0, 4.0      # braker: slowDown on SA at pos 60
HOLD_POS, HOLD_SPEED, RELEASE_DELAY = 40.0, 4.0, 5.0  # holder: setSpeed 4 on HA at 40, -1 5 s later
CHANGE_AT, CHANGE_FOR = 3.0, 5.0                      # changer: changeLane to 1 at t = 3 for 5 s
LATE_DEPART, LATE_EVENT_AT, LATE_SPEED = 6.0, 1.0, 5.0  # late: departs after its event's time

EVENT_NODES = """
    <node id="a0" x="0" y="0"/>   <node id="a1" x="100" y="0"/> <node id="a2" x="300" y="0"/>
    <node id="b0" x="0" y="100"/> <node id="b1" x="60" y="100"/> <node id="b2" x="360" y="100"/>
    <node id="c0" x="0" y="200"/> <node id="c1" x="150" y="200"/> <node id="c2" x="300" y="200"/>
    <node id="d0" x="0" y="300"/> <node id="d1" x="120" y="300"/>
"""
EVENT_EDGES = """
    <edge id="SA" from="a0" to="a1" numLanes="1" speed="13.89"/>
    <edge id="SB" from="a1" to="a2" numLanes="1" speed="13.89"/>
    <edge id="HA" from="b0" to="b1" numLanes="1" speed="13.89"/>
    <edge id="HB" from="b1" to="b2" numLanes="1" speed="13.89"/>
    <edge id="LA" from="c0" to="c1" numLanes="2" speed="13.89"/>
    <edge id="LB" from="c1" to="c2" numLanes="2" speed="13.89"/>
    <edge id="D" from="d0" to="d1" numLanes="1" speed="13.89"/>
"""
EVENT_ROUTES = f"""<routes>
    <vType id="car" length="4.5" sigma="0" speedDev="0"/>
    <!-- keeps right eagerly, so once changeLane's duration is over SUMO moves it back -->
    <vType id="keep_right" length="4.5" sigma="0" speedDev="0" lcKeepRight="100"/>
    <vehicle id="braker" type="car" depart="0" departSpeed="max"><route edges="SA SB"/></vehicle>
    <vehicle id="holder" type="car" depart="0" departSpeed="max"><route edges="HA HB"/></vehicle>
    <vehicle id="changer" type="keep_right" depart="0" departLane="0" departSpeed="max">
        <route edges="LA LB"/></vehicle>
    <vehicle id="late" type="car" depart="{LATE_DEPART:g}" departSpeed="max"><route edges="D"/></vehicle>
</routes>
"""
# The events for "ghost" (never in the simulation) come first: the runner must skip them
# without asking SUMO about that vehicle (libsumo raises for an unknown id).
EVENT_FILE = f"""<events>
    <event id="ghost_time" vehicle="ghost" time="0" action="setSpeed" speed="5"/>
    <event id="ghost_edge" vehicle="ghost" edge="SA" action="slowDown" speed="1" duration="1"/>
    <event id="brake" vehicle="braker" edge="SA" pos="{BRAKE_POS:g}" action="slowDown"
           speed="{BRAKE_TO:g}" duration="{BRAKE_FOR:g}"/>
    <event id="hold" vehicle="holder" edge="HA" pos="{HOLD_POS:g}" action="setSpeed" speed="{HOLD_SPEED:g}"/>
    <event id="release" vehicle="holder" edge="HA" pos="{HOLD_POS:g}" delay="{RELEASE_DELAY:g}"
           action="setSpeed" speed="-1"/>
    <event id="change" vehicle="changer" time="{CHANGE_AT:g}" action="changeLane" lane="1"
           duration="{CHANGE_FOR:g}"/>
    <event id="late" vehicle="late" time="{LATE_EVENT_AT:g}" action="setSpeed" speed="{LATE_SPEED:g}"/>
</events>
"""
EVENT_END = 60.0


@pytest.fixture(scope="module")
def event_run(netconvert_plain, tmp_path_factory) -> Trace:
    net = netconvert_plain("scenario_events", EVENT_NODES, EVENT_EDGES)
    folder = tmp_path_factory.mktemp("scenario_events")
    (folder / "cars.rou.xml").write_text(EVENT_ROUTES)
    (folder / "cars.events.xml").write_text(EVENT_FILE)
    cfg = folder / "events.sumocfg"
    cfg.write_text(
        '<?igp2-events href="cars.events.xml"?>\n'
        f'<configuration><input><net-file value="{net}"/><route-files value="cars.rou.xml"/></input>'
        f'<time><begin value="0"/><end value="{EVENT_END:g}"/><step-length value="0.1"/></time>'
        "</configuration>\n")
    return simulate(cfg)


def fired_at(trace: Trace, name: str) -> list[float]:
    """Times of the steps after which the runner applied event `name` (one per firing)."""
    return [d["t"] for d in trace.steps for f in d["fired"] if f == name]


def test_events_run_clean_and_every_car_arrives(event_run):
    assert "Error" not in event_run.stderr, event_run.stderr
    assert not [c for d in event_run.steps for c in d["col"]]
    last = event_run.steps[-1]
    assert last["veh"] == {} and last["t"] < EVENT_END - 1, "the run ends because every car arrived"


def test_slow_down_fires_once_at_its_position_and_the_speed_ramps_to_its_target(event_run):
    run = event_run.of("braker")
    t0, s0 = event_run.first("braker", lambda s: s.edge == "SA" and s.pos >= BRAKE_POS)
    assert fired_at(event_run, "brake") == [t0], "once, at the first step the car is at pos 60"
    # cruising at the speed limit up to that position, not slowed earlier
    assert all(abs(s.v - V_MAX) < 0.05 for t, s in run if t <= t0), [(t, s.v) for t, s in run if t <= t0]
    # SUMO's slowDown: linear from the speed at the trigger to the target over the duration;
    # the ramp starts with the very next step (a late firing would leave it at V_MAX)
    ramp = [(t, s.v) for t, s in run if t0 < t <= t0 + BRAKE_FOR + 1e-6]
    assert len(ramp) == round(BRAKE_FOR / 0.1)
    for t, v in ramp:
        expected = s0.v + (BRAKE_TO - s0.v) * (t - t0) / BRAKE_FOR
        assert abs(v - expected) < 0.1, (t, v, expected)
    assert abs(ramp[-1][1] - BRAKE_TO) < 0.05
    # afterwards SUMO drives again (a second slowDown would hold it down or restart the ramp)
    later = [s.v for t, s in run if t > t0 + BRAKE_FOR + 0.5]
    assert later and max(later) > V_MAX - 0.05
    assert event_run.first("braker", lambda s: s.edge == "SB")[0] is not None


def test_set_speed_holds_then_delayed_minus_one_after_leaving_the_edge_hands_back_to_sumo(event_run):
    run = event_run.of("holder")
    t0, _ = event_run.first("holder", lambda s: s.edge == "HA" and s.pos >= HOLD_POS)
    assert fired_at(event_run, "hold") == [t0]
    t_release = t0 + RELEASE_DELAY
    assert fired_at(event_run, "release") == [pytest.approx(t_release)]
    assert all(abs(s.v - V_MAX) < 0.05 for t, s in run if t <= t0)
    # the delayed event fires although the trigger edge is behind the car by then
    assert event_run.at("holder", t_release).edge == "HB"
    # setSpeed 4: SUMO brakes (at most 4.5 m/s^2, so within 2.5 s) and holds 4 m/s until the release
    held = [(t, s.v) for t, s in run if t0 + 2.5 <= t <= t_release + 1e-6]
    assert held and all(abs(v - HOLD_SPEED) < 0.05 for t, v in held), held
    # setSpeed -1: SUMO's car following again, from the next step on, up to the speed limit
    assert event_run.at("holder", round(t_release + 0.1, 2)).v > HOLD_SPEED + 0.1
    t_free, _ = event_run.first("holder", lambda s: s.edge == "HB" and s.v > V_MAX - 0.05)
    assert t_free is not None and t_free > t_release


def test_change_lane_fires_at_its_time_and_keeps_the_car_on_that_lane_for_its_duration(event_run):
    run = event_run.of("changer")
    assert fired_at(event_run, "change") == [pytest.approx(CHANGE_AT)]
    before = {s.lane for t, s in run if t <= CHANGE_AT + 1e-6}
    assert before == {0}, "keeps right until the event"
    during = [(t, s.lane) for t, s in run if CHANGE_AT < t <= CHANGE_AT + CHANGE_FOR + 1e-6]
    assert during and all(lane == 1 for t, lane in during), during
    # after the duration SUMO's lane choice is back (this type keeps right), so the event did not
    # fire again
    back = [t for t, s in run if t > CHANGE_AT and s.lane == 0]
    assert back and CHANGE_AT + CHANGE_FOR < back[0] < CHANGE_AT + CHANGE_FOR + 3, back[:1]


def test_events_wait_for_absent_vehicles_and_never_fire_for_one_that_never_comes(event_run):
    assert not any("ghost" in d["veh"] for d in event_run.steps)
    assert fired_at(event_run, "ghost_time") == [] and fired_at(event_run, "ghost_edge") == []
    # "late" departs at t=6, after its event's time (t >= 1): the event waits for it, then fires
    # once, at its first step in the simulation
    run = event_run.of("late")
    t_in, s_in = run[0]
    assert t_in >= LATE_DEPART and s_in.v > V_MAX - 0.05
    assert fired_at(event_run, "late") == [t_in]
    slowed = [s.v for t, s in run if t > t_in + 3.0]
    assert slowed and all(abs(v - LATE_SPEED) < 0.05 for v in slowed)
