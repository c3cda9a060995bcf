"""Run parameters: every key `--set` accepts has a valid range and takes effect where it should.

Out-of-range values are refused like unknown keys (one line, exit 2 on the command line).
Each planner key is set to a new valid value and looked up in the objects the planner built
from it (MCTS, recogniser, maneuver library, detector, smoother): a key a component overwrites
or never reads fails here. A few keys are checked in real runs as well.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import re
import subprocess
import sys
import typing
from pathlib import Path

import numpy as np
import pytest

from igp2_sumo.core.goals import PointGoal
from igp2_sumo.core.state import AgentState
from igp2_sumo.experiments.parameters import (ParameterError, apply_overrides, cast_value, default_run_parameters,
                                              range_of, range_problem, _field_type)
from igp2_sumo.map import RoadMap
from igp2_sumo.planning import make_ego_agent

REPO = Path(__file__).resolve().parents[1]
S1 = REPO / "experiments" / "s1.sumocfg"

pytestmark = pytest.mark.timeout(300)


def leaves(obj, prefix=""):
    """(dotted key, owning dataclass, field name, default) of every settable parameter."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            yield from leaves(value, f"{prefix}{f.name}.")
        else:
            yield f"{prefix}{f.name}", obj, f.name, value


DEFAULTS = default_run_parameters()
LEAVES = list(leaves(DEFAULTS))
#: Keys whose values have no fixed range: IPOPT checks its options, a vType id is checked
#: against the run's route and additional files when the run starts, and polygon types are
#: any names a polygon file uses.
FREE = {"planner.recognition.smoother.ipopt_options", "bridge.sumo_vtype", "bridge.occluders"}


def _base_kind(kind):
    args = [a for a in getattr(kind, "__args__", ()) if a is not type(None)]
    return args[0] if args and getattr(kind, "__origin__", None) is not tuple else kind


def test_every_parameter_declares_a_range_that_holds_its_default():
    for key, owner, name, default in LEAVES:
        spec = range_of(owner, name)
        if isinstance(default, bool) or key in FREE:
            continue
        assert spec is not None, f"{key} ({type(owner).__name__}.{name}) declares no range in RANGES"
        assert range_problem(default, spec) is None, f"{key}: the default {default!r} is outside {spec}"
    for _, owner, _, _ in LEAVES:
        names = {f.name for f in dataclasses.fields(owner)}
        assert set(getattr(type(owner), "RANGES", {})) <= names, f"{type(owner).__name__}.RANGES names no field"


def outside(spec) -> str:
    """A value outside a range spec."""
    if isinstance(spec, tuple):
        return "no-such-choice"
    bound = re.match(r"^(>=|>|<=|<)\s*(\S+)$", spec)
    if bound:
        op, limit = bound.groups()
        return {">=": str(float(limit) - 1), ">": limit, "<=": str(float(limit) + 1), "<": limit}[op]
    low = re.match(r"^[\[(]\s*([^,\s]+)", spec).group(1)
    return str(float(low) - 1)


RANGED = [(key, owner, name) for key, owner, name, default in LEAVES if range_of(owner, name) is not None]


@pytest.mark.parametrize("key,owner,name", RANGED, ids=[k for k, _, _ in RANGED])
def test_a_value_outside_the_range_is_one_line_naming_the_key(key, owner, name):
    spec = range_of(owner, name)
    text = outside(spec)
    if _field_type(owner, name) is int or getattr(owner, name).__class__ is int:
        text = str(int(float(text)))
    if isinstance(getattr(owner, name), tuple) and not isinstance(spec, tuple):
        pairs = typing.get_origin(typing.get_args(_field_type(owner, name))[0]) is tuple
        text = f"a goal,{text}" if pairs else ",".join([text] * len(getattr(owner, name)))
    with pytest.raises(ParameterError) as error:
        apply_overrides(DEFAULTS, {key: text})
    message = str(error.value)
    assert "\n" not in message and message.startswith(f"{key}: ") and "must be" in message and repr(text) in message


def test_nan_and_short_names_are_checked_too():
    with pytest.raises(ParameterError, match=r"mcts\.simulations: must be >= 1, got '-5'"):
        apply_overrides(DEFAULTS, {"mcts.simulations": "-5"})
    with pytest.raises(ParameterError, match="must be > 0"):
        apply_overrides(DEFAULTS, {"bridge.observation_radius": "nan"})
    assert apply_overrides(DEFAULTS, {"bridge.lane_change_duration": "none"}).bridge.lane_change_duration is None
    prior = apply_overrides(DEFAULTS, {"recognition.prior": "exit south,2;straight,0.5"}).planner.recognition.prior
    assert prior == (("exit south", 2.0), ("straight", 0.5))
    with pytest.raises(ParameterError, match="each value must be >= 0"):
        apply_overrides(DEFAULTS, {"recognition.prior": "exit south,-2"})


def test_keys_that_did_nothing_are_gone_with_a_pointer_to_the_one_that_works():
    with pytest.raises(ParameterError, match=r"did you mean planner\.recognition\.goal_generation\.view_radius"):
        apply_overrides(DEFAULTS, {"recognition.view_radius": "50"})
    with pytest.raises(ParameterError, match=r"did you mean planner\.agent\.replan_period"):
        apply_overrides(DEFAULTS, {"bridge.replan_period": "2"})


# -- every key takes effect -------------------------------------------------------------------
def other_value(key, owner, name, default):
    """A valid value different from the default, as override text (None: no such value)."""
    kind = _field_type(owner, name)
    spec = range_of(owner, name)
    if isinstance(default, bool):
        return "false" if default else "true"
    if isinstance(spec, tuple):
        return next(c for c in spec if c != default)
    if isinstance(default, tuple):
        if not default:   # pairs (name, value): prior weights, IPOPT options
            return "print_level,2"
        return ",".join(repr(v * 0.5 if v else 0.25) for v in default)
    if default is None:
        return "7" if _base_kind(kind) is int else "0.7"
    if isinstance(default, int):
        candidate = default + 1
    elif math.isinf(default):
        candidate = 1e6
    elif default == 0:
        candidate = 0.25 if range_problem(0.25, spec) is None else -0.25
    else:
        candidate = default * 0.5 if range_problem(default * 0.5, spec) is None else default * 1.5
    assert range_problem(candidate, spec) is None, (key, candidate, spec)
    return repr(candidate)


def live_sections(agent) -> dict:
    """Each planner section as the object the component that uses it holds (not the params tree)."""
    recogniser = agent.recogniser
    mcts = agent.mcts
    return {
        "planner.agent": lambda: agent.params.agent,
        "planner.mcts": lambda: mcts.params,
        "planner.control": lambda: mcts.control,
        "planner.control.steering": lambda: mcts.control.steering,
        "planner.control.idm": lambda: mcts.control.idm,
        "planner.control.bicycle": lambda: mcts.control.bicycle,
        "planner.reward": lambda: mcts.reward_weights,
        "planner.maneuvers": lambda: agent.params.maneuvers,          # DrivingContext of each planning step
        "planner.maneuvers.give_way": lambda: agent.params.maneuvers.give_way,
        "planner.recognition": lambda: recogniser.params,
        "planner.recognition.reward": lambda: recogniser.params.reward,
        "planner.recognition.detection": lambda: recogniser.detector.params,
        "planner.recognition.smoother": lambda: recogniser.smoother.params,
        "planner.recognition.goal_generation": recogniser.params.goal_params,
    }


#: Recognition keys the recogniser turns into its maneuver library.
RECOGNITION_MANEUVERS = ("lane_change_time", "follow_horizon", "max_lateral_acceleration")


@pytest.fixture(scope="module")
def s1_world():
    road_map = RoadMap.from_sumo(REPO / "networks" / "s1" / "s1.net.xml")
    ego = AgentState(0.0, np.array([-20.0, -1.75]), 0.0, 8.0)
    return road_map, ego, PointGoal(np.array([70.0, 0.0]), "end", radius=3.5)


PLANNER_LEAVES = [leaf for leaf in LEAVES if leaf[0].startswith("planner.")]


@pytest.mark.parametrize("key,owner,name,default", PLANNER_LEAVES, ids=[leaf[0] for leaf in PLANNER_LEAVES])
def test_each_planner_key_reaches_the_component_that_uses_it(s1_world, key, owner, name, default):
    road_map, ego, goal = s1_world
    text = other_value(key, owner, name, default)
    if text is None:
        pytest.skip(f"{key}: no other value to set")
    params = apply_overrides(DEFAULTS, {key: text})
    expected = cast_value(text, _field_type(owner, name), key)
    agent = make_ego_agent("igp2", road_map, ego, goal, params, seed=0)
    section, field_name = key.rsplit(".", 1)
    if section == "planner.recognition" and field_name in RECOGNITION_MANEUVERS:
        live = agent.recogniser.maneuver_params
    else:
        live = live_sections(agent)[section]()
    assert getattr(live, field_name) == expected, f"{key}={text} did not reach {type(live).__name__}"
    if key == "planner.recognition.smooth":
        assert agent.recogniser.smoother is None


def test_every_key_is_read_by_the_package():
    """A key only tests (or nothing) read is a key that cannot take effect in a run."""
    source = "\n".join(p.read_text() for p in (REPO / "igp2_sumo").rglob("*.py"))
    source = re.sub(r"RANGES = \{.*?\}", "", source, flags=re.S)
    for key, owner, name, _ in LEAVES:
        reads = re.findall(rf"\.{name}\b|[\"']{name}[\"']", source)   # attribute, or getattr by name
        assert reads, f"{key}: no code in igp2_sumo reads .{name}"


# -- real runs ------------------------------------------------------------------------------
def run(tmp_path: Path, name: str, *sets: str) -> Path:
    out = tmp_path / name
    args = [sys.executable, "-m", "igp2_sumo.cli", "run", str(S1), "--planner", "igp2", "--out", str(out),
            "--no-explanations"]
    for item in sets:
        args += ["--set", item]
    result = subprocess.run(args, capture_output=True, text=True, timeout=280)
    assert result.returncode in (0, 1), result.stderr
    return out


def table(path: Path) -> list[dict]:
    with open(path) as handle:
        return list(csv.DictReader(handle))


def goal_distances(out: Path) -> list[float]:
    """Per goals.csv row: its goal's distance [m] from the nearest ego position up to that time."""
    steps = table(out / "steps.csv")
    times = np.array([float(s["time"]) for s in steps])
    xy = np.array([[float(s["x"]), float(s["y"])] for s in steps])
    found = []
    for row in table(out / "goals.csv"):
        upto = times <= float(row["time"]) + 0.1 + 1e-9
        d = np.hypot(xy[upto, 0] - float(row["goal_x"]), xy[upto, 1] - float(row["goal_y"]))
        found.append(float(d.min()))
    return found


def test_view_radius_and_replan_period_change_a_real_run(tmp_path):
    default = run(tmp_path, "default")
    changed = run(tmp_path, "changed", "recognition.goal_generation.view_radius=15", "agent.replan_period=2")
    # goals lie where the roads leave the ego's view circle: far with the default 1000 m
    assert max(goal_distances(default)) > 30.0
    assert goal_distances(changed) and max(goal_distances(changed)) <= 15.0 + 5.0
    # planning steps (the times of goals.csv) come every 1 s, then every 2 s
    def gaps(out):
        times = sorted({round(float(r["time"]), 3) for r in table(out / "goals.csv")})
        return np.diff(times)
    assert np.allclose(gaps(default), 1.0, atol=0.11)
    changed_gaps = gaps(changed)      # a step whose recognition had no goals writes no rows
    assert len(changed_gaps) and np.allclose(changed_gaps / 2.0, np.round(changed_gaps / 2.0), atol=0.06)
    assert changed_gaps.min() > 1.9


@pytest.mark.parametrize("item,words", [
    ("mcts.simulations=-5", ["mcts.simulations: must be >= 1", "'-5'"]),
    ("mcts.simulations=0", ["mcts.simulations: must be >= 1"]),
    ("bridge.observation_radius=-10", ["bridge.observation_radius: must be > 0", "'-10'"]),
])
def test_out_of_range_set_is_one_line_exit_2(tmp_path, item, words):
    out = tmp_path / "run"
    result = subprocess.run([sys.executable, "-m", "igp2_sumo.cli", "run", str(S1), "--set", item, "--out", str(out)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("igp2-sumo: error: "), result.stderr
    for word in words:
        assert word in lines[0]
    assert not out.exists()


def test_out_of_range_experiment_override_is_one_line_naming_the_file(tmp_path):
    toml = tmp_path / "bad.toml"
    toml.write_text(f'configs = ["{S1}"]\nplanners = ["cvel"]\n[overrides]\n"planner.mcts.simulations" = 0\n')
    result = subprocess.run([sys.executable, "-m", "igp2_sumo.cli", "sweep", str(toml), "--out",
                             str(tmp_path / "r.csv")], capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "bad.toml" in lines[0] and "planner.mcts.simulations: must be >= 1" in lines[0]
    assert not (tmp_path / "r.csv").exists()
